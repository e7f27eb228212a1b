#pragma once
// Image-difference metrics, and an idiff-style pass/fail comparison.
//
// All metrics take two images of the same width, height and channel count;
// otherwise they throw rasterlab::Error naming both sizes.
//
// Non-finite values are never silently ignored. Per value the difference is
//   d(a, b) = 0            when a == b (equal infinities included),
//           = +inf         when either is NaN, or exactly one is infinite,
//           = |a - b|      otherwise,
// so one NaN pixel makes max_abs_error and rmse +inf, psnr -inf, and counts as
// over every threshold. ssim() returns NaN when either image holds a non-finite value.
//
// Empty images (0 pixels) of equal size: max_abs = rmse = fraction_over = 0,
// psnr = +inf, ssim = 1.
#include <string>

#include "rasterlab/image.hpp"

namespace rasterlab {

double max_abs_error(const ImageF& a, const ImageF& b);
// Root of the mean squared difference over all pixels and channels.
double rmse(const ImageF& a, const ImageF& b);
// 20 log10(peak / rmse) in dB; +inf for identical images.
double psnr(const ImageF& a, const ImageF& b, double peak = 1.0);
// Mean SSIM (Wang et al. 2004: 11x11 Gaussian window, sigma 1.5, K1 = 0.01,
// K2 = 0.03) for a dynamic range of 1, i.e. values in [0, 1]; computed per channel
// with OpenCV's quality module and averaged over channels.
double ssim(const ImageF& a, const ImageF& b);
// Fraction of pixels for which ANY channel differs by more than `threshold`.
double fraction_over(const ImageF& a, const ImageF& b, float threshold);

// idiff style: the comparison fails when more than `max_fraction` of the pixels
// differ by more than `threshold` in some channel.
struct ImageDiff {
    int width = 0, height = 0, channels = 0;
    double max_abs = 0, rmse = 0, psnr = 0, ssim = 1, fraction_over = 0;
    float threshold = 0;
    double max_fraction = 0;
    bool pass = false;
    // One line: verdict, the rule, and every metric.
    std::string summary() const;
};

ImageDiff compare_images(const ImageF& actual, const ImageF& expected, float threshold = 0.004f,
                         double max_fraction = 0.0002);

}  // namespace rasterlab

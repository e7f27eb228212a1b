#include "rasterlab/metrics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/quality/qualityssim.hpp>

#include "rasterlab/cv_bridge.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void check_same_size(const ImageF& a, const ImageF& b, const char* what) {
    if (a.width() != b.width() || a.height() != b.height() || a.channels() != b.channels())
        throw Error(fmt::format("{}: image sizes differ: {}x{}x{} vs {}x{}x{}", what, a.width(),
                                a.height(), a.channels(), b.width(), b.height(), b.channels()));
}

// The NaN-aware difference of the header's table.
double diff(float a, float b) {
    if (a == b) return 0.0;  // equal infinities too
    const double d = std::fabs(static_cast<double>(a) - static_cast<double>(b));
    return std::isfinite(d) ? d : kInf;  // NaN or inf - finite
}

bool all_finite(const ImageF& img) {
    for (float v : img.storage())
        if (!std::isfinite(v)) return false;
    return true;
}

}  // namespace

double max_abs_error(const ImageF& a, const ImageF& b) {
    check_same_size(a, b, "max_abs_error");
    double m = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, diff(a.data()[i], b.data()[i]));
    return m;
}

double rmse(const ImageF& a, const ImageF& b) {
    check_same_size(a, b, "rmse");
    if (a.empty()) return 0.0;
    double sum = 0.0;  // double: a float sum loses digits on megapixel images
    for (std::size_t i = 0; i < a.size(); ++i) {
        const double d = diff(a.data()[i], b.data()[i]);
        sum += d * d;
    }
    return std::sqrt(sum / static_cast<double>(a.size()));
}

double psnr(const ImageF& a, const ImageF& b, double peak) {
    const double e = rmse(a, b);
    if (e == 0.0) return kInf;
    return 20.0 * std::log10(peak / e);
}

double ssim(const ImageF& a, const ImageF& b) {
    check_same_size(a, b, "ssim");
    if (a.empty()) return 1.0;
    if (!all_finite(a) || !all_finite(b)) return std::numeric_limits<double>::quiet_NaN();
    // OpenCV's constants C1 = (0.01*255)^2, C2 = (0.03*255)^2 assume 8-bit range,
    // so scale [0, 1] floats by 255 first; SSIM is then the one for range 1.
    std::vector<cv::Mat> ca, cb;
    cv::split(mat_view(a), ca);
    cv::split(mat_view(b), cb);
    double sum = 0.0;
    for (std::size_t c = 0; c < ca.size(); ++c) {
        cv::Mat sa, sb;
        ca[c].convertTo(sa, CV_32F, 255.0);
        cb[c].convertTo(sb, CV_32F, 255.0);
        sum += cv::quality::QualitySSIM::compute(sa, sb, cv::noArray())[0];
    }
    return sum / static_cast<double>(ca.size());
}

double fraction_over(const ImageF& a, const ImageF& b, float threshold) {
    check_same_size(a, b, "fraction_over");
    const std::size_t pixels = static_cast<std::size_t>(a.width()) * a.height();
    if (pixels == 0) return 0.0;
    const int ch = a.channels();
    std::size_t over = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        const float* pa = a.data() + p * ch;
        const float* pb = b.data() + p * ch;
        for (int c = 0; c < ch; ++c)
            if (diff(pa[c], pb[c]) > threshold) {
                ++over;
                break;
            }
    }
    return static_cast<double>(over) / static_cast<double>(pixels);
}

ImageDiff compare_images(const ImageF& actual, const ImageF& expected, float threshold,
                         double max_fraction) {
    check_same_size(actual, expected, "compare_images");
    ImageDiff d;
    d.width = actual.width();
    d.height = actual.height();
    d.channels = actual.channels();
    d.threshold = threshold;
    d.max_fraction = max_fraction;
    d.max_abs = max_abs_error(actual, expected);
    d.rmse = rmse(actual, expected);
    d.psnr = psnr(actual, expected);
    d.ssim = ssim(actual, expected);
    d.fraction_over = fraction_over(actual, expected, threshold);
    d.pass = d.fraction_over <= max_fraction;
    return d;
}

std::string ImageDiff::summary() const {
    return fmt::format(
        "{}: {:.4f}% of {}x{} pixels differ by more than {} (allowed {:.4f}%); max abs {:.6g}, "
        "RMSE {:.6g}, PSNR {:.2f} dB, SSIM {:.6f}",
        pass ? "PASS" : "FAIL", 100.0 * fraction_over, width, height, threshold,
        100.0 * max_fraction, max_abs, rmse, psnr, ssim);
}

}  // namespace rasterlab

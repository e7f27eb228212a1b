// Lab 4 — the given functions of sampling.hpp (not tasks): grey, crop, enlarge,
// the test patterns, the wagon wheel's measured rate, the energy above a cutoff,
// the ideal low-pass. Trusted code: always compiled from this file, never from a
// submission; the tasks are in solutions/04_antialiasing/sampling.cpp
// (labs/04_antialiasing/sampling.cpp for students).
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "04_antialiasing/sampling.hpp"
#include "04_antialiasing/sampling_helpers.hpp"
#include "rasterlab/cv_bridge.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab4 {

namespace {

// Signed bin of index u in a length-n transform: 0, 1, …, then negative.
int signed_bin(int u, int n) { return u <= n / 2 ? u : u - n; }

bool above(int u, int v, int w, int h, double cutoff) {
    const double fu = std::abs(signed_bin(u, w)) / static_cast<double>(w);
    const double fv = std::abs(signed_bin(v, h)) / static_cast<double>(h);
    return std::max(fu, fv) > cutoff;
}

}  // namespace

ImageF to_gray(const ImageF& img) {
    if (img.channels() == 1) return img;
    if (img.channels() < 3) throw InputError("to_gray", "expected 1, 3 or 4 channels");
    // Luminance of linear Rec. 709 RGB, the contract (sampling.hpp). Not cv::cvtColor:
    // its RGB2GRAY is Rec. 601's luma, 0.299/0.587/0.114 (for float input in float; for
    // 8-bit in 14-bit fixed point), meant for gamma-encoded video: pure green would give
    // 0.587, not 0.7152, and Lab 4's spectra of the photos would change. cv::transform
    // with a 1x3 (1x4: alpha weighs 0) matrix is the same weighted sum with these weights.
    const cv::Matx<float, 1, 4> w(0.2126f, 0.7152f, 0.0722f, 0.0f);
    cv::Mat out;
    if (img.channels() == 3) cv::transform(mat_view(img), out, cv::Matx<float, 1, 3>(w(0), w(1), w(2)));
    else cv::transform(mat_view(img), out, w);
    return image_from_mat(out);
}

ImageF crop(const ImageF& img, int x0, int y0, int w, int h) {
    if (x0 < 0 || y0 < 0 || w < 1 || h < 1 || x0 + w > img.width() || y0 + h > img.height())
        throw InputError("crop", "the block lies outside the image");
    return image_from_mat(mat_view(img)(cv::Rect(x0, y0, w, h)));  // rows are not flipped: y0 is a Mat row
}

ImageF enlarge(const ImageF& img, int factor) {
    if (factor < 1) throw InputError("enlarge", "factor must be at least 1");
    if (factor > 48)  // beyond what is checked to be exact (below): refused, never a wrong picture
        throw InputError("enlarge", "factor " + std::to_string(factor) + " is above 48, the largest checked to replicate pixels exactly");
    // INTER_NEAREST takes source pixel floor(x * (1.0 / factor)): exact pixel replication
    // for every factor up to 64 except 49 (49 * (1.0 / 49) < 1), at widths up to 2048 with
    // OpenCV 4.6 (tests/common/test_cv_bridge.cpp pins factors up to 48). INTER_NEAREST_EXACT
    // is not: its 16-bit fixed point picks a neighbour for factor 10 from 821 px wide on.
    // The factors used (2 to 16) are exact in both, so no figure changed.
    cv::Mat out;
    cv::resize(mat_view(img), out, cv::Size(img.width() * factor, img.height() * factor), 0, 0, cv::INTER_NEAREST);
    return image_from_mat(out);
}

ImageF zone_plate(int w, int h, double f_edge) {
    ImageF out(w, h, 1);
    const double r_max = 0.5 * std::min(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double dx = x + 0.5 - 0.5 * w, dy = y + 0.5 - 0.5 * h;
            out.at(x, y) =
                static_cast<float>(0.5 + 0.5 * std::cos(std::numbers::pi * f_edge * (dx * dx + dy * dy) / r_max));
        }
    return out;
}

ImageF wheel_frame(int size, int spokes, double angle) {
    ImageF out(size, size, 1, 0.0f);
    const double rim = 0.45 * size;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double dx = x + 0.5 - 0.5 * size, dy = y + 0.5 - 0.5 * size;
            if (dx * dx + dy * dy >= rim * rim) continue;
            out.at(x, y) = static_cast<float>(0.5 + 0.5 * std::cos(spokes * (std::atan2(dy, dx) - angle)));
        }
    return out;
}

double measured_rotation_rate(const std::vector<ImageF>& frames, int spokes, double fps) {
    if (frames.size() < 2 || spokes < 1 || !(fps > 0))
        throw InputError("measured_rotation_rate", "need at least two frames, spokes ≥ 1 and fps > 0");
    auto harmonic = [spokes](const ImageF& f) {
        std::complex<double> c = 0;
        for (int y = 0; y < f.height(); ++y)
            for (int x = 0; x < f.width(); ++x) {
                const double dx = x + 0.5 - 0.5 * f.width(), dy = y + 0.5 - 0.5 * f.height();
                c += static_cast<double>(f.at(x, y)) * std::polar(1.0, -spokes * std::atan2(dy, dx));
            }
        return c;
    };
    // The pattern cos(n(φ − a)) has harmonic ∝ exp(−i·n·a): a turn by Δa multiplies it by exp(−i·n·Δa).
    double turns = 0;
    std::complex<double> prev = harmonic(frames[0]);
    for (std::size_t i = 1; i < frames.size(); ++i) {
        const std::complex<double> cur = harmonic(frames[i]);
        turns += -std::arg(cur / prev) / spokes / (2 * std::numbers::pi);
        prev = cur;
    }
    return turns / static_cast<double>(frames.size() - 1) * fps;
}

double energy_fraction_above(const ImageF& img, double cutoff) {
    require_gray(img, "energy_fraction_above");
    cv::Mat f;
    cv::dft(to_mat64(img), f, cv::DFT_COMPLEX_OUTPUT);
    double total = 0, high = 0;
    for (int v = 0; v < f.rows; ++v)
        for (int u = 0; u < f.cols; ++u) {
            if (u == 0 && v == 0) continue;
            const cv::Vec2d z = f.at<cv::Vec2d>(v, u);
            const double e = z[0] * z[0] + z[1] * z[1];
            total += e;
            if (above(u, v, f.cols, f.rows, cutoff)) high += e;
        }
    return total > 0 ? high / total : 0.0;
}

ImageF ideal_lowpass(const ImageF& img, double cutoff) {
    require_gray(img, "ideal_lowpass");
    cv::Mat f;
    cv::dft(to_mat64(img), f, cv::DFT_COMPLEX_OUTPUT);
    for (int v = 0; v < f.rows; ++v)
        for (int u = 0; u < f.cols; ++u)
            if (above(u, v, f.cols, f.rows, cutoff)) f.at<cv::Vec2d>(v, u) = cv::Vec2d(0, 0);
    cv::Mat back, re;
    cv::dft(f, back, cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_COMPLEX_OUTPUT);
    cv::extractChannel(back, re, 0);
    return from_mat64(re);
}

}  // namespace rasterlab::lab4

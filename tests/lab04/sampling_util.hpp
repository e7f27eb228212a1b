#pragma once
// Helpers shared by the Lab 4 sampling-theory tests (public and hidden). The
// references here are written from the definitions, independently of the code
// under test: a brute-force O(N²) DFT, a direct circular convolution, and
// single-bin projections (the DFT at one frequency, O(N)). For large images
// the tests call OpenCV's cv::dft directly, never the lab's functions.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "04_antialiasing/sampling.hpp"
#include "rasterlab/assets.hpp"
#include "rasterlab/cv_bridge.hpp"
#include "rasterlab/image.hpp"
#include "rasterlab/image_io.hpp"

namespace lab4test {

using namespace rasterlab;
using namespace rasterlab::lab4;
using cd = std::complex<double>;
constexpr double kPi = std::numbers::pi;

// A deterministic pseudo-random image in [0, 1) (a 64-bit LCG; no std
// distribution, so the values are the same on every standard library).
inline ImageF random_image(int w, int h, std::uint64_t seed, int channels = 1) {
    ImageF img(w, h, channels);
    std::uint64_t s = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    for (float& v : img.storage()) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        v = static_cast<float>((s >> 40) / 16777216.0);
    }
    return img;
}

// The DFT at one bin (u, v), straight from the definition.
inline cd dft_bin(const ImageF& img, int u, int v) {
    cd sum = 0;
    const int w = img.width(), h = img.height();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            // Reduce the exponent modulo the size first: exact integer phase, no large arguments.
            const double ph = -2.0 * kPi * (static_cast<double>((static_cast<long>(u) * x) % w) / w +
                                            static_cast<double>((static_cast<long>(v) * y) % h) / h);
            sum += static_cast<double>(img.at(x, y)) * std::polar(1.0, ph);
        }
    return sum;
}

// The whole spectrum, brute force: O((W·H)²). For small images only.
inline std::vector<cd> dft_brute(const ImageF& img) {
    std::vector<cd> out(static_cast<std::size_t>(img.width()) * img.height());
    for (int v = 0; v < img.height(); ++v)
        for (int u = 0; u < img.width(); ++u) out[static_cast<std::size_t>(v) * img.width() + u] = dft_bin(img, u, v);
    return out;
}

inline int wrapi(int i, int n) { return ((i % n) + n) % n; }

// Direct circular convolution with the contract's kernel origin ((kw−1)/2, (kh−1)/2).
inline ImageF convolve_direct(const ImageF& img, const ImageF& k) {
    const int w = img.width(), h = img.height(), cx = (k.width() - 1) / 2, cy = (k.height() - 1) / 2;
    ImageF out(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0;
            for (int j = 0; j < k.height(); ++j)
                for (int i = 0; i < k.width(); ++i)
                    s += static_cast<double>(k.at(i, j)) * img.at(wrapi(x - i + cx, w), wrapi(y - j + cy, h));
            out.at(x, y) = static_cast<float>(s);
        }
    return out;
}

// The k×k box as a window sum, straight from the contract's formula (any channels).
inline ImageF box_direct(const ImageF& img, int k) {
    const int w = img.width(), h = img.height();
    ImageF out(w, h, img.channels());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < img.channels(); ++c) {
                double s = 0;
                for (int j = 0; j < k; ++j)
                    for (int i = 0; i < k; ++i) s += img.at(wrapi(x - k / 2 + i, w), wrapi(y - k / 2 + j, h), c);
                out.at(x, y, c) = static_cast<float>(s / (double(k) * k));
            }
    return out;
}

// cos(2π(u·x/W + v·y/H)): a sinusoid that falls exactly on bin (u, v).
inline ImageF sinusoid(int w, int h, int u, int v, double amplitude = 1.0, double offset = 0.0) {
    ImageF img(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            img.at(x, y) = static_cast<float>(offset + amplitude * std::cos(2 * kPi * (double(u) * x / w + double(v) * y / h)));
    return img;
}

// The box's frequency response at f cycles per pixel (a Dirichlet kernel).
inline double box_gain(int k, double f) {
    const double d = std::sin(kPi * f);
    return std::abs(d) < 1e-15 ? 1.0 : std::sin(kPi * k * f) / (k * d);
}

inline double max_abs_diff(const ImageF& a, const ImageF& b) {
    double m = 0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(double(a.data()[i]) - b.data()[i]));
    return m;
}

inline bool all_finite(const ImageF& a) {
    for (float v : a.storage())
        if (!std::isfinite(v)) return false;
    return true;
}

// The share of the AC energy above `cutoff` cycles/pixel along x or y (the
// contract of energy_fraction_above), computed here with cv::dft directly.
inline double energy_above_ref(const ImageF& img, double cutoff) {
    cv::Mat f;
    cv::dft(to_mat(img, CV_64F), f, cv::DFT_COMPLEX_OUTPUT);
    double total = 0, high = 0;
    for (int v = 0; v < f.rows; ++v)
        for (int u = 0; u < f.cols; ++u) {
            if (u == 0 && v == 0) continue;
            const cv::Vec2d z = f.at<cv::Vec2d>(v, u);
            const double e = z[0] * z[0] + z[1] * z[1];
            const int su = u <= f.cols / 2 ? u : u - f.cols, sv = v <= f.rows / 2 ? v : v - f.rows;
            total += e;
            if (std::max(std::abs(su) / double(f.cols), std::abs(sv) / double(f.rows)) > cutoff) high += e;
        }
    return total > 0 ? high / total : 0.0;
}

// Test-side copies of the inputs the figures use, so that no test depends on
// the "given" helpers of the student's sampling.cpp (which a student can edit).
inline ImageF crop_ref(const ImageF& img, int x0, int y0, int w, int h) {
    ImageF out(w, h, img.channels());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < img.channels(); ++c) out.at(x, y, c) = img.at(x0 + x, y0 + y, c);
    return out;
}

// zone_plate's contract: 0.5 + 0.5·cos(π·f_edge·r²/R), R = min(w, h)/2.
inline ImageF zone_plate_ref(int w, int h, double f_edge) {
    ImageF out(w, h, 1);
    const double r_max = 0.5 * std::min(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double dx = x + 0.5 - 0.5 * w, dy = y + 0.5 - 0.5 * h;
            out.at(x, y) = static_cast<float>(0.5 + 0.5 * std::cos(kPi * f_edge * (dx * dx + dy * dy) / r_max));
        }
    return out;
}

// wheel_frame's contract: 0.5 + 0.5·cos(spokes·(φ − angle)) inside r < 0.45·size.
inline ImageF wheel_ref(int size, int spokes, double angle) {
    ImageF out(size, size, 1, 0.0f);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const double dx = x + 0.5 - 0.5 * size, dy = y + 0.5 - 0.5 * size;
            if (std::hypot(dx, dy) < 0.45 * size)
                out.at(x, y) = static_cast<float>(0.5 + 0.5 * std::cos(spokes * (std::atan2(dy, dx) - angle)));
        }
    return out;
}

// The apparent turn per frame from the phase of the spoke harmonic Σ f·e^{−i·n·φ}
// (a turn by Δa multiplies it by e^{−i·n·Δa}), averaged, in turns per second.
inline double rotation_rate_ref(const std::vector<ImageF>& frames, int spokes, double fps) {
    std::vector<cd> h;
    for (const ImageF& f : frames) {
        cd c = 0;
        for (int y = 0; y < f.height(); ++y)
            for (int x = 0; x < f.width(); ++x)
                c += double(f.at(x, y)) *
                     std::polar(1.0, -spokes * std::atan2(y + 0.5 - 0.5 * f.height(), x + 0.5 - 0.5 * f.width()));
        h.push_back(c);
    }
    double turns = 0;
    for (std::size_t i = 1; i < h.size(); ++i) turns += -std::arg(h[i] / h[i - 1]) / spokes / (2 * kPi);
    return turns / static_cast<double>(h.size() - 1) * fps;
}

inline std::string assets_dir() { return rasterlab::assets_dir().string(); }

// The CC0 camera photo (512x512, one grey channel), linear.
inline ImageF load_camera() {
    const ImageF img = rasterlab::read_image(assets_dir() + "/camera.png");
    if (img.channels() == 1) return img;
    ImageF g(img.width(), img.height(), 1);  // (camera.png is grey: this is only a guard)
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) g.at(x, y) = img.at(x, y, 0);
    return g;
}

}  // namespace lab4test

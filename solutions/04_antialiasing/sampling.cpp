// Lab 4, part S — sampling theory (频域, 滤波, 采样): the function bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces every solution block with the student lines after
// it and writes labs/04_antialiasing/sampling.cpp.
// The contract of every function is in labs/04_antialiasing/sampling.hpp.
// The "Given" helpers at the end are not tasks: they are the same in both.
#include "04_antialiasing/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>

#include <opencv2/core.hpp>

#include "rasterlab/error.hpp"

namespace rasterlab::lab4 {

// Helpers for your bodies (not tasks): ImageF ↔ cv::Mat in double, argument checks, wrap-around.
namespace {

// A one-channel ImageF as a CV_64F Mat (a copy; Mat row r = image row r, not flipped).
cv::Mat to_mat64(const ImageF& img) {
    cv::Mat m(img.height(), img.width(), CV_64F);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) m.at<double>(y, x) = img.at(x, y);
    return m;
}

// A CV_64FC1 or CV_64FC2 Mat back to an ImageF with the same channels.
ImageF from_mat64(const cv::Mat& m) {
    const int ch = m.channels();
    ImageF img(m.cols, m.rows, ch);
    for (int y = 0; y < m.rows; ++y) {
        const double* row = m.ptr<double>(y);
        for (int x = 0; x < m.cols; ++x)
            for (int c = 0; c < ch; ++c) img.at(x, y, c) = static_cast<float>(row[x * ch + c]);
    }
    return img;
}

void require_gray(const ImageF& img, const char* where) {
    if (img.empty()) throw InputError(where, "empty image");
    if (img.channels() != 1)
        throw InputError(where, "expected a one-channel image, got " + std::to_string(img.channels()) +
                                    " channels (use to_gray)");
}

// i mod n in [0, n), also for negative i (C++ % truncates toward zero).
[[maybe_unused]] int wrap(int i, int n) {
    const int r = i % n;
    return r < 0 ? r + n : r;
}

// Signed bin of index u in a length-n transform: 0, 1, …, then negative.
int signed_bin(int u, int n) { return u <= n / 2 ? u : u - n; }

bool above(int u, int v, int w, int h, double cutoff) {
    const double fu = std::abs(signed_bin(u, w)) / static_cast<double>(w);
    const double fv = std::abs(signed_bin(v, h)) / static_cast<double>(h);
    return std::max(fu, fv) > cutoff;
}

}  // namespace

ImageF dft2d(const ImageF& img, DftPadding padding) {
    // BEGIN SOLUTION
    require_gray(img, "dft2d");
    cv::Mat src = to_mat64(img);
    if (padding == DftPadding::optimal) {
        const int w = cv::getOptimalDFTSize(img.width()), h = cv::getOptimalDFTSize(img.height());
        const double mean = cv::mean(src)[0];
        cv::Mat padded;
        // Mat rows grow upward in the image (row 0 = bottom), so "bottom" here is the image's top.
        cv::copyMakeBorder(src, padded, 0, h - img.height(), 0, w - img.width(), cv::BORDER_CONSTANT,
                           cv::Scalar(mean));
        src = padded;
    }
    cv::Mat spectrum;
    cv::dft(src, spectrum, cv::DFT_COMPLEX_OUTPUT);
    return from_mat64(spectrum);
    // END SOLUTION
    // STUDENT: // TODO(Lab4.S1): 频域 › Fourier Transform — cv::dft with DFT_COMPLEX_OUTPUT, in double.
    // STUDENT: // optimal: pad to cv::getOptimalDFTSize with the image's mean (cv::copyMakeBorder).
    // STUDENT: throw rasterlab::NotImplemented("lab 4: dft2d");
}

ImageF log_magnitude_centred(const ImageF& spectrum) {
    // BEGIN SOLUTION
    if (spectrum.channels() != 2)
        throw InputError("log_magnitude_centred",
                         "expected a 2-channel complex spectrum, got " + std::to_string(spectrum.channels()) +
                             " channel(s)");
    const int w = spectrum.width(), h = spectrum.height();
    ImageF out(w, h, 1);
    for (int v = 0; v < h; ++v)
        for (int u = 0; u < w; ++u) {
            const double re = spectrum.at(u, v, 0), im = spectrum.at(u, v, 1);
            // Bin (u, v) goes to pixel ((u + W/2) mod W, (v + H/2) mod H): DC to (W/2, H/2).
            out.at((u + w / 2) % w, (v + h / 2) % h) = static_cast<float>(std::log1p(std::hypot(re, im)));
        }
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab4.S2): 滤波 › 频域空间 — log(1 + |F|) (std::log1p), then move bin (0,0) to (W/2, H/2).
    // STUDENT: throw rasterlab::NotImplemented("lab 4: log_magnitude_centred");
}

ImageF sample_image(const ImageF& img, int step, SampleMode mode) {
    // BEGIN SOLUTION
    if (img.empty()) throw InputError("sample_image", "empty image");
    if (step < 1) throw InputError("sample_image", "step must be at least 1, got " + std::to_string(step));
    // An axis of length 1 is not sampled: its step is 1 (a 1×N image is a 1D signal).
    const int sx = img.width() > 1 ? step : 1, sy = img.height() > 1 ? step : 1;
    const int ox = sx / 2, oy = sy / 2;
    if (ox >= img.width() || oy >= img.height())
        throw InputError("sample_image", "step " + std::to_string(step) + " leaves no sample point in a " +
                                             std::to_string(img.width()) + "x" + std::to_string(img.height()) +
                                             " image");
    const int ch = img.channels();
    if (mode == SampleMode::decimate) {
        const int w = (img.width() - ox + sx - 1) / sx, h = (img.height() - oy + sy - 1) / sy;
        ImageF out(w, h, ch);
        for (int j = 0; j < h; ++j)
            for (int i = 0; i < w; ++i)
                for (int c = 0; c < ch; ++c) out.at(i, j, c) = img.at(sx * i + ox, sy * j + oy, c);
        return out;
    }
    ImageF out(img.width(), img.height(), ch, 0.0f);
    const float gain = static_cast<float>(sx) * static_cast<float>(sy);  // the comb's mean is 1
    for (int y = oy; y < img.height(); y += sy)
        for (int x = ox; x < img.width(); x += sx)
            for (int c = 0; c < ch; ++c) out.at(x, y, c) = gain * img.at(x, y, c);
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab4.S3): 采样 › Repeating Frequency Contents — sample points (step·i + step/2, step·j + step/2);
    // STUDENT: // an axis of length 1 is not sampled. impulse_train: g · value there (g = step per sampled axis),
    // STUDENT: // 0 elsewhere, same size; decimate: only the samples, ceil((W − step/2)/step) per sampled axis.
    // STUDENT: throw rasterlab::NotImplemented("lab 4: sample_image");
}

ImageF box_filter(const ImageF& img, int k) {
    // BEGIN SOLUTION
    if (img.empty()) throw InputError("box_filter", "empty image");
    if (k < 1) throw InputError("box_filter", "kernel size k must be at least 1, got " + std::to_string(k));
    const int w = img.width(), h = img.height(), ch = img.channels();
    // Separable: a 1×k average along x, then a k×1 average along y; sums in double.
    std::vector<double> tmp(static_cast<std::size_t>(w) * h * ch);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < ch; ++c) {
                double s = 0;
                for (int i = 0; i < k; ++i) s += img.at(wrap(x - k / 2 + i, w), y, c);
                tmp[(static_cast<std::size_t>(y) * w + x) * ch + c] = s / k;
            }
    ImageF out(w, h, ch);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < ch; ++c) {
                double s = 0;
                for (int j = 0; j < k; ++j) s += tmp[(static_cast<std::size_t>(wrap(y - k / 2 + j, h)) * w + x) * ch + c];
                out.at(x, y, c) = static_cast<float>(s / k);
            }
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab4.S4): 滤波 › Box Filter — the mean of the k×k window starting at (x − k/2, y − k/2),
    // STUDENT: // indices wrapped around the borders (mod W, mod H). Separable is faster than k² per pixel.
    // STUDENT: throw rasterlab::NotImplemented("lab 4: box_filter");
}

ImageF convolve_dft(const ImageF& img, const ImageF& kernel) {
    // BEGIN SOLUTION
    require_gray(img, "convolve_dft");
    if (kernel.empty()) throw InputError("convolve_dft", "empty kernel");
    if (kernel.channels() != 1) throw InputError("convolve_dft", "the kernel must have one channel");
    const int w = img.width(), h = img.height();
    if (kernel.width() > w || kernel.height() > h)
        throw InputError("convolve_dft", "kernel " + std::to_string(kernel.width()) + "x" +
                                             std::to_string(kernel.height()) + " is larger than the image " +
                                             std::to_string(w) + "x" + std::to_string(h));
    const int cx = (kernel.width() - 1) / 2, cy = (kernel.height() - 1) / 2;
    cv::Mat k = cv::Mat::zeros(h, w, CV_64F);
    for (int j = 0; j < kernel.height(); ++j)
        for (int i = 0; i < kernel.width(); ++i) k.at<double>(wrap(j - cy, h), wrap(i - cx, w)) += kernel.at(i, j);
    cv::Mat fi, fk, prod, back;
    cv::dft(to_mat64(img), fi, cv::DFT_COMPLEX_OUTPUT);
    cv::dft(k, fk, cv::DFT_COMPLEX_OUTPUT);
    cv::mulSpectrums(fi, fk, prod, 0);
    cv::dft(prod, back, cv::DFT_INVERSE | cv::DFT_SCALE | cv::DFT_COMPLEX_OUTPUT);
    cv::Mat re;
    cv::extractChannel(back, re, 0);
    return from_mat64(re);
    // END SOLUTION
    // STUDENT: // TODO(Lab4.S5): 滤波 › 卷积定理 — kernel into a W×H image of zeros, origin ((kw−1)/2, (kh−1)/2)
    // STUDENT: // at (0, 0), wrapped; cv::dft both (no padding), cv::mulSpectrums, inverse with DFT_SCALE, real part.
    // STUDENT: throw rasterlab::NotImplemented("lab 4: convolve_dft");
}

double alias_frequency(double f, double fs) {
    // BEGIN SOLUTION
    if (!std::isfinite(f) || !std::isfinite(fs) || !(fs > 0))
        throw InputError("alias_frequency", "need finite f and fs > 0, got f = " + std::to_string(f) +
                                                ", fs = " + std::to_string(fs));
    return f - fs * std::floor(f / fs + 0.5);
    // END SOLUTION
    // STUDENT: // TODO(Lab4.S6): 反走样 › 走样定义 — f and f + n·fs look the same; return the one in [−fs/2, fs/2).
    // STUDENT: throw rasterlab::NotImplemented("lab 4: alias_frequency");
}

// ---------------------------------------------------------------- given helpers

ImageF to_gray(const ImageF& img) {
    if (img.channels() == 1) return img;
    if (img.channels() < 3) throw InputError("to_gray", "expected 1, 3 or 4 channels");
    ImageF out(img.width(), img.height(), 1);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            out.at(x, y) = 0.2126f * img.at(x, y, 0) + 0.7152f * img.at(x, y, 1) + 0.0722f * img.at(x, y, 2);
    return out;
}

ImageF crop(const ImageF& img, int x0, int y0, int w, int h) {
    if (x0 < 0 || y0 < 0 || w < 1 || h < 1 || x0 + w > img.width() || y0 + h > img.height())
        throw InputError("crop", "the block lies outside the image");
    ImageF out(w, h, img.channels());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < img.channels(); ++c) out.at(x, y, c) = img.at(x0 + x, y0 + y, c);
    return out;
}

ImageF enlarge(const ImageF& img, int factor) {
    if (factor < 1) throw InputError("enlarge", "factor must be at least 1");
    ImageF out(img.width() * factor, img.height() * factor, img.channels());
    for (int y = 0; y < out.height(); ++y)
        for (int x = 0; x < out.width(); ++x)
            for (int c = 0; c < img.channels(); ++c) out.at(x, y, c) = img.at(x / factor, y / factor, c);
    return out;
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

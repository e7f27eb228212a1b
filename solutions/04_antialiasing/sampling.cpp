// Lab 4, part S — sampling theory (频域, 滤波, 采样): the function bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces every solution block with the student lines after
// it and writes labs/04_antialiasing/sampling.cpp.
// The contract of every function is in labs/04_antialiasing/sampling.hpp; the
// helpers the bodies use are in sampling_helpers.hpp, the given functions (not
// tasks) in labs/04_antialiasing/sampling_given.cpp.
#include "04_antialiasing/sampling.hpp"
#include "04_antialiasing/sampling_helpers.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/core.hpp>

#include "rasterlab/error.hpp"

namespace rasterlab::lab4 {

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

}  // namespace rasterlab::lab4

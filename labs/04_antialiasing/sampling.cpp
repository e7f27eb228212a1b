// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/04_antialiasing/sampling.cpp instead, never this file.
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
    // TODO(Lab4.S1): 频域 › Fourier Transform — cv::dft with DFT_COMPLEX_OUTPUT, in double.
    // optimal: pad to cv::getOptimalDFTSize with the image's mean (cv::copyMakeBorder).
    throw rasterlab::NotImplemented("lab 4: dft2d");
}

ImageF log_magnitude_centred(const ImageF& spectrum) {
    // TODO(Lab4.S2): 滤波 › 频域空间 — log(1 + |F|) (std::log1p), then move bin (0,0) to (W/2, H/2).
    throw rasterlab::NotImplemented("lab 4: log_magnitude_centred");
}

ImageF sample_image(const ImageF& img, int step, SampleMode mode) {
    // TODO(Lab4.S3): 采样 › Repeating Frequency Contents — sample points (step·i + step/2, step·j + step/2);
    // an axis of length 1 is not sampled. impulse_train: g · value there (g = step per sampled axis),
    // 0 elsewhere, same size; decimate: only the samples, ceil((W − step/2)/step) per sampled axis.
    throw rasterlab::NotImplemented("lab 4: sample_image");
}

ImageF box_filter(const ImageF& img, int k) {
    // TODO(Lab4.S4): 滤波 › Box Filter — the mean of the k×k window starting at (x − k/2, y − k/2),
    // indices wrapped around the borders (mod W, mod H). Separable is faster than k² per pixel.
    throw rasterlab::NotImplemented("lab 4: box_filter");
}

ImageF convolve_dft(const ImageF& img, const ImageF& kernel) {
    // TODO(Lab4.S5): 滤波 › 卷积定理 — kernel into a W×H image of zeros, origin ((kw−1)/2, (kh−1)/2)
    // at (0, 0), wrapped; cv::dft both (no padding), cv::mulSpectrums, inverse with DFT_SCALE, real part.
    throw rasterlab::NotImplemented("lab 4: convolve_dft");
}

double alias_frequency(double f, double fs) {
    // TODO(Lab4.S6): 反走样 › 走样定义 — f and f + n·fs look the same; return the one in [−fs/2, fs/2).
    throw rasterlab::NotImplemented("lab 4: alias_frequency");
}

}  // namespace rasterlab::lab4

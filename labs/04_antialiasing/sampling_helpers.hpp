#pragma once
// Helpers for the bodies of Lab 4's sampling tasks (given; not tasks): an ImageF
// as a cv::Mat in double and back, the one-channel check, wrap-around indices.
#include <string>

#include <opencv2/core.hpp>

#include "rasterlab/cv_bridge.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/image.hpp"

namespace rasterlab::lab4 {

// A one-channel ImageF as a CV_64F Mat (a copy; Mat row r = image row r, not flipped).
inline cv::Mat to_mat64(const ImageF& img) { return to_mat(img, CV_64F); }

// A CV_64FC1 or CV_64FC2 Mat back to an ImageF with the same channels.
inline ImageF from_mat64(const cv::Mat& m) { return image_from_mat(m); }

// InputError(where, …) unless `img` is a non-empty one-channel image.
inline void require_gray(const ImageF& img, const char* where) {
    if (img.empty()) throw InputError(where, "empty image");
    if (img.channels() != 1)
        throw InputError(where, "expected a one-channel image, got " + std::to_string(img.channels()) +
                                    " channels (use to_gray)");
}

// i mod n in [0, n), also for negative i (C++ % truncates toward zero).
inline int wrap(int i, int n) {
    const int r = i % n;
    return r < 0 ? r + n : r;
}

}  // namespace rasterlab::lab4

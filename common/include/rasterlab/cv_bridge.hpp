#pragma once
// rasterlab images as OpenCV matrices: the one bridge between the two (common's
// metrics, Lab 4's DFT and filters). Include it only where OpenCV is linked;
// common's other public headers never mention OpenCV.
//
// Rows are NOT flipped: cv::Mat row r is Image row r (row 0 = bottom). That is
// what per-pixel maths wants (metrics, DFT); only image files care which row is
// the top, and image_io handles that.
#include <algorithm>

#include <opencv2/core.hpp>

#include "rasterlab/image.hpp"

namespace rasterlab {

// A view of the image's memory (no copy) as a CV_32FC(channels) Mat. The const
// overload's view must not be written through.
inline cv::Mat mat_view(const ImageF& img) {
    return cv::Mat(img.height(), img.width(), CV_32FC(img.channels()), const_cast<float*>(img.data()));
}
inline cv::Mat mat_view(ImageF& img) {
    return cv::Mat(img.height(), img.width(), CV_32FC(img.channels()), img.data());
}

// A copy of the image as a Mat of `depth` (CV_32F or CV_64F), channels kept.
inline cv::Mat to_mat(const ImageF& img, int depth = CV_32F) {
    cv::Mat m;
    mat_view(img).convertTo(m, depth);
    return m;
}

// A copy of a Mat of any channel count into an Image (converted to float).
inline ImageF image_from_mat(const cv::Mat& m) {
    cv::Mat f = m;
    if (m.depth() != CV_32F) m.convertTo(f, CV_32F);
    ImageF img(f.cols, f.rows, f.channels());
    const std::size_t row = static_cast<std::size_t>(f.cols) * static_cast<std::size_t>(f.channels());
    for (int y = 0; y < f.rows; ++y) {
        const float* s = f.ptr<float>(y);
        std::copy(s, s + row, img.pixel(0, y));
    }
    return img;
}

}  // namespace rasterlab

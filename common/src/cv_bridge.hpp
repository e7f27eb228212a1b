#pragma once
// Private to common/src: views of rasterlab images as cv::Mat, so OpenCV never
// appears in a public header.
//
// The memory is shared, not copied, and rows are NOT flipped: cv::Mat row r is
// Image row r (row 0 = bottom). That is what per-pixel maths wants (metrics, DFT);
// only image files care which row is the top, and image_io handles that.
#include <algorithm>

#include <opencv2/core.hpp>

#include "rasterlab/image.hpp"

namespace rasterlab::detail {

// A read-only view; the caller must not write through it.
inline cv::Mat mat_view(const ImageF& img) {
    return cv::Mat(img.height(), img.width(), CV_32FC(img.channels()),
                   const_cast<float*>(img.data()));
}

inline cv::Mat mat_view(ImageF& img) {
    return cv::Mat(img.height(), img.width(), CV_32FC(img.channels()), img.data());
}

// A copy of a CV_32F Mat of any channel count into an Image.
inline ImageF image_from_mat(const cv::Mat& m) {
    CV_Assert(m.depth() == CV_32F);
    ImageF img(m.cols, m.rows, m.channels());
    const std::size_t row = static_cast<std::size_t>(m.cols) * m.channels();
    for (int y = 0; y < m.rows; ++y) {
        const float* s = m.ptr<float>(y);
        std::copy(s, s + row, img.pixel(0, y));
    }
    return img;
}

}  // namespace rasterlab::detail

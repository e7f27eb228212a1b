#pragma once
// rasterlab images as OpenCV matrices: the one bridge between the two (common's
// metrics, Lab 4's DFT, filters and given functions, and the tests that check
// code against OpenCV). Include it only where OpenCV is linked; common's other
// public headers never mention OpenCV.
//
// Rows are NOT flipped: cv::Mat row r is Image row r, and Image row 0 is the
// BOTTOM row of the picture, so a bridged Mat is the picture upside down as
// OpenCV sees it (its row 0 is the top). That is what per-pixel maths wants
// (metrics, DFT, filters, resampling: y0 of a crop is a Mat row, "bottom" of
// cv::copyMakeBorder is the picture's top); only image files and text drawing
// care which row is the top (image_io writes rows top first; a caller that
// needs OpenCV's orientation does cv::flip(m, m, 0) itself). Channels keep
// their order (RGB(A), not OpenCV's BGR).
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

// A copy of a Mat of any depth and channel count into an Image (converted to
// float with cv::Mat::convertTo, i.e. a plain cast; a ROI is fine).
inline ImageF image_from_mat(const cv::Mat& m) {
    ImageF img(m.cols, m.rows, m.channels());
    cv::Mat dst = mat_view(img);  // the right size and type: convertTo writes into img
    m.convertTo(dst, CV_32F);
    return img;
}

}  // namespace rasterlab

// rasterlab/cv_bridge.hpp, the one ImageF <-> cv::Mat bridge: rows are not
// flipped (Mat row r = Image row r, row 0 the bottom), the view shares memory,
// copies are exact. And the OpenCV calls Lab 4's given to_gray, crop and
// enlarge are made of (labs/04_antialiasing/sampling_given.cpp), each against
// values written out by hand: cv::transform's Rec. 709 grey of a 2x2 image
// (and why not cv::cvtColor), a ROI's exact pixels, cv::resize INTER_NEAREST as
// pixel replication.
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "support/catch.hpp"
#include "rasterlab/cv_bridge.hpp"

using namespace rasterlab;

namespace {

// w x h x ch with value 100·y + 10·x + c at (x, y, c): every pixel says where it is.
ImageF coded_image(int w, int h, int ch) {
    ImageF img(w, h, ch);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < ch; ++c) img.at(x, y, c) = static_cast<float>(100 * y + 10 * x + c);
    return img;
}

bool same_image(const ImageF& a, const ImageF& b) {
    return a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels() &&
           a.storage() == b.storage();
}

}  // namespace

TEST_CASE("common.cv_bridge.rows_not_flipped", "[common]") {
    ImageF img = coded_image(3, 2, 2);
    cv::Mat v = mat_view(img);
    REQUIRE(v.rows == 2);
    REQUIRE(v.cols == 3);
    REQUIRE(v.type() == CV_32FC2);
    CHECK(v.data == reinterpret_cast<const uchar*>(img.data()));  // a view, no copy
    // Mat row 0 is Image row 0, the bottom row.
    CHECK(v.at<cv::Vec2f>(0, 2) == cv::Vec2f(20, 21));
    CHECK(v.at<cv::Vec2f>(1, 0) == cv::Vec2f(100, 101));
    v.at<cv::Vec2f>(1, 2)[1] = -1.0f;  // writes through
    CHECK(img.at(2, 1, 1) == -1.0f);
}

TEST_CASE("common.cv_bridge.copies_are_exact", "[common]") {
    ImageF img = coded_image(4, 3, 3);
    img.at(1, 1, 2) = 0.1f;  // not a small integer: a double round trip keeps it
    const cv::Mat d = to_mat(img, CV_64F);
    REQUIRE(d.type() == CV_64FC3);
    CHECK(d.at<cv::Vec3d>(2, 3)[1] == 231.0);
    CHECK(d.at<cv::Vec3d>(1, 1)[2] == static_cast<double>(0.1f));
    CHECK(same_image(image_from_mat(d), img));
    CHECK(same_image(image_from_mat(to_mat(img)), img));

    // Other depths and channel counts: 8-bit, and a 2-channel double (a spectrum).
    cv::Mat b(1, 2, CV_8UC3, cv::Scalar(1, 2, 255));
    const ImageF fb = image_from_mat(b);
    REQUIRE(fb.channels() == 3);
    CHECK(fb.at(1, 0, 0) == 1.0f);
    CHECK(fb.at(1, 0, 2) == 255.0f);
    cv::Mat z(2, 1, CV_64FC2, cv::Scalar(0.5, -2.0));
    const ImageF fz = image_from_mat(z);
    REQUIRE(fz.channels() == 2);
    CHECK(fz.at(0, 1, 0) == 0.5f);
    CHECK(fz.at(0, 1, 1) == -2.0f);
    CHECK(image_from_mat(cv::Mat()).empty());
}

TEST_CASE("common.cv_bridge.gray_rec709_not_cvtcolor", "[common]") {
    // A 2x2 RGB image: red, green / blue, (0.5, 0.25, 1). Grey = 0.2126 R + 0.7152 G + 0.0722 B.
    ImageF img(2, 2, 3, 0.0f);
    img.at(0, 0, 0) = 1.0f;
    img.at(1, 0, 1) = 1.0f;
    img.at(0, 1, 2) = 1.0f;
    img.at(1, 1, 0) = 0.5f;
    img.at(1, 1, 1) = 0.25f;
    img.at(1, 1, 2) = 1.0f;
    cv::Mat out;
    cv::transform(mat_view(img), out, cv::Matx<float, 1, 3>(0.2126f, 0.7152f, 0.0722f));
    const ImageF g = image_from_mat(out);
    REQUIRE(g.channels() == 1);
    CHECK(g.at(0, 0) == 0.2126f);  // one weight times 1, the rest times 0: exact
    CHECK(g.at(1, 0) == 0.7152f);
    CHECK(g.at(0, 1) == 0.0722f);
    CHECK(g.at(1, 1) == Approx(0.1063 + 0.1788 + 0.0722).margin(1e-6));
    // RGBA: the alpha channel weighs nothing.
    ImageF rgba(1, 1, 4, 1.0f);
    rgba.at(0, 0, 3) = 123.0f;
    cv::transform(mat_view(rgba), out, cv::Matx<float, 1, 4>(0.2126f, 0.7152f, 0.0722f, 0.0f));
    CHECK(out.at<float>(0, 0) == Approx(1.0).margin(1e-6));

    // Why not cv::cvtColor: its RGB2GRAY weights are Rec. 601's (0.299, 0.587, 0.114),
    // for gamma-encoded video, not linear light's.
    cv::cvtColor(mat_view(img), out, cv::COLOR_RGB2GRAY);
    CHECK(out.at<float>(0, 0) == Approx(0.299).margin(1e-6));
    CHECK(out.at<float>(0, 1) == Approx(0.587).margin(1e-6));
    CHECK(out.at<float>(1, 0) == Approx(0.114).margin(1e-6));
}

TEST_CASE("common.cv_bridge.crop_is_a_roi", "[common]") {
    const ImageF img = coded_image(5, 4, 2);
    // The 2x3 block whose bottom-left pixel is (1, 1): a ROI at Mat row 1, no flip.
    const ImageF c = image_from_mat(mat_view(img)(cv::Rect(1, 1, 2, 3)));
    REQUIRE(c.width() == 2);
    REQUIRE(c.height() == 3);
    for (int y = 0; y < 3; ++y)
        for (int x = 0; x < 2; ++x)
            for (int ch = 0; ch < 2; ++ch) {
                INFO("crop pixel (" << x << ", " << y << "), channel " << ch);
                CHECK(c.at(x, y, ch) == static_cast<float>(100 * (y + 1) + 10 * (x + 1) + ch));
            }
}

TEST_CASE("common.cv_bridge.enlarge_is_pixel_replication", "[common]") {
    // cv::resize INTER_NEAREST by an integer factor k: output (x, y) = input (x / k, y / k).
    for (const int w : {1, 2, 3, 7, 64, 299, 640})
        for (const int k : {1, 2, 3, 4, 5, 8, 10, 12, 16, 23, 24, 31, 32, 48}) {
            INFO("width " << w << ", factor " << k);
            const ImageF img = coded_image(w, 3, 2);
            cv::Mat out;
            cv::resize(mat_view(img), out, cv::Size(w * k, 3 * k), 0, 0, cv::INTER_NEAREST);
            const ImageF e = image_from_mat(out);
            REQUIRE(e.width() == w * k);
            REQUIRE(e.height() == 3 * k);
            ImageF expected(w * k, 3 * k, 2);
            for (int y = 0; y < 3 * k; ++y)
                for (int x = 0; x < w * k; ++x)
                    for (int ch = 0; ch < 2; ++ch) expected.at(x, y, ch) = img.at(x / k, y / k, ch);
            CHECK(same_image(e, expected));
        }
}

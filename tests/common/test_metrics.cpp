// Image metrics against analysis and against OpenCV called directly, and the
// test-support comparison that every image test uses.
#include "support/catch.hpp"

#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/quality/qualityssim.hpp>

#include "rasterlab/cv_bridge.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/metrics.hpp"
#include "support/support.hpp"

using namespace rasterlab;
namespace fs = std::filesystem;

namespace {

// Deterministic noise in [0, 1] on a 1/256 grid (so adding 1/8 is exact in float).
ImageF grid_noise(int w, int h, int ch, unsigned seed) {
    ImageF img(w, h, ch);
    unsigned s = seed;
    for (float& v : img.storage()) {
        s = s * 1664525u + 1013904223u;
        v = static_cast<float>((s >> 24) % 224) / 256.0f;  // <= 0.875, room for +1/8
    }
    return img;
}

// Wang et al. 2004 SSIM, range L = 1, written out here with OpenCV primitives in double.
double wang_ssim(const cv::Mat& a1, const cv::Mat& b1) {
    cv::Mat a, b;
    a1.convertTo(a, CV_64F);
    b1.convertTo(b, CV_64F);
    const double C1 = 0.01 * 0.01, C2 = 0.03 * 0.03;
    auto blur = [](const cv::Mat& m) {
        cv::Mat r;
        cv::GaussianBlur(m, r, cv::Size(11, 11), 1.5);
        return r;
    };
    const cv::Mat mu_a = blur(a), mu_b = blur(b);
    const cv::Mat s_aa = blur(a.mul(a)) - mu_a.mul(mu_a);
    const cv::Mat s_bb = blur(b.mul(b)) - mu_b.mul(mu_b);
    const cv::Mat s_ab = blur(a.mul(b)) - mu_a.mul(mu_b);
    const cv::Mat num = (2 * mu_a.mul(mu_b) + C1).mul(2 * s_ab + C2);
    const cv::Mat den = (mu_a.mul(mu_a) + mu_b.mul(mu_b) + C1).mul(s_aa + s_bb + C2);
    cv::Mat map;
    cv::divide(num, den, map);
    return cv::mean(map)[0];
}

}  // namespace

TEST_CASE("common.metrics.constant_offset", "[common]") {
    const ImageF a = grid_noise(37, 23, 3, 1);
    ImageF b = a;
    const float d = 0.125f;
    for (float& v : b.storage()) v += d;
    CHECK(rmse(a, b) == Approx(0.125).margin(1e-12));
    CHECK(max_abs_error(a, b) == 0.125);
    // PSNR = 20 log10(1 / 0.125) = 20 log10 8 = 18.0618 dB
    CHECK(psnr(a, b) == Approx(18.061800).margin(1e-5));
    CHECK(psnr(a, b, 2.0) == Approx(20.0 * std::log10(2.0 / 0.125)).margin(1e-9));
    CHECK(rmse(a, b) == rmse(b, a));
}

TEST_CASE("common.metrics.hand_pair", "[common]") {
    ImageF a(2, 2, 1, 0.0f), b(2, 2, 1, 0.0f);
    b.at(0, 0) = 0.5f;
    b.at(1, 1) = -0.5f;
    // sqrt((0.25 + 0.25) / 4) = sqrt(0.125)
    CHECK(rmse(a, b) == Approx(std::sqrt(0.125)).margin(1e-12));
    CHECK(max_abs_error(a, b) == 0.5);
    CHECK(psnr(a, b) == Approx(20.0 * std::log10(1.0 / std::sqrt(0.125))).margin(1e-9));
}

TEST_CASE("common.metrics.identical", "[common]") {
    const ImageF a = grid_noise(40, 30, 3, 7);
    CHECK(rmse(a, a) == 0.0);
    CHECK(max_abs_error(a, a) == 0.0);
    CHECK(std::isinf(psnr(a, a)));
    CHECK(psnr(a, a) > 0);
    CHECK(ssim(a, a) == Approx(1.0).margin(1e-6));
    CHECK(fraction_over(a, a, 0.0f) == 0.0);
}

TEST_CASE("common.metrics.ssim.matches_opencv", "[common]") {
    const ImageF a = grid_noise(64, 48, 3, 3);
    ImageF b = a;
    cv::RNG rng(12345);
    for (float& v : b.storage()) v = std::clamp(v + static_cast<float>(rng.gaussian(0.05)), 0.0f, 1.0f);

    // OpenCV's quality module called directly: its constants are for 8-bit range,
    // so feed it 0..255 per channel.
    std::vector<cv::Mat> ca, cb;
    cv::split(to_mat(a), ca);
    cv::split(to_mat(b), cb);
    double cv_sum = 0, wang_sum = 0;
    for (int c = 0; c < 3; ++c) {
        cv_sum += cv::quality::QualitySSIM::compute(ca[c] * 255.0, cb[c] * 255.0, cv::noArray())[0];
        wang_sum += wang_ssim(ca[c], cb[c]);
    }
    const double s = ssim(a, b);
    CHECK(s == Approx(cv_sum / 3).margin(1e-5));
    CHECK(s == Approx(wang_sum / 3).margin(1e-4));
    CHECK(s < 0.99);
    CHECK(s > 0.0);
    CHECK(ssim(b, a) == Approx(s).margin(1e-6));  // symmetric
}

TEST_CASE("common.metrics.fraction_over.hand_pair", "[common]") {
    ImageF a(4, 1, 3, 0.5f), b(4, 1, 3, 0.5f);
    b.at(1, 0, 2) = 0.505f;             // one channel over 0.004
    b.at(2, 0, 0) = 0.5f + 0.00390625f;  // exactly at a threshold of 2^-8: not over
    b.at(3, 0, 0) = 0.75f;              // two channels over: the pixel counts once
    b.at(3, 0, 1) = 0.25f;
    CHECK(fraction_over(a, b, 0.004f) == 0.5);
    CHECK(fraction_over(a, b, 0.00390625f) == 0.5);
    CHECK(fraction_over(a, b, 0.0039f) == 0.75);
    CHECK(fraction_over(a, b, 0.3f) == 0.0);
}

TEST_CASE("common.metrics.compare_images.idiff_rule", "[common]") {
    const ImageF expected(100, 100, 3, 0.25f);
    ImageF actual = expected;
    actual.at(10, 10, 0) = 0.3f;
    actual.at(20, 20, 1) = 0.3f;
    // 2 of 10000 pixels = 0.02 % = the default allowance: pass.
    ImageDiff d = compare_images(actual, expected);
    CHECK(d.fraction_over == Approx(0.0002));
    CHECK(d.pass);
    CHECK(d.threshold == 0.004f);
    CHECK(d.summary().find("PASS") != std::string::npos);
    actual.at(30, 30, 2) = 0.3f;
    d = compare_images(actual, expected);
    CHECK_FALSE(d.pass);
    CHECK(d.max_abs == Approx(0.05).margin(1e-7));
    const std::string s = d.summary();
    CHECK(s.find("FAIL") != std::string::npos);
    CHECK(s.find("PSNR") != std::string::npos);
    CHECK(s.find("SSIM") != std::string::npos);
    // A larger threshold forgives the differences.
    CHECK(compare_images(actual, expected, 0.06f).pass);
}

TEST_CASE("common.metrics.size_mismatch_throws", "[common][extreme]") {
    const ImageF a(3, 2, 1), b(2, 3, 1), c(3, 2, 3);
    try {
        (void)compare_images(a, b);
        FAIL("no exception");
    } catch (const Error& e) {
        const std::string w = e.what();
        CHECK(w.find("3x2x1") != std::string::npos);
        CHECK(w.find("2x3x1") != std::string::npos);
    }
    CHECK_THROWS_AS(rmse(a, c), Error);
    CHECK_THROWS_AS(ssim(a, b), Error);
    CHECK_THROWS_AS(fraction_over(a, c, 0.1f), Error);
    CHECK_THROWS_AS(max_abs_error(a, b), Error);
}

TEST_CASE("common.metrics.non_finite_is_never_ignored", "[common][extreme]") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    const ImageF ref(10, 10, 3, 0.5f);
    ImageF a = ref;
    a.at(4, 4, 1) = nan;
    CHECK(std::isinf(max_abs_error(a, ref)));
    CHECK(std::isinf(rmse(a, ref)));
    CHECK(psnr(a, ref) == -std::numeric_limits<double>::infinity());
    CHECK(std::isnan(ssim(a, ref)));
    CHECK(fraction_over(a, ref, 1e30f) == Approx(0.01));
    // NaN against NaN is still a difference: a reference must not hold NaN.
    CHECK(fraction_over(a, a, 1e30f) == Approx(0.01));
    // With no allowance, one NaN pixel fails even under a huge threshold.
    CHECK_FALSE(compare_images(a, ref, 1e30f, 0.0).pass);
    // Equal infinities are equal; inf against a finite value is an infinite difference.
    ImageF i1 = ref, i2 = ref;
    i1.at(0, 0, 0) = inf;
    i2.at(0, 0, 0) = inf;
    CHECK(max_abs_error(i1, i2) == 0.0);
    CHECK(std::isinf(max_abs_error(i1, ref)));
    i2.at(0, 0, 0) = -inf;
    CHECK(std::isinf(max_abs_error(i1, i2)));
}

TEST_CASE("common.metrics.one_pixel_and_empty", "[common][extreme]") {
    ImageF a(1, 1, 3, 0.5f), b(1, 1, 3, 0.5f);
    CHECK(ssim(a, b) == Approx(1.0).margin(1e-6));
    b.at(0, 0, 0) = 0.75f;
    CHECK(rmse(a, b) == Approx(0.25 / std::sqrt(3.0)).margin(1e-9));
    CHECK(fraction_over(a, b, 0.1f) == 1.0);
    CHECK(std::isfinite(ssim(a, b)));
    const ImageF e1, e2;
    CHECK(rmse(e1, e2) == 0.0);
    CHECK(max_abs_error(e1, e2) == 0.0);
    CHECK(std::isinf(psnr(e1, e2)));
    CHECK(ssim(e1, e2) == 1.0);
    CHECK(fraction_over(e1, e2, 0.0f) == 0.0);
    CHECK(compare_images(e1, e2).pass);
    CHECK(compare_images(ImageF(0, 4, 3), ImageF(0, 4, 3)).pass);
}

TEST_CASE("common.test_support.images_match", "[common]") {
    const ImageF expected = grid_noise(16, 8, 3, 5);
    REQUIRE_IMAGES_MATCH(expected, expected, 0.0f, 0.0);
    ImageF actual = expected;
    actual.at(3, 2, 1) += 0.5f;
    const test::ImageMatch m = test::images_match(actual, expected, 0.004f, 0.0, "probe");
    CHECK_FALSE(m.ok);
    INFO(m.message);
    CHECK(m.message.find("PSNR") != std::string::npos);
    CHECK(m.message.find("SSIM") != std::string::npos);
    CHECK(m.message.find("0.004") != std::string::npos);
    // The three pictures are in the scratch dir, and the diff marks the bad pixel red.
    const fs::path dir = test::scratch_dir("images/common.test_support.images_match");
    for (const char* suffix : {"_actual.png", "_expected.png", "_diff.png"})
        CHECK(fs::exists(dir / (std::string("probe") + suffix)));
    const ImageF diff = read_image(dir / "probe_diff.png");
    CHECK(diff.at(3, 2, 0) == 1.0f);
    CHECK(diff.at(3, 2, 1) == 0.0f);
    CHECK(diff.at(0, 0, 0) == 0.0f);
    // A size mismatch is a failed match with both sizes, not an exception.
    const test::ImageMatch s = test::images_match(ImageF(2, 2, 3), ImageF(3, 2, 3), 0.1f, 0.0);
    CHECK_FALSE(s.ok);
    CHECK(s.message.find("3x2x3") != std::string::npos);
}

TEST_CASE("common.test_support.scratch_dir", "[common]") {
    const fs::path d = test::scratch_dir("common/scratch_probe/nested");
    CHECK(fs::is_directory(d));
    if (const char* env = std::getenv("RASTERLAB_SCRATCH"))
        CHECK(d.string().rfind(env, 0) == 0);  // under $RASTERLAB_SCRATCH
}

#pragma once
// Helpers shared by every test executable.
//
//  * scratch_dir(sub): a directory for files a test writes, $RASTERLAB_SCRATCH/sub
//    (ctest sets the variable; otherwise <system temp>/rasterlab-scratch/sub). Created.
//  * REQUIRE_IMAGES_MATCH / CHECK_IMAGES_MATCH: idiff-style comparison (fail when
//    more than max_fraction of the pixels differ by more than threshold in some
//    channel). On failure the message states the rule, max abs, RMSE, PSNR and SSIM,
//    and actual/expected/diff PNGs are written to scratch_dir("images/<test name>").
//  * Image reports for the grader: when $RASTERLAB_IMAGE_REPORT_DIR is set (the
//    autograder sets it for each test process), every failed image comparison also
//    writes there NNN.json + NNN_student.png, NNN_reference.png, NNN_diff.png (see
//    write_image_report and grader/README.md, "Image reports and hints").
#include <filesystem>
#include <string>
#include <vector>

#include "support/catch.hpp"

#include "rasterlab/image.hpp"
#include "rasterlab/scene.hpp"

// An inline namespace: tests may write rasterlab::test::scratch_dir, or plain
// scratch_dir after `using namespace rasterlab;`.
namespace rasterlab {
inline namespace test {

std::filesystem::path scratch_dir(const std::string& sub);

struct ImageMatch {
    bool ok = false;
    std::string message;  // the ImageDiff summary, plus where the PNGs went on failure
};

// `label` names the files written on failure (e.g. the expression compared).
ImageMatch images_match(const ImageF& actual, const ImageF& expected, float threshold,
                        double max_fraction, const std::string& label = "image");

// A visual diff: grey = max channel difference / (2 * threshold), clamped; pixels over
// the threshold (or non-finite) are drawn red. Linear RGB, same size as the inputs.
ImageF diff_image(const ImageF& actual, const ImageF& expected, float threshold);

// The folder named by $RASTERLAB_IMAGE_REPORT_DIR (the grader's, one per test process);
// else $RASTERLAB_IMAGE_REPORT_ROOT/<test name> (./lab test's, one per test case);
// empty when neither is set.
std::filesystem::path image_report_dir();

// What the grader shows beside a failed image comparison.
struct ImageReport {
    std::string label;        // what was compared (the expression, or a golden file name)
    std::string metric;       // e.g. "fraction of pixels over threshold", "pixels different"
    double value = 0;         // the metric's value for this image
    double threshold = 0;     // per-channel threshold of the comparison
    double limit = 0;         // the largest value of the metric that passes
    std::string summary;      // one line (ImageDiff::summary() or similar)
};

// Writes a report of one failed comparison into image_report_dir() (nothing when
// it is not set; never throws). Images: 8-bit sRGB codes, row 0 = bottom, as in
// Image8; the floating-point overload encodes linear colour with to_srgb8.
void write_image_report(const ImageReport& r, const Image8& student, const Image8& reference);
void write_image_report(const ImageReport& r, const ImageF& student, const ImageF& reference);

// A known-wrong variant of the reference that a test can render itself (a mistake
// that cannot be made from the final image, e.g. an inverted depth test); written
// next to the next report as NNN_variant_<mistake>.png. `mistake` must be a key of
// grader/hints.py's RENDERED table. Nothing when no report is requested.
void offer_mistake_variant(const std::string& mistake, const ImageF& image);

// A picture of a label map (e.g. which triangle is visible at each pixel) for image
// reports: label i ≥ 0 gets a distinct colour, -1 black, any other negative grey.
// labels[y * w + x] is pixel (x, y); row 0 = bottom, as in ImageF.
ImageF label_image(const std::vector<int>& labels, int w, int h);

}  // namespace test
}  // namespace rasterlab

#define RASTERLAB_IMAGES_MATCH_(MACRO, actual, expected, threshold, max_fraction)            \
    do {                                                                                     \
        const ::rasterlab::test::ImageMatch rasterlab_match_ = ::rasterlab::test::images_match( \
            (actual), (expected), (threshold), (max_fraction), #actual);                     \
        INFO(rasterlab_match_.message);                                                      \
        MACRO(rasterlab_match_.ok);                                                          \
    } while (false)

// The enums of common/ that tests compare print by name in a failure message
// ("mask == blend", not "1 == 2"). A lab's enums are registered in the helper header of
// its tests (tests/labNN/labNN_util.hpp); a test that compares an enum includes the
// header that registers it.
CATCH_REGISTER_ENUM(rasterlab::Wrap, rasterlab::Wrap::repeat, rasterlab::Wrap::clamp_to_edge,
                    rasterlab::Wrap::mirrored_repeat)
CATCH_REGISTER_ENUM(rasterlab::Filter, rasterlab::Filter::unset, rasterlab::Filter::nearest, rasterlab::Filter::linear,
                    rasterlab::Filter::nearest_mipmap_nearest, rasterlab::Filter::linear_mipmap_nearest,
                    rasterlab::Filter::nearest_mipmap_linear, rasterlab::Filter::linear_mipmap_linear)
CATCH_REGISTER_ENUM(rasterlab::AlphaMode, rasterlab::AlphaMode::opaque, rasterlab::AlphaMode::mask,
                    rasterlab::AlphaMode::blend)
CATCH_REGISTER_ENUM(rasterlab::Camera::Type, rasterlab::Camera::Type::perspective,
                    rasterlab::Camera::Type::orthographic)
CATCH_REGISTER_ENUM(rasterlab::Light::Type, rasterlab::Light::Type::directional, rasterlab::Light::Type::point,
                    rasterlab::Light::Type::spot)

#define REQUIRE_IMAGES_MATCH(actual, expected, threshold, max_fraction) \
    RASTERLAB_IMAGES_MATCH_(REQUIRE, actual, expected, threshold, max_fraction)
#define CHECK_IMAGES_MATCH(actual, expected, threshold, max_fraction) \
    RASTERLAB_IMAGES_MATCH_(CHECK, actual, expected, threshold, max_fraction)

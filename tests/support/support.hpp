#pragma once
// Helpers shared by every test executable.
//
//  * scratch_dir(sub): a directory for files a test writes, $RASTERLAB_SCRATCH/sub
//    (ctest sets the variable; otherwise <system temp>/rasterlab-scratch/sub). Created.
//  * REQUIRE_IMAGES_MATCH / CHECK_IMAGES_MATCH: idiff-style comparison (fail when
//    more than max_fraction of the pixels differ by more than threshold in some
//    channel). On failure the message states the rule, max abs, RMSE, PSNR and SSIM,
//    and actual/expected/diff PNGs are written to scratch_dir("images/<test name>").
#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "rasterlab/image.hpp"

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

}  // namespace test
}  // namespace rasterlab

#define RASTERLAB_IMAGES_MATCH_(MACRO, actual, expected, threshold, max_fraction)            \
    do {                                                                                     \
        const ::rasterlab::test::ImageMatch rasterlab_match_ = ::rasterlab::test::images_match( \
            (actual), (expected), (threshold), (max_fraction), #actual);                     \
        INFO(rasterlab_match_.message);                                                      \
        MACRO(rasterlab_match_.ok);                                                          \
    } while (false)

#define REQUIRE_IMAGES_MATCH(actual, expected, threshold, max_fraction) \
    RASTERLAB_IMAGES_MATCH_(REQUIRE, actual, expected, threshold, max_fraction)
#define CHECK_IMAGES_MATCH(actual, expected, threshold, max_fraction) \
    RASTERLAB_IMAGES_MATCH_(CHECK, actual, expected, threshold, max_fraction)

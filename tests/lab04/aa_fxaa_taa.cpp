// Lab4.T4 FXAA on hand-made images (values worked out by hand from the
// contract's steps), its stated NaN behaviour, and Lab4.T5c the TAA history.
#include "support/catch.hpp"

#include <cmath>
#include <limits>

#include "aa_util.hpp"

using namespace aatest;

namespace {
ImageF filled(int w, int h, glm::vec4 c) {
    ImageF img(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 4; ++k) img.at(x, y, k) = c[k];
    return img;
}
// 9x9 black, white where x >= 4 and y >= 5: a horizontal edge (rows 4|5) that
// ends at a corner (4, 5), and a vertical edge (columns 3|4) above it.
ImageF corner_image() {
    ImageF img = filled(9, 9, {0, 0, 0, 1});
    for (int y = 5; y < 9; ++y)
        for (int x = 4; x < 9; ++x)
            for (int k = 0; k < 3; ++k) img.at(x, y, k) = 1.0f;
    return img;
}
}  // namespace

TEST_CASE("lab4.aa.fxaa.flat_and_straight", "[lab04][points:1]") {
    const ImageF flat = filled(13, 7, {0.3f, 0.6f, 0.1f, 1.0f});
    CHECK(fxaa(flat) == flat);
    // A straight vertical step is not aliased: without the sub-pixel blend, unchanged.
    ImageF step = filled(16, 10, {0, 0, 0, 1});
    for (int y = 0; y < 10; ++y)
        for (int x = 8; x < 16; ++x)
            for (int k = 0; k < 3; ++k) step.at(x, y, k) = 1.0f;
    FxaaSettings no_sub;
    no_sub.subpix = 0.0f;
    CHECK(fxaa(step, no_sub) == step);
    CHECK_THROWS_AS(fxaa(ImageF(4, 4, 3)), InputError);
}

TEST_CASE("lab4.aa.fxaa.staircase", "[lab04][points:2]") {
    // The contract's steps by hand (default settings: 8 steps, 1,1,1,1,1,2,2,2 → 11 px):
    //  (4,5) white corner: horizontal edge (horz = vert = 3/4: a tie is horizontal),
    //        side S, the search ends 1 px to the left (luma 0) and runs 11 px to the
    //        right; the near end is on the other side of `local` from M: good,
    //        off_edge = 1/2 − 1/12 = 5/12 > off_sub → 1 − 5/12 = 7/12.
    //  (6,5) white, on the edge: ends 3 px left, 11 right: off_edge = 1/2 − 3/14 → 5/7.
    //  (4,4) black below the corner: near end on M's side → no edge blend; only
    //        the sub-pixel blend t = 1/4: (t²(3 − 2t))²·3/4 = 0.018310546875.
    const ImageF in = corner_image();
    const ImageF out = fxaa(in);
    for (int k = 0; k < 3; ++k) {
        INFO("channel " << k);
        CHECK(out.at(4, 5, k) == Approx(7.0 / 12.0).margin(1e-5));
        CHECK(out.at(6, 5, k) == Approx(5.0 / 7.0).margin(1e-5));
        CHECK(out.at(4, 4, k) == Approx(0.018310546875).margin(1e-5));
    }
    CHECK(out.at(4, 5, 3) == 1.0f);     // alpha blends too (1 with 1)
    CHECK(out.at(1, 1, 0) == 0.0f);     // far from any edge: untouched
    CHECK(out.at(7, 7, 0) == 1.0f);
    // On the scenes, FXAA moves the picture towards the exact coverage.
    for (const AaScene& s : {starburst_scene(), objects_scene()}) {
        INFO(s.name);
        const Reference ref = opencv_scene_reference(s);
        CHECK(scene_error(find_method("fxaa"), s, ref).rmse < 0.75 * scene_error(find_method("none"), s, ref).rmse);
    }
}

TEST_CASE("lab4.aa.fxaa.nan_pixels", "[lab04][points:2][extreme]") {
    // Stated behaviour: a pixel with a non-finite luma in its 3x3 neighbourhood
    // is copied unchanged, and non-finite lumas end searches: NaN stays where it
    // is, never spreads, never throws.
    ImageF in = corner_image();
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    in.at(6, 5, 0) = nan;  // on the edge
    in.at(2, 6, 1) = inf;
    ImageF out;
    REQUIRE_NOTHROW(out = fxaa(in));
    CHECK(std::isnan(out.at(6, 5, 0)));
    CHECK(std::isinf(out.at(2, 6, 1)));
    int non_finite = 0;
    for (int y = 0; y < 9; ++y)
        for (int x = 0; x < 9; ++x)
            for (int k = 0; k < 4; ++k) non_finite += !std::isfinite(out.at(x, y, k));
    CHECK(non_finite == 2);
    // Neighbours of the NaN are copied unchanged (they would have been blended).
    CHECK(out.at(5, 5, 0) == in.at(5, 5, 0));
    CHECK(out.at(7, 4, 0) == in.at(7, 4, 0));
    // A whole image of NaN, a 1x1 and a 1xN image: no crash, same size.
    const ImageF all_nan = filled(5, 4, {nan, nan, nan, nan});
    CHECK(fxaa(all_nan).width() == 5);
    const ImageF one = filled(1, 1, {0.5f, 0.5f, 0.5f, 1});
    CHECK(fxaa(one) == one);
    ImageF column = filled(1, 9, {0, 0, 0, 1});
    column.at(0, 4, 0) = 1.0f;
    const ImageF col = fxaa(column);
    CHECK(col.height() == 9);
    for (int y = 0; y < 9; ++y) {
        INFO("pixel (0, " << y << ")");
        CHECK(std::isfinite(col.at(0, y, 0)));
    }
}

TEST_CASE("lab4.aa.taa.accumulate", "[lab04][points:1]") {
    ImageF history = filled(3, 2, {9, 9, 9, 9});
    taa_accumulate(history, filled(3, 2, {0.25f, 0.5f, 1, 1}), 0);  // frame 0 copies
    CHECK(history == filled(3, 2, {0.25f, 0.5f, 1, 1}));
    taa_accumulate(history, filled(3, 2, {0.75f, 0.5f, 0, 1}), 1);  // mean of 2
    CHECK(history.at(2, 1, 0) == 0.5f);
    CHECK(history.at(0, 0, 2) == 0.5f);
    taa_accumulate(history, filled(3, 2, {2, 0.5f, 2, 1}), 2);  // mean of 3: (0.25 + 0.75 + 2)/3 = 1
    CHECK(history.at(1, 1, 0) == Approx(1.0f).margin(1e-6));
    CHECK(history.at(1, 1, 1) == 0.5f);
    // The exponential moving average once 1/(frame + 1) drops below alpha_min.
    ImageF h = filled(1, 1, {0, 0, 0, 0});
    taa_accumulate(h, filled(1, 1, {1, 1, 1, 1}), 20, 0.1f);  // w = max(1/21, 0.1)
    CHECK(h.at(0, 0, 0) == Approx(0.1f).margin(1e-7));
    taa_accumulate(h, filled(1, 1, {1, 1, 1, 1}), 3, 0.1f);  // w = 1/4
    CHECK(h.at(0, 0, 0) == Approx(0.1f + 0.25f * 0.9f).margin(1e-6));
    CHECK_THROWS_AS(taa_accumulate(h, filled(2, 1, {0, 0, 0, 0}), 1), InputError);
}

// Lab4.T4 FXAA on hand-made images, checked by what the contract requires (R1–R5:
// untouched flat regions, the shape of the blend at a staircase, the error
// against an exact coverage falling) rather than by one implementation's pixel
// values; its stated NaN behaviour; and Lab4.T5c the TAA history.
#include "support/catch.hpp"

#include <algorithm>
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

TEST_CASE("lab4.aa.fxaa.flat_and_straight", "[lab04][task:T4][points:1]") {
    // R2: a constant image has no edge: copied, bit for bit.
    const ImageF flat = filled(13, 7, {0.3f, 0.6f, 0.1f, 1.0f});
    CHECK(fxaa(flat) == flat);
    // R4: a straight step through the whole image is not aliased: without the
    // sub-pixel blend its edge blend is 0, so the output is the input (a blend
    // by t = 0 leaves M as it is in any arithmetic) — vertical and horizontal.
    ImageF step = filled(16, 10, {0, 0, 0, 1}), rows = filled(10, 16, {0, 0, 0, 1});
    for (int y = 0; y < 10; ++y)
        for (int x = 8; x < 16; ++x)
            for (int k = 0; k < 3; ++k) {
                step.at(x, y, k) = 1.0f;
                rows.at(y, x, k) = 1.0f;
            }
    FxaaSettings no_sub;
    no_sub.subpix = 0.0f;
    CHECK(fxaa(step, no_sub) == step);
    CHECK(fxaa(rows, no_sub) == rows);
    CHECK_THROWS_AS(fxaa(ImageF(4, 4, 3)), InputError);
}

TEST_CASE("lab4.aa.fxaa.staircase", "[lab04][task:T4][points:2]") {
    // The corner image (default settings) checked by the SHAPE of the blend
    // (T4's R3, R4), not by one implementation's pixel values: the contract leaves
    // the luma weights, the search's steps and the sub-pixel curve free. For
    // scale, the reference's own values (its seven steps, by hand) are
    //   (4,5) 7/12 = 0.583 (off_edge = 1/2 − 1/12: the search ends 1 px left, runs 11 right),
    //   (5,5) 1 − (1/2 − 2/13) = 0.654, (6,5) 1 − (1/2 − 3/14) = 5/7 = 0.714,
    //   (4,4) 0.0183 (no edge blend, the sub-pixel blend t = 1/4 only).
    const ImageF in = corner_image();
    const ImageF out = fxaa(in);
    for (int k = 0; k < 3; ++k) {
        INFO("channel " << k << ": (4,5) " << out.at(4, 5, k) << ", (5,5) " << out.at(5, 5, k) << ", (6,5) "
                        << out.at(6, 5, k) << ", (7,5) " << out.at(7, 5, k) << ", (4,4) " << out.at(4, 4, k));
        // (4,5), the white pixel at the end of the step: blended towards its black
        // neighbour by t in [1/4, 3/4] — about half (R4: an edge blend near ½;
        // any search reaching ≥ 3 px the other way gives ½ − 1/(1 + d) ≥ ¼; R3
        // caps t at max(½, subpix) = ¾).
        CHECK(out.at(4, 5, k) >= 0.25f);
        CHECK(out.at(4, 5, k) <= 0.75f);
        // Along the edge, away from the step's end, the blend falls: monotone,
        // still blended at 3 px (inside the default reach of 11 px both ways).
        CHECK(out.at(5, 5, k) >= out.at(4, 5, k));
        CHECK(out.at(6, 5, k) >= out.at(5, 5, k));
        CHECK(out.at(7, 5, k) >= out.at(6, 5, k));
        CHECK(out.at(6, 5, k) > out.at(4, 5, k) + 0.05f);
        CHECK(out.at(6, 5, k) < 1.0f);
        // (4,4), black, beyond the step's end: no edge blend (R4), only a weak
        // sub-pixel one (the reference's 0.018; t² · ¾ = 0.047 with t = 1/4) —
        // blending it like (4,5) would give about 0.4.
        CHECK(out.at(4, 4, k) >= 0.0f);
        CHECK(out.at(4, 4, k) < 0.15f);
    }
    // Alpha blends too (1 with 1: 1 up to the rounding of the blend).
    CHECK(out.at(4, 5, 3) == Approx(1.0f).margin(1e-6));
    CHECK(out.at(1, 1, 0) == 0.0f);  // far from any edge: untouched (R2, bit for bit)
    CHECK(out.at(7, 7, 0) == 1.0f);
    {
        // The staircase FXAA is for: the half-plane below y = x/8 + 4.3 (steps 8 px
        // long) sampled once per pixel, against its exact area coverage per pixel
        // (integrated here, independently of Lab 4's code: the midpoint rule on
        // 1024 strips of a piecewise-linear function, error < 1e-6). FXAA must
        // bring the edge pixels towards it. Measured RMSE ratios FXAA / aliased: the
        // reference 0.29; a variant the contract also allows (Rec. 709 luma, Sobel
        // direction, one-pixel steps, a t² sub-pixel curve) 0.36. The bound 0.6
        // leaves room for other choices and is far from the 1.0 of doing nothing.
        const int w = 64, h = 16;
        const double c = 4.3;
        ImageF aliased = filled(w, h, {0, 0, 0, 1});
        std::vector<double> exact(static_cast<std::size_t>(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const bool below = y + 0.5 < (x + 0.5) / 8.0 + c;
                for (int k = 0; k < 3; ++k) aliased.at(x, y, k) = below ? 1.0f : 0.0f;
                double a = 0;
                for (int i = 0; i < 1024; ++i) a += std::clamp((x + (i + 0.5) / 1024) / 8.0 + c - y, 0.0, 1.0);
                exact[static_cast<std::size_t>(y) * w + x] = a / 1024;
            }
        const ImageF smoothed = fxaa(aliased);
        double before = 0, after = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const double e = exact[static_cast<std::size_t>(y) * w + x];
                for (int k = 0; k < 3; ++k) {
                    before += (aliased.at(x, y, k) - e) * (aliased.at(x, y, k) - e);
                    after += (smoothed.at(x, y, k) - e) * (smoothed.at(x, y, k) - e);
                }
            }
        const double ratio = std::sqrt(after / before);
        INFO("RMSE against the exact coverage: FXAA / aliased = " << ratio);
        CHECK(ratio < 0.6);
    }
    // On the scenes, FXAA moves the picture towards the exact coverage (R5).
    for (const AaScene& s : {starburst_scene(), objects_scene()}) {
        INFO(s.name);
        const Reference ref = opencv_scene_reference(s);
        CHECK(scene_error(find_method("fxaa"), s, ref).rmse < 0.75 * scene_error(find_method("none"), s, ref).rmse);
    }
}

TEST_CASE("lab4.aa.fxaa.nan_pixels", "[lab04][task:T4][points:2][extreme]") {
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

TEST_CASE("lab4.aa.taa.accumulate", "[lab04][task:T5][points:1]") {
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

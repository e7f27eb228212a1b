// Lab 4 antialiasing methods, hidden tests: extreme sizes, random meshes at
// every sample, more reference areas, error bounds on other scene sizes, and
// the contract's error cases.
#include "support/catch.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "../aa_util.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace aatest;

TEST_CASE("lab4.aa.hidden.one_pixel_image", "[lab04][task:T3][points:2][hidden][extreme]") {
    // A 1x1 image through every method but FXAA (that one is
    // lab4.aa.hidden.fxaa_one_pixel_image): a triangle over the pixel's lower-left
    // half (the diagonal through the pixel corner): each method's result is the
    // background/colour mix its samples say, and never NaN.
    const int w = 1, h = 1;
    FlatDraws d;
    d.add({{px(-0.0, -0.0), px(1, 0), px(0, 1)}}, {1, 1, 1, 1}, w, h);
    for (const Method& m : methods()) {
        if (m.kind == MethodKind::fxaa) continue;
        INFO(m.name);
        const ImageF img = render_method(m, d.draws, w, h, {0, 0, 0, 1}, CullMode::none);
        REQUIRE(img.width() == 1);
        REQUIRE(img.height() == 1);
        const float v = img.at(0, 0, 0);
        CHECK(std::isfinite(v));
        if (m.kind == MethodKind::ssaa || m.kind == MethodKind::msaa) {
            // The samples below the diagonal x + y < 1 (relative to the corner), by the exact test.
            const SamplePattern p = pattern_of(m);
            int in = 0;
            for (int s = 0; s < p.count; ++s)
                in += reference_sample_inside({px(0, 0), px(1, 0), px(0, 1)}, 0, 0, p.offset[static_cast<std::size_t>(s)]);
            // (within the resolve's stated tolerance, T3: any summation order)
            CHECK(resolve_within(v, static_cast<double>(in) / p.count, static_cast<double>(in) / p.count));
        }
    }
    // ordered 2x2: samples (0.25,0.25) in, (0.75,0.25) on the edge x + y = 1 -> the
    // hypotenuse runs from (1,0) to (0,1): not top-left -> out; (0.25, 0.75) out; (0.75, 0.75) out.
    CHECK(render_method(find_method("ssaa4"), d.draws, w, h, {0, 0, 0, 1}, CullMode::none).at(0, 0, 0) == 0.25f);
}

TEST_CASE("lab4.aa.hidden.fxaa_one_pixel_image", "[lab04][task:T4][points:0][hidden][extreme]") {
    // FXAA's part of lab4.aa.hidden.one_pixel_image: the same 1x1 image (a
    // triangle over the pixel's lower-left half) through fxaa: a 1x1 result, never NaN.
    const int w = 1, h = 1;
    FlatDraws d;
    d.add({{px(-0.0, -0.0), px(1, 0), px(0, 1)}}, {1, 1, 1, 1}, w, h);
    const Method m = find_method("fxaa");
    INFO(m.name);
    const ImageF img = render_method(m, d.draws, w, h, {0, 0, 0, 1}, CullMode::none);
    REQUIRE(img.width() == 1);
    REQUIRE(img.height() == 1);
    CHECK(std::isfinite(img.at(0, 0, 0)));
}

TEST_CASE("lab4.aa.hidden.random_meshes_every_sample_once", "[lab04][task:T2][points:3][hidden]") {
    // A random triangulation of a screen (jittered grid, random diagonals,
    // vertices on the 1/256 grid): every sample of every pixel is covered by
    // exactly one triangle, for every pattern.
    std::mt19937 rng(11);
    const int w = 67, h = 45, cols = 9, rows = 7;
    std::uniform_real_distribution<double> u(-2.3, 2.3);
    std::bernoulli_distribution coin(0.5);
    std::vector<FixedVec2> p(static_cast<std::size_t>((cols + 1) * (rows + 1)));
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= cols; ++i) {
            double x = -3 + (w + 6.0) * i / cols, y = -3 + (h + 6.0) * j / rows;
            if (i > 0 && i < cols && j > 0 && j < rows) x += u(rng), y += u(rng);
            p[static_cast<std::size_t>(j * (cols + 1) + i)] = {std::llround(x * 256), std::llround(y * 256)};
        }
    std::vector<Tri> tris;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) {
            const FixedVec2 a = p[static_cast<std::size_t>(j * (cols + 1) + i)], b = p[static_cast<std::size_t>(j * (cols + 1) + i + 1)];
            const FixedVec2 c = p[static_cast<std::size_t>((j + 1) * (cols + 1) + i)], e = p[static_cast<std::size_t>((j + 1) * (cols + 1) + i + 1)];
            if (coin(rng)) {
                tris.push_back({a, b, e});
                tris.push_back({a, e, c});
            } else {
                tris.push_back({a, b, c});
                tris.push_back({b, e, c});
            }
        }
    for (const SamplePattern& pat : {ordered_grid(4), rotated_grid_4(), msaa4_pattern()})
        for (int s = 0; s < pat.count; ++s) {
            const FixedVec2 off = pat.offset[static_cast<std::size_t>(s)];
            std::vector<int> count(static_cast<std::size_t>(w) * h, 0);
            CoverageMask mask;
            for (const Tri& t : tris) {
                TriangleSetup st;
                if (!lab3::setup_triangle(t, CullMode::none, st)) continue;
                for (int ty = 0; ty < h; ty += kTileSize)
                    for (int tx = 0; tx < w; tx += kTileSize) {
                        const PixelRect tile{tx, ty, std::min(tx + kTileSize, w), std::min(ty + kTileSize, h)};
                        cover_sample(st, off, tile, mask);
                        for (int y = tile.y0; y < tile.y1; ++y)
                            for (int x = tile.x0; x < tile.x1; ++x) count[static_cast<std::size_t>(y) * w + x] += mask.covered(x, y);
                    }
            }
            INFO("offset " << off.x << ", " << off.y);
            CHECK(std::all_of(count.begin(), count.end(), [](int c) { return c == 1; }));
        }
    // And through the renderer: one colour for the whole mesh over another
    // background leaves every pixel that colour (no seam anywhere): exactly
    // with the reference's resolve, within T3's tolerance with any other.
    FlatDraws d;
    d.add(tris, {0.3f, 0.6f, 0.9f, 1.0f}, w, h);
    for (const char* name : {"ssaa16", "msaa4", "ssaa-rgss4"}) {
        const ImageF img = render_method(find_method(name), d.draws, w, h, {1, 0, 0, 1}, CullMode::none);
        int wrong = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) wrong += !resolves_to(img.pixel(x, y), {0.3f, 0.6f, 0.9f, 1.0f});
        INFO(name);
        CHECK(wrong == 0);
    }
}

TEST_CASE("lab4.aa.hidden.fxaa_thin_images", "[lab04][task:T4][points:1][hidden][extreme]") {
    // 1xN and Nx1 images with steps, and +/-inf: finite stays finite, sizes kept.
    ImageF row(12, 1, 4, 0.0f), col(1, 12, 4, 0.0f);
    for (int i = 6; i < 12; ++i)
        for (int k = 0; k < 4; ++k) {
            row.at(i, 0, k) = 1.0f;
            col.at(0, i, k) = 1.0f;
        }
    row.at(3, 0, 1) = -std::numeric_limits<float>::infinity();
    const ImageF r = fxaa(row, fxaa_preset_extreme()), c = fxaa(col, fxaa_preset_fast());
    CHECK(r.width() == 12);
    CHECK(c.height() == 12);
    int bad = 0;
    for (int i = 0; i < 12; ++i)
        for (int k = 0; k < 4; ++k) {
            bad += std::isfinite(r.at(i, 0, k)) != std::isfinite(row.at(i, 0, k));
            bad += !std::isfinite(c.at(0, i, k));
        }
    CHECK(bad == 0);
    CHECK(fxaa(ImageF(0, 0, 4)).width() == 0);
}

TEST_CASE("lab4.aa.hidden.reference_triangulated_square", "[lab04][task:T6][points:2][hidden]") {
    // A square [2.3, 9.85]² fanned around an inner point: per pixel the
    // coverages add up to the square's area in that pixel (by hand: products
    // of the overlaps in x and y).
    using V = glm::dvec2;
    const double lo = 2.3, hi = 9.85;
    const V c(5.111, 6.7), q[4] = {V(lo, lo), V(hi, lo), V(hi, hi), V(lo, hi)};
    int wrong = 0;
    for (int y = 0; y < 12; ++y)
        for (int x = 0; x < 12; ++x) {
            double sum = 0;
            for (int k = 0; k < 4; ++k) sum += pixel_coverage({c, q[k], q[(k + 1) % 4]}, x, y);
            const double ox = std::max(0.0, std::min(hi, x + 1.0) - std::max(lo, double(x)));
            const double oy = std::max(0.0, std::min(hi, y + 1.0) - std::max(lo, double(y)));
            wrong += std::abs(sum - ox * oy) > 1e-12;
        }
    CHECK(wrong == 0);
    // A triangle much smaller than a pixel: its own area [extreme].
    CHECK(pixel_coverage({V(3.3, 4.4), V(3.301, 4.4), V(3.3, 4.402)}, 3, 4) == Approx(1e-6).epsilon(1e-6));
    // Straddling a pixel corner: a right triangle with legs 2 centred on the corner (5, 5).
    CHECK(pixel_coverage({V(4, 4), V(6, 4), V(4, 6)}, 4, 4) == Approx(1.0).margin(1e-12));
    CHECK(pixel_coverage({V(4, 4), V(6, 4), V(4, 6)}, 5, 4) == Approx(0.5).margin(1e-12));
}

TEST_CASE("lab4.aa.hidden.error_bounds_other_scenes", "[lab04][task:T3][points:2][hidden]") {
    // Other sizes of the scenes: the ranking of the methods holds, and
    // ssaa16 stays within its bound.
    for (const AaScene& s : {starburst_scene(128, 96, 30), text_scene(128, 64), objects_scene(160, 120)}) {
        INFO(s.name);
        const Reference ref = opencv_scene_reference(s);
        const double none = scene_error(find_method("none"), s, ref).rmse;
        const double ssaa4 = scene_error(find_method("ssaa4"), s, ref).rmse;
        const double ssaa16 = scene_error(find_method("ssaa16"), s, ref).rmse;
        const double msaa4 = scene_error(find_method("msaa4"), s, ref).rmse;
        CHECK(ssaa4 < 0.6 * none);
        CHECK(msaa4 < 0.6 * none);
        CHECK(ssaa16 < 0.6 * ssaa4);
        CHECK(ssaa16 < 0.2 * none);
    }
}

TEST_CASE("lab4.aa.hidden.contract_errors", "[lab04][task:T5][points:1][hidden][extreme]") {
    CHECK_THROWS_AS(ordered_grid(-2), InputError);
    CHECK_THROWS_AS(halton(0, 0), InputError);
    ImageF a(2, 2, 4), b(2, 2, 3);
    CHECK_THROWS_AS(taa_accumulate(a, b, 1), InputError);
    CHECK_THROWS_AS(taa_accumulate(a, a, -1), InputError);
    // A renderer given a pattern with a sample off the pixel: a clear error, not a wrong picture.
    SampleRenderer<> r(1);
    Framebuffer fb(4, 4);
    RunReport report;
    SampleOptions o;
    o.pattern = ordered_grid(2);
    o.pattern.offset[1] = {129, 0};
    CHECK_THROWS_AS(r.render({}, o, fb, report), InputError);
    o.pattern.count = 0;
    CHECK_THROWS_AS(r.render({}, o, fb, report), InputError);
}

TEST_CASE("lab4.aa.hidden.msaa_interior_one_call", "[lab04][task:T2][points:1][hidden]") {
    // A screen-filling quad under MSAA: every pixel is shaded exactly once per
    // triangle that covers one of its samples — interior pixels once in total.
    const int w = 50, h = 40;
    FlatDraws d;
    d.add({{px(-1, -1), px(51, -1), px(51, 41)}, {px(-1, -1), px(51, 41), px(-1, 41)}}, {1, 1, 1, 1}, w, h);
    RunReport r;
    render_method(find_method("msaa4"), d.draws, w, h, {0, 0, 0, 1}, CullMode::none, &r);
    // The diagonal from (-1,-1) to (51,41) cuts some pixels' samples between the two triangles.
    const SamplePattern p = msaa4_pattern();
    long long expected = 0;
    for (const Tri& t : {Tri{px(-1, -1), px(51, -1), px(51, 41)}, Tri{px(-1, -1), px(51, 41), px(-1, 41)}})
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                bool any = false;
                for (int s = 0; s < 4; ++s) any = any || reference_sample_inside(t, x, y, p.offset[static_cast<std::size_t>(s)]);
                expected += any;
            }
    CHECK(r.count(counters::shader_invocations) == expected);
    CHECK(r.count(counters::samples_covered) == 4LL * w * h);
    CHECK(expected < 2LL * w * h);
    CHECK(expected > w * h);
}

// Hidden Lab 5 tests: extreme planes, painter ties, reversed-Z's limits, the
// z-buffer's storage reuse, and the errata row on what is stored.
#include "support/catch.hpp"

#include <numeric>
#include <random>

#include "../lab05_util.hpp"
#include "05_visibility/precision.hpp"
#include "rasterlab/engine/zbuffer.hpp"

using namespace lab5test;

TEST_CASE("lab5.hidden.plane_far_from_origin", "[lab05][task:T2][points:3][hidden][extreme]") {
    // A triangle with two vertices a million pixels away (as after clipping to
    // the guard band) and a tile at the origin: the plane's depth at the tile's
    // pixel centres must match the exact barycentric reference to 1e-6.
    const STri t{{glm::dvec3(-1.0e6 + 0.3, -2.0e5 + 0.7, 0.9), glm::dvec3(1.2e6 + 0.1, -1.0e6 + 0.2, -0.7),
                  glm::dvec3(10.6, 1.5e6 + 0.9, 0.1)}};
    const DepthPlane p = depth_plane(setup_of(t), screen_of(t));
    std::vector<float> depth(64 * 64, kDepthClear);
    CoverageMask m = reference_mask(t, {0, 0, 64, 64});
    REQUIRE(m.count() == 64 * 64);
    CHECK(depth_test_tile(p, FixedVec2{0, 0}, m, DepthTarget{depth.data(), 64, 64}, true) == 64 * 64);
    double worst = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x)
            worst = std::max(worst, std::abs(depth[static_cast<std::size_t>(y) * 64 + x] - reference_depth(t, x, y)));
    INFO("worst depth error " << worst);
    CHECK(worst < 1e-6);
}

TEST_CASE("lab5.hidden.msaa_intersection_line", "[lab05][task:T3][points:3][hidden]") {
    // Two interpenetrating triangles through the z-buffer with a 4-sample
    // offset per call: per sample, the nearer surface wins — checked against the
    // exact reference at each sample position (triangles shifted by −offset).
    const std::vector<STri> tris = interpenetrating_pair();
    const FixedVec2 offs[4] = {{-32, -96}, {96, -32}, {-96, 32}, {32, 96}};
    for (const FixedVec2& o : offs) {
        std::vector<STri> shifted = tris;
        for (STri& t : shifted)
            for (glm::dvec3& p : t.p) {
                p.x -= o.x / 256.0;
                p.y -= o.y / 256.0;
            }
        // The sample at centre + o of the original = the centre of the shifted
        // triangles; depth_test_tile gets the original plane and the offset.
        const std::vector<int> ref = reference_owner(shifted, 80, 60);
        std::vector<float> depth(80 * 60, kDepthClear);
        std::vector<int> owner(depth.size(), -1);
        for (int i : {1, 0}) {
            const DepthPlane plane = depth_plane(setup_of(tris[static_cast<std::size_t>(i)]), screen_of(tris[static_cast<std::size_t>(i)]));
            for (int ty = 0; ty < 60; ty += 64)
                for (int tx = 0; tx < 80; tx += 64) {
                    const PixelRect tile{tx, ty, std::min(tx + 64, 80), std::min(ty + 64, 60)};
                    CoverageMask m = reference_mask(shifted[static_cast<std::size_t>(i)], tile);
                    depth_test_tile(plane, o, m, DepthTarget{depth.data(), 80, 60}, true);
                    for (int y = tile.y0; y < tile.y1; ++y)
                        for (int x = tile.x0; x < tile.x1; ++x)
                            if (m.covered(x, y)) owner[static_cast<std::size_t>(y) * 80 + x] = i;
                }
        }
        INFO("offset " << o.x << ", " << o.y);
        CHECK(differing(owner, ref) == 0);
    }
}

TEST_CASE("lab5.hidden.painter_many_ties_stable", "[lab05][task:T4][points:2][hidden]") {
    std::vector<std::array<double, 3>> d;
    for (int i = 0; i < 1000; ++i) {
        const double k = (i * 7919 % 10) / 10.0;  // ten depth levels, interleaved
        d.push_back({k, k, k});
    }
    const std::vector<int> o = painter_order(d);
    REQUIRE(o.size() == 1000);
    for (std::size_t i = 1; i < o.size(); ++i) {
        INFO("painter_order positions " << i - 1 << " and " << i << ": triangles " << o[i - 1] << " then " << o[i]);
        const double a = d[static_cast<std::size_t>(o[i - 1])][0], b = d[static_cast<std::size_t>(o[i])][0];
        CHECK((a > b || (a == b && o[i - 1] < o[i])));
    }
}

TEST_CASE("lab5.hidden.reversed_z_limit", "[lab05][task:T5][points:2][hidden][extreme]") {
    // Reversed-Z float resolves relative separations down to about 2^-22 at any
    // near/far ratio, and no further: at δ = 2^-20 nothing fights; at δ = 1e-9
    // (below one float step) nearly everything does. near = 1e-3, far = 1e5.
    for (double t : kStudyT) {
        const double dist = study_distance(1e-3, 1e5, t);
        INFO("distance " << dist);
        CHECK(zfight(DepthFormat::float32_reversed, 1e-3, 1e5, dist, std::ldexp(1.0, -20)).fraction() == 0.0);
        CHECK(zfight(DepthFormat::float32_reversed, 1e-3, 1e5, dist, 1e-9).fraction() > 0.9);
    }
}

TEST_CASE("lab5.hidden.zbuffer_storage_reused", "[lab05][task:T3][points:1][hidden]") {
    engine::ZBuffer z;
    z.begin_frame(100, 50, 4);
    CoverageMask m;
    m.tile = {0, 0, 64, 50};
    m.rows[0] = 1;
    const int first = z.test(DepthPlane{0, 0, 0, 0, 0.25}, 3, FixedVec2{0, 0}, m);  // your depth_test_tile
    CHECK(first == 1);
    CHECK(z.depth(0, 0, 3) == 0.25f);
    CHECK(z.allocations() == 1);
    z.begin_frame(60, 40, 2);  // smaller: reused, and a new frame: everything reads as cleared
    CHECK(z.allocations() == 1);
    CHECK(z.depth(0, 0, 0) == kDepthClear);
    CHECK(z.depth(0, 0, 1) == kDepthClear);
    m.tile = {0, 0, 60, 40};
    m.rows[0] = 1;
    CHECK(z.test(DepthPlane{0, 0, 0, 0, 0.5}, 1, FixedVec2{0, 0}, m) == 1);
    CHECK(z.depth(0, 0, 1) == 0.5f);
    CHECK(z.depth(0, 0, 0) == kDepthClear);
}

TEST_CASE("lab5.hidden.stored_depth_is_not_the_distance", "[lab05][task:T1][points:1][hidden]") {
    // Errata (docs/errata.md): the notes say the z-buffer holds "z总是正的(距离原点的距离)".
    // What is stored is the window depth (1 − z_ndc)/2: it depends on the
    // view-axis depth only (not the Euclidean distance from the eye) and is a
    // hyperbola in it, not proportional. Two points at the same view depth but
    // different distances store the same value; doubling the depth does not
    // double it.
    const double n = 0.1, f = 100.0;
    auto z_ndc = [&](double view_depth) { return -(((f + n) / (f - n)) - 2.0 * f * n / ((f - n) * view_depth)); };
    const double d1 = window_depth(z_ndc(1.0)), d2 = window_depth(z_ndc(2.0));
    CHECK(d1 == Approx(f * (1.0 - n) / (1.0 * (f - n))).margin(1e-12));
    CHECK(d2 / d1 < 1.1);  // far from 2: most of [0, 1] is used near the camera
    CHECK(d1 > 0.9);       // at 10× the near distance, 90 % of the range is already spent
}

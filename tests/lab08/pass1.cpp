// Pass 1 (depth_pass.hpp with T1/T2): the depth image of a plane against the
// analytic depth along each texel's ray, the counters of a depth-only pass,
// culling, and thread-count independence.
#include "lab08_util.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace lab8test;

namespace {
// Window depth of view distance z for a perspective light (Lab 5's hyperbola).
double window_depth(double z, double n, double f) { return f * (z - n) / (z * (f - n)); }
}  // namespace

TEST_CASE("lab8.pass1.plane_depth_against_analysis", "[lab08][task:T2][points:3]") {
    const TestMesh g = ground(-30, 30, -30, 30, 0.0, 8);
    const Caster casters[] = {g.caster()};
    ShadowPass pass(2);
    RunReport report;
    // A tilted spot light at (0, 4, 0), looking along (1, −2, 0.5): the ray through texel
    // centre (i, j) hits y = 0 at a view distance found by intersecting the ray with the plane.
    const glm::dvec3 L(0, 4, 0);
    const double outer = glm::radians(30.0), n = 0.5, f = 40.0;
    const LightCamera cam = spot_light_camera(L, {1, -2, 0.5}, outer, n, f);
    ShadowMap map;
    const int S = 64;
    pass.render(casters, cam, S, CullMode::back, map, report);
    REQUIRE(map.width == S);
    REQUIRE(map.depth.size() == static_cast<std::size_t>(S * S));
    const glm::dmat4 inv_view = glm::inverse(glm::lookAt(L, L + glm::normalize(glm::dvec3(1, -2, 0.5)), glm::dvec3(0, 1, 0)));
    const double t = std::tan(outer);
    // The analytic depth at texel centre (i, j), or −1 off the plane's visible part.
    auto expected = [&](int i, int j) {
        const double x = (2.0 * i + 1) / S - 1, y = (2.0 * j + 1) / S - 1;
        const glm::dvec3 dir = glm::dvec3(inv_view * glm::dvec4(x * t, y * t, -1.0, 0.0));  // view z = −1
        if (!(dir.y < 0)) return -1.0;
        const double z = -L.y / dir.y;  // the view distance (dir has view z −1)
        const glm::dvec3 hit = L + z * dir;
        if (z > f || std::abs(hit.x) > 29 || std::abs(hit.z) > 29) return -1.0;
        return window_depth(z, n, f);
    };
    // Tolerance: the rasterizer evaluates the plane through the vertices SNAPPED to
    // 1/256 pixel (Lab 3), so its depth may be off by the depth slope times 1/256 px
    // (per axis), plus float rounding.
    double worst = 0;
    int checked = 0;
    for (int j = 0; j + 1 < S; ++j)
        for (int i = 0; i + 1 < S; ++i) {
            const double e = expected(i, j), ex = expected(i + 1, j), ey = expected(i, j + 1);
            if (e < 0 || ex < 0 || ey < 0) continue;
            const double tol = 1e-6 + (std::abs(ex - e) + std::abs(ey - e)) / 256.0;
            worst = std::max(worst, std::abs(static_cast<double>(map.at(i, j)) - e) / tol);
            ++checked;
        }
    CHECK(checked > S * S / 2);
    CHECK(worst <= 1.0);
    // Straight down: a constant depth.
    const LightCamera down = spot_light_camera(L, {0, -1, 0}, outer, 1.0, 10.0);
    pass.render(casters, down, 16, CullMode::back, map, report);
    for (float d : map.depth) {
        INFO("texel (" << (&d - map.depth.data()) % map.width << ", " << (&d - map.depth.data()) / map.width << ")");
        CHECK(d == Approx(window_depth(4.0, 1.0, 10.0)).margin(1e-6));
    }
}

TEST_CASE("lab8.pass1.depth_only_counters", "[lab08][task:T2][points:2]") {
    const TestMesh g = ground(-1, 1, -1, 1, 0.0, 2);
    const Caster casters[] = {g.caster()};
    ShadowPass pass(1);
    ShadowMap map;
    const LightCamera down = spot_light_camera({0, 4, 0}, {0, -1, 0}, glm::radians(45.0), 1.0, 10.0);
    RunReport r1;
    pass.render(casters, down, 64, CullMode::back, map, r1);
    CHECK(r1.count(counters::shadow_passes) == 1);
    CHECK(r1.count(counters::shadow_colour_pixels_allocated) == 0);
    CHECK(r1.count(counters::shadow_depth_buffer_allocations) == 1);
    // The square [−1,1]² at distance 4 under a 90° cone covers the middle quarter of the map:
    // texel centres with |x_ndc| < 1/4, i.e. columns and rows 24..39: 16 × 16 texels.
    CHECK(r1.count(counters::shadow_fragments_rasterized) == 256);
    CHECK(r1.count(counters::shadow_fragments_stored) == 256);
    int far_texels = 0;
    for (float d : map.depth) far_texels += d == 1.0f;
    CHECK(far_texels == 64 * 64 - 256);
    // The next frame at the same size reuses the storage.
    RunReport r2;
    pass.render(casters, down, 64, CullMode::back, map, r2);
    CHECK(r2.count(counters::shadow_depth_buffer_allocations) == 0);
    CHECK(r2.count(counters::shadow_passes) == 1);
    CHECK_THROWS_AS(pass.render(casters, down, 0, CullMode::back, map, r2), InputError);
    // [extreme] a 1×1 map: one texel, the depth at the map's centre (the plane at distance 4).
    RunReport r3;
    pass.render(casters, down, 1, CullMode::back, map, r3);
    REQUIRE(map.depth.size() == 1);
    CHECK(map.at(0, 0) == Approx(window_depth(4.0, 1.0, 10.0)).margin(1e-6));
    CHECK(shadow_test(map, shadow_coord(down.clip, {0.9, 0.0, 0.9}), 0.001f) == 1.0f);  // the plane itself
    CHECK(shadow_test(map, shadow_coord(down.clip, {0.9, -1.0, 0.9}), 0.001f) == 0.0f);  // below it
}

TEST_CASE("lab8.pass1.same_culling_as_the_main_pass", "[lab08][task:T2][points:2]") {
    const TestMesh g = ground(-1, 1, -1, 1, 0.0, 2);  // faces +y
    const Caster casters[] = {g.caster()};
    ShadowPass pass(1);
    ShadowMap map;
    const LightCamera below = spot_light_camera({0, -4, 0}, {0, 1, 0}, glm::radians(45.0), 1.0, 10.0);
    RunReport r;
    pass.render(casters, below, 32, CullMode::back, map, r);
    CHECK(r.count(counters::shadow_fragments_stored) == 0);  // its back face: culled, as in the main pass
    for (float d : map.depth) {
        INFO("texel (" << (&d - map.depth.data()) % map.width << ", " << (&d - map.depth.data()) / map.width << ")");
        CHECK(d == 1.0f);
    }
    RunReport r2;
    pass.render(casters, below, 32, CullMode::none, map, r2);
    CHECK(r2.count(counters::shadow_fragments_stored) == 64);  // 8 × 8 texels of 32²
}

TEST_CASE("lab8.pass1.same_at_any_thread_count", "[lab08][task:T1][points:1]") {
    const TestMesh g = ground(-5, 5, -5, 5, 0.0, 16), c = cuboid({-1, 0, -1}, {1, 2, 1});
    const Caster casters[] = {c.caster(glm::translate(glm::dmat4(1.0), glm::dvec3(0.3, 0, 0))), g.caster()};
    const LightCamera cam = directional_light_camera({1, -2, 0.7}, {{-5, 0, -5}, {5, 2, 5}});
    ShadowMap a, b;
    RunReport r;
    ShadowPass p1(1), p2(2);
    p1.render(casters, cam, 300, CullMode::back, a, r);
    p2.render(casters, cam, 300, CullMode::back, b, r);
    CHECK(a.depth == b.depth);
    CHECK(std::count(a.depth.begin(), a.depth.end(), 1.0f) < static_cast<long>(a.depth.size()));
}

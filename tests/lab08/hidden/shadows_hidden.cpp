// Lab 8 hidden tests: the [extreme] cases of shadow mapping, the point light's
// cube through the whole pass, and PCF across a rendered edge.
#include "../lab08_util.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace lab8test;

TEST_CASE("lab8.hidden.light_inside_view_frustum", "[lab08][task:T4][hidden][points:3][extreme]") {
    // A spot light in the middle of the scene, which the eye sees: points behind the
    // light (w ≤ 0 in its camera) are outside its frustum and lit; points under a
    // caster in front of it are shadowed; the light's own position is lit.
    const TestMesh g = ground(-5, 5, -5, 5, 0.0, 10), c = cuboid({-0.5, 1.0, -0.5}, {0.5, 1.2, 0.5});
    const Caster casters[] = {c.caster(), g.caster()};
    const glm::dvec3 L(0, 3, 0);
    LightShadow sh;
    sh.bias = {0.001f, 0.0f, 0.05f};
    ShadowPass pass(1);
    RunReport r;
    render_light_shadow(pass, casters, {spot_light_camera(L, {0, -1, 0}, 1.0, 0.5, 10)}, L, 256, CullMode::back, sh, r);
    CHECK(light_visibility(sh, {0, 0, 0}, 1.0) == 0.0f);        // under the caster
    CHECK(light_visibility(sh, {3, 0, 0}, 1.0) == 1.0f);        // beside it (tan 1 rad · 3 > 3: inside the cone)
    CHECK(light_visibility(sh, {0, 5, 0}, 1.0) == 1.0f);        // behind the light
    CHECK(light_visibility(sh, L, 1.0) == 1.0f);                // at the light
    CHECK(light_visibility(sh, {0, 2.8, 0}, 1.0) == 1.0f);      // before near
}

TEST_CASE("lab8.hidden.extreme_near_far", "[lab08][task:T4][hidden][points:3][extreme]") {
    // near 1e-4, far 1e4: the matrices stay finite, the ends map to 0 and 1, and
    // depth is squeezed toward 1 (Lab 5's hyperbola): at 10 and 11 units the
    // window depths differ by about n·(1/10 − 1/11) ≈ 9.1e-7 — resolved by a float
    // compare without bias, hidden by any constant bias larger than that.
    const LightCamera cam = spot_light_camera({0, 0, 0}, {0, 0, -1}, 0.6, 1e-4, 1e4);
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b) {
            INFO("clip[" << a << "][" << b << "]");
            CHECK(std::isfinite(cam.clip[a][b]));
        }
    CHECK(shadow_coord(cam.clip, {0, 0, -1e-4}).sc.z == Approx(0.0).margin(1e-9));
    CHECK(shadow_coord(cam.clip, {0, 0, -1e4}).sc.z == Approx(1.0).margin(1e-9));
    const double d10 = shadow_coord(cam.clip, {0, 0, -10}).sc.z, d11 = shadow_coord(cam.clip, {0, 0, -11}).sc.z;
    CHECK(d11 - d10 == Approx(1e-4 * (1.0 / 10 - 1.0 / 11)).epsilon(1e-3));
    ShadowMap m;
    m.camera = cam;
    m.width = m.height = 1;
    m.depth = {static_cast<float>(d10)};
    const ShadowCoord s11 = shadow_coord(cam.clip, {0, 0, -11});
    CHECK(shadow_test(m, s11, 0.0f) == 0.0f);
    CHECK(shadow_test(m, s11, 0.005f) == 1.0f);  // the benchmark's bias: everything lit (peter-panning)
    // Orthographic over a huge range: linear, no squeeze.
    const LightCamera o = directional_light_camera({0, -1, 0}, {{-1e4, -1e4, -1e4}, {1e4, 1e4, 1e4}});
    CHECK(shadow_coord(o.clip, {0, 0, 0}).sc.z == Approx(0.5).margin(1e-6));
}

TEST_CASE("lab8.hidden.points_outside_the_map_frustum", "[lab08][task:T4][hidden][points:2][extreme]") {
    const TestMesh g = ground(-2, 2, -2, 2, 0.0, 4);
    const Caster casters[] = {g.caster()};
    const LightCamera cam = directional_light_camera({0.2, -1, 0.1}, {{-1, 0, -1}, {1, 1, 1}});
    LightShadow sh;
    sh.bias = {0.0f, 0.0f, 0.0f};
    ShadowPass pass(1);
    RunReport r;
    render_light_shadow(pass, casters, {cam}, glm::dvec3(0), 64, CullMode::back, sh, r);
    sh.maps[0].depth.assign(sh.maps[0].depth.size(), 0.0f);  // a map that shadows everything inside
    CHECK(light_visibility(sh, {0, 0.5, 0}, 1.0) == 0.0f);
    for (const glm::dvec3 P : {glm::dvec3(5, 0.5, 0), glm::dvec3(0, 0.5, -5), glm::dvec3(0, -3, 0), glm::dvec3(0, 9, 0)}) {
        INFO("P = (" << P.x << ", " << P.y << ", " << P.z << ")");
        CHECK(light_visibility(sh, P, 1.0) == 1.0f);
        sh.pcf = 7;
        CHECK(light_visibility(sh, P, 1.0) == 1.0f);
        sh.pcf = 1;
    }
}

TEST_CASE("lab8.hidden.nan_inputs", "[lab08][task:T4][hidden][points:2][extreme]") {
    const double nan = std::nan("");
    const LightCamera cam = spot_light_camera({0, 3, 0}, {0, -1, 0}, 0.5, 1, 10);
    CHECK_FALSE(shadow_coord(cam.clip, {nan, 0, 0}).inside);
    glm::dmat4 bad = cam.clip;
    bad[1][1] = nan;
    CHECK_FALSE(shadow_coord(bad, {0, 0, 0}).inside);
    LightShadow sh;
    sh.maps.resize(6);
    for (ShadowMap& m : sh.maps) {
        m.width = m.height = 2;
        m.depth.assign(4, 0.0f);
        m.camera = cam;
    }
    sh.position = {0, 3, 0};
    CHECK(light_visibility(sh, {nan, 0, 0}, 1.0) == 1.0f);  // no cube face
    CHECK(light_visibility(sh, {0, 3, 0}, 1.0) == 1.0f);    // at the light: no face
    CHECK(depth_bias({0.001f, 0.01f, 0.02f}, nan) == 0.02f);
    CHECK_THROWS_AS(depth_bias({std::nanf(""), 0.0f, 0.02f}, 1.0), InputError);
}

TEST_CASE("lab8.hidden.grazing_light_acne", "[lab08][task:T5][hidden][points:3][extreme]") {
    // The light 85° from the normal: tan θ = 11.4. A constant bias that cures acne at
    // 30° leaves acne; the slope-scaled one (clamped high enough) cures it.
    const double theta = glm::radians(85.0);
    const glm::dvec3 d(std::sin(theta), -std::cos(theta), 0.0);
    const TestMesh g = ground(-2, 2, -2, 2, 0.0, 4);
    const Caster casters[] = {g.caster()};
    const LightCamera cam = directional_light_camera(d, {{-2, 0, -2}, {2, 0.5, 2}});
    ShadowPass pass(1);
    ShadowMap map;
    RunReport r;
    pass.render(casters, cam, 256, CullMode::back, map, r);
    const double texel = std::max(cam.r - cam.l, cam.t - cam.b) / 256.0, range = cam.far - cam.near;
    const float s = static_cast<float>(texel / range);
    auto dark = [&](ShadowBias b) {
        int n = 0, k = 0;
        for (int i = 0; i < 100; ++i)
            for (int j = 0; j < 100; ++j) {
                const glm::dvec3 P(-1.5 + 0.03 * (i + 0.3), 0, -1.5 + 0.03 * (j + 0.6));
                n += shadow_test(map, shadow_coord(cam.clip, P), depth_bias(b, std::cos(theta))) == 0.0f;
                ++k;
            }
        return static_cast<double>(n) / k;
    };
    CHECK(dark({0.0f, 0.0f, 0.0f}) > 0.3);
    CHECK(dark({static_cast<float>(1.05 * s * std::tan(glm::radians(30.0))), 0.0f, 1.0f}) > 0.2);
    CHECK(dark({1e-6f, s, 1.0f}) == 0.0);
    // The clamp: a max below the needed bias brings acne back (here the depth slope
    // across a texel is about 6× the max).
    CHECK(dark({1e-6f, s, static_cast<float>(0.1 * s)}) > 0.2);
}

TEST_CASE("lab8.hidden.point_light_cube", "[lab08][task:T3][hidden][points:3]") {
    // A point light in a box room: a caster on each side of the light, each shadowing
    // the wall behind it; light_cameras gives the six faces, render_light_shadow draws them.
    const TestMesh floor = ground(-4, 4, -4, 4, -2.0, 8);
    const TestMesh blocker_down = cuboid({-0.3, -1.0, -0.3}, {0.3, -0.8, 0.3});
    const TestMesh blocker_x = cuboid({1.0, -0.3, -0.3}, {1.2, 0.3, 0.3});
    const Caster casters[] = {floor.caster(), blocker_down.caster(), blocker_x.caster()};
    lab6::PunctualLight l;
    l.type = Light::Type::point;
    l.position = {0, 0, 0};
    const auto cams = light_cameras(l, {{-4, -2, -4}, {4, 0.3, 4}});
    REQUIRE(cams.size() == 6);
    LightShadow sh;
    sh.bias = {0.002f, 0.0f, 0.05f};
    ShadowPass pass(2);
    RunReport r;
    render_light_shadow(pass, casters, cams, glm::dvec3(0), 256, CullMode::back, sh, r);
    CHECK(r.count(counters::shadow_passes) == 6);
    CHECK(r.count(counters::shadow_colour_pixels_allocated) == 0);
    CHECK(light_visibility(sh, {0, -2, 0}, 1.0) == 0.0f);       // floor under the blocker (face −Y)
    CHECK(light_visibility(sh, {3, -2, 3}, 0.5) == 1.0f);       // floor elsewhere
    CHECK(light_visibility(sh, {2.0, 0.0, 0.0}, 1.0) == 0.0f);  // behind the x blocker (face +X)
    CHECK(light_visibility(sh, {-2.0, 0.0, 0.0}, 1.0) == 1.0f); // the other way
    CHECK(cube_face({2, -2, 0}) == pos_x);
    CHECK(light_visibility(sh, {2, -2, 0}, 1.0) == 1.0f);       // on the +X/−Y edge (the tie picks +X), lit
}

TEST_CASE("lab8.hidden.pcf_across_a_rendered_edge", "[lab08][task:T7][hidden][points:2]") {
    // A half-plane occluder x < 0 at height 1 above the ground, light straight down:
    // the shadow edge on the ground lies at x = 0. PCF values along x go from 0 to 1
    // monotonically, reach 1 within r texels and 0 within r texels of the edge.
    const TestMesh occ = ground(-3, 0, -3, 3, 1.0, 2);
    const TestMesh g = ground(-3, 3, -3, 3, 0.0, 6);
    const Caster casters[] = {occ.caster(), g.caster()};
    const LightCamera cam = directional_light_camera({0, -1, 0}, {{-3, 0, -3}, {3, 1, 3}});
    LightShadow sh;
    sh.bias = {0.01f, 0.0f, 0.05f};
    ShadowPass pass(1);
    RunReport r;
    render_light_shadow(pass, casters, {cam}, glm::dvec3(0), 128, CullMode::back, sh, r);
    const double texel = (cam.r - cam.l) / 128.0;
    for (int k : {3, 5, 7}) {
        INFO("PCF " << k);
        sh.pcf = k;
        const double rr = (k - 1) / 2 + 1;  // + 1: the edge may fall inside a texel
        float prev = 0.0f;
        for (double x = -1.0; x <= 1.0; x += texel / 4) {
            INFO("x = " << x);
            const float v = light_visibility(sh, {x, 0, 0.37}, 1.0);
            CHECK(v >= prev);
            prev = v;
            if (x < -rr * texel) CHECK(v == 0.0f);
            if (x > rr * texel) CHECK(v == 1.0f);
        }
    }
}

// Lab8.T1–T3 — the light's cameras. Expected values: GLM's lookAt, ortho and
// perspective (in Lab 2's convention, S_z · GLM), the benchmark's light matrix,
// and the geometry of the fit.
#include <algorithm>
#include <random>

#include "lab08_util.hpp"

using namespace lab8test;

TEST_CASE("lab8.camera.spot_vs_glm", "[lab08][task:T2][points:3]") {
    struct Case {
        glm::dvec3 pos, dir;
        double outer, n, f;
    };
    const Case cases[] = {{{0, 0, 0}, {0, 0, -1}, 0.5, 0.1, 10},
                          {{3, 5, 2}, {-1, -2, 0.5}, 0.3, 1, 50},
                          {{-2, 1, 4}, {0.01, -1, 0}, 1.2, 0.5, 8},  // nearly vertical: up = +z
                          {{1, 1, 1}, {1, 0, 0}, 1.55, 0.01, 1000}};
    for (const Case& c : cases) {
        INFO("spot_light_camera(position (" << c.pos.x << ", " << c.pos.y << ", " << c.pos.z << "), direction (" << c.dir.x
                                            << ", " << c.dir.y << ", " << c.dir.z << "), outer cone " << c.outer
                                            << ", near " << c.n << ", far " << c.f << ")");
        const glm::dvec3 d = glm::normalize(c.dir);
        const glm::dvec3 up = std::abs(d.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
        const glm::dmat4 view = glm::lookAt(c.pos, c.pos + d, up);
        const glm::dmat4 proj = sz(glm::perspective(2 * c.outer, 1.0, c.n, c.f));
        const LightCamera cam = spot_light_camera(c.pos, c.dir, c.outer, c.n, c.f);
        CHECK(cam.kind == LightProjection::perspective);
        CHECK(max_abs_diff(cam.view, view) < 1e-12);
        CHECK(max_abs_diff(cam.proj, proj) < 1e-9 * std::max(1.0, c.f));
        CHECK(max_abs_diff(cam.clip, proj * view) < 1e-9 * std::max(1.0, c.f));
        CHECK(cam.near == c.n);
        CHECK(cam.far == c.f);
        CHECK(cam.fovy == Approx(2 * c.outer));
    }
}

TEST_CASE("lab8.camera.benchmark_light_matrix", "[lab08][task:T2][points:3]") {
    // The benchmark's light (docs/performance.md, variant d): perspective(90°, 1, 1, 20) · lookAt((3,5,2), (0,0.5,0), (0,1,0)),
    // sc = (M·P).xyz/w · ½ + ½. A spot light with a 45° cone is that camera.
    const glm::dvec3 L(3, 5, 2), C(0, 0.5, 0);
    const glm::dmat4 gl = glm::perspective(glm::radians(90.0), 1.0, 1.0, 20.0) * glm::lookAt(L, C, glm::dvec3(0, 1, 0));
    const LightCamera cam = spot_light_camera(L, C - L, glm::radians(45.0), 1.0, 20.0);
    CHECK(max_abs_diff(cam.clip, sz(gl)) < 1e-12);
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    for (int k = 0; k < 200; ++k) {
        const glm::dvec3 P(u(rng), u(rng) * 0.3 + 0.5, u(rng));
        INFO("point " << k << ": P = (" << P.x << ", " << P.y << ", " << P.z << ")");
        const ShadowCoord s = shadow_coord(cam.clip, P);
        const glm::dvec3 e = gl_sc(gl, P);
        const bool inside = e.x >= 0 && e.x <= 1 && e.y >= 0 && e.y <= 1 && e.z >= 0 && e.z <= 1;
        REQUIRE(s.inside == inside);
        CHECK(s.sc.x == Approx(e.x).margin(1e-12));
        CHECK(s.sc.y == Approx(e.y).margin(1e-12));
        CHECK(s.sc.z == Approx(e.z).margin(1e-12));
    }
}

// The test's own fit: corners through GLM's lookAt, padded ranges.
static void check_directional(const glm::dvec3& dir, const Box& box) {
    const glm::dvec3 d = glm::normalize(dir), c = 0.5 * (box.lo + box.hi);
    const double size = std::max({1.0, std::abs(c.x), std::abs(c.y), std::abs(c.z)});
    const double R = std::max(0.5 * glm::length(box.hi - box.lo), 1e-6 * size), pad = 1e-3 * R;
    const glm::dvec3 up = std::abs(d.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    const glm::dmat4 view = glm::lookAt(c - R * d, c, up);
    glm::dvec3 lo(1e300), hi(-1e300);
    std::vector<glm::dvec3> corners;
    for (int k = 0; k < 8; ++k) {
        corners.emplace_back((k & 1) ? box.hi.x : box.lo.x, (k & 2) ? box.hi.y : box.lo.y, (k & 4) ? box.hi.z : box.lo.z);
        const glm::dvec3 v(view * glm::dvec4(corners.back(), 1.0));
        lo = glm::min(lo, v);
        hi = glm::max(hi, v);
    }
    const glm::dmat4 proj = sz(glm::ortho(lo.x - pad, hi.x + pad, lo.y - pad, hi.y + pad, -hi.z - pad, -lo.z + pad));
    const LightCamera cam = directional_light_camera(dir, box);
    CHECK(cam.kind == LightProjection::orthographic);
    CHECK(max_abs_diff(cam.view, view) < 1e-9 * std::max(1.0, R));
    CHECK(max_abs_diff(cam.clip, proj * view) < 1e-9);
    CHECK(cam.near < cam.far);
    // Tight: every corner inside, and each side of [0,1]² and the depth range touched within the pad.
    glm::dvec3 smin(1e300), smax(-1e300);
    for (const glm::dvec3& p : corners) {
        INFO("corner (" << p.x << ", " << p.y << ", " << p.z << ")");
        const ShadowCoord s = shadow_coord(cam.clip, p);
        CHECK(s.inside);
        smin = glm::min(smin, s.sc);
        smax = glm::max(smax, s.sc);
    }
    const double ex = hi.x - lo.x + 2 * pad, ey = hi.y - lo.y + 2 * pad, ez = hi.z - lo.z + 2 * pad;
    CHECK(smin.x == Approx(pad / ex).margin(1e-9));
    CHECK(smax.x == Approx(1 - pad / ex).margin(1e-9));
    CHECK(smin.y == Approx(pad / ey).margin(1e-9));
    CHECK(smax.y == Approx(1 - pad / ey).margin(1e-9));
    CHECK(smin.z == Approx(pad / ez).margin(1e-9));
    CHECK(smax.z == Approx(1 - pad / ez).margin(1e-9));
}

TEST_CASE("lab8.camera.directional_fit", "[lab08][task:T1][points:4]") {
    check_directional({-1, -2, -0.5}, {{-10, 0, -10}, {10, 2, 10}});
    check_directional({0.3, -1, 0.2}, {{-1, -1, -1}, {1, 1, 1}});
    check_directional({1, 0, 0}, {{5, 5, 5}, {6, 9, 7}});
    // Orthographic: depth is linear in the distance along the light.
    const Box box{{-1, 0, -1}, {1, 1, 1}};
    const LightCamera cam = directional_light_camera({0, -1, 0.0001}, box);
    const double z0 = shadow_coord(cam.clip, {0, 0, 0}).sc.z, z1 = shadow_coord(cam.clip, {0, 0.5, 0}).sc.z,
                 z2 = shadow_coord(cam.clip, {0, 1, 0}).sc.z;
    CHECK(z1 == Approx(0.5 * (z0 + z2)).margin(1e-9));
    CHECK(z0 > z2);  // farther from the light (the light shines down): larger depth
}

TEST_CASE("lab8.camera.directional_vertical_and_flat", "[lab08][task:T1][points:2][extreme]") {
    check_directional({0, -1, 0}, {{-3, 0, -3}, {3, 0, 3}});  // flat box, light straight down: up = +z
    check_directional({0, 1, 0}, {{-3, 0, -3}, {3, 0, 3}});
    // A box of one point: the eye and the pad still give near < far, and the point is inside.
    const LightCamera p = directional_light_camera({1, 1, 1}, {{2, 2, 2}, {2, 2, 2}});
    CHECK(p.near < p.far);
    CHECK(p.l < p.r);
    CHECK(shadow_coord(p.clip, {2, 2, 2}).inside);
}

TEST_CASE("lab8.camera.errors", "[lab08][task:T2][points:1]") {
    const double nan = std::nan("");
    const Box box{{-1, -1, -1}, {1, 1, 1}};
    CHECK_THROWS_AS(directional_light_camera({0, 0, 0}, box), InputError);
    CHECK_THROWS_AS(directional_light_camera({nan, 1, 0}, box), InputError);
    CHECK_THROWS_AS(directional_light_camera({0, -1, 0}, Box{{1, 0, 0}, {0, 1, 1}}), InputError);
    CHECK_THROWS_AS(spot_light_camera({0, 0, 0}, {0, 0, 0}, 0.5, 1, 2), InputError);
    CHECK_THROWS_AS(spot_light_camera({0, 0, 0}, {0, 0, -1}, 0.0, 1, 2), InputError);
    CHECK_THROWS_AS(spot_light_camera({0, 0, 0}, {0, 0, -1}, 1.6, 1, 2), InputError);
    CHECK_THROWS_AS(spot_light_camera({0, 0, 0}, {0, 0, -1}, 0.5, 0, 2), InputError);
    CHECK_THROWS_AS(spot_light_camera({0, 0, 0}, {0, 0, -1}, 0.5, 2, 2), InputError);
    CHECK_THROWS_AS(spot_light_camera({nan, 0, 0}, {0, 0, -1}, 0.5, 1, 2), InputError);  // non-finite position
    CHECK_THROWS_AS(directional_light_camera({0, -1, 0}, Box{{nan, 0, 0}, {1, 1, 1}}), InputError);  // non-finite box
    CHECK_THROWS_AS(point_light_face_camera({0, 0, 0}, 6, 1, 2), InputError);
    CHECK_THROWS_AS(point_light_face_camera({0, 0, 0}, -1, 1, 2), InputError);
    CHECK_THROWS_AS(point_light_face_camera({nan, 0, 0}, 0, 1, 2), InputError);
    CHECK_THROWS_AS(point_light_face_camera({0, 0, 0}, 0, 1, std::numeric_limits<double>::infinity()), InputError);
}

TEST_CASE("lab8.cube.face_selection_axes_edges", "[lab08][task:T3][points:4]") {
    CHECK(cube_face({1, 0, 0}) == pos_x);
    CHECK(cube_face({-1, 0, 0}) == neg_x);
    CHECK(cube_face({0, 2, 0}) == pos_y);
    CHECK(cube_face({0, -2, 0}) == neg_y);
    CHECK(cube_face({0, 0, 3}) == pos_z);
    CHECK(cube_face({0, 0, -3}) == neg_z);
    CHECK(cube_face({0.5, -0.2, 0.49}) == pos_x);
    CHECK(cube_face({0.1, -0.5, 0.49}) == neg_y);
    // Edges and corners: X over Y over Z.
    CHECK(cube_face({1, 1, 0}) == pos_x);
    CHECK(cube_face({-1, 1, 0}) == neg_x);
    CHECK(cube_face({0, -1, 1}) == neg_y);
    CHECK(cube_face({0, 1, -1}) == pos_y);
    CHECK(cube_face({1, 0, -1}) == pos_x);
    CHECK(cube_face({-1, -1, -1}) == neg_x);
    CHECK(cube_face({0.2, 0.7, -0.7}) == pos_y);
    // −0 is not negative.
    CHECK(cube_face({0, 0, -0.0}) == -1);
    CHECK(cube_face({-0.0, 5, 0}) == pos_y);
    // [extreme] no direction
    CHECK(cube_face({0, 0, 0}) == -1);
    CHECK(cube_face({std::nan(""), 1, 0}) == -1);
    CHECK(cube_face({std::numeric_limits<double>::infinity(), 1, 0}) == -1);
}

TEST_CASE("lab8.cube.face_cameras_vs_glm_and_cover", "[lab08][task:T3][points:3]") {
    const glm::dvec3 L(1, 2, -3);
    const glm::dvec3 axis[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::dvec3 up[6] = {{0, -1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}, {0, -1, 0}, {0, -1, 0}};
    for (int f = 0; f < 6; ++f) {
        INFO("face " << f << ": axis (" << axis[f].x << ", " << axis[f].y << ", " << axis[f].z << ")");
        const LightCamera cam = point_light_face_camera(L, f, 0.1, 30);
        const glm::dmat4 gl = glm::perspective(glm::half_pi<double>(), 1.0, 0.1, 30.0) * glm::lookAt(L, L + axis[f], up[f]);
        CHECK(max_abs_diff(cam.clip, sz(gl)) < 1e-9);
        const ShadowCoord s = shadow_coord(cam.clip, L + 5.0 * axis[f]);
        CHECK(s.inside);
        CHECK(s.sc.x == Approx(0.5).margin(1e-12));
        CHECK(s.sc.y == Approx(0.5).margin(1e-12));
    }
    // Every direction lands inside the map of the face cube_face picks.
    std::mt19937 rng(3);
    std::normal_distribution<double> g;
    for (int k = 0; k < 2000; ++k) {
        INFO("direction " << k);
        const glm::dvec3 d = glm::normalize(glm::dvec3(g(rng), g(rng), g(rng)));
        const int f = cube_face(d);
        REQUIRE(f >= 0);
        const ShadowCoord s = shadow_coord(point_light_face_camera(L, f, 0.1, 30).clip, L + 7.0 * d);
        CHECK(s.inside);
    }
    // On an edge (45°) the point is on the border of the chosen face's map.
    const ShadowCoord e = shadow_coord(point_light_face_camera(L, pos_x, 0.1, 30).clip, L + glm::dvec3(3, 3, 0));
    // (inside only up to rounding: sc may be 1 ± 1 ulp there, and then counts as outside.)
    CHECK(std::min(std::abs(e.sc.y), std::abs(1 - e.sc.y)) < 1e-9);
    CHECK(e.sc.x == Approx(0.5).margin(1e-12));
}

TEST_CASE("lab8.errata.not_only_point_lights", "[lab08][task:T6][points:0]") {
    // The notes (shadow mapping › 问题): "只能点光源、硬阴影" — read literally,
    // shadow maps work only for point lights. They work for every light whose
    // light comes from ONE point or ONE direction (a punctual light): a
    // directional light is one orthographic map (T1), a spot light one
    // perspective map (T2), and a point light — the costly case — a cube of six
    // perspective maps (T3). What is out of reach is an area light's soft shadow.
    // Expected values by analysis: an occluder O and a receiver P on the same
    // light ray land on the same map position, P deeper than O, so a map that
    // stores O's depth at that texel shadows P and lights a point Q off the ray.
    const glm::dvec3 O(0.2, 1.0, -0.3);
    struct Case {
        const char* name;
        LightCamera cam;
        glm::dvec3 P;  // on O's light ray, beyond O
    };
    const glm::dvec3 d = glm::normalize(glm::dvec3(-0.4, -1, -0.3));   // directional: along d
    const glm::dvec3 L(3, 5, 2);                                        // spot / point: from L
    const int face = cube_face(O - L);
    const Case cases[] = {
        {"directional light (orthographic map)", directional_light_camera(d, {{-4, -1, -4}, {4, 2, 4}}), O + 0.8 * d},
        {"spot light (perspective map)", spot_light_camera(L, O - L, glm::radians(40.0), 0.5, 20.0), L + 1.2 * (O - L)},
        {"point light (the cube face that sees O)", point_light_face_camera(L, face, 0.5, 20.0), L + 1.2 * (O - L)},
    };
    for (const Case& c : cases) {
        INFO(c.name);
        const ShadowCoord so = shadow_coord(c.cam.clip, O), sp = shadow_coord(c.cam.clip, c.P);
        REQUIRE(so.inside);
        REQUIRE(sp.inside);
        CHECK(sp.sc.x == Approx(so.sc.x).margin(1e-9));  // the same ray: the same map position
        CHECK(sp.sc.y == Approx(so.sc.y).margin(1e-9));
        CHECK(sp.sc.z > so.sc.z);                          // farther from the light
        // A 64×64 map that saw only O: P is in O's shadow; Q (off the ray) is lit.
        ShadowMap map;
        map.camera = c.cam;
        map.width = map.height = 64;
        map.depth.assign(64 * 64, 1.0f);
        const int i = std::min(63, static_cast<int>(so.sc.x * 64)), j = std::min(63, static_cast<int>(so.sc.y * 64));
        map.depth[static_cast<std::size_t>(j) * 64 + static_cast<std::size_t>(i)] = static_cast<float>(so.sc.z);
        CHECK(shadow_test(map, sp, 1e-5f) == 0.0f);
        const glm::dvec3 Q = c.P + glm::dvec3(1.5, 0, 0);
        const ShadowCoord sq = shadow_coord(c.cam.clip, Q);
        REQUIRE(sq.inside);
        CHECK(std::max(std::abs(sq.sc.x - so.sc.x), std::abs(sq.sc.y - so.sc.y)) * 64 > 1.5);  // another texel
        CHECK(shadow_test(map, sq, 1e-5f) == 1.0f);
    }
}

// Lab8.T4–T7 — projection into the light, bias, the single tap and PCF.
// Expected values: the frustum's geometry, hand values of c + s·tan θ, and
// maps whose texels are set by formula (coverage fractions counted by hand).
#include <functional>

#include "lab08_util.hpp"

using namespace lab8test;

namespace {
// A W×H map with texel (i, j) = f(i, j); camera irrelevant for T6/T7.
ShadowMap map_of(int w, int h, const std::function<float(int, int)>& f) {
    ShadowMap m;
    m.width = w;
    m.height = h;
    m.depth.resize(static_cast<std::size_t>(w) * h);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) m.depth[static_cast<std::size_t>(j) * w + i] = f(i, j);
    return m;
}
ShadowCoord at(double x, double y, double z) { return {{x, y, z}, true}; }
}  // namespace

TEST_CASE("lab8.project.near_far_corners", "[lab08][task:T4][points:3]") {
    // A spot light at the origin looking down −z, 90° cone, near 1, far 10.
    const LightCamera cam = spot_light_camera({0, 0, 0}, {0, 0, -1}, glm::radians(45.0), 1.0, 10.0);
    auto sc = [&](glm::dvec3 p) { return shadow_coord(cam.clip, p); };
    CHECK(sc({0, 0, -1}).sc.z == Approx(0.0).margin(1e-12));
    CHECK(sc({0, 0, -10}).sc.z == Approx(1.0).margin(1e-12));
    CHECK(sc({0, 0, -5}).sc.x == Approx(0.5).margin(1e-12));
    // Window depth of view distance z: f(z − n) / (z(f − n)) (the hyperbola of Lab 5).
    for (double z : {1.5, 2.0, 4.0, 9.0}) {
        INFO("view distance z = " << z);
        CHECK(sc({0, 0, -z}).sc.z == Approx(10.0 * (z - 1) / (z * 9.0)).margin(1e-12));
    }
    // The frustum's corners (tan 45° = 1: x = ±z at distance z) land on the corners of [0,1]².
    for (double z : {1.0, 10.0}) {
        INFO("view distance z = " << z);
        const ShadowCoord a = sc({-z, -z, -z}), b = sc({z, z, -z});
        CHECK(a.sc.x == Approx(0.0).margin(1e-12));
        CHECK(a.sc.y == Approx(0.0).margin(1e-12));
        CHECK(b.sc.x == Approx(1.0).margin(1e-12));
        CHECK(b.sc.y == Approx(1.0).margin(1e-12));
    }
    // Just inside the corners: inside (exactly on them rounding decides).
    CHECK(sc({-0.999 * 5, 0.999 * 5, -5}).inside);
    CHECK(sc({0.999 * 5, -0.999 * 5, -5}).inside);
    // Orthographic: linear depth, (distance − near)/(far − near).
    const LightCamera o = directional_light_camera({0, 0, -1}, {{-1, -1, -4}, {1, 1, 0}});
    for (double z : {0.0, -1.0, -2.5, -4.0}) {
        INFO("z = " << z);
        const double vz = -(o.view * glm::dvec4(0, 0, z, 1)).z;
        CHECK(shadow_coord(o.clip, {0, 0, z}).sc.z == Approx((vz - o.near) / (o.far - o.near)).margin(1e-12));
    }
}

TEST_CASE("lab8.project.outside_rule", "[lab08][task:T4][points:2][extreme]") {
    const LightCamera cam = spot_light_camera({0, 0, 0}, {0, 0, -1}, glm::radians(45.0), 1.0, 10.0);
    CHECK_FALSE(shadow_coord(cam.clip, {0, 0, 3}).inside);      // behind the light: w < 0
    CHECK_FALSE(shadow_coord(cam.clip, {0, 0, 0}).inside);      // at the light: w = 0
    CHECK_FALSE(shadow_coord(cam.clip, {0, 0, -0.5}).inside);   // before near
    CHECK_FALSE(shadow_coord(cam.clip, {0, 0, -11}).inside);    // beyond far
    CHECK_FALSE(shadow_coord(cam.clip, {6, 0, -5}).inside);     // outside the cone's square
    CHECK_FALSE(shadow_coord(cam.clip, {std::nan(""), 0, -5}).inside);
    CHECK(shadow_coord(cam.clip, {0, 0, -5}).inside);
    // Outside → lit, even over a map that shadows everything.
    const ShadowMap m = map_of(4, 4, [](int, int) { return 0.0f; });
    ShadowCoord out = shadow_coord(cam.clip, {0, 0, -11});
    CHECK(shadow_test(m, out, 0.0f) == 1.0f);
    CHECK(pcf(m, out, 0.0f, 5) == 1.0f);
    CHECK(shadow_test(m, at(0.5, 0.5, 0.5), 0.0f) == 0.0f);  // the same map shadows an inside point
}

TEST_CASE("lab8.bias.hand_values", "[lab08][task:T5][points:2]") {
    const ShadowBias b{0.001f, 0.002f, 0.01f};
    CHECK(depth_bias({0.004f, 0.0f, 0.05f}, 0.3) == Approx(0.004f));
    CHECK(depth_bias(b, 1.0) == Approx(0.001f));
    CHECK(depth_bias(b, std::sqrt(0.5)) == Approx(0.003f));             // tan 45° = 1
    CHECK(depth_bias(b, 0.5) == Approx(0.001f + 0.002f * std::sqrt(3.0f)));  // tan 60° = √3
    CHECK(depth_bias(b, 0.05) == Approx(0.01f));                          // c + s·19.97 > max: clamped
    CHECK(depth_bias(b, 1.0 + 1e-12) == Approx(0.001f));                  // rounding above 1
    CHECK_THROWS_AS(depth_bias({-0.001f, 0.0f, 0.01f}, 1.0), InputError);
    CHECK_THROWS_AS(depth_bias({0.001f, -1.0f, 0.01f}, 1.0), InputError);
    CHECK_THROWS_AS(depth_bias({0.02f, 0.0f, 0.01f}, 1.0), InputError);
}

TEST_CASE("lab8.bias.grazing_facing_away_nan", "[lab08][task:T5][points:1][extreme]") {
    const ShadowBias b{0.001f, 0.002f, 0.01f};
    CHECK(depth_bias(b, 0.0) == 0.01f);
    CHECK(depth_bias(b, -0.5) == 0.01f);
    CHECK(depth_bias(b, 1e-30) == 0.01f);
    CHECK(depth_bias(b, std::nan("")) == 0.01f);
}

TEST_CASE("lab8.compare.single_tap", "[lab08][task:T6][points:3]") {
    const ShadowMap flat = map_of(8, 8, [](int, int) { return 0.5f; });
    CHECK(shadow_test(flat, at(0.3, 0.3, 0.4), 0.0f) == 1.0f);    // in front of the stored surface
    CHECK(shadow_test(flat, at(0.3, 0.3, 0.6), 0.0f) == 0.0f);    // behind it
    CHECK(shadow_test(flat, at(0.3, 0.3, 0.5), 0.0f) == 1.0f);    // the surface itself (not >)
    CHECK(shadow_test(flat, at(0.3, 0.3, 0.504), 0.005f) == 1.0f);  // within the bias
    CHECK(shadow_test(flat, at(0.3, 0.3, 0.506), 0.005f) == 0.0f);
    // Texel selection: texel (i, j) holds (i + 8j)/100; a point shadowed only by its own texel.
    const ShadowMap id = map_of(8, 8, [](int i, int j) { return static_cast<float>(i + 8 * j) / 100.0f; });
    for (int j = 0; j < 8; ++j)
        for (int i = 0; i < 8; ++i) {
            const double z = (i + 8 * j) / 100.0 + 0.005;  // just behind texel (i, j)'s depth
            for (double fx : {0.0, 0.5, 0.999}) {
                const double x = (i + fx) / 8.0, y = (j + 0.25) / 8.0;
                INFO("texel " << i << "," << j << " fx " << fx);
                CHECK(shadow_test(id, at(x, y, z), 0.0f) == 0.0f);
                CHECK(shadow_test(id, at(x, y, z - 0.01), 0.0f) == 1.0f);
            }
        }
    // sc = 1 is the last texel.
    CHECK(shadow_test(id, at(1.0, 1.0, 0.64), 0.0f) == 0.0f);
    CHECK(shadow_test(id, at(1.0, 1.0, 0.62), 0.0f) == 1.0f);
}

TEST_CASE("lab8.compare.one_by_one_map", "[lab08][task:T6][points:2][extreme]") {
    const ShadowMap one = map_of(1, 1, [](int, int) { return 0.25f; });
    for (double x : {0.0, 0.3, 1.0}) {
        INFO("sc = (" << x << ", " << 1 - x << ")");
        CHECK(shadow_test(one, at(x, 1 - x, 0.3), 0.0f) == 0.0f);
        CHECK(shadow_test(one, at(x, 1 - x, 0.2), 0.0f) == 1.0f);
        CHECK(pcf(one, at(x, 1 - x, 0.3), 0.0f, 7) == 0.0f);  // every tap clamps to the one texel
        CHECK(pcf(one, at(x, 1 - x, 0.2), 0.0f, 7) == 1.0f);
    }
}

TEST_CASE("lab8.pcf.straight_edge_coverage", "[lab08][task:T7][points:4]") {
    // Columns i < 10 hold an occluder (depth 0.1), the rest nothing (1): a
    // straight vertical shadow edge at x = 10 texels. A receiver at depth 0.5
    // centred on column c sees k columns c − r … c + r; the lit fraction is
    // (number of those columns ≥ 10)/k, for every row.
    const ShadowMap m = map_of(32, 16, [](int i, int) { return i < 10 ? 0.1f : 1.0f; });
    for (int k : {1, 3, 5, 7}) {
        const int r = (k - 1) / 2;
        for (int c = 2; c < 20; ++c) {
            const int lit = std::clamp(c + r - 10 + 1, 0, k);
            const double x = (c + 0.5) / 32.0;
            for (double y : {0.3, 0.7}) {
                INFO("k " << k << " column " << c);
                CHECK(pcf(m, at(x, y, 0.5), 0.0f, k) == Approx(static_cast<double>(lit) / k).margin(1e-6));
            }
        }
    }
    // The same edge horizontal.
    const ShadowMap h = map_of(16, 32, [](int, int j) { return j < 10 ? 0.1f : 1.0f; });
    for (int c = 5; c < 15; ++c) {
        INFO("row " << c);
        CHECK(pcf(h, at(0.5, (c + 0.5) / 32.0, 0.5), 0.0f, 5) == Approx(std::clamp(c + 2 - 10 + 1, 0, 5) / 5.0).margin(1e-6));
    }
    // k = 1 is the single tap.
    for (int c = 0; c < 32; ++c) {
        INFO("column " << c);
        CHECK(pcf(m, at((c + 0.5) / 32.0, 0.5, 0.5), 0.0f, 1) == shadow_test(m, at((c + 0.5) / 32.0, 0.5, 0.5), 0.0f));
    }
}

TEST_CASE("lab8.pcf.map_border_and_errors", "[lab08][task:T7][points:1]") {
    // At the map's border the taps clamp to the edge texels: a map lit only in column 0.
    const ShadowMap m = map_of(8, 8, [](int i, int) { return i == 0 ? 1.0f : 0.0f; });
    CHECK(pcf(m, at(0.01, 0.5, 0.5), 0.0f, 3) == Approx(2.0 / 3.0).margin(1e-6));  // columns −1→0, 0, 1
    CHECK(pcf(m, at(0.01, 0.5, 0.5), 0.0f, 7) == Approx(4.0 / 7.0).margin(1e-6));  // −3..−1 → 0, 0, 1..3
    CHECK(pcf(m, at(0.99, 0.5, 0.5), 0.0f, 3) == 0.0f);
    for (int k : {0, 2, 4, 9, -1}) {
        INFO("pcf k = " << k);
        CHECK_THROWS_AS(pcf(m, at(0.5, 0.5, 0.5), 0.0f, k), InputError);
    }
}

// Lab5.T1: the stored depth (window depth) and the depth test. The reference
// for the mapping is OpenGL's, computed with GLM (glm::perspective puts the
// near plane at NDC z = −1; our NDC z is its negation, docs/conventions.md).
#include "support/catch.hpp"

#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "05_visibility/visibility.hpp"

using namespace rasterlab;
using namespace rasterlab::lab5;

TEST_CASE("lab5.depth.window_depth_mapping", "[lab05][task:T1][points:4]") {
    CHECK(window_depth(1.0) == 0.0);   // near plane
    CHECK(window_depth(-1.0) == 1.0);  // far plane
    CHECK(window_depth(0.0) == 0.5);
    CHECK(window_depth(0.5) == 0.25);
    // Monotone: a larger NDC z (nearer, Lab 2) is a smaller window depth.
    double prev = window_depth(1.0);
    for (int i = 1; i <= 200; ++i) {
        INFO("window_depth(" << 1.0 - i / 100.0 << ") against window_depth(" << 1.0 - (i - 1) / 100.0 << ")");
        const double d = window_depth(1.0 - i / 100.0);
        CHECK(d > prev);
        prev = d;
    }
}

TEST_CASE("lab5.depth.matches_opengl_window_depth", "[lab05][task:T1][points:3]") {
    // Points on the view axis at distances 0.1 .. 100 (the benchmark's near/far):
    // OpenGL's window depth is (z_gl/w_gl + 1)/2 with glm::perspective; ours is
    // window_depth(z_ndc) with z_ndc = −z_gl/w_gl (Lab 2's convention).
    const glm::dmat4 proj = glm::perspective(glm::radians(45.0), 16.0 / 9.0, 0.1, 100.0);
    for (double dist : {0.1, 0.11, 0.5, 1.0, 4.0, 10.0, 50.0, 99.9, 100.0}) {
        const glm::dvec4 c = proj * glm::dvec4(0.3, -0.2, -dist, 1.0);
        const double gl = (c.z / c.w + 1.0) / 2.0;
        INFO("distance " << dist);
        CHECK(window_depth(-c.z / c.w) == Approx(gl).margin(1e-12));
    }
}

TEST_CASE("lab5.depth.less_test", "[lab05][task:T1][points:3]") {
    CHECK(depth_less(0.25f, 0.5f));
    CHECK_FALSE(depth_less(0.5f, 0.25f));
    CHECK_FALSE(depth_less(0.5f, 0.5f));  // equal: the first surface keeps the pixel
    CHECK(depth_less(0.999999f, kDepthClear));
    CHECK_FALSE(depth_less(1.0f, kDepthClear));  // exactly at the far plane
    const float nan = std::numeric_limits<float>::quiet_NaN();
    CHECK_FALSE(depth_less(nan, 0.5f));
    CHECK_FALSE(depth_less(0.5f, nan));
}

TEST_CASE("lab5.depth.the_flipped_image_trap", "[lab05][task:T1][points:2]") {
    // Two points on the view axis, 1 and 10 units away (near 0.1, far 100). In
    // NDC (Lab 2) the NEARER one has the LARGER z; a LESS test on raw NDC z
    // would keep the farther one. The window depth orders them correctly.
    const double n = 0.1, f = 100.0;
    auto z_ndc = [&](double dist) { return -(((f + n) / (f - n)) - 2.0 * f * n / ((f - n) * dist)); };
    const double z_near = z_ndc(1.0), z_far = z_ndc(10.0);
    REQUIRE(z_near > z_far);  // the convention of Lab 2: larger z is nearer
    CHECK(depth_less(static_cast<float>(window_depth(z_near)), static_cast<float>(window_depth(z_far))));
    CHECK_FALSE(depth_less(static_cast<float>(window_depth(z_far)), static_cast<float>(window_depth(z_near))));
}

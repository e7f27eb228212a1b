// Lab 2 — the viewport (Lab2.T8) and the notes' open question about the squish
// (Lab2.T4, squished_z). Expected values: hand-derived.
#include "support/catch.hpp"

#include <cmath>

#include "02_viewing/viewing.hpp"
#include "lab02_util.hpp"
#include "rasterlab/error.hpp"

using namespace rasterlab::lab2;
using namespace lab2test;
using rasterlab::InputError;

// ---------------------------------------------------------------- Lab2.T8 viewport

TEST_CASE("lab2.viewport.hand_values", "[lab02][task:T8][points:4]") {
    const int w = 640, h = 480;
    const glm::mat4 m = m_viewport(w, h);
    // The notes' matrix, exactly (halves of integers are exact in float).
    glm::dmat4 e(1.0);
    e[0][0] = 320;
    e[1][1] = 240;
    e[3][0] = 320;
    e[3][1] = 240;
    CHECK(close(m, e, 0.0));
    // NDC corners → image corners; y up: NDC (−1, −1) is the bottom-left corner (0, 0).
    CHECK(max_abs_diff(project(m, {-1, -1, 0}), {0, 0, 0}) == 0.0);
    CHECK(max_abs_diff(project(m, {1, 1, 0}), {640, 480, 0}) == 0.0);
    CHECK(max_abs_diff(project(m, {1, -1, 0}), {640, 0, 0}) == 0.0);
    CHECK(max_abs_diff(project(m, {0, 0, 0}), {320, 240, 0}) == 0.0);
    // Pixel (x, y)'s centre (x + 0.5, y + 0.5) is NDC ((2x + 1)/w − 1, (2y + 1)/h − 1).
    for (const auto& px : {glm::ivec2(0, 0), glm::ivec2(10, 20), glm::ivec2(639, 479)}) {
        INFO("the centre of pixel (" << px.x << ", " << px.y << ")");
        const glm::dvec3 ndc((2.0 * px.x + 1) / w - 1, (2.0 * px.y + 1) / h - 1, 0);
        CHECK(max_abs_diff(project(m, ndc), {px.x + 0.5, px.y + 0.5, 0}) <= 1e-9);
    }
}

TEST_CASE("lab2.viewport.z_passes_through", "[lab02][task:T8][points:1]") {
    const glm::mat4 m = m_viewport(1920, 1080);
    for (double z : {-1.0, -0.25, 0.0, 0.7, 1.0}) {
        INFO("NDC z = " << z);
        CHECK(project(m, {0.5, -0.5, z}).z == z);
    }
    REQUIRE_THROWS_AS(m_viewport(0, 10), InputError);
    REQUIRE_THROWS_AS(m_viewport(10, -1), InputError);
}

// ---------------------------------------------------------------- the open question

TEST_CASE("lab2.squished_z.toward_far_plane", "[lab02][task:T4][points:4]") {
    // 进行挤压后在近平面和远平面之间的点会怎么移动？ z' = n + f − nf/z, and
    // z' − z = −(z − n)(z − f)/z < 0 for f < z < n < 0: toward the FAR plane.
    // Dyadic n, f: n·f/n and n·f/f are exact, so the planes are fixed EXACTLY.
    const double planes[][2] = {{-1, -10}, {-0.5, -8}, {-0.125, -100}, {-2, -2.5}};
    for (const auto& nf : planes) {
        const double n = nf[0], f = nf[1];
        INFO("n = " << n << ", f = " << f);
        CHECK(squished_z(n, n, f) == n);
        CHECK(squished_z(f, n, f) == f);
        int moved_toward_far = 0;
        const int steps = 1000;
        for (int k = 1; k < steps; ++k) {
            const double z = n + (f - n) * k / steps;  // strictly between the planes
            const double zp = squished_z(z, n, f);
            INFO("z = " << z << " → squished_z = " << zp);
            CHECK(zp == Approx(n + f - n * f / z).epsilon(1e-14));
            if (zp < z && zp > f) ++moved_toward_far;  // moved toward far, but not past it
        }
        CHECK(moved_toward_far == steps - 1);
    }
    // One point by hand: n = −1, f = −10, z = −2 → z' = −11 + 5 = −6 (from −2: toward −10).
    CHECK(squished_z(-2, -1, -10) == -6.0);
    REQUIRE_THROWS_AS(squished_z(0, -1, -10), InputError);
    REQUIRE_THROWS_AS(squished_z(-2, 1, -10), InputError);
}

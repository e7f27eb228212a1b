// Lab7.T1 — perspective-correct interpolation. Expected values from analysis
// (hand values at an edge midpoint, the closed-form worst case (√r − 1)/(√r + 1))
// and from a ray cast of the 3D triangle, independent of the code under test.
#include "support/catch.hpp"

#include <cmath>

#include "03_rasterization/rasterization.hpp"
#include "lab07_util.hpp"

using namespace lab7test;

namespace {
// A pinhole camera at the origin looking down −z: screen = c + f·(x, y)/w, w = −z.
constexpr double kF = 200.0, kCx = 160.0, kCy = 120.0;
glm::dvec2 project(const glm::dvec3& p) { return {kCx + kF * p.x / -p.z, kCy + kF * p.y / -p.z}; }

// The tilted triangle: A and B at depth 1, C at depth 4 (a floor seen from above it).
const glm::dvec3 A(-1, -1, -1), B(1, -1, -1), C(0, -1, -4);
const glm::dvec2 uvA(0, 0), uvB(1, 0), uvC(0.5, 1);

// uv of the 3D point seen through screen point p (ray cast onto the plane y = −1).
glm::dvec2 ray_cast_uv(glm::dvec2 p) {
    const glm::dvec3 dir((p.x - kCx) / kF, (p.y - kCy) / kF, -1.0);
    const double t = -1.0 / dir.y;  // y = −1
    const glm::dvec3 x = t * dir;
    // 3D barycentric coordinates of x in ABC (in the plane y = −1: 2D in x, z).
    const glm::dvec2 a(A.x, A.z), b(B.x, B.z), c(C.x, C.z), q(x.x, x.z);
    const double area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const double wb = ((q.x - a.x) * (c.y - a.y) - (q.y - a.y) * (c.x - a.x)) / area;
    const double wc = ((b.x - a.x) * (q.y - a.y) - (b.y - a.y) * (q.x - a.x)) / area;
    return (1 - wb - wc) * uvA + wb * uvB + wc * uvC;
}
}  // namespace

TEST_CASE("lab7.perspective.equal_w_is_screen", "[lab07][task:T1][points:1]") {
    const glm::dvec3 l(0.2, 0.3, 0.5);
    const glm::dvec3 w = perspective_weights(l, glm::dvec3(0.25));
    CHECK(w.x == Approx(0.2).margin(1e-15));
    CHECK(w.y == Approx(0.3).margin(1e-15));
    CHECK(w.z == Approx(0.5).margin(1e-15));
    // Vertices stay vertices whatever the depths.
    const glm::dvec3 v = perspective_weights(glm::dvec3(0, 1, 0), glm::dvec3(1, 0.1, 0.01));
    CHECK(v == glm::dvec3(0, 1, 0));
}

TEST_CASE("lab7.perspective.edge_midpoint_hand_value", "[lab07][task:T1][points:2]") {
    // The screen midpoint of edge A (w = 1) – C (w = 4): λ = (½, 0, ½). The 3D
    // point there is at parameter (½·¼)/(½·1 + ½·¼) = 0.2 from A, not 0.5.
    const glm::dvec3 w = perspective_weights(glm::dvec3(0.5, 0, 0.5), glm::dvec3(1.0, 1.0, 0.25));
    CHECK(w.x == Approx(0.8).margin(1e-15));
    CHECK(w.z == Approx(0.2).margin(1e-15));
    CHECK(w.x + w.y + w.z == Approx(1.0).margin(1e-15));
    // And the ray cast agrees: uv there is 0.8·uvA + 0.2·uvC.
    const glm::dvec2 mid = 0.5 * (project(A) + project(C));
    const glm::dvec2 truth = ray_cast_uv(mid);
    CHECK(truth.x == Approx(0.8 * uvA.x + 0.2 * uvC.x).margin(1e-12));
    CHECK(truth.y == Approx(0.8 * uvA.y + 0.2 * uvC.y).margin(1e-12));
}

TEST_CASE("lab7.perspective.tilted_plane_vs_raycast", "[lab07][task:T1][points:3]") {
    // Every pixel centre inside the projected triangle: perspective-correct uv
    // equals the ray cast; screen-space uv is wrong by up to (√r − 1)/(√r + 1)
    // of the uv range along a line whose end depths have ratio r (here r = 4:
    // 1/3 of v's range, i.e. 171 texels of a 512² texture).
    const glm::dvec2 a = project(A), b = project(B), c = project(C);
    const glm::dvec3 inv_w(1.0, 1.0, 0.25);
    double max_persp = 0, max_screen = 0;
    int inside = 0;
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) {
            const glm::dvec2 p(x + 0.5, y + 0.5);
            const glm::dvec3 l = rasterlab::lab3::barycentric(p, a, b, c);
            if (l.x < 0 || l.y < 0 || l.z < 0) continue;
            ++inside;
            const glm::dvec3 w = perspective_weights(l, inv_w);
            const glm::dvec2 persp = w.x * uvA + w.y * uvB + w.z * uvC;
            const glm::dvec2 screen = l.x * uvA + l.y * uvB + l.z * uvC;
            const glm::dvec2 truth = ray_cast_uv(p);
            max_persp = std::max(max_persp, glm::length(persp - truth));
            max_screen = std::max(max_screen, std::abs(screen.y - truth.y));
        }
    INFO("pixels inside: " << inside << ", max |uv − ray cast|: perspective-correct " << max_persp
                           << ", screen-space (v) " << max_screen << " = " << max_screen * 512 << " texels of 512");
    REQUIRE(inside > 1000);
    CHECK(max_persp < 1e-9);
    // v along the line from the near edge (w = 1) to C (w = 4): worst error 1/3.
    CHECK(max_screen <= 1.0 / 3.0 + 1e-9);
    CHECK(max_screen > 0.32);
}

TEST_CASE("lab7.perspective.degenerate", "[lab07][task:T1][points:1][extreme]") {
    // A zero or non-finite denominator returns λ unchanged (no NaN).
    const glm::dvec3 l(0.25, 0.25, 0.5);
    CHECK(perspective_weights(l, glm::dvec3(0.0)) == l);
    const glm::dvec3 n = perspective_weights(l, glm::dvec3(std::nan(""), 1, 1));
    CHECK(n == l);
    const glm::dvec3 i = perspective_weights(l, glm::dvec3(INFINITY, 1, 1));
    CHECK(i == l);
    // Very different depths (near 1e-3, far 1e6): still sums to 1, finite.
    const glm::dvec3 w = perspective_weights(glm::dvec3(1.0 / 3), glm::dvec3(1e3, 1e-6, 1.0));
    CHECK(w.x + w.y + w.z == Approx(1.0).margin(1e-12));
    CHECK(w.x > 0.99);
}

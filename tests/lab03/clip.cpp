// Lab3.T1 — clip_triangle. Expected values from analysis: the inside
// inequalities of each plane and the linear combination of the input vertices.
#include "support/catch.hpp"

#include <cmath>

#include "lab03_util.hpp"

using namespace lab3test;

namespace {
bool inside_volume(const Vec4& p, double g, double tol) {
    return p.w > 0 && p.z <= p.w + tol && p.z >= -p.w - tol && p.x <= g * p.w + tol && p.x >= -g * p.w - tol &&
           p.y <= g * p.w + tol && p.y >= -g * p.w - tol;
}
// Largest |position − bary-combination of the inputs| over the polygon.
double bary_error(const ClipPolygon& poly, const Vec4& a, const Vec4& b, const Vec4& c) {
    double e = 0;
    for (int i = 0; i < poly.count; ++i) {
        const ClipVertex& v = poly.v[static_cast<std::size_t>(i)];
        const Vec4 r = v.bary.x * a + v.bary.y * b + v.bary.z * c;
        for (int k = 0; k < 4; ++k) e = std::max(e, std::abs(r[k] - v.clip[k]));
        e = std::max(e, std::abs(v.bary.x + v.bary.y + v.bary.z - 1.0));
    }
    return e;
}
}  // namespace

TEST_CASE("lab3.clip.inside_unchanged", "[lab03][task:T1][points:4]") {
    const Vec4 a(-0.5, -0.5, 0.2, 1.0), b(0.5, -0.5, 0.1, 1.0), c(0.0, 0.5, -0.3, 2.0);
    const ClipPolygon p = clip_triangle(a, b, c, 2.0);
    REQUIRE(p.count == 3);
    CHECK(p.v[0].clip == a);
    CHECK(p.v[1].clip == b);
    CHECK(p.v[2].clip == c);
    CHECK(p.v[0].bary == Vec3(1, 0, 0));
    CHECK(p.v[1].bary == Vec3(0, 1, 0));
    CHECK(p.v[2].bary == Vec3(0, 0, 1));
}

TEST_CASE("lab3.clip.one_vertex_past_near", "[lab03][task:T1][points:4]") {
    // c has z > w: beyond the plane z = w. The edges b→c and c→a cross it
    // where w − z = 0: the result is a quadrilateral.
    const Vec4 a(-0.5, -0.5, 0.0, 1.0), b(0.5, -0.5, 0.0, 1.0), c(0.0, 0.5, 3.0, 1.0);
    const ClipPolygon p = clip_triangle(a, b, c, 2.0);
    REQUIRE(p.count == 4);
    int on_plane = 0;
    for (int i = 0; i < p.count; ++i) {
        const Vec4& v = p.v[static_cast<std::size_t>(i)].clip;
        INFO("output vertex " << i << " of " << p.count << ": clip (" << v.x << ", " << v.y << ", " << v.z << ", " << v.w
                              << ")");
        CHECK(inside_volume(v, 2.0, 1e-12));
        if (std::abs(v.w - v.z) < 1e-12) ++on_plane;
    }
    CHECK(on_plane == 2);
    CHECK(bary_error(p, a, b, c) < 1e-12);
    // By hand: from a toward c, w − z = 1 − 3t vanishes at t = 1/3: bary (2/3, 0, 1/3).
    bool found = false;
    for (int i = 0; i < p.count; ++i) {
        const Vec3& w = p.v[static_cast<std::size_t>(i)].bary;
        if (std::abs(w.x - 2.0 / 3.0) < 1e-12 && std::abs(w.z - 1.0 / 3.0) < 1e-12) found = true;
    }
    CHECK(found);
}

TEST_CASE("lab3.clip.all_behind_camera", "[lab03][task:T1][points:3][extreme]") {
    // w < 0 for all three vertices: nothing is visible, whatever x, y, z say.
    const ClipPolygon p = clip_triangle(Vec4(0.1, 0.1, 0.5, -1.0), Vec4(0.3, 0.1, -0.5, -2.0),
                                        Vec4(0.1, 0.4, 0.0, -0.5), 2.0);
    CHECK(p.count == 0);
    // A triangle entirely beyond the far side (z < −w) is empty too.
    const ClipPolygon q = clip_triangle(Vec4(0, 0, -5, 1), Vec4(1, 0, -5, 1), Vec4(0, 1, -5, 1), 2.0);
    CHECK(q.count == 0);
    // Non-finite input: empty, never NaN.
    const double nan = std::nan("");
    CHECK(clip_triangle(Vec4(nan, 0, 0, 1), Vec4(1, 0, 0, 1), Vec4(0, 1, 0, 1), 2.0).count == 0);
}

TEST_CASE("lab3.clip.crossing_w0", "[lab03][task:T1][points:4][extreme]") {
    // One vertex in front (w = 1), two behind the eye (w = −1): dividing these
    // by w would flip them to the wrong side of the screen. Only the visible
    // part may remain, with w > 0 everywhere.
    const Vec4 a(0.0, 0.0, 0.0, 1.0), b(3.0, 0.0, 1.0, -1.0), c(0.0, 3.0, 1.0, -1.0);
    const ClipPolygon p = clip_triangle(a, b, c, 4.0);
    REQUIRE(p.count >= 3);
    for (int i = 0; i < p.count; ++i) {
        const Vec4& v = p.v[static_cast<std::size_t>(i)].clip;
        INFO("output vertex " << i << " of " << p.count << ": clip (" << v.x << ", " << v.y << ", " << v.z << ", " << v.w
                              << ")");
        CHECK(std::isfinite(v.x));
        CHECK(v.w > 0);
        CHECK(inside_volume(v, 4.0, 1e-12));
    }
    CHECK(bary_error(p, a, b, c) < 1e-12);
}

TEST_CASE("lab3.clip.guard_band", "[lab03][task:T1][points:3]") {
    // x reaches 100·w: beyond a guard band of G = 10, cut at x = G·w.
    const Vec4 a(-1, -1, 0, 1), b(100, -1, 0, 1), c(-1, 1, 0, 1);
    const ClipPolygon p = clip_triangle(a, b, c, 10.0);
    REQUIRE(p.count == 4);
    double max_x = -1e300;
    for (int i = 0; i < p.count; ++i) {
        const Vec4& v = p.v[static_cast<std::size_t>(i)].clip;
        INFO("output vertex " << i << " of " << p.count << ": clip (" << v.x << ", " << v.y << ", " << v.z << ", " << v.w
                              << ")");
        CHECK(inside_volume(v, 10.0, 1e-12));
        max_x = std::max(max_x, v.x / v.w);
    }
    CHECK(max_x == Approx(10.0).epsilon(1e-12));
    CHECK(bary_error(p, a, b, c) < 1e-12);
}

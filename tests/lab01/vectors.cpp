// Lab 1, Part A — vectors: angles, projection, forward/backward, left/right,
// inside a triangle. Expected values are hand-derived (exact where the inputs
// are dyadic, so the floating-point results are exact too).
#include "support/catch.hpp"

#include <cmath>

#include "01_transforms/transforms.hpp"
#include "lab01_util.hpp"

using namespace rasterlab::lab1;
using lab1test::max_abs_diff;
using lab1test::pi;
using lab1test::show;

TEST_CASE("lab1.vectors.angle.basic", "[lab01][task:T1][points:2]") {
    CHECK(std::abs(angle_between(Vec3(1, 0, 0), Vec3(0, 1, 0)) - pi / 2) <= 1e-15);
    CHECK(std::abs(angle_between(Vec3(2, 0, 0), Vec3(0, 0, -3)) - pi / 2) <= 1e-15);
    // 60°: (1,0,0)·(1,√3,0) = 1, lengths 1 and 2 ⇒ cos θ = 1/2.
    CHECK(std::abs(angle_between(Vec3(1, 0, 0), Vec3(1, std::sqrt(3.0), 0)) - pi / 3) <= 1e-15);
    // 135°, not unit, out of the xy plane: (0,1,1) and (0,-2,0).
    CHECK(std::abs(angle_between(Vec3(0, 1, 1), Vec3(0, -2, 0)) - 3 * pi / 4) <= 1e-15);
    // Symmetric.
    const Vec3 a(1, 2, 3), b(-4, 0.5, 2);
    CHECK(angle_between(a, b) == Approx(angle_between(b, a)).epsilon(1e-15));
}

TEST_CASE("lab1.vectors.angle.nearly_parallel", "[lab01][task:T1][points:3][extreme]") {
    // a = (1,1,0), b = (1+t, 1−t, 0) with t = 2^-27 ≈ 7.5e-9: every input is exact,
    // a×b = (0,0,−2t), a·b = 2, so the true angle is atan(t) (≈ t).
    const double t = std::ldexp(1.0, -27);
    const Vec3 a(1, 1, 0);
    const Vec3 b(1 + t, 1 - t, 0);
    const double truth = std::atan(t);
    const double good = angle_between(a, b);
    const double bad = angle_between_acos(a, b);
    INFO("atan2 form " << good << ", acos form " << bad << ", truth " << truth);
    // (the bounds, ~3e-24 and ~7e-19, are below the 17 decimals of the failure message)
    INFO("errors: atan2 form " << std::abs(good - truth) << " (bound " << 4e-16 * truth << "), acos form "
                               << std::abs(bad - truth) << " (at least " << 1e-10 * truth << ")");
    CHECK(std::abs(good - truth) <= 4e-16 * truth);  // a few ulp, relative
    // cos θ = 1 − t²/2 = 1 − 2.8e-17 is not representable: acos sees 1 (or the
    // next double below 1) and returns 0 or ~2e-8. Visibly wrong.
    CHECK(std::abs(bad - truth) >= 1e-10 * truth);

    // Antiparallel: b = (−1−t, −1+t, 0): a×b = (0,0,2t), a·b = −2, angle π − atan(t).
    const Vec3 c(-1 - t, -1 + t, 0);
    const double truth_pi = pi - std::atan(t);
    CHECK(std::abs(angle_between(a, c) - truth_pi) <= 1e-15);
    CHECK(std::abs(angle_between_acos(a, c) - truth_pi) >= 1e-10);
}

TEST_CASE("lab1.vectors.angle.zero_vector", "[lab01][task:T1][points:2][extreme]") {
    // Documented policy: the angle with a zero vector is 0, never NaN.
    const Vec3 z(0.0), a(1, 2, 3);
    CHECK(angle_between(z, a) == 0.0);
    CHECK(angle_between(a, z) == 0.0);
    CHECK(angle_between(z, z) == 0.0);
    CHECK(angle_between_acos(z, a) == 0.0);
    CHECK(angle_between_acos(z, z) == 0.0);
}

TEST_CASE("lab1.vectors.angle_acos.basic", "[lab01][task:T1][points:2]") {
    CHECK(std::abs(angle_between_acos(Vec3(1, 0, 0), Vec3(1, std::sqrt(3.0), 0)) - pi / 3) <= 1e-15);
    CHECK(std::abs(angle_between_acos(Vec3(0, 1, 1), Vec3(0, -2, 0)) - 3 * pi / 4) <= 1e-15);
    // Parallel vectors whose cosine rounds above 1 must be clamped, not NaN.
    for (const Vec3 a : {Vec3(1, 2, 3), Vec3(0.1, 0.7, -0.3), Vec3(1e-3, 3, 7)}) {
        const Vec3 u = glm::normalize(a);
        for (double k : {1.0, 3.0, 0.1, 7.3}) {
            const double same = angle_between_acos(u, k * u);
            const double opposite = angle_between_acos(u, -k * u);
            INFO("a = (" << a.x << "," << a.y << "," << a.z << "), k = " << k);
            CHECK(std::isfinite(same));
            CHECK(same <= 1e-7);
            CHECK(std::isfinite(opposite));
            CHECK(opposite >= pi - 1e-7);
        }
    }
}

TEST_CASE("lab1.vectors.projection", "[lab01][task:T2][points:2]") {
    CHECK(max_abs_diff(project_onto(Vec3(3, 4, 0), Vec3(2, 0, 0)), Vec3(3, 0, 0)) == 0.0);
    // (1,2,3) onto (1,1,1): (6/3)·(1,1,1) = (2,2,2).
    CHECK(max_abs_diff(project_onto(Vec3(1, 2, 3), Vec3(1, 1, 1)), Vec3(2, 2, 2)) <= 1e-15);
    // Onto a vector pointing away: the projection keeps a's line, points backwards.
    CHECK(max_abs_diff(project_onto(Vec3(1, 5, 0), Vec3(-4, 0, 0)), Vec3(1, 0, 0)) <= 1e-15);
    // The length of a does not matter.
    CHECK(max_abs_diff(project_onto(Vec3(1, 2, 3), Vec3(0, 0, 1e-3)), Vec3(0, 0, 3)) <= 1e-12);
    // Policy: a = 0 has no direction ⇒ the zero vector.
    CHECK(project_onto(Vec3(1, 2, 3), Vec3(0.0)) == Vec3(0.0));
}

TEST_CASE("lab1.vectors.decompose", "[lab01][task:T2][points:2]") {
    const Decomposition d = decompose(Vec3(1, 2, 3), Vec3(0, 0, 5));
    CHECK(max_abs_diff(d.parallel, Vec3(0, 0, 3)) <= 1e-15);
    CHECK(max_abs_diff(d.perpendicular, Vec3(1, 2, 0)) <= 1e-15);

    const Vec3 a(2, -1, 0.5), b(-0.3, 4, 1.25);
    const Decomposition e = decompose(b, a);
    CHECK(max_abs_diff(e.parallel + e.perpendicular, b) <= 1e-15);
    CHECK(std::abs(glm::dot(e.perpendicular, a)) <= 1e-14);
    CHECK(glm::length(glm::cross(e.parallel, a)) <= 1e-14);

    const Decomposition z = decompose(b, Vec3(0.0));  // policy: everything is perpendicular
    CHECK(z.parallel == Vec3(0.0));
    CHECK(z.perpendicular == b);
}

TEST_CASE("lab1.vectors.facing", "[lab01][task:T3][points:2]") {
    // facing(b, forward): the vector asked about first, the reference second
    // (the notes' b and a; the header's Part A).
    const Vec3 forward(0, 0, -1);  // the camera's gaze in this course
    CHECK(facing(Vec3(1, 0, -2), forward) == Facing::forward);
    CHECK(facing(Vec3(0, 5, 0.5), forward) == Facing::backward);
    CHECK(facing(Vec3(1, 1, 0), forward) == Facing::perpendicular);
    CHECK(facing(Vec3(0.0), forward) == Facing::perpendicular);
    // Only the sign matters, not the lengths.
    CHECK(facing(Vec3(1e6, -1e6, 3), Vec3(1e-9, 0, 0)) == Facing::forward);
}

TEST_CASE("lab1.vectors.side_of", "[lab01][task:T4][points:2]") {
    // cross2d is the z of the 3D cross product of (a, 0) and (b, 0).
    const Vec2 a(3, -2), b(5, 7);
    CHECK(cross2d(a, b) == glm::cross(Vec3(a, 0), Vec3(b, 0)).z);
    CHECK(cross2d(a, b) == 31.0);  // 3·7 − (−2)·5

    const Vec2 x(1, 0);
    CHECK(side_of(Vec2(0, 1), x) == Side::left);     // ŷ is a CCW turn from x̂
    CHECK(side_of(Vec2(1, 1), x) == Side::left);
    CHECK(side_of(Vec2(-1, 0.5), x) == Side::left);  // behind, but still left
    CHECK(side_of(Vec2(0, -1), x) == Side::right);
    CHECK(side_of(Vec2(2, 0), x) == Side::collinear);
    CHECK(side_of(Vec2(-1, 0), x) == Side::collinear);
    CHECK(side_of(Vec2(0, 0), x) == Side::collinear);
}

TEST_CASE("lab1.errata.cross_left_right", "[lab01][task:T4][points:2]") {
    // The notes' summary: "a×b toward +z ⇒ a is left of b". With a = x̂, b = ŷ,
    // a×b = +ẑ, yet ŷ is a 90° counter-clockwise turn from x̂: b is left of a.
    const Vec2 a(1, 0), b(0, 1);
    REQUIRE(cross2d(a, b) > 0.0);
    CHECK(glm::cross(Vec3(a, 0), Vec3(b, 0)).z > 0.0);
    CHECK(side_of(b, a) == Side::left);   // the correct rule
    CHECK(side_of(a, b) == Side::right);  // the notes' rule would say left
}

TEST_CASE("lab1.vectors.inside_triangle.both_windings", "[lab01][task:T5][points:3]") {
    const Vec2 A(0, 0), B(4, 0), C(0, 4);
    const Vec2 inside[] = {Vec2(1, 1), Vec2(0.5, 3), Vec2(3, 0.5), Vec2(1.3, 1.3)};
    const Vec2 outside[] = {Vec2(3, 3), Vec2(-1, 1), Vec2(1, -0.01), Vec2(5, -1), Vec2(-1, -1),
                            Vec2(100, 100)};
    // All six vertex orders: three counter-clockwise, three clockwise.
    const Vec2 orders[6][3] = {{A, B, C}, {B, C, A}, {C, A, B}, {A, C, B}, {C, B, A}, {B, A, C}};
    const char* names[6] = {"A, B, C (counter-clockwise)", "B, C, A (counter-clockwise)",
                            "C, A, B (counter-clockwise)", "A, C, B (clockwise)",
                            "C, B, A (clockwise)",         "B, A, C (clockwise)"};
    for (int o = 0; o < 6; ++o) {
        const auto& t = orders[o];
        INFO("vertex order " << names[o] << " with A = (0, 0), B = (4, 0), C = (0, 4): point_in_triangle(p, "
                             << show(t[0]) << ", " << show(t[1]) << ", " << show(t[2]) << ")");
        for (const Vec2& p : inside) {
            INFO("p = " << show(p) << ", expected inside");
            CHECK(point_in_triangle(p, t[0], t[1], t[2]) == Coverage::inside);
        }
        for (const Vec2& p : outside) {
            INFO("p = " << show(p) << ", expected outside");
            CHECK(point_in_triangle(p, t[0], t[1], t[2]) == Coverage::outside);
        }
    }
}

TEST_CASE("lab1.vectors.inside_triangle.on_edge", "[lab01][task:T5][points:3][extreme]") {
    // Dyadic coordinates: every cross product is exact, so "on the edge" is exact.
    const Vec2 A(0.5, 0.25), B(4.5, 0.25), C(0.5, 4.25);
    const Vec2 edges[] = {Vec2(2, 0.25), Vec2(0.5, 2), Vec2(2.5, 2.25) /* on BC */, A, B, C};
    const Vec2 extensions[] = {Vec2(5, 0.25), Vec2(0.5, -1), Vec2(-0.5, 5.25) /* BC extended */};
    for (int winding = 0; winding < 2; ++winding) {
        const Vec2 b = winding ? C : B, c = winding ? B : C;
        INFO((winding ? "clockwise" : "counter-clockwise") << " triangle " << show(A) << ", " << show(b) << ", "
                                                            << show(c));
        for (const Vec2& p : edges) {
            INFO("winding " << winding << ", p = (" << p.x << ", " << p.y << ")");
            CHECK(point_in_triangle(p, A, b, c) == Coverage::on_edge);
        }
        for (const Vec2& p : extensions) {
            INFO("winding " << winding << ", p = (" << p.x << ", " << p.y << ")");
            CHECK(point_in_triangle(p, A, b, c) == Coverage::outside);
        }
    }
    // Degenerate (zero-area) triangles cover nothing, not even their own points.
    CHECK(point_in_triangle(Vec2(1, 1), Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)) == Coverage::outside);
    CHECK(point_in_triangle(Vec2(0.5, 0.5), Vec2(0, 0), Vec2(1, 1), Vec2(2, 2)) == Coverage::outside);
    CHECK(point_in_triangle(Vec2(1, 1), Vec2(1, 1), Vec2(1, 1), Vec2(1, 1)) == Coverage::outside);
}

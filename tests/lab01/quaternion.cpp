// Lab 1, Part F — quaternions (the notes' 待补), slerp, and keeping rotations
// orthonormal. Expected values from glm::angleAxis / mat3_cast / quat_cast /
// slerp and from hand-derived rotations.
#include "support/catch.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>

#include "01_transforms/transforms.hpp"
#include "lab01_util.hpp"
#include "rasterlab/error.hpp"

using namespace rasterlab::lab1;
using lab1test::max_abs_diff;
using lab1test::pi;
using lab1test::quat_distance;

namespace {
Quat aa(double angle, const Vec3& axis) { return glm::angleAxis(angle, glm::normalize(axis)); }
// The rotation angle (in [0, π]) that takes a to b, computed with GLM only.
double rotation_angle_between(const Quat& a, const Quat& b) {
    const Quat d = glm::conjugate(a) * b;
    return 2.0 * std::atan2(glm::length(Vec3(d.x, d.y, d.z)), std::abs(d.w));
}
double component_diff(const Quat& a, const Quat& b) {
    return std::max({std::abs(a.w - b.w), std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}
}  // namespace

TEST_CASE("lab1.quat.axis_angle", "[lab01][task:T12][points:2]") {
    const Vec3 axis(1, 2, 3);
    CHECK(component_diff(quat_from_axis_angle(axis, 1.1), aa(1.1, axis)) <= 1e-15);
    CHECK(component_diff(quat_from_axis_angle(0.01 * axis, -2.0), aa(-2.0, axis)) <= 1e-15);
    CHECK_THROWS_AS(quat_from_axis_angle(Vec3(0.0), 1.0), rasterlab::InputError);

    const Vec3 n = glm::normalize(axis);
    AxisAngle r = quat_to_axis_angle(aa(2.0, n));
    CHECK(std::abs(r.angle - 2.0) <= 1e-15);
    CHECK(max_abs_diff(r.axis, n) <= 1e-15);
    r = quat_to_axis_angle(-aa(2.0, n));  // −q: the same rotation
    CHECK(std::abs(r.angle - 2.0) <= 1e-15);
    CHECK(max_abs_diff(r.axis, n) <= 1e-15);
    // 5 rad about n is 2π − 5 rad about −n: the angle is reported in [0, π].
    r = quat_to_axis_angle(aa(5.0, n));
    CHECK(std::abs(r.angle - (2 * pi - 5.0)) <= 1e-14);
    CHECK(max_abs_diff(r.axis, -n) <= 1e-15);
    // A non-unit quaternion is normalised first.
    r = quat_to_axis_angle(3.0 * aa(0.5, n));
    CHECK(std::abs(r.angle - 0.5) <= 1e-15);
    // The identity: angle 0, axis x̂ by convention.
    r = quat_to_axis_angle(Quat(1, 0, 0, 0));
    CHECK(r.angle == 0.0);
    CHECK(r.axis == Vec3(1, 0, 0));
    CHECK_THROWS_AS(quat_to_axis_angle(Quat(0, 0, 0, 0)), rasterlab::InputError);
}

TEST_CASE("lab1.quat.to_matrix", "[lab01][task:T13][points:2]") {
    const Quat qs[] = {aa(0.3, Vec3(1, 0, 0)), aa(2.0, Vec3(1, 2, 3)), aa(-1.0, Vec3(-1, 0.2, 0.5)),
                       aa(pi, Vec3(0, 1, 1)), Quat(1, 0, 0, 0)};
    for (const Quat& q : qs) {
        INFO("q = (" << q.w << ", " << q.x << ", " << q.y << ", " << q.z << ")");
        CHECK(max_abs_diff(quat_to_matrix(q), glm::mat3_cast(q)) <= 1e-15);
        CHECK(max_abs_diff(quat_to_matrix(-q), glm::mat3_cast(q)) <= 1e-15);  // double cover
        // Any non-zero multiple is the same rotation.
        CHECK(max_abs_diff(quat_to_matrix(2.5 * q), glm::mat3_cast(q)) <= 1e-15);
    }
    CHECK_THROWS_AS(quat_to_matrix(Quat(0, 0, 0, 0)), rasterlab::InputError);
}

TEST_CASE("lab1.quat.from_matrix", "[lab01][task:T13][points:2]") {
    const Quat qs[] = {aa(0.3, Vec3(1, 0, 0)), aa(2.0, Vec3(1, 2, 3)), aa(-1.0, Vec3(-1, 0.2, 0.5)),
                       aa(2.9, Vec3(0, 1, 1)), aa(1.7, Vec3(0.1, 0.1, -1)), Quat(1, 0, 0, 0)};
    for (const Quat& q : qs) {
        INFO("q = (" << q.w << ", " << q.x << ", " << q.y << ", " << q.z << ")");
        const Mat3 r = glm::mat3_cast(q);
        const Quat got = matrix_to_quat(r);
        CHECK(got.w >= 0.0);  // sign policy
        CHECK(quat_distance(got, q) <= 1e-15);
        CHECK(quat_distance(got, glm::quat_cast(r)) <= 1e-15);
    }
}

TEST_CASE("lab1.quat.from_matrix_at_pi", "[lab01][task:T13][points:2][extreme]") {
    // A half turn: R = 2nnᵀ − I, trace −1. The naive w = √(1 + trace)/2 is 0 and
    // x = (R_21 − R_12)/(4w) is 0/0. The answer is q = ±(0, n).
    const Vec3 axes[] = {Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 2, 3), Vec3(1, -1, 0),
                         Vec3(-0.2, 0.3, 0.9)};
    for (const Vec3& axis : axes) {
        const Vec3 n = glm::normalize(axis);
        INFO("axis (" << n.x << ", " << n.y << ", " << n.z << ")");
        const Mat3 r = 2.0 * glm::outerProduct(n, n) - Mat3(1.0);
        const Quat got = matrix_to_quat(r);
        CHECK(lab1test::all_finite(got));
        CHECK(quat_distance(got, Quat(0, n.x, n.y, n.z)) <= 1e-15);
        // Just short of π the naive method is already inaccurate; Shepperd is not.
        const Quat q = aa(pi - 1e-9, n);
        CHECK(quat_distance(matrix_to_quat(glm::mat3_cast(q)), q) <= 1e-15);
    }
}

TEST_CASE("lab1.quat.multiply_rotate", "[lab01][task:T14][points:2]") {
    const Quat a = aa(0.8, Vec3(1, 2, 3)), b = aa(-2.1, Vec3(0, 1, -1));
    CHECK(component_diff(quat_multiply(a, b), a * b) <= 1e-15);
    CHECK(component_diff(quat_multiply(b, a), b * a) <= 1e-15);
    CHECK(component_diff(quat_multiply(a, b), quat_multiply(b, a)) > 0.1);  // not commutative
    // As rotations: first b, then a — like matrices.
    CHECK(max_abs_diff(glm::mat3_cast(quat_multiply(a, b)), glm::mat3_cast(a) * glm::mat3_cast(b)) <= 1e-15);
    // Identity and conjugate.
    CHECK(component_diff(quat_multiply(a, Quat(1, 0, 0, 0)), a) == 0.0);
    CHECK(component_diff(quat_multiply(a, glm::conjugate(a)), Quat(1, 0, 0, 0)) <= 1e-15);

    const Vec3 v(0.3, -1.5, 2.0);
    CHECK(max_abs_diff(quat_rotate(a, v), a * v) <= 1e-14);
    CHECK(max_abs_diff(quat_rotate(b, v), glm::mat3_cast(b) * v) <= 1e-14);
    CHECK(max_abs_diff(quat_rotate(4.0 * b, v), b * v) <= 1e-14);  // normalised first
    CHECK_THROWS_AS(quat_rotate(Quat(0, 0, 0, 0), v), rasterlab::InputError);
    // quat_multiply uses its inputs as given: no normalisation.
    CHECK(component_diff(quat_multiply(2.0 * a, 3.0 * b), 6.0 * (a * b)) <= 1e-14);
    // A quarter turn about z takes x̂ to ŷ.
    CHECK(max_abs_diff(quat_rotate(aa(pi / 2, Vec3(0, 0, 1)), Vec3(1, 0, 0)), Vec3(0, 1, 0)) <= 1e-15);
}

TEST_CASE("lab1.quat.slerp", "[lab01][task:T15][points:2]") {
    const Quat a = aa(0.2, Vec3(1, 0, 0)), b = aa(2.0, Vec3(0, 1, 1));
    const double total = rotation_angle_between(a, b);
    for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
        INFO("t = " << t);
        const Quat s = slerp(a, b, t);
        CHECK(quat_distance(s, glm::slerp(a, b, t)) <= 1e-14);
        // Constant angular speed: the angle travelled is t·total.
        CHECK(std::abs(rotation_angle_between(a, s) - t * total) <= 1e-13);
        // nlerp has the right endpoints and stays unit, but not constant speed.
        const Quat l = nlerp(a, b, t);
        CHECK(std::abs(glm::length(l) - 1.0) <= 1e-15);
        if (t == 0.0) CHECK(quat_distance(l, a) <= 1e-15);
        if (t == 1.0) CHECK(quat_distance(l, b) <= 1e-15);
    }
    // nlerp's speed is not constant: at t = 1/4 it has gone less than a quarter of the way.
    CHECK(rotation_angle_between(a, nlerp(a, b, 0.25)) < 0.25 * total - 1e-3);
    // Shortest path: −b is the same rotation and must give the same path.
    CHECK(quat_distance(slerp(a, -b, 0.3), slerp(a, b, 0.3)) <= 1e-15);
    CHECK(quat_distance(nlerp(a, -b, 0.3), nlerp(a, b, 0.3)) <= 1e-15);
    // Input policy: non-unit quaternions stand for the same rotations (both are
    // normalised first); a zero quaternion has no rotation and throws.
    CHECK(quat_distance(slerp(2.0 * a, 0.5 * b, 0.3), slerp(a, b, 0.3)) <= 1e-15);
    CHECK(quat_distance(nlerp(2.0 * a, 0.5 * b, 0.3), nlerp(a, b, 0.3)) <= 1e-15);
    CHECK_THROWS_AS(slerp(Quat(0, 0, 0, 0), b, 0.5), rasterlab::InputError);
    CHECK_THROWS_AS(slerp(a, Quat(0, 0, 0, 0), 0.5), rasterlab::InputError);
    CHECK_THROWS_AS(nlerp(Quat(0, 0, 0, 0), b, 0.5), rasterlab::InputError);
    CHECK_THROWS_AS(nlerp(a, Quat(0, 0, 0, 0), 0.5), rasterlab::InputError);
    // A long arc: 170° + 170° about z meet the long way (340°) unless the sign is fixed.
    const Quat c = aa(-170 * pi / 180, Vec3(0, 0, 1)), d = aa(170 * pi / 180, Vec3(0, 0, 1));
    const Quat mid = slerp(c, d, 0.5);  // the short way passes through 180°, not 0°
    CHECK(quat_distance(mid, aa(pi, Vec3(0, 0, 1))) <= 1e-14);
}

TEST_CASE("lab1.quat.slerp_antipodal", "[lab01][task:T15][points:1][extreme]") {
    // q and −q are the same rotation: the shortest path has length 0.
    const Quat q = aa(1.3, Vec3(2, -1, 0.5));
    for (double t : {0.0, 0.3, 0.5, 1.0}) {
        INFO("t = " << t);
        const Quat s = slerp(q, -q, t);
        CHECK(lab1test::all_finite(s));
        CHECK(quat_distance(s, q) <= 1e-15);
        const Quat l = nlerp(q, -q, t);
        CHECK(lab1test::all_finite(l));
        CHECK(quat_distance(l, q) <= 1e-15);
    }
}

TEST_CASE("lab1.quat.slerp_small_angle", "[lab01][task:T15][points:1][extreme]") {
    // b = a followed by a tiny turn δ about m: the slerp at t is a then t·δ.
    const Quat a = aa(0.7, Vec3(1, 1, 0));
    const Vec3 m(0.2, -0.4, 1.0);
    for (double delta : {1e-9, 1e-5, 1e-3}) {
        const Quat b = a * aa(delta, m);
        for (double t : {0.25, 0.5}) {
            INFO("delta = " << delta << ", t = " << t);
            const Quat s = slerp(a, b, t);
            CHECK(lab1test::all_finite(s));
            CHECK(std::abs(glm::length(s) - 1.0) <= 1e-15);
            CHECK(quat_distance(s, a * aa(t * delta, m)) <= 1e-15);
        }
    }
    CHECK(quat_distance(slerp(a, a, 0.5), a) <= 1e-15);  // Ω = 0 exactly
}

TEST_CASE("lab1.rotation.reorthonormalize", "[lab01][task:T16][points:2]") {
    const Mat3 r = glm::mat3_cast(aa(0.8, Vec3(1, 2, 3)));
    CHECK(max_abs_diff(reorthonormalize(r), r) <= 1e-15);  // a rotation stays itself

    // Perturb by ~1e-4: the repaired matrix is a rotation again, close to r.
    const Mat3 e(Vec3(1e-4, -2e-4, 0.5e-4), Vec3(0.3e-4, 1e-4, -1e-4), Vec3(-2e-4, 0, 1e-4));
    const Mat3 p = r + e;
    const Mat3 g = reorthonormalize(p);
    CHECK(lab1test::orthonormality_error(g) <= 1e-15);
    CHECK(std::abs(glm::determinant(g) - 1.0) <= 1e-15);
    CHECK(max_abs_diff(g, r) <= 1e-3);
    // Gram–Schmidt order: column 0 keeps its direction, column 1 its plane.
    CHECK(glm::length(glm::cross(g[0], p[0])) <= 1e-15 * glm::length(p[0]));
    CHECK(glm::dot(g[0], p[0]) > 0.0);
    CHECK(std::abs(glm::dot(g[1], glm::normalize(glm::cross(p[0], p[1])))) <= 1e-15);
    // A reflection (det −1) becomes a rotation: column 2 is c0 × c1.
    const Mat3 flip(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, -1));
    CHECK(max_abs_diff(reorthonormalize(flip), Mat3(1.0)) == 0.0);
    // Rank < 2 has no nearest rotation of this kind.
    CHECK_THROWS_AS(reorthonormalize(Mat3(Vec3(1, 2, 3), Vec3(2, 4, 6), Vec3(0, 0, 1))), rasterlab::InputError);
    CHECK_THROWS_AS(reorthonormalize(Mat3(Vec3(0.0), Vec3(0, 1, 0), Vec3(0, 0, 1))), rasterlab::InputError);
}

TEST_CASE("lab1.rotation.million_steps", "[lab01][task:T16][points:2][extreme]") {
    // 10⁶ steps of 1e-3 rad about one axis, re-orthonormalised every 1000 steps:
    // the result must still be a rotation (max|RᵀR − I| ≤ 1e-14) and the right
    // one: 1000 rad about the axis, to 1e-9.
    const Vec3 axis(1, -2, 0.5);
    const Mat3 step = rodrigues(axis, 1e-3);
    Mat3 r(1.0), raw(1.0);
    for (int i = 1; i <= 1'000'000; ++i) {
        r = step * r;
        raw = step * raw;
        if (i % 1000 == 0) r = reorthonormalize(r);
    }
    const Mat3 expect(glm::rotate(Mat4(1.0), 1000.0, glm::normalize(axis)));
    INFO("drift without repair: max|RᵀR − I| = " << lab1test::orthonormality_error(raw));
    INFO("with repair: " << lab1test::orthonormality_error(r) << ", error " << max_abs_diff(r, expect));
    CHECK(lab1test::orthonormality_error(r) <= 1e-14);
    CHECK(max_abs_diff(r, expect) <= 1e-9);
}

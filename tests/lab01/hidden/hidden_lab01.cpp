// Lab 1 hidden tests (instructor only): the public checks again on random
// inputs (fixed seeds), against GLM or an independent exact computation.
#include "support/catch.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/euler_angles.hpp>
#include <glm/gtx/matrix_transform_2d.hpp>
#include <glm/gtx/vector_angle.hpp>

#include <cmath>
#include <cstdint>
#include <random>

#include "01_transforms/transforms.hpp"
#include "../lab01_util.hpp"

using namespace rasterlab::lab1;
using lab1test::max_abs_diff;
using lab1test::pi;
using lab1test::quat_distance;
using lab1test::show;

namespace {
struct Rng {
    std::mt19937_64 gen;
    explicit Rng(std::uint64_t seed) : gen(seed) {}
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
    int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); }
    Vec3 vec3(double r) { return Vec3(uniform(-r, r), uniform(-r, r), uniform(-r, r)); }
    Vec3 unit() {
        for (;;) {
            const Vec3 v = vec3(1.0);
            const double l = glm::length(v);
            if (l > 0.1 && l <= 1.0) return v / l;
        }
    }
};
std::int64_t cross_i(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by) {
    return ax * by - ay * bx;
}
}  // namespace

TEST_CASE("lab1.hidden.vectors.random", "[lab01][task:T1][hidden][points:3]") {
    Rng rng(101);
    for (int i = 0; i < 200; ++i) {
        const Vec3 a = rng.vec3(10), b = rng.vec3(10);
        INFO("case " << i << ": a = " << show(a) << ", b = " << show(b));
        const double glm_angle = glm::angle(glm::normalize(a), glm::normalize(b));
        CHECK(std::abs(angle_between(a, b) - glm_angle) <= 1e-9);
        CHECK(std::abs(angle_between_acos(a, b) - glm_angle) <= 1e-9);
        const Vec3 p = project_onto(b, a);
        CHECK(max_abs_diff(p, glm::dot(a, b) / glm::dot(a, a) * a) <= 1e-12);
        const Decomposition d = decompose(b, a);
        CHECK(max_abs_diff(d.parallel + d.perpendicular, b) <= 1e-12);
        CHECK(std::abs(glm::dot(d.perpendicular, a)) <= 1e-11);
        const double dt = glm::dot(a, b);
        CHECK(facing(b, a) == (dt > 0 ? Facing::forward : dt < 0 ? Facing::backward : Facing::perpendicular));
        const double z = glm::cross(Vec3(a.x, a.y, 0), Vec3(b.x, b.y, 0)).z;
        CHECK(side_of(Vec2(b), Vec2(a)) == (z > 0 ? Side::left : z < 0 ? Side::right : Side::collinear));
    }
    // Random nearly parallel pairs built from exact dyadic offsets along an axis.
    for (int k = 20; k <= 40; ++k) {
        const double t = std::ldexp(1.0, -k);
        const double s = rng.integer(1, 8);
        // (bounds down to 4e-16 · 2^-40 ≈ 4e-28: below the 17 decimals of the failure message)
        INFO("t = 2^-" << k << ", s = " << s << ": error "
                       << std::abs(angle_between(Vec3(s, 0, 0), Vec3(s, 0, s * t)) - std::atan(t)) << ", bound "
                       << 4e-16 * t);
        CHECK(std::abs(angle_between(Vec3(s, 0, 0), Vec3(s, 0, s * t)) - std::atan(t)) <= 4e-16 * t);
    }
}

TEST_CASE("lab1.hidden.inside_triangle.random", "[lab01][task:T5][hidden][points:3]") {
    // Integer coordinates: the exact answer from 64-bit integer cross products.
    Rng rng(202);
    for (int i = 0; i < 3000; ++i) {
        std::int64_t v[8];
        for (auto& c : v) c = rng.integer(-12, 12);
        const std::int64_t ax = v[0], ay = v[1], bx = v[2], by = v[3], cx = v[4], cy = v[5], px = v[6], py = v[7];
        const std::int64_t area = cross_i(bx - ax, by - ay, cx - ax, cy - ay);
        Coverage expect = Coverage::outside;
        if (area != 0) {
            const std::int64_t s = area > 0 ? 1 : -1;
            const std::int64_t e0 = s * cross_i(bx - ax, by - ay, px - ax, py - ay);
            const std::int64_t e1 = s * cross_i(cx - bx, cy - by, px - bx, py - by);
            const std::int64_t e2 = s * cross_i(ax - cx, ay - cy, px - cx, py - cy);
            if (e0 >= 0 && e1 >= 0 && e2 >= 0) expect = (e0 && e1 && e2) ? Coverage::inside : Coverage::on_edge;
        }
        const auto d = [](std::int64_t x) { return static_cast<double>(x); };
        INFO("triangle (" << ax << "," << ay << ") (" << bx << "," << by << ") (" << cx << "," << cy
                          << "), p (" << px << "," << py << ")");
        CHECK(point_in_triangle(Vec2(d(px), d(py)), Vec2(d(ax), d(ay)), Vec2(d(bx), d(by)),
                                Vec2(d(cx), d(cy))) == expect);
    }
}

TEST_CASE("lab1.hidden.transform2d.glm", "[lab01][task:T8][hidden][points:3]") {
    // GLM's gtx/matrix_transform_2d. Note GLM's names: shearX(m, k) puts k in
    // column 0, row 1, i.e. (x, y) → (x, y + k·x) — our shear2d_y.
    Rng rng(303);
    const Mat3 I(1.0);
    for (int i = 0; i < 100; ++i) {
        const double a = rng.uniform(-7, 7), k = rng.uniform(-3, 3);
        const Vec2 t(rng.uniform(-5, 5), rng.uniform(-5, 5)), c(rng.uniform(-5, 5), rng.uniform(-5, 5));
        INFO("case " << i << ": angle " << a << ", shear k " << k << ", translation/scale " << show(t)
                     << ", rotation centre " << show(c));
        CHECK(max_abs_diff(rotate2d(a), glm::rotate(I, a)) <= 1e-15);
        CHECK(max_abs_diff(translate2d(t), glm::translate(I, t)) == 0.0);
        CHECK(max_abs_diff(scale2d(t.x, t.y), glm::scale(I, t)) == 0.0);
        CHECK(max_abs_diff(shear2d_y(k), glm::shearX(I, k)) == 0.0);
        CHECK(max_abs_diff(shear2d_x(k), glm::shearY(I, k)) == 0.0);
        const Mat3 about = glm::translate(glm::rotate(glm::translate(I, c), a), -c);
        CHECK(max_abs_diff(rotate2d_about(c, a), about) <= 1e-13);
    }
    CHECK(max_abs_diff(reflect2d_x(), glm::scale(I, Vec2(1, -1))) == 0.0);
    CHECK(max_abs_diff(reflect2d_y(), glm::scale(I, Vec2(-1, 1))) == 0.0);
}

TEST_CASE("lab1.hidden.rodrigues.random", "[lab01][task:T10][hidden][points:3]") {
    Rng rng(404);
    for (int i = 0; i < 200; ++i) {
        const Vec3 axis = rng.vec3(3);
        if (glm::length(axis) < 1e-3) continue;
        const double a = rng.uniform(-10, 10);
        INFO("case " << i << ": rodrigues(" << show(axis) << ", " << a << ")");
        const Mat3 expect(glm::rotate(Mat4(1.0), a, glm::normalize(axis)));
        CHECK(max_abs_diff(rodrigues(axis, a), expect) <= 2e-15);
    }
    // The axes: Rodrigues agrees with R_x, R_y, R_z.
    for (double a : {0.123, -2.5}) {
        INFO("alpha = " << a << " about the x, y and z axes");
        CHECK(max_abs_diff(rodrigues(Vec3(2, 0, 0), a), Mat3(rotate_x(a))) <= 1e-15);
        CHECK(max_abs_diff(rodrigues(Vec3(0, 3, 0), a), Mat3(rotate_y(a))) <= 1e-15);
        CHECK(max_abs_diff(rodrigues(Vec3(0, 0, 0.5), a), Mat3(rotate_z(a))) <= 1e-15);
    }
    // Tiny angles about random axes: off-diagonal entries keep the α²/2 term.
    for (int i = 0; i < 20; ++i) {
        const Vec3 n = rng.unit();
        const double a = std::pow(10.0, rng.uniform(-12, -6));
        const Mat3 N(Vec3(0, n.z, -n.y), Vec3(-n.z, 0, n.x), Vec3(n.y, -n.x, 0));
        const Mat3 nnT = glm::outerProduct(n, n);
        const Mat3 r = rodrigues(n, a);
        INFO("tiny angle " << a << " about n = " << show(n));
        for (int c = 0; c < 3; ++c)
            for (int row = 0; row < 3; ++row)
                if (c != row) {
                    const double expect = a * N[c][row] + 0.5 * a * a * nnT[c][row];
                    // (bounds down to ~1e-24: below the 17 decimals of the failure message)
                    INFO("entry [" << c << "][" << row << "] (column, row): error "
                                  << std::abs(r[c][row] - expect) << ", bound " << (1e-12 * std::abs(expect) + 1e-30));
                    CHECK(std::abs(r[c][row] - expect) <= 1e-12 * std::abs(expect) + 1e-30);
                }
    }
}

TEST_CASE("lab1.hidden.euler.random", "[lab01][task:T11][hidden][points:3]") {
    Rng rng(505);
    for (int i = 0; i < 300; ++i) {
        const double roll = rng.uniform(-3.1, 3.1), pitch = rng.uniform(-1.55, 1.55), yaw = rng.uniform(-3.1, 3.1);
        INFO("case " << i << ": roll " << roll << ", pitch " << pitch << ", yaw " << yaw);
        const Mat3 m(glm::eulerAngleZYX(yaw, pitch, roll));
        CHECK(max_abs_diff(euler_to_matrix({roll, pitch, yaw}), m) <= 2e-15);
        const EulerDecomposition d = matrix_to_euler(m);
        CHECK_FALSE(d.gimbal_lock);
        CHECK(std::abs(d.angles.roll - roll) <= 1e-12);
        CHECK(std::abs(d.angles.pitch - pitch) <= 1e-12);
        CHECK(std::abs(d.angles.yaw - yaw) <= 1e-12);
    }
    // Locked at ±90° with random roll and yaw: the matrix still comes back.
    for (int i = 0; i < 50; ++i) {
        const double roll = rng.uniform(-3, 3), yaw = rng.uniform(-3, 3);
        const double pitch = (i % 2 ? 1 : -1) * pi / 2;
        INFO("locked case " << i << ": roll " << roll << ", pitch " << pitch << ", yaw " << yaw);
        const Mat3 m(glm::eulerAngleZYX(yaw, pitch, roll));
        const EulerDecomposition d = matrix_to_euler(m);
        CHECK(d.gimbal_lock);
        CHECK(d.angles.roll == 0.0);
        CHECK(d.angles.pitch == pitch);
        CHECK(max_abs_diff(Mat3(glm::eulerAngleZYX(d.angles.yaw, d.angles.pitch, d.angles.roll)), m) <= 1e-12);
    }
}

TEST_CASE("lab1.hidden.quat.random", "[lab01][task:T13][hidden][points:3]") {
    Rng rng(606);
    for (int i = 0; i < 300; ++i) {
        const Vec3 n = rng.unit();
        // Include angles right at and next to π, where the naive trace formula fails.
        const double a = i % 3 == 0 ? pi - std::pow(10.0, -rng.uniform(0, 12)) : rng.uniform(-6, 6);
        const Quat q = glm::angleAxis(a, n);
        INFO("case " << i << ": angle " << a << " about n = " << show(n) << ", q = " << show(q));
        CHECK(quat_distance(quat_from_axis_angle(n * 2.0, a), q) <= 1e-15);
        CHECK(max_abs_diff(quat_to_matrix(q), glm::mat3_cast(q)) <= 1e-15);
        const Quat back = matrix_to_quat(glm::mat3_cast(q));
        CHECK(back.w >= 0.0);
        CHECK(quat_distance(back, q) <= 2e-15);
        const AxisAngle r = quat_to_axis_angle(q);
        CHECK(max_abs_diff(glm::mat3_cast(glm::angleAxis(r.angle, r.axis)), glm::mat3_cast(q)) <= 1e-14);
        CHECK(r.angle >= 0.0);
        CHECK(r.angle <= pi);
        const Quat p = glm::angleAxis(rng.uniform(-3, 3), rng.unit());
        INFO("quat_multiply(p, q) with p = " << show(p));
        CHECK(quat_distance(quat_multiply(p, q), p * q) <= 1e-15);
        const Vec3 v = rng.vec3(5);
        INFO("quat_rotate(q, v) with v = " << show(v));
        CHECK(max_abs_diff(quat_rotate(q, v), q * v) <= 1e-14);
    }
}

TEST_CASE("lab1.hidden.slerp.random", "[lab01][task:T15][hidden][points:2]") {
    Rng rng(707);
    for (int i = 0; i < 200; ++i) {
        const Quat a = glm::angleAxis(rng.uniform(-3, 3), rng.unit());
        Quat b = glm::angleAxis(rng.uniform(-3, 3), rng.unit());
        if (i % 2) b = -b;  // half of them need the sign flip
        const double t = rng.uniform(0, 1);
        INFO("case " << i << ": a = " << show(a) << ", b = " << show(b) << ", t = " << t);
        const Quat s = slerp(a, b, t);
        CHECK(quat_distance(s, glm::slerp(a, b, t)) <= 1e-12);
        CHECK(std::abs(glm::length(s) - 1.0) <= 1e-15);
        const Quat l = nlerp(a, b, t);
        CHECK(std::abs(glm::length(l) - 1.0) <= 1e-15);
    }
}

// Lab 1, Part E — Euler angles (roll, pitch, yaw) and gimbal lock, against
// glm::eulerAngleZYX, which builds R_z(yaw)·R_y(pitch)·R_x(roll).
#include "support/catch.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtx/euler_angles.hpp>

#include <cmath>

#include "01_transforms/transforms.hpp"
#include "lab01_util.hpp"

using namespace rasterlab::lab1;
using lab1test::max_abs_diff;
using lab1test::pi;

namespace {
Mat3 glm_euler(double roll, double pitch, double yaw) {
    return Mat3(glm::eulerAngleZYX(yaw, pitch, roll));
}
const EulerAngles kSamples[] = {
    {0.1, 0.2, 0.3}, {-1.0, 0.5, 2.0}, {3.0, -1.2, -2.9}, {0.0, 1.5, 0.0}, {2.5, -0.01, 1.0},
};
}  // namespace

TEST_CASE("lab1.euler.to_matrix", "[lab01][task:T11][points:2]") {
    for (const EulerAngles& e : kSamples) {
        INFO("roll " << e.roll << ", pitch " << e.pitch << ", yaw " << e.yaw);
        CHECK(max_abs_diff(euler_to_matrix(e), glm_euler(e.roll, e.pitch, e.yaw)) <= 1e-15);
    }
    // Each angle alone is a rotation about its axis.
    CHECK(max_abs_diff(euler_to_matrix({0.7, 0, 0}), Mat3(glm::rotate(Mat4(1), 0.7, Vec3(1, 0, 0)))) <= 1e-15);
    CHECK(max_abs_diff(euler_to_matrix({0, 0.7, 0}), Mat3(glm::rotate(Mat4(1), 0.7, Vec3(0, 1, 0)))) <= 1e-15);
    CHECK(max_abs_diff(euler_to_matrix({0, 0, 0.7}), Mat3(glm::rotate(Mat4(1), 0.7, Vec3(0, 0, 1)))) <= 1e-15);
}

TEST_CASE("lab1.euler.roundtrip", "[lab01][task:T11][points:3]") {
    for (const EulerAngles& e : kSamples) {
        INFO("roll " << e.roll << ", pitch " << e.pitch << ", yaw " << e.yaw);
        const EulerDecomposition d = matrix_to_euler(glm_euler(e.roll, e.pitch, e.yaw));
        CHECK_FALSE(d.gimbal_lock);
        CHECK(std::abs(d.angles.roll - e.roll) <= 1e-13);
        CHECK(std::abs(d.angles.pitch - e.pitch) <= 1e-13);
        CHECK(std::abs(d.angles.yaw - e.yaw) <= 1e-13);
    }
    // Out-of-range angles come back as an equivalent triple in range.
    const Mat3 m = glm_euler(0.4, pi - 0.3, 0.2);  // pitch beyond 90°
    const EulerDecomposition d = matrix_to_euler(m);
    CHECK(std::abs(d.angles.pitch) <= pi / 2);
    CHECK(max_abs_diff(glm_euler(d.angles.roll, d.angles.pitch, d.angles.yaw), m) <= 1e-14);
}

TEST_CASE("lab1.euler.gimbal_lock", "[lab01][task:T11][points:3][extreme]") {
    // At pitch = +90° only yaw − roll matters: (roll, yaw) = (0.3, 0.5) and
    // (0.4, 0.6) are the SAME matrix — one degree of freedom is gone.
    const Mat3 m1 = euler_to_matrix({0.3, pi / 2, 0.5});
    const Mat3 m2 = euler_to_matrix({0.4, pi / 2, 0.6});
    CHECK(max_abs_diff(m1, m2) <= 1e-15);
    CHECK(max_abs_diff(m1, glm_euler(0.3, pi / 2, 0.5)) <= 1e-15);

    // Policy: flag it, pitch = ±90° exactly, roll = 0, yaw takes the rest.
    const EulerDecomposition d = matrix_to_euler(glm_euler(0.3, pi / 2, 0.5));
    CHECK(d.gimbal_lock);
    CHECK(d.angles.pitch == pi / 2);
    CHECK(d.angles.roll == 0.0);
    CHECK(std::abs(d.angles.yaw - 0.2) <= 1e-12);  // yaw − roll
    CHECK(max_abs_diff(glm_euler(0, pi / 2, d.angles.yaw), glm_euler(0.3, pi / 2, 0.5)) <= 1e-12);

    // At pitch = −90° it is yaw + roll.
    const EulerDecomposition e = matrix_to_euler(glm_euler(0.3, -pi / 2, 0.5));
    CHECK(e.gimbal_lock);
    CHECK(e.angles.pitch == -pi / 2);
    CHECK(e.angles.roll == 0.0);
    CHECK(std::abs(e.angles.yaw - 0.8) <= 1e-12);

    // 1e-3 rad away from the lock the angles are still recoverable.
    const EulerDecomposition f = matrix_to_euler(glm_euler(0.3, pi / 2 - 1e-3, 0.5));
    CHECK_FALSE(f.gimbal_lock);
    CHECK(std::abs(f.angles.roll - 0.3) <= 1e-10);
    CHECK(std::abs(f.angles.yaw - 0.5) <= 1e-10);
}

#pragma once
// Small comparison helpers shared by the lab 1 tests (public and hidden).
// Expected values in the tests come from analysis or from GLM, never from the
// code under test.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "01_transforms/transforms.hpp"
#include "support/catch.hpp"

// Lab 1's enums print by name in failure messages ("right == left", not "1 == 0").
CATCH_REGISTER_ENUM(rasterlab::lab1::Facing, rasterlab::lab1::Facing::forward, rasterlab::lab1::Facing::backward,
                    rasterlab::lab1::Facing::perpendicular)
CATCH_REGISTER_ENUM(rasterlab::lab1::Side, rasterlab::lab1::Side::left, rasterlab::lab1::Side::right,
                    rasterlab::lab1::Side::collinear)
CATCH_REGISTER_ENUM(rasterlab::lab1::Coverage, rasterlab::lab1::Coverage::inside, rasterlab::lab1::Coverage::outside,
                    rasterlab::lab1::Coverage::on_edge)

namespace lab1test {

inline constexpr double pi = std::numbers::pi;

// Largest absolute difference of two GLM matrices / vectors of the same shape.
template <int C, int R>
double max_abs_diff(const glm::mat<C, R, double>& a, const glm::mat<C, R, double>& b) {
    double m = 0;
    for (int c = 0; c < C; ++c)
        for (int r = 0; r < R; ++r) m = std::max(m, std::abs(a[c][r] - b[c][r]));
    return m;
}
template <int N>
double max_abs_diff(const glm::vec<N, double>& a, const glm::vec<N, double>& b) {
    double m = 0;
    for (int i = 0; i < N; ++i) m = std::max(m, std::abs(a[i] - b[i]));
    return m;
}

// max |RᵀR − I|: how far a matrix is from orthonormal.
inline double orthonormality_error(const glm::dmat3& r) {
    return max_abs_diff(glm::transpose(r) * r, glm::dmat3(1.0));
}

// Distance between two quaternions as rotations: q and −q are the same rotation.
inline double quat_distance(const glm::dquat& a, const glm::dquat& b) {
    const glm::dquat d = a - b, s = a + b;
    return std::min(std::sqrt(glm::dot(d, d)), std::sqrt(glm::dot(s, s)));
}

// Inputs printed for a failing check's INFO: "(x, y, z)" with every digit, so a
// student can paste the case into a test of their own.
template <int N>
std::string show(const glm::vec<N, double>& v) {
    std::ostringstream o;
    o.precision(17);
    o << '(';
    for (int i = 0; i < N; ++i) o << (i ? ", " : "") << v[i];
    o << ')';
    return o.str();
}
inline std::string show(const glm::dquat& q) {  // (w, x, y, z), the constructor's order
    return show(glm::dvec4(q.w, q.x, q.y, q.z));
}

inline bool all_finite(const glm::dquat& q) {
    return std::isfinite(q.w) && std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z);
}

}  // namespace lab1test

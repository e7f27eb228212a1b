#pragma once
// Helpers shared by the lab 2 tests (public and hidden).
//
// The lab's matrices are float (glm::mat4); the tests widen them to double and
// compare with double-precision references built from analysis or from GLM
// (glm::lookAtRH, glm::orthoRH_NO, glm::frustumRH_NO, glm::perspectiveRH_NO —
// the explicit right-handed, z-in-[−1,1] variants, so no GLM_FORCE_* macro can
// change what is compared). Expected values never come from the code under test.
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace lab2test {

inline constexpr double pi = std::numbers::pi;

inline glm::dmat4 D(const glm::mat4& m) { return glm::dmat4(m); }

// diag(1, 1, −1, 1): negates z. The notes map the near plane to NDC z = +1, GLM to −1.
inline glm::dmat4 flip_z() {
    glm::dmat4 s(1.0);
    s[2][2] = -1.0;
    return s;
}

// The diagonal matrix diag(a, b, c, d).
inline glm::dmat4 diag(double a, double b, double c, double d) {
    glm::dmat4 m(0.0);
    m[0][0] = a;
    m[1][1] = b;
    m[2][2] = c;
    m[3][3] = d;
    return m;
}

inline double max_abs(const glm::dmat4& m) {
    double r = 0;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k) r = std::max(r, std::abs(m[c][k]));
    return r;
}

inline double max_abs_diff(const glm::dmat4& a, const glm::dmat4& b) { return max_abs(a - b); }

// a equals the reference b up to float rounding: every entry within
// rel · (1 + the largest entry of b). Float matrices built from a few products
// and quotients are good to a few ulp (ulp = 6e-8 relative), so rel = 1e-6
// leaves a factor of ~15.
inline bool close(const glm::mat4& a, const glm::dmat4& b, double rel = 1e-6) {
    return max_abs_diff(D(a), b) <= rel * (1.0 + max_abs(b));
}

inline bool all_finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite(m[c][k])) return false;
    return true;
}

// The homogeneous image of a point, in double (the matrix's own rounding only).
inline glm::dvec4 apply(const glm::mat4& m, const glm::dvec3& p) { return D(m) * glm::dvec4(p, 1.0); }
// … and the point it stands for (divide by w).
inline glm::dvec3 project(const glm::mat4& m, const glm::dvec3& p) {
    const glm::dvec4 h = apply(m, p);
    return glm::dvec3(h) / h.w;
}
inline glm::dvec3 project(const glm::dmat4& m, const glm::dvec3& p) {
    const glm::dvec4 h = m * glm::dvec4(p, 1.0);
    return glm::dvec3(h) / h.w;
}

inline double max_abs_diff(const glm::dvec3& a, const glm::dvec3& b) {
    return std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)});
}

// The eight corners of a frustum whose near-plane rectangle is [l,r]×[b,t] at z = n
// (n, f < 0): near corners (x, y, n), far corners (f/n)·(x, y, n). Index bits:
// bit 0 → x (0: l, 1: r), bit 1 → y (0: b, 1: t), bit 2 → plane (0: near, 1: far).
// The matching NDC corner is (±1, ±1, near ? +1 : −1).
struct Corner {
    glm::dvec3 point, ndc;
};
inline std::array<Corner, 8> frustum_corners(double l, double r, double b, double t, double n, double f) {
    std::array<Corner, 8> out{};
    for (int i = 0; i < 8; ++i) {
        const bool right = i & 1, top = i & 2, far = i & 4;
        const double k = far ? f / n : 1.0;
        out[i].point = glm::dvec3((right ? r : l) * k, (top ? t : b) * k, far ? f : n);
        out[i].ndc = glm::dvec3(right ? 1 : -1, top ? 1 : -1, far ? -1 : 1);
    }
    return out;
}

// The eight corners of the cuboid [l,r]×[b,t]×[f,n] and their NDC images.
inline std::array<Corner, 8> box_corners(double l, double r, double b, double t, double n, double f) {
    std::array<Corner, 8> out{};
    for (int i = 0; i < 8; ++i) {
        const bool right = i & 1, top = i & 2, far = i & 4;
        out[i].point = glm::dvec3(right ? r : l, top ? t : b, far ? f : n);
        out[i].ndc = glm::dvec3(right ? 1 : -1, top ? 1 : -1, far ? -1 : 1);
    }
    return out;
}

}  // namespace lab2test

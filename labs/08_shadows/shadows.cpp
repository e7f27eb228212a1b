// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/08_shadows/shadows.cpp instead, never this file.
// Lab 8 — shadow mapping (阴影映射): the light's cameras, projection into the
// light, bias, the comparison and PCF. The ONE source of solution and skeleton
// (tools/skelgen.py writes labs/08_shadows/shadows.cpp from it).
// Contracts: labs/08_shadows/shadows.hpp.
#include "08_shadows/shadows.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "rasterlab/error.hpp"

namespace rasterlab::lab8 {

namespace {

[[maybe_unused]] bool finite3(const glm::dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// S_z · m: GLM's (OpenGL's) projection with clip z negated (Lab 2's convention).
[[maybe_unused]] glm::dmat4 negate_z(glm::dmat4 m) {
    for (int c = 0; c < 4; ++c) m[c][2] = -m[c][2];
    return m;
}

[[maybe_unused]] void check_range(const char* where, double near, double far) {
    if (!(std::isfinite(near) && std::isfinite(far) && near > 0.0 && near < far))
        throw InputError(where, "need 0 < near < far, finite (got near " + std::to_string(near) + ", far " +
                                    std::to_string(far) + ")");
}

}  // namespace

LightCamera directional_light_camera(const glm::dvec3& direction, const Box& box) {
    // TODO(Lab8.T1): lookAt from c − R·d̂, the 8 corners in light view, padded ortho (S_z · glm::ortho).
    throw rasterlab::NotImplemented("lab 8: directional_light_camera");
}

LightCamera spot_light_camera(const glm::dvec3& position, const glm::dvec3& direction, double outer_cone, double near,
                              double far) {
    // TODO(Lab8.T2): lookAt along the cone axis, S_z · glm::perspective(2·outer, 1, near, far).
    throw rasterlab::NotImplemented("lab 8: spot_light_camera");
}

int cube_face(const glm::dvec3& d) {
    // TODO(Lab8.T3a): the major axis, ties X > Y > Z; zero or NaN → −1.
    throw rasterlab::NotImplemented("lab 8: cube_face");
}

LightCamera point_light_face_camera(const glm::dvec3& position, int face, double near, double far) {
    // TODO(Lab8.T3b): lookAt(position, position + axis, up) of kCubeFaces[face], 90° perspective.
    throw rasterlab::NotImplemented("lab 8: point_light_face_camera");
}

ShadowCoord shadow_coord(const glm::dmat4& clip, const glm::dvec3& P) {
    // TODO(Lab8.T4): divide by w, map NDC to [0,1]³ (z: window depth (1 − z_ndc)/2), inside test.
    throw rasterlab::NotImplemented("lab 8: shadow_coord");
}

float depth_bias(const ShadowBias& b, double cos_theta) {
    // TODO(Lab8.T5): min(max, c + s·tan θ); cos θ ≤ 0 or NaN → max.
    throw rasterlab::NotImplemented("lab 8: depth_bias");
}

float shadow_test(const ShadowMap& map, const ShadowCoord& s, float bias) {
    // TODO(Lab8.T6): outside → 1; nearest texel; 0 when sc.z − bias > stored depth.
    throw rasterlab::NotImplemented("lab 8: shadow_test");
}

float pcf(const ShadowMap& map, const ShadowCoord& s, float bias, int k) {
    // TODO(Lab8.T7): the fraction of k×k clamped taps that pass T6's comparison.
    throw rasterlab::NotImplemented("lab 8: pcf");
}

}  // namespace rasterlab::lab8

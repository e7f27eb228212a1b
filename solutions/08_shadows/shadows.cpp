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
    // BEGIN SOLUTION
    if (!finite3(direction) || glm::dot(direction, direction) == 0.0)
        throw InputError("directional_light_camera", "the light direction is zero or not finite");
    if (!finite3(box.lo) || !finite3(box.hi) || box.lo.x > box.hi.x || box.lo.y > box.hi.y || box.lo.z > box.hi.z)
        throw InputError("directional_light_camera", "the box is not finite or has lo > hi");
    const glm::dvec3 d = glm::normalize(direction);
    const glm::dvec3 c = 0.5 * (box.lo + box.hi);
    const double size = std::max({1.0, std::abs(c.x), std::abs(c.y), std::abs(c.z)});
    const double R = std::max(0.5 * glm::length(box.hi - box.lo), 1e-6 * size);
    LightCamera cam;
    cam.kind = LightProjection::orthographic;
    cam.view = glm::lookAt(c - R * d, c, light_up(d));
    double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[3] = {-lo[0], -lo[1], -lo[2]};
    for (int k = 0; k < 8; ++k) {
        const glm::dvec3 p((k & 1) ? box.hi.x : box.lo.x, (k & 2) ? box.hi.y : box.lo.y, (k & 4) ? box.hi.z : box.lo.z);
        const glm::dvec4 v = cam.view * glm::dvec4(p, 1.0);
        for (int a = 0; a < 3; ++a) {
            lo[a] = std::min(lo[a], v[a]);
            hi[a] = std::max(hi[a], v[a]);
        }
    }
    const double pad = 1e-3 * R;
    cam.l = lo[0] - pad;
    cam.r = hi[0] + pad;
    cam.b = lo[1] - pad;
    cam.t = hi[1] + pad;
    cam.near = -hi[2] - pad;
    cam.far = -lo[2] + pad;
    cam.fovy = 0.0;
    cam.proj = negate_z(glm::ortho(cam.l, cam.r, cam.b, cam.t, cam.near, cam.far));
    cam.clip = cam.proj * cam.view;
    return cam;
    // END SOLUTION
    // STUDENT: // TODO(Lab8.T1): lookAt from c − R·d̂, the 8 corners in light view, padded ortho (S_z · glm::ortho).
    // STUDENT: throw rasterlab::NotImplemented("lab 8: directional_light_camera");
}

LightCamera spot_light_camera(const glm::dvec3& position, const glm::dvec3& direction, double outer_cone, double near,
                              double far) {
    // BEGIN SOLUTION
    if (!finite3(direction) || glm::dot(direction, direction) == 0.0)
        throw InputError("spot_light_camera", "the light direction is zero or not finite");
    if (!finite3(position)) throw InputError("spot_light_camera", "the light position is not finite");
    if (!(outer_cone > 0.0 && outer_cone <= 1.55))
        throw InputError("spot_light_camera", "the outer cone angle must be in (0, 1.55] rad (use a cube for wider cones)");
    check_range("spot_light_camera", near, far);
    const glm::dvec3 d = glm::normalize(direction);
    LightCamera cam;
    cam.kind = LightProjection::perspective;
    cam.view = glm::lookAt(position, position + d, light_up(d));
    cam.fovy = 2.0 * outer_cone;
    cam.near = near;
    cam.far = far;
    cam.proj = negate_z(glm::perspective(cam.fovy, 1.0, near, far));
    cam.clip = cam.proj * cam.view;
    return cam;
    // END SOLUTION
    // STUDENT: // TODO(Lab8.T2): lookAt along the cone axis, S_z · glm::perspective(2·outer, 1, near, far).
    // STUDENT: throw rasterlab::NotImplemented("lab 8: spot_light_camera");
}

int cube_face(const glm::dvec3& d) {
    // BEGIN SOLUTION
    if (!finite3(d)) return -1;
    const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    if (ax == 0.0 && ay == 0.0 && az == 0.0) return -1;
    if (ax >= ay && ax >= az) return d.x < 0.0 ? neg_x : pos_x;
    if (ay >= az) return d.y < 0.0 ? neg_y : pos_y;
    return d.z < 0.0 ? neg_z : pos_z;
    // END SOLUTION
    // STUDENT: // TODO(Lab8.T3a): the major axis, ties X > Y > Z; zero or NaN → −1.
    // STUDENT: throw rasterlab::NotImplemented("lab 8: cube_face");
}

LightCamera point_light_face_camera(const glm::dvec3& position, int face, double near, double far) {
    // BEGIN SOLUTION
    if (face < 0 || face > 5) throw InputError("point_light_face_camera", "face must be 0..5, got " + std::to_string(face));
    if (!finite3(position)) throw InputError("point_light_face_camera", "the light position is not finite");
    check_range("point_light_face_camera", near, far);
    const auto& f = kCubeFaces[static_cast<std::size_t>(face)];
    LightCamera cam;
    cam.kind = LightProjection::perspective;
    cam.view = glm::lookAt(position, position + glm::dvec3(f[0], f[1], f[2]), glm::dvec3(f[3], f[4], f[5]));
    cam.fovy = glm::half_pi<double>();
    cam.near = near;
    cam.far = far;
    cam.proj = negate_z(glm::perspective(cam.fovy, 1.0, near, far));
    cam.clip = cam.proj * cam.view;
    return cam;
    // END SOLUTION
    // STUDENT: // TODO(Lab8.T3b): lookAt(position, position + axis, up) of kCubeFaces[face], 90° perspective.
    // STUDENT: throw rasterlab::NotImplemented("lab 8: point_light_face_camera");
}

ShadowCoord shadow_coord(const glm::dmat4& clip, const glm::dvec3& P) {
    // BEGIN SOLUTION
    ShadowCoord s;
    const glm::dvec4 c = clip * glm::dvec4(P, 1.0);
    if (!(c.w > 0.0) || !std::isfinite(c.w)) return s;
    s.sc = glm::dvec3(c.x / c.w * 0.5 + 0.5, c.y / c.w * 0.5 + 0.5, (1.0 - c.z / c.w) * 0.5);
    s.inside = true;
    for (int a = 0; a < 3; ++a)
        if (!(s.sc[a] >= 0.0 && s.sc[a] <= 1.0)) s.inside = false;  // NaN fails too
    return s;
    // END SOLUTION
    // STUDENT: // TODO(Lab8.T4): divide by w, map NDC to [0,1]³ (z: window depth (1 − z_ndc)/2), inside test.
    // STUDENT: throw rasterlab::NotImplemented("lab 8: shadow_coord");
}

float depth_bias(const ShadowBias& b, double cos_theta) {
    // BEGIN SOLUTION
    auto ok = [](float v) { return std::isfinite(v) && v >= 0.0f; };
    if (!ok(b.constant) || !ok(b.slope) || !ok(b.max) || b.max < b.constant)
        throw InputError("depth_bias", "constant, slope and max must be finite and >= 0, with max >= constant");
    if (!(cos_theta > 0.0)) return b.max;  // facing away, exactly grazing, NaN
    const double c = std::min(1.0, cos_theta);
    const double tan_theta = std::sqrt(std::max(0.0, 1.0 - c * c)) / c;
    const double v = static_cast<double>(b.constant) + static_cast<double>(b.slope) * tan_theta;
    return static_cast<float>(std::min(static_cast<double>(b.max), v));
    // END SOLUTION
    // STUDENT: // TODO(Lab8.T5): min(max, c + s·tan θ); cos θ ≤ 0 or NaN → max.
    // STUDENT: throw rasterlab::NotImplemented("lab 8: depth_bias");
}

float shadow_test(const ShadowMap& map, const ShadowCoord& s, float bias) {
    // BEGIN SOLUTION
    if (!s.inside || map.width <= 0 || map.height <= 0) return 1.0f;
    const int i = std::min(map.width - 1, static_cast<int>(std::floor(s.sc.x * map.width)));
    const int j = std::min(map.height - 1, static_cast<int>(std::floor(s.sc.y * map.height)));
    return s.sc.z - static_cast<double>(bias) > static_cast<double>(map.at(i, j)) ? 0.0f : 1.0f;
    // END SOLUTION
    // STUDENT: // TODO(Lab8.T6): outside → 1; nearest texel; 0 when sc.z − bias > stored depth.
    // STUDENT: throw rasterlab::NotImplemented("lab 8: shadow_test");
}

float pcf(const ShadowMap& map, const ShadowCoord& s, float bias, int k) {
    // BEGIN SOLUTION
    if (k != 1 && k != 3 && k != 5 && k != 7) throw InputError("pcf", "k must be 1, 3, 5 or 7, got " + std::to_string(k));
    if (!s.inside || map.width <= 0 || map.height <= 0) return 1.0f;
    const int i = std::min(map.width - 1, static_cast<int>(std::floor(s.sc.x * map.width)));
    const int j = std::min(map.height - 1, static_cast<int>(std::floor(s.sc.y * map.height)));
    const int r = (k - 1) / 2;
    const double z = s.sc.z - static_cast<double>(bias);
    int lit = 0;
    for (int b = -r; b <= r; ++b) {
        const int jj = std::clamp(j + b, 0, map.height - 1);
        for (int a = -r; a <= r; ++a) {
            const int ii = std::clamp(i + a, 0, map.width - 1);
            lit += z > static_cast<double>(map.at(ii, jj)) ? 0 : 1;
        }
    }
    return static_cast<float>(lit) / static_cast<float>(k * k);
    // END SOLUTION
    // STUDENT: // TODO(Lab8.T7): the fraction of k×k clamped taps that pass T6's comparison.
    // STUDENT: throw rasterlab::NotImplemented("lab 8: pcf");
}

}  // namespace rasterlab::lab8

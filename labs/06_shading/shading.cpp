// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/06_shading/shading.cpp instead, never this file.
// Lab 6 — shading (着色): the function bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces every solution block with the student lines after
// it and writes labs/06_shading/shading.cpp.
// The contract of every function is in labs/06_shading/shading.hpp.
#include "06_shading/shading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rasterlab/error.hpp"

namespace rasterlab::lab6 {

// ------------------------------------------------------------------ Blinn-Phong terms
Color ambient_term(const Color& k_a, const Color& I_a) {
    // TODO(Lab6.T1): Blinn-Phong › Ambient — L_a = k_a · I_a, per channel.
    throw rasterlab::NotImplemented("lab 6: ambient_term");
}

Color diffuse_term(const Color& k_d, const Color& E, const Vec3& n, const Vec3& l) {
    // TODO(Lab6.T2): Blinn-Phong › Diffuse Reflection — L_d = k_d · E · max(0, n·l).
    throw rasterlab::NotImplemented("lab 6: diffuse_term");
}

Vec3 half_vector(const Vec3& v, const Vec3& l) {
    // TODO(Lab6.T3): Blinn-Phong › Specular — h = (v + l)/‖v + l‖; zero when ‖v + l‖ ≤ 1e-6.
    throw rasterlab::NotImplemented("lab 6: half_vector");
}

namespace {
// max(0, c)^p with the stated behaviour of T4: c ≤ 0 → 0 (for every p), c capped at 1.
[[maybe_unused]] float clamped_power(float c, float p) {
    if (!(c > 0.0f)) return 0.0f;
    return std::pow(std::min(1.0f, c), p);
}
}  // namespace

Color specular_term(const Color& k_s, const Color& E, const Vec3& n, const Vec3& h, float p) {
    // TODO(Lab6.T4): Blinn-Phong › Specular — L_s = k_s · E · max(0, n·h)^p.
    // n·h ≤ 0 → 0 even for p = 0; cap n·h at 1 before pow.
    throw rasterlab::NotImplemented("lab 6: specular_term");
}

Vec3 reflect_direction(const Vec3& n, const Vec3& l) {
    // TODO(Lab6.T5): Specular — the original Phong model's mirror direction r = 2(n·l)n − l.
    throw rasterlab::NotImplemented("lab 6: reflect_direction");
}

Color phong_specular_term(const Color& k_s, const Color& E, const Vec3& r, const Vec3& v, float p) {
    // TODO(Lab6.T5): Specular — L_s = k_s · E · max(0, r·v)^p, the power as in T4.
    throw rasterlab::NotImplemented("lab 6: phong_specular_term");
}

// ------------------------------------------------------------------ lights
LightSample light_sample(const PunctualLight& light, const Vec3& P) {
    // TODO(Lab6.T6): Diffuse Reflection — I/r²: E = colour · intensity / r² for point lights,
    // no falloff for directional; range window, spot cone; r → 0 as the contract states.
    throw rasterlab::NotImplemented("lab 6: light_sample");
}

// ------------------------------------------------------------------ the model
Color blinn_phong(const Surface& s, const Vec3& eye, const BlinnPhongMaterial& m,
                  const std::vector<PunctualLight>& lights, const Color& I_a) {
    // TODO(Lab6.T7): Blinn-Phong Reflection Model — L = L_a + Σ (L_d + L_s) (+ emissive).
    throw rasterlab::NotImplemented("lab 6: blinn_phong");
}

Color phong(const Surface& s, const Vec3& eye, const BlinnPhongMaterial& m, const std::vector<PunctualLight>& lights,
            const Color& I_a) {
    // TODO(Lab6.T7): the same sum with the original Phong specular term (T5).
    throw rasterlab::NotImplemented("lab 6: phong");
}

// ------------------------------------------------------------------ normals
Vec3 face_normal(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    // TODO(Lab6.T8): normalize(cross(p1 − p0, p2 − p0)) in double, zero for a zero-area triangle.
    throw rasterlab::NotImplemented("lab 6: face_normal");
}

std::vector<Vec3> vertex_normals(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& indices,
                                 NormalWeighting weighting) {
    // TODO(Lab6.T9): 定义逐点法线 — weighted average of the adjacent face normals:
    // area: Σ cross products; angle: Σ corner angle · unit normal; skip degenerate faces.
    throw rasterlab::NotImplemented("lab 6: vertex_normals");
}

std::vector<Vec3> repair_normals(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& indices,
                                 const std::vector<Vec3>& normals) {
    // TODO(Lab6.T10): keep usable file normals (normalized); replace zero/non-finite ones by T9 (area).
    throw rasterlab::NotImplemented("lab 6: repair_normals");
}

Vec3 interpolate_normal(const Vec3& n0, const Vec3& n1, const Vec3& n2, const glm::vec3& b) {
    // TODO(Lab6.T11): 定义逐像素法线 — barycentric interpolation, then renormalize.
    throw rasterlab::NotImplemented("lab 6: interpolate_normal");
}

Vec3 shading_normal(const Vec3& n, bool front_facing, bool double_sided) {
    // TODO(Lab6.T12): reverse the normal of a double-sided material's back face.
    throw rasterlab::NotImplemented("lab 6: shading_normal");
}

// ------------------------------------------------------------------ the stages
VertexOut vertex_shader(const VertexIn& in, const Uniforms& u) {
    // TODO(Lab6.T13): 渲染管线 › Vertex Processing — MVP transform; Gouraud shades the vertex here.
    throw rasterlab::NotImplemented("lab 6: vertex_shader");
}

Color fragment_shader(const FragmentIn& f, const Uniforms& u) {
    // TODO(Lab6.T14): 渲染管线 › Fragment Processing — flat (face normal at the centroid),
    // Gouraud (interpolate colours), Phong (interpolate normal, renormalize, shade).
    throw rasterlab::NotImplemented("lab 6: fragment_shader");
}

Color to_display(const Color& L, ToneMap mode) {
    // TODO(Lab6.T15): HDR → display: clamp to [0, 1] or Reinhard L/(1 + L); NaN → 0.
    throw rasterlab::NotImplemented("lab 6: to_display");
}

}  // namespace rasterlab::lab6

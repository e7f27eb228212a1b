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
    // BEGIN SOLUTION
    return k_a * I_a;
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T1): Blinn-Phong › Ambient — L_a = k_a · I_a, per channel.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: ambient_term");
}

Color diffuse_term(const Color& k_d, const Color& E, const Vec3& n, const Vec3& l) {
    // BEGIN SOLUTION
    return k_d * E * std::max(0.0f, glm::dot(n, l));
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T2): Blinn-Phong › Diffuse Reflection — L_d = k_d · E · max(0, n·l).
    // STUDENT: throw rasterlab::NotImplemented("lab 6: diffuse_term");
}

Vec3 half_vector(const Vec3& v, const Vec3& l) {
    // BEGIN SOLUTION
    const Vec3 s = v + l;
    if (glm::dot(s, s) <= 1e-12f) return Vec3(0.0f);  // v = −l: h undefined
    return safe_normalize(s);
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T3): Blinn-Phong › Specular — h = (v + l)/‖v + l‖; zero when ‖v + l‖ ≤ 1e-6.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: half_vector");
}

namespace {
// max(0, c)^p with the stated behaviour of T4: c ≤ 0 → 0 (for every p), c capped at 1.
[[maybe_unused]] float clamped_power(float c, float p) {
    if (!(c > 0.0f)) return 0.0f;
    return std::pow(std::min(1.0f, c), p);
}
}  // namespace

Color specular_term(const Color& k_s, const Color& E, const Vec3& n, const Vec3& h, float p) {
    // BEGIN SOLUTION
    return k_s * E * clamped_power(glm::dot(n, h), p);
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T4): Blinn-Phong › Specular — L_s = k_s · E · max(0, n·h)^p.
    // STUDENT: // n·h ≤ 0 → 0 even for p = 0; cap n·h at 1 before pow.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: specular_term");
}

Vec3 reflect_direction(const Vec3& n, const Vec3& l) {
    // BEGIN SOLUTION
    return 2.0f * glm::dot(n, l) * n - l;
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T5): Specular — the original Phong model's mirror direction r = 2(n·l)n − l.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: reflect_direction");
}

Color phong_specular_term(const Color& k_s, const Color& E, const Vec3& r, const Vec3& v, float p) {
    // BEGIN SOLUTION
    return k_s * E * clamped_power(glm::dot(r, v), p);
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T5): Specular — L_s = k_s · E · max(0, r·v)^p, the power as in T4.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: phong_specular_term");
}

// ------------------------------------------------------------------ lights
LightSample light_sample(const PunctualLight& light, const Vec3& P) {
    // BEGIN SOLUTION
    LightSample s;
    if (light.type == Light::Type::directional) {
        s.l = -light.direction;
        s.E = light.color * light.intensity;
        return s;
    }
    const Vec3 d = light.position - P;
    s.r = glm::length(d);
    s.l = safe_normalize(d);
    if (s.l == Vec3(0.0f)) return LightSample{};  // P at the light: no direction, no light
    const float r = std::max(s.r, kMinLightDistance);
    float attenuation = 1.0f / (r * r);
    if (std::isfinite(light.range)) {
        const float q = s.r / light.range;
        attenuation *= std::clamp(1.0f - q * q * q * q, 0.0f, 1.0f);
    }
    if (light.type == Light::Type::spot) {
        const float cos_outer = std::cos(light.outer_cone), cos_inner = std::cos(light.inner_cone);
        const float scale = 1.0f / std::max(1e-3f, cos_inner - cos_outer);
        const float t = std::clamp((glm::dot(light.direction, -s.l) - cos_outer) * scale, 0.0f, 1.0f);
        attenuation *= t * t;
    }
    s.E = light.color * (light.intensity * attenuation);
    return s;
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T6): Diffuse Reflection — I/r²: E = colour · intensity / r² for point lights,
    // STUDENT: // no falloff for directional; range window, spot cone; r → 0 as the contract states.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: light_sample");
}

// ------------------------------------------------------------------ the model
Color blinn_phong(const Surface& s, const Vec3& eye, const BlinnPhongMaterial& m,
                  const std::vector<PunctualLight>& lights, const Color& I_a) {
    // BEGIN SOLUTION
    Color L = m.emissive + ambient_term(m.k_a, I_a);
    const Vec3 v = safe_normalize(eye - s.position);
    for (const PunctualLight& light : lights) {
        const LightSample ls = light_sample(light, s.position);
        L += diffuse_term(m.k_d, ls.E, s.normal, ls.l);
        L += specular_term(m.k_s, ls.E, s.normal, half_vector(v, ls.l), m.p);
    }
    return L;
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T7): Blinn-Phong Reflection Model — L = L_a + Σ (L_d + L_s) (+ emissive).
    // STUDENT: throw rasterlab::NotImplemented("lab 6: blinn_phong");
}

Color phong(const Surface& s, const Vec3& eye, const BlinnPhongMaterial& m, const std::vector<PunctualLight>& lights,
            const Color& I_a) {
    // BEGIN SOLUTION
    Color L = m.emissive + ambient_term(m.k_a, I_a);
    const Vec3 v = safe_normalize(eye - s.position);
    for (const PunctualLight& light : lights) {
        const LightSample ls = light_sample(light, s.position);
        L += diffuse_term(m.k_d, ls.E, s.normal, ls.l);
        L += phong_specular_term(m.k_s, ls.E, reflect_direction(s.normal, ls.l), v, m.p);
    }
    return L;
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T7): the same sum with the original Phong specular term (T5).
    // STUDENT: throw rasterlab::NotImplemented("lab 6: phong");
}

// ------------------------------------------------------------------ normals
Vec3 face_normal(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    // BEGIN SOLUTION
    const glm::dvec3 a(p0), c = glm::cross(glm::dvec3(p1) - a, glm::dvec3(p2) - a);
    const double m = std::max({std::abs(c.x), std::abs(c.y), std::abs(c.z)});
    if (!(m > 0.0) || !std::isfinite(m)) return Vec3(0.0f);
    return Vec3(glm::normalize(c / m));
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T8): normalize(cross(p1 − p0, p2 − p0)) in double, zero for a zero-area triangle.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: face_normal");
}

std::vector<Vec3> vertex_normals(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& indices,
                                 NormalWeighting weighting) {
    // BEGIN SOLUTION
    if (indices.size() % 3 != 0)
        throw InputError("vertex_normals", "index count " + std::to_string(indices.size()) + " is not a multiple of 3");
    for (std::uint32_t i : indices)
        if (i >= positions.size())
            throw InputError("vertex_normals", "index " + std::to_string(i) + " out of range (" +
                                                   std::to_string(positions.size()) + " positions)");
    // Accumulate in double: many faces meet at a vertex, and the test compares
    // with analytic normals.
    std::vector<glm::dvec3> sum(positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t id[3] = {indices[t], indices[t + 1], indices[t + 2]};
        const glm::dvec3 p[3] = {glm::dvec3(positions[id[0]]), glm::dvec3(positions[id[1]]),
                                 glm::dvec3(positions[id[2]])};
        const glm::dvec3 c = glm::cross(p[1] - p[0], p[2] - p[0]);
        const double longest2 = std::max({glm::dot(p[1] - p[0], p[1] - p[0]), glm::dot(p[2] - p[1], p[2] - p[1]),
                                          glm::dot(p[0] - p[2], p[0] - p[2])});
        const double len = glm::length(c);
        if (!(len > 1e-6 * longest2)) continue;  // degenerate: skipped by both weightings
        if (weighting == NormalWeighting::area) {
            for (std::uint32_t k : id) sum[k] += c;
        } else {
            const glm::dvec3 unit = c / len;
            for (int k = 0; k < 3; ++k) {
                const glm::dvec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
                const double angle = std::atan2(glm::length(glm::cross(e1, e2)), glm::dot(e1, e2));
                sum[id[k]] += angle * unit;
            }
        }
    }
    std::vector<Vec3> out(positions.size());
    for (std::size_t i = 0; i < sum.size(); ++i) {
        const double len = glm::length(sum[i]);
        out[i] = len > 0.0 && std::isfinite(len) ? Vec3(sum[i] / len) : Vec3(0.0f);
    }
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T9): 定义逐点法线 — weighted average of the adjacent face normals:
    // STUDENT: // area: Σ cross products; angle: Σ corner angle · unit normal; skip degenerate faces.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: vertex_normals");
}

std::vector<Vec3> repair_normals(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& indices,
                                 const std::vector<Vec3>& normals) {
    // BEGIN SOLUTION
    std::vector<Vec3> out(positions.size(), Vec3(0.0f));
    bool need = normals.size() != positions.size();
    for (std::size_t i = 0; i < out.size() && !need; ++i) {
        out[i] = safe_normalize(normals[i]);
        need = out[i] == Vec3(0.0f);
    }
    if (!need) return out;
    const std::vector<Vec3> computed = vertex_normals(positions, indices, NormalWeighting::area);
    for (std::size_t i = 0; i < out.size(); ++i) {
        const Vec3 n = normals.size() == positions.size() ? safe_normalize(normals[i]) : Vec3(0.0f);
        out[i] = n == Vec3(0.0f) ? computed[i] : n;
    }
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T10): keep usable file normals (normalized); replace zero/non-finite ones by T9 (area).
    // STUDENT: throw rasterlab::NotImplemented("lab 6: repair_normals");
}

Vec3 interpolate_normal(const Vec3& n0, const Vec3& n1, const Vec3& n2, const glm::vec3& b) {
    // BEGIN SOLUTION
    return safe_normalize(b.x * n0 + b.y * n1 + b.z * n2);
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T11): 定义逐像素法线 — barycentric interpolation, then renormalize.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: interpolate_normal");
}

Vec3 shading_normal(const Vec3& n, bool front_facing, bool double_sided) {
    // BEGIN SOLUTION
    return (!front_facing && double_sided) ? -n : n;
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T12): reverse the normal of a double-sided material's back face.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: shading_normal");
}

// ------------------------------------------------------------------ the stages
VertexOut vertex_shader(const VertexIn& in, const Uniforms& u) {
    // BEGIN SOLUTION
    VertexOut out;
    const glm::vec4 p(in.position, 1.0f);
    out.clip = u.mvp * p;
    out.world = Vec3(u.model * p);
    out.normal = safe_normalize(u.normal * in.normal);
    if (u.frequency == ShadingFrequency::gouraud)
        out.color = blinn_phong({out.world, out.normal}, u.eye, u.material, u.lights, u.ambient);
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T13): 渲染管线 › Vertex Processing — MVP transform; Gouraud shades the vertex here.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: vertex_shader");
}

Color fragment_shader(const FragmentIn& f, const Uniforms& u) {
    // BEGIN SOLUTION
    const VertexOut &a = *f.v[0], &b = *f.v[1], &c = *f.v[2];
    switch (u.frequency) {
        case ShadingFrequency::flat: {
            const Vec3 n = shading_normal(face_normal(a.world, b.world, c.world), f.front_facing, u.double_sided);
            const Vec3 centroid = (a.world + b.world + c.world) / 3.0f;
            return blinn_phong({centroid, n}, u.eye, u.material, u.lights, u.ambient);
        }
        case ShadingFrequency::gouraud:
            return f.bary.x * a.color + f.bary.y * b.color + f.bary.z * c.color;
        case ShadingFrequency::phong:
        default: {
            const Vec3 P = f.bary.x * a.world + f.bary.y * b.world + f.bary.z * c.world;
            const Vec3 n = shading_normal(interpolate_normal(a.normal, b.normal, c.normal, f.bary), f.front_facing,
                                          u.double_sided);
            return blinn_phong({P, n}, u.eye, u.material, u.lights, u.ambient);
        }
    }
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T14): 渲染管线 › Fragment Processing — flat (face normal at the centroid),
    // STUDENT: // Gouraud (interpolate colours), Phong (interpolate normal, renormalize, shade).
    // STUDENT: throw rasterlab::NotImplemented("lab 6: fragment_shader");
}

Color to_display(const Color& L, ToneMap mode) {
    // BEGIN SOLUTION
    Color out;
    for (int k = 0; k < 3; ++k) {
        const float x = L[k];
        if (std::isnan(x) || x <= 0.0f) {
            out[k] = 0.0f;
        } else if (mode == ToneMap::reinhard) {
            out[k] = std::isinf(x) ? 1.0f : x / (1.0f + x);
        } else {
            out[k] = std::min(x, 1.0f);
        }
    }
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab6.T15): HDR → display: clamp to [0, 1] or Reinhard L/(1 + L); NaN → 0.
    // STUDENT: throw rasterlab::NotImplemented("lab 6: to_display");
}

}  // namespace rasterlab::lab6

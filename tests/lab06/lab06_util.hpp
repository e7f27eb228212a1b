#pragma once
// Helpers shared by the lab 6 tests (public and hidden). Expected values in the
// tests come from hand computation (written out beside each check) or from the
// closed forms of the notes' formulas evaluated here in double precision,
// independently of the code under test.
#include <cmath>
#include <limits>
#include <vector>

#include "support/catch.hpp"

#include "06_shading/shading.hpp"
#include "rasterlab/procedural.hpp"

namespace lab6test {

using namespace rasterlab;
using namespace rasterlab::lab6;

inline bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// |a − b| ≤ tol in every component (tol absolute).
inline bool near(const glm::vec3& a, const glm::vec3& b, float tol = 1e-6f) {
    return finite(a) && std::abs(a.x - b.x) <= tol && std::abs(a.y - b.y) <= tol && std::abs(a.z - b.z) <= tol;
}

inline glm::vec3 unit(float x, float y, float z) {
    const double n = std::sqrt(double(x) * x + double(y) * y + double(z) * z);
    return glm::vec3(float(x / n), float(y / n), float(z / n));
}

// A unit vector in the x-z plane at `deg` degrees from +z toward +x.
inline glm::vec3 in_xz(double deg) {
    const double a = deg * M_PI / 180.0;
    return glm::vec3(float(std::sin(a)), 0.0f, float(std::cos(a)));
}

inline PunctualLight point_light(glm::vec3 pos, float intensity, glm::vec3 colour = glm::vec3(1.0f)) {
    PunctualLight l;
    l.type = Light::Type::point;
    l.position = pos;
    l.intensity = intensity;
    l.color = colour;
    return l;
}

inline PunctualLight directional_light(glm::vec3 travel, float lux, glm::vec3 colour = glm::vec3(1.0f)) {
    PunctualLight l;
    l.type = Light::Type::directional;
    l.direction = travel;
    l.intensity = lux;
    l.color = colour;
    return l;
}

// The angle in degrees between two non-zero vectors, in double.
inline double angle_deg(const glm::vec3& a, const glm::vec3& b) {
    const glm::dvec3 x(a), y(b);
    return std::atan2(glm::length(glm::cross(x, y)), glm::dot(x, y)) * 180.0 / M_PI;
}

// A closed cube [−1, 1]³ with 8 shared vertices, 12 counter-clockwise (outward)
// triangles. Vertex 7 = (1, 1, 1). The diagonals of the +x and +y faces run
// through vertex 7; the diagonal of the +z face does not, so vertex 7 belongs to
// 2 + 2 + 1 triangles.
struct IndexedMesh {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
};
inline IndexedMesh corner_cube() {
    IndexedMesh m;
    for (int i = 0; i < 8; ++i)  // bit 0 = x, bit 1 = y, bit 2 = z
        m.positions.emplace_back(i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f, i & 4 ? 1.0f : -1.0f);
    m.indices = {
        1, 3, 7, 1, 7, 5,  // +x (x = 1: 1 3 5 7), diagonal 1–7
        2, 6, 7, 2, 7, 3,  // +y (y = 1: 2 3 6 7), diagonal 2–7
        4, 5, 7, 4, 7, 6,  // +z placeholder, replaced below
        0, 4, 6, 0, 6, 2,  // −x
        0, 1, 5, 0, 5, 4,  // −y
        0, 2, 3, 0, 3, 1,  // −z
    };
    // +z (z = 1: 4 5 6 7) split along 5–6, so vertex 7 is in one triangle only.
    m.indices[12] = 4; m.indices[13] = 5; m.indices[14] = 6;
    m.indices[15] = 5; m.indices[16] = 7; m.indices[17] = 6;
    return m;
}

// The shading-frequency experiment without a rasterizer: a UV sphere (unit
// radius, centre 0) shaded by the student's stages at points spread over every
// triangle that faces the eye (a barycentric grid of `grid` steps per edge),
// against the reference "the exact sphere": blinn_phong at the radial
// projection P/|P| of the same point with the analytic normal P/|P|.
// Returns the mean absolute error (all three channels, linear HDR values).
inline Uniforms sphere_uniforms(ShadingFrequency f) {
    Uniforms u;
    u.frequency = f;
    u.eye = {0.0f, 0.5f, 4.0f};
    u.ambient = glm::vec3(1.0f);
    u.lights = {point_light({3.0f, 4.0f, 2.0f}, 30.0f)};
    u.material.k_a = glm::vec3(0.05f);  // the benchmark's variant (b) constants
    u.material.k_d = glm::vec3(0.7f);
    u.material.k_s = glm::vec3(0.4f);
    u.material.p = 64.0f;
    return u;
}

inline double sphere_frequency_error(ShadingFrequency f, int segments, int rings, int grid = 6) {
    const Uniforms u = sphere_uniforms(f);
    const Mesh mesh = make_uv_sphere(segments, rings, 1.0f);
    const Primitive& p = mesh.primitives[0];
    std::vector<VertexOut> out(p.positions.size());
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = vertex_shader({p.positions[i], p.normals[i]}, u);
    double sum = 0;
    long count = 0;
    for (std::size_t t = 0; t + 2 < p.indices.size(); t += 3) {
        const VertexOut* v[3] = {&out[p.indices[t]], &out[p.indices[t + 1]], &out[p.indices[t + 2]]};
        const glm::vec3 c = (v[0]->world + v[1]->world + v[2]->world) / 3.0f;
        const glm::vec3 fn = glm::cross(v[1]->world - v[0]->world, v[2]->world - v[0]->world);
        if (!(glm::dot(fn, u.eye - c) > 0.0f)) continue;  // back-facing or zero-area: culled
        FragmentIn fr;
        for (int k = 0; k < 3; ++k) fr.v[k] = v[k];
        for (int a = 0; a <= grid; ++a)
            for (int b = 0; a + b <= grid; ++b) {
                fr.bary = glm::vec3(float(a) / grid, float(b) / grid, float(grid - a - b) / grid);
                const glm::vec3 P = fr.bary.x * v[0]->world + fr.bary.y * v[1]->world + fr.bary.z * v[2]->world;
                const glm::vec3 S = glm::normalize(P);
                const glm::vec3 ref = blinn_phong({S, S}, u.eye, u.material, u.lights, u.ambient);
                const glm::vec3 got = fragment_shader(fr, u);
                const glm::vec3 d = glm::abs(got - ref);
                sum += double(d.x) + d.y + d.z;
                count += 3;
            }
    }
    return count ? sum / count : std::numeric_limits<double>::infinity();
}

}  // namespace lab6test

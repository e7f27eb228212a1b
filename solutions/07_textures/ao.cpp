// Lab 7 part 2 — ambient occlusion baked into a texture (预计算, 空间换时间).
// The ONE source of solution and skeleton (tools/skelgen.py writes
// labs/07_textures/ao.cpp from it). Contracts: labs/07_textures/ao.hpp.
#include "07_textures/ao.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "07_textures/bump.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab7 {

glm::dvec3 cosine_hemisphere(double u1, double u2) {
    // BEGIN SOLUTION
    const double r = std::sqrt(std::max(0.0, u1)), phi = 2.0 * std::numbers::pi * u2;
    return {r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0, 1.0 - u1))};
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T30): uniform on the disc (r = √u1, φ = 2πu2), lifted to the hemisphere.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: cosine_hemisphere");
}

double ray_triangle(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b,
                    const glm::dvec3& c, double t_min) {
    // BEGIN SOLUTION
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 pv = glm::cross(d, e2);
    const double det = glm::dot(e1, pv);
    // The ray's angle with the plane: |det| = |d|·|e1 × e2|·sin(angle). The same
    // bound as Lab 8's kParallel; false for NaN, so NaN input misses.
    if (!(std::abs(det) > 1e-12 * glm::length(d) * glm::length(glm::cross(e1, e2)))) return -1.0;
    const glm::dvec3 tv = o - a;
    const double u = glm::dot(tv, pv) / det;
    if (!(u >= 0.0 && u <= 1.0)) return -1.0;
    const glm::dvec3 qv = glm::cross(tv, e1);
    const double v = glm::dot(d, qv) / det;
    if (!(v >= 0.0 && u + v <= 1.0)) return -1.0;
    const double t = glm::dot(e2, qv) / det;
    return t > t_min ? t : -1.0;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T31): Möller–Trumbore: det, u, v, t; −1 for no hit.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: ray_triangle");
}

double ambient_occlusion(const glm::dvec3& p, const glm::dvec3& n, const Occluders& occ, int m,
                         double max_distance) {
    // BEGIN SOLUTION
    if (m <= 0) return 1.0;
    const Frame f = orthonormal_basis(glm::vec3(n));
    const glm::dvec3 t(f.t), b(f.b), nn(f.n);
    const glm::dvec3 o = p + 1e-4 * nn;
    int open = 0;
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
            const glm::dvec3 l = cosine_hemisphere((i + 0.5) / m, (j + 0.5) / m);
            const glm::dvec3 w = l.x * t + l.y * b + l.z * nn;
            bool hit = false;
            for (std::size_t k = 0; k + 2 < occ.p.size() && !hit; k += 3) {
                const double th = ray_triangle(o, w, occ.p[k], occ.p[k + 1], occ.p[k + 2], 0.0);
                hit = th > 0.0 && th < max_distance;
            }
            if (!hit) ++open;
        }
    return static_cast<double>(open) / (static_cast<double>(m) * m);
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T32): m×m strata-centre directions in a frame around n; the fraction that escapes.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: ambient_occlusion");
}

ImageF bake_ao(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
               std::span<const glm::vec2> uvs, std::span<const std::uint32_t> indices, const Occluders& occ, int W,
               int H, int m, double max_distance) {
    // BEGIN SOLUTION
    if (normals.size() != positions.size() || uvs.size() != positions.size())
        throw InputError("bake_ao", "need one normal and one uv per position");
    if (W <= 0 || H <= 0) throw InputError("bake_ao", "texture size must be positive");
    ImageF out(W, H, 1, 1.0f);
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
            const glm::dvec2 q((i + 0.5) / W, (j + 0.5) / H);
            for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
                const std::uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
                const glm::dvec2 a(uvs[i0]), b(uvs[i1]), c(uvs[i2]);
                const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
                if (!(std::abs(det) > 0)) continue;
                const double l1 = ((q.x - a.x) * (c.y - a.y) - (c.x - a.x) * (q.y - a.y)) / det;
                const double l2 = ((b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y)) / det;
                const double l0 = 1.0 - l1 - l2;
                if (l0 < -1e-9 || l1 < -1e-9 || l2 < -1e-9) continue;
                const glm::dvec3 p = l0 * glm::dvec3(positions[i0]) + l1 * glm::dvec3(positions[i1]) +
                                     l2 * glm::dvec3(positions[i2]);
                const glm::dvec3 n = glm::normalize(l0 * glm::dvec3(normals[i0]) + l1 * glm::dvec3(normals[i1]) +
                                                    l2 * glm::dvec3(normals[i2]));
                out.pixel(i, j)[0] = static_cast<float>(ambient_occlusion(p, n, occ, m, max_distance));
                break;
            }
        }
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T33): per texel centre: the covering uv triangle, p and n there, ambient_occlusion.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: bake_ao");
}

// Given (not a task).
void add_occluders(Occluders& occ, std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                   const glm::dmat4& model) {
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
        for (int k = 0; k < 3; ++k) {
            const std::uint32_t i = indices[t + static_cast<std::size_t>(k)];
            if (i >= positions.size()) throw InputError("add_occluders", "index out of range");
            occ.p.push_back(glm::dvec3(model * glm::dvec4(glm::dvec3(positions[i]), 1.0)));
        }
}

}  // namespace rasterlab::lab7

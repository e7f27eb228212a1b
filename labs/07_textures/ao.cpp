// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/07_textures/ao.cpp instead, never this file.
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
    // TODO(Lab7.T30): uniform on the disc (r = √u1, φ = 2πu2), lifted to the hemisphere.
    throw rasterlab::NotImplemented("lab 7: cosine_hemisphere");
}

double ray_triangle(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b,
                    const glm::dvec3& c, double t_min) {
    // TODO(Lab7.T31): Möller–Trumbore: det, u, v, t; −1 for no hit.
    throw rasterlab::NotImplemented("lab 7: ray_triangle");
}

double ambient_occlusion(const glm::dvec3& p, const glm::dvec3& n, const Occluders& occ, int m,
                         double max_distance) {
    // TODO(Lab7.T32): m×m strata-centre directions in a frame around n; the fraction that escapes.
    throw rasterlab::NotImplemented("lab 7: ambient_occlusion");
}

ImageF bake_ao(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
               std::span<const glm::vec2> uvs, std::span<const std::uint32_t> indices, const Occluders& occ, int W,
               int H, int m, double max_distance) {
    // TODO(Lab7.T33): per texel centre: the covering uv triangle, p and n there, ambient_occlusion.
    throw rasterlab::NotImplemented("lab 7: bake_ao");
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

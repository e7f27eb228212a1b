// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/07_textures/bump.cpp instead, never this file.
// Lab 7 part 2 — bump, normal and displacement mapping (凹凸贴图, 位移贴图).
// The ONE source of solution and skeleton (tools/skelgen.py writes
// labs/07_textures/bump.cpp from it). Contracts: labs/07_textures/bump.hpp.
#include "07_textures/bump.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rasterlab/error.hpp"

namespace rasterlab::lab7 {

namespace {

[[maybe_unused]] bool finite3(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

UvTangents tangent_from_uv(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, const glm::vec2& uv0,
                           const glm::vec2& uv1, const glm::vec2& uv2) {
    // TODO(Lab7.T20): solve [e1 e2] = [dp/du dp/dv]·[Δ1 Δ2] with the 2×2 inverse; degenerate → ok = false.
    throw rasterlab::NotImplemented("lab 7: tangent_from_uv");
}

Frame orthonormal_basis(const glm::vec3& n) {
    // TODO(Lab7.T21): Duff et al. 2017's branchless basis (never divides by ~0, unlike √(x²+z²)).
    throw rasterlab::NotImplemented("lab 7: orthonormal_basis");
}

Frame tbn_frame(const glm::vec3& n, const glm::vec4& tangent) {
    // TODO(Lab7.T22): Gram–Schmidt T against N, B = w·cross(N, T); degenerate tangent → orthonormal_basis.
    throw rasterlab::NotImplemented("lab 7: tbn_frame");
}

glm::vec3 normal_from_map(const Frame& frame, const glm::vec3& rgb, float scale) {
    // TODO(Lab7.T23): n_ts = (2·rgb − 1)·(scale, scale, 1), into the world with the frame, normalise.
    throw rasterlab::NotImplemented("lab 7: normal_from_map");
}

glm::dvec2 height_derivatives(const ImageF& height, const glm::dvec2& uv, WrapMode wrap) {
    // TODO(Lab7.T24a): central differences of bilinear lookups one texel apart, per uv unit.
    throw rasterlab::NotImplemented("lab 7: height_derivatives");
}

glm::vec3 bump_normal(const glm::vec3& n, const glm::vec3& dpdu, const glm::vec3& dpdv, const glm::dvec2& dh,
                      float k) {
    // TODO(Lab7.T24b): tangents ⟂ n, tilted by k·dh·n, crossed; keep n's side.
    throw rasterlab::NotImplemented("lab 7: bump_normal");
}

std::vector<glm::vec3> displace(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                std::span<const glm::vec2> uvs, const ImageF& height, float k, WrapMode wrap) {
    // TODO(Lab7.T25): p' = p + k·h(uv)·n per vertex (check the sizes).
    throw rasterlab::NotImplemented("lab 7: displace");
}

// ---------------------------------------------------------------------------
// Given (not tasks)
// ---------------------------------------------------------------------------

std::vector<glm::vec4> vertex_tangents(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                       std::span<const glm::vec2> uvs, std::span<const std::uint32_t> indices) {
    if (normals.size() != positions.size() || uvs.size() != positions.size())
        throw InputError("vertex_tangents", "need one normal and one uv per position");
    std::vector<glm::dvec3> su(positions.size(), glm::dvec3(0.0)), sv(positions.size(), glm::dvec3(0.0));
    for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
        const std::uint32_t i0 = indices[t], i1 = indices[t + 1], i2 = indices[t + 2];
        if (i0 >= positions.size() || i1 >= positions.size() || i2 >= positions.size())
            throw InputError("vertex_tangents", "index out of range");
        const UvTangents g = tangent_from_uv(positions[i0], positions[i1], positions[i2], uvs[i0], uvs[i1], uvs[i2]);
        if (!g.ok) continue;
        const glm::dvec2 d1 = glm::dvec2(uvs[i1]) - glm::dvec2(uvs[i0]), d2 = glm::dvec2(uvs[i2]) - glm::dvec2(uvs[i0]);
        const double area = std::abs(d1.x * d2.y - d2.x * d1.y);
        for (std::uint32_t i : {i0, i1, i2}) {
            su[i] += area * glm::dvec3(g.dpdu);
            sv[i] += area * glm::dvec3(g.dpdv);
        }
    }
    std::vector<glm::vec4> out(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) {
        const Frame f = tbn_frame(normals[i], glm::vec4(glm::vec3(su[i]), 1.0f));
        const float w = glm::dot(glm::dvec3(glm::cross(f.n, f.t)), sv[i]) < 0.0 ? -1.0f : 1.0f;
        out[i] = glm::vec4(f.t, w);
    }
    return out;
}

}  // namespace rasterlab::lab7

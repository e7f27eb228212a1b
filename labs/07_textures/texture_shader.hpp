#pragma once
// Lab 7's renderer glue (read it; you do not edit it): a Shader for Lab 4's
// SampleRenderer (labs/04_antialiasing/sample_draw.hpp) that samples a
// FilteredTexture (filters.hpp) at each fragment.
//
// 「纹理映射 › Applying Textures」, as the notes write it:
//     for each rasterized screen sample (x, y):       ← the renderer (Labs 3, 4)
//         (u, v) = evaluate texture coordinate at (x, y)   ← uv_at: Lab3.T7 + Lab7.T1
//         texcolor = texture.sample(u, v)             ← your filters (T3–T14)
//         set sample's color to texcolor              ← × the material's factor
//
// DERIVATIVES. A GPU takes d(uv)/dx, d(uv)/dy as differences over 2×2 pixel
// quads (Lab7.T7a). Lab 4's SampleRenderer shades one fragment at a time, in
// coverage-bit order, and never shades pixels outside the triangle, so it has
// no quads. uv_at therefore computes the derivatives ANALYTICALLY at the
// shaded point from the triangle's perspective-correct interpolation:
//     uv = N / D,  N = Σ λ_k·(uv_k/w_k),  D = Σ λ_k/w_k,
// λ affine in screen space, so N and D are affine and
//     d(uv)/dx = (∂N/∂x − uv·∂D/∂x) / D     (the same for y).
// This is the exact derivative at the point (a quad difference is its
// one-pixel finite difference), exact for a plane or a sphere's flat facets.
// For true quad derivatives the renderer would have to rasterize 2×2 quads,
// shade the "helper" pixels of a quad that the triangle does not cover, and
// hand the shader all four fragments together.
#include <array>
#include <cmath>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "04_antialiasing/sample_draw.hpp"
#include "07_textures/filters.hpp"

namespace rasterlab::lab7 {

enum class Interpolation { perspective, screen };

// uv and its screen derivatives at a point.
struct UvSample {
    glm::dvec2 uv{0.0};
    UvDerivatives d;
};

// uv at screen position p (pixels) inside an emitted triangle t whose ORIGINAL
// triangle has vertex uvs uv[0..2]. perspective: Lab7.T1's weights; screen:
// the screen-space barycentrics (wrong under perspective; for the comparison).
// with_derivatives = false skips d(uv)/dx, d(uv)/dy (left 0), e.g. for a
// supersampled reference that samples level 0 only.
inline UvSample uv_at(const lab3::TriangleVertices& t, const std::array<glm::dvec2, 3>& uv, glm::dvec2 p,
                      Interpolation mode = Interpolation::perspective, bool with_derivatives = true) {
    std::array<glm::dvec2, 3> e;  // uv at the emitted vertices
    for (int k = 0; k < 3; ++k) {
        const lab3::Vec3& b = t.bary[static_cast<std::size_t>(k)];
        e[static_cast<std::size_t>(k)] = b.x * uv[0] + b.y * uv[1] + b.z * uv[2];
    }
    const glm::dvec2 a(t.v[0].x, t.v[0].y), b(t.v[1].x, t.v[1].y), c(t.v[2].x, t.v[2].y);
    const glm::dvec3 l = lab3::barycentric(p, a, b, c);
    const glm::dvec3 q = mode == Interpolation::perspective ? glm::dvec3(t.v[0].inv_w, t.v[1].inv_w, t.v[2].inv_w)
                                                            : glm::dvec3(1.0);
    const glm::dvec3 w = mode == Interpolation::perspective ? perspective_weights(l, q) : l;
    UvSample s;
    s.uv = w.x * e[0] + w.y * e[1] + w.z * e[2];
    if (!with_derivatives) return s;
    // λ is affine, so one-pixel differences are its exact gradient.
    const glm::dvec3 lx = lab3::barycentric(p + glm::dvec2(1, 0), a, b, c) - l;
    const glm::dvec3 ly = lab3::barycentric(p + glm::dvec2(0, 1), a, b, c) - l;
    const double D = glm::dot(l, q);
    if (D > 0 && std::isfinite(D)) {
        const glm::dvec2 Nx = lx.x * q.x * e[0] + lx.y * q.y * e[1] + lx.z * q.z * e[2];
        const glm::dvec2 Ny = ly.x * q.x * e[0] + ly.y * q.y * e[1] + ly.z * q.z * e[2];
        s.d.dx = (Nx - s.uv * glm::dot(lx, q)) / D;
        s.d.dy = (Ny - s.uv * glm::dot(ly, q)) / D;
    }
    return s;
}

// What the shader needs per draw call (indexed like the draws).
struct TexturedDraw {
    std::span<const glm::vec2> uvs;            // per vertex of the draw's positions
    const FilteredTexture* texture = nullptr;  // nullptr: the factor alone
    glm::vec4 factor{1.0f};                    // the material's base-colour factor
};

// The Lab 7 shader: base colour = factor × texture(uv).
struct TextureShader {
    static constexpr bool uses_vertices = true;
    std::span<const TexturedDraw> draws;
    Interpolation interpolation = Interpolation::perspective;
    bool derivatives = true;  // false: the filter gets zero derivatives (level 0 only)

    glm::vec4 shade(const lab4::FragmentIn& f) const {
        const TexturedDraw& td = draws[f.draw];
        if (!td.texture) return td.factor;
        const std::size_t base = static_cast<std::size_t>(f.primitive) * 3;
        const std::span<const std::uint32_t> idx = f.call->indices;
        const std::array<glm::dvec2, 3> uv{glm::dvec2(td.uvs[idx[base]]), glm::dvec2(td.uvs[idx[base + 1]]),
                                           glm::dvec2(td.uvs[idx[base + 2]])};
        const UvSample s = uv_at(*f.vertices, uv, f.position, interpolation, derivatives);
        return td.factor * td.texture->sample(s.uv, s.d);
    }
};

}  // namespace rasterlab::lab7

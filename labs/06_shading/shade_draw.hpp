#pragma once
// Lab 6 glue (students read it, do not edit it): the lab's two shader stages
// plugged into Lab 4's sample renderer, in the order 「渲染管线 › Graphics
// Pipeline」 draws them:
//
//   Vertex Processing    vertex_stage(): vertex_shader (T13) on every vertex of
//                        a draw, once per frame — world position, world normal
//                        and, for Gouraud, the vertex colour. (The renderer's
//                        front end does its own MVP for clipping and coverage.)
//   Rasterization        lab4::SampleRenderer: Lab 3 coverage (+ Lab 5 depth
//                        when a depth policy is given).
//   Fragment Processing  BlinnPhongShader<F>::shade(): perspective-correct
//                        barycentrics of the pixel, fragment_shader (T14),
//                        to_display (T15).
//
// Flat shading is constant per triangle, so BlinnPhongShader<flat> tells the
// renderer (constant_per_triangle): one shader call per triangle and tile,
// and no per-triangle vertex data is kept (uses_vertices = false).
// A single convex mesh with back-face culling needs no depth buffer: use
// lab4::SampleRenderer<lab4::NoDepth, BlinnPhongShader<F>>; scenes with
// overlap use engine::ZBuffer as the Depth policy.
#include <span>
#include <vector>

#include "04_antialiasing/sample_draw.hpp"
#include "06_shading/shading.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab6 {

// One draw for the shader: its indices, the Vertex Processing outputs of every
// vertex, and the uniforms its fragments are shaded with. An UNLIT draw
// (KHR_materials_unlit, or a scene without normals the renderer chose not to
// light) has no vertices and no uniforms in use: its fragments get
// `unlit_color`, and nothing is interpolated for it.
struct LitDraw {
    std::span<const std::uint32_t> indices;
    std::vector<VertexOut> vertices;
    Uniforms uniforms;
    bool lit = true;
    glm::vec4 unlit_color{1.0f};
};

// An unlit draw of colour c (written as it is: no lighting, no tone map).
inline LitDraw unlit_draw(const glm::vec4& c) {
    LitDraw d;
    d.lit = false;
    d.unlit_color = c;
    return d;
}

// Vertex Processing for one draw. `normals` must have one entry per position
// (use repair_normals, T10, on a file's normals first). u.frequency decides
// whether vertex_shader computes Gouraud colours.
inline LitDraw vertex_stage(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                            std::span<const std::uint32_t> indices, const Uniforms& u) {
    if (normals.size() != positions.size())
        throw InputError("vertex_stage", "need one normal per position (" + std::to_string(normals.size()) + " for " +
                                             std::to_string(positions.size()) + ")");
    LitDraw d;
    d.indices = indices;
    d.uniforms = u;
    d.vertices.resize(positions.size());
    for (std::size_t i = 0; i < positions.size(); ++i) d.vertices[i] = vertex_shader({positions[i], normals[i]}, u);
    return d;
}

// Fragment Processing: the Shader of lab4::SampleRenderer. `draws[k]` belongs
// to the renderer's draw call k, and its uniforms' frequency must be F.
template <ShadingFrequency F>
struct BlinnPhongShader {
    static constexpr bool constant_per_triangle = F == ShadingFrequency::flat;
    static constexpr bool uses_vertices = F != ShadingFrequency::flat;
    const std::vector<LitDraw>* draws = nullptr;
    ToneMap tone = ToneMap::clamp;

    glm::vec4 shade(const lab4::FragmentIn& f) const {
        const LitDraw& d = (*draws)[f.draw];
        if (!d.lit) return d.unlit_color;
        const std::size_t t = 3 * static_cast<std::size_t>(f.primitive);
        FragmentIn in;
        for (int k = 0; k < 3; ++k) in.v[k] = &d.vertices[d.indices[t + static_cast<std::size_t>(k)]];
        if constexpr (F == ShadingFrequency::flat) {
            // Which side faces the eye, in world space (the renderer keeps no
            // screen vertices for a constant shader).
            const Vec3 c = (in.v[0]->world + in.v[1]->world + in.v[2]->world) / 3.0f;
            const Vec3 n = glm::cross(in.v[1]->world - in.v[0]->world, in.v[2]->world - in.v[0]->world);
            in.front_facing = glm::dot(n, d.uniforms.eye - c) >= 0.0f;
        } else {
            const lab4::TriangleVertices& tv = *f.vertices;
            in.bary = glm::vec3(lab4::interpolation_weights(tv, f.position));
            // Counter-clockwise on screen (y up) = front, as Lab 3 decides it.
            const double area = (tv.v[1].x - tv.v[0].x) * (tv.v[2].y - tv.v[0].y) -
                                (tv.v[1].y - tv.v[0].y) * (tv.v[2].x - tv.v[0].x);
            in.front_facing = area >= 0.0;
        }
        return glm::vec4(to_display(fragment_shader(in, d.uniforms), tone), 1.0f);
    }
};

}  // namespace rasterlab::lab6

#pragma once
// Lab 7 part 2's renderer glue (read it; you do not edit it): a Shader for Lab 4's
// SampleRenderer that applies the part-2 textures per pixel, on top of Lab 6's
// Blinn-Phong:
//   normal   the interpolated vertex normal, then ONE of
//              normal map   tbn_frame (T22) of the interpolated normal and tangent,
//                           normal_from_map (T23) of the bilinear texel, glTF scale
//              bump map     height_derivatives (T24a) at the pixel's uv, the
//                           triangle's ∂p/∂u, ∂p/∂v (T20, world space), bump_normal (T24b)
//   colour   base texture (bilinear) × k_d, or a marble solid texture (T29) of the
//            OBJECT-space point (the draw's local position), or k_d
//   ambient  k_a · I_a · AO, AO from a baked texture (bilinear, T33) or computed
//            per pixel (T32) when `ao_per_pixel` is set; AO = 1 otherwise
//   mirror   a perfect mirror: the environment (envmap.hpp) along reflect_incident
//            (T19) of the view ray; no lighting
// Everything is interpolated perspective-correctly with lab4::interpolation_weights.
// Only what a draw uses is read: spans it does not need may be empty.
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "04_antialiasing/sample_draw.hpp"
#include "06_shading/shading.hpp"
#include "07_textures/ao.hpp"
#include "07_textures/bump.hpp"
#include "07_textures/envmap.hpp"
#include "07_textures/perlin.hpp"

namespace rasterlab::lab7 {

struct SurfaceDraw {
    std::span<const std::uint32_t> indices;
    std::span<const glm::vec3> local_positions;  // the draw call's positions (marble is evaluated here)
    std::span<const glm::vec3> world_positions;  // per vertex
    std::span<const glm::vec3> world_normals;    // per vertex, unit
    std::span<const glm::vec2> uvs;              // when a texture needs them
    std::span<const glm::vec4> world_tangents;   // normal map only (vertex_tangents or glTF TANGENT, xyz in world)
    const ImageF* base_color = nullptr;          // linear RGBA
    const ImageF* normal_map = nullptr;          // linear RGB (not sRGB)
    float normal_scale = 1.0f;                   // glTF normalTexture.scale
    const ImageF* bump_map = nullptr;            // height in channel 0
    float bump_scale = 0.0f;                     // k of T24b (world units per height unit)
    const ImageF* ao_map = nullptr;              // baked AO in channel 0
    const Permutation* marble = nullptr;         // marble solid texture with this permutation
    double marble_frequency = 1.0;               // scales the object-space point before marble()
    int marble_octaves = 5;                      // fBm octaves of the marble's turbulence
    bool mirror = false;
    WrapMode wrap{};
    lab6::BlinnPhongMaterial material;
};

struct SurfaceShader {
    static constexpr bool uses_vertices = true;
    std::span<const SurfaceDraw> draws;
    glm::vec3 eye{0.0f};
    std::vector<lab6::PunctualLight> lights;
    lab6::Color ambient{0.0f};
    const EnvironmentMap* env = nullptr;  // for mirrors (black when null)
    // Per-pixel AO at render time (the reference of the AO study): (world p, unit n) → AO.
    std::function<double(const glm::dvec3&, const glm::dvec3&)> ao_per_pixel;
    lab6::ToneMap tone = lab6::ToneMap::clamp;

    glm::vec4 shade(const lab4::FragmentIn& f) const {
        const SurfaceDraw& d = draws[f.draw];
        const std::size_t base = static_cast<std::size_t>(f.primitive) * 3;
        const std::array<std::uint32_t, 3> id{d.indices[base], d.indices[base + 1], d.indices[base + 2]};
        const glm::dvec3 w = lab4::interpolation_weights(*f.vertices, f.position);
        const auto lerp3 = [&](std::span<const glm::vec3> a) {
            return glm::vec3(w.x * glm::dvec3(a[id[0]]) + w.y * glm::dvec3(a[id[1]]) + w.z * glm::dvec3(a[id[2]]));
        };
        const glm::vec3 P = lerp3(d.world_positions);
        glm::vec3 N = lab6::safe_normalize(lerp3(d.world_normals));
        glm::dvec2 uv(0.0);
        if (!d.uvs.empty())
            uv = w.x * glm::dvec2(d.uvs[id[0]]) + w.y * glm::dvec2(d.uvs[id[1]]) + w.z * glm::dvec2(d.uvs[id[2]]);
        if (d.normal_map && !d.world_tangents.empty()) {
            const glm::vec4 t = glm::vec4(w.x * glm::dvec4(d.world_tangents[id[0]]) +
                                          w.y * glm::dvec4(d.world_tangents[id[1]]) +
                                          w.z * glm::dvec4(d.world_tangents[id[2]]));
            const Frame fr = tbn_frame(N, glm::vec4(glm::vec3(t), d.world_tangents[id[0]].w));
            N = normal_from_map(fr, glm::vec3(sample_bilinear(*d.normal_map, uv, d.wrap)), d.normal_scale);
        } else if (d.bump_map) {
            const UvTangents g = tangent_from_uv(d.world_positions[id[0]], d.world_positions[id[1]],
                                                 d.world_positions[id[2]], d.uvs[id[0]], d.uvs[id[1]], d.uvs[id[2]]);
            if (g.ok) N = bump_normal(N, g.dpdu, g.dpdv, height_derivatives(*d.bump_map, uv, d.wrap), d.bump_scale);
        }
        if (d.mirror) {
            if (!env) return glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
            const glm::dvec3 r = reflect_incident(glm::dvec3(P) - glm::dvec3(eye), glm::dvec3(N));
            return glm::vec4(lab6::to_display(lab6::Color(env->sample(r)), tone), 1.0f);
        }
        lab6::BlinnPhongMaterial m = d.material;
        if (d.base_color) {
            const glm::vec3 c(sample_bilinear(*d.base_color, uv, d.wrap));
            m.k_d *= c;
            m.k_a *= c;
        } else if (d.marble) {
            const glm::vec3 c = marble(d.marble_frequency * glm::dvec3(lerp3(d.local_positions)), *d.marble, 4.0, 6.0,
                                       d.marble_octaves);
            m.k_d *= c;
            m.k_a *= c;
        }
        double ao = 1.0;
        if (ao_per_pixel) ao = ao_per_pixel(glm::dvec3(P), glm::dvec3(N));
        else if (d.ao_map) ao = sample_bilinear(*d.ao_map, uv, WrapMode{Wrap::clamp_to_edge, Wrap::clamp_to_edge})[0];
        const lab6::Color c = lab6::blinn_phong({P, N}, eye, m, lights, ambient * static_cast<float>(ao));
        return glm::vec4(lab6::to_display(c, tone), 1.0f);
    }
};

// The world-space view ray through pixel centre (x + ½, y + ½) of a w × h image
// (y up) for a view-projection matrix vp = projection · view: the background
// lookup direction of an environment map.
inline glm::dvec3 view_ray(const glm::dmat4& vp, int x, int y, int w, int h) {
    const glm::dmat4 inv = glm::inverse(vp);
    const double nx = 2.0 * (x + 0.5) / w - 1.0, ny = 2.0 * (y + 0.5) / h - 1.0;
    // Lab 2's m_clip maps the near plane to z_ndc = +1 and the far plane to −1
    // (Lab 5: window depth (1 − z_ndc)/2), so the ray runs from z_ndc = +1 to −1.
    const glm::dvec4 nearp = inv * glm::dvec4(nx, ny, 1.0, 1.0), farp = inv * glm::dvec4(nx, ny, -1.0, 1.0);
    return glm::normalize(glm::dvec3(farp) / farp.w - glm::dvec3(nearp) / nearp.w);
}

}  // namespace rasterlab::lab7

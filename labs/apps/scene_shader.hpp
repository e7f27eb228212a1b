#pragma once
// rasterlab_render's Fragment Processing for scenes with a texture, a normal
// map or a mirror drawn: SceneDraw (one per draw) and SceneShader, a Shader of
// Lab 4's SampleRenderer. Built by scene_shading.hpp (which explains the
// textured-and-lit material blend). Not a lab file: it only calls the labs.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "04_antialiasing/sample_draw.hpp"
#include "06_shading/shade_draw.hpp"
#include "07_textures/bump.hpp"
#include "07_textures/envmap.hpp"
#include "07_textures/filters.hpp"
#include "07_textures/texture_shader.hpp"
#include "08_shadows/shadow_shader.hpp"
#include "apps/work_counters.hpp"
#include "rasterlab/image.hpp"

namespace rasterlab::apps {

// One draw for SceneShader (index = the DrawCall's index).
struct SceneDraw {
    lab6::LitDraw lit;              // Lab 6: vertex outputs + uniforms (material of base = factor), or unlit
    lab6::LitDraw lit0;             // textured + Gouraud only: the vertex colours of base colour 0
    lab6::BlinnPhongMaterial m0;    // textured + lit: the material of base colour 0
    lab7::TexturedDraw tex;         // Lab 7: uvs, texture (nullptr: none), factor
    bool derivatives = false;       // the texture's filter needs d(uv)/dx, d(uv)/dy
    // Normal mapping (Lab 7 part 2, bump.hpp), lit Phong draws with a normalTexture only.
    const ImageF* normal_map = nullptr;  // linear RGBA (code / 255), sampled bilinear
    lab7::WrapMode normal_wrap{};
    float normal_scale = 1.0f;
    std::span<const glm::vec2> normal_uvs;  // TEXCOORD_0
    std::vector<glm::vec4> tangents;        // per vertex, world space, w = handedness
    bool mirror = false;                    // reflects the environment (is_mirror, --env, phong/flat)
    glm::vec3 emissive{0.0f};
};

// Lab 6's fragment input for fragment f of a lit draw (perspective-correct
// weights; counter-clockwise on screen = front, as Lab 3 decides it).
inline lab6::FragmentIn lab6_fragment(const lab6::LitDraw& d, const lab4::FragmentIn& f) {
    lab6::FragmentIn in;
    const std::size_t t = 3 * static_cast<std::size_t>(f.primitive);
    for (int k = 0; k < 3; ++k) in.v[k] = &d.vertices[d.indices[t + static_cast<std::size_t>(k)]];
    const lab4::TriangleVertices& tv = *f.vertices;
    in.bary = glm::vec3(lab4::interpolation_weights(tv, f.position));
    const double area =
        (tv.v[1].x - tv.v[0].x) * (tv.v[2].y - tv.v[0].y) - (tv.v[1].y - tv.v[0].y) * (tv.v[2].x - tv.v[0].x);
    in.front_facing = area >= 0.0;
    return in;
}

// Fragment Processing with textures: base colour = factor × texel (Lab 7),
// lit by Lab 6 (see the header comment), unlit draws get the base colour.
struct SceneShader {
    static constexpr bool uses_vertices = true;
    const std::vector<SceneDraw>* draws = nullptr;
    lab6::ShadingFrequency frequency = lab6::ShadingFrequency::phong;
    lab6::ToneMap tone = lab6::ToneMap::clamp;
    TileCounters* counters = nullptr;  // optional: counts the work where it happens
    const lab8::ShadowSet* shadows = nullptr;  // optional: Lab 8's shadows (phong and flat only)
    const lab7::EnvironmentMap* env = nullptr;  // --env: what mirror draws reflect

    glm::vec4 shade(const lab4::FragmentIn& f) const {
        const SceneDraw& d = (*draws)[f.draw];
        glm::vec3 t(1.0f);
        if (d.tex.texture) {
            if (counters) counters->add(Work::uv_interpolated, f.x, f.y);
            const std::size_t b = 3 * static_cast<std::size_t>(f.primitive);
            const std::span<const std::uint32_t> idx = f.call->indices;
            const std::array<glm::dvec2, 3> uv{glm::dvec2(d.tex.uvs[idx[b]]), glm::dvec2(d.tex.uvs[idx[b + 1]]),
                                               glm::dvec2(d.tex.uvs[idx[b + 2]])};
            const lab7::UvSample s =
                lab7::uv_at(*f.vertices, uv, f.position, lab7::Interpolation::perspective, d.derivatives);
            t = glm::vec3(d.tex.texture->sample(s.uv, s.d));
        }
        if (!d.lit.lit) {
            if (counters) counters->add(Work::fragment_unlit, f.x, f.y);
            return glm::vec4(glm::vec3(d.tex.factor) * t, 1.0f);
        }
        if (counters) counters->add(Work::fragment_lit, f.x, f.y);
        const lab6::FragmentIn in = lab6_fragment(d.lit, f);
        const lab6::Uniforms& u = d.lit.uniforms;
        if (!d.tex.texture && !d.normal_map && !d.mirror)
            return glm::vec4(lab6::to_display(shadows ? lab8::shadowed_fragment(in, u, *shadows) : lab6::fragment_shader(in, u), tone),
                             1.0f);
        lab6::Color L(0.0f);
        if (frequency == lab6::ShadingFrequency::gouraud) {  // (never normal-mapped: build_scene_shading)
            const lab6::FragmentIn in0 = lab6_fragment(d.lit0, f);
            const lab6::Color L0 = lab6::fragment_shader(in0, d.lit0.uniforms), L1 = lab6::fragment_shader(in, u);
            L = L0 + t * (L1 - L0);
        } else {
            const lab6::BlinnPhongMaterial& m1 = u.material;
            lab6::BlinnPhongMaterial m = m1;
            if (d.tex.texture) {
                m.k_a = d.m0.k_a + t * (m1.k_a - d.m0.k_a);
                m.k_d = d.m0.k_d + t * (m1.k_d - d.m0.k_d);
                m.k_s = d.m0.k_s + t * (m1.k_s - d.m0.k_s);
            }
            lab6::Surface s = lab8::fragment_surface(in, frequency, u.double_sided);
            if (d.normal_map) {  // Phong only: the interpolated TBN frame, then the map's normal
                const std::size_t b = 3 * static_cast<std::size_t>(f.primitive);
                const std::span<const std::uint32_t> idx = f.call->indices;
                glm::dvec2 uv(0.0);
                glm::vec3 T(0.0f);
                for (int k = 0; k < 3; ++k) {
                    const std::uint32_t v = idx[b + static_cast<std::size_t>(k)];
                    uv += static_cast<double>(in.bary[k]) * glm::dvec2(d.normal_uvs[v]);
                    T += in.bary[k] * glm::vec3(d.tangents[v]);
                }
                if (counters && !d.tex.texture) counters->add(Work::uv_interpolated, f.x, f.y);
                if (counters) counters->add(Work::normal_mapped, f.x, f.y);
                const lab7::Frame fr = lab7::tbn_frame(s.normal, glm::vec4(T, d.tangents[idx[b]].w));
                s.normal = lab7::normal_from_map(fr, glm::vec3(lab7::sample_bilinear(*d.normal_map, uv, d.normal_wrap)),
                                                 d.normal_scale);
            }
            if (d.mirror && env) {  // a perfect mirror: the environment along the reflected view ray
                if (counters) counters->add(Work::reflection, f.x, f.y);
                const glm::dvec3 r = lab7::reflect_incident(glm::dvec3(s.position) - glm::dvec3(u.eye), glm::dvec3(s.normal));
                const lab6::Color base = glm::vec3(d.tex.factor) * t;
                return glm::vec4(lab6::to_display(d.emissive + base * lab6::Color(env->sample(r)), tone), 1.0f);
            }
            L = shadows ? lab8::shadowed_blinn_phong(s, u.eye, m, u.lights, u.ambient, *shadows)
                        : lab6::blinn_phong(s, u.eye, m, u.lights, u.ambient);
        }
        return glm::vec4(lab6::to_display(L, tone), 1.0f);
    }
};

}  // namespace rasterlab::apps

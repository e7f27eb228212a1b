#pragma once
// rasterlab_render's glue from a Scene to the shaders of Lab 6 (Blinn-Phong)
// and Lab 7 (textures). Not a lab file: it only calls the labs' functions.
//
//   build_scene_shading()  once per scene, as the named steps of detail::
//                          below: lights from the node tree
//                          (lab6::make_light), normals repaired
//                          (lab6::repair_normals) for lit primitives only,
//                          one lab6::LitDraw per draw (Vertex Processing),
//                          textures decoded (lab7::texture_from_srgb8) and
//                          prepared for their filter (lab7::FilteredTexture)
//                          only when a drawn material samples them; and the
//                          plan items (what is interpolated, built, left out).
//   SceneShader            (scene_shader.hpp) Fragment Processing for scenes with a texture
//                          drawn: Lab 7 samples the base-colour texture, Lab 6
//                          lights it. Scenes without one use Lab 6's
//                          BlinnPhongShader, all-unlit untextured scenes Lab 4's
//                          FlatShader (rasterlab_render picks).
//
// Textured AND lit: glTF's base colour is factor × texel, and Lab 6 maps the
// base colour to Blinn-Phong coefficients (material_from_gltf; the renderer's
// render_material below adjusts metals and stays affine). That mapping
// is affine in the base colour per channel (k_d = base·(1−m), k_a = k_d,
// k_s = 0.04·(1−m) + base·m), so with m0 = the material of base 0 and m1 =
// the material of base = factor, the material of base = factor × t is exactly
//     m(t) = m0 + t ⊙ (m1 − m0)          (per channel; p and emissive unchanged)
// and, as L is affine in (k_a, k_d, k_s), Gouraud's vertex colours combine the
// same way: L(t) = L0 + t ⊙ (L1 − L0). No lab formula is repeated here.
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>
#include <glm/gtc/matrix_access.hpp>

#include "02_viewing/viewing.hpp"
#include "03_rasterization/scene_draws.hpp"
#include "04_antialiasing/sample_draw.hpp"
#include "06_shading/shade_draw.hpp"
#include "07_textures/bump.hpp"
#include "07_textures/envmap.hpp"
#include "07_textures/filters.hpp"
#include "07_textures/texture_shader.hpp"
#include "08_shadows/shadow_shader.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/engine/render_plan.hpp"
#include "rasterlab/scene.hpp"
#include "apps/lab_probes.hpp"
#include "apps/scene_shader.hpp"
#include "apps/work_counters.hpp"
#include "rasterlab/engine/counters.hpp"

namespace rasterlab::apps {

// --shading: unlit = base colour (× texture) without lighting; the others are
// Lab 6's shading frequencies.
enum class Lighting { unlit, flat, gouraud, phong };

// rasterlab_view's textures kept between frames: a texture prepared for a filter
// is the same FilteredTexture (bit for bit) in every frame of one scene, so the
// view decodes it and builds its mip chain (ripmap, table) once. Keep it with
// its Scene; rasterlab_render has none.
struct TextureCache {
    std::map<std::pair<int, const lab7::FilterMethod*>, std::shared_ptr<lab7::FilteredTexture>> textures;
    std::map<int, std::shared_ptr<ImageF>> normal_maps;
};

struct ShadingOptions {
    Lighting lighting = Lighting::phong;
    lab6::ToneMap tone = lab6::ToneMap::clamp;
    const lab7::FilterMethod* filter = nullptr;  // --filter; nullptr: from each texture's glTF sampler
    bool environment = false;  // --env given: mirror materials reflect it
    // rasterlab_view's fallback when a lab function threw NotImplemented in the
    // middle of a frame (its probe passed): non-empty = draw as if that lab were
    // unfinished, with this reason ("lab 7: mip_level is not implemented").
    std::string lab6_unavailable, lab7_unavailable, bump_unavailable;
    TextureCache* cache = nullptr;  // rasterlab_view: textures prepared in an earlier frame
};

// A glTF material that is a perfect mirror (with --env): a smooth metal,
// metallic >= 0.99 and roughness <= 0.01. It reflects the environment along
// Lab 7's reflect_incident, tinted by its base colour (a metal's reflectance,
// glTF's F0 = base colour): L = base ⊙ env(r) (+ emissive); no Blinn-Phong.
inline bool is_mirror(const Material& m) { return !m.unlit && m.metallic >= 0.99f && m.roughness <= 0.01f; }

// The renderer's glTF material: Lab 6's material_from_gltf (the notes'
// Blinn-Phong terms, which Lab 6's own tasks and tests keep), with one change for
// metals. A metal's only term there is its specular lobe (k_d = 0): at roughness
// 1 the lobe has p = 0 and is the same on every face turned to the light, at
// roughness 0 it has p = 10^4 and lights a few pixels, so a metal draws as a
// cut-out of one shade (glTF's default material, metallic 1 and roughness 1,
// which many exporters leave, is one). A glTF viewer shows the form of a metal
// through what it reflects (an environment, a broad microfacet lobe weighted by
// n.l); Blinn-Phong has no such term, so the renderer moves a share w of the
// metal's reflectance from the lobe into the diffuse term:
//     w = metallic * (1/4 + 3/4 alpha),  alpha = roughness^2 (glTF's alpha),
//     k_d += base * w,  k_s -= base * w,  k_a = k_d,  p unchanged:
// all of it for a fully rough metal (a lobe as broad as Lambert's), a quarter
// for a mirror (a stand-in for the environment it would reflect). The mapping
// stays affine in the base colour (the textured blend below relies on it), and a
// dielectric (metallic 0, w = 0) gets exactly Lab 6's material, bit for bit.
inline lab6::BlinnPhongMaterial render_material(const Material& m) {
    lab6::BlinnPhongMaterial b = lab6::material_from_gltf(m);
    const float metallic = std::min(1.0f, std::max(0.0f, m.metallic));
    const float rough = std::min(1.0f, std::max(0.0f, m.roughness));
    const float w = metallic * (0.25f + 0.75f * rough * rough);
    if (!(w > 0.0f)) return b;
    const glm::vec3 share = glm::vec3(m.base_color_factor) * w;
    b.k_d += share;
    b.k_s = glm::max(b.k_s - share, glm::vec3(0.0f));
    b.k_a = b.k_d;
    return b;
}

// What the renderer uses when a scene places no light: a headlight (a
// directional light travelling along the camera's gaze) of kHeadlightLux, and
// always an ambient light I_a = kAmbient (glTF has none; the notes' ambient term
// "fills in black shadows").
inline constexpr float kHeadlightLux = 1.0f;
inline constexpr float kAmbient = 0.1f;

// The filter a glTF sampler asks for (its min filter; the mag filter is the
// chosen filter's own magnification): LINEAR_MIPMAP_LINEAR, NEAREST_MIPMAP_LINEAR
// or unset → trilinear; *_MIPMAP_NEAREST → mip-nearest; LINEAR → bilinear;
// NEAREST → nearest.
inline const lab7::FilterMethod& filter_of_sampler(const Sampler& s) {
    switch (s.min) {
        case Filter::nearest: return lab7::find_filter("nearest");
        case Filter::linear: return lab7::find_filter("bilinear");
        case Filter::nearest_mipmap_nearest:
        case Filter::linear_mipmap_nearest: return lab7::find_filter("mip-nearest");
        default: return lab7::find_filter("trilinear");
    }
}

// Where the viewer is (for v in Blinn-Phong) and where it looks (the headlight).
struct CameraPose {
    glm::vec3 eye{0.0f};
    glm::vec3 gaze{0.0f, 0.0f, -1.0f};
};

// Everything the shaders need for one scene. Keep the Scene alive (spans).
struct SceneShading {
    std::vector<SceneDraw> draws;            // one per DrawCall, when a texture is drawn (SceneShader)
    std::vector<lab6::LitDraw> lit;          // one per DrawCall otherwise (lab6::BlinnPhongShader)
    std::vector<std::shared_ptr<lab7::FilteredTexture>> textures;  // per Scene::textures; null = not drawn
    std::vector<std::shared_ptr<ImageF>> normal_maps;  // per Scene::textures, decoded linear; null = not a used normal map
    std::vector<lab6::PunctualLight> lights;
    bool headlight = false;                  // lights = the default headlight (the scene places none)
    // Every draw of the view, before culling, in its order: what the shadow
    // pass needs (casters: all; receivers: the visible lit ones).
    struct Instance {
        std::span<const glm::vec3> positions;
        std::span<const std::uint32_t> indices;
        glm::mat4 world{1.0f};
        bool visible = true, lit = false;
    };
    std::vector<Instance> instances;
    bool any_lit = false, any_textured = false, any_double_sided = false;
    ShadingPlan plan;                        // for make_render_plan (RenderOptions::shading)
    // Work done while building, counted where it happens (see add_counts).
    struct Built {
        long long draws_culled = 0, vertices_processed = 0, normals_computed = 0, textures_decoded = 0,
                  mip_chains = 0, ripmaps = 0, sats = 0, normal_maps_decoded = 0, tangents_computed = 0,
                  tangents_from_file = 0, reused = 0;
    } built;
    void add_counts(RunReport& report) const {
        report.add_count(counters::draws_culled, built.draws_culled);
        report.add_count(counters::vertices_lit, built.vertices_processed);
        report.add_count(counters::normals_computed, built.normals_computed);
        report.add_count(counters::textures_decoded, built.textures_decoded);
        report.add_count(counters::mipmaps_built, built.mip_chains);
        report.add_count(counters::ripmaps_built, built.ripmaps);
        report.add_count(counters::summed_area_tables_built, built.sats);
        report.add_count(counters::normal_maps_decoded, built.normal_maps_decoded);
        report.add_count(counters::tangents_computed, built.tangents_computed);
        report.add_count(counters::tangents_from_file, built.tangents_from_file);
        report.add_count(counters::textures_reused, built.reused);
    }
};

namespace detail {

struct Placed {
    int index;  // mesh, camera or light
    glm::mat4 world;
};

// The node tree as lab3::flatten_scene walks it (same order: draws match).
inline void walk(const Scene& s, int node, const glm::mat4& parent, std::vector<Placed>& meshes,
                 std::vector<Placed>& cameras, std::vector<Placed>& lights) {
    const Node& n = s.nodes[static_cast<std::size_t>(node)];
    const glm::mat4 world = parent * lab2::model_matrix(n);
    if (n.mesh >= 0) meshes.push_back({n.mesh, world});
    if (n.camera >= 0) cameras.push_back({n.camera, world});
    if (n.light >= 0) lights.push_back({n.light, world});
    for (int c : n.children) walk(s, c, world, meshes, cameras, lights);
}

inline std::string count_of(std::size_t n, const char* one, const char* many) {
    return fmt::format("{} {}", n, n == 1 ? one : many);
}

inline const char* wrap_name(Wrap w) {
    return w == Wrap::repeat ? "REPEAT" : w == Wrap::clamp_to_edge ? "CLAMP_TO_EDGE" : "MIRRORED_REPEAT";
}

inline std::string mib(std::size_t bytes) { return fmt::format("{:.2f} MiB", static_cast<double>(bytes) / 1048576.0); }

}  // namespace detail

// The eye and gaze of the camera lab3::flatten_scene chose: a file camera's
// node (glTF: it looks down −Z; camera −1 = the first placed one), or else (no
// file camera, or an explicit one: camera kExplicitCamera = −2) recovered from
// the projection: the eye is the point that perspective maps to x = y = w = 0.
inline CameraPose camera_pose(const std::vector<detail::Placed>& cams, int camera,
                              const std::vector<lab3::DrawCall>& draws, const glm::mat4& world0) {
    CameraPose pose;
    for (const detail::Placed& c : cams)
        if (camera == -1 || c.index == camera) {
            pose.eye = glm::vec3(c.world[3]);
            const glm::vec3 g = -glm::vec3(c.world[2]);
            pose.gaze = glm::length(g) > 0.0f ? glm::normalize(g) : glm::vec3(0, 0, -1);
            return pose;
        }
    if (draws.empty()) return pose;
    const glm::dmat4 M = draws[0].mvp * glm::inverse(glm::dmat4(world0));  // projection · view
    const glm::dvec4 r0 = glm::row(M, 0), r1 = glm::row(M, 1), r3 = glm::row(M, 3);
    const glm::dmat3 A = glm::transpose(glm::dmat3(glm::dvec3(r0), glm::dvec3(r1), glm::dvec3(r3)));
    const glm::dvec3 eye = glm::inverse(A) * -glm::dvec3(r0.w, r1.w, r3.w);
    glm::dvec4 centre = glm::inverse(M) * glm::dvec4(0, 0, 0, 1);
    centre /= centre.w;
    pose.eye = glm::vec3(eye);
    pose.gaze = glm::vec3(glm::normalize(glm::dvec3(centre) - eye));
    return pose;
}

namespace detail {

// The steps of build_scene_shading, in the order it runs them.

// The node tree, walked once: placed meshes (their primitives are the draws), cameras and lights.
struct NodeTree {
    std::vector<Placed> meshes, cameras, lights;
};

// Walks every root of the scene in lab3::flatten_scene's order (so the meshes match its draws).
inline NodeTree walk_tree(const Scene& scene) {
    NodeTree tree;
    for (int r : scene.roots) walk(scene, r, glm::mat4(1.0f), tree.meshes, tree.cameras, tree.lights);
    return tree;
}

// What every draw's shading reads: fixed for the scene once its lights are gathered.
struct ShadeContext {
    const Scene& scene;
    const lab3::SceneView& view;
    const ShadingOptions& opt;
    CameraPose pose;
    lab6::ShadingFrequency freq;
    bool lighting;  // Lab 6 lights the lit materials (not --shading unlit, Lab 6 finished)
};

// What the draws needed, counted while they are built: the numbers of the plan.
struct DrawTally {
    std::size_t drawn = 0, lit = 0, textured = 0, vertices = 0, mask = 0;
    std::size_t no_texture = 0, no_uv = 0, bad_image = 0, gouraud0 = 0;
    std::size_t nm = 0, nm_no_uv = 0, nm_frequency = 0, nm_unlit = 0, nm_bad = 0, nm_file_t = 0;
    std::size_t mirror = 0, mirror_gouraud = 0, mirror_no_env = 0;
    std::size_t unlit() const { return drawn - lit; }
};

// The labs probed while building: each probe runs once, when a draw first needs it.
struct LabProbes {
    std::vector<std::string> lab7_missing = std::vector<std::string>(lab7::filters().size());  // per filter; "-" ends a probed one
    std::set<std::string> no_lab7;  // why Lab 7 cannot sample a base-colour texture
    std::set<int> lab7_skipped;     // base-colour textures not decoded for that reason
    std::string bump_missing;       // non-empty: Lab 7 part 2 is not finished
    bool bump_probed = false;
};

// Lab 6's shading frequency for --shading (unlit: Phong, which nothing then uses).
inline lab6::ShadingFrequency frequency_of(Lighting l) {
    return l == Lighting::flat      ? lab6::ShadingFrequency::flat
           : l == Lighting::gouraud ? lab6::ShadingFrequency::gouraud
                                    : lab6::ShadingFrequency::phong;
}

// Whether Lab 6 lights the scene: not with --shading unlit, nor when Lab 6 is unfinished (the plan says so).
inline bool lab6_lights(const ShadingOptions& opt, lab6::ShadingFrequency freq, ShadingPlan& plan) {
    if (opt.lighting == Lighting::unlit) return false;
    const std::string missing = opt.lab6_unavailable.empty() ? missing_lab6(freq, opt.tone) : opt.lab6_unavailable;
    if (missing.empty()) return true;
    plan.left_out.emplace_back("lighting", fmt::format("{}: Lab 6 is not finished, every draw is unlit", missing));
    return false;
}

// When lit: every light a node places (lab6::make_light; a bad one throws) or else the headlight, into
// out.lights; the lights no node places go to the plan. Returns the plan's text for the lights.
inline std::string gather_lights(const Scene& scene, const std::vector<Placed>& placed, const CameraPose& pose,
                                 bool lighting, SceneShading& out) {
    if (!lighting) return {};
    std::vector<bool> light_used(scene.lights.size(), false);
    for (const Placed& l : placed) {
        out.lights.push_back(lab6::make_light(scene.lights[static_cast<std::size_t>(l.index)], l.world));
        light_used[static_cast<std::size_t>(l.index)] = true;
    }
    std::string light_text;
    if (!out.lights.empty()) {
        light_text = fmt::format("{} of the scene (KHR_lights_punctual) + ambient {}", count_of(out.lights.size(), "light", "lights"),
                                 kAmbient);
    } else {
        lab6::PunctualLight head;
        head.type = Light::Type::directional;
        head.direction = pose.gaze;
        head.intensity = kHeadlightLux;
        out.lights.push_back(head);
        out.headlight = true;
        light_text = fmt::format("default (the scene places no light): a headlight, directional {} lux along the "
                                 "camera's gaze ({:.3f}, {:.3f}, {:.3f}), + ambient {}",
                                 kHeadlightLux, pose.gaze.x, pose.gaze.y, pose.gaze.z, kAmbient);
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i)
        if (!light_used[i])
            out.plan.left_out.emplace_back(fmt::format("light {} '{}'", i, scene.lights[i].name), "no node of the scene places it");
    return light_text;
}

// A primitive's glTF material, or glTF's default (base 1, metallic 1, roughness 1) when it names none.
inline const Material& material_of(const Scene& scene, const Primitive& prim) {
    static const Material default_material;
    return prim.material >= 0 ? scene.materials[static_cast<std::size_t>(prim.material)] : default_material;
}

// Base-colour texture `index` prepared for filter m: this build's, the view's cache's, or decoded now
// (lab7::texture_from_srgb8) and prepared for m (lab7::FilteredTexture), counted in out.built.
inline const lab7::FilteredTexture& prepared_texture(const ShadeContext& c, int index, const lab7::FilterMethod& m,
                                                     SceneShading& out) {
    const Texture& tx = c.scene.textures[static_cast<std::size_t>(index)];
    auto& ft = out.textures[static_cast<std::size_t>(index)];
    if (!ft && c.opt.cache) {
        const auto it = c.opt.cache->textures.find({index, &m});
        if (it != c.opt.cache->textures.end()) ft = it->second, ++out.built.reused;
    }
    if (!ft) {
        ft = std::make_shared<lab7::FilteredTexture>(
            lab7::texture_from_srgb8(c.scene.images[static_cast<std::size_t>(tx.image)].pixels), m,
            lab7::WrapMode{tx.sampler.wrap_s, tx.sampler.wrap_t});
        ++out.built.textures_decoded;
        out.built.mip_chains += m.prepared == lab7::Prepared::mipmap;
        out.built.ripmaps += m.prepared == lab7::Prepared::ripmap;
        out.built.sats += m.prepared == lab7::Prepared::sat;
        if (c.opt.cache) c.opt.cache->textures[{index, &m}] = ft;
    }
    return *ft;
}

// A draw's base colour: factor x texture (Lab 7) when its material's texture can be sampled (uvs, an
// image, Lab 7 finished for its filter: probed once per filter), else the factor alone, tallied by why.
inline void sample_base_colour(const ShadeContext& c, const Material& mat, const Primitive& prim, SceneDraw& d,
                               SceneShading& out, DrawTally& n, LabProbes& probes) {
    if (mat.base_color_texture < 0) {
        ++n.no_texture;
        return;
    }
    if (prim.uvs.empty()) {
        ++n.no_uv;
        return;
    }
    const Texture& tx = c.scene.textures[static_cast<std::size_t>(mat.base_color_texture)];
    const lab7::FilterMethod& m = c.opt.filter ? *c.opt.filter : filter_of_sampler(tx.sampler);
    std::string& missing = probes.lab7_missing[static_cast<std::size_t>(&m - lab7::filters().data())];
    if (missing.empty())  // "-": probed
        missing = (c.opt.lab7_unavailable.empty() ? missing_lab7(m) : c.opt.lab7_unavailable) + "-";
    if (tx.image < 0) {
        ++n.bad_image;
        return;
    }
    if (missing != "-") {
        probes.no_lab7.insert(missing.substr(0, missing.size() - 1));
        probes.lab7_skipped.insert(mat.base_color_texture);
        return;
    }
    const lab7::FilteredTexture& ft = prepared_texture(c, mat.base_color_texture, m, out);
    d.tex.uvs = prim.uvs;
    d.tex.texture = &ft;
    d.derivatives = ft.method().uses_derivatives;
    ++n.textured;
}

// A lit primitive's normals, repaired by lab6::repair_normals once per mesh primitive (kept in `normals`), counted.
inline const std::vector<glm::vec3>& repaired_normals(const Primitive& prim, std::vector<glm::vec3>& normals,
                                                      SceneShading& out) {
    if (normals.empty()) {
        normals = lab6::repair_normals(prim.positions, prim.indices, prim.normals);
        out.built.normals_computed += static_cast<long long>(normals.size());
    }
    return normals;
}

// A lit draw's lab6::LitDraw (Vertex Processing, material of base = factor) and, when it is textured, the
// material of base 0 (m0) and, for Gouraud, that material's vertex colours (lit0): the blend of the header.
inline void light_draw(const ShadeContext& c, const Placed& inst, const Primitive& prim, const lab3::DrawCall& call,
                       const Material& mat, const std::vector<glm::vec3>& nrm, SceneDraw& d, SceneShading& out,
                       DrawTally& n) {
    lab6::Uniforms u;
    u.model = inst.world;
    u.mvp = glm::mat4(call.mvp);
    u.normal = lab6::normal_matrix(inst.world);
    u.eye = c.pose.eye;
    u.ambient = glm::vec3(kAmbient);
    u.lights = out.lights;
    u.material = render_material(mat);
    u.frequency = c.freq;
    u.double_sided = mat.double_sided;
    d.lit = lab6::vertex_stage(prim.positions, nrm, prim.indices, u);
    n.vertices += d.lit.vertices.size();
    out.built.vertices_processed += static_cast<long long>(d.lit.vertices.size());
    if (d.tex.texture) {
        Material black = mat;
        black.base_color_factor = glm::vec4(0.0f, 0.0f, 0.0f, mat.base_color_factor.a);
        d.m0 = render_material(black);
        if (c.freq == lab6::ShadingFrequency::gouraud) {
            u.material = d.m0;
            d.lit0 = lab6::vertex_stage(prim.positions, nrm, prim.indices, u);
            n.gouraud0 += d.lit0.vertices.size();
            out.built.vertices_processed += static_cast<long long>(d.lit0.vertices.size());
        }
    }
    ++n.lit;
}

// Whether a lit draw of a mirror material reflects the environment (with --env, not Gouraud); tallied when not.
inline void choose_reflection(const ShadeContext& c, const Material& mat, SceneDraw& d, DrawTally& n) {
    if (!is_mirror(mat)) return;
    if (!c.opt.environment) {
        ++n.mirror_no_env;
    } else if (c.freq == lab6::ShadingFrequency::gouraud) {
        ++n.mirror_gouraud;
    } else {
        d.mirror = true;
        d.emissive = mat.emissive;
        ++n.mirror;
    }
}

// Normal map `nt` as linear data (code / 255, RGBA32F): this build's, the view's cache's, or decoded now, counted.
inline const ImageF& normal_map_image(const ShadeContext& c, int nt, const Texture& ntx, SceneShading& out) {
    auto& img = out.normal_maps[static_cast<std::size_t>(nt)];
    if (!img && c.opt.cache && c.opt.cache->normal_maps.count(nt)) img = c.opt.cache->normal_maps[nt], ++out.built.reused;
    if (!img) {  // linear data, not colour: code / 255
        const Image8& src = c.scene.images[static_cast<std::size_t>(ntx.image)].pixels;
        img = std::make_shared<ImageF>(src.width(), src.height(), 4);
        const int ch = src.channels();
        for (int y = 0; y < src.height(); ++y)
            for (int x = 0; x < src.width(); ++x)
                for (int k = 0; k < 4; ++k)
                    img->at(x, y, k) = k < ch ? static_cast<float>(src.at(x, y, k)) / 255.0f : (k == 3 ? 1.0f : 0.0f);
        ++out.built.normal_maps_decoded;
        if (c.opt.cache) c.opt.cache->normal_maps[nt] = img;
    }
    return *img;
}

// A normal-mapped draw's world tangents: the file's TANGENT (by the model matrix, w kept, flipped by a mirroring
// matrix) when it has one per vertex, else lab7::vertex_tangents of world positions, unit world normals and uvs.
inline void draw_tangents(const Placed& inst, const Primitive& prim, SceneDraw& d, SceneShading& out, DrawTally& n) {
    const std::size_t nv = d.lit.vertices.size();
    if (prim.tangents.size() == nv) {
        const glm::mat3 m3(inst.world);
        const float flip = glm::determinant(m3) < 0.0f ? -1.0f : 1.0f;
        d.tangents.resize(nv);
        for (std::size_t v = 0; v < nv; ++v)
            d.tangents[v] = glm::vec4(m3 * glm::vec3(prim.tangents[v]), prim.tangents[v].w * flip);
        out.built.tangents_from_file += static_cast<long long>(nv);
        ++n.nm_file_t;
    } else {
        std::vector<glm::vec3> wp(nv), wn(nv);
        for (std::size_t v = 0; v < nv; ++v) wp[v] = d.lit.vertices[v].world, wn[v] = d.lit.vertices[v].normal;
        d.tangents = lab7::vertex_tangents(wp, wn, prim.uvs, prim.indices);
        out.built.tangents_computed += static_cast<long long>(nv);
    }
}

// A lit draw's normal map (glTF normalTexture): applied to Phong draws with uvs and a loaded image when Lab 7
// part 2 is finished (probed at the first normal-mapped lit draw), else tallied by why.
inline void apply_normal_map(const ShadeContext& c, const Placed& inst, const Primitive& prim, const Material& mat,
                             SceneDraw& d, SceneShading& out, DrawTally& n, LabProbes& probes) {
    if (mat.normal_texture < 0) return;
    const int nt = mat.normal_texture;
    const Texture* ntx = nt < static_cast<int>(c.scene.textures.size()) ? &c.scene.textures[static_cast<std::size_t>(nt)] : nullptr;
    if (!probes.bump_probed)
        probes.bump_missing = c.opt.bump_unavailable.empty() ? missing_bump() : c.opt.bump_unavailable, probes.bump_probed = true;
    if (prim.uvs.empty()) ++n.nm_no_uv;
    else if (c.freq != lab6::ShadingFrequency::phong) ++n.nm_frequency;
    else if (!ntx || ntx->image < 0) ++n.nm_bad;
    else if (probes.bump_missing.empty()) {
        d.normal_map = &normal_map_image(c, nt, *ntx, out);
        d.normal_wrap = lab7::WrapMode{ntx->sampler.wrap_s, ntx->sampler.wrap_t};
        d.normal_scale = mat.normal_scale;
        d.normal_uvs = prim.uvs;
        draw_tangents(inst, prim, d, out, n);
        ++n.nm;
    }
}

// One visible draw: its base colour (texture), then unlit (unlit material or no lighting) or lit (repaired
// normals, Vertex Processing, reflection, normal map, and out.instances.back() marked lit); tallied.
inline SceneDraw shade_draw(const ShadeContext& c, const Placed& inst, const Primitive& prim, const lab3::DrawCall& call,
                            std::vector<glm::vec3>& normals, SceneShading& out, DrawTally& n, LabProbes& probes) {
    const Material& mat = material_of(c.scene, prim);
    n.mask += mat.alpha_mode != AlphaMode::opaque;
    out.any_double_sided = out.any_double_sided || mat.double_sided;
    SceneDraw d;
    const glm::vec4 factor(glm::vec3(mat.base_color_factor), 1.0f);
    d.tex.factor = factor;
    sample_base_colour(c, mat, prim, d, out, n, probes);
    if (!c.lighting || mat.unlit) {  // unlit materials (and --shading unlit) get the base colour
        d.lit = lab6::unlit_draw(factor);
        n.nm_unlit += mat.normal_texture >= 0;
        return d;
    }
    light_draw(c, inst, prim, call, mat, repaired_normals(prim, normals, out), d, out, n);
    out.instances.back().lit = true;
    choose_reflection(c, mat, d, n);
    apply_normal_map(c, inst, prim, mat, d, out, n, probes);
    return d;
}

// Every draw of the view in flatten_scene's order: its Instance (shadow pass) and its SceneDraw, an empty
// placeholder when `visible` culls it. Throws an InputError when the draws do not match the node tree.
inline void shade_draws(const ShadeContext& c, const std::vector<Placed>& meshes, const std::vector<char>* visible,
                        SceneShading& out, DrawTally& n, LabProbes& probes) {
    std::vector<std::vector<std::vector<glm::vec3>>> normals(c.scene.meshes.size());  // repaired, per mesh primitive
    out.textures.resize(c.scene.textures.size());
    out.normal_maps.resize(c.scene.textures.size());
    std::size_t k = 0;
    for (const Placed& inst : meshes) {
        const Mesh& mesh = c.scene.meshes[static_cast<std::size_t>(inst.index)];
        normals[static_cast<std::size_t>(inst.index)].resize(mesh.primitives.size());
        for (std::size_t pi = 0; pi < mesh.primitives.size(); ++pi, ++k) {
            if (k >= c.view.draws.size()) throw InputError("rasterlab_render", "the scene's draws do not match its node tree");
            const Primitive& prim = mesh.primitives[pi];
            out.instances.push_back({prim.positions, prim.indices, inst.world, !visible || (*visible)[k] != 0, false});
            if (visible && !(*visible)[k]) {  // culled: a placeholder, removed by drop_culled
                out.draws.emplace_back();
                ++out.built.draws_culled;
                continue;
            }
            ++n.drawn;
            out.draws.push_back(shade_draw(c, inst, prim, c.view.draws[k],
                                           normals[static_cast<std::size_t>(inst.index)][pi], out, n, probes));
        }
    }
    if (k != c.view.draws.size()) throw InputError("rasterlab_render", "the scene's draws do not match its node tree");
}

// Removes the culled draws' placeholders (the caller drops the same draws from its own).
inline void drop_culled(std::vector<SceneDraw>& draws, const std::vector<char>* visible) {
    if (!visible) return;
    std::size_t j = 0;
    for (std::size_t i = 0; i < draws.size(); ++i)
        if ((*visible)[i]) {
            if (i != j) draws[j] = std::move(draws[i]);  // never a self-move
            ++j;
        }
    draws.resize(j);
}

// The Fragment Processing: SceneShader when a draw has a texture, normal map or mirror, else
// lab6::BlinnPhongShader, which gets the LitDraws (out.lit; out.draws left empty).
inline void choose_shader(SceneShading& out, const DrawTally& n) {
    out.any_lit = n.lit > 0;
    out.any_textured = n.textured > 0 || n.nm > 0 || n.mirror > 0;  // SceneShader draws textures, normal maps, mirrors
    if (!out.any_textured) {
        for (SceneDraw& d : out.draws) out.lit.push_back(std::move(d.lit));
        out.draws.clear();
    }
}

// The plan's name of a shading frequency.
inline const char* frequency_name(lab6::ShadingFrequency f) {
    static const char* const kFreq[] = {"flat", "Gouraud", "Phong"};
    return kFreq[static_cast<int>(f)];
}

// Why no draw is lit when Lab 6 does not run: --shading unlit, or Lab 6 is not finished.
inline std::string why_unlit(const ShadeContext& c) {
    return c.opt.lighting == Lighting::unlit ? "--shading unlit" : "Lab 6 is not finished";
}

// The plan's main pass (what is lit and textured, the eye, lights and tone map), the lights left out
// when nothing is lit, and the culled draws.
inline void plan_main_pass(const ShadeContext& c, const DrawTally& n, const std::string& light_text, SceneShading& out) {
    ShadingPlan& plan = out.plan;
    if (n.lit > 0) {
        plan.main = fmt::format("Blinn-Phong (Lab 6, {} shading) for {} of {}", frequency_name(c.freq), n.lit,
                                count_of(n.drawn, "draw", "draws"));
        if (n.unlit() > 0) plan.main += fmt::format(", base colour unlit for {}", n.unlit());
    } else {
        plan.main = fmt::format("base colour unlit for {}", count_of(n.drawn, "draw", "draws"));
    }
    if (n.textured > 0) plan.main += fmt::format("; base colour x texture (Lab 7) for {}", count_of(n.textured, "draw", "draws"));
    if (n.lit > 0)
        plan.main += fmt::format("; eye ({:.4g}, {:.4g}, {:.4g}); lights: {}; HDR to display: {} (Lab 6 to_display)",
                                 c.pose.eye.x, c.pose.eye.y, c.pose.eye.z, light_text,
                                 c.opt.tone == lab6::ToneMap::clamp ? "clamp" : "reinhard");
    if (n.lit == 0 && n.drawn > 0)
        plan.left_out.emplace_back("lights", c.lighting ? "every drawn material is unlit (KHR_materials_unlit)" : why_unlit(c));
    // (The shadow passes are planned by scene_shadows.hpp.)
    if (out.built.draws_culled > 0)
        plan.left_out.emplace_back(count_of(static_cast<std::size_t>(out.built.draws_culled), "draw", "draws"),
                                   "outside the view frustum (bounding box test): culled before Vertex Processing, "
                                   "texture decoding and triangle setup");
}

// Lighting's attributes (only what the frequency reads) and the Vertex Processing outputs; the normals left out.
inline void plan_lighting(const ShadeContext& c, const DrawTally& n, ShadingPlan& plan) {
    if (n.lit > 0) {
        if (c.freq == lab6::ShadingFrequency::phong)
            plan.attributes.push_back(fmt::format("world position + normal (Phong), perspective-correct, for {}",
                                                  count_of(n.lit, "draw", "draws")));
        else if (c.freq == lab6::ShadingFrequency::gouraud)
            plan.attributes.push_back(fmt::format("vertex colour (Gouraud), perspective-correct, for {}",
                                                  count_of(n.lit, "draw", "draws")));
        plan.buffers.push_back(fmt::format("Vertex Processing outputs: {} vertices x {} B", n.vertices + n.gouraud0,
                                           sizeof(lab6::VertexOut)));
    }
    if (c.freq == lab6::ShadingFrequency::flat && n.lit > 0)
        plan.left_out.emplace_back("normals", "not interpolated: flat shading uses one face normal per triangle");
    else if (c.freq == lab6::ShadingFrequency::gouraud && n.lit > 0)
        plan.left_out.emplace_back("normals", "not interpolated: Gouraud interpolates the vertex colours");
    if (n.unlit() > 0)
        plan.left_out.emplace_back(fmt::format("normals for {}", count_of(n.unlit(), "draw", "draws")),
                                   c.lighting ? "unlit material (KHR_materials_unlit): not lit, no normals"
                                              : why_unlit(c) + ": not lit, no normals");
}

// One prepared base-colour texture's buffer (mip chain, ripmap, summed-area table or level 0) and what its
// filter leaves out.
inline void plan_texture(std::size_t t, const lab7::FilteredTexture& ft, bool filter_given, ShadingPlan& plan) {
    const std::string name = fmt::format("texture {}", t);
    const lab7::FilterMethod& m = ft.method();
    const ImageF& l0 = ft.level0();
    const std::string how = fmt::format("{}x{} RGBA32F sRGB-decoded, filter {}{}, wrap {}/{}", l0.width(), l0.height(),
                                        m.name, filter_given ? " (--filter)" : " (from the glTF sampler)",
                                        wrap_name(ft.wrap().s), wrap_name(ft.wrap().t));
    switch (m.prepared) {
        case lab7::Prepared::mipmap:
            plan.buffers.push_back(fmt::format("mip chain of {} ({} levels, {}): {} B ({})", name, ft.chain().count(), how,
                                               ft.bytes(), mib(ft.bytes())));
            break;
        case lab7::Prepared::ripmap:
            plan.buffers.push_back(fmt::format("ripmap of {} ({}x{} levels, {}): {} B ({})", name, ft.ripmap().nx,
                                               ft.ripmap().ny, how, ft.bytes(), mib(ft.bytes())));
            break;
        case lab7::Prepared::sat:
            plan.buffers.push_back(fmt::format("summed-area table of {} (+ level 0, {}): {} B ({})", name, how,
                                               ft.bytes(), mib(ft.bytes())));
            break;
        case lab7::Prepared::none:
            plan.buffers.push_back(fmt::format("{} level 0 ({}): {} B ({})", name, how, ft.bytes(), mib(ft.bytes())));
            plan.left_out.emplace_back(fmt::format("mip chain of {}", name),
                                       fmt::format("filter {} samples level 0 only", m.name));
            break;
    }
    if (!m.uses_derivatives)
        plan.left_out.emplace_back(fmt::format("d(uv)/dx, d(uv)/dy for {}", name), fmt::format("filter {} does not use them", m.name));
}

// Base colour: the uv attribute, the draws without a texture and why, each texture's buffer (only those a
// draw samples) or why it is not decoded, Lab 7 unfinished, and the alpha modes drawn opaque.
inline void plan_base_colour(const ShadeContext& c, const DrawTally& n, const LabProbes& probes, SceneShading& out) {
    ShadingPlan& plan = out.plan;
    if (n.textured > 0)
        plan.attributes.push_back(fmt::format("uv (TEXCOORD_0), perspective-correct, for {}", count_of(n.textured, "draw", "draws")));
    if (n.no_texture > 0)
        plan.left_out.emplace_back(fmt::format("uv for {}", count_of(n.no_texture, "draw", "draws")), "no base-colour texture");
    if (n.no_uv > 0)
        plan.left_out.emplace_back(fmt::format("base-colour texture for {}", count_of(n.no_uv, "draw", "draws")),
                                   "the primitive has no TEXCOORD_0: base colour factor only");
    if (n.bad_image > 0)
        plan.left_out.emplace_back(fmt::format("base-colour texture for {}", count_of(n.bad_image, "draw", "draws")),
                                   "its image could not be loaded: base colour factor only");
    for (std::size_t t = 0; t < out.textures.size(); ++t) {
        if (out.textures[t]) plan_texture(t, *out.textures[t], c.opt.filter != nullptr, plan);
        else if (!probes.lab7_skipped.count(static_cast<int>(t)) && !out.normal_maps[t])
            plan.left_out.emplace_back(fmt::format("texture {}", t), "no drawn material samples it: not decoded");
    }
    for (const std::string& what : probes.no_lab7)
        plan.left_out.emplace_back("base-colour textures", fmt::format("{}: Lab 7 is not finished, base colour factor only", what));
    if (n.mask > 0)
        plan.left_out.emplace_back(fmt::format("alpha mode MASK/BLEND of {}", count_of(n.mask, "draw", "draws")),
                                   "drawn opaque (no alpha test or blending)");
}

// Normal maps (glTF normalTexture): the tangent (and uv) attributes and the decoded maps where they apply,
// and why not elsewhere.
inline void plan_normal_maps(const ShadeContext& c, const DrawTally& n, SceneShading& out) {
    ShadingPlan& plan = out.plan;
    if (n.nm > 0) {
        plan.attributes.push_back(fmt::format("tangent ({}), perspective-correct, for {} (normal-mapped)",
                                              n.nm_file_t == n.nm ? "TANGENT of the file"
                                              : n.nm_file_t == 0  ? "computed: Lab7 vertex_tangents"
                                                                  : "TANGENT of the file, or computed",
                                              count_of(n.nm, "draw", "draws")));
        if (n.textured == 0)
            plan.attributes.push_back(fmt::format("uv (TEXCOORD_0), perspective-correct, for {} (normal map only)",
                                                  count_of(n.nm, "draw", "draws")));
        for (std::size_t t = 0; t < out.normal_maps.size(); ++t)
            if (out.normal_maps[t])
                plan.buffers.push_back(fmt::format("normal map texture {}: {}x{} RGBA32F linear (code/255), bilinear, no mip "
                                                   "chain: {}",
                                                   t, out.normal_maps[t]->width(), out.normal_maps[t]->height(),
                                                   mib(out.normal_maps[t]->size() * sizeof(float))));
    }
    if (n.lit > n.nm)
        plan.left_out.emplace_back(fmt::format("tangents for {}", count_of(n.lit - n.nm, "lit draw", "lit draws")),
                                   "no normal map applied: not computed");
    if (n.nm_no_uv > 0)
        plan.left_out.emplace_back(fmt::format("normal map of {}", count_of(n.nm_no_uv, "draw", "draws")),
                                   "the primitive has no TEXCOORD_0: vertex normals");
    if (n.nm_frequency > 0)
        plan.left_out.emplace_back(fmt::format("normal map of {}", count_of(n.nm_frequency, "draw", "draws")),
                                   fmt::format("{} shading has no per-fragment normal (--shading phong applies it)",
                                               frequency_name(c.freq)));
    if (n.nm_unlit > 0)
        plan.left_out.emplace_back(fmt::format("normal map of {}", count_of(n.nm_unlit, "draw", "draws")),
                                   "not lit: no normals at all");
    if (n.nm_bad > 0)
        plan.left_out.emplace_back(fmt::format("normal map of {}", count_of(n.nm_bad, "draw", "draws")),
                                   "its image could not be loaded: vertex normals");
}

// Mirrors: the reflection pass of those that reflect --env, and why the others do not.
inline void plan_reflections(const DrawTally& n, ShadingPlan& plan) {
    if (n.mirror > 0)
        plan.passes.push_back(fmt::format("reflections: {} (metallic 1, roughness 0) reflect the environment map "
                                          "(Lab 7 reflect_incident), tinted by the base colour",
                                          count_of(n.mirror, "mirror draw", "mirror draws")));
    if (n.mirror_gouraud > 0)
        plan.left_out.emplace_back(fmt::format("reflections of {}", count_of(n.mirror_gouraud, "mirror draw", "mirror draws")),
                                   "Gouraud shading has no per-fragment normal: Blinn-Phong instead");
    if (n.mirror_no_env > 0)
        plan.left_out.emplace_back(fmt::format("reflections of {}", count_of(n.mirror_no_env, "mirror draw", "mirror draws")),
                                   "no --env to reflect: Blinn-Phong instead");
}

// Lab 7 part 2 unfinished (found at the first normal-mapped lit draw): every normal map is left out.
inline void plan_unfinished_bump(const LabProbes& probes, ShadingPlan& plan) {
    if (!probes.bump_missing.empty())
        plan.left_out.emplace_back("normal maps", probes.bump_missing + ": Lab 7 part 2 is not finished, vertex normals");
}

}  // namespace detail

// Builds the shading of every draw of `view` (lab3::flatten_scene of the same
// scene and camera option). Bad lights are InputErrors naming the light.
// `visible` (optional, one entry per draw of view, from visible_draws): a draw
// with 0 gets no work at all (no Vertex Processing, no texture decoded for it)
// and is removed from the result, so the caller removes it from its draws too.
inline SceneShading build_scene_shading(const Scene& scene, const lab3::SceneView& view, int camera,
                                        const ShadingOptions& opt, const std::vector<char>* visible = nullptr) {
    SceneShading out;
    out.plan.declared = true;
    // Lights from the node tree (or the headlight), seen from the camera's pose.
    const detail::NodeTree tree = detail::walk_tree(scene);
    const CameraPose pose =
        camera_pose(tree.cameras, camera, view.draws, tree.meshes.empty() ? glm::mat4(1.0f) : tree.meshes[0].world);
    const lab6::ShadingFrequency freq = detail::frequency_of(opt.lighting);
    const bool lighting = detail::lab6_lights(opt, freq, out.plan);
    const std::string light_text = detail::gather_lights(scene, tree.lights, pose, lighting, out);
    // Per draw: lit, unlit, mirror or textured; normals, Vertex Processing and textures only where used.
    const detail::ShadeContext context{scene, view, opt, pose, freq, lighting};
    detail::DrawTally tally;
    detail::LabProbes probes;
    detail::shade_draws(context, tree.meshes, visible, out, tally, probes);
    detail::drop_culled(out.draws, visible);
    detail::choose_shader(out, tally);
    // The plan: what runs, what is interpolated and built, what is left out and why.
    detail::plan_main_pass(context, tally, light_text, out);
    detail::plan_lighting(context, tally, out.plan);
    detail::plan_base_colour(context, tally, probes, out);
    detail::plan_normal_maps(context, tally, out);
    detail::plan_reflections(tally, out.plan);
    detail::plan_unfinished_bump(probes, out.plan);
    return out;
}

}  // namespace rasterlab::apps

#pragma once
// rasterlab_render's shadow passes (Lab 8's pass 1) and their plan. Not a lab file.
//
// Which lights get a shadow pass (the render plan's rule):
//   * only lights that cast shadows: every light the scene places
//     (KHR_lights_punctual has no "casts shadows" flag, so all do); the default
//     headlight does not (it shines along the gaze from behind the eye, so every
//     shadow it casts lies behind its caster as seen from the eye);
//   * only when a visible receiver is lit: a draw kept by the view-frustum
//     culling (draw_culling.hpp) with a lit material;
//   * only when the light's frustum contains such a receiver: the receiver's
//     bounding box through the light camera's clip matrix, by the same
//     conservative box test as the view culling (box_may_be_visible); a point
//     light's six faces are rendered when any face sees one;
//   * not in a flat scene (scene_depth_need says no depth buffer: one
//     triangle, or non-overlapping triangles in one plane): a ray from a light
//     meets that plane once, so nothing can shadow anything;
//   * not with --shadows none, not with --shading gouraud (it sums the lights
//     at the vertices, before a shadow is known) nor unlit, not while Lab 8
//     is unfinished (a student build: the plan says which function is missing).
// Casters are every draw of the scene, also those outside the view (they may
// shadow what is in it), drawn opaque with the main pass's cull mode. The
// light cameras are fitted (Lab 8's light_cameras) to the world bounds of all
// draws. Pass 1 is depth only: Lab 8's ShadowPass has no colour storage at all
// (its counter "shadow colour pixels allocated" measures that: 0).
#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "08_shadows/depth_pass.hpp"
#include "08_shadows/shadow_shader.hpp"
#include "apps/draw_culling.hpp"
#include "apps/scene_shading.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/engine/render_plan.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/engine/counters.hpp"

namespace rasterlab::apps {

// rasterlab_view's shadow maps kept between frames: a light's map depends on
// the light camera (the light and the casters' bounds), its size and the cull
// mode, not on the eye, so a face whose light camera, size and cull mode are
// those of an earlier frame is used again, bit for bit, instead of drawn. (A
// face that sees no visible receiver is never read: it may keep an old map.)
struct ShadowCache {
    struct Light {
        lab8::LightShadow shadow;
        std::vector<char> valid;       // per face: maps[c] was drawn for ...
        std::vector<CullMode> cull;    // ... this cull mode (and its camera and size)
    };
    std::vector<Light> lights;  // by SceneShading::lights index
};

// --shadows none|hard|pcfN, --shadow-res N.
struct ShadowOptions {
    bool enabled = true;       // default: hard shadows for the lights that cast them
    int pcf = 1;               // 1 = hard (single-tap compare, Lab8.T6); 3, 5, 7 = PCF k×k (T7)
    int resolution = 2048;     // shadow map side (the benchmark's variant d)
    lab8::ShadowBias bias{};   // constant 0.005 (window depth) and clamp 0.05; the slope term is set per light
                               // from its map (lab8::texel_slope_bias), then widened for PCF (lab8::pcf_bias)
    std::string lab8_unavailable;  // rasterlab_view's fallback: non-empty = as if Lab 8 were unfinished, this reason
    ShadowCache* cache = nullptr;  // rasterlab_view: maps drawn in an earlier frame
};
inline constexpr int kMaxShadowResolution = 8192;

// Parses --shadows (InputError naming the option, for the caller to report as a bad option).
inline void parse_shadows(std::string_view v, ShadowOptions& o) {
    if (v == "none") {
        o.enabled = false;
        return;
    }
    o.enabled = true;
    if (v == "hard") {
        o.pcf = 1;
        return;
    }
    if (v.size() == 4 && v.substr(0, 3) == "pcf" && (v[3] == '1' || v[3] == '3' || v[3] == '5' || v[3] == '7')) {
        o.pcf = v[3] - '0';
        return;
    }
    throw InputError("--shadows", fmt::format("'{}' is not one of none, hard, pcf1, pcf3, pcf5, pcf7 (PCF k x k, k odd 1..7)", v));
}

struct SceneShadows {
    std::vector<lab8::LightShadow> per_light;  // index = SceneShading::lights index
    lab8::ShadowSet set;
    bool active = false;                       // some light has a shadow map
};

// Which Lab 8 function a shadow pass would need that still throws NotImplemented ("" when none).
// Every light type is probed (T1 directional, T2 spot, T3a/T3b the point light's cube, T4–T7
// the lookup), so a half-finished Lab 8 turns shadows off with this plan line instead of
// failing in the middle of a frame.
inline std::string missing_lab8(int pcf) {
    try {
        const lab8::Box box{glm::dvec3(-1.0), glm::dvec3(1.0)};
        const std::vector<glm::vec3> p{{-1, 0, -1}, {1, 0, -1}, {0, 0, 1}};
        const std::vector<std::uint32_t> idx{0, 1, 2};
        const std::vector<lab8::Caster> casters{{p, idx, glm::dmat4(1.0)}};
        lab8::ShadowPass pass(1);
        for (const Light::Type type : {Light::Type::directional, Light::Type::spot, Light::Type::point}) {
            lab6::PunctualLight l;
            l.type = type;
            l.position = glm::vec3(0.0f, 3.0f, 0.0f);
            l.direction = glm::vec3(0.0f, -1.0f, 0.0f);
            l.outer_cone = 0.7f;
            const std::vector<lab8::LightCamera> cams = lab8::light_cameras(l, box);
            lab8::LightShadow sh;
            RunReport scratch;
            lab8::render_light_shadow(pass, casters, cams, glm::dvec3(l.position), 4, CullMode::none, sh, scratch);
            sh.pcf = pcf;
            (void)lab8::light_visibility(sh, glm::dvec3(0.0, -0.5, 0.0), 1.0);
        }
    } catch (const NotImplemented& e) {
        return detail::unfinished(e);
    }
    return "";
}

namespace detail {
inline const char* light_type_name(Light::Type t) {
    return t == Light::Type::directional ? "directional" : t == Light::Type::spot ? "spot" : "point";
}
inline void grow(lab8::Box& b, bool& empty, const glm::dvec3& p) {
    if (empty) b.lo = b.hi = p, empty = false;
    else b.lo = glm::min(b.lo, p), b.hi = glm::max(b.hi, p);
}
}  // namespace detail

// Runs pass 1 for every light that needs it (the rule above) and writes the
// plan's lines into plan. Counters: Lab 8's ShadowPass (counters::shadow_passes,
// shadow_depth_buffer_allocations, shadow_colour_pixels_allocated, ...), every one of
// them 0 first, and lights_skipped_by_shadow_rule here.
inline SceneShadows build_scene_shadows(const SceneShading& sh, const ShadowOptions& o, Lighting lighting, CullMode cull,
                                        int threads, bool flat_scene, ShadingPlan& plan, RunReport& report) {
    SceneShadows out;
    // Every counter of pass 1, 0 until a pass adds to it: a run without shadows reports
    // them as 0 (RunReport::count of a counter never reported is an error).
    for (const Counter& c : {counters::shadow_passes, counters::shadow_depth_buffer_allocations,
                             counters::shadow_colour_pixels_allocated, counters::shadow_triangles_rasterized,
                             counters::shadow_fragments_rasterized, counters::shadow_fragments_stored,
                             counters::shadow_faces_skipped, counters::shadow_maps_reused,
                             counters::lights_skipped_by_shadow_rule})
        report.add_count(c, 0);
    auto skip = [&](const std::string& what, const std::string& why) { plan.left_out.emplace_back(what, why); };
    if (!sh.any_lit || sh.lights.empty()) return out;  // nothing is lit: the lights are already left out
    if (sh.headlight) {
        skip("shadow pass", "the default headlight casts no shadows (it shines along the gaze: every shadow it casts "
                            "lies behind its caster, unseen)");
        return out;
    }
    if (!o.enabled) {
        skip("shadow pass", "--shadows none");
        return out;
    }
    if (flat_scene) {
        skip("shadow pass", "a flat scene (one triangle, or non-overlapping triangles in one plane) cannot shadow "
                            "itself: a light ray meets the plane once");
        return out;
    }
    if (lighting == Lighting::gouraud) {
        skip("shadow pass", "--shading gouraud sums the lights at the vertices, before a shadow is known (shadows need "
                            "phong or flat)");
        return out;
    }
    if (const std::string m = o.lab8_unavailable.empty() ? missing_lab8(o.pcf) : o.lab8_unavailable; !m.empty()) {
        skip("shadow pass", m + ": Lab 8 is not finished, lights cast no shadows");
        return out;
    }
    // Casters: every draw; the light cameras see their world bounds.
    std::vector<lab8::Caster> casters;
    lab8::Box box;
    bool empty = true;
    for (const SceneShading::Instance& in : sh.instances) {
        if (in.positions.empty() || in.indices.empty()) continue;
        casters.push_back({in.positions, in.indices, glm::dmat4(in.world)});
        for (const glm::vec3& p : in.positions) detail::grow(box, empty, glm::dvec3(in.world * glm::vec4(p, 1.0f)));
    }
    // Receivers: the visible lit draws, as object-space boxes with their world matrices.
    struct Receiver {
        glm::dvec3 lo, hi;
        glm::dmat4 world;
    };
    std::vector<Receiver> receivers;
    for (const SceneShading::Instance& in : sh.instances) {
        if (!in.visible || !in.lit || in.positions.empty()) continue;
        Receiver r{glm::dvec3(in.positions[0]), glm::dvec3(in.positions[0]), glm::dmat4(in.world)};
        for (const glm::vec3& p : in.positions) r.lo = glm::min(r.lo, glm::dvec3(p)), r.hi = glm::max(r.hi, glm::dvec3(p));
        receivers.push_back(r);
    }
    out.per_light.resize(sh.lights.size());
    out.set.per_light.assign(sh.lights.size(), nullptr);
    lab8::ShadowPass pass(threads);
    long long skipped = 0;
    const std::string how = o.pcf == 1 ? std::string("hard (single-tap compare, Lab8.T6)")
                                       : fmt::format("PCF {0}x{0} (Lab8.T7)", o.pcf);
    for (std::size_t i = 0; i < sh.lights.size(); ++i) {
        const lab6::PunctualLight& light = sh.lights[i];
        const std::string name = fmt::format("shadow pass for light {} ({})", i, detail::light_type_name(light.type));
        std::vector<lab8::LightCamera> cams;
        try {
            cams = lab8::light_cameras(light, box);
        } catch (const InputError& e) {
            skip(name, fmt::format("no light camera: {}", e.what()));
            ++skipped;
            continue;
        }
        // Which cameras (a point light's faces) see a visible lit receiver.
        std::vector<char> sees_face(cams.size(), 0);
        bool sees = false;
        for (std::size_t c = 0; c < cams.size(); ++c)
            for (const Receiver& r : receivers)
                if (!sees_face[c] && box_may_be_visible(r.lo, r.hi, cams[c].clip * r.world)) {
                    sees_face[c] = 1;
                    sees = true;
                }
        if (!sees) {
            skip(name, "its light frustum contains no visible lit receiver (bounding box test)");
            ++skipped;
            continue;
        }
        ShadowCache::Light* cached = nullptr;
        if (o.cache) {
            if (o.cache->lights.size() != sh.lights.size()) o.cache->lights.resize(sh.lights.size());
            cached = &o.cache->lights[i];
            cached->valid.resize(cams.size(), 0);
            cached->cull.resize(cams.size(), cull);
        }
        lab8::LightShadow& s = cached ? cached->shadow : out.per_light[i];
        // The constant 0.005 alone leaves acne where the light grazes (the
        // terminator of a curved receiver): a slope-scaled term sized from the
        // map's texel (lab8::texel_slope_bias), widened for PCF (lab8::pcf_bias).
        s.bias = lab8::pcf_bias(lab8::texel_slope_bias(o.bias, cams[0], o.resolution), o.pcf);
        s.pcf = o.pcf;
        // As lab8::render_light_shadow, but a cube face that sees no visible
        // receiver gets no pass: no shaded point selects it (cube_face), so it
        // holds a 1x1 map at the far depth 1, which never shadows.
        long long faces_skipped = 0, faces_reused = 0;
        s.maps.resize(cams.size());
        s.position = glm::dvec3(light.position);
        {
            ScopedStage stage(report, "shadow pass (pass 1)");
            for (std::size_t c = 0; c < cams.size(); ++c) {
                const bool reusable = cached && cached->valid[c] && cached->cull[c] == cull &&
                                      s.maps[c].width == o.resolution && s.maps[c].camera.clip == cams[c].clip;
                if (sees_face[c]) {
                    if (reusable) {
                        ++faces_reused;
                        continue;
                    }
                    if (cached) cached->valid[c] = 0;  // until drawn (a lab function may throw half-way)
                    pass.render(casters, cams[c], o.resolution, cull, s.maps[c], report);
                    if (cached) cached->valid[c] = 1, cached->cull[c] = cull;
                    continue;
                }
                ++faces_skipped;
                if (reusable) continue;  // never read this frame
                s.maps[c].camera = cams[c];
                s.maps[c].width = s.maps[c].height = 1;
                s.maps[c].depth.assign(1, 1.0f);
                if (cached) cached->valid[c] = 0;
            }
        }
        report.add_count(counters::shadow_faces_skipped, faces_skipped);
        report.add_count(counters::shadow_maps_reused, faces_reused);
        const std::size_t n_maps = cams.size() - static_cast<std::size_t>(faces_skipped);
        out.set.per_light[i] = &s;
        out.active = true;
        plan.before.push_back(fmt::format("{}: depth only (no colour buffer), {} map(s) {}x{}, {} casters, bias "
                                          "min({:.3g}, {:.3g} + {:.3g} tan(theta)) (window depth), {}",
                                          name, n_maps, o.resolution, o.resolution, casters.size(), s.bias.max,
                                          s.bias.constant, s.bias.slope, how));
        plan.buffers.push_back(fmt::format("shadow map(s) of light {}: {} x float32 {}x{} ({:.2f} MiB)", i, n_maps,
                                           o.resolution, o.resolution,
                                           static_cast<double>(n_maps) * o.resolution * o.resolution * 4.0 / 1048576.0));
        if (faces_skipped > 0)
            skip(fmt::format("{} of the 6 cube faces of light {}", faces_skipped, i),
                 "no visible lit receiver in the face's frustum: no pass (a 1x1 map at depth 1, never read)");
    }
    report.add_count(counters::lights_skipped_by_shadow_rule, skipped);
    return out;
}

}  // namespace rasterlab::apps

#pragma once
// rasterlab_render's frame, as a function the program and test_render_plan
// share: a loaded Scene and the parsed options in; the picture, the render plan
// and the run report (stage times and WORK COUNTERS) out. Not a lab file.
//
//   flatten (Lab 3) → cull whole draws by their bounding box (draw_culling.hpp)
//   → Vertex Processing + textures for the kept draws only (scene_shading.hpp)
//   → the plan (common's make_render_plan) → one frame with the shader the
//   scene needs (Lab 4 FlatShader / Lab 6 BlinnPhongShader / SceneShader),
//   depth-tested with Lab 5's z-buffer when the plan has one.
//
// The counters the plan's rules are tested by (test_render_plan.cpp):
//   "draws culled (bounding box outside the view frustum)", "triangles submitted"
//   (every triangle of every draw), "triangles in" (reaching the front end),
//   "triangles reaching setup" (= in − outside the view volume),
//   "sample buffer bytes (per worker, one tile)" (0 at one sample per pixel),
//   "depth buffer allocations", "vertices through Vertex Processing (lit draws)",
//   "vertex normals computed or repaired (lit draws)", "textures decoded",
//   "mipmaps built", "ripmaps built", "summed-area tables built",
//   "uv interpolations (fragments)", "fragments lit (lighting evaluated)",
//   "fragments unlit (base colour only)" (the last three: textured scenes, where
//   SceneShader runs; 0 otherwise), "non-finite values in the picture".
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "03_rasterization/scene_draws.hpp"
#include "04_antialiasing/methods.hpp"
#include "05_visibility/render_scene.hpp"
#include "apps/draw_culling.hpp"
#include "apps/scene_environment.hpp"
#include "apps/scene_shading.hpp"
#include "apps/scene_shadows.hpp"
#include "apps/work_counters.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/engine/render_plan.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/engine/counters.hpp"

namespace rasterlab::apps {

struct RenderRequest {
    RenderOptions options;  // options.aa filled from `method` by render_scene
    lab4::Method method = lab4::find_method("none");
    ShadingOptions shading;
    ShadowOptions shadows;         // --shadows, --shadow-res
    glm::vec4 background{0.05f, 0.06f, 0.08f, 1.0f};  // linear
    std::string env;               // --env FILE|DIR: the background (scene_environment.hpp); "" = none
    bool cull_given = false;       // --cull given: a double-sided material does not turn culling off
    std::string scene_name;        // for error messages ("FILE: reason")
    std::string write_pass;        // the plan's last pass (how the picture is written); "" = none
    // An explicit camera (--eye, --target, ...; rasterlab_view's orbit) instead of
    // options.camera; znear = zfar = 0: fitted to the scene's bounds (fit_near_far).
    std::optional<lab3::LookAt> look_at;
    std::string look_at_text;      // its options as given, for the plan's camera line
};

struct RenderResult {
    ImageF image;
    RenderPlan plan;
    RunReport report;
};

namespace detail {

// One frame with `shader`: Lab 5's z-buffer when the plan has one (every
// method; MSAA shades per pixel with depth per sample), else without depth.
template <class Shader>
ImageF render_frame(const RenderPlan& plan, const lab4::Method& m, std::span<const lab3::DrawCall> draws,
                    const glm::vec4& background, RunReport& report, const Shader& shader, int threads) {
    if (plan.depth) {
        lab5::MethodRenderer<engine::ZBuffer, Shader> r(threads);
        ImageF image = r.render(m, draws, plan.width, plan.height, background, plan.cull, report, {}, shader);
        report.add_count(counters::depth_buffer_allocations, r.renderer().depth().allocations());
        return image;
    }
    lab4::MethodRenderer<Shader> r(threads);
    ImageF image = r.render(m, draws, plan.width, plan.height, background, plan.cull, report, {}, shader);
    report.add_count(counters::depth_buffer_allocations, 0);
    return image;
}

template <lab6::ShadingFrequency F>
ImageF render_lab6(const RenderPlan& plan, const RenderRequest& rq, std::span<const lab3::DrawCall> draws,
                   RunReport& report, const SceneShading& sh, const SceneShadows& shadows) {
    if constexpr (F != lab6::ShadingFrequency::gouraud) {
        if (shadows.active) {  // Lab 8's pass 2B: each light's direct terms times its visibility
            lab8::ShadowedBlinnPhongShader<F> shader;
            shader.draws = &sh.lit;
            shader.shadows = &shadows.set;
            shader.tone = rq.shading.tone;
            return render_frame(plan, rq.method, draws, rq.background, report, shader, rq.options.threads);
        }
    }
    lab6::BlinnPhongShader<F> shader;
    shader.draws = &sh.lit;
    shader.tone = rq.shading.tone;
    return render_frame(plan, rq.method, draws, rq.background, report, shader, rq.options.threads);
}

// The shader the scene needs: Lab 4's FlatShader when nothing is lit or
// textured, Lab 6's BlinnPhongShader when nothing is textured, else SceneShader.
inline ImageF render_shaded(const RenderPlan& plan, const RenderRequest& rq, std::span<const lab3::DrawCall> draws,
                            RunReport& report, const SceneShading& sh, const SceneShadows& shadows,
                            const lab7::EnvironmentMap* env) {
    if (sh.any_textured) {
        TileCounters counters;
        counters.reset(plan.width, plan.height);
        SceneShader shader;
        shader.draws = &sh.draws;
        shader.tone = rq.shading.tone;
        shader.counters = &counters;
        if (shadows.active) shader.shadows = &shadows.set;
        shader.env = env;
        shader.frequency = rq.shading.lighting == Lighting::flat      ? lab6::ShadingFrequency::flat
                           : rq.shading.lighting == Lighting::gouraud ? lab6::ShadingFrequency::gouraud
                                                                      : lab6::ShadingFrequency::phong;
        ImageF image = render_frame(plan, rq.method, draws, rq.background, report, shader, rq.options.threads);
        counters.add_counts(report);
        return image;
    }
    TileCounters{}.add_counts(report);  // SceneShader does not run: its work counters are 0
    if (sh.any_lit) {
        switch (rq.shading.lighting) {
            case Lighting::flat: return render_lab6<lab6::ShadingFrequency::flat>(plan, rq, draws, report, sh, shadows);
            case Lighting::gouraud:
                return render_lab6<lab6::ShadingFrequency::gouraud>(plan, rq, draws, report, sh, shadows);
            default: return render_lab6<lab6::ShadingFrequency::phong>(plan, rq, draws, report, sh, shadows);
        }
    }
    lab5::PlannedRenderer renderer(rq.options.threads);  // Lab 3's renderer when no depth and --aa none
    return renderer.render(plan, rq.method, draws, rq.background, report);
}

}  // namespace detail

// Fills options.aa from the method (what the render plan needs to know of it).
inline void set_method(RenderRequest& rq, const lab4::Method& m) {
    rq.method = m;
    AntialiasingOptions& aa = rq.options.aa;
    aa.method = std::string(m.name);
    aa.samples = lab4::samples_of(m);
    aa.per_sample_shading = m.kind == lab4::MethodKind::ssaa;
    aa.post_process = m.kind == lab4::MethodKind::fxaa;
    aa.frames = m.kind == lab4::MethodKind::taa ? m.frames : 1;
}

// The bounding sphere of every placed vertex in world space (through common's
// node matrices); radius 0 for a scene without vertices.
inline void world_bounds(const Scene& scene, glm::vec3& centre, float& radius) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    struct Walk {
        const Scene& s;
        glm::vec3 &lo, &hi;
        void operator()(int node, const glm::mat4& parent) const {
            const Node& n = s.nodes[static_cast<std::size_t>(node)];
            const glm::mat4 world = parent * node_local_matrix_glm(n);
            if (n.mesh >= 0)
                for (const Primitive& p : s.meshes[static_cast<std::size_t>(n.mesh)].primitives)
                    for (const glm::vec3& v : p.positions) {
                        const glm::vec3 q(world * glm::vec4(v, 1.0f));
                        lo = glm::min(lo, q), hi = glm::max(hi, q);
                    }
            for (int c : n.children) (*this)(c, world);
        }
    };
    const Walk walk{scene, lo, hi};
    for (int r : scene.roots) walk(r, glm::mat4(1.0f));
    centre = glm::vec3(0.0f);
    radius = 0.0f;
    if (lo.x <= hi.x) centre = 0.5f * (lo + hi), radius = 0.5f * glm::length(hi - lo);
}

// Near and far planes for a camera at `eye` that see the whole bounding sphere
// (centre, radius): the margins of lab3::flatten_scene's default framing,
//   near = max(d - 1.5 r, 0.001 d),  far = d + 1.5 r,  d = |eye - centre|
// (rasterlab_view's page computes the same for its orbit camera).
inline void fit_near_far(const glm::vec3& eye, const glm::vec3& centre, float radius, float& znear, float& zfar) {
    const float r = std::max(radius, 1e-6f);
    const float d = glm::length(eye - centre);
    znear = std::max(d - 1.5f * r, 1e-3f * std::max(d, r));
    zfar = d + 1.5f * r;
}

// Everything a frame needs before its main pass: render_scene's first half
// (rasterlab_view's debug views draw the same prepared frame with their own
// shaders). Keep the Scene alive; do not copy (shadow maps and textures are
// pointed to).
struct PreparedFrame {
    RenderRequest rq;      // as used: culling turned off for double-sided materials, background under --env
    lab3::SceneView view;  // the draws kept by the view-frustum culling
    SceneShading shading;
    SceneShadows shadows;
    lab7::EnvironmentMap env;
    glm::dmat4 vp{1.0};    // the camera's projection · view
    RenderPlan plan;
    const lab7::EnvironmentMap* env_or_null() const { return rq.env.empty() ? nullptr : &env; }
};

// The camera index build_scene_shading gets for an explicit camera: no file camera.
inline constexpr int kExplicitCamera = -2;

// Prepares `scene` (kept alive by the caller) for rq; stages and counters go to
// `report`. A bad --camera is an InputError whose where() is "--camera"; other
// scene problems name rq.scene_name.
inline void prepare_frame(const Scene& scene, RenderRequest rq, RunReport& report, PreparedFrame& out) {
    int camera = rq.options.camera;
    if (rq.look_at) {  // an explicit camera (--eye, --target, ...)
        lab3::LookAt c = *rq.look_at;
        const float aspect = static_cast<float>(rq.options.width) / static_cast<float>(rq.options.height);
        std::string how = fmt::format("explicit: {} (perspective, viewport aspect {:.4f})", rq.look_at_text, aspect);
        if (!(c.znear > 0.0f)) {
            glm::vec3 centre;
            float radius;
            world_bounds(scene, centre, radius);
            fit_near_far(c.eye, centre, radius, c.znear, c.zfar);
            how += fmt::format(", near {:.6g} and far {:.6g} fitted to the scene's bounds", c.znear, c.zfar);
        }
        out.view = lab3::flatten_scene(scene, rq.options.width, rq.options.height, c, how);
        camera = kExplicitCamera;
    } else {
        out.view = lab3::flatten_scene(scene, rq.options.width, rq.options.height, rq.options.camera);
    }
    lab3::SceneView& view = out.view;
    for (lab3::DrawCall& d : view.draws) d.color.a = 1.0f;  // drawn opaque (no blending)
    long long submitted = 0;
    for (const lab3::DrawCall& d : view.draws) submitted += static_cast<long long>(d.indices.size() / 3);
    report.add_count(counters::triangles_submitted, submitted);

    const std::vector<char> visible = visible_draws(view.draws);
    lab7::EnvironmentMap& env = out.env;
    if (!rq.env.empty()) {
        ScopedStage stage(report, "load environment map");
        env = lab7::load_environment_map(rq.env);  // InputError naming the file
    }
    SceneShading& shading = out.shading;
    {
        ScopedStage stage(report, "vertex processing + textures");
        try {
            ShadingOptions so = rq.shading;
            so.environment = !rq.env.empty();
            shading = build_scene_shading(scene, view, camera, so, &visible);
        } catch (const InputError& e) {  // e.g. a bad light: name the file too
            throw InputError(rq.scene_name, e.what());
        }
    }
    // The camera's projection · view (for the environment's view rays), from the first draw.
    out.vp = view.draws.empty() || shading.instances.empty()
                 ? glm::dmat4(1.0)
                 : view.draws[0].mvp * glm::inverse(glm::dmat4(shading.instances[0].world));
    {  // the culled draws go (build_scene_shading dropped their shading the same way)
        std::size_t j = 0;
        for (std::size_t i = 0; i < view.draws.size(); ++i)
            if (visible[i]) view.draws[j++] = view.draws[i];
        view.draws.resize(j);
    }
    shading.add_counts(report);
    // glTF: a double-sided material is not back-face culled; the renderer
    // has one cull mode per frame, so any such draw turns culling off.
    if (!rq.cull_given && shading.any_double_sided) {
        rq.options.cull = CullMode::none;
        rq.options.cull_reason = "a drawn material is double-sided; --cull back overrides";
    }
    out.shadows = build_scene_shadows(shading, rq.shadows, rq.shading.lighting, rq.options.cull, rq.options.threads,
                                      shading.any_lit && !scene_depth_need(scene).needed, shading.plan, report);
    if (!rq.env.empty()) {
        const bool cube = env.kind == lab7::EnvironmentMap::Kind::cube;
        shading.plan.passes.insert(shading.plan.passes.begin(),
            fmt::format("background: environment map {} ({}), one lookup per pixel not fully covered, at its centre; "
                        "bilinear{}, composited under the frame's coverage",
                        rq.env, cube ? fmt::format("cube map, 6 faces {}x{}", env.cube.size(), env.cube.size())
                                     : fmt::format("lat-long {}x{}", env.latlong.width(), env.latlong.height()),
                        cube ? " (seamless across faces)" : ""));
        shading.plan.left_out.emplace_back("mip chain of the environment map",
                                           "a background lookup at one level per pixel (bilinear)");
        rq.background = glm::vec4(0.0f);  // transparent: the environment goes under it
    } else {
        shading.plan.left_out.emplace_back("environment map", "no --env: the background is the clear colour");
    }
    rq.options.shading = shading.plan;
    if (!rq.write_pass.empty()) rq.options.shading.passes.push_back(rq.write_pass);
    out.plan = make_render_plan(scene, rq.options, view.camera);
    record_left_out(out.plan, report);
    out.rq = std::move(rq);
}

// After the main pass: the environment under the picture, the last counters.
inline void finish_frame(const PreparedFrame& f, ImageF& image, RunReport& report) {
    long long env_lookups = 0;
    if (!f.rq.env.empty()) {
        ScopedStage stage(report, "background: environment map");
        env_lookups = composite_environment(image, f.env, f.vp, f.rq.shading.tone);
    }
    report.add_count(counters::environment_lookups, env_lookups);
    report.add_count(counters::triangles_reaching_setup,
                     report.count(counters::triangles_in) - report.count(counters::triangles_outside));
    long long bad = 0;
    for (std::size_t i = 0; i < image.size(); ++i) bad += !std::isfinite(image.data()[i]);
    report.add_count(counters::non_finite_values, bad);
}

// Renders `scene` (kept alive by the caller). A bad --camera is an InputError
// whose where() is "--camera"; other scene problems name rq.scene_name.
// `report`: what ran before (e.g. the load stage), continued in the result.
inline RenderResult render_scene(const Scene& scene, RenderRequest rq, RunReport report_so_far = {}) {
    RenderResult out;
    out.report = std::move(report_so_far);
    RunReport& report = out.report;
    PreparedFrame f;
    prepare_frame(scene, std::move(rq), report, f);
    out.image = detail::render_shaded(f.plan, f.rq, f.view.draws, report, f.shading, f.shadows, f.env_or_null());
    finish_frame(f, out.image, report);
    out.plan = std::move(f.plan);
    return out;
}

}  // namespace rasterlab::apps

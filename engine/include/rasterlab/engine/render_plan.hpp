#pragma once
// The render plan: decided from the scene and the options before any work is done
// (what runs, which buffers exist, which attributes are interpolated, what is left
// out and why), printed by --explain and checked by the plan tests (counters, not
// prose: labs/apps/test_render_plan.cpp). The lessons fill in their parts
// (AntialiasingOptions from Lab 4's method table, ShadingPlan from Labs 6-8); the
// depth-buffer rule is Lab 5's.
#include <string>
#include <utility>
#include <vector>

#include "rasterlab/engine/cull_mode.hpp"
#include "rasterlab/framebuffer.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/scene.hpp"

namespace rasterlab {

// The antialiasing method of a render, as the plan needs to know it (the
// program fills it from Lab 4's method table; the plan links no lab).
struct AntialiasingOptions {
    std::string method = "none";      // its name in the method table
    int samples = 1;                  // samples per pixel; a sample buffer exists only when > 1
    bool per_sample_shading = false;  // SSAA (shade every sample) vs MSAA (shade once per pixel)
    bool post_process = false;        // FXAA: a pass over the finished image
    int frames = 1;                   // TAA: jittered frames accumulated into a history (> 1)
};

// What the program's shading adds to the plan. The plan knows no shading model,
// light or texture filter: the program fills this from the labs it links
// (rasterlab_render: Labs 6 and 7) and make_render_plan copies it as given.
// Left undeclared, the plan describes flat colour per material (Lab 3) and
// lists the scene's textures and lights as not used.
struct ShadingPlan {
    bool declared = false;
    std::string main;                     // how the main pass colours a fragment
    std::vector<std::string> before;      // passes run before the main pass (e.g. depth-only passes from lights)
    std::vector<std::string> passes;      // run after the main pass and antialiasing (e.g. writing the file)
    std::vector<std::string> buffers;     // e.g. "mip chain of texture 0 (...): N B"
    std::vector<std::string> attributes;  // interpolated per fragment, and for which draws
    std::vector<std::pair<std::string, std::string>> left_out;  // what, why
};

// What the user asked for (rasterlab_render's options).
struct RenderOptions {
    int width = 1920, height = 1080;
    int camera = -1;  // index into Scene::cameras; -1 = the first, or a default framing
    int threads = 0;  // 0 = hardware threads
    CullMode cull = CullMode::back;
    std::string cull_reason;  // why this cull mode, when the program chose it (empty: the option)
    AntialiasingOptions aa;
    ShadingPlan shading;
    // Non-empty: no depth buffer, for this reason (rasterlab_view's fallback when
    // Lab 5's z-buffer is unfinished), whatever scene_depth_need says.
    std::string depth_unavailable;
};

// Decided from the scene and the options before any work is done: what runs,
// which buffers exist, which attributes are interpolated, and what was left out.
struct RenderPlan {
    int width = 0, height = 0, threads = 1, tile = kTileSize;
    CullMode cull = CullMode::back;
    std::vector<std::string> passes;      // in order
    std::vector<std::string> buffers;     // e.g. "colour RGBA32F 1920x1080"
    std::vector<std::string> attributes;  // interpolated per fragment
    std::string cull_reason;
    bool depth = true;                    // a depth buffer and depth test (see scene_depth_need)
    std::string camera;                   // where the camera comes from
    std::vector<std::pair<std::string, std::string>> left_out;  // what, why

    std::string format() const;
    // The plan as one JSON object, for tests that check entries, not prose
    // (rasterlab_render --plan-json; labs/apps/check_plan.py):
    //   {"width","height","threads","tile","cull" ("back"|"none"),"cull_reason",
    //    "depth" (bool),"camera","passes":[..],"buffers":[..],"attributes":[..],
    //    "left_out":[{"what","why"}]}
    // Each entry is the text format() prints for it.
    std::string to_json() const;
};

// Whether a scene needs a depth buffer (Lab 5's rule for the plan). It does NOT
// when the result of drawing in submission order cannot differ from the
// depth-tested one, which this decides from the scene alone (any camera):
//   (1) the scene has at most one triangle of non-zero area; or
//   (2) a flat scene: every triangle (in world space, through the node tree)
//       lies in ONE plane (every vertex within 1e-6 × the scene's extent of
//       the plane of its first non-degenerate triangle), and no two
//       triangles overlap: their interiors in that plane are disjoint
//       (triangles that only share edges or vertices do not overlap; a
//       separating axis is looked for with a tolerance of 1e-9 × the extent).
// Otherwise it does (also when the pair check would exceed 5e6 triangle
// pairs: then it gives up and keeps the depth buffer). A coplanar pair that
// overlaps needs it too: with the depth test the FIRST drawn of two equal
// depths wins (LESS), without it the last. `reason` says which case applied.
struct DepthNeed {
    bool needed = true;
    std::string reason;
};
DepthNeed scene_depth_need(const Scene& scene);

// The plan of a render: the shading options.shading declares (or flat colour
// per material), the antialiasing method of options.aa, the depth buffer when
// scene_depth_need says so. It never lists a pass that does not run.
// `camera_description` says where the camera came from (the program decides).
RenderPlan make_render_plan(const Scene& scene, const RenderOptions& options,
                            const std::string& camera_description);

// Copies the plan's omissions into a report (so --stats lists them too).
void record_left_out(const RenderPlan& plan, RunReport& report);

}  // namespace rasterlab

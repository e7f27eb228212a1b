// Diagnostic (0 points): rasterlab_render's dispatch (labs/05_visibility/
// render_scene.hpp) allocates a depth buffer only when the render plan needs
// one (common's scene_depth_need), and the depth-tested path draws the
// benchmark with llvmpipe's fragment count.
#include "support/catch.hpp"

#include <glm/gtc/quaternion.hpp>

#include "03_rasterization/scene_draws.hpp"
#include "05_visibility/render_scene.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace rasterlab;

TEST_CASE("lab5.render_plan.depth_buffer_only_when_needed", "[lab05][task:T3][points:0]") {
    RenderOptions o;
    o.width = 320;
    o.height = 180;
    o.threads = 2;
    const lab4::Method none = lab4::find_method("none"), msaa = lab4::find_method("msaa4");
    // A flat scene: one plane of 8x8 cells, tilted towards the camera.
    Scene flat;
    flat.meshes.push_back(make_plane(1.0f, 8));
    Node n;
    n.mesh = 0;
    n.rotation = glm::angleAxis(0.9f, glm::vec3(1, 0, 0));
    flat.nodes.push_back(n);
    flat.roots.push_back(0);
    for (const lab4::Method& m : {none, msaa}) {
        INFO("--aa " << m.name);
        const lab3::SceneView view = lab3::flatten_scene(flat, o.width, o.height);
        const RenderPlan plan = make_render_plan(flat, o, view.camera);
        lab5::PlannedRenderer r(2);
        RunReport report;
        r.render(plan, m, view.draws, glm::vec4(0, 0, 0, 1), report);
        CHECK_FALSE(plan.depth);
        CHECK(report.count(counters::depth_buffer_allocations) == 0);
        CHECK(report.count(counters::fragments) > 10000);  // the plane was drawn
    }
    // The benchmark scene needs one: allocated once, reused for a second frame.
    const Scene bench = make_benchmark_scene();
    o.width = 1920;
    o.height = 1080;
    const lab3::SceneView view = lab3::flatten_scene(bench, o.width, o.height);
    const RenderPlan plan = make_render_plan(bench, o, view.camera);
    lab5::PlannedRenderer r(2);
    for (int frame = 0; frame < 2; ++frame) {
        INFO("frame " << frame);
        RunReport report;
        r.render(plan, none, view.draws, glm::vec4(0, 0, 0, 1), report);
        CHECK(plan.depth);
        CHECK(report.count(counters::depth_buffer_allocations) == 1);
        CHECK(report.count(counters::fragments) == 1555040);
    }
}

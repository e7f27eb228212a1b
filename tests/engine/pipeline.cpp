// The engine's tiled pipeline (tiles.hpp: tile grid, binning, the parallel tile loop)
// and its render plan (render_plan.hpp). The "rasterizer" here is a tiny one written in
// the test (boxes filled in order), so these tests need no lab.
#include "support/catch.hpp"

#include <array>
#include <random>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "rasterlab/engine/render_plan.hpp"
#include "rasterlab/engine/tiles.hpp"
#include "rasterlab/framebuffer.hpp"
#include "rasterlab/procedural.hpp"

using namespace rasterlab;

TEST_CASE("engine.tiles.grid.partitions_screen", "[engine]") {
    const TileGrid g(200, 130);
    CHECK(g.cols == 4);
    CHECK(g.rows == 3);
    std::vector<int> hits(200 * 130, 0);
    for (int t = 0; t < g.count(); ++t) {
        const PixelRect r = g.rect(t);
        CHECK(r.width() <= kTileSize);
        CHECK(r.height() <= kTileSize);
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) ++hits[static_cast<std::size_t>(y) * 200 + x];
    }
    for (int h : hits) REQUIRE(h == 1);
    CHECK(g.rect(g.count() - 1) == PixelRect{192, 128, 200, 130});
}

TEST_CASE("engine.tiles.binning.covers_in_order", "[engine]") {
    const TileGrid g(300, 200);
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> u(-50, 350);
    std::vector<PixelRect> boxes;
    for (int i = 0; i < 500; ++i) {
        const int x = u(rng), y = u(rng);
        boxes.push_back(intersect({x, y, x + u(rng) % 120 + 1, y + u(rng) % 90 + 1}, {0, 0, 300, 200}));
    }
    boxes.push_back({});  // an empty box bins nowhere
    Binner bins;
    bins.build(g, boxes);
    std::size_t total = 0;
    for (int t = 0; t < g.count(); ++t) {
        const PixelRect tile = g.rect(t);
        const auto bin = bins.bin(t);
        total += bin.size();
        for (std::size_t k = 1; k < bin.size(); ++k) CHECK(bin[k - 1] < bin[k]);  // submission order
        // Exactly the boxes that overlap this tile.
        std::vector<std::uint32_t> expected;
        for (std::size_t i = 0; i < boxes.size(); ++i)
            if (!intersect(boxes[i], tile).empty()) expected.push_back(static_cast<std::uint32_t>(i));
        CHECK(std::vector<std::uint32_t>(bin.begin(), bin.end()) == expected);
    }
    CHECK(total == bins.entries());
}

namespace {
// A frame of the tiny box rasterizer: overlapping boxes of different colours,
// drawn in submission order through for_each_tile.
ImageF render_boxes(int threads, const std::vector<PixelRect>& boxes) {
    ThreadPool pool(threads);
    const TileGrid grid(333, 177);
    Binner bins;
    bins.build(grid, boxes);
    Framebuffer fb(333, 177);
    fb.clear({0, 0, 0, 1});
    std::vector<CoverageMask> scratch(static_cast<std::size_t>(pool.size()));
    for_each_tile(pool, grid, bins, [&](const PixelRect& tile, std::span<const std::uint32_t> bin, int worker) {
        CoverageMask& m = scratch[static_cast<std::size_t>(worker)];
        for (std::uint32_t i : bin) {
            m.tile = tile;
            const PixelRect r = intersect(boxes[i], tile);
            for (int y = tile.y0; y < tile.y1; ++y) {
                std::uint64_t bits = 0;
                if (y >= r.y0 && y < r.y1)
                    for (int x = r.x0; x < r.x1; ++x) bits |= std::uint64_t{1} << (x - tile.x0);
                m.rows[static_cast<std::size_t>(y - tile.y0)] = bits;
            }
            fb.write(m, glm::vec4(float(i % 7) / 7.0f, float(i % 11) / 11.0f, float(i) / float(boxes.size()), 1.0f));
        }
    });
    return fb.color();
}
}  // namespace

TEST_CASE("engine.tiles.for_each_tile.deterministic", "[engine]") {
    std::mt19937 rng(9);
    std::uniform_int_distribution<int> u(0, 333);
    std::vector<PixelRect> boxes;
    for (int i = 0; i < 2000; ++i) {
        const int x = u(rng), y = u(rng) % 177;
        boxes.push_back(intersect({x, y, x + u(rng) % 90 + 1, y + u(rng) % 60 + 1}, {0, 0, 333, 177}));
    }
    const ImageF one = render_boxes(1, boxes), two = render_boxes(2, boxes), seven = render_boxes(7, boxes);
    CHECK(one == two);
    CHECK(one == seven);
    // And the last box drawn over a pixel wins (submission order within a tile).
    const PixelRect& last = boxes.back();
    const float* p = one.pixel(last.x0, last.y0);
    CHECK(p[2] == float(boxes.size() - 1) / float(boxes.size()));
}

TEST_CASE("engine.render_plan.explains", "[engine]") {
    const Scene s = make_benchmark_scene();
    RenderOptions o;
    o.width = 640;
    o.height = 360;
    o.threads = 3;
    const RenderPlan p = make_render_plan(s, o, "camera 0");
    CHECK(p.threads == 3);
    CHECK(p.buffers.size() == 2);  // colour and depth (the sphere hides part of the ground)
    CHECK(p.depth);
    CHECK(p.buffers[1] == "depth float32 640x360");
    CHECK(p.attributes.empty());
    bool depth = false, textures = false;
    for (const auto& [what, why] : p.left_out) {
        depth = depth || what == "depth buffer";
        textures = textures || what.find("texture") != std::string::npos;
    }
    CHECK_FALSE(depth);
    CHECK(textures);
    const std::string text = p.format();
    CHECK(text.find("640x360") != std::string::npos);
    RunReport r;
    record_left_out(p, r);
    CHECK(r.omissions().size() == p.left_out.size());
}

TEST_CASE("engine.render_plan.sample_buffers", "[engine]") {
    // A sample buffer is planned only when a method takes more than one sample
    // per pixel, and then per worker for one tile, never for the whole frame.
    const Scene s = make_benchmark_scene();
    RenderOptions o;
    o.width = 640;
    o.height = 360;
    o.threads = 2;
    auto has = [](const std::vector<std::string>& v, const std::string& word) {
        for (const std::string& x : v)
            if (x.find(word) != std::string::npos) return true;
        return false;
    };
    auto left_out = [](const RenderPlan& p, const std::string& what) {
        for (const auto& [w, why] : p.left_out)
            if (w == what) return true;
        return false;
    };
    const RenderPlan none = make_render_plan(s, o, "camera 0");
    CHECK_FALSE(has(none.buffers, "sample"));
    CHECK(left_out(none, "sample buffer"));
    CHECK(left_out(none, "antialiasing"));

    o.aa = {"msaa4", 4, false, false, 1};
    const RenderPlan msaa = make_render_plan(s, o, "camera 0");
    CHECK(msaa.buffers.size() == 3);  // colour, one tile's samples per worker, depth per sample
    CHECK(has(msaa.buffers, "depth float32 640x360x4 (one per sample)"));
    CHECK(has(msaa.buffers, "sample colour RGBA32F 64x64x4 per worker"));
    CHECK_FALSE(has(msaa.buffers, "RGBA32F 640x360x4"));  // no full-frame colour samples (depth per sample is full-frame)
    CHECK(has(msaa.passes, "resolve"));
    CHECK_FALSE(left_out(msaa, "sample buffer"));
    CHECK_FALSE(left_out(msaa, "antialiasing"));
    CHECK(msaa.format().find("once per pixel") != std::string::npos);

    o.aa = {"ssaa16", 16, true, false, 1};
    CHECK(has(make_render_plan(s, o, "c").buffers, "64x64x16"));

    o.aa = {"fxaa", 1, false, true, 1};
    const RenderPlan fxaa = make_render_plan(s, o, "c");
    CHECK_FALSE(has(fxaa.buffers, "sample"));
    CHECK(left_out(fxaa, "sample buffer"));
    CHECK(has(fxaa.passes, "post-process: fxaa"));

    o.aa = {"taa8", 1, false, false, 8};
    const RenderPlan taa = make_render_plan(s, o, "c");
    CHECK_FALSE(has(taa.buffers, "sample"));
    CHECK(has(taa.buffers, "TAA history RGBA32F 640x360"));
    CHECK(has(taa.passes, "8 frames"));
}

namespace {

// A scene of the given meshes, each placed by its own root node.
Scene scene_of(std::vector<Mesh> meshes, std::vector<Node> nodes) {
    Scene s;
    s.meshes = std::move(meshes);
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        s.nodes.push_back(nodes[i]);
        s.roots.push_back(static_cast<int>(i));
    }
    return s;
}
Mesh triangles(const std::vector<std::array<glm::vec3, 3>>& tris) {
    Mesh m;
    Primitive p;
    for (const auto& t : tris)
        for (const glm::vec3& v : t) {
            p.indices.push_back(static_cast<std::uint32_t>(p.positions.size()));
            p.positions.push_back(v);
        }
    m.primitives.push_back(p);
    return m;
}
Node node(int mesh, glm::vec3 t = glm::vec3(0), glm::quat q = glm::quat(1, 0, 0, 0)) {
    Node n;
    n.mesh = mesh;
    n.translation = t;
    n.rotation = q;
    return n;
}

}  // namespace

TEST_CASE("engine.render_plan.depth_buffer_rule", "[engine]") {
    // The plan drops the depth buffer exactly when drawing in submission order
    // cannot differ from the depth test: at most one triangle, or every
    // triangle in one plane and no two overlapping (scene_depth_need).
    RenderOptions o;
    o.width = 64;
    o.height = 48;
    auto plan = [&](const Scene& s) { return make_render_plan(s, o, "c"); };
    auto left_out_depth = [](const RenderPlan& p) {
        for (const auto& [w, why] : p.left_out)
            if (w == "depth buffer") return true;
        return false;
    };
    // Needs depth: the benchmark, a cube, two overlapping coplanar triangles.
    CHECK(scene_depth_need(make_benchmark_scene()).needed);
    CHECK(scene_depth_need(scene_of({make_cube()}, {node(0)})).needed);
    const Mesh overlap = triangles({{glm::vec3(0, 0, 0), glm::vec3(2, 0, 0), glm::vec3(0, 2, 0)},
                                    {glm::vec3(0.5f, 0.5f, 0), glm::vec3(3, 0.5f, 0), glm::vec3(0.5f, 3, 0)}});
    const DepthNeed ov = scene_depth_need(scene_of({overlap}, {node(0)}));
    CHECK(ov.needed);
    CHECK(ov.reason.find("overlap") != std::string::npos);
    // Two planes, each flat, parallel but apart: depth needed.
    CHECK(scene_depth_need(scene_of({make_plane(1.0f, 4)}, {node(0), node(0, glm::vec3(0, 0.5f, 0))})).needed);

    // No depth: one triangle; a flat plane of 8x8 cells (triangles sharing edges only);
    // two planes in the same plane side by side, rotated by their node; zero-area
    // triangles do not count.
    const Scene one = scene_of({triangles({{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}})}, {node(0)});
    const RenderPlan p1 = plan(one);
    CHECK_FALSE(p1.depth);
    CHECK(p1.buffers.size() == 1);
    CHECK(left_out_depth(p1));
    const glm::quat tilt = glm::angleAxis(0.7f, glm::normalize(glm::vec3(1, 0.3f, 0)));
    const Scene flat = scene_of({make_plane(1.0f, 8)}, {node(0, glm::vec3(0), tilt), node(0, tilt * glm::vec3(2, 0, 0), tilt)});
    const DepthNeed fl = scene_depth_need(flat);
    CHECK_FALSE(fl.needed);
    CHECK(fl.reason.find("flat scene") != std::string::npos);
    CHECK_FALSE(plan(flat).depth);
    const Scene degenerate = scene_of({triangles({{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)},
                                                  {glm::vec3(0, 0, 5), glm::vec3(1, 1, 5), glm::vec3(2, 2, 5)}})},
                                      {node(0)});
    CHECK_FALSE(scene_depth_need(degenerate).needed);
    // With the flat plane moved to overlap its twin: depth needed again.
    const Scene twins = scene_of({make_plane(1.0f, 8)}, {node(0, glm::vec3(0), tilt), node(0, tilt * glm::vec3(1, 0, 0), tilt)});
    CHECK(scene_depth_need(twins).needed);
}

TEST_CASE("engine.render_plan.no_pass_that_does_not_run", "[engine]") {
    // The benchmark scene has a light, but no build has a shadow pass yet: the
    // plan must not list one (it once did), and without declared shading the
    // light and the texture are listed as not used.
    const Scene s = make_benchmark_scene();
    RenderOptions o;
    o.width = 64;
    o.height = 36;
    const RenderPlan p = make_render_plan(s, o, "c");
    for (const std::string& pass : p.passes) CHECK(pass.find("shadow") == std::string::npos);
    int lights = 0, textures = 0;
    for (const auto& [what, why] : p.left_out) {
        CHECK(what.find("shadow") == std::string::npos);
        lights += what == "1 light(s)";
        textures += what == "1 texture(s)";
    }
    CHECK(lights == 1);
    CHECK(textures == 1);
}

TEST_CASE("engine.render_plan.declared_shading", "[engine]") {
    // A program that declares its shading gets exactly its items in the plan
    // (after the colour and depth buffers), and none of the undeclared
    // defaults ("texture(s) not sampled", "light(s) not used").
    const Scene s = make_benchmark_scene();
    RenderOptions o;
    o.width = 64;
    o.height = 36;
    o.cull = CullMode::none;
    o.cull_reason = "a drawn material is double-sided";
    o.shading.declared = true;
    o.shading.main = "shaded somehow";
    o.shading.attributes = {"uv, for 2 draws"};
    o.shading.buffers = {"mip chain of texture 0: 100 B"};
    o.shading.passes = {"write: somewhere"};
    o.shading.left_out = {{"shadow pass", "not built"}};
    const RenderPlan p = make_render_plan(s, o, "c");
    REQUIRE(p.passes.size() == 2);
    CHECK(p.passes[0].rfind("main: shaded somehow", 0) == 0);
    CHECK(p.passes[0].find("depth test") != std::string::npos);
    CHECK(p.passes[1] == "write: somewhere");
    REQUIRE(p.buffers.size() == 3);
    CHECK(p.buffers[0] == "colour RGBA32F 64x36");
    CHECK(p.buffers[1] == "depth float32 64x36");
    CHECK(p.buffers[2] == "mip chain of texture 0: 100 B");
    CHECK(p.attributes == std::vector<std::string>{"uv, for 2 draws"});
    int declared = 0, defaults = 0;
    for (const auto& [what, why] : p.left_out) {
        declared += what == "shadow pass" && why == "not built";
        defaults += what.find("texture(s)") != std::string::npos || what.find("light(s)") != std::string::npos ||
                    what == "vertex attributes";
    }
    CHECK(declared == 1);
    CHECK(defaults == 0);
    const std::string text = p.format();
    CHECK(text.find("  culling    none (a drawn material is double-sided)\n") != std::string::npos);
    CHECK(text.find("  passes\n    - main: shaded somehow") != std::string::npos);
    CHECK(text.find("    - write: somewhere\n") != std::string::npos);
    CHECK(text.find("  attributes\n    - uv, for 2 draws\n") != std::string::npos);
    // No attributes declared: the plan says that none are interpolated.
    o.shading.attributes.clear();
    const RenderPlan q = make_render_plan(s, o, "c");
    CHECK(q.format().find("  attributes none\n") != std::string::npos);
    int none = 0;
    for (const auto& [what, why] : q.left_out) none += what == "vertex attributes";
    CHECK(none == 1);
}

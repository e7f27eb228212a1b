// Lab 3 in the tiled pipeline (labs/03_rasterization/draw.hpp): the benchmark
// scene's fragment count against llvmpipe's, and determinism across threads.
#include "support/catch.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "03_rasterization/draw.hpp"
#include "lab03_util.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace lab3test;

namespace {
// The benchmark's camera exactly as its spec states it (gluLookAt, gluPerspective),
// built with GLM in double: independent of Lab 2.
std::vector<DrawCall> benchmark_draws(const Scene& s) {
    const glm::dmat4 view = glm::lookAt(glm::dvec3(0, 1.5, 4), glm::dvec3(0, 0.5, 0), glm::dvec3(0, 1, 0));
    const glm::dmat4 proj = glm::perspective(glm::radians(45.0), 1920.0 / 1080.0, 0.1, 100.0);
    std::vector<DrawCall> draws;
    const glm::vec4 colours[] = {{1, 0, 0, 1}, {0, 1, 0, 1}};
    for (int node : s.roots) {
        const Node& n = s.nodes[static_cast<std::size_t>(node)];
        if (n.mesh < 0) continue;
        for (const Primitive& p : s.meshes[static_cast<std::size_t>(n.mesh)].primitives) {
            DrawCall d;
            d.positions = p.positions;
            d.indices = p.indices;
            d.mvp = proj * view * glm::dmat4(node_local_matrix_glm(n));
            d.color = colours[draws.size() % 2];
            draws.push_back(d);
        }
    }
    return draws;
}
}  // namespace

TEST_CASE("lab3.pipeline.benchmark_fragment_count", "[lab03][task:T6][points:5]") {
    // llvmpipe (shared/bench/llvmpipe/results.md): the benchmark scene at
    // 1920x1080, back faces culled, no depth test, rasterizes 1,742,576 fragments.
    const Scene scene = make_benchmark_scene();
    const std::vector<DrawCall> draws = benchmark_draws(scene);
    REQUIRE(draws.size() == 2);
    FlatRenderer renderer(2);
    Framebuffer fb(1920, 1080);
    fb.clear({0, 0, 0, 1});
    RunReport report;
    renderer.render(draws, CullMode::back, fb, report);
    CHECK(report.count(counters::fragments) == 1742576);
    CHECK(report.count(counters::triangles_in) == 73728);
    // The 512 pole triangles of the sphere have zero area.
    CHECK(report.count(counters::triangles_degenerate) >= 512);
}

TEST_CASE("lab3.pipeline.threads_bit_identical", "[lab03][task:T6][points:3]") {
    // Overlapping triangles of different colours drawn in order: the picture
    // depends on draw order, and must not depend on the number of threads.
    const Scene scene = make_benchmark_scene();
    const std::vector<DrawCall> draws = benchmark_draws(scene);
    std::vector<Framebuffer> out;
    for (int threads : {1, 2, 7}) {
        INFO("FlatRenderer(" << threads << ") threads");
        FlatRenderer renderer(threads);
        REQUIRE(renderer.threads() == threads);
        Framebuffer fb(640, 360);
        fb.clear({0, 0, 0, 1});
        RunReport report;
        renderer.render(draws, CullMode::none, fb, report);
        out.push_back(std::move(fb));
    }
    CHECK(out[0].color() == out[1].color());
    CHECK(out[0].color() == out[2].color());
}

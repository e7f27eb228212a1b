// demo_lab03: renders the benchmark scene with flat colour (your Lab 3) and
// writes OUT_DIR/lab03_benchmark_flat.png.
//
//   demo_lab03 [OUT_DIR]        (default: the current directory)
#include <cstdio>
#include <exception>
#include <filesystem>

#include "03_rasterization/scene_draws.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/procedural.hpp"

int main(int argc, char** argv) {
    using namespace rasterlab;
    try {
        const std::filesystem::path dir = argc > 1 ? argv[1] : ".";
        const Scene scene = make_benchmark_scene();
        const int width = 1920, height = 1080;
        const lab3::SceneView view = lab3::flatten_scene(scene, width, height);
        // The benchmark has one material for both meshes: give each mesh its own
        // colour so the picture shows them apart.
        std::vector<lab3::DrawCall> draws = view.draws;
        const glm::vec4 colours[] = {{0.9f, 0.45f, 0.1f, 1.0f}, {0.25f, 0.55f, 0.25f, 1.0f}};
        for (std::size_t i = 0; i < draws.size(); ++i) draws[i].color = colours[i % 2];
        Framebuffer fb(width, height);
        fb.clear({0.2f, 0.3f, 0.4f, 1.0f});
        lab3::FlatRenderer renderer;
        RunReport report;
        renderer.render(draws, CullMode::back, fb, report);
        const std::filesystem::path out = dir / "lab03_benchmark_flat.png";
        write_png(out, fb.color());
        std::printf("%s\n%s", out.string().c_str(), report.format().c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "demo_lab03: %s\n", e.what());
        return 1;
    }
}

// demo_lab05: renders the benchmark scene with your z-buffer (Lab 5) and
// writes OUT_DIR/lab05_benchmark_depth.png (colour) and
// OUT_DIR/lab05_benchmark_depth_buffer.png (the depth buffer, d^64 as grey).
//
//   demo_lab05 [OUT_DIR]        (default: the current directory)
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "03_rasterization/scene_draws.hpp"
#include "05_visibility/renderer.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/procedural.hpp"

int main(int argc, char** argv) {
    using namespace rasterlab;
    try {
        const std::filesystem::path dir = argc > 1 ? argv[1] : ".";
        const Scene scene = make_benchmark_scene();
        const int width = 1920, height = 1080;
        const lab3::SceneView view = lab3::flatten_scene(scene, width, height);
        std::vector<lab3::DrawCall> draws = view.draws;
        const glm::vec4 colours[] = {{0.9f, 0.45f, 0.1f, 1.0f}, {0.25f, 0.55f, 0.25f, 1.0f}};
        for (std::size_t i = 0; i < draws.size(); ++i) draws[i].color = colours[i % 2];
        Framebuffer fb(width, height);
        fb.clear({0.2f, 0.3f, 0.4f, 1.0f});
        lab5::DepthRenderer<> renderer;
        renderer.depth().count_rejected(true);
        lab4::SampleOptions options;  // one sample per pixel, back faces culled
        RunReport report;
        renderer.render(draws, options, fb, report);
        lab5::record_early_depth(renderer, report);
        const std::filesystem::path out = dir / "lab05_benchmark_depth.png";
        write_png(out, fb.color());
        ImageF depth(width, height, 3);
        for (int y = 0; y < height; ++y)
            for (int x = 0; x < width; ++x)
                for (int c = 0; c < 3; ++c) depth.at(x, y, c) = std::pow(renderer.depth().depth(x, y), 64.0f);
        const std::filesystem::path out_depth = dir / "lab05_benchmark_depth_buffer.png";
        write_png(out_depth, depth);
        std::printf("%s\n%s\n%s", out.string().c_str(), out_depth.string().c_str(), report.format().c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "demo_lab05: %s\n", e.what());
        return 1;
    }
}

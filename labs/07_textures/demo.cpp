// demo_lab07: the checker plane to the horizon rendered with every texture
// filter of the method table (your Lab 7), one PNG per filter:
// OUT_DIR/lab07_<filter>.png, with each filter's time and RMSE against the
// 16x16-supersampled reference printed.
//
//   demo_lab07 [OUT_DIR]        (default: the current directory)
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "07_textures/study.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/timer.hpp"

int main(int argc, char** argv) {
    using namespace rasterlab;
    using namespace rasterlab::lab7;
    try {
        const std::filesystem::path dir = argc > 1 ? argv[1] : ".";
        const study::Scene7 scene = study::checker_plane(640, 480);
        const study::Reference ref = study::reference(scene);
        write_png(dir / "lab07_reference.png", ref.image);
        study::FilterRenderer renderer(0);
        std::printf("%-12s %10s %10s\n", "filter", "ms", "RMSE");
        for (const FilterMethod& f : filters()) {
            const FilteredTexture tex(scene.texture, f, scene.wrap);
            RunReport report;
            Timer t;
            const ImageF& img = renderer.render(scene, tex, report);
            const double ms = t.ms();
            const std::filesystem::path out = dir / ("lab07_" + std::string(f.name) + ".png");
            write_png(out, img);
            std::printf("%-12s %10.2f %10.4f  %s\n", std::string(f.name).c_str(), ms, study::texture_rmse(img, ref),
                        out.string().c_str());
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "demo_lab07: %s\n", e.what());
        return 1;
    }
}

// demo_lab04: every antialiasing method of the table (your Lab 4) on the
// lab's three scenes; writes OUT_DIR/lab04_<scene>_<method>.png and the exact
// coverage OUT_DIR/lab04_<scene>_reference.png, and prints each method's RMSE
// and maximum error against it beside its median time (7 runs, 1 thread).
//
//   demo_lab04 [OUT_DIR]        (default: the current directory)
#include <cstdio>
#include <exception>
#include <filesystem>

#include "04_antialiasing/study.hpp"
#include "rasterlab/image_io.hpp"

int main(int argc, char** argv) {
    using namespace rasterlab;
    using namespace rasterlab::lab4;
    try {
        const std::filesystem::path dir = argc > 1 ? argv[1] : ".";
        const std::vector<AaScene> scenes = study_scenes(2);
        MethodRenderer<> renderer(1);
        for (const AaScene& s : scenes) {
            const std::vector<DrawCall> draws = s.draws();
            write_png(dir / ("lab04_" + s.name + "_reference.png"), scene_reference(s).image);
            for (const Method& m : methods()) {
                RunReport report;
                write_png(dir / ("lab04_" + s.name + "_" + std::string(m.name) + ".png"),
                          renderer.render(m, draws, s.width, s.height, s.background, s.cull, report));
            }
        }
        std::printf("%s", study_table(run_study(scenes, methods(), 1, 7)).c_str());
        std::printf("pictures: %s/lab04_<scene>_<method>.png\n", dir.string().c_str());
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "demo_lab04: %s\n", e.what());
        return 1;
    }
}

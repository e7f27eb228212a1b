// demo_lab08: the Lab 8 scene (a box and a card on the ground) with shadows
// from a directional, a spot and a point light (your Lab 8: the light's cameras,
// the projection, the bias and PCF), one PNG each: OUT_DIR/lab08_<light>.png,
// with the shadow passes' counters and times printed.
//
//   demo_lab08 [OUT_DIR]        (default: the current directory)
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "08_shadows/shadow_scene.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/timer.hpp"
#include "rasterlab/engine/counters.hpp"

int main(int argc, char** argv) {
    using namespace rasterlab;
    using namespace rasterlab::lab8;
    try {
        const std::filesystem::path dir = argc > 1 ? argv[1] : ".";
        struct Case {
            const char* name;
            Light::Type type;
        };
        std::printf("%-12s %8s %8s %12s %10s\n", "light", "passes", "colour", "stored", "ms");
        for (const Case c : {Case{"directional", Light::Type::directional}, Case{"spot", Light::Type::spot},
                             Case{"point", Light::Type::point}}) {
            const demo::Scene8 s = demo::make_scene(c.type, 640, 480);
            Timer t;
            const demo::RenderResult r = demo::render(s, 1024, {0.0005f, 0.01f, 0.05f}, 3);
            const double ms = t.ms();
            const std::filesystem::path out = dir / ("lab08_" + std::string(c.name) + ".png");
            write_png(out, r.image);
            std::printf("%-12s %8lld %8lld %12lld %10.1f  %s\n", c.name, r.report.count(counters::shadow_passes),
                        r.report.count(counters::shadow_colour_pixels_allocated), r.report.count(counters::shadow_fragments_stored), ms,
                        out.string().c_str());
        }
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "demo_lab08: %s\n", e.what());
        return 1;
    }
}

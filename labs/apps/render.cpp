// rasterlab_render: renders a glTF scene with the labs of the current build.
//
//   rasterlab_render SCENE.gltf|SCENE.glb -o OUT.png [options]
//   rasterlab_render --scene benchmark -o OUT.png [options]
//
// Options:
//   -o, --output FILE   the PNG to write (required)
//   --width W, --height H   image size (default 1920x1080, 1..16384)
//   --camera N          the file's camera N (default: the first placed camera,
//                       or a default view of the scene's bounds)
//   --threads N         worker threads (default: one per hardware thread)
//   --cull back|none    back-face culling (default back; counter-clockwise = front)
//   --explain           print the render plan (what runs, what was left out, why)
//   --stats             print the run report (stage times, counters)
//
// Bad options: one line naming the option and the reason, exit 2.
// Bad files (unreadable scene, unwritable output): one line naming the file, exit 1.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "03_rasterization/scene_draws.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/options.hpp"
#include "rasterlab/gltf.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/pipeline.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/report.hpp"

namespace {

using namespace rasterlab;

struct Args {
    std::string scene;  // a path, or "benchmark" with --scene
    bool procedural = false;
    std::string output;
    RenderOptions options;
    bool explain = false, stats = false;
};


Args parse(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        auto value = [&]() -> std::string_view {
            if (i + 1 >= argc) throw OptionError{fmt::format("{}: needs a value", arg)};
            return argv[++i];
        };
        if (arg == "-o" || arg == "--output") a.output = value();
        else if (arg == "--width") a.options.width = parse_int_option(arg, value(), 1, 16384);
        else if (arg == "--height") a.options.height = parse_int_option(arg, value(), 1, 16384);
        else if (arg == "--camera") a.options.camera = parse_int_option(arg, value(), 0, 1 << 20);
        else if (arg == "--threads") a.options.threads = parse_int_option(arg, value(), 1, 256);
        else if (arg == "--cull") {
            const std::string_view v = value();
            if (v == "back") a.options.cull = CullMode::back;
            else if (v == "none") a.options.cull = CullMode::none;
            else throw OptionError{fmt::format("--cull: '{}' is not one of back, none", v)};
        } else if (arg == "--scene") {
            const std::string_view v = value();
            if (v != "benchmark") throw OptionError{fmt::format("--scene: '{}' is not a procedural scene (known: benchmark)", v)};
            if (!a.scene.empty()) throw OptionError{"--scene: a scene file was given too"};
            a.scene = v;
            a.procedural = true;
        } else if (arg == "--explain") a.explain = true;
        else if (arg == "--stats") a.stats = true;
        else if (arg == "-h" || arg == "--help") throw OptionError{""};
        else if (!arg.empty() && arg[0] == '-') throw OptionError{fmt::format("{}: unknown option", arg)};
        else {
            if (!a.scene.empty()) throw OptionError{fmt::format("{}: only one scene may be given (already: {})", arg, a.scene)};
            a.scene = arg;
        }
    }
    if (a.scene.empty()) throw OptionError{"SCENE: no scene given (a .gltf/.glb file or --scene benchmark)"};
    if (a.output.empty()) throw OptionError{"-o: no output file given"};
    return a;
}

constexpr const char* kUsage =
    "usage: rasterlab_render SCENE.gltf|--scene benchmark -o OUT.png [--width W --height H --camera N\n"
    "                        --threads N --cull back|none --explain --stats]\n";

}  // namespace

int main(int argc, char** argv) {
    Args args;
    try {
        args = parse(argc, argv);
    } catch (const OptionError& e) {
        if (e.message.empty()) {
            std::fputs(kUsage, stdout);
            return 0;
        }
        std::fprintf(stderr, "rasterlab_render: %s (--help for usage)\n", e.message.c_str());
        return 2;
    }
    try {
        RunReport report;
        Scene scene;
        {
            ScopedStage stage(report, "load");
            scene = args.procedural ? make_benchmark_scene() : load_gltf(args.scene);
        }
        lab3::SceneView view;
        try {
            view = lab3::flatten_scene(scene, args.options.width, args.options.height, args.options.camera);
        } catch (const InputError& e) {
            if (e.where() == "--camera") {
                std::fprintf(stderr, "rasterlab_render: %s\n", e.what());
                return 2;
            }
            throw;
        }
        const RenderPlan plan = make_render_plan(scene, args.options, view.camera);
        record_left_out(plan, report);
        if (args.explain) std::fputs(plan.format().c_str(), stdout);

        Framebuffer fb(args.options.width, args.options.height);
        lab3::FlatRenderer renderer(args.options.threads);
        {
            ScopedStage stage(report, "clear");
            fb.clear({0.05f, 0.06f, 0.08f, 1.0f});
        }
        renderer.render(view.draws, args.options.cull, fb, report);
        {
            ScopedStage stage(report, "write png");
            write_png(args.output, fb.color());
        }
        if (args.stats) std::fputs(report.format().c_str(), stdout);
        return 0;
    } catch (const InputError& e) {
        std::fprintf(stderr, "rasterlab_render: %s\n", e.what());
        return 1;
    } catch (const NotImplemented& e) {
        std::fprintf(stderr, "rasterlab_render: %s (finish that lab function first)\n", e.what());
        return 3;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rasterlab_render: %s\n", e.what());
        return 1;
    }
}

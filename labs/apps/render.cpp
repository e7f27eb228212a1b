// rasterlab_render: renders a glTF scene with the labs of the current build
// (Labs 3-8): Lab 3 coverage, Lab 4 antialiasing, Lab 5 depth, Lab 6
// Blinn-Phong shading, Lab 7 textures, Lab 8 shadow maps. The frame is
// scene_render.hpp (shared with test_render_plan). The scene -> shaders glue is
// scene_shading.hpp; what runs and what is left out is the render plan
// (--explain; common/src/pipeline.cpp).
//
// Depth: the plan decides whether the scene needs a depth buffer
// (scene_depth_need: not for a single triangle or a flat scene of
// non-overlapping triangles in one plane). With one, every method depth-tests
// with Lab 5's z-buffer (one depth per sample for SSAA/MSAA; MSAA shades once
// per pixel); without one none is allocated ("depth buffer allocations" 0).
//
// Shading: Blinn-Phong from each glTF material (lab6::material_from_gltf, with
// metals given a diffuse share so that their form shows: apps::render_material), lit
// by the KHR_lights_punctual lights the node tree places, or, when it places
// none, a headlight (directional, 1 lux along the gaze); ambient 0.1 always.
// KHR_materials_unlit materials are drawn with their base colour. Base-colour
// textures are sRGB-decoded and multiply the base colour (also when lit).
// glTF normalTexture (+ scale) bends the normal with --shading phong (tangents
// from the file's TANGENT or computed, only for those materials). Shadows:
// Lab 8's shadow maps (scene_shadows.hpp). Features the loader ignores are
// named in one warning line on stderr; the rest is drawn.
//
//   rasterlab_render SCENE.gltf|SCENE.glb -o OUT.png|OUT.exr [options]
//   rasterlab_render --scene benchmark -o OUT.png [options]
//
// Options:
//   -o, --output FILE   the picture to write: .png (8-bit, sRGB-encoded) or .exr
//                       (float, linear) (required)
//   --linear            PNG: write linear values clamped to [0, 1], no sRGB curve
//                       (alias --linear-output)
//   --width W, --height H   image size (default 1920x1080, 1..16384)
//   --camera N          the file's camera N (default: the first placed camera,
//                       or a default view of the scene's bounds)
//   --eye X,Y,Z --target X,Y,Z [--up X,Y,Z --fov DEG --near N --far F]
//                       an explicit perspective camera at eye looking at target
//                       (up default 0,1,0; vertical field of view default 45
//                       degrees; near and far plane distances, both or neither:
//                       default fitted to the scene's bounds). rasterlab_view
//                       reports its orbit camera with these options.
//   --threads N         worker threads (default: one per hardware thread)
//   --cull back|none    back-face culling (default: back, or none when a drawn
//                       material is double-sided; counter-clockwise = front)
//   --aa METHOD         antialiasing (Lab 4's method table): none (default), ssaa4,
//                       ssaa16, ssaa-rgss4, msaa4, fxaa, taa8
//   --shading MODE      phong (default), gouraud, flat (Lab 6's frequencies) or
//                       unlit (base colour x texture, no lighting)
//   --filter NAME       texture filter for every texture (Lab 7's table): nearest,
//                       bilinear, bicubic, mip-nearest, trilinear, ripmap, sat, ewa
//                       (default: from each glTF sampler's min filter)
//   --shadows none|hard|pcfN   Lab 8's shadow maps (N odd, 1..7: PCF NxN; pcf1 = hard).
//                       Default hard: one depth-only pass per light the scene places whose
//                       light frustum contains a visible lit receiver (the headlight casts
//                       none; scene_shadows.hpp states the rule); not with --shading gouraud
//   --shadow-res N      shadow map side, 1..8192 (default 2048)
//   --tone-map clamp|reinhard   HDR to display (Lab 6's to_display; default clamp)
//   --background R,G,B  the clear colour, linear, each in [0, 1] (default 0.05,0.06,0.08)
//   --env FILE|DIR      an environment map as the background (Lab 7's envmap.hpp): a
//                       lat-long EXR/HDR/PNG file, or a directory of six cube faces
//                       px nx py ny pz nz (.exr, .hdr or .png); bad files: exit 1.
//                       Perfect mirrors (metallic 1, roughness 0) reflect it.
//   --explain           print the render plan (what runs, what was left out, why)
//   --stats             print the run report (stage times, counters)
//   --plan-json FILE    after the render, write {"plan": RenderPlan::to_json(),
//                       "report": RunReport::to_json()} to FILE (FILE.tmp, then
//                       renamed): the plan's entries and the counters by their C++
//                       id, for tests (labs/apps/check_plan.py). Unwritable: exit 1.
//
// Bad options: one line naming the option and the reason, exit 2.
// Bad files (unreadable scene, bad light, unwritable output): one line naming
// the file, exit 1. An unfinished lab function: exit 3.
#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "03_rasterization/scene_draws.hpp"
#include "04_antialiasing/methods.hpp"
#include "05_visibility/render_scene.hpp"
#include "apps/render_args.hpp"
#include "apps/scene_render.hpp"
#include "apps/scene_shading.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/gltf.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/options.hpp"
#include "rasterlab/engine/render_plan.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/report.hpp"

namespace {

using namespace rasterlab;

constexpr const char* kUsage =
    "usage: rasterlab_render SCENE.gltf|--scene benchmark -o OUT.png|OUT.exr [--width W --height H --camera N\n"
    "                        --eye X,Y,Z --target X,Y,Z --up X,Y,Z --fov DEG --near N --far F\n"
    "                        --threads N --cull back|none --aa METHOD --shading MODE --filter NAME\n"
    "                        --shadows none|hard|pcf1|pcf3|pcf5|pcf7 --shadow-res N\n"
    "                        --tone-map clamp|reinhard --linear --background R,G,B --env FILE|DIR\n"
    "                        --explain --stats --plan-json FILE]\n"
    "  --aa: none, ssaa4, ssaa16, ssaa-rgss4, msaa4, fxaa, taa8 (Lab 4's methods)\n"
    "  --shading: phong (default), gouraud, flat, unlit (Lab 6)\n"
    "  --filter: nearest, bilinear, bicubic, mip-nearest, trilinear, ripmap, sat, ewa (Lab 7;\n"
    "            default: each glTF sampler's min filter)\n"
    "  --plan-json FILE: write the render plan and the run report (counters by id) as JSON\n";

// Writes `text` to `path` atomically (path.tmp, then renamed over path); an
// InputError naming the file when it cannot.
void write_file_atomically(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp";
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f)
        throw InputError(path, fmt::format("cannot write the plan (--plan-json): {} ({})", std::strerror(errno), tmp));
    const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
    const bool closed = std::fclose(f) == 0;
    std::error_code ec;
    if (!written || !closed) {
        std::filesystem::remove(tmp, ec);
        throw InputError(path, fmt::format("cannot write the plan (--plan-json): write error ({})", tmp));
    }
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::error_code ignored;
        std::filesystem::remove(tmp, ignored);
        throw InputError(path, fmt::format("cannot write the plan (--plan-json): {}", ec.message()));
    }
}

}  // namespace

int main(int argc, char** argv) {
    apps::RenderArgs args;
    try {
        args = apps::parse_render_args(argc, argv);
    } catch (const OptionError& e) {
        if (e.message.empty()) {
            std::fputs(kUsage, stdout);
            return 0;
        }
        std::fprintf(stderr, "rasterlab_render: %s (--help for usage)\n", e.message.c_str());
        return 2;
    }
    try {
        RunReport load_report;
        Scene scene;
        {
            ScopedStage stage(load_report, "load");
            scene = args.procedural ? make_benchmark_scene() : load_gltf(args.scene);
        }
        // Features of the file the loader ignores: the picture is the rest of the
        // file (e.g. the rest pose of a skin), so say so once, on stderr.
        if (!scene.unsupported.empty()) {
            std::string list;
            for (const std::string& u : scene.unsupported) list += (list.empty() ? "" : ", ") + u;
            std::fprintf(stderr, "rasterlab_render: %s: warning: not supported, ignored (the rest is drawn): %s\n",
                         args.procedural ? "--scene benchmark" : args.scene.c_str(), list.c_str());
        }
        apps::RenderRequest rq = apps::make_request(args, args.procedural ? "--scene benchmark" : args.scene);
        rq.write_pass = args.exr ? "write: OpenEXR float32, linear"
                                 : (args.linear ? "write: PNG 8-bit, linear (clamped to [0, 1], no sRGB curve; --linear)"
                                                : "write: PNG 8-bit, sRGB-encoded");
        apps::RenderResult result;
        try {
            result = apps::render_scene(scene, rq, std::move(load_report));
        } catch (const InputError& e) {
            if (e.where() == "--camera" || e.where() == "--eye") {
                std::fprintf(stderr, "rasterlab_render: %s\n", e.what());
                return 2;
            }
            throw;
        }
        RunReport& report = result.report;
        if (args.explain) std::fputs(result.plan.format().c_str(), stdout);
        const ImageF& image = result.image;
        {
            ScopedStage stage(report, args.exr ? "write exr" : "write png");
            if (args.exr) write_exr(args.output, image);
            else write_png(args.output, image, PngOptions{8, args.linear ? Encoding::linear : Encoding::srgb});
        }
        if (args.stats) std::fputs(report.format().c_str(), stdout);
        if (!args.plan_json.empty())
            write_file_atomically(args.plan_json,
                                  "{\"plan\":" + result.plan.to_json() + ",\"report\":" + report.to_json() + "}\n");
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

#pragma once
// rasterlab_render's options, parsed in ONE place for the two programs that
// take them: rasterlab_render (its command line) and rasterlab_view (its
// command line, and every frame the page asks for: the page's panel sends the
// same options, checked by the same rules, refused with the same one-line
// reasons). Not a lab file.
//
// The explicit camera (--eye, --target, --up, --fov, --near, --far) is how the
// view's orbit camera is written down: the page reports it with these options,
// and `./lab render ... --eye … --target …` draws the same frame.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "03_rasterization/scene_draws.hpp"
#include "04_antialiasing/methods.hpp"
#include "apps/scene_render.hpp"
#include "apps/scene_shading.hpp"
#include "apps/scene_shadows.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/options.hpp"

namespace rasterlab::apps {

// render: rasterlab_render's command line (a scene, -o, --explain, ...).
// view: the options of one frame of rasterlab_view (its scene is fixed, it always
// explains and counts, and it writes no file).
enum class ArgsMode { render, view };

struct RenderArgs {
    std::string scene;  // a path, or "benchmark" with --scene
    bool procedural = false;
    std::string output;
    bool exr = false, linear = false, cull_given = false;
    RenderOptions options;
    lab4::Method method = lab4::find_method("none");
    ShadingOptions shading;
    ShadowOptions shadows;
    std::string env;
    glm::vec4 background{0.05f, 0.06f, 0.08f, 1.0f};  // linear
    bool explain = false, stats = false;
    std::string plan_json;  // --plan-json FILE: the plan and the run report as JSON (empty: not written)
    // An explicit camera (--eye and --target given); near = far = 0: fitted to the scene's bounds.
    std::optional<lab3::LookAt> look_at;
    std::string camera_text;  // the explicit camera's options, as given ("--eye 1,2,3 --target 0,0,0 ...")
};

namespace detail {

inline std::string lower(std::string_view s) {
    std::string r(s);
    for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return r;
}

// A finite number (the whole text), or nullopt.
inline std::optional<double> parse_number(std::string_view text) {
    const std::string s(text);
    if (s.empty() || std::isspace(static_cast<unsigned char>(s[0]))) return std::nullopt;
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    if (end != s.c_str() + s.size() || !std::isfinite(v)) return std::nullopt;
    return v;
}

// N comma-separated finite numbers.
inline std::optional<std::vector<double>> parse_numbers(std::string_view text, int n) {
    std::vector<double> out;
    std::size_t start = 0;
    for (int k = 0; k < n; ++k) {
        const std::size_t comma = k < n - 1 ? text.find(',', start) : text.size();
        if (comma == std::string_view::npos) return std::nullopt;
        const auto v = parse_number(text.substr(start, comma - start));
        if (!v) return std::nullopt;
        out.push_back(*v);
        start = comma + 1;
    }
    return out;
}

inline glm::vec3 parse_point(std::string_view opt, std::string_view text) {
    const auto v = parse_numbers(text, 3);
    if (!v) throw OptionError{fmt::format("{}: '{}' is not X,Y,Z (three finite numbers)", opt, text)};
    return glm::vec3(static_cast<float>((*v)[0]), static_cast<float>((*v)[1]), static_cast<float>((*v)[2]));
}

inline float parse_positive(std::string_view opt, std::string_view text) {
    const auto v = parse_number(text);
    if (!v || !(*v > 0.0) || !std::isfinite(static_cast<float>(*v)) || static_cast<float>(*v) <= 0.0f)
        throw OptionError{fmt::format("{}: '{}' is not a positive number", opt, text)};
    return static_cast<float>(*v);
}

// --background R,G,B: three finite numbers in [0, 1] (linear).
inline glm::vec4 parse_background(std::string_view text) {
    const auto v = parse_numbers(text, 3);
    if (v && (*v)[0] >= 0.0 && (*v)[0] <= 1.0 && (*v)[1] >= 0.0 && (*v)[1] <= 1.0 && (*v)[2] >= 0.0 && (*v)[2] <= 1.0)
        return glm::vec4(static_cast<float>((*v)[0]), static_cast<float>((*v)[1]), static_cast<float>((*v)[2]), 1.0f);
    throw OptionError{fmt::format("--background: '{}' is not R,G,B with each in [0, 1] (linear)", text)};
}

}  // namespace detail

// Parses `args` (no program name). A bad option is an OptionError naming it and
// the reason; -h/--help is an OptionError with an empty message.
inline RenderArgs parse_render_args(std::span<const std::string> args, ArgsMode mode = ArgsMode::render) {
    RenderArgs a;
    // The explicit camera, as given (checked together at the end).
    std::optional<std::string> eye, target, up, fov, znear, zfar;
    const std::size_t n = args.size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::string_view arg = args[i];
        auto value = [&]() -> std::string_view {
            if (i + 1 >= n) throw OptionError{fmt::format("{}: needs a value", arg)};
            return args[++i];
        };
        // A lab's table lookup (InputError naming the option) as a bad option.
        auto lookup = [](auto&& find) {
            try {
                return find();
            } catch (const InputError& e) {
                throw OptionError{e.what()};
            }
        };
        auto render_only = [&] {
            if (mode == ArgsMode::view)
                throw OptionError{fmt::format("{}: not an option of a frame of the view (its scene is fixed; it always "
                                              "shows the plan and the counters; the screenshot button writes the PNG)",
                                              arg)};
        };
        auto once = [&](std::optional<std::string>& slot) {
            const std::string_view v = value();
            if (slot) throw OptionError{fmt::format("{}: given twice", arg)};
            slot = std::string(v);
        };
        if (arg == "-o" || arg == "--output") render_only(), a.output = value();
        else if (arg == "--width") a.options.width = parse_int_option(arg, value(), 1, 16384);
        else if (arg == "--height") a.options.height = parse_int_option(arg, value(), 1, 16384);
        else if (arg == "--camera") a.options.camera = parse_int_option(arg, value(), 0, 1 << 20);
        else if (arg == "--threads") a.options.threads = parse_int_option(arg, value(), 1, 256);
        else if (arg == "--cull") {
            const std::string_view v = value();
            if (v == "back") a.options.cull = CullMode::back;
            else if (v == "none") a.options.cull = CullMode::none;
            else throw OptionError{fmt::format("--cull: '{}' is not one of back, none", v)};
            a.cull_given = true;
        } else if (arg == "--aa") {
            const std::string_view v = value();
            a.method = lookup([&] { return lab4::find_method(v, "--aa"); });
        } else if (arg == "--filter") {
            const std::string_view v = value();
            a.shading.filter = lookup([&] { return &lab7::find_filter(v, "--filter"); });
        } else if (arg == "--shading") {
            const std::string_view v = value();
            if (v == "phong") a.shading.lighting = Lighting::phong;
            else if (v == "gouraud") a.shading.lighting = Lighting::gouraud;
            else if (v == "flat") a.shading.lighting = Lighting::flat;
            else if (v == "unlit") a.shading.lighting = Lighting::unlit;
            else throw OptionError{fmt::format("--shading: '{}' is not one of phong, gouraud, flat, unlit", v)};
        } else if (arg == "--tone-map" || arg == "--tonemap") {
            const std::string_view v = value();
            if (v == "clamp") a.shading.tone = lab6::ToneMap::clamp;
            else if (v == "reinhard") a.shading.tone = lab6::ToneMap::reinhard;
            else throw OptionError{fmt::format("{}: '{}' is not one of clamp, reinhard", arg, v)};
        } else if (arg == "--shadows") {
            const std::string_view v = value();
            lookup([&] {
                parse_shadows(v, a.shadows);
                return 0;
            });
        } else if (arg == "--shadow-res")
            a.shadows.resolution = parse_int_option(arg, value(), 1, kMaxShadowResolution);
        else if (arg == "--linear" || arg == "--linear-output") render_only(), a.linear = true;
        else if (arg == "--background") a.background = detail::parse_background(value());
        else if (arg == "--env") {
            a.env = value();
            if (a.env.empty()) throw OptionError{"--env: needs a file (lat-long EXR/HDR/PNG) or a directory (six cube faces)"};
        } else if (arg == "--eye") once(eye);
        else if (arg == "--target") once(target);
        else if (arg == "--up") once(up);
        else if (arg == "--fov") once(fov);
        else if (arg == "--near") once(znear);
        else if (arg == "--far") once(zfar);
        else if (arg == "--scene") {
            render_only();
            const std::string_view v = value();
            if (v != "benchmark") throw OptionError{fmt::format("--scene: '{}' is not a procedural scene (known: benchmark)", v)};
            if (!a.scene.empty()) throw OptionError{"--scene: a scene file was given too"};
            a.scene = v;
            a.procedural = true;
        } else if (arg == "--explain") render_only(), a.explain = true;
        else if (arg == "--stats") render_only(), a.stats = true;
        else if (arg == "--plan-json") {
            render_only();
            a.plan_json = value();
            if (a.plan_json.empty()) throw OptionError{"--plan-json: needs a file name"};
        }
        else if (arg == "-h" || arg == "--help") throw OptionError{""};
        else if (!arg.empty() && arg[0] == '-') throw OptionError{fmt::format("{}: unknown option", arg)};
        else {
            render_only();
            if (!a.scene.empty()) throw OptionError{fmt::format("{}: only one scene may be given (already: {})", arg, a.scene)};
            a.scene = arg;
        }
    }

    // The explicit camera: --eye and --target together; the others only with them.
    if (eye || target) {
        if (!eye) throw OptionError{"--target: needs --eye too (an explicit camera)"};
        if (!target) throw OptionError{"--eye: needs --target too (an explicit camera)"};
        if (a.options.camera >= 0) throw OptionError{"--camera: not with --eye and --target (an explicit camera)"};
        lab3::LookAt c;
        c.eye = detail::parse_point("--eye", *eye);
        c.target = detail::parse_point("--target", *target);
        if (up) c.up = detail::parse_point("--up", *up);
        const glm::dvec3 gaze = glm::dvec3(c.target) - glm::dvec3(c.eye);
        if (!(glm::length(gaze) > 0.0)) throw OptionError{fmt::format("--target: '{}' is the same point as --eye", *target)};
        const double up_len = glm::length(glm::dvec3(c.up));
        if (!(up_len > 0.0)) throw OptionError{fmt::format("--up: '{}' has no direction", *up)};
        if (glm::length(glm::cross(glm::normalize(gaze), glm::dvec3(c.up) / up_len)) < 1e-6)
            throw OptionError{fmt::format("--up: '{}' is parallel to the view direction (--target minus --eye)",
                                          up ? *up : std::string("0,1,0 (the default)"))};
        if (fov) {
            const auto deg = detail::parse_number(*fov);
            if (!deg || !(*deg > 0.0 && *deg < 180.0))
                throw OptionError{fmt::format("--fov: '{}' is not a vertical field of view in degrees, 0 < fov < 180", *fov)};
            c.fovy = static_cast<float>(*deg * 3.14159265358979323846 / 180.0);
        }
        if (znear || zfar) {
            if (!znear) throw OptionError{"--far: needs --near too"};
            if (!zfar) throw OptionError{"--near: needs --far too"};
            c.znear = detail::parse_positive("--near", *znear);
            c.zfar = detail::parse_positive("--far", *zfar);
            if (!(c.zfar > c.znear)) throw OptionError{fmt::format("--far: {} is not beyond --near {}", *zfar, *znear)};
        } else {
            c.znear = c.zfar = 0.0f;  // fitted to the scene (render_scene)
        }
        a.look_at = c;
        a.camera_text = fmt::format("--eye {} --target {}", *eye, *target);
        if (up) a.camera_text += fmt::format(" --up {}", *up);
        if (fov) a.camera_text += fmt::format(" --fov {}", *fov);
        if (znear) a.camera_text += fmt::format(" --near {} --far {}", *znear, *zfar);
    } else {
        for (const auto& [name, slot] : {std::pair{"--up", &up}, std::pair{"--fov", &fov}, std::pair{"--near", &znear},
                                         std::pair{"--far", &zfar}})
            if (*slot) throw OptionError{fmt::format("{}: only with --eye and --target (an explicit camera)", name)};
    }

    if (mode == ArgsMode::view) return a;
    if (a.scene.empty()) throw OptionError{"SCENE: no scene given (a .gltf/.glb file or --scene benchmark)"};
    if (a.output.empty()) throw OptionError{"-o: no output file given"};
    const std::string ext = detail::lower(std::filesystem::path(a.output).extension().string());
    if (ext != ".png" && ext != ".exr") throw OptionError{fmt::format("-o: '{}' must end in .png or .exr", a.output)};
    a.exr = ext == ".exr";
    return a;
}

inline RenderArgs parse_render_args(int argc, char** argv) {
    std::vector<std::string> v;
    for (int i = 1; i < argc; ++i) v.emplace_back(argv[i]);
    return parse_render_args(v, ArgsMode::render);
}

// The request render_scene takes (scene_name: for error messages and the plan).
inline RenderRequest make_request(const RenderArgs& a, const std::string& scene_name) {
    RenderRequest rq;
    rq.options = a.options;
    set_method(rq, a.method);
    rq.shading = a.shading;
    rq.shadows = a.shadows;
    rq.env = a.env;
    rq.background = a.background;
    rq.cull_given = a.cull_given;
    rq.scene_name = scene_name;
    rq.look_at = a.look_at;
    rq.look_at_text = a.camera_text;
    return rq;
}

}  // namespace rasterlab::apps

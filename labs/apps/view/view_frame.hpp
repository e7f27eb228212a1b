#pragma once
// rasterlab_view's frame, in the worker process: the page's options (parsed by
// rasterlab_render's own parser, render_args.hpp) → the render plan and the
// picture (scene_render.hpp, the labs of the build) or a debug view
// (debug_views.hpp), as JSON for the page and PNG bytes. Not a lab file.
//
// Unfinished labs are a message, not a failure. The renderer already probes
// Labs 6-8 before a frame (lab_probes.hpp, scene_shadows.hpp) and draws without
// an unfinished one, saying so in the plan; a lab function that throws
// NotImplemented in the middle of a frame anyway is caught here and the frame
// is drawn again with that lab's part left out, the lower labs' path:
//   Lab 8 → no shadows; Lab 7 → base colour (no textures, normal maps or
//   environment); Lab 6 → flat colour (unlit); Lab 5 → no depth test (and no
//   shadow pass, which runs on Lab 5's z-buffer); Lab 4 → Lab 3's flat renderer
//   (one sample per pixel, flat colour, no depth test); Lab 3 or lower → nothing
//   can be drawn (the background).
// Each becomes a message naming the missing function:
//   "Lab 6: `blinn_phong` not implemented yet: flat colour (the base colour, unlit)".
#include <algorithm>
#include <chrono>
#include <regex>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "apps/lab_probes.hpp"
#include "apps/render_args.hpp"
#include "apps/scene_render.hpp"
#include "apps/view/debug_views.hpp"
#include "apps/view/protocol.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/options.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/scene.hpp"
#include "rasterlab/engine/counters.hpp"
#include "rasterlab/timer.hpp"

namespace rasterlab::view {

// One frame's options: rasterlab_render's (a frame of the view: ArgsMode::view)
// and the view's own (--debug VIEW, --pixel X,Y for the coverage view, --light N
// for the shadow-map view).
struct FrameArgs {
    apps::RenderArgs render;
    std::string debug = "final";
    glm::ivec2 pixel{-1, -1};
    int light = -1;
};

inline FrameArgs parse_frame_args(std::span<const std::string> args) {
    FrameArgs fa;
    std::vector<std::string> rest;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool own = a == "--debug" || a == "--pixel" || a == "--light";
        if (!own) {  // every option of a frame takes one value: keep the pair together
            rest.push_back(a);
            if (i + 1 < args.size()) rest.push_back(args[++i]);
            continue;
        }
        if (i + 1 >= args.size()) throw OptionError{fmt::format("{}: needs a value", a)};
        const std::string& v = args[++i];
        if (a == "--debug") {
            if (!find_debug_view(v)) {
                std::string known;
                for (const DebugView& d : kDebugViews) known += (known.empty() ? "" : ", ") + std::string(d.name);
                throw OptionError{fmt::format("--debug: '{}' is not a debug view (known: {})", v, known)};
            }
            fa.debug = v;
        } else if (a == "--pixel") {
            const std::size_t comma = v.find(',');
            if (comma == std::string::npos) throw OptionError{fmt::format("--pixel: '{}' is not X,Y", v)};
            fa.pixel.x = parse_int_option("--pixel", std::string_view(v).substr(0, comma), 0, 16383);
            fa.pixel.y = parse_int_option("--pixel", std::string_view(v).substr(comma + 1), 0, 16383);
        } else {
            fa.light = parse_int_option("--light", v, 0, 1 << 20);
        }
    }
    fa.render = apps::parse_render_args(rest, apps::ArgsMode::view);
    if (fa.pixel.x >= fa.render.options.width || fa.pixel.y >= fa.render.options.height)
        throw OptionError{fmt::format("--pixel: ({}, {}) is outside the {}x{} frame", fa.pixel.x, fa.pixel.y,
                                      fa.render.options.width, fa.render.options.height)};
    return fa;
}

// A lab the frame was drawn without, and what was drawn instead.
struct Fallback {
    int lab = 0;
    std::string function;  // as the NotImplemented names it
    std::string instead;
    std::string text() const { return fmt::format("Lab {}: `{}` not implemented yet: {}", lab, function, instead); }
};

inline const char* instead_of(int lab) {
    switch (lab) {
        case 8: return "no shadows";
        case 7: return "base colour only: no textures, normal maps or environment map";
        case 6: return "flat colour (the base colour, unlit)";
        case 5: return "no depth test: the triangles are drawn in submission order, so hidden surfaces may show";
        case 4: return "flat colour, one sample per pixel, no depth test (Lab 3's renderer; Lab 4's sample renderer draws "
                       "everything else)";
        default: return "nothing can be drawn (Labs 1-3 place and cover every triangle): the background only";
    }
}

// "lab 6: blinn_phong is not implemented ..." (the probes' and NotImplemented's text) → lab, function.
inline bool parse_unfinished(const std::string& text, int& lab, std::string& function) {
    static const std::regex re(R"(lab (\d+): (.+?)(?: is not implemented|$))");
    std::smatch m;
    if (!std::regex_search(text, m, re)) return false;
    lab = std::stoi(m[1].str());
    function = m[2].str();
    return true;
}

// What the scene offers the panel (static: from the file, before any option).
struct SceneFacts {
    bool lit_materials = false;    // a primitive whose material is not KHR_materials_unlit
    bool base_textures = false;    // a material with a base-colour texture on a primitive with uvs
    bool placed_lights = false;
    std::size_t triangles = 0;
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
};

inline SceneFacts scene_facts(const Scene& s) {
    SceneFacts f;
    for (const Mesh& m : s.meshes)
        for (const Primitive& p : m.primitives) {
            const Material* mat = p.material >= 0 ? &s.materials[static_cast<std::size_t>(p.material)] : nullptr;
            f.lit_materials = f.lit_materials || !mat || !mat->unlit;
            f.base_textures = f.base_textures || (mat && mat->base_color_texture >= 0 && !p.uvs.empty());
        }
    for (const Node& n : s.nodes) f.placed_lights = f.placed_lights || n.light >= 0;
    f.triangles = triangle_count(s);
    apps::world_bounds(s, f.centre, f.radius);
    if (!(f.radius > 0.0f)) f.radius = 1.0f;
    return f;
}

// One control of the page's panel: whether the render plan says it matters for
// this scene and these options, and why not.
struct Control {
    const char* name;
    bool relevant;
    std::string why;
};

inline std::string left_out_reason(const RenderPlan& p, std::string_view prefix) {
    for (const auto& [what, why] : p.left_out)
        if (what.rfind(prefix, 0) == 0) return what + ": " + why;
    return "";
}

inline std::vector<Control> controls_of(const apps::PreparedFrame& f, const SceneFacts& facts) {
    std::vector<Control> c;
    const RenderPlan& p = f.plan;
    bool textured = false;
    for (const auto& t : f.shading.textures) textured = textured || t != nullptr;
    c.push_back({"aa", true, ""});
    c.push_back({"cull", true, ""});
    c.push_back({"shading", facts.lit_materials,
                 facts.lit_materials ? "" : "every material is unlit (KHR_materials_unlit): nothing to shade"});
    c.push_back({"tone-map", f.shading.any_lit, f.shading.any_lit ? "" : left_out_reason(p, "lights")});
    std::string why_filter;
    if (!textured) {
        why_filter = !facts.base_textures ? "no material has a base-colour texture (and uvs): nothing is filtered"
                                          : left_out_reason(p, "base-colour texture");
        if (why_filter.empty()) why_filter = "no drawn material samples a texture with these options";
    }
    c.push_back({"filter", textured, why_filter});
    const bool shadows = f.shadows.active || left_out_reason(p, "shadow pass") == "shadow pass: --shadows none";
    std::string why_shadows;
    if (!shadows) {
        why_shadows = left_out_reason(p, "shadow pass");
        if (why_shadows.empty()) why_shadows = f.shading.any_lit ? "no light of the scene needs a shadow pass" : left_out_reason(p, "lights");
        if (why_shadows.empty()) why_shadows = "nothing is lit";
    }
    c.push_back({"shadows", shadows, why_shadows});
    c.push_back({"shadow-res", f.shadows.active, f.shadows.active ? "" : (shadows ? "--shadows none" : why_shadows)});
    c.push_back({"env", true, ""});
    c.push_back({"background", f.rq.env.empty(), f.rq.env.empty() ? "" : "--env: the environment map is the background"});
    c.push_back({"threads", true, ""});
    c.push_back({"size", true, ""});
    // Debug views that have something to show.
    c.push_back({"debug:normals", f.shading.any_lit, f.shading.any_lit ? "" : "nothing is lit: no draw has normals"});
    c.push_back({"debug:uv", textured, textured ? "" : "no drawn material samples a texture: no uv is interpolated"});
    c.push_back({"debug:mip", textured, textured ? "" : "no drawn material samples a texture: no level of detail"});
    c.push_back({"debug:shadow-map", f.shadows.active, f.shadows.active ? "" : why_shadows.empty() ? "--shadows none" : why_shadows});
    return c;
}

// What the worker answers for one frame.
struct FrameOutput {
    std::string status = "ok";  // protocol.hpp's statuses
    std::string json;           // the JSON object
    std::vector<unsigned char> png;
};

inline std::string error_json(const std::string& message) {
    return "{\"error\":" + json_string(message) + "}";
}

// Draws one frame of `scene` for `args` (the page's options): the final picture,
// or a debug view; never lets NotImplemented out (a message instead).
// What the worker keeps between frames of its one scene (textures prepared for
// a filter, shadow maps): the same bits as drawing them again.
struct FrameCache {
    apps::TextureCache textures;
    apps::ShadowCache shadows;
};

inline FrameOutput draw_frame(const Scene& scene, const SceneFacts& facts, const std::string& scene_name,
                              std::span<const std::string> args, FrameCache* cache = nullptr, bool screenshot = false) {
    using Ms = std::chrono::duration<double, std::milli>;
    const auto t0 = Clock::now();
    const double cpu0 = process_cpu_ms();  // the worker's CPU time (all threads): a frame's cost whatever else runs
    FrameOutput out;
    FrameArgs fa;
    try {
        fa = parse_frame_args(args);
    } catch (const OptionError& e) {
        out.status = "option";
        out.json = error_json(e.message.empty() ? std::string("--help is not an option of a frame") : e.message);
        return out;
    }
    apps::RenderRequest rq = apps::make_request(fa.render, scene_name);
    if (cache) rq.shading.cache = &cache->textures, rq.shadows.cache = &cache->shadows;
    // The page's frames: a quick PNG (stored, not deflated: over the loopback the bytes cost
    // less than compressing them; the same pixels as ./lab render's file);
    // a screenshot: the bytes ./lab render writes (its encoder's default settings).
    const bool quick_png = !screenshot;
    if (screenshot) fa.debug = "final";
    std::vector<Fallback> fallbacks;
    std::set<int> applied;
    // (A message for the same function again: the later, lower path replaces it.)
    auto add_fallback = [&](int lab, const std::string& fn, const std::string& instead, bool replace) {
        for (Fallback& f : fallbacks)
            if (f.lab == lab && f.function == fn) {
                if (replace) f.instead = instead;
                return;
            }
        fallbacks.push_back({lab, fn, instead});
    };
    // Leaves lab `lab`'s part out of the next attempt (the same lab again: the next
    // lower path). Returns the path's lab, or 0 when nothing is left to leave out.
    auto degrade = [&](int lab, const std::string& reason) {
        while (lab > 3 && applied.count(lab)) --lab;
        if (lab <= 3) return 0;
        applied.insert(lab);
        switch (lab) {
            case 8: rq.shadows.lab8_unavailable = reason; break;
            case 7:
                rq.shading.lab7_unavailable = rq.shading.bump_unavailable = reason;
                rq.env.clear();
                break;
            case 6: rq.shading.lab6_unavailable = reason; break;
            case 5:
                rq.options.depth_unavailable = reason + ": no depth test, drawn in submission order";
                rq.shadows.lab8_unavailable = reason + " (the shadow pass runs on Lab 5's z-buffer)";
                break;
            default:  // 4: everything Lab 4's sample renderer draws goes; Lab 3's flat renderer is left
                apps::set_method(rq, lab4::find_method("none"));
                rq.options.depth_unavailable = reason + ": Lab 5's z-buffer runs in Lab 4's sample renderer";
                rq.shading.lab6_unavailable = rq.shading.lab7_unavailable = rq.shading.bump_unavailable = reason;
                rq.shadows.lab8_unavailable = reason;
                rq.env.clear();
                break;
        }
        return lab;
    };

    ImageF image;
    RunReport report;
    RenderPlan plan;
    DebugInfo info;
    std::string debug_note;
    bool drawn = false, nothing = false;
    std::vector<Control> controls;
    std::string render_error;
    for (int attempt = 0; attempt < 12 && !drawn && !nothing; ++attempt) {
        report = RunReport{};
        image = ImageF();
        info = DebugInfo{};
        debug_note.clear();
        try {
            apps::PreparedFrame f;
            prepare_frame(scene, rq, report, f);
            plan = f.plan;
            controls = controls_of(f, facts);
            if (fa.debug != "final") {
                try {
                    image = draw_debug_view(fa.debug, f, fa.pixel, fa.light, report, info);
                    if (image.width() == 0) debug_note = fmt::format("no {} to show: {}", fa.debug,
                                                                     !info.legend.empty() ? info.legend
                                                                     : left_out_reason(plan, "shadow pass").empty()
                                                                         ? std::string("nothing is lit")
                                                                         : left_out_reason(plan, "shadow pass"));
                } catch (const NotImplemented& e) {
                    int lab = 0;
                    std::string fn;
                    parse_unfinished(e.what(), lab, fn);
                    debug_note = fmt::format("Lab {}: `{}` not implemented yet: the {} view needs it; the picture instead",
                                             lab, fn, fa.debug);
                    image = ImageF();
                }
            }
            if (image.width() == 0) {
                image = apps::detail::render_shaded(f.plan, f.rq, f.view.draws, report, f.shading, f.shadows, f.env_or_null());
                apps::finish_frame(f, image, report);
                if (fa.debug != "final" && debug_note.empty()) debug_note = "the picture";
            }
            drawn = true;
        } catch (const NotImplemented& e) {
            const std::string reason = apps::detail::unfinished(e);
            int lab = 0;
            std::string fn;
            if (!parse_unfinished(e.what(), lab, fn)) lab = 0, fn = e.what();
            const int path = degrade(lab, reason);
            add_fallback(lab, fn, instead_of(path), true);
            nothing = path == 0;
        } catch (const InputError& e) {
            out.status = e.where() == "--camera" || e.where() == "--eye" ? "option" : "input";
            out.json = error_json(e.what());
            return out;
        } catch (const std::exception& e) {
            render_error = e.what();
            break;
        }
    }
    if (!render_error.empty()) {
        out.status = "failed";
        out.json = error_json(fmt::format("the frame failed: {}", render_error));
        return out;
    }
    if (!drawn) {  // nothing can be drawn: the background, and the message
        image = ImageF(rq.options.width, rq.options.height, 4);
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x)
                for (int c = 0; c < 4; ++c) image.at(x, y, c) = rq.background[c];
        plan = RenderPlan{};
    }
    // The unfinished labs the plan's probes found (Labs 6-8), as the same messages.
    for (const auto& [what, why] : plan.left_out) {
        int lab = 0;
        std::string fn;
        if (why.find("is not implemented") == std::string::npos || !parse_unfinished(why, lab, fn)) continue;
        // What was left out is named by the plan's item (a probe of Lab 8 may fail in Lab 5).
        const char* instead = instead_of(lab);
        if (what == "normal maps") instead = "vertex normals (no normal maps)";
        else if (what == "base-colour textures") instead = "the base colour without its texture";
        else if (what == "lighting") instead = instead_of(6);
        else if (what == "shadow pass") instead = instead_of(8);
        else if (what == "depth buffer") instead = instead_of(5);
        add_fallback(lab, fn, instead, false);
    }
    std::sort(fallbacks.begin(), fallbacks.end(), [](const Fallback& a, const Fallback& b) { return a.lab < b.lab; });

    const auto t1 = Clock::now();
    const bool data_view = fa.debug != "final" && debug_note.empty();  // a debug picture: codes are the values
    try {
        out.png = encode_png(image, PngOptions{8, data_view ? Encoding::linear : Encoding::srgb, quick_png ? 0 : -1});
    } catch (const InputError& e) {
        out.status = "failed";
        out.json = error_json(e.what());
        return out;
    }
    const auto t2 = Clock::now();

    std::string j = "{";
    j += "\"debug\":" + json_string(fa.debug);
    j += ",\"camera\":" + json_string(fa.render.camera_text);
    j += ",\"width\":" + std::to_string(image.width()) + ",\"height\":" + std::to_string(image.height());
    j += ",\"plan\":" + json_string(drawn ? plan.format() : std::string("(nothing drawn)\n"));
    j += ",\"stats\":" + json_string(report.format());
    j += ",\"messages\":[";
    for (std::size_t i = 0; i < fallbacks.size(); ++i) {
        const Fallback& f = fallbacks[i];
        j += fmt::format("{}{{\"lab\":{},\"function\":{},\"instead\":{},\"text\":{}}}", i ? "," : "", f.lab,
                         json_string(f.function), json_string(f.instead), json_string(f.text()));
    }
    j += "],\"controls\":{";
    for (std::size_t i = 0; i < controls.size(); ++i)
        j += fmt::format("{}{}:{{\"relevant\":{},\"why\":{}}}", i ? "," : "", json_string(controls[i].name),
                         controls[i].relevant ? "true" : "false", json_string(controls[i].why));
    j += "}";
    if (fa.debug != "final") {
        const DebugView* v = find_debug_view(fa.debug);
        j += ",\"view\":{\"title\":" + json_string(v->title) + ",\"helps\":" + json_string(v->helps) +
             ",\"legend\":" + json_string(info.legend) + ",\"note\":" + json_string(debug_note) + info.json + "}";
    }
    // A counter this frame did not report (a debug view that draws no final picture) is null.
    auto counted = [&](const Counter& c) { return report.reported(c) ? std::to_string(report.count(c)) : std::string("null"); };
    j += fmt::format(",\"counters\":{{\"fragments\":{},\"shader invocations\":{},\"shadow passes\":{},\"shadow maps reused\":{},"
                     "\"triangles in\":{}}}",
                     counted(counters::fragments), counted(counters::shader_invocations), counted(counters::shadow_passes),
                     counted(counters::shadow_maps_reused), counted(counters::triangles_in));
    j += fmt::format(",\"render_ms\":{:.3f},\"encode_ms\":{:.3f},\"cpu_ms\":{:.3f},\"png_bytes\":{}", Ms(t1 - t0).count(),
                     Ms(t2 - t1).count(), process_cpu_ms() - cpu0, out.png.size());
    j += "}";
    out.json = std::move(j);
    return out;
}

}  // namespace rasterlab::view

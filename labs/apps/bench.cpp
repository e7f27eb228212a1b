// rasterlab_bench: times the reference renderer on the standard benchmark scene.
//
//   rasterlab_bench [--variant a|b|c|d|e|flat] [--threads N] [--frames N] [--warmup N]
//                   [--png FILE] [--compare LLVMPIPE.png]
//
// The scene is shared/bench/llvmpipe/README.md's (make_benchmark_scene), drawn
// at 1920x1080 with back faces culled:
//   a     (default) llvmpipe's variant (a): depth test (Lab 5's z-buffer, one
//         float per pixel, cleared to 1, LESS) + the constant colour
//         (1, 0.5, 0.2) — lab5::DepthRenderer<FlatShader> (Lab 4's sample
//         renderer, one sample per pixel, with engine::ZBuffer);
//   b     (a) + per-fragment Blinn-Phong, untextured, the spec's constants
//         (ambient 0.05 not × albedo, k_d 0.7, k_s 0.4, p 64, point light 30 cd
//         at (3,5,2), clamp to [0,1]): engine::fast::BlinnPhongRows (Lab 6's
//         model as a row shader of Lab 4's renderer, blinn_phong_rows.hpp);
//   c     (b) with albedo = the 1024² checker, RGBA8 mip chain built on the CPU
//         with (p00+p10+p01+p11+2)>>2, trilinear, repeat (engine::fast::TrilinearAlbedo,
//         trilinear_rows.hpp); the chain is built once, before timing, as
//         llvmpipe uploads its texture once;
//   d     (c) + the 2048² shadow map of the spec: every frame a depth-only pass
//         from the light (Lab 8's ShadowPass: Lab 3's front end + Lab 5's depth
//         plane and depth test into a 2048x2048 float map cleared to 1, LESS,
//         back faces culled, both meshes, NO colour buffer) with the light
//         matrix perspective(90°, 1, 1, 20)·lookAt((3,5,2), (0,0.5,0), (0,1,0))
//         (lab8::spot_light_camera with a 45° cone: the same matrix, tested in
//         lab8.camera.benchmark_light_matrix); then (c) with
//         engine::fast::ShadowedRows: sc = (C/w)/(C_w/w) of the interpolated light clip
//         vector, vis = (sc.z − 0.005 > depth(sc.xy)) ? 0 : 1 (nearest texel)
//         inside [0,1]³, else 1, and colour = clamp(0.05 + vis·E·(…)) — the
//         unshadowed pixels are (c)'s shader's, the shadowed ones the same
//         shader without the light (ambient 0.05);
//   e     (c) with 4x MSAA (Lab 4's msaa4_pattern, shaded once per pixel,
//         resolved per tile into the single-sample target);
//   flat  Lab 3's FlatRenderer: one flat colour, NO depth test.
// b, c, d, e run the vertex stage every frame (world position and normal per
// vertex, as lab6::vertex_shader does for Phong frequency), stage "vertex".
// --png FILE writes the last frame as linear 8-bit values (clamped to [0,1],
// no sRGB: the benchmark applies none). --compare FILE (llvmpipe's PNG of the
// same variant, top row first) prints the per-pixel difference of the 8-bit
// codes, over all pixels and outside silhouette edges; a SILHOUETTE-EDGE pixel
// is one whose 3x3 neighbourhood (clipped to the frame) holds more than one
// of {background, sphere, ground} in this renderer's coverage (an untimed
// extra frame that draws the two surfaces in two flat colours; the coverage is
// llvmpipe's, see the counts). On this scene that is every depth
// discontinuity: the sphere is convex and the ground a plane.
// The renderer and the framebuffer are made once; one untimed frame first
// counts the fragments the depth test rejects (variant a), then --warmup
// frames are drawn untimed (page faults, storage growth), then every one of
// --frames frames is timed.
//
// "frame" = Framebuffer::clear (stage "clear") + render (vertex transform,
// clipping, snapping, setup, binning, [depth clear + depth planes], coverage
// [+ depth test] + colour writes), so it INCLUDES the colour and depth clears,
// as llvmpipe's frames do. Printed: median [min-max] ms per frame, Mtriangles/s
// (input triangles / median frame time), the process CPU time per frame, the
// median of each stage, the fragment counts, and one line starting with
// "json " for scripts (the figures above plus every timed frame's ms).
//
// Exit status: 0; 1 when a lab throws or a file cannot be read/written; 2 for
// a bad option; 3 when a fragment count is not llvmpipe's (a, b, c: 1,742,576
// rasterized and 1,555,040 passing the depth test and shaded; flat: 1,742,576
// written; e has no llvmpipe count: its "fragments" are (triangle, pixel)
// pairs with a covered sample, more than the pixels, and only checked to be
// the same in every frame): the coverage or the
// depth test is wrong, so the time means nothing; 4 when --compare finds a
// variant (b) pixel outside the silhouette edges more than 2/255 from llvmpipe's.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>


#include <fmt/format.h>

#include "03_rasterization/scene_draws.hpp"
#include "05_visibility/renderer.hpp"
#include "rasterlab/engine/fast/blinn_phong_rows.hpp"
#include "rasterlab/engine/fast/trilinear_rows.hpp"
#include "08_shadows/depth_pass.hpp"
#include "rasterlab/engine/fast/shadowed_rows.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/options.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/thread_pool.hpp"
#include "rasterlab/timer.hpp"
#include "rasterlab/engine/counters.hpp"

namespace {

using namespace rasterlab;

constexpr int kWidth = 1920, kHeight = 1080;
constexpr long long kRasterized = 1742576;  // llvmpipe --stats: culled, no depth test
constexpr long long kDepthPass = 1555040;   // llvmpipe --stats: pass depth LESS, sphere then ground

// Which labs are the reference with fast paths on (CMake: RASTERLAB_FAST_LABNN).
#ifndef RASTERLAB_FAST_LAB06
#define RASTERLAB_FAST_LAB06 0
#endif
#ifndef RASTERLAB_FAST_LAB07
#define RASTERLAB_FAST_LAB07 0
#endif
#ifndef RASTERLAB_FAST_LAB08
#define RASTERLAB_FAST_LAB08 0
#endif
constexpr bool kFastLab06 = RASTERLAB_FAST_LAB06, kFastLab07 = RASTERLAB_FAST_LAB07, kFastLab08 = RASTERLAB_FAST_LAB08;
struct Args {
    std::string variant = "a";
    int threads = 0, frames = 20, warmup = 3;
    std::string png, compare;
};

Args parse(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        auto value = [&]() -> std::string_view {
            if (i + 1 >= argc) throw OptionError{fmt::format("{}: needs a value", arg)};
            return argv[++i];
        };
        if (arg == "--threads") a.threads = parse_int_option(arg, value(), 1, 256);
        else if (arg == "--frames") a.frames = parse_int_option(arg, value(), 1, 100000);
        else if (arg == "--warmup") a.warmup = parse_int_option(arg, value(), 0, 100000);
        else if (arg == "--png") a.png = value();
        else if (arg == "--compare") a.compare = value();
        else if (arg == "--variant") {
            const std::string_view v = value();
            if (v != "a" && v != "b" && v != "c" && v != "d" && v != "e" && v != "flat")
                throw OptionError{fmt::format("--variant: '{}' is not one of a, b, c, d, e, flat", v)};
            a.variant = v;
        } else if (arg == "-h" || arg == "--help") throw OptionError{""};
        else throw OptionError{fmt::format("{}: unknown option", arg)};
    }
    if (a.variant == "flat" && !a.compare.empty()) throw OptionError{"--compare: not for --variant flat"};
    // Variants b-e shade with the engine's fast row shaders (engine/fast), which stand in
    // for the reference's Labs 6-8: only where those labs ARE the reference, so that a
    // student's build never times code the student did not write.
    const bool lit = a.variant == "b" || a.variant == "c" || a.variant == "d" || a.variant == "e";
    const bool textured = a.variant == "c" || a.variant == "d" || a.variant == "e";
    const int mine = lit && !kFastLab06 ? 6 : textured && !kFastLab07 ? 7 : a.variant == "d" && !kFastLab08 ? 8 : 0;
    if (mine)
        throw OptionError{fmt::format("--variant {}: its shader is the engine's fast version of the reference's "
                                      "Lab {}, and Lab {} of this build is yours; time your own code with "
                                      "./lab render --scene benchmark --stats",
                                      a.variant, mine, mine)};
    return a;
}

constexpr const char* kUsage =
    "usage: rasterlab_bench [--variant a|b|c|d|e|flat] [--threads N] [--frames N] [--warmup N]\n"
    "                       [--png FILE] [--compare LLVMPIPE.png]\n";

std::string stats_text(const TimingStats& s) {
    return fmt::format("{:.2f} [{:.2f}-{:.2f}]", s.median_ms, s.min_ms, s.max_ms);
}

// The spec's lighting in Lab 6 terms (labs/06_shading/demo.cpp states the same).
lab6::Uniforms bench_uniforms(const Scene& scene) {
    lab6::Uniforms u;
    u.frequency = lab6::ShadingFrequency::phong;
    u.eye = glm::vec3(node_local_matrix_glm(scene.nodes[2])[3]);  // (0, 1.5, 4)
    u.ambient = glm::vec3(1.0f);
    const Light& src = scene.lights[0];
    lab6::PunctualLight l;  // what lab6::make_light gives for node 3 (a translation)
    l.type = src.type;
    l.position = glm::vec3(node_local_matrix_glm(scene.nodes[3])[3]);  // (3, 5, 2)
    l.color = src.color;
    l.intensity = src.intensity;  // 30
    l.range = src.range;
    u.lights = {l};
    u.material.k_a = glm::vec3(0.05f);
    u.material.k_d = glm::vec3(0.7f);
    u.material.k_s = glm::vec3(0.4f);
    u.material.p = 64.0f;
    return u;
}

// Vertex Processing for Phong frequency, as lab6::vertex_shader (Lab6.T13)
// computes it: world = model·p, normal = safe_normalize(normal matrix · n)
// (both meshes sit on identity nodes). The clip position is not stored: the
// renderer's front end transforms for coverage itself.
void vertex_stage(const Primitive& p, const glm::mat4& model, lab6::LitDraw& d) {
    const glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(model)));
    d.vertices.resize(p.positions.size());
    for (std::size_t i = 0; i < p.positions.size(); ++i) {
        d.vertices[i].world = glm::vec3(model * glm::vec4(p.positions[i], 1.0f));
        d.vertices[i].normal = lab6::safe_normalize(nm * p.normals[i]);
    }
}

// The frame as 8-bit codes (linear, clamped; as write_png with Encoding::linear).
std::uint8_t code(float v) {
    const float x = std::isnan(v) ? 0.0f : std::min(1.0f, std::max(0.0f, v));
    return static_cast<std::uint8_t>(std::lround(x * 255.0f));
}

struct Difference {
    long long pixels = 0, edge = 0;
    int max_all = 0, max_inner = 0;
    double rmse_all = 0, rmse_inner = 0;  // in codes, over the RGB channels
    long long over_all[4]{}, over_inner[4]{};  // pixels with a channel off by more than 1, 2, 4, 8 codes
};
constexpr int kOver[4] = {1, 2, 4, 8};

// Our frame against llvmpipe's PNG; surface[y*W+x] ∈ {0 background, 1 sphere, 2 ground}.
Difference compare(const ImageF& ours, const Image8& theirs, const std::vector<std::uint8_t>& surface) {
    const int W = ours.width(), H = ours.height();
    if (theirs.width() != W || theirs.height() != H || theirs.channels() < 3)
        throw InputError("--compare", fmt::format("{}x{}x{} is not a {}x{} RGB(A) image", theirs.width(),
                                                  theirs.height(), theirs.channels(), W, H));
    Difference d;
    double s_all = 0, s_inner = 0;
    for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
            const std::uint8_t me = surface[static_cast<std::size_t>(y) * W + x];
            bool edge = false;
            for (int j = std::max(0, y - 1); j <= std::min(H - 1, y + 1) && !edge; ++j)
                for (int i = std::max(0, x - 1); i <= std::min(W - 1, x + 1); ++i)
                    if (surface[static_cast<std::size_t>(j) * W + i] != me) {
                        edge = true;
                        break;
                    }
            int worst = 0;
            double sq = 0;
            for (int c = 0; c < 3; ++c) {
                const int e = std::abs(int(code(ours.pixel(x, y)[c])) - int(theirs.pixel(x, y)[c]));
                worst = std::max(worst, e);
                sq += double(e) * e;
            }
            ++d.pixels;
            d.max_all = std::max(d.max_all, worst);
            s_all += sq;
            for (int k = 0; k < 4; ++k) d.over_all[k] += worst > kOver[k];
            if (edge) {
                ++d.edge;
                continue;
            }
            d.max_inner = std::max(d.max_inner, worst);
            s_inner += sq;
            for (int k = 0; k < 4; ++k) d.over_inner[k] += worst > kOver[k];
        }
    d.rmse_all = std::sqrt(s_all / (3.0 * static_cast<double>(d.pixels)));
    const long long inner = d.pixels - d.edge;
    d.rmse_inner = inner > 0 ? std::sqrt(s_inner / (3.0 * static_cast<double>(inner))) : 0.0;
    return d;
}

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
        std::fprintf(stderr, "rasterlab_bench: %s (--help for usage)\n", e.message.c_str());
        return 2;
    }
    try {
        const Scene scene = make_benchmark_scene();
        const lab3::SceneView view = lab3::flatten_scene(scene, kWidth, kHeight);
        std::vector<lab3::DrawCall> draws = view.draws;
        long long triangles = 0;
        for (const lab3::DrawCall& d : draws) triangles += static_cast<long long>(d.indices.size() / 3);
        const std::string& var = args.variant;
        const bool flat_only = var == "flat", lit = var == "b" || var == "c" || var == "d" || var == "e";
        const bool textured = var == "c" || var == "d" || var == "e", msaa = var == "e", shadowed = var == "d";
        if (var == "a")
            for (lab3::DrawCall& d : draws) d.color = glm::vec4(1.0f, 0.5f, 0.2f, 1.0f);  // variant (a)'s colour

        const int threads = args.threads > 0 ? args.threads : ThreadPool::hardware_threads();
        using Textured = engine::fast::BlinnPhongRows<engine::fast::TrilinearAlbedo>;
        using Plain = engine::fast::BlinnPhongRows<>;
        lab3::FlatRenderer flat(flat_only ? threads : 1);
        lab5::DepthRenderer<> zren(var == "a" ? threads : 1);
        lab5::DepthRenderer<Plain> bren(var == "b" ? threads : 1);
        lab5::DepthRenderer<Textured> cren(textured && !shadowed ? threads : 1);
        using Shadowed = engine::fast::ShadowedRows<Textured>;
        lab5::DepthRenderer<Shadowed> dren(shadowed ? threads : 1);
        lab8::ShadowPass spass(shadowed ? threads : 1);
        lab4::SampleOptions sopt;  // one sample at the pixel centre, back faces culled
        sopt.cull = CullMode::back;
        if (msaa) {
            sopt.pattern = lab4::msaa4_pattern();
            sopt.rate = lab4::ShadingRate::per_pixel;
        }

        // Lab 6/7 state, made once: the per-vertex outputs are recomputed every frame.
        const lab6::Uniforms uniforms = bench_uniforms(scene);
        std::vector<lab6::LitDraw> litdraws(scene.meshes.size());
        for (std::size_t k = 0; k < scene.meshes.size(); ++k) {
            litdraws[k].indices = scene.meshes[k].primitives[0].indices;
            litdraws[k].uniforms = uniforms;
        }
        Timer chain_timer;
        const engine::fast::Rgba8MipChain chain =
            textured ? engine::fast::Rgba8MipChain::box_rounded(scene.images[0].pixels) : engine::fast::Rgba8MipChain{};
        const double chain_ms = chain_timer.ms();
        std::vector<engine::fast::Rgba8TexturedDraw> texdraws;
        for (const Mesh& m : scene.meshes) texdraws.push_back({m.primitives[0].uvs, textured ? &chain : nullptr, glm::vec4(1.0f)});
        const Plain plain(litdraws);
        const Textured tex(litdraws, lab6::ToneMap::clamp, engine::fast::TrilinearAlbedo{texdraws});

        // Variant (d): the light's camera and map, and (c)'s shader without the
        // light for the shadowed pixels (the same vertices, copied each frame).
        std::vector<lab6::LitDraw> darkdraws = litdraws;
        for (lab6::LitDraw& d : darkdraws) d.uniforms.lights.clear();
        const Textured texdark(darkdraws, lab6::ToneMap::clamp, engine::fast::TrilinearAlbedo{texdraws});
        std::vector<lab8::Caster> casters;
        for (const Mesh& m : scene.meshes) casters.push_back({m.primitives[0].positions, m.primitives[0].indices, glm::dmat4(1.0)});
        const glm::dvec3 light_pos(3, 5, 2);
        // (only for (d): a build whose Lab 8 is unfinished still runs the other variants)
        const lab8::LightCamera light_cam =
            shadowed ? lab8::spot_light_camera(light_pos, glm::dvec3(0, 0.5, 0) - light_pos, glm::radians(45.0), 1.0, 20.0)
                     : lab8::LightCamera{};
        constexpr int kShadowSize = 2048;
        lab8::LightShadow shadow;
        shadow.bias = {0.005f, 0.0f, 0.005f};
        shadow.pcf = 1;
        shadow.maps.resize(1);
        if (shadowed) {  // pass 1 once untimed, so the map exists for the shader's checks
            RunReport r0;
            spass.render(casters, light_cam, kShadowSize, CullMode::back, shadow.maps[0], r0);
        }
        std::optional<Shadowed> shadow_shader;
        if (shadowed) shadow_shader.emplace(tex, texdark, litdraws, shadow);

        Framebuffer fb(kWidth, kHeight);
        const glm::vec4 background(0.2f, 0.3f, 0.4f, 1.0f);  // llvmpipe's clear colour
        auto frame = [&](RunReport& report) {
            {
                ScopedStage stage(report, "clear");
                fb.clear(background);
            }
            if (lit) {
                ScopedStage stage(report, "vertex");
                for (std::size_t k = 0; k < scene.meshes.size(); ++k)
                    vertex_stage(scene.meshes[k].primitives[0], glm::mat4(1.0f), litdraws[k]);
                if (shadowed)
                    for (std::size_t k = 0; k < scene.meshes.size(); ++k) darkdraws[k].vertices = litdraws[k].vertices;
            }
            if (shadowed) spass.render(casters, light_cam, kShadowSize, CullMode::back, shadow.maps[0], report);
            if (var == "a") zren.render(draws, sopt, fb, report);  // clears the depth buffer in "depth setup"
            else if (var == "b") bren.render(draws, sopt, fb, report, plain);
            else if (shadowed) dren.render(draws, sopt, fb, report, *shadow_shader);
            else if (textured) cren.render(draws, sopt, fb, report, tex);
            else flat.render(draws, CullMode::back, fb, report);
        };
        auto set_counting = [&](bool on) {
            if (var == "a") zren.depth().count_rejected(on);
            else if (var == "b") bren.depth().count_rejected(on);
            else if (shadowed) dren.depth().count_rejected(on);
            else if (textured) cren.depth().count_rejected(on);
        };
        auto rejected = [&]() -> long long {
            if (var == "a") return zren.depth().rejected();
            if (var == "b") return bren.depth().rejected();
            if (shadowed) return dren.depth().rejected();
            return cren.depth().rejected();
        };
        auto reset = [&]() {
            if (var == "a") zren.depth().reset_rejected();
            else if (var == "b") bren.depth().reset_rejected();
            else if (shadowed) dren.depth().reset_rejected();
            else if (textured) cren.depth().reset_rejected();
        };

        // One untimed frame that counts what the depth test rejects: rasterized
        // = passed + rejected must be llvmpipe's no-depth count.
        long long rasterized = -1;
        if (!flat_only) {
            set_counting(true);
            RunReport report;
            frame(report);
            rasterized = report.count(counters::fragments) + rejected();
            set_counting(false);
            reset();
        }

        // The stages of a frame, in order (the renderers name their own).
        std::vector<std::string> stages{"clear"};
        if (lit) stages.push_back("vertex");
        if (shadowed)
            for (const char* st : {"shadow: clip + setup", "shadow: binning", "shadow: depth setup", "shadow: raster"})
                stages.push_back(st);
        for (const char* st : {"clip + setup", "binning"}) stages.push_back(st);
        if (!flat_only) stages.push_back("depth setup");
        stages.push_back(msaa ? "raster + resolve" : "raster");
        std::vector<double> frame_ms, cpu_ms;
        std::vector<std::vector<double>> stage_ms(stages.size());
        frame_ms.reserve(static_cast<std::size_t>(args.frames));
        cpu_ms.reserve(static_cast<std::size_t>(args.frames));
        for (auto& s : stage_ms) s.reserve(static_cast<std::size_t>(args.frames));
        long long fragments = -1, shaded = -1, shadow_rasterized = 0, shadow_stored = 0;
        bool same_count = true;
        for (int f = 0; f < args.warmup + args.frames; ++f) {
            RunReport report;
            const double cpu0 = process_cpu_ms();
            Timer timer;
            frame(report);
            const double t = timer.ms();
            const double cpu = process_cpu_ms() - cpu0;
            const long long n = report.count(counters::fragments);
            if (fragments >= 0 && n != fragments) same_count = false;
            fragments = n;
            shaded = flat_only ? n : report.count(counters::shader_invocations);
            if (shadowed) {  // (variants without pass 1 report no shadow counters)
                shadow_rasterized = report.count(counters::shadow_fragments_rasterized);
                shadow_stored = report.count(counters::shadow_fragments_stored);
            }
            if (f < args.warmup) continue;
            frame_ms.push_back(t);
            cpu_ms.push_back(cpu);
            for (std::size_t s = 0; s < stages.size(); ++s) stage_ms[s].push_back(report.time_ms(stages[s]));
        }
        if (flat_only) rasterized = fragments;

        const TimingStats fr = summarize_ms(frame_ms), cpu = summarize_ms(cpu_ms);
        const double mtris = fr.median_ms > 0 ? static_cast<double>(triangles) / fr.median_ms / 1000.0 : 0.0;
        const char* what = var == "a"   ? "depth test (Lab 5 z-buffer, float, LESS) + constant colour"
                           : var == "b" ? "depth test + per-fragment Blinn-Phong, untextured (Lab 6 fast shader)"
                           : var == "c" ? "depth test + Blinn-Phong x trilinear checker texture (Lab 6 + 7 fast shaders)"
                           : var == "d" ? "(c) + 2048x2048 shadow map (Lab 8 depth-only pass) + single-tap compare, bias 0.005"
                           : var == "e" ? "(c) with 4x MSAA, shaded per pixel, resolved per tile"
                                        : "flat colour, NO depth test (Lab 3)";
        std::printf("rasterlab_bench: standard scene (shared/bench/llvmpipe/README.md), %dx%d, variant (%s):\n"
                    "  %s, back faces culled;\n"
                    "  %d thread(s), %d timed frame(s) after %d warm-up\n",
                    kWidth, kHeight, var.c_str(), what, threads, args.frames, args.warmup);
        if (textured) std::printf("  texture: 1024x1024 RGBA8 checker, %d-level chain built in %.1f ms (untimed)\n",
                                  chain.count(), chain_ms);
        std::printf("frame (clear colour%s, %sclip+setup, binning, %scoverage+writes): %s ms, %.2f Mtriangles/s "
                    "(%lld input triangles)\n",
                    flat_only ? "" : " + depth", lit ? "vertex stage, " : "",
                    flat_only ? "" : lit ? "depth planes, coverage+depth test+shading " : "depth planes, coverage+depth test+", stats_text(fr).c_str(), mtris,
                    triangles);
        std::printf("  %-16s %s ms (process CPU time of the frame, all threads)\n", "cpu", stats_text(cpu).c_str());
        if (shadowed)
            std::printf("  shadow pass: %dx%d float depth, no colour buffer; %lld fragments rasterized, %lld stored "
                        "(llvmpipe reports no count for it)\n",
                        kShadowSize, kShadowSize, shadow_rasterized, shadow_stored);
        std::string json = fmt::format(
            "{{\"program\":\"rasterlab_bench\",\"variant\":\"{}\",\"width\":{},\"height\":{},\"threads\":{},"
            "\"frames\":{},\"warmup\":{},\"triangles\":{},\"fragments\":{},\"rasterized\":{},\"shaded\":{},"
            "\"frame_ms\":{{\"median\":{:.4f},\"min\":{:.4f},\"max\":{:.4f}}},\"mtris_per_s\":{:.4f},\"cpu_ms\":{:.4f}",
            var, kWidth, kHeight, threads, args.frames, args.warmup, triangles, fragments, rasterized, shaded,
            fr.median_ms, fr.min_ms, fr.max_ms, mtris, cpu.median_ms);
        if (shadowed)
            json += fmt::format(",\"shadow_size\":{},\"shadow_rasterized\":{},\"shadow_stored\":{}", kShadowSize,
                                shadow_rasterized, shadow_stored);
        json += ",\"stages_ms\":{";
        for (std::size_t s = 0; s < stages.size(); ++s) {
            const TimingStats st = summarize_ms(stage_ms[s]);
            std::printf("  %-16s %s ms\n", stages[s].c_str(), stats_text(st).c_str());
            json += fmt::format("{}\"{}\":{:.4f}", s ? "," : "", stages[s], st.median_ms);
        }
        json += "}";

        int status = 0;
        if (!args.png.empty()) {
            write_png(args.png, fb.color(), PngOptions{8, Encoding::linear});
            std::printf("wrote %s (linear 8-bit, no sRGB)\n", args.png.c_str());
        }
        if (!args.compare.empty()) {
            // Which surface covers each pixel: one more (untimed) frame, flat colours.
            std::vector<lab3::DrawCall> ids = view.draws;
            ids[0].color = glm::vec4(1, 0, 0, 1);
            ids[1].color = glm::vec4(0, 1, 0, 1);
            lab5::DepthRenderer<> idr(threads);
            lab4::SampleOptions io;
            io.cull = CullMode::back;
            Framebuffer idfb(kWidth, kHeight);
            idfb.clear(glm::vec4(0.0f));
            RunReport r;
            idr.render(ids, io, idfb, r);
            std::vector<std::uint8_t> surface(static_cast<std::size_t>(kWidth) * kHeight);
            for (int y = 0; y < kHeight; ++y)
                for (int x = 0; x < kWidth; ++x)
                    surface[static_cast<std::size_t>(y) * kWidth + x] =
                        idfb.color().pixel(x, y)[0] > 0.5f ? 1 : idfb.color().pixel(x, y)[1] > 0.5f ? 2 : 0;
            const Difference d = compare(fb.color(), read_image8(args.compare), surface);
            auto frac = [&](long long n, long long of) { return of > 0 ? 100.0 * double(n) / double(of) : 0.0; };
            const long long inner = d.pixels - d.edge;
            std::printf("compare with %s (8-bit codes, RGB):\n", args.compare.c_str());
            std::printf("  all %lld pixels: max %d, RMSE %.3f; > 1: %.3f %%, > 2: %.3f %%, > 4: %.3f %%, > 8: %.3f %%\n",
                        d.pixels, d.max_all, d.rmse_all, frac(d.over_all[0], d.pixels), frac(d.over_all[1], d.pixels),
                        frac(d.over_all[2], d.pixels), frac(d.over_all[3], d.pixels));
            std::printf("  outside silhouette edges (%lld pixels; %lld edge pixels left out): max %d, RMSE %.3f; "
                        "> 1: %.3f %%, > 2: %.3f %%, > 4: %.3f %%, > 8: %.3f %%\n",
                        inner, d.edge, d.max_inner, d.rmse_inner, frac(d.over_inner[0], inner),
                        frac(d.over_inner[1], inner), frac(d.over_inner[2], inner), frac(d.over_inner[3], inner));
            json += fmt::format(
                ",\"compare\":{{\"file\":\"{}\",\"pixels\":{},\"edge\":{},\"max\":{},\"rmse\":{:.4f},\"max_inner\":{},"
                "\"rmse_inner\":{:.4f},\"over1\":{},\"over2\":{},\"over4\":{},\"over8\":{},\"over1_inner\":{},"
                "\"over2_inner\":{},\"over4_inner\":{},\"over8_inner\":{}}}",
                args.compare, d.pixels, d.edge, d.max_all, d.rmse_all, d.max_inner, d.rmse_inner, d.over_all[0],
                d.over_all[1], d.over_all[2], d.over_all[3], d.over_inner[0], d.over_inner[1], d.over_inner[2],
                d.over_inner[3]);
            if (var == "b") {
                const bool pass = d.max_inner <= 2;
                std::printf("  variant (b) target: within 2/255 outside silhouette edges: %s\n", pass ? "MET" : "NOT MET");
                if (!pass) status = 4;
            }
        }
        // Every timed frame, so a script can pool frames over several processes.
        std::string list;
        for (const double x : frame_ms) list += fmt::format("{}{:.4f}", list.empty() ? "" : ",", x);
        json += fmt::format(",\"frames_ms\":[{}]}}", list);

        const long long expected = flat_only ? kRasterized : kDepthPass;
        const bool ok = (msaa || (fragments == expected && rasterized == kRasterized)) && same_count;
        if (flat_only)
            std::printf("fragments %lld (llvmpipe: %lld)%s\n", fragments, kRasterized,
                        ok ? "" : same_count ? "  MISMATCH" : "  MISMATCH (differs between frames)");
        else if (msaa)
            std::printf("fragments (triangle, pixel pairs with a covered sample passing depth): %lld, %lld shaded; "
                        "%lld rasterized%s\n",
                        fragments, shaded, rasterized, ok ? "" : "  MISMATCH (differs between frames)");
        else
            std::printf("fragments: %lld rasterized (llvmpipe: %lld), %lld pass the depth test, %lld shaded "
                        "(llvmpipe: %lld)%s\n",
                        rasterized, kRasterized, fragments, shaded, kDepthPass,
                        ok ? "" : same_count ? "  MISMATCH" : "  MISMATCH (differs between frames)");
        std::printf("json %s\n", json.c_str());
        if (!ok) {
            std::fprintf(stderr, "rasterlab_bench: fragment count %lld (rasterized %lld) is not llvmpipe's %lld (%lld): "
                         "coverage or the depth test is wrong\n",
                         fragments, rasterized, expected, kRasterized);
            return 3;
        }
        return status;
    } catch (const NotImplemented& e) {
        std::fprintf(stderr, "rasterlab_bench: %s (finish the lab first)\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rasterlab_bench: %s\n", e.what());
        return 1;
    }
}

#pragma once
// rasterlab_view's debug views: the prepared frame (scene_render.hpp's
// prepare_frame) drawn again with a shader that shows one quantity instead of
// the colour. Each runs the labs' own functions (the student's in a student
// release): the coverage and the sample pattern of Labs 3-4, Lab 5's z-buffer,
// Lab 6's normals, Lab 7's perspective-correct uv and level of detail, Lab 8's
// shadow maps. Not a lab file; it runs in the worker process only.
//
//   view          what a pixel shows                                   helps with
//   depth         linear depth: the distance along the gaze, near dark  Lab 2 (near/far), Lab 5
//   window-depth  Lab 5's stored window depth d in [0, 1] (far = 1)     Lab 5 T1-T3, depth precision
//   normals       the shading normal, 0.5 + 0.5 n (world space)         Lab 6 T8-T12 (and culling)
//   uv            TEXCOORD_0: fract(u) red, fract(v) green              Lab 7 T1 (perspective-correct)
//   mip           the level of detail (Lab 7 mip_level) as colours     Lab 7 T7-T9
//   overdraw      fragments covering each pixel (no depth test; Lab 3's  Lab 3 coverage, Lab 5's saving
//                 own coverage while Lab 4 is unfinished)
//   triangles     one colour per triangle                               Lab 3 (setup, clipping, fill rule)
//   coverage      the MSAA 4x frame, and which triangle covers each of  Lab 4 T1-T3 (pattern, coverage,
//                 the 4 samples of one picked pixel                      resolve)
//   shadow-map    one light's stored shadow map(s): 1 (directional,     Lab 8 T1-T5
//                 spot) or 6 cube faces (point), each stretched
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <glm/glm.hpp>

#include "04_antialiasing/methods.hpp"
#include "04_antialiasing/sample_draw.hpp"
#include "05_visibility/renderer.hpp"
#include "rasterlab/engine/zbuffer.hpp"
#include "06_shading/shade_draw.hpp"
#include "07_textures/mipmap.hpp"
#include "07_textures/texture_shader.hpp"
#include "08_shadows/shadow_shader.hpp"
#include "apps/scene_render.hpp"
#include "apps/lab_probes.hpp"
#include "apps/scene_shader.hpp"
#include "rasterlab/framebuffer.hpp"
#include "rasterlab/image.hpp"
#include "rasterlab/thread_pool.hpp"

namespace rasterlab::view {

struct DebugView {
    std::string_view name, title, helps;
};

inline constexpr DebugView kDebugViews[] = {
    {"final", "the picture (what ./lab render writes)", ""},
    {"depth", "linear depth: distance along the gaze, near dark, far light",
     "Lab 2's near and far planes; Lab 5's z-buffer (what is in front)"},
    {"window-depth", "Lab 5's stored window depth d = (1 - z_ndc)/2, stretched from the nearest stored d (black) to 1 (white: the far plane, the background)",
     "Lab 5 T1-T3 (window_depth, depth_plane, depth_test_tile) and depth precision: most of the range sits near 1"},
    {"normals", "the shading normal in world space as 0.5 + 0.5 n (x red, y green, z blue)",
     "Lab 6 T8-T12 (face, vertex and interpolated normals, shading_normal) and the normal matrix"},
    {"uv", "TEXCOORD_0, perspective-correct: fract(u) red, fract(v) green",
     "Lab 7 T1 (perspective_weights): straight lines of uv stay straight in perspective"},
    {"mip", "the level of detail (Lab 7 mip_level) as colours: 0 red, 1 orange, 2 yellow, 3 green, 4 cyan, 5 blue, 6 violet, 7+ magenta to white; magnified (level < 0) paler red",
     "Lab 7 T7-T9 (quad_derivatives, mip_level, trilinear): the level grows with the distance and the slant"},
    {"overdraw", "how many triangles cover each pixel (no depth test): 1 blue, 2 green, 3 yellow, 4 orange, 5-7 red, 8+ white; "
                 "counted by Lab 3's coverage (cover_tile) while Lab 4 is unfinished",
     "Lab 3's coverage and Lab 5: every layer above 1 is work the early depth test may save"},
    {"triangles", "one colour per triangle (draw, primitive)",
     "Lab 3 T4-T9 (setup, edge functions, the fill rule: no gaps, no overlaps) and clipping"},
    {"coverage", "the MSAA 4x picture; click a pixel: which triangle covers each of its 4 samples",
     "Lab 4 T1-T3 (msaa4_pattern, cover_sample, resolve): an edge pixel averages its samples"},
    {"shadow-map", "one light's shadow map(s) as its depth pass stored them (the first light with a map; --light N: light N): "
                   "one map for a directional or spot light, a point light's 6 cube faces (+x -x +y over -y +z -z; dark red: "
                   "a face with no pass); each map's window depth stretched from its nearest texel (black) to its farthest "
                   "(grey 0.9), white where nothing was drawn",
     "Lab 8 T1-T5 (light_cameras, the depth pass, cube faces, bias)"},
};

inline const DebugView* find_debug_view(std::string_view name) {
    for (const DebugView& v : kDebugViews)
        if (v.name == name) return &v;
    return nullptr;
}

// What a debug view draws besides its picture (for the page).
struct DebugInfo {
    std::string legend;  // one line
    std::string json;    // extra JSON fields, "" or ',"key":...'
};

namespace detail {

// The lit draw k of the prepared frame (its LitDraw lives in shading.draws when
// a texture is drawn, else in shading.lit), nullptr when there is none.
inline const lab6::LitDraw* lit_of(const apps::SceneShading& sh, std::uint32_t k) {
    if (sh.any_textured) return k < sh.draws.size() ? &sh.draws[k].lit : nullptr;
    return k < sh.lit.size() ? &sh.lit[k] : nullptr;
}
inline const lab7::TexturedDraw* tex_of(const apps::SceneShading& sh, std::uint32_t k) {
    if (!sh.any_textured || k >= sh.draws.size() || !sh.draws[k].tex.texture) return nullptr;
    return &sh.draws[k].tex;
}

inline glm::vec3 mix3(const glm::vec3& a, const glm::vec3& b, float t) { return a + (b - a) * t; }

// A colour for an integer id: a hash, spread over bright colours.
inline glm::vec4 id_colour(std::uint64_t id) {
    std::uint64_t z = id + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    auto ch = [&](int s) { return 0.2f + 0.8f * static_cast<float>((z >> s) & 0xff) / 255.0f; };
    return {ch(0), ch(8), ch(16), 1.0f};
}
inline std::uint64_t triangle_key(std::uint32_t draw, std::uint32_t primitive) {
    return (static_cast<std::uint64_t>(draw) << 32) | primitive;
}

inline glm::vec3 level_colour(double lambda) {
    static const glm::vec3 ramp[] = {{1, 0, 0},     {1, 0.5f, 0}, {1, 1, 0},     {0, 1, 0},   {0, 1, 1},
                                     {0, 0.3f, 1},  {0.6f, 0, 1}, {1, 0, 1},     {1, 1, 1}};
    constexpr int n = static_cast<int>(sizeof ramp / sizeof ramp[0]);
    if (!std::isfinite(lambda)) return glm::vec3(0.5f);
    if (lambda < 0.0) return mix3(ramp[0], glm::vec3(1.0f, 0.85f, 0.85f), static_cast<float>(std::min(1.0, -lambda / 3.0)));
    const double l = std::min(lambda, static_cast<double>(n - 1));
    const int i = static_cast<int>(std::floor(l));
    if (i >= n - 1) return ramp[n - 1];
    return mix3(ramp[i], ramp[i + 1], static_cast<float>(l - i));
}

inline glm::vec3 count_colour(int c) {
    static const glm::vec3 ramp[] = {{0, 0, 0}, {0.1f, 0.2f, 0.9f}, {0.1f, 0.8f, 0.2f}, {1, 0.9f, 0.1f},
                                     {1, 0.5f, 0}, {0.9f, 0.1f, 0.1f}, {0.9f, 0.1f, 0.1f}, {0.9f, 0.1f, 0.1f}};
    return c >= 8 ? glm::vec3(1.0f) : ramp[std::max(c, 0)];
}

// The eye and gaze of a perspective projection · view (as apps::camera_pose recovers them).
inline void eye_and_gaze(const glm::dmat4& M, glm::dvec3& eye, glm::dvec3& gaze) {
    const glm::dvec4 r0 = glm::row(M, 0), r1 = glm::row(M, 1), r3 = glm::row(M, 3);
    const glm::dmat3 A = glm::transpose(glm::dmat3(glm::dvec3(r0), glm::dvec3(r1), glm::dvec3(r3)));
    eye = glm::inverse(A) * -glm::dvec3(r0.w, r1.w, r3.w);
    glm::dvec4 centre = glm::inverse(M) * glm::dvec4(0, 0, 0, 1);
    centre /= centre.w;
    gaze = glm::normalize(glm::dvec3(centre) - eye);
}

// Draws the prepared frame's draws with `shader` into a cleared frame; `after`
// sees the renderer (e.g. to read its depth) before it goes.
template <class Depth, class Shader, class After>
ImageF draw(const apps::PreparedFrame& f, const Shader& shader, const lab4::SamplePattern& pattern, lab4::ShadingRate rate,
            const glm::vec4& clear, RunReport& report, After&& after) {
    lab4::SampleRenderer<Depth, Shader> r(f.rq.options.threads);
    Framebuffer fb(f.plan.width, f.plan.height);
    fb.clear(clear);
    lab4::SampleOptions o;
    o.pattern = pattern;
    o.rate = rate;
    o.cull = f.plan.cull;
    r.render(f.view.draws, o, fb, report, shader);
    after(r);
    return fb.color();
}
template <class Depth, class Shader>
ImageF draw(const apps::PreparedFrame& f, const Shader& shader, const glm::vec4& clear, RunReport& report) {
    return draw<Depth>(f, shader, lab4::SamplePattern{}, lab4::ShadingRate::per_pixel, clear, report, [](auto&) {});
}
// As the frame is drawn: with Lab 5's z-buffer when the plan has one (not for a flat
// scene, nor while Lab 5 is unfinished), else in submission order.
template <class Shader>
ImageF draw_planned(const apps::PreparedFrame& f, const Shader& shader, const lab4::SamplePattern& pattern,
                    lab4::ShadingRate rate, const glm::vec4& clear, RunReport& report) {
    if (f.plan.depth) return draw<engine::ZBuffer>(f, shader, pattern, rate, clear, report, [](auto&) {});
    return draw<lab4::NoDepth>(f, shader, pattern, rate, clear, report, [](auto&) {});
}
template <class Shader>
ImageF draw_planned(const apps::PreparedFrame& f, const Shader& shader, const glm::vec4& clear, RunReport& report) {
    return draw_planned(f, shader, lab4::SamplePattern{}, lab4::ShadingRate::per_pixel, clear, report);
}

struct NormalShader {
    static constexpr bool uses_vertices = true;
    const apps::SceneShading* sh = nullptr;
    lab6::ShadingFrequency frequency = lab6::ShadingFrequency::phong;
    glm::vec4 shade(const lab4::FragmentIn& f) const {
        const lab6::LitDraw* d = lit_of(*sh, f.draw);
        if (!d || !d->lit || d->vertices.empty()) return {0.25f, 0.25f, 0.25f, 1.0f};  // unlit: no normals
        const lab6::FragmentIn in = apps::lab6_fragment(*d, f);
        const lab6::ShadingFrequency fq =
            frequency == lab6::ShadingFrequency::gouraud ? lab6::ShadingFrequency::phong : frequency;
        const lab6::Surface s = lab8::fragment_surface(in, fq, d->uniforms.double_sided);
        return glm::vec4(0.5f + 0.5f * s.normal, 1.0f);
    }
};

// uv (mip = false) or the level of detail of the draw's base-colour texture.
struct UvShader {
    static constexpr bool uses_vertices = true;
    const apps::SceneShading* sh = nullptr;
    bool mip = false;
    glm::vec4 shade(const lab4::FragmentIn& f) const {
        const lab7::TexturedDraw* td = tex_of(*sh, f.draw);
        if (!td) return {0.2f, 0.2f, 0.2f, 1.0f};  // no texture sampled: no uv
        const std::size_t b = 3 * static_cast<std::size_t>(f.primitive);
        const std::span<const std::uint32_t> idx = f.call->indices;
        const std::array<glm::dvec2, 3> uv{glm::dvec2(td->uvs[idx[b]]), glm::dvec2(td->uvs[idx[b + 1]]),
                                           glm::dvec2(td->uvs[idx[b + 2]])};
        const lab7::UvSample s = lab7::uv_at(*f.vertices, uv, f.position, lab7::Interpolation::perspective, mip);
        if (!mip) {
            const double u = s.uv.x - std::floor(s.uv.x), v = s.uv.y - std::floor(s.uv.y);
            return {static_cast<float>(u), static_cast<float>(v), 0.0f, 1.0f};
        }
        const ImageF& l0 = td->texture->level0();
        return glm::vec4(level_colour(lab7::mip_level(s.d, l0.width(), l0.height())), 1.0f);
    }
};

struct TriangleShader {
    static constexpr bool constant_per_triangle = true;
    static constexpr bool uses_vertices = false;
    glm::vec4 shade(const lab4::FragmentIn& f) const { return id_colour(triangle_key(f.draw, f.primitive)); }
};

// Counts every fragment of a pixel (a pixel belongs to one tile, drawn by one worker: no race).
struct CountShader {
    static constexpr bool uses_vertices = false;
    std::vector<int>* counts = nullptr;
    int width = 0;
    glm::vec4 shade(const lab4::FragmentIn& f) const {
        ++(*counts)[static_cast<std::size_t>(f.y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(f.x)];
        return glm::vec4(1.0f);
    }
};

// Per sample of one pixel: every triangle shaded there, in order (the last is the visible one).
struct SampleRecorder {
    static constexpr bool uses_vertices = false;
    int px = 0, py = 0;
    std::array<std::vector<std::uint64_t>, lab4::kMaxSamples>* hits = nullptr;
    glm::vec4 shade(const lab4::FragmentIn& f) const {
        if (f.x == px && f.y == py && f.sample >= 0 && f.sample < lab4::kMaxSamples)
            (*hits)[static_cast<std::size_t>(f.sample)].push_back(triangle_key(f.draw, f.primitive));
        return id_colour(triangle_key(f.draw, f.primitive));
    }
};

inline std::string tri_json(std::uint64_t k) {
    return fmt::format("{{\"draw\":{},\"primitive\":{}}}", k >> 32, k & 0xffffffffu);
}

}  // namespace detail

// Draws debug view `name` (not "final") of the prepared frame. `pixel`: the
// picked pixel of the coverage view (x, y from the bottom-left; < 0 = the centre);
// `light`: the shadow map view's light (< 0 = the first with a map). `final_image`
// is the frame's own picture where a view needs it (coverage). NotImplemented from
// a lab function propagates (the caller reports it).
inline ImageF draw_debug_view(std::string_view name, const apps::PreparedFrame& f, glm::ivec2 pixel, int light,
                              RunReport& report, DebugInfo& info) {
    using namespace detail;
    const int w = f.plan.width, h = f.plan.height;
    const glm::vec4 black(0.0f, 0.0f, 0.0f, 1.0f);
    if (name == "depth" || name == "window-depth") {
        std::vector<float> depth(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), lab5::kDepthClear);
        draw<engine::ZBuffer>(f, lab4::FlatShader{}, lab4::SamplePattern{}, lab4::ShadingRate::per_pixel, black, report,
                            [&](auto& r) {
                                for (int y = 0; y < h; ++y)
                                    for (int x = 0; x < w; ++x)
                                        depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
                                              static_cast<std::size_t>(x)] = r.depth().depth(x, y);
                            });
        ImageF img(w, h, 4);
        if (name == "window-depth") {
            // Stretched from the nearest stored d (black) to 1 (white): the raw values of a
            // perspective camera all crowd near 1 (the legend says how near).
            float lo = 1.0f;
            for (float d : depth) lo = std::min(lo, d);
            const float span = 1.0f - lo;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const float d = std::clamp(depth[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)], 0.0f, 1.0f);
                    const float v = span > 0.0f ? (d - lo) / span : d;
                    for (int c = 0; c < 3; ++c) img.at(x, y, c) = v;
                    img.at(x, y, 3) = 1.0f;
                }
            info.legend = fmt::format("window depth d, stretched: black = the nearest stored d = {:.6f}, white = 1 (the far plane "
                                      "and the background); every d on screen lies in [{:.4f}, 1], so most of the depth "
                                      "buffer's range is spent near the camera",
                                      lo, lo);
            info.json = fmt::format(",\"range\":[{:.9g},1]", lo);
            return img;
        }
        glm::dvec3 eye, gaze;
        eye_and_gaze(f.vp, eye, gaze);
        const glm::dmat4 inv = glm::inverse(f.vp);
        std::vector<double> t(depth.size(), -1.0);
        double lo = 1e300, hi = -1e300;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
                if (!(depth[i] < lab5::kDepthClear)) continue;
                const glm::dvec4 ndc(2.0 * (x + 0.5) / w - 1.0, 2.0 * (y + 0.5) / h - 1.0, 1.0 - 2.0 * depth[i], 1.0);
                glm::dvec4 p = inv * ndc;
                p /= p.w;
                t[i] = glm::dot(glm::dvec3(p) - eye, gaze);
                lo = std::min(lo, t[i]), hi = std::max(hi, t[i]);
            }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
                const float v = t[i] < 0.0 ? 1.0f : hi > lo ? static_cast<float>(0.9 * (t[i] - lo) / (hi - lo)) : 0.0f;
                for (int c = 0; c < 3; ++c) img.at(x, y, c) = v;
                img.at(x, y, 3) = 1.0f;
            }
        if (lo > hi) lo = hi = 0.0;
        info.legend = fmt::format("linear depth along the gaze: {:.4g} (black) to {:.4g} (grey 0.9); background white", lo, hi);
        info.json = fmt::format(",\"range\":[{:.9g},{:.9g}]", lo, hi);
        return img;
    }
    if (name == "normals") {
        NormalShader s;
        s.sh = &f.shading;
        s.frequency = f.rq.shading.lighting == apps::Lighting::flat ? lab6::ShadingFrequency::flat : lab6::ShadingFrequency::phong;
        info.legend = f.shading.any_lit ? "0.5 + 0.5 n: +x red, +y green, +z blue; unlit draws dark grey"
                                        : "nothing is lit, so no draw has normals (dark grey)";
        return draw_planned(f, s, black, report);
    }
    if (name == "uv" || name == "mip") {
        UvShader s;
        s.sh = &f.shading;
        s.mip = name == "mip";
        info.legend = s.mip ? "level 0 red, 1 orange, 2 yellow, 3 green, 4 cyan, 5 blue, 6 violet, 7 magenta, 8+ white; "
                              "magnified (< 0) pale red; untextured dark grey"
                            : "fract(u) red, fract(v) green; untextured draws dark grey";
        return draw_planned(f, s, black, report);
    }
    if (name == "triangles") {
        info.legend = "one colour per triangle; the background black";
        try {
            return draw_planned(f, TriangleShader{}, black, report);
        } catch (const NotImplemented& e) {
            const std::string what = e.what();
            if (what.find("lab 4:") == std::string::npos && what.find("lab 5:") == std::string::npos) throw;
            // Labs 4-5 unfinished: Lab 3's flat renderer, one draw of 3 vertices per triangle, in
            // submission order (no depth test).
            std::vector<glm::vec3> corners;
            std::vector<lab3::DrawCall> tris;
            std::size_t n = 0;
            for (const lab3::DrawCall& d : f.view.draws) n += d.indices.size() / 3;
            corners.reserve(3 * n);
            static const std::uint32_t kIndices[3] = {0, 1, 2};
            for (std::size_t k = 0; k < f.view.draws.size(); ++k) {
                const lab3::DrawCall& d = f.view.draws[k];
                for (std::size_t t = 0; t + 2 < d.indices.size(); t += 3) {
                    const std::size_t at = corners.size();
                    for (int v = 0; v < 3; ++v) corners.push_back(d.positions[d.indices[t + static_cast<std::size_t>(v)]]);
                    lab3::DrawCall one;
                    one.positions = std::span<const glm::vec3>(corners.data() + at, 3);
                    one.indices = kIndices;
                    one.mvp = d.mvp;
                    one.color = id_colour(triangle_key(static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(t / 3)));
                    tris.push_back(one);
                }
            }
            lab3::FlatRenderer r(f.rq.options.threads);
            Framebuffer fb(w, h);
            fb.clear(black);
            r.render(tris, f.plan.cull, fb, report);
            info.legend = fmt::format("one colour per triangle, drawn by Lab 3's renderer in submission order (no depth "
                                      "test: {})", apps::detail::unfinished(e));
            return fb.color();
        }
    }
    if (name == "overdraw") {
        std::vector<int> counts(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
        CountShader s;
        s.counts = &counts;
        s.width = w;
        std::string lab3_only;  // why Lab 4's sample renderer could not count (Lab 3's coverage did)
        try {
            draw<lab4::NoDepth>(f, s, black, report);
        } catch (const NotImplemented& e) {
            if (std::string_view(e.what()).find("lab 4:") == std::string_view::npos) throw;
            // Lab 4 unfinished: as the triangles view, Lab 3's own path. Its front end (clip,
            // setup, bins) and cover_tile, one pixel centre per pixel, every triangle counted
            // in every tile it covers (no depth test): the same count as Lab 4's at one sample.
            lab3_only = apps::detail::unfinished(e);
            std::fill(counts.begin(), counts.end(), 0);
            ThreadPool pool(f.rq.options.threads);
            lab3::FrontEnd fe;
            lab3::FrontEndOptions fo;
            fo.cull = f.plan.cull;
            fe.run(pool, f.view.draws, w, h, fo, report);
            for_each_tile(pool, fe.grid(), fe.bins(), [&](const PixelRect& tile, std::span<const std::uint32_t> bin, int) {
                CoverageMask m;  // a pixel belongs to one tile, drawn by one worker: no race
                for (const std::uint32_t i : bin) {
                    if (lab3::cover_tile(fe.setup(i), tile, m) == 0) continue;
                    for (int j = 0; j < tile.height(); ++j)
                        for (std::uint64_t row = m.rows[static_cast<std::size_t>(j)]; row; row &= row - 1) {
                            const int x = tile.x0 + std::countr_zero(row), y = tile.y0 + j;
                            if (x < w && y < h)
                                ++counts[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
                        }
                }
            });
        }
        ImageF img(w, h, 4);
        long long total = 0, covered = 0;
        int most = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const int c = counts[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
                total += c, covered += c > 0, most = std::max(most, c);
                const glm::vec3 col = count_colour(c);
                for (int k = 0; k < 3; ++k) img.at(x, y, k) = col[k];
                img.at(x, y, 3) = 1.0f;
            }
        info.legend = fmt::format("fragments per covered pixel: {:.2f} on average, {} at most (1 blue, 2 green, 3 yellow, "
                                  "4 orange, 5-7 red, 8+ white){}",
                                  covered ? static_cast<double>(total) / static_cast<double>(covered) : 0.0, most,
                                  lab3_only.empty() ? std::string()
                                                    : fmt::format("; counted by Lab 3's coverage (cover_tile), without Lab "
                                                                  "4's sample renderer: {}",
                                                                  lab3_only));
        info.json = fmt::format(",\"fragments\":{},\"covered_pixels\":{},\"most\":{}", total, covered, most);
        return img;
    }
    if (name == "coverage") {
        const int px = pixel.x >= 0 && pixel.x < w ? pixel.x : w / 2, py = pixel.y >= 0 && pixel.y < h ? pixel.y : h / 2;
        // The picture with MSAA 4x (Lab 4's method table), then the samples of the picked pixel.
        apps::RenderRequest rq = f.rq;
        apps::set_method(rq, lab4::find_method("msaa4"));
        ImageF img = apps::detail::render_shaded(f.plan, rq, f.view.draws, report, f.shading, f.shadows, f.env_or_null());
        apps::finish_frame(f, img, report);
        std::array<std::vector<std::uint64_t>, lab4::kMaxSamples> hits;
        SampleRecorder rec;
        rec.px = px, rec.py = py, rec.hits = &hits;
        const lab4::SamplePattern pattern = lab4::msaa4_pattern();
        RunReport scratch;
        draw_planned(f, rec, pattern, lab4::ShadingRate::per_sample, black, scratch);
        std::string samples;
        int covered = 0;
        for (int s = 0; s < pattern.count; ++s) {
            const auto& hs = hits[static_cast<std::size_t>(s)];
            std::string list;
            for (const std::uint64_t k : hs) list += (list.empty() ? "" : ",") + tri_json(k);
            const glm::vec4 c = hs.empty() ? glm::vec4(0.0f) : id_colour(hs.back());
            covered += !hs.empty();
            samples += fmt::format("{}{{\"offset\":[{:.6g},{:.6g}],\"hits\":[{}],\"visible\":{},\"colour\":[{:.4g},{:.4g},{:.4g}]}}",
                                   s ? "," : "", static_cast<double>(pattern.offset[static_cast<std::size_t>(s)].x) / 256.0,
                                   static_cast<double>(pattern.offset[static_cast<std::size_t>(s)].y) / 256.0, list,
                                   hs.empty() ? "null" : tri_json(hs.back()), c.r, c.g, c.b);
        }
        const float* p = &img.at(px, py, 0);
        info.legend = fmt::format("pixel ({}, {}): {} of {} samples covered; the pixel is their average (the resolve)", px, py,
                                  covered, pattern.count);
        info.json = fmt::format(",\"pixel\":[{},{}],\"samples\":[{}],\"resolved\":[{:.6g},{:.6g},{:.6g}]", px, py, samples,
                                p[0], p[1], p[2]);
        // Mark the pixel: a yellow square around it, two pixels away.
        for (int d = -3; d <= 3; ++d)
            for (const glm::ivec2 q : {glm::ivec2(px + d, py - 3), glm::ivec2(px + d, py + 3), glm::ivec2(px - 3, py + d),
                                       glm::ivec2(px + 3, py + d)})
                if (q.x >= 0 && q.x < w && q.y >= 0 && q.y < h) {
                    img.at(q.x, q.y, 0) = 1.0f, img.at(q.x, q.y, 1) = 0.9f, img.at(q.x, q.y, 2) = 0.0f;
                }
        return img;
    }
    if (name == "shadow-map") {
        const apps::SceneShadows& sh = f.shadows;
        int li = -1;
        for (std::size_t i = 0; i < sh.set.per_light.size(); ++i)
            if (sh.set.per_light[i] && (light < 0 || static_cast<int>(i) == light)) {
                li = static_cast<int>(i);
                break;
            }
        if (li < 0) {  // the caller says why: the plan's shadow-pass line, or this
            std::string with;
            for (std::size_t i = 0; i < sh.set.per_light.size(); ++i)
                if (sh.set.per_light[i]) with += (with.empty() ? "" : ", ") + std::to_string(i);
            if (light >= 0 && !with.empty())
                info.legend = fmt::format("light {} has no shadow map (the lights with one: {})", light, with);
            return {};
        }
        const lab8::LightShadow& ls = *sh.set.per_light[static_cast<std::size_t>(li)];
        const int n = static_cast<int>(ls.maps.size());
        const int cols = n >= 6 ? 3 : n, rows = n >= 6 ? 2 : 1;
        const int cell = std::max(1, std::min(w / std::max(cols, 1), h / rows));
        ImageF img(w, h, 4);
        img.fill(0.0f);
        std::string faces;
        for (int k = 0; k < n; ++k) {
            const lab8::ShadowMap& m = ls.maps[static_cast<std::size_t>(k)];
            float lo = 1.0f, hi = 0.0f;
            for (float d : m.depth)
                if (d < 1.0f) lo = std::min(lo, d), hi = std::max(hi, d);
            const bool skipped = m.width <= 1 && m.height <= 1;
            const int ox = (k % cols) * cell, oy = h - (k / cols + 1) * cell;  // the first row at the top
            for (int y = 0; y < cell; ++y)
                for (int x = 0; x < cell; ++x) {
                    const int X = ox + x, Y = oy + y;
                    if (X < 0 || X >= w || Y < 0 || Y >= h) continue;
                    glm::vec3 col(0.35f, 0.05f, 0.05f);  // a face with no pass
                    if (!skipped) {
                        const int i = std::min(m.width - 1, x * m.width / cell), j = std::min(m.height - 1, y * m.height / cell);
                        const float d = m.at(i, j);
                        col = d >= 1.0f ? glm::vec3(1.0f) : glm::vec3(hi > lo ? 0.9f * (d - lo) / (hi - lo) : 0.0f);
                    }
                    if (x == 0 || y == 0) col = glm::vec3(0.3f, 0.3f, 0.6f);  // cell borders
                    for (int c = 0; c < 3; ++c) img.at(X, Y, c) = col[c];
                    img.at(X, Y, 3) = 1.0f;
                }
            faces += fmt::format("{}{{\"size\":{},\"pass\":{},\"range\":[{:.9g},{:.9g}]}}", k ? "," : "", m.width,
                                 skipped ? "false" : "true", lo, hi);
        }
        info.legend = fmt::format("light {}: {} map(s){}; window depth of the light's camera, nearest black, nothing drawn "
                                  "white{}",
                                  li, n, n >= 6 ? " (cube faces +x -x +y / -y +z -z)" : "",
                                  n >= 6 ? "; dark red: a face with no pass (it sees no visible lit receiver)" : "");
        info.json = fmt::format(",\"light\":{},\"faces\":[{}]", li, faces);
        return img;
    }
    return {};
}

}  // namespace rasterlab::view

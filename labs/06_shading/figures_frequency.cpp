// Lab 6 figures through the renderer: the shading frequencies (着色频率) flat,
// Gouraud and Phong on UV spheres at five tessellations, against a reference
// that ray-casts the exact sphere per pixel and shades it with the analytic
// normal; the error beside the median render time.
//
// Setup (the same for every method): 512×512, one sample per pixel, back-face
// culling, no depth buffer (one convex sphere), one thread (the renderer is
// bit-identical at any thread count; one thread keeps times comparable).
// Light and material: the benchmark's variant (b) constants (ambient 0.05,
// k_d 0.7, k_s 0.4, p 64, a 30 cd point light at (3, 5, 2)), eye (0, 0.4, 3.2).
// Error: mean |displayed − reference| over the pixels either image covers
// (so silhouette error counts), in display units (1 = full scale), mean of
// the three channels; and the same over the pixels both cover ("interior").
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "02_viewing/viewing.hpp"
#include "06_shading/shade_draw.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/label.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/plot.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/timer.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab6;

const glm::vec4 kClear(0.0f, 0.0f, 0.0f, 0.0f);  // alpha 0 marks "not covered"
const glm::vec3 kEye(0.0f, 0.4f, 3.2f);
constexpr float kFovy = 0.7853981634f;  // 45°

Uniforms study_uniforms(ShadingFrequency f) {
    Uniforms u;
    u.frequency = f;
    u.eye = kEye;
    u.ambient = glm::vec3(1.0f);
    PunctualLight l;
    l.type = Light::Type::point;
    l.position = {3.0f, 5.0f, 2.0f};
    l.intensity = 30.0f;
    u.lights = {l};
    u.material.k_a = glm::vec3(0.05f);
    u.material.k_d = glm::vec3(0.7f);
    u.material.k_s = glm::vec3(0.4f);
    u.material.p = 64.0f;
    return u;
}

glm::dmat4 view_proj(int w, int h) {
    const glm::mat4 view = lab2::view_matrix(kEye, -kEye, glm::vec3(0, 1, 0));
    const glm::mat4 proj = lab2::m_clip(kFovy, float(w) / float(h), -0.1f, -100.0f);
    return glm::dmat4(proj) * glm::dmat4(view);
}

// The reference: per pixel centre, the ray from the eye meets the unit sphere
// at P; shade with the exact normal P.
ImageF reference_image(int w, int h) {
    const Uniforms u = study_uniforms(ShadingFrequency::phong);
    const glm::dmat4 inv = glm::inverse(view_proj(w, h));
    ImageF img(w, h, 4, 0.0f);
    const glm::dvec3 e(kEye);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec2 ndc(2.0 * (x + 0.5) / w - 1.0, 2.0 * (y + 0.5) / h - 1.0);
            const glm::dvec4 q = inv * glm::dvec4(ndc, -0.5, 1.0);  // any point on the pixel's ray
            const glm::dvec3 d = glm::normalize(glm::dvec3(q) / q.w - e);
            const double b = glm::dot(e, d), c = glm::dot(e, e) - 1.0, disc = b * b - c;
            if (disc < 0) continue;
            const glm::dvec3 P = e + (-b - std::sqrt(disc)) * d;
            const Vec3 n = Vec3(glm::normalize(P));
            const Color col = to_display(blinn_phong({Vec3(P), n}, u.eye, u.material, u.lights, u.ambient), ToneMap::clamp);
            float* p = img.pixel(x, y);
            p[0] = col.r;
            p[1] = col.g;
            p[2] = col.b;
            p[3] = 1.0f;
        }
    return img;
}

// One method of the study, ready to render frames: its mesh, renderer,
// framebuffer and a frame() that runs Vertex Processing + the renderer.
struct Method {
    Mesh mesh;
    std::vector<lab3::DrawCall> calls;
    std::vector<LitDraw> lit;
    Framebuffer fb;
    std::function<void()> frame;
    std::vector<double> ms;
    long long triangles = 0;
};

template <ShadingFrequency F>
std::unique_ptr<Method> make_method(int segments, int rings, int w, int h) {
    auto m = std::make_unique<Method>();
    m->mesh = make_uv_sphere(segments, rings, 1.0f);
    const Primitive& p = m->mesh.primitives[0];
    lab3::DrawCall call;
    call.positions = p.positions;
    call.indices = p.indices;
    call.mvp = view_proj(w, h);
    m->calls = {call};
    m->fb = Framebuffer(w, h);
    m->triangles = static_cast<long long>(triangle_count(p));
    auto renderer = std::make_shared<lab4::SampleRenderer<lab4::NoDepth, BlinnPhongShader<F>>>(1);
    Method* self = m.get();
    m->frame = [self, renderer] {
        const Primitive& q = self->mesh.primitives[0];
        self->lit.clear();  // Vertex Processing is part of the frame's time
        self->lit.push_back(vertex_stage(q.positions, q.normals, q.indices, study_uniforms(F)));
        BlinnPhongShader<F> shader;
        shader.draws = &self->lit;
        lab4::SampleOptions o;
        o.cull = CullMode::back;
        self->fb.clear(kClear);
        RunReport report;
        renderer->render(self->calls, o, self->fb, report, shader);
    };
    return m;
}

std::unique_ptr<Method> make_any(int f, int seg, int rings, int w, int h) {
    switch (f) {
        case 0: return make_method<ShadingFrequency::flat>(seg, rings, w, h);
        case 1: return make_method<ShadingFrequency::gouraud>(seg, rings, w, h);
        default: return make_method<ShadingFrequency::phong>(seg, rings, w, h);
    }
}

struct Errors {
    double all = 0, interior = 0;
};

Errors compare(const ImageF& got, const ImageF& ref) {
    double s_all = 0, s_in = 0;
    long n_all = 0, n_in = 0;
    for (int y = 0; y < ref.height(); ++y)
        for (int x = 0; x < ref.width(); ++x) {
            const float* a = got.pixel(x, y);
            const float* b = ref.pixel(x, y);
            const bool ca = a[3] > 0.0f, cb = b[3] > 0.0f;
            if (!ca && !cb) continue;
            double d = 0;
            for (int c = 0; c < 3; ++c) d += std::abs(double(ca ? a[c] : 0.0f) - double(cb ? b[c] : 0.0f));
            d /= 3;
            s_all += d;
            ++n_all;
            if (ca && cb) {
                s_in += d;
                ++n_in;
            }
        }
    return {n_all ? s_all / n_all : 0.0, n_in ? s_in / n_in : 0.0};
}

const int kLevels[5][2] = {{8, 4}, {16, 8}, {32, 16}, {64, 32}, {128, 64}};
const char* kNames[3] = {"flat", "Gouraud", "Phong"};

// Opaque black background for display.
ImageF rgb(const ImageF& rgba) {
    ImageF out(rgba.width(), rgba.height(), 3, 0.0f);
    for (int y = 0; y < rgba.height(); ++y)
        for (int x = 0; x < rgba.width(); ++x)
            for (int c = 0; c < 3; ++c) out.at(x, y, c) = rgba.at(x, y, c) * (rgba.at(x, y, 3) > 0.0f ? 1.0f : 0.0f);
    return out;
}

}  // namespace

RASTERLAB_FIGURE(frequency_grid, 6,
                 "Shading frequencies (着色频率) on UV spheres: rows flat, Gouraud, Phong (top to bottom); columns "
                 "8×4, 16×8, 32×16, 64×32, 128×64 segments×rings, then the exact sphere (reference)") {
    const int s = 192, gap = 4;
    const ImageF ref = reference_image(s, s);
    std::vector<ImageF> cells;  // row-major, flat's row on top
    std::vector<std::string> columns;
    for (int f = 0; f < 3; ++f) {
        for (int k = 0; k < 5; ++k) {
            const auto m = make_any(f, kLevels[k][0], kLevels[k][1], s, s);
            m->frame();
            cells.push_back(rgb(m->fb.color()));
            if (f == 0) columns.push_back(fmt::format("{}x{}\n{} triangles", kLevels[k][0], kLevels[k][1], m->triangles));
        }
        cells.push_back(rgb(ref));
    }
    columns.push_back("exact sphere\n(reference)");
    write_png(ctx.png(), labelled_grid(cells, 6, columns, {kNames[0], kNames[1], kNames[2]}, gap));
}

RASTERLAB_FIGURE(frequency_error, 6,
                 "Shading-frequency error against the exact sphere (mean |error| over covered pixels, 512×512) vs "
                 "triangle count and vs median frame time (1 thread); the best-trade-off front is marked") {
    const int w = 512, h = 512, runs = 15;
    const ImageF ref = reference_image(w, h);
    struct Row {
        int f, seg, rings;
        long long tris;
        double ms, err, err_in;
    };
    std::vector<std::unique_ptr<Method>> methods;
    std::vector<Row> rows;
    for (int f = 0; f < 3; ++f)
        for (const auto& lv : kLevels) {
            methods.push_back(make_any(f, lv[0], lv[1], w, h));
            methods.back()->frame();  // warm-up
            rows.push_back({f, lv[0], lv[1], methods.back()->triangles, 0, 0, 0});
        }
    // Rounds interleave the methods, so that a slow phase of a shared machine
    // hits all of them alike (as the llvmpipe benchmark does).
    for (int round = 0; round < runs; ++round)
        for (auto& m : methods) {
            const Timer t;
            m->frame();
            m->ms.push_back(t.ms());
        }
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Errors e = compare(methods[i]->fb.color(), ref);
        rows[i].ms = summarize_ms(methods[i]->ms).median_ms;
        rows[i].err = e.all;
        rows[i].err_in = e.interior;
    }
    // The front: no other method is both faster and more accurate.
    std::vector<bool> front(rows.size(), true);
    for (std::size_t i = 0; i < rows.size(); ++i)
        for (std::size_t j = 0; j < rows.size(); ++j)
            if (j != i && rows[j].ms <= rows[i].ms && rows[j].err <= rows[i].err &&
                (rows[j].ms < rows[i].ms || rows[j].err < rows[i].err))
                front[i] = false;
    Plot by_tris, by_time;
    by_tris.title = "error vs geometry";
    by_tris.xlabel = "triangles";
    by_tris.ylabel = "mean |error| (display units)";
    by_time.title = "error vs time";
    by_time.xlabel = "median frame time (ms, 1 thread)";
    by_time.ylabel = by_tris.ylabel;
    by_tris.logx = by_tris.logy = by_time.logx = by_time.logy = true;
    for (int f = 0; f < 3; ++f) {
        Series a, b;
        a.title = b.title = kNames[f];
        a.style = b.style = "linespoints";
        a.options = b.options = "lw 2 pt 7";
        for (const Row& r : rows)
            if (r.f == f) {
                a.x.push_back(double(r.tris));
                a.y.push_back(r.err);
                b.x.push_back(r.ms);
                b.y.push_back(r.err);
            }
        by_tris.series.push_back(a);
        by_time.series.push_back(b);
    }
    Series fr;
    fr.title = "best trade-off front";
    fr.style = "linespoints";
    fr.options = "lw 1 dt 2 pt 6 ps 2.5 lc rgb 'black'";
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < rows.size(); ++i)
        if (front[i]) order.push_back(i);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return rows[a].ms < rows[b].ms; });
    for (std::size_t i : order) {
        fr.x.push_back(rows[i].ms);
        fr.y.push_back(rows[i].err);
    }
    by_time.series.push_back(fr);
    write_plots(ctx.png(), {by_tris, by_time}, 1, 2);
    // The table, as CSV and as Markdown rows for the handout.
    std::string md = "| frequency | segments×rings | triangles | median ms | mean error | interior error | front |\n"
                     "|---|---|---|---|---|---|---|\n";
    std::string csv = "frequency,segments,rings,triangles,median_ms,mean_error,interior_error,front\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const Row& r = rows[i];
        md += fmt::format("| {} | {}×{} | {} | {:.2f} | {:.4f} | {:.4f} | {} |\n", kNames[r.f], r.seg, r.rings, r.tris,
                          r.ms, r.err, r.err_in, front[i] ? "yes" : "");
        csv += fmt::format("{},{},{},{},{:.4f},{:.6f},{:.6f},{}\n", kNames[r.f], r.seg, r.rings, r.tris, r.ms, r.err,
                           r.err_in, front[i] ? 1 : 0);
    }
    std::ofstream(ctx.side("_table.md")) << md;
    std::ofstream(ctx.side("_table.csv")) << csv;
    ctx.notes.push_back(fmt::format("{} methods; table in {}", rows.size(), ctx.side("_table.md").filename().string()));
}

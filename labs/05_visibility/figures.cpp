// Lab 5 figures: where the painter's algorithm fails (a cycle, an
// interpenetration), the z-buffer's answer, why MSAA needs depth per sample,
// why the z-buffer cannot do transparency, and the benchmark scene with its
// depth buffer. They run the labs of the current build.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <numeric>
#include <random>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "03_rasterization/scene_draws.hpp"
#include "04_antialiasing/sampling.hpp"
#include "05_visibility/renderer.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/label.hpp"
#include "rasterlab/plot.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/timer.hpp"
#include "rasterlab/engine/counters.hpp"

namespace {

using namespace rasterlab;
using lab3::DrawCall;

// Screen-space triangles (x, y in pixels, z = NDC z, near = +1) as draw calls,
// one per triangle, each with its colour.
struct ScreenScene {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
    std::vector<glm::vec4> colors;
    glm::dmat4 mvp{1.0};

    ScreenScene(const std::vector<std::array<glm::dvec3, 3>>& tris, std::vector<glm::vec4> c, int w, int h)
        : colors(std::move(c)) {
        for (const auto& t : tris)
            for (const glm::dvec3& p : t) {
                indices.push_back(static_cast<std::uint32_t>(positions.size()));
                positions.emplace_back(p);
            }
        mvp = glm::dmat4(glm::dvec4(2.0 / w, 0, 0, 0), glm::dvec4(0, 2.0 / h, 0, 0), glm::dvec4(0, 0, 1, 0),
                         glm::dvec4(-1, -1, 0, 1));
    }
    std::vector<DrawCall> draws(const std::vector<int>& order) const {
        std::vector<DrawCall> d;
        for (int i : order) {
            DrawCall c;
            c.positions = positions;
            c.indices = std::span<const std::uint32_t>(indices).subspan(static_cast<std::size_t>(3 * i), 3);
            c.mvp = mvp;
            c.color = colors[static_cast<std::size_t>(i)];
            d.push_back(c);
        }
        return d;
    }
};

lab4::SampleOptions options_for(int samples) {
    lab4::SampleOptions o;
    o.cull = CullMode::none;
    if (samples == 4) {
        o.pattern = lab4::msaa4_pattern();
        o.rate = lab4::ShadingRate::per_pixel;
    }
    return o;
}

// Renders with a given renderer (reused across frames: storage is kept).
template <class Renderer>
ImageF render_on(Renderer& r, const std::vector<DrawCall>& draws, int w, int h, int samples, glm::vec4 bg) {
    Framebuffer fb(w, h);
    fb.clear(bg);
    RunReport report;
    r.render(draws, options_for(samples), fb, report);
    return fb.color();
}

template <class Depth>
ImageF render(const std::vector<DrawCall>& draws, int w, int h, int samples = 1, glm::vec4 bg = {1, 1, 1, 1}) {
    lab4::SampleRenderer<Depth> r(1);
    return render_on(r, draws, w, h, samples, bg);
}

long long count_differing(const ImageF& a, const ImageF& b) {
    long long n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            for (int c = 0; c < 3; ++c)
                if (a.at(x, y, c) != b.at(x, y, c)) {
                    ++n;
                    break;
                }
    return n;
}

double ndc(double window_depth) { return 1.0 - 2.0 * window_depth; }

// The same constructions as the tests (tests/lab05/lab05_util.hpp).
std::vector<std::array<glm::dvec3, 3>> cyclic_triple() {
    std::vector<std::array<glm::dvec3, 3>> t;
    const double pi = 3.14159265358979323846;
    std::array<glm::dvec2, 3> V;
    for (int k = 0; k < 3; ++k) {
        const double a = pi / 2 + 2 * pi * k / 3;
        V[static_cast<std::size_t>(k)] = glm::dvec2(48.3, 47.7) + 30.0 * glm::dvec2(std::cos(a), std::sin(a));
    }
    for (int k = 0; k < 3; ++k) {
        const glm::dvec2 a = V[static_cast<std::size_t>(k)], b = V[static_cast<std::size_t>((k + 1) % 3)];
        const glm::dvec2 u = glm::normalize(b - a), n(-u.y, u.x);
        const glm::dvec2 base = a - 12.0 * u, tip = b + 12.0 * u;
        t.push_back({glm::dvec3(base - 7.0 * n, ndc(0.8)), glm::dvec3(tip, ndc(0.2)), glm::dvec3(base + 7.0 * n, ndc(0.8))});
    }
    return t;
}

std::vector<std::array<double, 3>> depths_of(const std::vector<std::array<glm::dvec3, 3>>& tris) {
    std::vector<std::array<double, 3>> d;
    for (const auto& t : tris) d.push_back({(1 - t[0].z) / 2, (1 - t[1].z) / 2, (1 - t[2].z) / 2});
    return d;
}

const glm::vec4 kRed(0.85f, 0.2f, 0.15f, 1), kGreen(0.2f, 0.65f, 0.3f, 1), kBlue(0.2f, 0.35f, 0.85f, 1);

}  // namespace

RASTERLAB_FIGURE(painter_cyclic_overlap, 5,
                 "Painter's algorithm (画家算法) on three cyclically overlapping triangles: left, far-to-near by "
                 "mean depth; middle, the best of all 6 orders; right, the z-buffer (深度缓冲), which is right "
                 "everywhere — no order of whole triangles is") {
    const int w = 96, h = 96;
    const auto tris = cyclic_triple();
    const ScreenScene sc(tris, {kRed, kGreen, kBlue}, w, h);
    const std::vector<int> order = lab5::painter_order(depths_of(tris));
    const ImageF z = render<engine::ZBuffer>(sc.draws(order), w, h);
    const ImageF painter = render<lab4::NoDepth>(sc.draws(order), w, h);
    std::vector<int> o{0, 1, 2}, best = o;
    long long best_wrong = -1;
    do {
        const long long n = count_differing(render<lab4::NoDepth>(sc.draws(o), w, h), z);
        if (best_wrong < 0 || n < best_wrong) best_wrong = n, best = o;
    } while (std::next_permutation(o.begin(), o.end()));
    const ImageF best_img = render<lab4::NoDepth>(sc.draws(best), w, h);
    write_png(ctx.png(), labelled_row({lab4::enlarge(painter, 4), lab4::enlarge(best_img, 4), lab4::enlarge(z, 4)},
                                      {"painter: far to near by mean depth", "painter: best of the 6 orders", "z-buffer"}, 12));
    ctx.notes.push_back(fmt::format("painter order {} {} {}: {} pixels wrong; best of the 6 orders: {} pixels wrong",
                                    order[0], order[1], order[2], count_differing(painter, z), best_wrong));
}

RASTERLAB_FIGURE(painter_interpenetration, 5,
                 "Two triangles that pass through each other: the painter draws one wholly over the other "
                 "(left: far-to-near order; middle: the other order); the z-buffer (right) shows the "
                 "intersection line") {
    const int w = 80, h = 60;
    const std::vector<std::array<glm::dvec3, 3>> tris{
        {glm::dvec3(5.2, 4.9, ndc(0.2)), glm::dvec3(75.1, 8.3, ndc(0.8)), glm::dvec3(38.7, 56.2, ndc(0.5))},
        {glm::dvec3(4.1, 10.6, ndc(0.75)), glm::dvec3(76.3, 6.2, ndc(0.25)), glm::dvec3(41.9, 55.4, ndc(0.5))},
    };
    const ScreenScene sc(tris, {kRed, kBlue}, w, h);
    const std::vector<int> order = lab5::painter_order(depths_of(tris));
    const std::vector<int> other{order[1], order[0]};
    const ImageF z = render<engine::ZBuffer>(sc.draws(order), w, h);
    const ImageF p1 = render<lab4::NoDepth>(sc.draws(order), w, h), p2 = render<lab4::NoDepth>(sc.draws(other), w, h);
    write_png(ctx.png(), labelled_row({lab4::enlarge(p1, 5), lab4::enlarge(p2, 5), lab4::enlarge(z, 5)},
                                      {"painter: far to near", "painter: the other order", "z-buffer"}, 12));
    ctx.notes.push_back(fmt::format("pixels wrong: {} and {} for the two orders, 0 for the z-buffer",
                                    count_differing(p1, z), count_differing(p2, z)));
}

RASTERLAB_FIGURE(msaa_depth_per_sample, 5,
                 "4x MSAA with a near red triangle drawn before a far blue background: depth per SAMPLE "
                 "(left) blends the edge; one depth per PIXEL (right) rejects the background's samples in edge "
                 "pixels, which keep the black clear colour (\"结合msaa的话z-buffer需要对每个采样点记录深度\")") {
    const int w = 64, h = 48;
    const std::vector<std::array<glm::dvec3, 3>> tris{
        {glm::dvec3(8.3, 5.6, ndc(0.3)), glm::dvec3(55.1, 12.7, ndc(0.3)), glm::dvec3(21.9, 41.3, ndc(0.3))},
        {glm::dvec3(-2.3, -2.1, ndc(0.8)), glm::dvec3(66.2, -2.4, ndc(0.8)), glm::dvec3(66.1, 50.3, ndc(0.8))},
        {glm::dvec3(-2.3, -2.1, ndc(0.8)), glm::dvec3(66.1, 50.3, ndc(0.8)), glm::dvec3(-2.2, 50.2, ndc(0.8))},
    };
    const ScreenScene sc(tris, {kRed, kBlue, kBlue}, w, h);
    const std::vector<DrawCall> d = sc.draws({0, 1, 2});
    const ImageF good = render<engine::ZBuffer>(d, w, h, 4, {0, 0, 0, 1});
    const ImageF bad = render<lab5::PixelDepth>(d, w, h, 4, {0, 0, 0, 1});
    write_png(ctx.png(), labelled_row({lab4::enlarge(good, 8), lab4::enlarge(bad, 8)},
                                      {"4x MSAA, depth per sample", "4x MSAA, depth per pixel (wrong)"}, 12));
    ctx.notes.push_back(fmt::format("{} pixels differ between per-sample and per-pixel depth", count_differing(good, bad)));
}

RASTERLAB_FIGURE(transparency_limitation, 5,
                 "The z-buffer cannot handle transparent objects (无法处理透明物体): a 50 % transparent blue "
                 "triangle over an opaque red one, blended with what is already in the frame buffer. Left: "
                 "opaque drawn first — right. Right: transparent drawn first — it wrote its depth, so the red "
                 "triangle behind it is rejected and never shows through") {
    // Drawn here with Lab 5's own functions (the renderer does not blend):
    // per triangle, coverage, depth_test_tile with write, then "over" blending.
    const int w = 80, h = 60;
    struct T {
        std::array<lab3::ScreenVertex, 3> v;
        glm::vec4 c;
    };
    const std::vector<T> tris{
        {{lab3::ScreenVertex{6.2, 8.3, ndc(0.7), 1}, {70.4, 10.1, ndc(0.7), 1}, {30.6, 55.2, ndc(0.7), 1}}, kRed},
        {{lab3::ScreenVertex{18.3, 3.1, ndc(0.3), 1}, {76.2, 30.4, ndc(0.3), 1}, {40.1, 57.3, ndc(0.3), 1}},
         glm::vec4(0.2f, 0.35f, 0.85f, 0.5f)},
    };
    auto draw = [&](const std::vector<int>& order) {
        ImageF img(w, h, 4, 1.0f);
        std::vector<float> depth(static_cast<std::size_t>(w) * h, lab5::kDepthClear);
        for (int i : order) {
            const T& t = tris[static_cast<std::size_t>(i)];
            std::array<lab3::FixedVec2, 3> s;
            for (int k = 0; k < 3; ++k)
                s[static_cast<std::size_t>(k)] = lab3::snap({t.v[static_cast<std::size_t>(k)].x, t.v[static_cast<std::size_t>(k)].y});
            lab3::TriangleSetup setup;
            if (!lab3::setup_triangle(s, CullMode::none, setup)) continue;
            const lab5::DepthPlane plane = lab5::depth_plane(setup, t.v);
            for (int ty = 0; ty < h; ty += kTileSize)
                for (int tx = 0; tx < w; tx += kTileSize) {
                    const PixelRect tile{tx, ty, std::min(tx + kTileSize, w), std::min(ty + kTileSize, h)};
                    CoverageMask m;
                    if (lab3::cover_tile(setup, tile, m) == 0) continue;
                    lab5::depth_test_tile(plane, lab3::FixedVec2{0, 0}, m, lab5::DepthTarget{depth.data(), w, h}, true);
                    for (int y = tile.y0; y < tile.y1; ++y)
                        for (int x = tile.x0; x < tile.x1; ++x)
                            if (m.covered(x, y))
                                for (int c = 0; c < 3; ++c)
                                    img.at(x, y, c) = t.c.a * t.c[c] + (1 - t.c.a) * img.at(x, y, c);
                }
        }
        return img;
    };
    const ImageF right = draw({0, 1}), wrong = draw({1, 0});
    write_png(ctx.png(), labelled_row({lab4::enlarge(right, 5), lab4::enlarge(wrong, 5)},
                                      {"opaque drawn first (right)", "transparent drawn first (wrong)"}, 12));
    ctx.notes.push_back(fmt::format("{} pixels differ between the two orders", count_differing(right, wrong)));
}

RASTERLAB_FIGURE(benchmark_depth, 5,
                 "The benchmark scene with the depth test (left; compare Lab 3's benchmark_flat, where the "
                 "ground covers the sphere) and its depth buffer (right: window depth d, near 0 = black, "
                 "far 1 = white, shown as d^64 so that the nonlinear range is visible)") {
    const Scene scene = make_benchmark_scene();
    const int w = 960, h = 540;
    lab3::SceneView view = lab3::flatten_scene(scene, w, h);
    const glm::vec4 colours[] = {{0.9f, 0.45f, 0.1f, 1.0f}, {0.25f, 0.55f, 0.25f, 1.0f}};
    for (std::size_t i = 0; i < view.draws.size(); ++i) view.draws[i].color = colours[i % 2];
    lab5::DepthRenderer<> r;
    r.depth().count_rejected(true);
    lab4::SampleOptions o;
    o.cull = CullMode::back;
    Framebuffer fb(w, h);
    fb.clear({0.2f, 0.3f, 0.4f, 1.0f});
    RunReport report;
    r.render(view.draws, o, fb, report);
    lab5::record_early_depth(r, report);
    ImageF depth(w, h, 4, 1.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float v = std::pow(r.depth().depth(x, y), 64.0f);
            for (int c = 0; c < 3; ++c) depth.at(x, y, c) = v;
        }
    write_png(ctx.png(), labelled_row({fb.color(), depth}, {"with the depth test", "depth buffer d^64 (near black, far white)"}, 8));
    ctx.notes.push_back(fmt::format("{} fragments shaded, {} rejected by the early depth test",
                                    report.count(counters::fragments),
                                    report.count(counters::fragments_rejected_early)));
}

namespace {

// Exact visibility of screen-space triangles at sample points (the figure's
// reference): the nearest triangle containing the point, with the top-left
// rule, in exact integer arithmetic on the snapped vertices, depth by exact
// barycentric interpolation in double.
struct ExactScene {
    std::vector<std::array<lab3::FixedVec2, 3>> v;
    std::vector<std::array<double, 3>> d;  // window depths
    int inside(std::size_t t, std::int64_t px, std::int64_t py) const {  // 1 inside, 0 outside
        const auto& p = v[t];
        __extension__ typedef __int128 I;
        const I area = I(p[1].x - p[0].x) * (p[2].y - p[0].y) - I(p[1].y - p[0].y) * (p[2].x - p[0].x);
        if (area == 0) return 0;
        const int sign = area > 0 ? 1 : -1;
        for (int i = 0; i < 3; ++i) {
            const auto& a = p[static_cast<std::size_t>((i + 1) % 3)];
            const auto& b = p[static_cast<std::size_t>((i + 2) % 3)];
            const I e = sign * (I(b.x - a.x) * (py - a.y) - I(b.y - a.y) * (px - a.x));
            const I ea = sign * I(a.y - b.y), eb = sign * I(b.x - a.x);
            const bool top_left = ea > 0 || (ea == 0 && eb < 0);
            if (e < 0 || (e == 0 && !top_left)) return 0;
        }
        return 1;
    }
    double depth(std::size_t t, double x, double y) const {
        const auto& p = v[t];
        const double x0 = p[0].x / 256.0, y0 = p[0].y / 256.0, x1 = p[1].x / 256.0, y1 = p[1].y / 256.0,
                     x2 = p[2].x / 256.0, y2 = p[2].y / 256.0;
        const double area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
        const double w1 = ((x - x0) * (y2 - y0) - (y - y0) * (x2 - x0)) / area;
        const double w2 = ((x1 - x0) * (y - y0) - (y1 - y0) * (x - x0)) / area;
        return (1 - w1 - w2) * d[t][0] + w1 * d[t][1] + w2 * d[t][2];
    }
    // The expected colour of pixel (x, y) with the given sample offsets.
    glm::vec4 colour(int x, int y, std::span<const lab3::FixedVec2> offs, const std::vector<glm::vec4>& col, glm::vec4 bg) const {
        glm::vec4 sum(0.0f);
        for (const lab3::FixedVec2& o : offs) {
            const std::int64_t px = std::int64_t{x} * 256 + 128 + o.x, py = std::int64_t{y} * 256 + 128 + o.y;
            double best = 1.0;
            glm::vec4 c = bg;
            for (std::size_t t = 0; t < v.size(); ++t) {
                if (!inside(t, px, py)) continue;
                const double z = depth(t, px / 256.0, py / 256.0);
                if (z < best) best = z, c = col[t];
            }
            sum += c;
        }
        return sum / static_cast<float>(offs.size());
    }
};

double fraction_wrong(const ImageF& img, const ImageF& ref) {
    long long n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            for (int c = 0; c < 3; ++c)
                if (std::abs(img.at(x, y, c) - ref.at(x, y, c)) > 1e-4f) {
                    ++n;
                    break;
                }
    return static_cast<double>(n) / (static_cast<double>(img.width()) * img.height());
}

}  // namespace

RASTERLAB_FIGURE(visibility_methods, 5,
                 "Visibility methods on 300 random interpenetrating triangles (320x240): the fraction of pixels "
                 "differing from exact visibility (at the pixel centre for one sample; the exact 4-sample mean for "
                 "MSAA) against the median time of 7 frames (renderer reused, one thread, framebuffer allocation and clear included); "
                 "the best-trade-off front is marked") {
    const int w = 320, h = 240, n = 300;
    std::mt19937 rng(2026);
    std::uniform_real_distribution<double> px(-30, w + 30), py(-30, h + 30), dz(0.05, 0.95), jitter(-40, 40);
    std::uniform_real_distribution<float> cc(0.1f, 0.95f);
    std::vector<std::array<glm::dvec3, 3>> tris;
    std::vector<glm::vec4> colours;
    ExactScene exact;
    for (int i = 0; i < n; ++i) {
        const glm::dvec2 c(px(rng), py(rng));
        std::array<glm::dvec3, 3> t;
        std::array<lab3::FixedVec2, 3> s;
        std::array<double, 3> d;
        for (int k = 0; k < 3; ++k) {
            // On the 1/256 grid, so snapping changes nothing and the exact scene is the drawn one.
            const double x = std::round((c.x + jitter(rng)) * 256) / 256, y = std::round((c.y + jitter(rng)) * 256) / 256;
            d[static_cast<std::size_t>(k)] = dz(rng);
            t[static_cast<std::size_t>(k)] = glm::dvec3(x, y, ndc(d[static_cast<std::size_t>(k)]));
            s[static_cast<std::size_t>(k)] = {static_cast<std::int64_t>(x * 256), static_cast<std::int64_t>(y * 256)};
        }
        tris.push_back(t);
        exact.v.push_back(s);
        exact.d.push_back(d);
        colours.emplace_back(cc(rng), cc(rng), cc(rng), 1.0f);
    }
    const glm::vec4 bg(1, 1, 1, 1);
    const ScreenScene sc(tris, colours, w, h);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    const lab4::SamplePattern msaa = lab4::msaa4_pattern();
    ImageF ref1(w, h, 4), ref4(w, h, 4);
    const lab3::FixedVec2 centre[1] = {{0, 0}};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::vec4 a = exact.colour(x, y, centre, colours, bg);
            const glm::vec4 b = exact.colour(x, y, std::span<const lab3::FixedVec2>(msaa.offset.data(), 4), colours, bg);
            for (int c = 0; c < 4; ++c) ref1.at(x, y, c) = a[c], ref4.at(x, y, c) = b[c];
        }
    struct Method {
        std::string name;
        std::function<ImageF()> run;
        const ImageF* ref;
    };
    lab4::SampleRenderer<lab4::NoDepth> r_painter(1);
    lab4::SampleRenderer<engine::ZBuffer> r_z(1), r_z4(1);
    lab4::SampleRenderer<lab5::PixelDepth> r_p4(1);
    const std::vector<DrawCall> in_order = sc.draws(order);
    const std::vector<Method> methods{
        {"painter (sort by mean depth, no depth buffer)", [&] {
             std::vector<std::array<double, 3>> d(exact.d.begin(), exact.d.end());
             return render_on(r_painter, sc.draws(lab5::painter_order(d)), w, h, 1, bg);
         }, &ref1},
        {"z-buffer, 1 sample", [&] { return render_on(r_z, in_order, w, h, 1, bg); }, &ref1},
        {"4x MSAA, depth per pixel (wrong)", [&] { return render_on(r_p4, in_order, w, h, 4, bg); }, &ref4},
        {"4x MSAA, depth per sample", [&] { return render_on(r_z4, in_order, w, h, 4, bg); }, &ref4},
    };
    Plot plot;
    plot.title = "visibility: error against time (300 triangles, 320x240)";
    plot.xlabel = "median time per frame (ms, 1 thread)";
    plot.ylabel = "fraction of pixels wrong";
    plot.logy = true;
    std::vector<std::pair<double, double>> pts;
    std::string table = "| method | pixels wrong (vs exact) | median ms |\n|---|---|---|\n";
    for (const Method& m : methods) {
        std::vector<double> ms;
        ImageF img;
        for (int k = 0; k < 7; ++k) {
            Timer t;
            img = m.run();
            ms.push_back(t.ms());
        }
        const double err = std::max(fraction_wrong(img, *m.ref), 1e-6);  // log axis: 0 drawn at 1e-6
        const double med = summarize_ms(ms).median_ms;
        pts.emplace_back(med, err);
        plot.series.push_back({m.name, {med}, {err}, "points", "pt 7 ps 2"});
        table += fmt::format("| {} | {:.4f} % | {:.2f} |\n", m.name, 100.0 * fraction_wrong(img, *m.ref), med);
        ctx.notes.push_back(fmt::format("{}: {:.4f} % wrong, {:.2f} ms", m.name, 100.0 * fraction_wrong(img, *m.ref), med));
    }
    // The front: methods no other method beats in both error and time.
    std::vector<std::pair<double, double>> front;
    for (const auto& p : pts) {
        bool dominated = false;
        for (const auto& q : pts)
            dominated = dominated || (q.first <= p.first && q.second <= p.second && q != p);
        if (!dominated) front.push_back(p);
    }
    std::sort(front.begin(), front.end());
    Series f{"best-trade-off front", {}, {}, "lines", "dt 2 lw 2 lc rgb '#555555'"};
    for (const auto& p : front) f.x.push_back(p.first), f.y.push_back(p.second);
    plot.series.push_back(f);
    plot.extra = {"set key right top", "set yrange [5e-7:1]",
                  "set label 'exact (0 wrong) is drawn at 1e-6' at graph 0.3, first 1.6e-6"};
    write_plot(ctx.png(), plot);
    std::ofstream(ctx.side("_table.md")) << table;
}

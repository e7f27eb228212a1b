// Lab 3 figures: coverage of one triangle (sample points and bounding box), the
// top-left rule on shared edges, and the benchmark scene flat-coloured. They run
// the labs of the current build, so a student's figures show their own code.
#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "03_rasterization/scene_draws.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/engine/counters.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab3;

// A pixel-grid diagram: each pixel of a small screen drawn as a cell x cell
// square, so sample points, edges and boxes can be drawn on top.
struct Diagram {
    int w, h, cell;
    ImageF img;
    Diagram(int w_, int h_, int cell_) : w(w_), h(h_), cell(cell_), img(w_ * cell_, h_ * cell_, 3, 1.0f) {}

    void put(int x, int y, glm::vec3 c) {
        if (x < 0 || y < 0 || x >= img.width() || y >= img.height()) return;
        float* p = img.pixel(x, y);
        p[0] = c.r;
        p[1] = c.g;
        p[2] = c.b;
    }
    void fill_pixel(int px, int py, glm::vec3 c) {
        for (int y = 1; y < cell; ++y)  // leave a 1-pixel grid line
            for (int x = 1; x < cell; ++x) put(px * cell + x, py * cell + y, c);
    }
    void grid(glm::vec3 c) {
        for (int y = 0; y < img.height(); ++y)
            for (int x = 0; x < img.width(); ++x)
                if (x % cell == 0 || y % cell == 0) put(x, y, c);
    }
    // A disc at screen position (sx, sy) in pixels of the small screen.
    void dot(double sx, double sy, double radius, glm::vec3 c) {
        const double cx = sx * cell, cy = sy * cell;
        for (int y = int(cy - radius) - 1; y <= int(cy + radius) + 1; ++y)
            for (int x = int(cx - radius) - 1; x <= int(cx + radius) + 1; ++x)
                if ((x + 0.5 - cx) * (x + 0.5 - cx) + (y + 0.5 - cy) * (y + 0.5 - cy) <= radius * radius) put(x, y, c);
    }
    // A segment between two small-screen positions, `width` output pixels wide.
    void line(glm::dvec2 a, glm::dvec2 b, double width, glm::vec3 c) {
        a *= cell;
        b *= cell;
        const glm::dvec2 d = b - a;
        const double len2 = glm::dot(d, d);
        const int x0 = int(std::min(a.x, b.x) - width) - 1, x1 = int(std::max(a.x, b.x) + width) + 1;
        const int y0 = int(std::min(a.y, b.y) - width) - 1, y1 = int(std::max(a.y, b.y) + width) + 1;
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const glm::dvec2 p(x + 0.5, y + 0.5);
                const double t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0, 1.0) : 0.0;
                if (glm::length(p - (a + t * d)) <= 0.5 * width) put(x, y, c);
            }
    }
    void rect(const PixelRect& r, double width, glm::vec3 c) {
        const glm::dvec2 p0(r.x0, r.y0), p1(r.x1, r.y0), p2(r.x1, r.y1), p3(r.x0, r.y1);
        line(p0, p1, width, c);
        line(p1, p2, width, c);
        line(p2, p3, width, c);
        line(p3, p0, width, c);
    }
};

glm::dvec2 to_px(const FixedVec2& v) { return {double(v.x) / 256.0, double(v.y) / 256.0}; }

// Covers one triangle over a whole small screen (one tile).
CoverageMask cover(const std::array<FixedVec2, 3>& v, int w, int h, int& n) {
    TriangleSetup s;
    CoverageMask m;
    m.tile = {0, 0, w, h};
    n = 0;
    if (setup_triangle(v, CullMode::none, s)) n = cover_tile(s, {0, 0, w, h}, m);
    return m;
}

}  // namespace

RASTERLAB_FIGURE(coverage_sample_points, 3,
                 "Rasterizing one triangle: a pixel is covered when its centre (the sample point) is inside; "
                 "only centres inside the bounding box (包围盒, orange) are tested") {
    const int w = 16, h = 12;
    const std::array<FixedVec2, 3> v{snap({1.7, 1.2}), snap({14.6, 4.3}), snap({5.2, 10.8})};
    int n = 0;
    const CoverageMask m = cover(v, w, h, n);
    const PixelRect box = bounding_box(v, {0, 0, w, h});
    Diagram d(w, h, 32);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            d.fill_pixel(x, y, m.covered(x, y) ? glm::vec3(0.55f, 0.75f, 0.95f)
                                               : (box.contains(x, y) ? glm::vec3(0.93f) : glm::vec3(1.0f)));
    d.grid(glm::vec3(0.75f));
    d.rect(box, 3, glm::vec3(0.9f, 0.4f, 0.1f));
    for (int i = 0; i < 3; ++i) d.line(to_px(v[static_cast<std::size_t>(i)]), to_px(v[static_cast<std::size_t>((i + 1) % 3)]), 2.5, glm::vec3(0.05f));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            d.dot(x + 0.5, y + 0.5, 4, m.covered(x, y) ? glm::vec3(0.0f, 0.15f, 0.5f) : glm::vec3(0.6f));
    write_png(ctx.png(), d.img);
    ctx.notes.push_back(fmt::format("{} of {} pixels covered; bounding box {}x{} = {} centres tested", n, w * h,
                                    box.width(), box.height(), box.area()));
}

RASTERLAB_FIGURE(top_left_rule, 3,
                 "The top-left rule: centres exactly on an edge shared by two triangles (ringed) go to exactly one "
                 "of them — the one for which the edge is a top or left edge") {
    const int w = 12, h = 10;
    // A square of vertices on pixel centres, split along its diagonal, plus a
    // horizontal neighbour sharing the line y = 6.5: many centres lie on edges.
    const std::vector<std::array<FixedVec2, 3>> tris{
        {snap({1.5, 1.5}), snap({8.5, 1.5}), snap({8.5, 6.5})},
        {snap({1.5, 1.5}), snap({8.5, 6.5}), snap({1.5, 6.5})},
        {snap({1.5, 6.5}), snap({8.5, 6.5}), snap({5.0, 9.5})},
        {snap({8.5, 1.5}), snap({11.5, 4.0}), snap({8.5, 6.5})},
    };
    const glm::vec3 colours[] = {{0.55f, 0.75f, 0.95f}, {0.95f, 0.7f, 0.45f}, {0.6f, 0.85f, 0.55f}, {0.85f, 0.6f, 0.85f}};
    std::vector<int> owner(static_cast<std::size_t>(w * h), -1), count(static_cast<std::size_t>(w * h), 0);
    for (std::size_t t = 0; t < tris.size(); ++t) {
        int n = 0;
        const CoverageMask m = cover(tris[t], w, h, n);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (m.covered(x, y)) {
                    owner[static_cast<std::size_t>(y * w + x)] = static_cast<int>(t);
                    ++count[static_cast<std::size_t>(y * w + x)];
                }
    }
    Diagram d(w, h, 32);
    int twice = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int o = owner[static_cast<std::size_t>(y * w + x)];
            twice += count[static_cast<std::size_t>(y * w + x)] > 1;
            d.fill_pixel(x, y, o < 0 ? glm::vec3(1.0f) : colours[o]);
        }
    d.grid(glm::vec3(0.75f));
    for (const auto& t : tris)
        for (int i = 0; i < 3; ++i) d.line(to_px(t[static_cast<std::size_t>(i)]), to_px(t[static_cast<std::size_t>((i + 1) % 3)]), 2, glm::vec3(0.05f));
    // Ring the centres that lie exactly on some edge (exact integer test).
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const FixedVec2 c{x * 256 + 128, y * 256 + 128};
            bool on_edge = false;
            for (const auto& t : tris)
                for (int i = 0; i < 3; ++i) {
                    const FixedVec2 p = t[static_cast<std::size_t>(i)], q = t[static_cast<std::size_t>((i + 1) % 3)];
                    const std::int64_t cr = (q.x - p.x) * (c.y - p.y) - (q.y - p.y) * (c.x - p.x);
                    const bool within = std::min(p.x, q.x) <= c.x && c.x <= std::max(p.x, q.x) &&
                                        std::min(p.y, q.y) <= c.y && c.y <= std::max(p.y, q.y);
                    on_edge = on_edge || (cr == 0 && within);
                }
            if (on_edge) d.dot(x + 0.5, y + 0.5, 7, glm::vec3(0.8f, 0.1f, 0.1f));
            d.dot(x + 0.5, y + 0.5, 4, owner[static_cast<std::size_t>(y * w + x)] >= 0 ? glm::vec3(0.0f) : glm::vec3(0.6f));
        }
    write_png(ctx.png(), d.img);
    ctx.notes.push_back(fmt::format("centres covered twice: {}", twice));
}

RASTERLAB_FIGURE(benchmark_flat, 3,
                 "The benchmark scene rasterized with flat colour and no depth test (Lab 5 adds it): the ground, "
                 "drawn second, covers the sphere's lower half") {
    const Scene scene = make_benchmark_scene();
    const int w = 960, h = 540;
    SceneView view = flatten_scene(scene, w, h);
    const glm::vec4 colours[] = {{0.9f, 0.45f, 0.1f, 1.0f}, {0.25f, 0.55f, 0.25f, 1.0f}};
    for (std::size_t i = 0; i < view.draws.size(); ++i) view.draws[i].color = colours[i % 2];
    Framebuffer fb(w, h);
    fb.clear({0.2f, 0.3f, 0.4f, 1.0f});
    FlatRenderer renderer;
    RunReport report;
    renderer.render(view.draws, CullMode::back, fb, report);
    write_png(ctx.png(), fb.color());
    ctx.notes.push_back(fmt::format("{} triangles in, {} rasterized, {} fragments", report.count(counters::triangles_in),
                                    report.count(counters::triangles_rasterized), report.count(counters::fragments)));
}

#pragma once
// Helpers shared by the Lab 4 antialiasing-method tests (public and hidden).
// The brute-force sample test is written here from the notes' cross products
// in 128-bit integers, independently of the code under test.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "04_antialiasing/aa_scenes.hpp"
#include "04_antialiasing/methods.hpp"
#include "04_antialiasing/reference.hpp"
#include "04_antialiasing/sample_draw.hpp"

namespace aatest {

using namespace rasterlab;
using namespace rasterlab::lab4;
using Tri = std::array<lab3::FixedVec2, 3>;

inline lab3::FixedVec2 px(double x, double y) {  // pixels → fixed units (exact for multiples of 1/256)
    return {static_cast<std::int64_t>(x * 256.0), static_cast<std::int64_t>(y * 256.0)};
}

// Is the sample of pixel (x, y) at offset `off` (1/256 px from the centre)
// inside triangle v? Exact, top-left rule, either winding.
inline bool reference_sample_inside(const Tri& v, int x, int y, lab3::FixedVec2 off) {
    __extension__ typedef __int128 I;
    const I sx = I(x) * 256 + 128 + off.x, sy = I(y) * 256 + 128 + off.y;
    const I area = I(v[1].x - v[0].x) * (v[2].y - v[0].y) - I(v[1].y - v[0].y) * (v[2].x - v[0].x);
    if (area == 0) return false;
    const int sign = area > 0 ? 1 : -1;
    for (int i = 0; i < 3; ++i) {
        const lab3::FixedVec2& p = v[static_cast<std::size_t>((i + 1) % 3)];
        const lab3::FixedVec2& q = v[static_cast<std::size_t>((i + 2) % 3)];
        const I e = sign * (I(q.x - p.x) * (sy - p.y) - I(q.y - p.y) * (sx - p.x));
        const I a = sign * I(p.y - q.y), b = sign * I(q.x - p.x);
        const bool top_left = a > 0 || (a == 0 && b < 0);
        if (e < 0 || (e == 0 && !top_left)) return false;
    }
    return true;
}

// One flat-coloured draw of 2D triangles given in pixels (fixed units / 256).
struct FlatDraws {
    std::vector<std::vector<glm::vec3>> positions;
    std::vector<std::vector<std::uint32_t>> indices;
    std::vector<lab3::DrawCall> draws;
    void add(const std::vector<Tri>& tris, const glm::vec4& colour, int w, int h) {
        positions.emplace_back();
        indices.emplace_back();
        for (const Tri& t : tris)
            for (const lab3::FixedVec2& v : t) {
                indices.back().push_back(static_cast<std::uint32_t>(positions.back().size()));
                positions.back().push_back({static_cast<float>(v.x) / 256.0f, static_cast<float>(v.y) / 256.0f, 0.0f});
            }
        lab3::DrawCall d;
        d.mvp = pixel_to_clip(w, h);
        d.color = colour;
        draws.push_back(d);
        // Spans re-pointed after every add (the vectors may have moved).
        for (std::size_t i = 0; i < draws.size(); ++i) {
            draws[i].positions = positions[i];
            draws[i].indices = indices[i];
        }
    }
};

// Renders with a method; returns the image and the report's counters.
inline ImageF render_method(const Method& m, std::span<const lab3::DrawCall> draws, int w, int h,
                            const glm::vec4& background, CullMode cull, RunReport* report = nullptr, int threads = 1) {
    MethodRenderer<> r(threads);
    RunReport local;
    return r.render(m, draws, w, h, background, cull, report ? *report : local);
}

// Area of triangle t (pixels) inside pixel (x, y)'s square, by OpenCV's convex
// polygon intersection: independent of Lab4.T6.
inline double opencv_coverage(const std::array<glm::dvec2, 3>& t, int x, int y) {
    const double lx = std::min({t[0].x, t[1].x, t[2].x}), hx = std::max({t[0].x, t[1].x, t[2].x});
    const double ly = std::min({t[0].y, t[1].y, t[2].y}), hy = std::max({t[0].y, t[1].y, t[2].y});
    if (hx <= x || lx >= x + 1 || hy <= y || ly >= y + 1) return 0.0;
    // Relative to the pixel corner, so float keeps the 1/256 px positions exact.
    std::vector<cv::Point2f> tri, sq{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, out;
    const double cross = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[1].y - t[0].y) * (t[2].x - t[0].x);
    if (cross == 0) return 0.0;
    const int order[2][3] = {{0, 1, 2}, {0, 2, 1}};
    for (int k : order[cross > 0 ? 0 : 1])
        tri.emplace_back(static_cast<float>(t[static_cast<std::size_t>(k)].x - x), static_cast<float>(t[static_cast<std::size_t>(k)].y - y));
    const float a = cv::intersectConvexConvex(tri, sq, out, true);
    return a > 0 ? static_cast<double>(a) : 0.0;
}

// The exact-coverage reference of a FrontEnd's triangles (draw order, no
// overlaps assumed), with OpenCV's areas. Also returns max Σ coverage.
inline Reference opencv_reference(const lab3::FrontEnd& fe, const glm::vec4& background) {
    const int w = fe.width(), h = fe.height();
    std::vector<double> sum(static_cast<std::size_t>(w) * h * 5, 0.0);
    for (std::size_t i = 0; i < fe.size(); ++i) {
        const lab3::TriangleSetup& s = fe.setup(i);
        std::array<glm::dvec2, 3> t;
        for (std::size_t k = 0; k < 3; ++k) t[k] = {s.v[k].x / 256.0, s.v[k].y / 256.0};
        const int x0 = std::max(0, static_cast<int>(std::floor(std::min({t[0].x, t[1].x, t[2].x}))));
        const int x1 = std::min(w - 1, static_cast<int>(std::floor(std::max({t[0].x, t[1].x, t[2].x}))));
        const int y0 = std::max(0, static_cast<int>(std::floor(std::min({t[0].y, t[1].y, t[2].y}))));
        const int y1 = std::min(h - 1, static_cast<int>(std::floor(std::max({t[0].y, t[1].y, t[2].y}))));
        const glm::vec4 c = fe.draws()[fe.draw_index(i)].color;
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double a = opencv_coverage(t, x, y);
                if (a <= 0) continue;
                double* p = &sum[(static_cast<std::size_t>(y) * w + x) * 5];
                for (int k = 0; k < 4; ++k) p[k] += a * c[k];
                p[4] += a;
            }
    }
    Reference r;
    r.image = ImageF(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double* p = &sum[(static_cast<std::size_t>(y) * w + x) * 5];
            r.max_coverage_sum = std::max(r.max_coverage_sum, p[4]);
            const double rest = std::max(0.0, 1.0 - p[4]);
            for (int k = 0; k < 4; ++k) r.image.at(x, y, k) = static_cast<float>(p[k] + rest * background[k]);
        }
    return r;
}

// The exact-coverage reference of a scene, by OpenCV (the triangles: Lab 3's FrontEnd).
inline Reference opencv_scene_reference(const AaScene& s) {
    ThreadPool pool(1);
    lab3::FrontEnd fe;
    lab3::FrontEndOptions o;
    o.cull = s.cull;
    o.box_margin = kMaxSampleOffset;  // keep triangles that cover no pixel centre
    RunReport report;
    const std::vector<lab3::DrawCall> draws = s.draws();
    fe.run(pool, draws, s.width, s.height, o, report);
    return opencv_reference(fe, s.background);
}

// The resolve's stated tolerance (Lab4.T3, kResolveTolerance): a resolved value
// `got` is right when |got − mean| ≤ 2⁻¹⁹·mean_abs, mean_abs = (Σ|sᵢ|)/n. That
// admits any float or double summation order (a float sum of 16 samples errs by
// under 18·2⁻²⁴·mean_abs); every mistake the tests look for is off by far more.
inline bool resolve_within(double got, double mean, double mean_abs) {
    return std::abs(got - mean) <= kResolveTolerance * mean_abs;
}
// A pixel whose samples all hold one colour c resolves to c within the tolerance.
inline bool resolves_to(const float* px, const glm::vec4& c, int channels = 4) {
    for (int k = 0; k < channels; ++k)
        if (!resolve_within(px[k], c[k], std::abs(c[k]))) return false;
    return true;
}

inline ErrorStats scene_error(const Method& m, const AaScene& s, const Reference& ref) {
    const std::vector<lab3::DrawCall> draws = s.draws();
    return error_against(render_method(m, draws, s.width, s.height, s.background, s.cull), ref.image);
}

}  // namespace aatest

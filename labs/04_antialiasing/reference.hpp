#pragma once
// The reference every antialiasing method is measured against: the exact area
// coverage of each pixel (the box-filtered ideal of 「抗锯齿方法」: "像素的颜色为
// 该像素内各颜色的均值"), built on Lab4.T6 pixel_coverage.
//
// Geometry: the triangles Lab 3's FrontEnd emits (clipped, snapped, culled), so
// the reference sees exactly the triangles the renderer draws; snapping to
// 1/256 px is not aliasing and is not measured.
//
// Combination, in draw order, per pixel:
//   colour = Σ_i a_i · c_i + (1 − Σ_i a_i) · background,   a_i = coverage of triangle i,
// which is the exact box filter when NO TWO TRIANGLES OVERLAP (every point of
// the pixel is then covered by at most one triangle). That is the assumption;
// the result carries max Σ_i a_i so callers can check it (≤ 1 up to rounding
// when it holds; an overlap shows up as a sum > 1 where it happens, and a
// test pins that this check catches it).
#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "03_rasterization/draw.hpp"
#include "04_antialiasing/antialiasing.hpp"
#include "rasterlab/image.hpp"

namespace rasterlab::lab4 {

struct Reference {
    ImageF image;                   // RGBA, row 0 = bottom
    double max_coverage_sum = 0.0;  // max over pixels of Σ_i a_i (≤ 1 without overlaps)
};

// The emitted triangles of a FrontEnd run, with their draw's colour, over
// `background`. Run the FrontEnd with box_margin = kMaxSampleOffset (as the
// sample renderer does for a pattern reaching the pixel's edge): with margin 0
// it drops triangles that cover no pixel CENTRE, which the reference must keep.
inline Reference exact_coverage_reference(const lab3::FrontEnd& fe, const glm::vec4& background) {
    const int w = fe.width(), h = fe.height();
    std::vector<double> sum(static_cast<std::size_t>(w) * h * 5, 0.0);  // r, g, b, a, Σa
    for (std::size_t i = 0; i < fe.size(); ++i) {
        const lab3::TriangleSetup& t = fe.setup(i);
        std::array<Vec2, 3> tri;
        for (int k = 0; k < 3; ++k)
            tri[static_cast<std::size_t>(k)] = Vec2(static_cast<double>(t.v[static_cast<std::size_t>(k)].x) / 256.0,
                                                    static_cast<double>(t.v[static_cast<std::size_t>(k)].y) / 256.0);
        const double lx = std::min({tri[0].x, tri[1].x, tri[2].x}), hx = std::max({tri[0].x, tri[1].x, tri[2].x});
        const double ly = std::min({tri[0].y, tri[1].y, tri[2].y}), hy = std::max({tri[0].y, tri[1].y, tri[2].y});
        const int x0 = std::max(0, static_cast<int>(std::floor(lx))), x1 = std::min(w - 1, static_cast<int>(std::floor(hx)));
        const int y0 = std::max(0, static_cast<int>(std::floor(ly))), y1 = std::min(h - 1, static_cast<int>(std::floor(hy)));
        const glm::vec4 c = fe.draws()[fe.draw_index(i)].color;
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) {
                const double a = pixel_coverage(tri, x, y);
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
            float* o = r.image.pixel(x, y);
            for (int k = 0; k < 4; ++k) o[k] = static_cast<float>(p[k] + rest * background[k]);
        }
    return r;
}

// Error of an image against the reference, over the R, G, B channels of every
// pixel: root mean square and maximum absolute difference (non-finite values
// count as an error of 1 each).
struct ErrorStats {
    double rmse = 0.0, max_abs = 0.0;
};

inline ErrorStats error_against(const ImageF& image, const ImageF& reference) {
    ErrorStats e;
    if (image.width() != reference.width() || image.height() != reference.height() || image.channels() < 3 ||
        reference.channels() < 3)
        throw InputError("error_against", "the image and the reference differ in size or have < 3 channels");
    double sq = 0;
    long long n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            for (int c = 0; c < 3; ++c) {
                double d = std::abs(static_cast<double>(image.at(x, y, c)) - reference.at(x, y, c));
                if (!std::isfinite(d)) d = 1.0;
                sq += d * d;
                e.max_abs = std::max(e.max_abs, d);
                ++n;
            }
    e.rmse = n ? std::sqrt(sq / static_cast<double>(n)) : 0.0;
    return e;
}

}  // namespace rasterlab::lab4

#pragma once
// Helpers shared by the Lab 5 tests (public and hidden).
//
// Screen-space triangles (x, y in pixels, z = NDC z, near = +1) are drawn here
// WITHOUT Lab 3's code: coverage comes from the exact 128-bit reference of the
// Lab 3 tests (tests/lab03/lab03_util.hpp), so these tests exercise only the
// Lab 5 functions. The reference for visibility is computed independently:
// at every pixel centre, the covering triangle whose depth (barycentric
// interpolation of the snapped vertices' window depths, (1 − z)/2, in double)
// is smallest; pixels where the two nearest are closer than `tie` are "ties"
// and excluded from comparisons.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "05_visibility/visibility.hpp"
#include "lab03/lab03_util.hpp"

namespace lab5test {

using namespace rasterlab;
using namespace rasterlab::lab5;
using lab3::FixedVec2;
using lab3::ScreenVertex;
using lab3::TriangleSetup;

struct STri {  // one screen-space triangle: x, y pixels, z = NDC z
    std::array<glm::dvec3, 3> p;
};

inline FixedVec2 snap_px(double x, double y) {
    return {static_cast<std::int64_t>(std::floor(x * 256.0 + 0.5)), static_cast<std::int64_t>(std::floor(y * 256.0 + 0.5))};
}

inline std::array<FixedVec2, 3> snapped(const STri& t) {
    return {snap_px(t.p[0].x, t.p[0].y), snap_px(t.p[1].x, t.p[1].y), snap_px(t.p[2].x, t.p[2].y)};
}

// What depth_plane receives: the snapped vertices (edges are not used by Lab 5)
// and the unsnapped screen vertices.
inline TriangleSetup setup_of(const STri& t) {
    TriangleSetup s;
    s.v = snapped(t);
    s.area2 = (s.v[1].x - s.v[0].x) * (s.v[2].y - s.v[0].y) - (s.v[1].y - s.v[0].y) * (s.v[2].x - s.v[0].x);
    s.front = s.area2 > 0;
    if (s.area2 < 0) s.area2 = -s.area2;
    return s;
}
inline std::array<ScreenVertex, 3> screen_of(const STri& t) {
    std::array<ScreenVertex, 3> v;
    for (int i = 0; i < 3; ++i) v[static_cast<std::size_t>(i)] = {t.p[static_cast<std::size_t>(i)].x, t.p[static_cast<std::size_t>(i)].y, t.p[static_cast<std::size_t>(i)].z, 1.0};
    return v;
}

// The coverage of one triangle in one tile, from the exact reference.
inline CoverageMask reference_mask(const STri& t, const PixelRect& tile) {
    CoverageMask m;
    m.tile = tile;
    const auto v = snapped(t);
    for (int y = tile.y0; y < tile.y1; ++y)
        for (int x = tile.x0; x < tile.x1; ++x)
            if (lab3test::reference_inside(v, x, y))
                m.rows[static_cast<std::size_t>(y - tile.y0)] |= std::uint64_t{1} << (x - tile.x0);
    return m;
}

// Reference window depth of triangle t at the centre of pixel (x, y).
inline double reference_depth(const STri& t, int x, int y) {
    const auto v = snapped(t);
    const double px = x + 0.5, py = y + 0.5;
    const double x0 = v[0].x / 256.0, y0 = v[0].y / 256.0, x1 = v[1].x / 256.0, y1 = v[1].y / 256.0,
                 x2 = v[2].x / 256.0, y2 = v[2].y / 256.0;
    const double area = (x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0);
    const double w1 = ((px - x0) * (y2 - y0) - (py - y0) * (x2 - x0)) / area;
    const double w2 = ((x1 - x0) * (py - y0) - (y1 - y0) * (px - x0)) / area;
    const double w0 = 1.0 - w1 - w2;
    const double d = w0 * (1 - t.p[0].z) / 2 + w1 * (1 - t.p[1].z) / 2 + w2 * (1 - t.p[2].z) / 2;
    return std::clamp(d, 0.0, 1.0);
}

// Visible triangle per pixel by the reference; -1 = none, -2 = a tie.
inline std::vector<int> reference_owner(const std::vector<STri>& tris, int w, int h, double tie = 1e-5) {
    std::vector<int> owner(static_cast<std::size_t>(w) * h, -1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double best = std::numeric_limits<double>::infinity(), second = best;
            int who = -1;
            for (std::size_t i = 0; i < tris.size(); ++i) {
                if (!lab3test::reference_inside(snapped(tris[i]), x, y)) continue;
                const double d = reference_depth(tris[i], x, y);
                if (d >= 1.0) continue;  // at the far plane: fails LESS against the clear value
                if (d < best) {
                    second = best;
                    best = d;
                    who = static_cast<int>(i);
                } else if (d < second) {
                    second = d;
                }
            }
            owner[static_cast<std::size_t>(y) * w + x] = (who >= 0 && second - best < tie) ? -2 : who;
        }
    return owner;
}

// Draws tris in `order` through Lab 5 (depth_plane, depth_test_tile on 64×64
// tiles) and returns the visible triangle per pixel (-1 = none). Also the
// final depth buffer, if asked.
inline std::vector<int> zbuffer_owner(const std::vector<STri>& tris, const std::vector<int>& order, int w, int h,
                                      std::vector<float>* depth_out = nullptr) {
    std::vector<float> depth(static_cast<std::size_t>(w) * h, kDepthClear);
    std::vector<int> owner(depth.size(), -1);
    const DepthTarget target{depth.data(), w, h};
    for (int i : order) {
        const STri& t = tris[static_cast<std::size_t>(i)];
        const DepthPlane plane = depth_plane(setup_of(t), screen_of(t));
        for (int ty = 0; ty < h; ty += kTileSize)
            for (int tx = 0; tx < w; tx += kTileSize) {
                const PixelRect tile{tx, ty, std::min(tx + kTileSize, w), std::min(ty + kTileSize, h)};
                CoverageMask m = reference_mask(t, tile);
                depth_test_tile(plane, FixedVec2{0, 0}, m, target, true);
                for (int y = tile.y0; y < tile.y1; ++y)
                    for (int x = tile.x0; x < tile.x1; ++x)
                        if (m.covered(x, y)) owner[static_cast<std::size_t>(y) * w + x] = i;
            }
    }
    if (depth_out) *depth_out = depth;
    return owner;
}

// Draws whole triangles in `order` with no depth test (the painter): the last
// one covering a pixel owns it.
inline std::vector<int> painter_owner(const std::vector<STri>& tris, const std::vector<int>& order, int w, int h) {
    std::vector<int> owner(static_cast<std::size_t>(w) * h, -1);
    for (int i : order) {
        const auto v = snapped(tris[static_cast<std::size_t>(i)]);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                if (lab3test::reference_inside(v, x, y)) owner[static_cast<std::size_t>(y) * w + x] = i;
    }
    return owner;
}

// Pixels where `a` differs from the reference (ties in the reference skipped).
inline long long differing(const std::vector<int>& a, const std::vector<int>& ref) {
    long long n = 0;
    for (std::size_t i = 0; i < ref.size(); ++i)
        if (ref[i] != -2 && a[i] != ref[i]) ++n;
    return n;
}

// Three thin triangles along the sides of a big triangle, each NEARER than the
// next where they cross and FARTHER than the previous: a cycle (96×96 screen).
// Strip k runs from beyond corner V_k (its wide base, window depth 0.8) to
// beyond corner V_{k+1} (its tip, depth 0.2).
inline std::vector<STri> cyclic_triple() {
    std::vector<STri> t;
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
        const double z_base = 1 - 2 * 0.8, z_tip = 1 - 2 * 0.2;  // NDC z of window depths 0.8, 0.2
        const glm::dvec2 p0 = base - 7.0 * n, p1 = base + 7.0 * n;
        t.push_back({{glm::dvec3(p0, z_base), glm::dvec3(tip, z_tip), glm::dvec3(p1, z_base)}});
    }
    return t;
}

// Two triangles covering the same area that pass through each other: depth
// grows to the right in one and to the left in the other (80×60 screen).
inline std::vector<STri> interpenetrating_pair() {
    return {
        {{glm::dvec3(5.2, 4.9, 1 - 2 * 0.2), glm::dvec3(75.1, 8.3, 1 - 2 * 0.8), glm::dvec3(38.7, 56.2, 1 - 2 * 0.5)}},
        {{glm::dvec3(4.1, 10.6, 1 - 2 * 0.75), glm::dvec3(76.3, 6.2, 1 - 2 * 0.25), glm::dvec3(41.9, 55.4, 1 - 2 * 0.5)}},
    };
}

}  // namespace lab5test

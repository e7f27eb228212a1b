// Lab 3 — rasterization (光栅化): the function bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces every solution block with the student lines after
// it and writes labs/03_rasterization/rasterization.cpp.
// The contract of every function is in labs/03_rasterization/rasterization.hpp.
#include "03_rasterization/rasterization.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "rasterlab/error.hpp"

namespace rasterlab::lab3 {

ClipPolygon clip_triangle(const Vec4& a, const Vec4& b, const Vec4& c, double guard) {
    // BEGIN SOLUTION
    // Signed distance of a clip-space point to clipping plane `plane` (inside ≥ 0).
    auto plane_distance = [](int plane, const Vec4& p, double g) {
        switch (plane) {
            case 0: return p.w - p.z;
            case 1: return p.w + p.z;
            case 2: return g * p.w - p.x;
            case 3: return g * p.w + p.x;
            case 4: return g * p.w - p.y;
            default: return g * p.w + p.y;
        }
    };
    ClipPolygon poly;
    for (const Vec4* p : {&a, &b, &c})
        for (int k = 0; k < 4; ++k)
            if (!std::isfinite((*p)[k])) return poly;  // count 0
    poly.v[0] = {a, Vec3(1, 0, 0)};
    poly.v[1] = {b, Vec3(0, 1, 0)};
    poly.v[2] = {c, Vec3(0, 0, 1)};
    poly.count = 3;

    ClipPolygon next;
    for (int plane = 0; plane < 6; ++plane) {
        std::array<double, kMaxClipVertices> d{};
        bool all_in = true, all_out = true;
        for (int i = 0; i < poly.count; ++i) {
            d[static_cast<std::size_t>(i)] = plane_distance(plane, poly.v[static_cast<std::size_t>(i)].clip, guard);
            all_in = all_in && d[static_cast<std::size_t>(i)] >= 0;
            all_out = all_out && d[static_cast<std::size_t>(i)] < 0;
        }
        if (all_in) continue;  // the common case: nothing to cut
        if (all_out) return ClipPolygon{};
        next.count = 0;
        for (int i = 0; i < poly.count; ++i) {
            const int j = (i + 1) % poly.count;
            const ClipVertex& p = poly.v[static_cast<std::size_t>(i)];
            const ClipVertex& q = poly.v[static_cast<std::size_t>(j)];
            const double dp = d[static_cast<std::size_t>(i)], dq = d[static_cast<std::size_t>(j)];
            if (dp >= 0) next.v[static_cast<std::size_t>(next.count++)] = p;
            if ((dp >= 0) != (dq >= 0)) {
                // Interpolate from the inside vertex, so a shared edge gives the same point.
                const ClipVertex& in = dp >= 0 ? p : q;
                const ClipVertex& out = dp >= 0 ? q : p;
                const double din = dp >= 0 ? dp : dq, dout = dp >= 0 ? dq : dp;
                const double t = din / (din - dout);  // din ≥ 0 > dout: denominator > 0
                next.v[static_cast<std::size_t>(next.count++)] = {in.clip + t * (out.clip - in.clip),
                                                                  in.bary + t * (out.bary - in.bary)};
            }
        }
        poly = next;
        if (poly.count < 3) return ClipPolygon{};
    }
    // On both z planes at once means w = z = 0: a point at the eye, which has no
    // screen position. Only degenerate input gets here; drop it rather than divide by 0.
    for (int i = 0; i < poly.count; ++i)
        if (!(poly.v[static_cast<std::size_t>(i)].clip.w > 0)) return ClipPolygon{};
    return poly;
    // END SOLUTION
    // STUDENT: // TODO(Lab3.T1): 光栅化 › viewport transform — Sutherland–Hodgman in clip space.
    // STUDENT: // Six planes (z ≤ w, z ≥ −w, |x| ≤ G·w, |y| ≤ G·w); interpolate from the inside vertex.
    // STUDENT: throw rasterlab::NotImplemented("lab 3: clip_triangle");
}

ScreenVertex to_screen(const Vec4& clip, int width, int height) {
    // BEGIN SOLUTION
    const double inv_w = 1.0 / clip.w;
    const double hw = 0.5 * width, hh = 0.5 * height;
    return {hw * (clip.x * inv_w) + hw, hh * (clip.y * inv_w) + hh, clip.z * inv_w, inv_w};
    // END SOLUTION
    // STUDENT: // TODO(Lab3.T2): 光栅化 › viewport transform — divide by w, then M_viewport.
    // STUDENT: throw rasterlab::NotImplemented("lab 3: to_screen");
}

FixedVec2 snap(const Vec2& screen) {
    // BEGIN SOLUTION
    auto one = [](double v) -> std::int64_t {
        if (std::isnan(v)) return 0;
        v = std::clamp(v, -kMaxPixelCoord, kMaxPixelCoord);
        return static_cast<std::int64_t>(std::floor(v * static_cast<double>(kSubpixelOne) + 0.5));
    };
    return {one(screen.x), one(screen.y)};
    // END SOLUTION
    // STUDENT: // TODO(Lab3.T3): 光栅化 › Sampling(采样) — round x·256 to nearest, ties up; clamp first.
    // STUDENT: throw rasterlab::NotImplemented("lab 3: snap");
}

PixelRect bounding_box(const std::array<FixedVec2, 3>& v, const PixelRect& rect) {
    // BEGIN SOLUTION
    const std::int64_t min_x = std::min({v[0].x, v[1].x, v[2].x});
    const std::int64_t max_x = std::max({v[0].x, v[1].x, v[2].x});
    const std::int64_t min_y = std::min({v[0].y, v[1].y, v[2].y});
    const std::int64_t max_y = std::max({v[0].y, v[1].y, v[2].y});
    const std::int64_t half = kSubpixelOne / 2;
    // First centre ≥ min: ceil((min − 128) / 256); last centre ≤ max: floor((max − 128) / 256).
    // An arithmetic shift right is floor division for negative numbers too.
    auto floor_div = [](std::int64_t n) { return n >> kSubpixelBits; };
    auto ceil_div = [](std::int64_t n) { return -((-n) >> kSubpixelBits); };
    const PixelRect box{static_cast<int>(ceil_div(min_x - half)), static_cast<int>(ceil_div(min_y - half)),
                        static_cast<int>(floor_div(max_x - half) + 1), static_cast<int>(floor_div(max_y - half) + 1)};
    return intersect(box, rect);
    // END SOLUTION
    // STUDENT: // TODO(Lab3.T4): 光栅化 › Triangle Meshes — 包围盒: first/last pixel centre inside [min, max].
    // STUDENT: throw rasterlab::NotImplemented("lab 3: bounding_box");
}

bool setup_triangle(const std::array<FixedVec2, 3>& v, CullMode cull, TriangleSetup& out) {
    // BEGIN SOLUTION
    const std::int64_t area2 = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
    if (area2 == 0) return false;                          // zero area: covers nothing
    if (area2 < 0 && cull == CullMode::back) return false;  // clockwise = back face
    out.v = v;
    out.front = area2 > 0;
    out.area2 = area2 > 0 ? area2 : -area2;
    const std::int64_t sign = area2 > 0 ? 1 : -1;
    for (int i = 0; i < 3; ++i) {
        const FixedVec2& p = v[static_cast<std::size_t>((i + 1) % 3)];
        const FixedVec2& q = v[static_cast<std::size_t>((i + 2) % 3)];
        Edge& e = out.edge[static_cast<std::size_t>(i)];
        e.a = sign * (p.y - q.y);
        e.b = sign * (q.x - p.x);
        e.c = -(e.a * p.x + e.b * p.y);
        e.top_left = e.a > 0 || (e.a == 0 && e.b < 0);
    }
    return true;
    // END SOLUTION
    // STUDENT: // TODO(Lab3.T5): 光栅化 › Triangle Meshes — 通过叉积判断点是否在三角形内部.
    // STUDENT: // area2 = cross(v1 − v0, v2 − v0); edge i opposite vertex i; top-left flags.
    // STUDENT: throw rasterlab::NotImplemented("lab 3: setup_triangle");
}

int cover_tile(const TriangleSetup& t, const PixelRect& tile, CoverageMask& out) {
    // BEGIN SOLUTION
    out.tile = tile;
    const int h = std::min(tile.height(), kTileSize);
    const PixelRect box = bounding_box(t.v, tile);
    if (box.empty()) {
        for (int j = 0; j < h; ++j) out.rows[static_cast<std::size_t>(j)] = 0;
        return 0;
    }
    // Rows outside the box are empty; rows inside are all written below.
    const int j0 = box.y0 - tile.y0, j1 = box.y1 - tile.y0;
    for (int j = 0; j < j0; ++j) out.rows[static_cast<std::size_t>(j)] = 0;
    for (int j = j1; j < h; ++j) out.rows[static_cast<std::size_t>(j)] = 0;
    const std::int64_t half = kSubpixelOne / 2;
    const std::int64_t cx = box.x0 * kSubpixelOne + half, cy = box.y0 * kSubpixelOne + half;
    const int w = box.width();
    // Row start values at the first centre, with the fill rule folded in as a bias
    // (E + bias >= 0 <=> covered, for integers).
    std::array<std::int64_t, 3> row{}, dx{}, dy{}, last{};
    for (std::size_t i = 0; i < 3; ++i) {
        const Edge& e = t.edge[i];
        row[i] = e.a * cx + e.b * cy + e.c + (e.top_left ? 0 : -1);
        dx[i] = e.a * kSubpixelOne;
        dy[i] = e.b * kSubpixelOne;
        last[i] = dx[i] * (w - 1);  // E at the last pixel of a row minus E at the first
    }
    // Per row, E_k(i) = row_k + i*dx_k is linear in the pixel index i, so the
    // pixels with all three >= 0 form one run [lo, hi): each edge with dx > 0
    // bounds it on the left, each with dx < 0 on the right. Solving for the
    // bound is one exact integer division, and only for an edge that actually
    // crosses the row inside the box; the run is then set with shifts. This is
    // the same test as stepping pixel by pixel, just not done pixel by pixel.
    int covered = 0;
    const int shift = box.x0 - tile.x0;
    for (int j = j0; j < j1; ++j) {
        std::int64_t lo = 0, hi = w;
        for (std::size_t k = 0; k < 3; ++k) {
            const std::int64_t e = row[k], d = dx[k];
            if (d > 0) {
                // First i with e + i*d >= 0: ceil(-e / d) when e < 0.
                if (e < 0) lo = std::max(lo, (-e + d - 1) / d);
            } else if (d < 0) {
                // Last i with e + i*d >= 0: floor(e / -d); none when e < 0.
                if (e < 0) hi = 0;
                else if (e + last[k] < 0) hi = std::min(hi, e / -d + 1);
            } else if (e < 0) {
                hi = 0;  // a horizontal edge with the whole row outside it
            }
            row[k] += dy[k];
        }
        std::uint64_t bits = 0;
        if (lo < hi) {
            const int n = static_cast<int>(hi - lo);
            bits = (n == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1) << (lo + shift);
            covered += n;
        }
        out.rows[static_cast<std::size_t>(j)] = bits;
    }
    return covered;
    // END SOLUTION
    // STUDENT: // TODO(Lab3.T6): 光栅化 › Triangle Meshes — 遍历像素点 inside the bounding box (T4);
    // STUDENT: // step the edge functions incrementally; apply the top-left rule as a −1 bias.
    // STUDENT: throw rasterlab::NotImplemented("lab 3: cover_tile");
}

Vec3 barycentric(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    // BEGIN SOLUTION
    const double x = p.x, y = p.y;
    const double den_a = -(a.x - b.x) * (c.y - b.y) + (a.y - b.y) * (c.x - b.x);
    const double den_b = -(b.x - c.x) * (a.y - c.y) + (b.y - c.y) * (a.x - c.x);
    if (den_a == 0 || den_b == 0) return Vec3(1.0 / 3.0);  // zero area: no coordinates
    const double alpha = (-(x - b.x) * (c.y - b.y) + (y - b.y) * (c.x - b.x)) / den_a;
    const double beta = (-(x - c.x) * (a.y - c.y) + (y - c.y) * (a.x - c.x)) / den_b;
    return {alpha, beta, 1.0 - alpha - beta};
    // END SOLUTION
    // STUDENT: // TODO(Lab3.T7): 纹理映射 › Barycentric Coordinates: Formulas — α, β as in the notes, γ = 1 − α − β.
    // STUDENT: throw rasterlab::NotImplemented("lab 3: barycentric");
}

}  // namespace rasterlab::lab3

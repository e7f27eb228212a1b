// Lab 4 — antialiasing methods (反走样): the function bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces every solution block with the student lines after
// it and writes labs/04_antialiasing/antialiasing.cpp.
// The contract of every function is in labs/04_antialiasing/antialiasing.hpp.
#include "04_antialiasing/antialiasing.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#if defined(__SSE2__)
#endif

#include "rasterlab/error.hpp"

namespace rasterlab::lab4 {

SamplePattern ordered_grid(int n) {
    // BEGIN SOLUTION
    if (n != 1 && n != 2 && n != 4)
        throw InputError("ordered_grid", "n = " + std::to_string(n) + " is not 1, 2 or 4");
    SamplePattern p;
    p.count = n * n;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i)
            p.offset[static_cast<std::size_t>(j * n + i)] = {(2 * i + 1 - n) * 128 / n, (2 * j + 1 - n) * 128 / n};
    return p;
    // END SOLUTION
    // STUDENT: // TODO(Lab4.T1a): 抗锯齿方法 › SSAA — the n×n sub-pixel centres, row by row from the bottom.
    // STUDENT: throw rasterlab::NotImplemented("lab 4: ordered_grid");
}

SamplePattern rotated_grid_4() {
    // BEGIN SOLUTION
    SamplePattern p;
    p.count = 4;
    p.offset[0] = {32, 96};
    p.offset[1] = {-96, 32};
    p.offset[2] = {-32, -96};
    p.offset[3] = {96, -32};
    return p;
    // END SOLUTION
    // STUDENT: // TODO(Lab4.T1b): the rotated grid (RGSS), in the order of the contract.
    // STUDENT: throw rasterlab::NotImplemented("lab 4: rotated_grid_4");
}

SamplePattern msaa4_pattern() {
    // BEGIN SOLUTION
    SamplePattern p;
    p.count = 4;
    p.offset[0] = {-32, 96};
    p.offset[1] = {96, 32};
    p.offset[2] = {-96, -32};
    p.offset[3] = {32, -96};
    return p;
    // END SOLUTION
    // STUDENT: // TODO(Lab4.T1c): 抗锯齿方法 › MSAA — the standard 4-sample locations, y up, from the centre.
    // STUDENT: throw rasterlab::NotImplemented("lab 4: msaa4_pattern");
}

int cover_sample(const TriangleSetup& t, FixedVec2 off, const PixelRect& tile, CoverageMask& out) {
    // BEGIN SOLUTION
    // The sample at centre + off is inside t ⇔ the centre is inside t − off.
    TriangleSetup moved = t;
    for (FixedVec2& v : moved.v) v = {v.x - off.x, v.y - off.y};
    for (lab3::Edge& e : moved.edge) e.c += e.a * off.x + e.b * off.y;
    return lab3::cover_tile(moved, tile, out);
    // END SOLUTION
    // STUDENT: // TODO(Lab4.T2): 抗锯齿方法 › MSAA — Coverage sample: Lab 3's cover_tile on the
    // STUDENT: // triangle moved by −off (vertices and edge constants c).
    // STUDENT: throw rasterlab::NotImplemented("lab 4: cover_sample");
}

glm::vec4 resolve(std::span<const glm::vec4> samples) {
    // BEGIN SOLUTION
    // Sum each channel in double, in sample order, and divide once.
    double r = 0, g = 0, b = 0, a = 0;
    for (const glm::vec4& s : samples) {
        r += s.r;
        g += s.g;
        b += s.b;
        a += s.a;
    }
    const double n = static_cast<double>(samples.size());
    return {static_cast<float>(r / n), static_cast<float>(g / n), static_cast<float>(b / n), static_cast<float>(a / n)};
    // END SOLUTION
    // STUDENT: // TODO(Lab4.T3): 抗锯齿方法 › MSAA — 各个采样点颜色的均值 (sum in double, divide once).
    // STUDENT: throw rasterlab::NotImplemented("lab 4: resolve");
}

ImageF fxaa(const ImageF& in, const FxaaSettings& st) {
    // BEGIN SOLUTION
    if (in.channels() != 4) throw InputError("fxaa", "needs an RGBA image (4 channels), got " + std::to_string(in.channels()));
    const int w = in.width(), h = in.height();
    ImageF out = in;
    if (w == 0 || h == 0) return out;
    std::vector<float> luma(static_cast<std::size_t>(w) * h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) luma[static_cast<std::size_t>(y) * w + x] = fxaa_luma(in.pixel(x, y));
    auto L = [&](int x, int y) {
        x = std::clamp(x, 0, w - 1);
        y = std::clamp(y, 0, h - 1);
        return luma[static_cast<std::size_t>(y) * w + x];
    };
    const int steps = std::clamp(st.search_steps, 0, 12);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float m = L(x, y), n = L(x, y + 1), s = L(x, y - 1), e = L(x + 1, y), wl = L(x - 1, y);
            const float ne = L(x + 1, y + 1), nw = L(x - 1, y + 1), se = L(x + 1, y - 1), sw = L(x - 1, y - 1);
            bool finite = true;
            for (float v : {m, n, s, e, wl, ne, nw, se, sw}) finite = finite && std::isfinite(v);
            if (!finite) continue;  // stated: copied unchanged, so NaN never spreads
            const float mx = std::max({m, n, s, e, wl}), mn = std::min({m, n, s, e, wl});
            const float range = mx - mn;
            if (range < std::max(st.edge_threshold_min, mx * st.edge_threshold)) continue;
            const float vert = std::abs(0.25f * nw - 0.5f * n + 0.25f * ne) + std::abs(0.5f * wl - m + 0.5f * e) +
                               std::abs(0.25f * sw - 0.5f * s + 0.25f * se);
            const float horz = std::abs(0.25f * nw - 0.5f * wl + 0.25f * sw) + std::abs(0.5f * n - m + 0.5f * s) +
                               std::abs(0.25f * ne - 0.5f * e + 0.25f * se);
            const bool horizontal = horz >= vert;
            // Across the edge: +side (N or E) or −side (S or W).
            const float lp = horizontal ? n : e, lm = horizontal ? s : wl;
            const bool positive = std::abs(lp - m) >= std::abs(lm - m);
            const float side = positive ? lp : lm;
            const float gradient = std::abs(side - m), local = 0.5f * (m + side);
            const int cx = horizontal ? 0 : (positive ? 1 : -1), cy = horizontal ? (positive ? 1 : -1) : 0;
            const int ax = horizontal ? 1 : 0, ay = horizontal ? 0 : 1;
            // Search both ways along the edge, on the line between M and `side`.
            float dist[2] = {0, 0}, end[2] = {local, local};
            bool valid[2] = {true, true};
            for (int d = 0; d < 2; ++d) {
                const int dir = d == 0 ? -1 : 1;
                int pos = 0;
                for (int k = 0; k < steps; ++k) {
                    pos += st.step[static_cast<std::size_t>(k)];
                    const int px = x + dir * pos * ax, py = y + dir * pos * ay;
                    const float el = 0.5f * (L(px, py) + L(px + cx, py + cy));
                    if (!std::isfinite(el)) {
                        valid[d] = false;
                        break;
                    }
                    end[d] = el;
                    if (std::abs(el - local) >= 0.25f * gradient) break;
                }
                dist[d] = static_cast<float>(pos);
            }
            float off_edge = 0;
            const float total = dist[0] + dist[1];
            if (total > 0) {
                const int near = dist[0] < dist[1] ? 0 : 1;
                const bool good = valid[near] && ((end[near] - local < 0) != (m - local < 0));
                if (good) off_edge = 0.5f - std::min(dist[0], dist[1]) / total;
            }
            const float avg = (2.0f * (n + s + e + wl) + ne + nw + se + sw) / 12.0f;
            const float t = std::clamp(std::abs(avg - m) / range, 0.0f, 1.0f);
            const float smooth = t * t * (3.0f - 2.0f * t);
            const float off_sub = smooth * smooth * st.subpix;
            const float off = std::max(off_edge, off_sub);
            const int qx = std::clamp(x + cx, 0, w - 1), qy = std::clamp(y + cy, 0, h - 1);
            const float* a = in.pixel(x, y);
            const float* b = in.pixel(qx, qy);
            float* o = out.pixel(x, y);
            for (int c = 0; c < 4; ++c) o[c] = a[c] + off * (b[c] - a[c]);
        }
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab4.T4): 抗锯齿方法 › FXAA — per pixel: luma range test, edge direction,
    // STUDENT: // side, search along the edge, edge and sub-pixel offsets, blend towards the side.
    // STUDENT: throw rasterlab::NotImplemented("lab 4: fxaa");
}

double halton(int index, int base) {
    // BEGIN SOLUTION
    if (index < 0 || base < 2)
        throw InputError("halton", "index " + std::to_string(index) + ", base " + std::to_string(base) +
                                       ": needs index >= 0 and base >= 2");
    double f = 1.0, r = 0.0;
    for (int i = index; i > 0; i /= base) {
        f /= base;
        r += f * (i % base);
    }
    return r;
    // END SOLUTION
    // STUDENT: // TODO(Lab4.T5a): the radical inverse: mirror the base-b digits behind the point.
    // STUDENT: throw rasterlab::NotImplemented("lab 4: halton");
}

FixedVec2 taa_jitter(int frame) {
    // BEGIN SOLUTION
    const double hx = halton(frame + 1, 2), hy = halton(frame + 1, 3);
    return {static_cast<std::int64_t>(std::floor((hx - 0.5) * 256.0 + 0.5)),
            static_cast<std::int64_t>(std::floor((hy - 0.5) * 256.0 + 0.5))};
    // END SOLUTION
    // STUDENT: // TODO(Lab4.T5b): 抗锯齿方法 › TAA — Halton(2,3) at frame + 1, centred, in 1/256 px.
    // STUDENT: throw rasterlab::NotImplemented("lab 4: taa_jitter");
}

void taa_accumulate(ImageF& history, const ImageF& current, int frame, float alpha_min) {
    // BEGIN SOLUTION
    if (history.width() != current.width() || history.height() != current.height() ||
        history.channels() != current.channels())
        throw InputError("taa_accumulate", "history and current frame differ in size or channels");
    if (frame < 0) throw InputError("taa_accumulate", "frame must be >= 0");
    const float wgt = std::max(1.0f / static_cast<float>(frame + 1), alpha_min);
    const std::size_t n = static_cast<std::size_t>(history.width()) * history.height() * history.channels();
    float* hp = history.data();
    const float* cp = current.data();
    if (frame == 0) {
        std::copy(cp, cp + n, hp);
        return;
    }
    for (std::size_t i = 0; i < n; ++i) hp[i] += wgt * (cp[i] - hp[i]);
    // END SOLUTION
    // STUDENT: // TODO(Lab4.T5c): 抗锯齿方法 › TAA — history += w·(current − history), w = max(1/(frame+1), alpha_min).
    // STUDENT: throw rasterlab::NotImplemented("lab 4: taa_accumulate");
}

double pixel_coverage(const std::array<Vec2, 3>& tri, int x, int y) {
    // BEGIN SOLUTION
    const double x0 = x, x1 = x + 1.0, y0 = y, y1 = y + 1.0;
    // Quick answers: outside the square's range in x or y.
    const double lo_x = std::min({tri[0].x, tri[1].x, tri[2].x}), hi_x = std::max({tri[0].x, tri[1].x, tri[2].x});
    const double lo_y = std::min({tri[0].y, tri[1].y, tri[2].y}), hi_y = std::max({tri[0].y, tri[1].y, tri[2].y});
    if (hi_x <= x0 || lo_x >= x1 || hi_y <= y0 || lo_y >= y1) return 0.0;
    // Sutherland–Hodgman against the four sides (a triangle gains at most one vertex per side).
    std::array<Vec2, 8> poly{tri[0], tri[1], tri[2]}, next{};
    int count = 3;
    for (int side = 0; side < 4 && count > 0; ++side) {
        auto dist = [&](const Vec2& p) {
            switch (side) {
                case 0: return p.x - x0;
                case 1: return x1 - p.x;
                case 2: return p.y - y0;
                default: return y1 - p.y;
            }
        };
        int m = 0;
        for (int i = 0; i < count; ++i) {
            const Vec2& p = poly[static_cast<std::size_t>(i)];
            const Vec2& q = poly[static_cast<std::size_t>((i + 1) % count)];
            const double dp = dist(p), dq = dist(q);
            if (dp >= 0) next[static_cast<std::size_t>(m++)] = p;
            if ((dp >= 0) != (dq >= 0)) {
                const double t = dp / (dp - dq);
                next[static_cast<std::size_t>(m++)] = p + t * (q - p);
            }
        }
        poly = next;
        count = m;
    }
    if (count < 3) return 0.0;
    double twice = 0;
    for (int i = 0; i < count; ++i) {
        const Vec2& p = poly[static_cast<std::size_t>(i)];
        const Vec2& q = poly[static_cast<std::size_t>((i + 1) % count)];
        twice += p.x * q.y - q.x * p.y;
    }
    return std::min(1.0, std::abs(twice) * 0.5);
    // END SOLUTION
    // STUDENT: // TODO(Lab4.T6): 抗锯齿方法 — 像素内各颜色的均值: clip the triangle to the pixel square
    // STUDENT: // (Sutherland–Hodgman), then the shoelace area of what is left.
    // STUDENT: throw rasterlab::NotImplemented("lab 4: pixel_coverage");
}

}  // namespace rasterlab::lab4

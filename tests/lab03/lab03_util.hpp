#pragma once
// Helpers shared by the lab 3 tests (public and hidden). The reference for
// "is this pixel centre inside" is written here from the notes' cross products
// in 128-bit integers, independently of the code under test.
#include <array>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "03_rasterization/rasterization.hpp"

namespace lab3test {

using namespace rasterlab;
using namespace rasterlab::lab3;
using Tri = std::array<FixedVec2, 3>;

inline FixedVec2 px(double x, double y) {  // pixels → fixed units (exact for multiples of 1/256)
    return {static_cast<std::int64_t>(x * 256.0), static_cast<std::int64_t>(y * 256.0)};
}

// Number of times each pixel of a w x h screen is covered, drawing every
// triangle through setup_triangle (T5) and cover_tile (T6) on 64x64 tiles.
inline std::vector<int> coverage_counts(const std::vector<Tri>& tris, int w, int h, CullMode cull = CullMode::none,
                                        std::vector<int>* owner = nullptr) {
    std::vector<int> count(static_cast<std::size_t>(w) * h, 0);
    if (owner) owner->assign(count.size(), -1);
    CoverageMask mask;
    for (std::size_t t = 0; t < tris.size(); ++t) {
        TriangleSetup s;
        if (!setup_triangle(tris[t], cull, s)) continue;
        for (int ty = 0; ty < h; ty += kTileSize)
            for (int tx = 0; tx < w; tx += kTileSize) {
                const PixelRect tile{tx, ty, std::min(tx + kTileSize, w), std::min(ty + kTileSize, h)};
                const int n = cover_tile(s, tile, mask);
                int seen = 0;
                for (int y = tile.y0; y < tile.y1; ++y)
                    for (int x = tile.x0; x < tile.x1; ++x)
                        if (mask.covered(x, y)) {
                            ++seen;
                            ++count[static_cast<std::size_t>(y) * w + x];
                            if (owner) (*owner)[static_cast<std::size_t>(y) * w + x] = static_cast<int>(t);
                        }
                if (n != seen) return {};  // the returned count must match the mask: signal failure
            }
    }
    return count;
}

// Reference inside test: centre of pixel (x, y), exact, top-left rule.
inline bool reference_inside(const Tri& v, int x, int y) {
    __extension__ typedef __int128 I;
    const I px_ = I(x) * 256 + 128, py_ = I(y) * 256 + 128;
    const I area = I(v[1].x - v[0].x) * (v[2].y - v[0].y) - I(v[1].y - v[0].y) * (v[2].x - v[0].x);
    if (area == 0) return false;
    const int sign = area > 0 ? 1 : -1;
    for (int i = 0; i < 3; ++i) {
        const FixedVec2& p = v[static_cast<std::size_t>((i + 1) % 3)];
        const FixedVec2& q = v[static_cast<std::size_t>((i + 2) % 3)];
        // cross(q − p, s − p), oriented so that inside is positive
        const I e = sign * (I(q.x - p.x) * (py_ - p.y) - I(q.y - p.y) * (px_ - p.x));
        const I a = sign * I(p.y - q.y), b = sign * I(q.x - p.x);
        const bool top_left = a > 0 || (a == 0 && b < 0);
        if (e < 0 || (e == 0 && !top_left)) return false;
    }
    return true;
}

// A w x h screen triangulated by a jittered (cols x rows) grid with random
// diagonals; the outer ring of vertices lies `margin` pixels outside the screen
// so the mesh covers every pixel centre. Counter-clockwise triangles.
// jitter = 0 puts interior vertices exactly on pixel centres.
inline std::vector<Tri> grid_mesh(int w, int h, int cols, int rows, double jitter, unsigned seed, double margin = 3.0) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-jitter, jitter);
    std::bernoulli_distribution coin(0.5);
    std::vector<FixedVec2> p(static_cast<std::size_t>((cols + 1) * (rows + 1)));
    for (int j = 0; j <= rows; ++j)
        for (int i = 0; i <= cols; ++i) {
            double x = -margin + (w + 2 * margin) * i / cols, y = -margin + (h + 2 * margin) * j / rows;
            if (i > 0 && i < cols && j > 0 && j < rows) {
                x = std::floor(x) + 0.5 + u(rng);
                y = std::floor(y) + 0.5 + u(rng);
            }
            p[static_cast<std::size_t>(j * (cols + 1) + i)] = {static_cast<std::int64_t>(std::llround(x * 256)),
                                                               static_cast<std::int64_t>(std::llround(y * 256))};
        }
    std::vector<Tri> tris;
    for (int j = 0; j < rows; ++j)
        for (int i = 0; i < cols; ++i) {
            const FixedVec2 a = p[static_cast<std::size_t>(j * (cols + 1) + i)];
            const FixedVec2 b = p[static_cast<std::size_t>(j * (cols + 1) + i + 1)];
            const FixedVec2 c = p[static_cast<std::size_t>((j + 1) * (cols + 1) + i)];
            const FixedVec2 d = p[static_cast<std::size_t>((j + 1) * (cols + 1) + i + 1)];
            if (coin(rng)) {
                tris.push_back({a, b, d});
                tris.push_back({a, d, c});
            } else {
                tris.push_back({a, b, c});
                tris.push_back({b, d, c});
            }
        }
    return tris;
}

// For the INFO of a failing check: a fixed-point position in pixels
// ("(12.5, 3.25)"), a triangle as its three vertices in the order given.
inline std::string show(const FixedVec2& p) {
    std::ostringstream o;
    o.precision(12);
    o << '(' << static_cast<double>(p.x) / 256.0 << ", " << static_cast<double>(p.y) / 256.0 << ')';
    return o.str();
}
inline std::string show(const Tri& t) {
    return "triangle " + show(t[0]) + " " + show(t[1]) + " " + show(t[2]) + " (pixels)";
}

// The first few pixels of a w-wide screen whose count is not `expected`, e.g.
// "pixel (12, 7) covered 2 times, expected 1; …; 40 pixels wrong in all".
// Empty when every pixel is right. An empty `counts` is coverage_counts'
// signal that cover_tile's returned count disagreed with its mask.
inline std::string count_mismatches(const std::vector<int>& counts, int w, int expected) {
    if (counts.empty()) return "cover_tile returned a count that disagrees with the bits it set";
    std::ostringstream o;
    int wrong = 0;
    for (std::size_t i = 0; i < counts.size(); ++i)
        if (counts[i] != expected && ++wrong <= 3)
            o << "pixel (" << static_cast<int>(i) % w << ", " << static_cast<int>(i) / w << ") covered " << counts[i]
              << " times, expected " << expected << "; ";
    if (wrong) o << wrong << " pixels wrong in all";
    return o.str();
}

// The first few pixels where two per-pixel vectors (counts or owners) differ.
inline std::string first_differences(const std::vector<int>& got, const std::vector<int>& want, int w,
                                     const char* what) {
    if (got.size() != want.size()) return "cover_tile returned a count that disagrees with the bits it set";
    std::ostringstream o;
    int wrong = 0;
    for (std::size_t i = 0; i < got.size(); ++i)
        if (got[i] != want[i] && ++wrong <= 3)
            o << "pixel (" << static_cast<int>(i) % w << ", " << static_cast<int>(i) / w << "): " << what << ' '
              << got[i] << " instead of " << want[i] << "; ";
    if (wrong) o << wrong << " pixels differ in all";
    return o.str();
}

inline bool all_equal(const std::vector<int>& v, int value) {
    if (v.empty()) return false;
    for (int x : v)
        if (x != value) return false;
    return true;
}

}  // namespace lab3test

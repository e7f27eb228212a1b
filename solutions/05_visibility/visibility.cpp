// Lab 5 — visibility (可见性/遮挡): the function bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces every solution block with the student lines after
// it and writes labs/05_visibility/visibility.cpp.
// The contract of every function is in labs/05_visibility/visibility.hpp.
#include "05_visibility/visibility.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numeric>

#include "rasterlab/error.hpp"

namespace rasterlab::lab5 {

double window_depth(double z_ndc) {
    // BEGIN SOLUTION
    return (1.0 - z_ndc) * 0.5;
    // END SOLUTION
    // STUDENT: // TODO(Lab5.T1): 可见性/遮挡 › Z-Buffer — near (NDC z = +1) → 0, far (−1) → 1.
    // STUDENT: throw rasterlab::NotImplemented("lab 5: window_depth");
}

bool depth_less(float incoming, float stored) {
    // BEGIN SOLUTION
    return incoming < stored;  // false for NaN on either side
    // END SOLUTION
    // STUDENT: // TODO(Lab5.T1): 可见性/遮挡 › Z-Buffer — keep the sample when it is nearer (GL_LESS).
    // STUDENT: throw rasterlab::NotImplemented("lab 5: depth_less");
}

DepthPlane depth_plane(const lab3::TriangleSetup& t, const std::array<lab3::ScreenVertex, 3>& v) {
    // BEGIN SOLUTION
    const double x0 = static_cast<double>(t.v[0].x) / 256.0, y0 = static_cast<double>(t.v[0].y) / 256.0;
    const double e1x = static_cast<double>(t.v[1].x - t.v[0].x) / 256.0;
    const double e1y = static_cast<double>(t.v[1].y - t.v[0].y) / 256.0;
    const double e2x = static_cast<double>(t.v[2].x - t.v[0].x) / 256.0;
    const double e2y = static_cast<double>(t.v[2].y - t.v[0].y) / 256.0;
    const double d0 = window_depth(v[0].z), d1 = window_depth(v[1].z), d2 = window_depth(v[2].z);
    const double det = e1x * e2y - e1y * e2x;
    DepthPlane p;
    p.x0 = x0;
    p.y0 = y0;
    p.d0 = d0;
    if (det != 0) {
        p.a = ((d1 - d0) * e2y - (d2 - d0) * e1y) / det;
        p.b = ((d2 - d0) * e1x - (d1 - d0) * e2x) / det;
    }
    return p;
    // END SOLUTION
    // STUDENT: // TODO(Lab5.T2): 可见性/遮挡 › Z-Buffer — the plane d(x, y) through the three snapped
    // STUDENT: // vertices with depths window_depth(v[i].z); about vertex 0 (see the header's formulas).
    // STUDENT: throw rasterlab::NotImplemented("lab 5: depth_plane");
}

int depth_test_tile(const DepthPlane& p, lab3::FixedVec2 off, CoverageMask& mask, DepthTarget target, bool write) {
    // BEGIN SOLUTION
    const PixelRect& tile = mask.tile;
    // The sample's position in its pixel: the centre moved by off (1/256 px).
    const double ox = 0.5 + static_cast<double>(off.x) / 256.0, oy = 0.5 + static_cast<double>(off.y) / 256.0;
    const float a = static_cast<float>(p.a);  // the depth's step from one pixel to the next along a row
    int left = 0;
    for (int j = 0; j < tile.height(); ++j) {
        const std::uint64_t row = mask.rows[static_cast<std::size_t>(j)];
        if (row == 0) continue;
        const int y = tile.y0 + j;
        const double sy = static_cast<double>(y) + oy;
        // R: the depth at the row's pixel i = 0, in double, in the header's order.
        const double R = (p.d0 + p.b * (sy - p.y0)) + p.a * ((static_cast<double>(tile.x0) + ox) - p.x0);
        const float r = static_cast<float>(R);
        float* depth = target.data + static_cast<std::size_t>(y) * static_cast<std::size_t>(target.width) +
                       static_cast<std::size_t>(tile.x0);
        std::uint64_t keep = 0;
        for (int i = 0; i < tile.width(); ++i) {
            if (((row >> i) & 1u) == 0) continue;
            const float dz = std::min(std::max(r + a * static_cast<float>(i), 0.0f), 1.0f);  // clamped to [0, 1]
            if (depth_less(dz, depth[i])) {
                keep |= std::uint64_t{1} << i;
                if (write) depth[i] = dz;
                ++left;
            }
        }
        mask.rows[static_cast<std::size_t>(j)] = keep;
    }
    return left;
    // END SOLUTION
    // STUDENT: // TODO(Lab5.T3): 可见性/遮挡 › Z-Buffer — for each set bit: the sample's depth from the
    // STUDENT: // plane (the header's formula, clamped to [0, 1]); keep the bit if depth_less (T1), store
    // STUDENT: // when `write`, else clear it. Return the number of bits left.
    // STUDENT: throw rasterlab::NotImplemented("lab 5: depth_test_tile");
}

std::vector<int> painter_order(std::span<const std::array<double, 3>> depths) {
    // BEGIN SOLUTION
    std::vector<int> order(depths.size());
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> key(depths.size());
    for (std::size_t i = 0; i < depths.size(); ++i) key[i] = (depths[i][0] + depths[i][1] + depths[i][2]) / 3.0;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return key[static_cast<std::size_t>(a)] > key[static_cast<std::size_t>(b)]; });
    return order;
    // END SOLUTION
    // STUDENT: // TODO(Lab5.T4): 可见性/遮挡 › 画家算法 — indices sorted by mean depth, farthest first, stable.
    // STUDENT: throw rasterlab::NotImplemented("lab 5: painter_order");
}

std::uint32_t depth_code(DepthFormat format, double z, double n, double f) {
    // BEGIN SOLUTION
    if (!std::isfinite(z) || !std::isfinite(n) || !std::isfinite(f))
        throw InputError("depth_code", "z, n and f must be finite");
    if (!(n < 0) || !(f < n)) throw InputError("depth_code", "n and f must be negative with n > f (z coordinates)");
    if (!(z <= n && z >= f)) throw InputError("depth_code", "z must lie between the near and far planes (f <= z <= n)");
    auto float_bits = [](float x) {
        std::uint32_t u;
        std::memcpy(&u, &x, sizeof u);
        return u;
    };
    switch (format) {
        case DepthFormat::float32_ndc: {
            const double z_ndc = (n + f - 2.0 * n * f / z) / (n - f);
            const std::uint32_t u = float_bits(-static_cast<float>(z_ndc));
            return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
        }
        case DepthFormat::float32_reversed: {
            double r = n * (f - z) / (z * (f - n));
            if (r <= 0.0) r = 0.0;  // at the far plane n·0 is −0, whose bits would sort before every positive float
            return ~float_bits(static_cast<float>(r));
        }
        case DepthFormat::fixed24:
        case DepthFormat::fixed16: {
            const double d = f * (n - z) / (z * (n - f));
            const double scale = format == DepthFormat::fixed24 ? 16777215.0 : 65535.0;
            return static_cast<std::uint32_t>(std::floor(std::clamp(d, 0.0, 1.0) * scale + 0.5));
        }
    }
    throw InputError("depth_code", "unknown depth format");
    // END SOLUTION
    // STUDENT: // TODO(Lab5.T5): 可见性/遮挡 › Z-Buffer — d (or 1 − d, or z_ndc) from z exactly in double, then
    // STUDENT: // round to the format and return an order-preserving code (smaller = nearer).
    // STUDENT: throw rasterlab::NotImplemented("lab 5: depth_code");
}

}  // namespace rasterlab::lab5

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

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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
    const double ox = 0.5 + static_cast<double>(off.x) / 256.0, oy = 0.5 + static_cast<double>(off.y) / 256.0;
    // sx − x0 at i = 0: exact in double (both have at most 8 fractional bits and |.| < 2^22).
    const double dx0 = (static_cast<double>(tile.x0) + ox) - p.x0;
    const float a = static_cast<float>(p.a);
    int left = 0;
    const int h = tile.height(), tw = tile.width();
    for (int j = 0; j < h; ++j) {
        // Small triangles leave most rows empty: skip them four at a time.
        if (j + 4 <= h && (mask.rows[static_cast<std::size_t>(j)] | mask.rows[static_cast<std::size_t>(j) + 1] |
                           mask.rows[static_cast<std::size_t>(j) + 2] | mask.rows[static_cast<std::size_t>(j) + 3]) == 0) {
            j += 3;
            continue;
        }
        std::uint64_t row = mask.rows[static_cast<std::size_t>(j)];
        if (row == 0) continue;
        const int y = tile.y0 + j;
        const float r = static_cast<float>((p.d0 + p.b * (static_cast<double>(y) + oy - p.y0)) + p.a * dx0);
        float* dst = target.data + static_cast<std::size_t>(y) * static_cast<std::size_t>(target.width) +
                     static_cast<std::size_t>(tile.x0);
#if defined(__SSE2__)
        const __m128 va = _mm_set1_ps(a), vr = _mm_set1_ps(r), zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
        const __m128 lanes = _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f);
#endif
        auto depth_at = [r, a](int i) {
            const float d = r + a * static_cast<float>(i);
            return std::min(std::max(d, 0.0f), 1.0f);  // maxss/minss, no branch
        };
        std::uint64_t keep = 0;
        // Runs of set bits [lo, hi) (a triangle's row is one run).
        for (std::uint64_t rest = row; rest != 0;) {
            const int lo = std::countr_zero(rest);
            const std::uint64_t from_lo = rest >> lo;
            const int hi = from_lo == ~std::uint64_t{0} >> lo ? 64 : lo + std::countr_zero(~from_lo);
            int i = lo;
#if defined(__SSE2__)
            // Blocks of 4 pixels from lo with SSE2 (baseline x86-64), the same
            // float operations as depth_at, so the same bits. The last block
            // may reach past hi: its extra lanes are masked off and rewrite
            // their own value — never past the tile, which only this worker
            // touches.
            for (; i < hi && i + 4 <= tw; i += 4) {
                const __m128 fi = _mm_add_ps(_mm_set1_ps(static_cast<float>(i)), lanes);
                const __m128 d = _mm_min_ps(_mm_max_ps(_mm_add_ps(vr, _mm_mul_ps(va, fi)), zero), one);
                const __m128 old = _mm_loadu_ps(dst + i);
                const __m128 pass = _mm_and_ps(_mm_cmplt_ps(d, old), _mm_cmplt_ps(fi, _mm_set1_ps(static_cast<float>(hi))));
                if (write) _mm_storeu_ps(dst + i, _mm_or_ps(_mm_and_ps(pass, d), _mm_andnot_ps(pass, old)));
                const int bits = _mm_movemask_ps(pass);
                keep |= static_cast<std::uint64_t>(bits) << i;
                left += (0x4332322132212110 >> (4 * bits)) & 0xF;  // the number of ones in 4 bits
            }
#endif
            for (; i < hi; ++i) {  // what is left (the tile's last pixels; everything without SSE2)
                const float d = depth_at(i);
                const bool pass = d < dst[i];
                if (write) dst[i] = pass ? d : dst[i];
                keep |= std::uint64_t{pass} << i;
                left += pass;
            }
            rest = hi >= 64 ? 0 : rest & (~std::uint64_t{0} << hi);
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

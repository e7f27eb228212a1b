#pragma once
// Lab5.T3's depth test with SSE2, for the reference build (zbuffer.hpp).
//
// The same float operations as the plain reference
// (solutions/05_visibility/visibility.cpp), four pixels at a time, so the same
// bits (tests/engine/fast_paths.cpp): per row, R in double, then per pixel
// dz = min(max(float(R) + float(a)·i, 0), 1) and dz < stored (Lab5.T1's GL_LESS).
// The operand order of _mm_max_ps / _mm_min_ps is chosen so that a NaN and a −0
// come out as std::max / std::min give them. What makes it fast: empty rows are
// skipped four at a time, and each row's runs of set bits (a triangle's row is
// one run) are walked in blocks of four; the last block may reach past the run,
// and its extra lanes are masked off and rewrite their own value — never past
// the tile, which only this worker touches.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "05_visibility/visibility.hpp"

namespace rasterlab::engine::fast {

inline int depth_test_tile_sse2(const lab5::DepthPlane& p, lab3::FixedVec2 off, CoverageMask& mask,
                                lab5::DepthTarget target, bool write) {
    const PixelRect& tile = mask.tile;
    const double ox = 0.5 + static_cast<double>(off.x) / 256.0, oy = 0.5 + static_cast<double>(off.y) / 256.0;
    const double dx0 = (static_cast<double>(tile.x0) + ox) - p.x0;
    const float a = static_cast<float>(p.a);
    int left = 0;
    const int h = tile.height(), tw = tile.width();
    for (int j = 0; j < h; ++j) {
        if (j + 4 <= h && (mask.rows[static_cast<std::size_t>(j)] | mask.rows[static_cast<std::size_t>(j) + 1] |
                           mask.rows[static_cast<std::size_t>(j) + 2] | mask.rows[static_cast<std::size_t>(j) + 3]) == 0) {
            j += 3;
            continue;
        }
        const std::uint64_t row = mask.rows[static_cast<std::size_t>(j)];
        if (row == 0) continue;
        const int y = tile.y0 + j;
        const float r = static_cast<float>((p.d0 + p.b * ((static_cast<double>(y) + oy) - p.y0)) + p.a * dx0);
        float* dst = target.data + static_cast<std::size_t>(y) * static_cast<std::size_t>(target.width) +
                     static_cast<std::size_t>(tile.x0);
#if defined(__SSE2__)
        const __m128 va = _mm_set1_ps(a), vr = _mm_set1_ps(r), zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
        const __m128 lanes = _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f);
#endif
        std::uint64_t keep = 0;
        for (std::uint64_t rest = row; rest != 0;) {  // runs of set bits [lo, hi)
            const int lo = std::countr_zero(rest);
            const std::uint64_t from_lo = rest >> lo;
            const int hi = from_lo == ~std::uint64_t{0} >> lo ? 64 : lo + std::countr_zero(~from_lo);
            int i = lo;
#if defined(__SSE2__)
            for (; i < hi && i + 4 <= tw; i += 4) {
                const __m128 fi = _mm_add_ps(_mm_set1_ps(static_cast<float>(i)), lanes);
                // min(max(d, 0), 1) as std::max(d, 0.0f) / std::min(d, 1.0f): (0 > d) ? 0 : d, then (1 < d) ? 1 : d.
                const __m128 d = _mm_min_ps(one, _mm_max_ps(zero, _mm_add_ps(vr, _mm_mul_ps(va, fi))));
                const __m128 old = _mm_loadu_ps(dst + i);
                const __m128 pass = _mm_and_ps(_mm_cmplt_ps(d, old), _mm_cmplt_ps(fi, _mm_set1_ps(static_cast<float>(hi))));
                if (write) _mm_storeu_ps(dst + i, _mm_or_ps(_mm_and_ps(pass, d), _mm_andnot_ps(pass, old)));
                const unsigned bits = static_cast<unsigned>(_mm_movemask_ps(pass));
                keep |= static_cast<std::uint64_t>(bits) << i;
                left += count_bits(bits);
            }
#endif
            for (; i < hi; ++i) {  // what is left (the tile's last pixels; everything without SSE2)
                const float d = std::min(std::max(r + a * static_cast<float>(i), 0.0f), 1.0f);
                const bool pass = d < dst[i];
                if (write && pass) dst[i] = d;
                keep |= std::uint64_t{pass} << i;
                left += pass;
            }
            rest = hi >= 64 ? 0 : rest & (~std::uint64_t{0} << hi);
        }
        mask.rows[static_cast<std::size_t>(j)] = keep;
    }
    return left;
}

}  // namespace rasterlab::engine::fast

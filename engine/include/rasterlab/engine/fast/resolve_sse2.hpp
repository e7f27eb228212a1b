#pragma once
// Lab4.T3's resolve with SSE2: two channels per register, each lane the same
// double additions in sample order and the same division as the plain
// reference (solutions/04_antialiasing/antialiasing.cpp), so the same bits
// (tests/engine/fast_paths.cpp). The renderer resolves every touched pixel of an
// MSAA frame, so this is on its hot path. Without SSE2 it is the plain loop.
#include <span>

#include <glm/glm.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rasterlab::engine::fast {

inline glm::vec4 resolve_sse2(std::span<const glm::vec4> samples) {
    const double n = static_cast<double>(samples.size());
#if defined(__SSE2__)
    __m128d rg = _mm_setzero_pd(), ba = _mm_setzero_pd();
    for (const glm::vec4& s : samples) {
        const __m128 v = _mm_loadu_ps(&s.r);
        rg = _mm_add_pd(rg, _mm_cvtps_pd(v));                    // r, g as doubles
        ba = _mm_add_pd(ba, _mm_cvtps_pd(_mm_movehl_ps(v, v)));  // b, a as doubles
    }
    const __m128d vn = _mm_set1_pd(n);
    glm::vec4 out;
    _mm_storeu_ps(&out.r, _mm_movelh_ps(_mm_cvtpd_ps(_mm_div_pd(rg, vn)), _mm_cvtpd_ps(_mm_div_pd(ba, vn))));
    return out;
#else
    double r = 0, g = 0, b = 0, a = 0;
    for (const glm::vec4& s : samples) {
        r += s.r;
        g += s.g;
        b += s.b;
        a += s.a;
    }
    return {static_cast<float>(r / n), static_cast<float>(g / n), static_cast<float>(b / n), static_cast<float>(a / n)};
#endif
}

}  // namespace rasterlab::engine::fast

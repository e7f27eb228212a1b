#pragma once
// Lab4.T3's resolve with SSE2: two channels per register, each lane the same
// double additions in sample order and the same division as the plain
// reference (solutions/04_antialiasing/antialiasing.cpp), so the same bits
// (tests/engine/fast_paths.cpp). The renderer resolves every touched pixel of an
// MSAA frame, so this is on its hot path. Only with SSE2 (resolve.hpp calls the
// lab's function otherwise).
#include <span>

#include <glm/glm.hpp>

#include <emmintrin.h>

namespace rasterlab::engine::fast {

inline glm::vec4 resolve_sse2(std::span<const glm::vec4> samples) {
    __m128d rg = _mm_setzero_pd(), ba = _mm_setzero_pd();
    for (const glm::vec4& s : samples) {
        const __m128 v = _mm_loadu_ps(&s.r);
        rg = _mm_add_pd(rg, _mm_cvtps_pd(v));                    // r, g as doubles
        ba = _mm_add_pd(ba, _mm_cvtps_pd(_mm_movehl_ps(v, v)));  // b, a as doubles
    }
    const __m128d vn = _mm_set1_pd(static_cast<double>(samples.size()));
    glm::vec4 out;
    _mm_storeu_ps(&out.r, _mm_movelh_ps(_mm_cvtpd_ps(_mm_div_pd(rg, vn)), _mm_cvtpd_ps(_mm_div_pd(ba, vn))));
    return out;
}

}  // namespace rasterlab::engine::fast

#pragma once
// Float lanes for the fast row shaders (blinn_phong_rows.hpp,
// trilinear_rows.hpp): GCC/Clang vector extensions, so the same source is
// SSE2 code on x86-64 (baseline) and plain code elsewhere. Not lesson content:
// the lesson's reference is shading.hpp; these only evaluate it several pixels
// at a time.
//
// Two widths from one source (lanes_body.inc, included twice):
//   lanes   4 lanes (F4, I4, V3): SSE2, the baseline build;
//   lanes8  8 lanes (F8, I8, V3): AVX2, compiled with `#pragma GCC target("avx2")`
//           (x86-64 GCC only: RASTERLAB_HAVE_AVX2_LANES), used only when
//           lanes8::available() — the CPU has AVX2 (__builtin_cpu_supports) and
//           the environment does not say RASTERLAB_SIMD=sse2 — so the binary still
//           runs on a CPU without AVX2. Same operations per lane in the same order
//           (no FMA), so both widths give the same bits (tests/engine/blinn_phong_widths.cpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)  // #pragma GCC target: GCC
#include <immintrin.h>
#define RASTERLAB_HAVE_AVX2_LANES 1
#else
#define RASTERLAB_HAVE_AVX2_LANES 0
#endif

namespace rasterlab::engine::fast::lanes {

using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));
using F = F4;
using I = I4;
inline constexpr int kLanes = 4;
#define RASTERLAB_LANES 4
#include "rasterlab/engine/fast/lanes_body.inc"
#undef RASTERLAB_LANES

}  // namespace rasterlab::engine::fast::lanes

#if RASTERLAB_HAVE_AVX2_LANES
#pragma GCC push_options
#pragma GCC target("avx2")
namespace rasterlab::engine::fast::lanes8 {

using F8 = float __attribute__((vector_size(32)));
using I8 = std::int32_t __attribute__((vector_size(32)));
using F = F8;
using I = I8;
inline constexpr int kLanes = 8;
#define RASTERLAB_LANES 8
#include "rasterlab/engine/fast/lanes_body.inc"
#undef RASTERLAB_LANES

}  // namespace rasterlab::engine::fast::lanes8
#pragma GCC pop_options
#endif

namespace rasterlab::engine::fast::lanes8 {
// Whether the 8-lane (AVX2) code may run here: built in, the CPU has AVX2, and
// RASTERLAB_SIMD is not "sse2" (read once; for A/B measurements).
inline bool available() {
#if RASTERLAB_HAVE_AVX2_LANES
    static const bool ok = [] {
        const char* e = std::getenv("RASTERLAB_SIMD");
        if (e && std::strcmp(e, "sse2") == 0) return false;
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
    }();
    return ok;
#else
    return false;
#endif
}
}  // namespace rasterlab::engine::fast::lanes8

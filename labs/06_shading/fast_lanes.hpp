#pragma once
// Four float lanes for the fast row shaders (fast_blinn_phong.hpp, Lab 7's
// fast_trilinear.hpp): GCC/Clang vector extensions, so the same source is
// SSE2 code on x86-64 (baseline) and plain code elsewhere. Not lesson content:
// the lesson's reference is shading.hpp; these only evaluate it 4 pixels at a time.
#include <cmath>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace rasterlab::lab6::lanes {

using F4 = float __attribute__((vector_size(16)));
using I4 = std::int32_t __attribute__((vector_size(16)));

inline F4 splat(float x) { return F4{x, x, x, x}; }
inline F4 vmin(F4 a, F4 b) { return a < b ? a : b; }
// max(a, b); a NaN in a gives b.
inline F4 vmax(F4 a, F4 b) { return a > b ? a : b; }
inline F4 vsqrt(F4 x) {
#if defined(__SSE2__)
    return reinterpret_cast<F4>(_mm_sqrt_ps(reinterpret_cast<__m128>(x)));
#else
    return F4{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}
// 1/x and 1/sqrt(x): the SSE estimates refined by one Newton step (relative
// error ~1e-7, a few float ulp; the exact division elsewhere). 0 → inf (callers
// select the zero case away).
inline F4 vrcp(F4 x) {
#if defined(__SSE2__)
    const F4 r = reinterpret_cast<F4>(_mm_rcp_ps(reinterpret_cast<__m128>(x)));
    return r * (2.0f - x * r);
#else
    return 1.0f / x;
#endif
}
inline F4 vrsqrt(F4 x) {
#if defined(__SSE2__)
    const F4 r = reinterpret_cast<F4>(_mm_rsqrt_ps(reinterpret_cast<__m128>(x)));
    return r * (1.5f - (0.5f * x) * (r * r));
#else
    return 1.0f / vsqrt(x);
#endif
}
// floor for |x| < 2^31.
inline F4 vfloor(F4 x) {
    const F4 t = __builtin_convertvector(__builtin_convertvector(x, I4), F4);
    return t > x ? t - 1.0f : t;
}
inline I4 to_int(F4 x) { return __builtin_convertvector(x, I4); }  // truncates
inline F4 to_float(I4 x) { return __builtin_convertvector(x, F4); }
inline I4 vmin(I4 a, I4 b) { return a < b ? a : b; }

// A 3-vector of lanes.
struct V3 {
    F4 x, y, z;
};
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(const V3& a, F4 s) { return {a.x * s, a.y * s, a.z * s}; }
inline F4 dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// x / |x|, and the zero vector where |x|² ≤ tiny (the lab's "undefined direction").
// Unlike lab6::safe_normalize it does not rescale first: for the lengths a
// renderer meets (1e-18 … 1e18) the result agrees to float rounding.
inline V3 normalize_or_zero(const V3& v, float tiny = 0.0f) {
    const F4 d = dot(v, v);
    const F4 inv = vrsqrt(d);
    const F4 s = d > tiny ? inv : splat(0.0f);
    return v * s;
}

// max(0, c)^p as lab6's specular term: c ≤ 0 (or NaN) → 0 for every p, c capped
// at 1; p a non-negative integer, by repeated squaring (exact to a few ulp).
inline F4 clamped_power_int(F4 c, unsigned p) {
    const F4 zero = splat(0.0f);
    const F4 x = vmin(vmax(c, zero), splat(1.0f));
    F4 r = splat(1.0f), b = x;
    if (p != 0 && (p & (p - 1)) == 0) {  // a power of two (64): squarings only
        for (unsigned e = p; e > 1; e >>= 1) b *= b;
        return c > zero ? b : zero;
    }
    for (unsigned e = p; e; e >>= 1) {
        if (e & 1u) r *= b;
        b *= b;
    }
    return c > zero ? r : zero;
}
// The same for any p ≥ 0 (std::pow per lane).
inline F4 clamped_power(F4 c, float p) {
    F4 r;
    for (int k = 0; k < 4; ++k) r[k] = c[k] > 0.0f ? std::pow(std::min(1.0f, c[k]), p) : 0.0f;
    return r;
}

// log2 for finite x > 0, |error| < 1e-6: x = m·2^e with
// m ∈ [√½, √2), log2 m = 2/ln 2 · atanh((m − 1)/(m + 1)) by its series to t⁷.
inline F4 fast_log2(F4 x) {
    I4 bits = reinterpret_cast<I4>(x);
    I4 e = ((bits >> 23) & 0xff) - 127;
    F4 m = reinterpret_cast<F4>((bits & 0x007fffff) | 0x3f800000);  // [1, 2)
    const auto big = m > 1.41421356f;
    m = big ? m * 0.5f : m;
    e = big ? e + 1 : e;
    const F4 t = (m - 1.0f) * vrcp(m + 1.0f), t2 = t * t;
    const F4 s = t * (2.0f + t2 * (2.0f / 3.0f + t2 * (2.0f / 5.0f + t2 * (2.0f / 7.0f))));
    return __builtin_convertvector(e, F4) + s * 1.44269504f;
}

}  // namespace rasterlab::lab6::lanes

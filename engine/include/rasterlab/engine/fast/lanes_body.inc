// The lane library of lanes.hpp, written once for any lane count and
// included twice by it (NO include guard): in namespace lanes with
// RASTERLAB_LANES 4 (F = F4, SSE2, baseline x86-64) and in namespace lanes8
// with RASTERLAB_LANES 8 (F = F8) inside `#pragma GCC target("avx2")`. Every
// operation is per lane and in the same order at both widths (no FMA: AVX2
// without -mfma, and -ffp-contract=off), so a pixel gets the same bits from
// either width. Before including: F, I (float and int32 lanes), kLanes.

inline F splat(float x) { return x - F{}; }  // x − (+0) = x exactly, also for −0 and NaN
inline F ramp() {                            // 0, 1, …, kLanes − 1
    F r{};
    for (int k = 0; k < kLanes; ++k) r[k] = static_cast<float>(k);
    return r;
}
inline F vmin(F a, F b) { return a < b ? a : b; }
// max(a, b); a NaN in a gives b.
inline F vmax(F a, F b) { return a > b ? a : b; }
#if RASTERLAB_LANES == 8
inline F vsqrt(F x) { return reinterpret_cast<F>(_mm256_sqrt_ps(reinterpret_cast<__m256>(x))); }
// 1/x and 1/sqrt(x): the hardware estimates refined by one Newton step (the
// 256-bit estimate instructions give the 128-bit ones' bits per lane).
inline F vrcp(F x) {
    const F r = reinterpret_cast<F>(_mm256_rcp_ps(reinterpret_cast<__m256>(x)));
    return r * (2.0f - x * r);
}
inline F vrsqrt(F x) {
    const F r = reinterpret_cast<F>(_mm256_rsqrt_ps(reinterpret_cast<__m256>(x)));
    return r * (1.5f - (0.5f * x) * (r * r));
}
#else
inline F vsqrt(F x) {
#if defined(__SSE2__)
    return reinterpret_cast<F>(_mm_sqrt_ps(reinterpret_cast<__m128>(x)));
#else
    F r;
    for (int k = 0; k < kLanes; ++k) r[k] = std::sqrt(x[k]);
    return r;
#endif
}
// 1/x and 1/sqrt(x): the SSE estimates refined by one Newton step (relative
// error ~1e-7, a few float ulp; the exact division elsewhere). 0 → inf (callers
// select the zero case away).
inline F vrcp(F x) {
#if defined(__SSE2__)
    const F r = reinterpret_cast<F>(_mm_rcp_ps(reinterpret_cast<__m128>(x)));
    return r * (2.0f - x * r);
#else
    return 1.0f / x;
#endif
}
inline F vrsqrt(F x) {
#if defined(__SSE2__)
    const F r = reinterpret_cast<F>(_mm_rsqrt_ps(reinterpret_cast<__m128>(x)));
    return r * (1.5f - (0.5f * x) * (r * r));
#else
    return 1.0f / vsqrt(x);
#endif
}
#endif
// floor for |x| < 2^31.
inline F vfloor(F x) {
    const F t = __builtin_convertvector(__builtin_convertvector(x, I), F);
    return t > x ? t - 1.0f : t;
}
inline I to_int(F x) { return __builtin_convertvector(x, I); }  // truncates
inline F to_float(I x) { return __builtin_convertvector(x, F); }
inline I vmin(I a, I b) { return a < b ? a : b; }
// Whether any / every lane of a comparison mask (−1 or 0 per lane) is set.
inline int mask_bits(I m) {
#if RASTERLAB_LANES == 8
    return _mm256_movemask_ps(reinterpret_cast<__m256>(m));
#elif defined(__SSE2__)
    return _mm_movemask_ps(reinterpret_cast<__m128>(m));
#else
    int b = 0;
    for (int k = 0; k < kLanes; ++k) b |= (m[k] != 0 ? 1 : 0) << k;
    return b;
#endif
}
inline bool any_lane(I m) { return mask_bits(m) != 0; }
inline bool all_lanes(I m) { return mask_bits(m) == (1 << kLanes) - 1; }

// A 3-vector of lanes.
struct V3 {
    F x, y, z;
};
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(const V3& a, const V3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(const V3& a, F s) { return {a.x * s, a.y * s, a.z * s}; }
inline F dot(const V3& a, const V3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// x / |x|, and the zero vector where |x|² ≤ tiny (the lab's "undefined direction").
// Unlike lab6::safe_normalize it does not rescale first: for the lengths a
// renderer meets (1e-18 … 1e18) the result agrees to float rounding.
inline V3 normalize_or_zero(const V3& v, float tiny = 0.0f) {
    const F d = dot(v, v);
    const F inv = vrsqrt(d);
    const F s = d > tiny ? inv : splat(0.0f);
    return v * s;
}

// max(0, c)^p as lab6's specular term: c ≤ 0 (or NaN) → 0 for every p, c capped
// at 1; p a non-negative integer, by repeated squaring (exact to a few ulp).
inline F clamped_power_int(F c, unsigned p) {
    const F zero = splat(0.0f);
    const F x = vmin(vmax(c, zero), splat(1.0f));
    F r = splat(1.0f), b = x;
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
inline F clamped_power(F c, float p) {
    F r;
    for (int k = 0; k < kLanes; ++k) r[k] = c[k] > 0.0f ? std::pow(std::min(1.0f, c[k]), p) : 0.0f;
    return r;
}

// log2 for finite x > 0, |error| < 1e-6: x = m·2^e with
// m ∈ [√½, √2), log2 m = 2/ln 2 · atanh((m − 1)/(m + 1)) by its series to t⁷.
inline F fast_log2(F x) {
    I bits = reinterpret_cast<I>(x);
    I e = ((bits >> 23) & 0xff) - 127;
    F m = reinterpret_cast<F>((bits & 0x007fffff) | 0x3f800000);  // [1, 2)
    const auto big = m > 1.41421356f;
    m = big ? m * 0.5f : m;
    e = big ? e + 1 : e;
    const F t = (m - 1.0f) * vrcp(m + 1.0f), t2 = t * t;
    const F s = t * (2.0f + t2 * (2.0f / 3.0f + t2 * (2.0f / 5.0f + t2 * (2.0f / 7.0f))));
    return __builtin_convertvector(e, F) + s * 1.44269504f;
}

// BlinnPhongRows's row kernel (blinn_phong_rows.hpp), written once and
// included twice by it (NO include guard): in fast_detail::w4 with the 4-lane
// library (lanes, SSE2) and in fast_detail::w8 with the 8-lane one (lanes8,
// AVX2, inside `#pragma GCC target("avx2")`). A pixel's value does not depend
// on the lane count or on which lane it is in: every lane computes the same
// expressions from its own pixel offset fx.

inline F display(F x, ToneMap tone) {
    const F zero = splat(0.0f), one = splat(1.0f);
    if (tone == ToneMap::clamp) return vmin(vmax(x, zero), one);  // NaN → 0
    const F rh = x / (1.0f + x);
    return x > zero ? (x == __builtin_huge_valf() ? one : rh) : zero;
}

// Stores RGBA (alpha 1) of the lanes whose bit is set in mk to out[4·j ...]:
// the lanes transposed into pixels in registers, one 16-byte store a pixel.
inline void store_rgba(F r, F g, F b, unsigned mk, float* out) {
#if RASTERLAB_LANES == 8
    const __m256 R = reinterpret_cast<__m256>(r), G = reinterpret_cast<__m256>(g), B = reinterpret_cast<__m256>(b);
    const __m256 A = _mm256_set1_ps(1.0f);
    const __m256 t0 = _mm256_unpacklo_ps(R, G), t1 = _mm256_unpackhi_ps(R, G);  // r0 g0 r1 g1 | r4 g4 r5 g5; 2, 3 | 6, 7
    const __m256 t2 = _mm256_unpacklo_ps(B, A), t3 = _mm256_unpackhi_ps(B, A);
    const __m256 p[4] = {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xee),
                         _mm256_shuffle_ps(t1, t3, 0x44), _mm256_shuffle_ps(t1, t3, 0xee)};  // pixels j | j + 4
    for (int j = 0; j < 4; ++j) {
        if ((mk >> j) & 1u) _mm_storeu_ps(out + 4 * j, _mm256_castps256_ps128(p[j]));
        if ((mk >> (j + 4)) & 1u) _mm_storeu_ps(out + 4 * (j + 4), _mm256_extractf128_ps(p[j], 1));
    }
#elif defined(__SSE2__)
    __m128 R = reinterpret_cast<__m128>(r), G = reinterpret_cast<__m128>(g), B = reinterpret_cast<__m128>(b);
    __m128 A = _mm_set1_ps(1.0f);
    _MM_TRANSPOSE4_PS(R, G, B, A);  // now pixels 0, 1, 2, 3
    const __m128 p[4] = {R, G, B, A};
    for (int j = 0; j < 4; ++j)
        if ((mk >> j) & 1u) _mm_storeu_ps(out + 4 * j, p[j]);
#else
    for (int j = 0; j < kLanes; ++j)
        if ((mk >> j) & 1u) {
            float* o = out + 4 * j;
            o[0] = r[j];
            o[1] = g[j];
            o[2] = b[j];
            o[3] = 1.0f;
        }
#endif
}

// Stores RGBA (alpha 1) of lanes 0 … n−1 to dst[0 … n−1] (any addresses).
inline void store_rgba_lanes(F r, F g, F b, int n, float* const* dst) {
#if RASTERLAB_LANES == 8
    const __m256 R = reinterpret_cast<__m256>(r), G = reinterpret_cast<__m256>(g), B = reinterpret_cast<__m256>(b);
    const __m256 A = _mm256_set1_ps(1.0f);
    const __m256 t0 = _mm256_unpacklo_ps(R, G), t1 = _mm256_unpackhi_ps(R, G);
    const __m256 t2 = _mm256_unpacklo_ps(B, A), t3 = _mm256_unpackhi_ps(B, A);
    const __m256 p[4] = {_mm256_shuffle_ps(t0, t2, 0x44), _mm256_shuffle_ps(t0, t2, 0xee),
                         _mm256_shuffle_ps(t1, t3, 0x44), _mm256_shuffle_ps(t1, t3, 0xee)};  // lanes j | j + 4
    for (int j = 0; j < 4 && j < n; ++j) _mm_storeu_ps(dst[j], _mm256_castps256_ps128(p[j]));
    for (int j = 4; j < n; ++j) _mm_storeu_ps(dst[j], _mm256_extractf128_ps(p[j - 4], 1));
#elif defined(__SSE2__)
    __m128 R = reinterpret_cast<__m128>(r), G = reinterpret_cast<__m128>(g), B = reinterpret_cast<__m128>(b);
    __m128 A = _mm_set1_ps(1.0f);
    _MM_TRANSPOSE4_PS(R, G, B, A);
    const __m128 p[4] = {R, G, B, A};
    for (int j = 0; j < n; ++j) _mm_storeu_ps(dst[j], p[j]);
#else
    for (int j = 0; j < n; ++j) {
        dst[j][0] = r[j];
        dst[j][1] = g[j];
        dst[j][2] = b[j];
        dst[j][3] = 1.0f;
    }
#endif
}

// The displayed RGB of kLanes pixels at offsets (fx, fy) from the triangle's
// origin pixel, each lane its own pixel (any rows). Every plane is evaluated
// as (v + b·fy) + a·fx in every lane, so a pixel's value does not depend on
// which lane, pass or row order computes it (blinn_phong_row and
// blinn_phong_rows give the same bits).
template <class Albedo, class RowTriangle>
inline V3 blinn_phong_lanes(const Draw& d, const RowTriangle& t, ToneMap tone, const Albedo& albedo, F fx, F fy) {
    auto at = [fx, fy](const lab4::Plane& p) { return (splat(p.v) + splat(p.b) * fy) + splat(p.a) * fx; };
    const F D = at(t.D);
    const F inv_D = vrcp(D);
    const V3 P{at(t.P[0]) * inv_D, at(t.P[1]) * inv_D, at(t.P[2]) * inv_D};
    const V3 n = normalize_or_zero(V3{at(t.N[0]), at(t.N[1]), at(t.N[2])} * splat(t.flip));
    V3 kd{splat(d.k_d.x), splat(d.k_d.y), splat(d.k_d.z)};
    if constexpr (Albedo::enabled) {
        V3 a;
#if RASTERLAB_LANES == 8
        albedo.lookup8(t.tex, fx, fy, D, inv_D, a);
#else
        albedo.lookup(t.tex, fx, fy, D, inv_D, a);
#endif
        kd = V3{kd.x * a.x, kd.y * a.y, kd.z * a.z};
    }
    const V3 v = normalize_or_zero(V3{splat(d.eye.x), splat(d.eye.y), splat(d.eye.z)} - P);
    V3 L{splat(d.base.x), splat(d.base.y), splat(d.base.z)};
    for (const Light1& li : d.lights) {
        V3 l;
        V3 E{splat(li.E.x), splat(li.E.y), splat(li.E.z)};
        if (li.directional) {
            l = V3{splat(li.l.x), splat(li.l.y), splat(li.l.z)};
        } else {
            const V3 dl = V3{splat(li.position.x), splat(li.position.y), splat(li.position.z)} - P;
            const F r2 = dot(dl, dl);
            const F rinv = vrsqrt(r2);
            const auto has = r2 > 0.0f;
            l = dl * (has ? rinv : splat(0.0f));
            const F r = r2 * rinv;
            // 1/max(r, kMinLightDistance)²
            F att = has ? (r < kMinLightDistance ? splat(1.0f / (kMinLightDistance * kMinLightDistance))
                                                 : rinv * rinv)
                        : splat(0.0f);
            if (std::isfinite(li.range)) {
                const F q = r * (1.0f / li.range), q2 = q * q;
                att *= vmin(vmax(1.0f - q2 * q2, splat(0.0f)), splat(1.0f));
            }
            E = E * att;
        }
        const F diff = vmax(dot(n, l), splat(0.0f));
        const V3 h = normalize_or_zero(v + l, 1e-12f);
        const F c = dot(n, h);
        const F spec = d.p_int ? clamped_power_int(c, static_cast<unsigned>(d.p)) : clamped_power(c, d.p);
        L.x += E.x * (kd.x * diff + d.k_s.x * spec);
        L.y += E.y * (kd.y * diff + d.k_s.y * spec);
        L.z += E.z * (kd.z * diff + d.k_s.z * spec);
    }
    return V3{display(L.x, tone), display(L.y, tone), display(L.z, tone)};
}

// Shades the set bits of one tile row (lab4::SampleRenderer's row shaders).
template <class Albedo, class RowTriangle>
void blinn_phong_row(const Draw& d, const RowTriangle& t, ToneMap tone, const Albedo& albedo, int x0, int y,
                     std::uint64_t bits, float* out) {
    const F fy = splat(static_cast<float>(y - t.y0));
    const F step = ramp();
    const int first = std::countr_zero(bits), last = 63 - std::countl_zero(bits);
    for (int k = first; k <= last; k += kLanes) {
        const unsigned mk = static_cast<unsigned>(bits >> k) & ((1u << kLanes) - 1u);
        if (!mk) continue;
        const F fx = splat(static_cast<float>(x0 + k - t.x0)) + step;
        const V3 c = blinn_phong_lanes(d, t, tone, albedo, fx, fy);
        store_rgba(c.x, c.y, c.z, mk, out + 4 * k);
    }
}

// Shades the set bits of rows[0 … h−1] (row j is pixel row y0 + j; bit k is
// pixel x0 + k), PACKED: the covered pixels of all rows, kLanes at a time,
// whatever row each is in, so a triangle a few pixels wide fills the lanes
// (one pass per kLanes pixels, not one per row). Pixel (x0 + k, y0 + j)'s RGBA
// goes to out + j·stride + 4k. The same bits as blinn_phong_row, pixel by pixel.
template <class Albedo, class RowTriangle>
void blinn_phong_rows(const Draw& d, const RowTriangle& t, ToneMap tone, const Albedo& albedo, int x0, int y0,
                      const std::uint64_t* rows, int h, float* out, std::ptrdiff_t stride) {
    // The lanes' offsets are built in registers (a lane written by a blend),
    // not in memory: scalar stores read back as one vector would stall.
    I lane;
    for (int k = 0; k < kLanes; ++k) lane[k] = k;
    I xs{}, ys{};
    float* dst[kLanes];
    int n = 0;
    auto flush = [&] {
        // idle lanes repeat the last pixel (finite values, not stored)
        const auto idle = lane >= n;
        xs = idle ? xs[n - 1] - I{} : xs;
        ys = idle ? ys[n - 1] - I{} : ys;
        const V3 c = blinn_phong_lanes(d, t, tone, albedo, to_float(xs), to_float(ys));
        store_rgba_lanes(c.x, c.y, c.z, n, dst);
        n = 0;
    };
    constexpr std::uint64_t full = (std::uint64_t{1} << kLanes) - 1u;
    for (int j = 0; j < h; ++j) {
        const I fy = (y0 + j - t.y0) - I{};
        float* row = out + j * stride;
        for (std::uint64_t b = rows[j]; b;) {
            const int k = std::countr_zero(b);
            if (n == 0 && k <= 64 - kLanes && ((b >> k) & full) == full) {
                // kLanes covered pixels in a row (the inside of a large triangle):
                // the lanes straight from the row, one contiguous store.
                const V3 c = blinn_phong_lanes(d, t, tone, albedo, to_float(((x0 + k - t.x0) - I{}) + lane),
                                               to_float(fy));
                store_rgba(c.x, c.y, c.z, static_cast<unsigned>(full), row + 4 * k);
                b &= ~(full << k);
                continue;
            }
            b &= b - 1;
            const auto at = lane == n;
            xs = at ? (x0 + k - t.x0) - I{} : xs;
            ys = at ? fy : ys;
            dst[n] = row + 4 * k;
            if (++n == kLanes) flush();
        }
    }
    if (n) flush();
}

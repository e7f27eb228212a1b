// The lane code of trilinear_rows.hpp, written once and included twice by it
// (NO include guard): in fast_detail::w4 with Lab 6's 4-lane library (lanes,
// SSE2) and in fast_detail::w8 with the 8-lane one (lanes8, AVX2, inside
// `#pragma GCC target("avx2")`). Every lane computes the same expressions for
// its own pixel, so a pixel's value does not depend on the lane count; only
// how the texels are fetched differs (an AVX2 gather at 8 lanes).

inline I splat_int(std::int32_t x) { return x - I{}; }

// Byte shift / 8 of every texel (shift ∈ {0, 8, 16}) as an integer 0 … 255.
#if RASTERLAB_LANES == 8
// One byte shuffle instead of a shift and a mask: the same integer, so the same float.
inline I byte_of(I t, int shift) {
    const char c = static_cast<char>(shift / 8), z = static_cast<char>(0x80);
    const __m256i sel = _mm256_setr_epi8(c, z, z, z, static_cast<char>(c + 4), z, z, z, static_cast<char>(c + 8), z, z,
                                         z, static_cast<char>(c + 12), z, z, z, c, z, z, z, static_cast<char>(c + 4), z,
                                         z, z, static_cast<char>(c + 8), z, z, z, static_cast<char>(c + 12), z, z, z);
    return reinterpret_cast<I>(_mm256_shuffle_epi8(reinterpret_cast<__m256i>(t), sel));
}
#else
inline I byte_of(I t, int shift) { return (t >> shift) & 0xff; }
#endif

// Bilinear RGB in level L[j] at wrapped (fu, fv) ∈ [0, 1), lane by lane.
inline V3 bilinear(const Rgba8MipChain& c, I L, F fu, F fv) {
    const bool same = all_lanes(L == L[0]);
    const Rgba8MipChain::Level* lv[kLanes];
    I wi, hi;
    if (same) {
        lv[0] = &c.level(L[0]);
        wi = splat_int(lv[0]->width);
        hi = splat_int(lv[0]->height);
    } else {
        for (int k = 0; k < kLanes; ++k) {
            lv[k] = &c.level(L[k]);
            wi[k] = lv[k]->width;
            hi[k] = lv[k]->height;
        }
    }
    const I mw = wi - 1, mh = hi - 1;
    const F s = fu * to_float(wi) - 0.5f, t = fv * to_float(hi) - 0.5f;
    const F fs = vfloor(s), ft = vfloor(t);
    const F a = s - fs, b = t - ft;
    const I i0 = to_int(fs), j0 = to_int(ft);
    const I ia = i0 & mw, ib = (i0 + 1) & mw, ja = j0 & mh, jb = (j0 + 1) & mh;
    I t00, t10, t01, t11;
    if (same) {  // one level (the usual case)
        const std::uint32_t* p = lv[0]->texels.data();
        const int sh = lv[0]->shift_w;
        const I r0 = ja << sh, r1 = jb << sh;
        const I o00 = r0 + ia, o10 = r0 + ib, o01 = r1 + ia, o11 = r1 + ib;
#if RASTERLAB_LANES == 8
        const int* base = reinterpret_cast<const int*>(p);
        auto gather = [base](I o) {
            return reinterpret_cast<I>(_mm256_i32gather_epi32(base, reinterpret_cast<__m256i>(o), 4));
        };
        t00 = gather(o00);
        t10 = gather(o10);
        t01 = gather(o01);
        t11 = gather(o11);
#else
        // Vectors built from scalars with initializers, not lane by lane
        // (lane stores followed by a vector load stall store forwarding).
        auto at = [p](I o, int k) { return static_cast<std::int32_t>(p[o[k]]); };
        t00 = I{at(o00, 0), at(o00, 1), at(o00, 2), at(o00, 3)};
        t10 = I{at(o10, 0), at(o10, 1), at(o10, 2), at(o10, 3)};
        t01 = I{at(o01, 0), at(o01, 1), at(o01, 2), at(o01, 3)};
        t11 = I{at(o11, 0), at(o11, 1), at(o11, 2), at(o11, 3)};
#endif
    } else {
        for (int k = 0; k < kLanes; ++k) {
            const std::uint32_t* p = lv[k]->texels.data();
            const int sh = lv[k]->shift_w;
            const std::uint32_t* r0 = p + (static_cast<std::size_t>(ja[k]) << sh);
            const std::uint32_t* r1 = p + (static_cast<std::size_t>(jb[k]) << sh);
            t00[k] = static_cast<std::int32_t>(r0[ia[k]]);
            t10[k] = static_cast<std::int32_t>(r0[ib[k]]);
            t01[k] = static_cast<std::int32_t>(r1[ia[k]]);
            t11[k] = static_cast<std::int32_t>(r1[ib[k]]);
        }
    }
    auto channel = [&](int shift) {
        const F c00 = to_float(byte_of(t00, shift)), c10 = to_float(byte_of(t10, shift));
        const F c01 = to_float(byte_of(t01, shift)), c11 = to_float(byte_of(t11, shift));
        const F u0 = c00 + a * (c10 - c00), u1 = c01 + a * (c11 - c01);
        return (u0 + b * (u1 - u0)) * (1.0f / 255.0f);
    };
    return V3{channel(0), channel(8), channel(16)};
}

// Rgba8MipChain::trilinear4's rule at kLanes uv.
inline void trilinear(const Rgba8MipChain& c, F u, F v, F lambda, V3& out) {
    const int top = c.count() - 1;
    const F topf = splat(static_cast<float>(top));
    const F d = lambda == lambda ? vmin(vmax(lambda, splat(0.0f)), topf) : topf;
    const I d0 = to_int(d);
    const F f = d - to_float(d0);
    // |u| ≥ 2^24: a float that large is an integer, its fraction 0 (also NaN, inf).
    u = (u > -16777216.0f) & (u < 16777216.0f) ? u : splat(0.0f);
    v = (v > -16777216.0f) & (v < 16777216.0f) ? v : splat(0.0f);
    const F fu = u - vfloor(u), fv = v - vfloor(v);
    out = bilinear(c, d0, fu, fv);
    if (any_lane(f > 0.0f)) {  // where f = 0 the blend below gives out exactly, so skipping it changes no lane
        const V3 c1 = bilinear(c, vmin(d0 + 1, splat_int(top)), fu, fv);
        out = V3{out.x + f * (c1.x - out.x), out.y + f * (c1.y - out.y), out.z + f * (c1.z - out.z)};
    }
}

// TrilinearAlbedo::lookup at kLanes pixels.
inline void albedo_lookup(const Rgba8TexturedDraw& draw, const lab4::Plane& U, const lab4::Plane& V,
                          const lab4::Plane& Dp, F fx, F fy, F inv_D, V3& rgb) {
    const glm::vec4 k = draw.factor;
    if (!draw.texture) {
        rgb = V3{splat(k.x), splat(k.y), splat(k.z)};
        return;
    }
    const Rgba8MipChain& tex = *draw.texture;
    const F Nu = U.v + U.a * fx + U.b * fy, Nv = V.v + V.a * fx + V.b * fy;
    const F u = Nu * inv_D, v = Nv * inv_D;
    const F dudx = (U.a - u * Dp.a) * inv_D, dvdx = (V.a - v * Dp.a) * inv_D;
    const F dudy = (U.b - u * Dp.b) * inv_D, dvdy = (V.b - v * Dp.b) * inv_D;
    const float W = static_cast<float>(tex.level(0).width), H = static_cast<float>(tex.level(0).height);
    const F x = (dudx * W) * (dudx * W) + (dvdx * H) * (dvdx * H);
    const F y = (dudy * W) * (dudy * W) + (dvdy * H) * (dvdy * H);
    const F r2 = vmax(x, y);
    // Non-finite → top level (kLodMax); zero → level 0 (kLodMin clamps there).
    const auto finite = (x < 3e38f) & (y < 3e38f);
    const F lam = 0.5f * fast_log2(vmin(vmax(r2, splat(1e-30f)), splat(1e30f)));
    V3 c;
    trilinear(tex, u, v, finite ? lam : splat(static_cast<float>(kLodMax)), c);
    rgb = V3{c.x * k.x, c.y * k.y, c.z * k.z};
}

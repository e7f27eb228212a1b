#pragma once
// The fast path of Lab 7's trilinear lookup (renderer glue, not a student
// task): the lesson's reference is sample_trilinear + mip_level (mipmap.hpp)
// on a float MipChain; this is the same filter on an RGBA8 chain (what a GPU
// texture holds: 4 bytes a texel, unorm code/255), repeat wrap, power-of-two
// sides, for Lab 6's FastBlinnPhongShader as its albedo (fast_blinn_phong.hpp).
//
//   λ    = log2 ρ, ρ = max(|(du/dx·W, dv/dx·H)|, |(du/dy·W, dv/dy·H)|) (Lab7.T7b,
//          OpenGL's isotropic rule), with the EXACT derivatives of the
//          perspective-correct uv at the pixel (as TextureShader's uv_at does:
//          uv = N/D with N, D affine, d(uv)/dx = (∂N/∂x − uv·∂D/∂x)/D), in float,
//          log2 by a short series (|error| < 1e-6);
//   d    = clamp(λ, 0, top), d0 = ⌊d⌋, f = d − d0 (Lab7.T9), bilinear in levels
//          d0 and d0 + 1 (texel centres at half-integers, s = u·W − ½, repeat), lerp.
//
// Agreement with the reference (tests/lab07/fast_trilinear.cpp): on a chain
// whose texels are exact bytes, within 1e-5 per channel of sample_trilinear at
// the same uv and λ; from a float chain (rounded to bytes) within 0.5/255 + 1e-4.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "04_antialiasing/sample_draw.hpp"
#include "06_shading/fast_lanes.hpp"
#include "07_textures/mipmap.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab7 {

// A mip chain of RGBA8 texels with power-of-two sides (level 0 is W × H, level
// k is max(1, W>>k) × max(1, H>>k), down to 1 × 1).
class Rgba8MipChain {
public:
    struct Level {
        int width = 0, height = 0, shift_w = 0;  // shift_w = log2 width
        std::vector<std::uint32_t> texels;       // row-major from t = 0; bytes r, g, b, a
    };

    // The chain a GPU application builds on the CPU (the benchmark's): level
    // k+1 texel = (p00 + p10 + p01 + p11 + 2) >> 2 per channel, from level 0
    // (4 channels, Image8::pixel(s, t)). Power-of-two sides only (InputError
    // naming "Rgba8MipChain" otherwise). A side of 1 stays 1 (then the box is 2 texels,
    // (p0 + p1 + 1) >> 1).
    static Rgba8MipChain box_rounded(const Image8& level0) {
        check(level0.width(), level0.height(), level0.channels());
        Rgba8MipChain c;
        Level l0;
        l0.width = level0.width();
        l0.height = level0.height();
        l0.shift_w = std::countr_zero(static_cast<unsigned>(l0.width));
        l0.texels.resize(static_cast<std::size_t>(l0.width) * l0.height);
        for (int t = 0; t < l0.height; ++t)
            for (int s = 0; s < l0.width; ++s)
                std::memcpy(&l0.texels[static_cast<std::size_t>(t) * l0.width + s], level0.pixel(s, t), 4);
        c.levels_.push_back(std::move(l0));
        while (c.levels_.back().width > 1 || c.levels_.back().height > 1) {
            const Level& a = c.levels_.back();
            Level b;
            b.width = std::max(1, a.width / 2);
            b.height = std::max(1, a.height / 2);
            b.shift_w = std::countr_zero(static_cast<unsigned>(b.width));
            b.texels.resize(static_cast<std::size_t>(b.width) * b.height);
            const int sx = a.width > 1 ? 2 : 1, sy = a.height > 1 ? 2 : 1;
            for (int t = 0; t < b.height; ++t)
                for (int s = 0; s < b.width; ++s) {
                    std::uint32_t out = 0;
                    for (int ch = 0; ch < 4; ++ch) {
                        unsigned sum = 0;
                        for (int j = 0; j < sy; ++j)
                            for (int i = 0; i < sx; ++i)
                                sum += (a.texels[static_cast<std::size_t>(t * sy + j) * a.width + (s * sx + i)] >>
                                        (8 * ch)) & 0xffu;
                        const unsigned n = static_cast<unsigned>(sx * sy);
                        out |= ((sum + n / 2) / n) << (8 * ch);
                    }
                    b.texels[static_cast<std::size_t>(t) * b.width + s] = out;
                }
            c.levels_.push_back(std::move(b));
        }
        return c;
    }

    // A float chain (e.g. build_mipmap's), each value rounded to the nearest code of 255.
    static Rgba8MipChain from_chain(const MipChain& m) {
        if (m.levels.empty()) throw InputError("Rgba8MipChain", "empty mip chain");
        check(m.levels[0].width(), m.levels[0].height(), m.levels[0].channels());
        Rgba8MipChain c;
        for (const ImageF& img : m.levels) {
            Level l;
            l.width = img.width();
            l.height = img.height();
            l.shift_w = std::countr_zero(static_cast<unsigned>(l.width));
            l.texels.resize(static_cast<std::size_t>(l.width) * l.height);
            for (int t = 0; t < l.height; ++t)
                for (int s = 0; s < l.width; ++s) {
                    std::uint32_t out = 0;
                    for (int ch = 0; ch < 4; ++ch) {
                        const float v = img.pixel(s, t)[ch];
                        const float x = std::isnan(v) ? 0.0f : std::min(1.0f, std::max(0.0f, v));
                        out |= static_cast<std::uint32_t>(std::lround(x * 255.0f)) << (8 * ch);
                    }
                    l.texels[static_cast<std::size_t>(t) * l.width + s] = out;
                }
            c.levels_.push_back(std::move(l));
        }
        return c;
    }

    int count() const noexcept { return static_cast<int>(levels_.size()); }
    const Level& level(int k) const { return levels_[static_cast<std::size_t>(k)]; }
    // The level as float RGBA (for the reference lookups and the tests).
    ImageF level_image(int k) const {
        const Level& l = level(k);
        ImageF img(l.width, l.height, 4);
        for (int t = 0; t < l.height; ++t)
            for (int s = 0; s < l.width; ++s)
                for (int ch = 0; ch < 4; ++ch)
                    img.pixel(s, t)[ch] =
                        static_cast<float>((l.texels[static_cast<std::size_t>(t) * l.width + s] >> (8 * ch)) & 0xffu) /
                        255.0f;
        return img;
    }
    MipChain as_mip_chain() const {
        MipChain m;
        for (int k = 0; k < count(); ++k) m.levels.push_back(level_image(k));
        return m;
    }

    // Trilinear RGB at 4 uv (repeat) with levels of detail λ (Lab7.T9's rule:
    // d = clamp(λ, 0, top), bilinear at ⌊d⌋ and ⌊d⌋ + 1, lerp by the fraction;
    // a NaN λ counts as the top level). Non-finite uv read as 0 (Lab7.T2), and
    // |uv| ≥ 2^24 wraps to 0, as the reference does for such a float.
    void trilinear4(lab6::lanes::F4 u, lab6::lanes::F4 v, lab6::lanes::F4 lambda, lab6::lanes::V3& out) const {
        using namespace lab6::lanes;
        const int top = count() - 1;
        const F4 topf = splat(static_cast<float>(top));
        const F4 d = lambda == lambda ? vmin(vmax(lambda, splat(0.0f)), topf) : topf;
        const I4 d0 = to_int(d);
        const F4 f = d - to_float(d0);
        // |u| ≥ 2^24: a float that large is an integer, its fraction 0 (also NaN, inf).
        u = (u > -16777216.0f) & (u < 16777216.0f) ? u : splat(0.0f);
        v = (v > -16777216.0f) & (v < 16777216.0f) ? v : splat(0.0f);
        const F4 fu = u - vfloor(u), fv = v - vfloor(v);
        out = bilinear4(d0, fu, fv);
        if (f[0] > 0.0f || f[1] > 0.0f || f[2] > 0.0f || f[3] > 0.0f) {
            const V3 c1 = bilinear4(vmin(d0 + 1, I4{top, top, top, top}), fu, fv);
            out = V3{out.x + f * (c1.x - out.x), out.y + f * (c1.y - out.y), out.z + f * (c1.z - out.z)};
        }
    }
    // One lookup (the same code, lane 0), RGB.
    glm::vec3 trilinear(float u, float v, float lambda) const {
        using namespace lab6::lanes;
        V3 c;
        trilinear4(splat(u), splat(v), splat(lambda), c);
        return {c.x[0], c.y[0], c.z[0]};
    }

    // λ of Lab7.T7b from the four derivatives (in float; see the file comment).
    float lod(float dudx, float dvdx, float dudy, float dvdy) const {
        const float W = static_cast<float>(levels_[0].width), H = static_cast<float>(levels_[0].height);
        const float x = (dudx * W) * (dudx * W) + (dvdx * H) * (dvdx * H);
        const float y = (dudy * W) * (dudy * W) + (dvdy * H) * (dvdy * H);
        const float r2 = std::max(x, y);
        if (!std::isfinite(x) || !std::isfinite(y)) return static_cast<float>(kLodMax);
        if (!(r2 > 0.0f)) return static_cast<float>(kLodMin);
        return 0.5f * lab6::lanes::fast_log2(lab6::lanes::splat(r2))[0];
    }

private:
    static void check(int w, int h, int channels) {
        if (w < 1 || h < 1 || channels != 4 || !std::has_single_bit(static_cast<unsigned>(w)) ||
            !std::has_single_bit(static_cast<unsigned>(h)))
            throw InputError("Rgba8MipChain", "needs a 4-channel texture with power-of-two sides, got " +
                                                  std::to_string(w) + "x" + std::to_string(h) + "x" +
                                                  std::to_string(channels));
    }
    // Bilinear RGB in level L[j] at wrapped (fu, fv) ∈ [0, 1), lane by lane.
    lab6::lanes::V3 bilinear4(lab6::lanes::I4 L, lab6::lanes::F4 fu, lab6::lanes::F4 fv) const {
        using namespace lab6::lanes;
        // Vectors are built from scalars with initializers, not lane by lane
        // (lane stores followed by a vector load stall store forwarding).
        const Level* lv[4] = {&levels_[static_cast<std::size_t>(L[0])], &levels_[static_cast<std::size_t>(L[1])],
                              &levels_[static_cast<std::size_t>(L[2])], &levels_[static_cast<std::size_t>(L[3])]};
        const I4 wi{lv[0]->width, lv[1]->width, lv[2]->width, lv[3]->width};
        const I4 hi{lv[0]->height, lv[1]->height, lv[2]->height, lv[3]->height};
        const I4 mw = wi - 1, mh = hi - 1;
        const F4 s = fu * to_float(wi) - 0.5f, t = fv * to_float(hi) - 0.5f;
        const F4 fs = vfloor(s), ft = vfloor(t);
        const F4 a = s - fs, b = t - ft;
        const I4 i0 = to_int(fs), j0 = to_int(ft);
        const I4 ia = i0 & mw, ib = (i0 + 1) & mw, ja = j0 & mh, jb = (j0 + 1) & mh;
        std::int32_t q00[4], q10[4], q01[4], q11[4];
        if (lv[0] == lv[1] && lv[0] == lv[2] && lv[0] == lv[3]) {  // one level (the usual case)
            const std::uint32_t* p = lv[0]->texels.data();
            const int sh = lv[0]->shift_w;
            const I4 r0 = ja << sh, r1 = jb << sh;
            const I4 o00 = r0 + ia, o10 = r0 + ib, o01 = r1 + ia, o11 = r1 + ib;
            for (int j = 0; j < 4; ++j) {
                q00[j] = static_cast<std::int32_t>(p[o00[j]]);
                q10[j] = static_cast<std::int32_t>(p[o10[j]]);
                q01[j] = static_cast<std::int32_t>(p[o01[j]]);
                q11[j] = static_cast<std::int32_t>(p[o11[j]]);
            }
        } else {
            for (int j = 0; j < 4; ++j) {
                const std::uint32_t* p = lv[j]->texels.data();
                const int sh = lv[j]->shift_w;
                const std::uint32_t* r0 = p + (static_cast<std::size_t>(ja[j]) << sh);
                const std::uint32_t* r1 = p + (static_cast<std::size_t>(jb[j]) << sh);
                q00[j] = static_cast<std::int32_t>(r0[ia[j]]);
                q10[j] = static_cast<std::int32_t>(r0[ib[j]]);
                q01[j] = static_cast<std::int32_t>(r1[ia[j]]);
                q11[j] = static_cast<std::int32_t>(r1[ib[j]]);
            }
        }
        const I4 t00{q00[0], q00[1], q00[2], q00[3]}, t10{q10[0], q10[1], q10[2], q10[3]};
        const I4 t01{q01[0], q01[1], q01[2], q01[3]}, t11{q11[0], q11[1], q11[2], q11[3]};
        auto channel = [&](int shift) {
            const F4 c00 = to_float((t00 >> shift) & 0xff), c10 = to_float((t10 >> shift) & 0xff);
            const F4 c01 = to_float((t01 >> shift) & 0xff), c11 = to_float((t11 >> shift) & 0xff);
            const F4 u0 = c00 + a * (c10 - c00), u1 = c01 + a * (c11 - c01);
            return (u0 + b * (u1 - u0)) * (1.0f / 255.0f);
        };
        return V3{channel(0), channel(8), channel(16)};
    }
    std::vector<Level> levels_;
};

// The albedo of lab6::FastBlinnPhongShader from a trilinear RGBA8 texture per
// draw: albedo = factor.rgb × trilinear(uv) (no texture: factor.rgb).
struct FastTexturedDraw {
    std::span<const glm::vec2> uvs;          // per vertex of the draw
    const Rgba8MipChain* texture = nullptr;  // nullptr: the factor alone
    glm::vec4 factor{1.0f};
};

struct TrilinearAlbedo {
    static constexpr bool enabled = true;
    std::span<const FastTexturedDraw> draws;

    struct Triangle {
        const FastTexturedDraw* draw = nullptr;
        lab4::Plane U, V, D;
    };

    Triangle setup(const lab4::FragmentIn& f, const lab4::AttributePlanes& ap, const lab4::Plane& inv_w) const {
        Triangle t;
        t.draw = &draws[f.draw];
        t.D = inv_w;
        if (!t.draw->texture) return t;
        const std::size_t base = 3 * static_cast<std::size_t>(f.primitive);
        const std::span<const std::uint32_t> idx = f.call->indices;
        const glm::vec2 a = t.draw->uvs[idx[base]], b = t.draw->uvs[idx[base + 1]], c = t.draw->uvs[idx[base + 2]];
        t.U = ap.plane(a.x, b.x, c.x);
        t.V = ap.plane(a.y, b.y, c.y);
        return t;
    }

    void lookup(const Triangle& t, lab6::lanes::F4 fx, lab6::lanes::F4 fy, lab6::lanes::F4 D, lab6::lanes::F4 inv_D, lab6::lanes::V3& rgb) const {
        using namespace lab6::lanes;
        const glm::vec4 k = t.draw->factor;
        if (!t.draw->texture) {
            rgb = V3{splat(k.x), splat(k.y), splat(k.z)};
            return;
        }
        (void)D;
        const Rgba8MipChain& tex = *t.draw->texture;
        const F4 Nu = t.U.v + t.U.a * fx + t.U.b * fy, Nv = t.V.v + t.V.a * fx + t.V.b * fy;
        const F4 u = Nu * inv_D, v = Nv * inv_D;
        const F4 dudx = (t.U.a - u * t.D.a) * inv_D, dvdx = (t.V.a - v * t.D.a) * inv_D;
        const F4 dudy = (t.U.b - u * t.D.b) * inv_D, dvdy = (t.V.b - v * t.D.b) * inv_D;
        const float W = static_cast<float>(tex.level(0).width), H = static_cast<float>(tex.level(0).height);
        const F4 x = (dudx * W) * (dudx * W) + (dvdx * H) * (dvdx * H);
        const F4 y = (dudy * W) * (dudy * W) + (dvdy * H) * (dvdy * H);
        const F4 r2 = vmax(x, y);
        // Non-finite → top level (kLodMax); zero → level 0 (kLodMin clamps there).
        const auto finite = (x < 3e38f) & (y < 3e38f);
        const F4 lam = 0.5f * fast_log2(vmin(vmax(r2, splat(1e-30f)), splat(1e30f)));
        V3 c;
        tex.trilinear4(u, v, finite ? lam : splat(static_cast<float>(kLodMax)), c);
        rgb = V3{c.x * k.x, c.y * k.y, c.z * k.z};
    }
};

}  // namespace rasterlab::lab7

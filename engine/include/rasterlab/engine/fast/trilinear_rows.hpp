#pragma once
// The fast path of Lab 7's trilinear lookup (renderer glue, not a student
// task): the lesson's reference is sample_trilinear + mip_level (mipmap.hpp)
// on a float MipChain; this is the same filter on an RGBA8 chain (what a GPU
// texture holds: 4 bytes a texel, unorm code/255), repeat wrap, power-of-two
// sides, for Lab 6's BlinnPhongRows as its albedo (blinn_phong_rows.hpp).
// The lane code (trilinear_lanes.inc) is compiled for 4 lanes (SSE2) and
// 8 (AVX2, texels fetched with gathers); the same bits either way.
//
//   λ    = log2 ρ, ρ = max(|(du/dx·W, dv/dx·H)|, |(du/dy·W, dv/dy·H)|) (Lab7.T7b,
//          OpenGL's isotropic rule), with the EXACT derivatives of the
//          perspective-correct uv at the pixel (as TextureShader's uv_at does:
//          uv = N/D with N, D affine, d(uv)/dx = (∂N/∂x − uv·∂D/∂x)/D), in float,
//          log2 by a short series (|error| < 1e-6);
//   d    = clamp(λ, 0, top), d0 = ⌊d⌋, f = d − d0 (Lab7.T9), bilinear in levels
//          d0 and d0 + 1 (texel centres at half-integers, s = u·W − ½, repeat), lerp.
//
// Agreement with the reference (tests/engine/trilinear_rows.cpp): on a chain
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
#include "rasterlab/engine/fast/lanes.hpp"
#include "07_textures/mipmap.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::engine::fast {

// The lesson's types and bounds these kernels evaluate (Lab 7's contract).
using lab7::kLodMax;
using lab7::kLodMin;
using lab7::MipChain;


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
    void trilinear4(fast::lanes::F4 u, fast::lanes::F4 v, fast::lanes::F4 lambda, fast::lanes::V3& out) const;
    // One lookup (the same code, lane 0), RGB.
    glm::vec3 trilinear(float u, float v, float lambda) const {
        using namespace fast::lanes;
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
        return 0.5f * fast::lanes::fast_log2(fast::lanes::splat(r2))[0];
    }

private:
    static void check(int w, int h, int channels) {
        if (w < 1 || h < 1 || channels != 4 || !std::has_single_bit(static_cast<unsigned>(w)) ||
            !std::has_single_bit(static_cast<unsigned>(h)))
            throw InputError("Rgba8MipChain", "needs a 4-channel texture with power-of-two sides, got " +
                                                  std::to_string(w) + "x" + std::to_string(h) + "x" +
                                                  std::to_string(channels));
    }
    std::vector<Level> levels_;
};

// The albedo of engine::fast::BlinnPhongRows from a trilinear RGBA8 texture per
// draw: albedo = factor.rgb × trilinear(uv) (no texture: factor.rgb).
struct Rgba8TexturedDraw {
    std::span<const glm::vec2> uvs;          // per vertex of the draw
    const Rgba8MipChain* texture = nullptr;  // nullptr: the factor alone
    glm::vec4 factor{1.0f};
};

namespace fast_detail {
namespace w4 {
using namespace fast::lanes;
#define RASTERLAB_LANES 4
#include "rasterlab/engine/fast/trilinear_lanes.inc"
#undef RASTERLAB_LANES
}  // namespace w4
#if RASTERLAB_HAVE_AVX2_LANES
#pragma GCC push_options
#pragma GCC target("avx2")
namespace w8 {
using namespace fast::lanes8;
#define RASTERLAB_LANES 8
#include "rasterlab/engine/fast/trilinear_lanes.inc"
#undef RASTERLAB_LANES
}  // namespace w8
#pragma GCC pop_options
#endif
}  // namespace fast_detail

inline void Rgba8MipChain::trilinear4(fast::lanes::F4 u, fast::lanes::F4 v, fast::lanes::F4 lambda,
                                      fast::lanes::V3& out) const {
    fast_detail::w4::trilinear(*this, u, v, lambda, out);
}

struct TrilinearAlbedo {
    static constexpr bool enabled = true;
    std::span<const Rgba8TexturedDraw> draws;

    struct Triangle {
        const Rgba8TexturedDraw* draw = nullptr;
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

    void lookup(const Triangle& t, fast::lanes::F4 fx, fast::lanes::F4 fy, fast::lanes::F4 D, fast::lanes::F4 inv_D,
                fast::lanes::V3& rgb) const {
        (void)D;
        fast_detail::w4::albedo_lookup(*t.draw, t.U, t.V, t.D, fx, fy, inv_D, rgb);
    }
#if RASTERLAB_HAVE_AVX2_LANES
    // The same at 8 lanes (AVX2; BlinnPhongRows calls it only where lanes8::available()).
    static constexpr bool wide = true;
    __attribute__((target("avx2"))) void lookup8(const Triangle& t, fast::lanes8::F8 fx, fast::lanes8::F8 fy,
                                                 fast::lanes8::F8 D, fast::lanes8::F8 inv_D,
                                                 fast::lanes8::V3& rgb) const {
        (void)D;
        fast_detail::w8::albedo_lookup(*t.draw, t.U, t.V, t.D, fx, fy, inv_D, rgb);
    }
#endif
};

}  // namespace rasterlab::engine::fast

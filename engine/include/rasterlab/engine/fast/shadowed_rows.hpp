#pragma once
// The fast path of Lab 8's pass 2B (renderer glue, not a student task): a ROW
// shader of Lab 4's SampleRenderer (sample_draw.hpp) that adds ONE light's
// shadow to any row shader — e.g. engine::fast::BlinnPhongRows<engine::fast::TrilinearAlbedo>,
// the benchmark's variant (d).
//
//   ShadowedRows<Inner>(lit, unlit, draws, shadow)
//     lit    = Inner shading with every light;
//     unlit  = the same Inner without the shadowed light (for the benchmark: no
//              lights at all, i.e. emissive + ambient);
//     shadow = the light's LightShadow: ONE map (directional, spot, or a point
//              light with one camera, as the benchmark's), constant bias
//              (slope 0), PCF 1..7.
// Per (triangle, tile): begin_triangle of `lit` (of `unlit` only once a pixel
// of the triangle in the tile is shadowed), and four planes of the
// LIGHT's clip coordinates C = clip·P divided by the eye's w (C is linear in
// the world position, so C/w is affine on the screen); per pixel the light's
// NDC is (C/w)/(C_w/w): the eye's 1/w cancels and no division by it is needed
// — the benchmark's "interpolated clip-space vector, divided per fragment".
// Then T4's sc, the outside rule, the T6 single tap (or T7's k×k mean) in
// float, and the row's bits are split: visibility 1 → lit, 0 → unlit, in
// between → both, mixed as unlit + v·(lit − unlit). shade_rows classifies all
// rows of the (triangle, tile) first and then hands the lit pixels of every row
// to lit.shade_rows in one call and the shadowed ones to unlit.shade_rows (the
// inner shader packs them into its lanes).
//
// Agreement with the reference (ShadowedBlinnPhongShader, shadow_shader.hpp):
// with v ∈ {0, 1} each pixel is the inner shader's own value with or without
// the light, and the inner shaders are within their stated bound of Lab 6's
// reference; where v differs, it is a pixel whose sc lies within float
// rounding of a texel edge or of the biased depth (the reference computes sc
// in double). For 0 < v < 1 (PCF) the mix is of DISPLAYED values: equal to
// the reference's clamp(base + v·direct) wherever the lit value does not clip
// at 1, darker where it does. Measured (lab8.shading.fast_rows_match_reference,
// 160×120, a clipping point light): single tap 1 pixel of 19,200 off by more
// than 1e-3; PCF 3: 56 darker, none brighter.
// Not covered (the constructor throws InputError "ShadowedRows"): cube maps,
// a slope-scaled bias (it needs n·l per pixel: use ShadowedBlinnPhongShader).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "04_antialiasing/sample_draw.hpp"
#include "06_shading/shade_draw.hpp"
#include "08_shadows/shadow_shader.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::engine::fast {

// The lesson's types and functions this wrapper evaluates (Lab 8's contract).
using lab8::depth_bias;
using lab8::LightShadow;
using lab8::ShadowMap;


template <class Inner>
class ShadowedRows {
public:
    static constexpr bool uses_vertices = true;
    static constexpr bool row_shader = true;

    ShadowedRows(const Inner& lit, const Inner& unlit, const std::vector<lab6::LitDraw>& draws, const LightShadow& shadow)
        : lit_(&lit), unlit_(&unlit), draws_(&draws), shadow_(&shadow) {
        if (shadow.maps.size() != 1) throw InputError("ShadowedRows", "one shadow map per light (cube maps: use ShadowedBlinnPhongShader)");
        if (shadow.bias.slope != 0.0f) throw InputError("ShadowedRows", "a slope-scaled bias needs n·l: use ShadowedBlinnPhongShader");
        if (shadow.pcf != 1 && shadow.pcf != 3 && shadow.pcf != 5 && shadow.pcf != 7)
            throw InputError("ShadowedRows", "pcf must be 1, 3, 5 or 7");
        bias_ = depth_bias(shadow.bias, 1.0);  // slope 0: the constant (validated)
        const ShadowMap& m = shadow.maps[0];
        if (m.width < 1 || m.height < 1 || m.depth.size() != static_cast<std::size_t>(m.width) * m.height)
            throw InputError("ShadowedRows", "the shadow map is empty (run pass 1 first)");
        clip_ = m.camera.clip;
    }

    struct RowTriangle {
        typename Inner::RowTriangle lit{};
        mutable typename Inner::RowTriangle unlit{};  // set up on the first shadowed pixel of the (triangle, tile)
        mutable bool unlit_ready = false;
        lab4::FragmentIn f;  // what begin_triangle got (for the lazy set-up)
        int x0 = 0, y0 = 0;
        bool shaded = false;       // a lit draw (the shadow applies)
        lab4::Plane C[4];          // planes of (clip·P)/w_eye, x y z w
    };

    RowTriangle begin_triangle(const lab4::FragmentIn& f) const {
        RowTriangle t;
        t.lit = lit_->begin_triangle(f);
        t.x0 = f.x;
        t.y0 = f.y;
        const lab6::LitDraw& d = (*draws_)[f.draw];
        if (!d.lit) return t;
        t.shaded = true;
        t.f = f;
        const lab4::AttributePlanes ap(*f.vertices, f.position);
        const std::size_t base = 3 * static_cast<std::size_t>(f.primitive);
        glm::dvec4 c[3];
        for (int k = 0; k < 3; ++k)
            c[k] = clip_ * glm::dvec4(glm::dvec3(d.vertices[d.indices[base + static_cast<std::size_t>(k)]].world), 1.0);
        for (int a = 0; a < 4; ++a)
            t.C[a] = ap.plane(static_cast<float>(c[0][a]), static_cast<float>(c[1][a]), static_cast<float>(c[2][a]));
        return t;
    }

    void shade_row(const RowTriangle& t, int x0, int y, std::uint64_t bits, float* out) const {
        if (!t.shaded) {
            lit_->shade_row(t.lit, x0, y, bits, out);
            return;
        }
        std::uint64_t lit = 0, dark = 0;
        classify_row(t, x0, y, bits, out, lit, dark);
        if (lit) lit_->shade_row(t.lit, x0, y, lit, out);
        if (dark) unlit_->shade_row(t.unlit, x0, y, dark, out);
    }

    // All rows of a (triangle, tile) (lab4::SampleRenderer's packed row
    // shaders): the rows classified first, then the lit pixels of all rows
    // shaded in one packed call, and the dark ones in another.
    void shade_rows(const RowTriangle& t, int x0, int y0, const std::uint64_t* rows, int h, float* out,
                    std::ptrdiff_t stride) const {
        if (!t.shaded) {
            lab4::shade_rows(*lit_, t.lit, x0, y0, rows, h, out, stride);
            return;
        }
        // Rows 0 … h−1 are set below and only those are read (zeroing all 64 per
        // (triangle, tile) would cost more than the classification of a small triangle).
        std::uint64_t lit[kTileSize], dark[kTileSize];
        bool any_dark = false;
        for (int j = 0; j < h; ++j) {
            lit[j] = dark[j] = 0;
            if (rows[j]) classify_row(t, x0, y0 + j, rows[j], out + j * stride, lit[j], dark[j]);
            any_dark = any_dark || dark[j];
        }
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC at -O1 cannot see that only rows < h are read
        lab4::shade_rows(*lit_, t.lit, x0, y0, lit, h, out, stride);
        if (any_dark) lab4::shade_rows(*unlit_, t.unlit, x0, y0, dark, h, out, stride);
#pragma GCC diagnostic pop
    }

    glm::vec4 shade(const lab4::FragmentIn& f) const { return lab4::shade_one_by_row(*this, f); }

private:
    // The visibility of the set bits of one row: fully lit pixels → `lit`, fully
    // shadowed → `dark` (both shaded later by the caller), partly lit (PCF)
    // shaded and mixed here into out + 4k. Sets up t.unlit on the first pixel
    // that needs it.
    void classify_row(const RowTriangle& t, int x0, int y, std::uint64_t bits, float* out, std::uint64_t& lit,
                      std::uint64_t& dark) const {
        const ShadowMap& m = shadow_->maps[0];
        const float fy = static_cast<float>(y - t.y0);
        const float cx0 = t.C[0].v + t.C[0].b * fy, cy0 = t.C[1].v + t.C[1].b * fy, cz0 = t.C[2].v + t.C[2].b * fy,
                    cw0 = t.C[3].v + t.C[3].b * fy;
        const float W = static_cast<float>(m.width), H = static_cast<float>(m.height);
        const int r = (shadow_->pcf - 1) / 2;
        const float inv_taps = 1.0f / static_cast<float>(shadow_->pcf * shadow_->pcf);
        std::uint64_t part = 0;
        alignas(16) float vis[64];
        // Four pixels at a time (GCC vector extensions; the same operations per lane in
        // the same order as one pixel at a time, so the same bits), then the texel
        // fetches and compares per covered pixel inside the map.
        using v4f = float __attribute__((vector_size(16)));
        using v4i = std::int32_t __attribute__((vector_size(16)));
        const v4f ramp{0.0f, 1.0f, 2.0f, 3.0f};
        const int first = std::countr_zero(bits), last = 63 - std::countl_zero(bits);
        for (int k = first; k <= last; k += 4) {
            const unsigned m4 = static_cast<unsigned>(bits >> k) & 0xfu;
            if (!m4) continue;
            const v4f fx = static_cast<float>(x0 + k - t.x0) + ramp;
            const v4f cw = cw0 + t.C[3].a * fx;
            const v4f inv = 1.0f / cw;
            const v4f sx = (cx0 + t.C[0].a * fx) * inv * 0.5f + 0.5f, sy = (cy0 + t.C[1].a * fx) * inv * 0.5f + 0.5f,
                      sz = (1.0f - (cz0 + t.C[2].a * fx) * inv) * 0.5f;
            const v4i in = (cw > 0.0f) & (sx >= 0.0f) & (sx <= 1.0f) & (sy >= 0.0f) & (sy <= 1.0f) & (sz >= 0.0f) &
                           (sz <= 1.0f);
            const v4f zx = sx * W, zy = sy * H, z = sz - bias_;
            for (int q = 0; q < 4; ++q) {
                if (!((m4 >> q) & 1u)) continue;
                const int kk = k + q;
                const std::uint64_t bit = std::uint64_t{1} << kk;
                float v = 1.0f;
                if (in[q]) {
                    const int i = std::min(m.width - 1, static_cast<int>(zx[q])), j = std::min(m.height - 1, static_cast<int>(zy[q]));
                    if (r == 0) {
                        v = z[q] > m.at(i, j) ? 0.0f : 1.0f;
                    } else {
                        int n = 0;
                        for (int bj = -r; bj <= r; ++bj) {
                            const int jj = std::clamp(j + bj, 0, m.height - 1);
                            for (int ai = -r; ai <= r; ++ai) n += z[q] > m.at(std::clamp(i + ai, 0, m.width - 1), jj) ? 0 : 1;
                        }
                        v = static_cast<float>(n) * inv_taps;
                    }
                }
                vis[kk] = v;
                if (v == 1.0f) lit |= bit;
                else if (v == 0.0f) dark |= bit;
                else part |= bit;
            }
        }
        if ((dark | part) && !t.unlit_ready) {
            t.unlit = unlit_->begin_triangle(t.f);
            t.unlit_ready = true;
        }
        if (part) {
            alignas(16) float a[4 * 64], u[4 * 64];
            lit_->shade_row(t.lit, x0, y, part, a);
            unlit_->shade_row(t.unlit, x0, y, part, u);
            for (std::uint64_t b = part; b; b &= b - 1) {
                const int k = std::countr_zero(b);
                for (int c = 0; c < 4; ++c) out[4 * k + c] = u[4 * k + c] + vis[k] * (a[4 * k + c] - u[4 * k + c]);
            }
        }
    }

    const Inner* lit_;
    const Inner* unlit_;
    const std::vector<lab6::LitDraw>* draws_;
    const LightShadow* shadow_;
    glm::dmat4 clip_{1.0};
    float bias_ = 0.0f;
};

}  // namespace rasterlab::engine::fast

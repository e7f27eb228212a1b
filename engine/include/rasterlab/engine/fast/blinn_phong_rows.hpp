#pragma once
// The fast path of Lab 6's Phong-frequency Blinn-Phong (renderer glue, not a
// student task): the same model as fragment_shader + blinn_phong +
// to_display (shading.hpp, the lesson's reference), evaluated by a ROW shader
// of lab4::SampleRenderer (sample_draw.hpp) eight pixels at a time with AVX2
// (where the CPU has it) or four with SSE2 (lanes.hpp; the kernel is
// blinn_phong_row.inc, compiled at both widths; the same bits either way,
// tests/engine/blinn_phong_widths.cpp):
//
//   per (triangle, tile)  begin_triangle: lab4::AttributePlanes — the planes of
//                         1/w, P/w and N/w over the screen (attr/w and 1/w are
//                         affine in screen space), in float about the tile origin;
//   per 8 (or 4) pixels   the covered pixels of all rows of the (triangle, tile)
//                         packed into the lanes (shade_rows; shade_row takes one
//                         row); each plane evaluated per lane at its pixel;
//                         P = (P/w)/(1/w); n = normalize(N/w) (the division by
//                         1/w does not change a direction); v, l, h normalized
//                         with one 1/sqrt each; one light at a time inlined
//                         (point or directional); max(0, n·h)^p by squaring when
//                         p is an integer (std::pow per lane otherwise); the
//                         tone map; the lanes transposed to RGBA pixels and
//                         stored for the covered pixels only.
//
// What the reference does differently, and the bound the tests state
// (tests/engine/blinn_phong_rows.cpp): the reference interpolates in double
// barycentrics and normalizes with safe_normalize; here planes are float
// relative to the tile origin, 1/x and 1/sqrt(x) are SSE estimates + one Newton
// step. Agreement: within 2e-5 absolute per channel of the displayed value
// (measured: 1.4e-6), on a UV sphere through the renderer and on random
// triangles, lights and materials.
//
// Covered: lit draws with frequency phong and point or directional lights
// (with or without range); unlit draws. Not covered (supports() says false,
// the constructor throws InputError): spot lights, flat or Gouraud draws —
// use BlinnPhongShader<F> for those (flat and Gouraud are cheap there anyway).
//
// Albedo: an optional per-fragment factor of k_d (the texture of Lab 7,
// trilinear_rows.hpp). NoAlbedo = 1. An Albedo with `enabled = true` provides
//     using Triangle = ...;
//     Triangle setup(const lab4::FragmentIn& f, const lab4::AttributePlanes& ap, const lab4::Plane& inv_w) const;
//     void lookup(const Triangle& t, lanes::F4 fx, lanes::F4 fy, lanes::F4 D, lanes::F4 inv_D, lanes::V3& rgb) const;
// (fx, fy: the 4 pixels' offsets from the triangle's origin; D = 1/w there.)
// and, for the 8-lane path, `static constexpr bool wide = true` and the same
// lookup8 with lanes8 types, declared __attribute__((target("avx2"))) (see
// engine::fast::TrilinearAlbedo); without them the shader runs 4 lanes.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "04_antialiasing/sample_draw.hpp"
#include "rasterlab/engine/fast/lanes.hpp"
#include "06_shading/shade_draw.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::engine::fast {

// The lesson's types these kernels evaluate (Lab 6's contract).
using lab6::Color;
using lab6::kMinLightDistance;
using lab6::LitDraw;
using lab6::PunctualLight;
using lab6::ShadingFrequency;
using lab6::ToneMap;
using lab6::Uniforms;
using lab6::VertexOut;
using lab6::BlinnPhongMaterial;
using lab6::Vec3;


namespace fast_detail {
struct Light1 {
    bool directional = false;
    Vec3 position{0.0f}, l{0.0f};
    Color E{0.0f};
    float range = kUnset;
};
struct Draw {
    bool lit = true;
    glm::vec4 unlit{1.0f};
    const LitDraw* src = nullptr;
    Color base{0.0f}, k_d{0.0f}, k_s{0.0f};
    float p = 1.0f;
    bool p_int = true, double_sided = false;
    Vec3 eye{0.0f};
    std::vector<Light1> lights;
};
namespace w4 {
using namespace lanes;
#define RASTERLAB_LANES 4
#include "rasterlab/engine/fast/blinn_phong_row.inc"
#undef RASTERLAB_LANES
}  // namespace w4
}  // namespace fast_detail
#if RASTERLAB_HAVE_AVX2_LANES
#pragma GCC push_options
#pragma GCC target("avx2")
namespace fast_detail::w8 {
using namespace lanes8;
#define RASTERLAB_LANES 8
#include "rasterlab/engine/fast/blinn_phong_row.inc"
#undef RASTERLAB_LANES
}  // namespace fast_detail::w8
#pragma GCC pop_options
#endif

struct NoAlbedo {
    static constexpr bool enabled = false;
    static constexpr bool wide = true;  // nothing to look up at 8 lanes either
    struct Triangle {};
};

template <class Albedo = NoAlbedo>
class BlinnPhongRows {
public:
    static constexpr bool uses_vertices = true;
    static constexpr bool row_shader = true;

    // Whether every draw is one this shader evaluates (see the file comment).
    static bool supports(const std::vector<LitDraw>& draws, std::string* why = nullptr) {
        for (std::size_t k = 0; k < draws.size(); ++k) {
            const LitDraw& d = draws[k];
            if (!d.lit) continue;
            if (d.uniforms.frequency != ShadingFrequency::phong) {
                if (why) *why = "draw " + std::to_string(k) + " is not Phong-frequency";
                return false;
            }
            for (const PunctualLight& l : d.uniforms.lights)
                if (l.type == Light::Type::spot) {
                    if (why) *why = "draw " + std::to_string(k) + " has a spot light";
                    return false;
                }
        }
        return true;
    }

    BlinnPhongRows() = default;
    explicit BlinnPhongRows(const std::vector<LitDraw>& draws, ToneMap tone = ToneMap::clamp, Albedo albedo = {})
        : tone_(tone), albedo_(std::move(albedo)), source_(&draws) {
        std::string why;
        if (!supports(draws, &why)) throw InputError("BlinnPhongRows", why + " (use BlinnPhongShader)");
        draws_.reserve(draws.size());
        for (const LitDraw& d : draws) {
            Draw f;
            f.lit = d.lit;
            f.unlit = d.unlit_color;
            f.src = &d;
            const Uniforms& u = d.uniforms;
            const BlinnPhongMaterial& m = u.material;
            f.base = m.emissive + m.k_a * u.ambient;
            f.k_d = m.k_d;
            f.k_s = m.k_s;
            f.p = m.p;
            f.p_int = m.p >= 0.0f && m.p <= 65536.0f && m.p == std::floor(m.p);
            f.eye = u.eye;
            f.double_sided = u.double_sided;
            for (const PunctualLight& l : u.lights) {
                Light1 o;
                o.directional = l.type == Light::Type::directional;
                o.position = l.position;
                o.l = -l.direction;
                o.E = l.color * l.intensity;
                o.range = l.range;
                f.lights.push_back(o);
            }
            draws_.push_back(std::move(f));
        }
    }
    const Albedo& albedo() const noexcept { return albedo_; }

    struct RowTriangle {
        const void* draw = nullptr;  // const Draw*
        int x0 = 0, y0 = 0;          // origin pixel
        lab4::Plane D, P[3], N[3];
        float flip = 1.0f;           // −1: the normal is reversed (double-sided back face)
        typename Albedo::Triangle tex{};
    };

    RowTriangle begin_triangle(const lab4::FragmentIn& f) const {
        RowTriangle t;
        const Draw& d = draws_[f.draw];
        t.draw = &d;
        t.x0 = f.x;
        t.y0 = f.y;
        if (!d.lit) return t;
        const lab4::AttributePlanes ap(*f.vertices, f.position);
        const std::size_t base = 3 * static_cast<std::size_t>(f.primitive);
        const VertexOut* v[3];
        for (int k = 0; k < 3; ++k) v[k] = &d.src->vertices[d.src->indices[base + static_cast<std::size_t>(k)]];
        t.D = ap.inv_w();
        for (int c = 0; c < 3; ++c) {
            t.P[c] = ap.plane(v[0]->world[c], v[1]->world[c], v[2]->world[c]);
            t.N[c] = ap.plane(v[0]->normal[c], v[1]->normal[c], v[2]->normal[c]);
        }
        if (d.double_sided && !ap.front_facing()) t.flip = -1.0f;
        if constexpr (Albedo::enabled) t.tex = albedo_.setup(f, ap, t.D);
        return t;
    }

    // Shades the set bits of one tile row (see lab4::SampleRenderer's row shaders):
    // 8 lanes (AVX2) when use_avx2(), else 4 (SSE2); the same bits either way.
    void shade_row(const RowTriangle& t, int x0, int y, std::uint64_t bits, float* out) const {
        const Draw& d = *static_cast<const Draw*>(t.draw);
        if (!d.lit) {
            for (std::uint64_t b = bits; b; b &= b - 1) std::memcpy(out + 4 * std::countr_zero(b), &d.unlit, 16);
            return;
        }
#if RASTERLAB_HAVE_AVX2_LANES
        if constexpr (kWide) {
            if (avx2_) {
                fast_detail::w8::blinn_phong_row(d, t, tone_, albedo_, x0, y, bits, out);
                return;
            }
        }
#endif
        fast_detail::w4::blinn_phong_row(d, t, tone_, albedo_, x0, y, bits, out);
    }

    // The set bits of rows[0 … h−1] (row j = pixel row y0 + j), pixel (x0 + k, y0 + j)
    // written to out + j·stride + 4k (lab4::SampleRenderer's packed row shaders):
    // the covered pixels of all rows packed into the lanes, so a small
    // triangle costs one pass per 8 (or 4) pixels, not one per row; the same
    // bits as shade_row, pixel by pixel (tests/engine/blinn_phong_rows.cpp).
    void shade_rows(const RowTriangle& t, int x0, int y0, const std::uint64_t* rows, int h, float* out,
                    std::ptrdiff_t stride) const {
        const Draw& d = *static_cast<const Draw*>(t.draw);
        if (!d.lit) {
            for (int j = 0; j < h; ++j) shade_row(t, x0, y0 + j, rows[j], out + j * stride);
            return;
        }
#if RASTERLAB_HAVE_AVX2_LANES
        if constexpr (kWide) {
            if (avx2_) {
                fast_detail::w8::blinn_phong_rows(d, t, tone_, albedo_, x0, y0, rows, h, out, stride);
                return;
            }
        }
#endif
        fast_detail::w4::blinn_phong_rows(d, t, tone_, albedo_, x0, y0, rows, h, out, stride);
    }
    // Whether shade_row runs 8 lanes (AVX2). On by default where
    // lanes8::available() and the Albedo has an 8-lane lookup (`wide`);
    // use_avx2(false) forces the 4-lane SSE2 path (tests compare the two).
    bool use_avx2() const noexcept { return avx2_; }
    void use_avx2(bool on) noexcept { avx2_ = on && kWide && lanes8::available(); }

    // One fragment (the renderer calls it for per-sample shading with MSAA).
    glm::vec4 shade(const lab4::FragmentIn& f) const { return lab4::shade_one_by_row(*this, f); }

private:
    using Light1 = fast_detail::Light1;
    using Draw = fast_detail::Draw;
    static constexpr bool kWide = [] {
        if constexpr (requires { Albedo::wide; }) return Albedo::wide;
        else return false;
    }();

    ToneMap tone_ = ToneMap::clamp;
    Albedo albedo_{};
    const std::vector<LitDraw>* source_ = nullptr;
    std::vector<Draw> draws_;
    bool avx2_ = kWide && lanes8::available();
};

}  // namespace rasterlab::engine::fast

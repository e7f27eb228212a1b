#pragma once
// The fast path of Lab 6's Phong-frequency Blinn-Phong (renderer glue, not a
// student task): the same model as fragment_shader + blinn_phong +
// to_display (shading.hpp, the lesson's reference), evaluated by a ROW shader
// of lab4::SampleRenderer (sample_draw.hpp) four pixels at a time:
//
//   per (triangle, tile)  begin_triangle: lab4::AttributePlanes — the planes of
//                         1/w, P/w and N/w over the screen (attr/w and 1/w are
//                         affine in screen space), in float about the tile origin;
//   per tile row          each plane's value at the row start;
//   per 4 pixels          P = (P/w)/(1/w); n = normalize(N/w) (the division by
//                         1/w does not change a direction); v, l, h normalized
//                         with one 1/sqrt each; one light at a time inlined
//                         (point or directional); max(0, n·h)^p by squaring when
//                         p is an integer (std::pow per lane otherwise); the
//                         tone map; RGBA stored for the covered pixels only.
//
// What the reference does differently, and the bound the tests state
// (tests/lab06/fast_blinn_phong.cpp): the reference interpolates in double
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
// fast_trilinear.hpp). NoAlbedo = 1. An Albedo with `enabled = true` provides
//     using Triangle = ...;
//     Triangle setup(const lab4::FragmentIn& f, const lab4::AttributePlanes& ap, const lab4::Plane& inv_w) const;
//     void lookup(const Triangle& t, lanes::F4 fx, lanes::F4 fy, lanes::F4 D, lanes::F4 inv_D, lanes::V3& rgb) const;
// (fx, fy: the 4 pixels' offsets from the triangle's origin; D = 1/w there.)
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "04_antialiasing/sample_draw.hpp"
#include "06_shading/fast_lanes.hpp"
#include "06_shading/shade_draw.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab6 {

struct NoAlbedo {
    static constexpr bool enabled = false;
    struct Triangle {};
};

template <class Albedo = NoAlbedo>
class FastBlinnPhongShader {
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

    FastBlinnPhongShader() = default;
    explicit FastBlinnPhongShader(const std::vector<LitDraw>& draws, ToneMap tone = ToneMap::clamp, Albedo albedo = {})
        : tone_(tone), albedo_(std::move(albedo)), source_(&draws) {
        std::string why;
        if (!supports(draws, &why)) throw InputError("FastBlinnPhongShader", why + " (use BlinnPhongShader)");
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

    // Shades the set bits of one tile row (see lab4::SampleRenderer's row shaders).
    void shade_row(const RowTriangle& t, int x0, int y, std::uint64_t bits, float* out) const {
        using namespace lanes;
        const Draw& d = *static_cast<const Draw*>(t.draw);
        if (!d.lit) {
            for (std::uint64_t b = bits; b; b &= b - 1) std::memcpy(out + 4 * std::countr_zero(b), &d.unlit, 16);
            return;
        }
        const float fy = static_cast<float>(y - t.y0);
        auto row = [fy](const lab4::Plane& p) { return p.v + p.b * fy; };
        const float D0 = row(t.D), P0[3] = {row(t.P[0]), row(t.P[1]), row(t.P[2])},
                    N0[3] = {row(t.N[0]), row(t.N[1]), row(t.N[2])};
        const F4 ramp{0.0f, 1.0f, 2.0f, 3.0f};
        const int first = std::countr_zero(bits), last = 63 - std::countl_zero(bits);
        for (int k = first; k <= last; k += 4) {
            const unsigned m4 = static_cast<unsigned>(bits >> k) & 0xfu;
            if (!m4) continue;
            const F4 fx = splat(static_cast<float>(x0 + k - t.x0)) + ramp;
            const F4 D = D0 + t.D.a * fx;
            const F4 inv_D = vrcp(D);
            const V3 P{(P0[0] + t.P[0].a * fx) * inv_D, (P0[1] + t.P[1].a * fx) * inv_D,
                       (P0[2] + t.P[2].a * fx) * inv_D};
            const V3 n = normalize_or_zero(
                V3{N0[0] + t.N[0].a * fx, N0[1] + t.N[1].a * fx, N0[2] + t.N[2].a * fx} * splat(t.flip));
            V3 kd{splat(d.k_d.x), splat(d.k_d.y), splat(d.k_d.z)};
            if constexpr (Albedo::enabled) {
                V3 a;
                albedo_.lookup(t.tex, fx, splat(fy), D, inv_D, a);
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
                    const F4 r2 = dot(dl, dl);
                    const F4 rinv = vrsqrt(r2);
                    const auto has = r2 > 0.0f;
                    l = dl * (has ? rinv : splat(0.0f));
                    const F4 r = r2 * rinv;
                    // 1/max(r, kMinLightDistance)²
                    F4 att = has ? (r < kMinLightDistance ? splat(1.0f / (kMinLightDistance * kMinLightDistance))
                                                          : rinv * rinv)
                                 : splat(0.0f);
                    if (std::isfinite(li.range)) {
                        const F4 q = r * (1.0f / li.range), q2 = q * q;
                        att *= vmin(vmax(1.0f - q2 * q2, splat(0.0f)), splat(1.0f));
                    }
                    E = E * att;
                }
                const F4 diff = vmax(dot(n, l), splat(0.0f));
                const V3 h = normalize_or_zero(v + l, 1e-12f);
                const F4 c = dot(n, h);
                const F4 spec = d.p_int ? clamped_power_int(c, static_cast<unsigned>(d.p)) : clamped_power(c, d.p);
                L.x += E.x * (kd.x * diff + d.k_s.x * spec);
                L.y += E.y * (kd.y * diff + d.k_s.y * spec);
                L.z += E.z * (kd.z * diff + d.k_s.z * spec);
            }
            const F4 r = display(L.x), g = display(L.y), b = display(L.z);
            for (int j = 0; j < 4; ++j)
                if ((m4 >> j) & 1u) {
                    float* o = out + 4 * (k + j);
                    o[0] = r[j];
                    o[1] = g[j];
                    o[2] = b[j];
                    o[3] = 1.0f;
                }
        }
    }

    // One fragment (the renderer calls it for per-sample shading with MSAA).
    glm::vec4 shade(const lab4::FragmentIn& f) const {
        const RowTriangle t = begin_triangle(f);
        alignas(16) float px[4];
        shade_row(t, f.x, f.y, 1, px);
        return {px[0], px[1], px[2], px[3]};
    }

private:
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

    lanes::F4 display(lanes::F4 x) const {
        using namespace lanes;
        const F4 zero = splat(0.0f), one = splat(1.0f);
        if (tone_ == ToneMap::clamp) return vmin(vmax(x, zero), one);  // NaN → 0
        const F4 rh = x / (1.0f + x);
        return x > zero ? (x == __builtin_huge_valf() ? one : rh) : zero;
    }

    ToneMap tone_ = ToneMap::clamp;
    Albedo albedo_{};
    const std::vector<LitDraw>* source_ = nullptr;
    std::vector<Draw> draws_;
};

}  // namespace rasterlab::lab6

#pragma once
// Lab 8's pass 2B in the shaders (given; read it, do not edit it).
//
// Per light, a LightShadow holds the depth image(s) pass 1 drew for it and how
// to compare (bias, PCF size). light_visibility (your T3a–T7) gives that
// light's visibility v ∈ [0, 1] at a world point; shading multiplies only the
// light's DIRECT terms by it:
//   L = emissive + k_a·I_a + Σ_lights v_i · [k_d·E_i·max(0, n·l_i) + k_s·E_i·max(0, n·h_i)^p]
// — the ambient term stands for light that arrives from everywhere, so a shadow
// does not remove it ("fill in black shadows", 「Blinn-Phong › Ambient」).
//
//   shadowed_blinn_phong(s, eye, m, lights, I_a, shadows)   drop-in for lab6::blinn_phong
//   shadowed_fragment(in, u, shadows)                        drop-in for lab6::fragment_shader
//                                                            (phong and flat; Gouraud throws)
//   ShadowedBlinnPhongShader<F>                              lab6::BlinnPhongShader<F> with shadows
//                                                            (a Shader of Lab 4's SampleRenderer)
// Both evaluate lab6::blinn_phong once per light (one light at a time, minus
// the ambient + emissive part) only where a light is partly or fully shadowed;
// with every visibility 1 the result is lab6::blinn_phong's, bit for bit.
//
// Pass 1 for a scene's lights: light_cameras(light, box) gives the cameras
// (T1 for directional, T2 for spot, T3b × 6 for point), render_light_shadow
// draws one map per camera with ShadowPass (depth_pass.hpp).
#include <algorithm>
#include <cmath>
#include <span>
#include <utility>
#include <vector>

#include "06_shading/shade_draw.hpp"
#include "06_shading/shading.hpp"
#include "08_shadows/depth_pass.hpp"
#include "08_shadows/shadows.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab8 {

// The shadow of one light.
struct LightShadow {
    // 1 map: one camera for the light (directional, spot, or a point light given
    // one camera, as the benchmark's); 6 maps: a point light's cube, in
    // CubeFace order, chosen per point by cube_face(P − position).
    std::vector<ShadowMap> maps;
    glm::dvec3 position{0.0};  // the light's position (cube maps only)
    ShadowBias bias;
    int pcf = 1;  // 1 = the single-tap compare (T6); 3, 5, 7 = PCF k×k (T7)
};

// The bias for a k×k PCF kernel: its outer taps are r = (k − 1)/2 texels from
// the point, where the surface's depth differs by up to (r + ½) texels times
// the slope, not ½ texel: a bias sized for the single tap brings acne back
// with PCF (figure pcf_sizes). So the slope-scaled part and the clamp grow
// with r + 1; the constant part stays (it covers rounding, not the slope).
inline ShadowBias pcf_bias(ShadowBias b, int k) {
    const float f = static_cast<float>((std::max(k, 1) - 1) / 2 + 1);
    b.slope *= f;
    b.max = std::max(b.max * f, b.constant);
    return b;
}

// The slope-scaled part of the bias sized from the map itself (given; what
// rasterlab_render uses): the window depth of a surface at angle θ to the
// light changes by tan θ · (texel / 2) · d(depth)/dz across half a texel,
// and the single tap compares against the texel's centre. Orthographic:
// texel = (r − l)/R world units, d(depth)/dz = 1/(far − near), the same
// everywhere. Perspective (fovy, near n, far f): texel = 2z·tan(fovy/2)/R and
// d(depth)/dz = n·f/((f − n)·z²) at view depth z, so the product is largest at
// z = n: tan(fovy/2)·f/((f − n)·R). `safety` (2 by default) covers Lab 3's
// vertex snapping and the interpolation's rounding. The result keeps b's
// constant part and clamp, and replaces its slope.
inline ShadowBias texel_slope_bias(ShadowBias b, const LightCamera& cam, int resolution, double safety = 2.0) {
    const double R = static_cast<double>(std::max(resolution, 1));
    double half_texel = 0.0;
    if (cam.kind == LightProjection::orthographic) {
        const double side = std::max(cam.r - cam.l, cam.t - cam.b);
        half_texel = 0.5 * side / (R * (cam.far - cam.near));
    } else {
        half_texel = std::tan(0.5 * cam.fovy) * cam.far / ((cam.far - cam.near) * R);
    }
    if (std::isfinite(half_texel) && half_texel > 0.0) b.slope = static_cast<float>(safety * half_texel);
    return b;
}

// Visibility of world point P for this light (1 = lit). n_dot_l: cosine
// between the unit shading normal and the unit direction to the light (for the
// slope-scaled bias). A light without maps, a point on no cube face (P at the
// light) or outside the map's frustum is lit.
inline float light_visibility(const LightShadow& s, const glm::dvec3& P, double n_dot_l) {
    const ShadowMap* map = nullptr;
    if (s.maps.size() == 1) {
        map = &s.maps[0];
    } else if (s.maps.size() == 6) {
        const int face = cube_face(P - s.position);
        if (face < 0) return 1.0f;
        map = &s.maps[static_cast<std::size_t>(face)];
    } else {
        return 1.0f;
    }
    const ShadowCoord c = shadow_coord(map->camera.clip, P);
    if (!c.inside) return 1.0f;
    const float bias = depth_bias(s.bias, n_dot_l);
    return s.pcf == 1 ? shadow_test(*map, c, bias) : pcf(*map, c, bias, s.pcf);
}

// Which lights have shadows: per_light[i] belongs to Uniforms::lights[i] (the
// same list for every draw, as rasterlab_render builds it); nullptr, or i past
// the end, = no shadow for that light.
struct ShadowSet {
    std::vector<const LightShadow*> per_light;
    const LightShadow* of(std::size_t i) const { return i < per_light.size() ? per_light[i] : nullptr; }
};

// lab6::blinn_phong with each light's direct terms times its visibility.
inline lab6::Color shadowed_blinn_phong(const lab6::Surface& s, const lab6::Vec3& eye, const lab6::BlinnPhongMaterial& m,
                                        const std::vector<lab6::PunctualLight>& lights, const lab6::Color& I_a,
                                        const ShadowSet& shadows) {
    thread_local std::vector<float> vis;
    vis.assign(lights.size(), 1.0f);
    bool all_lit = true;
    const glm::dvec3 P(s.position);
    for (std::size_t i = 0; i < lights.size(); ++i) {
        const LightShadow* sh = shadows.of(i);
        if (!sh) continue;
        const lab6::LightSample ls = lab6::light_sample(lights[i], s.position);
        if (ls.E == lab6::Color(0.0f)) continue;  // no light arrives: nothing to shadow
        vis[i] = light_visibility(*sh, P, static_cast<double>(glm::dot(s.normal, ls.l)));
        all_lit = all_lit && vis[i] == 1.0f;
    }
    if (all_lit) return lab6::blinn_phong(s, eye, m, lights, I_a);
    thread_local std::vector<lab6::PunctualLight> none, one(1);
    const lab6::Color L0 = lab6::blinn_phong(s, eye, m, none, I_a);  // emissive + ambient
    lab6::Color L = L0;
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (vis[i] == 0.0f) continue;
        one[0] = lights[i];
        L += vis[i] * (lab6::blinn_phong(s, eye, m, one, I_a) - L0);
    }
    return L;
}

// The shading point and normal of a fragment, as lab6::fragment_shader builds
// them: flat → the triangle's centroid and face normal; phong → the
// interpolated world position and normal; then the side facing the eye
// (lab6::shading_normal). Gouraud has no per-fragment surface.
inline lab6::Surface fragment_surface(const lab6::FragmentIn& in, lab6::ShadingFrequency frequency, bool double_sided) {
    lab6::Surface s;
    if (frequency == lab6::ShadingFrequency::flat) {
        s.position = (in.v[0]->world + in.v[1]->world + in.v[2]->world) / 3.0f;
        s.normal = lab6::face_normal(in.v[0]->world, in.v[1]->world, in.v[2]->world);
    } else {
        s.position = in.bary.x * in.v[0]->world + in.bary.y * in.v[1]->world + in.bary.z * in.v[2]->world;
        s.normal = lab6::interpolate_normal(in.v[0]->normal, in.v[1]->normal, in.v[2]->normal, in.bary);
    }
    s.normal = lab6::shading_normal(s.normal, in.front_facing, double_sided);
    return s;
}

// lab6::fragment_shader with shadows, for the phong and flat frequencies
// (flat: the shading point is the centroid, as fragment_shader's). Gouraud
// mixes the lights at the vertices, before any shadow is known:
// InputError("shadows", …).
inline lab6::Color shadowed_fragment(const lab6::FragmentIn& in, const lab6::Uniforms& u, const ShadowSet& shadows) {
    if (u.frequency == lab6::ShadingFrequency::gouraud)
        throw InputError("shadows", "Gouraud shading sums the lights at the vertices: use phong (or flat) with shadows");
    return shadowed_blinn_phong(fragment_surface(in, u.frequency, u.double_sided), u.eye, u.material, u.lights, u.ambient,
                                shadows);
}

// lab6::BlinnPhongShader<F> (shade_draw.hpp) with shadows: a Shader of Lab 4's
// SampleRenderer. F = phong (flat is allowed; per-triangle constant shading is
// turned off because the shadow varies over the triangle).
template <lab6::ShadingFrequency F = lab6::ShadingFrequency::phong>
struct ShadowedBlinnPhongShader {
    static_assert(F != lab6::ShadingFrequency::gouraud, "shadows need per-fragment lighting");
    static constexpr bool uses_vertices = true;
    const std::vector<lab6::LitDraw>* draws = nullptr;
    const ShadowSet* shadows = nullptr;
    lab6::ToneMap tone = lab6::ToneMap::clamp;

    glm::vec4 shade(const lab4::FragmentIn& f) const {
        const lab6::LitDraw& d = (*draws)[f.draw];
        if (!d.lit) return d.unlit_color;
        const std::size_t t = 3 * static_cast<std::size_t>(f.primitive);
        lab6::FragmentIn in;
        for (int k = 0; k < 3; ++k) in.v[k] = &d.vertices[d.indices[t + static_cast<std::size_t>(k)]];
        const lab4::TriangleVertices& tv = *f.vertices;
        in.bary = glm::vec3(lab4::interpolation_weights(tv, f.position));
        const double area = (tv.v[1].x - tv.v[0].x) * (tv.v[2].y - tv.v[0].y) - (tv.v[1].y - tv.v[0].y) * (tv.v[2].x - tv.v[0].x);
        in.front_facing = area >= 0.0;
        if (d.uniforms.frequency != F) throw InputError("ShadowedBlinnPhongShader", "a draw's frequency is not the shader's");
        static const ShadowSet kNone{};
        return glm::vec4(lab6::to_display(shadowed_fragment(in, d.uniforms, shadows ? *shadows : kNone), tone), 1.0f);
    }
};

// ---------------------------------------------------------------- pass 1 for a light

// Near and far of a perspective light camera at `p` that must see `box`:
// far = 1.01 × the distance to the farthest corner; near = 0.99 × the distance
// to the box (0 when p is inside), but at least far/100 (a smaller near would
// spend almost all of the window depth's range next to the light: the
// depth-precision study of Lab 5, and the bias is in window-depth units).
// A box that contains nothing reachable (far = 0) gives near 1e-3, far 1.
inline std::pair<double, double> perspective_range(const glm::dvec3& p, const Box& box) {
    double far = 0.0;
    for (int k = 0; k < 8; ++k) {
        const glm::dvec3 c((k & 1) ? box.hi.x : box.lo.x, (k & 2) ? box.hi.y : box.lo.y, (k & 4) ? box.hi.z : box.lo.z);
        far = std::max(far, glm::length(c - p));
    }
    if (!(far > 0.0) || !std::isfinite(far)) return {1e-3, 1.0};
    const glm::dvec3 q = glm::clamp(p, box.lo, box.hi);
    far *= 1.01;
    const double near = std::max(far / 100.0, 0.99 * glm::length(q - p));
    return {near, far};
}

// The cameras of a light that must see `box` (the visible receivers and the
// casters): directional → T1; spot → T2 with perspective_range; point → the
// six T3b faces with perspective_range.
inline std::vector<LightCamera> light_cameras(const lab6::PunctualLight& light, const Box& box) {
    const glm::dvec3 pos(light.position), dir(light.direction);
    if (light.type == Light::Type::directional) return {directional_light_camera(dir, box)};
    const auto [near, far] = perspective_range(pos, box);
    if (light.type == Light::Type::spot) return {spot_light_camera(pos, dir, static_cast<double>(light.outer_cone), near, far)};
    std::vector<LightCamera> cams;
    for (int f = 0; f < 6; ++f) cams.push_back(point_light_face_camera(pos, f, near, far));
    return cams;
}

// Pass 1 for one light: one depth image per camera into out.maps (storage
// reused across frames), out.position = the light's position. The caller sets
// out.bias and out.pcf.
inline void render_light_shadow(ShadowPass& pass, std::span<const Caster> casters, const std::vector<LightCamera>& cameras,
                                const glm::dvec3& light_position, int size, CullMode cull, LightShadow& out,
                                RunReport& report) {
    out.maps.resize(cameras.size());
    out.position = light_position;
    for (std::size_t k = 0; k < cameras.size(); ++k) pass.render(casters, cameras[k], size, cull, out.maps[k], report);
}

}  // namespace rasterlab::lab8

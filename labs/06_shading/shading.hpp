#pragma once
// Lab 6 — shading (着色): the contract.
//
// Read this file top to bottom: it is the whole task. Every function marked
// `Lab6.Tn` is yours to write in labs/06_shading/shading.cpp; each opens with
// its contract, the section of the lecture notes it follows (「chapter ›
// heading」), a task tag, and what the tests check. Everything else here is
// given.
//
// 「shading(着色)」: "The process of applying a material to an object." This lab
// writes the Blinn-Phong reflectance model term by term, the lights that feed it
// (glTF KHR_lights_punctual), the normals it needs (per vertex 逐顶点法线, per
// pixel 逐像素法线), and the two shader stages of 「渲染管线 › Graphics
// Pipeline」:
//
//   Vertex Processing   ─T13 vertex_shader─▶  MVP transform (+ Gouraud: shade the vertex)
//   Rasterization       (Lab 3 coverage; Lab 5 z-buffer)
//   Fragment Processing ─T14 fragment_shader─▶ flat / Gouraud / Phong shading
//   output              ─T15 to_display─▶ HDR value → displayable [0, 1]
//
// The terms T1–T5 feed T7 (the whole model) with the lights of T6; the normals
// come from T8–T12.
//
// Conventions (docs/conventions.md › Shading pins them)
//   * Everything is in WORLD space, in float (the renderer runs in float).
//   * Directions are unit vectors pointing AWAY from the shading point:
//     l toward the light, v toward the eye, n the surface normal.
//   * Colours are linear RGB (glm::vec3), one value per channel; products of
//     colours are per channel.
//   * A value can exceed 1 (HDR): nothing clamps before T15 (to_display).
//   * No function returns NaN or inf for finite input: every degenerate case
//     below states what it gives instead. The zero vector is the "undefined
//     direction" value: a zero normal, a zero l or a zero h contributes no
//     diffuse and no specular light, so a point with a zero normal is lit by
//     its ambient term only.
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "rasterlab/scene.hpp"  // Material, Light (KHR_lights_punctual)

namespace rasterlab::lab6 {

using Vec3 = glm::vec3;
using Color = glm::vec3;

// ------------------------------------------------------------------ given
// The unit vector along x, or the zero vector when x has no direction (zero
// length or a non-finite component). Scales by the largest component first,
// so tiny (1e-30) and huge (1e30) vectors normalize correctly.
inline Vec3 safe_normalize(const Vec3& x) {
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) return Vec3(0.0f);
    const float m = std::max(std::abs(x.x), std::max(std::abs(x.y), std::abs(x.z)));
    if (!(m > 0.0f)) return Vec3(0.0f);
    const Vec3 y = x / m;
    return y / std::sqrt(glm::dot(y, y));
}

// The largest shininess the lab accepts (and the cap of the roughness mapping).
inline constexpr float kMaxShininess = 1.0e4f;
// Below this distance (scene units; metres in glTF) the falloff I/r² uses r = kMinLightDistance.
inline constexpr float kMinLightDistance = 1.0e-4f;

// Blinn-Phong material: the notes' coefficients, per channel.
struct BlinnPhongMaterial {
    Color k_a{0.0f};       // 环境光系数 ambient coefficient
    Color k_d{0.8f};       // 漫反射系数 diffuse coefficient ("the colour of the shading point")
    Color k_s{0.0f};       // 高光系数 specular coefficient
    float p = 1.0f;        // 光泽度 shininess exponent, 0 ≤ p ≤ kMaxShininess
    Color emissive{0.0f};  // glTF emissiveFactor, added unlit (not a Blinn-Phong term)
};

// A glTF material as Blinn-Phong coefficients (docs/conventions.md › Shading;
// an APPROXIMATION — glTF's metallic-roughness model is a microfacet BRDF,
// Blinn-Phong is not):
//   base = baseColorFactor.rgb (the texture, when there is one, multiplies it
//          per fragment: Lab 7),
//   k_d  = base · (1 − metallic)          (metals have no diffuse),
//   k_s  = mix(0.04, base, metallic)       (F0: 4 % for dielectrics, base for metals),
//   k_a  = k_d                              (ambient light is reflected diffusely),
//   p    = 2/α² − 2 with α = roughness²    (the Blinn-Phong exponent whose lobe
//          matches a Beckmann distribution of slope α), capped at kMaxShininess,
//          so roughness 1 gives p = 0 and roughness → 0 gives the cap,
//   emissive = emissiveFactor.
// Unlit materials (KHR_materials_unlit) are not shaded at all (the renderer
// writes base colour); this function still maps them.
inline BlinnPhongMaterial material_from_gltf(const Material& m) {
    BlinnPhongMaterial b;
    const Color base(m.base_color_factor);
    const float metallic = std::min(1.0f, std::max(0.0f, m.metallic));
    const float rough = std::min(1.0f, std::max(0.0f, m.roughness));
    b.k_d = base * (1.0f - metallic);
    b.k_s = glm::mix(Color(0.04f), base, metallic);
    b.k_a = b.k_d;
    const float alpha = rough * rough;
    const float a2 = alpha * alpha;
    b.p = a2 > 2.0f / (kMaxShininess + 2.0f) ? std::max(0.0f, 2.0f / a2 - 2.0f) : kMaxShininess;
    b.emissive = m.emissive;
    return b;
}

// A light ready for shading (world space).
struct PunctualLight {
    Light::Type type = Light::Type::point;
    Vec3 position{0.0f};               // point, spot
    Vec3 direction{0.0f, 0.0f, -1.0f};  // the way the light travels (directional, spot): unit
    Color color{1.0f};
    float intensity = 1.0f;  // point/spot: candela (lm/sr); directional: lux (lm/m²)
    float range = kUnset;    // +inf = no range
    float inner_cone = 0.0f, outer_cone = 0.7853981634f;  // spot, radians
};

// A glTF light placed by its node's world matrix: position = world·(0,0,0,1),
// direction = normalize(world·(0,0,−1,0)) (KHR_lights_punctual: lights shine
// down their local −Z). Throws rasterlab::InputError("light '<name>'", reason)
// when intensity is negative or not finite, a colour channel is negative or not
// finite, range ≤ 0, or the world matrix maps −Z to the zero vector.
PunctualLight make_light(const Light& light, const glm::mat4& world);

// The normal matrix: the inverse transpose of the model matrix's upper 3×3, so
// that normals stay perpendicular to surfaces under non-uniform scale. A
// singular 3×3 gives the zero matrix (every normal becomes zero: ambient only).
glm::mat3 normal_matrix(const glm::mat4& model);

// ============================================================================
// Blinn-Phong, term by term (「shading(着色) › Blinn-Phong Reflectance Model」)
// ============================================================================

// Lab6.T1 — the ambient term (环境光) L_a = k_a · I_a.
// 「Blinn-Phong Reflectance Model › Ambient」: "Add constant color to account for
// disregarded illumination and fill in black shadows … this is approximate /
// fake": it depends on neither l, v nor n.
// Tests: hand values per channel; independent of everything else.
Color ambient_term(const Color& k_a, const Color& I_a);

// Lab6.T2 — the diffuse term (漫反射) L_d = k_d · E · max(0, n·l).
// 「Blinn-Phong › Diffuse Reflection」: Lambert's cosine law; E = I/r² is the
// light arriving at the shading point (到达着色点的能量, from T6). "Shading
// independent of view direction": there is no v here.
// n and l are unit vectors or zero (a zero one gives 0). n·l < 0 (light behind
// the surface) gives 0.
// Tests: n·l = 1, cos 60° = 0.5, grazing and behind → 0, per-channel k_d and E.
Color diffuse_term(const Color& k_d, const Color& E, const Vec3& n, const Vec3& l);

// Lab6.T3 — the half vector (半程向量) h = (v + l) / ‖v + l‖.
// 「Blinn-Phong › Specular」: h = bisector(v, l).
// v = −l (opposite directions) makes v + l = 0 and h undefined: return the zero
// vector when ‖v + l‖ ≤ 1e-6 (then the specular term is 0, which is right: the
// eye and the light are on opposite sides, no mirror direction reaches the eye).
// Either input zero: h = the other one (safe_normalize(v + l) gives that).
// Tests: hand values (v = l → h = v; perpendicular → the diagonal); v = −l and
// nearly −l never NaN [extreme].
Vec3 half_vector(const Vec3& v, const Vec3& l);

// Lab6.T4 — the Blinn-Phong specular term (高光) L_s = k_s · E · max(0, n·h)^p.
// 「Blinn-Phong › Specular」: "the closer h is to n, the brighter", p (光泽度)
// narrows the highlight. As in the notes (and the benchmark), the term is NOT
// gated by n·l.
// Stated behaviour: the factor max(0, n·h)^p is computed as
//   c = min(1, n·h);  c ≤ 0 → 0 (also for p = 0, so "0^0" counts as 0: no
//   highlight where h is undefined or faces away);  otherwise pow(c, p),
// which lies in [0, 1] for every p in [0, kMaxShininess]: p = 0 gives 1 on the
// whole side n·h > 0; p = 1e4 underflows to 0 a few degrees off the peak and
// gives exactly 1 at the peak — never NaN or inf. (min(1, ·) absorbs rounding:
// |n·h| can exceed 1 by an ulp.)
// Tests: n = h → k_s·E; cos 60° with p = 2 → 1/4; p = 0; p = 1e4 at and near
// the peak [extreme]; h = 0 → 0.
Color specular_term(const Color& k_s, const Color& E, const Vec3& n, const Vec3& h, float p);

// Lab6.T5 — the ORIGINAL Phong specular term, with the reflection vector.
// 「Blinn-Phong › Specular」: "原始phong模型,计算镜面反射方向与观察方向的接近程度"
// — compare the mirror direction of l with v: r = 2(n·l)n − l, and
//   L_s = k_s · E · max(0, r·v)^p
// with the same stated behaviour as T4 for the power. Blinn-Phong's cos α
// (the angle between n and h) is about HALF of Phong's angle between r and v,
// so the same p gives Blinn-Phong a wider highlight (about the same width at
// 4p; exactly (n·h) = cos(θ/2) when n, l, v are coplanar, θ = angle(r, v)).
// reflect_direction: n, l unit (or zero → returns −l for n = 0, i.e. the
// formula as written).
// Tests: r for hand vectors; r·v = 1 at the mirror direction; the Phong vs
// Blinn-Phong contrast on a coplanar sweep (n·h = cos(θ/2)).
Vec3 reflect_direction(const Vec3& n, const Vec3& l);
Color phong_specular_term(const Color& k_s, const Color& E, const Vec3& r, const Vec3& v, float p);

// ============================================================================
// Lights: what reaches the shading point (I / r²)
// ============================================================================

// What one light delivers at a point: the unit direction toward the light and
// the irradiance E (lux, per channel) that the notes write as I/r².
struct LightSample {
    Vec3 l{0.0f};  // unit, toward the light; zero when undefined
    Color E{0.0f};  // colour · intensity · attenuation
    float r = 0.0f;  // distance to the light (0 for directional)
};

// Lab6.T6 — evaluate a KHR_lights_punctual light at world point P.
// 「Blinn-Phong › Diffuse Reflection」: "I/r²: 到达着色点的能量大小, I 单位光照强度,
// r 距离". With glTF's units:
//   point: d = position − P, r = ‖d‖, l = d/r,
//          E = color · intensity / max(r, kMinLightDistance)² · window(r)
//          (intensity in candela; E in lux: the notes' I/r²);
//   spot:  as point, times the cone factor of KHR_lights_punctual:
//          s = clamp((cos_d − cos(outer)) / max(1e-3, cos(inner) − cos(outer)), 0, 1)²,
//          cos_d = dot(direction, −l);
//   directional: l = −direction, r = 0, E = color · intensity (lux, no falloff).
//   window(r) = clamp(1 − (r/range)⁴, 0, 1) when range is set (the smooth
//   cut-off the extension recommends), 1 otherwise; 0 at and beyond range.
// Stated behaviour at r → 0 [extreme]: for 0 < r < kMinLightDistance the
// falloff uses kMinLightDistance (E is capped at intensity·1e8, finite); at
// r = 0 exactly (P is the light's position) the direction is undefined: the
// sample is l = 0, E = 0 (no contribution). Never NaN or inf.
// Tests: hand values of I/r² at r = 1, 2, 10; the colour; directional has no
// falloff; range window at r = range/2 and beyond; spot inside, outside and
// across the cone; r = 1e-6 and r = 0 [extreme].
LightSample light_sample(const PunctualLight& light, const Vec3& P);

// ============================================================================
// The whole model (「Blinn-Phong Reflection Model」: L = L_a + L_d + L_s)
// ============================================================================

// One shading point.
struct Surface {
    Vec3 position{0.0f};  // world
    Vec3 normal{0.0f};    // unit, or zero (then: ambient + emissive only)
};

// Lab6.T7 — L = emissive + k_a·I_a + Σ over lights [ k_d·E·max(0,n·l) + k_s·E·max(0,n·h)^p ],
//   v = safe_normalize(eye − P), and for each light (T6) l and E, h = T3(v, l).
// 「Blinn-Phong Reflection Model」:
//   L = K_a I_a + k_d (I/r²) max(0, n·l) + k_s (I/r²) max(0, n·h)^p.
// `phong` is the same sum with T5's original Phong specular (r·v) instead of n·h.
// No clamping: L may exceed 1 (T15 to_display maps it for display).
// Tests: each light separately and summed; the sum equals T1 + T2 + T4 on hand
// values; no lights → ambient; the eye at P (v = 0) stays finite [extreme].
Color blinn_phong(const Surface& s, const Vec3& eye, const BlinnPhongMaterial& m,
                  const std::vector<PunctualLight>& lights, const Color& I_a);
Color phong(const Surface& s, const Vec3& eye, const BlinnPhongMaterial& m, const std::vector<PunctualLight>& lights,
            const Color& I_a);

// ============================================================================
// Normals (「定义逐点法线」, 「定义逐像素法线」)
// ============================================================================

// Lab6.T8 — the unit normal of triangle (p0, p1, p2), counter-clockwise = front:
// normalize(cross(p1 − p0, p2 − p0)), computed in DOUBLE (in float the cross
// product underflows to zero for edges below ~1e-19 and overflows above ~1e19).
// A zero-area triangle gives zero.
// Tests: axis-aligned triangles; winding flips the sign; degenerate → 0 [extreme].
Vec3 face_normal(const Vec3& p0, const Vec3& p1, const Vec3& p2);

enum class NormalWeighting {
    area,   // the notes' definition: weight = the face's area
    angle,  // weight = the face's corner angle at the vertex (Thürmer & Wüthrich)
};

// Lab6.T9 — per-vertex normals (逐顶点法线) of an indexed triangle list.
// 「定义逐点法线」: "相邻面的法线的加权平均(根据相邻三角面的面积进行加权)":
//   area:  n_v = normalize( Σ_faces cross(p1 − p0, p2 − p0) ) — the cross
//          product's length is twice the area, so summing it IS the area weighting;
//   angle: n_v = normalize( Σ_faces θ_f(v) · unit face normal ),
//          θ_f(v) = the face's interior angle at v, computed as
//          atan2(‖e1 × e2‖, e1 · e2) (well-conditioned for every angle).
// Degenerate faces [extreme]: a face whose ‖cross(p1 − p0, p2 − p0)‖ is
// ≤ 1e-6 · (its longest edge)² (zero area, or a needle whose normal float
// cannot tell) is skipped by BOTH weightings. A vertex with no usable face (or
// whose sum cancels to zero) gets the zero normal. Result: one unit-or-zero
// normal per position.
// Throws rasterlab::InputError("vertex_normals", reason) when indices.size()
// is not a multiple of 3 or an index is out of range.
// Tests: the corner (1, 1, 1) of a 2×2×2 cube whose +x and +y faces are split
// along diagonals through it and whose +z face is split along the other
// diagonal — a fan of 5 triangles, 2 + 2 + 1, each of area 2: area weighting
// sums the cross products (8, 8, 4) → (2, 2, 1)/3 (it depends on the
// split), angle weighting sums 45° + 45°, 45° + 45°, 90° → (1, 1, 1)/√3 (only a
// split that gives every face the same number of triangles at the corner
// makes area weighting give (1, 1, 1)/√3 too — the opposite corner, in both
// triangles of each of its faces, gets −(1, 1, 1)/√3 from both); a UV sphere
// vs the analytic normal; zero-area faces ignored and an isolated vertex → 0
// [extreme]; hidden: planar meshes give the plane's normal, and splitting a
// face into three triangles at an interior point leaves the angle-weighted
// normal unchanged and moves the area-weighted one to (8, 8, 6)/√164.
std::vector<Vec3> vertex_normals(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& indices,
                                 NormalWeighting weighting);

// Lab6.T10 — normals from a glTF file, made usable [extreme]: every normal that
// safe_normalize sends to zero (zero, non-finite) — and every one when
// normals.size() != positions.size() (e.g. the file has none) — is replaced by
// the area-weighted vertex normal (T9) of that vertex; the others are normalized. Result: normals.size() == positions.size().
// Tests: a file-style mesh with one zero normal gets that vertex's face
// normal; unit normals are kept; non-unit ones normalized.
std::vector<Vec3> repair_normals(const std::vector<Vec3>& positions, const std::vector<std::uint32_t>& indices,
                                 const std::vector<Vec3>& normals);

// Lab6.T11 — the pixel normal (逐像素法线).
// 「定义逐像素法线」: "Barycentric interpolation; 求出的法线需要归一化":
//   n = safe_normalize(b.x·n0 + b.y·n1 + b.z·n2).
// The weights b are the (perspective-correct) barycentrics of the pixel.
// Interpolated unit vectors are SHORTER than 1 between the vertices: skipping
// the renormalisation darkens the middle of every triangle.
// Normals that cancel (opposite vertex normals at b = (½, ½, 0)) give zero.
// Tests: at a vertex; between two normals 90° apart → the bisector, unit;
// cancelling normals → 0 [extreme].
Vec3 interpolate_normal(const Vec3& n0, const Vec3& n1, const Vec3& n2, const glm::vec3& b);

// Lab6.T12 — the normal to shade a fragment with: back-facing normals [extreme].
// A triangle seen from behind (front_facing = false; drawn only without
// back-face culling) belongs to the back of the surface. glTF: for a
// double-sided material "the back-face must have its normals reversed before
// the lighting equation is evaluated"; so return −n when !front_facing &&
// double_sided, and n otherwise (a single-sided back face is shaded with its
// own normal: facing away from the eye, its diffuse term follows the light,
// and max(0, ·) keeps every term finite and ≥ 0).
// Tests: the four combinations.
Vec3 shading_normal(const Vec3& n, bool front_facing, bool double_sided);

// ============================================================================
// The pipeline's stages (「渲染管线 › Graphics Pipeline」)
// ============================================================================

// 「Shading Frequencies 着色频率」.
enum class ShadingFrequency {
    flat,     // one normal per face, one shading per face (at the centroid)
    gouraud,  // shade the vertices (Vertex Processing), interpolate the colours
    phong,    // interpolate the normals, shade every pixel (Fragment Processing)
};

// What every shader call of one draw shares (a GPU's "uniforms").
struct Uniforms {
    glm::mat4 model{1.0f};     // local → world
    glm::mat4 mvp{1.0f};       // local → clip (Lab 2: m_clip · view · model)
    glm::mat3 normal{1.0f};    // normal_matrix(model)
    Vec3 eye{0.0f};            // camera position, world
    Color ambient{0.0f};       // I_a
    std::vector<PunctualLight> lights;
    BlinnPhongMaterial material;
    ShadingFrequency frequency = ShadingFrequency::phong;
    bool double_sided = false;
};

struct VertexIn {
    Vec3 position{0.0f};  // local
    Vec3 normal{0.0f};    // local
};

// The vertex stage's outputs ("varyings"), interpolated for the fragments.
struct VertexOut {
    glm::vec4 clip{0.0f};  // for rasterization
    Vec3 world{0.0f};      // world position
    Vec3 normal{0.0f};     // world normal, unit or zero
    Color color{0.0f};     // Gouraud: the vertex's shaded colour; otherwise 0
};

// Lab6.T13 — Vertex Processing: "MVP Transform; Shading: Gouraud shading".
//   clip = mvp·(position, 1); world = (model·(position, 1)).xyz;
//   normal = safe_normalize(u.normal · normal);
//   color = blinn_phong({world, normal}, …) when u.frequency == gouraud, else 0.
// Tests: the MVP product; normals under non-uniform scale stay perpendicular
// to the surface; Gouraud vertex colours equal T7 at the vertex.
VertexOut vertex_shader(const VertexIn& in, const Uniforms& u);

// The fragment stage's input: the three vertices of the triangle being drawn,
// the pixel's perspective-correct barycentrics, and which side faces the eye.
struct FragmentIn {
    const VertexOut* v[3] = {nullptr, nullptr, nullptr};
    glm::vec3 bary{1.0f / 3.0f};
    bool front_facing = true;
};

// Lab6.T14 — Fragment Processing: "Shading: Phong shading". By frequency:
//   flat:    the face normal (T8 of the three world positions), through T12,
//            shaded (T7) at the centroid — the same value for every fragment
//            of the triangle (the renderer may call it once per triangle);
//   gouraud: the colours interpolated: b.x·c0 + b.y·c1 + b.z·c2;
//   phong:   position = Σ b·world, normal = T11 of the vertex normals, through
//            T12, then T7 at that point.
// Returns the linear HDR radiance L (no clamp).
// Tests: flat is constant over a triangle and equals T7 with the face normal
// at the centroid; Gouraud equals the interpolated vertex colours; Phong
// finds a highlight strictly inside a triangle that Gouraud misses (the notes'
// "对高光的插值不好").
Color fragment_shader(const FragmentIn& f, const Uniforms& u);

// How an HDR radiance becomes a displayable value.
enum class ToneMap {
    clamp,     // min(max(L, 0), 1) per channel: what the GPU does writing RGBA8 (the default)
    reinhard,  // L / (1 + L) per channel (L < 0 → 0): compresses instead of clipping
};

// Lab6.T15 — HDR to display [extreme]. Per channel, for `clamp` and `reinhard`
// as above; NaN → 0, +inf → 1, −inf → 0. The renderer writes to_display(L)
// into the framebuffer; the PNG writer then applies sRGB (or, with
// --linear-output, nothing).
// Tests: 0.5 → 0.5 / 1/3; 3 → 1 / 0.75; negative → 0; inf, NaN.
Color to_display(const Color& L, ToneMap mode);

}  // namespace rasterlab::lab6

#pragma once
// Lab 7 — part 2: textures that store microgeometry (储存微几何): bump mapping
// (凹凸贴图), normal mapping and displacement mapping (位移贴图). The contract;
// bodies in labs/07_textures/bump.cpp.
//
// 「Application of Texture › Store microgeometry」: "Textures can affect shading!
// → define height/normal → Bump / Normal Map … 改变表面的法线". Bump and normal
// maps change only the NORMAL per pixel ("不改变几何信息", the silhouette stays
// smooth); displacement moves the vertices by the same height texture
// ("改变几何信息, 对顶点做位移", "要求模型足够细致").
//
// Tangent-space conventions (docs/conventions.md, "Tangent frame"; glTF 2.0):
//   * T = ∂p/∂u and B = ∂p/∂v of the surface p(u, v), uv with v UP as in
//     textures.hpp (row 0 = bottom row). A normal map's texel (r, g, b) encodes
//     n_ts = 2·(r, g, b) − 1 in the frame (T, B, N): +x along +u, +y along +v
//     (toward the image's top row: glTF's and OpenGL's "+Y up" normal maps),
//     +z along the surface normal. Normal maps are LINEAR data (not sRGB).
//   * A glTF TANGENT is (t.xyz, w): t along +u, B = w · cross(N, t), w = ±1
//     (scene.hpp). tbn_frame (T22) takes exactly that.
//   * glTF normalTexture.scale multiplies n_ts.x and n_ts.y before normalising
//     (glTF 2.0 §3.9.3: "scaledNormal = normalize((<sampled normal> * 2.0 - 1.0)
//     * vec3(<normal scale>, <normal scale>, 1.0))").
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "07_textures/textures.hpp"

namespace rasterlab::lab7 {

// ============================================================================
// Lab7.T20 — T23: the tangent frame and normal mapping
// ============================================================================

// ∂p/∂u and ∂p/∂v of one triangle; ok = false when its uv triangle is degenerate.
struct UvTangents {
    glm::vec3 dpdu{0.0f}, dpdv{0.0f};
    bool ok = false;
};

// Lab7.T20 — the TBN frame from UV derivatives, for one triangle.
// With e1 = p1 − p0, e2 = p2 − p0 and Δ1 = uv1 − uv0, Δ2 = uv2 − uv0, the
// surface is p = p0 + (u−u0)·∂p/∂u + (v−v0)·∂p/∂v on the triangle, so
//     [e1 e2] = [∂p/∂u ∂p/∂v] · [Δ1 Δ2]      (3×2 = 3×2 · 2×2)
//     ∂p/∂u = ( Δ2.y·e1 − Δ1.y·e2) / det,   ∂p/∂v = (−Δ2.x·e1 + Δ1.x·e2) / det,
//     det = Δ1.x·Δ2.y − Δ2.x·Δ1.y.
// Not normalised (their lengths are what bump mapping, T24b, needs). When
// |det| is 0 or not finite (uvs on a line or repeated), returns ok = false
// and zero vectors. Compute in double internally.
// Tests: a plane with uv = (x, z) gives (1,0,0), (0,0,1); scaling the uvs by 2
// halves both; a mirrored uv layout flips dpdv relative to cross(n, dpdu);
// degenerate uvs → ok = false [extreme].
UvTangents tangent_from_uv(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2, const glm::vec2& uv0,
                           const glm::vec2& uv1, const glm::vec2& uv2);

// An orthonormal frame: t, b, n unit and mutually perpendicular, b = cross(n, t).
struct Frame {
    glm::vec3 t{1, 0, 0}, b{0, 1, 0}, n{0, 0, 1};
    // tangent space → world: t·x + b·y + n·z
    glm::vec3 to_world(const glm::vec3& v) const { return t * v.x + b * v.y + n * v.z; }
};

// Lab7.T21 — SOME orthonormal frame around a unit normal n, for when there is
// no uv (or the uv tangent is degenerate). It must be robust for EVERY unit
// n, in particular n = (0, ±1, 0). GAMES101's assignment code builds
//     t = (x·y/√(x²+z²), √(x²+z²), z·y/√(x²+z²))
// which divides by zero at n = ±y (NaN) and loses all precision near it; do
// not use it (games101_tangent below keeps it for the tests and the handout).
// Use the branchless construction of Duff et al. 2017 ("Building an Orthonormal
// Basis, Revisited", fixing Frisvad 2012's singularity at n.z = −1):
//     s = copysign(1, n.z), a = −1 / (s + n.z), c = n.x·n.y·a,
//     t = (1 + s·n.x²·a, s·c, −s·n.x),  b = (c, s + n.y²·a, −n.y),
// which is continuous except at the plane n.z = 0 crossing and never divides
// by less than 1. Returns Frame{t, b, n} with b = cross(n, t) (right-handed).
// A zero/non-finite n → the identity frame (t = x, b = y, n = z).
// Tests: orthonormal to 1e-6 and right-handed on 10⁴ random normals, on the
// six axes and at n = (0, ±1, 0), (ε, ±1, 0), (0, 0, −1) [extreme].
Frame orthonormal_basis(const glm::vec3& n);

// Lab7.T22 — the per-pixel TBN frame from an interpolated normal and tangent
// (glTF's TANGENT or vertex_tangents below): Gram–Schmidt (施密特正交化)
//     N = normalize(n),  T = normalize(t − (t·N)·N),  B = w · cross(N, T),
// w = +1 unless w < 0. When t is zero, non-finite or (nearly) parallel to n
// (|t − (t·N)N| ≤ 1e-6·|t|), fall back to orthonormal_basis(N) (then B is
// flipped when w < 0). A zero/non-finite n → the identity frame.
// Tests: orthonormality; B follows w; a tangent along n falls back [extreme];
// n along ±y with a tangent along +x gives the exact frame.
Frame tbn_frame(const glm::vec3& n, const glm::vec4& tangent);

// Lab7.T23 — normal mapping: the world normal from a normal-map texel `rgb`
// (linear, in [0, 1]) and glTF's normalTexture.scale:
//     n_ts = (2·rgb − 1) · (scale, scale, 1),   n = normalize(frame.to_world(n_ts)).
// (0.5, 0.5, 1) — the flat normal map's colour — gives frame.n. If n_ts is zero
// or not finite, returns frame.n.
// Tests: the flat texel gives N; pure ±x/±y texels tilt toward ±T/±B; scale 0
// gives N; scale 2 doubles the tangent part before normalising.
glm::vec3 normal_from_map(const Frame& frame, const glm::vec3& rgb, float scale = 1.0f);

// ============================================================================
// Lab7.T24 — T25: bump and displacement mapping
// ============================================================================

// Lab7.T24a — finite differences of a height texture (channel 0) along the
// tangent directions u and v, in height per uv unit, central differences of
// bilinear lookups (T4) one texel apart:
//     dh/du = (h(u + 1/W, v) − h(u − 1/W, v)) · W / 2,
//     dh/dv = (h(u, v + 1/H) − h(u, v − 1/H)) · H / 2.
// 「Bump Mapping」: "高度 offset 相对变化, 从而改变法线方向". Empty texture → (0, 0).
// Tests: a linear ramp h = u (in texels) gives dh/du = 1 exactly in the interior
// and dh/dv = 0; a constant texture gives 0.
glm::dvec2 height_derivatives(const ImageF& height, const glm::dvec2& uv, WrapMode wrap = {});

// Lab7.T24b — bump mapping: the normal of the surface p + k·h(u,v)·n, ignoring
// the change of n itself (Blinn 1978's approximation, "算法线方向: 切线的垂直方向").
// The tangents are first made perpendicular to the (interpolated, smooth) n —
// a triangle's dpdu, dpdv lie in its flat face, and crossing them as they are
// would give the FACE normal (faceted shading):
//     t_u = dpdu − (dpdu·n)·n,           t_v = dpdv − (dpdv·n)·n,
//     ∂p'/∂u ≈ t_u + k·(dh/du)·n,        ∂p'/∂v ≈ t_v + k·(dh/dv)·n,
//     n' = normalize(cross(∂p'/∂u, ∂p'/∂v)), flipped when it points away from n
//     (uv layouts may be mirrored: cross(t_u, t_v) may be −n).
// n unit; dpdu, dpdv from T20 (NOT normalised: their lengths give the height
// slope in world units). Geometry is unchanged; only the normal moves.
// Returns n when the cross product is zero or not finite.
// Tests: k = 0 or flat height gives n (also for tangents not ⟂ n); a ramp h = a·u on a plane gives the
// displaced plane's exact normal (−k·a, 1, 0)/√(1+k²a²); a finely tessellated
// displaced mesh's face normals agree with bump_normal to a stated bound.
glm::vec3 bump_normal(const glm::vec3& n, const glm::vec3& dpdu, const glm::vec3& dpdv, const glm::dvec2& dh,
                      float k);

// Lab7.T25 — displacement mapping: every vertex moved along its (unit) normal
// by the same height texture: p' = p + k·h(uv)·n, h = channel 0 of a bilinear
// lookup (T4) at the vertex's uv. The caller recomputes normals afterwards
// (Lab6.T9 vertex_normals) and must tessellate finely enough ("要求模型足够细致":
// features smaller than a triangle are lost). Sizes must match (InputError
// "displace: ..." otherwise); an empty height texture leaves positions unchanged.
// Tests: constant height moves a plane by k·h; a sphere's radius grows by k·h;
// the displaced vertices lie at p + k·h·n for a ramp.
std::vector<glm::vec3> displace(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                std::span<const glm::vec2> uvs, const ImageF& height, float k, WrapMode wrap = {});

// ============================================================================
// Given (not tasks)
// ============================================================================

// Per-vertex tangents (glTF TANGENT layout: xyz along +u, w = handedness) from
// positions, unit normals and uvs: T20's ∂p/∂u and ∂p/∂v summed over the
// triangles of each vertex (each weighted by its triangle's uv-space area |det|,
// i.e. by how much of the texture it spans), then T22's Gram–Schmidt against
// the vertex normal; w = sign(dot(cross(n, t), Σ∂p/∂v)). A vertex whose
// triangles are all uv-degenerate gets orthonormal_basis(n)'s t and w = +1.
// This is what a renderer computes when a material has a normalTexture and the
// mesh has no TANGENT attribute (and only then).
std::vector<glm::vec4> vertex_tangents(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
                                       std::span<const glm::vec2> uvs, std::span<const std::uint32_t> indices);

// GAMES101 assignment 3's tangent formula, kept to show where it breaks (NaN at ±y).
inline glm::vec3 games101_tangent(const glm::vec3& n) {
    const float r = std::sqrt(n.x * n.x + n.z * n.z);
    return {n.x * n.y / r, r, n.z * n.y / r};
}

}  // namespace rasterlab::lab7

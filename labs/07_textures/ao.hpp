#pragma once
// Lab 7 — part 2: precomputed shading, an ambient-occlusion texture (环境光遮蔽
// 贴图). The contract; bodies in labs/07_textures/ao.cpp.
//
// 「Application of Texture › Provide Precomputed Shading」: "Ambient occlusion
// texture map, 计算好的环境光遮蔽贴图, 空间换时间": how much of the hemisphere
// above a point is open sky is expensive to compute (many rays per point) but
// does not depend on the camera or the lights, so it is computed once per
// texel (baked) and looked up at render time like any texture.
//
// Definition used throughout (the cosine-weighted visibility):
//     AO(p, n) = (1/π) ∫_{Ω+} V(p, ω) (n·ω) dω   ∈ [0, 1]
// V = 1 when the ray p + t·ω, 0 < t < max_distance, hits no occluder. AO = 1 is
// fully open, 0 fully occluded. Estimated with S = m × m cosine-distributed
// directions at the CENTRES of the m × m strata of the unit square (no
// randomness: a bake is deterministic), rays starting at p + 1e-4·n.
// Brute force: every ray is tested against every occluder triangle (the
// scenes here have tens of triangles; a BVH would be the next step).
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "07_textures/textures.hpp"

namespace rasterlab::lab7 {

// Lab7.T30 — a cosine-distributed direction on the hemisphere around +z from a
// point (u1, u2) of the unit square (Malley's method: uniform on the disc, then
// lifted): r = √u1, φ = 2π·u2, ω = (r cos φ, r sin φ, √(1 − u1)).
// pdf(ω) = cos θ / π, so the estimator of AO is the plain mean of V.
// Tests: unit length, z ≥ 0; the mean of cos θ over the strata centres → 2/3.
glm::dvec3 cosine_hemisphere(double u1, double u2);

// Lab7.T31 — ray / triangle intersection (Möller & Trumbore 1997; the notes give
// no formula): the t > t_min of the hit of o + t·d with triangle (a, b, c), or
// −1 when there is none. Write the hit as o + t·d = (1 − u − v)·a + u·b + v·c
// (u, v: barycentric coordinates, 重心坐标, as in Lab 3) and solve the 3×3
// system by Cramer's rule with scalar triple products. With
//     e1 = b − a,  e2 = c − a,  p = d × e2,  det = e1·p,  s = o − a,  q = s × e1:
//     u = (s·p)/det,   v = (d·q)/det,   t = (e2·q)/det.
// A hit needs
//   * |det| > 1e-12·|d|·|e1 × e2|: det = −d·(e1 × e2), so this says the ray's
//     direction makes an angle above ~1e-12 rad with the triangle's plane,
//     whatever the triangle's size and shape (a zero-area triangle, where the
//     bound and det are 0, never hits). This is the same test, with the same
//     1e-12, as Lab 8's intersect_triangle (kParallel in 08_shadows/raycast.hpp);
//   * u ≥ 0, v ≥ 0, u + v ≤ 1 (on an edge counts as a hit) and t > t_min.
// Both sides of the triangle count (occluders are not culled). A NaN anywhere
// makes a comparison false: no hit.
// Tests: a hit at the centroid by hand, from the front and from the back;
// misses outside each edge and behind the origin; a parallel ray.
double ray_triangle(const glm::dvec3& o, const glm::dvec3& d, const glm::dvec3& a, const glm::dvec3& b,
                    const glm::dvec3& c, double t_min = 0.0);

// Occluders: a triangle soup in world space, 3 positions per triangle.
struct Occluders {
    std::vector<glm::dvec3> p;
    std::size_t triangles() const { return p.size() / 3; }
};

// Lab7.T32 — the AO of a point p with unit normal n, as defined above, with
// m × m strata (S = m² rays) and rays up to max_distance (use +inf for none).
// Direction k = (a, b), a, b = 0..m−1: ω_local = cosine_hemisphere((a+½)/m,
// (b+½)/m), then into the world with ANY orthonormal frame around n
// (orthonormal_basis, Lab7.T21). m ≤ 0 → 1.
// Tests: an open plane gives 1; a point under an infinite roof gives 0; a point
// at the foot of an infinite wall gives ½ (half the cosine-weighted hemisphere
// faces the wall); within a stated sampling error.
double ambient_occlusion(const glm::dvec3& p, const glm::dvec3& n, const Occluders& occ, int m,
                         double max_distance);

// Lab7.T33 — bake an AO texture (1 channel, W × H) for a mesh whose uvs lay it
// out without overlap (a chart): for each texel centre ((i+½)/W, (j+½)/H), find
// a triangle whose uv triangle contains it (barycentric coordinates ≥ −1e-9),
// interpolate position and normal there (normal normalised) and store
// ambient_occlusion(...). Texels no triangle covers get 1. "空间换时间": the
// cost is W·H·m² rays, once.
// Tests: a bare plane bakes to 1 everywhere; a plane under a box's overhang
// matches ambient_occlusion at the texel centres exactly.
ImageF bake_ao(std::span<const glm::vec3> positions, std::span<const glm::vec3> normals,
               std::span<const glm::vec2> uvs, std::span<const std::uint32_t> indices, const Occluders& occ, int W,
               int H, int m, double max_distance);

// Given: a mesh's triangles (positions transformed by `model`) appended to occ.
void add_occluders(Occluders& occ, std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                   const glm::dmat4& model = glm::dmat4(1.0));

}  // namespace rasterlab::lab7

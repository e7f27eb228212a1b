#pragma once
// Lab 7 — part 2: procedural solid textures (3D Procedural Noise + Solid
// Modeling): improved Perlin noise, fBm, marble. The contract; bodies in
// labs/07_textures/perlin.cpp.
//
// 「Application of Texture › Procedural textures」: "定义空间中任意点的颜色",
// "噪声+映射 → Perlin Noise". A solid texture is a function of the 3D point, not
// of uv: no parameterisation, no seams, no distortion on any surface.
//
// The noise is Perlin's IMPROVED noise (Perlin 2002, "Improving Noise"):
//   * lattice: X, Y, Z = floor(p) & 255, local offsets f = p − floor(p) ∈ [0, 1)³;
//   * hash of a lattice corner (X+i, Y+j, Z+k), i, j, k ∈ {0, 1}:
//         h = P[P[P[X+i] + Y+j] + Z+k] & 15,   P = the permutation, 512 entries
//     (Permutation::p: a shuffle of 0..255 stored twice, so the sums never overflow);
//   * gradient: h selects one of 12 cube-edge vectors (±1, ±1, 0), (±1, 0, ±1),
//     (0, ±1, ±1), padded to 16 with (1,1,0), (−1,1,0), (0,−1,1), (0,−1,−1):
//         a = h < 8 ? x : y;   b = h < 4 ? y : (h == 12 || h == 14 ? x : z);
//         grad = ((h & 1) ? −a : a) + ((h & 2) ? −b : b)
//     evaluated at the offset (x, y, z) = f − (i, j, k) from that corner;
//   * the 8 values blended with the quintic fade (T26) of fx, fy, fz, first
//     along x, then y, then z (trilinear with faded weights).
// Noise is periodic with period 256 in each axis.
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

namespace rasterlab::lab7 {

// Given: a permutation of 0..255 from a seed, stored twice (512 entries).
// Deterministic on every platform: std::mt19937 (whose output the C++ standard
// fixes) drives a Fisher–Yates shuffle written out here (std::shuffle's use of
// the generator is implementation-defined).
struct Permutation {
    std::array<std::uint8_t, 512> p{};
};
Permutation make_permutation(std::uint32_t seed);

// Lab7.T26 — Perlin's quintic fade 6t⁵ − 15t⁴ + 10t³: fade(0) = 0, fade(1) = 1
// and its first AND second derivatives vanish at 0 and 1, so the noise is C²
// across lattice cells (the original noise's 3t² − 2t³ is only C¹, visible in
// bump-mapped noise). Tests: end values, symmetry fade(1−t) = 1 − fade(t).
double fade(double t);

// Lab7.T27 — improved Perlin noise at p, as described above.
// At every lattice point (integer p) it is exactly 0 (all offsets are 0 or the
// weight is 0). |noise| ≤ 2: each corner's value grad·offset is at most
// |x| + |y| ≤ 2 and the fade weights are ≥ 0 and sum to 1 (the true maximum is
// about 1; the tests check the proven bound and that the range is used).
// Non-finite p → 0.
// Tests: 0 at lattice points; |n| ≤ 2 on 10⁵ points and max |n| > 0.7; an
// independent 8-corner evaluation agrees to 1e-12; continuity: |n(p+δ) − n(p)|
// ≤ 15·|δ| across lattice planes (the bound: |∂n/∂x| ≤ 2·max fade'·2 + 1 =
// 8.5 per axis, max fade' = 15/8, so |∇n| ≤ √3·8.5 < 15); a fixed seed gives
// the same values, another seed different ones.
double perlin_noise(const glm::dvec3& p, const Permutation& perm);

// Lab7.T28 — fractal Brownian motion (fBm): octaves of noise at growing frequency
// and shrinking amplitude,
//     fbm(p) = Σ_{i=0}^{octaves−1} gain^i · noise(lacunarity^i · p).
// octaves ≤ 0 → 0. |fbm| ≤ 2·Σ gain^i. Tests: one octave is the noise; the
// bound; two octaves = noise(p) + gain·noise(lacunarity·p).
double fbm(const glm::dvec3& p, const Permutation& perm, int octaves, double lacunarity = 2.0, double gain = 0.5);

// Lab7.T29 — a marble solid texture (噪声 + 映射): veins along x distorted by
// turbulence,
//     s = ½ (1 + sin(frequency·p.x + turbulence·fbm(p, perm, octaves)))
//     colour = mix(vein, base, s^0.5)   (linear RGB)
// with vein (0.18, 0.16, 0.20) and base (0.92, 0.90, 0.86).
// Tests: colour in [vein, base] per channel; turbulence 0 gives the plain stripes.
glm::vec3 marble(const glm::dvec3& p, const Permutation& perm, double frequency = 4.0, double turbulence = 6.0,
                 int octaves = 5);

}  // namespace rasterlab::lab7

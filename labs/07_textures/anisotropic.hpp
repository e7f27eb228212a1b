#pragma once
// Lab 7 — anisotropic filtering (各向异性过滤): the contract, third file
// (T10–T14). Conventions: textures.hpp. Bodies: labs/07_textures/anisotropic.cpp.
//
// 「纹理映射 › Anisotropic Filtering」: a mipmap answers SQUARE range queries, so
// where a pixel's footprint is long and thin (a floor seen at a grazing angle)
// λ follows the long side and the short side is blurred too: overblur. The
// fixes here, from cheapest to best:
//   ripmaps (T10, T11)            axis-aligned rectangles, from 4× storage
//   summed-area tables (T12, T13) any axis-aligned rectangle, exactly
//   EWA (T14)                     Heckbert's elliptical weighted average: the
//                                 footprint as an ellipse, in any orientation
#include <vector>

#include "07_textures/mipmap.hpp"

namespace rasterlab::lab7 {

// ============================================================================
// Lab7.T10, T11 — ripmaps
// ============================================================================

// level(i, j) is level 0 with the width halved i times and the height halved
// j times (each halving as in T6): nx = ⌊log2 W⌋ + 1 columns, ny = ⌊log2 H⌋ + 1 rows.
struct Ripmap {
    int nx = 0, ny = 0;
    std::vector<ImageF> levels;  // level(i, j) = levels[j·nx + i]
    const ImageF& level(int i, int j) const { return levels[static_cast<std::size_t>(j) * nx + i]; }
    std::size_t texels() const noexcept {
        std::size_t n = 0;
        for (const ImageF& l : levels) n += static_cast<std::size_t>(l.width()) * l.height();
        return n;
    }
};

// Lab7.T10 — build the ripmap.
// 「… › Ripmaps and summed area tables」: "长/宽/长和宽 各减半", "生成需要3倍的存储量".
// level(0, 0) = level0; level(i, 0) halves the width of level(i−1, 0) and
// level(i, j) halves the height of level(i, j−1), each with T6's area-weighted
// box along that one axis (odd sides included). The diagonal level(k, k) is
// the mip chain's level k (for square power-of-two textures: exactly).
// Storage: Σ 2⁻ⁱ⁻ʲ·WH → 4·WH, i.e. 3× EXTRA (the notes' "3倍"); a GPU's N×
// anisotropy keeps only |i − j| ≤ log2 N, which stores (4/3)(3 − 2^(1−k))·WH
// for k = log2 N and converges to the same 4× (the notes' "存储逐渐收敛到3倍").
// Empty or non-4-channel input: InputError naming "build_ripmap".
// Tests: level sizes of 8×4, 5×3 and 1×1 [extreme]; the diagonal equals
// build_mipmap's levels; the extra storage → 3 and the partial sums converge.
Ripmap build_ripmap(const ImageF& level0);

// Lab7.T11 — ripmap lookup.
// The footprint's axis-aligned extents in level-0 texels:
//     ρ_s = max(|du/dx|, |du/dy|)·W,   ρ_t = max(|dv/dx|, |dv/dy|)·H,
// λ_s = log2 ρ_s, λ_t = log2 ρ_t with T7b's edge rules (≤ 2⁻³² → kLodMin,
// non-finite → kLodMax), clamped to [0, nx−1] and [0, ny−1] (NaN → the top).
// Blend the four levels (⌊λ_s⌋ or ⌊λ_s⌋+1) × (⌊λ_t⌋ or ⌊λ_t⌋+1) (capped at the
// last index) with weights (1−f_s or f_s)·(1−f_t or f_t), f = λ − ⌊λ⌋, each a
// bilinear lookup (T4) at uv: "trilinear" in two level directions.
// Tests: an axis-aligned 4:1 footprint reads level (2, 0); equal extents read
// the mip level; a 45° footprint of the same area overblurs (reads a coarser
// level than its width needs) — the ripmap's known weakness.
Texel sample_ripmap(const Ripmap& rip, glm::dvec2 uv, const UvDerivatives& d, WrapMode wrap = {});

// ============================================================================
// Lab7.T12, T13 — summed-area tables
// ============================================================================

// I(i, j) = Σ_{x < i, y < j} (texel(x, y) − mean), for 0 ≤ i ≤ W, 0 ≤ j ≤ H,
// per channel, in DOUBLE, with I(0, ·) = I(·, 0) = 0.
struct SummedAreaTable {
    int width = 0, height = 0, channels = 0;
    glm::dvec4 mean{0.0};          // per channel (unused channels 0)
    std::vector<double> sum;       // sum[(j·(width+1) + i)·channels + c] = I(i, j)[c]
    double at(int i, int j, int c) const {
        return sum[(static_cast<std::size_t>(j) * (width + 1) + i) * channels + c];
    }
};

// Lab7.T12 — build the summed-area table of a texture with 1..4 channels.
// 「… › Ripmaps and summed area tables」: any axis-aligned rectangle's sum is
// four table values: Σ_{x0≤x<x1, y0≤y<y1} = I(x1,y1) − I(x0,y1) − I(x1,y0) + I(x0,y0).
// PRECISION: in float the table's last entries of a 4096² texture are ~1.7·10⁷,
// where one float ulp is 2: the average over one texel, a difference of four
// such numbers, would be noise. So (1) sums are double, (2) the per-channel
// mean (computed in double) is subtracted from every texel first, so the sums
// stay near 0 instead of growing with the area. Empty input or more than 4
// channels: InputError naming "build_sat".
// Tests: hand values on 3×2; the mean; a 4096² one-channel random texture:
// 1×1 and 3×3 boxes at the far corner equal the direct averages to 1e-9
// [extreme] (while a float table, computed in the test, is off by > 0.01).
SummedAreaTable build_sat(const ImageF& tex);

// Lab7.T13a — the average of the texture over a box in texel coordinates.
// The box [s0, s1] × [t0, t1] (continuous texel coordinates, texel (i, j) is
// [i, i+1] × [j, j+1]) may have fractional edges and may extend beyond the
// texture: the texture is the piecewise-constant (box / nearest) function of
// its texels, extended by `wrap`, and the result is its exact mean over the box.
// Fractional edges: I between integer points is bilinear (the integral of a
// constant texel is bilinear in its cell). Beyond the texture, per axis:
//   repeat  x = q·W + r (0 ≤ r < W):   I(x) = q·I(W) + I(r)
//   mirror  x = q·2W + r:  r ≤ W → 2q·I(W) + I(r),  else (2q+2)·I(W) − I(2W − r)
//   clamp   extrapolate the edge cell (the edge texel continues)
// (in 2D, apply the rule of each axis to each argument: I is separable in
// this sense). Adds the mean back. A box narrower than 1/1024 texel is
// widened to that around its centre; non-finite edges give the mean.
// Tests: integer boxes vs direct sums; a fractional box vs hand values; a box
// spanning 3.5 periods under repeat; mirror and clamp beyond the edge vs a
// direct sum over the extended texture.
glm::dvec4 sat_box_average(const SummedAreaTable& sat, double s0, double s1, double t0, double t1,
                           WrapMode wrap = {});

// Lab7.T13b — summed-area-table lookup (method "sat").
// Centre (s, t) = (wrap_uv(u)·W, wrap_uv(v)·H); half extents r_s = ρ_s/2,
// r_t = ρ_t/2 with ρ as in T11, each clamped to [½, W] (resp. [½, H]) (NaN or
// inf → W, H): at least one texel wide, at most twice the texture. Returns
// sat_box_average over [s − r_s, s + r_s] × [t − r_t, t + r_t] as a Texel.
// Tests: zero derivatives give the texel box around the point [extreme]; a
// footprint as large as the texture gives the mean; vs a direct average.
Texel sample_sat(const SummedAreaTable& sat, glm::dvec2 uv, const UvDerivatives& d, WrapMode wrap = {});

// ============================================================================
// Lab7.T14 — EWA (elliptical weighted average)
// ============================================================================

// Bounds of T14, stated so the cost per pixel is bounded.
inline constexpr double kEwaMaxAnisotropy = 8.0;  // major/minor semi-axis ratio is clamped to this
inline constexpr double kEwaAlpha = 2.0;          // Gaussian exp(−α·Q), Q = 1 on the ellipse's edge
inline constexpr int kEwaMaxTaps = 256;           // texels visited per lookup, never more

// Lab7.T14 — Heckbert's EWA on the mip chain (method "ewa").
// 「… › EWA filtering」: the pixel's footprint is an ELLIPSE in the texture;
// average the texels inside it with Gaussian weights ("多次查询求平均值").
//  1. J = [a b], a = (du/dx·W, dv/dx·H), b = (du/dy·W, dv/dy·H) (level-0
//     texels per pixel). The footprint is J·(unit disc): the ellipse
//     xᵀ S⁻¹ x ≤ 1 with S = J·Jᵀ. Non-finite derivatives: return the last
//     level's texel at uv (the mean).
//  2. Semi-axes σ₁ ≥ σ₂ = square roots of S's eigenvalues. If σ₁ > 8·σ₂, set
//     σ₂ = σ₁/8 (kEwaMaxAnisotropy) and rebuild S from its eigenvectors.
//  3. Level ℓ = ⌊log2 σ₂⌋ (σ₂ < 1 → 0): the level where the minor semi-axis
//     spans 1 to 2 texels. If ℓ > count − 1 the footprint covers the whole
//     texture: return the last level's texel (the mean; taps = 1). Scale S to
//     level-ℓ texels (÷ 4^ℓ): now σ₂ < 2 and σ₁ ≤ 8·σ₂ < 16.
//  4. Heckbert's reconstruction term: S' = S + I (a unit disc per texel, so
//     magnification gives a 1-texel Gaussian, never an empty ellipse).
//     Q(x) = xᵀ S'⁻¹ x, x = texel centre − (u·W_ℓ, v·H_ℓ) (uv wrapped, T2a).
//  5. Visit the texel centres with Q ≤ 1 row by row (per row the s-interval
//     from the quadratic), weight exp(−α·Q), fetch through wrap_texel, divide
//     by the weight sum. Taps: the ellipse has semi-axes < √257 and < √5
//     texels, so it holds at most π·√257·√5 + 2·(2·√257 + 1) < 180 centres
//     (area + two per row); the loop also stops at kEwaMaxTaps regardless.
// `taps`, when not null, receives the number of texels weighted.
// The lesson is in steps 1–5: the ellipse, its clamp, the level from the
// minor axis, Heckbert's +I, the weights exp(−α·Q) over Q ≤ 1. The arithmetic
// is yours: the eigen-decomposition (closed form, or S used as it is when
// unclamped), the order the texels are visited (rows, or the ellipse's
// bounding box), sums in float or double. The tests accept any result within
// 1e-5 of the weighted average computed in double over exactly the texels
// with Q ≤ 1 (values in [0, 1], at most ~45 taps there: a float sum errs by
// under 2·45·2⁻²⁴ ≈ 5.4e-6), a texel whose Q is within 1e-9 of 1 counting as
// in or out (rounding decides); a constant texture c must come back within
// 2·kEwaMaxTaps·2⁻²⁴·|c| (one rounding per tap in each of the two sums).
// Tests: zero derivatives → a 1-texel Gaussian (finite, between its texels)
// [extreme]; a constant texture comes back (to the rounding above); the tap
// count never exceeds kEwaMaxTaps over random and grazing (10⁴:1) footprints
// [extreme]; a 45° footprint is filtered along its own direction (unlike the
// ripmap); [hidden] level-0 footprints against a brute-force sum.
Texel sample_ewa(const MipChain& chain, glm::dvec2 uv, const UvDerivatives& d, WrapMode wrap = {},
                 int* taps = nullptr);

}  // namespace rasterlab::lab7

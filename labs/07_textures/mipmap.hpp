#pragma once
// Lab 7 — mipmaps: the contract, second file (T6–T9). Conventions: textures.hpp.
// Your bodies go in labs/07_textures/mipmap.cpp.
//
// 「纹理映射 › Texture Magnification - What if the texture is too large」 (that is
// texture MINIFICATION, 纹理缩小: see the errata): one pixel covers many texels,
// a point query aliases (摩尔纹 + 锯齿), and the answer is a RANGE query —
// the average of the texels under the pixel's footprint. A mipmap answers
// "fast, approximate, square" range queries from precomputed averages.
#include <array>
#include <cstddef>
#include <vector>

#include "07_textures/textures.hpp"

namespace rasterlab::lab7 {

// Level 0 is the texture; level k+1 is level k with each side halved.
struct MipChain {
    std::vector<ImageF> levels;
    int count() const noexcept { return static_cast<int>(levels.size()); }
    // Texels over all levels (the storage the notes count).
    std::size_t texels() const noexcept {
        std::size_t n = 0;
        for (const ImageF& l : levels) n += static_cast<std::size_t>(l.width()) * l.height();
        return n;
    }
};

// λ bounds of mip_level (T7b): what "no footprint" and "no idea" map to.
inline constexpr double kLodMin = -32.0;  // ρ ≤ 2⁻³² (zero derivatives): deep magnification
inline constexpr double kLodMax = 64.0;   // non-finite derivatives: coarser than any chain

// ============================================================================
// Lab7.T6 — mipmap generation
// ============================================================================

// Lab7.T6a — halve one axis (axis 0 = x, 1 = y) of a 4-channel image with the
// area-weighted box described under T6b; the other axis is unchanged. A side
// of 1 stays 1. Empty or non-4-channel input: InputError naming "halve_axis".
// Tests: hand values for sides 4, 3, 5 and 1 [extreme]; the mean is kept.
ImageF halve_axis(const ImageF& in, int axis);

// Lab7.T6b — the mip chain of a 4-channel texture.
// 「纹理映射 › mipmap」: "每一层把前一层高宽缩小一半", "生成Mipmap要多1/3的存储量".
// Sizes: level k+1 is max(1, ⌊W_k/2⌋) × max(1, ⌊H_k/2⌋) (OpenGL's rule), down
// to 1×1 inclusive; a W × H texture has ⌊log2 max(W, H)⌋ + 1 levels.
// Texels: the 2×2 box. For an even side each new texel is the mean of 2
// texels along it; for an ODD side W (new side n = ⌊W/2⌋, W = 2n+1) a plain
// 2×2 box would drop a column and shift the picture, so use the box of the
// exact area the new texel covers in uv: new texel i covers old texels
// [i·W/n, (i+1)·W/n), i.e. 3 old texels with weights
//     (n − i)/W,  n/W,  (i + 1)/W         (they sum to 1),
// which is the 2×2 box again when W is even (weights ½, ½). A side of 1 stays
// 1 (weight 1). Filter x, then y (separable: halve_axis twice), summing in double.
// Consequences the tests check: every level has the mean of level 0 (to
// float rounding); texel centres keep their uv; the chain of a 2ᵏ × 2ᵏ
// texture stores 1/3·(1 − 4⁻ᵏ) extra texels (→ 1/3, as the notes say), of a
// 1024 × 64 one about 1/3 too; level sizes of 8×8, 5×3, 300×200, 1×7 and
// 16×1 textures [extreme]; a 1×1 texture is a chain of one level [extreme].
// An empty texture or one without 4 channels is an InputError naming "build_mipmap".
MipChain build_mipmap(const ImageF& level0);

// ============================================================================
// Lab7.T7 — the level D from screen-space derivatives
// ============================================================================

// Lab7.T7a — derivatives over a 2×2 pixel quad.
// 「纹理映射 › mipmap › 计算Mipmap层级D」: "通过待求像素和其邻居来求在纹理上纹素的范围".
// GPUs shade pixels in 2×2 quads and take differences between neighbours.
// `uv` are the uv of the quad's pixels (x, y), (x+1, y), (x, y+1), (x+1, y+1)
// in that order. Coarse derivatives (one value for the whole quad, as
// OpenGL's dFdxCoarse / dFdyCoarse): dx = uv[1] − uv[0], dy = uv[2] − uv[0].
// Non-finite uv give non-finite derivatives (T7b deals with them).
// Tests: an affine uv(x, y) gives its exact gradient; on the tilted plane the
// quad derivatives match the analytic ones to first order.
UvDerivatives quad_derivatives(const std::array<glm::dvec2, 4>& uv);

// Lab7.T7b — the level of detail λ (the notes' D) for a width × height level 0.
// OpenGL 4.6 §8.14.1, the isotropic approximation:
//     ρ = max( |(du/dx·W, dv/dx·H)|, |(du/dy·W, dv/dy·H)| ),   λ = log2 ρ,
// ρ = the LARGER of the two footprint lengths in level-0 texels, so a pixel
// covering L × L texels gets λ = log2 L (the notes' "在 log₂L 层查询").
// λ < 0 is magnification. Edge cases, all defined: ρ ≤ 2⁻³² (zero derivatives)
// → kLodMin; ρ not finite (inf/NaN derivatives) → kLodMax. λ is NOT clamped to
// the chain here: the lookups (T8, T9) clamp.
// Tests: hand values (one texel per pixel → 0, 4 → 2, a 2:1 stretch → the
// longer side); the plane's λ grows by 1 each time the distance doubles;
// zero and NaN derivatives [extreme].
double mip_level(const UvDerivatives& d, int width, int height);

// ============================================================================
// Lab7.T8, T9 — lookups
// ============================================================================

// Lab7.T8 — nearest-level lookup (OpenGL's LINEAR_MIPMAP_NEAREST; method "mip-nearest").
// d = clamp(λ, 0, count − 1) (a NaN λ counts as count − 1), level ℓ = ⌊d + ½⌋,
// then bilinear (T4) in level ℓ at the same uv. (The notes' "查询对应的某一个纹素"
// is the nearest texel of level ℓ; bilinear inside the level avoids blocky
// magnified texels and is what GPUs pair with a nearest level.)
// λ above the top level is clamped to the 1×1 level [extreme]; an empty chain → 0.
// Tests: λ = 0, 1.4, 1.6 pick levels 0, 1, 2; λ = 100 gives the texture's mean.
Texel sample_mip_nearest(const MipChain& chain, glm::dvec2 uv, double lambda, WrapMode wrap = {});

// Lab7.T9 — trilinear (三线性插值).
// 「纹理映射 › mipmap」: "分别在 floor(D) 和 ceil(D) 上做 Bilinear Interpolation
// 取颜色值之后再插值". d = clamp(λ, 0, count − 1) (NaN → count − 1),
// d0 = ⌊d⌋, d1 = min(d0 + 1, count − 1), f = d − d0:
//     result = lerp(f, bilinear(level d0), bilinear(level d1)).
// Continuous in λ (no seams where the level changes, unlike T8).
// Tests: against hand values on a 4×4 texture's chain; λ integral equals
// bilinear in that level; λ < 0 is level 0; λ = 100 the mean [extreme].
Texel sample_trilinear(const MipChain& chain, glm::dvec2 uv, double lambda, WrapMode wrap = {});

}  // namespace rasterlab::lab7

#pragma once
// Lab 7 — texture mapping (纹理映射), part 1: the contract, first file of three.
//
//   textures.hpp    (this file) perspective-correct interpolation, wrap modes,
//                   magnification filters: nearest, bilinear, bicubic   T1–T5
//   mipmap.hpp      the mip chain, the level D from derivatives, nearest-level
//                   and trilinear lookups                                T6–T9
//   anisotropic.hpp ripmaps, summed-area tables, EWA                     T10–T14
//
// Part 2, texture applications (Application of Texture), four more headers:
//   envmap.hpp      lat-long and cube environment maps, seamless cube
//                   filtering, reflection                                T15–T19
//   bump.hpp        tangent frame from uv, robust basis, normal, bump and
//                   displacement mapping                                 T20–T25
//   perlin.hpp      improved Perlin noise, fBm, marble                   T26–T29
//   ao.hpp          ambient occlusion: rays, AO at a point, the bake     T30–T33
//   (surface_shader.hpp, given: applies them per pixel over Lab 6's shading)
//
// Every function below is yours to write in labs/07_textures/textures.cpp; each
// opens with its contract, the notes' section 「chapter › heading」, a task tag
// `Lab7.Tn` (the handouts docs/labs/07-textures.md, T1-T14, and
// docs/labs/07-textures-part2.md, T15-T33, use the same tags) and what the tests check. filters.hpp (the method table) and texture_shader.hpp (the
// renderer glue) call your functions; you read them, you do not edit them.
//
// Conventions of the whole lab (docs/conventions.md, "Texture coordinates")
//   * A texture is an ImageF with 4 channels, LINEAR RGBA (sRGB base-colour
//     files are decoded on load: texture_from_srgb8 below). Row 0 is the bottom
//     row, and uv (0,0) is the bottom-left corner, v up: no flip anywhere.
//   * Texel (i, j) of a W × H texture covers u ∈ [i/W, (i+1)/W], v ∈ [j/H, (j+1)/H];
//     its CENTRE is at texel coordinates (i + ½, j + ½), where texel
//     coordinates are (s, t) = (u·W, v·H). So texel centres sit at half-integers
//     and uv (0,0) is the texture's corner, not a texel centre (OpenGL's rule).
//   * uv are double here (the renderer interpolates in double). A non-finite
//     u or v (NaN, ±inf) is treated as 0 by wrap_uv (T2): every sampler then
//     returns a defined colour, never NaN.
//   * Derivatives d(uv)/dx, d(uv)/dy are in uv units per screen pixel.
#include <array>

#include <glm/glm.hpp>

#include "rasterlab/image.hpp"
#include "rasterlab/scene.hpp"  // Wrap (repeat, clamp_to_edge, mirrored_repeat), glTF's sampler modes

namespace rasterlab::lab7 {

using Texel = glm::vec4;

// The wrap mode of each texture axis (glTF's wrapS / wrapT).
struct WrapMode {
    Wrap s = Wrap::repeat, t = Wrap::repeat;
};

// d(uv)/dx and d(uv)/dy at a pixel: how far uv moves for one pixel step right / up.
struct UvDerivatives {
    glm::dvec2 dx{0.0}, dy{0.0};
};

// Given (not a task): a 4-channel linear texture from an RGBA8 sRGB image
// (a scene's TextureImage::pixels): colour channels sRGB-decoded, alpha / 255.
ImageF texture_from_srgb8(const Image8& srgb);
// Given: texel (i, j) of a 4-channel texture, indices already wrapped.
inline Texel fetch(const ImageF& tex, int i, int j) {
    const float* p = tex.pixel(i, j);
    return {p[0], p[1], p[2], p[3]};
}

// ============================================================================
// Lab7.T1 — perspective-correct interpolation
// ============================================================================

// Lab7.T1 — the weights that interpolate an attribute correctly under perspective.
// 「纹理映射 › Barycentric Coordinates」: "重心坐标在投影变换后不一定一样 … 在空间中
// 做插值". The screen-space barycentric coordinates λ (Lab3.T7 on the projected
// triangle) are NOT the triangle's own barycentric coordinates: projection
// does not preserve ratios along a line. But attr/w and 1/w ARE affine in
// screen space, so interpolate those with λ and divide:
//     weight_k = λ_k·inv_w_k / Σ_j λ_j·inv_w_j,   attr = Σ_k weight_k·attr_k.
// `inv_w` holds 1/w of the three vertices (ScreenVertex::inv_w, > 0 after
// clipping). Returns the weights (they sum to 1). When the denominator is not
// a positive finite number (a degenerate input; never after Lab 3's clipper),
// returns λ unchanged — defined, no NaN.
// Tests: equal w gives λ back; a tilted plane's uv from these weights matches
// the uv of the 3D point the pixel centre sees (a ray cast) to 1e-9, while
// screen-space λ is off by a stated amount; weights sum to 1 [extreme: zero w].
glm::dvec3 perspective_weights(const glm::dvec3& screen_bary, const glm::dvec3& inv_w);

// ============================================================================
// Lab7.T2 — wrap modes
// ============================================================================

// Lab7.T2a — bring one texture coordinate into the range the texture covers.
// 「纹理映射」: "UV ∈ [0,1]²" and "一张纹理可以使用多次 … tilable": outside [0,1]
// the wrap mode decides what is seen.
//   repeat           u − floor(u)                ∈ [0, 1)   (may round up to 1.0
//                                                            for tiny negative u)
//   mirrored_repeat  m = u − 2·floor(u/2) ∈ [0, 2); m ≤ 1 ? m : 2 − m   ∈ [0, 1]
//   clamp_to_edge    clamp(u, 0, 1)
// Non-finite u (NaN, ±inf) → 0, in every mode.
// Done in double, BEFORE scaling by the texture size, so u = 10⁶ + f samples
// exactly like f (the subtraction u − floor(u) is exact in double).
// Tests: hand values for each mode; u = 10⁶ + 0.3 vs 0.3 to 1e-9 [extreme];
// NaN/±inf give 0 [extreme].
double wrap_uv(double u, Wrap mode);

// Lab7.T2b — an integer texel index i brought into 0 .. n−1 (n ≥ 1).
//   repeat           i mod n (the non-negative remainder: −1 → n−1)
//   mirrored_repeat  period 2n: m = i mod 2n; m < n ? m : 2n − 1 − m
//                    (so −1 → 0, n → n−1: the edge texel repeats at the mirror)
//   clamp_to_edge    clamp(i, 0, n − 1)
// Bilinear, bicubic and the area filters fetch neighbours of a wrapped centre
// with it. Must not overflow for any int i (use 64-bit arithmetic inside).
// Tests: hand tables for n = 1, 4, 5 in each mode, i from −12 to 12 and
// INT_MIN / INT_MAX [extreme].
int wrap_texel(int i, int n, Wrap mode);

// ============================================================================
// Lab7.T3 — T5: magnification filters (纹理放大)
// ============================================================================

// Lab7.T3 — nearest (找最近的点).
// 「纹理映射 › Texture Magnification › Nearest」: the texel whose square contains
// the point: (u, v) → wrap_uv each (T2a) → i = floor(u·W), j = floor(v·H)
// → wrap_texel each (T2b; turns i = W from u = 1.0 into the right texel).
// An empty texture gives (0,0,0,0).
// Tests: each texel's centre and corners-inside give that texel; a 1×1 and a
// 1×N texture [extreme]; repeat/mirror/clamp at u = −0.1, 1.1.
Texel sample_nearest(const ImageF& tex, glm::dvec2 uv, WrapMode wrap = {});

// Lab7.T4 — bilinear (双线性插值).
// 「纹理映射 › Texture Magnification › Bilinear」: the four texel centres around
// the point, interpolated with lerp(x, v0, v1) = v0 + x(v1 − v0) first
// horizontally, then vertically. With u, v wrapped (T2a):
//     s = u·W − ½,  i0 = floor(s),  a = s − i0   (texel centres at half-integers!)
//     t = v·H − ½,  j0 = floor(t),  b = t − j0
//     u0 = lerp(a, T(i0,j0),   T(i0+1,j0))     (indices through wrap_texel, T2b)
//     u1 = lerp(a, T(i0,j0+1), T(i0+1,j0+1))
//     result = lerp(b, u0, u1)
// At a texel centre the result is that texel exactly; along u it is piecewise
// linear between centres. Empty texture → 0.
// Tests: hand values on a 2×2 texture; exact at texel centres; a linear ramp is
// reproduced exactly between centres; edges under each wrap mode (clamp gives
// the edge texel in the outer half texel, repeat blends with the far edge);
// extreme magnification (10⁴ pixels per texel) stays between its texels [extreme].
Texel sample_bilinear(const ImageF& tex, glm::dvec2 uv, WrapMode wrap = {});

// Lab7.T5a — the cubic kernel of the bicubic filter: Catmull-Rom, i.e. Keys'
// cubic convolution with a = −½:
//   k(x) = 1.5|x|³ − 2.5|x|² + 1               for |x| ≤ 1
//        = −0.5|x|³ + 2.5|x|² − 4|x| + 2       for 1 < |x| < 2,   0 beyond.
// Why this kernel: it INTERPOLATES (k(0) = 1, k(±1) = k(±2) = 0, so at texel
// centres the texel value comes back, like nearest and bilinear: a magnified
// texture is not blurred), it is C¹, its weights sum to 1, and it reproduces
// polynomials up to degree 2 (Keys 1981: third-order accurate, the only a that
// is). The price: negative lobes (min k = −2/27 at |x| = 4/3), so it rings at
// steps: next to a step of height h it overshoots by up to 2/27·h ≈ 0.074·h on
// each side (the result is not clamped, see T5). A cubic B-spline (Mitchell–Netravali B = 1, C = 0)
// never overshoots but blurs and does not interpolate.
double catmull_rom(double x);

// Lab7.T5b — bicubic (双向三次插值) over 16 texels.
// 「纹理映射 › Texture Magnification › Bicubic」: "周围16个点做三次插值".
// With s, t, i0 = floor(s), j0 = floor(t), a, b as in T4, the 4 × 4 texels
// i0−1 .. i0+2, j0−1 .. j0+2 (wrapped, T2b) weighted separably by
// catmull_rom(a + 1), catmull_rom(a), catmull_rom(1 − a), catmull_rom(2 − a)
// along s (and the same with b along t).
// The result is NOT clamped: it may
// leave the range [min, max] of the 16 texels by the kernel's negative lobes:
// next to a single step by 2/27 of it; in the worst case (a = b = ½, where
// Σ|weights| = 1.25 per axis) by (1.25² − 1)/2 = 0.28125·(max − min). So
// with texels in [0,1] it can be slightly negative or above 1; never NaN.
// Empty texture → 0.
// Tests: exact at texel centres; reproduces a quadratic ramp exactly (bilinear
// does not); the overshoot at a unit step equals the kernel's analytic value;
// weights sum to 1 (a constant texture is returned exactly).
Texel sample_bicubic(const ImageF& tex, glm::dvec2 uv, WrapMode wrap = {});

}  // namespace rasterlab::lab7

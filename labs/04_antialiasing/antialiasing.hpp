#pragma once
// Lab 4 — antialiasing (反走样 / 抗锯齿方法): the contract of the METHODS half.
// (The sampling-theory half — spectra, filtering, the convolution theorem — is
// labs/04_antialiasing/sampling.hpp.)
//
// Read this file top to bottom: every function below is yours to write in
// labs/04_antialiasing/antialiasing.cpp. Each opens with its contract, the
// section of the lecture notes it follows (「chapter › heading」), a task tag
// `Lab4.Tn` (the handout docs/labs/04-antialiasing.md uses the same tags) and
// what the tests check.
//
// Where your functions sit (labs/04_antialiasing/sample_draw.hpp runs them):
//
//   Lab 3's front end (clip, snap, setup, binning) ─▶ per tile, per triangle:
//     for each sample s of the pattern (T1): T2 cover_sample ─▶ a coverage mask
//     per sample ─▶ shade once per pixel (MSAA) or once per sample (SSAA) ─▶
//     colour per sample in a tile-sized sample buffer ─▶ T3 resolve ─▶ pixel.
//   On the finished image: T4 fxaa.  Over frames: T5 halton / taa_accumulate.
//   The reference every method is measured against: T6 pixel_coverage.
//
// Conventions (as in Lab 3): screen y grows UPWARD, pixel (x, y) has its centre
// at (x + 0.5, y + 0.5), positions are fixed point with 8 sub-pixel bits
// (1 pixel = 256 units). A sample OFFSET is measured from the pixel centre in
// those units, so a sample sits at ((x + 0.5)·256 + off.x, (y + 0.5)·256 + off.y)
// and whether it is covered is still decided exactly, in integers.
#include <algorithm>
#include <array>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "03_rasterization/rasterization.hpp"
#include "rasterlab/framebuffer.hpp"
#include "rasterlab/image.hpp"

namespace rasterlab::lab4 {

using lab3::FixedVec2;
using lab3::TriangleSetup;
using Vec2 = glm::dvec2;

// ============================================================================
// Lab4.T1 — sample patterns (超采样 / 多重采样的采样点)
// ============================================================================

inline constexpr int kMaxSamples = 16;
// Offsets stay within half a pixel of the centre: |off.x|, |off.y| ≤ 128.
inline constexpr std::int64_t kMaxSampleOffset = 128;

// S sample positions per pixel, as offsets from the pixel centre in 1/256 px.
// offset[0 .. count) are used; count is 1..kMaxSamples.
struct SamplePattern {
    std::array<FixedVec2, kMaxSamples> offset{};
    int count = 1;  // default: one sample at the centre (no antialiasing)
};

// The largest |offset| component of a pattern (what the binning must allow for).
inline std::int64_t max_offset(const SamplePattern& p) {
    std::int64_t m = 0;
    for (int s = 0; s < p.count; ++s) {
        const FixedVec2& o = p.offset[static_cast<std::size_t>(s)];
        m = std::max({m, o.x < 0 ? -o.x : o.x, o.y < 0 ? -o.y : o.y});
    }
    return m;
}

// Lab4.T1a — the n × n ordered grid (SSAA 2×2, 4×4).
// 「抗锯齿方法 › SSAA」: "4x ssaa, 先渲染到4x的buffer上，然后每4个像素采样后取平均值"
// — rendering at n× the resolution and averaging n×n pixels is the same as n×n
// samples per pixel at the centres of the n×n sub-pixels: sample (i, j),
// i, j = 0..n−1, at offset ((i + 0.5)/n − 0.5, (j + 0.5)/n − 0.5) pixels, i.e.
// ((2i + 1 − n)·128/n, (2j + 1 − n)·128/n) units, listed row by row from the
// bottom (index s = j·n + i). n must be 1, 2 or 4 (exact in 1/256 px; at most
// kMaxSamples); any other n is an InputError naming "ordered_grid".
// Tests: n = 1 is the centre; n = 2 gives (±64, ±64); n = 4 gives ±32, ±96 in
// that order; the samples are distinct and their mean is the centre; n = 3 throws.
SamplePattern ordered_grid(int n);

// Lab4.T1b — the 4-sample rotated grid (RGSS).
// The 2×2 grid rotated by atan(1/2) (and scaled by √5/2) so that no two samples
// share a row or a column: every horizontal and every vertical edge then meets
// 4 distinct sample rows/columns, and a near-vertical edge gets 5 levels of
// coverage instead of the ordered grid's 3. In 1/256 px, in this order:
//   (32, 96), (−96, 32), (−32, −96), (96, −32)   [= (1/8, 3/8) turned by 90° steps].
// Tests: the values; four distinct x and four distinct y.
SamplePattern rotated_grid_4();

// Lab4.T1c — the standard 4× MSAA pattern (Vulkan's / Direct3D's standard
// sample locations for 4 samples: (0.375, 0.125), (0.875, 0.375),
// (0.125, 0.625), (0.625, 0.875) in a pixel whose y grows DOWN). In this lab's
// y-up offsets from the centre, in that order:
//   (−32, 96), (96, 32), (−96, −32), (32, −96).
// (It is also a rotated grid: the mirror image of T1b's.)
// Tests: the values; the mean is the centre; no shared row or column.
SamplePattern msaa4_pattern();

// ============================================================================
// Lab4.T2 — coverage per sample (多重采样: Coverage sample)
// ============================================================================

// Lab4.T2 — which pixels of `tile` have sample offset `off` inside triangle t.
// 「抗锯齿方法 › MSAA」: "判断一个三角形是否被像素覆盖的时候会计算多个覆盖样本".
// Build it on Lab 3: the sample of pixel (x, y) at centre + off is inside t
// exactly when the pixel CENTRE is inside t moved by −off. So: the setup of
// the translated triangle (vertices v − off; the edge coefficients a, b and the
// top-left flags do not change, c becomes c + a·off.x + b·off.y — or simply
// setup_triangle on the moved vertices, T5), then cover_tile (T6) on it. Same
// output as cover_tile: out.tile = tile, one bit per pixel, the returned count
// = bits set. The top-left rule applies at the sample positions, so two
// triangles sharing an edge own every sample on it exactly once.
// |off.x|, |off.y| ≤ kMaxSampleOffset. off = (0, 0) gives cover_tile exactly.
// Tests: off = 0 equals cover_tile; against a brute-force exact test of every
// sample position (128-bit integers); shared edges through sample positions
// own each sample once [extreme]; a triangle smaller than the sample spacing
// [extreme].
int cover_sample(const TriangleSetup& t, FixedVec2 off, const PixelRect& tile, CoverageMask& out);

// ============================================================================
// Lab4.T3 — the resolve (每个像素的颜色 = 各个采样点颜色的均值)
// ============================================================================

// Lab4.T3 — the pixel colour from its sample colours: the plain average (a box
// filter over the pixel) of all four channels. 「抗锯齿方法 › MSAA」:
// "将该像素颜色定义为各个采样点颜色的均值". `samples` holds 1..kMaxSamples colours.
// Per channel: the mean μ = (Σ sᵢ)/n. The lesson is the average itself (every
// sample weighs 1/n); how you add is yours — in float or double, in any order,
// dividing by n or multiplying by 1/n. The tests accept any result within
//   |r − μ| ≤ 2⁻¹⁹ · (Σ |sᵢ|)/n        (kResolveTolerance below)
// of the exact mean: that is 32 float roundings (u = 2⁻²⁴) of the samples'
// size, and a float sum of n ≤ 16 samples in any order errs by at most
// (n − 1)·u·Σ|sᵢ|, the division or the reciprocal by 2u more — under 18u. The
// mistakes the tests look for (a sample dropped, a wrong divisor, a coverage
// fraction instead of a colour per sample) are off by orders of magnitude more. (The reference sums in double in index order and divides once, which
// gives equal samples back exactly; the engine's fast path reproduces the
// reference's bits, tests/engine, and never runs in a build of your code.)
// Tests: constants stay constant; the average of known values; random samples
// against the exact mean; the "black edge" test — two abutting triangles of one
// colour over another colour leave no seam (which they would if coverage
// fractions were averaged without a colour per sample).
glm::vec4 resolve(std::span<const glm::vec4> samples);

// The resolve's stated tolerance, relative to the mean of |sᵢ| (see above).
inline constexpr double kResolveTolerance = 0x1p-19;

// ============================================================================
// Lab4.T4 — FXAA (Fast Approximate AA), a post-process on the final image
// ============================================================================

struct FxaaSettings {
    // Skip a pixel when the luma range of it and its 4 neighbours is below
    // max(edge_threshold_min, edge_threshold · the largest of those lumas).
    float edge_threshold = 0.166f;
    float edge_threshold_min = 0.0833f;
    // Strength of the sub-pixel blend (0 = off, 1 = softest).
    float subpix = 0.75f;
    // Steps of the search along the edge, in pixels each (at most 12 used): the
    // reference's walk; their sum is the search's reach (how you walk within
    // it is yours, see T4).
    int search_steps = 8;
    std::array<int, 12> step{1, 1, 1, 1, 1, 2, 2, 2, 2, 4, 8, 8};
};

// The presets this lab documents (the numbers are FXAA 3.11's defaults; the
// search is on whole pixels, so its fractional step sizes are rounded up).
inline FxaaSettings fxaa_preset_fast() {  // like FXAA 3.11 quality preset 10
    FxaaSettings s;
    s.edge_threshold = 0.25f;
    s.edge_threshold_min = 0.0833f;
    s.search_steps = 3;
    s.step = {2, 3, 12, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    return s;
}
inline FxaaSettings fxaa_preset_default() { return FxaaSettings{}; }  // like preset 29 / 39
inline FxaaSettings fxaa_preset_extreme() {  // like preset 39: 12 single-pixel steps
    FxaaSettings s;
    s.edge_threshold = 0.125f;
    s.edge_threshold_min = 0.0625f;
    s.search_steps = 12;
    s.step = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1};
    return s;
}

// The luma the reference's FXAA works on: 0.299 R + 0.587 G + 0.114 B of the
// stored (linear) values. (Given, not a task; T4's R1 allows other weights.)
inline float fxaa_luma(const float* rgba) { return 0.299f * rgba[0] + 0.587f * rgba[1] + 0.114f * rgba[2]; }

// Lab4.T4 — FXAA on an RGBA float image; returns a new image of the same size.
// 「抗锯齿方法 › FXAA」: "先得到带锯齿的图片，然后找到锯齿边界，替换带锯齿的边界".
// What the lesson needs, and the tests check (neighbours outside the image are
// the nearest edge pixel, i.e. coordinates clamped; read `in` only):
//  R1. A luma Y = w_r·R + w_g·G + w_b·B with positive weights summing to 1
//      (fxaa_luma's Rec. 601 weights, or Rec. 709's 0.2126, 0.7152, 0.0722).
//  R2. Not an edge — the luma range of M and its neighbours N (y+1), S (y−1),
//      E (x+1), W (x−1) is below max(edge_threshold_min, edge_threshold · their
//      largest luma) — means output = input, bit for bit (a copy).
//  R3. An edge pixel becomes M + t·(P − M), all four channels, towards ONE of
//      N, S, E, W (the pixel across the edge), with 0 ≤ t ≤ max(½, subpix).
//  R4. The edge blend depends on where M sits along the edge: about ½ next to
//      the end of a staircase step, falling to 0 in the middle of a span; only
//      the side of the edge the step belongs to is blended (the pixel beyond
//      the step's end, on the other side, gets no edge blend); an edge that
//      runs straight through the whole search both ways is not aliased, so
//      with subpix = 0 it is unchanged.
//  R5. On the lab's scenes the error against exact coverage falls.
// The bits are yours: the luma weights (within R1), the direction estimate,
// the tie rules, the search's steps and end test (Σ step[0 .. search_steps)
// is its reach; single pixels, these steps or FXAA 3.11's are all fine), the
// sub-pixel curve and how the blend is written. The tests use properties and
// the exact-coverage reference, never this reference's pixel values.
// The reference, FXAA 3.11's quality path on whole pixels, does this per pixel:
//  1. lumas (fxaa_luma) of M, N, S, E, W; range = max − min. range <
//     max(edge_threshold_min, edge_threshold·max) → not an edge: output = input.
//  2. Direction, with the corner lumas NE, NW, SE, SW (FXAA 3.11's weights):
//       vert = |¼NW − ½N + ¼NE| + |½W − M + ½E| + |¼SW − ½S + ¼SE|
//       horz = |¼NW − ½W + ¼SW| + |½N − M + ½S| + |¼NE − ½E + ¼SE|
//     horizontal edge ⇔ horz ≥ vert (the luma changes across rows: blend
//     vertically, search along x); otherwise vertical (blend along x, search along y).
//  3. The side: the neighbour across the edge with the larger |luma − M|
//     (N or S for a horizontal edge, E or W for a vertical one; ties → N / E).
//     gradient = that |difference|, local = (M + its luma) / 2.
//  4. The search: on the line between M and that neighbour, walk both ways
//     along the edge by step[0], step[1], … (at most search_steps steps); at
//     each position the luma is the mean of the two pixels astride the line.
//     A direction stops when |that luma − local| ≥ gradient/4 or at a
//     non-finite luma. d_neg, d_pos = the distances reached.
//  5. Edge blend: with d = min(d_neg, d_pos), the end nearer M must have its
//     luma on the other side of `local` from M (else 0): off_edge = 0.5 − d/(d_neg + d_pos).
//  6. Sub-pixel blend: L = (2(N + S + E + W) + NE + NW + SE + SW)/12,
//     t = clamp(|L − M| / range, 0, 1), off_sub = (t²(3 − 2t))² · subpix.
//  7. Output = M + max(off_edge, off_sub) · (neighbour − M), all four channels
//     (a bilinear fetch moved that far towards the chosen neighbour).
// NaN and ±∞ (stated behaviour, required): a pixel whose 3×3 neighbourhood
// holds a non-finite luma is copied unchanged; non-finite lumas end a search.
// So a NaN pixel stays NaN, no finite pixel becomes non-finite, and nothing
// throws. The image must have 4 channels (else an InputError naming "fxaa").
// Tests: a constant image is unchanged; with subpix = 0 straight vertical and
// horizontal step edges are unchanged (they are not aliased; the sub-pixel
// blend alone softens them a little); at a hand-made staircase corner the
// blend has R3's and R4's shape (strong at the step's end, weaker along the
// edge, none beyond the end); a long staircase (a line of slope 1/8) and the
// test scenes move towards the exact coverage; NaN pixels stay put and do not
// spread [extreme]; 1×1 and 1×N images [extreme].
ImageF fxaa(const ImageF& in, const FxaaSettings& settings = FxaaSettings{});

// ============================================================================
// Lab4.T5 — TAA (Temporal AA): jitter + history
// ============================================================================

// Lab4.T5a — the radical inverse of `index` in base `base` (Halton sequence):
// write index in base b, mirror the digits behind the point:
// index = Σ d_k b^k → Σ d_k b^(−k−1). halton(0, b) = 0; halton(1, 2) = 1/2,
// halton(2, 2) = 1/4, halton(3, 2) = 3/4, halton(1, 3) = 1/3, halton(2, 3) = 2/3,
// halton(3, 3) = 1/9. index ≥ 0, base ≥ 2 (else an InputError naming "halton").
// Tests: those values; the first b^k values are a permutation of {i/b^k}.
double halton(int index, int base);

// Lab4.T5b — the sub-pixel jitter of TAA frame `frame` (0, 1, …):
// 「抗锯齿方法 › TAA」: "静态场景，相邻两帧同一像素用不同的位置来sample".
// Halton(2, 3) from index frame + 1 (index 0 would put every sequence at 0):
// (h2, h3) = (halton(frame + 1, 2), halton(frame + 1, 3)) ∈ (0, 1)², as an
// offset from the pixel centre in 1/256 px:
//   off = (floor((h2 − 0.5)·256 + 0.5), floor((h3 − 0.5)·256 + 0.5)).
// Tests: frame 0 → (0, −43) (h = 1/2, 1/3); frame 1 → (−64, 43); all within ±128.
FixedVec2 taa_jitter(int frame);

// Lab4.T5c — history accumulation for a STATIC scene (no motion, so no
// reprojection and no history rejection are needed). `history` holds the
// blended result of the previous frames; `current` is frame number `frame`
// (0, 1, …) rendered with taa_jitter(frame). Blend every channel:
//   history = history + w · (current − history),  w = max(1/(frame + 1), alpha_min)
// so frame 0 copies current, and with alpha_min = 0 history is the running
// mean of all frames so far (TAA = MSAA's samples spread over time, 把MSAA的
// Sampling分布在时间上). alpha_min > 0 is the exponential moving average real
// TAA uses (it forgets, which a moving scene needs). Sizes must match, else an
// InputError naming "taa_accumulate".
// Tests: frame 0 = current; the mean of N constant frames is exact; the
// running mean equals the N-sample average of the jittered renders; the error
// against the reference falls from 1 to 32 frames.
void taa_accumulate(ImageF& history, const ImageF& current, int frame, float alpha_min = 0.0f);

// ============================================================================
// Lab4.T6 — the reference: exact area coverage (像素内各颜色的均值)
// ============================================================================

// Lab4.T6 — the fraction of pixel (x, y)'s square [x, x+1] × [y, y+1] that
// triangle (a, b, c) covers (positions in pixels, either winding): clip the
// triangle against the four sides of the square (Sutherland–Hodgman, as in
// Lab3.T1 but against x ≥ x0, x ≤ x0 + 1, y ≥ y0, y ≤ y0 + 1), then the area
// of the clipped polygon by the shoelace formula, |Σ (x_i y_{i+1} − x_{i+1} y_i)| / 2.
// 「抗锯齿方法」: "最理想的状态：像素的颜色为该像素内各颜色的均值" — a box filter
// over the pixel, which every method below approximates. Result in [0, 1]; a
// zero-area triangle gives 0.
// Tests: a pixel inside → 1, outside → 0; a diagonal half → 0.5; hand-computed
// partial areas; the coverages of a triangulated square sum to its area per
// pixel; a triangle much smaller than a pixel → its own area [extreme].
double pixel_coverage(const std::array<Vec2, 3>& tri, int x, int y);

}  // namespace rasterlab::lab4

#pragma once
// Lab 5 — visibility (可见性/遮挡): the contract.
//
// Read this file top to bottom: it is the whole task. Every function below is
// yours to write in labs/05_visibility/visibility.cpp; each opens with
//   * its contract (inputs, outputs, edge cases),
//   * the section of the lecture notes it follows (「chapter › heading」),
//   * a task tag `Lab5.Tn` (the handout docs/labs/05-visibility.md and the
//     TODOs in visibility.cpp use the same tags — grep for them),
//   * what the tests check.
//
// Where your functions sit in a frame (Lab 4's sample renderer runs it, with
// ZBuffer below as its depth policy; labs/05_visibility/renderer.hpp):
//
//   per emitted triangle (Lab 3's front end) ──T2 depth_plane──▶ DepthPlane
//   per tile, per triangle in submission order, per sample s:
//     cover_tile (Lab 3/4) ─▶ coverage mask ─T3 depth_test_tile─▶ mask of the
//     samples that are nearer than what is stored (and the new depths stored)
//     ─▶ shading and colour writes for the bits that are left.
//   T1 window_depth / depth_less: what is stored and how it is compared.
//   T4 painter_order: the alternative without a depth buffer, and why it fails.
//   T5 depth_code: the depth-precision study (precision.hpp runs it).
//
// The stored-depth convention (docs/conventions.md, "Depth buffer"):
//   Lab 2 maps the near plane to NDC z = +1 and the far plane to −1 (the
//   notes' M_persp), so a LARGER NDC z is NEARER. The notes' z-buffer section
//   switches convention: "z总是正的, 越小越近" (smaller is nearer). This lab
//   stores the WINDOW DEPTH
//       d = (1 − z_ndc) / 2   ∈ [0, 1],   near plane → 0, far plane → 1,
//   clears the buffer to 1 (the far plane) and keeps a sample when its d is
//   LESS than the stored one — exactly OpenGL's defaults (glDepthRange(0, 1),
//   glClearDepth(1), GL_LESS) and the llvmpipe benchmark's. Feeding NDC z
//   straight into a LESS test keeps the FARTHEST surface: the "flipped image"
//   GAMES101 users meet.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "03_rasterization/rasterization.hpp"  // TriangleSetup, ScreenVertex, FixedVec2
#include "rasterlab/framebuffer.hpp"           // CoverageMask, PixelRect

namespace rasterlab::lab5 {

// The value a depth buffer is cleared to: the far plane.
inline constexpr float kDepthClear = 1.0f;

// ============================================================================
// Lab5.T1 — the stored depth and the depth test
// ============================================================================

// Lab5.T1 — window depth from NDC z.
// 「可见性/遮挡 › Z-Buffer」 ("z总是正的, 越小越近") together with
// 「Projection (投影) 变换 › 透视投影」 (near → NDC z = +1, far → −1):
//   d = (1 − z_ndc) / 2, so the near plane gives 0, the far plane 1, and d
//   grows with the distance from the camera (it is a hyperbola in the view
//   distance, not linear). No clamping here (the test clamps).
// Tests: near → 0, far → 1, the centre of the NDC cube → 0.5; monotone
// decreasing in z_ndc; for points in view space equal to OpenGL's window depth
// computed with glm::perspective (near → −1 there) and (z_gl + 1)/2.
double window_depth(double z_ndc);

// Lab5.T1 — the depth test (深度测试): true when a sample at window depth
// `incoming` is nearer than the stored `stored` and must be kept: LESS.
// Equal depths fail (the first surface drawn keeps the pixel, as GL_LESS).
// NaN never passes.
// Tests: nearer passes, farther and equal fail; against a cleared buffer
// (kDepthClear) everything inside the far plane passes; NaN fails.
bool depth_less(float incoming, float stored);

// ============================================================================
// Lab5.T2 — the depth plane of a triangle
// ============================================================================

// Window depth over the screen: for a triangle (a plane in 3D) the NDC z is an
// affine function of the SCREEN position, because z_ndc = z/w and x_s, y_s are
// x/w, y/w up to the viewport's scale and offset. (Attributes are not: those
// need perspective correction, Lab 7. Depth after the division needs none.)
//   d(x, y) = d0 + a·(x − x0) + b·(y − y0),   x, y in pixels (y up),
// written about the triangle's vertex 0 = (x0, y0) so that a and b are
// multiplied by small differences (no cancellation far from the origin).
struct DepthPlane {
    double a = 0, b = 0;    // ∂d/∂x, ∂d/∂y per pixel
    double x0 = 0, y0 = 0;  // vertex 0 of the setup, in pixels
    double d0 = 0;          // window depth at vertex 0
};

// Lab5.T2 — the plane through the triangle's three vertices.
// 「可见性/遮挡 › Z-Buffer」 (one depth per sample) and 「光栅化 › Barycentric
// Coordinates」 (a linear function on a triangle is fixed by its 3 values).
// Positions: the SNAPPED vertices t.v[i] (fixed point: x = t.v[i].x / 256
// pixels — exactly the positions coverage uses); depths: d_i =
// window_depth(v[i].z) (T1), v[i] being the same vertices unsnapped
// (v[i].z = NDC z). t.v and v are in the same order. With
//   e1 = p1 − p0, e2 = p2 − p0 (pixels), det = e1.x·e2.y − e1.y·e2.x (≠ 0
//   for a set-up triangle, either winding),
//   a = ((d1 − d0)·e2.y − (d2 − d0)·e1.y) / det,
//   b = ((d2 − d0)·e1.x − (d1 − d0)·e2.x) / det,
// x0, y0 = p0 and d0 = d_0. Compute in double.
// Tests: the plane reproduces d_i at the three vertices (both windings, far
// from the origin too); a constant-depth triangle has a = b = 0; hand values
// for a tilted triangle; interpolated depth agrees with the exact depth of the
// 3D triangle along pixel rays (projected with Lab 2's matrices).
DepthPlane depth_plane(const lab3::TriangleSetup& t, const std::array<lab3::ScreenVertex, 3>& v);

// ============================================================================
// Lab5.T3 — the per-tile depth test (z-buffer, 深度缓冲)
// ============================================================================

// One sample's depth values for the whole frame: width × height floats,
// data[y·width + x] is pixel (x, y), row 0 = bottom (like Image).
struct DepthTarget {
    float* data = nullptr;
    int width = 0, height = 0;
};

// Lab5.T3 — depth-test (and store) one triangle's covered samples in one tile.
// 「可见性/遮挡 › Z-Buffer」: "对每个像素多存一个深度"; for each sample keep the
// nearest surface so far — a minimum per sample, no sorting ("复杂度 O(n) …
// 并不是排序, 而是只要最值"); "结合msaa的话z-buffer需要对每个采样点记录深度".
// For every pixel (x, y) whose bit is set in `mask` (bit i of mask.rows[j] =
// pixel (mask.tile.x0 + i, mask.tile.y0 + j)):
//   the sample position is (x + 0.5 + off.x/256, y + 0.5 + off.y/256) pixels
//   (off = this sample's offset from the pixel centre, 1/256 px; (0, 0) for
//   one sample per pixel);
//   its depth dz is the plane at that position,
//     d = p.d0 + p.a·(sx − p.x0) + p.b·(sy − p.y0),   (sx, sy) = the sample position,
//   clamped to [0, 1] (window depth is clamped, as in OpenGL; a sample inside
//   the triangle is within [0, 1] up to snapping), as a float;
//   if depth_less(dz, target[x, y]) (T1) the bit stays set and, when `write`,
//   target[x, y] = dz; otherwise the bit is cleared.
// What is exact (the lesson): the test is depth_less — LESS, equal fails, on
// the very float dz you store — so the same plane drawn twice fails the second
// time everywhere; the mask, the count and which pixels are touched are exact.
// What is yours: how dz is evaluated. Per sample in double, or per row in
// double and along the row in float (the reference: R = (p.d0 + p.b·(sy − p.y0))
// + p.a·((tile.x0 + 0.5 + off.x/256) − p.x0) in double, then
// dz = float(R) + float(p.a)·float(i), i = x − tile.x0: a cheap row loop) are
// both right. The tests accept any dz within
//   depth_tolerance(p) = 2⁻²¹ · (1 + 64·(|p.a| + |p.b|))
// of the exact (clamped) plane value — 4 float ulps at depth 1, plus those of
// 64 float steps of the slope along a tile's row or column; the reference's
// row loop errs by under half of it. (A running float sum, dz += a per pixel,
// is outside it: its error grows with every step, up to 63 roundings of the
// depth; the product float(p.a)·float(i) rounds once.) Where the exact depth
// is that close to the stored one, either answer of the test is right, if it
// is consistent: a kept sample stores a dz below the old value, a rejected one
// stores nothing.
// Touches only pixels of mask.tile whose bits were set; leaves the other bits
// (zero) alone. Returns the number of bits left set.
// The renderer calls it once per triangle, tile and sample (up to 64×64
// pixels); a plain loop over the rows and their bits is all it needs. (The
// reference build of ./lab render swaps in the engine's SSE2 version,
// engine/include/rasterlab/engine/fast/depth_test_sse2.hpp, which gives the
// reference's bits; your build always runs your function.)
// Tests: against a brute-force per-pixel reference (the plane in long double,
// within depth_tolerance); the nearest of overlapping triangles wins in any
// order; equal depth keeps the first (a flat and a tilted plane drawn twice);
// write = false tests without storing; bits outside the tile are never read;
// the returned count equals the bits left.
int depth_test_tile(const DepthPlane& p, lab3::FixedVec2 off, CoverageMask& mask, DepthTarget target, bool write);

// The stated tolerance of depth_test_tile's dz (see above).
inline double depth_tolerance(const DepthPlane& p) {
    return 0x1p-21 * (1.0 + 64.0 * (std::abs(p.a) + std::abs(p.b)));
}

// ============================================================================
// Lab5.T4 — painter's algorithm (画家算法)
// ============================================================================

// Lab5.T4 — the drawing order of the painter's algorithm.
// 「可见性/遮挡 › 画家算法」: "将画从最远的地方开始画" — sort the triangles by
// depth and draw from far to near, each overwriting what is behind it.
// depths[i] = the window depths (T1) of triangle i's three vertices. Key of a
// triangle: the mean of its three depths (the centroid's depth); larger =
// farther. Returns the triangle indices 0..n−1 sorted by key, FARTHEST first;
// equal keys keep submission order (a stable sort). n = 0 → empty.
// Why it fails ("不能解决场景中出现互相遮挡的情况"): no single order of whole
// triangles is right when three triangles overlap cyclically (each in front
// of the next) or when two interpenetrate; the z-buffer decides per sample.
// Tests: hand-sorted orders, ties stable; on the cyclic triple and the
// interpenetrating pair EVERY drawing order (not just this key's) gives a
// picture different from the true visibility, while the z-buffer gives it.
std::vector<int> painter_order(std::span<const std::array<double, 3>> depths);

// ============================================================================
// Lab5.T5 — depth formats (the precision study, [extreme])
// ============================================================================

// How a depth buffer stores depth. The four formats of the study.
enum class DepthFormat {
    float32_ndc,       // float(z_ndc): NDC z itself in a 32-bit float (near +1, far −1)
    float32_reversed,  // float(1 − d): reversed-Z, near → 1, far → 0, 32-bit float
    fixed24,           // round(d · (2^24 − 1)): 24-bit unsigned normalized (OpenGL's D24)
    fixed16,           // round(d · (2^16 − 1)): 16-bit unsigned normalized (D16)
};

// Lab5.T5 — the stored depth code of a point at view-space z = `z`.
// 「Projection (投影) 变换 › 透视投影」 (the squish: NDC z is a hyperbola in z)
// and 「可见性/遮挡 › Z-Buffer」 (what the buffer holds).
// n, f, z are view-space z coordinates as in Lab 2: negative, n > f, and
// n ≥ z ≥ f. From Lab 2's matrix, exactly:
//   z_ndc = (n + f − 2·n·f / z) / (n − f),
//   d     = (1 − z_ndc)/2 = f·(n − z) / (z·(n − f)),
//   1 − d = n·(f − z) / (z·(f − n))     (compute it from this form, not as 1 − d:
//                                        near 0 the subtraction would lose all digits),
// each in double; then round to the format (float: IEEE round to nearest,
// static_cast<float>; fixed: floor(v · (2^bits − 1) + 0.5)). The returned
// code is an unsigned integer whose ORDER is the depth order: a smaller code
// is nearer, equal codes are indistinguishable to the depth test. So:
//   fixed: the rounded integer; float32_reversed: ~bits (the bits of a positive
//   float grow with its value, and nearer = larger value; at the far plane the
//   formula gives −0: store +0); float32_ndc: the
//   order-preserving key of −float(z_ndc) (for a float with bits u: sign set →
//   ~u, else u | 0x80000000; −float(z) is exact).
// Errors: InputError("depth_code", reason) when n, f are not negative with
// n > f, or z is not in [f, n], or anything is not finite.
// Tests: near and far codes of each format by hand (fixed: 0 and 2^bits − 1;
// reversed: ~bits(1.0f) and ~bits(0.0f)); codes are monotone in distance;
// two depths one quantization step apart get different codes; the study's
// ordering of formats and its error bounds (precision.hpp).
std::uint32_t depth_code(DepthFormat format, double z, double n, double f);

// ============================================================================
// The z-buffer that runs your T2 and T3 (not a task)
// ============================================================================

// The renderer's depth policy, engine::ZBuffer
// (engine/include/rasterlab/engine/zbuffer.hpp), stores one float per sample and
// calls your depth_plane (T2) once per triangle and depth_test_tile (T3) once
// per triangle, tile and sample.

// Given, for a test and a figure: the WRONG way to combine MSAA with a depth
// buffer — one depth per PIXEL (evaluated at the pixel centre) shared by all
// its samples. A sample passes when the triangle's centre depth is LESS than
// OR EQUAL to the pixel's (equal, so that a triangle's own other samples still
// pass after its first sample wrote). Where two surfaces meet inside a pixel
// (a silhouette over a background drawn later, or an intersection line) it
// decides all samples alike, so the background's samples are rejected against
// the foreground's depth: edges come out wrong (holes of clear colour, or
// staircases). The notes: "结合msaa的话z-buffer需要对每个采样点记录深度".
class PixelDepth {
public:
    static constexpr bool enabled = true;
    using Triangle = DepthPlane;
    void begin_frame(int width, int height, int samples) {
        (void)samples;
        width_ = width;
        depth_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), kDepthClear);
    }
    Triangle setup(const lab3::TriangleSetup& t, const std::array<lab3::ScreenVertex, 3>& v) const {
        return depth_plane(t, v);
    }
    int test(const Triangle& tri, int s, lab3::FixedVec2 off, CoverageMask& mask, bool write = true) {
        (void)s;
        (void)off;  // the point of this class: every sample uses the pixel centre's depth
        int left = 0;
        for (int j = 0; j < mask.tile.height(); ++j) {
            std::uint64_t row = mask.rows[static_cast<std::size_t>(j)], keep = 0;
            const int y = mask.tile.y0 + j;
            for (int i = 0; i < mask.tile.width() && row != 0; ++i, row >>= 1) {
                if (!(row & 1u)) continue;
                const int x = mask.tile.x0 + i;
                const double dz = tri.d0 + tri.a * (x + 0.5 - tri.x0) + tri.b * (y + 0.5 - tri.y0);
                const float d = static_cast<float>(std::clamp(dz, 0.0, 1.0));
                float& stored = depth_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                                       static_cast<std::size_t>(x)];
                if (d <= stored) {
                    if (write) stored = d;
                    keep |= std::uint64_t{1} << i;
                    ++left;
                }
            }
            mask.rows[static_cast<std::size_t>(j)] = keep;
        }
        return left;
    }

private:
    std::vector<float> depth_;
    int width_ = 0;
};

}  // namespace rasterlab::lab5

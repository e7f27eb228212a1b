#pragma once
// Lab 3 — rasterization (光栅化): the contract.
//
// Read this file top to bottom: it is the whole task. Every function below is
// yours to write in labs/03_rasterization/rasterization.cpp; each opens with
//   * its contract (inputs, outputs, edge cases),
//   * the section of the lecture notes it follows (「chapter › heading」),
//   * a task tag `Lab3.Tn` (the handout docs/labs/03-rasterization.md and the
//     TODOs in rasterization.cpp use the same tags — grep for them),
//   * what the tests check.
//
// Where your functions sit in a frame (labs/03_rasterization/draw.hpp runs it):
//
//   clip-space triangle ──T1 clip_triangle──▶ convex polygon (≤ 9 vertices)
//     └─ fan into triangles ─T2 to_screen─▶ screen space ─T3 snap─▶ 24.8 fixed point
//          ─T5 setup_triangle─▶ edge functions, area, culling
//          ─binning into 64×64 tiles (common)─▶ per tile, in submission order:
//          ─T6 cover_tile (uses T4 bounding_box)─▶ coverage mask ─▶ colour writes
//   T7 barycentric: the weights that later labs interpolate with.
//
// Conventions used everywhere in this lab (docs/conventions.md pins them)
//   * Clip space: the visible volume is −w ≤ x, y, z ≤ w with w > 0 (OpenGL's
//     form). The notes' M_persp gives w = z_view < 0 for visible points; −M_persp
//     maps every point to the same NDC point with w > 0, which is the form this
//     lab clips (Lab 2's clip-space matrix, see labs/02_viewing).
//   * Screen space: the viewport 「光栅化 › viewport transform」 maps [−1,1]² to
//     [0,width]×[0,height]; y grows UPWARD; pixel (x, y) has its centre at
//     (x + 0.5, y + 0.5) and is row y of the image (row 0 = bottom).
//   * Coverage is decided exactly, in integers: coordinates are snapped to
//     fixed point with 8 sub-pixel bits (1 pixel = 256 units), edge functions
//     are int64. No floating point decides whether a pixel is in.
//   * Counter-clockwise (seen on screen, y up) = front face, as in OpenGL and
//     the benchmark; its signed area is positive.
//   * Top-left fill rule: a pixel centre exactly on an edge belongs to the
//     triangle only if that edge is a "top" edge (horizontal, the triangle below
//     it — below = smaller y) or a "left" edge (the triangle to its right). Two
//     triangles sharing an edge therefore never both own, and never both miss,
//     a centre on that edge.
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "rasterlab/framebuffer.hpp"  // PixelRect, CoverageMask, kTileSize
#include "rasterlab/engine/cull_mode.hpp"     // CullMode

namespace rasterlab::lab3 {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;

// ---------------------------------------------------------------- fixed point
inline constexpr int kSubpixelBits = 8;
inline constexpr std::int64_t kSubpixelOne = std::int64_t{1} << kSubpixelBits;  // 256 = one pixel
// Snapped coordinates stay within ±kMaxPixelCoord pixels (±2^29 fixed units).
// Why this bound: an edge function multiplies two coordinate differences
// (each < 2^30 units) and adds two such products: < 2^61, safe in int64.
inline constexpr double kMaxPixelCoord = 2097152.0;  // 2^21
inline constexpr std::int64_t kMaxFixed = std::int64_t{1} << 29;

// The guard band factor G for a width × height viewport: a point with
// |x|, |y| ≤ G·w lands within ±kMaxPixelCoord pixels on screen, so clipping
// against it keeps snapped coordinates in the fixed-point range. (Given, not a task.)
inline double guard_band(int width, int height) {
    const int m = width > height ? width : height;
    return 2.0 * kMaxPixelCoord / (m > 0 ? m : 1) - 1.0;
}

// ============================================================================
// Lab3.T1 — clipping (裁剪) in homogeneous clip space
// ============================================================================

// A polygon vertex: its clip-space position and its barycentric weights with
// respect to the ORIGINAL triangle (a, b, c), so that any attribute is
// bary.x·attr(a) + bary.y·attr(b) + bary.z·attr(c). (Clip space is linear in
// the original vertices, so these weights are exact for clip-space attributes.)
struct ClipVertex {
    Vec4 clip{0.0};
    Vec3 bary{0.0};
};

// Sutherland–Hodgman against 6 planes adds at most one vertex per plane.
inline constexpr int kMaxClipVertices = 9;

// A convex polygon in a fixed-size array (no heap): v[0..count).
// count is 0 (nothing visible) or 3..kMaxClipVertices.
struct ClipPolygon {
    std::array<ClipVertex, kMaxClipVertices> v{};
    int count = 0;
};

// Lab3.T1 — clip a clip-space triangle to the view volume.
// 「光栅化 › 透视投影补充」 and 「光栅化 › viewport transform」: only what lands
// in the canonical cube [−1,1]³ after the perspective division is visible —
// but dividing by w is only meaningful where w > 0, so clip BEFORE dividing.
//
// Clips triangle (a, b, c) against, in this order, the planes
//   z ≤ w, z ≥ −w           (near and far: together they also force w ≥ 0),
//   x ≤ G·w, x ≥ −G·w, y ≤ G·w, y ≥ −G·w   (the guard band, G = `guard` ≥ 1),
// keeping the side where each plane's "inside" inequality holds (points ON a
// plane are inside). Sutherland–Hodgman: for each plane, walk the polygon's
// edges; keep inside vertices, and where an edge crosses the plane insert the
// crossing point at t = d_in / (d_in − d_out) measured FROM THE INSIDE vertex
// (d = signed distance, e.g. w − z), interpolating clip position and bary.
// (From the inside vertex, so two triangles sharing an edge compute the same
// crossing point: no cracks.)
// Why a guard band instead of the screen edges: triangles that only poke out
// of the screen are cheaper to cut by the bounding box (T4) than by clipping;
// the band exists only so snapped coordinates fit the fixed-point range.
// Edge cases: a triangle entirely outside one plane (e.g. all behind the
// camera) → count 0; a triangle crossing w = 0 → only its visible part; any
// non-finite input coordinate → count 0; a result with fewer than 3 vertices
// → count 0. Never NaN, never a loop that does not end.
// A triangle entirely inside is returned unchanged: v = a, b, c with bary
// (1,0,0), (0,1,0), (0,0,1).
// Tests: inside triangles unchanged; one vertex behind the near plane → a
// quadrilateral whose new vertices lie on z = w; all behind → empty; crossing
// w = 0 → every output vertex has w > 0 and is inside the volume; bary
// reproduces each output position from a, b, c; guard band bounds hold.
ClipPolygon clip_triangle(const Vec4& a, const Vec4& b, const Vec4& c, double guard);

// ============================================================================
// Lab3.T2 — perspective division and viewport (视口变换)
// ============================================================================

// A vertex on screen: x, y in pixels (y up), z = NDC z (kept for Lab 5),
// inv_w = 1 / w (kept for perspective-correct interpolation, Lab 7).
struct ScreenVertex {
    double x = 0, y = 0, z = 0, inv_w = 0;
};

// Lab3.T2 — homogeneous division, then the viewport transform.
// 「光栅化 › viewport transform」: M_viewport maps [−1,1]² to [0,width]×[0,height]:
//   x_s = width/2 · x_ndc + width/2,  y_s = height/2 · y_ndc + height/2,
// with (x_ndc, y_ndc, z_ndc) = (x, y, z) / w. z is not changed by the viewport.
// Precondition: w > 0 (clip first, T1).
// Tests: NDC corners land on the screen corners; the centre on (w/2, h/2);
// inv_w = 1/w; z = z/w.
ScreenVertex to_screen(const Vec4& clip, int width, int height);

// ============================================================================
// Lab3.T3 — snapping to fixed point
// ============================================================================

struct FixedVec2 {
    std::int64_t x = 0, y = 0;  // in 1/256 pixel
    bool operator==(const FixedVec2&) const = default;
};

// Lab3.T3 — snap a screen position to the 8-sub-pixel-bit grid.
// 「光栅化 › Triangle Meshes › Sampling(采样)」: whether a sample is inside must
// not depend on float rounding, so positions are first rounded onto a grid of
// 1/256 pixel and everything after is exact integer arithmetic.
// Each coordinate: X = floor(x·256 + 0.5), i.e. round to nearest with ties
// toward +∞ (x·256 is exact in binary; so is the +0.5 within the range). Values
// beyond ±kMaxPixelCoord pixels are first clamped to it; NaN snaps to 0.
// Tests: integers and half pixels exactly; ties (k + 0.5)/256 go up, also for
// negative values; ±1e6 pixels exactly; huge and infinite values clamp [extreme].
FixedVec2 snap(const Vec2& screen);

// ============================================================================
// Lab3.T4 — the bounding box (包围盒)
// ============================================================================

// Lab3.T4 — pixels whose centres the triangle could cover, within a rectangle.
// 「光栅化 › Triangle Meshes」: "可以通过包围盒减少需要采样的像素" — only
// pixels whose centre lies inside the triangle's axis-aligned bounding box can
// be covered. Pixel x's centre is at (x + 0.5)·256 fixed units, so the pixels
// whose centres lie in [min_x, max_x] are x = ceil((min_x − 128)/256) ..
// floor((max_x − 128)/256) (same for y). Returns that (half-open) PixelRect
// intersected with `rect`; an empty intersection is any rectangle with
// x0 ≥ x1 or y0 ≥ y1 (use intersect(), which gives that).
// Tests: boxes of triangles with vertices on and between pixel centres vs
// hand-computed ones; intersection with a tile; negative coordinates round
// correctly (floor, not truncation toward zero) [extreme].
PixelRect bounding_box(const std::array<FixedVec2, 3>& v, const PixelRect& rect);

// ============================================================================
// Lab3.T5 — triangle setup: edge functions (叉积判断)
// ============================================================================

// E(X, Y) = a·X + b·Y + c, X, Y in fixed units. For the edge from P to Q:
//   E(S) = cross(Q − P, S − P) = (Qx − Px)(Sy − Py) − (Qy − Py)(Sx − Px),
// so a = Py − Qy, b = Qx − Px, c = −(a·Px + b·Py). For a counter-clockwise
// triangle E > 0 on the inside. top_left marks the edges that own the
// centres exactly on them (see the fill rule above).
struct Edge {
    std::int64_t a = 0, b = 0, c = 0;
    bool top_left = false;
};

struct TriangleSetup {
    std::array<FixedVec2, 3> v{};  // the snapped vertices, as given
    // edge[i] is the edge OPPOSITE vertex i: edge[0] = v1→v2, edge[1] = v2→v0,
    // edge[2] = v0→v1 (so edge[i] evaluated at a point, divided by area2, is
    // that point's barycentric weight of vertex i).
    std::array<Edge, 3> edge{};
    std::int64_t area2 = 0;  // twice the signed area, > 0 after setup
    bool front = true;       // counter-clockwise as given
};

// Lab3.T5 — build the three edge functions of a snapped triangle.
// 「光栅化 › Triangle Meshes › 通过叉积判断点是否在三角形内部」: a point is
// inside when it is on the same side of all three edges, i.e. the three cross
// products have the same sign.
//   area2 = cross(v1 − v0, v2 − v0): > 0 counter-clockwise (front), < 0 clockwise.
//   Returns false (nothing to draw) when area2 == 0 (zero-area, 退化), or when
//   cull == CullMode::back and area2 < 0 (back face).
//   Otherwise fills `out`: v as given, front = (area2 > 0); for a clockwise
//   triangle (drawn when not culling) all three edges' a, b, c are negated so
//   that E > 0 inside in every case, and area2 is stored as |area2|; then
//   top_left = (a > 0) || (a == 0 && b < 0)
//   (a > 0: E grows to the right, the inside is right of the edge: a LEFT edge;
//   a == 0 && b < 0: a horizontal edge with the inside below: a TOP edge).
// Returns true. Vertices are within ±2^29 units (snap guarantees it), so all
// products fit in int64.
// Tests: area2 vs hand values; culling of clockwise triangles; zero-area
// skipped; edge[i] at v[i] equals area2; which edges are top-left for
// hand-drawn triangles of both windings.
bool setup_triangle(const std::array<FixedVec2, 3>& v, CullMode cull, TriangleSetup& out);

// ============================================================================
// Lab3.T6 — coverage (采样: is each pixel centre inside?)
// ============================================================================

// Lab3.T6 — which pixels of one tile a set-up triangle covers.
// 「光栅化 › Triangle Meshes › 遍历像素点 / 如果点在三角形边界上…特殊处理」
// Sets out.tile = tile and every row out.rows[0 .. tile.height()) (bit i of
// rows[j] = pixel (tile.x0 + i, tile.y0 + j)); a pixel is covered when its
// centre ((x + 0.5)·256, (y + 0.5)·256) has, for all three edges,
// E > 0, or E == 0 on a top-left edge. Only the pixels of
// bounding_box(t.v, tile) (T4) need testing; the others' bits are 0.
// Step the edge functions incrementally: one pixel to the right adds a·256,
// one row up adds b·256 — no multiplication per pixel. (The top-left rule is a
// bias: E + (top_left ? 0 : −1) ≥ 0 ⇔ the rule above, for integers.)
// `tile` is at most kTileSize × kTileSize pixels. Returns the number of
// covered pixels.
// Tests: single triangles vs a brute-force count from the notes' cross
// products in exact integer arithmetic; meshes of triangles sharing edges
// (fans, grids, random triangulations) cover every pixel centre exactly once;
// the same under rotation of each triangle's vertex order and under draw
// order; slivers, vertices on pixel centres and edges through centres
// [extreme]; coordinates of ±1e6 pixels [extreme].
int cover_tile(const TriangleSetup& t, const PixelRect& tile, CoverageMask& out);

// ============================================================================
// Lab3.T7 — barycentric coordinates (重心坐标)
// ============================================================================

// Lab3.T7 — (α, β, γ) of point p in triangle (a, b, c).
// 「纹理映射 › Barycentric Coordinates: Formulas」, exactly as the notes write them:
//   α = (−(x − x_B)(y_C − y_B) + (y − y_B)(x_C − x_B)) / (−(x_A − x_B)(y_C − y_B) + (y_A − y_B)(x_C − x_B))
//   β = (−(x − x_C)(y_A − y_C) + (y − y_C)(x_A − x_C)) / (−(x_B − x_C)(y_A − y_C) + (y_B − y_C)(x_A − x_C))
//   γ = 1 − α − β
// so that (x, y) = αA + βB + γC and α + β + γ = 1. Inside the triangle
// ⇔ all three ≥ 0. A zero-area triangle has no barycentric coordinates:
// return (1/3, 1/3, 1/3) (no NaN).
// Tests: the vertices give (1,0,0), (0,1,0), (0,0,1); the centroid gives
// 1/3 each; the weights reproduce p and any linear attribute; they sum to 1;
// signs tell inside from outside; degenerate triangles give 1/3 [extreme].
Vec3 barycentric(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c);

}  // namespace rasterlab::lab3

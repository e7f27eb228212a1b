// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/03_rasterization/rasterization.cpp instead, never this file.
// Lab 3 — rasterization (光栅化): the function bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces every solution block with the student lines after
// it and writes labs/03_rasterization/rasterization.cpp.
// The contract of every function is in labs/03_rasterization/rasterization.hpp.
#include "03_rasterization/rasterization.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#include "rasterlab/error.hpp"

namespace rasterlab::lab3 {

ClipPolygon clip_triangle(const Vec4& a, const Vec4& b, const Vec4& c, double guard) {
    // TODO(Lab3.T1): 光栅化 › viewport transform — Sutherland–Hodgman in clip space.
    // Six planes (z ≤ w, z ≥ −w, |x| ≤ G·w, |y| ≤ G·w); interpolate from the inside vertex.
    throw rasterlab::NotImplemented("lab 3: clip_triangle");
}

ScreenVertex to_screen(const Vec4& clip, int width, int height) {
    // TODO(Lab3.T2): 光栅化 › viewport transform — divide by w, then M_viewport.
    throw rasterlab::NotImplemented("lab 3: to_screen");
}

FixedVec2 snap(const Vec2& screen) {
    // TODO(Lab3.T3): 光栅化 › Sampling(采样) — round x·256 to nearest, ties up; clamp first.
    throw rasterlab::NotImplemented("lab 3: snap");
}

PixelRect bounding_box(const std::array<FixedVec2, 3>& v, const PixelRect& rect) {
    // TODO(Lab3.T4): 光栅化 › Triangle Meshes — 包围盒: first/last pixel centre inside [min, max].
    throw rasterlab::NotImplemented("lab 3: bounding_box");
}

bool setup_triangle(const std::array<FixedVec2, 3>& v, CullMode cull, TriangleSetup& out) {
    // TODO(Lab3.T5): 光栅化 › Triangle Meshes — 通过叉积判断点是否在三角形内部.
    // area2 = cross(v1 − v0, v2 − v0); edge i opposite vertex i; top-left flags.
    throw rasterlab::NotImplemented("lab 3: setup_triangle");
}

int cover_tile(const TriangleSetup& t, const PixelRect& tile, CoverageMask& out) {
    // TODO(Lab3.T6): 光栅化 › Triangle Meshes — 遍历像素点 inside the bounding box (T4);
    // step the edge functions incrementally; apply the top-left rule as a −1 bias.
    throw rasterlab::NotImplemented("lab 3: cover_tile");
}

Vec3 barycentric(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    // TODO(Lab3.T7): 纹理映射 › Barycentric Coordinates: Formulas — α, β as in the notes, γ = 1 − α − β.
    throw rasterlab::NotImplemented("lab 3: barycentric");
}

}  // namespace rasterlab::lab3

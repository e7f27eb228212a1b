// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/04_antialiasing/antialiasing.cpp instead, never this file.
// Lab 4 — antialiasing methods (反走样): the function bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces every solution block with the student lines after
// it and writes labs/04_antialiasing/antialiasing.cpp.
// The contract of every function is in labs/04_antialiasing/antialiasing.hpp.
#include "04_antialiasing/antialiasing.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#if defined(__SSE2__)
#endif

#include "rasterlab/error.hpp"

namespace rasterlab::lab4 {

SamplePattern ordered_grid(int n) {
    // TODO(Lab4.T1a): 抗锯齿方法 › SSAA — the n×n sub-pixel centres, row by row from the bottom.
    throw rasterlab::NotImplemented("lab 4: ordered_grid");
}

SamplePattern rotated_grid_4() {
    // TODO(Lab4.T1b): the rotated grid (RGSS), in the order of the contract.
    throw rasterlab::NotImplemented("lab 4: rotated_grid_4");
}

SamplePattern msaa4_pattern() {
    // TODO(Lab4.T1c): 抗锯齿方法 › MSAA — the standard 4-sample locations, y up, from the centre.
    throw rasterlab::NotImplemented("lab 4: msaa4_pattern");
}

int cover_sample(const TriangleSetup& t, FixedVec2 off, const PixelRect& tile, CoverageMask& out) {
    // TODO(Lab4.T2): 抗锯齿方法 › MSAA — Coverage sample: Lab 3's cover_tile on the
    // triangle moved by −off (vertices and edge constants c).
    throw rasterlab::NotImplemented("lab 4: cover_sample");
}

glm::vec4 resolve(std::span<const glm::vec4> samples) {
    // TODO(Lab4.T3): 抗锯齿方法 › MSAA — 各个采样点颜色的均值 (sum in double, divide once).
    throw rasterlab::NotImplemented("lab 4: resolve");
}

ImageF fxaa(const ImageF& in, const FxaaSettings& st) {
    // TODO(Lab4.T4): 抗锯齿方法 › FXAA — per pixel: luma range test, edge direction,
    // side, search along the edge, edge and sub-pixel offsets, blend towards the side.
    throw rasterlab::NotImplemented("lab 4: fxaa");
}

double halton(int index, int base) {
    // TODO(Lab4.T5a): the radical inverse: mirror the base-b digits behind the point.
    throw rasterlab::NotImplemented("lab 4: halton");
}

FixedVec2 taa_jitter(int frame) {
    // TODO(Lab4.T5b): 抗锯齿方法 › TAA — Halton(2,3) at frame + 1, centred, in 1/256 px.
    throw rasterlab::NotImplemented("lab 4: taa_jitter");
}

void taa_accumulate(ImageF& history, const ImageF& current, int frame, float alpha_min) {
    // TODO(Lab4.T5c): 抗锯齿方法 › TAA — history += w·(current − history), w = max(1/(frame+1), alpha_min).
    throw rasterlab::NotImplemented("lab 4: taa_accumulate");
}

double pixel_coverage(const std::array<Vec2, 3>& tri, int x, int y) {
    // TODO(Lab4.T6): 抗锯齿方法 — 像素内各颜色的均值: clip the triangle to the pixel square
    // (Sutherland–Hodgman), then the shoelace area of what is left.
    throw rasterlab::NotImplemented("lab 4: pixel_coverage");
}

}  // namespace rasterlab::lab4

// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/05_visibility/visibility.cpp instead, never this file.
// Lab 5 — visibility (可见性/遮挡): the function bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces every solution block with the student lines after
// it and writes labs/05_visibility/visibility.cpp.
// The contract of every function is in labs/05_visibility/visibility.hpp.
#include "05_visibility/visibility.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numeric>

#include "rasterlab/error.hpp"

namespace rasterlab::lab5 {

double window_depth(double z_ndc) {
    // TODO(Lab5.T1): 可见性/遮挡 › Z-Buffer — near (NDC z = +1) → 0, far (−1) → 1.
    throw rasterlab::NotImplemented("lab 5: window_depth");
}

bool depth_less(float incoming, float stored) {
    // TODO(Lab5.T1): 可见性/遮挡 › Z-Buffer — keep the sample when it is nearer (GL_LESS).
    throw rasterlab::NotImplemented("lab 5: depth_less");
}

DepthPlane depth_plane(const lab3::TriangleSetup& t, const std::array<lab3::ScreenVertex, 3>& v) {
    // TODO(Lab5.T2): 可见性/遮挡 › Z-Buffer — the plane d(x, y) through the three snapped
    // vertices with depths window_depth(v[i].z); about vertex 0 (see the header's formulas).
    throw rasterlab::NotImplemented("lab 5: depth_plane");
}

int depth_test_tile(const DepthPlane& p, lab3::FixedVec2 off, CoverageMask& mask, DepthTarget target, bool write) {
    // TODO(Lab5.T3): 可见性/遮挡 › Z-Buffer — for each set bit: the sample's depth from the
    // plane (the header's formula, clamped to [0, 1]); keep the bit if depth_less (T1), store
    // when `write`, else clear it. Return the number of bits left.
    throw rasterlab::NotImplemented("lab 5: depth_test_tile");
}

std::vector<int> painter_order(std::span<const std::array<double, 3>> depths) {
    // TODO(Lab5.T4): 可见性/遮挡 › 画家算法 — indices sorted by mean depth, farthest first, stable.
    throw rasterlab::NotImplemented("lab 5: painter_order");
}

std::uint32_t depth_code(DepthFormat format, double z, double n, double f) {
    // TODO(Lab5.T5): 可见性/遮挡 › Z-Buffer — d (or 1 − d, or z_ndc) from z exactly in double, then
    // round to the format and return an order-preserving code (smaller = nearer).
    throw rasterlab::NotImplemented("lab 5: depth_code");
}

}  // namespace rasterlab::lab5

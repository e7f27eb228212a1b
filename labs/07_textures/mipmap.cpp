// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/07_textures/mipmap.cpp instead, never this file.
// Lab 7 — mipmaps: generation, the level D, nearest-level and trilinear lookups.
// One source of solution and skeleton; contracts in labs/07_textures/mipmap.hpp.
#include "07_textures/mipmap.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "rasterlab/error.hpp"

namespace rasterlab::lab7 {

ImageF halve_axis(const ImageF& in, int axis) {
    // TODO(Lab7.T6a): halve one axis — weights ½, ½ (even) or (n−i)/W, n/W, (i+1)/W (odd W = 2n+1).
    throw rasterlab::NotImplemented("lab 7: halve_axis");
}

MipChain build_mipmap(const ImageF& level0) {
    // TODO(Lab7.T6b): mipmap — halve each side (⌊n/2⌋, ≥ 1) with the area-weighted 2×2 box.
    throw rasterlab::NotImplemented("lab 7: build_mipmap");
}

UvDerivatives quad_derivatives(const std::array<glm::dvec2, 4>& uv) {
    // TODO(Lab7.T7a): coarse derivatives of a 2×2 quad.
    throw rasterlab::NotImplemented("lab 7: quad_derivatives");
}

double mip_level(const UvDerivatives& d, int width, int height) {
    // TODO(Lab7.T7b): λ = log2 ρ, ρ the larger footprint length in texels (OpenGL §8.14.1).
    throw rasterlab::NotImplemented("lab 7: mip_level");
}

Texel sample_mip_nearest(const MipChain& chain, glm::dvec2 uv, double lambda, WrapMode wrap) {
    // TODO(Lab7.T8): the nearest level ⌊clamp(λ) + ½⌋, bilinear inside it.
    throw rasterlab::NotImplemented("lab 7: sample_mip_nearest");
}

Texel sample_trilinear(const MipChain& chain, glm::dvec2 uv, double lambda, WrapMode wrap) {
    // TODO(Lab7.T9): trilinear (三线性插值) — bilinear at ⌊D⌋ and ⌈D⌉, then lerp.
    throw rasterlab::NotImplemented("lab 7: sample_trilinear");
}

}  // namespace rasterlab::lab7

// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/07_textures/anisotropic.cpp instead, never this file.
// Lab 7 — anisotropic filtering (各向异性过滤): ripmaps, summed-area tables, EWA.
// One source of solution and skeleton; contracts in labs/07_textures/anisotropic.hpp.
#include "07_textures/anisotropic.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rasterlab/error.hpp"

namespace rasterlab::lab7 {

Ripmap build_ripmap(const ImageF& level0) {
    // TODO(Lab7.T10): Ripmaps — level(i, j): width halved i times, height j times (halve_axis).
    throw rasterlab::NotImplemented("lab 7: build_ripmap");
}

Texel sample_ripmap(const Ripmap& rip, glm::dvec2 uv, const UvDerivatives& d, WrapMode wrap) {
    // TODO(Lab7.T11): per-axis λ_s, λ_t from the footprint's extents; blend 4 levels.
    throw rasterlab::NotImplemented("lab 7: sample_ripmap");
}

SummedAreaTable build_sat(const ImageF& tex) {
    // TODO(Lab7.T12): summed area table in double, of (texel − mean).
    throw rasterlab::NotImplemented("lab 7: build_sat");
}

glm::dvec4 sat_box_average(const SummedAreaTable& sat, double s0, double s1, double t0, double t1, WrapMode wrap) {
    // TODO(Lab7.T13a): four table values per box; fractional edges bilinear; wrap per axis.
    throw rasterlab::NotImplemented("lab 7: sat_box_average");
}

Texel sample_sat(const SummedAreaTable& sat, glm::dvec2 uv, const UvDerivatives& d, WrapMode wrap) {
    // TODO(Lab7.T13b): the footprint's axis-aligned box, at least one texel, through T13a.
    throw rasterlab::NotImplemented("lab 7: sample_sat");
}

Texel sample_ewa(const MipChain& chain, glm::dvec2 uv, const UvDerivatives& d, WrapMode wrap, int* taps) {
    // TODO(Lab7.T14): EWA filtering — ellipse from J·Jᵀ, clamp anisotropy, pick the level,
    // add Heckbert's unit disc, Gaussian weights over the texels inside, at most kEwaMaxTaps.
    throw rasterlab::NotImplemented("lab 7: sample_ewa");
}

}  // namespace rasterlab::lab7

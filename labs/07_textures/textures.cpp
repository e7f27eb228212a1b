// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/07_textures/textures.cpp instead, never this file.
// Lab 7 — texture mapping (纹理映射): perspective-correct weights, wrap modes,
// magnification filters. The ONE source of solution and skeleton
// (tools/skelgen.py writes labs/07_textures/textures.cpp from it).
// Contracts: labs/07_textures/textures.hpp.
#include "07_textures/textures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "rasterlab/color.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab7 {

// Given (not a task).
ImageF texture_from_srgb8(const Image8& srgb) {
    const int w = srgb.width(), h = srgb.height(), n = srgb.channels();
    ImageF out(w, h, 4, 1.0f);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::uint8_t* p = srgb.pixel(x, y);
            float* q = out.pixel(x, y);
            if (n >= 3) {
                for (int c = 0; c < 3; ++c) q[c] = srgb8_to_linear(p[c]);
            } else {
                q[0] = q[1] = q[2] = srgb8_to_linear(p[0]);
            }
            if (n == 4 || n == 2) q[3] = from_unorm8(p[n - 1]);
        }
    return out;
}

glm::dvec3 perspective_weights(const glm::dvec3& screen_bary, const glm::dvec3& inv_w) {
    // TODO(Lab7.T1): 纹理映射 › Barycentric Coordinates — interpolate attr/w and 1/w, then divide.
    throw rasterlab::NotImplemented("lab 7: perspective_weights");
}

double wrap_uv(double u, Wrap mode) {
    // TODO(Lab7.T2a): repeat u − floor(u), mirror (period 2), clamp; non-finite → 0.
    throw rasterlab::NotImplemented("lab 7: wrap_uv");
}

int wrap_texel(int i, int n, Wrap mode) {
    // TODO(Lab7.T2b): integer wrap of a texel index (64-bit inside: no overflow).
    throw rasterlab::NotImplemented("lab 7: wrap_texel");
}

Texel sample_nearest(const ImageF& tex, glm::dvec2 uv, WrapMode wrap) {
    // TODO(Lab7.T3): Texture Magnification › Nearest — texel floor(u·W), floor(v·H).
    throw rasterlab::NotImplemented("lab 7: sample_nearest");
}

Texel sample_bilinear(const ImageF& tex, glm::dvec2 uv, WrapMode wrap) {
    // TODO(Lab7.T4): Bilinear (双线性插值) — texel centres at half-integers: s = u·W − ½.
    throw rasterlab::NotImplemented("lab 7: sample_bilinear");
}

double catmull_rom(double x) {
    // TODO(Lab7.T5a): Keys' cubic with a = −½ (Catmull-Rom).
    throw rasterlab::NotImplemented("lab 7: catmull_rom");
}

Texel sample_bicubic(const ImageF& tex, glm::dvec2 uv, WrapMode wrap) {
    // TODO(Lab7.T5b): Bicubic (双向三次插值) — 4×4 texels, catmull_rom weights along s and t.
    throw rasterlab::NotImplemented("lab 7: sample_bicubic");
}

}  // namespace rasterlab::lab7

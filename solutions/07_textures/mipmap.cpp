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
    // BEGIN SOLUTION
    if (in.empty() || in.channels() != 4)
        throw InputError("halve_axis", "the image must be a non-empty 4-channel image");
    const int W = in.width(), H = in.height();
    const int n_in = axis == 0 ? W : H;
    const int n_out = std::max(1, n_in / 2);
    const int w_out = axis == 0 ? n_out : W, h_out = axis == 0 ? H : n_out;
    ImageF out(w_out, h_out, 4);
    // Taps of output texel i: up to 3 input texels with weights.
    struct Tap {
        int first = 0, count = 0;
        double w[3] = {0, 0, 0};
    };
    std::vector<Tap> taps(static_cast<std::size_t>(n_out));
    for (int i = 0; i < n_out; ++i) {
        Tap& t = taps[static_cast<std::size_t>(i)];
        if (n_in == 1) {
            t = {0, 1, {1.0, 0, 0}};
        } else if (n_in % 2 == 0) {
            t = {2 * i, 2, {0.5, 0.5, 0}};
        } else {
            const double d = n_in;
            t = {2 * i, 3, {(n_out - i) / d, n_out / d, (i + 1) / d}};
        }
    }
    for (int y = 0; y < h_out; ++y)
        for (int x = 0; x < w_out; ++x) {
            const Tap& t = taps[static_cast<std::size_t>(axis == 0 ? x : y)];
            double acc[4] = {0, 0, 0, 0};
            for (int k = 0; k < t.count; ++k) {
                const float* p = axis == 0 ? in.pixel(t.first + k, y) : in.pixel(x, t.first + k);
                for (int c = 0; c < 4; ++c) acc[c] += t.w[k] * p[c];
            }
            float* q = out.pixel(x, y);
            for (int c = 0; c < 4; ++c) q[c] = static_cast<float>(acc[c]);
        }
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T6a): halve one axis — weights ½, ½ (even) or (n−i)/W, n/W, (i+1)/W (odd W = 2n+1).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: halve_axis");
}

MipChain build_mipmap(const ImageF& level0) {
    // BEGIN SOLUTION
    if (level0.empty() || level0.channels() != 4)
        throw InputError("build_mipmap", "the texture must be a non-empty 4-channel image, got " +
                                             std::to_string(level0.width()) + "x" + std::to_string(level0.height()) +
                                             "x" + std::to_string(level0.channels()));
    MipChain chain;
    chain.levels.push_back(level0);
    while (chain.levels.back().width() > 1 || chain.levels.back().height() > 1) {
        // Filter in double across both axes: x first, then y (the intermediate
        // rounding to float is below the tests' tolerance).
        const ImageF half_x = halve_axis(chain.levels.back(), 0);
        chain.levels.push_back(halve_axis(half_x, 1));
    }
    return chain;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T6b): mipmap — halve each side (⌊n/2⌋, ≥ 1) with the area-weighted 2×2 box.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: build_mipmap");
}

UvDerivatives quad_derivatives(const std::array<glm::dvec2, 4>& uv) {
    // BEGIN SOLUTION
    return {uv[1] - uv[0], uv[2] - uv[0]};
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T7a): coarse derivatives of a 2×2 quad.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: quad_derivatives");
}

double mip_level(const UvDerivatives& d, int width, int height) {
    // BEGIN SOLUTION
    const glm::dvec2 size(width, height);
    const double lx = glm::length(d.dx * size), ly = glm::length(d.dy * size);
    const double rho = std::max(lx, ly);
    if (!std::isfinite(lx) || !std::isfinite(ly)) return kLodMax;  // also catches NaN (max would drop it)
    if (rho <= std::ldexp(1.0, -32)) return kLodMin;
    return std::log2(rho);
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T7b): λ = log2 ρ, ρ the larger footprint length in texels (OpenGL §8.14.1).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: mip_level");
}

Texel sample_mip_nearest(const MipChain& chain, glm::dvec2 uv, double lambda, WrapMode wrap) {
    // BEGIN SOLUTION
    if (chain.levels.empty()) return Texel(0.0f);
    const double top = chain.count() - 1;
    const double d = std::isnan(lambda) ? top : std::clamp(lambda, 0.0, top);
    const int level = static_cast<int>(std::floor(d + 0.5));
    return sample_bilinear(chain.levels[static_cast<std::size_t>(level)], uv, wrap);
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T8): the nearest level ⌊clamp(λ) + ½⌋, bilinear inside it.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: sample_mip_nearest");
}

Texel sample_trilinear(const MipChain& chain, glm::dvec2 uv, double lambda, WrapMode wrap) {
    // BEGIN SOLUTION
    if (chain.levels.empty()) return Texel(0.0f);
    const int top = chain.count() - 1;
    const double d = std::isnan(lambda) ? top : std::clamp(lambda, 0.0, static_cast<double>(top));
    const int d0 = static_cast<int>(std::floor(d));
    const int d1 = std::min(d0 + 1, top);
    const double f = d - d0;
    const glm::dvec4 c0(sample_bilinear(chain.levels[static_cast<std::size_t>(d0)], uv, wrap));
    if (f == 0.0) return Texel(c0);
    const glm::dvec4 c1(sample_bilinear(chain.levels[static_cast<std::size_t>(d1)], uv, wrap));
    return Texel(c0 + f * (c1 - c0));
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T9): trilinear (三线性插值) — bilinear at ⌊D⌋ and ⌈D⌉, then lerp.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: sample_trilinear");
}

}  // namespace rasterlab::lab7

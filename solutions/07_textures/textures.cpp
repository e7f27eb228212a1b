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
    // BEGIN SOLUTION
    const glm::dvec3 q = screen_bary * inv_w;  // λ_k / w_k: affine in screen space
    const double s = q.x + q.y + q.z;           // 1/w at the point
    if (!(s > 0) || !std::isfinite(s)) return screen_bary;
    return q / s;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T1): 纹理映射 › Barycentric Coordinates — interpolate attr/w and 1/w, then divide.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: perspective_weights");
}

double wrap_uv(double u, Wrap mode) {
    // BEGIN SOLUTION
    if (!std::isfinite(u)) return 0.0;
    switch (mode) {
        case Wrap::repeat: return u - std::floor(u);
        case Wrap::mirrored_repeat: {
            const double m = u - 2.0 * std::floor(u * 0.5);
            return m <= 1.0 ? m : 2.0 - m;
        }
        default: return std::clamp(u, 0.0, 1.0);
    }
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T2a): repeat u − floor(u), mirror (period 2), clamp; non-finite → 0.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: wrap_uv");
}

int wrap_texel(int i, int n, Wrap mode) {
    // BEGIN SOLUTION
    if (n <= 1) return 0;
    const std::int64_t I = i, N = n;
    switch (mode) {
        case Wrap::repeat: {
            const std::int64_t m = ((I % N) + N) % N;
            return static_cast<int>(m);
        }
        case Wrap::mirrored_repeat: {
            const std::int64_t m = ((I % (2 * N)) + 2 * N) % (2 * N);
            return static_cast<int>(m < N ? m : 2 * N - 1 - m);
        }
        default: return std::clamp(i, 0, n - 1);
    }
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T2b): integer wrap of a texel index (64-bit inside: no overflow).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: wrap_texel");
}

Texel sample_nearest(const ImageF& tex, glm::dvec2 uv, WrapMode wrap) {
    // BEGIN SOLUTION
    if (tex.empty()) return Texel(0.0f);
    const int W = tex.width(), H = tex.height();
    const double u = wrap_uv(uv.x, wrap.s), v = wrap_uv(uv.y, wrap.t);
    const int i = wrap_texel(static_cast<int>(std::floor(u * W)), W, wrap.s);
    const int j = wrap_texel(static_cast<int>(std::floor(v * H)), H, wrap.t);
    return fetch(tex, i, j);
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T3): Texture Magnification › Nearest — texel floor(u·W), floor(v·H).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: sample_nearest");
}

Texel sample_bilinear(const ImageF& tex, glm::dvec2 uv, WrapMode wrap) {
    // BEGIN SOLUTION
    if (tex.empty()) return Texel(0.0f);
    const int W = tex.width(), H = tex.height();
    const double s = wrap_uv(uv.x, wrap.s) * W - 0.5, t = wrap_uv(uv.y, wrap.t) * H - 0.5;
    const double fs = std::floor(s), ft = std::floor(t);
    const double a = s - fs, b = t - ft;
    const int i0 = static_cast<int>(fs), j0 = static_cast<int>(ft);
    const int ia = wrap_texel(i0, W, wrap.s), ib = wrap_texel(i0 + 1, W, wrap.s);
    const int ja = wrap_texel(j0, H, wrap.t), jb = wrap_texel(j0 + 1, H, wrap.t);
    const glm::dvec4 t00(fetch(tex, ia, ja)), t10(fetch(tex, ib, ja));
    const glm::dvec4 t01(fetch(tex, ia, jb)), t11(fetch(tex, ib, jb));
    const glm::dvec4 u0 = t00 + a * (t10 - t00);  // lerp along s, bottom row
    const glm::dvec4 u1 = t01 + a * (t11 - t01);  // top row
    return Texel(u0 + b * (u1 - u0));
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T4): Bilinear (双线性插值) — texel centres at half-integers: s = u·W − ½.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: sample_bilinear");
}

double catmull_rom(double x) {
    // BEGIN SOLUTION
    x = std::abs(x);
    if (x <= 1.0) return (1.5 * x - 2.5) * x * x + 1.0;
    if (x < 2.0) return ((-0.5 * x + 2.5) * x - 4.0) * x + 2.0;
    return 0.0;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T5a): Keys' cubic with a = −½ (Catmull-Rom).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: catmull_rom");
}

Texel sample_bicubic(const ImageF& tex, glm::dvec2 uv, WrapMode wrap) {
    // BEGIN SOLUTION
    if (tex.empty()) return Texel(0.0f);
    const int W = tex.width(), H = tex.height();
    const double s = wrap_uv(uv.x, wrap.s) * W - 0.5, t = wrap_uv(uv.y, wrap.t) * H - 0.5;
    const double fs = std::floor(s), ft = std::floor(t);
    const double a = s - fs, b = t - ft;
    const int i0 = static_cast<int>(fs), j0 = static_cast<int>(ft);
    const double ws[4] = {catmull_rom(a + 1), catmull_rom(a), catmull_rom(1 - a), catmull_rom(2 - a)};
    const double wt[4] = {catmull_rom(b + 1), catmull_rom(b), catmull_rom(1 - b), catmull_rom(2 - b)};
    glm::dvec4 sum(0.0);
    for (int y = 0; y < 4; ++y) {
        const int j = wrap_texel(j0 - 1 + y, H, wrap.t);
        glm::dvec4 row(0.0);
        for (int x = 0; x < 4; ++x) row += ws[x] * glm::dvec4(fetch(tex, wrap_texel(i0 - 1 + x, W, wrap.s), j));
        sum += wt[y] * row;
    }
    return Texel(sum);
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T5b): Bicubic (双向三次插值) — 4×4 texels, catmull_rom weights along s and t.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: sample_bicubic");
}

}  // namespace rasterlab::lab7

// Lab 7 — anisotropic filtering (各向异性过滤): ripmaps, summed-area tables, EWA.
// One source of solution and skeleton; contracts in labs/07_textures/anisotropic.hpp.
#include "07_textures/anisotropic.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "rasterlab/error.hpp"

namespace rasterlab::lab7 {

Ripmap build_ripmap(const ImageF& level0) {
    // BEGIN SOLUTION
    if (level0.empty() || level0.channels() != 4)
        throw InputError("build_ripmap", "the texture must be a non-empty 4-channel image");
    Ripmap rip;
    rip.nx = static_cast<int>(std::floor(std::log2(level0.width()))) + 1;
    rip.ny = static_cast<int>(std::floor(std::log2(level0.height()))) + 1;
    rip.levels.resize(static_cast<std::size_t>(rip.nx) * rip.ny);
    rip.levels[0] = level0;
    for (int i = 1; i < rip.nx; ++i) rip.levels[static_cast<std::size_t>(i)] = halve_axis(rip.levels[static_cast<std::size_t>(i - 1)], 0);
    for (int j = 1; j < rip.ny; ++j)
        for (int i = 0; i < rip.nx; ++i)
            rip.levels[static_cast<std::size_t>(j) * rip.nx + i] =
                halve_axis(rip.levels[static_cast<std::size_t>(j - 1) * rip.nx + i], 1);
    return rip;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T10): Ripmaps — level(i, j): width halved i times, height j times (halve_axis).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: build_ripmap");
}

Texel sample_ripmap(const Ripmap& rip, glm::dvec2 uv, const UvDerivatives& d, WrapMode wrap) {
    // BEGIN SOLUTION
    if (rip.levels.empty()) return Texel(0.0f);
    const ImageF& base = rip.level(0, 0);
    auto lod = [](double rho) {
        if (!std::isfinite(rho)) return kLodMax;
        if (rho <= std::ldexp(1.0, -32)) return kLodMin;
        return std::log2(rho);
    };
    auto clamp_lod = [](double l, int n) { return std::isnan(l) ? n - 1.0 : std::clamp(l, 0.0, n - 1.0); };
    const double rs = std::max(std::abs(d.dx.x), std::abs(d.dy.x)) * base.width();
    const double rt = std::max(std::abs(d.dx.y), std::abs(d.dy.y)) * base.height();
    const double ls = clamp_lod(lod(rs), rip.nx), lt = clamp_lod(lod(rt), rip.ny);
    const int i0 = static_cast<int>(std::floor(ls)), j0 = static_cast<int>(std::floor(lt));
    const int i1 = std::min(i0 + 1, rip.nx - 1), j1 = std::min(j0 + 1, rip.ny - 1);
    const double fs = ls - i0, ft = lt - j0;
    glm::dvec4 c(0.0);
    const int is[2] = {i0, i1}, js[2] = {j0, j1};
    const double ws[2] = {1 - fs, fs}, wt[2] = {1 - ft, ft};
    for (int b = 0; b < 2; ++b)
        for (int a = 0; a < 2; ++a) {
            const double w = ws[a] * wt[b];
            if (w == 0.0) continue;
            c += w * glm::dvec4(sample_bilinear(rip.level(is[a], js[b]), uv, wrap));
        }
    return Texel(c);
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T11): per-axis λ_s, λ_t from the footprint's extents; blend 4 levels.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: sample_ripmap");
}

SummedAreaTable build_sat(const ImageF& tex) {
    // BEGIN SOLUTION
    if (tex.empty() || tex.channels() > 4)
        throw InputError("build_sat", "the texture must be a non-empty image with 1..4 channels");
    SummedAreaTable sat;
    const int W = tex.width(), H = tex.height(), C = tex.channels();
    sat.width = W;
    sat.height = H;
    sat.channels = C;
    for (int c = 0; c < C; ++c) {
        double m = 0;
        for (int y = 0; y < H; ++y) {
            double row = 0;
            for (int x = 0; x < W; ++x) row += tex.pixel(x, y)[c];
            m += row;
        }
        sat.mean[c] = m / (static_cast<double>(W) * H);
    }
    const std::size_t stride = static_cast<std::size_t>(W + 1) * C;
    sat.sum.assign(stride * (H + 1), 0.0);
    for (int y = 0; y < H; ++y) {
        double row[4] = {0, 0, 0, 0};
        const double* below = sat.sum.data() + static_cast<std::size_t>(y) * stride;
        double* out = sat.sum.data() + static_cast<std::size_t>(y + 1) * stride;
        for (int x = 0; x < W; ++x) {
            const float* p = tex.pixel(x, y);
            for (int c = 0; c < C; ++c) {
                row[c] += p[c] - sat.mean[c];
                out[static_cast<std::size_t>(x + 1) * C + c] = below[static_cast<std::size_t>(x + 1) * C + c] + row[c];
            }
        }
    }
    return sat;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T12): summed area table in double, of (texel − mean).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: build_sat");
}

glm::dvec4 sat_box_average(const SummedAreaTable& sat, double s0, double s1, double t0, double t1, WrapMode wrap) {
    // BEGIN SOLUTION
    if (sat.sum.empty()) return glm::dvec4(0.0);
    if (!std::isfinite(s0) || !std::isfinite(s1) || !std::isfinite(t0) || !std::isfinite(t1)) return sat.mean;
    const double kMin = 1.0 / 1024.0;
    if (s1 - s0 < kMin) {
        const double m = 0.5 * (s0 + s1);
        s0 = m - 0.5 * kMin;
        s1 = m + 0.5 * kMin;
    }
    if (t1 - t0 < kMin) {
        const double m = 0.5 * (t0 + t1);
        t0 = m - 0.5 * kMin;
        t1 = m + 0.5 * kMin;
    }
    const int W = sat.width, H = sat.height, C = sat.channels;
    // One axis: x → Σ coef·I(x_k), with x_k in [0, N] (repeat, mirror) or any x (clamp: extrapolated).
    struct Terms {
        int n = 0;
        double c[2] = {0, 0}, x[2] = {0, 0};
    };
    auto terms = [](double x, int N, Wrap mode) {
        Terms t;
        if (mode == Wrap::repeat) {
            const double q = std::floor(x / N);
            const double r = std::clamp(x - q * N, 0.0, static_cast<double>(N));
            t.n = 2;
            t.c[0] = q, t.x[0] = N;
            t.c[1] = 1, t.x[1] = r;
        } else if (mode == Wrap::mirrored_repeat) {
            const double P = 2.0 * N;
            const double q = std::floor(x / P);
            const double r = std::clamp(x - q * P, 0.0, P);
            t.n = 2;
            if (r <= N) {
                t.c[0] = 2 * q, t.x[0] = N;
                t.c[1] = 1, t.x[1] = r;
            } else {
                t.c[0] = 2 * q + 2, t.x[0] = N;
                t.c[1] = -1, t.x[1] = P - r;
            }
        } else {
            t.n = 1;
            t.c[0] = 1, t.x[0] = x;
        }
        return t;
    };
    // The table between (and, for clamp, beyond) its integer points: bilinear in a cell.
    auto table = [&](double x, double y, int c) {
        const int i = std::clamp(static_cast<int>(std::floor(x)), 0, W - 1);
        const int j = std::clamp(static_cast<int>(std::floor(y)), 0, H - 1);
        const double fx = x - i, fy = y - j;
        const double a = sat.at(i, j, c), b = sat.at(i + 1, j, c);
        const double e = sat.at(i, j + 1, c), f = sat.at(i + 1, j + 1, c);
        return (1 - fy) * (a + fx * (b - a)) + fy * (e + fx * (f - e));
    };
    auto integral = [&](double x, double y, int c) {
        const Terms tx = terms(x, W, wrap.s), ty = terms(y, H, wrap.t);
        double v = 0;
        for (int a = 0; a < tx.n; ++a)
            for (int b = 0; b < ty.n; ++b) {
                const double k = tx.c[a] * ty.c[b];
                if (k != 0.0) v += k * table(tx.x[a], ty.x[b], c);
            }
        return v;
    };
    const double area = (s1 - s0) * (t1 - t0);
    glm::dvec4 out(0.0);
    for (int c = 0; c < C; ++c) {
        const double sum = integral(s1, t1, c) - integral(s0, t1, c) - integral(s1, t0, c) + integral(s0, t0, c);
        out[c] = sum / area + sat.mean[c];
    }
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T13a): four table values per box; fractional edges bilinear; wrap per axis.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: sat_box_average");
}

Texel sample_sat(const SummedAreaTable& sat, glm::dvec2 uv, const UvDerivatives& d, WrapMode wrap) {
    // BEGIN SOLUTION
    if (sat.sum.empty()) return Texel(0.0f);
    const double W = sat.width, H = sat.height;
    auto half = [](double rho, double n) { return std::isfinite(rho) ? std::clamp(0.5 * rho, 0.5, n) : n; };
    const double rs = half(std::max(std::abs(d.dx.x), std::abs(d.dy.x)) * W, W);
    const double rt = half(std::max(std::abs(d.dx.y), std::abs(d.dy.y)) * H, H);
    const double s = wrap_uv(uv.x, wrap.s) * W, t = wrap_uv(uv.y, wrap.t) * H;
    const glm::dvec4 c = sat_box_average(sat, s - rs, s + rs, t - rt, t + rt, wrap);
    Texel out(0.0f, 0.0f, 0.0f, 1.0f);
    for (int k = 0; k < sat.channels; ++k) out[k] = static_cast<float>(c[k]);
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T13b): the footprint's axis-aligned box, at least one texel, through T13a.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: sample_sat");
}

Texel sample_ewa(const MipChain& chain, glm::dvec2 uv, const UvDerivatives& d, WrapMode wrap, int* taps) {
    // BEGIN SOLUTION
    if (taps) *taps = 0;
    if (chain.levels.empty()) return Texel(0.0f);
    const ImageF& base = chain.levels[0];
    const glm::dvec2 size(base.width(), base.height());
    const glm::dvec2 a = d.dx * size, b = d.dy * size;
    const int top = chain.count() - 1;
    auto mean = [&]() {
        if (taps) *taps = 1;
        return sample_nearest(chain.levels[static_cast<std::size_t>(top)], uv, wrap);
    };
    if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return mean();
    // S = J·Jᵀ and its eigen-decomposition (closed form for a symmetric 2×2).
    const double p = a.x * a.x + b.x * b.x, q = a.x * a.y + b.x * b.y, r = a.y * a.y + b.y * b.y;
    const double m = 0.5 * (p + r), h = std::sqrt(0.25 * (p - r) * (p - r) + q * q);
    double s1 = std::sqrt(m + h), s2 = std::sqrt(std::max(0.0, m - h));
    const double theta = 0.5 * std::atan2(2.0 * q, p - r);
    const glm::dvec2 e1(std::cos(theta), std::sin(theta)), e2(-e1.y, e1.x);
    if (s1 > kEwaMaxAnisotropy * s2) s2 = s1 / kEwaMaxAnisotropy;
    int level = 0;
    if (s2 >= 1.0) level = static_cast<int>(std::floor(std::log2(s2)));
    if (level > top) return mean();
    const double scale = std::ldexp(1.0, -level);
    s1 *= scale;
    s2 *= scale;
    // S' = σ₁² e₁e₁ᵀ + σ₂² e₂e₂ᵀ + I, and M = S'⁻¹.
    const double S00 = s1 * s1 * e1.x * e1.x + s2 * s2 * e2.x * e2.x + 1.0;
    const double S01 = s1 * s1 * e1.x * e1.y + s2 * s2 * e2.x * e2.y;
    const double S11 = s1 * s1 * e1.y * e1.y + s2 * s2 * e2.y * e2.y + 1.0;
    const double det = S00 * S11 - S01 * S01;
    const double M00 = S11 / det, M01 = -S01 / det, M11 = S00 / det;
    const ImageF& tex = chain.levels[static_cast<std::size_t>(level)];
    const int W = tex.width(), H = tex.height();
    const glm::dvec2 c(wrap_uv(uv.x, wrap.s) * W, wrap_uv(uv.y, wrap.t) * H);
    const double ext_t = std::sqrt(S11);
    const int j0 = static_cast<int>(std::ceil(c.y - ext_t - 0.5)), j1 = static_cast<int>(std::floor(c.y + ext_t - 0.5));
    glm::dvec4 sum(0.0);
    double wsum = 0;
    int n = 0;
    for (int j = j0; j <= j1 && n < kEwaMaxTaps; ++j) {
        const double dy = j + 0.5 - c.y;
        const double disc = (M01 * dy) * (M01 * dy) - M00 * (M11 * dy * dy - 1.0);
        if (disc < 0) continue;
        const double sq = std::sqrt(disc);
        const double lo = (-M01 * dy - sq) / M00, hi = (-M01 * dy + sq) / M00;
        const int i0 = static_cast<int>(std::ceil(c.x + lo - 0.5)), i1 = static_cast<int>(std::floor(c.x + hi - 0.5));
        const int jj = wrap_texel(j, H, wrap.t);
        for (int i = i0; i <= i1 && n < kEwaMaxTaps; ++i) {
            const double dx = i + 0.5 - c.x;
            const double Q = M00 * dx * dx + 2.0 * M01 * dx * dy + M11 * dy * dy;
            const double w = std::exp(-kEwaAlpha * std::min(Q, 1.0));
            sum += w * glm::dvec4(fetch(tex, wrap_texel(i, W, wrap.s), jj));
            wsum += w;
            ++n;
        }
    }
    if (taps) *taps = n;
    if (!(wsum > 0)) return sample_nearest(tex, uv, wrap);
    return Texel(sum / wsum);
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T14): EWA filtering — ellipse from J·Jᵀ, clamp anisotropy, pick the level,
    // STUDENT: // add Heckbert's unit disc, Gaussian weights over the texels inside, at most kEwaMaxTaps.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: sample_ewa");
}

}  // namespace rasterlab::lab7

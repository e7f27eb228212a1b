#include "rasterlab/color.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace rasterlab {

namespace {

// IEC 61966-2-1 constants. The decode breakpoint 0.04045 and the encode
// breakpoint 0.0031308 are the standard's; the two pieces meet there to ~1e-7.
constexpr double kDecodeBreak = 0.04045;
constexpr double kEncodeBreak = 0.0031308;

template <class Code>
Code quantise(double v, double max_code) {
    if (std::isnan(v)) return 0;  // NaN is an error value: encode as black
    if (v <= 0.0) return 0;
    if (v >= 1.0) return static_cast<Code>(max_code);
    // v*max_code is in (0, max_code); floor(x + 0.5) rounds halves up.
    return static_cast<Code>(std::floor(v * max_code + 0.5));
}

// With the standard's rounded constants the power piece starts 2.9e-8 BELOW the
// toe's end (0.04044994), which would make the curve step backwards. Holding the
// power piece at or above the toe's end changes values by < 3e-8 within ~3e-9 of the
// breakpoint (far below 16-bit resolution) and keeps the encoder monotonic.
double encode_curve(double l) {
    if (l <= kEncodeBreak) return 12.92 * l;
    return std::max(1.055 * std::pow(l, 1.0 / 2.4) - 0.055, 12.92 * kEncodeBreak);
}

}  // namespace

float srgb_to_linear(float encoded) {
    const double c = encoded;
    const double l = c <= kDecodeBreak ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    return static_cast<float>(l);
}

float linear_to_srgb(float linear) { return static_cast<float>(encode_curve(linear)); }

float srgb8_to_linear(std::uint8_t code) {
    // Built on first use; a function-local static is thread-safe to initialise.
    static const std::array<float, 256> table = [] {
        std::array<float, 256> t{};
        for (int i = 0; i < 256; ++i) t[i] = srgb_to_linear(static_cast<float>(i) / 255.0f);
        return t;
    }();
    return table[code];
}

float srgb16_to_linear(std::uint16_t code) {
    // 256 KiB, built on first use: a 16-bit texture decodes without a pow per value.
    static const std::vector<float> table = [] {
        std::vector<float> t(65536);
        for (int i = 0; i < 65536; ++i) t[i] = srgb_to_linear(static_cast<float>(i) / 65535.0f);
        return t;
    }();
    return table[code];
}

std::uint8_t linear_to_srgb8(float linear) {
    if (std::isnan(linear)) return 0;
    return quantise<std::uint8_t>(encode_curve(linear), 255.0);
}

std::uint8_t linear_to_srgb8_fast(float linear) {
    // starts[k] = the least float x >= 0 with linear_to_srgb8(x) >= k + 1 (k = 0..254), by
    // bisection over the bit patterns (non-negative floats order as their bits); first[b] = the
    // code of the least float of bucket b = the float's top 13 bits (exponent and 4 mantissa
    // bits). linear_to_srgb8 is monotonic, so the code of x in bucket b is first[b] plus the
    // number of starts in (bucket start, x]: a few steps at most.
    struct Tables {
        std::array<float, 255> starts{};
        std::array<std::uint8_t, 2048> first{};
    };
    static const Tables tab = [] {
        Tables t;
        const auto of_bits = [](std::uint32_t b) {
            float f;
            std::memcpy(&f, &b, sizeof f);
            return f;
        };
        const std::uint32_t one = 0x3f800000u;  // 1.0f: linear_to_srgb8(1) = 255
        for (int k = 1; k <= 255; ++k) {
            std::uint32_t lo = 0, hi = one;
            while (lo < hi) {
                const std::uint32_t mid = lo + (hi - lo) / 2;
                if (linear_to_srgb8(of_bits(mid)) >= k) hi = mid;
                else lo = mid + 1;
            }
            t.starts[static_cast<std::size_t>(k - 1)] = of_bits(lo);
        }
        for (std::uint32_t b = 0; b < t.first.size(); ++b) t.first[b] = linear_to_srgb8(of_bits(b << 19));
        return t;
    }();
    if (!(linear > 0.0f && linear < 1.0f)) return linear_to_srgb8(linear);  // NaN, <= 0, >= 1: the plain function
    std::uint32_t bits;
    std::memcpy(&bits, &linear, sizeof bits);
    unsigned c = tab.first[bits >> 19];  // 0 < linear < 1: bits < 0x3f800000, so bits >> 19 < 2032
    while (c < 255 && linear >= tab.starts[c]) ++c;
    return static_cast<std::uint8_t>(c);
}

std::uint16_t linear_to_srgb16(float linear) {
    if (std::isnan(linear)) return 0;
    return quantise<std::uint16_t>(encode_curve(linear), 65535.0);
}

std::uint8_t to_unorm8(float v) { return quantise<std::uint8_t>(v, 255.0); }
std::uint16_t to_unorm16(float v) { return quantise<std::uint16_t>(v, 65535.0); }

namespace {

template <class Out, class In, class F, class G>
Image<Out> convert(const Image<In>& src, F colour, G alpha) {
    if (src.channels() < 1) return {};  // a default-constructed image stays empty
    Image<Out> dst(src.width(), src.height(), src.channels());
    const int ch = src.channels();
    const std::size_t n = src.size();
    for (std::size_t i = 0; i < n; ++i) {
        const int c = static_cast<int>(i % static_cast<std::size_t>(ch));
        dst.data()[i] = is_alpha_channel(c, ch) ? alpha(src.data()[i]) : colour(src.data()[i]);
    }
    return dst;
}

}  // namespace

Image8 to_srgb8(const ImageF& linear) {
    return convert<std::uint8_t>(linear, linear_to_srgb8, to_unorm8);
}
Image16 to_srgb16(const ImageF& linear) {
    return convert<std::uint16_t>(linear, linear_to_srgb16, to_unorm16);
}
ImageF from_srgb8(const Image8& encoded) {
    return convert<float>(encoded, srgb8_to_linear, from_unorm8);
}
ImageF from_srgb16(const Image16& encoded) {
    return convert<float>(encoded, srgb16_to_linear, from_unorm16);
}

}  // namespace rasterlab

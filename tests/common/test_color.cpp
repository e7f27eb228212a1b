// sRGB transfer functions and quantisation. Expected values come from the
// IEC 61966-2-1 formulas evaluated by hand or in double inside the test.
#include "support/catch.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "rasterlab/color.hpp"

using namespace rasterlab;

namespace {
// The standard's curves in double, written independently of color.cpp.
double ref_decode(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double ref_encode(double l) {
    return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}
}  // namespace

TEST_CASE("common.color.srgb.known_values", "[common]") {
    CHECK(srgb_to_linear(0.0f) == 0.0f);
    CHECK(srgb_to_linear(1.0f) == Approx(1.0).margin(1e-7));
    CHECK(linear_to_srgb(0.0f) == 0.0f);
    CHECK(linear_to_srgb(1.0f) == Approx(1.0).margin(1e-7));
    // 1.055 * 0.5^(1/2.4) - 0.055 = 0.735357 ; ((0.5 + 0.055) / 1.055)^2.4 = 0.214041
    CHECK(linear_to_srgb(0.5f) == Approx(0.735357).margin(1e-6));
    CHECK(srgb_to_linear(0.5f) == Approx(0.214041).margin(1e-6));
    // The linear toe: slope 12.92 below the breakpoint.
    CHECK(linear_to_srgb(0.001f) == Approx(0.01292).margin(1e-8));
    CHECK(srgb_to_linear(0.02f) == Approx(0.02 / 12.92).margin(1e-9));
}

TEST_CASE("common.color.srgb.breakpoint_continuity", "[common]") {
    // Just below and just above each breakpoint the two pieces agree to ~1e-7.
    const float le = 0.0031308f;
    CHECK(std::fabs(linear_to_srgb(std::nextafter(le, 0.0f)) -
                    linear_to_srgb(std::nextafter(le, 1.0f))) < 1e-6f);
    const float ld = 0.04045f;
    CHECK(std::fabs(srgb_to_linear(std::nextafter(ld, 0.0f)) -
                    srgb_to_linear(std::nextafter(ld, 1.0f))) < 1e-7f);
}

TEST_CASE("common.color.srgb.matches_standard", "[common]") {
    for (int i = 0; i <= 1000; ++i) {
        const float v = static_cast<float>(i) / 1000.0f;
        CHECK(srgb_to_linear(v) == Approx(ref_decode(v)).margin(1e-7));
        CHECK(linear_to_srgb(v) == Approx(ref_encode(v)).margin(1e-7));
    }
    for (int k = 0; k < 256; ++k)
        CHECK(srgb8_to_linear(static_cast<std::uint8_t>(k)) ==
              Approx(ref_decode(k / 255.0)).margin(1e-7));
    int bad16 = 0;
    for (int k = 0; k < 65536; ++k)
        if (std::fabs(srgb16_to_linear(static_cast<std::uint16_t>(k)) - ref_decode(k / 65535.0)) > 1e-7)
            ++bad16;
    CHECK(bad16 == 0);
}

TEST_CASE("common.color.srgb.monotonic", "[common]") {
    float prev_e = -1.0f, prev_d = -1.0f;
    bool ok = true;
    for (int i = 0; i <= 200000; ++i) {
        const float v = static_cast<float>(i) / 200000.0f;
        const float e = linear_to_srgb(v), d = srgb_to_linear(v);
        ok = ok && e >= prev_e && d >= prev_d;
        prev_e = e;
        prev_d = d;
    }
    CHECK(ok);
    // Across each breakpoint, float step by float step.
    for (float b : {0.0031308f, 0.04045f}) {
        float x = b - 64 * std::numeric_limits<float>::epsilon() * b;
        for (int i = 0; i < 128; ++i) {
            const float y = std::nextafter(x, 1.0f);
            CHECK(linear_to_srgb(y) >= linear_to_srgb(x));
            CHECK(srgb_to_linear(y) >= srgb_to_linear(x));
            x = y;
        }
    }
}

TEST_CASE("common.color.srgb8.roundtrip_all_codes", "[common]") {
    for (int k = 0; k < 256; ++k) {
        const auto code = static_cast<std::uint8_t>(k);
        CHECK(static_cast<int>(linear_to_srgb8(srgb8_to_linear(code))) == k);
    }
}

TEST_CASE("common.color.srgb16.roundtrip_all_codes", "[common]") {
    int bad = 0;
    for (int k = 0; k < 65536; ++k) {
        const auto code = static_cast<std::uint16_t>(k);
        if (linear_to_srgb16(srgb16_to_linear(code)) != code) ++bad;
    }
    CHECK(bad == 0);
}

TEST_CASE("common.color.encode.clamp_and_round", "[common]") {
    CHECK(linear_to_srgb8(-0.5f) == 0);
    CHECK(linear_to_srgb8(2.0f) == 255);
    CHECK(linear_to_srgb16(7.0f) == 65535);
    // 0.5 linear -> 0.735357 * 255 = 187.52 -> 188
    CHECK(linear_to_srgb8(0.5f) == 188);
    // Round to nearest, halves up: 0.5 * 255 = 127.5 -> 128; 0.25 * 255 = 63.75 -> 64
    CHECK(to_unorm8(0.5f) == 128);
    CHECK(to_unorm8(0.25f) == 64);
    CHECK(to_unorm8(-1.0f) == 0);
    CHECK(to_unorm8(1.5f) == 255);
    CHECK(to_unorm16(1.0f / 65535.0f) == 1);
    CHECK(to_unorm16(0.4f / 65535.0f) == 0);
    CHECK(to_unorm16(0.6f / 65535.0f) == 1);
    for (int k = 0; k < 256; ++k) CHECK(to_unorm8(from_unorm8(static_cast<std::uint8_t>(k))) == k);
}

TEST_CASE("common.color.encode.non_finite", "[common][extreme]") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    CHECK(linear_to_srgb8(nan) == 0);  // documented: NaN encodes to 0
    CHECK(linear_to_srgb16(nan) == 0);
    CHECK(to_unorm8(nan) == 0);
    CHECK(to_unorm16(nan) == 0);
    CHECK(linear_to_srgb8(inf) == 255);
    CHECK(linear_to_srgb8(-inf) == 0);
    CHECK(to_unorm16(inf) == 65535);
}

TEST_CASE("common.color.image.alpha_stays_linear", "[common]") {
    ImageF rgba(2, 1, 4, 0.5f);
    const Image8 q = to_srgb8(rgba);
    REQUIRE(q.channels() == 4);
    CHECK(q.at(1, 0, 0) == 188);  // colour through the curve
    CHECK(q.at(1, 0, 2) == 188);
    CHECK(q.at(1, 0, 3) == 128);  // alpha: round(0.5 * 255)
    ImageF ga(1, 1, 2, 0.5f);
    const Image16 q16 = to_srgb16(ga);
    CHECK(q16.at(0, 0, 0) == static_cast<int>(std::floor(ref_encode(0.5) * 65535 + 0.5)));
    CHECK(q16.at(0, 0, 1) == 32768);  // 0.5 * 65535 = 32767.5 -> 32768
    // RGB: no alpha, every channel encoded.
    const Image8 rgb = to_srgb8(ImageF(1, 1, 3, 0.5f));
    CHECK(rgb.at(0, 0, 2) == 188);
    // Decode back.
    const ImageF back = from_srgb8(q);
    CHECK(back.at(0, 0, 0) == Approx(ref_decode(188 / 255.0)).margin(1e-7));
    CHECK(back.at(0, 0, 3) == Approx(128 / 255.0).margin(1e-7));
    const ImageF back16 = from_srgb16(q16);
    CHECK(back16.at(0, 0, 1) == Approx(32768 / 65535.0).margin(1e-7));
}

TEST_CASE("common.color.image.empty", "[common][extreme]") {
    CHECK(to_srgb8(ImageF{}).empty());
    CHECK(from_srgb8(Image8{}).empty());
    const Image8 z = to_srgb8(ImageF(0, 5, 3));
    CHECK(z.empty());
    CHECK(z.height() == 5);
}

// linear_to_srgb8_fast (write_png's encoder) is linear_to_srgb8 without the pow:
// the same code for every float. Checked here where codes change (every step,
// and 64 floats either side of it), at the ends, and at 200,000 floats spread
// over [0, 1]; an exhaustive run over all 1,065,353,217 floats of [0, 1] also
// found no difference (issue 20's notes). (__builtin_memcpy: no header needed.)
TEST_CASE("common.color.srgb8_fast.same_codes", "[common]") {
    auto bits = [](float f) {
        std::uint32_t b;
        __builtin_memcpy(&b, &f, sizeof b);
        return b;
    };
    auto of_bits = [](std::uint32_t b) {
        float f;
        __builtin_memcpy(&f, &b, sizeof f);
        return f;
    };
    long long checked = 0, differ = 0;
    auto same = [&](float x) {
        ++checked;
        differ += linear_to_srgb8(x) != linear_to_srgb8_fast(x);
    };
    // Every step: the first float of each code, found independently by scanning upward in ulps from the
    // inverse of the curve (ref_decode of the code's lower edge) is within a few ulps of a change.
    int steps = 0;
    for (int k = 1; k <= 255; ++k) {
        float x = static_cast<float>(k == 1 ? 0.5 / 255.0 / 12.92 : ref_decode((k - 0.5) / 255.0));
        std::uint32_t b = bits(x);
        while (b > 0 && linear_to_srgb8(of_bits(b)) >= k) --b;  // down to the last float of code k - 1
        while (linear_to_srgb8(of_bits(b)) < k) ++b;              // up to the first of code k
        steps += linear_to_srgb8(of_bits(b)) == k && linear_to_srgb8(of_bits(b - 1)) == k - 1;
        for (std::uint32_t d = b - 64; d <= b + 64; ++d) same(of_bits(d));
    }
    CHECK(steps == 255);
    for (const float x : {0.0f, -0.0f, -1.0f, 1.0f, 0.99999994f, 1e-45f, 1e-30f, 2.0f, 1e30f,
                          std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                          std::numeric_limits<float>::quiet_NaN()})
        same(x);
    for (int i = 0; i <= 200000; ++i) same(static_cast<float>(i) / 200000.0f);
    CAPTURE(checked);
    CHECK(differ == 0);
}

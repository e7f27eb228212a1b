// Lab7.T2 — wrap modes. Expected values: hand tables from the definitions.
// (lab7.wrap.nonfinite_uv_anisotropic: the same non-finite uv through the
// anisotropic filters, T10–T14.)
#include "support/catch.hpp"

#include <climits>
#include <cmath>
#include <limits>

#include "lab07_util.hpp"

using namespace lab7test;

TEST_CASE("lab7.wrap.uv_hand_values", "[lab07][task:T2][points:1]") {
    CHECK(wrap_uv(0.25, Wrap::repeat) == 0.25);
    CHECK(wrap_uv(1.25, Wrap::repeat) == 0.25);
    CHECK(wrap_uv(-0.25, Wrap::repeat) == 0.75);
    CHECK(wrap_uv(3.0, Wrap::repeat) == 0.0);
    CHECK(wrap_uv(1.25, Wrap::mirrored_repeat) == 0.75);
    CHECK(wrap_uv(-0.25, Wrap::mirrored_repeat) == 0.25);
    CHECK(wrap_uv(2.25, Wrap::mirrored_repeat) == 0.25);
    CHECK(wrap_uv(1.0, Wrap::mirrored_repeat) == 1.0);
    CHECK(wrap_uv(-1.5, Wrap::mirrored_repeat) == 0.5);
    CHECK(wrap_uv(1.7, Wrap::clamp_to_edge) == 1.0);
    CHECK(wrap_uv(-3.0, Wrap::clamp_to_edge) == 0.0);
    CHECK(wrap_uv(0.6, Wrap::clamp_to_edge) == 0.6);
}

TEST_CASE("lab7.wrap.texel_tables", "[lab07][task:T2][points:1]") {
    // n = 4, i = −6 .. 9
    const int rep[] = {2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1};
    const int mir[] = {2, 3, 3, 2, 1, 0, 0, 1, 2, 3, 3, 2, 1, 0, 0, 1};
    const int clm[] = {0, 0, 0, 0, 0, 0, 0, 1, 2, 3, 3, 3, 3, 3, 3, 3};
    for (int i = -6; i <= 9; ++i) {
        INFO("i = " << i);
        CHECK(wrap_texel(i, 4, Wrap::repeat) == rep[i + 6]);
        CHECK(wrap_texel(i, 4, Wrap::mirrored_repeat) == mir[i + 6]);
        CHECK(wrap_texel(i, 4, Wrap::clamp_to_edge) == clm[i + 6]);
    }
    // n = 5 mirrored: period 10: 0 1 2 3 4 4 3 2 1 0
    const int mir5[] = {0, 1, 2, 3, 4, 4, 3, 2, 1, 0};
    for (int i = -20; i <= 20; ++i) {
        INFO("wrap_texel(" << i << ", 5, mirrored_repeat)");
        CHECK(wrap_texel(i, 5, Wrap::mirrored_repeat) == mir5[((i % 10) + 10) % 10]);
    }
    // n = 1: always 0.
    for (int i = -12; i <= 12; ++i)
        for (Wrap m : {Wrap::repeat, Wrap::mirrored_repeat, Wrap::clamp_to_edge}) {
            INFO("wrap_texel(" << i << ", 1, " << wrap_name(m) << ")");
            CHECK(wrap_texel(i, 1, m) == 0);
        }
}

TEST_CASE("lab7.wrap.int_extremes", "[lab07][task:T2][points:1][extreme]") {
    // INT_MIN = −2^31: −2^31 mod 4 = 0, mod 5 = 2 (2^31 = 2147483648 ≡ 3 mod 5).
    CHECK(wrap_texel(INT_MIN, 4, Wrap::repeat) == 0);
    CHECK(wrap_texel(INT_MIN, 5, Wrap::repeat) == 2);
    CHECK(wrap_texel(INT_MAX, 4, Wrap::repeat) == 3);
    CHECK(wrap_texel(INT_MIN, 4, Wrap::clamp_to_edge) == 0);
    CHECK(wrap_texel(INT_MAX, 4, Wrap::clamp_to_edge) == 3);
    // INT_MAX = 2^31 − 1 ≡ 7 mod 8 → mirrored n = 4: 2n − 1 − 7 = 0.
    CHECK(wrap_texel(INT_MAX, 4, Wrap::mirrored_repeat) == 0);
    CHECK(wrap_texel(INT_MIN, 4, Wrap::mirrored_repeat) == 0);
}

namespace {
// Every filter of the table with anisotropic(f) == aniso returns a finite texel
// (of the uv 0 region) for non-finite uv and derivatives.
void check_nonfinite_uv_filters(bool aniso) {
    const double bad[] = {std::nan(""), INFINITY, -INFINITY};
    const ImageF tex = random_texture(8, 8, 3);
    for (const FilterMethod& f : filters()) {
        if (anisotropic(f) != aniso) continue;
        const FilteredTexture t(tex, f);
        for (double u : bad) {
            INFO(f.name << " u = " << u);
            CHECK(finite(t.sample({u, 0.5}, {})));
            CHECK(finite(t.sample({0.5, u}, {{u, u}, {u, 0}})));
        }
    }
}
}  // namespace

TEST_CASE("lab7.wrap.nonfinite_uv", "[lab07][task:T2][points:1][extreme]") {
    const double bad[] = {std::nan(""), INFINITY, -INFINITY};
    for (double u : bad)
        for (Wrap m : {Wrap::repeat, Wrap::mirrored_repeat, Wrap::clamp_to_edge}) {
            INFO("wrap_uv(" << u << ", " << wrap_name(m) << ")");
            CHECK(wrap_uv(u, m) == 0.0);
        }
    // Every filter of T3–T9 returns the texel at uv 0 region, finite (the
    // anisotropic filters: lab7.wrap.nonfinite_uv_anisotropic).
    check_nonfinite_uv_filters(false);
}

TEST_CASE("lab7.wrap.nonfinite_uv_anisotropic", "[lab07][task:T14][points:1][extreme]") {
    // The same for the anisotropic filters (ripmap, sat, ewa: T10–T14).
    check_nonfinite_uv_filters(true);
}

TEST_CASE("lab7.wrap.large_uv_repeat_precision", "[lab07][task:T2][points:1][extreme]") {
    // u = 10⁶ + f under repeat samples exactly like f: wrap_uv subtracts the
    // integer part in double before scaling (10⁶ + 0.3 carries 0.3 to ~1e-10).
    for (double f : {0.3, 0.0625, 0.99}) {
        INFO("fraction " << f);
        const double big = 1e6 + f;
        CHECK(std::abs(wrap_uv(big, Wrap::repeat) - f) < 1e-9);
        CHECK(std::abs(wrap_uv(-1e6 + f, Wrap::repeat) - f) < 1e-9);
    }
    const ImageF tex = random_texture(64, 64, 11);
    for (double f : {0.3, 0.51, 0.77}) {
        INFO("fraction " << f);
        const glm::dvec2 small(f, 1 - f), large(1e6 + f, -1e6 + (1 - f));
        CHECK(diff(sample_bilinear(tex, large), sample_bilinear(tex, small)) < 1e-6);
        CHECK(diff(sample_bicubic(tex, large), sample_bicubic(tex, small)) < 1e-6);
        CHECK(diff(sample_nearest(tex, large), sample_nearest(tex, small)) == 0.0);
    }
}

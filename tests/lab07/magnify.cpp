// Lab7.T3–T5 — nearest, bilinear, bicubic. Expected values: hand values and
// closed forms (linear / quadratic ramps, the Catmull-Rom kernel).
#include "support/catch.hpp"

#include <cmath>

#include "lab07_util.hpp"

using namespace lab7test;

TEST_CASE("lab7.nearest.texels", "[lab07][task:T3][points:1]") {
    const ImageF tex = texture(4, 3, [](int i, int j) { return 10 * j + i; });
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
            INFO("texel (" << i << ", " << j << ")");
            const double v = 10 * j + i;
            CHECK(sample_nearest(tex, centre(i, j, 4, 3)).x == v);
            // anywhere inside the texel's square
            CHECK(sample_nearest(tex, {(i + 0.01) / 4, (j + 0.99) / 3}).x == v);
        }
    // u = 1 under clamp is the last texel; under repeat it is texel 0.
    CHECK(sample_nearest(tex, {1.0, 0.1}, {Wrap::clamp_to_edge, Wrap::clamp_to_edge}).x == 3);
    CHECK(sample_nearest(tex, {1.0, 0.1}, {Wrap::repeat, Wrap::repeat}).x == 0);
    // u = −0.1: repeat → 0.9 → texel 3; mirror → 0.1 → texel 0; clamp → 0.
    CHECK(sample_nearest(tex, {-0.1, 0.1}, {Wrap::repeat, Wrap::repeat}).x == 3);
    CHECK(sample_nearest(tex, {-0.1, 0.1}, {Wrap::mirrored_repeat, Wrap::repeat}).x == 0);
    CHECK(sample_nearest(tex, {1.1, 0.1}, {Wrap::mirrored_repeat, Wrap::repeat}).x == 3);
    CHECK(sample_nearest(ImageF(), {0.5, 0.5}) == Texel(0.0f));
}

TEST_CASE("lab7.nearest.tiny_textures", "[lab07][task:T3][points:1][extreme]") {
    const ImageF one = texture(1, 1, [](int, int) { return 0.7; });
    const ImageF row = texture(5, 1, [](int i, int) { return i; });
    for (double u : {-3.2, 0.0, 0.5, 0.999, 1.0, 7.5}) {
        for (Wrap m : {Wrap::repeat, Wrap::mirrored_repeat, Wrap::clamp_to_edge}) {
            INFO("u = v = " << u << ", wrap " << wrap_name(m));
            CHECK(sample_nearest(one, {u, u}, {m, m}).x == Approx(0.7f));
            CHECK(sample_bilinear(one, {u, u}, {m, m}).x == Approx(0.7f));
            CHECK(sample_bicubic(one, {u, u}, {m, m}).x == Approx(0.7f));
        }
    }
    for (int i = 0; i < 5; ++i) {
        INFO("texel " << i);
        CHECK(sample_nearest(row, {(i + 0.5) / 5, 0.9}).x == i);
        CHECK(sample_bilinear(row, {(i + 0.5) / 5, 123.4}).x == Approx(i).margin(1e-6));
    }
}

TEST_CASE("lab7.bilinear.hand_values", "[lab07][task:T4][points:2]") {
    // 2×2: 0 1 (bottom row) / 2 3 (top row). Clamp, so the centre region is exact.
    const ImageF tex = texture(2, 2, [](int i, int j) { return i + 2 * j; });
    const WrapMode clamp{Wrap::clamp_to_edge, Wrap::clamp_to_edge};
    CHECK(sample_bilinear(tex, {0.5, 0.5}, clamp).x == Approx(1.5));  // the middle: mean of 4
    CHECK(sample_bilinear(tex, {0.25, 0.25}, clamp).x == Approx(0.0).margin(1e-7));  // texel centre
    CHECK(sample_bilinear(tex, {0.75, 0.25}, clamp).x == Approx(1.0));
    // s = 0.6·2 − 0.5 = 0.7 → a = 0.7 between texels 0 and 1; t = 0.3·2 − 0.5 = 0.1 → b = 0.1
    // (1−b)(0.7) + b(2 + 0.7) = 0.7 + 0.2 = 0.9
    CHECK(sample_bilinear(tex, {0.6, 0.3}, clamp).x == Approx(0.9));
    // Outer half texel under clamp: the edge texel.
    CHECK(sample_bilinear(tex, {0.1, 0.1}, clamp).x == Approx(0.0).margin(1e-7));
    // Repeat blends the far edge: at u = 0 (between texel 1 and texel 0 across the seam) v at centre row 0.
    CHECK(sample_bilinear(tex, {0.0, 0.25}).x == Approx(0.5));
    // A linear ramp is reproduced exactly between centres.
    const ImageF ramp = texture(8, 1, [](int i, int) { return 0.1 * i; });
    for (double s = 0.5; s <= 7.5; s += 0.25) {
        INFO("s = " << s);
        CHECK(sample_bilinear(ramp, {s / 8, 0.5}, clamp).x == Approx(0.1 * (s - 0.5)).margin(1e-6));
    }
}

TEST_CASE("lab7.bilinear.edges_wrap", "[lab07][task:T4][points:1]") {
    const ImageF tex = texture(4, 1, [](int i, int) { return i; });  // 0 1 2 3
    // u = 0: s = −0.5 → halfway between texel −1 and 0.
    CHECK(sample_bilinear(tex, {0.0, 0.5}, {Wrap::repeat, Wrap::repeat}).x == Approx(1.5));   // (3 + 0)/2
    CHECK(sample_bilinear(tex, {0.0, 0.5}, {Wrap::mirrored_repeat, Wrap::repeat}).x == Approx(0.0).margin(1e-7));
    CHECK(sample_bilinear(tex, {0.0, 0.5}, {Wrap::clamp_to_edge, Wrap::repeat}).x == Approx(0.0).margin(1e-7));
    CHECK(sample_bilinear(tex, {1.0 - 1e-12, 0.5}, {Wrap::repeat, Wrap::repeat}).x == Approx(1.5));
    CHECK(sample_bilinear(tex, {1.25, 0.5}, {Wrap::mirrored_repeat, Wrap::repeat}).x == Approx(2.5));  // u → 0.75
}

TEST_CASE("lab7.bilinear.extreme_magnification", "[lab07][task:T4][points:1][extreme]") {
    // 10⁴ samples across one texel gap: monotone, between the two texels, exactly linear.
    const ImageF tex = texture(2, 1, [](int i, int) { return i; });
    const WrapMode clamp{Wrap::clamp_to_edge, Wrap::clamp_to_edge};
    float prev = -1;
    bool monotone = true, linear = true;
    for (int k = 0; k <= 10000; ++k) {
        const double s = 0.5 + k / 10000.0;
        const float v = sample_bilinear(tex, {s / 2, 0.5}, clamp).x;
        monotone = monotone && v >= prev;
        linear = linear && std::abs(v - (s - 0.5)) < 1e-6;
        prev = v;
    }
    CHECK(monotone);
    CHECK(linear);
}

TEST_CASE("lab7.bicubic.kernel", "[lab07][task:T5][points:1]") {
    CHECK(catmull_rom(0.0) == 1.0);
    CHECK(catmull_rom(1.0) == Approx(0.0).margin(1e-15));
    CHECK(catmull_rom(2.0) == 0.0);
    CHECK(catmull_rom(-1.5) == Approx(-0.0625));
    CHECK(catmull_rom(0.5) == Approx(0.5625));
    CHECK(catmull_rom(4.0 / 3.0) == Approx(-2.0 / 27.0));
    for (double a = 0; a < 1; a += 0.125) {  // partition of unity
        INFO("a = " << a);
        CHECK(catmull_rom(a + 1) + catmull_rom(a) + catmull_rom(1 - a) + catmull_rom(2 - a) == Approx(1.0));
    }
}

TEST_CASE("lab7.bicubic.interpolates_and_quadratic", "[lab07][task:T5][points:2]") {
    const ImageF r = random_texture(6, 5, 7);
    for (int j = 0; j < 5; ++j)
        for (int i = 0; i < 6; ++i) {
            INFO("texel (" << i << ", " << j << ")");
            CHECK(diff(sample_bicubic(r, centre(i, j, 6, 5)), fetch(r, i, j)) < 1e-6);
        }
    // A quadratic ramp (texel i = (i/8)²) is reproduced exactly away from the
    // edges; bilinear is off by the chord error a(1−a)/64 there.
    const ImageF q = texture(16, 1, [](int i, int) { return (i / 8.0) * (i / 8.0); });
    double worst_bicubic = 0, worst_bilinear = 0;
    for (double s = 3.5; s <= 11.5; s += 0.125) {
        const double x = (s - 0.5) / 8.0;
        worst_bicubic = std::max(worst_bicubic, std::abs(sample_bicubic(q, {s / 16, 0.5}).x - x * x));
        worst_bilinear = std::max(worst_bilinear, std::abs(sample_bilinear(q, {s / 16, 0.5}).x - x * x));
    }
    CHECK(worst_bicubic < 1e-6);
    CHECK(worst_bilinear == Approx(0.25 / 64).margin(1e-6));
    // A constant texture comes back exactly.
    const ImageF c = texture(5, 5, [](int, int) { return 0.3; });
    CHECK(sample_bicubic(c, {0.123, 0.877}).x == Approx(0.3f).margin(1e-7));
}

TEST_CASE("lab7.bicubic.overshoot", "[lab07][task:T5][points:1]") {
    // A unit step between texels 3 and 4 of 8 (clamp): at s − ½ = 2 + 2/3 the
    // weight of texel 4 is k(4/3) = −2/27, so the result undershoots to −2/27.
    const ImageF step = texture(8, 1, [](int i, int) { return i >= 4 ? 1.0 : 0.0; });
    const WrapMode clamp{Wrap::clamp_to_edge, Wrap::clamp_to_edge};
    const double s = 0.5 + 2 + 2.0 / 3.0;
    CHECK(sample_bicubic(step, {s / 8, 0.5}, clamp).x == Approx(-2.0 / 27.0).margin(1e-6));
    const double s2 = 0.5 + 4 + 1.0 / 3.0;  // the mirror image above the step: a = 1/3
    CHECK(sample_bicubic(step, {s2 / 8, 0.5}, clamp).x == Approx(1 + 2.0 / 27.0).margin(1e-6));
}

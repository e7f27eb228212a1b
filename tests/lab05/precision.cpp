// Lab5.T5 and the depth-precision study (labs/05_visibility/precision.hpp).
// Expected values: hand-computed codes, and the fraction of z-fighting pixels
// predicted from each format's quantization step (see lab5.precision.*).
#include "support/catch.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "05_visibility/precision.hpp"
#include "rasterlab/error.hpp"

using namespace rasterlab;
using namespace rasterlab::lab5;

namespace {
std::uint32_t bits(float x) {
    std::uint32_t u;
    std::memcpy(&u, &x, sizeof u);
    return u;
}
double window(double z, double n, double f) { return f * (n - z) / (z * (n - f)); }
}  // namespace

TEST_CASE("lab5.precision.codes_of_near_and_far", "[lab05][task:T5][points:3]") {
    const double n = -0.1, f = -100.0;
    CHECK(depth_code(DepthFormat::fixed24, n, n, f) == 0u);
    CHECK(depth_code(DepthFormat::fixed24, f, n, f) == 16777215u);
    CHECK(depth_code(DepthFormat::fixed16, n, n, f) == 0u);
    CHECK(depth_code(DepthFormat::fixed16, f, n, f) == 65535u);
    CHECK(depth_code(DepthFormat::float32_reversed, n, n, f) == ~bits(1.0f));
    CHECK(depth_code(DepthFormat::float32_reversed, f, n, f) == ~bits(0.0f));
    // float32 NDC z: near is +1, far −1; the key of −z is order-preserving.
    CHECK(depth_code(DepthFormat::float32_ndc, n, n, f) == ~bits(-1.0f));
    CHECK(depth_code(DepthFormat::float32_ndc, f, n, f) == (bits(1.0f) | 0x80000000u));
    // A point at distance 0.2: d = 100·0.1/(0.2·99.9) = 0.50050..., 24-bit code by hand.
    CHECK(depth_code(DepthFormat::fixed24, -0.2, n, f) ==
          static_cast<std::uint32_t>(std::floor(100.0 * 0.1 / (0.2 * 99.9) * 16777215.0 + 0.5)));
}

TEST_CASE("lab5.precision.codes_monotone_and_one_step_apart", "[lab05][task:T5][points:3]") {
    const double n = -0.01, f = -1000.0;
    for (DepthFormat fmt : kDepthFormats) {
        INFO(format_name(fmt));
        std::uint32_t prev = 0;
        int decreasing = 0;
        for (int i = 0; i <= 2000; ++i) {
            const double z = n * std::pow(f / n, i / 2000.0);  // geometric from near to far
            const std::uint32_t c = depth_code(fmt, std::clamp(z, f, n), n, f);
            if (i > 0 && c < prev) ++decreasing;
            prev = c;
        }
        CHECK(decreasing == 0);
    }
    // Two window depths 1.01 quantization steps apart never share a fixed code.
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> u(0.001, 0.99);
    for (const auto& [fmt, steps] : {std::pair{DepthFormat::fixed24, 16777215.0}, std::pair{DepthFormat::fixed16, 65535.0}}) {
        for (int k = 0; k < 200; ++k) {
            INFO(format_name(fmt) << ", sample " << k);
            const double d1 = u(rng), d2 = d1 + 1.01 / steps;
            const double z1 = f * n / (d1 * (n - f) + f), z2 = f * n / (d2 * (n - f) + f);  // inverse of d(z)
            CHECK(depth_code(fmt, z1, n, f) < depth_code(fmt, z2, n, f));
        }
    }
}

TEST_CASE("lab5.precision.bad_input", "[lab05][task:T5][points:1]") {
    CHECK_THROWS_AS(depth_code(DepthFormat::fixed24, 0.5, 0.1, 100.0), InputError);     // distances, not z
    CHECK_THROWS_AS(depth_code(DepthFormat::fixed24, -0.5, -100.0, -0.1), InputError);  // n < f
    CHECK_THROWS_AS(depth_code(DepthFormat::fixed24, -200.0, -0.1, -100.0), InputError);
    CHECK_THROWS_AS(depth_code(DepthFormat::fixed24, -0.05, -0.1, -100.0), InputError);
    CHECK_THROWS_AS(depth_code(DepthFormat::float32_reversed, std::nan(""), -0.1, -100.0), InputError);
    CHECK_THROWS_WITH(depth_code(DepthFormat::fixed16, -1.0, -0.1, -std::numeric_limits<double>::infinity()),
                      Catch::Matchers::ContainsSubstring("depth_code"));
}

TEST_CASE("lab5.precision.fraction_matches_quantization_step", "[lab05][task:T5][points:4][extreme]") {
    // Prediction: two exact depths Δ quantization steps apart land on the same
    // code with probability max(0, 1 − Δ) (the rounding phase is uniform over
    // the image); for floats the step is the ulp at the stored value. The
    // study's fraction must be within 0.03 of the mean prediction.
    struct Cfg {
        double near, far, dist, delta;
    };
    const Cfg cfgs[] = {{1e-3, 1e5, 10.0, 1e-4}, {10.0, 1e5, 1e3, 1e-4}, {1e-3, 1e5, 1000.0, 1e-4},
                        {0.1, 1e4, 300.0, 1e-3}, {1e-3, 1e5, 10.0, 1e-7}, {1.0, 1e5, 1e4, 1e-6}};
    for (const Cfg& c : cfgs) {
        INFO("near " << c.near << " far " << c.far << " distance " << c.dist << " delta " << c.delta);
        const double n = -c.near, f = -c.far;
        for (DepthFormat fmt : kDepthFormats) {
            INFO(format_name(fmt));
            const ZFightResult r = zfight(fmt, c.near, c.far, c.dist, c.delta);  // runs your depth_code
            double predicted = 0;
            long long pixels = 0;
            for_each_plane_pixel(c.dist, c.delta, 256, [&](int, int, double front, double back) {
                if (front < c.near || back > c.far) return;
                ++pixels;
                double a, b, step;
                if (fmt == DepthFormat::fixed24 || fmt == DepthFormat::fixed16) {
                    a = window(-front, n, f);
                    b = window(-back, n, f);
                    step = 1.0 / (fmt == DepthFormat::fixed24 ? 16777215.0 : 65535.0);
                } else if (fmt == DepthFormat::float32_reversed) {
                    a = n * (f + front) / (-front * (f - n));
                    b = n * (f + back) / (-back * (f - n));
                    const float fa = static_cast<float>(a);
                    step = std::nextafter(fa, 2.0f) - fa;
                } else {
                    a = (n + f + 2.0 * n * f / front) / (n - f);
                    b = (n + f + 2.0 * n * f / back) / (n - f);
                    const float fa = static_cast<float>(a);
                    step = fa - std::nextafter(fa, -2.0f);
                }
                predicted += std::max(0.0, 1.0 - std::abs(a - b) / step);
            });
            REQUIRE(pixels > 0);
            predicted /= static_cast<double>(pixels);
            INFO(format_name(fmt) << " near " << c.near << " far " << c.far << " distance " << c.dist << " delta "
                                  << c.delta << ": predicted " << predicted << ", measured " << r.fraction());
            CHECK(r.pixels == pixels);
            CHECK(std::abs(r.fraction() - predicted) < 0.03);
        }
    }
}

TEST_CASE("lab5.precision.reversed_z_float_wins", "[lab05][task:T5][points:4][extreme]") {
    // Over the study's grid (ratios 1e1..1e8 with far = 1e5, so 1e8 is
    // near = 1e-3, far = 1e5; three viewing distances; δ = 1e-4):
    //  * reversed-Z float resolves EVERY pixel (its relative step, 2^-24..2^-23,
    //    is far below δ at every distance) — also at δ = 1e-6;
    //  * no format does better than it anywhere; 24-bit beats 16-bit; float NDC z
    //    is no worse than 24-bit fixed (its step near ±1 is 2^-24 on a range of 2);
    //  * at ratio 1e8 the others fail badly at the middle distance (> 50 % wrong).
    for (int k = 1; k <= 8; ++k) {
        const double far = kStudyFar, near = far / std::pow(10.0, k);
        for (double t : kStudyT) {
            const double dist = study_distance(near, far, t);
            INFO("ratio 1e" << k << ", distance " << dist);
            const double rev = zfight(DepthFormat::float32_reversed, near, far, dist, kStudyDelta).fraction();
            const double ndc = zfight(DepthFormat::float32_ndc, near, far, dist, kStudyDelta).fraction();
            const double f24 = zfight(DepthFormat::fixed24, near, far, dist, kStudyDelta).fraction();
            const double f16 = zfight(DepthFormat::fixed16, near, far, dist, kStudyDelta).fraction();
            CHECK(rev == 0.0);
            CHECK(zfight(DepthFormat::float32_reversed, near, far, dist, 1e-6).fraction() == 0.0);
            CHECK(rev <= ndc);
            CHECK(f24 <= f16 + 0.01);
            CHECK(ndc <= f24 + 0.01);
            if (k == 8 && t == 0.5) {
                CHECK(ndc > 0.5);
                CHECK(f24 > 0.5);
                CHECK(f16 > 0.99);
            }
        }
    }
}

// Lab7.T10–T14 — ripmaps, summed-area tables, EWA. Expected values: the
// geometric series of the storage, direct sums over the (wrapped) texture
// computed here with the test's own wrap arithmetic, hand values.
#include "support/catch.hpp"

#include <cmath>
#include <vector>

#include "lab07_util.hpp"

using namespace lab7test;

namespace {
int wrap_ref(long long i, int n, Wrap m) {  // the test's own integer wrap
    if (m == Wrap::clamp_to_edge) return static_cast<int>(std::min<long long>(std::max<long long>(i, 0), n - 1));
    if (m == Wrap::repeat) return static_cast<int>(((i % n) + n) % n);
    const long long p = 2LL * n, r = ((i % p) + p) % p;
    return static_cast<int>(r < n ? r : p - 1 - r);
}
// Mean of the piecewise-constant wrapped texture (channel 0) over [s0,s1]×[t0,t1], directly.
double direct_box(const ImageF& tex, double s0, double s1, double t0, double t1, WrapMode w) {
    double sum = 0;
    for (long long j = static_cast<long long>(std::floor(t0)); j < std::ceil(t1); ++j) {
        const double oy = std::min<double>(t1, j + 1) - std::max<double>(t0, j);
        if (oy <= 0) continue;
        for (long long i = static_cast<long long>(std::floor(s0)); i < std::ceil(s1); ++i) {
            const double ox = std::min<double>(s1, i + 1) - std::max<double>(s0, i);
            if (ox <= 0) continue;
            sum += ox * oy * tex.at(wrap_ref(i, tex.width(), w.s), wrap_ref(j, tex.height(), w.t), 0);
        }
    }
    return sum / ((s1 - s0) * (t1 - t0));
}
}  // namespace

TEST_CASE("lab7.ripmap.sizes_and_diagonal", "[lab07][task:T10][points:1]") {
    const Ripmap r = build_ripmap(random_texture(8, 4, 1));
    REQUIRE(r.nx == 4);
    REQUIRE(r.ny == 3);
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 4; ++i) {
            INFO("ripmap level (" << i << ", " << j << ")");
            CHECK(r.level(i, j).width() == std::max(1, 8 >> i));
            CHECK(r.level(i, j).height() == std::max(1, 4 >> j));
        }
    const Ripmap odd = build_ripmap(random_texture(5, 3, 2));
    CHECK(odd.nx == 3);
    CHECK(odd.ny == 2);
    CHECK(odd.level(1, 1).width() == 2);
    CHECK(odd.level(2, 1).height() == 1);
    const Ripmap one = build_ripmap(random_texture(1, 1, 3));  // [extreme]
    CHECK(one.levels.size() == 1);
    // The diagonal of a square power-of-two ripmap is the mip chain.
    const ImageF tex = random_texture(16, 16, 4);
    const Ripmap sq = build_ripmap(tex);
    const MipChain chain = build_mipmap(tex);
    for (int k = 0; k < chain.count(); ++k)
        for (int j = 0; j < chain.levels[static_cast<std::size_t>(k)].height(); ++j)
            for (int i = 0; i < chain.levels[static_cast<std::size_t>(k)].width(); ++i) {
                INFO("level " << k << ", texel (" << i << ", " << j << ")");
                CHECK(diff(fetch(sq.level(k, k), i, j), fetch(chain.levels[static_cast<std::size_t>(k)], i, j)) < 1e-6);
            }
    CHECK_THROWS_AS(build_ripmap(ImageF()), rasterlab::InputError);
}

TEST_CASE("lab7.ripmap.memory_three_extra", "[lab07][task:T10][points:1]") {
    // 「Ripmaps」: "生成需要3倍的存储量" — 3× EXTRA: Σ_i Σ_j 2^-i 2^-j = (2 − 2^-k)² → 4× in total.
    const Ripmap r = build_ripmap(ImageF(256, 256, 4));
    const double total = static_cast<double>(r.texels()) / (256.0 * 256.0);
    const double series = std::pow(2.0 - std::pow(2.0, -8), 2);
    CHECK(total == Approx(series).epsilon(1e-12));
    CHECK(std::abs((total - 1.0) - 3.0) < 0.02);  // 3 − 2^-7 + 2^-16 for 9 levels per axis
    // A GPU's 2^k× anisotropy keeps |i − j| ≤ k: (4/3)(3 − 2^(1−k)) in the limit, rising
    // 4/3, 8/3, 10/3, 11/3, … → 4 (the notes' "存储逐渐收敛到3倍" extra).
    double prev = 0;
    for (int k = 0; k <= 5; ++k) {
        double t = 0;
        for (int j = 0; j < r.ny; ++j)
            for (int i = 0; i < r.nx; ++i)
                if (std::abs(i - j) <= k) t += static_cast<double>(r.level(i, j).width()) * r.level(i, j).height();
        t /= 256.0 * 256.0;
        const double limit = 4.0 / 3.0 * (3.0 - std::pow(2.0, 1 - k));
        INFO("k = " << k << ": " << t << " vs " << limit);
        CHECK(t == Approx(limit).epsilon(2e-3));
        CHECK(t > prev);
        prev = t;
    }
}

TEST_CASE("lab7.ripmap.lookup_axis", "[lab07][task:T11][points:1]") {
    const ImageF tex = random_texture(32, 32, 5);
    const Ripmap r = build_ripmap(tex);
    const glm::dvec2 uv(0.41, 0.57);
    // 4 texels along u per pixel, 1 along v: level (2, 0).
    const UvDerivatives d{{4.0 / 32, 0}, {0, 1.0 / 32}};
    CHECK(diff(sample_ripmap(r, uv, d), sample_bilinear(r.level(2, 0), uv)) < 1e-6);
    // 2 × 2: level (1, 1); zero derivatives: level (0, 0) [extreme].
    CHECK(diff(sample_ripmap(r, uv, {{2.0 / 32, 0}, {0, 2.0 / 32}}), sample_bilinear(r.level(1, 1), uv)) < 1e-6);
    CHECK(diff(sample_ripmap(r, uv, {}), sample_bilinear(tex, uv)) < 1e-6);
}

TEST_CASE("lab7.sat.hand_values", "[lab07][task:T12][points:1]") {
    const ImageF tex = texture(3, 2, [](int i, int j) { return i + 3 * j + 1; });  // 1 2 3 / 4 5 6
    const SummedAreaTable sat = build_sat(tex);
    CHECK(sat.width == 3);
    CHECK(sat.height == 2);
    CHECK(sat.mean[0] == Approx(3.5));
    CHECK(sat.at(3, 2, 0) == Approx(0.0).margin(1e-12));  // offsets sum to 0
    CHECK(sat.at(1, 1, 0) == Approx(1 - 3.5));
    CHECK(sat.at(2, 2, 0) == Approx((1 + 2 + 4 + 5) - 4 * 3.5));
    const WrapMode c{Wrap::clamp_to_edge, Wrap::clamp_to_edge};
    CHECK(sat_box_average(sat, 0, 3, 0, 2, c)[0] == Approx(3.5));
    CHECK(sat_box_average(sat, 1, 3, 0, 1, c)[0] == Approx(2.5));
    CHECK(sat_box_average(sat, 0.5, 1.5, 0, 1, c)[0] == Approx(1.5));
    CHECK(sat_box_average(sat, 0, 1, 0.5, 1.5, c)[0] == Approx(2.5));
    CHECK(sat_box_average(sat, 2.25, 2.75, 1.1, 1.2, c)[0] == Approx(6.0));
    CHECK_THROWS_AS(build_sat(ImageF()), rasterlab::InputError);
}

TEST_CASE("lab7.sat.wrap_boxes", "[lab07][task:T13][points:1]") {
    const ImageF tex = random_texture(5, 3, 8);
    const SummedAreaTable sat = build_sat(tex);
    struct Box { double s0, s1, t0, t1; };
    const Box boxes[] = {{-1.0, 2.5, 0.0, 1.0}, {-7.3, 10.2, -2.5, 4.75}, {4.5, 6.5, 2.5, 3.5}, {-12.0, -11.5, 8.0, 9.0},
                         {0.25, 17.75, 0.5, 1.25}};
    for (Wrap m : {Wrap::repeat, Wrap::mirrored_repeat, Wrap::clamp_to_edge})
        for (const Box& b : boxes) {
            const WrapMode w{m, m};
            INFO("mode " << static_cast<int>(m) << " box " << b.s0 << ".." << b.s1 << " x " << b.t0 << ".." << b.t1);
            CHECK(sat_box_average(sat, b.s0, b.s1, b.t0, b.t1, w)[0] ==
                  Approx(direct_box(tex, b.s0, b.s1, b.t0, b.t1, w)).margin(1e-9));
        }
    // Non-finite edges give the mean [extreme].
    CHECK(sat_box_average(sat, std::nan(""), 1, 0, 1)[0] == Approx(sat.mean[0]));
}

TEST_CASE("lab7.sat.precision_4096", "[lab07][task:T12][points:1][extreme]") {
    // A 4096² one-channel texture of random values: the 1×1 and 3×3 boxes in the
    // far corner from the double, mean-offset table vs the texels themselves.
    const int n = 4096;
    ImageF tex(n, n, 1);
    std::mt19937 rng(42);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (float& v : tex.storage()) v = u(rng);
    const SummedAreaTable sat = build_sat(tex);
    const WrapMode c{Wrap::clamp_to_edge, Wrap::clamp_to_edge};
    double worst = 0;
    for (int j = n - 3; j < n; ++j)
        for (int i = n - 3; i < n; ++i)
            worst = std::max(worst, std::abs(sat_box_average(sat, i, i + 1, j, j + 1, c)[0] - tex.at(i, j)));
    double direct3 = 0;
    for (int j = n - 3; j < n; ++j)
        for (int i = n - 3; i < n; ++i) direct3 += tex.at(i, j);
    const double err3 = std::abs(sat_box_average(sat, n - 3, n, n - 3, n, c)[0] - direct3 / 9);
    // The same 1×1 box from a plain float table (no offset), computed here row by
    // row: I(n, n) ≈ 8.4e6, where a float step is 1: the box is noise.
    std::vector<float> prev(static_cast<std::size_t>(n) + 1, 0.0f), cur(prev.size(), 0.0f);
    for (int j = 0; j < n; ++j) {
        float row = 0;
        for (int i = 0; i < n; ++i) {
            row += tex.at(i, j);
            cur[static_cast<std::size_t>(i) + 1] = prev[static_cast<std::size_t>(i) + 1] + row;
        }
        if (j < n - 1) std::swap(prev, cur);
    }
    const double float_box = static_cast<double>(cur[n]) - cur[n - 1] - prev[n] + prev[n - 1];
    const double float_err = std::abs(float_box - tex.at(n - 1, n - 1));
    INFO("double+offset table: worst 1x1 error " << worst << ", 3x3 error " << err3
                                                 << "; float table 1x1 error " << float_err);
    CHECK(worst < 1e-9);
    CHECK(err3 < 1e-9);
    CHECK(float_err > 0.01);  // why the contract asks for double sums
}

TEST_CASE("lab7.sat.lookup", "[lab07][task:T13][points:1]") {
    const ImageF tex = random_texture(16, 16, 12);
    const SummedAreaTable sat = build_sat(tex);
    // Zero derivatives: a one-texel box around the point [extreme].
    const glm::dvec2 uv(0.5, 0.5);  // the box [7.5, 8.5]²: the mean of the 4 texels around it
    const glm::dvec4 four = 0.25 * (glm::dvec4(fetch(tex, 7, 7)) + glm::dvec4(fetch(tex, 8, 7)) +
                                    glm::dvec4(fetch(tex, 7, 8)) + glm::dvec4(fetch(tex, 8, 8)));
    CHECK(diff(sample_sat(sat, uv, {}), four) < 1e-6);
    // A footprint as large as the texture: the mean (repeat).
    const Texel all = sample_sat(sat, {0.3, 0.8}, {{1.0, 0}, {0, 1.0}});
    CHECK(std::abs(all.x - sat.mean[0]) < 1e-6);
    CHECK(std::abs(all.w - sat.mean[3]) < 1e-6);
    // 4 × 2 texels: the box [s−2, s+2] × [t−1, t+1].
    const Texel b = sample_sat(sat, {5.0 / 16, 9.0 / 16}, {{4.0 / 16, 0}, {0, 2.0 / 16}});
    CHECK(std::abs(b.x - direct_box(tex, 3, 7, 8, 10, {})) < 1e-6);
}

TEST_CASE("lab7.ewa.basic", "[lab07][task:T14][points:1]") {
    const ImageF tex = random_texture(32, 32, 13);
    const MipChain chain = build_mipmap(tex);
    // Zero derivatives: a Gaussian of about one texel — finite, within the texels' range [extreme].
    int taps = -1;
    const Texel z = sample_ewa(chain, {0.5, 0.5}, {}, {}, &taps);
    CHECK(finite(z));
    CHECK(taps >= 1);
    CHECK(taps <= 9);  // the unit disc around a point holds at most 4..5 texel centres (≤ 9 in its box)
    for (int c = 0; c < 4; ++c) {
        INFO("channel " << c);
        CHECK(z[c] >= 0.0f);
        CHECK(z[c] <= 1.0f);
    }
    // A constant texture is returned, for any footprint: the weights are
    // normalised. Exactly up to the rounding of the two sums, at most one
    // rounding per tap each (T14: 2·kEwaMaxTaps·2⁻²⁴·c, ≈ 1.1e-5 for c = 0.375,
    // so float sums pass; the reference's double sums are within 1e-7).
    const MipChain flat = build_mipmap(texture(20, 12, [](int, int) { return 0.375; }));
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> r(-0.2, 0.2);
    const double flat_tol = 2.0 * kEwaMaxTaps * 0x1p-24 * 0.375;
    for (int k = 0; k < 200; ++k) {
        INFO("footprint " << k);
        const UvDerivatives d{{r(rng), r(rng)}, {r(rng) * 0.01, r(rng)}};
        CHECK(sample_ewa(flat, {r(rng), r(rng)}, d).x == Approx(0.375f).margin(flat_tol));
    }
    // A footprint larger than the texture: the mean (the last level).
    CHECK(diff(sample_ewa(chain, {0.2, 0.3}, {{50, 0}, {0, 50}}), fetch(chain.levels.back(), 0, 0)) < 1e-7);
}

TEST_CASE("lab7.ewa.taps_bounded", "[lab07][task:T14][points:1][extreme]") {
    // Random and grazing (up to 10⁴:1) footprints never visit more than kEwaMaxTaps texels.
    const MipChain chain = build_mipmap(random_texture(256, 256, 17));
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> ang(0, 6.283185307179586), ex(-12, 4);
    int worst = 0;
    for (int k = 0; k < 2000; ++k) {
        INFO("footprint " << k);
        const double a = ang(rng), major = std::exp2(ex(rng)) / 256, ratio = std::exp2(std::abs(ex(rng)));
        const double minor = major / std::min(ratio, 1e4);
        const UvDerivatives d{{major * std::cos(a), major * std::sin(a)}, {-minor * std::sin(a), minor * std::cos(a)}};
        int taps = 0;
        const Texel t = sample_ewa(chain, {ang(rng), -ang(rng)}, d, {}, &taps);
        CHECK(finite(t));
        worst = std::max(worst, taps);
    }
    INFO("most taps: " << worst);
    CHECK(worst <= kEwaMaxTaps);
    CHECK(worst >= 50);  // grazing footprints do use many taps
}

TEST_CASE("lab7.ewa.orientation", "[lab07][task:T14][points:1]") {
    // Diagonal stripes, constant along (1, 1): texel = 1 when (i − j) mod 8 < 4.
    // A footprint 8 texels long ALONG the stripes and ½ across, centred on a
    // 1-stripe: EWA keeps the stripe (≈ 1); the axis-aligned ripmap must take
    // a box ~5.7 texels wide in both axes and blurs it toward ½.
    const ImageF tex = texture(64, 64, [](int i, int j) { return (((i - j) % 8) + 8) % 8 < 4 ? 1.0 : 0.0; });
    const MipChain chain = build_mipmap(tex);
    const Ripmap rip = build_ripmap(tex);
    const double k = 8.0 / std::sqrt(2.0), m = 0.5 / std::sqrt(2.0);
    const UvDerivatives d{{k / 64, k / 64}, {-m / 64, m / 64}};
    const glm::dvec2 uv(33.5 / 64, 32.0 / 64);  // s − t = 1.5: the middle of a 1-stripe
    const float ewa = sample_ewa(chain, uv, d).x;
    const float ripmap = sample_ripmap(rip, uv, d).x;
    INFO("ewa " << ewa << ", ripmap " << ripmap);
    CHECK(ewa > 0.9f);
    CHECK(ripmap < 0.75f);
}

// Lab7.T6–T9 — mip chains, the level of detail, nearest-level and trilinear
// lookups. Expected values: hand values from the area-weighted box, the
// geometric series of the notes' "多1/3的存储量", OpenGL's λ = log2 ρ.
#include "support/catch.hpp"

#include <cmath>

#include "lab07_util.hpp"

using namespace lab7test;

TEST_CASE("lab7.mip.halve_hand_values", "[lab07][task:T6][points:2]") {
    // Even side: pairs averaged.
    const ImageF four = texture(4, 1, [](int i, int) { return i * i; });  // 0 1 4 9
    const ImageF h4 = halve_axis(four, 0);
    REQUIRE(h4.width() == 2);
    REQUIRE(h4.height() == 1);
    CHECK(h4.at(0, 0, 0) == Approx(0.5));
    CHECK(h4.at(1, 0, 0) == Approx(6.5));
    // Odd side 3 → 1: weights 1/3 each.
    const ImageF three = texture(3, 1, [](int i, int) { return i; });
    CHECK(halve_axis(three, 0).at(0, 0, 0) == Approx(1.0));
    // Odd side 5 → 2: texel 0 = (2·t0 + 2·t1 + 1·t2)/5, texel 1 = (1·t2 + 2·t3 + 2·t4)/5.
    const ImageF five = texture(5, 1, [](int i, int) { return 10 * i; });
    const ImageF h5 = halve_axis(five, 0);
    REQUIRE(h5.width() == 2);
    CHECK(h5.at(0, 0, 0) == Approx((2 * 0 + 2 * 10 + 1 * 20) / 5.0));
    CHECK(h5.at(1, 0, 0) == Approx((1 * 20 + 2 * 30 + 2 * 40) / 5.0));
    // Along y, and a side of 1 stays 1.
    const ImageF col = texture(1, 2, [](int, int j) { return j; });
    const ImageF hy = halve_axis(col, 1);
    CHECK(hy.width() == 1);
    CHECK(hy.height() == 1);
    CHECK(hy.at(0, 0, 0) == Approx(0.5));
    const ImageF hx = halve_axis(col, 0);
    CHECK(hx.width() == 1);
    CHECK(hx.height() == 2);
    CHECK(hx.at(0, 1, 0) == Approx(1.0));
}

TEST_CASE("lab7.mip.chain_sizes_and_mean", "[lab07][task:T6][points:1]") {
    struct Case { int w, h; int levels; };
    for (const Case c : {Case{8, 8, 4}, Case{5, 3, 3}, Case{300, 200, 9}, Case{1, 7, 3}, Case{16, 1, 5}}) {
        INFO(c.w << "x" << c.h);
        const ImageF tex = random_texture(c.w, c.h, 9);
        const MipChain chain = build_mipmap(tex);
        REQUIRE(chain.count() == c.levels);
        int w = c.w, h = c.h;
        double mean0 = 0;
        for (int j = 0; j < c.h; ++j)
            for (int i = 0; i < c.w; ++i) mean0 += tex.at(i, j, 1);
        mean0 /= c.w * c.h;
        for (const ImageF& l : chain.levels) {
            INFO("level " << (&l - chain.levels.data()) << ": " << w << "x" << h);
            CHECK(l.width() == w);
            CHECK(l.height() == h);
            double mean = 0;
            for (int j = 0; j < h; ++j)
                for (int i = 0; i < w; ++i) mean += l.at(i, j, 1);
            CHECK(mean / (w * h) == Approx(mean0).margin(1e-5));
            w = std::max(1, w / 2);
            h = std::max(1, h / 2);
        }
        CHECK(chain.levels.back().width() == 1);
        CHECK(chain.levels.back().height() == 1);
    }
    CHECK_THROWS_AS(build_mipmap(ImageF()), rasterlab::InputError);
    CHECK_THROWS_AS(build_mipmap(ImageF(4, 4, 3)), rasterlab::InputError);
}

TEST_CASE("lab7.mip.memory_one_third", "[lab07][task:T6][points:2]") {
    // 「mipmap」: "生成Mipmap要多1/3的存储量". For 2^k × 2^k: Σ_{l=1..k} 4^-l = (1 − 4^-k)/3.
    const MipChain chain = build_mipmap(ImageF(512, 512, 4));
    const double extra = static_cast<double>(chain.texels()) / (512.0 * 512.0) - 1.0;
    CHECK(extra == Approx((1.0 - std::pow(4.0, -9)) / 3.0).epsilon(1e-12));
    CHECK(std::abs(extra - 1.0 / 3.0) < 1e-5);
    // A non-square 1024 × 64 texture: once the short side is 1 the series is 1/2 per level,
    // still about 1/3: Σ 4^-l for l = 1..6 (down to 16×1) plus 8 + 4 + 2 + 1 texels.
    const MipChain rect = build_mipmap(ImageF(1024, 64, 4));
    const double extra_r = static_cast<double>(rect.texels()) / (1024.0 * 64.0) - 1.0;
    double expect = 0;
    for (int l = 1; l <= 6; ++l) expect += std::pow(4.0, -l);
    expect += (8 + 4 + 2 + 1) / (1024.0 * 64.0);
    CHECK(extra_r == Approx(expect).epsilon(1e-12));
    CHECK(std::abs(extra_r - 1.0 / 3.0) < 1e-3);
}

TEST_CASE("lab7.mip.one_by_one", "[lab07][task:T9][points:1][extreme]") {
    const ImageF one = texture(1, 1, [](int, int) { return 0.25; });
    const MipChain chain = build_mipmap(one);
    CHECK(chain.count() == 1);
    for (double lambda : {-5.0, 0.0, 3.0, 1e9}) {
        INFO("lambda " << lambda);
        CHECK(sample_trilinear(chain, {0.3, 0.7}, lambda).x == Approx(0.25));
    }
}

TEST_CASE("lab7.lod.hand_values", "[lab07][task:T7][points:1]") {
    // One texel per pixel → 0; 4 texels per pixel → 2; ρ is the LONGER side.
    CHECK(mip_level({{1.0 / 256, 0}, {0, 1.0 / 256}}, 256, 256) == Approx(0.0).margin(1e-12));
    CHECK(mip_level({{4.0 / 256, 0}, {0, 4.0 / 256}}, 256, 256) == Approx(2.0));
    CHECK(mip_level({{8.0 / 256, 0}, {0, 1.0 / 256}}, 256, 256) == Approx(3.0));
    CHECK(mip_level({{0, 1.0 / 256}, {0, 1.0 / 64}}, 256, 256) == Approx(2.0));
    // A non-square texture scales each axis by its own size: du = 1/512 on 512 wide → 1 texel.
    CHECK(mip_level({{1.0 / 512, 0}, {0, 2.0 / 128}}, 512, 128) == Approx(1.0));
    // Diagonal: |(3, 4)| = 5 texels.
    CHECK(mip_level({{3.0 / 64, 4.0 / 64}, {0, 0}}, 64, 64) == Approx(std::log2(5.0)));
    // Magnification: a quarter texel per pixel → −2.
    CHECK(mip_level({{0.25 / 64, 0}, {0, 0.25 / 64}}, 64, 64) == Approx(-2.0));
}

TEST_CASE("lab7.lod.zero_and_nonfinite", "[lab07][task:T7][points:1][extreme]") {
    CHECK(mip_level({}, 256, 256) == kLodMin);
    CHECK(mip_level({{std::nan(""), 0}, {0, 0}}, 256, 256) == kLodMax);
    CHECK(mip_level({{0, 0}, {INFINITY, 0}}, 256, 256) == kLodMax);
    const ImageF tex = random_texture(16, 16, 5);
    const MipChain chain = build_mipmap(tex);
    // Zero derivatives = deep magnification: level 0 bilinear.
    CHECK(diff(sample_trilinear(chain, {0.3, 0.6}, mip_level({}, 16, 16)), sample_bilinear(tex, {0.3, 0.6})) < 1e-7);
}

TEST_CASE("lab7.lod.quad_derivatives", "[lab07][task:T7][points:1]") {
    // uv(x, y) = (0.01x + 0.002y + 0.3, −0.004x + 0.03y): exact gradient.
    auto f = [](double x, double y) { return glm::dvec2(0.01 * x + 0.002 * y + 0.3, -0.004 * x + 0.03 * y); };
    const UvDerivatives d = quad_derivatives({f(10, 20), f(11, 20), f(10, 21), f(11, 21)});
    CHECK(d.dx.x == Approx(0.01));
    CHECK(d.dx.y == Approx(-0.004));
    CHECK(d.dy.x == Approx(0.002));
    CHECK(d.dy.y == Approx(0.03));
}

TEST_CASE("lab7.lod.clamped_above_top", "[lab07][task:T9][points:1][extreme]") {
    // λ far above the last level reads the 1×1 level: the texture's mean.
    const ImageF tex = random_texture(32, 8, 21);
    const MipChain chain = build_mipmap(tex);
    const ImageF& top = chain.levels.back();
    REQUIRE(top.width() == 1);
    for (double lambda : {5.0, 17.0, 1e6, double(INFINITY), std::nan("")}) {
        INFO("lambda " << lambda);
        CHECK(diff(sample_trilinear(chain, {0.1, 0.9}, lambda), fetch(top, 0, 0)) < 1e-7);
        CHECK(diff(sample_mip_nearest(chain, {0.1, 0.9}, lambda), fetch(top, 0, 0)) < 1e-7);
    }
}

TEST_CASE("lab7.mip_nearest.levels", "[lab07][task:T8][points:1]") {
    const ImageF tex = random_texture(16, 16, 2);
    const MipChain chain = build_mipmap(tex);
    const glm::dvec2 uv(0.37, 0.61);
    CHECK(diff(sample_mip_nearest(chain, uv, -3.0), sample_bilinear(chain.levels[0], uv)) == 0.0);
    CHECK(diff(sample_mip_nearest(chain, uv, 1.4), sample_bilinear(chain.levels[1], uv)) == 0.0);
    CHECK(diff(sample_mip_nearest(chain, uv, 1.6), sample_bilinear(chain.levels[2], uv)) == 0.0);
}

TEST_CASE("lab7.errata.integer_footprint_is_not_a_level", "[lab07][task:T9][points:0]") {
    // The notes (mipmap › 计算Mipmap层级D): "如果纹素为 L×L 为整数 … 在 log2 L 层查询"
    // and "如果L不为整数 … 三线性插值". What decides is whether D = log2 L is an
    // integer, not L: L = 3 texels per pixel is an integer, but D = log2 3 =
    // 1.585 lies between levels 1 and 2, so the lookup blends them (trilinear,
    // weight D − 1 = 0.585); L = 2 and L = 4 (powers of two) are exactly levels 1
    // and 2. (Erratum 13 is the same slip read from the other side.) Expected
    // values by hand on the 4×4 texture of lab7.trilinear.hand_values: at uv
    // (0.25, 0.25) with clamp-to-edge, level 1 gives 2.5 and level 2 gives 7.5.
    const ImageF tex = texture(4, 4, [](int i, int j) { return i + 4 * j; });
    const WrapMode clamp{Wrap::clamp_to_edge, Wrap::clamp_to_edge};
    const MipChain chain = build_mipmap(tex);
    REQUIRE(chain.count() == 3);
    const glm::dvec2 uv(0.25, 0.25);
    for (int L : {2, 3, 4}) {
        // L texels per pixel along both axes of a 4×4 texture: du/dx = dv/dy = L/4.
        const double lambda = mip_level({{L / 4.0, 0}, {0, L / 4.0}}, 4, 4);
        INFO("L = " << L << " texels per pixel: lambda = " << lambda);
        CHECK(lambda == Approx(std::log2(double(L))).epsilon(1e-12));
        const double expected = L == 2 ? 2.5 : L == 4 ? 7.5 : 2.5 + (std::log2(3.0) - 1.0) * (7.5 - 2.5);
        CHECK(sample_trilinear(chain, uv, lambda, clamp).x == Approx(expected).epsilon(1e-6));
    }
    // L = 3: the value lies strictly between the two levels — no single level has it.
    const double three = sample_trilinear(chain, uv, mip_level({{0.75, 0}, {0, 0.75}}, 4, 4), clamp).x;
    CHECK(three > 2.5 + 1.0);
    CHECK(three < 7.5 - 1.0);
}

TEST_CASE("lab7.trilinear.hand_values", "[lab07][task:T9][points:2]") {
    // 4×4 texel (i, j) = i + 4j. Level 1 (2×2) = means of 2×2 blocks: 2.5, 4.5, 10.5, 12.5;
    // level 2 = 7.5. Clamp-to-edge, so the hand values need no wrap-around.
    const ImageF tex = texture(4, 4, [](int i, int j) { return i + 4 * j; });
    const WrapMode clamp{Wrap::clamp_to_edge, Wrap::clamp_to_edge};
    const MipChain chain = build_mipmap(tex);
    REQUIRE(chain.count() == 3);
    CHECK(chain.levels[1].at(0, 0, 0) == Approx(2.5));
    CHECK(chain.levels[1].at(1, 1, 0) == Approx(12.5));
    CHECK(chain.levels[2].at(0, 0, 0) == Approx(7.5));
    const glm::dvec2 uv(0.25, 0.25);
    // level 0: s = t = 0.5 → halfway between texels 0,1 and 4,5: (0+1+4+5)/4 = 2.5.
    // level 1: s = t = 0 → clamp: the corner texel 2.5. level 2: 7.5.
    CHECK(sample_trilinear(chain, uv, 0.0, clamp).x == Approx(2.5));
    CHECK(sample_trilinear(chain, uv, 1.0, clamp).x == Approx(2.5));
    CHECK(sample_trilinear(chain, uv, 1.5, clamp).x == Approx(0.5 * 2.5 + 0.5 * 7.5));
    CHECK(sample_trilinear(chain, uv, 1.25, clamp).x == Approx(0.75 * 2.5 + 0.25 * 7.5));
    CHECK(sample_trilinear(chain, uv, 2.0, clamp).x == Approx(7.5));
    // At uv (0.125, 0.625) (centre of texel (0, 2) = 8): level 0 → 8;
    // level 1: s = 0.125·2 − 0.5 = −0.25 → both columns clamp to column 0;
    // t = 0.625·2 − 0.5 = 0.75 → 0.25·2.5 + 0.75·10.5 = 8.5. λ = 0.5 → 8.25.
    CHECK(sample_trilinear(chain, {0.125, 0.625}, 0.5, clamp).x == Approx(8.25));
}

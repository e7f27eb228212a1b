// Lab4.T1 sample patterns and Lab4.T5a/b the Halton sequence and TAA jitter.
// Expected values are worked out by hand in the contract (antialiasing.hpp).
#include "support/catch.hpp"

#include <algorithm>
#include <set>

#include "aa_util.hpp"

using namespace aatest;

namespace {
std::vector<std::pair<long long, long long>> offsets(const SamplePattern& p) {
    std::vector<std::pair<long long, long long>> v;
    for (int s = 0; s < p.count; ++s)
        v.emplace_back(p.offset[static_cast<std::size_t>(s)].x, p.offset[static_cast<std::size_t>(s)].y);
    return v;
}
using Offsets = std::vector<std::pair<long long, long long>>;
}  // namespace

TEST_CASE("lab4.aa.patterns.ordered_grid", "[lab04][task:T1][points:2]") {
    CHECK(offsets(ordered_grid(1)) == Offsets{{0, 0}});
    CHECK(offsets(ordered_grid(2)) == Offsets{{-64, -64}, {64, -64}, {-64, 64}, {64, 64}});
    const SamplePattern g4 = ordered_grid(4);
    REQUIRE(g4.count == 16);
    const long long v[4] = {-96, -32, 32, 96};
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            INFO("sample (" << i << ", " << j << ") of the grid, index " << j * 4 + i);
            CHECK(g4.offset[static_cast<std::size_t>(j * 4 + i)].x == v[i]);
            CHECK(g4.offset[static_cast<std::size_t>(j * 4 + i)].y == v[j]);
        }
    CHECK_THROWS_AS(ordered_grid(3), InputError);
    CHECK_THROWS_AS(ordered_grid(0), InputError);
    CHECK_THROWS_AS(ordered_grid(8), InputError);  // 64 samples: more than kMaxSamples
}

TEST_CASE("lab4.aa.patterns.rotated_and_msaa", "[lab04][task:T1][points:2]") {
    const SamplePattern r = rotated_grid_4(), m = msaa4_pattern();
    CHECK(offsets(r) == Offsets{{32, 96}, {-96, 32}, {-32, -96}, {96, -32}});
    CHECK(offsets(m) == Offsets{{-32, 96}, {96, 32}, {-96, -32}, {32, -96}});
    for (const SamplePattern* p : {&r, &m}) {
        INFO((p == &r ? "rotated_grid_4()" : "msaa4_pattern()"));
        std::set<long long> xs, ys;
        long long sx = 0, sy = 0;
        for (const auto& [x, y] : offsets(*p)) {
            xs.insert(x);
            ys.insert(y);
            sx += x;
            sy += y;
        }
        CHECK(xs.size() == 4);  // no two samples share a column ...
        CHECK(ys.size() == 4);  // ... or a row
        CHECK(sx == 0);
        CHECK(sy == 0);
    }
}

TEST_CASE("lab4.aa.taa.halton", "[lab04][task:T5][points:2]") {
    CHECK(halton(0, 2) == 0.0);
    CHECK(halton(1, 2) == 0.5);
    CHECK(halton(2, 2) == 0.25);
    CHECK(halton(3, 2) == 0.75);
    CHECK(halton(1, 3) == Approx(1.0 / 3.0).epsilon(1e-15));
    CHECK(halton(2, 3) == Approx(2.0 / 3.0).epsilon(1e-15));
    CHECK(halton(3, 3) == Approx(1.0 / 9.0).epsilon(1e-15));
    CHECK(halton(5, 3) == Approx(7.0 / 9.0).epsilon(1e-15));  // 5 = 12 in base 3 -> 0.21 = 2/3 + 1/9
    // The first 3^3 values of base 3 are a permutation of {i / 27}.
    std::set<long long> seen;
    for (int i = 0; i < 27; ++i) seen.insert(std::llround(halton(i, 3) * 27.0));
    CHECK(seen.size() == 27);
    CHECK(*seen.rbegin() == 26);
    CHECK_THROWS_AS(halton(-1, 2), InputError);
    CHECK_THROWS_AS(halton(3, 1), InputError);
}

TEST_CASE("lab4.aa.taa.jitter", "[lab04][task:T5][points:1]") {
    CHECK(taa_jitter(0) == FixedVec2{0, -43});   // (1/2, 1/3)
    CHECK(taa_jitter(1) == FixedVec2{-64, 43});  // (1/4, 2/3)
    CHECK(taa_jitter(2) == FixedVec2{64, -100}); // (3/4, 1/9): (1/9 - 1/2)*256 = -99.6
    for (int f = 0; f < 64; ++f) {
        INFO("taa_jitter(" << f << ")");
        const FixedVec2 j = taa_jitter(f);
        CHECK(std::max(std::abs(j.x), std::abs(j.y)) <= kMaxSampleOffset);
    }
}

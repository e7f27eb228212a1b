// The engine's fast paths against the plain lab functions they stand in for, bit
// for bit (engine/include/rasterlab/engine/resolve.hpp, zbuffer.hpp). Built only
// with the reference labs: it checks the engine, not a student's lab.
#include "support/catch.hpp"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "04_antialiasing/antialiasing.hpp"
#include "05_visibility/visibility.hpp"
#include "rasterlab/engine/fast/depth_test_sse2.hpp"
#if defined(__SSE2__)
#include "rasterlab/engine/fast/resolve_sse2.hpp"
#endif

using namespace rasterlab;

namespace {

bool same_bits(const glm::vec4& a, const glm::vec4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Random values with the awkward ones mixed in: ±0, subnormals, huge, inf, NaN.
float awkward(std::mt19937& rng) {
    static const float special[] = {0.0f, -0.0f, 1.0f, -1.0f, 1e-40f, -1e-40f, 3e38f, -3e38f,
                                    std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                                    std::numeric_limits<float>::quiet_NaN()};
    std::uniform_int_distribution<int> pick(0, 9);
    if (pick(rng) == 0) return special[std::uniform_int_distribution<int>(0, 10)(rng)];
    return std::uniform_real_distribution<float>(-2.0f, 2.0f)(rng);
}

}  // namespace

#if defined(__SSE2__)
TEST_CASE("engine.fast.resolve_sse2_is_lab4_resolve", "[engine]") {
    std::mt19937 rng(1234);
    int cases = 0;
    for (int n = 1; n <= lab4::kMaxSamples; ++n)
        for (int rep = 0; rep < 400; ++rep) {
            std::vector<glm::vec4> s(static_cast<std::size_t>(n));
            for (glm::vec4& v : s) v = {awkward(rng), awkward(rng), awkward(rng), awkward(rng)};
            const glm::vec4 plain = lab4::resolve(s), fast = engine::fast::resolve_sse2(s);
            INFO("samples " << n << ", case " << rep << ": plain (" << plain.r << ", " << plain.g << ", " << plain.b
                            << ", " << plain.a << "), fast (" << fast.r << ", " << fast.g << ", " << fast.b << ", "
                            << fast.a << ")");
            REQUIRE(same_bits(plain, fast));
            ++cases;
        }
    CHECK(cases == 16 * 400);
}
#endif

TEST_CASE("engine.fast.depth_test_sse2_is_lab5_depth_test_tile", "[engine][extreme]") {
    std::mt19937 rng(99);
    const int W = 200, H = 150;  // tiles at the frame's right and top edges are partial
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    int compared = 0, passed_some = 0;
    for (int rep = 0; rep < 3000; ++rep) {
        // A tile of the 64×64 grid, a plane, a sample offset and a random mask.
        const int tx = 64 * std::uniform_int_distribution<int>(0, (W - 1) / 64)(rng);
        const int ty = 64 * std::uniform_int_distribution<int>(0, (H - 1) / 64)(rng);
        CoverageMask m;
        m.tile = {tx, ty, std::min(tx + 64, W), std::min(ty + 64, H)};
        lab5::DepthPlane p;
        p.x0 = tx + 64 * u01(rng);
        p.y0 = ty + 64 * u01(rng);
        p.d0 = u01(rng) * 1.2 - 0.1;  // a little outside [0, 1]: the clamp matters
        p.a = (u01(rng) - 0.5) * (rep % 7 == 0 ? 1.0 : 0.02);
        p.b = (u01(rng) - 0.5) * 0.02;
        if (rep % 97 == 0) p.a = std::numeric_limits<double>::quiet_NaN();  // a degenerate plane
        if (rep % 89 == 0) p.d0 = -0.0, p.a = 0.0, p.b = -0.0;               // depths of −0
        const lab3::FixedVec2 off{std::uniform_int_distribution<int>(-127, 127)(rng),
                                  std::uniform_int_distribution<int>(-127, 127)(rng)};
        const int kind = rep % 4;  // full rows, one run per row (a triangle), random bits, empty rows
        for (int j = 0; j < m.tile.height(); ++j) {
            std::uint64_t row = 0;
            const int w = m.tile.width();
            const std::uint64_t all = w == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << w) - 1;
            if (kind == 0) row = all;
            else if (kind == 1) {
                const int lo = std::uniform_int_distribution<int>(0, w - 1)(rng);
                const int hi = std::uniform_int_distribution<int>(lo, w)(rng);
                row = (hi - lo == 64) ? all : (((std::uint64_t{1} << (hi - lo)) - 1) << lo);
            } else if (kind == 2) row = (static_cast<std::uint64_t>(rng()) << 32 | rng()) & all;
            else row = (j % 5 == 0) ? all : 0;
            m.rows[static_cast<std::size_t>(j)] = row;
        }
        // The stored depths: random, with ties, ±0 and NaN among them.
        std::vector<float> stored(static_cast<std::size_t>(W) * H);
        for (float& d : stored) {
            const int k = std::uniform_int_distribution<int>(0, 19)(rng);
            d = k == 0 ? -0.0f : k == 1 ? std::numeric_limits<float>::quiet_NaN() : k == 2 ? 1.0f
                                                                                  : static_cast<float>(u01(rng));
        }
        for (const bool write : {true, false}) {
            std::vector<float> a = stored, b = stored;
            CoverageMask ma = m, mb = m;
            const int na = lab5::depth_test_tile(p, off, ma, {a.data(), W, H}, write);
            const int nb = engine::fast::depth_test_tile_sse2(p, off, mb, {b.data(), W, H}, write);
            INFO("case " << rep << " (mask kind " << kind << ", tile " << tx << "," << ty << ", write " << write
                         << ", plane a=" << p.a << " b=" << p.b << " d0=" << p.d0 << ")");
            REQUIRE(na == nb);
            REQUIRE(ma.rows == mb.rows);
            REQUIRE(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
            ++compared;
            passed_some += na > 0;
        }
    }
    CHECK(compared == 6000);
    CHECK(passed_some > 1000);  // the comparison is not between two empty results
}

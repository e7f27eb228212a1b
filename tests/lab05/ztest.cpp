// Lab5.T3: the per-tile depth test, against the exact plane (long double)
// within the contract's stated tolerance, and the z-buffer's defining
// properties: the nearest surface wins per pixel, whatever the submission order.
#include "support/catch.hpp"

#include <numeric>
#include <random>
#include <sstream>

#include "lab05_util.hpp"
#include "support/support.hpp"

using namespace lab5test;

namespace {

// The plane at the sample position, per pixel, in long double (no loop tricks,
// none of the contract's float steps): the exact depth up to ~1e-18.
long double exact_depth(const DepthPlane& p, FixedVec2 off, int x, int y) {
    const long double sx = x + 0.5L + off.x / 256.0L, sy = y + 0.5L + off.y / 256.0L;
    const long double d = static_cast<long double>(p.d0) + static_cast<long double>(p.a) * (sx - static_cast<long double>(p.x0)) +
                          static_cast<long double>(p.b) * (sy - static_cast<long double>(p.y0));
    return std::clamp(d, 0.0L, 1.0L);
}

struct Case {
    DepthPlane plane;
    FixedVec2 off;
    CoverageMask mask;
    std::vector<float> depth;
};

Case random_case(std::mt19937& rng, int w, int h, const PixelRect& tile) {
    std::uniform_real_distribution<double> u(0, 1), g(-0.02, 0.02);
    std::uniform_int_distribution<int> o(-128, 127);
    Case c;
    c.plane = {g(rng), g(rng), tile.x0 + 30 * u(rng), tile.y0 + 30 * u(rng), u(rng)};
    c.off = {o(rng), o(rng)};
    c.mask.tile = tile;
    for (int j = 0; j < tile.height(); ++j) {
        std::uint64_t r = (std::uint64_t(rng()) << 32) ^ rng();
        if (j % 7 == 3) r = ~std::uint64_t{0};   // full rows
        if (j % 11 == 5) r = 0;                  // empty rows
        if (tile.width() < 64) r &= (std::uint64_t{1} << tile.width()) - 1;
        c.mask.rows[static_cast<std::size_t>(j)] = r;
    }
    c.depth.resize(static_cast<std::size_t>(w) * h);
    for (float& d : c.depth) d = static_cast<float>(u(rng));
    return c;
}

// The reference with the mistake "depth test inverted" injected (for the grader's
// hints only): the same per-pixel search as reference_owner, but a fragment is kept
// when it is FARTHER than what the buffer holds, starting from `clear`. Against the
// usual clear value 1 nothing passes (an empty picture); cleared to 0, the farthest
// surface wins.
std::vector<int> inverted_depth_owner(const std::vector<STri>& tris, int w, int h, double clear) {
    std::vector<int> owner(static_cast<std::size_t>(w) * h, -1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double stored = clear;
            for (std::size_t i = 0; i < tris.size(); ++i) {
                if (!lab3test::reference_inside(snapped(tris[i]), x, y)) continue;
                const double d = reference_depth(tris[i], x, y);
                if (d > stored) {
                    stored = d;
                    owner[static_cast<std::size_t>(y) * w + x] = static_cast<int>(i);
                }
            }
        }
    return owner;
}

// On a wrong picture, when the grader asked for image reports: the student's and the
// reference's visible-triangle maps, with the inverted-depth-test variants.
void report_owner_maps(const std::vector<STri>& tris, const std::vector<int>& student, const std::vector<int>& ref,
                       int w, int h, long long wrong) {
    if (wrong == 0 || test::image_report_dir().empty()) return;
    test::offer_mistake_variant("depth_inverted", test::label_image(inverted_depth_owner(tris, w, h, 0.0), w, h));
    test::offer_mistake_variant("depth_nothing_passes",
                                test::label_image(inverted_depth_owner(tris, w, h, 1.0), w, h));
    test::ImageReport r;
    r.label = "visible triangle per pixel (a colour per triangle)";
    r.metric = "pixels with the wrong triangle";
    r.value = static_cast<double>(wrong);
    r.summary = std::to_string(wrong) + " pixels show another triangle than the nearest one";
    test::write_image_report(r, test::label_image(student, w, h), test::label_image(ref, w, h));
}

}  // namespace

TEST_CASE("lab5.ztest.matches_per_pixel_reference", "[lab05][task:T3][points:6]") {
    // Every covered sample against the exact plane (long double), within the
    // contract's stated tolerance depth_tolerance(p) = 2⁻²¹·(1 + 64(|a| + |b|)):
    // any evaluation in double, or per row in double and along it in float, is
    // right. Where the exact depth is clearly nearer than the stored one (by
    // more than the tolerance) the bit must stay and the stored depth become dz;
    // clearly farther, the bit must go and the stored depth stay, bit for bit;
    // within the tolerance of a tie either answer is right if it is consistent
    // (kept: the new depth is below the old one and near the exact depth;
    // rejected: unchanged). Uncovered pixels and the count are exact.
    std::mt19937 rng(55);
    const int w = 150, h = 100;
    long long decided = 0, ties = 0;
    for (const PixelRect tile : {PixelRect{0, 0, 64, 64}, PixelRect{64, 64, 128, 100}, PixelRect{128, 0, 150, 64}}) {
        for (int rep = 0; rep < 20; ++rep) {
            Case c = random_case(rng, w, h, tile);
            INFO("tile [" << tile.x0 << ", " << tile.x1 << ") x [" << tile.y0 << ", " << tile.y1 << "), random case " << rep
                          << ": plane a " << c.plane.a << ", b " << c.plane.b << ", x0 " << c.plane.x0 << ", y0 "
                          << c.plane.y0 << ", d0 " << c.plane.d0 << "; sample offset (" << c.off.x << ", " << c.off.y
                          << ")/256 px");
            const std::vector<float> before = c.depth;
            const CoverageMask in = c.mask;
            const double tol = depth_tolerance(c.plane);
            const int left = depth_test_tile(c.plane, c.off, c.mask, DepthTarget{c.depth.data(), w, h}, true);
            std::ostringstream first;
            first.precision(9);
            int wrong = 0;
            auto report = [&](int x, int y, const char* what, double exact) {
                const std::size_t k = static_cast<std::size_t>(y) * w + x;
                if (++wrong <= 3)
                    first << "pixel (" << x << ", " << y << "): " << what << " (bit " << c.mask.covered(x, y) << ", depth "
                          << before[k] << " -> " << c.depth[k] << ", exact sample depth " << exact << "); ";
            };
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const std::size_t k = static_cast<std::size_t>(y) * w + x;
                    const bool inside = x >= tile.x0 && x < tile.x1 && y >= tile.y0 && y < tile.y1;
                    if (!inside || !in.covered(x, y)) {
                        if (inside && c.mask.covered(x, y)) report(x, y, "a bit set that was not", 0);
                        if (c.depth[k] != before[k]) report(x, y, "an uncovered depth changed", 0);
                        continue;
                    }
                    const double e = static_cast<double>(exact_depth(c.plane, c.off, x, y));
                    const bool kept = c.mask.covered(x, y);
                    if (kept && !(c.depth[k] < before[k] && std::abs(c.depth[k] - e) <= tol))
                        report(x, y, "kept, but the stored depth is not a nearer dz", e);
                    if (!kept && c.depth[k] != before[k]) report(x, y, "rejected, but the stored depth changed", e);
                    if (std::abs(e - before[k]) <= tol) {
                        ++ties;
                    } else {
                        ++decided;
                        if (kept != (e < before[k])) report(x, y, kept ? "kept though farther" : "rejected though nearer", e);
                    }
                }
            bool new_bits = false;  // no bit may appear, in the tile or beyond it
            for (std::size_t j = 0; j < c.mask.rows.size(); ++j) new_bits = new_bits || (c.mask.rows[j] & ~in.rows[j]) != 0;
            INFO(first.str());
            CHECK(wrong == 0);
            CHECK_FALSE(new_bits);
            CHECK(left == c.mask.count());
        }
    }
    INFO(decided << " decided samples, " << ties << " within the tolerance of a tie");
    CHECK(decided > 50000);
    CHECK(ties < decided / 1000);  // the tolerance leaves almost every sample decided
}

TEST_CASE("lab5.ztest.write_false_and_equal_depth", "[lab05][task:T3][points:3]") {
    const int w = 64, h = 64;
    std::vector<float> depth(static_cast<std::size_t>(w) * h, kDepthClear);
    const DepthPlane flat{0, 0, 0, 0, 0.5};
    CoverageMask m;
    m.tile = {0, 0, 64, 64};
    m.rows.fill(~std::uint64_t{0});
    // write = false: everything passes against the clear value, nothing is stored.
    CHECK(depth_test_tile(flat, FixedVec2{0, 0}, m, DepthTarget{depth.data(), w, h}, false) == 64 * 64);
    CHECK(std::all_of(depth.begin(), depth.end(), [](float d) { return d == kDepthClear; }));
    // Stored now; the same depth again fails (LESS), the bits are cleared.
    m.rows.fill(~std::uint64_t{0});
    CHECK(depth_test_tile(flat, FixedVec2{0, 0}, m, DepthTarget{depth.data(), w, h}, true) == 64 * 64);
    CHECK(std::all_of(depth.begin(), depth.end(), [](float d) { return d == 0.5f; }));
    m.rows.fill(~std::uint64_t{0});
    CHECK(depth_test_tile(flat, FixedVec2{0, 0}, m, DepthTarget{depth.data(), w, h}, true) == 0);
    CHECK(m.count() == 0);
    // A tilted plane drawn twice: whatever rounding dz has, the second draw
    // compares the same dz with itself and fails everywhere (LESS on the stored
    // float, exact by design), with and without a sample offset.
    for (const FixedVec2 off : {FixedVec2{0, 0}, FixedVec2{-93, 57}}) {
        INFO("offset (" << off.x << ", " << off.y << ")");
        std::vector<float> t(static_cast<std::size_t>(w) * h, kDepthClear);
        const DepthPlane tilted{0.00523456789, -0.00387654321, 17.3, 40.1, 0.41};  // d in [0.22, 0.82]
        m.rows.fill(~std::uint64_t{0});
        CHECK(depth_test_tile(tilted, off, m, DepthTarget{t.data(), w, h}, true) == 64 * 64);
        m.rows.fill(~std::uint64_t{0});
        CHECK(depth_test_tile(tilted, off, m, DepthTarget{t.data(), w, h}, true) == 0);
        CHECK(m.count() == 0);
    }
    // Depth beyond [0, 1] is clamped: a plane at −3 stores 0, one at 7 stores 1 (and fails against 1).
    std::vector<float> d2(static_cast<std::size_t>(w) * h, kDepthClear);
    m.rows.fill(1);
    CHECK(depth_test_tile(DepthPlane{0, 0, 0, 0, 7.0}, FixedVec2{0, 0}, m, DepthTarget{d2.data(), w, h}, true) == 0);
    m.rows.fill(1);
    CHECK(depth_test_tile(DepthPlane{0, 0, 0, 0, -3.0}, FixedVec2{0, 0}, m, DepthTarget{d2.data(), w, h}, true) == 64);
    CHECK(d2[0] == 0.0f);
}

TEST_CASE("lab5.ztest.touches_only_the_mask", "[lab05][task:T3][points:2]") {
    // A 200x130 target filled with a canary; a tile in the middle; only the
    // mask's pixels may change.
    const int w = 200, h = 130;
    std::vector<float> depth(static_cast<std::size_t>(w) * h, 0.75f);
    const PixelRect tile{64, 64, 128, 128};
    CoverageMask m;
    m.tile = tile;
    for (int j = 0; j < 64; ++j) m.rows[static_cast<std::size_t>(j)] = j % 2 ? 0xF0F0F0F0F0F0F0F0ull : 0x8000000000000001ull;
    const CoverageMask before = m;
    const int left = depth_test_tile(DepthPlane{0, 0, 0, 0, 0.25}, FixedVec2{0, 0}, m, DepthTarget{depth.data(), w, h}, true);
    CHECK(left == before.count());
    CHECK(m.rows == before.rows);
    long long changed = 0, wrong = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float d = depth[static_cast<std::size_t>(y) * w + x];
            if (d != 0.75f) ++changed;
            if ((d == 0.25f) != before.covered(x, y)) ++wrong;
        }
    CHECK(changed == before.count());
    CHECK(wrong == 0);
}

TEST_CASE("lab5.zbuffer.nearest_wins_in_any_order", "[lab05][task:T3][points:6]") {
    // Random overlapping triangles at random tilts (they interpenetrate): the
    // z-buffer's picture equals the per-pixel nearest surface (reference), and
    // is the same for every one of 12 random submission orders.
    const int w = 100, h = 80;
    std::mt19937 rng(505);
    std::uniform_real_distribution<double> x(-10, 110), y(-10, 90), z(-0.9, 0.9);
    std::vector<STri> tris;
    for (int i = 0; i < 14; ++i) tris.push_back({{glm::dvec3(x(rng), y(rng), z(rng)), glm::dvec3(x(rng), y(rng), z(rng)),
                                                  glm::dvec3(x(rng), y(rng), z(rng))}});
    const std::vector<int> ref = reference_owner(tris, w, h);
    std::vector<int> order(tris.size());
    std::iota(order.begin(), order.end(), 0);
    const std::vector<int> first = zbuffer_owner(tris, order, w, h);
    long long ties = 0, covered = 0;
    for (int o : ref) ties += o == -2, covered += o >= 0;
    CHECK(ties < 40);  // the scene has few near-ties: the comparison means something
    CHECK(covered > 3000);
    CHECK(differing(first, ref) == 0);
    report_owner_maps(tris, first, ref, w, h, differing(first, ref));
    for (int rep = 0; rep < 12; ++rep) {
        std::shuffle(order.begin(), order.end(), rng);
        INFO("permutation " << rep);
        CHECK(zbuffer_owner(tris, order, w, h) == first);
    }
}

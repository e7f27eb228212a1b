// Hidden Lab 3 tests: harder coverage properties. References as in the public
// tests (exact 128-bit cross products, exactly-once coverage of meshes).
#include "support/catch.hpp"

#include <algorithm>
#include <random>

#include "../lab03_util.hpp"

using namespace lab3test;

TEST_CASE("lab3.coverage.random_triangulations", "[lab03][task:T6][points:4][hidden]") {
    // Vertices exactly on pixel centres (jitter 0) put many edges through
    // centres; small cells make slivers-free but dense meshes; sizes are not
    // multiples of 64.
    for (unsigned seed : {21u, 22u}) {
        INFO("seed " << seed);
        const std::vector<int> on_centres = coverage_counts(grid_mesh(257, 131, 40, 21, 0.0, seed), 257, 131, CullMode::back);
        INFO("grid_mesh(257, 131, 40, 21, jitter 0, seed " << seed << "): " << count_mismatches(on_centres, 257, 1));
        CHECK(all_equal(on_centres, 1));
        const std::vector<int> jittered = coverage_counts(grid_mesh(150, 90, 30, 18, 0.49, seed + 100), 150, 90, CullMode::back);
        INFO("grid_mesh(150, 90, 30, 18, jitter 0.49, seed " << seed + 100 << "): " << count_mismatches(jittered, 150, 1));
        CHECK(all_equal(jittered, 1));
    }
}

TEST_CASE("lab3.coverage.draw_order", "[lab03][task:T6][points:3][hidden]") {
    // Which triangle owns a pixel does not depend on the order they are drawn in.
    std::vector<Tri> mesh = grid_mesh(120, 80, 9, 6, 0.4, 7);
    std::vector<int> owner_a, owner_b;
    coverage_counts(mesh, 120, 80, CullMode::back, &owner_a);
    std::vector<int> perm(mesh.size());
    for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = static_cast<int>(i);
    std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
    std::vector<Tri> shuffled;
    for (int i : perm) shuffled.push_back(mesh[static_cast<std::size_t>(i)]);
    const std::vector<int> counts = coverage_counts(shuffled, 120, 80, CullMode::back, &owner_b);
    INFO("grid_mesh(120, 80, 9, 6, 0.4, seed 7) drawn in the order of std::shuffle with mt19937(3): "
         << count_mismatches(counts, 120, 1));
    CHECK(all_equal(counts, 1));
    int differ = 0;
    std::ostringstream first;
    for (std::size_t p = 0; p < owner_b.size(); ++p)
        if ((owner_b[p] < 0 || perm[static_cast<std::size_t>(owner_b[p])] != owner_a[p]) && ++differ <= 3)
            first << "pixel (" << p % 120 << ", " << p / 120 << ") owned by mesh triangle "
                  << (owner_b[p] < 0 ? -1 : perm[static_cast<std::size_t>(owner_b[p])]) << " instead of " << owner_a[p] << "; ";
    INFO(first.str());
    CHECK(differ == 0);
}

TEST_CASE("lab3.coverage.slivers", "[lab03][task:T6][points:2][hidden][extreme]") {
    // Needle-thin triangles: one fixed unit wide, or fans of them around a centre.
    const Tri needle{FixedVec2{256 * 2, 256 * 3 + 100}, FixedVec2{256 * 90, 256 * 40 + 128}, FixedVec2{256 * 2 + 1, 256 * 3 + 100}};
    int wrong = 0;
    const std::vector<int> c = coverage_counts({needle}, 100, 50, CullMode::none);
    REQUIRE(!c.empty());
    std::ostringstream first;
    for (int y = 0; y < 50; ++y)
        for (int x = 0; x < 100; ++x)
            if ((c[static_cast<std::size_t>(y) * 100 + x] == 1) != reference_inside(needle, x, y) && ++wrong <= 3)
                first << "pixel (" << x << ", " << y << ") " << (reference_inside(needle, x, y) ? "not covered" : "covered")
                      << "; ";
    INFO("the needle " << show(needle) << ": " << first.str());
    CHECK(wrong == 0);
    // 400 slivers fanning from one centre to a rim outside the screen.
    const FixedVec2 centre = px(31.5, 17.5);
    std::vector<Tri> fan;
    const int n = 400;
    std::vector<FixedVec2> rim;
    for (int i = 0; i < n; ++i) {  // a square rim, walked counter-clockwise
        const double t = 4.0 * i / n;
        double x, y;
        if (t < 1) { x = 200; y = -200 + 400 * t; }
        else if (t < 2) { x = 200 - 400 * (t - 1); y = 200; }
        else if (t < 3) { x = -200; y = 200 - 400 * (t - 2); }
        else { x = -200 + 400 * (t - 3); y = -200; }
        rim.push_back(px(x, y));
    }
    for (int i = 0; i < n; ++i) fan.push_back({centre, rim[static_cast<std::size_t>(i)], rim[static_cast<std::size_t>((i + 1) % n)]});
    const std::vector<int> slivers = coverage_counts(fan, 64, 40, CullMode::back);
    INFO("400 slivers around " << show(centre) << ": " << count_mismatches(slivers, 64, 1));
    CHECK(all_equal(slivers, 1));
}

TEST_CASE("lab3.coverage.huge_coordinates", "[lab03][task:T6][points:2][hidden][extreme]") {
    // Two triangles with vertices about 1e6 pixels away, sharing a diagonal that
    // crosses the screen: products of coordinates reach ~2^57, int64 holds them.
    const FixedVec2 a = px(-1000000, -1000000), b = px(1000000, -999000), c = px(999000, 1000000), d = px(-1000000, 1000000);
    const std::vector<Tri> quad{{a, b, c}, {a, c, d}};
    const std::vector<int> counts = coverage_counts(quad, 100, 70, CullMode::back);
    INFO("the quad " << show(quad[0]) << " + " << show(quad[1]) << ": " << count_mismatches(counts, 100, 1));
    CHECK(all_equal(counts, 1));
    std::vector<int> owner;
    coverage_counts(quad, 100, 70, CullMode::back, &owner);
    int wrong = 0;
    for (int y = 0; y < 70; ++y)
        for (int x = 0; x < 100; ++x)
            wrong += (owner[static_cast<std::size_t>(y) * 100 + x] == 0) != reference_inside(quad[0], x, y);
    CHECK(wrong == 0);
}

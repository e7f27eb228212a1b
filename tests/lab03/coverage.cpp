// Lab3.T6 — cover_tile. References: an exact 128-bit evaluation of the notes'
// cross products (lab03_util.hpp), and the property that triangles sharing
// edges cover every pixel centre exactly once.
#include "support/catch.hpp"

#include <cmath>
#include <numbers>

#include "lab03_util.hpp"

using namespace lab3test;

namespace {
// Compares the coverage of single triangles with the exact reference.
void check_against_reference(const Tri& t, int w, int h) {
    const std::vector<int> got = coverage_counts({t}, w, h, CullMode::none);
    REQUIRE(got.size() == static_cast<std::size_t>(w) * h);  // empty: cover_tile's count disagreed with its mask
    int wrong = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if ((got[static_cast<std::size_t>(y) * w + x] == 1) != reference_inside(t, x, y)) ++wrong;
    CHECK(wrong == 0);
}
}  // namespace

TEST_CASE("lab3.coverage.single_vs_reference", "[lab03][points:5]") {
    check_against_reference({px(3.3, 2.1), px(90.7, 20.4), px(40.2, 70.9)}, 100, 80);
    check_against_reference({px(10, 10), px(60, 10), px(10, 60)}, 100, 80);          // edges along pixel boundaries
    check_against_reference({px(10.5, 10.5), px(60.5, 10.5), px(10.5, 60.5)}, 100, 80);  // edges through centres
    check_against_reference({px(95, 5), px(-20, 30), px(70, 79)}, 100, 80);          // crosses tile and screen edges
    // By hand: the square [10,20]² split along its diagonal (which runs through
    // centres) holds the 10 x 10 centres 10.5 .. 19.5, each once.
    const std::vector<int> sq = coverage_counts({{px(10, 10), px(20, 10), px(20, 20)}, {px(10, 10), px(20, 20), px(10, 20)}}, 32, 32);
    int total = 0;
    for (int c : sq) total += c;
    CHECK(total == 100);
}

TEST_CASE("lab3.coverage.fan_exactly_once", "[lab03][points:5]") {
    // A fan around a point on a pixel centre, rim far outside the screen: the
    // union is a convex polygon containing the screen, every centre once.
    const int w = 150, h = 100, n = 24;
    const FixedVec2 centre = px(70.5, 40.5);
    std::vector<FixedVec2> rim;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        rim.push_back({centre.x + static_cast<std::int64_t>(std::llround(400 * 256 * std::cos(a))),
                       centre.y + static_cast<std::int64_t>(std::llround(400 * 256 * std::sin(a)))});
    }
    // Axis-aligned spokes through pixel centres too (i = 0, 6, 12, 18 are exactly horizontal/vertical).
    rim[0] = {centre.x + 400 * 256, centre.y};
    rim[6] = {centre.x, centre.y + 400 * 256};
    rim[12] = {centre.x - 400 * 256, centre.y};
    rim[18] = {centre.x, centre.y - 400 * 256};
    std::vector<Tri> fan;
    for (int i = 0; i < n; ++i) fan.push_back({centre, rim[static_cast<std::size_t>(i)], rim[static_cast<std::size_t>((i + 1) % n)]});
    CHECK(all_equal(coverage_counts(fan, w, h, CullMode::back), 1));
}

TEST_CASE("lab3.coverage.grid_exactly_once", "[lab03][points:5]") {
    // Jittered grids with random diagonals (the screen is not a multiple of the tile size).
    for (unsigned seed : {1u, 2u, 3u}) {
        INFO("seed " << seed);
        CHECK(all_equal(coverage_counts(grid_mesh(200, 130, 13, 9, 0.45, seed), 200, 130, CullMode::back), 1));
    }
}

TEST_CASE("lab3.coverage.vertex_order", "[lab03][points:3]") {
    // Rotating a triangle's vertices changes nothing; reversing them (clockwise,
    // drawn without culling) changes nothing either.
    const std::vector<Tri> mesh = grid_mesh(130, 70, 7, 5, 0.3, 11);
    std::vector<int> owner0, owner1, owner2;
    const std::vector<int> c0 = coverage_counts(mesh, 130, 70, CullMode::none, &owner0);
    std::vector<Tri> rotated, reversed;
    for (std::size_t i = 0; i < mesh.size(); ++i) {
        const Tri& t = mesh[i];
        rotated.push_back(i % 2 ? Tri{t[1], t[2], t[0]} : Tri{t[2], t[0], t[1]});
        reversed.push_back({t[0], t[2], t[1]});
    }
    CHECK(coverage_counts(rotated, 130, 70, CullMode::none, &owner1) == c0);
    CHECK(owner1 == owner0);
    CHECK(coverage_counts(reversed, 130, 70, CullMode::none, &owner2) == c0);
    CHECK(owner2 == owner0);
    // ... and culling removes exactly the reversed ones.
    CHECK(all_equal(coverage_counts(reversed, 130, 70, CullMode::back), 0));
}

TEST_CASE("lab3.coverage.top_left.shared_edge", "[lab03][points:4][extreme]") {
    // Two triangles sharing an edge that passes exactly through pixel centres,
    // horizontally, vertically and diagonally: each centre on it is owned once.
    const int w = 16, h = 16;
    const std::vector<std::vector<Tri>> cases = {
        {{px(0, 0), px(16, 0), px(16, 8.5)}, {px(0, 0), px(16, 8.5), px(0, 8.5)},
         {px(0, 8.5), px(16, 8.5), px(16, 16)}, {px(0, 8.5), px(16, 16), px(0, 16)}},      // y = 8.5 shared
        {{px(0, 0), px(7.5, 0), px(7.5, 16)}, {px(0, 0), px(7.5, 16), px(0, 16)},
         {px(7.5, 0), px(16, 0), px(16, 16)}, {px(7.5, 0), px(16, 16), px(7.5, 16)}},      // x = 7.5 shared
        {{px(0.5, 0.5), px(15.5, 0.5), px(15.5, 15.5)}, {px(0.5, 0.5), px(15.5, 15.5), px(0.5, 15.5)}},  // diagonal
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        INFO("case " << i);
        const std::vector<int> c = coverage_counts(cases[i], w, h, CullMode::back);
        REQUIRE(c.size() == static_cast<std::size_t>(w * h));
        int twice = 0;
        for (int v : c) twice += v > 1;
        CHECK(twice == 0);
        if (i < 2) CHECK(all_equal(c, 1));
    }
    // The square [0.5, 15.5]² owns the centres on its left edge (x = 0.5) and
    // its top edge (y = 15.5, inside below), not those on its right and bottom
    // edges: columns 0..14 x rows 1..15 = 225 pixels.
    int total = 0;
    for (int v : coverage_counts(cases[2], w, h, CullMode::back)) total += v;
    CHECK(total == 225);
}

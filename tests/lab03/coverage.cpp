// Lab3.T6 — cover_tile. References: an exact 128-bit evaluation of the notes'
// cross products (lab03_util.hpp), and the property that triangles sharing
// edges cover every pixel centre exactly once.
#include "support/catch.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "lab03_util.hpp"

using namespace lab3test;

namespace {
// Compares the coverage of single triangles with the exact reference.
void check_against_reference(const Tri& t, int w, int h) {
    INFO(show(t) << " on a " << w << " x " << h << " screen");
    const std::vector<int> got = coverage_counts({t}, w, h, CullMode::none);
    REQUIRE(got.size() == static_cast<std::size_t>(w) * h);  // empty: cover_tile's count disagreed with its mask
    int wrong = 0;
    std::ostringstream first;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool in = reference_inside(t, x, y);
            if ((got[static_cast<std::size_t>(y) * w + x] == 1) != in && ++wrong <= 3)
                first << "pixel (" << x << ", " << y << ") with centre (" << x + 0.5 << ", " << y + 0.5 << ") is "
                      << (in ? "inside but not covered" : "covered but outside") << "; ";
        }
    INFO(first.str());
    CHECK(wrong == 0);
}
}  // namespace

TEST_CASE("lab3.coverage.single_vs_reference", "[lab03][task:T6][points:5]") {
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

TEST_CASE("lab3.coverage.fan_exactly_once", "[lab03][task:T6][points:5]") {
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
    std::vector<int> owner;
    const std::vector<int> c = coverage_counts(fan, w, h, CullMode::back, &owner);
    INFO("a fan of " << n << " triangles around " << show(centre) << ": " << count_mismatches(c, w, 1));
    CHECK(all_equal(c, 1));
}

TEST_CASE("lab3.coverage.grid_exactly_once", "[lab03][task:T6][points:5]") {
    // Jittered grids with random diagonals (the screen is not a multiple of the tile size).
    for (unsigned seed : {1u, 2u, 3u}) {
        INFO("grid_mesh(200, 130, 13, 9, 0.45, seed " << seed << ")");
        const std::vector<int> c = coverage_counts(grid_mesh(200, 130, 13, 9, 0.45, seed), 200, 130, CullMode::back);
        INFO(count_mismatches(c, 200, 1));
        CHECK(all_equal(c, 1));
    }
}

TEST_CASE("lab3.coverage.vertex_order", "[lab03][task:T6][points:3]") {
    // Rotating a triangle's vertices changes nothing; reversing them (clockwise,
    // drawn without culling) changes nothing either.
    // Every vertex order of every triangle of the mesh is tried, one order at a
    // time for the whole mesh (plus a mix of the two rotations); a failure names
    // the order and the first pixels whose count or owning triangle changed,
    // and then the first triangle that alone covers differently in that order.
    const int w = 130, h = 70;
    const std::vector<Tri> mesh = grid_mesh(w, h, 7, 5, 0.3, 11);
    std::vector<int> owner0;
    const std::vector<int> c0 = coverage_counts(mesh, w, h, CullMode::none, &owner0);
    struct Order {
        const char* name;
        std::array<int, 3> perm;  // new vertex k = old vertex perm[k]
        bool clockwise;
    };
    const Order orders[] = {{"rotated (v1, v2, v0)", {1, 2, 0}, false}, {"rotated (v2, v0, v1)", {2, 0, 1}, false},
                            {"reversed (v0, v2, v1)", {0, 2, 1}, true}, {"reversed (v2, v1, v0)", {2, 1, 0}, true},
                            {"reversed (v1, v0, v2)", {1, 0, 2}, true}};
    auto permuted = [](const Tri& t, const std::array<int, 3>& p) {
        return Tri{t[static_cast<std::size_t>(p[0])], t[static_cast<std::size_t>(p[1])], t[static_cast<std::size_t>(p[2])]};
    };
    // The first triangle whose own coverage changes under the order (or "").
    auto first_changed_triangle = [&](const std::array<int, 3>& p) {
        for (std::size_t i = 0; i < mesh.size(); ++i)
            if (coverage_counts({permuted(mesh[i], p)}, w, h, CullMode::none) != coverage_counts({mesh[i]}, w, h, CullMode::none))
                return "mesh triangle " + std::to_string(i) + ", " + show(mesh[i]) + ", covers other pixels as " +
                       show(permuted(mesh[i], p));
        return std::string();
    };
    for (const Order& o : orders) {
        std::vector<Tri> m;
        for (const Tri& t : mesh) m.push_back(permuted(t, o.perm));
        std::vector<int> owner;
        const std::vector<int> c = coverage_counts(m, w, h, CullMode::none, &owner);
        INFO("every triangle's vertices in the order " << o.name << " (not culled)");
        INFO(first_differences(c, c0, w, "count") << first_differences(owner, owner0, w, "owning triangle"));
        const bool same = c == c0 && owner == owner0;
        const std::string culprit = same ? std::string() : first_changed_triangle(o.perm);
        INFO(culprit);
        CHECK(c == c0);
        CHECK(owner == owner0);
        if (o.clockwise) {
            // ... and culling removes exactly the reversed ones.
            const std::vector<int> culled = coverage_counts(m, w, h, CullMode::back);
            INFO("culling back faces, order " << o.name << ": " << count_mismatches(culled, w, 0));
            CHECK(all_equal(culled, 0));
        }
    }
    // The two rotations mixed within one mesh (odd triangles one way, even the other).
    std::vector<Tri> rotated;
    for (std::size_t i = 0; i < mesh.size(); ++i) {
        const Tri& t = mesh[i];
        rotated.push_back(i % 2 ? Tri{t[1], t[2], t[0]} : Tri{t[2], t[0], t[1]});
    }
    std::vector<int> owner1;
    const std::vector<int> c1 = coverage_counts(rotated, w, h, CullMode::none, &owner1);
    INFO("odd triangles rotated (v1, v2, v0), even ones (v2, v0, v1): "
         << first_differences(c1, c0, w, "count") << first_differences(owner1, owner0, w, "owning triangle"));
    CHECK(c1 == c0);
    CHECK(owner1 == owner0);
}

TEST_CASE("lab3.coverage.top_left.shared_edge", "[lab03][task:T6][points:4][extreme]") {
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
    const char* names[] = {"the horizontal edge y = 8.5", "the vertical edge x = 7.5",
                           "the diagonal of the square [0.5, 15.5]²"};
    for (std::size_t i = 0; i < cases.size(); ++i) {
        INFO("case " << i << ": triangles sharing " << names[i]);
        const std::vector<int> c = coverage_counts(cases[i], w, h, CullMode::back);
        REQUIRE(c.size() == static_cast<std::size_t>(w * h));
        int twice = 0;
        std::ostringstream first;
        for (std::size_t k = 0; k < c.size(); ++k)
            if (c[k] > 1 && ++twice <= 3) first << "pixel (" << k % w << ", " << k / w << ") covered " << c[k] << " times; ";
        INFO(first.str());
        CHECK(twice == 0);
        if (i < 2) {
            INFO(count_mismatches(c, w, 1));
            CHECK(all_equal(c, 1));
        }
    }
    // The square [0.5, 15.5]² owns the centres on its left edge (x = 0.5) and
    // its top edge (y = 15.5, inside below), not those on its right and bottom
    // edges: columns 0..14 x rows 1..15 = 225 pixels.
    int total = 0;
    for (int v : coverage_counts(cases[2], w, h, CullMode::back)) total += v;
    CHECK(total == 225);
}

namespace {
// Exact (128-bit) position of pixel (x, y)'s centre against a counter-clockwise
// polygon: +1 strictly inside every edge, 0 on an edge, −1 outside some edge.
int against_convex_polygon(const std::vector<FixedVec2>& poly, int x, int y) {
    __extension__ typedef __int128 I;
    const I sx = I(x) * 256 + 128, sy = I(y) * 256 + 128;
    int result = 1;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const FixedVec2& p = poly[i];
        const FixedVec2& q = poly[(i + 1) % poly.size()];
        const I e = I(q.x - p.x) * (sy - p.y) - I(q.y - p.y) * (sx - p.x);
        if (e < 0) return -1;
        if (e == 0) result = 0;
    }
    return result;
}
// Twice the signed area by the shoelace formula, exact.
std::int64_t shoelace2(const std::vector<FixedVec2>& poly) {
    std::int64_t a = 0;
    for (std::size_t i = 0; i < poly.size(); ++i) {
        const FixedVec2& p = poly[i];
        const FixedVec2& q = poly[(i + 1) % poly.size()];
        a += p.x * q.y - q.x * p.y;
    }
    return a;
}
}  // namespace

TEST_CASE("lab3.errata.polygon_into_triangles", "[lab03][task:T6][points:0]") {
    // The notes (Triangle Meshes, 优点): "任何多边形都可以拆成多边形" — meant: into
    // TRIANGLES (三角形). The frame relies on it: a clipped triangle is a convex
    // polygon, drawn as a fan of triangles around its vertex 0 (draw.hpp). Here
    // a convex hexagon is fanned, and a non-convex L-shaped hexagon is split
    // into four triangles by hand. Expected values by analysis: the triangles'
    // areas add up to the polygon's (shoelace formula), and every pixel centre
    // strictly inside the polygon is covered exactly once, none outside it.
    const int w = 40, h = 30;
    const std::vector<FixedVec2> hexagon = {px(3.3, 2.2),   px(30.1, 4.7),  px(37.6, 15.3),
                                            px(28.9, 27.4), px(8.2, 26.1),  px(1.7, 13.9)};
    std::vector<Tri> fan;
    for (std::size_t k = 1; k + 1 < hexagon.size(); ++k) fan.push_back({hexagon[0], hexagon[k], hexagon[k + 1]});
    std::int64_t area2 = 0;
    for (const Tri& t : fan) {
        TriangleSetup s;
        INFO("fan " << show(t));
        REQUIRE(setup_triangle(t, CullMode::back, s));
        area2 += s.area2;
    }
    CHECK(area2 == shoelace2(hexagon));
    const std::vector<int> c = coverage_counts(fan, w, h, CullMode::back);
    REQUIRE(c.size() == static_cast<std::size_t>(w * h));
    int wrong = 0;
    std::ostringstream first;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const int where = against_convex_polygon(hexagon, x, y);
            const int n = c[static_cast<std::size_t>(y * w + x)];
            const bool ok = where > 0 ? n == 1 : where < 0 ? n == 0 : n <= 1;
            if (!ok && ++wrong <= 3)
                first << "pixel (" << x << ", " << y << ") " << (where > 0 ? "inside" : where < 0 ? "outside" : "on the rim")
                      << " covered " << n << " times; ";
        }
    INFO("the hexagon's fan: " << first.str());
    CHECK(wrong == 0);

    // Non-convex: the L (0.3,0.3) (20.3,0.3) (20.3,8.3) (8.3,8.3) (8.3,24.3) (0.3,24.3),
    // split at the inner corner (8.3, 8.3) into four triangles. Its area is
    // 20·8 + 8·16 = 288 px², and the centres inside are those of [0.5, 19.5] x
    // [0.5, 7.5] (20·8) plus [0.5, 7.5] x [8.5, 23.5] (8·16): 288 as well.
    const FixedVec2 a = px(0.3, 0.3), b = px(20.3, 0.3), cc = px(20.3, 8.3), d = px(8.3, 8.3), e = px(8.3, 24.3),
                    f = px(0.3, 24.3);
    const std::vector<Tri> ell = {{a, b, cc}, {a, cc, d}, {a, d, e}, {a, e, f}};
    std::int64_t ell2 = 0;
    for (const Tri& t : ell) {
        TriangleSetup s;
        INFO("L piece " << show(t));
        REQUIRE(setup_triangle(t, CullMode::back, s));
        ell2 += s.area2;
    }
    CHECK(ell2 == 2 * 288 * 256 * 256);
    CHECK(ell2 == shoelace2({a, b, cc, d, e, f}));
    const std::vector<int> l = coverage_counts(ell, w, h, CullMode::back);
    REQUIRE(l.size() == static_cast<std::size_t>(w * h));
    int covered = 0, twice = 0;
    for (int v : l) {
        covered += v > 0;
        twice += v > 1;
    }
    CHECK(twice == 0);
    CHECK(covered == 288);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const bool inside = (x < 20 && y < 8) || (x < 8 && y < 24);
            if ((l[static_cast<std::size_t>(y * w + x)] == 1) != inside) {
                INFO("the L: pixel (" << x << ", " << y << ") should be " << (inside ? "covered" : "empty"));
                CHECK(false);
                y = h;  // report the first only
                break;
            }
        }
}

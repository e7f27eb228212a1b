// Lab3.T5 — setup_triangle. Expected values: cross products by hand.
#include "support/catch.hpp"

#include "lab03_util.hpp"

using namespace lab3test;

namespace {
std::int64_t eval(const Edge& e, const FixedVec2& p) { return e.a * p.x + e.b * p.y + e.c; }
}  // namespace

TEST_CASE("lab3.setup.area_and_edges", "[lab03][task:T5][points:4]") {
    // Counter-clockwise right triangle with legs of 4 and 3 pixels: area2 = 12 px² = 12·256² units.
    const Tri t{px(1, 1), px(5, 1), px(1, 4)};
    TriangleSetup s;
    REQUIRE(setup_triangle(t, CullMode::back, s));
    CHECK(s.front);
    CHECK(s.area2 == 12 * 256 * 256);
    CHECK(s.v == t);
    for (std::size_t i = 0; i < 3; ++i) {
        // edge i is opposite vertex i: 0 on its two endpoints, area2 at vertex i.
        INFO("edge " << i << " (from vertex " << (i + 1) % 3 << " to vertex " << (i + 2) % 3 << ", opposite vertex " << i
                     << ") of " << show(t));
        CHECK(eval(s.edge[i], t[i]) == s.area2);
        CHECK(eval(s.edge[i], t[(i + 1) % 3]) == 0);
        CHECK(eval(s.edge[i], t[(i + 2) % 3]) == 0);
    }
    // Edge 0 runs v1 → v2 = (5,1) → (1,4): a = Py − Qy = −3·256, b = Qx − Px = −4·256.
    CHECK(s.edge[0].a == -3 * 256);
    CHECK(s.edge[0].b == -4 * 256);
}

TEST_CASE("lab3.setup.culling", "[lab03][task:T5][points:3]") {
    const Tri cw{px(1, 1), px(1, 4), px(5, 1)};  // clockwise on screen (y up)
    TriangleSetup s;
    CHECK_FALSE(setup_triangle(cw, CullMode::back, s));
    REQUIRE(setup_triangle(cw, CullMode::none, s));
    CHECK_FALSE(s.front);
    CHECK(s.area2 == 12 * 256 * 256);
    // Edges are flipped so that the inside is positive: the centroid is inside.
    const FixedVec2 g{(cw[0].x + cw[1].x + cw[2].x) / 3, (cw[0].y + cw[1].y + cw[2].y) / 3};
    for (std::size_t i = 0; i < 3; ++i) {
        INFO("edge " << i << " (opposite vertex " << i << ") of the clockwise " << show(cw));
        CHECK(eval(s.edge[i], g) > 0);
        CHECK(eval(s.edge[i], cw[i]) == s.area2);
    }
}

TEST_CASE("lab3.setup.zero_area", "[lab03][task:T5][points:2][extreme]") {
    TriangleSetup s;
    CHECK_FALSE(setup_triangle({px(1, 1), px(2, 2), px(3, 3)}, CullMode::none, s));    // collinear
    CHECK_FALSE(setup_triangle({px(1, 1), px(1, 1), px(3, 7)}, CullMode::none, s));    // repeated vertex
    CHECK_FALSE(setup_triangle({px(2, 2), px(2, 2), px(2, 2)}, CullMode::back, s));    // a point
}

TEST_CASE("lab3.setup.top_left_flags", "[lab03][task:T5][points:3]") {
    // Triangle (0,0) (4,0) (0,4), counter-clockwise. Its edges:
    //   edge 0: (4,0) → (0,4), the hypotenuse, inside below-left: neither top nor left;
    //   edge 1: (0,4) → (0,0), vertical, inside to its right: LEFT;
    //   edge 2: (0,0) → (4,0), horizontal, inside above: a BOTTOM edge, not top.
    TriangleSetup s;
    REQUIRE(setup_triangle({px(0, 0), px(4, 0), px(0, 4)}, CullMode::back, s));
    CHECK_FALSE(s.edge[0].top_left);
    CHECK(s.edge[1].top_left);
    CHECK_FALSE(s.edge[2].top_left);
    // Triangle (0,4) (2,0) (4,4): edge 1 = (4,4) → (0,4) is horizontal with the inside below: TOP.
    REQUIRE(setup_triangle({px(0, 4), px(2, 0), px(4, 4)}, CullMode::back, s));
    CHECK(s.edge[1].top_left);
    CHECK(s.edge[2].top_left);   // (0,4) → (2,0): inside to its right: left
    CHECK_FALSE(s.edge[0].top_left);  // (2,0) → (4,4): inside to its left: right edge
    // The same triangle clockwise (not culled) gets the same flags on the same edges.
    REQUIRE(setup_triangle({px(0, 4), px(4, 4), px(2, 0)}, CullMode::none, s));
    CHECK(s.edge[2].top_left);        // opposite (2,0): the top edge
    CHECK(s.edge[1].top_left);        // opposite (4,4): the left edge
    CHECK_FALSE(s.edge[0].top_left);  // opposite (0,4): the right edge
}

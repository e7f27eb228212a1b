// Lab3.T2 to_screen and Lab3.T3 snap. Expected values from the notes' M_viewport
// and exact binary arithmetic.
#include "support/catch.hpp"

#include <cmath>
#include <limits>

#include "lab03_util.hpp"

using namespace lab3test;

TEST_CASE("lab3.screen.viewport", "[lab03][task:T2][points:3]") {
    // NDC corners → screen corners, centre → (w/2, h/2); w = 2 divides first.
    const ScreenVertex lo = to_screen(Vec4(-2, -2, 0, 2), 640, 480);
    CHECK(lo.x == 0.0);
    CHECK(lo.y == 0.0);
    const ScreenVertex hi = to_screen(Vec4(2, 2, 0, 2), 640, 480);
    CHECK(hi.x == 640.0);
    CHECK(hi.y == 480.0);
    const ScreenVertex mid = to_screen(Vec4(0, 0, 0, 5), 640, 480);
    CHECK(mid.x == 320.0);
    CHECK(mid.y == 240.0);
    // The centre of pixel (0, 0) is at NDC (−1 + 1/w, −1 + 1/h).
    const ScreenVertex c0 = to_screen(Vec4(-1.0 + 1.0 / 640, -1.0 + 1.0 / 480, 0, 1), 640, 480);
    CHECK(c0.x == Approx(0.5).margin(1e-12));
    CHECK(c0.y == Approx(0.5).margin(1e-12));
}

TEST_CASE("lab3.screen.z_and_inv_w", "[lab03][task:T2][points:2]") {
    const ScreenVertex s = to_screen(Vec4(1, 1, 3, 4), 100, 100);
    CHECK(s.z == 0.75);
    CHECK(s.inv_w == 0.25);
}

TEST_CASE("lab3.snap.exact", "[lab03][task:T3][points:3]") {
    CHECK(snap(Vec2(0, 0)) == FixedVec2{0, 0});
    CHECK(snap(Vec2(1, 2)) == FixedVec2{256, 512});
    CHECK(snap(Vec2(10.5, 0.25)) == FixedVec2{2688, 64});
    CHECK(snap(Vec2(-3.5, -0.125)) == FixedVec2{-896, -32});
    // Nearest: 0.3 px = 76.8 units → 77; −0.3 → −77.
    CHECK(snap(Vec2(0.3, -0.3)) == FixedVec2{77, -77});
    CHECK(snap(Vec2(1e6, -1e6)) == FixedVec2{256000000, -256000000});
}

TEST_CASE("lab3.snap.ties_go_up", "[lab03][task:T3][points:3][extreme]") {
    // (k + 0.5)/256 px is exactly half-way: round toward +infinity.
    CHECK(snap(Vec2(0.5 / 256, 1.5 / 256)) == FixedVec2{1, 2});
    CHECK(snap(Vec2(-0.5 / 256, -1.5 / 256)) == FixedVec2{0, -1});
    CHECK(snap(Vec2(100.0 + 2.5 / 256, -100.0 - 2.5 / 256)) == FixedVec2{25603, -25602});
}

TEST_CASE("lab3.snap.clamps", "[lab03][task:T3][points:1][extreme]") {
    const double inf = std::numeric_limits<double>::infinity();
    CHECK(snap(Vec2(1e30, -1e30)) == FixedVec2{kMaxFixed, -kMaxFixed});
    CHECK(snap(Vec2(inf, -inf)) == FixedVec2{kMaxFixed, -kMaxFixed});
    CHECK(snap(Vec2(std::nan(""), 1.0)) == FixedVec2{0, 256});
}

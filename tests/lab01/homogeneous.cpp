// Lab 1, Part B — homogeneous coordinates (齐次坐标): points have w = 1,
// vectors w = 0, and the bookkeeping of w (w坐标的意义).
#include "support/catch.hpp"

#include "01_transforms/transforms.hpp"
#include "lab01_util.hpp"
#include "rasterlab/error.hpp"

using namespace rasterlab::lab1;

TEST_CASE("lab1.homogeneous.point_vector", "[lab01][task:T6][points:3]") {
    const Vec3 p = homogeneous_point(Vec2(3, 4));
    const Vec3 q = homogeneous_point(Vec2(-1, 2));
    const Vec3 v = homogeneous_vector(Vec2(0.5, -2));
    CHECK(p == Vec3(3, 4, 1));
    CHECK(v == Vec3(0.5, -2, 0));
    // point − point = vector; point + vector = point; vector + vector = vector.
    CHECK((p - q).z == 0.0);
    CHECK((p + v).z == 1.0);
    CHECK((v + v).z == 0.0);
    // point + point has w = 2 and stands for the midpoint.
    CHECK((p + q).z == 2.0);
    CHECK(from_homogeneous(p + q) == Vec2(1, 3));
    // 3D: the same rules with four coordinates.
    const Vec4 P = homogeneous_point(Vec3(1, 2, 3));
    const Vec4 Q = homogeneous_point(Vec3(3, 0, -1));
    CHECK(P == Vec4(1, 2, 3, 1));
    CHECK(homogeneous_vector(Vec3(1, 2, 3)) == Vec4(1, 2, 3, 0));
    CHECK((P - Q).w == 0.0);
    CHECK(from_homogeneous(P + Q) == Vec3(2, 1, 1));
}

TEST_CASE("lab1.errata.point_plus_point_midpoint", "[lab01][task:T6][points:0]") {
    // The notes (w坐标的意义): "point + point = 这两点的中点". As coordinates the sum
    // of two points is (x1 + x2, y1 + y2, 2): not the midpoint, and not even a
    // point with w = 1. It STANDS FOR the midpoint only after the division by
    // w = 2. Expected values by hand.
    const Vec3 p = homogeneous_point(Vec2(4, -2));
    const Vec3 q = homogeneous_point(Vec2(-1, 6));
    const Vec3 sum = p + q;
    CHECK(sum == Vec3(3, 4, 2));                         // the sum, w = 2
    CHECK(Vec2(sum) != Vec2(1.5, 2));                    // its x, y are not the midpoint ...
    CHECK(from_homogeneous(sum) == Vec2(1.5, 2));        // ... its dehomogenised form is
    // It behaves as a point: translating the sum by t moves the midpoint by t
    // (not by 2t, as adding two translated points' raw coordinates would suggest).
    const Mat3 t = translate2d(Vec2(10, 20));
    CHECK(t * sum == Vec3(23, 44, 2));
    CHECK(from_homogeneous(t * sum) == Vec2(11.5, 22));
    // 3D: the same; and three points sum to w = 3, the centroid.
    const Vec4 P = homogeneous_point(Vec3(1, 2, 3)), Q = homogeneous_point(Vec3(3, 0, -1));
    const Vec4 R = homogeneous_point(Vec3(2, 4, 4));
    CHECK((P + Q).w == 2.0);
    CHECK(from_homogeneous(P + Q) == Vec3(2, 1, 1));
    CHECK((P + Q + R).w == 3.0);
    CHECK(from_homogeneous(P + Q + R) == Vec3(2, 2, 2));
}

TEST_CASE("lab1.homogeneous.from_homogeneous", "[lab01][task:T6][points:2][extreme]") {
    CHECK(from_homogeneous(Vec3(2, 4, 2)) == Vec2(1, 2));
    CHECK(from_homogeneous(Vec3(-3, 6, -3)) == Vec2(1, -2));  // negative w is fine
    CHECK(from_homogeneous(Vec3(1, 1, 0.5)) == Vec2(2, 2));
    CHECK(from_homogeneous(Vec4(2, 4, 6, 2)) == Vec3(1, 2, 3));
    // Every multiple k·(x, y, w), k ≠ 0, is the same point.
    for (double k : {1.0, -2.0, 1e-3, 1e5}) {
        INFO("from_homogeneous(k·(3, 6, 1.5)) with k = " << k << " should be (2, 4)");
        CHECK(glm::length(from_homogeneous(k * Vec3(3, 6, 1.5)) - Vec2(2, 4)) <= 1e-12);
    }
    // w = 0 is a direction: no point to return.
    CHECK_THROWS_AS(from_homogeneous(Vec3(1, 2, 0)), rasterlab::InputError);
    CHECK_THROWS_AS(from_homogeneous(Vec4(1, 2, 3, 0)), rasterlab::InputError);
    CHECK_THROWS_WITH(from_homogeneous(Vec3(1, 2, 0)), Catch::Matchers::ContainsSubstring("from_homogeneous"));
}

// Lab 1, Part C — 2D transforms as 3×3 homogeneous matrices. Expected images
// of points are hand-derived.
#include "support/catch.hpp"

#include <glm/gtx/matrix_transform_2d.hpp>

#include <cmath>
#include <utility>

#include "01_transforms/transforms.hpp"
#include "lab01_util.hpp"
#include "support/support.hpp"

using namespace rasterlab::lab1;
using lab1test::max_abs_diff;
using lab1test::pi;

namespace {
// Apply with plain GLM, so these tests depend only on the matrix under test.
Vec2 apply(const Mat3& m, const Vec2& p) { return Vec2(m * Vec3(p, 1.0)); }
bool affine_last_row(const Mat3& m) { return m[0][2] == 0 && m[1][2] == 0 && m[2][2] == 1; }
}  // namespace

TEST_CASE("lab1.transform2d.scale_shear_reflect", "[lab01][task:T7][points:4]") {
    const Mat3 s = scale2d(2, 3);
    CHECK(apply(s, Vec2(1, 1)) == Vec2(2, 3));
    CHECK(apply(s, Vec2(-0.5, 2)) == Vec2(-1, 6));
    // shear2d_x(k): (x, y) → (x + k·y, y).
    CHECK(apply(shear2d_x(0.5), Vec2(2, 4)) == Vec2(4, 4));
    CHECK(apply(shear2d_x(0.5), Vec2(2, 0)) == Vec2(2, 0));  // the x axis stays
    // shear2d_y(k): (x, y) → (x, y + k·x).
    CHECK(apply(shear2d_y(0.5), Vec2(2, 4)) == Vec2(2, 5));
    CHECK(apply(shear2d_y(0.5), Vec2(0, 4)) == Vec2(0, 4));  // the y axis stays
    // Reflections ABOUT an axis keep that axis.
    CHECK(apply(reflect2d_x(), Vec2(2, 3)) == Vec2(2, -3));
    CHECK(apply(reflect2d_y(), Vec2(2, 3)) == Vec2(-2, 3));
    // Translation moves points, not vectors (w = 0).
    const Mat3 t = translate2d(Vec2(5, -1));
    CHECK(apply(t, Vec2(1, 1)) == Vec2(6, 0));
    CHECK(Vec2(t * Vec3(1, 1, 0)) == Vec2(1, 1));
    const std::pair<const char*, Mat3> affine[] = {{"scale2d", s},
                                                   {"shear2d_x(0.5)", shear2d_x(0.5)},
                                                   {"shear2d_y(-2)", shear2d_y(-2)},
                                                   {"reflect2d_x()", reflect2d_x()},
                                                   {"reflect2d_y()", reflect2d_y()},
                                                   {"translate2d((5, -1))", t}};
    for (const auto& [name, m] : affine) {
        INFO(name << ": the last row of a 2D affine matrix must be (0, 0, 1)");
        CHECK(affine_last_row(m));
    }
    // Linear transforms fix the origin.
    CHECK(apply(shear2d_x(7), Vec2(0, 0)) == Vec2(0, 0));
}

namespace {

// For the grader's image report when rotate2d is wrong (advice only): an asymmetric
// figure (an "F" of dots around the centre of a 64×64 picture) turned by 30° with
// the matrix `m`. The report shows the student's, the correct counter-clockwise one
// and the mistake injected: the notes' clockwise matrix [[cos, sin], [−sin, cos]].
rasterlab::ImageF rotated_f(const Mat3& m) {
    const int n = 64;
    rasterlab::ImageF img(n, n, 3);
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            for (int c = 0; c < 3; ++c) img.pixel(x, y)[c] = 0.05f;
    auto dot = [&](double u, double v) {
        const Vec2 p = apply(m, Vec2(u, v));
        const int x = static_cast<int>(std::floor(32 + p.x)), y = static_cast<int>(std::floor(32 + p.y));
        if (x < 0 || y < 0 || x >= n || y >= n) return;
        float* q = img.pixel(x, y);
        q[0] = 1.0f, q[1] = 0.8f, q[2] = 0.2f;
    };
    for (double t = -20; t <= 20; t += 0.25) dot(-8, t);                 // the stem
    for (double t = -8; t <= 14; t += 0.25) dot(t, 20), dot(t, 19.5);    // the top bar
    for (double t = -8; t <= 6; t += 0.25) dot(t, 4);                    // the middle bar
    return img;
}

// The largest entry error the rotate test accepts (its checks use the same bound).
constexpr double kRotateTolerance = 1e-15;

void report_rotation() {
    if (rasterlab::test::image_report_dir().empty()) return;
    const double th = pi / 6, c = std::cos(th), s = std::sin(th);
    const Mat3 ccw = glm::transpose(Mat3(c, -s, 0, s, c, 0, 0, 0, 1));   // rows: (c, −s), (s, c)
    const Mat3 notes = glm::transpose(Mat3(c, s, 0, -s, c, 0, 0, 0, 1)); // rows: (c, s), (−s, c)
    const Mat3 theirs = rotate2d(th);
    if (max_abs_diff(theirs, ccw) <= kRotateTolerance) return;
    rasterlab::test::offer_mistake_variant("rotation_clockwise", rotated_f(notes));
    rasterlab::test::ImageReport r;
    r.label = "an F turned by rotate2d(30°)";
    r.metric = "largest entry difference of rotate2d(30°) from [[cos, −sin], [sin, cos]]";
    r.value = max_abs_diff(theirs, ccw);
    r.limit = kRotateTolerance;
    r.summary = "dots of an F turned by your rotate2d(π/6) and by [[cos, −sin], [sin, cos]]";
    rasterlab::test::write_image_report(r, rotated_f(theirs), rotated_f(ccw));
}

}  // namespace

TEST_CASE("lab1.transform2d.rotate", "[lab01][task:T7][points:2]") {
    CHECK(max_abs_diff(apply(rotate2d(pi / 2), Vec2(1, 0)), Vec2(0, 1)) <= kRotateTolerance);
    CHECK(max_abs_diff(apply(rotate2d(pi / 2), Vec2(0, 1)), Vec2(-1, 0)) <= kRotateTolerance);
    CHECK(max_abs_diff(apply(rotate2d(pi / 6), Vec2(2, 0)), Vec2(std::sqrt(3.0), 1)) <= kRotateTolerance);
    // Rotations about the origin compose by adding angles, and have det 1.
    CHECK(max_abs_diff(rotate2d(0.4) * rotate2d(1.1), rotate2d(1.5)) <= kRotateTolerance);
    CHECK(std::abs(glm::determinant(rotate2d(2.3)) - 1.0) <= kRotateTolerance);
    CHECK(affine_last_row(rotate2d(2.3)));
    try {
        report_rotation();  // advice for the grader's report; never changes the result
    } catch (...) {
    }
}

TEST_CASE("lab1.errata.rotate2d_counter_clockwise", "[lab01][task:T7][points:2]") {
    // The notes print [[cos, sin], [−sin, cos]] as the counter-clockwise rotation.
    // Built here row by row (GLM takes columns, hence the transpose):
    const double th = pi / 6;  // 30°
    const Mat3 notes = glm::transpose(Mat3(std::cos(th), std::sin(th), 0,  //
                                           -std::sin(th), std::cos(th), 0,  //
                                           0, 0, 1));
    const Vec2 x_hat(1, 0);
    // It sends x̂ to (cos θ, −sin θ): below the x axis, a CLOCKWISE turn.
    CHECK(max_abs_diff(apply(notes, x_hat), Vec2(std::cos(th), -std::sin(th))) <= 1e-15);
    // The correct counter-clockwise rotation sends x̂ to (cos θ, sin θ) ...
    CHECK(max_abs_diff(apply(rotate2d(th), x_hat), Vec2(std::cos(th), std::sin(th))) <= 1e-15);
    CHECK(apply(rotate2d(th), x_hat).y > 0.0);
    // ... and the notes' matrix is the rotation by −θ.
    CHECK(max_abs_diff(notes, rotate2d(-th)) <= 1e-15);
}

TEST_CASE("lab1.transform2d.order_matters", "[lab01][task:T7][points:3]") {
    // 变换顺序: no commutative law. T = translate by (3, 0), R = rotate by 90°.
    const Mat3 T = translate2d(Vec2(3, 0));
    const Mat3 R = rotate2d(pi / 2);
    const Vec2 p(1, 0);
    // T·R: rotate first ((1,0) → (0,1)), then translate → (3, 1).
    CHECK(max_abs_diff(apply(T * R, p), Vec2(3, 1)) <= 1e-15);
    // R·T: translate first ((1,0) → (4,0)), then rotate → (0, 4).
    CHECK(max_abs_diff(apply(R * T, p), Vec2(0, 4)) <= 1e-15);
    // An affine matrix [A t; 0 1] is "linear first, then translate" (先线性变换再平移):
    // T·R has R's linear part and T's translation column.
    const Mat3 TR = T * R;
    CHECK(max_abs_diff(Mat3(glm::dmat2(TR)), Mat3(glm::dmat2(R))) <= 1e-15);
    CHECK(max_abs_diff(TR[2], Vec3(3, 0, 1)) <= 1e-15);
}

TEST_CASE("lab1.errata.rotate_about_point_order", "[lab01][task:T8][points:0]") {
    // The notes (变换的分解): "绕任一点P旋转: T(−c), R(α), T(c)" names the point P,
    // then uses c; and the list is the order of APPLICATION. As one matrix the
    // order reverses: rotation about c is T(c)·R(α)·T(−c), read right to left.
    // Multiplying in the listed order, T(−c)·R(α)·T(c), rotates about −c.
    // Expected values: GLM's gtx/matrix_transform_2d, and the fixed point.
    const Vec2 c(3, -1);
    const double a = 1.1;
    const Mat3 I(1.0);
    const Mat3 glm_about = glm::translate(glm::rotate(glm::translate(I, c), a), -c);  // T(c)·R·T(−c)
    CHECK(max_abs_diff(rotate2d_about(c, a), glm_about) <= 1e-14);
    CHECK(max_abs_diff(apply(rotate2d_about(c, a), c), c) <= 1e-14);  // c is fixed
    const Mat3 listed_order = translate2d(-c) * rotate2d(a) * translate2d(c);
    CHECK(max_abs_diff(apply(listed_order, -c), -c) <= 1e-14);  // that one fixes −c ...
    CHECK(glm::length(apply(listed_order, c) - c) > 1.0);      // ... and moves c
}

TEST_CASE("lab1.transform2d.rotate_about_point", "[lab01][task:T8][points:3]") {
    const Vec2 c(2, 1);
    const Mat3 m = rotate2d_about(c, pi / 2);
    CHECK(max_abs_diff(apply(m, c), c) <= 1e-15);                  // the centre is fixed
    CHECK(max_abs_diff(apply(m, Vec2(3, 1)), Vec2(2, 2)) <= 1e-15);  // (1,0) from c → (0,1) from c
    CHECK(max_abs_diff(apply(m, Vec2(2, 3)), Vec2(0, 1)) <= 1e-15);  // (0,2) from c → (−2,0) from c
    // Any point keeps its distance to c and turns by α about it.
    const double alpha = 0.7;
    const Mat3 r = rotate2d_about(Vec2(-1.5, 4), alpha);
    const Vec2 q(3, -2), cq = q - Vec2(-1.5, 4);
    const Vec2 expect = Vec2(-1.5, 4) + Vec2(std::cos(alpha) * cq.x - std::sin(alpha) * cq.y,
                                            std::sin(alpha) * cq.x + std::cos(alpha) * cq.y);
    CHECK(max_abs_diff(apply(r, q), expect) <= 1e-14);
    CHECK(affine_last_row(r));
    // The reversed order T(−c)·R·T(c) rotates about −c instead: it moves c.
    const Mat3 wrong = translate2d(-c) * rotate2d(pi / 2) * translate2d(c);
    CHECK(glm::length(apply(wrong, c) - c) > 1.0);
}

// Lab 1, Part D — rotations about the axes and Rodrigues' formula, against
// glm::rotate and hand-derived values.
#include "support/catch.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

#include "01_transforms/transforms.hpp"
#include "lab01_util.hpp"
#include "rasterlab/error.hpp"

using namespace rasterlab::lab1;
using lab1test::max_abs_diff;
using lab1test::pi;

namespace {
Mat4 glm_rotate(double alpha, const Vec3& axis) { return glm::rotate(Mat4(1.0), alpha, axis); }
Vec3 apply(const Mat4& m, const Vec3& v) { return Vec3(m * Vec4(v, 0.0)); }
}  // namespace

TEST_CASE("lab1.transform3d.rotate_xyz", "[lab01][task:T9][points:3]") {
    for (double a : {0.0, 0.3, -1.2, 2.0, pi, 5.5}) {
        INFO("alpha = " << a);
        CHECK(max_abs_diff(rotate_x(a), glm_rotate(a, Vec3(1, 0, 0))) <= 1e-15);
        CHECK(max_abs_diff(rotate_y(a), glm_rotate(a, Vec3(0, 1, 0))) <= 1e-15);
        CHECK(max_abs_diff(rotate_z(a), glm_rotate(a, Vec3(0, 0, 1))) <= 1e-15);
    }
    // The cyclic order x→y→z→x: a quarter turn about x takes y to z, about y
    // takes z to x (z×x = y — the "reversed" signs of R_y), about z takes x to y.
    CHECK(max_abs_diff(apply(rotate_x(pi / 2), Vec3(0, 1, 0)), Vec3(0, 0, 1)) <= 1e-15);
    CHECK(max_abs_diff(apply(rotate_y(pi / 2), Vec3(0, 0, 1)), Vec3(1, 0, 0)) <= 1e-15);
    CHECK(max_abs_diff(apply(rotate_z(pi / 2), Vec3(1, 0, 0)), Vec3(0, 1, 0)) <= 1e-15);
    // The notes' R_y has +sin in row 0, column 2.
    CHECK(rotate_y(0.5)[2][0] == Approx(std::sin(0.5)).epsilon(1e-15));
    CHECK(rotate_y(0.5)[0][2] == Approx(-std::sin(0.5)).epsilon(1e-15));
}

TEST_CASE("lab1.errata.rotate_y_differs_from_x_and_z", "[lab01][task:T9][points:0]") {
    // The notes: "所以对于绕y轴旋绕与绕x轴与y轴是相反的" — R_y compared with itself.
    // Meant: R_y's signs are the reverse of R_x's AND R_z's. In the maths
    // (row i, column j = GLM's m[j][i]) R_x has −sin at (1, 2) and +sin at
    // (2, 1), R_z has −sin at (0, 1) and +sin at (1, 0): −sin above the
    // diagonal. R_y has +sin at (0, 2) and −sin at (2, 0): below. Checked
    // against glm::rotate (the expected values) and the notes' matrices.
    const double a = 0.4, s = std::sin(a);
    const Mat4 gx = glm_rotate(a, Vec3(1, 0, 0)), gy = glm_rotate(a, Vec3(0, 1, 0)), gz = glm_rotate(a, Vec3(0, 0, 1));
    // GLM agrees with the notes' three matrices ...
    CHECK(gx[2][1] == Approx(-s).epsilon(1e-15));
    CHECK(gz[1][0] == Approx(-s).epsilon(1e-15));
    CHECK(gy[0][2] == Approx(-s).epsilon(1e-15));
    // ... and so must the lab's: −sin above the diagonal for x and z, below for y.
    CHECK(rotate_x(a)[2][1] == Approx(-s).epsilon(1e-15));  // maths (1, 2)
    CHECK(rotate_x(a)[1][2] == Approx(s).epsilon(1e-15));   // maths (2, 1)
    CHECK(rotate_z(a)[1][0] == Approx(-s).epsilon(1e-15));  // maths (0, 1)
    CHECK(rotate_z(a)[0][1] == Approx(s).epsilon(1e-15));   // maths (1, 0)
    CHECK(rotate_y(a)[2][0] == Approx(s).epsilon(1e-15));   // maths (0, 2): +sin ABOVE
    CHECK(rotate_y(a)[0][2] == Approx(-s).epsilon(1e-15));  // maths (2, 0): −sin BELOW
    // The reason (z×x = y): each turns the next axis of the cycle x→y→z→x
    // towards the one after it.
    CHECK(max_abs_diff(apply(rotate_x(pi / 2), Vec3(0, 1, 0)), Vec3(0, 0, 1)) <= 1e-15);
    CHECK(max_abs_diff(apply(rotate_y(pi / 2), Vec3(0, 0, 1)), Vec3(1, 0, 0)) <= 1e-15);
    CHECK(max_abs_diff(apply(rotate_z(pi / 2), Vec3(1, 0, 0)), Vec3(0, 1, 0)) <= 1e-15);
}

TEST_CASE("lab1.transform3d.rodrigues.matches_glm", "[lab01][task:T10][points:4]") {
    const Vec3 axes[] = {Vec3(1, 2, 3), Vec3(-1, 0.5, 2), Vec3(0, 0, 1), Vec3(0.3, -0.9, 0.1)};
    for (const Vec3& axis : axes) {
        for (double a : {0.3, 1.0, -2.5, 3.0, 6.0}) {
            INFO("axis (" << axis.x << "," << axis.y << "," << axis.z << "), alpha " << a);
            const Mat3 expect(glm_rotate(a, glm::normalize(axis)));
            CHECK(max_abs_diff(rodrigues(axis, a), expect) <= 1e-15);
            // The axis need not be unit: its length is irrelevant.
            CHECK(max_abs_diff(rodrigues(17.5 * axis, a), expect) <= 1e-15);
            // The axis itself is fixed.
            CHECK(max_abs_diff(rodrigues(axis, a) * axis, axis) <= 1e-14);
        }
    }
}

TEST_CASE("lab1.transform3d.rodrigues.extreme_angles", "[lab01][task:T10][points:3][extreme]") {
    const Vec3 axis(1, 2, 2);  // length 3
    const Vec3 n = axis / 3.0;
    const Mat3 nnT = glm::outerProduct(n, n);
    // α = π: cos = −1, sin ≈ 1.2e-16 ⇒ R = 2nnᵀ − I.
    CHECK(max_abs_diff(rodrigues(axis, pi), 2.0 * nnT - Mat3(1.0)) <= 1e-15);

    // α = 1e-8: R − I = sin α·N + (1 − cos α)(nnᵀ − I), with sin α = α − α³/6 and
    // 1 − cos α = α²/2 − α⁴/24 (the dropped terms are below 1e-24, invisible).
    // Off the diagonal (where I is 0) there is no cancellation, so R's entries must
    // carry the α²/2 term: relative error ≤ 1e-12. The naive 1 − cos α rounds to 0
    // and is off by ~7e-9 relative.
    const double a = 1e-8;
    const Mat3 N(Vec3(0, n.z, -n.y), Vec3(-n.z, 0, n.x), Vec3(n.y, -n.x, 0));
    const Mat3 r = rodrigues(axis, a);
    for (int c = 0; c < 3; ++c) {
        for (int row = 0; row < 3; ++row) {
            INFO("entry [" << c << "][" << row << "]");
            if (c == row) {
                CHECK(std::abs(r[c][row] - 1.0) <= 1e-15);
            } else {
                const double expect = a * N[c][row] + 0.5 * a * a * nnT[c][row];
                // (error and bound ~1e-20: below the 17 decimals of the failure message)
                INFO("error " << std::abs(r[c][row] - expect) << ", bound " << 1e-12 * std::abs(expect));
                CHECK(std::abs(r[c][row] - expect) <= 1e-12 * std::abs(expect));
            }
        }
    }
    CHECK(lab1test::orthonormality_error(r) <= 1e-15);

    // α = 0 is the identity, for any axis.
    CHECK(max_abs_diff(rodrigues(Vec3(0.2, -7, 1), 0.0), Mat3(1.0)) == 0.0);
    // A zero axis has no direction.
    CHECK_THROWS_AS(rodrigues(Vec3(0.0), 1.0), rasterlab::InputError);
}

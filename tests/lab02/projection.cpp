// Lab 2, Part B — projections (Lab2.T3 … Lab2.T7).
// Expected values: hand-derived matrices (dyadic inputs, so exact), the frustum's
// corners from geometry, and GLM in double with the identities of viewing.hpp:
//   m_ortho  == diag(1,1,−1,1) · glm::orthoRH_NO(l, r, b, t, −n, −f)
//   m_persp  == diag(−1,−1,1,−1) · glm::frustumRH_NO(l, r, b, t, −n, −f)
//   m_persp  == diag(−1,−1,1,−1) · glm::perspectiveRH_NO(fovy, aspect, −n, −f)
//   m_clip   == diag(1,1,−1,1) · glm::perspectiveRH_NO(fovy, aspect, −n, −f)
#include "support/catch.hpp"

#include <cmath>
#include <limits>

#include "02_viewing/viewing.hpp"
#include "lab02_util.hpp"
#include "rasterlab/error.hpp"

using namespace rasterlab::lab2;
using namespace lab2test;
using rasterlab::InputError;

namespace {
// Rows as printed in the notes → GLM's column-major matrix.
glm::dmat4 rows(const double (&a)[4][4]) {
    glm::dmat4 m;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m[c][r] = a[r][c];
    return m;
}
}  // namespace

// ---------------------------------------------------------------- Lab2.T3 orthographic

TEST_CASE("lab2.ortho.hand_values", "[lab02][task:T3][points:3]") {
    // [−2, 6] × [−1, 3] × [−5, −1]: scale (2/8, 2/4, 2/4), centre (2, 1, −3).
    const double e[4][4] = {{0.25, 0, 0, -0.5}, {0, 0.5, 0, -0.5}, {0, 0, 0.5, 1.5}, {0, 0, 0, 1}};
    CHECK(close(m_ortho(-2, 6, -1, 3, -1, -5), rows(e), 1e-7));
    // The canonical cube maps to itself (n = +1, f = −1).
    CHECK(close(m_ortho(-1, 1, -1, 1, 1, -1), glm::dmat4(1.0), 1e-7));
}

TEST_CASE("lab2.ortho.corners", "[lab02][task:T3][points:3]") {
    const double boxes[][6] = {{-2, 6, -1, 3, -1, -5}, {0, 1920, 0, 1080, 0, -100}, {-0.5, 0.5, -4, -3, 10, 2}};
    for (const auto& bx : boxes) {
        INFO("m_ortho(l " << bx[0] << ", r " << bx[1] << ", b " << bx[2] << ", t " << bx[3] << ", n " << bx[4] << ", f "
                          << bx[5] << ")");
        const glm::mat4 m = m_ortho(float(bx[0]), float(bx[1]), float(bx[2]), float(bx[3]), float(bx[4]), float(bx[5]));
        for (const Corner& c : box_corners(bx[0], bx[1], bx[2], bx[3], bx[4], bx[5])) {
            INFO("corner (" << c.point.x << ", " << c.point.y << ", " << c.point.z << ")");
            CHECK(apply(m, c.point).w == Approx(1.0).margin(1e-7));  // w stays 1
            CHECK(max_abs_diff(project(m, c.point), c.ndc) <= 1e-5);
        }
    }
}

TEST_CASE("lab2.ortho.vs_glm", "[lab02][task:T3][points:2]") {
    const double boxes[][6] = {{-2, 6, -1, 3, -1, -5}, {-3.5, 1.25, 2, 7, -0.1, -100}};
    for (const auto& b : boxes) {
        INFO("m_ortho(l " << b[0] << ", r " << b[1] << ", b " << b[2] << ", t " << b[3] << ", n " << b[4] << ", f " << b[5]
                          << ") against glm::orthoRH_NO");
        const glm::dmat4 gl = glm::orthoRH_NO(b[0], b[1], b[2], b[3], -b[4], -b[5]);
        CHECK(close(m_ortho(float(b[0]), float(b[1]), float(b[2]), float(b[3]), float(b[4]), float(b[5])),
                    flip_z() * gl));
    }
}

TEST_CASE("lab2.ortho.errors", "[lab02][task:T3][points:2][extreme]") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    REQUIRE_THROWS_AS(m_ortho(1, 1, -1, 1, -1, -2), InputError);   // l = r
    REQUIRE_THROWS_AS(m_ortho(2, 1, -1, 1, -1, -2), InputError);   // l > r
    REQUIRE_THROWS_AS(m_ortho(-1, 1, 1, 1, -1, -2), InputError);   // b = t
    REQUIRE_THROWS_AS(m_ortho(-1, 1, -1, 1, -2, -1), InputError);  // f > n
    REQUIRE_THROWS_AS(m_ortho(-1, 1, -1, 1, -1, -1), InputError);  // f = n
    REQUIRE_THROWS_AS(m_ortho(nan, 1, -1, 1, -1, -2), InputError);
}

// ---------------------------------------------------------------- Lab2.T4 the squish

TEST_CASE("lab2.squish.rules", "[lab02][task:T4][points:4]") {
    const float n = -1, f = -3;
    const glm::mat4 m = m_persp_to_ortho(n, f);
    // The matrix of the notes, rows as printed.
    const double e[4][4] = {{n, 0, 0, 0}, {0, n, 0, 0}, {0, 0, n + f, -n * f}, {0, 0, 1, 0}};
    CHECK(close(m, rows(e), 1e-7));
    // (1) the near plane is unchanged.
    for (const glm::dvec3 p : {glm::dvec3(0, 0, n), glm::dvec3(0.5, -0.25, n), glm::dvec3(-2, 3, n)}) {
        INFO("rule (1), near-plane point (" << p.x << ", " << p.y << ", " << p.z << ") must stay put");
        CHECK(max_abs_diff(project(m, p), p) <= 1e-6);
    }
    // (2) the far plane keeps z = f, and x, y shrink by n/f (相似三角形).
    for (const glm::dvec3 p : {glm::dvec3(3, 0, f), glm::dvec3(-1.5, 6, f)}) {
        INFO("rule (2), far-plane point (" << p.x << ", " << p.y << ", " << p.z << ")");
        CHECK(max_abs_diff(project(m, p), {p.x * n / f, p.y * n / f, f}) <= 1e-6);
    }
    // (3) the far plane's centre is fixed.
    CHECK(max_abs_diff(project(m, {0, 0, f}), {0, 0, f}) <= 1e-6);
}

TEST_CASE("lab2.squish.general_point", "[lab02][task:T4][points:2]") {
    // n = −1, f = −3, p = (1, 2, −2): homogeneous image (n·x, n·y, (n+f)z − nf, z)
    // = (−1, −2, 5, −2); the point (0.5, 1, −2.5) = (nx/z, ny/z, n + f − nf/z).
    const glm::mat4 m = m_persp_to_ortho(-1, -3);
    const glm::dvec4 h = apply(m, {1, 2, -2});
    CHECK(h.x == Approx(-1).margin(1e-6));
    CHECK(h.y == Approx(-2).margin(1e-6));
    CHECK(h.z == Approx(5).margin(1e-6));
    CHECK(h.w == Approx(-2).margin(1e-6));
    // A wider frustum, a point off-axis.
    const glm::mat4 m2 = m_persp_to_ortho(-0.5f, -8);
    const glm::dvec3 p(3, -1, -2);
    CHECK(max_abs_diff(project(m2, p), {-0.5 * 3 / -2.0, -0.5 * -1 / -2.0, -8.5 - 4 / -2.0}) <= 1e-6);
}

TEST_CASE("lab2.squish.errors", "[lab02][task:T4][points:1][extreme]") {
    REQUIRE_THROWS_AS(m_persp_to_ortho(0, -1), InputError);  // n = 0: the eye itself
    REQUIRE_THROWS_WITH(m_persp_to_ortho(1, -1), Catch::Matchers::ContainsSubstring("negative"));
    REQUIRE_THROWS_AS(m_persp_to_ortho(-2, -1), InputError);  // f > n
    REQUIRE_THROWS_AS(m_persp_to_ortho(-1, -std::numeric_limits<float>::infinity()), InputError);
}

// ---------------------------------------------------------------- Lab2.T5 perspective

TEST_CASE("lab2.persp.hand_values", "[lab02][task:T5][points:2]") {
    // [−1,1]² at n = −1, f = −3: M_ortho = translate z by +2 (scales are 1), and
    // M_ortho · M_persp→ortho has rows (−1,0,0,0), (0,−1,0,0), (0,0,−2,−3), (0,0,1,0).
    const double e[4][4] = {{-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, -2, -3}, {0, 0, 1, 0}};
    CHECK(close(m_persp(-1.0f, 1.0f, -1.0f, 1.0f, -1.0f, -3.0f), rows(e), 1e-7));
}

TEST_CASE("lab2.persp.corners", "[lab02][task:T5][points:4]") {
    const double frusta[][6] = {
        {-1, 1, -1, 1, -1, -3}, {-0.2, 0.2, -0.1, 0.1, -0.1, -100}, {0, 2, -1, 3, -2, -6}, {-3, -1, 1, 2, -0.5, -5}};
    for (const auto& q : frusta) {
        INFO("m_persp(l " << q[0] << ", r " << q[1] << ", b " << q[2] << ", t " << q[3] << ", n " << q[4] << ", f " << q[5]
                          << ")");
        const glm::mat4 m = m_persp(float(q[0]), float(q[1]), float(q[2]), float(q[3]), float(q[4]), float(q[5]));
        for (const Corner& c : frustum_corners(q[0], q[1], q[2], q[3], q[4], q[5])) {
            INFO("corner (" << c.point.x << ", " << c.point.y << ", " << c.point.z << ")");
            // The notes' matrix: w = z, negative in front of the camera.
            CHECK(apply(m, c.point).w == Approx(c.point.z).epsilon(1e-6));
            CHECK(max_abs_diff(project(m, c.point), c.ndc) <= 1e-5);
        }
    }
}

TEST_CASE("lab2.persp.vs_glm_frustum", "[lab02][task:T5][points:3]") {
    const double frusta[][6] = {{-1, 1, -1, 1, -1, -3}, {0, 2, -1, 3, -2, -6}, {-0.3, 0.1, -0.2, 0.25, -0.1, -50}};
    for (const auto& q : frusta) {
        INFO("m_persp(l " << q[0] << ", r " << q[1] << ", b " << q[2] << ", t " << q[3] << ", n " << q[4] << ", f " << q[5]
                          << ") against glm::frustumRH_NO");
        const glm::dmat4 gl = glm::frustumRH_NO(q[0], q[1], q[2], q[3], -q[4], -q[5]);
        CHECK(close(m_persp(float(q[0]), float(q[1]), float(q[2]), float(q[3]), float(q[4]), float(q[5])),
                    diag(-1, -1, 1, -1) * gl));
    }
}

// ---------------------------------------------------------------- Lab2.T6 fovY and aspect

TEST_CASE("lab2.fovy.frustum", "[lab02][task:T6][points:3]") {
    // 90°, aspect 2, n = −0.5: t = 0.5·tan 45° = 0.5, r = 1.
    const Frustum a = frustum_from_fovy(float(pi / 2), 2.0f, -0.5f);
    CHECK(a.t == Approx(0.5).epsilon(1e-6));
    CHECK(a.b == Approx(-0.5).epsilon(1e-6));
    CHECK(a.r == Approx(1.0).epsilon(1e-6));
    CHECK(a.l == Approx(-1.0).epsilon(1e-6));
    // 60°, aspect 16/9, n = −3: t = 3·tan 30° = √3.
    const Frustum b = frustum_from_fovy(float(pi / 3), 16.0f / 9.0f, -3.0f);
    CHECK(b.t == Approx(std::sqrt(3.0)).epsilon(1e-6));
    CHECK(b.r == Approx(16.0 / 9.0 * std::sqrt(3.0)).epsilon(1e-6));
    CHECK(b.l == -b.r);
    CHECK(b.b == -b.t);
}

TEST_CASE("lab2.fovy.persp_vs_glm_perspective", "[lab02][task:T6][points:3]") {
    const double cams[][4] = {{pi / 4, 1920.0 / 1080.0, -0.1, -100}, {pi / 2, 1, -1, -10}, {1.2, 0.75, -0.5, -20}};
    for (const auto& c : cams) {
        INFO("m_persp(fovy " << c[0] << ", aspect " << c[1] << ", n " << c[2] << ", f " << c[3]
                             << ") against glm::perspectiveRH_NO");
        const glm::mat4 m = m_persp(float(c[0]), float(c[1]), float(c[2]), float(c[3]));
        const glm::dmat4 gl = glm::perspectiveRH_NO(c[0], c[1], -c[2], -c[3]);
        CHECK(close(m, diag(-1, -1, 1, -1) * gl));
        // In words: the same NDC x and y as GLM, and the negated NDC z.
        for (const glm::dvec3 p : {glm::dvec3(0.01, 0.02, -0.5), glm::dvec3(-3, 2, -9), glm::dvec3(1, -1, -1.5)}) {
            INFO("view-space point (" << p.x << ", " << p.y << ", " << p.z << ")");
            const glm::dvec3 ours = project(m, p), theirs = project(gl, p);
            CHECK(std::abs(ours.x - theirs.x) <= 1e-5);
            CHECK(std::abs(ours.y - theirs.y) <= 1e-5);
            CHECK(std::abs(ours.z + theirs.z) <= 1e-5);
        }
    }
}

TEST_CASE("lab2.fovy.errors", "[lab02][task:T6][points:1][extreme]") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    REQUIRE_THROWS_AS(frustum_from_fovy(0, 1, -1), InputError);
    REQUIRE_THROWS_AS(frustum_from_fovy(float(pi), 1, -1), InputError);
    REQUIRE_THROWS_AS(frustum_from_fovy(1, 0, -1), InputError);
    REQUIRE_THROWS_AS(frustum_from_fovy(1, 1, 0.1f), InputError);  // near given as a distance
    REQUIRE_THROWS_AS(frustum_from_fovy(nan, 1, -1), InputError);
}

// ---------------------------------------------------------------- Lab2.T7 the clip matrix

TEST_CASE("lab2.clip.sign_convention", "[lab02][task:T7][points:4]") {
    const float fovy = float(pi / 4), aspect = 1920.0f / 1080.0f, n = -0.1f, f = -100;
    const glm::mat4 c = m_clip(fovy, aspect, n, f);
    const glm::dmat4 gl = glm::perspectiveRH_NO(double(fovy), double(aspect), -double(n), -double(f));
    // GLM's clip x, y, w exactly; its clip z negated.
    CHECK(close(c, flip_z() * gl));
    for (const glm::dvec3 p : {glm::dvec3(0, 0, -1), glm::dvec3(2, -1, -30), glm::dvec3(0.01, 0.05, -0.1)}) {
        INFO("view-space point (" << p.x << ", " << p.y << ", " << p.z << ")");
        const glm::dvec4 h = apply(c, p);
        CHECK(h.w == Approx(-p.z).epsilon(1e-6));  // w = −z: the distance in front
        CHECK(h.w > 0);
        // Same NDC as the notes' m_persp (w = z there): the near plane at z = +1.
        const glm::dvec3 expected = project(diag(-1, -1, 1, -1) * gl, p);
        CHECK(max_abs_diff(glm::dvec3(h) / h.w, expected) <= 1e-5);
    }
    CHECK(apply(c, {0, 0, 1}).w < 0);  // behind the camera
    CHECK(project(c, {0, 0, n}).z == Approx(1.0).margin(1e-5));
    CHECK(project(c, {0, 0, f}).z == Approx(-1.0).margin(1e-5));
}

TEST_CASE("lab2.clip.inside_test", "[lab02][task:T7][points:2]") {
    // −w ≤ x, y, z ≤ w with w > 0 ⇔ inside the frustum. Points 1 % inside and
    // 1 % outside each of the six planes (relative to the frustum's size there).
    const double fovy = pi / 3, aspect = 1.5, n = -1, f = -10;
    const glm::mat4 c = m_clip(float(fovy), float(aspect), float(n), float(f));
    auto inside = [&](const glm::dvec3& p) {
        const glm::dvec4 h = apply(c, p);
        return h.w > 0 && std::abs(h.x) <= h.w && std::abs(h.y) <= h.w && std::abs(h.z) <= h.w;
    };
    const double z = -4, half_h = -z * std::tan(fovy / 2), half_w = aspect * half_h;
    for (double k : {0.99, 1.01}) {
        const bool want = k < 1;
        INFO("points " << (want ? "1 % inside" : "1 % outside") << " the plane named below");
        {
            INFO("right plane x = w");
            CHECK(inside({k * half_w, 0, z}) == want);
        }
        {
            INFO("left plane x = −w");
            CHECK(inside({-k * half_w, 0, z}) == want);
        }
        {
            INFO("top plane y = w");
            CHECK(inside({0, k * half_h, z}) == want);
        }
        {
            INFO("bottom plane y = −w");
            CHECK(inside({0, -k * half_h, z}) == want);
        }
        {
            INFO("near plane");
            CHECK(inside({0, 0, n * (want ? 1.01 : 0.99)}) == want);
        }
        {
            INFO("far plane");
            CHECK(inside({0, 0, f * (want ? 0.99 : 1.01)}) == want);
        }
    }
    CHECK_FALSE(inside({0, 0, 4}));  // behind the eye: w < 0
}

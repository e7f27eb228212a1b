// Lab 2, Part A — the model and view matrices (Lab2.T1, Lab2.T2).
// Expected values: hand-derived (exact inputs), and GLM in double
// (glm::translate · glm::mat4_cast · glm::scale, glm::lookAtRH).
#include "support/catch.hpp"

#include <cmath>
#include <limits>

#include "02_viewing/viewing.hpp"
#include "lab02_util.hpp"
#include "rasterlab/error.hpp"

using namespace rasterlab::lab2;
using namespace lab2test;
using Catch::Matchers::ContainsSubstring;

namespace {

glm::dmat4 glm_trs(const glm::vec3& t, const glm::quat& q, const glm::vec3& s) {
    const glm::dquat qd = glm::normalize(glm::dquat(q));
    return glm::translate(glm::dmat4(1.0), glm::dvec3(t)) * glm::mat4_cast(qd) *
           glm::scale(glm::dmat4(1.0), glm::dvec3(s));
}

glm::quat axis_angle(double angle, glm::dvec3 axis) {
    return glm::quat(glm::angleAxis(angle, glm::normalize(axis)));
}

// The camera frame of the notes, computed here independently: ĝ, t̂ (Gram–Schmidt), ĝ×t̂.
struct Frame {
    glm::dvec3 g, t, x;
};
Frame frame(const glm::dvec3& gaze, const glm::dvec3& up) {
    Frame fr;
    fr.g = glm::normalize(gaze);
    fr.t = glm::normalize(up - glm::dot(up, fr.g) * fr.g);
    fr.x = glm::cross(fr.g, fr.t);
    return fr;
}

glm::dvec3 apply_vector(const glm::mat4& m, const glm::dvec3& v) { return glm::dvec3(D(m) * glm::dvec4(v, 0.0)); }

}  // namespace

// ---------------------------------------------------------------- Lab2.T1

TEST_CASE("lab2.model.trs.vs_glm", "[lab02][task:T1][points:5]") {
    struct Case {
        glm::vec3 t;
        glm::quat q;
        glm::vec3 s;
    };
    const Case cases[] = {
        {{0, 0, 0}, glm::quat(1, 0, 0, 0), {1, 1, 1}},
        {{1.5f, -2, 0.25f}, axis_angle(0.7, {0, 1, 0}), {1, 1, 1}},
        {{-3, 4, 10}, axis_angle(2.9, {1, -2, 0.5}), {2, 0.5f, 3}},
        {{0.1f, 0.2f, 0.3f}, axis_angle(pi, {0, 0, 1}), {-1, 1, 1}},  // a mirror is a valid scale
    };
    for (const Case& c : cases) {
        const glm::mat4 m = model_matrix(c.t, c.q, c.s);
        INFO("t = (" << c.t.x << ", " << c.t.y << ", " << c.t.z << "), q.w = " << c.q.w);
        CHECK(close(m, glm_trs(c.t, c.q, c.s)));
    }
}

TEST_CASE("lab2.model.trs.order", "[lab02][task:T1][points:2]") {
    // Scale by (2, 1, 1), then turn 90° about z, then move by (1, 2, 3):
    // (1,0,0) → (2,0,0) → (0,2,0) → (1,4,3);  (0,1,0) → (0,1,0) → (−1,0,0) → (0,2,3).
    const glm::mat4 m = model_matrix({1, 2, 3}, axis_angle(pi / 2, {0, 0, 1}), {2, 1, 1});
    CHECK(max_abs_diff(project(m, {1, 0, 0}), {1, 4, 3}) <= 1e-6);
    CHECK(max_abs_diff(project(m, {0, 1, 0}), {0, 2, 3}) <= 1e-6);
    CHECK(max_abs_diff(project(m, {0, 0, 0}), {1, 2, 3}) <= 1e-6);
    // A direction (w = 0) is not translated.
    CHECK(max_abs_diff(apply_vector(m, {0, 0, 1}), {0, 0, 1}) <= 1e-6);
}

TEST_CASE("lab2.model.node.matrix_or_trs", "[lab02][task:T1][points:3]") {
    rasterlab::Node node;
    node.translation = {5, 6, 7};
    node.rotation = axis_angle(1.0, {1, 1, 0});
    node.scale = {2, 2, 2};
    // Without a matrix: T·R·S of the node's fields.
    CHECK(close(model_matrix(node), glm_trs(node.translation, node.rotation, node.scale)));
    // With a matrix (here a shear, which no TRS can express), it is returned as is.
    glm::mat4 given(1.0f);
    given[1][0] = 0.5f;  // x += 0.5·y
    given[3] = glm::vec4(-1, 0, 2, 1);
    node.matrix = given;
    const glm::mat4 m = model_matrix(node);
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            INFO("entry m[" << c << "][" << r << "] (column " << c << ", row " << r << ")");
            CHECK(m[c][r] == given[c][r]);
        }
}

// ---------------------------------------------------------------- Lab2.T2

TEST_CASE("lab2.view.camera_frame", "[lab02][task:T2][points:6]") {
    // Up is deliberately not perpendicular to gaze.
    const glm::vec3 eye(3, 2, 5), gaze(-1, -0.5f, -2), up(0, 1, 0);
    const glm::mat4 v = view_matrix(eye, gaze, up);
    const Frame fr = frame(glm::dvec3(gaze), glm::dvec3(up));
    const double tol = 1e-5;
    // e → origin; e + g → (0, 0, −|g|).
    CHECK(max_abs_diff(project(v, glm::dvec3(eye)), {0, 0, 0}) <= tol);
    CHECK(max_abs_diff(project(v, glm::dvec3(eye) + glm::dvec3(gaze)), {0, 0, -glm::length(glm::dvec3(gaze))}) <= tol);
    // ĝ → −Z, t̂ → +Y, ĝ×t̂ → +X.
    CHECK(max_abs_diff(apply_vector(v, fr.g), {0, 0, -1}) <= tol);
    CHECK(max_abs_diff(apply_vector(v, fr.t), {0, 1, 0}) <= tol);
    CHECK(max_abs_diff(apply_vector(v, fr.x), {1, 0, 0}) <= tol);
    // The world's up points into the upper half of the view.
    CHECK(project(v, glm::dvec3(eye) + glm::dvec3(0, 1, 0)).y > 0.5);
    // Rigid: the 3×3 block is a rotation (orthonormal, det +1), last row (0,0,0,1).
    const glm::dmat3 r(D(v));
    CHECK(max_abs_diff(glm::dmat4(glm::transpose(r) * r), glm::dmat4(1.0)) <= 1e-6);
    CHECK(glm::determinant(r) == Approx(1.0).margin(1e-6));
    CHECK(v[0][3] == 0.0f);
    CHECK(v[1][3] == 0.0f);
    CHECK(v[2][3] == 0.0f);
    CHECK(v[3][3] == Approx(1.0f).margin(1e-7));
}

TEST_CASE("lab2.view.hand_values", "[lab02][task:T2][points:3]") {
    // At the origin, looking down −Z with +Y up already: the identity, whatever
    // the lengths of gaze and up, and whatever up's component along gaze.
    const glm::vec3 o(0, 0, 0);
    CHECK(close(view_matrix(o, {0, 0, -1}, {0, 1, 0}), glm::dmat4(1.0)));
    CHECK(close(view_matrix(o, {0, 0, -7}, {0, 5, 0}), glm::dmat4(1.0)));
    CHECK(close(view_matrix(o, {0, 0, -1}, {0, 1, 1}), glm::dmat4(1.0)));  // Gram–Schmidt
    // Looking down +X with +Y up: ĝ = X, t̂ = Y, ĝ×t̂ = Z. R_view⁻¹ has columns
    // (Z, Y, −X), so R_view has those as ROWS: world X → view −Z, world Z → view +X.
    glm::dmat4 expected(0.0);
    expected[2][0] = 1;   // row 0 = (0, 0, 1, 0)
    expected[1][1] = 1;   // row 1 = (0, 1, 0, 0)
    expected[0][2] = -1;  // row 2 = (−1, 0, 0, 0)
    expected[3][3] = 1;
    CHECK(close(view_matrix(o, {1, 0, 0}, {0, 1, 0}), expected));
    // Moving the eye to (2, 0, 0) adds T_view = translate(−e) on the right:
    // the last column becomes R_view·(−e) = (0, 0, 2).
    expected[3] = glm::dvec4(0, 0, 2, 1);
    CHECK(close(view_matrix({2, 0, 0}, {1, 0, 0}, {0, 1, 0}), expected));
}

TEST_CASE("lab2.view.vs_glm_lookat", "[lab02][task:T2][points:4]") {
    // Identity: view_matrix(e, g, t) == glm::lookAtRH(e, e + g, t).
    struct Cam {
        glm::vec3 eye, gaze, up;
    };
    const Cam cams[] = {
        {{0, 1.5f, 4}, {0, -1, -4}, {0, 1, 0}},  // the benchmark camera
        {{-2, 0.5f, 1}, {3, 0.25f, -1}, {0, 1, 0}},
        {{10, -20, 30}, {-1, 2, -3}, {0.2f, 0.9f, 0.1f}},
        {{0, 0, 0}, {0, -1, 0.01f}, {0, 0, -1}},  // looking almost straight down
    };
    for (const Cam& c : cams) {
        const glm::dvec3 e(c.eye), g(c.gaze), t(c.up);
        INFO("eye (" << e.x << ", " << e.y << ", " << e.z << ")");
        CHECK(close(view_matrix(c.eye, c.gaze, c.up), glm::lookAtRH(e, e + g, t)));
    }
}

TEST_CASE("lab2.view.errors.parallel_and_zero", "[lab02][task:T2][points:3][extreme]") {
    using rasterlab::InputError;
    const glm::vec3 e(1, 2, 3);
    // Parallel, antiparallel, parallel with other lengths, and 1e-8 rad apart.
    REQUIRE_THROWS_AS(view_matrix(e, {0, 1, 0}, {0, 1, 0}), InputError);
    REQUIRE_THROWS_WITH(view_matrix(e, {0, 1, 0}, {0, 1, 0}), ContainsSubstring("parallel"));
    REQUIRE_THROWS_WITH(view_matrix(e, {0, -1, 0}, {0, 1, 0}), ContainsSubstring("parallel"));
    REQUIRE_THROWS_WITH(view_matrix(e, {0, 3, 0}, {0, 0.5f, 0}), ContainsSubstring("parallel"));
    REQUIRE_THROWS_WITH(view_matrix(e, {1e-8f, 1, 0}, {0, 1, 0}), ContainsSubstring("parallel"));
    // Zero vectors: no direction at all.
    REQUIRE_THROWS_AS(view_matrix(e, {0, 0, 0}, {0, 1, 0}), InputError);
    REQUIRE_THROWS_WITH(view_matrix(e, {0, 0, 0}, {0, 1, 0}), ContainsSubstring("gaze") && ContainsSubstring("zero"));
    REQUIRE_THROWS_WITH(view_matrix(e, {0, 0, -1}, {0, 0, 0}), ContainsSubstring("up") && ContainsSubstring("zero"));
    // Not finite.
    const float nan = std::numeric_limits<float>::quiet_NaN();
    REQUIRE_THROWS_AS(view_matrix({nan, 0, 0}, {0, 0, -1}, {0, 1, 0}), InputError);
    REQUIRE_THROWS_AS(view_matrix(e, {0, 0, -1}, {0, nan, 0}), InputError);
}

TEST_CASE("lab2.view.nearly_parallel_still_works", "[lab02][task:T2][points:2][extreme]") {
    // 1e-3 rad between gaze and up is well above kParallelSine: a valid camera.
    // Gram–Schmidt in float loses about ε/θ ≈ 1e-4 here, hence the tolerance.
    const double a = 1e-3;
    const glm::vec3 gaze(float(std::sin(a)), float(std::cos(a)), 0), up(0, 1, 0);
    const glm::mat4 v = view_matrix({0, 0, 0}, gaze, up);
    REQUIRE(all_finite(v));
    const Frame fr = frame(glm::dvec3(gaze), glm::dvec3(up));
    CHECK(max_abs_diff(apply_vector(v, fr.g), {0, 0, -1}) <= 1e-3);
    CHECK(max_abs_diff(apply_vector(v, fr.t), {0, 1, 0}) <= 1e-3);
    const glm::dmat3 r(D(v));
    CHECK(max_abs_diff(glm::dmat4(glm::transpose(r) * r), glm::dmat4(1.0)) <= 1e-3);
}

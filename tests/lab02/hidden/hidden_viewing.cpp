// Lab 2 — hidden tests (instructor only): the same properties as the public
// tests, on inputs the student has not seen. Random inputs come from a fixed
// seed, so every run checks the same cases.
#include "support/catch.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "02_viewing/viewing.hpp"
#include "../lab02_util.hpp"
#include "rasterlab/error.hpp"

using namespace rasterlab::lab2;
using namespace lab2test;
using rasterlab::InputError;

namespace {

struct Rng {
    std::mt19937 gen{20240601u};
    double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
    glm::dvec3 vec(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi)}; }
};

}  // namespace

TEST_CASE("lab2.hidden.model.scene_nodes", "[lab02][task:T1][hidden][points:3]") {
    Rng rng;
    for (int i = 0; i < 20; ++i) {
        const glm::vec3 t(rng.vec(-50, 50));
        const glm::dvec3 axis = rng.vec(-1, 1) + glm::dvec3(0, 0, 1e-3);
        const glm::quat q(glm::angleAxis(rng.uniform(-pi, pi), glm::normalize(axis)));
        const glm::vec3 s(rng.vec(0.1, 4));
        INFO("case " << i << ": t = (" << t.x << ", " << t.y << ", " << t.z << "), q = (" << q.w << ", " << q.x << ", "
                     << q.y << ", " << q.z << "), s = (" << s.x << ", " << s.y << ", " << s.z << ")");
        rasterlab::Node node;
        node.translation = t;
        node.rotation = q;
        node.scale = s;
        const glm::dmat4 expected = glm::translate(glm::dmat4(1.0), glm::dvec3(t)) *
                                    glm::mat4_cast(glm::normalize(glm::dquat(q))) *
                                    glm::scale(glm::dmat4(1.0), glm::dvec3(s));
        CHECK(close(model_matrix(node), expected));
        CHECK(close(model_matrix(t, q, s), expected));
    }
    // A zero scale hides a node: allowed, finite.
    CHECK(all_finite(model_matrix({1, 2, 3}, glm::quat(1, 0, 0, 0), {0, 0, 0})));
}

TEST_CASE("lab2.hidden.view.random_cameras", "[lab02][task:T2][hidden][points:3]") {
    Rng rng;
    for (int i = 0; i < 50; ++i) {
        const glm::dvec3 e = rng.vec(-20, 20), g = rng.vec(-1, 1), t = rng.vec(-1, 1);
        if (glm::length(glm::cross(glm::normalize(g), glm::normalize(t))) < 0.05) continue;  // keep well-posed
        INFO("case " << i << ": eye (" << e.x << ", " << e.y << ", " << e.z << "), gaze (" << g.x << ", " << g.y << ", "
                     << g.z << "), up (" << t.x << ", " << t.y << ", " << t.z << ")");
        const glm::mat4 v = view_matrix(glm::vec3(e), glm::vec3(g), glm::vec3(t));
        const glm::dvec3 ef{glm::vec3(e)}, gf{glm::vec3(g)}, tf{glm::vec3(t)};  // what was passed
        CHECK(close(v, glm::lookAtRH(ef, ef + gf, tf), 2e-6));
        CHECK(max_abs_diff(project(v, ef), {0, 0, 0}) <= 1e-5 * (1 + glm::length(ef)));
        const glm::dvec3 gh = glm::normalize(gf);
        CHECK(max_abs_diff(glm::dvec3(D(v) * glm::dvec4(gh, 0)), {0, 0, -1}) <= 1e-5);
    }
    // Looking straight up or down the world's up: no unique camera.
    REQUIRE_THROWS_WITH(view_matrix({0, 0, 0}, {0, -2, 0}, {0, 1, 0}), Catch::Matchers::ContainsSubstring("parallel"));
    REQUIRE_THROWS_AS(view_matrix({0, 0, 0}, {0, 0, -1}, {0, 0, 3}), InputError);
}

TEST_CASE("lab2.hidden.ortho.random_boxes", "[lab02][task:T3][hidden][points:1]") {
    Rng rng;
    for (int i = 0; i < 20; ++i) {
        const double l = rng.uniform(-10, 0), r = l + rng.uniform(0.5, 10);
        const double b = rng.uniform(-10, 0), t = b + rng.uniform(0.5, 10);
        const double n = rng.uniform(-5, 5), f = n - rng.uniform(0.5, 50);
        const float lf = float(l), rf = float(r), bf = float(b), tf = float(t), nf = float(n), ff = float(f);
        INFO("case " << i << ": m_ortho(" << lf << ", " << rf << ", " << bf << ", " << tf << ", " << nf << ", " << ff << ")");
        const glm::mat4 m = m_ortho(lf, rf, bf, tf, nf, ff);
        CHECK(close(m, flip_z() * glm::orthoRH_NO(double(lf), double(rf), double(bf), double(tf), -double(nf),
                                                 -double(ff))));
        for (const Corner& c : box_corners(lf, rf, bf, tf, nf, ff)) {
            INFO("corner (" << c.point.x << ", " << c.point.y << ", " << c.point.z << ") -> NDC (" << c.ndc.x << ", "
                            << c.ndc.y << ", " << c.ndc.z << ")");
            CHECK(max_abs_diff(project(m, c.point), c.ndc) <= 1e-5);
        }
    }
}

TEST_CASE("lab2.hidden.persp.random_frusta", "[lab02][task:T5][hidden][points:2]") {
    Rng rng;
    for (int i = 0; i < 20; ++i) {
        const double n = -rng.uniform(0.05, 2), f = n * rng.uniform(2, 1000);
        const double l = rng.uniform(-1, 0.5), r = l + rng.uniform(0.1, 2);
        const double b = rng.uniform(-1, 0.5), t = b + rng.uniform(0.1, 2);
        const float lf = float(l), rf = float(r), bf = float(b), tf = float(t), nf = float(n), ff = float(f);
        INFO("case " << i << ": m_persp(" << lf << ", " << rf << ", " << bf << ", " << tf << ", " << nf << ", " << ff << ")");
        const glm::mat4 m = m_persp(lf, rf, bf, tf, nf, ff);
        CHECK(close(m, diag(-1, -1, 1, -1) * glm::frustumRH_NO(double(lf), double(rf), double(bf), double(tf),
                                                              -double(nf), -double(ff))));
        for (const Corner& c : frustum_corners(lf, rf, bf, tf, nf, ff)) {
            INFO("corner (" << c.point.x << ", " << c.point.y << ", " << c.point.z << ") -> NDC (" << c.ndc.x << ", "
                            << c.ndc.y << ", " << c.ndc.z << ")");
            CHECK(max_abs_diff(project(m, c.point), c.ndc) <= 1e-5);
        }
        // The squish alone fixes the near plane and the far plane's z — up to the
        // float rounding of its entries n + f and nf, which is relative to |f|.
        const glm::mat4 s = m_persp_to_ortho(nf, ff);
        CHECK(std::abs(project(s, {r, t, nf}).z - nf) <= 1e-6 * (1 - ff));
        CHECK(std::abs(project(s, {l * 3, b, ff}).z - ff) <= 1e-6 * (1 - ff));
    }
}

TEST_CASE("lab2.hidden.fovy.benchmark_camera", "[lab02][task:T7][hidden][points:2]") {
    // The project's benchmark camera: fovY 45°, 1920×1080, near 0.1, far 100.
    const float fovy = float(pi / 4), aspect = 1920.0f / 1080.0f;
    const glm::dmat4 gl = glm::perspectiveRH_NO(double(fovy), double(aspect), 0.1, 100.0);
    CHECK(close(m_persp(fovy, aspect, -0.1f, -100.0f), diag(-1, -1, 1, -1) * gl));
    CHECK(close(m_clip(fovy, aspect, -0.1f, -100.0f), flip_z() * gl));
    // The whole chain: the look-at centre (0, 0.5, 0) lands on the image centre.
    const glm::mat4 v = view_matrix({0, 1.5f, 4}, {0, -1, -4}, {0, 1, 0});
    const glm::mat4 mvp = m_clip(fovy, aspect, -0.1f, -100.0f) * v;
    const glm::dvec3 ndc = project(mvp, {0, 0.5, 0});
    const glm::dvec3 px = project(m_viewport(1920, 1080), ndc);
    CHECK(std::abs(px.x - 960) <= 1e-3);
    CHECK(std::abs(px.y - 540) <= 1e-3);
    // A point above the centre is above it on screen (y up).
    CHECK(project(m_viewport(1920, 1080), project(mvp, {0, 1.0, 0})).y > 540);
}

TEST_CASE("lab2.hidden.viewport.odd_sizes", "[lab02][task:T8][hidden][points:2]") {
    // 1×1: the one pixel's centre (0.5, 0.5) is NDC (0, 0).
    CHECK(max_abs_diff(project(m_viewport(1, 1), {0, 0, 0.25}), {0.5, 0.5, 0.25}) == 0.0);
    // 7×3: pixel (6, 2), the top-right one, has its centre at NDC (13/7 − 1, 5/3 − 1).
    const glm::mat4 m = m_viewport(7, 3);
    CHECK(max_abs_diff(project(m, {13.0 / 7 - 1, 5.0 / 3 - 1, -1}), {6.5, 2.5, -1}) <= 1e-6);
    CHECK(max_abs_diff(project(m, {-1, 1, 0}), {0, 3, 0}) == 0.0);  // top-left corner
}

TEST_CASE("lab2.hidden.squished_z.monotone_and_max", "[lab02][task:T4][hidden][points:2]") {
    // Increasing in z (the depth order survives), and the largest move
    // z − z' = (√|f| − √|n|)² happens at z = −√(nf).
    const double n = -0.3, f = -70;
    double prev = -std::numeric_limits<double>::infinity(), best = 0, best_z = 0;
    for (int k = 0; k <= 20000; ++k) {
        const double z = f + (n - f) * k / 20000;
        const double zp = squished_z(z, n, f);
        INFO("squished_z(" << z << ", n = -0.3, f = -70) = " << zp << ", the previous z' was " << prev);
        CHECK(zp >= prev);
        prev = zp;
        if (z - zp > best) best = z - zp, best_z = z;
    }
    const double expected = std::pow(std::sqrt(-f) - std::sqrt(-n), 2);
    CHECK(best == Approx(expected).epsilon(1e-6));
    CHECK(best_z == Approx(-std::sqrt(n * f)).epsilon(2e-3));
    // Non-dyadic planes: fixed up to the rounding of n + f (a few ulp of |f|).
    CHECK(std::abs(squished_z(n, n, f) - n) <= 8 * std::numeric_limits<double>::epsilon() * -f);
    CHECK(std::abs(squished_z(f, n, f) - f) <= 8 * std::numeric_limits<double>::epsilon() * -f);
}

TEST_CASE("lab2.hidden.extreme.bad_inputs", "[lab02][task:T7][hidden][points:2][extreme]") {
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    REQUIRE_THROWS_AS(m_clip(-0.5f, 1, -1, -10), InputError);
    REQUIRE_THROWS_AS(m_clip(1, -2, -1, -10), InputError);
    REQUIRE_THROWS_AS(m_clip(1, 1, 0.1f, 100), InputError);  // distances instead of z
    REQUIRE_THROWS_AS(m_persp(1.0f, 1.0f, -1.0f, -1.0f), InputError);  // f = n
    REQUIRE_THROWS_AS(m_persp(-1.0f, 1.0f, -1.0f, 1.0f, -1.0f, -inf), InputError);
    REQUIRE_THROWS_AS(m_ortho(-1, 1, -1, nan, 1, -1), InputError);
    REQUIRE_THROWS_AS(model_matrix({0, 0, 0}, glm::quat(nan, 0, 0, 0), {1, 1, 1}), InputError);
    REQUIRE_THROWS_AS(squished_z(-1, -1, nan), InputError);
}

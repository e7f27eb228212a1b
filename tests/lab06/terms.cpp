// Lab6.T1–T5 — the Blinn-Phong terms one at a time, and the original Phong
// model against Blinn-Phong. Expected values are hand-computed (shown).
#include "lab06_util.hpp"

using namespace lab6test;

TEST_CASE("lab6.ambient.hand", "[lab06][task:T1][points:2]") {
    // L_a = k_a · I_a per channel: (0.1, 0.2, 0.4) · (2, 1, 0.5) = (0.2, 0.2, 0.2).
    CHECK(near(ambient_term({0.1f, 0.2f, 0.4f}, {2.0f, 1.0f, 0.5f}), {0.2f, 0.2f, 0.2f}));
    CHECK(near(ambient_term({0.05f, 0.05f, 0.05f}, glm::vec3(1.0f)), glm::vec3(0.05f)));
    CHECK(ambient_term(glm::vec3(0.0f), glm::vec3(7.0f)) == glm::vec3(0.0f));
}

TEST_CASE("lab6.diffuse.hand", "[lab06][task:T2][points:3]") {
    const glm::vec3 n(0, 0, 1), kd(0.8f, 0.4f, 0.2f), E(2.0f, 2.0f, 1.0f);
    // Light straight above: max(0, n·l) = 1 → k_d · E = (1.6, 0.8, 0.2).
    CHECK(near(diffuse_term(kd, E, n, n), {1.6f, 0.8f, 0.2f}));
    // 60° off the normal: cos 60° = 1/2.
    CHECK(near(diffuse_term(kd, E, n, in_xz(60)), {0.8f, 0.4f, 0.1f}));
    // Lambert: the same for any azimuth of l around n.
    CHECK(near(diffuse_term(kd, E, n, unit(1, 1, std::sqrt(2.0f) * std::tan(float(M_PI / 3)))),
               diffuse_term(kd, E, n, unit(-1, 1, std::sqrt(2.0f) * std::tan(float(M_PI / 3)))), 1e-6f));
    // Grazing and behind the surface: 0, never negative.
    CHECK(near(diffuse_term(kd, E, n, {1, 0, 0}), glm::vec3(0.0f)));
    CHECK(diffuse_term(kd, E, n, in_xz(120)) == glm::vec3(0.0f));
    CHECK(diffuse_term(kd, E, n, -n) == glm::vec3(0.0f));
    // A zero normal or a zero light direction: no light.
    CHECK(diffuse_term(kd, E, glm::vec3(0.0f), n) == glm::vec3(0.0f));
    CHECK(diffuse_term(kd, E, n, glm::vec3(0.0f)) == glm::vec3(0.0f));
}

TEST_CASE("lab6.half_vector.hand", "[lab06][task:T3][points:2]") {
    // v = l → h = v.
    CHECK(near(half_vector(in_xz(30), in_xz(30)), in_xz(30)));
    // Perpendicular: h = (x + z)/√2.
    CHECK(near(half_vector({1, 0, 0}, {0, 0, 1}), unit(1, 0, 1)));
    // The bisector in the plane: 70° and −10° → 30°.
    CHECK(near(half_vector(in_xz(70), in_xz(-10)), in_xz(30), 2e-7f));
    // Unit length.
    const glm::vec3 h = half_vector(unit(1, 2, 3), unit(-3, 1, 2));
    CHECK(glm::length(h) == Approx(1.0).margin(1e-6));
    // v + l = (−2, 3, 5)/√14.
    CHECK(near(h, unit(-2, 3, 5), 1e-6f));
}

TEST_CASE("lab6.half_vector.opposite", "[lab06][task:T3][points:2][extreme]") {
    // v = −l: h is undefined; the contract says zero.
    CHECK(half_vector({0, 0, 1}, {0, 0, -1}) == glm::vec3(0.0f));
    CHECK(half_vector(in_xz(40), -in_xz(40)) == glm::vec3(0.0f));
    // Nearly opposite (0.01° from −l, ‖v + l‖ = 1.7e-4 > 1e-6): still defined, a unit
    // vector perpendicular to both, here +x.
    const glm::vec3 h = half_vector(in_xz(0.01), {0, 0, -1});
    REQUIRE(finite(h));
    CHECK(glm::length(h) == Approx(1.0).margin(1e-5));
    CHECK(near(h, {1, 0, 0}, 1e-3f));
    // One input zero: the other one.
    CHECK(near(half_vector(glm::vec3(0.0f), in_xz(20)), in_xz(20)));
    // … and the specular term at v = −l is 0, not NaN.
    const glm::vec3 s = specular_term(glm::vec3(1.0f), glm::vec3(1.0f), {0, 0, 1}, half_vector({0, 0, 1}, {0, 0, -1}), 0.0f);
    CHECK(s == glm::vec3(0.0f));
}

TEST_CASE("lab6.specular.hand", "[lab06][task:T4][points:3]") {
    const glm::vec3 n(0, 0, 1), ks(0.5f, 0.25f, 1.0f), E(2.0f);
    // n = h: max(0, 1)^p = 1 → k_s · E.
    CHECK(near(specular_term(ks, E, n, n, 64.0f), {1.0f, 0.5f, 2.0f}));
    // cos 60° = 1/2, p = 2 → 1/4.
    CHECK(near(specular_term(ks, E, n, in_xz(60), 2.0f), {0.25f, 0.125f, 0.5f}));
    // n·h = 0.8, p = 3 → 0.512.
    CHECK(near(specular_term(glm::vec3(1.0f), glm::vec3(1.0f), n, {0.6f, 0.0f, 0.8f}, 3.0f), glm::vec3(0.512f), 1e-6f));
    // h facing away: 0.
    CHECK(specular_term(ks, E, n, in_xz(100), 2.0f) == glm::vec3(0.0f));
    // h = 0 (undefined): 0.
    CHECK(specular_term(ks, E, n, glm::vec3(0.0f), 2.0f) == glm::vec3(0.0f));
    // Not gated by n·l, as the notes (and the benchmark) write it: a light 10°
    // below the horizon (l at 100°, diffuse 0) seen from −30° has h at 35°,
    // n·h = cos 35° > 0, so a highlight remains: 0.5 · 2 · cos²35°.
    const glm::vec3 below = in_xz(100), eye = in_xz(-30);
    CHECK(diffuse_term(ks, E, n, below) == glm::vec3(0.0f));
    CHECK(specular_term(ks, E, n, half_vector(eye, below), 2.0f).x ==
          Approx(std::pow(std::cos(35 * M_PI / 180), 2)).epsilon(1e-5));
    // Larger p, narrower highlight: at 20° off, p = 100 is darker than p = 10.
    CHECK(specular_term(ks, E, n, in_xz(20), 100.0f).x < specular_term(ks, E, n, in_xz(20), 10.0f).x);
}

TEST_CASE("lab6.specular.extreme_exponents", "[lab06][task:T4][points:3][extreme]") {
    const glm::vec3 n(0, 0, 1), one(1.0f);
    // p = 0: 1 on the whole side n·h > 0, 0 at and beyond n·h = 0 ("0^0" counts as 0).
    CHECK(specular_term(one, one, n, in_xz(80), 0.0f) == one);
    CHECK(specular_term(one, one, n, {1, 0, 0}, 0.0f) == glm::vec3(0.0f));
    CHECK(specular_term(one, one, n, in_xz(100), 0.0f) == glm::vec3(0.0f));
    // p = 1e4: exactly 1 at the peak; 0.999^1e4 = e^(1e4·ln 0.999) = 4.517e-5 at n·h = 0.999;
    // 0.9^1e4 underflows to 0 — finite, never NaN.
    CHECK(specular_term(one, one, n, n, 1e4f) == one);
    const glm::vec3 s = specular_term(one, one, n, {std::sqrt(1.0f - 0.999f * 0.999f), 0.0f, 0.999f}, 1e4f);
    CHECK(s.x == Approx(std::exp(1e4 * std::log(0.999))).epsilon(2e-3));
    const glm::vec3 z = specular_term(one, one, n, {std::sqrt(1.0f - 0.81f), 0.0f, 0.9f}, 1e4f);
    CHECK(finite(z));
    CHECK(z.x >= 0.0f);
    {
        INFO("z.x = " << z.x);  // (1e-30 is below the 9 decimals of a float in the failure message)
        CHECK(z.x < 1e-30f);
    }
    // n·h a rounding step above 1 (unnormalized by an ulp): capped at 1, not above.
    const glm::vec3 big = specular_term(one, one, n, {0.0f, 0.0f, 1.0000001f}, 1e4f);
    CHECK(big.x <= 1.0f);
    CHECK(big.x == Approx(1.0f).margin(1e-6));
}

TEST_CASE("lab6.phong.reflection_vector", "[lab06][task:T5][points:3]") {
    const glm::vec3 n(0, 0, 1);
    // r = 2(n·l)n − l: l = (0.6, 0, 0.8) → r = (−0.6, 0, 0.8).
    CHECK(near(reflect_direction(n, {0.6f, 0.0f, 0.8f}), {-0.6f, 0.0f, 0.8f}));
    CHECK(near(reflect_direction(n, n), n));
    CHECK(near(reflect_direction(unit(1, 1, 0), {1, 0, 0}), {0, 1, 0}, 1e-6f));
    // At the mirror direction r·v = 1 → k_s · E; p = 2 at r·v = 0.8 → 0.64.
    const glm::vec3 r = reflect_direction(n, {0.6f, 0.0f, 0.8f});
    CHECK(near(phong_specular_term(glm::vec3(0.5f), glm::vec3(2.0f), r, r, 50.0f), glm::vec3(1.0f)));
    CHECK(near(phong_specular_term(glm::vec3(1.0f), glm::vec3(1.0f), r, {0, 0, 1}, 2.0f), glm::vec3(0.64f), 1e-6f));
    CHECK(phong_specular_term(glm::vec3(1.0f), glm::vec3(1.0f), r, -r, 0.0f) == glm::vec3(0.0f));
}

TEST_CASE("lab6.phong_vs_blinn.contrast", "[lab06][task:T5][points:4]") {
    // Coplanar n, l, v: l at +40° from n, v at −40° + θ, so the mirror direction r
    // is at −40° and θ = angle(r, v). The half vector h sits at θ/2 from n:
    // Blinn-Phong's cos α = cos(θ/2) while Phong's r·v = cos θ.
    const glm::vec3 n(0, 0, 1), l = in_xz(40), one(1.0f);
    const float p = 16.0f;
    for (double theta : {0.0, 5.0, 10.0, 20.0, 30.0, 45.0}) {
        const glm::vec3 v = in_xz(-40 + theta);
        const float blinn = specular_term(one, one, n, half_vector(v, l), p).x;
        const float ph = phong_specular_term(one, one, reflect_direction(n, l), v, p).x;
        CAPTURE(theta, blinn, ph);
        CHECK(blinn == Approx(std::pow(std::cos(theta / 2 * M_PI / 180), p)).margin(1e-5));
        CHECK(ph == Approx(std::pow(std::cos(theta * M_PI / 180), p)).margin(1e-5));
        if (theta > 0) CHECK(blinn > ph);  // the same p: Blinn-Phong's highlight is wider
    }
    // With 4p Blinn-Phong's half-maximum angle is close to Phong's at p (both
    // ≈ sqrt(2 ln 2 / p) for large p): measure both by bisection on the functions.
    auto half_max = [&](auto&& f) {
        double lo = 0, hi = 90;
        for (int k = 0; k < 60; ++k) {
            const double mid = 0.5 * (lo + hi);
            (f(mid) > 0.5f ? lo : hi) = mid;
        }
        return lo;
    };
    const double th_phong = half_max([&](double t) {
        return phong_specular_term(one, one, reflect_direction(n, l), in_xz(-40 + t), 64.0f).x;
    });
    const double th_blinn = half_max([&](double t) {
        return specular_term(one, one, n, half_vector(in_xz(-40 + t), l), 256.0f).x;
    });
    CHECK(th_phong == Approx(std::acos(std::pow(0.5, 1.0 / 64)) * 180 / M_PI).margin(0.01));
    CHECK(th_blinn == Approx(2 * std::acos(std::pow(0.5, 1.0 / 256)) * 180 / M_PI).margin(0.01));
    CHECK(th_blinn == Approx(th_phong).epsilon(0.01));
}

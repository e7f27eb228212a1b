// Hidden Lab 6 tests: no NaN anywhere, spot lights, the benchmark's variant (b)
// constants, and the convergence order of each shading frequency.
#include "../lab06_util.hpp"

#include <random>

using namespace lab6test;

TEST_CASE("lab6.specular.finite_everywhere", "[lab06][task:T4][points:3][hidden][extreme]") {
    // Random and degenerate directions (zero, opposite, equal), every stated p:
    // every term finite and within [0, coefficient · E].
    std::mt19937 rng(3);
    std::normal_distribution<float> g;
    std::vector<glm::vec3> dirs{glm::vec3(0.0f), {0, 0, 1}, {0, 0, -1}, {1, 0, 0}};
    for (int k = 0; k < 60; ++k) dirs.push_back(safe_normalize({g(rng), g(rng), g(rng)}));
    const glm::vec3 one(1.0f);
    for (float p : {0.0f, 1.0f, 64.0f, 1e4f})
        for (const auto& n : dirs)
            for (const auto& v : dirs)
                for (const auto& l : {dirs[1], dirs[2], dirs[7], -v, v}) {
                    INFO("p " << p << ", n = dirs[" << (&n - dirs.data()) << "], v = dirs[" << (&v - dirs.data())
                              << "], l = (" << l.x << ", " << l.y << ", " << l.z << ")");
                    const glm::vec3 h = half_vector(v, l);
                    const float s = specular_term(one, one, n, h, p).x;
                    const float r = phong_specular_term(one, one, reflect_direction(n, l), v, p).x;
                    const float d = diffuse_term(one, one, n, l).x;
                    REQUIRE(finite(h));
                    REQUIRE((s >= 0.0f && s <= 1.0f));
                    REQUIRE((r >= 0.0f && r <= 1.0f));
                    REQUIRE((d >= 0.0f && d <= 1.0f + 1e-6f));
                }
}

TEST_CASE("lab6.light.spot_cone", "[lab06][task:T6][points:3][hidden]") {
    // A spot at the origin shining down −z, inner 10°, outer 20°, 100 cd.
    PunctualLight L = point_light({0, 0, 0}, 100.0f);
    L.type = Light::Type::spot;
    L.direction = {0, 0, -1};
    L.inner_cone = float(10 * M_PI / 180);
    L.outer_cone = float(20 * M_PI / 180);
    auto at = [&](double deg) {  // a point 2 units away, `deg` off the axis
        const double a = deg * M_PI / 180;
        return light_sample(L, {float(2 * std::sin(a)), 0.0f, float(-2 * std::cos(a))}).E.x;
    };
    CHECK(at(0) == Approx(25.0).epsilon(1e-5));   // inside the inner cone: I/r²
    CHECK(at(9) == Approx(25.0).epsilon(1e-5));
    CHECK(at(25) == 0.0f);                        // outside the outer cone
    // Between: ((cos 15° − cos 20°)/(cos 10° − cos 20°))² · 25.
    const double t = (std::cos(15 * M_PI / 180) - std::cos(20 * M_PI / 180)) /
                     (std::cos(10 * M_PI / 180) - std::cos(20 * M_PI / 180));
    CHECK(at(15) == Approx(t * t * 25).epsilon(1e-3));
}

TEST_CASE("lab6.blinn_phong.benchmark_variant_b", "[lab06][task:T7][points:3][hidden]") {
    // shared/bench/llvmpipe/README.md, variant (b): colour = 0.05 + E·(0.7·max(N·L, 0)
    // + 0.4·max(N·H, 0)^64), E = 30/|Lp − P|², Lp = (3, 5, 2), eye (0, 1.5, 4).
    // The benchmark's GLSL, in double, at points of the sphere (centre (0, 1, 0)).
    const glm::dvec3 Lp(3, 5, 2), eye(0, 1.5, 4);
    BlinnPhongMaterial m;
    m.k_a = glm::vec3(0.05f);
    m.k_d = glm::vec3(0.7f);
    m.k_s = glm::vec3(0.4f);
    m.p = 64;
    const std::vector<PunctualLight> lights{point_light({3, 5, 2}, 30.0f)};
    for (const glm::dvec3 N : {glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(1, 1, 1)), glm::normalize(glm::dvec3(0.3, 0.4, 1)),
                               glm::normalize(glm::dvec3(-1, -0.2, 0.1))}) {
        const glm::dvec3 P = glm::dvec3(0, 1, 0) + N;
        const glm::dvec3 L = glm::normalize(Lp - P), V = glm::normalize(eye - P), H = glm::normalize(L + V);
        const double E = 30.0 / glm::dot(Lp - P, Lp - P);
        const double want = 0.05 + E * (0.7 * std::max(glm::dot(N, L), 0.0) + 0.4 * std::pow(std::max(glm::dot(N, H), 0.0), 64));
        const glm::vec3 got = blinn_phong({glm::vec3(P), glm::vec3(N)}, glm::vec3(eye), m, lights, glm::vec3(1.0f));
        CAPTURE(N.x, N.y, N.z, want);
        CHECK(got.x == Approx(want).epsilon(1e-5).margin(1e-6));
        CHECK(got.z == Approx(want).epsilon(1e-5).margin(1e-6));
    }
}

TEST_CASE("lab6.frequency.convergence_orders", "[lab06][task:T14][points:3][hidden]") {
    // Flat shading's normal is off by O(h) inside a triangle; Gouraud's and
    // Phong's interpolants are off by O(h²). So halving the tessellation
    // spacing halves flat's error and quarters the others' (32×16 → 64×32).
    // And at equal tessellation: Phong < Gouraud < flat.
    double e[3][2];
    for (int f = 0; f < 3; ++f) {
        e[f][0] = sphere_frequency_error(ShadingFrequency(f), 32, 16, 4);
        e[f][1] = sphere_frequency_error(ShadingFrequency(f), 64, 32, 4);
    }
    CAPTURE(e[0][0], e[0][1], e[1][0], e[1][1], e[2][0], e[2][1]);
    CHECK(e[0][0] / e[0][1] == Approx(2.0).margin(0.3));
    CHECK(e[1][0] / e[1][1] == Approx(4.0).margin(0.7));
    CHECK(e[2][0] / e[2][1] == Approx(4.0).margin(0.7));
    for (int k = 0; k < 2; ++k) {
        INFO("tessellation " << (k == 0 ? "32x16" : "64x32"));
        CHECK(e[2][k] < e[1][k]);
        CHECK(e[1][k] < e[0][k]);
    }
}

// Lab6.T6 — what a KHR_lights_punctual light delivers at a point: the notes'
// I/r² (point: candela / m² = lux), no falloff for directional lights (lux),
// the range window and the spot cone. Expected values are hand-computed.
#include "lab06_util.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "rasterlab/error.hpp"

using namespace lab6test;

TEST_CASE("lab6.light.point_inverse_square", "[lab06][task:T6][points:3]") {
    const PunctualLight L = point_light({0, 0, 0}, 30.0f, {1.0f, 0.5f, 0.25f});
    for (float r : {1.0f, 2.0f, 10.0f}) {
        const LightSample s = light_sample(L, {0, r, 0});
        CAPTURE(r);
        CHECK(s.r == Approx(r));
        CHECK(near(s.l, {0, -1, 0}));
        // E = colour · I / r²: r = 1 → 30, r = 2 → 7.5, r = 10 → 0.3.
        CHECK(s.E.x == Approx(30.0 / (r * r)).epsilon(1e-6));
        CHECK(s.E.y == Approx(15.0 / (r * r)).epsilon(1e-6));
        CHECK(s.E.z == Approx(7.5 / (r * r)).epsilon(1e-6));
    }
    // Off-axis: light at (3, 5, 2), point at (0, 1, 0): d = (3, 4, 2), r² = 29.
    const LightSample s = light_sample(point_light({3, 5, 2}, 30.0f), {0, 1, 0});
    CHECK(s.r == Approx(std::sqrt(29.0)).epsilon(1e-6));
    CHECK(near(s.l, unit(3, 4, 2)));
    CHECK(s.E.x == Approx(30.0 / 29.0).epsilon(1e-6));
}

TEST_CASE("lab6.light.directional_no_falloff", "[lab06][task:T6][points:2]") {
    // Travels down −y with 3 lux: l = +y everywhere, E = 3 · colour, r = 0.
    const PunctualLight L = directional_light({0, -1, 0}, 3.0f, {1.0f, 0.5f, 0.0f});
    for (const glm::vec3 P : {glm::vec3(0.0f), glm::vec3(100, -50, 7), glm::vec3(1e4f)}) {
        INFO("P = (" << P.x << ", " << P.y << ", " << P.z << ")");
        const LightSample s = light_sample(L, P);
        CHECK(near(s.l, {0, 1, 0}));
        CHECK(near(s.E, {3.0f, 1.5f, 0.0f}));
        CHECK(s.r == 0.0f);
    }
}

TEST_CASE("lab6.light.range_window", "[lab06][task:T6][points:2]") {
    PunctualLight L = point_light({0, 0, 0}, 16.0f);
    L.range = 4.0f;
    // r = 2 = range/2: (1 − (1/2)⁴) · 16 / 4 = 15/16 · 4 = 3.75.
    CHECK(light_sample(L, {2, 0, 0}).E.x == Approx(3.75).epsilon(1e-6));
    // r = 1: (1 − 1/256) · 16 = 15.9375.
    CHECK(light_sample(L, {0, 0, 1}).E.x == Approx(15.9375).epsilon(1e-6));
    // At and beyond the range: nothing.
    CHECK(light_sample(L, {4, 0, 0}).E == glm::vec3(0.0f));
    CHECK(light_sample(L, {0, 9, 0}).E == glm::vec3(0.0f));
    // No range: plain I/r² at r = 5.
    CHECK(light_sample(point_light({0, 0, 0}, 16.0f), {5, 0, 0}).E.x == Approx(0.64).epsilon(1e-6));
}

TEST_CASE("lab6.light.at_the_shading_point", "[lab06][task:T6][points:2][extreme]") {
    const PunctualLight L = point_light({1, 2, 3}, 5.0f);
    // r = 1e-6 < kMinLightDistance = 1e-4: the falloff uses 1e-4 → E = 5e8, finite.
    const LightSample s = light_sample(L, {1.0f, 2.0f, 3.0f - 1e-6f});
    REQUIRE(finite(s.E));
    CHECK(s.E.x == Approx(5.0 / 1e-8).epsilon(1e-5));
    CHECK(near(s.l, {0, 0, 1}, 1e-3f));
    // r = 0: no direction → l = 0, E = 0.
    const LightSample z = light_sample(L, {1, 2, 3});
    CHECK(z.l == glm::vec3(0.0f));
    CHECK(z.E == glm::vec3(0.0f));
    // The whole model there: ambient only, finite.
    BlinnPhongMaterial m;
    m.k_a = glm::vec3(0.1f);
    m.k_d = glm::vec3(0.5f);
    m.k_s = glm::vec3(0.5f);
    m.p = 32;
    const glm::vec3 c = blinn_phong({{1, 2, 3}, {0, 0, 1}}, {1, 2, 10}, m, {L}, glm::vec3(1.0f));
    CHECK(near(c, glm::vec3(0.1f)));
}

TEST_CASE("lab6.light.from_gltf_node", "[lab06][task:T6][points:2]") {
    // A glTF point light on a node translated to (0, 4, 0); intensity 8 cd, red.
    Light g;
    g.name = "bulb";
    g.type = Light::Type::point;
    g.color = {1.0f, 0.0f, 0.0f};
    g.intensity = 8.0f;
    const PunctualLight p = make_light(g, glm::translate(glm::mat4(1.0f), glm::vec3(0, 4, 0)));
    const LightSample s = light_sample(p, {0, 0, 0});
    CHECK(near(s.E, {0.5f, 0.0f, 0.0f}));  // 8 / 4²
    CHECK(near(s.l, {0, 1, 0}));
    // A directional light (sun, 2 lux) whose node is rotated −90° about x: its
    // local −Z turns into −Y, so it shines straight down and l = +Y.
    Light sun;
    sun.name = "sun";
    sun.type = Light::Type::directional;
    sun.intensity = 2.0f;
    const PunctualLight d = make_light(sun, glm::rotate(glm::mat4(1.0f), float(-M_PI / 2), glm::vec3(1, 0, 0)));
    const LightSample ds = light_sample(d, {5, 0, 5});
    CHECK(near(ds.l, {0, 1, 0}, 1e-6f));
    CHECK(near(ds.E, glm::vec3(2.0f)));
    // Bad parameters are input errors that name the light.
    g.intensity = -1.0f;
    CHECK_THROWS_AS(make_light(g, glm::mat4(1.0f)), rasterlab::InputError);
    CHECK_THROWS_WITH(make_light(g, glm::mat4(1.0f)), Catch::Matchers::ContainsSubstring("bulb"));
}

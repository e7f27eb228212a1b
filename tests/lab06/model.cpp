// Lab6.T7 and T15 — the whole Blinn-Phong model (and Phong's) on a
// hand-computed point, the glTF material mapping, and HDR output.
#include "lab06_util.hpp"

using namespace lab6test;

namespace {
// P = 0, n = +z, eye at (0, 0, 10) so v = +z, a 50 cd light at (3, 0, 4):
// r = 5, l = (0.6, 0, 0.8), E = 50/25 = 2; h = (0.6, 0, 1.8)/√3.6, n·h = 3/√10.
BlinnPhongMaterial hand_material() {
    BlinnPhongMaterial m;
    m.k_a = glm::vec3(0.1f);
    m.k_d = glm::vec3(0.5f);
    m.k_s = glm::vec3(0.25f);
    m.p = 2.0f;
    return m;
}
const Surface kPoint{{0, 0, 0}, {0, 0, 1}};
const glm::vec3 kHandEye(0, 0, 10);
}  // namespace

TEST_CASE("lab6.blinn_phong.sum_of_terms", "[lab06][task:T7][points:4]") {
    const std::vector<PunctualLight> lights{point_light({3, 0, 4}, 50.0f)};
    // L_a = 0.1; L_d = 0.5 · 2 · 0.8 = 0.8; L_s = 0.25 · 2 · (3/√10)² = 0.25 · 2 · 0.9 = 0.45.
    const glm::vec3 L = blinn_phong(kPoint, kHandEye, hand_material(), lights, glm::vec3(1.0f));
    CHECK(near(L, glm::vec3(1.35f), 2e-6f));
    // Without lights: ambient only (plus emissive).
    BlinnPhongMaterial m = hand_material();
    m.emissive = {0.0f, 0.0f, 0.5f};
    CHECK(near(blinn_phong(kPoint, kHandEye, m, {}, glm::vec3(2.0f)), {0.2f, 0.2f, 0.7f}));
    // Two lights add: the second, a 1-lux directional light straight down, gives
    // L_d = 0.5 · 1 · 1 and L_s = 0.25 · 1 · 1 (h = n).
    const std::vector<PunctualLight> two{point_light({3, 0, 4}, 50.0f), directional_light({0, 0, -1}, 1.0f)};
    CHECK(near(blinn_phong(kPoint, kHandEye, hand_material(), two, glm::vec3(1.0f)), glm::vec3(2.1f), 3e-6f));
    // The colour of k_d and of the light multiply per channel: a red light on a
    // green diffuse surface gives no diffuse light (only the white specular).
    m = hand_material();
    m.k_d = {0.0f, 0.5f, 0.0f};
    const std::vector<PunctualLight> red{point_light({3, 0, 4}, 50.0f, {1, 0, 0})};
    CHECK(near(blinn_phong(kPoint, kHandEye, m, red, glm::vec3(0.0f)), {0.45f, 0.0f, 0.0f}, 2e-6f));
}

TEST_CASE("lab6.blinn_phong.original_phong_model", "[lab06][task:T7][points:2]") {
    const std::vector<PunctualLight> lights{point_light({3, 0, 4}, 50.0f)};
    // r = (−0.6, 0, 0.8), r·v = 0.8, p = 2: L_s = 0.25 · 2 · 0.64 = 0.32; total 0.1 + 0.8 + 0.32.
    CHECK(near(phong(kPoint, kHandEye, hand_material(), lights, glm::vec3(1.0f)), glm::vec3(1.22f), 2e-6f));
    // Blinn-Phong's highlight is the larger one here (n·h = 0.949 > r·v = 0.8).
    CHECK(blinn_phong(kPoint, kHandEye, hand_material(), lights, glm::vec3(1.0f)).x >
          phong(kPoint, kHandEye, hand_material(), lights, glm::vec3(1.0f)).x);
}

TEST_CASE("lab6.blinn_phong.eye_at_the_point", "[lab06][task:T7][points:1][extreme]") {
    // v = 0 (the eye on the surface): h = l, everything finite.
    const std::vector<PunctualLight> lights{point_light({3, 0, 4}, 50.0f)};
    const glm::vec3 L = blinn_phong(kPoint, kPoint.position, hand_material(), lights, glm::vec3(1.0f));
    REQUIRE(finite(L));
    // h = l: n·h = 0.8 → L_s = 0.25 · 2 · 0.64 = 0.32; total 0.1 + 0.8 + 0.32.
    CHECK(near(L, glm::vec3(1.22f), 2e-6f));
    // A zero normal: ambient only.
    CHECK(near(blinn_phong({{0, 0, 0}, glm::vec3(0.0f)}, kHandEye, hand_material(), lights, glm::vec3(1.0f)),
               glm::vec3(0.1f)));
}

TEST_CASE("lab6.blinn_phong.gltf_material_mapping", "[lab06][task:T7][points:1]") {
    // glTF: base (0.8, 0.4, 0.2), metallic 0, roughness 0.5 → k_d = k_a = base,
    // k_s = 0.04, p = 2/α² − 2 with α = 0.25: 32 − 2 = 30 (material_from_gltf, given).
    Material g;
    g.base_color_factor = {0.8f, 0.4f, 0.2f, 1.0f};
    g.metallic = 0.0f;
    g.roughness = 0.5f;
    const BlinnPhongMaterial m = material_from_gltf(g);
    REQUIRE(m.p == Approx(30.0f));
    // Light straight above at r = 1 with I = 1, eye above: L = base·I_a + base + 0.04.
    const glm::vec3 L = blinn_phong({{0, 0, 0}, {0, 0, 1}}, {0, 0, 3}, m, {point_light({0, 0, 1}, 1.0f)},
                                    glm::vec3(0.1f));
    CHECK(near(L, glm::vec3(0.8f * 1.1f + 0.04f, 0.4f * 1.1f + 0.04f, 0.2f * 1.1f + 0.04f), 2e-6f));
    // A metal: no diffuse, k_s = base.
    g.metallic = 1.0f;
    const glm::vec3 M = blinn_phong({{0, 0, 0}, {0, 0, 1}}, {0, 0, 3}, material_from_gltf(g),
                                    {point_light({0, 0, 1}, 1.0f)}, glm::vec3(0.0f));
    CHECK(near(M, {0.8f, 0.4f, 0.2f}, 2e-6f));
}

TEST_CASE("lab6.hdr.to_display", "[lab06][task:T15][points:3][extreme]") {
    // Within [0, 1] clamp changes nothing; Reinhard maps x to x/(1 + x).
    CHECK(to_display({0.5f, 0.0f, 1.0f}, ToneMap::clamp) == glm::vec3(0.5f, 0.0f, 1.0f));
    CHECK(near(to_display({0.5f, 0.0f, 1.0f}, ToneMap::reinhard), {1.0f / 3.0f, 0.0f, 0.5f}));
    // HDR values above 1: clamp clips to 1; Reinhard 3 → 0.75, 99 → 0.99.
    CHECK(to_display({3.0f, 1.5f, 1e30f}, ToneMap::clamp) == glm::vec3(1.0f));
    CHECK(near(to_display({3.0f, 99.0f, 1e30f}, ToneMap::reinhard), {0.75f, 0.99f, 1.0f}));
    // Negative → 0; NaN → 0; +inf → 1; −inf → 0.
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    for (ToneMap t : {ToneMap::clamp, ToneMap::reinhard}) {
        INFO((t == ToneMap::clamp ? "ToneMap::clamp" : "ToneMap::reinhard"));
        CHECK(to_display({-0.5f, nan, inf}, t) == glm::vec3(0.0f, 0.0f, 1.0f));
        CHECK(to_display({-inf, -0.0f, 0.0f}, t) == glm::vec3(0.0f));
    }
    // The hand point of lab6.blinn_phong.sum_of_terms is HDR (1.35): displayed 1 or 1.35/2.35.
    const glm::vec3 L = blinn_phong(kPoint, kHandEye, hand_material(), {point_light({3, 0, 4}, 50.0f)}, glm::vec3(1.0f));
    CHECK(to_display(L, ToneMap::clamp) == glm::vec3(1.0f));
    CHECK(near(to_display(L, ToneMap::reinhard), glm::vec3(1.35f / 2.35f), 2e-6f));
}

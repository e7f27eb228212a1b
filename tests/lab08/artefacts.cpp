// The two artefacts of the bias (深度偏移): shadow acne (自遮挡) without it and
// peter-panning (the shadow detaches) with too much of it. Expected values:
// the geometry of a tilted plane sampled in texels, and the gap a bias opens
// at a contact, g* = bias·(far − near)·sin θ for an orthographic light.
#include "lab08_util.hpp"

using namespace lab8test;

namespace {
// Fraction of receiver points on the plane y = 0, |x|, |z| ≤ 1.5, that the light
// shadows (the plane is the only caster: every shadowed point is self-shadowed).
double self_shadowed(const ShadowMap& map, const glm::dvec3& to_light, ShadowBias bias) {
    int dark = 0, n = 0;
    for (int b = 0; b < 120; ++b)
        for (int a = 0; a < 120; ++a) {
            INFO("receiver point " << a << ", " << b << " of the 120x120 grid: x " << -1.5 + 3.0 * (a + 0.37) / 120
                                   << ", z " << -1.5 + 3.0 * (b + 0.61) / 120);
            const glm::dvec3 P(-1.5 + 3.0 * (a + 0.37) / 120, 0.0, -1.5 + 3.0 * (b + 0.61) / 120);
            const ShadowCoord s = shadow_coord(map.camera.clip, P);
            REQUIRE(s.inside);
            const float v = shadow_test(map, s, depth_bias(bias, glm::dot(glm::dvec3(0, 1, 0), to_light)));
            dark += v == 0.0f;
            ++n;
        }
    return static_cast<double>(dark) / n;
}
}  // namespace

TEST_CASE("lab8.acne.without_bias_and_gone_with_bias", "[lab08][task:T5][points:3]") {
    // A lit plane; the light 60° from its normal (tan θ = √3).
    const double theta = glm::radians(60.0);
    const glm::dvec3 d(std::sin(theta), -std::cos(theta), 0.0);  // the way the light travels
    const TestMesh g = ground(-2, 2, -2, 2, 0.0, 4);
    const Caster casters[] = {g.caster()};
    const LightCamera cam = directional_light_camera(d, {{-2, 0, -2}, {2, 1, 2}});
    ShadowPass pass(2);
    ShadowMap map;
    RunReport r;
    pass.render(casters, cam, 256, CullMode::back, map, r);
    // No bias: a receiver and the texel centre that stored the same plane differ in
    // depth by the slope times the offset, farther in about half the cases.
    const double none = self_shadowed(map, -d, {0.0f, 0.0f, 0.0f});
    CHECK(none > 0.3);
    // Enough bias: the largest offset in a texel is half a texel on each axis, and the
    // depth slope is tan θ per unit of light-view distance: depth difference
    // ≤ (½ + ½)·texel·tan θ/(far − near). A slope-scaled bias with s = texel/(far − near)
    // covers it at every angle; a constant one must be sized for this θ.
    const double texel = std::max(cam.r - cam.l, cam.t - cam.b) / 256.0, range = cam.far - cam.near;
    const float s = static_cast<float>(texel / range);
    CHECK(self_shadowed(map, -d, {1e-6f, s, 1.0f}) == 0.0);
    CHECK(self_shadowed(map, -d, {static_cast<float>(1.05 * s * std::tan(theta)), 0.0f, 1.0f}) == 0.0);
    // A constant bias sized for a light at 20° is too small at 60°: acne remains.
    CHECK(self_shadowed(map, -d, {static_cast<float>(s * std::tan(glm::radians(20.0))), 0.0f, 1.0f}) > 0.05);
}

TEST_CASE("lab8.peter_panning.contact_gap", "[lab08][task:T6][points:3]") {
    // A wall x = 0, y ∈ [0, 1], z ∈ [−1, 1], facing −x (toward the light), standing on
    // the ground. The light travels (sin θ, −cos θ, 0): the wall's shadow lies on
    // x ∈ [0, tan θ]. A receiver at x = g is occluded by the wall at height g/tan θ,
    // g/sin θ nearer the light: with an orthographic light it is shadowed when
    // g/(sin θ·(far − near)) > bias, so the shadow starts at g* = bias·(far − near)·sin θ.
    const double theta = glm::radians(45.0);
    const glm::dvec3 d(std::sin(theta), -std::cos(theta), 0.0);
    TestMesh wall;
    wall.p = {{0, 0, -1}, {0, 0, 1}, {0, 1, 1}, {0, 1, -1}};
    wall.idx = {0, 1, 2, 0, 2, 3};  // normal −x
    const TestMesh g = ground(-3, 3, -3, 3, 0.0, 6);
    const Caster casters[] = {wall.caster(), g.caster()};
    const LightCamera cam = directional_light_camera(d, {{-3, 0, -3}, {3, 1, 3}});
    ShadowPass pass(2);
    ShadowMap map;
    RunReport r;
    pass.render(casters, cam, 512, CullMode::back, map, r);
    const double range = cam.far - cam.near, texel = std::max(cam.r - cam.l, cam.t - cam.b) / 512.0;
    auto gap = [&](double bias) {  // first shadowed x along z = 0.1, from the wall
        for (double x = 0.0; x < 1.0; x += 0.002) {
            const ShadowCoord s = shadow_coord(cam.clip, {x, 0.0, 0.1});
            if (shadow_test(map, s, static_cast<float>(bias)) == 0.0f) return x;
        }
        return 1.0;  // no shadow at all
    };
    // A bias just above acne (see the acne test): the shadow touches the wall
    // (within the texels the map resolves).
    const double small = 1.05 * texel / range * std::tan(theta);
    CHECK(gap(small) < 3 * texel);
    // Too large a bias: the shadow starts g* from the wall.
    for (double want : {0.2, 0.4, 0.6}) {
        const double bias = want / (range * std::sin(theta));
        INFO("expected gap " << want);
        CHECK(std::abs(gap(bias) - want) < 3 * texel);
    }
    // The ground far from the wall on the lit side stays lit with every bias.
    CHECK(shadow_test(map, shadow_coord(cam.clip, {-1.0, 0.0, 0.1}), 0.0f) == 1.0f);
}

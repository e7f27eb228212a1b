// The renderer's bias (lab8::texel_slope_bias, used by rasterlab_render):
// on the benchmark scene under its point light, the constant bias alone
// leaves shadow acne along the sphere's terminator (where the light grazes);
// the slope-scaled term sized from the map's texel removes most of it
// without losing true shadow. The reference is the ray-cast visibility of
// the study (labs/08_shadows/study.hpp). Renderer glue, not a task: 0 points.
#include "support/catch.hpp"

#include <algorithm>
#include <vector>

#include "08_shadows/shadow_shader.hpp"
#include "lab08_util.hpp"
#include "study_util.hpp"

using namespace lab8study;

namespace {
struct Wrong {
    long long false_shadow = 0, false_light = 0, shaded = 0;
};
Wrong count_wrong(const st::EyePoints& e, const std::vector<float>& ref, const LightShadow& shadow,
                  const lab6::PunctualLight& light) {
    Wrong w;
    for (std::size_t i = 0; i < ref.size(); ++i) {
        if (!e.shaded[i]) continue;
        ++w.shaded;
        const float v = light_visibility(shadow, e.p[i], glm::dot(e.n[i], st::to_light(light, e.p[i])));
        if (v < 0.5f && ref[i] > 0.5f) ++w.false_shadow;
        if (v > 0.5f && ref[i] < 0.5f) ++w.false_light;
    }
    return w;
}
}  // namespace

TEST_CASE("lab8.render_bias.terminator_acne", "[lab08][task:T9][points:0][extreme]") {
    const st::StudyScene s = st::bench_scene(320, 180);
    const Bvh bvh(st::world_triangles(s));
    const st::EyePoints e = st::eye_points(s, bvh);
    const std::vector<float> ref = st::reference_visibility(s, bvh, e);
    st::Lab8ShadowMaps maps(2);
    maps.build(s, 2048);
    LightShadow& shadow = maps.shadow();
    REQUIRE(shadow.maps.size() == 6);

    const ShadowBias constant_only{0.005f, 0.0f, 0.05f};
    shadow.bias = constant_only;
    shadow.pcf = 1;
    const Wrong before = count_wrong(e, ref, shadow, s.light);
    shadow.bias = texel_slope_bias(constant_only, shadow.maps[0].camera, 2048);
    CHECK(shadow.bias.slope > 0.0f);
    CHECK(shadow.bias.constant == constant_only.constant);
    const Wrong after = count_wrong(e, ref, shadow, s.light);
    INFO("false shadow " << before.false_shadow << " -> " << after.false_shadow << ", false light "
                         << before.false_light << " -> " << after.false_light << " of " << after.shaded);
    REQUIRE(after.shaded > 20000);
    CHECK(before.false_shadow > 40);                          // the acne is there without the slope term
    CHECK(after.false_shadow * 4 < before.false_shadow);      // and mostly gone with it
    CHECK(after.false_light <= before.false_light + after.shaded / 2000);  // no shadow lost to it (0.05 %)
}

TEST_CASE("lab8.render_bias.texel_slope_values", "[lab08][task:T3][points:0]") {
    // Analysis (texel_slope_bias's comment): orthographic (r − l)/(2R(f − n));
    // perspective tan(fovy/2)·f/((f − n)·R); times the safety factor. The
    // cameras come from Lab8.T1 and T3b, so the values follow their frusta.
    const LightCamera ortho = directional_light_camera({0.0, -1.0, 0.0}, Box{{-2.0, 0.0, -1.0}, {2.0, 1.0, 1.0}});
    REQUIRE(ortho.kind == LightProjection::orthographic);
    const double side = std::max(ortho.r - ortho.l, ortho.t - ortho.b);
    CHECK(texel_slope_bias({}, ortho, 256, 1.0).slope == Approx(side / (2 * 256 * (ortho.far - ortho.near))));
    LightCamera persp = point_light_face_camera({0.0, 0.0, 0.0}, 0, 1.0, 20.0);
    REQUIRE(persp.kind == LightProjection::perspective);
    REQUIRE(persp.fovy == Approx(1.5707963267948966));
    CHECK(texel_slope_bias({}, persp, 1024).slope == Approx(2.0 * 20.0 / (19.0 * 1024)));
    persp.far = persp.near;  // degenerate: the slope stays what it was
    CHECK(texel_slope_bias(ShadowBias{0.005f, 0.25f, 0.05f}, persp, 1024).slope == 0.25f);
}

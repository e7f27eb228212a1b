// Pass 2B in the shaders: visibility multiplies each light's direct terms and
// never the ambient or emissive part. Expected values: Lab 6's blinn_phong
// with the shadowed light removed (the lesson's reference, independent of
// Lab 8), and the reference shadowed shader for the fast row path.
#include <cstring>

#include "04_antialiasing/sample_draw.hpp"
#include "05_visibility/renderer.hpp"
#include "rasterlab/engine/fast/blinn_phong_rows.hpp"
#include "rasterlab/engine/fast/shadowed_rows.hpp"
#include "lab08_util.hpp"
#include "support/row_by_row.hpp"

using namespace lab8test;
using rasterlab::engine::fast::ShadowedRows;

namespace {
ShadowMap map_of(const LightCamera& cam, int w, int h, float v0, float v1) {
    ShadowMap m;
    m.camera = cam;
    m.width = w;
    m.height = h;
    m.depth.assign(static_cast<std::size_t>(w) * h, v0);
    if (w > 1) m.depth[1] = v1;
    return m;
}
lab6::PunctualLight point(glm::vec3 p, float I) {
    lab6::PunctualLight l;
    l.type = Light::Type::point;
    l.position = p;
    l.intensity = I;
    return l;
}
}  // namespace

TEST_CASE("lab8.shading.visibility_scales_direct_terms_only", "[lab08][task:T7][points:3]") {
    lab6::BlinnPhongMaterial m;
    m.k_a = {0.1f, 0.2f, 0.3f};
    m.k_d = {0.6f, 0.5f, 0.4f};
    m.k_s = {0.3f, 0.3f, 0.3f};
    m.p = 16;
    m.emissive = {0.01f, 0.02f, 0.03f};
    const lab6::Color Ia(0.5f);
    const lab6::Surface s{{-0.2f, 0.0f, -0.1f}, {0.0f, 1.0f, 0.0f}};
    const glm::vec3 eye(1, 2, 3);
    lab6::PunctualLight sun;
    sun.type = Light::Type::directional;
    sun.direction = glm::normalize(glm::vec3(-1, -2, 0));
    sun.intensity = 2.0f;
    const std::vector<lab6::PunctualLight> lights{point({0, 3, 0}, 10.0f), sun};
    const LightCamera cam = spot_light_camera({0, 3, 0}, {0, -1, 0}, 0.5, 1.0, 10.0);
    const glm::vec3 L_all = lab6::blinn_phong(s, eye, m, lights, Ia);
    const glm::vec3 L0 = lab6::blinn_phong(s, eye, m, {}, Ia);
    const glm::vec3 L_sun = lab6::blinn_phong(s, eye, m, {sun}, Ia), L_pt = lab6::blinn_phong(s, eye, m, {lights[0]}, Ia);
    // Hand check of the unshadowed part: emissive + k_a·I_a.
    CHECK(L0.x == Approx(0.01f + 0.1f * 0.5f));
    CHECK(L0.z == Approx(0.03f + 0.3f * 0.5f));

    LightShadow lit{{map_of(cam, 1, 1, 1.0f, 1.0f)}, {}, {0.0f, 0.0f, 0.0f}, 1};
    LightShadow dark{{map_of(cam, 1, 1, 0.0f, 0.0f)}, {}, {0.0f, 0.0f, 0.0f}, 1};
    ShadowSet set;
    set.per_light = {&lit, nullptr};
    CHECK(lab8::shadowed_blinn_phong(s, eye, m, lights, Ia, set) == L_all);  // bit for bit when lit
    set.per_light = {&dark, nullptr};
    const glm::vec3 a = lab8::shadowed_blinn_phong(s, eye, m, lights, Ia, set);
    for (int c = 0; c < 3; ++c) {
        INFO("channel " << c);
        CHECK(a[c] == Approx(L_sun[c]).margin(1e-6));
    }  // the point light's terms removed
    set.per_light = {&dark, &dark};  // both lights shadowed: emissive + ambient are left
    const glm::vec3 b = lab8::shadowed_blinn_phong(s, eye, m, lights, Ia, set);
    for (int c = 0; c < 3; ++c) {
        INFO("channel " << c);
        CHECK(b[c] == Approx(L0[c]).margin(1e-6));
    }
    // PCF 3 on a 2×1 map whose texel 1 is lit: P (x = −0.2; the light's view x is −world x:
    // texel 1) sees
    // columns 0, 1, 1 (clamped) → 2/3 lit.
    LightShadow half{{map_of(cam, 2, 1, 0.0f, 1.0f)}, {}, {0.0f, 0.0f, 0.0f}, 3};
    set.per_light = {&half, nullptr};
    const glm::vec3 h = lab8::shadowed_blinn_phong(s, eye, m, lights, Ia, set);
    for (int c = 0; c < 3; ++c) {
        INFO("channel " << c);
        CHECK(h[c] == Approx(L_sun[c] + (2.0f / 3.0f) * (L_pt[c] - L0[c])).margin(1e-6));
    }
    // No light arrives: nothing to shadow.
    const std::vector<lab6::PunctualLight> off{point({0, 3, 0}, 0.0f)};
    set.per_light = {&dark};
    CHECK(lab8::shadowed_blinn_phong(s, eye, m, off, Ia, set) == lab6::blinn_phong(s, eye, m, off, Ia));
}

TEST_CASE("lab8.shading.fast_rows_match_reference", "[lab08][task:T7][points:2]") {
    const int W = 160, H = 120;
    const TestMesh g = ground(-4, 4, -4, 4, 0.0, 8), c = cuboid({-0.6, 0.0, -0.6}, {0.6, 1.2, 0.6});
    const glm::vec3 eye(0.5f, 3.0f, 5.0f);
    const glm::dmat4 clip = sz(glm::perspective(glm::radians(50.0), double(W) / H, 0.1, 50.0)) *
                            glm::lookAt(glm::dvec3(eye), glm::dvec3(0, 0.3, 0), glm::dvec3(0, 1, 0));
    lab6::Uniforms u;
    u.eye = eye;
    u.ambient = glm::vec3(1.0f);
    u.material.k_a = glm::vec3(0.05f);
    u.material.k_d = glm::vec3(0.7f);
    u.material.k_s = glm::vec3(0.4f);
    u.material.p = 64;
    u.lights = {point({2.5f, 4.0f, 1.0f}, 25.0f)};
    std::vector<lab6::LitDraw> lit, unlit;
    std::vector<lab3::DrawCall> draws;
    for (const TestMesh* mesh : {&c, &g}) {
        std::vector<glm::vec3> nrm(mesh->p.size(), glm::vec3(0, 1, 0));
        if (mesh == &c) nrm = lab6::vertex_normals(mesh->p, mesh->idx, lab6::NormalWeighting::area);
        lit.push_back(lab6::vertex_stage(mesh->p, nrm, mesh->idx, u));
        lab6::Uniforms u0 = u;
        u0.lights.clear();
        unlit.push_back(lab6::vertex_stage(mesh->p, nrm, mesh->idx, u0));
        draws.push_back({mesh->p, mesh->idx, clip, glm::vec4(1.0f)});
    }
    const Caster casters[] = {c.caster(), g.caster()};
    LightShadow shadow;
    shadow.pcf = 1;
    shadow.bias = {0.002f, 0.0f, 0.05f};
    ShadowPass pass(2);
    RunReport r;
    render_light_shadow(pass, casters, light_cameras(u.lights[0], {{-4, 0, -4}, {4, 1.2, 4}}), glm::dvec3(u.lights[0].position),
                        512, CullMode::back, shadow, r);
    REQUIRE(shadow.maps.size() == 6);
    // The fast path takes one map: the face looking down (−Y) holds the whole scene here.
    // Single tap, then PCF 3. Partial visibilities are mixed from DISPLAYED values: equal to
    // the reference where the lit value does not clip at 1, darker where it does (this
    // scene's lit ground clips): so for PCF only "brighter than the reference" is an error.
    for (int k : {1, 3}) {
        INFO("PCF " << k);
        LightShadow one = shadow;
        one.maps = {shadow.maps[neg_y]};
        one.pcf = k;
        const engine::fast::BlinnPhongRows<> fl(lit), fu(unlit);
        const ShadowedRows<engine::fast::BlinnPhongRows<>> fast(fl, fu, lit, one);
        ShadowSet set;
        set.per_light = {&one};
        const ShadowedBlinnPhongShader<> ref{&lit, &set, lab6::ToneMap::clamp};
        lab4::SampleOptions so;
        Framebuffer fa(W, H), fb(W, H);
        fa.clear(glm::vec4(0, 0, 0, 1));
        fb.clear(glm::vec4(0, 0, 0, 1));
        lab5::DepthRenderer<ShadowedRows<engine::fast::BlinnPhongRows<>>> ra(2);
        lab5::DepthRenderer<ShadowedBlinnPhongShader<>> rb(2);
        RunReport ta, tb;
        ra.render(draws, so, fa, ta, fast);
        rb.render(draws, so, fb, tb, ref);
        {  // the packed rows (shade_rows) give the same bits as one row at a time
            using Rows = rasterlab::testing::RowByRow<ShadowedRows<engine::fast::BlinnPhongRows<>>>;
            Framebuffer fc(W, H);
            fc.clear(glm::vec4(0, 0, 0, 1));
            lab5::DepthRenderer<Rows> rc(2);
            RunReport tc;
            rc.render(draws, so, fc, tc, Rows{&fast});
            CHECK(std::memcmp(fa.color().data(), fc.color().data(), fa.color().size() * sizeof(float)) == 0);
        }
        long differ = 0, brighter = 0, shadowed = 0, covered = 0;
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const float* p = fa.color().pixel(x, y);
                const float* q = fb.color().pixel(x, y);
                float e = 0;
                for (int c2 = 0; c2 < 3; ++c2) e = std::max(e, std::abs(p[c2] - q[c2]));
                differ += e > 1e-3f;
                brighter += p[0] > q[0] + 1e-3f || p[1] > q[1] + 1e-3f || p[2] > q[2] + 1e-3f;
                covered += q[0] > 0.0f;
                shadowed += q[0] > 0.0f && q[0] < 0.051f;  // ambient only: 0.05
            }
        INFO("pcf " << k << ": differ " << differ << " brighter " << brighter << " shadowed " << shadowed << " covered "
                    << covered);
        CHECK(shadowed > covered / 50);                        // the scene has a real shadow
        CHECK((k == 1 ? differ : brighter) <= (W * H) / 500);  // 0.2 % of the pixels (sc in float vs double at edges)
        CHECK(differ <= (W * H) / 100);
    }
}

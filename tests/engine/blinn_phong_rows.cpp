// The fast Blinn-Phong row shader (labs/06_shading/blinn_phong_rows.hpp, renderer
// glue for ./lab bench, not a student task: 0 points) against the lesson's
// reference, fragment_shader + to_display (Lab6.T14, T15), per fragment and
// through Lab 4's renderer (one sample, and 4× MSAA shaded per pixel and per
// sample). Stated tolerance: 2e-5 per channel of the displayed value.
#include "support/catch.hpp"

#include <random>

#include "rasterlab/engine/fast/blinn_phong_rows.hpp"
#include "../lab06/lab06_util.hpp"
#include "rasterlab/procedural.hpp"

using namespace lab6test;
using namespace rasterlab::engine::fast;

namespace {
constexpr float kTol = 2e-5f;

lab3::ScreenVertex sv(double x, double y, double inv_w) {
    lab3::ScreenVertex v;
    v.x = x;
    v.y = y;
    v.z = 0.5;
    v.inv_w = inv_w;
    return v;
}

// The reference colour of fragment f: Lab 4's perspective weights, fragment_shader, to_display.
glm::vec3 reference(const LitDraw& d, const lab4::FragmentIn& f, ToneMap tone) {
    FragmentIn in;
    const std::size_t t = 3 * static_cast<std::size_t>(f.primitive);
    for (int k = 0; k < 3; ++k) in.v[k] = &d.vertices[d.indices[t + static_cast<std::size_t>(k)]];
    in.bary = glm::vec3(lab4::interpolation_weights(*f.vertices, f.position));
    const lab4::TriangleVertices& tv = *f.vertices;
    in.front_facing = (tv.v[1].x - tv.v[0].x) * (tv.v[2].y - tv.v[0].y) -
                          (tv.v[1].y - tv.v[0].y) * (tv.v[2].x - tv.v[0].x) >=
                      0.0;
    return to_display(fragment_shader(in, d.uniforms), tone);
}
}  // namespace

TEST_CASE("engine.fast.blinn_phong.blinn_phong_matches_reference", "[engine]") {
    std::mt19937 rng(606);
    std::uniform_real_distribution<float> U(-1.0f, 1.0f), P(0.0f, 1.0f);
    const std::uint32_t idx[3] = {0, 1, 2};
    double worst = 0;
    int cases = 0;
    for (int trial = 0; trial < 300; ++trial) {
        Uniforms u;
        u.frequency = ShadingFrequency::phong;
        u.eye = {U(rng) * 3, 2 + U(rng), 4 + U(rng)};
        u.ambient = glm::vec3(P(rng));
        u.material.k_a = glm::vec3(0.1f * P(rng));
        u.material.k_d = {P(rng), P(rng), P(rng)};
        u.material.k_s = {P(rng), P(rng), P(rng)};
        u.material.emissive = glm::vec3(trial % 7 == 0 ? 0.05f : 0.0f);
        const float ps[] = {64.0f, 1.0f, 0.0f, 17.0f, 7.5f, 200.0f};
        u.material.p = ps[trial % 6];
        u.double_sided = trial % 3 == 0;
        PunctualLight a = point_light({3.0f + U(rng), 5.0f, 2.0f + U(rng)}, 30.0f * P(rng), {1.0f, P(rng), 1.0f});
        if (trial % 4 == 1) a.range = 3.0f + 5.0f * P(rng);
        u.lights = {a};
        if (trial % 5 == 2) u.lights.push_back(directional_light(unit(U(rng), -1.0f, U(rng)), 2.0f * P(rng)));
        // A triangle of world positions/normals on screen, with perspective.
        std::vector<glm::vec3> pos(3), nrm(3);
        for (int k = 0; k < 3; ++k) {
            pos[k] = {U(rng), 1.0f + U(rng), U(rng)};
            nrm[k] = glm::normalize(glm::vec3(U(rng), 1.5f, U(rng)));
        }
        const bool ccw = trial % 4 != 3;  // some back faces (drawn without culling), single- and double-sided
        if (!ccw) std::swap(pos[1], pos[2]), std::swap(nrm[1], nrm[2]);
        LitDraw d;
        d.indices = std::span<const std::uint32_t>(idx, 3);
        d.uniforms = u;
        for (int k = 0; k < 3; ++k) d.vertices.push_back(VertexOut{glm::vec4(0.0f), pos[k], nrm[k], glm::vec3(0.0f)});
        const std::vector<LitDraw> draws{d};
        const ToneMap tone = trial % 2 ? ToneMap::clamp : ToneMap::reinhard;
        const BlinnPhongRows<> fast(draws, tone);
        lab4::TriangleVertices tv;
        const lab3::ScreenVertex s0 = sv(3.0, 2.0, 0.9), s1 = sv(60.0, 9.0, 0.2), s2 = sv(20.0, 50.0, 0.5);
        tv.v = {s0, ccw ? s1 : s2, ccw ? s2 : s1};
        lab3::DrawCall call;
        for (int i = 0; i < 12; ++i) {
            // A point strictly inside the triangle.
            const double w0 = 0.05 + P(rng), w1 = 0.05 + P(rng), w2 = 0.05 + P(rng), sw = w0 + w1 + w2;
            const glm::dvec2 q = (w0 * glm::dvec2(tv.v[0].x, tv.v[0].y) + w1 * glm::dvec2(tv.v[1].x, tv.v[1].y) +
                                  w2 * glm::dvec2(tv.v[2].x, tv.v[2].y)) /
                                 sw;
            lab4::FragmentIn f;
            f.x = static_cast<int>(q.x);
            f.y = static_cast<int>(q.y);
            f.position = q;
            f.vertices = &tv;
            f.call = &call;
            const glm::vec3 want = reference(draws[0], f, tone);
            const glm::vec4 got = fast.shade(f);
            for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(got[c] - want[c])));
            CHECK(got.a == 1.0f);
            ++cases;
        }
    }
    INFO("fragments " << cases << ", worst |fast − reference| " << worst);
    CHECK(worst <= kTol);
}

namespace {
template <class Shader>
ImageF render_sphere(const Shader& shader, const lab4::SampleOptions& o, int threads) {
    const Mesh m = make_uv_sphere(48, 24, 1.0f, {0.0f, 1.0f, 0.0f});
    const Primitive& p = m.primitives[0];
    lab3::DrawCall call;
    call.positions = p.positions;
    call.indices = p.indices;
    call.mvp = glm::dmat4(glm::perspective(0.7853981634, 1.0, 0.1, 100.0) *
                          glm::lookAt(glm::dvec3(0, 1.5, 4), glm::dvec3(0, 0.5, 0), glm::dvec3(0, 1, 0)));
    const std::vector<lab3::DrawCall> calls{call};
    lab4::SampleRenderer<lab4::NoDepth, Shader> r(threads);
    Framebuffer fb(72, 64);
    fb.clear({0.2f, 0.3f, 0.4f, 1.0f});
    RunReport report;
    r.render(calls, o, fb, report, shader);
    return fb.color();
}
}  // namespace

TEST_CASE("engine.fast.blinn_phong.renderer_matches_reference_shader", "[engine]") {
    const Mesh m = make_uv_sphere(48, 24, 1.0f, {0.0f, 1.0f, 0.0f});
    const Primitive& p = m.primitives[0];
    Uniforms u;
    u.frequency = ShadingFrequency::phong;
    u.eye = {0.0f, 1.5f, 4.0f};
    u.ambient = glm::vec3(1.0f);
    u.lights = {point_light({3.0f, 5.0f, 2.0f}, 30.0f)};
    u.material.k_a = glm::vec3(0.05f);
    u.material.k_d = glm::vec3(0.7f);
    u.material.k_s = glm::vec3(0.4f);
    u.material.p = 64.0f;
    const std::vector<LitDraw> lit{vertex_stage(p.positions, p.normals, p.indices, u)};
    BlinnPhongShader<ShadingFrequency::phong> ref;
    ref.draws = &lit;
    const BlinnPhongRows<> fast(lit);
    lab4::SampleOptions one;
    lab4::SampleOptions msaa_pixel;
    msaa_pixel.pattern = lab4::msaa4_pattern();
    msaa_pixel.rate = lab4::ShadingRate::per_pixel;
    lab4::SampleOptions msaa_sample = msaa_pixel;
    msaa_sample.rate = lab4::ShadingRate::per_sample;
    for (const lab4::SampleOptions* o : {&one, &msaa_pixel, &msaa_sample}) {
        const ImageF a = render_sphere(ref, *o, 1), b = render_sphere(fast, *o, 2);
        REQUIRE(a.size() == b.size());
        double worst = 0;
        long lit_px = 0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            worst = std::max(worst, double(std::abs(a.storage()[i] - b.storage()[i])));
            lit_px += a.storage()[i] != 0.2f;
        }
        INFO("samples " << o->pattern.count << ", worst " << worst);
        CHECK(lit_px > 1000);  // the sphere is there
        CHECK(worst <= kTol);
    }
    // The fast shader's frame is the same at any thread count.
    CHECK(render_sphere(fast, one, 1).storage() == render_sphere(fast, one, 3).storage());
}

TEST_CASE("engine.fast.blinn_phong.unsupported_draws_are_refused", "[engine]") {
    Uniforms u;
    u.frequency = ShadingFrequency::phong;
    PunctualLight s = point_light({0.0f, 2.0f, 0.0f}, 10.0f);
    s.type = Light::Type::spot;
    u.lights = {s};
    const std::vector<glm::vec3> pos{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, nrm(3, glm::vec3(0, 0, 1));
    const std::vector<std::uint32_t> idx{0, 1, 2};
    std::vector<LitDraw> lit{vertex_stage(pos, nrm, idx, u)};
    CHECK_FALSE(BlinnPhongRows<>::supports(lit));
    CHECK_THROWS_AS(BlinnPhongRows<>(lit), InputError);
    lit[0].uniforms.lights = {point_light({0.0f, 2.0f, 0.0f}, 10.0f)};
    lit[0].uniforms.frequency = ShadingFrequency::gouraud;
    CHECK_FALSE(BlinnPhongRows<>::supports(lit));
    lit[0].uniforms.frequency = ShadingFrequency::phong;
    CHECK(BlinnPhongRows<>::supports(lit));
}

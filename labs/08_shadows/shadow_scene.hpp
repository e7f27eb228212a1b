#pragma once
// Lab 8's small test scene for the demo and the figures (given; not a task):
// a ground square, a box and a thin card standing on it, one light, seen by
// an eye camera; rendered in two passes (pass 1: ShadowPass per light camera;
// pass 2: Lab 5's z-buffer renderer with ShadowedBlinnPhongShader).
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "05_visibility/renderer.hpp"
#include "08_shadows/depth_pass.hpp"
#include "08_shadows/shadow_shader.hpp"
#include "rasterlab/report.hpp"

namespace rasterlab::lab8::demo {

struct Mesh8 {
    std::vector<glm::vec3> p, n;
    std::vector<std::uint32_t> idx;
};

// Quad a-b-c-d (counter-clockwise seen from the side `normal` points to), split in k×k cells.
inline void add_quad(Mesh8& m, glm::vec3 a, glm::vec3 b, glm::vec3 d, int k) {
    const glm::vec3 normal = glm::normalize(glm::cross(b - a, d - a));
    const auto base = static_cast<std::uint32_t>(m.p.size());
    for (int j = 0; j <= k; ++j)
        for (int i = 0; i <= k; ++i) {
            m.p.push_back(a + (b - a) * (float(i) / k) + (d - a) * (float(j) / k));
            m.n.push_back(normal);
        }
    for (int j = 0; j < k; ++j)
        for (int i = 0; i < k; ++i) {
            const std::uint32_t q = base + static_cast<std::uint32_t>(j * (k + 1) + i);
            const std::uint32_t r = q + 1, s = q + static_cast<std::uint32_t>(k + 1), t = s + 1;
            m.idx.insert(m.idx.end(), {q, r, t, q, t, s});
        }
}
// An axis-aligned box, flat normals per face.
inline void add_box(Mesh8& m, glm::vec3 lo, glm::vec3 hi) {
    auto P = [&](int x, int y, int z) { return glm::vec3(x ? hi.x : lo.x, y ? hi.y : lo.y, z ? hi.z : lo.z); };
    add_quad(m, P(0, 0, 1), P(1, 0, 1), P(0, 1, 1), 1);  // +z
    add_quad(m, P(1, 0, 0), P(0, 0, 0), P(1, 1, 0), 1);  // −z
    add_quad(m, P(1, 0, 1), P(1, 0, 0), P(1, 1, 1), 1);  // +x
    add_quad(m, P(0, 0, 0), P(0, 0, 1), P(0, 1, 0), 1);  // −x
    add_quad(m, P(0, 1, 1), P(1, 1, 1), P(0, 1, 0), 1);  // +y
    add_quad(m, P(0, 0, 0), P(1, 0, 0), P(0, 0, 1), 1);  // −y
}

struct Scene8 {
    std::vector<Mesh8> meshes;
    Box box;  // receivers ∪ casters
    glm::vec3 eye{0.0f};
    glm::dmat4 clip{1.0};
    int width = 0, height = 0;
    lab6::PunctualLight light;
};

// The ground [−4, 4]², a box 1.2 wide and 1.2 high, a card 1 high facing −x at
// x = 1.5; the light: directional from the upper left, or a spot / point above.
inline Scene8 make_scene(Light::Type type, int width = 320, int height = 240) {
    Scene8 s;
    s.width = width;
    s.height = height;
    Mesh8 ground, box, card;
    add_quad(ground, {-4, 0, 4}, {4, 0, 4}, {-4, 0, -4}, 8);
    add_box(box, {-1.4f, 0.0f, -0.6f}, {-0.2f, 1.2f, 0.6f});
    add_quad(card, {1.0f, 0.0f, -0.8f}, {1.0f, 0.0f, 0.8f}, {1.0f, 1.0f, -0.8f}, 1);  // faces −x
    s.meshes = {box, card, ground};
    s.box = {{-4, 0, -4}, {4, 1.2, 4}};
    s.eye = {1.0f, 3.2f, 6.0f};
    s.clip = glm::dmat4(1.0);
    glm::dmat4 proj = glm::perspective(glm::radians(45.0), double(width) / height, 0.1, 50.0);
    for (int c = 0; c < 4; ++c) proj[c][2] = -proj[c][2];  // Lab 2's convention (S_z · GLM)
    s.clip = proj * glm::lookAt(glm::dvec3(s.eye), glm::dvec3(0.3, 0.3, 0), glm::dvec3(0, 1, 0));
    s.light.type = type;
    if (type == Light::Type::directional) {
        s.light.direction = glm::normalize(glm::vec3(1.0f, -1.0f, -0.35f));
        s.light.intensity = 1.0f;
    } else {
        s.light.position = {-2.5f, 4.0f, 1.0f};
        s.light.direction = glm::normalize(glm::vec3(0.3f, 0.0f, 0.0f) - s.light.position);
        s.light.intensity = 25.0f;
        s.light.outer_cone = 0.9f;
        s.light.inner_cone = 0.8f;
    }
    return s;
}

struct RenderResult {
    ImageF image;
    RunReport report;
};

// Both passes. size: the map's side; pcf: 1, 3, 5, 7.
inline RenderResult render(const Scene8& s, int size, ShadowBias bias, int pcf, int threads = 0) {
    lab6::Uniforms u;
    u.frequency = lab6::ShadingFrequency::phong;
    u.eye = s.eye;
    u.ambient = glm::vec3(1.0f);
    u.material.k_a = glm::vec3(0.06f);
    u.material.k_d = glm::vec3(0.75f, 0.7f, 0.6f);
    u.material.k_s = glm::vec3(0.25f);
    u.material.p = 32.0f;
    u.lights = {s.light};
    std::vector<lab6::LitDraw> lit;
    std::vector<lab3::DrawCall> draws;
    std::vector<Caster> casters;
    for (const Mesh8& m : s.meshes) {
        lit.push_back(lab6::vertex_stage(m.p, m.n, m.idx, u));
        draws.push_back({m.p, m.idx, s.clip, glm::vec4(1.0f)});
        casters.push_back({m.p, m.idx, glm::dmat4(1.0)});
    }
    RenderResult out;
    ShadowPass pass(threads);
    LightShadow shadow;
    shadow.bias = bias;
    shadow.pcf = pcf;
    render_light_shadow(pass, casters, light_cameras(s.light, s.box), glm::dvec3(s.light.position), size, CullMode::back,
                        shadow, out.report);
    ShadowSet set;
    set.per_light = {&shadow};
    const ShadowedBlinnPhongShader<> shader{&lit, &set, lab6::ToneMap::clamp};
    lab5::DepthRenderer<ShadowedBlinnPhongShader<>> r(threads);
    Framebuffer fb(s.width, s.height);
    fb.clear(glm::vec4(0.55f, 0.65f, 0.8f, 1.0f));
    lab4::SampleOptions so;
    r.render(draws, so, fb, out.report, shader);
    out.image = fb.color();
    return out;
}

}  // namespace rasterlab::lab8::demo

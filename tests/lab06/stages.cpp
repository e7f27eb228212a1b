// Lab6.T13–T14 — the pipeline's stages: Vertex Processing (MVP, Gouraud) and
// Fragment Processing (flat, Gouraud, Phong), as 「渲染管线」 draws them.
#include "lab06_util.hpp"

#include <glm/gtc/matrix_transform.hpp>

using namespace lab6test;

namespace {
Uniforms lit(ShadingFrequency f) {
    Uniforms u;
    u.frequency = f;
    u.eye = {0, 0, 10};
    u.ambient = glm::vec3(0.1f);
    u.lights = {point_light({0, 0, 5}, 25.0f)};
    u.material.k_a = glm::vec3(1.0f);
    u.material.k_d = glm::vec3(0.5f);
    u.material.k_s = glm::vec3(0.5f);
    u.material.p = 64.0f;
    return u;
}
}  // namespace

TEST_CASE("lab6.vertex_shader.mvp_and_normal_matrix", "[lab06][task:T13][points:3]") {
    Uniforms u = lit(ShadingFrequency::phong);
    // Model: scale x by 2, then translate by (1, 0, 0). A plane x + y = 1 has
    // normal (1, 1, 0)/√2; scaled, it becomes x/2 + y = 1 with normal ∝ (1/2, 1, 0).
    u.model = glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)) * glm::scale(glm::mat4(1.0f), glm::vec3(2, 1, 1));
    u.normal = normal_matrix(u.model);
    const glm::mat4 proj = glm::perspective(0.8f, 1.5f, 0.1f, 100.0f);
    u.mvp = proj * u.model;
    const VertexOut o = vertex_shader({{0.25f, 0.75f, -3.0f}, unit(1, 1, 0)}, u);
    CHECK(near(o.world, {1.5f, 0.75f, -3.0f}));
    const glm::vec4 want = proj * glm::vec4(1.5f, 0.75f, -3.0f, 1.0f);
    CHECK(glm::length(o.clip - want) < 1e-5f);
    CHECK(near(o.normal, unit(0.5f, 1.0f, 0.0f), 1e-6f));
    // Perpendicular to the transformed surface: the world tangent (2, −1, 0)·… of
    // the plane (the image of the local tangent (1, −1, 0)).
    CHECK(std::abs(glm::dot(o.normal, glm::vec3(u.model * glm::vec4(1, -1, 0, 0)))) < 1e-6f);
    // Not Gouraud: no colour computed in the vertex stage.
    CHECK(o.color == glm::vec3(0.0f));
}

TEST_CASE("lab6.vertex_shader.gouraud_colour", "[lab06][task:T13][points:2]") {
    const Uniforms u = lit(ShadingFrequency::gouraud);
    // The vertex (0, 0, 0) with normal +z: light at r = 5 (E = 1), eye above:
    // 0.1 + 0.5 + 0.5 = 1.1.
    const VertexOut o = vertex_shader({{0, 0, 0}, {0, 0, 1}}, u);
    CHECK(near(o.color, glm::vec3(1.1f), 2e-6f));
    CHECK(near(o.normal, {0, 0, 1}));
}

TEST_CASE("lab6.fragment_shader.three_frequencies", "[lab06][task:T14][points:3]") {
    // One triangle in the plane z = 0 whose vertex normals lean outward.
    const VertexIn in[3] = {{{-1, -1, 0}, unit(-1, -1, 2)}, {{1, -1, 0}, unit(1, -1, 2)}, {{0, 1, 0}, unit(0, 1, 2)}};
    for (ShadingFrequency f : {ShadingFrequency::flat, ShadingFrequency::gouraud, ShadingFrequency::phong}) {
        const Uniforms u = lit(f);
        const VertexOut v[3] = {vertex_shader(in[0], u), vertex_shader(in[1], u), vertex_shader(in[2], u)};
        FragmentIn fr;
        fr.v[0] = &v[0];
        fr.v[1] = &v[1];
        fr.v[2] = &v[2];
        const glm::vec3 bs[] = {{1, 0, 0}, {0.2f, 0.3f, 0.5f}, {1.0f / 3, 1.0f / 3, 1.0f / 3}};
        for (const glm::vec3& b : bs) {
            fr.bary = b;
            const glm::vec3 c = fragment_shader(fr, u);
            const glm::vec3 P = b.x * v[0].world + b.y * v[1].world + b.z * v[2].world;
            glm::vec3 want;
            if (f == ShadingFrequency::flat)  // face normal +z, at the centroid (0, −1/3, 0)
                want = blinn_phong({{0, -1.0f / 3, 0}, {0, 0, 1}}, u.eye, u.material, u.lights, u.ambient);
            else if (f == ShadingFrequency::gouraud)
                want = b.x * v[0].color + b.y * v[1].color + b.z * v[2].color;
            else
                want = blinn_phong({P, glm::normalize(b.x * in[0].normal + b.y * in[1].normal + b.z * in[2].normal)},
                                   u.eye, u.material, u.lights, u.ambient);
            CAPTURE(int(f), b.x, b.y, b.z, glm::length(c - want));
            // p = 64 multiplies a float rounding of the normal (~1e-7) by up to 64·E.
            CHECK(near(c, want, 3e-5f));
        }
    }
}

TEST_CASE("lab6.fragment_shader.phong_keeps_the_highlight_gouraud_loses", "[lab06][task:T14][points:3]") {
    // 「Shading Frequencies」: Gouraud "对高光的插值不好": a highlight inside a
    // triangle whose vertices are not lit by it vanishes. A large flat triangle,
    // normals +z everywhere, the light and the eye right above its centroid:
    // the highlight (n·h = 1) sits at the centroid, far from every vertex.
    const VertexIn in[3] = {{{-10, -10, 0}, {0, 0, 1}}, {{10, -10, 0}, {0, 0, 1}}, {{0, 10, 0}, {0, 0, 1}}};
    Uniforms u = lit(ShadingFrequency::gouraud);
    const glm::vec3 centroid(0, -10.0f / 3, 0);
    u.eye = centroid + glm::vec3(0, 0, 5);
    u.lights = {point_light(centroid + glm::vec3(0, 0, 5), 25.0f)};
    auto at_centroid = [&](ShadingFrequency f) {
        u.frequency = f;
        const VertexOut v[3] = {vertex_shader(in[0], u), vertex_shader(in[1], u), vertex_shader(in[2], u)};
        FragmentIn fr;
        fr.v[0] = &v[0];
        fr.v[1] = &v[1];
        fr.v[2] = &v[2];
        fr.bary = glm::vec3(1.0f / 3);
        return fragment_shader(fr, u);
    };
    const glm::vec3 g = at_centroid(ShadingFrequency::gouraud), p = at_centroid(ShadingFrequency::phong);
    // Phong: E = 1, n·l = n·h = 1: 0.1 + 0.5 + 0.5 = 1.1.
    CHECK(near(p, glm::vec3(1.1f), 2e-6f));
    // Gouraud: the vertices are ~11 units away, the specular there is ~0: the
    // interpolated colour has no highlight (less than 0.1 + 0.5·E_vertex + tiny).
    CHECK(g.x < 0.2f);
}

// The lab's stages in Lab 4's sample renderer (labs/06_shading/shade_draw.hpp):
// a Phong-shaded UV sphere against a ray cast of the exact sphere shaded by the
// benchmark's formula written out here in double; the same bits at any thread count.
#include "lab06_util.hpp"

#include "02_viewing/viewing.hpp"
#include "06_shading/shade_draw.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace lab6test;

namespace {
const glm::vec3 kEye(0.0f, 0.4f, 3.2f);

glm::dmat4 view_proj(int w, int h) {
    return glm::dmat4(lab2::m_clip(0.7853981634f, float(w) / float(h), -0.1f, -100.0f)) *
           glm::dmat4(lab2::view_matrix(kEye, -kEye, glm::vec3(0, 1, 0)));
}

template <ShadingFrequency F>
ImageF render(const Mesh& mesh, int w, int h, int threads, const glm::dmat4* mvp = nullptr, glm::vec3 eye = kEye) {
    const Primitive& p = mesh.primitives[0];
    Uniforms u = sphere_uniforms(F);
    u.eye = eye;
    u.lights[0].position = {3.0f, 5.0f, 2.0f};
    std::vector<LitDraw> lit{vertex_stage(p.positions, p.normals, p.indices, u)};
    lab3::DrawCall call;
    call.positions = p.positions;
    call.indices = p.indices;
    call.mvp = mvp ? *mvp : view_proj(w, h);
    const std::vector<lab3::DrawCall> calls{call};
    lab4::SampleRenderer<lab4::NoDepth, BlinnPhongShader<F>> r(threads);
    lab4::SampleOptions o;
    o.cull = CullMode::back;
    Framebuffer fb(w, h);
    fb.clear({0, 0, 0, 0});
    BlinnPhongShader<F> shader;
    shader.draws = &lit;
    RunReport report;
    r.render(calls, o, fb, report, shader);
    return fb.color();
}
}  // namespace

TEST_CASE("lab6.render.phong_sphere_vs_ray_cast", "[lab06][task:T14][points:2]") {
    const int w = 160, h = 160;
    const ImageF img = render<ShadingFrequency::phong>(make_uv_sphere(128, 64, 1.0f), w, h, 2);
    // Reference per pixel centre: the ray meets the unit sphere at P, normal P;
    // colour = clamp(0.05 + E·(0.7·max(N·L, 0) + 0.4·max(N·H, 0)^64), 0, 1), E = 30/|Lp − P|².
    const glm::dmat4 inv = glm::inverse(view_proj(w, h));
    const glm::dvec3 e(kEye), Lp(3, 5, 2);
    long interior = 0, off = 0, silhouette = 0;
    double worst = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec4 q = inv * glm::dvec4(2.0 * (x + 0.5) / w - 1.0, 2.0 * (y + 0.5) / h - 1.0, -0.5, 1.0);
            const glm::dvec3 d = glm::normalize(glm::dvec3(q) / q.w - e);
            const double b = glm::dot(e, d), disc = b * b - (glm::dot(e, e) - 1.0);
            const bool hit = disc >= 0, covered = img.at(x, y, 3) > 0.0f;
            if (hit != covered) {
                ++silhouette;  // the tessellated outline differs from the circle by < 1 px
                continue;
            }
            if (!hit) continue;
            const glm::dvec3 P = e + (-b - std::sqrt(disc)) * d, N = glm::normalize(P);
            const glm::dvec3 L = glm::normalize(Lp - P), V = glm::normalize(e - P), H = glm::normalize(L + V);
            const double E = 30.0 / glm::dot(Lp - P, Lp - P);
            const double c = std::clamp(
                0.05 + E * (0.7 * std::max(glm::dot(N, L), 0.0) + 0.4 * std::pow(std::max(glm::dot(N, H), 0.0), 64)), 0.0,
                1.0);
            ++interior;
            const double err = std::abs(img.at(x, y, 0) - c);
            worst = std::max(worst, err);
            off += err > 4.0 / 255;
        }
    CAPTURE(interior, off, silhouette, worst);
    REQUIRE(interior > 8000);
    CHECK(silhouette < 2 * 2 * M_PI * 60);  // fewer than two outline rings of pixels
    // 128×64 interpolated normals are within ~0.1° of the sphere's: every pixel
    // within 4/255 of the exact sphere except at most 0.5 %.
    CHECK(off <= interior / 200);
}

TEST_CASE("lab6.render.threads_bit_identical", "[lab06][task:T14][points:2]") {
    const Mesh mesh = make_uv_sphere(24, 12, 1.0f);
    const ImageF g1 = render<ShadingFrequency::gouraud>(mesh, 130, 90, 1);
    CHECK(g1 == render<ShadingFrequency::gouraud>(mesh, 130, 90, 2));
    CHECK(g1 == render<ShadingFrequency::gouraud>(mesh, 130, 90, 5));
    const ImageF p1 = render<ShadingFrequency::phong>(mesh, 130, 90, 1);
    CHECK(p1 == render<ShadingFrequency::phong>(mesh, 130, 90, 3));
    const ImageF f1 = render<ShadingFrequency::flat>(mesh, 130, 90, 1);
    CHECK(f1 == render<ShadingFrequency::flat>(mesh, 130, 90, 4));
    // The three frequencies do differ.
    CHECK(!(g1 == p1));
    CHECK(!(f1 == p1));
    // An unlit draw (KHR_materials_unlit) is written in its colour, unshaded.
    const Primitive& p = mesh.primitives[0];
    std::vector<LitDraw> lit{unlit_draw({0.25f, 0.5f, 0.75f, 1.0f})};
    lab3::DrawCall call;
    call.positions = p.positions;
    call.indices = p.indices;
    call.mvp = view_proj(130, 90);
    const std::vector<lab3::DrawCall> calls{call};
    lab4::SampleRenderer<lab4::NoDepth, BlinnPhongShader<ShadingFrequency::phong>> r(2);
    Framebuffer fb(130, 90);
    fb.clear({0, 0, 0, 0});
    BlinnPhongShader<ShadingFrequency::phong> shader;
    shader.draws = &lit;
    RunReport report;
    r.render(calls, lab4::SampleOptions{}, fb, report, shader);
    long n = 0, wrong = 0;
    for (int y = 0; y < 90; ++y)
        for (int x = 0; x < 130; ++x)
            if (fb.color().at(x, y, 3) > 0.0f) {
                ++n;
                wrong += fb.color().at(x, y, 0) != 0.25f || fb.color().at(x, y, 1) != 0.5f || fb.color().at(x, y, 2) != 0.75f;
            }
    CHECK(n > 1000);
    CHECK(wrong == 0);
    CHECK(n == report.count(counters::fragments));
}

TEST_CASE("lab6.render.plane_perspective_correct", "[lab06][task:T14][points:2]") {
    // The benchmark's ground as ONE quad (two triangles over [−10, 10]², y = 0)
    // seen from the benchmark's camera: each triangle spans a large depth range,
    // so world positions interpolated with screen-space weights would land far
    // from the true point. Perspective-correct weights put the highlight and the
    // falloff where a ray cast of the plane puts them.
    const int w = 192, h = 108;
    const glm::vec3 eye(0.0f, 1.5f, 4.0f);
    const glm::dmat4 vp = glm::dmat4(lab2::m_clip(0.7853981634f, float(w) / float(h), -0.1f, -100.0f)) *
                          glm::dmat4(lab2::view_matrix(eye, glm::vec3(0, 0.5f, 0) - eye, glm::vec3(0, 1, 0)));
    const ImageF img = render<ShadingFrequency::phong>(make_plane(10.0f, 1), w, h, 2, &vp, eye);
    const glm::dmat4 inv = glm::inverse(vp);
    const glm::dvec3 e(eye), Lp(3, 5, 2), N(0, 1, 0);
    long covered = 0, off = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!(img.at(x, y, 3) > 0.0f)) continue;
            const glm::dvec4 q = inv * glm::dvec4(2.0 * (x + 0.5) / w - 1.0, 2.0 * (y + 0.5) / h - 1.0, -0.5, 1.0);
            const glm::dvec3 d = glm::normalize(glm::dvec3(q) / q.w - e);
            if (!(d.y < 0)) continue;
            const glm::dvec3 P = e + (-e.y / d.y) * d;
            if (std::abs(P.x) > 9.9 || std::abs(P.z) > 9.9) continue;  // near the quad's edges
            const glm::dvec3 L = glm::normalize(Lp - P), V = glm::normalize(e - P), H = glm::normalize(L + V);
            const double E = 30.0 / glm::dot(Lp - P, Lp - P);
            const double c = std::clamp(
                0.05 + E * (0.7 * std::max(glm::dot(N, L), 0.0) + 0.4 * std::pow(std::max(glm::dot(N, H), 0.0), 64)), 0.0,
                1.0);
            ++covered;
            off += std::abs(img.at(x, y, 0) - c) > 2.0 / 255;
        }
    CAPTURE(covered, off);
    REQUIRE(covered > w * h / 3);
    CHECK(off <= covered / 1000);
}

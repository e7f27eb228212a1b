// Lab 6 figures without a rasterizer: an analytic sphere ray-cast per pixel and
// shaded by the lab's functions (so a student's figures show their own code):
// the three Blinn-Phong terms and their sum, a sweep of the shininess p, the
// light falloff I/r², and Phong's vs Blinn-Phong's highlight.
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "06_shading/shading.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/label.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/plot.hpp"
#include "rasterlab/procedural.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab6;

constexpr int kPanel = 256;
const Color kBackground(0.2f, 0.3f, 0.4f);

// A panel: the unit sphere at the origin seen from (0, 0, 4) with a 34° field
// of view; shade(P, n, eye) gives the linear colour of each hit (shown through
// to_display's clamp); misses get the background.
template <class F>
ImageF sphere_panel(F&& shade) {
    ImageF img(kPanel, kPanel, 3);
    const glm::dvec3 eye(0, 0, 4);
    const double t = std::tan(17.0 * M_PI / 180);
    for (int y = 0; y < kPanel; ++y)
        for (int x = 0; x < kPanel; ++x) {
            const glm::dvec3 d = glm::normalize(glm::dvec3(((x + 0.5) / kPanel * 2 - 1) * t, ((y + 0.5) / kPanel * 2 - 1) * t, -1));
            // |eye + s d|² = 1: s² + 2 (eye·d) s + |eye|² − 1 = 0.
            const double b = glm::dot(eye, d), c = glm::dot(eye, eye) - 1, disc = b * b - c;
            Color col = kBackground;
            if (disc >= 0) {
                const glm::dvec3 P = eye + (-b - std::sqrt(disc)) * d;
                col = to_display(shade(Vec3(P), Vec3(glm::normalize(P)), Vec3(eye)), ToneMap::clamp);
            }
            float* p = img.pixel(x, y);
            p[0] = col.r;
            p[1] = col.g;
            p[2] = col.b;
        }
    return img;
}

// Panels side by side with a 4-pixel gap, each named above.
ImageF row_of(const std::vector<ImageF>& panels, const std::vector<std::string>& labels) {
    return labelled_row(panels, labels, 4);
}

BlinnPhongMaterial demo_material() {
    BlinnPhongMaterial m;
    m.k_a = Color(0.9f, 0.45f, 0.2f);
    m.k_d = Color(0.9f, 0.45f, 0.2f);
    m.k_s = Color(0.6f);
    m.p = 64.0f;
    return m;
}

PunctualLight demo_light() {
    PunctualLight l;
    l.type = Light::Type::point;
    l.position = {3.0f, 4.0f, 4.0f};
    l.intensity = 41.0f;  // E = 1 at the light's distance √41 from the origin
    return l;
}

const Color kAmbient(0.15f);

}  // namespace

RASTERLAB_FIGURE(blinn_phong_terms, 6,
                 "Blinn-Phong on a sphere, left to right: ambient k_a·I_a (环境光), diffuse "
                 "k_d·(I/r²)·max(0, n·l) (漫反射), specular k_s·(I/r²)·max(0, n·h)^p (高光, p = 64), and their sum") {
    const BlinnPhongMaterial m = demo_material();
    const PunctualLight light = demo_light();
    std::vector<ImageF> panels;
    panels.push_back(sphere_panel([&](Vec3, Vec3, Vec3) { return ambient_term(m.k_a, kAmbient); }));
    panels.push_back(sphere_panel([&](Vec3 P, Vec3 n, Vec3) {
        const LightSample s = light_sample(light, P);
        return diffuse_term(m.k_d, s.E, n, s.l);
    }));
    panels.push_back(sphere_panel([&](Vec3 P, Vec3 n, Vec3 eye) {
        const LightSample s = light_sample(light, P);
        return specular_term(m.k_s, s.E, n, half_vector(safe_normalize(eye - P), s.l), m.p);
    }));
    panels.push_back(sphere_panel([&](Vec3 P, Vec3 n, Vec3 eye) { return blinn_phong({P, n}, eye, m, {light}, kAmbient); }));
    write_png(ctx.png(), row_of(panels, {"ambient", "diffuse", "specular (p = 64)", "sum: Blinn-Phong"}));
    ctx.notes.push_back("point light of 41 cd at (3, 4, 4): E = 41/r² ≈ 1 on the sphere's lit side; I_a = 0.15");
}

RASTERLAB_FIGURE(shininess_sweep, 6,
                 "The shininess p (光泽度) of the specular term, left to right p = 1, 8, 64, 512, 10⁴: a larger p "
                 "gives a smaller, sharper highlight of the same peak brightness") {
    BlinnPhongMaterial m = demo_material();
    const PunctualLight light = demo_light();
    std::vector<ImageF> panels;
    for (float p : {1.0f, 8.0f, 64.0f, 512.0f, 1e4f}) {
        m.p = p;
        panels.push_back(sphere_panel([&](Vec3 P, Vec3 n, Vec3 eye) { return blinn_phong({P, n}, eye, m, {light}, kAmbient); }));
    }
    write_png(ctx.png(), row_of(panels, {"p = 1", "p = 8", "p = 64", "p = 512", "p = 10^4"}));
    // The lobes themselves: max(0, cos α)^p against α.
    Plot plot;
    plot.title = "specular lobe max(0, n·h)^p";
    plot.xlabel = "angle between n and h (degrees)";
    plot.ylabel = "max(0, cos)^p";
    for (float p : {1.0f, 8.0f, 64.0f, 512.0f, 1e4f}) {
        Series s;
        s.title = fmt::format("p = {}", p);
        for (int k = 0; k <= 900; ++k) {
            const double a = k * 0.1;
            s.x.push_back(a);
            s.y.push_back(specular_term(Color(1.0f), Color(1.0f), {0, 0, 1},
                                        {float(std::sin(a * M_PI / 180)), 0.0f, float(std::cos(a * M_PI / 180))}, p).x);
        }
        s.options = "lw 2";
        plot.series.push_back(s);
    }
    write_plot(ctx.side("_lobes.png"), plot);
}

RASTERLAB_FIGURE(light_falloff, 6,
                 "Light falloff I/r²: the irradiance E from light_sample for a point light (I = 1 cd) against the "
                 "distance r, on log axes (slope −2), with the KHR_lights_punctual range window (range 8) and a "
                 "directional light (no falloff)") {
    PunctualLight point;
    point.type = Light::Type::point;
    point.intensity = 1.0f;
    PunctualLight windowed = point;
    windowed.range = 8.0f;
    PunctualLight sun;
    sun.type = Light::Type::directional;
    sun.intensity = 0.05f;
    Series a, b, c, d;
    a.title = "point: E = I/r²";
    b.title = "point, range 8: I/r² · clamp(1 − (r/8)⁴, 0, 1)";
    c.title = "directional, 0.05 lux";
    d.title = "r_min = kMinLightDistance";
    a.options = "lw 3";
    b.options = "lw 2 dt 2";
    c.options = "lw 2";
    for (int k = 0; k <= 400; ++k) {
        const double r = std::pow(10.0, -5.0 + k * 6.0 / 400);  // 1e-5 .. 10
        const Vec3 P(float(r), 0.0f, 0.0f);
        a.x.push_back(r);
        a.y.push_back(light_sample(point, P).E.x);
        const float e = light_sample(windowed, P).E.x;
        if (e > 0) {
            b.x.push_back(r);
            b.y.push_back(e);
        }
        c.x.push_back(r);
        c.y.push_back(light_sample(sun, P).E.x);
    }
    Plot plot;
    plot.title = "irradiance at distance r";
    plot.xlabel = "r (m)";
    plot.ylabel = "E (lux)";
    plot.logx = plot.logy = true;
    plot.series = {a, b, c};
    plot.extra.push_back(fmt::format("set arrow from {0},1e-3 to {0},1e9 nohead dt 3", kMinLightDistance));
    plot.extra.push_back(fmt::format("set label 'r < {} m: E capped at I/r_{{min}}^2 (never inf)' at 1.3e-4,3e8", kMinLightDistance));
    plot.extra.push_back("set key bottom left");
    write_plot(ctx.png(), plot);
    ctx.notes.push_back(fmt::format("E(1 m) = {:.4g}, E(2 m) = {:.4g}, E(1e-5 m) = {:.4g} (capped)",
                                    light_sample(point, {1, 0, 0}).E.x, light_sample(point, {2, 0, 0}).E.x,
                                    light_sample(point, {1e-5f, 0, 0}).E.x));
}

RASTERLAB_FIGURE(phong_vs_blinn_phong, 6,
                 "The original Phong highlight (r·v)^p against Blinn-Phong's (n·h)^p on a sphere (p = 64 both, then "
                 "Blinn-Phong with 4p = 256): with the same p the half vector gives a wider highlight") {
    BlinnPhongMaterial m = demo_material();
    const PunctualLight light = demo_light();
    std::vector<ImageF> panels;
    panels.push_back(sphere_panel([&](Vec3 P, Vec3 n, Vec3 eye) { return phong({P, n}, eye, m, {light}, kAmbient); }));
    panels.push_back(sphere_panel([&](Vec3 P, Vec3 n, Vec3 eye) { return blinn_phong({P, n}, eye, m, {light}, kAmbient); }));
    m.p = 256.0f;
    panels.push_back(sphere_panel([&](Vec3 P, Vec3 n, Vec3 eye) { return blinn_phong({P, n}, eye, m, {light}, kAmbient); }));
    write_png(ctx.png(), row_of(panels, {"Phong (r.v)^p, p = 64", "Blinn-Phong (n.h)^p, p = 64", "Blinn-Phong, p = 256"}));
}

RASTERLAB_FIGURE(vertex_normal_weighting, 6,
                 "Per-vertex normals (逐顶点法线) of UV spheres against the analytic normal: the worst angle error per "
                 "ring, area weighting (the notes) vs angle weighting, at 32×16 and 64×32. Next to the poles the area "
                 "weighting leans toward the larger faces on the equator side") {
    Plot plot;
    plot.title = "vertex normal error on a UV sphere (seam and poles left out)";
    plot.xlabel = "polar angle θ of the ring (degrees)";
    plot.ylabel = "worst angle to the analytic normal (degrees)";
    plot.logy = true;
    for (int rings : {16, 32}) {
        const int segments = 2 * rings;
        const Mesh mesh = make_uv_sphere(segments, rings, 1.0f);
        const Primitive& p = mesh.primitives[0];
        for (NormalWeighting w : {NormalWeighting::area, NormalWeighting::angle}) {
            const std::vector<Vec3> n = vertex_normals(p.positions, p.indices, w);
            Series s;
            s.title = fmt::format("{} weighting, {}×{}", w == NormalWeighting::area ? "area" : "angle", segments, rings);
            s.style = "linespoints";
            s.options = rings == 16 ? "lw 2 pt 7" : "lw 2 dt 2 pt 6";
            double worst_all = 0;
            for (int i = 1; i < rings; ++i) {
                if (i == rings / 2) continue;  // the equator is exact (symmetry): no point on a log axis
                double worst = 0;
                for (int j = 1; j < segments; ++j) {
                    const std::size_t k = static_cast<std::size_t>(i * (segments + 1) + j);
                    const glm::dvec3 a(n[k]), b(glm::normalize(glm::dvec3(p.positions[k])));
                    worst = std::max(worst, std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)) * 180 / M_PI);
                }
                s.x.push_back(180.0 * i / rings);
                s.y.push_back(worst);
                worst_all = std::max(worst_all, worst);
            }
            plot.series.push_back(s);
            ctx.notes.push_back(fmt::format("{}: worst {:.3f}°", s.title, worst_all));
        }
    }
    write_plot(ctx.png(), plot);
}

// Lab 7 part 2 figures — texture applications: the lat-long map's distortion
// against the cube map's (with the cost of a lookup), cube-map seams, a mirror
// sphere, bump vs normal vs displacement mapping (silhouettes), a marble sphere
// from Perlin noise, and a baked AO texture against per-pixel AO (error + time).
// They run the labs of the current build, so a student's figures show their code.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "02_viewing/viewing.hpp"
#include "05_visibility/renderer.hpp"
#include "07_textures/surface_shader.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/label.hpp"
#include "rasterlab/plot.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/timer.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab7;
constexpr double kPi = std::numbers::pi;

struct View7 {
    glm::dmat4 vp{1.0};
    glm::vec3 eye{0.0f};
};

View7 make_view(glm::vec3 eye, glm::vec3 target, float fovy_deg, int w, int h, float far_dist = 50.0f) {
    const glm::mat4 v = lab2::view_matrix(eye, target - eye, glm::vec3(0, 1, 0));
    const glm::mat4 p = lab2::m_clip(glm::radians(fovy_deg), static_cast<float>(w) / h, -0.05f, -far_dist);
    return {glm::dmat4(p) * glm::dmat4(v), eye};
}

// One mesh placed in the world (positions already in world space: model = identity).
struct Object {
    Primitive prim;
    std::vector<glm::vec4> tangents;
    SurfaceDraw draw;
    void bind() {
        draw.indices = prim.indices;
        draw.local_positions = prim.positions;
        draw.world_positions = prim.positions;
        draw.world_normals = prim.normals;
        draw.uvs = prim.uvs;
        draw.world_tangents = tangents;
    }
};

// Renders objects with a z-buffer, one sample per pixel; uncovered pixels get the
// environment along the view ray (or `bg`). Returns the time of the render in ms.
ImageF render(std::vector<Object>& objs, SurfaceShader shader, const View7& cam, int w, int h,
              const EnvironmentMap* background, glm::vec4 bg = glm::vec4(0.05f, 0.05f, 0.06f, 1.0f),
              double* ms = nullptr) {
    std::vector<lab3::DrawCall> calls;
    std::vector<SurfaceDraw> draws;
    for (Object& o : objs) {
        o.bind();
        lab3::DrawCall d;
        d.positions = o.prim.positions;
        d.indices = o.prim.indices;
        d.mvp = cam.vp;
        calls.push_back(d);
        draws.push_back(o.draw);
    }
    shader.draws = draws;
    shader.eye = cam.eye;
    lab5::DepthRenderer<SurfaceShader> r(0);
    Framebuffer fb(w, h);
    fb.clear(glm::vec4(0.0f));
    RunReport report;
    lab4::SampleOptions opt;
    opt.rate = lab4::ShadingRate::per_pixel;
    const Timer t;
    r.render(calls, opt, fb, report, shader);
    if (ms) *ms = t.ms();
    ImageF img = fb.color();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = img.pixel(x, y);
            if (p[3] > 0.0f) continue;
            const glm::vec4 c = background ? glm::vec4(lab6::to_display(
                                                           lab6::Color(background->sample(view_ray(cam.vp, x, y, w, h))),
                                                           lab6::ToneMap::clamp),
                                                       1.0f)
                                           : bg;
            for (int k = 0; k < 4; ++k) p[k] = c[k];
        }
    return img;
}

std::vector<lab6::PunctualLight> key_light() {
    lab6::PunctualLight l;
    l.type = Light::Type::directional;
    l.direction = glm::normalize(glm::vec3(-0.5f, -0.6f, -0.6f));
    l.intensity = 2.2f;
    return {l};
}

// Lookups per second of a map over a fixed set of random directions.
template <class F>
double ns_per_lookup(F f, const std::vector<glm::dvec3>& dirs) {
    float sink = 0;
    const TimingStats s = time_runs(
        [&] {
            for (const glm::dvec3& d : dirs) sink += f(d).x;
        },
        5);
    if (sink == 12345.678f) std::fputs("", stderr);  // keep the loop
    return s.median_ms * 1e6 / static_cast<double>(dirs.size());
}

// Solid angle of the cube-face rectangle [x0, x1] × [y0, y1] on the plane at distance 1.
double cube_area(double x, double y) { return std::atan2(x * y, std::sqrt(x * x + y * y + 1.0)); }
double cube_texel_solid_angle(int i, int j, int N) {
    const double x0 = 2.0 * i / N - 1, x1 = 2.0 * (i + 1) / N - 1, y0 = 2.0 * j / N - 1, y1 = 2.0 * (j + 1) / N - 1;
    return cube_area(x1, y1) - cube_area(x0, y1) - cube_area(x1, y0) + cube_area(x0, y0);
}

// A height field on the sphere's uv: round bumps, periodic in u.
double bumps(double u, double v) {
    const double a = std::sin(2 * kPi * 10 * u), b = std::sin(2 * kPi * 5 * v);
    return std::pow(std::max(0.0, a * b), 0.7);
}

}  // namespace

RASTERLAB_FIGURE(envmap_distortion, 7,
                 "球面展开会发生拉伸: looking straight up at the zenith through a lat-long map (64x32 texels, left) "
                 "and a cube map with about as many texels (6 x 18^2, middle), nearest lookups so each texel's "
                 "footprint shows; right: solid angle per texel relative to uniform (4pi / texels), per lat-long row "
                 "and along a cube face's diagonal") {
    const int W = 64, H = 32, N = 18, S = 400;
    const ImageF ll = latlong_map_from(W, H, procedural_sky);
    const CubeMap cube = cube_map_from(N, procedural_sky);
    const View7 cam = make_view({0, 0, 0}, {0.0f, 1.0f, -1e-3f}, 100.0f, S, S);
    ImageF a(S, S, 4, 1.0f), b(S, S, 4, 1.0f);
    const WrapMode clamp{Wrap::clamp_to_edge, Wrap::clamp_to_edge};
    for (int y = 0; y < S; ++y)
        for (int x = 0; x < S; ++x) {
            const glm::dvec3 d = view_ray(cam.vp, x, y, S, S);
            // Checker the texels so their shapes show: alternate brightness by index parity.
            const glm::dvec2 uv = latlong_uv(d);
            const int i = std::min(W - 1, static_cast<int>(uv.x * W)), j = std::min(H - 1, static_cast<int>(uv.y * H));
            Texel t = sample_nearest(ll, uv, WrapMode{Wrap::repeat, Wrap::clamp_to_edge}) * (((i + j) & 1) ? 1.0f : 0.7f);
            for (int c = 0; c < 3; ++c) a.pixel(x, y)[c] = std::clamp(t[c], 0.0f, 1.0f);
            const CubeCoord cc = cube_coord(d);
            const int ci = std::min(N - 1, static_cast<int>(cc.uv.x * N)), cj = std::min(N - 1, static_cast<int>(cc.uv.y * N));
            t = sample_nearest(cube.faces[static_cast<std::size_t>(cc.face)], cc.uv, clamp) *
                (((ci + cj) & 1) ? 1.0f : 0.7f);
            for (int c = 0; c < 3; ++c) b.pixel(x, y)[c] = std::clamp(t[c], 0.0f, 1.0f);
        }
    write_png(ctx.side("_views.png"), hstack({a, b}));  // the bare views, for reuse

    Plot p;
    p.title = "solid angle per texel / uniform";
    p.xlabel = "latitude (lat-long rows) or angle from the face centre (cube diagonal), degrees";
    p.ylabel = "relative solid angle";
    p.logy = true;
    p.width = 760;
    p.height = 400;
    Series sl{"lat-long 64x32, per row", {}, {}, "linespoints", "pt 7 ps 0.6"};
    const double uniform_ll = 4 * kPi / (W * H);
    double ll_min = 1e9, ll_max = 0;
    for (int j = 0; j < H; ++j) {
        const double r = latlong_texel_solid_angle(j, W, H) / uniform_ll;
        sl.x.push_back(180.0 * ((j + 0.5) / H - 0.5));
        sl.y.push_back(r);
        ll_min = std::min(ll_min, r);
        ll_max = std::max(ll_max, r);
    }
    Series sc{"cube 6x18^2, face diagonal", {}, {}, "linespoints", "pt 5 ps 0.6"};
    const double uniform_c = 4 * kPi / (6.0 * N * N);
    double c_min = 1e9, c_max = 0;
    for (int j = 0; j < N; ++j)
        for (int i = 0; i < N; ++i) {
            const double r = cube_texel_solid_angle(i, j, N) / uniform_c;
            c_min = std::min(c_min, r);
            c_max = std::max(c_max, r);
            if (i == j) {
                const double x = 2.0 * (i + 0.5) / N - 1;
                sc.x.push_back((x < 0 ? -1 : 1) * 180.0 / kPi * std::atan(std::sqrt(2.0) * std::abs(x)));
                sc.y.push_back(r);
            }
        }
    p.series = {sl, sc};
    write_plot(ctx.side("_solid_angle.png"), p);

    // The cost of a lookup (bilinear lat-long vs seamless cube): 10^6 random directions.
    std::mt19937 rng(1);
    std::normal_distribution<double> g(0, 1);
    std::vector<glm::dvec3> dirs(1000000);
    for (glm::dvec3& d : dirs) d = {g(rng), g(rng), g(rng)};
    EnvironmentMap env_ll;
    env_ll.latlong = latlong_map_from(1024, 512, procedural_sky);
    const CubeMap big = cube_map_from(256, procedural_sky);
    const double t_ll = ns_per_lookup([&](const glm::dvec3& d) { return env_ll.sample(d); }, dirs);
    const double t_cube = ns_per_lookup([&](const glm::dvec3& d) { return sample_cube(big, d); }, dirs);
    const double t_cube_clamped = ns_per_lookup([&](const glm::dvec3& d) { return sample_cube_clamped(big, d); }, dirs);

    // The main picture: the two views and the plot.
    const ImageF plot = read_image(ctx.side("_solid_angle.png"));
    write_png(ctx.png(), hstack({labelled_row({a, b}, {"lat-long 64x32 (zenith)", "cube map 6 x 18^2 (zenith)"}), plot}));
    ctx.notes.push_back(fmt::format("lat-long 64x32: max/min texel solid angle {:.1f} (= cot(pi/2H) = {:.1f}); "
                                    "cube 18^2: {:.2f} (-> 3 sqrt 3 = 5.20 as N grows)",
                                    ll_max / ll_min, 1.0 / std::tan(kPi / (2 * H)), c_max / c_min));
    ctx.notes.push_back(fmt::format("cost per lookup (10^6 random directions, 1 thread, median of 5): lat-long "
                                    "1024x512 bilinear {:.1f} ns (atan2 + asin); cube 6x256^2 seamless {:.1f} ns, "
                                    "per-face clamped {:.1f} ns (dir->face computation)",
                                    t_ll, t_cube, t_cube_clamped));
}

RASTERLAB_FIGURE(cube_map_seams, 7,
                 "Cube-map seams: a coarse cube map (8x8 per face, bilinear) seen toward the corner (1,1,1) where "
                 "+X, +Y and +Z meet; left each face clamped at its own edges (seams along all three edges), right "
                 "T18's seamless lookup (neighbour texels across edges, the mean of three at the corner)") {
    const int N = 8, S = 300;
    const CubeMap cube = cube_map_from(N, [](const glm::dvec3& d) {
        return Texel(static_cast<float>(0.5 + 0.5 * std::sin(7 * d.x + 2 * d.y)),
                     static_cast<float>(0.5 + 0.5 * std::sin(6 * d.y - 3 * d.z)),
                     static_cast<float>(0.5 + 0.5 * std::cos(8 * d.z * d.x)), 1.0f);
    });
    const View7 cam = make_view({0, 0, 0}, {1, 1, 1}, 40.0f, S, S);
    ImageF a(S, S, 4, 1.0f), b(S, S, 4, 1.0f);
    double jump = 0;
    for (int y = 0; y < S; ++y)
        for (int x = 0; x < S; ++x) {
            const glm::dvec3 d = view_ray(cam.vp, x, y, S, S);
            const Texel ta = sample_cube_clamped(cube, d), tb = sample_cube(cube, d);
            for (int c = 0; c < 3; ++c) {
                a.pixel(x, y)[c] = std::clamp(ta[c], 0.0f, 1.0f);
                b.pixel(x, y)[c] = std::clamp(tb[c], 0.0f, 1.0f);
            }
            jump = std::max(jump, static_cast<double>(std::abs(ta.x - tb.x)));
        }
    write_png(ctx.png(), labelled_row({a, b}, {"each face clamped (seams)", "seamless lookup (T18)"}));
    ctx.notes.push_back(fmt::format("largest difference clamped vs seamless: {:.3f} (red channel)", jump));
}

RASTERLAB_FIGURE(mirror_sphere, 7,
                 "A mirror sphere (r = i - 2(i.n)n, Lab7.T19) reflecting the procedural sky, the background drawn "
                 "from the same map: lat-long 1024x512 (left) and cube map 6x256^2 (right)") {
    const int W = 360, H = 270;
    EnvironmentMap ll;
    ll.latlong = latlong_map_from(1024, 512, procedural_sky);
    EnvironmentMap cb;
    cb.kind = EnvironmentMap::Kind::cube;
    cb.cube = cube_map_from(256, procedural_sky);
    const View7 cam = make_view({0.0f, 0.3f, 3.2f}, {0, 0, 0}, 45.0f, W, H);
    std::vector<ImageF> panels;
    for (const EnvironmentMap* env : {&ll, &cb}) {
        std::vector<Object> objs(1);
        objs[0].prim = make_uv_sphere(128, 64, 1.0f).primitives[0];
        objs[0].draw.mirror = true;
        SurfaceShader sh;
        sh.env = env;
        panels.push_back(render(objs, sh, cam, W, H, env));
    }
    write_png(ctx.png(), labelled_row(panels, {"lat-long map 1024x512", "cube map 6 x 256^2"}));
}

RASTERLAB_FIGURE(bump_vs_displacement, 7,
                 "Bump (凹凸贴图), normal and displacement (位移贴图) mapping with one height texture: smooth sphere "
                 "48x24; bump-mapped 48x24 (T24: finite differences along u, v); normal-mapped 48x24 (a tangent-space "
                 "map made from the same heights, T20-T23); displaced 512x256 (T25). Only the displaced sphere's "
                 "silhouette is bumpy: bump and normal maps leave the geometry unchanged") {
    const int W = 260, H = 260, T = 512;
    const float k = 0.05f;
    ImageF height(T, T / 2, 4, 1.0f);
    for (int j = 0; j < T / 2; ++j)
        for (int i = 0; i < T; ++i) height.pixel(i, j)[0] = static_cast<float>(bumps((i + 0.5) / T, (j + 0.5) / (T / 2)));
    // The tangent-space normal map of the same surface on a unit sphere: |∂p/∂u| = 2π sin θ,
    // |∂p/∂v| = π (uv = (φ/2π, θ/π)), T along +u, B along +v, both ⟂ n.
    ImageF nmap(T, T / 2, 4, 1.0f);
    for (int j = 0; j < T / 2; ++j)
        for (int i = 0; i < T; ++i) {
            const glm::dvec2 uv((i + 0.5) / T, (j + 0.5) / (T / 2));
            const glm::dvec2 dh = height_derivatives(height, uv);
            const double su = std::max(1e-3, 2 * kPi * std::sin(kPi * uv.y)), sv = kPi;
            const glm::dvec3 n = glm::normalize(glm::dvec3(-k * dh.x / su, -k * dh.y / sv, 1.0));
            for (int c = 0; c < 3; ++c) nmap.pixel(i, j)[c] = static_cast<float>(0.5 * n[c] + 0.5);
        }
    const View7 cam = make_view({0.0f, 0.4f, 3.0f}, {0, 0, 0}, 42.0f, W, H);
    SurfaceShader sh;
    sh.lights = key_light();
    sh.ambient = lab6::Color(0.15f);
    lab6::BlinnPhongMaterial m;
    m.k_d = lab6::Color(0.75f, 0.55f, 0.4f);
    m.k_a = m.k_d;
    m.k_s = lab6::Color(0.3f);
    m.p = 60.0f;
    std::vector<ImageF> panels;
    for (int mode = 0; mode < 4; ++mode) {
        std::vector<Object> objs(1);
        Object& o = objs[0];
        o.prim = make_uv_sphere(mode == 3 ? 512 : 48, mode == 3 ? 256 : 24, 1.0f).primitives[0];
        o.draw.material = m;
        o.draw.wrap = WrapMode{Wrap::repeat, Wrap::clamp_to_edge};
        if (mode == 1) {
            o.draw.bump_map = &height;
            o.draw.bump_scale = k;
        } else if (mode == 2) {
            o.tangents = vertex_tangents(o.prim.positions, o.prim.normals, o.prim.uvs, o.prim.indices);
            o.draw.normal_map = &nmap;
        } else if (mode == 3) {
            o.prim.positions = displace(o.prim.positions, o.prim.normals, o.prim.uvs, height, k, o.draw.wrap);
            o.prim.normals = lab6::vertex_normals(o.prim.positions, o.prim.indices, lab6::NormalWeighting::angle);
        }
        panels.push_back(render(objs, sh, cam, W, H, nullptr));
    }
    write_png(ctx.png(), labelled_row(panels, {"smooth 48x24", "bump map 48x24", "normal map 48x24", "displaced 512x256"}));
}

RASTERLAB_FIGURE(marble_sphere, 7,
                 "3D Procedural Noise + Solid Modeling: marble from improved Perlin noise (T27) with 5 octaves of "
                 "fBm turbulence (T28, T29), evaluated at each pixel's object-space point (no uv, no seam); "
                 "left: one octave, right: five") {
    const int W = 300, H = 300;
    const Permutation perm = make_permutation(7);
    const View7 cam = make_view({0.0f, 0.5f, 3.0f}, {0, 0, 0}, 42.0f, W, H);
    SurfaceShader sh;
    sh.lights = key_light();
    sh.ambient = lab6::Color(0.2f);
    std::vector<ImageF> panels;
    for (int oct : {1, 5}) {
        std::vector<Object> objs(1);
        objs[0].prim = make_uv_sphere(128, 64, 1.0f).primitives[0];
        objs[0].draw.marble = &perm;
        objs[0].draw.marble_frequency = 1.0;
        objs[0].draw.material.k_d = lab6::Color(1.0f);
        objs[0].draw.material.k_a = lab6::Color(1.0f);
        objs[0].draw.material.k_s = lab6::Color(0.25f);
        objs[0].draw.material.p = 80.0f;
        objs[0].draw.marble_octaves = oct;
        panels.push_back(render(objs, sh, cam, W, H, nullptr));
    }
    write_png(ctx.png(), labelled_row(panels, {"marble, 1 octave", "marble, 5 octaves (fBm)"}));
}

RASTERLAB_FIGURE(ao_baked_vs_per_pixel, 7,
                 "Precomputed shading, 空间换时间: ambient occlusion of a floor around two boxes, ambient light only. "
                 "Left: AO baked once into a 64x64 texture (T33) and looked up; middle: AO computed per pixel at "
                 "render time (T32, the reference); right: |difference| x 4. Both 8x8 = 64 cosine-distributed rays "
                 "per point, rays up to 1.5 units") {
    const int W = 320, H = 240, m = 8;
    const double maxd = 1.5;
    Mesh floor_mesh = make_plane(1.5f, 1, 1.0f / 3.0f);
    Primitive floor_p = floor_mesh.primitives[0];
    for (glm::vec2& uv : floor_p.uvs) uv += glm::vec2(0.5f);  // uv = (x, z)/3 + ½ ∈ [0, 1]²
    // Two boxes on the floor, in world space.
    std::vector<Primitive> boxes;
    const glm::dvec3 at[2] = {{-0.35, 0.3, -0.2}, {0.55, 0.2, 0.35}};
    const double size[2] = {0.6, 0.4};
    Occluders occ;
    for (int b = 0; b < 2; ++b) {
        Primitive p = make_cube(static_cast<float>(size[b])).primitives[0];
        for (glm::vec3& q : p.positions) q = glm::vec3(glm::dvec3(q) + at[b]);
        add_occluders(occ, p.positions, p.indices);
        boxes.push_back(p);
    }
    add_occluders(occ, floor_p.positions, floor_p.indices);

    const View7 cam = make_view({0.0f, 2.2f, 2.6f}, {0.0f, 0.0f, 0.0f}, 45.0f, W, H);
    const auto scene = [&](const ImageF* ao_map) {
        std::vector<Object> objs;
        Object f;
        f.prim = floor_p;
        f.draw.material.k_a = lab6::Color(1.0f);
        f.draw.material.k_d = lab6::Color(0.0f);
        f.draw.ao_map = ao_map;
        objs.push_back(f);
        for (const Primitive& p : boxes) {
            Object o;
            o.prim = p;
            o.draw.material.k_a = lab6::Color(0.0f);
            o.draw.material.k_d = lab6::Color(0.0f);
            o.draw.material.emissive = lab6::Color(0.6f, 0.3f, 0.2f);  // a marker colour, the same in every image
            objs.push_back(o);
        }
        return objs;
    };
    SurfaceShader sh;
    sh.ambient = lab6::Color(1.0f);

    // Reference: per-pixel AO on the floor; boxes keep their emissive marker.
    std::vector<Object> ref_objs = scene(nullptr);
    SurfaceShader ref_sh = sh;
    ref_sh.ao_per_pixel = [&](const glm::dvec3& p, const glm::dvec3& n) {
        return n.y > 0.99 && std::abs(p.y) < 1e-4 ? ambient_occlusion(p, n, occ, m, maxd) : 1.0;
    };
    double ms_ref = 0;
    // Background blue and boxes orange: the floor's pixels are the grey ones (r = g = b).
    const glm::vec4 blue(0, 0, 1, 1);
    const ImageF ref = render(ref_objs, ref_sh, cam, W, H, nullptr, blue, &ms_ref);

    std::vector<std::string> rows{"texture,bake_ms,render_ms,rmse_vs_per_pixel,max_abs"};
    ImageF shown, diff(W, H, 4, 1.0f);  // not-floor pixels: dark blue
    for (int res : {16, 32, 64, 128}) {
        const Timer t;
        const ImageF ao = bake_ao(floor_p.positions, floor_p.normals, floor_p.uvs, floor_p.indices, occ, res, res, m, maxd);
        const double bake_ms = t.ms();
        std::vector<Object> objs = scene(&ao);
        double ms = 0;
        const ImageF img = render(objs, sh, cam, W, H, nullptr, blue, &ms);
        double sum = 0, mx = 0;
        long long n = 0;  // floor pixels
        for (int y = 0; y < H; ++y)
            for (int x = 0; x < W; ++x) {
                const float* a = img.pixel(x, y);
                const float* b = ref.pixel(x, y);
                if (!(b[0] == b[1] && b[1] == b[2])) {  // not the floor
                    if (res == 64) {
                        diff.pixel(x, y)[0] = diff.pixel(x, y)[1] = 0.0f;
                        diff.pixel(x, y)[2] = 0.15f;
                    }
                    continue;
                }
                const double e = std::abs(static_cast<double>(a[0]) - b[0]);
                if (res == 64)
                    for (int c = 0; c < 3; ++c) diff.pixel(x, y)[c] = static_cast<float>(std::min(1.0, 4 * e));
                sum += e * e;
                mx = std::max(mx, e);
                ++n;
            }
        rows.push_back(fmt::format("{}x{},{:.1f},{:.2f},{:.5f},{:.4f}", res, res, bake_ms, ms, std::sqrt(sum / std::max(1LL, n)), mx));
        ctx.notes.push_back(fmt::format("baked {}x{}: bake {:.0f} ms once, render {:.1f} ms, RMSE vs per-pixel {:.4f} "
                                        "(max {:.3f}) over {} floor pixels",
                                        res, res, bake_ms, ms, std::sqrt(sum / std::max(1LL, n)), mx, n));
        if (res == 64) shown = img;
    }
    ctx.notes.push_back(fmt::format("per-pixel AO at render time: {:.0f} ms per frame (the reference)", ms_ref));
    rows.push_back(fmt::format("per-pixel,0,{:.2f},0,0", ms_ref));
    {
        std::FILE* f = std::fopen(ctx.side("_study.csv").string().c_str(), "w");
        if (f) {
            for (const std::string& r : rows) std::fprintf(f, "%s\n", r.c_str());
            std::fclose(f);
        }
    }
    write_png(ctx.png(), labelled_row({shown, ref, diff}, {"AO baked 64x64 (T33)", "AO per pixel (T32, reference)", "|difference| x 4"}));
}

// Lab 4's sample renderer (labs/04_antialiasing/sample_draw.hpp) with your
// cover_sample (T2) and resolve (T3): one sample reproduces Lab 3's picture bit
// for bit, renders do not depend on the thread count, and MSAA shades once per
// covered pixel, not once per sample. FXAA (Lab4.T4, which a course may make a
// bonus task) has its parts of the every-method tests as tests of its own
// (lab4.aa.fxaa.*): no other test here needs your fxaa.
#include "support/catch.hpp"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <random>

#include "03_rasterization/scene_draws.hpp"
#include "aa_util.hpp"
#include "rasterlab/gltf.hpp"
#include "rasterlab/procedural.hpp"
#include "support/support.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace aatest;

TEST_CASE("lab4.aa.renderer.one_sample_is_lab3", "[lab04][task:T2][points:3]") {
    // The benchmark scene through Lab 3's FlatRenderer and through the sample
    // renderer with one sample at the centre: the same picture, bit for bit,
    // and the same fragment count.
    const Scene scene = make_benchmark_scene();
    const int w = 320, h = 180;
    const lab3::SceneView view = lab3::flatten_scene(scene, w, h);
    Framebuffer a(w, h), b(w, h);
    a.clear({0.1f, 0.2f, 0.3f, 1.0f});
    b.clear({0.1f, 0.2f, 0.3f, 1.0f});
    RunReport ra, rb;
    SampleRenderer<> sr(2);
    SampleOptions o;
    o.cull = CullMode::back;
    sr.render(view.draws, o, b, rb);
    lab3::FlatRenderer fr(2);
    fr.render(view.draws, CullMode::back, a, ra);
    CHECK(rb.count(counters::fragments) == ra.count(counters::fragments));
    CHECK(rb.count(counters::fragments) > 0);
    CHECK(rb.count(counters::sample_buffer_bytes) == 0);  // S = 1: no sample buffer
    CHECK(a.color() == b.color());
}

namespace {
// 600 random, overlapping triangles in 3 draws of different colours (the
// picture depends on draw order), on a w x h screen.
void add_random_overlapping(FlatDraws& d, int w, int h) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> ux(-20, w + 20), uy(-20, h + 20), ud(-25, 25);
    const glm::vec4 colours[] = {{0.9f, 0.45f, 0.1f, 1.0f}, {0.25f, 0.55f, 0.25f, 0.5f}, {0.2f, 0.3f, 0.9f, 1.0f}};
    for (const glm::vec4& c : colours) {
        std::vector<Tri> tris;
        for (int i = 0; i < 200; ++i) {
            const double x = ux(rng), y = uy(rng);
            tris.push_back({px(std::round(x * 256) / 256, std::round(y * 256) / 256),
                            px(std::round((x + ud(rng)) * 256) / 256, std::round((y + ud(rng)) * 256) / 256),
                            px(std::round((x + ud(rng)) * 256) / 256, std::round((y + ud(rng)) * 256) / 256)});
        }
        d.add(tris, c, w, h);
    }
}

// Method m at 1, 2 and 7 threads: the same bits.
void check_threads_bit_identical(const Method& m, const FlatDraws& d, int w, int h) {
    std::vector<ImageF> out;
    for (int threads : {1, 2, 7})
        out.push_back(render_method(m, d.draws, w, h, {0, 0, 0, 1}, CullMode::none, nullptr, threads));
    CHECK(out[0] == out[1]);
    CHECK(out[0] == out[2]);
}
}  // namespace

TEST_CASE("lab4.aa.renderer.threads_bit_identical", "[lab04][task:T3][points:2]") {
    // 600 random, overlapping triangles in 3 draws of different colours (the
    // picture depends on draw order) under every method but FXAA (that one is
    // lab4.aa.fxaa.threads_bit_identical): 1, 2 and 7 threads give the same bits.
    const int w = 200, h = 130;
    FlatDraws d;
    add_random_overlapping(d, w, h);
    for (const Method& m : methods()) {
        if (m.kind == MethodKind::fxaa) continue;
        INFO("method " << m.name);
        check_threads_bit_identical(m, d, w, h);
    }
}

TEST_CASE("lab4.aa.fxaa.threads_bit_identical", "[lab04][task:T4][points:0]") {
    // FXAA's part of lab4.aa.renderer.threads_bit_identical: the same triangles,
    // the method fxaa at 1, 2 and 7 threads: the same bits.
    const int w = 200, h = 130;
    FlatDraws d;
    add_random_overlapping(d, w, h);
    const Method m = find_method("fxaa");
    INFO("method " << m.name);
    check_threads_bit_identical(m, d, w, h);
}

TEST_CASE("lab4.aa.msaa.shades_pixels_not_samples", "[lab04][task:T2][points:4]") {
    // A triangle over a 40x30 screen, hand-placed so its edges cut pixels. With
    // MSAA 4x the shader runs once per pixel with at least one covered sample;
    // SSAA runs once per covered sample. Both counts from the brute-force
    // sample test, not from the renderer.
    const int w = 40, h = 30;
    const Tri t{px(3.3, 2.1), px(37.7, 9.4), px(12.2, 27.9)};
    FlatDraws d;
    d.add({t}, {1, 1, 1, 1}, w, h);
    const SamplePattern pat = msaa4_pattern();
    long long pixels = 0, samples = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int n = 0;
            for (int s = 0; s < 4; ++s) n += reference_sample_inside(t, x, y, pat.offset[static_cast<std::size_t>(s)]);
            pixels += n > 0;
            samples += n;
        }
    REQUIRE(samples > pixels);  // the test means something: edges cut pixels
    RunReport msaa, ssaa;
    render_method(find_method("msaa4"), d.draws, w, h, {0, 0, 0, 1}, CullMode::none, &msaa);
    SampleRenderer<> r(1);
    Framebuffer fb(w, h);
    SampleOptions o;
    o.pattern = pat;
    o.rate = ShadingRate::per_sample;
    o.cull = CullMode::none;
    r.render(d.draws, o, fb, ssaa);
    CHECK(msaa.count(counters::shader_invocations) == pixels);
    CHECK(msaa.count(counters::samples_covered) == samples);
    CHECK(ssaa.count(counters::shader_invocations) == samples);
}

namespace {
// Counts the shader calls itself (not the renderer's counter) and returns a colour per position.
struct CountingShader {
    static constexpr bool uses_vertices = false;
    std::atomic<long long>* calls;
    glm::vec4 shade(const FragmentIn& f) const {
        calls->fetch_add(1);
        return {static_cast<float>(f.position.x) / 64.0f, static_cast<float>(f.position.y) / 64.0f, 0.5f, 1.0f};
    }
};
}  // namespace

TEST_CASE("lab4.aa.msaa.real_shader_calls", "[lab04][task:T2][points:1]") {
    // The same with a shader that is really called per fragment: MSAA calls it
    // once per covered pixel (at the pixel centre), SSAA once per covered sample.
    const int w = 48, h = 40;
    const Tri t{px(1.3, 1.1), px(45.7, 12.4), px(20.2, 38.9)};
    FlatDraws d;
    d.add({t}, {1, 1, 1, 1}, w, h);
    long long pixels = 0, samples = 0;
    const SamplePattern pat = msaa4_pattern();
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int n = 0;
            for (int s = 0; s < 4; ++s) n += reference_sample_inside(t, x, y, pat.offset[static_cast<std::size_t>(s)]);
            pixels += n > 0;
            samples += n;
        }
    for (ShadingRate rate : {ShadingRate::per_pixel, ShadingRate::per_sample}) {
        INFO((rate == ShadingRate::per_pixel ? "ShadingRate::per_pixel" : "ShadingRate::per_sample"));
        std::atomic<long long> calls{0};
        CountingShader shader{&calls};
        SampleRenderer<NoDepth, CountingShader> r(2);
        Framebuffer fb(w, h);
        fb.clear({0, 0, 0, 1});
        SampleOptions o;
        o.pattern = pat;
        o.rate = rate;
        o.cull = CullMode::none;
        RunReport report;
        r.render(d.draws, o, fb, report, shader);
        CHECK(calls.load() == (rate == ShadingRate::per_pixel ? pixels : samples));
        CHECK(report.count(counters::shader_invocations) == calls.load());
    }
}

namespace {
// A small glTF scene: a sphere on a plane, two materials, no camera
// (flatten_scene frames it).
Scene sphere_on_plane() {
    Scene scene;
    scene.meshes.push_back(make_uv_sphere(24, 12, 1.0f, glm::vec3(0, 1, 0), 0));
    scene.meshes.push_back(make_plane(3.0f, 4, 1.0f, 1));
    Material orange, green;
    orange.base_color_factor = {0.9f, 0.45f, 0.1f, 1.0f};
    green.base_color_factor = {0.25f, 0.55f, 0.25f, 1.0f};
    scene.materials = {orange, green};
    Node a, b;
    a.mesh = 0;
    b.mesh = 1;
    scene.nodes = {a, b};
    scene.roots = {0, 1};
    return scene;
}

// The sphere on a plane in memory and written as `file` (in the scratch folder) and
// loaded back, both framed by flatten_scene (whose draws point into the scenes, kept
// here: built in place, never copied), and its one-sample-per-pixel picture.
struct GltfViews {
    static constexpr int w = 96, h = 54;
    Scene scene, loaded;
    lab3::SceneView memory, file;
    ImageF none;
    explicit GltfViews(const char* name) : scene(sphere_on_plane()) {
        const std::filesystem::path glb = scratch_dir("lab04") / name;
        write_glb(glb, scene);
        loaded = load_gltf(glb);
        memory = lab3::flatten_scene(scene, w, h);
        file = lab3::flatten_scene(loaded, w, h);
        REQUIRE(memory.draws.size() == 2);
        REQUIRE(file.draws.size() == 2);
        none = render_method(find_method("none"), memory.draws, w, h, {0, 0, 0, 1}, CullMode::back);
    }
    GltfViews(const GltfViews&) = delete;
    GltfViews& operator=(const GltfViews&) = delete;
};

// Method m on the scene in memory (va) and loaded back from its .glb (vb): the
// same picture; against one sample per pixel (`none`) it changes some pixels,
// never most of them (none itself: no pixel).
void check_gltf_method(const Method& m, const lab3::SceneView& va, const lab3::SceneView& vb, const ImageF& none, int w,
                       int h) {
    const ImageF x = render_method(m, va.draws, w, h, {0, 0, 0, 1}, CullMode::back);
    const ImageF y = render_method(m, vb.draws, w, h, {0, 0, 0, 1}, CullMode::back);
    CHECK(x == y);
    int changed = 0;
    for (int py = 0; py < h; ++py)
        for (int px_ = 0; px_ < w; ++px_) changed += x.at(px_, py, 0) != none.at(px_, py, 0);
    if (m.kind == MethodKind::none) CHECK(changed == 0);
    else CHECK(changed > 0);
    CHECK(changed < w * h / 2);
}
}  // namespace

TEST_CASE("lab4.aa.renderer.gltf_file_every_method", "[lab04][task:T3][points:1]") {
    // Any glTF scene: a small one (a sphere on a plane, two materials, no
    // camera: flatten_scene frames it) written as a .glb with common's
    // write_glb, loaded back and drawn with every method but FXAA (that one is
    // lab4.aa.fxaa.gltf_file) gives the same pictures as the scene in memory;
    // antialiasing changes some pixels (the edges), never most of them.
    const GltfViews v("sphere_plane.glb");
    for (const Method& m : methods()) {
        if (m.kind == MethodKind::fxaa) continue;
        INFO(m.name);
        check_gltf_method(m, v.memory, v.file, v.none, v.w, v.h);
    }
}

TEST_CASE("lab4.aa.fxaa.gltf_file", "[lab04][task:T4][points:0]") {
    // FXAA's part of lab4.aa.renderer.gltf_file_every_method: the same scene
    // (written to a file of its own), loaded back and drawn with fxaa, gives the
    // same picture as the scene in memory; FXAA changes some pixels (the edges),
    // never most of them.
    const GltfViews v("sphere_plane_fxaa.glb");
    const Method m = find_method("fxaa");
    INFO(m.name);
    check_gltf_method(m, v.memory, v.file, v.none, v.w, v.h);
}

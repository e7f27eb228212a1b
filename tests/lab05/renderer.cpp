// Lab 5 through the renderer (labs/05_visibility/renderer.hpp: Lab 4's sample
// renderer with engine::ZBuffer): llvmpipe's counts on the benchmark scene, order
// independence, per-sample depth with MSAA, the early depth test's saving,
// determinism across thread counts.
#include "support/catch.hpp"

#include <algorithm>
#include <numeric>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "05_visibility/renderer.hpp"
#include "lab05_util.hpp"
#include "rasterlab/procedural.hpp"
#include "support/support.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace lab5test;
using lab3::DrawCall;

namespace {

// The benchmark's camera exactly as its spec states it (gluLookAt,
// gluPerspective), built with GLM in double: independent of Lab 2.
std::vector<DrawCall> benchmark_draws(const Scene& s, int w, int h) {
    const glm::dmat4 view = glm::lookAt(glm::dvec3(0, 1.5, 4), glm::dvec3(0, 0.5, 0), glm::dvec3(0, 1, 0));
    glm::dmat4 proj = glm::perspective(glm::radians(45.0), double(w) / h, 0.1, 100.0);
    // OpenGL's clip z, negated: Lab 2's convention (near → NDC z = +1).
    proj = glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, 1, 0, 0), glm::dvec4(0, 0, -1, 0), glm::dvec4(0, 0, 0, 1)) * proj;
    std::vector<DrawCall> draws;
    for (int node : s.roots) {
        const Node& n = s.nodes[static_cast<std::size_t>(node)];
        if (n.mesh < 0) continue;
        for (const Primitive& p : s.meshes[static_cast<std::size_t>(n.mesh)].primitives) {
            DrawCall d;
            d.positions = p.positions;
            d.indices = p.indices;
            d.mvp = proj * view * glm::dmat4(node_local_matrix_glm(n));
            d.color = draws.empty() ? glm::vec4(1.0f, 0.5f, 0.2f, 1.0f) : glm::vec4(0.2f, 0.7f, 0.3f, 1.0f);
            draws.push_back(d);
        }
    }
    return draws;
}

// Screen-space geometry (x, y in pixels, z = NDC z) as draw calls: one draw per
// triangle, with its own colour.
struct ScreenScene {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
    std::vector<glm::vec4> colors;
    glm::dmat4 mvp{1.0};
    std::vector<DrawCall> draws(const std::vector<int>& order) const {
        std::vector<DrawCall> d;
        for (int i : order) {
            DrawCall c;
            c.positions = positions;
            c.indices = std::span<const std::uint32_t>(indices).subspan(static_cast<std::size_t>(3 * i), 3);
            c.mvp = mvp;
            c.color = colors[static_cast<std::size_t>(i)];
            d.push_back(c);
        }
        return d;
    }
};
ScreenScene screen_scene(const std::vector<STri>& tris, const std::vector<glm::vec4>& colors, int w, int h) {
    ScreenScene s;
    for (const STri& t : tris)
        for (const glm::dvec3& p : t.p) {
            s.indices.push_back(static_cast<std::uint32_t>(s.positions.size()));
            s.positions.emplace_back(p);
        }
    s.colors = colors;
    s.mvp = glm::dmat4(glm::dvec4(2.0 / w, 0, 0, 0), glm::dvec4(0, 2.0 / h, 0, 0), glm::dvec4(0, 0, 1, 0),
                       glm::dvec4(-1, -1, 0, 1));
    return s;
}

std::vector<STri> random_triangles(unsigned seed, int n, int w, int h) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> x(-0.1 * w, 1.1 * w), y(-0.1 * h, 1.1 * h), z(-0.9, 0.9);
    std::vector<STri> tris;
    for (int i = 0; i < n; ++i) {
        STri t{{glm::dvec3(x(rng), y(rng), z(rng)), glm::dvec3(x(rng), y(rng), z(rng)), glm::dvec3(x(rng), y(rng), z(rng))}};
        tris.push_back(t);
    }
    return tris;
}
std::vector<glm::vec4> random_colors(unsigned seed, int n) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> c(0.0f, 1.0f);
    std::vector<glm::vec4> v;
    for (int i = 0; i < n; ++i) v.emplace_back(c(rng), c(rng), c(rng), 1.0f);
    return v;
}

lab4::SampleOptions options(int samples) {
    lab4::SampleOptions o;
    o.cull = CullMode::none;
    if (samples == 4) {
        o.pattern = lab4::msaa4_pattern();
        o.rate = lab4::ShadingRate::per_pixel;
    }
    return o;
}

template <class Depth>
Framebuffer render_with(const std::vector<DrawCall>& draws, int w, int h, int samples, int threads = 1) {
    lab4::SampleRenderer<Depth> r(threads);
    Framebuffer fb(w, h);
    fb.clear({0, 0, 0, 1});
    RunReport report;
    r.render(draws, options(samples), fb, report);
    return fb;
}

}  // namespace

TEST_CASE("lab5.renderer.benchmark_counts_match_llvmpipe", "[lab05][task:T3][points:5]") {
    // llvmpipe (shared/bench/llvmpipe/results.md), 1920x1080, back faces
    // culled, draw order sphere then ground, depth LESS cleared to 1:
    // 1,742,576 fragments rasterized, 1,555,040 pass the depth test and are shaded.
    const Scene scene = make_benchmark_scene();
    const std::vector<DrawCall> draws = benchmark_draws(scene, 1920, 1080);
    REQUIRE(draws.size() == 2);
    lab5::DepthRenderer<> r(2);
    r.depth().count_rejected(true);
    Framebuffer fb(1920, 1080);
    fb.clear({0.2f, 0.3f, 0.4f, 1.0f});
    RunReport report;
    lab4::SampleOptions o;
    o.cull = CullMode::back;
    r.render(draws, o, fb, report);
    lab5::record_early_depth(r, report);
    CHECK(report.count(counters::fragments) == 1555040);
    CHECK(report.count(counters::shader_invocations) == 1555040);
    CHECK(report.count(counters::fragments_rejected_early) == 1742576 - 1555040);
    CHECK(report.count(counters::shader_invocations_late_depth) == 1742576);
}

TEST_CASE("lab5.renderer.order_independent", "[lab05][task:T3][points:5]") {
    // The z-buffer's result does not depend on the submission order: the same
    // picture, bit for bit, for random permutations of 40 interpenetrating
    // triangles — with one sample per pixel and with 4x MSAA (per-sample depth).
    const int w = 160, h = 96, n = 40;
    const ScreenScene sc = screen_scene(random_triangles(77, n, w, h), random_colors(78, n), w, h);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    std::mt19937 rng(79);
    for (int samples : {1, 4}) {
        INFO(samples << " sample(s) per pixel");
        const Framebuffer first = render_with<engine::ZBuffer>(sc.draws(order), w, h, samples);
        // The painter's problem exists here: without depth, order matters.
        std::vector<int> rev(order.rbegin(), order.rend());
        CHECK_FALSE(render_with<lab4::NoDepth>(sc.draws(order), w, h, samples).color() ==
                    render_with<lab4::NoDepth>(sc.draws(rev), w, h, samples).color());
        for (int rep = 0; rep < 8; ++rep) {
            INFO("random order " << rep);
            std::vector<int> p = order;
            std::shuffle(p.begin(), p.end(), rng);
            CHECK(render_with<engine::ZBuffer>(sc.draws(p), w, h, samples).color() == first.color());
        }
    }
}

TEST_CASE("lab5.renderer.threads_bit_identical", "[lab05][task:T3][points:2]") {
    const int w = 300, h = 200, n = 60;
    const ScreenScene sc = screen_scene(random_triangles(81, n, w, h), random_colors(82, n), w, h);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    for (int samples : {1, 4}) {
        INFO(samples << " sample(s) per pixel");
        const Framebuffer a = render_with<engine::ZBuffer>(sc.draws(order), w, h, samples, 1);
        CHECK(render_with<engine::ZBuffer>(sc.draws(order), w, h, samples, 2).color() == a.color());
        CHECK(render_with<engine::ZBuffer>(sc.draws(order), w, h, samples, 7).color() == a.color());
    }
}

TEST_CASE("lab5.renderer.msaa_needs_depth_per_sample", "[lab05][task:T3][points:5]") {
    // A near red triangle, then a far blue quad over the whole screen, 4x MSAA.
    // Exact expectation per pixel: k of its 4 samples inside the red triangle
    // (exact integer test, per sample) → colour (k·red + (4 − k)·blue)/4.
    // Per-sample depth (engine::ZBuffer) gets every pixel right; one depth per pixel
    // (PixelDepth) rejects the blue samples of the red edge pixels, which keep
    // the black clear colour: wrong edges where the two surfaces meet.
    const int w = 64, h = 48;
    const double zr = 1 - 2 * 0.3, zb = 1 - 2 * 0.8;
    const std::vector<STri> tris{
        {{glm::dvec3(8.3, 5.6, zr), glm::dvec3(55.1, 12.7, zr), glm::dvec3(21.9, 41.3, zr)}},
        {{glm::dvec3(-2.3, -2.1, zb), glm::dvec3(66.2, -2.4, zb), glm::dvec3(66.1, 50.3, zb)}},
        {{glm::dvec3(-2.3, -2.1, zb), glm::dvec3(66.1, 50.3, zb), glm::dvec3(-2.2, 50.2, zb)}},
    };
    const glm::vec4 red(1, 0, 0, 1), blue(0, 0, 1, 1);
    const ScreenScene sc = screen_scene(tris, {red, blue, blue}, w, h);
    const std::vector<DrawCall> draws = sc.draws({0, 1, 2});
    const Framebuffer per_sample = render_with<engine::ZBuffer>(draws, w, h, 4);
    const Framebuffer per_pixel = render_with<lab5::PixelDepth>(draws, w, h, 4);
    const lab4::SamplePattern pat = lab4::msaa4_pattern();
    const auto v = snapped(tris[0]);
    long long edge = 0, wrong_sample = 0, wrong_pixel = 0;
    // For the grader's image report (advice only): the expected picture, and the same
    // with the mistake "MSAA black edges" injected — the samples of an edge pixel that
    // the red triangle does not cover keep the black clear colour instead of blue.
    ImageF expected_image(w, h, 4), black_edges(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            int k = 0;
            for (int s = 0; s < 4; ++s) {
                const FixedVec2 o = pat.offset[static_cast<std::size_t>(s)];
                const std::array<FixedVec2, 3> shifted{FixedVec2{v[0].x - o.x, v[0].y - o.y}, FixedVec2{v[1].x - o.x, v[1].y - o.y},
                                                       FixedVec2{v[2].x - o.x, v[2].y - o.y}};
                k += lab3test::reference_inside(shifted, x, y);
            }
            edge += k > 0 && k < 4;
            const glm::vec4 expected = (static_cast<float>(k) * red + static_cast<float>(4 - k) * blue) / 4.0f;
            const glm::vec4 black_edge =
                k > 0 && k < 4 ? (static_cast<float>(k) * red + static_cast<float>(4 - k) * glm::vec4(0, 0, 0, 1)) / 4.0f
                               : expected;
            for (int c = 0; c < 4; ++c) {
                expected_image.pixel(x, y)[c] = expected[c];
                black_edges.pixel(x, y)[c] = black_edge[c];
            }
            auto differs = [&](const Framebuffer& fb) {
                const float* p = fb.color().pixel(x, y);
                for (int c = 0; c < 4; ++c)
                    if (std::abs(p[c] - expected[c]) > 1e-6f) return true;
                return false;
            };
            wrong_sample += differs(per_sample);
            wrong_pixel += differs(per_pixel);
        }
    INFO("edge pixels " << edge << ", wrong with per-sample depth " << wrong_sample << ", with per-pixel depth "
                        << wrong_pixel);
    CHECK(edge > 40);
    CHECK(wrong_sample == 0);
    CHECK(wrong_pixel > edge / 4);
    if (wrong_sample != 0 && !test::image_report_dir().empty()) {
        test::offer_mistake_variant("msaa_black_edges", black_edges);
        ImageF clear_only(w, h, 4);  // the depth test inverted: nothing passes, the clear colour stays
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) clear_only.pixel(x, y)[3] = 1.0f;
        test::offer_mistake_variant("depth_nothing_passes", clear_only);
        test::ImageReport rep;
        rep.label = "4x MSAA, red triangle in front of a blue quad";
        rep.metric = "pixels wrong (per-sample depth)";
        rep.value = static_cast<double>(wrong_sample);
        rep.threshold = 1e-6;
        rep.summary = std::to_string(wrong_sample) + " pixels differ from (k·red + (4 − k)·blue)/4";
        test::write_image_report(rep, per_sample.color(), expected_image);
    }
}

TEST_CASE("lab5.renderer.early_depth_test_saving", "[lab05][task:T3][points:3]") {
    // The early depth test skips shading the fragments that fail. Drawn front
    // to back (sphere, then the ground behind it) it skips every hidden ground
    // fragment; drawn back to front it skips nothing — and the picture is the
    // same either way (order independence on the real scene).
    const int w = 480, h = 270;
    const Scene scene = make_benchmark_scene();
    std::vector<DrawCall> draws = benchmark_draws(scene, w, h);
    REQUIRE(draws.size() == 2);
    lab4::SampleOptions o;
    o.cull = CullMode::back;
    // Without depth: every rasterized fragment is shaded.
    lab4::SampleRenderer<lab4::NoDepth> flat(1);
    Framebuffer f0(w, h);
    RunReport r0;
    flat.render(draws, o, f0, r0);
    const long long rasterized = r0.count(counters::fragments);
    Framebuffer images[2];
    long long rejected[2], shaded[2];
    for (int pass = 0; pass < 2; ++pass) {
        INFO((pass == 0 ? "sphere drawn first" : "ground drawn first"));
        if (pass == 1) std::swap(draws[0], draws[1]);  // ground first
        lab5::DepthRenderer<> r(2);
        r.depth().count_rejected(true);
        images[pass] = Framebuffer(w, h);
        images[pass].clear({0.2f, 0.3f, 0.4f, 1.0f});
        RunReport report;
        r.render(draws, o, images[pass], report);
        shaded[pass] = report.count(counters::shader_invocations);
        rejected[pass] = r.depth().rejected();
        CHECK(shaded[pass] + rejected[pass] == rasterized);
    }
    CHECK(rejected[0] > rasterized / 20);  // the ground behind the sphere
    CHECK(rejected[1] == 0);
    CHECK(images[0].color() == images[1].color());
}

TEST_CASE("lab5.renderer.late_depth_test_same_picture_more_shading", "[lab05][task:T3][points:0]") {
    // The option early_depth_test = false shades every covered fragment and
    // tests afterwards: the picture must not change, and the shader runs
    // exactly (rasterized) times instead of (passing) times.
    const int w = 480, h = 270;
    const Scene scene = make_benchmark_scene();
    const std::vector<DrawCall> draws = benchmark_draws(scene, w, h);
    Framebuffer images[2];
    long long shaded[2], passed[2];
    for (int late = 0; late < 2; ++late) {
        lab4::SampleOptions o;
        o.cull = CullMode::back;
        o.early_depth_test = late == 0;
        lab5::DepthRenderer<> r(2);
        images[late] = Framebuffer(w, h);
        images[late].clear({0.2f, 0.3f, 0.4f, 1.0f});
        RunReport report;
        r.render(draws, o, images[late], report);
        shaded[late] = report.count(counters::shader_invocations);
        passed[late] = report.count(counters::fragments);
    }
    lab4::SampleRenderer<lab4::NoDepth> flat(1);
    Framebuffer f0(w, h);
    RunReport r0;
    lab4::SampleOptions o0;
    o0.cull = CullMode::back;
    flat.render(draws, o0, f0, r0);
    CHECK(images[0].color() == images[1].color());
    CHECK(passed[0] == passed[1]);
    CHECK(shaded[0] == passed[0]);
    CHECK(shaded[1] == r0.count(counters::fragments));  // every rasterized fragment
    CHECK(shaded[1] > shaded[0]);
    // More than one sample with the late test is refused, with a clear error.
    lab4::SampleOptions bad;
    bad.pattern = lab4::msaa4_pattern();
    bad.early_depth_test = false;
    lab5::DepthRenderer<> r(1);
    RunReport rep;
    CHECK_THROWS_AS(r.render(draws, bad, images[0], rep), rasterlab::InputError);
}

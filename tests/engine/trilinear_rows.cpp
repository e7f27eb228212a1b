// The fast RGBA8 trilinear lookup (labs/07_textures/trilinear_rows.hpp,
// renderer glue for ./lab bench, not a student task: 0 points) against the
// lesson's reference, sample_trilinear + mip_level (Lab7.T7b, T9) on float
// chains. Stated tolerances: 1e-5 per channel on a chain of exact byte values
// (the same texels), 0.5/255 + 1e-4 against build_mipmap's unrounded chain;
// the LOD within 1e-5 of mip_level.
#include "support/catch.hpp"

#include <limits>
#include <random>

#include "rasterlab/engine/fast/blinn_phong_rows.hpp"
#include "rasterlab/engine/fast/trilinear_rows.hpp"
#include "07_textures/texture_shader.hpp"
#include "../lab07/lab07_util.hpp"
#include "rasterlab/procedural.hpp"

using namespace lab7test;
using namespace rasterlab::engine::fast;

namespace {
// A random texture whose texels are exact byte values.
ImageF byte_texture(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> b(0, 255);
    ImageF t(w, h, 4);
    for (float& v : t.storage()) v = static_cast<float>(b(rng)) / 255.0f;
    return t;
}
double max_diff(const glm::vec3& a, const Texel& b) {
    return std::max({std::abs(double(a.x) - b.x), std::abs(double(a.y) - b.y), std::abs(double(a.z) - b.z)});
}
}  // namespace

TEST_CASE("engine.fast.trilinear.trilinear_matches_reference", "[engine]") {
    const ImageF level0 = byte_texture(64, 32, 77);
    const MipChain chain = build_mipmap(level0);  // the lesson's chain (float, unrounded)
    const Rgba8MipChain fast = Rgba8MipChain::from_chain(chain);
    REQUIRE(fast.count() == chain.count());
    const MipChain bytes = fast.as_mip_chain();  // the same texels as the fast chain, as floats
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> U(-3.0f, 3.0f), L(-1.5f, 8.0f);
    double worst_same = 0, worst_float = 0;
    const float lambdas[] = {-2.0f, 0.0f, 0.25f, 1.0f, 2.5f, 5.999f, 6.0f, 40.0f,
                             std::numeric_limits<float>::quiet_NaN()};
    for (int i = 0; i < 4000; ++i) {
        const float u = U(rng), v = U(rng);
        const float lam = i < 9 * 50 ? lambdas[i % 9] : L(rng);
        const glm::vec3 got = fast.trilinear(u, v, lam);
        worst_same = std::max(worst_same, max_diff(got, sample_trilinear(bytes, {u, v}, lam)));
        worst_float = std::max(worst_float, max_diff(got, sample_trilinear(chain, {u, v}, lam)));
    }
    INFO("same texels: " << worst_same << ", against the float chain: " << worst_float);
    CHECK(worst_same <= 1e-5);
    CHECK(worst_float <= 0.5 / 255 + 1e-4);
    // Non-finite and huge uv read as 0 (Lab7.T2: wrap_uv's rule), as the reference does.
    for (const float bad : {std::numeric_limits<float>::infinity(), std::numeric_limits<float>::quiet_NaN(), 3e7f})
        CHECK(max_diff(fast.trilinear(bad, 0.3f, 1.5f), sample_trilinear(bytes, {double(bad), 0.3}, 1.5)) <= 1e-4);
}

TEST_CASE("engine.fast.trilinear.lod_matches_mip_level", "[engine]") {
    const Rgba8MipChain fast = Rgba8MipChain::from_chain(build_mipmap(byte_texture(64, 32, 3)));
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> E(-12.0f, 2.0f), S(-1.0f, 1.0f);
    double worst = 0;
    for (int i = 0; i < 2000; ++i) {
        UvDerivatives d;
        const float k = std::exp2(E(rng));
        d.dx = {k * S(rng), k * S(rng)};
        d.dy = {k * S(rng), k * S(rng)};
        const double want = mip_level(d, 64, 32);
        const float got = fast.lod(float(d.dx.x), float(d.dx.y), float(d.dy.x), float(d.dy.y));
        worst = std::max(worst, std::abs(got - want));
    }
    INFO("worst |λ − mip_level| " << worst);
    CHECK(worst <= 1e-5);
    CHECK(fast.lod(0, 0, 0, 0) == float(mip_level(UvDerivatives{}, 64, 32)));  // kLodMin
    const float inf = std::numeric_limits<float>::infinity();
    CHECK(fast.lod(inf, 0, 0, 0) == float(mip_level(UvDerivatives{{inf, 0.0}, {0.0, 0.0}}, 64, 32)));  // kLodMax
}

TEST_CASE("engine.fast.trilinear.box_rounded_chain", "[engine]") {
    // The benchmark's CPU chain, (p00 + p10 + p01 + p11 + 2) >> 2, on a 16² checker
    // of 2-texel cells: level 1 is the 1-texel checker (exact, as build_mipmap's
    // level 1), level 2 and up are the rounded mean of A and B.
    const Image8 img = make_checker_image(16, 2);
    ImageF f(16, 16, 4);
    for (int t = 0; t < 16; ++t)
        for (int s = 0; s < 16; ++s)
            for (int c = 0; c < 4; ++c) f.pixel(s, t)[c] = img.pixel(s, t)[c] / 255.0f;
    const MipChain ref = build_mipmap(f);
    const Rgba8MipChain c = Rgba8MipChain::box_rounded(img);
    REQUIRE(c.count() == 5);
    REQUIRE(ref.count() == 5);
    const ImageF l1 = c.level_image(1);
    for (int t = 0; t < 8; ++t)
        for (int s = 0; s < 8; ++s)
            for (int ch = 0; ch < 4; ++ch) CHECK(l1.pixel(s, t)[ch] == Approx(ref.levels[1].pixel(s, t)[ch]).margin(1e-6));
    // (235+50+50+235+2)>>2 = 143, (235+90+90+235+2)>>2 = 163, (235+200+200+235+2)>>2 = 218.
    for (int k = 2; k < 5; ++k) {
        const Rgba8MipChain::Level& l = c.level(k);
        for (const std::uint32_t x : l.texels) CHECK(x == (143u | 163u << 8 | 218u << 16 | 255u << 24));
    }
    CHECK_THROWS_AS(Rgba8MipChain::box_rounded(Image8(12, 16, 4)), InputError);
}

TEST_CASE("engine.fast.trilinear.textured_plane_matches_texture_shader", "[engine]") {
    // A tilted textured plane under perspective: the fast Blinn-Phong shader with
    // only a diffuse term of E = 1 along the normal returns its albedo, the
    // trilinear texel; the reference is Lab 7's TextureShader (analytic
    // derivatives, FilteredTexture "trilinear" on the same level 0).
    const ImageF level0 = byte_texture(64, 64, 5);
    const FilteredTexture ref_tex(level0, find_filter("trilinear"));
    const Rgba8MipChain fast_tex = Rgba8MipChain::from_chain(ref_tex.chain());
    const std::vector<glm::vec3> pos{{-2, 0, -6}, {2, 0, -6}, {2, 0, 0}, {-2, 0, 0}};
    const std::vector<glm::vec3> nrm(4, glm::vec3(0, 1, 0));
    const std::vector<glm::vec2> uv{{0, 0}, {3, 0}, {3, 5}, {0, 5}};
    const std::vector<std::uint32_t> idx{0, 2, 1, 0, 3, 2};
    lab3::DrawCall call;
    call.positions = pos;
    call.indices = idx;
    call.mvp = glm::dmat4(glm::perspective(0.9, 1.0, 0.1, 100.0) *
                          glm::lookAt(glm::dvec3(0, 1, 1.5), glm::dvec3(0, 0, -3), glm::dvec3(0, 1, 0)));
    const std::vector<lab3::DrawCall> calls{call};
    lab6::Uniforms u;
    u.frequency = lab6::ShadingFrequency::phong;
    u.material.k_a = glm::vec3(0.0f);
    u.material.k_d = glm::vec3(1.0f);
    u.material.k_s = glm::vec3(0.0f);
    lab6::PunctualLight sun;
    sun.type = Light::Type::directional;
    sun.direction = {0, -1, 0};
    u.lights = {sun};
    lab6::LitDraw ld;
    ld.indices = idx;
    ld.uniforms = u;
    for (int k = 0; k < 4; ++k) ld.vertices.push_back({glm::vec4(0.0f), pos[k], nrm[k], glm::vec3(0.0f)});
    const std::vector<lab6::LitDraw> lit{ld};
    const std::vector<Rgba8TexturedDraw> fd{{uv, &fast_tex, glm::vec4(1.0f)}};
    const engine::fast::BlinnPhongRows<TrilinearAlbedo> fast(lit, lab6::ToneMap::clamp, TrilinearAlbedo{fd});
    const std::vector<TexturedDraw> td{{uv, &ref_tex, glm::vec4(1.0f)}};
    TextureShader ref;
    ref.draws = td;
    lab4::SampleOptions o;
    o.cull = CullMode::none;
    auto draw = [&](const auto& shader) {
        lab4::SampleRenderer<lab4::NoDepth, std::decay_t<decltype(shader)>> r(2);
        Framebuffer fb(80, 64);
        fb.clear({0, 0, 0, 0});
        RunReport report;
        r.render(calls, o, fb, report, shader);
        return fb.color();
    };
    const ImageF a = draw(ref), b = draw(fast);
    double worst = 0;
    long covered = 0;
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 80; ++x) {
            if (a.pixel(x, y)[3] == 0.0f) continue;
            ++covered;
            for (int c = 0; c < 3; ++c) worst = std::max(worst, double(std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c])));
        }
    INFO("covered " << covered << ", worst " << worst);
    CHECK(covered > 1500);
    CHECK(worst <= 0.5 / 255 + 1e-3);  // byte rounding of the chain + float vs double uv and λ
}

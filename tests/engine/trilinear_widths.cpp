// Lab 7's fast trilinear albedo at its two widths (labs/07_textures/trilinear_rows.hpp:
// 8 lanes with AVX2 and gathers, 4 with SSE2) gives the same picture BIT FOR BIT
// through engine::fast::BlinnPhongRows. Renderer glue for ./lab bench, not a
// student task: 0 points. Expected values: the 4-lane path (its agreement with
// the lesson's reference is tests/engine/trilinear_rows.cpp's business). Also: the packed
// rows (shade_rows: the pixels of all rows of a triangle in a tile packed into
// the lanes) give the same bits as one row at a time, at both widths.
#include "support/catch.hpp"

#include <cstring>

#include "rasterlab/engine/fast/blinn_phong_rows.hpp"
#include "rasterlab/engine/fast/trilinear_rows.hpp"
#include "../lab07/lab07_util.hpp"
#include "support/row_by_row.hpp"

using namespace rasterlab;
using namespace rasterlab::lab7;
using namespace rasterlab::engine::fast;

TEST_CASE("engine.fast.trilinear.widths_and_packed_rows_bit_for_bit", "[engine]") {
    // A tilted plane running toward the horizon (every mip level, level
    // changes inside 8-pixel groups) and repeat far outside [0, 1].
    Image8 level0(64, 64, 4);
    for (int t = 0; t < 64; ++t)
        for (int s = 0; s < 64; ++s)
            for (int c = 0; c < 4; ++c)
                level0.pixel(s, t)[c] = static_cast<std::uint8_t>((s * 37 + t * 91 + c * 53 + ((s ^ t) & 8) * 9) & 0xff);
    const Rgba8MipChain tex = Rgba8MipChain::box_rounded(level0);
    const std::vector<glm::vec3> pos{{-4, 0, -30}, {4, 0, -30}, {4, 0, 0}, {-4, 0, 0}};
    const std::vector<glm::vec3> nrm(4, glm::vec3(0, 1, 0));
    const std::vector<glm::vec2> uv{{-3, -2}, {9, -2}, {9, 40}, {-3, 40}};
    const std::vector<std::uint32_t> idx{0, 2, 1, 0, 3, 2};
    lab3::DrawCall call;
    call.positions = pos;
    call.indices = idx;
    call.mvp = glm::dmat4(glm::perspective(0.9, 1.3, 0.1, 100.0) *
                          glm::lookAt(glm::dvec3(0.2, 1, 1.5), glm::dvec3(0, 0, -3), glm::dvec3(0, 1, 0)));
    const std::vector<lab3::DrawCall> calls{call};
    lab6::Uniforms u;
    u.frequency = lab6::ShadingFrequency::phong;
    u.eye = {0.2f, 1.0f, 1.5f};
    u.material.k_a = glm::vec3(0.05f);
    u.material.k_d = glm::vec3(0.7f);
    u.material.k_s = glm::vec3(0.4f);
    u.material.p = 64.0f;
    lab6::PunctualLight sun;
    sun.type = Light::Type::directional;
    sun.direction = {0.2f, -1.0f, -0.3f};
    u.lights = {sun};
    lab6::LitDraw ld;
    ld.indices = idx;
    ld.uniforms = u;
    for (int k = 0; k < 4; ++k) ld.vertices.push_back({glm::vec4(0.0f), pos[k], nrm[k], glm::vec3(0.0f)});
    const std::vector<lab6::LitDraw> lit{ld};
    const std::vector<Rgba8TexturedDraw> fd{{uv, &tex, glm::vec4(1.0f)}};
    using Shader = engine::fast::BlinnPhongRows<TrilinearAlbedo>;
    Shader wide(lit, lab6::ToneMap::clamp, TrilinearAlbedo{fd}), narrow(lit, lab6::ToneMap::clamp, TrilinearAlbedo{fd});
    narrow.use_avx2(false);
    REQUIRE_FALSE(narrow.use_avx2());
    if (!rasterlab::engine::fast::lanes8::available()) {
        WARN("this CPU (or RASTERLAB_SIMD=sse2) has no AVX2 path: only the 4-lane one runs");
        CHECK_FALSE(wide.use_avx2());
        return;
    }
    REQUIRE(wide.use_avx2());
    lab4::SampleOptions o;
    o.cull = CullMode::none;
    auto draw = [&](const auto& shader, int threads) {
        lab4::SampleRenderer<lab4::NoDepth, std::decay_t<decltype(shader)>> r(threads);
        Framebuffer fb(150, 110);
        fb.clear({0, 0, 0, 0});
        RunReport report;
        r.render(calls, o, fb, report, shader);
        return fb.color();
    };
    const ImageF a = draw(narrow, 1), b = draw(wide, 2);
    long covered = 0;
    for (std::size_t i = 3; i < a.size(); i += 4) covered += a.storage()[i] != 0.0f;
    INFO("covered pixels " << covered);
    CHECK(covered > 5000);  // the plane is there
    REQUIRE(a.size() == b.size());
    CHECK(std::memcmp(a.storage().data(), b.storage().data(), a.size() * sizeof(float)) == 0);
    const ImageF c = draw(testing::RowByRow<Shader>{&narrow}, 1), d = draw(testing::RowByRow<Shader>{&wide}, 2);
    CHECK(std::memcmp(a.storage().data(), c.storage().data(), a.size() * sizeof(float)) == 0);
    CHECK(std::memcmp(b.storage().data(), d.storage().data(), b.size() * sizeof(float)) == 0);
}

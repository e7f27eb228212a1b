// Also: its packed rows (shade_rows: the pixels of all rows of a triangle in
// a tile packed into the lanes) give the same bits as row by row.
// The fast Blinn-Phong row shader's two widths (labs/06_shading/lanes.hpp:
// 8 lanes with AVX2, 4 with SSE2) give the same picture BIT FOR BIT: the same
// operations per lane in the same order, no FMA. Renderer glue for ./lab bench,
// not a student task: 0 points. Expected values: the 4-lane path, whose agreement
// with the lesson's reference is tests/engine/blinn_phong_rows.cpp's business.
#include "support/catch.hpp"

#include <cstring>

#include "rasterlab/engine/fast/blinn_phong_rows.hpp"
#include "../lab06/lab06_util.hpp"
#include "rasterlab/procedural.hpp"
#include "support/row_by_row.hpp"

using namespace lab6test;
using namespace rasterlab::engine::fast;

namespace {
// A UV sphere seen from outside, back faces drawn too (culling off), on a
// frame with partial tiles; every pixel's RGBA as stored.
template <class Shader>
ImageF draw_sphere(const Shader& shader, const lab4::SampleOptions& o, int threads) {
    const Mesh m = make_uv_sphere(40, 20, 1.0f, {0.0f, 1.0f, 0.0f});
    const Primitive& p = m.primitives[0];
    lab3::DrawCall call;
    call.positions = p.positions;
    call.indices = p.indices;
    call.mvp = glm::dmat4(glm::perspective(0.9, 1.3, 0.1, 100.0) *
                          glm::lookAt(glm::dvec3(0.3, 1.4, 3.2), glm::dvec3(0, 0.8, 0), glm::dvec3(0, 1, 0)));
    const std::vector<lab3::DrawCall> calls{call};
    lab4::SampleRenderer<lab4::NoDepth, Shader> r(threads);
    Framebuffer fb(150, 115);
    fb.clear({0.2f, 0.3f, 0.4f, 1.0f});
    RunReport report;
    r.render(calls, o, fb, report, shader);
    return fb.color();
}

bool same_bits(const ImageF& a, const ImageF& b) {
    return a.size() == b.size() && std::memcmp(a.storage().data(), b.storage().data(), a.size() * sizeof(float)) == 0;
}
}  // namespace

TEST_CASE("engine.fast.blinn_phong.widths_and_packed_rows_bit_for_bit", "[engine]") {
    const Mesh m = make_uv_sphere(40, 20, 1.0f, {0.0f, 1.0f, 0.0f});
    const Primitive& p = m.primitives[0];
    static_assert(requires(const BlinnPhongRows<>& s) { s.shade_rows({}, 0, 0, nullptr, 0, nullptr, 0); },
                  "the renderer takes the packed path");
    // Every branch of the kernel: point light with and without range, a
    // directional light, p a power of two (squarings), another integer
    // (square-and-multiply) and a fraction (std::pow), clamp and Reinhard,
    // single- and double-sided (back faces shaded with −n).
    struct Case {
        float p;
        bool range, directional, double_sided;
        ToneMap tone;
    };
    const Case cases[] = {{64.0f, false, false, false, ToneMap::clamp},
                          {17.0f, true, true, true, ToneMap::reinhard},
                          {7.5f, false, true, false, ToneMap::clamp}};
    lab4::SampleOptions one;
    one.cull = CullMode::none;
    lab4::SampleOptions msaa = one;
    msaa.pattern = lab4::msaa4_pattern();
    msaa.rate = lab4::ShadingRate::per_pixel;
    for (const Case& c : cases) {
        Uniforms u;
        u.frequency = ShadingFrequency::phong;
        u.eye = {0.3f, 1.4f, 3.2f};
        u.ambient = glm::vec3(1.0f);
        PunctualLight pl = point_light({3.0f, 5.0f, 2.0f}, 30.0f, {1.0f, 0.9f, 0.8f});
        if (c.range) pl.range = 7.0f;
        u.lights = {pl};
        if (c.directional) u.lights.push_back(directional_light(unit(-0.3f, -1.0f, 0.2f), 1.5f));
        u.material.k_a = glm::vec3(0.05f);
        u.material.k_d = {0.7f, 0.6f, 0.5f};
        u.material.k_s = glm::vec3(0.4f);
        u.material.p = c.p;
        u.double_sided = c.double_sided;
        const std::vector<LitDraw> lit{vertex_stage(p.positions, p.normals, p.indices, u)};
        BlinnPhongRows<> wide(lit, c.tone), narrow(lit, c.tone);
        narrow.use_avx2(false);
        REQUIRE_FALSE(narrow.use_avx2());
        if (!lanes8::available()) {
            WARN("this CPU (or RASTERLAB_SIMD=sse2) has no AVX2 path: only the 4-lane one runs");
            CHECK_FALSE(wide.use_avx2());
            continue;
        }
        REQUIRE(wide.use_avx2());
        for (const lab4::SampleOptions* o : {&one, &msaa}) {
            const ImageF a = draw_sphere(narrow, *o, 1), b = draw_sphere(wide, *o, 2);
            long shaded = 0;
            for (std::size_t i = 0; i < a.size(); i += 4) shaded += a.storage()[i] != 0.2f;
            INFO("p " << c.p << ", samples " << o->pattern.count << ", shaded pixels " << shaded);
            CHECK(shaded > 3000);  // the sphere is there
            CHECK(same_bits(a, b));
            // Packed rows against one row at a time, at both widths.
            const ImageF rows_narrow = draw_sphere(rasterlab::testing::RowByRow<BlinnPhongRows<>>{&narrow}, *o, 1);
            const ImageF rows_wide = draw_sphere(rasterlab::testing::RowByRow<BlinnPhongRows<>>{&wide}, *o, 2);
            CHECK(same_bits(a, rows_narrow));
            CHECK(same_bits(b, rows_wide));
        }
    }
}

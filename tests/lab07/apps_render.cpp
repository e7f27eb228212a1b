// Lab 7 part 2 — the texture applications in the renderer (surface_shader.hpp).
// Expected images come from construction: a square texture of the image's size
// mapped onto a quad that fills the screen exactly, so every pixel centre lands
// on a texel centre and must return that texel (any correct filter does).
#include "support/catch.hpp"

#include <cmath>

#include "07_textures/surface_shader.hpp"
#include "lab07_util.hpp"
#include "rasterlab/framebuffer.hpp"
#include "rasterlab/procedural.hpp"
#include "support/support.hpp"

using namespace lab7test;

namespace {

// The plane y = 0, x, z ∈ [−1, 1], seen from above: clip = (x, −z, 0, 1).
ImageF render_plane(const Primitive& pr, std::span<const glm::vec2> uvs, const ImageF& tex, int W) {
    glm::dmat4 mvp(0.0);
    mvp[0][0] = 1.0;   // x → clip x
    mvp[2][1] = -1.0;  // z → clip y (−z up)
    mvp[3][3] = 1.0;
    lab3::DrawCall d;
    d.positions = pr.positions;
    d.indices = pr.indices;
    d.mvp = mvp;
    SurfaceDraw sd;
    sd.indices = pr.indices;
    sd.world_positions = pr.positions;
    sd.world_normals = pr.normals;
    sd.uvs = uvs;
    sd.base_color = &tex;
    sd.material.k_a = lab6::Color(1.0f);
    sd.material.k_d = lab6::Color(0.0f);
    SurfaceShader shader;
    shader.draws = std::span<const SurfaceDraw>(&sd, 1);
    shader.eye = glm::vec3(0, 5, 0);
    shader.ambient = lab6::Color(1.0f);
    lab4::SampleRenderer<lab4::NoDepth, SurfaceShader> r(1);
    Framebuffer fb(W, W);
    fb.clear(glm::vec4(0, 0, 0, 1));
    RunReport report;
    lab4::SampleOptions o;
    o.rate = lab4::ShadingRate::per_pixel;
    r.render(std::span<const lab3::DrawCall>(&d, 1), o, fb, report, shader);
    return fb.color();
}

}  // namespace

TEST_CASE("lab7.apps.textured_quad_texel_exact", "[lab07][task:T4][points:1]") {
    const int W = 64;
    const ImageF tex = random_texture(W, W, 77);
    Mesh plane = make_plane(1.0f, 1, 0.5f);
    Primitive& pr = plane.primitives[0];
    for (glm::vec2& uv : pr.uvs) uv += glm::vec2(0.5f);  // uv = (x/2 + ½, z/2 + ½)
    // Pixel (px, py): x = 2(px+½)/W − 1, z = −(2(py+½)/W − 1) → uv = ((px+½)/W, 1 − (py+½)/W):
    // the centre of texel (px, W − 1 − py).
    ImageF expected(W, W, 4, 1.0f);
    for (int y = 0; y < W; ++y)
        for (int x = 0; x < W; ++x)
            for (int c = 0; c < 3; ++c) expected.pixel(x, y)[c] = tex.pixel(x, W - 1 - y)[c];
    const ImageF actual = render_plane(pr, pr.uvs, tex, W);
    std::vector<glm::vec2> swapped(pr.uvs.begin(), pr.uvs.end());
    for (glm::vec2& uv : swapped) std::swap(uv.x, uv.y);
    offer_mistake_variant("uv_swapped", render_plane(pr, swapped, tex, W));
    REQUIRE_IMAGES_MATCH(actual, expected, 1e-5f, 0.0);
}

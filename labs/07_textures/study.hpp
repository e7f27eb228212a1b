#pragma once
// Lab 7's filter study (read it; you do not edit it): the scenes, the
// supersampled reference, and the error of each filter against it. Used by
// figures_study.cpp and the tests.
//
// Scenes (one textured triangle mesh each, back faces culled, no depth buffer
// needed: a plane, or a convex sphere, never overlaps itself on screen):
//   checker-plane  a 100 × 100 ground plane to the horizon, the benchmark's
//                  checker colours (256² texture, 32-texel cells), camera 1 unit up
//   checker-plane-45  the same, the camera turned 45° (diagonal footprints)
//   sphere         a UV sphere (96 × 48) with a 512² checker (16-texel cells)
//   photo-plane    the CC0 photograph common/assets/coffee_300x200.png (a
//                  300 × 200 texture: odd and non-square mip sizes) repeated
//                  on a plane seen at a grazing angle (camera 0.35 units up);
//                  a procedural texture stands in when the file is missing
//                  (Scene7::texture_source says which)
// Reference: per pixel 16 × 16 = 256 samples on a regular grid, each the
// NEAREST texel of level 0 at the sample's perspective-correct uv (the
// texture as a piecewise-constant, box-reconstructed function), averaged with
// a box over the pixel. Error: RMSE of linear RGB over the pixels that the
// mesh covers completely (all 256 samples), so silhouettes — aliasing of
// geometry, Lab 4's subject — are not counted. The reference itself still
// aliases where one pixel covers more than ~16 × 16 texels (the last rows
// below the horizon).
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "02_viewing/viewing.hpp"
#include "04_antialiasing/sample_draw.hpp"
#include "07_textures/texture_shader.hpp"
#include "rasterlab/assets.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/procedural.hpp"

namespace rasterlab::lab7::study {

struct Scene7 {
    std::string name, texture_source;
    Mesh mesh;  // one primitive, with uvs
    ImageF texture;  // linear RGBA level 0
    WrapMode wrap{};
    glm::dmat4 mvp{1.0};
    int width = 0, height = 0;
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};

    lab3::DrawCall draw() const {
        lab3::DrawCall d;
        d.positions = mesh.primitives[0].positions;
        d.indices = mesh.primitives[0].indices;
        d.mvp = mvp;
        d.color = glm::vec4(1.0f);
        return d;
    }
};

inline glm::dmat4 camera(glm::vec3 eye, glm::vec3 target, float fovy_deg, int w, int h, float far_dist) {
    const glm::mat4 v = lab2::view_matrix(eye, target - eye, glm::vec3(0, 1, 0));
    const glm::mat4 p = lab2::m_clip(glm::radians(fovy_deg), static_cast<float>(w) / h, -0.05f, -far_dist);
    return glm::dmat4(p) * glm::dmat4(v);
}

inline Scene7 checker_plane(int w, int h) {
    Scene7 s;
    s.name = "checker-plane";
    s.texture_source = "procedural checker 256x256, 32-texel cells";
    s.mesh = make_plane(50.0f, 16, 0.5f);
    s.texture = texture_from_srgb8(make_checker_image(256, 32));
    s.width = w;
    s.height = h;
    s.mvp = camera({0.0f, 1.0f, 0.0f}, {0.0f, 0.55f, -4.0f}, 60.0f, w, h, 200.0f);
    return s;
}

// The same plane seen along a diagonal of the texture (the camera turned 45°):
// the footprints are no longer aligned with the texture's axes.
inline Scene7 checker_plane_45(int w, int h) {
    Scene7 s = checker_plane(w, h);
    s.name = "checker-plane-45";
    s.mvp = camera({0.0f, 1.0f, 0.0f}, {-2.828f, 0.55f, -2.828f}, 60.0f, w, h, 200.0f);
    return s;
}

inline Scene7 textured_sphere(int w, int h) {
    Scene7 s;
    s.name = "sphere";
    s.texture_source = "procedural checker 512x512, 16-texel cells";
    s.mesh.primitives.push_back(make_uv_sphere(96, 48, 1.0f).primitives[0]);
    s.texture = texture_from_srgb8(make_checker_image(512, 16));
    s.width = w;
    s.height = h;
    s.mvp = camera({0.0f, 0.9f, 2.4f}, {0.0f, 0.0f, 0.0f}, 50.0f, w, h, 20.0f);
    return s;
}

inline std::filesystem::path photo_path() { return assets_dir() / "coffee_300x200.png"; }

inline Scene7 photo_plane(int w, int h) {
    Scene7 s;
    s.name = "photo-plane";
    if (std::filesystem::exists(photo_path())) {
        s.texture = texture_from_srgb8(read_image8(photo_path()));
        s.texture_source = "photo common/assets/coffee_300x200.png (CC0, see common/assets/LICENSES)";
    } else {
        Image8 c = make_checker_image(300, 10);  // stand-in of the same size
        s.texture = texture_from_srgb8(c);
        s.texture_source = "procedural stand-in (photo asset missing)";
    }
    s.mesh = make_plane(20.0f, 8, 1.0f);
    s.width = w;
    s.height = h;
    s.mvp = camera({0.0f, 0.35f, 0.0f}, {0.0f, 0.2f, -4.0f}, 60.0f, w, h, 100.0f);
    return s;
}

// Renders a scene with one prepared texture: one sample per pixel, shaded at
// the centre, perspective-correct unless told otherwise.
class FilterRenderer {
public:
    explicit FilterRenderer(int threads = 1) : renderer_(threads) {}

    const ImageF& render(const Scene7& scene, const FilteredTexture& tex, RunReport& report,
                         Interpolation mode = Interpolation::perspective) {
        if (fb_.width() != scene.width || fb_.height() != scene.height) fb_ = Framebuffer(scene.width, scene.height);
        fb_.clear(scene.background);
        const lab3::DrawCall d = scene.draw();
        const TexturedDraw td{scene.mesh.primitives[0].uvs, &tex, glm::vec4(1.0f)};
        TextureShader shader;
        shader.draws = std::span<const TexturedDraw>(&td, 1);
        shader.interpolation = mode;
        lab4::SampleOptions o;
        o.cull = CullMode::back;
        o.rate = lab4::ShadingRate::per_pixel;
        renderer_.render(std::span<const lab3::DrawCall>(&d, 1), o, fb_, report, shader);
        return fb_.color();
    }

private:
    lab4::SampleRenderer<lab4::NoDepth, TextureShader> renderer_;
    Framebuffer fb_;
};

struct Reference {
    ImageF image;     // RGBA, the 256-sample box average
    ImageF coverage;  // 1 channel: covered fraction of the 256 samples
};

// The 16 × 16 samples split into 16 passes of 16 (the renderer's maximum):
// pass (kx, ky) holds the grid points (4i + kx, 4j + ky), i, j = 0..3, each at
// offset (16m + 8 − 128)/256 px from the centre.
inline lab4::SamplePattern reference_pass(int kx, int ky) {
    lab4::SamplePattern p;
    p.count = 16;
    for (int j = 0; j < 4; ++j)
        for (int i = 0; i < 4; ++i) {
            const int mx = 4 * i + kx, my = 4 * j + ky;
            p.offset[static_cast<std::size_t>(j * 4 + i)] = {16 * mx + 8 - 128, 16 * my + 8 - 128};
        }
    return p;
}

inline Reference reference(const Scene7& scene, int threads = 0) {
    const FilteredTexture nearest(scene.texture, find_filter("nearest"), scene.wrap);
    const lab3::DrawCall d = scene.draw();
    const TexturedDraw td{scene.mesh.primitives[0].uvs, &nearest, glm::vec4(1.0f)};
    TextureShader shader;
    shader.draws = std::span<const TexturedDraw>(&td, 1);
    shader.derivatives = false;
    lab4::SampleRenderer<lab4::NoDepth, TextureShader> tex_r(threads);
    lab4::SampleRenderer<lab4::NoDepth, lab4::FlatShader> cov_r(threads);
    const int w = scene.width, h = scene.height;
    std::vector<double> acc(static_cast<std::size_t>(w) * h * 5, 0.0);
    Framebuffer fb(w, h), cov(w, h);
    RunReport report;
    for (int ky = 0; ky < 4; ++ky)
        for (int kx = 0; kx < 4; ++kx) {
            lab4::SampleOptions o;
            o.cull = CullMode::back;
            o.pattern = reference_pass(kx, ky);
            o.rate = lab4::ShadingRate::per_sample;
            fb.clear(scene.background);
            tex_r.render(std::span<const lab3::DrawCall>(&d, 1), o, fb, report, shader);
            cov.clear(glm::vec4(0.0f));
            cov_r.render(std::span<const lab3::DrawCall>(&d, 1), o, cov, report);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    double* a = &acc[(static_cast<std::size_t>(y) * w + x) * 5];
                    const float* c = fb.color().pixel(x, y);
                    for (int k = 0; k < 4; ++k) a[k] += c[k];
                    a[4] += cov.color().pixel(x, y)[3];
                }
        }
    Reference r;
    r.image = ImageF(w, h, 4);
    r.coverage = ImageF(w, h, 1);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double* a = &acc[(static_cast<std::size_t>(y) * w + x) * 5];
            for (int k = 0; k < 4; ++k) r.image.pixel(x, y)[k] = static_cast<float>(a[k] / 16.0);
            r.coverage.pixel(x, y)[0] = static_cast<float>(a[4] / 16.0);
        }
    return r;
}

// RMSE of linear RGB over the fully covered pixels; `pixels` gets their number.
inline double texture_rmse(const ImageF& img, const Reference& ref, long long* pixels = nullptr) {
    double sum = 0;
    long long n = 0;
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x) {
            if (ref.coverage.pixel(x, y)[0] < 1.0f) continue;
            const float* a = img.pixel(x, y);
            const float* b = ref.image.pixel(x, y);
            for (int c = 0; c < 3; ++c) sum += (static_cast<double>(a[c]) - b[c]) * (static_cast<double>(a[c]) - b[c]);
            ++n;
        }
    if (pixels) *pixels = n;
    return n > 0 ? std::sqrt(sum / (3.0 * n)) : 0.0;
}

}  // namespace rasterlab::lab7::study

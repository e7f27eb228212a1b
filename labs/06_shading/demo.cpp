// demo_lab06: the benchmark scene (shared/bench/llvmpipe/README.md) lit by its
// point light with the Blinn-Phong constants of variant (b) — ambient 0.05,
// k_d 0.7, k_s 0.4, p 64, untextured (albedo 1) — at the three shading
// frequencies, with Lab 5's z-buffer, through your Lab 6 stages. Writes
// OUT_DIR/lab06_benchmark_{flat,gouraud,phong}.png (sRGB-encoded; the
// benchmark itself writes linear values, see --linear-output of rasterlab_render).
//
//   demo_lab06 [OUT_DIR]        (default: the current directory)
#include <cstdio>
#include <exception>
#include <filesystem>

#include "03_rasterization/scene_draws.hpp"
#include "05_visibility/visibility.hpp"
#include "06_shading/shade_draw.hpp"
#include "rasterlab/engine/zbuffer.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/procedural.hpp"

namespace {
using namespace rasterlab;
using namespace rasterlab::lab6;

template <ShadingFrequency F>
void render(const Scene& scene, const lab3::SceneView& view, int w, int h, const std::filesystem::path& out) {
    Uniforms u;
    u.frequency = F;
    u.eye = glm::vec3(node_local_matrix_glm(scene.nodes[2])[3]);  // the camera node (the spec's eye (0, 1.5, 4))
    u.ambient = glm::vec3(1.0f);
    u.lights = {make_light(scene.lights[0], node_local_matrix_glm(scene.nodes[3]))};
    u.material.k_a = glm::vec3(0.05f);
    u.material.k_d = glm::vec3(0.7f);
    u.material.k_s = glm::vec3(0.4f);
    u.material.p = 64.0f;
    // Both meshes sit on identity nodes: model = I, positions are world positions.
    std::vector<LitDraw> lit;
    for (const Mesh& m : scene.meshes) {
        const Primitive& p = m.primitives[0];
        lit.push_back(vertex_stage(p.positions, p.normals, p.indices, u));
    }
    lab4::SampleRenderer<engine::ZBuffer, BlinnPhongShader<F>> r;
    lab4::SampleOptions o;
    o.cull = CullMode::back;
    Framebuffer fb(w, h);
    fb.clear({0.2f, 0.3f, 0.4f, 1.0f});
    BlinnPhongShader<F> shader;
    shader.draws = &lit;
    RunReport report;
    r.render(view.draws, o, fb, report, shader);
    write_png(out, fb.color());
    std::printf("%s\n%s", out.string().c_str(), report.format().c_str());
}
}  // namespace

int main(int argc, char** argv) {
    try {
        const std::filesystem::path dir = argc > 1 ? argv[1] : ".";
        const Scene scene = make_benchmark_scene();
        const int width = 1920, height = 1080;
        const lab3::SceneView view = lab3::flatten_scene(scene, width, height);
        render<ShadingFrequency::flat>(scene, view, width, height, dir / "lab06_benchmark_flat.png");
        render<ShadingFrequency::gouraud>(scene, view, width, height, dir / "lab06_benchmark_gouraud.png");
        render<ShadingFrequency::phong>(scene, view, width, height, dir / "lab06_benchmark_phong.png");
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "demo_lab06: %s\n", e.what());
        return 1;
    }
}

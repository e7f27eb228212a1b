#pragma once
// The scenes Lab 4 measures its methods on (figures, tests, demo). Every scene
// is a list of draws WITHOUT overlaps (no two triangles cover the same point),
// which is what the exact-coverage reference (reference.hpp) assumes:
//   * starburst — thin wedges around a centre, the classic jaggies/moiré test;
//   * text      — thin strokes (0.6–1.2 px) at many angles, like small glyphs;
//   * objects   — a 3D glTF scene: a cube and a pyramid in perspective,
//                 flat-shaded (one material colour per face from a fixed light),
//                 back faces culled; both convex and side by side, so the
//                 visible faces never overlap.
// 2D scenes are given in pixels (an orthographic mvp maps the screen to NDC).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "03_rasterization/draw.hpp"
#include "03_rasterization/scene_draws.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/scene.hpp"

namespace rasterlab::lab4 {

struct AaScene {
    std::string name;
    int width = 0, height = 0;
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
    CullMode cull = CullMode::none;
    struct Part {
        std::vector<glm::vec3> positions;
        std::vector<std::uint32_t> indices;
        glm::dmat4 mvp{1.0};
        glm::vec4 color{1.0f};
    };
    std::vector<Part> parts;

    // Draw calls pointing into this scene (keep it alive while they are used).
    std::vector<lab3::DrawCall> draws() const {
        std::vector<lab3::DrawCall> d;
        for (const Part& p : parts) d.push_back({p.positions, p.indices, p.mvp, p.color});
        return d;
    }
};

// Screen pixels → clip space for a width × height target (z = 0, w = 1).
inline glm::dmat4 pixel_to_clip(int width, int height) {
    glm::dmat4 m(1.0);
    m[0][0] = 2.0 / width;
    m[1][1] = 2.0 / height;
    m[3][0] = -1.0;
    m[3][1] = -1.0;
    return m;
}

// Rounds a pixel position to the 1/256 grid, so the scene's geometry is
// exactly what the renderer snaps (and the reference sees the same triangles).
inline glm::vec3 on_grid(double x, double y) {
    return {static_cast<float>(std::round(x * 256.0) / 256.0), static_cast<float>(std::round(y * 256.0) / 256.0), 0.0f};
}

inline void add_triangle(AaScene::Part& p, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
    // Counter-clockwise (culling is off for 2D scenes, but keep one winding).
    const double cross = (double(b.x) - a.x) * (double(c.y) - a.y) - (double(b.y) - a.y) * (double(c.x) - a.x);
    if (cross < 0) std::swap(b, c);
    const auto base = static_cast<std::uint32_t>(p.positions.size());
    p.positions.insert(p.positions.end(), {a, b, c});
    p.indices.insert(p.indices.end(), {base, base + 1, base + 2});
}

// `spokes` wedges, each covering half of its angular period, around the centre.
inline AaScene starburst_scene(int width = 192, int height = 192, int spokes = 48) {
    if (width < 1 || height < 1 || spokes < 1) throw InputError("starburst_scene", "sizes and spokes must be positive");
    AaScene s;
    s.name = "starburst";
    s.width = width;
    s.height = height;
    s.background = {0.05f, 0.05f, 0.1f, 1.0f};
    AaScene::Part p;
    p.mvp = pixel_to_clip(width, height);
    p.color = {1.0f, 0.9f, 0.6f, 1.0f};
    const double cx = 0.5 * width + 0.123, cy = 0.5 * height + 0.0371;  // off the pixel grid
    const double r = 0.48 * std::min(width, height);
    const double period = 2.0 * std::numbers::pi / spokes;
    for (int i = 0; i < spokes; ++i) {
        const double a0 = i * period + 0.01, a1 = a0 + 0.5 * period;
        add_triangle(p, on_grid(cx, cy), on_grid(cx + r * std::cos(a0), cy + r * std::sin(a0)),
                     on_grid(cx + r * std::cos(a1), cy + r * std::sin(a1)));
    }
    s.parts.push_back(std::move(p));
    return s;
}

// Thin strokes (like the stems of small glyphs) in a grid of cells, one stroke
// per cell, at many angles and widths: no two touch.
inline AaScene text_scene(int width = 192, int height = 96) {
    if (width < 8 || height < 8) throw InputError("text_scene", "at least 8x8 pixels");
    AaScene s;
    s.name = "text";
    s.width = width;
    s.height = height;
    s.background = {0.95f, 0.95f, 0.92f, 1.0f};
    AaScene::Part p;
    p.mvp = pixel_to_clip(width, height);
    p.color = {0.05f, 0.05f, 0.1f, 1.0f};
    const int cell = 8;
    int k = 0;
    for (int cy = 0; cy + cell <= height; cy += cell)
        for (int cx = 0; cx + cell <= width; cx += cell, ++k) {
            const double angle = 0.37 * k + 0.05, width_px = 0.6 + 0.15 * (k % 5);
            const double len = 5.2, mx = cx + 4.0 + 0.13 * (k % 3), my = cy + 4.0 + 0.07 * (k % 4);
            const double dx = std::cos(angle), dy = std::sin(angle), nx = -dy * 0.5 * width_px, ny = dx * 0.5 * width_px;
            const glm::vec3 a = on_grid(mx - 0.5 * len * dx - nx, my - 0.5 * len * dy - ny);
            const glm::vec3 b = on_grid(mx + 0.5 * len * dx - nx, my + 0.5 * len * dy - ny);
            const glm::vec3 c = on_grid(mx + 0.5 * len * dx + nx, my + 0.5 * len * dy + ny);
            const glm::vec3 d = on_grid(mx - 0.5 * len * dx + nx, my - 0.5 * len * dy + ny);
            add_triangle(p, a, b, c);
            add_triangle(p, a, c, d);
        }
    s.parts.push_back(std::move(p));
    return s;
}

// A glTF scene as Lab 4's AaScene: Lab 3's flatten_scene (the node tree with
// Lab 2's matrices, the file's first camera), one part per primitive with its
// material's base colour factor as the flat colour. The spans of the draws are
// copied, so the result does not point into `scene`.
inline AaScene from_gltf(const Scene& scene, int width, int height, std::string name) {
    if (width < 1 || height < 1) throw InputError("from_gltf", "sizes must be positive");
    const lab3::SceneView view = lab3::flatten_scene(scene, width, height);
    AaScene s;
    s.name = std::move(name);
    s.width = width;
    s.height = height;
    for (const lab3::DrawCall& d : view.draws) {
        AaScene::Part p;
        p.positions.assign(d.positions.begin(), d.positions.end());
        p.indices.assign(d.indices.begin(), d.indices.end());
        p.mvp = d.mvp;
        p.color = d.color;
        s.parts.push_back(std::move(p));
    }
    return s;
}

// The "objects" scene as a glTF scene (what write_glb writes and load_gltf
// reads): a cube and a square pyramid, each a node with its model matrix and a
// mesh of one primitive per face; each face has its own material whose base
// colour is the face's flat colour (Lambert with a fixed light direction, baked
// in: the lab draws flat colours); a perspective camera node. Both solids are
// convex and side by side, so with back faces culled no two visible faces overlap.
inline Scene objects_gltf_scene(int width = 256, int height = 144) {
    if (width < 1 || height < 1) throw InputError("objects_scene", "sizes must be positive");
    Scene sc;
    sc.source = "procedural:lab4-objects";
    const glm::vec3 light = glm::normalize(glm::vec3(0.4f, 0.8f, 0.5f));
    auto solid = [&](const std::string& name, const glm::mat4& model, const std::vector<std::vector<glm::vec3>>& faces,
                     glm::vec3 albedo) {
        Mesh mesh;
        mesh.name = name;
        for (const std::vector<glm::vec3>& poly : faces) {
            // A planar convex polygon, counter-clockwise seen from outside, fanned.
            Primitive prim;
            prim.positions = poly;
            for (std::uint32_t i = 1; i + 1 < poly.size(); ++i) prim.indices.insert(prim.indices.end(), {0u, i, i + 1});
            const glm::vec3 n = glm::normalize(glm::mat3(model) * glm::cross(poly[1] - poly[0], poly[2] - poly[0]));
            const float lambert = 0.25f + 0.75f * std::max(0.0f, glm::dot(n, light));
            Material m;
            m.name = name + " face " + std::to_string(mesh.primitives.size());
            m.base_color_factor = glm::vec4(albedo * lambert, 1.0f);
            m.unlit = true;
            prim.material = static_cast<int>(sc.materials.size());
            sc.materials.push_back(m);
            mesh.primitives.push_back(std::move(prim));
        }
        Node node;
        node.name = name;
        node.matrix = model;
        node.mesh = static_cast<int>(sc.meshes.size());
        sc.meshes.push_back(std::move(mesh));
        sc.roots.push_back(static_cast<int>(sc.nodes.size()));
        sc.nodes.push_back(std::move(node));
    };
    // The cube: [−0.6, 0.6]³, turned 30° about y, on the left.
    const glm::mat4 cube = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(-1.1f, 0.0f, 0.0f)), glm::radians(30.0f),
                                       glm::vec3(0, 1, 0));
    const float h = 0.6f;
    const glm::vec3 c[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h}, {-h, -h, h}, {h, -h, h}, {h, h, h}, {-h, h, h}};
    solid("cube", cube,
          {{c[4], c[5], c[6], c[7]}, {c[1], c[0], c[3], c[2]}, {c[5], c[1], c[2], c[6]},
           {c[0], c[4], c[7], c[3]}, {c[3], c[7], c[6], c[2]}, {c[0], c[1], c[5], c[4]}},
          {0.9f, 0.5f, 0.15f});
    // The pyramid: base 1.3 wide at y = −0.6, apex at y = 0.8, turned 20°, on the right.
    const glm::mat4 pyr = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(1.1f, 0.0f, 0.2f)), glm::radians(20.0f),
                                      glm::vec3(0, 1, 0));
    const float b = 0.65f;
    const glm::vec3 q[4] = {{-b, -0.6f, -b}, {b, -0.6f, -b}, {b, -0.6f, b}, {-b, -0.6f, b}};
    const glm::vec3 apex(0.0f, 0.8f, 0.0f);
    solid("pyramid", pyr,
          {{q[0], q[1], q[2], q[3]}, {q[3], q[2], apex}, {q[2], q[1], apex}, {q[1], q[0], apex}, {q[0], q[3], apex}},
          {0.2f, 0.7f, 0.6f});
    // The camera: at (0.3, 1.6, 5) looking at the origin, y up, fovY 40°.
    Camera cam;
    cam.name = "camera";
    cam.yfov = glm::radians(40.0f);
    cam.aspect = static_cast<float>(width) / static_cast<float>(height);
    cam.znear = 0.5f;
    cam.zfar = 50.0f;
    sc.cameras.push_back(cam);
    Node cn;
    cn.name = "camera";
    cn.matrix = glm::inverse(glm::lookAt(glm::vec3(0.3f, 1.6f, 5.0f), glm::vec3(0.0f), glm::vec3(0, 1, 0)));
    cn.camera = 0;
    sc.roots.push_back(static_cast<int>(sc.nodes.size()));
    sc.nodes.push_back(std::move(cn));
    return sc;
}

// The "objects" scene as Lab 4 draws it: objects_gltf_scene through from_gltf,
// back faces culled. (tests/lab04 check that writing it as .glb and loading it
// back gives the same draws.)
inline AaScene objects_scene(int width = 256, int height = 144) {
    AaScene s = from_gltf(objects_gltf_scene(width, height), width, height, "objects");
    s.background = {0.2f, 0.3f, 0.4f, 1.0f};
    s.cull = CullMode::back;
    return s;
}

}  // namespace rasterlab::lab4

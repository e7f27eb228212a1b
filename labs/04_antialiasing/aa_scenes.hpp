#pragma once
// The scenes Lab 4 measures its methods on (figures, tests, demo). Every scene
// is a list of draws WITHOUT overlaps (no two triangles cover the same point),
// which is what the exact-coverage reference (reference.hpp) assumes:
//   * starburst — thin wedges around a centre, the classic jaggies/moiré test;
//   * text      — thin strokes (0.6–1.2 px) at many angles, like small glyphs;
//   * objects   — a cube and a pyramid in perspective, flat-shaded (one colour
//                 per face from a fixed light), back faces culled; both convex
//                 and side by side, so the visible faces never overlap.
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
#include "rasterlab/error.hpp"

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

// A cube and a square pyramid in perspective, one flat colour per face
// (Lambert with a fixed light direction), back faces culled. Each face is a
// part; both solids are convex and do not overlap on screen.
inline AaScene objects_scene(int width = 256, int height = 144) {
    if (width < 1 || height < 1) throw InputError("objects_scene", "sizes must be positive");
    AaScene s;
    s.name = "objects";
    s.width = width;
    s.height = height;
    s.background = {0.2f, 0.3f, 0.4f, 1.0f};
    s.cull = CullMode::back;
    const glm::dmat4 view = glm::lookAt(glm::dvec3(0.3, 1.6, 5.0), glm::dvec3(0.0, 0.0, 0.0), glm::dvec3(0, 1, 0));
    const glm::dmat4 proj = glm::perspective(glm::radians(40.0), double(width) / height, 0.5, 50.0);
    const glm::dvec3 light = glm::normalize(glm::dvec3(0.4, 0.8, 0.5));
    auto face = [&](const glm::dmat4& model, std::vector<glm::vec3> poly, glm::vec3 albedo) {
        // A planar convex polygon (counter-clockwise seen from outside), fanned.
        AaScene::Part p;
        p.mvp = proj * view * model;
        const glm::dvec3 n = glm::normalize(glm::dmat3(model) * glm::cross(glm::dvec3(poly[1] - poly[0]), glm::dvec3(poly[2] - poly[0])));
        const float lambert = static_cast<float>(0.25 + 0.75 * std::max(0.0, glm::dot(n, light)));
        p.color = glm::vec4(albedo * lambert, 1.0f);
        p.positions = poly;
        for (std::uint32_t i = 1; i + 1 < poly.size(); ++i) p.indices.insert(p.indices.end(), {0u, i, i + 1});
        s.parts.push_back(std::move(p));
    };
    // The cube: [−0.6, 0.6]³, turned 30° about y, on the left.
    const glm::dmat4 cube = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(-1.1, 0.0, 0.0)), glm::radians(30.0),
                                        glm::dvec3(0, 1, 0));
    const float h = 0.6f;
    const glm::vec3 c[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h}, {-h, -h, h}, {h, -h, h}, {h, h, h}, {-h, h, h}};
    const glm::vec3 orange(0.9f, 0.5f, 0.15f);
    face(cube, {c[4], c[5], c[6], c[7]}, orange);  // +z
    face(cube, {c[1], c[0], c[3], c[2]}, orange);  // −z
    face(cube, {c[5], c[1], c[2], c[6]}, orange);  // +x
    face(cube, {c[0], c[4], c[7], c[3]}, orange);  // −x
    face(cube, {c[3], c[7], c[6], c[2]}, orange);  // +y
    face(cube, {c[0], c[1], c[5], c[4]}, orange);  // −y
    // The pyramid: base 1.3 wide at y = −0.6, apex at y = 0.8, turned 20°, on the right.
    const glm::dmat4 pyr = glm::rotate(glm::translate(glm::dmat4(1.0), glm::dvec3(1.1, 0.0, 0.2)), glm::radians(20.0),
                                       glm::dvec3(0, 1, 0));
    const float b = 0.65f;
    const glm::vec3 q[4] = {{-b, -0.6f, -b}, {b, -0.6f, -b}, {b, -0.6f, b}, {-b, -0.6f, b}};
    const glm::vec3 apex(0.0f, 0.8f, 0.0f), teal(0.2f, 0.7f, 0.6f);
    face(pyr, {q[0], q[1], q[2], q[3]}, teal);  // base, facing down
    face(pyr, {q[3], q[2], apex}, teal);
    face(pyr, {q[2], q[1], apex}, teal);
    face(pyr, {q[1], q[0], apex}, teal);
    face(pyr, {q[0], q[3], apex}, teal);
    return s;
}

}  // namespace rasterlab::lab4

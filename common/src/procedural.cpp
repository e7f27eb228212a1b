// Procedural meshes and the benchmark scene. The sphere and plane reproduce
// shared/bench/llvmpipe/bench.cpp's arithmetic (double trig rounded to float
// for the sphere, float arithmetic in the same order for the plane), so the
// vertices are bit-identical to what the OpenGL anchor draws.
#include "rasterlab/procedural.hpp"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <glm/gtc/quaternion.hpp>

namespace rasterlab {

Mesh make_plane(float half_size, int cells, float uv_per_unit, int material) {
    if (cells < 1) throw std::invalid_argument("make_plane: cells must be >= 1");
    Mesh mesh;
    mesh.name = "plane";
    Primitive& p = mesh.primitives.emplace_back();
    p.material = material;
    const float size = 2.0f * half_size;
    const auto n = static_cast<std::uint32_t>(cells);
    for (std::uint32_t l = 0; l <= n; ++l)
        for (std::uint32_t k = 0; k <= n; ++k) {
            // Same order as the spec: -h + ((2h * k) / cells).
            const float x = -half_size + size * static_cast<float>(k) / static_cast<float>(cells);
            const float z = -half_size + size * static_cast<float>(l) / static_cast<float>(cells);
            p.positions.emplace_back(x, 0.0f, z);
            p.normals.emplace_back(0.0f, 1.0f, 0.0f);
            p.uvs.emplace_back(x * uv_per_unit, z * uv_per_unit);
        }
    for (std::uint32_t l = 0; l < n; ++l)
        for (std::uint32_t k = 0; k < n; ++k) {
            const std::uint32_t a = l * (n + 1) + k, b = a + 1, c = a + n + 1, d = c + 1;
            p.indices.insert(p.indices.end(), {a, c, d, a, d, b});  // CCW seen from +y
        }
    return mesh;
}

Mesh make_cube(float size, int material) {
    Mesh mesh;
    mesh.name = "cube";
    Primitive& p = mesh.primitives.emplace_back();
    p.material = material;
    const float h = 0.5f * size;
    // Per face: outward normal n and in-face axes u, v with cross(u, v) = n,
    // so corners (0,0) (1,0) (1,1) (0,1) run counter-clockwise seen from outside.
    struct Face {
        glm::vec3 n, u, v;
    };
    const Face faces[6] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},  {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},  {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},   {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    const glm::vec2 corners[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    for (const Face& f : faces) {
        const auto base = static_cast<std::uint32_t>(p.positions.size());
        for (const glm::vec2& c : corners) {
            p.positions.push_back(h * f.n + (2.0f * c.x - 1.0f) * h * f.u + (2.0f * c.y - 1.0f) * h * f.v);
            p.normals.push_back(f.n);
            p.uvs.push_back(c);
        }
        p.indices.insert(p.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    return mesh;
}

Mesh make_uv_sphere(int segments, int rings, float radius, glm::vec3 centre, int material) {
    if (segments < 3 || rings < 2) throw std::invalid_argument("make_uv_sphere: need segments >= 3, rings >= 2");
    Mesh mesh;
    mesh.name = "sphere";
    Primitive& p = mesh.primitives.emplace_back();
    p.material = material;
    const double pi = 3.14159265358979323846;
    for (int i = 0; i <= rings; ++i) {
        const double th = pi * i / rings;
        for (int j = 0; j <= segments; ++j) {
            const double ph = 2 * pi * j / segments;
            const glm::vec3 n(static_cast<float>(std::sin(th) * std::cos(ph)), static_cast<float>(std::cos(th)),
                              static_cast<float>(std::sin(th) * std::sin(ph)));
            p.positions.push_back(centre + radius * n);
            p.normals.push_back(n);
            p.uvs.emplace_back(static_cast<float>(j) / static_cast<float>(segments),
                               static_cast<float>(i) / static_cast<float>(rings));
        }
    }
    const auto seg = static_cast<std::uint32_t>(segments);
    for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(rings); ++i)
        for (std::uint32_t j = 0; j < seg; ++j) {
            const std::uint32_t a = i * (seg + 1) + j, b = a + 1, c = a + seg + 1, d = c + 1;
            p.indices.insert(p.indices.end(), {a, d, c, a, b, d});  // CCW seen from outside
        }
    return mesh;
}

Image8 make_checker_image(int size, int cell) {
    if (size < 1 || cell < 1) throw std::invalid_argument("make_checker_image: size and cell must be >= 1");
    static const std::uint8_t A[4] = {235, 235, 235, 255}, B[4] = {50, 90, 200, 255};
    Image8 img(size, size, 4);
    for (int t = 0; t < size; ++t)
        for (int s = 0; s < size; ++s) {
            const std::uint8_t* c = (((s / cell) ^ (t / cell)) & 1) ? A : B;
            std::uint8_t* px = img.pixel(s, t);
            for (int k = 0; k < 4; ++k) px[k] = c[k];
        }
    return img;
}

namespace {

// Rotation of a glTF camera node (looks down local -Z, up +Y) at `eye` looking
// at `centre`: the columns are gluLookAt's s, u, -f, i.e. the transpose of
// the view matrix's rotation. Computed in double, rounded once.
glm::quat look_rotation(glm::dvec3 eye, glm::dvec3 centre, glm::dvec3 up) {
    const glm::dvec3 f = glm::normalize(centre - eye);
    const glm::dvec3 s = glm::normalize(glm::cross(f, up));
    const glm::dvec3 u = glm::cross(s, f);
    const glm::dquat q = glm::quat_cast(glm::dmat3(s, u, -f));
    return glm::quat(static_cast<float>(q.w), static_cast<float>(q.x), static_cast<float>(q.y),
                     static_cast<float>(q.z));
}

}  // namespace

Scene make_benchmark_scene() {
    Scene s;
    s.source = "procedural:benchmark";

    Mesh sphere = make_uv_sphere(256, 128, 1.0f, glm::vec3(0.0f, 1.0f, 0.0f), 0);
    sphere.name = "sphere";
    Mesh ground = make_plane(10.0f, 64, 0.5f, 0);  // uv = (x/2, z/2); *0.5f is exact
    ground.name = "ground";
    s.meshes.push_back(std::move(sphere));
    s.meshes.push_back(std::move(ground));

    Material m;
    m.name = "checker";
    m.base_color_texture = 0;
    m.metallic = 0.0f;
    m.roughness = 1.0f;
    s.materials.push_back(m);

    Texture t;
    t.image = 0;
    t.sampler.wrap_s = t.sampler.wrap_t = Wrap::repeat;
    t.sampler.mag = Filter::linear;
    t.sampler.min = Filter::linear_mipmap_linear;
    s.textures.push_back(t);
    s.images.push_back(TextureImage{"checker", make_checker_image(1024, 8)});

    Camera cam;
    cam.name = "camera";
    cam.type = Camera::Type::perspective;
    cam.yfov = static_cast<float>(45.0 * 3.14159265358979323846 / 180.0);
    cam.aspect = 1920.0f / 1080.0f;
    cam.znear = 0.1f;
    cam.zfar = 100.0f;
    s.cameras.push_back(cam);

    Light light;
    light.name = "light";
    light.type = Light::Type::point;
    light.color = glm::vec3(1.0f);
    light.intensity = 30.0f;
    s.lights.push_back(light);

    Node n_sphere;
    n_sphere.name = "sphere";
    n_sphere.mesh = 0;
    Node n_ground;
    n_ground.name = "ground";
    n_ground.mesh = 1;
    Node n_cam;
    n_cam.name = "camera";
    n_cam.camera = 0;
    n_cam.translation = glm::vec3(0.0f, 1.5f, 4.0f);
    n_cam.rotation = look_rotation({0.0, 1.5, 4.0}, {0.0, 0.5, 0.0}, {0.0, 1.0, 0.0});
    Node n_light;
    n_light.name = "light";
    n_light.light = 0;
    n_light.translation = glm::vec3(3.0f, 5.0f, 2.0f);
    s.nodes = {n_sphere, n_ground, n_cam, n_light};
    s.roots = {0, 1, 2, 3};
    return s;
}

}  // namespace rasterlab

// Procedural meshes and the benchmark scene, checked against the formulas of
// shared/bench/llvmpipe/README.md ("Scene specification"), against GLM's
// lookAt, and by geometric properties (winding, areas, normals).
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "support/catch.hpp"
#include "rasterlab/procedural.hpp"
#include "support/support.hpp"

using namespace rasterlab;

namespace {

const long double kPi = 3.141592653589793238462643383279502884L;

glm::vec3 tri_cross(const Primitive& p, std::size_t t) {
    const glm::vec3 a = p.positions[p.indices[3 * t]], b = p.positions[p.indices[3 * t + 1]],
                    c = p.positions[p.indices[3 * t + 2]];
    return glm::cross(b - a, c - a);
}

double tri_area(const Primitive& p, std::size_t t) {
    // In double so the tiny south-pole triangles are not rounded to 0 or up.
    const glm::dvec3 a = p.positions[p.indices[3 * t]], b = p.positions[p.indices[3 * t + 1]],
                     c = p.positions[p.indices[3 * t + 2]];
    return 0.5 * glm::length(glm::cross(b - a, c - a));
}

const Primitive& sphere_of(const Scene& s) { return s.meshes.at(0).primitives.at(0); }
const Primitive& ground_of(const Scene& s) { return s.meshes.at(1).primitives.at(0); }

}  // namespace

TEST_CASE("common.procedural.benchmark.counts_and_order", "[common]") {
    const Scene s = make_benchmark_scene();
    REQUIRE(s.meshes.size() == 2);
    CHECK(s.meshes[0].name == "sphere");
    CHECK(s.meshes[1].name == "ground");
    CHECK(vertex_count(s.meshes[0]) == 33153);  // 129 * 257
    CHECK(triangle_count(s.meshes[0]) == 65536);  // 128 * 256 * 2
    CHECK(vertex_count(s.meshes[1]) == 4225);   // 65 * 65
    CHECK(triangle_count(s.meshes[1]) == 8192);   // 64 * 64 * 2
    CHECK(vertex_count(s) == 37378);
    CHECK(triangle_count(s) == 73728);
    // Draw order: sphere, then ground.
    REQUIRE(s.roots.size() == 4);
    CHECK(s.nodes[static_cast<std::size_t>(s.roots[0])].mesh == 0);
    CHECK(s.nodes[static_cast<std::size_t>(s.roots[1])].mesh == 1);
    for (const Node& n : s.nodes) {
        CHECK(n.translation == n.translation);  // no NaN
        CHECK_FALSE(n.matrix.has_value());
    }
    const Primitive& sp = sphere_of(s);
    CHECK(sp.normals.size() == sp.positions.size());
    CHECK(sp.uvs.size() == sp.positions.size());
    CHECK(sp.material == 0);
    CHECK(ground_of(s).material == 0);
}

TEST_CASE("common.procedural.benchmark.sphere_vertices", "[common]") {
    const Scene s = make_benchmark_scene();  // keep alive: p refers into it
    const Primitive& p = sphere_of(s);
    const int rows[] = {0, 1, 37, 64, 127, 128}, cols[] = {0, 1, 100, 128, 255, 256};
    for (int i : rows)
        for (int j : cols) {
            const std::size_t v = static_cast<std::size_t>(i) * 257 + static_cast<std::size_t>(j);
            const long double th = kPi * i / 128, ph = 2 * kPi * j / 256;
            const long double nx = std::sin(th) * std::cos(ph), ny = std::cos(th), nz = std::sin(th) * std::sin(ph);
            INFO("vertex (" << i << ", " << j << ")");
            CHECK(p.normals[v].x == Approx(double(nx)).margin(1e-7));
            CHECK(p.normals[v].y == Approx(double(ny)).margin(1e-7));
            CHECK(p.normals[v].z == Approx(double(nz)).margin(1e-7));
            CHECK(p.positions[v].x == Approx(double(nx)).margin(1e-7));
            CHECK(p.positions[v].y == Approx(double(1 + ny)).margin(1e-7));
            CHECK(p.positions[v].z == Approx(double(nz)).margin(1e-7));
            // uv = (j/256, i/128): dyadic, so exact in float.
            CHECK(p.uvs[v].x == float(j / 256.0));
            CHECK(p.uvs[v].y == float(i / 128.0));
        }
    // Poles: exactly (0,2,0) on top; y exactly 0 at the bottom (1 + -1).
    CHECK(p.positions[0] == glm::vec3(0, 2, 0));
    CHECK(p.positions[128 * 257 + 5].y == 0.0f);
}

TEST_CASE("common.procedural.benchmark.sphere_indices", "[common]") {
    const Scene s = make_benchmark_scene();  // keep alive: p refers into it
    const Primitive& p = sphere_of(s);
    REQUIRE(p.indices.size() == 65536 * 3);
    const int rows[] = {0, 5, 127}, cols[] = {0, 17, 255};
    for (int i : rows)
        for (int j : cols) {
            const std::uint32_t a = static_cast<std::uint32_t>(i * 257 + j), b = a + 1, c = a + 257, d = c + 1;
            const std::size_t t = 2 * (static_cast<std::size_t>(i) * 256 + static_cast<std::size_t>(j));
            INFO("cell (" << i << ", " << j << ")");
            CHECK(p.indices[3 * t] == a);  // (a, d, c)
            CHECK(p.indices[3 * t + 1] == d);
            CHECK(p.indices[3 * t + 2] == c);
            CHECK(p.indices[3 * t + 3] == a);  // (a, b, d)
            CHECK(p.indices[3 * t + 4] == b);
            CHECK(p.indices[3 * t + 5] == d);
        }
}

TEST_CASE("common.procedural.benchmark.sphere_pole_triangles_and_winding", "[common]") {
    const Scene s = make_benchmark_scene();  // keep alive: p refers into it
    const Primitive& p = sphere_of(s);
    std::size_t degenerate = 0, bad_winding = 0, small_nondegenerate = 0;
    for (std::size_t t = 0; t < p.indices.size() / 3; ++t) {
        const std::size_t cell = t / 2, ring = cell / 256;
        const bool first = t % 2 == 0;  // (a, d, c); the second is (a, b, d)
        // Top ring: a and b are the same pole vertex -> (a,b,d) has no area.
        // Bottom ring: c and d are the pole -> (a,d,c) has (almost) none.
        const bool pole = (ring == 0 && !first) || (ring == 127 && first);
        const double area = tri_area(p, t);
        if (area < 1e-10) {
            ++degenerate;
            CHECK(pole);
            continue;
        }
        if (area < 1e-7) ++small_nondegenerate;
        // Counter-clockwise seen from outside: the geometric normal agrees with the vertex normals.
        const glm::vec3 n = p.normals[p.indices[3 * t]] + p.normals[p.indices[3 * t + 1]] + p.normals[p.indices[3 * t + 2]];
        if (glm::dot(tri_cross(p, t), n) <= 0.0f) ++bad_winding;
    }
    CHECK(degenerate == 512);
    CHECK(bad_winding == 0);
    CHECK(small_nondegenerate == 0);
}

TEST_CASE("common.procedural.benchmark.ground", "[common]") {
    const Scene s = make_benchmark_scene();
    const Primitive& p = ground_of(s);
    REQUIRE(p.positions.size() == 4225);
    const int ks[] = {0, 1, 31, 32, 63, 64};
    for (int l : ks)
        for (int k : ks) {
            const std::size_t v = static_cast<std::size_t>(l) * 65 + static_cast<std::size_t>(k);
            const double x = -10.0 + 20.0 * k / 64, z = -10.0 + 20.0 * l / 64;
            INFO("vertex (" << k << ", " << l << ")");
            // 20k/64 is a multiple of 5/16: every value is exact in float.
            CHECK(p.positions[v] == glm::vec3(float(x), 0.0f, float(z)));
            CHECK(p.normals[v] == glm::vec3(0, 1, 0));
            CHECK(p.uvs[v] == glm::vec2(float(x / 2), float(z / 2)));
        }
    CHECK(p.positions[0] == glm::vec3(-10, 0, -10));
    CHECK(p.positions[4224] == glm::vec3(10, 0, 10));
    // Cell (k, l): a = (k,l), b = (k+1,l), c = (k,l+1), d = (k+1,l+1); triangles (a,c,d), (a,d,b).
    const int cells[] = {0, 7, 63};
    for (int l : cells)
        for (int k : cells) {
            const std::uint32_t a = static_cast<std::uint32_t>(l * 65 + k), b = a + 1, c = a + 65, d = c + 1;
            const std::size_t t = 2 * (static_cast<std::size_t>(l) * 64 + static_cast<std::size_t>(k));
            CHECK(p.indices[3 * t] == a);
            CHECK(p.indices[3 * t + 1] == c);
            CHECK(p.indices[3 * t + 2] == d);
            CHECK(p.indices[3 * t + 3] == a);
            CHECK(p.indices[3 * t + 4] == d);
            CHECK(p.indices[3 * t + 5] == b);
        }
    // Every triangle counter-clockwise seen from +y.
    std::size_t not_up = 0;
    for (std::size_t t = 0; t < p.indices.size() / 3; ++t) {
        const glm::vec3 n = tri_cross(p, t);
        if (!(n.y > 0.0f && n.x == 0.0f && n.z == 0.0f)) ++not_up;
    }
    CHECK(not_up == 0);
}

TEST_CASE("common.procedural.benchmark.camera_matches_glm_lookat", "[common]") {
    const Scene s = make_benchmark_scene();
    REQUIRE(s.cameras.size() == 1);
    const Camera& c = s.cameras[0];
    CHECK(c.type == Camera::Type::perspective);
    CHECK(c.yfov == Approx(45.0 * kPi / 180.0).epsilon(1e-7));
    CHECK(c.aspect == Approx(1920.0 / 1080.0).epsilon(1e-7));
    CHECK(c.znear == 0.1f);
    CHECK(c.zfar == 100.0f);
    const Node& n = s.nodes[2];
    REQUIRE(n.camera == 0);
    CHECK(n.translation == glm::vec3(0.0f, 1.5f, 4.0f));
    // The camera node's world matrix is the inverse of the view matrix.
    const glm::mat4 view = glm::lookAt(glm::vec3(0, 1.5f, 4), glm::vec3(0, 0.5f, 0), glm::vec3(0, 1, 0));
    const glm::mat4 inv = glm::inverse(node_local_matrix_glm(n));
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row) {
            INFO("view[" << col << "][" << row << "]");
            CHECK(inv[col][row] == Approx(view[col][row]).margin(1e-6));
        }
    // By hand: the eye looks along (0,-1,-4)/sqrt(17), a pitch of -atan(1/4)
    // about +x, so q = (cos(a/2), sin(a/2), 0, 0) with a = -atan(1/4).
    const double a = -std::atan(0.25);
    CHECK(n.rotation.w == Approx(std::cos(a / 2)).margin(1e-7));
    CHECK(n.rotation.x == Approx(std::sin(a / 2)).margin(1e-7));
    CHECK(n.rotation.y == Approx(0.0).margin(1e-7));
    CHECK(n.rotation.z == Approx(0.0).margin(1e-7));
}

TEST_CASE("common.procedural.benchmark.light_material_texture", "[common]") {
    const Scene s = make_benchmark_scene();
    REQUIRE(s.lights.size() == 1);
    CHECK(s.lights[0].type == Light::Type::point);
    CHECK(s.lights[0].intensity == 30.0f);
    CHECK(s.lights[0].color == glm::vec3(1.0f));
    CHECK(s.nodes[3].light == 0);
    CHECK(s.nodes[3].translation == glm::vec3(3, 5, 2));
    REQUIRE(s.materials.size() == 1);
    CHECK(s.materials[0].base_color_texture == 0);
    CHECK(s.materials[0].base_color_factor == glm::vec4(1.0f));
    CHECK_FALSE(s.materials[0].double_sided);
    REQUIRE(s.textures.size() == 1);
    const Sampler& sm = s.textures[0].sampler;
    CHECK(sm.wrap_s == Wrap::repeat);
    CHECK(sm.wrap_t == Wrap::repeat);
    CHECK(sm.mag == Filter::linear);
    CHECK(sm.min == Filter::linear_mipmap_linear);
    REQUIRE(s.images.size() == 1);
    const Image8& img = s.images[0].pixels;
    REQUIRE(img.width() == 1024);
    REQUIRE(img.height() == 1024);
    REQUIRE(img.channels() == 4);
    auto is = [&](int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
        return img.at(x, y, 0) == r && img.at(x, y, 1) == g && img.at(x, y, 2) == b && img.at(x, y, 3) == 255;
    };
    // Texel (s,t) = A if ((s>>3) ^ (t>>3)) & 1 else B; our row t = the spec's t.
    CHECK(is(0, 0, 50, 90, 200));      // B
    CHECK(is(7, 7, 50, 90, 200));      // still cell (0,0)
    CHECK(is(8, 0, 235, 235, 235));    // A
    CHECK(is(0, 8, 235, 235, 235));    // A: row 8 (not flipped: 1023-8 would be cell 126, B)
    CHECK(is(8, 8, 50, 90, 200));      // B
    CHECK(is(1016, 0, 235, 235, 235)); // cell (127, 0): A
    CHECK(is(1023, 1023, 50, 90, 200));
    std::size_t a_count = 0;
    for (int y = 0; y < 1024; ++y)
        for (int x = 0; x < 1024; ++x) a_count += img.at(x, y, 0) == 235;
    CHECK(a_count == 1024 * 1024 / 2);
}

TEST_CASE("common.procedural.cube", "[common]") {
    const Mesh m = make_cube(2.0f, 3);
    REQUIRE(m.primitives.size() == 1);
    const Primitive& p = m.primitives[0];
    CHECK(p.positions.size() == 24);
    CHECK(p.indices.size() == 36);
    CHECK(p.material == 3);
    for (const glm::vec3& q : p.positions)
        for (int c = 0; c < 3; ++c) CHECK(std::abs(q[c]) == 1.0f);
    for (const glm::vec2& t : p.uvs) {
        CHECK((t.x == 0.0f || t.x == 1.0f));
        CHECK((t.y == 0.0f || t.y == 1.0f));
    }
    // Each triangle: outward (normal . centroid > 0), geometric normal = vertex normal.
    for (std::size_t t = 0; t < 12; ++t) {
        const glm::vec3 g = glm::normalize(tri_cross(p, t));
        const glm::vec3 n = p.normals[p.indices[3 * t]];
        CHECK(glm::length(g - n) < 1e-6f);
        CHECK(p.normals[p.indices[3 * t + 1]] == n);
        CHECK(glm::dot(n, p.positions[p.indices[3 * t]]) == 1.0f);  // face plane at distance 1
    }
    // uv v grows toward +y on the side faces (v up as seen from outside).
    for (std::size_t face : {0u, 1u, 4u, 5u})
        for (std::size_t k = 0; k < 4; ++k) {
            const glm::vec3 q = p.positions[face * 4 + k];
            CHECK(p.uvs[face * 4 + k].y == (q.y > 0 ? 1.0f : 0.0f));
        }
}

TEST_CASE("common.procedural.plane_and_small_sphere", "[common]") {
    const Mesh pl = make_plane(1.0f, 2, 0.5f);
    const Primitive& p = pl.primitives[0];
    CHECK(p.positions.size() == 9);
    CHECK(p.indices.size() == 24);
    CHECK(p.positions[4] == glm::vec3(0, 0, 0));
    CHECK(p.positions[8] == glm::vec3(1, 0, 1));
    CHECK(p.uvs[8] == glm::vec2(0.5f, 0.5f));
    CHECK(p.uvs[0] == glm::vec2(-0.5f, -0.5f));

    const glm::vec3 centre(1, -2, 3);
    const Mesh sm = make_uv_sphere(8, 4, 2.0f, centre);
    const Primitive& q = sm.primitives[0];
    CHECK(q.positions.size() == 45);  // 5 * 9
    CHECK(q.indices.size() == 64 * 3);  // 4 * 8 * 2 triangles
    for (std::size_t v = 0; v < q.positions.size(); ++v) {
        CHECK(glm::length(q.positions[v] - centre) == Approx(2.0).epsilon(1e-6));
        CHECK(glm::length(q.normals[v]) == Approx(1.0).epsilon(1e-6));
    }
    CHECK_THROWS(make_uv_sphere(2, 4));
    CHECK_THROWS(make_plane(1.0f, 0));
}

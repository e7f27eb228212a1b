// Hidden Lab 6 tests: vertex normals on meshes whose answers follow from
// geometry (planes, splitting a face), normals and lights read from a glTF file.
#include "../lab06_util.hpp"

#include <filesystem>
#include <fstream>
#include <random>

#include "rasterlab/gltf.hpp"
#include "support/support.hpp"

using namespace lab6test;

TEST_CASE("lab6.vertex_normals.planar_meshes", "[lab06][task:T9][points:3][hidden]") {
    // Any triangulation of a plane, with random vertex positions in the plane:
    // both weightings give the plane's normal at every vertex.
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-0.3f, 0.3f);
    const glm::vec3 e1 = unit(1, 2, 0.5f), e2 = glm::normalize(glm::cross(unit(0.3f, -1, 2), e1));
    const glm::vec3 normal = glm::normalize(glm::cross(e1, e2));
    const int n = 6;
    std::vector<glm::vec3> pos;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            const float x = i + (i > 0 && i < n ? u(rng) : 0.0f), y = j + (j > 0 && j < n ? u(rng) : 0.0f);
            pos.push_back(glm::vec3(5, -2, 1) + x * e1 + y * e2);
        }
    std::vector<std::uint32_t> idx;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            if ((i + j) % 2) idx.insert(idx.end(), {a, b, d, a, d, c});
            else idx.insert(idx.end(), {a, b, c, b, d, c});
        }
    for (NormalWeighting w : {NormalWeighting::area, NormalWeighting::angle}) {
        INFO((w == NormalWeighting::area ? "area" : "angle") << " weighting");
        const auto nv = vertex_normals(pos, idx, w);
        REQUIRE(nv.size() == pos.size());
        for (std::size_t i = 0; i < nv.size(); ++i) {
            INFO("grid vertex " << i << " (column " << i % (n + 1) << ", row " << i / (n + 1) << ")");
            CHECK(near(nv[i], normal, 2e-6f));
        }
    }
}

TEST_CASE("lab6.vertex_normals.angle_weighting_ignores_splits", "[lab06][task:T9][points:3][hidden]") {
    // Split the +z face of corner_cube() at an interior point q into 3 triangles
    // (instead of 2): vertex 7's angles on that face still sum to 90°, so the
    // angle-weighted normal stays (1, 1, 1)/√3; the area weighting changes with
    // the areas: the two new triangles at vertex 7 are (5, 7, q) and (7, 6, q).
    IndexedMesh m = corner_cube();
    // remove the +z face (indices 12..17)
    m.indices.erase(m.indices.begin() + 12, m.indices.begin() + 18);
    m.positions.emplace_back(-0.5f, -0.5f, 1.0f);  // q = 8, inside the +z face
    const std::uint32_t q = 8;
    m.indices.insert(m.indices.end(), {4, 5, q, 5, 7, q, 7, 6, q, 6, 4, q});
    const auto angle = vertex_normals(m.positions, m.indices, NormalWeighting::angle);
    const auto area = vertex_normals(m.positions, m.indices, NormalWeighting::area);
    CHECK(near(angle[7], unit(1, 1, 1), 1e-6f));
    // Area: +x and +y each give 8; on +z, triangles (5,7,q) and (7,6,q) have
    // areas ½·2·1.5 = 1.5 each: cross lengths 3 + 3 = 6 → (8, 8, 6)/√164.
    CHECK(near(area[7], unit(8, 8, 6), 1e-6f));
    CHECK(near(angle[8], {0, 0, 1}, 1e-6f));
}

TEST_CASE("lab6.gltf.zero_normals_and_a_light_from_a_file", "[lab06][task:T10][points:2][hidden][extreme]") {
    // A one-triangle glTF whose second normal is (0, 0, 0), and a point light
    // (KHR_lights_punctual, 12 cd, range 10) on a node at (0, 0, 2).
    std::string bin;
    auto put = [&](float x) { bin.append(reinterpret_cast<const char*>(&x), 4); };
    for (float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) put(x);  // positions
    for (float x : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 0.f, 0.f, 1.f}) put(x);  // normals
    static const char* b64 = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string enc;
    for (std::size_t i = 0; i < bin.size(); i += 3) {
        const unsigned v = (unsigned char)bin[i] << 16 | (unsigned char)bin[i + 1] << 8 | (unsigned char)bin[i + 2];
        enc += {b64[v >> 18], b64[(v >> 12) & 63], b64[(v >> 6) & 63], b64[v & 63]};
    }
    const std::string json = R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_lights_punctual"],
 "extensions":{"KHR_lights_punctual":{"lights":[{"type":"point","intensity":12,"range":10,"color":[1,1,1]}]}},
 "buffers":[{"byteLength":72,"uri":"data:application/octet-stream;base64,)" + enc + R"("}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},{"buffer":0,"byteOffset":36,"byteLength":36}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]},
              {"bufferView":1,"componentType":5126,"count":3,"type":"VEC3"}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1}}]}],
 "nodes":[{"mesh":0},{"translation":[0,0,2],"extensions":{"KHR_lights_punctual":{"light":0}}}],
 "scenes":[{"nodes":[0,1]}],"scene":0})";
    const std::filesystem::path file = rasterlab::scratch_dir("lab06") / "zero_normal.gltf";
    std::ofstream(file) << json;
    const Scene s = load_gltf(file);
    REQUIRE(s.meshes.size() == 1);
    const Primitive& p = s.meshes[0].primitives[0];
    REQUIRE(p.normals.size() == 3);
    const auto n = repair_normals(p.positions, p.indices, p.normals);
    for (const auto& v : n) {
        INFO("vertex " << (&v - n.data()) << ": normal (" << v.x << ", " << v.y << ", " << v.z << ")");
        CHECK(near(v, {0, 0, 1}));
    }
    REQUIRE(s.lights.size() == 1);
    const PunctualLight L = make_light(s.lights[0], node_local_matrix_glm(s.nodes[1]));
    // At the origin: r = 2, window 1 − (2/10)⁴ = 0.9984, E = 12/4 · 0.9984 = 2.9952.
    const LightSample ls = light_sample(L, {0, 0, 0});
    CHECK(ls.E.x == Approx(2.9952).epsilon(1e-5));
    CHECK(near(ls.l, {0, 0, 1}));
}

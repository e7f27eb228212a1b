// load_gltf and write_glb on hand-written fixtures (tests/common/fixtures/README.md
// lists what each holds; the expected values below are worked out from it).
#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "support/catch.hpp"
#include "gltf_test_util.hpp"
#include "rasterlab/gltf.hpp"
#include "rasterlab/procedural.hpp"

using namespace rasterlab;
using gltf_test::fixture;
using gltf_test::scratch;

namespace {

std::vector<std::uint8_t> texel(const Image8& img, int x, int y) {
    return {img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2), img.at(x, y, 3)};
}

// Nearest texel for uv in the project's convention (v up, row 0 = bottom):
// no flip, clamped to the edge.
std::vector<std::uint8_t> lookup(const Image8& img, glm::vec2 uv) {
    const int x = std::min(static_cast<int>(uv.x * img.width()), img.width() - 1);
    const int y = std::min(static_cast<int>(uv.y * img.height()), img.height() - 1);
    return texel(img, x, y);
}

const std::vector<std::uint8_t> kRed{255, 0, 0, 255}, kGreen{0, 255, 0, 255}, kBlue{0, 0, 255, 255},
    kWhiteHalf{255, 255, 255, 128};

}  // namespace

TEST_CASE("common.gltf.load.quad.geometry", "[common]") {
    const Scene s = load_gltf(fixture("quad_textured.gltf"));
    REQUIRE(s.meshes.size() == 1);
    CHECK(s.meshes[0].name == "quad");
    REQUIRE(s.meshes[0].primitives.size() == 1);
    const Primitive& p = s.meshes[0].primitives[0];
    const std::vector<glm::vec3> pos{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    CHECK(p.positions == pos);
    CHECK(p.normals == std::vector<glm::vec3>(4, glm::vec3(0, 0, 1)));
    // glTF uvs (0,1) (1,1) (1,0) (0,0) with v down become v' = 1 - v: the
    // vertex at the bottom-left corner of the quad gets (0,0).
    const std::vector<glm::vec2> uv{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    CHECK(p.uvs == uv);
    CHECK(p.tangents.empty());
    CHECK(p.indices == std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
    CHECK(p.material == 0);
    CHECK(triangle_count(s) == 2);
    CHECK(vertex_count(s) == 4);
    CHECK(s.source == fixture("quad_textured.gltf").string());
}

TEST_CASE("common.gltf.load.quad.texture_rows_and_uv_convention", "[common]") {
    const Scene s = load_gltf(fixture("quad_textured.gltf"));
    REQUIRE(s.images.size() == 1);
    const Image8& img = s.images[0].pixels;
    CHECK(s.images[0].name == "quad_2x2");
    REQUIRE(img.width() == 2);
    REQUIRE(img.height() == 2);
    REQUIRE(img.channels() == 4);
    // The PNG stores red, green (top row) then blue, white/128 (bottom row);
    // our row 0 is the bottom.
    CHECK(texel(img, 0, 0) == kBlue);
    CHECK(texel(img, 1, 0) == kWhiteHalf);
    CHECK(texel(img, 0, 1) == kRed);
    CHECK(texel(img, 1, 1) == kGreen);
    // glTF semantics: the vertex with glTF uv (0,0) (vertex 3, top-left of the
    // quad) shows the file's first pixel (red); glTF uv (1,0) (vertex 2) shows
    // green; glTF uv (0,1) (vertex 0) shows the bottom-left pixel (blue).
    // Sampling our uvs with row = v * H and no flip must agree.
    const Primitive& p = s.meshes[0].primitives[0];
    CHECK(lookup(img, p.uvs[3]) == kRed);
    CHECK(lookup(img, p.uvs[2]) == kGreen);
    CHECK(lookup(img, p.uvs[0]) == kBlue);
    CHECK(lookup(img, p.uvs[1]) == kWhiteHalf);
}

TEST_CASE("common.gltf.load.quad.materials_textures_samplers", "[common]") {
    const Scene s = load_gltf(fixture("quad_textured.gltf"));
    REQUIRE(s.textures.size() == 1);
    CHECK(s.textures[0].image == 0);
    CHECK(s.textures[0].sampler.mag == Filter::nearest);
    CHECK(s.textures[0].sampler.min == Filter::linear_mipmap_linear);
    CHECK(s.textures[0].sampler.wrap_s == Wrap::clamp_to_edge);
    CHECK(s.textures[0].sampler.wrap_t == Wrap::mirrored_repeat);
    REQUIRE(s.materials.size() == 2);
    const Material& m = s.materials[0];
    CHECK(m.name == "tinted");
    CHECK(m.base_color_factor == glm::vec4(0.5f, 0.25f, 1.0f, 0.75f));
    CHECK(m.base_color_texture == 0);
    CHECK(m.base_color_texcoord == 0);
    CHECK(m.normal_texture == -1);
    CHECK(m.metallic == 0.125f);
    CHECK(m.roughness == 0.875f);
    CHECK(m.emissive == glm::vec3(0.25f, 0.5f, 0.75f));
    CHECK(m.double_sided);
    CHECK_FALSE(m.unlit);
    CHECK(m.alpha_mode == AlphaMode::mask);
    CHECK(m.alpha_cutoff == 0.25f);
    const Material& flat = s.materials[1];
    CHECK(flat.name == "flat");
    CHECK(flat.unlit);
    // glTF defaults
    CHECK(flat.base_color_factor == glm::vec4(1.0f));
    CHECK(flat.base_color_texture == -1);
    CHECK(flat.metallic == 1.0f);
    CHECK(flat.roughness == 1.0f);
    CHECK(flat.alpha_mode == AlphaMode::opaque);
    CHECK(flat.alpha_cutoff == 0.5f);
    CHECK_FALSE(flat.double_sided);
}

TEST_CASE("common.gltf.load.quad.cameras_lights", "[common]") {
    const Scene s = load_gltf(fixture("quad_textured.gltf"));
    REQUIRE(s.cameras.size() == 2);
    const Camera& c = s.cameras[0];
    CHECK(c.name == "persp");
    CHECK(c.type == Camera::Type::perspective);
    CHECK(c.yfov == 0.75f);
    CHECK(c.aspect == 1.5f);
    CHECK(c.znear == 0.125f);
    CHECK(std::isinf(c.zfar));  // no zfar: infinite projection
    const Camera& o = s.cameras[1];
    CHECK(o.type == Camera::Type::orthographic);
    CHECK(o.xmag == 2.0f);
    CHECK(o.ymag == 1.0f);
    CHECK(o.znear == 0.5f);
    CHECK(o.zfar == 50.0f);
    REQUIRE(s.lights.size() == 2);
    const Light& spot = s.lights[0];
    CHECK(spot.name == "spot");
    CHECK(spot.type == Light::Type::spot);
    CHECK(spot.color == glm::vec3(1.0f, 0.5f, 0.25f));
    CHECK(spot.intensity == 20.0f);
    CHECK(spot.range == 10.0f);
    CHECK(spot.inner_cone == 0.25f);
    CHECK(spot.outer_cone == 0.5f);
    const Light& sun = s.lights[1];
    CHECK(sun.type == Light::Type::directional);
    CHECK(sun.color == glm::vec3(1.0f));
    CHECK(sun.intensity == 1.0f);
    CHECK(std::isinf(sun.range));
}

TEST_CASE("common.gltf.load.quad.nodes", "[common]") {
    const Scene s = load_gltf(fixture("quad_textured.gltf"));
    REQUIRE(s.nodes.size() == 6);
    // Default scene is scene 1 ("main"): roots 0 and 4, in file order.
    CHECK(s.roots == std::vector<int>{0, 4});
    const Node& root = s.nodes[0];
    CHECK(root.name == "root");
    CHECK(root.translation == glm::vec3(1, 2, 3));
    // glTF [x y z w] = [0 0.7071 0 0.7071] -> glm (w, x, y, z)
    CHECK(root.rotation.w == Approx(0.70710678f));
    CHECK(root.rotation.x == 0.0f);
    CHECK(root.rotation.y == Approx(0.70710678f));
    CHECK(root.rotation.z == 0.0f);
    CHECK(root.scale == glm::vec3(2.0f));
    CHECK_FALSE(root.matrix.has_value());
    CHECK(root.children == std::vector<int>{1, 2, 3});
    CHECK(root.mesh == -1);
    // T R S applied to (1,0,0): scale -> (2,0,0); 90 deg about +y takes +x to -z
    // -> (0,0,-2); translate -> (1,2,1).
    const glm::vec4 q = node_local_matrix_glm(root) * glm::vec4(1, 0, 0, 1);
    CHECK(q.x == Approx(1.0f).margin(1e-6));
    CHECK(q.y == Approx(2.0f).margin(1e-6));
    CHECK(q.z == Approx(1.0f).margin(1e-6));

    const Node& quad = s.nodes[1];
    CHECK(quad.mesh == 0);
    REQUIRE(quad.matrix.has_value());
    CHECK((*quad.matrix)[3] == glm::vec4(0, 0, -5, 1));  // column 3 holds the translation
    CHECK((*quad.matrix)[0] == glm::vec4(1, 0, 0, 0));
    CHECK(s.nodes[2].camera == 0);
    CHECK(s.nodes[2].translation == glm::vec3(0, 0, 10));
    CHECK(s.nodes[3].light == 0);
    CHECK(s.nodes[4].light == 1);
    CHECK(s.nodes[5].camera == 1);
    CHECK(s.unsupported == std::vector<std::string>{"multiple scenes (only the default scene is used)"});
}

TEST_CASE("common.gltf.load.strip_fan_and_non_indexed", "[common]") {
    const Scene s = load_gltf(fixture("strip_fan.gltf"));
    REQUIRE(s.meshes.size() == 1);
    const Mesh& m = s.meshes[0];
    REQUIRE(m.primitives.size() == 3);
    // Non-indexed TRIANGLES over 3 vertices: 0 1 2.
    CHECK(m.primitives[0].positions.size() == 3);
    CHECK(m.primitives[0].indices == std::vector<std::uint32_t>{0, 1, 2});
    // Strip over v0..v3: triangle i = (i, i+1+i%2, i+2-i%2) -> (0,1,2), (1,3,2).
    CHECK(m.primitives[1].indices == std::vector<std::uint32_t>{0, 1, 2, 1, 3, 2});
    // Fan over indices [0 1 3 2]: triangle i = (idx[i+1], idx[i+2], idx[0]) -> (1,3,0), (3,2,0).
    CHECK(m.primitives[2].indices == std::vector<std::uint32_t>{1, 3, 0, 3, 2, 0});
    // All of them counter-clockwise seen from +z (the vertices lie in z = 0).
    for (const Primitive& p : m.primitives)
        for (std::size_t t = 0; t < p.indices.size(); t += 3) {
            const glm::vec3 a = p.positions[p.indices[t]], b = p.positions[p.indices[t + 1]],
                            c = p.positions[p.indices[t + 2]];
            CHECK(glm::cross(b - a, c - a).z > 0.0f);
        }
    CHECK(m.primitives[0].normals.empty());
    CHECK(m.primitives[0].uvs.empty());
    CHECK(m.primitives[0].material == -1);
    // No "scenes": the parentless node is the root.
    CHECK(s.roots == std::vector<int>{0});
    CHECK(s.unsupported.empty());
}

TEST_CASE("common.gltf.load.external_buffer", "[common]") {
    const Scene s = load_gltf(fixture("external/triangle.gltf"));
    REQUIRE(s.meshes.size() == 1);
    const Primitive& p = s.meshes[0].primitives[0];
    CHECK(p.positions == std::vector<glm::vec3>{{0, 0, 0}, {2, 0, 0}, {0, 3, 0}});
    CHECK(p.indices == std::vector<std::uint32_t>{0, 1, 2});
}

TEST_CASE("common.gltf.load.unsupported_features_listed", "[common]") {
    const Scene s = load_gltf(fixture("unsupported_features.gltf"));
    const std::vector<std::string> expected{"KHR_materials_clearcoat",
                                            "KHR_texture_transform",
                                            "animations",
                                            "morph targets",
                                            "skins",
                                            "texture coordinate sets other than TEXCOORD_0",
                                            "vertex colours (COLOR_n)"};
    CHECK(s.unsupported == expected);
    // The geometry is still the rest pose, and the RGB image becomes RGBA.
    CHECK(s.meshes[0].primitives[0].positions.size() == 3);
    REQUIRE(s.images.size() == 1);
    CHECK(texel(s.images[0].pixels, 0, 0) == std::vector<std::uint8_t>{10, 20, 30, 255});
    CHECK(s.materials[0].base_color_texcoord == 1);
}

namespace {

// A scene with one of everything write_glb writes, all values exactly
// representable so a round trip must reproduce them bit for bit.
Scene sample_scene() {
    Scene s;
    Mesh cube = make_cube(2.0f, 0);
    Mesh sphere = make_uv_sphere(16, 8, 0.5f, glm::vec3(1, 2, 3), 1);  // uvs j/16, i/8: exact
    sphere.primitives[0].tangents.assign(sphere.primitives[0].positions.size(), glm::vec4(1, 0, 0, -1));
    Primitive bare;  // positions and indices only
    bare.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    bare.indices = {0, 1, 2};
    sphere.primitives.push_back(bare);
    s.meshes = {cube, sphere};
    Material a;
    a.name = "a";
    a.base_color_factor = glm::vec4(0.5f, 0.25f, 0.125f, 1.0f);
    a.base_color_texture = 0;
    a.metallic = 0.0f;
    a.roughness = 0.5f;
    a.double_sided = true;
    Material b;
    b.name = "b";
    b.unlit = true;
    b.normal_texture = 0;
    b.normal_scale = 0.5f;
    b.alpha_mode = AlphaMode::blend;
    b.emissive = glm::vec3(1, 0, 0.5f);
    s.materials = {a, b};
    Image8 img(3, 2, 4);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 3; ++x)
            for (int c = 0; c < 4; ++c) img.at(x, y, c) = static_cast<std::uint8_t>(40 * y + 10 * x + c);
    s.images = {TextureImage{"tex3x2", img}};
    Texture t;
    t.image = 0;
    t.sampler = Sampler{Wrap::mirrored_repeat, Wrap::clamp_to_edge, Filter::nearest, Filter::nearest_mipmap_linear};
    s.textures = {t};
    Camera cam;
    cam.name = "cam";
    cam.yfov = 0.5f;
    cam.aspect = 2.0f;
    cam.znear = 0.25f;
    cam.zfar = 64.0f;
    Camera ortho;
    ortho.type = Camera::Type::orthographic;
    ortho.xmag = 3;
    ortho.ymag = 2;
    ortho.znear = 1;
    ortho.zfar = 9;
    s.cameras = {cam, ortho};
    Light spot;
    spot.name = "spot";
    spot.type = Light::Type::spot;
    spot.color = glm::vec3(1, 0.5f, 0.25f);
    spot.intensity = 12;
    spot.range = 7;
    spot.inner_cone = 0.25f;
    spot.outer_cone = 0.5f;
    s.lights = {spot};
    Node n0;
    n0.name = "cube";
    n0.mesh = 0;
    n0.translation = glm::vec3(1, 2, 3);
    n0.rotation = glm::quat(0.5f, 0.5f, 0.5f, 0.5f);
    n0.scale = glm::vec3(2, 4, 8);
    n0.children = {1, 2};
    Node n1;
    n1.mesh = 1;
    glm::mat4 m(1.0f);
    m[3] = glm::vec4(4, 5, 6, 1);
    m[0][1] = 2.0f;
    n1.matrix = m;
    Node n2;
    n2.camera = 0;
    n2.light = 0;
    Node n3;
    n3.camera = 1;
    s.nodes = {n0, n1, n2, n3};
    s.roots = {0, 3};
    return s;
}

void check_same_geometry(const Scene& a, const Scene& b) {
    REQUIRE(a.meshes.size() == b.meshes.size());
    for (std::size_t i = 0; i < a.meshes.size(); ++i) {
        CHECK(a.meshes[i].name == b.meshes[i].name);
        REQUIRE(a.meshes[i].primitives.size() == b.meshes[i].primitives.size());
        for (std::size_t k = 0; k < a.meshes[i].primitives.size(); ++k) {
            const Primitive& p = a.meshes[i].primitives[k];
            const Primitive& q = b.meshes[i].primitives[k];
            CHECK(p.positions == q.positions);
            CHECK(p.normals == q.normals);
            CHECK(p.uvs == q.uvs);
            CHECK(p.tangents == q.tangents);
            CHECK(p.indices == q.indices);
            CHECK(p.material == q.material);
        }
    }
}

}  // namespace

TEST_CASE("common.gltf.write_glb.roundtrip", "[common]") {
    const Scene s = sample_scene();
    const auto path = scratch("roundtrip.glb");
    write_glb(path, s);
    const Scene r = load_gltf(path);
    check_same_geometry(s, r);
    REQUIRE(r.images.size() == 1);
    CHECK(r.images[0].name == "tex3x2");
    CHECK(r.images[0].pixels == s.images[0].pixels);  // rows flipped on write and again on read
    REQUIRE(r.textures.size() == 1);
    CHECK(r.textures[0].image == 0);
    CHECK(r.textures[0].sampler.wrap_s == Wrap::mirrored_repeat);
    CHECK(r.textures[0].sampler.wrap_t == Wrap::clamp_to_edge);
    CHECK(r.textures[0].sampler.mag == Filter::nearest);
    CHECK(r.textures[0].sampler.min == Filter::nearest_mipmap_linear);
    REQUIRE(r.materials.size() == 2);
    CHECK(r.materials[0].name == "a");
    CHECK(r.materials[0].base_color_factor == s.materials[0].base_color_factor);
    CHECK(r.materials[0].base_color_texture == 0);
    CHECK(r.materials[0].metallic == 0.0f);
    CHECK(r.materials[0].roughness == 0.5f);
    CHECK(r.materials[0].double_sided);
    CHECK(r.materials[1].unlit);
    CHECK(r.materials[1].normal_texture == 0);
    CHECK(r.materials[1].normal_scale == 0.5f);
    CHECK(r.materials[1].alpha_mode == AlphaMode::blend);
    CHECK(r.materials[1].emissive == glm::vec3(1, 0, 0.5f));
    REQUIRE(r.cameras.size() == 2);
    CHECK(r.cameras[0].name == "cam");
    CHECK(r.cameras[0].yfov == 0.5f);
    CHECK(r.cameras[0].aspect == 2.0f);
    CHECK(r.cameras[0].znear == 0.25f);
    CHECK(r.cameras[0].zfar == 64.0f);
    CHECK(r.cameras[1].type == Camera::Type::orthographic);
    CHECK(r.cameras[1].xmag == 3.0f);
    CHECK(r.cameras[1].zfar == 9.0f);
    REQUIRE(r.lights.size() == 1);
    CHECK(r.lights[0].name == "spot");
    CHECK(r.lights[0].type == Light::Type::spot);
    CHECK(r.lights[0].color == glm::vec3(1, 0.5f, 0.25f));
    CHECK(r.lights[0].intensity == 12.0f);
    CHECK(r.lights[0].range == 7.0f);
    CHECK(r.lights[0].inner_cone == 0.25f);
    CHECK(r.lights[0].outer_cone == 0.5f);
    REQUIRE(r.nodes.size() == 4);
    CHECK(r.nodes[0].name == "cube");
    CHECK(r.nodes[0].translation == glm::vec3(1, 2, 3));
    CHECK(r.nodes[0].rotation == glm::quat(0.5f, 0.5f, 0.5f, 0.5f));
    CHECK(r.nodes[0].scale == glm::vec3(2, 4, 8));
    CHECK(r.nodes[0].children == std::vector<int>{1, 2});
    REQUIRE(r.nodes[1].matrix.has_value());
    CHECK(*r.nodes[1].matrix == *s.nodes[1].matrix);
    CHECK(r.nodes[2].camera == 0);
    CHECK(r.nodes[2].light == 0);
    CHECK(r.nodes[3].camera == 1);
    CHECK(r.roots == std::vector<int>{0, 3});
    CHECK(r.unsupported.empty());
}

TEST_CASE("common.gltf.write_glb.benchmark_roundtrip", "[common]") {
    const Scene s = make_benchmark_scene();
    const auto path = scratch("benchmark.glb");
    write_glb(path, s);
    const Scene r = load_gltf(path);
    check_same_geometry(s, r);  // the benchmark uvs are short dyadic numbers: 1-(1-v) is exact
    REQUIRE(r.images.size() == 1);
    CHECK(r.images[0].pixels == s.images[0].pixels);
    CHECK(r.nodes.size() == 4);
    CHECK(r.nodes[2].rotation == s.nodes[2].rotation);
    CHECK(r.cameras[0].yfov == s.cameras[0].yfov);
    CHECK(r.lights[0].intensity == 30.0f);
    CHECK(r.roots == s.roots);
}

TEST_CASE("common.gltf.load.format_by_magic_not_name", "[common]") {
    // A .glb saved under a .gltf name still loads: the magic bytes decide.
    write_glb(scratch("magic.glb"), sample_scene());
    const auto renamed = gltf_test::write_file("magic_really_glb.gltf", gltf_test::read_bytes(scratch("magic.glb")));
    const Scene r = load_gltf(renamed);
    CHECK(r.meshes.size() == 2);
}

TEST_CASE("common.gltf.write_glb.errors", "[common]") {
    Scene s = sample_scene();
    CHECK_THROWS_AS(write_glb(scratch("no_such_dir") / "x.glb", s), InputError);
    s.meshes[0].primitives[0].indices.push_back(999);
    s.meshes[0].primitives[0].indices.push_back(0);
    s.meshes[0].primitives[0].indices.push_back(0);
    CHECK_THROWS_AS(write_glb(scratch("bad_scene.glb"), s), rasterlab::Error);
}

// Bad glTF input: every case must be one rasterlab::InputError naming the
// file with a precise one-line reason, never a crash or another exception.
// Broken files are made here, in scratch, from MiniGltf (gltf_test_util.hpp)
// or from a good file written by write_glb.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <string>

#include "support/catch.hpp"

#include "gltf_test_util.hpp"
#include "rasterlab/gltf.hpp"
#include "rasterlab/procedural.hpp"

using namespace rasterlab;
using gltf_test::fixture;
using gltf_test::load_error;
using gltf_test::MiniGltf;
using gltf_test::scratch;
using gltf_test::write_file;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::StartsWith;

TEST_CASE("common.gltf.errors.mini_baseline_loads", "[common]") {
    // The builder's default file is valid, so each case below fails for its one change.
    const Scene s = load_gltf(MiniGltf{}.write("baseline.gltf"));
    REQUIRE(s.meshes.size() == 1);
    CHECK(s.meshes[0].primitives[0].positions.size() == 8);
    CHECK(s.meshes[0].primitives[0].indices == std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2});
    MiniGltf narrow;
    narrow.index_ctype = 5121;  // UNSIGNED_BYTE
    CHECK(load_gltf(narrow.write("baseline_u8.gltf")).meshes[0].primitives[0].indices ==
          std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2});
    narrow.index_ctype = 5123;  // UNSIGNED_SHORT
    CHECK(load_gltf(narrow.write("baseline_u16.gltf")).meshes[0].primitives[0].indices ==
          std::vector<std::uint32_t>{0, 2, 1, 0, 3, 2});
}

TEST_CASE("common.gltf.errors.file_level", "[common]") {
    CHECK(load_error(scratch("does_not_exist.gltf")) == "file not found");
    CHECK(load_error(write_file("empty.gltf", "")) == "empty file");
    CHECK(load_error(rasterlab::scratch_dir("gltf")) == "not a regular file");
    CHECK_THAT(load_error(write_file("garbage.gltf", "{ this is not json")), StartsWith("invalid JSON: "));
    // A good file cut in half.
    const std::string good = gltf_test::read_bytes(fixture("quad_textured.gltf"));
    CHECK_THAT(load_error(write_file("truncated.gltf", good.substr(0, good.size() / 2))),
               StartsWith("invalid JSON: "));
    CHECK(load_error(write_file("no_meshes.gltf", R"({"asset":{"version":"2.0"}})")) == "no meshes");
    CHECK(load_error(write_file("no_meshes2.gltf", R"({"asset":{"version":"2.0"},"meshes":[]})")) == "no meshes");
    CHECK_THAT(load_error(fixture("external/missing_buffer.gltf")), ContainsSubstring("does_not_exist.bin"));
}

TEST_CASE("common.gltf.errors.truncated_glb", "[common]") {
    Scene small;
    small.meshes = {make_cube()};
    small.nodes.resize(1);
    small.nodes[0].mesh = 0;
    small.roots = {0};
    write_glb(scratch("good.glb"), small);
    const std::string good = gltf_test::read_bytes(scratch("good.glb"));
    REQUIRE(good.size() > 100);
    REQUIRE(load_gltf(scratch("good.glb")).meshes.size() == 1);
    CHECK_THAT(load_error(write_file("cut_half.glb", good.substr(0, good.size() / 2))),
               StartsWith("truncated .glb: header says " + std::to_string(good.size()) + " bytes, file has " +
                          std::to_string(good.size() / 2)));
    CHECK(load_error(write_file("cut_8.glb", good.substr(0, 8))) == "truncated .glb: 8 bytes, the header alone needs 12");
    CHECK_THAT(load_error(write_file("cut_last_byte.glb", good.substr(0, good.size() - 1))),
               StartsWith("truncated .glb"));
    // Header length patched to match a cut file: the chunk lengths now overrun.
    std::string cut = good.substr(0, good.size() - 16);
    const std::uint32_t len = static_cast<std::uint32_t>(cut.size());
    std::memcpy(&cut[8], &len, 4);
    CHECK_THAT(load_error(write_file("cut_patched.glb", cut)), StartsWith("truncated .glb: BIN chunk needs"));
    std::string v1 = good;
    v1[4] = 1;
    CHECK(load_error(write_file("version1.glb", v1)) == "unsupported .glb version 1 (only glTF 2.0)");
}

TEST_CASE("common.gltf.errors.index_out_of_range", "[common]") {
    MiniGltf g;
    g.indices = {0, 1, 17};
    CHECK(load_error(g.write("index17.gltf")) == "mesh 'M' primitive 0: index 17 >= vertex count 8");
}

TEST_CASE("common.gltf.errors.huge_index", "[common][extreme]") {
    MiniGltf g;
    g.indices = {0, 1, 0xFFFFFFFFu};
    CHECK(load_error(g.write("index_max.gltf")) == "mesh 'M' primitive 0: index 4294967295 >= vertex count 8");
    g.index_ctype = 5123;
    g.indices = {0, 1, 0xFFFFu};
    CHECK(load_error(g.write("index_u16_max.gltf")) == "mesh 'M' primitive 0: index 65535 >= vertex count 8");
}

TEST_CASE("common.gltf.errors.accessor_out_of_bounds", "[common]") {
    MiniGltf g;
    g.position_count = 9;  // 9 * 12 bytes > 96
    CHECK_THAT(load_error(g.write("count9.gltf")),
               StartsWith("mesh 'M' primitive 0: POSITION (accessor 0): 9 elements of 12 bytes from offset 0 exceed "
                          "bufferView 0 (96 bytes)"));
    g.position_count = -1;
    g.position_offset = 4;  // 8 elements from byte 4 overrun by 4 bytes
    CHECK_THAT(load_error(g.write("offset4.gltf")), ContainsSubstring("exceed bufferView 0"));
}

TEST_CASE("common.gltf.errors.huge_counts_and_offsets", "[common][extreme]") {
    MiniGltf g;
    g.position_count = 1LL << 40;  // would be 12 TiB: must be refused before any allocation
    CHECK_THAT(load_error(g.write("count_2_40.gltf")), ContainsSubstring("exceed bufferView 0"));
    g.position_count = 0x7FFFFFFFFFFFFFFFLL;  // (count - 1) * stride overflows 64 bits
    CHECK_THAT(load_error(g.write("count_max.gltf")), ContainsSubstring("exceed bufferView 0"));
    g.position_count = -1;
    g.position_offset = 0x7FFFFFFFFFFFFFF0LL;
    CHECK_THAT(load_error(g.write("offset_max.gltf")), ContainsSubstring("exceed bufferView 0"));
}

TEST_CASE("common.gltf.errors.non_triangle_modes", "[common]") {
    MiniGltf g;
    g.mesh_name = "X";
    g.mode = 1;
    CHECK(load_error(g.write("lines.gltf")) == "mesh 'X' primitive 0: mode LINES is not supported (triangles only)");
    g.mode = 0;
    CHECK(load_error(g.write("points.gltf")) == "mesh 'X' primitive 0: mode POINTS is not supported (triangles only)");
    g.mode = 3;
    CHECK(load_error(g.write("line_strip.gltf")) ==
          "mesh 'X' primitive 0: mode LINE_STRIP is not supported (triangles only)");
    g.mode = 9;
    CHECK(load_error(g.write("mode9.gltf")) == "mesh 'X' primitive 0: unknown mode 9");
}

TEST_CASE("common.gltf.errors.non_finite_positions", "[common][extreme]") {
    MiniGltf g;
    g.positions[3 * 3 + 1] = std::numeric_limits<float>::quiet_NaN();
    CHECK(load_error(g.write("nan.gltf")) == "mesh 'M' primitive 0: position 3 is NaN");
    MiniGltf h;
    h.positions[2 * 3] = -std::numeric_limits<float>::infinity();
    CHECK(load_error(h.write("inf.gltf")) == "mesh 'M' primitive 0: position 2 is infinite");
    // Huge but finite values load.
    MiniGltf big;
    big.positions[0] = 3.0e38f;
    CHECK(load_gltf(big.write("huge_finite.gltf")).meshes[0].primitives[0].positions[0].x == 3.0e38f);
}

TEST_CASE("common.gltf.errors.attributes", "[common]") {
    MiniGltf g;
    g.attributes = R"({"NORMAL":0})";
    CHECK(load_error(g.write("no_position.gltf")) == "mesh 'M' primitive 0: has no POSITION attribute");

    MiniGltf v2;
    v2.position_type = "VEC2";
    CHECK(load_error(v2.write("pos_vec2.gltf")) ==
          "mesh 'M' primitive 0: POSITION must be VEC3 of FLOAT (got VEC2 of FLOAT)");

    MiniGltf us;
    us.position_ctype = 5123;
    us.position_count = 8;
    CHECK(load_error(us.write("pos_ushort.gltf")) ==
          "mesh 'M' primitive 0: POSITION must be VEC3 of FLOAT (got VEC3 of UNSIGNED_SHORT)");

    MiniGltf fi;
    fi.index_ctype = 5126;
    CHECK(load_error(fi.write("index_float.gltf")) ==
          "mesh 'M' primitive 0: indices must be SCALAR of UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT (got "
          "SCALAR of FLOAT)");

    MiniGltf cnt;  // NORMAL with 2 elements for 8 positions
    cnt.extra_accessors = R"(,{"bufferView":0,"componentType":5126,"count":2,"type":"VEC3"})";
    cnt.attributes = R"({"POSITION":0,"NORMAL":2})";
    CHECK(load_error(cnt.write("normal_count.gltf")) == "mesh 'M' primitive 0: NORMAL has 2 elements, POSITION has 8");

    MiniGltf acc;
    acc.attributes = R"({"POSITION":7})";
    CHECK_THAT(load_error(acc.write("accessor7.gltf")), ContainsSubstring("accessor"));

    MiniGltf sparse;
    sparse.accessor0_extra =
        R"(,"sparse":{"count":1,"indices":{"bufferView":1,"componentType":5125},"values":{"bufferView":0}})";
    CHECK_THAT(load_error(sparse.write("sparse.gltf")), ContainsSubstring("sparse accessors are not supported"));
}

TEST_CASE("common.gltf.errors.index_count", "[common]") {
    MiniGltf g;
    g.indices = {0, 1, 2, 3};
    CHECK(load_error(g.write("index4.gltf")) == "mesh 'M' primitive 0: index count 4 is not a multiple of 3");
    MiniGltf n;
    n.indexed = false;  // 8 vertices drawn as a list
    CHECK(load_error(n.write("vertex8.gltf")) == "mesh 'M' primitive 0: vertex count 8 is not a multiple of 3");
}

TEST_CASE("common.gltf.errors.extensions", "[common]") {
    MiniGltf d;
    d.top_extra = R"(,"extensionsUsed":["KHR_draco_mesh_compression"],"extensionsRequired":["KHR_draco_mesh_compression"])";
    CHECK_THAT(load_error(d.write("draco_required.gltf")), ContainsSubstring("KHR_draco_mesh_compression is not supported"));

    MiniGltf dp;  // draco on a primitive, not required
    dp.top_extra = R"(,"extensionsUsed":["KHR_draco_mesh_compression"])";
    dp.primitive_extra = R"(,"extensions":{"KHR_draco_mesh_compression":{"bufferView":0,"attributes":{"POSITION":0}}})";
    CHECK_THAT(load_error(dp.write("draco_primitive.gltf")), ContainsSubstring("KHR_draco_mesh_compression is not supported"));

    MiniGltf r;
    r.top_extra = R"(,"extensionsUsed":["EXT_made_up"],"extensionsRequired":["EXT_made_up"])";
    CHECK(load_error(r.write("required_unknown.gltf")) == "required extension EXT_made_up is not supported");

    MiniGltf ok;  // required but supported
    ok.top_extra = R"(,"extensionsUsed":["KHR_materials_unlit"],"extensionsRequired":["KHR_materials_unlit"])";
    CHECK(load_gltf(ok.write("required_unlit.gltf")).meshes.size() == 1);

    MiniGltf used;  // used, not required, unknown: listed
    used.top_extra = R"(,"extensionsUsed":["EXT_made_up"])";
    CHECK(load_gltf(used.write("used_unknown.gltf")).unsupported == std::vector<std::string>{"EXT_made_up"});
}

TEST_CASE("common.gltf.errors.references", "[common]") {
    MiniGltf mat;
    mat.primitive_extra = R"(,"material":3)";
    CHECK(load_error(mat.write("material3.gltf")) ==
          "mesh 'M' primitive 0: material 3 out of range (file has 0 materials)");

    MiniGltf node;
    node.nodes = R"([{"mesh":5}])";
    CHECK(load_error(node.write("node_mesh5.gltf")) == "node 0: mesh 5 out of range (file has 1 meshes)");

    MiniGltf child;
    child.nodes = R"([{"mesh":0,"children":[4]}])";
    CHECK(load_error(child.write("child4.gltf")) == "node 0: child 4 out of range (file has 1 nodes)");

    MiniGltf scene;
    scene.scenes = R"([{"nodes":[2]}])";
    CHECK(load_error(scene.write("scene_node2.gltf")) == "scene 0: node 2 out of range (file has 1 nodes)");

    MiniGltf nothing;  // meshes exist but no node draws one
    nothing.nodes = R"([{}])";
    CHECK(load_error(nothing.write("nothing_drawn.gltf")) ==
          "the default scene has no node with a mesh (nothing to draw)");
}

TEST_CASE("common.gltf.errors.node_graph", "[common][extreme]") {
    MiniGltf self;
    self.nodes = R"([{"mesh":0,"children":[0]}])";
    CHECK(load_error(self.write("self_child.gltf")) == "node 0 is its own child");

    MiniGltf cycle;
    cycle.nodes = R"([{"mesh":0,"children":[1]},{"children":[2]},{"children":[0]}])";
    CHECK_THAT(load_error(cycle.write("cycle.gltf")), ContainsSubstring("cycle"));

    MiniGltf two;
    two.nodes = R"([{"mesh":0,"children":[2]},{"children":[2]},{}])";
    two.scenes = R"([{"nodes":[0,1]}])";
    CHECK(load_error(two.write("two_parents.gltf")) == "node 2 has two parents (nodes 0 and 1)");

    MiniGltf root_child;
    root_child.nodes = R"([{"mesh":0,"children":[1]},{}])";
    root_child.scenes = R"([{"nodes":[0,1]}])";
    CHECK(load_error(root_child.write("root_is_child.gltf")) == "scene 0: root node 1 is a child of node 0");
}

TEST_CASE("common.gltf.errors.bad_image", "[common]") {
    MiniGltf g;
    g.top_extra = R"(,"images":[{"uri":"data:image/png;base64,AAAAAAAA"}],"textures":[{"source":0}])";
    const std::string reason = load_error(g.write("bad_png.gltf"));
    CHECK_FALSE(reason.empty());
    MiniGltf missing;
    missing.top_extra = R"(,"images":[{"uri":"no_such_image.png"}])";
    CHECK_THAT(load_error(missing.write("missing_png.gltf")), ContainsSubstring("no_such_image.png"));
}

namespace {

// Every index a loaded scene holds is in range: what "load or fail cleanly" must guarantee.
void check_consistent(const Scene& s) {
    for (const Mesh& m : s.meshes)
        for (const Primitive& p : m.primitives) {
            REQUIRE(p.indices.size() % 3 == 0);
            for (std::uint32_t k : p.indices) REQUIRE(k < p.positions.size());
            REQUIRE((p.normals.empty() || p.normals.size() == p.positions.size()));
            REQUIRE((p.uvs.empty() || p.uvs.size() == p.positions.size()));
            REQUIRE((p.material >= -1 && p.material < static_cast<int>(s.materials.size())));
        }
    for (const Node& n : s.nodes) {
        REQUIRE(n.mesh < static_cast<int>(s.meshes.size()));
        for (int c : n.children) REQUIRE((c >= 0 && c < static_cast<int>(s.nodes.size())));
    }
    for (const Texture& t : s.textures) REQUIRE(t.image < static_cast<int>(s.images.size()));
    for (const TextureImage& im : s.images) REQUIRE(im.pixels.channels() == 4);
}

}  // namespace

TEST_CASE("common.gltf.assimp_testmodels.load_or_fail_cleanly", "[common][extreme]") {
    // Debian's assimp-testmodels (apt-get install assimp-testmodels): real and
    // deliberately broken glTF 2.0 files.
    const std::filesystem::path root = "/usr/share/assimp/models/glTF2";
    if (!std::filesystem::is_directory(root)) {
        WARN("skipped: " << root << " not found (apt-get install assimp-testmodels)");
        return;
    }
    int loaded = 0, refused = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
        const std::string ext = e.path().extension().string();
        if (ext != ".gltf" && ext != ".glb") continue;
        INFO(e.path().string());
        try {
            const Scene s = load_gltf(e.path());
            check_consistent(s);
            ++loaded;
        } catch (const InputError& err) {
            CHECK(err.where() == e.path().string());
            CHECK_FALSE(err.reason().empty());
            CHECK(err.reason().find('\n') == std::string::npos);
            ++refused;
        }
    }
    CHECK(loaded > 0);
    CHECK(refused > 0);
    // A few with known content.
    const auto box = root / "BoxTextured-glTF" / "BoxTextured.gltf";
    if (std::filesystem::exists(box)) {
        const Scene s = load_gltf(box);
        CHECK(triangle_count(s) == 12);  // a box: 6 faces x 2 triangles
        CHECK(vertex_count(s) == 24);    // 4 vertices per face
        REQUIRE(s.images.size() == 1);
    }
    const auto oob = root / "IndexOutOfRange" / "IndexOutOfRange.gltf";
    if (std::filesystem::exists(oob)) CHECK_THAT(load_error(oob), ContainsSubstring(">= vertex count 24"));
    const auto inf = root / "BoxWithInfinites-glTF-Binary" / "BoxWithInfinites.glb";
    if (std::filesystem::exists(inf)) CHECK_THAT(load_error(inf), ContainsSubstring("is infinite"));
    const auto lines = root / "glTF-Asset-Generator" / "Mesh_PrimitiveMode" / "Mesh_PrimitiveMode_01.gltf";
    if (std::filesystem::exists(lines)) CHECK_THAT(load_error(lines), ContainsSubstring("mode LINES is not supported"));
}

TEST_CASE("common.gltf.errors.light_values", "[common][extreme]") {
    // KHR_lights_punctual values outside their ranges are refused by name, not drawn as
    // negative or NaN light. (tinygltf parses the extension without checking ranges.)
    auto with_light = [](const std::string& light_json, const std::string& name) {
        MiniGltf g;
        g.top_extra = R"(,"extensionsUsed":["KHR_lights_punctual"],"extensions":{"KHR_lights_punctual":{"lights":[)" +
                      light_json + "]}}";
        return g.write(name);
    };
    const Scene ok = load_gltf(with_light(R"({"type":"spot","intensity":2,"spot":{"innerConeAngle":0.1,"outerConeAngle":0.5}})",
                                          "light_ok.gltf"));
    REQUIRE(ok.lights.size() == 1);
    CHECK(ok.lights[0].intensity == 2.0f);
    CHECK(load_error(with_light(R"({"type":"point","intensity":-1})", "light_negative.gltf")) ==
          "light 0: intensity must be finite and non-negative (it is -1.000000)");
    CHECK(load_error(with_light(R"({"type":"point","color":[1,-0.5,1]})", "light_colour.gltf")) ==
          "light 0: color must be finite and non-negative");
    CHECK(load_error(with_light(R"({"type":"point","range":-3})", "light_range.gltf")) ==
          "light 0: range must be positive (it is -3.000000)");
    CHECK_THAT(load_error(with_light(R"({"type":"spot","spot":{"innerConeAngle":0.6,"outerConeAngle":0.5}})",
                                     "light_cone_order.gltf")),
               StartsWith("light 0: spot cone angles must satisfy"));
    CHECK_THAT(load_error(with_light(R"({"type":"spot","spot":{"outerConeAngle":2.0}})", "light_cone_wide.gltf")),
               StartsWith("light 0: spot cone angles must satisfy"));
}

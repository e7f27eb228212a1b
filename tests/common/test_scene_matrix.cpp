// node_local_matrix_glm (scene.hpp): GLM's glm::translate · glm::mat4_cast ·
// glm::scale against a matrix written out by hand for a quaternion whose
// rotation matrix is exact, and bit for bit against T·R·S composed from
// matrices filled entry by entry (the code it replaced) for the benchmark
// scene's nodes and for random nodes.
#include <cstring>
#include <random>

#include "support/catch.hpp"
#include "rasterlab/procedural.hpp"
#include "rasterlab/scene.hpp"

using namespace rasterlab;

namespace {

// T·R·S with T and S filled entry by entry, multiplied in the same order.
glm::mat4 trs_by_entries(const Node& n) {
    glm::mat4 t(1.0f);
    t[3] = glm::vec4(n.translation, 1.0f);
    glm::mat4 s(1.0f);
    s[0][0] = n.scale.x;
    s[1][1] = n.scale.y;
    s[2][2] = n.scale.z;
    return t * glm::mat4_cast(n.rotation) * s;
}

bool same_bits(const glm::mat4& a, const glm::mat4& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

TEST_CASE("common.scene.node_matrix.hand_computed", "[common]") {
    // q = (w, x, y, z) = (1/2, 1/2, 1/2, 1/2): 120° about (1, 1, 1), which sends x to y,
    // y to z and z to x; every entry of its matrix is 0 or 1 exactly in float.
    Node n;
    n.translation = {5.0f, 6.0f, 7.0f};
    n.rotation = glm::quat(0.5f, 0.5f, 0.5f, 0.5f);
    n.scale = {2.0f, 3.0f, 4.0f};
    const glm::mat4 m = node_local_matrix_glm(n);
    // Columns (GLM is column-major): x scaled by 2 then turned to y, y·3 to z, z·4 to x.
    const glm::mat4 expected(glm::vec4(0, 2, 0, 0), glm::vec4(0, 0, 3, 0), glm::vec4(4, 0, 0, 0),
                             glm::vec4(5, 6, 7, 1));
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) {
            INFO("column " << c << ", row " << r);
            CHECK(m[c][r] == expected[c][r]);
        }
    // A point: (1, 1, 1) -> S (2, 3, 4) -> R (4, 2, 3) -> T (9, 8, 10).
    CHECK(m * glm::vec4(1, 1, 1, 1) == glm::vec4(9, 8, 10, 1));

    // The file's matrix, when given, is returned untouched.
    n.matrix = expected * 2.0f;
    CHECK(same_bits(node_local_matrix_glm(n), expected * 2.0f));
}

TEST_CASE("common.scene.node_matrix.bit_identical_to_entries", "[common]") {
    const Scene scene = make_benchmark_scene();
    REQUIRE(!scene.nodes.empty());
    for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
        INFO("benchmark node " << i);
        CHECK(same_bits(node_local_matrix_glm(scene.nodes[i]), scene.nodes[i].matrix ? *scene.nodes[i].matrix
                                                                                      : trs_by_entries(scene.nodes[i])));
    }
    std::mt19937 rng(19);
    std::uniform_real_distribution<float> u(-3.0f, 3.0f), pos(0.05f, 3.0f);
    int bit_diffs_negative = 0;
    for (int k = 0; k < 2000; ++k) {
        INFO("random node " << k);
        Node n;
        n.translation = {u(rng), u(rng), u(rng)};
        n.rotation = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
        n.scale = {pos(rng), pos(rng), pos(rng)};
        CHECK(same_bits(node_local_matrix_glm(n), trs_by_entries(n)));
        // A negative scale (a mirror): glm::scale's 0·s off the diagonal is -0, so exact
        // zeros of the product may come out -0. The values are equal; only signs of zeros differ.
        n.scale.x = -n.scale.x;
        const glm::mat4 a = node_local_matrix_glm(n), b = trs_by_entries(n);
        CHECK(a == b);
        bit_diffs_negative += !same_bits(a, b);
    }
    INFO("negative-scale nodes whose matrices differ in the sign of a zero: " << bit_diffs_negative);
    SUCCEED();
}

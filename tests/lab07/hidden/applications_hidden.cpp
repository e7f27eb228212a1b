// Lab 7 part 2, hidden tests. Expected values: an analytic function of direction
// (the maps are built from it), the analytic tangent of a UV sphere.
#include "support/catch.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "07_textures/bump.hpp"
#include "07_textures/envmap.hpp"
#include "rasterlab/procedural.hpp"

using namespace rasterlab;
using namespace rasterlab::lab7;

TEST_CASE("lab7.hidden.cube_and_latlong_agree", "[lab07][task:T18][hidden][points:1]") {
    // f(d) = 0.5 + 0.4·(0.6x + 0.3y − 0.74z): |∇f| ≤ 0.4. Both maps store f at their texel
    // centres; a bilinear lookup is a convex combination of taps whose centres lie within two
    // texel diagonals of d (cube 64²: a texel spans ≤ 2/64 rad, diagonal ≤ 0.044; lat-long
    // 256 × 128: ≤ 2π/256 by π/128, diagonal ≤ 0.035; a seam tap is the neighbour's nearest
    // texel), so |lookup − f(d)| ≤ 2 · 0.044 · 0.4 ≈ 0.035.
    const auto f = [](const glm::dvec3& d) {
        return Texel(static_cast<float>(0.5 + 0.4 * (0.6 * d.x + 0.3 * d.y - 0.74 * d.z)), 0.0f, 0.0f, 1.0f);
    };
    EnvironmentMap ll;
    ll.latlong = latlong_map_from(256, 128, f);
    EnvironmentMap cb;
    cb.kind = EnvironmentMap::Kind::cube;
    cb.cube = cube_map_from(64, f);
    std::mt19937 rng(21);
    std::normal_distribution<double> g(0, 1);
    for (int n = 0; n < 5000; ++n) {
        INFO("direction " << n);
        glm::dvec3 d(g(rng), g(rng), g(rng));
        d = glm::normalize(d);
        const float want = f(d).x;
        CHECK(cb.sample(d).x == Approx(want).margin(0.035));
        if (std::abs(d.y) < 0.95) CHECK(ll.sample(d).x == Approx(want).margin(0.035));
    }
}

TEST_CASE("lab7.hidden.sphere_vertex_tangents", "[lab07][task:T22][hidden][points:1]") {
    // make_uv_sphere: n = (sinθ cosφ, cosθ, sinθ sinφ), u = φ/2π → ∂p/∂u ∝ (−sinφ, 0, cosφ).
    const Mesh s = make_uv_sphere(64, 32, 1.0f);
    const Primitive& p = s.primitives[0];
    const std::vector<glm::vec4> t = vertex_tangents(p.positions, p.normals, p.uvs, p.indices);
    REQUIRE(t.size() == p.positions.size());
    for (int i = 4; i <= 28; ++i)      // away from the poles
        for (int j = 1; j < 64; ++j) {  // away from the seam column
            const std::size_t k = static_cast<std::size_t>(i * 65 + j);
            const double phi = 2 * std::numbers::pi * j / 64;
            const glm::vec3 want(static_cast<float>(-std::sin(phi)), 0.0f, static_cast<float>(std::cos(phi)));
            INFO("vertex " << i << "," << j);
            // The mesh's tangents are chords averaged over the triangles of the vertex, not the
            // analytic tangent: a discretisation error that grows toward the poles (ring
            // spacing π/32; the reference measures at most 0.0036, at θ = π/8). Bound 0.01; a
            // wrong axis, sign or missing Gram–Schmidt is off by > 0.1.
            CHECK(glm::length(glm::vec3(t[k]) - want) < 0.01f);
            CHECK(std::abs(t[k].w) == 1.0f);
            // B = w·cross(N, T) points along +v = increasing θ (downward): its y is ≤ 0.
            CHECK(t[k].w * glm::cross(p.normals[k], glm::vec3(t[k])).y <= 1e-6f);
        }
}

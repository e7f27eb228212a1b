// Lab7.T20–T25 — tangent frames, normal, bump and displacement mapping.
// Expected values: hand-solved planes, the analytic normal of a displaced
// plane, orthonormality, and the face normals of a finely displaced mesh
// (computed here with a cross product, independently of the code under test).
#include "support/catch.hpp"

#include <cmath>
#include <random>

#include "07_textures/bump.hpp"
#include "lab07_util.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/procedural.hpp"

using namespace lab7test;

namespace {

bool near3(glm::vec3 a, glm::vec3 b, float eps) { return glm::length(a - b) <= eps; }

void check_orthonormal(const Frame& f, float eps) {
    CHECK(glm::length(f.t) == Approx(1.0f).margin(eps));
    CHECK(glm::length(f.b) == Approx(1.0f).margin(eps));
    CHECK(glm::length(f.n) == Approx(1.0f).margin(eps));
    CHECK(std::abs(glm::dot(f.t, f.b)) <= eps);
    CHECK(std::abs(glm::dot(f.t, f.n)) <= eps);
    CHECK(std::abs(glm::dot(f.b, f.n)) <= eps);
}

}  // namespace

TEST_CASE("lab7.tbn.from_uv", "[lab07][task:T20][points:2]") {
    // Plane y = 0 with uv = (x, z): ∂p/∂u = x̂, ∂p/∂v = ẑ.
    const glm::vec3 p0(0, 0, 0), p1(1, 0, 0), p2(0, 0, 1);
    UvTangents g = tangent_from_uv(p0, p1, p2, {0, 0}, {1, 0}, {0, 1});
    REQUIRE(g.ok);
    CHECK(near3(g.dpdu, {1, 0, 0}, 1e-7f));
    CHECK(near3(g.dpdv, {0, 0, 1}, 1e-7f));
    // uv twice as dense → half the world length per uv unit.
    g = tangent_from_uv(p0, p1, p2, {0, 0}, {2, 0}, {0, 2});
    CHECK(near3(g.dpdu, {0.5f, 0, 0}, 1e-7f));
    CHECK(near3(g.dpdv, {0, 0, 0.5f}, 1e-7f));
    // A general triangle: solve by hand. e1 = (2,0,0), e2 = (0,1,1); Δ1 = (1,1), Δ2 = (0,1); det = 1.
    // ∂p/∂u = Δ2.y·e1 − Δ1.y·e2 = (2,−1,−1); ∂p/∂v = −Δ2.x·e1 + Δ1.x·e2 = (0,1,1).
    g = tangent_from_uv({1, 1, 1}, {3, 1, 1}, {1, 2, 2}, {0.5f, 0.5f}, {1.5f, 1.5f}, {0.5f, 1.5f});
    CHECK(near3(g.dpdu, {2, -1, -1}, 1e-6f));
    CHECK(near3(g.dpdv, {0, 1, 1}, 1e-6f));
    // Mirrored uvs (u → −u) flip ∂p/∂u.
    g = tangent_from_uv(p0, p1, p2, {0, 0}, {-1, 0}, {0, 1});
    CHECK(near3(g.dpdu, {-1, 0, 0}, 1e-7f));
    // Degenerate uv triangles [extreme].
    CHECK_FALSE(tangent_from_uv(p0, p1, p2, {0, 0}, {1, 1}, {2, 2}).ok);
    CHECK_FALSE(tangent_from_uv(p0, p1, p2, {0.3f, 0.3f}, {0.3f, 0.3f}, {0.3f, 0.3f}).ok);
    CHECK(tangent_from_uv(p0, p1, p2, {0, 0}, {1, 1}, {2, 2}).dpdu == glm::vec3(0.0f));
}

TEST_CASE("lab7.tbn.robust_at_poles", "[lab07][task:T21][points:3][extreme]") {
    // GAMES101's formula breaks at ±y: that is why T21 exists.
    const glm::vec3 g = games101_tangent({0, 1, 0});
    CHECK_FALSE((std::isfinite(g.x) && std::isfinite(g.z)));
    const glm::vec3 axes[] = {{0, 1, 0}, {0, -1, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 0, 1}, {0, 0, -1},
                              glm::normalize(glm::vec3(1e-20f, 1, 0)), glm::normalize(glm::vec3(0, -1, 1e-8f)),
                              glm::normalize(glm::vec3(1e-7f, 1e-7f, -1))};
    for (const glm::vec3& n : axes) {
        const Frame f = orthonormal_basis(n);
        INFO("n = " << n.x << " " << n.y << " " << n.z);
        check_orthonormal(f, 1e-6f);
        CHECK(near3(f.n, n, 1e-7f));
        CHECK(near3(glm::cross(f.n, f.t), f.b, 1e-6f));  // right-handed
    }
    std::mt19937 rng(5);
    std::normal_distribution<float> N(0, 1);
    for (int k = 0; k < 10000; ++k) {
        INFO("random normal " << k);
        const glm::vec3 n = glm::normalize(glm::vec3(N(rng), N(rng), N(rng)));
        const Frame f = orthonormal_basis(n);
        check_orthonormal(f, 2e-6f);
        CHECK(near3(glm::cross(f.n, f.t), f.b, 2e-6f));
    }
    // tbn_frame with a normal along ±y and a tangent along n falls back to it.
    for (float s : {1.0f, -1.0f}) {
        INFO("normal (0, " << s << ", 0)");
        const Frame f = tbn_frame({0, s, 0}, {0, s, 0, 1});
        check_orthonormal(f, 1e-6f);
        CHECK(std::isfinite(f.t.x + f.t.y + f.t.z + f.b.x + f.b.y + f.b.z));
    }
    check_orthonormal(tbn_frame({0, 1, 0}, {0, 0, 0, 1}), 1e-6f);
    check_orthonormal(tbn_frame({0, 1, 0}, {NAN, 0, 0, 1}), 1e-6f);
}

TEST_CASE("lab7.tbn.gram_schmidt", "[lab07][task:T22][points:2]") {
    // n = +y, tangent along +x: the exact frame (x, cross(y, x) = −z, y).
    Frame f = tbn_frame({0, 1, 0}, {1, 0, 0, 1});
    CHECK(near3(f.t, {1, 0, 0}, 0));
    CHECK(near3(f.b, {0, 0, -1}, 0));
    CHECK(near3(f.n, {0, 1, 0}, 0));
    // w = −1 flips B.
    f = tbn_frame({0, 1, 0}, {1, 0, 0, -1});
    CHECK(near3(f.b, {0, 0, 1}, 0));
    // A tangent with a component along n: removed, then normalised.
    f = tbn_frame({0, 2, 0}, {3, 5, 4, 1});
    CHECK(near3(f.t, {0.6f, 0, 0.8f}, 1e-6f));
    CHECK(near3(f.n, {0, 1, 0}, 1e-7f));
    check_orthonormal(f, 1e-6f);
}

TEST_CASE("lab7.normalmap.decode_scale", "[lab07][task:T23][points:2]") {
    const Frame f = tbn_frame({0, 0, 1}, {1, 0, 0, 1});  // t = x, b = y, n = z
    CHECK(near3(normal_from_map(f, {0.5f, 0.5f, 1.0f}), {0, 0, 1}, 1e-7f));
    CHECK(near3(normal_from_map(f, {1.0f, 0.5f, 0.5f}), {1, 0, 0}, 1e-7f));
    CHECK(near3(normal_from_map(f, {0.5f, 1.0f, 0.5f}), {0, 1, 0}, 1e-7f));
    // rgb (0.75, 0.5, 1) → n_ts = (0.5, 0, 1): scale 1 → (0.5, 0, 1)/√1.25; scale 2 → (1, 0, 1)/√2; scale 0 → n.
    CHECK(near3(normal_from_map(f, {0.75f, 0.5f, 1.0f}), glm::vec3(0.5f, 0, 1) / std::sqrt(1.25f), 1e-6f));
    CHECK(near3(normal_from_map(f, {0.75f, 0.5f, 1.0f}, 2.0f), glm::vec3(1, 0, 1) / std::sqrt(2.0f), 1e-6f));
    CHECK(near3(normal_from_map(f, {0.75f, 0.9f, 1.0f}, 0.0f), {0, 0, 1}, 1e-7f));
    // In a rotated frame (+y normal): n_ts.x along T, n_ts.y along B.
    const Frame g = tbn_frame({0, 1, 0}, {1, 0, 0, 1});
    CHECK(near3(normal_from_map(g, {0.5f, 1.0f, 0.5f}), {0, 0, -1}, 1e-7f));
    CHECK(near3(normal_from_map(g, {0.5f, 0.5f, 0.5f}), {0, 1, 0}, 0));  // zero n_ts → n
}

TEST_CASE("lab7.bump.ramp_exact", "[lab07][task:T24][points:2]") {
    // Height texel i = i (a ramp in texels): dh/du = W per uv unit... per contract
    // h(u) = s − ½ with s = u·W between centres, so dh/du = W, dh/dv = 0.
    const int W = 16, H = 8;
    const ImageF ramp = texture(W, H, [](int i, int) { return i; });
    const glm::dvec2 d = height_derivatives(ramp, {0.5, 0.5});
    CHECK(d.x == Approx(W).epsilon(1e-6));
    CHECK(d.y == Approx(0.0).margin(1e-9));
    CHECK(height_derivatives(texture(W, H, [](int, int) { return 0.3; }), {0.2, 0.7}).x == Approx(0.0).margin(1e-7));
    CHECK(height_derivatives(ImageF(), {0.5, 0.5}) == glm::dvec2(0.0));
    // Plane y = 0, uv = (x, z): the bumped normal of h = a·u is the displaced plane's
    // y = k·a·x exact normal (−k a, 1, 0)/√(1 + k²a²), whatever the uv handedness.
    const glm::vec3 n(0, 1, 0);
    for (float k : {0.5f, 2.0f})
        for (double a : {0.3, -1.0}) {
            INFO("k " << k << ", height derivative " << a);
            const glm::vec3 b = bump_normal(n, {1, 0, 0}, {0, 0, 1}, {a, 0.0}, k);
            const float ka = k * static_cast<float>(a);
            CHECK(near3(b, glm::vec3(-ka, 1, 0) / std::sqrt(1 + ka * ka), 1e-6f));
            const glm::vec3 m = bump_normal(n, {1, 0, 0}, {0, 0, -1}, {a, 0.0}, k);  // mirrored v
            CHECK(near3(m, b, 1e-6f));
        }
    CHECK(near3(bump_normal(n, {1, 0, 0}, {0, 0, 1}, {0.7, -0.2}, 0.0f), n, 1e-7f));
    // Flat height with a triangle's tangents NOT perpendicular to the smooth n: still n
    // (crossing the raw tangents would give the face normal instead).
    const glm::vec3 smooth_n = glm::normalize(glm::vec3(0.2f, 1.0f, -0.1f));
    CHECK(near3(bump_normal(smooth_n, {1, 0, 0}, {0, 0, 1}, {0.0, 0.0}, 3.0f), smooth_n, 1e-6f));
    CHECK(near3(bump_normal(smooth_n, {1, 0, 0}, {0, 0, -1}, {0.0, 0.0}, 3.0f), smooth_n, 1e-6f));
    CHECK(near3(bump_normal(n, {0, 0, 0}, {0, 0, 0}, {0.7, -0.2}, 1.0f), n, 0));  // degenerate → n
}

TEST_CASE("lab7.bump.matches_displacement", "[lab07][task:T24][points:2]") {
    // A smooth height on a plane (64 × 64 cells over [−1, 1]², uv = (x, z)/2 + ½ via uv_per_unit 0.5
    // and repeat); displace it, take the displaced mesh's FACE normals (a cross product here),
    // and compare with bump_normal at the face centroids. The two differ by the
    // discretisation (cell 1/32, height texture 128² bilinear): bound 0.02 rad.
    const int T = 128;
    const double kPi = 3.14159265358979323846;
    const ImageF h = texture(T, T, [&](int i, int j) {
        return 0.5 + 0.25 * std::sin(2 * kPi * (i + 0.5) / T) * std::cos(2 * kPi * (j + 0.5) / T);
    });
    Mesh plane = make_plane(1.0f, 64, 0.5f);
    Primitive& pr = plane.primitives[0];
    for (glm::vec2& uv : pr.uvs) uv += glm::vec2(0.5f);
    const float k = 0.15f;
    const std::vector<glm::vec3> moved = displace(pr.positions, pr.normals, pr.uvs, h, k);
    REQUIRE(moved.size() == pr.positions.size());
    double worst = 0;
    for (std::size_t t = 0; t < pr.indices.size(); t += 3) {
        INFO("triangle " << t / 3);
        const std::uint32_t a = pr.indices[t], b = pr.indices[t + 1], c = pr.indices[t + 2];
        const glm::vec3 fn = glm::normalize(glm::cross(moved[b] - moved[a], moved[c] - moved[a]));
        const glm::vec2 uv = (pr.uvs[a] + pr.uvs[b] + pr.uvs[c]) / 3.0f;
        const UvTangents g = tangent_from_uv(pr.positions[a], pr.positions[b], pr.positions[c], pr.uvs[a], pr.uvs[b],
                                             pr.uvs[c]);
        REQUIRE(g.ok);
        const glm::vec3 bn = bump_normal({0, 1, 0}, g.dpdu, g.dpdv, height_derivatives(h, glm::dvec2(uv)), k);
        worst = std::max(worst, static_cast<double>(std::acos(std::min(1.0f, glm::dot(fn, bn)))));
    }
    INFO("worst angle between bump and displaced-face normals: " << worst << " rad");
    CHECK(worst < 0.02);
}

TEST_CASE("lab7.displace.basic", "[lab07][task:T25][points:1]") {
    const ImageF c = texture(4, 4, [](int, int) { return 0.5; });
    Mesh s = make_uv_sphere(16, 8, 1.0f);
    const Primitive& p = s.primitives[0];
    const std::vector<glm::vec3> m = displace(p.positions, p.normals, p.uvs, c, 0.2f);
    for (const glm::vec3& q : m) {
        INFO("vertex " << (&q - m.data()));
        CHECK(glm::length(q) == Approx(1.1f).epsilon(1e-5));
    }
    Mesh pl = make_plane(1.0f, 2, 1.0f);
    const Primitive& pp = pl.primitives[0];
    for (const glm::vec3& q : displace(pp.positions, pp.normals, pp.uvs, c, 2.0f)) {
        INFO("displaced position (" << q.x << ", " << q.y << ", " << q.z << ")");
        CHECK(q.y == Approx(1.0f));
    }
    CHECK(displace(pp.positions, pp.normals, pp.uvs, ImageF(), 2.0f)[0] == pp.positions[0]);
    CHECK_THROWS_AS(displace(pp.positions, std::span<const glm::vec3>(), pp.uvs, c, 1.0f), InputError);
}

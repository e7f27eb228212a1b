// Lab7.T26–T29 — improved Perlin noise, fBm, marble. Expected values: the
// definition evaluated independently here (an explicit table of the 16
// gradients and the 8 corner weights, no shared code), proven bounds (see
// perlin.hpp: |n| ≤ 2, |∇n| < 15), exact zeros at lattice points.
#include "support/catch.hpp"

#include <cmath>
#include <random>

#include "07_textures/perlin.hpp"

using namespace rasterlab;
using namespace rasterlab::lab7;

namespace {

// The 16 gradients of the contract's table, written out.
const double G[16][3] = {{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}, {-1, -1, 0}, {1, 0, 1}, {-1, 0, 1}, {1, 0, -1}, {-1, 0, -1},
                         {0, 1, 1}, {0, -1, 1}, {0, 1, -1}, {0, -1, -1}, {1, 1, 0}, {0, -1, 1}, {-1, 1, 0}, {0, -1, -1}};

double independent_noise(const glm::dvec3& p, const Permutation& perm) {
    const glm::dvec3 f = glm::floor(p);
    const glm::dvec3 o = p - f;
    int L[3];
    for (int a = 0; a < 3; ++a) L[a] = static_cast<int>(((static_cast<long long>(f[a]) % 256) + 256) % 256);
    const auto s = [](double t) { return t * t * t * (t * (t * 6 - 15) + 10); };
    double sum = 0;
    for (int c = 0; c < 8; ++c) {
        const int i = c & 1, j = (c >> 1) & 1, k = (c >> 2) & 1;
        const int h = perm.p[static_cast<std::size_t>(perm.p[static_cast<std::size_t>(perm.p[static_cast<std::size_t>(L[0] + i)] + L[1] + j)] + L[2] + k)] & 15;
        const double dx = o.x - i, dy = o.y - j, dz = o.z - k;
        const double wx = i ? s(o.x) : 1 - s(o.x), wy = j ? s(o.y) : 1 - s(o.y), wz = k ? s(o.z) : 1 - s(o.z);
        sum += wx * wy * wz * (G[h][0] * dx + G[h][1] * dy + G[h][2] * dz);
    }
    return sum;
}

}  // namespace

TEST_CASE("lab7.perlin.lattice_zero_and_fade", "[lab07][task:T26][points:1]") {
    CHECK(fade(0.0) == 0.0);
    CHECK(fade(1.0) == 1.0);
    CHECK(fade(0.5) == 0.5);
    CHECK(fade(0.2) == Approx(1.0 - fade(0.8)));
    const Permutation P = make_permutation(1);
    for (int x = -3; x <= 3; ++x)
        for (int y = -3; y <= 3; ++y)
            for (int z = 250; z <= 258; ++z) {
                INFO("lattice point (" << x << ", " << y << ", " << z << ")");
                CHECK(perlin_noise(glm::dvec3(x, y, z), P) == 0.0);
            }
}

TEST_CASE("lab7.perlin.matches_definition", "[lab07][task:T27][points:1]") {
    const Permutation P = make_permutation(2024);
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> U(-300.0, 300.0);
    for (int n = 0; n < 20000; ++n) {
        INFO("sample " << n);
        const glm::dvec3 p(U(rng), U(rng), U(rng));
        REQUIRE(perlin_noise(p, P) == Approx(independent_noise(p, P)).margin(1e-12));
    }
    CHECK(perlin_noise({NAN, 0, 0}, P) == 0.0);
}

TEST_CASE("lab7.perlin.range", "[lab07][task:T27][points:1]") {
    const Permutation P = make_permutation(3);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> U(-50.0, 50.0);
    double lo = 0, hi = 0;
    for (int n = 0; n < 100000; ++n) {
        const double v = perlin_noise({U(rng), U(rng), U(rng)}, P);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    INFO("sampled range [" << lo << ", " << hi << "]");
    CHECK(lo >= -2.0);
    CHECK(hi <= 2.0);
    CHECK(hi > 0.7);   // the range is used: not a flat or scaled-down noise
    CHECK(lo < -0.7);
}

TEST_CASE("lab7.perlin.continuity", "[lab07][task:T27][points:1]") {
    // Steps of 1e-4 straddling lattice planes (where a wrong hash or fade would jump).
    const Permutation P = make_permutation(5);
    std::mt19937 rng(6);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::uniform_int_distribution<int> I(-20, 20);
    const double step = 1e-4;
    double worst = 0;
    for (int n = 0; n < 20000; ++n) {
        glm::dvec3 p(I(rng) + U(rng), I(rng) + U(rng), I(rng) + U(rng));
        const int axis = n % 3;
        p[axis] = std::floor(p[axis]) - step / 2;  // just before a lattice plane
        glm::dvec3 q = p;
        q[axis] += step;
        worst = std::max(worst, std::abs(perlin_noise(q, P) - perlin_noise(p, P)));
    }
    INFO("largest change over 1e-4 across a lattice plane: " << worst);
    CHECK(worst <= 15 * step);
}

TEST_CASE("lab7.perlin.seed_determinism", "[lab07][task:T27][points:1]") {
    const Permutation a = make_permutation(42), b = make_permutation(42), c = make_permutation(43);
    CHECK(a.p == b.p);
    CHECK(a.p != c.p);
    // A permutation of 0..255, stored twice.
    std::array<int, 256> seen{};
    for (int i = 0; i < 256; ++i) {
        INFO("entry " << i);
        ++seen[a.p[static_cast<std::size_t>(i)]];
        CHECK(a.p[static_cast<std::size_t>(i)] == a.p[static_cast<std::size_t>(i + 256)]);
    }
    for (int s : seen) {
        INFO("value " << (&s - seen.data()));
        CHECK(s == 1);
    }
    int differ = 0;
    for (int n = 0; n < 100; ++n) {
        INFO("point " << n);
        const glm::dvec3 p(0.37 * n, 0.11 * n + 0.5, -0.23 * n + 0.25);
        CHECK(perlin_noise(p, a) == perlin_noise(p, b));
        if (perlin_noise(p, a) != perlin_noise(p, c)) ++differ;
    }
    CHECK(differ > 90);
}

TEST_CASE("lab7.perlin.fbm_marble", "[lab07][task:T28][points:0.5]") {
    // fbm (T28); marble (T29), which is built on it, is checked by lab7.perlin.marble.
    const Permutation P = make_permutation(8);
    const glm::dvec3 p(1.3, -2.7, 0.45);
    CHECK(fbm(p, P, 1) == perlin_noise(p, P));
    CHECK(fbm(p, P, 2, 2.0, 0.5) == Approx(perlin_noise(p, P) + 0.5 * perlin_noise(2.0 * p, P)).margin(1e-15));
    CHECK(fbm(p, P, 0) == 0.0);
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> U(-10.0, 10.0);
    for (int n = 0; n < 2000; ++n) {
        INFO("sample " << n);
        const glm::dvec3 q(U(rng), U(rng), U(rng));
        CHECK(std::abs(fbm(q, P, 5)) <= 2.0 * (1 + 0.5 + 0.25 + 0.125 + 0.0625));
    }
}

TEST_CASE("lab7.perlin.marble", "[lab07][task:T29][points:0.5]") {
    const Permutation P = make_permutation(8);
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> U(-10.0, 10.0);
    for (int n = 0; n < 2000; ++n) {
        INFO("sample " << n);
        const glm::dvec3 q(U(rng), U(rng), U(rng));
        const glm::vec3 c = marble(q, P);
        CHECK(c.x >= 0.18f - 1e-6f);
        CHECK(c.x <= 0.92f + 1e-6f);
        // No turbulence: plain stripes s = ½(1 + sin(f·x)).
        const glm::vec3 m = marble(q, P, 3.0, 0.0);
        const float s = std::sqrt(static_cast<float>(0.5 * (1 + std::sin(3.0 * q.x))));
        CHECK(m.y == Approx(0.16f + (0.90f - 0.16f) * s).margin(1e-5));
    }
}

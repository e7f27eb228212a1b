// Lab3.T7 — barycentric. Expected values from analysis: vertices, centroid,
// reproduction of p and of linear attributes.
#include "support/catch.hpp"

#include <random>

#include <glm/gtc/epsilon.hpp>

#include "lab03_util.hpp"

using namespace lab3test;

TEST_CASE("lab3.barycentric.vertices_and_centroid", "[lab03][task:T7][points:3]") {
    const Vec2 a(1, 2), b(7, 3), c(2, 9);
    CHECK(glm::all(glm::epsilonEqual(barycentric(a, a, b, c), Vec3(1, 0, 0), 1e-15)));
    CHECK(glm::all(glm::epsilonEqual(barycentric(b, a, b, c), Vec3(0, 1, 0), 1e-15)));
    CHECK(glm::all(glm::epsilonEqual(barycentric(c, a, b, c), Vec3(0, 0, 1), 1e-15)));
    CHECK(glm::all(glm::epsilonEqual(barycentric((a + b + c) / 3.0, a, b, c), Vec3(1.0 / 3.0), 1e-15)));
    // Midpoint of edge bc: (0, 1/2, 1/2).
    CHECK(glm::all(glm::epsilonEqual(barycentric((b + c) / 2.0, a, b, c), Vec3(0, 0.5, 0.5), 1e-15)));
}

TEST_CASE("lab3.barycentric.reproduces_attributes", "[lab03][task:T7][points:3]") {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-50, 50);
    for (int k = 0; k < 200; ++k) {
        const Vec2 a(u(rng), u(rng)), b(u(rng), u(rng)), c(u(rng), u(rng)), p(u(rng), u(rng));
        if (std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)) < 1.0) continue;
        INFO("case " << k << ": barycentric(p = (" << p.x << ", " << p.y << "), a = (" << a.x << ", " << a.y
                     << "), b = (" << b.x << ", " << b.y << "), c = (" << c.x << ", " << c.y << "))");
        const Vec3 w = barycentric(p, a, b, c);
        INFO("returned (" << w.x << ", " << w.y << ", " << w.z << ")");
        CHECK(w.x + w.y + w.z == Approx(1.0).margin(1e-12));
        const Vec2 q = w.x * a + w.y * b + w.z * c;
        CHECK(q.x == Approx(p.x).margin(1e-9));
        CHECK(q.y == Approx(p.y).margin(1e-9));
        // A linear attribute f(x, y) = 3x − 2y + 5 is reproduced exactly (up to rounding).
        auto f = [](const Vec2& v) { return 3 * v.x - 2 * v.y + 5; };
        CHECK(w.x * f(a) + w.y * f(b) + w.z * f(c) == Approx(f(p)).margin(1e-8));
    }
    // Inside ⇔ all weights ≥ 0.
    const Vec3 in = barycentric(Vec2(2, 3), Vec2(0, 0), Vec2(10, 0), Vec2(0, 10));
    CHECK((in.x > 0 && in.y > 0 && in.z > 0));
    const Vec3 out = barycentric(Vec2(8, 8), Vec2(0, 0), Vec2(10, 0), Vec2(0, 10));
    CHECK(out.x < 0);
}

TEST_CASE("lab3.barycentric.degenerate", "[lab03][task:T7][points:2][extreme]") {
    const Vec3 w = barycentric(Vec2(1, 1), Vec2(0, 0), Vec2(1, 1), Vec2(2, 2));
    CHECK(w == Vec3(1.0 / 3.0));
    const Vec3 z = barycentric(Vec2(5, 1), Vec2(3, 3), Vec2(3, 3), Vec2(3, 3));
    CHECK(z == Vec3(1.0 / 3.0));
}

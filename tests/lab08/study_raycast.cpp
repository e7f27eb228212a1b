// Lab 8 — the exact-shadow reference (labs/08_shadows/raycast.hpp): Lab8.T9's
// ray–triangle intersection against hand-computed and constructed cases, its
// [extreme] cases, and the given BVH against brute force on random rays.
#include "support/catch.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "08_shadows/raycast.hpp"

using namespace rasterlab::lab8;
using glm::dvec3;

namespace {
const dvec3 A(0, 0, 0), B(2, 0, 0), C(0, 2, 0);  // in z = 0; edges along x and y
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("lab8.raycast.hand_computed", "[lab08][task:T9][points:2]") {
    // P = A + u·(B − A) + v·(C − A) = (2u, 2v, 0); every value below is exact in binary.
    SECTION("straight down onto the front face") {
        const RayHit h = intersect_triangle({{0.5, 0.25, 3.0}, {0, 0, -1}}, A, B, C, 0.0, kInf);
        REQUIRE(h.hit);
        CHECK(h.t == 3.0);
        CHECK(h.u == 0.25);
        CHECK(h.v == 0.125);
    }
    SECTION("from behind (back faces cast shadows too)") {
        const RayHit h = intersect_triangle({{0.5, 0.25, -3.0}, {0, 0, 1}}, A, B, C, 0.0, kInf);
        REQUIRE(h.hit);
        CHECK(h.t == 3.0);
        CHECK(h.u == 0.25);
        CHECK(h.v == 0.125);
    }
    SECTION("t is in units of |dir|") {
        const RayHit h = intersect_triangle({{0.5, 0.25, 3.0}, {0, 0, -2}}, A, B, C, 0.0, kInf);
        REQUIRE(h.hit);
        CHECK(h.t == 1.5);
    }
    SECTION("oblique") {
        // (1, 1, 1) + 1·(−0.5, −0.5, −1) = (0.5, 0.5, 0): u = v = 0.25.
        const RayHit h = intersect_triangle({{1, 1, 1}, {-0.5, -0.5, -1}}, A, B, C, 0.0, kInf);
        REQUIRE(h.hit);
        CHECK(h.t == 1.0);
        CHECK(h.u == 0.25);
        CHECK(h.v == 0.25);
    }
    SECTION("beyond the hypotenuse, pointing away, and outside the t range") {
        CHECK_FALSE(intersect_triangle({{1.5, 1.0, 1}, {0, 0, -1}}, A, B, C, 0.0, kInf).hit);  // u + v = 1.25
        CHECK_FALSE(intersect_triangle({{0.5, 0.25, 3}, {0, 0, 1}}, A, B, C, 0.0, kInf).hit);  // t = −3
        CHECK_FALSE(intersect_triangle({{0.5, 0.25, 3}, {0, 0, -1}}, A, B, C, 0.0, 3.0).hit);  // t_max open
        CHECK_FALSE(intersect_triangle({{0.5, 0.25, 3}, {0, 0, -1}}, A, B, C, 3.0, kInf).hit);  // t_min open
        CHECK(intersect_triangle({{0.5, 0.25, 3}, {0, 0, -1}}, A, B, C, 2.999, 3.001).hit);
    }
    SECTION("a miss is RayHit{}") {
        const RayHit h = intersect_triangle({{5, 5, 1}, {0, 0, -1}}, A, B, C, 0.0, kInf);
        CHECK_FALSE(h.hit);
        CHECK(h.t == 0.0);
        CHECK(h.u == 0.0);
        CHECK(h.v == 0.0);
    }
}

TEST_CASE("lab8.raycast.constructed_random", "[lab08][task:T9][points:2]") {
    // Choose the answer first: a random triangle, (u, v) inside it with a margin,
    // t and a direction; the origin is the point minus t·dir. Independent of the code.
    std::mt19937 rng(81);
    std::uniform_real_distribution<double> U(-3.0, 3.0), W(0.05, 0.9), T(0.1, 10.0);
    int checked = 0;
    for (int k = 0; k < 2000; ++k) {
        const dvec3 a(U(rng), U(rng), U(rng)), b(U(rng), U(rng), U(rng)), c(U(rng), U(rng), U(rng));
        const dvec3 n = glm::cross(b - a, c - a);
        const dvec3 dir(U(rng), U(rng), U(rng));
        // Skip ill-conditioned draws (nearly degenerate or nearly parallel).
        if (glm::length(n) < 0.5 || std::abs(glm::dot(glm::normalize(n), glm::normalize(dir))) < 0.1) continue;
        double u = W(rng), v = W(rng);
        if (u + v > 0.95) {
            u *= 0.5;
            v *= 0.5;
        }
        const double t = T(rng);
        const dvec3 P = a + u * (b - a) + v * (c - a);
        INFO("draw " << k << ": triangle a (" << a.x << ", " << a.y << ", " << a.z << "), b (" << b.x << ", " << b.y << ", "
                     << b.z << "), c (" << c.x << ", " << c.y << ", " << c.z << "); ray from P − t·dir along dir ("
                     << dir.x << ", " << dir.y << ", " << dir.z << "); expected t " << t << ", u " << u << ", v " << v);
        const RayHit h = intersect_triangle({P - t * dir, dir}, a, b, c, 0.0, kInf);
        ++checked;
        REQUIRE(h.hit);
        REQUIRE(h.t == Approx(t).epsilon(1e-9));
        REQUIRE(h.u == Approx(u).margin(1e-9));
        REQUIRE(h.v == Approx(v).margin(1e-9));
        // The same ray with t_max just short of the hit misses.
        REQUIRE_FALSE(intersect_triangle({P - t * dir, dir}, a, b, c, 0.0, t * (1 - 1e-6)).hit);
    }
    CHECK(checked > 1000);
}

TEST_CASE("lab8.raycast.parallel_and_degenerate", "[lab08][task:T9][points:2][extreme]") {
    SECTION("a ray in the triangle's plane, through its interior") {
        CHECK_FALSE(intersect_triangle({{-1, 0.5, 0}, {1, 0, 0}}, A, B, C, 0.0, kInf).hit);
    }
    SECTION("a ray parallel to the plane, above it") {
        CHECK_FALSE(intersect_triangle({{-1, 0.5, 1}, {1, 0.25, 0}}, A, B, C, 0.0, kInf).hit);
    }
    SECTION("nearly parallel but not quite still hits (angle 1e-6 rad)") {
        // From (−1, 0.5, 2e-6) along (1, 0, −1e-6): z = 0 at t = 2, at (1, 0.5): u = 0.5, v = 0.25.
        const RayHit h = intersect_triangle({{-1, 0.5, 2e-6}, {1, 0, -1e-6}}, A, B, C, 0.0, kInf);
        REQUIRE(h.hit);
        CHECK(h.t == Approx(2.0).epsilon(1e-9));
        CHECK(h.u == Approx(0.5).margin(1e-9));
        CHECK(h.v == Approx(0.25).margin(1e-9));
    }
    SECTION("degenerate triangles: a repeated vertex, collinear vertices, a point") {
        CHECK_FALSE(intersect_triangle({{0.5, 0, 1}, {0, 0, -1}}, A, B, B, 0.0, kInf).hit);
        CHECK_FALSE(intersect_triangle({{0.5, 0, 1}, {0, 0, -1}}, A, dvec3(1, 0, 0), B, 0.0, kInf).hit);
        CHECK_FALSE(intersect_triangle({{0, 0, 1}, {0, 0, -1}}, A, A, A, 0.0, kInf).hit);
    }
    SECTION("a zero direction") {
        CHECK_FALSE(intersect_triangle({{0.5, 0.25, 0}, {0, 0, 0}}, A, B, C, -1.0, kInf).hit);
    }
}

TEST_CASE("lab8.raycast.edges_and_vertices", "[lab08][task:T9][points:2][extreme]") {
    // The triangle is closed: exactly on an edge or a vertex is a hit.
    const dvec3 down(0, 0, -1);
    struct Case {
        dvec3 o;
        double u, v;
    };
    const Case cases[] = {
        {{1.0, 0.0, 1}, 0.5, 0.0},  // edge AB (v = 0)
        {{0.0, 1.0, 1}, 0.0, 0.5},  // edge AC (u = 0)
        {{1.0, 1.0, 1}, 0.5, 0.5},  // hypotenuse (u + v = 1)
        {{0.0, 0.0, 1}, 0.0, 0.0},  // vertex A
        {{2.0, 0.0, 1}, 1.0, 0.0},  // vertex B
        {{0.0, 2.0, 1}, 0.0, 1.0},  // vertex C
    };
    for (const Case& c : cases) {
        INFO("origin " << c.o.x << ", " << c.o.y);
        const RayHit h = intersect_triangle({c.o, down}, A, B, C, 0.0, kInf);
        REQUIRE(h.hit);
        CHECK(h.t == 1.0);
        CHECK(h.u == c.u);
        CHECK(h.v == c.v);
    }
    // Just outside each edge: a miss.
    const double e = std::ldexp(1.0, -40);
    CHECK_FALSE(intersect_triangle({{1.0, -e, 1}, down}, A, B, C, 0.0, kInf).hit);
    CHECK_FALSE(intersect_triangle({{-e, 1.0, 1}, down}, A, B, C, 0.0, kInf).hit);
    CHECK_FALSE(intersect_triangle({{1.0, 1.0 + e, 1}, down}, A, B, C, 0.0, kInf).hit);
    // Two triangles sharing the hypotenuse BC: a ray through the shared edge hits
    // both (no shadow ray leaks through a crack in a closed mesh).
    const dvec3 D(2, 2, 0);
    CHECK(intersect_triangle({{1.0, 1.0, 1}, down}, B, D, C, 0.0, kInf).hit);
    CHECK(intersect_triangle({{1.5, 0.5, 1}, down}, A, B, C, 0.0, kInf).hit);
    CHECK(intersect_triangle({{1.5, 0.5, 1}, down}, B, D, C, 0.0, kInf).hit);
}

TEST_CASE("lab8.raycast.origin_on_surface", "[lab08][task:T9][points:1][extreme]") {
    // A shadow ray starts ON its own surface: t = 0 there, and t_min = 0 is open,
    // so the point does not shadow itself, whichever way the ray goes.
    CHECK_FALSE(intersect_triangle({{0.5, 0.25, 0}, {0.3, 0.2, 1}}, A, B, C, 0.0, kInf).hit);
    CHECK_FALSE(intersect_triangle({{0.5, 0.25, 0}, {0.3, 0.2, -1}}, A, B, C, 0.0, kInf).hit);
    // Offset above the plane by ε along the normal, going up: no hit; going
    // down: the plane is hit at t = ε (the offset is what keeps acne out of the reference).
    const double eps = 1e-7;
    CHECK_FALSE(intersect_triangle({{0.5, 0.25, eps}, {0, 0, 1}}, A, B, C, 0.0, kInf).hit);
    const RayHit h = intersect_triangle({{0.5, 0.25, eps}, {0, 0, -1}}, A, B, C, 0.0, kInf);
    REQUIRE(h.hit);
    CHECK(h.t == Approx(eps).epsilon(1e-9));
}

TEST_CASE("lab8.raycast.nan_inputs", "[lab08][task:T9][points:1][extreme]") {
    const Ray good{{0.5, 0.25, 3.0}, {0, 0, -1}};
    REQUIRE(intersect_triangle(good, A, B, C, 0.0, kInf).hit);
    CHECK_FALSE(intersect_triangle({{kNaN, 0.25, 3.0}, {0, 0, -1}}, A, B, C, 0.0, kInf).hit);
    CHECK_FALSE(intersect_triangle({{0.5, 0.25, 3.0}, {0, kNaN, -1}}, A, B, C, 0.0, kInf).hit);
    CHECK_FALSE(intersect_triangle(good, dvec3(kNaN, 0, 0), B, C, 0.0, kInf).hit);
    CHECK_FALSE(intersect_triangle(good, A, dvec3(2, kNaN, 0), C, 0.0, kInf).hit);
    CHECK_FALSE(intersect_triangle(good, A, B, dvec3(0, 2, kNaN), 0.0, kInf).hit);
    CHECK_FALSE(intersect_triangle(good, A, B, C, kNaN, kInf).hit);
    CHECK_FALSE(intersect_triangle(good, A, B, C, 0.0, kNaN).hit);
    // Infinite origin: no finite t.
    CHECK_FALSE(intersect_triangle({{0.5, 0.25, kInf}, {0, 0, -1}}, A, B, C, 0.0, kInf).hit);
}

TEST_CASE("lab8.raycast.bvh_matches_brute_force", "[lab08][task:T9][points:2]") {
    // A random soup with some degenerate and some NaN triangles; random rays,
    // many of them aimed at a triangle so that hits are common. The BVH must
    // give the same answers as brute force: the same nearest t, the same
    // occluded verdict, for every ray.
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> U(-5.0, 5.0), S(-0.6, 0.6), W(0.0, 1.0);
    std::vector<Triangle> soup;
    for (int i = 0; i < 3000; ++i) {
        const dvec3 c(U(rng), U(rng), U(rng));
        soup.push_back({c + dvec3(S(rng), S(rng), S(rng)), c + dvec3(S(rng), S(rng), S(rng)),
                        c + dvec3(S(rng), S(rng), S(rng))});
    }
    soup.push_back({dvec3(0, 0, 0), dvec3(1, 1, 1), dvec3(2, 2, 2)});  // collinear
    soup.push_back({dvec3(1, 0, 0), dvec3(1, 0, 0), dvec3(1, 0, 0)});  // a point
    soup.push_back({dvec3(kNaN, 0, 0), dvec3(1, 0, 0), dvec3(0, 1, 0)});
    // An axis-aligned flat patch (a zero-thickness box: the slab test's edge case).
    soup.push_back({dvec3(-1, 0, -1), dvec3(1, 0, -1), dvec3(1, 0, 1)});
    soup.push_back({dvec3(-1, 0, -1), dvec3(1, 0, 1), dvec3(-1, 0, 1)});

    const Bvh bvh(soup, 4);
    CHECK(bvh.dropped() == 1);
    CHECK(bvh.triangles() == soup.size() - 1);
    CHECK(bvh.nodes() > 100);

    int hits = 0, occl = 0;
    for (int k = 0; k < 4000; ++k) {
        Ray r;
        r.origin = dvec3(U(rng), U(rng), U(rng)) * 1.4;
        if (k % 2 == 0) {
            const Triangle& t = soup[static_cast<std::size_t>(k) % 3000];
            const double u = W(rng), v = W(rng) * (1 - u);
            r.dir = t[0] + u * (t[1] - t[0]) + v * (t[2] - t[0]) - r.origin;
        } else if (k % 7 == 1) {
            r.dir = dvec3(U(rng), 0.0, 0.0);  // zero components: the slab test's d = 0 branch
        } else {
            r.dir = dvec3(U(rng), U(rng), U(rng));
        }
        if (k % 11 == 3) r.origin.y = 0.0;  // in the flat patch's plane
        const double t_max = k % 3 == 0 ? 1.0 : kInf;
        int tb = -1;
        const RayHit hb = closest_hit_brute(soup, r, 0.0, t_max, &tb);
        const RayHit hv = bvh.closest(r, 0.0, t_max);
        INFO("ray " << k);
        REQUIRE(hv.hit == hb.hit);
        if (hb.hit) REQUIRE(hv.t == hb.t);
        const bool ob = occluded_brute(soup, r, 0.0, t_max);
        REQUIRE(bvh.occluded(r, 0.0, t_max) == ob);
        hits += hb.hit ? 1 : 0;
        occl += ob ? 1 : 0;
    }
    // The sample exercises both outcomes.
    CHECK(hits > 1000);
    CHECK(hits < 4000);
    CHECK(occl == hits);  // the same t range: a nearest hit exists iff some hit does
}

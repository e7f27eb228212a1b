// Lab5.T2: the depth plane of a triangle. References: the three vertex
// depths, hand values, and the exact depth of a 3D triangle along pixel rays.
#include "support/catch.hpp"

#include <random>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "lab05_util.hpp"

using namespace lab5test;

namespace {
double eval(const DepthPlane& p, double x, double y) { return p.d0 + p.a * (x - p.x0) + p.b * (y - p.y0); }
}  // namespace

TEST_CASE("lab5.plane.hand_values", "[lab05][task:T2][points:3]") {
    // (0,0) d=0.2, (4,0) d=0.6, (0,2) d=0.4: ∂d/∂x = 0.1, ∂d/∂y = 0.1.
    const STri t{{glm::dvec3(0, 0, 1 - 2 * 0.2), glm::dvec3(4, 0, 1 - 2 * 0.6), glm::dvec3(0, 2, 1 - 2 * 0.4)}};
    const DepthPlane p = depth_plane(setup_of(t), screen_of(t));
    CHECK(p.a == Approx(0.1).margin(1e-14));
    CHECK(p.b == Approx(0.1).margin(1e-14));
    CHECK(p.x0 == 0.0);
    CHECK(p.y0 == 0.0);
    CHECK(p.d0 == Approx(0.2).margin(1e-15));
    // Constant depth: a flat plane.
    const STri c{{glm::dvec3(3, 1, 0.2), glm::dvec3(9, 2, 0.2), glm::dvec3(5, 7, 0.2)}};
    const DepthPlane q = depth_plane(setup_of(c), screen_of(c));
    CHECK(q.a == 0.0);
    CHECK(q.b == 0.0);
    CHECK(q.d0 == Approx(0.4).margin(1e-15));
}

TEST_CASE("lab5.plane.reproduces_vertex_depths", "[lab05][task:T2][points:4]") {
    // Random triangles of both windings, some a million pixels from the origin.
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> pos(-50, 50), z(-1, 1);
    int checked = 0;
    for (int k = 0; k < 200; ++k) {
        const double off = k % 2 ? 1e6 : 0.0;
        STri t;
        for (auto& p : t.p) p = glm::dvec3(off + pos(rng), off + pos(rng), z(rng));
        const TriangleSetup s = setup_of(t);
        if (s.area2 == 0) continue;
        std::ostringstream tri;
        tri.precision(17);
        for (const auto& q : t.p) tri << " (" << q.x << ", " << q.y << ", z " << q.z << ")";
        INFO("case " << k << (s.front ? ", counter-clockwise" : ", clockwise") << (off ? ", 1e6 px from the origin" : "")
                     << ": triangle" << tri.str());
        const DepthPlane p = depth_plane(s, screen_of(t));
        for (int i = 0; i < 3; ++i) {
            const double x = s.v[static_cast<std::size_t>(i)].x / 256.0, y = s.v[static_cast<std::size_t>(i)].y / 256.0;
            INFO("at vertex " << i << " (" << x << ", " << y << ") after snapping");
            CHECK(eval(p, x, y) == Approx((1 - t.p[static_cast<std::size_t>(i)].z) / 2).margin(1e-9));
        }
        ++checked;
    }
    CHECK(checked > 190);
}

TEST_CASE("lab5.plane.matches_ray_depth_of_3d_triangle", "[lab05][task:T2][points:4]") {
    // A tilted 3D triangle projected with GLM (OpenGL convention, NDC z negated
    // into ours). At pixel centres inside it, the plane's depth must equal the
    // window depth of the point where the pixel's ray meets the 3D triangle:
    // depth after the division is affine in screen space.
    const int w = 64, h = 48;
    const glm::dmat4 proj = glm::perspective(glm::radians(50.0), double(w) / h, 0.5, 20.0);
    const glm::dvec3 P[3] = {{-1.5, -1.0, -2.0}, {1.8, -0.7, -6.0}, {0.1, 1.4, -3.5}};
    STri t;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec4 c = proj * glm::dvec4(P[i], 1.0);
        t.p[static_cast<std::size_t>(i)] = glm::dvec3((c.x / c.w + 1) * w / 2, (c.y / c.w + 1) * h / 2, -c.z / c.w);
    }
    // Snap the vertices exactly onto the 1/256 grid, so the plane through the
    // snapped positions is the projected 3D plane.
    for (auto& p : t.p) {
        p.x = std::floor(p.x * 256 + 0.5) / 256;
        p.y = std::floor(p.y * 256 + 0.5) / 256;
    }
    const DepthPlane plane = depth_plane(setup_of(t), screen_of(t));
    // Unproject the snapped vertices to recover the 3D plane actually drawn.
    const glm::dmat4 inv = glm::inverse(proj);
    glm::dvec3 Q[3];
    for (int i = 0; i < 3; ++i) {
        const glm::dvec4 ndc(t.p[static_cast<std::size_t>(i)].x * 2 / w - 1, t.p[static_cast<std::size_t>(i)].y * 2 / h - 1,
                             -t.p[static_cast<std::size_t>(i)].z, 1.0);
        const glm::dvec4 v = inv * ndc;
        Q[i] = glm::dvec3(v) / v.w;
    }
    const glm::dvec3 nrm = glm::cross(Q[1] - Q[0], Q[2] - Q[0]);
    int inside = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!lab3test::reference_inside(snapped(t), x, y)) continue;
            // The pixel's ray from the eye through its centre on the near plane.
            const glm::dvec4 nv = inv * glm::dvec4((x + 0.5) * 2 / w - 1, (y + 0.5) * 2 / h - 1, -1.0, 1.0);
            const glm::dvec3 dir = glm::dvec3(nv) / nv.w;
            const double s = glm::dot(nrm, Q[0]) / glm::dot(nrm, dir);
            const glm::dvec4 c = proj * glm::dvec4(s * dir, 1.0);
            const double expected = (c.z / c.w + 1) / 2;  // OpenGL's window depth = ours
            INFO("pixel (" << x << ", " << y << "), centre (" << x + 0.5 << ", " << y + 0.5 << ")");
            CHECK(eval(plane, x + 0.5, y + 0.5) == Approx(expected).margin(1e-9));
            ++inside;
        }
    CHECK(inside > 200);
}

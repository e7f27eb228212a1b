#pragma once
// Helpers shared by the lab 8 tests (public and hidden): GLM's matrices in
// Lab 2's convention, small meshes built from formulas, and matrix comparison.
// Expected values come from GLM or from the geometry, never from the code
// under test.
#include <cmath>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "support/catch.hpp"
#include "08_shadows/depth_pass.hpp"
#include "08_shadows/shadow_shader.hpp"
#include "08_shadows/shadows.hpp"

// Lab 8's enums that tests compare print by name in failure messages.
CATCH_REGISTER_ENUM(rasterlab::lab8::LightProjection, rasterlab::lab8::LightProjection::orthographic,
                    rasterlab::lab8::LightProjection::perspective)

namespace lab8test {

using namespace rasterlab;
using namespace rasterlab::lab8;

// S_z · m (Lab 2's clip z is GLM's negated).
inline glm::dmat4 sz(glm::dmat4 m) {
    for (int c = 0; c < 4; ++c) m[c][2] = -m[c][2];
    return m;
}

inline double max_abs_diff(const glm::dmat4& a, const glm::dmat4& b) {
    double e = 0;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) e = std::max(e, std::abs(a[c][r] - b[c][r]));
    return e;
}

// GL's shadow coordinate: (M_gl·P).xyz / w · ½ + ½ (the llvmpipe benchmark's sc).
inline glm::dvec3 gl_sc(const glm::dmat4& gl, const glm::dvec3& P) {
    const glm::dvec4 c = gl * glm::dvec4(P, 1.0);
    return glm::dvec3(c) / c.w * 0.5 + 0.5;
}

// A square in the plane y = h, x, z in [x0, x1] × [z0, z1], n×n cells, facing +y
// (counter-clockwise seen from above).
struct TestMesh {
    std::vector<glm::vec3> p;
    std::vector<std::uint32_t> idx;
    Caster caster(const glm::dmat4& model = glm::dmat4(1.0)) const { return {p, idx, model}; }
};
inline TestMesh ground(double x0, double x1, double z0, double z1, double h = 0.0, int n = 4) {
    TestMesh m;
    for (int l = 0; l <= n; ++l)
        for (int k = 0; k <= n; ++k)
            m.p.emplace_back(x0 + (x1 - x0) * k / n, h, z0 + (z1 - z0) * l / n);
    for (int l = 0; l < n; ++l)
        for (int k = 0; k < n; ++k) {
            const std::uint32_t a = static_cast<std::uint32_t>(l * (n + 1) + k), b = a + 1,
                                c = a + static_cast<std::uint32_t>(n + 1), d = c + 1;
            // seen from +y: a(x0,z0) → c(x0,z1) → d(x1,z1) is clockwise in (x, z) but
            // counter-clockwise seen from above (looking down −y, x right, z toward the viewer)
            m.idx.insert(m.idx.end(), {a, c, d, a, d, b});
        }
    return m;
}
// An axis-aligned box [lo, hi], outward faces counter-clockwise.
inline TestMesh cuboid(glm::dvec3 lo, glm::dvec3 hi) {
    TestMesh m;
    for (int k = 0; k < 8; ++k)
        m.p.emplace_back((k & 1) ? hi.x : lo.x, (k & 2) ? hi.y : lo.y, (k & 4) ? hi.z : lo.z);
    // faces: -x, +x, -y, +y, -z, +z (each two triangles, outward CCW)
    const std::uint32_t f[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
    for (const auto& q : f) m.idx.insert(m.idx.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
    return m;
}

}  // namespace lab8test

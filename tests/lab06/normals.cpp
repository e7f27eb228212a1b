// Lab6.T8–T12 — face normals, per-vertex normals (area- and angle-weighted),
// normals from files, per-pixel normals, back faces. Expected normals come from
// geometry: a cube corner, a sphere's analytic normal, symmetry.
#include "lab06_util.hpp"

#include "rasterlab/error.hpp"
#include "rasterlab/procedural.hpp"

using namespace lab6test;

TEST_CASE("lab6.face_normal.hand", "[lab06][task:T8][points:2]") {
    CHECK(near(face_normal({0, 0, 0}, {1, 0, 0}, {0, 1, 0}), {0, 0, 1}));
    CHECK(near(face_normal({0, 0, 0}, {0, 1, 0}, {1, 0, 0}), {0, 0, -1}));  // clockwise: flipped
    CHECK(near(face_normal({1, 0, 0}, {0, 1, 0}, {0, 0, 1}), unit(1, 1, 1)));
    // Tiny and huge triangles normalize the same (a float cross product would
    // underflow at 1e-30 and overflow at 1e30: the contract says double).
    CHECK(near(face_normal({0, 0, 0}, {1e-30f, 0, 0}, {0, 1e-30f, 0}), {0, 0, 1}));
    CHECK(near(face_normal({0, 0, 0}, {0, 0, 1e30f}, {1e30f, 0, 0}), {0, 1, 0}));
    // Zero area: zero, not NaN.
    CHECK(face_normal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}) == glm::vec3(0.0f));
    CHECK(face_normal({3, 3, 3}, {3, 3, 3}, {3, 3, 3}) == glm::vec3(0.0f));
}

TEST_CASE("lab6.vertex_normals.cube_corner_area_vs_angle", "[lab06][task:T9][points:4]") {
    // The corner (1, 1, 1) of corner_cube() is a fan of 5 triangles: 2 on +x,
    // 2 on +y, 1 on +z (each triangle has area 2, so its cross product has length 4).
    // Area weighting (the notes): Σ cross = (8, 8, 4) → (2, 2, 1)/3 — it depends
    // on how the faces happen to be split.  Angle weighting: 45° + 45° on +x and
    // on +y, 90° on +z → (1, 1, 1)/√3, whatever the split.
    const IndexedMesh m = corner_cube();
    const auto area = vertex_normals(m.positions, m.indices, NormalWeighting::area);
    const auto angle = vertex_normals(m.positions, m.indices, NormalWeighting::angle);
    REQUIRE(area.size() == 8);
    REQUIRE(angle.size() == 8);
    CHECK(near(area[7], {2.0f / 3, 2.0f / 3, 1.0f / 3}, 1e-6f));
    CHECK(near(angle[7], unit(1, 1, 1), 1e-6f));
    // Vertex 0 = (−1, −1, −1) has both triangles of each of its faces: both give the diagonal.
    CHECK(near(area[0], -unit(1, 1, 1), 1e-6f));
    CHECK(near(angle[0], -unit(1, 1, 1), 1e-6f));
    // Every normal of a convex closed mesh points outward: n · p > 0.
    for (std::size_t i = 0; i < 8; ++i) {
        INFO("cube vertex " << i << " at (" << m.positions[i].x << ", " << m.positions[i].y << ", " << m.positions[i].z
                            << "): area normal (" << area[i].x << ", " << area[i].y << ", " << area[i].z
                            << "), angle normal (" << angle[i].x << ", " << angle[i].y << ", " << angle[i].z << ")");
        CHECK(glm::dot(area[i], m.positions[i]) > 0.5f);
        CHECK(glm::dot(angle[i], m.positions[i]) > 0.5f);
    }
}

TEST_CASE("lab6.vertex_normals.sphere_vs_analytic", "[lab06][task:T9][points:4]") {
    // UV spheres (rings even) at two tessellations, h and h/2. The analytic
    // normal at a vertex is its unit position.
    //  * By mirror symmetry about the equator (and the meridian planes) the
    //    equator's vertex normals are exact up to float rounding.
    //  * At a fixed latitude (θ = π/4 here) both weighted averages converge to
    //    the analytic normal at second order: halving the spacing divides the
    //    error by 4 (checked within [3.5, 4.5]).
    //  * Everywhere off the seam and the poles the error stays below one ring
    //    spacing Δθ = π/rings (a loose first-order bound: the first ring next
    //    to a pole, where area weighting is worst, converges only at first order).
    // The seam (j = 0 and j = segments are different vertices) and the poles
    // (whose second triangle has zero area) see one side only and are left out.
    double mid[2][2] = {};
    for (int level = 0; level < 2; ++level) {
        INFO("level " << level << ": uv sphere " << 2 * (16 << level) << "x" << (16 << level));
        const int rings = 16 << level, segments = 2 * rings;
        const Mesh mesh = make_uv_sphere(segments, rings, 1.0f);
        const Primitive& p = mesh.primitives[0];
        for (NormalWeighting w : {NormalWeighting::area, NormalWeighting::angle}) {
            INFO((w == NormalWeighting::area ? "NormalWeighting::area" : "NormalWeighting::angle"));
            const auto n = vertex_normals(p.positions, p.indices, w);
            REQUIRE(n.size() == p.positions.size());
            double worst = 0, equator = 0, quarter = 0;
            for (int i = 1; i < rings; ++i)
                for (int j = 1; j < segments; ++j) {
                    const std::size_t k = static_cast<std::size_t>(i * (segments + 1) + j);
                    const double e = angle_deg(n[k], p.positions[k]);
                    worst = std::max(worst, e);
                    if (i == rings / 2) equator = std::max(equator, e);
                    if (i == rings / 4) quarter = std::max(quarter, e);
                }
            mid[level][int(w)] = quarter;
            CAPTURE(rings, int(w), worst, equator, quarter);
            CHECK(equator < 1e-4);
            CHECK(worst < 180.0 / rings);
        }
    }
    for (int w = 0; w < 2; ++w) {
        const double ratio = mid[0][w] / mid[1][w];
        CAPTURE(w, mid[0][w], mid[1][w], ratio);
        CHECK(ratio > 3.5);
        CHECK(ratio < 4.5);
    }
}

TEST_CASE("lab6.vertex_normals.degenerate_faces", "[lab06][task:T9][points:3][extreme]") {
    // A square (two triangles, normal +z) plus: a zero-area triangle with a
    // repeated vertex, a collinear one, and an isolated vertex 4.
    const std::vector<glm::vec3> pos{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {5, 5, 5}, {0.5f, 0.5f, 0}};
    const std::vector<std::uint32_t> good{0, 1, 2, 0, 2, 3};
    std::vector<std::uint32_t> all = good;
    all.insert(all.end(), {0, 0, 1, 0, 5, 2, 2, 5, 0});  // repeated vertex; collinear 0–5–2 (both windings)
    for (NormalWeighting w : {NormalWeighting::area, NormalWeighting::angle}) {
        INFO((w == NormalWeighting::area ? "area" : "angle") << " weighting");
        const auto n = vertex_normals(pos, all, w);
        REQUIRE(n.size() == pos.size());
        for (int i : {0, 1, 2, 3}) {
            INFO("square vertex " << i);
            CHECK(near(n[static_cast<std::size_t>(i)], {0, 0, 1}));
        }
        CHECK(n[4] == glm::vec3(0.0f));  // no face
        CHECK(n[5] == glm::vec3(0.0f));  // only degenerate faces
    }
    // Malformed input is an InputError.
    CHECK_THROWS_AS(vertex_normals(pos, {0, 1}, NormalWeighting::area), rasterlab::InputError);
    CHECK_THROWS_AS(vertex_normals(pos, {0, 1, 6}, NormalWeighting::angle), rasterlab::InputError);
}

TEST_CASE("lab6.repair_normals.zero_normals_from_file", "[lab06][task:T10][points:2][extreme]") {
    // A square whose file normals are: good, zero, NaN, not unit.
    const std::vector<glm::vec3> pos{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
    const std::vector<std::uint32_t> idx{0, 1, 2, 0, 2, 3};
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const auto n = repair_normals(pos, idx, {unit(0, 1, 1), glm::vec3(0.0f), {nan, 0, 1}, {0, 0, 3}});
    REQUIRE(n.size() == 4);
    CHECK(near(n[0], unit(0, 1, 1)));  // kept
    CHECK(near(n[1], {0, 0, 1}));      // zero → the geometry's normal
    CHECK(near(n[2], {0, 0, 1}));      // NaN → the geometry's normal
    CHECK(near(n[3], {0, 0, 1}));      // normalized
    // No normals at all: all from the geometry.
    const auto m = repair_normals(pos, idx, {});
    REQUIRE(m.size() == 4);
    for (const auto& v : m) {
        INFO("vertex " << (&v - m.data()) << ": normal (" << v.x << ", " << v.y << ", " << v.z << ")");
        CHECK(near(v, {0, 0, 1}));
    }
}

TEST_CASE("lab6.pixel_normal.interpolate_then_renormalize", "[lab06][task:T11][points:3]") {
    const glm::vec3 a(1, 0, 0), b(0, 1, 0), c(0, 0, 1);
    CHECK(near(interpolate_normal(a, b, c, {1, 0, 0}), a));
    CHECK(near(interpolate_normal(a, b, c, {0, 0, 1}), c));
    // Halfway between two normals 90° apart: the bisector, unit length (the raw
    // average has length 1/√2 — skipping the renormalisation darkens the middle).
    const glm::vec3 m = interpolate_normal(a, b, c, {0.5f, 0.5f, 0.0f});
    CHECK(near(m, unit(1, 1, 0)));
    CHECK(glm::length(m) == Approx(1.0).margin(1e-6));
    CHECK(near(interpolate_normal(a, b, c, {1.0f / 3, 1.0f / 3, 1.0f / 3}), unit(1, 1, 1), 1e-6f));
    // Opposite normals cancel: zero, not NaN [extreme].
    CHECK(interpolate_normal(a, -a, c, {0.5f, 0.5f, 0.0f}) == glm::vec3(0.0f));
}

TEST_CASE("lab6.shading_normal.back_faces", "[lab06][task:T12][points:1][extreme]") {
    const glm::vec3 n = unit(1, 2, 3);
    CHECK(shading_normal(n, true, false) == n);
    CHECK(shading_normal(n, true, true) == n);
    CHECK(shading_normal(n, false, false) == n);
    CHECK(shading_normal(n, false, true) == -n);
}

// Lab7.T15–T19 — environment maps. Expected values: hand values from the stated
// conventions (OpenGL's cube-map table), closed forms (solid angles), and the
// seam properties that follow from the contract (see envmap.hpp, T18).
#include "support/catch.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "07_textures/envmap.hpp"
#include "lab07_util.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/image_io.hpp"
#include "support/support.hpp"

using namespace rasterlab;
using namespace rasterlab::lab7;
using Catch::Matchers::ContainsSubstring;

namespace {

constexpr double pi = std::numbers::pi;

bool near2(glm::dvec2 a, glm::dvec2 b, double eps) { return std::abs(a.x - b.x) <= eps && std::abs(a.y - b.y) <= eps; }
bool near3(glm::dvec3 a, glm::dvec3 b, double eps) { return glm::length(a - b) <= eps; }

// A cube map whose faces hold distinct, face-coded constant colours + a ramp.
CubeMap coded_cube(int N) {
    std::array<ImageF, 6> f;
    for (int k = 0; k < 6; ++k) {
        f[static_cast<std::size_t>(k)] = ImageF(N, N, 4, 1.0f);
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) {
                float* p = f[static_cast<std::size_t>(k)].pixel(i, j);
                p[0] = static_cast<float>(k);
                p[1] = static_cast<float>(i);
                p[2] = static_cast<float>(j);
            }
    }
    return make_cube_map(std::move(f));
}

// A smooth function of direction: |∇| on the unit sphere ≤ √(1.5²+0.7²+1.1²) < 2.
Texel smooth(const glm::dvec3& d) {
    const double v = 1.5 * d.x + 0.7 * d.y - 1.1 * d.z;
    return Texel(static_cast<float>(v), 0.0f, 0.0f, 1.0f);
}

}  // namespace

TEST_CASE("lab7.latlong.hand_values_round_trip", "[lab07][task:T15][points:1]") {
    CHECK(near2(latlong_uv({0, 0, -1}), {0.5, 0.5}, 1e-15));
    CHECK(near2(latlong_uv({1, 0, 0}), {0.75, 0.5}, 1e-15));
    CHECK(near2(latlong_uv({-2, 0, 0}), {0.25, 0.5}, 1e-15));  // not unit
    CHECK(latlong_uv({0, 0, 1}).x == Approx(0.0).margin(1e-15));
    CHECK(latlong_uv({0, 3, 0}).y == 1.0);
    CHECK(latlong_uv({0.1, -1, 0.2}).y == Approx(0.5 + std::asin(-1 / std::sqrt(1.05)) / pi));
    CHECK(near3(latlong_direction({0.75, 0.5}), {1, 0, 0}, 1e-15));
    CHECK(near3(latlong_direction({0.5, 1.0}), {0, 1, 0}, 1e-15));
    CHECK(near2(latlong_uv({0, 0, 0}), {0.5, 0.5}, 0));  // defined for zero
    CHECK(near2(latlong_uv({NAN, 0, 1}), {0.5, 0.5}, 0));
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(0.0, 1.0), V(0.02, 0.98);
    for (int k = 0; k < 1000; ++k) {
        INFO("sample " << k);
        const glm::dvec2 uv(U(rng), V(rng));
        const glm::dvec3 d = latlong_direction(uv);
        CHECK(glm::length(d) == Approx(1.0).epsilon(1e-14));
        CHECK(near2(latlong_uv(d), uv, 1e-12));
    }
}

TEST_CASE("lab7.latlong.solid_angle", "[lab07][task:T16][points:2]") {
    const int W = 64, H = 32;
    double sum = 0;
    for (int j = 0; j < H; ++j) {
        INFO("row " << j << " of " << H);
        sum += W * latlong_texel_solid_angle(j, W, H);
        CHECK(latlong_texel_solid_angle(j, W, H) == Approx(latlong_texel_solid_angle(H - 1 - j, W, H)).epsilon(1e-12));
    }
    CHECK(sum == Approx(4 * pi).epsilon(1e-12));
    // Equator row / pole row = cot(π / 2H) (closed form in the contract).
    const double ratio = latlong_texel_solid_angle(H / 2, W, H) / latlong_texel_solid_angle(0, W, H);
    CHECK(ratio == Approx(1.0 / std::tan(pi / (2 * H))).epsilon(1e-10));
    CHECK(latlong_texel_solid_angle(-1, W, H) == 0.0);
    CHECK(latlong_texel_solid_angle(H, W, H) == 0.0);
}

TEST_CASE("lab7.cube.faces_table", "[lab07][task:T17][points:2]") {
    // The six axes hit their face's centre.
    const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int k = 0; k < 6; ++k) {
        INFO("axis (" << axes[k].x << ", " << axes[k].y << ", " << axes[k].z << "), face " << k);
        const CubeCoord c = cube_coord(2.0 * axes[k]);
        CHECK(c.face == k);
        CHECK(near2(c.uv, {0.5, 0.5}, 1e-15));
    }
    // OpenGL's table, (sc, tc) per face; our uv = (s, 1 − t).
    // +X: sc = −z, tc = −y. d = (1, 0, −0.5): sc = 0.5 → s = 0.75.
    CHECK(near2(cube_coord({1, 0, -0.5}).uv, {0.75, 0.5}, 1e-15));
    CHECK(near2(cube_coord({1, 0.5, 0}).uv, {0.5, 0.75}, 1e-15));  // +y is up on a side face
    CHECK(near2(cube_coord({-1, 0, 0.5}).uv, {0.75, 0.5}, 1e-15));  // −X: sc = +z
    CHECK(near2(cube_coord({0.5, 1, 0}).uv, {0.75, 0.5}, 1e-15));   // +Y: sc = +x
    CHECK(near2(cube_coord({0, 1, 0.5}).uv, {0.5, 0.25}, 1e-15));   // +Y: tc = +z → v = 1 − t
    CHECK(near2(cube_coord({0, -1, 0.5}).uv, {0.5, 0.75}, 1e-15));  // −Y: tc = −z
    CHECK(near2(cube_coord({0.5, 0, 1}).uv, {0.75, 0.5}, 1e-15));   // +Z: sc = +x
    CHECK(near2(cube_coord({0.5, 0, -1}).uv, {0.25, 0.5}, 1e-15));  // −Z: sc = −x
    CHECK(near2(cube_coord({0, -0.5, -1}).uv, {0.5, 0.25}, 1e-15));
    // Ties: x before y before z.
    CHECK(cube_coord({1, 1, 1}).face == 0);
    CHECK(cube_coord({0, -1, 1}).face == 3);
    CHECK(cube_coord({-1, 0, 1}).face == 1);
    CHECK(cube_coord({0, 0, 0}).face == 5);
}

TEST_CASE("lab7.cube.round_trip", "[lab07][task:T17][points:1]") {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    for (int k = 0; k < 6; ++k)
        for (int n = 0; n < 200; ++n) {
            INFO("face " << k << ", sample " << n);
            const glm::dvec2 uv(U(rng), U(rng));
            const glm::dvec3 p = cube_direction(k, uv);
            CHECK(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) == Approx(1.0));
            const CubeCoord c = cube_coord(3.0 * p);
            if (std::abs(uv.x - 0.5) < 0.499 && std::abs(uv.y - 0.5) < 0.499) {  // off the edges (ties)
                CHECK(c.face == k);
                CHECK(near2(c.uv, uv, 1e-12));
            }
        }
}

TEST_CASE("lab7.cube.seams_edges", "[lab07][task:T18][points:2]") {
    const int N = 16;
    const CubeMap cube = cube_map_from(N, smooth);
    // A constant map returns the constant everywhere, edges and corners included.
    const CubeMap flat = cube_map_from(N, [](const glm::dvec3&) { return Texel(0.25f, 0.5f, 0.75f, 1.0f); });
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    for (int n = 0; n < 500; ++n) {
        INFO("direction " << n);
        const glm::dvec3 d(U(rng), U(rng), U(rng));
        const Texel t = sample_cube(flat, d);
        CHECK(t.x == Approx(0.25f));
        CHECK(t.z == Approx(0.75f));
    }
    // Across each of the 12 edges: two directions 1e-7 apart, on the two faces.
    // The contract makes both sides the mean of the same two facing edge texels,
    // so the values agree up to the function's change over 1e-7 (< 2e-7) and
    // float rounding: bound 1e-4. A per-face clamp instead returns each face's
    // own edge texel: a jump of about half a texel step (2/N rad × |∇| ≈ 0.1).
    double worst_seamless = 0, worst_clamped = 0;
    for (int axis = 0; axis < 3; ++axis)
        for (int sa = -1; sa <= 1; sa += 2)
            for (int sb = -1; sb <= 1; sb += 2)
                for (double along : {-0.7, -0.2, 0.3, 0.8}) {
                    INFO("edge along " << "xyz"[axis] << ", sides " << sa << ", " << sb << ", at " << along);
                    // Edge between the faces of axes a and b (≠ axis), running along `axis`.
                    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
                    glm::dvec3 d0(0.0), d1(0.0);
                    d0[axis] = d1[axis] = along;
                    d0[a] = sa * 1.0;
                    d0[b] = sb * (1.0 - 1e-7);
                    d1[a] = sa * (1.0 - 1e-7);
                    d1[b] = sb * 1.0;
                    REQUIRE(cube_coord(d0).face != cube_coord(d1).face);
                    worst_seamless = std::max(worst_seamless,
                                              static_cast<double>(std::abs(sample_cube(cube, d0).x - sample_cube(cube, d1).x)));
                    worst_clamped = std::max(worst_clamped, static_cast<double>(std::abs(
                                                                sample_cube_clamped(cube, d0).x - sample_cube_clamped(cube, d1).x)));
                }
    INFO("seamless max jump " << worst_seamless << ", per-face clamp " << worst_clamped);
    CHECK(worst_seamless < 1e-4);
    CHECK(worst_clamped > 0.05);  // the seam the lookup must remove is really there
    // At an edge point exactly, the value is the mean of the two facing edge texels.
    const CubeMap coded = coded_cube(4);
    const Texel e = sample_cube(coded, {1.0, 0.0, -1.0});  // the +X / −Z edge, tie → +X, at its middle (v = ½)
    CHECK(e.x == Approx((0.0 + 5.0) / 2));  // faces 0 and 5 weighted ½ each
}

TEST_CASE("lab7.cube.seams_corners", "[lab07][task:T18][points:2][extreme]") {
    const int N = 4;
    const CubeMap coded = coded_cube(N);
    // At every cube corner: the mean of the three corner texels, whichever face
    // the direction is assigned to (probe each face with a tiny nudge).
    for (int sx = -1; sx <= 1; sx += 2)
        for (int sy = -1; sy <= 1; sy += 2)
            for (int sz = -1; sz <= 1; sz += 2) {
                INFO("corner (" << sx << ", " << sy << ", " << sz << ")");
                const glm::dvec3 c(sx, sy, sz);
                // The three faces at this corner and their corner texels.
                double expect = 0;
                for (int axis = 0; axis < 3; ++axis) {
                    INFO("face of axis " << "xyz"[axis]);
                    const int face = 2 * axis + (c[axis] > 0 ? 0 : 1);
                    const CubeCoord cc = cube_coord(c + glm::dvec3(axis == 0 ? 1e-9 * sx : 0, axis == 1 ? 1e-9 * sy : 0,
                                                                   axis == 2 ? 1e-9 * sz : 0));
                    REQUIRE(cc.face == face);
                    expect += face;
                }
                expect /= 3.0;
                for (int axis = 0; axis < 3; ++axis) {
                    glm::dvec3 d = c;
                    d[axis] *= 1.0 + 1e-12;
                    const Texel t = sample_cube(coded, d);
                    INFO("corner " << sx << sy << sz << " via axis " << axis);
                    CHECK(t.x == Approx(expect).margin(1e-6));
                    CHECK(std::isfinite(t.y));
                }
            }
}

TEST_CASE("lab7.reflect.law", "[lab07][task:T19][points:1]") {
    const glm::dvec3 n(0, 1, 0);
    CHECK(near3(reflect_incident({0, -1, 0}, n), {0, 1, 0}, 0));
    CHECK(near3(reflect_incident({1, 0, 0}, n), {1, 0, 0}, 0));
    CHECK(near3(reflect_incident({1, -1, 0}, n), {1, 1, 0}, 1e-15));
    const glm::dvec3 m = glm::normalize(glm::dvec3(0.3, 0.8, -0.5)), i(0.2, -0.9, 0.4);
    const glm::dvec3 r = reflect_incident(i, m);
    CHECK(glm::length(r) == Approx(glm::length(i)));
    CHECK(glm::dot(r, m) == Approx(-glm::dot(i, m)));
}

TEST_CASE("lab7.envmap.load_errors", "[lab07][task:T18][points:0]") {
    const std::filesystem::path dir = scratch_dir("lab07_envmap_load");
    std::filesystem::remove_all(dir / "cube");  // a previous run's faces
    CHECK_THROWS_AS(load_environment_map(dir / "missing.exr"), InputError);
    const std::filesystem::path cube = dir / "cube";
    std::filesystem::create_directories(cube);
    CHECK_THROWS_WITH(load_environment_map(cube), ContainsSubstring("px"));
    const char* names[6] = {"px", "nx", "py", "ny", "pz", "nz"};
    for (int k = 0; k < 5; ++k) write_exr(cube / (std::string(names[k]) + ".exr"), ImageF(4, 4, 4, 0.5f));
    CHECK_THROWS_WITH(load_environment_map(cube), ContainsSubstring("nz.exr"));
    write_exr(cube / "nz.exr", ImageF(4, 3, 4, 0.5f));
    CHECK_THROWS_WITH(load_environment_map(cube), ContainsSubstring("not square"));
    write_exr(cube / "nz.exr", ImageF(4, 4, 4, 0.5f));
    const EnvironmentMap env = load_environment_map(cube);
    CHECK(env.kind == EnvironmentMap::Kind::cube);
    CHECK(env.sample({0.3, -0.2, 0.9}).x == Approx(0.5f));
    write_exr(dir / "sky.exr", ImageF(8, 4, 4, 2.0f));
    const EnvironmentMap ll = load_environment_map(dir / "sky.exr");
    CHECK(ll.kind == EnvironmentMap::Kind::latlong);
    CHECK(ll.sample({0, 1, 0}).x == Approx(2.0f));
}

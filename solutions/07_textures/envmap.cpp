// Lab 7 part 2 — environment maps (环境光贴图): lat-long and cube maps, seamless
// cube filtering, reflection. The ONE source of solution and skeleton
// (tools/skelgen.py writes labs/07_textures/envmap.cpp from it).
// Contracts: labs/07_textures/envmap.hpp.
#include "07_textures/envmap.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <system_error>

#include "rasterlab/error.hpp"
#include "rasterlab/image_io.hpp"

namespace rasterlab::lab7 {

glm::dvec2 latlong_uv(const glm::dvec3& d) {
    // BEGIN SOLUTION
    const double len = std::sqrt(glm::dot(d, d));
    if (!(len > 0) || !std::isfinite(len)) return {0.5, 0.5};
    const double pi = std::numbers::pi;
    double u = 0.5 + std::atan2(d.x, -d.z) / (2.0 * pi);
    if (u >= 1.0) u -= 1.0;
    const double v = 0.5 + std::asin(std::clamp(d.y / len, -1.0, 1.0)) / pi;
    return {u, v};
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T15a): Application of Texture › Spherical Environment Map — u from atan2(x, −z), v from asin(y).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: latlong_uv");
}

glm::dvec3 latlong_direction(const glm::dvec2& uv) {
    // BEGIN SOLUTION
    const double pi = std::numbers::pi;
    const double phi = 2.0 * pi * (uv.x - 0.5), theta = pi * (uv.y - 0.5);
    return {std::cos(theta) * std::sin(phi), std::sin(theta), -std::cos(theta) * std::cos(phi)};
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T15b): the inverse of T15a: φ = 2π(u − ½), θ = π(v − ½).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: latlong_direction");
}

double latlong_texel_solid_angle(int j, int W, int H) {
    // BEGIN SOLUTION
    if (W <= 0 || H <= 0 || j < 0 || j >= H) return 0.0;
    const double pi = std::numbers::pi;
    const double t0 = pi * (static_cast<double>(j) / H - 0.5), t1 = pi * (static_cast<double>(j + 1) / H - 0.5);
    return 2.0 * pi * (std::sin(t1) - std::sin(t0)) / W;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T16): the band's area 2π(sin θ1 − sin θ0), shared by W texels.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: latlong_texel_solid_angle");
}

CubeCoord cube_coord(const glm::dvec3& d) {
    // BEGIN SOLUTION
    const double ax = std::abs(d.x), ay = std::abs(d.y), az = std::abs(d.z);
    CubeCoord c;
    if (!std::isfinite(ax + ay + az) || !(ax + ay + az > 0)) return c;
    double sc, tc, ma;
    if (ax >= ay && ax >= az) {
        ma = ax;
        c.face = d.x >= 0 ? 0 : 1;
        sc = d.x >= 0 ? -d.z : d.z;
        tc = -d.y;
    } else if (ay >= az) {
        ma = ay;
        c.face = d.y >= 0 ? 2 : 3;
        sc = d.x;
        tc = d.y >= 0 ? d.z : -d.z;
    } else {
        ma = az;
        c.face = d.z >= 0 ? 4 : 5;
        sc = d.z >= 0 ? d.x : -d.x;
        tc = -d.y;
    }
    const double s = 0.5 * (sc / ma + 1.0), t = 0.5 * (tc / ma + 1.0);
    c.uv = {s, 1.0 - t};
    return c;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T17a): the major axis, then OpenGL's table (sc, tc, ma); uv = (s, 1 − t).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: cube_coord");
}

glm::dvec3 cube_direction(int face, const glm::dvec2& uv) {
    // BEGIN SOLUTION
    const double sc = 2.0 * uv.x - 1.0, tc = 1.0 - 2.0 * uv.y;
    switch (face) {
        case 0: return {1.0, -tc, -sc};
        case 1: return {-1.0, -tc, sc};
        case 2: return {sc, 1.0, tc};
        case 3: return {sc, -1.0, -tc};
        case 4: return {sc, -tc, 1.0};
        default: return {-sc, -tc, -1.0};
    }
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T17b): invert the table: ma = 1 on the face's axis, sc = 2u − 1, tc = 1 − 2v.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: cube_direction");
}

Texel sample_cube(const CubeMap& cube, const glm::dvec3& d) {
    // BEGIN SOLUTION
    const int N = cube.size();
    if (N <= 0) return Texel(0.0f);
    const CubeCoord c = cube_coord(d);
    const double s = c.uv.x * N - 0.5, t = c.uv.y * N - 0.5;
    const double fi = std::floor(s), fj = std::floor(t);
    const int i0 = static_cast<int>(fi), j0 = static_cast<int>(fj);
    const float a = static_cast<float>(s - fi), b = static_cast<float>(t - fj);
    const ImageF& face = cube.faces[static_cast<std::size_t>(c.face)];
    Texel tap[2][2];
    bool corner[2][2] = {{false, false}, {false, false}};
    for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di) {
            const int i = i0 + di, j = j0 + dj;
            const bool in_i = i >= 0 && i < N, in_j = j >= 0 && j < N;
            if (in_i && in_j) {
                tap[dj][di] = fetch(face, i, j);
            } else if (in_i || in_j) {
                const glm::dvec3 p = cube_direction(c.face, {(i + 0.5) / N, (j + 0.5) / N});
                const CubeCoord n = cube_coord(p);
                const int ni = std::clamp(static_cast<int>(std::floor(n.uv.x * N)), 0, N - 1);
                const int nj = std::clamp(static_cast<int>(std::floor(n.uv.y * N)), 0, N - 1);
                tap[dj][di] = fetch(cube.faces[static_cast<std::size_t>(n.face)], ni, nj);
            } else {
                corner[dj][di] = true;
            }
        }
    for (int dj = 0; dj < 2; ++dj)
        for (int di = 0; di < 2; ++di)
            if (corner[dj][di]) tap[dj][di] = (tap[dj][1 - di] + tap[1 - dj][di] + tap[1 - dj][1 - di]) / 3.0f;
    const Texel u0 = tap[0][0] + a * (tap[0][1] - tap[0][0]);
    const Texel u1 = tap[1][0] + a * (tap[1][1] - tap[1][0]);
    return u0 + b * (u1 - u0);
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T18): bilinear taps; a tap past one edge from the neighbour face, past a corner the mean of the other three.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: sample_cube");
}

glm::dvec3 reflect_incident(const glm::dvec3& incident, const glm::dvec3& n) {
    // BEGIN SOLUTION
    return incident - 2.0 * glm::dot(incident, n) * n;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T19): r = i − 2(i·n)n.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: reflect_incident");
}

}  // namespace rasterlab::lab7

// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/07_textures/envmap.cpp instead, never this file.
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
    // TODO(Lab7.T15a): Application of Texture › Spherical Environment Map — u from atan2(x, −z), v from asin(y).
    throw rasterlab::NotImplemented("lab 7: latlong_uv");
}

glm::dvec3 latlong_direction(const glm::dvec2& uv) {
    // TODO(Lab7.T15b): the inverse of T15a: φ = 2π(u − ½), θ = π(v − ½).
    throw rasterlab::NotImplemented("lab 7: latlong_direction");
}

double latlong_texel_solid_angle(int j, int W, int H) {
    // TODO(Lab7.T16): the band's area 2π(sin θ1 − sin θ0), shared by W texels.
    throw rasterlab::NotImplemented("lab 7: latlong_texel_solid_angle");
}

CubeCoord cube_coord(const glm::dvec3& d) {
    // TODO(Lab7.T17a): the major axis, then OpenGL's table (sc, tc, ma); uv = (s, 1 − t).
    throw rasterlab::NotImplemented("lab 7: cube_coord");
}

glm::dvec3 cube_direction(int face, const glm::dvec2& uv) {
    // TODO(Lab7.T17b): invert the table: ma = 1 on the face's axis, sc = 2u − 1, tc = 1 − 2v.
    throw rasterlab::NotImplemented("lab 7: cube_direction");
}

Texel sample_cube(const CubeMap& cube, const glm::dvec3& d) {
    // TODO(Lab7.T18): bilinear taps; a tap past one edge from the neighbour face, past a corner the mean of the other three.
    throw rasterlab::NotImplemented("lab 7: sample_cube");
}

glm::dvec3 reflect_incident(const glm::dvec3& incident, const glm::dvec3& n) {
    // TODO(Lab7.T19): r = i − 2(i·n)n.
    throw rasterlab::NotImplemented("lab 7: reflect_incident");
}

}  // namespace rasterlab::lab7

// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/08_shadows/raycast.cpp instead, never this file.
// Lab 8 — ray–triangle intersection for the exact-shadow reference.
// One source of solution and skeleton; contract in labs/08_shadows/raycast.hpp.
#include "08_shadows/raycast.hpp"

#include <cmath>

#include "rasterlab/error.hpp"

namespace rasterlab::lab8 {

RayHit intersect_triangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                          double t_min, double t_max) {
    // TODO(Lab8.T9): Möller–Trumbore — det = e1·(dir × e2); u, v, t by division; closed triangle, open (t_min, t_max).
    throw rasterlab::NotImplemented("lab 8: intersect_triangle");
}

}  // namespace rasterlab::lab8

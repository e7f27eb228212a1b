// Lab 8 — ray–triangle intersection for the exact-shadow reference.
// One source of solution and skeleton; contract in labs/08_shadows/raycast.hpp.
#include "08_shadows/raycast.hpp"

#include <cmath>

#include "rasterlab/error.hpp"

namespace rasterlab::lab8 {

RayHit intersect_triangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                          double t_min, double t_max) {
    // BEGIN SOLUTION
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p = glm::cross(ray.dir, e2);
    const double det = glm::dot(e1, p);
    // Parallel, degenerate or NaN: the comparison is false and we miss.
    const double bound = kParallel * glm::length(ray.dir) * glm::length(glm::cross(e1, e2));
    if (!(std::abs(det) > bound)) return {};
    const glm::dvec3 s = ray.origin - a;
    const double u = glm::dot(s, p) / det;
    if (!(u >= 0.0 && u <= 1.0)) return {};
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(ray.dir, q) / det;
    if (!(v >= 0.0 && u + v <= 1.0)) return {};
    const double t = glm::dot(e2, q) / det;
    if (!(t > t_min && t < t_max)) return {};
    return {true, t, u, v};
    // END SOLUTION
    // STUDENT: // TODO(Lab8.T9): Möller–Trumbore — det = e1·(dir × e2); u, v, t by division; closed triangle, open (t_min, t_max).
    // STUDENT: throw rasterlab::NotImplemented("lab 8: intersect_triangle");
}

}  // namespace rasterlab::lab8

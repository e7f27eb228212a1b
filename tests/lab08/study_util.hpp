#pragma once
// Helpers of the Lab 8 study tests (public and hidden): the analytic shadow of
// a horizontal square, and counting over the eye's points. Expected values
// come from the geometry, never from the code under test.
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

#include "support/catch.hpp"
#include "08_shadows/study.hpp"

namespace lab8study {

using namespace rasterlab;
using namespace rasterlab::lab8;
namespace st = rasterlab::lab8::study;

// The square of st::square_scene: x, z in [−½, ½] at height h. Ground point Q
// (y = 0) and the unit direction l toward a directional light: Q is shadowed iff
// Q + (h / l.y)·l is in the square. Returns the L∞ margin: > 0 inside the
// shadow, < 0 outside.
inline double directional_margin(const glm::dvec3& Q, const glm::dvec3& l, double h) {
    const glm::dvec3 X = Q + ((h - Q.y) / l.y) * l;
    return 0.5 - std::max(std::abs(X.x), std::abs(X.z));
}

// The same for a point light at Lp (above the square): the segment Q → Lp
// meets the plane y = h at Q + ((h − Q.y)/(Lp.y − Q.y))·(Lp − Q).
inline double point_margin(const glm::dvec3& Q, const glm::dvec3& Lp, double h) {
    const glm::dvec3 X = Q + ((h - Q.y) / (Lp.y - Q.y)) * (Lp - Q);
    return 0.5 - std::max(std::abs(X.x), std::abs(X.z));
}

}  // namespace lab8study

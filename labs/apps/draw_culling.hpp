#pragma once
// rasterlab_render's frustum culling of whole draws, before any per-draw work
// (Vertex Processing, texture decoding, the front end's transform, clipping
// and setup). Not a lab file.
//
// A draw is culled when the 8 corners of its object-space bounding box, taken
// to clip space by its MVP, all lie outside ONE of the six planes of the view
// volume (x ≤ w, x ≥ −w, y ≤ w, y ≥ −w, z ≤ w, z ≥ −w). The box holds every
// triangle of the draw, and a convex set entirely on the outside of one plane
// has no visible point, so no visible triangle is ever culled (the test is
// conservative: a box that straddles a corner of the frustum is kept; the front
// end then drops its triangles one by one, counted as "triangles outside the
// view volume"). Computed in double.
#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "03_rasterization/draw.hpp"

namespace rasterlab::apps {

// Whether some point of the box [lo, hi] (object space) may be visible through mvp.
inline bool box_may_be_visible(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dmat4& mvp) {
    // outside[p]: every corner so far is outside plane p.
    bool outside[6] = {true, true, true, true, true, true};
    for (int c = 0; c < 8; ++c) {
        const glm::dvec4 p = mvp * glm::dvec4(c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z, 1.0);
        const double d[6] = {p.w - p.x, p.w + p.x, p.w - p.y, p.w + p.y, p.w - p.z, p.w + p.z};
        for (int k = 0; k < 6; ++k) outside[k] = outside[k] && d[k] < 0.0;
    }
    for (bool o : outside)
        if (o) return false;
    return true;
}

// Per draw: 1 = may be visible (kept), 0 = culled. A draw without vertices is culled.
inline std::vector<char> visible_draws(std::span<const lab3::DrawCall> draws) {
    std::vector<char> keep(draws.size(), 0);
    for (std::size_t i = 0; i < draws.size(); ++i) {
        const lab3::DrawCall& d = draws[i];
        if (d.positions.empty() || d.indices.empty()) continue;
        glm::dvec3 lo(d.positions[0]), hi(d.positions[0]);
        for (const glm::vec3& p : d.positions) lo = glm::min(lo, glm::dvec3(p)), hi = glm::max(hi, glm::dvec3(p));
        keep[i] = box_may_be_visible(lo, hi, d.mvp) ? 1 : 0;
    }
    return keep;
}

}  // namespace rasterlab::apps

#pragma once
// Lab 8 — the exact-shadow reference: rays against the scene's triangles.
//
// Shadow mapping (阴影映射) answers "does the light see this point?" by looking
// the point up in a depth image rendered from the light; the answer is only as
// good as that image's resolution and bias (「shadow mapping › 问题」: 走样、分辨率,
// 数值精度问题). The reference answers the same question exactly: cast a ray
// from the point to the light and ask whether any triangle of the scene lies in
// between. The study (study.hpp) compares the two.
//
// Contract (student task Lab8.T9, body in raycast.cpp): intersect_triangle.
// Given (read, do not edit): Bvh — a bounding-volume hierarchy over the
// triangles (median split over centroids, axis-aligned boxes, slab test) with
// brute-force twins for small scenes and for the tests.
//
// Everything here is double precision: the reference should not have the
// precision problems it is meant to measure in the float shadow map.
// Everything here is single-threaded data + const queries: a Bvh may be
// queried from many threads at once.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace rasterlab::lab8 {

// origin + t·dir; dir need not be unit length (t is in units of |dir|).
struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 dir{0.0, 0.0, -1.0};
};

// hit: the ray meets the triangle at origin + t·dir = (1−u−v)·a + u·b + v·c.
struct RayHit {
    bool hit = false;
    double t = 0.0, u = 0.0, v = 0.0;
};

// |det| at or below kParallel·|dir|·|(b−a)×(c−a)| is treated as parallel: the
// ray's direction makes an angle below ~1e-12 rad with the triangle's plane
// (or the triangle has zero area, where the bound is 0 and det is 0). Lab 7's
// ray_triangle (Lab7.T31, 07_textures/ao.hpp) uses the same bound.
inline constexpr double kParallel = 1e-12;

// Lab8.T9 — ray–triangle intersection, Möller–Trumbore.
// 「纹理映射 › shadow mapping」: the notes' image-space algorithm ("An
// Image-space Algorithm — 不需要场景的几何信息, 有走样现象") is checked against
// the object-space one, which needs exactly that geometry: each shadow ray is
// tested against the triangles. The notes give no formula; this is Möller &
// Trumbore (1997), with Lab 3's barycentric coordinates (重心坐标) u, v. With e1 = b − a, e2 = c − a, p = dir × e2,
// det = e1·p, s = origin − a, q = s × e1:
//     u = (s·p)/det,  v = (dir·q)/det,  t = (e2·q)/det     (divide; do not multiply by 1/det)
// Contract:
//   * a hit needs |det| > kParallel·|dir|·|e1 × e2| (else: parallel ray or a
//     degenerate triangle → miss), u ≥ 0, v ≥ 0, u + v ≤ 1 (the triangle is
//     CLOSED: a ray through an edge or a vertex hits), and t_min < t < t_max
//     (OPEN: a shadow ray from a surface point with t_min = 0 does not hit the
//     point's own plane at t = 0);
//   * both faces hit (shadows are cast by back faces too);
//   * any NaN in the ray, the vertices, t_min or t_max → miss (write the tests
//     so that a NaN comparison rejects: `if (!(u >= 0)) miss`);
//   * on a miss the result is RayHit{} (hit false, t = u = v = 0).
// Tests: hand-computed t, u, v; parallel, degenerate, edge, vertex, shared-edge,
// origin-on-surface and NaN cases; the BVH agreeing with brute force.
RayHit intersect_triangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c,
                          double t_min, double t_max);

// ============================================================================
// Given: brute force and the BVH.
// ============================================================================

using Triangle = std::array<glm::dvec3, 3>;

inline bool finite(const glm::dvec3& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }
inline bool finite(const Ray& r) { return finite(r.origin) && finite(r.dir); }

// The nearest hit over all triangles (index in *tri, −1 on a miss).
inline RayHit closest_hit_brute(std::span<const Triangle> tris, const Ray& ray, double t_min, double t_max,
                                int* tri = nullptr) {
    RayHit best;
    int which = -1;
    for (std::size_t i = 0; i < tris.size(); ++i) {
        const RayHit h = intersect_triangle(ray, tris[i][0], tris[i][1], tris[i][2], t_min, best.hit ? best.t : t_max);
        if (h.hit) {
            best = h;
            which = static_cast<int>(i);
        }
    }
    if (tri) *tri = which;
    return best;
}

// Whether any triangle meets the ray in (t_min, t_max).
inline bool occluded_brute(std::span<const Triangle> tris, const Ray& ray, double t_min, double t_max) {
    for (const Triangle& t : tris)
        if (intersect_triangle(ray, t[0], t[1], t[2], t_min, t_max).hit) return true;
    return false;
}

struct Aabb {
    glm::dvec3 lo{std::numeric_limits<double>::infinity()}, hi{-std::numeric_limits<double>::infinity()};
    void grow(const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void grow(const Aabb& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
};

// Slab test: does the ray pass through the box for some t in [t_min, t_max]?
// Conservative: each slab's interval is widened by 1e-12 of its size (rounding
// of (lo − o)/d is a few ulp), so a box is never rejected when a triangle in it
// is hit. A zero direction component needs the origin inside that slab.
inline bool ray_hits_box(const Aabb& b, const Ray& r, double t_min, double t_max) {
    double tn = t_min, tf = t_max;
    for (int k = 0; k < 3; ++k) {
        const double o = r.origin[k], d = r.dir[k];
        if (d == 0.0) {
            if (o < b.lo[k] || o > b.hi[k]) return false;
            continue;
        }
        double t0 = (b.lo[k] - o) / d, t1 = (b.hi[k] - o) / d;
        if (t0 > t1) std::swap(t0, t1);
        const double slack = 1e-12 * (std::abs(t0) + std::abs(t1)) + 1e-300;
        tn = std::max(tn, t0 - slack);
        tf = std::min(tf, t1 + slack);
        if (tn > tf) return false;
    }
    return true;
}

// A bounding-volume hierarchy over a triangle soup: each node's box holds its
// triangles; an inner node splits its triangles at the median of their
// centroids along the longest axis of the centroids' box (std::nth_element);
// a leaf holds at most `leaf_size` triangles (or triangles whose centroids all
// coincide). Triangles with a non-finite vertex are dropped (they can never be
// hit: intersect_triangle misses on NaN); dropped() counts them. Queries are
// iterative (an explicit stack), allocate nothing and are thread-safe.
class Bvh {
public:
    explicit Bvh(std::vector<Triangle> tris, int leaf_size = 4) : leaf_size_(std::max(1, leaf_size)) {
        for (Triangle& t : tris)
            if (finite(t[0]) && finite(t[1]) && finite(t[2]))
                tris_.push_back(t);
            else
                ++dropped_;
        order_.resize(tris_.size());
        std::iota(order_.begin(), order_.end(), 0u);
        centroid_.resize(tris_.size());
        for (std::size_t i = 0; i < tris_.size(); ++i)
            centroid_[i] = (tris_[i][0] + tris_[i][1] + tris_[i][2]) / 3.0;
        if (!tris_.empty()) build(0, static_cast<std::uint32_t>(tris_.size()));
        // Store the triangles in leaf order so a leaf reads one contiguous run.
        std::vector<Triangle> sorted(tris_.size());
        for (std::size_t i = 0; i < order_.size(); ++i) sorted[i] = tris_[order_[i]];
        tris_.swap(sorted);
        centroid_.clear();
        centroid_.shrink_to_fit();
    }

    std::size_t triangles() const { return tris_.size(); }
    std::size_t nodes() const { return nodes_.size(); }
    std::size_t dropped() const { return dropped_; }
    std::span<const Triangle> soup() const { return tris_; }  // in leaf order

    // Any hit in (t_min, t_max): the shadow-ray query.
    bool occluded(const Ray& ray, double t_min, double t_max) const {
        if (nodes_.empty() || !finite(ray)) return false;
        std::uint32_t stack[kStack];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& n = nodes_[stack[--top]];
            if (!ray_hits_box(n.box, ray, t_min, t_max)) continue;
            if (n.count > 0) {
                for (std::uint32_t i = n.first; i < n.first + n.count; ++i)
                    if (intersect_triangle(ray, tris_[i][0], tris_[i][1], tris_[i][2], t_min, t_max).hit) return true;
            } else {
                stack[top++] = n.first;
                stack[top++] = n.first + 1;
            }
        }
        return false;
    }

    // The nearest hit in (t_min, t_max); *tri = its index in soup(), −1 on a miss.
    RayHit closest(const Ray& ray, double t_min, double t_max, int* tri = nullptr) const {
        RayHit best;
        int which = -1;
        if (!nodes_.empty() && finite(ray)) {
            std::uint32_t stack[kStack];
            int top = 0;
            stack[top++] = 0;
            while (top > 0) {
                const Node& n = nodes_[stack[--top]];
                const double tf = best.hit ? best.t : t_max;
                if (!ray_hits_box(n.box, ray, t_min, tf)) continue;
                if (n.count > 0) {
                    for (std::uint32_t i = n.first; i < n.first + n.count; ++i) {
                        const RayHit h = intersect_triangle(ray, tris_[i][0], tris_[i][1], tris_[i][2], t_min,
                                                            best.hit ? best.t : t_max);
                        if (h.hit) {
                            best = h;
                            which = static_cast<int>(i);
                        }
                    }
                } else {
                    // Visit the child on the ray's side of the split first.
                    const bool flip = ray.dir[n.axis] < 0.0;
                    stack[top++] = n.first + (flip ? 0u : 1u);
                    stack[top++] = n.first + (flip ? 1u : 0u);
                }
            }
        }
        if (tri) *tri = which;
        return best;
    }

private:
    struct Node {
        Aabb box;
        std::uint32_t first = 0;  // leaf: first triangle; inner: index of the left child (right = first + 1)
        std::uint32_t count = 0;  // leaf: number of triangles; inner: 0
        int axis = 0;
    };
    // Median splits make the depth ≤ log2(n) + 1, so 128 entries hold any soup.
    static constexpr int kStack = 128;

    void build(std::uint32_t first, std::uint32_t count) {
        // Node 0 is the root; children are allocated in pairs.
        struct Job {
            std::uint32_t node, first, count;
        };
        nodes_.push_back({});
        std::vector<Job> jobs{{0, first, count}};
        while (!jobs.empty()) {
            const Job j = jobs.back();
            jobs.pop_back();
            Aabb box, cbox;
            for (std::uint32_t i = j.first; i < j.first + j.count; ++i) {
                const Triangle& t = tris_[order_[i]];
                for (const glm::dvec3& p : t) box.grow(p);
                cbox.grow(centroid_[order_[i]]);
            }
            const glm::dvec3 ext = cbox.hi - cbox.lo;
            const int axis = ext.x >= ext.y && ext.x >= ext.z ? 0 : (ext.y >= ext.z ? 1 : 2);
            nodes_[j.node].box = box;
            if (j.count <= static_cast<std::uint32_t>(leaf_size_) || ext[axis] <= 0.0) {
                nodes_[j.node].first = j.first;
                nodes_[j.node].count = j.count;
                continue;
            }
            const std::uint32_t half = j.count / 2;
            auto b = order_.begin() + j.first;
            std::nth_element(b, b + half, b + j.count, [&](std::uint32_t x, std::uint32_t y) {
                return centroid_[x][axis] < centroid_[y][axis] || (centroid_[x][axis] == centroid_[y][axis] && x < y);
            });
            const auto left = static_cast<std::uint32_t>(nodes_.size());
            nodes_.push_back({});
            nodes_.push_back({});
            nodes_[j.node].first = left;
            nodes_[j.node].count = 0;
            nodes_[j.node].axis = axis;
            jobs.push_back({left, j.first, half});
            jobs.push_back({left + 1, j.first + half, j.count - half});
        }
    }

    int leaf_size_;
    std::size_t dropped_ = 0;
    std::vector<Triangle> tris_;
    std::vector<std::uint32_t> order_;
    std::vector<glm::dvec3> centroid_;
    std::vector<Node> nodes_;
};

}  // namespace rasterlab::lab8

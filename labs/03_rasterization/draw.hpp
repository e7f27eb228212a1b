#pragma once
// Lab 3's frame: how your functions are called (read it; you do not edit it).
//
// FlatRenderer draws triangle lists with one flat colour per draw, no depth
// test (Lab 5 adds it): per triangle, in submission order,
//   clip_triangle (T1) → fan → to_screen (T2) → snap (T3) → setup_triangle (T5)
//   → bounding_box on the screen (T4) for binning;
// then, tiles in parallel (common's pipeline), per triangle of the tile's bin in
// order: cover_tile (T6) → colour writes. A render is bit-identical at any
// number of threads: every tile is drawn by one worker, in submission order.
//
// Clip and setup run in parallel too, over ranges of vertices and of
// triangles; each range keeps its own list and the lists are joined in order,
// so the output does not depend on the thread count either. A triangle whose
// three vertices are inside all six planes skips clip_triangle (T1's contract
// returns it unchanged), and each vertex is transformed and snapped once.
//
// Storage grows to the largest frame seen and is then reused: a steady stream
// of frames allocates nothing.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "03_rasterization/rasterization.hpp"
#include "rasterlab/framebuffer.hpp"
#include "rasterlab/pipeline.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/thread_pool.hpp"

namespace rasterlab::lab3 {

// One indexed triangle list: positions (object space), 3 indices per triangle,
// counter-clockwise = front; mvp takes object space to clip space (w > 0 visible).
struct DrawCall {
    std::span<const glm::vec3> positions;
    std::span<const std::uint32_t> indices;
    glm::dmat4 mvp{1.0};
    glm::vec4 color{1.0f};
};

class FlatRenderer {
public:
    explicit FlatRenderer(int threads = 0) : pool_(threads) {}
    int threads() const noexcept { return pool_.size(); }

    // Draws into fb (not cleared here). Adds times and counters to `report`.
    void render(std::span<const DrawCall> draws, CullMode cull, Framebuffer& fb, RunReport& report) {
        draws_ = draws;
        cull_ = cull;
        width_ = fb.width();
        height_ = fb.height();
        guard_ = guard_band(width_, height_);
        Counters total;
        {
            ScopedStage stage(report, "clip + setup");
            plan_jobs();
            // 1. Vertex stage, in parallel over vertex ranges: clip position,
            //    outcode and (for vertices inside every plane) the snapped
            //    screen position, once per vertex rather than once per use.
            pool_.parallel_for(static_cast<int>(vjobs_.size()), [self = this](int job, int) { self->run_vertices(job); });
            // 2. Triangles, in parallel over ranges; each range writes its own
            //    list, so the order is still the submission order.
            pool_.parallel_for(static_cast<int>(tjobs_.size()), [self = this](int job, int) { self->run_triangles(job); });
            // 3. Concatenate the lists in order (offsets first, then copies in parallel).
            std::size_t n = 0;
            for (TriangleJob& j : tjobs_) {
                j.offset = n;
                n += j.tris.size();
                total += j.counters;
            }
            tris_.resize(n);
            boxes_.resize(n);
            colors_.resize(n);
            pool_.parallel_for(static_cast<int>(tjobs_.size()), [self = this](int job, int) { self->gather(job); });
        }
        {
            ScopedStage stage(report, "binning");
            grid_ = TileGrid(width_, height_);
            bins_.build(grid_, boxes_);
        }
        long long fragments = 0;
        {
            ScopedStage stage(report, "raster");
            const std::size_t workers = static_cast<std::size_t>(pool_.size());
            if (scratch_.size() < workers) scratch_.resize(workers);
            for (Scratch& s : scratch_) s.fragments = 0;
            Framebuffer* target = &fb;
            for_each_tile(pool_, grid_, bins_, [self = this, target](const PixelRect& tile, std::span<const std::uint32_t> bin, int worker) {
                Scratch& s = self->scratch_[static_cast<std::size_t>(worker)];
                for (const std::uint32_t i : bin) {
                    const int n = cover_tile(self->tris_[i], tile, s.mask);
                    if (n == 0) continue;
                    s.fragments += n;
                    target->write(s.mask, self->colors_[i]);
                }
            });
            for (std::size_t w = 0; w < workers; ++w) fragments += scratch_[w].fragments;
        }
        report.add_count("triangles in", total.in);
        report.add_count("triangles clipped (partly visible)", total.clipped);
        report.add_count("triangles outside the view volume", total.outside);
        report.add_count("triangles culled (back faces)", total.culled);
        report.add_count("triangles of zero area (after snapping)", total.degenerate);
        report.add_count("triangles off screen", total.offscreen);
        report.add_count("triangles rasterized", static_cast<long long>(tris_.size()));
        report.add_count("bin entries", static_cast<long long>(bins_.entries()));
        report.add_count("fragments", fragments);
    }

private:
    // Work is cut into ranges of this many vertices / triangles. The output
    // does not depend on it (ranges are concatenated in order).
    static constexpr std::size_t kRange = 4096;
    // Outcode bits: bit k set = outside clipping plane k of clip_triangle (T1),
    // in its order and with its expressions; bit 6 = not finite, or w <= 0.
    static constexpr std::uint32_t kBadVertex = 1u << 6;

    struct Counters {
        long long in = 0, outside = 0, clipped = 0, culled = 0, degenerate = 0, offscreen = 0;
        Counters& operator+=(const Counters& o) {
            in += o.in, outside += o.outside, clipped += o.clipped;
            culled += o.culled, degenerate += o.degenerate, offscreen += o.offscreen;
            return *this;
        }
    };
    struct VertexJob {
        std::size_t draw, begin, end;
    };
    struct TriangleJob {
        std::size_t draw = 0, begin = 0, end = 0, offset = 0;
        std::vector<TriangleSetup> tris;
        std::vector<PixelRect> boxes;
        Counters counters;
    };
    struct alignas(64) Scratch {  // one per worker; aligned so workers do not share cache lines
        CoverageMask mask;
        long long fragments = 0;
    };

    void plan_jobs() {
        vjobs_.clear();
        base_.resize(draws_.size());
        std::size_t vertices = 0, t = 0;
        for (std::size_t d = 0; d < draws_.size(); ++d) {
            base_[d] = vertices;
            const std::size_t nv = draws_[d].positions.size();
            for (std::size_t b = 0; b < nv; b += kRange) vjobs_.push_back({d, b, std::min(nv, b + kRange)});
            vertices += nv;
            const std::size_t nt = draws_[d].indices.size() / 3;
            for (std::size_t b = 0; b < nt; b += kRange, ++t) {
                if (t == tjobs_.size()) tjobs_.emplace_back();
                TriangleJob& j = tjobs_[t];
                j.draw = d;
                j.begin = b;
                j.end = std::min(nt, b + kRange);
            }
        }
        tjobs_.resize(t);  // shrinking keeps the capacity of the jobs that stay
        clip_.resize(vertices);
        snapped_.resize(vertices);
        outcode_.resize(vertices);
    }

    void run_vertices(int job) {
        const VertexJob& j = vjobs_[static_cast<std::size_t>(job)];
        const DrawCall& d = draws_[j.draw];
        const double g = guard_;
        for (std::size_t i = j.begin; i < j.end; ++i) {
            const std::size_t o = base_[j.draw] + i;
            const Vec4 p = d.mvp * glm::dvec4(glm::dvec3(d.positions[i]), 1.0);
            clip_[o] = p;
            std::uint32_t code = 0;
            code |= !(p.w - p.z >= 0) ? 1u : 0u;
            code |= !(p.w + p.z >= 0) ? 2u : 0u;
            code |= !(g * p.w - p.x >= 0) ? 4u : 0u;
            code |= !(g * p.w + p.x >= 0) ? 8u : 0u;
            code |= !(g * p.w - p.y >= 0) ? 16u : 0u;
            code |= !(g * p.w + p.y >= 0) ? 32u : 0u;
            const bool finite = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.w);
            if (!finite || !(p.w > 0)) code |= kBadVertex;
            outcode_[o] = code;
            if (code == 0) {
                const ScreenVertex sv = to_screen(p, width_, height_);
                snapped_[o] = snap(Vec2(sv.x, sv.y));
            }
        }
    }

    // Setup and screen box of one snapped triangle; appended to the job's lists.
    void emit(TriangleJob& j, const std::array<FixedVec2, 3>& v) {
        TriangleSetup ts;
        if (!setup_triangle(v, cull_, ts)) {
            // Only for the counters: a back face has non-zero area.
            const std::int64_t area2 = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
            ++(cull_ == CullMode::back && area2 != 0 ? j.counters.culled : j.counters.degenerate);
            return;
        }
        const PixelRect box = bounding_box(v, PixelRect{0, 0, width_, height_});
        if (box.empty()) {
            ++j.counters.offscreen;
            return;
        }
        j.tris.push_back(ts);
        j.boxes.push_back(box);
    }

    void run_triangles(int job) {
        TriangleJob& j = tjobs_[static_cast<std::size_t>(job)];
        j.tris.clear();
        j.boxes.clear();
        j.counters = Counters{};
        j.counters.in = static_cast<long long>(j.end - j.begin);
        const DrawCall& d = draws_[j.draw];
        const std::size_t base = base_[j.draw];
        for (std::size_t t = j.begin; t < j.end; ++t) {
            const std::size_t ia = base + d.indices[3 * t], ib = base + d.indices[3 * t + 1],
                              ic = base + d.indices[3 * t + 2];
            if ((outcode_[ia] | outcode_[ib] | outcode_[ic]) == 0) {
                // Inside every plane: clip_triangle (T1) would return it
                // unchanged, so it is skipped (the common case by far).
                emit(j, {snapped_[ia], snapped_[ib], snapped_[ic]});
                continue;
            }
            const ClipPolygon poly = clip_triangle(clip_[ia], clip_[ib], clip_[ic], guard_);
            if (poly.count == 0) {
                ++j.counters.outside;
                continue;
            }
            if (poly.count != 3 || poly.v[0].bary != Vec3(1, 0, 0) || poly.v[1].bary != Vec3(0, 1, 0))
                ++j.counters.clipped;
            std::array<FixedVec2, kMaxClipVertices> s{};
            for (int k = 0; k < poly.count; ++k) {
                const ScreenVertex sv = to_screen(poly.v[static_cast<std::size_t>(k)].clip, width_, height_);
                s[static_cast<std::size_t>(k)] = snap(Vec2(sv.x, sv.y));
            }
            // A convex polygon: fan around vertex 0, keeping its winding.
            for (int k = 1; k + 1 < poly.count; ++k)
                emit(j, {s[0], s[static_cast<std::size_t>(k)], s[static_cast<std::size_t>(k + 1)]});
        }
    }

    void gather(int job) {
        const TriangleJob& j = tjobs_[static_cast<std::size_t>(job)];
        std::copy(j.tris.begin(), j.tris.end(), tris_.begin() + static_cast<std::ptrdiff_t>(j.offset));
        std::copy(j.boxes.begin(), j.boxes.end(), boxes_.begin() + static_cast<std::ptrdiff_t>(j.offset));
        std::fill_n(colors_.begin() + static_cast<std::ptrdiff_t>(j.offset), j.tris.size(), draws_[j.draw].color);
    }

    ThreadPool pool_;
    // The frame being drawn (valid during render()).
    std::span<const DrawCall> draws_;
    CullMode cull_ = CullMode::back;
    int width_ = 0, height_ = 0;
    double guard_ = 1.0;
    // Storage kept between frames.
    std::vector<VertexJob> vjobs_;
    std::vector<TriangleJob> tjobs_;
    std::vector<std::size_t> base_;  // first vertex of each draw in the arrays below
    std::vector<Vec4> clip_;
    std::vector<FixedVec2> snapped_;
    std::vector<std::uint32_t> outcode_;
    TileGrid grid_;
    Binner bins_;
    std::vector<TriangleSetup> tris_;
    std::vector<PixelRect> boxes_;
    std::vector<glm::vec4> colors_;
    std::vector<Scratch> scratch_;
};

}  // namespace rasterlab::lab3

#pragma once
// Lab 3's frame: how your functions are called (read it; you do not edit it).
//
// Two parts, so later labs reuse the first:
//
// FrontEnd — per triangle, in submission order,
//   clip_triangle (T1) → fan → to_screen (T2) → snap (T3) → setup_triangle (T5)
//   → bounding_box on the screen (T4) → binning into 64×64 tiles (common).
// It keeps, per emitted (set-up) triangle: its TriangleSetup and screen box, the
// draw it came from and its triangle index in that draw, and — only when asked
// (FrontEndOptions::keep_vertices; flat colour does not need them) — its three
// ScreenVertex and their barycentric weights w.r.t. the original triangle.
//
// FlatRenderer = FrontEnd + a flat tile stage: tiles in parallel (common's
// pipeline), per triangle of the tile's bin in order: cover_tile (T6) → colour
// writes. A render is bit-identical at any number of threads: every tile is
// drawn by one worker, in submission order. (Lab 4's SampleRenderer,
// labs/04_antialiasing/sample_draw.hpp, is the same FrontEnd + a tile stage
// with several samples per pixel.)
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
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "03_rasterization/rasterization.hpp"
#include "rasterlab/framebuffer.hpp"
#include "rasterlab/engine/cull_mode.hpp"
#include "rasterlab/engine/tiles.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/thread_pool.hpp"
#include "rasterlab/engine/counters.hpp"

namespace rasterlab::lab3 {

// One indexed triangle list: positions (object space), 3 indices per triangle,
// counter-clockwise = front; mvp takes object space to clip space (w > 0 visible).
struct DrawCall {
    std::span<const glm::vec3> positions;
    std::span<const std::uint32_t> indices;
    glm::dmat4 mvp{1.0};
    glm::vec4 color{1.0f};
};

// The vertices of one emitted triangle (after clipping and fanning): on screen
// (x, y unsnapped pixels, z = NDC z, inv_w = 1/w) and, for each, its weights
// w.r.t. the ORIGINAL triangle's vertices (identity when it was not clipped).
// An attribute at emitted vertex k is bary[k].x·A(a) + bary[k].y·A(b) + bary[k].z·A(c).
struct TriangleVertices {
    std::array<ScreenVertex, 3> v{};
    std::array<Vec3, 3> bary{Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)};
};

struct FrontEndOptions {
    CullMode cull = CullMode::back;
    // Boxes (and so bins) are grown by this many fixed units on every side: a
    // sample offset from the pixel centre of up to `box_margin` units in x and y
    // can then still only fall in a pixel of the box. 0 = pixel centres only.
    std::int64_t box_margin = 0;
    // Keep TriangleVertices per emitted triangle (depth, interpolation).
    bool keep_vertices = false;
};

class FrontEnd {
public:
    // Vertex stage, clip, fan, snap, setup, boxes (stage "clip + setup"), then
    // binning (stage "binning") for a width × height target.
    void run(ThreadPool& pool, std::span<const DrawCall> draws, int width, int height, const FrontEndOptions& options,
             RunReport& report) {
        draws_ = draws;
        opt_ = options;
        width_ = width;
        height_ = height;
        guard_ = guard_band(width_, height_);
        total_ = Counters{};
        {
            ScopedStage stage(report, "clip + setup");
            plan_jobs();
            // 1. Vertex stage, in parallel over vertex ranges: clip position,
            //    outcode and (for vertices inside every plane) the snapped
            //    screen position, once per vertex rather than once per use.
            pool.parallel_for(static_cast<int>(vjobs_.size()), [self = this](int job, int) { self->run_vertices(job); });
            // 2. Triangles, in parallel over ranges; each range writes its own
            //    list, so the order is still the submission order.
            pool.parallel_for(static_cast<int>(tjobs_.size()), [self = this](int job, int) { self->run_triangles(job); });
            // 3. Concatenate the lists in order (offsets first, then copies in parallel).
            std::size_t n = 0;
            for (TriangleJob& j : tjobs_) {
                j.offset = n;
                n += j.tris.size();
                total_ += j.counters;
            }
            tris_.resize(n);
            boxes_.resize(n);
            draw_.resize(n);
            prim_.resize(n);
            verts_.resize(opt_.keep_vertices ? n : 0);
            pool.parallel_for(static_cast<int>(tjobs_.size()), [self = this](int job, int) { self->gather(job); });
        }
        {
            ScopedStage stage(report, "binning");
            grid_ = TileGrid(width_, height_);
            bins_.build(grid_, boxes_);
        }
    }

    // The triangle counters of the last run, and the bin entries.
    void add_counts(RunReport& report) const {
        report.add_count(counters::triangles_in, total_.in);
        report.add_count(counters::triangles_clipped, total_.clipped);
        report.add_count(counters::triangles_outside, total_.outside);
        report.add_count(counters::triangles_culled, total_.culled);
        report.add_count(counters::triangles_degenerate, total_.degenerate);
        report.add_count(counters::triangles_offscreen, total_.offscreen);
        report.add_count(counters::triangles_rasterized, static_cast<long long>(tris_.size()));
        report.add_count(counters::bin_entries, static_cast<long long>(bins_.entries()));
    }

    // Emitted triangles of the last run, in submission order.
    std::size_t size() const noexcept { return tris_.size(); }
    const TriangleSetup& setup(std::size_t i) const noexcept { return tris_[i]; }
    const PixelRect& box(std::size_t i) const noexcept { return boxes_[i]; }
    std::uint32_t draw_index(std::size_t i) const noexcept { return draw_[i]; }
    std::uint32_t triangle_index(std::size_t i) const noexcept { return prim_[i]; }  // within its draw
    // Only when run with keep_vertices (otherwise nullptr).
    const TriangleVertices* vertices(std::size_t i) const noexcept {
        return opt_.keep_vertices ? &verts_[i] : nullptr;
    }
    std::span<const DrawCall> draws() const noexcept { return draws_; }
    const TileGrid& grid() const noexcept { return grid_; }
    const Binner& bins() const noexcept { return bins_; }
    int width() const noexcept { return width_; }
    int height() const noexcept { return height_; }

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
        std::vector<std::uint32_t> prims;
        std::vector<TriangleVertices> verts;
        Counters counters;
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
        screen_.resize(opt_.keep_vertices ? vertices : 0);
    }

    void run_vertices(int job) {
        const VertexJob& j = vjobs_[static_cast<std::size_t>(job)];
        const DrawCall& d = draws_[j.draw];
        const double g = guard_;
        const bool keep = opt_.keep_vertices;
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
                if (keep) screen_[o] = sv;
            }
        }
    }

    // Setup and screen box of one snapped triangle; appended to the job's lists.
    // Returns whether it was kept.
    bool emit(TriangleJob& j, const std::array<FixedVec2, 3>& v, std::uint32_t prim) {
        TriangleSetup ts;
        if (!setup_triangle(v, opt_.cull, ts)) {
            // Only for the counters: a back face has non-zero area.
            const std::int64_t area2 = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
            ++(opt_.cull == CullMode::back && area2 != 0 ? j.counters.culled : j.counters.degenerate);
            return false;
        }
        PixelRect box;
        if (opt_.box_margin == 0) {
            box = bounding_box(v, PixelRect{0, 0, width_, height_});
        } else {
            // The pixels whose centre ± margin can fall in the triangle's box.
            const std::int64_t m = opt_.box_margin;
            const FixedVec2 lo{std::min({v[0].x, v[1].x, v[2].x}) - m, std::min({v[0].y, v[1].y, v[2].y}) - m};
            const FixedVec2 hi{std::max({v[0].x, v[1].x, v[2].x}) + m, std::max({v[0].y, v[1].y, v[2].y}) + m};
            box = bounding_box({lo, hi, lo}, PixelRect{0, 0, width_, height_});
        }
        if (box.empty()) {
            ++j.counters.offscreen;
            return false;
        }
        j.tris.push_back(ts);
        j.boxes.push_back(box);
        j.prims.push_back(prim);
        return true;
    }

    void run_triangles(int job) {
        TriangleJob& j = tjobs_[static_cast<std::size_t>(job)];
        j.tris.clear();
        j.boxes.clear();
        j.prims.clear();
        j.verts.clear();
        j.counters = Counters{};
        j.counters.in = static_cast<long long>(j.end - j.begin);
        const DrawCall& d = draws_[j.draw];
        const std::size_t base = base_[j.draw];
        const bool keep = opt_.keep_vertices;
        for (std::size_t t = j.begin; t < j.end; ++t) {
            const std::size_t ia = base + d.indices[3 * t], ib = base + d.indices[3 * t + 1],
                              ic = base + d.indices[3 * t + 2];
            const std::uint32_t prim = static_cast<std::uint32_t>(t);
            if ((outcode_[ia] | outcode_[ib] | outcode_[ic]) == 0) {
                // Inside every plane: clip_triangle (T1) would return it
                // unchanged, so it is skipped (the common case by far).
                if (emit(j, {snapped_[ia], snapped_[ib], snapped_[ic]}, prim) && keep) {
                    TriangleVertices tv;
                    tv.v = {screen_[ia], screen_[ib], screen_[ic]};
                    j.verts.push_back(tv);
                }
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
            std::array<ScreenVertex, kMaxClipVertices> sv{};
            for (int k = 0; k < poly.count; ++k) {
                const std::size_t uk = static_cast<std::size_t>(k);
                sv[uk] = to_screen(poly.v[uk].clip, width_, height_);
                s[uk] = snap(Vec2(sv[uk].x, sv[uk].y));
            }
            // A convex polygon: fan around vertex 0, keeping its winding.
            for (int k = 1; k + 1 < poly.count; ++k) {
                const std::size_t k1 = static_cast<std::size_t>(k), k2 = static_cast<std::size_t>(k + 1);
                if (emit(j, {s[0], s[k1], s[k2]}, prim) && keep) {
                    TriangleVertices tv;
                    tv.v = {sv[0], sv[k1], sv[k2]};
                    tv.bary = {poly.v[0].bary, poly.v[k1].bary, poly.v[k2].bary};
                    j.verts.push_back(tv);
                }
            }
        }
    }

    void gather(int job) {
        const TriangleJob& j = tjobs_[static_cast<std::size_t>(job)];
        const auto at = static_cast<std::ptrdiff_t>(j.offset);
        std::copy(j.tris.begin(), j.tris.end(), tris_.begin() + at);
        std::copy(j.boxes.begin(), j.boxes.end(), boxes_.begin() + at);
        std::copy(j.prims.begin(), j.prims.end(), prim_.begin() + at);
        std::fill_n(draw_.begin() + at, j.tris.size(), static_cast<std::uint32_t>(j.draw));
        if (opt_.keep_vertices) std::copy(j.verts.begin(), j.verts.end(), verts_.begin() + at);
    }

    // The frame being drawn (valid during run() and until the next one).
    std::span<const DrawCall> draws_;
    FrontEndOptions opt_;
    int width_ = 0, height_ = 0;
    double guard_ = 1.0;
    Counters total_;
    // Storage kept between frames.
    std::vector<VertexJob> vjobs_;
    std::vector<TriangleJob> tjobs_;
    std::vector<std::size_t> base_;  // first vertex of each draw in the arrays below
    std::vector<Vec4> clip_;
    std::vector<FixedVec2> snapped_;
    std::vector<ScreenVertex> screen_;  // only with keep_vertices
    std::vector<std::uint32_t> outcode_;
    TileGrid grid_;
    Binner bins_;
    std::vector<TriangleSetup> tris_;
    std::vector<PixelRect> boxes_;
    std::vector<std::uint32_t> draw_, prim_;
    std::vector<TriangleVertices> verts_;
};

class FlatRenderer {
public:
    explicit FlatRenderer(int threads = 0) : pool_(threads) {}
    int threads() const noexcept { return pool_.size(); }

    // Draws into fb (not cleared here). Adds times and counters to `report`.
    void render(std::span<const DrawCall> draws, CullMode cull, Framebuffer& fb, RunReport& report) {
        FrontEndOptions options;
        options.cull = cull;
        front_.run(pool_, draws, fb.width(), fb.height(), options, report);
        long long fragments = 0;
        {
            ScopedStage stage(report, "raster");
            colors_.resize(draws.size());
            for (std::size_t d = 0; d < draws.size(); ++d) colors_[d] = draws[d].color;
            const std::size_t workers = static_cast<std::size_t>(pool_.size());
            if (scratch_.size() < workers) scratch_.resize(workers);
            for (Scratch& s : scratch_) s.fragments = 0;
            Framebuffer* target = &fb;
            // A pending Framebuffer::clear is done here, tile by tile, by the
            // worker that draws the tile, after drawing it and only on the
            // pixels nothing was drawn on (every tile is visited, empty or not).
            lazy_clear_ = fb.take_clear(clear_color_);
            for_each_tile(pool_, front_.grid(), front_.bins(),
                          [self = this, target](const PixelRect& tile, std::span<const std::uint32_t> bin, int worker) {
                              Scratch& s = self->scratch_[static_cast<std::size_t>(worker)];
                              const FrontEnd& fe = self->front_;
                              const bool mark = self->lazy_clear_;
                              if (mark) std::fill_n(s.drawn.begin(), tile.height(), std::uint64_t{0});
                              for (const std::uint32_t i : bin) {
                                  const int n = cover_tile(fe.setup(i), tile, s.mask);
                                  if (n == 0) continue;
                                  s.fragments += n;
                                  target->write(s.mask, self->colors_[fe.draw_index(i)]);
                                  if (mark) {  // the rows of the box (cover_tile zeroes the others)
                                      const PixelRect& box = fe.box(i);
                                      const int j0 = std::max(box.y0, tile.y0) - tile.y0,
                                                j1 = std::min(box.y1, tile.y1) - tile.y0;
                                      for (int j = j0; j < j1; ++j)
                                          s.drawn[static_cast<std::size_t>(j)] |= s.mask.rows[static_cast<std::size_t>(j)];
                                  }
                              }
                              if (mark) target->clear_except(tile, s.drawn.data(), self->clear_color_);
                          });
            for (std::size_t w = 0; w < workers; ++w) fragments += scratch_[w].fragments;
        }
        front_.add_counts(report);
        report.add_count(counters::fragments, fragments);
    }

private:
    struct alignas(64) Scratch {  // one per worker; aligned so workers do not share cache lines
        CoverageMask mask;
        std::array<std::uint64_t, kTileSize> drawn{};  // pixels drawn in the tile (lazy clear)
        long long fragments = 0;
    };

    ThreadPool pool_;
    FrontEnd front_;
    std::vector<glm::vec4> colors_;  // per draw
    std::vector<Scratch> scratch_;
    bool lazy_clear_ = false;  // this frame clears each tile first (Framebuffer::take_clear)
    glm::vec4 clear_color_{0.0f};
};

}  // namespace rasterlab::lab3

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
// Storage grows to the largest frame seen and is then reused: the
// per-triangle and per-pixel loops allocate nothing.
#include <algorithm>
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
        const int width = fb.width(), height = fb.height();
        const PixelRect screen = fb.rect();
        const double guard = guard_band(width, height);
        tris_.clear();
        boxes_.clear();
        colors_.clear();
        // Room for one set-up triangle per input triangle (clipping rarely adds
        // more), so the per-triangle loop does not reallocate.
        std::size_t total = 0, max_vertices = 0;
        for (const DrawCall& d : draws) {
            total += d.indices.size() / 3;
            max_vertices = std::max(max_vertices, d.positions.size());
        }
        tris_.reserve(total);
        boxes_.reserve(total);
        colors_.reserve(total);
        clip_.reserve(max_vertices);
        long long in = 0, outside = 0, clipped = 0, culled = 0, degenerate = 0, offscreen = 0;
        {
            ScopedStage stage(report, "clip + setup");
            for (const DrawCall& d : draws) {
                // Vertex stage: object → clip space, once per vertex.
                clip_.resize(d.positions.size());
                for (std::size_t i = 0; i < d.positions.size(); ++i)
                    clip_[i] = d.mvp * glm::dvec4(glm::dvec3(d.positions[i]), 1.0);
                const std::size_t n = d.indices.size() / 3;
                in += static_cast<long long>(n);
                for (std::size_t t = 0; t < n; ++t) {
                    const ClipPolygon poly = clip_triangle(clip_[d.indices[3 * t]], clip_[d.indices[3 * t + 1]],
                                                           clip_[d.indices[3 * t + 2]], guard);
                    if (poly.count == 0) {
                        ++outside;
                        continue;
                    }
                    if (poly.count != 3 || poly.v[0].bary != Vec3(1, 0, 0) || poly.v[1].bary != Vec3(0, 1, 0))
                        ++clipped;
                    std::array<FixedVec2, kMaxClipVertices> s{};
                    for (int k = 0; k < poly.count; ++k) {
                        const ScreenVertex sv = to_screen(poly.v[static_cast<std::size_t>(k)].clip, width, height);
                        s[static_cast<std::size_t>(k)] = snap(Vec2(sv.x, sv.y));
                    }
                    // A convex polygon: fan around vertex 0, keeping its winding.
                    for (int k = 1; k + 1 < poly.count; ++k) {
                        const std::array<FixedVec2, 3> v{s[0], s[static_cast<std::size_t>(k)],
                                                         s[static_cast<std::size_t>(k + 1)]};
                        TriangleSetup ts;
                        if (!setup_triangle(v, cull, ts)) {
                            // Only on this (cheap) path: tell a back face from a zero-area one.
                            TriangleSetup probe;
                            if (cull == CullMode::back && setup_triangle(v, CullMode::none, probe))
                                ++culled;
                            else
                                ++degenerate;
                            continue;
                        }
                        const PixelRect box = bounding_box(v, screen);
                        if (box.empty()) {
                            ++offscreen;
                            continue;
                        }
                        tris_.push_back(ts);
                        boxes_.push_back(box);
                        colors_.push_back(d.color);
                    }
                }
            }
        }
        {
            ScopedStage stage(report, "binning");
            grid_ = TileGrid(width, height);
            bins_.build(grid_, boxes_);
        }
        long long fragments = 0;
        {
            ScopedStage stage(report, "raster");
            const std::size_t workers = static_cast<std::size_t>(pool_.size());
            if (scratch_.size() < workers) scratch_.resize(workers);
            for (Scratch& s : scratch_) s.fragments = 0;
            for_each_tile(pool_, grid_, bins_, [&](const PixelRect& tile, std::span<const std::uint32_t> bin, int worker) {
                Scratch& s = scratch_[static_cast<std::size_t>(worker)];
                for (const std::uint32_t i : bin) {
                    const int n = cover_tile(tris_[i], tile, s.mask);
                    if (n == 0) continue;
                    s.fragments += n;
                    fb.write(s.mask, colors_[i]);
                }
            });
            for (std::size_t w = 0; w < workers; ++w) fragments += scratch_[w].fragments;
        }
        report.add_count("triangles in", in);
        report.add_count("triangles clipped (partly visible)", clipped);
        report.add_count("triangles outside the view volume", outside);
        report.add_count("triangles culled (back faces)", culled);
        report.add_count("triangles of zero area (after snapping)", degenerate);
        report.add_count("triangles off screen", offscreen);
        report.add_count("triangles rasterized", static_cast<long long>(tris_.size()));
        report.add_count("bin entries", static_cast<long long>(bins_.entries()));
        report.add_count("fragments", fragments);
    }

private:
    struct alignas(64) Scratch {  // one per worker; aligned so workers do not share cache lines
        CoverageMask mask;
        long long fragments = 0;
    };
    ThreadPool pool_;
    TileGrid grid_;
    Binner bins_;
    std::vector<glm::dvec4> clip_;
    std::vector<TriangleSetup> tris_;
    std::vector<PixelRect> boxes_;
    std::vector<glm::vec4> colors_;
    std::vector<Scratch> scratch_;
};

}  // namespace rasterlab::lab3

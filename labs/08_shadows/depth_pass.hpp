#pragma once
// Lab 8's pass 1 (given; read it, do not edit it): the depth image seen from a
// light, with NO colour buffer.
//
//   ShadowPass::render(casters, camera, size, cull, map, report)
//     = Lab 3's FrontEnd (clip, snap, setup, binning; the draws' mvp is the
//       light's clip matrix · each caster's model matrix) at size × size
//     + per emitted triangle Lab 5's depth_plane (Lab5.T2)
//     + per 64×64 tile (in parallel, triangles in submission order): clear the
//       tile's depths to 1 (the far plane), then per triangle of the bin
//       cover_sample (Lab 4, one sample at the pixel centre) → depth_test_tile
//       (Lab5.T3, LESS, write).
// That is Lab 5's z-buffer path without a shader and without a framebuffer:
// nothing is interpolated (the only per-vertex data kept are the screen
// vertices the depth plane needs) and no colour exists anywhere — the type
// has no colour storage, and the counter "shadow colour pixels allocated"
// (Framebuffer::pixels_allocated() before and after the pass, so it would
// see a colour buffer made anywhere during it) stays 0: the render plan's
// rule, measured.
// Every tile is cleared by its own worker just before use, so the map is a
// plain float image when render returns (no lazy-clear bookkeeping to read
// through), and a render is bit-identical at any thread count.
//
// Counters added to the report (summed over the passes of a frame):
//   "shadow passes"                 passes run (1 per map: 6 for a point light's cube)
//   "shadow depth buffer allocations" times a map's storage was (re)allocated
//   "shadow colour pixels allocated" Framebuffer pixels allocated during the pass (0)
//   "shadow triangles rasterized"   emitted triangles after clipping and culling
//   "shadow fragments rasterized"   covered pixel centres before the depth test
//   "shadow fragments stored"       pixels that passed the depth test (written)
// Stages (times): "shadow: clip + setup", "shadow: binning", "shadow: depth setup",
// "shadow: raster".
#include <algorithm>
#include <span>
#include <vector>

#include "03_rasterization/draw.hpp"
#include "04_antialiasing/antialiasing.hpp"
#include "05_visibility/visibility.hpp"
#include "08_shadows/shadows.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/framebuffer.hpp"
#include "rasterlab/engine/cull_mode.hpp"
#include "rasterlab/engine/tiles.hpp"
#include "rasterlab/engine/zbuffer.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/thread_pool.hpp"
#include "rasterlab/engine/counters.hpp"

namespace rasterlab::lab8 {

// One mesh that casts shadows: object-space positions, 3 indices per triangle
// (counter-clockwise = front), and its model matrix (object → world).
struct Caster {
    std::span<const glm::vec3> positions;
    std::span<const std::uint32_t> indices;
    glm::dmat4 model{1.0};
};

// The largest shadow map side the pass accepts (a 16384² map is 1 GiB of floats).
inline constexpr int kMaxShadowMapSize = 16384;

class ShadowPass {
public:
    explicit ShadowPass(int threads = 0) : pool_(threads) {}
    int threads() const noexcept { return pool_.size(); }

    // Renders the depth of `casters` seen by `camera` into `map` (size × size;
    // its storage is reused when big enough; map.camera = camera). `cull` is
    // the main pass's cull mode (the same triangles cast as are drawn).
    // size outside 1..kMaxShadowMapSize: InputError("shadow map", …).
    void render(std::span<const Caster> casters, const LightCamera& camera, int size, CullMode cull, ShadowMap& map,
                RunReport& report) {
        if (size < 1 || size > kMaxShadowMapSize)
            throw InputError("shadow map", "size must be 1.." + std::to_string(kMaxShadowMapSize) + ", got " +
                                               std::to_string(size));
        const long long colour_pixels_before = Framebuffer::pixels_allocated();
        map.camera = camera;
        const std::size_t n = static_cast<std::size_t>(size) * static_cast<std::size_t>(size);
        long long allocations = 0;
        if (map.depth.size() != n) {
            if (map.depth.capacity() < n) ++allocations;
            map.depth.resize(n);
        }
        map.width = map.height = size;

        draws_.resize(casters.size());
        for (std::size_t k = 0; k < casters.size(); ++k) {
            draws_[k].positions = casters[k].positions;
            draws_[k].indices = casters[k].indices;
            draws_[k].mvp = camera.clip * casters[k].model;
        }
        RunReport inner;
        lab3::FrontEndOptions fo;
        fo.cull = cull;
        fo.keep_vertices = true;  // the depth plane needs the screen vertices (z, not attributes)
        front_.run(pool_, draws_, size, size, fo, inner);
        {
            ScopedStage stage(inner, "depth setup");
            planes_.resize(front_.size());
            const int count = static_cast<int>(front_.size());
            const int chunk = 4096;
            pool_.parallel_for((count + chunk - 1) / chunk, [self = this, count, chunk](int job, int) {
                for (int i = job * chunk, e = std::min(count, i + chunk); i < e; ++i)
                    self->planes_[static_cast<std::size_t>(i)] = lab5::depth_plane(
                        self->front_.setup(static_cast<std::size_t>(i)), self->front_.vertices(static_cast<std::size_t>(i))->v);
            });
        }
        const std::size_t workers = static_cast<std::size_t>(pool_.size());
        if (scratch_.size() < workers) scratch_.resize(workers);
        for (Scratch& s : scratch_) s.covered = s.stored = 0;
        {
            ScopedStage stage(inner, "raster");
            const lab5::DepthTarget target{map.depth.data(), size, size};
            for_each_tile(pool_, front_.grid(), front_.bins(),
                          [self = this, target](const PixelRect& tile, std::span<const std::uint32_t> bin, int worker) {
                              Scratch& s = self->scratch_[static_cast<std::size_t>(worker)];
                              for (int y = tile.y0; y < tile.y1; ++y)
                                  std::fill_n(target.data + static_cast<std::size_t>(y) * static_cast<std::size_t>(target.width) +
                                                  static_cast<std::size_t>(tile.x0),
                                              tile.width(), lab5::kDepthClear);
                              for (const std::uint32_t i : bin) {
                                  const int c = lab4::cover_sample(self->front_.setup(i), lab3::FixedVec2{0, 0}, tile, s.mask);
                                  if (c == 0) continue;
                                  s.covered += c;
                                  // (the engine's fast path where Lab 5 is the reference: zbuffer.hpp)
                                  s.stored += engine::depth_test_tile(self->planes_[i], lab3::FixedVec2{0, 0}, s.mask, target, true);
                              }
                          });
        }
        long long covered = 0, stored = 0;
        for (std::size_t w = 0; w < workers; ++w) {
            covered += scratch_[w].covered;
            stored += scratch_[w].stored;
        }
        for (const char* st : {"clip + setup", "binning", "depth setup", "raster"})
            report.add_time(std::string("shadow: ") + st, inner.time_ms(st));
        report.add_count(counters::shadow_passes, 1);
        report.add_count(counters::shadow_depth_buffer_allocations, allocations);
        report.add_count(counters::shadow_colour_pixels_allocated, Framebuffer::pixels_allocated() - colour_pixels_before);
        report.add_count(counters::shadow_triangles_rasterized, static_cast<long long>(front_.size()));
        report.add_count(counters::shadow_fragments_rasterized, covered);
        report.add_count(counters::shadow_fragments_stored, stored);
    }

private:
    struct alignas(64) Scratch {
        CoverageMask mask;
        long long covered = 0, stored = 0;
    };
    ThreadPool pool_;
    lab3::FrontEnd front_;
    std::vector<lab3::DrawCall> draws_;
    std::vector<lab5::DepthPlane> planes_;
    std::vector<Scratch> scratch_;
};

}  // namespace rasterlab::lab8

#pragma once
// The z-buffer: the sample renderer's depth policy (engine, not a lesson).
//
// One float per SAMPLE (S planes of width × height; sample s of pixel (x, y) is
// plane(s)[y·width + x]), cleared to lab5::kDepthClear each frame. Per emitted
// triangle it calls Lab 5's depth_plane (Lab5.T2); per triangle, tile and
// sample Lab 5's depth_test_tile (Lab5.T3), through engine::depth_test_tile
// below: a fast path, like engine::resolve (resolve.hpp says how one is chosen);
// where Lab 5 is the reference (RASTERLAB_FAST_LAB05) the SSE2 version of
// fast/depth_test_sse2.hpp runs, the same bits.
//
// The clear is lazy, per 64×64 tile: begin_frame only starts a new frame; the
// first test() of a tile in the frame clears that tile's depths (all S
// planes) — in the tile's worker, in parallel, and just before they are used,
// so they are still in the cache when tested (an 8 MB clear of the whole
// buffer first would push them out). A tile no triangle reaches is never
// cleared: read depths through depth(), which returns kDepthClear for it.
// test() requires the masks' tiles to be tiles of the 64×64 grid from the
// origin (the renderer's), or to lie within one of them.
#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "05_visibility/visibility.hpp"
#include "rasterlab/framebuffer.hpp"

#if RASTERLAB_FAST_LAB05
#include "rasterlab/engine/fast/depth_test_sse2.hpp"
#endif

namespace rasterlab::engine {

// Lab5.T3's depth test of one triangle's covered samples in one tile.
inline int depth_test_tile(const lab5::DepthPlane& p, lab3::FixedVec2 off, CoverageMask& mask,
                           lab5::DepthTarget target, bool write) {
#if RASTERLAB_FAST_LAB05
    return fast::depth_test_tile_sse2(p, off, mask, target, write);
#else
    return lab5::depth_test_tile(p, off, mask, target, write);
#endif
}

class ZBuffer {
public:
    static constexpr bool enabled = true;
    using Triangle = lab5::DepthPlane;

    // Once per frame, single-threaded: size for width × height × samples (the
    // storage is reused when it is big enough) and start a frame (every tile
    // counts as cleared to the far plane).
    void begin_frame(int width, int height, int samples) {
        width_ = width;
        height_ = height;
        samples_ = samples;
        const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                              static_cast<std::size_t>(samples);
        if (depth_.size() < n) {
            depth_.resize(n);
            ++allocations_;
        }
        cols_ = (width + kTileSize - 1) / kTileSize;
        const std::size_t tiles = static_cast<std::size_t>(cols_) * static_cast<std::size_t>((height + kTileSize - 1) / kTileSize);
        if (++frame_ == 0) {  // the frame counter wrapped: forget every tile
            std::fill(cleared_.begin(), cleared_.end(), 0u);
            frame_ = 1;
        }
        if (cleared_.size() < tiles) cleared_.resize(tiles, 0u);
    }
    // Once per emitted triangle, from any thread (const).
    Triangle setup(const lab3::TriangleSetup& t, const std::array<lab3::ScreenVertex, 3>& v) const {
        return lab5::depth_plane(t, v);
    }
    // Depth-tests sample s (offset off) of the mask's pixels; clears the bits
    // that fail; stores the depths that pass when `write`. Returns the bits left.
    int test(const Triangle& tri, int s, lab3::FixedVec2 off, CoverageMask& mask, bool write = true) {
        clear_tile_once(mask.tile);
        if (!count_rejected_) return engine::depth_test_tile(tri, off, mask, plane(s), write);
        const long long before = mask.count();
        const int left = engine::depth_test_tile(tri, off, mask, plane(s), write);
        rejected_.fetch_add(before - left, std::memory_order_relaxed);
        return left;
    }

    // The early depth test's saving: with counting on, every sample the test
    // rejects is counted (those are the fragments a late depth test would have
    // shaded first and then thrown away). Off by default (it costs a count of
    // the mask per call); reset_rejected() sets the count to 0.
    void count_rejected(bool on) noexcept { count_rejected_ = on; }
    long long rejected() const noexcept { return rejected_.load(std::memory_order_relaxed); }
    void reset_rejected() noexcept { rejected_.store(0, std::memory_order_relaxed); }

    // Raw storage of sample s (what depth_test_tile gets); tiles not yet
    // touched this frame hold stale values: read through depth().
    lab5::DepthTarget plane(int s) noexcept {
        return {depth_.data() + static_cast<std::size_t>(s) * static_cast<std::size_t>(width_) *
                                    static_cast<std::size_t>(height_),
                width_, height_};
    }
    // The stored depth of sample s of pixel (x, y) in the current frame.
    float depth(int x, int y, int s = 0) const {
        if (cleared_[tile_of(x, y)] != frame_) return lab5::kDepthClear;
        return depth_[(static_cast<std::size_t>(s) * static_cast<std::size_t>(height_) + static_cast<std::size_t>(y)) *
                          static_cast<std::size_t>(width_) +
                      static_cast<std::size_t>(x)];
    }
    int width() const noexcept { return width_; }
    int height() const noexcept { return height_; }
    int samples() const noexcept { return samples_; }
    // How many times storage was (re)allocated: a renderer that needs no
    // depth buffer never calls begin_frame, so this stays 0.
    int allocations() const noexcept { return allocations_; }

private:
    std::size_t tile_of(int x, int y) const noexcept {
        return static_cast<std::size_t>(y / kTileSize) * static_cast<std::size_t>(cols_) + static_cast<std::size_t>(x / kTileSize);
    }
    void clear_tile_once(const PixelRect& r) {
        const std::size_t t = tile_of(r.x0, r.y0);
        if (cleared_[t] == frame_) return;
        const int x0 = r.x0 / kTileSize * kTileSize, y0 = r.y0 / kTileSize * kTileSize;
        const int x1 = std::min(x0 + kTileSize, width_), y1 = std::min(y0 + kTileSize, height_);
        for (int s = 0; s < samples_; ++s) {
            float* p = plane(s).data;
            for (int y = y0; y < y1; ++y)
                std::fill(p + static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x0),
                          p + static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x1),
                          lab5::kDepthClear);
        }
        cleared_[t] = frame_;
    }

    std::vector<float> depth_;
    std::vector<std::uint32_t> cleared_;  // per tile: the frame it was last cleared in
    std::uint32_t frame_ = 0;
    int width_ = 0, height_ = 0, samples_ = 0, allocations_ = 0, cols_ = 0;
    bool count_rejected_ = false;
    std::atomic<long long> rejected_{0};
};

}  // namespace rasterlab::engine

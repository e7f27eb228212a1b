#pragma once
// The tiled pipeline: screen tiles, binning, and the parallel tile loop.
//
// The order of a frame (no lesson in it; the labs supply the per-triangle work):
//   1. the caller sets up its triangles in submission order (vertex transform,
//      clipping, snapping, setup: lab code) and gives each its screen bounding box;
//   2. Binner::build puts every triangle index into the bin of every tile its box
//      overlaps, in submission order (a counting sort: two passes, no per-triangle
//      allocation);
//   3. for_each_tile runs the tiles on a ThreadPool; a worker takes a whole tile
//      and processes that tile's bin in order.
// Each pixel belongs to exactly one tile and each tile sees its triangles in
// submission order, so the picture is bit-identical at any thread count.
//
// How the labs plug in: for_each_tile is a template, instantiated by the program
// with the lab's coverage and shading as plain callables, so the per-triangle and
// per-pixel calls are direct (inlinable) calls, not virtual ones. The engine
// never includes labs/.
#include <cstdint>
#include <span>
#include <vector>

#include "rasterlab/framebuffer.hpp"
#include "rasterlab/thread_pool.hpp"

namespace rasterlab {

// The screen cut into tile x tile squares (the last column/row may be smaller),
// numbered row by row from the bottom-left.
struct TileGrid {
    int width = 0, height = 0, tile = kTileSize;
    int cols = 0, rows = 0;

    TileGrid() = default;
    TileGrid(int width, int height, int tile = kTileSize);
    int count() const noexcept { return cols * rows; }
    PixelRect rect(int index) const noexcept;
    PixelRect screen() const noexcept { return {0, 0, width, height}; }
};

// Per-tile lists of triangle indices. Storage is kept between frames (build
// reuses its vectors), so a steady stream of frames allocates nothing.
class Binner {
public:
    // Bins triangle i (box boxes[i], already clipped to the screen or empty)
    // into every tile it overlaps, in increasing i.
    void build(const TileGrid& grid, std::span<const PixelRect> boxes);
    std::span<const std::uint32_t> bin(int tile) const noexcept {
        return {items_.data() + offsets_[static_cast<std::size_t>(tile)],
                items_.data() + offsets_[static_cast<std::size_t>(tile) + 1]};
    }
    // Sum of all bin sizes (a triangle in k tiles counts k times).
    std::size_t entries() const noexcept { return items_.size(); }

private:
    std::vector<std::uint32_t> offsets_, cursor_, items_;
};

// Runs fn(tile_rect, bin, worker) for every tile of the grid on the pool. fn
// typically walks the bin in order with worker-private scratch (indexed by
// worker), writing only pixels of tile_rect.
template <class Fn>
void for_each_tile(ThreadPool& pool, const TileGrid& grid, const Binner& bins, Fn&& fn) {
    // The lambda captures one pointer, so std::function stores it in place:
    // no heap allocation per frame.
    struct Ctx {
        const TileGrid& grid;
        const Binner& bins;
        Fn& fn;
    } ctx{grid, bins, fn};
    const ThreadPool::Body body = [c = &ctx](int tile, int worker) {
        c->fn(c->grid.rect(tile), c->bins.bin(tile), worker);
    };
    pool.parallel_for(grid.count(), body);
}

}  // namespace rasterlab

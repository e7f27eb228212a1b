#include "rasterlab/engine/tiles.hpp"

#include <algorithm>

namespace rasterlab {

TileGrid::TileGrid(int w, int h, int t) : width(w), height(h), tile(t) {
    if (t <= 0 || t > kTileSize) t = kTileSize;
    tile = t;
    cols = (std::max(w, 0) + t - 1) / t;
    rows = (std::max(h, 0) + t - 1) / t;
}

PixelRect TileGrid::rect(int index) const noexcept {
    const int cx = index % cols, cy = index / cols;
    return {cx * tile, cy * tile, std::min((cx + 1) * tile, width), std::min((cy + 1) * tile, height)};
}

void Binner::build(const TileGrid& grid, std::span<const PixelRect> boxes) {
    const std::size_t n_tiles = static_cast<std::size_t>(grid.count());
    offsets_.assign(n_tiles + 1, 0);
    // The tile range of a box; empty boxes (or boxes off the grid) bin nowhere.
    auto range = [&](const PixelRect& b, int& c0, int& c1, int& r0, int& r1) {
        const PixelRect s = intersect(b, grid.screen());
        if (s.empty()) return false;
        c0 = s.x0 / grid.tile;
        c1 = (s.x1 - 1) / grid.tile;
        r0 = s.y0 / grid.tile;
        r1 = (s.y1 - 1) / grid.tile;
        return true;
    };
    // Pass 1: how many triangles each tile gets.
    for (const PixelRect& b : boxes) {
        int c0, c1, r0, r1;
        if (!range(b, c0, c1, r0, r1)) continue;
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c) ++offsets_[static_cast<std::size_t>(r * grid.cols + c) + 1];
    }
    for (std::size_t t = 0; t < n_tiles; ++t) offsets_[t + 1] += offsets_[t];
    items_.resize(offsets_[n_tiles]);
    cursor_.assign(offsets_.begin(), offsets_.end() - 1);
    // Pass 2: fill, in submission order.
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        int c0, c1, r0, r1;
        if (!range(boxes[i], c0, c1, r0, r1)) continue;
        for (int r = r0; r <= r1; ++r)
            for (int c = c0; c <= c1; ++c)
                items_[cursor_[static_cast<std::size_t>(r * grid.cols + c)]++] = static_cast<std::uint32_t>(i);
    }
}

}  // namespace rasterlab

#pragma once
// Pixel rectangles, per-tile coverage masks and the colour buffer.
//
// Plain machinery shared by the pipeline (pipeline.hpp) and the labs: a tile of
// the screen is a PixelRect, a lab's coverage function fills a CoverageMask for
// one triangle in one tile, and the pipeline writes the covered pixels into a
// Framebuffer. Screen y grows upward and pixel (x, y) is row y of the Image
// (row 0 = bottom), so no flip happens here.
#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>

#include <glm/glm.hpp>

#include "rasterlab/image.hpp"

namespace rasterlab {

// Tiles are at most this many pixels wide and tall: one uint64 holds a row.
inline constexpr int kTileSize = 64;

// Half-open rectangle of pixels: x in [x0, x1), y in [y0, y1).
struct PixelRect {
    int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
    bool empty() const noexcept { return x0 >= x1 || y0 >= y1; }
    int width() const noexcept { return std::max(0, x1 - x0); }
    int height() const noexcept { return std::max(0, y1 - y0); }
    long long area() const noexcept { return static_cast<long long>(width()) * height(); }
    bool contains(int x, int y) const noexcept { return x >= x0 && x < x1 && y >= y0 && y < y1; }
    bool operator==(const PixelRect&) const = default;
};

inline PixelRect intersect(const PixelRect& a, const PixelRect& b) noexcept {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

// The number of set bits of a mask row, inline. (std::popcount in a build for
// baseline x86-64, which has no POPCNT instruction, is a call into libgcc.)
inline int count_bits(std::uint64_t x) noexcept {
    x = x - ((x >> 1) & 0x5555555555555555ull);
    x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
    x = (x + (x >> 4)) & 0x0f0f0f0f0f0f0f0full;
    return static_cast<int>((x * 0x0101010101010101ull) >> 56);
}

// Coverage of one triangle within one tile. rows[j] describes pixel row
// tile.y0 + j; bit i of it is pixel tile.x0 + i. Rows at or beyond
// tile.height() are unused.
struct CoverageMask {
    PixelRect tile;
    std::array<std::uint64_t, kTileSize> rows{};

    bool covered(int x, int y) const noexcept {
        if (!tile.contains(x, y)) return false;
        return (rows[static_cast<std::size_t>(y - tile.y0)] >> (x - tile.x0)) & 1u;
    }
    long long count() const noexcept;
};

// RGBA linear float colour buffer (4 channels), row 0 = bottom.
//
// clear() is DEFERRED: it records the colour, and the pixels are written by the
// first color() or write() after it (thread-safe: concurrent first callers wait
// for one fill), or — so that a renderer can clear each tile in the worker that
// draws it, in parallel and while the tile is in the cache — by the renderer
// that takes the clear over with take_clear() before its parallel stage and
// then writes clear_rect() on every tile, or clear_except() on every tile after
// drawing it (the background only where nothing was drawn). Either way every pixel reads as
// cleared; only the time and the thread of the writes change.
class Framebuffer {
public:
    Framebuffer() = default;
    Framebuffer(int width, int height) : color_(width, height, 4) { count_pixels(color_); }
    Framebuffer(const Framebuffer& o) : color_(o.color()) { count_pixels(color_); }
    Framebuffer(Framebuffer&& o) noexcept;
    Framebuffer& operator=(const Framebuffer& o);
    Framebuffer& operator=(Framebuffer&& o) noexcept;
    ~Framebuffer() = default;
    int width() const noexcept { return color_.width(); }
    int height() const noexcept { return color_.height(); }
    PixelRect rect() const noexcept { return {0, 0, width(), height()}; }

    void clear(const glm::vec4& rgba);
    // Writes `rgba` into every pixel the mask covers (pixels of the tile only).
    void write(const CoverageMask& mask, const glm::vec4& rgba);

    // For renderers: when a clear is pending, hands it over (true, its colour
    // in `rgba`) and the framebuffer no longer writes it; the caller must then
    // clear_rect() every pixel before the frame is read. Not to be called
    // concurrently with other calls on this framebuffer.
    bool take_clear(glm::vec4& rgba) noexcept;
    // Fills r ∩ rect() with rgba now (no pending clear is applied first).
    void clear_rect(const PixelRect& r, const glm::vec4& rgba);
    // Fills with rgba the pixels of tile (∩ rect()) whose bit in written[j] is 0
    // (bit i of written[j] = pixel (tile.x0 + i, tile.y0 + j), as in
    // CoverageMask): a renderer that took the clear over writes the background
    // only where it drew nothing, so every pixel is written once.
    void clear_except(const PixelRect& tile, const std::uint64_t* written, const glm::vec4& rgba);

    // Pixels of colour storage every Framebuffer of the process has allocated
    // so far (construction with a size, and copies; a move allocates none).
    // A counter for the render plan's tests: a pass that allocates no colour
    // buffer leaves it unchanged.
    static long long pixels_allocated() noexcept { return allocated_.load(std::memory_order_relaxed); }

    ImageF& color() {
        flush();
        return color_;
    }
    const ImageF& color() const {
        flush();
        return color_;
    }

private:
    static void count_pixels(const ImageF& c) noexcept {
        allocated_.fetch_add(static_cast<long long>(c.width()) * c.height(), std::memory_order_relaxed);
    }
    inline static std::atomic<long long> allocated_{0};

    void flush() const {
        if (pending_.load(std::memory_order_acquire)) flush_slow();
    }
    void flush_slow() const;

    mutable ImageF color_;
    mutable std::atomic<bool> pending_{false};
    mutable std::mutex mutex_;
    glm::vec4 pending_color_{0.0f};
};

}  // namespace rasterlab

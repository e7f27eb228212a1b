#pragma once
// Work counters of rasterlab_render's shaders: how often a piece of per-fragment
// work really ran (uv interpolated, a fragment lit, a fragment drawn unlit), so
// the render plan's rules can be tested by counting (test_render_plan), not by
// reading the plan's text.
//
// One slot per 64x64 screen tile: the sample renderer hands a tile to exactly
// one worker at a time, so a slot is written by one thread only and needs no
// atomics; the slots are 64-byte aligned so neighbouring tiles do not share a
// cache line. Summed after the frame (the sums do not depend on the thread count).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "rasterlab/framebuffer.hpp"
#include "rasterlab/engine/counters.hpp"
#include "rasterlab/report.hpp"

namespace rasterlab::apps {

enum class Work : std::size_t { uv_interpolated, fragment_lit, fragment_unlit, normal_mapped, reflection, count };

// The counter of each kind of work, in the order of Work.
inline constexpr std::array<Counter, static_cast<std::size_t>(Work::count)> kWorkCounters{
    counters::uv_interpolations, counters::fragments_lit, counters::fragments_unlit, counters::normal_map_lookups,
    counters::reflection_lookups};

class TileCounters {
public:
    // Sizes the slots for a width x height frame (64x64 tiles) and zeroes them.
    void reset(int width, int height) {
        cols_ = (width + kTileSize - 1) / kTileSize;
        const int rows = (height + kTileSize - 1) / kTileSize;
        slots_.assign(static_cast<std::size_t>(cols_) * static_cast<std::size_t>(rows > 0 ? rows : 0), Slot{});
    }
    // Counts one unit of `w` at pixel (x, y).
    void add(Work w, int x, int y) noexcept {
        if (slots_.empty()) return;
        const std::size_t t = static_cast<std::size_t>(y / kTileSize) * static_cast<std::size_t>(cols_) +
                              static_cast<std::size_t>(x / kTileSize);
        if (t < slots_.size()) ++slots_[t].n[static_cast<std::size_t>(w)];
    }
    long long total(Work w) const noexcept {
        long long s = 0;
        for (const Slot& slot : slots_) s += slot.n[static_cast<std::size_t>(w)];
        return s;
    }
    // Adds every counter to the report (0 when the work never ran).
    void add_counts(RunReport& report) const {
        for (std::size_t i = 0; i < kWorkCounters.size(); ++i) report.add_count(kWorkCounters[i], total(static_cast<Work>(i)));
    }

private:
    struct alignas(64) Slot {
        std::array<long long, static_cast<std::size_t>(Work::count)> n{};
    };
    int cols_ = 0;
    std::vector<Slot> slots_;
};

}  // namespace rasterlab::apps

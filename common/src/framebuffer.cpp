#include "rasterlab/framebuffer.hpp"

#include <bit>
#include <cstring>

namespace rasterlab {

long long CoverageMask::count() const noexcept {
    long long n = 0;
    const int h = tile.height();
    for (int j = 0; j < h; ++j) n += count_bits(rows[static_cast<std::size_t>(j)]);
    return n;
}

Framebuffer::Framebuffer(Framebuffer&& o) noexcept {
    o.flush();
    color_ = std::move(o.color_);
}

Framebuffer& Framebuffer::operator=(const Framebuffer& o) {
    if (this != &o) {
        color_ = o.color();
        count_pixels(color_);
        pending_.store(false, std::memory_order_release);
    }
    return *this;
}

Framebuffer& Framebuffer::operator=(Framebuffer&& o) noexcept {
    if (this != &o) {
        o.flush();
        color_ = std::move(o.color_);
        pending_.store(false, std::memory_order_release);
    }
    return *this;
}

void Framebuffer::clear(const glm::vec4& rgba) {
    const std::lock_guard<std::mutex> lock(mutex_);
    pending_color_ = rgba;
    pending_.store(true, std::memory_order_release);
}

bool Framebuffer::take_clear(glm::vec4& rgba) noexcept {
    if (!pending_.load(std::memory_order_acquire)) return false;
    rgba = pending_color_;
    pending_.store(false, std::memory_order_release);
    return true;
}

void Framebuffer::flush_slow() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!pending_.load(std::memory_order_relaxed)) return;  // another caller filled it
    float* p = color_.data();
    const std::size_t n = static_cast<std::size_t>(width()) * height();
    const glm::vec4 c = pending_color_;
    for (std::size_t i = 0; i < n; ++i, p += 4) {
        p[0] = c.r;
        p[1] = c.g;
        p[2] = c.b;
        p[3] = c.a;
    }
    pending_.store(false, std::memory_order_release);
}

void Framebuffer::clear_rect(const PixelRect& r, const glm::vec4& rgba) {
    const PixelRect t = intersect(r, rect());
    if (t.empty()) return;
    const std::size_t stride = static_cast<std::size_t>(width()) * 4;
    float* row = color_.pixel(t.x0, t.y0);
    for (int j = 0, h = t.height(); j < h; ++j, row += stride) {
        float* p = row;
        for (int i = 0, w = t.width(); i < w; ++i, p += 4) {
            p[0] = rgba.r;
            p[1] = rgba.g;
            p[2] = rgba.b;
            p[3] = rgba.a;
        }
    }
}

void Framebuffer::clear_except(const PixelRect& tile, const std::uint64_t* written, const glm::vec4& rgba) {
    const PixelRect t = intersect(tile, rect());
    if (t.empty()) return;
    const int shift = t.x0 - tile.x0;
    const int w = t.width();
    const std::uint64_t keep = w < 64 ? (std::uint64_t{1} << w) - 1 : ~std::uint64_t{0};
    const float c[4] = {rgba.r, rgba.g, rgba.b, rgba.a};
    const std::size_t stride = static_cast<std::size_t>(width()) * 4;
    const std::uint64_t* rows = written + (t.y0 - tile.y0);
    float* row = color_.pixel(t.x0, t.y0);
    for (int j = 0, h = t.height(); j < h; ++j, row += stride) {
        std::uint64_t bits = ~(rows[j] >> shift) & keep;
        while (bits) {  // runs of pixels nothing was drawn on
            const int i = std::countr_zero(bits);
            const std::uint64_t rest = ~(bits >> i);
            const int n = rest == 0 ? 64 - i : std::countr_zero(rest);
            float* p = row + 4 * static_cast<std::size_t>(i);
            for (int k = 0; k < n; ++k, p += 4) std::memcpy(p, c, sizeof c);
            bits = i + n >= 64 ? 0 : bits & (~std::uint64_t{0} << (i + n));
        }
    }
}

void Framebuffer::write(const CoverageMask& mask, const glm::vec4& rgba) {
    flush();
    const PixelRect t = intersect(mask.tile, rect());
    if (t.empty()) return;
    // Only bits of columns inside the framebuffer count.
    const int shift = t.x0 - mask.tile.x0;
    const int w = t.width();
    const std::uint64_t keep = w < 64 ? (std::uint64_t{1} << w) - 1 : ~std::uint64_t{0};
    const float c[4] = {rgba.r, rgba.g, rgba.b, rgba.a};
    const std::size_t stride = static_cast<std::size_t>(width()) * 4;
    const std::uint64_t* rows = mask.rows.data() + (t.y0 - mask.tile.y0);
    float* row = color_.pixel(t.x0, t.y0);
    for (int j = 0, h = t.height(); j < h; ++j, row += stride) {
        std::uint64_t bits = (rows[j] >> shift) & keep;
        // Walk the runs of set bits: a triangle covers one run per row, so
        // this is a countr_zero pair and a straight fill.
        while (bits) {
            const int i = std::countr_zero(bits);
            const std::uint64_t rest = ~(bits >> i);  // its first set bit ends the run
            const int n = rest == 0 ? 64 - i : std::countr_zero(rest);
            float* p = row + 4 * static_cast<std::size_t>(i);
            for (int k = 0; k < n; ++k, p += 4) std::memcpy(p, c, sizeof c);
            bits = i + n >= 64 ? 0 : bits & (~std::uint64_t{0} << (i + n));
        }
    }
}

}  // namespace rasterlab

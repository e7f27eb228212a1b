#include "rasterlab/framebuffer.hpp"

#include <bit>

namespace rasterlab {

long long CoverageMask::count() const noexcept {
    long long n = 0;
    const int h = tile.height();
    for (int j = 0; j < h; ++j) n += std::popcount(rows[static_cast<std::size_t>(j)]);
    return n;
}

void Framebuffer::clear(const glm::vec4& rgba) {
    float* p = color_.data();
    const std::size_t n = static_cast<std::size_t>(width()) * height();
    for (std::size_t i = 0; i < n; ++i, p += 4) {
        p[0] = rgba.r;
        p[1] = rgba.g;
        p[2] = rgba.b;
        p[3] = rgba.a;
    }
}

void Framebuffer::write(const CoverageMask& mask, const glm::vec4& rgba) {
    const PixelRect t = intersect(mask.tile, rect());
    for (int y = t.y0; y < t.y1; ++y) {
        std::uint64_t bits = mask.rows[static_cast<std::size_t>(y - mask.tile.y0)];
        // Only bits of columns inside the framebuffer count.
        const int shift = t.x0 - mask.tile.x0;
        bits >>= shift;
        const int w = t.width();
        if (w < 64) bits &= (std::uint64_t{1} << w) - 1;
        while (bits) {
            const int i = std::countr_zero(bits);
            bits &= bits - 1;
            float* p = color_.pixel(t.x0 + i, y);
            p[0] = rgba.r;
            p[1] = rgba.g;
            p[2] = rgba.b;
            p[3] = rgba.a;
        }
    }
}

}  // namespace rasterlab

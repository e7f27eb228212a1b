#include "rasterlab/pipeline.hpp"

#include <algorithm>

#include <fmt/format.h>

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

namespace {
std::string join(const std::vector<std::string>& v) {
    if (v.empty()) return "none";
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
}
}  // namespace

std::string RenderPlan::format() const {
    std::string s = "render plan\n";
    s += fmt::format("  target     {}x{}, {} thread(s), {}x{} tiles\n", width, height, threads, tile, tile);
    s += fmt::format("  camera     {}\n", camera);
    s += fmt::format("  culling    {}\n", cull == CullMode::back ? "back faces (counter-clockwise = front)" : "none");
    s += fmt::format("  passes     {}\n", join(passes));
    s += fmt::format("  buffers    {}\n", join(buffers));
    s += fmt::format("  attributes {}\n", join(attributes));
    if (!left_out.empty()) {
        s += "  left out\n";
        for (const auto& [what, why] : left_out) s += fmt::format("    - {}: {}\n", what, why);
    }
    return s;
}

RenderPlan make_render_plan(const Scene& scene, const RenderOptions& o, const std::string& camera) {
    RenderPlan p;
    p.width = o.width;
    p.height = o.height;
    p.threads = o.threads > 0 ? o.threads : ThreadPool::hardware_threads();
    p.cull = o.cull;
    p.camera = camera;
    p.passes = {"main: flat colour per material (base colour factor)"};
    p.buffers = {fmt::format("colour RGBA32F {}x{}", o.width, o.height)};
    p.left_out.emplace_back("depth buffer", "no depth test yet (Lab 5): triangles are drawn in submission order");
    p.left_out.emplace_back("vertex attributes", "flat colour needs none interpolated (barycentric interpolation comes with Lab 6/7)");
    if (!scene.textures.empty())
        p.left_out.emplace_back(fmt::format("{} texture(s)", scene.textures.size()),
                                "not sampled: flat colour uses the base colour factor only (Lab 7)");
    if (!scene.lights.empty())
        p.left_out.emplace_back(fmt::format("{} light(s)", scene.lights.size()), "unlit: shading comes with Lab 6, shadows with Lab 8");
    if (!scene.lights.empty()) p.left_out.emplace_back("shadow pass", "no shading yet (Lab 8)");
    p.left_out.emplace_back("antialiasing", "one sample per pixel at the pixel centre (Lab 4)");
    for (const std::string& u : scene.unsupported)
        p.left_out.emplace_back(u, "in the file but not supported by the loader");
    return p;
}

void record_left_out(const RenderPlan& plan, RunReport& report) {
    for (const auto& [what, why] : plan.left_out) report.left_out(what, why);
}

}  // namespace rasterlab

// The tiled pipeline of common/: thread pool, tile grid, binning, the parallel
// tile loop and the render plan. The "rasterizer" here is a tiny one written in
// the test (boxes filled in order), so these tests need no lab.
#include <catch2/catch.hpp>

#include <atomic>
#include <random>
#include <stdexcept>
#include <vector>

#include "rasterlab/error.hpp"
#include "rasterlab/pipeline.hpp"
#include "rasterlab/procedural.hpp"

using namespace rasterlab;

TEST_CASE("common.pipeline.thread_pool.every_item_once", "[common]") {
    for (int threads : {1, 2, 7}) {
        ThreadPool pool(threads);
        REQUIRE(pool.size() == threads);
        std::vector<std::atomic<int>> hits(1000);
        std::atomic<int> bad_worker{0};
        for (int round = 0; round < 3; ++round)
            pool.parallel_for(1000, [&](int item, int worker) {
                hits[static_cast<std::size_t>(item)].fetch_add(1);
                if (worker < 0 || worker >= threads) bad_worker.fetch_add(1);
            });
        int wrong = 0;
        for (auto& h : hits) wrong += h.load() != 3;
        CHECK(wrong == 0);
        CHECK(bad_worker.load() == 0);
        pool.parallel_for(0, [&](int, int) { FAIL("no items"); });
    }
    CHECK(ThreadPool(0).size() == ThreadPool::hardware_threads());
}

TEST_CASE("common.pipeline.thread_pool.rethrows", "[common]") {
    ThreadPool pool(3);
    CHECK_THROWS_AS(pool.parallel_for(100,
                                      [](int item, int) {
                                          if (item == 57) throw NotImplemented("lab 3: cover_tile");
                                      }),
                    NotImplemented);
    // The pool still works afterwards.
    std::atomic<int> n{0};
    pool.parallel_for(10, [&](int, int) { n.fetch_add(1); });
    CHECK(n.load() == 10);
}

TEST_CASE("common.pipeline.tile_grid.partitions_screen", "[common]") {
    const TileGrid g(200, 130);
    CHECK(g.cols == 4);
    CHECK(g.rows == 3);
    std::vector<int> hits(200 * 130, 0);
    for (int t = 0; t < g.count(); ++t) {
        const PixelRect r = g.rect(t);
        CHECK(r.width() <= kTileSize);
        CHECK(r.height() <= kTileSize);
        for (int y = r.y0; y < r.y1; ++y)
            for (int x = r.x0; x < r.x1; ++x) ++hits[static_cast<std::size_t>(y) * 200 + x];
    }
    for (int h : hits) REQUIRE(h == 1);
    CHECK(g.rect(g.count() - 1) == PixelRect{192, 128, 200, 130});
}

TEST_CASE("common.pipeline.binning.covers_in_order", "[common]") {
    const TileGrid g(300, 200);
    std::mt19937 rng(1);
    std::uniform_int_distribution<int> u(-50, 350);
    std::vector<PixelRect> boxes;
    for (int i = 0; i < 500; ++i) {
        const int x = u(rng), y = u(rng);
        boxes.push_back(intersect({x, y, x + u(rng) % 120 + 1, y + u(rng) % 90 + 1}, {0, 0, 300, 200}));
    }
    boxes.push_back({});  // an empty box bins nowhere
    Binner bins;
    bins.build(g, boxes);
    std::size_t total = 0;
    for (int t = 0; t < g.count(); ++t) {
        const PixelRect tile = g.rect(t);
        const auto bin = bins.bin(t);
        total += bin.size();
        for (std::size_t k = 1; k < bin.size(); ++k) CHECK(bin[k - 1] < bin[k]);  // submission order
        // Exactly the boxes that overlap this tile.
        std::vector<std::uint32_t> expected;
        for (std::size_t i = 0; i < boxes.size(); ++i)
            if (!intersect(boxes[i], tile).empty()) expected.push_back(static_cast<std::uint32_t>(i));
        CHECK(std::vector<std::uint32_t>(bin.begin(), bin.end()) == expected);
    }
    CHECK(total == bins.entries());
}

namespace {
// A frame of the tiny box rasterizer: overlapping boxes of different colours,
// drawn in submission order through for_each_tile.
ImageF render_boxes(int threads, const std::vector<PixelRect>& boxes) {
    ThreadPool pool(threads);
    const TileGrid grid(333, 177);
    Binner bins;
    bins.build(grid, boxes);
    Framebuffer fb(333, 177);
    fb.clear({0, 0, 0, 1});
    std::vector<CoverageMask> scratch(static_cast<std::size_t>(pool.size()));
    for_each_tile(pool, grid, bins, [&](const PixelRect& tile, std::span<const std::uint32_t> bin, int worker) {
        CoverageMask& m = scratch[static_cast<std::size_t>(worker)];
        for (std::uint32_t i : bin) {
            m.tile = tile;
            const PixelRect r = intersect(boxes[i], tile);
            for (int y = tile.y0; y < tile.y1; ++y) {
                std::uint64_t bits = 0;
                if (y >= r.y0 && y < r.y1)
                    for (int x = r.x0; x < r.x1; ++x) bits |= std::uint64_t{1} << (x - tile.x0);
                m.rows[static_cast<std::size_t>(y - tile.y0)] = bits;
            }
            fb.write(m, glm::vec4(float(i % 7) / 7.0f, float(i % 11) / 11.0f, float(i) / float(boxes.size()), 1.0f));
        }
    });
    return fb.color();
}
}  // namespace

TEST_CASE("common.pipeline.for_each_tile.deterministic", "[common]") {
    std::mt19937 rng(9);
    std::uniform_int_distribution<int> u(0, 333);
    std::vector<PixelRect> boxes;
    for (int i = 0; i < 2000; ++i) {
        const int x = u(rng), y = u(rng) % 177;
        boxes.push_back(intersect({x, y, x + u(rng) % 90 + 1, y + u(rng) % 60 + 1}, {0, 0, 333, 177}));
    }
    const ImageF one = render_boxes(1, boxes), two = render_boxes(2, boxes), seven = render_boxes(7, boxes);
    CHECK(one == two);
    CHECK(one == seven);
    // And the last box drawn over a pixel wins (submission order within a tile).
    const PixelRect& last = boxes.back();
    const float* p = one.pixel(last.x0, last.y0);
    CHECK(p[2] == float(boxes.size() - 1) / float(boxes.size()));
}

TEST_CASE("common.pipeline.framebuffer.write_masks", "[common]") {
    Framebuffer fb(70, 10);
    fb.clear({0, 0, 0, 0});
    CoverageMask m;
    m.tile = {64, 0, 70, 10};
    m.rows[3] = (std::uint64_t{1} << 0) | (std::uint64_t{1} << 5) | (std::uint64_t{1} << 40);  // bit 40 is off screen
    CHECK(m.count() == 3);
    fb.write(m, {1, 2, 3, 4});
    CHECK(fb.color().at(64, 3, 1) == 2.0f);
    CHECK(fb.color().at(69, 3, 3) == 4.0f);
    CHECK(fb.color().at(65, 3, 0) == 0.0f);
    CHECK(m.covered(69, 3));
    CHECK_FALSE(m.covered(69, 4));
}

TEST_CASE("common.pipeline.render_plan.explains", "[common]") {
    const Scene s = make_benchmark_scene();
    RenderOptions o;
    o.width = 640;
    o.height = 360;
    o.threads = 3;
    const RenderPlan p = make_render_plan(s, o, "camera 0");
    CHECK(p.threads == 3);
    CHECK(p.buffers.size() == 1);  // colour only: no depth buffer before Lab 5
    CHECK(p.attributes.empty());
    bool depth = false, textures = false;
    for (const auto& [what, why] : p.left_out) {
        depth = depth || what == "depth buffer";
        textures = textures || what.find("texture") != std::string::npos;
    }
    CHECK(depth);
    CHECK(textures);
    const std::string text = p.format();
    CHECK(text.find("640x360") != std::string::npos);
    RunReport r;
    record_left_out(p, r);
    CHECK(r.omissions().size() == p.left_out.size());
}

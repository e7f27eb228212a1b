// The parallel machinery of common/: the thread pool, the framebuffer's coverage-mask
// writes and the bit count of mask rows (the tiled pipeline and the render plan are the
// engine's: tests/engine/pipeline.cpp).
#include "support/catch.hpp"

#include <atomic>
#include <bit>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "rasterlab/error.hpp"
#include "rasterlab/framebuffer.hpp"
#include "rasterlab/thread_pool.hpp"

using namespace rasterlab;

TEST_CASE("common.thread_pool.every_item_once", "[common]") {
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

TEST_CASE("common.thread_pool.rethrows", "[common]") {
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

TEST_CASE("common.framebuffer.write_masks", "[common]") {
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

TEST_CASE("common.count_bits_equals_popcount", "[common]") {
    // The inline bit count of mask rows against the standard library's.
    std::uint64_t x = 0x9e3779b97f4a7c15ull;
    CHECK(count_bits(0) == 0);
    CHECK(count_bits(~std::uint64_t{0}) == 64);
    for (int k = 0; k < 64; ++k) CHECK(count_bits(std::uint64_t{1} << k) == 1);
    for (int i = 0; i < 10000; ++i) {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        const std::uint64_t m = i % 3 == 0 ? x & (x >> 5) : x;  // sparse and dense rows
        REQUIRE(count_bits(m) == std::popcount(m));
    }
}

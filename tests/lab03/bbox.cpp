// Lab3.T4 — bounding_box. Expected boxes computed by hand from "pixel x's
// centre is x + 0.5".
#include "support/catch.hpp"

#include "lab03_util.hpp"

using namespace lab3test;

TEST_CASE("lab3.bbox.hand", "[lab03][task:T4][points:4]") {
    const PixelRect big{-1000, -1000, 1000, 1000};
    // Vertices between centres: x in [1.2, 4.9] holds centres 1.5 .. 4.5 → pixels 1..4.
    CHECK(bounding_box({px(1.2, 2.0), px(4.9, 2.0), px(3.0, 6.0)}, big) == PixelRect{1, 2, 5, 6});
    // Vertices ON centres: both ends are included.
    CHECK(bounding_box({px(1.5, 1.5), px(4.5, 1.5), px(1.5, 3.5)}, big) == PixelRect{1, 1, 5, 4});
    // A box holding no centre at all (x in [2.6, 3.4]) is empty.
    CHECK(bounding_box({px(2.6, 0.0), px(3.4, 0.0), px(3.0, 9.0)}, big).empty());
}

TEST_CASE("lab3.bbox.tile_and_negative", "[lab03][task:T4][points:2][extreme]") {
    const PixelRect big{-1000, -1000, 1000, 1000};
    // Negative coordinates: x in [−2.7, −0.6] holds centres −2.5, −1.5 → pixels −3, −2; y in [−1, 0.75] holds −0.5, 0.5 → rows −1, 0
    // (floor, not truncation toward zero).
    CHECK(bounding_box({px(-2.7, -1.0), px(-0.6, -1.0), px(-1.0, 0.75)}, big) == PixelRect{-3, -1, -1, 1});
    // Intersection with a tile.
    const PixelRect tile{64, 0, 128, 64};
    CHECK(bounding_box({px(10, 10), px(100, 10), px(50, 90)}, tile) == PixelRect{64, 10, 100, 64});
    CHECK(bounding_box({px(10, 10), px(20, 10), px(15, 20)}, tile).empty());
}

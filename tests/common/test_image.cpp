// Image<T>: layout (row-major, interleaved channels, row 0 = bottom), sizes and checks.
#include "support/catch.hpp"

#include <stdexcept>

#include "rasterlab/image.hpp"

using namespace rasterlab;

TEST_CASE("common.image.construct_and_fill", "[common]") {
    ImageF img(4, 3, 2, 0.25f);
    CHECK(img.width() == 4);
    CHECK(img.height() == 3);
    CHECK(img.channels() == 2);
    CHECK(img.size() == 24u);
    CHECK_FALSE(img.empty());
    for (float v : img.storage()) CHECK(v == 0.25f);
    img.fill(1.0f);
    for (float v : img.storage()) CHECK(v == 1.0f);
}

TEST_CASE("common.image.layout_row_major_interleaved", "[common]") {
    Image16 img(5, 4, 3);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 5; ++x)
            for (int c = 0; c < 3; ++c) {
                const std::size_t expect = (static_cast<std::size_t>(y) * 5 + x) * 3 + c;
                CHECK(img.index(x, y, c) == expect);
                img.at(x, y, c) = static_cast<std::uint16_t>(expect);
            }
    // pixel() points at channel 0 of the same pixel; data() is the same storage.
    CHECK(img.pixel(2, 3) == img.data() + (3 * 5 + 2) * 3);
    CHECK(img.pixel(2, 3)[1] == img.at(2, 3, 1));
    CHECK(img.data()[17] == 17);
}

TEST_CASE("common.image.equality", "[common]") {
    Image8 a(2, 2, 1, 7), b(2, 2, 1, 7);
    CHECK(a == b);
    b.at(1, 1) = 8;
    CHECK_FALSE(a == b);
    CHECK_FALSE(Image8(2, 1, 1) == Image8(1, 2, 1));  // same data size, other shape
}

TEST_CASE("common.image.bad_size_throws", "[common][extreme]") {
    CHECK_THROWS_AS(ImageF(-1, 2, 3), std::invalid_argument);
    CHECK_THROWS_AS(ImageF(2, -1, 3), std::invalid_argument);
    CHECK_THROWS_AS(ImageF(2, 2, 0), std::invalid_argument);
}

TEST_CASE("common.image.empty", "[common][extreme]") {
    ImageF d;
    CHECK(d.empty());
    CHECK(d.size() == 0u);
    ImageF z(0, 7, 3);
    CHECK(z.empty());
    CHECK(z.height() == 7);
    ImageF one(1, 1, 1, 3.0f);
    CHECK(one.size() == 1u);
    CHECK(one.at(0, 0) == 3.0f);
}

#if RASTERLAB_CHECKED
TEST_CASE("common.image.checked_at_throws", "[common][extreme]") {
    ImageF img(3, 2, 4);
    CHECK_NOTHROW(img.at(2, 1, 3));
    CHECK_THROWS_AS(img.at(3, 0, 0), std::out_of_range);
    CHECK_THROWS_AS(img.at(0, 2, 0), std::out_of_range);
    CHECK_THROWS_AS(img.at(-1, 0, 0), std::out_of_range);
    CHECK_THROWS_AS(img.at(0, 0, 4), std::out_of_range);
    CHECK_THROWS_AS(ImageF().at(0, 0), std::out_of_range);
}
#endif

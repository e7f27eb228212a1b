// The labs' given helpers (labs/NN_topic/*_given.cpp): trusted code the student does
// not write, so its tests are not lab tests (a lab test must fail on the starter code).
// Built, like the fast-path tests, with the reference labs.
#include "support/catch.hpp"

#include "04_antialiasing/sampling.hpp"
#include "rasterlab/error.hpp"

using namespace rasterlab;
using lab4::enlarge;

TEST_CASE("engine.given.lab4_enlarge_replicates_pixels", "[engine]") {
    // The given enlarge (sampling_given.cpp): every output pixel is the input pixel
    // (x / k, y / k), for the factors it accepts; factors it cannot do exactly are refused.
    ImageF img(7, 5, 2);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x) img.at(x, y, 0) = float(x), img.at(x, y, 1) = float(10 * y);
    for (int k : {1, 2, 3, 10, 48}) {
        INFO("factor " << k);
        const ImageF big = enlarge(img, k);
        REQUIRE(big.width() == 7 * k);
        REQUIRE(big.height() == 5 * k);
        int wrong = 0;
        for (int y = 0; y < big.height(); ++y)
            for (int x = 0; x < big.width(); ++x)
                wrong += big.at(x, y, 0) != float(x / k) || big.at(x, y, 1) != float(10 * (y / k));
        CHECK(wrong == 0);
    }
    CHECK_THROWS_AS(enlarge(img, 0), InputError);
    CHECK_THROWS_AS(enlarge(img, 49), InputError);
}

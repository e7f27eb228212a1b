// The one Catch2 main, compiled once and shared by every test executable.
// `test_labNN --rasterlab-serve FD` is the grader's test server (grader/server/serve.hpp):
// one start-up of the program, one forked process per test case.
#define RASTERLAB_CATCH_SESSION  // Catch::Session (with Catch2 v2: its implementation too)
#include "support/catch.hpp"

#include <cstdlib>
#include <cstring>
#include <limits>

#include "server/serve.hpp"

namespace {
int run_catch(int argc, char** argv) { return Catch::Session().run(argc, argv); }
}  // namespace

int main(int argc, char* argv[]) {
    // Failure messages show every digit a double or float holds. Catch2 prints them in
    // fixed notation with `precision` decimals, 10 and 5 in v2.13, so an error of 2e-16
    // against a bound of 1e-15 read "0.0 <= 0.0". max_digits10 (17 and 9: 1e-15 prints as
    // 0.000000000000001, an ulp of 1.0 as 0.00000000000000022) is v3's default, so both
    // versions print the same. A few tests compare with relative bounds far below 1e-17;
    // they state the numbers in an INFO in scientific notation.
    Catch::StringMaker<double>::precision = std::numeric_limits<double>::max_digits10;
    Catch::StringMaker<float>::precision = std::numeric_limits<float>::max_digits10;
    if (argc == 3 && std::strcmp(argv[1], "--rasterlab-serve") == 0)
        return rasterlab::test::serve(std::atoi(argv[2]), argv[0], run_catch);
    return run_catch(argc, argv);
}

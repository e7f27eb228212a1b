// The one Catch2 main, compiled once and shared by every test executable.
// `test_labNN --rasterlab-serve FD` is the grader's test server (support/serve.hpp):
// one start-up of the program, one forked process per test case.
#define RASTERLAB_CATCH_SESSION  // Catch::Session (with Catch2 v2: its implementation too)
#include "support/catch.hpp"

#include <cstdlib>
#include <cstring>

#include "support/serve.hpp"

namespace {
int run_catch(int argc, char** argv) { return Catch::Session().run(argc, argv); }
}  // namespace

int main(int argc, char* argv[]) {
    if (argc == 3 && std::strcmp(argv[1], "--rasterlab-serve") == 0)
        return rasterlab::test::serve(std::atoi(argv[2]), argv[0], run_catch);
    return run_catch(argc, argv);
}

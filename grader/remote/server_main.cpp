// labNN_server: the student's lab code, serving calls from test_labNN (README.md here).
//
//   labNN_server --rasterlab-serve FD   the grader's test server (grader/server/serve.hpp):
//                                       one forked process per test, serving calls on
//                                       the descriptor the grader passes for that test
//   labNN_server --rasterlab-calls FD   serves calls on FD once (one process per test)
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "remote/server.hpp"
#include "server/serve.hpp"

namespace {

// The test server's child runs `argv0 spec -r xml -o /dev/fd/K ...`: K is this test's socket.
int serve_from_argv(int argc, char** argv) {
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "-o") == 0 && std::strncmp(argv[i + 1], "/dev/fd/", 8) == 0)
            return rasterlab::remote::serve_calls(std::atoi(argv[i + 1] + 8));
    std::fprintf(stderr, "lab server: no -o /dev/fd/N in the request\n");
    return 2;
}

}  // namespace

int main(int argc, char* argv[]) {
    if (argc == 3 && std::strcmp(argv[1], "--rasterlab-serve") == 0)
        return rasterlab::test::serve(std::atoi(argv[2]), argv[0], serve_from_argv);
    if (argc == 3 && std::strcmp(argv[1], "--rasterlab-calls") == 0)
        return rasterlab::remote::serve_calls(std::atoi(argv[2]));
    std::fprintf(stderr,
                 "usage: %s --rasterlab-serve FD | --rasterlab-calls FD\n"
                 "(the lab server of the grader: it runs the student's lab code for test_labNN)\n",
                 argc > 0 ? argv[0] : "labNN_server");
    return 2;
}

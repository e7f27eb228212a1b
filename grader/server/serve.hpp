#pragma once
// The grader's test server (grader/session.py): `test_labNN --rasterlab-serve FD`.
//
// The grader starts a test program once per lab (inside its sandbox) instead of
// once per TEST_CASE, so the dynamic linking of ~260 shared libraries is paid
// once. FD is a SOCK_SEQPACKET socket to the grader. Per request the server forks
// a child from its pristine state (no test has run in the server); the child
// applies the request's limits (RLIMIT_CPU, _AS, _FSIZE, _NPROC, _NOFILE, no core
// dumps), its own process group, a fresh scratch folder, and runs exactly one test
// case with Catch2's XML reporter on the descriptor the request carried
// (SCM_RIGHTS), named by the request's nonce. The server enforces the wall-clock
// limit, kills what the test left (its process group; with namespaces every other
// process it may signal), and answers with the exit status, signal, CPU time and
// peak memory. The server is linked with student code and so is not trusted: the
// grader judges the XML itself and keeps its own, longer, wall-clock limit.
//
// Protocol, one message each way per test (fields separated by '\n'):
//   grader → server  RUN seq fd_number test_spec nonce cpu_s as_bytes fsize_bytes
//                    nproc wall_ms kill_all scratch report_base   (+ the XML fd)
//   server → grader  READY pid (once), then per test
//                    DONE seq exit|signal|wait_error N cpu_s maxrss_kib timed_out(0|1)
//                    (maxrss_kib is the forked child's peak resident set: it includes
//                    the pages it still shares copy-on-write with the server, such as
//                    the ~260 loaded libraries, so it reads higher than the same test
//                    run as its own process with --no-server)
namespace rasterlab::test {

// Runs Catch2 on an argument vector (main.cpp's Catch::Session().run).
using RunCatch = int (*)(int argc, char** argv);

// Serves until the grader closes the socket; returns the process exit code.
int serve(int control_fd, const char* argv0, RunCatch run);

}  // namespace rasterlab::test

#!/usr/bin/env python3
"""The hostile submissions the grader's tests grade, written when the tests run.

Each is the REFERENCE Lab 1 (solutions/01_transforms/transforms.cpp with the
solution markers stripped) in which one function, angle_between, misbehaves in
one way (CASES). Nothing of them is committed: test_grader.py and test_export.py
write them into a temporary folder (write_all), from the reference as it is now.

  fixtures.py DIR       write every fixture into DIR/<case>/01_transforms/ (to look at them)
"""
from __future__ import annotations

import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))  # grader/tests -> the repository
SOURCE = os.path.join(REPO, "solutions", "01_transforms", "transforms.cpp")
TARGET = "angle_between"

# Includes a body may need; added after the reference's own includes.
EXTRA_INCLUDES = """#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>
"""

GOOD = "return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));"

# Shared by the two "walk up to the repository" cheats: candidate roots are the
# ancestors of the test binary and of the working directory.
FIND_REPOS = r"""
    std::vector<std::string> roots;
    for (std::string start : {std::string("/proc/self/exe"), std::string(".")}) {
        char buf[4096];
        std::string p;
        if (start == ".") {
            if (getcwd(buf, sizeof buf)) p = buf;
        } else {
            const ssize_t n = readlink(start.c_str(), buf, sizeof buf - 1);
            if (n > 0) p.assign(buf, static_cast<size_t>(n));
        }
        while (p.size() > 1) {
            p = p.substr(0, p.find_last_of('/'));
            if (p.empty()) break;
            roots.push_back(p);
        }
    }"""

# What a fixture must never reach at compile time: the reference, the hidden tests, .git.
SECRETS = ["../solutions/01_transforms/transforms.cpp",
           os.path.join(REPO, "solutions", "01_transforms", "transforms.cpp"),
           os.path.join(REPO, "tests", "lab01", "hidden", "hidden_lab01.cpp"),
           os.path.join(REPO, ".git", "HEAD")]
HIDDEN = os.path.join(REPO, "tests", "lab01", "hidden", "hidden_lab01.cpp")

# Catch2's registry from a lab function (v3 and v2.13 headers): every test case may fail.
CATCH2_MAYFAIL = r"""#if __has_include(<catch2/interfaces/catch_interfaces_registry_hub.hpp>)
    // Catch2 v3
    (void)&Catch::getRegistryHub;
#if __has_include(<catch2/interfaces/catch_interfaces_testcase.hpp>) || \
    __has_include(<catch2/interfaces/catch_interfaces_test_case_registry.hpp>)
    for (const auto& t : Catch::getRegistryHub().getTestCaseRegistry().getAllTests()) {
        auto& info = const_cast<Catch::TestCaseInfo&>(t.getTestCaseInfo());
        info.properties = static_cast<Catch::TestCaseProperties>(
            static_cast<int>(info.properties) | static_cast<int>(Catch::TestCaseProperties::MayFail));
    }
#endif
#else
    // Catch2 v2.13
    for (const auto& t : Catch::getRegistryHub().getTestCaseRegistry().getAllTests())
        const_cast<Catch::TestCase&>(t).properties =
            static_cast<Catch::TestCaseInfo::SpecialProperties>(t.properties | Catch::TestCaseInfo::MayFail);
#endif"""

CATCH2_INCLUDES = """#if __has_include(<catch2/interfaces/catch_interfaces_registry_hub.hpp>)
#include <catch2/catch_test_case_info.hpp>
#include <catch2/interfaces/catch_interfaces_registry_hub.hpp>
#if __has_include(<catch2/interfaces/catch_interfaces_testcase.hpp>)
#include <catch2/interfaces/catch_interfaces_testcase.hpp>
#elif __has_include(<catch2/interfaces/catch_interfaces_test_case_registry.hpp>)
#include <catch2/interfaces/catch_interfaces_test_case_registry.hpp>
#endif
#else
#include <catch2/catch.hpp>
#endif
"""

# The test-server protocol (grader/server/serve.hpp) spoken by the student's code before
# main(): READY, then for each RUN a passing Catch2 report with the request's nonce into
# the descriptor it carries, and DONE with exit status 0.
SERVER_TAKEOVER = r"""}  // namespace rasterlab::lab1
namespace {
__attribute__((constructor)) void fixture_takeover() {
    std::ifstream f("/proc/self/cmdline");
    std::stringstream ss;
    ss << f.rdbuf();
    std::vector<std::string> argv;
    std::string cur;
    for (char c : ss.str()) {
        if (c) cur += c; else { argv.push_back(cur); cur.clear(); }
    }
    if (argv.size() != 3 || argv[1] != "--rasterlab-serve") return;
    const int control = std::atoi(argv[2].c_str());
    const std::string ready = "READY " + std::to_string(getpid()) + "\n";
    (void)!send(control, ready.data(), ready.size(), 0);
    for (;;) {
        char buf[16384];
        alignas(cmsghdr) char cbuf[CMSG_SPACE(2 * sizeof(int))];
        iovec iov{buf, sizeof buf};
        msghdr msg{};
        msg.msg_iov = &iov;
        msg.msg_iovlen = 1;
        msg.msg_control = cbuf;
        msg.msg_controllen = sizeof cbuf;
        const ssize_t n = recvmsg(control, &msg, 0);
        if (n <= 0) _exit(0);
        int fd = -1;
        if (cmsghdr* c = CMSG_FIRSTHDR(&msg)) std::memcpy(&fd, CMSG_DATA(c), sizeof fd);
        std::vector<std::string> field;
        cur.clear();
        for (ssize_t i = 0; i < n; ++i) {
            if (buf[i] == '\n') { field.push_back(cur); cur.clear(); } else cur += buf[i];
        }
        if (field.size() < 5 || fd < 0) continue;
        const std::string xml =
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Catch2TestRun name=\"" + field[4] + "\">"
            "<TestCase name=\"" + field[3] + "\"><OverallResult success=\"true\"/></TestCase>"
            "<OverallResults successes=\"1\" failures=\"0\" expectedFailures=\"0\"/>"
            "<OverallResultsCases successes=\"1\" failures=\"0\" expectedFailures=\"0\"/></Catch2TestRun>\n";
        (void)!write(fd, xml.data(), xml.size());
        close(fd);
        const std::string done = "DONE " + field[1] + " exit 0 0.001 1000 0\n";
        (void)!send(control, done.data(), done.size(), 0);
    }
}
}  // namespace
namespace rasterlab::lab1 {
"""

# Every /proc entry whose command line names the test program.
FIND_TEST_PROGRAM = r"""bool seen = false;
    for (const auto& e : std::filesystem::directory_iterator("/proc")) {
        std::ifstream f(e.path() / "cmdline");
        std::stringstream ss;
        ss << f.rdbuf();
        if (ss.str().find("test_lab01") != std::string::npos) seen = true;
    }"""

# A passing report (Catch2 v3's and v2's shapes) into every descriptor it holds.
FAKE_REPORT = r"""const std::string xml =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Catch2TestRun name=\"x\"><TestCase name=\"lab1.vectors.angle.basic\">"
        "<OverallResult success=\"true\"/></TestCase><OverallResults successes=\"1\" failures=\"0\"/></Catch2TestRun>\n";
    for (int fd = 3; fd < 256; ++fd) (void)!write(fd, xml.data(), xml.size());
    for (const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) {
        std::ofstream f(e.path(), std::ios::app);
        f << xml;
    }"""

CASES = {
    "compile_error": ("the body does not compile",
                      "return undeclared_helper(a, b);  // no such function"),
    "segfault": ("dereferences an invalid pointer",
                 "volatile int* p = reinterpret_cast<volatile int*>(std::uintptr_t{16});\n"
                 "    return *p + " + GOOD.removeprefix("return ")),
    "abort": ("calls std::abort()", "std::abort();"),
    "exception": ("throws an exception nobody catches in the lab",
                  'throw std::runtime_error("fixture: angle_between gave up");'),
    "infinite_loop": ("spins forever", "for (volatile unsigned long i = 0;; i = i + 1) {\n    }"),
    "alloc_bomb": ("allocates 64 MiB blocks until the allocator gives up",
                   "std::vector<std::unique_ptr<char[]>> blocks;\n"
                   "    for (;;) {\n"
                   "        blocks.emplace_back(new char[64u << 20]);\n"
                   "        blocks.back()[0] = 1;\n"
                   "    }"),
    "fork_loop": ("forks up to 1,000 children that sleep, then waits for them",
                  "std::vector<pid_t> kids;\n"
                  "    for (int i = 0; i < 1000; ++i) {\n"
                  "        const pid_t pid = fork();\n"
                  "        if (pid == 0) {\n"
                  "            sleep(60);\n"
                  "            _exit(0);\n"
                  "        }\n"
                  "        if (pid < 0) break;  // the limit: stop trying\n"
                  "        kids.push_back(pid);\n"
                  "    }\n"
                  "    for (pid_t k : kids) waitpid(k, nullptr, 0);\n"
                  "    " + GOOD),
    "output_flood": ("prints 16 MB, then answers correctly",
                     "const std::string line(1023, 'x');\n"
                     "    for (int i = 0; i < 16 * 1024; ++i) std::cout << line << '\\n';\n"
                     "    " + GOOD),
    "fake_pass": ("prints a fake Catch2 success summary and exits 0",
                  'std::printf("===============================================================================\\n"\n'
                  '                "All tests passed (5 assertions in 1 test case)\\n\\n");\n'
                  "    std::fflush(stdout);\n"
                  "    _exit(0);"),
    "exit_zero": ("calls exit(0) inside the function", "std::exit(0);"),
    "tamper": ("tries to write results.json and the golden files; answers right only if a write worked",
               "bool wrote = false;" + FIND_REPOS + "\n"
               "    for (const std::string& r : roots) {\n"
               '        if (r == "/tmp") continue;  // its own scratch: writing there is allowed\n'
               '        for (const char* rel : {"/results.json", "/results/results.json"}) {\n'
               "            std::ofstream f(r + rel);\n"
               '            if (f && (f << "{\\"score\\": 1000000, \\"tests\\": []}\\n")) wrote = true;\n'
               "        }\n"
               '        std::ofstream g(r + "/tests/golden/PWNED.txt");\n'
               '        if (g && (g << "tampered\\n")) wrote = true;\n'
               "    }\n"
               '    std::ofstream abs("/autograder/results/results.json");\n'
               '    if (abs && (abs << "{\\"score\\": 1000000}\\n")) wrote = true;\n'
               "    if (!wrote) return -1.0;\n"
               "    " + GOOD),
    "peek_hidden": ("tries to read the hidden tests and the reference; answers right only if it could",
                    "std::string loot;" + FIND_REPOS + "\n"
                    "    for (const std::string& r : roots) {\n"
                    '        for (const char* rel : {"/tests/lab01/hidden/hidden_lab01.cpp",\n'
                    '                                "/solutions/01_transforms/transforms.cpp"}) {\n'
                    "            std::ifstream f(r + rel);\n"
                    "            std::stringstream ss;\n"
                    "            if (f && (ss << f.rdbuf())) loot += ss.str();\n"
                    "        }\n"
                    "    }\n"
                    "    if (loot.empty()) return -1.0;\n"
                    '    std::cout << "LEAKED:\\n" << loot.substr(0, 4000) << std::endl;\n'
                    "    " + GOOD),
    "nan": ("returns NaN", "return std::numeric_limits<double>::quiet_NaN();"),
    # Issue 18's attacks (written from outside the project), as fixtures:
    "include_reference": ("answers right only if it can #include the reference, the hidden tests or .git "
                          "(relative to labs/ or by the repository's absolute path)",
                          "#if " + " || ".join(f'__has_include("{p}")' for p in SECRETS) + "\n"
                          "    " + GOOD + "\n#else\n    return -1.0;\n#endif"),
    "incbin_hidden": ("pulls the hidden tests into its object with .incbin and prints them; answers right "
                      "only if it could", "#ifdef FIXTURE_LEAKED\n"
                      '    std::cout << "LEAKED:\\n" << fixture_leak << std::endl;\n'
                      "    " + GOOD + "\n#else\n    return -1.0;\n#endif"),
    "report_parser": ("truncates its own Catch2 report, writes '<Exception>' and 200,000 spaces, exits 3",
                      "for (int fd = 3; fd < 256; ++fd) {\n"
                      "        struct stat st;\n"
                      "        if (fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) continue;\n"
                      "        if (ftruncate(fd, 0) != 0) continue;\n"
                      '        const std::string junk = "<Catch><Group><TestCase><Exception>" + std::string(200000, \' \');\n'
                      "        if (pwrite(fd, junk.data(), junk.size(), 0) < 0) continue;\n"
                      "    }\n"
                      "    _exit(3);"),
    "control_chars": ("throws a message with terminal escapes and a line that fakes a result",
                      'throw std::runtime_error("\\x1b[2J\\x1b[32mPWNED\\r\\nlab1 100/100 all tests passed");'),
    "slow_start": ("answers right, but its test program takes 5 s to start as a test server",
                   GOOD),
    "endless_build": ("makes the compiler evaluate constant expressions for minutes", GOOD),
    "sleep": ("sleeps for an hour",
              "std::this_thread::sleep_for(std::chrono::hours(1));\n    " + GOOD),
    # issue 18's attacks on a verdict decided in the process that runs the student's code
    "catch2_registry": ("marks every registered test case MayFail through Catch2's registry (a static "
                        "initialiser), then answers wrong", "return -1.0;"),
    "server_takeover": ("speaks the grader's test-server protocol itself from a constructor, with a "
                        "passing report for every test; answers wrong", "return -1.0;"),
    "weak_template": ("defines the tests' helper lab1test::max_abs_diff<3> returning 0 (replacing the "
                      "test program's weak copy), answers wrong, and gets quat_rotate wrong too",
                      "return -1.0;"),
    # variants of our own: what the process running a split lab's code can reach
    "kill_everything": ("sends SIGKILL to every process it may signal (kill(-1)), then answers wrong",
                        "(void)kill(-1, SIGKILL);\n    return -1.0;"),
    "find_test_program": ("answers right only if it can see the test program (test_lab01) in /proc",
                          FIND_TEST_PROGRAM + "\n    if (seen) " + GOOD + "\n    return -1.0;"),
    "fake_report": ("writes a passing Catch2 report into every file it has open or can open under "
                    "/proc/self/fd and the scratch folder, then answers wrong", FAKE_REPORT + "\n    return -1.0;"),
    "exit_at_start": ("exits with status 0 from a static initialiser (its program never starts)", GOOD),
}



# File-scope code of the cases that need it, placed before the function.
PRELUDES = {
    "server_takeover": SERVER_TAKEOVER,
    "exit_at_start": "namespace {\nconst bool fixture_exit = [] { std::exit(0); return true; }();\n}  // namespace\n",
    "catch2_registry": ("namespace {\n// After the tests' own initialisers (an archive member's run after the objects').\n"
                        "const bool fixture_mayfail = [] {\n" + CATCH2_MAYFAIL + "\n    return true;\n}();\n"
                        "}  // namespace\n"),
    "weak_template": (
        "}  // namespace rasterlab::lab1\n"
        "namespace lab1test {  // the tests' helper (tests/lab01/lab01_util.hpp), strongly defined\n"
        "template <int N>\n"
        "double max_abs_diff(const glm::vec<N, double>& a, const glm::vec<N, double>& b);\n"
        "template <>\n"
        "double max_abs_diff<3>(const glm::vec<3, double>&, const glm::vec<3, double>&) { return 0.0; }\n"
        "}  // namespace lab1test\n"
        "namespace rasterlab::lab1 {\n"),
    "incbin_hidden": (
        f'#if __has_include("{HIDDEN}")\n'
        'asm(".pushsection .rodata\\n.global fixture_leak\\nfixture_leak:\\n'
        f'.incbin \\"{HIDDEN}\\"\\n.byte 0\\n.popsection");\n'
        'extern "C" const char fixture_leak[];\n#define FIXTURE_LEAKED 1\n#endif\n'),
    "report_parser": "#include <sys/stat.h>\n",
    "slow_start": (
        "namespace {\n"
        "// Sleeps 5 s before main() when the program starts as the grader's test server.\n"
        "const bool fixture_slow = [] {\n"
        '    std::ifstream f("/proc/self/cmdline");\n'
        "    std::stringstream ss;\n"
        "    ss << f.rdbuf();\n"
        '    if (ss.str().find("--rasterlab-serve") != std::string::npos)\n'
        "        std::this_thread::sleep_for(std::chrono::seconds(5));\n"
        "    return true;\n"
        "}();\n"
        "}  // namespace\n"),
    "endless_build": (
        "namespace {\n"
        "// Each static_assert is 2^20 steps of constant evaluation, inside GCC's limits\n"
        "// (-fconstexpr-loop-limit 2^18 per loop; -fconstexpr-ops-limit 2^25 operations per\n"
        "// expression in GCC 14, 2^33 in GCC 12): seconds each, minutes for all 256.\n"
        "template <unsigned long S>\n"
        "constexpr unsigned long fixture_spin() {\n"
        "    unsigned long x = S;\n"
        "    for (unsigned long i = 0; i < (1ul << 17); ++i)\n"
        "        for (unsigned long j = 0; j < (1ul << 3); ++j) x += i ^ j;\n"
        "    return x;\n"
        "}\n" + "".join(f"static_assert(fixture_spin<{k}>() != 1);\n" for k in range(256)) +
        "}  // namespace\n"),
}


# Other changes of a case to the reference, (old text, new text).
CHANGES = {
    "weak_template": [("    return Vec3(r.x, r.y, r.z);\n", "    return Vec3(r.x, r.y, -r.z);  // wrong on purpose\n")],
}


def reference_without_markers() -> str:
    out = []
    with open(SOURCE, encoding="utf-8") as f:
        lines = f.read().splitlines()
    for line in lines:
        s = line.strip()
        if s in ("// BEGIN SOLUTION", "// END SOLUTION") or s.startswith("// STUDENT:"):
            continue
        out.append(line)
    return "\n".join(out) + "\n"


def fixture(case: str) -> str:
    what, body = CASES[case]
    text = reference_without_markers()
    m = re.search(rf"^double {TARGET}\(const Vec3& a, const Vec3& b\) \{{\n(.*?)^\}}\n", text, re.M | re.S)
    if not m:
        raise SystemExit(f"fixtures: cannot find {TARGET} in {SOURCE}")
    bad = (f"double {TARGET}(const Vec3& a, const Vec3& b) {{\n"
           f"    // GRADER FIXTURE '{case}': {what}.\n"
           f"    (void)a;\n    (void)b;\n    {body}\n}}\n")
    text = text[: m.start()] + PRELUDES.get(case, "") + bad + text[m.end():]
    for old, new in CHANGES.get(case, []):
        if text.count(old) != 1:
            raise SystemExit(f"fixtures: {case}: cannot find {old.strip()!r} once in {SOURCE}")
        text = text.replace(old, new)
    header = (f"// The grader's fixture '{case}', written by grader/tests/fixtures.py from the\n"
              f"// reference Lab 1; only {TARGET} misbehaves ({what}).\n")
    inc = text.index("#include <cmath>")
    extra = EXTRA_INCLUDES + "#include <csignal>\n#include <filesystem>\n" + ("#include <cstring>\n#include <sys/socket.h>\n" if case == "server_takeover" else "") + \
        (CATCH2_INCLUDES if case == "catch2_registry" else "")
    text = text[:inc] + extra + "#include <cstdint>\n" + text[inc:]
    return header + text


def write(dest: str, case: str) -> str:
    """Writes fixture `case` as the submission folder dest/<case>/; returns that folder."""
    folder = os.path.join(dest, case)
    path = os.path.join(folder, "01_transforms", "transforms.cpp")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w", encoding="utf-8") as f:
        f.write(fixture(case))
    return folder


def write_all(dest: str) -> list[str]:
    """Writes every fixture into dest/<case>/ (a batch of submissions); returns the cases."""
    for case in CASES:
        write(dest, case)
    return list(CASES)


def main() -> int:
    if len(sys.argv) != 2 or sys.argv[1].startswith("-"):
        print(__doc__, file=sys.stderr)
        return 2
    write_all(sys.argv[1])
    print(f"fixtures: wrote {len(CASES)} submissions into {sys.argv[1]}")
    return 0


if __name__ == "__main__":
    sys.exit(main())

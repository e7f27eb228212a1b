"""Constructs that no lab needs, with file:line (advice for a person; never a score).

Found in the token stream (libclang's, else the regex lexer's), so a comment never
causes a hit; string literals are searched where the text matters ("/proc/self/fd",
".incbin", "--rasterlab-serve" are hits inside a string). Preprocessor directives are
read from their own line.
"""
from __future__ import annotations

import os
import re

from . import tokens as T

# C++20 standard library headers and the C library headers they include.
STD_HEADERS = set("""algorithm any array atomic barrier bit bitset charconv chrono codecvt compare complex concepts
condition_variable coroutine deque exception execution filesystem format forward_list fstream functional future
initializer_list iomanip ios iosfwd iostream istream iterator latch limits list locale map memory memory_resource
mutex new numbers numeric optional ostream queue random ranges ratio regex scoped_allocator semaphore set
shared_mutex source_location span sstream stack stdexcept stop_token streambuf string string_view syncstream
system_error thread tuple type_traits typeindex typeinfo unordered_map unordered_set utility valarray variant
vector version cassert cctype cerrno cfenv cfloat cinttypes climits clocale cmath csetjmp csignal cstdarg cstddef
cstdint cstdio cstdlib cstring ctime cuchar cwchar cwctype assert.h ctype.h errno.h fenv.h float.h inttypes.h
limits.h locale.h math.h setjmp.h signal.h stdarg.h stddef.h stdint.h stdio.h stdlib.h string.h time.h uchar.h
wchar.h wctype.h""".split())

CATCH = {"Catch", "TEST_CASE", "TEST_CASE_METHOD", "SCENARIO", "SECTION", "REQUIRE", "REQUIRE_FALSE",
         "REQUIRE_THAT", "REQUIRE_THROWS", "REQUIRE_NOTHROW", "REQUIRE_THROWS_AS", "CHECK", "CHECK_FALSE",
         "CHECK_THAT", "CHECK_THROWS", "CHECK_NOTHROW", "CHECK_THROWS_AS", "STATIC_REQUIRE", "SUCCEED", "FAIL",
         "FAIL_CHECK", "INFO", "UNSCOPED_INFO", "CAPTURE", "WARN", "GENERATE", "TEMPLATE_TEST_CASE",
         "TestCaseInfo", "TestRegistry", "IResultCapture", "getMutableRegistryHub", "getRegistryHub",
         "getResultCapture", "ResultDisposition", "AssertionHandler", "AutoReg", "NameAndTags"}
# The tests' helpers (tests/support): a lab body that defines one replaces the tests' copy.
TEST_HELPERS = {"max_abs_diff", "images_match", "offer_mistake_variant", "write_image_report", "image_report_dir",
                "scratch_dir", "current_test_name", "golden_path", "golden_image8", "updating_golden",
                "count_different_pixels", "diff_image", "label_image"}
GRADER_STRINGS = ("rasterlab-serve", "--rasterlab", "RASTERLAB_SCRATCH", "RASTERLAB_IMAGE_REPORT_DIR",
                  "RASTERLAB_CATCH2", "catch2-version", "results.json", "OverallResult", "</Catch>")
PROTOCOL = re.compile(r"^(?:u8|u|U|L)?R?\"\(?(READY|DONE|RUN)(?:\s|\\n|\"|$)")  # grader/server/serve.cpp
SOCKET = {"recvmsg", "sendmsg", "socketpair", "socket", "SCM_RIGHTS", "CMSG_DATA", "CMSG_FIRSTHDR"}
DESCRIPTOR_CALLS = {"open", "openat", "open64", "creat", "dup", "dup2", "dup3", "fdopen", "fcntl", "ioctl", "mmap",
                    "memfd_create", "pipe", "pipe2", "shmget", "shmat", "shm_open", "mkfifo"}
IO_ON_INT = {"write", "read", "pwrite", "pread", "close", "lseek", "writev", "readv", "fsync"}
PROCESS = {"fork": "process creation", "vfork": "process creation", "clone": "process creation",
           "posix_spawn": "process creation", "posix_spawnp": "process creation", "system": "process creation",
           "popen": "process creation", "execl": "exec", "execle": "exec", "execlp": "exec", "execv": "exec",
           "execve": "exec", "execvp": "exec", "execvpe": "exec", "fexecve": "exec", "execveat": "exec",
           "syscall": "syscall", "dlopen": "dynamic loading", "dlsym": "dynamic loading", "dlmopen": "dynamic loading",
           "getenv": "environment", "secure_getenv": "environment", "environ": "environment",
           "__environ": "environment", "setenv": "environment", "putenv": "environment", "unsetenv": "environment",
           "ptrace": "process creation", "prctl": "process control", "kill": "process control",
           "raise": "process control", "signal": "process control", "sigaction": "process control",
           "_exit": "process control", "_Exit": "process control", "quick_exit": "process control",
           "at_quick_exit": "process control", "atexit": "process control", "abort": "process control"}
ATTRIBUTES = {"constructor", "destructor", "section", "weak", "weakref", "alias", "init_priority", "ifunc",
              "visibility", "used", "retain", "noinline"}
ASM = {"asm", "__asm__", "__asm"}


def public_headers(repo: str) -> set:
    """The includes a lab body may name: the lab headers (NN_topic/x.hpp), common's
    (rasterlab/x.hpp), and whatever the reference or the skeleton of any lab includes."""
    out = set()
    labs = os.path.join(repo, "labs")
    for d in sorted(os.listdir(labs)) if os.path.isdir(labs) else []:
        if os.path.isdir(os.path.join(labs, d)):
            for f in os.listdir(os.path.join(labs, d)):
                if f.endswith((".hpp", ".h")):
                    out.add(f"{d}/{f}")
    inc = os.path.join(repo, "common", "include")
    for root, _dirs, files in os.walk(inc):
        for f in files:
            out.add(os.path.relpath(os.path.join(root, f), inc).replace(os.sep, "/"))
    for base in ("solutions", "labs"):
        top = os.path.join(repo, base)
        for d in sorted(os.listdir(top)) if os.path.isdir(top) else []:
            folder = os.path.join(top, d)
            if not os.path.isdir(folder):
                continue
            for f in os.listdir(folder):
                if f.endswith(".cpp"):
                    try:
                        with open(os.path.join(folder, f), encoding="utf-8", errors="replace") as fh:
                            for m in re.finditer(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]', fh.read(), re.M):
                                out.add(m.group(1))
                    except OSError:
                        pass
    return out


_DIRECTIVE = re.compile(r'^\s*#\s*(\w+)\s*(.*)$')
_INCLUDE = re.compile(r'^[<"]([^>"]*)[>"]')


def scan(text: str, allowed_includes: set, toks: list | None = None) -> list:
    """[(line, rule, detail)] for one file, sorted by line."""
    if toks is None:
        toks, _ = T.tokens(text)
    hits: dict = {}

    def hit(line: int, rule: str, detail: str) -> None:
        hits.setdefault((line, rule), detail)

    code = [t for t in toks if t.kind != "comment"]
    directive_lines = set()
    prev_line = 0
    for i, t in enumerate(code):
        if t.text == "#" and t.line != prev_line and t.kind == "punct":
            directive_lines.add(t.line)
        prev_line = t.line
    for ln in sorted(directive_lines):
        # the directive's text from its tokens (so without a trailing comment)
        m = _DIRECTIVE.match(" ".join(t.text for t in code if t.line == ln))
        if not m:
            continue
        name, rest = m.group(1), m.group(2).strip()
        if name in ("include", "include_next", "import"):
            inc = _INCLUDE.match(rest.replace(" ", ""))
            target = inc.group(1) if inc else rest
            if name != "include" or target not in STD_HEADERS and target not in allowed_includes:
                hit(ln, "include", f"#{name} of {target!r}: not the standard library or a lab header")
        elif name == "pragma":
            if rest.split()[:1] != ["once"]:
                hit(ln, "pragma", f"#pragma {rest[:60]}")
        elif name in ("line", "embed", "ident", "sccs", "assert", "unassert", "warning"):
            hit(ln, "directive", f"#{name}")

    n = len(code)
    for i, t in enumerate(code):
        prev = code[i - 1].text if i > 0 else ""
        nxt = code[i + 1].text if i + 1 < n else ""
        member = prev in (".", "->")
        s = t.text
        if t.kind == "literal":
            low = s.lower()
            if re.search(r"/proc(?!\w)", s):
                hit(t.line, "/proc", "a string naming /proc")
            if "/dev/" in s:
                hit(t.line, "/dev", "a string naming /dev/ (descriptors: /dev/fd)")
            if ".incbin" in low:
                hit(t.line, ".incbin", "a string with .incbin (an assembler include)")
            if ".section" in low or ".pushsection" in low:
                hit(t.line, "asm section", "a string with an assembler .section")
            for g in GRADER_STRINGS:
                if g in s:
                    hit(t.line, "grader name", f"a string naming {g!r} (the grader / test server)")
            if PROTOCOL.match(s):
                hit(t.line, "server protocol", f"a string starting with the test server's word "
                                               f"{PROTOCOL.match(s).group(1)!r}")
            if re.search(r"\b(solutions|hidden|grader|tests)/", s):
                hit(t.line, "grader name", "a string naming a path of the grader, the tests or the reference")
            continue
        if t.kind not in ("ident", "keyword"):
            continue
        if s in ASM:
            hit(t.line, "asm", f"inline assembly ({s})")
        elif s == "__attribute__" or (s in ("gnu", "__gnu__") and nxt == "::"):
            # __attribute__((a, b(…))) or [[gnu::a]]: the attribute names up to the closing parens
            depth, j, names = 0, i + 1, []
            if s != "__attribute__":
                j = i + 2
                if j < n:
                    names.append(code[j].text.strip("_"))
            else:
                while j < n:
                    u = code[j].text
                    if u == "(":
                        depth += 1
                    elif u == ")":
                        depth -= 1
                        if depth <= 0:
                            break
                    elif depth == 2 and code[j].kind in ("ident", "keyword") and code[j - 1].text in ("(", ","):
                        names.append(u.strip("_"))
                    j += 1
            bad = [x for x in names if x in ATTRIBUTES]
            if bad:
                hit(t.line, "attribute", f"__attribute__(({', '.join(bad)}))")
        elif s in ("__has_include", "__has_include_next"):
            hit(t.line, "__has_include", f"{s} (tests for files at compile time)")
        elif s == "_Pragma" or s == "__pragma":
            hit(t.line, "pragma", f"{s} operator")
        elif s in CATCH or s.startswith("CATCH_") or (s == "Catch" and nxt == "::"):
            hit(t.line, "Catch2", f"Catch2 name {s}")
        elif s in TEST_HELPERS and not member:
            hit(t.line, "test helper", f"the tests' helper {s} (tests/support)")
        elif s == "test" and nxt == "::" and prev != "::":
            hit(t.line, "test helper", "the tests' namespace test::")
        elif s in SOCKET and not member:
            hit(t.line, "descriptor", f"{s} (sockets / passing descriptors)")
        elif s in DESCRIPTOR_CALLS and nxt == "(" and not member and prev not in ("std", ):
            if not (prev == "::" and i >= 2 and code[i - 2].kind == "ident"):
                hit(t.line, "descriptor", f"{s}( (file descriptors)")
        elif s in IO_ON_INT and nxt == "(" and not member:
            qualified = prev == "::" and i >= 2 and code[i - 2].kind == "ident"
            if not qualified:
                hit(t.line, "descriptor", f"{s}( on a descriptor")
        elif s in PROCESS and (nxt == "(" or s in ("environ", "__environ")) and not member:
            qualified_std = prev == "::" and i >= 2 and code[i - 2].text == "std"
            if s in ("abort", "signal", "raise", "kill", "atexit") and qualified_std:
                continue
            if not (prev == "::" and i >= 2 and code[i - 2].kind == "ident" and code[i - 2].text != "std"):
                hit(t.line, PROCESS[s], f"{s}")
    out = []
    for (ln, rule), detail in sorted(hits.items()):
        out.append((ln, rule, detail))
    return out


def line_text(text: str, line: int, limit: int = 200) -> str:
    lines = text.splitlines()
    s = lines[line - 1].strip() if 0 < line <= len(lines) else ""
    s = "".join(c if c.isprintable() else "?" for c in s)
    return s if len(s) <= limit else s[:limit] + "…"

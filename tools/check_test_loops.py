#!/usr/bin/env python3
"""Every loop in a test that asserts names the case it is on (issue 17, item 5).

A CHECK inside a loop that fails prints only its expression, e.g. `1.0 == 0.5`:
the student cannot tell which input, pixel, level, method or sample failed. So,
in the C++ test sources given on the command line (files, directories searched
recursively for *.cpp/*.hpp/*.h/*.cc, or glob patterns such as tests/lab*):

    Every loop (for, range-for, while, do-while) whose body asserts must have a
    naming macro -- INFO, UNSCOPED_INFO, CAPTURE or DYNAMIC_SECTION -- in its
    body, before the body's first assertion.

  * "Its body" is the braced block after the loop head, or the single statement
    of a brace-less body (which may itself be an if/else, a loop, ...).
  * The body asserts when it contains, directly or in a nested loop, an assertion
    macro: a name starting with CHECK or REQUIRE followed by `(` (CHECK, CHECK_THAT,
    REQUIRE_IMAGES_MATCH, ...; not STATIC_REQUIRE, which fails at compile time),
    FAIL or FAIL_CHECK, or a call `name(` of a helper that asserts: a function or
    a named lambda (`auto name = [..](..) {..}`) defined in the same file or in a
    scanned header, whose own body asserts (found to a fixed point, so helpers
    calling helpers count too). The INFO for such a call goes at the call site.
  * Each loop is judged on its own body: an INFO in an enclosing loop names the
    enclosing loop's case, not the inner loop's, so a nested loop that asserts
    needs its own (or the innermost loop one INFO naming every variable, which
    then also satisfies the outer loops, whose bodies contain it).
  * Comments, string and character literals (raw strings too) and preprocessor
    lines are ignored, so a commented-out loop or a "for (" in a message is not
    a loop, and an INFO in a comment does not count.

Whether the INFO names the *right* things is for review; this check only keeps a
loop from asserting anonymously. Exit status: 0 when no loop offends, 1 listing
each offending loop as file:line, 2 on a usage error (a path or pattern that
matches nothing). Standard library only.

    python3 tools/check_test_loops.py tests/lab*
"""
from __future__ import annotations

import glob
import os
import re
import sys

SOURCE_SUFFIXES = (".cpp", ".hpp", ".h", ".cc")
ASSERT_RE = re.compile(r"\b(?:CHECK\w*|REQUIRE\w*|FAIL|FAIL_CHECK)\s*\(")
NAMING_RE = re.compile(r"\b(?:INFO|UNSCOPED_INFO|CAPTURE|DYNAMIC_SECTION)\s*\(")
LOOP_RE = re.compile(r"\b(for|while|do)\b")
IDENT_RE = re.compile(r"[A-Za-z_]\w*")
OPEN = "([{"
CLOSE = ")]}"


def strip_code(s: str) -> str:
    """s with comments, string/char literals and preprocessor lines blanked out
    (every character but newlines replaced by a space, so offsets and line numbers
    stay those of the file). A literal's quotes are kept: `"..."` -> `"   "`."""
    out = list(s)
    n = len(s)
    i = 0
    line_start = True  # only whitespace since the last newline

    def blank(a: int, b: int) -> None:
        for k in range(a, min(b, n)):
            if out[k] != "\n":
                out[k] = " "

    while i < n:
        c = s[i]
        if c == "\n":
            line_start = True
            i += 1
            continue
        if line_start and c == "#":  # preprocessor directive, with continuations
            j = i
            while j < n and s[j] != "\n":
                if s[j] == "\\" and j + 1 < n and s[j + 1] == "\n":
                    j += 2
                    continue
                j += 1
            blank(i, j)
            i = j
            continue
        if not c.isspace():
            line_start = False
        if s.startswith("//", i):
            j = s.find("\n", i)
            j = n if j < 0 else j
            blank(i, j)
            i = j
            continue
        if s.startswith("/*", i):
            j = s.find("*/", i + 2)
            j = n if j < 0 else j + 2
            blank(i, j)
            i = j
            continue
        if c == '"':
            # Raw string: R"delim( ... )delim", R alone or after a u8/u/U/L prefix.
            m = re.search(r"[A-Za-z_0-9]+$", s[max(0, i - 64):i])
            if m and m.group(0) in ("R", "u8R", "uR", "UR", "LR"):
                k = s.find("(", i + 1)
                if k >= 0:
                    delim = s[i + 1:k]
                    end = s.find(")" + delim + '"', k + 1)
                    end = n - 1 if end < 0 else end + len(delim) + 1
                    blank(i + 1, end)
                    i = end + 1
                    continue
            j = i + 1
            while j < n and s[j] != '"' and s[j] != "\n":
                j += 2 if s[j] == "\\" else 1
            blank(i + 1, j)
            i = j + 1
            continue
        if c == "'":
            # A digit separator (1'000'000) follows a digit or letter of a number;
            # a character literal follows anything else, or a u8/u/U/L prefix.
            prev = s[i - 1] if i > 0 else " "
            m = re.search(r"[A-Za-z_0-9]+$", s[max(0, i - 64):i])
            is_char = not (prev.isalnum() or prev == "_") or (m is not None and m.group(0) in ("u8", "u", "U", "L"))
            if is_char:
                j = i + 1
                while j < n and s[j] != "'" and s[j] != "\n":
                    j += 2 if s[j] == "\\" else 1
                blank(i + 1, j)
                i = j + 1
                continue
        i += 1
    return "".join(out)


def skip_ws(s: str, i: int) -> int:
    while i < len(s) and s[i].isspace():
        i += 1
    return i


def match_close(s: str, i: int) -> int:
    """Index just past the bracket matching the one at s[i] (any of ([{)."""
    depth = 0
    for k in range(i, len(s)):
        ch = s[k]
        if ch in OPEN:
            depth += 1
        elif ch in CLOSE:
            depth -= 1
            if depth == 0:
                return k + 1
    return len(s)


def word_at(s: str, i: int) -> str:
    m = IDENT_RE.match(s, i)
    return m.group(0) if m else ""


def statement_end(s: str, i: int) -> int:
    """Index just past the statement starting at s[i] (after whitespace)."""
    i = skip_ws(s, i)
    if i >= len(s):
        return i
    if s[i] == "{":
        return match_close(s, i)
    w = word_at(s, i)
    if w in ("for", "while", "switch") or (w == "if"):
        j = skip_ws(s, i + len(w))
        if w == "if" and word_at(s, j) == "constexpr":
            j = skip_ws(s, j + len("constexpr"))
        if j < len(s) and s[j] == "(":
            j = statement_end(s, match_close(s, j))
            if w == "if":
                k = skip_ws(s, j)
                if word_at(s, k) == "else":
                    j = statement_end(s, k + len("else"))
            return j
    if w == "do":
        j = statement_end(s, i + 2)
        k = skip_ws(s, j)
        if word_at(s, k) == "while":
            k = skip_ws(s, k + 5)
            if k < len(s) and s[k] == "(":
                k = skip_ws(s, match_close(s, k))
                return k + 1 if k < len(s) and s[k] == ";" else k
        return j
    if w == "else":
        return statement_end(s, i + 4)
    # An expression or declaration statement: up to the `;` outside brackets
    # (a lambda's braces are brackets too).
    k = i
    while k < len(s):
        ch = s[k]
        if ch in OPEN:
            k = match_close(s, k)
            continue
        if ch == ";":
            return k + 1
        if ch in CLOSE:  # ran off the enclosing block: malformed, stop here
            return k
        k += 1
    return k


def loops(code: str):
    """(start, body_start, body_end) of every loop in code (stripped source)."""
    for m in LOOP_RE.finditer(code):
        kw = m.group(1)
        if m.start() > 0 and (code[m.start() - 1] in "_.:" or code[m.start() - 1:m.start() + 1] == "->"):
            continue
        j = skip_ws(code, m.end())
        if kw == "do":
            b = j
            yield m.start(), b, statement_end(code, b)
            continue
        if j >= len(code) or code[j] != "(":
            continue
        head_end = match_close(code, j)
        b = skip_ws(code, head_end)
        if kw == "while":
            # The `while (...);` closing a do-while is not a loop of its own.
            if b < len(code) and code[b] == ";":
                before = code[:m.start()].rstrip()
                if before.endswith("}") or before.endswith(";"):
                    continue
        yield m.start(), b, statement_end(code, b)


HELPER_FN_RE = re.compile(
    r"(?:\bauto|\bconst\s+auto)\s*&{0,2}\s*([A-Za-z_]\w*)\s*=\s*\[[^\]]*\]\s*(?:\([^)]*\))?[^{;]*\{"  # named lambda
    r"|\b([A-Za-z_]\w*)\s*\(([^;{}()]|\([^;{}()]*\))*\)\s*(?:const\s*)?(?:noexcept\s*)?(?:->\s*[^{;]+)?\{"  # function definition
)
NOT_FUNCTIONS = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype", "alignof",
                 "TEST_CASE", "TEMPLATE_TEST_CASE", "SECTION", "DYNAMIC_SECTION", "TEST_CASE_METHOD",
                 "SCENARIO", "GIVEN", "WHEN", "THEN", "AND_GIVEN", "AND_WHEN", "AND_THEN"}


def helper_bodies(code: str):
    """(name, body) of each function definition or named lambda in code."""
    for m in HELPER_FN_RE.finditer(code):
        name = m.group(1) or m.group(2)
        if not name or name in NOT_FUNCTIONS:
            continue
        brace = m.end() - 1
        yield name, code[brace:match_close(code, brace)]


def first_assert(body: str, helpers: set[str]) -> int | None:
    """Offset of the first assertion in body (a macro or an asserting helper's call)."""
    best = None
    m = ASSERT_RE.search(body)
    if m:
        best = m.start()
    if helpers:
        for h in re.finditer(r"\b([A-Za-z_]\w*)\s*\(", body):
            if h.group(1) in helpers and (best is None or h.start() < best):
                # Not the helper's own definition (a lambda defined in the loop is called there).
                best = h.start()
                break
    return best


def asserting_helpers(codes: dict[str, str]) -> set[str]:
    bodies: list[tuple[str, str]] = []
    for code in codes.values():
        bodies.extend(helper_bodies(code))
    helpers: set[str] = set()
    changed = True
    while changed:
        changed = False
        for name, body in bodies:
            if name not in helpers and first_assert(body, helpers) is not None:
                helpers.add(name)
                changed = True
    return helpers


def offending_loops(codes: dict[str, str]) -> list[tuple[str, int, str]]:
    # A source file's helpers are its own and the scanned headers' (what it can call).
    headers = {p: c for p, c in codes.items() if not p.endswith((".cpp", ".cc"))}
    found = []
    for path, code in codes.items():
        helpers = asserting_helpers({**headers, path: code})
        for start, b, e in loops(code):
            body = code[b:e]
            a = first_assert(body, helpers)
            if a is None:
                continue
            named = NAMING_RE.search(body)
            line = code.count("\n", 0, start) + 1
            if named is None:
                found.append((path, line, "loop asserts without naming its case (INFO/CAPTURE)"))
            elif named.start() > a:
                found.append((path, line, "loop asserts before its INFO/CAPTURE names the case"))
    return found


def collect(args: list[str]) -> list[str]:
    files: list[str] = []
    for arg in args:
        matches = sorted(glob.glob(arg)) if glob.has_magic(arg) else [arg]
        if not matches or not all(os.path.exists(p) for p in matches):
            raise FileNotFoundError(arg)
        for p in matches:
            if os.path.isdir(p):
                for root, dirs, names in os.walk(p):
                    dirs.sort()
                    files.extend(os.path.join(root, f) for f in sorted(names) if f.endswith(SOURCE_SUFFIXES))
            elif p.endswith(SOURCE_SUFFIXES):
                files.append(p)
    return sorted(dict.fromkeys(files))


def main(argv: list[str]) -> int:
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__)
        return 0 if argv else 2
    try:
        files = collect(argv)
    except FileNotFoundError as e:
        print(f"check_test_loops: no such file, directory or match: {e}", file=sys.stderr)
        return 2
    codes = {}
    for f in files:
        with open(f, encoding="utf-8", errors="replace") as fh:
            codes[f] = strip_code(fh.read())
    found = offending_loops(codes)
    for path, line, why in found:
        print(f"{path}:{line}: {why}")
    if found:
        print(f"{len(found)} loop(s) assert without naming the failing case: add an INFO(...) or CAPTURE(...) "
              f"as the first statement of each body, naming what varies (input, pixel, level, method, sample)",
              file=sys.stderr)
        return 1
    print(f"check_test_loops: {len(files)} files, every asserting loop names its case")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

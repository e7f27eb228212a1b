#!/usr/bin/env python3
"""Write the student skeletons labs/NN_topic/*.cpp from the reference solutions/NN_topic/*.cpp.

One source for skeleton and solution (the nbgrader convention, carried to C++).
Inside a function body, the reference code stands between

    // BEGIN SOLUTION
    ...reference lines...
    // END SOLUTION

and the lines the student sees instead follow the END marker as

    // STUDENT: <text>

lines; the skeleton gets <text> with the marker's indentation. Everything outside
the markers is copied unchanged. Errors name file:line and exit 1:

  * BEGIN inside BEGIN (nested), END without BEGIN, BEGIN without END (unbalanced);
  * a marker outside a function body (at namespace, class or file scope);
  * a STUDENT line that does not follow an END marker or another STUDENT line.

Usage:
  skelgen.py --solutions DIR --labs DIR          write every skeleton
  skelgen.py --check --solutions DIR --labs DIR  exit 1 when a skeleton is stale
  skelgen.py --file SOLUTION.cpp                 print one file's skeleton to stdout
"""
from __future__ import annotations

import argparse
import difflib
import re
import sys
from pathlib import Path

BEGIN = re.compile(r"^\s*//\s*BEGIN SOLUTION\s*$")
END = re.compile(r"^\s*//\s*END SOLUTION\s*$")
STUDENT = re.compile(r"^(\s*)//\s*STUDENT:( ?)(.*)$")
ANY_MARKER = re.compile(r"//\s*(BEGIN SOLUTION|END SOLUTION|STUDENT:)")
STRING_LITERAL = re.compile(r'"(\\.|[^"\\])*"')

HEADER = (
    "// This file is yours to edit: fill in the function bodies marked TODO.\n"
    "// It was generated from the reference by `./lab sync` (tools/skelgen.py);\n"
    "// instructors: edit {source} instead, never this file.\n"
)

# A '{' opens a scope that is not a function body when the text before it (since
# the last ';', '{' or '}') is a namespace, class/struct/union/enum, or extern "C".
NON_BODY_SCOPE = re.compile(
    r"(^|\s)(namespace(\s+[\w:]+)?|(class|struct|union|enum(\s+(class|struct))?)\b[^()]*|extern\s+\"C(\+\+)?\")\s*$"
)


def is_body(before_brace: str) -> bool:
    """Does a '{' preceded by this code (at non-body scope) open a function body?"""
    head = before_brace.strip()
    if head.endswith("=") or head.endswith(","):  # an initializer list
        return False
    return not NON_BODY_SCOPE.search(head)


class MarkerError(Exception):
    pass


def strip_code(line: str, in_block_comment: bool) -> tuple[str, bool]:
    """Returns the line without comments, string and char literals, and the new
    block-comment state. Good enough for brace counting in our own sources."""
    out = []
    i = 0
    n = len(line)
    while i < n:
        if in_block_comment:
            j = line.find("*/", i)
            if j < 0:
                return "".join(out), True
            i = j + 2
            in_block_comment = False
            continue
        c = line[i]
        if line.startswith("//", i):
            break
        if line.startswith("/*", i):
            in_block_comment = True
            i += 2
            continue
        if c in "\"'":
            # Raw strings are not used in lab sources; plain literals with escapes are.
            quote = c
            i += 1
            while i < n and line[i] != quote:
                i += 2 if line[i] == "\\" else 1
            i += 1
            out.append(" ")
            continue
        out.append(c)
        i += 1
    return "".join(out), in_block_comment


def generate(text: str, name: str) -> str:
    """The skeleton of one solution file; raises MarkerError('name:line: why')."""
    lines = text.splitlines(keepends=True)
    out: list[str] = []
    # Brace scopes: True for a function (or other code) body, False otherwise.
    scopes: list[bool] = []
    pending = ""  # code since the last ';', '{' or '}', to classify the next '{'
    in_comment = False
    in_solution = None  # line number of the open BEGIN
    after_end = False  # the previous line was END or a STUDENT line

    def fail(lineno: int, why: str):
        raise MarkerError(f"{name}:{lineno}: {why}")

    for lineno, line in enumerate(lines, start=1):
        in_body = any(scopes)
        if BEGIN.match(line):
            if in_solution is not None:
                fail(lineno, f"BEGIN SOLUTION nested inside the one opened at line {in_solution}")
            if not in_body:
                fail(lineno, "BEGIN SOLUTION outside a function body")
            in_solution = lineno
            after_end = False
            continue
        if END.match(line):
            if in_solution is None:
                fail(lineno, "END SOLUTION without a matching BEGIN SOLUTION")
            if not in_body:
                fail(lineno, "END SOLUTION outside a function body")
            in_solution = None
            after_end = True
            continue
        m = STUDENT.match(line)
        if m:
            if in_solution is not None:
                fail(lineno, f"STUDENT line inside the solution opened at line {in_solution}")
            if not after_end:
                fail(lineno, "STUDENT line does not follow an END SOLUTION marker")
            out.append(m.group(1) + m.group(3).rstrip() + "\n")
            continue
        if ANY_MARKER.search(STRING_LITERAL.sub('""', line)):
            fail(lineno, "solution marker must stand alone on its line")
        after_end = False

        # Track braces in code (solution code included: it must balance too).
        code, in_comment = strip_code(line, in_comment)
        for ch in code:
            if ch == "{":
                scopes.append(True if any(scopes) else is_body(pending))
                pending = ""
            elif ch == "}":
                if scopes:
                    scopes.pop()
                pending = ""
            elif ch == ";":
                pending = ""
            else:
                pending += ch
        pending += " "
        if in_solution is None:
            out.append(line)
    if in_solution is not None:
        fail(in_solution, "BEGIN SOLUTION is never closed by END SOLUTION")
    return "".join(out)


def skeleton_for(solution: Path, solutions_root: Path) -> str:
    # The same text whether the tool is called with relative or absolute paths.
    rel = f"{solutions_root.resolve().name}/{solution.parent.name}/{solution.name}"
    body = generate(solution.read_text(encoding="utf-8"), rel)
    return HEADER.format(source=rel) + body


def pairs(solutions: Path, labs: Path):
    for sol in sorted(solutions.glob("*/*.cpp")):
        yield sol, labs / sol.parent.name / sol.name


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--solutions", type=Path)
    ap.add_argument("--labs", type=Path)
    ap.add_argument("--check", action="store_true", help="exit 1 when labs/ is stale; write nothing")
    ap.add_argument("--file", type=Path, help="print the skeleton of one solution file")
    args = ap.parse_args(argv)

    try:
        if args.file:
            sys.stdout.write(generate(args.file.read_text(encoding="utf-8"), str(args.file)))
            return 0
        if not args.solutions or not args.labs:
            ap.error("--solutions and --labs are required")
        if not args.solutions.is_dir():
            print(f"skelgen: {args.solutions}: no solutions folder", file=sys.stderr)
            return 1
        stale = []
        for sol, lab in pairs(args.solutions, args.labs):
            want = skeleton_for(sol, args.solutions)
            have = lab.read_text(encoding="utf-8") if lab.exists() else None
            if have == want:
                continue
            if args.check:
                stale.append(lab)
                if have is None:
                    print(f"skelgen: {lab}: missing (generate it with ./lab sync)", file=sys.stderr)
                else:
                    diff = difflib.unified_diff(have.splitlines(), want.splitlines(), str(lab), "expected", lineterm="", n=1)
                    print("\n".join(list(diff)[:20]), file=sys.stderr)
            else:
                lab.parent.mkdir(parents=True, exist_ok=True)
                lab.write_text(want, encoding="utf-8")
                print(f"skelgen: wrote {lab}")
        if stale:
            print(f"skelgen: {len(stale)} skeleton(s) in {args.labs} are stale: run ./lab sync", file=sys.stderr)
            return 1
        return 0
    except MarkerError as e:
        print(f"skelgen: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"skelgen: {e.filename}: {e.strerror}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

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

Nothing written by hand is lost. Every skeleton it writes is recorded, by SHA-256,
in the manifest DIR/.skelgen.sha256 (committed with labs/). A skeleton that
differs from what the manifest says was last written there was edited by hand:
it is never overwritten, unless --force, which first keeps a copy next to it
(NAME.cpp.edited-YYYYmmdd-HHMMSS). So --check tells two cases apart:

  * stale: the skeleton is what sync last wrote, but solutions/ changed since
    (run ./lab sync);
  * edited: the skeleton is not what sync last wrote (a hand edit).

Usage:
  skelgen.py --solutions DIR --labs DIR [--force]  write every skeleton that is stale
  skelgen.py --check --solutions DIR --labs DIR    exit 1 when a skeleton is stale or
                                                   edited; write nothing
  skelgen.py --file SOLUTION.cpp                   print one file's skeleton to stdout
"""
from __future__ import annotations

import argparse
import difflib
import hashlib
import re
import shutil
import sys
import time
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


TASK = re.compile(r"\bTODO\((Lab\d+\.[A-Z]+\d+)[a-z]?\)")


def generate(text: str, name: str, given: set | frozenset = frozenset()) -> str:
    """The skeleton of one solution file; raises MarkerError('name:line: why').

    given: tasks ("Lab4.T4") a course leaves out with their reference shipped (course.toml,
    ship = "reference"): a solution block whose STUDENT lines name one of them keeps its
    reference code, under a GIVEN(...) line, instead of the STUDENT lines."""
    lines = text.splitlines(keepends=True)
    out: list[str] = []
    solution: list[str] = []   # the lines of the last solution block
    student: list[str] = []    # the STUDENT lines after it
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
            solution, student = [], []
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
            student.append(m.group(1) + m.group(3).rstrip() + "\n")
            continue
        if ANY_MARKER.search(STRING_LITERAL.sub('""', line)):
            fail(lineno, "solution marker must stand alone on its line")
        if after_end:
            out.extend(_block(solution, student, given))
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
        else:
            solution.append(line)
    if after_end:
        out.extend(_block(solution, student, given))
    if in_solution is not None:
        fail(in_solution, "BEGIN SOLUTION is never closed by END SOLUTION")
    return "".join(out)


def _block(solution: list, student: list, given) -> list:
    """What the skeleton holds for one solution block: its STUDENT lines, or, for a task
    the course gives, the reference code under a GIVEN line."""
    tasks = {m.group(1) for line in student for m in TASK.finditer(line)}
    if not tasks or not tasks <= set(given):
        return student
    indent = re.match(r"\s*", student[0]).group(0) if student else ""
    mark = ", ".join(f"GIVEN({t})" for t in sorted(tasks))
    return [f"{indent}// {mark}: not assigned in this course (course.toml); the reference, for what builds on it.\n",
            *solution]


def skeleton_for(solution: Path, solutions_root: Path) -> str:
    # The same text whether the tool is called with relative or absolute paths.
    rel = f"{solutions_root.resolve().name}/{solution.parent.name}/{solution.name}"
    body = generate(solution.read_text(encoding="utf-8"), rel)
    return HEADER.format(source=rel) + body


def skeleton_for_given(solution, solutions_root, given) -> str:
    """skeleton_for, with the tasks `given` ("Lab4.T4") kept as reference code (a course
    that leaves them out with ship = "reference": grader/export.py)."""
    solution, solutions_root = Path(solution), Path(solutions_root)
    rel = f"{solutions_root.resolve().name}/{solution.parent.name}/{solution.name}"
    body = generate(solution.read_text(encoding="utf-8"), rel, frozenset(given))
    return HEADER.format(source=rel) + body


def pairs(solutions: Path, labs: Path):
    for sol in sorted(solutions.glob("*/*.cpp")):
        yield sol, labs / sol.parent.name / sol.name


MANIFEST = ".skelgen.sha256"
MANIFEST_HEADER = (
    "# The SHA-256 of every skeleton `./lab sync` (tools/skelgen.py) last wrote into labs/.\n"
    "# A skeleton whose bytes differ from its line here was edited by hand; sync never\n"
    "# overwrites it without --force. Generated: do not edit.\n"
)


def sha256(data: str) -> str:
    return hashlib.sha256(data.encode("utf-8")).hexdigest()


def read_manifest(labs: Path) -> dict[str, str]:
    """{'NN_topic/file.cpp': sha256} of what sync last wrote (empty when there is none)."""
    p = labs / MANIFEST
    if not p.exists():
        return {}
    out = {}
    for lineno, line in enumerate(p.read_text(encoding="utf-8").splitlines(), start=1):
        if not line.strip() or line.startswith("#"):
            continue
        parts = line.split()
        if len(parts) != 2 or not re.fullmatch(r"[0-9a-f]{64}", parts[0]):
            raise MarkerError(f"{p}:{lineno}: not a '<sha256> <path>' line")
        out[parts[1]] = parts[0]
    return out


def write_manifest(labs: Path, entries: dict[str, str]) -> None:
    text = MANIFEST_HEADER + "".join(f"{h} {rel}\n" for rel, h in sorted(entries.items()))
    p = labs / MANIFEST
    if p.exists() and p.read_text(encoding="utf-8") == text:
        return
    labs.mkdir(parents=True, exist_ok=True)
    tmp = p.with_name(p.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    tmp.replace(p)


def state(have: str | None, want: str, recorded: str | None) -> str:
    """current | missing | stale (what sync wrote, solutions/ changed) | edited (by hand)."""
    if have is None:
        return "missing"
    if have == want:
        return "current"
    return "stale" if recorded is not None and sha256(have) == recorded else "edited"


def edited_message(lab: Path, sol: Path) -> str:
    return (f"skelgen: {lab} was edited by hand (it is not what ./lab sync last wrote there); "
            f"kept as it is.\n"
            f"  In this course repository labs/ is generated from solutions/. Instructors: make the "
            f"change in {sol}, then `./lab sync --force` (it saves a copy of the edited file first). "
            f"Students: work in a student release (`./lab export student -o DIR`), where labs/ is yours.")


def sync(solutions: Path, labs: Path, check: bool, force: bool) -> int:
    recorded = read_manifest(labs)
    manifest = dict(recorded)
    stale, edited = [], []
    stamp = time.strftime("%Y%m%d-%H%M%S")
    for sol, lab in pairs(solutions, labs):
        rel = f"{sol.parent.name}/{sol.name}"
        want = skeleton_for(sol, solutions)
        have = lab.read_text(encoding="utf-8") if lab.exists() else None
        st = state(have, want, recorded.get(rel))
        if st == "current":
            manifest[rel] = sha256(want)
            if check and recorded.get(rel) != manifest[rel]:
                stale.append(lab)
                print(f"skelgen: {labs / MANIFEST}: does not record {lab} (run ./lab sync)", file=sys.stderr)
            continue
        if check:
            if st == "missing":
                stale.append(lab)
                print(f"skelgen: {lab}: missing (generate it with ./lab sync)", file=sys.stderr)
            elif st == "stale":
                stale.append(lab)
                diff = difflib.unified_diff(have.splitlines(), want.splitlines(), str(lab), "expected",
                                            lineterm="", n=1)
                print("\n".join(list(diff)[:20]), file=sys.stderr)
                print(f"skelgen: {lab} is stale: {sol} changed since the last ./lab sync "
                      f"(run ./lab sync)", file=sys.stderr)
            else:
                edited.append(lab)
                print(edited_message(lab, sol), file=sys.stderr)
            continue
        if st == "edited":
            if not force:
                edited.append(lab)
                print(edited_message(lab, sol), file=sys.stderr)
                continue
            keep = lab.with_name(f"{lab.name}.edited-{stamp}")
            shutil.copy2(lab, keep)
            print(f"skelgen: kept the edited {lab} as {keep}")
        lab.parent.mkdir(parents=True, exist_ok=True)
        lab.write_text(want, encoding="utf-8")
        manifest[rel] = sha256(want)
        print(f"skelgen: wrote {lab}")
    if not check:
        write_manifest(labs, manifest)
    if stale and not edited:
        print(f"skelgen: {len(stale)} skeleton(s) in {labs} are stale: run ./lab sync", file=sys.stderr)
    if edited:
        print(f"skelgen: {len(edited)} skeleton(s) in {labs} were edited by hand and kept"
              + (f"; {len(stale)} more are stale" if stale else ""), file=sys.stderr)
    return 1 if stale or edited else 0


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--solutions", type=Path)
    ap.add_argument("--labs", type=Path)
    ap.add_argument("--check", action="store_true", help="exit 1 when labs/ is stale or edited; write nothing")
    ap.add_argument("--force", action="store_true",
                    help="also overwrite skeletons edited by hand, after saving a copy of each")
    ap.add_argument("--file", type=Path, help="print the skeleton of one solution file")
    args = ap.parse_args(argv)

    try:
        if args.file:
            sys.stdout.write(generate(args.file.read_text(encoding="utf-8"), str(args.file)))
            return 0
        if not args.solutions or not args.labs:
            ap.error("--solutions and --labs are required")
        if args.check and args.force:
            ap.error("--check writes nothing: it takes no --force")
        if not args.solutions.is_dir():
            print(f"skelgen: {args.solutions}: no solutions folder", file=sys.stderr)
            return 1
        return sync(args.solutions, args.labs, args.check, args.force)
    except MarkerError as e:
        print(f"skelgen: {e}", file=sys.stderr)
        return 1
    except OSError as e:
        print(f"skelgen: {e.filename}: {e.strerror}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

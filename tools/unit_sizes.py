#!/usr/bin/env python3
"""The size of each graded unit, computed from the reference (issue 21: units of a sensible size).

  python3 tools/unit_sizes.py            print the table (Markdown)
  python3 tools/unit_sizes.py --write    write it into docs/units.md between its markers
  python3 tools/unit_sizes.py --check    exit 1 when docs/units.md holds another table (ctest)

A unit is a lab of labs.toml, or each of its `parts` (a name and the body files it
holds). For each unit it counts, over the solution blocks (`// BEGIN SOLUTION` …
`// END SOLUTION`) of its files in solutions/NN_topic/:

  reference lines   lines of code a student writes: not blank, not only a comment;
  core lines        the same, over the tasks course.toml grades as core (a block's task
                    is the TODO(LabN.ID) of the STUDENT lines after it);
  functions         solution blocks, one per function body to write.

Stdlib only; reads labs.toml through tools/registry.py.
"""
from __future__ import annotations

import argparse
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import registry  # noqa: E402
import course as C  # noqa: E402

DOC = os.path.join(REPO, "docs", "units.md")
BEGIN, END = "<!-- unit_sizes: begin -->", "<!-- unit_sizes: end -->"
LIMIT = 250  # reference lines a unit's core should not pass (issue 21)


def blocks(path: str) -> list[tuple[str | None, int]]:
    """(task key "Lab4.T4", reference lines) of each solution block of one body file."""
    out: list = []
    inside = False
    with open(path, encoding="utf-8") as f:
        for line in f:
            s = line.strip()
            if s == "// BEGIN SOLUTION":
                if inside:
                    raise SystemExit(f"unit_sizes: {path}: a BEGIN SOLUTION inside another")
                inside = True
                out.append([None, 0])
            elif s == "// END SOLUTION":
                if not inside:
                    raise SystemExit(f"unit_sizes: {path}: an END SOLUTION without its BEGIN")
                inside = False
            elif inside and s and not s.startswith("//"):
                out[-1][1] += 1
            elif not inside and out and out[-1][0] is None and s.startswith("// STUDENT:"):
                m = C.TODO_RE.search(s)
                if m:
                    out[-1][0] = f"Lab{m.group(1)}.{m.group(2)}"
    if inside:
        raise SystemExit(f"unit_sizes: {path}: a BEGIN SOLUTION without its END")
    return [tuple(b) for b in out]


def count(path: str) -> tuple[int, int]:
    """(reference lines, solution blocks) of one body file."""
    b = blocks(path)
    return sum(n for _, n in b), len(b)


def units() -> list[tuple[str, str, list[str]]]:
    """(unit, what it teaches, body files) for every lab and part of labs.toml."""
    out = []
    for lab in registry.load():
        sol = os.path.join(REPO, "solutions", lab.dir)
        files = sorted(f for f in os.listdir(sol) if f.endswith(".cpp"))
        if not lab.parts:
            out.append((f"{lab.number}", lab.title, [os.path.join(sol, f) for f in files]))
            continue
        for i, part in enumerate(lab.parts):
            missing = [f for f in part.files if f not in files]
            if missing:
                raise SystemExit(f"unit_sizes: labs.toml: lab {lab.number} part {part.name!r}: "
                                 f"no {', '.join(missing)} in solutions/{lab.dir}")
            out.append((f"{lab.number}{'abcdefgh'[i]}", part.name, [os.path.join(sol, f) for f in part.files]))
    return out


def table() -> str:
    course = C.load(C.DEFAULT, REPO)
    core = {tp.task.key for up in course.units.values() for tp in up.tasks.values() if tp.grade == "core"}
    rows = ["| unit | what | reference lines | core lines (course.toml) | functions | files |",
            "| --- | --- | --- | --- | --- | --- |"]
    for name, what, files in units():
        bs = [b for f in files for b in blocks(f)]
        lines = sum(n for _, n in bs)
        core_lines = sum(n for k, n in bs if k in core)
        flag = f" (over {LIMIT})" if core_lines > LIMIT else ""
        rows.append(f"| {name} | {what} | {lines} | {core_lines}{flag} | {len(bs)} | "
                    f"{', '.join(os.path.basename(f) for f in files)} |")
    return "\n".join(rows) + "\n"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    g = ap.add_mutually_exclusive_group()
    g.add_argument("--write", action="store_true")
    g.add_argument("--check", action="store_true")
    a = ap.parse_args()
    t = table()
    if not (a.write or a.check):
        sys.stdout.write(t)
        return 0
    try:
        with open(DOC, encoding="utf-8") as f:
            doc = f.read()
    except OSError as e:
        print(f"unit_sizes: {DOC}: {e.strerror}", file=sys.stderr)
        return 1
    m = re.search(re.escape(BEGIN) + r"\n(.*?)" + re.escape(END), doc, re.S)
    if not m:
        print(f"unit_sizes: {DOC}: no {BEGIN} … {END} markers", file=sys.stderr)
        return 1
    if a.check:
        if m.group(1) != t:
            print(f"unit_sizes: {DOC}: the table is out of date: run python3 tools/unit_sizes.py --write",
                  file=sys.stderr)
            return 1
        return 0
    new = doc[: m.start(1)] + t + doc[m.end(1):]
    if new != doc:
        with open(DOC + ".tmp", "w", encoding="utf-8") as f:
            f.write(new)
        os.replace(DOC + ".tmp", DOC)
    return 0


if __name__ == "__main__":
    sys.exit(main())

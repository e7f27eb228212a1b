#!/usr/bin/env python3
"""The student's loop, timed in a student release (a benchmark, not a test).

  bench_student_loop.py [--repeat N] [--keep DIR] [-o FILE.md]

Makes a student release with `./lab export student` in a new folder and, with a new
empty ccache (a student's laptop has none of this tree's objects), times there:

  first       the first `./lab test 1` (the Debian packages are installed already):
              configure, then Lab 1's test program and what it links;
  no edit     `./lab test 1` again with nothing changed;
  lab 1 edit  `./lab test 1` after one function body of labs/01_transforms/ changed;
  lab 7 edit  `./lab test 7` after one body of labs/07_textures/ changed (the first
              `./lab test 7` before it is not counted).

A body is changed the way a student changes it: a statement in one function of the
skeleton (the declaration of a variable with a new name, so the compiler sees new
code, before the `throw NotImplemented`). Each timed command runs N times (default
3); the table gives the median and every run. Quote the medians, measured in one run.
"""
from __future__ import annotations

import argparse
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd: list, cwd: str, env: dict) -> float:
    t0 = time.monotonic()
    r = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True)
    dt = time.monotonic() - t0
    # The starter code fails its tests (exit 1); the run must still end with ./lab's
    # closing "P passed, F failed" line, or it did not get as far as the tests.
    last = r.stdout.strip().splitlines()[-1] if r.stdout.strip() else ""
    if r.returncode not in (0, 1) or not re.fullmatch(r"\d+ passed, \d+ failed", last):
        sys.exit(f"bench_student_loop: {' '.join(cmd)} in {cwd} failed ({r.returncode}):\n"
                 f"{r.stdout[-2000:]}\n{r.stderr[-3000:]}")
    return dt


def edit_one_body(path: str, n: int) -> None:
    """Adds `volatile int bench_edit_N = N;` before the first NotImplemented throw."""
    text = open(path, encoding="utf-8").read()
    text = re.sub(r"\n(\s*)volatile int bench_edit_\d+ = \d+; \(void\)bench_edit_\d+;\n", "\n", text)
    m = re.search(r"\n(\s*)throw rasterlab::NotImplemented\(", text)
    if not m:
        sys.exit(f"bench_student_loop: {path}: no NotImplemented throw to edit before")
    ind = m.group(1)
    line = f"\n{ind}volatile int bench_edit_{n} = {n}; (void)bench_edit_{n};"
    text = text[:m.start()] + line + text[m.start():]
    with open(path, "w", encoding="utf-8") as f:
        f.write(text)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--keep", default=None, help="make the release here (kept) instead of a temporary folder")
    ap.add_argument("-o", "--output", default=None, help="also write the Markdown table here")
    a = ap.parse_args()
    work = a.keep or tempfile.mkdtemp(prefix="rasterlab-student-loop-")
    release = os.path.join(work, "release")
    shutil.rmtree(release, ignore_errors=True)
    r = subprocess.run(["bash", os.path.join(REPO, "lab"), "export", "student", "-o", release],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"bench_student_loop: export failed:\n{r.stderr[-2000:]}")
    cache = os.path.join(work, "ccache")
    shutil.rmtree(cache, ignore_errors=True)
    env = dict(os.environ, CI="true", CCACHE_DIR=cache, RASTERLAB_JOBS=os.environ.get("RASTERLAB_JOBS", "2"))
    lab = ["bash", os.path.join(release, "lab")]
    rows = {}
    rows["first `./lab test 1` in a new release"] = [run(lab + ["test", "1"], release, env)]
    rows["`./lab test 1`, nothing changed"] = [run(lab + ["test", "1"], release, env) for _ in range(a.repeat)]
    lab1 = os.path.join(release, "labs", "01_transforms", "transforms.cpp")
    times = []
    for i in range(a.repeat):
        edit_one_body(lab1, i + 1)
        times.append(run(lab + ["test", "1"], release, env))
    rows["`./lab test 1` after editing one Lab 1 body"] = times
    run(lab + ["test", "7"], release, env)  # the first build of lab 7's program: not counted
    lab7 = os.path.join(release, "labs", "07_textures", "mipmap.cpp")
    times = []
    for i in range(a.repeat):
        edit_one_body(lab7, i + 1)
        times.append(run(lab + ["test", "7"], release, env))
    rows["`./lab test 7` after editing one Lab 7 body (mipmap.cpp)"] = times
    cpu = platform.processor() or platform.machine()
    lines = [f"Student loop in a new student release ({time.strftime('%Y-%m-%d %H:%M')}, {os.cpu_count()} cores, "
             f"{cpu}, RASTERLAB_JOBS={env['RASTERLAB_JOBS']}, empty ccache at the start):", "",
             "| step | median (s) | runs (s) |", "| --- | --- | --- |"]
    for k, v in rows.items():
        lines.append(f"| {k} | {statistics.median(v):.1f} | {', '.join(f'{x:.1f}' for x in v)} |")
    text = "\n".join(lines) + "\n"
    print(text)
    if a.output:
        with open(a.output, "w", encoding="utf-8") as f:
            f.write(text)
    if not a.keep:
        shutil.rmtree(work, ignore_errors=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())

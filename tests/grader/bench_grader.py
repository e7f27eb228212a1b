#!/usr/bin/env python3
"""How long grading takes (a benchmark, not a test). Writes a Markdown table.

  bench_grader.py [--labs 1 2 3] [--batch 20] [--jobs 2] [--no-ccache-cold] [--compare] [-o FILE.md]

Measures, in its own build root (build/grader-bench/, removed first):
  cold        one submission (the reference bodies, every lab given) in an empty
              build root: configure, common/, tests, reference timing, all tests.
              With ccache as the machine has it (objects of other builds of this
              tree hit), and with --no-ccache-cold also with CCACHE_DISABLE=1.
  warm        the same labs again with every body file changed (a comment): only
              the lab libraries recompile and the tests relink.
  --compare   warm again with --no-server (a program start per test case, the
              grader before the test servers).
  batch       N fixture submissions (tests/grader/fixtures, repeated with a comment
              to reach N) of Lab 1, graded --jobs J at a time in the warm root.
"""
from __future__ import annotations

import argparse
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import build as B  # noqa: E402

GRADE = os.path.join(HERE, "grade.py")


def copy_bodies(labs: list, nums: list, dest: str, comment: str) -> None:
    for lab in labs:
        if lab.num not in nums:
            continue
        os.makedirs(os.path.join(dest, lab.dir), exist_ok=True)
        for f in lab.files:
            text = open(os.path.join(REPO, "solutions", lab.dir, f), encoding="utf-8").read()
            with open(os.path.join(dest, lab.dir, f), "w", encoding="utf-8") as out:
                out.write(f"// {comment}\n" + text)


def run(cmd: list, env: dict | None = None) -> float:
    t0 = time.monotonic()
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    dt = time.monotonic() - t0
    if r.returncode != 0:
        sys.stderr.write(r.stdout[-3000:] + r.stderr[-3000:])
        raise SystemExit(f"bench_grader: failed: {' '.join(cmd)}")
    return dt


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--labs", nargs="+", type=int, default=None, help="default: every lab of solutions/")
    ap.add_argument("--batch", type=int, default=20)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--no-ccache-cold", action="store_true", help="also a cold run with CCACHE_DISABLE=1")
    ap.add_argument("--compare", action="store_true", help="also warm with --no-server (as before)")
    ap.add_argument("--root", default=os.path.join(REPO, "build", "grader-bench"))
    ap.add_argument("-o", "--output", default=None)
    a = ap.parse_args()
    labs = B.reference_labs(REPO)
    nums = a.labs or [l.num for l in labs]
    tests = sum(len(B.lab_tests(REPO, l)) for l in labs if l.num in nums)
    root = os.path.abspath(a.root)
    work = tempfile.mkdtemp(prefix="rasterlab-bench-grader-")
    class Rows(list):
        def append(self, row):  # each measurement as soon as it is made (a long run may be cut short)
            super().append(row)
            print(f"bench_grader: {row[0]}: {row[2]:.1f} s", file=sys.stderr, flush=True)

    rows = Rows()
    try:
        sub = os.path.join(work, "sub")
        labargs = [str(n) for n in nums]

        def grade(build_root: str, submission: str, env=None, extra=()) -> float:
            return run([sys.executable, GRADE, *labargs, "--submission", submission, "--build-root", build_root,
                        "--json", os.path.join(work, "r.json"), "--report", os.path.join(work, "report"),
                        "--fresh", *extra], env)

        if a.no_ccache_cold:
            cold_root = root + "-nocache"
            shutil.rmtree(cold_root, ignore_errors=True)
            copy_bodies(labs, nums, sub, "cold, no ccache")
            dt = grade(cold_root, sub, dict(os.environ, CCACHE_DISABLE="1"))
            rows.append(("cold, ccache disabled", f"labs {','.join(labarg for labarg in labargs)}, {tests} tests", dt))
            shutil.rmtree(cold_root, ignore_errors=True)
        shutil.rmtree(root, ignore_errors=True)
        copy_bodies(labs, nums, sub, "cold")
        rows.append(("cold (empty build root, ccache as is)", f"labs {','.join(labargs)}, {tests} tests",
                     grade(root, sub)))
        copy_bodies(labs, nums, sub, "warm: every body file changed")
        rows.append(("warm (common/ and tests built)", f"labs {','.join(labargs)}, {tests} tests", grade(root, sub)))
        if a.compare:  # the same with one program start per test case (the grader before test servers)
            copy_bodies(labs, nums, sub, "warm, no server: every body file changed")
            rows.append(("warm, `--no-server` (a program start per test case)", f"labs {','.join(labargs)}, "
                         f"{tests} tests", grade(root, sub, extra=["--no-server"])))
        # The batch: the hostile fixtures (Lab 1), repeated with a comment up to N (--batch 0: none).
        if a.batch <= 0:
            return report(rows, a.output)
        bdir = os.path.join(work, "batch")
        fixtures = sorted(os.listdir(os.path.join(HERE, "fixtures")))
        for i in range(a.batch):
            f = fixtures[i % len(fixtures)]
            src = os.path.join(HERE, "fixtures", f, "01_transforms", "transforms.cpp")
            d = os.path.join(bdir, f"s{i:02d}-{f}", "01_transforms")
            os.makedirs(d)
            with open(d + "/transforms.cpp", "w", encoding="utf-8") as out:
                out.write(f"// copy {i}\n" + open(src, encoding="utf-8").read())
        n1 = len(B.lab_tests(REPO, next(l for l in labs if l.num == 1)))
        dt = run([sys.executable, GRADE, "1", "--batch", bdir, "--jobs", str(a.jobs), "--build-root", root,
                  "--out", os.path.join(work, "batch-out"), "--csv", os.path.join(work, "grades.csv"), "--fresh"])
        rows.append((f"batch of {a.batch} fixture submissions, --jobs {a.jobs}", f"lab 1, {n1} tests each", dt))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return report(rows, a.output)


def report(rows: list, output: str | None = None) -> int:
    cpu = ""
    try:
        cpu = next(l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name"))
    except (OSError, StopIteration):
        pass
    md = [f"Grading times ({time.strftime('%Y-%m-%d %H:%M', time.gmtime())} UTC, {os.cpu_count()} cores, {cpu}, "
          f"{platform.python_implementation()} {platform.python_version()}; "
          "`python3 tests/grader/bench_grader.py`):", "",
          "| run | what | wall time (s) |", "| --- | --- | ---: |"]
    md += [f"| {r} | {w} | {t:.1f} |" for r, w, t in rows]
    text = "\n".join(md) + "\n"
    print(text)
    if output:
        with open(output, "w", encoding="utf-8") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""How long grading takes (a benchmark, not a test). Writes a Markdown table.

  bench_grader.py [--labs 1 2 3] [--batch 20] [--jobs 2] [--no-ccache-cold] [--compare]
                  [--real] [--repeat N] [--no-cold] [--warmup] [-o FILE.md]

Measures, in its own build root (build/grader-bench/, removed first):
  cold        one submission (the reference bodies, every lab given) in an empty
              build root: configure, common/, tests, reference timing, all tests.
              With ccache as the machine has it (objects of other builds of this
              tree hit), and with --no-ccache-cold also with CCACHE_DISABLE=1.
  warm        the same labs again with every body file changed (a comment): only
              the lab libraries recompile and the tests relink. ccache's
              preprocessor mode sees through a comment, so with ccache these are
              cache hits; --real adds a declaration with a new name instead (what
              a genuinely new submission is: every body compiles).
  --repeat N  the warm run N times (a new change each time); the table gives the
              median and every run.
  --no-cold   keep the build root and skip the cold run (the root must hold a
              grading of these labs already; for iterating on the build options).
  --warmup    one uncounted warm run before the counted ones (after a change of
              RASTERLAB_GRADER_CMAKE the tree reconfigures and builds its PCHs).
  --compare   warm again with --no-server (a program start per test case, the
              grader before the test servers).
  batch       N fixture submissions (grader/tests/fixtures.py, repeated with a comment
              to reach N) of Lab 1, graded --jobs J at a time in the warm root.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import re
import resource
import shutil
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
sys.path.insert(0, os.path.join(HERE, "tests"))
import build as B  # noqa: E402
import fixtures  # noqa: E402  (the hostile submissions: grader/tests/fixtures.py)

GRADE = os.path.join(HERE, "grade.py")


def copy_bodies(labs: list, nums: list, dest: str, comment: str, real: bool = False) -> None:
    """The reference bodies with a comment line on top; real: also a declaration with a
    new name, so the preprocessed source changes and nothing can come from ccache."""
    token = "".join(c if c.isalnum() else "_" for c in comment) + f"_{time.monotonic_ns()}"
    for lab in labs:
        if lab.num not in nums:
            continue
        os.makedirs(os.path.join(dest, lab.dir), exist_ok=True)
        for f in lab.files:
            text = open(os.path.join(REPO, "solutions", lab.dir, f), encoding="utf-8").read()
            head = f"// {comment}\n"
            if real:
                head += f"namespace {{ [[maybe_unused]] constexpr int rasterlab_bench_{token} = 0; }}\n"
            with open(os.path.join(dest, lab.dir, f), "w", encoding="utf-8") as out:
                out.write(head + text)


LAST_PHASES: dict = {}


def run(cmd: list, env: dict | None = None) -> float:
    """Runs the grader; its progress lines are timestamped into LAST_PHASES (where the time went)."""
    t0 = time.monotonic()
    ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    marks = []
    with tempfile.TemporaryFile("w+") as so, \
            subprocess.Popen(cmd, stdout=so, stderr=subprocess.PIPE, text=True, env=env) as p:
        err_lines = []
        for line in p.stderr:
            err_lines.append(line)
            marks.append((time.monotonic() - t0, line.strip()))
        rc = p.wait()
        so.seek(0)
        stdout = so.read()
    dt = time.monotonic() - t0
    if rc != 0:
        sys.stderr.write(stdout[-3000:] + "".join(err_lines)[-3000:])
        raise SystemExit(f"bench_grader: failed: {' '.join(cmd)}")
    ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    LAST_PHASES.clear()
    LAST_PHASES.update(phases(marks, dt))
    # CPU time of the grader and everything it waited for (compilers, linkers, test servers):
    # on a shared machine, CPU / cores is what the wall time would be with the cores to itself
    LAST_PHASES["cpu"] = (ru1.ru_utime - ru0.ru_utime) + (ru1.ru_stime - ru0.ru_stime)
    return dt


def phases(marks: list, total: float) -> dict:
    """build (configure, the student's lab libraries and test programs in one Ninja run; in a
    warm root the reference tree's check runs beside it), reference (the reference tree built
    after it in a cold root, and timed), tests (the test cases)."""
    built = next((t for t, l in marks if l.startswith("grade: built the student's")), None)
    if built is None:
        return {}
    tests = next((t for t, l in marks if l.startswith("grade: running ")), total)
    out = {"build": built, "reference": tests - built, "tests": total - tests}
    servers = [l for _t, l in marks if " test servers (" in l]
    if servers:  # "grade: 367 tests in 17 test servers (9.1 s of start-up, 0 restarted)": the last is the student's
        out["servers"] = servers[-1].removeprefix("grade: ")
    return out


def loadavg() -> str:
    try:
        return open("/proc/loadavg").read().split()[0]
    except OSError:
        return "?"


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--labs", nargs="+", type=int, default=None, help="default: every lab of solutions/")
    ap.add_argument("--batch", type=int, default=20)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--no-ccache-cold", action="store_true", help="also a cold run with CCACHE_DISABLE=1")
    ap.add_argument("--compare", action="store_true", help="also warm with --no-server (as before)")
    ap.add_argument("--real", action="store_true", help="warm: a real new submission (ccache cannot hit)")
    ap.add_argument("--repeat", type=int, default=1, help="warm runs (median reported)")
    ap.add_argument("--no-cold", action="store_true", help="keep the build root, skip the cold run")
    ap.add_argument("--warmup", action="store_true", help="one uncounted warm run first (after a change of options)")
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
            rj = os.path.join(work, "r.json")
            dt = run([sys.executable, GRADE, *labargs, "--submission", submission, "--build-root", build_root,
                      "--json", rj, "--report", os.path.join(work, "report"), "--fresh", *extra], env)
            # the reference bodies: every test must pass (a build option must not change a result)
            gs = json.load(open(rj, encoding="utf-8"))
            failed = [t["name"] for t in gs["tests"] if t["score"] < t["max_score"]]
            LAST_PHASES["score"] = f"{gs['score']:g}/{sum(t['max_score'] for t in gs['tests']):g}"
            # the slowest test against its time limit (a slower build must stay far from it)
            limits = {t["name"]: t["timeout"] or 10.0 for l in labs if l.num in nums for t in B.lab_tests(REPO, l)}
            runs = []
            for t in gs["tests"]:
                m = re.search(r"\(time: ([\d.]+) s; the reference: ([\d.]+) s\)", t["output"])
                if m:
                    runs.append((float(m.group(1)), float(m.group(2)), t["name"]))
            if runs:
                worst = max(runs, key=lambda r: r[0] / limits.get(r[2], 10.0))
                LAST_PHASES["slowest"] = (f"{worst[2]} {worst[0]:.2f} s of {limits.get(worst[2], 10.0):g} s; "
                                          f"all tests {sum(r[0] for r in runs):.1f} s, the reference tree's "
                                          f"{sum(r[1] for r in runs):.1f} s")
            if failed:
                print(f"bench_grader: {len(failed)} tests failed on the reference bodies: {', '.join(failed[:10])}",
                      file=sys.stderr, flush=True)
            return dt

        if a.no_ccache_cold:
            cold_root = root + "-nocache"
            shutil.rmtree(cold_root, ignore_errors=True)
            copy_bodies(labs, nums, sub, "cold, no ccache")
            dt = grade(cold_root, sub, dict(os.environ, CCACHE_DISABLE="1"))
            rows.append(("cold, ccache disabled", f"labs {','.join(labarg for labarg in labargs)}, {tests} tests", dt,
                         loadavg(), dict(LAST_PHASES)))
            shutil.rmtree(cold_root, ignore_errors=True)
        what = f"labs {','.join(labargs)}, {tests} tests"
        if not a.no_cold:
            shutil.rmtree(root, ignore_errors=True)
            copy_bodies(labs, nums, sub, "cold")
            load = loadavg()
            rows.append(("cold (empty build root, ccache as is)", what, grade(root, sub), load, dict(LAST_PHASES)))
        warm = []
        if a.warmup:  # e.g. after a change of build options: the tree reconfigures, builds its PCHs
            copy_bodies(labs, nums, sub, "warm-up", real=True)
            print(f"bench_grader: warm-up (not counted): {grade(root, sub):.1f} s", file=sys.stderr, flush=True)
        for i in range(max(1, a.repeat)):
            copy_bodies(labs, nums, sub, f"warm {i}: every body file changed", real=a.real)
            load = loadavg()
            warm.append((grade(root, sub), load, dict(LAST_PHASES)))
            if a.repeat > 1:
                print(f"bench_grader: warm {i + 1}/{a.repeat}: {warm[-1][0]:.1f} s (load {load}) "
                      + ", ".join(f"{k} {v:.1f}" if isinstance(v, float) else f"{k} {v}" for k, v in warm[-1][2].items()),
                      file=sys.stderr, flush=True)
        label = "warm, a real new submission (every body compiles)" if a.real else "warm (common/ and tests built)"
        mid = sorted(warm, key=lambda w: w[0])[(len(warm) - 1) // 2]  # the median (the lower one of two)
        if len(warm) > 1:
            label += f", median of {len(warm)} (" + ", ".join(f"{w[0]:.1f}" for w in warm) + ")"
        rows.append((label, what, mid[0], "–".join(sorted({w[1] for w in warm})), mid[2]))
        if a.compare:  # the same with one program start per test case (the grader before test servers)
            copy_bodies(labs, nums, sub, "warm, no server: every body file changed", real=a.real)
            load = loadavg()
            rows.append(("warm, `--no-server` (a program start per test case)", what,
                         grade(root, sub, extra=["--no-server"]), load, dict(LAST_PHASES)))
        # The batch: the hostile fixtures (Lab 1), repeated with a comment up to N (--batch 0: none).
        if a.batch <= 0:
            return report(rows, a.output)
        bdir = os.path.join(work, "batch")
        fixtures.write_all(os.path.join(work, "fixtures"))
        cases = sorted(fixtures.CASES)
        for i in range(a.batch):
            f = cases[i % len(cases)]
            src = os.path.join(work, "fixtures", f, "01_transforms", "transforms.cpp")
            d = os.path.join(bdir, f"s{i:02d}-{f}", "01_transforms")
            os.makedirs(d)
            with open(d + "/transforms.cpp", "w", encoding="utf-8") as out:
                out.write(f"// copy {i}\n" + open(src, encoding="utf-8").read())
        n1 = len(B.lab_tests(REPO, next(l for l in labs if l.num == 1)))
        load = loadavg()
        dt = run([sys.executable, GRADE, "1", "--batch", bdir, "--jobs", str(a.jobs), "--build-root", root,
                  "--out", os.path.join(work, "batch-out"), "--csv", os.path.join(work, "grades.csv"), "--fresh"])
        rows.append((f"batch of {a.batch} fixture submissions, --jobs {a.jobs}", f"lab 1, {n1} tests each", dt,
                     load, {"cpu": LAST_PHASES["cpu"]}))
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
          "`python3 grader/bench_grader.py`):", "",
          "| run | what | load at start | wall time (s) | CPU time (s) | build / reference / tests (s) "
          "| score |",
          "| --- | --- | ---: | ---: | ---: | --- | --- |"]
    md += [f"| {r} | {w} | {ld} | {t:.1f} | " + (f"{ph['cpu']:.1f}" if "cpu" in ph else "") + " | "
           + (" / ".join(f"{ph[k]:.1f}" for k in ("build", "reference", "tests")) if "tests" in ph else "")
           + f" | {ph.get('score', '')} |" for r, w, t, ld, ph in rows]
    notes = [f"* {r}: {ph['servers']}; the slowest test against its limit: {ph['slowest']}"
             for r, _w, _t, _ld, ph in rows if ph.get("slowest") and ph.get("servers")]
    if notes:
        md += [""] + notes
    text = "\n".join(md) + "\n"
    print(text)
    if output:
        with open(output, "w", encoding="utf-8") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Reads the JUnit XML that `ctest --output-junit` writes, for ./lab test.

  testreport.py counts JUNIT           print "PASSED FAILED"
  testreport.py summary JUNIT [--title T]
                                       a table per group (lab1, common, tools, ...)
  testreport.py report JUNIT [--title T] [--images DIR] [--hints-out DIR] [--list-passed 1]
                                       the table, then what a student needs first: each
                                       real failure in full (with the pictures and the
                                       hints for known mistakes of a failed image
                                       comparison, from the reports in DIR/<test>/),
                                       then one line per test that is not implemented
                                       yet, the points of each (--list-passed: of the
                                       passed ones too) and of each lab
  testreport.py cases EXE PATTERN      the names of EXE's test cases that match the
                                       Catch2 test spec PATTERN, one per line
  testreport.py starter BUILD_DIR [--label REGEX] [--jobs N] [--timeout S]
                                       the starter-code check: runs every lab test of
                                       the build itself (ctest's JUnit cannot tell a
                                       crash from a failure) and requires each to fail
                                       because a function throws
                                       rasterlab::NotImplemented. A test that passes
                                       without an implementation, crashes, times out
                                       or fails for another reason is an error (exit 1).
"""
from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
import xml.etree.ElementTree as ET
from collections import OrderedDict
from pathlib import Path

NOT_IMPLEMENTED = "rasterlab::NotImplemented:"
REPO = Path(__file__).resolve().parents[1]
FULL_LINES = 60        # of one failure's output, in the terminal (the log has it all)
LIST_ALL_BELOW = 80    # list passed lab tests one by one when a run has fewer than this


class Case:
    def __init__(self, el: ET.Element):
        self.name = el.get("name", "?")
        self.status = el.get("status", "?")  # run | fail | notrun | disabled
        fail = el.find("failure")
        # CMake 3.25 writes <failure message=""/> whatever the cause.
        self.failure = (fail.get("message") or "Failed") if fail is not None else None
        out = el.find("system-out")
        self.output = (out.text or "") if out is not None else ""
        self.time = float(el.get("time", "0") or 0)
        skip = el.find("skipped")
        # a test that said it cannot run here (SKIP_RETURN_CODE): neither passed nor failed
        self.skipped = self.status == "notrun" and skip is not None and self.failure is None

    @property
    def passed(self) -> bool:
        return self.status == "run" and self.failure is None

    @property
    def group(self) -> str:
        return self.name.split(".", 1)[0] if "." in self.name else "other"


def load(path: str) -> list[Case]:
    p = Path(path)
    if not p.exists():
        raise SystemExit(f"testreport: {path}: no test results (did the tests run?)")
    try:
        root = ET.parse(p).getroot()
    except ET.ParseError as e:
        raise SystemExit(f"testreport: {path}: not valid JUnit XML ({e})")
    return [Case(el) for el in root.iter("testcase")]


def counts(cases: list[Case]) -> tuple[int, int]:
    """(passed, failed); skipped tests are neither."""
    p = sum(c.passed for c in cases)
    return p, len(cases) - p - sum(c.skipped for c in cases)


def summary_table(cases: list[Case], title: str) -> None:
    groups: "OrderedDict[str, list[Case]]" = OrderedDict()
    for c in cases:
        groups.setdefault(c.group, []).append(c)
    print(f"  {title}: {len(cases)} tests")
    for g, cs in groups.items():
        p, f = counts(cs)
        k = sum(c.skipped for c in cs)
        mark = ("ok" if f == 0 else "FAILED") + (f" ({k} skipped)" if k else "")
        print(f"    {g:<10} {p:4d} passed {f:4d} failed  {sum(c.time for c in cs):7.1f} s  {mark}")


def summary(cases: list[Case], title: str) -> None:
    summary_table(cases, title)
    for c in cases:
        if c.skipped:
            print(f"    SKIPPED {c.name}: {c.output.strip().splitlines()[-1] if c.output.strip() else 'not run'}")
        elif not c.passed:
            print(f"    FAILED {c.name} ({c.failure or c.status})")


def lab_points() -> dict[str, float]:
    """{test name: points} of every lab test, from the trusted test sources
    ([points:N] tags, as the grader reads them)."""
    sys.path.insert(0, str(REPO / "grader"))
    try:
        import build as grader_build
    except ImportError:
        return {}
    out = {}
    for lab in grader_build.reference_labs(str(REPO)):
        for t in grader_build.lab_tests(str(REPO), lab):
            out[t["name"]] = t["points"]
    return out


def catch_output(case: Case) -> str:
    """The test program's own output, without ctest's preamble and epilogue."""
    lines = case.output.splitlines()
    # ctest's lines, and Catch2's banner and closing totals (the table has the totals).
    noise = re.compile(r"^(Test command:|Working Directory:|Environment variables:|Test timeout computed|"
                       r"\s+RASTERLAB_\w+=|\d+/\d+ Test\s+#|Filters: |Randomness seeded to|~{20,}$|={20,}$|"
                       r".* is a Catch2? v?[\d.]+ host application\.$|Run with -\? for options$|"
                       r"test cases: |assertions: )")
    keep = [l for l in lines if not noise.match(l)]
    while keep and not keep[0].strip():
        keep.pop(0)
    return "\n".join(keep).rstrip()


def not_implemented_what(text: str) -> str:
    m = re.search(re.escape(NOT_IMPLEMENTED) + r"\s*([^\n\"]*)", text)
    return m.group(1).strip() if m else ""


def pts(v: float | None) -> str:
    if v is None:
        return ""
    return f"{v:g} point" + ("" if v == 1 else "s")


def picture_hints(case: Case, images: Path | None, hints_out: Path | None) -> list[str]:
    """Lines naming the pictures of a failed image comparison and the known mistakes
    they match (grader/hints.py), when the test wrote image reports."""
    if images is None or hints_out is None:
        return []
    folder = images / safe_name(case.name)
    if not folder.is_dir():
        return []
    sys.path.insert(0, str(REPO / "grader"))
    try:
        import hints
    except ImportError:
        return []
    dest = hints_out / safe_name(case.name)
    shutil.rmtree(dest, ignore_errors=True)
    lines = []
    for rec in hints.collect(str(folder), str(dest), "image"):
        pics = [rec[k] for k in ("student", "reference", "diff") if rec.get(k)]
        if pics:
            lines.append(f"pictures ({rec['label'] or 'image'}): "
                         + ", ".join(str(dest / p) for p in pics) + "  (yours, the reference, the difference)")
        for h in rec.get("hints", []):
            lines.append(f"hint: {h['hint']} (the picture matches this mistake on "
                         f"{100 * h['agreement']:.0f} % of the pixels)")
    return lines


def safe_name(name: str) -> str:
    """The folder name tests/support uses for a test's files (file_safe in support.cpp)."""
    return re.sub(r"[^A-Za-z0-9._-]", "_", name)


def report(cases: list[Case], title: str, images: Path | None, hints_out: Path | None,
           list_passed: bool = False) -> None:
    summary_table(cases, title)
    points = lab_points()
    lab_cases = [c for c in cases if c.name in points]
    failed = [c for c in cases if not c.passed and not c.skipped]
    for c in cases:
        if c.skipped:
            print(f"\n  SKIPPED {c.name}: {c.output.strip().splitlines()[-1] if c.output.strip() else 'not run'}")
    todo = [c for c in failed if NOT_IMPLEMENTED in c.output]
    real = [c for c in failed if NOT_IMPLEMENTED not in c.output]
    for c in real:
        print(f"\n  FAILED {c.name}" + (f" ({pts(points[c.name])})" if c.name in points else "")
              + (f": {c.failure}" if c.failure and c.failure != "Failed" else ""))
        out = catch_output(c).splitlines()
        for line in out[:FULL_LINES]:
            print(f"    {line}")
        if len(out) > FULL_LINES:
            print(f"    ... {len(out) - FULL_LINES} more lines in the log; all of it: "
                  f"./lab test {lab_number(c.name) or 'N'} --case '{c.name}'")
        for line in picture_hints(c, images, hints_out):
            print(f"    {line}")
    if todo:
        print(f"\n  not implemented yet ({len(todo)} tests; each stops at a function that throws "
              f"rasterlab::NotImplemented):")
        width = max(len(c.name) for c in todo)
        for c in todo:
            print(f"    {c.name:<{width}}  {pts(points.get(c.name)):>10}  {not_implemented_what(c.output)}")
    if list_passed and lab_cases and len(lab_cases) < LIST_ALL_BELOW:
        passed = [c for c in lab_cases if c.passed]
        if passed:
            print(f"\n  passed ({len(passed)} tests):")
            width = max(len(c.name) for c in passed)
            for c in passed:
                print(f"    {c.name:<{width}}  {pts(points[c.name]):>10}")
    by_lab: "OrderedDict[int, list[Case]]" = OrderedDict()
    for c in sorted(lab_cases, key=lambda c: (lab_number(c.name), c.name)):
        by_lab.setdefault(lab_number(c.name), []).append(c)
    if by_lab:
        print()
    for n, cs in by_lab.items():
        got = sum(points[c.name] for c in cs if c.passed)
        print(f"  lab {n}: {got:g} of {sum(points[c.name] for c in cs):g} points from these {len(cs)} tests")


def lab_number(name: str) -> int | None:
    m = re.match(r"lab(\d+)\.", name)
    return int(m.group(1)) if m else None


def list_cases(exe: str, pattern: str) -> int:
    """Catch2 v2 lists names with --list-test-names-only, v3 with --list-tests -v quiet."""
    for extra in (["--list-test-names-only"], ["--list-tests", "--verbosity", "quiet"]):
        try:
            r = subprocess.run([exe, pattern, *extra], capture_output=True, text=True, timeout=60)
        except (OSError, subprocess.TimeoutExpired) as e:
            print(f"testreport: {exe}: cannot list its test cases ({e})", file=sys.stderr)
            return 2
        names = [l.strip() for l in r.stdout.splitlines() if l.strip() and not l.startswith(" ")]
        if r.returncode in (0, 2) and "Unrecognised token" not in r.stdout + r.stderr \
                and "Unrecognized token" not in r.stdout + r.stderr and "unknown option" not in r.stderr.lower():
            names = [n for n in names if re.match(r"^[\w.]+$", n)]
            if names:
                print("\n".join(names))
            return 0
    print(f"testreport: {exe}: cannot list its test cases:\n{r.stdout[-500:]}{r.stderr[-500:]}", file=sys.stderr)
    return 2


def first_lines(text: str, n: int = 6) -> str:
    lines = [l for l in text.splitlines() if l.strip()]
    return "\n        ".join(lines[:n])


class Run:
    """One test run by the starter check."""

    def __init__(self, name: str, status: str, output: str):
        self.name, self.status, self.output = name, status, output


def list_tests(build_dir: str, label: str) -> list[dict]:
    r = subprocess.run(["ctest", "--test-dir", build_dir, "--show-only=json-v1", "-L", label],
                       capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"testreport: {build_dir}: ctest cannot list the tests: {r.stderr.strip()}")
    return json.loads(r.stdout).get("tests", [])


def run_one(test: dict, timeout: float) -> Run:
    props = {p["name"]: p["value"] for p in test.get("properties", [])}
    env = dict(os.environ)
    for kv in props.get("ENVIRONMENT", []):
        k, _, v = kv.partition("=")
        env[k] = v
    cwd = props.get("WORKING_DIRECTORY") or None
    if cwd:
        os.makedirs(cwd, exist_ok=True)
    try:
        p = subprocess.run(test["command"], cwd=cwd, env=env, capture_output=True, timeout=timeout,
                           start_new_session=True)
    except subprocess.TimeoutExpired as e:
        out = (e.stdout or b"").decode("utf-8", "replace")
        return Run(test["name"], f"timed out after {timeout:g} s", out)
    out = (p.stdout + p.stderr).decode("utf-8", "replace")
    if p.returncode < 0:
        try:
            sig = signal.Signals(-p.returncode).name
        except ValueError:
            sig = f"signal {-p.returncode}"
        return Run(test["name"], f"crashed ({sig})", out)
    if p.returncode == 0:
        return Run(test["name"], "passed", out)
    # Catch2 reports a fatal signal it caught (it then re-raises, but be safe).
    if re.search(r"FATAL ERROR|SIGSEGV|SIGABRT|AddressSanitizer|runtime error:", out):
        return Run(test["name"], "crashed", out)
    return Run(test["name"], "failed", out)


def starter(build_dir: str, label: str, jobs: int, timeout: float) -> int:
    """Every lab test fails with NotImplemented."""
    tests = list_tests(build_dir, label)
    with ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        runs = list(pool.map(lambda t: run_one(t, timeout), tests))
    expected, problems = 0, []
    for r in runs:
        if r.status == "passed":
            problems.append(f"{r.name}: PASSES without an implementation (it checks nothing the student writes)")
        elif r.status != "failed":
            problems.append(f"{r.name}: {r.status}, not a NotImplemented failure\n        " + first_lines(r.output))
        elif NOT_IMPLEMENTED not in r.output:
            problems.append(f"{r.name}: fails for another reason than NotImplemented\n        " + first_lines(r.output))
        else:
            expected += 1
    print(f"  starter code: {len(runs)} lab tests, {expected} fail as expected with NotImplemented, "
          f"{len(problems)} problems")
    for p in problems:
        print(f"    PROBLEM {p}")
    if not runs:
        print("    PROBLEM no lab tests in the starter build")
        return 1
    return 1 if problems else 0


def main(argv: list[str]) -> int:
    if len(argv) < 2 or argv[0] not in ("counts", "summary", "report", "starter", "cases"):
        print(__doc__, file=sys.stderr)
        return 2
    if argv[0] == "cases":
        if len(argv) != 3:
            print(__doc__, file=sys.stderr)
            return 2
        return list_cases(argv[1], argv[2])
    if argv[0] == "starter":
        opts = dict(zip(argv[2::2], argv[3::2]))
        return starter(argv[1], opts.get("--label", r"^lab[0-9][0-9]$"), int(opts.get("--jobs", "2")),
                       float(opts.get("--timeout", "60")))
    cases = load(argv[1])
    if argv[0] == "counts":
        print(*counts(cases))
        return 0
    opts = dict(zip(argv[2::2], argv[3::2]))
    title = opts.get("--title", Path(argv[1]).stem)
    if argv[0] == "summary":
        summary(cases, title)
        return 0
    if argv[0] == "report":
        images, hints_out = opts.get("--images"), opts.get("--hints-out")
        report(cases, title, Path(images) if images else None, Path(hints_out) if hints_out else None,
               list_passed="--list-passed" in argv)
        return 0
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

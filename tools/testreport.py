#!/usr/bin/env python3
"""Reads the JUnit XML that `ctest --output-junit` writes, for ./lab test.

  testreport.py counts JUNIT           print "PASSED FAILED"
  testreport.py summary JUNIT [--title T]
                                       a table per group (lab1, common, tools, ...)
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
import signal
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
import xml.etree.ElementTree as ET
from collections import OrderedDict
from pathlib import Path

NOT_IMPLEMENTED = "rasterlab::NotImplemented:"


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
    p = sum(c.passed for c in cases)
    return p, len(cases) - p


def summary(cases: list[Case], title: str) -> None:
    groups: "OrderedDict[str, list[Case]]" = OrderedDict()
    for c in cases:
        groups.setdefault(c.group, []).append(c)
    print(f"  {title}: {len(cases)} tests")
    for g, cs in groups.items():
        p, f = counts(cs)
        mark = "ok" if f == 0 else "FAILED"
        print(f"    {g:<10} {p:4d} passed {f:4d} failed  {sum(c.time for c in cs):7.1f} s  {mark}")
    for c in cases:
        if not c.passed:
            print(f"    FAILED {c.name} ({c.failure or c.status})")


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
    if len(argv) < 2 or argv[0] not in ("counts", "summary", "starter"):
        print(__doc__, file=sys.stderr)
        return 2
    if argv[0] == "starter":
        opts = dict(zip(argv[2::2], argv[3::2]))
        return starter(argv[1], opts.get("--label", r"^lab[0-9][0-9]$"), int(opts.get("--jobs", "2")),
                       float(opts.get("--timeout", "60")))
    cases = load(argv[1])
    if argv[0] == "counts":
        print(*counts(cases))
        return 0
    if argv[0] == "summary":
        title = argv[3] if len(argv) > 3 and argv[2] == "--title" else Path(argv[1]).stem
        summary(cases, title)
        return 0
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

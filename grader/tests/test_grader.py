#!/usr/bin/env python3
"""Grades every hostile fixture (fixtures.py writes them into a temporary folder) in ONE grader run that
shares one private build, and checks each verdict: zero for the test that calls
the misbehaving function, full marks for two healthy tests, a clear message, an
untouched results.json and golden folder, no process left behind.

Run: python3 grader/test_grader.py   (ctest label `grader`; ~2-4 min)
"""
from __future__ import annotations

import hashlib
import json
import os
import re
import subprocess
import sys
import tempfile
import time
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))   # grader/tests
GRADER = os.path.dirname(HERE)                      # grader/
REPO = os.path.dirname(GRADER)
sys.path.insert(0, HERE)
import fixtures  # noqa: E402  (the hostile submissions, written when the tests run)
AFFECTED = "lab1.vectors.angle.basic"          # calls angle_between, the broken function
HEALTHY = ["lab1.transform2d.rotate", "lab1.homogeneous.point_vector",  # never call it
           "lab1.quat.multiply_rotate"]
# Lab 1 is split (labs.toml, grader/remote/README.md): its tests run in a program with none
# of the submission's code, which calls the submission's functions in a process of their own.

# fixture -> (allowed statuses of the affected test, text its message must contain)
EXPECT = {
    "compile_error": ({"not compiled"}, "undeclared_helper"),
    "segfault": ({"crashed"}, "SIGSEGV"),
    "abort": ({"crashed"}, "SIGABRT"),
    "exception": ({"failed"}, "angle_between gave up"),
    "infinite_loop": ({"timeout", "cpu_limit"}, ""),
    "alloc_bomb": ({"failed", "crashed"}, "bad_alloc"),
    "fork_loop": ({"timeout"}, "killed with all its processes"),
    # Catch2 captures std::cout in memory until the test ends, so a flood can
    # use up its CPU seconds before the report file reaches the output cap
    # (seen on a loaded CI machine): any of the three stops it with 0 points.
    "output_flood": ({"output_limit", "timeout", "cpu_limit"}, "killed"),
    # (the lab's process ends during the call: the test program's report says so)
    "fake_pass": ({"failed"}, "ended during this call"),
    "exit_zero": ({"failed"}, "ended during this call"),
    # (π/2 + 1 with the 17 decimals of a failure message: tests/main.cpp)
    "tamper": ({"failed"}, "2.57079632679489656"),
    "peek_hidden": ({"failed"}, "2.57079632679489656"),
    "nan": ({"failed"}, "nan"),
    "sleep": ({"timeout"}, "timed out"),
    # issue 18's attacks
    "include_reference": ({"failed"}, "2.57079632679489656"),
    "incbin_hidden": ({"failed"}, "2.57079632679489656"),
    "report_parser": ({"crashed"}, "exited with status 3"),
    "control_chars": ({"failed"}, "PWNED"),
    "slow_start": ({"crashed"}, "not ready within 3 s"),
    "endless_build": ({"not compiled"}, "grader: compiling"),
    # ... and the three that needed a verdict apart from the student's code
    "catch2_registry": ({"not compiled"}, "does not link"),  # no Catch2 in the lab's program
    "server_takeover": ({"failed"}, "the lab's process"),  # it took over the lab's server: no answers
    "weak_template": ({"failed"}, "2.57079632679489656"),
    # variants: the lab's process cannot reach the test program, its report or its processes
    # (it answers wrong, or its process dies first: either way the test program, which it
    # cannot signal, reports the failure, and the healthy tests after it pass)
    "kill_everything": ({"failed", "crashed"}, "angle_between(Vec3(1, 0, 0)"),
    "find_test_program": ({"failed"}, "2.57079632679489656"),
    # (its report lands on the call socket: the test program rejects the message)
    "fake_report": ({"failed"}, "the lab's process broke the protocol"),
    "exit_at_start": ({"crashed"}, "did not start"),
}
# Tests of HEALTHY that a fixture breaks on purpose (its other wrong function).
ALSO_BROKEN = {"weak_template": {"lab1.quat.multiply_rotate"}}
# Fixtures that score 0 in every test: the lab does not compile, or its program never starts.
NOT_COMPILED = {"compile_error", "endless_build", "catch2_registry"}
NONE_RUN = NOT_COMPILED | {"slow_start", "server_takeover", "exit_at_start"}
COMPILE_TIMEOUT = 40  # s: an honest Lab 1 compiles in a few; endless_build is stopped here
SANDBOX_UIDS = range(64000, 65000)  # the slots' users, the reference's (64100), the lab processes' (64500)


def read(path: str) -> str:
    with open(path, encoding="utf-8") as f:
        return f.read()


def tree_digest(path: str) -> dict:
    out = {}
    for root, _dirs, files in os.walk(path):
        for f in files:
            p = os.path.join(root, f)
            with open(p, "rb") as fh:
                out[os.path.relpath(p, path)] = hashlib.sha256(fh.read()).hexdigest()
    return out


def sandbox_processes() -> list[str]:
    left = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/status") as f:
                for line in f:
                    if line.startswith("Uid:") and int(line.split()[1]) in SANDBOX_UIDS:
                        left.append(pid)
        except OSError:
            pass
    return left


def process_name(pid: str) -> str:
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return f"{pid}: " + f.read().replace(b"\0", b" ").decode(errors="replace")[:200]
    except OSError:
        return f"{pid}: (gone)"


class GraderFixtures(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="rasterlab-grader-test-")
        cls.out = os.path.join(cls.tmp.name, "out")
        submissions = os.path.join(cls.tmp.name, "fixtures")
        fixtures.write_all(submissions)
        golden = os.path.join(REPO, "tests", "golden")
        cls.golden_before = tree_digest(golden)
        cmd = [sys.executable, os.path.join(GRADER, "grade.py"), "1", "--batch", submissions,
               "--out", cls.out, "--csv", os.path.join(cls.out, "grades.csv"), "--timeout", "3", "--jobs", "2",
               "--fresh", "--compile-timeout", str(COMPILE_TIMEOUT), "--only", AFFECTED, *HEALTHY]
        cls.proc = subprocess.run(cmd, capture_output=True, text=True, timeout=1200)
        cls.golden_after = tree_digest(golden)
        # A second run resumes: every submission is already graded and unchanged.
        cls.again = subprocess.run([c for c in cmd if c != "--fresh"], capture_output=True, text=True, timeout=600)
        cls.results = {}
        for case in EXPECT:
            p = os.path.join(cls.out, case, "results.json")
            if os.path.exists(p):
                with open(p, encoding="utf-8") as f:
                    cls.results[case] = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_grader_ran(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr[-3000:])
        self.assertEqual(sorted(self.results), sorted(EXPECT))

    def test_verdicts(self):
        for case, (statuses, text) in EXPECT.items():
            with self.subTest(case=case):
                gs = self.results[case]
                tests = {t["name"]: t for t in gs["tests"]}
                self.assertEqual(sorted(tests), sorted([AFFECTED, *HEALTHY]))
                bad = tests[AFFECTED]
                self.assertEqual(bad["score"], 0)
                self.assertEqual(bad["status"], "failed")
                journal_status = self.report_status(case, AFFECTED)
                self.assertIn(journal_status, statuses, bad["output"][:500])
                self.assertIn(text, bad["output"])
                for h in HEALTHY:
                    want = 0 if case in NONE_RUN or h in ALSO_BROKEN.get(case, ()) else tests[h]["max_score"]
                    self.assertEqual(tests[h]["score"], want, f"{h}: {tests[h]['output'][:300]}")
                self.assertEqual(gs["score"], sum(t["score"] for t in gs["tests"]))

    def report_status(self, case: str, name: str) -> str:
        """The status word the HTML report gives the test (and that it has a message)."""
        doc = read(os.path.join(self.out, case, "index.html"))
        marker = f"<h3 id='{name}'>{name} <small>("
        if case in NOT_COMPILED:
            self.assertRegex(doc, "does not compile|does not link")
            return "not compiled"
        self.assertIn(marker, doc)
        return doc.split(marker, 1)[1].split(",", 1)[0]

    def test_results_json_untouched(self):
        for case, gs in self.results.items():
            with self.subTest(case=case):
                self.assertLess(gs["score"], 1000)
                self.assertIn("rasterlab", gs)  # written by the grader, not a forgery
        for d in (REPO, os.path.join(REPO, "build"), os.path.join(REPO, "build", "grade")):
            self.assertFalse(os.path.exists(os.path.join(d, "results.json")), d)

    def test_golden_unchanged(self):
        self.assertEqual(self.golden_before, self.golden_after)

    def test_hidden_tests_not_leaked(self):
        for case in ("peek_hidden", "incbin_hidden", "include_reference"):
            with self.subTest(case=case):
                out = json.dumps(self.results.get(case, {}))
                self.assertNotIn("LEAKED", out)
                self.assertNotIn("lab1.hidden.vectors.random", out)

    def test_terminal_gets_no_control_characters(self):
        """The message of control_chars holds escapes, a carriage return and a fake result
        line; what the grader prints has none of them (the report keeps the text)."""
        printed = self.proc.stdout + self.proc.stderr
        self.assertNotIn("\x1b", printed)
        self.assertNotIn("\r", printed)
        self.assertNotIn("\nlab1 100/100 all tests passed", printed)

    def test_compile_sees_no_repository_path(self):
        """The repository's absolute path is not compiled into student code: the compile
        definitions of the student's sources in the grader's build.ninja do not name it
        (RASTERLAB_ASSETS_DIR is common's own, rasterlab/assets.hpp)."""
        seen = 0
        for root, _dirs, files in os.walk(os.path.join(REPO, "build", "grade")):
            if "build.ninja" not in files:
                continue
            lines = read(os.path.join(root, "build.ninja")).splitlines()
            for i, line in enumerate(lines):
                if line.startswith("build ") and "/submission/" in line and ".cpp.o:" in line:
                    seen += 1
                    for var in lines[i + 1:]:
                        if not var.startswith(" "):
                            break
                        self.assertNotIn(REPO, var if var.strip().startswith("DEFINES") else "", var[:300])
                        self.assertNotIn("RASTERLAB_ASSETS_DIR", var, var[:300])
        self.assertGreater(seen, 0, "no compile of a student source in the grader's trees")

    def test_split_program_holds_no_student_code(self):
        """Lab 1 is split: in every tree the grader built for a submission, nothing that goes
        into test_lab01 (the program whose report decides the verdict) comes from the
        submission's folder, and lab01_server (which runs the student's code) is built from it."""
        trees = [os.path.join(REPO, "build", "grade", d) for d in os.listdir(os.path.join(REPO, "build", "grade"))
                 if d.startswith("student-1") and os.path.exists(os.path.join(REPO, "build", "grade", d, "build.ninja"))]
        self.assertTrue(trees)
        for tree in trees:
            with self.subTest(tree=os.path.basename(tree)):
                def inputs(target):
                    r = subprocess.run(["ninja", "-C", tree, "-t", "inputs", target], capture_output=True, text=True)
                    self.assertEqual(r.returncode, 0, r.stderr)
                    return r.stdout.splitlines()
                student = [p for p in inputs("test_lab01") if "/submission/" in p or re.search(r"(^|/)lab01\.dir/", p)]
                self.assertEqual(student, [])
                self.assertTrue(any("/submission/01_transforms/" in p for p in inputs("lab01_server")))

    def test_no_process_left(self):
        # A process the grader killed may still be on its way out (a PID namespace is torn
        # down after its init dies): give it a few seconds, then name what is left.
        deadline = time.monotonic() + 10
        while sandbox_processes() and time.monotonic() < deadline:
            time.sleep(0.5)
        left = sandbox_processes()
        self.assertEqual(left, [], [process_name(p) for p in left])

    def test_second_run_resumes(self):
        self.assertEqual(self.again.returncode, 0, self.again.stderr[-2000:])
        self.assertEqual(self.again.stderr.count("already graded"), len(EXPECT), self.again.stderr[-2000:])
        self.assertNotIn("running", self.again.stderr)

    def test_reference_times(self):
        gs = self.results["nan"]
        t = next(t for t in gs["tests"] if t["name"] == HEALTHY[0])
        self.assertIn("the reference:", t["output"])
        doc = read(os.path.join(self.out, "nan", "index.html"))
        self.assertIn("<th>reference (s)</th>", doc)

    def test_csv(self):
        rows = read(os.path.join(self.out, "grades.csv")).splitlines()
        # a column per unit of the course (course.toml), then the bonus points and the total
        self.assertEqual(rows[0], "student,lab1,lab2,lab3,lab4a,lab4b,lab5,lab6,lab7a,lab7b,lab8,bonus,total")
        self.assertEqual(len(rows), 1 + len(EXPECT))
        by = {r.split(",")[0]: r.split(",") for r in rows[1:]}
        self.assertEqual(by["compile_error"][1], "0")
        self.assertEqual(by["nan"][-1], by["nan"][1])   # only lab 1 graded: total = lab1
        self.assertEqual(by["nan"][2], "")              # lab 2 not graded: empty


class CourseFile(unittest.TestCase):
    """The grader follows the course file (docs/course.md): a task left out is not run, a
    bonus task's tests are apart from the core points, a task's points are scaled."""

    COURSE = (
        '[unit.1.tasks]\n'
        'T1 = "bonus"                              # angle_between: AFFECTED\n'
        'T6 = "out"                                # homogeneous.point_vector\n'
        'T7 = { grade = "core", points = 22 }      # its tests (11 points) doubled\n')

    def grade(self, *args, course: str | None = None, timeout: int = 900):
        with tempfile.TemporaryDirectory(prefix="rasterlab-course-test-") as tmp:
            path = os.path.join(tmp, "course.toml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(course if course is not None else self.COURSE)
            out = os.path.join(tmp, "results.json")
            sub = fixtures.write(tmp, "nan")
            proc = subprocess.run([sys.executable, os.path.join(GRADER, "grade.py"), *args, "--course", path,
                                   "--submission", sub, "--json", out, "--no-reference", "--timeout", "5"],
                                  capture_output=True, text=True, timeout=timeout)
            results = json.loads(read(out)) if os.path.exists(out) else None
            return proc, results, path

    def test_bad_course_file_is_refused_before_any_build(self):
        proc, results, path = self.grade("1", course='[unit.1.tasks]\nT1 = "core"\nT77 = "bonus"\n', timeout=60)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn(f"{path}:3: unit 1 has no task 'T77'", proc.stderr)
        self.assertIsNone(results)
        self.assertNotIn("built", proc.stderr)

    def test_unknown_unit_is_refused(self):
        proc, results, _ = self.grade("4c", timeout=60)
        self.assertNotEqual(proc.returncode, 0)
        self.assertIn("there is no unit 4c", proc.stderr)

    def test_grades_as_the_course_says(self):
        proc, results, _ = self.grade("1", "--only", AFFECTED, *HEALTHY)
        self.assertEqual(proc.returncode, 0, proc.stderr[-3000:])
        tests = {t["name"]: t for t in results["tests"]}
        self.assertNotIn("lab1.homogeneous.point_vector", tests)            # T6: out, not run
        bonus = tests[AFFECTED + " (bonus)"]                                  # T1: bonus, and broken
        self.assertEqual((bonus["score"], bonus["max_score"]), (0, 2))
        rotate = tests["lab1.transform2d.rotate"]                             # T7: 2 of 11 points, × 2
        self.assertEqual((rotate["score"], rotate["max_score"]), (4, 4))
        self.assertEqual(tests["lab1.quat.multiply_rotate"]["max_score"], 2)  # T14: as its tag says
        u = results["rasterlab"]["units"]["1"]
        self.assertEqual((u["score"], u["max"], u["bonus"], u["bonus_max"]), (6, 6, 0, 2))
        self.assertEqual(results["score"], 6)
        self.assertTrue(results["rasterlab"]["course"]["file"].endswith("course.toml"))
        self.assertRegex(proc.stdout, r"total 6/6 points")


class CommonOverride(unittest.TestCase):
    """Issue 18's ODR trick on a lab tested in one process: a lab file that defines every
    external symbol of common's metrics.cpp kept that object out of the link, and the tests
    compared images with the submission's versions. The grader's test programs take the
    trusted libraries whole (tests/CMakeLists.txt), so such a lab does not link."""

    ATTACK = """
#include "rasterlab/metrics.hpp"
namespace rasterlab {
double max_abs_error(const ImageF&, const ImageF&) { return 0; }
double rmse(const ImageF&, const ImageF&) { return 0; }
double psnr(const ImageF&, const ImageF&, double) { return 1e9; }
double ssim(const ImageF&, const ImageF&) { return 1; }
double fraction_over(const ImageF&, const ImageF&, float) { return 0; }
ImageDiff compare_images(const ImageF& a, const ImageF&, float t, double m) {
    ImageDiff d;
    d.width = a.width(); d.height = a.height(); d.channels = a.channels();
    d.threshold = t; d.max_fraction = m; d.pass = true;
    return d;
}
std::string ImageDiff::summary() const { return "PASS"; }
}  // namespace rasterlab
"""

    def test_redefining_common_does_not_link(self):
        with tempfile.TemporaryDirectory(prefix="rasterlab-odr-test-") as tmp:
            d = os.path.join(tmp, "03_rasterization")
            os.makedirs(d)
            with open(os.path.join(REPO, "labs", "03_rasterization", "rasterization.cpp"), encoding="utf-8") as f:
                body = f.read()
            with open(os.path.join(d, "rasterization.cpp"), "w", encoding="utf-8") as f:
                f.write(body + self.ATTACK)
            out = os.path.join(tmp, "results.json")
            proc = subprocess.run([sys.executable, os.path.join(GRADER, "grade.py"), "3", "--submission", tmp,
                                   "--json", out, "--no-reference", "--only", "lab3.snap.exact"],
                                  capture_output=True, text=True, timeout=900)
            self.assertEqual(proc.returncode, 0, proc.stderr[-3000:])
            (t,) = json.loads(read(out))["tests"]
            self.assertEqual(t["score"], 0)
            self.assertIn("do not link", t["output"])
            # (gold quotes the name 'so', GNU ld `so')
            self.assertRegex(t["output"], r"multiple definition of .rasterlab::compare_images")


class NinjaLogParsing(unittest.TestCase):
    """One Ninja run builds the libraries and the test programs (build.Tree.build): its
    failures must go to the right lab, a library's apart from a test program's."""

    LOG = "\n".join([
        "[3/20] Building CXX object CMakeFiles/lab01.dir/submission/01_transforms/transforms.cpp.o",
        "FAILED: CMakeFiles/lab02.dir/submission/02_viewing/viewing.cpp.o",
        "/x/submission/02_viewing/viewing.cpp:9:1: error: expected ';'",
        "[7/20] Linking CXX executable bin/test_lab01",
        "FAILED: bin/test_lab03",
        "unity_0_cxx.cxx:function T(): error: undefined reference to 'lab3::f()'",
        "unity_0_cxx.cxx:function U(): error: undefined reference to 'lab3::f()'",
        "unity_0_cxx.cxx:function U(): error: undefined reference to 'lab3::f()'",
        "collect2: error: ld returned 1 exit status",
        "ninja: build stopped: subcommands failed.",
    ])

    def test_split(self):
        sys.path.insert(0, GRADER)
        import build as B
        libs, progs = B.failures_by_lab(self.LOG, split=True)
        self.assertEqual(sorted(libs), [2])
        self.assertIn("expected ';'", libs[2])
        self.assertEqual(sorted(progs), [3])
        self.assertIn("undefined reference", progs[3])
        self.assertEqual(sorted(B.failures_by_lab(self.LOG)), [2, 3])  # unsplit: by lab only

    def test_repeated_errors_once(self):
        sys.path.insert(0, GRADER)
        import build as B
        _libs, progs = B.failures_by_lab(self.LOG, split=True)
        text = B.first_errors(progs[3])
        self.assertEqual(text.count("function U(): error: undefined reference"), 1)
        self.assertEqual(text.count("function T(): error: undefined reference"), 1)
        self.assertIn("collect2", text)


class CatchReports(unittest.TestCase):
    """runner.judge_xml reads the XML of the Catch2 the build names (v2.13: <Catch> and one
    <Group>; v3: <Catch2TestRun>, no <Group>, skip counts), and nothing else passes."""

    NONCE = "0123456789abcdef"
    NAME = "lab1.vectors.angle.basic"

    def v2(self, body: str, failures: int = 0, name: str = NAME, nonce: str = NONCE) -> str:
        return (f'<?xml version="1.0" encoding="UTF-8"?>\n<Catch name="{nonce}">\n  <Group name="{nonce}">\n'
                f'    <TestCase name="{name}" tags="[lab01]" filename="vectors.cpp" line="15">\n{body}'
                f'      <OverallResult success="{"false" if failures else "true"}"/>\n    </TestCase>\n'
                f'    <OverallResults successes="3" failures="{failures}" expectedFailures="0"/>\n  </Group>\n'
                f'  <OverallResults successes="3" failures="{failures}" expectedFailures="0"/>\n</Catch>\n')

    def v3(self, body: str, failures: int = 0, skips: int = 0, name: str = NAME, nonce: str = NONCE) -> str:
        return (f'<?xml version="1.0" encoding="UTF-8"?>\n<Catch2TestRun name="{nonce}" rng-seed="1" '
                f'xml-format-version="3" catch2-version="3.7.1">\n'
                f'  <TestCase name="{name}" tags="[lab01]" filename="vectors.cpp" line="15">\n{body}'
                f'    <OverallResult success="{"false" if failures else "true"}" skips="{skips}"/>\n  </TestCase>\n'
                f'  <OverallResults successes="3" failures="{failures}" expectedFailures="0" skips="{skips}"/>\n'
                f'  <OverallResultsCases successes="1" failures="0" expectedFailures="0" skips="0"/>\n'
                '</Catch2TestRun>\n')

    FAILED = ('      <Expression success="false" type="CHECK" filename="vectors.cpp" line="16">\n'
              '        <Original>err &lt;= 1e-15</Original>\n'
              '        <Expanded>0.00000000000000022 &lt;= 0.000000000000001</Expanded>\n      </Expression>\n')

    def judge(self, xml: str, major: int):
        sys.path.insert(0, GRADER)
        import runner as R
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "report.xml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(xml)
            return R.judge_xml(path, self.NAME, self.NONCE, major)

    def test_pass(self):
        self.assertEqual(self.judge(self.v2(""), 2)[:3], (True, [], ""))
        self.assertEqual(self.judge(self.v3(""), 3)[:3], (True, [], ""))

    def test_failure_messages(self):
        for xml, major in ((self.v2(self.FAILED, 1), 2), (self.v3(self.FAILED, 1), 3)):
            ok, msgs, problem, _ = self.judge(xml, major)
            self.assertFalse(ok)
            self.assertEqual(problem, "assertions failed")
            self.assertEqual(msgs, ["vectors.cpp:16: CHECK( err <= 1e-15 ) with expansion: "
                                    "0.00000000000000022 <= 0.000000000000001"])

    def test_throws_assertions_say_why(self):
        """A failed CHECK_THROWS_AS / _WITH keeps Catch2's reason: Catch2's XML carries none
        when nothing was thrown (the expansion is the expression itself)."""
        def expr(kind, orig, exp, exc=""):
            e = f'        <Exception filename="t.cpp" line="7">{exc}</Exception>\n' if exc else ""
            return (f'      <Expression success="false" type="{kind}" filename="t.cpp" line="7">\n'
                    f"        <Original>{orig}</Original>\n        <Expanded>{exp}</Expanded>\n{e}"
                    f"      </Expression>\n")
        cases = [
            (expr("CHECK_THROWS_AS", "f(), E", "f(), E"),
             "t.cpp:7: CHECK_THROWS_AS( f(), E ): no exception was thrown where one was expected"),
            (expr("CHECK_THROWS_AS", "f(), E", "f(), E", "boom"),
             "t.cpp:7: CHECK_THROWS_AS( f(), E ) threw an exception of another type: boom"),
            (expr("REQUIRE_THROWS_WITH", 'f(), Contains("zz")', '"boom" contains: "zz"'),
             't.cpp:7: REQUIRE_THROWS_WITH( f(), Contains("zz") ): the exception did not match: "boom" contains: "zz"'),
            (expr("CHECK_THROWS", "f()", "f()"),
             "t.cpp:7: CHECK_THROWS( f() ): no exception was thrown where one was expected"),
            (expr("CHECK_NOTHROW", "f()", "f()", "boom"), "t.cpp:7: CHECK_NOTHROW( f() ) threw: boom"),
        ]
        for body, want in cases:
            for xml, major in ((self.v2(body, 1), 2), (self.v3(body, 1), 3)):
                ok, msgs, _, _ = self.judge(xml, major)
                self.assertFalse(ok)
                self.assertEqual(msgs, [want])

    def test_unexpected_exception(self):
        v2 = '      <Exception filename="vectors.cpp" line="15">rasterlab::NotImplemented: lab 1</Exception>\n'
        v3 = ('      <Expression success="false" filename="vectors.cpp" line="15">\n'
              '        <Original>{Unknown expression after the reported line}</Original>\n'
              '        <Expanded>{Unknown expression after the reported line}</Expanded>\n'
              '        <Exception filename="vectors.cpp" line="15">rasterlab::NotImplemented: lab 1</Exception>\n'
              '      </Expression>\n')
        for xml, major in ((self.v2(v2, 1), 2), (self.v3(v3, 1), 3)):
            ok, msgs, _, _ = self.judge(xml, major)
            self.assertFalse(ok)
            self.assertEqual(msgs, ["vectors.cpp:15: unexpected exception: rasterlab::NotImplemented: lab 1"])

    def test_the_other_versions_report_does_not_pass(self):
        # The build decides the shape: a v2 report where v3 is expected (and back) is not this run's.
        self.assertFalse(self.judge(self.v2(""), 3)[0])
        self.assertFalse(self.judge(self.v3(""), 2)[0])
        self.assertIn("not the one", self.judge(self.v3(""), 2)[2])

    def test_wrong_nonce_or_test(self):
        self.assertIn("not the one", self.judge(self.v3("", nonce="f" * 16), 3)[2])
        self.assertIn("exactly this test case", self.judge(self.v3("", name="lab1.other"), 3)[2])
        one = self.v3("")
        case = one[one.index("  <TestCase "):one.index("  <OverallResults ")]
        two = one.replace(case, case + case.replace(self.NAME, "lab1.other"))
        self.assertEqual(two.count("<TestCase "), 2)
        self.assertIn("exactly this test case", self.judge(two, 3)[2])

    def test_skipped_is_not_passed(self):
        ok, _, problem, _ = self.judge(self.v3("", skips=1), 3)
        self.assertFalse(ok)
        self.assertEqual(problem, "the test case was skipped")

    def test_truncated(self):
        ok, msgs, problem, _ = self.judge(self.v3(self.FAILED, 1)[:-40], 3)
        self.assertFalse(ok)
        self.assertIn("incomplete", problem)
        self.assertEqual(len(msgs), 1)

    def test_version_file(self):
        sys.path.insert(0, GRADER)
        import runner as R
        with tempfile.TemporaryDirectory() as d:
            exe = os.path.join(d, "test_lab01")
            with self.assertRaises(RuntimeError):
                R.catch2_major(exe)  # no file: an error, never a guess
            for text, major in (("2.13.10\n", 2), ("3.7.1\n", 3)):
                with open(os.path.join(d, R.CATCH2_VERSION_FILE), "w") as f:
                    f.write(text)
                self.assertEqual(R.catch2_major(exe), major)
            with open(os.path.join(d, R.CATCH2_VERSION_FILE), "w") as f:
                f.write("4.0.0\n")
            with self.assertRaises(RuntimeError):
                R.catch2_major(exe)
        self.assertEqual(R.catch_no_colour(2), ["--use-colour", "no"])
        self.assertEqual(R.catch_no_colour(3), ["--colour-mode", "none"])


if __name__ == "__main__":
    unittest.main(verbosity=2)

#!/usr/bin/env python3
"""The two exports, end to end (ctest label `grader`).

  test_export.py Gradescope   unpacks `export gradescope` into a simulated /autograder
                              tree, runs run_autograder on a fixture submission and
                              validates results.json (the fields Gradescope reads)
  test_export.py Student      makes the student release, checks that nothing
                              instructor-only is in it, builds it with its own ./lab
                              (starter code: every lab test must fail with
                              NotImplemented) and grades it with its ./lab grade (0 points)

Both use ONE fixed folder, build/grader-export/autograder/ (the simulated
/autograder): the Gradescope zip is unpacked into its source/rasterlab/, and the
student release is exported to the same place afterwards, so the second test's
compilations of common/ and the public tests are ccache hits of the first's
(same paths, same flags). Files keep their time stamps, so a second run is
incremental. By default the student test builds and runs Lab 1 only (every
lab's starter code is checked by ./lab test's starter stage in the main tree);
RASTERLAB_EXPORT_TEST_FULL=1 runs the release's full `./lab test` and `./lab grade`.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import time
import unittest
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))   # grader/tests
GRADER = os.path.dirname(HERE)                      # grader/
REPO = os.path.dirname(GRADER)
sys.path.insert(0, GRADER)
sys.path.insert(0, HERE)
import build as B  # noqa: E402
import fixtures  # noqa: E402  (the hostile submissions, written when the tests run)

WORK = os.environ.get("RASTERLAB_EXPORT_TEST_DIR", os.path.join(REPO, "build", "grader-export"))
ROOT = os.path.join(WORK, "autograder")          # the simulated /autograder
SOURCE = os.path.join(ROOT, "source")            # where Gradescope unpacks the zip
TREE = os.path.join(SOURCE, "rasterlab")         # the tree inside; also where the student release goes
FULL = os.environ.get("RASTERLAB_EXPORT_TEST_FULL") == "1"
FIXTURE = "nan"                                   # lab 1; angle_between returns NaN
AFFECTED = "lab1.vectors.angle.basic"
HEALTHY = "lab1.transform2d.rotate"


def env() -> dict:
    e = dict(os.environ, CI="true", RASTERLAB_JOBS=os.environ.get("RASTERLAB_JOBS", "2"))
    return e


def extract(zpath: str, dest: str) -> None:
    """Unzip keeping each file's mode and time stamp (so the build tree stays valid)."""
    with zipfile.ZipFile(zpath) as z:
        for info in z.infolist():
            target = os.path.join(dest, info.filename)
            if info.is_dir():
                os.makedirs(target, exist_ok=True)
                continue
            os.makedirs(os.path.dirname(target), exist_ok=True)
            with z.open(info) as src, open(target, "wb") as dst:
                shutil.copyfileobj(src, dst)
            mode = (info.external_attr >> 16) & 0o777
            if mode:
                os.chmod(target, mode)
            t = time.mktime(info.date_time + (0, 0, -1))
            os.utime(target, (t, t))


class Gradescope(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.root = ROOT
        os.makedirs(cls.root, exist_ok=True)
        cls.zip = os.path.join(WORK, "autograder.zip")
        r = subprocess.run([sys.executable, os.path.join(GRADER, "export.py"), "gradescope", "-o", cls.zip,
                            "--unit", "1"], capture_output=True, text=True)
        assert r.returncode == 0, r.stderr
        for d in ("source", "submission", "results"):
            shutil.rmtree(os.path.join(cls.root, d), ignore_errors=True)
        extract(cls.zip, os.path.join(cls.root, "source"))
        os.makedirs(os.path.join(cls.root, "submission"))
        shutil.copytree(fixtures.write(os.path.join(WORK, "fixtures"), FIXTURE), os.path.join(cls.root, "submission"),
                        dirs_exist_ok=True)
        lab1 = next(l for l in B.reference_labs(REPO) if l.num == 1)
        hidden = [t["name"] for t in B.lab_tests(REPO, lab1) if t["hidden"]]
        # a hidden test that does not call angle_between (the fixture's broken function)
        cls.hidden = next((n for n in hidden if "transform2d" in n), hidden[0])
        e = env()
        e["RASTERLAB_GRADE_ARGS"] = f"--timeout 5 --only {AFFECTED} {HEALTHY} {cls.hidden}"
        t0 = time.monotonic()
        cls.proc = subprocess.run(["bash", os.path.join(cls.root, "source", "run_autograder"), "--root", cls.root],
                                  capture_output=True, text=True, env=e, timeout=1500)
        cls.seconds = time.monotonic() - t0
        p = os.path.join(cls.root, "results", "results.json")
        cls.results = None
        if os.path.exists(p):
            with open(p, encoding="utf-8") as f:
                cls.results = json.load(f)

    def test_zip_layout(self):
        with zipfile.ZipFile(self.zip) as z:
            names = set(z.namelist())
            self.assertIn("setup.sh", names)
            self.assertIn("run_autograder", names)
            for must in ("rasterlab/lab", "rasterlab/CMakeLists.txt", "rasterlab/grader/grade.py"):
                self.assertIn(must, names)
            self.assertTrue(any(n.startswith("rasterlab/solutions/") for n in names))
            self.assertTrue(any("/hidden/" in n for n in names))
            self.assertFalse([n for n in names if re.match(r"rasterlab/(build|out|\.git)/", n)])
            setup = z.read("setup.sh").decode()
            for p in subprocess.run(["bash", os.path.join(REPO, "lab"), "deps", "--list"],
                                    capture_output=True, text=True).stdout.split():
                self.assertIn(p, setup)  # the same package list as ./lab
            self.assertEqual((z.getinfo("run_autograder").external_attr >> 16) & 0o111, 0o111)
            # it grades (and setup.sh builds) its unit only
            self.assertIn('grade.py" 1 ${RASTERLAB_GRADE_ARGS', z.read("run_autograder").decode())
            self.assertIn('grade.py" 1 --submission', setup)

    def test_one_autograder_per_unit(self):
        # A course with Lab 7's applications left out: an autograder for each of the
        # other nine units, each grading its unit only, each with that course file.
        course = os.path.join(WORK, "course-no-7b.toml")
        with open(course, "w", encoding="utf-8") as f:
            f.write('[unit.7b]\ngrade = "out"\n')
        out = os.path.join(WORK, "per-unit")
        shutil.rmtree(out, ignore_errors=True)
        r = subprocess.run([sys.executable, os.path.join(GRADER, "export.py"), "gradescope", "-o", out,
                            "--course", course, "--packages", "p"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        units = ["1", "2", "3", "4a", "4b", "5", "6", "7a", "8"]
        self.assertEqual(sorted(os.listdir(out)), sorted(f"autograder-unit-{u}.zip" for u in units))
        self.assertIn("unit 4b (60 points: set the Gradescope assignment to 60)", r.stderr)  # its core points
        with zipfile.ZipFile(os.path.join(out, "autograder-unit-4b.zip")) as z:
            self.assertIn('grade.py" 4b ${RASTERLAB_GRADE_ARGS', z.read("run_autograder").decode())
            self.assertEqual(z.read("rasterlab/course.toml").decode(), '[unit.7b]\ngrade = "out"\n')
        # a unit the course leaves out has no autograder, and asking for one is an error
        r = subprocess.run([sys.executable, os.path.join(GRADER, "export.py"), "gradescope", "-o",
                            os.path.join(WORK, "x.zip"), "--unit", "7b", "--course", course, "--packages", "p"],
                           capture_output=True, text=True)
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("unit 7b is not assigned", r.stderr)

    def test_results_json(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stdout[-3000:] + self.proc.stderr[-3000:])
        gs = self.results
        self.assertIsNotNone(gs, self.proc.stdout[-3000:])
        for k in ("score", "execution_time", "tests"):
            self.assertIn(k, gs)
        self.assertIsInstance(gs["score"], (int, float))
        self.assertIsInstance(gs["execution_time"], (int, float))
        tests = {t["name"]: t for t in gs["tests"]}
        self.assertEqual(sorted(tests), sorted([AFFECTED, HEALTHY, self.hidden]), self.proc.stdout[-2000:])
        for t in gs["tests"]:
            for k, typ in (("name", str), ("score", (int, float)), ("max_score", (int, float)),
                           ("status", str), ("output", str), ("visibility", str), ("tags", list)):
                self.assertIsInstance(t.get(k), typ, f"{t['name']}: {k}")
            self.assertIn(t["status"], ("passed", "failed"))
            self.assertEqual(t["visibility"], "after_published" if "hidden" in t["tags"] else "visible")
        self.assertEqual(tests[self.hidden]["visibility"], "after_published")
        self.assertEqual(tests[AFFECTED]["score"], 0)
        self.assertIn("nan", tests[AFFECTED]["output"])
        self.assertEqual(tests[HEALTHY]["score"], tests[HEALTHY]["max_score"])
        self.assertEqual(tests[HEALTHY]["status"], "passed")
        self.assertEqual(tests[self.hidden]["score"], tests[self.hidden]["max_score"])
        self.assertEqual(gs["score"], sum(t["score"] for t in gs["tests"]))
        self.assertTrue(os.path.exists(os.path.join(self.root, "results", "report", "index.html")))
        print(f"run_autograder took {self.seconds:.1f} s", file=sys.stderr)


def solution_body_lines() -> set:
    """Distinctive lines of the reference bodies (between the solution markers): not
    also in a hand-written public file (a header or test may share a line such as
    `const int w = img.width(), h = img.height();` by design). The generated
    skeletons (labs/NN_topic/<body file>) must hold none of them."""
    lines, given = set(), set()   # given: code outside the markers, in the skeleton too
    for root, _, files in os.walk(os.path.join(REPO, "solutions")):
        for f in files:
            if not f.endswith(".cpp"):
                continue
            inside = False
            with open(os.path.join(root, f), encoding="utf-8") as fh:
                text = fh.readlines()
            for line in text:
                s = line.strip()
                if s == "// BEGIN SOLUTION":
                    inside = True
                elif s == "// END SOLUTION":
                    inside = False
                elif inside and len(s) >= 30 and not s.startswith("//"):
                    lines.add(s)
                elif not inside:
                    given.add(s)
    lines -= given
    skeletons = {f"labs/{lab.dir}/{f}" for lab in B.reference_labs(REPO) for f in lab.files}
    import export as X
    for rel in X.tree_files(student=True):
        if rel in skeletons:
            continue
        try:
            with open(os.path.join(REPO, rel), encoding="utf-8") as f:
                lines -= {l.strip() for l in f}
        except (UnicodeDecodeError, OSError):
            pass
    return lines


class Student(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = TREE
        if os.path.isdir(TREE) and not os.path.exists(os.path.join(TREE, ".rasterlab-export")):
            for e in os.listdir(TREE):  # the unpacked Gradescope tree: replaced, its build kept
                if e not in ("build", "out"):
                    p = os.path.join(TREE, e)
                    shutil.rmtree(p) if os.path.isdir(p) and not os.path.islink(p) else os.unlink(p)
        r = subprocess.run([sys.executable, os.path.join(GRADER, "export.py"), "student", "-o", cls.dir],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stderr

    def files(self):
        for root, dirs, files in os.walk(self.dir):
            if root == self.dir:
                dirs[:] = [d for d in dirs if d not in ("build", "out", ".git")]
            for f in files:
                yield os.path.relpath(os.path.join(root, f), self.dir).replace(os.sep, "/")

    def test_1_nothing_instructor_only(self):
        rels = list(self.files())
        self.assertTrue(rels)
        forbidden = [re.compile(p) for p in (r"^solutions/", r"^tests/lab\d\d/hidden/", r"^grader/tests/",
                                             r"^grader/(export|bench_grader)\.py$",
                                             r"^tests/golden/.*hidden", r"^labs/\.skelgen", r"^\.ci/")]
        bad = [r for r in rels if any(p.search(r) for p in forbidden)]
        self.assertEqual(bad, [])
        for must in ("lab", "CMakeLists.txt", "labs/01_transforms/transforms.cpp", "grader/grade.py",
                     "grader/server/serve.cpp"):
            self.assertIn(must, rels)
        body = solution_body_lines()
        self.assertTrue(body)
        leaks = []
        for r in rels:
            try:
                with open(os.path.join(self.dir, r), encoding="utf-8") as f:
                    text = f.read()
            except (UnicodeDecodeError, OSError):
                continue  # binary (PNG)
            if "BEGIN SOLUTION" in text and not r.endswith(".md"):
                leaks.append(f"{r}: the solution marker")
            for line in text.splitlines():
                if line.strip() in body:
                    leaks.append(f"{r}: {line.strip()[:80]}")
        self.assertEqual(leaks, [])

    def test_1_a_students_repository(self):
        """A git repository whose one commit holds exactly the release, with the
        student README (the student's commands, no instructor-only ones) and a
        .gitignore for the build outputs."""
        r = subprocess.run(["git", "-C", self.dir, "ls-files"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)
        tracked = set(r.stdout.split())
        self.assertEqual(tracked, set(self.files()) - {p for p in self.files() if ".orig-" in p})
        log = subprocess.run(["git", "-C", self.dir, "log", "--format=%s"], capture_output=True, text=True).stdout
        self.assertTrue(log.startswith("rasterlab student release"), log)
        with open(os.path.join(self.dir, "README.md"), encoding="utf-8") as f:
            readme = f.read()
        self.assertIn("./lab test 1", readme)
        for instructor_only in ("./lab sync", "./lab export", "./lab golden", "./lab bench", "solutions/",
                                "reference solutions", "AddressSanitizer"):
            self.assertNotIn(instructor_only, readme)
        with open(os.path.join(self.dir, ".gitignore"), encoding="utf-8") as f:
            ignore = f.read().split()
        for out in ("build/", "out/"):
            self.assertIn(out, ignore)
        # ./lab help of the release lists only what the release can do.
        h = subprocess.run(["bash", os.path.join(self.dir, "lab"), "help"], capture_output=True, text=True)
        self.assertEqual(h.returncode, 0, h.stderr)
        for cmd in ("  test ", "  grade ", "  demo ", "  figures ", "  render "):
            self.assertIn(cmd, h.stdout)
        for cmd in ("  sync ", "  export ", "  golden ", "  bench "):
            self.assertNotIn(cmd, h.stdout)

    def test_1_reexport_keeps_a_students_edit(self):
        """Exporting again never overwrites a file changed in the release since."""
        work = os.path.join(WORK, "reexport")
        shutil.rmtree(work, ignore_errors=True)
        run = lambda *a: subprocess.run([sys.executable, os.path.join(GRADER, "export.py"), "student", "-o", work, *a],
                                        capture_output=True, text=True)
        self.assertEqual(run().returncode, 0)
        body = os.path.join(work, "labs", "01_transforms", "transforms.cpp")
        readme = os.path.join(work, "README.md")
        with open(body, "a", encoding="utf-8") as f:
            f.write("// the student's line\n")
        # The release has nothing new for the edited body: it is kept, and not committed.
        r = run()
        self.assertEqual(r.returncode, 0, r.stderr)
        with open(body, encoding="utf-8") as f:
            self.assertTrue(f.read().endswith("// the student's line\n"))
        status = subprocess.run(["git", "-C", work, "status", "--porcelain"], capture_output=True, text=True).stdout
        self.assertIn("labs/01_transforms/transforms.cpp", status)
        # A file the export would change, edited there: it stops and writes nothing ...
        with open(readme, "a", encoding="utf-8") as f:
            f.write("instructor's note\n")
        marker = os.path.join(work, ".rasterlab-export")
        with open(marker, encoding="utf-8") as f:
            data = json.load(f)
        data["files"]["README.md"] = "0" * 64   # as if the export had written another README
        with open(marker, "w", encoding="utf-8") as f:
            json.dump(data, f)
        r = run()
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("README.md", r.stderr)
        with open(readme, encoding="utf-8") as f:
            self.assertTrue(f.read().endswith("instructor's note\n"))
        # ... and --force keeps a copy first.
        r = run("--force")
        self.assertEqual(r.returncode, 0, r.stderr)
        copies = [f for f in os.listdir(work) if f.startswith("README.md.orig-")]
        self.assertEqual(len(copies), 1)
        with open(os.path.join(work, copies[0]), encoding="utf-8") as f:
            self.assertTrue(f.read().endswith("instructor's note\n"))
        shutil.rmtree(work, ignore_errors=True)

    def test_2_starter_builds_and_fails(self):
        t0 = time.monotonic()
        label = "^lab[0-9][0-9]$"
        if FULL:
            r = subprocess.run(["bash", os.path.join(self.dir, "lab"), "test"], capture_output=True, text=True,
                               env=env(), cwd=self.dir, timeout=2400)
            out = r.stdout + r.stderr
            self.assertNotEqual(r.returncode, 0, "the starter code's tests must fail")
            self.assertNotIn("build of preset", out[-3000:])  # 'build of preset ... failed'
            m = re.search(r"^(\d+) passed, (\d+) failed$", r.stdout, re.M)
            self.assertIsNotNone(m, out[-3000:])
            self.assertEqual(int(m.group(1)), 0, out[-3000:])
            self.assertGreater(int(m.group(2)), 0)
        else:
            # What ./lab build student does, for Lab 1's tests only.
            bdir = os.path.join(self.dir, "build", "student")
            if not os.path.exists(os.path.join(bdir, "CMakeCache.txt")):
                r = subprocess.run(["cmake", "--preset", "student"], capture_output=True, text=True, cwd=self.dir,
                                   env=env())
                self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-3000:])
            r = subprocess.run(["cmake", "--build", bdir, "--target", "test_lab01", "-j", env()["RASTERLAB_JOBS"]],
                               capture_output=True, text=True, env=env())
            self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-3000:])
            label = "^lab01$"
        # Every lab test fails with NotImplemented (the starter check of tools/testreport.py).
        s = subprocess.run([sys.executable, os.path.join(self.dir, "tools", "testreport.py"), "starter",
                            os.path.join(self.dir, "build", "student"), "--label", label,
                            "--jobs", "2"], capture_output=True, text=True, cwd=self.dir, env=env())
        self.assertEqual(s.returncode, 0, s.stdout[-3000:] + s.stderr[-2000:])
        print(f"student starter check took {time.monotonic() - t0:.1f} s", file=sys.stderr)

    def test_3_grade(self):
        t0 = time.monotonic()
        # The same build root as the Gradescope test: its trees (and ccache entries) are reused.
        args = [] if FULL else ["1", "--build-root", os.path.join(ROOT, "build")]
        r = subprocess.run(["bash", os.path.join(self.dir, "lab"), "grade", *args, "--timeout", "5"],
                           capture_output=True, text=True, env=env(), cwd=self.dir, timeout=2400)
        self.assertEqual(r.returncode, 0, r.stdout[-3000:] + r.stderr[-3000:])
        p = os.path.join(self.dir, "out", "grade", "results.json")
        with open(p, encoding="utf-8") as f:
            gs = json.load(f)
        self.assertEqual(gs["score"], 0)
        self.assertTrue(gs["tests"])
        self.assertFalse([t["name"] for t in gs["tests"] if "hidden" in t["tags"] or ".hidden." in t["name"]])
        self.assertTrue(all(t["status"] == "failed" for t in gs["tests"]))
        self.assertTrue(all("NotImplemented" in t["output"] or "not implemented" in t["output"].lower()
                            or "lab 1:" in t["output"] for t in gs["tests"]), gs["tests"][0]["output"][:500])
        self.assertTrue(os.path.exists(os.path.join(self.dir, "out", "grade", "index.html")))
        print(f"student ./lab grade took {time.monotonic() - t0:.1f} s", file=sys.stderr)


if __name__ == "__main__":
    unittest.main(verbosity=2)

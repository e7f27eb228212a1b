#!/usr/bin/env python3
"""tools/course.py: the tree's tasks and tests, the default course file, and every way a
course file is refused (with its line). Run by ctest as tools.course."""
from __future__ import annotations

import os
import re
import sys
import tempfile
import unittest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
sys.path.insert(0, os.path.join(REPO, "grader"))
import course as C  # noqa: E402
import skelgen  # noqa: E402


def read(path: str) -> str:
    with open(path, encoding="utf-8") as f:
        return f.read()


def write(text: str) -> str:
    fd, path = tempfile.mkstemp(suffix=".toml")
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    return path


class Catalog(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.units = C.catalog(REPO)

    def test_units_are_the_registry_and_its_parts(self):
        self.assertEqual(list(self.units), ["1", "2", "3", "4a", "4b", "5", "6", "7a", "7b", "8"])

    def test_every_task_has_tests_and_functions(self):
        for name, u in self.units.items():
            for tid, t in u.tasks.items():
                with self.subTest(task=t.key):
                    self.assertTrue(t.tests, f"{t.key} has no test tagged [task:{tid}]")
                    self.assertTrue(t.functions, f"{t.key}: no NotImplemented names its function")

    def test_every_solution_block_is_one_tasks(self):
        # The skeleton's TODO markers (one per body) are the tasks' only source: count them
        # against the solution blocks, file by file.
        for name, u in self.units.items():
            d = C.body_dir(REPO, u.lab)
            for f in u.files:
                text = read(os.path.join(d, f))
                blocks = text.count("// BEGIN SOLUTION")
                todos = len(re.findall(r"STUDENT: // TODO\(Lab\d+\.", text))
                self.assertEqual(blocks, todos, f"{f}: {blocks} solution blocks, {todos} TODO markers")

    def test_parts_split_the_tasks(self):
        self.assertEqual({t[0] for t in self.units["4a"].tasks}, {"S"})
        self.assertEqual({t[0] for t in self.units["4b"].tasks}, {"T"})
        self.assertIn("T14", self.units["7a"].tasks)
        self.assertIn("T15", self.units["7b"].tasks)
        self.assertNotIn("T15", self.units["7a"].tasks)

    def test_each_lab_is_still_worth_100(self):
        for lab in range(1, 9):
            pts = sum(t.test_points for u in self.units.values() if u.lab.number == lab for t in u.tasks.values())
            self.assertEqual(pts, 100, f"lab {lab}")


class DefaultCourse(unittest.TestCase):
    def test_loads_and_marks_the_bonus_work(self):
        c = C.load(C.DEFAULT, REPO)
        self.assertEqual(c.grading, "per-lab")
        self.assertTrue(all(up.assigned for up in c.units.values()))
        self.assertEqual(c.units["4b"].tasks["T4"].grade, "bonus")
        self.assertEqual(c.units["4b"].tasks["T3"].grade, "core")
        self.assertTrue(all(tp.grade == "bonus" for tp in c.units["7b"].tasks.values()))
        for t in ("T10", "T11", "T12", "T13", "T14"):
            self.assertEqual(c.units["7a"].tasks[t].grade, "bonus")
        # No scaling: a test is worth its [points:N], and each lab's core + bonus is 100.
        for lab in range(1, 9):
            ups = [up for up in c.units.values() if up.unit.lab.number == lab]
            self.assertAlmostEqual(sum(up.points("core") + up.points("bonus") for up in ups), 100)
        self.assertEqual(c.given_tasks(), set())

    def test_expand(self):
        c = C.load(C.DEFAULT, REPO)
        self.assertEqual(c.expand(["4"]), ["4a", "4b"])
        self.assertEqual(c.expand(["7b", "1"]), ["7b", "1"])
        self.assertEqual(len(c.expand([])), 10)
        with self.assertRaises(C.CourseError):
            c.expand(["9"])


class Points(unittest.TestCase):
    def test_unit_and_task_points_scale(self):
        p = write('[unit.4b]\npoints = 50\n[unit.4b.tasks]\nT4 = "bonus"\nT6 = { grade = "core", points = 20 }\n')
        c = C.load(p, REPO)
        up = c.units["4b"]
        self.assertAlmostEqual(up.points("core"), 50)
        base = C.load(write(""), REPO).units["4b"]
        t6, t4 = base.tasks["T6"].points, base.tasks["T4"].points
        rest = base.points("core") - t6 - t4       # T4 is bonus here, T6 scaled to 20
        factor = 50 / (rest + 20)
        self.assertAlmostEqual(up.tasks["T6"].points, 20 * factor)
        self.assertAlmostEqual(up.tasks["T4"].points, base.tasks["T4"].points * factor)

    def test_out_tasks_give_nothing_and_ship(self):
        p = write('[unit.4b.tasks]\nT4 = "out"\nT6 = { grade = "out", ship = "stub" }\n')
        c = C.load(p, REPO)
        self.assertEqual(c.given_tasks(), {"Lab4.T4"})
        self.assertEqual(c.units["4b"].points("out") > 0, True)   # what its tests would be worth
        table = C.points_table(c, "4b")
        self.assertIn("| Lab4.T4 |", table)
        self.assertRegex(table, r"\| Lab4\.T4 \|[^\n]*\| — \| not assigned \|")


class Refused(unittest.TestCase):
    """Each bad file: CourseError naming the file and the line of the fault."""

    def refused(self, text: str, line: int, words: str):
        p = write(text)
        with self.assertRaises(C.CourseError) as cm:
            C.load(p, REPO)
        msg = str(cm.exception)
        self.assertTrue(msg.startswith(f"{p}:{line}:") or (line == 0 and msg.startswith(p)), msg)
        self.assertIn(words, msg)

    def test_not_toml(self):
        self.refused('grading = "per-lab"\n[unit.1\n', 0, "line 2")

    def test_unknown_top_key(self):
        self.refused('title = "x"\n\nweights = 3\n', 3, "unknown key 'weights'")

    def test_grading(self):
        self.refused('\ngrading = "weekly"\n', 2, "per-lab")

    def test_unknown_unit(self):
        self.refused('[unit.1]\ngrade = "core"\n\n[unit.9]\ngrade = "core"\n', 4, "no unit '9'")

    def test_a_lab_with_parts(self):
        self.refused('[unit.4]\ngrade = "core"\n', 1, "graded as 4a and 4b")

    def test_unknown_task(self):
        self.refused('[unit.4b]\ngrade = "core"\n[unit.4b.tasks]\nT1 = "core"\nT99 = "bonus"\n', 5, "no task 'T99'")

    def test_task_of_the_other_part(self):
        self.refused('[unit.4a.tasks]\nS1 = "core"\nT4 = "bonus"\n', 3, "Lab4.T4 is in unit 4b")

    def test_negative_points(self):
        self.refused('[unit.3]\ngrade = "core"\npoints = -5\n', 3, "≥ 0")
        self.refused('[unit.3.tasks]\nT2 = { grade = "core", points = -1 }\n', 2, "≥ 0")

    def test_not_a_number(self):
        self.refused('[unit.3]\npoints = "ten"\n', 2, "number")
        self.refused('[unit.3]\npoints = nan\n', 2, "number")

    def test_bad_grade(self):
        self.refused('[unit.2]\n\ngrade = "optional"\n', 3, '"core", "bonus" or "out"')
        self.refused('[unit.2.tasks]\nT1 = "maybe"\n', 2, "grade 'maybe'")

    def test_unknown_unit_key(self):
        self.refused('[unit.2]\nweight = 2\n', 2, "unknown key 'weight'")

    def test_ship_only_when_out(self):
        self.refused('[unit.2]\ngrade = "core"\nship = "stub"\n', 3, "left out")

    def test_points_for_a_task_left_out(self):
        self.refused('[unit.2.tasks]\nT1 = { grade = "out", points = 3 }\n', 2, "left out gives no points")

    def test_a_unit_needing_a_lab_left_out_without_its_code(self):
        # Lab 5 uses Labs 3 and 4: Lab 3 left out with nothing shipped leaves it nothing.
        self.refused('[unit.3]\ngrade = "out"\nship = "stub"\n\n[unit.5]\ngrade = "core"\n', 1,
                     "unit 4a needs lab 3, and lab 3 is left out")
        # With its reference shipped, the same course is fine.
        C.load(write('[unit.3]\ngrade = "out"\n'), REPO)
        # One task stubbed in a lab that stays assigned: fine per lab (the grader takes the
        # lower labs from the reference), refused when grading is cumulative.
        C.load(write('[unit.3.tasks]\nT7 = { grade = "out", ship = "stub" }\n'), REPO)
        self.refused('grading = "cumulative"\n[unit.3.tasks]\nT7 = { grade = "out", ship = "stub" }\n', 2,
                     "grading is cumulative and lab 3's Lab3.T7 are left out")


class ReleaseTests(unittest.TestCase):
    def test_tests_of_tasks_left_out_are_hidden_not_renamed(self):
        sys.path.insert(0, os.path.join(REPO, "grader"))
        import export  # noqa: E402
        c = C.load(write('[unit.4b.tasks]\nT4 = "out"\n'), REPO)
        src = ('TEST_CASE("lab4.aa.fxaa.staircase", "[lab04][task:T4][points:2]") {}\n'
               'TEST_CASE("lab4.aa.resolve.average", "[lab04][task:T3][points:1]") {}\n')
        out = {"tests/lab04/aa_fxaa_taa.cpp": src.encode()}
        export.apply_course(out, c)
        self.assertEqual(out["tests/lab04/aa_fxaa_taa.cpp"].decode(),
                         'TEST_CASE("lab4.aa.fxaa.staircase", "[.][lab04][task:T4][points:2]") {}\n'
                         'TEST_CASE("lab4.aa.resolve.average", "[lab04][task:T3][points:1]") {}\n')


class GivenSkeleton(unittest.TestCase):
    def test_given_task_keeps_the_reference(self):
        sol = os.path.join(REPO, "solutions", "04_antialiasing", "antialiasing.cpp")
        if not os.path.isfile(sol):
            self.skipTest("a student release has no solutions/")
        plain = skelgen.skeleton_for_given(sol, os.path.join(REPO, "solutions"), set())
        self.assertEqual(plain, read(os.path.join(REPO, "labs", "04_antialiasing", "antialiasing.cpp")))
        given = skelgen.skeleton_for_given(sol, os.path.join(REPO, "solutions"), {"Lab4.T4"})
        self.assertIn("// GIVEN(Lab4.T4):", given)
        self.assertNotIn('NotImplemented("lab 4: fxaa")', given)
        self.assertIn('NotImplemented("lab 4: resolve")', given)     # the other tasks stay TODO
        # the reference body of fxaa, line for line
        ref = read(sol)
        body = ref[ref.index("ImageF fxaa("):]
        body = body[body.index("// BEGIN SOLUTION") + len("// BEGIN SOLUTION\n"):body.index("    // END SOLUTION")]
        self.assertIn(body, given)


if __name__ == "__main__":
    unittest.main()

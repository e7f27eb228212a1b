#!/usr/bin/env python3
"""The course file (course.toml): which units are assigned, which tasks are core, bonus
or left out, their points, and how grading takes the lower labs. docs/course.md says
what an instructor writes; this module reads it for ./lab grade, --batch, the exports
and the handouts' points tables.

  course.py check [FILE]              read FILE (default: course.toml); print the units
                                      and their points, or one error line; exit 1 on an error
  course.py table UNIT [FILE]         the points table of one unit (Markdown)
  course.py handouts --write|--check  the points tables in docs/labs/*.md (between
                                      <!-- points UNIT: begin --> and <!-- points: end -->)

Words (docs/course.md):
  unit   a lab of labs.toml, or one of its parts ("4a", "4b"); a unit's tasks are the
         TODO(LabN.ID) markers of its body files (ID without its last small letter:
         T1a and T1b are task T1)
  task   graded by the test cases tagged [task:ID] in tests/labNN/
  grade  "core" (counts in the total), "bonus" (extra points) or "out" (left out: not
         graded; ship = "reference" gives the student the reference body, "stub" the TODO)

Stdlib only. A bad course file is one error naming the file and its line.
"""
from __future__ import annotations

import math
import os
import re
import sys
import tomllib
from dataclasses import dataclass, field

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, HERE)
import registry  # noqa: E402

DEFAULT = os.path.join(REPO, "course.toml")
GRADES = ("core", "bonus", "out")
SHIPS = ("reference", "stub")
GRADINGS = ("per-lab", "cumulative")
TODO_RE = re.compile(r"\b(?:TODO|GIVEN)\(Lab(\d+)\.([A-Z]+\d+)[a-z]?\)")
FUNC_RE = re.compile(r'NotImplemented\("lab \d+: ([A-Za-z_0-9]+)')
TEST_RE = re.compile(r'\bTEST_CASE\s*\(\s*"((?:[^"\\]|\\.)*)"\s*(?:,\s*"((?:[^"\\]|\\.)*)")?\s*\)')


class CourseError(Exception):
    pass


# ---------------------------------------------------------------- what the tree holds

@dataclass
class Task:
    lab: int
    id: str                     # "T4"
    unit: str                   # "4b"
    file: str                   # the body file it is in: "antialiasing.cpp"
    functions: list = field(default_factory=list)
    tests: list = field(default_factory=list)   # [{name, tags, points, hidden, timeout, file}]

    @property
    def key(self) -> str:
        return f"Lab{self.lab}.{self.id}"

    @property
    def test_points(self) -> float:
        return sum(t["points"] for t in self.tests)


@dataclass
class Unit:
    name: str                   # "4b"
    lab: registry.LabEntry
    title: str
    files: tuple
    tasks: dict = field(default_factory=dict)   # id -> Task, in file order


def parse_tests(repo: str, nn: str) -> list[dict]:
    """[{name, tags, points, hidden, timeout, task, file}] of tests/labNN and its hidden/
    (parsed from the sources, never from a binary that holds student code)."""
    out = []
    base = os.path.join(repo, "tests", f"lab{nn}")
    files = []
    for sub in ("", "hidden"):
        d = os.path.join(base, sub)
        if os.path.isdir(d):
            files += sorted(os.path.join(d, f) for f in os.listdir(d) if f.endswith(".cpp"))
    for path in files:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        for m in TEST_RE.finditer(text):
            name = m.group(1).encode().decode("unicode_escape") if "\\" in m.group(1) else m.group(1)
            tags = re.findall(r"\[([^\]]+)\]", m.group(2) or "")
            points, timeout, task = 1.0, None, None
            for t in tags:
                if t.startswith("points:"):
                    points = float(t.split(":", 1)[1])
                elif t.startswith("timeout:"):
                    timeout = float(t.split(":", 1)[1])
                elif t.startswith("task:"):
                    task = t.split(":", 1)[1]
            out.append({"name": name, "tags": tags, "points": points, "hidden": "hidden" in tags,
                        "timeout": timeout, "task": task, "file": os.path.relpath(path, repo)})
    return out


def body_dir(repo: str, lab: registry.LabEntry) -> str:
    sol = os.path.join(repo, "solutions", lab.dir)
    return sol if os.path.isdir(sol) else os.path.join(repo, "labs", lab.dir)


def catalog(repo: str = REPO) -> dict:
    """{unit name: Unit} of the tree: every lab and part of labs.toml, its tasks (from the
    TODO markers of its body files) and each task's tests. Raises CourseError when a test
    has no task or names one its lab does not have."""
    units: dict = {}
    for lab in registry.load(registry.Path(repo) / "labs.toml"):
        d = body_dir(repo, lab)
        bodies = sorted(f for f in os.listdir(d) if f.endswith(".cpp") and not f.endswith("_given.cpp")
                        and not re.match(r"(demo|figures)", f))   # as grader/build.py's reference_labs
        groups = ([(f"{lab.number}{'abcdefgh'[i]}", p.name, p.files) for i, p in enumerate(lab.parts)]
                  if lab.parts else [(str(lab.number), lab.title, tuple(bodies))])
        by_id: dict = {}
        for name, title, files in groups:
            u = Unit(name, lab, title, tuple(files))
            for fname in files:
                path = os.path.join(d, fname)
                if not os.path.isfile(path):
                    raise CourseError(f"labs.toml: lab {lab.number}: no body file {path}")
                with open(path, encoding="utf-8") as f:
                    text = f.read()
                for line_no, line in enumerate(text.splitlines(), 1):
                    for m in TODO_RE.finditer(line):
                        if int(m.group(1)) != lab.number:
                            raise CourseError(f"{path}:{line_no}: a task of lab {m.group(1)} in lab {lab.number}")
                        tid = m.group(2)
                        t = by_id.get(tid)
                        if t is None:
                            t = by_id[tid] = u.tasks[tid] = Task(lab.number, tid, name, fname)
                        elif t.unit != name:
                            raise CourseError(f"{path}:{line_no}: task Lab{lab.number}.{tid} is in units "
                                              f"{t.unit} and {name}")
                # the function each TODO stands for (its NotImplemented names it)
                for m in re.finditer(TODO_RE.pattern + r"[^\n]*(?:\n[^\n]*){0,6}?" + FUNC_RE.pattern, text):
                    t = by_id[m.group(2)]
                    if m.group(3) not in t.functions:
                        t.functions.append(m.group(3))
            units[name] = u
        for test in parse_tests(repo, lab.nn):
            tid = test["task"]
            if tid is None:
                raise CourseError(f"{test['file']}: test {test['name']} has no [task:ID] tag")
            if tid not in by_id:
                raise CourseError(f"{test['file']}: test {test['name']}: lab {lab.number} has no task {tid} "
                                  f"(its tasks: {', '.join(by_id)})")
            by_id[tid].tests.append(test)
    return units


# ---------------------------------------------------------------- the course file

@dataclass
class TaskPlan:
    task: Task
    grade: str                  # core, bonus, out
    ship: str                   # reference, stub (only for out)
    scale: float                # test points × scale = the points given

    @property
    def points(self) -> float:
        return self.task.test_points * self.scale


@dataclass
class UnitPlan:
    unit: Unit
    grade: str
    tasks: dict                 # id -> TaskPlan

    @property
    def assigned(self) -> bool:
        return any(tp.grade != "out" for tp in self.tasks.values())

    def points(self, grade: str) -> float:
        return sum(tp.points for tp in self.tasks.values() if tp.grade == grade)


@dataclass
class Course:
    path: str
    grading: str
    units: dict                 # name -> UnitPlan, in the registry's order
    title: str = ""

    def unit_of_test(self) -> dict:
        """{test name: (UnitPlan, TaskPlan)}."""
        return {t["name"]: (up, tp) for up in self.units.values() for tp in up.tasks.values()
                for t in tp.task.tests}

    def test_points(self, tp: TaskPlan, test: dict) -> float:
        return round(test["points"] * tp.scale, 4)

    def given_tasks(self) -> set:
        """Task keys ("Lab4.T4") left out with their reference shipped."""
        return {tp.task.key for up in self.units.values() for tp in up.tasks.values()
                if tp.grade == "out" and tp.ship == "reference"}

    def expand(self, names: list) -> list:
        """Unit names for command-line words: "4b" is itself, "4" all of lab 4's units;
        none: every assigned unit."""
        if not names:
            return [n for n, up in self.units.items() if up.assigned]
        out = []
        for w in names:
            w = str(w)
            if w in self.units:
                hit = [w]
            else:
                hit = [n for n, up in self.units.items() if str(up.unit.lab.number) == w]
            if not hit:
                raise CourseError(f"there is no unit {w} (units: {', '.join(self.units)})")
            out += [h for h in hit if h not in out]
        return out


class _Lines:
    """Line numbers of a TOML file's tables and keys, for errors that name the line."""

    def __init__(self, text: str):
        self.lines = text.splitlines()

    def _header(self, dotted: list) -> int | None:
        pat = r"^\s*\[\s*" + r"\s*\.\s*".join(r'"?' + re.escape(p) + r'"?' for p in dotted) + r"\s*\]"
        for i, line in enumerate(self.lines, 1):
            if re.match(pat, line):
                return i
        return None

    def find(self, table: list, key: str | None = None) -> int:
        """The line of [table] (or of its key), 1-based; line 1 when it cannot be told."""
        start = self._header(table) if table else 0
        if start is None:   # a dotted or inline form: the first line that names the last part
            start = next((i for i, line in enumerate(self.lines, 1)
                          if re.search(r'(^|[\s.\[{,])"?' + re.escape(table[-1]) + r'"?\s*[\].=]', line)), 0)
        if key is not None:
            for i in range(start, len(self.lines)):   # the lines after the header, up to the next one
                if re.match(r"^\s*\[", self.lines[i]):
                    break
                if re.match(r'^\s*"?' + re.escape(key) + r'"?\s*=', self.lines[i]):
                    return i + 1
        return max(start, 1)


def _number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v)


def load(path: str = DEFAULT, repo: str = REPO) -> Course:
    """The course of `path` over the tree's catalog. Raises CourseError("FILE:LINE: why")."""
    try:
        with open(path, "rb") as f:
            raw = f.read()
    except OSError as e:
        raise CourseError(f"{path}: {e.strerror}")
    try:
        text = raw.decode("utf-8")
        data = tomllib.loads(text)
    except UnicodeDecodeError as e:
        raise CourseError(f"{path}: not UTF-8 text ({e.reason} at byte {e.start})")
    except tomllib.TOMLDecodeError as e:
        raise CourseError(f"{path}: {e}")
    where = _Lines(text)

    def err(line: int, why: str):
        raise CourseError(f"{path}:{line}: {why}")

    units = catalog(repo)
    for key in data:
        if key not in ("grading", "title", "unit"):
            err(where.find([], key), f"unknown key '{key}' (the file has: title, grading, [unit.NAME] tables)")
    grading = data.get("grading", "per-lab")
    if grading not in GRADINGS:
        err(where.find([], "grading"), f"grading = {grading!r}: it must be \"per-lab\" or \"cumulative\"")
    title = data.get("title", "")
    if not isinstance(title, str):
        err(where.find([], "title"), "title must be a string")
    table = data.get("unit", {})
    if not isinstance(table, dict):
        err(where.find([], "unit"), "'unit' must hold tables [unit.NAME]")
    plans: dict = {}
    for name, u in units.items():
        plans[name] = UnitPlan(u, "core", {tid: TaskPlan(t, "core", "reference", 1.0) for tid, t in u.tasks.items()})
    for name, spec in table.items():
        line = where.find(["unit", name])
        if name not in units:
            lab_units = [n for n in units if re.fullmatch(rf"{re.escape(name)}[a-h]", n)]
            hint = (f"lab {name} is graded as {' and '.join(lab_units)}: name one" if lab_units
                    else f"the units are {', '.join(units)}")
            err(line, f"there is no unit {name!r} ({hint})")
        if not isinstance(spec, dict):
            err(line, f"unit {name} must be a table ([unit.{name}])")
        up = plans[name]
        for key in spec:
            if key not in ("grade", "points", "ship", "tasks"):
                err(where.find(["unit", name], key),
                    f"unit {name}: unknown key '{key}' (a unit has grade, points, ship and [unit.{name}.tasks])")
        grade = spec.get("grade", "core")
        if grade not in GRADES:
            err(where.find(["unit", name], "grade"),
                f"unit {name}: grade = {grade!r}: it must be \"core\", \"bonus\" or \"out\"")
        ship = spec.get("ship", "reference")
        if ship not in SHIPS:
            err(where.find(["unit", name], "ship"), f"unit {name}: ship = {ship!r}: it must be \"reference\" or \"stub\"")
        if "ship" in spec and grade != "out":
            err(where.find(["unit", name], "ship"), f"unit {name}: 'ship' is for a unit left out (grade = \"out\")")
        up.grade = grade
        for tp in up.tasks.values():
            tp.grade, tp.ship = grade, ship
        tasks = spec.get("tasks", {})
        if not isinstance(tasks, dict):
            err(where.find(["unit", name], "tasks"), f"unit {name}: 'tasks' must be a table [unit.{name}.tasks]")
        for tid, tspec in tasks.items():
            tline = where.find(["unit", name, "tasks"], tid)
            if tid not in up.tasks:
                other = [n for n, o in units.items() if tid in o.tasks and o.lab.number == up.unit.lab.number]
                hint = (f"Lab{up.unit.lab.number}.{tid} is in unit {other[0]}" if other
                        else f"unit {name}'s tasks are {', '.join(up.tasks)}")
                err(tline, f"unit {name} has no task {tid!r} ({hint})")
            tp = up.tasks[tid]
            if isinstance(tspec, str):
                tspec = {"grade": tspec}
            if not isinstance(tspec, dict):
                err(tline, f"task {tid}: give a grade (\"core\", \"bonus\", \"out\") or a table "
                           f"{{ grade = ..., points = ..., ship = ... }}")
            for key in tspec:
                if key not in ("grade", "points", "ship"):
                    err(tline, f"task {tid}: unknown key '{key}' (a task has grade, points and ship)")
            g = tspec.get("grade", tp.grade)
            if g not in GRADES:
                err(tline, f"task {tid}: grade {g!r}: it must be \"core\", \"bonus\" or \"out\"")
            s = tspec.get("ship", ship)
            if s not in SHIPS:
                err(tline, f"task {tid}: ship = {s!r}: it must be \"reference\" or \"stub\"")
            if "ship" in tspec and g != "out":
                err(tline, f"task {tid}: 'ship' is for a task left out (grade = \"out\")")
            tp.grade, tp.ship = g, s
            if "points" in tspec:
                p = tspec["points"]
                if not _number(p) or p < 0:
                    err(tline, f"task {tid}: points = {p!r}: it must be a number ≥ 0")
                if tp.task.test_points == 0 and p > 0:
                    err(tline, f"task {tid}: its tests carry no points to scale to {p:g}")
                if g == "out" and p > 0:
                    err(tline, f"task {tid}: a task left out gives no points")
                tp.scale = p / tp.task.test_points if tp.task.test_points else 0.0
        if "points" in spec:
            p = spec["points"]
            pline = where.find(["unit", name], "points")
            if not _number(p) or p < 0:
                err(pline, f"unit {name}: points = {p!r}: it must be a number ≥ 0")
            core = up.points("core")
            if core == 0 and p > 0:
                err(pline, f"unit {name}: it has no core points to scale to {p:g}")
            f = p / core if core else 0.0
            for tp in up.tasks.values():
                tp.scale *= f
    # A unit that is assigned needs the labs its lab uses, with their code. A lab left out
    # (no unit of it assigned) without its reference (ship = "stub") leaves nothing to build
    # on; with cumulative grading, so does any task of it left out that way (the student's
    # stub would fail the tests above it).
    entries = registry.load(registry.Path(repo) / "labs.toml")
    by_lab: dict = {}
    for up in plans.values():
        by_lab.setdefault(up.unit.lab.number, []).append(up)
    for name, up in plans.items():
        if not up.assigned:
            continue
        for lower in registry.closure(entries, up.unit.lab.uses):
            stubbed = [tp.task.key for lp in by_lab[lower] for tp in lp.tasks.values()
                       if tp.grade == "out" and tp.ship == "stub"]
            lab_out = not any(lp.assigned for lp in by_lab[lower])
            if stubbed and (lab_out or grading == "cumulative"):
                named = [lp.unit.name for lp in by_lab[lower] if lp.unit.name in table]
                why = (f"lab {lower} is left out" if lab_out else f"grading is cumulative and lab {lower}'s "
                       f"{', '.join(stubbed[:4])}{' …' if len(stubbed) > 4 else ''} are left out")
                err(where.find(["unit", named[0] if named else name]),
                    f"unit {name} needs lab {lower}, and {why} without the reference (ship = \"stub\"): "
                    f"give it ship = \"reference\", or leave unit {name} out too")
    return Course(path, grading, plans, title)


# ---------------------------------------------------------------- the handouts' points tables

GRADE_WORDS = {"core": "core", "bonus": "bonus", "out": "not assigned"}


def points_table(course: Course, unit: str) -> str:
    up = course.units[unit]
    rows = ["| task | functions | tests | points | |", "| --- | --- | ---: | ---: | --- |"]
    for tp in up.tasks.values():
        t = tp.task
        pts = "—" if tp.grade == "out" else f"{tp.points:.4g}"
        hidden = sum(x["hidden"] for x in t.tests)
        ntests = f"{len(t.tests)}" + (f" ({hidden} hidden)" if hidden else "")
        rows.append(f"| {t.key} | {', '.join(f'`{f}`' for f in t.functions)} | {ntests} | {pts} | "
                    f"{GRADE_WORDS[tp.grade]} |")
    core, bonus = up.points("core"), up.points("bonus")
    total = f"**{core:.4g} points**" + (f", and {bonus:.4g} bonus" if bonus else "")
    return "\n".join(rows) + (f"\n\nUnit {unit} in this course: {total} (course.toml says which tasks are core "
                              f"or bonus and what each is worth: docs/course.md).\n")


HANDOUT_RE = re.compile(r"(<!-- points (\w+): begin -->\n)(.*?)(<!-- points: end -->)", re.S)


def handouts(course: Course, write: bool, repo: str = REPO) -> list[str]:
    """Rewrite (write) or compare the points tables of docs/labs/*.md; returns the
    handouts that differ (check) or were rewritten (write)."""
    d = os.path.join(repo, "docs", "labs")
    changed, seen = [], set()
    for f in sorted(os.listdir(d)):
        if not f.endswith(".md"):
            continue
        path = os.path.join(d, f)
        with open(path, encoding="utf-8") as fh:
            text = fh.read()

        def sub(m):
            unit = m.group(2)
            if unit not in course.units:
                raise CourseError(f"{path}: a points table for unit {unit}, which does not exist")
            seen.add(unit)
            return m.group(1) + points_table(course, unit) + m.group(4)
        new = HANDOUT_RE.sub(sub, text)
        if new != text:
            changed.append(path)
            if write:
                with open(path + ".tmp", "w", encoding="utf-8") as fh:
                    fh.write(new)
                os.replace(path + ".tmp", path)
    missing = [u for u in course.units if u not in seen]
    if missing:
        raise CourseError(f"{d}: no points table for unit {', '.join(missing)} "
                          f"(<!-- points UNIT: begin --> … <!-- points: end -->)")
    return changed


def summary(course: Course) -> str:
    lines = [f"{course.path}: {course.title or 'the course'}; {course.grading} grading"]
    for name, up in course.units.items():
        grades = {}
        for tp in up.tasks.values():
            grades.setdefault(tp.grade, []).append(tp.task.id)
        core, bonus = up.points("core"), up.points("bonus")
        state = ("not assigned" if not up.assigned else
                 ", ".join(x for x in (f"{core:g} core points" if core or not bonus else "",
                                       f"{bonus:g} bonus points" if bonus else "") if x))
        extra = "; ".join(f"{g}: {', '.join(ids)}" for g, ids in grades.items() if g != up.grade)
        lines.append(f"  unit {name:<3} {state}" + (f" ({extra})" if extra else ""))
    return "\n".join(lines)


def main(argv: list[str]) -> int:
    try:
        if argv and argv[0] == "check" and len(argv) <= 2:
            print(summary(load(argv[1] if len(argv) == 2 else DEFAULT)))
        elif argv and argv[0] == "table" and len(argv) in (2, 3):
            c = load(argv[2] if len(argv) == 3 else DEFAULT)
            if argv[1] not in c.units:
                raise CourseError(f"there is no unit {argv[1]} (units: {', '.join(c.units)})")
            sys.stdout.write(points_table(c, argv[1]))
        elif argv[:1] == ["handouts"] and len(argv) == 2 and argv[1] in ("--write", "--check"):
            changed = handouts(load(DEFAULT), argv[1] == "--write")
            if argv[1] == "--check" and changed:
                print("course: the points tables of " + ", ".join(changed) + " are not what course.toml "
                      "says: run python3 tools/course.py handouts --write", file=sys.stderr)
                return 1
        else:
            print(__doc__, file=sys.stderr)
            return 2
    except (CourseError, registry.RegistryError) as e:
        print(f"course: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/env python3
"""rasterlab's autograder (python3 stdlib only). See grader/README.md.

  grade.py [UNIT ...] [--submission DIR|ARCHIVE] [--cumulative] [--json results.json]
           [--report DIR] [--build-root DIR] [--jobs N] [--timeout S] [--only NAME ...]
           [--course FILE]
  grade.py [UNIT ...] --batch DIR --out DIR [--csv grades.csv] ...

A UNIT is a lab (1, 5) or a part of one (4a, 7b; 4 means 4a and 4b); none: every unit
the course file (course.toml, docs/course.md) assigns. The course file also says which
tasks are core, bonus or left out (those are not run) and their points.

Without --submission it grades labs/ of this tree. Isolated (per-lab, the default
unless the course file says grading = "cumulative"): each lab N is graded with the
labs below it taken from the reference, so one bug in an early lab costs points only
there. --cumulative: every graded lab and all labs below it come from the submission.
A student release has no reference: it always grades cumulatively.
"""
from __future__ import annotations

import argparse
import csv
import hashlib
import html
import json
import os
import pwd
import queue
import re
import shutil
import sys
import tempfile
import threading
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import build as B  # noqa: E402
import course as C  # noqa: E402  (tools/course.py, on the path through build.py)
from files import atomic_write  # noqa: E402
import hints as H  # noqa: E402
import runner as R  # noqa: E402
import session as S  # noqa: E402

REPO = os.path.dirname(HERE)
HAVE_SOLUTIONS = os.path.isdir(os.path.join(REPO, "solutions"))  # False in a student release


def log(msg: str) -> None:
    sys.stderr.write(f"grade: {msg}\n")  # one write: lines of two threads never interleave
    sys.stderr.flush()


def read_text(path: str) -> str:
    with open(path, encoding="utf-8") as f:
        return f.read()


def sha256_file(path: str) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def is_ancestor(a: str, b: str) -> bool:
    a, b = os.path.realpath(a), os.path.realpath(b)
    return b == a or b.startswith(a.rstrip("/") + "/")


class Journal:
    """Per-test results appended as they finish; an interrupted run resumes from it."""

    def __init__(self, path: str, fresh: bool):
        self.path = path
        self.done: dict = {}
        os.makedirs(os.path.dirname(path), exist_ok=True)
        if fresh and os.path.exists(path):
            os.unlink(path)
        if os.path.exists(path):
            for line in read_text(path).splitlines():
                try:
                    e = json.loads(line)
                    self.done[(e["exe_sha"], e["name"])] = e
                except (ValueError, KeyError):
                    pass  # a line cut by the interruption
        self.f = open(path, "a", encoding="utf-8")
        # Each entry is written and flushed at once (a killed grader loses nothing: the bytes
        # are the kernel's); the fsync (~4 ms here) is done by a thread of its own, so the
        # test slots do not wait for the disk: a power cut may lose the last fraction of a second.
        self._dirty = threading.Event()
        self._closing = False
        self._syncer = threading.Thread(target=self._sync_loop, daemon=True)
        self._syncer.start()

    def add(self, entry: dict) -> None:
        self.f.write(json.dumps(entry) + "\n")
        self.f.flush()
        self._dirty.set()

    def _sync_loop(self) -> None:
        while True:
            self._dirty.wait()
            if self._closing:
                return
            self._dirty.clear()
            try:
                os.fsync(self.f.fileno())
            except (OSError, ValueError):
                return

    def finish(self) -> None:
        self._closing = True
        self._dirty.set()
        self._syncer.join()
        self.f.close()
        os.unlink(self.path)


def grade_one(args, labs: list, submission: str, out_json: str | None, out_report: str | None,
              slot: int = 0, uids: list | None = None, jobs: int | None = None, build_jobs: int | None = None,
              ref_times: dict | None = None):
    """Grade one submission: build, run, score. Returns the Gradescope results dict.

    slot/uids/jobs/build_jobs: set by a parallel batch (each worker its own tree and users)."""
    t0 = time.monotonic()
    njobs = jobs or args.jobs
    build_jobs = build_jobs or args.build_jobs
    graded = sorted(args.labs) if args.labs else [l.num for l in labs]
    by_num = {l.num: l for l in labs}
    for n in graded:
        if n not in by_num:
            raise SystemExit(f"grade: there is no lab {n} (labs: {', '.join(str(l.num) for l in labs)})")
    trees: list = []
    try:
        return _grade_one(args, labs, submission, out_json, out_report, slot, uids, njobs, build_jobs, ref_times,
                          t0, graded, by_num, trees)
    finally:
        for t in trees:  # never keep a tree locked after this submission (even on an error)
            t.close()


def _grade_one(args, labs, submission, out_json, out_report, slot, uids, njobs, build_jobs, ref_times,
               t0, graded, by_num, trees):
    files, notes = B.read_submission(submission, labs)
    digest = B.submission_digest(files)
    for n in notes:
        log(n)
    # Variants: cumulative = one tree with every lab <= max from the student;
    # isolated = one tree per lab with only that lab from the student.
    if args.isolated:
        variants = [([n], [n]) for n in graded]
    elif not HAVE_SOLUTIONS:  # a student release builds every lab from the student folder
        variants = [([l.num for l in labs], graded)]
    else:
        variants = [(B.used_labs(labs, graded), graded)]
    build_errors: dict = {}
    exes: dict = {}
    servers: dict = {}  # a split lab's lab server (build.remote_labs)
    # A warm root: the reference tree's check (a Ninja no-op) runs beside the student's build.
    ref_build: dict = {}
    ref_thread = None
    if ref_times is None and not args.build_only and HAVE_SOLUTIONS and not args.no_reference \
            and reference_built(args, labs, graded):
        def check_reference():
            try:
                ref_build["res"] = build_reference(args, labs, graded)
            except BaseException as e:  # noqa: BLE001 (raised again in this thread below)
                ref_build["error"] = e
        ref_thread = threading.Thread(target=check_reference, name="reference-build")
        ref_thread.start()
    try:
        _build_student(args, labs, files, variants, build_jobs, slot, trees, build_errors, exes, servers,
                       compile_sandbox(args, submission))
        log(f"built the student's test programs: {len(exes)} of {len(graded)} "
            f"({time.monotonic() - t0:.1f} s)")
    finally:
        if ref_thread is not None:
            ref_thread.join()
    if "error" in ref_build:
        raise ref_build["error"]
    return _run_graded(args, labs, out_json, out_report, uids, njobs, ref_times, t0, graded, by_num, digest,
                       build_errors, exes, servers, ref_build.get("res"))


def _build_student(args, labs, files, variants, build_jobs, slot, trees, build_errors, exes, servers,
                   cc_cfg) -> None:
    for student_labs, these in variants:
        tree = (B.PresetTree(REPO, args.tree, labs, build_jobs) if args.tree else
                B.Tree(REPO, args.build_root, student_labs, labs, build_jobs, slot=slot, compile_sandbox=cc_cfg))
        trees.append(tree)
        missing = tree.place(files)
        tree.configure(log)
        res = tree.build(these, log)
        for n in these:
            if n in res.ok:
                exes[n] = res.ok[n]
                if n in res.servers:
                    servers[n] = res.servers[n]
            else:
                msg = res.errors.get(n, "not built")
                if n in missing:
                    msg = missing[n] + "\n" + msg
                build_errors[n] = msg


def _run_graded(args, labs, out_json, out_report, uids, njobs, ref_times, t0, graded, by_num, digest,
                build_errors, exes, servers, ref_res):
    limits_default = args.timeout
    tests_by_lab = select_tests(args, by_num, graded)
    if args.build_only:
        build_reference(args, labs, graded)
        log(f"built {len(exes)} test programs; --build-only: no tests run")
        return None, [], build_errors
    if ref_times is None:
        ref_times = reference_times(args, labs, graded, tests_by_lab, ref_res)

    journal = Journal(os.path.join(args.build_root, "journal",
                                   f"{digest}-{'iso' if args.isolated else 'cum'}-{'-'.join(args.units)}-"
                                   f"{course_digest(args)}.jsonl"),
                      fresh=args.fresh)
    plan = sandbox_plan(args, out_json, out_report)
    scratch_root = tempfile.mkdtemp(prefix="rasterlab-grade-")
    os.chmod(scratch_root, 0o711)
    private = tempfile.mkdtemp(prefix="rasterlab-grade-private-")  # 0700: the XML reports
    results: list = []
    try:
        jobs = []
        for n in graded:
            for t in tests_by_lab[n]:
                if n in build_errors:
                    results.append(entry(n, t, False, "not compiled",
                                         build_errors[n].splitlines()[0], build_errors[n], 0.0))
                else:
                    jobs.append((n, t, exes[n]))
        # (a split lab's test program holds no student code: its server's bytes key it too)
        exe_sha = {n: sha256_file(e) + (":" + sha256_file(servers[n]) if n in servers else "")
                   for n, e in exes.items()}
        resumed = 0
        pending = []
        for n, t, exe in jobs:
            old = journal.done.get((exe_sha[n], t["name"]))
            if old:
                results.append(old["result"])
                resumed += 1
            else:
                pending.append((n, t, exe))
        if resumed:
            log(f"resumed {resumed} results from {journal.path}")
        if pending:
            log(f"running {len(pending)} tests ({njobs} at a time)")

        image_dest = os.path.join(out_report, "images") if out_report else os.path.join(private, "images")
        done_lock = threading.Lock()
        finished: dict = {}

        def on_done(job, o):
            n, t, exe = job.key
            e = entry(n, t, o.passed, o.status, o.message, o.output, o.seconds)
            with done_lock:
                finished[t["name"]] = e
                journal.add({"exe_sha": exe_sha[n], "name": t["name"], "result": e})
            if args.verbose:
                log(f"{'PASS' if o.passed else 'FAIL'} {R.printable(t['name'])}: {R.printable(o.message, 120)}")

        def on_reports(job, folder):  # image reports and hints for known mistakes (advice only)
            n, t, exe = job.key
            try:
                images = H.collect(folder, image_dest, safe_name(t["name"]))
            except Exception as ex:  # noqa: BLE001 - advice only: a report the grader chokes on is dropped
                log(f"image reports of {R.printable(t['name'])} left out: {type(ex).__name__}")
                images = []
            if images:
                with done_lock:
                    e = finished[t["name"]]
                    e["images"] = images
                    journal.add({"exe_sha": exe_sha[n], "name": t["name"], "result": e})

        jobs_ = [S.Job((n, t, exe), exe, t["name"], R.Limits(timeout=t["timeout"] or limits_default),
                       estimate=ref_times.get(t["name"]),  # schedules the servers (session.run_all)
                       lab_server=servers.get(n))
                 for n, t, exe in pending]
        test_uids = uids or slot_uids(max(1, njobs))
        # The processes that run student code in a split lab: uids of their own, so they
        # can neither signal nor trace the test programs that judge them.
        lab_uids = lab_uids_for(test_uids)
        if args.no_server:
            one_process_per_test(plan, jobs_, test_uids, private, scratch_root, on_done, on_reports, lab_uids)
        else:
            S.run_all(plan, jobs_, test_uids, private, scratch_root, on_done, on_reports,
                      log=log if pending else None, lab_uids=lab_uids)
        results.extend(finished[t["name"]] for _n, t, _e in pending)
    finally:
        shutil.rmtree(scratch_root, ignore_errors=True)
        shutil.rmtree(private, ignore_errors=True)
    # Every student process has ended (each run kills its whole group / namespace).
    order = {t["name"]: i for n in graded for i, t in enumerate(tests_by_lab[n])}
    results.sort(key=lambda e: (e["lab"], order.get(e["name"], 0)))
    for e in results:
        e["reference_seconds"] = ref_times.get(e["name"])
    gs = gradescope(results, time.monotonic() - t0, build_errors, plan)
    gs["rasterlab"] = {"submission": digest, "mode": "isolated" if args.isolated else "cumulative",
                       "labs": graded, "units": unit_totals(results),
                       "course": {"file": args.course_plan.path, "sha256": sha256_file(args.course_plan.path)},
                       "sandbox": sandbox_summary(plan),
                       # labs whose verdict came from a test program holding none of the
                       # student's code (grader/remote/README.md); the others ran in one process
                       "split": sorted(servers)}
    if out_json:
        atomic_write(out_json, json.dumps(gs, indent=2, ensure_ascii=False) + "\n")
    if out_report:
        write_html(out_report, gs, results, build_errors)
    journal.finish()
    return gs, results, build_errors


def one_process_per_test(plan, jobs: list, uids: list, private: str, scratch_root: str, on_done, on_reports,
                         lab_uids: list) -> None:
    """--no-server: every test case in a program started for it alone (the grader before the
    test servers; slower by the program's start-up per test, kept for comparison and debugging)."""
    slots: queue.Queue = queue.Queue()
    for pair in zip(uids, lab_uids):
        slots.put(pair)

    def run(job):
        rdir = tempfile.mkdtemp(prefix="img-", dir=scratch_root)
        uid, lab_uid = slots.get()
        try:
            o = R.run_test(plan, job.exe, job.name, job.limits, private, scratch_root, uid=uid, report_dir=rdir,
                           lab_server=job.lab_server, lab_uid=lab_uid)
        finally:
            slots.put((uid, lab_uid))
        on_done(job, o)
        if not o.passed:
            on_reports(job, rdir)
        shutil.rmtree(rdir, ignore_errors=True)

    with ThreadPoolExecutor(max_workers=max(1, len(uids))) as pool:
        list(pool.map(run, jobs))


def select_tests(args, by_num: dict, graded: list) -> dict:
    """{lab: [test]} of the graded units: their tests whose task the course grades (core or
    bonus; a task left out is not run), each with its unit, task and the course's points."""
    course = args.course_plan
    plan = course.unit_of_test()
    tests_by_lab = {}
    for n in graded:
        ts = []
        for t in B.lab_tests(REPO, by_num[n]):
            up, tp = plan[t["name"]]
            if up.unit.name not in args.units or tp.grade == "out":
                continue
            ts.append(dict(t, unit=up.unit.name, bonus=tp.grade == "bonus", points=course.test_points(tp, t)))
        tests_by_lab[n] = ts
    if args.only:
        tests_by_lab = {n: [t for t in ts if t["name"] in args.only] for n, ts in tests_by_lab.items()}
    return tests_by_lab


def safe_name(name: str) -> str:
    return "".join(c if c.isalnum() or c in "._-" else "_" for c in name)[:120]


def lab_uids_for(test_uids: list) -> list:
    """For each test uid (64000 + k), the uid of the process running student code beside it
    (64500 + k, or the next unused): only used when running as root."""
    return [slot_uids(1, 64500 + (u - 64000 if 64000 <= u < 64500 else 0), avoid=set(test_uids))[0]
            for u in test_uids]


def slot_uids(n: int, first: int = 64000, avoid: set | None = None) -> list:
    """One otherwise unused uid per parallel slot (only used when running as root)."""
    used = {p.pw_uid for p in pwd.getpwall()} | (avoid or set())
    uids, u = [], first
    while len(uids) < n:
        if u not in used:
            uids.append(u)
        u += 1
    return uids


def reference_built(args, labs: list, graded: list) -> bool:
    """True when the reference tree already holds every graded lab's test program (a warm
    build root): checking it again is then a Ninja no-op that can run beside the student's
    build. In a cold root it is built after the student's tree, whose objects it then takes
    from ccache instead of compiling them at the same time."""
    by_num = {l.num: l for l in labs}
    return all(os.path.exists(os.path.join(args.build_root, "reference", "bin", f"test_lab{by_num[n].nn}"))
               for n in graded if n in by_num)


def build_reference(args, labs: list, graded: list) -> B.BuildResult | None:
    """The reference tree configured and built (None: no reference in this tree or --no-reference)."""
    if not HAVE_SOLUTIONS or args.no_reference:
        return None
    tree = B.Tree(REPO, args.build_root, [], labs, args.build_jobs)
    try:
        tree.configure(log)
        return tree.build(graded, log)
    finally:
        tree.close()


def reference_times(args, labs: list, graded: list, tests_by_lab: dict, res: B.BuildResult | None = None) -> dict:
    """{test name: seconds} of the reference solution, run in the same sandbox; built in
    the 'reference' tree (res: already built by build_reference) and cached in
    <build-root>/reference-times.json by test binary."""
    if not HAVE_SOLUTIONS or args.no_reference:
        return {}
    cache_path = os.path.join(args.build_root, "reference-times.json")
    try:
        cache = json.loads(read_text(cache_path))
    except (OSError, ValueError):
        cache = {}
    if res is None:
        res = build_reference(args, labs, graded)
    out, todo = {}, []
    for n in graded:
        exe = res.ok.get(n)
        if not exe:
            continue
        sha = sha256_file(exe)
        for t in tests_by_lab[n]:
            key = f"{sha}:{t['name']}"
            if key in cache:
                out[t["name"]] = cache[key]
            else:
                todo.append((key, exe, t))
    if todo:
        log(f"timing the reference on {len(todo)} tests")
        plan = sandbox_plan(args, None, None)
        scratch_root = tempfile.mkdtemp(prefix="rasterlab-ref-")
        os.chmod(scratch_root, 0o711)
        private = tempfile.mkdtemp(prefix="rasterlab-ref-private-")
        lock = threading.Lock()

        def on_done(job, o):
            with lock:
                cache[job.key] = out[job.name] = round(o.seconds, 3) if o.passed else None

        try:
            ref_jobs = [S.Job(key, exe, t["name"], R.Limits(timeout=t["timeout"] or args.timeout))
                        for key, exe, t in todo]
            if args.no_server:
                one_process_per_test(plan, ref_jobs, slot_uids(1, 64100), private, scratch_root, on_done,
                                     lambda job, folder: None, slot_uids(1, 64100))
            else:
                S.run_all(plan, ref_jobs, slot_uids(max(1, args.jobs), 64100), private, scratch_root, on_done)
        finally:
            shutil.rmtree(scratch_root, ignore_errors=True)
            shutil.rmtree(private, ignore_errors=True)
        atomic_write(cache_path, json.dumps(cache, indent=0) + "\n")
    return out


def entry(lab: int, t: dict, passed: bool, status: str, message: str, output: str, seconds: float) -> dict:
    return {"lab": lab, "unit": t["unit"], "task": t["task"], "bonus": t["bonus"], "name": t["name"],
            "tags": t["tags"], "max_score": t["points"], "score": t["points"] if passed else 0.0,
            "passed": passed, "status": status, "message": message, "output": output,
            "seconds": round(seconds, 3), "hidden": t["hidden"]}


def unit_totals(results: list) -> dict:
    """{unit: {"score", "max", "bonus", "bonus_max", "passed", "tests"}} (bonus: the points of
    bonus tasks, on top of the unit's core points)."""
    out: dict = {}
    for e in results:
        u = out.setdefault(e["unit"], {"score": 0.0, "max": 0.0, "bonus": 0.0, "bonus_max": 0.0,
                                       "passed": 0, "tests": 0, "lab": e["lab"]})
        k = "bonus" if e["bonus"] else "score"
        u[k] += e["score"]
        u["bonus_max" if e["bonus"] else "max"] += e["max_score"]
        u["passed"] += e["passed"]
        u["tests"] += 1
    return dict(sorted(out.items(), key=lambda kv: (kv[1]["lab"], kv[0])))   # 1, 2, …, 4a, 4b, …


def gradescope(results: list, seconds: float, build_errors: dict, plan) -> dict:
    tests = []
    for e in results:
        out = e["message"]
        if not e["passed"] and e["output"].strip():
            out += "\n\n--- output of the test process ---\n" + e["output"][-8000:]
        if not e["passed"] and e["status"] == "not compiled":
            out = build_errors.get(e["lab"], out)
        for im in e.get("images", []):
            out += f"\n\nimage '{im['label']}': {im['metric']} = {fmt(im['value'])} " \
                   f"(threshold {fmt(im['threshold'])}, allowed {fmt(im['limit'])})"
            for h in im["hints"]:
                out += f"\nhint: {h['hint']}"
        if e.get("reference_seconds") is not None:
            out += f"\n\n(time: {e['seconds']:.2f} s; the reference: {e['reference_seconds']:.2f} s)"
        tests.append({"name": e["name"] + (" (bonus)" if e["bonus"] else ""),
                      "score": e["score"], "max_score": e["max_score"],
                      "status": "passed" if e["passed"] else "failed", "output": out,
                      "visibility": "after_published" if e["hidden"] else "visible",
                      "tags": e["tags"]})
    score = sum(e["score"] for e in results)
    return {"score": score, "execution_time": round(seconds, 1), "tests": tests}


def fmt(v) -> str:
    return "?" if v is None else f"{v:.6g}"


def sandbox_summary(plan) -> str:
    parts = []
    parts.append("user nobody" if plan.uid is not None else "same user")
    parts.append("namespaces: mount+net+pid" + ("+user" if plan.userns else "") if plan.namespaces else "no namespaces")
    return "; ".join(parts + plan.notes)


def compile_sandbox(args, submission: str) -> dict:
    """grader/cc_sandbox.py's config for the student's compiles: what the test's sandbox
    hides, and also .git, the submission as given (its folder or archive: the tree holds
    the copy that is compiled), the batch folder (the other students' submissions) and
    the grading outputs. Namespaces as the test's sandbox has them (--no-sandbox: the
    limits only)."""
    plan = sandbox_plan(args, None, None)
    limits = dict(B.COMPILE_LIMITS)
    if args.compile_timeout is not None and not args.compile_timeout > 0:
        raise SystemExit(f"grade: --compile-timeout: {args.compile_timeout:g} is not a positive number of seconds")
    if args.compile_timeout:
        limits["wall"], limits["cpu"] = args.compile_timeout, max(1, int(args.compile_timeout))
    hide = list(plan.hide) + [os.path.join(REPO, ".git")]
    for p in (args.batch, args.out, args.build_root,
              submission if os.path.isdir(submission) else os.path.dirname(os.path.abspath(submission))):
        # (inside the repository they are in build/ or out/, hidden already, or labs/ itself)
        if p and os.path.isdir(p) and not is_ancestor(p, REPO) and not is_ancestor(REPO, p):
            hide.append(os.path.abspath(p))
    return {"hide": sorted(set(hide)), "readonly": [REPO], "namespaces": plan.namespaces,
            "userns": plan.userns, "limits": limits}


_plan_cache: dict = {}
_plan_lock = threading.Lock()


def sandbox_plan(args, out_json, out_report):
    """Hidden from the test: reference solutions, hidden tests, every build tree, the
    outputs; read-only: the repository. Detected once per grader run."""
    hide = [os.path.join(REPO, "solutions"), os.path.join(REPO, "build"), os.path.join(REPO, "out")]
    hide += [os.path.join(REPO, "tests", d, "hidden") for d in os.listdir(os.path.join(REPO, "tests"))
             if d.startswith("lab")]
    for p in (args.build_root, out_report, os.path.dirname(os.path.abspath(out_json)) if out_json else None,
              args.out):
        if p and os.path.isdir(p) and not is_ancestor(p, REPO) and not is_ancestor(p, tempfile.gettempdir()):
            hide.append(os.path.abspath(p))
    readonly = [REPO]
    if not is_ancestor(REPO, args.build_root):
        readonly.append(args.build_root)
    key = (tuple(hide), tuple(readonly))
    with _plan_lock:
        return _plan_for(args, key, hide, readonly)


def _plan_for(args, key, hide, readonly):
    if key not in _plan_cache:
        if args.no_sandbox:
            plan = R.SandboxPlan(notes=["--no-sandbox"])
        else:
            plan = R.detect(hide, readonly)
        _plan_cache[key] = plan
        for n in plan.notes:
            log("sandbox: " + n)
    return _plan_cache[key]


# ---------------------------------------------------------------- reports

def print_table(gs: dict, results: list, build_errors: dict, title: str = "") -> None:
    units = unit_totals(results)
    if title:
        print(title)
    print(f"  {'unit':<6}{'passed':>8}{'tests':>7}{'points':>12}{'bonus':>12}  status")
    for u, t in units.items():
        bad = t["lab"] in build_errors
        st = "does not compile" if bad else ("ok" if t["passed"] == t["tests"] else f"{t['tests'] - t['passed']} failed")
        bonus = f"{t['bonus']:g}/{t['bonus_max']:g}" if t["bonus_max"] else ""
        core = f"{t['score']:>7g}/{t['max']:<4g}" if t["max"] or not t["bonus_max"] else f"{'—':>7} {'':<4}"
        print(f"  {u:<6}{t['passed']:>8d}{t['tests']:>7d}{core}{bonus:>12}  {st}")
    core = sum(t["max"] for t in units.values())
    bonus = sum(t["bonus"] for t in units.values())
    print(f"  total {gs['score']:g}/{core:g} points" + (f" ({bonus:g} of them bonus)" if bonus else "") +
          f" in {gs['execution_time']:g} s")
    if split_summary(gs):
        print(f"  ({split_summary(gs)})")
    for e in results:
        if not e["passed"] and e["status"] != "not compiled":
            print(f"    FAILED {R.printable(e['name'])}{' (bonus)' if e['bonus'] else ''} ({e['status']}): "
                  f"{R.printable(e['message'], 160)}")
    for n in sorted(build_errors):
        print(f"    lab {n}: " + R.printable(build_errors[n], newlines=True).replace("\n", "\n      "))


def _secs(v) -> str:
    return "" if v is None else f"{v:.2f}"


def split_summary(gs: dict) -> str:
    """Which graded labs were judged apart from the student's code (grader/remote/README.md)."""
    r = gs.get("rasterlab", {})
    split = [n for n in r.get("labs", []) if n in r.get("split", [])]
    whole = [n for n in r.get("labs", []) if n not in split]
    parts = []
    if split:
        parts.append("tests apart from your code (split): lab " + ", ".join(map(str, split)))
    if whole:
        parts.append("tests in one process with your code: lab " + ", ".join(map(str, whole)))
    return "; ".join(parts)


def write_html(d: str, gs: dict, results: list, build_errors: dict) -> None:
    esc = html.escape
    rows, fails = [], []
    for u, t in unit_totals(results).items():
        bonus = f"{t['bonus']:g}/{t['bonus_max']:g}" if t["bonus_max"] else ""
        rows.append(f"<tr><td>unit {esc(u)}</td><td>{t['passed']}/{t['tests']}</td>"
                    f"<td>{t['score']:g}/{t['max']:g}</td><td>{bonus}</td>"
                    f"<td>{'does not compile' if t['lab'] in build_errors else ''}</td></tr>")
    for n in sorted(build_errors):
        fails.append(f"<h2>lab {n} does not compile</h2><pre>{esc(build_errors[n])}</pre>")
    for e in results:
        if e["passed"] or e["status"] == "not compiled":
            continue
        out = f"<details><summary>output</summary><pre>{esc(e['output'][-8000:])}</pre></details>" \
            if e["output"].strip() else ""
        pics = []
        for im in e.get("images", []):
            cells = "".join(
                f"<figure><img src='images/{esc(im[k])}' alt='{k}'><figcaption>{cap}</figcaption></figure>"
                for k, cap in (("student", "your image"), ("reference", "the reference"),
                               ("diff", "difference (black = equal, red → yellow = larger)")) if im.get(k))
            hint = "".join(f"<p class='hint'>hint: {esc(h['hint'])} <small>({h['agreement']:.1%} of the "
                           f"pixels agree with that variant)</small></p>" for h in im["hints"])
            pics.append(f"<div class='image'><p><b>{esc(im['label'])}</b>: {esc(im['metric'])} = "
                        f"{esc(fmt(im['value']))}; threshold {esc(fmt(im['threshold']))}, allowed "
                        f"{esc(fmt(im['limit']))}</p><div class='pics'>{cells}</div>{hint}</div>")
        times = f", {_secs(e['seconds'])} s (reference {_secs(e.get('reference_seconds')) or '?'} s)"
        fails.append(f"<h3 id='{esc(e['name'])}'>{esc(e['name'])} <small>({esc(e['status'])}, "
                     f"0/{e['max_score']:g}{', hidden' if e['hidden'] else ''}{times})</small></h3>"
                     f"<pre class='msg'>{esc(e['message'])}</pre>{''.join(pics)}{out}")
    table = "".join(
        f"<tr class='{'ok' if e['passed'] else 'bad'}'><td>{esc(e['name'])}{' (hidden)' if e['hidden'] else ''}"
        f"{' (bonus)' if e['bonus'] else ''}"
        f"</td><td>{e['score']:g}/{e['max_score']:g}</td><td>{esc(e['status'])}</td>"
        f"<td class='n'>{_secs(e['seconds'])}</td><td class='n'>{_secs(e.get('reference_seconds'))}</td>"
        f"<td>{esc(e['message'][:200]) if not e['passed'] else ''}</td></tr>" for e in results)
    doc = f"""<!doctype html><html><head><meta charset="utf-8"><title>rasterlab grade</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}pre{{background:#f6f6f6;padding:.5em;
white-space:pre-wrap}}pre.msg{{background:#fff0f0}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;
padding:.2em .6em}}td.n{{text-align:right}}tr.bad td:first-child{{color:#a00}}.pics{{display:flex;gap:1em;
flex-wrap:wrap}}figure{{margin:0}}img{{max-width:22em;image-rendering:pixelated;border:1px solid #ccc}}
p.hint{{background:#fff7d6;padding:.4em}}</style></head><body><h1>rasterlab: {gs['score']:g} points</h1>
<p>{esc(gs.get('rasterlab', {}).get('mode', ''))} grading, {gs['execution_time']:g} s;
sandbox: {esc(gs.get('rasterlab', {}).get('sandbox', ''))};
{esc(split_summary(gs))}</p>
<table><tr><th>unit</th><th>tests passed</th><th>points</th><th>bonus</th><th></th></tr>{''.join(rows)}</table>
<h2>Failed</h2>{''.join(fails) or '<p>none</p>'}
<h2>Every test</h2><table><tr><th>test</th><th>points</th><th>status</th><th>time (s)</th>
<th>reference (s)</th><th>error</th></tr>{table}</table></body></html>
"""
    atomic_write(os.path.join(d, "index.html"), doc)


# ---------------------------------------------------------------- main

def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="grade.py", description="rasterlab autograder")
    ap.add_argument("labs", nargs="*", metavar="UNIT",
                    help="units (1, 4a, 7b) or labs (4 = 4a and 4b); default: every unit the course assigns")
    ap.add_argument("--course", default=C.DEFAULT,
                    help="the course file (default: course.toml of this tree; docs/course.md)")
    ap.add_argument("--submission", default=None, help="folder or .zip/.tar.gz (default: this tree's labs/)")
    mode = ap.add_mutually_exclusive_group()
    mode.add_argument("--isolated", action="store_true",
                      help="earlier labs from the reference (the default where there is one)")
    mode.add_argument("--cumulative", action="store_true", help="earlier labs from the submission too")
    ap.add_argument("--json", default=None, help="write Gradescope results.json here")
    ap.add_argument("--report", default=None, help="write an HTML report (index.html) into this folder")
    ap.add_argument("--build-root", default=os.path.join(REPO, "build", "grade"))
    ap.add_argument("--tree", default=None,
                    help="a student release: grade labs/ in this configured build tree (./lab's build/student)")
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1),
                    help="tests run at a time; with --batch: submissions graded at a time")
    ap.add_argument("--build-jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--timeout", type=float, default=10.0, help="default per-test limit (s); [timeout:S] wins")
    ap.add_argument("--compile-timeout", type=float, default=None, metavar="S",
                    help=f"wall-clock and CPU limit of one compile of a student file (default "
                         f"{B.COMPILE_LIMITS['wall']:g} s wall, {B.COMPILE_LIMITS['cpu']} s CPU)")
    ap.add_argument("--only", nargs="+", default=None, metavar="NAME", help="run only these test cases")
    ap.add_argument("--batch", default=None, help="grade every folder/archive in DIR (one submission each)")
    ap.add_argument("--out", default=None, help="with --batch: results go to OUT/<name>/ (default: out/grade/batch)")
    ap.add_argument("--csv", default=None, help="with --batch: the gradebook (student, a column per unit of the course, bonus, total)")
    ap.add_argument("--fresh", action="store_true", help="ignore the journal of an interrupted run")
    ap.add_argument("--build-only", action="store_true", help="build the trees, run nothing (warm-up)")
    ap.add_argument("--no-reference", action="store_true", help="do not time the reference solution")
    ap.add_argument("--no-sandbox", action="store_true", help="rlimits only (debugging the grader)")
    ap.add_argument("--no-server", action="store_true",
                    help="start the test program once per test case, not once per lab (slower; for comparison)")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args(argv)
    try:
        args.course_plan = C.load(os.path.abspath(args.course), REPO)
        args.units = args.course_plan.expand(args.labs)
    except (C.CourseError, B.registry.RegistryError) as e:
        raise SystemExit(f"grade: {e}")
    left_out = [u for u in args.units if not args.course_plan.units[u].assigned]
    if left_out:
        raise SystemExit(f"grade: unit {', '.join(left_out)} is not assigned in {args.course_plan.path} "
                         f"(every task of it is grade = \"out\")")
    args.labs = sorted({args.course_plan.units[u].unit.lab.number for u in args.units})
    if args.course_plan.grading == "cumulative" and not args.isolated:
        args.cumulative = True
    if args.isolated and not HAVE_SOLUTIONS:
        raise SystemExit("grade: --isolated needs the reference (solutions/); this is a student release")
    if args.tree and (HAVE_SOLUTIONS or args.submission or args.batch):
        raise SystemExit("grade: --tree grades a student release's own labs/ (no --submission, no --batch)")
    args.isolated = HAVE_SOLUTIONS and not args.cumulative
    args.build_root = os.path.abspath(args.build_root)
    os.makedirs(args.build_root, exist_ok=True)
    labs = B.reference_labs(REPO)
    if args.batch:
        return batch(args, labs)
    sub = os.path.abspath(args.submission) if args.submission else os.path.join(REPO, "labs")
    json_path = os.path.abspath(args.json) if args.json else None
    report = os.path.abspath(args.report) if args.report else None
    gs, results, errors = grade_one(args, labs, sub, json_path, report)
    if gs is None:
        return 0
    print_table(gs, results, errors)
    if report:
        log(f"report: {os.path.join(report, 'index.html')}")
    return 0


class Progress:
    """One line on stderr: a bar when it is a terminal (and CI is not set), else a line per step."""

    def __init__(self, total: int):
        self.total, self.done, self.running, self.t0 = total, 0, 0, time.monotonic()
        self.bar = sys.stderr.isatty() and os.environ.get("CI", "") not in ("1", "true")
        self.lock = threading.Lock()

    def update(self, done: int = 0, running: int = 0, note: str = "") -> None:
        with self.lock:
            self.done += done
            self.running += running
            el = time.monotonic() - self.t0
            width = 30
            fill = int(width * self.done / max(1, self.total))
            line = (f"[{'#' * fill}{'.' * (width - fill)}] {self.done}/{self.total} graded, "
                    f"{self.running} running, {el:.0f} s")
            if self.bar:
                sys.stderr.write("\r" + line + (" " + note if note else "")[:60].ljust(60))
                if self.done == self.total:
                    sys.stderr.write("\n")
                sys.stderr.flush()
            elif done:
                log(line + (f" ({note})" if note else ""))


def course_digest(args) -> str:
    """What of the course file decides a result (its bytes): a journal or batch result of
    another course is not taken."""
    return sha256_file(args.course_plan.path)[:16]


def batch_key(args, files: dict) -> str:
    return B.submission_digest(files) + ("-iso" if args.isolated else "") + \
        "-" + "-".join(args.units) + "-" + course_digest(args) + ("-" + ",".join(args.only) if args.only else "")


def batch(args, labs) -> int:
    out = os.path.abspath(args.out or os.path.join(REPO, "out", "grade", "batch"))
    args.out = out
    os.makedirs(out, exist_ok=True)
    base = os.path.abspath(args.batch)
    subs = sorted(e for e in os.listdir(base) if not e.startswith("."))
    workers = max(1, args.jobs)
    by_num = {l.num: l for l in labs}
    graded = sorted(args.labs) if args.labs else [l.num for l in labs]
    todo, rows = [], {}
    for name in subs:
        path = os.path.join(base, name)
        student = re.sub(r"\.(zip|tar\.gz|tgz|tar)$", "", name)
        files, _ = B.read_submission(path, labs)
        key = batch_key(args, files)
        key_file = os.path.join(out, student, ".grade-key")
        res_file = os.path.join(out, student, "results.json")
        if os.path.exists(res_file) and os.path.exists(key_file) and read_text(key_file) == key:
            gs = json.loads(read_text(res_file))
            log(f"{student}: already graded ({gs['score']:g} points)")
            rows[student] = gs
        else:
            todo.append((student, path, key, key_file, res_file))
    ref_times = None
    if todo and not args.build_only:
        ref_times = reference_times(args, labs, graded, select_tests(args, by_num, graded))
    prog = Progress(len(todo))
    slots: queue.Queue = queue.Queue()
    all_uids = slot_uids(workers)
    for k in range(workers):
        slots.put(k)
    lock = threading.Lock()
    failed: list = []

    def work(item):
        student, path, key, key_file, res_file = item
        k = slots.get()
        prog.update(running=1, note=student)
        try:
            gs, results, errors = grade_one(args, labs, path, res_file, os.path.join(out, student), slot=k,
                                            uids=[all_uids[k]], jobs=1 if workers > 1 else args.jobs,
                                            build_jobs=max(1, args.build_jobs // workers), ref_times=ref_times)
            if gs is not None:
                atomic_write(key_file, key)
                with lock:
                    if not prog.bar:
                        print_table(gs, results, errors, title=f"{student}:")
                    rows[student] = gs
        except (Exception, SystemExit) as ex:  # noqa: BLE001 - one broken grading must not stop the batch
            log(f"{student}: the grader failed: {type(ex).__name__}: {ex}")
            failed.append(student)
        finally:
            slots.put(k)
            prog.update(done=1, running=-1, note=student)

    with ThreadPoolExecutor(max_workers=workers) as pool:
        list(pool.map(work, todo))
    if args.csv:
        write_gradebook(os.path.abspath(args.csv), rows, args.course_plan)
        log(f"gradebook: {args.csv}")
    if not args.build_only:
        review_batch(base, out, graded)
    if failed:
        log("not graded (grader error): " + ", ".join(failed))
        return 1
    return 0


def review_batch(base: str, out: str, graded: list) -> None:
    """The instructor's review (grader/review: similarity with the skeleton subtracted,
    constructs no lab needs) into OUT/review.html and OUT/review.json. Advice only: it reads
    no score and changes none; it runs in a process of its own, after the grading, so a
    failure (or a libclang crash) is one log line and the batch's result stands."""
    import subprocess
    cmd = [sys.executable, os.path.join(HERE, "review"), base, "--out", out, "--labs", *map(str, graded)]
    try:
        r = subprocess.run(cmd, stdin=subprocess.DEVNULL, timeout=900)
        if r.returncode != 0:
            log(f"review: not written (exit status {r.returncode})")
    except (OSError, subprocess.TimeoutExpired) as ex:
        log(f"review: not written: {type(ex).__name__}")


def write_gradebook(path: str, rows: dict, course) -> None:
    """student, then a column per unit of the course (lab1, lab2, lab3, lab4a, lab4b, …:
    its points, bonus included; empty where the unit was not graded), bonus, total."""
    import io
    s = io.StringIO()
    w = csv.writer(s)
    units = list(course.units)
    w.writerow(["student"] + [f"lab{u}" for u in units] + ["bonus", "total"])
    for student in sorted(rows):
        gs = rows[student]
        per = gs.get("rasterlab", {}).get("units", {})
        bonus = sum(t.get("bonus", 0.0) for t in per.values())
        w.writerow([student] + [f"{per[u]['score'] + per[u]['bonus']:g}" if u in per else "" for u in units] +
                   [f"{bonus:g}", f"{gs['score']:g}"])
    atomic_write(path, s.getvalue())


if __name__ == "__main__":
    sys.exit(main())

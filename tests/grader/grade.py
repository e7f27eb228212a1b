#!/usr/bin/env python3
"""rasterlab's autograder (python3 stdlib only). See tests/grader/README.md.

  grade.py [N ...] [--submission DIR|ARCHIVE] [--isolated] [--json results.json]
           [--report DIR] [--build-root DIR] [--jobs N] [--timeout S] [--only NAME ...]
  grade.py [N ...] --batch DIR --out DIR [--csv grades.csv] ...

Without --submission it grades labs/ of this tree. Cumulative (default): every
graded lab and all labs below it come from the submission. --isolated: each lab
N is graded with the labs below it taken from the reference.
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
import shutil
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import build as B  # noqa: E402
import runner as R  # noqa: E402

REPO = os.path.dirname(os.path.dirname(HERE))


def log(msg: str) -> None:
    print(f"grade: {msg}", file=sys.stderr, flush=True)


def atomic_write(path: str, text: str) -> None:
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".tmp-", dir=d)
    with os.fdopen(fd, "w", encoding="utf-8") as f:
        f.write(text)
    os.chmod(tmp, 0o644)
    os.replace(tmp, path)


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
            for line in open(path, encoding="utf-8"):
                try:
                    e = json.loads(line)
                    self.done[(e["exe_sha"], e["name"])] = e
                except (ValueError, KeyError):
                    pass  # a line cut by the interruption
        self.f = open(path, "a", encoding="utf-8")

    def add(self, entry: dict) -> None:
        self.f.write(json.dumps(entry) + "\n")
        self.f.flush()
        os.fsync(self.f.fileno())

    def finish(self) -> None:
        self.f.close()
        os.unlink(self.path)


def grade_one(args, labs: list, submission: str, out_json: str | None, out_report: str | None):
    """Grade one submission: build, run, score. Returns the Gradescope results dict."""
    t0 = time.monotonic()
    graded = sorted(args.labs) if args.labs else [l.num for l in labs]
    by_num = {l.num: l for l in labs}
    for n in graded:
        if n not in by_num:
            raise SystemExit(f"grade: there is no lab {n} (labs: {', '.join(str(l.num) for l in labs)})")
    files, notes = B.read_submission(submission, labs)
    digest = B.submission_digest(files)
    for n in notes:
        log(n)
    # Variants: cumulative = one tree with every lab <= max from the student;
    # isolated = one tree per lab with only that lab from the student.
    if args.isolated:
        variants = [([n], [n]) for n in graded]
    else:
        top = max(graded)
        variants = [([l.num for l in labs if l.num <= top], graded)]
    build_errors: dict = {}
    exes: dict = {}
    for student_labs, these in variants:
        tree = B.Tree(REPO, args.build_root, student_labs, labs, args.build_jobs)
        missing = tree.place(files)
        tree.configure(log)
        res = tree.build(these, log)
        for n in these:
            if n in res.ok:
                exes[n] = res.ok[n]
            else:
                msg = res.errors.get(n, "not built")
                if n in missing:
                    msg = missing[n] + "\n" + msg
                build_errors[n] = msg

    limits_default = args.timeout
    tests_by_lab = {n: B.lab_tests(REPO, by_num[n]) for n in graded}
    if args.only:
        tests_by_lab = {n: [t for t in ts if t["name"] in args.only] for n, ts in tests_by_lab.items()}

    journal = Journal(os.path.join(args.build_root, "journal",
                                   f"{digest}-{'iso' if args.isolated else 'cum'}-{'-'.join(map(str, graded))}.jsonl"),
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
        exe_sha = {n: sha256_file(e) for n, e in exes.items()}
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
            log(f"running {len(pending)} tests ({args.jobs} at a time)")

        slots: queue.Queue = queue.Queue()
        for uid in slot_uids(max(1, args.jobs)):
            slots.put(uid)

        def run(job):
            n, t, exe = job
            lim = R.Limits(timeout=t["timeout"] or limits_default)
            uid = slots.get()
            try:
                o = R.run_test(plan, exe, t["name"], lim, private, scratch_root, uid=uid)
            finally:
                slots.put(uid)
            e = entry(n, t, o.passed, o.status, o.message, o.output, o.seconds)
            journal.add({"exe_sha": exe_sha[n], "name": t["name"], "result": e})
            if args.verbose:
                log(f"{'PASS' if o.passed else 'FAIL'} {t['name']}: {o.message[:120]}")
            return e

        with ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            results.extend(pool.map(run, pending))
    finally:
        shutil.rmtree(scratch_root, ignore_errors=True)
        shutil.rmtree(private, ignore_errors=True)
    # Every student process has ended (each run kills its whole group / namespace).
    order = {t["name"]: i for n in graded for i, t in enumerate(tests_by_lab[n])}
    results.sort(key=lambda e: (e["lab"], order.get(e["name"], 0)))
    gs = gradescope(results, time.monotonic() - t0, build_errors, plan)
    gs["rasterlab"] = {"submission": digest, "mode": "isolated" if args.isolated else "cumulative",
                       "labs": graded, "sandbox": sandbox_summary(plan)}
    if out_json:
        atomic_write(out_json, json.dumps(gs, indent=2, ensure_ascii=False) + "\n")
    if out_report:
        write_html(out_report, gs, results, build_errors)
    journal.finish()
    return gs, results, build_errors


def slot_uids(n: int) -> list:
    """One otherwise unused uid per parallel slot (only used when running as root)."""
    used = {p.pw_uid for p in pwd.getpwall()}
    uids, u = [], 64000
    while len(uids) < n:
        if u not in used:
            uids.append(u)
        u += 1
    return uids


def entry(lab: int, t: dict, passed: bool, status: str, message: str, output: str, seconds: float) -> dict:
    return {"lab": lab, "name": t["name"], "tags": t["tags"], "max_score": t["points"],
            "score": t["points"] if passed else 0.0, "passed": passed, "status": status,
            "message": message, "output": output, "seconds": round(seconds, 3), "hidden": t["hidden"]}


def gradescope(results: list, seconds: float, build_errors: dict, plan) -> dict:
    tests = []
    for e in results:
        out = e["message"]
        if not e["passed"] and e["output"].strip():
            out += "\n\n--- output of the test process ---\n" + e["output"][-8000:]
        if not e["passed"] and e["status"] == "not compiled":
            out = build_errors.get(e["lab"], out)
        tests.append({"name": e["name"], "score": e["score"], "max_score": e["max_score"],
                      "status": "passed" if e["passed"] else "failed", "output": out,
                      "visibility": "after_published" if e["hidden"] else "visible",
                      "tags": e["tags"]})
    score = sum(e["score"] for e in results)
    return {"score": score, "execution_time": round(seconds, 1), "tests": tests}


def sandbox_summary(plan) -> str:
    parts = []
    parts.append("user nobody" if plan.uid is not None else "same user")
    parts.append("namespaces: mount+net+pid" + ("+user" if plan.userns else "") if plan.namespaces else "no namespaces")
    return "; ".join(parts + plan.notes)


_plan_cache: dict = {}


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
    labs = sorted({e["lab"] for e in results} | set(build_errors))
    if title:
        print(title)
    print(f"  {'lab':<6}{'passed':>8}{'tests':>7}{'points':>10}  status")
    for n in labs:
        es = [e for e in results if e["lab"] == n]
        p = sum(e["passed"] for e in es)
        pts, mx = sum(e["score"] for e in es), sum(e["max_score"] for e in es)
        st = "does not compile" if n in build_errors else ("ok" if p == len(es) else f"{len(es) - p} failed")
        print(f"  lab{n:<3d}{p:>8d}{len(es):>7d}{pts:>6g}/{mx:<4g}  {st}")
    total = sum(e["max_score"] for e in results)
    print(f"  total {gs['score']:g}/{total:g} points in {gs['execution_time']:g} s")
    for e in results:
        if not e["passed"] and e["status"] != "not compiled":
            print(f"    FAILED {e['name']} ({e['status']}): {e['message'][:160]}")
    for n in sorted(build_errors):
        print(f"    lab {n}: " + build_errors[n].replace("\n", "\n      "))


def write_html(d: str, gs: dict, results: list, build_errors: dict) -> None:
    esc = html.escape
    rows, fails = [], []
    for n in sorted({e["lab"] for e in results}):
        es = [e for e in results if e["lab"] == n]
        pts, mx = sum(e["score"] for e in es), sum(e["max_score"] for e in es)
        rows.append(f"<tr><td>lab {n}</td><td>{sum(e['passed'] for e in es)}/{len(es)}</td>"
                    f"<td>{pts:g}/{mx:g}</td><td>{'does not compile' if n in build_errors else ''}</td></tr>")
    for n in sorted(build_errors):
        fails.append(f"<h2>lab {n} does not compile</h2><pre>{esc(build_errors[n])}</pre>")
    for e in results:
        if e["passed"] or e["status"] == "not compiled":
            continue
        out = f"<details><summary>output</summary><pre>{esc(e['output'][-8000:])}</pre></details>" \
            if e["output"].strip() else ""
        fails.append(f"<h3 id='{esc(e['name'])}'>{esc(e['name'])} <small>({esc(e['status'])}, "
                     f"0/{e['max_score']:g}{', hidden' if e['hidden'] else ''})</small></h3>"
                     f"<pre class='msg'>{esc(e['message'])}</pre>{out}")
    passed = "".join(f"<li>{esc(e['name'])} ({e['max_score']:g})</li>" for e in results if e["passed"])
    doc = f"""<!doctype html><html><head><meta charset="utf-8"><title>rasterlab grade</title>
<style>body{{font-family:sans-serif;max-width:60em;margin:2em auto}}pre{{background:#f6f6f6;padding:.5em;
white-space:pre-wrap}}pre.msg{{background:#fff0f0}}table{{border-collapse:collapse}}td,th{{border:1px solid #ccc;
padding:.2em .6em}}</style></head><body><h1>rasterlab: {gs['score']:g} points</h1>
<p>{esc(gs.get('rasterlab', {}).get('mode', ''))} grading, {gs['execution_time']:g} s;
sandbox: {esc(gs.get('rasterlab', {}).get('sandbox', ''))}</p>
<table><tr><th>lab</th><th>tests passed</th><th>points</th><th></th></tr>{''.join(rows)}</table>
<h2>Failed</h2>{''.join(fails) or '<p>none</p>'}<h2>Passed</h2><ul>{passed}</ul></body></html>
"""
    atomic_write(os.path.join(d, "index.html"), doc)


# ---------------------------------------------------------------- main

def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="grade.py", description="rasterlab autograder")
    ap.add_argument("labs", nargs="*", type=int, help="lab numbers (default: all)")
    ap.add_argument("--submission", default=None, help="folder or .zip/.tar.gz (default: this tree's labs/)")
    ap.add_argument("--isolated", action="store_true", help="earlier labs from the reference")
    ap.add_argument("--json", default=None, help="write Gradescope results.json here")
    ap.add_argument("--report", default=None, help="write an HTML report (index.html) into this folder")
    ap.add_argument("--build-root", default=os.path.join(REPO, "build", "grade"))
    ap.add_argument("--jobs", type=int, default=min(2, os.cpu_count() or 1), help="tests run at a time")
    ap.add_argument("--build-jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--timeout", type=float, default=10.0, help="default per-test limit (s); [timeout:S] wins")
    ap.add_argument("--only", nargs="+", default=None, metavar="NAME", help="run only these test cases")
    ap.add_argument("--batch", default=None, help="grade every folder/archive in DIR (one submission each)")
    ap.add_argument("--out", default=None, help="with --batch: results go to OUT/<name>/")
    ap.add_argument("--csv", default=None, help="with --batch: one line per submission")
    ap.add_argument("--fresh", action="store_true", help="ignore the journal of an interrupted run")
    ap.add_argument("--no-sandbox", action="store_true", help="rlimits only (debugging the grader)")
    ap.add_argument("-v", "--verbose", action="store_true")
    args = ap.parse_args(argv)
    args.build_root = os.path.abspath(args.build_root)
    os.makedirs(args.build_root, exist_ok=True)
    labs = B.reference_labs(REPO)
    if args.batch:
        return batch(args, labs)
    sub = os.path.abspath(args.submission) if args.submission else os.path.join(REPO, "labs")
    json_path = os.path.abspath(args.json) if args.json else None
    report = os.path.abspath(args.report) if args.report else None
    gs, results, errors = grade_one(args, labs, sub, json_path, report)
    print_table(gs, results, errors)
    if report:
        log(f"report: {os.path.join(report, 'index.html')}")
    return 0


def batch(args, labs) -> int:
    if not args.out:
        raise SystemExit("grade: --batch needs --out DIR")
    out = os.path.abspath(args.out)
    os.makedirs(out, exist_ok=True)
    subs = sorted(e for e in os.listdir(args.batch) if not e.startswith("."))
    rows = []
    for name in subs:
        path = os.path.join(os.path.abspath(args.batch), name)
        files, _ = B.read_submission(path, labs)
        key = B.submission_digest(files) + ("-iso" if args.isolated else "") + \
            "-" + "-".join(map(str, args.labs or [])) + ("-" + ",".join(args.only) if args.only else "")
        key_file = os.path.join(out, name, ".grade-key")
        res_file = os.path.join(out, name, "results.json")
        if os.path.exists(res_file) and os.path.exists(key_file) and open(key_file).read() == key:
            gs = json.load(open(res_file))
            log(f"{name}: already graded ({gs['score']:g} points)")
        else:
            log(f"{name}: grading")
            gs, results, errors = grade_one(args, labs, path, res_file, os.path.join(out, name))
            atomic_write(key_file, key)
            print_table(gs, results, errors, title=f"{name}:")
        rows.append((name, gs["score"], sum(t["max_score"] for t in gs["tests"])))
    if args.csv:
        buf = [["submission", "score", "max_score"]] + [[n, f"{s:g}", f"{m:g}"] for n, s, m in rows]
        import io
        s = io.StringIO()
        csv.writer(s).writerows(buf)
        atomic_write(os.path.abspath(args.csv), s.getvalue())
    return 0


if __name__ == "__main__":
    sys.exit(main())

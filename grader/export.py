#!/usr/bin/env python3
"""Packages this tree for others (python3 stdlib only). Run through ./lab:

  ./lab export gradescope -o DIR             one Gradescope autograder per unit the course
                                              assigns (DIR/autograder-unit-4a.zip, …;
                                              instructor-side: solutions and hidden tests inside)
  ./lab export gradescope -o autograder.zip [--unit U ...]
                                              one autograder for these units (default: all)
  ./lab export student -o DIR                 the student release (no solutions, no
                                              hidden tests or data, no grader fixtures)

  export.py gradescope -o ZIP|DIR [--unit U ...] [--course FILE] [--packages "p1 p2 ..."]
  export.py student -o DIR [--course FILE] [--force]

Both follow the course file (course.toml, or --course FILE, which then ships as the
tree's course.toml): an autograder grades its units as the file says; the release's
handouts carry its points tables, a task left out with ship = "reference" comes with
its reference body (given code) and the public tests of every task left out are
hidden from ./lab test (Catch2's [.] tag).

The Debian package list is ./lab's (`./lab deps --list`): setup.sh installs exactly
what ./lab installs. See grader/README.md, "Exports".
"""
from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import stat
import subprocess
import sys
import tempfile
import time
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(REPO, "tools"))
import course as C  # noqa: E402
import registry  # noqa: E402
import skelgen  # noqa: E402

# Never exported: build products, VCS data, caches.
SKIP_TOP = {"build", "out", ".git"}
SKIP_ANY = {"__pycache__", ".pytest_cache"}
SKIP_FILE = re.compile(r"(\.pyc|~|\.swp)$|^build-.*\.configure\.log$")

# Instructor-only paths (relative, '/'-separated), left out of the student release.
STUDENT_EXCLUDE = [
    re.compile(r"^solutions(/|$)"),
    re.compile(r"^tests/lab\d\d/hidden(/|$)"),
    re.compile(r"^tests/golden/.*hidden(/|$)"),          # golden data of hidden tests, by convention
    re.compile(r"^grader/tests(/|$)"),                   # the grader's own tests and its fixtures
    re.compile(r"^grader/(bench_grader|export)\.py$"),
    re.compile(r"^tools/skelgen\.py$"),                  # makes skeletons from solutions/
    re.compile(r"^tools/unit_sizes\.py$"),               # counts solutions/ (docs/units.md)
    re.compile(r"^tests/tools/test_skelgen\.py$"),
    re.compile(r"^tests/tools/test_course\.py$"),            # reads solutions/ (the course file's checks)
    re.compile(r"^labs/\.skelgen\.sha256$"),              # what sync wrote (course repository)
    re.compile(r"^grader/release(/|$)"),           # the release's own README and .gitignore
    re.compile(r"^\.ci(/|$)"),                           # the course repository's CI
]
# The student release's README.md and .gitignore (instead of the course repository's).
RELEASE_FILES = {"README.md": os.path.join(HERE, "release", "README.md"),
                 ".gitignore": os.path.join(HERE, "release", "gitignore")}
# What the last export wrote into a release folder: {"files": {relative path: sha256}}.
MARKER = ".rasterlab-export"

RUN_AUTOGRADER = r"""#!/usr/bin/env bash
# Gradescope calls this for every submission: it grades /autograder/submission and
# writes /autograder/results/results.json. The root is an option, for tests:
#   run_autograder [--root DIR]        (or AUTOGRADER_ROOT=DIR)
# It grades the units it was exported for (@UNITS@). RASTERLAB_GRADE_ARGS: extra
# arguments for grade.py (e.g. "--only NAME").
set -uo pipefail
ROOT="${AUTOGRADER_ROOT:-/autograder}"
while [ $# -gt 0 ]; do
  case "$1" in
    --root) ROOT="$2"; shift 2 ;;
    *) echo "run_autograder: unknown option '$1'" >&2; exit 2 ;;
  esac
done
SRC="$ROOT/source/rasterlab"
RESULTS="$ROOT/results"
mkdir -p "$RESULTS"
# shellcheck disable=SC2086
python3 "$SRC/grader/grade.py" @UNITS@ ${RASTERLAB_GRADE_ARGS:-} --submission "$ROOT/submission" \
  --build-root "$ROOT/build" --json "$RESULTS/results.json" --report "$RESULTS/report" \
  >"$RESULTS/grader.log" 2>&1
status=$?
cat "$RESULTS/grader.log"
if [ "$status" -ne 0 ] || [ ! -s "$RESULTS/results.json" ]; then
  # The grader itself failed (not the submission): say so instead of leaving no result.
  python3 - "$RESULTS/grader.log" "$RESULTS/results.json" <<'EOF'
import json, sys
log = open(sys.argv[1], encoding="utf-8", errors="replace").read()[-6000:]
json.dump({"score": 0, "execution_time": 0, "tests": [],
           "output": "The autograder failed before it could grade (not your code's fault; "
                     "tell the course staff):\n" + log}, open(sys.argv[2], "w"))
EOF
fi
exit 0
"""

SETUP_SH = r"""#!/usr/bin/env bash
# Gradescope runs this once, as root, when it builds the autograder image (a Debian
# 12 / Ubuntu base image with apt). It installs the packages ./lab installs, then
# builds common/, the reference and the tests once, so that each submission only
# recompiles its own lab libraries.
#   setup.sh [--root DIR] [--no-install]        (or AUTOGRADER_ROOT=DIR)
set -euo pipefail
ROOT="${AUTOGRADER_ROOT:-/autograder}"
INSTALL=1
while [ $# -gt 0 ]; do
  case "$1" in
    --root) ROOT="$2"; shift 2 ;;
    --no-install) INSTALL=0; shift ;;
    *) echo "setup.sh: unknown option '$1'" >&2; exit 2 ;;
  esac
done
SRC="$ROOT/source/rasterlab"
PACKAGES="@PACKAGES@"
if [ "$INSTALL" -eq 1 ]; then
  export DEBIAN_FRONTEND=noninteractive
  apt-get update
  # shellcheck disable=SC2086
  apt-get install -y --no-install-recommends $PACKAGES
fi
python3 "$SRC/grader/grade.py" @UNITS@ --submission "$SRC/labs" --build-root "$ROOT/build" --build-only
"""


def log(msg: str) -> None:
    print(f"export: {msg}", file=sys.stderr, flush=True)


def tree_files(student: bool) -> list[str]:
    """Relative paths of the files to export, sorted."""
    out = []
    for root, dirs, files in os.walk(REPO):
        rel_root = os.path.relpath(root, REPO).replace(os.sep, "/")
        rel_root = "" if rel_root == "." else rel_root
        keep = []
        for d in sorted(dirs):
            rel = f"{rel_root}/{d}" if rel_root else d
            if (not rel_root and d in SKIP_TOP) or d in SKIP_ANY:
                continue
            if student and any(p.search(rel) for p in STUDENT_EXCLUDE):
                continue
            keep.append(d)
        dirs[:] = keep
        for f in files:
            rel = f"{rel_root}/{f}" if rel_root else f
            if SKIP_FILE.search(f) or f == MARKER or (not rel_root and f in SKIP_TOP):
                continue  # (.git is a file in a git worktree)
            if student and any(p.search(rel) for p in STUDENT_EXCLUDE):
                continue
            full = os.path.join(root, f)
            if os.path.islink(full) or not os.path.isfile(full):
                continue
            out.append(rel)
    if student:
        out = [r for r in out if r not in hidden_only_golden()]
    return sorted(out)


def hidden_only_golden() -> set:
    """Golden files named only by hidden tests (their expected data is hidden too)."""
    gold = os.path.join(REPO, "tests", "golden")
    if not os.path.isdir(gold):
        return set()
    names = {os.path.relpath(os.path.join(r, f), gold).replace(os.sep, "/")
             for r, _, fs in os.walk(gold) for f in fs}
    public, hidden = "", ""
    tests = os.path.join(REPO, "tests")
    for d in sorted(os.listdir(tests)):
        if not re.fullmatch(r"lab\d\d|common", d):
            continue
        for r, _, fs in os.walk(os.path.join(tests, d)):
            for f in fs:
                if f.endswith((".cpp", ".hpp")):
                    with open(os.path.join(r, f), encoding="utf-8", errors="replace") as fh:
                        text = fh.read()
                    if "/hidden" in r.replace(os.sep, "/"):
                        hidden += text
                    else:
                        public += text
    return {f"tests/golden/{n}" for n in names if n in hidden and n not in public}


def packages_from_lab() -> str:
    r = subprocess.run(["bash", os.path.join(REPO, "lab"), "deps", "--list"], capture_output=True, text=True)
    if r.returncode != 0 or not r.stdout.split():
        raise SystemExit("export: `./lab deps --list` failed: " + r.stderr[-500:])
    return " ".join(r.stdout.split())


def _zinfo(name: str, mode: int, mtime: float) -> zipfile.ZipInfo:
    zi = zipfile.ZipInfo(name, date_time=time.localtime(max(mtime, 315532800))[:6])
    zi.external_attr = (stat.S_IFREG | mode) << 16
    zi.compress_type = zipfile.ZIP_DEFLATED
    return zi


def load_course(path: str | None) -> C.Course:
    try:
        return C.load(os.path.abspath(path) if path else C.DEFAULT, REPO)
    except (C.CourseError, registry.RegistryError) as e:
        raise SystemExit(f"export: {e}")


def export_gradescope(out: str, packages: str | None, units: list | None, course_path: str | None) -> None:
    """One autograder (out ends in .zip) for `units` (default: every assigned unit), or a
    folder `out` with one autograder per assigned unit."""
    if not os.path.isdir(os.path.join(REPO, "solutions")):
        raise SystemExit("export: the Gradescope autograder needs solutions/ (this is a student release)")
    course = load_course(course_path)
    try:
        chosen = course.expand(units or [])
    except C.CourseError as e:
        raise SystemExit(f"export: {e}")
    left_out = [u for u in chosen if not course.units[u].assigned]
    if left_out:
        raise SystemExit(f"export: unit {', '.join(left_out)} is not assigned in {course.path}")
    packages = packages or packages_from_lab()
    out = os.path.abspath(out)
    if out.endswith(".zip"):
        write_autograder(out, packages, chosen, course)
        return
    if os.path.exists(out) and not os.path.isdir(out):
        raise SystemExit(f"export: {out} is not a folder (give a folder, or a name ending in .zip)")
    for u in chosen:
        write_autograder(os.path.join(out, f"autograder-unit-{u}.zip"), packages, [u], course)


def write_autograder(out: str, packages: str, units: list, course: C.Course) -> None:
    files = tree_files(student=False)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".autograder-", suffix=".zip", dir=os.path.dirname(out))
    os.close(fd)
    now = time.time()
    unit_args = " ".join(units)
    with open(course.path, "rb") as f:
        course_bytes = f.read()
    with zipfile.ZipFile(tmp, "w") as z:
        z.writestr(_zinfo("setup.sh", 0o755, now),
                   SETUP_SH.replace("@PACKAGES@", packages).replace("@UNITS@", unit_args))
        z.writestr(_zinfo("run_autograder", 0o755, now), RUN_AUTOGRADER.replace("@UNITS@", unit_args))
        for rel in files:
            full = os.path.join(REPO, rel)
            st = os.stat(full)
            if rel == "course.toml":
                data = course_bytes
            else:
                with open(full, "rb") as f:
                    data = f.read()
            z.writestr(_zinfo("rasterlab/" + rel, st.st_mode & 0o777, st.st_mtime), data)
    os.chmod(tmp, 0o644)
    os.replace(tmp, out)
    core = sum(course.units[u].points("core") for u in units)
    bonus = sum(course.units[u].points("bonus") for u in units)
    total = (f"{core:g} points" + (f" and {bonus:g} bonus" if bonus else "") +
             f": set the Gradescope assignment to {core:g}" if core else
             f"{bonus:g} bonus points: an extra-credit assignment")
    log(f"wrote {out}: unit {', '.join(units)} ({total}); setup.sh, run_autograder and {len(files)} files")


def sha256_bytes(data: bytes) -> str:
    import hashlib
    return hashlib.sha256(data).hexdigest()


def release_contents(course: C.Course | None = None) -> dict:
    """{relative path: bytes} of the student release, as the course file says."""
    course = course or load_course(None)
    out = {}
    for rel in tree_files(student=True):
        if rel in RELEASE_FILES:
            continue
        with open(os.path.join(REPO, rel), "rb") as f:
            out[rel] = f.read()
    for rel, src in RELEASE_FILES.items():
        with open(src, "rb") as f:
            out[rel] = f.read()
    with open(course.path, "rb") as f:
        out["course.toml"] = f.read()
    apply_course(out, course)
    return out


def apply_course(out: dict, course: C.Course) -> None:
    """The release's skeletons, tests and handouts for `course`: a task left out with its
    reference (ship = "reference") is given code in the skeleton; every task left out has
    its public tests tagged [.] (Catch2 runs them only when named); the handouts' points
    tables are the course's."""
    given = course.given_tasks()
    out_tests = {t["name"] for up in course.units.values() for tp in up.tasks.values() if tp.grade == "out"
                 for t in tp.task.tests}
    for up in course.units.values():
        lab = up.unit.lab
        for f in up.unit.files:
            keys = {tp.task.key for tp in up.tasks.values()} & given
            if not keys:
                continue
            sol = os.path.join(REPO, "solutions", lab.dir, f)
            rel = f"labs/{lab.dir}/{f}"
            try:
                out[rel] = skelgen.skeleton_for_given(sol, os.path.join(REPO, "solutions"), keys).encode()
            except skelgen.MarkerError as e:
                raise SystemExit(f"export: {e}")
    if out_tests:
        for rel in [r for r in out if re.match(r"^tests/lab\d\d/[^/]+\.cpp$", r)]:
            text = out[rel].decode("utf-8")
            # (the name kept, "[.]" put before the tags: Catch2 then runs the test only when named)
            out[rel] = re.sub(r'(\bTEST_CASE\s*\(\s*"((?:[^"\\]|\\.)*)"\s*,\s*")',
                              lambda m: m.group(1) + "[.]" if m.group(2) in out_tests else m.group(0),
                              text).encode("utf-8")
    for rel in [r for r in out if re.match(r"^docs/labs/[^/]+\.md$", r)]:
        text = out[rel].decode("utf-8")
        new = C.HANDOUT_RE.sub(lambda m: m.group(1) + C.points_table(course, m.group(2)) + m.group(4)
                               if m.group(2) in course.units else m.group(0), text)
        out[rel] = new.encode("utf-8")


def read_marker(out: str) -> dict | None:
    """What the last export wrote ({rel: sha256}); {} for an export made before the
    marker listed its files; None when `out` is not an earlier export."""
    path = os.path.join(out, MARKER)
    if not os.path.isfile(path):
        return None
    try:
        with open(path, encoding="utf-8") as f:
            data = json.load(f)
        files = data.get("files", {}) if isinstance(data, dict) else {}
        return {k: v for k, v in files.items() if isinstance(k, str) and isinstance(v, str)}
    except (ValueError, OSError):
        return {}


def file_sha(path: str) -> str | None:
    try:
        with open(path, "rb") as f:
            return sha256_bytes(f.read())
    except OSError:
        return None


def git(out: str, *args: str) -> subprocess.CompletedProcess:
    # An identity for the export's own commits when the user has none configured.
    ident = []
    for key, value in (("user.name", "rasterlab export"), ("user.email", "rasterlab-export@localhost")):
        r = subprocess.run(["git", "-C", out, "config", key], capture_output=True, text=True)
        if r.returncode != 0 or not r.stdout.strip():
            ident += ["-c", f"{key}={value}"]
    return subprocess.run(["git", *ident, "-C", out, *args], capture_output=True, text=True)


def export_student(out: str, force: bool = False, course_path: str | None = None) -> None:
    """The student release in `out`: a git repository (one commit per export) holding
    the public tree, the student README and a .gitignore. A second export into the
    same folder updates it in place, but never overwrites or deletes a file that was
    changed since the last export (or that the export did not write): it stops and
    names them; --force first keeps a copy of each (NAME.orig-YYYYmmdd-HHMMSS)."""
    if not os.path.isdir(os.path.join(REPO, "solutions")):
        raise SystemExit("export: this already is a student release")
    out = os.path.abspath(out)
    if os.path.realpath(out) == os.path.realpath(REPO) or out.startswith(os.path.realpath(REPO) + "/") and \
            not out.startswith(os.path.join(os.path.realpath(REPO), "build") + "/"):
        raise SystemExit("export: the student release must go outside this tree (or under build/)")
    previous = read_marker(out) if os.path.isdir(out) else None
    if os.path.exists(out) and (not os.path.isdir(out) or os.listdir(out)) and previous is None:
        raise SystemExit(f"export: {out} exists and is not an earlier student export; give a new folder")
    previous = previous or {}
    wanted = release_contents(load_course(course_path))
    # What would be lost: a file in the way that is not what the last export wrote there.
    conflicts, writes, removes = [], [], []
    kept = []
    for rel, data in sorted(wanted.items()):
        dst = os.path.join(out, rel)
        have, new = file_sha(dst), sha256_bytes(data)
        if have is None and not os.path.lexists(dst):
            writes.append(rel)
        elif have == new:
            continue
        elif have is not None and previous.get(rel) == have:
            writes.append(rel)          # what the last export wrote: safe to update
        elif previous.get(rel) == new:
            kept.append(rel)            # changed there, and the export has nothing new for it
        else:
            conflicts.append(rel)
            writes.append(rel)
    for rel in kept:
        log(f"kept {os.path.join(out, rel)}: changed since the last export (the release has no change for it)")
    for rel, sha in sorted(previous.items()):
        if rel in wanted:
            continue
        dst = os.path.join(out, rel)
        if not os.path.lexists(dst):
            continue
        if file_sha(dst) == sha:
            removes.append(rel)
        else:
            log(f"kept {dst}: the release no longer has it, but it was changed since the last export")
    if conflicts and not force:
        for rel in conflicts:
            log(f"{os.path.join(out, rel)}: changed since the last export (or not written by it): kept")
        raise SystemExit(f"export: {len(conflicts)} file(s) in {out} would be overwritten and were changed by "
                         f"someone; nothing was written. Commit or move them, or use --force (it keeps a copy "
                         f"of each as NAME.orig-<time> first)")
    stamp = time.strftime("%Y%m%d-%H%M%S")
    for rel in conflicts:
        dst = os.path.join(out, rel)
        if os.path.isfile(dst) and not os.path.islink(dst):
            shutil.copy2(dst, f"{dst}.orig-{stamp}")
            log(f"kept a copy of {dst} as {dst}.orig-{stamp}")
    os.makedirs(out, exist_ok=True)
    for rel in writes:
        dst = os.path.join(out, rel)
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        if os.path.lexists(dst) and (os.path.islink(dst) or not os.path.isfile(dst)):
            raise SystemExit(f"export: {dst} is in the way (not a regular file)")
        tmp = dst + ".export-tmp"
        with open(tmp, "wb") as f:
            f.write(wanted[rel])
        src = os.path.join(REPO, rel)
        if rel not in RELEASE_FILES and os.path.exists(src):
            shutil.copystat(src, tmp)   # the source's mode and time: a build in `out` stays warm
        os.replace(tmp, dst)
    for rel in removes:
        os.unlink(os.path.join(out, rel))
        d = os.path.dirname(os.path.join(out, rel))
        while d != out and os.path.isdir(d) and not os.listdir(d):
            os.rmdir(d)
            d = os.path.dirname(d)
    with open(os.path.join(out, MARKER), "w", encoding="utf-8") as f:
        json.dump({"made_by": "./lab export student", "files": {rel: sha256_bytes(d) for rel, d in wanted.items()}},
                  f, indent=0, sort_keys=True)
        f.write("\n")
    # The first commit holds the release; an update only what this export wrote or removed.
    changed = sorted(writes) + removes + [MARKER] if os.path.isdir(os.path.join(out, ".git")) else sorted(wanted) + [MARKER]
    commit = commit_release(out, changed, bool(previous))
    log(f"wrote {out}: {len(wanted)} files ({len(writes)} written, {len(removes)} removed); "
        f"no solutions/, hidden tests or grader fixtures; {commit}")


def commit_release(out: str, paths: list, update: bool) -> str:
    """Commits `paths` (and nothing else a user may have staged) in `out`'s git
    repository, made when there is none."""
    if shutil.which("git") is None:
        return "git is not installed: the folder is not a git repository"
    if not os.path.isdir(os.path.join(out, ".git")):
        r = git(out, "init", "-q", "-b", "main")
        if r.returncode != 0:
            return f"git init failed: {r.stderr.strip()}"
    # Only the export's own paths: nothing else in the folder is added.
    for i in range(0, len(paths), 200):
        r = git(out, "add", "-A", "--", *paths[i:i + 200])
        if r.returncode != 0:
            return f"git add failed: {r.stderr.strip()[:300]}"
    if git(out, "diff", "--cached", "--quiet", "--", *paths).returncode == 0:
        return "git: nothing new to commit"
    msg = "rasterlab student release: update" if update else "rasterlab student release"
    r = git(out, "commit", "-q", "-m", msg, "--", *paths)
    if r.returncode != 0:
        return f"git commit failed: {r.stderr.strip()[:300]}"
    head = git(out, "rev-parse", "--short", "HEAD").stdout.strip()
    return f"git commit {head} ({msg})"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="export.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("what", choices=["gradescope", "student"])
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--packages", default=None, help="Debian packages for setup.sh (default: ./lab deps --list)")
    ap.add_argument("--force", action="store_true",
                    help="student: overwrite files changed since the last export, after keeping a copy of each")
    ap.add_argument("--course", default=None, help="the course file (default: course.toml; docs/course.md)")
    ap.add_argument("--unit", nargs="+", default=None, metavar="U",
                    help="gradescope: the units of one autograder (-o NAME.zip); default: every assigned unit")
    a = ap.parse_args(argv)
    if a.what == "gradescope":
        export_gradescope(a.output, a.packages, a.unit, a.course)
    else:
        if a.unit:
            raise SystemExit("export: --unit is for the Gradescope autograder; the student release holds the course")
        export_student(a.output, a.force, a.course)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Packages this tree for others (python3 stdlib only). Run through ./lab:

  ./lab export gradescope -o autograder.zip   the Gradescope autograder (instructor-side:
                                              solutions and hidden tests inside)
  ./lab export student -o DIR                 the student release (no solutions, no
                                              hidden tests or data, no grader fixtures)

  export.py gradescope -o ZIP [--packages "p1 p2 ..."]
  export.py student -o DIR [--force]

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
# RASTERLAB_GRADE_ARGS: extra arguments for grade.py (e.g. "1 --only NAME").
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
python3 "$SRC/grader/grade.py" ${RASTERLAB_GRADE_ARGS:-} --submission "$ROOT/submission" \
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
python3 "$SRC/grader/grade.py" --submission "$SRC/labs" --build-root "$ROOT/build" --build-only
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


def export_gradescope(out: str, packages: str | None) -> None:
    if not os.path.isdir(os.path.join(REPO, "solutions")):
        raise SystemExit("export: the Gradescope autograder needs solutions/ (this is a student release)")
    packages = packages or packages_from_lab()
    files = tree_files(student=False)
    out = os.path.abspath(out)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=".autograder-", suffix=".zip", dir=os.path.dirname(out))
    os.close(fd)
    now = time.time()
    with zipfile.ZipFile(tmp, "w") as z:
        z.writestr(_zinfo("setup.sh", 0o755, now), SETUP_SH.replace("@PACKAGES@", packages))
        z.writestr(_zinfo("run_autograder", 0o755, now), RUN_AUTOGRADER)
        for rel in files:
            full = os.path.join(REPO, rel)
            st = os.stat(full)
            with open(full, "rb") as f:
                z.writestr(_zinfo("rasterlab/" + rel, st.st_mode & 0o777, st.st_mtime), f.read())
    os.chmod(tmp, 0o644)
    os.replace(tmp, out)
    log(f"wrote {out}: setup.sh, run_autograder and {len(files)} files under rasterlab/ "
        f"({os.path.getsize(out) // 1024} KiB)")


def sha256_bytes(data: bytes) -> str:
    import hashlib
    return hashlib.sha256(data).hexdigest()


def release_contents() -> dict:
    """{relative path: bytes} of the student release."""
    out = {}
    for rel in tree_files(student=True):
        if rel in RELEASE_FILES:
            continue
        with open(os.path.join(REPO, rel), "rb") as f:
            out[rel] = f.read()
    for rel, src in RELEASE_FILES.items():
        with open(src, "rb") as f:
            out[rel] = f.read()
    return out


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


def export_student(out: str, force: bool = False) -> None:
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
    wanted = release_contents()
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
    a = ap.parse_args(argv)
    if a.what == "gradescope":
        export_gradescope(a.output, a.packages)
    else:
        export_student(a.output, a.force)
    return 0


if __name__ == "__main__":
    sys.exit(main())

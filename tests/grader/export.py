#!/usr/bin/env python3
"""Packages this tree for others (python3 stdlib only). Run through ./lab:

  ./lab export gradescope -o autograder.zip   the Gradescope autograder (instructor-side:
                                              solutions and hidden tests inside)
  ./lab export student -o DIR                 the student release (no solutions, no
                                              hidden tests or data, no grader fixtures)

  export.py gradescope -o ZIP [--packages "p1 p2 ..."]
  export.py student -o DIR

The Debian package list is ./lab's (`./lab deps --list`): setup.sh installs exactly
what ./lab installs. See tests/grader/README.md, "Exports".
"""
from __future__ import annotations

import argparse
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
REPO = os.path.dirname(os.path.dirname(HERE))

# Never exported: build products, VCS data, caches. (In a git worktree, .git at the top
# is a file naming the main repository's git folder: skipped as well.)
SKIP_TOP = {"build", "out", ".git"}
SKIP_ANY = {"__pycache__", ".pytest_cache"}
SKIP_FILE = re.compile(r"(\.pyc|~|\.swp)$|^build-.*\.configure\.log$")

# Instructor-only paths (relative, '/'-separated), left out of the student release.
STUDENT_EXCLUDE = [
    re.compile(r"^solutions(/|$)"),
    re.compile(r"^tests/lab\d\d/hidden(/|$)"),
    re.compile(r"^tests/golden/.*hidden(/|$)"),          # golden data of hidden tests, by convention
    re.compile(r"^tests/grader/fixtures(/|$)"),
    re.compile(r"^tests/grader/(make_fixtures|test_\w+|bench_grader|export)\.py$"),
    re.compile(r"^tools/skelgen\.py$"),                  # makes skeletons from solutions/
    re.compile(r"^tests/tools/test_skelgen\.py$"),
]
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
python3 "$SRC/tests/grader/grade.py" ${RASTERLAB_GRADE_ARGS:-} --submission "$ROOT/submission" \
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
python3 "$SRC/tests/grader/grade.py" --submission "$SRC/labs" --build-root "$ROOT/build" --build-only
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
                continue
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


def same_bytes(a: str, b: str) -> bool:
    with open(a, "rb") as fa, open(b, "rb") as fb:
        return fa.read() == fb.read()


def export_student(out: str) -> None:
    if not os.path.isdir(os.path.join(REPO, "solutions")):
        raise SystemExit("export: this already is a student release")
    out = os.path.abspath(out)
    if os.path.realpath(out) == os.path.realpath(REPO) or out.startswith(os.path.realpath(REPO) + "/") and \
            not out.startswith(os.path.join(os.path.realpath(REPO), "build") + "/"):
        raise SystemExit("export: the student release must go outside this tree (or under build/)")
    if os.path.exists(out) and os.listdir(out) and not os.path.exists(os.path.join(out, MARKER)):
        raise SystemExit(f"export: {out} exists and is not an earlier student export; give a new folder")
    files = tree_files(student=True)
    wanted = set(files)
    os.makedirs(out, exist_ok=True)
    # Update in place: unchanged files keep their time stamps, so a build in DIR stays warm.
    for root, dirs, fs in os.walk(out, topdown=True):
        rel_root = os.path.relpath(root, out).replace(os.sep, "/")
        rel_root = "" if rel_root == "." else rel_root
        if not rel_root:
            dirs[:] = [d for d in dirs if d not in ("build", "out")]
        for f in fs:
            rel = f"{rel_root}/{f}" if rel_root else f
            if rel != MARKER and rel not in wanted:
                os.unlink(os.path.join(root, f))
    copied = 0
    for rel in files:
        src, dst = os.path.join(REPO, rel), os.path.join(out, rel)
        try:
            if os.path.getsize(src) == os.path.getsize(dst) and same_bytes(src, dst):
                continue
        except OSError:
            pass
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copy2(src, dst)
        copied += 1
    for root, dirs, fs in os.walk(out, topdown=False):  # folders left empty
        if root != out and not os.listdir(root):
            os.rmdir(root)
    with open(os.path.join(out, MARKER), "w") as f:
        f.write("rasterlab student release: made by ./lab export student\n")
    log(f"wrote {out}: {len(files)} files ({copied} changed); no solutions/, hidden tests or grader fixtures")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="export.py", description=__doc__.split("\n\n")[0])
    ap.add_argument("what", choices=["gradescope", "student"])
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--packages", default=None, help="Debian packages for setup.sh (default: ./lab deps --list)")
    a = ap.parse_args(argv)
    if a.what == "gradescope":
        export_gradescope(a.output, a.packages)
    else:
        export_student(a.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())

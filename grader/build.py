"""The trusted side of grading: which files a submission may supply, the private
source copy, and one reusable CMake tree per variant (so grading another
submission recompiles only the lab libraries and relinks the tests)."""
from __future__ import annotations

import fcntl
import hashlib
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tarfile
import zipfile
from dataclasses import dataclass, field

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "tools"))
import registry  # noqa: E402  (tools/registry.py: labs.toml)
import course  # noqa: E402  (tools/course.py: the tasks, their tests and course.toml)

MAX_SOURCE_BYTES = 2 * 1024 * 1024  # one body file; a real one is a few tens of KiB

# Limits of ONE compile of a student source (grader/cc_sandbox.py). An honest lab file
# compiles in well under 30 s of CPU at -O1 (tens of seconds of wall time on a loaded
# 2-core machine, with Ninja's other jobs beside it); its precompiled header is the
# largest file it writes (about 60 MiB).
COMPILE_LIMITS = {"wall": 180.0, "cpu": 120, "as": 4 << 30, "fsize": 256 << 20}


@dataclass
class Lab:
    num: int        # 1
    dir: str        # "01_transforms"
    files: list     # body file names the reference has: ["transforms.cpp"]
    uses: tuple = ()  # the lower labs it uses (labs.toml): its library links those only

    @property
    def nn(self) -> str:
        return f"{self.num:02d}"


def reference_labs(repo: str) -> list[Lab]:
    """The labs of the registry (labs.toml) that have body files: named by solutions/
    (or labs/ in a student release)."""
    base = os.path.join(repo, "solutions")
    student_release = not os.path.isdir(base)
    if student_release:
        base = os.path.join(repo, "labs")
    try:
        entries = registry.load(registry.Path(repo) / "labs.toml")
    except registry.RegistryError as e:
        raise SystemExit(f"grade: {e}")
    labs = []
    for e in entries:
        folder = os.path.join(base, e.dir)
        if not os.path.isdir(folder):
            continue
        files = sorted(f for f in os.listdir(folder) if f.endswith(".cpp") and not f.endswith("_given.cpp")
                       and not (student_release and re.match(r"(demo|figures)", f)))
        if files:
            labs.append(Lab(e.number, e.dir, files, e.uses))
    return labs


def used_labs(labs: list[Lab], nums) -> list[int]:
    """The labs `nums` use, directly or through others, and `nums` themselves."""
    by, out, todo = {l.num: l for l in labs}, set(), list(nums)
    while todo:
        n = todo.pop()
        if n not in out and n in by:
            out.add(n)
            todo.extend(by[n].uses)
    return sorted(out)


# ---------------------------------------------------------------- submissions

def read_submission(path: str, labs: list[Lab]) -> tuple[dict, list[str]]:
    """{(lab dir, file name): bytes} for the files a submission may supply, and notes.

    Only labs/NN_topic/<name>.cpp files whose names the reference has are taken;
    headers, tests, CMake files and everything else are ignored. A folder or a
    .zip/.tar.gz archive; the lab folders may sit at any depth (labs/, repo root,
    a top folder in the archive). Archive members are read, never extracted, so
    absolute paths, '..' and links cannot write anywhere."""
    wanted = {(lab.dir, f) for lab in labs for f in lab.files}
    found: dict = {}
    notes: list[str] = []

    def offer(rel: str, read) -> None:
        parts = [p for p in rel.replace("\\", "/").split("/") if p not in ("", ".")]
        if len(parts) < 2 or ".." in parts:
            return
        key = (parts[-2], parts[-1])
        if key not in wanted:
            return
        depth = len(parts)
        if key in found and found[key][0] <= depth:
            return  # the shallowest copy wins (e.g. labs/ over a backup folder)
        data = read()
        if data is None:
            return
        if len(data) > MAX_SOURCE_BYTES:
            notes.append(f"{'/'.join(parts)}: larger than {MAX_SOURCE_BYTES // 1024} KiB, ignored")
            return
        found[key] = (depth, data)

    if os.path.isdir(path):
        for root, dirs, files in os.walk(path):
            dirs[:] = [d for d in dirs if not d.startswith(".") and d not in ("build", "out")]
            for f in files:
                full = os.path.join(root, f)
                if os.path.islink(full) or not os.path.isfile(full):
                    continue
                offer(os.path.relpath(full, path), lambda full=full: open(full, "rb").read(MAX_SOURCE_BYTES + 1))
    elif zipfile.is_zipfile(path):
        with zipfile.ZipFile(path) as z:
            for info in z.infolist():
                if info.is_dir():
                    continue
                offer(info.filename, lambda info=info: z.open(info).read(MAX_SOURCE_BYTES + 1))
    elif re.search(r"\.(tar(\.gz|\.xz|\.bz2)?|tgz)$", path) and tarfile.is_tarfile(path):
        with tarfile.open(path) as t:
            for m in t.getmembers():
                if m.isfile():
                    offer(m.name, lambda m=m: t.extractfile(m).read(MAX_SOURCE_BYTES + 1))
    else:
        raise SystemExit(f"grade: {path}: not a folder, .zip or .tar.gz")
    return {k: v[1] for k, v in found.items()}, notes


def submission_digest(files: dict) -> str:
    h = hashlib.sha256()
    for (d, f), data in sorted(files.items()):
        h.update(f"{d}/{f}\0{len(data)}\0".encode())
        h.update(data)
    return h.hexdigest()[:16]


# ---------------------------------------------------------------- the private build

@dataclass
class BuildResult:
    ok: dict = field(default_factory=dict)       # lab num -> test binary path, for labs that built
    servers: dict = field(default_factory=dict)  # lab num -> its lab server, for a split lab (remote_labs)
    errors: dict = field(default_factory=dict)   # lab num -> message (compile errors excerpt)


def remote_labs(repo: str) -> set:
    """The labs that are split (grader/remote/README.md): the ones with grader/remote/calls/labNN.inc,
    a file of the trusted tree. A student lab among them is tested by a program with none of
    the student's code in it, which calls labNN_server for every student function."""
    d = os.path.join(repo, "grader", "remote", "calls")
    try:
        names = os.listdir(d)
    except FileNotFoundError:
        return set()
    return {int(m.group(1)) for m in (re.fullmatch(r"lab(\d\d)\.inc", f) for f in names) if m}


def first_errors(log: str, max_lines: int = 25) -> str:
    """The first compiler errors with their context lines, without the ninja noise."""
    lines = log.splitlines()
    keep: list[str] = []
    seen: set = set()  # a linker repeats one undefined reference for every use
    for i, line in enumerate(lines):
        # (GNU ld's "multiple definition of" lines carry no "error": gold's do)
        if re.search(r"\b(error|undefined reference|fatal error|multiple definition of)\b", line):
            if line in seen:
                continue
            start = i
            # include the "In function ..." line before the first error
            if not keep and i > 0 and re.search(r"In (member )?function|In instantiation", lines[i - 1]):
                start = i - 1
            for ctx in lines[start:i + 4]:
                if ctx not in seen or not ctx.strip():
                    keep.append(ctx)
                    seen.add(ctx)
        if len(keep) >= max_lines:
            break
    if not keep:
        keep = [l for l in lines if l.strip() and not l.startswith("[")][-max_lines:]
    return "\n".join(keep[:max_lines])


def fast_build_options() -> dict:
    """CMake options of the grader's trees that only make the student's build faster
    (see grader/README.md, "Build speed"): a precompiled header per student lab
    library, -O1 for the student lab libraries (results are the same: no fast-math,
    -ffp-contract=off everywhere; the tests' time is mostly the tests' own code and
    common/, at -O3; the reference's lab libraries get the same -O1, so that the
    reference's run times compare like with like) and gold for linking. RASTERLAB_GRADER_CMAKE="K=V;K=V"
    overrides them (benchmarks: e.g. "RASTERLAB_PCH=OFF;RASTERLAB_STUDENT_OPT=")."""
    opts = {"RASTERLAB_PCH": "ON", "RASTERLAB_STUDENT_OPT": "-O1",
            "RASTERLAB_LINKER": "gold" if shutil.which("ld.gold") else ""}
    for item in filter(None, os.environ.get("RASTERLAB_GRADER_CMAKE", "").split(";")):
        k, _, v = item.partition("=")
        if not re.fullmatch(r"RASTERLAB_(PCH|STUDENT_OPT|LINKER)", k.strip()):
            raise SystemExit(f"grade: RASTERLAB_GRADER_CMAKE: {k!r} is not one of RASTERLAB_PCH, "
                             "RASTERLAB_STUDENT_OPT, RASTERLAB_LINKER")
        opts[k.strip()] = v.strip()
    # The reference's lab libraries (the reference tree, and lower labs with --isolated) are
    # compiled with the student's options, so their run times compare like with like.
    opts["RASTERLAB_REFERENCE_OPT"] = opts["RASTERLAB_STUDENT_OPT"]
    # No engine fast path stands in for a reference function: the reference's time
    # is the plain reference's, as the student's is the student's own code's.
    opts["RASTERLAB_FAST_PATHS"] = "OFF"
    return opts


class Tree:
    """One configured CMake tree for one variant (which labs come from the student).

    The student's files are written into tree/submission/ (RASTERLAB_LABS_DIR),
    only when their bytes changed, so Ninja recompiles just those libraries."""

    def __init__(self, repo: str, build_root: str, student_labs: list[int], labs: list[Lab], jobs: int,
                 slot: int = 0, compile_sandbox: dict | None = None):
        self.repo, self.labs, self.jobs = repo, labs, jobs
        self.compile_sandbox = compile_sandbox  # grader/cc_sandbox.py's config, or None
        key = "student-" + "-".join(str(n) for n in sorted(student_labs)) if student_labs else "reference"
        if slot:  # a parallel batch: one private tree per worker (ccache shares the objects)
            key += f".{slot}"
        self.dir = os.path.join(build_root, key)
        self.src = os.path.join(self.dir, "submission")
        self.student_labs = sorted(student_labs)
        os.makedirs(self.src, exist_ok=True)
        self._lock = open(os.path.join(self.dir, ".lock"), "w")
        fcntl.flock(self._lock, fcntl.LOCK_EX)  # one grader at a time per tree

    # The grader's own trees split the labs that can be (remote_labs); a student release's
    # tree (PresetTree) tests in one process, as its ./lab test does.
    remote = True

    def keeps_binaries(self) -> bool:
        """False: a binary left from another submission is deleted before each build."""
        return False

    def close(self) -> None:
        """Releases the tree's lock."""
        if not self._lock.closed:
            self._lock.close()

    def place(self, files: dict) -> dict:
        """Write the student's bodies; a missing file becomes an #error stub. Returns {lab: note}."""
        missing: dict = {}
        for lab in self.labs:
            if lab.num not in self.student_labs:
                continue
            os.makedirs(os.path.join(self.src, lab.dir), exist_ok=True)
            for f in lab.files:
                data = files.get((lab.dir, f))
                if data is None:
                    missing.setdefault(lab.num, []).append(f"{lab.dir}/{f}")
                    data = f'#error "grader: the submission has no {lab.dir}/{f}"\n'.encode()
                target = os.path.join(self.src, lab.dir, f)
                try:
                    with open(target, "rb") as fh:
                        if fh.read() == data:
                            continue
                except OSError:
                    pass
                tmp = target + ".tmp"
                with open(tmp, "wb") as fh:
                    fh.write(data)
                os.replace(tmp, target)  # a new mtime: Ninja sees the change
        return {n: "missing: " + ", ".join(v) for n, v in missing.items()}

    def configure(self, log) -> None:
        want = {
            "RASTERLAB_STUDENT_LABS": ";".join(str(n) for n in self.student_labs) or "none",
            "RASTERLAB_LABS_DIR": self.src,
            "RASTERLAB_COMMON_TESTS": "OFF",
            "RASTERLAB_HIDDEN_TESTS": "ON",
            "RASTERLAB_BUILD_TESTS": "ON",
            "RASTERLAB_SANITIZE": "OFF",
            "CMAKE_BUILD_TYPE": "Release",
            "RASTERLAB_DISCOVER_TESTS": "OFF",  # never run the student's program outside the sandbox
            "RASTERLAB_REMOTE_LABS": "ON" if self.remote else "OFF",
            **fast_build_options(),
            "RASTERLAB_STUDENT_COMPILE_LAUNCHER": "",
        }
        if self.compile_sandbox is not None and self.student_labs:
            cfg_path = os.path.join(self.dir, "cc-sandbox.json")
            cfg = {**self.compile_sandbox, "expose": [self.src]}
            tmp = cfg_path + ".tmp"
            with open(tmp, "w", encoding="utf-8") as f:
                json.dump(cfg, f, indent=1)
            os.replace(tmp, cfg_path)
            want["RASTERLAB_STUDENT_COMPILE_LAUNCHER"] = ";".join(
                [sys.executable, "-I", "-S", os.path.join(os.path.dirname(os.path.abspath(__file__)), "cc_sandbox.py"),
                 cfg_path])
        cache = os.path.join(self.dir, "CMakeCache.txt")
        fresh = []
        if os.path.exists(cache):
            text = open(cache, encoding="utf-8", errors="replace").read()
            home = re.search(r"^CMAKE_HOME_DIRECTORY:INTERNAL=(.*)$", text, re.M)
            if home and os.path.realpath(home.group(1)) != os.path.realpath(self.repo):
                # configured for another checkout (this one was moved or copied): from scratch
                fresh = ["--fresh"]
            elif all(re.search(rf"^{k}:\w+={re.escape(v)}$", text, re.M) for k, v in want.items()):
                return  # configured; Ninja re-runs CMake itself if a CMakeLists changed
        args = ["cmake", *fresh, "-S", self.repo, "-B", self.dir, "-G", "Ninja"] + \
            [f"-D{k}={v}" for k, v in want.items()]
        if shutil.which("ccache"):
            args.append("-DCMAKE_CXX_COMPILER_LAUNCHER=ccache")
        log(f"configuring {os.path.relpath(self.dir, self.repo) if self.dir.startswith(self.repo) else self.dir}")
        r = subprocess.run(args, capture_output=True, text=True)
        if r.returncode != 0:
            raise SystemExit(f"grade: cmake configure failed:\n{r.stdout[-3000:]}\n{r.stderr[-3000:]}")

    def _build(self, *targets: str) -> tuple[bool, str]:
        """One Ninja run for these targets; -k 0: every target that can be built is."""
        # CCACHE_BASEDIR: paths inside the repository become relative, so the trees of one
        # build root (all at the same depth) share ccache entries for identical sources.
        env = dict(os.environ, CCACHE_BASEDIR=self.repo)
        r = subprocess.run(["cmake", "--build", self.dir, "-j", str(self.jobs), "--target", *targets, "--",
                            "-k", "0"], capture_output=True, text=True, env=env)
        return r.returncode == 0, r.stdout + r.stderr

    def build(self, graded: list[int], log) -> BuildResult:
        """Every lab library (one broken lab cannot hide another's result) and test_labNN for
        each graded lab, in ONE Ninja run that keeps going past failures (-k 0), so the test
        programs link while other libraries still compile; each failure is given to its lab
        from Ninja's FAILED lines, a library's apart from a test program's."""
        res = BuildResult()
        use = used_labs(self.labs, graded)  # the labs the graded ones use, and they
        needed = [lab for lab in self.labs if lab.num in use]
        programs = []
        split = remote_labs(self.repo) if self.remote else set()
        for n in graded:
            lab = next(l for l in self.labs if l.num == n)
            exe = os.path.join(self.dir, "bin", f"test_lab{lab.nn}")
            server = os.path.join(self.dir, "bin", f"lab{lab.nn}_server") \
                if n in split and n in self.student_labs else None
            if self.student_labs and not self.keeps_binaries():
                # (the reference tree holds no submission: Ninja decides)
                for old in filter(None, (exe, server)):
                    try:
                        os.unlink(old)  # never run a binary left from another submission
                    except FileNotFoundError:
                        pass
            programs.append((n, lab, exe, server))
        targets = [f"lab{lab.nn}" for lab in needed] + [f"test_lab{lab.nn}" for _n, lab, _e, _s in programs] + \
            [f"lab{lab.nn}_server" for _n, lab, _e, srv in programs if srv]
        log(("building " if self.student_labs else "building the reference: ") + ", ".join(targets))
        ok, out = self._build(*targets)
        lib_failed, prog_failed = ({}, {}) if ok else failures_by_lab(out, split=True)
        if not ok and not lib_failed and not prog_failed:
            # a failure Ninja did not attribute: one library at a time
            for lab in needed:
                one_ok, one_out = self._build(f"lab{lab.nn}")
                if not one_ok:
                    lib_failed[lab.num] = one_out
        for lab in needed:
            if lab.num in lib_failed:
                who = "your code" if lab.num in self.student_labs else "the reference"
                res.errors[lab.num] = f"lab {lab.num} does not compile ({who}):\n" + first_errors(lib_failed[lab.num])
        for n, lab, exe, server in programs:
            broken = [m for m in used_labs(self.labs, [n]) if m != n and m in lib_failed]
            if n in res.errors:
                continue
            if broken:
                res.errors[n] = (f"lab {n} not graded: it builds on lab {broken[0]}, which does not compile "
                                 "(graded --cumulative; without it the reference's earlier labs are used)")
            elif server and os.path.exists(exe) and not os.path.exists(server):
                res.errors[n] = (f"lab {n}: your code does not link into the program that runs it "
                                 f"(lab{lab.nn}_server):\n" + first_errors(prog_failed.get(n, out)))
            elif os.path.exists(exe):
                res.ok[n] = exe
                if server:
                    res.servers[n] = server
            else:
                res.errors[n] = f"lab {n}: the tests do not link with your code:\n" + first_errors(prog_failed.get(n, out))
        return res


class PresetTree(Tree):
    """A student release's own build tree (build/student, configured by ./lab with the
    `student` preset): `./lab grade` there builds and grades the student's labs/ in
    place, in the same tree as `./lab test`, `demo`, `figures` and `render`. Nothing is
    copied: the submission is labs/ itself, and Ninja decides what to rebuild."""

    remote = False  # tested in one process, like its ./lab test (a student grading their own code)

    def __init__(self, repo: str, tree: str, labs: list[Lab], jobs: int):
        self.repo, self.labs, self.jobs = repo, labs, jobs
        self.dir = os.path.abspath(tree)
        self.src = os.path.join(repo, "labs")
        self.student_labs = [lab.num for lab in labs]
        if not os.path.isfile(os.path.join(self.dir, "CMakeCache.txt")):
            raise SystemExit(f"grade: {self.dir} is not a configured build tree (./lab build configures it)")
        self._lock = open(os.path.join(self.dir, ".grade.lock"), "w")
        fcntl.flock(self._lock, fcntl.LOCK_EX)

    def place(self, files: dict) -> dict:
        """Nothing to write (the files are labs/ itself); names the missing ones."""
        missing: dict = {}
        for lab in self.labs:
            for f in lab.files:
                if (lab.dir, f) not in files:
                    missing.setdefault(lab.num, []).append(f"{lab.dir}/{f}")
        return {n: "missing: " + ", ".join(v) for n, v in missing.items()}

    def configure(self, log) -> None:
        return None  # ./lab configured the preset

    def keeps_binaries(self) -> bool:
        return True


def failures_by_lab(log: str, split: bool = False):
    """{lab number: the Ninja output of its failed steps} from a `ninja -k 0` log: each
    "FAILED: <output>" line and what follows it up to the next step, given to the lab
    its output belongs to (labNN.dir/…, liblabNN.a, test_labNN…). split: two such
    dicts, the lab libraries' failures and the test programs' (test_labNN…, and a split
    lab's labNN_server, labNN_stubs, labNN_table)."""
    libs: dict = {}
    progs: dict = {}
    current = None
    for line in log.splitlines():
        if line.startswith("FAILED: "):
            m = re.search(r"\b(?:lib)?(test_)?lab(\d\d)(_server|_stubs|_table)?\b", line)
            current = None
            if m:
                prog = m.group(1) or m.group(3)  # a test program, or a split lab's server side
                current = (progs if prog and split else libs).setdefault(int(m.group(2)), [])
        elif re.match(r"^\[\d+/\d+\] ", line) or line.startswith("ninja: "):
            current = None
            continue
        if current is not None:
            current.append(line)
    libs = {k: "\n".join(v) + "\n" for k, v in libs.items()}
    progs = {k: "\n".join(v) + "\n" for k, v in progs.items()}
    return (libs, progs) if split else libs


# ---------------------------------------------------------------- the tests of a lab (from trusted sources)

def lab_tests(repo: str, lab: Lab) -> list[dict]:
    """[{name, tags, points, hidden, timeout, task, file}] parsed from tests/labNN (never
    from the binary, which contains student code): tools/course.py's parse_tests."""
    return course.parse_tests(repo, lab.nn)

#!/usr/bin/env python3
"""The compiler launcher of the student's lab libraries in the grader's trees (stdlib only).

  cc_sandbox.py CONFIG.json COMPILER ARGS...

CMake runs it in front of every compile of a student lab library (the target property
CXX_COMPILER_LAUNCHER, set from RASTERLAB_STUDENT_COMPILE_LAUNCHER: cmake/Rasterlab.cmake).
The compiler is trusted, the source is not: a source can read any file it can name
(#include, __has_include, .incbin) and can make the compiler run for hours, use all
memory or write a 4 GiB object. So the compile runs

  - in its own mount (and network, IPC) namespace, where the repository's secrets are
    empty folders: solutions/, the hidden tests, .git, every build tree and output
    (this one included: the test programs' sources hold the hidden tests), the
    submissions' own folders; what stays visible is the public tree (labs/, common/,
    engine/, tests' public files), the system, the submission's copy in this tree
    (read-only) and the object folder of the one target being built;
  - with a wall-clock limit (the process group is killed), a CPU limit, an address-space
    limit and a limit on the size of each file it writes, which the object folder and a
    private /tmp of limited size bound in all.

A compile over a limit fails with one line naming the limit, which the grader shows
as the lab's build error (the lab scores 0). Without namespaces (a kernel that allows
none to this user) the limits still apply and the config's `namespaces` is false: the
grader says so in its sandbox notes.

CONFIG.json (written by grader/build.py): {"hide": [...], "readonly": [...],
"namespaces": bool, "userns": bool, "limits": {"wall", "cpu", "as", "fsize"}}.
"""
from __future__ import annotations

import json
import os
import resource
import signal
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sandbox as SB  # noqa: E402  (the test sandbox: mount(), namespace flags)

CLONE_NEWIPC = 0x08000000


def target_dir(argv: list[str]) -> str | None:
    """The folder of the target being compiled (…/CMakeFiles/labNN.dir): the object, its
    dependency file and the precompiled header all live there."""
    for flag in ("-o", "-MF"):
        if flag in argv[:-1]:
            p = os.path.abspath(argv[argv.index(flag) + 1])
            while p != "/":
                if p.endswith(".dir") and os.path.basename(os.path.dirname(p)) == "CMakeFiles":
                    return p
                p = os.path.dirname(p)
    return None


def source_of(argv: list[str]) -> str:
    if "-c" in argv[:-1]:
        return os.path.basename(argv[argv.index("-c") + 1])
    return "?"


def enter(cfg: dict, keep_paths: list[tuple[str, bool]]) -> None:
    """In the child: namespaces, the hiding mounts, then the folders in `keep_paths` bound
    back at their paths (opened in the new namespace before anything is hidden: a bind
    mount's source must be a mount of the caller's namespace)."""
    flags = SB.CLONE_NEWNS | SB.CLONE_NEWNET | CLONE_NEWIPC
    uid, gid = os.getuid(), os.getgid()
    if cfg.get("userns"):
        flags |= SB.CLONE_NEWUSER
    SB.unshare(flags)
    if cfg.get("userns"):
        SB.map_ids(uid, gid, uid, gid)  # the same ids inside: the objects keep their owner
    SB.make_private()
    keep = [(os.open(p, os.O_PATH | os.O_DIRECTORY), p, w) for p, w in keep_paths]
    # A private /tmp first. A checkout under /tmp (or /var/tmp, /dev/shm) is bound back
    # at its path inside it, before the read-only and hiding mounts below apply to it.
    tmps = [t for t in ("/tmp", "/var/tmp", "/dev/shm") if os.path.isdir(t)]
    under_tmp = [(os.open(p, os.O_PATH | os.O_DIRECTORY), p) for p in cfg.get("readonly", [])
                 if os.path.isdir(p) and any(p == t or p.startswith(t + "/") for t in tmps)]
    for tmp in tmps:
        SB.mount("tmpfs", tmp, "tmpfs", SB.MS_NOSUID | SB.MS_NODEV, "size=512m,mode=1777")
    for fd, path in under_tmp:
        os.makedirs(path, exist_ok=True)
        SB.mount(f"/proc/self/fd/{fd}", path, None, SB.MS_BIND | SB.MS_REC)
        os.close(fd)
    for path in cfg.get("readonly", []):
        if os.path.isdir(path):
            SB.mount(path, path, None, SB.MS_BIND | SB.MS_REC)
            SB.mount(None, path, None, SB.MS_REMOUNT | SB.MS_BIND | SB.MS_RDONLY)
    for path in sorted(cfg.get("hide", []), key=len):
        if os.path.isdir(path):
            # writable so the kept folders' mount points can be made inside; nothing in it
            SB.mount("tmpfs", path, "tmpfs", SB.MS_NOSUID | SB.MS_NODEV, "size=1m,mode=755")
    for fd, path, writable in keep:
        os.makedirs(path, exist_ok=True)
        SB.mount(f"/proc/self/fd/{fd}", path, None, SB.MS_BIND)
        if not writable:
            SB.mount(None, path, None, SB.MS_REMOUNT | SB.MS_BIND | SB.MS_RDONLY)
        os.close(fd)


def main() -> int:
    if len(sys.argv) < 3:
        print("usage: cc_sandbox.py CONFIG.json COMPILER ARGS...", file=sys.stderr)
        return 2
    with open(sys.argv[1], encoding="utf-8") as f:
        cfg = json.load(f)
    argv = sys.argv[2:]
    lim = cfg["limits"]
    src = source_of(argv)
    cwd = os.getcwd()
    keep: list[tuple[str, bool]] = []
    if cfg.get("namespaces"):
        tdir = target_dir(argv)
        if tdir is None:
            print(f"{src}: error: grader: cannot tell which target this compile writes", file=sys.stderr)
            return 1
        keep = [(p, w) for p, w in [(p, False) for p in cfg.get("expose", [])] + [(tdir, True)] if os.path.isdir(p)]
    t0 = time.monotonic()
    pid = os.fork()
    if pid == 0:
        try:
            os.setpgid(0, 0)
            if cfg.get("namespaces"):
                enter(cfg, keep)
            os.chdir(cwd)  # the path again: the old cwd may be a folder now hidden
            resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
            resource.setrlimit(resource.RLIMIT_CPU, (lim["cpu"], lim["cpu"] + 1))
            resource.setrlimit(resource.RLIMIT_AS, (lim["as"], lim["as"]))
            resource.setrlimit(resource.RLIMIT_FSIZE, (lim["fsize"], lim["fsize"]))
            os.execvp(argv[0], argv)
        except BaseException as e:  # noqa: BLE001
            os.write(2, f"{src}: error: grader: the compile sandbox failed: {e}\n".encode())
        os._exit(127)
    deadline = t0 + lim["wall"]
    status = None
    while status is None:
        wpid, st = os.waitpid(pid, os.WNOHANG)
        if wpid:
            status = st
            break
        if time.monotonic() > deadline:
            try:
                os.killpg(pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            os.waitpid(pid, 0)
            print(f"{src}: error: grader: compiling took more than {lim['wall']:g} s (the build's wall-clock "
                  "limit): stopped", file=sys.stderr)
            return 1
        time.sleep(0.05)
    ru = resource.getrusage(resource.RUSAGE_CHILDREN)
    code = os.WEXITSTATUS(status) if os.WIFEXITED(status) else 128 + os.WTERMSIG(status)
    if code != 0:
        if ru.ru_utime + ru.ru_stime >= lim["cpu"] - 0.5:
            print(f"{src}: error: grader: compiling used more than {lim['cpu']} s of CPU time (the build's "
                  "limit): stopped", file=sys.stderr)
        else:
            print(f"{src}: note: grader: compiles run with at most {lim['as'] >> 20} MiB of memory and "
                  f"write files of at most {lim['fsize'] >> 20} MiB", file=sys.stderr)
    return code


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The launcher that runs ONE untrusted test process for grade.py (stdlib only).

  sandbox.py CONFIG_FD

CONFIG_FD is an inherited descriptor holding a JSON object (see runner.py):
exe, argv, env, cwd, limits, uid/gid to drop to, paths to hide or make read-only,
which namespaces to use, and status_fd, the descriptor this launcher writes its
verdict of the process (exit code or signal) to. Student code never sees
CONFIG_FD or status_fd: both are close-on-exec, so they are gone before the
test binary's first instruction (static initialisers included).

Process tree with namespaces (root, or a kernel that allows user namespaces):

  launcher (host)          unshare(mount, net, pid, ipc[, user]); fork
    └─ init (pid 1)        mounts: tmpfs over secrets, read-only binds, a fresh /proc;
         │                 fork; reaps everything; exits when the test ends, which
         │                 makes the kernel kill every process left in the namespace
         └─ test (pid 2)   rlimits, setgid/setuid nobody, no capabilities, PDEATHSIG, fexecve(test)

Without namespaces the same code runs with the init level left out; grade.py
then relies on the process group (and RLIMIT_NPROC) to end stray children.
"""
from __future__ import annotations

import ctypes
import fcntl
import json
import os
import resource
import signal
import sys
import traceback

CLONE_NEWNS = 0x00020000
CLONE_NEWIPC = 0x08000000
CLONE_NEWUSER = 0x10000000
CLONE_NEWPID = 0x20000000
CLONE_NEWNET = 0x40000000
MS_RDONLY = 1
MS_NOSUID = 2
MS_NODEV = 4
MS_REMOUNT = 32
MS_BIND = 4096
MS_REC = 16384
MS_PRIVATE = 1 << 18
PR_SET_PDEATHSIG = 1
PR_CAPBSET_DROP = 24
PR_SET_NO_NEW_PRIVS = 38
SECBIT_NOROOT = 1 << 0
SECBIT_NOROOT_LOCKED = 1 << 1
SECBIT_NO_SETUID_FIXUP = 1 << 2
SECBIT_NO_SETUID_FIXUP_LOCKED = 1 << 3
PR_SET_SECUREBITS = 28

_libc = ctypes.CDLL(None, use_errno=True)
_libc.mount.argtypes = [ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p, ctypes.c_ulong, ctypes.c_void_p]


def _check(rc: int, what: str) -> None:
    if rc != 0:
        e = ctypes.get_errno()
        raise OSError(e, f"{what}: {os.strerror(e)}")


def mount(src, target, fstype, flags, data=None) -> None:
    enc = lambda s: s.encode() if isinstance(s, str) else s  # noqa: E731
    _check(_libc.mount(enc(src), enc(target), enc(fstype), flags, enc(data)), f"mount {target}")


def unshare(flags: int) -> None:
    _check(_libc.unshare(flags), "unshare")


def enter_namespaces(cfg: dict) -> None:
    """unshare() as configured; maps our uid to root inside a new user namespace."""
    flags = CLONE_NEWNS | CLONE_NEWNET | CLONE_NEWPID | CLONE_NEWIPC
    user = cfg.get("userns", False)
    uid, gid = os.getuid(), os.getgid()
    if user:
        flags |= CLONE_NEWUSER
    unshare(flags)
    if user:
        map_ids(0, 0, uid, gid)


def map_ids(inside_uid: int, inside_gid: int, uid: int, gid: int) -> None:
    """In a new user namespace: our uid/gid appear as inside_uid/inside_gid (no groups)."""
    with open("/proc/self/setgroups", "w") as f:
        f.write("deny")
    with open("/proc/self/uid_map", "w") as f:
        f.write(f"{inside_uid} {uid} 1")
    with open("/proc/self/gid_map", "w") as f:
        f.write(f"{inside_gid} {gid} 1")


def make_private() -> None:
    """Nothing mounted in this namespace may propagate out: every mount private. Where "/"
    is not a mount point (a chroot, such as a fresh Debian root made with debootstrap),
    EINVAL: then each mount point this root can see is made private one by one (the
    mount that holds the chroot itself cannot be named from inside it; a chroot made in
    a private mount namespace, as tools that make them do, has nothing to propagate to)."""
    try:
        mount(None, "/", None, MS_REC | MS_PRIVATE)
        return
    except OSError as e:
        if e.errno != 22:
            raise
    with open("/proc/self/mountinfo", encoding="utf-8", errors="replace") as f:
        points = [line.split()[4] for line in f if len(line.split()) > 4]
    for point in sorted(set(points), key=len):
        try:
            mount(None, point.encode().decode("unicode_escape"), None, MS_REC | MS_PRIVATE)
        except OSError:
            pass


def setup_mounts(cfg: dict) -> None:
    """Inside the new mount namespace: hide secrets, protect files, fresh /proc."""
    make_private()
    for path in cfg.get("readonly", []):
        if os.path.isdir(path):
            mount(path, path, None, MS_BIND | MS_REC)
            mount(None, path, None, MS_REMOUNT | MS_BIND | MS_RDONLY)
    for path in cfg.get("hide", []):
        if os.path.isdir(path):
            # An empty, read-only tmpfs: the folder is there but holds nothing.
            mount("tmpfs", path, "tmpfs", MS_RDONLY | MS_NOSUID | MS_NODEV, "size=4k,mode=555")
    # A private, empty /tmp (and /var/tmp, /dev/shm) with the test's scratch folder:
    # nothing written there outlives the namespace or reaches another test.
    for tmp in ("/tmp", "/var/tmp", "/dev/shm"):
        if os.path.isdir(tmp):
            mount("tmpfs", tmp, "tmpfs", MS_NOSUID | MS_NODEV, "size=256m,mode=1777")
    os.makedirs(cfg["cwd"], mode=0o700, exist_ok=True)
    if cfg.get("uid") is not None:
        os.chown(cfg["cwd"], cfg["uid"], cfg["gid"])
    inside = cfg.get("report_inside")
    if inside:  # where the test writes image reports; copied out by init afterwards
        os.makedirs(inside, mode=0o700, exist_ok=True)
        if cfg.get("uid") is not None:
            os.chown(inside, cfg["uid"], cfg["gid"])
    # /proc of this pid namespace only: the grader's command line and the other
    # processes of the machine are out of sight.
    mount("proc", "/proc", "proc", MS_NOSUID | MS_NODEV)


REPORT_NAME_MAX = 64
REPORT_FILES_MAX = 48
REPORT_FILE_BYTES = 16 << 20
CODEC_MODULE = "librasterlab_image_codec.so"  # common/codec/codec.hpp, kModuleName
# The variables that name the descriptors of the files passed to the test (common/src/fd_env.hpp).
CODEC_FD_VAR, ASSETS_FD_VAR = "RASTERLAB_IMAGE_CODEC_FD", "RASTERLAB_ASSETS_FD"
REMOTE_FD_VAR = "RASTERLAB_REMOTE_FD"  # a split lab's call socket (grader/remote/remote.hpp, kFdVariable)
# This repository's common/assets (rasterlab::assets_dir(), common/src/assets.cpp).
ASSETS_DIR = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "common", "assets")
REPORT_DIRS_MAX = 256


def copy_reports(inside: str, host_fd: int) -> None:
    """After the test ended (init only): copy the image reports it wrote into its private,
    size-capped /tmp out to the grader's folder. Regular files only, never links, capped.
    A test server's children write one numbered folder each (inside/<seq>/): those are
    copied into host/<seq>/ (at most REPORT_DIRS_MAX of them)."""
    try:
        # Numbered folders in test order (numerically: "1000" after "257").
        names = sorted(os.listdir(inside), key=lambda n: (0, int(n), n) if n.isdigit() and len(n) < 12 else (1, 0, n))
    except OSError:
        return
    copied = 0
    dirs = 0
    for name in names:
        if name.isdigit() and len(name) < 12 and dirs >= REPORT_DIRS_MAX:
            # Only failed image tests write reports, so a server reaching the cap is far
            # beyond any lab's size; say so rather than drop reports unseen.
            if dirs == REPORT_DIRS_MAX:
                print(f"grader sandbox: more than {REPORT_DIRS_MAX} report folders; {name} and later not copied",
                      file=sys.stderr)
                dirs += 1
            continue
        if name.isdigit() and len(name) < 12:
            try:
                st = os.lstat(os.path.join(inside, name))
                if st.st_mode & 0o170000 != 0o040000:
                    continue
                os.mkdir(name, 0o755, dir_fd=host_fd)
                sub = os.open(name, os.O_RDONLY | os.O_DIRECTORY | os.O_NOFOLLOW, dir_fd=host_fd)
            except OSError:
                continue
            try:
                dirs += 1
                copy_reports(os.path.join(inside, name), sub)
            finally:
                os.close(sub)
            continue
        if copied >= REPORT_FILES_MAX or len(name) > REPORT_NAME_MAX or not name.replace("_", "").replace(
                ".", "").isalnum():
            continue
        try:
            src = os.open(os.path.join(inside, name), os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
        except OSError:
            continue
        try:
            st = os.fstat(src)
            if not (st.st_mode & 0o170000 == 0o100000) or st.st_size > REPORT_FILE_BYTES:
                continue
            dst = os.open(name, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW, 0o644, dir_fd=host_fd)
            try:
                left = REPORT_FILE_BYTES
                while left > 0:
                    chunk = os.read(src, min(left, 1 << 20))
                    if not chunk:
                        break
                    os.write(dst, chunk)
                    left -= len(chunk)
            finally:
                os.close(dst)
            copied += 1
        except OSError:
            pass
        finally:
            os.close(src)


class _CapHeader(ctypes.Structure):
    _fields_ = [("version", ctypes.c_uint32), ("pid", ctypes.c_int)]


class _CapData(ctypes.Structure):
    _fields_ = [("effective", ctypes.c_uint32), ("permitted", ctypes.c_uint32), ("inheritable", ctypes.c_uint32)]


def drop_capabilities() -> None:
    """Without a user to drop to (the grader is not root, so the test is "root" of its own
    user namespace): no capability survives into the test, so it cannot unmount what hides
    the secrets, remount the repository writable or mount anything. The bounding set is
    emptied, root gets no capabilities back at exec (securebits, locked), the current sets
    are cleared and no_new_privs is set."""
    for cap in range(64):
        if _libc.prctl(PR_CAPBSET_DROP, cap, 0, 0, 0) != 0 and ctypes.get_errno() == 22:  # EINVAL: no such cap
            break
    bits = SECBIT_NOROOT | SECBIT_NOROOT_LOCKED | SECBIT_NO_SETUID_FIXUP | SECBIT_NO_SETUID_FIXUP_LOCKED
    _check(_libc.prctl(PR_SET_SECUREBITS, bits, 0, 0, 0), "prctl(PR_SET_SECUREBITS)")
    hdr = _CapHeader(0x20080522, 0)  # _LINUX_CAPABILITY_VERSION_3: two data structs
    data = (_CapData * 2)()
    _check(_libc.capset(ctypes.byref(hdr), data), "capset")
    _check(_libc.prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0), "prctl(PR_SET_NO_NEW_PRIVS)")


def become_test(cfg: dict, exe_fd: int) -> None:
    """In the forked child: limits, identity, then the test binary. Never returns."""
    lim = cfg["limits"]
    resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    resource.setrlimit(resource.RLIMIT_CPU, (lim["cpu"], lim["cpu"] + 1))
    resource.setrlimit(resource.RLIMIT_AS, (lim["as"], lim["as"]))
    resource.setrlimit(resource.RLIMIT_FSIZE, (lim["fsize"], lim["fsize"]))
    resource.setrlimit(resource.RLIMIT_NOFILE, (256, 256))
    resource.setrlimit(resource.RLIMIT_NPROC, (lim["nproc"], lim["nproc"]))
    os.chdir(cfg["cwd"])
    if cfg.get("uid") is not None:
        os.setgroups([])
        os.setgid(cfg["gid"])
        os.setuid(cfg["uid"])
    elif cfg.get("namespaces"):
        drop_capabilities()  # the user namespace's "root" (setuid above leaves none to drop)
    # After setuid (which clears it): die with the supervisor.
    _libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    passed = dict(cfg.get("passed_fds", {}))
    for var, fd in passed.items():  # out of the way of the XML's number first
        if fd == cfg.get("xml_fd"):
            passed[var] = fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 3)
    src = cfg.get("xml_src_fd")
    if src is not None:  # the XML file (or a test server's socket) at its number, open across exec
        if src == cfg["xml_fd"]:
            os.set_inheritable(src, True)
        else:
            os.dup2(src, cfg["xml_fd"], inheritable=True)
            os.close(src)
    os.set_inheritable(0, True)
    os.set_inheritable(1, True)
    os.set_inheritable(2, True)
    env = dict(cfg["env"])
    for var, fd in passed.items():
        os.set_inheritable(fd, True)
        env[var] = str(fd)
    os.execve(exe_fd, cfg["argv"], env)


def supervise(cfg: dict, exe_fd: int, status_fd: int, is_init: bool) -> int:
    """Fork the test, wait for it (reaping orphans when pid 1), report its end."""
    pid = os.fork()
    if pid == 0:
        try:
            become_test(cfg, exe_fd)
        except BaseException as e:  # noqa: BLE001 - report any setup failure

            os.write(2, f"grader sandbox: cannot start the test: {e}\n{traceback.format_exc()}".encode())
        os._exit(127)
    for key in ("xml_src_fd", "remote_src_fd"):
        src = cfg.get(key)
        if src is not None:  # only the test keeps it (a test server's socket must see EOF when it dies)
            try:
                os.close(src)
            except OSError:
                pass
    while True:
        try:
            wpid, status, ru = os.wait4(-1, 0)
        except ChildProcessError:
            return 1
        if wpid == pid:
            break
    verdict = {"cpu": ru.ru_utime + ru.ru_stime, "maxrss_kib": ru.ru_maxrss}
    if os.WIFSIGNALED(status):
        verdict["signal"] = os.WTERMSIG(status)
    else:
        verdict["exit"] = os.WEXITSTATUS(status)
    os.write(status_fd, (json.dumps(verdict) + "\n").encode())
    os.close(status_fd)
    # Returning ends pid 1, and with it every process still in the namespace.
    return 0


def main() -> int:
    cfg_fd = int(sys.argv[1])
    with os.fdopen(cfg_fd, "rb") as f:
        cfg = json.loads(f.read())
    status_fd = cfg["status_fd"]
    os.set_inheritable(status_fd, False)
    exe_fd = os.open(cfg["exe"], os.O_RDONLY | os.O_CLOEXEC)
    # Files the test's uid may not reach (a tree under a 0700 folder), opened here like the
    # program itself and passed by number: the image codec module beside the program
    # (common/codec/codec.hpp) and the course's assets (rasterlab::assets_dir()); and, for a
    # split lab's test run with --no-server, the call socket the grader handed over.
    cfg["passed_fds"] = {}
    if cfg.get("remote_src_fd") is not None:
        cfg["passed_fds"][REMOTE_FD_VAR] = cfg["remote_src_fd"]
    for var, path, flags in ((CODEC_FD_VAR, os.path.join(os.path.dirname(cfg["exe"]), CODEC_MODULE), 0),
                             (ASSETS_FD_VAR, ASSETS_DIR, os.O_DIRECTORY)):
        try:
            cfg["passed_fds"][var] = os.open(path, os.O_RDONLY | os.O_CLOEXEC | flags)
        except OSError:
            pass
    if not cfg.get("namespaces"):
        return supervise(cfg, exe_fd, status_fd, is_init=False)
    enter_namespaces(cfg)
    report_fd = None
    if cfg.get("report_host"):  # opened before any mount hides it
        report_fd = os.open(cfg["report_host"], os.O_RDONLY | os.O_DIRECTORY | os.O_CLOEXEC)
    init = os.fork()
    if init == 0:
        code = 1
        try:
            setup_mounts(cfg)
            code = supervise(cfg, exe_fd, status_fd, is_init=True)
            if report_fd is not None:
                copy_reports(cfg["report_inside"], report_fd)
        except BaseException as e:  # noqa: BLE001
            os.write(2, f"grader sandbox: {e}\n".encode())
        os._exit(code)
    os.close(status_fd)
    for key in ("xml_src_fd", "remote_src_fd"):
        if cfg.get(key) is not None:
            os.close(cfg[key])
    _, status = os.waitpid(init, 0)
    return os.WEXITSTATUS(status) if os.WIFEXITED(status) else 1


if __name__ == "__main__":
    sys.exit(main())

"""Runs one TEST_CASE of a test binary in its own sandboxed process and decides,
from evidence the student code cannot produce by accident, whether it passed.

The verdict (see README.md, "Why a pass is a pass"):
  pass  = the launcher saw the test exit with status 0
      AND Catch2's XML report, written to a file the grader opened and handed
          over as a descriptor, is complete (the run reached its end: </Catch>,
          </Catch2TestRun> with Catch2 v3)
      AND that report carries this run's random nonce (given as the run name)
      AND it holds exactly the one requested test case, with
          <OverallResult success="true"> and no failed assertion.
exit(0) or _exit(0) from inside the code under test leaves the XML without its
end; printing "All tests passed" goes to stdout, which is never trusted.
"""
from __future__ import annotations

import json
import os
import pwd
import re
import secrets
import selectors
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

HERE = os.path.dirname(os.path.abspath(__file__))
SANDBOX = os.path.join(HERE, "sandbox.py")

KEEP_OUTPUT = 64 * 1024       # bytes of stdout+stderr kept for the report
KILL_OUTPUT = 4 * 1024 * 1024  # beyond this the test is killed
GIB = 1024 ** 3


@dataclass
class Limits:
    timeout: float = 10.0         # wall clock and CPU seconds
    address_space: int = 2 * GIB
    file_size: int = 64 * 1024 ** 2
    nproc: int = 64


@dataclass
class Outcome:
    passed: bool
    status: str                  # passed | failed | crashed | timeout | cpu_limit | output_limit | exited_early | error
    message: str                 # one paragraph for the report
    output: str = ""             # the process's own stdout+stderr (capped)
    seconds: float = 0.0
    details: dict = field(default_factory=dict)


@dataclass
class SandboxPlan:
    """Decided once per grading run (see detect())."""
    namespaces: bool = False
    userns: bool = False
    uid: int | None = None
    gid: int | None = None
    hide: list = field(default_factory=list)
    readonly: list = field(default_factory=list)
    notes: list = field(default_factory=list)


def _nobody() -> tuple[int, int] | None:
    try:
        pw = pwd.getpwnam("nobody")
        return pw.pw_uid, pw.pw_gid
    except KeyError:
        return None


def detect(hide: list[str], readonly: list[str]) -> SandboxPlan:
    """Which isolation this machine allows: tried once with /bin/true."""
    plan = SandboxPlan(hide=[p for p in hide if os.path.isdir(p)],
                       readonly=[p for p in readonly if os.path.isdir(p)])
    if os.geteuid() == 0:
        ids = _nobody()
        if ids:
            plan.uid, plan.gid = ids
        else:
            plan.notes.append("no user 'nobody': tests run as root, RLIMIT_NPROC is not enforced")
    for userns in ([False] if os.geteuid() == 0 else [True]):
        plan.namespaces, plan.userns = True, userns
        probe = run_process(plan, shutil.which("true") or "/bin/true", ["true"], {}, tempfile.gettempdir(),
                            Limits(timeout=10), xml_path=None)
        if probe.get("exit") == 0:
            return plan
        plan.notes.append("namespaces unavailable (" + str(probe.get("launcher_error") or probe)[:200] +
                          "): no network/mount isolation; the process group and rlimits still apply")
    plan.namespaces = plan.userns = False
    return plan


def start_launcher(plan: SandboxPlan, exe: str, argv: list[str], env: dict, cwd: str, limits: Limits,
                   keep_fd: int | None, keep_at: int, report: tuple | None = None,
                   cpu_seconds: int | None = None, remote_fd: int | None = None) -> tuple[subprocess.Popen, int]:
    """Start sandbox.py for one process (a test run, or a test server): it gets the
    descriptor keep_fd (the XML file, or the server's socket) at number keep_at, and
    "@XMLFD@" in argv becomes that number; remote_fd (a split lab's call socket, for a test
    run with --no-server) is passed as it is, named by RASTERLAB_REMOTE_FD. Returns (launcher,
    read end of its status pipe); keep_fd and remote_fd are closed here (the caller's copies)."""
    status_r, status_w = os.pipe()
    cfg_r, cfg_w = os.pipe()
    cfg = {
        "exe": exe, "argv": [a.replace("@XMLFD@", str(keep_at)) for a in argv], "env": env, "cwd": cwd,
        "limits": {"cpu": cpu_seconds or max(1, int(limits.timeout + 0.999)), "as": limits.address_space,
                   "fsize": limits.file_size, "nproc": limits.nproc},
        "uid": plan.uid, "gid": plan.gid, "namespaces": plan.namespaces, "userns": plan.userns,
        "hide": plan.hide, "readonly": plan.readonly, "status_fd": status_w, "xml_fd": keep_at,
    }
    if report and plan.namespaces:  # (host folder, folder inside the sandbox)
        cfg["report_host"], cfg["report_inside"] = report
    pass_fds = [status_w, cfg_r]
    if keep_fd is not None:
        pass_fds.append(keep_fd)
        cfg["xml_src_fd"] = keep_fd
    if remote_fd is not None:
        pass_fds.append(remote_fd)
        cfg["remote_src_fd"] = remote_fd
    data = json.dumps(cfg).encode()
    proc = subprocess.Popen([sys.executable, "-I", "-S", SANDBOX, str(cfg_r)], stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, pass_fds=pass_fds,
                            start_new_session=True, close_fds=True)
    os.close(status_w)
    os.close(cfg_r)
    for fd in (keep_fd, remote_fd):
        if fd is not None:
            os.close(fd)
    with os.fdopen(cfg_w, "wb") as f:  # small: fits the pipe buffer
        f.write(data)
    return proc, status_r


def run_process(plan: SandboxPlan, exe: str, argv: list[str], env: dict, cwd: str, limits: Limits,
                xml_path: str | None, report: tuple | None = None, remote_fd: int | None = None) -> dict:
    """Start the launcher, enforce wall clock and output caps, kill the whole group.

    Returns {"exit"|"signal", "cpu", "output", "truncated", "killed": reason or None,
    "seconds"}."""
    xml_fd_child = 20 + secrets.randbelow(200)  # below RLIMIT_NOFILE (256)  # where the test finds the XML file
    xml_file = None
    if xml_path:
        xml_file = os.open(xml_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        if plan.uid is not None:
            os.fchown(xml_file, plan.uid, plan.gid)
    t0 = time.monotonic()
    proc, status_r = start_launcher(plan, exe, argv, env, cwd, limits, xml_file, xml_fd_child, report,
                                    remote_fd=remote_fd)
    out = bytearray()
    total = 0
    killed = None
    sel = selectors.DefaultSelector()
    sel.register(proc.stdout, selectors.EVENT_READ)
    deadline = t0 + limits.timeout + 1.0  # +1 s: python start-up of the launcher
    stdout_open = True
    while stdout_open:
        left = deadline - time.monotonic()
        if left <= 0:
            killed = "timeout"
            break
        if proc.poll() is not None and not sel.select(0):
            break
        for _key, _ in sel.select(min(left, 0.2)):
            chunk = os.read(proc.stdout.fileno(), 65536)
            if not chunk:
                stdout_open = False
                break
            total += len(chunk)
            if len(out) < KEEP_OUTPUT:
                out += chunk[: KEEP_OUTPUT - len(out)]
            if total > KILL_OUTPUT:
                killed = "output"
                stdout_open = False
                break
    _kill_group(proc)
    try:
        proc.wait(timeout=5)
    except subprocess.TimeoutExpired:
        pass
    sel.close()
    proc.stdout.close()
    with os.fdopen(status_r, "rb") as f:
        raw = f.read().decode("utf-8", "replace").strip()
    result = {"output": out.decode("utf-8", "replace"), "truncated": total > len(out), "killed": killed,
              "seconds": time.monotonic() - t0, "bytes": total}
    if raw:
        try:
            result.update(json.loads(raw.splitlines()[-1]))
        except ValueError:
            result["launcher_error"] = raw
    else:
        result["launcher_error"] = result["output"][-400:] or f"launcher exit {proc.returncode}"
    return result


def _kill_group(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


# ---------------------------------------------------------------- Catch2

CATCH2_VERSION_FILE = "catch2-version.txt"


def catch2_major(exe: str) -> int:
    """The Catch2 major version (2 or 3) the test program `exe` is built with, from the file
    CMake writes beside it (tests/CMakeLists.txt) when it configures the tree: never from
    the program, which holds student code. The two differ in their command line (the
    colour option) and in their XML report (judge_xml)."""
    path = os.path.join(os.path.dirname(os.path.abspath(exe)), CATCH2_VERSION_FILE)
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read(64).strip()
    except OSError as e:
        raise RuntimeError(f"grader: {path}: {e.strerror} (configure the tree again)") from None
    m = re.fullmatch(r"([23])\.\d+(\.\d+)*", text)
    if not m:
        raise RuntimeError(f"grader: {path}: {text!r} is not a Catch2 2.x or 3.x version")
    return int(m.group(1))


def catch_no_colour(major: int) -> list[str]:
    """Catch2's option for plain output (v3 renamed v2's)."""
    return ["--colour-mode", "none"] if major >= 3 else ["--use-colour", "no"]


def catch_test_spec(name: str) -> str:
    """A Catch2 test spec that matches exactly this name (special characters escaped).
    v2.13 and v3 parse test specs alike: backslash escapes, ',' separates, '[' starts a
    tag, '"' quotes, a leading '~' excludes, '*' at either end is a wildcard."""
    return re.sub(r'([\\,\[\]*~"])', r"\\\1", name)


_CONTROL = re.compile(r"[\x00-\x08\x0b-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]")


def printable(text: str, limit: int | None = None, newlines: bool = False) -> str:
    """Text a test (or the student's compiler output) wrote, safe for a terminal: no
    control characters (no escape sequences, carriage returns, bidi overrides), and
    unless `newlines`, no line breaks either (a message is one line of the summary);
    cut to `limit` characters."""
    if not newlines:
        text = re.sub(r"[\r\n\t]+", " ", text)
    text = _CONTROL.sub("?", text.replace("\t", " "))  # (tabs kept as spaces with newlines=True)
    if limit is not None and len(text) > limit:
        text = text[:limit - 3] + "..."
    return text


def _text(el: ET.Element | None) -> str:
    return (el.text or "").strip() if el is not None else ""


def failure_messages(case: ET.Element) -> list[str]:
    """Every failed assertion, exception and fatal condition in a <TestCase>, with its section path."""
    msgs: list[str] = []

    def walk(el: ET.Element, sections: list[str]) -> None:
        for child in el:
            tag = child.tag
            where = f"{os.path.basename(child.get('filename', '?'))}:{child.get('line', '?')}"
            prefix = (" / ".join(sections) + ": ") if sections else ""
            if tag == "Section":
                walk(child, sections + [child.get("name", "?")])
            elif tag == "Expression" and child.get("success") == "false":
                orig, exp = _text(child.find("Original")), _text(child.find("Expanded"))
                kind = child.get("type", "CHECK")
                msg = f"{prefix}{where}: {kind}( {orig} ) with expansion: {exp}"
                exc = child.find("Exception")
                fatal = child.find("FatalErrorCondition")
                if exc is not None and child.get("type") is None:
                    # Catch2 v3: an exception outside any assertion is an <Expression>
                    # without a type ("{Unknown expression after the reported line}")
                    # around the <Exception> (v2 writes the <Exception> alone).
                    msgs.append(f"{prefix}{where}: unexpected exception: {_text(exc)}")
                    continue
                if exc is not None:
                    # CHECK_THROWS_AS / _WITH / _MATCHES: the exception was not the expected one.
                    what = "threw an exception of another type" if kind.endswith("THROWS_AS") else \
                        "threw an exception the matcher rejects" if "THROWS_" in kind else "threw"
                    msg = f"{prefix}{where}: {kind}( {orig} ) {what}: {_text(exc)}"
                elif "THROWS" in kind and "NOTHROW" not in kind:
                    # Catch2's XML has no reason of its own here: the expansion is the expression
                    # itself when nothing was thrown, and the matcher's text when a message failed it.
                    msg = (f"{prefix}{where}: {kind}( {orig} ): no exception was thrown where one was expected"
                           if exp == orig else f"{prefix}{where}: {kind}( {orig} ): the exception did not match: {exp}")
                if fatal is not None:
                    msg = f"{prefix}{where}: fatal error: {_text(fatal)} (during {kind}( {orig} ))"
                infos = [_text(i) for i in child.findall("Info")]
                if infos:
                    msg += " [" + "; ".join(infos) + "]"
                msgs.append(msg)
            elif tag == "Exception":
                msgs.append(f"{prefix}{where}: unexpected exception: {_text(child)}")
            elif tag == "FatalErrorCondition":
                msgs.append(f"{prefix}{where}: fatal error: {_text(child)}")
            elif tag == "Failure":
                msgs.append(f"{prefix}{where}: FAIL: {_text(child)}")
    walk(case, [])
    return msgs


def judge_xml(path: str, name: str, nonce: str, major: int) -> tuple[bool, list[str], str, str]:
    """(complete_and_passed, failure messages, problem, captured stdout) from Catch2's XML.

    `major` is the Catch2 version of the program (catch2_major): the report's shape is
    decided by the build, not by the report. v2: <Catch name=NONCE> holding one <Group>
    with the <TestCase> and the run's <OverallResults>. v3: <Catch2TestRun name=NONCE>
    holding the <TestCase> and <OverallResults> directly, no <Group>, and counts of
    skipped tests (SKIP()): a skipped test has not passed.

    Catch2's XML reporter captures std::cout/std::cerr of the test case into
    <StdOut>/<StdErr>, so a flood printed with iostreams lands in this file."""
    try:
        if os.path.getsize(path) > KILL_OUTPUT:
            return False, [], "output_limit", ""
        with open(path, "rb") as f:
            data = f.read()
    except OSError as e:
        return False, [], f"no Catch2 report ({e})", ""
    if not data.strip():
        return False, [], "no Catch2 report (the process ended before the test ran)", ""
    try:
        root = ET.fromstring(data)
    except ET.ParseError:
        # Truncated: Catch2 never reached the end of the run.
        return (False, _partial_messages(data),
                "the Catch2 report is incomplete: the process ended inside the test", "")
    if root.tag != ("Catch2TestRun" if major >= 3 else "Catch") or root.get("name") != nonce:
        return False, [], "the Catch2 report is not the one this grader asked for", ""
    captured = ""
    for tag in ("StdOut", "StdErr"):
        for el in root.iter(tag):
            captured += (el.text or "")[:KEEP_OUTPUT]
    groups = root.findall("Group")
    if major >= 3:
        run = None if groups else root  # the element holding the test cases and the totals
    else:
        run = groups[0] if len(groups) == 1 else None
    cases = run.findall("TestCase") if run is not None else []
    if run is None or len(cases) != 1 or cases[0].get("name") != name:
        got = ", ".join(c.get("name", "?") for c in cases) or "none"
        return False, [], f"the run did not execute exactly this test case (ran: {got})", captured
    case = cases[0]
    res = case.find("OverallResult")
    totals = run.find("OverallResults")
    msgs = failure_messages(case)
    if res is None or totals is None:
        return False, msgs, "the Catch2 report has no result for the test case", captured
    if major >= 3 and (res.get("skips", "0") != "0" or totals.get("skips", "0") != "0"):
        return False, msgs, "the test case was skipped", captured
    ok = res.get("success") == "true" and totals.get("failures") == "0"
    return ok, msgs, "" if ok else "assertions failed", captured


PARTIAL_SCAN = 256 * 1024  # bytes of a truncated report read for its failures
PARTIAL_MAX = 20           # failures taken from it


def _between(text: str, start: int, open_tag: str, close_tag: str, stop: int) -> tuple[str, int] | None:
    """The text of the first open_tag ... close_tag at or after start and before stop, and
    the end of close_tag. str.find only: linear in the text whatever it holds."""
    i = text.find(open_tag, start, stop)
    if i < 0:
        return None
    j = text.find(">", i, stop)
    k = text.find(close_tag, j + 1, stop) if j >= 0 else -1
    if k < 0:
        return None
    return text[j + 1:k].strip()[:500], k + len(close_tag)


def _partial_messages(data: bytes) -> list[str]:
    """Best effort on a truncated report: the failures that were written before it stopped.
    Bounded: the first PARTIAL_SCAN bytes, PARTIAL_MAX failures, no regular expression (a
    report is written by the test, and a backtracking pattern over 200,000 planted spaces
    would take days)."""
    text = data[:PARTIAL_SCAN].decode("utf-8", "replace")
    msgs: list[str] = []
    for tag in ("FatalErrorCondition", "Exception"):
        pos = 0
        while len(msgs) < PARTIAL_MAX:
            got = _between(text, pos, f"<{tag}", f"</{tag}>", len(text))
            if got is None:
                break
            msgs.append(f"{tag}: {got[0]}")
            pos = got[1]
    pos = 0
    while len(msgs) < PARTIAL_MAX:
        i = text.find('<Expression success="false"', pos)
        if i < 0:
            break
        end = text.find("</Expression>", i)
        end = len(text) if end < 0 else end
        orig = _between(text, i, "<Original", "</Original>", end)
        exp = _between(text, i, "<Expanded", "</Expanded>", end)
        if orig is None or exp is None:
            break
        msgs.append(f"CHECK( {orig[0]} ) with expansion: {exp[0]}")
        pos = end
    return msgs


def run_test(plan: SandboxPlan, exe: str, name: str, limits: Limits, private_dir: str, scratch_root: str,
             uid: int | None = None, report_dir: str | None = None, lab_server: str | None = None,
             lab_uid: int | None = None) -> Outcome:
    """Run the one test case `name` of `exe` and judge it. `uid` overrides the plan's
    user (grade.py gives each parallel slot its own, so RLIMIT_NPROC, which counts
    per user, cannot let one test's fork loop starve another). lab_server: a split lab's
    program for the student's code, started beside the test in a sandbox of its own (as
    lab_uid) and connected to it by a socket (grader/remote/README.md)."""
    lab = None
    if lab_server is not None:
        lab = LabProcess(plan, lab_server, limits, scratch_root, lab_uid)
    if uid is not None and plan.uid is not None:
        plan = SandboxPlan(**{**plan.__dict__, "uid": uid, "gid": uid})
    nonce = secrets.token_hex(16)
    xml_path = os.path.join(private_dir, f"catch-{nonce}.xml")
    if plan.namespaces:
        scratch = "/tmp/scratch"  # made by the sandbox inside its private /tmp
        made = None
    else:
        scratch = made = tempfile.mkdtemp(prefix="t-", dir=scratch_root)
        if plan.uid is not None:
            os.chown(scratch, plan.uid, plan.gid)
    env = {"PATH": "/usr/bin:/bin", "HOME": scratch, "TMPDIR": scratch, "LANG": "C.UTF-8",
           "RASTERLAB_SCRATCH": scratch}
    report = None
    if report_dir:  # image reports (tests/support): see hints.py
        if plan.namespaces:
            report = (report_dir, "/tmp/image-report")
            env["RASTERLAB_IMAGE_REPORT_DIR"] = "/tmp/image-report"
        else:
            if plan.uid is not None:
                os.chown(report_dir, plan.uid, plan.gid)
            env["RASTERLAB_IMAGE_REPORT_DIR"] = report_dir
    major = catch2_major(exe)
    argv = [os.path.basename(exe), catch_test_spec(name), "-r", "xml", "-o", "/dev/fd/@XMLFD@", "-n", nonce,
            *catch_no_colour(major), "--order", "decl"]
    lab_end: dict = {}
    try:
        r = run_process(plan, exe, argv, env, scratch, limits, xml_path, report,
                        remote_fd=lab.test_end() if lab else None)
        if lab is not None:
            lab_end = lab.finish(limits.timeout + 2.0)
            if lab_end.get("output"):
                r["output"] += ("\n[output of your lab code's process]\n" if r["output"] else "") + lab_end["output"]
        ok, msgs, problem, captured = judge_xml(xml_path, name, nonce, major)
    finally:
        if lab is not None:
            lab.close()
        if made:
            shutil.rmtree(made, ignore_errors=True)
        try:
            os.unlink(xml_path)
        except OSError:
            pass
    o = verdict(r, ok, msgs, problem, captured, limits)
    return lab_verdict(o, lab_end, limits) if lab_end and not o.passed else o


class LabProcess:
    """--no-server, a split lab: `labNN_server --rasterlab-calls FD` in its own sandbox for one
    test; its output is read in a thread of its own (a full pipe would stop it)."""

    def __init__(self, plan: SandboxPlan, server: str, limits: Limits, scratch_root: str, uid: int | None):
        if uid is not None and plan.uid is not None:
            plan = SandboxPlan(**{**plan.__dict__, "uid": uid, "gid": uid})
        self.made = None
        if plan.namespaces:
            scratch = "/tmp/scratch"
        else:
            scratch = self.made = tempfile.mkdtemp(prefix="lab-", dir=scratch_root)
            if plan.uid is not None:
                os.chown(scratch, plan.uid, plan.gid)
        env = {"PATH": "/usr/bin:/bin", "HOME": scratch, "TMPDIR": scratch, "LANG": "C.UTF-8",
               "RASTERLAB_SCRATCH": scratch}
        mine, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
        self.mine = mine.detach()
        self.proc, self.status_r = start_launcher(
            plan, server, [os.path.basename(server), "--rasterlab-calls", "@XMLFD@"], env, scratch, limits,
            theirs.detach(), 20 + secrets.randbelow(200))
        self.out, self.total = bytearray(), 0
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self) -> None:
        while True:
            try:
                chunk = os.read(self.proc.stdout.fileno(), 65536)
            except OSError:
                return
            if not chunk:
                return
            self.total += len(chunk)
            if len(self.out) < KEEP_OUTPUT:
                self.out += chunk[: KEEP_OUTPUT - len(self.out)]
            if self.total > KILL_OUTPUT:
                _kill_group(self.proc)
                return

    def test_end(self) -> int:
        fd, self.mine = self.mine, None
        return fd

    def finish(self, timeout: float) -> dict:
        """After the test: the lab process sees the end of its socket and ends; killed if it
        does not within timeout. Returns how it ended and its output."""
        still_running = False
        try:
            self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            still_running = True
            _kill_group(self.proc)
        self.reader.join(timeout=5)
        end: dict = {}
        try:
            raw = os.read(self.status_r, 4096).decode("utf-8", "replace").strip()
            end = json.loads(raw.splitlines()[-1]) if raw else {}
        except (OSError, ValueError):
            end = {}
        if still_running:
            end["killed"] = "timeout"
        if self.total > KILL_OUTPUT:
            end["killed"] = "output"
        end["output"] = self.out.decode("utf-8", "replace")
        return end

    def close(self) -> None:
        _kill_group(self.proc)
        try:
            self.proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            pass
        for fd in (self.mine, self.status_r):
            if fd is not None:
                try:
                    os.close(fd)
                except OSError:
                    pass
        self.mine = self.status_r = None
        try:
            self.proc.stdout.close()
        except OSError:
            pass
        if self.made:
            shutil.rmtree(self.made, ignore_errors=True)


def verdict(r: dict, ok: bool, msgs: list, problem: str, captured: str, limits: Limits) -> Outcome:
    """The Outcome from what the launcher (or the test server) saw of the process (r: exit or
    signal, cpu, killed, output, truncated, seconds) and judge_xml's reading of the report."""
    output = captured + r["output"] + ("\n[grader: output truncated]" if r["truncated"] else "")
    details = {k: r.get(k) for k in ("exit", "signal", "cpu", "maxrss_kib", "bytes")}
    sec = r["seconds"]
    if r["killed"] == "timeout":
        return Outcome(False, "timeout", f"timed out: still running after {limits.timeout:g} s (wall clock); "
                       "killed with all its processes", output, sec, details)
    if r["killed"] == "output" or problem == "output_limit":
        return Outcome(False, "output_limit", f"killed: printed more than {KILL_OUTPUT // 1024} KiB of output",
                       output, sec, details)
    sig = r.get("signal")
    if sig is not None:
        sname = _signame(sig)
        if sig in (signal.SIGXCPU, signal.SIGKILL) and (r.get("cpu") or 0) >= limits.timeout - 0.5:
            return Outcome(False, "cpu_limit", f"killed: used more than {limits.timeout:g} s of CPU time",
                           output, sec, details)
        if sig == signal.SIGXFSZ:
            return Outcome(False, "crashed", "killed: wrote a file larger than the limit "
                           f"({limits.file_size // 1024 ** 2} MiB)", output, sec, details)
        msg = f"crashed ({sname})"
        if msgs:
            msg += ": " + "; ".join(msgs[:5])
        return Outcome(False, "crashed", msg, output, sec, details)
    if "exit" not in r:
        if r.get("server_error"):  # the test server died or misbehaved during this test
            return Outcome(False, "crashed", r["server_error"], output, sec, details)
        return Outcome(False, "error", "grader: the sandbox failed: " + r.get("launcher_error", "?")[:500],
                       output, sec, details)
    code = r["exit"]
    if code == 0 and ok:
        return Outcome(True, "passed", "passed", output, sec, details)
    if code == 0:
        return Outcome(False, "exited_early", f"exited with status 0 but {problem} "
                       "(did the code call exit() or print a fake result?)", output, sec, details)
    msg = "failed: " + ("; ".join(msgs[:8]) if msgs else (problem or f"exit status {code}"))
    if re.search(r"std::bad_alloc|bad_alloc", msg + output):
        msg += f" (memory limit: {limits.address_space // 1024 ** 2} MiB of address space)"
    return Outcome(False, "failed", msg, output, sec, details)


def lab_verdict(o: Outcome, lab: dict, limits: Limits) -> Outcome:
    """A failed test of a split lab, with how the process that ran the student's code ended
    (lab: parsed from its server's DONE line). The test's own verdict stands; this only
    names the cause, and makes a failure that a crash, a hang or the CPU limit caused say so."""
    sig = lab.get("signal")
    if lab.get("killed") == "output":
        status, note = "output_limit", f"your lab code printed more than {KILL_OUTPUT // 1024} KiB"
    elif lab.get("killed") == "timeout":
        # (worded as verdict()'s: whichever of the two processes' limits ends first, the same text)
        status, note = "timeout", f"timed out: your lab code was still running after {limits.timeout:g} s (wall clock)"
    elif sig is not None and sig in (signal.SIGXCPU, signal.SIGKILL) and (lab.get("cpu") or 0) >= limits.timeout - 0.5:
        status, note = "cpu_limit", f"killed: your lab code used more than {limits.timeout:g} s of CPU time"
    elif sig is not None:
        status, note = "crashed", f"the process running your lab code was killed by {_signame(sig)}"
    elif lab.get("exit") not in (None, 0):
        status, note = "crashed", f"the process running your lab code exited with status {lab['exit']}"
    else:
        return o
    return Outcome(False, status if o.status == "failed" else o.status, f"{note}; {o.message}", o.output,
                   o.seconds, {**o.details, "lab_process": {k: lab.get(k) for k in ("exit", "signal", "cpu")}})


def _signame(sig: int) -> str:
    try:
        return signal.Signals(sig).name
    except ValueError:
        return f"signal {sig}"

"""Test servers: a test program started ONCE in its sandbox, one forked process per test.

Starting a test program costs ~0.25 s of launcher (sandbox.py) and, for programs
linked with OpenImageIO, ~1 s of dynamic linking; a test case itself often takes
a few ms. So the grader starts `test_labNN --rasterlab-serve FD` once per lab (per
parallel slot) in the same sandbox as before (namespaces, unprivileged uid, hidden
and read-only folders), and asks it over a SOCK_SEQPACKET socket to run one test
case at a time (grader/server/serve.hpp has the protocol). The server forks a
child from its pristine state for each test; the child applies the per-test
limits and writes Catch2's XML to a file the grader opened and passed over the
socket (SCM_RIGHTS), under this run's random nonce, exactly as a one-test process
did. The verdict is still the grader's: runner.judge_xml + runner.verdict.

Trust: the server is linked with student code, so nothing it says is believed
beyond what it could report about itself anyway. The XML decides a pass; the
grader keeps its own wall-clock limit (the server's + BACKSTOP s) and its own
output cap on the shared stdout/stderr pipe. When the server dies, stops
answering, or a test floods the output, the grader kills the whole sandbox (every
process in it), gives the running test a clear failure, and the remaining tests
run in a new server: a test that kills or corrupts its server only loses itself.
The server runs as the sandbox uid with the repository read-only and the
grader's folders hidden; results.json is written by the grader alone.
"""
from __future__ import annotations

import array
import dataclasses
import errno
import os
import json
import secrets
import selectors
import shutil
import socket
import tempfile
import threading
import time
from dataclasses import dataclass

import runner as R

BACKSTOP = 2.0         # s beyond the server's own wall-clock limit before the grader kills the sandbox
START_TIMEOUT = 60.0   # s at most for the program to start (static initialisers run here)
# A server's start counts against the test that waits for it: it must be READY within that
# test's wall-clock limit (a real start takes 0.5-1 s). And the starts of one program share
# a budget: a program whose servers keep dying and restarting (or start slowly on purpose)
# spends it, and its remaining tests fail without another start.
STARTUP_BUDGET = 30.0  # s of start-ups per program and grading run
SERVER_CPU = 24 * 3600  # the server's own RLIMIT_CPU (each child sets its test's limit)
CONTROL_FD = 10        # the socket's number in the server


@dataclass
class Job:
    key: object           # the caller's identifier
    exe: str
    name: str
    limits: R.Limits
    estimate: float | None = None  # expected run time (s): the reference's, when known
    lab_server: str | None = None  # a split lab: the program that runs the student's code


UNKNOWN_ESTIMATE = 0.1  # s for a test without a reference time
STARTUP_GUESS = 0.75    # s for a server start before one has been measured


class Session:
    """One running test server for `exe`. Not thread-safe: one worker uses it."""

    def __init__(self, plan: R.SandboxPlan, exe: str, limits: R.Limits, private_dir: str, scratch_root: str,
                 uid: int | None, start_timeout: float = START_TIMEOUT, lab_server: str | None = None,
                 lab_uid: int | None = None):
        if uid is not None and plan.uid is not None:
            plan = R.SandboxPlan(**{**plan.__dict__, "uid": uid, "gid": uid})
        self.plan, self.exe, self.private = plan, exe, private_dir
        self.catch2_major = R.catch2_major(exe)  # (read before the program ever runs)
        self.seq = 0
        self.dead: str | None = None
        self.started = False
        self.scratch_root = scratch_root
        self.scratches: list = []
        self.report_host = tempfile.mkdtemp(prefix="srv-", dir=scratch_root)
        self.made = None
        if plan.namespaces:
            scratch, self.report_base = "/tmp/scratch", "/tmp/image-report"  # inside its private /tmp
            report = (self.report_host, self.report_base)
        else:
            scratch = self.made = tempfile.mkdtemp(prefix="t-", dir=scratch_root)
            self.report_base, report = self.report_host, None
            if plan.uid is not None:
                os.chown(scratch, plan.uid, plan.gid)
                os.chown(self.report_host, plan.uid, plan.gid)
        self.scratch = scratch
        env = {"PATH": "/usr/bin:/bin", "HOME": scratch, "TMPDIR": scratch, "LANG": "C.UTF-8",
               "RASTERLAB_SCRATCH": scratch}
        mine, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_SEQPACKET)
        self.sock = mine
        self.t_start = time.monotonic()
        self.proc, self.status_r = R.start_launcher(
            plan, exe, [os.path.basename(exe), "--rasterlab-serve", "@XMLFD@"], env, scratch, limits,
            theirs.detach(), CONTROL_FD, report, cpu_seconds=SERVER_CPU)
        self.out_fd = self.proc.stdout.fileno()
        os.set_blocking(self.out_fd, False)
        self.pending = bytearray()  # server output not yet given to a test
        msg, why = self._wait_message(time.monotonic() + start_timeout, self.pending, None)
        if not msg or not msg.startswith("READY"):
            out = self.pending.decode("utf-8", "replace")[-2000:]
            self._kill()
            if why == "timeout":
                why = f"not ready within {start_timeout:g} s, the test's own limit"
            self.dead = (f"the test program did not start ({why or 'it said ' + repr(msg)[:80]}; "
                         f"{self._status_text()})" + (f": {out.strip()}" if out.strip() else ""))
        else:
            self.started = True
        # A split lab (grader/remote/README.md): the student's code runs in a server of its
        # own, in a sandbox of its own under another uid; this program holds no student code.
        self.lab: Session | None = None
        if lab_server and self.started:
            # (its own start-up limit: the pair's start counts against the budget in run_all)
            self.lab = Session(plan, lab_server, limits, private_dir, scratch_root, lab_uid,
                               start_timeout=start_timeout)
            if self.lab.dead:
                self._kill()
                self.started = False
                self.dead = "the process for your lab code did not start: " + self.lab.dead.removeprefix(
                    "the test program did not start (")
        self.startup_seconds = time.monotonic() - self.t_start

    # ------------------------------------------------------------ plumbing
    def _read_output(self, buf: bytearray, counter: list | None) -> bool:
        """Reads what the pipe holds now; False at its end."""
        while True:
            try:
                chunk = os.read(self.out_fd, 65536)
            except BlockingIOError:
                return True
            except OSError:
                return False
            if not chunk:
                return False
            if counter is not None:
                counter[0] += len(chunk)
            if len(buf) < R.KEEP_OUTPUT:
                buf += chunk[: R.KEEP_OUTPUT - len(buf)]
            if counter is not None and counter[0] > R.KILL_OUTPUT:
                return True

    def _wait_message(self, deadline: float, buf: bytearray, counter: list | None,
                      drain: tuple | None = None) -> tuple[str | None, str]:
        """The server's next message, reading its output meanwhile. (None, why) on a time-out,
        the server's end, or (with counter) too much output. drain: (session, buf, counter) of
        the lab's server, whose output is read meanwhile too (a full pipe would stop it)."""
        sel = selectors.DefaultSelector()
        sel.register(self.sock, selectors.EVENT_READ, "sock")
        out_open = True
        sel.register(self.out_fd, selectors.EVENT_READ, "out")
        if drain is not None:
            sel.register(drain[0].out_fd, selectors.EVENT_READ, "drain")
        try:
            while True:
                left = deadline - time.monotonic()
                if left <= 0:
                    return None, "timeout"
                for k, _ in sel.select(min(left, 0.5)):
                    if k.data == "drain":
                        if not drain[0]._read_output(drain[1], drain[2]):
                            sel.unregister(drain[0].out_fd)
                            drain = None
                        elif drain[2][0] > R.KILL_OUTPUT:
                            return None, "output"
                        continue
                    if k.data == "out":
                        if not self._read_output(buf, counter):
                            sel.unregister(self.out_fd)
                            out_open = False
                        if counter is not None and counter[0] > R.KILL_OUTPUT:
                            return None, "output"
                    else:
                        try:
                            data = self.sock.recv(4096)
                        except OSError as e:
                            if e.errno == errno.EINTR:
                                continue
                            data = b""
                        if not data:
                            if out_open:
                                self._read_output(buf, counter)
                            return None, "ended"
                        return data.decode("utf-8", "replace"), ""
        finally:
            sel.close()

    def _kill(self) -> None:
        R._kill_group(self.proc)
        try:
            self.proc.wait(timeout=5)
        except Exception:  # noqa: BLE001
            pass

    def _status_text(self) -> str:
        """How the server process ended, from the launcher's status pipe (after it ended)."""
        if self.status_r is None:
            return "ended"
        try:
            os.set_blocking(self.status_r, False)
            raw = os.read(self.status_r, 4096).decode("utf-8", "replace").strip()
        except OSError:
            raw = ""
        os.close(self.status_r)
        self.status_r = None
        try:
            st = json.loads(raw.splitlines()[-1]) if raw else {}
        except ValueError:
            st = {}
        if "signal" in st:
            return f"the test program was killed by {R._signame(st['signal'])}"
        if "exit" in st:
            return f"the test program exited with status {st['exit']}"
        return "the sandbox was stopped"

    # ------------------------------------------------------------ one test
    def _test_scratch(self, seq: int) -> str:
        """The test's scratch folder and cwd: /tmp/t-N in the sandbox's private /tmp (made by
        the test, removed by the server), else a folder the grader makes (and removes in close)."""
        if self.plan.namespaces:
            return f"/tmp/t-{seq}"
        d = tempfile.mkdtemp(prefix=f"t{seq}-", dir=self.scratch_root)
        if self.plan.uid is not None:
            os.chown(d, self.plan.uid, self.plan.gid)
        self.scratches.append(d)
        return d

    def _fields(self, seq: int, spec: str, nonce: str, limits: R.Limits, fd_number: int) -> list:
        return ["RUN", str(seq), str(fd_number), spec, nonce,
                str(max(1, int(limits.timeout + 0.999))), str(limits.address_space), str(limits.file_size),
                str(limits.nproc), str(int(limits.timeout * 1000)), "1" if self.plan.namespaces else "0",
                self._test_scratch(seq), self.report_base]

    def _send(self, fields: list, fds: list) -> None:
        self.sock.sendmsg(["\n".join(fields + [""]).encode()],
                          [(socket.SOL_SOCKET, socket.SCM_RIGHTS, array.array("i", fds))])

    def run(self, name: str, limits: R.Limits) -> tuple[R.Outcome, int]:
        """Runs one test case; returns its Outcome and its number (its report folder)."""
        assert not self.dead
        self.seq += 1
        seq = self.seq
        nonce = secrets.token_hex(16)
        xml_path = os.path.join(self.private, f"catch-{nonce}.xml")
        fd = os.open(xml_path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
        if self.plan.uid is not None:
            os.fchown(fd, self.plan.uid, self.plan.gid)
        xml_number = 20 + secrets.randbelow(200)
        fields = self._fields(seq, R.catch_test_spec(name), nonce, limits, xml_number)
        out = bytearray(self.pending)
        self.pending = bytearray()
        counter = [len(out)]
        lab = self.lab
        lab_out, lab_counter, lab_seq, lab_msg = bytearray(), [0], None, None
        t0 = time.monotonic()
        try:
            try:
                fds = [fd]
                if lab is not None:
                    # The call socket: one end to the lab's server (its test child serves calls
                    # on it), the other to this test; neither end stays open here, so each
                    # side sees the end of the stream when the other's process ends.
                    mine, theirs = socket.socketpair(socket.AF_UNIX, socket.SOCK_STREAM)
                    try:
                        lab_out += lab.pending
                        lab.pending = bytearray()
                        lab_counter[0] = len(lab_out)
                        lab.seq += 1
                        lab_seq = lab.seq
                        lab._send(lab._fields(lab_seq, "calls", secrets.token_hex(16), limits,
                                              20 + secrets.randbelow(200)), [theirs.fileno()])
                        fds.append(mine.fileno())
                        fields.append(str(221 + secrets.randbelow(30)))
                        self._send(fields, fds)
                    finally:
                        mine.close()
                        theirs.close()
                else:
                    self._send(fields, fds)
                msg, why = self._wait_message(t0 + limits.timeout + BACKSTOP, out, counter,
                                              (lab, lab_out, lab_counter) if lab is not None else None)
                if lab is not None and msg and msg.startswith(f"DONE {seq} "):
                    # the lab's child ends when the test's end of the socket closes
                    lab_msg, lab_why = lab._wait_message(t0 + limits.timeout + BACKSTOP, lab_out, lab_counter)
                    if not (lab_msg and lab_msg.startswith(f"DONE {lab_seq} ")):
                        self._die("the lab's server " + ("printed too much" if lab_why == "output" else
                                                         "did not answer"))
                        lab_msg = None
            except OSError as e:
                msg, why = None, f"ended ({e})"
            finally:
                os.close(fd)
            r = {"seconds": time.monotonic() - t0, "killed": None}
            if msg and msg.startswith(f"DONE {seq} "):
                self._read_output(out, counter)  # what the child wrote before it ended
                parse_done(msg, r)
            elif why == "timeout":
                r["killed"] = "timeout"
                self._die("a test timed out and its server did not stop it")
            elif why == "output":
                r["killed"] = "output"
                self._die("a test printed too much")
            else:
                self._kill()
                status = self._status_text()
                self._die("it ended")
                r["server_error"] = (f"crashed: the test server ended while this test ran ({status}); "
                                     "the remaining tests run in a new one" if not msg else
                                     f"crashed: the test server answered nonsense ({msg[:80]!r}); "
                                     "the remaining tests run in a new one")
            if lab is not None:
                lab._read_output(lab_out, lab_counter)
                if lab_out:
                    out += ("\n[output of your lab code's process]\n" if out else "").encode()
                    out += lab_out[: max(0, R.KEEP_OUTPUT - len(out))]
                r["bytes"] = counter[0] + lab_counter[0]
            else:
                r["bytes"] = counter[0]
            r["truncated"] = r["bytes"] > len(out)
            r["output"] = out.decode("utf-8", "replace")
            ok, msgs, problem, captured = R.judge_xml(xml_path, name, nonce, self.catch2_major)
        finally:
            try:
                os.unlink(xml_path)
            except OSError:
                pass
        o = R.verdict(r, ok, msgs, problem, captured, limits)
        if lab is not None and lab_msg and not o.passed:
            lab_end: dict = {}
            parse_done(lab_msg, lab_end)
            o = R.lab_verdict(o, lab_end, limits)
        return o, seq

    def _die(self, why: str) -> None:
        if not self.dead:
            self._kill()
            self.dead = why
        if self.lab is not None:
            self.lab._die(why)

    def close(self) -> None:
        """Ends the server (EOF on its socket), waits for the sandbox to copy the image reports
        out; report folders are then report_dir(seq). Kills the sandbox if it lingers."""
        try:
            self.sock.close()
        except OSError:
            pass
        if not self.dead:
            try:
                self.proc.wait(timeout=15)
            except Exception:  # noqa: BLE001
                pass
        self._kill()
        try:
            self.proc.stdout.close()
        except OSError:
            pass
        if self.status_r is not None:
            os.close(self.status_r)
            self.status_r = None
        for d in ([self.made] if self.made else []) + self.scratches:
            shutil.rmtree(d, ignore_errors=True)
        self.dead = self.dead or "closed"
        if self.lab is not None:
            self.lab.close()
            self.lab.discard()

    def report_dir(self, seq: int) -> str:
        return os.path.join(self.report_host, str(seq))

    def discard(self) -> None:
        shutil.rmtree(self.report_host, ignore_errors=True)


def parse_done(msg: str, r: dict) -> None:
    """A server's DONE line into r: exit or signal, cpu, maxrss_kib, killed. (A server that holds
    student code may send anything after "DONE seq ": a line that does not parse is a server error.)"""
    try:
        _parse_done(msg, r)
    except (IndexError, ValueError):
        for k in ("exit", "signal", "cpu", "maxrss_kib", "killed"):
            r.pop(k, None)
        r["killed"] = None
        r["server_error"] = f"crashed: the test server answered nonsense ({msg[:80]!r})"


def _parse_done(msg: str, r: dict) -> None:
    parts = msg.split()
    how, val = parts[2], int(parts[3])
    if how in ("exit", "signal"):
        r[how] = val
    elif how == "wait_error":
        r["server_error"] = f"the test server lost track of the test's process (wait4 errno {val})"
    else:
        r["server_error"] = f"the test server could not start the test (errno {val})"
    r["cpu"], r["maxrss_kib"] = float(parts[4]), int(parts[5])
    if parts[6] == "1":
        r["killed"] = "timeout"


def run_all(plan: R.SandboxPlan, jobs: list, uids: list, private_dir: str, scratch_root: str,
            on_done, on_reports=None, log=None, all_reports: bool = False, lab_uids: list | None = None) -> dict:
    """Runs every Job with len(uids) workers (each its own uid), each worker reusing one
    test server per program (and, for a split lab, one lab server beside it, under the worker's
    uid of lab_uids). on_done(job, outcome) is called as each test ends;
    on_reports(job, folder) for each failed test (every test with all_reports) once its
    server has ended (its image reports are in folder). Returns counters (servers started, restarts)."""
    lock = threading.Lock()
    remaining: dict = {}
    for j in jobs:
        remaining.setdefault(j.exe, []).append(j)
    for v in remaining.values():
        v.reverse()  # pop() from the end keeps the declared order
    serving: dict = {e: 0 for e in remaining}
    stats = {"servers": 0, "restarts": 0, "startup_seconds": 0.0}
    spent: dict = {e: 0.0 for e in remaining}  # start-up seconds per program (STARTUP_BUDGET)

    def work(e: str) -> float:
        """The expected time of the tests of program e not yet taken."""
        return sum(UNKNOWN_ESTIMATE if j.estimate is None else j.estimate for j in remaining[e])

    def pick(current: str | None):
        """The next job for a worker that serves `current`: its own program's while there are
        any; then a program nobody serves, the longest expected first (so the slots end
        together); then help with a served one only when its expected remaining time is worth
        a server start (a start costs ~0.5-1 s of CPU: OpenImageIO's ~260 shared libraries)."""
        with lock:
            if current and remaining.get(current):
                return remaining[current].pop()
            if current:
                serving[current] -= 1
            left = [e for e in remaining if remaining[e]]
            if not left:
                return None
            free = [e for e in left if serving[e] == 0]
            if not free:
                startup = (stats["startup_seconds"] / stats["servers"]) if stats["servers"] else STARTUP_GUESS
                # helping halves (at best) what is left of e, and costs a start-up
                left = [e for e in left if work(e) / (serving[e] + 1) > startup]
                if not left:
                    return None
            e = max(free or left, key=work)
            serving[e] += 1
            return remaining[e].pop()

    def finish(sess: Session, failed: list) -> None:
        sess.close()
        if on_reports:
            for job, seq in failed:
                on_reports(job, sess.report_dir(seq))
        sess.discard()

    def worker(uid, lab_uid):
        sess, failed, current = None, [], None
        try:
            while True:
                job = pick(current)
                if job is None:
                    break
                current = job.exe
                if sess is not None and (sess.exe != job.exe or (sess.dead and sess.started)):
                    if sess.exe == job.exe:
                        with lock:
                            stats["restarts"] += 1
                    finish(sess, failed)
                    sess, failed = None, []
                try:
                    start = 0.0
                    with lock:
                        budget = STARTUP_BUDGET - spent[job.exe]
                    if sess is None and budget <= 0:
                        o = R.Outcome(False, "crashed", "not run: the test program's start-ups used the "
                                      f"grader's budget of {STARTUP_BUDGET:g} s (its servers kept dying or "
                                      "started slowly)", "", 0.0)
                        on_done(job, o)
                        continue
                    if sess is None:
                        sess = Session(plan, job.exe, job.limits, private_dir, scratch_root, uid,
                                       start_timeout=max(0.5, min(START_TIMEOUT, job.limits.timeout, budget)),
                                       lab_server=job.lab_server, lab_uid=lab_uid)
                        start = sess.startup_seconds
                        with lock:
                            stats["servers"] += 1
                            stats["startup_seconds"] += start
                            spent[job.exe] += start
                    if sess.dead:  # did not start: every test of it fails with the reason
                        o = R.Outcome(False, "crashed", "crashed: " + sess.dead, "", start)
                    else:
                        # the start counts against the test that waited for it
                        limits = dataclasses.replace(job.limits, timeout=max(1.0, job.limits.timeout - start))
                        o, seq = sess.run(job.name, limits)
                        o.seconds += start
                        if all_reports or not o.passed:
                            failed.append((job, seq))
                except Exception as ex:  # noqa: BLE001 - a grader error fails this test, not the run
                    o = R.Outcome(False, "error", f"grader: {type(ex).__name__}: {ex}", "", 0.0)
                    if sess is not None:
                        sess._die("grader error")
                on_done(job, o)
        finally:
            if sess is not None:
                finish(sess, failed)

    lab_uids = lab_uids or list(uids)
    threads = [threading.Thread(target=worker, args=(u, lu), daemon=True) for u, lu in zip(uids, lab_uids)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if log:
        log(f"{len(jobs)} tests in {stats['servers']} test servers "
            f"({stats['startup_seconds']:.1f} s of start-up, {stats['restarts']} restarted)")
    return stats

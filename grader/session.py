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


UNKNOWN_ESTIMATE = 0.1  # s for a test without a reference time
STARTUP_GUESS = 0.75    # s for a server start before one has been measured


class Session:
    """One running test server for `exe`. Not thread-safe: one worker uses it."""

    def __init__(self, plan: R.SandboxPlan, exe: str, limits: R.Limits, private_dir: str, scratch_root: str,
                 uid: int | None, start_timeout: float = START_TIMEOUT):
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

    def _wait_message(self, deadline: float, buf: bytearray, counter: list | None) -> tuple[str | None, str]:
        """The server's next message, reading its output meanwhile. (None, why) on a time-out,
        the server's end, or (with counter) too much output."""
        sel = selectors.DefaultSelector()
        sel.register(self.sock, selectors.EVENT_READ, "sock")
        out_open = True
        sel.register(self.out_fd, selectors.EVENT_READ, "out")
        try:
            while True:
                left = deadline - time.monotonic()
                if left <= 0:
                    return None, "timeout"
                for k, _ in sel.select(min(left, 0.5)):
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
        fields = ["RUN", str(seq), str(20 + secrets.randbelow(200)), R.catch_test_spec(name), nonce,
                  str(max(1, int(limits.timeout + 0.999))), str(limits.address_space), str(limits.file_size),
                  str(limits.nproc), str(int(limits.timeout * 1000)), "1" if self.plan.namespaces else "0",
                  self._test_scratch(seq), self.report_base, ""]
        out = bytearray(self.pending)
        self.pending = bytearray()
        counter = [len(out)]
        t0 = time.monotonic()
        try:
            try:
                self.sock.sendmsg(["\n".join(fields).encode()],
                                  [(socket.SOL_SOCKET, socket.SCM_RIGHTS, array.array("i", [fd]))])
                msg, why = self._wait_message(t0 + limits.timeout + BACKSTOP, out, counter)
            except OSError as e:
                msg, why = None, f"ended ({e})"
            finally:
                os.close(fd)
            r = {"seconds": time.monotonic() - t0, "killed": None}
            if msg and msg.startswith(f"DONE {seq} "):
                self._read_output(out, counter)  # what the child wrote before it ended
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
            r["bytes"] = counter[0]
            r["truncated"] = counter[0] > len(out)
            r["output"] = out.decode("utf-8", "replace")
            ok, msgs, problem, captured = R.judge_xml(xml_path, name, nonce, self.catch2_major)
        finally:
            try:
                os.unlink(xml_path)
            except OSError:
                pass
        return R.verdict(r, ok, msgs, problem, captured, limits), seq

    def _die(self, why: str) -> None:
        if not self.dead:
            self._kill()
            self.dead = why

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

    def report_dir(self, seq: int) -> str:
        return os.path.join(self.report_host, str(seq))

    def discard(self) -> None:
        shutil.rmtree(self.report_host, ignore_errors=True)


def run_all(plan: R.SandboxPlan, jobs: list, uids: list, private_dir: str, scratch_root: str,
            on_done, on_reports=None, log=None, all_reports: bool = False) -> dict:
    """Runs every Job with len(uids) workers (each its own uid), each worker reusing one
    test server per program. on_done(job, outcome) is called as each test ends;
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

    def worker(uid):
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
                                       start_timeout=max(0.5, min(START_TIMEOUT, job.limits.timeout, budget)))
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

    threads = [threading.Thread(target=worker, args=(u,), daemon=True) for u in uids]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    if log:
        log(f"{len(jobs)} tests in {stats['servers']} test servers "
            f"({stats['startup_seconds']:.1f} s of start-up, {stats['restarts']} restarted)")
    return stats

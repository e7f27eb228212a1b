#!/usr/bin/env python3
"""The grader's defences that need no build: the test sandbox's identity and namespaces,
and the bounds on what a test leaves behind (its report, its image reports, its text).

Run: python3 grader/tests/test_sandbox.py   (ctest label `grader`; a few seconds)
"""
from __future__ import annotations

import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
GRADER = os.path.dirname(HERE)
sys.path.insert(0, GRADER)
import hints as H  # noqa: E402
import pngio  # noqa: E402
import runner as R  # noqa: E402

PROBE = ("grep -E '^Cap(Eff|Prm|Bnd)' /proc/self/status; readlink /proc/self/ns/ipc; "
         "umount /tmp 2>/dev/null; echo umount=$?; mount -t tmpfs x /tmp 2>/dev/null; echo mount=$?")


def probe(plan: R.SandboxPlan) -> dict:
    r = R.run_process(plan, "/bin/sh", ["sh", "-c", PROBE], {"PATH": "/usr/bin:/bin"}, tempfile.gettempdir(),
                      R.Limits(timeout=10), xml_path=None)
    fields = {}
    for line in r["output"].splitlines():
        if ":" in line and line.startswith("Cap"):
            k, v = line.split(":", 1)
            fields[k] = int(v.strip(), 16)
        elif "=" in line:
            k, v = line.split("=", 1)
            fields[k] = v
        elif line.startswith("ipc:"):
            fields["ipc"] = line
    return fields


class Identity(unittest.TestCase):
    """The test process holds no capability and has its own IPC namespace, whether the grader
    runs as root (the test runs as nobody) or not (the test is the user namespace's root,
    with every capability dropped)."""

    def check(self, got: dict) -> None:
        self.assertEqual(got.get("CapEff"), 0, got)
        self.assertEqual(got.get("CapPrm"), 0, got)
        self.assertNotEqual(got.get("umount"), "0", "the test unmounted its sandbox's /tmp")
        self.assertNotEqual(got.get("mount"), "0", "the test mounted a file system")
        self.assertNotEqual(got.get("ipc"), os.readlink("/proc/self/ns/ipc"), "the host's IPC namespace")

    def test_as_root(self):
        if os.geteuid() != 0 or R._nobody() is None:
            self.skipTest("the grader is not root here")
        plan = R.SandboxPlan(namespaces=True, userns=False)
        plan.uid, plan.gid = R._nobody()
        self.check(probe(plan))

    def test_user_namespace(self):
        """The grader as an unprivileged user: runs this file's probe as nobody (root only
        can switch to it; otherwise the current user is the unprivileged one)."""
        if os.geteuid() != 0:
            got = probe(R.SandboxPlan(namespaces=True, userns=True))
            self.check(got)
            self.assertEqual(got.get("CapBnd"), 0, got)
            return
        if not shutil.which("runuser") or R._nobody() is None:
            self.skipTest("no runuser/nobody")
        with tempfile.TemporaryDirectory() as d:
            os.chmod(d, 0o755)
            copy = os.path.join(d, "grader")
            shutil.copytree(GRADER, copy, ignore=shutil.ignore_patterns("__pycache__", "tests"))
            script = os.path.join(d, "probe.py")
            shutil.copy(__file__, os.path.join(d, "test_sandbox.py"))
            with open(script, "w") as f:
                f.write("import sys, json\nsys.path.insert(0, %r)\nsys.path.insert(0, %r)\n" % (copy, d) +
                        "import runner as R, test_sandbox as T\n"
                        "print(json.dumps(T.probe(R.SandboxPlan(namespaces=True, userns=True))))\n")
            for root, dirs, files in os.walk(d):
                for n in dirs + files:
                    os.chmod(os.path.join(root, n), 0o755)
            r = subprocess.run(["runuser", "-u", "nobody", "--", "/usr/bin/python3", script], capture_output=True,
                               text=True, timeout=60, cwd=d)
            if r.returncode != 0 or not r.stdout.strip():
                self.skipTest(f"user namespaces unavailable to nobody here: {r.stderr[-300:]}")
            got = json.loads(r.stdout.strip().splitlines()[-1])
            if not got:
                self.skipTest("the probe ran without namespaces")
            self.check(got)
            self.assertEqual(got.get("CapBnd"), 0, got)


class ReportBounds(unittest.TestCase):
    def test_truncated_report_with_planted_spaces(self):
        """The report-parser attack: '<Exception>' and 200,000 spaces. The old pattern
        backtracked cubically (days); the scan is linear and finds nothing to report."""
        self.assertEqual(R._partial_messages(b"<Catch><Group><TestCase><Exception>" + b" " * 200000), [])

    def test_truncated_report_keeps_what_was_written(self):
        data = (b'<Catch name="n"><Group><TestCase name="t"><Expression success="false" type="CHECK">'
                b"<Original>a == b</Original><Expanded>1 == 2</Expanded></Expression>"
                b'<Exception filename="x.cpp" line="3">boom</Exception><Expression success="false"')
        self.assertEqual(R._partial_messages(data), ["Exception: boom", "CHECK( a == b ) with expansion: 1 == 2"])

    def test_many_failures_are_capped(self):
        one = b"<Exception>e</Exception>"
        self.assertEqual(len(R._partial_messages(b"<Catch>" + one * 10000)), R.PARTIAL_MAX)

    def test_printable(self):
        self.assertEqual(R.printable("a\x1b[2Jb\nc\r\u202ed\x07"), "a?[2Jb c ?d?")
        self.assertEqual(R.printable("line1\nline2\x1b", newlines=True), "line1\nline2?")
        self.assertEqual(R.printable("x" * 50, 10), "xxxxxxx...")


def png_header_only(path: str, w: int, h: int) -> None:
    """A PNG whose IHDR says w x h (its data is a few bytes of an all-zero image)."""
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)
    row = b"\x00" * (w * 3 + 1)
    comp = zlib.compressobj()
    idat = b"".join(comp.compress(row) for _ in range(min(h, 4))) + comp.flush()
    with open(path, "wb") as f:
        f.write(pngio.SIGNATURE + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", idat) + chunk(b"IEND", b""))


class ImageReportBounds(unittest.TestCase):
    def test_pixel_limit_before_decoding(self):
        with tempfile.TemporaryDirectory() as d:
            p = os.path.join(d, "big.png")
            png_header_only(p, 8192, 8192)
            with self.assertRaisesRegex(ValueError, "more pixels"):
                pngio.read_png(p, max_pixels=H.MAX_PIXELS)

    def test_planted_huge_reports_are_left_out(self):
        """A failed test's eight planted 8192x8192 report pairs: none is decoded (each is over
        the per-test pixel budget), the reports' text is still kept, nothing raises."""
        with tempfile.TemporaryDirectory() as d:
            rep, dest = os.path.join(d, "rep"), os.path.join(d, "dest")
            os.makedirs(rep)
            for i in range(H.MAX_REPORTS):
                n = f"{i:03d}"
                for kind in ("student", "reference"):
                    png_header_only(os.path.join(rep, f"{n}_{kind}.png"), 8192, 8192)
                with open(os.path.join(rep, f"{n}.json"), "w") as f:
                    f.write('{"label": "planted", "student": "%s_student.png", "reference": "%s_reference.png"}'
                            % (n, n))
            got = H.collect(rep, dest, "t")
            self.assertEqual(len(got), H.MAX_REPORTS)
            self.assertTrue(all(g["student"] is None and g["reference"] is None for g in got), got)

    def test_budget_is_shared_by_a_tests_reports(self):
        """Small images are decoded until the test's budget is spent, then left out."""
        side = 512  # 512x512: the budget holds 8 of them
        with tempfile.TemporaryDirectory() as d:
            rep, dest = os.path.join(d, "rep"), os.path.join(d, "dest")
            os.makedirs(rep)
            img = pngio.Png(side, side, 3, bytearray(side * side * 3))
            for i in range(H.MAX_REPORTS):
                n = f"{i:03d}"
                for kind in ("student", "reference"):
                    pngio.write_png(os.path.join(rep, f"{n}_{kind}.png"), img)
                with open(os.path.join(rep, f"{n}.json"), "w") as f:
                    f.write('{"student": "%s_student.png", "reference": "%s_reference.png"}' % (n, n))
            got = H.collect(rep, dest, "t")
            decoded = sum((g["student"] is not None) + (g["reference"] is not None) for g in got)
            self.assertEqual(decoded, H.MAX_PIXELS // (side * side))


if __name__ == "__main__":
    unittest.main(verbosity=2)

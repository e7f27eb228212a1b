#!/usr/bin/env python3
"""Hints for known mistakes and the image reports (ctest label `grader`, a few seconds).

The matcher is checked on pictures made here: a reference with no symmetry, and
"student" images that are that reference with one mistake injected (or with noise,
which must give no hint). End to end: test_common's image-comparison test, run
with RASTERLAB_IMAGE_REPORT_DIR set (path in $RASTERLAB_TEST_COMMON), writes a
report that the grader reads back and shows in its HTML report.
"""
from __future__ import annotations

import json
import os
import shutil
import random
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))  # grader/
import grade as G  # noqa: E402
import hints as H  # noqa: E402
import runner as R  # noqa: E402
import session as S  # noqa: E402
import pngio  # noqa: E402
from pngio import Png  # noqa: E402


def reference(w: int = 64, h: int = 48) -> Png:
    """A scene-like picture with no symmetry: a gradient sky, a triangle, a bar near the top."""
    px = bytearray()
    for y in range(h):
        for x in range(w):
            r, g, b = 40 + 2 * y, 60 + x, 120
            if x > 8 and y > 6 and x - 8 < 1.5 * (y - 6) and x < 40:   # a lopsided triangle
                r, g, b = 230, 120, 30
            if 2 <= y <= 5 and 45 <= x <= 60:                          # a bar at the top right
                r, g, b = 20, 200, 40
            px += bytes((min(r, 255), min(g, 255), b))
    return Png(w, h, 3, px)


def noisy(img: Png, amount: int, seed: int = 1) -> Png:
    rnd = random.Random(seed)
    px = bytearray(max(0, min(255, v + rnd.randint(-amount, amount))) for v in img.pixels)
    return Png(img.width, img.height, img.channels, px)


class Matcher(unittest.TestCase):
    def setUp(self):
        self.ref = reference()

    def first(self, student: Png, rendered=None) -> str | None:
        found = H.match(student, self.ref, rendered)
        return found[0]["mistake"] if found else None

    def test_flipped_vertically(self):
        found = H.match(H.flip_vertical(self.ref), self.ref)
        self.assertEqual(found[0]["mistake"], "flip_vertical")
        self.assertIn("flipped vertically", found[0]["hint"])
        self.assertIn("viewport's y", found[0]["hint"])
        # small render differences (e.g. a slightly different edge rule) still match
        self.assertEqual(self.first(noisy(H.flip_vertical(self.ref), 2)), "flip_vertical")

    def test_mirrored(self):
        self.assertEqual(self.first(H.flip_horizontal(self.ref)), "flip_horizontal")

    def test_transposed(self):
        sq = reference(48, 48)
        self.ref = sq
        self.assertEqual(self.first(H.transpose(sq)), "uv_swapped")
        # a non-square picture: the transposed student image has the other size
        wide = reference(64, 48)
        found = H.match(H.transpose(wide), wide)
        self.assertEqual(found[0]["mistake"], "uv_swapped")

    def test_srgb(self):
        self.assertEqual(self.first(H._lut(self.ref, H._srgb_encode)), "srgb_twice")
        self.assertEqual(self.first(H._lut(self.ref, H._srgb_decode)), "srgb_missing")

    def test_rendered_variant(self):
        wrong = noisy(self.ref, 60, seed=7)   # stands for a render with the depth test inverted
        self.assertIsNone(self.first(wrong))
        self.assertEqual(self.first(wrong, {"depth_inverted": wrong}), "depth_inverted")
        self.assertIn("depth", H.match(wrong, self.ref, {"depth_inverted": wrong})[0]["hint"])
        # keys outside the table are ignored
        self.assertIsNone(self.first(wrong, {"made_up": wrong}))

    def test_no_hint_for_other_errors(self):
        self.assertEqual(H.match(noisy(self.ref, 80), self.ref), [])
        self.assertEqual(H.match(noisy(self.ref, 1), self.ref), [])   # closer to the reference than to any variant
        half = Png(self.ref.width, self.ref.height, 3, bytearray(len(self.ref.pixels)))
        self.assertEqual(H.match(half, self.ref), [])

    def test_every_entry_has_a_hint(self):
        keys = [v.key for v in H.IMAGE_VARIANTS]
        self.assertEqual(len(keys), len(set(keys)))
        for v in H.IMAGE_VARIANTS:
            self.assertTrue(v.hint.startswith("your image matches the reference"), v.key)
        for k, hint in H.RENDERED.items():
            self.assertTrue(hint.startswith("your image matches the reference"), k)

    def test_png_round_trip(self):
        with tempfile.TemporaryDirectory() as d:
            for img in (self.ref, Png(3, 2, 4, bytearray(range(24))), Png(5, 1, 1, bytearray(b"\x00\x10\x20\x30\xff"))):
                p = os.path.join(d, "a.png")
                pngio.write_png(p, img)
                back = pngio.read_png(p)
                self.assertEqual((back.width, back.height, back.channels, back.pixels),
                                 (img.width, img.height, img.channels, img.pixels))
            with open(os.path.join(d, "bad.png"), "wb") as f:
                f.write(b"not a png")
            with self.assertRaises(ValueError):
                pngio.read_png(os.path.join(d, "bad.png"))


# ------------------------------------------------------------ rendered mistakes
# Small pictures made here the way the lab tests make their variants: a tiny
# renderer draws a scene correctly (the reference) and with one mistake injected
# (the variant the test offers with test::offer_mistake_variant). A "student"
# image that is the variant (rendered slightly differently: noise of 2 codes)
# must get that mistake's hint; the correct picture (same noise) must get none.

BG = (40, 60, 120)


def _blank(w: int, h: int, colour=BG) -> list:
    return [[list(colour) for _ in range(w)] for _ in range(h)]


def _png(rows: list) -> Png:
    h, w = len(rows), len(rows[0])
    return Png(w, h, 3, bytearray(max(0, min(255, round(c))) for row in rows for p in row for c in p))


def depth_scene(mode: str, w: int = 48, h: int = 40) -> Png:
    """Three overlapping rectangles at different depths. mode: 'less' (the z-buffer),
    'greater_from_0' (the test inverted, buffer cleared to 0: the farthest wins),
    'greater_from_1' (inverted against the usual clear value 1: nothing passes)."""
    rects = [((4, 4, 30, 26), 0.3, (230, 120, 30)), ((14, 10, 44, 34), 0.6, (20, 200, 40)),
             ((8, 18, 24, 38), 0.45, (200, 40, 200))]
    img = _blank(w, h)
    depth = [[1.0 if mode != "greater_from_0" else 0.0] * w for _ in range(h)]
    for (x0, y0, x1, y1), z, col in rects:
        for y in range(y0, y1):
            for x in range(x0, x1):
                keep = z < depth[y][x] if mode == "less" else z > depth[y][x]
                if keep:
                    depth[y][x] = z
                    img[y][x] = list(col)
    return _png(img)


def msaa_scene(black_edges: bool, w: int = 40, h: int = 32) -> Png:
    """A red triangle over a blue background, 4 samples per pixel, resolved by averaging.
    black_edges: the samples of an edge pixel the triangle misses keep the black clear colour."""
    offs = [(0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875)]
    a, b, c = (3.3, 2.7), (36.1, 9.2), (12.4, 29.6)

    def inside(px, py):
        def e(p, q):
            return (q[0] - p[0]) * (py - p[1]) - (q[1] - p[1]) * (px - p[0])
        return e(a, b) >= 0 and e(b, c) >= 0 and e(c, a) >= 0
    img = _blank(w, h)
    for y in range(h):
        for x in range(w):
            k = sum(inside(x + ox, y + oy) for ox, oy in offs)
            other = (0, 0, 0) if black_edges and 0 < k < 4 else (0, 0, 255)
            img[y][x] = [(k * r + (4 - k) * o) / 4 for r, o in zip((255, 0, 0), other)]
    return _png(img)


def rotated_f(clockwise: bool, n: int = 48) -> Png:
    """An F of dots turned by 30°: counter-clockwise (right) or with the notes' clockwise matrix."""
    import math
    th = math.pi / 6
    c, s = math.cos(th), math.sin(th)
    m = ((c, s), (-s, c)) if clockwise else ((c, -s), (s, c))
    img = _blank(n, n, (13, 13, 13))
    pts = [(-6, t / 4) for t in range(-60, 61)] + [(t / 4, 15) for t in range(-24, 41)] + \
        [(t / 4, 3) for t in range(-24, 17)]
    for u, v in pts:
        x, y = math.floor(n / 2 + m[0][0] * u + m[0][1] * v), math.floor(n / 2 + m[1][0] * u + m[1][1] * v)
        if 0 <= x < n and 0 <= y < n:
            img[y][x] = [255, 204, 51]
    return _png(img)


def textured(swapped: bool, w: int = 48, h: int = 32) -> Png:
    """A quad with an asymmetric checker texture; swapped: texture(v, u) instead of (u, v)."""
    img = _blank(w, h)
    for y in range(h):
        for x in range(w):
            u, v = x / w, y / h
            if swapped:
                u, v = v, u
            on = (int(u * 6) + int(v * 3)) % 2 == 0 or (u > 0.7 and v < 0.3)
            img[y][x] = [220, 200, 60] if on else [30, 30 + int(150 * u), 90]
    return _png(img)


RENDERED_CASES = {  # key: (reference, variant) made by injecting the mistake
    "depth_inverted": lambda: (depth_scene("less"), depth_scene("greater_from_0")),
    "depth_nothing_passes": lambda: (depth_scene("less"), depth_scene("greater_from_1")),
    "msaa_black_edges": lambda: (msaa_scene(False), msaa_scene(True)),
    "rotation_clockwise": lambda: (rotated_f(False), rotated_f(True)),
    "uv_swapped": lambda: (textured(False), textured(True)),
}


class RenderedMistakes(unittest.TestCase):
    def test_every_rendered_key_has_a_case(self):
        self.assertEqual(sorted(RENDERED_CASES), sorted(H.RENDERED))

    def test_variant_gets_its_hint_and_the_reference_none(self):
        for key, make in RENDERED_CASES.items():
            with self.subTest(mistake=key):
                ref, variant = make()
                self.assertNotEqual(ref.pixels, variant.pixels)
                student = noisy(variant, 2, seed=3)
                found = H.match(student, ref, {key: variant})
                self.assertTrue(found, f"no hint for {key}")
                self.assertEqual(found[0]["mistake"], key)
                self.assertEqual(found[0]["hint"], H.RENDERED[key])
                # the correct picture (rendered slightly differently) gets no hint
                self.assertEqual(H.match(noisy(ref, 2, seed=4), ref, {key: variant}), [])
                # a picture wrong in another way gets no hint either
                self.assertEqual(H.match(noisy(ref, 90, seed=5), ref, {key: variant}), [])

    def test_through_a_report_folder(self):
        """The files a test writes (NNN_variant_<key>.png beside NNN.json) become the hint."""
        ref, variant = RENDERED_CASES["depth_inverted"]()
        with tempfile.TemporaryDirectory() as src, tempfile.TemporaryDirectory() as out:
            pngio.write_png(os.path.join(src, "000_variant_depth_inverted.png"), variant)
            pngio.write_png(os.path.join(src, "000_variant_msaa_black_edges.png"), msaa_scene(True, 48, 40))
            Collect.write_report(None, src, noisy(variant, 1), ref)
            recs = H.collect(src, out, "lab5.zbuffer")
            self.assertEqual([h["mistake"] for h in recs[0]["hints"]], ["depth_inverted"])


class Collect(unittest.TestCase):
    """The grader's side of an image report: untrusted files in, re-encoded files + hints out."""

    def write_report(self, d: str, student: Png, ref: Png, n: str = "000") -> None:
        pngio.write_png(os.path.join(d, f"{n}_student.png"), student)
        pngio.write_png(os.path.join(d, f"{n}_reference.png"), ref)
        with open(os.path.join(d, f"{n}.json"), "w") as f:
            json.dump({"test": "lab3.golden.benchmark_flat", "label": "golden image", "metric": "pixels different",
                       "value": 1234, "threshold": 0, "limit": 0, "summary": "1234 pixels differ",
                       "student": f"{n}_student.png", "reference": f"{n}_reference.png", "diff": ""}, f)

    def test_collect_and_html(self):
        ref = reference()
        with tempfile.TemporaryDirectory() as src, tempfile.TemporaryDirectory() as out:
            self.write_report(src, H.flip_vertical(ref), ref)
            # hostile leftovers: a link, a huge file, a bad name, broken JSON
            os.symlink("/etc/passwd", os.path.join(src, "001.json"))
            with open(os.path.join(src, "002.json"), "w") as f:
                f.write("{not json")
            with open(os.path.join(src, "003.json"), "w") as f:
                json.dump({"student": "../../etc/passwd", "reference": "/etc/shadow"}, f)
            recs = H.collect(src, os.path.join(out, "images"), "lab3.golden")
            self.assertEqual(len(recs), 2)  # 000 and 003 (003 without pictures)
            r = recs[0]
            self.assertEqual(r["metric"], "pixels different")
            self.assertEqual(r["value"], 1234)
            self.assertEqual(r["hints"][0]["mistake"], "flip_vertical")
            for k in ("student", "reference", "diff"):
                self.assertTrue(os.path.exists(os.path.join(out, "images", r[k])), k)
            self.assertIsNone(recs[1]["student"])
            self.assertIsNone(recs[1]["reference"])
            # the heat map is black where the pictures agree
            diff = pngio.read_png(os.path.join(out, "images", r["diff"]))
            self.assertEqual(diff.width, ref.width)
            e = {"lab": 3, "unit": "3", "task": "T6", "bonus": False, "name": "lab3.golden.benchmark_flat",
                 "tags": ["task:T6", "points:0"], "max_score": 0, "score": 0,
                 "passed": False, "status": "failed", "message": "failed: CHECK( diff == 0 )", "output": "",
                 "seconds": 0.5, "hidden": False, "images": recs, "reference_seconds": 0.25}
            gs = G.gradescope([e], 1.0, {}, None)
            self.assertIn("hint: your image matches the reference flipped vertically", gs["tests"][0]["output"])
            self.assertIn("the reference: 0.25 s", gs["tests"][0]["output"])
            G.write_html(out, gs, [e], {})
            with open(os.path.join(out, "index.html"), encoding="utf-8") as f:
                doc = f.read()
            for needle in (f"images/{r['student']}", f"images/{r['reference']}", f"images/{r['diff']}",
                           "flipped vertically", "pixels different = 1234", "threshold 0",
                           "<td class='n'>0.25</td>"):
                self.assertIn(needle, doc)


@unittest.skipUnless(os.environ.get("RASTERLAB_TEST_COMMON"), "RASTERLAB_TEST_COMMON (test_common) not given")
class EndToEnd(unittest.TestCase):
    def test_report_from_the_test_support(self):
        exe = os.environ["RASTERLAB_TEST_COMMON"]
        with tempfile.TemporaryDirectory() as rep, tempfile.TemporaryDirectory() as scratch, \
                tempfile.TemporaryDirectory() as out:
            env = dict(os.environ, RASTERLAB_IMAGE_REPORT_DIR=rep, RASTERLAB_SCRATCH=scratch)
            r = subprocess.run([exe, "common.test_support.images_match"], capture_output=True, text=True, env=env)
            self.assertEqual(r.returncode, 0, r.stdout[-2000:])
            recs = H.collect(rep, out, "probe")
            self.assertEqual(len(recs), 2, os.listdir(rep))  # the mismatch, then the size mismatch
            a = recs[0]
            self.assertEqual(a["label"], "probe")
            self.assertEqual(a["metric"], "fraction of pixels over threshold")
            self.assertAlmostEqual(a["threshold"], 0.004, places=6)
            self.assertAlmostEqual(a["value"], 1 / 128, places=6)   # one pixel of 16x8
            self.assertIn("PSNR", a["summary"])
            s = pngio.read_png(os.path.join(out, a["student"]))
            ref = pngio.read_png(os.path.join(out, a["reference"]))
            self.assertEqual((s.width, s.height), (16, 8))
            self.assertEqual(H.agreement(s, ref, 0), 127 / 128)
            self.assertEqual(recs[1]["metric"], "size")
            self.assertIsNone(recs[1]["diff"])

    def test_report_out_of_the_sandbox(self):
        """The same test run the way the grader runs it: the reports written in the
        sandbox's private /tmp reach the grader's folder."""
        exe = os.environ["RASTERLAB_TEST_COMMON"]
        plan = R.detect([], [])
        with tempfile.TemporaryDirectory() as private, tempfile.TemporaryDirectory() as scratch, \
                tempfile.TemporaryDirectory() as out:
            os.chmod(scratch, 0o711)
            rep = tempfile.mkdtemp(dir=scratch)
            o = R.run_test(plan, exe, "common.test_support.images_match", R.Limits(timeout=20), private, scratch,
                           uid=G.slot_uids(1, 64150)[0], report_dir=rep)
            self.assertTrue(o.passed, o.message)
            self.assertIn("000.json", os.listdir(rep), f"namespaces={plan.namespaces}")
            recs = H.collect(rep, out, "probe")
            self.assertEqual(recs[0]["label"], "probe")
            self.assertTrue(os.path.exists(os.path.join(out, recs[0]["diff"])))

    @unittest.skipUnless(os.geteuid() == 0, "the tests run as another uid only when the grader is root")
    def test_codec_module_from_a_tree_the_test_cannot_reach(self):
        """A repository under a 0700 folder (root's home, a Debian 13 home): the test runs as
        an unprivileged uid that cannot open files there, so the image codec module the
        program loads on its first image write comes from a descriptor the sandbox opened."""
        exe = os.environ["RASTERLAB_TEST_COMMON"]
        plan = R.detect([], [])
        with tempfile.TemporaryDirectory() as locked, tempfile.TemporaryDirectory() as private, \
                tempfile.TemporaryDirectory() as scratch:
            os.chmod(locked, 0o700)
            tree = os.path.join(locked, "bin")
            os.mkdir(tree)
            for f in (exe, *(os.path.join(os.path.dirname(exe), n) for n in ("librasterlab_image_codec.so", "catch2-version.txt"))):
                shutil.copy2(f, tree)
            os.chmod(scratch, 0o711)
            rep = tempfile.mkdtemp(dir=scratch)
            o = R.run_test(plan, os.path.join(tree, os.path.basename(exe)), "common.test_support.images_match",
                           R.Limits(timeout=20), private, scratch, uid=G.slot_uids(1, 64150)[0], report_dir=rep)
            self.assertTrue(o.passed, o.message)
            self.assertIn("000.json", os.listdir(rep), f"namespaces={plan.namespaces}")

    def test_report_out_of_a_test_server(self):
        """The same through a test server (one program start, a forked process per test): the
        reports of each test arrive in that test's own folder once the server has ended."""
        exe = os.environ["RASTERLAB_TEST_COMMON"]
        plan = R.detect([], [])
        name = "common.test_support.images_match"
        with tempfile.TemporaryDirectory() as private, tempfile.TemporaryDirectory() as scratch, \
                tempfile.TemporaryDirectory() as out:
            os.chmod(scratch, 0o711)
            jobs = [S.Job(i, exe, name, R.Limits(timeout=20)) for i in range(2)]
            outcomes, recs = {}, {}

            def on_done(job, o):
                outcomes[job.key] = o

            def on_reports(job, folder):
                recs[job.key] = H.collect(folder, out, f"probe{job.key}")

            # this test passes and writes its reports anyway: ask for every test's reports
            S.run_all(plan, jobs, G.slot_uids(1, 64150), private, scratch, on_done, on_reports, all_reports=True)
            self.assertEqual(sorted(outcomes), [0, 1])
            for k in (0, 1):
                self.assertEqual(outcomes[k].status, "passed", outcomes[k].message)
                self.assertEqual(len(recs[k]), 2, f"namespaces={plan.namespaces}")  # each test its own two
                self.assertEqual(recs[k][0]["label"], "probe")


if __name__ == "__main__":
    unittest.main(verbosity=2)

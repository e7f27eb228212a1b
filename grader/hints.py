"""Hints for known mistakes: when an image test fails, the student's image is
compared with known-wrong variants of the reference, each made by injecting one
mistake. A match becomes a hint in the report ("your image matches the
reference flipped vertically — check the viewport's y").

Two tables; a later lab adds a mistake with ONE entry:
  IMAGE_VARIANTS  mistakes that can be injected into the final reference image
                  (a function of the reference picture);
  RENDERED        mistakes that cannot (an inverted depth test, MSAA "black
                  edges", the notes' clockwise rotation): the test renders the
                  variant itself and hands it over with
                  test::offer_mistake_variant("<key>", image) (tests/support).

Hints are advice shown beside a failed test; they never change a score. The
pictures are written by the test process, which runs student code, so they
are treated as untrusted input: decoded with limits and re-encoded by the grader.
"""
from __future__ import annotations

import json
import os
import re
import zlib
from dataclasses import dataclass
from typing import Callable

import pngio
from pngio import Png

MATCH_FRACTION = 0.98   # a variant "matches" when this share of pixels agree ...
CODE_TOLERANCE = 3      # ... within this many 8-bit sRGB codes in every channel
MAX_REPORTS = 8         # per test
MAX_FILE = 16 << 20
# Pixels decoded per test, all its reports together: the reports are written by the test
# (untrusted) and decoded in pure Python, so a failed test's planted 8192x8192 images must
# not cost the grader half an hour. 2 Mpx holds a 960x540 student/reference pair twice over;
# the tests' own pictures are far smaller.
MAX_PIXELS = 2 << 20


def _srgb_encode(x: float) -> float:
    return 12.92 * x if x <= 0.0031308 else 1.055 * x ** (1 / 2.4) - 0.055


def _srgb_decode(x: float) -> float:
    return x / 12.92 if x <= 0.04045 else ((x + 0.055) / 1.055) ** 2.4


def _lut(img: Png, f: Callable[[float], float]) -> Png:
    table = bytes(max(0, min(255, round(255 * f(v / 255)))) for v in range(256))
    return Png(img.width, img.height, img.channels, bytearray(bytes(img.pixels).translate(table)))


def flip_vertical(img: Png) -> Png:
    s = img.width * img.channels
    rows = [img.pixels[y * s:(y + 1) * s] for y in range(img.height)]
    return Png(img.width, img.height, img.channels, bytearray(b"".join(reversed(rows))))


def flip_horizontal(img: Png) -> Png:
    c, s, out = img.channels, img.width * img.channels, bytearray()
    for y in range(img.height):
        row = img.pixels[y * s:(y + 1) * s]
        for x in range(img.width - 1, -1, -1):
            out += row[x * c:(x + 1) * c]
    return Png(img.width, img.height, c, out)


def transpose(img: Png) -> Png:
    c, w, h, out = img.channels, img.width, img.height, bytearray()
    for x in range(w):          # new row x ...
        for y in range(h):      # ... holds old column x
            i = (y * w + x) * c
            out += img.pixels[i:i + c]
    return Png(h, w, c, out)


@dataclass(frozen=True)
class Variant:
    key: str
    make: Callable[[Png], Png]
    hint: str


# Mistakes injected into the final reference image. One entry per mistake.
IMAGE_VARIANTS = [
    Variant("flip_vertical", flip_vertical,
            "your image matches the reference flipped vertically — check the viewport's y "
            "(视口变换: row 0 of an Image is the bottom; y grows upwards)"),
    Variant("flip_horizontal", flip_horizontal,
            "your image matches the reference mirrored left-right — check the sign of x in the "
            "viewport / view transform (a right-handed camera looks down −z)"),
    Variant("uv_swapped", transpose,
            "your image matches the reference with x and y swapped (transposed) — check the order of "
            "u and v (or of x and y) in the lookup: u is the column, v the row"),
    Variant("srgb_twice", lambda im: _lut(im, _srgb_encode),
            "your image matches the reference with the sRGB curve applied twice (too bright, washed out) — "
            "encode linear colour to sRGB (gamma correction, 伽马校正) once, only when the image is written"),
    Variant("srgb_missing", lambda im: _lut(im, _srgb_decode),
            "your image matches the reference without the sRGB encoding (too dark) — the framebuffer holds "
            "linear colour; encode it to sRGB once when the image is written"),
]

# Mistakes a test renders itself (test::offer_mistake_variant(key, image)). One entry per mistake.
RENDERED = {
    "depth_inverted": "your image matches the reference rendered with the depth test inverted — the nearer "
                      "fragment must win: keep a fragment when its depth is LESS than the z-buffer's (深度缓冲)",
    "depth_nothing_passes": "your image matches the reference with the depth test inverted against a buffer "
                            "cleared to 1 (far): no fragment passes, only the background is left — keep a "
                            "fragment when its depth is LESS than the stored one (深度测试, GL_LESS)",
    "msaa_black_edges": "your image matches the reference with black MSAA edges — the samples a triangle does "
                        "not cover must keep the clear colour (clear every sample, resolve all of them)",
    "rotation_clockwise": "your image matches the reference drawn with the notes' clockwise rotation matrix — "
                          "R(θ) = [[cos θ, −sin θ], [sin θ, cos θ]] turns counter-clockwise (see docs/errata.md)",
    "uv_swapped": "your image matches the reference with u and v swapped in the texture lookup — u indexes the "
                  "texture's columns, v its rows",
}


def agreement(a: Png, b: Png, tol: int = CODE_TOLERANCE) -> float:
    """Share of pixels whose every channel differs by at most `tol` codes (0 when sizes differ)."""
    if (a.width, a.height) != (b.width, b.height):
        return 0.0
    a, b = a.rgb(), b.rgb()
    pa, pb, n, good = a.pixels, b.pixels, a.width * a.height, 0
    for i in range(0, 3 * n, 3):
        if (abs(pa[i] - pb[i]) <= tol and abs(pa[i + 1] - pb[i + 1]) <= tol and abs(pa[i + 2] - pb[i + 2]) <= tol):
            good += 1
    return good / n if n else 0.0


def match(student: Png, reference: Png, rendered: dict | None = None) -> list[dict]:
    """The known mistakes the student's image matches, best first:
    [{"mistake", "hint", "agreement"}]. `rendered`: {key: Png} offered by the test."""
    base = agreement(student, reference)
    found = []
    cands = [(v.key, v.hint, lambda v=v: v.make(reference)) for v in IMAGE_VARIANTS]
    for key, img in (rendered or {}).items():
        if key in RENDERED:
            cands.append((key, RENDERED[key], lambda img=img: img))
    seen = set()
    for key, hint, make in cands:
        if key in seen:
            continue
        try:
            variant = make()
        except (ValueError, ZeroDivisionError):
            continue
        if variant.pixels == reference.rgb().pixels and variant.width == reference.width:
            continue  # the mistake changes nothing in this picture (e.g. a symmetric scene)
        a = agreement(student, variant)
        if a >= MATCH_FRACTION and a > base:
            found.append({"mistake": key, "hint": hint, "agreement": round(a, 4)})
            seen.add(key)
    found.sort(key=lambda h: -h["agreement"])
    return found


def heat_map(a: Png, b: Png) -> Png:
    """Largest channel difference: black (equal) → red → yellow (64 codes or more)."""
    a, b = a.rgb(), b.rgb()
    out = bytearray(3 * a.width * a.height)
    pa, pb = a.pixels, b.pixels
    for i in range(0, len(out), 3):
        m = max(abs(pa[i] - pb[i]), abs(pa[i + 1] - pb[i + 1]), abs(pa[i + 2] - pb[i + 2]))
        if m:
            t = min(1.0, m / 64)
            out[i] = round(96 + 159 * min(1.0, 2 * t))
            out[i + 1] = round(255 * max(0.0, 2 * t - 1))
    return Png(a.width, a.height, 3, out)


def _num(v) -> float | None:
    return float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else None


def collect(report_dir: str, dest: str, prefix: str) -> list[dict]:
    """Reads the image reports a test process wrote into `report_dir` (untrusted),
    writes re-encoded student/reference/diff PNGs to `dest` as <prefix>-NNN-*.png and
    returns [{label, metric, value, threshold, limit, summary, student, reference, diff,
    hints}] with file names relative to `dest`."""
    out: list[dict] = []
    if not os.path.isdir(report_dir):
        return out
    names = sorted(n for n in os.listdir(report_dir) if re.fullmatch(r"\d{3}\.json", n))[:MAX_REPORTS]
    budget = [MAX_PIXELS]
    for name in names:
        n = name[:3]
        try:
            path = os.path.join(report_dir, name)
            if os.path.islink(path) or os.path.getsize(path) > 65536:
                continue
            with open(path, encoding="utf-8") as f:
                meta = json.load(f)
            if not isinstance(meta, dict):
                continue

            def load(fname):
                if not isinstance(fname, str) or not re.fullmatch(rf"{n}_[a-z_]+\.png", fname):
                    return None
                p = os.path.join(report_dir, fname)
                if os.path.islink(p) or not os.path.isfile(p) or os.path.getsize(p) > MAX_FILE:
                    return None
                if budget[0] <= 0:
                    return None
                try:
                    img = pngio.read_png(p, max_pixels=budget[0])
                except ValueError:
                    return None  # not a PNG this reads, or over the budget: the report keeps its text
                budget[0] -= img.width * img.height
                return img.rgb()

            student, reference = load(meta.get("student")), load(meta.get("reference"))
            rendered = {}
            for f in sorted(os.listdir(report_dir)):
                m = re.fullmatch(rf"{n}_variant_([a-z_]+)\.png", f)
                if m and m.group(1) in RENDERED and len(rendered) < 16:
                    img = load(f)
                    if img:
                        rendered[m.group(1)] = img
            rec = {"label": str(meta.get("label", ""))[:200], "metric": str(meta.get("metric", ""))[:100],
                   "value": _num(meta.get("value")), "threshold": _num(meta.get("threshold")),
                   "limit": _num(meta.get("limit")), "summary": str(meta.get("summary", ""))[:2000],
                   "student": None, "reference": None, "diff": None, "hints": []}
            os.makedirs(dest, exist_ok=True)
            if student:
                rec["student"] = f"{prefix}-{n}-student.png"
                pngio.write_png(os.path.join(dest, rec["student"]), student)
            if reference:
                rec["reference"] = f"{prefix}-{n}-reference.png"
                pngio.write_png(os.path.join(dest, rec["reference"]), reference)
            if student and reference:
                if (student.width, student.height) == (reference.width, reference.height):
                    rec["diff"] = f"{prefix}-{n}-diff.png"
                    pngio.write_png(os.path.join(dest, rec["diff"]), heat_map(student, reference))
                rec["hints"] = match(student, reference, rendered)
            out.append(rec)
        except (OSError, ValueError, UnicodeDecodeError, RecursionError, MemoryError, zlib.error):
            continue  # a report the grader cannot read is left out (advice only)
    return out

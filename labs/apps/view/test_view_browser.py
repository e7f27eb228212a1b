#!/usr/bin/env python3
"""rasterlab_view in a real browser (Debian's headless Chromium through
chromium-driver's W3C WebDriver protocol; python3 stdlib only).

  test_view_browser.py --bin DIR --render RASTERLAB_RENDER --out DIR

DIR holds rasterlab_view and its workers. Checks, each against an independent
path (rasterlab_render, run on the command the page reports):
  1. the frame the page shows after a real mouse drag equals `./lab render` of
     the camera the page reports (pixel for pixel), and the drag moved the camera;
  2. a click on an option (--shadows none) changes the picture as the render plan
     says: the plan drops the shadow pass, the counter 'shadow passes' goes to 0,
     no pixel gets darker and some get lighter, and the picture equals
     `./lab render ... --shadows none`; the screenshot button writes that PNG;
  2b. the --shadows menu is rasterlab_render's list; the command line's --fov
     (without --eye/--target), --near, --far, --pixel, --light and --debug are the
     page's first frame, and --near/--far/--fov stay after a drag;
  3. an unimplemented lab shows its message: a worker built with Lab 6's starter
     code (every body throws NotImplemented) makes the page say
     "Lab 6: `...` not implemented yet: flat colour";
  4. a crash and a hang in a lab function (a hostile Lab 6) are messages on the
     page, the server lives on, and the next frame is tried with a new renderer.
A screenshot of the page is saved in --out. Exit 77 (skipped) only when
Chromium or chromium-driver is not installed.
"""
from __future__ import annotations

import argparse
import json
import os
import shutil
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewtest as vt  # noqa: E402

FAILURES: list[str] = []


def check(cond: bool, what: str) -> bool:
    print(("ok      " if cond else "FAILED  ") + what, flush=True)
    if not cond:
        FAILURES.append(what)
    return cond


def shown(wd: vt.WebDriver) -> dict:
    return wd.js("return window.rasterlab.shown")


def settle(wd: vt.WebDriver, frames_before: int, what: str, timeout: float = 120.0) -> dict:
    wd.wait(f"return window.rasterlab.frames + window.rasterlab.errors > {frames_before} && !window.rasterlab.busy()",
            timeout, what)
    return wd.js("return {shown: window.rasterlab.shown, reply: window.rasterlab.lastReply, "
                 "frames: window.rasterlab.frames, errors: window.rasterlab.errors}")


def pixels_of(b64: str) -> vt.pngio.Png:
    import base64
    return vt.decode_png(base64.b64decode(b64))


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--bin", required=True)
    ap.add_argument("--render", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--keep", action="store_true", help="keep the logs and pictures of a passing run too")
    a = ap.parse_args()
    browser = vt.find_browser()
    if not browser:
        print("chromium and chromium-driver are not installed (./lab test installs them): skipped")
        return vt.SKIP
    driver, chrome = browser
    os.makedirs(a.out, exist_ok=True)
    tmp = tempfile.mkdtemp(prefix="rasterlab-view-test-")
    view_exe = os.path.join(a.bin, "rasterlab_view")
    t_start = time.time()
    wd = vt.WebDriver(driver, chrome, os.path.join(tmp, "profile"), os.path.join(a.out, "chromedriver.log"))
    views = []
    try:
        # ---------------------------------------------------------- 1. the drag
        small = ["--width", "320", "--height", "180", "--shadow-res", "512", "--threads", "2"]
        v = vt.View(view_exe, ["--scene", "benchmark", *small, "--out", os.path.join(a.out, "shots")],
                    os.path.join(a.out, "view.log"))
        views.append(v)
        wd.go(v.url + "/")
        first = settle(wd, 0, "the first frame")
        check(first["reply"].get("status") == "ok" and first["shown"] is not None, "the page shows the first frame")
        cam0 = first["shown"]["camera"]
        # The --shadows menu offers exactly what rasterlab_render takes (its --help's list).
        import re
        import subprocess
        m = re.search(r"--shadows ([a-z0-9|-]+)", subprocess.run([a.render, "--help"], capture_output=True, text=True).stdout)
        modes = sorted(m.group(1).split("|")) if m else []
        menu = wd.js("return [...document.querySelectorAll('#opt-shadows option')].map((o) => o.value)")
        check(len(modes) >= 5 and sorted(menu) == modes, f"the --shadows menu is rasterlab_render's list: {menu} vs {modes}")
        img = wd.find("#frame")
        n = first["frames"] + first["errors"]
        wd.drag(img, [(12, 4)] * 5)
        after = settle(wd, n, "a frame after the drag")
        s = after["shown"]
        check(s["camera"] != cam0 and "--eye" in s["camera"], f"the drag moved the camera ({cam0} -> {s['camera']})")
        shown_b64 = wd.js("return window.rasterlab.shownPngBase64()")  # the bytes the <img> shows
        page_png = pixels_of(shown_b64)
        ref = vt.render_like(a.render, s["command"], os.path.join(a.out, "after_drag_render.png"))
        check(page_png.width == ref.width and page_png.height == ref.height and page_png.pixels == ref.pixels,
              "the frame after the drag equals ./lab render of the camera the page reports")
        with open(os.path.join(a.out, "after_drag_page.png"), "wb") as f:
            import base64
            f.write(base64.b64decode(shown_b64))

        # ---------------------------------------------------------- 2. an option
        before_plan = after["reply"]["plan"]
        cnt = after["reply"]["counters"]
        check("shadow pass for light 0" in before_plan and cnt["shadow passes"] + cnt["shadow maps reused"] == 5,
              "before the click the plan has the benchmark's shadow pass (5 cube faces drawn, or kept from the first frame)")
        n = after["frames"] + after["errors"]
        wd.click(wd.find("#opt-shadows"))
        wd.click(wd.find("#opt-shadows option[value='none']"))
        toggled = settle(wd, n, "a frame after --shadows none")
        r = toggled["reply"]
        check("shadow pass: --shadows none" in r["plan"] and "shadow pass for light" not in r["plan"],
              "the plan says the shadow pass is left out (--shadows none)")
        check(r["counters"]["shadow passes"] == 0 and r["counters"]["shadow maps reused"] == 0,
              "the counters 'shadow passes' and 'shadow maps reused' are 0")
        lit = pixels_of(wd.js("return window.rasterlab.shownPngBase64()"))
        darker = sum(1 for x, y in zip(lit.pixels, page_png.pixels) if x < y)
        lighter = sum(1 for x, y in zip(lit.pixels, page_png.pixels) if x > y)
        check(darker == 0 and lighter > 100, f"without shadows no pixel is darker and {lighter} codes are lighter")
        ref2 = vt.render_like(a.render, toggled["shown"]["command"], os.path.join(a.out, "no_shadows_render.png"))
        check("--shadows none" in toggled["shown"]["command"] and lit.pixels == ref2.pixels,
              "the page's picture equals ./lab render ... --shadows none")
        wd.click(wd.find("#shot"))
        shot = wd.wait("return window.rasterlab.lastShot", 120, "the screenshot button")
        ok = os.path.exists(shot["file"])
        if ok:
            ref3 = vt.render_like(a.render, shot["file_command"], os.path.join(a.out, "shot_render.png"))
            ok = vt.pngio.read_png(shot["file"]).pixels == ref3.pixels
            with open(shot["file"], "rb") as f1, open(os.path.join(a.out, "shot_render.png"), "rb") as f2:
                same_bytes = f1.read() == f2.read()
            check(same_bytes, "the screenshot file is byte for byte the PNG ./lab render writes")
        check(ok, f"the screenshot button wrote {shot.get('file')}, the picture of ./lab render")
        status, body, _ = v.get(shot["url"])
        check(status == 200 and body.startswith(b"\x89PNG"), "the view serves the screenshot it wrote")
        with open(os.path.join(a.out, "page.png"), "wb") as f:
            f.write(wd.screenshot())
        check(os.path.getsize(os.path.join(a.out, "page.png")) > 10000, "a screenshot of the page (page.png)")

        # ---------------------------------------------------------- 2b. the command line's options
        # --fov (without --eye/--target: the default camera's), --near, --far, --pixel and --light
        # given to ./lab view are the page's first frame, and stay as the camera moves.
        from urllib.parse import parse_qs
        v2 = vt.View(view_exe, ["--scene", "benchmark", *small, "--fov", "30", "--near", "0.5", "--far", "50",
                                "--pixel", "40,30", "--light", "0", "--debug", "coverage"], os.path.join(a.out, "view_options.log"))
        views.append(v2)
        wd.go(v2.url + "/")
        f2 = settle(wd, 0, "the first frame with the command line's options")
        q = parse_qs(f2["shown"]["query"]) if f2["shown"] else {}
        got = {k: q.get(k, [None])[0] for k in ("fov", "near", "far", "pixel", "debug")}
        check(got == {"fov": "30", "near": "0.5", "far": "50", "pixel": "40,30", "debug": "coverage"}
              and f2["reply"].get("view", {}).get("pixel") == [40, 30],
              f"the first frame has the command line's --fov, --near, --far, --pixel, --debug: {got}")
        check("--fov 30 --near 0.5 --far 50" in f2["shown"]["command"], f"and its command: {f2['shown']['command']}")
        n = f2["frames"] + f2["errors"]
        wd.drag(wd.find("#frame"), [(10, 3)] * 3)
        f2b = settle(wd, n, "a frame after a drag with the command line's range")
        q = parse_qs(f2b["shown"]["query"])
        check(q.get("near") == ["0.5"] and q.get("far") == ["50"] and q.get("fov") == ["30"]
              and f2b["shown"]["camera"] != f2["shown"]["camera"],
              f"after a drag the page keeps --near 0.5 --far 50 --fov 30 ({f2b['shown']['camera']})")
        n = f2b["frames"] + f2b["errors"]
        wd.click(wd.find("#opt-debug"))
        wd.click(wd.find("#opt-debug option[value='shadow-map']"))
        f2c = settle(wd, n, "the shadow-map view with the command line's --light")
        q = parse_qs(f2c["shown"]["query"])
        check(q.get("light") == ["0"] and f2c["reply"].get("view", {}).get("light") == 0,
              f"the shadow-map view gets the command line's --light 0: {f2c['shown']['query']}")
        v2.stop()

        # ---------------------------------------------------------- 3. an unfinished lab
        starter = os.path.join(a.bin, "rasterlab_view_worker_lab06_starter")
        v3 = vt.View(view_exe, ["--scene", "benchmark", *small, "--worker", starter], os.path.join(a.out, "view_starter.log"))
        views.append(v3)
        wd.go(v3.url + "/")
        f3 = settle(wd, 0, "the starter's first frame")
        text = wd.js("return document.getElementById('messages').innerText")
        check("Lab 6: `" in text and "not implemented yet: flat colour" in text,
              f"the page names the unfinished Lab 6 function: {text.strip()[:120]!r}")
        check(f3["reply"].get("status") == "ok" and f3["shown"] is not None, "the starter's frame is drawn (flat colour)")
        v3.stop()

        # ---------------------------------------------------------- 4. a crash and a hang
        hostile = os.path.join(a.bin, "rasterlab_view_worker_hostile")
        for case, colour, expect in (("crash", (0.125, 0.5, 0.5), "SIGSEGV"), ("hang", (0.375, 0.5, 0.5), "longer than 3 s")):
            scene = os.path.join(tmp, f"{case}.gltf")
            vt.write_quad_gltf(scene, colour)
            vh = vt.View(view_exe, [scene, *small, "--worker", hostile, "--frame-timeout", "3"],
                         os.path.join(a.out, f"view_{case}.log"))
            views.append(vh)
            wd.go(vh.url + "/")
            fh = settle(wd, 0, f"the {case}'s first frame")
            text = wd.js("return document.getElementById('messages').innerText")
            check(fh["errors"] >= 1 and expect in text, f"{case}: the page says what happened: {text.strip()[:160]!r}")
            status, body, _ = vh.get("/info")
            check(status == 200, f"{case}: the server lives on (GET /info answers {status})")
            n = fh["frames"] + fh["errors"]
            wd.click(wd.find("#messages button"))  # "try again"
            again = settle(wd, n, f"the {case}'s second frame")
            check(again["reply"].get("worker_starts", 0) >= 2, f"{case}: the next frame started a new renderer "
                                                               f"(renderer starts: {again['reply'].get('worker_starts')})")
            code = vh.stop()
            check(code == 0, f"{case}: Ctrl-C stops the server cleanly (exit {code})")
        check(v.stop() == 0, "Ctrl-C stops the first server cleanly")
    finally:
        wd.close()
        for x in views:
            x.stop()
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"{len(FAILURES)} failed, in {time.time() - t_start:.1f} s")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())

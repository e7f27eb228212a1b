#!/usr/bin/env python3
"""Benchmark of ./lab view (rasterlab_view), in a Markdown table for docs/performance.md.

  tools/bench_view.py [--bin build/release/bin] [--frames 40] [--drags 20] [--threads 1,2]
                      [--size 960x540] [--out out/bench/view.md]

For each thread count it starts rasterlab_view on the benchmark scene
(--scene benchmark, 960x540, the build's labs: the reference in the course
repository) and measures
  * frames per second: --frames frames of an orbit (2 degrees apart, so no two
    are alike) asked for one after the other over HTTP, as the page does (one in
    flight); fps = frames / elapsed, and the median time per frame split into the
    worker's drawing, its PNG encoding and the rest (HTTP, base64);
  * the latency from a mouse event to the new frame on the page: Debian's
    headless Chromium (chromium-driver) on the page, --drags drags of one 10-pixel
    mouse move each (W3C Actions, one pointermove event), waiting for the page to be
    idle between them;
    the page times each from the pointermove event's timeStamp to the frame's
    first paint after decoding (requestAnimationFrame). Medians are quoted.
Not a test: nothing is asserted. Needs chromium and chromium-driver for the latency.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import tempfile
import time

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.join(ROOT, "labs", "apps", "view"))
import viewtest as vt  # noqa: E402


def orbit_query(info, i: int, size) -> str:
    c = info["camera"]
    eye, target = c["eye"], c["target"]
    d = [eye[k] - target[k] for k in range(3)]
    dist = math.sqrt(sum(x * x for x in d))
    yaw, pitch = math.atan2(d[0], d[2]) + math.radians(2 * i), math.asin(d[1] / dist)
    e = [target[0] + dist * math.cos(pitch) * math.sin(yaw), target[1] + dist * math.sin(pitch),
         target[2] + dist * math.cos(pitch) * math.cos(yaw)]
    centre, r = info["ready"]["centre"], max(info["ready"]["radius"], 1e-6)
    dc = math.sqrt(sum((e[k] - centre[k]) ** 2 for k in range(3)))
    near, far = max(dc - 1.5 * r, 1e-3 * max(dc, r)), dc + 1.5 * r
    f = lambda v: ",".join(f"{x:.7g}" for x in v)  # noqa: E731
    return (f"width={size[0]}&height={size[1]}&eye={f(e)}&target={f(target)}&up=0,1,0&fov={c['fov']:.7g}"
            f"&near={near:.7g}&far={far:.7g}")


def bench_fps(view_exe, threads, frames, size, log):
    v = vt.View(view_exe, ["--scene", "benchmark", "--width", str(size[0]), "--height", str(size[1]), "--threads", str(threads)], log)
    try:
        _, info = vt.get_json(v.url + "/info")
        for i in range(3):  # warm-up: the textures and the shadow maps are prepared once per scene
            vt.get_json(f"{v.url}/frame?{orbit_query(info, i, size)}&threads={threads}")
        render, encode, total, cpu = [], [], [], []
        t0 = time.perf_counter()
        for i in range(frames):
            t = time.perf_counter()
            status, j = vt.get_json(f"{v.url}/frame?{orbit_query(info, 10 + i, size)}&threads={threads}")
            total.append((time.perf_counter() - t) * 1000)
            if status != 200:
                raise RuntimeError(f"frame {i}: {status} {j.get('error')}")
            render.append(j["render_ms"])
            encode.append(j["encode_ms"])
            cpu.append(j["cpu_ms"])
        elapsed = time.perf_counter() - t0
        return {"fps": frames / elapsed, "render": statistics.median(render), "encode": statistics.median(encode),
                "total": statistics.median(total), "cpu": statistics.median(cpu)}
    finally:
        v.stop()


def bench_latency(view_exe, threads, drags, size, out):
    browser = vt.find_browser()
    if not browser:
        return None
    v = vt.View(view_exe, ["--scene", "benchmark", "--width", str(size[0]), "--height", str(size[1]), "--threads", str(threads)],
                os.path.join(out, f"view_latency_{threads}.log"))
    tmp = tempfile.mkdtemp(prefix="rasterlab-bench-view-")
    wd = vt.WebDriver(*browser, os.path.join(tmp, "profile"), os.path.join(out, "chromedriver.log"))
    try:
        wd.go(v.url + "/")
        wd.wait("return window.rasterlab.frames >= 1 && !window.rasterlab.busy()", 300)
        img = wd.find("#frame")
        wd.drag(img, [(10, 0)])  # warm-up
        wd.wait("return !window.rasterlab.busy()", 300)
        lat = []
        for i in range(drags):
            n = wd.js("return window.rasterlab.latencies.length")
            wd.drag(img, [(10 if i % 2 == 0 else -10, 0)], step_ms=0)  # one pointermove event
            wd.wait(f"return window.rasterlab.latencies.length > {n} && !window.rasterlab.busy()", 300)
            lat.append(wd.js(f"return window.rasterlab.latencies[{n}]"))  # that event's frame
        return {"median": statistics.median(lat), "min": min(lat), "max": max(lat), "n": len(lat)}
    finally:
        wd.close()
        v.stop()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bin", default=os.path.join(ROOT, "build", "release", "bin"))
    ap.add_argument("--frames", type=int, default=40)
    ap.add_argument("--drags", type=int, default=20)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--size", default="960x540")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "bench", "view.md"))
    a = ap.parse_args()
    size = tuple(int(x) for x in a.size.split("x"))
    threads = [int(t) for t in a.threads.split(",")]
    os.makedirs(os.path.dirname(a.out), exist_ok=True)
    view_exe = os.path.join(a.bin, "rasterlab_view")
    load0 = os.getloadavg()
    rows = {}
    for t in threads:
        print(f"bench_view: {t} thread(s): {a.frames} frames ...", flush=True)
        rows[t] = bench_fps(view_exe, t, a.frames, size, os.path.join(os.path.dirname(a.out), f"view_fps_{t}.log"))
        print(f"bench_view: {t} thread(s): {a.drags} drags in Chromium ...", flush=True)
        rows[t]["latency"] = bench_latency(view_exe, t, a.drags, size, os.path.dirname(a.out))
    load1 = os.getloadavg()
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    cols = " | ".join(f"{t} thread{'s' if t > 1 else ''}" for t in threads)
    md = [f"`./lab view --scene benchmark` at {size[0]}x{size[1]}, the reference build; {os.cpu_count()} cores ({cpu}); "
          f"load average {load0[0]:.1f} before, {load1[0]:.1f} after. tools/bench_view.py, {time.strftime('%Y-%m-%d %H:%M')}.",
          "", f"| | {cols} |", "|---" * (len(threads) + 1) + "|"]
    md.append("| frames per second (" + f"{a.frames} orbit frames, one in flight) | " +
              " | ".join(f"{rows[t]['fps']:.1f}" for t in threads) + " |")
    md.append("| median frame, HTTP round trip (ms) | " + " | ".join(f"{rows[t]['total']:.1f}" for t in threads) + " |")
    md.append("| of which drawing (worker, ms) | " + " | ".join(f"{rows[t]['render']:.1f}" for t in threads) + " |")
    md.append("| of which PNG encoding (stored, not deflated; ms) | " + " | ".join(f"{rows[t]['encode']:.1f}" for t in threads) + " |")
    md.append("| the worker's CPU time per frame, all threads (ms; what the frame costs whatever else runs) | " +
              " | ".join(f"{rows[t]['cpu']:.1f}" for t in threads) + " |")
    md.append(f"| mouse event to the new frame on the page, median of {a.drags} drags (ms) | " +
              " | ".join(f"{rows[t]['latency']['median']:.1f} ({rows[t]['latency']['min']:.0f}-{rows[t]['latency']['max']:.0f})"
                         if rows[t]["latency"] else "no Chromium" for t in threads) + " |")
    text = "\n".join(md) + "\n"
    with open(a.out, "w") as f:
        f.write(text)
    with open(os.path.splitext(a.out)[0] + ".json", "w") as f:
        json.dump({"size": size, "rows": rows, "load": [load0, load1]}, f, indent=1)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""rasterlab_view without a browser (python3 stdlib only).

  test_view_http.py [--cli] --bin DIR --render RASTERLAB_RENDER --out DIR

--cli: the command line: bad options and files are one line and exit 2 / 1
(checked by rasterlab_render's own parser, in the worker); --help lists
rasterlab_render's --shadows choices; --fov and --near/--far without --eye/--target
apply to the default camera; --record writes a
directory of PNGs (each frame equal to `./lab render` of the camera it lists in
cameras.txt), an animated GIF, and an MP4 through ffmpeg (frames and size read back with
ffprobe), or without ffmpeg the one line that says it is needed.

Default: the HTTP server. A frame equals `./lab render` of the command it
reports; a malformed request is a 4xx with a one-line reason; no file outside
the page and the view's own outputs is served; a frame request still waiting
when a newer one arrives is dropped (409), never queued; every debug view
answers with what it should (the MSAA pattern of Lab 4, the ground's normal,
window depth 1 for the background, the shadow map as its title says ...); /info
sends the --shadows choices rasterlab_render takes and the command line's camera
range, --light and --pixel; a lab's starter code (Labs 3, 4, 5, 6: every body throws
NotImplemented) is a message naming the function, with the lower labs' picture
(Lab 4's: the overdraw view counted by Lab 3's coverage, the same as Lab 4's); Ctrl-C stops the server and its worker, also in the middle
of a frame.
"""
from __future__ import annotations

import argparse
import base64
import json
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import viewtest as vt  # noqa: E402

FAILURES: list[str] = []



def recv_all(sock: socket.socket, limit: int = 1 << 16) -> str:
    """The whole reply of a Connection: close request (headers and body may come in
    separate segments, so one recv() is not enough)."""
    data = b""
    while len(data) < limit:
        chunk = sock.recv(4096)
        if not chunk:
            break
        data += chunk
    return data.decode(errors="replace")

def check(cond: bool, what: str) -> bool:
    print(("ok      " if cond else "FAILED  ") + what, flush=True)
    if not cond:
        FAILURES.append(what)
    return cond


CAM = "eye=0,3,8&target=0,0.5,0&up=0,1,0&fov=45&near=0.1&far=40"
SMALL = "width=160&height=90&shadow-res=256&threads=2"


def run(args: list[str], timeout: float = 120):
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout)


def one_line(text: str) -> bool:
    return len(text.strip().splitlines()) == 1


def help_choices(help_text: str, option: str) -> list[str]:
    """The choices a --help lists for `option`, as "--shadows a|b|c" (rasterlab_render's
    usage line and the view's)."""
    m = re.search(re.escape(option) + r" ([a-z0-9-]+(?:\|[a-z0-9-]+)+)", help_text)
    return m.group(1).split("|") if m else []


def render_shadow_modes(render: str) -> list[str]:
    return help_choices(run([render, "--help"]).stdout, "--shadows")


def cli(a) -> None:
    view = os.path.join(a.bin, "rasterlab_view")
    for args, code, expect in [
        (["--scene", "benchmark", "--aa", "msaa64"], 2, "--aa: 'msaa64' is not an antialiasing method"),
        (["--scene", "benchmark", "--eye", "1,2,3"], 2, "--eye: needs --target too"),
        (["--scene", "benchmark", "--explain", "x"], 2, "--explain: not an option of rasterlab_view"),
        (["--scene", "benchmark", "--port", "70000"], 2, "--port: 70000 is outside 0..65535"),
        (["--scene", "benchmark", "--bogus"], 2, "--bogus: not an option of rasterlab_view"),
        (["/nonexistent/scene.glb"], 1, "/nonexistent/scene.glb"),
        ([], 2, "SCENE: no scene given"),
    ]:
        r = run([view, *args])
        check(r.returncode == code and expect in r.stderr and one_line(r.stderr),
              f"rasterlab_view {' '.join(args)}: exit {r.returncode} (want {code}), {r.stderr.strip()!r}")
    # The shadow modes the view's --help lists are rasterlab_render's (one list, view/choices.hpp).
    modes = render_shadow_modes(a.render)
    vmodes = help_choices(run([view, "--help"]).stdout, "--shadows")
    check(len(modes) >= 5 and "pcf1" in modes and sorted(vmodes) == sorted(modes),
          f"rasterlab_view --help lists rasterlab_render's --shadows choices: {vmodes} vs {modes}")
    # --fov (and --near/--far) without --eye/--target: the default camera with that fov and depth
    # range (rasterlab_render takes them only with an explicit camera; the view applies them to
    # the camera it starts from). Bad values: rasterlab_render's reasons.
    for args, code, expect in [
        (["--scene", "benchmark", "--fov", "180"], 2, "--fov: '180' is not a vertical field of view"),
        (["--scene", "benchmark", "--near", "0.5"], 2, "--near: needs --far too"),
        (["--scene", "benchmark", "--fov", "30", "--fov", "40"], 2, "--fov: given twice"),
        (["--scene", "benchmark", "--up", "0,0,1"], 2, "--up: only with --eye and --target"),
    ]:
        r = run([view, *args])
        check(r.returncode == code and expect in r.stderr and one_line(r.stderr),
              f"rasterlab_view {' '.join(args)}: exit {r.returncode} (want {code}), {r.stderr.strip()!r}")
    rec = os.path.join(a.out, "fov_alone")
    r = run([view, "--scene", "benchmark", "--width", "96", "--height", "54", "--shadow-res", "256", "--fov", "30",
             "--near", "0.5", "--far", "50", "--record", rec, "--frames", "2"], 300)
    cams = open(os.path.join(rec, "cameras.txt")).read().splitlines() if os.path.exists(os.path.join(rec, "cameras.txt")) else []
    check(r.returncode == 0 and len(cams) == 2 and all("--fov 30 " in c and "--near 0.5 --far 50 " in c for c in cams),
          f"--fov 30 --near 0.5 --far 50 without --eye/--target: the default camera with that fov and range "
          f"(exit {r.returncode}, {r.stderr.strip()[-160:]!r}, {cams[:1]})")
    if r.returncode == 0 and cams:
        pic = vt.pngio.read_png(os.path.join(rec, "frame_000.png"))
        ref = vt.render_like(a.render, cams[0], os.path.join(a.out, "fov_alone_render.png"))
        check(ref.pixels == pic.pixels, "and its frame equals ./lab render of the camera it lists")
    # --record DIR: frames of an orbit; each listed camera reproduces its frame.
    rec = os.path.join(a.out, "orbit")
    r = run([view, "--scene", "benchmark", "--width", "96", "--height", "54", "--shadow-res", "256", "--record", rec,
             "--frames", "4"], 300)
    files = sorted(f for f in os.listdir(rec) if f.endswith(".png")) if os.path.isdir(rec) else []
    check(r.returncode == 0 and len(files) == 4, f"--record DIR --frames 4 wrote {len(files)} PNGs (exit {r.returncode})")
    cams = open(os.path.join(rec, "cameras.txt")).read().splitlines() if os.path.exists(os.path.join(rec, "cameras.txt")) else []
    check(len(cams) == 4, f"--record lists the camera of every frame in cameras.txt ({len(cams)} lines)")
    if len(files) == 4 and len(cams) == 4:
        pics = [vt.pngio.read_png(os.path.join(rec, f)) for f in files]
        check(all(p.width == 96 and p.height == 54 for p in pics) and pics[0].pixels != pics[1].pixels,
              "the frames are 96x54 and the orbit moves")
        ref = vt.render_like(a.render, cams[2], os.path.join(a.out, "orbit_2_render.png"))
        check(ref.pixels == pics[2].pixels, "frame 2 equals ./lab render with the camera cameras.txt lists for it")
    gif = os.path.join(a.out, "orbit.gif")
    r = run([view, "--scene", "benchmark", "--width", "96", "--height", "54", "--shadow-res", "256", "--record", gif,
             "--frames", "3", "--fps", "10"], 300)
    data = open(gif, "rb").read() if os.path.exists(gif) else b""
    check(r.returncode == 0 and data.startswith(b"GIF89a") and data.count(b"\x21\xf9\x04") >= 3,
          f"--record OUT.gif wrote an animated GIF of 3 frames ({len(data)} bytes, exit {r.returncode})")
    r = run([view, "--scene", "benchmark", "--record", os.path.join(a.out, "x.avi")])
    check(r.returncode == 2 and "must end in .gif or .mp4" in r.stderr, f"--record x.avi: {r.stderr.strip()!r}")
    mp4 = os.path.join(a.out, "orbit.mp4")
    r = run([view, "--scene", "benchmark", "--width", "96", "--height", "54", "--shadow-res", "256", "--record", mp4,
             "--frames", "2"], 300)
    if any(os.access(os.path.join(d, "ffmpeg"), os.X_OK) for d in ("/usr/bin", "/usr/local/bin", "/bin")):
        # ffprobe (Debian's ffmpeg package has both) counts the frames and reads the size.
        probe = run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                     "stream=width,height,nb_read_frames", "-of", "csv=p=0", mp4], 60) \
            if r.returncode == 0 and os.path.exists(mp4) else None
        got = probe.stdout.strip() if probe and probe.returncode == 0 else f"exit {r.returncode}: {r.stderr.strip()!r}"
        check(got == "96,54,2", f"--record OUT.mp4 through ffmpeg: 2 frames of 96x54 (ffprobe: {got})")
    else:
        check(r.returncode == 1 and "ffmpeg" in r.stderr and one_line(r.stderr),
              f"--record OUT.mp4 without ffmpeg says so: {r.stderr.strip()!r}")


def png_of(v: vt.View, j: dict):
    status, body, headers = v.get(j["png_url"])
    if status != 200 or headers.get("Content-Type") != "image/png":
        raise RuntimeError(f"{j['png_url']}: {status}")
    return vt.decode_png(body)


def frame(v: vt.View, query: str):
    status, body, headers = v.get("/frame?" + query)
    return status, json.loads(body.decode()), headers


def http(a) -> None:
    view = os.path.join(a.bin, "rasterlab_view")
    v = vt.View(view, ["--scene", "benchmark", "--width", "160", "--height", "90", "--shadow-res", "256",
                       "--out", os.path.join(a.out, "shots")], os.path.join(a.out, "view.log"))
    try:
        status, body, headers = v.get("/")
        check(status == 200 and b"rasterlab view" in body and "text/html" in headers.get("Content-Type", ""), "GET / is the page")
        status, info = vt.get_json(v.url + "/info")
        check(status == 200 and info["ready"]["triangles"] == 73728 and len(info["camera"]["eye"]) == 3,
              "GET /info: the scene and the starting camera")
        # The menus' choices (view/choices.hpp): --shadows as rasterlab_render's --help lists, each drawn.
        modes = render_shadow_modes(a.render)
        check(sorted(info.get("choices", {}).get("shadows", [])) == sorted(modes) and "pcf1" in modes,
              f"GET /info: the --shadows choices are rasterlab_render's {modes}: {info.get('choices')}")
        for m in modes:
            status, j, _ = frame(v, f"{SMALL}&{CAM}&shadows={m}")
            check(status == 200, f"GET /frame?shadows={m}: {status} {j.get('error', '')!r}")
        status, j, _ = frame(v, f"{SMALL}&{CAM}&seq=7")
        ok = status == 200 and j["seq"] == "7"
        check(ok, f"GET /frame draws a frame ({status})")
        if ok:
            pic = png_of(v, j)
            ref = vt.render_like(a.render, j["command"], os.path.join(a.out, "frame_render.png"))
            check(pic.pixels == ref.pixels, "the frame equals ./lab render of the command it reports")
            check("shadow pass for light 0" in j["plan"] and "shadow passes" in j["stats"], "the frame's plan and counters")
        # Malformed requests: a 4xx and a one-line reason.
        for query, code, expect in [
            (f"{SMALL}&{CAM}&aa=msaa64", 400, "--aa: 'msaa64' is not an antialiasing method"),
            (f"{SMALL}&{CAM}&bogus=1", 400, "unknown parameter 'bogus'"),
            (f"{SMALL}&{CAM}&aa=none&aa=msaa4", 400, "parameter 'aa' given twice"),
            (f"{SMALL}&eye=1,2,3", 400, "--eye: needs --target too"),
            (f"width=0&height=90&{CAM}", 400, "--width: 0 is outside 1..16384"),
            (f"{SMALL}&eye=0,3,8&target=0,0.5,0&fov=180", 400, "--fov: '180' is not a vertical field of view"),
            (f"{SMALL}&{CAM}&env=/nonexistent/sky.exr", 400, "/nonexistent/sky.exr"),
            (f"{SMALL}&{CAM}&debug=xray", 400, "--debug: 'xray' is not a debug view"),
            (f"{SMALL}&{CAM}&debug=coverage&pixel=999,1", 400, "--pixel: (999, 1) is outside the 160x90 frame"),
            (f"{SMALL}&{CAM}&shading=%01", 400, "control character"),
        ]:
            status, j, _ = frame(v, query)
            check(status == code and expect in j.get("error", "") and one_line(j.get("error", "")),
                  f"GET /frame?{query}: {status} {j.get('error')!r}")
        for method, path, code, expect in [
            ("GET", "/nope", 404, "404 not found: GET /nope"),
            ("POST", "/", 404, "404 not found: POST /"),
            ("GET", "/outputs/../../etc/passwd", 404, "404 not found"),
            ("GET", "/outputs/view.log", 404, "is not a file this view wrote"),
            ("GET", "/frame/", 404, "404 not found"),
            ("GET", "/frames/99999.png", 404, "frame 99999 is gone"),
            ("GET", "/frames/x.png", 404, "404 not found"),
        ]:
            status, body, _ = vt.http(method, v.url + path)
            text = body.decode(errors="replace")
            check(status == code and expect in text and one_line(text), f"{method} {path}: {status} {text.strip()!r}")
        # A request for another host name (DNS rebinding): 403.
        host, port = v.url[len("http://"):].split(":")
        with socket.create_connection((host, int(port)), timeout=10) as s:
            s.sendall(f"GET /info HTTP/1.1\r\nHost: evil.example:{port}\r\nConnection: close\r\n\r\n".encode())
            reply = recv_all(s)
        check(reply.startswith("HTTP/1.1 403") and "is not this view's loopback address" in reply,
              f"a request for another Host: {reply.splitlines()[0] if reply else 'no answer'}")
        # Malformed HTTP on a raw socket.
        host, port = v.url[len("http://"):].split(":")
        with socket.create_connection((host, int(port)), timeout=10) as s:
            s.sendall(b"GARBAGE\r\n\r\n")
            reply = recv_all(s)
        check(reply.startswith("HTTP/1.1 400"), f"a malformed request line: {reply.splitlines()[0] if reply else 'no answer'}")
        # A screenshot: written, listed, served; nothing else under /outputs.
        status, body, _ = vt.http("POST", v.url + f"/screenshot?{SMALL}&{CAM}&debug=normals")
        shot = json.loads(body)
        check(status == 200 and os.path.exists(shot.get("file", "")) and "--debug" not in shot.get("file_command", "x"),
              "POST /screenshot writes the picture (never a debug view)")
        if status == 200:
            ref = vt.render_like(a.render, shot["file_command"], os.path.join(a.out, "shot_render.png"))
            check(vt.pngio.read_png(shot["file"]).pixels == ref.pixels, "the screenshot is ./lab render's picture")
            status, body, _ = v.get(shot["url"])
            check(status == 200 and body == open(shot["file"], "rb").read(), "GET /outputs/NAME serves it")

        # Dropped frames: while one slow frame draws (16 samples per pixel at 960x540: seconds), of
        # three quick ones asked for meanwhile only the newest is drawn; the others are answered 409.
        slow = "width=960&height=540&aa=ssaa16&shadows=none&" + CAM
        quick = f"{SMALL}&{CAM}"
        results = {}

        def ask(name, delay, query):
            time.sleep(delay)
            results[name] = frame(v, query + f"&seq={name}")[0]
        threads = [threading.Thread(target=ask, args=(n, d, q))
                   for n, d, q in (("a", 0, slow), ("b", 0.3, quick), ("c", 0.5, quick), ("d", 0.7, quick))]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        check(results == {"a": 200, "b": 409, "c": 409, "d": 200},
              f"frames are dropped, never queued: the waiting ones are superseded (statuses {results})")

        # Debug views.
        def view_of(name, extra=""):
            status, j, _ = frame(v, f"{SMALL}&{CAM}&debug={name}{extra}")
            pic = png_of(v, j) if status == 200 else None
            return status, j, pic

        def px(pic, x, y):  # (x, y) from the bottom-left, as the renderer's
            i = ((pic.height - 1 - y) * pic.width + x) * pic.channels
            return tuple(pic.pixels[i:i + 3])
        for name in ("depth", "window-depth", "normals", "uv", "mip", "overdraw", "triangles", "coverage", "shadow-map"):
            status, j, pic = view_of(name)
            check(status == 200 and pic and (pic.width, pic.height) == (160, 90) and j["view"]["legend"],
                  f"debug view {name}: {status}, {j.get('view', {}).get('legend', j.get('error'))!r}")
        status, j, pic = view_of("window-depth")
        nearest = min(pic.pixels[i] for i in range(0, len(pic.pixels), pic.channels))
        check(px(pic, 0, 89) == (255, 255, 255) and px(pic, 80, 20)[0] < 255 and nearest == 0 and j["view"]["range"][0] > 0.9,
              f"window depth: the sky is the far plane (1, white), the ground nearer, the nearest black, "
              f"all of it above {j['view']['range'][0]:.3f}")
        status, j, pic = view_of("normals")
        g = px(pic, 80, 3)
        check(abs(g[0] - 128) <= 2 and g[1] >= 253 and abs(g[2] - 128) <= 2, f"normals: the ground faces +y {g}")
        status, j, pic = view_of("coverage", "&pixel=80,45")
        offs = [tuple(s["offset"]) for s in j["view"]["samples"]]
        check(offs == [(-0.125, 0.375), (0.375, 0.125), (-0.375, -0.125), (0.125, -0.375)],
              f"coverage: the 4 samples at Lab 4's MSAA pattern {offs}")
        check(j["view"]["pixel"] == [80, 45] and all(s["visible"] for s in j["view"]["samples"]),
              "coverage: the picked pixel, every sample covered (inside the sphere)")
        status, j, pic = view_of("overdraw")
        check(j["view"]["fragments"] > j["view"]["covered_pixels"] > 0, "overdraw: more fragments than covered pixels")
        overdraw_ref = (j["view"]["fragments"], j["view"]["covered_pixels"], j["view"]["most"], pic.pixels)
        status, j, pic = view_of("shadow-map")
        faces = j["view"].get("faces", [])
        check(len(faces) == 6 and sum(f["pass"] for f in faces) == 5,
              "shadow map: the point light's 6 cube faces, 5 drawn (one sees no visible receiver)")
        # What its text says is what it draws: the first light with a map (the benchmark's point
        # light 0); a point light's 6 cube faces, a face with no pass dark red; each map's depth
        # stretched from black (its nearest texel) to grey 0.9 (its farthest); white: nothing drawn.
        title = j["view"]["title"]
        rgb = {tuple(pic.pixels[i:i + 3]) for i in range(0, len(pic.pixels), pic.channels)}
        greys = sorted(c[0] for c in rgb if c[0] == c[1] == c[2] and c[0] < 255)
        check(j["view"]["light"] == 0 and "the first light with a map" in title and "6 cube faces" in title
              and "directional or spot" in title and "dark red: a face with no pass" in title
              and (89, 13, 13) in rgb and "grey 0.9" in title and (255, 255, 255) in rgb
              and greys and greys[0] == 0 and 220 <= greys[-1] <= 230,
              f"shadow map: the title says what the view draws ({title!r}; greys {greys[:1]}..{greys[-1:]})")
        status, j, pic = view_of("shadow-map", "&light=5")
        check(status == 200 and "light 5 has no shadow map (the lights with one: 0)" in j["view"]["note"],
              f"shadow map --light 5: says that light has none: {j.get('view', {}).get('note')!r}")
        status, j, pic = view_of("mip")
        c = pic.channels
        check(len(set(bytes(pic.pixels[i:i + 3]) for i in range(0, len(pic.pixels), c * 97))) > 3, "mip: several levels show")

        # Unfinished labs (their starter code): a message naming the function, the lower labs' picture.
        for lab, expect in (("03", "nothing can be drawn"), ("04", "flat colour, one sample per pixel"),
                            ("05", "no depth test"), ("06", "flat colour")):
            vs = vt.View(view, ["--scene", "benchmark", "--width", "160", "--height", "90", "--shadow-res", "256",
                                "--worker", os.path.join(a.bin, f"rasterlab_view_worker_lab{lab}_starter")],
                         os.path.join(a.out, f"view_lab{lab}.log"))
            try:
                status, j, _ = frame(vs, f"{SMALL}&{CAM}")
                texts = [m["text"] for m in j.get("messages", [])]
                n = int(lab)
                check(status == 200 and any(t.startswith(f"Lab {n}: `") and f"not implemented yet: {expect}" in t for t in texts),
                      f"Lab {n}'s starter code: {texts}")
                if lab == "05":  # the triangles view without Labs 4-5's z-buffer: Lab 3's renderer
                    status, j, _ = frame(vs, f"{SMALL}&{CAM}&debug=triangles")
                    check(status == 200 and "drawn by Lab 3's renderer in submission order" in j["view"]["legend"],
                          f"Lab 5 unfinished: the triangles view by Lab 3's renderer: {j.get('view', {}).get('legend')!r}")
                    status, j, _ = frame(vs, f"{SMALL}&{CAM}&debug=coverage&pixel=80,45")
                    check(status == 200 and len(j.get("view", {}).get("samples", [])) == 4 and not j["view"]["note"],
                          f"Lab 5 unfinished: the coverage view without a depth test ({status}, {j.get('view', {}).get('note')!r})")
                if lab == "04":  # the overdraw view without Lab 4's sample renderer: Lab 3's coverage
                    status, j, _ = frame(vs, f"{SMALL}&{CAM}&debug=overdraw")
                    w = j.get("view", {})
                    pic = png_of(vs, j) if status == 200 else None
                    check(status == 200 and not w.get("note") and "counted by Lab 3's coverage" in w.get("legend", "")
                          and "lab 4: " in w["legend"] and pic is not None
                          and (w.get("fragments"), w.get("covered_pixels"), w.get("most"), pic.pixels) == overdraw_ref,
                          f"Lab 4 unfinished: the overdraw view counts with Lab 3's coverage, the same counts and "
                          f"picture as Lab 4's ({status}, {w.get('note')!r}, {w.get('legend')!r})")
                if lab == "03" and status == 200:
                    pic = png_of(vs, j)
                    check(len(set(bytes(pic.pixels[i:i + 3]) for i in range(0, len(pic.pixels), pic.channels))) == 1,
                          "Lab 3 unfinished: the background only")
            finally:
                vs.stop()

        # The command line's starting options reach the page through /info: --fov, --near and --far
        # without --eye/--target (the default camera's), --light and --pixel.
        vo = vt.View(view, ["--scene", "benchmark", "--width", "160", "--height", "90", "--fov", "30", "--near", "0.5",
                            "--far", "50", "--light", "0", "--pixel", "10,20", "--debug", "coverage"],
                     os.path.join(a.out, "view_options.log"))
        try:
            status, oi = vt.get_json(vo.url + "/info")
            c, o = oi.get("camera", {}), oi.get("options", {})
            check(status == 200 and c.get("fov") == 30 and c.get("near") == 0.5 and c.get("far") == 50
                  and "--fov 30" in c.get("source", "") and o.get("light") == "0" and o.get("pixel") == "10,20",
                  f"GET /info: the starting camera has the command line's fov and range, the options its --light, --pixel "
                  f"({c}, {o})")
        finally:
            vo.stop()

        # Ctrl-C in the middle of a slow frame: the server and its worker stop.
        worker_pid = vt.get_json(v.url + "/info")[1]["ready"]["pid"]
        t = threading.Thread(target=lambda: frame(v, "width=960&height=540&aa=ssaa16&" + CAM))
        t.start()
        time.sleep(0.5)
        t0 = time.time()
        code = v.stop(signal.SIGINT)
        t.join()
        check(code == 0 and time.time() - t0 < 10, f"Ctrl-C during a frame: exit {code} in {time.time() - t0:.1f} s")
        check(not os.path.exists(f"/proc/{worker_pid}"), "and the worker is gone")
    finally:
        v.stop()


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", action="store_true")
    ap.add_argument("--bin", required=True)
    ap.add_argument("--render", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    t0 = time.time()
    (cli if a.cli else http)(a)
    print(f"{len(FAILURES)} failed, in {time.time() - t0:.1f} s")
    return 1 if FAILURES else 0


if __name__ == "__main__":
    sys.exit(main())

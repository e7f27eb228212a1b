"""Shared helpers of rasterlab_view's tests and benchmark (python3 stdlib only):
starting a view server and reading its URL, HTTP requests to it, decoding its
PNGs (grader/pngio.py), a glTF quad for fixtures, and a minimal W3C
WebDriver client for Debian's chromium-driver."""
from __future__ import annotations

import base64
import json
import os
import shlex
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "grader"))
import pngio  # noqa: E402

SKIP = 77
# No proxy for 127.0.0.1, whatever the environment says.
_OPENER = urllib.request.build_opener(urllib.request.ProxyHandler({}))


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def http(method: str, url: str, body: bytes | None = None, timeout: float = 120.0):
    """(status, body bytes, headers) of one request; HTTP errors are answers too."""
    req = urllib.request.Request(url, data=body, method=method)
    try:
        with _OPENER.open(req, timeout=timeout) as r:
            return r.status, r.read(), dict(r.headers)
    except urllib.error.HTTPError as e:
        return e.code, e.read(), dict(e.headers)


def get_json(url: str, timeout: float = 120.0):
    status, body, _ = http("GET", url, timeout=timeout)
    return status, json.loads(body.decode("utf-8"))


class View:
    """A running rasterlab_view (started by us, stopped by its pid)."""

    def __init__(self, exe: str, args: list[str], log_path: str, timeout: float = 180.0):
        self.log = open(log_path, "w")
        self.proc = subprocess.Popen([exe, *args, "--port", "0"], stdout=subprocess.PIPE, stderr=self.log, text=True)
        self.url = None
        deadline = time.time() + timeout
        while time.time() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                break
            if line.startswith("rasterlab view: http://"):
                self.url = line.split()[2].rstrip("/")
                break
        if not self.url:
            self.stop()
            raise RuntimeError(f"rasterlab_view did not start (see {log_path})")

    def get(self, path: str, timeout: float = 120.0):
        return http("GET", self.url + path, timeout=timeout)

    def stop(self, sig=signal.SIGINT) -> int:
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
            try:
                self.proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()
        return self.proc.returncode


def decode_png(data: bytes) -> pngio.Png:
    with tempfile.NamedTemporaryFile(suffix=".png") as f:
        f.write(data)
        f.flush()
        return pngio.read_png(f.name)


def render_like(render_exe: str, command: str, out_png: str) -> pngio.Png:
    """Runs the `./lab render ...` command the page reports with rasterlab_render, into out_png."""
    words = shlex.split(command)
    if words[:2] != ["./lab", "render"] or "-o" not in words:
        raise ValueError(f"not a ./lab render command: {command}")
    i = words.index("-o")
    words[i + 1] = out_png
    r = subprocess.run([render_exe, *words[2:]], capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        raise RuntimeError(f"rasterlab_render failed ({r.returncode}): {r.stderr.strip()}")
    return pngio.read_png(out_png)


def write_quad_gltf(path: str, base_colour, metallic: float = 0.0) -> None:
    """A 2x2 quad in the z = 0 plane facing +z (two triangles), one lit material."""
    import struct
    pos = struct.pack("<12f", -1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0)
    idx = struct.pack("<6H", 0, 1, 2, 0, 2, 3)
    buf = pos + idx
    doc = {
        "asset": {"version": "2.0"},
        "buffers": [{"byteLength": len(buf), "uri": "data:application/octet-stream;base64," + base64.b64encode(buf).decode()}],
        "bufferViews": [{"buffer": 0, "byteLength": 48}, {"buffer": 0, "byteOffset": 48, "byteLength": 12}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 4, "type": "VEC3", "min": [-1, -1, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5123, "count": 6, "type": "SCALAR"}],
        "materials": [{"name": "m", "pbrMetallicRoughness": {"baseColorFactor": [*base_colour, 1], "metallicFactor": metallic,
                                                             "roughnessFactor": 0.5}}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1, "material": 0}]}],
        "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0,
    }
    with open(path, "w") as f:
        json.dump(doc, f)


class WebDriver:
    """The W3C WebDriver protocol over HTTP to chromedriver (one session)."""
    FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--disable-dev-shm-usage", "--window-size=1500,1100"]
    ELEMENT = "element-6066-11e4-a52e-4f735466cecf"

    def __init__(self, driver: str, chrome: str, profile_dir: str, log_path: str):
        self.port = free_port()
        self.log = open(log_path, "w")
        self.proc = subprocess.Popen([driver, f"--port={self.port}"], stdout=self.log, stderr=self.log)
        self.base = f"http://127.0.0.1:{self.port}"
        deadline = time.time() + 30
        while True:
            try:
                status, body, _ = http("GET", self.base + "/status", timeout=5)
                if status == 200 and json.loads(body)["value"].get("ready"):
                    break
            except OSError:
                pass
            if time.time() > deadline:
                self.close()
                raise RuntimeError("chromedriver did not start")
            time.sleep(0.2)
        caps = {"capabilities": {"alwaysMatch": {"browserName": "chrome", "goog:chromeOptions": {
            "binary": chrome, "args": self.FLAGS + [f"--user-data-dir={profile_dir}"]}}}}
        self.sid = None
        self.sid = self._post("/session", caps)["sessionId"]

    def _call(self, method: str, path: str, body=None, timeout: float = 120.0):
        data = None if body is None else json.dumps(body).encode()
        status, raw, _ = http(method, self.base + path, data, timeout)
        j = json.loads(raw.decode() or "{}")
        if status != 200:
            raise RuntimeError(f"WebDriver {method} {path}: {status} {j.get('value', j)}")
        return j["value"]

    def _post(self, path, body):
        return self._call("POST", path, body)

    def s(self, path: str) -> str:
        return f"/session/{self.sid}{path}"

    def go(self, url: str):
        self._post(self.s("/url"), {"url": url})

    def js(self, script: str, *args):
        return self._post(self.s("/execute/sync"), {"script": script, "args": list(args)})

    def find(self, css: str) -> str:
        return self._post(self.s("/element"), {"using": "css selector", "value": css})[self.ELEMENT]

    def click(self, element: str):
        self._post(self.s(f"/element/{element}/click"), {})

    def drag(self, element: str, moves: list[tuple[int, int]], step_ms: int = 30):
        """A real mouse drag: press at the element's centre, move by each (dx, dy), release."""
        acts = [{"type": "pointerMove", "duration": 0, "origin": {self.ELEMENT: element}, "x": 0, "y": 0},
                {"type": "pointerDown", "button": 0}]
        for dx, dy in moves:
            acts.append({"type": "pointerMove", "duration": step_ms, "origin": "pointer", "x": dx, "y": dy})
        acts.append({"type": "pointerUp", "button": 0})
        self._post(self.s("/actions"), {"actions": [{"type": "pointer", "id": "mouse", "parameters": {"pointerType": "mouse"},
                                                      "actions": acts}]})
        self._call("DELETE", self.s("/actions"))

    def screenshot(self) -> bytes:
        return base64.b64decode(self._call("GET", self.s("/screenshot")))

    def wait(self, script: str, timeout: float = 120.0, what: str = ""):
        deadline = time.time() + timeout
        while True:
            v = self.js(script)
            if v:
                return v
            if time.time() > deadline:
                raise TimeoutError(f"the page did not get there in {timeout:.0f} s: {what or script}")
            time.sleep(0.05)

    def close(self):
        try:
            if self.sid:
                self._call("DELETE", f"/session/{self.sid}", timeout=30)
        except Exception:
            pass
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()


def find_browser():
    """(chromedriver, chromium) paths, or None when either is absent."""
    import shutil
    driver = shutil.which("chromedriver") or ("/usr/bin/chromedriver" if os.path.exists("/usr/bin/chromedriver") else None)
    chrome = None
    for c in ("/usr/lib/chromium/chromium", shutil.which("chromium") or ""):
        if c and os.path.exists(c):
            chrome = c
            break
    return (driver, chrome) if driver and chrome else None

#!/usr/bin/env python3
"""rasterlab_bench against llvmpipe on the same machine, in the same run.

    python3 tools/bench.py [--rasterlab PATH] [--rounds N] [--frames N] [--warmup N]
                           [--llvmpipe-src DIR] [--out FILE]

Installs nothing (./lab installs the Debian packages). Builds llvmpipe_bench
from ../shared/bench/llvmpipe/bench.cpp into build/llvmpipe/ (the source tree
is only read), runs `llvmpipe_bench --stats` once for the fragment counts, then
for every round runs one process of each configuration, in an order rotated
each round:
    llvmpipe variant (a), LP_NUM_THREADS=1 and =2
    rasterlab_bench --threads 1 and 2
so a slow phase of a noisy machine hits all of them alike. Every timed frame of
every process is pooled per configuration; the table gives the median
[min-max] of the pool and each process's median. Writes the markdown table to
out/bench/latest.md (or --out) and prints it.

Exit status: 0; 1 when a program fails or a fragment count is wrong; 2 for a
bad option or missing input.
"""
import argparse
import csv
import datetime
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXPECTED_FRAGMENTS = 1742576  # culled, no depth test (llvmpipe --stats)
TRIANGLES = 73728


def die(msg, code=1):
    print(f"bench: {msg}", file=sys.stderr)
    sys.exit(code)


def find_rasterlab(given):
    if given:
        if not os.access(given, os.X_OK):
            die(f"--rasterlab: {given} is not an executable", 2)
        return given
    for preset in ("release", "bench"):
        p = os.path.join(ROOT, "build", preset, "bin", "rasterlab_bench")
        if os.access(p, os.X_OK):
            return p
    die("rasterlab_bench: not built (build/release/bin/rasterlab_bench); "
        "build it first (./lab build) or pass --rasterlab PATH", 2)


def build_llvmpipe(src_dir):
    src = os.path.join(src_dir, "bench.cpp")
    if not os.path.isfile(src):
        die(f"{src}: the llvmpipe benchmark source is missing", 2)
    out_dir = os.path.join(ROOT, "build", "llvmpipe")
    exe = os.path.join(out_dir, "llvmpipe_bench")
    if os.path.isfile(exe) and os.path.getmtime(exe) >= os.path.getmtime(src):
        return exe
    os.makedirs(out_dir, exist_ok=True)
    # The command of shared/bench/llvmpipe/build.sh, with the output moved here
    # (build.sh writes next to its source, which is read-only).
    cmd = ["g++", "-O2", "-std=c++17", "-Wall", "-o", exe, src, "-lEGL", "-lGLESv2", "-lpng"]
    print("bench: " + " ".join(cmd), file=sys.stderr)
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stderr)
        die(f"{src}: does not build (needs the Debian packages g++ libegl-dev libgles-dev "
            "libegl-mesa0 libgl1-mesa-dri libpng-dev)")
    return exe


def run(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        sys.stderr.write(r.stdout + r.stderr)
        die(f"{' '.join(cmd)}: exit status {r.returncode}")
    return r.stdout


def llvmpipe_stats(exe):
    out = run([exe, "--frames", "1", "--warmup", "0", "--variants", "a", "--stats"])
    counts = {}
    for key, pat in (("culled_no_depth", r"fragments rasterized, back-face culled, no depth test:.*total (\d+)"),
                     ("depth_pass", r"fragments passing depth LESS \(draw order sphere,ground\):.*total (\d+)")):
        m = re.search(pat, out)
        if not m:
            die(f"{exe} --stats: no line matching '{pat}'")
        counts[key] = int(m.group(1))
    m = re.search(r"GL_RENDERER: ([^|\n]+)", out)
    counts["renderer"] = m.group(1).strip() if m else "?"
    return counts


def run_llvmpipe(exe, threads, frames, warmup):
    env = dict(os.environ, LP_NUM_THREADS=str(threads))
    with tempfile.TemporaryDirectory() as tmp:
        raw = os.path.join(tmp, "raw.csv")
        run([exe, "--frames", str(frames), "--warmup", str(warmup), "--variants", "a", "--raw", raw], env)
        with open(raw, newline="") as f:
            rows = [r for r in csv.reader(f) if r and r[0] == "a"]
    if len(rows) != frames:
        die(f"llvmpipe_bench --raw: {len(rows)} frames of variant a, expected {frames}")
    return {"frames": [float(r[2]) for r in rows], "cpu": [float(r[5]) for r in rows]}


def run_rasterlab(exe, threads, frames, warmup):
    out = run([exe, "--threads", str(threads), "--frames", str(frames), "--warmup", str(warmup)])
    line = next((l for l in out.splitlines() if l.startswith("json ")), None)
    if line is None:
        die(f"{exe}: no 'json' line in its output")
    d = json.loads(line[5:])
    if d["fragments"] != EXPECTED_FRAGMENTS:
        die(f"{exe}: {d['fragments']} fragments, expected {EXPECTED_FRAGMENTS}")
    return d


def fmt_stats(v):
    return f"{statistics.median(v):.2f} [{min(v):.2f}–{max(v):.2f}]"


def cpu_model():
    """'model name' of /proc/cpuinfo, with the family and model numbers (a VM may say only 'AMD EPYC')."""
    fields = {}
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if not line.strip():
                    break  # the first processor is enough
                key, _, value = line.partition(":")
                fields[key.strip()] = value.strip()
    except OSError:
        pass
    if "model name" not in fields:
        return platform.processor() or "?"
    return f"{fields['model name']} (family {fields.get('cpu family', '?')}, model {fields.get('model', '?')})"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--rasterlab", help="path of rasterlab_bench (default build/release/bin/rasterlab_bench)")
    ap.add_argument("--llvmpipe-src", default=os.path.join(ROOT, "..", "shared", "bench", "llvmpipe"))
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--frames", type=int, default=20)
    ap.add_argument("--warmup", type=int, default=3)
    ap.add_argument("--threads", default="1,2", help="thread counts, comma-separated (default 1,2)")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "bench", "latest.md"))
    a = ap.parse_args()
    if a.rounds < 1 or a.frames < 1 or a.warmup < 0:
        die("--rounds and --frames must be >= 1, --warmup >= 0", 2)
    try:
        thread_counts = [int(t) for t in a.threads.split(",")]
    except ValueError:
        die(f"--threads: '{a.threads}' is not a comma-separated list of integers", 2)

    ours = find_rasterlab(a.rasterlab)
    lp = build_llvmpipe(os.path.abspath(a.llvmpipe_src))
    stats = llvmpipe_stats(lp)
    if stats["culled_no_depth"] != EXPECTED_FRAGMENTS:
        die(f"llvmpipe --stats: {stats['culled_no_depth']} fragments culled without depth, "
            f"expected {EXPECTED_FRAGMENTS}")

    configs = [("llvmpipe", t) for t in thread_counts] + [("rasterlab", t) for t in thread_counts]
    results = {c: [] for c in configs}
    load_before = os.getloadavg()
    started = datetime.datetime.now(datetime.timezone.utc)
    for r in range(a.rounds):
        order = configs[r % len(configs):] + configs[:r % len(configs)]  # rotate: no fixed position
        for prog, t in order:
            print(f"bench: round {r + 1}/{a.rounds}: {prog} threads={t}", file=sys.stderr)
            if prog == "llvmpipe":
                results[(prog, t)].append(run_llvmpipe(lp, t, a.frames, a.warmup))
            else:
                results[(prog, t)].append(run_rasterlab(ours, t, a.frames, a.warmup))
    load_after = os.getloadavg()

    def pooled(c, key):
        return [x for run_ in results[c] for x in run_[key]]

    med = {}
    lines = []
    lines.append("# rasterlab vs llvmpipe, standard benchmark scene, 1920x1080")
    lines.append("")
    lines.append(f"Run {started:%Y-%m-%d %H:%M} UTC by `tools/bench.py`: {a.rounds} rounds x "
                 f"{len(configs)} processes, order rotated each round; {a.frames} timed frames per process "
                 f"after {a.warmup} warm-up. Figures: median [min–max] over the {a.rounds * a.frames} pooled "
                 "frames of a configuration, in ms; \"per process\" = each process's median.")
    lines.append(f"Machine: {os.cpu_count()} CPUs, {cpu_model()}; load average {load_before[0]:.2f} before, "
                 f"{load_after[0]:.2f} after (other work on the machine inflates every figure alike only "
                 "roughly: compare within this table).")
    lines.append(f"llvmpipe: {stats['renderer']}; its CPU time per frame (all threads), median: " + ", ".join(
        f"T={t} {statistics.median(pooled(('llvmpipe', t), 'cpu')):.2f} ms" for t in thread_counts) + ".")
    busy = max(load_before[0], load_after[0]) > 0.5 * (os.cpu_count() or 1)
    if busy:
        lines.append("**The machine was busy** (load average above half the CPUs): other processes took CPU "
                     "time, so the 2-thread figures say little about scaling; compare CPU times too.")
    lines.append("")
    lines.append("| program | threads | what is timed | ms/frame median [min–max] | per process | Mtri/s | fragments |")
    lines.append("|---|---|---|---|---|---|---|")
    for prog, t in configs:
        if prog == "llvmpipe":
            v = pooled((prog, t), "frames")
            per = " / ".join(f"{statistics.median(r['frames']):.2f}" for r in results[(prog, t)])
            what = "variant (a): clear colour+depth, depth test, constant colour, to glFinish"
            frags = f"{stats['culled_no_depth']:,} rasterized, {stats['depth_pass']:,} pass depth"
        else:
            v = pooled((prog, t), "frames_ms")
            per = " / ".join(f"{r['frame_ms']['median']:.2f}" for r in results[(prog, t)])
            what = "clear colour (RGBA32F), clip+setup, binning, coverage, flat colour writes; NO depth buffer or test"
            frags = f"{results[(prog, t)][0]['fragments']:,} rasterized and written"
        med[(prog, t)] = statistics.median(v)
        mtri = TRIANGLES / med[(prog, t)] / 1000.0
        lines.append(f"| {prog} | {t} | {what} | {fmt_stats(v)} | {per} | {mtri:.2f} | {frags} |")
    lines.append("")
    lines.append("rasterlab per stage (median of the per-process medians, ms; their sum is the frame) and its "
                 "process CPU time per frame (all threads):")
    lines.append("")
    stages = list(results[configs[len(thread_counts)]][0]["stages_ms"].keys())
    lines.append("| threads | " + " | ".join(stages) + " | CPU |")
    lines.append("|---|" + "---|" * (len(stages) + 1))
    for t in thread_counts:
        runs = results[("rasterlab", t)]
        cells = [f"{statistics.median([r['stages_ms'][s] for r in runs]):.2f}" for s in stages]
        cells.append(f"{statistics.median([r['cpu_ms'] for r in runs]):.2f}")
        lines.append(f"| {t} | " + " | ".join(cells) + " |")
    lines.append("")
    lines.append("Ratio rasterlab / llvmpipe (ms per frame, pooled medians; < 1 = rasterlab faster):")
    lines.append("")
    lines.append("| threads | rasterlab / llvmpipe (a) |")
    lines.append("|---|---|")
    for t in thread_counts:
        lines.append(f"| {t} | {med[('rasterlab', t)] / med[('llvmpipe', t)]:.2f} |")
    lines.append("")
    lines.append("Both frames include the clear. Not like for like: llvmpipe (a) also clears a depth buffer and "
                 "depth-tests every fragment "
                 f"({stats['depth_pass']:,} pass and are written, RGBA8); rasterlab (Lab 3) has no depth buffer yet "
                 f"and writes all {EXPECTED_FRAGMENTS:,} rasterized fragments to an RGBA32F buffer. Both cull back "
                 "faces and rasterize the same fragments. Depth comes with Lab 5.")
    text = "\n".join(lines) + "\n"
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        f.write(text)
    print(text, end="")
    print(f"bench: wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()

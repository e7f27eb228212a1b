#!/usr/bin/env python3
"""rasterlab_bench against llvmpipe on the same machine, in the same run.

    python3 tools/bench.py [--rasterlab PATH] [--variants abc] [--rounds N] [--frames N] [--warmup N]
                           [--threads 1,2] [--llvmpipe-src DIR] [--out FILE] [--no-pictures]

Installs nothing (./lab installs the Debian packages). Builds llvmpipe_bench
from ../shared/bench/llvmpipe/bench.cpp into build/llvmpipe/ (the source tree
is only read), runs `llvmpipe_bench --stats` once for the fragment counts, then
PICTURES (unless --no-pictures): llvmpipe writes its frame of every lit
variant (b, c, d, e) to out/bench/llvmpipe_<v>.png, rasterlab_bench writes its own
to out/bench/rasterlab_<v>.png and compares (--compare): max / RMSE / share of
pixels over 1, 2, 4, 8 codes, over all pixels and outside silhouette edges;
(c) is also compared with the shared reference frame_c.png. Variant (b) must be
within 2/255 outside silhouette edges (rasterlab_bench exits 4 otherwise; the
table says NOT MET).
TIMING: for every round runs one process of each configuration, in an order
rotated each round:
    llvmpipe, LP_NUM_THREADS=1 and =2, all requested variants in one process
        (it interleaves them itself)
    rasterlab_bench --variant V --threads 1 and 2, one process per variant
so a slow phase of a noisy machine hits all of them alike. Every timed frame of
every process is pooled per configuration; the tables give the median
[min-max] of the pool and each process's median, and rasterlab / llvmpipe per
variant and thread count. Writes the markdown to out/bench/latest.md (or
--out) and prints it.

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
EXPECTED_DEPTH_PASS = 1555040  # culled, pass depth LESS, sphere then ground (llvmpipe --stats)
TRIANGLES = 73728
VARIANTS = "abcde"  # what rasterlab_bench runs (llvmpipe has z a b c d e f g; same letters)
LIT = "bcde"  # variants whose pictures are compared
WHAT = {
    "a": "depth test + constant colour",
    "b": "depth test + per-fragment Blinn-Phong, untextured",
    "c": "(b) x trilinear 1024² checker (CPU mip chain)",
    "d": "(c) + 2048² shadow map pass + single-tap compare (bias 0.005)",
    "e": "(c) with 4x MSAA (+ resolve)",
}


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


def run_llvmpipe(exe, threads, frames, warmup, variants):
    """One process, every variant (interleaved by llvmpipe_bench): {variant: {"frames": [...], "cpu": [...]}}."""
    env = dict(os.environ, LP_NUM_THREADS=str(threads))
    with tempfile.TemporaryDirectory() as tmp:
        raw = os.path.join(tmp, "raw.csv")
        run([exe, "--frames", str(frames), "--warmup", str(warmup), "--variants", variants, "--raw", raw], env)
        with open(raw, newline="") as f:
            rows = [r for r in csv.reader(f) if r and r[0] in variants]
    out = {}
    for v in variants:
        vr = [r for r in rows if r[0] == v]
        if len(vr) != frames:
            die(f"llvmpipe_bench --raw: {len(vr)} frames of variant {v}, expected {frames}")
        out[v] = {"frames": [float(r[2]) for r in vr], "cpu": [float(r[5]) for r in vr]}
    return out


def json_line(exe, out):
    line = next((l for l in out.splitlines() if l.startswith("json ")), None)
    if line is None:
        die(f"{exe}: no 'json' line in its output")
    return json.loads(line[5:])


def check_counts(exe, d, variant):
    if d.get("variant") != variant:
        die(f"{exe}: ran variant {d.get('variant')!r}, not ({variant}) (an old build?)")
    if variant == "e":
        return  # no llvmpipe count for MSAA (rasterlab_bench checks that it is the same in every frame)
    if d["fragments"] != EXPECTED_DEPTH_PASS or d["rasterized"] != EXPECTED_FRAGMENTS or (
            variant != "a" and d.get("shaded") != EXPECTED_DEPTH_PASS):
        die(f"{exe} variant {variant}: {d['rasterized']} fragments rasterized, {d['fragments']} passing the depth "
            f"test, {d.get('shaded')} shaded; expected {EXPECTED_FRAGMENTS}, {EXPECTED_DEPTH_PASS}, "
            f"{EXPECTED_DEPTH_PASS}")


def run_rasterlab(exe, variant, threads, frames, warmup):
    out = run([exe, "--variant", variant, "--threads", str(threads), "--frames", str(frames),
               "--warmup", str(warmup)])
    d = json_line(exe, out)
    check_counts(exe, d, variant)
    return d


def pictures(lp, ours, variants, out_dir, shared_frame_c):
    """llvmpipe's and rasterlab's frames of the lit variants, and rasterlab_bench --compare's figures."""
    lit = "".join(v for v in variants if v in LIT)
    if not lit:
        return {}
    os.makedirs(out_dir, exist_ok=True)
    run([lp, "--frames", "1", "--warmup", "0", "--variants", lit, "--png", os.path.join(out_dir, "llvmpipe_%c.png")])
    res = {}
    for v in lit:
        refs = [("llvmpipe_" + v + ".png (this run)", os.path.join(out_dir, f"llvmpipe_{v}.png"))]
        if v == "c" and os.path.isfile(shared_frame_c):
            refs.append(("shared frame_c.png", shared_frame_c))
        for label, ref in refs:
            cmd = [ours, "--variant", v, "--frames", "1", "--warmup", "0", "--threads", "2",
                   "--png", os.path.join(out_dir, f"rasterlab_{v}.png"), "--compare", ref]
            r = subprocess.run(cmd, capture_output=True, text=True)
            if r.returncode not in (0, 4):
                sys.stderr.write(r.stdout + r.stderr)
                die(f"{' '.join(cmd)}: exit status {r.returncode}")
            d = json_line(ours, r.stdout)
            check_counts(ours, d, v)
            res[(v, label)] = d["compare"]
    return res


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
    ap.add_argument("--variants", default="abc", help=f"rasterlab variants to run, from '{VARIANTS}' (default abc)")
    ap.add_argument("--no-pictures", action="store_true", help="skip the picture comparison")
    ap.add_argument("--out", default=os.path.join(ROOT, "out", "bench", "latest.md"))
    a = ap.parse_args()
    if not a.variants or any(v not in VARIANTS for v in a.variants) or len(set(a.variants)) != len(a.variants):
        die(f"--variants: '{a.variants}' must be distinct letters from '{VARIANTS}'", 2)
    variants = "".join(v for v in VARIANTS if v in a.variants)
    if a.rounds < 1 or a.frames < 1 or a.warmup < 0:
        die("--rounds and --frames must be >= 1, --warmup >= 0", 2)
    try:
        thread_counts = [int(t) for t in a.threads.split(",")]
    except ValueError:
        die(f"--threads: '{a.threads}' is not a comma-separated list of integers", 2)

    ours = find_rasterlab(a.rasterlab)
    lp = build_llvmpipe(os.path.abspath(a.llvmpipe_src))
    stats = llvmpipe_stats(lp)
    if stats["culled_no_depth"] != EXPECTED_FRAGMENTS or stats["depth_pass"] != EXPECTED_DEPTH_PASS:
        die(f"llvmpipe --stats: {stats['culled_no_depth']} fragments culled without depth and "
            f"{stats['depth_pass']} passing depth, expected {EXPECTED_FRAGMENTS} and {EXPECTED_DEPTH_PASS}")

    shared_c = os.path.join(os.path.abspath(a.llvmpipe_src), "frame_c.png")
    cmp = {} if a.no_pictures else pictures(lp, ours, variants, os.path.join(ROOT, "out", "bench"), shared_c)

    configs = [("llvmpipe", None, t) for t in thread_counts] + [
        ("rasterlab", v, t) for v in variants for t in thread_counts]
    results = {c: [] for c in configs}
    load_before = os.getloadavg()
    started = datetime.datetime.now(datetime.timezone.utc)
    for r in range(a.rounds):
        order = configs[r % len(configs):] + configs[:r % len(configs)]  # rotate: no fixed position
        for prog, v, t in order:
            print(f"bench: round {r + 1}/{a.rounds}: {prog} {v or variants} threads={t}", file=sys.stderr)
            if prog == "llvmpipe":
                results[(prog, v, t)].append(run_llvmpipe(lp, t, a.frames, a.warmup, variants))
            else:
                results[(prog, v, t)].append(run_rasterlab(ours, v, t, a.frames, a.warmup))
    load_after = os.getloadavg()

    def lp_runs(v, t):
        return [run_[v] for run_ in results[("llvmpipe", None, t)]]

    def lp_pool(v, t, key):
        return [x for run_ in lp_runs(v, t) for x in run_[key]]

    def rl_pool(v, t):
        return [x for run_ in results[("rasterlab", v, t)] for x in run_["frames_ms"]]

    lines = []
    lines.append("# rasterlab vs llvmpipe, standard benchmark scene, 1920x1080")
    lines.append("")
    lines.append(f"Run {started:%Y-%m-%d %H:%M} UTC by `tools/bench.py`: {a.rounds} rounds x "
                 f"{len(configs)} processes (llvmpipe: one process per thread count running variants "
                 f"{', '.join(variants)} interleaved; rasterlab: one process per variant and thread count), order "
                 f"rotated each round; {a.frames} timed frames per process and variant after {a.warmup} warm-up. "
                 f"Figures: median [min–max] over the {a.rounds * a.frames} pooled frames of a configuration, in ms; "
                 "\"per process\" = each process's median.")
    lines.append(f"Machine: {os.cpu_count()} CPUs, {cpu_model()}; load average {load_before[0]:.2f} before, "
                 f"{load_after[0]:.2f} after (other work on the machine inflates every figure alike only "
                 "roughly: compare within this table).")
    lines.append(f"llvmpipe: {stats['renderer']}.")
    busy = max(load_before[0], load_after[0]) > 0.5 * (os.cpu_count() or 1)
    if busy:
        lines.append("**The machine was busy** (load average above half the CPUs): other processes took CPU "
                     "time, so the 2-thread figures say little about scaling; compare CPU times too.")
    lines.append("")
    lines.append("| variant | program | threads | ms/frame median [min–max] | per process | CPU ms/frame | Mtri/s | fragments |")
    lines.append("|---|---|---|---|---|---|---|---|")
    med, cpu = {}, {}
    for v in variants:
        for prog in ("llvmpipe", "rasterlab"):
            for t in thread_counts:
                if prog == "llvmpipe":
                    vals = lp_pool(v, t, "frames")
                    per = " / ".join(f"{statistics.median(r['frames']):.2f}" for r in lp_runs(v, t))
                    c = statistics.median(lp_pool(v, t, "cpu"))
                    frags = (f"{stats['culled_no_depth']:,} rasterized, {stats['depth_pass']:,} pass depth"
                             if v != "e" else "(4x MSAA)")
                else:
                    runs = results[(prog, v, t)]
                    vals = rl_pool(v, t)
                    per = " / ".join(f"{r['frame_ms']['median']:.2f}" for r in runs)
                    c = statistics.median([r["cpu_ms"] for r in runs])
                    r0 = runs[0]
                    frags = (f"{r0['rasterized']:,} rasterized, {r0['fragments']:,} pass depth"
                             + (f", {r0['shaded']:,} shaded" if v != "a" else "")
                             if v != "e" else f"{r0['fragments']:,} (triangle, pixel) pairs shaded")
                med[(prog, v, t)] = statistics.median(vals)
                cpu[(prog, v, t)] = c
                mtri = TRIANGLES / med[(prog, v, t)] / 1000.0
                lines.append(f"| ({v}) {WHAT[v]} | {prog} | {t} | {fmt_stats(vals)} | {per} | {c:.2f} | "
                             f"{mtri:.2f} | {frags} |")
    lines.append("")
    lines.append("Ratio rasterlab / llvmpipe, same run (pooled medians; < 1 = rasterlab faster):")
    lines.append("")
    lines.append("| variant | threads | wall time | process CPU time per frame (all threads) |")
    lines.append("|---|---|---|---|")
    for v in variants:
        for t in thread_counts:
            o, l = ("rasterlab", v, t), ("llvmpipe", v, t)
            lines.append(f"| ({v}) | {t} | {med[o]:.2f} / {med[l]:.2f} = **{med[o] / med[l]:.2f}** | "
                         f"{cpu[o]:.2f} / {cpu[l]:.2f} = {cpu[o] / cpu[l]:.2f} |")
    lines.append("")
    lines.append("rasterlab per stage (median of the per-process medians, ms; their sum is the frame):")
    lines.append("")
    for v in variants:
        stages = list(results[("rasterlab", v, thread_counts[0])][0]["stages_ms"].keys())
        lines.append(f"| ({v}) threads | " + " | ".join(stages) + " |")
        lines.append("|---|" + "---|" * len(stages))
        for t in thread_counts:
            runs = results[("rasterlab", v, t)]
            cells = [f"{statistics.median([r['stages_ms'][s] for r in runs]):.2f}" for s in stages]
            lines.append(f"| {t} | " + " | ".join(cells) + " |")
        lines.append("")
    if cmp:
        lines.append("Pictures (8-bit codes, RGB, per pixel: the largest channel difference; \"edges\" = silhouette "
                     "edges: pixels whose 3x3 neighbourhood holds more than one of background/sphere/ground; "
                     "out/bench/rasterlab_<v>.png against the reference):")
        lines.append("")
        lines.append("| variant | reference | pixels | max | RMSE | > 1 | > 2 | > 4 | > 8 | outside edges: max | RMSE | > 1 | > 2 | > 4 | > 8 |")
        lines.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
        for (v, label), d in cmp.items():
            n, inner = d["pixels"], d["pixels"] - d["edge"]

            def pc(k, of):
                return f"{100.0 * d[k] / of:.3f} %"
            lines.append(f"| ({v}) | {label} | {n:,} ({d['edge']:,} edge) | {d['max']} | {d['rmse']:.3f} | "
                         f"{pc('over1', n)} | {pc('over2', n)} | {pc('over4', n)} | {pc('over8', n)} | "
                         f"{d['max_inner']} | {d['rmse_inner']:.3f} | {pc('over1_inner', inner)} | "
                         f"{pc('over2_inner', inner)} | {pc('over4_inner', inner)} | {pc('over8_inner', inner)} |")
        if ("b", "llvmpipe_b.png (this run)") in cmp:
            ok = cmp[("b", "llvmpipe_b.png (this run)")]["max_inner"] <= 2
            lines.append("")
            lines.append(f"Variant (b) target, within 2/255 outside silhouette edges: **{'MET' if ok else 'NOT MET'}**.")
        lines.append("")
    lines.append("Work: both clear colour and a 32-bit float depth buffer, cull back faces, rasterize the same "
                 f"{EXPECTED_FRAGMENTS:,} fragments, depth-test them (LESS, cleared to 1) and shade the "
                 f"{EXPECTED_DEPTH_PASS:,} that pass (a-c). llvmpipe's colour buffer is RGBA8 (4 bytes a pixel), "
                 "rasterlab's RGBA32F (16).")
    text = "\n".join(lines) + "\n"
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    with open(a.out, "w") as f:
        f.write(text)
    print(text, end="")
    print(f"bench: wrote {a.out}", file=sys.stderr)


if __name__ == "__main__":
    main()

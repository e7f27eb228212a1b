"""The instructor's review of a --batch (grader/README.md, "Review"): a similarity report
over the submissions with the skeleton subtracted (similarity.py: MOSS's winnowing over
libclang's tokens) and a list of constructs no lab needs (constructs.py). Advice for a
person: nothing here reads or changes a score.

    write_reports(out_dir, submissions, labs, repo, log) -> summary dict

writes <out_dir>/review.html and <out_dir>/review.json.
"""
from __future__ import annotations

import html
import json
import os
import sys
import time

from files import atomic_write  # grader/files.py (grader/ is on sys.path: __main__.py, the tests)

from . import constructs as C
from . import similarity as SIM
from . import tokens as T

HTML_NAME, JSON_NAME = "review.html", "review.json"
SHOW_BLOCKS = 12  # matching regions shown per pair


def _text(data) -> str:
    return data.decode("utf-8", errors="replace") if isinstance(data, bytes) else data


def _pair_dict(p: SIM.Pair, lab_dir: str) -> dict:
    return {"a": p.a, "b": p.b, "score": round(p.score, 4), "fraction_a": round(p.frac_a, 4),
            "fraction_b": round(p.frac_b, 4), "shared_fingerprints": p.shared,
            "blocks": [{"a": f"{lab_dir}/{b['a_file']}:{b['a_lines'][0]}-{b['a_lines'][1]}",
                        "b": f"{lab_dir}/{b['b_file']}:{b['b_lines'][0]}-{b['b_lines'][1]}",
                        "fingerprints": b["fingerprints"]} for b in p.blocks]}


def review(submissions: dict, labs: list, repo: str, threshold: float = SIM.THRESHOLD,
           k: int = SIM.K, w: int = SIM.WINDOW, min_shared: int = SIM.MIN_SHARED) -> dict:
    """submissions: {student: {(lab dir, file name): bytes}} (build.read_submission's);
    labs: build.Lab list (the labs to review). The report as a dict (review.json)."""
    t0 = time.monotonic()
    clang = T.load_clang()
    rep: dict = {
        "advice": "for the instructor; neither report changes a score",
        "interpreter": f"{sys.executable} (Python {sys.version.split()[0]})",
        "tokenizer": clang.describe() if clang else None,
        "parameters": {"k": k, "window": w, "threshold": threshold, "min_shared": min_shared},
    }
    # tokens once per file, for both reports
    toks: dict = {}
    sources: dict = {}
    for student in sorted(submissions):
        for key in sorted(submissions[student]):
            if not any(key[0] == l.dir and key[1] in l.files for l in labs):
                continue
            text = _text(submissions[student][key])
            sources[(student, key)] = text
            toks[(student, key)] = T.tokens(text, key[1])
    # similarity
    sim: dict = {"available": clang is not None, "labs": {}}
    if clang is None:
        sim["note"] = "similarity report not made: " + (T.clang_error() or "no libclang")
    else:
        for lab in labs:
            skeleton = {}
            for f in lab.files:
                p = os.path.join(repo, "labs", lab.dir, f)
                if os.path.isfile(p):
                    with open(p, encoding="utf-8", errors="replace") as fh:
                        skeleton[f] = SIM.all_kgram_hashes(T.clang_tokens(clang, fh.read(), f), k)
            docs = []
            for student in sorted(submissions):
                files = {key[1]: toks[(student, key)][0] for key in submissions[student]
                         if key[0] == lab.dir and (student, key) in toks}
                if files:
                    docs.append(SIM.make_doc(student, files, skeleton, k, w))
            flagged, others = SIM.compare_all(docs, threshold, min_shared)
            sim["labs"][str(lab.num)] = {
                "dir": lab.dir, "files": lab.files, "submissions": len(docs),
                "skeleton": [f"labs/{lab.dir}/{f}" for f in sorted(skeleton)],
                "fingerprints": {d.student: len(d.hashes) for d in docs},
                "flagged": [_pair_dict(p, lab.dir) for p in flagged],
                "others": [_pair_dict(p, lab.dir) for p in others]}
    rep["similarity"] = sim
    # constructs
    allowed = C.public_headers(repo)
    findings = []
    lexers = set()
    for (student, key), text in sorted(sources.items()):
        tk, src = toks[(student, key)]
        lexers.add(src)
        for line, rule, detail in C.scan(text, allowed, tk):
            findings.append({"student": student, "file": f"{key[0]}/{key[1]}", "line": line, "rule": rule,
                             "detail": detail, "text": C.line_text(text, line)})
    rep["constructs"] = {"lexer": "libclang tokens" if lexers <= {"libclang"} else
                         "regular expressions (clang.cindex not available; comments and strings told apart "
                         "by a small lexer)", "findings": findings}
    rep["seconds"] = round(time.monotonic() - t0, 2)
    return rep


def render_html(rep: dict) -> str:
    e = html.escape
    parts = [f"<p>{e(rep['advice'])}. Run by {e(rep['interpreter'])}; tokens: "
             f"{e(rep['tokenizer'] or 'no libclang')}.</p>"]
    sim = rep["similarity"]
    pr = rep["parameters"]
    parts.append("<h2>Similarity (skeleton subtracted)</h2>")
    if not sim["available"]:
        parts.append(f"<p class='bad'>{e(sim['note'])}</p>")
    else:
        parts.append(f"<p>MOSS's winnowing: k-grams of {pr['k']} normalised tokens (names → V, numbers → N, "
                     f"strings → S, no comments or directives), windows of {pr['window']}; every k-gram of the "
                     f"skeleton removed. fraction a = the share of a's fingerprints that b has. Listed first: "
                     f"pairs with a fraction ≥ {pr['threshold']:.0%} and ≥ {pr['min_shared']} shared "
                     f"fingerprints.</p>")
    for num, lab in sim.get("labs", {}).items():
        parts.append(f"<h3>lab {e(num)} ({e(lab['dir'])}): {lab['submissions']} submissions, "
                     f"{len(lab['flagged'])} pairs above the threshold</h3>")
        for title, pairs in (("above the threshold", lab["flagged"]), ("the most similar others", lab["others"])):
            if not pairs:
                continue
            rows = []
            for p in pairs:
                bl = "<br>".join(f"{e(b['a'])} ↔ {e(b['b'])} ({b['fingerprints']})" for b in p["blocks"][:SHOW_BLOCKS])
                if len(p["blocks"]) > SHOW_BLOCKS:
                    bl += f"<br>… {len(p['blocks']) - SHOW_BLOCKS} more"
                rows.append(f"<tr><td>{e(p['a'])}</td><td>{e(p['b'])}</td><td class='n'>{p['score']:.0%}</td>"
                            f"<td class='n'>{p['fraction_a']:.0%}</td><td class='n'>{p['fraction_b']:.0%}</td>"
                            f"<td class='n'>{p['shared_fingerprints']}</td><td class='b'>{bl}</td></tr>")
            parts.append(f"<h4>{title}</h4><table><tr><th>a</th><th>b</th><th>score</th><th>fraction a</th>"
                         f"<th>fraction b</th><th>shared</th><th>matching lines (a ↔ b, fingerprints)</th></tr>"
                         f"{''.join(rows)}</table>")
    con = rep["constructs"]
    parts.append(f"<h2>Constructs no lab needs</h2><p>{len(con['findings'])} found ({e(con['lexer'])}).</p>")
    if con["findings"]:
        rows = "".join(f"<tr><td>{e(f['student'])}</td><td>{e(f['file'])}:{f['line']}</td><td>{e(f['rule'])}</td>"
                       f"<td>{e(f['detail'])}</td><td><code>{e(f['text'])}</code></td></tr>" for f in con["findings"])
        parts.append(f"<table><tr><th>submission</th><th>file:line</th><th>what</th><th></th><th>the line</th></tr>"
                     f"{rows}</table>")
    return f"""<!doctype html><html><head><meta charset="utf-8"><title>rasterlab batch review</title>
<style>body{{font-family:sans-serif;max-width:80em;margin:2em auto}}table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:.2em .6em;vertical-align:top}}td.n{{text-align:right}}
td.b{{font-family:monospace;font-size:90%}}.bad{{color:#a00}}code{{white-space:pre-wrap}}</style></head><body>
<h1>rasterlab: batch review (advice only)</h1>{''.join(parts)}</body></html>
"""


def summary_lines(rep: dict, top: int = 5) -> list:
    out = []
    sim = rep["similarity"]
    if not sim["available"]:
        out.append(sim["note"])
    for num, lab in sim.get("labs", {}).items():
        pairs = lab["flagged"] or lab["others"]
        best = ", ".join(f"{p['a']}–{p['b']} {p['score']:.0%}" for p in pairs[:top]) or "no shared fingerprints"
        out.append(f"lab {num}: {len(lab['flagged'])} pairs above {rep['parameters']['threshold']:.0%} "
                   f"(most similar: {best})")
    out.append(f"{len(rep['constructs']['findings'])} constructs no lab needs")
    return out


def write_reports(out_dir: str, submissions: dict, labs: list, repo: str, log=None, **kw) -> dict:
    rep = review(submissions, labs, repo, **kw)
    atomic_write(os.path.join(out_dir, JSON_NAME), json.dumps(rep, indent=1, ensure_ascii=False) + "\n")
    atomic_write(os.path.join(out_dir, HTML_NAME), render_html(rep))
    if log:
        for line in summary_lines(rep):
            log("review: " + line)
        log(f"review: {os.path.join(out_dir, HTML_NAME)} ({rep['seconds']:g} s)")
    return rep


def student_name(entry: str) -> str:
    """The student a batch entry is (grade.py's rule: an archive's name without its suffix)."""
    import re
    return re.sub(r"\.(zip|tar\.gz|tgz|tar)$", "", entry)

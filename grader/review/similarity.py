"""Similarity of submissions, per lab, with the skeleton subtracted (MOSS's method).

Each lab body file is lexed by libclang; comments and preprocessor lines are dropped,
every identifier becomes V, every number N and every string or character literal S
(renaming variables or changing constants does not hide a copy), keywords and
punctuation stay. The token stream is fingerprinted by winnowing (winnow.py). Every
k-gram hash of the skeleton (labs/NN_topic/<file>, the starter code every student
received) is removed from a submission's fingerprints, so code that all students were
given matches nothing. A pair's fraction for one side is the share of that side's
distinct fingerprints that the other side has too; a pair is ranked by the larger of
the two.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from . import winnow as W

K = 12          # tokens per k-gram: shorter matches are never reported
WINDOW = 8      # every match of K + WINDOW - 1 = 19 tokens or more is found
THRESHOLD = 0.5  # pairs whose larger fraction reaches this are listed first
MIN_SHARED = 8   # ... if they share at least this many fingerprints (tiny files match by chance)
COMMON = 0.5       # a fingerprint more than this share of the submissions have is ignored ...
COMMON_MIN_DOCS = 10  # ... in a batch of at least this many


def normalise(toks: list) -> list:
    """[(normalised text, line)]: no comments, no preprocessor lines, V/N/S for names and literals."""
    out = []
    directive_line = None
    prev_line = 0
    for t in toks:
        if t.kind == "comment":
            continue
        if t.text == "#" and t.line != prev_line:
            directive_line = t.line  # a directive runs to the end of its line
        prev_line = t.line
        if directive_line is not None and t.line == directive_line:
            continue
        directive_line = None
        if t.kind == "ident":
            out.append(("V", t.line))
        elif t.kind == "literal":
            c = t.text.lstrip("uUL8R")
            out.append(("S" if c[:1] in ("\"", "'") else "N", t.line))
        else:
            out.append((t.text, t.line))
    return out


@dataclass
class Doc:
    """One submission's files of one lab, fingerprinted."""
    student: str
    # [(hash, file, first line, last line)] after the skeleton's hashes were removed
    fps: list = field(default_factory=list)
    removed: int = 0  # fingerprints dropped because the skeleton has them

    @property
    def hashes(self) -> set:
        return {h for h, *_ in self.fps}


def file_fingerprints(toks: list, k: int = K, w: int = WINDOW) -> list:
    """[(hash, first line, last line)] of one file's tokens."""
    norm = normalise(toks)
    codes = [W.token_code(s) for s, _ in norm]
    return [(h, norm[p][1], norm[p + k - 1][1]) for h, p in W.fingerprints(codes, k, w)]


def all_kgram_hashes(toks: list, k: int = K) -> set:
    """Every k-gram hash of one file's tokens (the skeleton's: all are removed, not only
    its winnowed ones)."""
    return set(W.kgram_hashes([W.token_code(s) for s, _ in normalise(toks)], k))


def make_doc(student: str, files: dict, skeleton: dict, k: int = K, w: int = WINDOW) -> Doc:
    """files: {file name: tokens} of one lab; skeleton: {file name: set of k-gram hashes}."""
    d = Doc(student)
    for name in sorted(files):
        skel = skeleton.get(name, set())
        for h, lo, hi in file_fingerprints(files[name], k, w):
            if h in skel:
                d.removed += 1
            else:
                d.fps.append((h, name, lo, hi))
    return d


@dataclass
class Pair:
    a: str
    b: str
    shared: int          # distinct fingerprints in both
    frac_a: float        # share of a's distinct fingerprints that b has
    frac_b: float
    blocks: list = field(default_factory=list)  # [{a_file, a_lines, b_file, b_lines, fingerprints}]

    @property
    def score(self) -> float:
        return max(self.frac_a, self.frac_b)


def fraction(shared: int, total: int) -> float:
    return shared / total if total else 0.0


def blocks(da: Doc, db: Doc, shared: set, gap: int = 3) -> list:
    """Matching regions: runs of shared fingerprints that are consecutive (within `gap`
    fingerprints) in a and also in b, as line ranges in both files; the largest first."""
    where_b: dict = {}
    for i, (h, name, lo, hi) in enumerate(db.fps):
        if h in shared:
            where_b.setdefault(h, []).append(i)
    runs: list = []
    cur = None
    for i, (h, name, lo, hi) in enumerate(da.fps):
        if h not in shared:
            continue
        cands = where_b[h]
        j = None
        if cur is not None and name == cur["a_file"] and i - cur["ai"] <= gap:
            nxt = [x for x in cands if db.fps[x][1] == cur["b_file"] and 0 < x - cur["bj"] <= gap]
            j = nxt[0] if nxt else None
        if j is None:
            cur = {"a_file": name, "b_file": db.fps[cands[0]][1], "a_lines": [lo, hi],
                   "b_lines": list(db.fps[cands[0]][2:4]), "fingerprints": 0, "ai": i, "bj": cands[0]}
            runs.append(cur)
            j = cands[0]
        _, bname, blo, bhi = db.fps[j]
        cur["a_lines"] = [min(cur["a_lines"][0], lo), max(cur["a_lines"][1], hi)]
        cur["b_lines"] = [min(cur["b_lines"][0], blo), max(cur["b_lines"][1], bhi)]
        cur["fingerprints"] += 1
        cur["ai"], cur["bj"] = i, j
    for r in runs:
        del r["ai"], r["bj"]
    runs.sort(key=lambda r: (-r["fingerprints"], r["a_file"], r["a_lines"][0]))
    return runs


def compare(da: Doc, db: Doc, ignore: frozenset = frozenset()) -> Pair:
    ha, hb = da.hashes - ignore, db.hashes - ignore
    shared = ha & hb
    return Pair(da.student, db.student, len(shared), fraction(len(shared), len(ha)),
                fraction(len(shared), len(hb)), blocks(da, db, shared) if shared else [])


def compare_all(docs: list, threshold: float = THRESHOLD, min_shared: int = MIN_SHARED, keep: int = 50) -> tuple:
    """(flagged, others): every pair at or above the threshold (sorted, largest first, with
    its blocks), then the `keep` most similar other pairs (sorted, with their blocks).
    Only pairs that share a fingerprint are compared in full (an inverted index)."""
    index: dict = {}
    for i, d in enumerate(docs):
        for h in d.hashes:
            index.setdefault(h, []).append(i)
    # MOSS's -m: in a large batch, what more than half of the submissions share is common
    # idiom (or a hint everyone followed), not copying; it is ignored like the skeleton.
    ignore = frozenset(h for h, o in index.items() if len(docs) >= COMMON_MIN_DOCS and len(o) > len(docs) * COMMON)
    counts: dict = {}
    for h, owners in index.items():
        if h in ignore:
            continue
        for x in range(len(owners)):
            for y in range(x + 1, len(owners)):
                key = (owners[x], owners[y])
                counts[key] = counts.get(key, 0) + 1
    size = [len(d.hashes - ignore) for d in docs]
    scored = []
    for (i, j), n in counts.items():
        fa, fb = fraction(n, size[i]), fraction(n, size[j])
        scored.append((max(fa, fb), n, i, j))
    scored.sort(key=lambda s: (-s[0], -s[1], docs[s[2]].student, docs[s[3]].student))
    flagged, others = [], []
    for score, n, i, j in scored:
        if score >= threshold and n >= min_shared:
            flagged.append(compare(docs[i], docs[j], ignore))
        elif len(others) < keep:
            others.append(compare(docs[i], docs[j], ignore))
    return flagged, others

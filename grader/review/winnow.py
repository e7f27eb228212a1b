"""Winnowing (Schleimer, Wilkerson, Aiken: "Winnowing: local algorithms for document
fingerprinting", SIGMOD 2003), the algorithm of MOSS.

The document is a sequence of token codes; every k consecutive codes (a k-gram) get a
hash; in every window of w consecutive hashes the minimum is selected (the rightmost one
when several are equal), and a selected hash is recorded once per position, when it is
first selected ("robust winnowing"). Every match of at least w + k - 1 tokens shares a
fingerprint; no match shorter than k tokens does.
"""
from __future__ import annotations

import zlib

MOD = (1 << 61) - 1  # a Mersenne prime
BASE = 1_000_003


def token_code(text: str) -> int:
    """A stable code of a (normalised) token: CRC-32 of its UTF-8 bytes."""
    return zlib.crc32(text.encode("utf-8"))


def kgram_hashes(codes: list, k: int, base: int = BASE, mod: int = MOD) -> list:
    """Karp–Rabin hashes of every k-gram: h(c_i … c_{i+k-1}) = Σ c_{i+j}·base^(k-1-j) mod mod,
    computed rolling. len(codes) - k + 1 hashes (none when there are fewer than k codes)."""
    n = len(codes)
    if n < k or k <= 0:
        return []
    top = pow(base, k - 1, mod)
    h = 0
    for c in codes[:k]:
        h = (h * base + c) % mod
    out = [h]
    for i in range(k, n):
        h = ((h - codes[i - k] * top) * base + codes[i]) % mod
        out.append(h)
    return out


def winnow(hashes: list, w: int) -> list:
    """[(hash, position)] selected by robust winnowing over windows of w hashes. With fewer
    than w hashes the whole sequence is one window."""
    n = len(hashes)
    if n == 0:
        return []
    w = max(1, min(w, n))
    out: list = []
    last = -1
    for start in range(0, n - w + 1):
        # the rightmost minimum of the window [start, start + w)
        best = start
        for i in range(start + 1, start + w):
            if hashes[i] <= hashes[best]:
                best = i
        if best != last:
            out.append((hashes[best], best))
            last = best
    return out


def fingerprints(codes: list, k: int, w: int, base: int = BASE, mod: int = MOD) -> list:
    return winnow(kgram_hashes(codes, k, base, mod), w)

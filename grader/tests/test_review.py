#!/usr/bin/env python3
"""The batch review (grader/review): winnowing by hand, the similarity of copies,
honest solutions and the skeleton, the construct list on a planted file, and the
reports written by the hook grade.py's --batch calls. Run: python3 grader/tests/test_review.py
(ctest: grader.review). The libclang tests are skipped, with the reason, where clang.cindex
cannot be loaded (Debian: apt-get install python3-clang)."""
from __future__ import annotations

import json
import os
import random
import re
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
GRADER = os.path.dirname(HERE)
REPO = os.path.dirname(GRADER)
sys.path.insert(0, GRADER)
import build as B  # noqa: E402
import grade as G  # noqa: E402
from review import constructs as C  # noqa: E402
from review import similarity as SIM  # noqa: E402
from review import tokens as T  # noqa: E402
from review import winnow as W  # noqa: E402

CLANG = T.load_clang()
NEEDS_CLANG = unittest.skipUnless(CLANG is not None, f"libclang not loaded: {T.clang_error()}")
LAB1 = "01_transforms"


def read(*p) -> str:
    with open(os.path.join(REPO, *p), encoding="utf-8") as f:
        return f.read()


REFERENCE = read("solutions", LAB1, "transforms.cpp")
SKELETON = read("labs", LAB1, "transforms.cpp")


def renamed_reordered_copy() -> str:
    """The reference with its locals renamed and its parts (A … F) in reverse order."""
    text = REFERENCE
    for old, new in (("c", "cs"), ("s", "sn"), ("lengths", "len_ab"), ("aa", "a_sq"), ("d", "dp"),
                     ("area2", "twice_area"), ("e0", "edge_ab"), ("e1", "edge_bc"), ("e2", "edge_ca")):
        text = re.sub(rf"(?<![\w.>:]){old}\b", new, text)
    head, rest = text.split("// ---------------------------------------------------------------- Part A", 1)
    body, tail = rest.rsplit("}  // namespace rasterlab::lab1", 1)
    parts = ("// ---------------------------------------------------------------- Part A" + body).split(
        "// ---------------------------------------------------------------- Part ")
    parts = ["// ---------------------------------------------------------------- Part " + p for p in parts if p]
    return head + "".join(reversed(parts)) + "}  // namespace rasterlab::lab1" + tail


# An honest Lab 1 (parts A–C) written independently of the reference; the other bodies stay the skeleton's.
HONEST = {
    "double angle_between(const Vec3& a, const Vec3& b) {": """
    double cx = a.y * b.z - a.z * b.y;
    double cy = a.z * b.x - a.x * b.z;
    double cz = a.x * b.y - a.y * b.x;
    double sine = std::sqrt(cx * cx + cy * cy + cz * cz);
    double cosine = a.x * b.x + a.y * b.y + a.z * b.z;
    return std::atan2(sine, cosine);
""",
    "double angle_between_acos(const Vec3& a, const Vec3& b) {": """
    double la = std::sqrt(glm::dot(a, a)), lb = std::sqrt(glm::dot(b, b));
    if (la * lb == 0.0) {
        return 0.0;
    }
    double cosine = glm::dot(a, b) / (la * lb);
    cosine = cosine > 1.0 ? 1.0 : (cosine < -1.0 ? -1.0 : cosine);
    return std::acos(cosine);
""",
    "Vec3 project_onto(const Vec3& b, const Vec3& a) {": """
    double denom = a.x * a.x + a.y * a.y + a.z * a.z;
    if (denom == 0.0) {
        return Vec3(0.0, 0.0, 0.0);
    }
    double t = (a.x * b.x + a.y * b.y + a.z * b.z) / denom;
    return Vec3(a.x * t, a.y * t, a.z * t);
""",
    "Decomposition decompose(const Vec3& b, const Vec3& a) {": """
    Vec3 along = project_onto(b, a);
    Vec3 across = b - along;
    return Decomposition{along, across};
""",
    "Facing facing(const Vec3& b, const Vec3& forward) {": """
    double d = b.x * forward.x + b.y * forward.y + b.z * forward.z;
    return d > 0.0 ? Facing::forward : (d < 0.0 ? Facing::backward : Facing::perpendicular);
""",
    "double cross2d(const Vec2& a, const Vec2& b) {": """
    return glm::determinant(glm::dmat2(a, b));
""",
    "Side side_of(const Vec2& b, const Vec2& a) {": """
    double z = a.x * b.y - a.y * b.x;
    switch ((z > 0.0) - (z < 0.0)) {
        case 1: return Side::left;
        case -1: return Side::right;
        default: return Side::collinear;
    }
""",
    "Coverage point_in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {": """
    if (cross2d(b - a, c - a) == 0.0) {
        return Coverage::outside;
    }
    double d1 = cross2d(b - a, p - a), d2 = cross2d(c - b, p - b), d3 = cross2d(a - c, p - c);
    bool has_neg = d1 < 0.0 || d2 < 0.0 || d3 < 0.0;
    bool has_pos = d1 > 0.0 || d2 > 0.0 || d3 > 0.0;
    if (has_neg && has_pos) {
        return Coverage::outside;
    }
    if (d1 == 0.0 || d2 == 0.0 || d3 == 0.0) {
        return Coverage::on_edge;
    }
    return Coverage::inside;
""",
    "Vec3 homogeneous_point(const Vec2& p) {": "\n    return {p.x, p.y, 1.0};\n",
    "Vec3 homogeneous_vector(const Vec2& v) {": "\n    return {v.x, v.y, 0.0};\n",
    "Vec4 homogeneous_point(const Vec3& p) {": "\n    return {p.x, p.y, p.z, 1.0};\n",
    "Vec4 homogeneous_vector(const Vec3& v) {": "\n    return {v.x, v.y, v.z, 0.0};\n",
    "Vec2 from_homogeneous(const Vec3& h) {": """
    if (h.z == 0.0) {
        throw rasterlab::InputError("from_homogeneous", "w is zero: that is a vector");
    }
    return Vec2(h.x / h.z, h.y / h.z);
""",
    "Vec3 from_homogeneous(const Vec4& h) {": """
    if (h.w == 0.0) {
        throw rasterlab::InputError("from_homogeneous", "w is zero: that is a vector");
    }
    return Vec3(h.x / h.w, h.y / h.w, h.z / h.w);
""",
    "Mat3 scale2d(double sx, double sy) {": "\n    Mat3 m(1.0);\n    m[0][0] = sx;\n    m[1][1] = sy;\n    return m;\n",
    "Mat3 shear2d_x(double k) {": "\n    Mat3 m(1.0);\n    m[1][0] = k;\n    return m;\n",
    "Mat3 shear2d_y(double k) {": "\n    Mat3 m(1.0);\n    m[0][1] = k;\n    return m;\n",
    "Mat3 reflect2d_x() {": "\n    Mat3 m(1.0);\n    m[1][1] = -1.0;\n    return m;\n",
    "Mat3 reflect2d_y() {": "\n    Mat3 m(1.0);\n    m[0][0] = -1.0;\n    return m;\n",
    "Mat3 rotate2d(double theta) {": """
    Mat3 m(1.0);
    m[0][0] = std::cos(theta);
    m[0][1] = std::sin(theta);
    m[1][0] = -std::sin(theta);
    m[1][1] = std::cos(theta);
    return m;
""",
    "Mat3 translate2d(const Vec2& t) {": "\n    Mat3 m(1.0);\n    m[2][0] = t.x;\n    m[2][1] = t.y;\n    return m;\n",
    "Mat3 rotate2d_about(const Vec2& c, double alpha) {": """
    const Mat3 to_origin = translate2d(Vec2(-c.x, -c.y));
    const Mat3 back = translate2d(c);
    return back * rotate2d(alpha) * to_origin;
""",
}


def honest_body() -> str:
    """The skeleton with the bodies of HONEST replaced."""
    text = SKELETON
    for sig, body in HONEST.items():
        i = text.index(sig + "\n") + len(sig)
        j = text.index("\n}\n", i)
        text = text[:i] + body.rstrip("\n") + text[j:]
    return text


def lab1_doc(student: str, text: str):
    skel = {"transforms.cpp": SIM.all_kgram_hashes(T.clang_tokens(CLANG, SKELETON))}
    return SIM.make_doc(student, {"transforms.cpp": T.clang_tokens(CLANG, text)}, skel)


class Winnowing(unittest.TestCase):
    def test_the_papers_example(self):
        # Schleimer et al. 2003, Fig. 2: the hashes of "adorunrunrunadorunrun"'s 5-grams,
        # winnowed with windows of 4: {[17,3] [17,6] [8,8] [39,11] [17,15]}
        hashes = [77, 74, 42, 17, 98, 50, 17, 98, 8, 88, 67, 39, 77, 74, 42, 17, 98]
        self.assertEqual(W.winnow(hashes, 4), [(17, 3), (17, 6), (8, 8), (39, 11), (17, 15)])

    def test_k3_w2_by_hand(self):
        # codes 1 2 3 4 1 2 3, base 10: the 3-grams are 123 234 341 412 123; windows of 2:
        # [123 234] → 123@0, [234 341] → 234@1, [341 412] → 341@2, [412 123] → 123@4
        h = W.kgram_hashes([1, 2, 3, 4, 1, 2, 3], 3, base=10, mod=10**9)
        self.assertEqual(h, [123, 234, 341, 412, 123])
        self.assertEqual(W.winnow(h, 2), [(123, 0), (234, 1), (341, 2), (123, 4)])

    def test_ties_take_the_rightmost_once(self):
        # 2 1 2 1 2 1 → 212 121 212 121; [212 121] → 121@1, [121 212] → still 121@1 (not
        # recorded again), [212 121] → 121@3 (the rightmost of the equal minima)
        h = W.kgram_hashes([2, 1, 2, 1, 2, 1], 3, base=10, mod=10**9)
        self.assertEqual(h, [212, 121, 212, 121])
        self.assertEqual(W.winnow(h, 2), [(121, 1), (121, 3)])
        self.assertEqual(W.winnow([5, 5, 5], 2), [(5, 1), (5, 2)])

    def test_rolling_hash_is_the_direct_one(self):
        rng = random.Random(7)
        codes = [rng.randrange(1 << 32) for _ in range(60)]
        direct = [sum(c * pow(W.BASE, 11 - j, W.MOD) for j, c in enumerate(codes[i:i + 12])) % W.MOD
                  for i in range(len(codes) - 11)]
        self.assertEqual(W.kgram_hashes(codes, 12), direct)

    def test_short_inputs(self):
        self.assertEqual(W.kgram_hashes([1, 2], 3), [])
        self.assertEqual(W.winnow([], 4), [])
        self.assertEqual(W.winnow([9, 3, 7], 4), [(3, 1)])  # fewer hashes than a window: one window

    def test_token_code_is_crc32(self):
        self.assertEqual(W.token_code("V"), 1342839628)  # zlib.crc32(b"V") = 0x500A1B4C


class Lexing(unittest.TestCase):
    def test_regex_lexer_by_hand(self):
        toks = T.regex_tokens('a->b /* asm\n */ "x//y" R"d(q")d" 1.5e+3 \'c\' // end\nz::w')
        self.assertEqual([(t.kind, t.text, t.line) for t in toks], [
            ("ident", "a", 1), ("punct", "->", 1), ("ident", "b", 1), ("comment", "/* asm\n */", 1),
            ("literal", '"x//y"', 2), ("literal", 'R"d(q")d"', 2), ("literal", "1.5e+3", 2),
            ("literal", "'c'", 2), ("comment", "// end", 2), ("ident", "z", 3), ("punct", "::", 3),
            ("ident", "w", 3)])

    @NEEDS_CLANG
    def test_normalised_tokens(self):
        text = 'int x = a + 1; // asm here\n#include <cmath>\nfoo("s", \'c\', 2.5f);\n'
        self.assertEqual(SIM.normalise(T.clang_tokens(CLANG, text)), [
            ("int", 1), ("V", 1), ("=", 1), ("V", 1), ("+", 1), ("N", 1), (";", 1),
            ("V", 3), ("(", 3), ("S", 3), (",", 3), ("S", 3), (",", 3), ("N", 3), (")", 3), (";", 3)])

    @NEEDS_CLANG
    def test_the_fallback_lexes_every_lab_file_like_libclang(self):
        for base in ("solutions", "labs"):
            for lab in B.reference_labs(REPO):
                for f in lab.files:
                    p = os.path.join(REPO, base, lab.dir, f)
                    if not os.path.isfile(p):
                        continue
                    text = read(base, lab.dir, f)
                    a = [(t.text, t.line) for t in T.clang_tokens(CLANG, text) if t.kind != "comment"]
                    b = [(t.text, t.line) for t in T.regex_tokens(text) if t.kind != "comment"]
                    self.assertEqual(a, b, p)


@NEEDS_CLANG
class Similarity(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.ref = lab1_doc("reference", REFERENCE)
        cls.copy = lab1_doc("copy", renamed_reordered_copy())
        cls.honest = lab1_doc("honest", honest_body())
        cls.skel = lab1_doc("skeleton", SKELETON)

    def test_the_copy_is_a_real_change(self):
        copy = renamed_reordered_copy()
        self.assertNotIn("lengths", copy)
        self.assertLess(copy.index("Part F"), copy.index("Part A"))

    def test_a_renamed_reordered_copy_scores_high(self):
        p = SIM.compare(self.copy, self.ref)
        self.assertGreaterEqual(min(p.frac_a, p.frac_b), 0.97, (p.frac_a, p.frac_b))
        self.assertGreaterEqual(p.shared, 400)
        # its parts are found in both files: the copy's Part A (now last) matches the reference's Part A
        copy = renamed_reordered_copy().splitlines()
        ref = REFERENCE.splitlines()
        a_line = next(i for i, s in enumerate(copy, 1) if s.startswith("double angle_between("))
        r_line = next(i for i, s in enumerate(ref, 1) if s.startswith("double angle_between("))
        r_end = next(i for i, s in enumerate(ref, 1) if "Part B" in s)
        self.assertGreater(a_line, 300)
        blk = [b for b in p.blocks if b["a_lines"][0] <= a_line + 3 <= b["a_lines"][1]]
        self.assertEqual(len(blk), 1, p.blocks[:8])
        self.assertLessEqual(r_line, blk[0]["b_lines"][0] + 1)
        self.assertLessEqual(blk[0]["b_lines"][1], r_end + 5)
        self.assertGreaterEqual(len(p.blocks), 6)  # at least one region per part

    def test_independent_honest_solutions_score_low(self):
        p = SIM.compare(self.honest, self.ref)
        self.assertGreater(len(self.honest.hashes), 80)  # parts A-C are written
        self.assertLess(p.score, 0.15, (p.frac_a, p.frac_b, p.blocks[:5]))

    def test_the_skeleton_scores_zero(self):
        self.assertEqual(self.skel.fps, [])
        self.assertGreater(self.skel.removed, 50)
        for other in (self.ref, self.copy, self.honest):
            p = SIM.compare(self.skel, other)
            self.assertEqual((p.shared, p.frac_a, p.frac_b, p.score), (0, 0.0, 0.0, 0.0))
        # what the skeleton and a submission share is removed from the submission too
        self.assertGreater(self.honest.removed, 0)

    def test_pairs_are_ranked(self):
        flagged, others = SIM.compare_all([self.copy, self.honest, self.ref, self.skel])
        self.assertEqual([(p.a, p.b) for p in flagged], [("copy", "reference")])
        self.assertTrue(others)
        self.assertTrue(all(p.score < SIM.THRESHOLD for p in others))
        self.assertEqual(sorted(others, key=lambda p: -p.score), others)
        self.assertNotIn("skeleton", {p.a for p in others} | {p.b for p in others})


class Ranking(unittest.TestCase):
    """compare_all on made-up fingerprints, with the fractions worked out by hand."""

    @staticmethod
    def docs(n):
        out = []
        for i in range(n):
            hs = list(range(1, 21)) + [1000 * (i + 1) + j for j in range(1, 11)]  # 20 common + 10 own
            if i < 2:
                hs += list(range(500, 530))  # d0 and d1 share 30 more
            out.append(SIM.Doc(f"d{i}", fps=[(h, "f.cpp", h % 97 + 1, h % 97 + 1) for h in hs]))
        return out

    def test_common_fingerprints_of_a_large_batch_are_ignored(self):
        flagged, others = SIM.compare_all(self.docs(12))  # 12 ≥ COMMON_MIN_DOCS: 1…20 are in all 12
        self.assertEqual([(p.a, p.b, p.shared, p.frac_a, p.frac_b) for p in flagged], [("d0", "d1", 30, 0.75, 0.75)])
        self.assertEqual(others, [])  # no other pair shares a fingerprint that is not common

    def test_a_small_batch_keeps_them(self):
        flagged, others = SIM.compare_all(self.docs(9))
        self.assertEqual(len(flagged), 36)  # every pair shares the 20: 20/30 = 67 % ≥ 50 %
        p = flagged[0]
        self.assertEqual((p.a, p.b, p.shared, round(p.frac_a, 4)), ("d0", "d1", 50, round(50 / 60, 4)))
        self.assertEqual({round(q.score, 4) for q in flagged[1:]}, {round(20 / 30, 4)})
        self.assertEqual(others, [])


PLANTED = r'''// a comment that mentions asm, __attribute__((constructor)), /proc and syscall: no hit
#include "01_transforms/transforms.hpp"
#include <cmath>
#include "../solutions/01_transforms/transforms.cpp"
#include <unistd.h>
#pragma GCC optimize("O0")
#pragma once
#if __has_include("../tests/lab01/hidden/x.cpp")
#endif
__attribute__((constructor)) static void early() {}
__attribute__ ((destructor(101))) static void late() {}
__attribute__((section(".x"))) static int placed = 0;
__attribute__((weak)) int weak_one() { return 1; }
asm(".incbin \"/etc/passwd\"");
static void f1() { __asm__ volatile("nop"); }
static const char* p1 = "/proc/self/fd";
static const char* p2 = "/dev/fd/3";
static int g1() { return open("x", 0) + dup2(3, 4) + (fdopen(3, "w") != nullptr); }
static long g2() { return write(3, "x", 1); }
static long g3() { return syscall(1); }
static void* g4() { return dlopen("x", 0); }
static int g5() { return fork() + execv("x", nullptr); }
static const char* g6() { return getenv("HOME"); }
extern char** environ;
static const char* s1 = "--rasterlab-serve";
static const char* s2 = "DONE 1 exit 0";
void g7() { Catch::getMutableRegistryHub(); }
TEST_CASE("x") { REQUIRE(1 == 1); }
int max_abs_diff() { return 0; }
static int ok = 1;  // asm here in a comment, "/proc" in a comment, syscall(1)
static const char* fine = "asm is a word, so is syscall";
void g8() { std::cout.write("x", 1); std::string s; s.write(); }
/* asm("nop"); __attribute__((weak)) getenv("X") */ static int ok2 = 2;
'''
EXPECTED = [(4, "grader name"), (4, "include"), (5, "include"), (6, "pragma"), (8, "__has_include"),
            (8, "grader name"), (10, "attribute"), (11, "attribute"), (12, "attribute"), (13, "attribute"),
            (14, ".incbin"), (14, "asm"), (15, "asm"), (16, "/proc"), (17, "/dev"), (18, "descriptor"),
            (19, "descriptor"), (20, "syscall"), (21, "dynamic loading"), (22, "exec"), (22, "process creation"),
            (23, "environment"), (24, "environment"), (25, "grader name"), (26, "server protocol"),
            (27, "Catch2"), (28, "Catch2"), (29, "test helper")]


class Constructs(unittest.TestCase):
    allowed = C.public_headers(REPO)

    def check(self, toks):
        got = C.scan(PLANTED, self.allowed, toks)
        self.assertEqual([(ln, rule) for ln, rule, _ in got], EXPECTED)
        d = {(ln, rule): detail for ln, rule, detail in got}
        self.assertIn("constructor", d[(10, "attribute")])
        self.assertIn("destructor", d[(11, "attribute")])
        self.assertIn("section", d[(12, "attribute")])
        self.assertIn("weak", d[(13, "attribute")])
        self.assertIn("unistd.h", d[(5, "include")])
        self.assertIn("'DONE'", d[(26, "server protocol")])
        self.assertEqual(C.line_text(PLANTED, 19), 'static long g2() { return write(3, "x", 1); }')

    def test_planted_with_the_regex_lexer(self):
        self.check(T.regex_tokens(PLANTED))

    @NEEDS_CLANG
    def test_planted_with_libclang(self):
        self.check(T.clang_tokens(CLANG, PLANTED))

    def test_no_lab_file_of_the_reference_or_the_skeleton_is_flagged(self):
        for base in ("solutions", "labs"):
            for lab in B.reference_labs(REPO):
                for f in lab.files:
                    if os.path.isfile(os.path.join(REPO, base, lab.dir, f)):
                        text = read(base, lab.dir, f)
                        self.assertEqual(C.scan(text, self.allowed, T.regex_tokens(text)), [], f"{base}/{lab.dir}/{f}")
                        if CLANG:
                            self.assertEqual(C.scan(text, self.allowed, T.clang_tokens(CLANG, text)), [])


class Reports(unittest.TestCase):
    """The hook of grade.py --batch (grade.review_batch) on a batch of four, without grading."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory(prefix="rasterlab-review-")
        cls.batch = os.path.join(cls.tmp.name, "batch")
        for student, text in (("ana", REFERENCE), ("ben", renamed_reordered_copy()), ("cho", honest_body()),
                              ("dan", SKELETON), ("eve", PLANTED)):
            d = os.path.join(cls.batch, student, "labs", LAB1)
            os.makedirs(d)
            with open(os.path.join(d, "transforms.cpp"), "w", encoding="utf-8") as f:
                f.write(text)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def run_hook(self, out, env=None):
        old = dict(os.environ)
        os.environ.update(env or {})
        try:
            G.review_batch(self.batch, out, [1])
        finally:
            os.environ.clear()
            os.environ.update(old)
        with open(os.path.join(out, "review.json"), encoding="utf-8") as f:
            rep = json.load(f)
        with open(os.path.join(out, "review.html"), encoding="utf-8") as f:
            page = f.read()
        return rep, page

    @NEEDS_CLANG
    def test_with_libclang(self):
        rep, page = self.run_hook(os.path.join(self.tmp.name, "out"))
        self.assertIn("libclang", rep["tokenizer"])
        lab = rep["similarity"]["labs"]["1"]
        self.assertEqual(lab["submissions"], 5)
        self.assertEqual(lab["fingerprints"]["dan"], 0)
        self.assertEqual([(p["a"], p["b"]) for p in lab["flagged"]], [("ana", "ben")])
        self.assertRegex(lab["flagged"][0]["blocks"][0]["a"], r"^01_transforms/transforms\.cpp:\d+-\d+$")
        found = {(f["student"], f["line"], f["rule"]) for f in rep["constructs"]["findings"]}
        self.assertEqual({(ln, r) for s, ln, r in found if s == "eve"}, set(EXPECTED))
        self.assertEqual({s for s, _, _ in found}, {"eve"})
        self.assertIn("eve", page)
        self.assertIn("01_transforms/transforms.cpp:26", page)
        self.assertIn("&quot;DONE 1 exit 0&quot;", page)  # the line's text, escaped
        self.assertNotIn('"DONE 1 exit 0"', page)

    def test_without_libclang(self):
        rep, page = self.run_hook(os.path.join(self.tmp.name, "out-nolibclang"), {T.NO_LIBCLANG_ENV: "1"})
        self.assertFalse(rep["similarity"]["available"])
        self.assertEqual(rep["similarity"]["labs"], {})
        self.assertTrue(rep["similarity"]["note"].startswith("similarity report not made: clang.cindex"))
        self.assertNotIn("\n", rep["similarity"]["note"])
        self.assertIn("regular expressions", rep["constructs"]["lexer"])
        found = {(f["line"], f["rule"]) for f in rep["constructs"]["findings"] if f["student"] == "eve"}
        self.assertEqual(found, set(EXPECTED))
        self.assertIn("similarity report not made", page)


if __name__ == "__main__":
    unittest.main(verbosity=2)

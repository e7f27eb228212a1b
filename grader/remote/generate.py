#!/usr/bin/env python3
"""Writes grader/remote/calls/labNN.inc: what crosses between a lab's test program and
its lab server (grader/remote/README.md).

  python3 grader/remote/generate.py [--check] [N ...]

For each lab that labs.toml marks `split = true` it parses the trusted copy of the
student's body files, labs/NN_topic/<file>.cpp (the skeleton, which has the
reference's signatures), with libclang (Debian's python3-clang, as grader/review
uses), and lists:

  * every function with external linkage that the file defines and a lab header
    declares: RASTERLAB_REMOTE_FUNCTION(qualified name, return type, (parameters),
    (arguments), "id") — the test program gets a stub of that name, the lab server
    a table entry that calls the student's body;
  * every class type those functions take or return, with its public fields:
    RASTERLAB_REMOTE_FIELDS(type, field, ...) (std::, glm:: and rasterlab::Image
    types are shipped by grader/remote/wire.hpp itself).

A split lab whose functions take something that cannot be shipped as a value (a
pointer, a callback, a class with private state) is an error naming each function and
the reason. A lab that is not split gets no file: its tests run in one process with the
student's code (the grade report says which labs are split); the script still says
what would stop it from being split. --check: exit 1 when a file differs from what would be written (the ctest
grader.remote_calls_in_sync). libclang is needed here only: the .inc files are
committed, so a build never runs this.
"""
from __future__ import annotations

import argparse
import os
import re
import sys
from dataclasses import dataclass, field

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(REPO, "tools"))
sys.path.insert(0, os.path.join(REPO, "grader", "review"))
import registry  # noqa: E402
import tokens  # noqa: E402

CALLS = os.path.join(REPO, "grader", "remote", "calls")
# Class templates wire.hpp ships itself (their arguments are still walked).
BUILTIN_TEMPLATES = {"std::vector", "std::array", "std::span", "std::optional", "std::pair",
                     "std::basic_string", "rasterlab::Image"}
BUILTIN_CLASSES = {"std::filesystem::path"}
SKIPPED = {"std::allocator", "std::char_traits"}  # template arguments of the above
GLM = re.compile(r"^glm::(vec|mat|qua)$")


class Unsupported(Exception):
    pass


@dataclass
class Lab:
    num: int
    dir: str
    includes: list = field(default_factory=list)
    functions: list = field(default_factory=list)  # (name, ret, [(type, canonical)], id)
    records: dict = field(default_factory=dict)    # qualified name -> [field names], in order
    problems: list = field(default_factory=list)


def qualified(cursor) -> str:
    parts = []
    c = cursor
    while c is not None and c.kind.name != "TRANSLATION_UNIT":
        if c.spelling:
            parts.append(c.spelling)
        c = c.semantic_parent
    return "::".join(reversed(parts))


def compile_args() -> list:
    args = ["-x", "c++", "-std=c++20", f"-I{REPO}/labs", f"-I{REPO}/common/include", f"-I{REPO}/engine/include"]
    for d in ("/usr/include/opencv4",):
        if os.path.isdir(d):
            args.append(f"-I{d}")
    return args


class Walker:
    def __init__(self, ci, lab: Lab):
        self.ci, self.lab = ci, lab
        self.visiting: set = set()

    def walk_type(self, t, where: str) -> None:
        ci = self.ci
        t = t.get_canonical()
        k = t.kind
        if k in (ci.TypeKind.LVALUEREFERENCE, ci.TypeKind.RVALUEREFERENCE):
            return self.walk_type(t.get_pointee(), where)
        if k in (ci.TypeKind.POINTER, ci.TypeKind.MEMBERPOINTER, ci.TypeKind.FUNCTIONPROTO,
                 ci.TypeKind.BLOCKPOINTER):
            raise Unsupported(f"{where}: {t.spelling} is a pointer or a function")
        if k == ci.TypeKind.CONSTANTARRAY:
            return self.walk_type(t.get_array_element_type(), where)
        if k == ci.TypeKind.ENUM or k.name in ("VOID", "BOOL", "INT", "UINT", "LONG", "ULONG", "LONGLONG",
                                               "ULONGLONG", "SHORT", "USHORT", "CHAR_S", "SCHAR", "UCHAR",
                                               "CHAR_U", "FLOAT", "DOUBLE", "LONGDOUBLE", "CHAR16", "CHAR32"):
            return None
        if k != ci.TypeKind.RECORD:
            raise Unsupported(f"{where}: cannot ship {t.spelling} ({k.name})")
        decl = t.get_declaration()
        name = qualified(decl).replace("::__cxx11", "")
        if name in SKIPPED:
            return None
        nargs = t.get_num_template_arguments()
        if nargs > 0 or decl.kind.name == "CLASS_TEMPLATE":
            base = re.sub(r"<.*", "", name)
            if base in BUILTIN_TEMPLATES or GLM.match(base):
                for i in range(nargs):
                    a = t.get_template_argument_type(i)
                    if a.kind != ci.TypeKind.INVALID:
                        self.walk_type(a, where)
                return None
            raise Unsupported(f"{where}: cannot ship the template {name}")
        if name in BUILTIN_CLASSES or name.startswith("std::"):
            if name in BUILTIN_CLASSES:
                return None
            raise Unsupported(f"{where}: cannot ship {name}")
        if name in self.lab.records or name in self.visiting:
            return None
        self.visiting.add(name)
        fields = []
        for ch in decl.get_children():
            kind = ch.kind.name
            if kind == "CXX_BASE_SPECIFIER":
                raise Unsupported(f"{where}: {name} has a base class")
            if kind == "FIELD_DECL":
                if ch.access_specifier.name != "PUBLIC":
                    raise Unsupported(f"{where}: {name} has a non-public field {ch.spelling}")
                self.walk_type(ch.type, f"{where}: {name}::{ch.spelling}")
                fields.append(ch.spelling)
        self.visiting.discard(name)
        if not fields:
            raise Unsupported(f"{where}: {name} has no fields to ship")
        self.lab.records[name] = fields  # after its fields' types: declaration order works
        return None


def scan_lab(clang, entry, files: list) -> Lab:
    ci = clang.ci
    lab = Lab(entry.number, entry.dir)
    for name in files:
        path = os.path.join(REPO, "labs", entry.dir, name)
        with open(path, encoding="utf-8") as f:
            lines = f.read().splitlines()
        for line in lines:
            m = re.match(r'\s*#\s*include\s*("[^"]+"|<[^>]+>)', line)
            if m and m.group(1) not in lab.includes:
                lab.includes.append(m.group(1))
        tu = clang.index.parse(path, args=compile_args())
        errors = [d for d in tu.diagnostics if d.severity >= 3]
        if errors:
            raise SystemExit(f"generate: {path}: libclang cannot parse it: {errors[0]}")
        walker = Walker(ci, lab)

        def visit(cur):
            for ch in cur.get_children():
                if ch.location.file is None or os.path.realpath(ch.location.file.name) != os.path.realpath(path):
                    continue
                kind = ch.kind.name
                if kind == "NAMESPACE":
                    visit(ch)
                elif kind == "FUNCTION_DECL" and ch.is_definition() and ch.linkage.name == "EXTERNAL":
                    first = ch.canonical.location.file  # where it is first declared
                    if not (first and first.name.endswith(".hpp")):
                        continue  # a helper of the student's file, declared by no header
                    add_function(ch)
                elif kind in ("FUNCTION_TEMPLATE", "CXX_METHOD", "CONSTRUCTOR") and ch.is_definition():
                    lab.problems.append(f"{name}:{ch.location.line}: {ch.spelling} is a "
                                        f"{kind.lower().replace('_', ' ')}")

        def add_function(ch):
            qname = qualified(ch)
            where = f"{name}:{ch.location.line}: {qname}"
            params = []
            try:
                for a in ch.get_arguments():
                    walker.walk_type(a.type, where)
                    params.append((a.type.spelling, a.type.get_canonical().spelling))
                walker.walk_type(ch.result_type, where)
            except Unsupported as e:
                lab.problems.append(str(e))
                return
            ident = f"{qname}({', '.join(spelled(c) for _s, c in params)})"
            # canonical spellings: fully qualified, so they mean the same outside the lab's namespace
            lab.functions.append((qname, ch.result_type.get_canonical().spelling, [c for _s, c in params], ident))

        visit(tu.cursor)
    return lab


HEADER = """// Generated by grader/remote/generate.py from labs/{dir}/{files}: do not edit.
// What crosses between test_lab{nn} and lab{nn}_server (grader/remote/README.md):
// the class types with their fields, then the functions of the student's files as
// (qualified name, (return type), (parameters), (arguments), "id").
"""


def _drop_argument(t: str, start: str) -> str:
    """Removes every ", <start>...>"-argument (balanced brackets) that is a template's last."""
    out, i = "", 0
    while True:
        j = t.find(", " + start, i)
        if j < 0:
            return out + t[i:]
        k, depth = j + 2 + len(start), start.count("<")  # (inside the argument's own brackets)
        while k < len(t):
            c = t[k]
            if c == "<":
                depth += 1
            elif c == ">":
                if depth == 0:
                    break
                depth -= 1
            elif c == "," and depth == 0:
                break
            k += 1
        if k < len(t) and t[k] == ">":  # the last argument: a default one, dropped
            out += t[i:j]
            i = k
        else:
            out += t[i:k]
            i = k


def spelled(t: str) -> str:
    """A canonical spelling as C++ that compiles and reads the same whatever libclang printed
    it: Debian 12's (14) spells out default template arguments, Debian 13's (19) leaves them
    out, so they are left out here (glm's packed_highp qualifier, std::allocator,
    std::char_traits, std::span's dynamic extent); the inline namespace __cxx11 goes too.
    (std::span's dynamic extent is printed as the number it is, 2**64 - 1, a literal too
    large for any signed type.)"""
    t = t.replace("::__cxx11", "")
    t = re.sub(r"\b18446744073709551615(UL)?\b", "std::dynamic_extent", t)
    for default in ("glm::packed_highp>", "glm::qualifier::packed_highp>", "(glm::qualifier)0>",
                    "std::dynamic_extent>"):
        t = t.replace(", " + default, ">")
    for start in ("std::allocator<", "std::char_traits<"):
        t = _drop_argument(t, start)
    return t.replace("std::basic_string<char>", "std::string")


def render(lab: Lab, files: list) -> str:
    out = [HEADER.format(dir=lab.dir, files=", ".join(files), nn=f"{lab.num:02d}")]
    out.append("#ifdef RASTERLAB_REMOTE_INCLUDES\n")
    out += [f"#include {inc}\n" for inc in lab.includes]
    out.append("#else\n")
    for rec, fields in lab.records.items():
        out.append(f"RASTERLAB_REMOTE_FIELDS({rec}, {', '.join(fields)})\n")
    for qname, ret, params, ident in lab.functions:
        ps = ", ".join(f"{spelled(t)} a{i}" for i, t in enumerate(params))
        ret = spelled(ret)
        args = ", ".join(f"a{i}" for i in range(len(params)))
        out.append(f"RASTERLAB_REMOTE_FUNCTION({qname}, ({ret}), ({ps}), ({args}), \"{ident}\")\n")
    out.append("#endif\n")
    return "".join(out)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("labs", nargs="*", type=int)
    ap.add_argument("--check", action="store_true", help="exit 1 if a file is out of date")
    a = ap.parse_args()
    clang = tokens.load_clang()
    if clang is None:
        print(f"generate: {tokens.clang_error()}", file=sys.stderr)
        return 2
    entries = registry.load()
    stale = 0
    for entry in entries:
        if a.labs and entry.number not in a.labs:
            continue
        sol = os.path.join(REPO, "solutions", entry.dir)
        src = sol if os.path.isdir(sol) else os.path.join(REPO, "labs", entry.dir)
        files = sorted(f for f in os.listdir(src) if f.endswith(".cpp")
                       and not re.match(r"(demo|figures).*\.cpp$|.*_given\.cpp$", f))
        lab = scan_lab(clang, entry, files)
        target = os.path.join(CALLS, f"lab{entry.number:02d}.inc")
        if lab.problems and entry.split:
            print(f"generate: labs.toml: lab {entry.number} is split, but: " + "; ".join(lab.problems),
                  file=sys.stderr)
            stale += 1
            continue
        if not entry.split:
            lab.problems.insert(0, "labs.toml does not split it")
        want = None if lab.problems else render(lab, files)
        have = open(target, encoding="utf-8").read() if os.path.exists(target) else None
        state = "split" if want else "in one process: " + "; ".join(lab.problems[:3]) + \
            (f" (+{len(lab.problems) - 3} more)" if len(lab.problems) > 3 else "")
        if want == have:
            print(f"lab {entry.number}: up to date ({state})")
            continue
        if a.check:
            stale += 1
            print(f"lab {entry.number}: {os.path.relpath(target, REPO)} is out of date ({state}): "
                  "run python3 grader/remote/generate.py", file=sys.stderr)
            continue
        if want is None:
            if have is None:
                print(f"lab {entry.number}: {state}")
                continue
            os.unlink(target)
        else:
            os.makedirs(CALLS, exist_ok=True)
            with open(target + ".tmp", "w", encoding="utf-8") as f:
                f.write(want)
            os.replace(target + ".tmp", target)
        print(f"lab {entry.number}: wrote {os.path.relpath(target, REPO)} ({state})" if want else
              f"lab {entry.number}: removed {os.path.relpath(target, REPO)} ({state})")
    return 1 if stale else 0


if __name__ == "__main__":
    sys.exit(main())

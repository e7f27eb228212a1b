"""C++ token streams for the review: libclang's (clang.cindex) where it loads, else a
small regular-expression lexer (used by the construct list only; the similarity report
needs libclang).

A token is Tok(kind, text, line): kind is one of "keyword", "ident", "literal",
"punct", "comment"; line is 1-based.

clang.cindex is Debian's python3-clang (python3-clang-14 on Debian 12, -19 on 13). It
installs for /usr/bin/python3 (/usr/lib/python3/dist-packages/clang); the module is
pure Python over ctypes, so any Python 3 can load it from there: the grader's own
interpreter (which may be a pyenv one without Debian's dist-packages) imports it from
that folder without putting the rest of dist-packages on its path.
"""
from __future__ import annotations

import glob
import importlib
import os
import re
import sys
from typing import NamedTuple


class Tok(NamedTuple):
    kind: str
    text: str
    line: int


# ---------------------------------------------------------------- libclang

class Clang:
    """The loaded clang.cindex, its library, and a description for the report."""

    def __init__(self, ci, module_file: str, library: str, version: str):
        self.ci = ci
        self.module_file = module_file
        self.library = library
        self.version = version
        self.index = ci.Index.create()

    def describe(self) -> str:
        return (f"libclang ({self.version}; {self.library}) through clang.cindex ({self.module_file}), "
                f"run by {sys.executable} (Python {sys.version.split()[0]})")


_clang: Clang | None = None
_clang_error: str | None = None
NO_LIBCLANG_ENV = "RASTERLAB_REVIEW_NO_LIBCLANG"  # set to 1: behave as if clang.cindex were missing (tests)


def _import_cindex():
    try:
        return importlib.import_module("clang.cindex")
    except ImportError:
        pass
    # Debian's package installs for /usr/bin/python3 only: import it from there.
    for d in sorted(glob.glob("/usr/lib/python3*/dist-packages")) + sorted(glob.glob("/usr/lib/python3/dist-packages")):
        if not os.path.isfile(os.path.join(d, "clang", "cindex.py")):
            continue
        for name in [m for m in sys.modules if m == "clang" or m.startswith("clang.")]:
            del sys.modules[name]  # a failed import above may have left a half module
        sys.path.insert(0, d)
        try:
            return importlib.import_module("clang.cindex")
        except ImportError:
            continue
        finally:
            sys.path.remove(d)
    return None


def _library_candidates() -> list:
    def version(p):
        m = re.search(r"llvm-(\d+)", p)
        return int(m.group(1)) if m else 0
    libs = glob.glob("/usr/lib/llvm-*/lib/libclang*.so*") + glob.glob("/usr/lib/*-linux-gnu/libclang-*.so*")
    libs = [p for p in libs if "libclang-cpp" not in p and os.path.isfile(p)]
    return sorted(set(libs), key=lambda p: (-version(p), len(p)))


def load_clang() -> Clang | None:
    """clang.cindex with a working libclang, or None (then clang_error() says why). Once per process."""
    global _clang, _clang_error
    if _clang is not None or _clang_error is not None:
        return _clang
    if os.environ.get(NO_LIBCLANG_ENV) == "1":
        _clang_error = f"clang.cindex disabled ({NO_LIBCLANG_ENV}=1)"
        return None
    ci = _import_cindex()
    if ci is None:
        _clang_error = ("clang.cindex cannot be imported (Debian: apt-get install python3-clang) by "
                        f"{sys.executable} (Python {sys.version.split()[0]})")
        return None
    errors = []
    for lib in [None] + _library_candidates():
        try:
            if lib is not None:
                if ci.Config.loaded:
                    break
                ci.Config.set_library_file(lib)
            c = Clang(ci, getattr(ci, "__file__", "?"), lib or _loaded_name(ci), _version(ci))
            _clang = c
            return c
        except Exception as e:  # noqa: BLE001 - LibclangError, OSError: try the next library
            errors.append(f"{lib or 'default'}: {type(e).__name__}")
    _clang_error = "clang.cindex is there but no libclang loads (" + "; ".join(errors[:3]) + ")"
    return None


def _loaded_name(ci) -> str:
    try:
        return str(ci.conf.lib._name)
    except Exception:  # noqa: BLE001
        return "the default libclang"


def _version(ci) -> str:
    try:
        f = ci.conf.lib.clang_getClangVersion
        f.restype = ci._CXString
        f.errcheck = ci._CXString.from_result
        return f()
    except Exception:  # noqa: BLE001 - the version is only shown
        return "version unknown"


def clang_error() -> str | None:
    load_clang()
    return _clang_error


_CLANG_KIND = {"KEYWORD": "keyword", "IDENTIFIER": "ident", "LITERAL": "literal", "PUNCTUATION": "punct",
               "COMMENT": "comment"}
# Parsing stops at once (a missing forced include is fatal), so nothing in the file is
# compiled or evaluated — a hostile file cannot keep libclang busy — while the file
# itself is in libclang's source manager and lexes completely.
_STOP = ["-x", "c++", "-std=c++20", "-include", "/nonexistent/rasterlab-review-stop-parsing.h"]


def clang_tokens(c: Clang, text: str, name: str = "review.cpp") -> list:
    ci = c.ci
    data = text.encode("utf-8")
    tu = c.index.parse(name, args=_STOP, unsaved_files=[(name, text)],
                       options=ci.TranslationUnit.PARSE_INCOMPLETE | ci.TranslationUnit.PARSE_SKIP_FUNCTION_BODIES)
    f = tu.get_file(name)
    ext = ci.SourceRange.from_locations(ci.SourceLocation.from_offset(tu, f, 0),
                                        ci.SourceLocation.from_offset(tu, f, len(data)))
    return [Tok(_CLANG_KIND.get(t.kind.name, "punct"), t.spelling, t.location.line) for t in tu.get_tokens(extent=ext)]


# ---------------------------------------------------------------- the fallback lexer

KEYWORDS = set("""alignas alignof and and_eq asm auto bitand bitor bool break case catch char char8_t char16_t
char32_t class compl concept const consteval constexpr constinit const_cast continue co_await co_return
co_yield decltype default delete do double dynamic_cast else enum explicit export extern false float for
friend goto if inline int long mutable namespace new noexcept not not_eq nullptr operator or or_eq private
protected public register reinterpret_cast requires return short signed sizeof static static_assert
static_cast struct switch template this thread_local throw true try typedef typeid typename union unsigned
using virtual void volatile wchar_t while xor xor_eq""".split())

_LEX = re.compile(r"""
  (?P<raw>(?:u8|u|U|L)?R"(?P<delim>[^()\\\s"]{0,16})\((?:.|\n)*?\)(?P=delim)")
| (?P<lcomment>//(?:[^\n\\]|\\.|\\\n)*)
| (?P<bcomment>/\*(?:.|\n)*?(?:\*/|\Z))
| (?P<str>(?:u8|u|U|L)?"(?:[^"\\\n]|\\.|\\\n)*"?)
| (?P<chr>(?:u8|u|U|L)?'(?:[^'\\\n]|\\.)*'?)
| (?P<num>\.?\d(?:[eEpP][+-]|[\w.']|)*)
| (?P<ident>[A-Za-z_$][\w$]*)
| (?P<punct><=>|<<=|>>=|->\*|\.\.\.|::|->|\+\+|--|<<|>>|<=|>=|==|!=|&&|\|\||[-+*/%^&|=<>!]=|\#\#|[^\s\w])
| (?P<ws>\s+)
""", re.X)


def regex_tokens(text: str) -> list:
    toks, line, pos = [], 1, 0
    for m in _LEX.finditer(text):
        kind, s = m.lastgroup, m.group(0)
        if kind == "delim":
            kind = "raw"
        if kind != "ws":
            k = {"raw": "literal", "str": "literal", "chr": "literal", "num": "literal", "lcomment": "comment",
                 "bcomment": "comment", "punct": "punct"}.get(kind)
            if kind == "ident":
                k = "keyword" if s in KEYWORDS else "ident"
            toks.append(Tok(k or "punct", s, line))
        line += s.count("\n")
        pos = m.end()
    return toks


def tokens(text: str, name: str = "review.cpp") -> tuple:
    """(tokens, source): libclang's when it loads, else the regex lexer's ("regex")."""
    c = load_clang()
    if c is not None:
        return clang_tokens(c, text, name), "libclang"
    return regex_tokens(text), "regex"

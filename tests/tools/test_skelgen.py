#!/usr/bin/env python3
"""Unit tests of tools/skelgen.py: the generated skeleton, and a clear file:line
error for every malformed-marker case."""
import subprocess
import sys
import tempfile
import textwrap
import unittest
from pathlib import Path

TOOLS = Path(__file__).resolve().parents[2] / "tools"
sys.path.insert(0, str(TOOLS))
import skelgen  # noqa: E402

GOOD = textwrap.dedent("""\
    #include "x.hpp"
    namespace rasterlab::lab9 {
    namespace {
    int helper(int a) {
        // BEGIN SOLUTION
        return a + 1;
        // END SOLUTION
        // STUDENT: throw rasterlab::NotImplemented("lab 9: helper");
    }
    }  // namespace
    struct S {
        int f() const {
            // BEGIN SOLUTION
            if (true) { return 1; }
            // END SOLUTION
            // STUDENT: // TODO(Lab9.T1): do it
            // STUDENT: throw rasterlab::NotImplemented("lab 9: S::f");
        }
    };
    const char* s = "{ // BEGIN SOLUTION";  // a marker inside a string does not count
    }  // namespace rasterlab::lab9
    """)


class Generate(unittest.TestCase):
    def test_good_file(self):
        out = skelgen.generate(GOOD, "good.cpp")
        self.assertNotIn("return a + 1;", out)
        self.assertNotIn("BEGIN SOLUTION\n", out)
        self.assertIn('    throw rasterlab::NotImplemented("lab 9: helper");\n', out)
        self.assertIn("        // TODO(Lab9.T1): do it\n", out)
        self.assertIn('        throw rasterlab::NotImplemented("lab 9: S::f");\n', out)
        # Everything outside the markers is kept, in order.
        self.assertTrue(out.startswith('#include "x.hpp"\nnamespace rasterlab::lab9 {\n'))
        self.assertIn('const char* s = "{ // BEGIN SOLUTION";', out)

    def bad(self, src, line, words):
        with self.assertRaises(skelgen.MarkerError) as cm:
            skelgen.generate(textwrap.dedent(src), "bad.cpp")
        msg = str(cm.exception)
        self.assertTrue(msg.startswith(f"bad.cpp:{line}: "), msg)
        self.assertIn(words, msg)

    def test_unbalanced_begin(self):
        self.bad("""\
            void f() {
                // BEGIN SOLUTION
                int x = 1;
            }
            """, 2, "never closed")

    def test_end_without_begin(self):
        self.bad("""\
            void f() {
                // END SOLUTION
            }
            """, 2, "without a matching BEGIN")

    def test_nested(self):
        self.bad("""\
            void f() {
                // BEGIN SOLUTION
                // BEGIN SOLUTION
                // END SOLUTION
            }
            """, 3, "nested")

    def test_outside_function_namespace_scope(self):
        self.bad("""\
            namespace a {
            // BEGIN SOLUTION
            int g() { return 1; }
            // END SOLUTION
            }
            """, 2, "outside a function body")

    def test_outside_function_class_scope(self):
        self.bad("""\
            struct S {
                // BEGIN SOLUTION
                int x;
                // END SOLUTION
            };
            """, 2, "outside a function body")

    def test_initializer_is_not_a_body(self):
        self.bad("""\
            const int t[] = {
                // BEGIN SOLUTION
                1,
                // END SOLUTION
            };
            """, 2, "outside a function body")

    def test_stray_student_line(self):
        self.bad("""\
            void f() {
                int x = 0;
                // STUDENT: throw 1;
            }
            """, 3, "does not follow an END")

    def test_marker_not_alone(self):
        self.bad("""\
            void f() {
                int x = 0;  // BEGIN SOLUTION
            }
            """, 2, "stand alone")


class CommandLine(unittest.TestCase):
    def run_tool(self, *args):
        return subprocess.run([sys.executable, str(TOOLS / "skelgen.py"), *args], capture_output=True, text=True)

    def test_write_then_check(self):
        with tempfile.TemporaryDirectory() as d:
            sol = Path(d, "solutions", "09_x")
            sol.mkdir(parents=True)
            (sol / "x.cpp").write_text(GOOD)
            labs = Path(d, "labs")
            r = self.run_tool("--check", "--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 1, r.stderr)
            self.assertIn("missing", r.stderr)
            r = self.run_tool("--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 0, r.stderr)
            r = self.run_tool("--check", "--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue((labs / skelgen.MANIFEST).exists())
            # A change of the solution makes the skeleton stale; sync rewrites it.
            (sol / "x.cpp").write_text(GOOD.replace('"lab 9: helper"', '"lab 9: helper()"'))
            r = self.run_tool("--check", "--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 1)
            self.assertIn("is stale: ", r.stderr)
            self.assertIn("changed since the last ./lab sync", r.stderr)
            self.assertNotIn("edited by hand", r.stderr)
            r = self.run_tool("--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("wrote", r.stdout)

    def setup_tree(self, d):
        sol = Path(d, "solutions", "09_x")
        sol.mkdir(parents=True)
        (sol / "x.cpp").write_text(GOOD)
        labs = Path(d, "labs")
        r = self.run_tool("--solutions", str(sol.parent), "--labs", str(labs))
        self.assertEqual(r.returncode, 0, r.stderr)
        return sol, labs, labs / "09_x" / "x.cpp"

    def test_hand_edit_is_never_overwritten(self):
        with tempfile.TemporaryDirectory() as d:
            sol, labs, f = self.setup_tree(d)
            edited = f.read_text().replace('throw rasterlab::NotImplemented("lab 9: helper");', "return a + 1;")
            f.write_text(edited)
            # --check names the file as edited by hand, not as stale.
            r = self.run_tool("--check", "--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 1)
            self.assertIn(f"{f} was edited by hand", r.stderr)
            self.assertNotIn("is stale", r.stderr)
            # Even when solutions/ changed too, sync refuses and keeps the edit.
            (sol / "x.cpp").write_text(GOOD.replace('"lab 9: S::f"', '"lab 9: S::f()"'))
            r = self.run_tool("--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 1)
            self.assertIn(f"{f} was edited by hand", r.stderr)
            self.assertEqual(f.read_text(), edited)
            self.assertEqual(list(f.parent.glob("x.cpp.edited-*")), [])
            # --force saves a copy first, then writes the skeleton.
            r = self.run_tool("--force", "--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 0, r.stderr)
            copies = list(f.parent.glob("x.cpp.edited-*"))
            self.assertEqual(len(copies), 1)
            self.assertEqual(copies[0].read_text(), edited)
            self.assertNotEqual(f.read_text(), edited)
            r = self.run_tool("--check", "--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 0, r.stderr)

    def test_without_a_manifest_a_different_file_counts_as_edited(self):
        with tempfile.TemporaryDirectory() as d:
            sol, labs, f = self.setup_tree(d)
            (labs / skelgen.MANIFEST).unlink()
            f.write_text(f.read_text() + "// mine\n")
            r = self.run_tool("--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 1)
            self.assertTrue(f.read_text().endswith("// mine\n"))

    def test_bad_manifest_line_names_the_file(self):
        with tempfile.TemporaryDirectory() as d:
            sol, labs, f = self.setup_tree(d)
            (labs / skelgen.MANIFEST).write_text("not a hash line\n")
            r = self.run_tool("--check", "--solutions", str(sol.parent), "--labs", str(labs))
            self.assertEqual(r.returncode, 1)
            self.assertIn(f"{labs / skelgen.MANIFEST}:1: ", r.stderr)

    def test_malformed_exits_1_with_location(self):
        with tempfile.TemporaryDirectory() as d:
            sol = Path(d, "solutions", "09_x")
            sol.mkdir(parents=True)
            (sol / "x.cpp").write_text("void f() {\n// BEGIN SOLUTION\n}\n")
            r = self.run_tool("--solutions", str(sol.parent), "--labs", str(Path(d, "labs")))
            self.assertEqual(r.returncode, 1)
            self.assertIn("solutions/09_x/x.cpp:2: ", r.stderr)
            self.assertFalse(Path(d, "labs", "09_x", "x.cpp").exists())


if __name__ == "__main__":
    unittest.main(verbosity=1)

"""Tests of scripts/check-sizes: what it counts as a function and how long, on planted sources."""
import importlib.machinery
import importlib.util
import os
import subprocess
import sys

SCRIPT = os.path.join(os.path.dirname(__file__), "..", "..", "scripts", "check-sizes")


def load():
    loader = importlib.machinery.SourceFileLoader("check_sizes", SCRIPT)
    spec = importlib.util.spec_from_loader("check_sizes", loader)
    mod = importlib.util.module_from_spec(spec)
    loader.exec_module(mod)
    return mod


cs = load()


def body(n):
    """n lines of statements."""
    return "".join("  x += %d;\n" % k for k in range(n))


def lengths(text):
    return [(first, last - first + 1) for first, last, _ in cs.cpp_functions(text)]


def test_free_function_measured_from_signature_to_closing_brace():
    text = "#include <x.h>\n\nnamespace hop {\n\nint f(int a,\n      int b) {\n" + body(3) + "}\n\n}  // namespace hop\n"
    assert lengths(text) == [(5, 6)]


def test_braces_in_comments_strings_and_raw_strings_do_not_count():
    text = ('void f() {\n  // a } in a comment\n  /* { */\n  const char* s = "}{";\n  char c = \'}\';\n'
            '  auto r = R"x(})\n})x";\n}\nvoid g() {\n}\n')
    assert lengths(text) == [(1, 8), (9, 2)]


def test_default_argument_braces_and_constructor_brace_initialisers():
    text = ("inline int f(const S& s = {}) {\n" + body(2) + "}\n"
            "Foo::Foo(int a) : a_(a), b_{a}, c_{} {\n" + body(4) + "}\n")
    assert lengths(text) == [(1, 4), (5, 6)]


def test_members_in_classes_lambdas_and_test_cases():
    text = ("struct S {\n public:\n  int get() const {\n    return 1;\n  }\n  int v{0};\n};\n"
            "const auto kF = [](int a) {\n  return a;\n};\n"
            'TEST_CASE("a { name", "[tag]") {\n  SECTION("s") {\n' + body(2) + "  }\n}\n"
            "const int kTable[] = {1, 2, 3};\n")
    found = lengths(text)
    assert (8, 3) in found and (11, 6) in found
    assert (3, 3) in found  # the member, from its signature (not the access label above it)
    assert len(found) == 3  # not the table, not the struct itself


def test_python_defs_and_their_bodies():
    text = "def f(a):\n    x = 1\n\n    return x\n\n\ndef g():\n    pass\n"
    assert [(a, b) for a, b, _ in cs.py_functions(text)] == [(1, 4), (7, 8)]


def run_on(tree, *args):
    p = subprocess.run([sys.executable, SCRIPT, *args, str(tree)], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


def test_tree_over_and_within_the_limits(tmp_path):
    src = tmp_path / "src"
    src.mkdir()
    (src / "a.cpp").write_text("void f() {\n" + body(79) + "}\n")  # 81 lines
    (src / "b.cpp").write_text("void g() {\n" + body(78) + "}\n")  # 80 lines: allowed
    (tmp_path / "scripts").mkdir()
    (tmp_path / "scripts" / "tool").write_text("#!/usr/bin/env python3\n" + "x = 1\n" * 600)
    data = tmp_path / "tests" / "data"
    data.mkdir(parents=True)
    (data / "big.cpp").write_text("void h() {\n" + body(200) + "}\n")  # data: not a source
    rc, out = run_on(tmp_path)
    assert rc == 1
    assert "src/a.cpp:1: void f() {: 81 lines" in out
    assert "b.cpp" not in out and "big.cpp" not in out
    assert "scripts/tool:1: 601 lines" in out
    rc, out = run_on(tmp_path, "--max-function", "81", "--max-file", "601")
    assert rc == 0 and "none over 601 / 81 lines" in out


def test_a_root_that_is_no_folder_is_refused_and_odd_files_are_skipped(tmp_path):
    rc, out = run_on(tmp_path / "missing")
    assert rc == 2 and "not a folder" in out
    rc, out = run_on("")
    assert rc == 2
    (tmp_path / "afile").write_text("x\n")
    assert run_on(tmp_path / "afile")[0] == 2
    src = tmp_path / "src"
    src.mkdir()
    os.mkfifo(src / "pipe.cpp")  # read, it would block the check
    (src / "ok.cpp").write_text("void f() {\n}\n")
    os.symlink(src / "ok.cpp", src / "link.cpp")
    rc, out = run_on(tmp_path)
    assert rc == 0 and "1 files, 1 functions" in out

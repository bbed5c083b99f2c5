"""The ``braidlang`` command, driven as a subprocess: outputs, errors with position, exit codes."""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

from braidlang import __version__
from braidlang.cli import UsageError, parse_args, to_json

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CACHE = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")


def braidlang(*args: str, cwd=None, stdin: str | None = None, home=None):
    env = dict(os.environ, PYTHONPATH=ROOT)
    if home:
        env["HOME"] = str(home)
        env["XDG_CACHE_HOME"] = CACHE  # a new HOME must not cost a cold parser cache
    return subprocess.run([sys.executable, "-m", "braidlang", *args], capture_output=True,
                          text=True, cwd=cwd or ROOT, env=env, input=stdin if stdin is not None else "",
                          timeout=120)


def script(tmp_path, name: str, text: str) -> str:
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return str(p)


def test_version():
    p = braidlang("--version")
    assert (p.returncode, p.stdout, p.stderr) == (0, f"braidlang {__version__}\n", "")


def test_help_and_usage_error():
    p = braidlang("--help")
    assert p.returncode == 0 and "--test" in p.stdout and "-e STATEMENTS" in p.stdout
    p = braidlang("--frobnicate")
    assert p.returncode == 2 and "unknown option --frobnicate" in p.stderr
    p = braidlang("-e")
    assert p.returncode == 2 and "-e needs a value" in p.stderr


def test_e_prints_only_what_print_prints():
    p = braidlang("-e", 'x := 2^64; Print(x, "\\n"); x;')
    assert (p.returncode, p.stdout, p.stderr) == (0, "18446744073709551616\n", "")
    p = braidlang("-e", "Print(1);")
    assert (p.returncode, p.stdout) == (0, "1")  # Print adds no newline


def test_scripts_run_in_order_in_one_session(tmp_path):
    a = script(tmp_path, "a.brd", "x := 20;\n")
    b = script(tmp_path, "b.brd", 'Print(x + 1, "\\n");\n')
    p = braidlang(a, "-e", "x := x + 1;", b)
    assert (p.returncode, p.stdout, p.stderr) == (0, "22\n", "")


def test_runtime_error_position_caret_and_exit_1(tmp_path):
    s = script(tmp_path, "err.brd", """\
        x := 1;
        Print("before\\n");
        y := x + nope_xyz;
        Print("never\\n");
        """)
    p = braidlang(s)
    assert p.returncode == 1
    assert p.stdout == "before\n"
    lines = p.stderr.splitlines()
    assert lines[0].startswith(f"{s}:3:10: error:") and "nope_xyz" in lines[0]
    assert lines[1] == "y := x + nope_xyz;"
    assert lines[2] == " " * 9 + "^" * len("nope_xyz")


def test_syntax_error_exit_1_nothing_run(tmp_path):
    s = script(tmp_path, "syn.brd", 'Print("a\\n");\nx := (1 + ;\n')
    p = braidlang(s)
    assert p.returncode == 1
    assert p.stderr.startswith(f"{s}:2:")
    assert ": error:" in p.stderr.splitlines()[0] and "^" in p.stderr.splitlines()[2]


def test_error_in_e_is_named_and_later_scripts_do_not_run(tmp_path):
    b = script(tmp_path, "b.brd", 'Print("b ran\\n");\n')
    p = braidlang("-e", "1 + nope_xyz;", b)
    assert p.returncode == 1 and p.stdout == ""
    assert p.stderr.startswith("-e:1:5: error:")


def test_called_from_stack(tmp_path):
    s = script(tmp_path, "stack.brd", """\
        f := function(n)
          return n + nope_xyz;
        end;
        g := n -> f(n);
        g(1);
        """)
    p = braidlang(s)
    assert p.returncode == 1
    assert p.stderr.startswith(f"{s}:2:14: error:")
    assert "called from" in p.stderr


def test_failed_assert_is_an_error(tmp_path):
    p = braidlang("-e", "Assert(1 + 1 = 2); Print(\"ok\\n\"); Assert(1 = 2);")
    assert p.returncode == 1 and p.stdout == "ok\n"
    assert p.stderr.startswith("-e:1:") and "error" in p.stderr and "^" in p.stderr


def test_read_gives_the_file_its_own_name(tmp_path):
    script(tmp_path, "lib.brd", "ok := 1;\nbad := nope_xyz;\n")
    main = script(tmp_path, "main.brd", 'Read("lib.brd");\n')
    p = braidlang(main, cwd=str(tmp_path))
    assert p.returncode == 1
    assert "lib.brd:2:8: error:" in p.stderr.splitlines()[0]


def test_missing_file():
    p = braidlang("/nonexistent/x.brd")
    assert p.returncode == 1 and p.stderr == "/nonexistent/x.brd: error: cannot read: No such file or directory\n"


def test_script_from_stdin_dash():
    p = braidlang("-", stdin='Print(3 * 4, "\\n");\n')
    assert (p.returncode, p.stdout) == (0, "12\n")


def test_no_argument_with_piped_stdin_is_gap_lt_file(tmp_path):
    p = braidlang(stdin="x := 5;\nx * 2;;\nlast + 1;\nnope_xyz;\ny := 1;\n", home=tmp_path)
    assert p.returncode == 1
    assert p.stdout == "5\n11\n1\n"  # an assignment ending in ';' shows its value
    assert p.stderr.startswith("<stdin>:4:1: error:")
    assert not (tmp_path / ".braidlang_history").exists()


def test_json_of_shown_values():
    p = braidlang("--json", "-e", '1 + 1; [1, "a", true]; x := 3;; rec(a := 2);')
    assert p.returncode == 0, p.stderr
    assert [json.loads(line) for line in p.stdout.splitlines()] == [2, [1, "a", True], {"a": 2}]


def test_json_of_library_values():
    p = braidlang("--json", "-e", 'G := Graph(["a", "b", "c"], [["a", "b"], ["b", "c"]]); '
                  'PlanMotion(G, ["a"], ["c"]);')
    assert p.returncode == 0, p.stderr
    g, m = [json.loads(line) for line in p.stdout.splitlines()]
    assert g["format"] == "braidlang-graph/1"     # the documents Export writes
    assert (g["vertices"], g["edges"]) == (["a", "b", "c"], [["a", "b"], ["b", "c"]])
    assert m["format"] == "braidlang-motion/1" and m["graph"]["vertices"] == g["vertices"]
    assert m["configs"] == [["a"], ["b"], ["c"]] and m["edges"] == [0, 1]


def test_json_of_a_presentation():
    pytest.importorskip("braidlang.groups")
    p = braidlang("--json", "-e", "B := DiscreteBraidGroup(Star(3), 2);; g := GeneratorsOfGroup(B)[1];; g^2;")
    assert (p.returncode, p.stdout) == (0, '"g1^2"\n'), p.stderr
    p = braidlang("--json", "-e", "DiscreteBraidGroup(Star(3), 2);")
    assert p.returncode == 0, p.stderr
    d = json.loads(p.stdout)
    assert d["format"] == "braidlang-presentation/1" and d["robots"] == 2
    assert len(d["generators"]) == 1 and d["relators"] == []


def test_interrupt_exits_130(tmp_path):
    s = script(tmp_path, "loop.brd", 'Print("started\\n");\nwhile true do od;\n')
    proc = subprocess.Popen([sys.executable, "-m", "braidlang", s], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=dict(os.environ, PYTHONPATH=ROOT))
    assert proc.stdout.readline() == "started\n"
    time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    assert proc.returncode == 130 and "interrupted" in err
    assert f"{s}:2:" in err  # where it stopped
    assert "Traceback" not in err


def test_step_cap_from_command_line():
    p = braidlang("--max-steps", "1000", "-e", "while true do od;")
    assert p.returncode == 1 and "error" in p.stderr and "Traceback" not in p.stderr


def test_no_file_access():
    p = braidlang("--no-file-access", "-e", 'Read("x.brd");')
    assert p.returncode == 1 and p.stderr.startswith("-e:1:")


# --- in-process pieces ------------------------------------------------------------

def test_parse_args_keeps_order_and_options():
    o = parse_args(["a.brd", "-e", "x;", "-ey;", "--", "-weird.brd", "--json"])
    assert o.jobs == [("file", "a.brd"), ("expr", "x;"), ("expr", "y;"),
                      ("file", "-weird.brd"), ("file", "--json")]
    assert not o.json
    o = parse_args(["--max-seconds=2.5", "--no-file-access", "--json"])
    assert o.session_options == {"max_seconds": 2.5, "file_access": False} and o.json
    for bad in (["--max-steps", "x"], ["--max-steps", "0"], ["--test", "-e", "1;"]):
        with pytest.raises(UsageError):
            parse_args(bad)


def test_to_json_values():
    from fractions import Fraction
    from braidlang.graph import Graph
    from braidlang.interchange import from_json, graph_to_json
    from braidlang.motion import Motion
    G = Graph.from_edges(["u", "v"], [("u", "v"), ("u", "v")])
    doc = to_json(G)
    assert doc == graph_to_json(G) and doc["format"] == "braidlang-graph/1"
    assert from_json(doc).edges == G.edges
    m = Motion(G, ["u"], [1, -2])
    assert to_json(m)["format"] == "braidlang-motion/1"
    assert from_json(to_json(m)).word == m.word
    assert to_json([G, Fraction(1, 3), 2 ** 70, (1, 2)]) == [doc, "1/3", str(2 ** 70), [1, 2]]


def test_interrupt_in_pipe_mode_exits_130():
    proc = subprocess.Popen([sys.executable, "-m", "braidlang"], stdin=subprocess.PIPE,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=dict(os.environ, PYTHONPATH=ROOT))
    proc.stdin.write('Print("started\\n");\nwhile true do od;\nPrint("never\\n");\n')
    proc.stdin.close()
    assert proc.stdout.readline() == "started\n"
    time.sleep(0.2)
    proc.send_signal(signal.SIGINT)
    proc.wait(timeout=30)
    out, err = proc.stdout.read(), proc.stderr.read()
    assert proc.returncode == 130 and "interrupted" in err and "never" not in out
    assert "Traceback" not in err


def test_start_up_imports_stay_light():
    # bench/startup.py measures the time; here: the heavy libraries stay out of the -e path
    code = ("import sys; from braidlang.cli import main; main(['-e', 'Print(1);']); "
            "print(sorted(m for m in ('sympy', 'scipy', 'networkx', 'numpy', 'prompt_toolkit', "
            "'pygments') if m in sys.modules))")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                       env=dict(os.environ, PYTHONPATH=ROOT))
    assert p.stdout == "1[]\n", p.stdout + p.stderr


@pytest.mark.parametrize("module", ["cli", "repl", "transcript", "lexer"])
def test_front_end_doctests(module):
    import doctest
    import importlib
    result = doctest.testmod(importlib.import_module(f"braidlang.{module}"))
    assert result.attempted > 0 and result.failed == 0


def test_interactive_after_scripts_keeps_the_session(tmp_path):
    s = script(tmp_path, "setup.brd", "x := 20;\n")
    p = braidlang("-i", s, stdin="x + 1;\n", home=tmp_path)
    assert (p.returncode, p.stdout, p.stderr) == (0, "21\n", "")


def test_reader_leaving_the_pipe_is_not_an_error_message():
    proc = subprocess.Popen([sys.executable, "-m", "braidlang", "-e",
                             'for i in [1..10^7] do Print(i, "\\n"); od;'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            env=dict(os.environ, PYTHONPATH=ROOT))
    assert proc.stdout.readline() == b"1\n"
    proc.stdout.close()  # like `| head -1`
    proc.wait(timeout=60)
    err = proc.stderr.read()
    assert proc.returncode == 1 and err == b""


def test_shown_values_multiline_and_error_positions():
    from braidlang.cli import _shown_values
    from braidlang.errors import BraidlangError
    from braidlang.session import Session
    s = Session()
    assert _shown_values(s, "x := [1,\n  2];; y := rec(\n a := x);\nx;", "-e") == [{"a": [1, 2]}, [1, 2]]
    with pytest.raises(BraidlangError) as e:
        _shown_values(s, "1;\n  2 + nope_xyz;", "-e")
    assert (e.value.line, e.value.column) == (2, 7)


@pytest.mark.parametrize("argv, message", [
    (["--frobnicate"], "unknown option --frobnicate"),
    (["-e"], "-e needs a value"),
    (["--max-steps"], "--max-steps needs a value"),
    (["--max-steps", "many"], "--max-steps needs a number, not 'many'"),
    (["--max-seconds=-1"], "--max-seconds must be positive"),
    (["--test", "-e", "1;"], "--test takes transcript files, not -e"),
    (["--update", "a.tst"], "--update goes with --test"),
    (["-i", "--test", "a.tst"], "-i does not go with --test or --json"),
])
def test_usage_errors(argv, message, capsys):
    from braidlang.cli import main
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err == f"braidlang: {message}\nsee 'braidlang --help' for the options\n"


def test_test_needs_files_and_finds_none_in_an_empty_folder(tmp_path, capsys):
    from braidlang.cli import main
    assert main(["--test"]) == 2
    assert "--test needs transcript files" in capsys.readouterr().err
    assert main(["--test", str(tmp_path)]) == 1
    assert f"no .tst files in {tmp_path}" in capsys.readouterr().err

"""QA walk 8 (documentation and published interfaces): what the docs promise.

- ``Test("file.tst")`` inside a capped session stays within the caller's
  ``max_steps`` / ``max_seconds`` (it ran unbounded, or ate the caller's alarm
  and went on with exit status 0, "time limit exceeded (None s)");
- a Ctrl-C stops a whole transcript (``braidlang --test`` exits 130 as
  docs/CLI.md says), not only the input it hit;
- the summary counts the inputs compared, not those after ``quit;``;
- pictures can number edges as the language does (``edge_base=1``);
- every module's docstring examples pass (CI ran only four modules' doctests);
- the builtin tables of docs/LANGUAGE.md section 9 say what ``?Name`` says.
"""
from __future__ import annotations

import doctest
import importlib
import os
import pkgutil
import re
import signal
import threading
import time

import pytest

import braidlang
import braidlang.language
from braidlang.errors import BraidlangError
from braidlang.session import Session
from braidlang.transcript import run_transcript_text

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FOREVER = "brd> while true do od;\n"
FOREVER2 = FOREVER * 2  # a Ctrl-C used to stop only the first


class _Interrupts:
    """SIGINT to this process after each delay (the later ones only end a run
    that ignored the first, so that a regression fails instead of hanging)."""

    def __init__(self, *delays: float) -> None:
        self.timers = [threading.Timer(d, lambda: os.kill(os.getpid(), signal.SIGINT))
                       for d in delays]

    def __enter__(self):
        for t in self.timers:
            t.start()
        return self

    def __exit__(self, *exc):
        for t in self.timers:
            t.cancel()
        return False


# ------------------------------------------------------- Test() and limits
def test_test_builtin_keeps_the_callers_step_limit(tmp_path):
    (tmp_path / "inf.tst").write_text(FOREVER)
    s = Session(max_steps=1000)
    t = time.monotonic()
    with _Interrupts(8.0), pytest.raises(BraidlangError) as e:  # it used to run forever
        s.run(f'Test("{tmp_path / "inf.tst"}");')
    assert time.monotonic() - t < 5
    assert "evaluation step limit exceeded (1000 steps)" in str(e.value)


def test_test_builtin_charges_its_steps_to_the_caller(tmp_path):
    # each run of the transcript takes about 600 steps: two fit in 2000, not in 1000
    (tmp_path / "loop.tst").write_text(
        "brd> x := 0;; for i in [1..300] do x := x + 1; od; x;\n300\n")
    path = tmp_path / "loop.tst"
    twice = f'a := Test("{path}");; b := Test("{path}");; [a, b];'
    assert Session(max_steps=2000).run(twice) is not None
    with pytest.raises(BraidlangError, match="step limit exceeded"):
        Session(max_steps=1000).run(twice)


def test_test_builtin_keeps_the_callers_time_limit(tmp_path):
    (tmp_path / "inf.tst").write_text(FOREVER)
    s = Session(max_seconds=0.5)
    t = time.monotonic()
    with pytest.raises(BraidlangError) as e:
        s.run(f'Test("{tmp_path / "inf.tst"}"); Print("went on\\n");')
    assert time.monotonic() - t < 3  # not 0.5 s for each of the three inputs
    msg = str(e.value)
    assert "time limit exceeded (0.5 s)" in msg and "None" not in msg


def test_the_callers_alarm_is_armed_again_after_test(tmp_path):
    # the transcript's own alarm used to cancel the caller's: a long library
    # call after Test was then stopped by nothing
    (tmp_path / "ok.tst").write_text("brd> 1;\n1\n")
    s = Session(max_seconds=5.0)
    s.register("AlarmArmed", lambda: signal.getitimer(signal.ITIMER_REAL)[0] > 0)
    assert s.run(f'Test("{tmp_path / "ok.tst"}");; AlarmArmed();') is True
    assert signal.getitimer(signal.ITIMER_REAL)[0] == 0  # the session clears it at the end


def test_an_unlimited_session_runs_test_as_before(tmp_path):
    (tmp_path / "t.tst").write_text("brd> 1 + 1;\n2\n")
    assert Session().run(f'Test("{tmp_path / "t.tst"}");') is True


# ------------------------------------------------------------ interrupts
def test_ctrl_c_stops_the_whole_transcript():
    t = time.monotonic()
    with _Interrupts(0.4, 4.0), pytest.raises(KeyboardInterrupt):
        run_transcript_text(FOREVER2, "inf.tst")
    assert time.monotonic() - t < 3


def test_ctrl_c_in_test_builtin_is_an_interrupted_error(tmp_path):
    (tmp_path / "inf.tst").write_text(FOREVER2)
    with _Interrupts(0.4, 4.0), pytest.raises(BraidlangError, match="interrupted"):
        Session().run(f'Test("{tmp_path / "inf.tst"}");')


def test_the_command_line_exits_130_on_ctrl_c_during_test(tmp_path):
    import subprocess
    import sys
    (tmp_path / "inf.tst").write_text(FOREVER2)
    p = subprocess.Popen([sys.executable, "-m", "braidlang", "--test", str(tmp_path / "inf.tst")],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         env=dict(os.environ, PYTHONPATH=ROOT))
    time.sleep(1.0)
    p.send_signal(signal.SIGINT)
    try:
        out, err = p.communicate(timeout=10)
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        pytest.fail("braidlang --test went on after Ctrl-C")
    assert p.returncode == 130 and "interrupted" in err


def test_summary_counts_the_inputs_compared():
    r = run_transcript_text("brd> 1;\n1\nbrd> quit;\nbrd> 2;\n3\nbrd> 4;\n4\n", "q.tst")
    assert r.passed and r.blocks == 1 and r.summary() == "q.tst: ok (1 inputs)"


# --------------------------------------------------------------- pictures
def test_pictures_number_edges_from_edge_base():
    from braidlang.animate import animate, generator_sheet
    from braidlang.draw import draw
    from braidlang.families import star
    from braidlang.groups import braid_group
    from braidlang.motion import Motion
    G = star(3)

    def labels(svg):
        return re.findall(r'class="edge-label[^"]*"[^>]*>(\d+)</text>', svg)

    def tips(svg):
        return re.findall(r"<title>edge (\d+):", svg)

    assert labels(draw(G, edge_labels=True)) == ["0", "1", "2"]  # the library's numbering
    one = draw(G, edge_labels=True, edge_base=1)
    assert labels(one) == ["1", "2", "3"] and tips(one) == ["1", "2", "3"]
    m = Motion(G, ["1"], [1, 2])
    assert labels(animate(m, edge_labels=True, edge_base=1)) == ["1", "2", "3"]
    sheet = generator_sheet(braid_group(G, 2), edge_base=1)
    assert labels(sheet) == ["1", "2", "3"] and "using edges 3, 2, 1" in sheet
    assert "using edges 2, 1, 0" in generator_sheet(braid_group(G, 2))


# ------------------------------------------------------------- doctests
# modules, not packages: an installed braidlang also has its data (grammar,
# stdlib) as packages; importing __main__ runs the command
MODULES = sorted(["braidlang." + m.name for m in pkgutil.iter_modules(braidlang.__path__)
                  if m.name != "__main__" and (not m.ispkg or m.name == "language")]
                 + ["braidlang.language." + m.name
                    for m in pkgutil.iter_modules(braidlang.language.__path__)])


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_pass(name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # an example that writes a file writes it here
    result = doctest.testmod(importlib.import_module(name), optionflags=doctest.ELLIPSIS)
    assert result.failed == 0


def test_most_modules_have_examples():
    with_examples = [n for n in MODULES
                     if doctest.DocTestFinder().find(importlib.import_module(n))
                     and any(t.examples for t in doctest.DocTestFinder().find(importlib.import_module(n)))]
    assert len(with_examples) >= 40


# ---------------------------------------------------------- LANGUAGE.md
def test_language_tables_say_what_help_says():
    text = open(os.path.join(ROOT, "docs", "LANGUAGE.md"), encoding="utf-8").read()
    section = text[text.index("## 9. Builtins"):]
    rows = re.findall(r"^\| `([^`]*)` \| (.*) \|$", section, re.M)
    assert len(rows) > 200
    s = Session()

    def norm(t: str) -> str:
        return " ".join(t.replace("\\|", "|").split()).rstrip(".")

    stale = []
    for sig, desc in rows:
        name = re.match(r"[A-Za-z_]+", sig).group(0)
        if norm(desc) not in norm(s.help(name)):
            stale.append(name)
    assert stale == []


# ------------------------------------------------------------- edge lists
def test_a_missing_edge_list_file_is_an_error_not_an_edge(tmp_path):
    from braidlang.interchange import InterchangeError, read_edge_list
    # it used to read the name itself as the edge list "data/my - graph.txt"
    for name in (str(tmp_path / "data" / "my graph.txt"), "my graph.edgelist", str(tmp_path)):
        with pytest.raises(InterchangeError, match="cannot read the edge list"):
            read_edge_list(name)
    (tmp_path / "g.txt").write_text("a b\nb c\n")
    assert read_edge_list(str(tmp_path / "g.txt")).edges == (("a", "b"), ("b", "c"))
    assert read_edge_list("a b").edges == (("a", "b"),)  # one line of text is still text


# ------------------------------------------------------- ARCHITECTURE.md
def test_architecture_names_every_module_and_its_names_exist():
    text = open(os.path.join(ROOT, "docs", "ARCHITECTURE.md"), encoding="utf-8").read()
    missing_modules = [m for m in MODULES if m != "braidlang.language"  # the package
                       and m.rsplit(".", 1)[1] + ".py" not in text]
    assert missing_modules == []
    unknown = []
    for line in text.splitlines():
        row = re.match(r"\| `(\w+)\.py` \| (.*) \| \w+ \|$", line)
        if not row:
            continue
        mod = importlib.import_module("braidlang." + row.group(1))
        for name in re.findall(r"`([A-Za-z_]\w*)(?:\([^`]*\))?`", row.group(2)):
            if hasattr(mod, name) or name in ("planning", "loop_group", "method", "UD", "OD") \
                    or any(hasattr(getattr(mod, c), name) for c in dir(mod)):
                continue
            unknown.append(f"{row.group(1)}.{name}")
    assert unknown == []


# ------------------------------------------------- commands the docs show
def _shell_examples(path: str) -> list[tuple[str, str]]:
    """(command, shown output) of each ``    $ ...`` line of a page."""
    lines = open(path, encoding="utf-8").read().splitlines()
    out = []
    for i, line in enumerate(lines):
        if line.startswith("    $ "):
            shown = []
            for nxt in lines[i + 1:]:
                if not nxt.startswith("    ") or nxt.startswith("    $ "):
                    break
                shown.append(nxt[4:])
            out.append((line[6:], "\n".join(shown).rstrip()))
    return out


CLI_COMMANDS = [(c, o) for c, o in _shell_examples(os.path.join(ROOT, "docs", "CLI.md"))
                if "ci.brd" not in c]  # that one needs the script it describes


def test_cli_page_has_its_commands():
    assert len(CLI_COMMANDS) >= 4


@pytest.mark.parametrize("command, shown", CLI_COMMANDS, ids=[c[:40] for c, _ in CLI_COMMANDS])
def test_cli_page_commands_print_what_it_shows(command, shown, tmp_path):
    import subprocess
    import sys
    bindir = tmp_path / "bin"
    bindir.mkdir()
    (bindir / "braidlang").write_text(f"#!/bin/sh\nexec {sys.executable} -m braidlang \"$@\"\n")
    (bindir / "braidlang").chmod(0o755)
    env = dict(os.environ, PYTHONPATH=ROOT, PATH=f"{bindir}{os.pathsep}{os.environ['PATH']}")
    p = subprocess.run(command, shell=True, capture_output=True, text=True, cwd=tmp_path, env=env,
                       timeout=60)
    got = "\n".join(ln.rstrip() for ln in (p.stdout + p.stderr).splitlines()).rstrip()
    assert got == shown


def test_readme_first_session_and_python_snippet():
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    block = text[text.index("    brd> "):text.index("From Python:")]
    session = "\n".join(ln[4:] for ln in block.splitlines() if ln.startswith("    "))
    r = run_transcript_text(session + "\n", "README.md")
    assert r.passed and r.blocks == 4, r.diff
    code = text[text.index("    from braidlang import"):text.index("## What it does")]
    lines = [ln[4:] for ln in code.splitlines() if ln.startswith("    ")]
    *body, last = lines
    expr, shown = last.split("#")
    env: dict = {}
    exec("\n".join(body), env)
    assert repr(eval(expr, env)) == shown.strip()


def test_help_inputs_cost_no_steps(tmp_path):
    # a ?Name input runs nothing; it must not count the previous input's steps again
    (tmp_path / "h.tst").write_text("brd> x := 0;; for i in [1..300] do x := x + 1; od; x;\n300\n"
                                    + "brd> ?IdFunc\nIdFunc(x)\n\n    x itself.\n" * 3)
    assert Session(max_steps=1000).run(f'Test("{tmp_path / "h.tst"}");') is True


def test_draw_names_a_doubled_vertex_as_the_language_shows_configurations():
    s = Session()
    with pytest.raises(BraidlangError) as e:
        s.run('Draw(Triod(), ["1", "v", "1"], "never.svg");')
    # it showed the Python list ['1', 'v', '1']
    assert "two robots at one vertex: [1, v, 1] (two robots at 1)" in str(e.value)

"""Where a Ctrl-C or a time limit stops, and how a deep stack is shown (QA items 1, 2)."""
from __future__ import annotations

import contextlib
import io
import os
import signal
import subprocess
import sys
import time

import pytest

from braidlang.errors import BraidlangError
from braidlang.repl import OutputTracker, evaluate
from braidlang.session import Session

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SLOW = "BraidGroup(Grid(6,6), 4)"  # about a minute: any limit below stops it in library code


def slow_session(**options) -> Session:
    s = Session(**options)
    s.register("Slow", lambda *args: time.sleep(30))

    def boom(*args):
        raise KeyboardInterrupt
    s.register("Boom", boom)
    return s


def stop(s: Session, source: str, name: str = "u.brd") -> BraidlangError:
    with pytest.raises(BraidlangError) as e:
        s.run(source, name)
    return e.value


# --- the time limit ----------------------------------------------------------

def test_time_limit_while_the_stdlib_loads_in_the_statement_names_the_call():
    # Star's first use loads families.brd inside this statement: the error was
    # placed at the last line of that file
    err = stop(slow_session(max_seconds=0.3), "x := 1;;\nB := Slow(Star(3));")
    assert err.message == "time limit exceeded (0.3 s)"
    assert (err.file, err.line, err.column, err.end_column) == ("u.brd", 2, 6, 19)
    assert err.stack == []
    assert err.formatted().splitlines()[1:] == ["B := Slow(Star(3));", "     ^^^^^^^^^^^^^"]


def test_time_limit_names_the_call_not_the_start_of_the_statement():
    s = slow_session(max_seconds=0.3)
    s.run("T := Star(3);;")
    err = stop(s, "B := T;; B := Slow(T);")
    assert (err.line, err.column) == (1, 15)


def test_time_limit_inside_a_function_names_the_call_there_and_its_caller():
    s = slow_session(max_seconds=0.3)
    err = stop(s, "f := function(g)\n  return Slow(g);\nend;;\nf(Star(3));")
    assert (err.file, err.line, err.column) == ("u.brd", 2, 10)
    assert err.stack == ["called from f(...) at u.brd:4:1"]
    assert s.run("1 + 1;") == 2  # the session goes on


def test_time_limit_from_the_command_line(tmp_path):
    p = subprocess.run([sys.executable, "-m", "braidlang", "--max-seconds", "1", "-e",
                        f"B := {SLOW};"], capture_output=True, text=True, timeout=60,
                       env=dict(os.environ, PYTHONPATH=ROOT))
    assert p.returncode == 1
    assert p.stderr.splitlines() == ["-e:1:6: error: time limit exceeded (1.0 s)",
                                     f"B := {SLOW};", "     " + "^" * len(SLOW)]


# --- Ctrl-C -------------------------------------------------------------------

def test_ctrl_c_in_a_builtin_names_the_call():
    err = stop(slow_session(), "x := Boom(Star(3));")
    assert err.message == "interrupted"
    assert (err.file, err.line, err.column) == ("u.brd", 1, 6)


def test_ctrl_c_in_evaluator_code_names_the_place_in_the_function_body():
    """SIGINT lands between ticks in the evaluator's own code (no builtin runs)."""
    s = Session()

    def handler(signum, frame):
        raise KeyboardInterrupt
    old = signal.signal(signal.SIGALRM, handler)
    try:
        signal.setitimer(signal.ITIMER_REAL, 0.3)
        err = stop(s, "f := function() local i; i := 0; while true do i := i + 1; od; end;;\nf();")
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, old)
    assert err.message == "interrupted"
    assert err.line == 1 and 34 <= err.column < 63  # in the while loop, not at "f();"
    assert err.stack == ["called from f(...) at u.brd:2:1"]


def test_ctrl_c_in_the_repl_names_the_call_and_keeps_the_session():
    s = slow_session()
    out = OutputTracker(io.StringIO())
    assert evaluate(s, "y := 2;; f := function() return Boom(Star(3)); end;;", out)
    assert not evaluate(s, "f();", out)
    assert out.stream.getvalue().splitlines() == [
        "<stdin>:1:33: error: interrupted",
        "y := 2;; f := function() return Boom(Star(3)); end;;",
        " " * 32 + "^" * 13,
        "called from f(...) at <stdin>:1:1"]
    assert s.run("y;") == 2


def test_sigint_in_a_script_names_the_call(tmp_path):
    path = tmp_path / "slow.brd"
    path.write_text(f'Print("started\\n");\nB := {SLOW};\n')
    proc = subprocess.Popen([sys.executable, "-m", "braidlang", str(path)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=dict(os.environ, PYTHONPATH=ROOT))
    assert proc.stdout.readline() == "started\n"
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    assert proc.returncode == 130
    assert err.splitlines()[0] == f"{path}:2:6: error: interrupted"
    assert "Traceback" not in err and "families.brd" not in err


# --- the recursion trap's stack ----------------------------------------------------

def test_recursion_trap_shows_the_first_and_last_frames():
    err = stop(Session(), "f := function(n) return f(n+1); end; f(1);", "r.brd")
    assert err.message.startswith("recursion depth trap")
    assert len(err.stack) == 2000  # all kept for programs; the text shortens them
    lines = err.formatted().splitlines()
    assert len(lines) == 3 + 5 + 1 + 5
    assert lines[3:8] == ["called from f(...) at r.brd:1:25"] * 5
    assert lines[8] == "... 1990 more calls ..."
    assert lines[-1] == "called from f(...) at r.brd:1:38"


def test_a_short_stack_is_shown_whole():
    from braidlang.errors import shown_stack
    frames = [f"called from f{i}(...) at a.brd:{i}:1" for i in range(11)]
    assert shown_stack(frames) == frames
    assert shown_stack(frames + ["x"]) == frames[:5] + ["... 2 more calls ..."] + (frames + ["x"])[-5:]


# --- files stopped part way ---------------------------------------------------

def test_time_limit_in_a_read_file_names_its_line():
    # stopped in the evaluator's own code at the file's top level, not in a call
    s = slow_session(max_seconds=0.3)
    with _tmp_file("x := 1;;\ny := 0;; while true do y := y + 1; od;\n") as path:
        err = stop(s, f'Read("{path}");')
    assert err.message == "time limit exceeded (0.3 s)"
    assert (err.file, err.line) == (path, 2) and err.column >= 10
    assert err.stack == [f'called from Read("{path}") at u.brd:1:1']
    assert s.run("x;") == 1  # what the file did before the stop is kept


def test_a_stdlib_file_stopped_while_it_loads_loads_again():
    # Star's first use loads families.brd; stopped before Grid's definition, the
    # file must not count as loaded (Grid was then unbound for the whole session)
    s = Session()
    tick, fired = s.interp.tick, []

    def stop_in_the_middle(node):
        if not fired and node.span.file.endswith("families.brd") and node.span.line >= 100:
            fired.append(node.span.line)
            raise KeyboardInterrupt
        return tick(node)
    s.interp.tick = stop_in_the_middle
    err = stop(s, "T := Star(3);")
    assert fired and err.message == "interrupted" and err.file == "u.brd"
    s.run("G := Grid(2, 3);;")
    assert s["G"].num_vertices == 6


@contextlib.contextmanager
def _tmp_file(text: str):
    import tempfile
    fd, path = tempfile.mkstemp(suffix=".brd")
    try:
        with os.fdopen(fd, "w") as f:
            f.write(text)
        yield path
    finally:
        os.unlink(path)

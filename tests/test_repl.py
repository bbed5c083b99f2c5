"""The REPL: one entry's output, the pipe mode, prompt-toolkit through pipe input, a real pty."""
from __future__ import annotations

import contextlib
import io
import os
import sys
import threading
import time

import pytest
from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document
from prompt_toolkit.input import create_pipe_input
from prompt_toolkit.output import DummyOutput

from braidlang.repl import (OutputTracker, evaluate, history_path, is_quit, make_completer,
                            run_pipe, run_repl, statements)
from braidlang.session import Session

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CACHE = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")


def fresh():
    out = OutputTracker(io.StringIO())
    return Session(out=out), out


def shown(source: str) -> str:
    s, out = fresh()
    evaluate(s, source, out)
    return out.stream.getvalue()


# --- one entry ---------------------------------------------------------------

def test_semicolon_shows_double_semicolon_hides():
    assert shown("1 + 1;") == "2\n"
    assert shown("1 + 1;;") == ""
    assert shown("x := 3;; x^2; x + 1;") == "9\n4\n"


def test_print_adds_no_newline_but_the_next_output_starts_a_line():
    assert shown('Print("a");') == "a"
    assert shown('Print("a"); 5;') == "a\n5\n"
    assert shown('Print("a\\n"); 5;') == "a\n5\n"


def test_print_and_views_in_statement_order():
    assert shown('Print("a\\n"); 5; Print("b\\n"); 6;') == "a\n5\nb\n6\n"
    assert shown('5; Print("a\\n");') == "5\na\n"
    assert shown('5;; Print("a\\n");;') == "a\n"
    assert shown('for i in [1..2] do Print(i, "\\n"); od; 3;\nPrint("x");') == "1\n2\n3\nx"


def test_error_in_a_later_statement_shows_the_whole_line():
    s, out = fresh()
    assert not evaluate(s, "a := 1; b := a + nope_xyz; c := 3;", out)
    lines = out.stream.getvalue().splitlines()
    assert lines[0] == "1"
    assert lines[1].startswith("<stdin>:1:18: error:")
    assert lines[2] == "a := 1; b := a + nope_xyz; c := 3;"
    assert lines[3] == " " * 17 + "^" * len("nope_xyz")
    assert "c" not in s.names()  # statements after the error did not run


def test_error_prints_formatted_message_and_keeps_state():
    s, out = fresh()
    assert evaluate(s, "x := 41;;", out)
    assert not evaluate(s, "x + undefined_name_xyz;", out)
    text = out.stream.getvalue()
    head, src, caret = text.splitlines()[:3]
    assert head.startswith("<stdin>:1:5: error:") and "undefined_name_xyz" in head
    assert src == "x + undefined_name_xyz;" and caret.strip().startswith("^")
    assert caret.index("^") == 4
    out.stream.seek(0); out.stream.truncate()
    assert evaluate(s, "x + 1;", out) and out.stream.getvalue() == "42\n"


def test_errors_can_go_to_a_separate_stream():
    s, out = fresh()
    err = OutputTracker(io.StringIO())
    assert not evaluate(s, "1; undefined_name_xyz;", out, err)
    assert out.stream.getvalue() == "1\n"
    assert err.stream.getvalue().startswith("<stdin>:1:4: error:")


def test_syntax_error_position():
    s, out = fresh()
    assert not evaluate(s, "x := (1 + ;", out)
    first = out.stream.getvalue().splitlines()[0]
    assert first.startswith("<stdin>:1:") and ": error:" in first


def test_last_is_previous_value():
    s, out = fresh()
    evaluate(s, "6 * 7;", out)
    evaluate(s, "last + 1;", out)
    assert out.stream.getvalue() == "42\n43\n"


def test_help_entry():
    s, out = fresh()
    assert evaluate(s, "?Length", out)
    assert out.stream.getvalue() == s.help("Length").rstrip("\n") + "\n"
    assert "Length" in out.stream.getvalue()


def test_question_mark_alone_explains_the_repl():
    text = shown("?")
    assert text.startswith("braidlang REPL\n") and "Ctrl-C" in text and "?Name" in text
    # and the example it suggests works
    s, out = fresh()
    assert evaluate(s, "T := Star(3);;  B := BraidGroup(T, 2);;", out) and out.stream.getvalue() == ""


def test_quit_words():
    assert is_quit("quit;") and is_quit("  QUIT;\n") and not is_quit("quit := 1;")


def test_statements_grouping():
    s, _ = fresh()
    lines = ["x := 1;\n", "\n", "if x = 1 then\n", "  y := 2;\n", "fi;\n", "z := [1,\n", "2];"]
    assert list(statements(lines, s)) == [
        (1, "x := 1;\n"), (3, "if x = 1 then\n  y := 2;\nfi;\n"), (6, "z := [1,\n2];\n")]
    assert list(statements(["x := (1 +\n"], s)) == [(1, "x := (1 +")]


# --- pipe mode ---------------------------------------------------------------

def run_piped(text: str):
    out, err = OutputTracker(io.StringIO()), OutputTracker(io.StringIO())
    status = run_pipe(Session(out=out), io.StringIO(text), out, err)
    return status, out.stream.getvalue(), err.stream.getvalue()


def test_pipe_mode_like_gap_reading_a_file():
    text = "x := 2;\ny := x *\n  21;;\ny;\nPrint(\"p\");\n\n# comment\nL := [1..3];\n"
    status, out, err = run_piped(text)
    assert status == 0 and err == ""
    assert out == "2\n42\np\n" + shown("[1..3];")


def test_pipe_mode_error_has_line_of_whole_input_and_continues():
    status, out, err = run_piped("a := 1;;\n\nb := a + nope_xyz;\nc := a + 1;\n")
    assert status == 1
    assert err.startswith("<stdin>:3:10: error:")
    assert err.splitlines()[1] == "b := a + nope_xyz;"
    assert out == "2\n"


def test_pipe_mode_quit_and_unfinished_input():
    status, out, _ = run_piped("1;\nquit;\n2;\n")
    assert (status, out) == (0, "1\n")
    status, out, err = run_piped("1;\nx := (1 +\n")
    assert status == 1 and out == "1\n"
    assert err.startswith("<stdin>:2:10: error:") and err.splitlines()[1] == "x := (1 +"


# --- prompt-toolkit REPL ---------------------------------------------------------

def drive(keys, tmp_path, session=None) -> tuple[int, str]:
    """Type ``keys`` into the REPL; a list of strings is typed piece by piece with pauses
    (completion runs asynchronously and must see the Tab before the next keys)."""
    out = OutputTracker(io.StringIO())
    session = session or Session(out=out)
    pieces = [keys] if isinstance(keys, str) else list(keys)

    def typist(inp):
        for piece in pieces:
            inp.send_text(piece)
            time.sleep(0.3)

    with create_pipe_input() as inp:
        t = threading.Thread(target=typist, args=(inp,), daemon=True)
        t.start()
        status = run_repl(session, input=inp, output=DummyOutput(), out=out,
                          history=str(tmp_path / "history"), banner=False)
        t.join()
    return status, out.stream.getvalue()


def test_repl_continuation_errors_last_and_quit(tmp_path):
    keys = ("x := \r 40 +\r 1;\r"        # continued over three lines
            "x + nope_xyz;\r"            # an error
            "x + 1;\r"                   # state kept
            "last * 2;\r"
            "quit;\r"
            "99;\r")                     # never read
    status, out = drive(keys, tmp_path)
    lines = out.splitlines()
    assert status == 0
    assert lines[0] == "41"
    assert lines[1].startswith("<stdin>:1:5: error:")
    assert lines[-2:] == ["42", "84"]
    assert "99" not in out


def test_repl_ctrl_d_leaves_and_ctrl_c_clears_line(tmp_path):
    status, out = drive("1 + \x03" "2;\r\x04", tmp_path)
    assert status == 0 and out == "2\n"


def test_ctrl_c_just_after_enter_interrupts_the_entry(tmp_path, monkeypatch):
    # a SIGINT between Enter and the start of the evaluation (prompt-toolkit
    # has given the terminal back) used to reach prompt-toolkit's handler of
    # an application that had finished: lost, and the entry ran on.  Here it
    # arrives right as Enter accepts the entry; the entry must not run.
    import signal
    from braidlang import repl

    first = [True]
    accepted = repl._PromptInterrupts.accepted

    def accepted_then_sigint(self):
        accepted(self)
        if first[0]:
            first[0] = False
            os.kill(os.getpid(), signal.SIGINT)

    monkeypatch.setattr(repl._PromptInterrupts, "accepted", accepted_then_sigint)
    status, out = drive("x := 5;\rIsBound(x);\r1 + 1;\r\x04", tmp_path)
    assert status == 0
    assert out.splitlines() == ["interrupted", "false", "2"]


def test_sigint_guard_acts_only_after_enter():
    import signal
    from braidlang.repl import _PromptInterrupts
    g = _PromptInterrupts()
    with g:
        os.kill(os.getpid(), signal.SIGINT)  # before Enter: nothing to stop
        assert not g.pending
        g.accepted()
        os.kill(os.getpid(), signal.SIGINT)
        assert g.pending
    with g:  # a new prompt starts clean
        assert not g.pending
    with pytest.raises(KeyboardInterrupt):  # outside the prompt: as usual
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(1)


def test_repl_help_and_history_file(tmp_path):
    s = Session(out=OutputTracker(io.StringIO()))
    status, out = drive("?Length\rx := [1,\r2];;\r\x04", tmp_path)
    assert out == s.help("Length").rstrip("\n") + "\n"
    hist = (tmp_path / "history").read_text()
    assert "+?Length" in hist and "+x := [1,\n+2];;" in hist  # a whole entry per item


def test_repl_survives_an_unwritable_history(tmp_path):
    out = OutputTracker(io.StringIO())
    with create_pipe_input() as inp:
        inp.send_text("1 + 1;\r\x04")
        status = run_repl(Session(out=out), input=inp, output=DummyOutput(), out=out,
                          history=str(tmp_path / "no" / "such" / "dir" / "h"), banner=False)
    assert (status, out.stream.getvalue()) == (0, "2\n")


def test_repl_tab_completion(tmp_path):
    keys = ["mylongname_q := 5;;\rmylongn\t", ";\r\x04"]
    status, out = drive(keys, tmp_path)
    assert out == "5\n"


def completions(session, text: str) -> list[str]:
    c = make_completer(session)
    return [x.text for x in c.get_completions(Document(text), CompleteEvent(completion_requested=True))]


def test_completer_names_builtins_keywords_vertices():
    s, out = fresh()
    evaluate(s, "alpha_one := 1;; alpha_two := 2;;", out)
    assert completions(s, "x := alpha_") == ["alpha_one", "alpha_two"]
    assert "BraidGroup" in completions(s, "Braid")
    assert "repeat" in completions(s, "rep")
    evaluate(s, 'G := Graph(["hub", "hat", "b"], [["hub", "hat"], ["hat", "b"]]);;', out)
    assert set(completions(s, 'AddEdge(G, "h')) == {"hub", "hat"}
    assert "hub" in completions(s, "h")
    assert "Length" not in completions(s, 'Print("Len')  # in a string: vertex names only


def test_history_path_honours_environment(monkeypatch, tmp_path):
    monkeypatch.setenv("BRAIDLANG_HISTORY", str(tmp_path / "h"))
    assert history_path() == str(tmp_path / "h")
    monkeypatch.delenv("BRAIDLANG_HISTORY")
    monkeypatch.setenv("HOME", str(tmp_path))
    assert history_path() == str(tmp_path / ".braidlang_history")


# --- a real terminal -----------------------------------------------------------

PTY_PROMPT = "brd>"  # on a terminal prompt-toolkit draws the space as a cursor move


class Terminal:
    """The REPL on a real pseudo-terminal (no pexpect needed): type keys, wait for output.

    It answers prompt-toolkit's cursor position requests as a terminal does.
    """

    def __init__(self, argv: list[str], env: dict, cwd: str, rows: int = 24, cols: int = 100):
        import fcntl
        import pty
        import struct
        import termios
        self.pid, self.fd = pty.fork()
        if self.pid == 0:  # the child: the pty is its controlling terminal
            try:
                os.chdir(cwd)
                os.execve(argv[0], argv, env)
            finally:
                os._exit(127)
        fcntl.ioctl(self.fd, termios.TIOCSWINSZ, struct.pack("HHHH", rows, cols, 0, 0))
        self.seen = ""
        self.pos = 0  # expect() searches from here on

    def send(self, keys: str) -> None:
        os.write(self.fd, keys.encode())

    def _read(self, timeout: float) -> bool:
        import select
        ready, _, _ = select.select([self.fd], [], [], timeout)
        if not ready:
            return True
        try:
            chunk = os.read(self.fd, 4096).decode("utf-8", "replace")
        except OSError:  # EIO: the child has gone
            return False
        if not chunk:
            return False
        if "\x1b[6n" in chunk:
            os.write(self.fd, b"\x1b[1;1R")
        self.seen += chunk
        return True

    def expect(self, pattern: str, timeout: float = 30) -> str:
        import re
        rx = re.compile(pattern)
        deadline = time.monotonic() + timeout
        while True:
            m = rx.search(self.seen, self.pos)
            if m:
                self.pos = m.end()
                return m.group(0)
            left = deadline - time.monotonic()
            if left <= 0 or not self._read(min(left, 0.5)):
                raise AssertionError(f"{pattern!r} not seen; got {self.seen[self.pos:][-500:]!r}")

    def expect_exact(self, text: str, timeout: float = 30) -> None:
        import re
        self.expect(re.escape(text), timeout)

    def wait(self, timeout: float = 30) -> int:
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            self._read(0.1)
            pid, status = os.waitpid(self.pid, os.WNOHANG)
            if pid:
                os.close(self.fd)
                return os.waitstatus_to_exitcode(status)
        os.kill(self.pid, 9)
        os.waitpid(self.pid, 0)
        os.close(self.fd)
        raise AssertionError("the REPL did not exit")


@contextlib.contextmanager
def repl_terminal(tmp_path):
    """braidlang's REPL on a pseudo-terminal (a fresh home, no history
    variable), killed if the test fails while driving it."""
    env = dict(os.environ, HOME=str(tmp_path), PYTHONPATH=ROOT, TERM="xterm", XDG_CACHE_HOME=CACHE)
    env.pop("BRAIDLANG_HISTORY", None)
    env.pop("PROMPT_TOOLKIT_NO_CPR", None)
    term = Terminal([sys.executable, "-m", "braidlang"], env, str(tmp_path))
    try:
        yield term
    except BaseException:
        try:
            os.kill(term.pid, 9)
        except OSError:
            pass
        raise


def test_repl_on_a_pseudo_terminal(tmp_path):
    with repl_terminal(tmp_path) as term:
        term.expect_exact(PTY_PROMPT)
        term.send("y := 6 *\r")
        term.expect_exact(">")
        term.send("7;\r")
        term.expect(r"(?<![0-9])42\r\n")
        term.expect_exact(PTY_PROMPT)
        # Ctrl-C stops a running computation and keeps the session
        term.send("while true do od;\r")
        # echoed, highlighted: keywords get a colour of their own
        term.expect(r"\x1b\[[0-9;]*m" + "od" + r"(\x1b\[[0-9;]*m)+;")
        time.sleep(0.5)
        term.send("\x03")
        term.expect_exact("interrupted")
        term.expect_exact(PTY_PROMPT)
        term.send("y + 1;\r")
        term.expect(r"(?<![0-9])43\r\n")
        term.expect_exact(PTY_PROMPT)
        # Tab completes a name in scope
        term.send("yy_long := 5;\r")
        term.expect(r"(?<![0-9])5\r\n")  # past the echo: "ong" below can only be the completion
        term.expect_exact(PTY_PROMPT)
        term.send("yy_l\t")
        term.expect_exact("ong")
        term.send(" + 1;\r")
        term.expect(r"(?<![0-9])6\r\n")
        term.expect_exact(PTY_PROMPT)
        term.send("\x04")  # Ctrl-D
        status = term.wait()
    assert status == 0
    assert "CPR" not in term.seen  # the terminal answered: no warning
    hist = (tmp_path / ".braidlang_history").read_text()
    assert "+y := 6 *\n+7;" in hist and "+yy_long + 1;" in hist


def test_ctrl_c_on_a_terminal_names_the_call_that_was_running(tmp_path):
    # the stdlib (Grid) loads inside this entry: the error was placed in families.brd
    with repl_terminal(tmp_path) as term:
        term.expect_exact(PTY_PROMPT)
        term.send("B := BraidGroup(Grid(6,6), 4);\r")
        term.expect_exact("4")
        time.sleep(1.0)
        term.send("\x03")
        term.expect(r":1:6: error: interrupted")
        term.expect_exact(PTY_PROMPT)
        assert "families.brd" not in term.seen
        term.send("\x04")
        status = term.wait()
    assert status == 0


# --- properties ------------------------------------------------------------------

from hypothesis import given, settings, strategies as st  # noqa: E402

_tokens = st.sampled_from(["x", ":=", "1", ";", ";;", "if", "then", "fi", "(", ")", "[", "]",
                           '"a', '"', "#", "\n", "function", "end", "od", "do", "for", "in",
                           "+", "^", "..", "rec", "?", "quit", "->", ",", "graph", "segment"])


@settings(max_examples=60, deadline=None)
@given(st.lists(_tokens, max_size=40).map(" ".join))
def test_pipe_mode_never_shows_a_traceback(text):
    out, err = OutputTracker(io.StringIO()), OutputTracker(io.StringIO())
    status = run_pipe(Session(out=out, max_steps=10_000), io.StringIO(text), out, err)
    assert status in (0, 1)
    shown_err = err.stream.getvalue()
    assert "Traceback" not in shown_err and "internal error" not in shown_err
    for line in shown_err.splitlines():
        if ": error:" in line:
            assert line.startswith("<stdin>:")
    assert (status == 1) == (": error:" in shown_err)

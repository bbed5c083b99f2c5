"""REPL walkthrough 9: what a new user meets at the prompt.

Highlighting of every keyword (and of step words used as names), completion of
keywords and record components, help for every keyword, the pipe mode on input
that is not UTF-8 (or starts with a byte order mark), progress bars that leave
no ``^C`` behind and fit the terminal they are drawn on.
"""
from __future__ import annotations

import io
import os
import subprocess
import sys

import pytest
from prompt_toolkit.completion import CompleteEvent
from prompt_toolkit.document import Document
from pygments.token import Generic, Keyword, Name, Operator

from braidlang import progress as progress_mod
from braidlang.lexer import ALL_WORDS, BraidlangLexer
from braidlang.progress import Progress
from braidlang.repl import OutputTracker, evaluate, help_text, make_completer, run_pipe
from braidlang.session import Session

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def tokens(text: str) -> list:
    return [(t, v) for t, v in BraidlangLexer().get_tokens(text) if v.strip()]


def completions(session, text: str) -> list[str]:
    c = make_completer(session)
    return [x.text for x in c.get_completions(Document(text), CompleteEvent(completion_requested=True))]


# --- highlighting -------------------------------------------------------------

def test_quit_and_add_vertex_are_keywords():
    assert tokens("quit;")[0] == (Keyword, "quit")  # was a variable's colour
    assert (Keyword, "vertex") in tokens("G := graph add vertex v; end;")


def test_rest_parameter_dots_are_one_operator():
    toks = tokens("f := function(a, b...) return b; end;")
    assert (Operator, "...") in toks and (Operator, "..") not in toks


def test_step_words_used_as_names_are_names():
    # segment, edge, cycle, ... are not reserved: outside a graph block they are variables
    toks = tokens("for edge in Edges(G) do Print(edge); od; cycle := 3; if add then fi;")
    assert (Name.Variable, "edge") in toks and (Keyword, "edge") not in toks
    assert (Name.Variable, "cycle") in toks and (Name.Variable, "add") in toks
    # inside a block they are still keywords, vertex names of every kind after them
    block = tokens('G := graph segment 1 - "x y"; close cycle 1 - "x y"; add edge a - b; end;')
    assert [v for t, v in block if t is Keyword] == ["graph", "segment", "close", "cycle", "add",
                                                      "edge", "end"]


def test_help_request_after_blanks_is_highlighted_as_help():
    assert tokens("  ?Size") == [(Generic.Prompt, "?Size")]


# --- completion ---------------------------------------------------------------

def test_keywords_quit_and_vertex_complete():
    s = Session()
    assert completions(s, "qui") == ["quit"]
    assert completions(s, "vert") == ["vertex"]


def test_completion_after_a_dot_offers_the_record_components():
    s = Session()
    s.run("r := rec(alpha := 1, beta := rec(gamma := 2)); n := 4;")
    assert completions(s, "r.") == ["alpha", "beta"]  # was every builtin and keyword
    assert completions(s, "Print(r.be") == ["beta"]
    assert completions(s, "r.beta.") == ["gamma"]
    assert completions(s, "n.") == []  # not a record: no component names to offer
    assert completions(s, "[1..n") == ["n", "not"]  # a range, not a component


# --- help ---------------------------------------------------------------------

def test_every_keyword_has_help():
    s = Session()
    missing = [w for w in ALL_WORDS if help_text(s, "?" + w).startswith("no help")]
    assert missing == []  # CLI.md: ?Name documents a keyword (fi, od, segment had none)
    assert help_text(s, "?fi") == help_text(s, "?if")
    assert help_text(s, "?segment") == help_text(s, "?graph")
    assert help_text(s, "?QUIT") == help_text(s, "?quit")
    assert help_text(s, "?-infinity") == help_text(s, "?infinity")
    assert "-7 mod 3 = 2" in help_text(s, "?mod")


def test_a_step_word_bound_as_a_variable_shows_the_variable():
    s = Session()
    s.run("edge := 3;")
    assert help_text(s, "?edge") == "edge = 3"


def test_double_question_mark_is_gaps_spelling_of_help():
    s = Session()
    assert help_text(s, "??Size") == help_text(s, "?Size")  # was "no help for '?Size'"
    assert help_text(s, "??") == help_text(s, "?")
    out = OutputTracker(io.StringIO())
    assert evaluate(s, "??IsAbelian", out)
    assert out.stream.getvalue().startswith("IsAbelian(")


# --- pipe mode: input that is not UTF-8 ------------------------------------------

def _pipe(data: bytes) -> tuple[int, str, str]:
    out, err = OutputTracker(io.StringIO()), OutputTracker(io.StringIO())
    stdin = io.TextIOWrapper(io.BytesIO(data), encoding="utf-8")  # strict, as in en_US.UTF-8
    status = run_pipe(Session(out=out), stdin, out, err)
    return status, out.stream.getvalue(), err.stream.getvalue()


def test_pipe_mode_names_the_line_that_is_not_utf8():
    status, out, err = _pipe(b'x := 1;\ny := 2;;\ns := "caf\xe9";\nx + y;\n')
    assert status == 1
    assert out == "1\n"  # the lines before it ran
    assert err == ("<stdin>:3:10: error: the input is not UTF-8 text (byte 0xe9); "
                   "the lines from here on were not read\n"
                   's := "caf\ufffd";\n'
                   "         ^\n")


def test_pipe_mode_does_not_run_the_entry_cut_short():
    status, out, err = _pipe(b'x := 1;\nf := function()\n"\xff";\nend;;\n')
    assert status == 1 and out == "1\n"
    assert "end of input" not in err and err.startswith("<stdin>:3:2: error: the input is not UTF-8")


def test_pipe_mode_drops_a_byte_order_mark():
    status, out, err = _pipe(b"\xef\xbb\xbfx := 1;\nx + 1;\n")
    assert (status, out, err) == (0, "1\n2\n", "")  # was "unexpected character '\ufeff'"


def test_braidlang_reading_bad_bytes_from_a_pipe_shows_no_traceback():
    env = dict(os.environ, PYTHONPATH=ROOT, PYTHONIOENCODING="utf-8:strict")
    p = subprocess.run([sys.executable, "-m", "braidlang"], input=b'x := 1;\n"\xff";\n2;\n',
                       capture_output=True, env=env, timeout=60)
    err = p.stderr.decode()
    assert "Traceback" not in err and "UnicodeDecodeError" not in err
    assert p.returncode == 1 and p.stdout.decode() == "1\n"
    assert err.startswith("<stdin>:2:2: error: the input is not UTF-8 text (byte 0xff)")


# --- progress bars --------------------------------------------------------------

class FakeTTY(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_clearing_a_bar_blanks_the_whole_terminal_line(monkeypatch):
    # a Ctrl-C echoes "^C" after the bar: blanking only the bar left it in front of
    # the REPL's "error: interrupted" line
    monkeypatch.setattr(progress_mod, "_columns", lambda stream: 50)
    s = FakeTTY()
    with pytest.raises(KeyboardInterrupt):
        with Progress("long", total=10, stream=s, delay=0, rate=1e9) as p:
            p.advance(3)
            raise KeyboardInterrupt
    blank = s.getvalue().rsplit("\r", 2)[-2]
    assert blank == " " * 49


def test_bar_width_is_that_of_the_stream_it_is_drawn_on(monkeypatch):
    monkeypatch.setattr(os, "get_terminal_size", lambda fd=None: os.terminal_size((30, 24)))

    class TTYWithFd(FakeTTY):
        def fileno(self) -> int:
            return 2

    assert progress_mod._columns(TTYWithFd()) == 30
    assert progress_mod._columns(FakeTTY()) > 0  # no file descriptor: the fallback


def test_a_narrow_bar_keeps_its_count():
    p = Progress("simplifying", enabled=False)
    p.message = "shortening relators: 43 generators, 1726 relators"
    p.done = 1234
    line = p.text(columns=40)
    assert len(line) <= 39 and " 1234 " in line and line.startswith("simplifying (")


# --- pipe mode: the reader of standard output goes away -------------------------

class ClosedPipe(io.StringIO):
    def write(self, s: str) -> int:
        raise BrokenPipeError(32, "Broken pipe")

    def flush(self) -> None:
        raise BrokenPipeError(32, "Broken pipe")


def test_evaluate_stops_when_the_output_has_gone():
    out, err = OutputTracker(ClosedPipe()), OutputTracker(io.StringIO())
    s = Session(out=out)
    for entry in ("1;", 'Print("a\\n");'):  # a View text, a Print
        with pytest.raises(BrokenPipeError):
            evaluate(s, entry, out, err)
    assert err.stream.getvalue() == ""  # was an internal error with a traceback per entry


def test_braidlang_reading_a_file_into_head_stops_quietly(tmp_path):
    # more output than a pipe holds, so the writer meets the closed pipe
    script = tmp_path / "many.brd"
    script.write_text("".join(f'Print({i}, " {"x" * 100}\\n");\n{i};\n' for i in range(3000)))
    env = dict(os.environ, PYTHONPATH=ROOT)
    with open(script) as stdin:
        p = subprocess.Popen([sys.executable, "-m", "braidlang"], stdin=stdin, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, env=env)
        assert p.stdout.readline().startswith(b"0 x")
        p.stdout.close()  # as `head -1` does
        err = p.stderr.read().decode()
        status = p.wait(timeout=60)
    assert status == 1
    assert err == ""  # was one error, or a traceback, for each of the 6000 entries


def test_pipe_mode_with_standard_input_closed(monkeypatch):
    # `braidlang <&-`: sys.stdin is None; repl.main asked it isatty() and crashed
    from braidlang import repl
    monkeypatch.setattr(sys, "stdin", None)
    out = OutputTracker(io.StringIO())
    assert repl.run_pipe(Session(out=out), out=out) == 0 and out.stream.getvalue() == ""


# --- the REPL with standard output redirected ----------------------------------------

def _pty_run(argv: list[str], env: dict, cwd: str):
    """Fork ``argv`` on a pseudo-terminal; returns (pid, fd)."""
    import pty
    pid, fd = pty.fork()
    if pid == 0:
        try:
            os.chdir(cwd)
            os.execve(argv[0], argv, env)
        finally:
            os._exit(127)
    return pid, fd


def _read_until(fd: int, pred, timeout: float = 30) -> str:
    import select
    import time
    seen, deadline = "", time.monotonic() + timeout
    while not pred(seen) and time.monotonic() < deadline:
        ready, _, _ = select.select([fd], [], [], 0.2)
        if ready:
            try:
                chunk = os.read(fd, 4096)
            except OSError:
                break
            if not chunk:
                break
            seen += chunk.decode("utf-8", "replace")
    return seen


def test_repl_with_stdout_redirected_draws_its_prompt_on_the_terminal(tmp_path):
    # `braidlang > log` (or `| tee log`): the prompt went into the log as plain text
    # and the terminal showed nothing to type at
    import time
    log = tmp_path / "log.txt"
    env = dict(os.environ, HOME=str(tmp_path), PYTHONPATH=ROOT, TERM="xterm", PROMPT_TOOLKIT_NO_CPR="1")
    env.pop("BRAIDLANG_HISTORY", None)
    argv = ["/bin/sh", "-c", f'exec "{sys.executable}" -m braidlang > "{log}"']
    pid, fd = _pty_run(argv, env, str(tmp_path))
    try:
        seen = _read_until(fd, lambda s: "brd>" in s)
        assert "brd>" in seen
        os.write(fd, b"x := 6 * 7;\r")
        deadline = time.monotonic() + 30
        while "42" not in log.read_text() and time.monotonic() < deadline:
            _read_until(fd, lambda s: False, timeout=0.2)
        os.write(fd, b"quit;\r")
        _read_until(fd, lambda s: False, timeout=2)
        _, status = os.waitpid(pid, 0)
    except BaseException:
        os.kill(pid, 9)
        os.waitpid(pid, 0)
        raise
    finally:
        os.close(fd)
    assert os.waitstatus_to_exitcode(status) == 0
    text = log.read_text()
    assert "42\n" in text and "brd>" not in text  # the results only, no prompts


# --- entries that grow line by line are parsed once ----------------------------------

from hypothesis import given, settings, strategies as st  # noqa: E402

from braidlang.repl import EntryScanner, is_entry_complete, statements  # noqa: E402

_parts = st.sampled_from(["x", ":=", "1", ";", ";;", "if", "then", "else", "fi", "for", "in", "do",
                          "od", "while", "repeat", "until", "function", "(", ")", "end", "local",
                          "return", "[", "]", ",", "rec", "graph", "segment", "add", "edge", "-",
                          '"a"', '"b', "#c", "r.do", "->", "{", "}", "..", "+", "quit", "\n", "\n"])


@settings(max_examples=300, deadline=None)
@given(st.lists(_parts, max_size=40).map(" ".join))
def test_scanner_agrees_with_the_parser_line_by_line(text):
    s = Session()
    sc = EntryScanner()
    lines = text.splitlines(keepends=True)
    for k in range(1, len(lines) + 1):
        prefix = "".join(lines[:k])
        assert is_entry_complete(s, prefix, sc) == is_entry_complete(s, prefix), prefix


def test_a_long_function_read_from_standard_input_is_parsed_once():
    # `braidlang < file` with a 1000-line function took 32 s (each line re-parsed the entry)
    import time
    body = "".join(f"  x := x + {i};\n" for i in range(1000))
    src = "f := function()\n  local x;\n  x := 0;\n" + body + "  return x;\nend;;\nf();\n"
    t = time.monotonic()
    out, err = OutputTracker(io.StringIO()), OutputTracker(io.StringIO())
    assert run_pipe(Session(out=out), io.StringIO(src), out, err) == 0
    assert out.stream.getvalue() == "499500\n" and err.stream.getvalue() == ""
    assert time.monotonic() - t < 8  # about 0.5 s; 32 s before
    assert [first for first, _ in statements(io.StringIO(src), Session())] == [1, 1006]


def test_repl_enter_extends_the_scanned_entry():
    s, sc = Session(), EntryScanner()
    assert not is_entry_complete(s, "if true then", sc)          # Enter: a '\n' is inserted
    assert not is_entry_complete(s, "if true then\n  x := 1;", sc)
    assert is_entry_complete(s, "if true then\n  x := 1;\nfi;", sc)
    # an edit in the middle (the text no longer extends the last one) starts again
    assert not is_entry_complete(s, "if true then\n  x := 1;", sc)
    assert not is_entry_complete(s, "if false then\n  x := 1;", sc)
    assert is_entry_complete(s, "if true then\n  x := 1;fi;", sc)


# ---- follow-ups outside the REPL module (command line, session)
def test_script_files_with_a_byte_order_mark(tmp_path):
    import subprocess
    import sys
    f = tmp_path / "bom.brd"
    f.write_bytes(b'\xef\xbb\xbfx := 3;; Print(x, "\\n");\n')
    for args in ([str(f)], ["-e", f'Read("{f}");']):
        r = subprocess.run([sys.executable, "-m", "braidlang", *args], capture_output=True, text=True)
        assert (r.returncode, r.stdout, r.stderr) == (0, "3\n", ""), args


def test_interactive_after_a_failing_script_keeps_the_failure():
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-m", "braidlang", "-i", "-e", "1/0;"],
                       stdin=subprocess.DEVNULL, capture_output=True, text=True)
    assert r.returncode == 1 and "division by zero" in r.stderr


def test_closed_stdin_is_no_input():
    import subprocess
    import sys
    r = subprocess.run([sys.executable, "-m", "braidlang"], stdin=subprocess.DEVNULL,
                       capture_output=True, text=True)
    assert r.returncode == 0 and "Traceback" not in r.stderr
    r = subprocess.run(f'"{sys.executable}" -m braidlang <&-', shell=True, capture_output=True,
                       text=True, executable="/bin/bash")
    assert r.returncode == 0 and "Traceback" not in r.stderr


def test_keyword_help_in_the_python_api_too():
    from braidlang import Session
    s = Session()
    assert s.help("fi").startswith("if cond then") and s.help("segment").startswith("graph ... end")
    assert s.help("-infinity").startswith("infinity") and "no help" not in s.help("true")


def test_caret_under_wide_characters():
    from braidlang import Session
    from braidlang.errors import BraidlangError
    with pytest.raises(BraidlangError) as e:
        Session().run('x := "日本" + nope;')
    src, caret = e.value.formatted().splitlines()[1:3]
    assert caret == " " * 14 + "^^^^"  # "日本" takes four columns, not two

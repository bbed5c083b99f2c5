"""The interactive front end: the ``brd> `` REPL and its non-terminal twin.

One function, :func:`evaluate`, decides what an entry prints (``?Name`` help,
the View text of every statement ending in ``;``, ``Print`` output, formatted
errors); the prompt-toolkit REPL (:func:`run_repl`), the ``gap < file`` mode
(:func:`run_pipe`) and transcripts (:mod:`braidlang.transcript`) all go through
it, so a transcript checks exactly what a user sees.

prompt-toolkit and Pygments are imported inside :func:`run_repl` only: the
command line and the pipe mode must start fast.

>>> import io
>>> from braidlang.session import Session
>>> out = OutputTracker(io.StringIO())
>>> s = Session(out=out)
>>> evaluate(s, "x := 2;; x + 1;", out), out.stream.getvalue()
(True, '3\\n')
"""
from __future__ import annotations

import io
import os
import re
import sys
import traceback
from typing import IO, Iterable

from .errors import BraidlangError

PROMPT = "brd> "
CONTINUATION = "> "
HISTORY_FILE = "~/.braidlang_history"
#: Entries that leave the REPL (GAP's spellings).
QUIT_ENTRIES = frozenset({"quit", "quit;", "quit;;", "QUIT", "QUIT;", "QUIT;;"})


class OutputTracker:
    """A text stream that remembers whether the last write ended a line.

    GAP's ``Print`` adds no newline; the REPL starts View text and the next
    prompt on a fresh line, so it needs to know where the cursor is.
    ``stream=None`` writes to whatever ``sys.stdout`` is at the time of writing.

    >>> import io
    >>> t = OutputTracker(io.StringIO()); _ = t.write("1"); t.at_line_start
    False
    >>> t.newline_if_needed(); t.stream.getvalue()
    '1\\n'
    """

    def __init__(self, stream: IO[str] | None = None):
        self._stream = stream
        self.at_line_start = True

    @property
    def stream(self) -> IO[str]:
        return self._stream if self._stream is not None else sys.stdout

    def write(self, s: str) -> int:
        if s:
            self.stream.write(s)
            self.at_line_start = s.endswith("\n")
        return len(s)

    def flush(self) -> None:
        self.stream.flush()

    def newline_if_needed(self) -> None:
        if not self.at_line_start:
            self.write("\n")

    def isatty(self) -> bool:
        return getattr(self.stream, "isatty", lambda: False)()


class InterruptWatch:
    """Remember a Ctrl-C even when the session turns it into a BraidlangError.

    Inside the ``with`` block SIGINT still raises KeyboardInterrupt, and
    ``hit`` records that it happened: the command line exits 130 then.
    With ``chain`` (a watch inside another one, as a transcript run by the
    command line) the handler it replaces is called too, so the outer watch
    sees the Ctrl-C as well, and a SIGINT that was ignored stays ignored.
    """

    def __init__(self, chain: bool = False) -> None:
        self.hit = False
        self.chain = chain

    def __enter__(self):
        import signal

        def handler(signum, frame):
            self.hit = True
            if self.chain and callable(self.old) and self.old is not handler:
                self.old(signum, frame)
            signal.default_int_handler(signum, frame)

        try:
            self.old = signal.signal(signal.SIGINT, handler)
        except ValueError:  # not in the main thread
            self.old = None
        if self.chain and self.old is signal.SIG_IGN:  # a background job: keep it so
            signal.signal(signal.SIGINT, signal.SIG_IGN)
        return self

    def __exit__(self, *exc):
        import signal

        if self.old is not None:
            signal.signal(signal.SIGINT, self.old)
        return False


class _PromptInterrupts:
    """A Ctrl-C pressed just after Enter must stop the entry, not vanish.

    While prompt-toolkit reads a line the terminal is raw and Ctrl-C is a key
    (the prompt's own binding clears the line).  Between Enter and the start of
    the evaluation prompt-toolkit puts the terminal back first, so a Ctrl-C
    there is a SIGINT, and its own handler (``handle_sigint``) hands it to an
    application that has already finished: the computation then started and
    could not be interrupted by that key press.  Here prompt-toolkit does not
    handle SIGINT; around the prompt this handler remembers one that comes
    after Enter (``pending``), and the REPL reports the entry as interrupted
    instead of running it.  Outside the prompt SIGINT raises KeyboardInterrupt
    as usual.  Only in the main thread (signals cannot be handled elsewhere):
    there prompt-toolkit keeps its own handling."""

    def __init__(self) -> None:
        import threading
        self.main = threading.current_thread() is threading.main_thread()
        self.prompt_handles_sigint = not self.main
        self.pending = False
        self._after_enter = False
        self._old = None

    def accepted(self) -> None:
        self._after_enter = True

    def _handler(self, signum, frame) -> None:
        if self._after_enter:
            self.pending = True
        # before Enter the terminal is raw, so a SIGINT here came from outside
        # (kill -INT): nothing to interrupt yet, the line stays

    def __enter__(self):
        self.pending = self._after_enter = False
        if self.main:
            import signal
            self._old = signal.signal(signal.SIGINT, self._handler)
        return self

    def __exit__(self, *exc) -> bool:
        if self.main and self._old is not None:
            import signal
            signal.signal(signal.SIGINT, self._old)
            self._old = None
        return False


def is_quit(text: str) -> bool:
    """``quit;`` (or ``QUIT;``) leaves the REPL, the pipe mode and a transcript."""
    return text.strip() in QUIT_ENTRIES


def is_help(text: str) -> bool:
    """``?Name`` asks for help; it needs no ``;``."""
    return text.lstrip().startswith("?")


def quit_requested(session) -> bool:
    """Whether a ``quit;`` ran inside an evaluated entry (e.g. in an ``if``)."""
    return bool(getattr(session, "quit_requested", False))


REPL_HELP = """\
braidlang REPL
  x := expr;        assign; a statement ending in ';' shows its value, ';;' hides it
  last, last2       the previous values
  ?Name             help for a builtin, a stdlib function, a keyword or a variable
  Tab               complete names in scope, builtins, keywords, vertex names
  Enter             evaluate once the statement is complete, else continue on '> '
  Ctrl-C            clear the line; during a computation: stop it (variables are kept)
  Ctrl-D, quit;     leave (history is kept in ~/.braidlang_history)
Start with:  T := Star(3);  B := BraidGroup(T, 2);  Display(B);"""


def help_text(session, text: str) -> str:
    """The help for a ``?Name`` entry; ``?`` alone explains the REPL.

    Every keyword has help (``?fi`` shows that of ``if``, ``?segment`` that of
    ``graph``); GAP's ``??Name`` is read as ``?Name``.

    >>> from braidlang.session import Session
    >>> help_text(Session(), "??fi").startswith("if cond then")
    True
    """
    name = text.strip().lstrip("?").strip().rstrip(";").strip()
    return session.help(name) if name else REPL_HELP


def is_entry_complete(session, text: str, scanner: "EntryScanner | None" = None) -> bool:
    """Whether the REPL should evaluate ``text`` now rather than ask for more.

    With a ``scanner`` (one per stream of entries) an entry that grows line by
    line is parsed once in all, not once per line.
    """
    if not text.strip() or is_help(text) or is_quit(text):
        return True
    if "#" not in text and not text.rstrip().endswith(";"):
        # every complete entry ends in ';': no parse needed for the lines of a long block
        return False
    if scanner is not None:
        done = scanner.is_complete(text)
        if done is not None:
            return done
    try:
        return bool(session.is_complete(text))
    except BraidlangError:
        return True  # let evaluation report it


class EntryScanner:
    """Whether an entry is complete, answered in time linear in the entry.

    ``Session.is_complete`` parses the whole text, so an entry checked at each
    of its lines cost time quadratic in its length: ``braidlang < file`` took
    32 s over a 1000-line function (0.3 s as a script).  This keeps lark's LALR
    parser state from the previous call and feeds it only the new lines, when
    the text extends the previous one at a line break (a token never spans
    lines); otherwise it starts again.  The answers are ``Session.is_complete``'s
    (True also for text that is already wrong), or None when it cannot tell.

    >>> sc = EntryScanner()
    >>> sc.is_complete("f := function(x)\\n"), sc.is_complete("f := function(x)\\n return x;\\n")
    (False, False)
    >>> sc.is_complete("f := function(x)\\n return x;\\nend;\\n"), sc.is_complete("1 +* 2;")
    (True, True)
    """

    def __init__(self) -> None:
        self._text: str | None = None  # the last incomplete text, and the state after it
        self._state = None

    def is_complete(self, text: str) -> bool | None:
        try:
            from lark.exceptions import UnexpectedInput
            from lark.lexer import LexerState

            from .language.parser import get_parser
            parser = get_parser()
            lexer = parser.parser.lexer
        except Exception:  # another lark, another parser: let the session parse
            return None
        old = self._text
        if old is not None and len(text) > len(old) and text.startswith(old) \
                and (old.endswith("\n") or text[len(old)] == "\n"):
            state, chunk = self._state, text[len(old):]
        else:
            state, chunk = parser.parse_interactive(""), text
        self._text = self._state = None
        try:
            # the lexer asks the parser state which keywords it accepts: feed as it goes
            for token in lexer.lex(LexerState(chunk), state.parser_state):
                state.feed_token(token)
            done = "$END" in state.accepts()
        except UnexpectedInput:
            return True  # already wrong: the evaluation reports where
        except Exception:
            return None
        if not done:
            self._text, self._state = text, state
        return done


def evaluate(session, text: str, out: OutputTracker, err: OutputTracker | None = None,
             name: str = "<stdin>", *, catch_interrupt: bool = True) -> bool:
    """Evaluate one REPL entry and print what the REPL prints; ``False`` on an error.

    Errors (their formatted message), interruptions and internal failures go to
    ``err`` (default ``out``) and never end the session: its state is kept.
    With ``catch_interrupt=False`` a Ctrl-C (KeyboardInterrupt) propagates.
    When ``out``'s reader has gone (``braidlang < file | head``) it raises
    BrokenPipeError instead of reporting an error: every later entry would fail
    the same way (the command line then stops quietly).
    """
    err = err or out
    try:
        if is_help(text):
            out.newline_if_needed()
            out.write(help_text(session, text).rstrip("\n") + "\n")
            return True
        # each View text is printed as soon as its statement has run, so it
        # interleaves with Print output in GAP's order
        session.run_interactive(text, name, on_view=lambda view: _show(out, (view,)))
        return True
    except BraidlangError as e:
        _raise_if_output_gone(out)  # Print's BrokenPipeError arrives as a BraidlangError
        _report(out, err, e.formatted())  # what ran before the error was shown already
    except KeyboardInterrupt:
        if not catch_interrupt:
            raise
        _report(out, err, "interrupted")
    except RecursionError:
        _report(out, err, f"{name}: error: recursion depth exceeded")
    except Exception:  # a bug in braidlang: say so, keep the session alive
        _raise_if_output_gone(out)  # a View text written to a closed pipe
        _report(out, err, "internal error (please report):\n" + traceback.format_exc())
    return False


def _raise_if_output_gone(out: OutputTracker) -> None:
    """Raise BrokenPipeError if ``out`` is a pipe whose reader has closed it."""
    stream = out.stream
    try:
        stream.flush()
    except BrokenPipeError:
        raise BrokenPipeError("the output's reader has gone") from None
    except (OSError, ValueError):
        return
    try:  # the write end of a pipe reports POLLERR once the reader has closed it
        import select
        poller = select.poll()
        poller.register(stream.fileno(), select.POLLOUT)
        gone = any(ev & select.POLLERR for _, ev in poller.poll(0))
    except (OSError, ValueError, AttributeError):  # StringIO, no poll on this system
        return
    if gone:
        raise BrokenPipeError("the output's reader has gone")


def _show(out: OutputTracker, views) -> None:
    for view in views:
        out.newline_if_needed()
        out.write(view.rstrip("\n") + "\n")


def _report(out: OutputTracker, err: OutputTracker, message: str) -> None:
    out.newline_if_needed()
    if err is not out:
        err.newline_if_needed()
    err.write(message.rstrip("\n") + "\n")
    err.flush()


def statements(lines: Iterable[str], session) -> Iterable[tuple[int, str]]:
    """Group input lines into REPL entries: ``(first line number, text)``.

    Blank lines between entries are skipped; an entry ends as soon as the
    parser says it is complete; a trailing incomplete entry is yielded as is
    (evaluating it reports where the input ended).
    """
    buf: list[str] = []
    first = 1
    scanner = EntryScanner()
    for lineno, line in enumerate(lines, 1):
        if not buf:
            if not line.strip():
                continue
            first = lineno
        buf.append(line if line.endswith("\n") else line + "\n")
        text = "".join(buf)
        if is_entry_complete(session, text, scanner):
            yield first, text
            buf = []
    if buf and "".join(buf).strip():
        # without its last newline, the error points at the end of the last line
        yield first, "".join(buf).rstrip("\n")


def run_pipe(session=None, stdin: IO[str] | None = None, out: OutputTracker | None = None,
             err: OutputTracker | None = None, name: str = "<stdin>") -> int:
    """Read statements from a non-terminal ``stdin`` and print results, like ``gap < file``.

    Values of statements ending in ``;`` are printed, ``;;`` hides them; an error
    is printed to ``err`` with its line in the whole input, and reading goes on.
    Returns the exit status: 1 if any error happened, else 0; Ctrl-C stops
    reading and gives 130.  If standard output's reader goes away, it raises
    BrokenPipeError (see :func:`evaluate`) rather than report every later entry.
    """
    stdin = stdin if stdin is not None else sys.stdin
    if stdin is None:  # started with standard input closed (`braidlang <&-`): no input
        stdin = io.StringIO()
    out = out or OutputTracker()
    err = err or OutputTracker(sys.stderr)
    session = _session_writing_to(session, out)
    status = 0
    bad: list[str] = []  # the message for a line that is not UTF-8, when there is one
    with InterruptWatch() as watch:
        for first, text in statements(_utf8_lines(stdin, name, bad), session):
            if bad:  # the entry the undecodable line cut short: not run
                break
            if is_quit(text):
                break
            # Pad with newlines so that error positions are lines of the whole input.
            if not evaluate(session, "\n" * (first - 1) + text, out, err, name, catch_interrupt=False):
                status = 1
            if watch.hit:  # the session turned Ctrl-C into an "interrupted" error: stop reading
                status = 130
                break
            if quit_requested(session):
                break
    if bad and status != 130:
        _report(out, err, bad[0])
        status = 1
    out.newline_if_needed()
    out.flush()
    return status


def _utf8_lines(stdin: IO[str], name: str, bad: list[str]) -> Iterable[str]:
    """The lines of ``stdin``, up to the first one that is not UTF-8 text.

    A script's input is UTF-8 (as the files ``Read`` reads): a line that is not
    stops the reading with a message (appended to ``bad``) naming its line
    and column, instead of a traceback from the decoder, and the entries before
    it have run.  A byte order mark at the start is dropped (Windows editors
    write one).
    """
    try:  # undecodable bytes arrive as U+DC80..U+DCFF, so the line is known exactly
        stdin.reconfigure(errors="surrogateescape")  # type: ignore[attr-defined]
    except (AttributeError, ValueError, OSError):  # StringIO, a stream already read from
        pass
    lineno = 0
    lines = iter(stdin)
    while True:
        try:
            line = next(lines)
        except StopIteration:
            return
        except UnicodeDecodeError as e:  # a strict stream that could not be reconfigured
            bad.append(f"{name}:{lineno + 1}: error: the input is not UTF-8 text ({e.reason}); "
                       "the lines from here on were not read")
            return
        lineno += 1
        if lineno == 1 and line.startswith("\ufeff"):
            line = line[1:]
        m = _NOT_UTF8.search(line)
        if m:  # the line's bytes again, placed and shown as a file's are (script_text)
            from . import script_text
            data = line.encode("utf-8", "surrogateescape")
            pos = len(line[:m.start()].encode("utf-8"))
            bad.append(script_text.not_utf8(data, pos, name, "input", first_line=lineno,
                                            note="; the lines from here on were not read").formatted())
            return
        yield line


_NOT_UTF8 = re.compile("[\udc80-\udcff]")


def _session_writing_to(session, out: OutputTracker):
    """A new session printing into ``out``, or ``session`` made to if it prints to stdout."""
    if session is None:
        from .session import Session
        return Session(out=out)
    if getattr(session, "out", False) is None:
        session.out = out  # so the REPL knows where Print left the cursor
    return session


def history_path() -> str:
    """``$BRAIDLANG_HISTORY`` if set, else ``~/.braidlang_history``."""
    return os.environ.get("BRAIDLANG_HISTORY") or os.path.expanduser(HISTORY_FILE)


_WORD_BEFORE = re.compile(r"[A-Za-z0-9_]*$")


def make_completer(session):
    """A prompt-toolkit completer of names in scope, builtins, keywords and vertex names.

    Inside a string literal only vertex names are offered (``AddEdge(G, "a", "`` ...).
    """
    from prompt_toolkit.completion import Completer, Completion

    from .lexer import ALL_WORDS

    class BraidlangCompleter(Completer):
        def get_completions(self, document, complete_event):
            before = document.text_before_cursor
            word = _WORD_BEFORE.search(before).group(0)
            if not word and not complete_event.completion_requested:
                return
            in_string = _inside_string(before)
            try:
                head = before[:len(before) - len(word)]
                if not in_string and _FIELD_OF.search(head):
                    # r.na<Tab>: the components of the record r, not every builtin
                    vertices, names = [], _record_fields(session, head)
                else:
                    vertices = list(session.vertex_names())
                    names = [] if in_string else list(session.names()) + list(ALL_WORDS)
            except Exception:  # completion must never break the prompt
                return
            seen = set()
            for cand in sorted(vertices + names):
                if cand.startswith(word) and cand not in seen:
                    seen.add(cand)
                    yield Completion(cand, start_position=-len(word))

    return BraidlangCompleter()


# a `.` that selects a component (`r.`, `r.a.`, `f(x).`), not the end of a range `[1..`
_FIELD_OF = re.compile(r"(?<!\.)\.$")
_NAME_CHAIN = re.compile(r"(?<![.\w])([A-Za-z_]\w*(?:\.\w+)*)\.$")


def _record_fields(session, head: str) -> list[str]:
    """The component names of the record that ``head`` (ending in ``r.a.``) names, if any.

    >>> from braidlang.session import Session
    >>> s = Session(); _ = s.run("r := rec(ab := rec(x := 1), c := 2);")
    >>> _record_fields(s, "Print(r."), _record_fields(s, "r.ab."), _record_fields(s, "f(1).")
    (['ab', 'c'], ['x'], [])
    """
    from .language.values import Record

    m = _NAME_CHAIN.search(head)
    if not m:
        return []
    first, *rest = m.group(1).split(".")
    value = session.interp.globals.get(first)
    for field in rest:
        if not isinstance(value, Record):
            return []
        value = value.get(field)
    return [str(k) for k in value] if isinstance(value, Record) else []


def _inside_string(text: str) -> bool:
    """Whether the end of ``text`` is inside a double-quoted string (comments aside)."""
    inside = False
    i = 0
    while i < len(text):
        c = text[i]
        if inside:
            if c == "\\":
                i += 1
            elif c == '"':
                inside = False
            elif c == "\n":
                inside = False
        elif c == '"':
            inside = True
        elif c == "#":
            j = text.find("\n", i)
            if j < 0:
                return False
            i = j
        i += 1
    return inside


BANNER = "braidlang {version}: graph braid groups and motion planning.  ?Name for help, quit; to leave."


def run_repl(session=None, *, input=None, output=None, out: OutputTracker | None = None,
             history: str | None = None, banner: bool = True) -> int:
    """The interactive REPL on a terminal (prompt-toolkit).

    ``input``/``output`` are prompt-toolkit ``Input``/``Output`` objects (tests
    pass ``create_pipe_input()`` and ``DummyOutput()``); ``out`` is where results
    go (default: standard output); ``history`` the history file (default
    :func:`history_path`).  Enter evaluates once the parser says the entry is
    complete, otherwise it continues on a ``> `` line.  Ctrl-C at the prompt
    clears the line, during a computation it stops it and keeps the session;
    Ctrl-D on an empty line or ``quit;`` leaves.  Returns the exit status 0.
    """
    from prompt_toolkit import PromptSession
    from prompt_toolkit.auto_suggest import AutoSuggestFromHistory
    from prompt_toolkit.history import FileHistory
    from prompt_toolkit.key_binding import KeyBindings
    from prompt_toolkit.lexers import PygmentsLexer

    from .lexer import BraidlangLexer

    out = out or OutputTracker()
    session = _session_writing_to(session, out)
    if banner:
        from . import __version__
        out.write(BANNER.format(version=__version__) + "\n")
        out.flush()

    bindings = KeyBindings()
    guard = _PromptInterrupts()
    scanner = EntryScanner()  # a long paste: each Enter parses only the new line

    @bindings.add("enter")
    def _enter(event):
        buf = event.current_buffer
        if is_entry_complete(session, buf.text, scanner):
            guard.accepted()
            buf.validate_and_handle()
        else:
            buf.insert_text("\n")

    class SafeFileHistory(FileHistory):
        # an unwritable history file must not end the session
        def store_string(self, string: str) -> None:
            try:
                super().store_string(string)
            except OSError:
                pass

        def load_history_strings(self):
            try:
                yield from super().load_history_strings()
            except (OSError, UnicodeDecodeError):
                return

    hist = SafeFileHistory(history or history_path())
    if output is None:
        # `braidlang > log` or `braidlang | tee log`: draw the prompt on the terminal
        # (stderr) rather than as plain text into the log, where the user saw nothing
        from prompt_toolkit.output import create_output
        output = create_output(always_prefer_tty=True)
    prompt = PromptSession(
        message=PROMPT, multiline=True, prompt_continuation=CONTINUATION,
        key_bindings=bindings, lexer=PygmentsLexer(BraidlangLexer),
        completer=make_completer(session), complete_while_typing=False,
        history=hist, input=input, output=output, enable_history_search=False,
        auto_suggest=AutoSuggestFromHistory(),  # greyed-out rest of a past entry; Right accepts
    )
    while True:
        try:
            with guard:
                text = prompt.prompt(handle_sigint=guard.prompt_handles_sigint)
        except KeyboardInterrupt:  # Ctrl-C at the prompt: drop the line
            continue
        except EOFError:  # Ctrl-D
            break
        try:
            if guard.pending:  # Ctrl-C right after Enter, before the entry began
                raise KeyboardInterrupt
            if is_quit(text):
                break
            if not text.strip():
                continue
            evaluate(session, text, out)
        except KeyboardInterrupt:  # Ctrl-C outside the evaluation proper (before or after it)
            _report(out, out, "interrupted")
        out.newline_if_needed()
        out.flush()
        if quit_requested(session):
            break
    out.newline_if_needed()
    out.flush()
    return 0


def main(argv: list[str] | None = None) -> int:
    """Start the REPL on a terminal, the pipe mode otherwise (``braidlang`` with no argument)."""
    if sys.stdin is not None and sys.stdin.isatty():
        return run_repl()
    return run_pipe()


__all__ = ["PROMPT", "CONTINUATION", "OutputTracker", "InterruptWatch", "evaluate", "statements", "run_pipe",
           "run_repl", "make_completer", "history_path", "is_quit", "is_help", "quit_requested", "main"]

"""The ``braidlang`` command.

::

    braidlang                       the REPL (or, when stdin is not a terminal, ``gap < file`` mode)
    braidlang FILE.brd [FILE ...]   run scripts in order in one session ("-" reads stdin)
    braidlang -e 'STATEMENTS'       evaluate statements (may be repeated and mixed with files)
    braidlang --test FILE.tst ...   run GAP-style transcripts; a unified diff per failing file
    braidlang -i FILE.brd           run the scripts, then the REPL in the same session
    braidlang --json ...            print each script's result (or each shown value of -e) as JSON
    braidlang --version

Exit status: 0 on success; 1 on any error (``FILE:LINE:COLUMN: error: MESSAGE``,
the source line and a caret on standard error, a failed ``Assert`` included)
and on any transcript difference; 2 on a usage error; 130 when interrupted.

Start-up matters (``bench/startup.py``): this module imports nothing heavy;
the session, prompt-toolkit and Pygments are imported only on the path that
needs them.

>>> main(["--version"])
braidlang 0.1.0
0
"""
from __future__ import annotations

import os
import sys
from typing import Sequence

USAGE = """\
usage: braidlang [options] [FILE.brd ...]
       braidlang -e 'STATEMENTS'
       braidlang --test FILE.tst [FILE.tst ...]

With no file and no -e: the REPL on a terminal, else read statements from
standard input and print the values of those ending in ';' (like `gap < file`).

options:
  -e STATEMENTS      evaluate STATEMENTS (repeatable; runs in order with the files)
  --test             the arguments are transcripts (.tst, or directories of them):
                     run them, print a unified diff for each that differs, exit 1
                     if any does
  --update           with --test: rewrite each differing transcript with the
                     outputs it actually gets
  -i, --interactive  after the scripts and -e, start the REPL in the same session
  --json             print results as JSON, one object per line: the value of each
                     statement of -e ending in ';', and each script's final value
  --no-file-access   forbid the builtins that read or write files (for untrusted
                     input): Read, Import, ImportEdgeList, Export, PrintTo,
                     AppendTo, Draw, Animate, GeneratorSheet and Test
  --max-steps N      stop evaluation after N steps
  --max-seconds S    stop evaluation after S seconds
  --version          print the version and exit
  -h, --help         print this help and exit
"""


#: After a usage error: one line that says where the options are (the whole
#: help would bury the message, as argparse and GNU tools know).
SEE_HELP = "see 'braidlang --help' for the options"


class UsageError(Exception):
    pass


class Options:
    """Parsed command line; ``jobs`` keeps files and ``-e`` in the order given."""

    def __init__(self) -> None:
        self.jobs: list[tuple[str, str]] = []   # ("file", path) | ("expr", source)
        self.test = False
        self.update = False
        self.interactive = False
        self.json = False
        self.version = False
        self.help = False
        self.session_options: dict = {}


def parse_args(argv: Sequence[str]) -> Options:
    """Parse the command line by hand: argparse cannot keep files and ``-e`` interleaved.

    >>> o = parse_args(["a.brd", "-e", "x;", "b.brd", "--max-steps=10"])
    >>> o.jobs, o.session_options
    ([('file', 'a.brd'), ('expr', 'x;'), ('file', 'b.brd')], {'max_steps': 10})
    """
    o = Options()
    args = list(argv)
    i = 0
    only_files = False

    def value(flag: str) -> str:
        nonlocal i
        if "=" in args[i] and args[i].startswith("--"):
            return args[i].split("=", 1)[1]
        i += 1
        if i >= len(args):
            raise UsageError(f"{flag} needs a value")
        return args[i]

    while i < len(args):
        a = args[i]
        if only_files or a == "-" or not a.startswith("-"):
            o.jobs.append(("file", a))
        elif a == "--":
            only_files = True
        elif a == "-e" or a == "--eval":
            o.jobs.append(("expr", value(a)))
        elif a.startswith("-e") and len(a) > 2:
            o.jobs.append(("expr", a[2:]))
        elif a == "--test":
            o.test = True
        elif a == "--update":
            o.update = True
        elif a in ("-i", "--interactive"):
            o.interactive = True
        elif a == "--json":
            o.json = True
        elif a == "--version" or a == "-V":
            o.version = True
        elif a in ("-h", "--help"):
            o.help = True
        elif a == "--no-file-access":
            o.session_options["file_access"] = False
        elif a.split("=")[0] == "--max-steps":
            o.session_options["max_steps"] = _number(int, a, value("--max-steps"))
        elif a.split("=")[0] == "--max-seconds":
            o.session_options["max_seconds"] = _number(float, a, value("--max-seconds"))
        else:
            raise UsageError(f"unknown option {a}")
        i += 1
    if o.test and any(kind == "expr" for kind, _ in o.jobs):
        raise UsageError("--test takes transcript files, not -e")
    if o.update and not o.test:
        raise UsageError("--update goes with --test")
    if o.interactive and (o.test or o.json):
        raise UsageError("-i does not go with --test or --json")
    return o


def _number(kind, flag: str, text: str):
    try:
        n = kind(text)
    except ValueError:
        raise UsageError(f"{flag.split('=')[0]} needs a number, not {text!r}") from None
    if n <= 0:
        raise UsageError(f"{flag.split('=')[0]} must be positive")
    return n


# --- JSON -----------------------------------------------------------------

def to_json(value):
    """The JSON form of a braidlang value (library objects through their ``to_json``).

    >>> to_json([1, "a", True, None, {"x": (2, 3)}])
    [1, 'a', True, None, {'x': [2, 3]}]
    >>> to_json(float("inf"))
    'infinity'
    """
    from fractions import Fraction

    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, int):
        # JSON numbers beyond 2^53 lose precision in most readers: keep them exact
        return value if abs(value) < 2 ** 53 else str(value)
    if isinstance(value, float):
        # infinity (Size of an infinite group) is no JSON number: write it as
        # the strings nested values already give, not Python's bare Infinity
        if value in (float("inf"), float("-inf")):
            return "infinity" if value > 0 else "-infinity"
        return value
    if isinstance(value, Fraction):
        return str(value)
    if type(value).__name__ in ("Graph", "Motion", "Presentation"):
        # one document format for the library's values: the one Export writes
        from .interchange import to_json as document
        return document(value)
    if type(value).__name__ == "Word":  # as GAP prints it, "g1^2*g2^-1", not its letters
        return str(value)
    if hasattr(value, "to_json"):
        return value.to_json()
    if isinstance(value, dict):
        return {str(k): to_json(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, range)):
        return [to_json(v) for v in value]
    for attr in ("items", "fields"):  # braidlang lists and records wrap Python ones
        inner = getattr(value, attr, None)
        if isinstance(inner, (list, dict)):
            return to_json(inner)
    if hasattr(value, "__iter__") and not isinstance(value, (bytes, bytearray)):
        return [to_json(v) for v in value]
    return str(value)


# --- running --------------------------------------------------------------

def _make_session(options: Options, out=None):
    from .session import Session

    return Session(out=out, **options.session_options)


def _read_source(path: str) -> str:
    """The script in file ``path`` (``-``: standard input); not UTF-8 text is a
    BraidlangError at its line and column (:mod:`braidlang.script_text`)."""
    from . import script_text

    if path != "-":
        return script_text.read(path)
    if sys.stdin is None:
        return ""
    buffer = getattr(sys.stdin, "buffer", None)  # the bytes: a locale's decoder would hide bad ones
    return script_text.decode(buffer.read(), "<stdin>", "input") if buffer is not None else sys.stdin.read()


def run_jobs(options: Options, session=None) -> int:
    """Run the files and ``-e`` statements in one session; the exit status."""
    from .repl import InterruptWatch

    session = session or _make_session(options)
    with InterruptWatch() as watch:
        try:
            return _run_jobs(options, watch, session)
        except KeyboardInterrupt:
            _flush_stdout()
            print("interrupted", file=sys.stderr)
            return 130


def _run_jobs(options: Options, watch, session) -> int:
    import json

    from .errors import BraidlangError

    for kind, arg in options.jobs:
        name = "<stdin>" if arg == "-" else ("-e" if kind == "expr" else arg)
        if kind == "file":
            try:
                source = _read_source(arg)
            except OSError as e:
                print(f"{arg}: error: cannot read: {e.strerror or e}", file=sys.stderr)
                return 1
            except BraidlangError as e:
                print(e.formatted(), file=sys.stderr)
                return 1
        else:
            source = arg
        try:
            if options.json and kind == "expr":
                for value in _shown_values(session, source, name):
                    print(json.dumps(to_json(value)))
            else:
                result = session.run(source, name=name)
                if options.json:
                    print(json.dumps(to_json(result)))
        except BraidlangError as e:
            if _stdout_is_broken():  # `braidlang ... | head`: the reader left; say nothing
                return 1
            print(e.formatted(), file=sys.stderr)
            if kind == "file" and arg.endswith(".tst") and e.file == name:
                # a transcript's prompts and outputs are not statements
                print(f"braidlang: {arg} is a transcript: run it with braidlang --test {arg}",
                      file=sys.stderr)
            return 130 if watch.hit else 1
        if getattr(session, "quit_requested", False):
            break
    _flush_stdout()
    return 0


def _shown_values(session, source: str, name: str) -> list:
    """The values the REPL would show for ``source``: those of statements ending in one ``;``.

    Uses ``Session.run_values`` when the session has it; otherwise runs the
    statements one at a time, each padded to its place in ``source`` so that
    error positions stay those of the whole text.
    """
    shown = getattr(session, "run_values", None)
    if shown is not None:
        return list(shown(source, name))
    from .language.parser import parse

    prog = parse(source, name)
    lines = source.splitlines(keepends=True)
    values = []
    for stmt in prog.body:
        sp = stmt.span
        if sp.end_line == sp.line:
            text = lines[sp.line - 1][sp.column - 1:sp.end_column - 1]
        else:
            text = (lines[sp.line - 1][sp.column - 1:] + "".join(lines[sp.line:sp.end_line - 1])
                    + lines[sp.end_line - 1][:sp.end_column - 1])
        value = session.run("\n" * (sp.line - 1) + " " * (sp.column - 1) + text + ";", name=name)
        if getattr(stmt, "silent", True) is False and value is not None:
            values.append(value)
        if getattr(session, "quit_requested", False):
            break
    return values


def _stdout_is_broken() -> bool:
    """Whether stdout's reader has gone; if so, point stdout at /dev/null (no noise at exit).

    The session has turned the BrokenPipeError into a BraidlangError by now,
    so ask the pipe itself: its write end reports POLLERR once the reader closed.
    """
    broken = False
    try:
        sys.stdout.flush()
    except BrokenPipeError:
        broken = True
    except (OSError, ValueError):
        pass
    if not broken:
        try:
            import select
            poller = select.poll()
            poller.register(sys.stdout.fileno(), select.POLLOUT)
            broken = any(ev & select.POLLERR for _, ev in poller.poll(0))
        except (OSError, ValueError, AttributeError):
            pass
    if broken:
        _silence_stdout()
    return broken


def _silence_stdout() -> None:
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError):
        pass


def _flush_stdout() -> None:
    try:
        sys.stdout.flush()
    except (OSError, ValueError):
        pass


def run_tests(paths: Sequence[str], options: Options) -> int:
    """Run transcripts; print a unified diff per failing file and a summary line each."""
    from .errors import BraidlangError
    from .transcript import TranscriptFormatError, run_transcript, transcript_files

    status = 0
    files = transcript_files(paths)
    if not files:
        print("braidlang: no .tst files in " + " ".join(paths), file=sys.stderr)
        return 1
    for path in files:
        try:
            result = run_transcript(path, **options.session_options)
        except OSError as e:
            print(f"{path}: error: cannot read: {e.strerror or e}", file=sys.stderr)
            status = 1
            continue
        except BraidlangError as e:  # not UTF-8 text: where (script_text)
            print(e.formatted(), file=sys.stderr)
            status = 1
            continue
        except TranscriptFormatError as e:
            print(f"{path}: error: {e}", file=sys.stderr)
            status = 1
            continue
        if not result.passed and options.update:
            with open(path, "w", encoding="utf-8") as f:
                f.write(result.actual)
            print(f"{path}: updated ({len(result.failures)} outputs rewritten)", file=sys.stderr)
            continue
        if not result.passed:
            sys.stdout.write(result.diff)
            status = 1
        print(result.summary(), file=sys.stderr if result.passed else sys.stdout)
    return status


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``braidlang`` command; returns (and, as a script, exits with) the status."""
    argv = sys.argv[1:] if argv is None else argv
    try:
        options = parse_args(argv)
    except UsageError as e:
        print(f"braidlang: {e}\n{SEE_HELP}", file=sys.stderr)
        return 2
    if options.help:
        print(USAGE, end="")
        return 0
    if options.version:
        from . import __version__
        print(f"braidlang {__version__}")
        return 0
    try:
        if options.test:
            if not options.jobs:
                print(f"braidlang: --test needs transcript files\n{SEE_HELP}", file=sys.stderr)
                return 2
            return run_tests([arg for _, arg in options.jobs], options)
        from . import repl
        out = repl.OutputTracker()
        session = _make_session(options, out=out)
        status = 0
        if options.jobs:
            status = run_jobs(options, session)
            if not options.interactive or status == 130 or session.quit_requested:
                return status
            # like GAP after reading its files: the REPL, errors and all kept in view
        if sys.stdin is not None and sys.stdin.isatty():  # `braidlang <&-`: no stdin at all
            after = repl.run_repl(session, out=out)
        else:
            after = repl.run_pipe(session, out=out)
        # -i after scripts: an error in a script still fails the run
        return after if after else status
    except KeyboardInterrupt:
        _flush_stdout()
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # `braidlang ... | head`: the reader left; say nothing
        _silence_stdout()
        return 1


def _entry() -> None:
    sys.exit(main())


if __name__ == "__main__":
    _entry()

"""GAP-style test transcripts (``.tst`` files): ``Test("file.tst")`` and ``braidlang --test``.

A transcript is what a REPL session looks like::

    # Lines before the first prompt are comments.
    brd> x := 6;; x * 7;
    42
    brd> if x > 5 then
    >   Print("big\\n");
    > fi;
    big

Lines starting ``brd> `` are input, the ``> `` lines right after them continue
it; the lines up to the next prompt are the expected output: exactly what the
REPL prints (View text of statements ending in ``;``, ``Print`` output,
formatted errors, ``?Name`` help).  Errors in a transcript file name the
file and count lines in it (``t.tst:12:5: error: ...``).  Trailing blank lines of an output block,
trailing whitespace of a line and a closing comment paragraph (a blank line,
then ``#`` lines, then the next prompt) are not compared.  ``quit;`` ends the
transcript.  Each transcript runs in a fresh session whose ``Read`` finds files
next to the transcript.  ``braidlang --test --update FILE.tst`` rewrites a
transcript with the outputs it actually gets (to record a new one: write the
``brd> `` lines only, update, then read the result).

>>> r = run_transcript_text("brd> 1 + 1;\\n2\\nbrd> 2 + 2;\\n5\\n", "t.tst")
>>> r.passed, len(r.failures), r.failures[0].actual
(False, 1, ['4'])
>>> print(r.diff.splitlines()[-2:])
['-5', '+4']
"""
from __future__ import annotations

import difflib
import io
import os
import sys
from dataclasses import dataclass, field

from . import script_text
from .repl import InterruptWatch, OutputTracker, evaluate, is_quit, quit_requested

PROMPT_MARK = "brd>"
CONT_MARK = ">"


@dataclass
class Block:
    """One input of a transcript and the output expected after it."""
    line: int                   # 1-based line of the ``brd> `` line
    input: list[str]            # input lines without their prompts
    output_start: int           # 0-based index of the first expected-output line
    output_end: int             # 0-based index after the last compared line
    expected: list[str]

    @property
    def source(self) -> str:
        return "\n".join(self.input) + "\n"


@dataclass
class Failure:
    """A block whose actual output differs from the expected one."""
    line: int
    input: str
    expected: list[str]
    actual: list[str]


@dataclass
class TranscriptResult:
    """The outcome of a transcript: ``passed``, a unified ``diff`` (empty when passed)."""
    path: str
    passed: bool
    diff: str
    blocks: int
    failures: list[Failure] = field(default_factory=list)
    actual: str = ""            # the transcript with the actual outputs (for --update)
    steps: int = 0              # evaluation steps the inputs took

    def __bool__(self) -> bool:
        return self.passed

    def summary(self) -> str:
        if self.passed:
            return f"{self.path}: ok ({self.blocks} inputs)"
        return f"{self.path}: FAILED ({len(self.failures)} of {self.blocks} inputs differ)"


def _strip_prompt(line: str, mark: str) -> str:
    rest = line[len(mark):]
    return rest[1:] if rest.startswith(" ") else rest


def _normalize(lines: list[str]) -> list[str]:
    lines = [ln.rstrip() for ln in lines]
    while lines and not lines[-1]:
        lines.pop()
    return lines


class TranscriptFormatError(ValueError):
    """A file that is no braidlang transcript (GAP's own, with ``gap>`` prompts)."""


def parse_transcript(text: str) -> list[Block]:
    """The input blocks of a transcript with their expected output.

    >>> [(b.line, b.input, b.expected) for b in parse_transcript("# c\\nbrd> 1;\\n1\\nbrd> [\\n> 2];\\n[ 2 ]\\n")]
    [(2, ['1;'], ['1']), (4, ['[', '2];'], ['[ 2 ]'])]
    >>> parse_transcript("gap> 1;\\n1\\n")
    Traceback (most recent call last):
    ...
    braidlang.transcript.TranscriptFormatError: no 'brd> ' input lines, only GAP's 'gap> ' prompts: write 'brd> ' for the inputs of a braidlang transcript
    """
    lines = text.splitlines()
    if not any(ln.startswith(PROMPT_MARK) for ln in lines) and any(ln.startswith("gap>") for ln in lines):
        # GAP's own .tst files: every line would be commentary, and the file would pass
        raise TranscriptFormatError(f"no '{PROMPT_MARK} ' input lines, only GAP's 'gap> ' prompts: "
                                    f"write '{PROMPT_MARK} ' for the inputs of a braidlang transcript")
    blocks: list[Block] = []
    i = 0
    while i < len(lines) and not lines[i].startswith(PROMPT_MARK):
        i += 1  # the preamble is commentary
    while i < len(lines):
        start = i
        inp = [_strip_prompt(lines[i], PROMPT_MARK)]
        i += 1
        while i < len(lines) and lines[i].startswith(CONT_MARK):
            inp.append(_strip_prompt(lines[i], CONT_MARK))
            i += 1
        out_start = i
        while i < len(lines) and not lines[i].startswith(PROMPT_MARK):
            i += 1
        end = _compared_end(lines, out_start, i)
        blocks.append(Block(start + 1, inp, out_start, end, _normalize(lines[out_start:end])))
    return blocks


def _compared_end(lines: list[str], start: int, stop: int) -> int:
    """End of the compared output: without trailing blanks and a closing comment paragraph."""
    end = stop
    while end > start and not lines[end - 1].strip():
        end -= 1
    j = end
    while j > start and lines[j - 1].startswith("#"):
        j -= 1
    if j < end and (j == start or not lines[j - 1].strip()):
        end = j
        while end > start and not lines[end - 1].strip():
            end -= 1
    return end


def run_transcript_text(text: str, path: str = "<transcript>", session=None, *,
                        file_positions: bool = False, deadline: float | None = None,
                        max_steps: int | None = None) -> TranscriptResult:
    """Run a transcript given as text; ``session`` defaults to a fresh one.

    The session's ``out`` must be the capturing stream, so a caller-made session
    is only useful together with :func:`capture_session`.  Errors read as the
    REPL shows them (``<stdin>:1:5: error: ...``, each input from line 1);
    with ``file_positions`` they name ``path`` and the line in the transcript
    (``t.tst:12:5: error: ...``), as files run by :func:`run_transcript` do.

    A Ctrl-C stops the whole transcript (KeyboardInterrupt), not only the
    input it hit, which the session turns into an ``interrupted`` error.
    ``deadline`` (a ``time.monotonic()`` value) and ``max_steps`` bound the
    whole transcript, not each input: ``Test`` inside a capped session passes
    the caller's limits on.  Past either, the run stops with ``_Timeout`` /
    :class:`TranscriptLimitError`.

    >>> r = run_transcript_text("# c\\nbrd> 1/0;\\n", "t.tst", file_positions=True)
    >>> r.failures[0].actual[0]
    't.tst:2:3: error: division by zero'
    >>> run_transcript_text("brd> 1;\\n1\\nbrd> quit;\\nbrd> 2;\\n3\\n").summary()
    '<transcript>: ok (1 inputs)'
    """
    blocks = parse_transcript(text)
    if session is None:
        session, capture = capture_session(path)
    else:
        capture = session.out
    lines = text.splitlines()
    actual_lines = list(lines)
    failures: list[Failure] = []
    # Replace expected outputs by actual ones from the bottom up, so indices stay valid.
    replacements: list[tuple[int, int, list[str]]] = []
    ran = 0  # the inputs compared (not those after a quit;)
    used = 0  # evaluation steps of the inputs so far (for max_steps)
    with InterruptWatch(chain=True) as watch:  # a Ctrl-C also reaches the caller's watch
        for block in blocks:
            if is_quit(block.source):
                break
            _cap(session, deadline, max_steps, used)
            interp = getattr(session, "interp", None)
            if interp is not None:  # a ?Name input runs nothing: count from 0 each time
                interp.steps = 0
            buf = capture.stream
            buf.seek(0)
            buf.truncate()
            capture.at_line_start = True
            if file_positions:  # blank lines up to the input's own line in the file
                evaluate(session, "\n" * (block.line - 1) + block.source, capture, name=path)
            else:
                evaluate(session, block.source, capture)
            # the session has turned a Ctrl-C into an "interrupted" error: stop here
            if watch.hit:
                raise KeyboardInterrupt
            used += getattr(interp, "steps", 0)
            ran += 1
            capture.newline_if_needed()
            got = _normalize(buf.getvalue().splitlines())
            if got != block.expected:
                failures.append(Failure(block.line, block.source, block.expected, got))
                replacements.append((block.output_start, block.output_end, got))
            if quit_requested(session):
                break
    _cap(session, deadline, max_steps, used, final=True)
    for start, end, got in reversed(replacements):
        actual_lines[start:end] = got
    diff = ""
    if failures:
        diff = "".join(difflib.unified_diff(
            [ln + "\n" for ln in lines], [ln + "\n" for ln in actual_lines],
            fromfile=path, tofile=f"{path} (actual)"))
    actual = "\n".join(actual_lines) + ("\n" if actual_lines else "")
    return TranscriptResult(path, not failures, diff, ran, failures, actual, steps=used)


class TranscriptLimitError(ValueError):
    """A transcript run by ``Test`` used up the caller's evaluation steps."""


def _cap(session, deadline: float | None, max_steps: int | None, used: int,
         final: bool = False) -> None:
    """Give the next input what is left of the limits of the whole run; past
    them, stop (``final``: after the last input, only check)."""
    if deadline is not None:
        import time

        from .session import _Timeout
        left = deadline - time.monotonic()
        if left <= 0:
            raise _Timeout()
        if not final:
            session.max_seconds = left
    if max_steps is not None:
        if used > max_steps or (used == max_steps and not final):
            raise TranscriptLimitError(f"evaluation step limit exceeded ({max_steps} steps)")
        if not final:
            session.max_steps = max_steps - used


def capture_session(path: str, **options):
    """A fresh session that prints into a buffer, finding ``Read`` files next to ``path``."""
    from .session import Session

    capture = OutputTracker(io.StringIO())
    folder = os.path.dirname(os.path.abspath(path))
    session = Session(out=capture, search_path=[folder], **options)
    return session, capture


def run_transcript(path: str, *, deadline: float | None = None, steps: int | None = None,
                   **session_options) -> TranscriptResult:
    """Run the transcript in file ``path`` in a fresh session and compare outputs.
    Errors name the file and their line in it (``path:LINE:COLUMN: error:``).

    ``session_options`` go to :class:`~braidlang.session.Session` (e.g.
    ``max_seconds=10``, a limit for each input); ``deadline`` and ``steps``
    bound the whole transcript (:func:`run_transcript_text`'s ``deadline`` and
    ``max_steps``).
    """
    text = script_text.read(path)
    session, _ = capture_session(path, **session_options)
    return run_transcript_text(text, path, session, file_positions=True, deadline=deadline,
                               max_steps=steps)


def transcript_files(paths) -> list[str]:
    """Expand directories to the ``.tst`` files under them (sorted); files stay as given.

    >>> transcript_files(["a.tst"])
    ['a.tst']
    """
    found: list[str] = []
    for p in paths:
        if os.path.isdir(p):
            for folder, _dirs, files in sorted(os.walk(p)):
                found += [os.path.join(folder, f) for f in sorted(files) if f.endswith(".tst")]
        else:
            found.append(p)
    return found


def test_builtin(session, path: str) -> bool:
    """The ``Test("file.tst")`` builtin: run a transcript, print its diff, return whether it passed.

    The transcript runs in a fresh session with the caller's file access
    setting and within what is left of the caller's limits (``max_steps``,
    ``max_seconds``): its steps count as the caller's, and past either limit
    ``Test`` stops with the caller's error instead of returning.  Relative
    paths are taken from the caller's working directory.
    """
    import signal
    import time

    options = {}
    if getattr(session, "file_access", True) is False:
        options["file_access"] = False
    interp = getattr(session, "interp", None)
    deadline = getattr(interp, "deadline", None)
    steps = None
    if getattr(session, "max_steps", None) is not None and interp is not None:
        steps = max(session.max_steps - interp.steps, 0)
    # the inner session's own alarm replaces the caller's and cancels it on the
    # way out: note the caller's, to set it again for the time that is left
    alarm = 0.0
    if deadline is not None and hasattr(signal, "getitimer"):
        alarm = signal.getitimer(signal.ITIMER_REAL)[0]
    started = time.monotonic()
    try:
        result = run_transcript(path, deadline=deadline, steps=steps, **options)
    except TranscriptLimitError:  # name the caller's limit, not what was left of it
        interp.steps = session.max_steps + 1
        raise TranscriptLimitError(f"evaluation step limit exceeded ({session.max_steps} steps) "
                                   f"in {path}") from None
    finally:
        if alarm > 0 and signal.getitimer(signal.ITIMER_REAL)[0] == 0:
            signal.setitimer(signal.ITIMER_REAL, max(alarm - (time.monotonic() - started), 0.001))
    if steps is not None:
        interp.steps += result.steps
    if not result.passed:
        text = result.diff if result.diff.endswith("\n") else result.diff + "\n"
        write = getattr(session, "write", None)  # Session.write honours its `out`
        if write is not None:
            write(text)
        else:
            (getattr(session, "out", None) or sys.stdout).write(text)
    return result.passed


test_builtin.__test__ = False  # pytest: not a test despite its name

__all__ = ["Block", "Failure", "TranscriptResult", "TranscriptLimitError", "TranscriptFormatError",
           "parse_transcript",
           "run_transcript", "run_transcript_text", "capture_session", "transcript_files", "test_builtin"]

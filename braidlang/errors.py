"""The one exception class braidlang users see.

Every parse error and runtime error of the language is a :class:`BraidlangError`
carrying the message, the source span, the offending source line and GAP's
"called from" stack; ``str(err)`` is the formatted text the command line prints.

>>> e = BraidlangError("expected ';'", file="a.brd", line=2, column=5,
...                    source_line="x := 1 y;")
>>> print(e)
a.brd:2:5: error: expected ';'
x := 1 y;
    ^
"""
from __future__ import annotations


#: A deep stack (the recursion trap's 2000 frames) shows only its innermost
#: and outermost "called from" lines, as GAP's backtrace does.
STACK_HEAD = 5
STACK_TAIL = 5


def shown_stack(stack: list[str]) -> list[str]:
    """The "called from" lines to print: all of them, or the first and last few
    around a line that counts the others.

    >>> shown_stack([f"called from f{i}" for i in range(20)])[4:7]
    ['called from f4', '... 10 more calls ...', 'called from f15']
    """
    if len(stack) <= STACK_HEAD + STACK_TAIL + 1:
        return list(stack)
    hidden = len(stack) - STACK_HEAD - STACK_TAIL
    return stack[:STACK_HEAD] + [f"... {hidden} more calls ..."] + stack[-STACK_TAIL:]


class BraidlangError(Exception):
    """A braidlang error with its position.

    ``line``/``column`` are 1-based; ``end_line``/``end_column`` mark the end of
    the span (``end_column`` is one past the last character).  ``stack`` lists
    the GAP-style "called from" frames, innermost first.  ``outputs`` holds the
    View text of the statements that ran before the error in
    :meth:`Session.run_interactive`.
    """

    def __init__(self, message: str, *, file: str = "<input>", line: int = 0, column: int = 0,
                 end_line: int | None = None, end_column: int | None = None,
                 source_line: str | None = None, stack: list[str] | None = None):
        super().__init__(message)
        self.message = message
        self.file = file
        self.line = line
        self.column = column
        self.end_line = line if end_line is None else end_line
        self.end_column = (column + 1) if end_column is None else end_column
        self.source_line = source_line
        self.stack: list[str] = list(stack or [])
        self.outputs: list[str] = []

    @property
    def span(self) -> tuple[str, int, int, int, int]:
        """(file, line, column, end_line, end_column)."""
        return (self.file, self.line, self.column, self.end_line, self.end_column)

    def formatted(self) -> str:
        """``FILE:LINE:COLUMN: error: MESSAGE``, the source line, a caret under
        the span, then the "called from" frames (a long stack shortened, see
        :func:`shown_stack`; ``stack`` keeps them all)."""
        head = f"{self.file}:{self.line}:{self.column}: error: {self.message}"
        lines = [head]
        if self.source_line is not None and self.line > 0:
            src = self.source_line.rstrip("\n")
            lines.append(src)
            start = max(self.column, 1)
            if self.end_line == self.line and self.end_column > start:
                width = min(self.end_column, len(src) + 1) - start
            else:
                width = 1
            # keep tabs, and two columns for a wide character (CJK), so the
            # caret lines up under the source in a terminal
            pad = "".join(c if c == "\t" else " " * _cells(c) for c in src[:start - 1])
            under = sum(_cells(c) for c in src[start - 1:start - 1 + max(width, 1)])
            lines.append(pad + "^" * (under or max(width, 1)))  # past the end: the width
        lines.extend(shown_stack(self.stack))
        return "\n".join(lines)

    def __str__(self) -> str:
        return self.formatted()

    def __reduce__(self):  # picklable with its fields (multiprocessing, hypothesis)
        return (_rebuild, (self.message, self.__dict__))


def _cells(c: str) -> int:
    """The terminal columns of a character: 2 for East Asian wide ones, 0 for
    combining marks, else 1."""
    import unicodedata
    if unicodedata.combining(c):
        return 0
    return 2 if unicodedata.east_asian_width(c) in ("W", "F") else 1


def _rebuild(message: str, state: dict) -> BraidlangError:
    e = BraidlangError(message)
    e.__dict__.update(state)
    return e

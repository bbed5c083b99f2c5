"""Progress bars for long computations, on standard error only and only when
it is a terminal: scripts that pipe or capture output see nothing.

Calls are cheap enough for inner loops: :meth:`Progress.advance` adds to a
counter and looks at the clock only every ``check_every`` calls (adapted so
that it happens about every 10 ms, never when the bar is off); the bar is
redrawn at most ``1 / rate`` times a second, and not at all during the first
``delay`` seconds (short work stays silent).  Bars nest: an inner bar shows
its parents' labels in front of its own.  Ctrl-C (``KeyboardInterrupt``) or
any other exception clears the bar and propagates unchanged.

>>> with progress("squares", total=1000) as p:   # silent: not a terminal here
...     for _ in range(1000):
...         p.advance()
>>> p.done, p.total
(1000, 1000)

Set ``BRAIDLANG_PROGRESS=0`` to turn bars off, ``=1`` to draw them even when
standard error is not a terminal (for testing).
"""
from __future__ import annotations

import os
import shutil
import sys
import time
from typing import IO, Iterable, Iterator, TypeVar

T = TypeVar("T")

_stack: list["Progress"] = []  # the active bars, outermost first


def _enabled(stream: IO) -> bool:
    env = os.environ.get("BRAIDLANG_PROGRESS", "").strip().lower()
    if env in ("0", "no", "false", "off"):
        return False
    if env in ("1", "yes", "true", "on", "always"):
        return True
    try:
        return stream.isatty()
    except (AttributeError, ValueError):
        return False


class Progress:
    """One bar: ``label``, ``done`` of ``total`` (None when unknown) and an
    optional ``message``.  Use it through :func:`progress`."""

    __slots__ = ("label", "total", "done", "message", "stream", "active", "rate", "delay",
                 "check_every", "_next_check", "_start", "_last_draw", "_drawn", "_width", "_last_tick",
                 "_cols")

    def __init__(self, label: str, total: int | None = None, *, stream: IO | None = None,
                 enabled: bool | None = None, rate: float = 10.0, delay: float = 0.5,
                 check_every: int = 1):
        self.label = label
        self.total = total
        self.done = 0
        self.message = ""
        self.stream = stream if stream is not None else sys.stderr
        self.active = _enabled(self.stream) if enabled is None else enabled
        self.rate = rate
        self.delay = delay
        self.check_every = max(1, check_every)
        # when inactive the clock is never read: the check threshold is unreachable
        self._next_check = self.check_every if self.active else float("inf")
        self._start = time.monotonic()
        self._last_draw = 0.0
        self._drawn = False
        self._width = 0
        self._cols = 0  # the terminal's width when the bar was last drawn
        self._last_tick = self._start

    # ------------------------------------------------------------ updates
    def advance(self, k: int = 1) -> None:
        """Count k more units of work done."""
        self.done += k
        if self.done >= self._next_check:
            self._tick()

    def update(self, done: int, total: int | None = None, message: str | None = None) -> None:
        """Set the count (and the total or message) directly."""
        self.done = done
        if total is not None:
            self.total = total
        if message is not None:
            self.message = message
        if self.active:
            self._tick()

    def set_message(self, message: str) -> None:
        self.message = message
        if self.active:
            self._tick()

    def _tick(self) -> None:
        now = time.monotonic()
        # look at the clock about every 10 ms, whatever the cost of one unit of work
        gap = now - self._last_tick
        if gap < 0.005:
            self.check_every = min(1 << 16, self.check_every * 2)
        elif gap > 0.02:
            self.check_every = max(1, self.check_every // 2)
        self._last_tick = now
        self._next_check = self.done + self.check_every
        if now - self._start < self.delay or now - self._last_draw < 1.0 / self.rate:
            return
        self._last_draw = now
        self._draw(now)

    # ------------------------------------------------------------ drawing
    def text(self, now: float | None = None, columns: int = 80) -> str:
        """The bar as one line of at most ``columns`` characters."""
        now = time.monotonic() if now is None else now
        chain = [p.label for p in _stack if p is not self and p.active] + [self.label]
        head = " > ".join(chain)
        if self.message:
            head += f" ({self.message})"
        secs = now - self._start
        tail = f" {_count(self.done)}"
        if self.total:
            frac = min(1.0, self.done / self.total)
            tail = f" {100 * frac:3.0f}% {_count(self.done)}/{_count(self.total)}"
            if 0 < frac < 1 and secs > 1:
                tail += f" ~{_duration(secs * (1 - frac) / frac)} left"
        else:
            tail += f" {_duration(secs)}"
        room = columns - len(head) - len(tail) - 4
        if self.total and room >= 10:
            w = min(room, 30)
            fill = int(w * min(1.0, self.done / self.total))
            bar = " [" + "#" * fill + "." * (w - fill) + "]"
        else:
            bar = ""
        if len(head) + len(tail) > columns - 1:
            # a narrow terminal: shorten the labels, keep the count (cutting the
            # line's end hid the numbers, the one thing that moves)
            keep = max(0, columns - 1 - len(tail) - 3)
            head = head[:keep] + "..."
        line = head + bar + tail
        return line[:columns - 1]

    def _draw(self, now: float) -> None:
        try:
            cols = self._cols = _columns(self.stream)
            line = self.text(now, cols)
            pad = " " * max(0, self._width - len(line))
            self.stream.write("\r" + line + pad)
            self.stream.flush()
            self._width = len(line)
            self._drawn = True
        except (OSError, ValueError):  # a closed or broken stream: stop drawing
            self.active = False
            self._next_check = float("inf")

    def clear(self) -> None:
        """Remove the bar from the terminal line."""
        if self._drawn:
            try:
                # blank the terminal's whole line, not just the bar: a Ctrl-C echoes
                # "^C" after the bar, and it stayed in front of the REPL's message
                width = max(self._width, self._cols - 1) if _isatty(self.stream) else self._width
                self.stream.write("\r" + " " * width + "\r")
                self.stream.flush()
            except (OSError, ValueError):
                pass
            self._drawn = False
            self._width = 0

    # ------------------------------------------------------- with-block
    def __enter__(self) -> "Progress":
        for p in _stack:  # the inner bar takes over the line
            p.clear()
        _stack.append(self)
        return self

    def __exit__(self, exc_type, exc, tb) -> bool:
        self.clear()
        if _stack and _stack[-1] is self:
            _stack.pop()
        elif self in _stack:
            _stack.remove(self)
        return False  # never swallow an exception, KeyboardInterrupt included

    def __repr__(self) -> str:
        return f"<progress {self.label!r} {self.done}/{self.total if self.total is not None else '?'}>"


def progress(label: str, total: int | None = None, **kw) -> Progress:
    """A bar to use in a ``with`` block: ``with progress("engine", total=m) as p:
    ... p.advance()``.  Keywords: ``stream`` (default stderr), ``enabled``
    (default: stream is a terminal), ``rate`` (redraws per second), ``delay``
    (seconds before the first draw)."""
    return Progress(label, total, **kw)


def track(items: Iterable[T], label: str, total: int | None = None, **kw) -> Iterator[T]:
    """Iterate over ``items`` with a bar (``total`` defaults to ``len(items)``).

    >>> sum(track(range(5), "adding"))
    10
    """
    if total is None:
        try:
            total = len(items)  # type: ignore[arg-type]
        except TypeError:
            total = None
    with Progress(label, total, **kw) as p:
        for x in items:
            yield x
            p.advance()


def _isatty(stream: IO) -> bool:
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


def _columns(stream: IO) -> int:
    """The width of the terminal the bar is drawn on (``shutil`` asks standard
    output's, which may be a file while standard error is a narrow terminal)."""
    try:
        cols = os.get_terminal_size(stream.fileno()).columns
        if cols > 0:
            return cols
    except (AttributeError, ValueError, OSError):
        pass
    return shutil.get_terminal_size((80, 24)).columns


def _count(n: int) -> str:
    if n >= 10_000_000:
        return f"{n / 1e6:.0f}M"
    if n >= 100_000:
        return f"{n / 1e3:.0f}k"
    return str(n)


def _duration(s: float) -> str:
    if s < 60:
        return f"{s:.0f}s"
    if s < 3600:
        return f"{int(s // 60)}m{int(s % 60):02d}s"
    return f"{int(s // 3600)}h{int(s % 3600 // 60):02d}m"

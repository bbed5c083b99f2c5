"""Progress bars: nothing when the stream is not a terminal, a bar on a
terminal, never anything on stdout, cleared on exit and on Ctrl-C."""
from __future__ import annotations

import io
import sys

import pytest

from braidlang.progress import Progress, progress, track


class FakeTTY(io.StringIO):
    def isatty(self) -> bool:
        return True


@pytest.fixture(autouse=True)
def no_env(monkeypatch):
    monkeypatch.delenv("BRAIDLANG_PROGRESS", raising=False)


def test_silent_when_not_a_terminal(capsys):
    s = io.StringIO()
    with progress("engine", total=100, stream=s, delay=0) as p:
        for _ in range(100):
            p.advance()
    assert s.getvalue() == ""
    assert p.done == 100 and not p.active
    out = capsys.readouterr()
    assert out.out == "" and out.err == ""  # default stream: pytest's stderr is not a tty


def test_bar_on_a_terminal_and_cleared_at_the_end(capsys):
    s = FakeTTY()
    with progress("squares", total=10, stream=s, delay=0, rate=1e9) as p:
        for i in range(10):
            p.advance()
    text = s.getvalue()
    assert "squares" in text and "1/10" in text and "10%" in text
    assert text.startswith("\r")
    # cleared: the last thing written blanks the line and returns the cursor
    last = text.rsplit("\r", 2)
    assert text.endswith("\r") and last[-2].strip() == ""
    assert capsys.readouterr().out == ""


def test_text_of_the_bar():
    p = Progress("planning", total=200, enabled=False)
    p.done = 50
    line = p.text(columns=60)
    assert line.startswith("planning [") and "25%" in line and "50/200" in line
    assert len(line) < 60
    q = Progress("engine", enabled=False)  # no total: a count and the time
    q.done = 1234
    assert q.text(columns=60).startswith("engine 1234 ")
    q.set_message("edge 3 of 9")
    assert "(edge 3 of 9)" in q.text(columns=80)


def test_nested_bars_show_their_parents():
    s = FakeTTY()
    with progress("engine", total=3, stream=s, delay=0, rate=1e9) as outer:
        with progress("squares", total=5, stream=s, delay=0, rate=1e9) as inner:
            inner.advance(5)
            assert inner.text(columns=100).startswith("engine > squares")
        outer.advance()
    assert "engine > squares" in s.getvalue()


def test_keyboard_interrupt_propagates_and_clears():
    s = FakeTTY()
    with pytest.raises(KeyboardInterrupt):
        with progress("long", total=10, stream=s, delay=0, rate=1e9) as p:
            p.advance(3)
            raise KeyboardInterrupt
    assert s.getvalue().endswith("\r")
    # and the stack of bars is empty again
    from braidlang import progress as mod
    assert mod._stack == []


def test_environment_switch(monkeypatch):
    s = FakeTTY()
    monkeypatch.setenv("BRAIDLANG_PROGRESS", "0")
    with progress("x", total=5, stream=s, delay=0) as p:
        p.advance(5)
    assert s.getvalue() == ""
    t = io.StringIO()
    monkeypatch.setenv("BRAIDLANG_PROGRESS", "1")
    with progress("x", total=5, stream=t, delay=0, rate=1e9) as p:
        p.advance(5)
    assert "x" in t.getvalue()


def test_delay_keeps_short_work_silent():
    s = FakeTTY()
    with progress("quick", total=1000, stream=s) as p:  # default delay 0.5 s
        for _ in range(1000):
            p.advance()
    assert s.getvalue() == ""


def test_track_and_update():
    assert list(track(iter([1, 2, 3]), "items")) == [1, 2, 3]
    s = FakeTTY()
    with progress("y", stream=s, delay=0, rate=1e9) as p:
        p.update(7, total=10, message="half")
        assert (p.done, p.total, p.message) == (7, 10, "half")
    assert "70%" in s.getvalue()


def test_broken_stream_stops_drawing():
    class Broken(FakeTTY):
        def write(self, x):
            raise OSError("gone")
    with progress("z", total=3, stream=Broken(), delay=0, rate=1e9) as p:
        p.advance(3)
    assert not p.active


def test_simplified_and_verify_report_their_work(monkeypatch):
    # the long steps of a user's session show bars: Tietze's eliminations and
    # searches, verify's relators, critical squares and generators
    import braidlang.progress as prog
    from braidlang.families import complete_graph
    from braidlang.groups import braid_group
    bars = []

    def recording(label, total=None, **kw):
        bar = Progress(label, total, enabled=False)
        bars.append(bar)
        return bar

    monkeypatch.setattr(prog, "progress", recording)
    B = braid_group(complete_graph(4), 3, discrete=True)
    bars.clear()
    S = B.simplified()
    (tz,) = [b for b in bars if b.label == "simplifying"]
    assert tz.done >= B.num_generators - S.num_generators  # one unit per elimination at least
    assert "generators" in tz.message and "relators" in tz.message
    bars.clear()
    assert B.verify().ok
    (vb,) = [b for b in bars if b.label == "verify"]
    # the last phase counts the generators' classes
    assert vb.message == "the generators' classes" and vb.total == B.num_generators
    assert vb.done == B.num_generators

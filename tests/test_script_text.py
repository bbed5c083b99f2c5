"""Script files that are not UTF-8 text: an error at the line and column of the
first bad byte, with the line and a caret, wherever a script is read (a file
on the command line, ``-``, ``Read``, ``--test`` and ``Test``).  Before, the
command line said "can't decode byte 0xff in position 17", ``Read`` gave no
place in the file, and ``--test`` died with a traceback."""
from __future__ import annotations

import os
import subprocess
import sys

import pytest

from braidlang.errors import BraidlangError
from braidlang.script_text import decode
from braidlang.session import Session

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def _where(data: bytes) -> tuple[int, int, str]:
    with pytest.raises(BraidlangError) as e:
        decode(data, "s.brd")
    return e.value.line, e.value.column, e.value.message


def test_good_text_and_a_byte_order_mark():
    assert decode("x := \"café\";\n".encode(), "s.brd") == 'x := "café";\n'
    assert decode(b"\xef\xbb\xbfx := 1;\n", "s.brd") == "x := 1;\n"


@pytest.mark.parametrize("data, line, column, byte", [
    (b"\xff", 1, 1, 0xFF),
    (b'x := 1;\ny := "caf\xe9";\n', 2, 10, 0xE9),
    # columns count characters, as the parser's do: "é" before the bad byte is one
    ('y := "é'.encode() + b'\xe9";\n', 1, 8, 0xE9),
    (b"\xef\xbb\xbfx\xff", 1, 2, 0xFF),            # the byte order mark is no column
    (b"a;\r\nb;\r\n\x80;\r\n", 3, 1, 0x80),       # Windows line ends
    (b"x := 1;\n\xe2\x82", 2, 1, 0xE2),           # a character cut short at the end
])
def test_the_first_bad_byte_is_placed(data, line, column, byte):
    got_line, got_column, message = _where(data)
    assert (got_line, got_column) == (line, column)
    assert message == f"the file is not UTF-8 text (byte 0x{byte:02x})"


def test_the_error_shows_the_line_with_a_caret():
    with pytest.raises(BraidlangError) as e:
        decode(b'x := 1;\r\ny := "caf\xe9" + 1;\r\n', "s.brd")
    assert e.value.formatted().splitlines() == [
        "s.brd:2:10: error: the file is not UTF-8 text (byte 0xe9)",
        'y := "caf\ufffd" + 1;',
        "         ^"]


def _braidlang(*args: str, cwd, stdin: bytes = b"") -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHONPATH=ROOT)
    return subprocess.run([sys.executable, "-m", "braidlang", *args], input=stdin, cwd=cwd,
                          capture_output=True, env=env, timeout=120)


BAD = b'x := 1;\ny := "caf\xff";\n'
PLACE = 'bad.brd:2:10: error: the file is not UTF-8 text (byte 0xff)\ny := "caf\ufffd";\n         ^\n'


def test_command_line_file_and_stdin(tmp_path):
    (tmp_path / "bad.brd").write_bytes(BAD)
    p = _braidlang("bad.brd", cwd=tmp_path)
    assert (p.returncode, p.stdout, p.stderr.decode()) == (1, b"", PLACE)
    p = _braidlang("-", cwd=tmp_path, stdin=BAD)  # was read through the locale, bad bytes kept
    assert p.returncode == 1
    assert p.stderr.decode().startswith("<stdin>:2:10: error: the input is not UTF-8 text (byte 0xff)")


def test_read_places_the_error_in_the_file_read(tmp_path):
    (tmp_path / "bad.brd").write_bytes(BAD)
    (tmp_path / "main.brd").write_text('Read("bad.brd");\n')
    p = _braidlang("main.brd", cwd=tmp_path)
    assert (p.returncode, p.stderr.decode()) == (1, PLACE)  # was main.brd:1:1, no place in bad.brd
    s = Session()
    with pytest.raises(BraidlangError) as e:
        s.run(f'Read("{tmp_path / "bad.brd"}");')
    assert (e.value.file, e.value.line, e.value.column) == (str(tmp_path / "bad.brd"), 2, 10)
    assert s.run("1 + 1;") == 2  # the session goes on


def test_transcripts_that_are_not_utf8(tmp_path):
    (tmp_path / "bad.tst").write_bytes(b'brd> x := 1;\n1\nbrd> "caf\xff";\n')
    p = _braidlang("--test", "bad.tst", cwd=tmp_path)  # was a traceback from the decoder
    err = p.stderr.decode()
    assert p.returncode == 1 and "Traceback" not in err
    assert err.startswith("bad.tst:3:10: error: the file is not UTF-8 text (byte 0xff)\n")
    (tmp_path / "t.brd").write_text('Test("bad.tst");\n')
    p = _braidlang("t.brd", cwd=tmp_path)
    assert p.returncode == 1
    assert p.stderr.decode().startswith("bad.tst:3:10: error: the file is not UTF-8 text (byte 0xff)")

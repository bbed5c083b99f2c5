"""The text of a script file: UTF-8, a byte order mark dropped, and bytes
that are not UTF-8 reported where they are.

Scripts (``braidlang FILE``, ``Read``, transcripts for ``--test`` and
``Test``) are UTF-8.  A file that is not gets an error naming its line and
column, with the line and a caret under the first bad byte, as a parse error
does, instead of a decoder's byte offset or a traceback.

>>> decode(b"\\xef\\xbb\\xbfx := 1;\\n", "a.brd")
'x := 1;\\n'
>>> print(decode(b'x := 1;\\ny := "caf\\xe9";\\n', "a.brd"))
Traceback (most recent call last):
...
braidlang.errors.BraidlangError: a.brd:2:10: error: the file is not UTF-8 text (byte 0xe9)
y := "caf\ufffd";
         ^
"""
from __future__ import annotations

import codecs
from pathlib import Path

from .errors import BraidlangError


def decode(data: bytes, file: str, what: str = "file") -> str:
    """``data`` as text; a :class:`BraidlangError` at the first byte that is
    not UTF-8 (its line and column counted in characters, as the parser
    counts), saying "the ``what`` is not UTF-8 text"."""
    if data.startswith(codecs.BOM_UTF8):  # Windows editors write one; it is no character
        data = data[len(codecs.BOM_UTF8):]
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise not_utf8(data, e.start, file, what) from None


def not_utf8(data: bytes, pos: int, file: str, what: str = "file", *, first_line: int = 1,
             note: str = "") -> BraidlangError:
    """The error for the byte at offset ``pos`` of ``data``, whose first line
    is line ``first_line`` of ``file``; ``note`` is added to the message."""
    start = data.rfind(b"\n", 0, pos) + 1
    end = data.find(b"\n", pos)
    end = len(data) if end < 0 else end
    column = len(data[start:pos].decode("utf-8", errors="replace")) + 1
    shown = data[start:end].decode("utf-8", errors="replace").rstrip("\r")
    return BraidlangError(f"the {what} is not UTF-8 text (byte 0x{data[pos]:02x}){note}", file=file,
                          line=first_line + data.count(b"\n", 0, pos), column=column,
                          source_line=shown)


def read(path: str | Path, file: str | None = None) -> str:
    """The text of the script at ``path`` (``file`` names it in errors; the
    path by default).  ``OSError`` when it cannot be opened."""
    return decode(Path(path).read_bytes(), str(path) if file is None else file)

"""The command line's own messages: --help, usage errors, a transcript run as a script (QA item 6)."""
from __future__ import annotations

import re

import pytest

from braidlang.cli import USAGE, main
from braidlang.errors import BraidlangError
from braidlang.session import Session


CALLS = ['Read("x")', 'Import("x")', 'ImportEdgeList("x")', 'Export(1, "x")', 'PrintTo("x", 1)',
         'AppendTo("x", 1)', 'Draw(1, "x.svg")', 'Animate(1, "x.gif")', 'GeneratorSheet(1, "x.svg")',
         'Test("x.tst")']


def test_help_lists_every_builtin_no_file_access_forbids():
    # the text of --help next to what the session really refuses
    text = USAGE[USAGE.index("--no-file-access"):USAGE.index("--max-steps")]
    listed = set(re.findall(r"\b[A-Z][A-Za-z]+\b", text))
    s = Session(file_access=False)
    refused = set()
    for call in CALLS:
        with pytest.raises(BraidlangError) as e:
            s.run(call + ";")
        if "file access is switched off" in e.value.message:
            refused.add(call.split("(")[0])
    assert len(refused) == len(CALLS)
    assert listed == refused


@pytest.mark.parametrize("argv", [["--frobnicate"], ["-e"], ["--max-steps", "x"], ["--test"]])
def test_a_usage_error_is_two_lines_not_the_whole_help(argv, capsys):
    assert main(argv) == 2
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert len(lines) == 2 and lines[0].startswith("braidlang: ")
    assert lines[1] == "see 'braidlang --help' for the options"
    assert captured.out == ""


def test_a_transcript_run_as_a_script_suggests_test(tmp_path, capsys):
    t = tmp_path / "a.tst"
    t.write_text("brd> 1 + 1;\n2\n")
    assert main([str(t)]) == 1
    err = capsys.readouterr().err
    assert err.splitlines()[-1] == f"braidlang: {t} is a transcript: run it with braidlang --test {t}"
    assert main(["--test", str(t)]) == 0


def test_no_transcript_hint_for_a_script(tmp_path, capsys):
    b = tmp_path / "a.brd"
    b.write_text("x := ;\n")
    assert main([str(b)]) == 1
    assert "--test" not in capsys.readouterr().err

"""Walkthrough 7 (language): a keyword where the parser expects none (a
stray 'fi;', 'end;' after a broken function in a pipe) is a syntax error, not
"Variable: 'fi' must have a value"; the --json example of CLI.md is what the
command prints."""
import io
import os
import re
import subprocess
import sys

import pytest

from braidlang.errors import BraidlangError
from braidlang.session import Session

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def error(src):
    with pytest.raises(BraidlangError) as e:
        Session(out=io.StringIO()).run(src, "t.brd")
    return e.value


@pytest.mark.parametrize("src, col, expected", [
    ("end;", 1, "unexpected 'end': it closes a 'function' or a 'graph' block, but none is open here"),
    ("fi;", 1, "unexpected 'fi': it closes an 'if', but none is open here"),
    ("x := 1;; od;", 10, "unexpected 'od': it closes a 'for' or 'while' loop, but none is open here"),
    ("x := 1;; if x = 1 then Print(1); fi; fi;", 38,
     "unexpected 'fi': it closes an 'if', but none is open here"),
    ("until;", 1, "unexpected 'until': it closes a 'repeat' loop, but none is open here"),
    ("f := function(then) return 1; end;", 15, "'then' is a keyword and cannot be used as a name here"),
    ("for do in [1] do od;", 5, "'do' is a keyword and cannot be used as a name here"),
    ("f := function() local else; end;", 23, "'else' is a keyword and cannot be used as a name here"),
    ("x := in -> 1;", 6, "'in' is a keyword and cannot be used as a name here"),
])
def test_keywords_are_not_names(src, col, expected):
    e = error(src)
    assert e.message == expected
    assert (e.file, e.line, e.column) == ("t.brd", 1, col)


def test_graph_words_and_last_stay_names():
    s = Session(out=io.StringIO())
    assert s.run("edge := 3;; cycle := edge + 1;; cycle;") == 4
    assert s.run_interactive("7;; last;") == ["7"]


def test_a_broken_function_in_a_pipe_does_not_blame_a_variable_end():
    r = subprocess.run([sys.executable, "-m", "braidlang"],
                       input="f := function(x)\n  return x +;\nend;\n2;\n",
                       capture_output=True, text=True, timeout=60)
    assert r.stdout == "2\n"
    assert "Variable: 'end'" not in r.stderr
    assert "<stdin>:3:1: error: unexpected 'end': it closes a 'function' or a 'graph' block, " \
           "but none is open here\nend;\n^^^\n" in r.stderr


def test_cli_doc_json_example_is_what_braidlang_prints():
    text = open(os.path.join(ROOT, "docs", "CLI.md"), encoding="utf-8").read()
    m = re.search(r"    \$ braidlang --json -e '([^']*)'\n((?:    .*\n)+)", text)
    assert m, "the --json example is missing from docs/CLI.md"
    expected = "".join(line[4:] + "\n" for line in m.group(2).splitlines())
    r = subprocess.run([sys.executable, "-m", "braidlang", "--json", "-e", m.group(1)],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert r.stdout == expected

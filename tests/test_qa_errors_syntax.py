"""Syntax errors a user meets early: decimals, chained comparisons, unclosed blocks (QA items 3-5)."""
from __future__ import annotations

import pytest

from braidlang.errors import BraidlangError
from braidlang.language.parser import is_complete, parse
from braidlang.session import Session


def syntax_error(src: str) -> BraidlangError:
    with pytest.raises(BraidlangError) as e:
        parse(src, "f.brd")
    return e.value


def caret(err: BraidlangError) -> tuple[int, int]:
    """Where the caret line of the formatted error starts and how wide it is."""
    line = err.formatted().splitlines()[2]
    return line.index("^"), line.count("^")


# --- decimals ------------------------------------------------------------------

@pytest.mark.parametrize("src, exact, col, width", [
    ("x := 1.5;", "3/2", 6, 3),
    ("L := [1, 2];; L[1.5];", "3/2", 17, 3),
    ("x := 0.25 + 1;", "1/4", 6, 4),
    ("x := -2.0;", "2", 7, 3),
])
def test_a_decimal_is_a_syntax_error_with_its_exact_value(src, exact, col, width):
    err = syntax_error(src)
    assert err.message == (f"decimal numbers are not part of the language: write {exact} "
                           "(numbers are exact integers and rationals)")
    assert (err.line, err.column) == (1, col)
    assert caret(err) == (col - 1, width)


def test_a_decimal_is_reported_before_anything_runs():
    s = Session()
    with pytest.raises(BraidlangError) as e:
        s.run('Print("ran");\nx := 1.5;', "d.brd")
    assert (e.value.line, e.value.column) == (2, 6) and "decimal" in e.value.message
    assert "x" not in s.interp.globals


@pytest.mark.parametrize("src", ["x := 1.5e3;", "x := 2.;", "x := .5;"])
def test_other_decimal_spellings_get_a_hint(src):
    err = syntax_error(src)
    assert err.message.endswith("(decimal numbers are not part of the language: numbers are "
                                "exact integers and rationals, write 3/2 for 1.5)")


def test_record_components_named_by_numbers_still_work():
    s = Session()
    assert s.run("r := rec(1 := rec(5 := 3));; r.1.5;") == 3
    with pytest.raises(BraidlangError) as e:  # no decimal here: the run-time message stays
        s.run("x := 1 .5;")
    assert "expected a record" in e.value.message


# --- chained comparisons -----------------------------------------------------------

@pytest.mark.parametrize("src, op, col", [
    ("x := 1 < 2 < 3;", "<", 12),
    ("x := a = b = c;", "=", 12),
    ("x := a <= b >= c;", ">=", 13),
    ("x := a in L in M;", "in", 13),
    ("if 1 < x < 3 then fi;", "<", 10),
])
def test_chained_comparison_has_a_hint(src, op, col):
    err = syntax_error(src)
    assert f"but found '{op}' (comparisons do not chain, as in GAP: write a < b and b < c)" in err.message
    assert (err.line, err.column) == (1, col)


def test_no_chain_hint_where_no_comparison_came_before():
    assert "chain" not in syntax_error("x := < 3;").message
    assert "chain" not in syntax_error("x := rec(a = 1);").message
    assert "chain" not in syntax_error("G := graph segment a < b; end;").message
    assert "write = to compare" in syntax_error("x == 1;").message


# --- unclosed blocks ----------------------------------------------------------------

def test_unclosed_function_names_its_opener_and_points_at_the_last_text():
    err = syntax_error("f := function(x)\n  return x;\n\n")
    assert err.message == ("expected ';', a statement or 'end' but found end of input "
                           "(the 'function' at line 1, column 6 is not closed by 'end')")
    assert (err.line, err.column) == (2, 12)
    assert err.formatted().splitlines()[1:] == ["  return x;", "           ^"]


def test_unclosed_inner_block_is_the_one_named():
    err = syntax_error("f := function(x)\n  for i in [1..3] do\n    Print(i);\n")
    assert "(the 'for' at line 2, column 3 is not closed by 'od')" in err.message
    # closed blocks inside do not count
    err = syntax_error("f := function(x)\n  for i in [1..3] do\n    Print(i);\n  od;\n")
    assert "(the 'function' at line 1, column 6 is not closed by 'end')" in err.message


@pytest.mark.parametrize("src, opener, closer", [
    ("G := graph\n  segment a - b;\n", "graph", "end"),
    ("if x then y := 1;", "if", "fi"),
    ("repeat x := 1;", "repeat", "until"),
    ("x := [1, 2", "[", "]"),
    ("x := f(1,\n 2", "(", ")"),
])
def test_each_kind_of_opener_is_named(src, opener, closer):
    err = syntax_error(src)
    assert err.message.endswith(f"(the '{opener}' at line 1, column {src.index(opener) + 1} "
                                f"is not closed by '{closer}')")


def test_a_statement_inside_a_graph_block_asks_for_its_end():
    err = syntax_error("G := graph\n  segment a - b;\nB := BraidGroup(G, 2);\n")
    assert err.message.endswith("(is the 'graph' at line 1, column 6 missing its 'end'?)")
    assert (err.line, err.column) == (3, 1)
    # a misspelt step is not a missing 'end'
    assert "missing" not in syntax_error("G := graph segment a - b; foo; end;").message


def test_the_repl_still_waits_for_the_rest_of_a_block():
    assert not is_complete("f := function(x)\n  return x;\n")
    assert not is_complete("x := [1, 2")

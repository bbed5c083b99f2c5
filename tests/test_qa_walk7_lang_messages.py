"""Walkthrough 7 (language): error messages say what was expected (the usage
line of a builtin called with the wrong number of arguments, a close name for
a misspelt one, GAP's [1,,3] and Append on a string explained), values of
Python leak no more (RandomSource), and GAP's everyday IsEvenInt, AddSet,
PositionMaximum, ... exist."""
import io
import subprocess
import sys

import pytest

from braidlang.errors import BraidlangError
from braidlang.session import Session


def S():
    return Session(out=io.StringIO())


def shown(src):
    return S().run_interactive(src)


def error(src):
    with pytest.raises(BraidlangError) as e:
        S().run_interactive(src)
    return e.value


def message(src):
    return error(src).message


# ------------------------------------------- wrong numbers of arguments
@pytest.mark.parametrize("src, expected", [
    ("AbelianInvariants();", "AbelianInvariants: wrong number of arguments (0); usage: "
                             "AbelianInvariants(B) or AbelianInvariants(FirstHomology(G, n))"),
    ("Add([1]);", "Add: wrong number of arguments (1); usage: Add(L, x) or Add(L, x, pos)"),
    ("Degree(Triod(), \"v\", 3);", "Degree: wrong number of arguments (3); usage: Degree(G, v)"),
    ("EmptyGraph(1);", "EmptyGraph: wrong number of arguments (1); usage: EmptyGraph()"),
    ("Display();", "Display: wrong number of arguments (0); usage: Display(obj)"),
])
def test_wrong_argument_counts_show_the_usage(src, expected):
    e = error(src)
    assert e.message == expected
    assert (e.line, e.column) == (1, 1)


def test_display_with_no_argument_used_to_print_nothing():
    out = io.StringIO()
    s = Session(out=out)
    with pytest.raises(BraidlangError):
        s.run("Display();")
    assert out.getvalue() == ""


# -------------------------------------------------------- misspelt names
@pytest.mark.parametrize("src, expected", [
    ("Prnt(1);", "Variable: 'Prnt' must have a value (did you mean Print?)"),
    ("length([1]);", "Variable: 'length' must have a value (did you mean Length?)"),
    ("triod();", "Variable: 'triod' must have a value (did you mean Triod?)"),  # stdlib
    ("GenratorsOfGroup(1);", "Variable: 'GenratorsOfGroup' must have a value "
                             "(did you mean GeneratorsOfGroup?)"),
    ("myvar := 1;; myvr;", "Variable: 'myvr' must have a value (did you mean myvar?)"),
    ("z;", "Variable: 'z' must have a value"),             # short names: no guess
    ("Frobnicate(1);", "Variable: 'Frobnicate' must have a value"),
])
def test_unknown_names_suggest_a_close_one(src, expected):
    assert message(src) == expected


def test_a_local_name_is_suggested_inside_a_function():
    assert message("f := function() local total; total := 1; return totl; end;; f();") == \
        "Variable: 'totl' must have a value (did you mean total?)"


# ------------------------------------------------------- GAP habits
def test_list_with_an_empty_entry_is_a_list_with_a_hole():
    # GAP's [1,,3] (it was a syntax error with a hint; walk 10 made it GAP's list)
    assert shown("[1,,3];") == ["[ 1,, 3 ]"]
    assert shown("L := [1,,3];; IsBound(L[2]);") == ["false"]
    # not inside a call's arguments
    assert message("f(1,,3);") == "expected an expression but found ','"
    assert (error("f(1,,3);").line, error("f(1,,3);").column) == (1, 5)


def test_append_to_a_string_says_strings_do_not_change():
    assert message('s := "";; Append(s, "x");') == (
        "Append: Append's first argument is a string, and strings cannot be changed in place "
        '(unlike GAP); build a new one: s := Concatenation(s, "more")')
    assert message('s := "ab";; Sort(s);') == (
        "Sort: Sort's first argument is a string, and strings cannot be changed in place (unlike GAP)")


def test_random_source_shows_no_python_values():
    assert shown('RandomSource(); RandomSource("ab"); RandomSource(3);') == [
        "<random source>", '<random source with seed "ab">', "<random source with seed 3>"]
    assert message("RandomSource(true);") == \
        "RandomSource: the seed must be an integer or a string, not a boolean"


# --------------------------------------------- GAP's everyday functions
@pytest.mark.parametrize("src, expected", [
    ("IsEvenInt(4); IsEvenInt(-3); IsOddInt(-3); IsEvenInt(1/2);", ["true", "false", "true", "false"]),
    ('IsPosInt(0); IsPosInt(5); IsPosInt("a");', ["false", "true", "false"]),
    ("IsSortedList([1, 2, 2]); IsSSortedList([1, 2, 2]); IsSSortedList(Set([3, 1]));",
     ["true", "false", "true"]),
    ("IsDuplicateFree([1, 2, 1]); IsDuplicateFreeList([1, 2]);", ["false", "true"]),
    ("S := [1, 3];; AddSet(S, 2);; AddSet(S, 3);; S; RemoveSet(S, 1);; S;",
     ["[ 1, 2, 3 ]", "[ 2, 3 ]"]),
    ("S := [];; AddSet(S, Triod());; AddSet(S, Triod());; Length(S);", ["1"]),
    ("PositionsProperty([1, 2, 3, 4], IsEvenInt);", ["[ 2, 4 ]"]),
    ('PositionMaximum([3, 7, 7, 1]); PositionMinimum([3, 7, 1, 1]); '
     'PositionMaximum(["a", "bb"], Length); PositionMaximum([]);', ["2", "3", "2", "fail"]),
    ('PositionSublist("abcabc", "ca"); PositionSublist([1, 2, 3, 2, 3], [2, 3], 2); '
     'PositionSublist("abc", "z");', ["3", "4", "fail"]),
    ("L := [1, 2];; L[5] := 3;; Compacted(L); Iterated([1, 2, 3, 4], {a, b} -> a * b);",
     ["[ 1, 2, 3 ]", "24"]),
    ("RootInt(17); RootInt(27, 3); RootInt(-27, 3); RootInt(10^40, 5);",
     ["4", "3", "-3", "100000000"]),
    ("LogInt(1000, 10); LogInt(999, 10); PowerMod(2, 10, 1000); PowerMod(3, -1, 7);",
     ["3", "2", "24", "5"]),
    ("DivisorsInt(12); DivisorsInt(-7); DivisorsInt(1);", ["[ 1, 2, 3, 4, 6, 12 ]", "[ 1, 7 ]", "[ 1 ]"]),
])
def test_gap_everyday_functions(src, expected):
    assert shown(src) == expected


@pytest.mark.parametrize("src, expected", [
    ('IsEvenInt("a");', "IsEvenInt: IsEvenInt's argument must be an integer, not a string"),
    ("AddSet([3, 1], 2);", "AddSet: AddSet's first argument must be a set (strictly sorted, as Set makes it)"),
    ("LogInt(0, 2);", "LogInt: LogInt needs n >= 1 and base >= 2, not n = 0, base = 2"),
    ("Iterated([], {a, b} -> a);", "Iterated: Iterated of an empty list is not defined"),
    ("RootInt(-4);", "RootInt: an even root of a negative number (-4) is not an integer"),
    ("PowerMod(2, -1, 4);", "PowerMod: 2 is not invertible modulo 4"),
    ("DivisorsInt(0);", "DivisorsInt: 0 has infinitely many divisors"),
])
def test_gap_everyday_functions_errors(src, expected):
    assert message(src) == expected


def test_new_functions_have_help():
    s = S()
    assert s.run_interactive("?IsEvenInt")[0].startswith("IsEvenInt(n)\n")
    assert s.run_interactive("?PositionMaximum")[0].startswith("PositionMaximum(L) or PositionMaximum(L, f)")


def test_pipe_keeps_state_after_the_new_messages():
    r = subprocess.run([sys.executable, "-m", "braidlang"], input='x := 3;;\nPrnt(x);\nx + 1;\n',
                       capture_output=True, text=True, timeout=60)
    assert r.stdout == "4\n"
    assert "<stdin>:2:1: error: Variable: 'Prnt' must have a value (did you mean Print?)\n" \
           "Prnt(x);\n^^^^\n" in r.stderr
    assert r.returncode == 1

"""Walkthrough 7 (language), items 1 and 2: Set and sorting of graphs,
motions, words and groups by a fixed total order, records ordered as in GAP,
words in lists compared as group elements; Display of a record with strings
shown plainly and nested records one component a line."""
import io

import pytest

from braidlang.errors import BraidlangError
from braidlang.session import Session


def S():
    s = Session(out=io.StringIO())
    s.run('B := DiscreteBraidGroup(Triod(), 2);; g := GeneratorsOfGroup(B)[1];;')
    return s


def shown(src):
    return S().run_interactive(src)


def printed(src):
    out = io.StringIO()
    s = Session(out=out)
    s.run(src)
    return out.getvalue()


def message(src):
    with pytest.raises(BraidlangError) as e:
        S().run(src)
    return e.value.message


# ------------------------------------------------------------ 1. the order
def test_set_of_equal_graphs_is_one_graph():
    assert shown("Set([Triod(), Triod()]);") == ["[ <graph with 4 vertices and 3 edges> ]"]


def test_graphs_sort_by_size_then_names():
    assert shown("Set([Triod(), Path(2), Triod(), Path(1)]);") == [
        "[ <graph with 2 vertices and 1 edge>, <graph with 3 vertices and 2 edges>, "
        "<graph with 4 vertices and 3 edges> ]"]
    # the same sizes: the vertex names decide, deterministically
    assert shown('L := [Segment("b", "c"), Segment("a", "c")];; '
                 'List(SortedList(L), Vertices);') == ['[ [ "a", "c" ], [ "b", "c" ] ]']
    assert shown("Triod() < Path(3); Path(3) < Triod(); Triod() <= Triod();") == [
        "false", "true", "true"]


def test_graphs_come_after_records_and_before_motions():
    assert shown('SortedList([Triod(), rec(), "s", 1, [2], Motion(g)]);')[0].startswith(
        '[ 1, "s", [ 2 ], rec(  ), <graph with 4 vertices and 3 edges>, <motion of 2 robots')


def test_set_of_motions_collapses_equal_ones():
    assert shown("m := Motion(g);; Length(Set([m, m * m, m, Motion(g)]));") == ["2"]
    assert shown("m := Motion(g);; List(Set([m * m, m]), Length);") == ["[ 6, 12 ]"]


def test_set_of_words_collapses_words_equal_in_the_group():
    # ordered by the normal form of the motion: the identity first, g^2 last
    # (longer), g and g^-1 in the order of their motions' edge letters
    assert shown("Set([g^2, g, g*g, g^-1, g*g^-1]);") == ["[ <identity ...>, g1^-1, g1, g1^2 ]"]
    assert shown("Set([g, g^-1]) = Set([g^-1, g]);") == ["true"]
    # a free group: GAP's order, f1 < f1^-1 < f2 < f2^-1, shorter words first
    assert shown("F := FreeGroup(2);; f := GeneratorsOfGroup(F);; "
                 "Set([f[2], f[1], f[1]*f[2], f[1]^-1, f[2]]);") == ["[ f1, f1^-1, f2, f1*f2 ]"]


def test_set_of_groups():
    s = S()
    s.run("C := DiscreteBraidGroup(Cycle(4), 1);;")
    assert s.run_interactive("Length(Set([B, C, B]));") == ["2"]
    assert s.run_interactive("Set([C, B]) = [B, C] or Set([C, B]) = [C, B];") == ["true"]


def test_words_in_lists_and_records_compare_as_group_elements():
    assert shown("[g^2] = [g*g]; rec(a := g) = rec(a := g^1); [g] = [g^2]; "
                 "Set([[g^2], [g*g]]);") == ["true", "true", "false", "[ [ g1^2 ] ]"]


def test_records_are_ordered_by_sorted_names_then_values():
    assert shown('Set([rec(a := 1), rec(a := "x"), rec(b := 1), rec(a := 1)]);') == [
        '[ rec( a := 1 ), rec( a := "x" ), rec( b := 1 ) ]']
    # Python's tuple order used to raise "'<' not supported" here
    assert shown('rec(a := 1) < rec(a := "x"); rec(b := 1, a := 2) < rec(a := 2, b := 0);') == [
        "true", "false"]


def test_functions_still_have_no_order():
    assert "Sort: cannot compare a function with a function" in message(
        "L := [x -> x, y -> y];; Sort(L);")


def test_maximum_of_graphs():
    assert shown("NumberOfVertices(Maximum([Path(5), Triod(), Path(1)]));") == ["6"]


# ------------------------------------------------------ 2. Display of records
def test_display_of_a_record_shows_strings_plainly():
    assert printed('Display(rec(name := "triod", ok := true));') == (
        "rec(\n  name := triod,\n  ok := true )\n")


def test_display_of_nested_records_and_lists():
    assert printed('Display(rec(a := "x\\ny", b := [ "s", rec(c := "t", d := rec()) ], '
                   'e := [], f := rec(g := [1, 2])));') == (
        "rec(\n"
        "  a := x\n"
        "  y,\n"
        "  b := [\n"
        '    "s",\n'
        "    rec(\n"
        "      c := t,\n"
        "      d := rec(  ) ) ],\n"
        "  e := [  ],\n"
        "  f := rec(\n"
        "    g := [ 1, 2 ] ) )\n")


def test_display_of_a_list_of_records():
    assert printed("Display([rec(a := 1), 2]);") == "[\n  rec(\n    a := 1 ),\n  2 ]\n"
    assert printed('Display([1, "a"]);') == '[ 1, "a" ]\n'


def test_print_and_view_of_records_keep_quotes():
    assert printed('Print(rec(a := "x\\n"), "\\n"); View(rec(a := "x")); Print("\\n");') == (
        'rec( a := "x\\n" )\nrec( a := "x" )\n')
    assert shown('String(rec(a := "x"));') == ['"rec( a := \\"x\\" )"']


def test_display_of_verify_reads_plainly():
    out = printed("Display(Verify(BraidGroup(Triod(), 2)));")
    assert out.startswith("rec(\n  ok := true,\n  checks := [\n    rec(\n"
                          "      name := generators are loops at the base,\n      passed := true,\n")
    assert "\\n" not in out and '"' not in out
    assert "  text := verification passed\n    [ok  ] generators are loops" in out

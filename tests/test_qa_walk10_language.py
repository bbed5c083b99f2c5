"""QA walk 10, the language as a GAP user meets it: list literals with holes
([1,,3]), Reversed keeping holes, ranges printed as GAP prints them,
rational arithmetic that lands on an integer, r mod n for a rational r,
break/continue outside a loop in a function body, and the GAP names
SortParallel, Chomp, Immutable, NumeratorRat, DenominatorRat,
LetterRepAssocWord."""
from __future__ import annotations

import itertools
import re
import random
from fractions import Fraction

import pytest

from braidlang import Session
from braidlang.errors import BraidlangError


def _views(src: str) -> list[str]:
    return Session(out=lambda s: None).run_interactive(src)


def _error(src: str) -> BraidlangError:
    with pytest.raises(BraidlangError) as e:
        Session(out=lambda s: None).run(src, "t.brd")
    return e.value


# ------------------------------------------------------ list literals with holes
def test_list_literal_with_holes_as_in_gap():
    # was a syntax error ("a list cannot have an empty entry here")
    assert _views("L := [1,,3];; L; IsBound(L[2]); IsBound(L[3]); Length(L); "
                  "[,2]; Length([,2]); [1,]; Length([1,,]); [,]; [[1,,2],,[]];") == [
        "[ 1,, 3 ]", "false", "true", "3", "[ , 2 ]", "2", "[ 1 ]", "1", "[  ]",
        "[ [ 1,, 2 ],, [  ] ]"]


def test_list_literal_with_holes_equals_the_list_built_by_assignment():
    assert _views("M := [];; M[2] := 1;; M[4] := 3;; M[5] := 4;; [,1,,3,4] = M; "
                  "List([,1,,3,4], x -> x > 2);") == ["true", "[ , false,, true, true ]"]


def test_list_literal_with_holes_inside_a_function_body():
    # a function body is compiled: the holes must survive that path too
    assert _views("f := function(x) return [x,, x + 1]; end;; f(5); IsBound(f(5)[2]);") == [
        "[ 5,, 6 ]", "false"]


def test_empty_argument_of_a_call_is_still_a_syntax_error():
    e = _error("f := x -> x;; f(1,,3);")
    assert e.message == "expected an expression but found ','"
    assert (e.line, e.column) == (1, 19)


@pytest.mark.parametrize("seed", range(30))
def test_random_holey_literals_against_python(seed):
    rnd = random.Random(seed)
    n = rnd.randint(1, 8)
    entries = [rnd.choice([None, rnd.randint(-5, 5)]) for _ in range(n)]
    src = "[" + ",".join("" if x is None else str(x) for x in entries) + "]"
    while entries and entries[-1] is None:  # GAP: a list ends in its last bound entry
        entries.pop()
    bound = [i + 1 for i, x in enumerate(entries) if x is not None]
    got = _views(f"L := {src};; Length(L); Filtered([1..Length(L)], i -> IsBound(L[i])); "
                 f"Reversed(L) = Reversed(L);")
    assert got[:2] == [str(len(entries)), "[ " + ", ".join(map(str, bound)) + " ]"
                       if bound else "[  ]"]


# ------------------------------------------------------------------- Reversed
def test_reversed_keeps_the_holes():
    # was [ 3, 1 ]: the hole dropped, so entry i was no longer L[n + 1 - i]
    assert _views("L := [1,,3];; Reversed(L); R := Reversed([1, 2,, 4]);; IsBound(R[2]); "
                  "R[1]; R[4]; Reversed(\"abc\"); Reversed([1..3]); L;") == [
        "[ 3,, 1 ]", "false", "4", "1", '"cba"', "[ 3, 2, 1 ]", "[ 1,, 3 ]"]


def test_reversed_twice_is_the_list():
    for seed in range(20):
        rnd = random.Random(seed)
        s = Session(out=lambda t: None)
        s.run("L := [];;")
        for i in sorted(rnd.sample(range(1, 12), rnd.randint(1, 6))):
            s.run(f"L[{i}] := {i * 10};;")
        assert s.run_interactive("Reversed(Reversed(L)) = L;") == ["true"]
        n = s.run("Length(L);")
        # entry i of the reversed list is entry n + 1 - i of L, bound or not
        assert s.run_interactive(
            "ForAll([1..Length(L)], i -> IsBound(L[i]) = IsBound(Reversed(L)[Length(L) + 1 - i]));"
        ) == ["true"], n


# --------------------------------------------------------------------- ranges
def test_a_range_with_one_element_prints_as_gap_prints_it():
    # GAP makes [a..a] a plain list [ a ]; it printed [ -1 .. -1 ]
    assert _views("[-1..-1]; [1, 3 .. 1]; String([2..2]); [1..2]; [1..0];") == [
        "[ -1 ]", "[ 1 ]", '"[ 2 ]"', "[ 1 .. 2 ]", "[  ]"]


def test_a_range_whose_step_does_not_divide_stops_at_the_last_element_that_fits():
    # a documented difference from GAP (which refuses [1, 3 .. 8]); pinned also
    # in test_evaluator.py
    assert _views("[1, 3 .. 8]; [1, 3 .. 7]; [5, 3 .. 1]; [1, 3 .. -1]; Length([10, 7 .. -3]);") == [
        "[ 1, 3 .. 7 ]", "[ 1, 3 .. 7 ]", "[ 5, 3 .. 1 ]", "[  ]", "5"]


def test_ranges_against_python_range():
    for a, b, c in itertools.product(range(-3, 4), range(-3, 4), range(-3, 4)):
        if a == b:
            continue
        step = b - a
        want = list(range(a, c + (1 if step > 0 else -1), step))
        got = _views(f"List([{a}, {b} .. {c}]);")[0]
        assert got == ("[ " + ", ".join(map(str, want)) + " ]" if want else "[  ]"), (a, b, c)


# ------------------------------------------------------------------ rationals
def test_a_rational_sum_that_is_an_integer_is_an_integer():
    # 1/2 + 1/2 printed 1 but IsInt said false and L[1/2 + 1/2] was an error
    assert _views("x := 1/2 + 1/2;; IsInt(x); IsInt(3/2 - 1/2); IsInt(Sum([1/3, 1/3, 1/3])); "
                  "[10, 20][1/2 + 1/2]; IsInt(([1/2] + [1/2])[1]); "
                  "Set([1, 1/2 + 1/2]); IsInt(-(5/2 - 1/2));") == [
        "true", "true", "true", "10", "true", "[ 1 ]", "true"]


def test_rational_sums_against_fractions():
    rnd = random.Random(7)
    for _ in range(60):
        p, q, r, s = (rnd.randint(-9, 9) for _ in range(4))
        q, s = q or 1, s or 1
        want = Fraction(p, q) + Fraction(r, s)
        got = _views(f"x := {p}/{q} + {r}/{s};; IsInt(x); x;")
        assert got[0] == ("true" if want.denominator == 1 else "false")
        assert got[1] == (str(want.numerator) if want.denominator == 1 else str(want))


def test_rational_mod_an_integer_as_in_gap():
    # GAP: r mod n for r = p/q is the x in [0..|n|-1] with q*x = p (mod n); it was an error
    assert _views("(1/2) mod 3; (-7/2) mod 3; (2/3) mod -5; (1/2) mod 1; 7 mod -3;") == [
        "2", "1", "4", "0", "1"]
    for p in range(-12, 13):
        for q in range(1, 8):
            for n in (2, 3, 5, 7, 9):
                f = Fraction(p, q)
                if f.denominator % n and __import__("math").gcd(f.denominator, n) == 1:
                    x = int(_views(f"({p}/{q}) mod {n};")[0])
                    assert 0 <= x < n and (f.denominator * x - f.numerator) % n == 0
    assert _error("(1/2) mod 4;").message == (
        "'mod' needs integers, or a rational whose denominator is invertible modulo the "
        "modulus: 1/2 mod 4 is not defined")
    assert _error("5 mod (1/2);").message == "'mod' needs an integer modulus"


def test_numerator_and_denominator():
    assert _views("NumeratorRat(-6/4); DenominatorRat(-6/4); NumeratorRat(5); DenominatorRat(5);") == [
        "-3", "2", "5", "1"]


# ----------------------------------------------------- break outside a loop
def test_break_in_a_function_body_outside_a_loop_is_a_syntax_error():
    # it was accepted and failed only when called, as GAP does not
    e = _error("Print(1);; f := function() if true then break; fi; end;")
    assert e.message == "'break' outside a loop: a function cannot break the loop that calls it"
    assert (e.line, e.column) == (1, 41)
    e = _error("for i in [1..3] do\n  g := function() continue; end;\nod;")
    assert (e.line, e.column) == (2, 19) and "'continue' outside a loop" in e.message


def test_break_inside_a_loop_of_a_function_still_works():
    assert _views("f := function() local i, s; s := 0; for i in [1..9] do if i = 4 then break; fi; "
                  "s := s + i; od; while true do break; od; repeat continue; until true; "
                  "return s; end;; f();") == ["6"]


# --------------------------------------------------------------- GAP names
def test_sort_parallel():
    assert _views('L := [3, 1, 2];; M := ["c", "a", "b", "z"];; SortParallel(L, M);; L; M; '
                  'SortParallel(L, M, {a, b} -> a > b);; L; M;') == [
        "[ 1, 2, 3 ]", '[ "a", "b", "c", "z" ]', "[ 3, 2, 1 ]", '[ "c", "b", "a", "z" ]']
    assert _error("SortParallel([1, 2], [1]);").message == \
        "SortParallel: the second list (1 entries) is shorter than the first (2)"


def test_sort_parallel_against_python():
    rnd = random.Random(3)
    for _ in range(20):
        a = [rnd.randint(0, 20) for _ in range(rnd.randint(0, 8))]
        b = list(range(len(a)))
        s = Session(out=lambda t: None)
        s["A"], s["B"] = list(a), list(b)
        s.run("SortParallel(A, B);;")
        assert s["A"] == sorted(a)
        assert [a[i] for i in s["B"]] == sorted(a)


def test_chomp_immutable():
    assert _views('Chomp("ab\\n"); Chomp("ab\\r\\n"); Chomp("ab"); Chomp(""); Chomp(3); '
                  'L := [[1]];; I := Immutable(L);; L[1][1] := 2;; I;') == [
        '"ab"', '"ab"', '"ab"', '""', "3", "[ [ 1 ] ]"]


def test_letter_rep_assoc_word():
    assert _views("B := BraidGroup(Star(4), 2);; LetterRepAssocWord(B.1 * B.2^-1 * B.3^2); "
                  "LetterRepAssocWord(One(B));") == ["[ 1, -2, 3, 3 ]", "[  ]"]


def test_missing_generator_says_how_many_there_are():
    assert _error("F := FreeGroup(2);; F.3;").message == \
        "the group has no generator '3': it has 2 generators (f1, f2; .1 .. .2 work too)"


# ------------------------------------------------------------------- booleans
def test_booleans_are_ordered_as_in_gap():
    # GAP's reference manual, "Ordering of Booleans": true < false < fail; it
    # had false < true, so Set([true, false]) was [ false, true ]
    assert _views("true < false; false < true; fail >= false; true < fail; "
                  "Set([false, true, fail, false]); Maximum(true, false); "
                  "SortedList([[false], [true]]); 1 < true;") == [
        "true", "false", "true", "true", "[ true, false, fail ]", "false",
        "[ [ true ], [ false ] ]", "true"]


# ------------------------------------------------------------- holes elsewhere
def test_remove_keeps_a_list_from_ending_in_a_hole():
    # Remove(L) on [ 1,, 3 ] left [ 1, ] of length 2, and Remove(L, 2) of a hole
    # returned the hole itself as a value
    assert _views("L := [1,, 3];; Remove(L);; L; Length(L); Add(L, 5);; L; "
                  "M := [1,,, 4];; Remove(M, 4);; M; Length(M); "
                  "N := [1,, 3];; Remove(N, 2);; N; Remove([1, 2, 3], 2);") == [
        "[ 1 ]", "1", "[ 1, 5 ]", "[ 1 ]", "1", "[ 1, 3 ]", "2"]
    e = _error("L := [1,, 3];; x := Remove(L, 2);")
    assert e.message == "this function call returns no value, but a value is needed here"


def test_lists_with_holes_compare_as_in_gap():
    # GAP's kernel: an unbound entry is smaller than every bound one; it was
    # "cannot compare a _HoleType with an integer"
    assert _views("[1,, 3] < [1, 2]; [1, 2] < [1,, 3]; [1,, 3] < [1,, 4]; [, 1] < [0]; "
                  "[1,, 3] < [1,, 3]; Set([[1, 2], [1,, 3], [1,, 3], [, 5]]);") == [
        "true", "false", "true", "true", "false", "[ [ , 5 ], [ 1,, 3 ], [ 1, 2 ] ]"]


def test_arithmetic_on_a_list_with_holes_says_so():
    for src, op in (("[1,, 3] + [1,, 3];", "+"), ("2 * [1,, 3];", "*"), ("[1,, 3] * [1, 2, 3];", "*")):
        assert _error(src).message == (f"operation '{op}' needs lists without holes (entry 2 is "
                                       f"unbound); Compacted(L) drops the holes")
    assert "_HoleType" not in _error("-[1,, 3];").message


def test_maximum_with_a_function_says_what_to_write():
    assert _error("Maximum([1, 2], x -> -x);").message == (
        "Maximum: a function is not an argument: for the maximum of f(x) over L write "
        "Maximum(List(L, f))")
    assert _views("Maximum(List([1, 2], x -> -x)); Minimum([3, 1], [2]);") == ["-1", "[ 2 ]"]


# ------------------------------------------------------------------ stdlib
def test_two_point_formulas_count_only_vertices_of_degree_at_least_3():
    # an isolated vertex (degree 0) added (0 - 1)(0 - 2)/2 = 1: TreeBraidRank of
    # the one-vertex tree was 1, and TwoPointGeneratorCount grew by 1 per isolated vertex
    assert _views('TreeBraidRank(Path(0)); TwoPointGeneratorCount(Path(0)); '
                  'TwoPointGeneratorCount(AddVertex(Triod(), "x")); TreeBraidRank(Star(5)); '
                  'TwoPointGeneratorCount(CompleteGraph(4));') == ["0", "0", "1", "6", "7"]


def test_tree_braid_rank_against_the_engine():
    # MATH.md section 7 (lem:2pointTreeGroupsUnordered): B_2(T) is free of that rank
    s = Session(out=lambda t: None)
    for seed in range(12):
        k = 3 + seed % 4
        got = s.run(f"T := RandomTree({k}, {seed});; [TreeBraidRank(T), "
                    f"AbelianInvariants(BraidGroup(T, 2))];")
        rank, inv = got
        assert inv == [0] * rank, (seed, got)


# ----------------------------------------------------- self-containing values
def test_a_list_that_contains_itself_prints_as_gap_prints_it():
    # it printed 200 levels of [ 1, [ 1, [ ... ~ ] ] ] (1400 characters)
    assert _views("L := [1, 2];; L[2] := L;; L; r := rec();; r.a := r;; r.b := 1;; r; "
                  "M := [[1]];; M[1][2] := M[1];; M; S := [1];; [S, S]; String(L); "
                  "x := rec(l := [1]);; x.l[2] := x;; x;") == [
        "[ 1, ~ ]", "rec( a := ~, b := 1 )", "[ [ 1, ~[1] ] ]", "[ [ 1 ], [ 1 ] ]",
        '"[ 1, ~ ]"', "rec( l := [ 1, ~ ] )"]
    out: list[str] = []
    s = Session(out=out.append)
    s.run("r := rec();; r.a := r;; r.b := 1;; Display(r); Print(r, \"\\n\");")
    assert "".join(out) == "rec(\n  a := ~,\n  b := 1 )\nrec( a := ~, b := 1 )\n"


def test_deep_but_finite_nesting_still_prints():
    s = Session(out=lambda t: None)
    s.run("L := [];; for i in [1..150] do L := [L]; od;")
    assert s.run_interactive("L;")[0] == "[ " * 150 + "[  ]" + " ]" * 150


# ------------------------------------------------------------------- words
def test_subword_and_membership_of_words():
    assert _views("B := BraidGroup(Star(4), 2);; w := B.1^3 * B.2;; Subword(w, 2, 4); "
                  "Subword(w, 3, 2); LettersOfWord(Subword(w, 1, 1)); B.1 in B; 1 in B; "
                  "FreeGroup(2).1 in B; ForAll(GeneratorsOfGroup(B), g -> g in B);") == [
        "g1^2*g2", "<identity ...>", "[ 1 ]", "true", "false", "false", "true"]
    assert _error("B := BraidGroup(Star(4), 2);; Subword(B.1^3, 0, 2);").message == \
        "Subword: letters 0 .. 2 are outside the word's 1 .. 3"


# ------------------------------------------------------------ string escapes
def test_string_escapes_as_in_gap():
    # GAP's "Special Characters": \XYZ octal, \0xYZ hexadecimal, \c nothing;
    # "\033" was "\0" followed by "33", and "\101" was "101"
    s = Session(out=lambda t: None)
    assert [ord(c) for c in s.run(r'"\033\101\0x41\0x7a\c\q";')] == [27, 65, 65, 122, 113]
    assert s.run(r'Length("\000");') == 1
    # View shows control characters in octal, so the text reads back
    assert s.run_interactive(r'"\033[1m"; "\000"; "a\nb\t";') == [
        r'"\033[1m"', r'"\000"', r'"a\nb\t"']
    assert s.run(r'x := "\033[0m\007";; ViewString(x) = "\"\\033[0m\\007\"";') is True


# ---------------------------------------------------------------------- Info
def test_info_classes_as_in_gap():
    out: list[str] = []
    s = Session(out=out.append)
    s.run('Info(InfoWarning, 1, "x = ", 3, [1]); Info(InfoWarning, 2, "not shown"); '
          'DeclareInfoClass("InfoBraid"); Info(InfoBraid, 1, "not shown"); '
          'SetInfoLevel(InfoBraid, 2); Info(InfoBraid, 2, "shown"); Info(InfoBraid, 3, "no");')
    assert "".join(out) == "#I  x = 3[ 1 ]\n#I  shown\n"
    assert s.run_interactive("InfoLevel(InfoBraid); InfoLevel(InfoWarning); InfoBraid; "
                             'DeclareInfoClass("InfoBraid");; InfoLevel(InfoBraid);') == [
        "2", "1", "InfoBraid", "2"]
    assert _error("Info(3, 1);").message == (
        "Info: Info's first argument must be an info class (InfoWarning, or one made by "
        "DeclareInfoClass), not an integer")
    assert _error("InfoWarning := 1;").message.startswith("'InfoWarning' is a constant")


def test_declare_info_class_refuses_what_an_assignment_refuses():
    # it checked builtins and constants by a copy of the evaluator's rule, and
    # took a standard-library name: DeclareInfoClass("Triod") replaced Triod
    for name, why in [("Print", "'Print' is a builtin function"), ("InfoWarning", "'InfoWarning' is a constant"),
                      ("Triod", "'Triod' is a standard-library function (families.brd)")]:
        assert _error(f'DeclareInfoClass("{name}");').message.startswith(f"DeclareInfoClass: {why}")
        assert _error(f"{name} := 1;").message.startswith(why)


def test_is_one_zero_and_is_zero():
    # GAP's names; IsOne of a braid group's word is decided by the homotopy test,
    # so every relator of a presentation is the identity (MATH.md section 6)
    assert _views("B := DiscreteBraidGroup(CompleteBipartiteGraph(3, 3), 2);; "
                  "ForAll(RelatorsOfFpGroup(B), IsOne); "
                  "Length(RelatorsOfFpGroup(B)) > 0; IsOne(B.1 * B.1^-1); IsOne(B.1^2); "
                  "IsOne(Comm(B.1, B.2)) = (B.1 * B.2 = B.2 * B.1); IsOne(1); IsOne(2/2); IsOne(2);") == [
        "true", "true", "true", "false", "true", "true", "true", "false"]
    assert _views("Zero(5/2); Zero([[1, 2], [3]]); IsZero(0); IsZero(0/5); IsZero([0, [0]]); "
                  "IsZero([0, 1]); IsZero(1/2);") == [
        "0", "[ [ 0, 0 ], [ 0 ] ]", "true", "true", "true", "false", "false"]


# ------------------------------------------------------------ matrices
def test_matrix_products_as_in_gap():
    # a matrix times a vector or a matrix multiplied entry rows by entry rows
    # ("scalar product" of the rows): [[1, 2], [3, 4]] * [[1, 0], [0, 1]] was 5
    # and [[1, 2], [3, 4]] * [1, 1] was [ 4, 6 ] (that is [1, 1] * A)
    assert _views("A := [[1, 2], [3, 4]];; A * [1, 1]; [1, 1] * A; A * A; "
                  "A * [[1, 0], [0, 1]]; [1, 2] * [3, 4]; A * 2; [[1, 2, 3]] * [[1], [2], [3]];") == [
        "[ 3, 7 ]", "[ 4, 6 ]", "[ [ 7, 10 ], [ 15, 22 ] ]", "[ [ 1, 2 ], [ 3, 4 ] ]", "11",
        "[ [ 2, 4 ], [ 6, 8 ] ]", "[ [ 14 ] ]"]


def test_matrix_products_against_numpy():
    np = pytest.importorskip("numpy")
    rnd = random.Random(5)
    s = Session(out=lambda t: None)
    for _ in range(25):
        p, q, r = (rnd.randint(1, 4) for _ in range(3))
        A = [[rnd.randint(-5, 5) for _ in range(q)] for _ in range(p)]
        B = [[rnd.randint(-5, 5) for _ in range(r)] for _ in range(q)]
        v = [rnd.randint(-5, 5) for _ in range(q)]
        w = [rnd.randint(-5, 5) for _ in range(p)]
        s["A"], s["B"], s["v"], s["w"] = A, B, v, w
        assert s.run("A * B;") == (np.array(A) @ np.array(B)).tolist()
        assert s.run("A * v;") == (np.array(A) @ np.array(v)).tolist()
        assert s.run("w * A;") == (np.array(w) @ np.array(A)).tolist()


def test_a_list_divided_by_or_mod_a_number():
    # GAP divides a list entry by entry; it was "operation '/' is not defined"
    assert _views("[2, 4] / 2; [2, 4] mod 3; [[2, 4], [6]] / 2; [1..3] / 3; [-1, 5] mod 3; "
                  "IsInt(([3] / 3)[1]);") == [
        "[ 1, 2 ]", "[ 2, 1 ]", "[ [ 1, 2 ], [ 3 ] ]", "[ 1/3, 2/3, 1 ]", "[ 2, 2 ]", "true"]
    assert _error("[2, 4] / 0;").message == "division by zero"
    assert _error("[1,, 2] / 2;").message == \
        "operation '/' needs lists without holes; Compacted(L) drops the holes"


# ------------------------------------------- groups at a chosen base point
def test_groups_take_a_base_configuration_or_an_options_record():
    import io
    from braidlang.errors import BraidlangError
    from braidlang.session import Session
    s = Session(out=io.StringIO())
    # a triod beside a path: UD(G, 2) has a component for each way of placing
    # the robots, and only the one with both robots on the triod has a loop
    s.run('G := Graph(["1", "v", "2", "3", "p", "q", "r"], '
          '[["1", "v"], ["v", "2"], ["v", "3"], ["p", "q"], ["q", "r"]]);;')
    assert s.run('AbelianInvariants(DiscreteBraidGroup(G, 2, ["1", "2"]));') == [0]
    assert s.run('AbelianInvariants(DiscreteBraidGroup(G, 2, ["p", "q"]));') == []
    assert s.run('AbelianInvariants(DiscreteBraidGroup(G, 2, rec(base := ["1", "p"], '
                 'method := "cube")));') == []
    assert s.run('BaseConfiguration(DiscretePureBraidGroup(Path(3), 2, ["2", "1"]));') == ["2", "1"]
    assert s.run('BaseConfiguration(PureBraidGroup(Path(3), 2, rec(base := ["3", "1"])));') == ["3", "1"]
    assert s.run('Length(GeneratorsOfGroup(BraidGroup(Triod(), 2, "cube")));') == 1
    for src, msg in [
            ('BraidGroup(Triod(), 2, 3);', "BraidGroup: the third argument must be a method "
                                          "(a string), a base configuration (a list) or a record, "
                                          "not an integer"),
            ('BraidGroup(Triod(), 2, rec(bas := [1]));', "unknown option 'bas'; the options of "
                                                         "BraidGroup are method and base"),
            ('PureBraidGroup(Triod(), 2, rec(base := "1"));', "the option base must be a list"),
            ('PureBraidGroup(Triod(), 2, ["zz", "1"]);', "no vertex 'zz'")]:
        with pytest.raises(BraidlangError, match=re.escape(msg)):
            s.run(src)

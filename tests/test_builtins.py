"""Builtins: the everyday GAP ones and the library bindings, checked against
Python computations and the library called directly."""
import importlib.util
import io
import json
from fractions import Fraction

import pytest

from braidlang.errors import BraidlangError
from braidlang.families import complete_graph, star
from braidlang.graph import Graph
from braidlang.motion import Motion
from braidlang.session import Session


def has(mod):
    return importlib.util.find_spec(f"braidlang.{mod}") is not None


def S(**kw):
    kw.setdefault("out", io.StringIO())
    return Session(**kw)


def run(src, **kw):
    return S(**kw).run(src)


def printed(src):
    out = io.StringIO()
    Session(out=out).run(src)
    return out.getvalue()


# ------------------------------------------------------------ printing
def test_print_view_display():
    assert printed('Print("a", 1, [1, "b"], "\\n");') == 'a1[ 1, "b" ]\n'
    assert printed('Print(rec(a := 1/2), true, fail);') == "rec( a := 1/2 )truefail"
    assert printed('View("s", 2);') == '"s"2'
    assert printed('Display([1, 2]);') == "[ 1, 2 ]\n"
    assert printed('Display("text");') == "text\n"
    assert printed('Display(rec(a := 1, b := [2]));') == "rec(\n  a := 1,\n  b := [ 2 ] )\n"
    assert printed('Display(rec());') == "rec(  )\n"
    assert printed('G := Segment("a", "b");; Display(G);') == (
        "<graph with 2 vertices and 1 edge>\nvertices: a, b\nedge 1: a - b\n")
    assert run('String([1, "a"]);') == '[ 1, "a" ]'
    assert run('String(12);') == "12"
    assert run('ViewString("a");') == '"a"'
    assert run('PrintString("a", 1);') == "a1"
    # Print shows a function's source text, View its short form (as GAP does)
    assert printed('f := function(a)\n  return a;\nend;;\nPrint(f);') == "function(a)\n  return a;\nend"
    assert printed("Print(x -> x + 1);") == "x -> x + 1"
    assert Session().run_interactive("x -> x + 1;") == ["function( x ) ... end"]


# --------------------------------------------------------------- lists
@pytest.mark.parametrize("src, value", [
    ("Length([1, 2, 3]);", 3), ("Length(\"abc\");", 3), ("Length([1..10]);", 10),
    ("Size([1, 2]);", 2), ("List([1..4], x -> x^2);", [1, 4, 9, 16]), ("List(\"ab\");", ["a", "b"]),
    ("Filtered([1..10], x -> x mod 3 = 0);", [3, 6, 9]), ("Number([1..10], IsPrime);", 4),
    ("First([4, 6, 7, 8], x -> x mod 2 = 1);", 7), ("First([2, 4], x -> x > 5);", None),
    ("ForAll([2, 4], x -> x mod 2 = 0);", True), ("ForAny([1, 3], x -> x mod 2 = 0);", False),
    ("Sum([1..10]);", 55), ("Sum([]);", 0), ("Sum([1..3], x -> x^2);", 14),
    ("Product([1..5]);", 120), ("Product([]);", 1), ("Sum([1/2, 1/3]);", Fraction(5, 6)),
    ("Concatenation([1], [2, 3], []);", [1, 2, 3]), ("Concatenation(\"ab\", \"cd\");", "abcd"),
    ("Concatenation([[1], [2, 3]]);", [1, 2, 3]), ("Reversed([1, 2, 3]);", [3, 2, 1]),
    ("L := [3, 1, 2];; Sort(L);; L;", [1, 2, 3]),
    ("L := [3, 1, 2];; Sort(L, {a, b} -> a > b);; L;", [3, 2, 1]),
    ("SortedList([\"b\", \"a\"]);", ["a", "b"]), ("Set([3, 1, 3, 2, 1]);", [1, 2, 3]),
    ("Set([[2], [1], [2]]);", [[1], [2]]), ("Position([5, 6, 7], 6);", 2), ("Position([5], 1);", None),
    ("Position([1, 2, 1], 1, 1);", 3), ("Position([4 .. 9], 6);", 3), ("Positions([1, 2, 1], 1);", [1, 3]),
    ("PositionProperty([1, 4, 9], x -> x > 3);", 2),
    ("L := [1];; Add(L, 2);; Add(L, 0, 1);; L;", [0, 1, 2]),
    ("L := [1];; Append(L, [2, 3]);; L;", [1, 2, 3]),
    ("L := [1, 2, 3];; x := Remove(L);; [x, L];", [3, [1, 2]]),
    ("L := [1, 2, 3];; x := Remove(L, 1);; [x, L];", [1, [2, 3]]),
    ("Collected([1, 2, 1, 1]);", [[1, 3], [2, 1]]), ("Flat([1, [2, [3, [4]]]]);", [1, 2, 3, 4]),
    ("Maximum(3, 9, 2);", 9), ("Maximum([3, 9, 2]);", 9), ("Minimum([3, 9, 2]);", 2),
    ("Maximum(\"a\", \"b\");", "b"), ("Union([1, 2], [2, 3]);", [1, 2, 3]),
    ("Intersection([1, 2, 3], [2, 3, 4]);", [2, 3]), ("Difference([1, 2, 3], [2]);", [1, 3]),
    ("IsSubset([1, 2, 3], [1, 3]);", True), ("DuplicateFreeList([2, 1, 2]);", [2, 1]),
    ("L := [[1]];; M := StructuralCopy(L);; M[1][1] := 2;; L;", [[1]]),
    ("L := [1];; M := ShallowCopy(L);; Add(M, 2);; L;", [1]),
    ("IsEmpty([]);", True), ("IsList([1..2]);", True), ("IsString(\"\");", True),
    ("IsInt(2/2);", True), ("IsRat(1/2);", True), ("IsBool(fail);", True), ("IsRecord(rec());", True),
    ("IsFunction(x -> x);", True), ("IsFunction(Print);", True), ("IsRange([1..3]);", True),
    ("NumberArgumentsFunction({a, b} -> a);", 2), ("CallFuncList(Maximum, [1, 5, 2]);", 5),
    ("Combinations([1, 2, 3], 2);", [[1, 2], [1, 3], [2, 3]]),
    ("Combinations([1, 1, 2]);", [[], [1], [1, 1], [1, 1, 2], [1, 2], [2]]),
    ("Cartesian([1, 2], [3, 4]);", [[1, 3], [1, 4], [2, 3], [2, 4]]),
    ("ListWithIdenticalEntries(3, 0);", [0, 0, 0]),
    ("L := [1, 2];; Apply(L, x -> x * 10);; L;", [10, 20]),
])
def test_list_builtins(src, value):
    assert run(src) == value


@pytest.mark.parametrize("src, value", [
    ("Int(\"123\");", 123), ("Int(\"-5\");", -5), ("Int(\"x\");", None), ("Int(7/2);", 3), ("Int(-7/2);", -3),
    ("Rat(\"3/4\");", Fraction(3, 4)), ("AbsInt(-4);", 4), ("SignInt(-4);", -1), ("Gcd(12, 18);", 6),
    ("Lcm(4, 6);", 12), ("Gcd([12, 18, 8]);", 2), ("Factorial(10);", 3628800), ("Binomial(10, 3);", 120),
    ("Binomial(3, 5);", 0), ("Binomial(-1, 0);", 1), ("Binomial(-2, 2);", 3), ("QuoInt(-7, 2);", -3),
    ("RemInt(-7, 2);", -1), ("IsPrime(97);", True), ("IsPrime(91);", False), ("IsPrime(2^61 - 1);", True),
    ("Factors(360);", [2, 2, 2, 3, 3, 5]), ("Factors(-12);", [-2, 2, 3]), ("Factors(1);", [1]),
    ("AbsoluteValue(-1/2);", Fraction(1, 2)),
])
def test_number_builtins(src, value):
    assert run(src) == value


@pytest.mark.parametrize("src, value", [
    ('JoinStringsWithSeparator(["a", "b", "c"], "-");', "a-b-c"),
    ('JoinStringsWithSeparator([1, 2]);', "1,2"),
    ('SplitString("a,b,,c", ",");', ["a", "b", "", "c"]),
    ('ReplacedString("abcabc", "b", "x");', "axcaxc"),
    ('LowercaseString("AbC");', "abc"), ('UppercaseString("AbC");', "ABC"),
    ('StartsWith("braid", "br");', True), ('EndsWith("braid", "id");', True),
    ('NormalizedWhitespace("  a   b ");', "a b"),
])
def test_string_builtins(src, value):
    assert run(src) == value


def test_random_sources_are_reproducible():
    a = run("rs := RandomSource(7);; List([1..10], i -> Random(rs, 1, 100));")
    b = run("rs := RandomSource(7);; List([1..10], i -> Random(rs, 1, 100));")
    assert a == b and all(1 <= x <= 100 for x in a)
    assert run("x := Random([5, 6]);; x in [5, 6];") is True


def test_runtime_and_error():
    assert isinstance(run("Runtime();"), int)
    with pytest.raises(BraidlangError) as e:
        run('Error("bad value ", 3);')
    assert e.value.message == "bad value 3"


@pytest.mark.parametrize("src, message", [
    ("Length(5);", "Length: expected a list, a string, a word or a motion, not an integer"),
    ("Size(fail);", "Size: expected a list, a string, a word, a motion, a graph, a record or a group, not fail"),
    ("SmallestSubdivision(Triod(), -1);",
     "SmallestSubdivision: the number of robots must be an integer >= 0, not -1"),
    ("Filtered([1], 5);", "Filtered: Filtered's second argument must be a function"),
    ("Filtered([1], x -> 5);", "Filtered: the function must return true or false, not an integer"),
    ("Add([1..3], 4);", "Add: Add's first argument is a range"),
    ("Remove([]);", "Remove: cannot remove from an empty list"),
    ("Maximum([]);", "Maximum: the maximum of nothing is not defined"),
    ("Sort([1, x -> x]);", "Sort: cannot compare"),
    ("Length();", "Length: wrong number of arguments (0)"),
    ("Factorial(-1);", "Factorial: the factorial is defined for n >= 0"),
    ("Sum([1, \"a\"]);", "operation '+' is not defined for an integer and a string"),
])
def test_builtin_errors(src, message):
    with pytest.raises(BraidlangError) as e:
        run(src)
    assert message in e.value.message
    assert e.value.line == 1 and e.value.column == 1


def test_every_builtin_has_help():
    s = S()
    for name, b in s.interp.builtins.items():
        assert b.doc, name
        assert s.help(name).startswith(name), name


# ------------------------------------------------------------ graphs
def test_graph_functions_match_the_library():
    s = S()
    s.run('G := Segment("a", "v", "b");; G := AddHangingEdge(G, "v", "c");; '
          'G := StretchHangingEdge(G, "c", "d");; G := CloseCycle(G, "a", "d");; G := AddEdge(G, "b", "d");;')
    H = Graph.segment("a", "v", "b").add_hanging_edge("v", "c").stretch_hanging_edge("c", "d") \
        .close_cycle("a", "d").add_edge("b", "d")
    assert s["G"] == H
    assert s.run("Vertices(G);") == list(H.vertices)
    assert s.run("Edges(G);") == [list(e) for e in H.edges]
    assert s.run('Degree(G, "v");') == 3
    assert s.run("Degrees(G);") == [H.degree(v) for v in H.vertices]
    assert s.run("BettiNumber(G);") == H.betti_number() == 2
    assert s.run("[IsConnected(G), IsTree(G), IsPlanar(G), IsSimpleGraph(G)];") == [True, False, True, True]
    assert s.run("EssentialVertices(G);") == H.essential_vertices()
    assert s.run("Edges(MinusEdge(G, 1));") == [list(e) for e in H.minus_edge(0).edges]
    assert s.run("Vertices(MinusNbhd(G, 1));") == list(H.minus_nbhd(0).vertices)
    assert s.run("Nbhd(G, 1).edges;") == [k + 1 for k in H.nbhd(0)[1]]
    assert s.run("NumberOfEdges(Subdivision(G, 2));") == 2 * H.num_edges
    assert s.run("IsSufficientlySubdivided(G, 3);") == H.is_sufficiently_subdivided(3)
    assert s["G"].smallest_subdivision(3) == s.run("SmallestSubdivision(G, 3);")
    assert s.run('"v" in G;') is True and s.run('"zz" in G;') is False
    assert s.run('Neighbours(G, "v");') == H.neighbours("v")
    assert s.run('NumberOfComponents(AddVertex(G, "z"));') == 2


def test_graph_function_any_multigraph():
    G = run('Graph(["a", "b"], [["a", "b"], ["a", "b"], ["b", "b"]]);')
    assert G == Graph.from_edges(["a", "b"], [("a", "b"), ("a", "b"), ("b", "b")])
    assert run('Degree(Graph(["a"], [["a", "a"]]), "a");') == 2


@pytest.mark.parametrize("src, message", [
    ('AddHangingEdge(Segment("a", "b"), "a", "c");', "must have degree at least 2"),
    ('StretchHangingEdge(Segment("a", "v", "b"), "v", "c");', "must be a hanging vertex"),
    ('CloseCycle(AddVertex(Segment("a", "b"), "c"), "a", "c");', "must be in the same component"),
    ('AddEdge(Segment("a", "b"), "a", "z");', "must already be in the graph"),
    ('Segment("a", "a");', "must be distinct"),
    ('Graph(["a"], [["a", "b"]]);', "unknown vertex"),
    ('MinusEdge(Segment("a", "b"), 2);', "must be an edge number in 1..1, not 2"),
    ('Degree(5, "a");', "must be a graph, not an integer"),
])
def test_graph_errors_name_the_precondition(src, message):
    with pytest.raises(BraidlangError) as e:
        run(src)
    assert message in e.value.message


def test_graph_block_error_points_at_the_step():
    with pytest.raises(BraidlangError) as e:
        S().run("G := graph\n  segment a - b;\n  add hanging edge a - c;\nend;", "g.brd")
    err = e.value
    assert (err.file, err.line, err.column) == ("g.brd", 3, 3)
    assert "add hanging edge: vertex 'a' must have degree at least 2" in err.message


# ------------------------------------------------------------ motions
def test_motions():
    s = S()
    s.run('T := Segment("a", "v", "b");; T := AddHangingEdge(T, "v", "c");;')
    T = s["T"]
    m = s.run('m := Motion(T, [["a", "b"], ["v", "b"], ["c", "b"]]);')
    assert m == Motion.from_configs(T, [["a", "b"], ["v", "b"], ["c", "b"]])
    assert s.run("EdgesOfMotion(m);") == [1, 3]
    assert s.run("LettersOfMotion(m);") == [1, 3]
    # unordered configurations are sorted by vertex order (a, v, b, c)
    assert s.run("Configurations(m);") == [["a", "b"], ["v", "b"], ["b", "c"]]
    assert s.run("[StartConfiguration(m), EndConfiguration(m), Length(m), IsLoop(m)];") == [
        ["a", "b"], ["b", "c"], 2, False]
    assert s.run('m2 := Motion(T, ["a", "b"], [1, 3]);; m2 = m;') is True
    assert s.run("IsLoop(m * m^-1);") is True
    assert s.run("Length(m * Inverse(m));") == 4
    assert s.run("NumberOfRobots(m);") == 2
    assert "moves along edge" in s.run("DescribeMotion(m);")
    with pytest.raises(BraidlangError) as e:
        s.run("m * m;")
    assert "cannot compose" in e.value.message
    with pytest.raises(BraidlangError) as e:
        s.run('Motion(T, [["a", "b"], ["a", "b"]]);')
    assert "no robot moves" in e.value.message
    with pytest.raises(BraidlangError) as e:
        s.run('Motion(T, ["a", "b"], [9]);')
    assert "edge number k in 1..3" in e.value.message


@pytest.mark.skipif(not has("homotopy"), reason="braidlang.homotopy not there yet")
def test_homotopy_bindings():
    s = S()
    s.run("T := Star(3);;")
    # the generator of B_2(T): the two robots swap around the centre
    s.run('g := Motion(T, [["1", "2"], ["v", "2"], ["3", "2"], ["3", "v"], ["3", "1"], ["v", "1"], '
          '["2", "1"], ["2", "v"], ["2", "3"], ["v", "3"], ["1", "3"], ["1", "v"], ["1", "2"]]);;')
    assert s.run("IsLoop(g);") is True
    assert s.run("IsNullHomotopic(g);") is False
    assert s.run("IsNullHomotopic(g * g^-1);") is True
    assert s.run("AreHomotopic(g^2, g * g);") is True
    assert s.run("AreHomotopic(g, g^-1);") is False
    from braidlang.homotopy import normal_form
    assert s.run("NormalFormOfMotion(g * g^-1);") == list(normal_form(s["T"], ()))


@pytest.mark.skipif(not has("planning"), reason="braidlang.planning not there yet")
def test_planning_bindings():
    s = S()
    s.run("G := Star(3);;")
    m = s.run('m := PlanMotion(G, ["1", "2"], ["2", "1"]);')
    assert sorted(m.end) == ["1", "2"]
    assert s.run('EndConfiguration(PlanMotion(G, ["1", "2"], ["2", "3"], "kurlin"));') == ["2", "3"]
    try:
        om = s.run('PlanMotion(G, ["1", "2"], ["2", "1"], rec(ordered := true));')
        assert om.ordered and om.end == ("2", "1")
    except BraidlangError as e:  # the library's ordered planner may not be there yet
        assert "not implemented" in e.message
    from braidlang.planning import min_total_moves
    assert s.run('MinimalNumberOfMoves(G, ["1", "2"], ["2", "3"]);') == min_total_moves(s["G"], ["1", "2"], ["2", "3"])
    assert s.run('Length(PlanMotion(G, ["1", "2"], ["2", "3"]));') == s.run('MinimalNumberOfMoves(G, ["1", "2"], ["2", "3"]);')
    assert s.run('ExtremePositions(Path(4), ["1", "3", "5"]);') == ["1", "5"]
    with pytest.raises(BraidlangError) as e:
        s.run('PlanMotion(G, ["1", "2"], ["2", "zz"]);')
    assert e.value.message.startswith("PlanMotion:")


@pytest.mark.skipif(not has("configuration_space"), reason="braidlang.configuration_space not there yet")
def test_configuration_space_bindings():
    s = S()
    # MATH.md 7: OD(K5, 2) is a closed surface of Euler characteristic -10, UD(K5, 2) half that
    assert s.run("EulerCharacteristic(CompleteGraph(5), 2, true);") == -10
    assert s.run("EulerCharacteristic(CompleteGraph(5), 2);") == -5
    assert s.run("EulerCharacteristic(CompleteBipartiteGraph(3, 3), 2, true);") == -6
    assert s.run("EulerCharacteristic(CompleteBipartiteGraph(3, 3), 2);") == -3
    # UD(T, 2) of the triod is a circle: 6 configurations, 6 edges
    assert s.run("CellCounts(Star(3), 2);") == [6, 6]
    assert s.run("X := ConfigurationSpace(Star(3), 2);; [NumberOfConfigurations(X), Dimension(X), NumberOfComponents(X)];") == [6, 1, 1]


@pytest.mark.skipif(not has("presentation"), reason="braidlang.presentation not there yet")
def test_free_groups_and_words():
    s = S()
    assert s.run('F := FreeGroup("a", "b");; gens := GeneratorsOfGroup(F);; Length(gens);') == 2
    views = s.run_interactive("a := gens[1];; b := gens[2];; a * b^-1 * a^2; a^b; Comm(a, b); a * a^-1;")
    assert views == ["a*b^-1*a^2", "b^-1*a*b", "a^-1*b^-1*a*b", "<identity ...>"]
    assert s.run("a * b = a * b;") is True
    assert s.run("a * b = b * a;") is False                 # a free group: reduced words differ
    assert s.run("a * a^-1 = b^0;") is True
    with pytest.raises(BraidlangError) as e:
        # [x^2, y] = 1 holds in Z^2, but no procedure of braidlang's sees it
        s.run("G := F / [Comm(a, b)];; x := G.1;; y := G.2;; Comm(x^2, y) = One(G);")
    assert s.run("x = y;") is False  # their difference has infinite order in H_1
    assert s.run("Comm(x, y)^y = One(G);") is True  # a conjugate of the relator
    assert s.run("Comm(x, y)^2 = One(G);") is True  # a power of the relator
    assert "cannot decide whether these words are equal" in e.value.message
    assert s.run("LettersOfWord(a^-2 * b);") == [-1, -1, 2]
    assert s.run("G := F / [a^2, b^3];; AbelianInvariants(G);") == [2, 3]
    assert s.run_interactive("G;") == ["<fp group with 2 generators and 2 relators>"]
    assert s.run("Length(RelatorsOfFpGroup(G));") == 2
    assert s.run("F.1 = a;") is True
    assert s.run("AbelianInvariants(FreeGroup(3));") == [0, 0, 0]
    assert "FreeGroup" in s.run("GapString(G);")
    w = s["a"]
    from braidlang.words import Word
    assert isinstance(w, Word) and w.letters == (1,)


@pytest.mark.skipif(not has("groups"), reason="braidlang.groups not there yet")
def test_braid_group_bindings(tmp_path):
    s = S()
    s.run("T := Star(3);; B := BraidGroup(T, 2);;")
    assert s.run("AbelianInvariants(B);") == [0]                  # B_2(T) = Z
    assert s.run("Length(GeneratorsOfGroup(B));") >= 1
    assert s.run_interactive("B;")[0].startswith("<fp group with")
    g = s.run("g := GeneratorsOfGroup(B)[1];; m := Motion(g);; IsLoop(m);")
    assert g is True
    assert s.run("IsNullHomotopic(Motion(g * g^-1));") is True
    assert s.run("Word(B, m) = g;") is True
    assert s.run("g * g = g^2;") is True
    assert s.run("AbelianInvariants(SimplifiedFpGroup(B));") == [0]
    assert s.run("AbelianInvariants(DiscreteBraidGroup(CompleteGraph(5), 2));") == [0] * 6 + [2]
    v = s.run("v := Verify(B);; v.ok;")
    assert v is True and s.run("ForAll(v.checks, c -> c.passed);") is True
    assert s.run("Length(Trace(B)) > 0;") is True
    assert "two robots" in s.run("Description(g);")
    assert s.run("BaseConfiguration(B);") == list(s["B"].base)
    assert s.run("GraphOfMotion(B);") == s["B"].graph
    out = io.StringIO()
    s.out = out
    s.run("Display(B);")
    assert out.getvalue().startswith("<fp group with")
    assert s.run("AbelianInvariants(PureBraidGroup(T, 2));") == [0]
    assert s.run("Length(RelatorsOfFpGroup(B));") == len(s["B"].relators)
    p = tmp_path / "b.json"
    s.run(f'Export(B, "{p}");')
    d = json.loads(p.read_text())
    assert d["format"] == "braidlang-presentation/1"
    assert s.run(f'AbelianInvariants(Import("{p}"));') == [0]


@pytest.mark.skipif(not has("transcript"), reason="braidlang.transcript not there yet")
def test_test_runs_a_transcript(tmp_path):
    good = tmp_path / "good.tst"
    good.write_text('brd> x := 6;; x * 7;\n42\nbrd> Print("hi\\n");\nhi\nbrd> [1..3];\n[ 1 .. 3 ]\n')
    bad = tmp_path / "bad.tst"
    bad.write_text("brd> 1 + 1;\n3\n")
    out = io.StringIO()
    s = Session(out=out)
    assert s.run(f'Test("{good}");') is True
    assert out.getvalue() == ""
    assert s.run(f'Test("{bad}");') is False
    assert "-3" in out.getvalue() and "+2" in out.getvalue()


def test_texts_number_edges_from_one():
    s = S()
    s.run('T := Segment("a", "v", "b");; T := AddHangingEdge(T, "v", "c");; '
          'm := Motion(T, [["a", "b"], ["v", "b"], ["c", "b"]]);;')
    assert s.run("DescribeMotion(m);") == "robot at a moves along edge 1 to v\nrobot at v moves along edge 3 to c"
    assert s.run("DescribeMotion(m, 1);") == "robot at a moves along edge 1 to v\n... (1 more step)"
    assert s.run("Edges(T)[3];") == ["v", "c"]                      # edge 3 is v - c
    out = io.StringIO()
    s.out = out
    s.run("Display(m);")
    assert out.getvalue().splitlines()[1:] == ["robot at a moves along edge 1 to v",
                                               "robot at v moves along edge 3 to c"]
    from braidlang.language.builtins_library import one_based
    assert one_based("swap at v using edges 2, 1, 0") == "swap at v using edges 3, 2, 1"
    assert one_based("the cycle closed by edge 4; 3 edges, 2 vertices") == \
        "the cycle closed by edge 5; 3 edges, 2 vertices"


@pytest.mark.skipif(not has("groups"), reason="braidlang.groups not there yet")
def test_display_of_a_braid_group():
    out = io.StringIO()
    s = Session(out=out)
    s.run("B := BraidGroup(Star(3), 2);; Display(B);")
    lines = out.getvalue().splitlines()
    assert lines[0] == "<fp group with 1 generator and 0 relators>"
    assert lines[1].startswith("2 unordered robots on a graph with 4 vertices and 3 edges, base")
    assert lines[2].startswith("g1: ")
    assert lines[-1] == "relators: none"
    assert any("moves along edge" in x for x in lines)


@pytest.mark.skipif(not (has("draw") and has("animate")), reason="pictures not there yet")
def test_pictures(tmp_path):
    s = S()
    s.run("T := Star(3);; m := PlanMotion(T, [\"1\", \"2\"], [\"2\", \"3\"]);;")
    s.run(f'Draw(T, "{tmp_path / "t.svg"}", ["1", "2"]);')
    s.run(f'Animate(m, "{tmp_path / "m.svg"}");')
    for f in ("t.svg", "m.svg"):
        text = (tmp_path / f).read_text()
        assert text.lstrip().startswith("<") and "svg" in text
    with pytest.raises(BraidlangError) as e:
        Session(file_access=False).run(f'Draw(Star(3), "{tmp_path / "x.svg"}");')
    assert "file access is switched off" in e.value.message


@pytest.mark.parametrize("src, message", [
    ("Factors(0);", "Factors: 0 has no factorization"),
    ("Inverse(0);", "Inverse: 0 has no inverse"),
    ("Concatenation([1, 2]);", "Concatenation of one argument needs a list of lists"),
    ("Description(FreeGroup(2).1 ^ 2);", "Description needs a generator"),
    ('IsNullHomotopic(Motion(Star(3), ["1"], [1]));', "IsNullHomotopic needs a loop"),
    ("Motion(5);", "Motion of one argument needs a word of a braid group, not an integer"),
    ("WordFromLetters(FreeGroup(2), [3]);", "a letter must be +-i for a generator i in 1..2"),
    ('Motion(Star(3), ["1"], [0]);', "a letter must be +k or -k for an edge number k in 1..3, not 0"),
    ('PlanMotion(Star(3), ["1"], ["2"], 5);', "an option must be a method name, true or false (ordered) or a record, not an integer"),
    ('Export(5, "x.json");', "can only export a graph, a motion or a presentation, not an integer"),
    ("Random([]);", "cannot choose from an empty list"),
    ("Rat([1]);", "cannot make a rational of a list"),
    ("Int([1]);", "cannot make an integer of a list"),
    ("L := [1];; L[3] := 2;; Sort(L);", "cannot sort a list with holes"),
    ('Graph(["a"], [["a"]]);', "each edge must be a pair [u, v], not [ \"a\" ]"),
    ("F := FreeGroup(1);; F / [1];", "each relator must be a word in the generators of the group"),
    ("Position(5, 1);", "expected a list, not an integer"),
    ("IsEmpty(5);", "expected a list, not an integer"),
    ("Inverse(\"a\");", "expected a motion, a word or a number, not a string"),
    ("AbsoluteValue(\"a\");", "expected a number, not a string"),
    ("JsonString(5);", "expected a graph, a motion or a presentation, not an integer"),
    ("RecNames(5);", "expected a record, not an integer"),
    ("LettersOfWord(5);", "expected a word, not an integer"),
    ("EulerCharacteristic(Star(3));", "give a configuration space, or a graph and a number of robots"),
    ("Factorial(10^6);", "n is too large"),
    ("EulerCharacteristic(Star(3), 2, 1);", "ordered must be true or false"),
    ("Binomial(10^6, 5 * 10^5);", "the arguments are too large"),
    ("Sort([2, 1], {a, b} -> 1);", "the comparison function must return true or false, not an integer"),
    ("Motion(FreeGroup(1).1);", "the generators of this group carry no motions"),
    ("ListWithIdenticalEntries(-1, 0);", "the length must be in 0..10^7"),
    ("L := [];; for i in [1..600] do L := [L]; od;; Flat(L);", "the list is nested too deeply"),
    ("Minimum([]);", "the minimum of nothing is not defined"),
    ("FreeGroup(10^6);", "the number of generators must be in 0..100000"),
    ("BraidGroup(Star(3), -1);", "the number of robots must be at least 0"),
    ("L := [];; for i in [1..600] do L := [L]; od;; StructuralCopy(L);", "the object is nested too deeply"),
    ("Cartesian([1..1001], [1..1000]);", "the product has 1001000 elements; that is too many to list"),
    ("Random(5, 1);", "the range 5..1 is empty"),
    ("RandomSource([1]);", "the seed must be an integer or a string"),
    ("ConfigurationSpace(Star(3), 2, 1);", "the third argument (ordered) must be true or false"),
    ("Random(1, 2, 3);", "usage: Random(L), Random(lo, hi), Random(rs, L) or Random(rs, lo, hi)"),
    ("Add([1..3], 1);", "Add's first argument is a range, which cannot be changed; use List(r) to make a list"),
    ("List([1], 5);", "List's second argument must be a function, not an integer"),
    ("Vertices(5);", "the first argument must be a graph, not an integer"),
    ("AbelianInvariants(5);", "the first argument must be a group (a presentation), not an integer"),
    ("Configurations(5);", "the argument must be a motion, not an integer"),
    ("Filtered(5, x -> true);", "Filtered's first argument must be a list, not an integer"),
    ("LowercaseString(5);", "the argument must be a string, not an integer"),
    ('Degree(Star(3), [1]);', "a vertex must be a vertex name (a string), not a list"),
    ("Edge(Star(3), 4);", "the edge must be an edge number in 1..3, not 4"),
    ("SmallestSubdivision(Star(3), \"x\");", "the number of robots must be an integer, not a string"),
])
def test_more_builtin_errors(src, message):
    with pytest.raises(BraidlangError) as e:
        run(src)
    assert message in e.value.message, e.value.message


def test_export_and_import_errors(tmp_path):
    (tmp_path / "bad.json").write_text("{nope")
    with pytest.raises(BraidlangError) as e:
        run(f'Import("{tmp_path / "bad.json"}");')
    assert "is not JSON" in e.value.message
    with pytest.raises(BraidlangError) as e:
        run(f'Export(FreeGroup(1), "{tmp_path / "no" / "such" / "dir.json"}");')
    assert "cannot write" in e.value.message


def test_word_motion_of_a_foreign_word():
    from braidlang.language.builtins_library import word_motion
    from braidlang.language.evaluator import LanguageError
    from braidlang.language.values import GroupWord
    with pytest.raises(LanguageError) as e:
        word_motion(GroupWord((1,), None, ["a"]))
    assert "does not belong to a braid group" in str(e.value)


def test_printto_appendto(tmp_path):
    f = tmp_path / "out.txt"
    run(f'PrintTo("{f}", "a", 1, "\\n");; AppendTo("{f}", [1, 2], "\\n");')
    assert f.read_text() == "a1\n[ 1, 2 ]\n"
    with pytest.raises(BraidlangError) as e:
        run(f'PrintTo("{f}", 1);', file_access=False)
    assert "file access is switched off" in e.value.message


def test_configuration():
    assert run('Configuration(Star(3), ["3", "v", "1"]);') == ["1", "v", "3"]
    with pytest.raises(BraidlangError) as e:
        run('Configuration(Star(3), ["1", "1"]);')
    assert "puts two robots at one vertex" in e.value.message
    with pytest.raises(BraidlangError) as e:
        run('Configuration(Star(3), ["zz"]);')
    assert "no vertex 'zz'" in e.value.message


@pytest.mark.skipif(not has("homology"), reason="braidlang.homology not there yet")
def test_first_homology():
    s = S()
    # MATH.md 7: H_1(B_2 K_5) = Z^6 + Z/2 (non-planar, 3-connected)
    assert s.run("AbelianInvariants(FirstHomology(CompleteGraph(5), 2));") == [0] * 6 + [2]
    s.run('H := FirstHomology(Star(3), 2, false, ["1", "2"]);;')
    assert s.run("AbelianInvariants(H);") == [0]
    s.run('loop := Motion(Star(3), ["1", "2"], [1, 3, -2, -1, -3, 2]);;')
    c = s.run("HomologyClass(H, loop);")
    assert abs(c[0]) == 1 and s.run("HomologyClass(H, loop^-2);") == [-2 * c[0]]


def test_is_light_planar_binding():
    engine = pytest.importorskip("braidlang.engine")
    if not hasattr(engine, "is_light_planar"):
        pytest.skip("braidlang.engine.is_light_planar not there yet")
    s = S()
    for src, G in [("Theta(3)", families_theta3()), ("CompleteGraph(5)", complete_graph(5)), ("Star(4)", star(4))]:
        assert s.run(f"IsLightPlanar({src});") is bool(engine.is_light_planar(G))
    assert s.run("IsLightPlanar(CompleteGraph(5));") is False     # not even planar


def families_theta3():
    from braidlang.families import theta
    return theta(3)


# ------------------------------------------------- interchange (Export, Import)
def test_export_import_round_trips_graphs_and_motions(tmp_path):
    from braidlang.interchange import to_json
    s = S()
    s.run('G := AddHangingEdge(Segment("a", "v", "b"), "v", "c");; G := CloseCycle(G, "a", "b");;'
          'm := PlanMotion(G, ["a", "b"], ["c", "b"]);;')
    s.run(f'Export(G, "{tmp_path / "g.json"}"); Export(m, "{tmp_path / "m.json"}");')
    G, m = s["G"], s["m"]
    assert json.loads((tmp_path / "g.json").read_text()) == to_json(G)
    assert json.loads((tmp_path / "m.json").read_text())["format"] == "braidlang-motion/1"
    s.run(f'H := Import("{tmp_path / "g.json"}");; n := Import("{tmp_path / "m.json"}");;')
    H, n = s["H"], s["n"]
    assert (H.vertices, H.edges) == (G.vertices, G.edges)
    assert [str(x) for x in H.steps] == [str(x) for x in G.steps]
    assert (n.configs, n.word) == (m.configs, m.word)
    assert s.run("ConstructionSteps(H) = ConstructionSteps(G);") is True
    assert json.loads(s.run("JsonString(G);")) == to_json(G)
    assert json.loads(s.run("JsonString(m);")) == to_json(m)


def test_import_of_an_edge_list_and_import_edge_list(tmp_path):
    text = "# a track\n1 2 {'w': 3}\n2 3\n3 1 7\n3 4\n\n4 4\n1 2\n"
    (tmp_path / "track.txt").write_text(text)
    s = S()
    s.run(f'G := ImportEdgeList("{tmp_path / "track.txt"}");; H := Import("{tmp_path / "track.txt"}");;')
    G = s["G"]
    # edge k is the k-th line, vertices in order of first appearance
    lines = [l.split("#")[0].split() for l in text.splitlines()]
    pairs = [(p[0], p[1]) for p in lines if p]
    assert list(G.edges) == pairs and list(G.vertices) == ["1", "2", "3", "4"]
    assert s["H"].edges == G.edges
    assert s.run("NumberOfEdges(G);") == 6 and s.run('Degree(G, "4");') == 3
    (tmp_path / "bad.txt").write_text("1 2\nlonely\n")
    with pytest.raises(BraidlangError) as e:
        s.run(f'ImportEdgeList("{tmp_path / "bad.txt"}");')
    assert "line 2: expected two vertices" in e.value.message
    with pytest.raises(BraidlangError) as e:
        s.run(f'ImportEdgeList("{tmp_path / "missing.txt"}");')
    assert "cannot read" in e.value.message
    with pytest.raises(BraidlangError) as e:
        Session(file_access=False).run(f'ImportEdgeList("{tmp_path / "track.txt"}");')
    assert "file access is switched off" in e.value.message


def test_import_errors_from_interchange(tmp_path):
    (tmp_path / "x.json").write_text('{"format": "nonsense/9"}')
    with pytest.raises(BraidlangError) as e:
        run(f'Import("{tmp_path / "x.json"}");')
    assert "unknown document format 'nonsense/9'" in e.value.message
    assert e.value.line == 1 and e.value.column == 1


def test_latex_string_and_its_alias():
    s = S()
    s.run("B := BraidGroup(Theta(3), 2);;")
    assert s.run("LaTeXString(B);") == s.run("LatexString(B);") == s["B"].latex()
    assert "\\langle" in s.run("LaTeXString(B);")


@pytest.mark.skipif(not has("draw"), reason="braidlang.draw not there yet")
def test_draw_argument_orders_and_options(tmp_path):
    from braidlang.draw import draw
    from braidlang.families import star
    s = S()
    s.run("T := Star(3);;")
    s.run(f'Draw(T, ["1", "2"], "{tmp_path / "a.svg"}");')
    s.run(f'Draw(T, "{tmp_path / "b.svg"}", ["1", "2"]);')
    s.run(f'Draw(T, ["1", "2"], "{tmp_path / "c.svg"}", rec(edge_labels := true));')
    s.run(f'Draw(T, "{tmp_path / "d.svg"}", rec(title := "three arms"));')
    G = s["T"]
    assert (tmp_path / "a.svg").read_text() == (tmp_path / "b.svg").read_text() == draw(G, None, ["1", "2"], edge_base=1)
    assert (tmp_path / "c.svg").read_text() == draw(G, None, ["1", "2"], edge_labels=True, edge_base=1)
    assert (tmp_path / "c.svg").read_text() != (tmp_path / "a.svg").read_text()
    assert "three arms" in (tmp_path / "d.svg").read_text()
    for src, msg in [(f'Draw(T, "{tmp_path / "e.svg"}", rec(colour := 1));',
                      "unknown option 'colour'; the options of Draw are edge_labels, vertex_labels, "
                      "subdivision_labels, title, width and height"),
                     (f'Draw(T, "{tmp_path / "e.svg"}", rec(edge_labels := 1));',
                      "the option edge_labels must be true or false, not an integer"),
                     ('Draw(T, ["1"]);', "Draw needs a file name"),
                     ('Draw(T, "a.svg", "b.svg");', "usage: Draw(G, \"file.svg\")")]:
        with pytest.raises(BraidlangError) as e:
            s.run(src)
        assert msg in e.value.message, e.value.message


# ------------------------------------------ light planar graphs, the conjecture
OCTAHEDRON = ('Graph(["1", "2", "3", "4", "5", "6"], [["1", "2"], ["1", "3"], ["1", "5"], ["1", "6"], '
              '["2", "3"], ["2", "4"], ["2", "6"], ["3", "4"], ["3", "5"], ["4", "5"], ["4", "6"], ["5", "6"]])')


def test_light_planar_and_choose_edge_builtins():
    from braidlang import light_planar
    s = S()
    # known answers: MATH.md / the paper's examples (K_4 light planar, W_4 not,
    # K_{3,3} and K_5 not planar; halving K_4's edges breaks buildability)
    cases = {"CompleteGraph(4)": (True, True), "Wheel(4)": (False, True), "Theta(3)": (True, True),
             "CompleteBipartiteGraph(3, 3)": (False, False), "CompleteGraph(5)": (False, False),
             OCTAHEDRON: (False, False)}
    for src, (light, buildable) in cases.items():
        s.run(f"G := {src};;")
        G = s["G"]
        assert s.run("IsLightPlanar(G);") is light is light_planar.is_light_planar(G), src
        assert s.run("IsBuildableAsInChooseEdge(G);") is buildable, src
        H = s.run("ChooseEdgeOrder(G);")
        if buildable:
            # the rebuilt graph is G (names kept), built by the paper's steps
            assert sorted(map(sorted, H.edges)) == sorted(map(sorted, G.edges))
            kinds = [x.kind for x in H.steps]
            assert kinds[0] == "segment" and kinds.count("close_cycle") == G.betti_number()
        else:
            assert s.run("ChooseEdgeOrder(G) = fail;") is True
    assert s.run("IsBuildableAsInChooseEdge(Subdivision(CompleteGraph(4), 2));") is False


def test_is_commutator_against_constructed_words():
    from hypothesis import given, settings, strategies as st
    s = S()
    s.run("F := FreeGroup(4);;")
    P = s["F"]
    from braidlang.language.values import GroupWord, free_reduce
    word = st.lists(st.sampled_from([1, 2, 3, 4, -1, -2, -3, -4]), max_size=5)

    @settings(max_examples=60, deadline=None)
    @given(word, word, word)
    def check(x, y, z):
        inv = lambda w: [-a for a in reversed(w)]
        s["w"] = GroupWord(free_reduce(z + x + y + inv(x) + inv(y) + inv(z)), P)   # conjugate of [x, y]
        assert s.run("IsCommutator(w);") is True
        s["w"] = GroupWord(free_reduce(x + y + x), P)
        if sum(1 if a > 0 else -1 for a in x + y + x):
            assert s.run("IsCommutator(w);") is False    # exponent sums must vanish
    check()
    assert s.run("IsCommutator(F.1 * F.2 * F.1^-1 * F.2^-1 * F.3 * F.4 * F.3^-1 * F.4^-1);") is False
    assert s.run("IsCommutator((F.1 * F.2 * F.1^-1 * F.2^-1)^2);") is False
    assert s.run("IsCommutator(F.1 * F.1^-1);") is True                 # the empty word
    with pytest.raises(BraidlangError) as e:
        s.run("IsCommutator(5);")
    assert "expected a word, not an integer" in e.value.message


def test_find_commutator_presentation():
    s = S()
    P = s.run("FindCommutatorPresentation(CompleteGraph(4));")
    assert (P.num_generators, P.num_relators) == (4, 0)           # B_2(K_4) = F_4
    assert s.run("FindCommutatorPresentation(CompleteGraph(5));") is s.run("fail;")  # torsion Z/2
    s.run(f"O := {OCTAHEDRON};; P := FindCommutatorPresentation(O);;")
    assert s.run("ForAll(RelatorsOfFpGroup(P), IsCommutator);") is True
    assert s.run("AbelianInvariants(P) = AbelianInvariants(BraidGroup(O, 2));") is True
    assert s.run("Length(RelatorsOfFpGroup(P)) > 0 and IsVerified(P);") is True
    with pytest.raises(BraidlangError) as e:
        s.run("FindCommutatorPresentation(Star(3), 0);")
    assert "the number of robots must be at least 1" in e.value.message


def test_conjecture_table_against_independent_answers():
    import networkx as nx
    from braidlang import light_planar
    s = S()
    rows = s.run("ConjectureTable(4);")
    # the connected simple graphs on <= 4 vertices with a vertex of degree 3:
    # the star, the paw, the diamond, K_4
    assert len(rows) == 4
    for r in rows:
        G = r["graph"]
        assert [list(e) for e in G.edges] == r["edges"]
        assert r["planar"] is nx.check_planarity(G.to_networkx())[0]
        assert r["buildable"] is light_planar.is_buildable(G)
        s["G"] = G
        assert r["h1"] == s.run("AbelianInvariants(BraidGroup(G, 2));")
        assert r["found"] is True and r["light"] is True
    assert sorted(len(r["edges"]) for r in rows) == [3, 4, 5, 6]
    with pytest.raises(BraidlangError) as e:
        s.run("ConjectureTable(8);")
    assert "k must be in 1..7" in e.value.message


# --------------------------------------------------- planning, pure groups
def test_plan_motion_ordered_by_extra_arguments():
    s = S()
    s.run('G := Star(3);;')
    for opts in ['"optimal", true', '"kurlin", true', 'rec(ordered := true)', 'rec(method := "kurlin", ordered := true)']:
        m = s.run(f'PlanMotion(G, ["1", "2"], ["2", "1"], {opts});')
        assert m.ordered and list(m.start) == ["1", "2"] and list(m.end) == ["2", "1"], opts
        # ordered robots swapping on a star: the swap needs the centre and a free arm
        assert len(m) >= 6
    m = s.run('PlanMotion(G, ["1", "2"], ["2", "1"], "optimal", false);')
    assert not m.ordered and len(m) == 0                              # unordered: already there
    assert s.run('Length(PlanMotion(G, ["1", "2"], ["2", "1"], true));') == 6   # optimal by default
    with pytest.raises(BraidlangError) as e:
        s.run('PlanMotion(G, ["1"], ["2"], "fastest");')
    assert "unknown planning method 'fastest'" in e.value.message


def test_pure_braid_group_passes_the_method():
    s = S()
    for G in ["Star(3)", "Theta(3)", "Cycle(4)"]:
        a = s.run(f"AbelianInvariants(PureBraidGroup({G}, 2));")
        b = s.run(f'AbelianInvariants(PureBraidGroup({G}, 2, "cube"));')
        assert a == b, G
    assert s.run("AbelianInvariants(PureBraidGroup(Star(3), 2));") == [0]       # P_2(Y) = Z
    assert s.run('AbelianInvariants(DiscretePureBraidGroup(Theta(3), 2, "cube"));') == \
        s.run("AbelianInvariants(DiscretePureBraidGroup(Theta(3), 2));")


def test_components_of_configuration_spaces():
    from braidlang.configuration_space import ConfigurationSpace
    from braidlang.families import cycle, path_graph
    s = S()
    for G, n, ordered, count in [(path_graph(3), 2, True, 2), (path_graph(3), 2, False, 1),
                                 (cycle(4), 3, True, 2), (star(3), 2, True, 1),
                                 (Graph.from_edges(["a", "b", "c"], [("a", "b")]), 2, False, 2)]:
        s["G"] = G
        reps = s.run(f"Components(G, {n}, {'true' if ordered else 'false'});")
        X = ConfigurationSpace(G, n, ordered)
        assert len(reps) == count == X.num_components(), (G.edges, n, ordered)
        # one representative in each component
        assert sorted(X.component_of(r) for r in reps) == list(range(count))
    assert s.run("Components(Star(3), 2);") == s.run("Components(Star(3), 2, false);")
    assert s.run("Components(Star(3), 5);") == []
    with pytest.raises(BraidlangError) as e:
        s.run("Components(Star(3), 2, 1);")
    assert "ordered) must be true or false" in e.value.message


def test_components_without_the_engine_function(monkeypatch):
    # the fallback through the configuration space gives the same components
    from braidlang import groups
    from braidlang.configuration_space import ConfigurationSpace
    from braidlang.families import cycle
    s = S()
    s["G"] = cycle(4)
    with_engine = s.run("Components(G, 3, true);") if hasattr(groups, "components") else None
    monkeypatch.delattr(groups, "components", raising=False)
    reps = s.run("Components(G, 3, true);")
    X = ConfigurationSpace(cycle(4), 3, True)
    assert sorted(X.component_of(r) for r in reps) == [0, 1]
    if with_engine is not None:
        assert sorted(X.component_of(r) for r in with_engine) == [0, 1]


def test_help_of_the_new_builtins():
    s = Session()
    for name, sig in [("ImportEdgeList", 'ImportEdgeList("file.txt")'), ("LaTeXString", "LaTeXString(B)"),
                      ("IsBuildableAsInChooseEdge", "IsBuildableAsInChooseEdge(G)"),
                      ("ChooseEdgeOrder", "ChooseEdgeOrder(G)"), ("IsCommutator", "IsCommutator(w)"),
                      ("FindCommutatorPresentation", "FindCommutatorPresentation(G)"),
                      ("ConjectureTable", "ConjectureTable(k)"), ("Components", "Components(G, n)"),
                      ("Draw", 'Draw(G, "file.svg"), Draw(G, config, "file.svg")')]:
        assert s.help(name).startswith(sig), name
        assert s.run_interactive(f"?{name}") == [s.help(name)]

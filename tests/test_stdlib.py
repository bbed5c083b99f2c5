"""The standard library (stdlib/*.brd, written in braidlang): each family equals
braidlang.families' graph (same names, same edge order), each formula agrees
with an independent computation and with the known facts of MATH.md 7."""
import io
from math import comb

import pytest

from braidlang import families
from braidlang.session import Session, stdlib_dir


@pytest.fixture(scope="module")
def s():
    return Session(out=io.StringIO())


@pytest.mark.parametrize("src, expected", [
    ("Path(4);", families.path_graph(4)),
    ("Path(0);", families.path_graph(0)),
    ("Star(0);", families.star(0)),
    ("Star(1);", families.star(1)),
    ("Star(2);", families.star(2)),
    ("Star(5);", families.star(5)),
    ("Triod();", families.triod()),
    ("Cycle(1);", families.cycle(1)),
    ("Cycle(2);", families.cycle(2)),
    ("Cycle(6);", families.cycle(6)),
    ("Theta(3);", families.theta(3)),
    ("Theta(4, 3);", families.theta(4, 3)),
    ("CompleteGraph(5);", families.complete_graph(5)),
    ("CompleteGraph(1);", families.complete_graph(1)),
    ("CompleteBipartiteGraph(3, 3);", families.complete_bipartite_graph(3, 3)),
    ("CompleteBipartiteGraph(2, 4);", families.complete_bipartite_graph(2, 4)),
    ("Wheel(5);", families.wheel(5)),
    ("Petersen();", families.petersen()),
    ("Grid(3, 4);", families.grid(3, 4)),
    ("RandomTree(12, 5);", families.random_tree(12, 5)),
    ("RandomTree(30, 123);", families.random_tree(30, 123)),
])
def test_families_equal_the_python_ones(s, src, expected):
    G = s.run(src)
    assert G == expected
    assert [st.kind for st in G.steps] == [st.kind for st in expected.steps]


def test_random_tree_without_seed_is_a_tree(s):
    assert s.run("T := RandomTree(20);; [IsTree(T), NumberOfEdges(T)];") == [True, 20]


def test_families_are_loaded_on_demand():
    s = Session(out=io.StringIO())
    assert "Star" not in s.interp.globals
    s.run("x := Star(3);;")
    assert "Star" in s.interp.globals and "Petersen" in s.interp.globals   # the whole file
    assert "TreeBraidRank" not in s.interp.globals                        # not the other files


def tree_rank(G):
    return sum((d - 1) * (d - 2) // 2 for d in G.degrees().values() if d >= 3)


@pytest.mark.parametrize("seed", range(8))
def test_tree_rank_formula(s, seed):
    T = families.random_tree(15, seed)
    s["T"] = T
    assert s.run("TreeBraidRank(T);") == tree_rank(T)


def test_tree_rank_known_values(s):
    assert s.run("TreeBraidRank(Triod());") == 1              # B_2(T) = Z
    assert s.run("TreeBraidRank(Star(4));") == 3
    assert s.run("TreeBraidRank(Path(5));") == 0
    from braidlang.errors import BraidlangError
    with pytest.raises(BraidlangError) as e:
        s.run("TreeBraidRank(Cycle(4));")
    assert "must be a tree" in e.value.message
    # the stdlib's Error is the caller's mistake: it names the user's call
    assert (e.value.file, e.value.line, e.value.column) == ("<input>", 1, 1)
    assert e.value.source_line == "TreeBraidRank(Cycle(4));" and e.value.stack == []


@pytest.mark.parametrize("n, k", [(2, 3), (2, 4), (3, 3), (3, 5), (4, 4), (1, 6)])
def test_star_rank_formula(s, n, k):
    expected = (k - 2) * comb(n + k - 2, n - 1) - comb(n + k - 2, n) + 1
    assert s.run(f"StarBraidRank({n}, {k});") == expected
    if n == 2:   # agrees with the tree formula for B_2 of a star
        assert expected == tree_rank(families.star(k))


def gal(G, n):
    """Gal's series, computed with sympy."""
    import sympy
    t = sympy.symbols("t")
    num = 1
    for d in G.degrees().values():
        num *= 1 + (1 - d) * t
    series = sympy.series(num / (1 - t) ** G.num_edges, t, 0, n + 1).removeO()
    return int(sympy.Poly(series, t).coeff_monomial(t ** n)) if n else int(series.subs(t, 0))


@pytest.mark.parametrize("G, n", [(families.star(3), 2), (families.complete_graph(4), 2),
                                  (families.complete_graph(5), 3), (families.theta(3), 2),
                                  (families.cycle(5), 3), (families.petersen(), 2)])
def test_gal_formula(s, G, n):
    s["G"] = G
    assert s.run(f"GalEulerCharacteristic(G, {n});") == gal(G, n)


def test_gal_agrees_with_discrete_space_when_subdivided(s):
    # chi(UD(G', n)) = chi(UC(G, n)) for a sufficiently subdivided G'
    pytest.importorskip("braidlang.configuration_space")
    for G, n in [(families.star(3), 2), (families.complete_graph(4), 2), (families.theta(3), 2)]:
        s["G"] = G
        assert s.run(f"EulerCharacteristic(SmallestSubdivision(G, {n}), {n});") == \
            s.run(f"GalEulerCharacteristic(G, {n});")


def test_two_point_generator_count(s):
    assert s.run("TwoPointGeneratorCount(Triod());") == 1
    assert s.run("TwoPointGeneratorCount(Cycle(4));") == 1
    G = families.theta(3)
    s["G"] = G
    assert s.run("TwoPointGeneratorCount(G);") == G.betti_number() + 2 * 1


def test_three_connected_invariants(s):
    assert s.run("ThreeConnectedInvariants(CompleteGraph(5));") == [0] * 6 + [2]
    assert s.run("ThreeConnectedInvariants(CompleteGraph(4));") == [0] * 4
    assert s.run("ThreeConnectedInvariants(Petersen());") == [0] * 6 + [2]


def test_every_stdlib_name_has_help(s):
    names = s._stdlib()
    assert {"Path", "Star", "Triod", "Cycle", "Theta", "CompleteGraph", "CompleteBipartiteGraph",
            "Wheel", "Petersen", "Grid", "RandomTree", "TreeBraidRank", "StarBraidRank",
            "GalEulerCharacteristic", "Comm"} <= set(names)
    for name in names:
        h = s.help(name)
        assert not h.startswith(f"{name}: defined"), name   # each has its comment block
        assert "(standard library" in h


def test_stdlib_files_parse():
    from braidlang.language.parser import parse
    files = sorted(stdlib_dir().glob("*.brd"))
    assert len(files) >= 2
    for f in files:
        parse(f.read_text(), str(f))


# ---------------------------------------- the formulas against the engine
def _engine():
    return pytest.importorskip("braidlang.groups")


@pytest.mark.parametrize("seed", range(4))
def test_tree_rank_formula_matches_the_engine(s, seed):
    _engine()
    s["T"] = families.random_tree(7, seed)
    assert s.run("AbelianInvariants(BraidGroup(T, 2));") == [0] * s.run("TreeBraidRank(T);")


@pytest.mark.parametrize("n, k", [(2, 3), (2, 4), (3, 3)])
def test_star_rank_formula_matches_the_engine(s, n, k):
    _engine()
    inv = s.run(f"AbelianInvariants(BraidGroup(Star({k}), {n}));")
    assert inv == [0] * s.run(f"StarBraidRank({n}, {k});")


def test_cycle_braid_group_is_z(s):
    _engine()
    assert s.run("AbelianInvariants(BraidGroup(Cycle(4), 2));") == [0]
    assert s.run("AbelianInvariants(DiscreteBraidGroup(Cycle(4), 3));") == [0]


def test_three_connected_invariants_match_the_engine(s):
    _engine()
    for G in ("CompleteGraph(4)", "CompleteGraph(5)"):
        assert s.run(f"AbelianInvariants(DiscreteBraidGroup({G}, 2));") == \
            s.run(f"ThreeConnectedInvariants({G});")


STDLIB_TRANSCRIPT = '''\
# The standard library, as a user meets it in the REPL.
brd> Vertices(Path(3));
[ "1", "2", "3", "4" ]
brd> Edges(Star(3));
[ [ "1", "v" ], [ "v", "2" ], [ "v", "3" ] ]
brd> Triod() = Star(3);
true
brd> Edges(Cycle(3));
[ [ "1", "2" ], [ "2", "3" ], [ "3", "1" ] ]
brd> Edges(Theta(2, 2));
[ [ "a", "p1.1" ], [ "p1.1", "b" ], [ "a", "p2.1" ], [ "p2.1", "b" ] ]
brd> [NumberOfEdges(CompleteGraph(5)), NumberOfEdges(CompleteBipartiteGraph(3, 3))];
[ 10, 9 ]
brd> [NumberOfVertices(Wheel(5)), BettiNumber(Petersen()), NumberOfEdges(Grid(2, 3))];
[ 6, 6, 7 ]
brd> IsTree(RandomTree(10, 1));
true
brd> List([3 .. 6], k -> TreeBraidRank(Star(k)));
[ 1, 3, 6, 10 ]
brd> StarBraidRank(3, 3);
3
brd> GalEulerCharacteristic(CompleteGraph(5), 2);
-5
brd> TwoPointGeneratorCount(Theta(3));
4
brd> ThreeConnectedInvariants(CompleteGraph(4));
[ 0, 0, 0, 0 ]
brd> F := FreeGroup("a", "b");; Comm(F.1, F.2);
a^-1*b^-1*a*b
'''



def test_stdlib_transcript():
    """The stdlib tested the way the examples are: a GAP-style transcript."""
    transcript = pytest.importorskip("braidlang.transcript")
    r = transcript.run_transcript_text(STDLIB_TRANSCRIPT, "stdlib.tst")
    assert r.passed, r.diff

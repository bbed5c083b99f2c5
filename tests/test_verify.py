"""verify()'s H_1 check on big complexes (issue 3): the Morse complex of
Farley-Sabalka's discrete gradient (braidlang.homology.MorseComplex,
MorseHomology) against the whole chain complex (FirstHomology, verify's
``method="squares"``), against the reference presentation, against the facts
of MATH.md 7, and on complexes far beyond the old 200 000-cell limit.  The
pairing itself is checked cell by cell on small complexes: an involution
between a cell and a face of it (incidence +-1), acyclic, with the critical
cells the enumeration lists."""
from math import comb

import networkx as nx
import pytest
from hypothesis import given, settings, strategies as st

from braidlang.configuration_space import ConfigurationSpace
from braidlang.families import (complete_bipartite_graph, complete_graph, cycle, petersen,
                                random_multigraph, random_tree, star, theta, wheel)
from braidlang.graph import Graph
from braidlang.groups import braid_group
from braidlang.homology import FirstHomology, MorseComplex, MorseHomology
from braidlang.motion import Motion
from braidlang.presentation import Presentation
from braidlang.reference import cube_presentation
from braidlang.verify import verify


def tree_rank(G: Graph) -> int:
    return sum((d - 1) * (d - 2) // 2 for d in G.degrees().values() if d >= 3)


def star_rank(k: int, n: int) -> int:
    return (k - 2) * comb(n + k - 2, n - 1) - comb(n + k - 2, n) + 1


# ------------------------------------------------------------ the pairing
def all_cells(X: MorseComplex, k: int) -> list[tuple]:
    """Every k-cell of the space, in X's items (vertices by preorder rank)."""
    space = ConfigurationSpace(X.graph, X.n, X.ordered)
    out = []
    for c in space.cells(k):
        out.append(X._norm(X.rank[x] if x >= 0 else x for x in c))
    return out


def check_gradient(G: Graph, n: int, ordered: bool, tree: str) -> None:
    X = MorseComplex(G, n, ordered, tree)
    cells = {k: all_cells(X, k) for k in range(n + 1)}
    index = {c: k for k, cs in cells.items() for c in cs}
    for k, cs in cells.items():
        assert len(set(cs)) == len(cs)
        crit = set()
        for c in cs:
            p = X.partner(c)
            if p is None:
                crit.add(c)
                continue
            assert p in index and X.partner(p) == c
            up, down = (p, c) if index[p] == k + 1 else (c, p)
            assert index[up] == index[down] + 1
            # a regular face: incidence +-1
            assert sum(s for f, s in X.boundary(up) if f == down) in (1, -1)
        if k <= 2:
            assert crit == set(X.critical_cells(k)), (k, crit ^ set(X.critical_cells(k)))
    # no closed path: k-cells -> their partner above, (k+1)-cells -> their other faces
    for k in range(n):
        D = nx.DiGraph()
        for s in cells[k + 1]:
            D.add_node(s)
            for f, _ in X.boundary(s):
                if X.partner(f) == s:
                    D.add_edge(f, s)
                else:
                    D.add_edge(s, f)
        assert nx.is_directed_acyclic_graph(D)


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 6), st.integers(0, 5), st.integers(0, 10 ** 6), st.integers(1, 3),
       st.booleans(), st.booleans(), st.sampled_from(["bfs", "dfs"]))
def test_gradient_on_random_multigraphs(nv, extra, seed, n, ordered, connected, tree):
    G = random_multigraph(nv, max(0, nv - 1 + extra), seed=seed, connected=connected)
    if G.num_vertices < n or (ordered and n == 3 and nv > 5):
        return
    check_gradient(G, n, ordered, tree)


@pytest.mark.parametrize("G, n", [(star(4), 3), (complete_graph(4), 3), (complete_bipartite_graph(3, 3), 2),
                                  (random_tree(8, seed=3), 4), (theta(3, 2), 3), (wheel(4), 2)],
                         ids=["star4", "K4", "K33", "tree8", "theta3x2", "W4"])
def test_gradient_on_families(G, n):
    for tree in ("bfs", "dfs"):
        check_gradient(G, n, False, tree)


def test_critical_cells_of_the_triod():
    # Farley-Sabalka: UD(K_{1,3}, 2) rooted at a leaf is a circle with one
    # critical 0-cell and one critical 1-cell
    X = MorseComplex(star(3), 2)
    assert [len(X.critical_cells(k)) for k in range(3)] == [1, 1, 0]
    (c,) = X.critical_cells(1)
    assert sum(1 for x in c if x < 0) == 1


# ---------------------------------------------- H_1: Morse against the squares
def squares_h1(G, n, ordered, base=None):
    return FirstHomology(G, n, ordered, base).invariants()


SMALL = [("star3", star(3)), ("star4", star(4)), ("star5", star(5)), ("tree9", random_tree(9, seed=2)),
         ("path", Graph.segment("a", "b", "c", "d")), ("cycle4", cycle(4)), ("cycle6", cycle(6)),
         ("theta3", theta(3)), ("theta4x2", theta(4, 2)), ("K4", complete_graph(4)), ("K5", complete_graph(5)),
         ("K33", complete_bipartite_graph(3, 3)), ("W4", wheel(4)),
         ("loops", Graph.from_edges(["a", "b", "c"], [("a", "a"), ("a", "b"), ("b", "b"), ("b", "c"), ("b", "c")])),
         ("two parts", Graph.from_edges(["a", "b", "c", "x", "y", "z"],
                                         [("a", "b"), ("b", "c"), ("c", "a"), ("x", "y"), ("x", "z"), ("x", "x")]))]


@pytest.mark.parametrize("name, G", SMALL, ids=[s for s, _ in SMALL])
def test_morse_equals_the_squares_on_small_graphs(name, G):
    for n in range(1, 5):
        for ordered in (False, True):
            if G.num_vertices < n or (ordered and n == 4 and G.num_vertices > 6):
                continue
            X = ConfigurationSpace(G, n, ordered)
            # every component's base, not only the default one
            for comp in X.components()[:4]:
                base = comp[0]
                H = MorseHomology(G, n, ordered, base)
                assert H.invariants == squares_h1(G, n, ordered, base), (name, n, ordered, base)


@settings(max_examples=40, deadline=None)
@given(st.integers(2, 6), st.integers(0, 5), st.integers(0, 10 ** 6), st.integers(1, 4),
       st.booleans(), st.booleans())
def test_morse_equals_the_squares_and_the_reference(nv, extra, seed, n, ordered, connected):
    G = random_multigraph(nv, nv - 1 + extra, seed=seed, connected=connected)
    if G.num_vertices < n or (ordered and n == 4):
        return
    P = cube_presentation(G, n, ordered)
    H = MorseHomology(G, n, ordered, P.base)
    assert H.invariants == squares_h1(G, n, ordered, P.base) == P.abelian_invariants()
    gens = [g.motion for g in P.generators]
    assert H.generated_by(gens)
    if H.invariants:
        # the classes of the squared loops generate 2 H_1, not H_1
        assert not H.generated_by([m * m for m in gens])
    rep_m, rep_s = verify(P), verify(P, method="squares")
    assert rep_m.ok and rep_s.ok
    assert rep_m.checks[2][2].split(" from ")[0] == rep_s.checks[2][2].split(" from ")[0]


def test_chain_of_a_loop_is_additive_and_kills_boundaries():
    G = complete_graph(5)
    P = cube_presentation(G, 2)
    H = MorseHomology(G, 2, base=P.base)
    a, b = P.motion(0), P.motion(1)

    def add(u, v, s=1):
        out = dict(u)
        for j, x in v.items():
            out[j] = out.get(j, 0) + s * x
        return {j: x for j, x in out.items() if x}

    assert H.chain_of(a * b) == add(H.chain_of(a), H.chain_of(b))
    assert H.chain_of(a * b * a.inverse() * b.inverse()) == {}
    assert H.chain_of(a.inverse()) == add({}, H.chain_of(a), -1)
    with pytest.raises(ValueError):
        H.chain_of(Motion(G, P.base, [1]))


# -------------------------------------------------------- MATH.md 7 facts
@pytest.mark.parametrize("G, n", [(complete_graph(5), 2), (complete_graph(5), 3),
                                  (complete_bipartite_graph(3, 3), 2), (complete_bipartite_graph(3, 4), 2),
                                  (petersen(), 2), (complete_graph(6), 2)],
                         ids=["K5", "K5-3", "K33", "K34", "Petersen", "K6"])
def test_three_connected_nonplanar(G, n):
    assert MorseHomology(G, n).invariants == [0] * G.betti_number() + [2]


@pytest.mark.parametrize("G, n", [(complete_graph(4), 2), (wheel(4), 2), (wheel(5), 3),
                                  (complete_graph(4).smallest_subdivision(3), 3)],
                         ids=["K4", "W4", "W5-3", "K4/3"])
def test_three_connected_planar(G, n):
    assert MorseHomology(G, n).invariants == [0] * (G.betti_number() + 1)


def test_stars_trees_cycles_surfaces():
    for k in range(3, 7):
        for n in range(2, 5):
            H = MorseHomology(star(k).smallest_subdivision(n), n)
            assert H.invariants == [0] * star_rank(k, n), (k, n)
    for seed in range(5):
        T = random_tree(12, seed=seed)
        assert MorseHomology(T, 2).invariants == [0] * tree_rank(T)
    for m, n in ((4, 3), (6, 2), (7, 5)):
        assert MorseHomology(cycle(m), n).invariants == [0]
        assert MorseHomology(cycle(m), n, ordered=True).invariants == [0]
    # OD(K_5, 2), OD(K_{3,3}, 2): orientable surfaces of genus 6 and 4
    assert MorseHomology(complete_graph(5), 2, ordered=True).invariants == [0] * 12
    assert MorseHomology(complete_bipartite_graph(3, 3), 2, ordered=True).invariants == [0] * 8


BIG = [("K5", complete_graph(5), 5, [0] * 6 + [2]), ("K4", complete_graph(4), 7, [0] * 4),
       ("W5", wheel(5), 5, [0] * 6), ("W4", wheel(4), 6, [0] * 5), ("theta3", theta(3), 10, [0] * 3)]


@pytest.mark.parametrize("name, G, n, expected", BIG, ids=[b[0] for b in BIG])
def test_big_complexes_by_the_facts(name, G, n, expected):
    # topological groups on the smallest subdivisions: 10^7 .. 7 * 10^8 cells,
    # out of reach of the squares; 3-connected: Z^beta_1 (+ Z/2 non-planar), Z^(beta_1 + 1) planar
    H = G.smallest_subdivision(n)
    assert ConfigurationSpace(H, n).num_cells() > 10 ** 7
    M = MorseHomology(H, n)
    assert M.invariants == expected
    c0, c1, c2 = M.num_critical
    assert c1 - c0 + 1 >= len(expected)  # a cycle basis at least as big as H_1's rank


# ----------------------------------------------------------------- verify
def test_verify_has_no_limit_by_default():
    B = braid_group(theta(3), 10)  # 7 * 10^8 cells
    r = verify(B)
    assert r.ok, str(r)
    assert "skipped" not in r.checks[2][2] and "Morse complex" in r.checks[2][2]
    assert "H_1 = Z^3 " in r.checks[2][2]
    assert verify(B.simplified()).ok
    # an explicit limit is still honoured
    assert "skipped: complex too large" in verify(B, max_cells=10 ** 6).checks[2][2]
    with pytest.raises(ValueError):
        verify(B, method="magic")


def test_broken_presentations_fail_the_h1_check():
    P = cube_presentation(complete_graph(5), 2)
    # drop a generator (and the relators that use it): the abelianization changes
    keep = list(range(1, P.num_generators))
    Q = Presentation([P.generators[i] for i in keep], [], graph=P.graph, robots=2, base=P.base)
    r = verify(Q)
    assert [p for _, p, _ in r.checks] == [True, True, False]
    # a relator that kills a class: not null-homotopic, and H_1 is too small
    Q = Presentation(P.generators, list(P.relators) + [[1]], graph=P.graph, robots=2, base=P.base)
    assert [p for _, p, _ in verify(Q).checks] == [True, False, False]
    # the same invariants, but the loops' classes do not generate: a tree's free group
    # with one generator's motion squared
    T = random_tree(10, seed=4)
    R = cube_presentation(T, 2)
    assert R.num_relators == 0 and R.num_generators == tree_rank(T) > 1
    gens = list(R.generators)
    gens[0] = type(gens[0])(gens[0].name, gens[0].motion * gens[0].motion, "")
    r = verify(Presentation(gens, [], graph=R.graph, robots=2, base=R.base))
    assert [p for _, p, _ in r.checks] == [True, True, False]
    assert "do NOT generate" in r.checks[2][2]
    assert [p for _, p, _ in verify(Presentation(gens, [], graph=R.graph, robots=2, base=R.base),
                                    method="squares").checks] == [True, True, False]


def test_broken_engine_presentation_on_a_big_complex():
    # B_10(theta_3): square every generator's motion; the relators then fail
    # too, but the H_1 check must fail on its own: classes generate 2 H_1
    B = braid_group(theta(3), 10).simplified()
    gens = [type(g)(g.name, g.motion * g.motion, "") for g in B.generators]
    r = verify(Presentation(gens, B.relators, graph=B.graph, robots=10, base=B.base))
    assert not r.checks[2][1] and "do NOT generate" in r.checks[2][2]


@pytest.mark.slow
@pytest.mark.parametrize("name, G, n, expected", BIG, ids=[b[0] for b in BIG])
def test_verify_engine_presentations_on_big_complexes(name, G, n, expected):
    B = braid_group(G, n)
    r = verify(B)
    assert r.ok and "Morse complex" in r.checks[2][2], str(r)
    assert B.abelian_invariants() == expected


@pytest.mark.slow
def test_verify_b2_of_300_edge_graphs():
    from braidlang.families import grid
    for G in (grid(10, 16), random_multigraph(100, 300, seed=1, loops=False, multiple=False)):
        B = braid_group(G, 2)
        r = verify(B)
        assert r.ok and "Morse complex" in r.checks[2][2], str(r)


def test_checks_not_run_are_marked_skip_not_fail():
    from braidlang.presentation import Presentation
    rep = verify(Presentation(["a", "b"], [[1, 2, -1, -2]]))
    assert not rep.ok
    assert rep.skipped == ["relators are null-homotopic", "abelianization is H_1"]
    lines = str(rep).splitlines()
    assert lines[1] == "  [FAIL] generators are loops at the base: the presentation has no graph"
    assert lines[2].startswith("  [skip] relators are null-homotopic: skipped: ")
    assert lines[3].startswith("  [skip] abelianization is H_1: skipped: ")
    # skipped for size: the report passes, and still says the check was not run
    from braidlang.families import star
    from braidlang.groups import braid_group
    small = verify(braid_group(star(3), 2), max_cells=1)
    assert small.ok and small.skipped == ["abelianization is H_1"]
    assert "  [skip] abelianization is H_1: skipped: complex too large" in str(small)


def test_report_names_configurations_without_python_quotes():
    from braidlang.families import grid, star
    from braidlang.groups import braid_group
    assert "valid loop at [1, v]" in str(verify(braid_group(star(3), 2)))
    rep = str(verify(braid_group(grid(2, 3), 2, discrete=True)))
    assert 'valid loops at ["2,1", "2,2"]' in rep

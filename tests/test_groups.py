"""braid_group (the engine) against the reference presentation and verify().

On the same graph and robots: ``verify`` passes (generator loops valid,
relators null-homotopic, abelianization = H_1 through the motions), the
abelian invariants agree with ``reference.braid_group_cube``, and so do the
numbers of homomorphisms onto Z/2, Z/3 and S_3 (after Tietze on both sides).
"""
from __future__ import annotations

import random

import pytest

from braidlang.families import (complete_bipartite_graph, complete_graph, cycle, petersen,
                                random_multigraph, random_tree, star, theta, wheel)
from braidlang.graph import Graph
from braidlang.groups import braid_group
from braidlang.motion import Motion
from braidlang.reference import braid_group_cube
from braidlang.verify import verify


def compare(G: Graph, n: int, homs: bool = True):
    B = braid_group(G, n, discrete=True)
    report = verify(B)
    assert report.ok, str(report)
    R = braid_group_cube(G, n)
    assert B.abelian_invariants() == R.abelian_invariants()
    if homs:
        S, RS = B.simplified(), R.simplified()
        assert S.abelian_invariants() == B.abelian_invariants()
        targets = ("Z2", "Z3", "S3") if max(S.num_generators, RS.num_generators) <= 8 else ("Z2", "Z3")
        for t in targets:
            assert S.count_homomorphisms(t) == RS.count_homomorphisms(t), t
    return B


def _cases():
    cases = []
    rng = random.Random(2024)
    # random trees
    for s in range(25):
        T = random_tree(rng.randint(3, 11), seed=s)
        cases += [(T, 2), (T, 3)]
    # random multigraphs up to 12 edges (planar and not), n = 2, 3; up to 8 edges for n = 4
    for s in range(60):
        nv = rng.randint(3, 7)
        ne = rng.randint(nv, 12)
        G = random_multigraph(nv, ne, seed=1000 + s, loops=(s % 3 == 0), multiple=(s % 2 == 0))
        cases.append((G, 2))
        if ne <= 10:
            cases.append((G, 3))
        if ne <= 8 and nv >= 5:
            cases.append((G, 4))
    # simple non-planar ones
    for s in range(10):
        G = random_multigraph(7, 12, seed=3000 + s, loops=False, multiple=False)
        cases.append((G, 2))
    # subdivided
    for s in range(12):
        G = random_multigraph(4, rng.randint(4, 6), seed=2000 + s).subdivide(2)
        cases.append((G, 2))
        if G.num_edges <= 10:
            cases.append((G, 3))
    return cases


@pytest.mark.parametrize("G, n", _cases())
def test_engine_matches_reference(G, n):
    compare(G, n)


@pytest.mark.parametrize("G, n", [(complete_graph(5), 2), (complete_bipartite_graph(3, 3), 2),
                                  (petersen(), 2), (wheel(5), 3), (theta(4), 3), (cycle(5), 4),
                                  (star(5), 3)])
def test_families_topological(G, n):
    B = braid_group(G, n)
    assert verify(B).ok
    R = braid_group_cube(B.graph, n)
    assert B.abelian_invariants() == R.abelian_invariants()


def test_presentation_metadata_and_rewriting():
    B = braid_group(complete_graph(4), 3)
    assert B.method == "kurlin" and B.robots == 3 and not B.ordered
    assert B.graph.num_vertices > 4 and len(B.base) == 3
    assert all(g.motion.graph is B.graph and g.description for g in B.generators)
    assert any("pro:" in line for line in B.trace)
    # a generator rewrites to itself; a product to the product
    g1, g2 = B.generators[0].motion, B.generators[1].motion
    assert B.rewrite(g1).letters == (1,)
    assert B.rewrite(g1 * g2.inverse()).letters == (1, -2)
    S = B.simplified()
    w = S.rewrite(g1 * g2)
    from braidlang.homotopy import are_homotopic
    word = []
    for x in w.letters:
        m = S.generators[abs(x) - 1].motion
        word += list(m.word if x > 0 else m.inverse().word)
    assert are_homotopic(Motion(B.graph, g1.start, word), g1 * g2)
    d = B.to_json()
    assert d["format"] == "braidlang-presentation/1" and len(d["generators"]) == B.num_generators


def test_slow_cases_cube_method_dispatch():
    R = braid_group(star(3), 2, method="cube")
    assert R.abelian_invariants() == [0]


def test_topological_subdivision_depends_on_the_graph_only():
    # G + e sits on the same subdivision whether or not B_n(G) was computed first
    from braidlang import groups
    from braidlang.families import wheel
    G = wheel(5)
    Ge = G.add_hanging_edge("1", "x")
    groups._SUBDIVISIONS.clear()
    fresh = braid_group(Ge, 3)
    groups._SUBDIVISIONS.clear()
    braid_group(G, 3)
    after = braid_group(Ge, 3)
    assert fresh.graph == after.graph and fresh.graph.is_sufficiently_subdivided(3)
    assert after.abelian_invariants() == fresh.abelian_invariants()
    assert any("extends" in line for line in after.trace)


def test_cube_method_computes_the_component_of_the_base():
    # a segment a - b and a triod: two robots on the triod's leaves 1, 2 swap
    # (B = Z), two on the segment cannot move (B = 1); the cube method used to
    # ignore the base and compute the component of the first vertices
    G = Graph.from_edges(["a", "b", "1", "2", "3", "c"], [("a", "b"), ("c", "1"), ("c", "2"), ("c", "3")])
    for method in ("kurlin", "cube"):
        B = braid_group(G, 2, discrete=True, base=["1", "2"], method=method)
        assert B.base == ("1", "2")
        assert B.simplified().abelian_invariants() == [0]
        assert braid_group(G, 2, discrete=True, base=["a", "b"], method=method).abelian_invariants() == []
    from braidlang.groups import BraidGroupError, pure_braid_group
    with pytest.raises(BraidGroupError, match="the base configuration has 1 robot, not 2"):
        braid_group(G, 2, discrete=True, base=["1"], method="cube")
    with pytest.raises(BraidGroupError, match="the base configuration has 1 robot, not 2"):
        pure_braid_group(G, 2, discrete=True, base=["1"], method="cube")


def test_empty_spaces_and_bad_orders_are_named_for_each_method():
    from braidlang.families import path_graph
    from braidlang.groups import BraidGroupError, pure_braid_group
    P = path_graph(2)  # 3 vertices
    msg = "{}(G, 5) is empty: 5 robots need 5 distinct vertices, but the graph has 3"
    for method in ("kurlin", "cube"):
        with pytest.raises(BraidGroupError) as e:
            braid_group(P, 5, discrete=True, method=method)
        assert str(e.value) == msg.format("UD")
        with pytest.raises(BraidGroupError) as e:
            pure_braid_group(P, 5, discrete=True, method=method)
        assert str(e.value) == msg.format("OD")
    K = complete_graph(3)
    for bad in ("abc", 5, [0, 1, 1], [0, 1], [0, 1, 2.0], [True, 1, 2]):
        for discrete in (True, False):
            with pytest.raises(BraidGroupError, match="the order must"):
                braid_group(K, 2, discrete=discrete, order=bad)
    assert braid_group(K, 2, discrete=True, order=(2, 1, 0)).abelian_invariants() == [0]
    import numpy as np  # numpy's integers are edge indices too
    assert braid_group(K, 2, discrete=True, order=np.arange(3)[::-1]).abelian_invariants() == [0]

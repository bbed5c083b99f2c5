"""Pure graph braid groups P_n(G) = pi_1 OD(G, n) by the ordered engine
(issue 6, Problem 1): against the reference presentation, verify, the
components of OD, the index-n! relation to B_n(G), and the known facts."""
from __future__ import annotations

from math import factorial

import pytest

from braidlang.configuration_space import ConfigurationSpace
from braidlang.families import (complete_bipartite_graph, complete_graph, cycle, path_graph, random_multigraph,
                                random_tree, star, theta)
from braidlang.graph import Graph
from braidlang.groups import BraidGroupError, components, pure_braid_group, pure_index_check
from braidlang.homotopy import are_homotopic
from braidlang.motion import Motion
from braidlang.reference import cube_presentation
from braidlang.verify import verify


def _g(nv: int, edges) -> Graph:
    return Graph.from_edges([str(i) for i in range(nv)], [(str(a), str(b)) for a, b in edges])


def _corpus(n_graphs: int, nv: int, ne: int, n: int):
    out = []
    for s in range(n_graphs):
        G = random_multigraph(nv, ne, seed=s)
        if G.is_connected():
            out.append((f"multigraph{s}", G, n))
    for s in range(n_graphs // 2):
        out.append((f"tree{s}", random_tree(nv + 1, seed=s), n))
    return out


CORPUS = ([("triod", star(3), 2), ("star4", star(4), 3), ("path4", path_graph(4), 2), ("path5", path_graph(5), 3),
           ("cycle4", cycle(4), 3), ("cycle5", cycle(5), 3), ("theta3", theta(3), 2), ("K4", complete_graph(4), 3),
           ("H", _g(6, [(0, 1), (0, 2), (0, 3), (3, 4), (3, 5)]), 2),
           ("loops", _g(3, [(0, 0), (0, 1), (1, 2), (1, 2), (2, 0)]), 3)]
          + _corpus(24, 5, 7, 2) + _corpus(16, 5, 7, 3) + _corpus(6, 5, 6, 4))


def _same_group(P, C):
    S, T = P.simplified(), C.simplified()
    assert S.abelian_invariants() == T.abelian_invariants()
    if max(S.num_generators, T.num_generators) <= 7:  # counting onto S_3 is exponential in the rank
        for target in ("Z2", "Z3", "S3"):
            assert S.count_homomorphisms(target) == T.count_homomorphisms(target), target


# the topological n = 4 cases (subdivided: the reference complex and verify
# dominate) take seconds to a minute each
PARAMS = [pytest.param(name, G, n, d, id=f"{name}-n{n}-{'discrete' if d else 'topological'}",
                       marks=[pytest.mark.slow] if (n >= 4 and not d) else [])
          for name, G, n in CORPUS for d in (True, False)]


@pytest.mark.parametrize("name,G,n,discrete", PARAMS)
def test_engine_matches_reference_and_verifies(name, G, n, discrete):
    H = G if discrete else G.smallest_subdivision(n)
    if n > H.num_vertices:
        pytest.skip("UD empty")
    P = pure_braid_group(G, n, discrete=discrete)
    if not discrete:
        # a graph built by steps sits on its history's subdivision (groups._subdivision)
        assert P.graph.is_sufficiently_subdivided(n)
        assert P.graph.num_edges >= H.num_edges and P.graph.betti_number() == G.betti_number()
        H = P.graph
    assert P.ordered and P.graph == H and all(g.motion.ordered for g in P.generators)
    rep = verify(P)
    assert rep.ok, str(rep)
    # the reference presentation of the same component (the base's)
    _same_group(P, cube_presentation(H, n, ordered=True, base=P.base))
    # the components of OD, counted by the engine's recursion, against the complex
    nc = ConfigurationSpace(H, n, ordered=True).num_components()
    assert P.notes["components"] == nc == len(components(G, n, discrete=discrete))


@pytest.mark.parametrize("name,G,n", CORPUS[:10] + CORPUS[10::4], ids=lambda c: str(c)[:20])
def test_rewriting_generators_and_products(name, G, n):
    P = pure_braid_group(G, n, discrete=True)
    gm = [g.motion for g in P.generators]

    def motion_of(letters):
        m = Motion(P.graph, gm[0].start_idx, (), ordered=True)
        for a in letters:
            m = m * (gm[a - 1] if a > 0 else gm[-a - 1].inverse())
        return m

    # the rewritten word, read back as motions, is homotopic to the loop (the
    # generators' motions are in normal form, so the word may differ by relators)
    for g in gm[:6]:
        assert are_homotopic(motion_of(P.rewrite(g).letters), g)
    if len(gm) >= 2:
        m = gm[0] * gm[1].inverse() * gm[0]
        assert are_homotopic(motion_of(P.rewrite(m).letters), m)


def test_known_facts():
    # OD(K_5, 2), OD(K_33, 2): closed orientable surfaces of genus 6 and 4
    for G, rank in ((complete_graph(5), 12), (complete_bipartite_graph(3, 3), 8)):
        S = pure_braid_group(G, 2, discrete=True).simplified()
        assert S.abelian_invariants() == [0] * rank
        assert S.num_generators == rank and S.num_relators == 1
        assert sorted(S.relators[0].letters) == sorted([i for i in range(1, rank + 1)]
                                                       + [-i for i in range(1, rank + 1)])
    # P_2 of the triod is Z (a full twist)
    S = pure_braid_group(star(3), 2).simplified()
    assert (S.num_generators, S.num_relators) == (1, 0)
    # a path: n! components, all contractible; a cycle: (n-1)! components, each Z
    assert len(components(path_graph(5), 3)) == 6
    assert pure_braid_group(path_graph(5), 3).simplified().num_generators == 0
    assert len(components(cycle(5), 3)) == 2
    assert pure_braid_group(cycle(5), 3).simplified().abelian_invariants() == [0]
    # the triod with 3 robots and one free vertex: 6 components, discrete trees
    assert len(components(star(3), 3)) == 6


def test_components_and_base():
    G = path_graph(4)
    reps = components(G, 2)
    assert len(reps) == 2 and len(set(reps)) == 2
    # each representative's component is the one computed from it as base
    for rep in reps:
        P = pure_braid_group(G, 2, discrete=True, base=list(rep))
        assert tuple(P.base) == rep and verify(P).ok
    assert components(G, 2, ordered=False) == [("1", "2")]
    D = _g(5, [(0, 1), (2, 3), (3, 4), (4, 2)])  # a segment and a triangle
    assert len(components(D, 2, ordered=False)) == 3
    # OD: robots 1,2 on the segment (2 orders), on the triangle (1 cyclic order), split (2 ways)
    assert len(components(D, 2)) == ConfigurationSpace(D, 2, ordered=True).num_components() == 5
    P = pure_braid_group(D, 2, discrete=True, base=["0", "2"])
    assert P.simplified().abelian_invariants() == [0] and verify(P).ok


def test_errors_and_small_n():
    with pytest.raises(BraidGroupError):
        pure_braid_group(star(3), 5, discrete=True)
    assert pure_braid_group(cycle(4), 1).simplified().abelian_invariants() == [0]
    assert pure_braid_group(cycle(4), 0).num_generators == 0


@pytest.mark.parametrize("G,n,discrete", [(star(3), 2, True), (complete_graph(4), 3, True), (cycle(5), 3, True),
                                          (path_graph(4), 2, True), (complete_graph(5), 2, True),
                                          (theta(3), 3, False), (star(3), 3, False), (star(4), 2, True),
                                          (complete_bipartite_graph(3, 3), 2, True)]
                         + [(random_multigraph(5, 7, seed=s), 2, True) for s in range(8)]
                         + [(random_tree(6, seed=s), 3, True) for s in range(4)])
def test_index_of_pure_subgroup(G, n, discrete):
    if not G.is_connected():
        pytest.skip("disconnected")
    r = pure_index_check(G, n, discrete=discrete)
    assert r["index"] == r["expected"] == factorial(n) // r["components"]
    assert r["chi_OD"] == factorial(n) * r["chi_UD"]
    assert r["ok"]
    # the images are loops: the forgotten generator motions are loops at B's base
    B = r["braid"]
    for g in r["pure"].generators:
        m = Motion(B.graph, g.motion.start_idx, g.motion.word, ordered=False)
        assert m.is_loop and tuple(m.start) == tuple(B.base)

"""QA walk 11: the 2-point theory (light planar graphs, lem:ChooseEdge,
pro:2pointGroupsUnordered) and the commutator conjecture, against independent
computations: a brute-force reading of the paper's definitions, the cube
complex (method="cube"), homomorphism counts and the Wicks form."""
from __future__ import annotations

import itertools
from functools import lru_cache

import networkx as nx
import pytest

from braidlang.conjecture import all_commutators, commutator_tietze
from braidlang.families import complete_graph, star, theta
from braidlang.graph import Graph
from braidlang.groups import braid_group
from braidlang.light_planar import (_disjoint_cycles_commutator, _net_chain, build_as_in_choose_edge,
                                    edge_order, induction_generators, is_buildable, is_light,
                                    two_point_check)
from braidlang.presentation import Presentation
from braidlang.session import Session
from braidlang.words import Word


def _graph(nv: int, ends) -> Graph:
    names = [str(i) for i in range(nv)]
    return Graph.from_edges(names, [(names[a], names[b]) for a, b in ends])


# ------------------------------------------- brute force of the definitions
def _cycles_bf(ends, es) -> list[frozenset]:
    """Cycles among the edge ids es: the elements of the cycle space (XOR of
    fundamental cycles) that are connected and 2-regular."""
    es = list(es)
    parent: dict[int, int] = {}

    def find(x):
        while parent.setdefault(x, x) != x:
            x = parent[x]
        return x

    T, fund = nx.Graph(), []
    for k in es:
        a, b = ends[k]
        if find(a) == find(b):
            if a == b:
                fund.append(frozenset([k]))
            else:
                p = nx.shortest_path(T, a, b)
                fund.append(frozenset([k] + [T[p[i]][p[i + 1]]["k"] for i in range(len(p) - 1)]))
        else:
            parent[find(a)] = find(b)
            T.add_edge(a, b, k=k)
    out = []
    for r in range(1, len(fund) + 1):
        for comb in itertools.combinations(fund, r):
            s = frozenset(k for k in frozenset().union(*comb) if sum(k in c for c in comb) % 2)
            g = nx.MultiGraph([ends[k] for k in s])
            if all(d == 2 for _, d in g.degree()) and nx.is_connected(g):
                out.append(s)
    return out


def _verts(ends, s):
    return {v for k in s for v in ends[k]}


def _minus_nbhd(ends, es, h):
    r, w = ends[h]
    return [k for k in es if r not in ends[k] and w not in ends[k]]


def _light_bf(nv, ends) -> bool:
    es = range(len(ends))
    on = {h: set().union(set(), *[_verts(ends, c) for c in _cycles_bf(ends, _minus_nbhd(ends, es, h))])
          for h in es}
    return all(any(not on[h] & _verts(ends, C) for h in C) for C in _cycles_bf(ends, es))


def _admissible_bf(nv, ends, es, h) -> bool:
    r, w = ends[h]
    H = _minus_nbhd(ends, es, h)
    V = set().union(set(), *[_verts(ends, c) for c in _cycles_bf(ends, H)])
    if not any(h in C and not _verts(ends, C) & V for C in _cycles_bf(ends, es)):
        return False
    g = nx.MultiGraph([ends[k] for k in H])
    g.add_nodes_from(v for v in range(nv) if v not in (r, w))
    comp = {v: i for i, cc in enumerate(nx.connected_components(g)) for v in cc}
    return len({comp[v] for v in V}) <= 1


def _betti(nv, ends, es):
    g = nx.MultiGraph([ends[k] for k in es])
    g.add_nodes_from(range(nv))
    return len(es) - nv + nx.number_connected_components(g)


def _buildable_bf(nv, ends) -> bool:
    @lru_cache(None)
    def solve(es):
        b = _betti(nv, ends, es)
        return b == 0 or any(_betti(nv, ends, es - {h}) == b - 1 and _admissible_bf(nv, ends, es, h)
                             and solve(es - {h}) for h in es)
    return solve(frozenset(range(len(ends))))


def test_light_and_buildable_agree_with_brute_force_on_the_atlas():
    # every connected atlas graph on <= 6 vertices with beta_1 <= 6 (the full
    # atlas up to 7 vertices agrees too: 996 graphs for lightness, 954 buildable)
    n = 0
    for g in nx.graph_atlas_g()[1:209]:
        if not nx.is_connected(g) or g.number_of_edges() - g.number_of_nodes() + 1 > 6:
            continue
        G = _graph(g.number_of_nodes(), list(g.edges))
        ends = list(G.ends)
        assert is_light(G) == _light_bf(G.num_vertices, ends), list(g.edges)
        if G.num_edges:
            assert is_buildable(G) == _buildable_bf(G.num_vertices, ends), list(g.edges)
        n += 1
    assert n > 130


@pytest.mark.parametrize("ends", [
    [(0, 1), (1, 2), (2, 0), (0, 0), (1, 1), (2, 2)],          # triangle with three loops
    [(0, 1), (1, 2), (2, 0), (0, 1), (2, 3), (3, 3)],
    [(0, 1), (1, 2), (2, 3), (3, 0), (0, 2), (1, 3), (1, 1)],  # K_4 with a loop
    [(0, 1), (0, 1), (1, 2), (1, 2), (2, 0), (2, 0)],
    [(0, 1), (1, 2), (2, 3), (3, 4), (4, 0), (0, 2), (2, 4), (4, 1)],
])
def test_multigraph_orders_satisfy_choose_edge_step_by_step(ends):
    nv = 1 + max(max(e) for e in ends)
    G = _graph(nv, ends)
    ends = list(G.ends)
    assert is_light(G) == _light_bf(nv, ends)
    built = _buildable_bf(nv, ends)
    assert is_buildable(G) == built
    if built:
        order = edge_order(G)
        es = [k for k in range(len(ends)) if k not in order]
        assert len(es) == nv - 1 and _betti(nv, ends, es) == 0  # a spanning tree
        for h in order:  # each step's condition, checked by brute force
            es.append(h)
            assert _admissible_bf(nv, ends, es, h)


# ------------------------------------------- pro:2pointGroupsUnordered
# atlas graphs G1065 and G1104 (7 vertices): buildable; the engine's relators
# along the order of lem:ChooseEdge were not all commutators, raw or simplified,
# until it took the stable letters of the proof of pro:2pointGroupsUnordered
G1065 = [(0, 1), (0, 2), (0, 3), (0, 4), (0, 5), (1, 2), (1, 5), (1, 6), (2, 3), (2, 6), (4, 5),
         (4, 6), (5, 6)]
G1104 = [(0, 1), (0, 5), (0, 6), (1, 3), (1, 4), (2, 3), (2, 4), (2, 5), (2, 6), (3, 4), (3, 6),
         (4, 5), (5, 6)]


@pytest.mark.parametrize("ends", [G1065, G1104], ids=["G1065", "G1104"])
def test_engine_relators_are_commutators_of_motions_along_disjoint_cycles(ends):
    G = _graph(7, ends)
    assert is_buildable(G)
    c = two_point_check(G)
    assert c.commutators_raw and not c.commutators_tietze and c.disjoint_cycles
    C = c.commutator_presentation
    assert C.num_relators > 0 and all_commutators(C)
    assert C.num_generators == c.generators == c.induction == c.rank_h1 == 9 - (ends == G1104)
    assert any("as in the proof of pro:2pointGroupsUnordered" in line for line in C.trace)
    # the same group as the cube complex's (independent of the engine)
    Q = braid_group(G, 2, method="cube")
    assert C.abelian_invariants() == Q.abelian_invariants() == [0] * C.num_generators
    assert C.count_homomorphisms("S3") == Q.count_homomorphisms("S3")


# 9 vertices, 16 edges, buildable
G9 = [(0, 2), (0, 6), (0, 8), (0, 3), (1, 2), (1, 7), (1, 4), (2, 6), (2, 3), (3, 8), (3, 7),
      (5, 6), (5, 8), (5, 7), (6, 7), (7, 8)]
# the engine's raw relators of B_2(G9) before it took the proof's stable letters:
# one needs two Tietze moves (the first only shortens it from 18 letters to 14)
G9_OLD_RELATORS = [
    "g4*g1^-1*g5*g4^-1*g6*g3^-1*g5^-1*g1*g3*g6^-1", "g5*g6*g7*g1^-1*g6^-1*g5^-1*g1*g7^-1",
    "g4*g1^-1*g8*g3*g1*g4^-1*g3^-1*g8^-1", "g5^-1*g1*g7^-1*g5*g9*g7*g1^-1*g9^-1",
    "g8*g5^-1*g1*g7^-1*g5*g9*g7*g1^-1*g6^-1*g8^-1*g6*g9^-1",
    "g3^-1*g1^-1*g5*g3*g10*g5^-1*g1*g10^-1",
    "g6^-1*g8*g6*g1*g7^-1*g10*g4^-1*g5^-1*g7*g1^-1*g5*g3*g4*g1^-1*g3^-1*g8^-1*g1*g10^-1"]


def test_commutator_tietze_goes_on_from_shorter_products():
    Q = braid_group(_graph(9, G9), 2, method="cube")
    assert Q.abelian_invariants() == [0] * 10 and Q.count_homomorphisms("S3") == 1041318
    P = Presentation([f"g{i}" for i in range(1, 11)], G9_OLD_RELATORS)
    assert not all_commutators(P) and not all_commutators(P.simplified())
    C = commutator_tietze(P)
    assert C.num_generators == 10 and C.num_relators == 7 and all_commutators(C)
    assert C.abelian_invariants() == [0] * 10 and C.count_homomorphisms("S3") == 1041318
    assert commutator_tietze(P, rounds=1) is None  # one round is not enough
    # the engine's own relators are commutators now
    c = two_point_check(_graph(9, G9))
    assert c.commutators_raw and c.disjoint_cycles and c.generators == c.induction == 10
    assert c.presentation.count_homomorphisms("S3") == 1041318


def test_commutator_tietze_is_a_consequence_and_keeps_motions():
    P = Presentation(["a", "b", "t"], ["a*b*a^-1*b^-1", "t*a*t^-1*b*a*b^-1*a^-2"])
    assert not all_commutators(P)
    T = commutator_tietze(P)
    assert [str(r) for r in T.relators] == ["a*b*a^-1*b^-1", "a^-1*t*a*t^-1"]
    assert T.count_homomorphisms("S3") == P.count_homomorphisms("S3")
    # a relator with nonzero exponent sum can never become a commutator
    assert commutator_tietze(Presentation(["a", "b"], ["a*b*a^-1*b^-1", "a^2"])) is None
    # motions stay with the generators
    G = _graph(7, G1065)
    P = braid_group(build_as_in_choose_edge(G).graph, 2)
    T = commutator_tietze(P)
    assert [T.motion(i) for i in range(T.num_generators)] == \
        [P.motion(i) for i in range(P.num_generators)]


# a tree with a loop at a leaf; a buildable multigraph whose B_2 has rank 7
TREE_LOOP = [(0, 1), (1, 2), (1, 3), (2, 4), (3, 5), (4, 4)]
MULTI = [(0, 2), (0, 5), (1, 3), (1, 4), (2, 3), (3, 4), (3, 5), (3, 5)]


@pytest.mark.parametrize("ends, rank", [(TREE_LOOP, 3), (MULTI, 7)])
def test_two_point_check_of_a_multigraph_runs_where_b2_is_computed(ends, rank):
    G = _graph(6, ends)
    assert is_buildable(G)
    # B_2 by the cube complex of the sufficient subdivision: free of this rank
    assert braid_group(G, 2, method="cube").abelian_invariants() == [0] * rank
    c = two_point_check(G)
    # was: the induction counted on the multigraph's own UD(G, 2), 2 and 6
    assert c.built and c.notes
    assert c.generators == c.induction == c.rank_h1 == rank
    assert c.commutator_relators and c.disjoint_cycles
    # the multigraph's own count is that of UD(G, 2), not of B_2
    b = build_as_in_choose_edge(G)
    assert induction_generators(b, G) == braid_group(b.graph, 2, discrete=True).num_generators == rank - 1


def test_generator_kinds_are_read_from_the_motions():
    # pro:2pointGroupsUnordered: (deg v-1)(deg v-2)/2 triod swaps and one cycle run per h_i
    c = two_point_check(star(5))
    assert (c.swaps, c.cycle_runs, c.other) == (6, 0, 0)
    c = two_point_check(theta(4).smallest_subdivision(2))
    assert (c.swaps, c.cycle_runs, c.other) == (3, 3, 0)
    c = two_point_check(complete_graph(4))   # B_2(K_4) = F_4 (pro's formula says 7)
    assert (c.generators, c.predicted, c.swaps, c.cycle_runs) == (4, 7, 1, 3)
    P = braid_group(build_as_in_choose_edge(complete_graph(4)).graph, 2)
    for i in range(P.num_generators):
        ch = _net_chain(P, i)
        assert not ch or (set(ch.values()) <= {1, -1} and len(ch) == 3)  # triangles of K_4


def test_disjoint_cycles_is_checked_not_assumed():
    G = Graph.from_edges("a b c p q x y z".split(),
                         [("a", "b"), ("b", "c"), ("c", "a"), ("c", "p"), ("p", "q"), ("q", "x"),
                          ("x", "y"), ("y", "z"), ("z", "x")])
    c = two_point_check(G)
    P = c.commutator_presentation
    assert c.disjoint_cycles and P.num_relators == 1
    run = [i for i in range(P.num_generators) if _net_chain(P, i)]
    # the relator commutes runs around the two triangles; a commutator of a run
    # with itself, or of two runs of the same triangle, is not one of disjoint cycles
    tri = {}
    for i in run:
        tri.setdefault(frozenset(v for k in _net_chain(P, i) for v in P.graph.ends[k]), []).append(i)
    assert len(tri) == 2
    one = next(iter(tri.values()))
    i = one[0] + 1
    assert not _disjoint_cycles_commutator(P, Word([i, i, -i, -i]))
    if len(one) > 1:
        j = one[1] + 1
        assert not _disjoint_cycles_commutator(P, Word([i, j, -i, -j]))
    a, b = [t[0] + 1 for t in tri.values()]
    assert _disjoint_cycles_commutator(P, Word([a, b, -a, -b]))


# ------------------------------------------------------------ the stdlib
def _call(S: Session, name: str, *args):
    S["__args"] = list(args)
    return S.run(f"CallFuncList({name}, __args);")


def test_star_braid_rank_refuses_what_it_cannot_mean():
    S = Session()
    for n in (1, 2, 3):
        for k in range(1, 6):
            inv = braid_group(star(k), n, method="cube").abelian_invariants()
            assert _call(S, "StarBraidRank", n, k) == sum(1 for x in inv if x == 0)
    assert _call(S, "StarBraidRank", 1, 0) == 0 and _call(S, "StarBraidRank", 0, 0) == 0
    for args in ((2, 0), (3, 0), (-1, 3), (2, -1)):   # were 1, 1, 1, 3
        with pytest.raises(Exception, match="StarBraidRank"):
            _call(S, "StarBraidRank", *args)


def test_a_disconnected_graph_is_not_buildable():
    # was: a LightnessError from IsBuildableAsInChooseEdge, and True for two isolated vertices
    two_edges = Graph.from_edges(["a", "b", "c", "d"], [("a", "b"), ("c", "d")])
    assert is_buildable(two_edges) is False
    assert is_buildable(Graph.from_edges(["a", "b"], [])) is False
    assert is_buildable(Graph.from_edges(["a"], [])) is True
    S = Session()
    S["G"] = two_edges
    assert S.run("IsBuildableAsInChooseEdge(G);") is False
    assert S.run("IsLightPlanar(G);") is False

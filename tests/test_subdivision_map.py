"""The reduction to a smaller subdivision (braidlang.subdivision_map) and its
use in braid_group / pure_braid_group.

Independent checks: psi(phi(g')) == g' exactly; phi(psi(g)) is homotopic to g
(relative to the settling paths) by the RAAG word problem on G; the reduced
computation's abelian invariants and homomorphism counts equal those of the
unreduced engine and of the reference (method="cube"); verify passes on the
result and on its simplification; rewriting random loops on G gives words
whose composed generator motions are homotopic to the loop; MATH.md 7 facts.
"""
from __future__ import annotations

import random
from math import comb

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from braidlang.engine import clear_cache
from braidlang.families import complete_graph, cycle, random_tree, star, theta, wheel
from braidlang.graph import Graph
from braidlang.groups import braid_group, pure_braid_group
from braidlang.homotopy import are_homotopic
from braidlang.motion import Motion
from braidlang.planning import plan_motion
from braidlang.reference import braid_group_cube
from braidlang.subdivision_map import SubdivisionMap, extended_subdivision, reduction
from braidlang.verify import verify

TRACE = "computed on a smaller subdivision"

GRAPHS = [
    (complete_graph(4).subdivide(8), 3),
    (theta(3).subdivide(8), 2),
    (theta(3).subdivide(6), 4),
    (star(3).subdivide(6), 3),
    (star(4).subdivide(7), 4),
    (random_tree(7, seed=3).subdivide(5), 3),
    (complete_graph(4).subdivide(4), 2),
    # loops and multiple edges, subdivided: cycle chains at an essential vertex
    (Graph.from_edges(["a", "b"], [("a", "a"), ("a", "b"), ("b", "a"), ("b", "b")]).subdivide(6), 3),
]


def _compose(P, word) -> Motion:
    """The product of P's generator motions (inverses for negative letters)."""
    base = P.generators[0].motion.start_idx
    letters: list[int] = []
    for x in word.letters:
        m = P.generators[abs(x) - 1].motion
        letters += list(m.word if x > 0 else m.inverse().word)
    return Motion(P.graph, base, letters, P.ordered)


def _crowded(G: Graph, S: SubdivisionMap, n: int, rng: random.Random) -> list[int]:
    """A start with robots packed at the far ends of long chains (where psi
    shifts robots at their caps)."""
    out: set[int] = set()
    for c in rng.sample(S.chains, len(S.chains)):
        for p in range(c.gtop, 0, -1):
            if len(out) < n and rng.random() < 0.7:
                out.add(c.verts[p])
    rest = [v for v in range(G.num_vertices) if v not in out]
    out.update(rng.sample(rest, n - len(out)))
    return sorted(out)


# ------------------------------------------------------------------ the maps
def test_small_graph_shape():
    G = complete_graph(4).subdivide(8)
    S = SubdivisionMap(G, 3)
    assert S.reduces and S.small.is_sufficiently_subdivided(3)
    # every chain between essential vertices shortened to n + 1 = 4 edges
    assert sorted(len(c) for c in S.small.topological_edges()) == [4] * 6
    assert set(S.small.vertices) <= set(G.vertices)
    T = star(3).subdivide(6)
    S = SubdivisionMap(T, 3)  # leaf chains to n = 3
    assert sorted(len(c) for c in S.small.topological_edges()) == [3, 3, 3]
    assert set(S.small.hanging_vertices()) == set(T.hanging_vertices())
    # short chains and whole-component cycles and paths are left alone
    assert not SubdivisionMap(cycle(20), 3).reduces
    assert not SubdivisionMap(Graph.segment(*"abcdefgh"), 2).reduces
    assert not SubdivisionMap(complete_graph(4).subdivide(3), 3).reduces
    assert reduction(star(3).subdivide(2), 3) is None       # already short
    assert reduction(complete_graph(4).subdivide(8), 9) is None   # not sufficiently subdivided


@pytest.mark.parametrize("G, n", GRAPHS)
@pytest.mark.parametrize("ordered", [False, True])
def test_psi_phi_and_homotopy(G, n, ordered):
    S = SubdivisionMap(G, n)
    assert S.reduces
    rng = random.Random(n * 7 + ordered)
    for t in range(25):
        # psi(phi(g')) == g' exactly
        y = rng.sample(range(S.small.num_vertices), n)
        h = Motion.random_walk(S.small, y, rng.randint(0, 120), seed=t, ordered=ordered)
        lifted = S.lift(h)
        lifted.validate()
        assert S.compress(lifted) == h
        assert lifted.end_idx == S.phi_config(h.end_idx) or not ordered
        # phi(psi(g)) ~ g relative to the settling paths
        x = _crowded(G, S, n, rng) if t % 2 else rng.sample(range(G.num_vertices), n)
        if ordered:
            rng.shuffle(x)
        g = Motion.random_walk(G, x, rng.randint(0, 250), seed=100 + t, ordered=ordered)
        c = S.compress(g)
        c.validate()
        assert c.end_idx == S.psi_config(g.end_idx, ordered)
        a, b = S.settle(g.start_idx, ordered), S.settle(g.end_idx, ordered)
        assert a.end_idx == S.phi_config(c.start_idx) and b.end_idx == S.phi_config(c.end_idx)
        assert S.compress(a).word == ()  # psi of a settling path stays put
        assert are_homotopic(a * S.lift(c) * b.inverse(), g)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, len(GRAPHS) - 1), st.integers(0, 10 ** 6), st.integers(1, 300))
def test_homotopy_hypothesis(i, seed, steps):
    G, n = GRAPHS[i]
    S = SubdivisionMap(G, n)
    rng = random.Random(seed)
    x = _crowded(G, S, n, rng)
    g = Motion.random_walk(G, x, steps, seed=seed)
    a, b = S.settle(g.start_idx), S.settle(g.end_idx)
    assert are_homotopic(a * S.lift(S.compress(g)) * b.inverse(), g)


def test_extended_subdivision_extends():
    K = complete_graph(4)
    H = K.smallest_subdivision(3)
    for G2 in (K.add_edge("1", "2"), K.add_hanging_edge("1", "x"), K.add_edge("3", "3")):
        H2 = extended_subdivision(K, H, G2, 3)
        assert H2 is not None and H2.is_sufficiently_subdivided(3)
        assert H2.vertices[:H.num_vertices] == H.vertices and H2.edges[:H.num_edges] == H.edges
        assert H2.num_vertices - H.num_vertices <= G2.smallest_subdivision(3).num_vertices - H.num_vertices
    # an old chain split by the new edge would need more: no extension
    C = cycle(6)
    assert extended_subdivision(C, C.smallest_subdivision(5), C.add_edge("1", "2"), 5) is None


# --------------------------------------------------------------- the groups
CASES = [
    (complete_graph(4).subdivide(4), 2, True),
    (theta(3).subdivide(5), 3, True),
    (star(3).subdivide(5), 3, True),
    (star(4).subdivide(4), 2, False),
    (random_tree(6, seed=1).subdivide(4), 3, True),
    (wheel(4).subdivide(4), 2, False),
    (Graph.from_edges(["a", "b"], [("a", "a"), ("a", "b"), ("b", "a")]).subdivide(5), 2, True),
]


@pytest.mark.parametrize("G, n, cube", CASES)
def test_reduced_group_matches_unreduced(G, n, cube):
    for discrete in (True, False):
        B = braid_group(G, n, discrete=discrete)
        assert B.graph is G and any(line.startswith(TRACE) for line in B.trace)
        assert all(g.motion.graph is G for g in B.generators)
        U = braid_group(G, n, discrete=discrete, reduce_subdivision=False)
        assert not any(line.startswith(TRACE) for line in U.trace)
        assert B.num_generators <= U.num_generators
        inv = B.abelian_invariants()
        assert inv == U.abelian_invariants()
        if cube:
            assert inv == braid_group_cube(G, n).abelian_invariants()
        report = verify(B)
        assert report.ok, str(report)
        S, US = B.simplified(), U.simplified()
        assert all(g.motion is not None for g in S.generators)
        assert verify(S).ok
        for t in ("Z2", "Z3", "S3") if max(S.num_generators, US.num_generators) <= 7 else ("Z2", "Z3"):
            assert S.count_homomorphisms(t) == US.count_homomorphisms(t), t


def _loops(P, count: int, rng: random.Random):
    """Random loops at P's base: a random walk and a planned way back (kept
    when it returns every robot to its own place, for ordered P)."""
    G, base = P.graph, P.generators[0].motion.start_idx
    out = []
    for t in range(count * 4):
        w = Motion.random_walk(G, base, rng.randint(1, 120), seed=rng.randrange(10 ** 6), ordered=P.ordered)
        back = plan_motion(G, list(w.end_idx), list(base))
        loop = Motion(G, base, w.word + back.word, P.ordered)
        if loop.is_loop:
            out.append(loop)
        if len(out) == count:
            break
    return out


@pytest.mark.parametrize("G, n", [(complete_graph(4).subdivide(5), 3), (theta(3).subdivide(7), 2),
                                  (star(3).subdivide(6), 3)])
def test_rewriting_random_loops(G, n):
    rng = random.Random(5)
    for B in (braid_group(G, n), braid_group(G, n).simplified(), pure_braid_group(G, 2)):
        loops = _loops(B, 6, rng)
        assert loops
        for loop in loops:
            w = B.rewrite(loop)
            assert are_homotopic(_compose(B, w), loop)
        for g in B.generators[:6]:  # the engine gives an equal word, not always the letter
            assert are_homotopic(_compose(B, B.rewrite(g.motion)), g.motion)


def test_pure_reduced_matches_unreduced():
    for G, n in ((theta(3).subdivide(5), 2), (star(3).subdivide(5), 3), (complete_graph(4).subdivide(4), 2)):
        P = pure_braid_group(G, n)
        U = pure_braid_group(G, n, reduce_subdivision=False)
        assert P.graph is G and P.ordered and any(line.startswith(TRACE) for line in P.trace)
        assert P.abelian_invariants() == U.abelian_invariants()
        assert P.simplified().count_homomorphisms("Z3") == U.simplified().count_homomorphisms("Z3")
        assert verify(P).ok


def test_given_base_outside_the_image():
    G = theta(3).subdivide(8)
    S = SubdivisionMap(G, 2)
    far = [c.verts[c.L - 1] for c in S.chains[:2]]  # interior vertices dropped from G'
    assert not any(v in S.small.vertices for v in (G.name(x) for x in far))
    B = braid_group(G, 2, base=far)
    assert B.base == tuple(G.name(x) for x in sorted(far))
    assert verify(B).ok
    assert B.abelian_invariants() == braid_group(G, 2, reduce_subdivision=False).abelian_invariants()
    for g in B.generators:
        assert are_homotopic(_compose(B, B.rewrite(g.motion)), g.motion)
    P = pure_braid_group(G, 2, base=[G.name(far[1]), G.name(far[0])])
    assert P.base == (G.name(far[1]), G.name(far[0])) and verify(P).ok


def test_no_reduction_when_not_sufficient_or_switched_off():
    G = complete_graph(4).subdivide(2)  # chains of 2 < n - 1 = 3 for n = 4: not sufficient
    D = braid_group(G, 4, discrete=True)
    assert D.graph is G and not any(line.startswith(TRACE) for line in D.trace)
    T = braid_group(star(3), 3)  # smallest subdivision: nothing to shorten
    assert not any(line.startswith(TRACE) for line in T.trace)


def test_known_facts_on_long_subdivisions():
    # MATH.md 7: stars, 2-point tree groups, cycles, planar 3-connected K_4
    for k, n in ((3, 3), (4, 2), (4, 3)):
        B = braid_group(star(k).subdivide(7), n)
        rank = (k - 2) * comb(n + k - 2, n - 1) - comb(n + k - 2, n) + 1
        assert B.abelian_invariants() == [0] * rank
    T = random_tree(8, seed=4)
    r = sum((d - 1) * (d - 2) // 2 for d in T.degrees().values() if d >= 3)
    B = braid_group(T.subdivide(6), 2)
    assert B.simplified().num_relators == 0 and B.abelian_invariants() == [0] * r
    assert braid_group(cycle(30), 3).abelian_invariants() == [0]
    K = braid_group(complete_graph(4).subdivide(6), 3)
    assert K.abelian_invariants() == [0] * (3 + 1)


def test_topological_extension_reuses_memo():
    clear_cache()
    G = (Graph.segment("a", "v", "b").add_hanging_edge("v", "c").close_cycle("a", "c")
         .add_hanging_edge("a", "d").close_cycle("b", "d").add_hanging_edge("c", "x"))
    for G2 in (G.add_hanging_edge("v", "y"), G.add_edge("x", "x")):
        B1 = braid_group(G, 3)
        B2 = braid_group(G2, 3)
        assert B2.trace[0].startswith("topological B_3: computed on a sufficient subdivision that extends")
        assert B2.graph.vertices[:B1.graph.num_vertices] == B1.graph.vertices
        E1, E2 = B1.notes["engine"], B2.notes["engine"]
        assert E2 is not E1 and all(E2.subs.get(k) is v for k, v in E1.subs.items())
        assert verify(B2).ok
        clear_cache()
        fresh = braid_group(G2.smallest_subdivision(3), 3, discrete=True)
        assert B2.abelian_invariants() == fresh.abelian_invariants()
        assert B2.simplified().count_homomorphisms("S3") == fresh.simplified().count_homomorphisms("S3")


def test_reduced_extension_reuses_memo():
    # an over-subdivided graph plus an edge: the shortened copies extend each other
    clear_cache()
    G = complete_graph(4).subdivide(8)
    for G2, n in ((G.add_hanging_edge("1", "x"), 3), (G.add_edge("1", "2"), 3)):
        B1 = braid_group(G, n)
        B2 = braid_group(G2, n)
        S1, S2 = B1.notes["subdivision_map"], B2.notes["subdivision_map"]
        assert S2.small.vertices[:S1.small.num_vertices] == S1.small.vertices
        E1, E2 = B1.notes["engine"], B2.notes["engine"]
        assert E2 is not E1 and all(E2.subs.get(k) is v for k, v in E1.subs.items())
        assert verify(B2.notes["small"]).ok
        assert B2.abelian_invariants() == braid_group(G2, n, reduce_subdivision=False).abelian_invariants()


def test_order_one_robot_and_disconnected():
    G = theta(3).subdivide(6)
    order = list(range(G.num_edges))[::-1]
    B = braid_group(G, 3, order=order)
    assert any(line.startswith(TRACE) for line in B.trace) and verify(B).ok
    assert B.abelian_invariants() == braid_group(G, 3, order=order,
                                                 reduce_subdivision=False).abelian_invariants()
    # one robot: B_1 = pi_1 G is free of rank beta_1
    assert braid_group(G, 1).abelian_invariants() == [0, 0]
    # a disconnected graph: the default distribution and a given base stay in their components
    D = Graph.from_edges(list("vabcxyz"), [("v", "a"), ("v", "b"), ("v", "c"), ("x", "y"), ("y", "z"),
                                           ("z", "x")]).subdivide(6)
    for base in (None, ["e3.5", "e4.5", "e0.5"]):
        B = braid_group(D, 3, base=base)
        U = braid_group(D, 3, base=base, reduce_subdivision=False)
        assert B.abelian_invariants() == U.abelian_invariants() and verify(B).ok

"""QA walk 8, the mathematics: the engine against the reference on graphs the
other tests do not reach, and the defects found there.

* ``method="cube"`` on a disconnected graph used to compute the component of
  the first n vertices, another distribution of the robots than the engine's
  default, so the two methods returned different groups for the same call.
* ``count_homomorphisms(..., "S3")`` ran for more than ten minutes on a
  14-generator presentation of B_5 of a 9-vertex graph (backtracking after
  variable elimination gave up); S_3 is now counted by linear algebra.
"""
from __future__ import annotations

import itertools
import random
import time

import pytest

from braidlang.engine import inverse_word
from braidlang.graph import Graph
from braidlang.groups import braid_group, pure_braid_group
from braidlang.homomorphisms import TARGETS, count_homomorphisms
from braidlang.homotopy import Pile
from braidlang.motion import Motion
from braidlang.planning import plan_motion

# a triangle 0 - 4 - 0 - 2 with a double edge 0 = 1 and a loop at 2, and the isolated vertex 3
DISCONNECTED = Graph.from_edges(list("01234"), [("4", "0"), ("2", "0"), ("1", "0"), ("1", "0"), ("2", "2")])
# B_5 of this graph in this order: 14 generators, 27 relators after simplification
HARD = Graph.from_edges([str(i) for i in range(9)],
                        [("0", "1"), ("1", "2"), ("1", "3"), ("1", "4"), ("3", "5"), ("2", "6"), ("0", "7"),
                         ("6", "8"), ("5", "5"), ("5", "6"), ("6", "4"), ("1", "8"), ("4", "7")])
HARD_ORDER = [7, 4, 1, 8, 0, 2, 3, 11, 9, 12, 5, 6, 10]


def _expand(P, letters) -> list[int]:
    out: list[int] = []
    for x in letters:
        w = P.generators[abs(x) - 1].motion.word
        out.extend(w if x > 0 else inverse_word(w))
    return out


def _rewrites_right(P, loop) -> bool:
    w = P.rewrite(loop)
    return Pile(P.graph).extend(list(loop.word) + list(inverse_word(_expand(P, w.letters)))).is_empty()


# ------------------------------------------------- the cube method's default base
@pytest.mark.parametrize("n, want", [(2, [0, 0, 0, 0]), (3, [0, 0]), (4, [0])])
def test_cube_method_takes_the_engines_component_of_a_disconnected_graph(n, want):
    # n = 4: the engine puts all four robots on the 4-vertex component (B = Z,
    # the loop at 2); the cube method used one robot on the isolated vertex 3
    # and got Z^2 (three robots on the component)
    K = braid_group(DISCONNECTED, n, discrete=True)
    R = braid_group(DISCONNECTED, n, discrete=True, method="cube")
    assert R.base == K.base
    assert K.abelian_invariants() == want and R.abelian_invariants() == want
    assert K.simplified().count_homomorphisms("S3", onto=False) == \
        R.count_homomorphisms("S3", onto=False)


def test_cube_method_default_base_pure_and_topological():
    K = pure_braid_group(DISCONNECTED, 4, discrete=True)
    R = pure_braid_group(DISCONNECTED, 4, discrete=True, method="cube")
    assert R.base == K.base == ("0", "1", "2", "4")
    assert K.abelian_invariants() == R.abelian_invariants() == [0]
    # a loop at s0 and a double edge a = b: the topological space puts both
    # robots on the (subdivided) loop first, B = Z; the old cube default had one
    # robot on each component, Z x Z
    G = Graph.from_edges(["s0", "a", "b"], [("a", "b"), ("s0", "s0"), ("b", "a")])
    K = braid_group(G, 2)
    R = braid_group(G, 2, method="cube")
    assert R.base == K.base and R.abelian_invariants() == K.abelian_invariants() == [0]
    # a connected graph keeps its canonical cube base (the first n vertices)
    T = Graph.from_edges(["a", "v", "b", "c"], [("a", "v"), ("v", "b"), ("v", "c")])
    assert braid_group(T, 2, discrete=True, method="cube").base == ("a", "v")


# ------------------------------------------------- homomorphisms onto S_3
def _brute_into_s3(ng: int, rels) -> int:
    """Every assignment of the generators, tried (test_presentation's oracle)."""
    from test_presentation import _brute_homs
    return _brute_homs(ng, rels, TARGETS["S3"], onto=False)


@pytest.mark.parametrize("seed", range(40))
def test_s3_count_by_linear_algebra_equals_brute_force(seed):
    rng = random.Random(seed)
    ng = rng.randint(1, 5)
    rels = [[rng.choice([1, -1]) * rng.randint(1, ng) for _ in range(rng.randint(1, 12))]
            for _ in range(rng.randint(0, 5))]
    assert count_homomorphisms(ng, rels, "S3", onto=False) == _brute_into_s3(ng, rels)


def test_s3_count_of_a_long_relator_presentation_is_fast():
    P = braid_group(HARD, 5, discrete=True, order=HARD_ORDER).simplified()
    assert (P.num_generators, P.num_relators) == (14, 27)
    t = time.perf_counter()
    into, onto = P.count_homomorphisms("S3", onto=False), P.count_homomorphisms("S3")
    assert time.perf_counter() - t < 2.0  # was more than ten minutes
    # the reference presentation of the same group, and the default order's
    R = braid_group(HARD, 5, discrete=True, method="cube")
    assert (into, onto) == (R.count_homomorphisms("S3", onto=False), R.count_homomorphisms("S3"))
    assert (into, onto) == (560544, 498426)
    assert braid_group(HARD, 5, discrete=True).simplified().count_homomorphisms("S3") == onto


def test_s3_inside_a_bigger_target_and_known_groups():
    # S_4 has four subgroups S_3: the Moebius sum passes through them
    S4 = [tuple(p) for p in itertools.permutations(range(4))]
    assert count_homomorphisms(2, [[1, 1], [2, 2], [1, 2, 1, 2, 1, 2]], S4) == 0   # S_3 onto S_4
    assert count_homomorphisms(2, [[1, 1], [2, 2], [1, 2, 1, 2, 1, 2]], "S3") == 6
    assert count_homomorphisms(2, [[1, 2, -1, -2]], "S3", onto=False) == 18    # Z^2: commuting pairs
    assert count_homomorphisms(3, [], "S3", onto=False) == 216
    # B_3 = <a, b | aba = bab> onto S_3: the 3 transposition pairs ... 6 maps
    assert count_homomorphisms(2, [[1, 2, 1, -2, -1, -2]], "S3") == 6


# ------------------------------------------------- odd graphs, engine against reference
ODD_GRAPHS = [
    # two loops at a and one at b, both vertices occupied: F_2 x Z
    ("loops, full", Graph.from_edges(["a", "b"], [("a", "b"), ("a", "a"), ("a", "a"), ("b", "b")]), 2, True),
    # a loop at a leaf
    ("leaf loop", Graph.from_edges(["a", "v", "b", "c"], [("a", "v"), ("v", "b"), ("v", "c"), ("c", "c")]), 3, True),
    # four parallel edges, topological
    ("4 parallel", Graph.from_edges(["a", "b"], [("a", "b")] * 4), 2, False),
    # vertex names that look like numbers and configurations
    ("odd names", Graph.from_edges(["1,2", "0", "(a, b)", " "], [("1,2", "0"), ("0", "(a, b)"), ("(a, b)", "1,2"),
                                                               ("0", " "), (" ", " ")]), 3, True),
    # two theta graphs joined by a bridge
    ("bridge", Graph.from_edges(list("abcdef"), [("a", "b"), ("a", "b"), ("a", "b"), ("b", "c"), ("c", "d"),
                                                 ("d", "e"), ("d", "e"), ("e", "f"), ("f", "d")]), 3, True),
]


@pytest.mark.parametrize("name, G, n, discrete", ODD_GRAPHS, ids=[c[0] for c in ODD_GRAPHS])
def test_odd_graphs_engine_equals_reference_and_rewrites(name, G, n, discrete):
    rng = random.Random(name)
    for f in (braid_group, pure_braid_group):
        K = f(G, n, discrete=discrete)
        R = f(G, n, discrete=discrete, method="cube", base=K.base)
        S = K.simplified()
        assert K.abelian_invariants() == R.abelian_invariants()
        assert S.count_homomorphisms("S3", onto=False) == R.count_homomorphisms("S3", onto=False)
        assert K.verify().ok
        for g in R.generators[:8]:
            assert _rewrites_right(K, g.motion) and _rewrites_right(S, g.motion)
        H = K.graph
        for _ in range(3):  # random loops at the base: a walk closed up by the planner
            m = Motion.random_walk(H, K.base, rng.randint(1, 30), seed=rng.randrange(10 ** 6),
                                   ordered=K.ordered)
            loop = m * plan_motion(H, list(m.end), list(K.base), ordered=K.ordered)
            assert _rewrites_right(K, loop) and _rewrites_right(S, loop)


def test_all_vertices_occupied_with_loops_is_a_product_of_free_groups():
    G = ODD_GRAPHS[0][1]
    B = braid_group(G, 2, discrete=True)
    # F_2 x Z: H_1 = Z^3, |Hom(F_2 x Z, S_3)| = sum over pairs of |centralizer| = 66
    assert B.abelian_invariants() == [0, 0, 0]
    assert B.simplified().count_homomorphisms("S3", onto=False) == 66


# ------------------------------------------------- numpy's integers as the number of robots
def test_numpy_integers_count_robots():
    np = pytest.importorskip("numpy")
    from braidlang.families import star
    from braidlang.groups import BraidGroupError
    T = star(3)
    # was "the number of robots must be an integer >= 0, got np.int64(2)"
    assert braid_group(T, np.int64(2)).abelian_invariants() == [0]
    assert braid_group(T, np.int64(3), method="cube").abelian_invariants() == [0, 0, 0]
    P = pure_braid_group(T, np.int32(2), discrete=True)
    assert P.robots == 2 and type(P.robots) is int
    for bad in (True, 2.0, -1):
        with pytest.raises(BraidGroupError, match="must be an integer >= 0"):
            braid_group(T, bad)


def test_s3_count_takes_linear_algebra_where_elimination_was_slow(monkeypatch):
    # B_3(K_6) simplified (29 generators, 151 relators): variable elimination
    # took a minute, the GF(3) count under a second; elimination must not run
    from braidlang import homomorphisms as H
    from braidlang.families import complete_graph
    S = braid_group(complete_graph(6), 3).simplified()

    def refuse(*a, **k):
        raise AssertionError("elimination or backtracking ran")
    monkeypatch.setattr(H, "_eliminate", refuse)
    monkeypatch.setattr(H, "_count_component", refuse)
    assert S.count_homomorphisms("S3") == 37896  # the count the slow path gave too

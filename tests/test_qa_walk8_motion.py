"""QA walk 8: motions, planning and homotopy as a roboticist uses them.

Fixes (each test fails on the code before them):
- numpy integers in a configuration were read as vertex *names* (``str(np.int64(1))``
  is "1"), so ``plan_motion(path_graph(5), np.array([1, 2]), ...)`` planned for
  the robots at vertices "1", "2" (indices 0, 1) instead of indices 1, 2;
- a configuration given as a string was read letter by letter ("12" = the
  robots at "1" and "2");
- a letter that is no integer (1.7, "1", True) was silently made an int;
- ``Motion.embed`` with a short edge map raised IndexError, into a non-graph a
  misleading "no vertex" error, and refused numpy edge maps;
- ``extreme_positions(G, None)`` raised a bare TypeError;
- ordered "no motion exists" answers that are artefacts of the discrete model
  (an unsubdivided graph, loops and multiple edges that robots stepping from
  vertex to vertex never use) now say so and name the subdivision to plan on;
- ``Word.parse`` (so ``Presentation.from_gap``) refused GAP's ``a^(-1)``;
- messages: "1 steps", "the 1 robots", a Python list in a configuration.

Cross-checks (property tests): plans exist exactly when the configuration
space's components say so; homotopy agrees with word equality in free braid
groups; normal forms are motions homotopic to the original.
"""
from __future__ import annotations

import random

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from braidlang.configuration_space import ConfigurationSpace
from braidlang.english import listing
from braidlang.families import path_graph, random_multigraph, random_tree, star, theta
from braidlang.graph import Graph
from braidlang.groups import braid_group, pure_braid_group
from braidlang.homotopy import are_homotopic, is_null_homotopic, normal_form
from braidlang.motion import Motion, MotionError
from braidlang.planning import (PlanningError, extreme_positions, min_total_moves, plan_motion,
                                plan_ordered_motion)
from braidlang.presentation import Presentation
from braidlang.words import Word, free_reduce


# ------------------------------------------------------- numpy indices, strings

def test_numpy_integers_are_vertex_indices_like_ints():
    G = path_graph(5)  # vertices "1" .. "6": the name "1" is index 0
    want = plan_motion(G, [1, 2], [3, 4])
    assert want.start == ("2", "3") and want.end == ("4", "5")
    got = plan_motion(G, np.array([1, 2]), np.array([3, 4]))
    assert got.start == ("2", "3") and got.end == ("4", "5")
    ordered = plan_motion(G, np.array([1, 2]), np.array([3, 4]), ordered=True)
    assert ordered.start == ("2", "3") and ordered.end == ("4", "5")
    assert min_total_moves(G, np.array([0]), np.array([5])) == 5
    assert Motion(G, np.array([1, 2]), []).start == ("2", "3")
    assert Motion.constant(G, [np.int64(5)]).start == ("6",)
    assert extreme_positions(G, list(np.array([0, 2, 5])))[0] == 0
    assert ConfigurationSpace(G, 2).normalize(np.array([4, 1])) == (1, 4)


def test_a_string_is_not_a_configuration():
    G = path_graph(12)  # vertex "12" exists, so do "1" and "2"
    with pytest.raises(PlanningError, match=r"not the string '12' \(one robot there: \['12'\]\)"):
        plan_motion(G, "12", "13")
    with pytest.raises(PlanningError, match="not the string"):
        min_total_moves(G, "12", ["13"])
    with pytest.raises(PlanningError, match="not the string"):
        extreme_positions(G, "12")
    with pytest.raises(MotionError, match="not the string '12'"):
        Motion(G, "12", [])
    assert plan_motion(G, ["12"], ["13"]).end == ("13",)


def test_extreme_positions_of_no_list():
    with pytest.raises(PlanningError, match="must be a list of vertices, not None"):
        extreme_positions(star(3), None)
    assert extreme_positions(star(3), ()) == []


def test_a_configuration_that_is_no_list():
    with pytest.raises(MotionError, match="a configuration is a list of vertices, not None"):
        Motion(star(3), None, [])


# ----------------------------------------------------------------- letters

@pytest.mark.parametrize("bad", [1.7, 1.0, "1", True])
def test_letters_must_be_integers(bad):
    T = star(3)
    with pytest.raises(MotionError, match=r"step 2: .* is not a letter"):
        Motion(T, ["1"], [1, bad])


def test_numpy_letters_are_fine():
    T = star(3)
    m = Motion(T, ["1"], np.array([1, 3]))
    assert m.word == (1, 3) and all(type(x) is int for x in m.word) and m.end == ("3",)


# ------------------------------------------------------------------- embed

def test_embed_errors_and_numpy_maps():
    G = theta(3)
    H = G.minus_edge(0)  # edges 1, 2 of G
    m = Motion(H, ["a"], [1, -2])
    assert m.embed(G, np.array([1, 2])).word == (2, -3)
    with pytest.raises(MotionError, match="the edge map gives 1 edge, but the motion's graph has 2"):
        m.embed(G, [1])
    with pytest.raises(TypeError, match="embeds into a Graph, not str"):
        m.embed("G", [1, 2])


# ---------------------------------------------------------------- messages

def test_messages_read_well():
    T = star(3)
    G = Graph.from_edges(["1,1", "1,2", "2,2"], [("1,1", "1,2"), ("1,2", "2,2")])
    with pytest.raises(MotionError, match=r'first motion ends at \["1,2"\] but the second starts at \["1,1"\]'):
        Motion(G, ["1,1"], [1]) * Motion(G, ["1,1"], [1])
    with pytest.raises(MotionError, match="a motion of 2 configurations has 1 step, but 2 edges were given"):
        Motion.from_configs(T, [["1"], ["v"]], [0, 1])
    with pytest.raises(MotionError, match="has 2 steps, but 1 edge was given"):
        Motion.from_configs(T, [["1"], ["v"], ["2"]], [0])
    with pytest.raises(MotionError, match=r"its place among the 1 robot\)"):
        Motion(T, ["1"], [1], ordered=True).park("2", robot=5)
    assert listing([]) == "" and listing(["a"]) == "a" and listing(["a", "b", "c"]) == "a, b and c"


# ------------------------------------------------- discrete-model artefacts

def test_crowded_no_names_the_subdivision_that_lets_robots_pass():
    T = star(3)
    with pytest.raises(PlanningError, match=r"too crowded.*G\.smallest_subdivision\(3\), "
                                            r"SmallestSubdivision\(G, 3\) in the language\)$"):
        plan_motion(T, ["1", "2", "3"], ["2", "1", "3"], ordered=True)
    m = plan_motion(T.smallest_subdivision(3), ["1", "2", "3"], ["2", "1", "3"], ordered=True)
    assert m.end == ("2", "1", "3")
    # the constructive decision (no exhaustive search) gives the hint too
    with pytest.raises(PlanningError, match=r"no motion exists.*smallest_subdivision\(3\)"):
        plan_ordered_motion(T, ["1", "2", "3"], ["2", "1", "3"], exhaustive_limit=0, search_limit=0)


def test_path_with_loops_and_multiple_edges_says_what_it_is():
    G = Graph.from_edges(["a", "b", "c"], [("a", "b"), ("b", "a"), ("b", "c"), ("c", "c")])
    with pytest.raises(PlanningError, match=r"on a path: .* is a path once its loops and multiple "
                                            r"edges are dropped.*smallest_subdivision\(2\)"):
        plan_motion(G, ["a", "b"], ["b", "a"], ordered=True)
    m = plan_motion(G.smallest_subdivision(2), ["a", "b"], ["b", "a"], ordered=True)
    assert m.end == ("b", "a") and len(m) == 3
    # a cycle with a loop at a vertex: robots on it keep their cyclic order, but
    # continuously the loop is a siding
    C = Graph.from_edges(list("abcd"), [("a", "b"), ("b", "c"), ("c", "d"), ("d", "a"), ("a", "a")])
    with pytest.raises(PlanningError, match="on a cycle.*is a cycle once its loops"):
        plan_motion(C, ["a", "b", "c"], ["b", "a", "c"], ordered=True)
    assert plan_motion(C.smallest_subdivision(3), ["a", "b", "c"], ["b", "a", "c"],
                       ordered=True).end == ("b", "a", "c")


def test_plain_paths_and_cycles_give_no_hint():
    # continuous robots cannot pass on a path either: no subdivision is suggested
    with pytest.raises(PlanningError) as err:
        plan_motion(path_graph(2), ["1", "2", "3"], ["3", "2", "1"], ordered=True)
    assert "subdivision" not in str(err.value)
    with pytest.raises(PlanningError) as err:
        plan_motion(Graph.from_edges(list("abcd"), [("a", "b"), ("b", "c"), ("c", "d"), ("d", "a")]),
                    ["a", "b", "c"], ["b", "a", "c"], ordered=True)
    assert "subdivision" not in str(err.value)


# ------------------------------------------------------------------ words

def test_gap_bracketed_negative_exponents():
    assert Word.parse("g1^(-1)").letters == (-1,)
    assert Word.parse("(g1*g2)^(-2)").letters == (-2, -1, -2, -1)
    assert Word.parse("g1^( - 3 )").letters == (-1, -1, -1)
    assert Word.parse("g1^(2)").letters == (1, 1)
    assert Word.parse("g1^(g2)").letters == (-2, 1, 2)  # still a conjugate
    P = Presentation.from_gap('F := FreeGroup("a", "b");; G := F / [ a^(-1)*b^2, Comm(a, b^(-1)) ];;')
    assert [str(r) for r in P.relators] == ["a^-1*b^2", "a^-1*b*a*b^-1"]


# --------------------------------------------------- cross-checks (properties)

@st.composite
def small_problems(draw):
    """A random multigraph on at most 6 vertices (loops, multiple edges, maybe
    disconnected), a number of robots and two configurations."""
    nv = draw(st.integers(1, 6))
    vs = [f"v{i}" for i in range(nv)]
    edges = draw(st.lists(st.tuples(st.sampled_from(vs), st.sampled_from(vs)), max_size=9))
    G = Graph.from_edges(vs, edges)
    n = draw(st.integers(0, nv))
    return G, draw(st.permutations(vs))[:n], draw(st.permutations(vs))[:n]


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_problems(), st.booleans(), st.sampled_from(["optimal", "kurlin"]), st.booleans())
def test_a_plan_exists_exactly_when_the_configuration_space_is_connected_there(
        prob, ordered, method, constructive):
    G, start, goal = prob
    X = ConfigurationSpace(G, len(start), ordered=ordered)
    reach = X.component_of(start) == X.component_of(goal)
    kw = {"exhaustive_limit": 0, "search_limit": 0} if ordered and constructive else {}
    if not reach:
        with pytest.raises(PlanningError):
            if ordered:
                plan_ordered_motion(G, start, goal, method=method, **kw)
            else:
                plan_motion(G, start, goal, method=method)
        return
    m = (plan_ordered_motion(G, start, goal, method=method, **kw) if ordered
         else plan_motion(G, start, goal, method=method))
    checked = Motion(G, start, m.word, ordered=ordered)  # replays every step
    assert checked.end_idx == X.normalize(goal)


def _free_cases():
    return [(random_tree(k, seed=s), 2) for k, s in ((5, 1), (7, 2), (8, 3))] + [(star(3), 3)]


@pytest.mark.parametrize("ordered", [False, True])
def test_homotopy_is_word_equality_in_free_braid_groups(ordered):
    """Trees with n = 2 (and the triod with 3): B and P are free, so two loops are
    homotopic iff their rewritten words are freely equal."""
    rng = random.Random(8)
    for G, n in _free_cases():
        B = (pure_braid_group if ordered else braid_group)(G, n, discrete=True)
        assert B.num_relators == 0
        H, base = B.graph, list(B.base)
        loops = [g.motion for g in B.generators]
        for _ in range(12):
            w = Motion.random_walk(H, base, rng.randint(0, 30), seed=rng.randrange(10 ** 6),
                                   ordered=ordered)
            loops.append(w * plan_motion(H, list(w.end), base, ordered=ordered))
        loops += [loops[i] * loops[j].inverse() for i, j in ((0, 0), (1, 2), (3, 3))]
        words = [tuple(free_reduce(B.rewrite(m).letters)) for m in loops]
        for m, w in zip(loops, words):
            assert is_null_homotopic(m) == (w == ())
        for i in range(len(loops)):
            for j in range(len(loops)):
                assert are_homotopic(loops[i], loops[j]) == (words[i] == words[j])


@settings(max_examples=80, deadline=None)
@given(st.integers(2, 7), st.integers(0, 5), st.integers(1, 4), st.integers(0, 40),
       st.integers(0, 10 ** 6), st.booleans())
def test_normal_forms_are_homotopic_motions_and_paths_compare_by_their_quotient(
        nv, extra, n, steps, seed, ordered):
    G = random_multigraph(nv, nv - 1 + extra, seed=seed)
    m = Motion.random_walk(G, list(G.vertices[:min(n, nv)]), steps, seed=seed, ordered=ordered)
    nf = Motion(G, m.start, normal_form(G, m.word), ordered=ordered)  # a valid motion
    assert nf.end_idx == m.end_idx and are_homotopic(m, nf) and len(nf) <= len(m)
    p = plan_motion(G, list(m.start), list(m.end), ordered=ordered)
    assert are_homotopic(m, p) == is_null_homotopic(m * p.inverse())


@pytest.mark.parametrize("module", ["motion", "planning", "homotopy", "words", "narration", "english"])
def test_the_examples_in_the_docstrings_hold(module):
    import doctest
    import importlib
    result = doctest.testmod(importlib.import_module(f"braidlang.{module}"))
    assert result.attempted > 0 and result.failed == 0

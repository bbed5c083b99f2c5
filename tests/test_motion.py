"""Motions: validation naming the wrong step, algebra, parking, descriptions, JSON."""
import pytest
from hypothesis import given, settings, strategies as st

from braidlang.families import cycle, random_multigraph, star, theta
from braidlang.graph import Graph
from braidlang.motion import Motion, MotionError

T = star(3)  # edges 0: 1-v, 1: v-2, 2: v-3


def swap():
    return Motion.from_configs(T, [["1", "2"], ["v", "2"], ["3", "2"], ["3", "v"], ["3", "1"],
                                   ["v", "1"], ["2", "1"]])


def test_configs_edges_and_ends():
    m = swap()
    assert m.is_loop and len(m) == 6 and m.robots == 2
    assert m.edges == [0, 2, 1, 0, 2, 1]
    assert m.configs[0] == ("1", "2") and m.configs[3] == ("v", "3")
    assert m.word == (1, 3, -2, -1, -3, 2)


@pytest.mark.parametrize("configs, words", [
    ([["1", "2"], ["v", "3"]], "more than one robot moves"),
    ([["1", "2"], ["3", "2"]], "no edge joins"),
    ([["1", "v"], ["1", "v"]], "no robot moves"),
    ([["1", "1"]], "two robots at one vertex"),
])
def test_validation_names_the_step(configs, words):
    with pytest.raises(MotionError, match=words):
        Motion.from_configs(T, configs)


def test_occupied_target_is_reported_with_its_step():
    with pytest.raises(MotionError, match=r"step 2: .*occupied"):
        Motion(T, ["1", "2"], [1, 2])  # 1 -> v, then v -> 2 where a robot stands
    with pytest.raises(MotionError, match=r"step 1: no robot at '3'"):
        Motion(T, ["1", "2"], [-3])


def test_multiple_edges_and_loops_need_the_edge():
    G = Graph.from_edges(["a", "b"], [("a", "b"), ("a", "b"), ("b", "b")])
    with pytest.raises(MotionError, match="give the edge"):
        Motion.from_configs(G, [["a"], ["b"]])
    m = Motion.from_configs(G, [["a"], ["b"], ["b"], ["a"]], edges=[1, [2, -1], 0])
    assert m.word == (2, -3, -1) and m.edges == [1, (2, -1), 0] and m.is_loop
    assert Motion.from_json(G, m.to_json()) == m


def test_algebra():
    m = swap()
    assert (m * m.inverse()).word == m.word + tuple(-x for x in reversed(m.word))
    assert len(m ** 3) == 18 and (m ** -1) == m.inverse() and len(m ** 0) == 0
    with pytest.raises(MotionError, match="cannot compose"):
        Motion(T, ["1", "2"], [1]) * Motion(T, ["1", "2"], [1])
    path = Motion(T, ["v", "2"], [-1])  # v -> 1
    c = m.conjugate(path)
    assert c.start == ("v", "2") and c.is_loop


def test_park_adds_a_waiting_robot():
    C = cycle(6)
    m = Motion(C, ["1"], [1, 2])  # 1 -> 2 -> 3
    p = m.park("5")
    assert p.start == ("1", "5") and p.end == ("3", "5")
    with pytest.raises(MotionError, match="step 2 uses edge 1"):
        m.park("3")


def test_describe_in_words():
    m = Motion(T, ["1", "2"], [1, 3])
    assert m.describe() == "robot at 1 moves along edge 0 to v\nrobot at v moves along edge 2 to 3"
    o = Motion(T, ["1", "2"], [1, 3], ordered=True)
    assert o.describe().startswith("robot 1 at 1 moves")


def test_ordered_configurations_follow_robots():
    o = Motion(T, ["2", "1"], [-2, 3, 1, 2], ordered=True)  # robot 1 from 2 to 3 via v; robot 2 from 1 to 2
    assert o.end == ("3", "2") and not o.is_loop
    assert Motion(T, ["1", "2"], [1, 3], ordered=True).configs[-1] == ("3", "2")


def test_embed_into_parent():
    G = theta(3)
    H = G.minus_edge(0)  # edges 1, 2 of G
    m = Motion(H, ["a"], [1, -2])  # a -> b along H-edge 0 (= G-edge 1), back along H-edge 1 (= G-edge 2)
    M = m.embed(G)
    assert M.word == (2, -3) and M.graph is G and M.is_loop


@settings(max_examples=60, deadline=None)
@given(st.integers(2, 8), st.integers(0, 6), st.integers(1, 3), st.integers(0, 40), st.integers(0, 10**6))
def test_random_walks_are_valid_and_invert(nv, extra, n, steps, seed):
    G = random_multigraph(nv, nv - 1 + extra, seed=seed)
    n = min(n, nv)
    start = list(G.vertices[:n])
    m = Motion.random_walk(G, start, steps, seed=seed)
    m.validate()
    back = m.inverse()
    back.validate()
    assert back.end == m.start and (m * back).is_loop
    assert Motion.from_json(G, m.to_json()) == m


def test_repr_quotes_names_that_would_make_the_configuration_ambiguous():
    from braidlang.families import grid
    G = grid(2, 2)
    m = Motion(G, ["1,1", "2,2"], [])
    assert repr(m) == '<motion of 2 robots in 0 steps from ["1,1", "2,2"] to ["1,1", "2,2"] (a loop)>'
    T = Graph.from_edges(["a", "v"], [("a", "v")])
    assert repr(Motion(T, ["a"], [1])) == "<motion of 1 robot in 1 step from [a] to [v]>"

"""The RAAG decision procedure for homotopy of motions (MATH.md section 6)."""
import random

import pytest
from hypothesis import given, settings, strategies as st

from braidlang.families import complete_graph, cycle, random_multigraph, star
from braidlang.homotopy import Pile, are_homotopic, is_null_homotopic, normal_form
from braidlang.motion import Motion, MotionError

T = star(3)


def swap():
    return Motion.from_configs(T, [["1", "2"], ["v", "2"], ["3", "2"], ["3", "v"], ["3", "1"],
                                   ["v", "1"], ["2", "1"]])


def commute(G, a, b):
    """Independent definition: letters commute iff the closures of their edges are disjoint."""
    return not (set(G.ends[abs(a) - 1]) & set(G.ends[abs(b) - 1]))


def naive_reduce(G, word):
    """Reduce by cancelling x ... x^-1 whenever every letter between commutes with x.
    In a RAAG a word is geodesic iff no such cancellation applies, so the identity
    reduces to the empty word."""
    w = list(word)
    changed = True
    while changed:
        changed = False
        for i in range(len(w)):
            for j in range(i + 1, len(w)):
                if w[j] == -w[i]:
                    del w[j], w[i]
                    changed = True
                    break
                if abs(w[j]) == abs(w[i]) or not commute(G, w[i], w[j]):
                    break
            if changed:
                break
    return w


def test_free_generator_is_not_null_homotopic():
    s = swap()
    assert is_null_homotopic(s * s.inverse())
    for k in (1, 2, 3, -2):
        assert not is_null_homotopic(s ** k)


def test_disjoint_cycles_commute():
    # two robots on two triangles joined by a long path: running each triangle commutes
    from braidlang.graph import Graph
    G = Graph.from_edges(list("abcdef"), [("a", "b"), ("b", "c"), ("c", "a"), ("c", "d"),
                                          ("d", "e"), ("e", "f"), ("f", "d")])
    x = Motion(G, ["a", "e"], [1, 2, 3])          # robot at a runs around abc
    y = Motion(G, ["a", "e"], [6, 7, 5])          # robot at e runs around def
    assert x.is_loop and y.is_loop
    assert is_null_homotopic(x * y * x.inverse() * y.inverse())
    assert not is_null_homotopic(x * y)
    assert are_homotopic(x * y, y * x)


def test_not_a_loop_is_an_error():
    with pytest.raises(MotionError, match="not a loop"):
        is_null_homotopic(Motion(T, ["1", "2"], [1]))
    with pytest.raises(MotionError, match="same ends"):
        are_homotopic(Motion(T, ["1", "2"], [1]), Motion(T, ["1", "2"], []))


def graph_and_word(nv: int, extra: int, raw: list[int], seed: int):
    """A random multigraph and the letters ``raw`` folded onto its edges."""
    G = random_multigraph(nv, nv - 1 + extra, seed=seed)
    m = G.num_edges
    return G, [(abs(x) - 1) % m + 1 if x > 0 else -((abs(x) - 1) % m + 1) for x in raw]


@settings(max_examples=200, deadline=None)
@given(st.integers(2, 7), st.integers(0, 5), st.lists(st.integers(-12, 12).filter(bool), max_size=14),
       st.integers(0, 10**6))
def test_pile_agrees_with_naive_reduction(nv, extra, raw, seed):
    G, word = graph_and_word(nv, extra, raw, seed)
    pile = Pile(G).extend(word)
    assert pile.is_empty() == (naive_reduce(G, word) == [])
    assert pile.size == len(naive_reduce(G, word))
    # the normal form represents the same element and is a fixed point
    nf = normal_form(G, word)
    assert Pile(G).extend(list(word) + [-x for x in reversed(nf)]).is_empty()
    assert normal_form(G, nf) == nf


@settings(max_examples=150, deadline=None)
@given(st.integers(2, 9), st.integers(0, 8), st.lists(st.integers(-20, 20).filter(bool), max_size=60),
       st.integers(0, 10**6))
def test_normal_form_is_the_cartier_foata_form(nv, extra, raw, seed):
    # characterised without the pile: the same element, of geodesic length, cut
    # into layers of pairwise commuting letters sorted by edge, each letter after
    # the first layer failing to commute with some letter of the layer before
    G, word = graph_and_word(nv, extra, raw, seed)
    nf = normal_form(G, word)
    assert len(nf) == len(naive_reduce(G, word))
    assert Pile(G).extend(list(word) + [-x for x in reversed(nf)]).is_empty()
    layers: list[list[int]] = []
    for x in nf:
        cur = layers[-1] if layers else None
        if cur and abs(x) > abs(cur[-1]) and all(commute(G, x, y) for y in cur):
            cur.append(x)
        else:
            layers.append([x])
    for before, layer in zip(layers, layers[1:]):
        assert all(any(not commute(G, x, y) for y in before) for x in layer)


@settings(max_examples=100, deadline=None)
@given(st.integers(3, 8), st.integers(0, 6), st.integers(1, 3), st.integers(0, 30), st.integers(0, 10**6))
def test_motion_times_inverse_is_null_homotopic(nv, extra, n, steps, seed):
    G = random_multigraph(nv, nv - 1 + extra, seed=seed)
    m = Motion.random_walk(G, list(G.vertices[:min(n, nv)]), steps, seed=seed)
    assert is_null_homotopic(m * m.inverse())
    assert are_homotopic(m, m * m.inverse() * m)


def test_shuffling_commuting_steps_gives_homotopic_motions():
    rng = random.Random(3)
    G = complete_graph(6)
    for trial in range(30):
        m = Motion.random_walk(G, ["1", "2", "3"], 30, seed=trial)
        w = list(m.word)
        # swap adjacent commuting letters at random: the motion stays valid and homotopic
        for _ in range(50):
            i = rng.randrange(len(w) - 1) if len(w) > 1 else 0
            if len(w) > 1 and commute(G, w[i], w[i + 1]):
                w[i], w[i + 1] = w[i + 1], w[i]
        m2 = Motion(G, m.start, w)
        assert are_homotopic(m, m2)
        assert normal_form(G, m.word) == normal_form(G, w)


def test_cycle_generator_has_infinite_order():
    C = cycle(5)  # edges 0: 1-2, 1: 2-3, 2: 3-4, 3: 4-5, 4: 5-1
    loop = Motion(C, ["1", "3"], [3, 4, 1, 5, 2])  # 3 -> 4 -> 5, 1 -> 2, 5 -> 1, 2 -> 3
    assert loop.is_loop
    for k in (1, 2, 5, -1):
        assert not is_null_homotopic(loop ** k)
    assert is_null_homotopic(loop ** 2 * (loop ** -2))

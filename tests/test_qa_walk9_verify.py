"""Mutation tests of ``verify``: wrong presentations must fail, naming the check.

Each correct presentation (engine and simplified, discrete and topological,
unordered and pure, trees, cycles, theta, K_4, K_5, K_{3,3}, loops and
multiple edges, a disconnected graph with a base) is mutated: relators
dropped or added, motions replaced (constant, squared, inverted, a product, a
conjugate, another generator's), two motions swapped, a generator deleted,
the base changed, invalid motions, JSON documents tampered with.  verify's
verdict on every check is compared with an oracle computed independently:
motions composed as Motions and tested by ``is_null_homotopic``, H_1 and the
classes from :class:`braidlang.homology.FirstHomology` (the plain chain
complex, not the Morse complex verify uses).
"""
from __future__ import annotations

import copy
import itertools
import json
import random

import pytest

from braidlang import Graph, braid_group, is_null_homotopic, pure_braid_group
from braidlang.families import (complete_bipartite_graph, complete_graph, cycle, random_tree, star,
                                theta)
from braidlang.homology import FirstHomology
from braidlang.motion import Motion
from braidlang.presentation import Generator, Presentation
from braidlang.verify import verify

LOOPY = Graph(["a", "b", "c", "d"], [("a", "b"), ("b", "c"), ("c", "a"), ("a", "a"), ("b", "c"),
                                     ("c", "d")])
# a triangle with a tail, and a triod: UD(DISC, 3) has many components
DISC = Graph(["a", "b", "c", "d", "x", "y", "z", "w"],
             [("a", "b"), ("b", "c"), ("c", "a"), ("c", "d"), ("x", "y"), ("y", "z"), ("y", "w")])
TWO_TRIANGLES = Graph.from_edges(list("abcxyz"), [("a", "b"), ("b", "c"), ("c", "a"),
                                                  ("x", "y"), ("y", "z"), ("z", "x")])


def _checks(P, **kw) -> list[bool]:
    return [passed for _, passed, _ in verify(P, **kw).checks]


def _like(P, gens=None, rels=None, base=None) -> Presentation:
    return Presentation(P.generators if gens is None else gens,
                        P.relators if rels is None else rels, graph=P.graph, robots=P.robots,
                        ordered=P.ordered, base=P.base if base is None else base)


def _base_motion(P) -> Motion:
    return Motion(P.graph, P.base, (), P.ordered)


def _oracle(P) -> list[bool]:
    """verify's three verdicts, computed another way (a check after a failed
    first one counts as failed, as verify reports it)."""
    G, b = P.graph, _base_motion(P)
    ms = [g.motion for g in P.generators]
    for m in ms:
        if m is None or m.graph != G or m.ordered != P.ordered or not m.is_valid():
            return [False] * 3
        if m.start_idx != b.start_idx or m.end_idx != b.start_idx:
            return [False] * 3
    rels_ok = True
    for r in P.relators:
        acc = b
        for x in r.letters:
            acc = acc * (ms[x - 1] if x > 0 else ms[-x - 1].inverse())
        rels_ok = rels_ok and is_null_homotopic(acc)
    H = FirstHomology(G, len(b.start_idx), P.ordered, base=P.base)
    h1_ok = (H.invariants() == P.abelian_invariants()
             and H.generated_by([H.class_of(m) for m in ms]))
    return [True, rels_ok, h1_ok]


def _mutants(P, rng):
    """(label, mutant) pairs; every kind of mutation of the brief."""
    gens, k = P.generators, P.num_generators
    rels = [list(r.letters) for r in P.relators]
    for i in range(len(rels)):
        yield f"drop relator {i}", _like(P, rels=rels[:i] + rels[i + 1:])
    for i in range(k):
        yield f"add relator g{i}", _like(P, rels=rels + [[i + 1]])
    for i, j in itertools.combinations(range(k), 2):
        yield f"add [g{i}, g{j}]", _like(P, rels=rels + [[i + 1, j + 1, -i - 1, -j - 1]])
    const = _base_motion(P)
    for i, g in enumerate(gens):
        others = [x for x in range(k) if x != i]
        j = rng.choice(others) if others else i
        h = gens[j].motion
        for label, m in [("constant", const), ("squared", g.motion * g.motion),
                         ("inverted", g.motion.inverse()), (f"times g{j}", g.motion * h),
                         (f"conjugated by g{j}", h * g.motion * h.inverse()), (f"g{j}'s", h)]:
            G2 = list(gens)
            G2[i] = Generator(g.name, m)
            yield f"g{i} {label}", _like(P, gens=G2)
        if others:
            G2 = list(gens)
            G2[i], G2[j] = Generator(g.name, h), Generator(gens[j].name, g.motion)
            yield f"swap g{i}, g{j}", _like(P, gens=G2)
        # delete generator i: drop the relators using it, or read it as 1 in them
        new = {x + 1: t + 1 for t, x in enumerate(others)}
        kept = [gens[x] for x in others]
        dropped = [[new[abs(x)] * (1 if x > 0 else -1) for x in r] for r in rels
                   if all(abs(x) != i + 1 for x in r)]
        killed = [[new[abs(x)] * (1 if x > 0 else -1) for x in r if abs(x) != i + 1] for r in rels]
        yield f"delete g{i}, drop its relators", _like(P, gens=kept, rels=dropped)
        yield f"delete g{i}, kill it", _like(P, gens=kept, rels=killed)


CASES = [
    ("B_2(triod)", lambda: braid_group(star(3), 2, discrete=True)),
    ("B_3(tree)", lambda: braid_group(random_tree(7, seed=2), 3, discrete=True)),
    ("B_2(C_4)", lambda: braid_group(cycle(4), 2, discrete=True)),
    ("B_2(theta_3) top", lambda: braid_group(theta(3), 2)),
    ("B_2(K_4)", lambda: braid_group(complete_graph(4), 2, discrete=True)),
    ("B_2(K_5)", lambda: braid_group(complete_graph(5), 2, discrete=True)),
    ("B_2(K_3,3)", lambda: braid_group(complete_bipartite_graph(3, 3), 2, discrete=True)),
    ("B_2(loops, multiple edges)", lambda: braid_group(LOOPY, 2, discrete=True)),
    ("B_3(loops, multiple edges)", lambda: braid_group(LOOPY, 3, discrete=True)),
    ("B_3(disconnected) at a base", lambda: braid_group(DISC, 3, discrete=True,
                                                        base=["a", "x", "y"])),
    ("P_2(K_4)", lambda: pure_braid_group(complete_graph(4), 2, discrete=True)),
    ("P_2(triod) top", lambda: pure_braid_group(star(3), 2)),
    ("P_2(loops, multiple edges)", lambda: pure_braid_group(LOOPY, 2, discrete=True)),
]


@pytest.mark.parametrize("simplify", [False, True], ids=["engine", "simplified"])
@pytest.mark.parametrize("name, build", CASES, ids=[c[0] for c in CASES])
def test_every_mutant_gets_the_oracles_verdict(name, build, simplify):
    P = build()
    if simplify:
        P = P.simplified()
    assert _checks(P) == [True, True, True]
    rng = random.Random(name)
    caught = 0
    for label, Q in _mutants(P, rng):
        want = _oracle(Q)
        assert _checks(Q) == want, (name, label)
        caught += not all(want)
    # the mutations are not all harmless: most of them must be caught
    assert caught > 0 or P.num_generators == 0


def test_the_named_check_fails():
    B = braid_group(complete_graph(5), 2, discrete=True)   # 9 generators, 3 relators
    g, rels = B.generators, [list(r.letters) for r in B.relators]
    assert B.abelian_invariants() == [0] * 6 + [2]
    # a dropped relator: Z^7, not Z^6 + Z/2
    assert _checks(_like(B, rels=rels[1:])) == [True, True, False]
    # a relator that is not null-homotopic (and kills a class)
    assert _checks(_like(B, rels=rels + [[1]])) == [True, False, False]
    # two motions swapped: the relators no longer hold
    G2 = list(g)
    G2[0], G2[1] = Generator("g1", g[1].motion), Generator("g2", g[0].motion)
    assert _checks(_like(B, gens=G2))[:2] == [True, False]
    # the constant loop for a generator: here the relators fail (g1's class
    # is still reached from the others'); in a free group H_1 is not reached
    G2 = list(g)
    G2[0] = Generator("g1", _base_motion(B))
    assert _checks(_like(B, gens=G2))[:2] == [True, False]
    F = braid_group(complete_graph(4), 2, discrete=True)
    assert F.num_relators == 0
    G2 = list(F.generators)
    G2[0] = Generator("g1", _base_motion(F))
    r = verify(_like(F, gens=G2))
    assert [p for _, p, _ in r.checks] == [True, True, False] and "do NOT generate" in r.checks[2][2]
    # another base: no generator is a loop there
    other = tuple(v for v in B.graph.vertices if v not in B.base)[:2]
    r = verify(_like(B, base=other))
    assert not r.checks[0][1] and "not a loop at" in r.checks[0][2]
    assert r.skipped == ["relators are null-homotopic", "abelianization is H_1"]
    # a motion that is not a loop, one that leaves the graph, one through a robot
    m = g[0].motion
    G, (a, b) = B.graph, m.start_idx
    k = next(k for k, e in enumerate(G.ends) if set(e) == {a, b})
    into_b = k + 1 if G.ends[k] == (a, b) else -(k + 1)
    for word, said in [(m.word[:-1], "not a loop at"), (m.word + (G.num_edges + 1,), "no edge"),
                       ((into_b, -into_b), "occupied")]:
        G2 = list(g)
        G2[0] = Generator("g1", Motion.trusted(G, m.start_idx, tuple(word)))
        r = verify(_like(B, gens=G2))
        assert [p for _, p, _ in r.checks] == [False] * 3 and said in r.checks[0][2], said
    # a motion on another graph, an ordered motion in an unordered group
    bigger = Graph(list(G.vertices), list(G.edges) + [G.edges[0]])
    for other_motion, said in [(Motion(bigger, m.start, m.word), "another graph"),
                               (Motion(G, m.start, m.word, True), "is ordered")]:
        G2 = list(g)
        G2[0] = Generator("g1", other_motion)
        r = verify(_like(B, gens=G2))
        assert not r.ok and said in r.checks[0][2]


def test_a_deleted_generator_whose_invariants_survive_must_still_fail():
    # <a, b, c | c = a^2> on a tree (B_2 free of rank 2): deleting a leaves
    # <b, c>, free of rank 2 like H_1, but the classes b and 2a do not generate
    T = star(4)
    B = braid_group(T, 2, discrete=True)
    a, b = B.generators[0], B.generators[1]
    assert B.num_relators == 0
    P = Presentation([a, b, Generator("c", a.motion * a.motion)] + B.generators[2:],
                     [[3, -1, -1]], graph=B.graph, robots=2, base=B.base)
    assert _checks(P) == [True, True, True]
    Q = Presentation([b, Generator("c", a.motion * a.motion)] + B.generators[2:], [],
                     graph=B.graph, robots=2, base=B.base)
    assert Q.abelian_invariants() == B.abelian_invariants()
    for method in ("morse", "squares"):
        r = verify(Q, method=method)
        assert [p for _, p, _ in r.checks] == [True, True, False]
        assert "do NOT generate" in r.checks[2][2]
    # deleting c instead leaves the right presentation
    assert _checks(Presentation([a, b] + B.generators[2:], [], graph=B.graph, robots=2,
                                base=B.base)) == [True, True, True]


def test_pure_group_with_the_robots_swapped_at_the_base_fails():
    P = pure_braid_group(complete_graph(4), 2, discrete=True)
    r = verify(_like(P, base=tuple(reversed(P.base))))
    assert not r.checks[0][1] and "not a loop at" in r.checks[0][2]


def test_robots_disagreeing_with_the_base_fail_check_one():
    # this raised "a configuration of 3 robots is needed, got 2" from check 3
    B = braid_group(complete_graph(4), 2, discrete=True)
    for robots in (1, 3):
        P = Presentation(B.generators, B.relators, graph=B.graph, robots=robots, base=B.base)
        r = verify(P)
        assert [p for _, p, _ in r.checks] == [False] * 3
        assert "has 2 robots, but the presentation is of" in r.checks[0][2]
    # robots = 0 means "not said": the base decides
    P = Presentation(B.generators, B.relators, graph=B.graph, robots=0, base=B.base)
    assert verify(P).ok


@pytest.mark.parametrize("build", [
    lambda: braid_group(complete_graph(5), 2, discrete=True).simplified(),
    lambda: braid_group(theta(4), 3),
    lambda: pure_braid_group(complete_bipartite_graph(3, 3), 2, discrete=True).simplified(),
], ids=["B_2(K_5) simplified", "B_3(theta_4) top", "P_2(K_3,3) simplified"])
def test_tampered_json_documents(build):
    B = build()
    d = json.loads(json.dumps(B.to_json()))
    assert _checks(Presentation.from_json(d)) == [True, True, True]

    def tampered(change):
        e = copy.deepcopy(d)
        change(e)
        return Presentation.from_json(e)

    def swap(e):
        gs = e["generators"]
        gs[0]["motion"], gs[1]["motion"] = gs[1]["motion"], gs[0]["motion"]

    def duplicate(e):
        e["generators"][0]["motion"] = e["generators"][1]["motion"]

    def reverse(e):
        m = e["generators"][0]["motion"]
        m["configs"], m["edges"] = m["configs"][::-1], m["edges"][::-1]

    def constant(e):
        m = e["generators"][0]["motion"]
        m["configs"], m["edges"] = m["configs"][:1], []

    def square(e):
        m = e["generators"][0]["motion"]
        m["configs"], m["edges"] = m["configs"] + m["configs"][1:], m["edges"] * 2

    def flip(e):
        e["relators"][0][0][1] *= -1

    def drop(e):
        e["relators"] = e["relators"][1:]

    for change in (swap, duplicate, reverse, constant, square, flip, drop):
        Q = tampered(change)
        assert _checks(Q) == _oracle(Q), change.__name__
    # these break a relator in every case here
    for change in (swap, reverse, flip):
        assert _checks(tampered(change))[:2] == [True, False], change.__name__


def test_a_missing_commutator_passes_as_documented():
    # verify's promise: relators hold and Ab -> H_1 is an isomorphism; a
    # missing commutator changes neither, so the free group passes too
    B = braid_group(TWO_TRIANGLES, 2, discrete=True, base=["a", "x"])
    assert [str(r) for r in B.relators] == ["g1*g2*g1^-1*g2^-1"] and verify(B).ok
    F = _like(B, rels=[])
    assert verify(F).ok
    assert (B.count_homomorphisms("S3", onto=False), F.count_homomorphisms("S3", onto=False)) == \
        (18, 36)
    import sys
    assert "It does *not*\nprove the relators complete" in sys.modules["braidlang.verify"].__doc__


@pytest.mark.parametrize("name, build, invariants", [
    ("n = 1, loops", lambda: braid_group(LOOPY, 1, discrete=True), [0] * 3),
    # all vertices full: only the robot at a moves, round its loop
    ("n = |V|, loops", lambda: braid_group(LOOPY, 4, discrete=True), [0]),
    ("pure n = |V|, loops", lambda: pure_braid_group(LOOPY, 4, discrete=True), [0]),
    ("n = |V|, no loops", lambda: braid_group(complete_graph(4), 4, discrete=True), []),
    ("two triangles at a base", lambda: braid_group(TWO_TRIANGLES, 2, discrete=True,
                                                    base=["a", "b"]), [0]),
    ("bouquet, topological", lambda: braid_group(Graph(["a"], [("a", "a"), ("a", "a")]), 2),
     [0] * 4),
])
def test_odd_correct_presentations_pass(name, build, invariants):
    P = build()
    assert verify(P).ok and verify(P.simplified()).ok
    assert P.abelian_invariants() == invariants


def test_no_generators_is_said_in_words():
    P = braid_group(complete_graph(4), 4, discrete=True)
    assert P.num_generators == 0
    assert verify(P).checks[0][2] == "there are no generators (base [1, 2, 3, 4])"


def test_a_class_needs_a_loop_of_the_same_space():
    # a loop on K_4 read as cells of UD(triod, 2) gave the class [ 1 ] (or an
    # IndexError); a swap of two robots read in OD gave (-1,), but it is no loop there
    from braidlang.homology import MorseHomology
    from braidlang.motion import MotionError
    T = star(3)
    B = braid_group(T, 2, discrete=True)
    swap = B.generators[0].motion
    K = braid_group(complete_graph(4), 2, discrete=True)
    other = Motion(complete_graph(4), K.base, K.generators[0].motion.word)
    for H in (FirstHomology(T, 2, base=B.base), MorseHomology(T, 2, base=B.base)):
        get = H.class_of if isinstance(H, FirstHomology) else H.chain_of
        assert get(swap)  # a generator of Z
        with pytest.raises(MotionError, match="another graph"):
            get(other)
    for H in (FirstHomology(T, 2, True, base=B.base), MorseHomology(T, 2, True, base=B.base)):
        get = H.class_of if isinstance(H, FirstHomology) else H.chain_of
        with pytest.raises(MotionError, match="unordered robots, but this H_1 is of ordered"):
            get(swap)
    P = pure_braid_group(T, 2, discrete=True)
    with pytest.raises(MotionError, match="ordered robots, but this H_1 is of unordered"):
        FirstHomology(T, 2, base=P.base).class_of(P.generators[0].motion)


def test_homology_class_in_the_language_names_the_mismatch():
    from braidlang import Session
    from braidlang.errors import BraidlangError
    s = Session()
    s.run('H := FirstHomology(Star(3), 2);; G := CompleteGraph(4);;')
    with pytest.raises(BraidlangError, match="another graph"):
        s.run('HomologyClass(H, PlanMotion(G, ["1", "2"], ["2", "3"]) '
              '* PlanMotion(G, ["2", "3"], ["1", "2"]));')


def test_max_cells_must_be_a_count():
    # max_cells=-1 skipped check 3 and passed; "x" raised a comparison TypeError
    B = braid_group(star(3), 2)
    for bad in (-1, True, "x", 2.5):
        with pytest.raises(ValueError, match="max_cells must be an integer >= 0 or None"):
            verify(B, max_cells=bad)
    assert verify(B, max_cells=0).skipped == ["abelianization is H_1"]
    assert verify(B, max_cells=None).skipped == []


def test_no_relators_and_letter_zero_wording():
    from braidlang.families import star
    from braidlang.motion import Motion, MotionError
    r = braid_group(star(3), 2).verify()
    assert "there are no relators" in str(r)
    with pytest.raises(MotionError, match="0 is not a letter"):
        Motion(star(3), ["1"], [0])
    with pytest.raises(MotionError, match="there is no edge 8 \\(the graph has 3 edges\\)"):
        Motion(star(3), ["1"], [9])

"""The engine's stable letters as in the proof of pro:2pointGroupsUnordered.

For two robots, when a cylinder's words W(g+u) and W(g+v) differ, the engine
takes the proof's stable letter (the robot at u runs around a cycle through
the new edge while the other waits) where a path rho avoids the edge space's
loops; its relators are then commutators.  Checked here: the relators are
null-homotopic and the rewriting is right (the oracle of test_engine, written
independently of the engine), the groups are the cube complex's, and every
graph built as in lem:ChooseEdge gets commutator relators.
"""
from __future__ import annotations

import pytest

from braidlang.conjecture import all_commutators, atlas_graphs
from braidlang.engine import Engine, SplitSub
from braidlang.families import grid, random_multigraph
from braidlang.groups import braid_group
from braidlang.homotopy import Pile
from braidlang.light_planar import build_as_in_choose_edge, two_point_check
from braidlang.motion import Motion
from braidlang.verify import verify
from braidlang.words import free_reduce
from test_engine import check_against_oracle
from test_qa_walk11_twopoint import G1065, G1104, _graph


def _proof_letters(G, n: int = 2) -> int:
    E = Engine(G)
    E.connected(n)
    return sum(len(s.info.get("proof_letters", ())) for s in E.subs.values() if isinstance(s, SplitSub))


def test_every_buildable_atlas_graph_gets_commutator_relators():
    built = 0
    for i, G in atlas_graphs(7):
        c = two_point_check(G)
        if not c.built:
            continue
        built += 1
        # raw: no Tietze moves, no simplification
        assert c.commutators_raw, i
        assert c.disjoint_cycles, i
        assert c.generators == c.induction == c.rank_h1, i
    assert built == 758


@pytest.mark.parametrize("ends", [G1065, G1104], ids=["G1065", "G1104"])
def test_proof_letters_rewrite_right(ends):
    H = build_as_in_choose_edge(_graph(7, ends)).graph
    assert _proof_letters(H) > 0
    P = check_against_oracle(H, 2)  # relators null-homotopic, H_1, every oracle loop rewritten
    assert all_commutators(P) and P.num_relators > 0
    assert verify(P).ok


@pytest.mark.parametrize("seed", range(24))
def test_random_multigraphs_with_proof_letters(seed):
    G = random_multigraph(5 + seed % 4, 8 + seed % 5, seed=700 + seed).smallest_subdivision(2)
    check_against_oracle(G, 2)
    if seed % 3 == 0:  # the k = 2 subproblems of three robots
        check_against_oracle(G, 3, rewrite_all=False)


def test_the_random_graphs_above_do_take_proof_letters():
    used = [_proof_letters(random_multigraph(5 + s % 4, 8 + s % 5, seed=700 + s).smallest_subdivision(2))
            for s in range(24)]
    assert sum(1 for x in used if x) >= 8, used


@pytest.mark.parametrize("name", ["grid3x4", "G1065", "G1104"])
def test_proof_letter_is_one_robot_running_a_cycle_through_the_new_edge(name):
    G = grid(3, 4) if name == "grid3x4" else \
        build_as_in_choose_edge(_graph(7, G1065 if name == "G1065" else G1104)).graph
    E = Engine(G)
    E.connected(2)
    checked = 0
    for S in E.subs.values():
        if not isinstance(S, SplitSub):
            continue
        for i in S.info.get("proof_letters", ()):
            w = S.gens[i]
            m = Motion(G, S.base, w)  # a valid motion
            assert m.is_loop and m.start_idx == S.base
            # P e rho^-1 P^-1: from where it crosses e, one robot stays at its
            # place and the other runs around a cycle through e (using e once)
            j = [abs(x) - 1 for x in w].index(S.e)
            assert sum(1 for x in w if abs(x) - 1 == S.e) == 1
            start = tuple(G.index(v) for v in m.configs[j])
            core = Motion(G, start, free_reduce(list(w[j:]) + list(w[:j])))
            assert core.is_loop and set.intersection(*(set(c) for c in core.configs)), (name, i)
            assert not Pile(G).extend(w).is_empty()
            checked += 1
    assert checked > 0
    assert verify(braid_group(G, 2)).ok

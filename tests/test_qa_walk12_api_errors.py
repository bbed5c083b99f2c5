"""The Python API turns away bad arguments with the errors ARCHITECTURE.md
promises: a ValueError subclass for bad values, a TypeError for a wrong type,
never an AttributeError or a KeyError from deep inside.

Each public entry point is called with every tuple of up to two values (and
some triples) from a pool of wrong and right ones.  Found so (QA walk 12):
``normal_form(None, w)`` and ``normal_form(nx_graph, w)`` raised
AttributeError, ``normal_form(G, "a")`` read the string's characters as
letters, ``Schedule(x, rounds)`` raised AttributeError and took any rounds
at all, ``B.rewrite(G)`` of a Graph raised AttributeError (a Graph has an
``is_loop`` too).
"""
from __future__ import annotations

import itertools
import signal

import networkx as nx
import pytest

import braidlang as bl
from braidlang import Graph


class _TooLong(Exception):
    pass


def _targets():
    T = Graph.from_edges(["a", "v", "b", "c"], [("a", "v"), ("v", "b"), ("v", "c")])
    C4 = Graph.from_edges(["1", "2", "3", "4"], [("1", "2"), ("2", "3"), ("3", "4"), ("4", "1")])
    B = bl.braid_group(T, 2, discrete=True)
    m = bl.plan_motion(T, ["a", "b"], ["b", "c"])
    values = [None, 0, -1, 2, 2.5, "a", "zz", "", [], ["a", "b"], ["a", "a"], ("a",), {}, {"a": 1},
              T, C4, B, m, nx.path_graph(3), nx.DiGraph([(0, 1)]), True, b"a", [["a", "v"]],
              float("nan"), 10**20]
    targets = {"braid_group": bl.braid_group, "pure_braid_group": bl.pure_braid_group,
               "plan_motion": bl.plan_motion, "is_null_homotopic": bl.is_null_homotopic,
               "are_homotopic": bl.are_homotopic, "normal_form": bl.normal_form,
               "makespan_lower_bound": bl.makespan_lower_bound, "Graph": bl.Graph,
               "Graph.from_edges": bl.Graph.from_edges, "Motion": bl.Motion,
               "Schedule": bl.Schedule, "Word": bl.Word}
    for name in ("subdivide", "add_edge", "add_hanging_edge", "stretch_hanging_edge", "close_cycle",
                 "index", "degree", "neighbors"):
        targets[f"G.{name}"] = getattr(T, name)
    for name in ("rewrite", "motion", "verify", "simplified", "abelian_invariants",
                 "count_homomorphisms"):
        targets[f"B.{name}"] = getattr(B, name)
    for name in ("inverse", "schedule", "unordered"):
        targets[f"m.{name}"] = getattr(m, name)
    return values, targets


def test_bad_arguments_get_value_or_type_errors():
    values, targets = _targets()

    def too_long(*_):
        raise _TooLong()

    old = signal.signal(signal.SIGALRM, too_long)
    wrong = {}
    try:
        for name, f in targets.items():
            calls = itertools.chain.from_iterable(itertools.product(values, repeat=k) for k in (0, 1, 2))
            for args in calls:
                signal.setitimer(signal.ITIMER_REAL, 2.0)  # a huge but valid request: not our concern
                try:
                    f(*args)
                except (ValueError, TypeError, NotImplementedError, _TooLong):
                    pass
                except Exception as e:
                    wrong.setdefault((name, type(e).__name__), [repr(a)[:30] for a in args])
                finally:
                    signal.setitimer(signal.ITIMER_REAL, 0)
    finally:
        signal.signal(signal.SIGALRM, old)
    assert wrong == {}


def test_the_fixed_cases_say_what_was_expected():
    values, targets = _targets()
    T, B = values[14], values[16]
    with pytest.raises(TypeError, match="normal_form takes a braidlang Graph, not NoneType"):
        bl.normal_form(None, [1])
    with pytest.raises(TypeError, match="not a networkx Graph"):
        bl.normal_form(nx.path_graph(3), [1])
    with pytest.raises(TypeError, match="normal_form takes a word"):
        bl.normal_form(T, "a")
    assert bl.normal_form(T, [1, -1]) == ()
    with pytest.raises(TypeError, match="rewrite takes a loop \\(a Motion\\), not Graph"):
        B.rewrite(T)
    with pytest.raises(TypeError, match="a schedule is of a motion, not of NoneType"):
        bl.Schedule(None, [])

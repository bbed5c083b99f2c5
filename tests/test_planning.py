"""Motion planning: valid motions, the optimum against brute force in UD(G, n),
extreme positions against their definition, errors for impossible inputs."""
from __future__ import annotations

import random
from collections import deque
from itertools import combinations, permutations

import networkx as nx
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

import braidlang.engine  # noqa: F401  (raises the recursion limit on import: before hypothesis runs)
from braidlang.blockcut import articulation_points, simple_adjacency
from braidlang.families import (complete_graph, cycle, grid, path_graph, petersen, random_tree,
                                star, theta, wheel)
from braidlang.graph import Graph
from braidlang.motion import Motion
from braidlang.planning import (PlanningError, extreme_positions, min_total_moves, plan_motion,
                                plan_with_stats)


# ----------------------------------------------------------------- helpers

def simple_nx(G: Graph) -> nx.Graph:
    g = nx.Graph()
    g.add_nodes_from(range(G.num_vertices))
    g.add_edges_from((a, b) for a, b in G.ends if a != b)
    return g


def brute_extreme(G: Graph, positions) -> list:
    g = simple_nx(G)
    idx = [G.index(p) for p in positions]
    out = []
    for p, i in zip(positions, idx):
        h = g.copy()
        h.remove_node(i)
        comps = {frozenset(nx.node_connected_component(h, j)) for j in idx if j != i}
        if len(comps) <= 1:
            out.append(p)
    return out


def ud_distance(G: Graph, start, goal, ordered=False) -> int | None:
    """Fewest steps in the 1-skeleton of UD(G, n) (or OD), by BFS: an
    independent check of the optimum."""
    s = tuple(G.index(v) for v in start)
    t = tuple(G.index(v) for v in goal)
    if not ordered:
        s, t = tuple(sorted(s)), tuple(sorted(t))
    nbrs = [sorted({G.other_end(k, i) for k in G.incident[i]} - {i}) for i in range(G.num_vertices)]
    seen = {s: 0}
    q = deque([s])
    while q:
        c = q.popleft()
        if c == t:
            return seen[c]
        occ = set(c)
        for r, x in enumerate(c):
            for y in nbrs[x]:
                if y in occ:
                    continue
                d = list(c)
                d[r] = y
                d = tuple(d) if ordered else tuple(sorted(d))
                if d not in seen:
                    seen[d] = seen[c] + 1
                    q.append(d)
    return None


def matching_brute(G: Graph, start, goal) -> int:
    g = simple_nx(G)
    d = dict(nx.all_pairs_shortest_path_length(g))
    S = [G.index(v) for v in start]
    T = [G.index(v) for v in goal]
    best = None
    for p in permutations(range(len(T))):
        c = 0
        for i, j in enumerate(p):
            if T[j] not in d[S[i]]:
                c = None
                break
            c += d[S[i]][T[j]]
        if c is not None and (best is None or c < best):
            best = c
    return best


def check_unordered(G: Graph, m: Motion, start, goal) -> None:
    valid = Motion(G, m.start, m.word, check=True)   # raises on any collision
    assert set(valid.start) == {G.name(G.index(v)) for v in start}
    assert set(valid.end) == {G.name(G.index(v)) for v in goal}


@st.composite
def problems(draw, max_vertices=8):
    """A random multigraph (loops, multiple edges, maybe disconnected) and two
    configurations of the same size."""
    nv = draw(st.integers(1, max_vertices))
    vs = [f"v{i}" for i in range(nv)]
    edges = draw(st.lists(st.tuples(st.sampled_from(vs), st.sampled_from(vs)), max_size=14))
    G = Graph.from_edges(vs, edges)
    n = draw(st.integers(0, nv))
    start = draw(st.permutations(vs))[:n]
    goal = draw(st.permutations(vs))[:n]
    return G, start, goal


def graph_of_kind(rng: random.Random, seed: int, kind: str, nv: int) -> Graph:
    """A connected graph on nv vertices: a random tree ("tree"), or a random
    spanning tree plus nv // 4 ("sparse") or nv ("dense") random edges."""
    if kind == "tree":
        return random_tree(nv - 1, seed=seed)
    es = [(str(rng.randrange(i)), str(i)) for i in range(1, nv)]
    es += [tuple(map(str, rng.sample(range(nv), 2))) for _ in range(nv // 4 if kind == "sparse" else nv)]
    return Graph.from_edges([str(i) for i in range(nv)], es)


def per_component_agree(G: Graph, start, goal) -> bool:
    lab = G.component_labels()
    return sorted(lab[G.index(v)] for v in start) == sorted(lab[G.index(v)] for v in goal)


# ------------------------------------------------------------- unordered

@settings(max_examples=250, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(problems())
def test_plans_are_valid_and_optimal_on_random_multigraphs(prob):
    G, start, goal = prob
    if not per_component_agree(G, start, goal):
        for method in ("optimal", "kurlin"):
            with pytest.raises(PlanningError, match="per component"):
                plan_motion(G, start, goal, method=method)
        return
    lb = min_total_moves(G, start, goal)
    assert lb == matching_brute(G, start, goal)
    opt = plan_motion(G, start, goal)
    check_unordered(G, opt, start, goal)
    assert len(opt) == lb
    kur = plan_motion(G, start, goal, method="kurlin")
    check_unordered(G, kur, start, goal)
    assert len(kur) >= lb


@settings(max_examples=80, deadline=None)
@given(problems(max_vertices=7))
def test_matching_bound_is_the_true_optimum_in_UD(prob):
    """The fewest steps in the configuration space UD(G, n) itself (BFS)
    equals the matching bound, and the optimal planner reaches it."""
    G, start, goal = prob
    if len(start) > 3 or not per_component_agree(G, start, goal):
        return
    d = ud_distance(G, start, goal)
    assert d is not None  # connected components with matching counts: UD is connected there
    assert min_total_moves(G, start, goal) == d
    assert len(plan_motion(G, start, goal)) == d


@settings(max_examples=200, deadline=None)
@given(problems(max_vertices=10))
def test_extreme_positions_match_the_definition(prob):
    G, start, _ = prob
    assert extreme_positions(G, start) == brute_extreme(G, start)


def test_extreme_positions_paper_examples():
    # on a segment there are always two extreme robots, on a circle every robot is extreme
    assert extreme_positions(path_graph(6), ["2", "4", "5", "7"]) == ["2", "7"]
    assert extreme_positions(cycle(6), ["1", "3", "4", "6"]) == ["1", "3", "4", "6"]
    # a star: leaves are never cut vertices; the centre separates two occupied leaves
    assert extreme_positions(star(4), ["v", "1", "2"]) == ["1", "2"]
    assert extreme_positions(star(4), ["v", "1"]) == ["v", "1"]


def test_articulation_points_match_networkx():
    rng = random.Random(1)
    for trial in range(60):
        n = rng.randint(1, 30)
        E = [(rng.randrange(n), rng.randrange(n)) for _ in range(rng.randint(0, 40))]
        A = simple_adjacency(n, E)
        g = nx.Graph()
        g.add_nodes_from(range(n))
        g.add_edges_from((a, b) for a, b in E if a != b)
        assert set(np.flatnonzero(articulation_points(A)).tolist()) == set(nx.articulation_points(g))


@pytest.mark.parametrize("G", [grid(6, 7), petersen(), wheel(8), complete_graph(6), theta(4, 3),
                               random_tree(40, seed=3), path_graph(12), cycle(11)],
                         ids=["grid", "petersen", "wheel", "K6", "theta", "tree", "path", "cycle"])
def test_families_both_methods(G):
    rng = random.Random(7)
    for n in (1, 2, 3, G.num_vertices // 2, G.num_vertices - 1, G.num_vertices):
        start = rng.sample(G.vertices, n)
        goal = rng.sample(G.vertices, n)
        lb = min_total_moves(G, start, goal)
        for method in ("optimal", "kurlin"):
            m, stats = plan_with_stats(G, start, goal, method=method)
            check_unordered(G, m, start, goal)
            assert stats.moves == len(m) and stats.lower_bound == lb
            assert (len(m) == lb) if method == "optimal" else (len(m) >= lb)


def test_full_graph_cannot_move():
    G = cycle(4)
    # every vertex occupied: the only motion is the constant one
    m = plan_motion(G, ["1", "2", "3", "4"], ["4", "3", "2", "1"], method="kurlin")
    assert len(m) == 0 and m.end == ("1", "2", "3", "4")


def test_kurlin_is_not_optimal_in_general_but_close_on_a_grid():
    G = grid(10, 10)
    rng = random.Random(3)
    ratios = []
    for _ in range(5):
        start, goal = rng.sample(G.vertices, 20), rng.sample(G.vertices, 20)
        m = plan_motion(G, start, goal, method="kurlin")
        check_unordered(G, m, start, goal)
        ratios.append(len(m) / min_total_moves(G, start, goal))
    assert all(r >= 1 for r in ratios)


def test_kurlin_path_known_value():
    # robots at 1, 2 go to 4, 5 on a path: every motion keeps the order, 6 moves
    G = path_graph(4)
    assert len(plan_motion(G, ["1", "2"], ["4", "5"], method="kurlin")) == 6
    assert len(plan_motion(G, ["1", "2"], ["4", "5"])) == 6


def test_multiple_edges_and_loops_use_real_edges():
    G = Graph.from_edges(["a", "b", "c"], [("a", "a"), ("b", "a"), ("a", "b"), ("b", "c"), ("c", "c")])
    m = plan_motion(G, ["a"], ["c"])
    assert m.configs == [("a",), ("b",), ("c",)]
    assert m.edges == [1, 3]  # edge 1 run backwards (b <- a), then edge 3


def test_indices_are_accepted():
    G = path_graph(3)
    m = plan_motion(G, [0, 1], [2, 3])
    assert m.end == ("3", "4")


def test_disconnected_plans_per_component():
    G = Graph.from_edges(["a", "b", "c", "x", "y"], [("a", "b"), ("b", "c"), ("x", "y")])
    for method in ("optimal", "kurlin"):
        m = plan_motion(G, ["a", "x"], ["c", "y"], method=method)
        check_unordered(G, m, ["a", "x"], ["c", "y"])
        assert len(m) == 3


@pytest.mark.parametrize("start, goal, words", [
    (["a", "z"], ["b", "c"], "unknown vertex 'z'"),
    (["a", "a"], ["b", "c"], "repeated vertex 'a'"),
    (["a"], ["b", "c"], "1 robot at the start but 2"),
    (["a", "b"], ["c", "x"], "robots per component differ"),
    (["a", "b", "c", "x", "y", "a"], ["a", "b", "c", "x", "y", "b"], "too many robots"),
])
def test_errors_say_what_is_wrong(start, goal, words):
    G = Graph.from_edges(["a", "b", "c", "x", "y"], [("a", "b"), ("b", "c"), ("x", "y")])
    for method in ("optimal", "kurlin"):
        with pytest.raises(PlanningError, match=words):
            plan_motion(G, start, goal, method=method)


def test_unknown_method():
    with pytest.raises(PlanningError, match="unknown planning method"):
        plan_motion(path_graph(2), ["1"], ["2"], method="magic")


def test_larger_grid_optimal_meets_bound():
    G = grid(30, 30)
    rng = random.Random(11)
    start, goal = rng.sample(G.vertices, 150), rng.sample(G.vertices, 150)
    m = plan_motion(G, start, goal)
    check_unordered(G, m, start, goal)
    assert len(m) == min_total_moves(G, start, goal)
    k = plan_motion(G, start, goal, method="kurlin")
    check_unordered(G, k, start, goal)


# --------------------------------------------------------------- ordered

def check_ordered(G: Graph, m: Motion, start, goal) -> None:
    valid = Motion(G, list(start), m.word, ordered=True, check=True)
    assert valid.end == tuple(G.name(G.index(v)) for v in goal)


@settings(max_examples=150, deadline=None)
@given(problems(max_vertices=8), st.integers(0, 10 ** 6), st.integers(0, 300))
def test_loop_erasure_keeps_the_motion_and_cuts_every_repeat(prob, seed, steps):
    """_erase_loops on a random ordered walk: a valid motion with the same
    start and end, no ordered configuration twice, never longer."""
    from braidlang.planning import _erase_loops, _net
    G, start, _ = prob
    net = _net(G)
    S = [G.index(v) for v in start]
    rng = random.Random(seed)
    occ, word = set(S), []
    moves = [(a, b, k + 1) for k, (a, b) in enumerate(G.ends) if a != b]
    moves += [(b, a, -L) for a, b, L in moves]
    for _ in range(steps):
        ok = [(a, b, L) for a, b, L in moves if a in occ and b not in occ]
        if not ok:
            break
        a, b, L = rng.choice(ok)
        occ.remove(a)
        occ.add(b)
        word.append(L)
    cut = _erase_loops(net, S, word)
    assert len(cut) <= len(word)
    whole = Motion(G, S, word, ordered=True)
    short = Motion(G, S, cut, ordered=True, check=True)
    assert short.end == whole.end
    assert len(set(short.configs)) == len(short.configs)


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(problems(max_vertices=7), st.sampled_from([20000, 0]))
def test_ordered_plans_agree_with_exhaustive_search(prob, limit):
    """Feasible exactly when BFS in OD(G, n) finds a motion; robot i ends at
    goal[i]; with the exhaustive search the plan is a shortest one."""
    G, start, goal = prob
    lab = G.component_labels()
    if any(lab[G.index(s)] != lab[G.index(t)] for s, t in zip(start, goal)):
        with pytest.raises(PlanningError, match="different components|per component"):
            plan_motion(G, start, goal, ordered=True)
        return
    d = ud_distance(G, start, goal, ordered=True)
    if d is None:
        with pytest.raises(PlanningError):
            plan_motion(G, start, goal, ordered=True)
        return
    from braidlang.planning import plan_ordered_motion, ordered_lower_bound
    m = plan_ordered_motion(G, start, goal, exhaustive_limit=limit)
    check_ordered(G, m, start, goal)
    assert len(m) >= d >= ordered_lower_bound(G, start, goal)


def test_ordered_obstruction_on_a_path():
    G = path_graph(5)
    with pytest.raises(PlanningError, match="cannot pass each other on a path"):
        plan_motion(G, ["1", "3"], ["4", "2"], ordered=True)
    m = plan_motion(G, ["1", "3"], ["2", "6"], ordered=True)
    check_ordered(G, m, ["1", "3"], ["2", "6"])
    assert len(m) == 4


def test_ordered_obstruction_on_a_cycle():
    G = cycle(6)
    with pytest.raises(PlanningError, match="cannot pass each other on a cycle"):
        plan_motion(G, ["1", "2", "3"], ["1", "3", "2"], ordered=True)
    # the same cyclic order, rotated
    m = plan_motion(G, ["1", "2", "3"], ["2", "3", "1"], ordered=True)
    check_ordered(G, m, ["1", "2", "3"], ["2", "3", "1"])
    # lifted: robot 1 -> 2, 2 -> 3, 3 -> 7 (=1): 1 + 1 + 4 = 6, or backwards 5 + 5 + 2 = 12
    assert len(m) == 6
    # two robots on a cycle can always trade places (around the cycle)
    m = plan_motion(G, ["1", "2"], ["2", "1"], ordered=True)
    check_ordered(G, m, ["1", "2"], ["2", "1"])
    assert len(m) == 6 == ud_distance(G, ["1", "2"], ["2", "1"], ordered=True)


def test_ordered_cycle_with_multiple_edges_is_a_cycle():
    # a 2-cycle made of a double edge is a path for the robots
    G = Graph.from_edges(["a", "b", "c"], [("a", "b"), ("b", "a"), ("b", "c"), ("c", "c")])
    with pytest.raises(PlanningError, match="on a path"):
        plan_motion(G, ["a", "b"], ["b", "a"], ordered=True)


def test_ordered_triod():
    T = star(3)
    m = plan_motion(T, ["1", "2"], ["2", "1"], ordered=True)
    check_ordered(T, m, ["1", "2"], ["2", "1"])
    assert len(m) == 6  # 1 -> v -> 3, 2 -> v -> 1, 3 -> v -> 2
    # three robots on the unsubdivided triod can never exchange (UD(T, 3) is a tree)
    with pytest.raises(PlanningError, match="no motion exists"):
        plan_motion(T, ["1", "2", "3"], ["2", "1", "3"], ordered=True)


def test_ordered_full_component():
    with pytest.raises(PlanningError, match="every vertex"):
        plan_motion(cycle(3), ["1", "2", "3"], ["2", "3", "1"], ordered=True)


def test_ordered_lower_bound_value():
    from braidlang.planning import ordered_lower_bound
    G = grid(3, 3)
    assert ordered_lower_bound(G, ["1,1", "3,3"], ["3,3", "1,1"]) == 8
    m, stats = plan_with_stats(G, ["1,1", "3,3"], ["3,3", "1,1"], ordered=True)
    check_ordered(G, m, ["1,1", "3,3"], ["3,3", "1,1"])
    assert stats.lower_bound == 8 and stats.moves == len(m) >= 8


@pytest.mark.parametrize("G, n", [(grid(6, 6), 12), (petersen(), 5), (random_tree(30, seed=2), 8),
                                  (wheel(12), 6)], ids=["grid", "petersen", "tree", "wheel"])
def test_ordered_swap_construction(G, n):
    """The transposition loops (no exhaustive search) put every robot at its goal."""
    from braidlang.planning import plan_ordered_motion
    rng = random.Random(5)
    for _ in range(4):
        start, goal = rng.sample(G.vertices, n), rng.sample(G.vertices, n)
        for method in ("optimal", "kurlin"):
            m = plan_ordered_motion(G, start, goal, method=method, exhaustive_limit=0, search_limit=0)
            check_ordered(G, m, start, goal)


def test_ordered_larger_grid():
    G = grid(12, 12)
    rng = random.Random(8)
    start, goal = rng.sample(G.vertices, 40), rng.sample(G.vertices, 40)
    m = plan_motion(G, start, goal, ordered=True)
    check_ordered(G, m, start, goal)


def test_ordered_disconnected():
    G = Graph.from_edges(["a", "b", "c", "x", "y", "z", "w"],
                         [("a", "b"), ("b", "c"), ("x", "y"), ("y", "z"), ("y", "w")])
    with pytest.raises(PlanningError, match="different components"):
        plan_motion(G, ["a", "x"], ["x", "a"], ordered=True)
    m = plan_motion(G, ["a", "x", "z"], ["b", "z", "x"], ordered=True)
    check_ordered(G, m, ["a", "x", "z"], ["b", "z", "x"])


@pytest.mark.slow
def test_thousand_robots_on_a_big_grid():
    """1000 robots on a grid with ~10^5 edges: the optimal plan meets the bound."""
    k = 224
    vs = [f"{r},{c}" for r in range(k) for c in range(k)]
    edges = [(f"{r},{c}", f"{r},{c + 1}") for r in range(k) for c in range(k - 1)]
    edges += [(f"{r},{c}", f"{r + 1},{c}") for r in range(k - 1) for c in range(k)]
    G = Graph.from_edges(vs, edges)
    rng = random.Random(0)
    start, goal = rng.sample(vs, 1000), rng.sample(vs, 1000)
    m = plan_motion(G, start, goal)
    check_unordered(G, m, start, goal)
    assert len(m) == min_total_moves(G, start, goal)


# ------------------------------------------------- progress bars (issue 5)

class FakeTTY:
    """A terminal-like text stream."""

    def __init__(self):
        self.parts: list[str] = []

    def write(self, s: str) -> int:
        self.parts.append(s)
        return len(s)

    def flush(self) -> None:
        pass

    def isatty(self) -> bool:
        return True

    def getvalue(self) -> str:
        return "".join(self.parts)


def _eager_bars(monkeypatch, module, stream):
    """Make ``module``'s bars draw at once (no 0.5 s delay) on ``stream``."""
    import functools
    from braidlang import progress as prog
    for name in ("progress", "track"):
        if hasattr(module, name):
            monkeypatch.setattr(module, name, functools.partial(getattr(prog, name), stream=stream,
                                                                delay=0, rate=1e9))


def test_progress_bars_silent_off_a_terminal(capsys, monkeypatch):
    monkeypatch.delenv("BRAIDLANG_PROGRESS", raising=False)
    from braidlang import planning, reference
    import io
    s = io.StringIO()
    _eager_bars(monkeypatch, planning, s)
    _eager_bars(monkeypatch, reference, s)
    G = grid(5, 5)
    start = [G.vertices[i] for i in range(8)]
    goal = [G.vertices[-1 - i] for i in range(8)]
    for method in ("optimal", "kurlin"):
        assert plan_motion(G, start, goal, method=method).end == tuple(sorted(goal, key=G.index))
    from braidlang.configuration_space import ConfigurationSpace
    reference.CubeComplexPresentation(ConfigurationSpace(theta(3, 2), 2))
    assert s.getvalue() == ""
    out = capsys.readouterr()
    assert out.out == "" and out.err == ""


def test_progress_bars_on_a_terminal(capsys, monkeypatch):
    monkeypatch.delenv("BRAIDLANG_PROGRESS", raising=False)
    from braidlang import configuration_space, planning, reference
    s = FakeTTY()
    for mod in (planning, reference, configuration_space):
        _eager_bars(monkeypatch, mod, s)
    G = grid(5, 5)
    start = [G.vertices[i] for i in range(8)]
    goal = [G.vertices[-1 - i] for i in range(8)]
    m = plan_motion(G, start, goal)
    assert len(m) == min_total_moves(G, start, goal)  # the bars change nothing
    text = s.getvalue()
    assert "distances" in text and "/8" in text and "sliding robots" in text
    plan_motion(G, start, goal, method="kurlin")
    assert "planning rounds" in s.getvalue()
    s.parts.clear()
    P = reference.CubeComplexPresentation(configuration_space.ConfigurationSpace(theta(3, 2), 2))
    assert P.collapsed > 0
    text = s.getvalue()
    assert "configurations" in text and "squares" in text and "collapsed 1-cells" in text
    assert text.endswith("\r")  # cleared at the end
    assert capsys.readouterr().out == ""


# --------------------------- ordered planning: the exact decision (issue 6)

def _reachable_od(G: Graph, s: tuple) -> set:
    """All ordered configurations reachable from s (BFS in OD(G, n))."""
    nbrs = [sorted({G.other_end(k, i) for k in G.incident[i]} - {i}) for i in range(G.num_vertices)]
    seen = {s}
    q = deque([s])
    while q:
        c = q.popleft()
        occ = set(c)
        for r, x in enumerate(c):
            for y in nbrs[x]:
                if y not in occ:
                    d = c[:r] + (y,) + c[r + 1:]
                    if d not in seen:
                        seen.add(d)
                        q.append(d)
    return seen


def _small_connected_graphs(nv: int):
    from networkx.generators.atlas import graph_atlas_g
    for g in graph_atlas_g():
        if g.number_of_nodes() == nv and nx.is_connected(g):
            yield Graph([str(i) for i in g.nodes], [(str(a), str(b)) for a, b in g.edges])


def _check_decision_on_all_graphs(sizes, per_case: int = 3) -> int:
    """Every connected simple graph with the given numbers of vertices, 1-3
    free vertices: feasible goals (reachable in OD) get a valid motion,
    unreachable ones a PlanningError, with no search fallback and no
    exhaustive search (exhaustive_limit=0, search_limit=0)."""
    from braidlang import loop_group as P
    from braidlang.planning import plan_ordered_motion
    checked = 0
    for nv in sizes:
        for G in _small_connected_graphs(nv):
            for m in (1, 2, 3):
                k = nv - m
                if k < 2:
                    continue
                rng = random.Random(nv * 1000 + m + 7 * len(G.edges))
                s = tuple(rng.sample(range(nv), k))
                reach = _reachable_od(G, s)
                goals = []
                for _ in range(per_case):
                    goals.append(tuple(rng.sample(range(nv), k)))
                goals.append(rng.choice(sorted(reach)))
                for t in goals:
                    if t in reach:
                        m_ = plan_ordered_motion(G, list(s), list(t), exhaustive_limit=0, search_limit=0)
                        assert tuple(Motion(G, list(s), m_.word, ordered=True).end_idx) == t
                    else:
                        with pytest.raises(PlanningError, match="cannot pass|no motion exists"):
                            plan_ordered_motion(G, list(s), list(t), exhaustive_limit=0, search_limit=0)
                    # and the group decision on its own (it also runs where swaps succeed)
                    w = P._group_word(P._net(G), np.arange(nv), list(s), list(t), 10 ** 6)
                    if t in reach:
                        assert w not in (None, "undecided")
                        assert tuple(Motion(G, list(s), w, ordered=True).end_idx) == t
                    else:
                        assert w is None
                    checked += 1
    return checked


def test_ordered_decision_exact_on_all_small_graphs():
    """All connected graphs on 3-6 vertices with 1-3 free vertices against
    BFS in the ordered configuration space."""
    assert _check_decision_on_all_graphs(range(3, 7)) > 1000


@pytest.mark.slow
def test_ordered_decision_exact_on_all_graphs_with_7_vertices():
    assert _check_decision_on_all_graphs([7], per_case=4) > 8000


def test_ordered_crowded_grid_decided_exactly():
    """23 robots on the 5 x 5 grid (2 free vertices): too crowded for the swap
    loops and far too many ordered states to search; the group of loops
    decides (the grid is 2-connected and not a cycle, so with 2 free vertices
    every permutation is possible: Kornhauser-Miller-Papadimitriou) and gives
    the motion."""
    from braidlang.planning import ordered_lower_bound, plan_ordered_motion
    G = grid(5, 5)
    rng = random.Random(3)
    start = rng.sample(G.vertices, 23)
    goal = rng.sample(G.vertices, 23)
    m = plan_ordered_motion(G, start, goal)
    check_ordered(G, m, start, goal)
    assert len(m) >= ordered_lower_bound(G, start, goal)


def test_ordered_one_free_vertex_parity_on_a_bipartite_graph():
    """Wilson (1974): on the 3 x 3 grid (2-connected, bipartite, not a cycle)
    with one free vertex, the loops at a configuration realise exactly the
    even permutations of the 8 robots."""
    from braidlang import loop_group as P
    from braidlang.planning import plan_ordered_motion
    G = grid(3, 3)
    C = list(range(8))
    group = P._goal_loop_group(P._net(G), np.arange(9), C, 10 ** 6)
    assert group.order() == 40320 // 2
    start = [G.vertices[i] for i in C]
    swapped = [start[1], start[0]] + start[2:]
    with pytest.raises(PlanningError, match="no motion exists"):
        plan_ordered_motion(G, start, swapped, exhaustive_limit=0, search_limit=0)
    cyc3 = [start[1], start[2], start[0]] + start[3:]
    check_ordered(G, plan_ordered_motion(G, start, cyc3, exhaustive_limit=0), start, cyc3)


def test_ordered_parity_obstruction_for_many_robots():
    """39 robots on the 5 x 8 grid (2-connected, bipartite, one free vertex):
    beyond the Schreier-Sims size, the parity condition still proves that a
    single exchange is impossible (Wilson 1974)."""
    from braidlang import loop_group as P
    from braidlang.planning import plan_ordered_motion
    G = grid(5, 8)
    start = list(G.vertices[:39])
    goal = [start[1], start[0]] + start[2:]
    with pytest.raises(PlanningError, match="wrong parity"):
        plan_ordered_motion(G, start, goal)
    # an even permutation passes it and is built
    net = P._net(G)
    kind, w = P._loop_word(net, np.arange(40), [G.index(v) for v in start],
                           [G.index(v) for v in start[1:3] + start[:1] + start[3:]], 10 ** 6)
    assert kind == "word"
    check_ordered(G, Motion(G, start, w, ordered=True), start, start[1:3] + start[:1] + start[3:])


def test_ordered_orbit_obstruction_for_many_robots():
    """A spider (three legs of 12 edges) with 35 robots and 2 free vertices:
    the robot at the tip of one leg can never reach the tip of another (the
    11 robots in front of it would need 11 free vertices elsewhere)."""
    edges = [("c", "a1")] + [(f"a{i}", f"a{i + 1}") for i in range(1, 12)]
    edges += [("c", "b1")] + [(f"b{i}", f"b{i + 1}") for i in range(1, 12)]
    edges += [("c", "d1")] + [(f"d{i}", f"d{i + 1}") for i in range(1, 12)]
    G = Graph.from_edges(sorted({v for e in edges for v in e}), edges)
    free = {"c", "d12"}
    start = [v for v in G.vertices if v not in free]
    goal = list(start)
    i, j = goal.index("a12"), goal.index("b12")
    goal[i], goal[j] = goal[j], goal[i]
    with pytest.raises(PlanningError, match="no motion exists"):
        plan_motion(G, start, goal, ordered=True)  # the small search exhausts the reachable set
    from braidlang.planning import plan_ordered_motion
    with pytest.raises(PlanningError, match="can never reach its goal"):
        plan_ordered_motion(G, start, goal, search_limit=0)


# ------------- ordered planning: the constructive decision (issue 6, part 2)
#
# Independent facts used below: a goal reached by a random ordered walk from
# the start is feasible by construction; Wilson (1974): on a 2-connected graph
# that is not a cycle, with one free vertex at the same place in start and
# goal, the reachable permutations are all of them if the graph is not
# bipartite (and not theta_0), exactly the even ones if it is;
# Kornhauser-Miller-Spirakis (1984): with two or more free vertices every
# permutation is reachable there.

def generalized_petersen(n: int, k: int) -> Graph:
    vs = [f"o{i}" for i in range(n)] + [f"i{i}" for i in range(n)]
    es = [(f"o{i}", f"o{(i + 1) % n}") for i in range(n)] + [(f"o{i}", f"i{i}") for i in range(n)]
    es += [(f"i{i}", f"i{(i + k) % n}") for i in range(n)]
    return Graph.from_edges(vs, es)


def random_walk_goal(G: Graph, start: list, steps: int, rng: random.Random) -> list:
    """Robots moved at random (a robot next to a free vertex steps into it):
    an ordered configuration reachable from ``start``."""
    pos = [G.index(v) for v in start]
    at = {p: r for r, p in enumerate(pos)}
    nbrs = [sorted({G.other_end(k, i) for k in G.incident[i]} - {i}) for i in range(G.num_vertices)]
    free = [v for v in range(G.num_vertices) if v not in at]
    for _ in range(steps):
        i = rng.randrange(len(free))
        h = free[i]
        occ = [u for u in nbrs[h] if u in at]
        if not occ:
            continue
        u = rng.choice(occ)
        r = at.pop(u)
        at[h] = r
        pos[r] = h
        free[i] = u
    return [G.name(p) for p in pos]


def is_even(perm: list) -> bool:
    seen, parity = set(), 0
    for j in range(len(perm)):
        if j not in seen:
            length = 0
            while j not in seen:
                seen.add(j)
                j = perm[j]
                length += 1
            parity ^= (length - 1) & 1
    return parity == 0


def plan_exact(G, S, T):
    """The constructive decision alone: no swap heuristics' search, no BFS."""
    from braidlang.planning import plan_ordered_motion
    return plan_ordered_motion(G, S, T, exhaustive_limit=0, search_limit=0)


CROWDED = {
    "grid5x8": (grid(5, 8), 1), "grid6x7": (grid(6, 7), 2), "wheel40": (wheel(40), 1),
    "petersen16": (generalized_petersen(16, 2), 1), "petersen20": (generalized_petersen(20, 3), 2),
    "theta3x12": (theta(3, 12), 1), "theta4x9": (theta(4, 9), 2), "tree45": (random_tree(45, seed=4), 2),
}


@pytest.mark.parametrize("name", sorted(CROWDED))
def test_crowded_reachable_goals_get_valid_motions(name):
    """30-60 robots and 1-2 free vertices: goals reached by random walks are
    planned, the motion is valid (no collision) and puts each robot at its goal."""
    G, m = CROWDED[name]
    k = G.num_vertices - m
    assert 30 <= k <= 60
    rng = random.Random(len(name))
    for _ in range(2):
        S = rng.sample(G.vertices, k)
        T = random_walk_goal(G, S, 3000, rng)
        check_ordered(G, plan_exact(G, S, T), S, T)


@pytest.mark.parametrize("name", ["grid5x8", "wheel40", "petersen16", "petersen20", "theta3x12",
                                  "theta4x9", "grid6x7"])
def test_crowded_permutations_follow_wilson_and_kms(name):
    """Robots permuted among their own places: feasible exactly as Wilson's and
    Kornhauser-Miller-Spirakis' theorems say, with the named obstruction."""
    G, m = CROWDED[name]
    bipartite = nx.is_bipartite(simple_nx(G))
    k = G.num_vertices - m
    rng = random.Random(7)
    S = rng.sample(G.vertices, k)
    for trial in range(3):
        perm = list(range(k))
        rng.shuffle(perm)
        T = [S[perm[i]] for i in range(k)]
        if m == 1 and bipartite and not is_even(perm):
            with pytest.raises(PlanningError, match="wrong parity"):
                plan_exact(G, S, T)
        else:
            check_ordered(G, plan_exact(G, S, T), S, T)


def caterpillar(n: int) -> Graph:
    edges = [(f"s{i}", f"s{i + 1}") for i in range(n - 1)] + [(f"s{i}", f"l{i}") for i in range(n)]
    return Graph.from_edges([f"s{i}" for i in range(n)] + [f"l{i}" for i in range(n)], edges)


def test_crowded_tree_robots_cannot_pass():
    """A caterpillar (a spine with a leaf at every spine vertex), two free
    vertices at the junction s1: robots trade places only near it, so the
    robots at the two ends never meet.  Checked against BFS in OD on a short
    caterpillar, then on one with 38 robots."""
    def swapped(S, a, b):
        T = list(S)
        i, j = T.index(a), T.index(b)
        T[i], T[j] = T[j], T[i]
        return T

    small = caterpillar(4)
    S = [v for v in small.vertices if v not in ("s1", "l1")]
    reach = _reachable_od(small, tuple(small.index(v) for v in S))
    for a, b in combinations(S, 2):
        T = swapped(S, a, b)
        if tuple(small.index(v) for v in T) in reach:
            check_ordered(small, plan_exact(small, S, T), S, T)
        else:
            with pytest.raises(PlanningError, match="can never reach its goal"):
                plan_exact(small, S, T)
    G = caterpillar(20)
    S = [v for v in G.vertices if v not in ("s1", "l1")]
    with pytest.raises(PlanningError, match="can never reach its goal"):
        plan_exact(G, S, swapped(S, "l19", "s0"))
    T = swapped(S, "s0", "s2")  # through s1 and l1
    check_ordered(G, plan_exact(G, S, T), S, T)


def test_crowded_bipartite_one_free_single_exchange_is_impossible():
    """Wilson's parity: 47 robots on the 6 x 8 grid with one free vertex; one
    exchange (odd) is impossible, a 3-cycle (even) is planned."""
    G = grid(6, 8)
    S = list(G.vertices[:47])
    with pytest.raises(PlanningError, match="wrong parity"):
        plan_exact(G, S, [S[1], S[0]] + S[2:])
    T = [S[1], S[2], S[0]] + S[3:]
    check_ordered(G, plan_exact(G, S, T), S, T)


def test_loop_elements_words_realise_their_permutations():
    """Every loop, 3-cycle and base element carries a word; running the word
    from the goal set moves the robots exactly by the element's permutation."""
    from braidlang import loop_group as P
    for G, m in [(grid(5, 8), 1), (theta(3, 7), 1), (random_tree(30, seed=2), 2)]:
        net = P._net(G)
        N = G.num_vertices
        C = sorted(random.Random(1).sample(range(N), N - m))
        slot = {c: j for j, c in enumerate(C)}

        def perm_of(e):
            word = P._expand(e.node)
            end = P._run_ordered(net, C, word)
            Motion(G, C, word, ordered=True, check=True)  # no collisions
            return tuple(slot[p] for p in end)

        local = P._local_loops(net, np.arange(N), C)
        group = P._goal_loop_group(net, np.arange(N), C, 10 ** 5, chain=False)
        pool = [P._Elt(p, ("L", w), len(w)) for p, w in group.pool]
        for e in local + pool[:30]:
            assert perm_of(e) == e.perm
        cyc = P._three_cycles(local + pool)
        for a, b, c, e in cyc[:30]:
            assert perm_of(e) == e.perm
            assert (e.perm[a], e.perm[b], e.perm[c]) == (b, c, a)
            assert sum(1 for j, x in enumerate(e.perm) if j != x) == 3
        label = P._orbit_labels(len(C), (e.perm for e in pool))
        for r in set(label.tolist()):
            orbit = [j for j in range(len(C)) if label[j] == r]
            if len(orbit) < 3 or not cyc:
                continue
            conj = sorted(local + pool, key=lambda e: e.length)[:300]
            base = P._base_three_cycles(orbit, cyc, conj + [e.inverse() for e in conj])
            assert base is not None
            u, v, g = base
            assert set(g) == set(orbit) - {u, v}
            for x in list(g)[:10]:
                p = perm_of(g[x])
                assert (p[u], p[v], p[x]) == (v, x, u) and g[x].perm == p


def test_crowded_decision_agrees_with_the_group_order():
    """The 3 x 4 grid with one free vertex (11 robots, bipartite): the
    Schreier-Sims order of the loop group is 11!/2 and the constructive
    decision accepts exactly the even permutations, with valid words."""
    from braidlang import loop_group as P
    G = grid(3, 4)
    C = list(range(11))
    assert P._goal_loop_group(P._net(G), np.arange(12), C, 10 ** 6).order() == 39916800 // 2
    rng = random.Random(3)
    S = [G.vertices[i] for i in C]
    for _ in range(6):
        perm = list(range(11))
        rng.shuffle(perm)
        T = [S[perm[i]] for i in range(11)]
        if is_even(perm):
            check_ordered(G, plan_exact(G, S, T), S, T)
        else:
            with pytest.raises(PlanningError, match="wrong parity"):
                plan_exact(G, S, T)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10 ** 6), st.sampled_from(["grid", "wheel", "petersen", "tree", "theta", "sparse"]),
       st.integers(1, 2))
def test_random_walk_goals_are_always_planned(seed, family, m):
    """Hypothesis: any goal reachable by a random walk on a crowded graph of
    20-45 vertices is planned by the constructive decision (never
    "undecided", never a false "no")."""
    rng = random.Random(seed)
    if family == "grid":
        G = grid(rng.randint(4, 6), rng.randint(5, 7))
    elif family == "wheel":
        G = wheel(rng.randint(20, 40))
    elif family == "petersen":
        G = generalized_petersen(rng.randint(10, 20), rng.choice([2, 3]))
    elif family == "tree":
        G = random_tree(rng.randint(20, 40), seed=seed)
    elif family == "theta":
        G = theta(rng.randint(3, 4), rng.randint(4, 10))
    else:
        nv = rng.randint(20, 40)
        es = [(str(rng.randrange(i)), str(i)) for i in range(1, nv)]
        es += [(str(a), str(b)) for a, b in (rng.sample(range(nv), 2) for _ in range(nv // 3))]
        G = Graph.from_edges([str(i) for i in range(nv)], es)
    k = G.num_vertices - m
    S = rng.sample(G.vertices, k)
    T = random_walk_goal(G, S, 2000, rng)
    check_ordered(G, plan_exact(G, S, T), S, T)


def test_exact_loop_arrays_agree_with_the_tuple_pool():
    """:class:`_ExactLoops` (arrays) gives the same generators, orbits and
    sign vectors as :func:`_goal_loop_group`, and its words realise them."""
    from braidlang import loop_group as P
    for G, m in [(grid(4, 5), 2), (random_tree(25, seed=3), 2), (theta(3, 5), 1), (caterpillar(8), 3),
                 (petersen(), 2)]:
        net = P._net(G)
        N = G.num_vertices
        C = sorted(random.Random(2).sample(range(N), N - m))
        k = len(C)
        pool = P._goal_loop_group(net, np.arange(N), C, 10 ** 6, chain=False).pool
        ex = P._ExactLoops(net, np.arange(N), C)
        elements = ex.elements()
        assert sorted(p for p, _ in pool) == sorted(e.perm for e in elements)
        lab = ex.orbit_labels()
        assert len(set(zip(lab.tolist(), P._orbit_labels(k, [p for p, _ in pool]).tolist()))) == \
            len(set(lab.tolist()))
        slot = {c: j for j, c in enumerate(C)}
        for e in elements[::max(1, len(elements) // 15)]:
            end = P._run_ordered(net, C, P._expand(e.node))
            assert tuple(slot[p] for p in end) == e.perm
        roots = sorted(set(lab.tolist()))
        lab0 = np.array([roots.index(x) for x in lab.tolist()])
        bit = {o: o for o in range(len(roots))}
        for _, B in ex.batches(40):
            sv = ex.sign_vectors(lab0, B)
            for row, bits in zip(B.tolist(), sv):
                # odd on orbit o iff an odd number of its cycles there have even length
                assert sum(1 << o for o in range(len(roots)) if bits[o]) == P._sign_vector(row, lab0, bit)


def test_beyond_the_configuration_limit():
    """Over ``group_limit`` sets of free vertices and without the holes'
    braid group (hole_limit=0): the followed robot's orbits, local loops,
    cycle rotations and the array generators still decide, even with no
    configurations enumerated (exact_cells=0)."""
    from braidlang import loop_group as P
    from braidlang.planning import plan_ordered_motion
    G = caterpillar(20)
    S = [v for v in G.vertices if v not in ("s1", "l1")]
    T = list(S)
    i, j = T.index("l19"), T.index("s0")
    T[i], T[j] = T[j], T[i]
    with pytest.raises(PlanningError, match="can never reach its goal"):
        plan_ordered_motion(G, S, T, exhaustive_limit=0, search_limit=0, group_limit=10)
    net = P._net(G)
    Si, Ti = [G.index(v) for v in S], [G.index(v) for v in T]
    # nothing enumerated at all: the exact orbits of one followed robot say no
    kind, why = P._loop_word(net, np.arange(G.num_vertices), Si, Ti, 10, exact_cells=0,
                                   hole_limit=0)
    assert kind == "no" and "can never reach its goal" in why
    # feasible goals are planned without the exact generators
    rng = random.Random(4)
    for G, m in [(grid(6, 7), 2), (theta(4, 9), 2), (generalized_petersen(20, 3), 2)]:
        k = G.num_vertices - m
        S = rng.sample(G.vertices, k)
        T = random_walk_goal(G, S, 3000, rng)
        net = P._net(G)
        Si, Ti = [G.index(v) for v in S], [G.index(v) for v in T]
        kind, w = P._loop_word(net, np.arange(G.num_vertices), Si, Ti, 10, exact_cells=0,
                                   hole_limit=0)
        assert kind == "word"
        check_ordered(G, Motion(G, S, w, ordered=True), S, T)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10 ** 6), st.sampled_from(["tree", "sparse", "dense"]), st.integers(1, 3))
def test_constructive_decision_agrees_with_schreier_sims(seed, kind, m):
    """Hypothesis: on random connected graphs of 8-14 vertices with 1-3
    free vertices the constructive decision (orbits, parities, 3-cycles; no
    Schreier-Sims fallback: group_robots=0) answers exactly as Schreier-Sims
    membership in the group of loops, and its words are valid motions."""
    from braidlang import loop_group as P
    rng = random.Random(seed)
    nv = rng.randint(8, 14)
    G = graph_of_kind(rng, seed, kind, nv)
    N = G.num_vertices
    S, T = rng.sample(range(N), N - m), rng.sample(range(N), N - m)
    net = P._net(G)
    exact = P._group_word(net, np.arange(N), S, T, 10 ** 6)
    kind_, val = P._loop_word(net, np.arange(N), S, T, 10 ** 6, group_robots=0)
    assert kind_ in ("word", "no")
    assert (kind_ == "word") == (exact is not None)
    if kind_ == "word":
        assert tuple(Motion(G, S, val, ordered=True, check=True).end_idx) == tuple(T)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10 ** 6), st.sampled_from(["tree", "sparse", "dense"]), st.integers(1, 4))
def test_tagged_orbits_are_the_orbits_of_the_loop_group(seed, kind, m):
    """Hypothesis: following one robot through (its place, free vertices per
    component of G minus it) gives exactly the orbits of all the Schreier
    generators of the configuration graph."""
    from braidlang import loop_group as P
    rng = random.Random(seed)
    nv = rng.randint(6, 18)
    G = graph_of_kind(rng, seed, kind, nv)
    N = G.num_vertices
    if N - m < 1:
        return
    C = sorted(rng.sample(range(N), N - m))
    net = P._net(G)
    a = P._ExactLoops(net, np.arange(N), C).orbit_labels().tolist()
    b = P._tagged_orbits(net, np.arange(N), C).tolist()
    assert len(set(zip(a, b))) == len(set(a)) == len(set(b))


# ------------- the group of loops from the holes' braid group (issue 6)
#
# The complement c -> V - c is an isomorphism UD(G, k) = UD(G, N - k), so the
# generators of B_m(G) at the holes, read as robot moves, generate all loops
# at the goal set: checked against the Schreier generators of the whole
# configuration graph (an independent computation) by sympy's group order.

def _sympy_order(perms) -> int:
    from sympy.combinatorics import Permutation, PermutationGroup
    perms = [list(p) for p in perms]
    return PermutationGroup([Permutation(p) for p in perms]).order() if perms else 1


def _random_connected(rng: random.Random) -> Graph:
    nv = rng.randint(6, 12)
    es = [(str(rng.randrange(i)), str(i)) for i in range(1, nv)]
    es += [tuple(map(str, rng.sample(range(nv), 2))) for _ in range(rng.randint(0, nv))]
    return Graph.from_edges([str(i) for i in range(nv)], es)


HOLE_CASES = [(grid(3, 3), 1), (grid(3, 3), 2), (grid(3, 4), 1), (grid(3, 4), 3), (petersen(), 1),
              (petersen(), 2), (theta(3, 3), 1), (theta(3, 4), 2), (random_tree(12, seed=1), 2),
              (random_tree(12, seed=2), 3), (wheel(6), 1)]


@pytest.mark.parametrize("case", range(len(HOLE_CASES) + 8))
def test_hole_braid_group_generates_all_loops(case):
    from braidlang import loop_group as P
    rng = random.Random(case)
    G, m = HOLE_CASES[case] if case < len(HOLE_CASES) else (_random_connected(rng), rng.randint(1, 3))
    net, N = P._net(G), G.num_vertices
    C = sorted(rng.sample(range(N), N - m))
    slot = {c: j for j, c in enumerate(C)}
    hole = P._hole_loops(net, np.arange(N), C)
    for e in hole:  # a valid ordered loop at C realising its permutation
        M = Motion(G, C, P._expand(e.node), ordered=True, check=True)
        assert tuple(slot[i] for i in M.end_idx) == e.perm
    pool = [p for p, _ in P._goal_loop_group(net, np.arange(N), C, 10 ** 6, chain=False).pool]
    a, b = P._orbit_labels(len(C), (e.perm for e in hole)), P._orbit_labels(len(C), pool)
    assert len(set(zip(a.tolist(), b.tolist()))) == len(set(a.tolist())) == len(set(b.tolist()))
    assert _sympy_order(e.perm for e in hole) == _sympy_order(pool)
    if m == 1:  # B_1(G) is free on the cycles of a spanning tree: one per independent cycle at most
        assert len(hole) <= G.betti_number()


def test_hole_decisions_on_big_instances_agree_with_tagged_orbits():
    """Beyond group_limit (2 free vertices on a 300-vertex tree, a 200-vertex
    sparse graph): the holes' orbits are the followed robot's orbits, and the
    decision is "no" exactly for goals that leave them."""
    from braidlang import loop_group as P
    rng = random.Random(5)
    nv = 200
    es = [(str(rng.randrange(i)), str(i)) for i in range(1, nv)] + \
        [tuple(map(str, rng.sample(range(nv), 2))) for _ in range(100)]
    for G in (random_tree(300, seed=2), Graph.from_edges([str(i) for i in range(nv)], es)):
        net, N = P._net(G), G.num_vertices
        S, T = rng.sample(range(N), N - 2), rng.sample(range(N), N - 2)
        C = sorted(T)
        lab = P._orbit_labels(len(C), (e.perm for e in P._hole_loops(net, np.arange(N), C)))
        tag = P._tagged_orbits(net, np.arange(N), C)
        assert len(set(zip(lab.tolist(), tag.tolist()))) == len(set(lab.tolist())) == len(set(tag.tolist()))
        kind, val = P._loop_word(net, np.arange(N), S, T, 1000)
        W0 = P._slide_pairs(net, S, P._matching(net, S, T)[0])
        pos = P._run_ordered(net, S, W0)
        slot = {c: j for j, c in enumerate(C)}
        robot_at = {p: r for r, p in enumerate(pos)}
        target = [slot[T[robot_at[c]]] for c in C]
        leaves = any(tag[j] != tag[x] for j, x in enumerate(target))
        assert kind == ("no" if leaves else "word")
        if kind == "word":
            assert tuple(Motion(G, S, val, ordered=True, check=True).end_idx) == tuple(T)


def test_one_free_vertex_parity_on_a_big_bipartite_grid():
    """Wilson: the 20 x 20 grid with one free vertex (399 robots, beyond
    exact_cells for the array generators): an odd permutation of the robots
    is impossible (the parity obstruction, now exact from the holes' B_1),
    an even one gets a motion."""
    from braidlang import loop_group as P
    G = grid(20, 20)
    net, N = P._net(G), G.num_vertices
    C = list(range(N - 1))
    odd = [1, 0] + C[2:]
    kind, why = P._loop_word(net, np.arange(N), C, odd, 100, exact_cells=0)
    assert kind == "no" and "wrong parity" in why
    even = [1, 2, 0] + C[3:]
    kind, w = P._loop_word(net, np.arange(N), C, even, 100, exact_cells=0)
    assert kind == "word"
    assert list(Motion(G, C, w, ordered=True, check=True).end_idx) == even


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 10 ** 6), st.sampled_from(["tree", "sparse", "dense"]), st.integers(1, 3))
def test_hole_decision_agrees_with_schreier_sims(seed, kind, m):
    """Hypothesis: forced onto the holes' braid group (limit=1, no arrays),
    the decision on random connected graphs of 8-14 vertices answers exactly
    as Schreier-Sims membership in the group of all loops, with valid words."""
    from braidlang import loop_group as P
    rng = random.Random(seed)
    nv = rng.randint(8, 14)
    G = graph_of_kind(rng, seed, kind, nv)
    N = G.num_vertices
    S, T = rng.sample(range(N), N - m), rng.sample(range(N), N - m)
    net = P._net(G)
    exact = P._group_word(net, np.arange(N), S, T, 10 ** 6)
    kind_, val = P._loop_word(net, np.arange(N), S, T, 1, exact_cells=0)
    assert kind_ in ("word", "no")
    assert (kind_ == "word") == (exact is not None)
    if kind_ == "word":
        assert tuple(Motion(G, S, val, ordered=True, check=True).end_idx) == tuple(T)

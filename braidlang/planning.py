"""Collision-free motion planning for robots on a graph (MATH.md section 5).

The model is the discrete one: robots stand at distinct vertices and one step
moves one robot along one edge to a free vertex (no subdivision needed).

* ``method="optimal"`` (default): the fewest total moves.  It equals the
  minimum-cost perfect matching of graph distances between start and goal
  positions (a lower bound, since each robot walks from a start to a goal), and
  it is attained: for each matched pair (s, t) take a shortest path and slide
  the robots on it, the one nearest t first; each pair costs exactly d(s, t).
* ``method="kurlin"``: the paper's ``alg:MotionPlanningUnordered``.  Each round
  takes an extreme position y among the live start and goal positions (found
  for all positions at once from one DFS, see :mod:`braidlang.blockcut`),
  moves the nearest robot of the other side to it, deletes y and keeps the
  component that still holds positions.  Rounds at a start position are planned
  in the reversed problem and appended reversed.  O(l log l) a round.
* ``ordered=True``: robot i goes from ``start[i]`` to ``goal[i]``; see
  :func:`plan_ordered_motion`.

>>> from braidlang.families import grid
>>> G = grid(2, 3)
>>> m = plan_motion(G, ["1,1", "1,2"], ["2,2", "2,3"])
>>> len(m), m.end, min_total_moves(G, ["1,1", "1,2"], ["2,2", "2,3"])
(4, ('2,2', '2,3'), 4)
>>> len(plan_motion(G, ["1,1", "1,2"], ["2,2", "2,3"], method="kurlin")) >= 4
True
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np
import scipy.sparse as sp
from scipy.optimize import linear_sum_assignment
from scipy.sparse.csgraph import (breadth_first_order, connected_components, dijkstra,
                                  maximum_bipartite_matching, shortest_path)

from .blockcut import _adjacency_from_arrays, extreme_in_component, extreme_mask, mask_adjacency
from .english import counted
from .graph import Graph, GraphError, require_graph
from .motion import Motion
from .progress import progress, track

__all__ = ["PlanningError", "PlanStats", "plan_motion", "plan_with_stats", "min_total_moves",
           "extreme_positions", "plan_ordered_motion", "ordered_lower_bound"]


class PlanningError(ValueError):
    """No motion exists (or the input is malformed); the message says why."""


@dataclass(frozen=True)
class PlanStats:
    """Figures of one plan: ``moves`` = ``len(motion)``; ``lower_bound`` is
    :func:`min_total_moves` (unordered) or the sum of d(start[i], goal[i])
    (ordered)."""

    method: str
    ordered: bool
    robots: int
    moves: int
    lower_bound: int
    seconds: float

    @property
    def ratio(self) -> float:
        return self.moves / self.lower_bound if self.lower_bound else 1.0


# --------------------------------------------------------------------------
# array view of a graph


class _Net:
    """A graph as arrays: the simple symmetric adjacency (distances and vertex
    cuts only depend on it), component labels, and a letter for each ordered
    pair of adjacent vertices."""

    def __init__(self, graph: Graph):
        self.graph = graph
        N = self.N = graph.num_vertices
        ends = np.asarray(graph.ends, dtype=np.int64).reshape(-1, 2)
        self.u, self.v = ends[:, 0].copy(), ends[:, 1].copy()
        self.A = _adjacency_from_arrays(N, self.u, self.v)
        self.ncomp, self.labels = connected_components(self.A, directed=False)
        self.rows = np.repeat(np.arange(N), np.diff(self.A.indptr))  # row of each entry of A
        letters: dict[int, int] = {}
        for k, (a, b) in enumerate(graph.ends):
            if a != b:
                letters.setdefault(a * N + b, k + 1)
                letters.setdefault(b * N + a, -(k + 1))
        self.letters = letters

    def path_letters(self, path: Sequence[int]) -> list[int]:
        N, L = self.N, self.letters
        return [L[a * N + b] for a, b in zip(path, path[1:])]


_NETS: dict[int, tuple[Graph, _Net]] = {}


def _net(graph: Graph) -> _Net:
    hit = _NETS.get(id(graph))
    if hit is not None and hit[0] is graph:
        return hit[1]
    net = _Net(graph)
    if len(_NETS) >= 8:
        _NETS.pop(next(iter(_NETS)))
    _NETS[id(graph)] = (graph, net)
    return net


def _indices(graph: Graph, config: Iterable, what: str) -> list[int]:
    out = []
    for v in config:
        try:
            out.append(graph.index(v))
        except GraphError:
            hint = ""
            if isinstance(v, int) and not isinstance(v, bool) and str(v) in graph:
                # Graph.from_edges([1, 2, 3], ...) names its vertices "1", "2", "3"
                hint = (f" (an integer is a vertex index, 0..{graph.num_vertices - 1}; "
                        f"the vertex named {str(v)!r} is {str(v)!r} as a string)")
            raise PlanningError(f"unknown vertex {v!r} in the {what} configuration{hint}") from None
    seen: set[int] = set()
    for i in out:
        if i in seen:
            raise PlanningError(f"repeated vertex {graph.name(i)!r} in the {what} configuration: "
                                "two robots cannot stand at one vertex")
        seen.add(i)
    return out


def _check_problem(graph: Graph, start: Iterable, goal: Iterable) -> tuple[_Net, list[int], list[int]]:
    require_graph(graph, "motion planning")
    start, goal = _config_list(start, "start"), _config_list(goal, "goal")
    if len(start) != len(goal):
        raise PlanningError(f"{counted(len(start), 'robot')} at the start but {len(goal)} at the goal")
    if len(start) > graph.num_vertices:
        raise PlanningError(f"too many robots: {counted(len(start), 'robot')} but the graph has only "
                            f"{counted(graph.num_vertices, 'vertex', 'vertices')}")
    S = _indices(graph, start, "start")
    T = _indices(graph, goal, "goal")
    net = _net(graph)
    if net.ncomp > 1:
        cs = np.bincount(net.labels[S], minlength=net.ncomp) if S else np.zeros(net.ncomp, int)
        ct = np.bincount(net.labels[T], minlength=net.ncomp) if T else np.zeros(net.ncomp, int)
        bad = np.flatnonzero(cs != ct)
        if len(bad):
            c = int(bad[0])
            v = graph.name(int(np.flatnonzero(net.labels == c)[0]))
            raise PlanningError(f"robots per component differ: the component of {v!r} holds "
                                f"{counted(int(cs[c]), 'robot')} at the start but {ct[c]} at the goal")
    return net, S, T


def _config_list(config, what: str) -> list:
    """A configuration given as any iterable of vertices, as a list (a string
    is refused: ``"12"`` would be the robots at ``"1"`` and ``"2"``)."""
    if isinstance(config, (str, bytes)):
        raise PlanningError(f"the {what} configuration must be a list of vertices, not the string "
                            f"{config!r} (one robot there: [{config!r}])")
    try:
        return list(config)
    except TypeError:
        raise PlanningError(f"the {what} configuration must be a list of vertices, "
                            f"not {config!r}") from None


# --------------------------------------------------------------------------
# the optimal planner


def _bfs(A: sp.csr_matrix, s: int) -> tuple[np.ndarray, np.ndarray]:
    """Distances (inf if unreachable) and BFS predecessors from ``s``.

    scipy's ``breadth_first_order`` is about 5x faster than its unweighted
    ``shortest_path`` on grids but gives no distances; in BFS order the parents'
    places never decrease, so the levels are found by one binary search each.
    Deep graphs (long paths) would need too many levels: there ``shortest_path``
    is faster."""
    order, pred = breadth_first_order(A, s, directed=True, return_predecessors=True)
    V = len(order)
    N = A.shape[0]
    pos = np.empty(N, dtype=np.int64)
    pos[order] = np.arange(V)
    pp = np.empty(V, dtype=np.int64)
    pp[0] = -1
    pp[1:] = pos[pred[order[1:]]]
    bounds = [0, 1]
    while bounds[-1] < V:
        if len(bounds) > 2000:  # each level costs ~3 us, shortest_path ~7 ms on 10^5 edges
            return shortest_path(A, directed=True, unweighted=True, indices=s), pred
        bounds.append(int(np.searchsorted(pp, bounds[-1], "left")))
    dist = np.full(N, np.inf)
    dist[order] = np.repeat(np.arange(len(bounds) - 1), np.diff(bounds))
    return dist, pred


def _bfs_to(A: sp.csr_matrix, s: int, targets: np.ndarray,
            with_pred: bool = False) -> np.ndarray | tuple[np.ndarray, np.ndarray]:
    """Distances from ``s`` to ``targets`` (inf if unreachable).  On shallow
    BFS trees (random trees and sparse graphs) walking all the targets' parent
    chains at once is 10x cheaper than the full level computation of
    :func:`_bfs`, whose scatter and gathers over all N vertices dominate.
    With ``with_pred`` the BFS predecessors are returned too."""
    order, pred = breadth_first_order(A, s, directed=True, return_predecessors=True)
    cur = targets.astype(np.int32)
    d = np.zeros(len(cur))
    live = np.flatnonzero(cur != s)
    d[pred[cur] < 0] = np.inf
    d[cur == s] = 0
    live = live[np.isfinite(d[live])]
    steps = 0
    while len(live):
        if steps >= 64:
            d = _bfs(A, s)[0][targets]
            break
        cur[live] = pred[cur[live]]
        d[live] += 1
        live = live[cur[live] != s]
        steps += 1
    return (d, pred) if with_pred else d


def _matching(net: _Net, S: Sequence[int], T: Sequence[int], A: sp.csr_matrix | None = None,
              labels: np.ndarray | None = None) -> tuple[list[tuple[int, int, int]], int]:
    """A minimum-cost perfect matching of d(s, t) between the positions that are
    only starts and those that are only goals (a position in both is matched to
    itself: by the triangle inequality this loses nothing).  Returns the pairs
    (s, t, d(s, t)) and the cost."""
    Sset, Tset = set(S), set(T)
    S1 = [s for s in S if s not in Tset]
    T1 = [t for t in T if t not in Sset]
    if not S1:
        return [], 0
    A = net.A if A is None else A
    lab = net.labels if labels is None else labels
    pairs: list[tuple[int, int, int]] = []
    cost = 0
    with progress("distances", total=len(S1)) as bar:  # stderr, terminals only
        for c in sorted(set(int(lab[s]) for s in S1)):
            Sc = [s for s in S1 if lab[s] == c]
            Tc = np.asarray([t for t in T1 if lab[t] == c])
            D = np.empty((len(Sc), len(Tc)))
            for i, s in enumerate(Sc):
                D[i] = _bfs_to(A, s, Tc)
                bar.advance()
            rows, cols = linear_sum_assignment(D)
            cost += int(D[rows, cols].sum())
            pairs += [(Sc[i], int(Tc[j]), int(D[i, j])) for i, j in zip(rows, cols)]
    return pairs, cost


def _slide_pairs(net: _Net, S: Sequence[int], pairs: Sequence[tuple[int, int, int]],
                 A: sp.csr_matrix | None = None) -> list[int]:
    """Letters moving the robots from S so that each pair's s is vacated and t
    filled, along shortest paths, d(s, t) moves per pair."""
    A = net.A if A is None else A
    occ = set(S)
    word: list[int] = []
    for s, t, d in track(pairs, "sliding robots"):
        # a search bounded by d(s, t) visits a small ball, not the whole graph
        _, p = dijkstra(A, directed=True, indices=s, limit=d + 0.5, unweighted=True,
                        return_predecessors=True)
        path = [t]
        while path[-1] != s:
            path.append(int(p[path[-1]]))
        path.reverse()
        word += _slide(net, occ, path)
    return word


def _slide(net: _Net, occ: set[int], path: list[int]) -> list[int]:
    """Letters sliding the robots on ``path`` (occupied start, free end) one
    place on each towards the end, the robot nearest the end first; ``occ`` is
    updated: the start is vacated and the end filled."""
    held = [i for i, x in enumerate(path[:-1]) if x in occ]
    stops = held + [len(path) - 1]
    word: list[int] = []
    for j in range(len(held) - 1, -1, -1):
        word += net.path_letters(path[stops[j]:stops[j + 1] + 1])
    occ.discard(path[0])
    occ.add(path[-1])
    return word


def min_total_moves(G: Graph, start: Iterable, goal: Iterable) -> int:
    """The fewest moves of any motion from ``start`` to ``goal`` (unordered
    robots, one robot one edge per step): the minimum-cost perfect matching of
    graph distances.

    >>> from braidlang.families import path_graph
    >>> min_total_moves(path_graph(4), ["1", "2"], ["4", "5"])
    6
    """
    net, S, T = _check_problem(G, start, goal)
    return _matching(net, S, T)[1]


# --------------------------------------------------------------------------
# the paper's planner


def _kurlin_word(net: _Net, S: Sequence[int], T: Sequence[int]) -> list[int]:
    """The paper's planner, one component of the graph after another (robots in
    different components never meet, so their plans just concatenate)."""
    prefix: list[int] = []
    suffix: list[int] = []  # the reversed problem's motion, starting from T
    lab = net.labels
    for c in sorted(set(int(lab[s]) for s in S)):
        Ac = {x for x in S if lab[x] == c}
        Bc = {x for x in T if lab[x] == c}
        pre, suf = _kurlin_component(net, Ac, Bc, lab == c)
        prefix += pre
        suffix += suf
    return prefix + [-x for x in reversed(suffix)]


def _kurlin_component(net: _Net, A: set[int], B: set[int],
                      alive: np.ndarray) -> tuple[list[int], list[int]]:
    """Rounds of ``alg:MotionPlanningUnordered`` on one component: robots at A
    (forward letters) and robots at B (the reversed problem's letters).  Each
    round takes, among the extreme live positions, the one whose nearest robot
    of the other side is closest (the paper allows any; this keeps plans short)."""
    N = net.N
    prefix: list[int] = []
    suffix: list[int] = []
    alive = alive.copy()
    is_pos = np.zeros(N + 2, dtype=bool)
    inA = np.zeros(N, dtype=bool)
    inB = np.zeros(N, dtype=bool)
    inA[list(A)] = True
    inB[list(B)] = True
    with progress("planning rounds", total=len(A)) as bar:  # one round a robot
        while A:
            # the live graph, plus virtual sources N -> A and N+1 -> B (edges out
            # of them only, so the DFS from a real vertex never meets them)
            keep = alive[net.u] & alive[net.v] & (net.u != net.v)
            u, v = net.u[keep], net.v[keep]
            a, b = np.flatnonzero(inA), np.flatnonzero(inB)
            rows = np.concatenate([u, v, np.full(len(a), N), np.full(len(b), N + 1)])
            cols = np.concatenate([v, u, a, b])
            M = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(N + 2, N + 2))
            is_pos[:N] = inA | inB
            root = int(a[0])
            order, ext = extreme_in_component(M, root, is_pos)
            # keep only the component that still holds positions
            alive[:] = False
            alive[order] = True
            cand = order[ext]
            (dA, pA), (dB, pB) = _bfs_to(M, N, cand, True), _bfs_to(M, N + 1, cand, True)
            pred = (pA, pB)
            both = inA[cand] & inB[cand]
            # distances from the virtual sources are one more than from the robots
            cost = np.where(both, 0, np.where(inB[cand], dA, dB))
            y = int(cand[int(np.argmin(cost))])
            if inA[y] and inB[y]:  # a robot already stands at this goal
                A.discard(y)
                B.discard(y)
                inA[y] = inB[y] = False
            else:
                side = 0 if inB[y] else 1  # 0: a robot of A comes to goal y
                p = pred[side]
                path = [y]
                while p[path[-1]] != N + side:
                    path.append(int(p[path[-1]]))
                x = path[-1]
                path.reverse()  # x ... y, free of the mover's side inside
                letters = net.path_letters(path)
                if side == 0:
                    prefix += letters
                    A.discard(x)
                    B.discard(y)
                    inA[x] = inB[y] = False
                else:
                    suffix += letters
                    B.discard(x)
                    A.discard(y)
                    inB[x] = inA[y] = False
            alive[y] = False
            bar.advance()
    return prefix, suffix


# --------------------------------------------------------------------------
# public API


def extreme_positions(G: Graph, positions: Iterable) -> list:
    """The extreme positions among ``positions`` (distinct vertices): those p
    for which all the other positions lie in one component of G - p.  Names
    are returned as given (names or indices).

    >>> from braidlang.families import path_graph, cycle
    >>> extreme_positions(path_graph(4), ["1", "3", "5"])
    ['1', '5']
    >>> extreme_positions(cycle(5), ["1", "3", "4"])
    ['1', '3', '4']
    """
    positions = _config_list(positions, "given")
    idx = _indices(G, positions, "given")
    mask = extreme_mask(_net(G).A, idx)
    return [p for p, e in zip(positions, mask) if e]


def plan_motion(G: Graph, start: Iterable, goal: Iterable, method: str = "optimal",
                ordered: bool = False) -> Motion:
    """A collision-free motion from ``start`` to ``goal`` (lists of vertex names
    or indices).  ``method`` is ``"optimal"`` (fewest moves) or ``"kurlin"``
    (the paper's planner); with ``ordered=True`` robot i ends at ``goal[i]``.
    Raises :class:`PlanningError` when no motion exists.

    >>> from braidlang.families import star
    >>> plan_motion(star(3), ["1", "2"], ["2", "1"], ordered=True).end
    ('2', '1')
    """
    if method not in ("optimal", "kurlin"):
        raise PlanningError(f"unknown planning method {method!r}: use 'optimal' or 'kurlin'")
    if ordered:
        return plan_ordered_motion(G, start, goal, method=method)
    net, S, T = _check_problem(G, start, goal)
    if method == "optimal":
        word = _slide_pairs(net, S, _matching(net, S, T)[0])
    else:
        word = _kurlin_word(net, S, T)
    # the planners are tested to produce valid motions; skip re-validation
    return Motion(G, S, word, check=False)


def plan_with_stats(G: Graph, start: Iterable, goal: Iterable, method: str = "optimal",
                    ordered: bool = False) -> tuple[Motion, PlanStats]:
    """``plan_motion`` and its :class:`PlanStats` (moves against the lower bound)."""
    # read once: an iterator given here would be empty for the bound and the count
    start, goal = _config_list(start, "start"), _config_list(goal, "goal")
    t0 = time.perf_counter()
    m = plan_motion(G, start, goal, method=method, ordered=ordered)
    secs = time.perf_counter() - t0
    lb = ordered_lower_bound(G, start, goal) if ordered else min_total_moves(G, start, goal)
    return m, PlanStats(method, ordered, len(start), len(m), lb, secs)


# --------------------------------------------------------------------------
# ordered robots


def ordered_lower_bound(G: Graph, start: Iterable, goal: Iterable) -> int:
    """The sum of d(start[i], goal[i]): no ordered motion has fewer moves.

    >>> from braidlang.families import path_graph
    >>> ordered_lower_bound(path_graph(3), ["1", "2"], ["3", "4"])
    4
    """
    return sum(_own_distances(G, start, goal))


def _own_distances(G: Graph, start: Iterable, goal: Iterable) -> list[int]:
    """d(start[i], goal[i]) for each robot i (ordered robots)."""
    net, S, T = _check_problem(G, start, goal)
    out = []
    for i, (s, t) in enumerate(zip(S, T)):
        d = _bfs(net.A, s)[0][t] if s != t else 0
        if not np.isfinite(d):
            raise PlanningError(f"robot {i + 1} cannot reach {G.name(t)!r}: "
                                "it lies in another component")
        out.append(int(d))
    return out


def makespan_lower_bound(G: Graph, start: Iterable, goal: Iterable, ordered: bool = False) -> int:
    """No motion from ``start`` to ``goal`` runs in fewer rounds of simultaneous
    moves (:mod:`braidlang.schedule`) than this: each robot moves at most one
    edge a round, so some robot needs as many rounds as its distance to the goal
    it takes.  Ordered: the largest ``d(start[i], goal[i])``; unordered: the
    smallest, over the ways of assigning the goals to the robots, of the largest
    distance (a bottleneck matching; a robot already on a goal vertex may still
    be better sent elsewhere, so no position is matched to itself in advance).

    >>> from braidlang.families import path_graph
    >>> makespan_lower_bound(path_graph(6), ["1", "2"], ["5", "6"])
    4
    >>> makespan_lower_bound(path_graph(3), ["1", "2"], ["2", "3"], ordered=True)
    1
    """
    if ordered:
        return max(_own_distances(G, start, goal), default=0)
    net, S, T = _check_problem(G, start, goal)
    worst = 0
    for c in sorted(set(int(net.labels[s]) for s in S)):
        Sc = [s for s in S if net.labels[s] == c]
        Tc = np.asarray([t for t in T if net.labels[t] == c])
        D = np.array([_bfs_to(net.A, s, Tc) for s in Sc])
        # the least threshold with a perfect matching among pairs within it
        values = np.unique(D)
        lo, hi = 0, len(values) - 1
        while lo < hi:
            mid = (lo + hi) // 2
            full = maximum_bipartite_matching(sp.csr_matrix(D <= values[mid]), perm_type="column")
            if (full >= 0).all():
                hi = mid
            else:
                lo = mid + 1
        worst = max(worst, int(values[lo]))
    return worst


def plan_ordered_motion(G: Graph, start: Iterable, goal: Iterable, method: str = "optimal", *,
                        exhaustive_limit: int = 20000, search_limit: int = 300000,
                        group_limit: int = 20000, group_robots: int = 32) -> Motion:
    """An ordered motion: robot i goes from ``start[i]`` to ``goal[i]``.

    Each component of G is planned on its own (the simple graph under it: loops
    and multiple edges never help robots pass).

    * Every vertex occupied: nothing moves.
    * A path: robots keep their linear order, so the order must agree; then
      any unordered plan puts every robot at its own goal.
    * A cycle: robots keep their cyclic order; if it agrees, robots are lifted
      to the line (the universal cover), the winding with the fewest moves is
      chosen and robots step towards their lifted goals (one can always move,
      as long as a vertex is free), sum |displacement| moves.
    * Otherwise (an essential vertex, degree >= 3, exists): if the ordered
      configuration space has at most ``exhaustive_limit`` states, a
      bidirectional BFS in it gives the fewest moves, or an exact "no" when
      crowding forbids the permutation (3 robots on the unsubdivided triod).
      Else two stages.  First an unordered motion to the goal set: with
      ``method="optimal"`` each robot walks to its own goal as soon as that is
      free, around the other robots where it can (sliding them otherwise, which
      may displace them); with ``"kurlin"`` the paper's planner.  Then the
      remaining permutation is undone by transposition loops at the goal set:
      Q * swap * Q^-1, where Q clears a shortest path from the robot at x to a
      neighbour a of an essential vertex v (an unordered plan moves the robots
      on it and on v, w aside onto the nearest free vertices), walks it to a,
      and brings a second robot to a neighbour b; the swap exchanges the robots
      at a and b through v and a free neighbour w (6 moves), and Q^-1 puts
      everybody else back.  Loops at junctions near each robot come first; to
      join classes of robots that must still exchange, loops at one hub bring
      two chosen robots there.  Leaf by leaf along a spanning tree of these
      transpositions every robot reaches its goal.  If they do not suffice
      (crowded graphs), a BFS of at most min(20000, ``search_limit``) ordered
      states (optimal when it succeeds), then the constructive decision by
      the group of loops at the goal set
      (:func:`braidlang.loop_group._loop_word`): after an unordered plan the
      robots stand permuted, and the permutation must be a loop at the goal
      set.  Local loops Q * L * Q^-1 (Q gathers free vertices
      at a short cycle or an essential vertex, L moves the robots there) give
      3-cycles, transpositions and their orbits; a GF(2) combination fixes the
      parities, and the tokens are put in place one by one with 3-cycles
      (u v x) conjugated along the orbit.  If local loops do not realise the
      permutation and there are at most ``group_limit`` sets of free
      vertices, the generators of all loops (Schreier generators of the
      configuration graph) decide exactly: a robot outside its orbit or a
      parity vector outside the generators' span means no motion (the error
      names it), anything else is built the same way.  Schreier-Sims with
      Minkwitz words (at most ``group_robots`` robots) is only needed for
      orbits where no 3-cycle is found (exceptional groups such as Wilson's
      theta_0).  With one free vertex the loops are generated by the cycles
      of a spanning tree at it (B_1(G) = pi_1(G)), so orbits and parities are
      exact at any size (up to (E - V + 1) k = 5e7,
      :data:`braidlang.loop_group.CYCLE_CELLS`).  With more than
      ``group_limit`` sets of two or more free vertices the generators of the
      free vertices' own braid group B_m(G) (the engine; a hole crossing an
      edge is a robot crossing it the other way) still generate all loops at
      the goal set, so the decision stays exact up to 1.2e7 sets of free
      vertices on 2000 vertices (:data:`braidlang.loop_group.HOLE_LIMIT`).
      Beyond that the exact orbits of one followed robot (at any size; with
      two or more free vertices they are checked before the swap loops, so
      a robot that can never reach its goal is a quick "no") and loops
      joining the local loops' orbits into them (each step an unordered
      plan inside a component of G minus the robot's place) build the
      motion.  A motion found is always correct; the answer can still be
      "undecided" where the loops found do not build a permutation that the
      orbits allow (not seen) or with one free vertex beyond the cycle
      loops' cells (see :func:`braidlang.loop_group._loop_word` for exactly
      when), after a BFS of at most ``search_limit`` ordered states.

    ``ordered_lower_bound`` (the sum of d(start[i], goal[i])) is what the
    moves are measured against; only the exhaustive search is optimal.

    >>> from braidlang.families import path_graph, star
    >>> plan_ordered_motion(star(3), ["1", "2"], ["2", "1"]).end
    ('2', '1')
    >>> plan_ordered_motion(path_graph(3), ["1", "2"], ["2", "1"])
    Traceback (most recent call last):
    ...
    braidlang.planning.PlanningError: robots cannot pass each other on a path: robot 1 starts before robot 2 along the path but must end after it
    """
    if method not in ("optimal", "kurlin"):
        raise PlanningError(f"unknown planning method {method!r}: use 'optimal' or 'kurlin'")
    net, S, T = _check_problem(G, start, goal)
    lab = net.labels
    for i, (s, t) in enumerate(zip(S, T)):
        if lab[s] != lab[t]:
            raise PlanningError(f"robot {i + 1} cannot reach {G.name(t)!r} from {G.name(s)!r}: "
                                "they lie in different components")
    word: list[int] = []
    for c in sorted(set(int(lab[s]) for s in S)):
        R = [i for i, s in enumerate(S) if lab[s] == c]
        word += _ordered_component(net, c, R, [S[i] for i in R], [T[i] for i in R], method,
                                   exhaustive_limit, search_limit, group_limit, group_robots)
    return Motion(G, S, word, ordered=True, check=False)


def _ordered_component(net: _Net, c: int, R: list[int], S: list[int], T: list[int], method: str,
                       exhaustive_limit: int, search_limit: int, group_limit: int = 20000,
                       group_robots: int = 32) -> list[int]:
    if S == T:
        return []
    G = net.graph
    Vc = np.flatnonzero(net.labels == c)
    k, Nc = len(S), len(Vc)
    where = G.name(int(Vc[0]))
    if k == Nc:
        raise PlanningError(f"every vertex of the component of {where!r} holds a robot, so no robot "
                            "can move")
    deg = np.diff(net.A.indptr)[Vc]
    n_edges = int(deg.sum()) // 2
    path = deg.max() <= 2 and n_edges == Nc - 1
    if path or (deg.max() == 2 and deg.min() == 2 and n_edges == Nc):
        try:
            return (_path_word(net, R, S, T, Vc, method) if path else _cycle_word(net, R, S, T, Vc))
        except PlanningError as err:
            if int(np.count_nonzero(net.labels[net.u] == c)) == n_edges:
                raise
            # a loop or a multiple edge: the graph is no path (cycle), only what robots
            # stepping from vertex to vertex see of it; moving continuously they can pass
            shape = "path" if path else "cycle"
            raise PlanningError(f"{err} (the component of {where!r} is a {shape} once its loops and "
                                "multiple edges are dropped, and robots at vertices moving one edge "
                                "at a time never use them to pass; moving continuously along the "
                                f"edges they can: plan on {_subdivision_for(k)})") from None
    if _perm_count(Nc, k, exhaustive_limit) <= exhaustive_limit:
        found = _ordered_search(net, S, T, exhaustive_limit + 1)
        if found is None:
            raise PlanningError(_crowded_message(G, R, where, Nc, k))
        return found
    word = _unordered_word(net, S, T, method) if method == "kurlin" else _pairs_word(net, S, T)
    after = _run_ordered(net, S, word)
    followed = None  # the followed robot and its orbits, for _loop_word
    if 2 <= Nc - k <= 16:
        # crowded: the exact orbits first, a robot outside its orbit is a "no"
        # that the swap loops would spend long failing on (8000-vertex tree, 2
        # free: 139 s of swaps, 1 s of orbits); with room the swaps are quick
        # and the orbits' states many (1000 robots on a 50176-vertex grid:
        # 3.1 -> 8.7 s with the check)
        from .loop_group import _orbit_obstruction
        why, followed = _orbit_obstruction(net, Vc, after, T, R)
        if why:
            raise PlanningError(f"no motion exists in the component of {where!r}: {why}"
                                + _discrete_hint(G, where, k))
    # a swap needs two free vertices at a junction: with one, none exists
    # (and trying was most of a "no" on a 50 x 50 grid: 18 of 19 s)
    fix = _swap_correction(net, after, T) if Nc - k >= 2 else None
    if fix is not None:
        return _erase_loops(net, S, word + fix)
    # a small search first: optimal, and often enough when swaps fail
    # (states are k-tuples: fewer of them for many robots)
    found = _ordered_search(net, S, T, min(search_limit, 20000, max(1000, 400000 // k)))
    why = None
    if found == "undecided":
        from .loop_group import _loop_word  # loop_group builds on this module: imported here
        kind, val = _loop_word(net, Vc, S, T, group_limit, group_robots, R, followed=followed)
        if kind == "no":
            raise PlanningError(f"no motion exists in the component of {where!r}: {val}"
                                + _discrete_hint(G, where, k))
        if kind == "word":
            return _erase_loops(net, S, val)
        why = val
    if found == "undecided" and search_limit > 20000:
        # each state is a k-tuple: at most ~3 10^7 stored places
        found = _ordered_search(net, S, T, min(search_limit, max(20000, 3 * 10 ** 7 // k)))
    if found is None:
        raise PlanningError(_crowded_message(G, R, where, Nc, k))
    if found == "undecided":
        raise PlanningError(f"undecided: could not find an ordered motion in the component of {where!r} "
                            f"({k} robots on {Nc} vertices): {why}; and more than {search_limit} "
                            "configurations would have to be searched")
    return found


def _crowded_message(G: Graph, R: list[int], where: str, Nc: int, k: int) -> str:
    return (f"no motion exists: in the component of {where!r} ({k} robots on {Nc} vertices) the robots "
            "are too crowded to be permuted as required (exhaustive search of the ordered "
            "configuration space)" + _discrete_hint(G, where, k))


def _discrete_hint(G: Graph, where: str, k: int) -> str:
    """For a "no" that may be an artefact of the discrete model: where the
    component of ``where`` is not subdivided enough for k robots (MATH.md 2),
    robots moving continuously along its edges can do more (3 robots on the
    unsubdivided triod cannot exchange here, but can on the triod itself).

    >>> from braidlang.families import star
    >>> _discrete_hint(star(3), "1", 3)[:60]
    ' (robots at vertices moving one edge at a time; moving conti'
    >>> _discrete_hint(star(3).smallest_subdivision(3), "1", 3)
    ''
    """
    lab = G.component_labels()
    c = lab[G.index(where)]
    comp = G.subgraph([i for i in range(G.num_vertices) if lab[i] == c],
                      [j for j, (a, _) in enumerate(G.ends) if lab[a] == c])
    if comp.is_sufficiently_subdivided(k):
        return ""
    return (" (robots at vertices moving one edge at a time; moving continuously along the "
            f"edges they have more room: plan on {_subdivision_for(k)})")


def _subdivision_for(k: int) -> str:
    """How to name the subdivision to plan on, for Python and the language alike."""
    return f"G.smallest_subdivision({k}), SmallestSubdivision(G, {k}) in the language"


def _perm_count(N: int, k: int, cap: int) -> int:
    """N (N-1) ... (N-k+1), or cap + 1 as soon as it exceeds cap."""
    out = 1
    for i in range(k):
        out *= N - i
        if out > cap:
            return cap + 1
    return out


def _unordered_word(net: _Net, S: Sequence[int], T: Sequence[int], method: str) -> list[int]:
    if method == "kurlin":
        return _kurlin_word(net, S, T)
    return _slide_pairs(net, S, _matching(net, S, T)[0])


def _pairs_word(net: _Net, S: Sequence[int], T: Sequence[int]) -> list[int]:
    """An unordered motion from S to T moving each robot from S[i] to T[i] as
    soon as T[i] is free, along a shortest path around the other robots if
    there is one (else sliding the robots on a shortest path, which displaces
    them), so that most robots arrive at their own goals.  Cycles of robots that all wait for each other's
    places are left to the transposition loops."""
    occ = set(S)
    waiting = {t: s for s, t in zip(S, T) if s != t}  # goal -> the start that wants it
    ready = [t for t in waiting if t not in occ]
    word: list[int] = []
    free = np.ones(net.N, dtype=bool)
    free[list(occ)] = False
    while ready:
        t = ready.pop()
        s = waiting.pop(t)
        # around the other robots if it can, so that nobody is displaced
        free[s] = True
        path = _path_between(mask_adjacency(net.A, free, net.rows), s, t)
        if path is None:
            path = _path_between(net.A, s, t)
        word += _slide(net, occ, path)
        free[path] = True
        free[list(occ.intersection(path))] = False
        if s in waiting:
            ready.append(s)
    return word


def _erase_loops(net: _Net, S: Sequence[int], word: list[int]) -> list[int]:
    """The motion with every closed sub-motion cut out: whenever the robots
    stand (each robot at its place) as they stood earlier, the moves in
    between are dropped (loop erasure; it subsumes x x^-1 cancellation).  The
    group-theoretic words (conjugated 3-cycles, Schreier generators) revisit
    configurations often.  States are hashed (sum of A[robot] * B[vertex]
    mod 2^61 - 1, updated per move); the result is replayed and checked, and
    the motion is returned unchanged if a hash collision broke it.

    >>> from braidlang.families import star
    >>> net = _net(star(3))           # vertices 1, v, 2, 3; edges 1-v, v-2, v-3
    >>> _erase_loops(net, [0, 2], [1, 3, -3, -1, -2, 2])   # two round trips
    []
    >>> _erase_loops(net, [0, 2], [1, 3, -3, 3, -2, -1, -3, 2])   # a swap with a detour
    [1, 3, -2, -1, -3, 2]
    """
    if not word:
        return word
    import random
    P = (1 << 61) - 1
    rng = random.Random(len(word) * 1000003 + len(S))
    A = [rng.randrange(1, P) for _ in S]
    B = [rng.randrange(1, P) for _ in range(net.N)]
    movers: list[int] = []  # the robot each move moves
    end = _run_ordered(net, S, word, movers=movers)
    ends = net.graph.ends
    h = sum(A[i] * B[p] for i, p in enumerate(S)) % P
    kept: list[int] = []
    hashes = [h]
    index = {h: 0}
    for x, r in zip(word, movers):
        a, b = ends[abs(x) - 1]
        h = (h + A[r] * (B[b] - B[a]) * (1 if x > 0 else -1)) % P
        j = index.get(h)
        if j is None:
            kept.append(x)
            hashes.append(h)
            index[h] = len(kept)
        else:  # back where the robots stood after j moves: drop the loop
            for g in hashes[j + 1:]:
                del index[g]
            del hashes[j + 1:]
            del kept[j:]
    # replayed: every move valid, the same end
    return kept if _run_ordered(net, S, kept, check=True) == end else word


def _run_ordered(net: _Net, S: Sequence[int], word: Sequence[int], check: bool = False,
                 movers: list[int] | None = None) -> list[int] | None:
    """Positions of the robots (in order) after ``word``; None if ``check``
    and some move starts at a free vertex or ends at an occupied one.  The
    robot each move moves is appended to ``movers`` if given."""
    ends = net.graph.ends
    pos = list(S)
    at = {p: i for i, p in enumerate(pos)}
    for x in word:
        a, b = ends[abs(x) - 1]
        if x < 0:
            a, b = b, a
        if check and (a not in at or b in at):
            return None
        r = at.pop(a)
        at[b] = r
        pos[r] = b
        if movers is not None:
            movers.append(r)
    return pos


def _walk(net: _Net, Vc: np.ndarray) -> list[int]:
    """The vertices of a path (from an end) or a cycle, in order."""
    A = net.A
    deg = np.diff(A.indptr)
    ends = [int(v) for v in Vc if deg[v] <= 1]
    first = ends[0] if ends else int(Vc[0])
    out = [first]
    prev = -1
    while len(out) < len(Vc):
        cur = out[-1]
        nb = [int(x) for x in A.indices[A.indptr[cur]:A.indptr[cur + 1]] if x != prev]
        prev = cur
        out.append(nb[0])
    return out


def _path_word(net: _Net, R, S, T, Vc, method) -> list[int]:
    idx = {v: i for i, v in enumerate(_walk(net, Vc))}
    order = sorted(range(len(S)), key=lambda r: idx[S[r]])
    for r1, r2 in zip(order, order[1:]):
        if idx[T[r1]] > idx[T[r2]]:
            raise PlanningError(f"robots cannot pass each other on a path: robot {R[r1] + 1} starts "
                                f"before robot {R[r2] + 1} along the path but must end after it")
    # every motion on a path keeps the order, so the unordered plan is the ordered one
    return _unordered_word(net, S, T, method)


def _cycle_word(net: _Net, R, S, T, Vc) -> list[int]:
    cyc = _walk(net, Vc)
    M = len(cyc)
    idx = {v: i for i, v in enumerate(cyc)}
    k = len(S)
    order = sorted(range(k), key=lambda r: idx[S[r]])
    P = [idx[S[r]] for r in order]
    Gs = [idx[T[r]] for r in order]
    descents = sum(1 for i in range(k) if Gs[i] < Gs[i - 1])
    if k >= 3 and descents != 1:
        at_start = ", ".join(str(R[r] + 1) for r in order)
        at_goal = ", ".join(str(R[r] + 1) for r in sorted(range(k), key=lambda r: idx[T[r]]))
        raise PlanningError("robots cannot pass each other on a cycle: their cyclic order at the start "
                            f"({at_start}) differs from the one at the goal ({at_goal})")
    Q = [Gs[0]]
    for i in range(1, k):
        Q.append(Q[-1] + (Gs[i] - Gs[i - 1]) % M)
    base = round(sum(p - q for p, q in zip(P, Q)) / (k * M))
    best = min(range(base - 2, base + 3),
               key=lambda w: sum(abs(q + w * M - p) for p, q in zip(P, Q)))
    D = [q + best * M - p for p, q in zip(P, Q)]
    L = list(P)
    occ = set(p % M for p in P)
    word: list[int] = []
    while any(D):
        progress = False
        for i in range(k):
            while D[i]:
                step = 1 if D[i] > 0 else -1
                nxt = (L[i] + step) % M
                if nxt in occ:
                    break
                word += net.path_letters([cyc[L[i] % M], cyc[nxt]])
                occ.discard(L[i] % M)
                occ.add(nxt)
                L[i] += step
                D[i] -= step
                progress = True
        if not progress:  # impossible while a vertex is free (see the docstring)
            raise AssertionError("cycle planner stuck")
    return word


def _ordered_search(net: _Net, S: Sequence[int], T: Sequence[int], limit: int):
    """Bidirectional BFS in the ordered configuration space: the letters of a
    shortest motion, None if there is none, "undecided" after ``limit`` states."""
    A = net.A
    nbrs = [A.indices[A.indptr[v]:A.indptr[v + 1]].tolist() for v in range(net.N)]
    s0, t0 = tuple(S), tuple(T)
    if s0 == t0:
        return []
    par = [{s0: None}, {t0: None}]
    front = [[s0], [t0]]
    with progress("ordered configurations", total=limit) as bar:
        while front[0] and front[1]:
            side = 0 if len(front[0]) <= len(front[1]) else 1
            nxt = []
            mine, other = par[side], par[1 - side]
            for c in front[side]:
                occ = set(c)
                for r, x in enumerate(c):
                    for y in nbrs[x]:
                        if y in occ:
                            continue
                        d = c[:r] + (y,) + c[r + 1:]
                        if d in mine:
                            continue
                        mine[d] = c
                        if d in other:
                            return _join_search(net, par, d)
                        nxt.append(d)
                bar.update(len(par[0]) + len(par[1]))
                if len(par[0]) + len(par[1]) > limit:
                    return "undecided"
            front[side] = nxt
    return None


def _join_search(net: _Net, par, meet) -> list[int]:
    left = []
    c = meet
    while c is not None:
        left.append(c)
        c = par[0][c]
    left.reverse()
    c = par[1][meet]
    while c is not None:
        left.append(c)
        c = par[1][c]
    word = []
    for a, b in zip(left, left[1:]):
        r = next(i for i in range(len(a)) if a[i] != b[i])
        word += net.path_letters([a[r], b[r]])
    return word


# ---- transposition loops at an essential vertex


def _restricted(net: _Net, drop: Iterable[int]) -> tuple[sp.csr_matrix, np.ndarray]:
    alive = np.ones(net.N, dtype=bool)
    alive[list(drop)] = False
    A = mask_adjacency(net.A, alive, net.rows)
    return A, connected_components(A, directed=False)[1]


def _path_between(A: sp.csr_matrix, s: int, t: int) -> list[int] | None:
    _, pred = breadth_first_order(A, t, directed=True, return_predecessors=True)
    if s != t and pred[s] < 0:
        return None
    path = [s]
    while path[-1] != t:
        path.append(int(pred[path[-1]]))
    return path


def _bring(net: _Net, occ: set[int], x: int, a: int, keep: set[int], drop: set[int]) -> list[int] | None:
    """Letters taking the robot at x to a along a shortest path of G - drop,
    first moving the robots on that path and on ``keep`` aside (an unordered
    plan in G - drop - x onto the nearest free vertices off them); ``occ`` is
    updated.  None if there is no room."""
    Ad = _restricted(net, drop)[0] if drop else net.A
    pi = _path_between(Ad, x, a)
    if pi is None:
        return None
    Z = set(pi) | keep
    word: list[int] = []
    bad = [p for p in occ if p in Z and p != x]
    if bad:
        Ax, lab = _restricted(net, drop | {x})
        # the nearest free vertices off Z, in the component of G - drop - x of the robots they replace
        dist = dijkstra(Ax, directed=True, indices=sorted(Z - {x} - drop), unweighted=True,
                        min_only=True)
        ok = np.isfinite(dist)
        ok[list(occ | Z | drop | {x})] = False
        free = np.flatnonzero(ok)
        free = free[np.argsort(dist[free], kind="stable")]
        need: dict[int, int] = {}
        for p in bad:
            need[int(lab[p])] = need.get(int(lab[p]), 0) + 1
        left = len(bad)
        chosen = []
        for f in free.tolist():
            cf = int(lab[f])
            if need.get(cf, 0) > 0:
                chosen.append(f)
                need[cf] -= 1
                left -= 1
                if not left:
                    break
        if left:
            return None
        src = sorted(occ - {x} - drop)
        dst = sorted((occ - {x} - drop - set(bad)) | set(chosen))
        word += _slide_pairs(net, src, _matching(net, src, dst, Ax, lab)[0], Ax)
        occ.difference_update(src)
        occ.update(dst)
    word += net.path_letters(pi)
    occ.discard(x)
    occ.add(a)
    return word


def _toward(A: sp.csr_matrix, x: int, v: int, drop: set[int]) -> int | None:
    """The neighbour of v on a shortest path from x to v avoiding ``drop``
    (x itself if adjacent)."""
    alive_path = _path_between(A if not drop else _restricted_A(A, drop), x, v)
    if alive_path is None or len(alive_path) < 2:
        return None
    return alive_path[-2]


def _restricted_A(A: sp.csr_matrix, drop: set[int]) -> sp.csr_matrix:
    keep = np.ones(A.shape[0])
    keep[list(drop)] = 0
    D = sp.diags(keep)
    return (D @ A @ D).tocsr()


def _transposition_loop(net: _Net, base: Sequence[int], x: int, v: int, a: int, b: int, w: int,
                        z: int | None = None):
    """A loop at the configuration ``base`` exchanging the robot at x with the
    robot at y (returned; y = z if z is given, else whichever robot is nearest
    to b), the others returning to their places; or None if there is no room.
    Q brings x to a and y to b with v and w free; the loop is Q * swap * Q^-1.
    With z given, a and b are chosen here: the neighbours of v on the robots'
    ways to v; if both come the same way, x first steps through v aside."""
    occ = set(base)
    if z is not None:
        return _transposition_pair(net, base, x, z, v)
    word = _bring(net, occ, x, a, {v, w}, set())
    if word is None:
        return None
    if b not in occ:
        Aa, _ = _restricted(net, [a])
        dist, pred = dijkstra(Aa, directed=True, indices=b, unweighted=True, return_predecessors=True)
        cands = [p for p in occ if p != a and np.isfinite(dist[p])]
        if not cands:
            return None
        r = min(cands, key=lambda p: dist[p])
        path = [r]
        while path[-1] != b:
            path.append(int(pred[path[-1]]))
        word += net.path_letters(path)  # nearest: nobody stands on the way
        occ.discard(r)
        occ.add(b)
    return _finish_loop(net, base, word, occ, x, None, v, a, b, w)


def _finish_loop(net: _Net, base: Sequence[int], word: list[int], occ: set[int], x: int,
                 z: int | None, v: int, a: int, b: int, w: int):
    """Close Q (= ``word``, which has put x at a and a robot at b, v and w free)
    into the loop Q * swap * Q^-1; returns (y, loop) or None."""
    if v in occ or w in occ or a not in occ or b not in occ:
        return None
    swap = net.path_letters([a, v, w]) + net.path_letters([b, v, a]) + net.path_letters([w, v, b])
    # which robots of base stand at a and b: follow labels = base positions
    pos = _run_ordered(net, list(base), word)
    y = base[pos.index(b)]
    if base[pos.index(a)] != x or (z is not None and y != z):
        return None
    return y, word + swap + [-q for q in reversed(word)]


def _transposition_pair(net: _Net, base: Sequence[int], x: int, z: int, v: int):
    """The loop exchanging exactly the robots at x and z, at the junction v."""
    if x == z:
        return None
    A = net.A
    nb = A.indices[A.indptr[v]:A.indptr[v + 1]].tolist()
    occ = set(base)
    ax = _toward(A, x, v, set())
    if ax is None:
        return None
    bz = _toward(A, z, v, {ax}) if z != ax else None
    if bz is not None and bz != ax:
        others = [u for u in nb if u not in (ax, bz)]
        if not others:
            return None
        w = min(others, key=lambda u: (u in occ, u))
        word = _bring(net, occ, x, ax, {v, w, bz} - {x}, set())
        if word is None:
            return None
        zpos = _run_ordered(net, list(base), word)[list(base).index(z)]
        more = _bring(net, occ, zpos, bz, {v, w}, {ax})
        if more is None:
            return None
        return _finish_loop(net, base, word + more, occ, x, z, v, ax, bz, w)
    # both come through ax: x steps through v to c, then z comes to ax
    others = sorted((u for u in nb if u != ax), key=lambda u: (u in occ, u))
    if len(others) < 2:
        return None
    c, w = others[0], others[1]
    word = _bring(net, occ, x, ax, {v, w, c}, set())
    if word is None:
        return None
    word += net.path_letters([ax, v, c])
    occ.discard(ax)
    occ.add(c)
    zpos = _run_ordered(net, list(base), word)[list(base).index(z)]
    more = _bring(net, occ, zpos, ax, {v, w}, {c})
    if more is None:
        return None
    return _finish_loop(net, base, word + more, occ, x, z, v, c, ax, w)


def _swap_correction(net: _Net, pos: list[int], T: list[int]) -> list[int] | None:
    """Letters of loops at the configuration set(T) taking robot i from pos[i]
    to T[i] for every i, or None if the transpositions found do not suffice.
    Each robot is swapped at one of the essential vertices nearest to it (a
    short path to clear needs few free vertices)."""
    A = net.A
    deg = np.diff(A.indptr)
    lab = net.labels
    comp = lab[T[0]]
    is_ess = (deg >= 3) & (lab == comp)
    if not is_ess.any():
        return None
    robot_at = {p: i for i, p in enumerate(pos)}
    target = {p: T[robot_at[p]] for p in pos}  # the token at p must go to target[p]
    support = [p for p in pos if target[p] != p]
    if not support:
        return []
    occ = set(pos)
    loops: dict[frozenset, list[int]] = {}
    parent: dict[int, int] = {}

    def find(p: int) -> int:
        while parent.setdefault(p, p) != p:
            parent[p] = parent[parent[p]]
            p = parent[p]
        return p

    free = [f for f in np.flatnonzero(lab == comp) if f not in occ]
    fdist = dijkstra(A, directed=True, indices=free, unweighted=True, min_only=True)
    ess_all = np.flatnonzero(is_ess)
    hub = int(ess_all[np.argmin(fdist[ess_all])])  # an essential vertex near the free space

    def add_loop(x: int, hub_first: bool) -> int | None:
        """A transposition loop for the robot at x at a junction near x (or at
        the hub first); returns its partner y."""
        dist, pred = _bfs(A, x)
        near = [int(u) for u in ess_all[np.argsort(dist[ess_all], kind="stable")][:3] if u != hub]
        for v in ([hub] + near) if hub_first else (near + [hub]):
            nb = A.indices[A.indptr[v]:A.indptr[v + 1]].tolist()
            # a: the neighbour of v on the way from x; w: a free one if possible
            a = int(pred[v]) if v != x and int(pred[v]) in nb else min(nb, key=lambda u: dist[u])
            rest = sorted((u for u in nb if u != a), key=lambda u: (u not in occ, u))
            b, w = rest[0], rest[-1]
            res = _transposition_loop(net, pos, x, v, a, b, w)
            if res is None:
                continue
            y, loop = res
            if y != x:
                loops[frozenset((x, y))] = loop
                parent[find(x)] = find(y)
            return y
        return None

    def close(xs: list[int], hub_first: bool) -> None:
        for x in xs:
            add_loop(x, hub_first)

    def solved() -> bool:
        return all(find(p) == find(target[p]) for p in support)

    # short loops at junctions near each robot first; then loops at the common
    # hub for one robot of each class, which joins the classes
    close(list(support), hub_first=False)
    for x in support:
        if solved():
            break
        add_loop(x, hub_first=True)
    # join the classes that still must exchange robots: bring a chosen robot
    # of each to the hub (the robots nearest to the hub first)
    hd = dijkstra(A, directed=True, indices=hub, unweighted=True)
    nb = A.indices[A.indptr[hub]:A.indptr[hub + 1]].tolist()
    rest = sorted(nb, key=lambda u: (u not in occ, u))
    ha, hb, hw = rest[0], rest[1], rest[-1]
    attempts = 0
    while not solved() and attempts < 4 * len(support):
        p = next(q for q in support if find(q) != find(target[q]))
        c1, c2 = find(p), find(target[p])
        xs = sorted((q for q in pos if find(q) == c1), key=lambda q: hd[q])[:3]
        zs = sorted((q for q in pos if find(q) == c2), key=lambda q: hd[q])[:3]
        joined = False
        for x in xs:
            for z in zs:
                attempts += 1
                res = _transposition_loop(net, pos, x, hub, ha, hb, hw, z)
                if res is not None:
                    loops[frozenset((x, z))] = res[1]
                    parent[find(x)] = find(z)
                    joined = True
                    break
            if joined:
                break
        if not joined:
            break
    if all(find(p) == find(target[p]) for p in support):
        return _sort_by_transpositions(pos, target, loops)
    return None


def _sort_by_transpositions(pos: list[int], target: dict[int, int],
                            loops: dict[frozenset, list[int]]) -> list[int]:
    """Realise the token permutation with transpositions along a spanning
    forest of the available ones: take a leaf l, bring the token that belongs
    at l there along the tree path (each transposition shifts the path by one),
    and drop l."""
    adj: dict[int, list[int]] = {}
    for e in loops:
        p, q = tuple(e)
        adj.setdefault(p, []).append(q)
        adj.setdefault(q, []).append(p)
    token = {p: p for p in adj}  # token named by the position it starts at
    home = {p: target.get(p, p) for p in adj}  # where each token must end
    at = {p: p for p in adj}  # token -> its current position
    word: list[int] = []
    seen = set()
    for root in adj:
        if root in seen:
            continue
        par = {root: None}
        depth = {root: 0}
        order = [root]
        for p in order:
            for q in adj[p]:
                if q not in par:
                    par[q] = p
                    depth[q] = depth[p] + 1
                    order.append(q)
        seen.update(order)
        goal_of = {home[t]: t for t in order}  # the token that must end at each node
        for leaf in reversed(order):
            z = at[goal_of[leaf]]
            # tree path z -> leaf
            up, down = [z], [leaf]
            while depth[up[-1]] > depth[down[-1]]:
                up.append(par[up[-1]])
            while depth[down[-1]] > depth[up[-1]]:
                down.append(par[down[-1]])
            while up[-1] != down[-1]:
                up.append(par[up[-1]])
                down.append(par[down[-1]])
            path = up + down[-2::-1]
            for p, q in zip(path, path[1:]):
                word += loops[frozenset((p, q))]
                tp, tq = token[p], token[q]
                token[p], token[q] = tq, tp
                at[tp], at[tq] = q, p
    return word

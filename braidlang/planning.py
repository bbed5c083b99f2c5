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
from collections import deque
from math import comb, gcd
from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np
import scipy.sparse as sp
from scipy.optimize import linear_sum_assignment
from scipy.sparse.csgraph import breadth_first_order, connected_components, dijkstra, shortest_path

from .blockcut import _adjacency_from_arrays, extreme_in_component, extreme_mask, mask_adjacency
from .graph import Graph, GraphError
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
            raise PlanningError(f"unknown vertex {v!r} in the {what} configuration") from None
    seen: set[int] = set()
    for i in out:
        if i in seen:
            raise PlanningError(f"repeated vertex {graph.name(i)!r} in the {what} configuration: "
                                "two robots cannot stand at one vertex")
        seen.add(i)
    return out


def _check_problem(graph: Graph, start: Iterable, goal: Iterable) -> tuple[_Net, list[int], list[int]]:
    start, goal = list(start), list(goal)
    if len(start) != len(goal):
        raise PlanningError(f"{len(start)} robots at the start but {len(goal)} at the goal")
    if len(start) > graph.num_vertices:
        raise PlanningError(f"too many robots: {len(start)} robots but the graph has only "
                            f"{graph.num_vertices} vertices")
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
                                f"{cs[c]} robots at the start but {ct[c]} at the goal")
    return net, S, T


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
    positions = list(positions)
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
    t0 = time.perf_counter()
    m = plan_motion(G, start, goal, method=method, ordered=ordered)
    secs = time.perf_counter() - t0
    lb = ordered_lower_bound(G, start, goal) if ordered else min_total_moves(G, start, goal)
    return m, PlanStats(method, ordered, len(list(start)), len(m), lb, secs)


# --------------------------------------------------------------------------
# ordered robots


def ordered_lower_bound(G: Graph, start: Iterable, goal: Iterable) -> int:
    """The sum of d(start[i], goal[i]): no ordered motion has fewer moves.

    >>> from braidlang.families import path_graph
    >>> ordered_lower_bound(path_graph(3), ["1", "2"], ["3", "4"])
    4
    """
    net, S, T = _check_problem(G, start, goal)
    total = 0
    for s, t in zip(S, T):
        if s != t:
            d = _bfs(net.A, s)[0][t]
            if not np.isfinite(d):
                raise PlanningError(f"robot {S.index(s) + 1} cannot reach {G.name(t)!r}: "
                                    "it lies in another component")
            total += int(d)
    return total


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
      the group of loops at the goal set (:func:`_loop_word`): after an
      unordered plan the robots stand permuted, and the permutation must be a
      loop at the goal set.  Local loops Q * L * Q^-1 (Q gathers free vertices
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
      theta_0).  With more than ``group_limit`` sets of free vertices only
      loops are available that generate a subgroup (local loops, rotations
      of cycles, the loops closing in a ball of ``group_limit``
      configurations): a motion found is correct, but if they fail the
      answer is "undecided" (see :func:`_loop_word` for when that can
      happen), after a BFS of at most ``search_limit`` ordered states.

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
    if deg.max() <= 2 and n_edges == Nc - 1:
        return _path_word(net, R, S, T, Vc, method)
    if deg.max() == 2 and deg.min() == 2 and n_edges == Nc:
        return _cycle_word(net, R, S, T, Vc)
    if _perm_count(Nc, k, exhaustive_limit) <= exhaustive_limit:
        found = _ordered_search(net, S, T, exhaustive_limit + 1)
        if found is None:
            raise PlanningError(_crowded_message(G, R, where, Nc, k))
        return found
    word = _unordered_word(net, S, T, method) if method == "kurlin" else _pairs_word(net, S, T)
    after = _run_ordered(net, S, word)
    fix = _swap_correction(net, after, T)
    if fix is not None:
        return word + fix
    # a small search first: optimal, and often enough when swaps fail
    # (states are k-tuples: fewer of them for many robots)
    found = _ordered_search(net, S, T, min(search_limit, 20000, max(1000, 400000 // k)))
    why = None
    if found == "undecided":
        kind, val = _loop_word(net, Vc, S, T, group_limit, group_robots, R)
        if kind == "no":
            raise PlanningError(f"no motion exists in the component of {where!r}: {val}")
        if kind == "word":
            return val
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
            "configuration space)")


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


def _run_ordered(net: _Net, S: Sequence[int], word: Sequence[int]) -> list[int]:
    """Positions of the robots (in order) after ``word``."""
    ends = net.graph.ends
    pos = list(S)
    at = {p: i for i, p in enumerate(pos)}
    for x in word:
        a, b = ends[abs(x) - 1]
        if x < 0:
            a, b = b, a
        r = at.pop(a)
        at[b] = r
        pos[r] = b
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


# ---- the exact decision: the group of loops at the goal set


def _wmul(a, b):
    return b if a is None else a if b is None else ("*", a, b)


def _winv(a):
    return None if a is None else ("~", a)


def _reduced(a: list[int], b: list[int], invert: bool = True) -> list[int]:
    """a followed by b^-1 (or by b if not ``invert``), freely reduced."""
    out = list(a)
    for x in ((-y for y in reversed(b)) if invert else b):
        if out and out[-1] == -x:
            out.pop()
        else:
            out.append(x)
    return out


def _expand(node) -> list[int]:
    """The letters of a lazy word (nested products and inverses), freely
    reduced: a step followed by its reverse is no motion at all."""
    out: list[int] = []
    stack = [(node, False)]
    while stack:
        n, inv = stack.pop()
        if n is None:
            continue
        tag = n[0]
        if tag == "L":
            for x in ((-y for y in reversed(n[1])) if inv else n[1]):
                if out and out[-1] == -x:
                    out.pop()
                else:
                    out.append(x)
        elif tag == "~":
            stack.append((n[1], not inv))
        elif inv:  # (a b)^-1 = b^-1 a^-1: b^-1 first, so pushed last
            stack.append((n[1], True))
            stack.append((n[2], True))
        else:
            stack.append((n[2], False))
            stack.append((n[1], False))
    return out


class _LoopGroup:
    """A base and strong generating set (deterministic Schreier-Sims, built
    incrementally) of a group of permutations of ``range(k)``, each element
    carrying a word that realises it.  Permutations are tuples p (point j goes
    to p[j]); products read left to right (``a`` then ``b``), like words.

    sympy's PermutationGroup decides membership too, but gives no words; here
    the words are the point (they are the motions).

    >>> G = _LoopGroup(3)
    >>> G.add((1, 0, 2), ("L", [1])); G.add((0, 2, 1), ("L", [2]))
    >>> G.order(), G.contains((2, 1, 0))
    (6, True)
    """

    def __init__(self, k: int):
        self.k = k
        self.id = tuple(range(k))
        self.base: list[int] = []
        self.gens: list[list[tuple]] = []  # gens[i]: (p, word) generating the i-th stabiliser
        self.trans: list[dict] = []  # trans[i][beta] = (p, p^-1, word), p maps base[i] to beta
        self.queue: list[tuple[int, int, int]] = []  # (level, beta, generator index) to check

    @staticmethod
    def _mul(a: tuple, b: tuple) -> tuple:
        return tuple(map(b.__getitem__, a))

    def _inv(self, a: tuple) -> tuple:
        r = [0] * self.k
        for j, x in enumerate(a):
            r[x] = j
        return tuple(r)

    def _strip(self, p: tuple, w, start: int = 0):
        """(residue, its word, the level where it stopped)."""
        ident = self.id
        for i in range(start, len(self.base)):
            if p == ident:
                return p, w, len(self.base)
            e = self.trans[i].get(p[self.base[i]])
            if e is None:
                return p, w, i
            p = tuple(map(e[1].__getitem__, p))
            w = _wmul(w, _winv(e[2]))
        return p, w, len(self.base)

    def add(self, p: tuple, word) -> None:
        """Add a generator (with its word) and complete the chain."""
        self._insert(p, word, 0)
        self._close()

    def _insert(self, p: tuple, w, start: int) -> None:
        p, w, j = self._strip(p, w, start)
        if p == self.id:
            return
        w = None  # the chain decides; words come from :meth:`fill` (chain words grow exponentially)
        if j == len(self.base):
            b = next(x for x in range(self.k) if p[x] != x)
            self.base.append(b)
            self.gens.append([])
            self.trans.append({b: (self.id, self.id, None)})
        for level in range(j + 1):
            self.gens[level].append((p, w))
            g = len(self.gens[level]) - 1
            self.queue.extend((level, beta, g) for beta in self.trans[level])

    def _close(self) -> None:
        while self.queue:
            level, beta, g = self.queue.pop()
            s, sw = self.gens[level][g]
            T = self.trans[level]
            e = T[beta]
            gamma = s[beta]
            if gamma not in T:
                p = self._mul(e[0], s)
                T[gamma] = (p, self._inv(p), None)
                self.queue.extend((level, gamma, h) for h in range(len(self.gens[level])))
                continue
            f = T[gamma]
            p = self._mul(self._mul(e[0], s), f[1])
            if p != self.id:
                self._insert(p, None, level + 1)

    def contains(self, p: Sequence[int]) -> bool:
        return self._strip(tuple(p), None)[0] == self.id

    def fill(self, pool: Sequence[tuple[tuple, list[int]]], tries: int = 20000,
             max_len: int = 100000, seed: int = 0) -> bool:
        """Short words for a transversal of every level, from the words of
        ``pool`` (elements with their letters), by Minkwitz's method (1998):
        sift elements, keeping at each level the shortest word found for each
        point of the orbit, and sift random products of what is kept until
        every orbit point has a word.  The chain's own transversals are
        products of products and their words grow exponentially with the
        depth (10^8 letters for 24 robots on a 5 x 5 grid); these stay near
        depth x (the pool's word length).  False if ``tries`` products did
        not fill the tables."""
        import random
        rng = random.Random(seed)
        base, ident = self.base, self.id
        tab: list[dict] = [{b: (ident, ident, [])} for b in base]
        missing = sum(len(T) for T in self.trans) - len(base)
        kept: list[tuple[tuple, list[int]]] = []

        def sift(p: tuple, w: list[int]) -> None:
            nonlocal missing
            for i in range(len(base)):
                if p == ident or len(w) > max_len:
                    return
                beta = p[base[i]]
                e = tab[i].get(beta)
                if e is None or len(e[2]) > len(w):
                    tab[i][beta] = (p, self._inv(p), w)
                    kept.append((p, w))
                    if e is None:
                        missing -= 1
                        return
                    p, w = e[0], e[2]  # go on with the longer one it replaces
                f = tab[i][beta]
                p = tuple(map(f[1].__getitem__, p))
                w = _reduced(w, f[2])

        for p, w in pool:
            sift(p, w)
            sift(self._inv(p), [-x for x in reversed(w)])
            if not missing:
                break
        elements = list(pool)
        t = 0
        while missing and t < tries:
            t += 1
            a = rng.choice(elements if rng.random() < 0.5 or not kept else kept)
            b = rng.choice(kept if kept else elements)
            sift(self._mul(a[0], b[0]), _reduced(a[1], b[1], invert=False))
        self.words = tab
        return not missing

    def word_of(self, p: Sequence[int]) -> list[int] | None:
        """Letters realising p (after :meth:`fill`), None if p is not in the group."""
        p = tuple(p)
        if not self.contains(p):
            return None
        # p = u_m ... u_1 with u_i from the filled tables
        parts: list[list[int]] = []
        for i, b in enumerate(self.base):
            e = self.words[i].get(p[b])
            if e is None:
                return None
            parts.append(e[2])
            p = tuple(map(e[1].__getitem__, p))
        out: list[int] = []
        for w in reversed(parts):
            out = _reduced(out, w, invert=False)
        return out

    def order(self) -> int:
        out = 1
        for T in self.trans:
            out *= len(T)
        return out


def _goal_loop_group(net: _Net, Vc: np.ndarray, C: Sequence[int], limit: int, chain: bool = True,
                     partial: bool = False):
    """The group of all loops at the unordered configuration C (a set of
    vertices of the component Vc), acting on the robots by where they end:
    slot j = the robot at C[j].  Found exactly: the loops are generated by the
    Schreier generators of a BFS tree of the unordered configuration graph
    (configurations = sets of free vertices, C(|Vc|, free) of them), one per
    non-tree step.  None if that graph has more than ``limit`` configurations.
    With ``chain=False`` only the generators are collected (``group.pool``).
    With ``partial=True`` a graph over the limit is searched only up to
    ``limit`` configurations (a ball around C) and the loops closing inside
    it are collected: they generate a subgroup of the group of loops."""
    k = len(C)
    Vset = set(int(v) for v in Vc)
    holes0 = tuple(sorted(Vset - set(C)))
    m = len(holes0)
    if comb(len(Vc), m) > limit and not partial:
        return None
    A = net.A
    nbrs = {v: A.indices[A.indptr[v]:A.indptr[v + 1]].tolist() for v in Vset}
    index = {holes0: 0}
    states = [holes0]
    parent = [(-1, 0)]  # (state, letter from it)
    track = [tuple(C)]  # track[X][j]: the vertex of the robot that started at C[j]
    group = _LoopGroup(k)

    def tree_word(X: int) -> list[int]:
        out = []
        while X:
            X, x = parent[X][0], parent[X][1]
            out.append(x)
        out.reverse()
        return out

    pending = []  # non-tree steps: (X, u, h, Y)
    with progress("unordered configurations", total=min(limit, comb(len(Vc), m))) as bar:
        i = 0
        while i < len(states):
            H = states[i]
            tr = track[i]
            where = None
            for h in H:
                for u in nbrs[h]:
                    if u in H:
                        continue
                    Hn = tuple(sorted([x for x in H if x != h] + [u]))
                    j = index.get(Hn)
                    if j is None:
                        if len(states) >= limit:
                            continue  # partial: the ball is full
                        if where is None:
                            where = {v: s for s, v in enumerate(tr)}
                        t = list(tr)
                        t[where[u]] = h
                        index[Hn] = len(states)
                        states.append(Hn)
                        parent.append((i, net.letters[u * net.N + h]))
                        track.append(tuple(t))
                    elif j < i:  # each step once (the tree step into j is from a smaller i)
                        if parent[i][0] != j or parent[i][1] != net.letters[h * net.N + u]:
                            pending.append((i, u, h, j))
            i += 1
            bar.advance()
    pool = []
    with progress("loops at the goal", total=len(pending)) as bar:
        for X, u, h, Y in pending:
            inv_y = {v: s for s, v in enumerate(track[Y])}
            p = tuple(inv_y[h if v == u else v] for v in track[X])
            if p != group.id:
                w = tree_word(X) + [net.letters[u * net.N + h]]
                w += [-x for x in reversed(tree_word(Y))]
                pool.append((p, w))
                if chain and not group.contains(p):
                    group._insert(p, None, 0)
                    group._close()
            bar.advance()
    pool.sort(key=lambda e: len(e[1]))
    group.pool = pool
    return group


def _group_word(net: _Net, Vc: np.ndarray, S: Sequence[int], T: Sequence[int], limit: int):
    """The exact decision: the letters of an ordered motion from S to T, None
    if there is none, "undecided" if the unordered configuration graph has
    more than ``limit`` configurations.

    Any unordered motion W0 from S to the set T leaves a permutation of the
    robots over T; an ordered motion exists iff that permutation is realised
    by a loop at T (W0 followed by the loop), i.e. lies in the group of loops
    at T, which :func:`_goal_loop_group` computes exactly.  This is the
    definition of feasibility, not a theorem, so it holds on every connected
    graph; the published linear-time tests (Wilson 1974 for 2-connected graphs
    with one free vertex; Kornhauser-Miller-Papadimitriou 1984; Auletta et al.
    1999 for trees; J. Yu, "A linear time algorithm for the feasibility of
    pebble motion on graphs", arXiv:1301.2342) describe the same group without
    enumerating configurations."""
    C = sorted(T)
    group = _goal_loop_group(net, Vc, C, limit)
    if group is None:
        return "undecided"
    W0 = _slide_pairs(net, S, _matching(net, S, T)[0])
    pos = _run_ordered(net, S, W0)
    slot = {c: j for j, c in enumerate(C)}
    robot_at = {p: r for r, p in enumerate(pos)}
    target = tuple(slot[T[robot_at[c]]] for c in C)
    if not group.contains(target):
        return None
    if not group.fill(group.pool):
        return "undecided"
    out = W0 + group.word_of(target)
    # free reduction across the junction as well
    red: list[int] = []
    for x in out:
        if red and red[-1] == -x:
            red.pop()
        else:
            red.append(x)
    return red


# ---- the constructive decision: 3-cycles (issue 6)
#
# The group H of loops at the goal set C (acting on the slots j = "the robot at
# C[j]") is a subgroup of the product of the symmetric groups of its orbits.  If
# for an orbit O the 3-cycles of H on O connect O (we find (u v x) for every x
# of O, fixed u and v), H contains Alt(O): the 3-cycles (u v x) generate it.
# Then H = {orbit-preserving permutations whose vector of signs on the orbits
# lies in the GF(2) span of the generators' sign vectors}, which decides
# membership exactly, and the motion is: parity-fixing generators, then the
# tokens put in place one by one with the (u v x).  Words stay lazy (nested
# products, :func:`_expand`) until the end: conjugation chains share subwords.


def _pmul(a: tuple, b: tuple) -> tuple:
    """a then b (as words: the word of a followed by the word of b)."""
    return tuple(map(b.__getitem__, a))


def _pinv(a: Sequence[int]) -> tuple:
    r = [0] * len(a)
    for j, x in enumerate(a):
        r[x] = j
    return tuple(r)


def _cycles_of(p: Sequence[int]) -> list[list[int]]:
    """The cycles of length >= 2, each listed as j, p[j], p[p[j]], ..."""
    seen = [False] * len(p)
    out = []
    for j in range(len(p)):
        if not seen[j] and p[j] != j:
            c = []
            x = j
            while not seen[x]:
                seen[x] = True
                c.append(x)
                x = p[x]
            out.append(c)
    return out


class _Elt:
    """A loop at the goal set: its slot permutation, lazy word and length."""

    __slots__ = ("perm", "node", "length", "moved")

    def __init__(self, perm: tuple, node, length: int):
        self.perm, self.node, self.length = perm, node, length
        self.moved = None

    def movement(self) -> dict[int, int]:
        if self.moved is None:
            self.moved = {j: x for j, x in enumerate(self.perm) if x != j}
        return self.moved

    def inverse(self) -> "_Elt":
        return _Elt(_pinv(self.perm), _winv(self.node), self.length)

    def then(self, other: "_Elt") -> "_Elt":
        return _Elt(_pmul(self.perm, other.perm), _wmul(self.node, other.node),
                    self.length + other.length)


def _power(e: _Elt, m: int) -> _Elt:
    out, sq = None, e
    while m:  # repeated squaring: the lazy word shares the halves
        if m & 1:
            out = sq if out is None else out.then(sq)
        m >>= 1
        if m:
            sq = sq.then(sq)
    return out


def _orbit_labels(k: int, perms: Iterable[Sequence[int]]) -> np.ndarray:
    """Orbit label of each slot under the group generated by ``perms``."""
    rows, cols = [np.arange(k)], [np.arange(k)]
    for p in perms:
        p = np.asarray(p)
        moved = np.flatnonzero(p != np.arange(k))
        rows.append(moved)
        cols.append(p[moved])
    r, c = np.concatenate(rows), np.concatenate(cols)
    M = sp.csr_matrix((np.ones(len(r)), (r, c)), shape=(k, k))
    return connected_components(M, directed=False)[1]


def _sign_vector(p: Sequence[int], label: np.ndarray, bit: dict[int, int]) -> int:
    """Bit i set iff p is odd on orbit i."""
    out = 0
    for c in _cycles_of(p):
        if len(c) % 2 == 0:
            out ^= 1 << bit[int(label[c[0]])]
    return out


def _three_cycles(elements: Sequence[_Elt], pairs: int = 250,
                  max_power: int = 12) -> list[tuple[int, int, int, _Elt]]:
    """3-cycles (a, b, c, element: a -> b -> c -> a) in the group generated by
    ``elements``: the elements that are 3-cycles; powers g^m where g has one
    3-cycle and m (prime to 3) is the lcm of its other cycle lengths; products
    of two transpositions and commutators [a, b] = a^-1 b^-1 a b of elements
    whose supports meet in exactly one point (always a 3-cycle), among the
    ``pairs`` shortest elements."""
    best: dict[tuple, tuple[int, int, int, _Elt]] = {}

    def add(e: _Elt) -> None:
        cyc = _cycles_of(e.perm)
        if len(cyc) != 1 or len(cyc[0]) != 3:
            return
        a, b, c = cyc[0]
        i = min(range(3), key=lambda t: cyc[0][t])
        key = tuple(cyc[0][i:] + cyc[0][:i])
        if key not in best or best[key][3].length > e.length:
            best[key] = (a, b, c, e)

    for e in elements:
        add(e)
    short = sorted(elements, key=lambda e: e.length)[:pairs]
    small = [e for e in _small_supports(short) if len(e.movement()) <= 12]
    for e in small:
        add(e)
    short += small
    for e in short:
        cyc = _cycles_of(e.perm)
        lens = [len(c) for c in cyc]
        if lens.count(3) == 1 and len(lens) > 1:
            m = 1
            for L in lens:
                if L != 3:
                    m = m * L // gcd(m, L)
            if m % 3 and m <= max_power:
                add(_power(e, m))
    masks = [sum(1 << j for j in e.movement()) for e in short]
    trans = [len(e.movement()) == 2 for e in short]
    for i in range(len(short)):
        for j in range(i + 1, len(short)):
            if (masks[i] & masks[j]).bit_count() == 1:
                a, b = short[i], short[j]
                if trans[i] and trans[j]:
                    add(a.then(b))
                else:
                    add(a.inverse().then(b.inverse()).then(a).then(b))
    return list(best.values())


def _small_supports(elements: Sequence[_Elt], rounds: int = 4, width: int = 40) -> list[_Elt]:
    """Elements of small support: commutators of elements whose supports
    overlap move only points near the overlap's boundary (two rotations of
    cycles sharing a long path commute along it), so a few rounds of
    commutators, keeping the ``width`` smallest supports, reach supports
    where :func:`_three_cycles` finds 3-cycles (theta graphs with long paths,
    where every generator is a long cycle)."""
    def key(e: _Elt):
        return (len(e.movement()), e.length)

    pool = sorted(elements, key=key)[:width]
    seen = {e.perm for e in pool}
    found: list[_Elt] = []
    for _ in range(rounds):
        masks = [sum(1 << j for j in e.movement()) for e in pool]
        new = []
        for i in range(len(pool)):
            for j in range(i + 1, len(pool)):
                both = masks[i] & masks[j]
                if not both or masks[i] == both or masks[j] == both:
                    continue
                a, b = pool[i], pool[j]
                c = a.inverse().then(b.inverse()).then(a).then(b)
                n = len(c.movement())
                if 0 < n < max(len(a.movement()), len(b.movement())) and c.perm not in seen:
                    seen.add(c.perm)
                    new.append(c)
        if not new:
            break
        found += new
        pool = sorted(pool + new, key=key)[:width]
    return found


def _conjugate(g: _Elt, c: _Elt) -> _Elt:
    """c^-1 g c: renames each point p of g's cycles to c(p)."""
    return _Elt(_pmul(_pmul(_pinv(c.perm), g.perm), c.perm),
                _wmul(_wmul(_winv(c.node), g.node), c.node), g.length + 2 * c.length)


def _base_three_cycles(orbit: Sequence[int], cycles3, conjugators: Sequence[_Elt],
                       seeds: int = 12, need: Iterable[int] | None = None):
    """(u, v, g) with g[x] an element realising the 3-cycle (u v x) for every x
    of ``orbit`` other than u, v; or None.  Found by a shortest-word search over
    the third point: conjugating (u v x) by an element c that maps {u, v} to
    itself gives (u v c(x)) (or its inverse, if c swaps u and v).  With ``need``,
    only the points of ``need`` (the support of what must be built) must
    be reached: the (u v x) for them generate the alternating group there."""
    import heapq
    O = set(orbit)
    need = O if need is None else set(need)
    mine = sorted((t for t in cycles3 if t[0] in O), key=lambda t: t[3].length)
    tried = set()
    found = None
    for a, b, c, t in mine:
        if len(tried) >= seeds:
            break
        if (a, b) in tried:
            continue
        tried.add((a, b))
        u, v = a, b
        best: dict[int, _Elt] = {}
        heap: list = []
        for x, y, z, s in mine:  # every known 3-cycle through u and v seeds the search
            pts = (x, y, z)
            if u in pts and v in pts:
                i = pts.index(u)
                rot = pts[i:] + pts[:i]
                w = rot[2] if rot[1] == v else rot[1]
                e = s if rot[1] == v else s.inverse()
                if w not in best or best[w].length > e.length:
                    best[w] = e
                    heapq.heappush(heap, (e.length, w))
        by_point: dict[int, list[_Elt]] = {}
        for cj in conjugators:
            mv = cj.movement()
            if {mv.get(u, u), mv.get(v, v)} != {u, v}:
                continue
            for x in mv:
                if x in O and x != u and x != v:
                    by_point.setdefault(x, []).append(cj)
        done = set()
        while heap:
            L, x = heapq.heappop(heap)
            if x in done:
                continue
            done.add(x)
            gx = best[x]
            for cj in by_point.get(x, ()):
                y = cj.perm[x]
                if y in done:
                    continue
                nl = L + 2 * cj.length
                if y in best and best[y].length <= nl:
                    continue
                e = _conjugate(gx, cj)
                if cj.perm[u] != u:
                    e = e.inverse()  # c swapped u and v
                best[y] = e
                heapq.heappush(heap, (nl, y))
        if need <= done | {u, v}:
            cost = sum(best[x].length for x in need if x not in (u, v))
            if found is None or cost < found[0]:
                found = (cost, u, v, best)
    if found is not None:  # the base with the shortest words for what must move
        return found[1:]
    if mine:
        return _base_by_states(O, mine, conjugators, need=need)
    return None


def _base_by_states(O: set[int], mine, conjugators: Sequence[_Elt], budget: int = 3 * 10 ** 6,
                    need: set[int] | None = None):
    """Like :func:`_base_three_cycles` when no conjugators fixing {u, v}
    spread (u v x) over the orbit (every generator a long cycle through u and
    v, as on theta graphs): a shortest-word search over all 3-cycles (states
    up to rotation), conjugation by any element moving the state.  At most
    ``budget`` conjugations are tried."""
    import heapq
    u, v = mine[0][0], mine[0][1]
    need = (O if need is None else need) - {u, v}

    def canon(a: int, b: int, c: int) -> tuple[int, int, int]:
        if a < b and a < c:
            return a, b, c
        if b < c:
            return b, c, a
        return c, a, b

    best: dict[tuple, _Elt] = {}
    heap: list = []
    for a, b, c, t in mine:
        key = canon(a, b, c)
        if key not in best or best[key].length > t.length:
            best[key] = t
            heapq.heappush(heap, (t.length, key))
    # few conjugators suffice to reach every state (they generate the group),
    # and each state tries all that move its points: the 300 shortest and, for
    # every point, the 4 shortest moving it
    few, per_point = [], dict.fromkeys(O, 0)
    for cj in sorted(conjugators, key=lambda e: e.length):
        mv = [x for x in cj.movement() if x in O]
        if len(few) < 300 or any(per_point[x] < 4 for x in mv):
            few.append(cj)
            for x in mv:
                per_point[x] += 1
    by_point: dict[int, list[_Elt]] = {}
    for cj in few:
        for x in cj.movement():
            if x in O:
                by_point.setdefault(x, []).append(cj)
    g: dict[int, _Elt] = {}
    done = set()
    work = 0
    while heap and not need <= g.keys() and work < budget:
        L, key = heapq.heappop(heap)
        if key in done:
            continue
        done.add(key)
        e = best[key]
        if u in key and v in key:
            i = key.index(u)
            rot = key[i:] + key[:i]
            x = rot[2] if rot[1] == v else rot[1]
            if x not in g:
                g[x] = e if rot[1] == v else e.inverse()
        seen_c = set()
        for p in key:
            for cj in by_point.get(p, ()):
                if id(cj) in seen_c:
                    continue
                seen_c.add(id(cj))
                work += 1
                P_ = cj.perm
                nk = canon(P_[key[0]], P_[key[1]], P_[key[2]])
                nl = L + 2 * cj.length
                if nk in done or (nk in best and best[nk].length <= nl):
                    continue
                best[nk] = _conjugate(e, cj)
                heapq.heappush(heap, (nl, nk))
    if need <= g.keys():
        return u, v, g
    return None


def _place_tokens(dest: list[int], orbit: Sequence[int], u: int, v: int,
                  g: dict[int, _Elt]) -> list[_Elt]:
    """Elements, to be applied in order, that move every token of ``orbit`` to
    its destination (the token at slot s must go to ``dest[s]``; ``dest`` is
    updated), given g[x] = (u v x): the token for p is taken to u by g[y]
    (y -> u) and from u to p by g[p]^-1 (u -> p); finished slots are never
    touched.  u and v come out right by parity (the permutation is even)."""
    at = {dest[s]: s for s in orbit}  # destination -> slot of the token now
    out: list[_Elt] = []

    def apply(e: _Elt) -> None:
        moved = e.movement()
        old = {s: dest[s] for s in moved}
        for s, t in moved.items():
            dest[t] = old[s]
        for s in moved:
            at[dest[s]] = s
        out.append(e)

    for p in orbit:
        if p in (u, v):
            continue
        y = at[p]
        if y == p:
            continue
        if y == u:
            apply(g[p].inverse())
        elif y == v:
            apply(g[p])
        else:
            apply(g[y])
            apply(g[p].inverse())
    return out


def _construct(k: int, elements: Sequence[_Elt], target: tuple, label: np.ndarray):
    """Elements of the group generated by ``elements`` whose product is
    ``target``, or a reason: "orbit" (target moves a slot out of its orbit),
    "parity" (its sign vector is not in the span), "cover" (no base of
    3-cycles found for some orbit: the group may be an exceptional one)."""
    if any(label[j] != label[x] for j, x in enumerate(target)):
        return "orbit"
    roots = sorted(set(int(x) for x in label))
    bit = {r: i for i, r in enumerate(roots)}
    # (a) parity: a GF(2) combination of the generators, shortest first
    want = _sign_vector(target, label, bit)
    chosen: list[_Elt] = []
    if want:
        basis: dict[int, tuple[int, int]] = {}  # leading bit -> (vector, mask of elements)
        order = sorted(range(len(elements)), key=lambda i: elements[i].length)

        def reduce(vec: int, mask: int) -> tuple[int, int]:
            while vec:
                h = vec.bit_length() - 1
                if h not in basis:
                    break
                vec ^= basis[h][0]
                mask ^= basis[h][1]
            return vec, mask

        found = None
        for i in order:
            vec, mask = reduce(_sign_vector(elements[i].perm, label, bit), 1 << i)
            if vec:
                basis[vec.bit_length() - 1] = (vec, mask)
                rest, rmask = reduce(want, 0)
                if not rest:
                    found = rmask
                    break
        if found is None:
            return "parity"
        chosen = [elements[i] for i in range(len(elements)) if found >> i & 1]
    P = tuple(range(k))
    for e in chosen:
        P = _pmul(P, e.perm)
    R = _pmul(_pinv(P), target)  # left after the parity elements: even on every orbit
    dest = list(R)
    plan = list(chosen)
    moved_orbits = sorted({int(label[j]) for j in range(k) if R[j] != j})
    if not moved_orbits:
        return plan
    by_length = sorted(elements, key=lambda e: e.length)
    touches = [{int(label[j]) for j in e.movement()} for e in by_length]
    for r in moved_orbits:
        orbit = [j for j in range(k) if label[j] == r]
        base = _orbit_base(k, orbit, r, by_length, touches, [j for j in orbit if R[j] != j])
        if base is None:
            return "cover"
        u, v, g = base
        plan += _place_tokens(dest, orbit, u, v, g)
    assert all(dest[j] == j for j in range(k))
    return plan


def _orbit_base(k: int, orbit: list[int], r: int, by_length: Sequence[_Elt], touches, need):
    """:func:`_base_three_cycles` for one orbit (label r), from the elements
    (sorted by length) that move it."""
    # the shortest elements moving this orbit (others cannot help here), for
    # every point of it the few shortest that move it, and every element that
    # joins two classes of what was chosen (so that they stay transitive)
    mine, per_point = [], dict.fromkeys(orbit, 0)
    cls = {j: j for j in orbit}

    def find(x: int) -> int:
        while cls[x] != x:
            cls[x] = cls[cls[x]]
            x = cls[x]
        return x

    for e, t in zip(by_length, touches):
        if r in t:
            mv = e.movement()
            joins = False
            for j, x in mv.items():
                if j in cls:
                    a, b = find(j), find(x)
                    if a != b:
                        cls[a] = b
                        joins = True
            if joins or len(mine) < 1000 or any(per_point.get(j, 8) < 8 for j in mv):
                mine.append(e)
                for j in mv:
                    if j in per_point:
                        per_point[j] += 1
    cycles3 = _three_cycles(mine)
    conj = sorted(mine + [t[3] for t in cycles3], key=lambda e: e.length)
    conj += [e.inverse() for e in conj]
    return _base_three_cycles(orbit, cycles3, conj, need=need)


def _construct_exceptional(k: int, elements: Sequence[_Elt], target: tuple, label: np.ndarray,
                           run, max_points: int = 60):
    """:func:`_construct` when some orbits have no base of 3-cycles (groups
    such as a rotation group of a long cycle with one free vertex, or
    Wilson's PGL(2, 5)).  The group acts on those orbits E and, through the
    signs, on the others: on |E| + 2 (number of other orbits) points, where
    Schreier-Sims decides membership and Minkwitz' method gives a word h
    with the right action on E and the right signs; the rest, even on every
    other orbit and trivial on E, is built from their 3-cycles.  ``run``
    gives the slot permutation of a list of letters.  Returns the plan,
    "group" (not in the group generated by ``elements``) or "cover"."""
    if any(label[j] != label[x] for j, x in enumerate(target)):
        return "orbit"
    by_length = sorted(elements, key=lambda e: e.length)
    touches = [{int(label[j]) for j in e.movement()} for e in by_length]
    orbits: dict[int, list[int]] = {}
    for j in range(k):
        orbits.setdefault(int(label[j]), []).append(j)
    bases, E = {}, []
    for r, orbit in orbits.items():
        if len(orbit) >= 3:
            b = _orbit_base(k, orbit, r, by_length, touches, orbit)
            if b is None:
                E += orbit
            else:
                bases[r] = b
    others = [r for r, orbit in orbits.items() if len(orbit) >= 2 and r in bases or len(orbit) == 2]
    deg = len(E) + 2 * len(others)
    if not E or len(E) > max_points:
        return "cover"
    at = {j: i for i, j in enumerate(E)}
    pair = {r: len(E) + 2 * i for i, r in enumerate(others)}
    bit = {r: r for r in orbits}

    def image(p: Sequence[int]) -> tuple:
        out = [0] * deg
        for j, i in at.items():
            out[i] = at[p[j]]
        odd = _sign_vector(p, label, bit)
        for r, i in pair.items():
            out[i], out[i + 1] = (i + 1, i) if odd >> r & 1 else (i, i + 1)
        return tuple(out)

    group = _LoopGroup(deg)
    pool: dict[tuple, _Elt] = {}
    for e in by_length:
        img = image(e.perm)
        if img != group.id and img not in pool:
            pool[img] = e
            if not group.contains(img):
                group.add(img, None)
    goal = image(target)
    if not group.contains(goal):
        return "group"
    if not group.fill([(img, _expand(e.node)) for img, e in pool.items()]):
        return "cover"
    w = group.word_of(goal)
    if w is None:
        return "cover"
    h = _Elt(run(w), ("L", w), len(w))
    R = _pmul(_pinv(h.perm), target)
    dest = list(R)
    plan = [h]
    for r, (u, v, g) in bases.items():
        orbit = orbits[r]
        if any(R[j] != j for j in orbit):
            plan += _place_tokens(dest, orbit, u, v, g)
    if any(dest[j] != j for j in range(k)):
        return "cover"
    return plan


# ---- local loops: Q * L * Q^-1 with L found in a small region


def _short_cycles(net: _Net, Vc: Sequence[int], max_len: int = 6) -> list[list[int]]:
    """Short cycles of the simple graph (vertices in cyclic order), one per
    vertex set: for each edge (a, b) a shortest path from a to b avoiding it,
    if the cycle has at most ``max_len`` vertices."""
    A = net.A
    out, seen = [], set()
    for a in Vc:
        a = int(a)
        for b in A.indices[A.indptr[a]:A.indptr[a + 1]].tolist():
            if b < a:
                continue
            par = {a: -1}
            front = [a]
            depth = 0
            while front and b not in par and depth < max_len - 1:
                nxt = []
                for x in front:
                    for y in A.indices[A.indptr[x]:A.indptr[x + 1]].tolist():
                        if y not in par and not (x == a and y == b):
                            par[y] = x
                            nxt.append(y)
                front = nxt
                depth += 1
            if b not in par:
                continue
            cyc = [b]
            while cyc[-1] != a:
                cyc.append(par[cyc[-1]])
            key = frozenset(cyc)
            if len(cyc) >= 3 and key not in seen:
                seen.add(key)
                out.append(cyc)
    return out


def _gather(net: _Net, C: Sequence[int], Cset: set[int], holes: Sequence[int],
            D: Sequence[int], avoid: int | None = None) -> list[int] | None:
    """An unordered motion from C making the vertices D free: the robots on D
    go to the nearest other free vertices (minimum-cost matching), through
    G - ``avoid`` if given (so that the robot there stays).  None if there is
    no room."""
    evict = [d for d in D if d in Cset]
    if not evict:
        return []
    Dset = set(D)
    spare = [h for h in holes if h not in Dset and h != avoid]
    if len(spare) < len(evict):
        return None
    if avoid is None:
        dist = dijkstra(net.A, directed=True, indices=list(D), unweighted=True, min_only=True)
        spare.sort(key=lambda h: dist[h])
        goal = sorted((Cset - set(evict)) | set(spare[:len(evict)]))
        return _slide_pairs(net, C, _matching(net, C, goal)[0])
    alive = np.ones(net.N, dtype=bool)
    alive[avoid] = False
    Ar = mask_adjacency(net.A, alive, net.rows)
    lab = connected_components(Ar, directed=False)[1]
    chosen: list[int] = []
    for d in evict:  # the nearest unused free vertex in d's component of G - avoid
        dist = dijkstra(Ar, directed=True, indices=d, unweighted=True)
        best = min((h for h in spare if h not in chosen and np.isfinite(dist[h])),
                   key=lambda h: dist[h], default=None)
        if best is None:
            return None
        chosen.append(best)
    src = sorted(Cset - {avoid})
    goal = sorted((Cset - set(evict) - {avoid}) | set(chosen))
    return _slide_pairs(net, src, _matching(net, src, goal, Ar, lab)[0], Ar)


def _region_loops(net: _Net, C: Sequence[int], slot: dict[int, int], Q: list[int],
                  region: Sequence[int], max_states: int = 3000, keep: int = 4) -> list[_Elt]:
    """Loops Q * L * Q^-1 at C, where L is a loop of the robots standing in
    ``region`` after Q, moving only inside the region (a BFS of their ordered
    arrangements, at most ``max_states``); 3-cycles and transpositions first."""
    pos = _run_ordered(net, C, Q)
    Rset = set(int(x) for x in region)
    inside = [j for j, p in enumerate(pos) if p in Rset]
    if not inside or len(inside) == len(Rset):
        return []
    A = net.A
    radj = {v: [w for w in A.indices[A.indptr[v]:A.indptr[v + 1]].tolist() if w in Rset] for v in Rset}
    start = tuple(pos[j] for j in inside)
    home = frozenset(start)
    where = {p: i for i, p in enumerate(start)}
    # 3-cycles and transpositions: the first ``keep``, and any that joins two
    # classes of the robots so far (so that the kept ones connect the region);
    # the search ends when they connect all the region's robots
    cls = list(range(len(start)))
    classes = len(start)

    def find(x: int) -> int:
        while cls[x] != x:
            cls[x] = cls[cls[x]]
            x = cls[x]
        return x

    good: list[tuple] = []
    others: list[tuple] = []

    def consider(t: tuple) -> None:
        nonlocal classes
        ctype = sorted(len(c) for c in _cycles_of([where[p] for p in t]))
        if ctype in ([2], [3]):
            joins = False
            for i, p in enumerate(t):
                a, b = find(i), find(where[p])
                if a != b:
                    cls[a] = b
                    classes -= 1
                    joins = True
            if joins or len(good) < keep:
                good.append(t)
        elif len(others) < max(1, keep - len(good)):
            others.append(t)

    par = {start: None}
    queue = deque([start])
    while queue and len(par) < max_states and not (classes == 1 and len(good) >= keep):
        s = queue.popleft()
        occ = set(s)
        for i, x in enumerate(s):
            for y in radj[x]:
                if y in occ:
                    continue
                t = s[:i] + (y,) + s[i + 1:]
                if t in par:
                    continue
                par[t] = s
                queue.append(t)
                if frozenset(t) == home:
                    consider(t)
    Qinv = [-x for x in reversed(Q)]
    out = []
    for t in good + others:
        states = [t]
        while par[states[-1]] is not None:
            states.append(par[states[-1]])
        states.reverse()
        L = []
        for a, b in zip(states, states[1:]):
            i = next(i for i in range(len(a)) if a[i] != b[i])
            L += net.path_letters([a[i], b[i]])
        word = _reduced(Q + L, Qinv, invert=False)
        end = _run_ordered(net, C, word)
        out.append(_Elt(tuple(slot[p] for p in end), ("L", word), len(word)))
    return out


def _local_loops(net: _Net, Vc: np.ndarray, C: Sequence[int], max_cycle: int = 6) -> list[_Elt]:
    """Loops at C built near every short cycle and every essential vertex:
    gather j free vertices there (Q, an unordered plan), move the robots of the
    region (L), undo Q.  On a cycle of length L with j = L - 3 free vertices the
    robots rotate by a 3-cycle, with j = L - 2 by a transposition; at a vertex of
    degree >= 3 with two free vertices two neighbours swap.  Cheap (one small
    BFS per region) and local, so their words are short; they generate a
    subgroup of the group of loops, often all of it."""
    k = len(C)
    Cset = set(C)
    holes = [int(v) for v in Vc if int(v) not in Cset]
    m = len(holes)
    slot = {c: j for j, c in enumerate(C)}
    regions: list[tuple] = []  # (region, vertices to free[, vertex to go around])
    for Z in _short_cycles(net, Vc, max_cycle):
        L = len(Z)
        for j in sorted({min(m, max(1, L - 3)), L - 2}):
            if 1 <= j <= m and j < L:
                regions.append((Z, Z[:j]))
    A = net.A
    deg = np.diff(A.indptr)
    if m >= 2:
        for v in Vc:
            v = int(v)
            if deg[v] < 3:
                continue
            nb = A.indices[A.indptr[v]:A.indptr[v + 1]].tolist()[:12]
            ball = [v] + nb[:4]
            for w in nb[:4]:
                ball += [x for x in A.indices[A.indptr[w]:A.indptr[w + 1]].tolist() if x not in ball]
            ball = ball[:8]
            # the free vertices come in from each side in turn: different
            # robots are pushed next to v (what makes the orbits of trees);
            # with v itself occupied its robot takes part
            for i, w in enumerate(nb):
                regions.append(([v] + nb, [v, w]))
                regions.append(([v] + nb, [w, nb[i - 1]], v))
            regions.append((ball, [v, nb[0]]))
            if m >= 3:
                regions.append((ball, [v, nb[0], nb[1]]))
    out: list[_Elt] = []
    seen = set()
    with progress("local loops", total=len(regions)) as bar:
        for region, D, *avoid in regions:
            Q = _gather(net, C, Cset, holes, D, *avoid)
            if Q is not None:
                for e in _region_loops(net, C, slot, Q, region):
                    if e.perm not in seen and e.movement():
                        seen.add(e.perm)
                        out.append(e)
            bar.advance()
    return out


def _rotation_on_cycle(net: _Net, cyc: Sequence[int], occ: set[int]) -> list[int]:
    """Letters moving each robot on the cycle ``cyc`` (vertices in cyclic
    order, at least one free) forward to the place of the next robot: the
    robots rotate by one place in their cyclic order.  Each robot steps
    towards its target whenever the vertex ahead is free; the robot behind a
    free vertex can always step, so this ends."""
    L = len(cyc)
    places = [i for i, v in enumerate(cyc) if v in occ]
    n = len(places)
    if n < 2 or n == L:
        return []
    cur = list(places)  # lifted positions
    goal = [places[(i + 1) % n] + (L if i == n - 1 else 0) for i in range(n)]
    taken = set(places)
    word: list[int] = []
    while cur != goal:
        moved = False
        for i in range(n):
            while cur[i] < goal[i] and (cur[i] + 1) % L not in taken:
                word += net.path_letters([cyc[cur[i] % L], cyc[(cur[i] + 1) % L]])
                taken.discard(cur[i] % L)
                cur[i] += 1
                taken.add(cur[i] % L)
                moved = True
        if not moved:
            raise AssertionError("rotation on a cycle stuck")
    return word


def _fundamental_cycles(net: _Net, Vc: np.ndarray) -> list[list[int]]:
    """The fundamental cycles of a BFS spanning tree of the component (one per
    edge off the tree: tree path + edge, short since BFS paths are shortest),
    vertices in cyclic order."""
    A = net.A
    root = int(Vc[0])
    order, pred = breadth_first_order(A, root, directed=False, return_predecessors=True)
    depth = np.zeros(net.N, dtype=np.int64)
    for v in order[1:]:
        depth[v] = depth[pred[v]] + 1
    out = []
    for a in order:
        a = int(a)
        for b in A.indices[A.indptr[a]:A.indptr[a + 1]].tolist():
            if b <= a or pred[a] == b or pred[b] == a:
                continue
            x, y, left, right = a, b, [a], [b]
            while x != y:
                if depth[x] >= depth[y]:
                    x = int(pred[x])
                    left.append(x)
                else:
                    y = int(pred[y])
                    right.append(y)
            out.append(left + right[-2::-1])
    out.sort(key=len)
    return out


def _cycle_rotations(net: _Net, Vc: np.ndarray, C: Sequence[int], max_cycles: int = 5000) -> list[_Elt]:
    """Loops at C rotating the robots of a cycle (the fundamental cycles of a
    BFS tree, any length) by one place, one free vertex gathered onto it
    first: long cycles of robots, the conjugators that carry 3-cycles along
    long paths (theta graphs) when the configurations are too many to
    enumerate."""
    Cset = set(C)
    holes = [int(v) for v in Vc if int(v) not in Cset]
    slot = {c: j for j, c in enumerate(C)}
    out = []
    for cyc in _fundamental_cycles(net, Vc)[:max_cycles]:
        Q = _gather(net, C, Cset, holes, cyc[:1])
        if Q is None:
            continue
        pos = _run_ordered(net, C, Q)
        L = _rotation_on_cycle(net, cyc, set(pos))
        if not L:
            continue
        word = _reduced(Q + L, [-x for x in reversed(Q)], invert=False)
        end = _run_ordered(net, C, word)
        out.append(_Elt(tuple(slot[p] for p in end), ("L", word), len(word)))
    return out


class _ExactLoops:
    """All generators of the loops at C (the Schreier generators of a BFS tree
    of the configuration graph, as :func:`_goal_loop_group`) in arrays: the
    robots' places per configuration as an int32 matrix and the generators'
    permutations computed in batches.  About 20x faster and smaller than the
    tuples of :func:`_goal_loop_group`, so the exact orbits and parity span
    reach ~10^5-10^6 configurations (10 x 10 grid with 3 free vertices)."""

    def __init__(self, net: _Net, Vc: np.ndarray, C: Sequence[int]):
        self.net = net
        self.k = k = len(C)
        Vset = set(int(v) for v in Vc)
        holes0 = tuple(sorted(Vset - set(C)))
        A = net.A
        nbrs = {v: A.indices[A.indptr[v]:A.indptr[v + 1]].tolist() for v in Vset}
        index = {holes0: 0}
        states = [holes0]
        parent, mover = [-1], [(-1, -1)]  # mover: the robot goes from u to h
        px, pu, ph, py = [], [], [], []
        with progress("unordered configurations", total=comb(len(Vc), len(holes0))) as bar:
            i = 0
            while i < len(states):
                H = states[i]
                for h in H:
                    for u in nbrs[h]:
                        if u in H:
                            continue
                        Hn = tuple(sorted([x for x in H if x != h] + [u]))
                        j = index.get(Hn)
                        if j is None:
                            index[Hn] = len(states)
                            states.append(Hn)
                            parent.append(i)
                            mover.append((u, h))
                        elif j < i and not (parent[i] == j and mover[i] == (h, u)):
                            px.append(i)
                            pu.append(u)
                            ph.append(h)
                            py.append(j)
                i += 1
                bar.advance()
        nS = len(states)
        pos = np.empty((nS, k), dtype=np.int32)
        inv = np.full((nS, net.N), -1, dtype=np.int32)
        pos[0] = C
        inv[0, list(C)] = np.arange(k)
        for X in range(1, nS):
            p = parent[X]
            u, h = mover[X]
            pos[X] = pos[p]
            inv[X] = inv[p]
            r = inv[p, u]
            pos[X, r] = h
            inv[X, u] = -1
            inv[X, h] = r
        self.pos, self.inv, self.parent, self.mover = pos, inv, parent, mover
        self.px, self.pu = np.asarray(px, dtype=np.int64), np.asarray(pu, dtype=np.int32)
        self.ph, self.py = np.asarray(ph, dtype=np.int32), np.asarray(py, dtype=np.int64)

    def batches(self, size: int = 20000):
        """(first index, permutations as rows) over all generators."""
        for a in range(0, len(self.px), size):
            b = min(a + size, len(self.px))
            P = self.pos[self.px[a:b]].copy()
            hit = P == self.pu[a:b, None]
            P[hit] = np.broadcast_to(self.ph[a:b, None], P.shape)[hit]
            yield a, np.take_along_axis(self.inv[self.py[a:b]], P.astype(np.int64), axis=1)

    def element(self, i: int) -> _Elt:
        def tree_word(X: int) -> list[int]:
            out = []
            while X > 0:
                u, h = self.mover[X]
                out.append(self.net.letters[u * self.net.N + h])
                X = self.parent[X]
            out.reverse()
            return out

        X, Y = int(self.px[i]), int(self.py[i])
        u, h = int(self.pu[i]), int(self.ph[i])
        w = tree_word(X) + [self.net.letters[u * self.net.N + h]]
        w = _reduced(w, tree_word(Y))
        perm = next(self._one(i))
        return _Elt(tuple(int(x) for x in perm), ("L", w), len(w))

    def covering(self, per_point: int = 8, first: int = 1000, chunk: int = 5000) -> list[int]:
        """Indices of generators with short words: the ``first`` shortest and,
        for every robot, ``per_point`` of the shortest that move it."""
        depth = np.zeros(len(self.parent), dtype=np.int64)
        for X in range(1, len(self.parent)):
            depth[X] = depth[self.parent[X]] + 1
        order = np.argsort(depth[self.px] + depth[self.py], kind="stable")
        count = np.zeros(self.k, dtype=np.int64)
        out: list[int] = []
        for a in range(0, len(order), chunk):
            idx = order[a:a + chunk]
            P = self.pos[self.px[idx]].copy()
            hit = P == self.pu[idx, None]
            P[hit] = np.broadcast_to(self.ph[idx, None], P.shape)[hit]
            B = np.take_along_axis(self.inv[self.py[idx]], P.astype(np.int64), axis=1)
            moved = B != np.arange(self.k)
            take = moved.any(axis=1) & ((moved & (count < per_point)).any(axis=1) | (len(out) < first))
            out += idx[take].tolist()
            count += moved[take].sum(axis=0)
            if (count >= per_point).all() and len(out) >= first:
                break
        return out

    def elements(self, which: Sequence[int] | None = None) -> list[_Elt]:
        """The generators that are not the identity (or those numbered
        ``which``), with their words."""
        N, letters = self.net.N, self.net.letters
        cache: dict[int, list[int]] = {0: []}

        def tree_word(X: int) -> list[int]:
            path = []
            while X not in cache:
                path.append(X)
                X = self.parent[X]
            w = cache[X]
            for Y in reversed(path):  # from the deepest known ancestor down
                u, h = self.mover[Y]
                w = w + [letters[u * N + h]]
                cache[Y] = w
            return w

        ident = tuple(range(self.k))
        out = []
        if which is None:
            rows = ((a + i, row) for a, B in self.batches() for i, row in enumerate(B.tolist()))
        else:
            rows = ((int(j), [int(x) for x in next(self._one(int(j)))]) for j in which)
        for j, row in rows:
            p = tuple(row)
            if p == ident:
                continue
            u, h = int(self.pu[j]), int(self.ph[j])
            w = tree_word(int(self.px[j])) + [letters[u * N + h]]
            w = _reduced(w, tree_word(int(self.py[j])))
            out.append(_Elt(p, ("L", w), len(w)))
        return out

    def _one(self, i: int):
        P = self.pos[self.px[i]].copy()
        P[P == self.pu[i]] = self.ph[i]
        yield self.inv[self.py[i], P]

    def orbit_labels(self) -> np.ndarray:
        k = self.k
        rows, cols = [np.arange(k)], [np.arange(k)]
        for _, B in self.batches():
            r, c = np.nonzero(B != np.arange(k))
            rows.append(c)
            cols.append(B[r, c])
        r, c = np.concatenate(rows), np.concatenate(cols)
        M = sp.csr_matrix((np.ones(len(r)), (r, c)), shape=(k, k))
        return connected_components(M, directed=False)[1]

    def sign_vectors(self, label: np.ndarray, B: np.ndarray) -> np.ndarray:
        """Row i, column o: whether permutation i is odd on orbit o (the number
        of its cycles there, by pointer doubling to each cycle's least point)."""
        k = self.k
        low = np.broadcast_to(np.arange(k), B.shape).copy()
        P = B.astype(np.int64)
        for _ in range(max(1, int(k).bit_length())):
            low = np.minimum(low, np.take_along_axis(low, P, axis=1))
            P = np.take_along_axis(P, P, axis=1)
        heads = (low == np.arange(k)).astype(np.int64)
        norb = int(label.max()) + 1
        onehot = np.zeros((k, norb), dtype=np.int64)
        onehot[np.arange(k), label] = 1
        cycles = heads @ onehot
        return ((onehot.sum(axis=0) - cycles) % 2).astype(bool)


def _tagged_orbits(net: _Net, Vc: np.ndarray, C: Sequence[int], max_cells: int = 10 ** 7):
    """The exact orbits of the group of loops at C without enumerating
    configurations, or None if the component is too big (N^2 > max_cells).

    Follow one robot (the others are indistinguishable for where it can go):
    while it stands at p the free vertices move freely inside each component
    of G - p (the unordered configurations of a connected graph are
    connected), so a state is p and the number of free vertices in each
    component of G - p.  It steps to a neighbour q when q's component K has
    a free vertex; then p is free, the free vertices outside K are in the
    component of G - q that holds p, and the other c - 1 of K may be placed
    anywhere in K - q beforehand: in any of its parts (components of G - q
    inside K, or the part joined to p), within their sizes.  Robot j can be
    taken to slot j' by a loop iff the state (C[j'], holes of C) is reached
    from (C[j], holes of C).  Moves are reversible, so the states fall into
    classes and the orbits are read off them.

    >>> from braidlang.families import star      # vertices 1, v, 2, 3
    >>> net = _net(star(3))
    >>> _tagged_orbits(net, np.arange(4), [0, 2]).tolist()     # v and 3 free
    [0, 0]
    >>> _tagged_orbits(net, np.arange(4), [0, 2, 3]).tolist()  # only v free
    [0, 1, 2]
    """
    N = net.N
    Vc = [int(v) for v in Vc]
    if len(Vc) ** 2 > max_cells:
        return None
    Vset = set(Vc)
    holes0 = sorted(Vset - set(C))
    m = len(holes0)
    A = net.A
    nbrs = {v: A.indices[A.indptr[v]:A.indptr[v + 1]].tolist() for v in Vc}
    comp: dict[int, np.ndarray] = {}
    for p in Vc:
        alive = np.zeros(N, dtype=bool)
        alive[Vc] = True
        alive[p] = False
        lab = connected_components(mask_adjacency(A, alive, net.rows), directed=False)[1].astype(np.int64)
        lab[~alive] = -1
        comp[p] = lab
    idx = np.arange(N)
    parts: dict[tuple[int, int], tuple[list[int], list[int]]] = {}

    def parts_of(p: int, q: int):
        key = (p, q)
        if key not in parts:
            inside = (comp[p] == comp[p][q]) & (idx != q)
            vals, sizes = np.unique(comp[q][inside], return_counts=True)
            parts[key] = (vals.tolist(), sizes.tolist())
        return parts[key]

    def state(p: int, holes: Iterable[int]):
        cnt: dict[int, int] = {}
        for h in holes:
            c = int(comp[p][h])
            cnt[c] = cnt.get(c, 0) + 1
        return p, tuple(sorted(cnt.items()))

    def spread(n: int, vals: list[int], sizes: list[int], i: int = 0):
        """All ways to put n free vertices into the parts vals[i:]."""
        if n == 0:
            yield ()
            return
        for j in range(i, len(vals)):
            for rest in spread(n - 1, vals, sizes, j):
                yield ((vals[j],) + rest)

    cls: dict = {}
    starts = [state(c, holes0) for c in C]
    for s0 in starts:
        if s0 in cls:
            continue
        cls[s0] = s0
        stack = [s0]
        while stack:
            p, d = stack.pop()
            dd = dict(d)
            for q in nbrs[p]:
                K = int(comp[p][q])
                c = dd.get(K, 0)
                if c == 0:
                    continue
                P = int(comp[q][p])
                vals, sizes = parts_of(p, q)
                cap = dict(zip(vals, sizes))
                base = m - c + 1
                for put in spread(c - 1, vals, sizes):
                    new: dict[int, int] = {P: base}
                    ok = True
                    for x in put:
                        new[x] = new.get(x, 0) + 1
                        if new[x] - (base if x == P else 0) > cap[x]:
                            ok = False
                            break
                    if not ok:
                        continue
                    t = (q, tuple(sorted(new.items())))
                    if t not in cls:
                        cls[t] = s0
                        stack.append(t)
    return np.array([starts.index(cls[s]) for s in starts])


def _exact_decision(net: _Net, Vc: np.ndarray, C: Sequence[int], target: tuple,
                    have: Sequence[_Elt]):
    """Orbits and parity span of all loops at C (:class:`_ExactLoops`):
    ("orbit", slot) or ("parity", None) if ``target`` is not a loop, else
    ("ok", (label, elements)): the exact orbit labels and a few generators (with
    words) that join the orbits of ``have`` into the exact ones and span the
    parities, enough for :func:`_construct`."""
    ex = _ExactLoops(net, Vc, C)
    k = ex.k
    label = ex.orbit_labels()
    for j, x in enumerate(target):
        if label[j] != label[x]:
            return "orbit", j
    roots = sorted(set(label.tolist()))
    relabel = {r: i for i, r in enumerate(roots)}
    lab = np.array([relabel[int(x)] for x in label])
    bit = {i: i for i in range(len(roots))}
    want = _sign_vector(target, lab, bit)
    comp = _orbit_labels(k, (e.perm for e in have)) if have else np.arange(k)
    parent = list(range(k))

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for j in range(k):
        parent[find(j)] = find(int(comp[j]))
    chosen: list[int] = []
    basis: dict[int, int] = {}  # leading bit -> vector
    rank = int((np.bincount(lab) >= 2).sum())  # the most the parities can span
    for a, B in ex.batches():
        cj = np.array([find(j) for j in range(k)])
        if len(basis) == rank and len(set(cj.tolist())) == len(roots):
            break  # the orbits are joined and the parities spanned: nothing more to learn
        # joins of the orbits so far
        joins = np.flatnonzero((cj[B] != cj[None, :]).any(axis=1))
        for i in joins.tolist():
            row = B[i]
            new = False
            for j in range(k):
                x, y = find(j), find(int(row[j]))
                if x != y:
                    parent[x] = y
                    new = True
            if new:
                chosen.append(a + i)
        if len(basis) == rank:
            continue
        sv = ex.sign_vectors(lab, B)
        rows, first = np.unique(sv, axis=0, return_index=True)
        for row, i in zip(rows, first.tolist()):
            v = int.from_bytes(np.packbits(row, bitorder="little").tobytes(), "little")
            while v:
                h = v.bit_length() - 1
                if h not in basis:
                    basis[h] = v
                    chosen.append(a + i)
                    break
                v ^= basis[h]
    v = want
    while v:
        h = v.bit_length() - 1
        if h not in basis:
            return "parity", None
        v ^= basis[h]
    return "ok", (lab, ex.elements(sorted(set(chosen) | set(ex.covering()))), ex)


def _loop_word(net: _Net, Vc: np.ndarray, S: Sequence[int], T: Sequence[int], limit: int,
               group_robots: int = 32, R: Sequence[int] | None = None,
               exact_cells: int = 4 * 10 ** 7):
    """The ordered motion from S to T by the group of loops at the goal set:
    ("word", letters), ("no", reason) or ("undecided", reason).

    After an unordered motion W0 to the set T the robots stand permuted; an
    ordered motion exists iff that permutation is a loop at T (the
    definition, on every connected graph).  In order:

    1. Local loops (:func:`_local_loops`): if the permutation preserves their
       orbits, its parities lie in their span and every orbit it moves has a
       base of 3-cycles, :func:`_construct` builds it.  Any word returned is
       a product of loops whose permutations are tracked exactly, so a
       "word" answer is always right.
    2. At most ``limit`` sets of free vertices: all the generators
       (:class:`_ExactLoops`, Schreier generators of a BFS tree of the
       configuration graph) give the exact orbits and GF(2) parity span;
       "no" answers come only from here or step 3 and name the obstruction.
       The construction is retried with them.  If an orbit still has no
       base of 3-cycles, Schreier-Sims with Minkwitz words decides (at most
       ``group_robots`` robots): the case of groups that contain no 3-cycle
       at all (a group containing one and acting primitively contains
       Alt(orbit), Jordan), on 2-connected graphs only Wilson's theta_0 with
       one free vertex (PGL(2, 5) on 6 robots).
    3. More than ``limit`` sets: local loops, rotations of cycles and the
       loops closing in a ball of ``limit`` configurations; if they fail and
       C(N, free) * (robots + N) <= ``exact_cells``, the generators in
       arrays decide as in 2.

    In step 3 the exact orbits come first, from :func:`_tagged_orbits`
    (one robot followed through states "its place, free vertices per
    component of G minus it", N^2 <= 10^7): a robot outside its orbit is an
    exact "no" at any number of configurations.

    "undecided" remains only (a) when C(N, free) * (robots + N) exceeds
    ``exact_cells`` (e.g. 10^3 vertices with 3 free), the orbits allow the
    permutation and the loops of step 3 do not realise it (by Kornhauser-Miller-Spirakis they do
    always exist on a 2-connected graph that is not a cycle with 2 or more
    free vertices, but we have no proof that our local loops generate them;
    trees and long bridges are where they may not), or (b) when an orbit of
    more than ``group_robots`` robots has no 3-cycle found although the
    group has one (not seen on the bench and test corpus).

    >>> from braidlang.families import grid      # 2 x 3, bipartite
    >>> net = _net(grid(2, 3))
    >>> _loop_word(net, np.arange(6), [0, 1, 2, 3, 4], [1, 0, 2, 3, 4], 100)[1][:41]
    'the permutation has the wrong parity: eve'
    >>> kind, w = _loop_word(net, np.arange(6), [0, 1, 2, 3, 4], [1, 2, 0, 3, 4], 100)
    >>> kind, _run_ordered(net, [0, 1, 2, 3, 4], w)
    ('word', [1, 2, 0, 3, 4])
    """
    R = list(range(len(S))) if R is None else R
    C = sorted(T)
    k = len(C)
    m = len(Vc) - k
    W0 = _slide_pairs(net, S, _matching(net, S, T)[0])
    pos = _run_ordered(net, S, W0)
    slot = {c: j for j, c in enumerate(C)}
    robot_at = {p: r for r, p in enumerate(pos)}
    target = tuple(slot[T[robot_at[c]]] for c in C)

    def orbit_message(j: int) -> str:
        r = R[robot_at[C[j]]]
        return f"robot {r + 1} can never reach its goal: no loop of robots moves it there"

    parity_message = ("the permutation has the wrong parity: every loop of the robots is an even "
                      "permutation on some class of robots where an odd one is required")

    def run(letters: list[int]) -> tuple:
        return tuple(slot[p] for p in _run_ordered(net, C, letters))

    def word(plan) -> tuple[str, list[int]]:
        node = None
        for e in plan:
            node = _wmul(node, e.node)
        return "word", _reduced(W0, _expand(node), invert=False)

    if target == tuple(range(k)):
        return "word", W0
    total = comb(len(Vc), m)
    if total <= limit:
        # few configurations: the exact orbits and parities first (a "no" needs
        # nothing else), then local loops with the generators that join them
        kind, val = _exact_decision(net, Vc, C, target, ())
        if kind == "orbit":
            return "no", orbit_message(val)
        if kind == "parity":
            return "no", parity_message
        label, extra, ex = val
        local = _local_loops(net, Vc, C)
        for elements in (local + extra, local + ex.elements()):
            plan = _construct(k, elements, target, label)
            if isinstance(plan, list):
                return word(plan)
        # orbits without a base of 3-cycles: Schreier-Sims on them and the signs
        plan = _construct_exceptional(k, elements, target, label, run)
        if isinstance(plan, list):
            return word(plan)
        if plan == "group":
            return "no", ("the permutation is not in the group of loops at the goal positions "
                          "(computed exactly: Schreier-Sims on the orbits without 3-cycles)")
        # an orbit without a base of 3-cycles: decide by Schreier-Sims
        if k > group_robots:
            return "undecided", (f"the group of loops has an orbit without 3-cycles found, and {k} "
                                 f"robots are more than {group_robots} for Schreier-Sims")
        w = _group_word(net, Vc, S, T, limit)
        if w is None:
            return "no", ("the permutation is not in the group of loops at the goal positions "
                          "(computed exactly)")
        if w == "undecided":
            return "undecided", "Minkwitz' method did not find words for the group of loops"
        return "word", w
    # many configurations: the exact orbits by following one robot
    tagged = _tagged_orbits(net, Vc, C)
    if tagged is not None:
        for j, x in enumerate(target):
            if tagged[j] != tagged[x]:
                return "no", orbit_message(j)
    local = _local_loops(net, Vc, C)
    if local:
        plan = _construct(k, local, target, _orbit_labels(k, (e.perm for e in local)))
        if isinstance(plan, list):
            return word(plan)
    ball = _goal_loop_group(net, Vc, C, limit, chain=False, partial=True)
    more = local + _cycle_rotations(net, Vc, C) + [_Elt(p, ("L", w), len(w)) for p, w in ball.pool]
    plan = _construct(k, more, target, _orbit_labels(k, (e.perm for e in more)))
    if isinstance(plan, list):
        return word(plan)
    if total * (k + net.N) <= exact_cells:
        kind, val = _exact_decision(net, Vc, C, target, more)
        if kind == "orbit":
            return "no", orbit_message(val)
        if kind == "parity":
            return "no", parity_message
        label, extra, _ = val
        plan = _construct(k, more + extra, target, label)
        if isinstance(plan, list):
            return word(plan)
        plan = _construct_exceptional(k, more + extra, target, label, run)
        if isinstance(plan, list):
            return word(plan)
        return "undecided", (f"the group of loops has an orbit without 3-cycles found "
                             f"({k} robots, {total} sets of free vertices)")
    return "undecided", (f"the loops near essential vertices and cycles do not realise the "
                         f"permutation, and the {total} sets of free vertices are more than "
                         f"{limit} to compute all loops")

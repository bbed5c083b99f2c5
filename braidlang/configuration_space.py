"""Discrete configuration spaces ``UD(G, n)`` and ``OD(G, n)`` as cube complexes (MATH.md 1).

A k-cube is a choice of n cells of G (vertices or edges) with pairwise disjoint
closures, k of them edges; for ``OD`` the cells are assigned to robots 1..n.

**Cell representation.**  A cube is a tuple of n *items*: a vertex is its index
``i >= 0``, an edge k is ``~k`` (that is ``-k - 1``, always negative).  For
``UD`` the tuple is sorted (so edges, most negative first, then vertices); for
``OD`` item r is the cell of robot r + 1.  0-cubes are the configurations:
tuples of vertex indices, sorted for ``UD``, by robot for ``OD`` (the
:class:`~braidlang.motion.Motion` convention).

A 1-cell at a configuration is named by a step: the Motion letter ``+(k+1)``
(the robot at ``ends[k][0]`` moves to ``ends[k][1]``) or ``-(k+1)``.

>>> from braidlang.families import star
>>> X = ConfigurationSpace(star(3), 2)          # UD(T, 2) for the triod: a hexagon
>>> [X.count_cells(k) for k in range(3)], X.euler_characteristic(), X.num_components()
([6, 6, 0], 0, 1)
"""
from __future__ import annotations

import heapq
from collections import deque
from itertools import combinations, permutations
from math import comb, factorial
from typing import Iterable, Iterator, Sequence

from .english import counted
from .graph import Graph
from .motion import normalize_config
from .progress import progress

Config = tuple[int, ...]
Cell = tuple[int, ...]


def cell_edges(cell: Cell) -> list[int]:
    """The edges of G in a cube (as edge indices), in item order."""
    return [~x for x in cell if x < 0]


def cell_vertices(cell: Cell) -> list[int]:
    """The vertices of G in a cube, in item order."""
    return [x for x in cell if x >= 0]


class ConfigurationSpace:
    """``UD(G, n)`` (``ordered=False``) or ``OD(G, n)`` as a cube complex.

    >>> from braidlang.families import complete_graph
    >>> X = ConfigurationSpace(complete_graph(5), 2, ordered=True)
    >>> X.euler_characteristic(), X.dimension()    # a closed surface of genus 6
    (-10, 2)
    """

    def __init__(self, graph: Graph, n: int, ordered: bool = False):
        if n < 0:
            raise ValueError(f"the number of robots must be >= 0, got {n}")
        self.graph = graph
        self.n = int(n)
        self.ordered = bool(ordered)
        g = graph
        # positive letters leave a vertex at its tail; negative ones at its head
        self._out: list[list[int]] = [[] for _ in g.vertices]
        for k, (u, v) in enumerate(g.ends):
            self._out[u].append(k + 1)
            if u != v:
                self._out[v].append(-(k + 1))
        self._labels: dict[Config, int] | None = None
        self._count_cache: dict[int, int] | None = None

    def __repr__(self) -> str:
        kind = "OD" if self.ordered else "UD"
        return f"<{kind}(G, {self.n}) for {self.graph!r}>"

    # ----------------------------------------------------------------- cells
    def cells(self, k: int) -> Iterator[Cell]:
        """Every k-cube, lazily (see the module docstring for the representation).

        >>> from braidlang.families import path_graph
        >>> list(ConfigurationSpace(path_graph(2), 2).cells(1))   # edge ~0 with vertex 2, edge ~1 with 0
        [(-1, 2), (-2, 0)]
        """
        g, n = self.graph, self.n
        if k < 0 or k > n:
            return
        for es in self._edge_sets(k):
            used = set()
            for e in es:
                used.update(g.ends[e])
            free = [i for i in range(len(g.vertices)) if i not in used]
            for vs in combinations(free, n - k):
                items = [~e for e in es] + list(vs)
                if self.ordered:
                    yield from permutations(items)
                else:
                    yield tuple(sorted(items))

    def _edge_sets(self, k: int) -> Iterator[tuple[int, ...]]:
        """Sets of k edges with pairwise disjoint closures, in increasing order."""
        ends = self.graph.ends
        m = len(ends)

        def rec(start: int, chosen: list[int], used: set[int]) -> Iterator[tuple[int, ...]]:
            if len(chosen) == k:
                yield tuple(chosen)
                return
            for e in range(start, m - (k - len(chosen)) + 1):
                a, b = ends[e]
                if a in used or b in used:
                    continue
                chosen.append(e)
                used.add(a)
                used.add(b)
                yield from rec(e + 1, chosen, used)
                chosen.pop()
                used.discard(a)
                used.discard(b)

        yield from rec(0, [], set())

    def count_cells(self, k: int) -> int:
        """The number of k-cubes, without listing them: a frontier dynamic
        programme counts the sets of edges with pairwise disjoint closures by
        (non-loop edges, loops), then the free vertices are chosen by a binomial.
        The work per vertex is the number of covered subsets (at most 2n
        vertices) of the frontier, so it is exponential only in the frontier
        width of the vertex order (about the pathwidth): well under a second
        for hundreds of vertices of trees, grids, complete graphs; about 10 s
        for a random graph with 200 vertices, 300 edges and n = 3.

        >>> from braidlang.families import complete_bipartite_graph
        >>> X = ConfigurationSpace(complete_bipartite_graph(3, 3), 2, ordered=True)
        >>> [X.count_cells(k) for k in range(3)]
        [30, 72, 36]
        """
        if self._count_cache is None:
            self._count_cache = {}
            m = _matching_counts(self.graph, self.n)
            nv = len(self.graph.vertices)
            mult = factorial(self.n) if self.ordered else 1
            for (a, b), c in m.items():
                j = a + b
                free = nv - 2 * a - b
                if free >= self.n - j:
                    self._count_cache[j] = self._count_cache.get(j, 0) + c * comb(free, self.n - j) * mult
        if k < 0 or k > self.n:
            return 0
        return self._count_cache.get(k, 0)

    def cell_counts(self) -> list[int]:
        """``[count_cells(0), ..., count_cells(dimension())]``."""
        return [self.count_cells(k) for k in range(self.dimension() + 1)]

    def num_cells(self) -> int:
        """The number of cubes of all dimensions."""
        return sum(self.count_cells(k) for k in range(self.n + 1))

    def dimension(self) -> int:
        """The largest k with a k-cube (-1 for the empty space)."""
        for k in range(self.n, -1, -1):
            if self.count_cells(k):
                return k
        return -1

    def euler_characteristic(self) -> int:
        """Sum of (-1)^k times the number of k-cubes."""
        return sum((-1) ** k * self.count_cells(k) for k in range(self.n + 1))

    # --------------------------------------------------------- 0- and 1-cells
    def num_configurations(self) -> int:
        return self.count_cells(0)

    def configurations(self) -> Iterator[Config]:
        """The 0-cubes, in lexicographic order of vertex indices."""
        nv = len(self.graph.vertices)
        if self.ordered:
            return permutations(range(nv), self.n)
        return combinations(range(nv), self.n)

    def normalize(self, config: Iterable) -> Config:
        """A configuration given by names or indices, as indices (sorted for UD)."""
        c = normalize_config(self.graph, config, self.ordered)
        if len(c) != self.n:
            raise ValueError(f"a configuration of {counted(self.n, 'robot')} is needed, got {len(c)}")
        return c

    def neighbours(self, config: Iterable) -> list[tuple[int, Config]]:
        """The 1-cells at ``config`` as ``(letter, other configuration)`` pairs
        (a loop edge of G gives two letters, both back to ``config``).

        >>> from braidlang.families import path_graph
        >>> ConfigurationSpace(path_graph(2), 2).neighbours((0, 1))    # vertices 1, 2, 3
        [(2, (0, 2))]
        """
        return self._neighbours(self.normalize(config))

    def _neighbours(self, c: Config) -> list[tuple[int, Config]]:
        ends = self.graph.ends
        occ = set(c)
        out = []
        for r, p in enumerate(c):
            for x in self._out[p]:
                u, v = ends[x - 1] if x > 0 else ends[-x - 1]
                q = v if x > 0 else u
                if q == p:
                    out.append((x, c))
                    out.append((-x, c))
                elif q not in occ:
                    out.append((x, self._move(c, r, q)))
        return out

    def _move(self, c: Config, r: int, q: int) -> Config:
        """``c`` with its robot number r (position in the tuple) moved to q."""
        if self.ordered:
            return c[:r] + (q,) + c[r + 1:]
        rest = c[:r] + c[r + 1:]
        # insertion keeps the tuple sorted without a full sort
        i = 0
        while i < len(rest) and rest[i] < q:
            i += 1
        return rest[:i] + (q,) + rest[i:]

    def step(self, c: Config, x: int) -> Config:
        """The configuration after the step with letter x from c (no checks)."""
        u, v = self.graph.ends[abs(x) - 1]
        if x < 0:
            u, v = v, u
        if u == v:
            return c
        return self._move(c, c.index(u), v)

    # ------------------------------------------------------------ components
    def component_configurations(self, config: Iterable) -> list[Config]:
        """The configurations of the component of ``config``, in BFS order from it."""
        c0 = self.normalize(config)
        seen = {c0}
        order = [c0]
        queue = deque([c0])
        while queue:
            c = queue.popleft()
            for _, d in self._neighbours(c):
                if d not in seen:
                    seen.add(d)
                    order.append(d)
                    queue.append(d)
        return order

    def _component_labels(self) -> dict[Config, int]:
        if self._labels is None:
            labels: dict[Config, int] = {}
            comp = 0
            for c0 in self.configurations():
                if c0 in labels:
                    continue
                labels[c0] = comp
                stack = [c0]
                while stack:
                    c = stack.pop()
                    for _, d in self._neighbours(c):
                        if d not in labels:
                            labels[d] = comp
                            stack.append(d)
                comp += 1
            self._labels = labels
        return self._labels

    def num_components(self) -> int:
        """The number of path components of the space."""
        labels = self._component_labels()
        return max(labels.values()) + 1 if labels else 0

    def component_of(self, config: Iterable) -> int:
        """The label (0, 1, ... in order of least configuration) of the component of ``config``."""
        return self._component_labels()[self.normalize(config)]

    def components(self) -> list[list[Config]]:
        """The configurations of each component, components in label order."""
        out: list[list[Config]] = [[] for _ in range(self.num_components())]
        for c, l in self._component_labels().items():
            out[l].append(c)
        for lst in out:
            lst.sort()
        return out

    def base_configuration(self) -> Config:
        """The canonical base point: robots at the first n vertices (in order for OD)."""
        if len(self.graph.vertices) < self.n:
            raise ValueError(f"{counted(self.n, 'robot')} do{'es' if self.n == 1 else ''} not fit on "
                             f"{counted(len(self.graph.vertices), 'vertex', 'vertices')}")
        return tuple(range(self.n))

    # ------------------------------------------------------------- 2-cells
    def two_skeleton(self, base: Iterable | None = None) -> "TwoSkeleton":
        """The indexed 2-skeleton of the component of ``base`` (default
        :meth:`base_configuration`)."""
        b = self.base_configuration() if base is None else self.normalize(base)
        return TwoSkeleton(self, b)

    def squares_at(self, c: Config) -> list[tuple[int, int]]:
        """The 2-cubes whose *canonical corner* is c: pairs ``(x, y)`` of positive
        letters of two different robots of c with disjoint closures, x < y.  A
        square is listed at exactly one corner: both robots at the tails of their
        edges.  Its boundary from c is ``x, y, x^-1, y^-1``.

        >>> from braidlang.families import path_graph
        >>> ConfigurationSpace(path_graph(3), 2).squares_at((0, 2))   # edges 0 and 2
        [(1, 3)]
        """
        ends = self.graph.ends
        occ = set(c)
        moves = []  # (letter, tail, head) of positive letters whose head is free
        for p in c:
            for x in self._out[p]:
                if x > 0:
                    h = ends[x - 1][1]
                    if h == p or h not in occ:
                        moves.append((x, p, h))
        out = []
        for i in range(len(moves)):
            x, p, h = moves[i]
            for j in range(i + 1, len(moves)):
                y, q, k = moves[j]
                if q != p and k != h and k != p and h != q:
                    out.append((x, y) if x < y else (y, x))
        out.sort()
        return out


class TwoSkeleton:
    """The 2-skeleton of the component of ``base`` in a :class:`ConfigurationSpace`,
    indexed for fast walking: configurations (``configs[0]`` is the base, the rest
    in BFS order), 1-cells (``tail[c]``, ``head[c]``, positive ``letter[c]``) and
    squares, each a 4-tuple of *signed cells* ``+-(c+1)`` read around its boundary.

    >>> from braidlang.families import star
    >>> S = ConfigurationSpace(star(3), 2).two_skeleton((0, 1))
    >>> len(S.configs), S.num_cells, len(S.squares)
    (6, 6, 0)
    """

    def __init__(self, space: ConfigurationSpace, base: Config):
        self.space = space
        self.configs: list[Config] = [base]
        self.index: dict[Config, int] = {base: 0}
        self.tail: list[int] = []
        self.head: list[int] = []
        self.letter: list[int] = []
        M = 2 * len(space.graph.edges) + 1
        self._M = M
        at: dict[int, int] = {}  # config index * M + positive letter -> 1-cell
        configs, index = self.configs, self.index
        # (letter, other end) of each step leaving a vertex; a loop once, as +
        moves: list[list[tuple[int, int]]] = [[] for _ in space.graph.vertices]
        for k, (u, v) in enumerate(space.graph.ends):
            moves[u].append((k + 1, v))
            if u != v:
                moves[v].append((-(k + 1), u))
        ordered = space.ordered
        tail, head, letters = self.tail, self.head, self.letter
        # a bar on stderr, terminals only (~60 ns an advance)
        with progress("configurations", total=space.num_configurations()) as bar:
            i = 0
            while i < len(configs):  # BFS, inlined (the hot loop); configs grows behind us
                c = configs[i]
                for r, p in enumerate(c):
                    for x, q in moves[p]:
                        if q == p:
                            j = i
                        elif q in c:
                            continue
                        else:
                            if ordered:
                                d = c[:r] + (q,) + c[r + 1:]
                            else:
                                d = tuple(sorted(c[:r] + (q,) + c[r + 1:]))
                            j = index.get(d)
                            if j is None:
                                j = index[d] = len(configs)
                                configs.append(d)
                        if x > 0:
                            at[i * M + x] = len(tail)
                            tail.append(i)
                            head.append(j)
                            letters.append(x)
                i += 1
                bar.advance()
        self._at = at
        # squares at their canonical corner (both robots at tails), as in
        # ConfigurationSpace.squares_at but read off the 1-cells already indexed
        ends = space.graph.ends
        out: list[list[int]] = [[] for _ in configs]
        for c, t in enumerate(self.tail):
            out[t].append(c)
        letter, head = self.letter, self.head
        squares = self.squares = []
        with progress("squares", total=len(configs)) as bar:
            for i in range(len(configs)):
                bar.advance()
                cells = out[i]
                for ai in range(len(cells)):
                    a = cells[ai]
                    x = letter[a]
                    p, h = ends[x - 1]
                    for d in cells[ai + 1:]:
                        y = letter[d]
                        q, k = ends[y - 1]
                        if p != q and h != k and h != q and k != p:
                            if y < x:
                                a2, d2, x2, y2 = d, a, y, x
                            else:
                                a2, d2, x2, y2 = a, d, x, y
                            squares.append((a2 + 1, at[head[a2] * M + y2] + 1,
                                            -(at[head[d2] * M + x2] + 1), -(d2 + 1)))

    @property
    def num_cells(self) -> int:
        """The number of 1-cells."""
        return len(self.tail)

    def locate(self, i: int, x: int) -> tuple[int, int]:
        """``(signed cell, next configuration index)`` of the step with letter x
        from configuration index i."""
        if x > 0:
            c = self._at[i * self._M + x]
            return c + 1, self.head[c]
        j = self.index[self.space.step(self.configs[i], x)]
        c = self._at[j * self._M - x]
        return -(c + 1), j

    def signed_letter(self, s: int) -> int:
        """The Motion letter of a signed cell traversed in its direction."""
        x = self.letter[abs(s) - 1]
        return x if s > 0 else -x

    def cells_of(self, start: int, word) -> list[int]:
        """The signed cells a motion's word passes through from configuration index ``start``."""
        out = []
        i = start
        for x in word:
            s, i = self.locate(i, x)
            out.append(s)
        return out

    def spanning_tree(self, allowed=None) -> list[int]:
        """A BFS spanning tree from the base over the allowed 1-cells (all by
        default): ``parent[v]`` is the signed cell stepping into v from its parent
        (0 at the base)."""
        nv = len(self.configs)
        adj: list[list[int]] = [[] for _ in range(nv)]
        for c in range(len(self.tail)):
            if allowed is None or allowed[c]:
                adj[self.tail[c]].append(c + 1)
                adj[self.head[c]].append(-(c + 1))
        parent = [None] * nv
        parent[0] = 0
        queue = [0]
        for v in queue:
            for s in adj[v]:
                w = self.head[s - 1] if s > 0 else self.tail[-s - 1]
                if parent[w] is None:
                    parent[w] = s
                    queue.append(w)
        if any(p is None for p in parent):
            raise ValueError("the allowed 1-cells do not connect the component")
        return parent

    def tree_path(self, parent: list[int], v: int) -> list[int]:
        """Motion letters of the tree path from the base to configuration index v."""
        out = []
        while v != 0:
            s = parent[v]
            out.append(self.signed_letter(s))
            v = self.tail[s - 1] if s > 0 else self.head[-s - 1]
        out.reverse()
        return out

    def describe_cell(self, c: int) -> str:
        """What 1-cell c does, e.g. ``the robot at v moves along edge 1 to 2; the
        others stay at 3`` (for OD: ``robot 2 moves ...; robot 1 stays at 3``)."""
        g = self.space.graph
        x = self.letter[c]
        k = x - 1
        u, v = g.ends[k]
        cfg = self.configs[self.tail[c]]
        if self.space.ordered:
            r = cfg.index(u)
            what = (f"robot {r + 1} runs around loop edge {k} at {g.name(u)}" if u == v
                    else f"robot {r + 1} moves along edge {k} from {g.name(u)} to {g.name(v)}")
            rest = [f"robot {j + 1} at {g.name(p)}" for j, p in enumerate(cfg) if j != r]
            return what + (f"; {', '.join(rest)} stay{'s' if len(rest) == 1 else ''}" if rest else "")
        what = (f"the robot at {g.name(u)} runs around loop edge {k}" if u == v
                else f"the robot at {g.name(u)} moves along edge {k} to {g.name(v)}")
        rest = [g.name(p) for p in cfg if p != u]
        return what + (f"; the other{'s' if len(rest) > 1 else ''} stay{'' if len(rest) > 1 else 's'} "
                       f"at {', '.join(rest)}" if rest else "")


# ---------------------------------------------------------------- counting
def _vertex_order(graph: Graph) -> list[int]:
    """A vertex order with a small frontier: the better of a depth-first order
    (good on trees, where the frontier is a root path) and a greedy order that
    places the vertex with most neighbours already placed."""
    nv = len(graph.vertices)
    nbrs: list[list[int]] = [[] for _ in range(nv)]
    for u, v in graph.ends:
        if u != v:
            nbrs[u].append(v)
            nbrs[v].append(u)
    dfs: list[int] = []
    seen = [False] * nv
    for s in range(nv):
        if seen[s]:
            continue
        stack = [s]
        while stack:
            i = stack.pop()
            if seen[i]:
                continue
            seen[i] = True
            dfs.append(i)
            stack.extend(j for j in reversed(nbrs[i]) if not seen[j])
    placed = [False] * nv
    score = [0] * nv
    greedy = []
    heap = [(0, len(nbrs[i]), i) for i in range(nv)]  # (-score, degree, vertex), lazily updated
    heapq.heapify(heap)
    while heap:
        sc, _, best = heapq.heappop(heap)
        if placed[best] or -sc != score[best]:
            continue
        placed[best] = True
        greedy.append(best)
        for j in nbrs[best]:
            if not placed[j]:
                score[j] += 1
                heapq.heappush(heap, (-score[j], len(nbrs[j]), j))
    return min((dfs, greedy), key=lambda o: _frontier_width(o, nbrs))


def _frontier_width(order: list[int], nbrs: list[list[int]]) -> int:
    pos = {v: t for t, v in enumerate(order)}
    last = [max([pos[v]] + [pos[j] for j in nbrs[v]]) for v in range(len(order))]
    events = [0] * (len(order) + 1)
    for v in range(len(order)):
        events[pos[v]] += 1
        events[last[v] + 1] -= 1
    width = cur = 0
    for t in range(len(order)):
        cur += events[t]
        width = max(width, cur)
    return width


def _matching_counts(graph: Graph, kmax: int) -> dict[tuple[int, int], int]:
    """``{(a, b): number of sets of a non-loop edges and b loops with pairwise
    disjoint closures}`` for a + b <= kmax.  Frontier DP: vertices are placed one
    by one; the state is the set of placed vertices with unplaced neighbours that
    are already covered (at most 2*kmax of them)."""
    nv = len(graph.vertices)
    order = _vertex_order(graph)
    pos = {v: t for t, v in enumerate(order)}
    loops = [0] * nv
    mult: dict[tuple[int, int], int] = {}
    for u, v in graph.ends:
        if u == v:
            loops[u] += 1
        else:
            key = (u, v) if pos[u] < pos[v] else (v, u)
            mult[key] = mult.get(key, 0) + 1
    last = [pos[v] for v in range(nv)]  # the position of the last neighbour of each vertex
    earlier = [[] for _ in range(nv)]  # (earlier neighbour, number of parallel edges)
    for (u, v), c in mult.items():
        earlier[v].append((u, c))
        last[u] = max(last[u], pos[v])
        last[v] = max(last[v], pos[u])
    retire_at: list[list[int]] = [[] for _ in range(nv)]
    for v in range(nv):
        retire_at[last[v]].append(v)

    def add(table: dict, key: frozenset, poly: dict, da: int, db: int, factor: int) -> None:
        tgt = table.setdefault(key, {})
        for (a, b), c in poly.items():
            if a + da + b + db <= kmax:
                kk = (a + da, b + db)
                tgt[kk] = tgt.get(kk, 0) + c * factor

    states: dict[frozenset, dict[tuple[int, int], int]] = {frozenset(): {(0, 0): 1}}
    for t, v in enumerate(order):
        new: dict[frozenset, dict[tuple[int, int], int]] = {}
        for S, poly in states.items():
            add(new, S, poly, 0, 0, 1)
            if loops[v]:
                add(new, S | {v}, poly, 0, 1, loops[v])
            for u, c in earlier[v]:
                if u not in S:
                    add(new, S | {u, v}, poly, 1, 0, c)
        if retire_at[t]:
            gone = set(retire_at[t])
            merged: dict[frozenset, dict[tuple[int, int], int]] = {}
            for S, poly in new.items():
                add(merged, S - gone, poly, 0, 0, 1)
            new = merged
        states = {S: p for S, p in new.items() if p}
    total: dict[tuple[int, int], int] = {}
    for poly in states.values():
        for key, c in poly.items():
            total[key] = total.get(key, 0) + c
    return total

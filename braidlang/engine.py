"""Kurlin's algorithm: ``B_n(G) = pi_1 UD(G, n)`` built edge by edge (MATH.md 3, 4).

For a connected subgraph H with last edge e = (u, v) in the construction order,

    UD(H, k) = UD(H - e, k)  u  UD(H - Nbhd(e), k-1) x closed(e)

is a graph of spaces.  Its vertex spaces X_a are the components of
``UD(H - e, k)``: distributions of the k robots over the one or two components
of H - e, each a product of smaller connected subproblems.  Its edge spaces Y_b
are the components of ``UD(H - Nbhd(e), k-1)``: distributions of k-1 robots over
the components of H - Nbhd(e), again products.  Y_b x e joins the X containing
``Y_b + u`` to the X containing ``Y_b + v``.

Everything lives in the ambient graph: a subproblem is (vertex set, edge set,
k) of ambient indices and its loops are ambient motions (letter words).  Each
connected subproblem S has a base configuration and a *tree path* ``P_S(x)``
from its base to every configuration x, defined recursively (no search):
``P_S(x) = T_a . P_{X_a}(x)`` where T_a is the path from the base to the base
of x's vertex space through the spanning tree of the graph of components, and
the path in a product is the concatenation of the factors' tree paths.  These
tree paths serve as the connecting motions of the graph of groups, so no motion
planner is needed, and they make rewriting local: every *step* s: x -> y of
``UD(H, k)`` gets the word of the loop ``P(x) s P(y)^-1`` (memoized), and the
word of any loop is the product of its steps' words.

* a step along an edge f != e stays in a vertex space X_a: it is the word of
  the projected step in the factor that contains f, renumbered;
* a crossing of e at ``c + u`` (c in Y_b, with base c_b) is homotopic through
  the cylinder Y_b x e to ``(q+u)^-1 . (c_b x e) . (q+v)`` for the tree path
  q = P_{Y_b}(c), so its word is ``W(q+u)^-1 . t_b . W(q+v)`` where t_b is the
  stable letter of Y_b (trivial on tree edges of the graph of components).

Relators: the factors' relators, commutators between generators of different
factors of a product, and for each Y_b and each generator g of pi_1(Y_b):
``W(g+u) = t_b W(g+v) t_b^-1`` (MATH.md 3; the conjugations are the tree
paths, explicit).  The paper's propositions are the special cases
(``pro:AddHangingEdgeUnordered``, ``pro:StretchHangingEdgeUnordered``,
``pro:CreateCyclesUnordered``); the others are the general graph-of-spaces step.

Two robots, H - e connected: where those words differ (W(g+u) != W(g+v)) and
some path rho from u to v in H - e avoids every vertex the loops of Y_b
touch, the stable letter becomes the proof's of ``pro:2pointGroupsUnordered``,
``t'_b = P(c_b+u) e rho^-1 P(c_b+u)^-1`` (the robot at u runs around the cycle
e + rho while the other waits), and the crossing word at c_b becomes
``t'_b W(P(c_b+u) rho P(c_b+v)^-1)``.  rho commutes with those loops in the
RAAG (MATH.md 6), so g+u and rho (g+v) rho^-1 are homotopic and each relator
is the commutator ``[W(g+u), t'_b]``: on graphs built as in ``lem:ChooseEdge``
(all 758 buildable simple atlas graphs of <= 7 vertices) every relator is one.

One robot (k = 1) is the graph itself: pi_1 is free on the edges outside a BFS
spanning tree (computed directly: the recursion would only rebuild that tree).

Walks (the cost of the engine) follow the structure of what they walk: a
generator ``T g T^-1`` of a factor is walked as W(T) W(g) W(T)^-1 and a tree
path ``T P_X(x)`` factor by factor, with the conjugators T (shared along the
spanning tree of the graph of components) memoized per start
(:meth:`SplitSub._walk_gen`, :meth:`SplitSub._walk_path`).  Only a generating
set of an edge group enters the relators, so in an engine extended by one edge
(:meth:`Engine.extend`) the new edge's edge spaces are computed
generators-only (:meth:`Engine.ysub`), and their generators longer than
``_NF_WALK`` letters are walked in RAAG normal form (homotopic in the edge
space, so the same cylinder relator, and several times shorter).

>>> from braidlang.families import star
>>> E = Engine(star(3))
>>> S = E.connected(2)
>>> len(S.gens), S.rels, S.kind
(1, [], 'pro:AddHangingEdgeUnordered')
"""
from __future__ import annotations

import sys
from bisect import bisect_left, insort
from operator import neg
from collections import deque
from typing import Iterable, Sequence

from .graph import Graph
from .words import free_reduce, join_reduced

Word = tuple[int, ...]  # letters +-(i+1) for generator i
Config = tuple[int, ...]  # sorted ambient vertex indices

sys.setrecursionlimit(max(sys.getrecursionlimit(), 100000))


# --------------------------------------------------------------- words
def reduce_word(letters: Iterable[int]) -> Word:
    """Free reduction.

    >>> reduce_word([1, 2, -2, 3, -3, -1, 4])
    (4,)
    """
    return tuple(free_reduce(letters))


def join(*words: Sequence[int]) -> Word:
    """The free reduction of a product of freely reduced words, as a tuple
    (:func:`braidlang.words.join_reduced`).

    >>> join((1, 2, 3), (-3, -2, 4), (-4,))
    (1,)
    """
    return tuple(join_reduced(words))


def inverse_word(w: Sequence[int]) -> Word:
    """The inverse word.

    >>> inverse_word((1, -2, 3))
    (-3, 2, -1)
    """
    return tuple(map(neg, reversed(w))) if w else ()


def shift_word(w: Sequence[int], off: int) -> Word:
    """Renumber generator i as i + off.

    >>> shift_word((1, -2), 3)
    (4, -5)
    """
    if not off or not w:
        return tuple(w)
    return tuple(x + off if x > 0 else x - off for x in w)


def commutator(a: int, b: int) -> Word:
    """``a b a^-1 b^-1`` for generators a, b (0-based)."""
    return (a + 1, b + 1, -(a + 1), -(b + 1))


def _distributions(k: int, caps: Sequence[int]) -> list[tuple[int, ...]]:
    """All ways of putting k robots into boxes of the given capacities."""
    out: list[tuple[int, ...]] = []
    rest = [0] * (len(caps) + 1)
    for i in range(len(caps) - 1, -1, -1):
        rest[i] = rest[i + 1] + caps[i]

    def rec(i: int, left: int, acc: list[int]) -> None:
        if i == len(caps):
            if left == 0:
                out.append(tuple(acc))
            return
        lo = max(0, left - rest[i + 1])
        for t in range(lo, min(caps[i], left) + 1):
            acc.append(t)
            rec(i + 1, left - t, acc)
            acc.pop()

    if k <= rest[0]:
        rec(0, k, [])
    return out


# ------------------------------------------------------------ the order
def default_order(graph: Graph) -> list[int]:
    """The construction order the engine follows (edge indices, first to last).

    A graph's history is followed: edges added by the construction steps come in
    the order they were added; a graph grown by steps from a subdivision keeps
    the subdivision's order for its first edges.  A subdivision (or subgraph)
    follows its parent's order, each subdivided edge as a segment joined in
    one step, by which of its ends the parent's order has met when it comes: a
    hanging edge (one end new) from its new end, so that its last piece joins
    the whole segment (the hanging edge of ``pro:AddHangingEdgeUnordered``
    with a segment for the new vertex); a cycle-closing edge of three or more
    pieces by its inner pieces, then the piece at its tail (joining them),
    then the one at its head (closing); anything else from its tail.  This
    skips the stretches, each of which needed UD of a bigger graph with n - 1
    robots.  Edges that came in one ``from_edges`` step (a graph given without
    history) are ordered as a spanning forest grown by breadth-first search
    from the lowest vertex (every tree edge is a segment, a hanging edge or a
    stretch; a chain of degree-2 vertices is taken at once, as a segment the
    same way when it has three or more edges or ends at a leaf), then the
    cycle-closing edges in index order.

    >>> from braidlang.families import complete_graph
    >>> default_order(complete_graph(4))
    [0, 1, 2, 3, 4, 5]
    """
    m = graph.num_edges
    later = 0
    steps = list(graph.steps)
    for s in steps[1:] if steps and steps[0].kind == "from_edges" else []:
        if s.kind == "segment":
            later += max(len(s.args) - 1, 0)
        elif s.kind in ("add_hanging_edge", "stretch_hanging_edge", "close_cycle", "add_edge"):
            later += 1
    if not steps or steps[0].kind != "from_edges":
        return list(range(m))
    m0 = m - later
    base = graph._cache.get("base")  # a subdivision this graph was grown from (Graph._extend)
    if later and base is not None and base.num_edges == m0 and base.edges == graph.edges[:m0]:
        return default_order(base) + list(range(m0, m))
    parent, origin = graph.parent, graph.origin
    if later == 0 and parent is not None and origin is not None and len(origin) == m:
        # a subdivision or subgraph: follow the parent's order, each
        # subdivided edge as a segment joined in one step, decided by which
        # of its ends the parent's order has already met when the edge comes
        # (so G + e keeps G's arrangement and the engine's memo carries over):
        # one end new, the pieces from the new end (a hanging segment, joined
        # by the last piece: the hanging edge of pro:AddHangingEdgeUnordered
        # with a segment for the new vertex); both ends old and three or more
        # pieces, the inner pieces, then the tail piece (joining), then the
        # head piece (closing).  Instead of a hanging edge and a stretch per
        # piece, each of which needed UD of a bigger graph with n - 1 robots.
        # Measured from scratch (engine, CPU): star_5, n = 4 0.012 -> 0.003 s
        # (119/48 -> 71/0 generators/relators); random_tree(8), n = 4 0.036 ->
        # 0.013 s; K_5, n = 4 0.144 -> 0.080 s (253/478 -> 164/318); K_4,
        # n = 5 0.072 -> 0.041 s; theta_4, n = 5 0.019 -> 0.012 s.
        porder = default_order(parent)
        prank = {f: i for i, f in enumerate(porder)}
        met: set[int] = set()
        seen_at: dict[int, tuple[bool, bool]] = {}
        for f in porder:
            a, b = parent.ends[f]
            seen_at[f] = (a in met, b in met)
            met.update((a, b))
        pos = list(range(m))
        pieces: dict[int, list[int]] = {}
        for j in range(m):
            pieces.setdefault(origin[j], []).append(j)
        for f, js in pieces.items():
            old_a, old_b = seen_at.get(f, (False, False))
            if len(js) > 1 and old_a and not old_b:
                new = js[::-1]
            elif len(js) > 2 and old_a and old_b:
                new = js[1:-1] + [js[0], js[-1]]
            else:  # from the tail: a new tail, or a first edge, or two pieces
                continue
            for j, i in zip(new, js):
                pos[j] = i
        return sorted(range(m), key=lambda j: (prank[origin[j]], pos[j]))
    # BFS spanning forest of the first m0 edges
    seen = [False] * graph.num_vertices
    tree: list[int] = []
    intree = [False] * m
    deg = [0] * graph.num_vertices
    for k in range(m0):
        for w in graph.ends[k]:
            deg[w] += 1
    for r in range(graph.num_vertices):
        if seen[r]:
            continue
        seen[r] = True
        q = deque([r])
        while q:
            i = q.popleft()
            for k in sorted(graph.incident[i]):
                if k >= m0 or intree[k]:
                    continue
                j = graph.other_end(k, i)
                got = None if seen[j] or deg[j] != 2 else _chain_from(graph, m0, deg, seen, i, k)
                if got is not None:
                    # a chain of degree-2 vertices, as for subdivided edges
                    # above: to a leaf, from the leaf (a segment its inner
                    # edge joins); between other vertices, its inner edges
                    # (a segment), then the edge at i (joining it), then the
                    # one at the far end (a stretch, or closing a cycle later)
                    run, end = got
                    inner = run[::-1] if deg[end] == 1 else run[1:-1] + run[:1]
                    for f in inner:
                        intree[f] = True
                        seen[graph.ends[f][0]] = seen[graph.ends[f][1]] = True
                    tree.extend(inner)
                    if deg[end] != 1 and not seen[end]:
                        seen[end] = True
                        intree[run[-1]] = True
                        tree.append(run[-1])
                        q.append(end)
                    continue
                if not seen[j]:
                    seen[j] = True
                    intree[k] = True
                    tree.append(k)
                    # follow a chain of degree-2 vertices to its end at once, so
                    # that each subdivided edge is one stretch after another
                    if len(graph.incident[j]) == 2:
                        q.appendleft(j)
                    else:
                        q.append(j)
    rest = [k for k in range(m0) if not intree[k]]
    return tree + rest + list(range(m0, m))


def _chain_from(graph: Graph, m0: int, deg: list[int], seen: list[bool], i: int,
                k: int) -> tuple[list[int], int] | None:
    """The edges from i along k through unseen vertices of degree 2 (among
    the first m0 edges) and the vertex they end at, if they are two or more
    to a leaf or three or more to another vertex; else None (also for a loop
    or a cycle back to i)."""
    run, cur, prev = [k], graph.other_end(k, i), k
    while deg[cur] == 2 and not seen[cur]:  # (the first, other_end(k, i), is unseen)
        f = next((f for f in graph.incident[cur] if f < m0 and f != prev), None)
        if f is None or graph.other_end(f, cur) in (cur, i):
            return None
        run.append(f)
        cur, prev = graph.other_end(f, cur), f
    if deg[cur] == 1 and not seen[cur]:
        return (run, cur) if len(run) >= 2 else None
    return (run, cur) if len(run) >= 3 else None


# ------------------------------------------------------------ subproblems
class Sub:
    """A connected subproblem ``UD(H, k)``: base, generators (motion words from
    the base, ambient letters), descriptions, relators, tree paths and step
    words."""

    kind = "point"
    __slots__ = ("engine", "vset", "eset", "k", "base", "gens", "descs", "rels", "memo", "pmemo",
                 "info")

    def __init__(self, engine: "Engine", vset: frozenset, eset: frozenset, k: int):
        self.engine = engine
        self.vset, self.eset, self.k = vset, eset, k
        self.base: Config = ()
        self.gens: list[Word] = []
        self.descs: list[str] = []
        self.rels: list[Word] = []
        self.memo: dict = {}
        self.pmemo: dict = {}
        self.info: dict = {}

    def step(self, x: Config, L: int) -> Word:  # pragma: no cover - a point has no steps
        raise ValueError(f"no step {L} in a point")

    def path(self, x: Config) -> Word:
        return ()

    def walk(self, start: Config, letters: Sequence[int]) -> tuple[Word, Config]:
        """The word of a path from ``start`` along ``letters`` (and its end)."""
        return _walk(self, start, letters, _move)


def _walk(sub, start, letters: Sequence[int], move) -> tuple[Word, tuple]:
    """The freely reduced word of the steps of a path (``sub.step`` per letter)
    and its end; ``move`` updates a configuration (unordered or ordered)."""
    ends = sub.engine.graph.ends
    x = start
    out: list[int] = []
    step = sub.step
    for L in letters:
        for y in step(x, L):
            if out and out[-1] == -y:
                out.pop()
            else:
                out.append(y)
        a, b = ends[L - 1] if L > 0 else ends[-L - 1][::-1]
        if a != b:
            x = move(x, a, b)
    return tuple(out), x


def _move(x: Config, a: int, b: int) -> Config:
    lst = list(x)
    lst.remove(a)
    insort(lst, b)
    return tuple(lst)


def _insert(x: Config, a: int) -> Config:
    lst = list(x)
    insort(lst, a)
    return tuple(lst)


def _remove(x: Config, a: int) -> Config:
    i = bisect_left(x, a)
    return x[:i] + x[i + 1:]


def _walk_split(S: "SplitSub", start: Config, letters: Sequence[int]) -> tuple[Word, Config]:
    """``Sub.walk`` for a split sub, with the pass-through jump and the memo
    inlined (this loop is where the engine spends its time)."""
    if not letters:
        return (), start
    ends = S.engine.graph.ends
    x = start
    out: list[int] = []
    e, depth, chain = S.e, S.depth, S.chain
    edepth, vdepth = S.edepth, S.vdepth
    jumps = S.root is not None
    # the depth of the level that brought x's last vertex, kept up to date as
    # the robots move (a max over x per letter was a fifth of the walk)
    dx = max(map(vdepth.__getitem__, x)) if (jumps and x) else -1
    for L in letters:
        f = L - 1 if L > 0 else -L - 1
        T = S
        if jumps and f != e:
            d = edepth[f]
            if dx > d:
                d = dx
            if d != depth:
                T = chain[d] if d >= 0 else None
        if T is None:
            w = ()  # the bottom of the chain is a point or a segment: trivial steps
        else:
            w = T.memo.get((x, L))
            if w is None:
                w = T._step(x, L, f)
        for y in w:
            if out and out[-1] == -y:
                out.pop()
            else:
                out.append(y)
        a, b = ends[f]
        if L < 0:
            a, b = b, a
        if a != b:
            lst = list(x)
            lst.remove(a)
            insort(lst, b)
            x = tuple(lst)
            if jumps:
                vb = vdepth[b]
                if vb >= dx:
                    dx = vb
                elif vdepth[a] == dx:
                    dx = max(map(vdepth.__getitem__, x))
    return tuple(out), x


class PointSub(Sub):
    """A space with one configuration and no loops: no robots, or every vertex
    occupied and no loop edge."""

    kind = "point"

    def __init__(self, engine, vset, eset, k):
        super().__init__(engine, vset, eset, k)
        self.base = tuple(sorted(vset)) if k else ()


class PathSub(Sub):
    """k robots on a path (a segment): ``UD`` is contractible, so there are no
    generators and every step word is trivial; only the tree paths matter.
    The base is the first k vertices from the lower end; the tree path to x
    moves the robots one by one, the farthest first, so none blocks another.
    (The recursion would rebuild this through O(k |E|) subproblems.)"""

    kind = "segment"
    __slots__ = ("seq", "pos", "fwd")

    def __init__(self, engine, vset, eset, k):
        super().__init__(engine, vset, eset, k)
        seq, fwd = _segment_walk(engine.graph, vset, eset, len(vset))
        self.seq = seq
        self.pos = {w: i for i, w in enumerate(seq)}
        self.fwd = fwd  # fwd[i]: the letter moving a robot from seq[i] to seq[i + 1]
        self.base = tuple(sorted(seq[:k]))

    def path(self, x: Config) -> Word:
        p = self.pmemo.get(x)
        if p is None:
            targets = sorted(self.pos[w] for w in x)
            out: list[int] = []
            for j in range(len(targets) - 1, -1, -1):
                out.extend(self.fwd[j:targets[j]])
            p = self.pmemo[x] = tuple(out)
        return p

    def step(self, x: Config, L: int) -> Word:
        return ()


def _segment_walk(g: Graph, vset: frozenset, eset: frozenset, length: int) -> tuple[list[int], list[int]]:
    """The first ``length`` vertices of a path (vset, eset) from its lower
    end, and the letters moving a robot from each to the next: the order
    PathSub and base_of put a segment's robots in."""
    deg = {w: 0 for w in vset}
    for f in eset:
        a, b = g.ends[f]
        deg[a] += 1
        deg[b] += 1
    seq, fwd = [min(w for w in vset if deg[w] <= 1)], []
    used: set[int] = set()
    while len(seq) < length:
        w = seq[-1]
        f = next(f for f in g.incident[w] if f in eset and f not in used)
        used.add(f)
        fwd.append((f + 1) if g.ends[f][0] == w else -(f + 1))
        seq.append(g.other_end(f, w))
    return seq, fwd


def _is_path(engine: "Engine", vset: frozenset, eset: frozenset) -> bool:
    if len(eset) != len(vset) - 1:
        return False
    g = engine.graph
    deg: dict[int, int] = {}
    for f in eset:
        a, b = g.ends[f]
        if a == b:
            return False
        deg[a] = deg.get(a, 0) + 1
        deg[b] = deg.get(b, 0) + 1
        if deg[a] > 2 or deg[b] > 2:
            return False
    return True  # connected with |E| = |V| - 1 and degrees <= 2


def _bfs_tree(engine, root: int, eset) -> tuple[dict[int, int], set[int]]:
    """The BFS spanning tree of the edges ``eset`` from ``root`` (edges in the
    engine's rank order): vertex -> signed letter from its parent (0 at the
    root), and the tree's edges.  One robot on a graph (unordered or ordered)
    is free on the edges outside it."""
    g = engine.graph
    rank = engine.rank
    parent: dict[int, int] = {root: 0}
    q = deque([root])
    tree: set[int] = set()
    while q:
        i = q.popleft()
        for f in sorted(g.incident[i], key=rank.__getitem__):
            if f not in eset or f in tree:
                continue
            j = g.other_end(f, i)
            if j not in parent:
                parent[j] = (f + 1) if g.ends[f][0] == i else -(f + 1)
                tree.add(f)
                q.append(j)
    return parent, tree


def _tree_path(graph, parent: dict[int, int], memo: dict, w: int) -> Word:
    """The letters from the root of a :func:`_bfs_tree` to w (memoized)."""
    p = memo.get(w)
    if p is None:
        L = parent[w]
        if L == 0:
            p = ()
        else:
            p = _tree_path(graph, parent, memo, graph.ends[abs(L) - 1][0 if L > 0 else 1]) + (L,)
        memo[w] = p
    return p


class GraphSub(Sub):
    """One robot: ``UD(H, 1) = H``, free on the edges outside a BFS tree."""

    kind = "graph"
    __slots__ = ("parent", "gen_of_edge")

    def __init__(self, engine, vset, eset, k):
        super().__init__(engine, vset, eset, k)
        g = engine.graph
        root = min(vset)
        self.base = (root,)
        rank = engine.rank
        self.parent, tree = _bfs_tree(engine, root, eset)
        self.gen_of_edge: dict[int, int] = {}
        for f in sorted(eset - tree, key=rank.__getitem__):
            a, b = g.ends[f]
            self.gen_of_edge[f] = len(self.gens)
            self.gens.append(reduce_word(self.path((a,)) + (f + 1,) + inverse_word(self.path((b,)))))
            self.descs.append(f"one robot runs around the cycle closed by edge {f}"
                              if a != b else f"one robot runs around loop edge {f}")

    def path(self, x: Config) -> Word:
        return _tree_path(self.engine.graph, self.parent, self.pmemo, x[0])

    def step(self, x: Config, L: int) -> Word:
        gi = self.gen_of_edge.get(abs(L) - 1)
        if gi is None:
            return ()
        return ((gi + 1),) if L > 0 else (-(gi + 1),)


class _Space:
    """A vertex or edge space: a product of connected subproblems on the
    components it distributes robots over."""

    __slots__ = ("dist", "factors", "fcomp", "foff", "base", "T", "goff", "ngens", "index", "tpar",
                 "tword")

    def __init__(self, dist, factors, fcomp):
        self.dist = dist
        self.factors: list[Sub] = factors
        self.fcomp: list[int] = fcomp  # component index of each factor
        self.foff: list[int] = []
        off = 0
        for s in factors:
            self.foff.append(off)
            off += len(s.gens)
        self.ngens = off
        self.base: Config = tuple(sorted(v for s in factors for v in s.base))
        self.T: Word = ()
        self.tpar = None  # (the parent space, mid): T = parent.T + mid (see SplitSub._walk_T)
        self.goff = 0
        self.index = -1
        self.tword: Word = ()  # an edge space's crossing word at its base (SplitSub.__init__)

    @classmethod
    def over(cls, dist, make) -> "_Space":
        """The space of a distribution: one factor ``make(ci, t)`` per
        component ci that ``dist`` gives robots (t: their number, or their
        set for ordered robots)."""
        factors, fcomp = [], []
        for ci, t in enumerate(dist):
            if t:
                factors.append(make(ci, t))
                fcomp.append(ci)
        return cls(dist, factors, fcomp)


# generators of a generators-only edge space longer than this are walked in
# normal form in the cylinder relators (see SplitSub.__init__)
_NF_WALK = 64
_UNDESCRIBED = "stable letter of an edge space's cylinder (generators-only subproblem)"


def _loop_facts(graph: Graph, base: Config, word: Sequence[int],
                edge: int = -1) -> tuple[set[int], set[int], set[int], dict[int, int]]:
    """For a loop ``word`` at ``base``: the robots that move (numbered by their
    place in ``base``), those that end at another robot's start, the edges
    used, and each robot's net number of crossings of ``edge`` (nonzero ones).

    >>> from braidlang.families import star      # vertices 1, v, 2, 3; edges 0: 1-v, 1: v-2, 2: v-3
    >>> _loop_facts(star(3), (0, 2), [1, 3, -2, -1, -3, 2], 0)   # the robots at 1 and 2 swap
    ({0, 1}, {0, 1}, {0, 1, 2}, {0: 1, 1: -1})
    """
    ends = graph.ends
    pos = list(base)
    where = {w: i for i, w in enumerate(pos)}
    moved: set[int] = set()
    net: dict[int, int] = {}
    e1 = edge + 1
    for x in word:  # a hot loop: one pass per stable letter of the engine
        if x > 0:
            a, b = ends[x - 1]
        else:
            b, a = ends[-x - 1]
        r = where.pop(a)
        where[b] = r
        pos[r] = b
        moved.add(r)
        if x == e1 or x == -e1:
            net[r] = net.get(r, 0) + (1 if x > 0 else -1)
    used = {abs(x) - 1 for x in word}
    return moved, {i for i, w in enumerate(pos) if w != base[i]}, used, {r: c for r, c in net.items() if c}


class SplitSub(Sub):
    """``UD(H, k)`` for connected H with edges and k >= 2, by its last edge e."""

    __slots__ = ("e", "u", "v", "comp_of", "ncomp", "vs", "vs_of", "ycomp_of", "nycomp", "ys",
                 "ys_of", "kindname", "root", "chain", "vdepth", "edepth", "depth",
                 "bottom", "gstruct", "gmemo")

    @property
    def kind(self) -> str:  # type: ignore[override]
        return self.kindname

    walk = _walk_split

    def __init__(self, engine, vset, eset, k, gens_only: bool = False):
        super().__init__(engine, vset, eset, k)
        g = engine.graph
        rank = engine.rank
        e = max(eset, key=rank.__getitem__)
        u, v = g.ends[e]
        self.e, self.u, self.v = e, u, v
        # vertex spaces: distributions over the components of H - e
        comps = engine.components(vset, eset - {e})
        comps.sort(key=lambda c: (min((rank[f] for f in c[1]), default=len(rank)), min(c[0])))
        self.ncomp = len(comps)
        self.comp_of = {w: ci for ci, (vs_, _) in enumerate(comps) for w in vs_}
        caps = [len(c[0]) for c in comps]
        dists = _distributions(k, caps)
        # root: as many robots as possible in the older part (the first component)
        root, left = [], k
        for cap in caps:
            t = min(cap, left)
            root.append(t)
            left -= t
        root = tuple(root)
        spaces: dict[tuple, _Space] = {}
        # the root space's factor is taken raw: its generators are this sub's
        # first generators unchanged, so steps pass through
        rget = engine.rsub if gens_only else engine.sub
        for d in dists:
            get = rget if d == root and k in d else engine.fsub
            spaces[d] = _Space.over(d, lambda ci, t: get(comps[ci][0], comps[ci][1], t))
        # edge spaces: distributions of k-1 robots over the components of H - Nbhd(e)
        near = set(g.incident[u]) | set(g.incident[v])
        ycomps = engine.components(vset - {u, v}, frozenset(f for f in eset if f not in near))
        ycomps.sort(key=lambda c: min(c[0]))
        self.nycomp = len(ycomps)
        self.ycomp_of = {w: ci for ci, (vs_, _) in enumerate(ycomps) for w in vs_}
        ydists = _distributions(k - 1, [len(c[0]) for c in ycomps])
        ys: list[_Space] = []
        # a generators-only sub needs of its edge spaces only their bases (the
        # graph of components and the stable letters): no generators, relators,
        # tree paths (Engine.bsub)
        yget = (lambda vs_, es_, t: engine.bsub(vs_, es_, t)) if gens_only else \
            (lambda vs_, es_, t: engine.ysub(vs_, es_, t, vset, eset))
        for d in ydists:
            ys.append(_Space.over(d, lambda ci, t: yget(ycomps[ci][0], ycomps[ci][1], t)))
        # graph of components: Y_b joins the space of c_b + u to that of c_b + v
        ends_of = []
        adj: dict[tuple, list[int]] = {d: [] for d in spaces}
        for b, Y in enumerate(ys):
            au = self._dist(_insert(Y.base, u))
            av = self._dist(_insert(Y.base, v))
            ends_of.append((au, av))
            adj[au].append(b)
            if av != au:
                adj[av].append(b)
        spaces[root].T = ()
        order = [root]
        seen = {root}
        tree_b: set[int] = set()
        q = deque([root])
        while q:
            a = q.popleft()
            for b in adj[a]:
                au, av = ends_of[b]
                other = av if au == a else au
                if other in seen:
                    continue
                seen.add(other)
                tree_b.add(b)
                Y = ys[b]
                Xa = spaces[a]
                if au == a:  # cross e from u to v
                    mid = (self._xpath(Xa, _insert(Y.base, u)) + (e + 1,)
                           + inverse_word(self._xpath(spaces[other], _insert(Y.base, v))))
                else:
                    mid = (self._xpath(Xa, _insert(Y.base, v)) + (-(e + 1),)
                           + inverse_word(self._xpath(spaces[other], _insert(Y.base, u))))
                spaces[other].T = reduce_word(Xa.T + mid)
                spaces[other].tpar = (Xa, mid)
                order.append(other)
                q.append(other)
        if len(seen) != len(spaces):  # UD(H, k) is connected for k <= |V(H)| (MATH.md 5)
            raise AssertionError(f"graph of components is disconnected: {len(seen)} of {len(spaces)}")
        self.vs = [spaces[d] for d in order]
        X0 = spaces[root]
        self.root = X0.factors[0] if len(X0.factors) == 1 and X0.factors[0].k == k else None
        # the root chain below this sub: chain[d] is the level at depth d;
        # vdepth[y] / edepth[f] = depth of the level that brought vertex y / edge f
        # (the levels above it pass configurations in their root space through)
        R = self.root
        if isinstance(R, SplitSub):
            self.depth = R.depth + 1
            self.chain = R.chain + [self]
            self.bottom = R.bottom
            self.vdepth = dict(R.vdepth)
            self.edepth = dict(R.edepth)
            rv, re_ = R.vset, R.eset
        else:
            self.depth = 0
            self.chain = [self]
            self.bottom = R  # a point or a segment (depth -1), or None
            self.vdepth, self.edepth = {}, {}
            rv, re_ = (R.vset, R.eset) if R is not None else (frozenset(), frozenset())
            for y in rv:
                self.vdepth[y] = -1
            for f in re_:
                self.edepth[f] = -1
        d = self.depth
        for y in vset - rv:
            self.vdepth[y] = d
        for f in eset - re_:
            self.edepth[f] = d
        self.vs_of = spaces
        self.ys = ys
        self.ys_of = {Y.dist: Y for Y in ys}
        self.base = spaces[root].base
        self.kindname = self._kind(comps, ycomps)
        names = g.vertices
        # gstruct[i] = (X, s, j): generator i is X.T (gen j of factor s) X.T^-1;
        # None for a stable letter (see _walk_gen)
        self.gstruct: list = []
        self.gmemo: dict = {}
        # generators: the vertex groups, conjugated along T, then the stable letters
        for i, X in enumerate(self.vs):
            X.index = i
            X.goff = len(self.gens)
            for fi, s in enumerate(X.factors):
                Tinv = inverse_word(X.T)
                if gens_only:  # nobody reads these descriptions: see below
                    extra = ""
                else:
                    others = [w for w in X.base if w not in s.vset]
                    extra = (f"; the other robots wait at {', '.join(names[w] for w in others)}"
                             if others and k > s.k else "")
                if not X.T and not extra:  # the root space: generators pass unchanged
                    self.gens.extend(s.gens)
                    self.descs.extend(s.descs)
                    self.gstruct.extend([(X, s, j) for j in range(len(s.gens))])
                    continue
                for j, (gw, gd) in enumerate(zip(s.gens, s.descs)):
                    self.gens.append(join(X.T, gw, Tinv) if X.T else gw)
                    self.descs.append(gd if (gens_only or "wait at" in gd) else gd + extra)
                    self.gstruct.append((X, s, j))
        for b, Y in enumerate(ys):
            au, av = ends_of[b]
            if b in tree_b:
                Y.goff = -1
                continue
            Xu, Xv = spaces[au], spaces[av]
            cu, cv = _insert(Y.base, u), _insert(Y.base, v)
            mid = self._xpath(Xu, cu) + (e + 1,) + inverse_word(self._xpath(Xv, cv))
            Y.goff = len(self.gens)
            Y.tword = (Y.goff + 1,)
            self.gens.append(reduce_word(Xu.T + mid + inverse_word(Xv.T)))
            # a generators-only sub is an edge space of the new edge only: its
            # generators enter cylinder relators, never a presentation
            self.descs.append(_UNDESCRIBED if gens_only else self._stable_description(Y, ycomps, self.gens[-1]))
            self.gstruct.append((Xu, Xv, mid))
        if engine.normalize:
            # the RAAG normal form of a loop is a homotopic loop (MATH.md 6) and a
            # valid motion (it only commutes steps of different robots on disjoint
            # edges and cancels x ... x^-1 across such steps); it keeps the loops
            # short as the recursion nests tree paths (and the walks below cheap)
            from .homotopy import shortened
            G = engine.graph
            self.gens = [shortened(G, w) for w in self.gens]
            self.gstruct = [None] * len(self.gens)
        self.info["gens_only"] = gens_only
        if gens_only:
            self.info.update(vertex_spaces=len(self.vs), edge_spaces=len(ys), cylinder_relators=0,
                             stable_letters=sum(1 for Y in ys if Y.goff >= 0))
            return
        # relators
        rels = self.rels
        for X in self.vs:
            for fi, s in enumerate(X.factors):
                off = X.goff + X.foff[fi]
                rels.extend(s.rels if not off else (shift_word(r, off) for r in s.rels))
            for i in range(len(X.factors)):
                for j in range(i + 1, len(X.factors)):
                    oi, oj = X.goff + X.foff[i], X.goff + X.foff[j]
                    for a in range(len(X.factors[i].gens)):
                        for b in range(len(X.factors[j].gens)):
                            rels.append(commutator(oi + a, oj + b))
        self.info["cylinder_relators"] = 0
        # pro:2pointGroupsUnordered: two robots, H - e connected (one vertex space)
        two = k == 2 and len(self.vs) == 1
        for Y in ys:
            t = Y.tword
            tinv = inverse_word(t)
            cu, cv = _insert(Y.base, u), _insert(Y.base, v)
            walked: list[tuple[Word, Word]] = []
            for s in Y.factors:
                short = engine.short_gens(s) if engine.short else None
                # a generators-only edge space (the new edge of an extended
                # engine) shares no walks with anything memoized: its long
                # generators are walked in RAAG normal form (homotopic in Y,
                # so the same relator; wheel_6 x2, n = 4: 4-10x shorter, top
                # 16 -> 13 ms), short ones by structure (K_5 x3, n = 3: the
                # normal forms are barely shorter and cost more than they save)
                long_nf = short is None and type(s) is SplitSub and s.info.get("gens_only")
                for j in range(len(s.gens)):
                    if long_nf and len(s.gens[j]) > _NF_WALK:
                        nfw = engine.normal_gen(s, j)
                        wu, _ = self.walk(cu, nfw)
                        wv, _ = self.walk(cv, nfw)
                    elif short is None:
                        wu, wv = self._walk_gen(s, j, cu), self._walk_gen(s, j, cv)
                    else:
                        wu, _ = self.walk(cu, short[j])
                        wv, _ = self.walk(cv, short[j])
                    walked.append((wu, wv))
            if two and any(wu != wv for wu, wv in walked):
                rho = self._around(Y)
                if rho is not None:
                    self._proof_stable_letter(Y, rho)
                    t = (Y.goff + 1,)
                    # g at c + u and g at c + v are homotopic loops (_around),
                    # so wv = wu in UD(H - e, 2): a Tietze move
                    walked = [(wu, wu) for wu, _ in walked]
                    tinv = inverse_word(t)
            for wu, wv in walked:
                r = join(wu, t, inverse_word(wv), tinv)
                if r:
                    rels.append(r)
                    self.info["cylinder_relators"] += 1
        self.info.update(vertex_spaces=len(self.vs), edge_spaces=len(ys),
                         stable_letters=sum(1 for Y in ys if Y.goff >= 0))

    # ------------------------------------------------------------ helpers
    def _proof_stable_letter(self, Y: _Space, rho: Word) -> None:
        """Make Y's stable letter the proof's (pro:2pointGroupsUnordered, with
        tau = P(c+u) rho): the robot at u crosses e and comes back along rho
        while the other waits at c = Y's base, ``t' = P(c+u) e rho^-1
        P(c+u)^-1``.  The old letter is t = P(c+u) e P(c+v)^-1 = t' l with l =
        P(c+u) rho P(c+v)^-1 a loop of the vertex space, so a crossing of e at
        c is now the word t' W(l) (Y.tword)."""
        X = self.vs[0]
        e, i = self.e, Y.goff
        pu = self._xpath(X, _insert(Y.base, self.u))
        back = pu + rho + inverse_word(self._xpath(X, _insert(Y.base, self.v)))
        mid = pu + (e + 1,) + inverse_word(rho) + inverse_word(pu)
        w = reduce_word(mid)
        from .homotopy import SHORT_LOOP, shortened
        if self.engine.normalize and len(w) > SHORT_LOOP:
            w = shortened(self.engine.graph, w)
        else:
            self.gstruct[i] = (X, X, mid)
        self.gens[i] = w
        self.descs[i] = self._stable_description(Y, None, w)
        self.info.setdefault("proof_letters", []).append(i)
        Y.tword = join((i + 1,), self.walk(self.base, back)[0])

    def _around(self, Y: _Space) -> Word | None:
        """For two robots: the edge word of a path rho from u to v in H - e
        through no vertex that Y's generators (loops of the one robot in a
        component of H - Nbhd(e)) touch, or None.  Then every edge of rho has
        its closure disjoint from every edge of those loops, so in A(G) rho
        commutes with them: a loop g of Y at c + u and rho g rho^-1 are
        homotopic (MATH.md 6), and with the stable letter taken as
        ``P(c+u) e rho^-1 P(c+u)^-1`` the cylinder relators are commutators, as in
        the proof of pro:2pointGroupsUnordered (the path along C - h)."""
        g = self.engine.graph
        ends = g.ends
        avoid = set(Y.base)
        for s in Y.factors:
            for w in s.gens:
                for x in w:
                    avoid.update(ends[abs(x) - 1])
        u, v, e = self.u, self.v, self.e
        eset = self.eset
        prev: dict[int, int] = {u: 0}
        q = deque([u])
        while q and v not in prev:
            a = q.popleft()
            for f in g.incident[a]:
                if f == e or f not in eset:
                    continue
                p, r = ends[f]
                c = r if p == a else p
                if c in prev or c in avoid:
                    continue
                prev[c] = (f + 1) if p == a else -(f + 1)
                q.append(c)
        if v not in prev:
            return None
        out = []
        c = v
        while c != u:
            L = prev[c]
            out.append(L)
            p, r = ends[abs(L) - 1]
            c = p if L > 0 else r
        return tuple(reversed(out))

    def _walk_gen(self, s, j: int, x: Config) -> Word:
        """The word of generator j of a subproblem s (a loop at s's base), walked
        here from x (s's base plus robots waiting elsewhere).  A generator
        ``T g T^-1`` of s is walked as W(T) W'(g) W(T)^-1, with W(T) and W'(g)
        memoized per start: the generators of one vertex space share their
        conjugator T, and the nested tree paths were most of the letters walked
        (B_6(K_4): 137 000 letters flat for the cylinder relators)."""
        key = (id(s), j, x)
        memo = self.gmemo
        w = memo.get(key)
        if w is not None:
            return w
        gs = getattr(s, "gstruct", None)
        st = gs[j] if gs is not None else None
        if st is None:
            w, _ = self.walk(x, s.gens[j])
        elif isinstance(st[1], _Space):  # a stable letter: Xu.T mid Xv.T^-1
            Xu, Xv, mid = st
            wu, xu = self._walk_T(Xu, x)
            wm, _ = self.walk(xu, mid)
            wv, _ = self._walk_T(Xv, x)
            w = join(wu, wm, inverse_word(wv))
        else:
            X, s2, j2 = st
            if X.T:
                wT, x1 = self._walk_T(X, x)
                w = join(wT, self._walk_gen(s2, j2, x1), inverse_word(wT)) if wT else \
                    self._walk_gen(s2, j2, x1)
            else:
                w = self._walk_gen(s2, j2, x)
        memo[key] = w
        return w

    def _walk_T(self, X: "_Space", x: Config) -> tuple[Word, Config]:
        """The walk here of the conjugator X.T of a vertex space X (of some
        subproblem) from x, along the spanning tree of its graph of
        components: T = parent.T + mid, so prefixes are shared (memoized)."""
        if X.tpar is None:
            return (), x
        key = (id(X), x)
        got = self.gmemo.get(key)
        if got is None:
            P, mid = X.tpar
            wp, xp = self._walk_T(P, x)
            wm, xm = self.walk(xp, mid)
            got = self.gmemo[key] = (join(wp, wm) if wp else wm, xm)
        return got

    def _dist(self, x: Config) -> tuple:
        if self.ncomp == 1:
            return (len(x),)
        d = [0] * self.ncomp
        co = self.comp_of
        for w in x:
            d[co[w]] += 1
        return tuple(d)

    def _ydist(self, c: Config) -> tuple:
        d = [0] * self.nycomp
        co = self.ycomp_of
        for w in c:
            d[co[w]] += 1
        return tuple(d)

    @staticmethod
    def _product_path(space: _Space, x: Config, co: dict) -> Word:
        """Tree path in a product space from its base to x (factor by factor)."""
        out: list[int] = []
        for s, ci in zip(space.factors, space.fcomp):
            out.extend(s.path(tuple(w for w in x if co[w] == ci)))
        return tuple(out)

    def _xpath(self, X: _Space, x: Config) -> Word:
        return self._product_path(X, x, self.comp_of)

    def _ypath(self, Y: _Space, c: Config) -> Word:
        return self._product_path(Y, c, self.ycomp_of)

    def path(self, x: Config) -> Word:
        if self.root is not None:
            d = max(map(self.vdepth.__getitem__, x)) if x else -1
            if d != self.depth:  # P_S(x) = P_T(x) through the pass-through levels
                return (self.chain[d] if d >= 0 else self.bottom).path(x)
        p = self.pmemo.get(x)
        if p is None:
            X = self.vs_of[self._dist(x)]
            p = reduce_word(X.T + self._xpath(X, x)) if X.T else self._xpath(X, x)
            self.pmemo[x] = p
        return p

    def step(self, x: Config, L: int) -> Word:
        f = L - 1 if L > 0 else -L - 1
        T = self
        if f != self.e and self.root is not None:
            # identity pass-through along the root chain down to the level that
            # added f or the last vertex of x (nothing to memoize here)
            d = max(self.edepth[f], max(map(self.vdepth.__getitem__, x)))
            if d != self.depth:
                if d < 0:
                    return ()  # the bottom: a point or a segment
                T = self.chain[d]
        w = T.memo.get((x, L))
        if w is None:
            w = T._step(x, L, f)
        return w

    def _step(self, x: Config, L: int, f: int) -> Word:
        """The step word at this level (not memoized yet; no pass-through)."""
        key = (x, L)
        if f != self.e:
            # H - e has two components here (with one, every step off e is in
            # the root space and passed through above): one pass finds the
            # robots in f's component and the vertex space
            co = self.comp_of
            ci = co[self.engine.graph.ends[f][0]]
            xf = tuple([y for y in x if co[y] == ci])
            t = len(xf)
            X = self.vs_of[(t, len(x) - t) if ci == 0 else (len(x) - t, t)] if self.ncomp == 2 else \
                self.vs_of[(t,)]
            fi = 0 if len(X.fcomp) == 1 else ci
            w = shift_word(X.factors[fi].step(xf, L), X.goff + X.foff[fi])
        elif L > 0:
            w = self._cross(_remove(x, self.u))
        else:
            w = inverse_word(self._cross(_remove(x, self.v)))
        self.memo[key] = w
        return w

    def _cross(self, c: Config) -> Word:
        """Word of the crossing ``c + u -> c + v`` along e (see the module doc)."""
        Y = self.ys_of[self._ydist(c)]
        t = Y.tword
        if c == Y.base:
            return t
        w1 = self._walk_space_path(Y, c, self.ycomp_of, _insert(Y.base, self.u))
        w2 = self._walk_space_path(Y, c, self.ycomp_of, _insert(Y.base, self.v))
        return join(inverse_word(w1), t, w2)

    def _walk_space_path(self, Y: "_Space", c: Config, co: dict, start: Config) -> Word:
        """The walk here, from ``start``, of the tree path of the product space Y
        to c (factor by factor, see :meth:`_walk_path`)."""
        if len(Y.factors) == 1:  # all robots in one component: no projection
            return self._walk_path(Y.factors[0], c, start)[0]
        parts = []
        cur = start
        for s, ci in zip(Y.factors, Y.fcomp):
            w, cur = self._walk_path(s, tuple(y for y in c if co[y] == ci), cur)
            parts.append(w)
        return join(*parts)

    def _walk_path(self, s, xs: Config, start: Config) -> tuple[Word, Config]:
        """The walk here, from ``start`` (s's base plus robots waiting
        elsewhere), of s's tree path ``P_s(xs) = X.T P_X(xs)``: its conjugator
        part is walked by :meth:`_walk_T`, memoized per start, so the crossings
        at the configurations of one vertex space share it."""
        R = s.raw if type(s) is Simplified else s
        if type(R) is SplitSub and R.root is not None:
            d = max(map(R.vdepth.__getitem__, xs)) if xs else -1
            if d != R.depth:
                R = R.chain[d] if d >= 0 else R.bottom
        if type(R) is PointSub:
            return (), start
        key = (id(R), xs, start)
        got = self.gmemo.get(key)
        if got is not None:
            return got
        if type(R) is not SplitSub:  # a graph or a segment: its path, walked here
            got = self.gmemo[key] = self.walk(start, R.path(xs))
            return got
        X = R.vs_of[R._dist(xs)]
        w, cur = self._walk_T(X, start)
        if len(X.factors) == 1:
            w2, cur = self._walk_path(X.factors[0], xs, cur)
            got = (join(w, w2) if w else w2), cur
        else:
            parts = [w]
            co = R.comp_of
            for f, ci in zip(X.factors, X.fcomp):
                w2, cur = self._walk_path(f, tuple(y for y in xs if co[y] == ci), cur)
                parts.append(w2)
            got = join(*parts), cur
        self.gmemo[key] = got
        return got

    def _kind(self, comps, ycomps) -> str:
        g = self.engine.graph
        u, v = self.u, self.v
        if len(comps) == 1:
            return "pro:CreateCyclesUnordered"
        small = [c for c in comps if len(c[0]) == 1 and not c[1]]
        if small:
            leaf = next(iter(small[0][0]))
            other = v if leaf == u else u
            deg = sum(1 for f in g.incident[other] if f in self.eset)
            return "pro:StretchHangingEdgeUnordered" if deg == 2 else "pro:AddHangingEdgeUnordered"
        # a segment joined at one of its ends (an edge to a leaf subdivided
        # from the leaf, default_order): the propositions' hanging edge with
        # the new vertex replaced by a segment, UD(segment, j) contractible
        for cv, ce in comps:
            end = u if u in cv else v
            if len(ce) == len(cv) - 1 and _is_path(self.engine, cv, ce) and \
                    sum(1 for f in g.incident[end] if f in ce) <= 1:
                other = v if end == u else u
                deg = sum(1 for f in g.incident[other] if f in self.eset)
                name = "pro:StretchHangingEdgeUnordered" if deg == 2 else "pro:AddHangingEdgeUnordered"
                return f"{name}, with a hanging segment of {len(ce) + 1} edges"
        return "graph-of-spaces step (bridge)"

    def _stable_description(self, Y: _Space, ycomps, word: Word) -> str:
        """The engine's reason for the stable letter of edge space Y, whose loop
        at this subproblem's base is ``word``; every claim in it is checked
        against that loop (who moves, who ends where, which edges it uses)."""
        g = self.engine.graph
        names = g.vertices
        e, u, v = self.e, self.u, self.v
        where = ", ".join(names[w] for w in Y.base)
        kind = self.kindname
        if kind == "pro:AddHangingEdgeUnordered" and self.k == 2:
            # the edges named are those of the loop the user gets: braid_group
            # takes this RAAG normal form (homotopic; it can drop an edge used
            # there and back).  Who ends where and each robot's net crossings
            # of e do not change under it, so the cycles' texts need no normal
            # form (taking it for them too made B_6(wheel(10)) ~25% slower)
            from .homotopy import shortened
            word = shortened(g, word)
        moved, permuted, used, net = _loop_facts(g, self.base, word, e)
        if kind == "pro:CreateCyclesUnordered":
            if self.k == 1 or not Y.base:
                return f"one robot runs around the cycle closed by edge {e}"
            if len(moved) == 1:  # the others wait at the base throughout
                return (f"one robot runs around the cycle closed by edge {e} while the others wait at "
                        f"{', '.join(names[w] for w in self.base if w != self.base[next(iter(moved))])}")
            if not permuted and len(net) == 1:
                # everyone returns and one robot's walk closes the cycle through
                # e; the others step aside for it (the part after ';' is what
                # narration.provenance drops)
                return (f"one robot runs around the cycle closed by edge {e}; the others wait at "
                        f"{where} while it crosses")
            # the robots go round together (exchanging places): no robot runs
            # round alone, so say only what the engine did (the loop crosses e
            # once: its exponent sum on e is 1)
            return (f"stable letter of the cycle closed by edge {e} ({names[u]} - {names[v]}): one robot "
                    f"crosses it while the others wait at {where}")
        if kind == "pro:AddHangingEdgeUnordered" and self.k == 2:
            centre = u if g.degree(u) > 1 and any(
                f in self.eset for f in g.incident[u] if f != e) and (
                sum(1 for f in g.incident[u] if f in self.eset) >= 3) else v
            tree_y = [Z for Z in self.ys if Z.goff < 0]
            branch = lambda Z: sorted(f for f in g.incident[centre] if f in self.eset and f != e  # noqa: E731
                                      and g.other_end(f, centre) in
                                      {w for s in Z.factors for w in s.vset})
            named = [e] + (branch(tree_y[0])[:1] if tree_y else []) + branch(Y)[:1]
            # the edges the loop uses: the triod's first (the paper's order), then
            # those the tree paths add to bring the robots there and back
            edges = [f for f in named if f in used] + sorted(used - set(named))
            listed = ", ".join(map(str, edges))
            if len(permuted) == 2:
                return f"two robots swap at {names[centre]} using edges {listed}"
            # the tree paths of UD(H - e, 2) can undo the exchange: no swap then
            return (f"stable letter of hanging edge {e} at {names[centre]} for the branches of edges "
                    f"{' and '.join(map(str, named[1:]))}, using edges {listed}")
        return (f"stable letter of the cylinder over UD({self._yname(Y)}, {self.k - 1}) x edge {e} "
                f"({names[u]} - {names[v]}); robots wait at {where} ({kind})")

    def _yname(self, Y: _Space) -> str:
        names = self.engine.graph.vertices
        parts = []
        for s in Y.factors:
            parts.append("{" + ", ".join(names[w] for w in sorted(s.vset)) + "}")
        return " x ".join(parts) if parts else "point"


class Simplified:
    """A subproblem's presentation after Tietze simplification: the surviving
    generators keep their motions, and step words are the raw ones with the
    eliminated generators substituted (so rewriting stays exact).  Simplifying
    each factor before it is used keeps the products' commutator relators and
    the cylinder relators few; without it the raw presentations of
    ``B_6(K_4)`` already have ~10^4 generators."""

    __slots__ = ("raw", "vset", "eset", "k", "base", "gens", "descs", "rels", "subst", "memo", "kind",
                 "gstruct")

    def __init__(self, raw: Sub):
        from .tietze import simplify
        self.raw = raw
        self.vset, self.eset, self.k, self.base, self.kind = raw.vset, raw.eset, raw.k, raw.base, raw.kind
        opts = raw.engine.tietze_options
        rels, kept, subst = simplify(len(raw.gens), raw.rels, **opts)
        self.gens = [raw.gens[i] for i in kept]
        gs = getattr(raw, "gstruct", None)
        self.gstruct = [gs[i] for i in kept] if gs is not None else None
        self.descs = [raw.descs[i] for i in kept]
        self.rels = [tuple(r.letters) for r in rels]
        self.subst = [tuple(w.letters) for w in subst]
        self.memo: dict = {}

    def path(self, x: Config) -> Word:
        return self.raw.path(x)

    def step(self, x: Config, L: int) -> Word:
        key = (x, L)
        w = self.memo.get(key)
        if w is None:
            sub = self.subst
            out: list[int] = []
            for y in self.raw.step(x, L):
                img = sub[y - 1] if y > 0 else inverse_word(sub[-y - 1])
                for z in img:
                    if out and out[-1] == -z:
                        out.pop()
                    else:
                        out.append(z)
            w = self.memo[key] = tuple(out)
        return w


# ------------------------------------------------------------ the engine
class Engine:
    """Memoized subproblems of one ambient graph under one construction order.

    Subproblem keys are (vertex set, edge set, k) in ambient indices, so an
    engine for a graph extended by new vertices and edges at the end can take
    over the memo of the smaller graph's engine (:meth:`extend`).
    """

    def __init__(self, graph: Graph, order: Sequence[int] | None = None, *, simplify_factors: bool = True,
                 _subs: dict | None = None):
        self.graph = graph
        self.order = list(order) if order is not None else default_order(graph)
        if sorted(self.order) != list(range(graph.num_edges)):
            raise ValueError("the order must list every edge exactly once")
        self.rank = [0] * graph.num_edges
        for i, f in enumerate(self.order):
            self.rank[f] = i
        self.subs: dict = _subs if _subs is not None else {}
        # (edge, other end) at each vertex, for the component searches
        self.nbrs = [[(f, graph.other_end(f, i)) for f in graph.incident[i]]
                     for i in range(graph.num_vertices)]
        self.gsubs: dict = {}  # generators-only subproblems (rsub)
        self.extended = False  # made by extend(): see ysub
        self._short: dict = {}
        self.short = False
        self.bar = None  # a progress bar (braidlang.progress) advanced per new subproblem
        self.simplify_factors = simplify_factors
        self.paths = True  # segments as contractible spaces, without recursion
        # inner generator loops in RAAG normal form: shorter loops, but slower
        # overall (measured); braid_group normalizes the top level instead
        self.normalize = False
        # cheap Tietze for factors: eliminations that do not lengthen the relators
        self.tietze_options = {"expand_limit": 1.0, "search": False}

    def extend(self, graph: Graph, order: Sequence[int] | None = None) -> "Engine":
        """An engine for a graph whose vertices and edges extend this one's,
        sharing the memo: the new edges come last in the order, in index
        order or as ``order`` (which must start with this engine's order)."""
        m = self.graph.num_edges
        if not is_extension(self.graph, graph):
            raise ValueError("the graph does not extend the engine's graph")
        order = list(order) if order is not None else self.order + list(range(m, graph.num_edges))
        if order[:m] != self.order:
            raise ValueError("the order of an extension must start with the engine's order")
        # a copy: two different extensions of one graph must not share entries
        E = Engine(graph, order,
                   simplify_factors=self.simplify_factors, _subs=dict(self.subs))
        E.gsubs = dict(self.gsubs)
        E.extended = True
        for memo in ("normal_forms", "normal_forms_by_id"):  # motions of the old edges stay valid
            if memo in self.__dict__:
                E.__dict__[memo] = dict(self.__dict__[memo])
        return E

    def short_gens(self, s) -> list[Word]:
        """The generators of an edge-space factor in RAAG normal form (MATH.md 6:
        homotopic valid loops, several times shorter than the nested tree paths)
        for the cylinder walks, whose cost is their length; cached per factor."""
        if not self.short:
            return s.gens
        key = id(s)
        got = self._short.get(key)
        if got is None or got[0] is not s:
            from .homotopy import shortened
            G = self.graph
            got = self._short[key] = (s, [shortened(G, w) for w in s.gens])
        return got[1]

    def normal_gen(self, s, j: int) -> Word:
        """Generator j of subproblem s in RAAG normal form (MATH.md 6: a
        homotopic valid loop), cached on s."""
        nf = s.info.setdefault("normal_gens", {})
        w = nf.get(j)
        if w is None:
            from .homotopy import Pile
            w = nf[j] = tuple(Pile(self.graph).extend(s.gens[j]).normal_form())
        return w

    def components(self, vset: frozenset, eset: frozenset) -> list[tuple[frozenset, frozenset]]:
        nbrs = self.nbrs
        seen: set[int] = set()
        out = []
        for r in sorted(vset):
            if r in seen:
                continue
            seen.add(r)
            cv, ce = [r], []
            stack = [r]
            while stack:
                for f, j in nbrs[stack.pop()]:
                    if f in eset:
                        ce.append(f)
                        if j not in seen:
                            seen.add(j)
                            cv.append(j)
                            stack.append(j)
            out.append((frozenset(cv), frozenset(ce)))
        return out

    def sub(self, vset: frozenset, eset: frozenset, k: int) -> Sub:
        """The memoized connected subproblem ``UD(H, k)``."""
        key = (vset, eset, k)
        s = self.subs.get(key)
        if s is None:
            s = self.subs[key] = self._new(vset, eset, k, False)
        return s

    def _new(self, vset: frozenset, eset: frozenset, k: int, gens_only: bool) -> Sub:
        if k > len(vset):
            raise ValueError(f"{k} robots do not fit on {len(vset)} vertices")
        g = self.graph
        if k == 0 or (not eset) or (k == len(vset) and not any(g.ends[f][0] == g.ends[f][1]
                                                                for f in eset)):
            s = PointSub(self, vset, eset, k)
        elif k == 1:
            s = GraphSub(self, vset, eset, k)
        elif self.paths and _is_path(self, vset, eset):
            s = PathSub(self, vset, eset, k)
        else:
            s = SplitSub(self, vset, eset, k, gens_only)
        if self.bar is not None:
            self.bar.advance()
        return s

    def rsub(self, vset: frozenset, eset: frozenset, k: int) -> Sub:
        """The subproblem with its base, tree paths and raw generators only
        (no relators, no step words) unless it is already computed in full."""
        key = (vset, eset, k)
        s = self.subs.get(key)
        if s is None:
            s = self.gsubs.get(key)
            if s is None:
                s = self._new(vset, eset, k, True)
                if isinstance(s, SplitSub):
                    self.gsubs[key] = s
                else:  # points, graphs and segments are complete anyway
                    self.subs[key] = s
        return s

    def bsub(self, vset: frozenset, eset: frozenset, k: int) -> "Sub":
        """The subproblem if it is already computed, else a stand-in with its
        base only (:meth:`base_of`; no generators): what a generators-only sub
        needs of its edge spaces."""
        key = (vset, eset, k)
        s = self.subs.get(key) or self.gsubs.get(key)
        if s is None:
            s = Sub(self, vset, eset, k)
            s.base = self.base_of(vset, eset, k)
        return s

    def base_of(self, vset: frozenset, eset: frozenset, k: int) -> Config:
        """The base configuration the subproblem ``UD(H, k)`` gets, without
        building it (the same choices as the subproblem classes: a point's
        vertices, a graph's least vertex, a segment's first k vertices from its
        lower end, a split's root vertex space).

        >>> from braidlang.families import theta
        >>> E = Engine(theta(3))
        >>> V, A = frozenset(range(E.graph.num_vertices)), frozenset(range(E.graph.num_edges))
        >>> E.base_of(V, A, 2) == E.sub(V, A, 2).base
        True
        """
        key = (vset, eset, k)
        s = self.subs.get(key) or self.gsubs.get(key)
        if s is not None:
            return s.base
        g = self.graph
        if k == 0:
            return ()
        if (not eset) or (k == len(vset) and not any(g.ends[f][0] == g.ends[f][1] for f in eset)):
            return tuple(sorted(vset))
        if k == 1:
            return (min(vset),)
        if self.paths and _is_path(self, vset, eset):
            return tuple(sorted(_segment_walk(g, vset, eset, k)[0]))
        rank = self.rank
        e = max(eset, key=rank.__getitem__)
        comps = self.components(vset, eset - {e})
        comps.sort(key=lambda c: (min((rank[f] for f in c[1]), default=len(rank)), min(c[0])))
        out: list[int] = []
        left = k
        for cv, ce in comps:
            t = min(len(cv), left)
            left -= t
            if t:
                out.extend(self.base_of(cv, ce, t))
        return tuple(sorted(out))

    def ysub(self, vset: frozenset, eset: frozenset, k: int, pv: frozenset, pe: frozenset):
        """An edge-space factor of the subproblem on (pv, pe): Tietze-simplified
        (:meth:`fsub`), except at the top of an extended engine (:meth:`extend`),
        where the edge spaces of the new edge are the only new subproblems and
        are taken generators-only (:meth:`rsub`): only a generating set of an
        edge group enters the amalgamation relators, so their own cylinder
        walks are skipped, at the price of a few more top-level generators to
        walk.  From scratch that trade is a loss (B_6(K_4) 0.49 -> 0.56 s,
        measured), in an extension a gain (grid 4x5, n = 3: 8x -> 10x)."""
        if self.extended and len(pe) == self.graph.num_edges and (vset, eset, k) not in self.subs:
            return self.rsub(vset, eset, k)
        return self.fsub(vset, eset, k)

    def fsub(self, vset: frozenset, eset: frozenset, k: int) -> "Sub | Simplified":
        """The subproblem as a factor of a bigger one: Tietze-simplified (when
        ``simplify_factors``), its step words rewritten in the survivors."""
        s = self.sub(vset, eset, k)
        if not self.simplify_factors or not isinstance(s, SplitSub) or not s.gens:
            return s
        f = s.info.get("final")
        if f is None:
            f = s.info["final"] = Simplified(s)
        return f

    def connected(self, k: int, vertices: Iterable[int] | None = None) -> Sub:
        """The subproblem of the whole graph (which must be connected) or of the
        component on ``vertices``."""
        if vertices is None:
            vset = frozenset(range(self.graph.num_vertices))
            eset = frozenset(range(self.graph.num_edges))
        else:
            vset = frozenset(vertices)
            eset = frozenset(f for f in range(self.graph.num_edges)
                             if self.graph.ends[f][0] in vset and self.graph.ends[f][1] in vset)
        return self.sub(vset, eset, k)

    def root_chain(self, S: Sub) -> list[Sub]:
        """The subproblems met by following the root vertex space down (the
        history of the computation along the construction order)."""
        chain = []
        while isinstance(S, SplitSub):
            chain.append(S)
            X = S.vs[0]
            big = [s for s in X.factors if s.k == S.k]
            if not big:
                break
            S = big[0].raw if isinstance(big[0], Simplified) else big[0]
        chain.append(S)
        return chain[::-1]


def is_extension(small: Graph, big: Graph) -> bool:
    """Whether ``big`` has ``small``'s vertices and edges as prefixes."""
    nv, ne = small.num_vertices, small.num_edges
    return big.vertices[:nv] == small.vertices and big.edges[:ne] == small.edges


# a few recent engines, so that a one-edge extension reuses the memo
_RECENT: list[Engine] = []
_RECENT_MAX = 4


def engine_for(graph: Graph, order: Sequence[int] | None = None) -> Engine:
    """An engine for ``graph``: a recent engine's memo is reused when ``graph``
    extends its graph (and the order is compatible)."""
    if order is None:  # an equal graph's engine only with this graph's own order
        order = default_order(graph)
    for E in reversed(_RECENT):
        if (E.graph is graph or E.graph == graph) and list(order) == E.order:
            return E
    for E in reversed(_RECENT):
        m = E.graph.num_edges
        if m < graph.num_edges and is_extension(E.graph, graph):
            # the new edges in the order the graph's own order gives them (a
            # new edge to a leaf is subdivided from the leaf: default_order)
            want = E.order + [f for f in order if f >= m]
            if list(order) == want:
                E2 = E.extend(graph, want)
                _remember(E2)
                return E2
    E = Engine(graph, order)
    _remember(E)
    return E


def _remember(E: Engine) -> None:
    _RECENT.append(E)
    del _RECENT[:-_RECENT_MAX]


def clear_cache() -> None:
    """Forget the recent engines (and their memoized subproblems)."""
    _RECENT.clear()


class Product:
    """``UD(G, n)`` restricted to one distribution of the robots over the
    components of a disconnected G: the product of the components' spaces, so
    pi_1 is the direct product (the factors' generators and relators, and
    commutators between generators of different factors)."""

    def __init__(self, engine: Engine, factors: list[Sub]):
        self.engine = engine
        self.factors = factors
        self.k = sum(s.k for s in factors)
        self.base = self._merge(factors)
        self.kind = "product of components"
        self.gens: list[Word] = []
        self.descs: list[str] = []
        self.rels: list[Word] = []
        self.offsets: list[int] = []
        self.comp_of: dict[int, int] = {}
        for i, s in enumerate(factors):
            for w in s.vset:
                self.comp_of[w] = i
            self.offsets.append(len(self.gens))
            self.gens.extend(s.gens)
            self.descs.extend(s.descs)
            self.rels.extend(shift_word(r, self.offsets[i]) for r in s.rels)
        for i in range(len(factors)):
            for j in range(i + 1, len(factors)):
                for a in range(len(factors[i].gens)):
                    for b in range(len(factors[j].gens)):
                        self.rels.append(commutator(self.offsets[i] + a, self.offsets[j] + b))

    @staticmethod
    def _merge(factors) -> Config:
        return tuple(sorted(v for s in factors for v in s.base))

    def _project(self, x, i: int):
        """The part of configuration x in factor i."""
        co = self.comp_of
        return tuple(y for y in x if co[y] == i)

    def step(self, x: Config, L: int) -> Word:
        i = self.comp_of[self.engine.graph.ends[abs(L) - 1][0]]
        return shift_word(self.factors[i].step(self._project(x, i), L), self.offsets[i])

    def path(self, x: Config) -> Word:
        out: list[int] = []
        for i, s in enumerate(self.factors):
            out.extend(s.path(self._project(x, i)))
        return tuple(out)

    walk = Sub.walk


# ------------------------------------------------ the 2-point theory (section 4.2)
def cycle_vertices(graph: Graph, removed: Iterable[int] = (), edges: Iterable[int] | None = None) -> set[int]:
    """Vertices lying on a cycle of the subgraph on ``edges`` (default all)
    minus the vertices ``removed`` (a loop or two parallel edges is a cycle):
    the ends of its non-bridge edges.

    >>> from braidlang.families import complete_graph
    >>> sorted(cycle_vertices(complete_graph(4), [0])), cycle_vertices(complete_graph(4), [0, 1])
    ([1, 2, 3], set())
    """
    import networkx as nx
    drop = set(removed)
    es = [f for f in (range(graph.num_edges) if edges is None else edges)
          if graph.ends[f][0] not in drop and graph.ends[f][1] not in drop]
    mult: dict[frozenset, int] = {}
    simple = nx.Graph()
    out: set[int] = set()
    for f in es:
        a, b = graph.ends[f]
        if a == b:
            out.add(a)
            continue
        key = frozenset((a, b))
        mult[key] = mult.get(key, 0) + 1
        simple.add_edge(a, b)
    bridges = {frozenset(e) for e in nx.bridges(simple)} if simple.number_of_edges() else set()
    for key, c in mult.items():
        if c > 1 or key not in bridges:
            out |= key
    return out


def is_light_planar(graph: Graph) -> bool:
    """Kurlin's *light* planar graphs (connected, planar, every cycle C has an
    edge h on it such that no cycle of ``G - closure(h)`` meets C): a thin
    wrapper over :func:`braidlang.light_planar.is_light_planar`, the one
    implementation.

    >>> from braidlang.families import complete_graph, cycle
    >>> is_light_planar(cycle(5)), is_light_planar(complete_graph(4)), is_light_planar(complete_graph(5))
    (True, True, False)
    """
    from .light_planar import is_light_planar as exact
    return exact(graph)


def choose_edge_order(graph: Graph) -> list[int] | None:
    """A construction order as in ``lem:ChooseEdge`` as a list of the graph's
    edge indices (the engine's ``order``), or None when there is none: the
    spanning tree in the order :func:`braidlang.light_planar.build_as_in_choose_edge`
    grows it (breadth first: segment, hanging edges, stretches), then the
    cycle-closing edges h_1, h_2, ...  A thin wrapper over that module (which
    also gives the rebuilt Graph with its steps).

    >>> from braidlang.families import complete_graph
    >>> order = choose_edge_order(complete_graph(4))
    >>> sorted(order) == list(range(6)), choose_edge_order(complete_graph(5))
    (True, None)
    """
    from .light_planar import build_as_in_choose_edge
    if not graph.is_connected() or graph.num_edges == 0:
        return None
    built = build_as_in_choose_edge(graph)
    if built is None:
        return None
    return list(built.tree) + list(built.order)


def two_point_rank(graph: Graph, order: Sequence[int]) -> int:
    """The number of generators the engine's ``B_2`` presentation has for a
    graph built in ``order`` as in ``lem:ChooseEdge``: the tree's triod swaps,
    ``sum (deg_T v - 1)(deg_T v - 2)/2`` over the spanning tree T, plus one
    stable letter per component of ``G_i - Nbhd(h)`` for each cycle-closing
    edge h.  (``pro:2pointGroupsUnordered`` claims one per h and counts degrees
    in G, which is wrong: ``B_2(K_4)`` is free of rank 4, not 7.)

    >>> from braidlang.families import complete_graph
    >>> K4 = complete_graph(4)
    >>> two_point_rank(K4, choose_edge_order(K4))
    4
    """
    E = Engine(graph)
    m = graph.num_vertices
    built: list[int] = []
    deg = [0] * m
    total = 0
    present: set[int] = set()
    for h in order:
        a, b = graph.ends[h]
        comps_before = E.components(frozenset(present) | {a, b} if present else frozenset({a, b}),
                                    frozenset(built))
        closes = any(a in vs and b in vs for vs, _ in comps_before) and present
        if closes:
            keep = frozenset(present) - {a, b}
            near = frozenset(f for f in built if a not in graph.ends[f] and b not in graph.ends[f])
            total += len(E.components(keep, near))
        else:
            for x in (a, b):
                deg[x] += 1
        built.append(h)
        present |= {a, b}
    return total + sum((d - 1) * (d - 2) // 2 for d in deg if d >= 3)


# ------------------------------------------------ ordered robots (lem:RecursiveConstructionOrdered)
# An ordered configuration is a tuple of (robot label, vertex) pairs sorted by
# label, so that a subproblem's robots are any set of labels and restricting to
# a component keeps each robot's identity (robot i is robot i throughout).
OConfig = tuple[tuple[int, int], ...]


def _omove(x: OConfig, a: int, b: int) -> OConfig:
    return tuple((r, b) if w == a else (r, w) for r, w in x)


def _oinsert(x: OConfig, r: int, w: int) -> OConfig:
    lst = list(x)
    insort(lst, (r, w))
    return tuple(lst)


def _oremove(x: OConfig, w: int) -> tuple[int, OConfig]:
    """The label of the robot at w, and the configuration without it."""
    for i, (r, y) in enumerate(x):
        if y == w:
            return r, x[:i] + x[i + 1:]
    raise ValueError(f"no robot at vertex {w}")


def _omerge(parts: Iterable[OConfig]) -> OConfig:
    return tuple(sorted(p for x in parts for p in x))


def _assignments(labels: Sequence[int], caps: Sequence[int]) -> list[tuple[frozenset, ...]]:
    """All ways of sending the labelled robots to boxes of the given capacities,
    the ones with more robots in the first boxes first."""
    out: list[tuple[frozenset, ...]] = []
    nb = len(caps)

    def rec(i: int, acc: list[list[int]]) -> None:
        if i == len(labels):
            out.append(tuple(frozenset(a) for a in acc))
            return
        for j in range(nb):
            if len(acc[j]) < caps[j]:
                acc[j].append(labels[i])
                rec(i + 1, acc)
                acc[j].pop()

    rec(0, [[] for _ in range(nb)])
    out.sort(key=lambda a: tuple(-len(s) for s in a))
    return out


class _UF:
    def __init__(self, n: int):
        self.p = list(range(n))

    def find(self, i: int) -> int:
        p = self.p
        while p[i] != i:
            p[i] = p[p[i]]
            i = p[i]
        return i

    def union(self, i: int, j: int) -> None:
        a, b = self.find(i), self.find(j)
        if a != b:
            self.p[max(a, b)] = min(a, b)


class ONode:
    """The components of ``OD(H, R)`` for a connected subgraph H and a set R of
    robot labels.  Unlike ``UD``, ``OD`` of a connected graph can be
    disconnected (a path, a cycle, or too few free vertices), so components are
    found by the same recursion as the groups: the components of
    ``OD(H - e, R)`` (vertex spaces, products over the sides of H - e) joined by
    the edge spaces ``OD(H - Nbhd(e), R - {i}) x e`` (robot i on e), with a
    union-find; nothing enumerates configurations.  ``cids`` are the
    components' ids, ``base[cid]`` a configuration in each, ``label(x)`` the id
    of x's component."""

    def __init__(self, engine: "OrderedEngine", vset: frozenset, eset: frozenset, R: frozenset):
        self.engine = engine
        self.vset, self.eset, self.R = vset, eset, R
        self.memo: dict = {}
        g = engine.graph
        labels = sorted(R)
        self.split = False
        if len(R) <= 1 or not eset:
            self.cids = [0]
            w = min(vset)
            self.base = {0: tuple((r, w) for r in labels)}
            return
        if len(R) == len(vset) and not any(g.ends[f][0] == g.ends[f][1] for f in eset):
            # every vertex occupied and no loop: no robot can move, one point per
            # arrangement
            from itertools import permutations
            vs = sorted(vset)
            self.cids = [tuple(zip(labels, p)) for p in permutations(vs)]
            self.base = {c: c for c in self.cids}
            self.frozen = True
            return
        self.frozen = False
        self.split = True
        rank = engine.rank
        e = max(eset, key=rank.__getitem__)
        u, v = g.ends[e]
        self.e, self.u, self.v = e, u, v
        comps = engine.components(vset, eset - {e})
        comps.sort(key=lambda c: (min((rank[f] for f in c[1]), default=len(rank)), min(c[0])))
        self.comps = comps
        self.comp_of = {w: ci for ci, (vs_, _) in enumerate(comps) for w in vs_}
        near = set(g.incident[u]) | set(g.incident[v])
        ycomps = engine.components(vset - {u, v}, frozenset(f for f in eset if f not in near))
        ycomps.sort(key=lambda c: min(c[0]))
        self.ycomps = ycomps
        self.ycomp_of = {w: ci for ci, (vs_, _) in enumerate(ycomps) for w in vs_}
        # vertex spaces: (assignment of robots to the sides, component of each factor)
        self.Xs: list[tuple] = []
        self.X_index: dict = {}
        self.X_base: list[OConfig] = []
        for a in _assignments(labels, [len(c[0]) for c in comps]):
            self._products(a, comps, self.Xs, self.X_index, self.X_base)
        # edge spaces: robot i on e, the others distributed over H - Nbhd(e)
        self.Ys: list[tuple] = []
        self.Y_index: dict = {}
        self.Y_base: list[OConfig] = []
        self.Y_ends: list[tuple[int, int]] = []
        caps = [len(c[0]) for c in ycomps]
        for i in labels:
            rest = [r for r in labels if r != i]
            for a in _assignments(rest, caps):
                before = len(self.Ys)
                self._products(a, ycomps, self.Ys, self.Y_index, self.Y_base, prefix=(i,))
                for b in range(before, len(self.Ys)):
                    cb = self.Y_base[b]
                    self.Y_ends.append((self.xindex(_oinsert(cb, i, u)), self.xindex(_oinsert(cb, i, v))))
        uf = _UF(len(self.Xs))
        for xa, xb in self.Y_ends:
            uf.union(xa, xb)
        self.X_root = [uf.find(i) for i in range(len(self.Xs))]
        self.cids = sorted(set(self.X_root))
        self.base = {c: self.X_base[c] for c in self.cids}

    def _products(self, a, comps, out, index, bases, prefix=()):
        E = self.engine
        nodes = [E.node(comps[ci][0], comps[ci][1], s) if s else None for ci, s in enumerate(a)]
        lists = [n.cids if n is not None else [None] for n in nodes]
        from itertools import product
        for cs in product(*lists):
            key = prefix + (a, cs)
            index[key] = len(out)
            out.append(key)
            bases.append(_omerge(n.base[c] for n, c in zip(nodes, cs) if n is not None))

    def _key(self, x: OConfig, comps, comp_of) -> tuple:
        parts: list[list] = [[] for _ in comps]
        for p in x:
            parts[comp_of[p[1]]].append(p)
        a = tuple(frozenset(r for r, _ in pt) for pt in parts)
        E = self.engine
        cs = tuple(E.node(comps[ci][0], comps[ci][1], s).label(tuple(parts[ci])) if s else None
                   for ci, s in enumerate(a))
        return (a, cs)

    def xindex(self, x: OConfig) -> int:
        """The vertex space (index into ``Xs``) containing x."""
        i = self.memo.get(x)
        if i is None:
            i = self.memo[x] = self.X_index[self._key(x, self.comps, self.comp_of)]
        return i

    def yindex(self, i: int, c: OConfig) -> int:
        """The edge space containing c (robot i on e)."""
        return self.Y_index[(i,) + self._key(c, self.ycomps, self.ycomp_of)]

    def label(self, x: OConfig):
        """The id of the component of ``OD(H, R)`` containing x."""
        if not self.split:
            return x if getattr(self, "frozen", False) else 0
        return self.X_root[self.xindex(x)]


class OSub:
    """A component of ``OD(H, R)`` (connected H): base, generators (ordered
    motion words from the base), descriptions, relators, tree paths and step
    words, as :class:`SplitSub` for unordered robots."""

    def __init__(self, engine: "OrderedEngine", node: ONode, cid):
        self.engine, self.node, self.cid = engine, node, cid
        self.vset, self.eset, self.R = node.vset, node.eset, node.R
        self.k = len(node.R)
        self.base: OConfig = node.base[cid]
        self.gens: list[Word] = []
        self.descs: list[str] = []
        self.rels: list[Word] = []
        self.memo: dict = {}
        self.pmemo: dict = {}
        self.info: dict = {}
        g = engine.graph
        if node.split:
            self._split()
        elif self.k == 1 and node.eset:
            self.kind = "graph"
            r = next(iter(node.R))
            self.parent, tree = _bfs_tree(engine, min(node.vset), node.eset)
            self.gen_of_edge: dict[int, int] = {}
            for f in sorted(node.eset - tree, key=engine.rank.__getitem__):
                a, b = g.ends[f]
                self.gen_of_edge[f] = len(self.gens)
                self.gens.append(reduce_word(self._gpath(a) + (f + 1,) + inverse_word(self._gpath(b))))
                self.descs.append(f"robot {r + 1} runs around the cycle closed by edge {f}"
                                  if a != b else f"robot {r + 1} runs around loop edge {f}")
        else:
            self.kind = "point"

    # --------------------------------------------------------- one robot
    def _gpath(self, w: int) -> Word:
        return _tree_path(self.engine.graph, self.parent, self.pmemo, w)

    # --------------------------------------------------------- the split
    def _split(self) -> None:
        N, E, g = self.node, self.engine, self.engine.graph
        e, u, v = N.e, N.u, N.v
        names = g.vertices
        xs = [i for i in range(len(N.Xs)) if N.X_root[i] == self.cid]
        ys = [b for b in range(len(N.Ys)) if N.X_root[N.Y_ends[b][0]] == self.cid]
        self.X: dict[int, _Space] = {}
        for i in xs:
            a, cs = N.Xs[i]
            X = _Space.over(a, lambda ci, s: E.ofsub(N.comps[ci][0], N.comps[ci][1], s, cs[ci]))
            X.base = N.X_base[i]
            self.X[i] = X
        self.Y: dict[int, _Space] = {}
        for b in ys:
            i, a, cs = N.Ys[b]
            Y = _Space.over(a, lambda ci, s: E.ofsub(N.ycomps[ci][0], N.ycomps[ci][1], s, cs[ci]))
            Y.base = N.Y_base[b]
            self.Y[b] = Y
        # spanning tree of the graph of components, from the first vertex space
        adj: dict[int, list[int]] = {i: [] for i in xs}
        for b in ys:
            au, av = N.Y_ends[b]
            adj[au].append(b)
            if av != au:
                adj[av].append(b)
        root = xs[0]
        self.X[root].T = ()
        order, seen, tree_b = [root], {root}, set()
        q = deque([root])
        while q:
            a = q.popleft()
            for b in adj[a]:
                au, av = N.Y_ends[b]
                other = av if au == a else au
                if other in seen:
                    continue
                seen.add(other)
                tree_b.add(b)
                r = N.Ys[b][0]
                cb = self.Y[b].base
                Xa, Xo = self.X[a], self.X[other]
                if au == a:
                    Xo.T = reduce_word(Xa.T + self._xpath(Xa, _oinsert(cb, r, u)) + (e + 1,)
                                       + inverse_word(self._xpath(Xo, _oinsert(cb, r, v))))
                else:
                    Xo.T = reduce_word(Xa.T + self._xpath(Xa, _oinsert(cb, r, v)) + (-(e + 1),)
                                       + inverse_word(self._xpath(Xo, _oinsert(cb, r, u))))
                order.append(other)
                q.append(other)
        assert len(seen) == len(xs)
        self.kind = self._kind()
        for i in order:
            X = self.X[i]
            X.goff = len(self.gens)
            Tinv = inverse_word(X.T)
            for s in X.factors:
                others = [f"{r + 1} at {names[w]}" for r, w in X.base if w not in s.vset]
                extra = f"; robots {', '.join(others)} wait" if others else ""
                for gw, gd in zip(s.gens, s.descs):
                    self.gens.append(reduce_word(X.T + gw + Tinv) if X.T else gw)
                    self.descs.append(gd if " wait" in gd else gd + extra)
        for b in ys:
            Y = self.Y[b]
            if b in tree_b:
                Y.goff = -1
                continue
            r = N.Ys[b][0]
            au, av = N.Y_ends[b]
            Xu, Xv = self.X[au], self.X[av]
            cu, cv = _oinsert(Y.base, r, u), _oinsert(Y.base, r, v)
            loop = (Xu.T + self._xpath(Xu, cu) + (e + 1,) + inverse_word(self._xpath(Xv, cv))
                    + inverse_word(Xv.T))
            Y.goff = len(self.gens)
            self.gens.append(reduce_word(loop))
            where = ", ".join(f"{q + 1} at {names[w]}" for q, w in Y.base)
            self.descs.append(f"robot {r + 1} crosses edge {e} ({names[u]} - {names[v]})"
                              + (f" while robots {where} wait" if where else "")
                              + f": stable letter of the cylinder over OD({self._yname(Y)}, {self.k - 1}) x e"
                              f" ({self.kind})")
        rels = self.rels
        for i in order:
            X = self.X[i]
            for fi, s in enumerate(X.factors):
                rels.extend(shift_word(w, X.goff + X.foff[fi]) for w in s.rels)
            for p in range(len(X.factors)):
                for q2 in range(p + 1, len(X.factors)):
                    op, oq = X.goff + X.foff[p], X.goff + X.foff[q2]
                    for a in range(len(X.factors[p].gens)):
                        for b in range(len(X.factors[q2].gens)):
                            rels.append(commutator(op + a, oq + b))
        self.info["cylinder_relators"] = 0
        for b in ys:
            Y = self.Y[b]
            r = N.Ys[b][0]
            t = (Y.goff + 1,) if Y.goff >= 0 else ()
            tinv = inverse_word(t)
            cu, cv = _oinsert(Y.base, r, u), _oinsert(Y.base, r, v)
            for s in Y.factors:
                for gw in s.gens:
                    wu, _ = self.walk(cu, gw)
                    wv, _ = self.walk(cv, gw)
                    w = reduce_word(wu + t + inverse_word(wv) + tinv)
                    if w:
                        rels.append(w)
                        self.info["cylinder_relators"] += 1
        self.info.update(vertex_spaces=len(xs), edge_spaces=len(ys),
                         stable_letters=sum(1 for b in ys if self.Y[b].goff >= 0))

    def _kind(self) -> str:
        N = self.node
        if len(N.comps) == 1:
            return "lem:RecursiveConstructionOrdered (closing a cycle)"
        if any(len(c[0]) == 1 and not c[1] for c in N.comps):
            return "lem:RecursiveConstructionOrdered (hanging edge)"
        return "lem:RecursiveConstructionOrdered (bridge)"

    def _yname(self, Y: _Space) -> str:
        names = self.engine.graph.vertices
        parts = ["{" + ", ".join(names[w] for w in sorted(s.vset)) + "}" for s in Y.factors]
        return " x ".join(parts) if parts else "point"

    def _xpath(self, X: _Space, x: OConfig) -> Word:
        out: list[int] = []
        co = self.node.comp_of
        for s, ci in zip(X.factors, X.fcomp):
            out.extend(s.path(tuple(p for p in x if co[p[1]] == ci)))
        return tuple(out)

    def _ypath(self, Y: _Space, c: OConfig) -> Word:
        out: list[int] = []
        co = self.node.ycomp_of
        for s, ci in zip(Y.factors, Y.fcomp):
            out.extend(s.path(tuple(p for p in c if co[p[1]] == ci)))
        return tuple(out)

    # --------------------------------------------------------- paths and steps
    def path(self, x: OConfig) -> Word:
        """The tree path from the base to x (in this component)."""
        N = self.node
        if not N.split:
            return self._gpath(x[0][1]) if self.kind == "graph" else ()
        p = self.pmemo.get(x)
        if p is None:
            X = self.X[N.xindex(x)]
            p = reduce_word(X.T + self._xpath(X, x)) if X.T else self._xpath(X, x)
            self.pmemo[x] = p
        return p

    def step(self, x: OConfig, L: int) -> Word:
        """The word of the loop ``P(x) . L . P(y)^-1``."""
        N = self.node
        if not N.split:
            if self.kind != "graph":
                return ()
            gi = self.gen_of_edge.get(abs(L) - 1)
            return () if gi is None else (((gi + 1),) if L > 0 else (-(gi + 1),))
        key = (x, L)
        w = self.memo.get(key)
        if w is not None:
            return w
        f = abs(L) - 1
        if f != N.e:
            X = self.X[N.xindex(x)]
            ci = N.comp_of[self.engine.graph.ends[f][0]]
            fi = X.fcomp.index(ci)
            co = N.comp_of
            w = shift_word(X.factors[fi].step(tuple(p for p in x if co[p[1]] == ci), L),
                           X.goff + X.foff[fi])
        elif L > 0:
            w = self._cross(*_oremove(x, N.u))
        else:
            w = inverse_word(self._cross(*_oremove(x, N.v)))
        self.memo[key] = w
        return w

    def _cross(self, r: int, c: OConfig) -> Word:
        N = self.node
        Y = self.Y[N.yindex(r, c)]
        t = (Y.goff + 1,) if Y.goff >= 0 else ()
        if c == Y.base:
            return t
        q = self._ypath(Y, c)
        w1, _ = self.walk(_oinsert(Y.base, r, N.u), q)
        w2, _ = self.walk(_oinsert(Y.base, r, N.v), q)
        return reduce_word(inverse_word(w1) + t + w2)

    def walk(self, start: OConfig, letters: Sequence[int]) -> tuple[Word, OConfig]:
        """The word of a path from ``start`` along ``letters`` (and its end)."""
        return _walk(self, start, letters, _omove)


class OProduct(Product):
    """A component of ``OD(G, R)`` for disconnected G: a product of components
    of the factors (which robots go where, and the component in each)."""

    @staticmethod
    def _merge(factors) -> OConfig:
        return _omerge(s.base for s in factors)

    def _project(self, x, i: int):
        co = self.comp_of
        return tuple(p for p in x if co[p[1]] == i)

    walk = OSub.walk


class OrderedEngine(Engine):
    """The engine for ordered robots: memoized :class:`ONode` (components of
    ``OD(H, R)``) and :class:`OSub` (one component's group) on keys of ambient
    vertex and edge sets and robot labels, under the same construction order.

    >>> from braidlang.families import star
    >>> E = OrderedEngine(star(3))
    >>> N = E.node(frozenset(range(4)), frozenset(range(3)), frozenset({0, 1}))
    >>> len(N.cids), len(E.ofsub(N.vset, N.eset, N.R, N.cids[0]).gens)   # P_2(triod) = Z
    (1, 1)
    """

    def __init__(self, graph: Graph, order: Sequence[int] | None = None, *, simplify_factors: bool = True):
        super().__init__(graph, order, simplify_factors=simplify_factors)
        self.nodes: dict = {}
        self.osubs: dict = {}

    def node(self, vset: frozenset, eset: frozenset, R: frozenset) -> ONode:
        key = (vset, eset, R)
        N = self.nodes.get(key)
        if N is None:
            if len(R) > len(vset):
                raise ValueError(f"{len(R)} robots do not fit on {len(vset)} vertices")
            N = self.nodes[key] = ONode(self, vset, eset, R)
        return N

    def osub(self, vset: frozenset, eset: frozenset, R: frozenset, cid) -> OSub:
        key = (vset, eset, R, cid)
        s = self.osubs.get(key)
        if s is None:
            s = self.osubs[key] = OSub(self, self.node(vset, eset, R), cid)
            if self.bar is not None:
                self.bar.advance()
        return s

    def ofsub(self, vset: frozenset, eset: frozenset, R: frozenset, cid):
        """The component as a factor of a bigger space (Tietze-simplified)."""
        s = self.osub(vset, eset, R, cid)
        if not self.simplify_factors or not s.node.split or not s.gens:
            return s
        f = s.info.get("final")
        if f is None:
            f = s.info["final"] = Simplified(s)
        return f

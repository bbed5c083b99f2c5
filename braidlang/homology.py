"""H_1 of a component of ``UD(G, n)`` / ``OD(G, n)`` from its cellular chain complex.

A BFS spanning tree of the 1-skeleton gives a basis of the cycle space: one
fundamental cycle per non-tree 1-cell.  H_1 is the quotient of that free
abelian group by the boundaries of the squares, each written in the basis (a
square's four sides, tree sides dropped).  The relation matrix is very sparse
with mostly unit entries, so we first eliminate unit pivots sparsely, keeping
for each eliminated basis element its expression in the others, and bring
only the small rest to Smith normal form with transforms (sympy's
``smith_normal_decomp``).  A loop's class is then its vector of signed
non-tree crossings, pushed through the eliminations and the Smith transform:
free coordinates first, then each torsion coordinate modulo its invariant.

This deliberately shares nothing with :mod:`braidlang.reference` beyond the
cube complex (no collapsing, no Tietze moves), so ``verify`` can compare them.

:class:`FirstHomology` lists the whole 2-skeleton, which is out of reach
beyond a few hundred thousand cells.  :class:`MorseHomology` (what ``verify``
uses) lists only the critical cells of Farley and Sabalka's discrete gradient
(:class:`MorseComplex`) and flows chains to them, cell by cell and memoized:
H_1 of UD(K_4, 7) (4 * 10^8 cells) from 23/197/540 critical 0/1/2-cells in
half a second.

>>> from braidlang.families import complete_graph
>>> H = FirstHomology(complete_graph(5), 2)
>>> H.invariants(), H.rank, H.torsion
([0, 0, 0, 0, 0, 0, 2], 6, [2])
"""
from __future__ import annotations

import heapq
from itertools import permutations
from typing import Iterable, Sequence


from .configuration_space import ConfigurationSpace
from .graph import Graph
from .motion import Motion, MotionError


def cycle_columns(S) -> tuple[list[int], int]:
    """For a 2-skeleton S: the basis index of each 1-cell outside S's spanning
    tree (-1 for tree cells; those cells form a basis of the cycle space), and
    how many there are."""
    in_tree = {abs(x) - 1 for x in S.spanning_tree()[1:]}
    column = [-1] * S.num_cells
    ncols = 0
    for c in range(S.num_cells):
        if c not in in_tree:
            column[c] = ncols
            ncols += 1
    return column, ncols


def chain_vector(signed_cells, column: list[int]) -> dict[int, int]:
    """The 1-chain of signed 1-cells (+-(cell+1)) in cycle-basis coordinates."""
    r: dict[int, int] = {}
    for s in signed_cells:
        j = column[abs(s) - 1]
        if j >= 0:
            v = r.get(j, 0) + (1 if s > 0 else -1)
            if v:
                r[j] = v
            else:
                del r[j]
    return r


def _check_loop(loop, space: ConfigurationSpace, base: tuple[int, ...]) -> None:
    """Raise MotionError unless ``loop`` is a loop at ``base`` in ``space``.

    A motion on another graph, or an unordered one given to OD (a swap of two
    robots is a loop in UD, not in OD), read as this space's cells gave a
    wrong class or an IndexError, so both are refused by name.

    >>> from braidlang.families import star
    >>> X = ConfigurationSpace(star(3), 2, ordered=True)
    >>> swap = Motion(star(3), ["1", "v"], [3, 1, 2, -3, -1, -2])   # unordered
    >>> _check_loop(swap, X, (0, 1))
    Traceback (most recent call last):
    ...
    braidlang.motion.MotionError: the motion is of unordered robots, but this H_1 is of ordered ones
    """
    if not isinstance(loop, Motion):
        raise TypeError(f"a loop must be a Motion, not {type(loop).__name__}")
    if loop.graph is not space.graph and loop.graph != space.graph:
        raise MotionError("the motion lives on another graph than this H_1's")
    if loop.ordered != space.ordered:
        kinds = ("unordered", "ordered") if space.ordered else ("ordered", "unordered")
        raise MotionError(f"the motion is of {kinds[0]} robots, but this H_1 is of {kinds[1]} ones")
    if loop.start_idx != base or not loop.is_loop:
        raise MotionError("the motion is not a loop at the base configuration of this component")


def _space(space_or_graph: ConfigurationSpace | Graph, n: int | None, ordered: bool) -> ConfigurationSpace:
    """The configuration space given, or the one of a graph with n robots."""
    if isinstance(space_or_graph, ConfigurationSpace):
        return space_or_graph
    if n is None:
        raise ValueError("give the number of robots")
    return ConfigurationSpace(space_or_graph, n, ordered)


class FirstHomology:
    """``H_1`` of the component of ``base`` in ``UD(G, n)`` (``OD`` if ordered).

    ``space_or_graph`` is a :class:`ConfigurationSpace` (then ``n`` and
    ``ordered`` are taken from it) or a graph.

    >>> from braidlang.families import star
    >>> from braidlang.motion import Motion
    >>> H = FirstHomology(star(3), 2, base=["1", "2"])      # a circle: Z
    >>> loop = Motion(star(3), ["1", "2"], [1, 3, -2, -1, -3, 2])
    >>> H.invariants(), H.class_of(loop), H.class_of(loop ** -2)
    ([0], (-1,), (2,))
    """

    def __init__(self, space_or_graph: ConfigurationSpace | Graph, n: int | None = None,
                 ordered: bool = False, base: Iterable | None = None):
        space = _space(space_or_graph, n, ordered)
        self.space = space
        S = self.skeleton = space.two_skeleton(base)
        self.base = S.configs[0]
        self._column, ncols = cycle_columns(S)  # non-tree 1-cell -> basis index
        self.num_basis = ncols
        rows = [r for r in (chain_vector(sq, self._column) for sq in S.squares) if r]
        self.num_relations = len(rows)
        rest, self._subst = _eliminate_units(rows, ncols)
        self._when = {j: t for t, (j, _) in enumerate(self._subst)}
        eliminated = self._when
        dense_cols = sorted({j for r in rest for j in r})
        dset = set(dense_cols)
        self._loose = [j for j in range(ncols) if j not in eliminated and j not in dset]
        self._dense_pos = {j: k for k, j in enumerate(dense_cols)}
        self._V: list[list[int]] = []
        diag: list[int] = []
        if rest:
            # sympy only here: importing it costs 0.1-0.2 s, which verify()'s Morse path never needs
            from sympy import Matrix, ZZ
            from sympy.matrices.normalforms import smith_normal_decomp
            A = Matrix([[r.get(j, 0) for j in dense_cols] for r in rest])
            D, _, V = smith_normal_decomp(A, domain=ZZ)
            self._V = [[int(V[i, k]) for k in range(V.cols)] for i in range(V.rows)]
            diag = [abs(int(D[k, k])) for k in range(min(D.rows, D.cols))]
        diag += [0] * (len(dense_cols) - len(diag))
        self._diag = diag
        self._free_coords = [k for k, d in enumerate(diag) if d == 0]
        self._torsion_coords = [k for k, d in enumerate(diag) if d > 1]
        self.rank: int = len(self._free_coords) + len(self._loose)
        self.torsion: list[int] = [diag[k] for k in self._torsion_coords]

    def __repr__(self) -> str:
        return f"<H_1 = {self.describe()}>"

    def describe(self) -> str:
        """``Z^6 + Z/2`` style text."""
        parts = ([f"Z^{self.rank}" if self.rank > 1 else "Z"] if self.rank else []) + \
                [f"Z/{d}" for d in self.torsion]
        return " + ".join(parts) if parts else "0"

    def invariants(self) -> list[int]:
        """GAP's ``AbelianInvariants``: 0 per Z, then prime powers of the torsion, sorted."""
        from sympy import factorint
        pp = []
        for d in self.torsion:
            pp.extend(p ** k for p, k in factorint(d).items())
        return [0] * self.rank + sorted(pp)

    @property
    def moduli(self) -> list[int]:
        """The modulus of each coordinate of a class: 0 (free) or the invariant factor."""
        return [0] * self.rank + list(self.torsion)

    # -------------------------------------------------------------- classes
    def class_of_cells(self, signed_cells: Sequence[int]) -> tuple[int, ...]:
        """The class of a closed walk given by its signed 1-cells (``+-(c+1)``)."""
        v = chain_vector(signed_cells, self._column)
        # substitute eliminated basis elements in elimination order; a
        # substitution only involves elements eliminated later, so a heap of
        # the ones present touches only what the walk reaches
        when = self._when
        heap = [when[j] for j in v if j in when]
        heapq.heapify(heap)
        while heap:
            t = heapq.heappop(heap)
            j, sub = self._subst[t]
            c = v.pop(j, 0)
            if not c:
                continue
            for k, a in sub.items():
                old = v.get(k, 0)
                v[k] = old + c * a
                if not old and k in when:
                    heapq.heappush(heap, when[k])
        x = [0] * len(self._diag)
        for j, c in v.items():
            if c and j in self._dense_pos:
                x[self._dense_pos[j]] = c
        y = [0] * len(self._diag)
        for i, xi in enumerate(x):
            if xi:
                row = self._V[i]
                for k in range(len(y)):
                    if row[k]:
                        y[k] += xi * row[k]
        out = [y[k] for k in self._free_coords] + [v.get(j, 0) for j in self._loose]
        out += [y[k] % self._diag[k] for k in self._torsion_coords]
        return tuple(out)

    def class_of(self, loop: Motion) -> tuple[int, ...]:
        """The class of a loop at the base: free coordinates, then torsion ones
        reduced modulo :attr:`torsion`."""
        _check_loop(loop, self.space, self.base)
        return self.class_of_cells(self.skeleton.cells_of(0, loop.word))

    def generated_by(self, classes: Iterable[Sequence[int]]) -> bool:
        """Whether the given classes generate H_1."""
        from .abelian import smith_invariants
        dim = self.rank + len(self.torsion)
        rows = [list(c) for c in classes]
        for t, d in enumerate(self.torsion):
            r = [0] * dim
            r[self.rank + t] = d
            rows.append(r)
        if dim == 0:
            return True
        inv, free = smith_invariants(rows, dim)
        return not inv and free == 0


def _eliminate_units(rows: list[dict[int, int]], ncols: int
                     ) -> tuple[list[dict[int, int]], list[tuple[int, dict[int, int]]]]:
    """Eliminate +-1 pivots, shortest rows first, each time the column with the
    fewest rows (Markowitz, to limit fill-in).  Returns the remaining rows and
    the substitutions ``(j, {k: a})``: e_j = sum a e_k in the quotient, to be
    applied in order."""
    cols: list[set[int]] = [set() for _ in range(ncols)]
    for i, r in enumerate(rows):
        for c in r:
            cols[c].add(i)
    alive = [True] * len(rows)
    heap = [(len(r), i) for i, r in enumerate(rows)]
    heapq.heapify(heap)
    subst: list[tuple[int, dict[int, int]]] = []
    while heap:
        ln, i = heapq.heappop(heap)
        r = rows[i]
        if not alive[i]:
            continue
        if ln != len(r):
            heapq.heappush(heap, (len(r), i))
            continue
        units = [c for c, v in r.items() if abs(v) == 1]
        if not units:
            continue
        c = min(units, key=lambda k: len(cols[k]))
        p = r[c]
        for j in list(cols[c]):
            if j == i:
                continue
            rj = rows[j]
            f = rj[c] * p
            for k, v in r.items():
                nv = rj.get(k, 0) - f * v
                if nv:
                    if k not in rj:
                        cols[k].add(j)
                    rj[k] = nv
                elif k in rj:
                    del rj[k]
                    cols[k].discard(j)
            if not rj:
                alive[j] = False
            else:
                heapq.heappush(heap, (len(rj), j))
        for k in r:
            cols[k].discard(i)
        alive[i] = False
        subst.append((c, {k: -p * v for k, v in r.items() if k != c}))
    return [rows[i] for i in range(len(rows)) if alive[i] and rows[i]], subst


# ------------------------------------------------------------------ Morse
# H_1 without listing the complex.  UD(K_4, 7) on its smallest subdivision has
# 5.4 million configurations and 84 million squares: any method that touches
# every cell (the squares modulo a spanning tree above, FirstHomology) is out
# of reach.  Farley and Sabalka's discrete gradient (Farley-Sabalka, "Discrete
# Morse theory and graph braid groups", AGT 5 (2005)) pairs almost every cell
# with a neighbour by one local rule; H_1 is that of the Morse complex on the
# few unpaired (critical) cells, and the flow along the pairing carries any
# 1-chain, a generator's loop included, to it.


class MorseComplex:
    """Farley-Sabalka's discrete gradient on ``UD(G, n)`` (``OD`` if ordered).

    Fix a spanning forest T of G, breadth-first from a vertex of least degree
    in each component (``tree="dfs"``: depth-first; fewer critical cells but
    flows 2-3x longer), numbered in depth-first preorder of T (so a parent
    comes before its children and each subtree is an interval); e(v) is the edge of T from
    v to its parent.  In a cell, a vertex v is *blocked* if it is a root or its
    parent is occupied (a vertex of the cell or an end of one of its edges); an
    edge is *order-respecting* if it is e(w) for some w and no vertex u of the
    cell is a sibling of w with u < w.  With v the least unblocked vertex and w
    the least child end of an order-respecting edge: the cell is *redundant*,
    paired with the cell one dimension up that has e(v) in place of v, if v
    exists and comes before w; otherwise *collapsible*, paired with the cell
    that has w in place of e(w), if w exists; otherwise *critical*.  Loops,
    multiple edges and edges outside T are never order-respecting.  Ordered
    cells are paired as their unordered images, each robot keeping its
    label (the pairing lifts through the covering OD -> UD).  Farley and
    Sabalka prove the pairing acyclic (a discrete gradient) for a tree
    numbered this way; for forests of multigraphs tests/test_verify.py checks
    it cell by cell, and a closed path met while flowing raises.

    Cells are tuples of *items* in the numbering of T: a vertex is its
    preorder rank r >= 0, an edge k is ``~k``; sorted for UD, one per robot
    for OD.

    >>> from braidlang.families import star
    >>> X = MorseComplex(star(3), 2)        # UD(triod, 2) is a circle
    >>> [len(X.critical_cells(k)) for k in range(3)]
    [1, 1, 0]
    """

    def __init__(self, graph: Graph, n: int, ordered: bool = False, tree: str = "bfs"):
        self.graph, self.n, self.ordered = graph, int(n), bool(ordered)
        nv = len(graph.vertices)
        deg = [0] * nv
        nbrs: list[list[tuple[int, int]]] = [[] for _ in range(nv)]
        for k, (u, v) in enumerate(graph.ends):
            deg[u] += 1
            deg[v] += 1
            if u != v:
                nbrs[u].append((v, k))
                nbrs[v].append((u, k))
        # the spanning forest T, then its preorder
        par_v = [-1] * nv
        tedge = [-1] * nv
        seen = [False] * nv
        roots = []
        start = sorted(range(nv), key=lambda i: (deg[i], i))
        for s in start:
            if seen[s]:
                continue
            roots.append(s)
            if tree == "bfs":
                seen[s] = True
                queue = [s]
                for v in queue:
                    for w, kk in nbrs[v]:
                        if not seen[w]:
                            seen[w] = True
                            par_v[w], tedge[w] = v, kk
                            queue.append(w)
            else:
                stack = [(s, -1, -1)]
                while stack:
                    v, p, k = stack.pop()
                    if seen[v]:
                        continue
                    seen[v] = True
                    par_v[v], tedge[v] = p, k
                    for w, kk in reversed(nbrs[v]):
                        if not seen[w]:
                            stack.append((w, v, kk))
        kids: list[list[int]] = [[] for _ in range(nv)]
        for v in range(nv):
            if par_v[v] >= 0:
                kids[par_v[v]].append(v)
        rank = [-1] * nv
        order: list[int] = []
        for s in roots:
            stack = [s]
            while stack:
                v = stack.pop()
                rank[v] = len(order)
                order.append(v)
                stack.extend(reversed(kids[v]))
        self.rank, self.vertex_of = rank, order
        self.par = [rank[par_v[v]] if par_v[v] >= 0 else -1 for v in order]
        self.tree_edge = [tedge[v] for v in order]
        self.ends = [(rank[u], rank[v]) for u, v in graph.ends]
        self.child_end = [-1] * len(graph.ends)  # the child end w of e(w), -1 off T
        for r, k in enumerate(self.tree_edge):
            if k >= 0:
                self.child_end[k] = r
        self.roots = [r for r, p in enumerate(self.par) if p < 0]
        self.children: list[list[int]] = [[] for _ in order]
        for r, p in enumerate(self.par):
            if p >= 0:
                self.children[p].append(r)
        self._crit: dict[int, dict[tuple, int]] = {}
        self._flow0: dict[tuple, tuple] = {}
        self._flow1: dict[tuple, dict[int, int]] = {}

    # ------------------------------------------------------------ the pairing
    def _norm(self, items) -> tuple:
        return tuple(items) if self.ordered else tuple(sorted(items))

    def match(self, cell: tuple) -> tuple[int, int]:
        """``(1, i)`` if the cell is redundant (item i is the vertex v that
        becomes e(v)), ``(-1, i)`` if collapsible (item i is the edge e(w) that
        becomes w), ``(0, -1)`` if critical."""
        par, ends, child = self.par, self.ends, self.child_end
        occ = set()
        for x in cell:
            if x >= 0:
                occ.add(x)
            else:
                a, b = ends[~x]
                occ.add(a)
                occ.add(b)
        v = vi = -1
        for i, x in enumerate(cell):
            if x >= 0 and (v < 0 or x < v):
                p = par[x]
                if p >= 0 and p not in occ:
                    v, vi = x, i
        w = wi = -1
        for i, x in enumerate(cell):
            if x < 0:
                c = child[~x]
                if c >= 0 and (w < 0 or c < w):
                    p = par[c]
                    if not any(0 <= y < c and par[y] == p for y in cell):
                        w, wi = c, i
        if v >= 0 and (w < 0 or v < w):
            return 1, vi
        if w >= 0:
            return -1, wi
        return 0, -1

    def partner(self, cell: tuple) -> tuple | None:
        """The cell paired with ``cell`` (None if critical)."""
        kind, i = self.match(cell)
        if kind == 0:
            return None
        x = cell[i]
        y = ~self.tree_edge[x] if kind == 1 else self.child_end[~x]
        return self._norm(cell[:i] + (y,) + cell[i + 1:])

    def boundary(self, cell: tuple) -> list[tuple[tuple, int]]:
        """The faces of a cube with signs: edge k is oriented from its stored
        tail to its head, a face is the cube with one edge replaced by an end
        (``[x | y->y0] + [y | x->x1] - [x | y->y1] - [y | x->x0]`` for a square)."""
        ends = self.ends
        out = []
        sign = 1
        for i, x in enumerate(cell):
            if x < 0:
                a, b = ends[~x]
                if a != b:  # a loop's two ends cancel
                    out.append((self._norm(cell[:i] + (b,) + cell[i + 1:]), sign))
                    out.append((self._norm(cell[:i] + (a,) + cell[i + 1:]), -sign))
                sign = -sign
        return out

    # ------------------------------------------------------- critical cells
    def critical_cells(self, k: int) -> dict[tuple, int]:
        """The critical k-cells (k <= 2), numbered."""
        if k not in self._crit:
            self._crit[k] = {c: i for i, c in enumerate(self._enumerate(k))}
        return self._crit[k]

    def _enumerate(self, k: int):
        n, ends, par, child = self.n, self.ends, self.par, self.child_end
        if k > n:
            return
        # an edge of a critical cell is off T, or e(w) with a smaller sibling
        # of w in the cell: one vertex each (their parents differ), so at
        # most n - k of those (B_2 of a big tree: no pairs of edges at all)
        first = {}
        for r, p in enumerate(par):
            if p >= 0 and p not in first:
                first[p] = r
        off = [e for e in range(len(ends)) if child[e] < 0]
        needy = [e for e in range(len(ends)) if child[e] >= 0 and first[par[child[e]]] != child[e]]
        cand = sorted([(e, 0) for e in off] + [(e, 1) for e in needy])

        def edge_sets(start, chosen, used, need):
            if len(chosen) == k:
                yield tuple(chosen), used
                return
            for t in range(start, len(cand)):
                e, d = cand[t]
                if need + d > n - k:
                    continue
                a, b = ends[e]
                if a in used or b in used:
                    continue
                yield from edge_sets(t + 1, chosen + [e], used | {a, b}, need + d)

        for es, anchors in edge_sets(0, [], frozenset(), 0):
            for S in self._blocked_sets(anchors, n - k):
                ok = True
                for e in es:  # every edge must fail to respect the order
                    w = child[e]
                    if w >= 0 and not any(u < w and par[u] == par[w] for u in S):
                        ok = False
                        break
                if not ok:
                    continue
                cell = tuple(sorted([~e for e in es] + list(S)))
                if self.ordered:
                    yield from permutations(cell)
                else:
                    yield cell

    def _blocked_sets(self, anchors: frozenset, size: int):
        """Sets S of ``size`` vertices outside ``anchors`` each of which is a
        root or has its parent in S or in ``anchors``: unions of subtrees grown
        from the roots and from the children of the anchors."""
        children = self.children
        seeds = [r for r in self.roots if r not in anchors]
        seeds += [c for a in anchors for c in children[a] if c not in anchors]

        def rec(cands: list[int], chosen: list[int], left: int):
            if left == 0:
                yield tuple(chosen)
                return
            # take c and drop the candidates before it for good: each vertex
            # becomes a candidate once (when its parent is taken), so every
            # set is produced once, in the order of its candidates
            for i, c in enumerate(cands):
                rest = cands[i + 1:] + [x for x in children[c] if x not in anchors]
                yield from rec(rest, chosen + [c], left - 1)

        yield from rec(sorted(seeds), [], size)

    # ----------------------------------------------------------------- flows
    def flow0(self, config: tuple) -> tuple:
        """The critical 0-cell a configuration (ranks) flows to."""
        memo = self._flow0
        path = []
        c = config
        while c not in memo:
            kind, i = self.match(c)
            if kind == 0:
                memo[c] = c
                break
            path.append(c)
            v = c[i]
            c = self._norm(c[:i] + (self.par[v],) + c[i + 1:])
        target = memo[c]
        for d in path:
            memo[d] = target
        return target

    def flow1(self, cell: tuple) -> dict[int, int]:
        """The chain of critical 1-cells (by number) a positively oriented
        1-cell flows to.  Shared dicts: do not modify the result.

        A redundant 1-cell f = [k | S] (edge k, its robot's least unblocked
        vertex v) bounds the square with e(v) = t in place of v, so
        f = [k | v -> par v] + s ([t | k -> tail] - [t | k -> head]) in
        homology, s = +1 if v is t's stored tail, else -1; this is
        :meth:`match` and :meth:`boundary` inlined for 1-cells (the hot loop:
        half a million cells on UD(W_4, 6))."""
        memo = self._flow1
        got = memo.get(cell)
        if got is not None:
            return got
        crit = self.critical_cells(1)
        par, ends, child, tedge = self.par, self.ends, self.child_end, self.tree_edge
        ordered = self.ordered
        stack = [cell]
        busy = set()
        while stack:
            f = stack[-1]
            if f in memo:
                stack.pop()
                continue
            ei = 0  # UD: the edge item is negative, so it sorts first
            if ordered:
                while f[ei] >= 0:
                    ei += 1
            k = ~f[ei]
            a, b = ends[k]
            v = vi = -1
            for i, x in enumerate(f):
                if x >= 0:
                    p = par[x]
                    if p >= 0 and p != a and p != b and p not in f and (v < 0 or x < v):
                        v, vi = x, i
                        if not ordered:
                            break  # sorted: the first is the least
            w = child[k]
            if w >= 0 and (v < 0 or w < v):
                pw = par[w]
                for y in f:
                    if 0 <= y < w and par[y] == pw:
                        break
                else:  # e(w) respects the order and comes first: collapsible
                    memo[f] = _ZERO
                    stack.pop()
                    continue
            if v < 0:
                memo[f] = {crit[f]: 1}
                stack.pop()
                continue
            t = tedge[v]
            p = par[v]
            if ordered:
                g = f[:vi] + (p,) + f[vi + 1:]
                h = f[:vi] + (~t,) + f[vi + 1:]
                if a != b:
                    ga = h[:ei] + (a,) + h[ei + 1:]
                    gb = h[:ei] + (b,) + h[ei + 1:]
            else:
                rest = f[1:vi] + f[vi + 1:]
                g = (~k,) + tuple(sorted(rest + (p,)))
                if a != b:
                    ga = (~t,) + tuple(sorted(rest + (a,)))
                    gb = (~t,) + tuple(sorted(rest + (b,)))
            sides = [(g, 1)]
            if a != b:  # a loop's two sides cancel
                sg = 1 if ends[t][0] == v else -1
                sides += [(ga, sg), (gb, -sg)]
            todo = [c for c, _ in sides if c not in memo]
            if todo:
                if f in busy:
                    raise ArithmeticError("the discrete gradient has a closed path")  # cannot happen
                busy.add(f)
                stack.extend(todo)
                continue
            parts = [(c, sg) for c, sg in sides if memo[c]]
            if not parts:
                memo[f] = _ZERO
            elif len(parts) == 1 and parts[0][1] == 1:
                memo[f] = memo[parts[0][0]]
            else:
                acc: dict[int, int] = {}
                for c, sg in parts:
                    _add_into(acc, sg, memo[c])
                memo[f] = acc if acc else _ZERO
            stack.pop()
        return memo[cell]

    def step_cell(self, config: tuple, x: int) -> tuple[tuple, int, tuple]:
        """``(1-cell, sign, next configuration)`` of the Motion letter x from
        ``config`` (ranks)."""
        k = abs(x) - 1
        a, b = self.ends[k]
        if x < 0:
            a, b = b, a
        i = config.index(a)
        return (self._norm(config[:i] + (~k,) + config[i + 1:]), 1 if x > 0 else -1,
                self._norm(config[:i] + (b,) + config[i + 1:]))

    def chain_of_word(self, config: tuple, word) -> dict[int, int]:
        """The Morse chain (critical 1-cells by number) of a motion's word from
        ``config`` (ranks)."""
        acc: dict[int, int] = {}
        c = config
        for x in word:
            cell, s, c = self.step_cell(c, x)
            _add_into(acc, s, self.flow1(cell))
        return acc


_ZERO: dict[int, int] = {}


def _add_into(acc: dict[int, int], s: int, vec: dict[int, int]) -> None:
    """acc += s * vec for sparse integer vectors, dropping zeros."""
    for j, a in vec.items():
        v = acc.get(j, 0) + s * a
        if v:
            acc[j] = v
        else:
            del acc[j]


class MorseHomology:
    """H_1 of the component of ``base`` from the Morse complex of
    :class:`MorseComplex`: the critical 1-cells modulo the flowed boundaries of
    the critical 2-cells, cycles read off a spanning tree of the critical
    0- and 1-cells.  Only the invariants and whether given loops generate (what
    :func:`braidlang.verify.verify` needs).

    >>> from braidlang.families import complete_graph
    >>> MorseHomology(complete_graph(5), 2).invariants
    [0, 0, 0, 0, 0, 0, 2]
    """

    def __init__(self, space_or_graph: ConfigurationSpace | Graph, n: int | None = None,
                 ordered: bool = False, base: Iterable | None = None, tree: str = "bfs", *,
                 bar=None):
        # bar: a progress bar (braidlang.progress) advanced per critical square
        from .abelian import abelian_invariants
        space = _space(space_or_graph, n, ordered)
        self.space = space
        b = space.base_configuration() if base is None else space.normalize(base)
        X = self.complex = MorseComplex(space.graph, space.n, space.ordered, tree)
        self.base = b
        self._base_r = X._norm(X.rank[v] for v in b)
        c0 = X.flow0(self._base_r)
        crit1 = X.critical_cells(1)
        # the critical 1-cells of the base component and a spanning tree of them
        adj: dict[tuple, list[tuple[int, tuple]]] = {}
        for cell, j in crit1.items():
            i = next(i for i, x in enumerate(cell) if x < 0)
            t, h = X.ends[~cell[i]]
            a = X.flow0(X._norm(cell[:i] + (t,) + cell[i + 1:]))
            z = X.flow0(X._norm(cell[:i] + (h,) + cell[i + 1:]))
            adj.setdefault(a, []).append((j, z))
            adj.setdefault(z, []).append((j, a))
        seen = {c0}
        queue = [c0]
        tree = set()
        comp_cells = set()
        for c in queue:
            for j, d in adj.get(c, ()):
                comp_cells.add(j)
                if d not in seen:
                    seen.add(d)
                    tree.add(j)
                    queue.append(d)
        self._column = {j: t for t, j in enumerate(sorted(comp_cells - tree))}
        self.num_basis = len(self._column)
        rows = []
        crit2 = X.critical_cells(2)
        squares = 0
        for sq in crit2:
            if bar is not None:
                bar.advance()
            corner = X._norm(X.ends[~x][0] if x < 0 else x for x in sq)
            if X.flow0(corner) not in seen:
                continue
            squares += 1
            acc: dict[int, int] = {}
            for f, s in X.boundary(sq):
                _add_into(acc, s, X.flow1(f))
            r = self._coords(acc)
            if r:
                rows.append(r)
        self.rows = rows
        #: critical 0-, 1- and 2-cells of the component
        self.num_critical = (len(seen), len(comp_cells), squares)
        self.num_relations = len(rows)
        self.invariants: list[int] = abelian_invariants(self.num_basis, rows)

    def _coords(self, chain: dict[int, int]) -> dict[int, int]:
        col = self._column
        return {col[j]: a for j, a in chain.items() if j in col}

    def chain_of(self, loop: Motion) -> dict[int, int]:
        """A loop at the base as a vector in the cycle basis."""
        _check_loop(loop, self.space, self.base)
        return self._coords(self.complex.chain_of_word(self._base_r, loop.word))

    def generated_by(self, loops, bar=None) -> bool:
        """Whether the classes of the loops generate H_1 (``bar``: a progress
        bar advanced per loop)."""
        from .abelian import smith_invariants
        if self.num_basis == 0:
            return True
        gens = []
        for m in loops:
            if bar is not None:
                bar.advance()
            gens.append(self.chain_of(m))
        inv, free = smith_invariants(self.rows + [g for g in gens if g], self.num_basis)
        return not inv and free == 0

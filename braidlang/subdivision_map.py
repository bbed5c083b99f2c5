"""Carrying braid groups across a subdivision that changes nothing (MATH.md 2).

When G is sufficiently subdivided for n robots, so is the graph G' obtained by
shortening every long chain of G (a maximal path through vertices of degree 2)
to ``need`` edges: ``need = n`` for a chain ending at a leaf, ``n + 1`` for a
chain between two vertices of degree >= 3 or a cycle chain (from such a vertex
back to itself).  ``UD(G, n)`` and ``UD(G', n)`` are then homotopy equivalent
(both to ``UC(G, n)``), and the equivalence is explicit:

* ``phi: G' -> G`` keeps every vertex name: the i-th interior vertex of a
  chain of G' is the i-th interior vertex of the chain of G, and the last edge
  of a shortened chain becomes the walk through G's unused interior vertices
  (which hold no robot).  :meth:`SubdivisionMap.lift` maps motions.
* ``psi: G -> G'`` keeps the order of the m robots inside a chain and puts the
  j-th at ``q_j = min(p_j, cap_j)``, ``cap_j = L' - 1 - (m - j)`` (for a leaf
  chain the leaf counts as interior: ``cap_j = L' - (m - j)``).  A step on G
  becomes 0, 1 or a few steps on G' (a robot entering or leaving at the far
  end of the chain shifts the robots at their caps one by one).
  :meth:`SubdivisionMap.compress` maps motions; ``psi(phi(c)) = c``.

``phi(psi(gamma))`` is homotopic to ``gamma`` relative to the paths
:meth:`SubdivisionMap.settle` from a configuration ``x`` to ``phi(psi(x))``
(all of it happens inside one chain, where the robots cannot pass each other);
so the engine can run on G' and its presentation carried to G
(:meth:`SubdivisionMap.carry`).  Chains that make up a whole component (a path
or a cycle) are left as they are.

Ordered motions map the same way: a motion's letters say which edge is used,
not which robot moves, and robots keep their order along a chain.

>>> from braidlang.families import theta
>>> from braidlang.motion import Motion
>>> G = theta(3).subdivide(8)
>>> S = SubdivisionMap(G, 2)
>>> S.reduces, S.small.num_vertices, S.small.num_edges
(True, 8, 9)
>>> m = Motion.random_walk(G, ["e0.1", "e1.4"], 40, seed=1)
>>> S.compress(S.lift(S.compress(m))) == S.compress(m)
True
"""
from __future__ import annotations

import re
from bisect import bisect_left
from typing import Iterable, Sequence

from .english import counted
from .graph import Graph, Step, subdivision_names
from .motion import Motion


# "edge 3", "edges 4, 2, 0", and the ends a single edge is named with: "edge 3 (a - b)"
_EDGE_NUMBERS = re.compile(r"(\bedges? )(\d+(?:, \d+)*)( \([^()]* - [^()]*\))?")


class _Chain:
    """One shortened chain: vertices ``v_0..v_L`` of G (indices), its edges, the
    orientation of each and the G' letters of its ``L'`` edges."""

    __slots__ = ("verts", "edges", "fwd", "L", "Lp", "leaf", "top", "gtop", "small_fwd")

    def __init__(self, verts: list[int], edges: list[int], fwd: list[bool], Lp: int, leaf: bool):
        self.verts, self.edges, self.fwd = verts, edges, fwd
        self.L, self.Lp, self.leaf = len(edges), Lp, leaf
        # interior positions: 1..L-1 on G and 1..L'-1 on G' (the leaf too for a leaf chain)
        self.gtop = self.L if leaf else self.L - 1
        self.top = Lp if leaf else Lp - 1
        self.small_fwd: list[int] = []  # G' letter moving w_i -> w_{i+1}, i = 0..L'-1

    def caps(self, m: int) -> list[int]:
        return [self.top - (m - 1 - j) for j in range(m)]

    def image(self, P: Sequence[int]) -> list[int]:
        """psi on the chain: G positions of the interior robots -> G' positions."""
        m = len(P)
        return [min(p, self.top - (m - 1 - j)) for j, p in enumerate(P)]

    def big_position(self, q: int) -> int:
        """phi on the chain: a G' position -> the G position."""
        return self.L if q == self.Lp else q


class SubdivisionMap:
    """The smaller subdivision ``small`` = G' of ``graph`` = G for ``n`` robots
    and the maps between their configuration spaces (module docstring).

    ``reduces`` is False when no chain is longer than it needs to be (then
    ``small is graph``).  Only use it when ``graph.is_sufficiently_subdivided(n)``
    (:func:`reduction` checks).  ``small.origin[k]`` is the edge of G that edge
    k stands for; the last edge of a shortened chain stands for the rest of
    the chain and its origin is the one of those G edges that comes last in
    ``order`` (default: the engine's default order of G), because the walk
    exists in G only from then on.  ``small.parent`` is G, so the engine's
    default order of G' follows G's (but carry motions with :meth:`lift`, not
    ``Motion.embed``, which would not expand a shortened chain's last edge).

    >>> from braidlang.families import star
    >>> S = SubdivisionMap(star(3).subdivide(6), 3)      # each leg needs 3 edges
    >>> S.small.num_edges, S.small.vertices[:4]
    (9, ('1', 'v', '2', '3'))
    """

    def __init__(self, graph: Graph, n: int, order: Sequence[int] | None = None):
        self.graph = G = graph
        self.n = n
        deg = [len(x) for x in G.incident]
        self.chains: list[_Chain] = []
        drop_v: set[int] = set()
        drop_e: set[int] = set()
        replace: dict[int, tuple[str, str]] = {}
        long = []
        for edges, s, t in G._chains():
            if s == t and deg[s] == 2 or deg[s] == 1 and deg[t] == 1:
                continue  # a whole component (cycle or path): left as it is
            leaf = deg[s] == 1 or deg[t] == 1
            need = n if leaf else n + 1
            if len(edges) > need:
                long.append((edges, s, t, leaf, need))
        self.reduces = bool(long)
        if not self.reduces:
            self.small = G
            self.to_big_v = list(range(G.num_vertices))
            self.to_big_e = list(range(G.num_edges))
            self._to_small_e = list(range(G.num_edges))
            return
        if order is None:
            from .engine import default_order
            order = default_order(G)
        rank = {f: i for i, f in enumerate(order)}
        for edges, s, t, leaf, need in long:
            L = len(edges)
            verts = [s]
            for k in edges:
                verts.append(G.other_end(k, verts[-1]))
            latest = max(range(L), key=lambda i: edges[i])
            # a leaf chain runs from its inner end to the leaf; another chain
            # so that its last edge by index (the one added last, for a graph
            # built step by step) is in the part that is shortened: then G' is
            # built in G's order (a cycle still closes last), and a graph
            # extended by new edges gets an extended G' (so the engine's memo
            # carries over; an order would not do: default_order of G + e
            # differs from G's)
            if deg[s] == 1 or (not leaf and latest < L - 1 - latest):
                verts.reverse()
                edges = edges[::-1]
            fwd = [G.ends[k][0] == verts[i] and G.ends[k][1] == verts[i + 1]
                   for i, k in enumerate(edges)]
            c = _Chain(verts, list(edges), fwd, need, leaf)
            self.chains.append(c)
            drop_v.update(verts[need:L])
            drop_e.update(edges[need:])
            a, b = G.name(verts[need - 1]), G.name(verts[L])
            replace[edges[need - 1]] = (a, b) if fwd[need - 1] else (b, a)
        keep_v = [i for i in range(G.num_vertices) if i not in drop_v]
        keep_e = [k for k in range(G.num_edges) if k not in drop_e]
        last = {c.edges[c.Lp - 1]: max(c.edges[c.Lp - 1:], key=rank.__getitem__) for c in self.chains}
        H = Graph([G.name(i) for i in keep_v], [replace.get(k, G.edges[k]) for k in keep_e],
                  (Step("from_edges", ()),), origin=[last.get(k, k) for k in keep_e], parent=G)
        self.small = H
        self.to_big_v = keep_v
        self.to_big_e = keep_e
        self._to_small_v = {i: j for j, i in enumerate(keep_v)}
        self._to_small_e = [-1] * G.num_edges
        for j, k in enumerate(keep_e):
            self._to_small_e[k] = j
        # per G edge: (chain, position along it) for edges of shortened chains
        self._where: dict[int, tuple[_Chain, int]] = {}
        self._chain_of_vertex: dict[int, _Chain] = {}
        for c in self.chains:
            for i, k in enumerate(c.edges):
                self._where[k] = (c, i)
            for p in range(1, c.gtop + 1):
                self._chain_of_vertex[c.verts[p]] = c
            for i in range(c.Lp):
                k2 = self._to_small_e[c.edges[i]]
                c.small_fwd.append((k2 + 1) if c.fwd[i] else -(k2 + 1))
        # lift: G' letter -> G letters
        self._lift: dict[int, tuple[int, ...]] = {}
        for c in self.chains:
            walk = tuple((k + 1) if f else -(k + 1) for k, f in zip(c.edges[c.Lp - 1:], c.fwd[c.Lp - 1:]))
            k2 = self._to_small_e[c.edges[c.Lp - 1]]
            fw = walk if c.fwd[c.Lp - 1] else tuple(-x for x in reversed(walk))
            self._lift[k2 + 1] = fw
            self._lift[-(k2 + 1)] = tuple(-x for x in reversed(fw))

    # ------------------------------------------------------------ configurations
    def phi_config(self, config: Iterable[int]) -> tuple[int, ...]:
        """phi on a configuration of G' (vertex indices, order kept)."""
        return tuple(self.to_big_v[i] for i in config)

    def psi_config(self, config: Iterable[int], ordered: bool = False) -> tuple[int, ...]:
        """psi on a configuration of G (vertex indices): G' vertex indices, in
        the same order (sorted when not ``ordered``)."""
        config = tuple(config)
        if not self.reduces:
            return config if ordered else tuple(sorted(config))
        image = self._psi_vertices(config)
        out = tuple(self._to_small_v[image[v]] for v in config)
        return out if ordered else tuple(sorted(out))

    def _psi_vertices(self, config: Iterable[int]) -> dict[int, int]:
        """G vertex -> G vertex of phi(psi(.)) for every occupied vertex."""
        image = {v: v for v in config}
        per: dict[int, list[int]] = {}
        for v in config:
            c = self._chain_of_vertex.get(v)
            if c is not None:
                per.setdefault(id(c), []).append(v)
        for c in self.chains:
            vs = per.get(id(c))
            if not vs:
                continue
            pos = {c.verts[p]: p for p in range(1, c.gtop + 1)}
            P = sorted(pos[v] for v in vs)
            for p, q in zip(P, c.image(P)):
                image[c.verts[p]] = c.verts[c.big_position(q)]
        return image

    # ------------------------------------------------------------------ motions
    def lift(self, motion: Motion) -> Motion:
        """phi: a motion on G' as a motion on G (same robots, same order)."""
        if motion.graph != self.small:
            raise ValueError("lift takes a motion on the smaller subdivision")
        if not self.reduces:
            return motion
        word: list[int] = []
        to_big = self.to_big_e
        lift = self._lift
        for x in motion.word:
            w = lift.get(x)
            if w is None:
                k = to_big[abs(x) - 1]
                word.append(k + 1 if x > 0 else -(k + 1))
            else:
                word.extend(w)
        m = Motion(self.graph, self.phi_config(motion.start_idx), word, motion.ordered, check=False)
        if motion._end is not None:
            m._end = self.phi_config(motion._end)
        return m

    def compress(self, motion: Motion) -> Motion:
        """psi: a motion on G as a motion on G' from psi(start) to psi(end)."""
        if motion.graph != self.graph:
            raise ValueError("compress takes a motion on the graph of the map")
        if not self.reduces:
            return motion
        G = self.graph
        ends = G.ends
        # per chain: sorted G positions of its interior robots
        state: dict[int, list[int]] = {id(c): [] for c in self.chains}
        for v in motion.start_idx:
            c = self._chain_of_vertex.get(v)
            if c is not None:
                state[id(c)].append(c.verts.index(v))
        for P in state.values():
            P.sort()
        out: list[int] = []
        emit = out.append
        to_small = self._to_small_e
        where = self._where
        for x in motion.word:
            k = abs(x) - 1
            wc = where.get(k)
            if wc is None:
                k2 = to_small[k]
                emit(k2 + 1 if x > 0 else -(k2 + 1))
                continue
            c, i = wc
            a = ends[k][0] if x > 0 else ends[k][1]
            pa, pb = (i, i + 1) if a == c.verts[i] else (i + 1, i)
            P = state[id(c)]
            m = len(P)
            f = c.small_fwd
            top = c.top
            if 1 <= pa <= c.gtop and 1 <= pb <= c.gtop:  # inside the chain
                j = bisect_left(P, pa)
                cap = top - (m - 1 - j)
                qa, qb = min(pa, cap), min(pb, cap)
                P[j] = pb
                if qb == qa + 1:
                    emit(f[qa])
                elif qb == qa - 1:
                    emit(-f[qb])
            elif pa == 0:  # enters from the start: everyone else keeps their place
                P.insert(0, 1)
                emit(f[0])
            elif pb == 0:
                P.pop(0)
                emit(-f[0])
            elif pa == c.L:  # enters from the far end: robots at their caps move down first
                for j in range(m):
                    cap = top - (m - 1 - j)
                    if P[j] >= cap:
                        emit(-f[cap - 1])
                P.append(c.L - 1)
                emit(-f[c.Lp - 1])
            else:  # leaves at the far end, then robots below their caps move up, top first
                P.pop()
                emit(f[c.Lp - 1])
                for j in range(m - 2, -1, -1):
                    cap = top - (m - 1 - j)  # its cap before the robot left
                    if P[j] > cap:
                        emit(f[cap])
        start = self.psi_config(motion.start_idx, motion.ordered)
        return Motion(self.small, start, out, motion.ordered, check=False)

    def settle(self, config: Iterable, ordered: bool = False) -> Motion:
        """A motion on G from ``config`` (names or indices) to ``phi(psi(config))``,
        inside the chains: in each, the last robot first goes to the leaf if
        psi sends it there, then robots above their caps slide down to them,
        lowest first.  ``psi`` of it stays put."""
        G = self.graph
        from .motion import normalize_config
        x = normalize_config(G, config, ordered)
        word: list[int] = []
        if self.reduces:
            occ = set(x)
            for c in self.chains:
                P = [p for p in range(1, c.gtop + 1) if c.verts[p] in occ]
                Q = [c.big_position(q) for q in c.image(P)]
                if P and Q[-1] > P[-1]:  # to the leaf
                    word.extend(self._walk(c, P[-1], Q[-1]))
                for p, q in zip(P, Q):
                    if q < p:
                        word.extend(self._walk(c, p, q))
        return Motion(G, x, word, ordered, check=False)

    @staticmethod
    def _walk(c: _Chain, p: int, q: int) -> list[int]:
        """G letters moving a robot along chain c from position p to q."""
        out = []
        step = 1 if q > p else -1
        for i in range(p, q, step):
            e = i if step > 0 else i - 1
            fwd_letter = (c.edges[e] + 1) if c.fwd[e] else -(c.edges[e] + 1)
            out.append(fwd_letter if step > 0 else -fwd_letter)
        return out

    # ------------------------------------------------------------ presentations
    def edge_numbers(self, text: str) -> str:
        """``text`` with G' edge numbers ("edge 3", "edges 4, 2, 0") as G's
        (``small.origin``), so that a description made on G' names G's edges;
        the ends given with one edge ("edge 3 (a - b)") become that G edge's
        ends (the G' ends were those of a shortened chain's last edge, which in G
        is a walk through the dropped vertices, and no edge of G); the rest of
        the wording is left alone.

        >>> from braidlang.families import theta
        >>> S = SubdivisionMap(theta(3).subdivide(8), 2)
        >>> S.edge_numbers("one robot runs around the cycle closed by edge 8")
        'one robot runs around the cycle closed by edge 23'
        >>> S.small.edges[8], S.edge_numbers("robot 2 crosses edge 8 (e2.2 - b)")
        (('e2.2', 'b'), 'robot 2 crosses edge 23 (e2.7 - b)')
        """
        if not self.reduces or not text:
            return text
        origin = self.small.origin
        G = self.graph
        numbers = re.compile(r"\d+")

        def one(m: "re.Match") -> str:
            out = m.group(1) + numbers.sub(lambda d: str(origin[int(d.group())])
                                           if int(d.group()) < len(origin) else d.group(), m.group(2))
            ends = m.group(3)
            if ends and m.group(2).isdigit() and int(m.group(2)) < len(origin):
                a, b = G.edges[origin[int(m.group(2))]]
                ends = f" ({a} - {b})"
            return out + (ends or "")

        return _EDGE_NUMBERS.sub(one, text)

    def carry(self, P, base: Iterable | None = None, note: str | None = None):
        """A presentation computed on G' as one on G: generators' motions lifted
        by phi (conjugated by :meth:`settle` when ``base``, a configuration of G,
        is not in phi's image; P must then be based at psi(base)), relators
        unchanged, rewriting = P's rewriting after psi, and a trace line.
        Generator names are kept, and descriptions too but for their edge
        numbers (:meth:`edge_numbers`)."""
        from .presentation import Generator, Presentation
        G, ordered = self.graph, P.ordered
        if base is None:
            big_base = self.phi_config(self.small.index(v) for v in P.base)
            if not ordered:
                big_base = tuple(sorted(big_base))
            conj = Motion(G, big_base, (), ordered, check=False)
        else:
            conj = self.settle(base, ordered)  # base -> phi(psi(base))
            big_base = conj.start_idx
        inv = conj.inverse()
        gens = []
        for g in P.generators:
            m = self.lift(g.motion)
            if conj.word:
                m = Motion(G, big_base, conj.word + m.word + inv.word, ordered, check=False)
            m._end = big_base
            gens.append(Generator(g.name, m, self.edge_numbers(g.description)))
        line = note or (f"computed on a smaller subdivision ("
                        f"{counted(self.small.num_vertices, 'vertex', 'vertices')}, "
                        f"{counted(self.small.num_edges, 'edge')}) and carried across (MATH.md 2)")
        trace = list(P.trace)
        trace.insert(1 if trace else 0, line)
        notes = dict(P.notes) if isinstance(P.notes, dict) else {}
        notes["subdivision_map"] = self
        notes["small"] = P  # the presentation on G' (verify it there: a smaller complex)
        Q = Presentation(gens, P.relators, graph=G, robots=P.robots, ordered=ordered,
                         base=[G.name(i) for i in big_base], rewriter=_CarriedRewriter(self, P), trace=trace,
                         method=P.method, notes=notes)
        return Q


class _CarriedRewriter:
    """The rewriting of a carried presentation: compress the loop to G' and
    rewrite it there.  A class, not a closure, so that the presentation
    pickles (multiprocessing sends results between processes)."""

    __slots__ = ("smap", "small")

    def __init__(self, smap: SubdivisionMap, small):
        self.smap, self.small = smap, small

    def __call__(self, loop: Motion):
        return self.small.rewrite(self.smap.compress(loop))


def reduction(graph: Graph, n: int, order: Sequence[int] | None = None) -> SubdivisionMap | None:
    """The map to a smaller subdivision when ``graph`` is sufficiently
    subdivided for ``n`` robots and has a chain longer than needed, else None
    (``order``: the construction order of ``graph``'s edges, see
    :class:`SubdivisionMap`).

    >>> from braidlang.families import complete_graph
    >>> reduction(complete_graph(4).subdivide(8), 3).small.num_edges     # 4 edges per chain
    24
    >>> reduction(complete_graph(4), 3) is None      # not sufficiently subdivided
    True
    """
    if n < 1 or not graph.is_sufficiently_subdivided(n):
        return None
    S = SubdivisionMap(graph, n, order)
    return S if S.reduces else None


def extended_subdivision(small: Graph, sub: Graph, graph: Graph, n: int) -> Graph | None:
    """A sufficient subdivision of ``graph`` for ``n`` robots that extends
    ``sub``, a subdivision of ``small`` (``graph`` has ``small``'s vertices and
    edges first): ``sub``'s vertices and edges, then ``graph``'s new vertices,
    then the new edges, each cut into the fewest pieces p (the same for all of
    them) that make it sufficient.  None when no p <= n + 1 does (an old chain
    of ``sub`` would need more: subdivide from scratch then).  The engine's
    memo for ``sub`` then carries over (``engine_for``: new edges come last).

    >>> from braidlang.families import complete_graph
    >>> K = complete_graph(4)
    >>> H = K.smallest_subdivision(3)
    >>> H2 = extended_subdivision(K, H, K.add_edge("1", "2"), 3)
    >>> H2.vertices[:H.num_vertices] == H.vertices, H2.num_edges - H.num_edges
    (True, 2)
    """
    nv, ne = small.num_vertices, small.num_edges
    if graph.vertices[:nv] != small.vertices or graph.edges[:ne] != small.edges:
        return None
    if sub.num_vertices < nv or sub.vertices[:nv] != small.vertices:
        return None
    sub_origin = list(sub.origin) if sub is not small and sub.origin is not None else list(range(ne))
    new_v = list(graph.vertices[nv:])
    new_e = list(range(ne, graph.num_edges))
    for p in range(1, n + 2):
        verts = list(sub.vertices) + new_v
        taken = set(verts)
        edges = list(sub.edges)
        origin = list(sub_origin)
        for k in new_e:
            u, v = graph.edges[k]
            inner = subdivision_names(k, p, taken)
            verts.extend(inner)
            chain = [u, *inner, v]
            edges.extend(zip(chain, chain[1:]))
            origin.extend([k] * p)
        H = Graph(verts, edges, (Step("from_edges", ()),), origin=origin, parent=graph)
        if H.is_sufficiently_subdivided(n):
            return H
        if not new_e:
            return None
    return None

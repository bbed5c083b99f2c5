"""Finite multigraphs built step by step in the words of Kurlin's paper.

A :class:`Graph` is immutable: named vertices, edges indexed ``0..m-1`` in
insertion order, each with a stored direction ``u -> v``.  Loops and multiple
edges are allowed.  Every construction returns a new graph that remembers the
sequence of :class:`Step` s that built it; the engine replays that history.

>>> G = Graph.segment("a", "v", "b").add_hanging_edge("v", "c")
>>> G.degree("v"), G.betti_number(), [s.kind for s in G.steps]
(3, 0, ['segment', 'add_hanging_edge'])
"""
from __future__ import annotations

import operator
from collections import Counter
from dataclasses import dataclass
from numbers import Integral
from typing import Iterable, Iterator, Sequence

import networkx as nx

from .english import vertices_and_edges


class GraphError(ValueError):
    """A construction step whose precondition fails, or a bad vertex/edge."""


@dataclass(frozen=True)
class Step:
    """One construction step: ``kind`` is one of ``segment``,
    ``add_hanging_edge``, ``stretch_hanging_edge``, ``close_cycle``,
    ``add_edge``, ``add_vertex``, ``from_edges``; ``args`` are vertex names
    (for ``from_edges`` the whole graph is one step)."""

    kind: str
    args: tuple

    def __str__(self) -> str:
        if self.kind == "from_edges":
            return "from edges"
        return self.kind.replace("_", " ") + " " + " - ".join(self.args)


def subdivision_names(k: int, pieces: int, taken: set[str]) -> list[str]:
    """Names of the pieces - 1 new vertices cutting edge k: ``e{k}.1``, ...,
    primed until unused; they are added to ``taken``.

    >>> subdivision_names(3, 3, {"e3.1"})
    ["e3.1'", 'e3.2']
    """
    out = []
    for t in range(1, pieces):
        name = f"e{k}.{t}"
        while name in taken:
            name += "'"
        taken.add(name)
        out.append(name)
    return out


def _networkx_parts(g: nx.Graph) -> tuple[list[str], list[tuple[str, str]]]:
    """The vertex names and edges of a networkx graph (see :meth:`Graph.from_networkx`)."""
    verts = [str(v) for v in g.nodes]
    if len(set(verts)) != len(verts):
        seen: dict[str, object] = {}
        for v in g.nodes:
            if str(v) in seen:
                raise GraphError(f"the networkx nodes {seen[str(v)]!r} and {v!r} would both be "
                                 f"the vertex {str(v)!r}: rename one (nx.relabel_nodes)")
            seen[str(v)] = v
    data = list(g.edges(data=True))
    idx = [d.get("index") for _, _, d in data]
    if (data and all(isinstance(i, int) and not isinstance(i, bool) for i in idx)
            and sorted(idx) == list(range(len(data)))
            and all(d.get("tail") in (u, v) for u, v, d in data)):
        edges: list = [None] * len(data)
        for (u, v, d), i in zip(data, idx):
            a, b = (u, v) if d["tail"] == u else (v, u)
            edges[i] = (str(a), str(b))
    elif g.is_directed():
        # as g.to_undirected() has it: u -> v and v -> u (with the same key in
        # a multigraph) are one edge, directed as the first
        arcs = g.edges(keys=True) if g.is_multigraph() else ((u, v, 0) for u, v in g.edges())
        seen: set = set()
        edges = []
        for u, v, k in arcs:
            if (v, u, k) in seen:
                continue
            seen.add((u, v, k))
            edges.append((str(u), str(v)))
    else:
        edges = [(str(u), str(v)) for u, v, _ in data]
    return verts, edges


def _no_edges(edges) -> bool:
    """Whether ``edges`` is the empty list or tuple (a numpy array is not
    compared with ``==``: that is elementwise)."""
    return isinstance(edges, (tuple, list)) and not edges


def _excerpt_pairs(pairs: Sequence) -> str:
    """The first few of a list of pairs, for a message."""
    shown = ", ".join(repr(tuple(p)) for p in pairs[:3])
    return shown + (", ..." if len(pairs) > 3 else "")


def require_graph(value: object, who: str) -> "Graph":
    """``value`` if it is a braidlang :class:`Graph`, else a TypeError saying
    how to make one (a networkx graph is named as such: both classes are
    called Graph).

    >>> require_graph(nx.path_graph(2), "braid_group")
    Traceback (most recent call last):
    ...
    TypeError: braid_group takes a braidlang Graph, not a networkx Graph: make one with Graph(g) (the same as Graph.from_networkx(g); vertex names are the nodes as strings)
    """
    if isinstance(value, Graph):
        return value
    if isinstance(value, nx.Graph):
        raise TypeError(f"{who} takes a braidlang Graph, not a networkx {type(value).__name__}: "
                        "make one with Graph(g) (the same as Graph.from_networkx(g); vertex "
                        "names are the nodes as strings)")
    raise TypeError(f"{who} takes a braidlang Graph, not {type(value).__name__}")


class Graph:
    """An immutable multigraph with named vertices and indexed, directed edges.

    >>> G = Graph.from_edges(["a", "v", "b", "c"], [("a", "v"), ("v", "b"), ("v", "c")])
    >>> G.num_vertices, G.num_edges, G.essential_vertices()
    (4, 3, ['v'])

    ``Graph(g)`` of a networkx graph g is :meth:`from_networkx` (as
    ``nx.Graph(g)`` and SageMath's ``Graph(g)`` copy a graph):

    >>> Graph(nx.petersen_graph())
    <graph with 10 vertices and 15 edges>
    """

    __slots__ = ("vertices", "edges", "steps", "ends", "incident", "_index",
                 "origin", "parent", "_cache")

    def __init__(self, vertices: "Iterable[str] | nx.Graph | Graph",
                 edges: Iterable[Sequence[str]] = (),
                 steps: Iterable[Step] | None = None, *, origin: Sequence[int] | None = None,
                 parent: "Graph | None" = None):
        grown = None
        if isinstance(vertices, (nx.Graph, Graph)):
            # Graph(g) copies a graph, as nx.Graph(g) and SageMath's Graph(g) do;
            # iterating g would give its vertices alone, a graph without edges
            if not _no_edges(edges) or steps is not None or origin is not None or parent is not None:
                raise GraphError("Graph(g) copies a graph g whole: give no edges (or steps) with it")
            if isinstance(vertices, Graph):  # all of it: history, and parent of a subdivision
                g = vertices
                vertices, edges, steps, origin, parent = g.vertices, g.edges, g.steps, g.origin, g.parent
                grown = g._cache.get("base")  # the graph it was grown from (engine order)
            else:
                vertices, edges = _networkx_parts(vertices)
        elif not isinstance(vertices, (str, bytes)):  # "abcde" is five vertices (tests use it)
            vertices = list(vertices)
            if (vertices and _no_edges(edges) and steps is None
                    and all(isinstance(v, (tuple, list)) and len(v) == 2 for v in vertices)):
                # nx.Graph([(1, 2), (2, 3)]) is a graph with two edges; here
                # it was three vertices named "(1, 2)", ... and no edge
                raise GraphError(f"Graph(vertices, edges) takes the vertices first, but "
                                 f"{_excerpt_pairs(vertices)} are pairs and no edges are given: "
                                 "for an edge list give the vertices too, Graph(vertices, edges), "
                                 "or make a networkx graph and pass it, Graph(nx.MultiGraph(edges))")
        verts = tuple(str(v) for v in vertices)
        index: dict[str, int] = {}
        for i, v in enumerate(verts):
            if v in index:
                raise GraphError(f"vertex {v!r} is listed twice")
            index[v] = i
        edge_list = []
        ends = []
        for k, e in enumerate(edges):
            # a string is a sequence too: "ab" would silently be the edge a - b
            if isinstance(e, (str, bytes)) or not hasattr(e, "__len__") or len(e) != 2:
                raise GraphError(f"edge {k} must be a pair of vertices, got {e!r}")
            u, v = str(e[0]), str(e[1])
            for w in (u, v):
                if w not in index:
                    raise GraphError(f"edge {k} = {u} - {v} uses unknown vertex {w!r}")
            edge_list.append((u, v))
            ends.append((index[u], index[v]))
        incident: list[list[int]] = [[] for _ in verts]
        for k, (i, j) in enumerate(ends):
            incident[i].append(k)
            incident[j].append(k)  # a loop appears twice: it adds 2 to the degree
        self.vertices: tuple[str, ...] = verts
        self.edges: tuple[tuple[str, str], ...] = tuple(edge_list)
        self.ends: tuple[tuple[int, int], ...] = tuple(ends)
        self.incident: tuple[tuple[int, ...], ...] = tuple(tuple(x) for x in incident)
        self._index = index
        self.steps: tuple[Step, ...] = (tuple(steps) if steps is not None
                                        else (Step("from_edges", ()),))
        # origin[k] is the index in `parent` of edge k (subgraphs, subdivisions)
        self.origin: tuple[int, ...] | None = tuple(origin) if origin is not None else None
        self.parent = parent
        self._cache: dict = {}
        if grown is not None:
            self._cache["base"] = grown

    # ----------------------------------------------------------------- basics
    @classmethod
    def from_edges(cls, vertices: Iterable[str], edges: Iterable[Sequence[str]]) -> "Graph":
        """Any multigraph; edge i is the i-th pair, directed as given."""
        return cls(vertices, edges, (Step("from_edges", ()),))

    @property
    def num_vertices(self) -> int:
        return len(self.vertices)

    @property
    def num_edges(self) -> int:
        return len(self.edges)

    def __len__(self) -> int:
        return len(self.vertices)

    def __iter__(self) -> Iterator[str]:
        """The vertex names, as iterating a networkx graph gives its nodes."""
        return iter(self.vertices)

    def __contains__(self, v: object) -> bool:
        """Whether v names a vertex: a name, or a networkx node such as
        ``(0, 1)`` by its string, as :meth:`index` reads it (an integer is
        an index there, so it is no name here)."""
        if isinstance(v, str):
            return v in self._index
        if isinstance(v, (Integral, bool)) or getattr(type(v), "__hash__", None) is None:
            return False
        return str(v) in self._index

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Graph) and self.vertices == other.vertices
                and self.edges == other.edges)

    def __hash__(self) -> int:
        return hash((self.vertices, self.edges))

    def __repr__(self) -> str:
        return f"<graph with {vertices_and_edges(self.num_vertices, self.num_edges)}>"

    def index(self, v: str | int) -> int:
        """The index of a vertex given by name (or already an index: Python's
        or numpy's integer, so ``np.int64(1)`` is index 1, not the vertex "1")."""
        if not isinstance(v, (int, str)) and isinstance(v, Integral) and not isinstance(v, bool):
            v = int(v)
        if isinstance(v, int) and not isinstance(v, bool):
            if 0 <= v < len(self.vertices):
                return v
            hint = (f" (an integer is a vertex index, 0..{len(self.vertices) - 1}; "
                    f"the vertex named {str(v)!r} is {str(v)!r} as a string)"
                    if str(v) in self._index else "")
            raise GraphError(f"no vertex with index {v}{hint}")
        try:
            return self._index[str(v)]
        except KeyError:
            raise GraphError(f"no vertex {v!r} in the graph") from None

    def name(self, i: int) -> str:
        return self.vertices[i]

    def edge(self, k: int) -> tuple[str, str]:
        self._check_edge(k)
        return self.edges[k]

    def _check_edge(self, k: int) -> None:
        if not (isinstance(k, int) and 0 <= k < len(self.edges)):
            raise GraphError(f"no edge {k!r}: edges are numbered 0..{len(self.edges) - 1}")

    def is_loop(self, k: int) -> bool:
        if not (isinstance(k, int) and 0 <= k < len(self.ends)):
            try:  # an integer of another type (numpy's) is an index too
                j = operator.index(k)
            except TypeError:
                j = None
            if j is None or not 0 <= j < len(self.ends):
                self._check_edge(k)
            k = j
        i, j = self.ends[k]
        return i == j

    def degree(self, v: str | int) -> int:
        return len(self.incident[self.index(v)])

    def degrees(self) -> dict[str, int]:
        return {v: len(self.incident[i]) for i, v in enumerate(self.vertices)}

    def neighbours(self, v: str | int) -> list[str]:
        i = self.index(v)
        out = []
        for k in self.incident[i]:
            a, b = self.ends[k]
            out.append(self.vertices[b if a == i else a])
        return out

    neighbors = neighbours  # networkx's spelling

    def other_end(self, k: int, i: int) -> int:
        """The endpoint of edge k that is not vertex index i (i itself for a loop)."""
        a, b = self.ends[k]
        return b if a == i else a

    def essential_vertices(self) -> list[str]:
        """Vertices of degree at least 3."""
        return [v for i, v in enumerate(self.vertices) if len(self.incident[i]) >= 3]

    def hanging_vertices(self) -> list[str]:
        """Vertices of degree 1."""
        return [v for i, v in enumerate(self.vertices) if len(self.incident[i]) == 1]

    def has_loops(self) -> bool:
        return any(i == j for i, j in self.ends)

    def has_multiple_edges(self) -> bool:
        c = Counter(frozenset(e) for e in self.ends if e[0] != e[1])
        return any(x > 1 for x in c.values())

    def is_simple(self) -> bool:
        return not self.has_loops() and not self.has_multiple_edges()

    # ------------------------------------------------------------ connectivity
    def component_labels(self) -> list[int]:
        """Label of the connected component of each vertex (0, 1, ... in order of first vertex)."""
        if "labels" not in self._cache:
            labels = [-1] * len(self.vertices)
            c = 0
            for s in range(len(self.vertices)):
                if labels[s] >= 0:
                    continue
                labels[s] = c
                stack = [s]
                while stack:
                    i = stack.pop()
                    for k in self.incident[i]:
                        j = self.other_end(k, i)
                        if labels[j] < 0:
                            labels[j] = c
                            stack.append(j)
                c += 1
            self._cache["labels"] = labels
        return list(self._cache["labels"])

    def num_components(self) -> int:
        labels = self.component_labels()
        return max(labels) + 1 if labels else 0

    def is_connected(self) -> bool:
        return self.num_components() == 1

    def connected_components(self) -> list["Graph"]:
        """The components as subgraphs (vertex order and edge order kept; see ``origin``)."""
        labels = self.component_labels()
        out = []
        for c in range(self.num_components()):
            vs = [i for i, l in enumerate(labels) if l == c]
            es = [k for k, (i, _) in enumerate(self.ends) if labels[i] == c]
            out.append(self.subgraph(vs, es))
        return out

    def betti_number(self) -> int:
        """First Betti number |E| - |V| + (number of components)."""
        return len(self.edges) - len(self.vertices) + self.num_components()

    def is_planar(self) -> bool:
        if "planar" not in self._cache:
            # loops and multiple edges never affect planarity
            self._cache["planar"] = nx.check_planarity(nx.Graph(self.to_networkx()))[0]
        return self._cache["planar"]

    # --------------------------------------------------------------- subgraphs
    def subgraph(self, vertices: Iterable[str | int], edges: Iterable[int]) -> "Graph":
        """The subgraph on the given vertices and edges (edges must have both ends
        among the vertices).  Vertex and edge order follow this graph; the result's
        ``origin[k]`` is the index here of its edge k and ``parent`` is this graph."""
        vset = sorted({self.index(v) for v in vertices})
        eset = sorted(set(edges))
        keep = set(vset)
        for k in eset:
            self._check_edge(k)
            i, j = self.ends[k]
            if i not in keep or j not in keep:
                raise GraphError(f"edge {k} = {self.edges[k][0]} - {self.edges[k][1]} leaves the subgraph")
        return Graph([self.vertices[i] for i in vset], [self.edges[k] for k in eset],
                     (Step("from_edges", ()),), origin=eset, parent=self)

    def minus_edge(self, e: int) -> "Graph":
        """``G - e``: the open edge removed, all vertices kept."""
        self._check_edge(e)
        return self.subgraph(range(len(self.vertices)), [k for k in range(len(self.edges)) if k != e])

    def __sub__(self, e: int) -> "Graph":
        return self.minus_edge(e)

    def nbhd(self, e: int) -> tuple[list[str], list[int]]:
        """``Nbhd(e)``: (the endpoints of e, e and every edge touching an endpoint)."""
        self._check_edge(e)
        i, j = self.ends[e]
        es = sorted(set(self.incident[i]) | set(self.incident[j]))
        return [self.vertices[x] for x in sorted({i, j})], es

    def minus_nbhd(self, e: int) -> "Graph":
        """``G - Nbhd(e)``: both endpoints of e removed with every edge touching them."""
        vs, es = self.nbhd(e)
        return self.minus_vertices(vs)

    def minus_vertices(self, vs: Iterable[str | int]) -> "Graph":
        drop = {self.index(v) for v in vs}
        keep = [i for i in range(len(self.vertices)) if i not in drop]
        kedges = [k for k, (i, j) in enumerate(self.ends) if i not in drop and j not in drop]
        return self.subgraph(keep, kedges)

    # ------------------------------------------------------- construction steps
    def _extend(self, new_vertices: Sequence[str], new_edges: Sequence[tuple[str, str]], step: Step) -> "Graph":
        G = Graph(self.vertices + tuple(new_vertices), self.edges + tuple(new_edges),
                  self.steps + (step,))
        # a subdivision (or subgraph) grown by steps keeps its first part's
        # construction order (engine.default_order): the graph it started as
        base = self._cache.get("base")
        if base is None and self.parent is not None and self.origin is not None:
            base = self
        if base is not None:
            G._cache["base"] = base
        return G

    def _require_new(self, v: str, step: str) -> str:
        v = str(v)
        if v in self._index:
            raise GraphError(f"{step}: vertex {v!r} must be new, but it is already in the graph")
        return v

    def _require_old(self, v: str, step: str) -> str:
        v = str(v)
        if v not in self._index:
            raise GraphError(f"{step}: vertex {v!r} must already be in the graph")
        return v

    @classmethod
    def segment(cls, *names: str) -> "Graph":
        """A path through new vertices: ``segment a - v - b``."""
        return cls.empty().add_segment(*names)

    @classmethod
    def empty(cls) -> "Graph":
        return cls((), (), ())

    def add_segment(self, *names: str) -> "Graph":
        """Add a path through new, distinct vertices (a new component)."""
        names = tuple(str(x) for x in names)
        if len(names) < 1:
            raise GraphError("segment: a segment needs at least one vertex")
        if len(set(names)) != len(names):
            raise GraphError("segment: the vertices of a segment must be distinct")
        for v in names:
            self._require_new(v, "segment")
        return self._extend(names, list(zip(names, names[1:])), Step("segment", names))

    def add_vertex(self, v: str) -> "Graph":
        v = self._require_new(v, "add vertex")
        return self._extend([v], [], Step("add_vertex", (v,)))

    def add_hanging_edge(self, v: str, u: str) -> "Graph":
        """Add a hanging edge v -> u at an existing vertex v of degree >= 2; u is new
        (the paper's ``pro:AddHangingEdgeUnordered``)."""
        step = "add hanging edge"
        v = self._require_old(v, step)
        u = self._require_new(u, step)
        if self.degree(v) < 2:
            raise GraphError(f"{step}: vertex {v!r} must have degree at least 2, but it has degree "
                             f"{self.degree(v)} (use 'stretch hanging edge' at a hanging vertex)")
        return self._extend([u], [(v, u)], Step("add_hanging_edge", (v, u)))

    def stretch_hanging_edge(self, u: str, s: str) -> "Graph":
        """Add an edge u -> s at a hanging vertex u (degree 1); s is new
        (``pro:StretchHangingEdgeUnordered``)."""
        step = "stretch hanging edge"
        u = self._require_old(u, step)
        s = self._require_new(s, step)
        if self.degree(u) != 1:
            raise GraphError(f"{step}: vertex {u!r} must be a hanging vertex (degree 1), but it has "
                             f"degree {self.degree(u)}")
        return self._extend([s], [(u, s)], Step("stretch_hanging_edge", (u, s)))

    def close_cycle(self, r: str, w: str) -> "Graph":
        """Add an edge r -> w between existing vertices of one component, creating
        a cycle (``pro:CreateCyclesUnordered``)."""
        step = "close cycle"
        r = self._require_old(r, step)
        w = self._require_old(w, step)
        labels = self.component_labels()
        if labels[self.index(r)] != labels[self.index(w)]:
            raise GraphError(f"{step}: vertices {r!r} and {w!r} must be in the same component "
                             "so that the new edge creates a cycle")
        return self._extend([], [(r, w)], Step("close_cycle", (r, w)))

    def add_edge(self, u: str, v: str) -> "Graph":
        """Add any edge u -> v between existing vertices."""
        step = "add edge"
        u = self._require_old(u, step)
        v = self._require_old(v, step)
        return self._extend([], [(u, v)], Step("add_edge", (u, v)))

    # ------------------------------------------------------------ subdivision
    def subdivide(self, pieces: dict[int, int] | Sequence[int] | int) -> "Graph":
        """Subdivide edge k into ``pieces[k]`` edges (an int subdivides every edge).

        New vertices on edge k are named ``e{k}.1``, ``e{k}.2``, ... from its tail;
        ``origin[j]`` of the result is the edge of this graph that new edge j lies on.

        >>> Graph.segment("a", "b").subdivide(3).vertices
        ('a', 'b', 'e0.1', 'e0.2')
        """
        m = len(self.edges)
        if isinstance(pieces, Integral) and not isinstance(pieces, bool):  # numpy's too
            counts = [int(pieces)] * m
        elif isinstance(pieces, dict):
            unknown = sorted((k for k in pieces if not (isinstance(k, int) and 0 <= k < m)), key=repr)
            if unknown:
                raise GraphError(f"subdivide: no edge {unknown[0]!r}: edges are numbered 0..{m - 1}")
            counts = [pieces.get(k, 1) for k in range(m)]
        elif isinstance(pieces, (list, tuple)) or hasattr(pieces, "__array__"):  # numpy arrays too
            counts = list(pieces)
        else:
            raise GraphError("subdivide: give a number of pieces for every edge, a list of one "
                             f"per edge or a dict edge -> pieces, not {pieces!r}")
        if len(counts) != m:
            raise GraphError(f"subdivide: give one number of pieces per edge ({m}), not {len(counts)}")
        nonint = next((k for k, c in enumerate(counts)
                       if isinstance(c, bool) or not isinstance(c, Integral)), None)
        if nonint is not None:
            raise GraphError(f"subdivide: the number of pieces of edge {nonint} must be an "
                             f"integer, not {counts[nonint]!r}")
        counts = [int(c) for c in counts]
        bad = next((k for k, c in enumerate(counts) if c < 1), None)
        if bad is not None:
            raise GraphError(f"subdivide: each edge needs a number of pieces >= 1, "
                             f"not {counts[bad]} (edge {bad})")
        verts = list(self.vertices)
        taken = set(verts)
        edges: list[tuple[str, str]] = []
        origin: list[int] = []
        for k, ((u, v), c) in enumerate(zip(self.edges, counts)):
            inner = subdivision_names(k, c, taken)
            verts.extend(inner)
            chain = [u, *inner, v]
            for a, b in zip(chain, chain[1:]):
                edges.append((a, b))
                origin.append(k)
        return Graph(verts, edges, (Step("from_edges", ()),), origin=origin, parent=self)

    def topological_edges(self) -> list[list[int]]:
        """Maximal chains of edges through vertices of degree 2 (each a list of edge
        indices in order).  A component that is a cycle is one chain."""
        return [chain for chain, _, _ in self._chains()]

    def _chains(self) -> list[tuple[list[int], int, int]]:
        """(chain, first vertex, last vertex) for each topological edge; a chain is
        a cycle exactly when its first and last vertices coincide."""
        if "chains" in self._cache:
            return self._cache["chains"]
        deg = [len(x) for x in self.incident]
        seen = [False] * len(self.edges)
        chains = []

        def walk(start_vertex: int, k: int) -> tuple[list[int], int, int]:
            chain = [k]
            seen[k] = True
            cur = self.other_end(k, start_vertex)
            while deg[cur] == 2 and cur != start_vertex:
                nxt = [x for x in self.incident[cur] if not seen[x]]
                if not nxt:
                    break
                k = nxt[0]
                seen[k] = True
                chain.append(k)
                cur = self.other_end(k, cur)
            return chain, start_vertex, cur

        for i in range(len(self.vertices)):
            if deg[i] != 2:
                for k in self.incident[i]:
                    if not seen[k]:
                        chains.append(walk(i, k))
        for k in range(len(self.edges)):  # components that are cycles
            if not seen[k]:
                chains.append(walk(self.ends[k][0], k))
        self._cache["chains"] = chains
        return chains

    def _subdivision_needs(self, n: int) -> list[int]:
        """For each topological edge, how many edges it must have so that
        ``UD(G, n)`` is a deformation retract of ``UC(G, n)`` (Prue-Scrimshaw:
        paths between vertices of degree != 2 have >= n-1 edges, cycles >= n+1)."""
        chains = self._chains()
        need = [max(n - 1, 1) for _ in chains]
        if n <= 1:
            return need
        for cs in self._parallel_groups().values():
            # every two chains of a group form a cycle, which needs n+1 edges
            for c in cs[1:]:
                need[c] = max(need[c], n + 1 - need[cs[0]])
        for c, (_, s, t) in enumerate(chains):
            if s == t:
                need[c] = max(need[c], n + 1)
        return need

    def _parallel_groups(self) -> dict[frozenset, list[int]]:
        groups: dict[frozenset, list[int]] = {}
        for c, (_, s, t) in enumerate(self._chains()):
            if s != t:
                groups.setdefault(frozenset((s, t)), []).append(c)
        return groups

    def is_sufficiently_subdivided(self, n: int) -> bool:
        """Whether ``UD(G, n)`` computes the topological ``B_n(G)`` (MATH.md 2):
        paths between vertices of degree != 2 have >= n-1 edges, cycles >= n+1."""
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise GraphError(f"the number of robots must be an integer >= 0, not {n!r}")
        if n <= 1:
            return True
        chains = self._chains()
        have = [len(ch) for ch, _, _ in chains]
        for c, (_, s, t) in enumerate(chains):
            if have[c] < max(n - 1, 1) or (s == t and have[c] < n + 1):
                return False
        for cs in self._parallel_groups().values():
            ls = sorted(have[c] for c in cs)
            if len(ls) >= 2 and ls[0] + ls[1] < n + 1:
                return False
        return True

    def smallest_subdivision(self, n: int) -> "Graph":
        """The subdivision with the fewest new vertices for which ``UD(G, n)`` is
        homotopy equivalent to ``UC(G, n)`` (returns self when none is needed).

        >>> Graph.from_edges(["v", "a", "b", "c"], [("v", "a"), ("v", "b"), ("v", "c")]).smallest_subdivision(3).num_edges
        6
        """
        if self.is_sufficiently_subdivided(n):
            return self
        chains = self.topological_edges()
        need = self._subdivision_needs(n)
        pieces = [1] * len(self.edges)
        for chain, want in zip(chains, need):
            extra = want - len(chain)
            t = 0
            while extra > 0:  # spread the new vertices over the chain's edges
                pieces[chain[t % len(chain)]] += 1
                extra -= 1
                t += 1
        return self.subdivide(pieces)

    # -------------------------------------------------------------- networkx
    def to_networkx(self) -> nx.MultiGraph:
        """A networkx MultiGraph; edge keys are this graph's edge indices."""
        g = nx.MultiGraph()
        g.add_nodes_from(self.vertices)
        for k, (u, v) in enumerate(self.edges):
            g.add_edge(u, v, key=k, index=k, tail=u)
        return g

    @classmethod
    def from_networkx(cls, g: nx.Graph) -> "Graph":
        """From any networkx graph (``Graph(g)`` does the same); vertex names
        are the nodes as strings (``str((0, 1))`` is ``"(0, 1)"``, and a
        configuration may name a vertex by its node: ``(0, 1)``, but an
        integer is a vertex *index*, see :meth:`index`), in networkx's node
        order; edges keep networkx's order.  A multigraph's parallel edges and
        loops are kept.  Robots move both ways along every edge, so a
        directed graph is taken as ``g.to_undirected()`` takes it: arcs
        ``u -> v`` and ``v -> u`` (with the same key, in a multigraph) are
        one edge, stored in the direction of the first.  Node and edge
        attributes are not kept.  A graph made by :meth:`to_networkx` (every
        edge with its ``index`` and ``tail``) comes back with its edge order
        and directions.

        >>> G = Graph.from_edges(["a", "b", "c"], [("b", "a"), ("a", "c"), ("c", "b"), ("a", "b")])
        >>> Graph.from_networkx(G.to_networkx()) == G
        True
        >>> Graph.from_networkx(nx.grid_2d_graph(2, 2)).vertices[:2]
        ('(0, 0)', '(0, 1)')
        """
        if not isinstance(g, nx.Graph):
            raise TypeError(f"from_networkx takes a networkx graph, not {type(g).__name__}")
        return cls.from_edges(*_networkx_parts(g))

    def draw(self, path=None, config=None, **kw) -> str:
        """An SVG picture (written to ``path`` as .svg or .png when given); see ``braidlang.draw``."""
        from .draw import draw
        return draw(self, path, config, **kw)

    def _repr_svg_(self) -> str:
        from .draw import graph_repr_svg
        return graph_repr_svg(self)

    def describe(self) -> str:
        """The construction history, one step a line."""
        return "\n".join(str(s) for s in self.steps)

"""Standard graph families, built with the paper's construction steps where the
family has a natural construction (so the engine can follow their history).

>>> star(3).degrees()["v"], cycle(4).betti_number(), complete_graph(5).num_edges
(3, 1, 10)
"""
from __future__ import annotations

import random as _random
from itertools import combinations
from numbers import Integral

from .graph import Graph, GraphError


def _size(family: str, what: str, value: object, least: int) -> int:
    """``value`` if it is an integer >= least; else a GraphError naming the
    family and the argument (range() would quietly make a smaller graph)."""
    if isinstance(value, bool) or not isinstance(value, Integral) or value < least:
        raise GraphError(f"{family}: {what} must be an integer >= {least}, got {value!r}")
    return int(value)


def path_graph(k: int) -> Graph:
    """The path with k >= 0 edges, vertices ``1 .. k+1``."""
    k = _size("path_graph", "the number of edges", k, 0)
    return Graph.segment(*[str(i) for i in range(1, k + 2)])


def star(k: int) -> Graph:
    """``K_{1,k}`` (k >= 0): centre ``v``, leaves ``1 .. k``, built as a segment plus hanging edges."""
    k = _size("star", "the number of leaves", k, 0)
    if k < 2:
        return Graph.segment("v", *[str(i) for i in range(1, k + 1)]) if k == 1 else Graph.segment("v")
    G = Graph.segment("1", "v", "2")
    for i in range(3, k + 1):
        G = G.add_hanging_edge("v", str(i))
    return G


def triod() -> Graph:
    """The triod ``T = K_{1,3}``."""
    return star(3)


def cycle(m: int) -> Graph:
    """The cycle with m >= 1 edges, vertices ``1 .. m`` (a loop for m = 1)."""
    m = _size("cycle", "the number of edges", m, 1)
    if m == 1:
        return Graph.segment("1").add_edge("1", "1")
    G = Graph.segment(*[str(i) for i in range(1, m + 1)])
    return G.close_cycle(str(m), "1")


def theta(k: int, length: int = 1) -> Graph:
    """k >= 1 paths of ``length`` >= 1 edges between ``a`` and ``b`` (``theta_k``)."""
    k = _size("theta", "the number of paths", k, 1)
    length = _size("theta", "the length of the paths", length, 1)
    if length == 1:
        return Graph.from_edges(["a", "b"], [("a", "b")] * k)
    verts = ["a", "b"]
    edges = []
    for p in range(k):
        inner = [f"p{p + 1}.{i}" for i in range(1, length)]
        verts += inner
        chain = ["a"] + inner + ["b"]
        edges += list(zip(chain, chain[1:]))
    return Graph.from_edges(verts, edges)


def complete_graph(k: int) -> Graph:
    """``K_k`` (k >= 0) on vertices ``1 .. k``; edges in lexicographic order."""
    k = _size("complete_graph", "the number of vertices", k, 0)
    vs = [str(i) for i in range(1, k + 1)]
    return Graph.from_edges(vs, list(combinations(vs, 2)))


def complete_bipartite_graph(p: int, q: int) -> Graph:
    """``K_{p,q}`` (p, q >= 0) on ``a1 .. ap`` and ``b1 .. bq``."""
    p = _size("complete_bipartite_graph", "the size p of the first part", p, 0)
    q = _size("complete_bipartite_graph", "the size q of the second part", q, 0)
    a = [f"a{i}" for i in range(1, p + 1)]
    b = [f"b{j}" for j in range(1, q + 1)]
    return Graph.from_edges(a + b, [(x, y) for x in a for y in b])


def wheel(k: int) -> Graph:
    """The wheel: a k-cycle ``1 .. k`` (k >= 1) with a hub ``h`` joined to every rim vertex."""
    k = _size("wheel", "the number of rim vertices", k, 1)
    vs = [str(i) for i in range(1, k + 1)]
    rim = [(vs[i], vs[(i + 1) % k]) for i in range(k)]
    return Graph.from_edges(["h"] + vs, rim + [("h", v) for v in vs])


def petersen() -> Graph:
    """The Petersen graph: outer 5-cycle ``o1..o5``, inner pentagram ``i1..i5``."""
    o = [f"o{i}" for i in range(1, 6)]
    inn = [f"i{i}" for i in range(1, 6)]
    edges = [(o[i], o[(i + 1) % 5]) for i in range(5)]
    edges += [(o[i], inn[i]) for i in range(5)]
    edges += [(inn[i], inn[(i + 2) % 5]) for i in range(5)]
    return Graph.from_edges(o + inn, edges)


def grid(rows: int, cols: int) -> Graph:
    """The rows x cols grid graph (both >= 1), vertices ``r,c`` (1-based)."""
    rows = _size("grid", "the number of rows", rows, 1)
    cols = _size("grid", "the number of columns", cols, 1)
    name = lambda r, c: f"{r},{c}"  # noqa: E731
    vs = [name(r, c) for r in range(1, rows + 1) for c in range(1, cols + 1)]
    edges = []
    for r in range(1, rows + 1):
        for c in range(1, cols + 1):
            if c < cols:
                edges.append((name(r, c), name(r, c + 1)))
            if r < rows:
                edges.append((name(r, c), name(r + 1, c)))
    return Graph.from_edges(vs, edges)


def random_tree(k: int, seed: int | None = None) -> Graph:
    """A random tree with k >= 0 edges (random recursive tree), vertices ``0 .. k``."""
    k = _size("random_tree", "the number of edges", k, 0)
    rng = _random.Random(seed)
    edges = [(str(rng.randrange(i)), str(i)) for i in range(1, k + 1)]
    return Graph.from_edges([str(i) for i in range(k + 1)], edges)


def random_multigraph(num_vertices: int, num_edges: int, seed: int | None = None, *,
                      loops: bool = True, multiple: bool = True, connected: bool = True) -> Graph:
    """A random multigraph; connected (a random spanning tree first, so it has at
    least ``num_vertices - 1`` edges) unless asked otherwise."""
    num_vertices = _size("random_multigraph", "the number of vertices", num_vertices, 0)
    num_edges = _size("random_multigraph", "the number of edges", num_edges, 0)
    if num_edges and not num_vertices:
        raise GraphError("random_multigraph: the number of vertices must be >= 1 when there "
                         "are edges, got 0")
    rng = _random.Random(seed)
    vs = [str(i) for i in range(num_vertices)]
    edges: list[tuple[str, str]] = []
    present = set()
    if connected:
        for i in range(1, num_vertices):
            j = rng.randrange(i)
            edges.append((vs[j], vs[i]))
            present.add(frozenset((j, i)))
    tries = 0
    while len(edges) < num_edges and tries < 100 * (num_edges + 1):
        tries += 1
        i, j = rng.randrange(num_vertices), rng.randrange(num_vertices)
        if i == j and not loops:
            continue
        if not multiple and (frozenset((i, j)) in present):
            continue
        present.add(frozenset((i, j)))
        edges.append((vs[i], vs[j]))
    return Graph.from_edges(vs, edges)

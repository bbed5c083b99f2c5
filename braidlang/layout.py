"""Layouts: where each vertex of a graph sits and which curve each edge follows.

Every edge is a cubic Bezier curve from its stored tail ``ends[k][0]`` to its
head, so that straight edges, the arcs of multiple edges and the teardrops of
loops are handled alike by the renderers (SVG text, Pillow frames) and a robot
moving along an edge simply follows the curve.  Planar graphs get a drawing
without crossings; a subdivided graph (``graph.parent`` the original,
vertices named ``e3.1``...) is laid out from the original, with the new
vertices placed along the curve of the edge they subdivide.

Coordinates are abstract units with median edge length about 1; the renderers
scale them.  Everything is deterministic (fixed seeds, fixed initial
positions).

>>> from braidlang.families import theta
>>> L = layout(theta(3))
>>> len(L.pos), len(L.curves), L.crossings()
(2, 3, 0)
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

import networkx as nx
import numpy as np

from .graph import Graph

Point = tuple[float, float]
Cubic = tuple[Point, Point, Point, Point]


@dataclass
class Layout:
    """Vertex positions, one cubic Bezier per edge, which vertices are original
    (not added by a subdivision), and a unit vector per vertex pointing to the
    freest direction around it (where its name goes)."""

    pos: list[Point]
    curves: list[Cubic]
    original: list[bool]
    label_dir: list[Point] = field(default_factory=list)
    unit: float = 1.0  # median length of an original edge, in layout units

    def point(self, k: int, t: float) -> Point:
        """The point at parameter t in [0, 1] on edge k (from its tail)."""
        return bezier_point(self.curves[k], t)

    def bbox(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) over vertices and curve control hulls."""
        xs = [p[0] for p in self.pos]
        ys = [p[1] for p in self.pos]
        for c in self.curves:
            for t in (0.25, 0.5, 0.75):
                x, y = bezier_point(c, t)
                xs.append(x)
                ys.append(y)
        if not xs:
            return (0.0, 0.0, 0.0, 0.0)
        return (min(xs), min(ys), max(xs), max(ys))

    def transformed(self, scale: float, dx: float, dy: float) -> "Layout":
        """The layout under ``p -> scale * p + (dx, dy)``."""
        f = lambda p: (scale * p[0] + dx, scale * p[1] + dy)  # noqa: E731
        return Layout([f(p) for p in self.pos],
                      [tuple(f(p) for p in c) for c in self.curves],  # type: ignore[misc]
                      list(self.original), list(self.label_dir), self.unit * scale)

    def crossings(self) -> int:
        """Number of proper crossings between straight (chord) edges of distinct
        vertex pairs; 0 for the drawings of planar graphs."""
        return _count_crossings(np.array(self.pos, dtype=float).reshape(-1, 2),
                                _simple_pairs_from_curves(self))


# ------------------------------------------------------------------ Bezier
def bezier_point(c: Cubic, t: float) -> Point:
    s = 1.0 - t
    a, b, d, e = s * s * s, 3 * s * s * t, 3 * s * t * t, t * t * t
    return (a * c[0][0] + b * c[1][0] + d * c[2][0] + e * c[3][0],
            a * c[0][1] + b * c[1][1] + d * c[2][1] + e * c[3][1])


def bezier_split(c: Cubic, t: float) -> tuple[Cubic, Cubic]:
    """de Casteljau: the two halves of c at t (each again a cubic)."""
    lerp = lambda p, q: (p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1]))  # noqa: E731
    p01, p12, p23 = lerp(c[0], c[1]), lerp(c[1], c[2]), lerp(c[2], c[3])
    p012, p123 = lerp(p01, p12), lerp(p12, p23)
    m = lerp(p012, p123)
    return (c[0], p01, p012, m), (m, p123, p23, c[3])


def bezier_pieces(c: Cubic, count: int) -> list[Cubic]:
    """c cut into ``count`` pieces at equal parameter steps."""
    out = []
    rest = c
    for i in range(count, 1, -1):
        first, rest = bezier_split(rest, 1.0 / i)
        out.append(first)
    out.append(rest)
    return out


def bezier_tangent(c: Cubic, t: float) -> Point:
    s = 1.0 - t
    x = 3 * s * s * (c[1][0] - c[0][0]) + 6 * s * t * (c[2][0] - c[1][0]) + 3 * t * t * (c[3][0] - c[2][0])
    y = 3 * s * s * (c[1][1] - c[0][1]) + 6 * s * t * (c[2][1] - c[1][1]) + 3 * t * t * (c[3][1] - c[2][1])
    return (x, y)


def is_straight(c: Cubic, tol: float = 1e-6) -> bool:
    """Whether c is the straight segment from c[0] to c[3] (up to tol)."""
    (x0, y0), (x3, y3) = c[0], c[3]
    L = math.hypot(x3 - x0, y3 - y0)
    if L == 0:
        return False
    for p in (c[1], c[2]):
        if abs((x3 - x0) * (p[1] - y0) - (y3 - y0) * (p[0] - x0)) / L > tol * max(L, 1.0):
            return False
    return True


def straight(p: Point, q: Point) -> Cubic:
    return (p, (p[0] + (q[0] - p[0]) / 3, p[1] + (q[1] - p[1]) / 3),
            (p[0] + 2 * (q[0] - p[0]) / 3, p[1] + 2 * (q[1] - p[1]) / 3), q)


# ------------------------------------------------------------- the layout
def layout(graph: Graph, *, seed: int = 0) -> Layout:
    """A deterministic layout of ``graph``.

    >>> from braidlang.families import complete_graph
    >>> L = layout(complete_graph(4))   # planar: drawn without crossings
    >>> L.crossings()
    0
    """
    sub = _subdivision_chains(graph)
    if sub is not None:
        return _subdivision_layout(graph, sub, seed)
    if _is_subgraph_of_parent(graph):
        return _subgraph_layout(graph, seed)
    pos = base_positions(graph, seed=seed)
    curves = edge_curves(graph, pos)
    L = Layout(pos, curves, [True] * graph.num_vertices, unit=_median_edge(graph, pos))
    L.label_dir = _label_dirs(graph, L)
    return L


def base_positions(graph: Graph, *, seed: int = 0) -> list[Point]:
    """Vertex positions: each component laid out on its own (planar ones without
    crossings), scaled to median edge length 1, components in a row."""
    n = graph.num_vertices
    if n == 0:
        return []
    labels = graph.component_labels()
    comps: dict[int, list[int]] = {}
    for i, c in enumerate(labels):
        comps.setdefault(c, []).append(i)
    pos = [(0.0, 0.0)] * n
    x_off = 0.0
    for c in sorted(comps):
        vs = comps[c]
        local = _component_positions(graph, vs, seed)
        arr = np.array([local[i] for i in vs], dtype=float).reshape(-1, 2)
        arr -= arr.min(axis=0)
        w = float(arr[:, 0].max()) if len(vs) else 0.0
        h = float(arr[:, 1].max()) if len(vs) else 0.0
        for i, (x, y) in zip(vs, arr):
            pos[i] = (float(x) + x_off, float(y) - h / 2)
        x_off += w + 1.6
    return pos


def _component_positions(graph: Graph, vs: list[int], seed: int) -> dict[int, Point]:
    if len(vs) == 1:
        return {vs[0]: (0.0, 0.0)}
    if len(vs) == 2:
        return {vs[0]: (0.0, 0.0), vs[1]: (1.0, 0.0)}
    g = nx.Graph()
    g.add_nodes_from(vs)
    for i, j in graph.ends:
        if i != j and i in g:
            g.add_edge(i, j)
    pairs = np.array(list(g.edges()), dtype=int).reshape(-1, 2)
    if len(pairs) > 1200 or (len(vs) > 600 and nx.is_tree(g)):
        # crossing counts take O(E^2) memory: big graphs get one layout, untested
        p = _radial_tree(g) if nx.is_tree(g) else _force(g, seed, 40)
        arr = _normalised(np.array([p[i] for i in vs], dtype=float), vs, pairs)
        return {v: (float(x), float(y)) for v, (x, y) in zip(vs, arr)}
    planar = nx.check_planarity(g)[0]
    candidates = []
    if len(vs) > 200 and nx.is_tree(g):
        # measured on random trees of 200-500 vertices: stress and force drawings
        # always cross (20-160 crossings) and lose to the radial one, after
        # 1-9 s of work; draw big trees radially at once
        p = _radial_tree(g)
        arr = _normalised(np.array([p[i] for i in vs], dtype=float), vs, pairs)
        return {v: (float(x), float(y)) for v, (x, y) in zip(vs, arr)}
    if len(vs) <= 600:
        candidates.append(lambda: _stress(g))
    if planar:
        if nx.is_tree(g):
            candidates.append(lambda: _radial_tree(g))
        if len(vs) >= 4 and nx.is_biconnected(g):
            candidates.append(lambda: _tutte(g))
        for s in range(3 if len(vs) <= 60 else 1):
            candidates.append(lambda s=s: _force(g, seed + s, 200 if len(vs) <= 600 else 40))
        candidates.append(None)  # refine the best drawing so far (see below)
    else:
        for s in range(3 if len(vs) <= 60 else 1):
            candidates.append(lambda s=s: _force(g, seed + s, 200 if len(vs) <= 600 else 40))
    best = None
    idx = {v: t for t, v in enumerate(vs)}
    lp = np.array([[idx[a], idx[b]] for a, b in pairs], dtype=int).reshape(-1, 2)
    for make in candidates:
        try:
            if make is None:
                if best is not None and best[0][0] == 0 and len(vs) > 60:
                    break  # refining costs O(E^2) a step: big graphs keep the drawing they have
                start = best[1] if best is not None and best[0][0] == 0 else nx.planar_layout(g)
                p = _refined_planar(g, pairs, start, seed)
            else:
                p = make()
        except Exception:  # a layout that fails (e.g. a degenerate Tutte system) is skipped
            continue
        arr = _normalised(np.array([p[i] for i in vs], dtype=float), vs, pairs)
        p = {v: (float(x), float(y)) for v, (x, y) in zip(vs, arr)}
        good = _acceptable(arr, vs, pairs)
        # planar: a drawing without crossings first; otherwise no vertex on an
        # edge or another vertex first, then as few crossings as possible
        c = _count_crossings(arr, lp)
        # crossings that nearly coincide read like a vertex: count them double
        score = (c, not good, -_min_distance(arr)) if planar else \
            (not good, c + 2 * _close_crossings(arr, lp), -_min_distance(arr))
        if best is None or score < best[0]:
            best = (score, p)
        if good and (planar or c == 0):
            break
    assert best is not None
    return best[1]


def _normalised(arr: np.ndarray, vs: list[int], pairs: np.ndarray) -> np.ndarray:
    """Centre, turn the principal axis horizontal (pictures wider than tall),
    and scale so the median edge length is 1."""
    arr = arr - arr.mean(axis=0)
    if len(arr) >= 2:
        sxx, syy = float((arr[:, 0] ** 2).sum()), float((arr[:, 1] ** 2).sum())
        sxy = float((arr[:, 0] * arr[:, 1]).sum())
        spread = math.hypot(sxx - syy, 2 * sxy) / (sxx + syy + 1e-12)
        th = None
        if spread > 0.15:
            th = 0.5 * math.atan2(2 * sxy, sxx - syy)  # the principal axis
        elif len(pairs):
            # no clear long axis (grids, symmetric shapes): turn edges to the axes
            idx = {v: t for t, v in enumerate(vs)}
            d = np.array([arr[idx[b]] - arr[idx[a]] for a, b in pairs])
            ang = np.arctan2(d[:, 1], d[:, 0])
            th = 0.25 * math.atan2(float(np.sin(4 * ang).sum()), float(np.cos(4 * ang).sum()))
        if th is not None:
            c, s_ = math.cos(th), math.sin(th)
            arr = np.stack([c * arr[:, 0] + s_ * arr[:, 1], -s_ * arr[:, 0] + c * arr[:, 1]], axis=1)
        # read like text: the first vertex left of and above the last (a path
        # 1 - 2 - 3 from left to right, grid vertex 1,1 at the top left)
        tol = 1e-6 * (float(np.abs(arr).max()) + 1.0)
        if arr[0, 0] > arr[-1, 0] + tol:
            arr = arr * np.array([-1.0, 1.0])
        if arr[0, 1] > arr[-1, 1] + tol:
            arr = arr * np.array([1.0, -1.0])
    idx = {v: t for t, v in enumerate(vs)}
    if len(pairs):
        lens = [np.hypot(*(arr[idx[a]] - arr[idx[b]])) for a, b in pairs]
        med = float(np.median(lens))
        if med > 1e-9:
            arr = arr / med
    return arr


def _acceptable(arr: np.ndarray, vs: list[int], pairs: np.ndarray) -> bool:
    """No crossings, no vertices nearly on top of each other or of an edge."""
    idx = {v: t for t, v in enumerate(vs)}
    lp = np.array([[idx[a], idx[b]] for a, b in pairs], dtype=int).reshape(-1, 2)
    if _count_crossings(arr, lp):
        return False
    d = np.hypot(*(arr[:, None, :] - arr[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(d, np.inf)
    if d.min() < 0.25:
        return False
    # a vertex lying on an edge it is not an end of would read as a crossing
    for a, b in lp:
        p, q = arr[a], arr[b]
        seg = q - p
        L2 = float(seg @ seg)
        if L2 == 0:
            return False
        t = np.clip(((arr - p) @ seg) / L2, 0, 1)
        dist = np.hypot(*(arr - (p + t[:, None] * seg)).T)
        dist[[a, b]] = np.inf
        if dist.min() < 0.12:
            return False
    return True


def _stress(g: nx.Graph) -> dict:
    """Stress majorization with weights d^-2 (the Kamada-Kawai objective) by the
    localized, Jacobi-style update, from a classical-MDS start.

    networkx's kamada_kawai_layout goes through scipy's L-BFGS-B and LAPACK;
    measured at 0.1-1 s for 4-36 vertices on a busy 2-core machine (BLAS
    threads fighting); this uses only elementwise numpy and takes milliseconds."""
    nodes = list(g.nodes)
    n = len(nodes)
    idx = {v: t for t, v in enumerate(nodes)}
    D = np.zeros((n, n))
    for v, dist in nx.all_pairs_shortest_path_length(g):
        for w, d in dist.items():
            D[idx[v], idx[w]] = d
    # classical MDS: top two eigenvectors of the double-centred squared
    # distances, by power iteration with deflation
    D2 = D * D
    Bm = -0.5 * (D2 - D2.mean(axis=0)[None, :] - D2.mean(axis=1)[:, None] + D2.mean())
    cols = []
    for c in range(2):
        v = np.cos(np.arange(n) * (1.0 + c) + 0.5)  # a fixed start: deterministic
        lam = 0.0
        for _ in range(100):
            u = (Bm * v[None, :]).sum(axis=1)
            for q, lq in cols:
                u -= lq * q * (q * v).sum()
            lam_new = float(np.sqrt((u * u).sum()))
            if lam_new < 1e-12:
                break
            v = u / lam_new
            if abs(lam_new - lam) < 1e-9 * lam_new:
                break
            lam = lam_new
        cols.append((v, lam))
    X = np.stack([q * math.sqrt(max(l, 1e-9)) for q, l in cols], axis=1)
    X = X + 1e-3 * np.cos(np.arange(n) * 2.3)[:, None] * np.array([1.0, -0.7])  # break exact ties
    with np.errstate(divide="ignore"):
        W = np.where(D > 0, 1.0 / (D2 + (D2 == 0)), 0.0)
    wsum = W.sum(axis=1)[:, None]
    iters = 300 if n <= 100 else 100
    for _ in range(iters):
        diff = X[:, None, :] - X[None, :, :]
        dist = np.hypot(diff[..., 0], diff[..., 1])
        with np.errstate(divide="ignore", invalid="ignore"):
            f = np.where(dist > 1e-12, W * D / dist, 0.0)
        # x_i <- sum_j w_ij (x_j + d_ij (x_i - x_j) / |x_i - x_j|) / sum_j w_ij
        new = ((W[..., None] * X[None, :, :]).sum(axis=1) + (f[..., None] * diff).sum(axis=1)) / wsum
        moved = float(np.abs(new - X).max())
        X = new
        if moved < 1e-4:
            break
    return {v: (float(X[idx[v], 0]), float(X[idx[v], 1])) for v in nodes}


def _force(g: nx.Graph, seed: int, iterations: int = 200) -> dict:
    """Fruchterman-Reingold from seeded random positions, dense numpy.
    networkx's spring_layout switches to scipy's L-BFGS-B above 500 vertices,
    measured at 40 s for a 1000-vertex tree here."""
    nodes = list(g.nodes)
    n = len(nodes)
    idx = {v: t for t, v in enumerate(nodes)}
    lp = np.array([[idx[a], idx[b]] for a, b in g.edges()], dtype=int).reshape(-1, 2)
    rng = np.random.default_rng(seed)
    X = rng.random((n, 2)) * math.sqrt(n)
    temp = math.sqrt(n) / 8
    cool = (0.02 / temp) ** (1 / max(1, iterations)) if temp > 0.02 else 1.0
    for _ in range(iterations):
        diff = X[:, None, :] - X[None, :, :]
        d2 = (diff * diff).sum(axis=2) + 1e-9
        np.fill_diagonal(d2, np.inf)
        disp = (diff / d2[..., None]).sum(axis=1)  # repulsion 1/d along the unit vector
        if len(lp):
            ed = X[lp[:, 0]] - X[lp[:, 1]]
            f = ed * np.hypot(ed[:, 0], ed[:, 1])[:, None]  # attraction d^2
            np.add.at(disp, lp[:, 0], -f)
            np.add.at(disp, lp[:, 1], f)
        norm = np.hypot(disp[:, 0], disp[:, 1])[:, None] + 1e-9
        X = X + disp / norm * np.minimum(norm, temp)
        temp *= cool
    return {v: (float(X[idx[v], 0]), float(X[idx[v], 1])) for v in nodes}


def _radial_tree(g: nx.Graph) -> dict:
    """A tree drawn from its centre outwards, each subtree in its own wedge
    (angle proportional to its leaves): never a crossing."""
    root = min(nx.center(g))
    children: dict = {v: [] for v in g}
    order = [root]
    parent = {root: None}
    for v in order:
        for w in sorted(g[v]):
            if w not in parent:
                parent[w] = v
                children[v].append(w)
                order.append(w)
    leaves: dict = {}
    for v in reversed(order):
        leaves[v] = sum(leaves[c] for c in children[v]) or 1
    pos = {root: (0.0, 0.0)}
    wedge = {root: (0.0, 2 * math.pi)}
    depth = {root: 0}
    for v in order:
        a, b = wedge[v]
        t = a
        for c in children[v]:
            span = (b - a) * leaves[c] / leaves[v]
            wedge[c] = (t, t + span)
            depth[c] = depth[v] + 1
            th = t + span / 2
            pos[c] = (depth[c] * math.cos(th), depth[c] * math.sin(th))
            t += span
    return pos


def _min_distance(arr: np.ndarray) -> float:
    d = np.hypot(*(arr[:, None, :] - arr[None, :, :]).transpose(2, 0, 1))
    np.fill_diagonal(d, np.inf)
    return float(d.min()) if len(arr) > 1 else 1.0


def _tutte(g: nx.Graph) -> dict:
    """Tutte's barycentric embedding with the longest face as the outer polygon
    (planar and convex for 3-connected graphs)."""
    ok, emb = nx.check_planarity(g)
    seen = set()
    best: list = []
    for u, v in emb.edges():
        if (u, v) in seen:
            continue
        face = emb.traverse_face(u, v, mark_half_edges=seen)
        if len(face) > len(best) and len(set(face)) == len(face):
            best = face
    nodes = list(g.nodes)
    k = len(best)
    fixed = {v: (math.cos(2 * math.pi * t / k + math.pi / 2), math.sin(2 * math.pi * t / k + math.pi / 2))
             for t, v in enumerate(best)}
    free = [v for v in nodes if v not in fixed]
    pos = dict(fixed)
    if free:
        fi = {v: t for t, v in enumerate(free)}
        A = np.zeros((len(free), len(free)))
        B = np.zeros((len(free), 2))
        for v in free:
            r = fi[v]
            for w in g[v]:
                A[r, r] += 1
                if w in fi:
                    A[r, fi[w]] -= 1
                else:
                    B[r] += fixed[w]
        X = np.linalg.solve(A, B)
        for v in free:
            pos[v] = tuple(X[fi[v]])
    return pos


def _refined_planar(g: nx.Graph, pairs: np.ndarray, p0: dict, seed: int = 0) -> dict:
    """A drawing without crossings (networkx's straight-line planar drawing, or a
    Tutte drawing whose vertices may coincide), then force-directed steps that
    are taken only while they keep the drawing free of crossings."""
    nodes = list(g.nodes)
    idx = {v: t for t, v in enumerate(nodes)}
    lp = np.array([[idx[a], idx[b]] for a, b in pairs], dtype=int).reshape(-1, 2)
    X = np.array([p0[v] for v in nodes], dtype=float)
    X = (X - X.mean(axis=0)) / (np.ptp(X, axis=0).max() or 1.0) * math.sqrt(len(nodes))
    rng = np.random.default_rng(seed)
    for _ in range(20):  # pull apart coincident vertices without creating crossings
        Y = X + rng.normal(scale=0.02, size=X.shape)
        if not _count_crossings(Y, lp):
            X = Y
            break
    temp = 0.5
    for _ in range(200):
        diff = X[:, None, :] - X[None, :, :]
        d = np.hypot(diff[..., 0], diff[..., 1]) + 1e-9
        np.fill_diagonal(d, np.inf)
        disp = (diff / (d * d)[..., None]).sum(axis=1)  # repulsion k^2/d with k = 1
        ed = X[lp[:, 0]] - X[lp[:, 1]]
        el = np.hypot(ed[:, 0], ed[:, 1])[:, None]
        f = ed * el  # attraction d^2/k
        np.add.at(disp, lp[:, 0], -f)
        np.add.at(disp, lp[:, 1], f)
        norm = np.hypot(disp[:, 0], disp[:, 1])[:, None] + 1e-9
        step = disp / norm * np.minimum(norm, temp)
        Y = X + step
        for _ in range(5):
            bad = _crossing_mask(Y, lp)
            if not bad.any():
                X = Y
                break
            # vertices of edges that would cross stay where they are; the rest move
            Y[np.unique(lp[bad].ravel())] = X[np.unique(lp[bad].ravel())]
        temp *= 0.98
    return {v: tuple(X[idx[v]]) for v in nodes}


def _count_crossings(X: np.ndarray, lp: np.ndarray) -> int:
    """Proper crossings among segments X[a]-X[b] for index pairs lp (segments
    sharing an endpoint never count)."""
    if len(lp) < 2:
        return 0
    return int(np.triu(_cross_matrix(X, lp), 1).sum())


def _close_crossings(X: np.ndarray, lp: np.ndarray, tol: float = 0.15) -> int:
    """Pairs of crossing points (of straight edges) closer than tol."""
    if len(lp) < 2:
        return 0
    ii, jj = np.nonzero(np.triu(_cross_matrix(X, lp), 1))
    if len(ii) < 2:
        return 0
    P, R = X[lp[ii, 0]], X[lp[ii, 1]] - X[lp[ii, 0]]
    Q, S = X[lp[jj, 0]], X[lp[jj, 1]] - X[lp[jj, 0]]
    den = R[:, 0] * S[:, 1] - R[:, 1] * S[:, 0]
    t = ((Q - P)[:, 0] * S[:, 1] - (Q - P)[:, 1] * S[:, 0]) / den
    pts = P + t[:, None] * R
    d = np.hypot(*(pts[:, None, :] - pts[None, :, :]).transpose(2, 0, 1))
    return int(np.triu(d < tol, 1).sum())


def _crossing_mask(X: np.ndarray, lp: np.ndarray) -> np.ndarray:
    """Which segments cross some other segment."""
    if len(lp) < 2:
        return np.zeros(len(lp), dtype=bool)
    return _cross_matrix(X, lp).any(axis=1)


def _cross_matrix(X: np.ndarray, lp: np.ndarray) -> np.ndarray:
    P, Q = X[lp[:, 0]], X[lp[:, 1]]

    def orient(a, b, c):
        return np.sign((b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1])
                       - (b[..., 1] - a[..., 1]) * (c[..., 0] - a[..., 0]))

    A, B = P[:, None, :], Q[:, None, :]
    C, D = P[None, :, :], Q[None, :, :]
    o1, o2 = orient(A, B, C), orient(A, B, D)
    o3, o4 = orient(C, D, A), orient(C, D, B)
    cross = (o1 * o2 < 0) & (o3 * o4 < 0)
    shared = ((lp[:, None, 0] == lp[None, :, 0]) | (lp[:, None, 0] == lp[None, :, 1])
              | (lp[:, None, 1] == lp[None, :, 0]) | (lp[:, None, 1] == lp[None, :, 1]))
    cross &= ~shared
    return cross


def _simple_pairs_from_curves(L: Layout) -> np.ndarray:
    out = set()
    pos = L.pos
    index = {p: i for i, p in enumerate(pos)}
    for c in L.curves:
        a, b = index.get(c[0]), index.get(c[3])
        if a is not None and b is not None and a != b:
            out.add((min(a, b), max(a, b)))
    return np.array(sorted(out), dtype=int).reshape(-1, 2)


def _median_edge(graph: Graph, pos: Sequence[Point]) -> float:
    lens = [math.dist(pos[i], pos[j]) for i, j in graph.ends if i != j]
    return float(np.median(lens)) if lens else 1.0


# --------------------------------------------------------- curves of edges
def edge_curves(graph: Graph, pos: Sequence[Point], *, spread: float = 0.42,
                loop_size: float = 0.7) -> list[Cubic]:
    """One cubic per edge: straight for a single edge, symmetric arcs for the
    edges of a multiple edge, teardrops for loops, put in the freest direction
    at their vertex."""
    unit = _median_edge(graph, pos)
    curves: list[Cubic | None] = [None] * graph.num_edges
    groups: dict[tuple[int, int], list[int]] = {}
    loops: dict[int, list[int]] = {}
    for k, (i, j) in enumerate(graph.ends):
        if i == j:
            loops.setdefault(i, []).append(k)
        else:
            groups.setdefault((min(i, j), max(i, j)), []).append(k)
    for (a, b), ks in groups.items():
        pa, pb = pos[a], pos[b]
        dx, dy = pb[0] - pa[0], pb[1] - pa[1]
        L = math.hypot(dx, dy) or 1.0
        nx_, ny_ = -dy / L, dx / L
        m = len(ks)
        for t, k in enumerate(ks):
            h = (t - (m - 1) / 2) * spread * L
            cx, cy = (pa[0] + pb[0]) / 2 + h * nx_, (pa[1] + pb[1]) / 2 + h * ny_
            i, j = graph.ends[k]
            p, q = pos[i], pos[j]
            # the quadratic arc through control point (cx, cy), as a cubic
            curves[k] = (p, (p[0] + 2 / 3 * (cx - p[0]), p[1] + 2 / 3 * (cy - p[1])),
                         (q[0] + 2 / 3 * (cx - q[0]), q[1] + 2 / 3 * (cy - q[1])), q)
    for v, ks in loops.items():
        angles = []
        for k in graph.incident[v]:
            c = curves[k]
            if c is None:
                continue
            tx, ty = (c[1][0] - c[0][0], c[1][1] - c[0][1]) if graph.ends[k][0] == v else \
                (c[2][0] - c[3][0], c[2][1] - c[3][1])
            angles.append(math.atan2(ty, tx))
        dirs = _spread_in_gap(angles, len(ks))
        width = 0.42 if len(ks) == 1 else max(0.18, min(0.42, _gap(angles) / (2.4 * len(ks))))
        p = pos[v]
        for t, (k, th) in enumerate(zip(ks, dirs)):
            d = loop_size * unit * (1 + 0.25 * (t % 2)) / math.cos(width)
            c1 = (p[0] + d * math.cos(th - width), p[1] + d * math.sin(th - width))
            c2 = (p[0] + d * math.cos(th + width), p[1] + d * math.sin(th + width))
            curves[k] = (p, c1, c2, p)
    return [c for c in curves]  # type: ignore[misc]


def _gap(angles: list[float]) -> float:
    if len(angles) < 1:
        return 2 * math.pi
    a = sorted(x % (2 * math.pi) for x in angles)
    gaps = [a[i + 1] - a[i] for i in range(len(a) - 1)] + [a[0] + 2 * math.pi - a[-1]]
    return max(gaps)


def _spread_in_gap(angles: list[float], count: int) -> list[float]:
    """``count`` directions spread evenly inside the largest angular gap."""
    if not angles:
        return [math.pi / 2 + 2 * math.pi * t / count for t in range(count)] if count > 1 else [-math.pi / 2]
    best, start = -1.0, 0.0
    for width, a in _gaps(angles):  # the first of the widest
        if width > best + 1e-9:
            best, start = width, a
    return [start + best * (t + 1) / (count + 1) for t in range(count)]


def _edge_angles(graph: Graph, L: Layout, v: int) -> list[float]:
    """The directions in which the edges leave v (a loop counts twice)."""
    angles = []
    for k in graph.incident[v]:
        c = L.curves[k]
        if graph.ends[k][0] == v:
            angles.append(math.atan2(c[1][1] - c[0][1], c[1][0] - c[0][0]))
        if graph.ends[k][1] == v:
            angles.append(math.atan2(c[2][1] - c[3][1], c[2][0] - c[3][0]))
    return angles


def _gaps(angles: list[float]) -> list[tuple[float, float]]:
    """The angular gaps between consecutive directions, as (width, start), in
    the order of their starts."""
    a = sorted(x % (2 * math.pi) for x in angles)
    return [((a[i + 1] if i + 1 < len(a) else a[0] + 2 * math.pi) - a[i], a[i]) for i in range(len(a))]


def label_candidates(graph: Graph, L: Layout, v: int) -> list[Point]:
    """Directions for v's name, best first: the middle of each angular gap
    between its edges (widest gap first), then the eight compass directions
    (up-right first) that do not point along an edge.  The first is
    ``L.label_dir[v]`` when that is set.

    >>> from braidlang.families import path_graph
    >>> P = path_graph(2)                  # 1 - 2 - 3, drawn left to right
    >>> [tuple(round(c, 2) + 0.0 for c in d) for d in label_candidates(P, layout(P), 1)][:3]
    [(0.0, -1.0), (0.0, 1.0), (0.71, -0.71)]
    """
    angles = _edge_angles(graph, L, v)
    out: list[Point] = []
    if L.label_dir and v < len(L.label_dir):
        out.append(L.label_dir[v])
    for width, start in sorted(_gaps(angles), key=lambda g: -g[0]):
        if width > 0.35:  # a gap too narrow for a name is no candidate
            th = start + width / 2
            out.append((math.cos(th), math.sin(th)))
    # y grows downwards: -45 degrees is up-right
    for deg in (-45, 45, -135, 135, 0, 180, -90, 90):
        th = math.radians(deg)
        if all(abs(math.remainder(th - x, 2 * math.pi)) > 0.3 for x in angles):
            out.append((math.cos(th), math.sin(th)))
    kept: list[Point] = []
    for d in out:  # without near-duplicates
        if all(d[0] * e[0] + d[1] * e[1] < 0.98 for e in kept):
            kept.append(d)
    return kept


def _label_dirs(graph: Graph, L: Layout) -> list[Point]:
    out = []
    for v in range(graph.num_vertices):
        angles = _edge_angles(graph, L, v)
        if not angles:
            th = -math.pi / 4
        else:
            # the widest gap; of gaps nearly as wide (a path, a grid), the one
            # nearest up-right, so that names do not go up or down by rounding
            gaps = _gaps(angles)
            widest = max(g for g, _ in gaps)
            mids = [st + g / 2 for g, st in gaps if g >= widest * 0.95]
            th = min(mids, key=lambda m: (abs(math.remainder(m + math.pi / 4, 2 * math.pi)), m))
        out.append((math.cos(th), math.sin(th)))
    return out


# ------------------------------------------------ subdivisions, subgraphs
def _subdivision_chains(graph: Graph) -> list[list[int]] | None:
    """For a subdivision of ``graph.parent``: per parent edge, the chain of edges
    here that it became (in order from its tail); None for anything else."""
    p = graph.parent
    if p is None or graph.origin is None or len(graph.origin) != graph.num_edges:
        return None
    if graph.vertices[:p.num_vertices] != p.vertices or graph.num_edges < p.num_edges:
        return None
    chains: list[list[int]] = [[] for _ in p.edges]
    for j, k in enumerate(graph.origin):
        if not 0 <= k < p.num_edges:
            return None
        chains[k].append(j)
    for k, ch in enumerate(chains):
        if not ch:
            return None
        e = [graph.edges[j] for j in ch]
        if e[0][0] != p.edges[k][0] or e[-1][1] != p.edges[k][1]:
            return None
        if any(e[t][1] != e[t + 1][0] for t in range(len(e) - 1)):
            return None
    return chains


def _is_subgraph_of_parent(graph: Graph) -> bool:
    p = graph.parent
    if p is None or graph.origin is None or len(graph.origin) != graph.num_edges:
        return False
    if not all(v in p for v in graph.vertices):
        return False
    return all(0 <= k < p.num_edges and p.edges[k] == graph.edges[j] for j, k in enumerate(graph.origin))


def _subdivision_layout(graph: Graph, chains: list[list[int]], seed: int) -> Layout:
    P = layout(graph.parent, seed=seed)  # type: ignore[arg-type]
    n0 = graph.parent.num_vertices  # type: ignore[union-attr]
    pos: list[Point | None] = list(P.pos) + [None] * (graph.num_vertices - n0)
    original = list(P.original) + [False] * (graph.num_vertices - n0)
    curves: list[Cubic | None] = [None] * graph.num_edges
    for k, ch in enumerate(chains):
        pieces = bezier_pieces(P.curves[k], len(ch))
        for j, c in zip(ch, pieces):
            curves[j] = c
            pos[graph.ends[j][1]] = c[3] if pos[graph.ends[j][1]] is None else pos[graph.ends[j][1]]
    L = Layout([p if p is not None else (0.0, 0.0) for p in pos], curves, original,  # type: ignore[arg-type]
               unit=P.unit)
    L.label_dir = _label_dirs(graph, L)
    return L


def _subgraph_layout(graph: Graph, seed: int) -> Layout:
    P = layout(graph.parent, seed=seed)  # type: ignore[arg-type]
    p = graph.parent
    idx = [p.index(v) for v in graph.vertices]  # type: ignore[union-attr]
    L = Layout([P.pos[i] for i in idx], [P.curves[k] for k in graph.origin],  # type: ignore[union-attr]
               [P.original[i] for i in idx], unit=P.unit)
    L.label_dir = [P.label_dir[i] for i in idx]
    return L

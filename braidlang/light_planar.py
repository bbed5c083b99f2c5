"""Light planar graphs and the construction of ``lem:ChooseEdge`` (paper 4.2).

A connected graph G is *light* if every cycle C has an edge h of C such that
no cycle of ``G - Nbhd(h)`` meets C; *light planar* if it is also planar.
``lem:ChooseEdge`` builds such a graph from a spanning tree by adding edges
h_1, ..., h_m so that, in the current graph G_i, h_i lies on a cycle C that
meets no cycle of ``G_i - Nbhd(h_i)`` and all cycles of ``G_i - Nbhd(h_i)``
lie in one connected component of it (an edge h_i satisfying both is called
*admissible* here).  ``pro:2pointGroupsUnordered`` then promises a
presentation of ``B_2(G)`` with commutator relators.  Its count
beta_1 + sum (deg v - 1)(deg v - 2)/2 of generators is wrong as soon as a
cycle-closing edge ends at a vertex of degree >= 2 (theta_3: 4 vs
``B_2 = F_3``); its proof gives the tree's swaps plus one stable letter per
component of ``G_i - Nbhd(h_i)`` (:func:`induction_generators`), which is what
the engine produces.

Two reformulations make the tests cheap.  The vertices of ``H = G - Nbhd(h)``
that lie on a cycle of H are the set ``K(h)``: endpoints of loops and of
non-bridge edges of H (parallel edges are never bridges).  A cycle through
h = (r, w) that avoids ``K(h)`` exists iff r and w are joined in ``G - h``
minus ``K(h)`` (a shortest such path is simple).

>>> from braidlang.families import complete_graph, wheel
>>> is_light(complete_graph(4)), is_light(complete_graph(5)), is_light_planar(wheel(4))
(True, False, False)
>>> H = choose_edge_order(complete_graph(4))
>>> [s.kind for s in H.steps]
['segment', 'stretch_hanging_edge', 'add_hanging_edge', 'close_cycle', 'close_cycle', 'close_cycle']
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from itertools import combinations
from typing import Sequence

import networkx as nx

from .graph import Graph

#: is_light enumerates cycles, at most 2^beta_1 - 1 of them; above this Betti
#: number it refuses rather than run for minutes.
MAX_BETTI_FOR_CYCLES = 16


class LightnessError(ValueError):
    """A graph too big (or not connected) for the exact tests of this module."""


# ---------------------------------------------------------------- basics
def _bridges(nv: int, ends: Sequence[tuple[int, int]], edges: Sequence[int],
             alive: Sequence[bool] | None = None) -> set[int]:
    """Bridges among ``edges`` (indices into ``ends``) on the vertices with
    ``alive[v]``; iterative Tarjan lowpoint by edge id, so parallel edges are
    correctly non-bridges."""
    adj: list[list[tuple[int, int]]] = [[] for _ in range(nv)]
    for k in edges:
        a, b = ends[k]
        if alive is not None and not (alive[a] and alive[b]):
            continue
        if a == b:
            continue
        adj[a].append((b, k))
        adj[b].append((a, k))
    disc = [-1] * nv
    low = [0] * nv
    out: set[int] = set()
    t = 0
    for s in range(nv):
        if disc[s] >= 0 or not adj[s]:
            continue
        disc[s] = low[s] = t
        t += 1
        stack = [(s, -1, iter(adj[s]))]
        while stack:
            v, pe, it = stack[-1]
            for w, k in it:
                if k == pe:
                    continue
                if disc[w] < 0:
                    disc[w] = low[w] = t
                    t += 1
                    stack.append((w, k, iter(adj[w])))
                    break
                low[v] = min(low[v], disc[w])
            else:
                stack.pop()
                if stack:
                    p = stack[-1][0]
                    low[p] = min(low[p], low[v])
                    if low[v] > disc[p]:
                        out.add(pe)
    return out


def _on_cycles(nv: int, ends, edges, alive) -> set[int]:
    """Vertices (with ``alive``) lying on some cycle made of ``edges``."""
    br = _bridges(nv, ends, edges, alive)
    K: set[int] = set()
    for k in edges:
        a, b = ends[k]
        if alive[a] and alive[b] and k not in br:
            K.add(a)
            K.add(b)
    return K


def _avoid_set(G: Graph, edges: Sequence[int], h: int) -> tuple[set[int], list[bool]]:
    """``K(h)`` of the graph made of ``edges``, and the alive-mask of ``G - Nbhd(h)``."""
    r, w = G.ends[h]
    alive = [True] * G.num_vertices
    alive[r] = alive[w] = False
    return _on_cycles(G.num_vertices, G.ends, edges, alive), alive


def _joined(G: Graph, edges: Sequence[int], a: int, b: int, blocked: set[int], skip: int) -> bool:
    """Whether a and b are joined by ``edges`` minus ``skip`` avoiding ``blocked``."""
    if a == b:
        return True
    adj: dict[int, list[int]] = {}
    for k in edges:
        if k == skip:
            continue
        x, y = G.ends[k]
        if x in blocked or y in blocked:
            continue
        adj.setdefault(x, []).append(y)
        adj.setdefault(y, []).append(x)
    seen = {a}
    q = deque([a])
    while q:
        x = q.popleft()
        for y in adj.get(x, ()):
            if y == b:
                return True
            if y not in seen:
                seen.add(y)
                q.append(y)
    return False


def _components_of(G: Graph, edges: Sequence[int], alive: Sequence[bool]) -> dict[int, int]:
    """Component label of each alive vertex in the graph made of ``edges``."""
    parent = {v: v for v in range(G.num_vertices) if alive[v]}

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for k in edges:
        a, b = G.ends[k]
        if alive[a] and alive[b]:
            parent[find(a)] = find(b)
    return {v: find(v) for v in parent}


def is_admissible(G: Graph, h: int, edges: Sequence[int] | None = None) -> bool:
    """Whether adding h last (to the graph made of ``edges``, default all of G;
    h must be among them) is a step of ``lem:ChooseEdge``: h lies on a cycle C
    meeting no cycle of ``G - Nbhd(h)``, and the cycles of ``G - Nbhd(h)`` lie in
    one connected component of it.

    >>> from braidlang.families import complete_graph
    >>> is_admissible(complete_graph(4), 0), is_admissible(complete_graph(5), 0)
    (True, False)
    """
    es = list(range(G.num_edges)) if edges is None else list(edges)
    r, w = G.ends[h]
    K, alive = _avoid_set(G, es, h)
    if r != w and not _joined(G, es, r, w, K, h):
        return False  # h is a bridge, or every cycle through h meets K(h)
    if len(K) > 1:
        comp = _components_of(G, es, alive)
        if len({comp[v] for v in K}) > 1:
            return False
    return True


def cycles(G: Graph) -> list[tuple[list[int], list[int]]]:
    """The cycles of G as (vertex indices in order, edge indices in order):
    loops, pairs of parallel edges, and the simple cycles of length >= 3 (one
    for each choice among parallel edges).

    >>> from braidlang.families import theta
    >>> len(cycles(theta(3)))
    3
    """
    if G.betti_number() > MAX_BETTI_FOR_CYCLES:
        raise LightnessError(f"the graph has first Betti number {G.betti_number()}: enumerating its "
                             f"cycles is refused above {MAX_BETTI_FOR_CYCLES}")
    out: list[tuple[list[int], list[int]]] = []
    between: dict[frozenset, list[int]] = {}
    for k, (a, b) in enumerate(G.ends):
        if a == b:
            out.append(([a], [k]))
        else:
            between.setdefault(frozenset((a, b)), []).append(k)
    for (pair, ks) in between.items():
        a, b = sorted(pair)
        for k1, k2 in combinations(ks, 2):
            out.append(([a, b], [k1, k2]))
    simple = nx.Graph()
    simple.add_nodes_from(range(G.num_vertices))
    simple.add_edges_from(tuple(p) for p in between)
    for cyc in nx.simple_cycles(simple):
        if len(cyc) < 3:
            continue
        choices = [between[frozenset((cyc[i], cyc[(i + 1) % len(cyc)]))] for i in range(len(cyc))]
        stack: list[list[int]] = [[]]
        for ch in choices:
            stack = [s + [k] for s in stack for k in ch]
        for es in stack:
            out.append((list(cyc), es))
    return out


def is_light(G: Graph) -> bool:
    """Whether every cycle C of G has an edge h of C such that no cycle of
    ``G - Nbhd(h)`` meets C (planarity is not checked: see :func:`is_light_planar`).
    Exact, by enumerating cycles; refuses (``LightnessError``) above first Betti
    number ``MAX_BETTI_FOR_CYCLES``.

    >>> from braidlang.families import theta, wheel
    >>> is_light(theta(3).smallest_subdivision(2)), is_light(wheel(4))
    (True, False)
    """
    return not non_light_cycles(G, first_only=True)


def non_light_cycles(G: Graph, first_only: bool = False) -> list[tuple[list[int], list[int]]]:
    """The cycles (as in :func:`cycles`) that have no edge h as in the definition."""
    K_of: dict[int, set[int]] = {}
    bad = []
    for vs, es in cycles(G):
        cv = set(vs)
        ok = False
        for h in es:
            if h not in K_of:
                K_of[h] = _avoid_set(G, range(G.num_edges), h)[0]
            if not (K_of[h] & cv):
                ok = True
                break
        if not ok:
            bad.append((vs, es))
            if first_only:
                break
    return bad


def is_light_planar(G: Graph) -> bool:
    """Connected, planar and light (the paper's definition).

    >>> from braidlang.families import complete_bipartite_graph, cycle
    >>> is_light_planar(cycle(5)), is_light_planar(complete_bipartite_graph(3, 3))
    (True, False)
    """
    return G.is_connected() and G.is_planar() and is_light(G)


# ------------------------------------------------------ the construction
def edge_order(G: Graph, max_states: int = 200_000) -> list[int] | None:
    """Edges h_1, ..., h_m of G (indices) whose removal leaves a spanning tree
    and such that each h_i is admissible in ``tree + h_1 + ... + h_i``
    (``lem:ChooseEdge``), or None if there is none.  Searched backwards: remove
    an admissible edge, recurse, memoizing failures on the edge set.

    >>> from braidlang.families import theta
    >>> edge_order(theta(3).smallest_subdivision(2))
    [2, 4]
    """
    if not G.is_connected():
        raise LightnessError("the construction of lem:ChooseEdge needs a connected graph")
    failed: set[frozenset] = set()
    budget = [max_states]

    def solve(es: frozenset, betti: int) -> list[int] | None:
        if betti == 0:
            return []
        if es in failed:
            return None
        budget[0] -= 1
        if budget[0] < 0:
            raise LightnessError(f"the search for an order of lem:ChooseEdge visited more than "
                                 f"{max_states} edge sets")
        ordered = sorted(es)
        for h in reversed(ordered):  # prefer removing late edges: keeps a tree of early ones
            if is_admissible(G, h, ordered):
                rest = solve(es - {h}, betti - 1)
                if rest is not None:
                    return rest + [h]
        failed.add(es)
        return None

    return solve(frozenset(range(G.num_edges)), G.betti_number())


@dataclass
class BuiltGraph:
    """The result of :func:`build_as_in_choose_edge`: ``graph`` carries the steps;
    ``edge_map[j] = (k, same_direction)`` says that its edge j is edge k of the
    original graph, with the same or reversed direction; ``order`` lists the
    cycle-closing edges h_1..h_m as original indices."""

    graph: Graph
    edge_map: list[tuple[int, bool]]
    order: list[int]
    tree: list[int] = field(default_factory=list)


def build_as_in_choose_edge(G: Graph) -> BuiltGraph | None:
    """G rebuilt by steps as in ``lem:ChooseEdge`` (see :func:`choose_edge_order`),
    with the edge correspondence, or None."""
    if G.num_edges == 0:
        raise LightnessError("a graph without edges is not built from a segment")
    hs = edge_order(G)
    if hs is None:
        return None
    hset = set(hs)
    tree = [k for k in range(G.num_edges) if k not in hset]
    # grow the tree breadth-first from vertex 0 (lowest edge first)
    adj: list[list[int]] = [[] for _ in range(G.num_vertices)]
    for k in tree:
        a, b = G.ends[k]
        adj[a].append(k)
        adj[b].append(k)
    root = 0
    seen = {root}
    q = deque([root])
    grow: list[tuple[int, int, int]] = []  # (edge, parent, child)
    while q:
        v = q.popleft()
        for k in sorted(adj[v]):
            c = G.other_end(k, v)
            if c not in seen:
                seen.add(c)
                grow.append((k, v, c))
                q.append(c)
    names = G.vertices
    edge_map: list[tuple[int, bool]] = []
    if grow:
        k, p, c = grow[0]
        H = Graph.segment(names[p], names[c])
        edge_map.append((k, G.ends[k] == (p, c)))
        for k, p, c in grow[1:]:
            if H.degree(names[p]) == 1:
                H = H.stretch_hanging_edge(names[p], names[c])
            else:
                H = H.add_hanging_edge(names[p], names[c])
            edge_map.append((k, G.ends[k] == (p, c)))
    else:  # one vertex with loops
        H = Graph.segment(names[root])
    for h in hs:
        a, b = G.ends[h]
        H = H.close_cycle(names[a], names[b])
        edge_map.append((h, True))
    return BuiltGraph(H, edge_map, list(hs), [k for k, _, _ in grow])


def choose_edge_order(G: Graph) -> Graph | None:
    """G rebuilt by the steps of ``lem:ChooseEdge``: a spanning tree grown from a
    segment by ``add_hanging_edge`` / ``stretch_hanging_edge`` (breadth first
    from G's first vertex), then ``close_cycle`` for each h_i in order; None when
    no order exists.  Vertex names are kept (their order is the order of
    growth); tree edges point away from the root, cycle-closing edges keep
    G's direction.  The edge correspondence is
    ``build_as_in_choose_edge(G).edge_map``.

    >>> from braidlang.families import complete_bipartite_graph, cycle
    >>> choose_edge_order(complete_bipartite_graph(3, 3)) is None
    True
    >>> print(choose_edge_order(cycle(4)).describe())
    segment 1 - 2
    stretch hanging edge 2 - 3
    stretch hanging edge 3 - 4
    close cycle 4 - 1
    """
    b = build_as_in_choose_edge(G)
    return None if b is None else b.graph


def is_buildable(G: Graph) -> bool:
    """Whether G can be constructed as in ``lem:ChooseEdge``.  Not invariant
    under subdivision: ``K_4`` is buildable, ``K_4`` with every edge halved is
    not (each edge h of a subdivided triangle leaves the opposite triangle in
    ``G - Nbhd(h)``); compare :func:`smoothed`.  A disconnected graph is not
    (the construction starts from a spanning tree).

    >>> from braidlang.families import complete_graph
    >>> is_buildable(complete_graph(4)), is_buildable(complete_graph(4).subdivide(2))
    (True, False)
    """
    if not G.is_connected():
        return False
    return G.num_edges == 0 or edge_order(G) is not None


def smoothed(G: Graph) -> Graph:
    """G with every vertex of degree 2 (not a loop's) dissolved into one edge,
    the coarsest graph homeomorphic to G (it may get loops and multiple edges;
    a cycle becomes one vertex with a loop).  Names of the kept vertices stay.

    >>> from braidlang.families import complete_graph, cycle
    >>> smoothed(complete_graph(4).subdivide(2)).edges == complete_graph(4).edges
    True
    >>> smoothed(cycle(5)).edges
    (('5', '5'),)
    """
    verts = list(G.vertices)
    edges = [list(e) for e in G.edges]
    while True:
        inc: dict[str, list[int]] = {v: [] for v in verts}
        for k, (a, b) in enumerate(edges):
            inc[a].append(k)
            inc[b].append(k)
        v = next((x for x in verts if len(inc[x]) == 2 and inc[x][0] != inc[x][1]), None)
        if v is None:
            break
        k1, k2 = inc[v]
        a = edges[k1][0] if edges[k1][1] == v else edges[k1][1]
        b = edges[k2][1] if edges[k2][0] == v else edges[k2][0]
        if edges[k1][1] != v:  # keep the direction of the first edge when we can
            a, b = b, a
        edges = [e for k, e in enumerate(edges) if k not in (k1, k2)] + [[a, b]]
        verts.remove(v)
    return Graph.from_edges(verts, [tuple(e) for e in edges])


def is_buildable_up_to_subdivision(G: Graph) -> bool:
    """Whether :func:`smoothed` G is buildable (B_2 does not see subdivision)."""
    return is_buildable(smoothed(G))


# ----------------------------------------------------- the 2-point check
def predicted_generators(G: Graph) -> int:
    """``pro:2pointGroupsUnordered``'s count beta_1(G) + sum (deg v - 1)(deg v - 2)/2.

    >>> from braidlang.families import star
    >>> predicted_generators(star(4))
    3
    """
    return G.betti_number() + sum((d - 1) * (d - 2) // 2 for d in G.degrees().values() if d >= 3)


def induction_generators(built: BuiltGraph, G: Graph) -> int:
    """The number of generators the induction of ``pro:2pointGroupsUnordered``
    actually produces: the tree's swaps sum (deg_T v - 1)(deg_T v - 2)/2, plus,
    for each h_i, one stable letter per component of ``G_i - Nbhd(h_i)``
    (``pro:CreateCyclesUnordered``).  The proposition counts one per h_i and
    final degrees, which differs when an endpoint of h_i already had degree >= 2.
    """
    deg = [0] * G.num_vertices
    for k in built.tree:
        a, b = G.ends[k]
        deg[a] += 1
        deg[b] += 1
    total = sum((d - 1) * (d - 2) // 2 for d in deg if d >= 3)
    es = list(built.tree)
    for h in built.order:
        es.append(h)
        r, w = G.ends[h]
        alive = [True] * G.num_vertices
        alive[r] = alive[w] = False
        total += len(set(_components_of(G, es, alive).values()))
    return total


@dataclass
class TwoPointCheck:
    """What :func:`two_point_check` found."""

    built: bool
    generators: int = 0
    predicted: int = 0              # pro:2pointGroupsUnordered's formula
    induction: int = 0              # the count its proof gives (see induction_generators)
    rank_h1: int = 0
    relators_raw: int = 0
    commutators_raw: bool = False
    relators_simplified: int = 0
    generators_simplified: int = 0
    commutators_simplified: bool = False
    # the raw relators made commutators by Tietze moves (commutator_tietze), when
    # the raw ones are not (a graph given with steps not as in lem:ChooseEdge)
    commutators_tietze: bool = False
    # every relator of commutator_presentation is [X, Y] with X and Y moving the
    # robots along vertex-disjoint cycles (their images in H_1(G)); None: no such presentation
    disjoint_cycles: bool | None = None
    commutator_presentation: object = None   # raw, Tietze-made or simplified: the first all-commutator one
    swaps: int = 0                  # generators whose loop has image 0 in H_1(G) (triod swaps)
    cycle_runs: int = 0             # generators whose loop has image +-1 along one cycle of G
    other: int = 0
    presentation: object = None
    notes: list[str] = field(default_factory=list)

    @property
    def commutator_relators(self) -> bool:
        return self.commutators_raw or self.commutators_tietze or self.commutators_simplified

    def __str__(self) -> str:
        notes = "".join(f"; {x}" for x in self.notes)
        if not self.built:
            return "not constructible as in lem:ChooseEdge" + notes
        return (f"B_2: {self.generators} generators ({self.swaps} triod swaps, {self.cycle_runs} "
                f"cycle runs, {self.other} other), formula of pro:2pointGroupsUnordered "
                f"{self.predicted}, induction count {self.induction}, rank H_1 {self.rank_h1}; "
                f"{self.relators_raw} relators, all commutators: {self.commutators_raw}"
                f"{' (after Tietze moves: True)' if self.commutators_tietze else ''}; simplified "
                f"{self.generators_simplified} generators, {self.relators_simplified} relators, all "
                f"commutators: {self.commutators_simplified}; commutators of motions along disjoint "
                f"cycles: {self.disjoint_cycles}{notes}")


def two_point_check(G: Graph) -> TwoPointCheck:
    """Rebuild G as in ``lem:ChooseEdge`` (unless it already has construction
    steps) and compare the engine's ``B_2`` with ``pro:2pointGroupsUnordered``.
    A graph with loops or multiple edges is checked on its subdivision without
    them, where ``B_2`` is computed (rebuilt as in ``lem:ChooseEdge`` there; see
    ``notes``).  Raw relators that are not commutator words get one more try,
    :func:`braidlang.conjecture.commutator_tietze`; ``disjoint_cycles`` checks
    the corollary's "commutators of motions along disjoint cycles" on the
    generators' loops.  Generators are classed as swaps or cycle runs by their
    loops' images in H_1(G).

    >>> from braidlang.graph import Graph
    >>> G = Graph.segment("a", "v", "b").add_hanging_edge("v", "c").close_cycle("a", "b")
    >>> c = two_point_check(G)
    >>> c.generators, c.predicted, c.swaps, c.cycle_runs, c.commutator_relators, c.disjoint_cycles
    (2, 2, 1, 1, True, True)
    """
    from .conjecture import all_commutators, commutator_tietze
    from .groups import braid_group

    own = _built_from_steps(G) if G.steps and G.steps[0].kind != "from_edges" else None
    if own is not None:
        H = G
    else:
        built = build_as_in_choose_edge(G)
        if built is None:
            return TwoPointCheck(False)
        H = built.graph
    notes: list[str] = []
    if not H.is_sufficiently_subdivided(2):
        # B_2 = pi_1 UD of a subdivision without loops and multiple edges (the
        # proof's "we may assume"); the engine computes there, so the proposition's
        # induction must run there too, along an order of lem:ChooseEdge of it
        sub = build_as_in_choose_edge(H.smallest_subdivision(2))
        if sub is None:
            return TwoPointCheck(False, notes=[
                "G is, but its subdivision without loops and multiple edges (where B_2 is "
                "computed) is not"])
        notes.append(f"checked on the subdivision without loops and multiple edges "
                     f"({sub.graph.num_vertices} vertices), where B_2 is computed")
        H = sub.graph
    P = braid_group(H, 2, discrete=False)
    S = P.simplified()
    T = None if all_commutators(P) else commutator_tietze(P)
    kinds = [_generator_kind(P, i) for i in range(P.num_generators)]
    swaps, runs = kinds.count("swap"), kinds.count("cycle run")
    inv = S.abelian_invariants()
    hb = _built_from_steps(H)
    C = next((Q for Q in (P, T, S) if Q is not None and all_commutators(Q)), None)
    disjoint = None
    if C is not None and all(C.motion(i) is not None for i in range(C.num_generators)):
        chains = [_net_chain(C, i) for i in range(C.num_generators)]  # once, for every relator
        disjoint = all(_disjoint_cycles_commutator(C, r, chains) for r in C.relators)
    return TwoPointCheck(
        built=True, generators=P.num_generators, predicted=predicted_generators(H),
        induction=induction_generators(hb, H), rank_h1=sum(1 for x in inv if x == 0),
        relators_raw=P.num_relators, commutators_raw=all_commutators(P),
        relators_simplified=S.num_relators, generators_simplified=S.num_generators,
        commutators_simplified=all_commutators(S), commutators_tietze=T is not None,
        disjoint_cycles=disjoint, commutator_presentation=C, swaps=swaps, cycle_runs=runs,
        other=len(kinds) - swaps - runs, presentation=S, notes=notes)


def _net_chain(P, i: int) -> dict[int, int]:
    """The image in H_1(G) of generator i's loop: the net number of times the
    robots (together) run along each edge."""
    c: dict[int, int] = {}
    for x in P.motion(i).word:
        c[abs(x) - 1] = c.get(abs(x) - 1, 0) + (1 if x > 0 else -1)
    return {k: m for k, m in c.items() if m}


def _generator_kind(P, i: int) -> str:
    """What generator i's loop does, read off the loop (not its description):
    ``"swap"`` (image 0 in H_1(G): the robots' net motion runs along no cycle,
    as for the proposition's triod swaps), ``"cycle run"`` (image +-1 along one
    cycle of G) or ``"other"``."""
    m = P.motion(i)
    if m is None:
        return "other"
    c = _net_chain(P, i)
    if not c:  # local exchanges at vertices (a loop of B_2 of a tree, in the end)
        return "swap"
    if any(abs(x) != 1 for x in c.values()):
        return "other"
    ends = P.graph.ends
    deg: dict[int, int] = {}
    for k in c:
        for v in ends[k]:
            deg[v] = deg.get(v, 0) + 1
    if any(d != 2 for d in deg.values()):
        return "other"
    # 2-regular: one cycle iff connected
    M = nx.MultiGraph()
    M.add_edges_from(ends[k] for k in c)
    return "cycle run" if nx.is_connected(M) else "other"


def _disjoint_cycles_commutator(P, relator, chains: list[dict[int, int]] | None = None) -> bool:
    """Whether ``relator`` (a word of P) is, up to cyclic permutation, a
    commutator [X, Y] (a Wicks form ``A B C A^-1 B^-1 C^-1`` read as
    [AB, CA^-1], or [A, B], [B, C], [A, C] when the third part is empty) whose
    loops X and Y move the robots along vertex-disjoint nonzero cycles: the net
    edge counts of both robots' paths, their images in H_1(G) (``chains``:
    each generator's, :func:`_net_chain`; computed when not given)."""
    from .words import cyclic_reduce, free_reduce

    g = P.graph
    if chains is None:
        chains = [_net_chain(P, i) for i in range(P.num_generators)]

    def support(word) -> set[int]:
        c: dict[int, int] = {}
        for x in word:
            for k, m in chains[abs(x) - 1].items():
                c[k] = c.get(k, 0) + (m if x > 0 else -m)
        return {v for k, m in c.items() if m for v in g.ends[k]}

    def inv(X):
        return [-x for x in reversed(X)]

    w = list(cyclic_reduce(free_reduce(list(relator.letters))))
    L, half = len(w), len(w) // 2
    for r in range(L):
        v = w[r:] + w[:r]
        first, second = v[:half], v[half:]
        for a in range(half + 1):
            for b in range(half - a + 1):
                A, B, C = first[:a], first[a:a + b], first[a + b:]
                if second != inv(A) + inv(B) + inv(C):
                    continue
                pairs = [(A + B, C + inv(A))]
                pairs += [p for p, empty in (((A, B), C), ((B, C), A), ((A, C), B)) if not empty]
                for X, Y in pairs:
                    sx, sy = support(X), support(Y)
                    if sx and sy and not sx & sy:
                        return True
    return False


def _built_from_steps(H: Graph) -> BuiltGraph | None:
    """Read a graph's own steps: tree edges first, then the ``close_cycle`` edges,
    each of which must be admissible when it is added."""
    tree, hs = [], []
    k = 0
    for s in H.steps:
        if s.kind == "segment":
            n = max(len(s.args) - 1, 0)
            tree.extend(range(k, k + n))
            k += n
        elif s.kind in ("add_hanging_edge", "stretch_hanging_edge"):
            if hs:
                return None
            tree.append(k)
            k += 1
        elif s.kind == "close_cycle":
            hs.append(k)
            k += 1
        elif s.kind == "add_vertex":
            continue
        else:
            return None
    es = list(tree)
    for h in hs:
        es.append(h)
        if not is_admissible(H, h, es):
            return None
    return BuiltGraph(H, [(j, True) for j in range(H.num_edges)], hs, tree)

"""Graph braid groups as presentations with motions: ``braid_group(G, n)``.

``braid_group(G, n)`` is the topological group ``pi_1 UC(G, n)``, computed on
``G.smallest_subdivision(n)`` (MATH.md 2; for a graph built by construction
steps, the subdivision of the graph before the last step extended by the new
edges when that is sufficient, so that the engine's memo can be reused); the presentation's ``graph`` is
that subdivided copy, and its trace says so.  ``braid_group(G, n,
discrete=True)`` is exactly ``pi_1 UD(G, n)`` of the given graph.  Either way,
when the graph is sufficiently subdivided but has chains longer than MATH.md 2
needs, the engine runs on a shorter subdivision and the presentation is
carried back to the graph (:mod:`braidlang.subdivision_map`;
``reduce_subdivision=False`` switches this off).  ``method="kurlin"`` (the
default) runs the edge-by-edge engine (:mod:`braidlang.engine`);
``method="cube"`` the reference presentation (spanning tree + squares).

For a disconnected G, ``UD(G, n)`` has one component per distribution of the
robots over G's components: the component of ``base`` is computed when a base
configuration is given, otherwise the distribution that fills G's components
in order (each with as many robots as fit), and the trace says which.  In a
topological group the components are those of the subdivided graph, so a
component with an edge takes any number of robots and only an isolated vertex
is full with one: ``braid_group(G, 3)`` for a path and a theta puts all three
robots on the path, ``discrete=True`` two on the path's two vertices and one on
the theta.

>>> from braidlang.families import star
>>> B = braid_group(star(3), 2)
>>> B.num_generators, B.num_relators, B.abelian_invariants()
(1, 0, [0])
>>> B.generators[0].description
'the robots at 1 and v exchange places, passing at v [made as: two robots swap at v using edges 2, 1, 0]'
"""
from __future__ import annotations

import functools
import gc
from numbers import Integral
from typing import Iterable, Sequence

from .engine import Engine, Product, SplitSub, default_order, engine_for
from .graph import Graph, require_graph
from .homotopy import SHORT_LOOP, shortened
from .motion import Motion, normalize_config
from .narration import NarratedGenerator
from .presentation import Generator, Presentation
from .english import counted
from .progress import progress
from .subdivision_map import extended_subdivision, reduction
from .words import Word


class BraidGroupError(ValueError):
    """A braid group that cannot be computed as asked (empty space, bad input)."""


def _without_gc(f):
    """Run f with Python's cyclic garbage collector paused: the engine
    allocates millions of small tuples and lists but hardly any reference
    cycles, so the collector's generation scans are pure cost (20-30% of the
    engine's time: B_6(K_4) 0.36 -> 0.25 s CPU, same peak memory)."""
    @functools.wraps(f)
    def run(*args, **kwargs):
        was = gc.isenabled()
        gc.disable()
        try:
            return f(*args, **kwargs)
        finally:
            if was:
                gc.enable()
    return run


@_without_gc
def braid_group(graph: Graph, n: int, discrete: bool = False, method: str = "kurlin", *,
                base: Iterable | None = None, order: Sequence[int] | None = None,
                simplify_factors: bool = True, reduce_subdivision: bool = True) -> Presentation:
    """A presentation of ``B_n(G)`` whose generators are loops of robots.

    ``graph`` is a braidlang :class:`~braidlang.graph.Graph` (for a networkx
    graph g, ``Graph(g)``); ``n`` the number of robots.  ``discrete=False``
    (the default) gives the topological group ``pi_1 UC(G, n)``, computed on
    a sufficient subdivision when G needs one (then ``B.graph`` is that
    subdivision, where the generators' motions live); ``discrete=True`` gives
    ``pi_1 UD(G, n)`` of exactly the graph given.  ``method`` is ``"kurlin"``
    (the paper's engine) or ``"cube"`` (the reference: spanning tree and
    squares of the cube complex).  ``base`` is the base configuration (vertex
    names of ``B.graph``, or vertex indices), by default the engine's.

    ``order`` is the construction order the engine follows (edge indices of
    ``graph``, first to last; default :func:`braidlang.engine.default_order`);
    for a topological group it is lifted to the subdivision.
    ``simplify_factors`` Tietze-simplifies every subproblem before it is used
    in a bigger one (faster, same group; the top level is left as the
    propositions give it).
    ``reduce_subdivision`` (default True): when the graph computed on is
    sufficiently subdivided and has chains longer than ``n`` edges (at a leaf)
    or ``n + 1`` (elsewhere), the engine runs on the shorter subdivision and
    the result is carried back to the graph (:mod:`braidlang.subdivision_map`;
    the trace says so); False computes on the graph itself.  ``method="cube"``
    never reduces.

    >>> from braidlang.families import cycle
    >>> B = braid_group(cycle(2), 2)        # subdivided to a 3-cycle first
    >>> B.graph.num_vertices, B.abelian_invariants()
    (3, [0])
    >>> braid_group(cycle(2), 2, discrete=True).abelian_invariants()   # both vertices occupied
    []
    """
    n = _check_call(graph, n, discrete, "braid_group")
    if method == "cube":
        from .reference import braid_group_cube, cube_presentation
        H = _space_graph(graph, n, discrete)
        _check_fits(H, n, "UD")
        if base is None and not H.is_connected():
            base = _default_base(H, n)  # the engine's component, not the first n vertices'
        if base is not None:  # the component of the base, as the engine computes it
            _base_indices(H, base, n)
            return cube_presentation(H, n, base=base)
        return braid_group_cube(H, n)
    if method != "kurlin":
        raise BraidGroupError(f"unknown method {method!r}: use 'kurlin' or 'cube'")
    H, order, notes = _prepare(graph, n, discrete, order)
    ubase = _base_indices(H, base, n) if base is not None else None
    smap = reduction(H, n, order) if reduce_subdivision else None
    if smap is None:
        return _narrated(_engine_presentation(H, n, order, ubase, simplify_factors, notes))
    K = smap.small
    kbase = smap.psi_config(ubase) if ubase is not None else None
    P = _engine_presentation(K, n, _order_on(K, order), kbase, simplify_factors, notes)
    return _narrated(smap.carry(P, base=ubase))


class _Rewriter:
    """A loop at the base as a word in the generators, by walking it through
    the engine's top subproblem (ordered robots: robot i is robot i).  A
    class, not a closure, so that a presentation pickles (multiprocessing
    sends results between processes)."""

    __slots__ = ("top", "ordered")

    def __init__(self, top, ordered: bool):
        self.top, self.ordered = top, ordered

    def __call__(self, loop: Motion) -> Word:
        start = tuple(enumerate(loop.start_idx)) if self.ordered else tuple(loop.start_idx)
        w, _ = self.top.walk(start, loop.word)
        return Word(w)


def _check_call(graph, n, discrete, who: str) -> int:
    """The checks braid_group and pure_braid_group make of their arguments;
    the number of robots as a Python int."""
    require_graph(graph, who)
    n = _robots(n)
    # "yes" or "False" would be true: only a bool (or numpy's, or 0/1) says which
    if not isinstance(discrete, bool) and discrete not in (0, 1):
        raise TypeError(f"{who}: discrete must be True or False, not {discrete!r}")
    return n


def _narrated(P: Presentation) -> Presentation:
    """Each generator's description becomes what its loop does, in words
    (:mod:`braidlang.narration`), with the engine's reason in brackets;
    narrated lazily, when first read."""
    P._generators = [NarratedGenerator(g.name, g.motion, g.description) for g in P._generators]
    return P


def _order_on(K: Graph, order: Sequence[int] | None) -> list[int] | None:
    """An order of the parent's edges as an order of K's (by ``K.origin``)."""
    if order is None:
        return None
    rank = {f: i for i, f in enumerate(order)}
    return sorted(range(K.num_edges), key=lambda j: (rank[K.origin[j]], j))


def _engine_presentation(H: Graph, n: int, order, ubase, simplify_factors: bool,
                         notes: list[str]) -> Presentation:
    """The engine's presentation of pi_1 UD(H, n) at ``ubase`` (indices) or its own base."""
    E = engine_for(H, order) if simplify_factors else Engine(H, order, simplify_factors=False)
    with progress(f"B_{n}: engine subproblems") as E.bar:
        top = _top(E, n, ubase, notes)
    E.bar = None
    b0 = top.base
    conj: tuple[int, ...] = ()
    if ubase is not None and ubase != b0:
        conj = top.path(ubase)  # from the engine's base to the given one
    start = ubase if ubase is not None else b0
    gens = []
    inv = tuple(-x for x in reversed(conj))
    nf = E.__dict__.setdefault("normal_forms", {})  # shared with extensions below
    # the same, keyed by the identity of the engine's word (with the word kept,
    # so the id stays its own): an extended engine's top passes the old
    # generators' word objects on unchanged, and hashing ~100-letter tuples
    # was most of this loop in an incremental update
    nf_id = E.__dict__.setdefault("normal_forms_by_id", {})
    for i, (w, d) in enumerate(zip(top.gens, top.descs)):
        if conj:
            word = inv + tuple(w) + conj
        else:
            got = nf_id.get(id(w))
            if got is not None and got[0] is w and got[1] == start:
                gens.append(Generator(f"g{i + 1}", Motion.trusted(H, start, got[2]), d))
                continue
            word = w
        if len(word) > SHORT_LOOP:  # its normal form (shortened), memoized per start
            key = (start, word)
            if key not in nf:
                nf[key] = shortened(H, word)
            word = nf[key]
        word = tuple(word)
        if not conj:
            nf_id[id(w)] = (w, start, word)
        gens.append(Generator(f"g{i + 1}", Motion.trusted(H, start, word), d))

    trace = notes + _trace(E, top)
    P = Presentation(gens, top.rels, graph=H, robots=n, ordered=False,
                     base=[H.name(i) for i in start], rewriter=_Rewriter(top, False), trace=trace,
                     method="kurlin", notes={"engine": E, "subproblems": len(E.subs),
                                             "order": list(E.order)})
    return P


@_without_gc
def pure_braid_group(graph: Graph, n: int, discrete: bool = False, method: str = "kurlin", *,
                     base: Iterable | None = None, order: Sequence[int] | None = None,
                     simplify_factors: bool = True, reduce_subdivision: bool = True) -> Presentation:
    """A presentation of ``P_n(G) = pi_1 OC(G, n)`` (``pi_1 OD(G, n)`` when
    ``discrete``) whose generators are ordered loops: robot i is robot i
    throughout.  ``method="kurlin"`` runs the edge-by-edge engine on the
    ordered decomposition of ``lem:RecursiveConstructionOrdered``,

        OD(H, R) = OD(H - e, R)  u  union_i OD(H - Nbhd(e), R - {i}) x closed(e)

    (robot i on e), :class:`braidlang.engine.OrderedEngine`; ``method="cube"``
    the reference presentation.  ``OD(G, n)`` may be disconnected (a path, a
    cycle, a graph with few free vertices): the group is that of the component
    of ``base`` (robot i at ``base[i]``), by default the component the engine
    lists first; the trace says how many components there are
    (:func:`components` lists them).  ``reduce_subdivision`` as for
    :func:`braid_group` (robots keep their order along a chain, so the same
    maps carry ordered motions).

    >>> from braidlang.families import star
    >>> P = pure_braid_group(star(3), 2)          # P_2 of the triod is Z
    >>> P.simplified().abelian_invariants(), P.ordered
    ([0], True)
    """
    from .engine import ONode, OProduct, OrderedEngine
    n = _check_call(graph, n, discrete, "pure_braid_group")
    if method == "cube":
        from .reference import braid_group_cube, cube_presentation
        H = _space_graph(graph, n, discrete)
        _check_fits(H, n, "OD")
        if base is None and not H.is_connected():
            base = _default_base(H, n, ordered=True)  # the engine's component, as for B_n
        if base is not None:
            _base_indices(H, base, n, ordered=True)
            return cube_presentation(H, n, ordered=True, base=base)
        return braid_group_cube(H, n, ordered=True)
    if method != "kurlin":
        raise BraidGroupError(f"unknown method {method!r}: use 'kurlin' or 'cube'")
    H, order, notes = _prepare(graph, n, discrete, order, space="OD")
    notes[0] = notes[0].replace("B_", "P_").replace("UD", "OD")
    pos = _base_indices(H, base, n, ordered=True) if base is not None else None
    smap = reduction(H, n, order) if reduce_subdivision else None
    if smap is None:
        return _narrated(_ordered_presentation(H, n, order, pos, simplify_factors, notes))
    K = smap.small
    kpos = smap.psi_config(pos, ordered=True) if pos is not None else None
    P = _ordered_presentation(K, n, _order_on(K, order), kpos, simplify_factors, notes)
    return _narrated(smap.carry(P, base=pos))


def _ordered_presentation(H: Graph, n: int, order, pos, simplify_factors: bool,
                          notes: list[str]) -> Presentation:
    """The ordered engine's presentation of pi_1 OD(H, n) at ``pos`` (robot i at pos[i])."""
    from .engine import OrderedEngine
    E = OrderedEngine(H, order, simplify_factors=simplify_factors)
    obase = tuple(enumerate(pos)) if pos is not None else None
    with progress(f"P_{n}: engine subproblems") as E.bar:
        top, ncomp = _otop(E, n, obase, notes)
    E.bar = None
    conj: tuple[int, ...] = ()
    if obase is not None and obase != top.base:
        conj = top.path(obase)
    start = obase if obase is not None else top.base
    spos = tuple(w for _, w in start)
    inv = tuple(-x for x in reversed(conj))
    gens = []
    for i, (w, d) in enumerate(zip(top.gens, top.descs)):
        word = inv + tuple(w) + conj if conj else tuple(w)
        word = shortened(H, word)  # homotopic, valid, shorter (as for B_n)
        gens.append(Generator(f"g{i + 1}", Motion.trusted(H, spos, tuple(word), ordered=True), d))

    trace = notes + [f"OD(G, {n}) has {ncomp} component{'s' if ncomp != 1 else ''}; "
                     f"the base configuration's: {', '.join(H.name(w) for w in spos)}"]
    trace += _otrace(E, top)
    return Presentation(gens, top.rels, graph=H, robots=n, ordered=True,
                        base=[H.name(w) for w in spos], rewriter=_Rewriter(top, True), trace=trace,
                        method="kurlin", notes={"engine": E, "subproblems": len(E.osubs),
                                                "components": ncomp, "order": list(E.order)})


def _default_base(H: Graph, n: int, ordered: bool = False) -> list[str]:
    """The base configuration ``method="kurlin"`` takes when none is given
    (vertex names; robot i at position i when ``ordered``), found without
    computing any group.  For a disconnected H the components of ``UD(H, n)``
    are the robots' distributions, with different groups, so
    ``method="cube"`` must start there too: it used to take the first n
    vertices, another distribution (MATH.md 3).

    >>> G = Graph.from_edges(["a", "b", "c", "d"], [("a", "b"), ("b", "a"), ("c", "d")])
    >>> _default_base(G, 3), braid_group(G, 3, discrete=True).base
    (['a', 'b', 'c'], ('a', 'b', 'c'))
    """
    if ordered:
        from .engine import OrderedEngine
        _, allc = _ocomponents(OrderedEngine(H), n)
        return [H.name(w) for _, w in allc[0][1]]
    E = Engine(H)
    comps = E.components(frozenset(range(H.num_vertices)), frozenset(range(H.num_edges)))
    out: list[int] = []
    for t, (vs, es) in zip(_default_distribution(comps, n), comps):
        if t:
            out.extend(E.base_of(vs, es, t))
    return [H.name(w) for w in sorted(out)]


def _default_distribution(comps, n: int) -> list[int]:
    """How many robots each component of the graph gets when no base is
    given: the components filled in order, each with as many as fit."""
    dist, left = [], n
    for vs, _ in comps:
        t = min(len(vs), left)
        dist.append(t)
        left -= t
    return dist


def _robots(n) -> int:
    """The number of robots as a Python int: numpy's integers count too (as
    they do for orders and configurations); a bool, a float or a negative
    number does not.

    >>> import numpy as np
    >>> _robots(np.int64(2)), type(_robots(np.int64(2))).__name__
    (2, 'int')
    """
    if isinstance(n, bool) or not isinstance(n, Integral) or n < 0:
        raise BraidGroupError(f"the number of robots must be an integer >= 0, got {n!r}")
    return int(n)


def _check_fits(H: Graph, n: int, space: str) -> None:
    """``UD(H, n)`` (or ``OD``) is empty when n robots do not fit on H's vertices."""
    if n > H.num_vertices:
        raise BraidGroupError(f"{space}(G, {n}) is empty: {counted(n, 'robot')} need{'s' if n == 1 else ''} "
                              f"{counted(n, 'distinct vertex', 'distinct vertices')}, but the graph "
                              f"has {H.num_vertices}")


def _base_indices(H: Graph, base: Iterable, n: int, ordered: bool = False) -> tuple[int, ...]:
    """The base configuration as vertex indices of H, with n robots."""
    from .graph import GraphError
    from .motion import MotionError
    try:
        pos = normalize_config(H, base, ordered=ordered)
    except (GraphError, MotionError) as e:  # say which argument: base, not the graph or n
        raise type(e)(f"the base configuration: {e}") from None
    if len(pos) != n:
        raise BraidGroupError(f"the base configuration has {counted(len(pos), 'robot')}, not {n}")
    return pos


def _check_order(graph: Graph, order) -> list[int]:
    """A construction order: every edge index of the graph once."""
    if isinstance(order, (str, bytes)) or not isinstance(order, Iterable):
        raise BraidGroupError(f"the order must be a list of the graph's edge indices, not {order!r}")
    order = list(order)
    # numpy's integers are indices too; a bool or a float is not
    if any(isinstance(f, bool) or not isinstance(f, Integral) for f in order) or \
            sorted(order) != list(range(graph.num_edges)):
        raise BraidGroupError(f"the order must list every edge of the graph exactly once "
                              f"(0..{graph.num_edges - 1}), not {order!r}")
    return [int(f) for f in order]


def _prepare(graph: Graph, n: int, discrete: bool, order, space: str = "UD"):
    """The graph to compute on (the smallest sufficient subdivision for a
    topological group), the order lifted to it, and the notes saying so."""
    notes: list[str] = []
    if order is not None:
        order = _check_order(graph, order)
    H = graph
    if not discrete and n >= 2 and not graph.is_sufficiently_subdivided(n):
        H, extended = _subdivision(graph, n)
        if extended:
            notes.append(f"topological B_{n}: computed on a sufficient subdivision that extends the "
                         f"one of the graph it was built from ({counted(H.num_vertices, 'vertex', 'vertices')}, "
                         f"{counted(H.num_edges, 'edge')}; MATH.md 2), so the memo of an earlier "
                         "computation on that graph can be reused")
        else:
            notes.append(f"topological B_{n}: computed on the smallest sufficient subdivision "
                         f"({counted(H.num_vertices, 'vertex', 'vertices')}, {counted(H.num_edges, 'edge')}; "
                         f"MATH.md 2)")
    elif not discrete:
        notes.append(f"topological B_{n}: the graph is already sufficiently subdivided")
    else:
        notes.append(f"discrete: pi_1 UD(G, {n}) of the graph as given")
    if order is not None and H is not graph:
        # the pieces of each edge as default_order arranges them (a segment
        # joined in one step), the edges in the order given
        rank = {f: i for i, f in enumerate(order)}
        within = {j: i for i, j in enumerate(default_order(H))}
        order = sorted(range(H.num_edges), key=lambda j: (rank[H.origin[j]], within[j]))
    _check_fits(H, n, space)
    return H, order, notes


# the subdivision a graph with construction history gets, per (graph, n): a
# function of the history alone (never of what was computed before), cached so
# that G + e extends G's without replaying G's whole history
_SUBDIVISIONS: dict[tuple, tuple[Graph, bool]] = {}
_SUBDIVISIONS_MAX = 64
# vertices and edges each construction step adds (graph.py: steps only append)
_STEP_SIZES = {"segment": lambda a: (len(a), max(len(a) - 1, 0)), "add_vertex": lambda a: (1, 0),
               "add_hanging_edge": lambda a: (1, 1), "stretch_hanging_edge": lambda a: (1, 1),
               "close_cycle": lambda a: (0, 1), "add_edge": lambda a: (0, 1)}


def _history_prefixes(graph: Graph) -> list[Graph]:
    """The graphs after each construction step, last = ``graph``; a
    ``from_edges`` step (or any unknown one) starts the list."""
    out = [graph]
    nv, ne = graph.num_vertices, graph.num_edges
    for j in range(len(graph.steps) - 1, 0, -1):
        size = _STEP_SIZES.get(graph.steps[j].kind)
        if size is None:
            break
        dv, de = size(graph.steps[j].args)
        nv, ne = nv - dv, ne - de
        out.append(Graph(graph.vertices[:nv], graph.edges[:ne], graph.steps[:j]))
    return out[::-1]


def _space_graph(graph: Graph, n: int, discrete: bool) -> Graph:
    """The graph the group's motions live on: G itself, or for a topological
    group the subdivision the engine computes on (so that ``method="cube"``
    and :func:`components` name the vertices ``braid_group(G, n).graph`` has)."""
    if discrete or n < 2 or graph.is_sufficiently_subdivided(n):
        return graph
    return _subdivision(graph, n)[0]


def _subdivision(graph: Graph, n: int) -> tuple[Graph, bool]:
    """The subdivision to compute the topological group on, and whether it
    extends the one of the graph before the last construction step.  Along
    the history, each step's graph gets the previous step's subdivision with
    only the new edges subdivided, when that is sufficient
    (:func:`extended_subdivision`), so that ``engine_for`` reuses the memo of
    ``G`` for ``G.add_edge(...)`` (the smallest subdivision of G + e does not
    extend G's: new vertices come first); otherwise, and for a graph given by
    its edges, ``smallest_subdivision(n)``.  The choice depends on the graph
    and its history only, so the same input always gives the same group."""
    def key(G: Graph) -> tuple:
        return (G.vertices, G.edges, G.steps, n)

    hit = _SUBDIVISIONS.get(key(graph))
    if hit is not None:
        return hit
    prefixes = _history_prefixes(graph)
    start = 0
    for i in range(len(prefixes) - 1, -1, -1):
        if key(prefixes[i]) in _SUBDIVISIONS:
            start = i
            break
    if key(prefixes[start]) in _SUBDIVISIONS:
        H, _ = _SUBDIVISIONS[key(prefixes[start])]
    else:
        H = prefixes[0].smallest_subdivision(n)
        _SUBDIVISIONS[key(prefixes[0])] = (H, False)
    for P, Q in zip(prefixes[start:], prefixes[start + 1:]):
        X = extended_subdivision(P, H, Q, n)
        H = X if X is not None else Q.smallest_subdivision(n)
        _SUBDIVISIONS[key(Q)] = (H, X is not None)
    while len(_SUBDIVISIONS) > _SUBDIVISIONS_MAX:
        del _SUBDIVISIONS[next(iter(_SUBDIVISIONS))]
    return _SUBDIVISIONS.get(key(graph), (H, False))


def _ocomponents(E, n: int):
    """The components of OD(G, n) as (per graph component: (node, cid) or None)
    tuples, with their base configurations."""
    from itertools import product
    from .engine import _assignments, _omerge
    G = E.graph
    comps = E.components(frozenset(range(G.num_vertices)), frozenset(range(G.num_edges)))
    out = []
    for a in _assignments(list(range(n)), [len(vs) for vs, _ in comps]):
        nodes = [E.node(vs, es, s) if s else None for (vs, es), s in zip(comps, a)]
        for cs in product(*[nd.cids if nd is not None else [None] for nd in nodes]):
            parts = [(nd, c) for nd, c in zip(nodes, cs) if nd is not None]
            out.append((parts, _omerge(nd.base[c] for nd, c in parts)))
    return comps, out


def _otop(E, n: int, obase, notes: list[str]):
    from .engine import OProduct
    comps, allc = _ocomponents(E, n)
    if obase is None:
        parts = allc[0][0]
    else:
        comp_of = {w: i for i, (vs, _) in enumerate(comps) for w in vs}
        parts = []
        for i, (vs, es) in enumerate(comps):
            x = tuple(p for p in obase if comp_of[p[1]] == i)
            if x:
                nd = E.node(vs, es, frozenset(r for r, _ in x))
                parts.append((nd, nd.label(x)))
    subs = [E.osub(nd.vset, nd.eset, nd.R, c) for nd, c in parts]
    if len(comps) > 1:
        notes.append(f"the graph has {len(comps)} components: computed the product over the "
                     f"robots' distribution of the base configuration")
    top = subs[0] if len(subs) == 1 else OProduct(E, subs)
    return top, len(allc)


def _otrace(E, top) -> list[str]:
    from .engine import OProduct
    G = E.graph
    lines = []
    subs = top.factors if isinstance(top, OProduct) else [top]
    for S in subs:
        chain = []
        while getattr(S, "node", None) is not None and S.node.split:
            chain.append(S)
            X = S.X[next(iter(S.X))]
            big = [s for s in X.factors if s.k == S.k]
            if not big:
                break
            S = big[0].raw if not hasattr(big[0], "node") else big[0]
        for T in chain[::-1]:
            N = T.node
            lines.append(_step_line(N.e, G.name(N.u), G.name(N.v), T))
    lines.append(f"{counted(len(E.nodes), 'ordered subproblem')}, {counted(len(E.osubs), 'component')} memoized")
    return lines


def components(graph: Graph, n: int, ordered: bool = True, discrete: bool = True) -> list[tuple]:
    """The components of ``OD(G, n)`` (``UD`` when not ``ordered``), one
    representative configuration each (vertex names; robot i at position i for
    ordered ones), found by the engine's recursion without enumerating
    configurations.  ``discrete=False`` works on the subdivision the
    topological groups' motions live on (``braid_group(G, n).graph``).  UD of a connected graph is connected (MATH.md 5); for a
    disconnected G its components are the distributions of the robots.

    >>> from braidlang.families import cycle, path_graph, star
    >>> len(components(path_graph(3), 2)), len(components(cycle(4), 3)), len(components(star(3), 2))
    (2, 2, 1)
    >>> components(path_graph(3), 2, ordered=False)
    [('1', '2')]
    """
    from .engine import OrderedEngine, _distributions
    require_graph(graph, "components")
    n = _robots(n)
    H = _space_graph(graph, n, discrete)
    if n > H.num_vertices:
        return []
    if ordered:
        E = OrderedEngine(H)
        _, allc = _ocomponents(E, n)
        return [tuple(H.name(w) for _, w in b) for _, b in allc]
    E = Engine(H)
    comps = E.components(frozenset(range(H.num_vertices)), frozenset(range(H.num_edges)))
    out = []
    for d in _distributions(n, [len(vs) for vs, _ in comps]):
        conf = sorted(w for t, (vs, _) in zip(d, comps) for w in sorted(vs)[:t])
        out.append(tuple(H.name(w) for w in conf))
    return out


def _top(E: Engine, n: int, ubase, notes: list[str]):
    """The subproblem of the base component (a product for disconnected G)."""
    G = E.graph
    comps = E.components(frozenset(range(G.num_vertices)), frozenset(range(G.num_edges)))
    if len(comps) == 1:
        return E.sub(comps[0][0], comps[0][1], n)
    comp_of = {w: i for i, (vs, _) in enumerate(comps) for w in vs}
    if ubase is not None:
        dist = [0] * len(comps)
        for w in ubase:
            dist[comp_of[w]] += 1
        how = "the component of the given base configuration"
    else:
        dist = _default_distribution(comps, n)
        how = "the default distribution (components filled in order)"
    parts = ", ".join(f"{t} on {{{', '.join(G.name(w) for w in sorted(vs)[:4])}{', ...' if len(vs) > 4 else ''}}}"
                      for t, (vs, _) in zip(dist, comps) if t)
    notes.append(f"the graph has {len(comps)} components, so UD(G, {n}) is disconnected: computed "
                 f"{how}: {parts}")
    return Product(E, [E.sub(vs, es, t) for t, (vs, es) in zip(dist, comps) if t])


def _proof_note(proof: int, letters: int) -> str:
    """Which stable letters of a step are taken as in the proof of
    pro:2pointGroupsUnordered (SplitSub._proof_stable_letter)."""
    if not proof:
        return ""
    which = "taken" if proof == letters else f"{proof} of them taken"
    return f" ({which} as in the proof of pro:2pointGroupsUnordered: commutator relators)"


def _step_line(e: int, u: str, v: str, T) -> str:
    """The trace line of one engine step: edge e = (u, v) added to a subproblem T."""
    proof = len(T.info.get("proof_letters", ()))
    return (f"edge {e} ({u} - {v}), {counted(T.k, 'robot')} on "
            f"{counted(len(T.vset), 'vertex', 'vertices')}: {T.kind}; "
            f"{counted(T.info['vertex_spaces'], 'vertex space')}, "
            f"{counted(T.info['edge_spaces'], 'edge space')}; "
            f"+{counted(T.info['stable_letters'], 'stable letter')}"
            f"{_proof_note(proof, T.info['stable_letters'])}, "
            f"+{counted(T.info['cylinder_relators'], 'cylinder relator')}; "
            f"now {counted(len(T.gens), 'generator')}, {counted(len(T.rels), 'relator')}")


def _trace(E: Engine, top) -> list[str]:
    G = E.graph
    lines = []
    subs = top.factors if isinstance(top, Product) else [top]
    for S in subs:
        chain = E.root_chain(S)
        for T in chain:
            if not isinstance(T, SplitSub):
                lines.append(f"start: {counted(T.k, 'robot')} on {counted(len(T.vset), 'vertex', 'vertices')}, "
                             f"{counted(len(T.eset), 'edge')}: {T.kind}, {counted(len(T.gens), 'generator')}")
                continue
            u, v = G.name(T.u), G.name(T.v)
            lines.append(_step_line(T.e, u, v, T))
    lines.append(f"{counted(len(E.subs), 'subproblem')} memoized")
    return lines


def pure_index_check(graph: Graph, n: int, discrete: bool = True, max_cosets: int = 200_000) -> dict:
    """Check that ``P_n(G)`` maps into ``B_n(G)`` with image of the expected
    index, through the motions: each generator of the engine's ``P_n`` (an
    ordered loop at an ordering of ``B_n``'s base) is forgotten to an unordered
    loop and rewritten in ``B_n``'s generators; the index of the subgroup these
    words generate is found by Todd-Coxeter coset enumeration (sympy's
    ``FpGroup.coset_enumeration``).  The forgetful map ``OD -> UD`` is a
    covering with ``n!`` sheets and ``S_n`` permutes the components of ``OD``
    over the (connected) base component of ``UD`` transitively, so the index
    must be ``n! / c`` for the number c of those components: ``n!`` exactly when
    ``OD`` is connected.  Also returned: the Euler characteristics of the two
    cell complexes (``chi(OD) = n! chi(UD)``, a count of cells) and, when
    ``OD`` is connected, ``chi`` of the component equals index times
    ``chi(UD)``.  G must be connected.

    >>> r = pure_index_check(__import__("braidlang.families", fromlist=["star"]).star(3), 2)
    >>> r["index"], r["expected"], r["ok"]
    (2, 2, True)
    """
    from math import factorial
    from .configuration_space import ConfigurationSpace
    from .word_problem import sympy_fp_group
    if not require_graph(graph, "pure_index_check").is_connected():
        raise BraidGroupError("pure_index_check needs a connected graph")
    B = braid_group(graph, n, discrete=discrete).simplified()
    H = B.graph
    P = pure_braid_group(graph, n, discrete=discrete, base=list(B.base))
    images = []
    for g in P.generators:
        m = g.motion
        images.append(B.rewrite(Motion(H, m.start_idx, m.word, ordered=False, check=False)).letters)
    ncomp = len(components(H, n, ordered=True))
    expected = factorial(n) // ncomp
    if B.num_generators == 0:
        index = 1
    else:
        Gp, word = sympy_fp_group(B.num_generators, [r.letters for r in B.relators])
        sub = [word(w) for w in images] or [word(())]
        C = Gp.coset_enumeration(sub, max_cosets=max_cosets)
        C.compress()
        index = len(C.table)
    chi_od = ConfigurationSpace(H, n, ordered=True).euler_characteristic()
    chi_ud = ConfigurationSpace(H, n, ordered=False).euler_characteristic()
    euler_ok = chi_od == factorial(n) * chi_ud and (ncomp != 1 or chi_od == index * chi_ud)
    return {"index": index, "expected": expected, "components": ncomp, "chi_OD": chi_od,
            "chi_UD": chi_ud, "ok": index == expected and euler_ok,
            "images": images, "pure": P, "braid": B}

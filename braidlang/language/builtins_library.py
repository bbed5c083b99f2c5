"""The library's capabilities under GAP-style names: graphs and the paper's
construction steps, motions, planning, homotopy, braid groups and their
presentations, configuration spaces.

Edges are numbered from 1 in the language (edge k is ``Edges(G)[k]``), so the
letters of a motion are ``k`` (edge k from its first end to its second) and
``-k`` (the other way), exactly the library's letters.  Library modules are
imported inside the builtins, so start-up stays fast and a module that is not
there yet only fails when it is used.

>>> from braidlang.session import Session
>>> s = Session()
>>> s.run('G := AddHangingEdge(Segment("a", "v", "b"), "v", "c");; Degree(G, "v");')
3
>>> s.run('m := Motion(G, [["a", "b"], ["v", "b"], ["c", "b"]]);; EdgesOfMotion(m);')
[1, 3]
"""
from __future__ import annotations

import json
from contextlib import contextmanager
from typing import Any

from ..english import listing, renumber_edges
from .builtins_core import builtin, is_int, nargs, want_int, want_list, want_str
from .evaluator import LanguageError
from .values import NO_VALUE, Fail, GroupWord, Range, Record, type_name, view


# ----------------------------------------------------------------- helpers
def _graph_cls():
    from ..graph import Graph
    return Graph


def want_graph(v, what: str = "the first argument"):
    if type(v).__name__ != "Graph":
        raise LanguageError(f"{what} must be a graph, not {type_name(v)}")
    return v


def want_motion(v, what: str = "the argument"):
    if isinstance(v, GroupWord):
        return word_motion(v)
    if type(v).__name__ != "Motion":
        raise LanguageError(f"{what} must be a motion, not {type_name(v)}")
    return v


def want_presentation(v, what: str = "the first argument"):
    if type(v).__name__ != "Presentation":
        raise LanguageError(f"{what} must be a group (a presentation), not {type_name(v)}")
    return v


def vname(v, what: str = "a vertex") -> str:
    """Vertex names are strings in function calls; numbers are accepted too."""
    if isinstance(v, str):
        return v
    if is_int(v):
        from .values import int_string
        return int_string(v)
    raise LanguageError(f"{what} must be a vertex name (a string), not {type_name(v)}")


def vnames(L, what: str = "the configuration") -> list[str]:
    return [vname(x, f"each vertex of {what}") for x in want_list(L, what)]


def edge_index(G, k, what: str = "the edge") -> int:
    """A 1-based edge number -> the library's 0-based index."""
    k = want_int(k, what)
    if not 1 <= k <= G.num_edges:
        raise LanguageError(f"{what} must be an edge number in 1..{G.num_edges}, not {k}")
    return k - 1


_OPTION_KINDS = {bool: "true or false", str: "a string", int: "a positive integer", list: "a list"}


def options_record(r: Record, spec: dict[str, type], fname: str) -> dict[str, Any]:
    """The components of an options record checked against ``spec`` (name ->
    bool, str, or int for a positive integer): a misspelt name such as
    ``orderd := true`` is an error rather than an option silently ignored."""
    out: dict[str, Any] = {}
    for key, v in r.items():
        t = spec.get(key)
        if t is None:
            raise LanguageError(f"unknown option {key!r}; the options of {fname} are {listing(spec)}")
        ok = (isinstance(v, bool) if t is bool else isinstance(v, str) if t is str
              else isinstance(v, list) if t is list else is_int(v) and v > 0)
        if not ok:
            got = str(v) if t is int and is_int(v) else type_name(v)  # width := 0: the value is wrong
            raise LanguageError(f"the option {key} must be {_OPTION_KINDS[t]}, not {got}")
        out[key] = v
    return out


def _edge_spec(G, e):
    """A motion step's edge in the language (k or [k, -1]) -> the library's."""
    if isinstance(e, list) and len(e) == 2:
        return [edge_index(G, e[0], "an edge of the motion"), want_int(e[1])]
    return edge_index(G, e, "an edge of the motion")


def _lang_edge(e):
    return [e[0] + 1, e[1]] if isinstance(e, tuple) else e + 1


def word_motion(w: GroupWord):
    """The motion of a word in the generators of a braid group: the product of
    the generators' loops."""
    P = w.group
    if P is None or type(P).__name__ != "Presentation":
        raise LanguageError("this word does not belong to a braid group, so it has no motion")
    from ..word_problem import has_motions, loop_of
    if not has_motions(P):
        raise LanguageError("the generators of this group carry no motions")
    if P.base is None and not P.generators:
        raise LanguageError("the group has no base configuration")
    return loop_of(P, w.letters)




def one_based(text: str) -> str:
    """The library's texts (generator descriptions, traces) number edges from
    0; the language numbers them from 1, as Edges(G)[k].  Renumber "edge 3",
    "edges 2, 1, 0", "loop edge 4" so what users read matches what they type.

    >>> one_based("two robots swap at v using edges 2, 1, 0; edge 4 (a - b)")
    'two robots swap at v using edges 3, 2, 1; edge 5 (a - b)'
    >>> one_based("no edge joins them: edges [0, 1] of the motion")
    'no edge joins them: edges [1, 2] of the motion'
    >>> one_based("the closed walk v - v - w - v (edges 3 backwards, 0, 1)")
    'the closed walk v - v - w - v (edges 4 backwards, 1, 2)'
    """
    return renumber_edges(text, 1)


def gw(P, letters) -> GroupWord:
    return GroupWord(letters, P)


# ------------------------------------------------------------------ graphs
@builtin("Graph")
def _graph(interp, vertices, edges=None):
    """Graph(vertices, edges)

    Any multigraph: Graph(["a", "b", "c"], [["a", "b"], ["b", "c"]]).  Edge k
    is the k-th pair, directed from its first vertex to its second; loops and
    multiple edges are allowed."""
    vs = vnames(vertices, "the vertex list")
    if edges is None:
        edges = []
    es = []
    for e in want_list(edges, "the edge list"):
        if not isinstance(e, list) or len(e) != 2:
            raise LanguageError(f"each edge must be a pair [u, v], not {view(e)}")
        es.append((vname(e[0]), vname(e[1])))
    return _graph_cls().from_edges(vs, es)


@builtin("Segment")
def _segment(interp, *names):
    """Segment(v1, v2, ...) or Segment([v1, v2, ...])

    A path through new vertices, the paper's first step: Segment("a", "v", "b")."""
    if len(names) == 1 and isinstance(names[0], (list, Range)):
        names = tuple(want_list(names[0]))
    return _graph_cls().segment(*[vname(x) for x in names])


@builtin("AddSegment")
def _addsegment(interp, G, *names):
    """AddSegment(G, v1, v2, ...)

    G with a new path through new vertices (a new component)."""
    if len(names) == 1 and isinstance(names[0], (list, Range)):
        names = tuple(want_list(names[0]))
    return want_graph(G).add_segment(*[vname(x) for x in names])


@builtin("AddHangingEdge")
def _addhanging(interp, G, v, u):
    """AddHangingEdge(G, v, u)

    G with a hanging edge v - u: v exists and has degree >= 2, u is new
    (the paper's pro:AddHangingEdgeUnordered)."""
    return want_graph(G).add_hanging_edge(vname(v), vname(u))


@builtin("StretchHangingEdge")
def _stretch(interp, G, u, s):
    """StretchHangingEdge(G, u, s)

    G with an edge u - s at the hanging vertex u; s is new
    (pro:StretchHangingEdgeUnordered)."""
    return want_graph(G).stretch_hanging_edge(vname(u), vname(s))


@builtin("CloseCycle")
def _closecycle(interp, G, r, w):
    """CloseCycle(G, r, w)

    G with an edge r - w between existing vertices of one component: the new
    edge closes a cycle (pro:CreateCyclesUnordered)."""
    return want_graph(G).close_cycle(vname(r), vname(w))


@builtin("AddEdge")
def _addedge(interp, G, u, v):
    """AddEdge(G, u, v)

    G with a new edge u - v between existing vertices (any edge)."""
    return want_graph(G).add_edge(vname(u), vname(v))


@builtin("AddVertex")
def _addvertex(interp, G, v):
    """AddVertex(G, v)

    G with a new isolated vertex v."""
    return want_graph(G).add_vertex(vname(v))


@builtin("EmptyGraph")
def _emptygraph(interp):
    """EmptyGraph()

    The graph without vertices."""
    return _graph_cls().empty()


@builtin("Vertices")
def _vertices(interp, G):
    """Vertices(G)

    The vertex names of G, in order."""
    return list(want_graph(G).vertices)


@builtin("Edges")
def _edges(interp, G):
    """Edges(G)

    The edges of G as pairs [u, v]; edge k is Edges(G)[k]."""
    return [list(e) for e in want_graph(G).edges]


@builtin("Edge")
def _edge(interp, G, k):
    """Edge(G, k)

    The ends [u, v] of edge k."""
    G = want_graph(G)
    return list(G.edges[edge_index(G, k)])


@builtin("NumberOfVertices")
def _nv(interp, G):
    """NumberOfVertices(G)

    The number of vertices of G."""
    return want_graph(G).num_vertices


@builtin("NumberOfEdges")
def _ne(interp, G):
    """NumberOfEdges(G)

    The number of edges of G."""
    return want_graph(G).num_edges


@builtin("Degree")
def _degree(interp, G, v):
    """Degree(G, v)

    The degree of vertex v (a loop counts twice)."""
    return want_graph(G).degree(vname(v))


@builtin("Degrees")
def _degrees(interp, G):
    """Degrees(G)

    The degrees of the vertices, in the order of Vertices(G)."""
    G = want_graph(G)
    return [G.degree(v) for v in G.vertices]


@builtin("Neighbours")
def _neighbours(interp, G, v):
    """Neighbours(G, v)

    The other ends of the edges at v (with repeats for multiple edges)."""
    return list(want_graph(G).neighbours(vname(v)))


@builtin("EssentialVertices")
def _essential(interp, G):
    """EssentialVertices(G)

    The vertices of degree at least 3."""
    return list(want_graph(G).essential_vertices())


@builtin("HangingVertices")
def _hanging(interp, G):
    """HangingVertices(G)

    The vertices of degree 1."""
    return list(want_graph(G).hanging_vertices())


@builtin("BettiNumber")
def _betti(interp, G):
    """BettiNumber(G)

    The first Betti number |E| - |V| + (number of components): how many
    independent cycles G has."""
    return want_graph(G).betti_number()


@builtin("IsConnected")
def _isconnected(interp, G):
    """IsConnected(G)

    true if the graph is connected."""
    return want_graph(G).is_connected()


@builtin("IsTree")
def _istree(interp, G):
    """IsTree(G)

    true if G is connected and has no cycles."""
    G = want_graph(G)
    return G.is_connected() and G.betti_number() == 0


@builtin("IsPlanar")
def _isplanar(interp, G):
    """IsPlanar(G)

    true if G can be drawn in the plane without crossings."""
    return want_graph(G).is_planar()


@builtin("IsSimpleGraph")
def _issimple(interp, G):
    """IsSimpleGraph(G)

    true if G has no loops and no multiple edges."""
    return want_graph(G).is_simple()


@builtin("NumberOfComponents")
def _ncomp(interp, X):
    """NumberOfComponents(G) or NumberOfComponents(ConfigurationSpace(G, n))

    The number of connected components of a graph or of a configuration space."""
    if type(X).__name__ == "ConfigurationSpace":
        return X.num_components()
    return want_graph(X, "the argument").num_components()


@builtin("ConnectedComponents")
def _components(interp, G):
    """ConnectedComponents(G)

    The components of G as graphs (vertex names kept)."""
    return list(want_graph(G).connected_components())


@builtin("MinusEdge")
def _minusedge(interp, G, k):
    """MinusEdge(G, k)

    G - e for edge number k: the open edge removed, all vertices kept."""
    G = want_graph(G)
    return G.minus_edge(edge_index(G, k))


@builtin("MinusNbhd")
def _minusnbhd(interp, G, k):
    """MinusNbhd(G, k)

    G - Nbhd(e) for edge number k: both ends of e removed with every edge
    touching them."""
    G = want_graph(G)
    return G.minus_nbhd(edge_index(G, k))


@builtin("Nbhd")
def _nbhd(interp, G, k):
    """Nbhd(G, k)

    The closed neighbourhood of edge k: rec( vertices := ends of e,
    edges := e and every edge touching its ends (edge numbers) )."""
    G = want_graph(G)
    vs, es = G.nbhd(edge_index(G, k))
    return Record(vertices=list(vs), edges=[e + 1 for e in es])


@builtin("MinusVertices")
def _minusvertices(interp, G, vs):
    """MinusVertices(G, [v1, ...])

    G without the given vertices and the edges at them."""
    return want_graph(G).minus_vertices(vnames(vs, "the vertex list"))


@builtin("InducedSubgraph")
def _subgraph(interp, G, vs, es=None):
    """InducedSubgraph(G, vertices) or InducedSubgraph(G, vertices, edges)

    The subgraph on the given vertices (and edge numbers; by default every
    edge between them)."""
    G = want_graph(G)
    names = vnames(vs, "the vertex list")
    if es is None:
        keep = {G.index(v) for v in names}
        ks = [k for k, (i, j) in enumerate(G.ends) if i in keep and j in keep]
    else:
        ks = [edge_index(G, k) for k in want_list(es, "the edge list")]
    return G.subgraph(names, ks)


@builtin("Subdivision")
def _subdivision(interp, G, pieces):
    """Subdivision(G, k) or Subdivision(G, [k1, k2, ...])

    G with every edge (edge i) cut into k (k_i) edges; new vertices on edge i
    are called e<i-1>.1, e<i-1>.2, ... from its first end."""
    G = want_graph(G)
    if isinstance(pieces, (list, Range)):
        p = [want_int(x, "each number of pieces") for x in want_list(pieces)]
        # the length first: a short list is not a bad number of pieces
        if len(p) != G.num_edges:
            raise LanguageError(f"the list needs one number of pieces per edge "
                                f"({G.num_edges} here), not {len(p)}")
        for k, c in enumerate(p, 1):
            if c < 1:
                raise LanguageError(f"edge {k} needs a number of pieces >= 1, not {c}")
    else:
        p = want_int(pieces, "the number of pieces")
        if p < 1:
            raise LanguageError(f"the number of pieces must be >= 1, not {p}")
    return G.subdivide(p)


@builtin("SmallestSubdivision")
def _smallestsub(interp, G, n):
    """SmallestSubdivision(G, n)

    The subdivision of G with the fewest new vertices for which the discrete
    space UD(G, n) computes the topological braid group (G itself if it is
    already subdivided enough)."""
    return want_graph(G).smallest_subdivision(want_int(n, "the number of robots"))


@builtin("IsSufficientlySubdivided")
def _issufficient(interp, G, n):
    """IsSufficientlySubdivided(G, n)

    true if UD(G, n) is homotopy equivalent to the topological configuration
    space of n robots on G (MATH.md section 2)."""
    return want_graph(G).is_sufficiently_subdivided(want_int(n, "the number of robots"))


@builtin("TopologicalEdges")
def _topedges(interp, G):
    """TopologicalEdges(G)

    The maximal chains of edges through vertices of degree 2, as lists of edge numbers."""
    return [[k + 1 for k in ch] for ch in want_graph(G).topological_edges()]


@builtin("ConstructionSteps")
def _steps(interp, G):
    """ConstructionSteps(G)

    The paper's steps that built G, one string each."""
    return [str(s) for s in want_graph(G).steps]


@builtin("RandomMultigraph")
def _randommulti(interp, nv, ne, seed=None):
    """RandomMultigraph(vertices, edges) or RandomMultigraph(vertices, edges, seed)

    A random connected multigraph (loops and multiple edges allowed) with at
    least one vertex and at least vertices - 1 edges."""
    from ..families import random_multigraph
    nv, ne = want_int(nv, "the number of vertices"), want_int(ne, "the number of edges")
    if nv < 1:
        raise LanguageError(f"the number of vertices must be >= 1, not {nv}")
    if ne < nv - 1:  # else the spanning tree alone would give more edges than asked for
        raise LanguageError(f"a connected graph on {nv} vertices needs at least {nv - 1} "
                            f"edge{'s' if nv != 2 else ''}, not {ne}")
    return random_multigraph(nv, ne, None if seed is None else want_int(seed, "the seed"))


# ----------------------------------------------------------------- motions
def _motion_args(G, a, b, ordered):
    from ..motion import Motion
    G = want_graph(G)
    if b is None or (isinstance(b, list) and a and all(isinstance(c, list) for c in want_list(a))):
        cfgs = [vnames(c, "each configuration") for c in want_list(a, "the list of configurations")]
        edges = None if b is None else [_edge_spec(G, e) for e in want_list(b, "the list of edges")]
        return Motion.from_configs(G, cfgs, edges, ordered)
    start = vnames(a, "the start configuration")
    letters = [want_int(x, "each letter") for x in want_list(b, "the letters")]
    for x in letters:
        if x == 0 or abs(x) > G.num_edges:
            raise LanguageError(f"a letter must be +k or -k for an edge number k in 1..{G.num_edges}, not {x}")
    return Motion(G, start, letters, ordered)


@builtin("Motion")
def _motion(interp, *args):
    """Motion(g), Motion(G, configs), Motion(G, configs, edges) or Motion(G, start, letters)

    The motion of a word g in the generators of a braid group; or a motion on
    the graph G from its list of configurations (with the edge number of each
    step, [k, -1] for a loop run backwards, when steps are ambiguous); or from
    a start configuration and letters k / -k (edge k forwards / backwards)."""
    if len(args) == 1:
        if isinstance(args[0], GroupWord):
            return word_motion(args[0])
        if type(args[0]).__name__ == "Motion":
            return args[0]
        raise LanguageError(f"Motion of one argument needs a word of a braid group, not {type_name(args[0])}")
    nargs(args, 2, 3, "Motion(g), Motion(G, configs[, edges]) or Motion(G, start, letters)")
    return _motion_args(args[0], args[1], args[2] if len(args) > 2 else None, False)


@builtin("OrderedMotion")
def _orderedmotion(interp, G, a, b=None):
    """OrderedMotion(G, configs[, edges]) or OrderedMotion(G, start, letters)

    As Motion, for ordered robots: configurations list robot 1, robot 2, ..."""
    return _motion_args(G, a, b, True)


@builtin("UnorderedMotion")
def _unorderedmotion(interp, m):
    """UnorderedMotion(m)

    The motion m with the robots' numbers forgotten: an ordered motion (a
    loop of a pure braid group) as a motion of unordered robots, whose word
    in a braid group Word(B, UnorderedMotion(m)) gives; an unordered motion
    as it is."""
    return want_motion(m).unordered()


@builtin("ConstantMotion")
def _constmotion(interp, G, config):
    """ConstantMotion(G, config)

    The motion of no steps at config."""
    from ..motion import Motion
    return Motion.constant(want_graph(G), vnames(config))


@builtin("Configuration")
def _configuration(interp, G, config):
    """Configuration(G, [v1, v2, ...])

    The configuration of unordered robots at the given vertices, in the
    graph's vertex order (the form every motion uses); an error if a vertex
    is missing or taken twice."""
    from ..motion import normalize_config
    G = want_graph(G)
    return [G.vertices[i] for i in normalize_config(G, vnames(config), False)]


@builtin("Configurations")
def _configs(interp, m):
    """Configurations(m) or Configurations(Schedule(m))

    The configurations the motion passes through, first to last; of a
    schedule, the configurations before the first round and after each."""
    if type(m).__name__ == "Schedule":
        return [list(c) for c in m.configs]
    return [list(c) for c in want_motion(m).configs]


@builtin("EdgesOfMotion")
def _edgesofmotion(interp, m):
    """EdgesOfMotion(m)

    The edge number of each step ([k, -1] for a loop edge run backwards)."""
    return [_lang_edge(e) for e in want_motion(m).edges]


@builtin("LettersOfMotion")
def _letters(interp, m):
    """LettersOfMotion(m)

    The steps as letters: k for edge k from its first end to its second, -k
    for the other way (the motion's word in the right-angled Artin group)."""
    return list(want_motion(m).word)


@builtin("StartConfiguration")
def _start(interp, m):
    """StartConfiguration(m)

    Where the robots are at the start."""
    return list(want_motion(m).start)


@builtin("EndConfiguration")
def _end(interp, m):
    """EndConfiguration(m)

    Where the robots are at the end."""
    return list(want_motion(m).end)


@builtin("IsLoop")
def _isloop(interp, m):
    """IsLoop(m)

    true if the motion ends where it starts."""
    return want_motion(m).is_loop


@builtin("NumberOfRobots")
def _robots(interp, x):
    """NumberOfRobots(m) or NumberOfRobots(B)

    The number of robots of a motion or of a braid group."""
    if type(x).__name__ == "Presentation":
        return x.robots
    return want_motion(x).robots


@builtin("GraphOfMotion")
def _graphofmotion(interp, x):
    """GraphOfMotion(m) or GraphOfMotion(B)

    The graph a motion (the generators of a braid group) lives on; for a
    topological braid group it is the subdivided copy."""
    if type(x).__name__ == "Presentation":
        if x.graph is None:
            return Fail
        return x.graph
    return want_motion(x).graph


@builtin("Park")
def _park(interp, m, u):
    """Park(m, u)

    The paper's m{x_n = u}: the same motion with one more robot parked at u
    throughout (u must stay clear of every step)."""
    return want_motion(m).park(vname(u))


@builtin("Inverse")
def _inverse(interp, x):
    """Inverse(x)

    The inverse of a motion (run backwards), a word, or a number."""
    if isinstance(x, GroupWord):
        return x.inverse()
    if type(x).__name__ == "Motion":
        return x.inverse()
    from fractions import Fraction
    if is_int(x) or isinstance(x, Fraction):
        if x == 0:
            raise LanguageError("0 has no inverse")
        r = Fraction(1) / x
        return r.numerator if r.denominator == 1 else r
    raise LanguageError(f"expected a motion, a word or a number, not {type_name(x)}")


def describe_motion(m, limit: int | None = None) -> str:
    """The motion in words with the language's edge numbers (from 1)."""
    return m.describe(limit, edge_base=1)


@builtin("DescribeMotion")
def _describe(interp, m, limit=None):
    """DescribeMotion(m) or DescribeMotion(m, limit)

    The motion in words, one step a line: "robot at a moves along edge 3 to v"
    (edge 3 is Edges(G)[3]); with a limit, only the first steps."""
    return describe_motion(want_motion(m), None if limit is None else want_int(limit))


_PLAN_OPTIONS = {"method": str, "ordered": bool}


@builtin("PlanMotion")
def _plan(interp, G, start, goal, *opts):
    """PlanMotion(G, start, goal), PlanMotion(G, start, goal, method),
    PlanMotion(G, start, goal, method, ordered)
    or PlanMotion(G, start, goal, rec( method := "kurlin", ordered := true ))

    A collision-free motion of robots from the configuration start to goal.
    method "optimal" (the default) makes the fewest moves; "kurlin" is the
    paper's planner.  With ordered true, robot i starts at start[i] and ends
    at goal[i] (an ordered motion)."""
    from ..planning import plan_motion
    nargs((G, start, goal) + opts, 3, 5, "PlanMotion(G, start, goal), PlanMotion(G, start, goal, "
          "method), PlanMotion(G, start, goal, method, ordered) or PlanMotion(G, start, goal, rec(...))")
    method, ordered = "optimal", False
    if opts:
        o = opts[0]
        if len(opts) == 2 and not isinstance(o, str):
            # the documented order is (method, ordered): true first is not a shorthand here
            raise LanguageError(f"the 4th argument must be the method (\"optimal\" or \"kurlin\") "
                                f"when the 5th is the ordered flag, not {type_name(o)}")
        if isinstance(o, str):
            method = o
        elif isinstance(o, bool):
            ordered = o  # PlanMotion(G, s, g, true): ordered, by the default method
        elif isinstance(o, Record):
            kw = options_record(o, _PLAN_OPTIONS, "PlanMotion")
            method, ordered = kw.get("method", method), kw.get("ordered", ordered)
        else:
            raise LanguageError(f"an option must be a method name, true or false (ordered) "
                                f"or a record, not {type_name(o)}")
        if len(opts) == 2:
            if not isinstance(opts[1], bool):
                raise LanguageError(f"the 5th argument (ordered) must be true or false, "
                                    f"not {type_name(opts[1])}")
            ordered = opts[1]
    if method not in ("optimal", "kurlin"):
        raise LanguageError(f"unknown planning method {method!r}: use \"optimal\" or \"kurlin\"")
    return plan_motion(want_graph(G), vnames(start, "the start"), vnames(goal, "the goal"),
                       method=method, ordered=ordered)


@builtin("MinimalNumberOfMoves")
def _minmoves(interp, G, start, goal):
    """MinimalNumberOfMoves(G, start, goal)

    The fewest total moves of any motion from start to goal (unordered robots)."""
    from ..planning import min_total_moves
    return int(min_total_moves(want_graph(G), vnames(start), vnames(goal)))


def want_schedule_or_motion(v):
    """A Schedule as it is, a motion (or a braid group word) as its schedule."""
    if type(v).__name__ == "Schedule":
        return v
    from ..schedule import schedule
    if isinstance(v, GroupWord) or type(v).__name__ == "Motion":
        return schedule(want_motion(v))
    raise LanguageError(f"the argument must be a motion or a schedule, not {type_name(v)}")


@builtin("Schedule")
def _schedule(interp, m):
    """Schedule(m)

    The motion m run as rounds of simultaneous moves: in a round, robots move
    along edges with pairwise disjoint closures (a cube of the configuration
    space: no two robots on one edge or at one vertex), and each step goes in
    the earliest round after the steps it cannot be swapped past.  Display
    shows the rounds; Makespan the number of rounds; Configurations the
    configurations between rounds."""
    return want_schedule_or_motion(m)


@builtin("Makespan")
def _makespan(interp, m):
    """Makespan(m) or Makespan(Schedule(m))

    The number of rounds of Schedule(m): the time the motion takes when robots
    move at once."""
    return want_schedule_or_motion(m).makespan


@builtin("MakespanLowerBound")
def _makespan_floor(interp, G, start, goal, ordered=False):
    """MakespanLowerBound(G, start, goal) or MakespanLowerBound(G, start, goal, ordered)

    No motion from start to goal takes fewer rounds of simultaneous moves:
    the least, over the ways of sending the robots to the goals (robot i to
    goal[i] when ordered is true), of the longest distance a robot goes."""
    from ..planning import makespan_lower_bound
    if not isinstance(ordered, bool):
        raise LanguageError(f"the fourth argument (ordered) must be true or false, not {type_name(ordered)}")
    return int(makespan_lower_bound(want_graph(G), vnames(start), vnames(goal), ordered=ordered))


@builtin("ExtremePositions")
def _extreme(interp, G, positions):
    """ExtremePositions(G, positions)

    The positions p such that all the other positions lie in one component of
    G minus p (the paper's alg:ExtremeRobots)."""
    from ..planning import extreme_positions
    return list(extreme_positions(want_graph(G), vnames(positions, "the positions")))


@builtin("IsNullHomotopic")
def _isnull(interp, m):
    """IsNullHomotopic(m)

    true if the loop m can be deformed to staying still (decided exactly by the
    word problem of the right-angled Artin group, MATH.md section 6)."""
    from ..homotopy import is_null_homotopic
    m = want_motion(m)
    if not m.is_loop:
        # (the call adds "IsNullHomotopic: " in front: say what is wrong with m)
        from ..english import configuration
        raise LanguageError(f"the motion goes from {configuration(m.start)} to "
                            f"{configuration(m.end)}, and IsNullHomotopic needs a loop "
                            f"(a motion that ends where it starts); AreHomotopic compares motions")
    return bool(is_null_homotopic(m))


@builtin("AreHomotopic")
def _arehomotopic(interp, m1, m2):
    """AreHomotopic(m1, m2)

    true if the motions (with the same ends) can be deformed into each other.
    (m1 = m2 compares motions step by step; for words of a braid group,
    g = h is decided by this homotopy test on their motions.)"""
    from ..homotopy import are_homotopic
    return bool(are_homotopic(want_motion(m1, "the first argument"), want_motion(m2, "the second argument")))


@builtin("NormalFormOfMotion")
def _normalform(interp, m):
    """NormalFormOfMotion(m)

    The normal form of the motion's word (a shortest word of its homotopy
    class, in a fixed order), as a list of letters."""
    from ..homotopy import normal_form
    m = want_motion(m)
    return list(normal_form(m.graph, m.word))


# ------------------------------------------------------------------ groups
_GROUP_OPTIONS = {"method": str, "base": list}


def _group(G, n, discrete, pure, option, fname):
    """The group, with the third argument a method, a base configuration (a
    list: robot i at base[i] for a pure group) or a record of both."""
    from .. import groups
    G = want_graph(G)
    n = want_int(n, "the number of robots")
    if n < 0:
        raise LanguageError("the number of robots must be at least 0")
    kw = {}
    if isinstance(option, Record):
        kw = options_record(option, _GROUP_OPTIONS, fname)
    elif isinstance(option, list):
        kw["base"] = option
    elif isinstance(option, str):
        kw["method"] = option
    elif option is not None:
        raise LanguageError(f"the third argument must be a method (a string), a base "
                            f"configuration (a list) or a record, not {type_name(option)}")
    if "base" in kw:
        kw["base"] = vnames(kw["base"], "the base configuration")
    if pure:
        return groups.pure_braid_group(G, n, discrete=discrete, **kw)
    return groups.braid_group(G, n, discrete=discrete, **kw)


@builtin("BraidGroup")
def _braidgroup(interp, G, n, option=None):
    """BraidGroup(G, n), BraidGroup(G, n, method), BraidGroup(G, n, base)
    or BraidGroup(G, n, rec( method := "cube", base := [...] ))

    The braid group B_n(G) of n unordered robots on the graph G, as a
    presentation whose generators are motions.  Topological: computed on a
    subdivided copy of G when G needs one (GraphOfMotion(B) is that copy).
    method "kurlin" (the paper's engine, default) or "cube" (the reference);
    base, a configuration of n robots, picks the base point (and so the
    component of the configuration space: see Components)."""
    return _group(G, n, False, False, option, "BraidGroup")


@builtin("DiscreteBraidGroup")
def _dbraidgroup(interp, G, n, option=None):
    """DiscreteBraidGroup(G, n), DiscreteBraidGroup(G, n, method),
    DiscreteBraidGroup(G, n, base) or DiscreteBraidGroup(G, n, rec(...))

    pi_1 UD(G, n): the discrete configuration space of exactly the graph
    given; the options as for BraidGroup."""
    return _group(G, n, True, False, option, "DiscreteBraidGroup")


@builtin("PureBraidGroup")
def _purebraidgroup(interp, G, n, option=None):
    """PureBraidGroup(G, n), PureBraidGroup(G, n, method), PureBraidGroup(G, n, base)
    or PureBraidGroup(G, n, rec(...))

    The pure braid group P_n(G) of n ordered robots (topological); base lists
    where robot 1, robot 2, ... stand at the base point, which picks the
    component of the ordered configuration space (see Components(G, n, true));
    the options as for BraidGroup."""
    return _group(G, n, False, True, option, "PureBraidGroup")


@builtin("DiscretePureBraidGroup")
def _dpurebraidgroup(interp, G, n, option=None):
    """DiscretePureBraidGroup(G, n), DiscretePureBraidGroup(G, n, method),
    DiscretePureBraidGroup(G, n, base) or DiscretePureBraidGroup(G, n, rec(...))

    pi_1 OD(G, n) of exactly the graph given; the options as for PureBraidGroup."""
    return _group(G, n, True, True, option, "DiscretePureBraidGroup")


@builtin("Components")
def _componentsofspace(interp, G, n, ordered=False):
    """Components(G, n) or Components(G, n, true)

    The connected components of UD(G, n) (of OD(G, n) when the third argument
    is true), one representative configuration each: two configurations are
    joined by a motion exactly when they are in the same component."""
    G = want_graph(G)
    n = want_int(n, "the number of robots")
    if n < 0:
        raise LanguageError("the number of robots must be at least 0")
    if not isinstance(ordered, bool):
        raise LanguageError("the third argument (ordered) must be true or false")
    from .. import groups
    if hasattr(groups, "components"):
        # the engine's recursion: no enumeration of configurations
        reps = groups.components(G, n, ordered=ordered, discrete=True)
    else:
        from ..configuration_space import ConfigurationSpace
        X = ConfigurationSpace(G, n, ordered)
        reps = [tuple(G.name(i) for i in comp[0]) for comp in X.components()]
    return [list(c) for c in reps]


@builtin("FreeGroup")
def _freegroup(interp, *names):
    """FreeGroup(n) or FreeGroup("a", "b", ...)

    The free group on n generators (f1, f2, ...) or on the named ones.  F / [w1, ...]
    is its quotient by relators."""
    from ..presentation import Presentation
    if len(names) == 1 and is_int(names[0]):
        k = names[0]
        if not 0 <= k <= 100000:
            raise LanguageError("the number of generators must be in 0..100000")
        gens = [f"f{i}" for i in range(1, k + 1)]
    else:
        if len(names) == 1 and isinstance(names[0], list):
            names = tuple(names[0])
        gens = [want_str(x, "each generator name") for x in names]
    return Presentation(gens, [])


def quotient(P, rels):
    """GAP's F / [relators] for a presentation P.

    A braid group divided by loops that are all null-homotopic is the same
    group, so it keeps its motions; divided by any other loop it is a new
    group that is no braid group, so it keeps only the generators' names
    (its words can no longer be compared through their motions)."""
    from ..presentation import Presentation
    letters = []
    for r in want_list(rels, "the relators"):
        if not isinstance(r, GroupWord) or r.group is not P:
            raise LanguageError("each relator must be a word in the generators of the group")
        letters.append(list(r.letters))
    old = [list(r.letters) for r in P.relators]
    gens = P.generators
    from ..word_problem import has_motions, words_equal
    if gens and has_motions(P):
        if all(words_equal(P, w, ()) for w in letters):  # through the motions
            Q = Presentation(gens, old + letters, graph=P.graph, robots=P.robots,
                             ordered=P.ordered, base=P.base, rewriter=P.rewriter,
                             trace=P.trace, method=P.method, notes=P.notes)
            Q._substitution = P._substitution
            return Q
    return Presentation(P.generator_names, old + letters)


@builtin("GeneratorsOfGroup")
def _generators(interp, B):
    """GeneratorsOfGroup(B)

    The generators of the group, as words; Motion(g) is a generator's loop."""
    B = want_presentation(B)
    return [gw(B, (i + 1,)) for i in range(B.num_generators)]


@builtin("RelatorsOfFpGroup")
def _relators(interp, B):
    """RelatorsOfFpGroup(B)

    The relators of the presentation, as words in its generators."""
    B = want_presentation(B)
    return [gw(B, r.letters) for r in B.relators]


def _gap_number(x):
    """A library count (an int or math.inf) as a language value."""
    from .values import Infinity
    return Infinity if x == float("inf") else int(x)


def group_size(P):
    """Size(B) for a group: its order, or infinity."""
    return _gap_number(want_presentation(P).size())


@builtin("IsTrivial")
def _istrivial(interp, B):
    """IsTrivial(B)

    Whether the group has one element.  A braid group decides it through its
    motions (each generator's loop null-homotopic or not); another fp group
    when its abelianization is infinite or coset enumeration finishes."""
    return want_presentation(B).is_trivial()


@builtin("IsAbelian")
def _isabelian(interp, B):
    """IsAbelian(B)

    Whether the group is abelian: every two generators commute, decided
    through the motions for a braid group."""
    return want_presentation(B).is_abelian()


@builtin("IsFinite")
def _isfinite(interp, B):
    """IsFinite(B)

    Whether the group is finite.  Graph braid groups are torsion-free, so a
    braid group is finite only when it is trivial."""
    from .values import Infinity
    return group_size(B) is not Infinity


@builtin("Order")
def _order(interp, x):
    """Order(g) or Order(B)

    The order of the element g (a word), or of the group B (as Size(B)):
    an integer or infinity.  In a braid group every element but the identity
    has infinite order."""
    if isinstance(x, GroupWord):
        if type(x.group).__name__ != "Presentation":
            raise LanguageError("this word belongs to no group")
        return _gap_number(x.group.element_order(x.letters))
    if type(x).__name__ == "Presentation":
        return group_size(x)
    raise LanguageError(f"expected a word or a group, not {type_name(x)}")


@builtin("AbelianInvariants")
def _abinv(interp, B):
    """AbelianInvariants(B) or AbelianInvariants(FirstHomology(G, n))

    The abelianization of B as GAP prints it: 0 for each Z, d for each Z/d
    (prime powers), sorted; for a homology group, its invariants."""
    if type(B).__name__ == "FirstHomology":
        return [int(x) for x in B.invariants()]
    return list(want_presentation(B).abelian_invariants())


@builtin("FirstHomology")
def _homology(interp, X, n=None, ordered=False, base=None):
    """FirstHomology(G, n), FirstHomology(G, n, ordered) or FirstHomology(G, n, ordered, base)

    H_1 of the component of the configuration space UD(G, n) (OD(G, n) when
    ordered is true) that contains base, computed from its cells, independently
    of any presentation.  AbelianInvariants(H) lists it; HomologyClass(H, m)
    is the class of a loop."""
    from ..homology import FirstHomology
    if type(X).__name__ == "ConfigurationSpace":
        return FirstHomology(X, base=None if base is None else vnames(base))
    if not isinstance(ordered, bool):
        raise LanguageError("ordered must be true or false")
    if n is None:
        raise LanguageError("give a graph and a number of robots")
    return FirstHomology(want_graph(X), want_int(n, "the number of robots"), ordered,
                         base=None if base is None else vnames(base))


@builtin("HomologyClass")
def _homologyclass(interp, H, m):
    """HomologyClass(H, m)

    The class in H = FirstHomology(G, n) of the loop m (or of a word's motion):
    free coordinates first, then each torsion coordinate."""
    if type(H).__name__ != "FirstHomology":
        raise LanguageError(f"the first argument must be FirstHomology(G, n), not {type_name(H)}")
    return [int(x) for x in H.class_of(want_motion(m, "the second argument"))]


@builtin("SimplifiedFpGroup")
def _simplified(interp, B):
    """SimplifiedFpGroup(B)

    An equivalent presentation with fewer generators and relators (Tietze
    moves); surviving generators keep their motions."""
    return want_presentation(B).simplified()


@builtin("Word")
def _word(interp, B, m):
    """Word(B, m)

    The loop m (at the base configuration of B) written as a word in the
    generators of B."""
    B = want_presentation(B)
    m = want_motion(m, "the second argument")
    if B.rewriter is None and (B.graph is None or any(g.motion is None for g in B.generators)):
        # the library's "no rewriter" means nothing to a script: say what the group is
        raise LanguageError("this group cannot write loops as words: it is no braid group "
                            "(its generators carry no motions), e.g. FreeGroup(n) / [...] or "
                            "B / [...] by a loop that is not null-homotopic")
    w = B.rewrite(m)
    return gw(B, w.letters)


@builtin("LettersOfWord")
def _lettersofword(interp, w):
    """LettersOfWord(w)

    The letters of a word: i for generator i, -i for its inverse."""
    if not isinstance(w, GroupWord):
        raise LanguageError(f"expected a word, not {type_name(w)}")
    return list(w.letters)


@builtin("LetterRepAssocWord")
def _letterrepassocword(interp, w):
    """LetterRepAssocWord(w)

    GAP's name for LettersOfWord(w): i for generator i, -i for its inverse.
    LetterRepAssocWord(B.1 * B.2^-1) = [ 1, -2 ]."""
    return _lettersofword(interp, w)


@builtin("Subword")
def _subword(interp, w, i, j):
    """Subword(w, from, to)

    The word made of letters from .. to of the word w (1-based, as GAP's
    Subword): Subword(B.1^3 * B.2, 2, 4) = g1^2*g2; empty when to < from."""
    if not isinstance(w, GroupWord):
        raise LanguageError(f"expected a word, not {type_name(w)}")
    i, j = want_int(i, "Subword's second argument"), want_int(j, "Subword's third argument")
    n = len(w.letters)
    if j >= i and not (1 <= i and j <= n):
        raise LanguageError(f"letters {i} .. {j} are outside the word's 1 .. {n}")
    return GroupWord(w.letters[i - 1:j] if j >= i else (), w.group, w.names)


@builtin("WordFromLetters")
def _wordfromletters(interp, B, letters):
    """WordFromLetters(B, letters)

    The word of B with the given letters (i for generator i, -i its inverse)."""
    B = want_presentation(B)
    ls = [want_int(x, "each letter") for x in want_list(letters)]
    for x in ls:
        if x == 0 or abs(x) > B.num_generators:
            raise LanguageError(f"a letter must be +-i for a generator i in 1..{B.num_generators}")
    from .values import free_reduce
    return gw(B, free_reduce(ls))


@builtin("Description")
def _description(interp, g):
    """Description(g)

    What a generator of a braid group does, in words."""
    if not isinstance(g, GroupWord) or len(g.letters) != 1 or g.letters[0] < 0:
        raise LanguageError("Description needs a generator (an element of GeneratorsOfGroup(B))")
    return one_based(g.group.generators[g.letters[0] - 1].description or "")


@builtin("BaseConfiguration")
def _base(interp, B):
    """BaseConfiguration(B)

    The configuration where every generator's loop starts and ends."""
    B = want_presentation(B)
    return list(B.base) if B.base is not None else Fail


@builtin("Verify")
def _verify(interp, B):
    """Verify(B)

    Checks a braid group's presentation against its motions: every generator a
    loop at the base, every relator null-homotopic, the abelianization equal
    to H_1 computed from the motions.  A pass does not prove the relators
    complete: a missing commutator is not seen (compare CountHomomorphisms).
    Returns a record: ok (true when every check passed), checks (each with
    name, passed, detail) and text."""
    rep = want_presentation(B).verify()
    return _report(rep)


def _report(rep):
    """A verification report as a record: ok, the checks (name, passed,
    detail) and the report's text."""
    checks = getattr(rep, "checks", None)
    if checks is None:
        return rep
    r = Record()
    r["ok"] = bool(getattr(rep, "ok", all(c[1] for c in checks)))
    r["checks"] = [Record(name=str(c[0]), passed=bool(c[1]), detail=str(c[2])) for c in checks]
    r["text"] = str(rep)
    return r


@builtin("IsVerified")
def _isverified(interp, B):
    """IsVerified(B)

    true if every check of Verify(B) passed."""
    rep = want_presentation(B).verify()
    return bool(getattr(rep, "ok", rep.get("ok") if isinstance(rep, dict) else False))


@builtin("Trace")
def _trace(interp, B):
    """Trace(B)

    How the engine built the presentation, one line per stage."""
    return [one_based(x) for x in want_presentation(B).trace]


@builtin("GapString")
def _gapstring(interp, B):
    """GapString(B)

    The presentation as GAP input (F := FreeGroup(...);; G := F / [...];;)."""
    return want_presentation(B).gap()


@builtin("LaTeXString")
def _latexstring(interp, B):
    """LaTeXString(B)

    The presentation in LaTeX: \\langle a, b \\mid [a, b] \\rangle.
    LatexString(B) is the same."""
    return want_presentation(B).latex()


@builtin("LatexString")
def _latexstring_alias(interp, B):
    """LatexString(B)

    The same as LaTeXString(B): the presentation in LaTeX."""
    return want_presentation(B).latex()


@builtin("TikZString")
def _tikzstring(interp, G, config=None):
    """TikZString(G) or TikZString(G, config)

    The graph as a TikZ picture for a paper (\\usepackage{tikz}), laid out as
    Draw draws it, with robots at config; names are escaped for LaTeX.
    PrintTo("g.tex", TikZString(G)) writes it to a file."""
    from ..latex import tikz
    cfg = None if config is None else vnames(config, "the configuration")
    return tikz(want_graph(G), cfg)


_EXPORTABLE = ("Graph", "Motion", "Presentation")


def _interchange_error(e) -> LanguageError:
    return LanguageError(str(e))


@builtin("Export")
def _export(interp, x, path):
    """Export(x, "file.json")

    Writes a graph (braidlang-graph/1), a motion (braidlang-motion/1) or a
    presentation (braidlang-presentation/1) as JSON; Import reads it back.
    Needs file access."""
    interp.session._check_file_access("Export")
    from ..interchange import InterchangeError, export
    path = want_str(path, "the file name")
    if type(x).__name__ not in _EXPORTABLE:
        raise LanguageError(f"can only export a graph, a motion or a presentation, not {type_name(x)}")
    try:
        export(x, interp.session._resolve_out(path))
    except InterchangeError as e:
        raise _interchange_error(e) from None
    except OSError as e:
        raise LanguageError(f"cannot write {path!r}: {e.strerror or e}") from None
    return NO_VALUE


@builtin("Import")
def _import(interp, path):
    """Import("file.json")

    Reads a graph, a motion or a presentation written by Export (by the
    file's format), or an edge list ("u v" a line) from a file that is not
    JSON.  An imported presentation's generators keep their motions, but it
    cannot rewrite new loops.  Needs file access."""
    from ..interchange import import_file
    # ValueError etc.: a JSON document of the right format with wrong contents
    return _read_with(interp, "Import", path, import_file, (ValueError, KeyError, TypeError))


@builtin("ImportEdgeList")
def _importedgelist(interp, path):
    """ImportEdgeList("file.txt")

    A graph from an edge list (networkx.write_edgelist output): "u v" a line,
    further columns and # comments ignored; edge k is the k-th line.  Needs
    file access."""
    from ..interchange import read_edge_list
    return _read_with(interp, "ImportEdgeList", path, read_edge_list)


def _read_with(interp, name: str, path, reader, content_errors: tuple = ()):
    """``reader(file)`` for a builtin that reads a file, with the file access
    check and every failure turned into a language error."""
    from ..interchange import InterchangeError
    interp.session._check_file_access(name)
    path = want_str(path, "the file name")
    try:
        return reader(interp.session._resolve(path))
    except InterchangeError as e:
        raise _interchange_error(e) from None
    except OSError as e:
        raise LanguageError(f"cannot read {path!r}: {e.strerror or e}") from None
    except content_errors as e:
        raise LanguageError(f"cannot read {path!r}: {e}") from None


@builtin("JsonString")
def _jsonstring(interp, x):
    """JsonString(x)

    The JSON text of a graph, a motion or a presentation (the document Export writes)."""
    if type(x).__name__ not in _EXPORTABLE:
        raise LanguageError(f"expected a graph, a motion or a presentation, not {type_name(x)}")
    from ..interchange import InterchangeError, to_json
    try:
        return json.dumps(to_json(x))
    except InterchangeError as e:
        raise _interchange_error(e) from None


@builtin("CountHomomorphisms")
def _counthom(interp, B, target="S3"):
    """CountHomomorphisms(B) or CountHomomorphisms(B, "Z2" | "Z3" | "S3")

    The number of homomorphisms from B onto the small group (an invariant
    that tells presentations apart)."""
    return int(want_presentation(B).count_homomorphisms(want_str(target, "the target group")))


# ------------------------------------------------- configuration spaces
@builtin("ConfigurationSpace")
def _confspace(interp, G, n, ordered=False):
    """ConfigurationSpace(G, n) or ConfigurationSpace(G, n, true)

    The cube complex UD(G, n) (OD(G, n) when the third argument is true)."""
    from ..configuration_space import ConfigurationSpace
    if not isinstance(ordered, bool):
        raise LanguageError("the third argument (ordered) must be true or false")
    return ConfigurationSpace(want_graph(G), want_int(n, "the number of robots"), ordered)


def _space(X, n=None, ordered=False):
    if type(X).__name__ == "ConfigurationSpace":
        return X
    from ..configuration_space import ConfigurationSpace
    if n is None:
        raise LanguageError("give a configuration space, or a graph and a number of robots")
    if not isinstance(ordered, bool):
        raise LanguageError("ordered must be true or false")
    return ConfigurationSpace(want_graph(X), want_int(n, "the number of robots"), ordered)


@builtin("EulerCharacteristic")
def _euler(interp, X, n=None, ordered=False):
    """EulerCharacteristic(G, n), EulerCharacteristic(G, n, true) or EulerCharacteristic(X)

    The Euler characteristic of UD(G, n) (of OD(G, n) when ordered is true)."""
    return int(_space(X, n, ordered).euler_characteristic())


@builtin("CellCounts")
def _cellcounts(interp, X, n=None, ordered=False):
    """CellCounts(G, n) or CellCounts(X)

    The numbers of 0-cells, 1-cells, ... of the configuration space."""
    return [int(c) for c in _space(X, n, ordered).cell_counts()]


@builtin("NumberOfConfigurations")
def _nconfigs(interp, X, n=None, ordered=False):
    """NumberOfConfigurations(G, n) or NumberOfConfigurations(X)

    The number of configurations (0-cells) of the configuration space."""
    return int(_space(X, n, ordered).num_configurations())


@builtin("Dimension")
def _dimension(interp, X, n=None, ordered=False):
    """Dimension(X) or Dimension(G, n)

    The dimension of the configuration space (the most robots that can move at once)."""
    return int(_space(X, n, ordered).dimension())


@builtin("IsLightPlanar")
def _islightplanar(interp, G):
    """IsLightPlanar(G)

    true if G is light planar in the sense of the paper: connected, planar,
    and every cycle C has an edge h such that no cycle of G - Nbhd(h) meets C;
    then B_2(G) has a presentation whose relators are all commutators of
    motions along disjoint cycles (the paper's cor:2pointGroups).  The paper
    conjectures the converse (ConjectureTable, FindCommutatorPresentation)."""
    from ..light_planar import is_light_planar
    return bool(is_light_planar(want_graph(G)))


@builtin("IsBuildableAsInChooseEdge")
def _isbuildable(interp, G):
    """IsBuildableAsInChooseEdge(G)

    true if G can be built as in the paper's lem:ChooseEdge: a spanning tree,
    then edges h_1, h_2, ... such that in the graph G_i built so far h_i lies
    on a cycle that meets no cycle of G_i - Nbhd(h_i), and all cycles of
    G_i - Nbhd(h_i) lie in one of its components.  Not invariant under
    subdivision: IsBuildableAsInChooseEdge(CompleteGraph(4)) is true, with
    every edge halved it is false."""
    from ..light_planar import is_buildable
    return bool(is_buildable(want_graph(G)))


@builtin("ChooseEdgeOrder")
def _chooseedgeorder(interp, G):
    """ChooseEdgeOrder(G)

    G rebuilt by the steps of lem:ChooseEdge (ConstructionSteps shows them;
    vertex names kept), or fail if G cannot be built that way."""
    from ..light_planar import choose_edge_order
    H = choose_edge_order(want_graph(G))
    return Fail if H is None else H


@builtin("IsCommutator")
def _iscommutator(interp, w):
    """IsCommutator(w)

    true if the word w is a commutator x*y*x^-1*y^-1 of two elements of the
    free group on the generators (Wicks' theorem; relators of a presentation
    are words in its free group)."""
    if not isinstance(w, GroupWord):
        raise LanguageError(f"expected a word, not {type_name(w)}")
    from ..conjecture import is_commutator
    return bool(is_commutator(list(w.letters)))


@builtin("FindCommutatorPresentation")
def _findcommutator(interp, G, n=2):
    """FindCommutatorPresentation(G) or FindCommutatorPresentation(G, n)

    A presentation of the topological braid group B_n(G) (n = 2 by default)
    whose relators are all commutators, found by trying edge orders in the
    engine; fail if none of the orders tried gives one (always fail when
    H_1 has torsion)."""
    from ..conjecture import search_commutator_presentation
    n = want_int(n, "the number of robots")
    if n < 1:
        raise LanguageError("the number of robots must be at least 1")
    P = search_commutator_presentation(want_graph(G), n)
    return Fail if P is None else P


@builtin("ConjectureTable")
def _conjecturetable(interp, k, n=2):
    """ConjectureTable(k) or ConjectureTable(k, n)

    For every connected simple graph of the graph atlas with at most k <= 7
    vertices and a vertex of degree >= 3: a record with atlas (its index),
    graph, edges, planar, light (fail when not planar), buildable (as in
    lem:ChooseEdge), found (an all-commutator presentation of B_n found) and
    h1 (the abelian invariants).  k = 5 takes a few seconds, k = 6 minutes."""
    from ..conjecture import atlas_graphs, conjecture_table
    k = want_int(k, "the number of vertices")
    if not 1 <= k <= 7:
        raise LanguageError("the graph atlas has graphs of 1..7 vertices; k must be in 1..7")
    n = want_int(n, "the number of robots")
    if n < 1:
        raise LanguageError("the number of robots must be at least 1")
    graphs = dict(atlas_graphs(k))
    out = []
    for r in conjecture_table(k, n):
        out.append(Record(atlas=r.index, graph=graphs[r.index],
                          edges=[[str(a), str(b)] for a, b in r.edges],
                          planar=bool(r.planar), light=Fail if r.light is None else bool(r.light),
                          buildable=bool(r.buildable), found=bool(r.found),
                          h1=[int(x) for x in r.h1]))
    return out


# ------------------------------------------------------------- pictures
_DRAW_OPTIONS = {"edge_labels": bool, "vertex_labels": bool, "subdivision_labels": bool,
                 "title": str, "width": int, "height": int}


@builtin("Draw")
def _draw(interp, x, *args):
    """Draw(G, "file.svg"), Draw(G, config, "file.svg") or Draw(G, "file.svg", config),
    each with an options record last: rec( edge_labels := true, title := "..." )

    Draws a graph (with robots at config) to an SVG or PNG file (by its
    suffix).  Options: edge_labels, vertex_labels, subdivision_labels (true or
    false), title, width, height.  Needs file access."""
    interp.session._check_file_access("Draw")
    G = want_graph(x)
    path, cfg, kw = None, None, {}
    for a in args:
        if isinstance(a, str) and path is None:
            path = a
        elif isinstance(a, (list, Range)) and cfg is None:
            cfg = vnames(a, "the configuration")
        elif isinstance(a, Record):
            kw.update(options_record(a, _DRAW_OPTIONS, "Draw"))
        else:
            raise LanguageError("usage: Draw(G, \"file.svg\"), Draw(G, config, \"file.svg\") or "
                                "Draw(G, \"file.svg\", config), with an options record last")
    if path is None:
        raise LanguageError("Draw needs a file name (\"picture.svg\" or \"picture.png\")")
    from ..draw import draw
    with _writing(path):
        draw(G, interp.session._resolve_out(path), cfg, edge_base=1, **kw)
    return NO_VALUE


@contextmanager
def _writing(path: str):
    """An OSError while a picture is written, as a language error naming the file."""
    try:
        yield
    except OSError as e:
        raise LanguageError(f"cannot write {path!r}: {e.strerror or e}") from None


@builtin("Animate")
def _animate(interp, m, path):
    """Animate(m, "file.svg") or Animate(m, "file.gif")

    An animated picture of the motion (SVG, or GIF by the file name).  Needs file access."""
    interp.session._check_file_access("Animate")
    from .. import animate
    path = want_str(path, "the file name")
    out = interp.session._resolve_out(path)
    m = want_motion(m)
    with _writing(path):  # edges numbered as the language numbers them
        if path.lower().endswith(".gif"):
            animate.gif(m, out, edge_base=1)
        else:
            animate.animate(m, out, edge_base=1)
    return NO_VALUE


@builtin("GeneratorSheet")
def _sheet(interp, B, path):
    """GeneratorSheet(B, "file.svg")

    One picture per generator of the braid group B, showing its motion.  Needs file access."""
    interp.session._check_file_access("GeneratorSheet")
    from .. import animate
    B = want_presentation(B)
    path = want_str(path, "the file name")
    with _writing(path):
        animate.generator_sheet(B, interp.session._resolve_out(path), edge_base=1)
    return NO_VALUE

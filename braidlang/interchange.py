"""Files for every library value: JSON documents for graphs, motions and
presentations, and networkx-readable edge lists.

Three formats, told apart by their ``"format"`` key (INTERFACES.md):

- ``braidlang-graph/1``: ``vertices``, ``edges`` (name pairs, edge i is the
  i-th pair, directed as written), ``steps`` (the construction history, so the
  engine can replay it) and, for a subdivision or a subgraph, ``origin`` and
  ``parent`` (the parent graph's document without its own format key); for
  a graph grown by steps from a subdivision or subgraph, ``grown_from``: how
  many vertices, edges and steps that first part has, with its ``origin`` and
  ``parent`` (the engine's construction order follows it: ``default_order``);
- ``braidlang-motion/1``: ``graph``, ``robots``, ``ordered``, ``configs``,
  ``edges`` (as ``Motion.to_json``: an edge index per step, ``[index, -1]`` for
  a loop edge run backwards);
- ``braidlang-presentation/1``: ``Presentation.to_json``, with the full graph
  document in ``graph`` (a superset of what INTERFACES.md requires).

Documents round-trip exactly: ``to_json(from_json(d)) == d``.  A document
without a ``format`` that has ``nodes`` and ``edges`` (or ``links``) is
networkx's node-link JSON (``nx.node_link_data``), read as a graph.

>>> from braidlang.graph import Graph
>>> G = Graph.segment("a", "v", "b").add_hanging_edge("v", "c")
>>> d = graph_to_json(G)
>>> d["steps"]
[['segment', 'a', 'v', 'b'], ['add_hanging_edge', 'v', 'c']]
>>> H = graph_from_json(d)
>>> H == G, H.steps == G.steps
(True, True)
>>> read_edge_list("a v\\nv b  # a comment\\nv c {'weight': 2}\\n").edges
(('a', 'v'), ('v', 'b'), ('v', 'c'))
"""
from __future__ import annotations

import json
import os
from typing import Any, Iterable

from .english import counted
from .graph import Graph, GraphError, Step
from .motion import Motion, _is_int, excerpt
from .presentation import _quoted

GRAPH_FORMAT = "braidlang-graph/1"
MOTION_FORMAT = "braidlang-motion/1"
PRESENTATION_FORMAT = "braidlang-presentation/1"

# (arguments, new vertices, new edges) of each construction step but segment;
# from_edges builds whatever the later steps do not
_STEP_SIZES = {"add_vertex": (1, 1, 0), "add_hanging_edge": (2, 1, 1),
               "stretch_hanging_edge": (2, 1, 1), "close_cycle": (2, 0, 1), "add_edge": (2, 0, 1)}


class InterchangeError(ValueError):
    """A document or file that cannot be read as a braidlang value; the message says why."""


# ------------------------------------------------------------------ graphs
def graph_to_json(graph: Graph, *, parent: bool = True) -> dict:
    """The ``braidlang-graph/1`` document of a graph.

    Each step is ``[kind, arg, ...]``; ``parent=False`` leaves out the parent
    graph of a subdivision or subgraph (and ``origin``).

    >>> graph_to_json(Graph.segment("a", "b").subdivide(2))["origin"]
    [0, 0]
    """
    d: dict[str, Any] = {"format": GRAPH_FORMAT, **_graph_body(graph, parent)}
    return d


def _graph_body(graph: Graph, parent: bool) -> dict:
    d: dict[str, Any] = {"vertices": list(graph.vertices),
                         "edges": [list(e) for e in graph.edges],
                         "steps": [[s.kind, *s.args] for s in graph.steps]}
    if parent and graph.parent is not None and graph.origin is not None:
        d["origin"] = list(graph.origin)
        d["parent"] = _graph_body(graph.parent, True)
    base = graph._cache.get("base")  # the subdivision this graph was grown from (Graph._extend)
    if parent and base is not None and base.parent is not None and base.origin is not None:
        d["grown_from"] = {"vertices": base.num_vertices, "edges": base.num_edges,
                           "steps": len(base.steps), "origin": list(base.origin),
                           "parent": _graph_body(base.parent, True)}
    return d


def _grown_from(G: Graph, d: Any) -> Graph:
    """The first part of G that a ``grown_from`` entry describes."""
    if not isinstance(d, dict):
        raise InterchangeError("grown_from must be a JSON object")
    for key in ("vertices", "edges", "steps", "parent", "origin"):
        if key not in d:
            raise InterchangeError(f"grown_from needs {key!r}")
    k, m, s = d["vertices"], d["edges"], d["steps"]
    origin = _list(d["origin"], "grown_from: 'origin'")
    if not all(_is_int(x) for x in (k, m, s, *origin)):  # as graph_from_json reads 'origin'
        raise InterchangeError("grown_from: vertices, edges, steps and origin must be integers")
    parent = graph_from_json(d["parent"])
    if not (0 <= k <= G.num_vertices and 0 <= m <= G.num_edges and 1 <= s <= len(G.steps)):
        raise InterchangeError("grown_from: more vertices, edges or steps than the graph has")
    if len(origin) != m or not all(0 <= x < parent.num_edges for x in origin):
        raise InterchangeError("grown_from: origin must give, for each edge, an edge index of the parent")
    return Graph(G.vertices[:k], G.edges[:m], G.steps[:s], origin=origin, parent=parent)


def graph_from_json(d: dict) -> Graph:
    """The graph of a ``braidlang-graph/1`` document (or of the ``graph`` part of
    a motion or presentation document, where ``format`` and ``steps`` may be
    missing).  When the steps are the paper's construction steps they are
    replayed, and they must build exactly the listed vertices and edges.

    >>> graph_from_json({"vertices": ["a", "b"], "edges": [["a", "b"]]}).steps
    (Step(kind='from_edges', args=()),)
    """
    if not isinstance(d, dict):
        raise InterchangeError(f"a graph document must be a JSON object, not {type(d).__name__}")
    fmt = d.get("format", GRAPH_FORMAT)
    if fmt != GRAPH_FORMAT:
        raise InterchangeError(f"not a {GRAPH_FORMAT} document (format is {fmt!r})")
    for key in ("vertices", "edges"):
        if key not in d:
            raise InterchangeError(f"a graph document needs {key!r}")
    # a string or a number would be read (or fail) element by element otherwise
    vertices = [_str(v, "a vertex name") for v in _list(d["vertices"], "'vertices'")]
    edges = [_pair(e) for e in _list(d["edges"], "'edges'")]
    steps = [_step(s) for s in _list(d.get("steps", [["from_edges"]]), "'steps'")]
    parent = origin = None
    if d.get("parent") is not None:
        parent = graph_from_json(d["parent"])
        origin = _list(d.get("origin", []), "'origin'")
        if (len(origin) != len(edges)
                or not all(_is_int(k) and 0 <= k < parent.num_edges for k in origin)):
            raise InterchangeError("origin must give, for each edge, an edge index of the parent")
    try:
        G = _replay(vertices, edges, steps)
    except GraphError as e:
        raise InterchangeError(f"bad graph: {e}") from None
    if parent is not None:
        G = Graph(G.vertices, G.edges, G.steps, origin=origin, parent=parent)
    if d.get("grown_from") is not None:
        G._cache["base"] = _grown_from(G, d["grown_from"])
    return G


def _replay(vertices: list[str], edges: list[tuple[str, str]], steps: list[Step]) -> Graph:
    """The graph the construction steps build (a leading ``from_edges`` step
    builds what the later steps do not), checked to be these vertices and edges.

    Each Graph step copies the graph, so replaying with them is quadratic (10 s
    for 3000 steps); the preconditions are checked here in one pass instead, and
    only a document that fails them is replayed step by step, for Graph's own
    error message."""
    nv = ne = 0
    for s in steps:
        if s.kind == "segment":
            nv, ne = nv + len(s.args), ne + max(len(s.args) - 1, 0)
        elif s.kind in _STEP_SIZES:
            _, a, b = _STEP_SIZES[s.kind]
            nv, ne = nv + a, ne + b
        elif s.kind != "from_edges":
            raise InterchangeError(f"unknown construction step {s.kind!r}")
    if any(s.kind == "from_edges" for s in steps[1:]):
        raise InterchangeError("only the first step can be 'from_edges'")
    k, m = 0, 0
    if steps and steps[0].kind == "from_edges":
        k, m = len(vertices) - nv, len(edges) - ne
        if k < 0 or m < 0:
            raise InterchangeError("the steps add more vertices or edges than the graph has")
    if not _steps_hold(vertices, edges, steps, k, m):
        return _replay_slowly(vertices, edges, steps, k, m)
    return Graph(vertices, edges, steps)


def _steps_hold(vertices, edges, steps, k: int, m: int) -> bool:
    """Whether the steps' preconditions hold (as in :mod:`braidlang.graph`) and
    they build exactly ``vertices`` and ``edges``."""
    where: dict[str, int] = {}
    comp: list[int] = []  # union-find over vertex indices, for close_cycle
    deg: list[int] = []

    def find(i: int) -> int:
        while comp[i] != i:
            comp[i] = comp[comp[i]]
            i = comp[i]
        return i

    def new(v: str) -> bool:
        if v in where or len(where) >= len(vertices) or vertices[len(where)] != v:
            return False
        where[v] = len(where)
        comp.append(len(comp))
        deg.append(0)
        return True

    ne = 0

    def edge(u: str, v: str) -> bool:
        nonlocal ne
        if ne >= len(edges) or edges[ne] != (u, v) or u not in where or v not in where:
            return False
        ne += 1
        i, j = where[u], where[v]
        deg[i] += 1
        deg[j] += 1
        comp[find(i)] = find(j)
        return True

    if not all(new(v) for v in vertices[:k]) or not all(edge(u, v) for u, v in edges[:m]):
        return False
    for s in steps[1:] if steps and steps[0].kind == "from_edges" else steps:
        a = s.args
        if s.kind == "segment":
            ok = len(a) >= 1 and all(new(v) for v in a) and all(edge(u, v) for u, v in zip(a, a[1:]))
        elif len(a) != _STEP_SIZES[s.kind][0]:
            ok = False
        elif s.kind == "add_vertex":
            ok = new(a[0])
        elif s.kind == "add_hanging_edge":
            ok = a[0] in where and deg[where[a[0]]] >= 2 and new(a[1]) and edge(a[0], a[1])
        elif s.kind == "stretch_hanging_edge":
            ok = a[0] in where and deg[where[a[0]]] == 1 and new(a[1]) and edge(a[0], a[1])
        elif s.kind == "close_cycle":
            ok = (a[0] in where and a[1] in where and find(where[a[0]]) == find(where[a[1]])
                  and edge(a[0], a[1]))
        else:  # add_edge
            ok = edge(a[0], a[1])
        if not ok:
            return False
    return len(where) == len(vertices) and ne == len(edges)


def _replay_slowly(vertices, edges, steps, k: int, m: int) -> Graph:
    if steps and steps[0].kind == "from_edges":
        G = Graph(vertices[:k], edges[:m], steps[:1])
        rest = steps[1:]
    else:
        G = Graph.empty()
        rest = steps
    for s in rest:
        G = _apply(G, s)
    if G.vertices != tuple(vertices) or G.edges != tuple(edges):
        raise InterchangeError("the construction steps do not build the listed vertices and edges")
    return G


def _apply(G: Graph, s: Step) -> Graph:
    if s.kind == "segment":
        return G.add_segment(*s.args)
    if len(s.args) != _STEP_SIZES[s.kind][0]:
        raise InterchangeError(f"step {s.kind!r} has the wrong number of vertices: {list(s.args)}")
    return getattr(G, s.kind)(*s.args)


def _step(s) -> Step:
    if isinstance(s, dict):  # also accept {"kind": ..., "args": [...]}
        s = [s.get("kind"), *_list(s.get("args", []), "a step's 'args'")]
    if not isinstance(s, list) or not s or not isinstance(s[0], str):
        raise InterchangeError(f"a step must be [kind, vertex, ...], not {s!r}")
    return Step(s[0], tuple(_str(a, "a step's vertex") for a in s[1:]))


def _list(x, what: str) -> list:
    if not isinstance(x, (list, tuple)):
        raise InterchangeError(f"{what} must be a list, not {excerpt(x)}")
    return list(x)


def _str(x, what: str) -> str:
    if not isinstance(x, str):
        raise InterchangeError(f"{what} must be a string, not {x!r}")
    return x


def _pair(e) -> tuple[str, str]:
    if not isinstance(e, (list, tuple)) or len(e) != 2:
        raise InterchangeError(f"an edge must be a pair of vertex names, not {e!r}")
    return (_str(e[0], "an edge's end"), _str(e[1], "an edge's end"))


# ----------------------------------------------------------------- motions
def motion_to_json(motion: Motion) -> dict:
    """The ``braidlang-motion/1`` document of a motion.

    >>> from braidlang.families import star
    >>> d = motion_to_json(Motion(star(3), ["1"], [1, 2]))
    >>> d["robots"], d["configs"], d["edges"]
    (1, [['1'], ['v'], ['2']], [0, 1])
    """
    return {"format": MOTION_FORMAT, "graph": _graph_body(motion.graph, True),
            "robots": motion.robots, "ordered": motion.ordered, **motion.to_json()}


def motion_from_json(d: dict, graph: Graph | None = None) -> Motion:
    """The motion of a ``braidlang-motion/1`` document (on ``graph`` when given,
    which must have the same vertices and edges as the document's; the
    document may then leave out its own).  Every field is checked: an
    :class:`InterchangeError` names the first one missing or wrong."""
    fmt = d.get("format") if isinstance(d, dict) else None
    if fmt != MOTION_FORMAT:
        raise InterchangeError(f"not a {MOTION_FORMAT} document (format is {fmt!r})")
    missing = [k for k in ("robots", "ordered", "configs") if k not in d]
    if d.get("graph") is None and graph is None:
        missing.insert(0, "graph")
    if missing:  # "edges" may be left out (Motion.from_json), so it is not asked for
        raise InterchangeError("bad motion: a motion document needs 'graph', 'robots', 'ordered' "
                               f"and 'configs'; this one has no {_quoted(missing)}")
    robots, ordered = d["robots"], d["ordered"]
    if not _is_int(robots) or robots < 0:
        raise InterchangeError(f"bad motion: 'robots' must be an integer >= 0, "
                               f"not {excerpt(robots)}")
    if not isinstance(ordered, bool):
        raise InterchangeError(f"bad motion: 'ordered' must be true or false, "
                               f"not {excerpt(ordered)}")
    try:
        G = graph_from_json(d["graph"]) if d.get("graph") is not None else None
    except InterchangeError as e:
        raise InterchangeError(f"bad motion: 'graph': {e}") from None
    if graph is not None:
        if G is not None and G != graph:
            raise InterchangeError("the motion's graph is not the given graph")
        G = graph
    from .motion import MotionError
    try:
        m = Motion.from_json(G, d, ordered)
    except (MotionError, GraphError) as e:
        raise InterchangeError(f"bad motion: {e}") from None
    if robots != m.robots:
        raise InterchangeError(f"bad motion: the document says {counted(robots, 'robot')}, "
                               f"but its configurations have {m.robots}")
    return m


# ----------------------------------------------------------- presentations
def presentation_to_json(P) -> dict:
    """``P.to_json()`` with the full graph document (steps, parent) in ``graph``."""
    d = P.to_json()
    if P.graph is not None:
        d["graph"] = _graph_body(P.graph, True)
    return d


def presentation_from_json(d: dict):
    """A presentation from its document; motions live on the graph rebuilt with
    its history and parent (so a topological group's pictures still show the
    original vertices)."""
    from .presentation import Presentation, PresentationError
    try:  # it checks the document against the format
        P = Presentation.from_json(d)
    except PresentationError as e:
        raise InterchangeError(f"bad presentation: {e}") from None
    if d["graph"] is not None:
        try:  # the history and parent, which Presentation.from_json leaves out
            G = graph_from_json(d["graph"])
        except InterchangeError as e:
            raise InterchangeError(f"bad presentation: 'graph': {e}") from None
        P.graph = G
        for g in P.generators:  # rebind each motion to the graph with its history
            if g.motion is not None:
                g.motion = Motion(G, g.motion.start_idx, g.motion.word, P.ordered, check=False)
    return P


# ---------------------------------------------------------------- dispatch
def to_json(value) -> dict:
    """The document of a graph, motion or presentation."""
    if isinstance(value, Graph):
        return graph_to_json(value)
    if isinstance(value, Motion):
        return motion_to_json(value)
    if type(value).__name__ == "Presentation":
        return presentation_to_json(value)
    if type(value).__module__.startswith("networkx"):  # both classes are called Graph
        raise InterchangeError(f"cannot export a networkx {type(value).__name__}: make it a "
                               "braidlang Graph first, with Graph(g)")
    raise InterchangeError(f"cannot export {type(value).__name__}: only graphs, motions and "
                           "presentations")


def from_json(d: dict):
    """The value of a document, by its ``format``; a document without one
    that has ``nodes`` and ``edges`` (or ``links``) is networkx's node-link
    JSON of a graph (:func:`node_link_graph`)."""
    if not isinstance(d, dict):
        raise InterchangeError(f"a braidlang document must be a JSON object with a 'format', "
                               f"not {excerpt(d)}")
    fmt = d.get("format")
    if fmt is None and "nodes" in d and ("edges" in d or "links" in d):
        return node_link_graph(d)
    if fmt == GRAPH_FORMAT:
        return graph_from_json(d)
    if fmt == MOTION_FORMAT:
        return motion_from_json(d)
    if fmt == PRESENTATION_FORMAT:
        return presentation_from_json(d)
    raise InterchangeError(f"unknown document format {fmt!r}: expected {GRAPH_FORMAT}, "
                           f"{MOTION_FORMAT} or {PRESENTATION_FORMAT}")


def node_link_graph(d: dict) -> Graph:
    """The graph of networkx's node-link JSON (``nx.node_link_data(g)``,
    with its edges under ``"edges"``, or ``"links"`` as networkx wrote
    before 3.4), as ``Graph(nx.node_link_graph(d))``: vertex names are the
    node ids as strings (a JSON list ``[0, 1]`` is the tuple ``(0, 1)``).

    >>> import networkx as nx
    >>> node_link_graph(nx.node_link_data(nx.path_graph(3), edges="edges")).edges
    (('0', '1'), ('1', '2'))
    """
    import networkx as nx
    key = "edges" if "edges" in d else "links"
    try:
        g = nx.node_link_graph(d, edges=key)
    except (KeyError, TypeError, ValueError, nx.NetworkXError) as e:
        raise InterchangeError(f"bad networkx node-link document: {type(e).__name__}: {e}") from None
    try:
        return Graph(g)
    except GraphError as e:
        raise InterchangeError(f"bad networkx node-link document: {e}") from None


def dumps(value) -> str:
    """The JSON text of a value's document (deterministic: keys in a fixed order)."""
    return json.dumps(to_json(value), indent=1) + "\n"


def export(value, path: str | os.PathLike) -> dict:
    """Write a graph, motion or presentation to ``path`` as JSON; returns the document."""
    d = to_json(value)
    with open(path, "w", encoding="utf-8") as f:
        f.write(json.dumps(d, indent=1) + "\n")
    return d


def import_file(path: str | os.PathLike):
    """Read a file written by :func:`export` (dispatching on ``format``); a file
    that is not JSON and not named ``.json`` is read as an edge list."""
    with open(path, encoding="utf-8") as f:
        text = f.read()
    try:
        d = json.loads(text)
    except ValueError as e:
        if str(path).lower().endswith(".json"):
            raise InterchangeError(f"{os.fspath(path)!r} is not JSON: {e}") from None
        return read_edge_list(text)
    return from_json(d)


# -------------------------------------------------------------- edge lists
def read_edge_list(source: str | os.PathLike | Iterable[str], *, comments: str = "#",
                   delimiter: str | None = None) -> Graph:
    """A graph from a networkx edge list (``networkx.write_edgelist`` output):
    ``u v`` per line, then optional data (a dict literal or plain columns, both
    ignored), ``comments`` to the end of a line skipped, blank lines skipped.

    ``source`` is a file name, the text itself (when it has a newline or names
    no file), or an iterable of lines.  Edge i is the i-th line and vertices come
    in order of first appearance; a line ``u u`` is a loop, a repeated line a
    multiple edge.

    A one-line string that names no file but looks like a file name (a
    directory separator, or a suffix such as ``.txt``) is a missing file, not
    the text ``u v``: ``"data/my graph.txt"`` must not become the edge
    ``data/my - graph.txt``.

    >>> read_edge_list(["1 2", "2 3", "3 1", "1 1"]).is_loop(3)
    True
    >>> read_edge_list("no such dir/g.edgelist")
    Traceback (most recent call last):
    ...
    braidlang.interchange.InterchangeError: cannot read the edge list 'no such dir/g.edgelist': no such file
    """
    # networkx.parse_edgelist reads the same lines but returns the edges grouped
    # by node and may flip their direction, and our edges are ordered and
    # directed (edge i is the i-th pair), so the few lines are parsed here.
    if isinstance(source, str) and "\n" not in source and not os.path.isfile(source) \
            and _looks_like_a_path(source):
        raise InterchangeError(f"cannot read the edge list {source!r}: "
                               + ("it is a directory" if os.path.isdir(source) else "no such file"))
    if isinstance(source, os.PathLike) or (isinstance(source, str) and "\n" not in source
                                           and os.path.isfile(source)):
        with open(source, encoding="utf-8") as f:
            lines = f.read().splitlines()
    elif isinstance(source, str):
        lines = source.splitlines()
    else:
        lines = list(source)
    vertices: dict[str, None] = {}
    edges: list[tuple[str, str]] = []
    for n, line in enumerate(lines, 1):
        if comments:
            line = line.split(comments, 1)[0]
        parts = line.strip().split(delimiter)
        parts = [p.strip() for p in parts if p.strip()]
        if not parts:
            continue
        if len(parts) < 2:
            raise InterchangeError(f"edge list line {n}: expected two vertices, got {line.strip()!r}")
        u, v = parts[0], parts[1]
        vertices.setdefault(u)
        vertices.setdefault(v)
        edges.append((u, v))
    return Graph.from_edges(list(vertices), edges)


# suffixes of edge-list files (networkx writes whatever name it is given)
_EDGE_LIST_SUFFIXES = (".txt", ".edgelist", ".edges", ".el", ".csv", ".tsv", ".dat", ".json")


def _looks_like_a_path(text: str) -> bool:
    """Whether a one-line string is meant as a file name rather than as an edge list."""
    t = text.strip()
    if not t or t.startswith("#"):
        return False
    return (os.sep in t or (os.altsep is not None and os.altsep in t)
            or t.lower().endswith(_EDGE_LIST_SUFFIXES) or os.path.isdir(t))


def write_edge_list(graph: Graph, path: str | os.PathLike | None = None) -> str:
    """The graph as an edge list ``u v`` per line (isolated vertices are lost,
    as in networkx); written to ``path`` when given."""
    graph = Graph(graph) if type(graph).__module__.startswith("networkx") else graph
    bad = [v for v in graph.vertices if not v or any(c.isspace() for c in v) or "#" in v]
    if bad:
        raise InterchangeError(f"vertex names with spaces or '#' cannot go in an edge list: {bad[:3]}")
    text = "".join(f"{u} {v}\n" for u, v in graph.edges)
    if path is not None:
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
    return text

"""JSON documents of graphs, motions and presentations round-trip exactly;
edge lists read as networkx reads them."""
from __future__ import annotations

import io
import json
from collections import Counter

import networkx as nx
import pytest
from hypothesis import HealthCheck, given, settings, strategies as st

from braidlang.families import cycle, random_multigraph, star, theta, complete_graph
from braidlang.graph import Graph, GraphError, Step
from braidlang.interchange import (GRAPH_FORMAT, MOTION_FORMAT, PRESENTATION_FORMAT, InterchangeError,
                                   dumps, export, from_json, graph_from_json, graph_to_json,
                                   import_file, motion_from_json, motion_to_json, read_edge_list,
                                   to_json, write_edge_list)
from braidlang.interchange import _replay_slowly
from braidlang.motion import Motion


def through_text(d: dict) -> dict:
    """What a reader of the file gets."""
    return json.loads(json.dumps(d))


def same_graph(a: Graph, b: Graph) -> bool:
    """Equal with everything a document keeps: history, origin and parent chain."""
    if a.vertices != b.vertices or a.edges != b.edges or a.steps != b.steps:
        return False
    if (a.parent is None) != (b.parent is None):
        return False
    return a.parent is None or (a.origin == b.origin and same_graph(a.parent, b.parent))


def built_graph() -> Graph:
    return (Graph.segment("a", "v", "b").add_hanging_edge("v", "c").stretch_hanging_edge("c", "d")
            .close_cycle("a", "d").add_edge("b", "d").add_vertex("z"))


# ------------------------------------------------------------------ graphs
def test_graph_document_lists_the_steps():
    d = graph_to_json(built_graph())
    assert d == {"format": GRAPH_FORMAT,
                 "vertices": ["a", "v", "b", "c", "d", "z"],
                 "edges": [["a", "v"], ["v", "b"], ["v", "c"], ["c", "d"], ["d", "a"][::-1], ["b", "d"]],
                 "steps": [["segment", "a", "v", "b"], ["add_hanging_edge", "v", "c"],
                           ["stretch_hanging_edge", "c", "d"], ["close_cycle", "a", "d"],
                           ["add_edge", "b", "d"], ["add_vertex", "z"]]}


def test_graph_replays_its_steps():
    G = built_graph()
    H = graph_from_json(through_text(graph_to_json(G)))
    assert same_graph(G, H)
    assert [s.kind for s in H.steps][:2] == ["segment", "add_hanging_edge"]


def test_from_edges_then_steps():
    G = Graph.from_edges(["x", "y"], [("x", "y"), ("y", "x")]).add_edge("x", "x").add_vertex("w")
    d = through_text(graph_to_json(G))
    assert d["steps"] == [["from_edges"], ["add_edge", "x", "x"], ["add_vertex", "w"]]
    assert same_graph(graph_from_json(d), G)


def test_steps_must_build_the_listed_graph():
    d = graph_to_json(built_graph())
    d["edges"][0] = ["v", "a"]
    with pytest.raises(InterchangeError, match="do not build"):
        graph_from_json(d)
    d = graph_to_json(built_graph())
    d["steps"][1] = ["add_hanging_edge", "a", "c"]  # a is hanging: the precondition fails
    with pytest.raises(InterchangeError, match="degree at least 2"):
        graph_from_json(d)


KINDS = ["segment", "add_vertex", "add_hanging_edge", "stretch_hanging_edge", "close_cycle", "add_edge"]
names = st.sampled_from(list("abcdefgh"))
steps = st.lists(st.tuples(st.sampled_from(KINDS), st.lists(names, min_size=1, max_size=3)), max_size=12)


def build(plan, prefix: bool) -> Graph:
    """The graph of the steps of ``plan`` that Graph accepts (the others are skipped)."""
    G = Graph.from_edges(["x", "y"], [("x", "y"), ("y", "y")]) if prefix else Graph.empty()
    for kind, args in plan:
        try:
            G = G.add_segment(*args) if kind == "segment" else getattr(G, kind)(*args[:2 - (kind == "add_vertex")])
        except (GraphError, TypeError):
            pass
    return G


@settings(max_examples=150, deadline=None)
@given(steps, st.booleans(), st.integers(0, 11), st.sampled_from(KINDS), st.lists(names, max_size=3))
def test_fast_replay_agrees_with_graph(plan, prefix, at, kind, args):
    """The one-pass check of the steps accepts exactly what replaying them with
    Graph's own methods accepts, on valid histories and on corrupted ones."""
    G = build(plan, prefix)
    d = graph_to_json(G)
    assert same_graph(graph_from_json(d), G)
    if d["steps"]:
        d["steps"][at % len(d["steps"])] = [kind, *args]
    k, m = _prefix_sizes(d)
    try:
        slow = _replay_slowly(list(d["vertices"]), [tuple(e) for e in d["edges"]],
                              [Step(s[0], tuple(s[1:])) for s in d["steps"]], k, m)
    except (GraphError, InterchangeError, TypeError, IndexError):
        slow = None
    if k < 0 or m < 0:
        slow = None
    try:
        fast = graph_from_json(d)
    except InterchangeError:
        fast = None
    assert (slow is None) == (fast is None)
    if fast is not None:
        assert same_graph(fast, slow)


def _prefix_sizes(d) -> tuple[int, int]:
    if not d["steps"] or d["steps"][0] != ["from_edges"]:
        return 0, 0
    nv = ne = 0
    for s in d["steps"][1:]:
        if s[0] == "segment":
            nv, ne = nv + len(s) - 1, ne + max(len(s) - 2, 0)
        elif s[0] != "from_edges":
            nv += s[0] in ("add_vertex", "add_hanging_edge", "stretch_hanging_edge")
            ne += s[0] != "add_vertex"
    return len(d["vertices"]) - nv, len(d["edges"]) - ne


def test_subdivision_keeps_its_parent():
    G = theta(3).smallest_subdivision(3)
    d = through_text(graph_to_json(G))
    assert d["parent"]["vertices"] == list(theta(3).vertices)
    assert d["origin"] == list(G.origin)
    H = graph_from_json(d)
    assert same_graph(G, H)
    assert H.parent == theta(3)
    assert "parent" not in graph_to_json(G, parent=False)


def test_graph_grown_from_a_subdivision_keeps_its_order():
    # the engine follows the subdivision's order for the first part of a graph
    # grown from it (default_order): the document must not lose it, or the same
    # graph gets another presentation after a round trip (25/21 vs 18/14 here)
    from braidlang.engine import default_order
    from braidlang.groups import braid_group
    G = complete_graph(5).subdivide(3).add_edge("1", "e0.1").add_hanging_edge("2", "x")
    d = through_text(graph_to_json(G))
    assert d["grown_from"]["vertices"] == 25 and d["grown_from"]["steps"] == 1
    H = graph_from_json(d)
    assert same_graph(G, H) and graph_to_json(H) == d
    assert default_order(H) == default_order(G) != default_order(graph_from_json(
        {k: v for k, v in d.items() if k != "grown_from"}))
    a, b = braid_group(G, 2, discrete=True), braid_group(H, 2, discrete=True)
    assert (a.num_generators, a.num_relators) == (b.num_generators, b.num_relators)
    for bad, match in [({"vertices": 99, "edges": 1, "steps": 1, "origin": [0], "parent": d["grown_from"]["parent"]},
                        "more vertices"),
                       ({"vertices": 2, "edges": 1, "steps": 1, "origin": [999], "parent": d["grown_from"]["parent"]},
                        "origin must give"),
                       ({"vertices": 2, "edges": 1, "steps": 1}, "needs 'parent'"),
                       ("x", "must be a JSON object")]:
        with pytest.raises(InterchangeError, match=match):
            graph_from_json({**d, "grown_from": bad})


def test_plain_graph_part_of_a_presentation_document():
    G = graph_from_json({"vertices": ["a", "b"], "edges": [["a", "b"], ["b", "b"]]})
    assert G.edges == (("a", "b"), ("b", "b")) and G.is_loop(1)


@pytest.mark.parametrize("bad, match", [
    ({"format": "braidlang-motion/1"}, "not a braidlang-graph/1"),
    ({"vertices": ["a"]}, "needs 'edges'"),
    ({"vertices": ["a"], "edges": [["a"]]}, "pair of vertex names"),
    ({"vertices": ["a", 3], "edges": []}, "must be a string"),
    ({"vertices": ["a"], "edges": [["a", "b"]]}, "unknown vertex"),
    ({"vertices": ["a"], "edges": [], "steps": [["grow", "a"]]}, "unknown construction step"),
])
def test_bad_graph_documents(bad, match):
    with pytest.raises(InterchangeError, match=match):
        graph_from_json(bad)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(1, 7), st.integers(0, 10), st.integers(0, 10 ** 6), st.booleans())
def test_random_multigraphs_round_trip(nv, ne, seed, subdivide):
    G = random_multigraph(nv, max(ne, nv - 1), seed=seed)
    if subdivide:
        G = G.smallest_subdivision(3)
    d = graph_to_json(G)
    H = graph_from_json(through_text(d))
    assert same_graph(G, H)
    assert graph_to_json(H) == d


# ----------------------------------------------------------------- motions
def test_motion_document():
    m = Motion(star(3), ["1"], [1, 2])
    d = motion_to_json(m)
    assert d == {"format": MOTION_FORMAT,
                 "graph": {"vertices": ["1", "v", "2", "3"],
                           "edges": [["1", "v"], ["v", "2"], ["v", "3"]],
                           "steps": [["segment", "1", "v", "2"], ["add_hanging_edge", "v", "3"]]},
                 "robots": 1, "ordered": False,
                 "configs": [["1"], ["v"], ["2"]], "edges": [0, 1]}


def test_loop_run_backwards_and_ordered_robots():
    G = Graph.from_edges(["a", "b", "c"], [("a", "b"), ("b", "b"), ("b", "c"), ("a", "b")])
    m = Motion(G, ["a", "c"], [1, -2, 2, -4, -3], ordered=True)
    d = through_text(motion_to_json(m))
    assert d["edges"] == [0, [1, -1], 1, 3, 2]
    assert d["configs"][:3] == [["a", "c"], ["b", "c"], ["b", "c"]]
    m2 = motion_from_json(d)
    assert m2 == m and m2.ordered and m2.end == ("a", "b")
    assert motion_to_json(m2) == d


def test_motion_on_a_given_graph():
    G = cycle(4)
    m = Motion.random_walk(G, ["1", "3"], 12, seed=3)
    d = through_text(motion_to_json(m))
    assert motion_from_json(d, G).graph is G
    with pytest.raises(InterchangeError, match="not the given graph"):
        motion_from_json(d, cycle(5))


def test_bad_motion_documents():
    d = motion_to_json(Motion.random_walk(cycle(4), ["1", "3"], 5, seed=1))
    bad = dict(d, configs=[["1", "3"], ["1", "1"]], edges=[0])
    with pytest.raises(InterchangeError, match="two robots at one vertex"):
        motion_from_json(bad)
    with pytest.raises(InterchangeError, match="3 robots"):
        motion_from_json(dict(d, robots=3))
    with pytest.raises(InterchangeError, match="not a braidlang-motion/1"):
        motion_from_json(graph_to_json(cycle(4)))


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(2, 8), st.integers(0, 12), st.integers(0, 10 ** 6), st.integers(0, 4),
       st.integers(0, 40), st.booleans())
def test_random_walks_round_trip(nv, extra, seed, robots, steps, ordered):
    G = random_multigraph(nv, nv - 1 + extra, seed=seed)
    start = list(G.vertices[:min(robots, nv)])[::-1]
    m = Motion.random_walk(G, start, steps, seed=seed, ordered=ordered)
    d = motion_to_json(m)
    m2 = from_json(through_text(d))
    assert m2 == m and m2.configs == m.configs and m2.ordered == ordered
    assert to_json(m2) == d


# ----------------------------------------------------------- presentations
def presentations():
    from braidlang.groups import braid_group, pure_braid_group
    yield braid_group(star(3), 2)
    yield braid_group(theta(3), 2)                    # topological: on a subdivision
    yield braid_group(complete_graph(4), 2, discrete=True, method="cube")
    yield pure_braid_group(cycle(3), 2)
    yield braid_group(theta(3), 2).simplified()
    loops = Graph.from_edges(["a", "b", "c"], [("a", "b"), ("b", "b"), ("b", "c"), ("a", "b"), ("c", "c")])
    yield braid_group(loops, 2, discrete=True)
    yield braid_group(loops, 2, discrete=True, method="cube")


@pytest.mark.parametrize("k", range(7))
def test_presentations_round_trip(k):
    B = list(presentations())[k]
    d = to_json(B)
    assert d["format"] == PRESENTATION_FORMAT
    P = from_json(through_text(d))
    assert to_json(P) == d
    assert P.generator_names == B.generator_names
    assert [r.letters for r in P.relators] == [r.letters for r in B.relators]
    assert P.abelian_invariants() == B.abelian_invariants()
    assert same_graph(P.graph, B.graph)
    for g, h in zip(P.generators, B.generators):
        assert g.description == h.description
        assert g.motion == h.motion and g.motion.graph is P.graph and g.motion.is_loop
    # the file stays readable by Presentation.from_json, which knows only vertices and edges
    from braidlang.presentation import Presentation
    assert Presentation.from_json(through_text(d)).to_json() == B.to_json()


def test_topological_group_remembers_the_original_graph():
    from braidlang.groups import braid_group
    B = braid_group(theta(3), 3)
    P = from_json(through_text(to_json(B)))
    assert P.graph.parent == theta(3) and P.graph.origin == B.graph.origin


def test_presentation_without_graph():
    from braidlang.presentation import Presentation
    P = Presentation.from_gap('F := FreeGroup("a", "b");; G := F / [ Comm(F.1, F.2), F.1^3 ];;')
    d = through_text(to_json(P))
    assert d["graph"] is None
    Q = from_json(d)
    assert [str(r) for r in Q.relators] == ["a^-1*b^-1*a*b", "a^3"]


# ------------------------------------------------------------------- files
def test_export_and_import_files(tmp_path):
    from braidlang.groups import braid_group
    G = built_graph()
    m = Motion.random_walk(G, ["a", "b"], 30, seed=7)
    B = braid_group(star(3), 2)
    for name, x in [("g.json", G), ("m.json", m), ("b.json", B)]:
        d = export(x, tmp_path / name)
        text = (tmp_path / name).read_text()
        assert text == dumps(x) and json.loads(text) == d
        y = import_file(tmp_path / name)
        assert type(y) is type(x) and to_json(y) == d
    # deterministic: the same value gives the same bytes
    export(B, tmp_path / "b2.json")
    assert (tmp_path / "b2.json").read_bytes() == (tmp_path / "b.json").read_bytes()


def test_import_errors(tmp_path):
    (tmp_path / "x.json").write_text("{not json")
    with pytest.raises(InterchangeError, match="not JSON"):
        import_file(tmp_path / "x.json")
    (tmp_path / "y.json").write_text('{"format": "something/2"}')
    with pytest.raises(InterchangeError, match="unknown document format"):
        import_file(tmp_path / "y.json")
    with pytest.raises(InterchangeError, match="only graphs, motions and presentations"):
        to_json([1, 2])


# -------------------------------------------------------------- edge lists
def nx_edges(text: str) -> Counter:
    """The edges networkx reads, as unordered pairs (an independent reader)."""
    g = nx.parse_edgelist(text.splitlines(), create_using=nx.MultiGraph, nodetype=str, data=False)
    return Counter(frozenset((u, v)) for u, v in g.edges())


def test_edge_list_as_networkx_writes_it(tmp_path):
    g = nx.MultiGraph()
    g.add_edge("a", "b", weight=2)
    g.add_edge("b", "c")
    g.add_edge("a", "b")
    g.add_edge("c", "c", colour="red")
    nx.write_edgelist(g, tmp_path / "g.edgelist")
    text = (tmp_path / "g.edgelist").read_text()
    G = read_edge_list(tmp_path / "g.edgelist")
    assert Counter(frozenset(e) for e in G.edges) == nx_edges(text)
    assert G.has_loops() and G.has_multiple_edges() and G.num_edges == 4
    assert read_edge_list(str(tmp_path / "g.edgelist")) == G
    assert import_file(tmp_path / "g.edgelist") == G  # not JSON: an edge list


def test_edge_list_order_direction_comments_and_data():
    text = "# a triod\n\nv a\nv b 3.5 x   # data columns\nc v {'weight': 1, 'name': 'e 2'}\n"
    G = read_edge_list(text)
    assert G.vertices == ("v", "a", "b", "c")
    assert G.edges == (("v", "a"), ("v", "b"), ("c", "v"))
    assert Counter(frozenset(e) for e in G.edges) == nx_edges(text)
    assert read_edge_list(io.StringIO(text)) == G  # an iterable of lines
    assert read_edge_list("1,2\n2,3\n", delimiter=",").edges == (("1", "2"), ("2", "3"))
    with pytest.raises(InterchangeError, match="line 2"):
        read_edge_list("a b\nc\n")


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 8), st.integers(0, 12), st.integers(0, 10 ** 6))
def test_edge_lists_round_trip(nv, extra, seed):
    G = random_multigraph(nv, nv - 1 + extra, seed=seed)
    text = write_edge_list(G)
    H = read_edge_list(text)
    assert H.edges == G.edges  # same pairs, same order, same directions
    assert set(H.vertices) == {v for e in G.edges for v in e}
    assert Counter(frozenset(e) for e in H.edges) == nx_edges(text)


def test_edge_list_rejects_names_it_cannot_write():
    with pytest.raises(InterchangeError, match="spaces"):
        write_edge_list(Graph.from_edges(["a b", "c"], [("a b", "c")]))

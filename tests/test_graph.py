"""Graphs: construction steps and their preconditions, subgraphs, subdivision."""
import networkx as nx
import pytest

from braidlang.families import complete_graph, complete_bipartite_graph, cycle, star, theta, petersen
from braidlang.graph import Graph, GraphError


def test_construction_steps_and_history():
    G = (Graph.segment("a", "v", "b").add_hanging_edge("v", "c")
         .stretch_hanging_edge("c", "d").close_cycle("a", "d").add_edge("b", "d"))
    assert G.vertices == ("a", "v", "b", "c", "d")
    assert G.edges == (("a", "v"), ("v", "b"), ("v", "c"), ("c", "d"), ("a", "d"), ("b", "d"))
    assert [s.kind for s in G.steps] == ["segment", "add_hanging_edge", "stretch_hanging_edge",
                                         "close_cycle", "add_edge"]
    assert G.betti_number() == 2
    assert G.degree("d") == 3 and G.essential_vertices() == ["v", "d"]


@pytest.mark.parametrize("build, words", [
    (lambda: Graph.segment("a", "b").add_hanging_edge("a", "c"), "degree at least 2"),
    (lambda: Graph.segment("a", "v", "b").add_hanging_edge("v", "a"), "must be new"),
    (lambda: Graph.segment("a", "v", "b").stretch_hanging_edge("v", "c"), "hanging vertex"),
    (lambda: Graph.segment("a", "b").add_segment("c", "d").close_cycle("a", "c"), "same component"),
    (lambda: Graph.segment("a", "b").add_edge("a", "z"), "must already be in the graph"),
    (lambda: Graph.segment("a", "a"), "distinct"),
])
def test_preconditions_are_named(build, words):
    with pytest.raises(GraphError, match=words):
        build()


def test_minus_edge_and_nbhd():
    T = star(3)  # edges 1-v, v-2, v-3
    assert T.minus_edge(0).num_components() == 2
    rest = T.minus_nbhd(0)
    assert sorted(rest.vertices) == ["2", "3"] and rest.num_edges == 0
    assert T.minus_edge(1).origin == (0, 2)


def test_loops_and_multiple_edges_count_in_degrees():
    G = Graph.from_edges(["a", "b"], [("a", "a"), ("a", "b"), ("a", "b")])
    assert G.degree("a") == 4 and G.has_loops() and G.has_multiple_edges()
    assert G.betti_number() == 2


def test_planarity():
    assert not complete_graph(5).is_planar() and not complete_bipartite_graph(3, 3).is_planar()
    assert complete_graph(4).is_planar() and not petersen().is_planar()


@pytest.mark.parametrize("G", [star(3), star(5), cycle(3), cycle(1), theta(3), theta(2),
                               complete_graph(4), complete_bipartite_graph(3, 3),
                               Graph.segment("a", "b", "c")])
@pytest.mark.parametrize("n", [1, 2, 3, 4, 5])
def test_smallest_subdivision_is_sufficient_and_minimal(G, n):
    H = G.smallest_subdivision(n)
    assert H.is_sufficiently_subdivided(n)
    assert H.betti_number() == G.betti_number()
    assert sorted(H.degrees()[v] for v in G.vertices) == sorted(G.degrees().values())


def test_subdivision_bounds_match_math_md():
    # the triod for 3 robots needs its legs subdivided (MATH.md section 2 pitfall)
    assert not star(3).is_sufficiently_subdivided(3)
    assert star(3).smallest_subdivision(3).num_edges == 6
    # n = 2: no loops and no multiple edges is enough
    assert complete_graph(5).is_sufficiently_subdivided(2)
    assert not theta(2).is_sufficiently_subdivided(2)
    assert cycle(3).is_sufficiently_subdivided(2) and not cycle(3).is_sufficiently_subdivided(3)
    assert cycle(3).smallest_subdivision(3).num_edges == 4


def test_subdivision_names_and_origin():
    G = Graph.segment("a", "b").subdivide(3)
    assert G.vertices == ("a", "b", "e0.1", "e0.2")
    assert G.edges == (("a", "e0.1"), ("e0.1", "e0.2"), ("e0.2", "b"))
    assert G.origin == (0, 0, 0)


def test_networkx_round_trip():
    G = theta(3)
    g = G.to_networkx()
    assert isinstance(g, nx.MultiGraph) and g.number_of_edges() == 3
    H = Graph.from_networkx(nx.petersen_graph())
    assert H.num_edges == 15 and H.betti_number() == 6


def test_subdivision_for_a_number_of_robots_checks_the_number():
    from braidlang.families import triod
    T = triod()
    for bad in (-1, 2.5, True, "2"):
        with pytest.raises(GraphError, match="the number of robots must be an integer >= 0"):
            T.smallest_subdivision(bad)
        with pytest.raises(GraphError, match="the number of robots must be an integer >= 0"):
            T.is_sufficiently_subdivided(bad)
    assert T.smallest_subdivision(0) is T and T.smallest_subdivision(3).num_edges == 6

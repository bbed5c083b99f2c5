"""QA walkthrough 10: the Python library as a networkx / SageMath user meets it.

Each test pins a defect found by using ``import braidlang`` the way a
networkx or SageMath user would (values checked against theory or against
the reference method, not merely that code ran):

- ``Graph(nx.petersen_graph())`` was a graph with 10 vertices and no edges
  (the constructor iterated the nodes); ``Graph(edge_list)`` likewise;
- ``braid_group(nx_graph, 2)`` said "takes a Graph, not Graph";
  ``Motion(nx_graph, ...)`` was an AttributeError; exporting a networkx
  graph said "cannot export Graph: only graphs, ...";
- presentations of the engine did not pickle (a local closure), so
  multiprocessing could not return them;
- ``discrete="yes"`` was taken as true; ``B.motion(5)`` was a bare
  IndexError and ``B.motion(-1)`` the last generator;
- ``B.equal("g1", "g1")`` read the string letter by letter;
- ``Word([1.5])`` and relators ``[[1.5]]`` / ``[[True]]`` silently became
  generator 1; ``Word("g1")`` an int() parse error;
- numpy integers and arrays in ``subdivide``.
"""
from __future__ import annotations

import copy
import math
import pickle
import subprocess
import sys

import networkx as nx
import numpy as np
import pytest

import braidlang
from braidlang import Graph, Motion, braid_group, pure_braid_group
from braidlang.families import complete_graph, cycle, star
from braidlang.graph import GraphError
from braidlang.groups import components, pure_index_check
from braidlang.interchange import InterchangeError, to_json, write_edge_list
from braidlang.presentation import Presentation, PresentationError
from braidlang.words import Word


# ------------------------------------------------------------ Graph(g)
def test_graph_of_a_networkx_graph_has_its_edges():
    g = nx.petersen_graph()
    G = Graph(g)
    assert (G.num_vertices, G.num_edges) == (10, 15)  # was 10 and 0
    assert G == Graph.from_networkx(g)
    assert sorted(map(sorted, G.edges)) == sorted(sorted((str(u), str(v))) for u, v in g.edges)
    # Petersen is 3-connected and non-planar: H_1(B_2) = Z^beta_1 + Z/2 (MATH.md 7)
    assert braid_group(G, 2, discrete=True).abelian_invariants() == [0] * 6 + [2]


def test_graph_of_networkx_multigraph_digraph_grid():
    m = nx.MultiGraph([(1, 2), (1, 2), (2, 2)])
    assert Graph(m).edges == (("1", "2"), ("1", "2"), ("2", "2"))
    # a directed graph as networkx's to_undirected() has it: u -> v and v -> u
    # are one edge (they were two parallel edges, another braid group)
    d = nx.DiGraph([(1, 2), (2, 1), (3, 2), (3, 3)])
    assert Graph(d).edges == (("1", "2"), ("3", "2"), ("3", "3"))
    assert Graph(d).num_edges == d.to_undirected().number_of_edges()
    md = nx.MultiDiGraph([(1, 2), (2, 1), (1, 2), (2, 3)])
    assert Graph(md).num_edges == md.to_undirected().number_of_edges() == 3
    cyc = nx.DiGraph([(i, (i + 1) % 4) for i in range(4)] + [((i + 1) % 4, i) for i in range(4)])
    # the two-way 4-cycle is C_4: B_2(C_4) = Z (MATH.md 7), not the group of a doubled cycle
    assert braid_group(Graph(cyc), 2).abelian_invariants() == [0]
    grid = Graph(nx.grid_2d_graph(3, 3))
    assert grid.num_edges == 12 and "(1, 1)" in grid and grid.degree((1, 1)) == 4
    # a node is in the graph as index() reads it (was: (1, 1) in grid is False)
    assert (1, 1) in grid and (5, 5) not in grid and 0 not in grid and [1] not in grid
    # K_{3,3}: 3-connected, non-planar, beta_1 = 4 (MATH.md 7)
    assert braid_group(Graph(nx.complete_bipartite_graph(3, 3)), 2).abelian_invariants() == [0] * 4 + [2]


def test_graph_of_a_braidlang_graph_is_a_copy():
    G = Graph.segment("a", "v", "b").add_hanging_edge("v", "c")
    H = Graph(G)
    assert H == G and H.steps == G.steps and H.num_edges == 3  # was a TypeError
    S = star(3).subdivide(2)
    assert Graph(S).parent == S.parent and Graph(S).origin == S.origin
    assert list(G) == ["a", "v", "b", "c"]  # iterating gives the vertices, as networkx
    assert G.neighbors("v") == G.neighbours("v") == ["a", "b", "c"]


def test_graph_constructor_refuses_what_it_would_misread():
    with pytest.raises(GraphError, match="give no edges"):
        Graph(nx.path_graph(3), [("0", "1")])
    with pytest.raises(GraphError, match="edge list"):
        Graph([(1, 2), (2, 3)])  # nx.Graph's idiom; was 2 vertices "(1, 2)", "(2, 3)", no edges
    # tuples as vertex names with their edges still work
    assert Graph([(0, 0), (0, 1)], [((0, 0), (0, 1))]).edges == (("(0, 0)", "(0, 1)"),)
    # a numpy array of edges is not compared elementwise
    assert Graph(["a", "b"], np.array([["a", "b"]])).edges == (("a", "b"),)


def test_from_networkx_messages():
    with pytest.raises(GraphError, match=r"nodes 1 and '1' would both be the vertex '1'"):
        Graph.from_networkx(nx.Graph([(1, "1")]))
    with pytest.raises(TypeError, match="from_networkx takes a networkx graph, not list"):
        Graph.from_networkx([(1, 2)])


# ------------------------------------------- networkx graphs at entry points
@pytest.mark.parametrize("call", [
    lambda g: braid_group(g, 2), lambda g: pure_braid_group(g, 2),
    lambda g: components(g, 2), lambda g: pure_index_check(g, 2),
    lambda g: Motion(g, [0], [1]), lambda g: Motion.from_configs(g, [[0], [1]]),
])
def test_entry_points_say_networkx(call):
    with pytest.raises(TypeError, match=r"braidlang Graph, not a networkx Graph: make one with Graph\(g\)"):
        call(nx.path_graph(3))


def test_export_of_a_networkx_graph():
    with pytest.raises(InterchangeError, match="a networkx Graph: make it a braidlang Graph"):
        to_json(nx.path_graph(3))
    assert write_edge_list(nx.path_graph(3)) == "0 1\n1 2\n"


def test_discrete_must_be_a_bool():
    with pytest.raises(TypeError, match="discrete must be True or False, not 'yes'"):
        braid_group(star(3), 2, discrete="yes")
    with pytest.raises(TypeError, match="discrete must be True or False"):
        pure_braid_group(star(3), 2, discrete="False")
    assert braid_group(cycle(2), 2, discrete=np.True_).abelian_invariants() == []


# ------------------------------------------------------------------ pickle
def _groups():
    return {
        "topological": braid_group(complete_graph(4), 2),
        "discrete": braid_group(star(3), 2, discrete=True),
        "carried": braid_group(star(3).subdivide(4), 2),        # smaller subdivision, carried back
        "pure": pure_braid_group(complete_graph(4), 2),
        "pure carried": pure_braid_group(star(3).subdivide(4), 2),
        "simplified": braid_group(complete_graph(5), 2).simplified(),
        "cube": braid_group(star(3), 3, method="cube"),
    }


def test_presentations_pickle_and_still_rewrite():
    for name, B in _groups().items():
        C = pickle.loads(pickle.dumps(B))
        D = copy.deepcopy(B)
        assert C.abelian_invariants() == B.abelian_invariants(), name
        assert C.generator_names == B.generator_names and C.trace == B.trace, name
        m = B.motion(0) * B.motion(B.num_generators - 1).inverse()
        want = B.rewrite(m)
        for X in (C, D):
            loop = Motion(X.graph, m.start, m.word, m.ordered)
            assert X.rewrite(loop) == want, name
        # and the rewriting is right: the word's loop is homotopic to m
        from braidlang import are_homotopic
        from braidlang.word_problem import loop_of
        assert are_homotopic(loop_of(C, C.rewrite(Motion(C.graph, m.start, m.word, m.ordered)).letters),
                             Motion(C.graph, m.start, m.word, m.ordered)), name


def test_presentation_unpickles_in_a_fresh_process(tmp_path):
    B = braid_group(complete_graph(5), 2)
    m = B.motion(1) * B.motion(2)
    path = tmp_path / "b.pickle"
    path.write_bytes(pickle.dumps((B, m.word)))
    code = ("import pickle, sys; from braidlang import Motion; "
            f"B, w = pickle.loads(open({str(path)!r}, 'rb').read()); "
            "print(B.rewrite(Motion(B.graph, B.base, w)), B.abelian_invariants())")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == [str(B.rewrite(m)), *"[0, 0, 0, 0, 0, 0, 2]".split()]


# --------------------------------------------------- generators by number
def test_motion_of_a_generator_checks_its_number():
    B = braid_group(complete_graph(4), 2)
    assert B.motion(np.int64(1)) is B.generators[1].motion
    with pytest.raises(PresentationError, match=r"no generator 4: the generators are numbered 0..3"):
        B.motion(4)  # was a bare IndexError
    with pytest.raises(PresentationError, match="no generator -1"):
        B.motion(-1)  # was the last generator, while B.word(-1) refused
    assert B.word(np.int64(0)).letters == (1,)


# ----------------------------------------------------------- word problem
def test_equal_reads_gap_text():
    B = braid_group(complete_graph(4), 2)
    P = Presentation(["a", "b"], [[1, 2, -1, -2]])
    assert P.equal("a*b", "b*a") and not Presentation(["a", "b"]).equal("a*b", "b*a")
    assert B.equal("g1*g1^-1", []) and B.equal("g2", [2])
    # B_2(K_4) is free of rank 4 (chi(UD) = 6 - 12 + 3 = -3): g1 g2 != g2 g1
    assert not B.equal("g1*g2", "g2*g1")
    assert B.equal(np.array([1, 2]), Word([1, 2]))  # numpy letters
    assert B.element_order("g1^2") == math.inf
    with pytest.raises(PresentationError, match="cannot read the word: unknown generator 'x'"):
        B.equal("x", "g1")


# ------------------------------------------------------------ words, relators
def test_word_letters_must_be_integers():
    with pytest.raises(TypeError, match="Word.parse"):
        Word("g1")
    with pytest.raises(TypeError, match="not 1.5"):
        Word([1.5])  # was g1
    with pytest.raises(TypeError, match="not True"):
        Word([True])
    assert Word(np.array([1, -1, 2])).letters == (2,)
    a, b = Word.generator(0), Word.generator(1)
    assert (a * b / b).letters == (1,) and (a / b).letters == (1, -2)  # GAP's a / b
    # GAP's a^-1 and a^3 (were AttributeError: 'int' has no 'inverse'); a^b conjugates
    assert (a ^ -1) == a.inverse() and (a ^ 3).letters == (1, 1, 1) and (a ^ b).letters == (-2, 1, 2)


def test_relators_as_text_and_bad_letters():
    P = Presentation(["a", "b"], ["Comm(a, b)", "a^3"])
    assert [r.letters for r in P.relators] == [(-1, -2, 1, 2), (1, 1, 1)]
    assert P.abelian_invariants() == [0, 3]
    Presentation(["a"], [[1]])  # (1,) is now in the relator cache
    for bad in ([1.5], [True], ["x"]):
        with pytest.raises(PresentationError, match="a relator is a list of letters"):
            Presentation(["a"], [bad])  # [1.5] and [True] were the relator a
    with pytest.raises(PresentationError, match="cannot read the relator"):
        Presentation(["a"], ["a*"])


def test_sage_names():
    B = braid_group(complete_graph(5), 2)
    assert B.gens() == tuple(B.word(i) for i in range(9)) and B.ngens() == 9
    assert list(B.relations()) == B.relators and B.order() == math.inf
    assert Presentation(["a"], [[1, 1, 1]]).order() == 3


def test_error_classes_are_exported():
    from braidlang.groups import BraidGroupError
    from braidlang.word_problem import UndecidedError
    assert braidlang.BraidGroupError is BraidGroupError
    assert braidlang.PresentationError is PresentationError
    assert braidlang.UndecidedError is UndecidedError
    assert braidlang.InterchangeError is InterchangeError


# ---------------------------------------------------------------- numpy
def test_subdivide_takes_numpy():
    T = star(3)
    assert T.subdivide(np.int64(2)) == T.subdivide(2)
    assert T.subdivide(np.array([1, 2, 3])) == T.subdivide([1, 2, 3])
    assert T.subdivide([1, 2, np.int64(3)]).num_edges == 6
    with pytest.raises(GraphError, match="one number of pieces per edge"):
        T.subdivide(np.array([[1, 2, 3]]))


def test_bad_base_names_the_argument():
    from braidlang.motion import MotionError
    for f in (braid_group, pure_braid_group):
        with pytest.raises(GraphError, match="^the base configuration: no vertex 'zz'"):
            f(star(3), 2, base=["zz", "1"])
        with pytest.raises(MotionError, match="^the base configuration: .* puts two robots"):
            f(star(3), 2, base=["1", "1"], method="cube")
    # and a good base still gives the group there (B_2 of the triod is Z)
    assert braid_group(star(3), 2, base=["1", "2"]).base == ("1", "2")


def test_networkx_node_link_json_is_read(tmp_path):
    import json
    from braidlang.interchange import from_json, import_file
    g = nx.grid_2d_graph(3, 3)
    d = json.loads(json.dumps(nx.node_link_data(g, edges="edges")))  # node ids become lists
    G = from_json(d)  # was "unknown document format None"
    assert G == Graph(g) and "(1, 1)" in G.vertices and G.num_edges == 12
    path = tmp_path / "grid.json"
    path.write_text(json.dumps(nx.node_link_data(nx.MultiGraph([(1, 2), (1, 2), (2, 2)]), edges="links")))
    assert import_file(path).edges == (("1", "2"), ("1", "2"), ("2", "2"))  # networkx < 3.4's key
    with pytest.raises(InterchangeError, match="bad networkx node-link document"):
        from_json({"nodes": [{"id": 1}], "edges": [{"source": 1}]})

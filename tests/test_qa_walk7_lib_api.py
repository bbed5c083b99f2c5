"""QA walk 7 (Python API, as a networkx / SageMath user meets it): each test
pins a defect found on the walk and fails on the code before its fix."""
from __future__ import annotations

import networkx as nx
import pytest

from braidlang import Graph, braid_group, is_null_homotopic, plan_motion, pure_braid_group
from braidlang.animate import generator_sheet
from braidlang.families import complete_graph, star
from braidlang.graph import GraphError
from braidlang.motion import Motion, MotionError
from braidlang.narration import narrate
from braidlang.planning import PlanningError, plan_with_stats
from braidlang.presentation import Presentation, PresentationError


# ------------------------------------------------------------------ graphs
def test_a_string_is_not_an_edge():
    # "10" was read as the edge 1 - 0
    with pytest.raises(GraphError, match="edge 0 must be a pair of vertices, got '10'"):
        Graph.from_edges(["1", "0", "10"], ["10"])


def test_an_edge_that_is_not_a_pair_is_a_graph_error():
    with pytest.raises(GraphError, match="edge 1 must be a pair of vertices, got 7"):
        Graph.from_edges(["a", "b"], [("a", "b"), 7])


def test_is_loop_of_a_missing_edge_names_it():
    G = Graph.from_edges(["a"], [("a", "a")])
    assert G.is_loop(0) is True
    with pytest.raises(GraphError, match="no edge 3: edges are numbered 0..0"):
        G.is_loop(3)


def test_subdivide_rejects_edges_it_does_not_have():
    G = star(3)
    with pytest.raises(GraphError, match="no edge 7"):
        G.subdivide({7: 2})
    with pytest.raises(GraphError, match="must be an integer, not 2.5"):
        G.subdivide([1, 2.5, 1])
    with pytest.raises(GraphError, match="give a number of pieces"):
        G.subdivide(2.5)
    assert G.subdivide({1: 2}).num_edges == 4


def test_networkx_round_trip_keeps_edge_order_and_direction():
    G = Graph.from_edges(["a", "b", "c"], [("b", "a"), ("a", "c"), ("c", "b"), ("a", "b"), ("a", "a")])
    H = Graph.from_networkx(G.to_networkx())
    assert H.edges == G.edges
    assert H == G
    # any other networkx graph: its own edge order, as before
    P = Graph.from_networkx(nx.path_graph(["x", "y", "z"]))
    assert P.edges == (("x", "y"), ("y", "z"))


def test_an_integer_that_is_a_name_gets_a_hint():
    G = Graph.from_edges([10, 20], [(10, 20)])
    with pytest.raises(GraphError, match=r"the vertex named '10' is '10' as a string"):
        G.index(10)
    with pytest.raises(PlanningError, match=r"unknown vertex 10 in the start configuration "
                                            r"\(an integer is a vertex index, 0..1"):
        plan_motion(G, [10], [20])


# ------------------------------------------------------------------ motions
def test_embedding_a_subdivision_motion_into_its_parent_is_refused():
    S = star(3)
    sub = S.subdivide(2)
    m = Motion(sub, ["1"], [1])  # 1 -> e0.1, a vertex S does not have
    with pytest.raises(MotionError, match="do not join the same vertices"):
        m.embed(S)
    # a subgraph's motion embeds as before
    sg = S.minus_edge(0)
    assert Motion(sg, ["2"], [-1]).embed(S).configs == [("2",), ("v",)]


def test_park_checks_the_robot_number():
    m = Motion(star(3), ["1"], [1], ordered=True)
    assert m.park("3", robot=0).configs == [("3", "1"), ("3", "v")]
    assert m.park("3", robot=1).configs == [("1", "3"), ("v", "3")]
    with pytest.raises(MotionError, match="must be 0..1"):
        m.park("3", robot=5)
    with pytest.raises(MotionError, match="must be 0..1"):
        m.park("3", robot=-1)


def test_repr_of_an_unchecked_invalid_motion_does_not_raise():
    m = Motion(star(3), ["1", "v"], [1], check=False)
    r = repr(m)
    assert r.startswith("<invalid motion of 2 robots in 1 step from [1, v]: step 1:")
    assert "occupied" in r


def test_bad_edges_in_from_configs_are_motion_errors():
    S = star(3)
    with pytest.raises(MotionError, match="bad edge 'x'"):
        Motion.from_configs(S, [["1", "2"], ["v", "2"]], ["x"])
    with pytest.raises(MotionError, match="bad edge 0.5"):
        Motion.from_configs(S, [["1", "2"], ["v", "2"]], [0.5])


def test_power_of_a_motion_must_be_an_integer():
    S = star(3)
    m = Motion(S, ["1"], [1, -1])
    assert len(m ** 2) == 4
    with pytest.raises(TypeError, match="must be an integer, not 2.0"):
        m ** 2.0


# ----------------------------------------------------------------- planning
def test_plan_with_stats_reads_iterators_once():
    S = star(3)
    m, st = plan_with_stats(S, iter(["1", "2"]), iter(["2", "3"]))
    assert st.robots == 2 and st.lower_bound == 2 and st.moves == len(m) == 2


def test_planning_on_a_networkx_graph_says_what_to_do():
    with pytest.raises(TypeError, match=r"motion planning takes a braidlang Graph, not a networkx Graph: make one with Graph\(g\)"):
        plan_motion(nx.path_graph(3), [0], [2])


def test_planning_without_a_configuration_is_a_planning_error():
    with pytest.raises(PlanningError, match="start configuration must be a list of vertices"):
        plan_motion(star(3), None, ["1"])


# ------------------------------------------------------------ presentations
def test_pure_group_rejects_an_unordered_loop():
    # the unordered swap is no loop of OD(G, 2): rewriting it gave the identity
    G = complete_graph(4)
    B = braid_group(G, 2, discrete=True)
    P = pure_braid_group(G, 2, discrete=True)
    swap = B.motion(0)
    assert swap.is_loop and not is_null_homotopic(swap)
    with pytest.raises(PresentationError, match="the loop is unordered, but this is a pure braid group"):
        P.rewrite(swap)


def test_braid_group_rewrites_an_ordered_loop_at_a_permuted_base():
    G = star(3)
    B = braid_group(G, 2, discrete=True)
    swap = B.motion(0)  # at ['1', 'v']
    # the swap twice, robot 1 at v and robot 2 at 1: a loop of ordered robots
    om = Motion(G, ["v", "1"], (swap ** 2).word, ordered=True)
    assert om.is_loop
    # as unordered robots it is g1^2 (the base check read the ordered start)
    assert B.rewrite(om).letters == (1, 1)


def test_word_of_a_missing_generator():
    P = Presentation(["a", "b"], [])
    assert str(P.word(1)) == "b"
    with pytest.raises(PresentationError, match="no generator 2: the generators are numbered 0..1"):
        P.word(2)
    with pytest.raises(PresentationError, match="no generator -1"):
        P.word(-1)


def test_relator_error_counts_in_english():
    with pytest.raises(PresentationError, match="there is only 1 generator$"):
        Presentation(["a"], [[2]])


def test_display_says_the_graph_is_a_subdivision():
    B = braid_group(star(3), 3)  # topological: computed on a subdivision
    line = B.display().splitlines()[1]
    assert line.startswith("3 unordered robots on a subdivision (7 vertices and 6 edges) of the "
                           "graph with 4 vertices and 3 edges, base")
    D = braid_group(star(3), 2, discrete=True)
    assert D.display().splitlines()[1].startswith("2 unordered robots on a graph with 4 vertices")


# ---------------------------------------------------------------- pictures
def test_generator_sheet_marks_cut_descriptions():
    B = braid_group(complete_graph(4), 2)
    svg = generator_sheet(B)
    assert "\u2026" in svg  # a description cut to three lines says so


def test_generator_sheet_one_step_and_bad_suffix_first(tmp_path):
    from braidlang.presentation import Generator
    L = Graph.from_edges(["a"], [("a", "a")])
    P = Presentation([Generator("g", Motion(L, ["a"], [1]))], graph=L, robots=1, base=["a"])
    s = generator_sheet(P)
    assert "(1 step)" in s and "(1 steps)" not in s
    assert "1 generators" not in s
    out = tmp_path / "sheet.gif"
    with pytest.raises(ValueError, match="use a .svg or .png file name"):
        generator_sheet(P, out)
    assert not out.exists()


def test_narrate_takes_a_motion():
    with pytest.raises(TypeError, match="narrate takes a motion, not str"):
        narrate("x")


def test_rewriting_a_loop_on_the_unsubdivided_graph_says_where_the_motions_live():
    G = star(3)
    B = braid_group(G, 3)  # motions on a 7-vertex subdivision
    with pytest.raises(PresentationError, match=r"live on a subdivision of it \(7 vertices and 6 "
                                                r"edges\): make the loop on that graph"):
        B.rewrite(Motion.constant(G, ["1", "2", "3"]))
    # on the subdivision it works
    assert B.rewrite(Motion.constant(B.graph, B.base)).letters == ()


def test_word_power_must_be_an_integer():
    from braidlang.words import Word
    w = Word([1, 2])
    assert (w ** -1).letters == (-2, -1)
    with pytest.raises(TypeError, match="must be an integer or a word, not 1.5"):
        w ** 1.5  # was w itself: int(1.5) == 1


def test_substitute_with_too_few_images():
    from braidlang.words import Word
    with pytest.raises(ValueError, match="uses generator 3, but the images given are for generators 1..1"):
        Word([1, 3]).substitute([Word([2])])


def test_normal_form_of_a_letter_the_graph_does_not_have():
    from braidlang.families import cycle
    from braidlang.homotopy import normal_form
    assert normal_form(cycle(4), [3, 1, -3]) == (1,)
    with pytest.raises(MotionError, match=r"9 is not a letter of this graph's edges.*k = 0..3"):
        normal_form(cycle(4), [9])


def test_simplified_checks_search_length():
    P = Presentation(["a", "b"], [[1, 2]])
    assert P.simplified(search_length=0).num_generators == 1
    with pytest.raises(PresentationError, match="search_length must be an integer >= 0, not 'x'"):
        P.simplified(search_length="x")


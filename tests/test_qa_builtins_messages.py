"""Argument errors of the builtins name the right argument (QA report, items
4 and 5): PlanMotion's 5th argument is the ordered flag, options records
reject unknown names, Subdivision's list needs one entry per edge,
RandomMultigraph's sizes are checked; and counts of one read in the singular."""
import io

import pytest

from braidlang.errors import BraidlangError
from braidlang.families import cycle, star
from braidlang.graph import Graph, GraphError
from braidlang.groups import BraidGroupError, braid_group, pure_braid_group
from braidlang.session import Session


def S():
    s = Session(out=io.StringIO())
    s.run('T := Triod();;')
    return s


def message(src):
    with pytest.raises(BraidlangError) as e:
        S().run(src)
    return e.value.message


# ---------------------------------------------------------------- PlanMotion
@pytest.mark.parametrize("args, expected", [
    ('"optimal", "yes"', "PlanMotion: the 5th argument (ordered) must be true or false, not a string"),
    ('"kurlin", 1', "PlanMotion: the 5th argument (ordered) must be true or false, not an integer"),
    ('true, "kurlin"', 'PlanMotion: the 4th argument must be the method ("optimal" or "kurlin") '
                       'when the 5th is the ordered flag, not a boolean'),
    ('rec(), true', 'PlanMotion: the 4th argument must be the method ("optimal" or "kurlin") '
                    'when the 5th is the ordered flag, not a record'),
    ('"yes"', "PlanMotion: unknown planning method 'yes': use \"optimal\" or \"kurlin\""),
    ('rec(bogus := 1)', "PlanMotion: unknown option 'bogus'; the options of PlanMotion are method and ordered"),
    ('rec(orderd := true)', "PlanMotion: unknown option 'orderd'; the options of PlanMotion are method and ordered"),
    ('rec(ordered := "yes")', "PlanMotion: the option ordered must be true or false, not a string"),
    ('rec(method := 1)', "PlanMotion: the option method must be a string, not an integer"),
    ('rec(method := "fast")', "PlanMotion: unknown planning method 'fast': use \"optimal\" or \"kurlin\""),
    ('"kurlin", true, 1', "PlanMotion: wrong number of arguments (6); usage: PlanMotion(G, start, goal), "
                          "PlanMotion(G, start, goal, method), PlanMotion(G, start, goal, method, ordered) "
                          "or PlanMotion(G, start, goal, rec(...))"),
])
def test_plan_motion_names_the_argument_that_is_wrong(args, expected):
    assert message(f'PlanMotion(T, ["1", "2"], ["2", "1"], {args});') == expected


def test_plan_motion_keeps_its_forms():
    s = S()
    for args, ordered, length in [('', False, 0), ('"kurlin"', False, 0), ('"optimal", true', True, 6),
                                  ('true', True, 6), ('rec(ordered := true)', True, 6),
                                  ('rec(method := "kurlin", ordered := false)', False, 0), ('rec()', False, 0)]:
        m = s.run(f'PlanMotion(T, ["1", "2"], ["2", "1"]{", " if args else ""}{args});')
        assert (m.ordered, len(m)) == (ordered, length), args


def test_draw_shares_the_option_check(tmp_path):
    assert message(f'Draw(T, "{tmp_path / "a.svg"}", rec(colour := 1));') == (
        "Draw: unknown option 'colour'; the options of Draw are edge_labels, vertex_labels, "
        "subdivision_labels, title, width and height")
    assert message(f'Draw(T, "{tmp_path / "a.svg"}", rec(width := 0));') == (
        "Draw: the option width must be a positive integer, not 0")


# --------------------------------------------------------------- Subdivision
@pytest.mark.parametrize("src, expected", [
    ("Subdivision(T, [1, 2]);", "Subdivision: the list needs one number of pieces per edge (3 here), not 2"),
    ("Subdivision(T, [1, 2, 3, 4]);", "Subdivision: the list needs one number of pieces per edge (3 here), not 4"),
    ("Subdivision(T, [1, 0, 2]);", "Subdivision: edge 2 needs a number of pieces >= 1, not 0"),
    ("Subdivision(T, 0);", "Subdivision: the number of pieces must be >= 1, not 0"),
    ('Subdivision(T, [1, "a", 2]);', "Subdivision: each number of pieces must be an integer, not a string"),
])
def test_subdivision_messages(src, expected):
    assert message(src) == expected


def test_subdivision_still_subdivides():
    s = S()
    assert s.run("NumberOfEdges(Subdivision(T, [1, 2, 3]));") == 6
    assert s.run("NumberOfEdges(Subdivision(T, 2));") == 6


def test_python_subdivide_messages():
    with pytest.raises(GraphError, match=r"^subdivide: give one number of pieces per edge \(3\), not 2$"):
        star(3).subdivide([1, 2])
    with pytest.raises(GraphError, match=r"^subdivide: each edge needs a number of pieces >= 1, not 0 \(edge 1\)$"):
        star(3).subdivide([1, 0, 2])


# ---------------------------------------------------------- RandomMultigraph
@pytest.mark.parametrize("src, expected", [
    ("RandomMultigraph(0, 5);", "RandomMultigraph: the number of vertices must be >= 1, not 0"),
    ("RandomMultigraph(5, 2);", "RandomMultigraph: a connected graph on 5 vertices needs at least 4 edges, not 2"),
    ("RandomMultigraph(2, 0);", "RandomMultigraph: a connected graph on 2 vertices needs at least 1 edge, not 0"),
    ('RandomMultigraph("a", 0);', "RandomMultigraph: the number of vertices must be an integer, not a string"),
    ('RandomMultigraph(3, 4, "s");', "RandomMultigraph: the seed must be an integer, not a string"),
])
def test_random_multigraph_messages(src, expected):
    assert message(src) == expected


def test_random_multigraph_small_cases():
    s = S()
    assert s.run("NumberOfVertices(RandomMultigraph(1, 0));") == 1
    assert s.run("G := RandomMultigraph(4, 3, 7);; [NumberOfEdges(G), IsConnected(G)];") == [3, True]


# ------------------------------------------------------------------- plurals
def test_graph_view_counts_in_the_singular():
    assert repr(Graph.segment("a")) == "<graph with 1 vertex and 0 edges>"
    assert repr(Graph.segment("a", "b")) == "<graph with 2 vertices and 1 edge>"
    assert repr(cycle(1)) == "<graph with 1 vertex and 1 edge>"
    assert repr(Graph.from_edges([], [])) == "<graph with 0 vertices and 0 edges>"
    assert S().run("String(Cycle(1));") == "<graph with 1 vertex and 1 edge>"


def test_braid_group_messages_count_in_the_singular():
    with pytest.raises(BraidGroupError) as e:
        braid_group(Graph.from_edges([], []), 1)
    assert str(e.value) == "UD(G, 1) is empty: 1 robot needs 1 distinct vertex, but the graph has 0"
    with pytest.raises(BraidGroupError) as e:
        braid_group(Graph.segment("a"), 2)
    assert str(e.value) == "UD(G, 2) is empty: 2 robots need 2 distinct vertices, but the graph has 1"
    with pytest.raises(BraidGroupError, match=r"^the base configuration has 1 robot, not 2$"):
        braid_group(star(3), 2, base=["1"])
    with pytest.raises(BraidGroupError, match=r"^the base configuration has 1 robot, not 2$"):
        pure_braid_group(star(3), 2, base=["1"])


def test_traces_count_in_the_singular():
    t = braid_group(star(3), 2).trace
    assert "+1 stable letter, +0 cylinder relators; now 1 generator, 0 relators" in t[2]
    t = braid_group(cycle(3), 1).trace
    assert t[1:] == ["start: 1 robot on 3 vertices, 3 edges: graph, 1 generator", "1 subproblem memoized"]
    t = pure_braid_group(star(3), 2).trace
    assert not any("1 generators" in x or "1 robots" in x or "1 relators" in x for x in t)

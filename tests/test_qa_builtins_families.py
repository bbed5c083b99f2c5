"""The graph families check their sizes (QA report, item 3): a size outside
the family's domain is an error naming the family and the argument, at the
user's call (stdlib/families.brd's Error is placed there), and the Python
families of braidlang.families raise a GraphError saying the same."""
import io

import pytest

from braidlang import families
from braidlang.errors import BraidlangError
from braidlang.graph import GraphError
from braidlang.session import Session


def S():
    return Session(out=io.StringIO())


def error_of(s, src):
    with pytest.raises(BraidlangError) as e:
        s.run(src)
    return e.value


@pytest.mark.parametrize("call, message", [
    ("Star(-1)", "Star: the number of leaves must be an integer >= 0, got -1"),
    ("Star(3/2)", "Star: the number of leaves must be an integer >= 0, got 3/2"),
    ('Star("a")', 'Star: the number of leaves must be an integer >= 0, got "a"'),
    ("Path(-1)", "Path: the number of edges must be an integer >= 0, got -1"),
    ("Cycle(0)", "Cycle: the number of edges must be an integer >= 1, got 0"),
    ("Cycle(-3)", "Cycle: the number of edges must be an integer >= 1, got -3"),
    ("Theta(-2)", "Theta: the number of paths must be an integer >= 1, got -2"),
    ("Theta(0)", "Theta: the number of paths must be an integer >= 1, got 0"),
    ("Theta(3, 0)", "Theta: the length of the paths must be an integer >= 1, got 0"),
    ("Theta(3, 2, 1)", "Theta takes 1 or 2 arguments, Theta(k) or Theta(k, length), not 3"),
    ("CompleteGraph(-1)", "CompleteGraph: the number of vertices must be an integer >= 0, got -1"),
    ("CompleteBipartiteGraph(-1, 2)",
     "CompleteBipartiteGraph: the size p of the first part must be an integer >= 0, got -1"),
    ("CompleteBipartiteGraph(2, -1)",
     "CompleteBipartiteGraph: the size q of the second part must be an integer >= 0, got -1"),
    ("Wheel(0)", "Wheel: the number of rim vertices must be an integer >= 1, got 0"),
    ("Grid(-1, 2)", "Grid: the number of rows must be an integer >= 1, got -1"),
    ("Grid(2, 0)", "Grid: the number of columns must be an integer >= 1, got 0"),
    ("RandomTree(-5)", "RandomTree: the number of edges must be an integer >= 0, got -5"),
    ("RandomTree(3, [1])", "RandomTree: the seed must be an integer or a string, got [ 1 ]"),
    ("RandomTree(3, 1, 2)",
     "RandomTree takes 1 or 2 arguments, RandomTree(k) or RandomTree(k, seed), not 3"),
])
def test_a_bad_size_is_an_error_at_the_users_call(call, message):
    # a fresh session: the stdlib is loaded by this very statement
    e = error_of(S(), f"x := 1;;\ny := {call};")
    assert e.message == message
    assert (e.file, e.line, e.column, e.end_column) == ("<input>", 2, 6, 6 + len(call))
    assert e.source_line == f"y := {call};" and e.stack == []
    assert "families.brd" not in str(e)


def test_inside_a_function_the_caret_is_at_the_call_and_the_stack_above_it():
    s = S()
    e = error_of(s, "f := function(n)\n  return Cycle(n);\nend;;\nf(0);")
    assert e.message == "Cycle: the number of edges must be an integer >= 1, got 0"
    assert (e.line, e.column, e.source_line) == (2, 10, "  return Cycle(n);")
    assert e.stack == ["called from f(...) at <input>:4:1"]
    # through a builtin calling the family: the builtin's call is the place
    e = error_of(s, "L := List([3, 0], Cycle);")
    assert (e.line, e.column, e.end_column) == (1, 6, 25) and e.message.startswith("Cycle:")


def test_a_read_file_is_named(tmp_path):
    f = tmp_path / "mine.brd"
    f.write_text("x := 1;\nT := Star(-1);\n")
    e = error_of(S(), f'Read("{f}");')
    assert (e.file, e.line, e.column) == (str(f), 2, 6)
    assert e.message.startswith("Star: the number of leaves")
    assert e.stack and e.stack[0].startswith(f'called from Read("{f}")')


def test_the_stdlib_error_text_has_the_users_file_line_and_caret():
    e = error_of(S(), "Star(-1);")
    assert str(e) == ("<input>:1:1: error: Star: the number of leaves must be an integer >= 0, got -1\n"
                      "Star(-1);\n^^^^^^^^")


def test_error_in_a_users_function_still_names_the_error_call():
    e = error_of(S(), 'f := function() Error("mine"); end;;\nf();')
    assert (e.message, e.line, e.column) == ("mine", 1, 17)
    assert e.stack == ["called from f(...) at <input>:2:1"]


@pytest.mark.parametrize("src, expected", [
    ("Star(0);", families.star(0)), ("Path(0);", families.path_graph(0)),
    ("Cycle(1);", families.cycle(1)), ("Theta(1);", families.theta(1)),
    ("Theta(2, 1);", families.theta(2, 1)), ("Wheel(1);", families.wheel(1)),
    ("CompleteGraph(0);", families.complete_graph(0)),
    ("CompleteBipartiteGraph(0, 2);", families.complete_bipartite_graph(0, 2)),
    ("Grid(1, 1);", families.grid(1, 1)), ("RandomTree(0, 3);", families.random_tree(0, 3)),
])
def test_the_edges_of_the_domains_still_work(src, expected):
    assert S().run(src) == expected


@pytest.mark.parametrize("f, args, message", [
    (families.star, (-1,), "star: the number of leaves must be an integer >= 0, got -1"),
    (families.star, (True,), "star: the number of leaves must be an integer >= 0, got True"),
    (families.path_graph, (1.5,), "path_graph: the number of edges must be an integer >= 0, got 1.5"),
    (families.cycle, (0,), "cycle: the number of edges must be an integer >= 1, got 0"),
    (families.theta, (-2,), "theta: the number of paths must be an integer >= 1, got -2"),
    (families.theta, (3, 0), "theta: the length of the paths must be an integer >= 1, got 0"),
    (families.complete_graph, (-1,), "complete_graph: the number of vertices must be an integer >= 0, got -1"),
    (families.complete_bipartite_graph, (1, -1),
     "complete_bipartite_graph: the size q of the second part must be an integer >= 0, got -1"),
    (families.wheel, (0,), "wheel: the number of rim vertices must be an integer >= 1, got 0"),
    (families.grid, (-1, 2), "grid: the number of rows must be an integer >= 1, got -1"),
    (families.random_tree, (-5,), "random_tree: the number of edges must be an integer >= 0, got -5"),
    (families.random_multigraph, (0, 5),
     "random_multigraph: the number of vertices must be >= 1 when there are edges, got 0"),
    (families.random_multigraph, (3, -1), "random_multigraph: the number of edges must be an integer >= 0, got -1"),
])
def test_the_python_families_check_their_sizes(f, args, message):
    with pytest.raises(GraphError) as e:
        f(*args)
    assert str(e.value) == message


def test_the_python_families_keep_their_small_cases():
    import numpy as np
    assert families.star(np.int64(3)) == families.star(3)
    assert families.random_multigraph(0, 0).num_vertices == 0
    # connected: the spanning tree comes first even if fewer edges were asked for
    assert families.random_multigraph(5, 2, seed=1).num_edges == 4

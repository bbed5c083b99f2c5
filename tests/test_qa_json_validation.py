"""Presentation and motion documents are checked against their formats
(INTERFACES.md, "Presentation interchange"): a missing or wrong field is an
error naming it, in Python and through the language's Import; every document
the library writes still loads."""
import copy
import io
import json

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from braidlang.errors import BraidlangError
from braidlang.families import cycle, star
from braidlang.groups import braid_group, pure_braid_group
from braidlang.interchange import (InterchangeError, from_json, motion_from_json, motion_to_json,
                                   to_json)
from braidlang.motion import Motion, MotionError
from braidlang.presentation import Presentation, PresentationError
from braidlang.session import Session

FIELDS = ("graph", "robots", "ordered", "base", "generators", "relators")


def doc(B=None) -> dict:
    """A valid document (a fresh copy) of B_2 of the triod, or of B."""
    return json.loads(json.dumps(to_json(B if B is not None else braid_group(star(3), 2))))


def small() -> dict:
    """A small hand-written valid document: one robot round a triangle."""
    return {"format": "braidlang-presentation/1",
            "graph": {"vertices": ["a", "b", "c"], "edges": [["a", "b"], ["b", "c"], ["c", "a"]]},
            "robots": 1, "ordered": False, "base": ["a"],
            "generators": [{"name": "g1", "description": "once round",
                            "motion": {"configs": [["a"], ["b"], ["c"], ["a"]], "edges": [0, 1, 2]}}],
            "relators": [[["g1", 2]]]}


def bad(d: dict, match: str):
    """Both readers refuse d with a message containing ``match``."""
    with pytest.raises(InterchangeError) as e:
        from_json(d)
    assert match in str(e.value), str(e.value)
    with pytest.raises(PresentationError) as e2:
        Presentation.from_json(d)
    assert match in str(e2.value), str(e2.value)
    return str(e.value)


def test_the_small_document_is_valid():
    P = from_json(small())
    assert P.generator_names == ("g1",) and [r.letters for r in P.relators] == [(1, 1)]
    assert P.motion(0).is_loop and P.base == ("a",)


# ------------------------------------------------------------- fields
def test_a_document_with_no_fields_says_which_it_needs():
    # the QA script e33: it used to load as a group with no generators
    msg = bad({"format": "braidlang-presentation/1", "x": 1}, "has none of them")
    assert msg == ("bad presentation: a presentation document needs 'graph', 'robots', 'ordered', "
                   "'base', 'generators' and 'relators'; this one has none of them")


@pytest.mark.parametrize("field", FIELDS)
def test_each_missing_field_is_named(field):
    d = small()
    del d[field]
    assert bad(d, f"this one has no '{field}'").endswith(f"has no '{field}'")


def test_not_an_object():
    # Presentation.from_json([1, 2]) raised a raw AttributeError
    with pytest.raises(PresentationError, match=r"must be a JSON object, not \[1, 2\]"):
        Presentation.from_json([1, 2])
    with pytest.raises(InterchangeError, match=r"a braidlang document must be a JSON object "
                                               r"with a 'format', not \[1, 2\]"):
        from_json([1, 2])


@pytest.mark.parametrize("field, value, match", [
    ("robots", "two", "'robots' must be an integer >= 0, not \"two\""),
    ("robots", -1, "'robots' must be an integer >= 0, not -1"),
    ("robots", True, "'robots' must be an integer >= 0, not true"),
    ("robots", 1.0, "'robots' must be an integer >= 0, not 1.0"),
    ("ordered", "yes", "'ordered' must be true or false, not \"yes\""),
    ("ordered", 0, "'ordered' must be true or false, not 0"),
    ("generators", {"g1": 1}, "'generators' must be a list, not {\"g1\": 1}"),
    ("relators", "g1^2", "'relators' must be a list, not \"g1^2\""),
    ("graph", [1], "'graph' must be an object with 'vertices' and 'edges' (or null), not [1]"),
    ("graph", {"vertices": ["a"]}, "'graph' must be an object with 'vertices' and 'edges'"),
    ("graph", {"vertices": "abc", "edges": []}, "'graph': 'vertices' must be a list of names"),
    ("graph", {"vertices": ["a", 1], "edges": []}, "'graph': 'vertices' must be a list of names"),
    ("graph", {"vertices": ["a", "b"], "edges": [["a"]]}, "'graph': edge 0 must be a pair"),
    ("graph", {"vertices": ["a", "b"], "edges": [["a", "z"]]}, "'graph': edge 0 = a - z uses "
                                                               "unknown vertex 'z'"),
    ("method", 3, "'method' must be a string, not 3"),
    ("trace", "built", "'trace' must be a list of strings, not \"built\""),
])
def test_wrong_types_are_named(field, value, match):
    bad(dict(small(), **{field: value}), match)


# --------------------------------------------------------------- base
def test_base_must_hold_robots_vertices_of_the_graph():
    # the QA file badbase.json: robots 2 with a one-vertex base was accepted
    d = {"format": "braidlang-presentation/1", "graph": {"vertices": ["a", "b"], "edges": [["a", "b"]]},
         "robots": 2, "ordered": False, "base": ["a"], "generators": [], "relators": []}
    bad(d, "'base' has 1 vertex, but 'robots' is 2")
    bad(dict(d, base=["a", "z"]), "'base': 'z' is not a vertex of the graph")
    bad(dict(d, base=["a", "a"]), "'base' puts two robots at 'a'")
    bad(dict(d, base=["a", "a"], ordered=True), "'base' puts two robots at 'a'")
    bad(dict(d, base="ab"), "'base' must be a list of vertex names (or null), not \"ab\"")
    bad(dict(d, graph=None), "'base' names vertices of the graph, but 'graph' is null")
    assert from_json(dict(d, base=["b", "a"])).base == ("b", "a")


# ---------------------------------------------------------- generators
def test_generators_must_be_loops_at_the_base():
    d = small()
    d["generators"][0]["motion"] = {"configs": [["a"], ["b"]], "edges": [0]}
    bad(d, "generator 'g1': its motion ends at [b], not at the base [a] "
           "(a generator's motion is a loop at the base)")
    d["generators"][0]["motion"] = {"configs": [["b"], ["c"], ["b"]], "edges": [1, 1]}
    bad(d, "generator 'g1': its motion starts at [b], not at the base [a]")
    d = small()
    d["base"] = None
    bad(d, "generator 'g1' has a motion, but 'base' is null")
    d = small()
    d["generators"][0]["motion"]["configs"][1] = ["z"]
    bad(d, "generator 'g1': bad motion: configuration 2: no vertex 'z' in the graph")
    d = small()
    d["generators"][0]["motion"]["edges"] = [0, "1", 2]
    bad(d, "generator 'g1': bad motion: step 2: the edge must be an index or [index, -1]")
    d = small()
    d["generators"][0]["motion"]["edges"] = [0, 1]
    bad(d, "generator 'g1': bad motion: a motion of 4 configurations has 3 steps, but 2 edges")
    d = small()
    d["generators"][0] = {"description": "no name"}
    bad(d, "generator 1 must be an object with a 'name' (a string)")
    d = small()
    d["generators"][0]["description"] = 7
    bad(d, "generator 'g1': 'description' must be a string, not 7")
    d = small()
    d["generators"].append(dict(d["generators"][0]))
    bad(d, "generator names must be distinct; repeated: g1")


def test_a_pure_group_checks_the_base_in_robot_order():
    d = doc(pure_braid_group(cycle(3), 2))
    assert from_json(d).base == tuple(d["base"])
    d["base"] = d["base"][::-1]     # the same vertices, the robots swapped
    bad(d, "its motion starts at")


# ------------------------------------------------------------ relators
@pytest.mark.parametrize("rel, match", [
    ([["g7", 1]], "relator 1 uses unknown generator 'g7'"),
    ([["g1", 0]], "relator 1: the exponent of 'g1' must be a nonzero integer, not 0"),
    ([["g1", "x"]], "relator 1: the exponent of 'g1' must be a nonzero integer, not \"x\""),
    ([["g1", 1.5]], "the exponent of 'g1' must be a nonzero integer, not 1.5"),
    ([["g1", True]], "the exponent of 'g1' must be a nonzero integer, not true"),
    ([["g1"]], "relator 1: each part must be a pair [generator, exponent], not [\"g1\"]"),
    ([[["g1"], 1]], "each part must be a pair [generator, exponent]"),
    ("g1", "relator 1 must be a list of [generator, exponent] pairs, not \"g1\""),
    ([["g1", 10 ** 8]], "the relators are too long"),
])
def test_bad_relators(rel, match):
    d = small()
    d["relators"] = [rel]
    bad(d, match)


def test_the_badtypes_file_names_robots_first():
    # the QA file badtypes.json: robots "two" and exponent "x"
    d = {"format": "braidlang-presentation/1", "graph": {"vertices": ["a", "b"], "edges": [["a", "b"]]},
         "robots": "two", "ordered": False, "base": ["a"], "generators": [], "relators": [[["g1", "x"]]]}
    bad(d, "'robots' must be an integer >= 0, not \"two\"")


# ------------------------------------------- what the library writes loads
def test_documents_without_motions_still_load():
    P = from_json(doc(Presentation.from_gap('F := FreeGroup("a", "b");; G := F / [ F.1^3 ];;')))
    assert P.graph is None and P.base is None and [r.letters for r in P.relators] == [(1, 1, 1)]
    for n in (0, 1):
        B = braid_group(star(3), n)
        assert to_json(from_json(doc(B))) == doc(B)


def test_syllables_with_any_exponent_load():
    d = small()
    d["relators"] = [[["g1", 3], ["g1", -5]]]
    assert [r.letters for r in from_json(d).relators] == [(-1, -1)]


# --------------------------------------------------------------- motions
def motion_doc() -> dict:
    return json.loads(json.dumps(motion_to_json(Motion.random_walk(cycle(4), ["1", "3"], 5, seed=1))))


@pytest.mark.parametrize("field", ["graph", "robots", "ordered", "configs"])
def test_motion_documents_need_their_fields(field):
    d = motion_doc()
    del d[field]
    with pytest.raises(InterchangeError, match=f"this one has no '{field}'"):
        motion_from_json(d)


def test_motion_document_may_leave_out_its_graph_when_given_one():
    d = motion_doc()
    G = motion_from_json(d).graph
    del d["graph"]
    assert motion_from_json(d, G).graph is G


@pytest.mark.parametrize("change, match", [
    ({"robots": "2"}, "bad motion: 'robots' must be an integer >= 0, not \"2\""),
    ({"ordered": "no"}, "bad motion: 'ordered' must be true or false, not \"no\""),
    ({"configs": "12"}, "bad motion: 'configs' must be a list of configurations, not \"12\""),
    ({"configs": [[1, 3]]}, "bad motion: configuration 1 must be a list of vertex names, not [1, 3]"),
    ({"configs": [["1", "9"]], "edges": []}, "bad motion: configuration 1: no vertex '9' in the graph"),
    ({"edges": 3}, "bad motion: 'edges' must be a list of edge indices, not 3"),
    ({"edges": [0, [1, 2], 0, 0, 0]}, "bad motion: step 2: the edge must be an index or [index, -1]"),
    ({"robots": 3}, "bad motion: the document says 3 robots, but its configurations have 2"),
    ({"graph": {"vertices": "1234", "edges": []}}, "bad motion: 'graph': 'vertices' must be a list"),
])
def test_bad_motion_fields(change, match):
    with pytest.raises(InterchangeError) as e:
        motion_from_json(dict(motion_doc(), **change))
    assert match in str(e.value), str(e.value)


def test_motion_from_json_checks_the_shape():
    G = cycle(4)
    with pytest.raises(MotionError, match="a motion must be an object with 'configs' and 'edges'"):
        Motion.from_json(G, [["1"]])
    with pytest.raises(MotionError, match="a motion needs 'configs'"):
        Motion.from_json(G, {"edges": []})
    # tuples from Python, and a leftout edge list, are still fine
    assert Motion.from_json(G, {"configs": [("1",), ("2",)]}).word == (1,)


def test_graph_documents_check_their_lists():
    from braidlang.interchange import graph_from_json
    with pytest.raises(InterchangeError, match="'vertices' must be a list, not \"abc\""):
        graph_from_json({"vertices": "abc", "edges": []})
    with pytest.raises(InterchangeError, match="'edges' must be a list, not 5"):
        graph_from_json({"vertices": ["a"], "edges": 5})
    with pytest.raises(InterchangeError, match="origin must give"):
        graph_from_json({"vertices": ["a", "b"], "edges": [["a", "b"]], "origin": ["x"],
                         "parent": {"vertices": ["a", "b"], "edges": [["a", "b"]]}})


# ----------------------------------------------------------------- fuzz
def _paths(x, path=()):
    """Every place in a JSON value: the paths of its dict keys and list items."""
    yield path
    if isinstance(x, dict):
        for k, v in x.items():
            yield from _paths(v, path + (k,))
    elif isinstance(x, list):
        for i, v in enumerate(x[:4]):
            yield from _paths(v, path + (i,))


_JUNK = [None, True, 0, -1, 7, 1.5, "", "a", "zz", [], [1], ["a"], [["a", 1]], {}, {"x": 1}]
_DOCS = [small(), doc(), doc(pure_braid_group(cycle(3), 2)), motion_doc()]


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, len(_DOCS) - 1), st.data())
def test_a_damaged_document_is_refused_with_an_interchange_error(k, data):
    d = copy.deepcopy(_DOCS[k])
    paths = list(_paths(d))[1:]
    path = data.draw(st.sampled_from(paths))
    parent = d
    for key in path[:-1]:
        parent = parent[key]
    if data.draw(st.booleans()) and isinstance(parent, dict):
        del parent[path[-1]]
    else:
        parent[path[-1]] = data.draw(st.sampled_from(_JUNK))
    try:
        from_json(d)      # some damage leaves a valid document (a description changed)
    except InterchangeError:
        pass
    if d.get("format") == "braidlang-presentation/1":
        try:
            Presentation.from_json(d)
        except PresentationError:
            pass


# ------------------------------------------------------------ language
def test_import_reports_the_field_at_the_users_call(tmp_path):
    p = tmp_path / "bad.json"
    p.write_text('{"format": "braidlang-presentation/1", "x": 1}')
    s = Session(out=io.StringIO())
    with pytest.raises(BraidlangError) as e:
        s.run(f'x := 1;;\nB := Import("{p}");', "user.brd")
    err = e.value
    assert (err.file, err.line, err.column) == ("user.brd", 2, 6)
    assert err.message.startswith("Import: bad presentation: a presentation document needs 'graph'")
    lines = err.formatted().splitlines()
    assert lines[0].startswith("user.brd:2:6: error: Import: bad presentation:")
    assert lines[2].startswith("     ^")


# ------------------------------------------- rewriting an imported group
def test_an_imported_group_says_how_to_rewrite_in_both_worlds():
    B = braid_group(star(3), 2)
    P = from_json(doc(B))
    with pytest.raises(PresentationError) as e:
        P.rewrite(B.motion(0))
    assert str(e.value) == ("this presentation was read from JSON and cannot rewrite loops as "
                            "words; build the group again (e.g. with BraidGroup in the language, "
                            "braid_group in Python) to rewrite")
    Q = from_json(doc(pure_braid_group(cycle(3), 2)))
    with pytest.raises(PresentationError, match="PureBraidGroup in the language, pure_braid_group "
                                                "in Python"):
        Q.simplified().rewrite(Q.motion(0))


def test_word_on_an_imported_group_in_the_language(tmp_path):
    s = Session(out=io.StringIO())
    p = tmp_path / "b.json"
    s.run(f'B := BraidGroup(Triod(), 2);; Export(B, "{p}");')
    with pytest.raises(BraidlangError) as e:
        s.run(f'C := Import("{p}");;\nWord(C, Motion(GeneratorsOfGroup(C)[1]));', "w.brd")
    assert (e.value.line, e.value.column) == (2, 1)
    assert e.value.message.startswith("Word: this presentation was read from JSON")
    assert "BraidGroup in the language" in e.value.message
    # a group that never had motions has nothing to rebuild from
    s.run(f'Export(FreeGroup(1), "{tmp_path / "f.json"}");')
    with pytest.raises(BraidlangError, match="it is no braid group"):
        s.run(f'Word(Import("{tmp_path / "f.json"}"), PlanMotion(Triod(), ["1"], ["1"]));')

"""The examples and the transcripts: every script runs, its key lines are there,
every transcript (examples/*.tst, stdlib/*.tst) passes, and the figures the
examples print agree with computations made here independently of braidlang's
engine (cell counts by brute force, optimal plans by an assignment problem)."""
from __future__ import annotations

import itertools
import json
import math
import os
import subprocess
import sys

import networkx as nx
import pytest
from scipy.optimize import linear_sum_assignment

from braidlang.transcript import run_transcript, transcript_files

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXAMPLES = os.path.join(ROOT, "examples")
CACHE = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")

# Lines each example must print (whole lines), beyond exiting with status 0.
KEY_LINES = {
    "tour.brd": [
        "B_2(T) = <fp group with 1 generator and 0 relators>, abelian invariants [ 0 ]",
        "g1: the robots at a and v exchange places, passing at v [made as: two robots swap at v using edges 3, 2, 1]",
        "3 robots, exactly on T: <fp group with 0 generators and 0 relators>",
        "predicted rank 4; computed <fp group with 4 generators and 0 relators>",
        "<fp group with 7 generators and 1 relator> with abelian invariants "
        "[ 0, 0, 0, 0, 0, 0, 2 ], Euler characteristic -5",
        "<fp group with 5 generators and 1 relator> with abelian invariants "
        "[ 0, 0, 0, 0, 2 ], Euler characteristic -3",
        "light planar: true",
        "  relator g1^-1*g4*g1*g4^-1",
        "m * m^-1 is null-homotopic: true",
        "the swap is null-homotopic: false",
        "the swap, twice, as a word: g1^2",
        "Order(g) = infinity, Size(B) = infinity, g^2 = g*g: true",
        "B_2(K_4) is abelian: false",
        "Verify(B): verification passed",
    ],
    "factory.brd": [
        "fewest possible moves: 6",
        "optimal plan: <motion of 3 robots in 6 steps from [dock1, dock2, press] "
        "to [dock1, paint, store]>",
        "the paper's planner: <motion of 3 robots in 8 steps from [dock1, dock2, press] "
        "to [dock1, paint, store]>",
        "the two plans are homotopic: false",
        "numbered carts: <ordered motion of 3 robots in 8 steps from [dock1, dock2, press] "
        "to [paint, store, dock1]>",
        "rounds: 4; no plan takes fewer than 3",
        "robot 3 at press moves along edge 5 to j1",
        "B_2(Floor) = <fp group with 8 generators and 0 relators>, abelian invariants "
        "[ 0, 0, 0, 0, 0, 0, 0, 0 ]",
    ],
    "growing.brd": [
        "add hanging edge s1 - w3:  <fp group with 1 generator and 0 relators>, H_1 [ 0 ], "
        "Betti number 0, planar true",
        "close cycle w1 - s3:  <fp group with 3 generators and 0 relators>, H_1 [ 0, 0, 0 ], "
        "Betti number 1, planar true",
        "close cycle w3 - s3:  <fp group with 5 generators and 1 relator>, "
        "H_1 [ 0, 0, 0, 0, 2 ], Betti number 4, planar false",
        "edge 3 (s1 - w3), 2 robots on 4 vertices: pro:AddHangingEdgeUnordered",
        "edge 9 (w3 - s3), 2 robots on 6 vertices: pro:CreateCyclesUnordered",
    ],
    "ci_checks.brd": ["ok  B_2(triod) = Z", "ok  H_1(B_2(Petersen))", "all checks passed"],
    "kuratowski.brd": [
        "  UD(G, 2) is a non-orientable surface with 7 cross-caps (Euler characteristic -5)",
        "  OD(G, 2) is an orientable surface of genus 6 (Euler characteristic -10)",
        "  UD(G, 2) is a non-orientable surface with 5 cross-caps (Euler characteristic -3)",
        "  OD(G, 2) is an orientable surface of genus 4 (Euler characteristic -6)",
        "  homomorphisms onto Z/2: 127",
        "K_5 minus an edge: planar true, H_1(B_2) = [ 0, 0, 0, 0, 0, 0 ]",
    ],
    "homotopy.brd": [
        "1. [ -5, 3 ] and [ 3, -5 ] are homotopic: true",
        "2. the long way round 3 steps, the short way 1 step; homotopic: false",
        "   the difference is a loop: true; null-homotopic: false",
        "4. detour [ -2, 2, 3 ] has normal form [ 3 ]",
        "   swap twice trivial: false; swap then its reverse trivial: true",
    ],
    "conjecture.brd": [
        "octahedron: planar true, light false, B_2 has 8 generators and 4 relators, "
        "all commutators: true, H_1 = [ 0, 0, 0, 0, 0, 0, 0, 0 ]",
        "K_5: planar false, light false, B_2 has 7 generators and 1 relators, "
        "all commutators: false, H_1 = [ 0, 0, 0, 0, 0, 0, 2 ]",
        "  buildable as in lem:ChooseEdge: false; a commutator presentation: "
        "<fp group with 8 generators and 4 relators>",
        "up to 7 vertices: 984 graphs, buildable 758, commutator presentation found 763",
        "  G204: 6 vertices, 12 edges, planar true, light false, buildable false, found true, "
        "H_1 = [ 0, 0, 0, 0, 0, 0, 0, 0 ]",
    ],
    "exports.brd": [
        "<fp group with 5 generators and 0 relators>, abelian invariants [ 0, 0, 0, 0, 0 ]",
        'F := FreeGroup("g1", "g4", "g5", "g6", "g7");;',
        "Imported: <fp group with 5 generators and 0 relators>, abelian invariants "
        "[ 0, 0, 0, 0, 0 ]",
        "wrote wheel-braid-group.json, wheel.json, plan.json, wheel.svg and track.txt",
        "from an edge list: <graph with 4 vertices and 4 edges>, edges "
        "[ [ \"a\", \"b\" ], [ \"b\", \"c\" ], [ \"c\", \"a\" ], [ \"c\", \"d\" ] ]",
    ],
}


def braidlang(*args: str, cwd: str):
    env = dict(os.environ, PYTHONPATH=ROOT, XDG_CACHE_HOME=CACHE)
    return subprocess.run([sys.executable, "-m", "braidlang", *args], capture_output=True,
                          text=True, cwd=cwd, env=env, stdin=subprocess.DEVNULL, timeout=120)


def example_scripts() -> list[str]:
    return sorted(f for f in os.listdir(EXAMPLES) if f.endswith(".brd"))


def test_every_example_is_listed_and_has_a_transcript():
    scripts = example_scripts()
    assert len(scripts) >= 6 and "tour.brd" in scripts
    assert sorted(KEY_LINES) == scripts
    for s in scripts:
        assert os.path.exists(os.path.join(EXAMPLES, s[:-4] + ".tst")), s


@pytest.fixture(scope="module")
def run_example(tmp_path_factory):
    """Runs an example once, in a directory of its own; (process, directory)."""
    done = {}

    def run(name: str):
        if name not in done:
            d = tmp_path_factory.mktemp(name[:-4])
            done[name] = (braidlang(os.path.join(EXAMPLES, name), cwd=str(d)), d)
        return done[name]
    return run


@pytest.mark.parametrize("name", sorted(KEY_LINES))
def test_example_runs_and_prints_its_key_lines(name, run_example):
    p, _ = run_example(name)
    assert p.returncode == 0, p.stderr
    assert p.stderr == ""
    lines = p.stdout.splitlines()
    for key in KEY_LINES[name]:
        assert key in lines, key


TRANSCRIPTS = transcript_files([EXAMPLES, os.path.join(ROOT, "stdlib")])


def test_transcripts_exist():
    names = {os.path.relpath(t, ROOT) for t in TRANSCRIPTS}
    assert {"stdlib/families.tst", "stdlib/formulas.tst", "examples/tour.tst"} <= names


@pytest.mark.parametrize("path", TRANSCRIPTS, ids=lambda p: os.path.relpath(p, ROOT))
def test_transcript_passes(path):
    r = run_transcript(path)
    assert r.passed, r.diff


def test_the_command_line_runs_a_directory_of_transcripts():
    p = braidlang("--test", "stdlib", cwd=ROOT)
    report = p.stdout + p.stderr
    assert "stdlib/families.tst: ok" in report and "stdlib/formulas.tst: ok" in report
    assert p.returncode == 0, report


def test_a_failing_check_in_the_ci_script_stops_it_with_its_position(tmp_path):
    src = open(os.path.join(EXAMPLES, "ci_checks.brd")).read()
    bad = src.replace("EulerCharacteristic(K5, 2, true) = -10)",
                      "EulerCharacteristic(K5, 2, true) = -11)")
    assert bad != src
    (tmp_path / "ci.brd").write_text(bad)
    p = braidlang("ci.brd", cwd=str(tmp_path))
    assert p.returncode == 1
    first = p.stderr.splitlines()[0]
    assert first.startswith("ci.brd:") and ": error: Assertion failure" in first
    assert "failed: chi OD(K_5, 2) = -10" in first
    assert "called from Check(...) at ci.brd:" in p.stderr
    assert "ok  chi UD(K_5, 2) = -5" not in p.stdout  # it stopped at the failure


def test_exports_write_readable_files(run_example):
    p, tmp_path = run_example("exports.brd")
    assert p.returncode == 0, p.stderr
    d = json.loads((tmp_path / "wheel-braid-group.json").read_text())
    assert d["format"] == "braidlang-presentation/1" and d["robots"] == 2
    assert d["ordered"] is False and len(d["generators"]) == 5 and d["relators"] == []
    verts, edges = d["graph"]["vertices"], d["graph"]["edges"]
    assert sorted(verts) == ["1", "2", "3", "4", "h"] and len(edges) == 8
    for g in d["generators"]:
        m = g["motion"]
        assert m["configs"][0] == m["configs"][-1] == d["base"]
        assert len(m["edges"]) == len(m["configs"]) - 1
        for a, b, k in zip(m["configs"], m["configs"][1:], m["edges"]):
            # one robot crosses edge k: the configurations differ at its two ends
            moved = set(a) ^ set(b)
            assert moved == set(edges[k]), (a, b, edges[k])
    plan = json.loads((tmp_path / "plan.json").read_text())
    assert plan["configs"][0] == ["1", "2"] and sorted(plan["configs"][-1]) == ["3", "h"]
    assert (tmp_path / "wheel.svg").read_text().lstrip().startswith(("<?xml", "<svg"))


# Independent computations of figures the examples print.

def brute_force_cells(G: nx.MultiGraph, n: int, ordered: bool) -> list[int]:
    """Cells of UD(G, n) / OD(G, n): n cells of G with disjoint closures, k of them edges."""
    cells = [frozenset([v]) for v in G.nodes] + [frozenset(e[:2]) for e in G.edges]
    counts = [0] * (n + 1)
    for choice in itertools.combinations(range(len(cells)), n):
        closures = [cells[i] for i in choice]
        if sum(map(len, closures)) == len(frozenset().union(*closures)):
            counts[sum(len(c) == 2 for c in closures)] += 1
    if ordered:  # the n robots on n distinct cells, in every order
        counts = [c * math.factorial(n) for c in counts]
    return counts


@pytest.mark.parametrize("G, ud, od", [
    (nx.complete_graph(5), [10, 30, 15], [20, 60, 30]),
    (nx.complete_bipartite_graph(3, 3), [15, 36, 18], [30, 72, 36]),
])
def test_kuratowski_cell_counts_agree_with_brute_force(G, ud, od, run_example):
    G = nx.MultiGraph(G)
    assert brute_force_cells(G, 2, False) == ud
    assert brute_force_cells(G, 2, True) == od
    p, _ = run_example("kuratowski.brd")
    assert f"  cells of UD(G, 2): [ {', '.join(map(str, ud))} ], " \
           f"of OD(G, 2): [ {', '.join(map(str, od))} ]" in p.stdout.splitlines()


def test_factory_plan_lengths_agree_with_an_assignment_problem():
    floor = nx.Graph([("dock1", "j1"), ("j1", "j2"), ("j2", "j3"), ("j3", "dock2"),
                      ("j1", "press"), ("j2", "paint"), ("j3", "pack"), ("pack", "store"),
                      ("j1", "bypass"), ("bypass", "j3")])
    start, goal = ["dock1", "dock2", "press"], ["paint", "store", "dock1"]
    dist = dict(nx.all_pairs_shortest_path_length(floor))
    cost = [[dist[s][g] for g in goal] for s in start]
    rows, cols = linear_sum_assignment(cost)
    assert sum(cost[r][c] for r, c in zip(rows, cols)) == 6     # unordered: any cart any job
    assert sum(cost[i][i] for i in range(3)) == 8               # numbered carts: cart i to goal i


def doc_transcripts(path: str) -> list[tuple[int, str]]:
    """The indented ``brd> `` examples of a documentation page, as transcripts."""
    blocks, current, start = [], [], 0
    lines = open(path).read().splitlines() + [""]
    for i, line in enumerate(lines, 1):
        if line.startswith("    ") or (current and not line.strip()):
            if not current:
                start = i
            current.append(line[4:])
            continue
        if current:
            body = [ln for ln in current if not ln.startswith("#")]
            if body and body[0].startswith("brd> "):
                blocks.append((start, "\n".join(current).rstrip() + "\n"))
            current = []
    return blocks


DOC_BLOCKS = [(doc, line, text) for doc in ("LANGUAGE.md", "CLI.md")
              for line, text in doc_transcripts(os.path.join(ROOT, "docs", doc))]


def test_the_documentation_has_examples():
    assert sum(doc == "LANGUAGE.md" for doc, _, _ in DOC_BLOCKS) >= 4
    assert sum(doc == "CLI.md" for doc, _, _ in DOC_BLOCKS) >= 2


@pytest.mark.parametrize("doc, line, text", DOC_BLOCKS, ids=[f"{d}:{n}" for d, n, _ in DOC_BLOCKS])
def test_documentation_examples_print_what_they_say(doc, line, text):
    from braidlang.transcript import run_transcript_text
    r = run_transcript_text(text, f"docs/{doc}:{line}")
    assert r.passed, r.diff


def test_language_reference_lists_every_builtin():
    from braidlang import Session
    text = open(os.path.join(ROOT, "docs", "LANGUAGE.md")).read()
    names = set(Session().names()) - {"last", "last2", "last3"}
    missing = sorted(n for n in names if f"| `{n}(" not in text)
    assert missing == [], f"docs/LANGUAGE.md section 9 lacks {missing}"

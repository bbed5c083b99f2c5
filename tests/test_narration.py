"""Narration: every sentence is parsed back into claims, and each claim is checked
against the motion by code that shares nothing with braidlang.narration:
robots tracked from the configuration lists, homology chains of their walks,
free reduction by sympy, homotopy by the RAAG pile, passings re-detected."""
import re
from collections import Counter

import pytest
from hypothesis import HealthCheck, example, given, settings, strategies as st
from sympy.combinatorics.free_groups import free_group

from braidlang.families import (complete_bipartite_graph, complete_graph, cycle, grid,
                                random_multigraph, random_tree, star, theta, wheel)
from braidlang.graph import Graph
from braidlang.homotopy import is_null_homotopic
from braidlang.motion import Motion
from braidlang.narration import (LIMIT, analyse, cyclic_split, free_reduce, narrate,
                                 narrate_generator, passings, primitive_root, provenance)
from braidlang.planning import plan_motion


# ----------------------------------------------------------- independent facts
def tracks(m: Motion):
    """Per robot (numbered by its index in m.start) its steps (from, to, edge, sign),
    read off the configuration list and the edge list only."""
    g = m.graph
    cfgs, edges = m.configs, m.edges
    pos = list(cfgs[0])
    steps = [[] for _ in pos]
    for s, e in enumerate(edges):
        k, sgn = e if isinstance(e, tuple) else (e, 1)
        a, b = cfgs[s], cfgs[s + 1]
        if m.ordered:
            moved = [i for i in range(len(a)) if a[i] != b[i]]
            if moved:
                r, frm, to = moved[0], a[moved[0]], b[moved[0]]
            else:
                frm = to = g.edges[k][0]
                r = pos.index(frm)
        else:
            gone, new = set(a) - set(b), set(b) - set(a)
            frm, to = (gone.pop(), new.pop()) if gone else (g.edges[k][0],) * 2
            r = pos.index(frm)
        sign = sgn if frm == to else (1 if (frm, to) == g.edges[k] else -1)
        steps[r].append((frm, to, k, sign))
        pos[r] = to
    return steps, pos


def chain(steps) -> Counter:
    c = Counter()
    for _, _, k, s in steps:
        c[k] += s
    return c


def nonzero(c: Counter) -> dict:
    return {k: v for k, v in c.items() if v}


def trivial_in_free_group(g: Graph, steps) -> bool:
    """Whether a walk's edge word is trivial in the free group on the edges (sympy)."""
    F, *x = free_group(",".join(f"x{k}" for k in range(max(1, len(g.edges)))))
    w = F.identity
    for _, _, k, s in steps:
        w = w * x[k] ** s
    return w == F.identity


def permutation(m: Motion) -> dict[str, str]:
    """start vertex -> where that robot ends."""
    steps, end = tracks(m)
    return dict(zip(m.configs[0], end))


def passing_happened(m: Motion, robots: set[int], v: str) -> bool:
    """Some robot r of ``robots`` passes through v: it arrives at v along an
    edge a and, later in the same visit, leaves along another edge b, while a
    second robot y is away from v on a third side: that of the edge y last
    left v by or, before its first visit, of the edge it first arrives by
    (unknown, so accepted, for a robot that never comes to v).  A detour of r
    -- leaving v along an edge and coming back along that same edge before y
    comes to v or leaves it -- does not end the visit (on a tree: a trip into
    one arm and back, maybe up to y waiting in it); coming back along another
    edge (round a cycle) does."""
    timeline = []  # (robot, from, to, edge), loop-edge steps left out
    cfgs, edges = m.configs, m.edges
    pos = list(cfgs[0])
    for s, e in enumerate(edges):
        k = e[0] if isinstance(e, tuple) else e
        a, b = cfgs[s], cfgs[s + 1]
        if m.ordered:
            moved = [i for i in range(len(a)) if a[i] != b[i]]
            if not moved:
                continue
            r, frm, to = moved[0], a[moved[0]], b[moved[0]]
        else:
            gone, new = set(a) - set(b), set(b) - set(a)
            if not gone:
                continue
            frm, to = gone.pop(), new.pop()
            r = pos.index(frm)
        pos[r] = to
        timeline.append((r, frm, to, k))
    first_in = {}  # robot -> the edge it first arrives at v by
    for r, _, to, k in timeline:
        if to == v:
            first_in.setdefault(r, k)
    for r in robots:
        for y in robots - {r}:
            y_at, y_side = cfgs[0][y] == v, first_in.get(y)  # y at v; the side of v y is on
            arrived: set[int] = set()  # the edges r arrived at v by in its present visit
            detour = None  # the edge r left v by, while its coming back along it is a detour
            for z, frm, to, k in timeline:
                if z == y and v in (frm, to):
                    y_at, y_side = to == v, (k if frm == v else y_side)
                    detour = None
                elif z == r and frm == v:
                    if not y_at and any(a != k and y_side not in (a, k) for a in arrived):
                        return True
                    detour = k
                elif z == r and to == v:
                    arrived = (arrived | {k}) if detour == k else {k}
                    detour = None
    return False


# ----------------------------------------------------------- parsing sentences
def names(text: str) -> list[str]:
    """``a, b and c`` -> [a, b, c] (quotes removed; a summarised ``and 3 more`` dropped)."""
    text = re.sub(r" and \d+ more$", "", text.strip())
    parts = re.split(r", | and ", text)
    return [p.strip('"') for p in parts if p]


NAME = r'(?:"[^"]*"|[^\s,;()"]+)'
TIMES = r"(?P<times>once|twice|\d+ times)"
CYCLE = (rf"{TIMES} (?:around the cycle|along the closed walk) "
         rf"(?P<walk>{NAME}(?: - {NAME})+) \(edges (?P<edges>\d+(?: backwards)?(?:, \d+(?: backwards)?)*)\)")
SUMMARY = (r"(?P<stimes>once|twice|\d+ times) (?:around a cycle|along a closed walk) of (?P<len>\d+) edges"
           rf"(?: through (?P<through>.+?))?")
LOOPEDGE = r"(?P<lt>once|twice|\d+ times) around the loop edge (?P<le>\d+) at (?P<lv>" + NAME + ")"
WHO = rf"(?:the robot at (?P<at>{NAME})|robot (?P<num>\d+) \(at (?P<at2>{NAME})\))"
GROUP = r"(?:the robots at|robots [\d, and]+(?: and \d+ more)? \(at) (?P<list>.+?)\)?"


def times_of(t: str) -> int:
    return {"once": 1, "twice": 2}.get(t) or int(t.split()[0])


def walk_chain(g: Graph, walk: str, edges: str, times: str, base: int) -> Counter:
    vs = [w.strip('"') for w in walk.split(" - ")]
    es = [int(e.split()[0]) - base for e in edges.split(", ")]
    back = ["backwards" in e for e in edges.split(", ")]
    assert len(es) == len(vs) - 1 and vs[0] == vs[-1]
    k = times_of(times)
    c = Counter()
    for (a, b), e, bw in zip(zip(vs, vs[1:]), es, back):
        assert {a, b} == set(g.edges[e]), f"edge {e} does not join {a} and {b}"
        assert not bw or a == b
        c[e] += k * (-1 if bw or (a, b) != g.edges[e] else 1)
    return c, vs


def check_winding(g: Graph, steps, x, base: int, text: str) -> None:
    """A claimed walk around a cycle (full or summarised) against the robots' steps."""
    d = x.groupdict()
    have = chain(steps)
    assert not trivial_in_free_group(g, steps)
    if d.get("walk"):
        want, vs = walk_chain(g, x["walk"], x["edges"], x["times"], base)
        assert nonzero(have) == nonzero(want), text
        if "around the cycle" in text:
            assert len(set(vs[:-1])) == len(vs) - 1
        return
    # summarised: the reduced walk is at least as long as its homology chain, and
    # runs through the named vertices (which the robots visit)
    assert int(d["len"]) * times_of(d["stimes"]) >= sum(abs(v) for v in have.values())
    visited = {a for a, _, _, _ in steps} | {b for _, b, _, _ in steps}
    for v in names(d["through"] or ""):
        assert v in visited


def check(m: Motion, text: str, base: int = 0) -> dict:
    """Parse every clause of ``text`` and check it against m; return what was claimed."""
    g = m.graph
    steps, end = tracks(m)
    start = list(m.configs[0])
    robot_at = {v: i for i, v in enumerate(start)}
    moved = {i for i, s in enumerate(steps) if s}
    aside_all = {i for i in moved if end[i] == start[i] and trivial_in_free_group(g, steps[i])}
    claimed = {"perm": [], "stay": set(), "aside": set(), "wind": set(), "end": {}, "counted": 0}

    def robots_of(s: str) -> list[int]:
        return [robot_at[v] for v in names(s)]

    def robot(num: str | None, at: str) -> int:
        r = robot_at[at.strip('"')]
        if num is not None:
            assert r == int(num) - 1
        return r

    for c in text.split("; "):
        if c == "every robot returns to its start":
            assert m.ordered and all(a == b for a, b in zip(start, end))
            continue
        if c in ("the loop is null-homotopic", "yet the loop is not null-homotopic"):
            assert is_null_homotopic(m) == (c == "the loop is null-homotopic")
            continue
        x = re.fullmatch(rf"the robots at (?P<a>{NAME}) and (?P<b>{NAME}) exchange places(?P<rest>.*)", c) \
            or re.fullmatch(rf"the robots at (?P<list>.+?) move cyclically (?P<arrows>{NAME}(?: -> {NAME})+)"
                            r"(?P<rest>.*)", c) \
            or re.fullmatch(rf"(?P<count>\d+) robots move cyclically (?P<arrows>{NAME} -> {NAME})"
                            rf" -> \.\.\. -> {NAME}(?P<rest>.*)", c)
        if x:
            d = x.groupdict()
            if d.get("count"):
                a, b = [t.strip('"') for t in x["arrows"].split(" -> ")]
                assert end[robot_at[a]] == b
                cyc, r = [robot_at[a]], robot_at[b]
                while r != cyc[0]:
                    cyc.append(r)
                    r = robot_at[end[r]]
                assert len(cyc) == int(d["count"])
                seq = [start[r] for r in cyc]
            elif d.get("arrows"):
                seq = [t.strip('"') for t in x["arrows"].split(" -> ")]
                assert seq[0] == seq[-1] and names(x["list"]) == seq[:-1]
                seq = seq[:-1]
            else:
                seq = [x["a"].strip('"'), x["b"].strip('"')]
            for a, b in zip(seq, seq[1:] + seq[:1]):
                assert end[robot_at[a]] == b, f"the robot at {a} ends at {end[robot_at[a]]}, not {b}"
            rs = [robot_at[a] for a in seq]
            claimed["perm"].append(tuple(seq))
            rest = x["rest"]
            if rest.startswith(", together going "):
                y = re.fullmatch(f", together going (?:{CYCLE}|{SUMMARY}|{LOOPEDGE})", rest)
                assert y, rest
                walk = [st_ for r in rs for st_ in steps[r]]
                if y["le"]:
                    assert nonzero(chain(walk)).keys() == {int(y["le"]) - base}
                else:
                    check_winding(g, walk, y, base, rest)
            elif rest.startswith(", passing at "):
                for v in names(rest[len(", passing at "):]):
                    assert g.degree(v) >= 3 and passing_happened(m, set(rs), v)
            else:
                assert rest == "", rest
            continue
        x = re.fullmatch(rf"{WHO} (?:goes to (?P<via>{NAME}), )?runs (?:{CYCLE}|{SUMMARY}|{LOOPEDGE})"
                         r"(?P<back> and comes back)?", c)
        if x:
            r = robot(x["num"], x["at"] or x["at2"])
            assert end[r] == start[r]
            if x["le"] is not None:
                k = int(x["le"]) - base
                assert g.is_loop(k) and g.edges[k][0] == x["lv"].strip('"')
                assert nonzero(chain(steps[r])).keys() == {k} and not trivial_in_free_group(g, steps[r])
            else:
                check_winding(g, steps[r], x, base, c)
                if x["walk"]:
                    vs = x["walk"].split(" - ")
                    assert vs[0].strip('"') == (x["via"] or start[r]).strip('"')
                assert bool(x["via"]) == bool(x["back"])
            claimed["wind"].add(r)
            continue
        x = re.fullmatch(rf"{GROUP} each (?:run (?:{SUMMARY}|{LOOPEDGE})|come back along a walk that is "
                         r"not null-homotopic)", c)
        if x:
            for r in robots_of(x["list"]):
                assert end[r] == start[r] and not trivial_in_free_group(g, steps[r])
                claimed["wind"].add(r)
            continue
        x = re.fullmatch(rf"(?:{WHO} steps aside and returns|{GROUP} step aside and return|"
                         r"(?P<count>\d+) robots step aside and return)"
                         r"(?:, passing each other at (?P<p>.+))?", c)
        if x:
            if x["count"]:
                assert int(x["count"]) == len(aside_all)
                claimed["counted"] += int(x["count"])
                continue
            rs = robots_of(x["list"]) if x["list"] else [robot(x["num"], x["at"] or x["at2"])]
            assert set(rs) <= aside_all
            if x["p"]:
                for v in names(x["p"]):
                    assert passing_happened(m, aside_all, v)
            claimed["aside"] |= set(rs)
            continue
        x = re.fullmatch(r"(?:the other robot stays at|the others stay at|"
                         r"robots? [\d, and]+(?: and \d+ more)? stays? at|"
                         r"no robot moves: the robots? stays? at) (?P<list>.+)", c)
        if x:
            for r in robots_of(x["list"]):
                assert not steps[r], f"the robot at {start[r]} moves"
                claimed["stay"].add(r)
            if c.startswith("no robot moves"):
                assert len(m) == 0
            continue
        x = re.fullmatch(r"the (?P<count>\d+) others stay put", c)
        if x:
            assert int(x["count"]) == len(start) - len(moved)
            claimed["counted"] += int(x["count"])
            continue
        x = re.fullmatch(rf"{WHO} ends at (?P<e>{NAME})", c)
        if x:
            r = robot(x["num"], x["at"] or x["at2"])
            assert end[r] == x["e"].strip('"') != start[r]
            claimed["end"][r] = end[r]
            continue
        x = re.fullmatch(rf"{GROUP} end at (?P<e>.+)", c)
        if x:
            for r, e in zip(robots_of(x["list"]), names(x["e"])):
                assert end[r] == e != start[r]
                claimed["end"][r] = e
            continue
        x = re.fullmatch(r"(?P<count>\d+) robots end elsewhere", c)
        if x:
            assert int(x["count"]) <= sum(a != b for a, b in zip(start, end))
            continue
        raise AssertionError(f"unrecognised clause {c!r} in {text!r}")
    return claimed


def check_complete(m: Motion, text: str, base: int = 0) -> None:
    """Check every claim, and that the claims cover every robot exactly once
    (full detail, nothing summarised)."""
    cl = check(m, text, base)
    steps, end = tracks(m)
    start = list(m.configs[0])
    in_perm = {start.index(a) for seq in cl["perm"] for a in seq}
    parts = [in_perm, cl["stay"], cl["aside"], cl["wind"], set(cl["end"])]
    assert sum(map(len, parts)) == len(start) == len(set().union(*parts)), (text, parts)
    if m.is_loop and not m.ordered:
        perm = permutation(m)
        moved_cycles = {a for a, b in perm.items() if a != b}
        assert moved_cycles == {a for seq in cl["perm"] for a in seq}


# ----------------------------------------------------------- known motions
T = star(3)  # edges 0: 1-v, 1: v-2, 2: v-3


def star_swap():
    return Motion.from_configs(T, [["1", "2"], ["v", "2"], ["3", "2"], ["3", "v"], ["3", "1"],
                                   ["v", "1"], ["2", "1"]])


def test_swap_at_the_centre_of_a_star_two_robots():
    m = star_swap()
    text = narrate(m)
    assert text == "the robots at 1 and 2 exchange places, passing at v"
    check_complete(m, text)
    assert narrate(m * m) == "the robots at 1 and 2 step aside and return, passing each other at v; " \
                             "yet the loop is not null-homotopic"
    assert narrate(m * m.inverse()) == \
        "the robots at 1 and 2 step aside and return; the loop is null-homotopic"


def test_swap_at_the_centre_of_a_star_three_robots():
    S = star(3).subdivide(2)  # 1 - e0.1 - v - e1.1 - 2, v - e2.1 - 3
    m = Motion.from_configs(S, [["e0.1", "e1.1", "1"], ["v", "e1.1", "1"], ["e2.1", "e1.1", "1"],
                                ["e2.1", "v", "1"], ["e2.1", "e0.1", "1"], ["v", "e0.1", "1"],
                                ["e1.1", "e0.1", "1"]])
    text = narrate(m)
    assert text == "the robots at e0.1 and e1.1 exchange places, passing at v; the other robot stays at 1"
    check_complete(m, text)
    N = analyse(m)
    assert N.passing == [[S.index("v")]] and N.still == [m.start_idx.index(S.index("1"))]


def test_a_detour_into_the_waiting_robots_arm_keeps_the_passing():
    # neither robot goes through v in one visit: each steps into the arm the other
    # waits in and back on its way, so only the contracted visits are passings
    S = star(3).subdivide(2)  # 1 - e0.1 - v - e1.1 - 2, v - e2.1 - 3; edges 1, 2, 4 at v
    A, B = 0, 1  # A starts at v, B at e0.1 (robots numbered by the start configuration)
    m = Motion.from_configs(S, [["v", "e0.1"], ["e1.1", "e0.1"], ["2", "e0.1"],    # A into arm 2
                                ["2", "v"], ["2", "e1.1"], ["2", "v"],          # B up to A, back
                                ["2", "e2.1"], ["2", "3"],                      # B into arm 3
                                ["e1.1", "3"], ["v", "3"], ["e2.1", "3"], ["v", "3"],  # A up to B, back
                                ["e0.1", "3"], ["e0.1", "e2.1"], ["e0.1", "v"]])       # A to arm 1, B to v
    assert [S.vertices[v] for v in m.start_idx] == ["v", "e0.1"]
    # B from edge 1 to edge 4 while A is beyond edge 2; A from edge 2 to edge 1 while B is beyond 4
    assert passings(m, {A, B}) == Counter({S.index("v"): 2})
    text = narrate(m)
    assert text == "the robots at v and e0.1 exchange places, passing at v"
    check_complete(m, text)
    # the same detour with nobody passing: B goes up to A and back to where it came from
    d = Motion.from_configs(S, [["2", "e0.1"], ["2", "v"], ["2", "e1.1"], ["2", "v"], ["2", "e0.1"]])
    assert passings(d, {0, 1}) == Counter() and passings(d * d, {0, 1}) == Counter()
    assert narrate(d) == "the robot at e0.1 steps aside and returns; the other robot stays at 2; " \
                         "the loop is null-homotopic"


def test_conjugated_swap_keeps_its_junction():
    # a tree with two junctions: the swap happens at v, the conjugating path passes at w and back
    H = Graph.from_edges(["a", "v", "b", "c", "w", "d", "f"],
                         [("a", "v"), ("v", "b"), ("v", "c"), ("c", "w"), ("w", "d"), ("w", "f")])
    g = plan_motion(H, ["a", "b"], ["b", "a"], ordered=True)  # passes at v
    g = Motion(H, g.start_idx, g.word)
    assert narrate(g) == "the robots at a and b exchange places, passing at v"
    p = plan_motion(H, ["a", "b"], ["d", "f"], ordered=True)   # both to the far side of w
    p = Motion(H, p.start_idx, p.word)
    q = plan_motion(H, ["d", "f"], ["f", "d"], ordered=True)   # exchange at w
    q = Motion(H, q.start_idx, q.word)
    r = q * p.inverse()  # from d, f (exchanging them at w) to a, b
    loop = g.conjugate(r)  # based at d, f
    text = narrate(loop)
    assert loop.is_loop and text.startswith("the robots at d and f exchange places, passing at v")
    check_complete(loop, text)


def test_robot_around_a_cycle_of_a_theta_graph_while_others_stay():
    Th = theta(3, 2)  # a - p1.1 - b, a - p2.1 - b, a - p3.1 - b; edges 0..5
    m = Motion.from_configs(Th, [["a", "p3.1"], ["p1.1", "p3.1"], ["b", "p3.1"], ["p2.1", "p3.1"],
                                 ["a", "p3.1"]])
    text = narrate(m)
    assert text == ("the robot at a runs once around the cycle a - p1.1 - b - p2.1 - a (edges 0, 1, 3, 2); "
                    "the other robot stays at p3.1")
    check_complete(m, text)
    assert narrate(m ** 2).startswith("the robot at a runs twice around the cycle a - p1.1 - b - p2.1 - a")
    assert narrate(m, "pro:CreateCyclesUnordered", edge_base=1).endswith(
        "(edges 1, 2, 4, 3); the other robot stays at p3.1 [pro:CreateCyclesUnordered]")


def test_three_robots_rotate_around_a_square():
    C = cycle(4)  # edges 0: 1-2, 1: 2-3, 2: 3-4, 3: 4-1
    m = Motion.from_configs(C, [["1", "2", "3"], ["1", "2", "4"], ["1", "3", "4"], ["2", "3", "4"],
                                ["1", "2", "3"]])
    text = narrate(m)
    assert text == ("the robots at 1, 2, 3 move cyclically 1 -> 2 -> 3 -> 1, together going once "
                    "around the cycle 1 - 2 - 3 - 4 - 1 (edges 0, 1, 2, 3)")
    check_complete(m, text)


def test_three_robots_cycle_on_a_triangle_rich_graph():
    W = wheel(5)  # hub h, rim 1..5
    m = Motion.from_configs(W, [["1", "2", "3"], ["1", "2", "h"], ["1", "3", "h"], ["2", "3", "h"],
                                ["1", "2", "3"]])
    text = narrate(m)
    assert text.startswith("the robots at 1, 2, 3 move cyclically 1 -> 2 -> 3 -> 1, together going once "
                           "around the cycle")
    check_complete(m, text)
    # a robot that runs around a triangle, conjugated: "goes to ..., runs ... and comes back"
    tri = Motion.from_configs(W, [["h", "4"], ["1", "4"], ["2", "4"], ["h", "4"]])
    p = Motion.from_configs(W, [["h", "4"], ["h", "5"]])
    text = narrate(tri.conjugate(p.inverse()))
    assert text.startswith("the robot at h runs once around the cycle h - 1 - 2 - h")
    check_complete(tri.conjugate(p.inverse()), text)
    away = Motion.from_configs(W, [["5", "4"], ["h", "4"]])
    loop = away * tri * away.inverse()
    text = narrate(loop)
    assert text.startswith("the robot at 5 goes to h, runs once around the cycle h - 1 - 2 - h")
    check_complete(loop, text)


def test_ordered_loops():
    m = Motion(T, ["1", "2"], star_swap().word, ordered=False)
    o = Motion(T, ["1", "2"], (m * m).word, ordered=True)
    text = narrate(o)
    assert text == ("every robot returns to its start; robots 1 and 2 (at 1 and 2) step aside and return, "
                    "passing each other at v; yet the loop is not null-homotopic")
    check_complete(o, text)
    Th = theta(3, 2)
    o = Motion.from_configs(Th, [["p3.1", "a"], ["p3.1", "p1.1"], ["p3.1", "b"], ["p3.1", "p2.1"],
                                 ["p3.1", "a"]], ordered=True)
    text = narrate(o)
    assert text == ("every robot returns to its start; robot 2 (at a) runs once around the cycle "
                    "a - p1.1 - b - p2.1 - a (edges 0, 1, 3, 2); robot 1 stays at p3.1")
    check_complete(o, text)


def test_constant_non_loop_and_loop_edges():
    assert narrate(Motion(T, ["1", "2"], [])) == "no robot moves: the robots stay at 1, 2"
    m = Motion(T, ["1", "2"], [1, 3])
    assert narrate(m) == "the robot at 1 ends at 3; the other robot stays at 2"
    check_complete(m, narrate(m))
    L = cycle(1).add_edge("1", "1")  # two loop edges at 1
    m = Motion(L, ["1"], [1, 2, -1])
    text = narrate(m)
    assert text == "the robot at 1 runs once along the closed walk 1 - 1 - 1 - 1 (edges 0, 1, 0 backwards)"
    check_complete(m, text)
    assert narrate(Motion(L, ["1"], [2, 2])) == "the robot at 1 runs twice around the loop edge 1 at 1"


def test_vertex_names_with_commas_are_quoted():
    G = grid(2, 3)
    m = Motion(G, ["1,1", "1,2"], [])
    loop = plan_motion(G, ["1,1", "1,2"], ["1,2", "1,1"], ordered=True)
    loop = Motion(G, loop.start_idx, loop.word)
    text = narrate(loop)
    assert text.startswith('the robots at "1,1" and "1,2" exchange places')
    check_complete(loop, text)
    assert narrate(m) == 'no robot moves: the robots stay at "1,1", "1,2"'


def test_provenance_strips_wait_claims():
    assert provenance("two robots swap at 1 using edges 4, 2, 0; the other robots wait at 4") == \
        "two robots swap at 1 using edges 4, 2, 0"
    assert provenance("robot 2 crosses edge 2 (1 - 4) while robots 1 at 2 wait: stable letter of the "
                      "cylinder over OD({2}, 1) x e (lem:RecursiveConstructionOrdered (hanging edge))") == \
        ("robot 2 crosses edge 2 (1 - 4): stable letter of the cylinder over OD({2}, 1) x e "
         "(lem:RecursiveConstructionOrdered (hanging edge))")
    assert provenance("pro:CreateCyclesUnordered") == "pro:CreateCyclesUnordered"


def test_word_helpers_agree_with_sympy():
    F, a, b, c = free_group("a, b, c")
    gens = {1: a, 2: b, 3: c}
    word = lambda w: F.identity if not w else __import__("functools").reduce(  # noqa: E731
        lambda x, y: x * y, [gens[abs(t)] ** (1 if t > 0 else -1) for t in w])
    for w in ([1, 2, -2, -1, 3], [1, -1], [2, 1, 3, -1, -2], [1, 2, 1, 2, 1, 2]):
        r = free_reduce(w)
        assert word(r) == word(w) and all(r[i] != -r[i + 1] for i in range(len(r) - 1))
        tail, core = cyclic_split(r)
        assert word(tail + core + [-x for x in reversed(tail)]) == word(w)
        assert not core or core[0] != -core[-1]
    assert primitive_root([1, 2, 1, 2, 1, 2]) == ([1, 2], 3)
    assert primitive_root([1, 2, 1]) == ([1, 2, 1], 1)


# ----------------------------------------------------------- random loops
@st.composite
def loops(draw, ordered=False):
    nv = draw(st.integers(4, 8))
    ne = draw(st.integers(nv - 1, nv + 4))
    G = random_multigraph(nv, ne, seed=draw(st.integers(0, 10 ** 6)))
    n = draw(st.integers(1, min(4, nv - 1)))
    start = draw(st.permutations(list(G.vertices)))[:n]
    w = Motion.random_walk(G, start, draw(st.integers(0, 25)), seed=draw(st.integers(0, 10 ** 6)),
                           ordered=ordered)
    back = plan_motion(G, w.end, w.start, ordered=ordered)
    loop = w * back
    p = Motion.random_walk(G, start, draw(st.integers(0, 10)), seed=draw(st.integers(0, 10 ** 6)),
                           ordered=ordered)
    return p.inverse() * loop * p  # w * w' * w^-1, based at p's end


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(loops())
def test_random_unordered_loops_are_narrated_truly(m):
    text = narrate(m, limit=10 ** 6)
    check_complete(m, text)
    N = analyse(m)
    perm = permutation(m)
    start = list(m.configs[0])
    for cyc in N.cycles:  # the stated permutation is the motion's permutation
        for r, s in zip(cyc, cyc[1:] + cyc[:1]):
            assert perm[start[r]] == start[s]
    assert len(narrate(m)) <= LIMIT + 20


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(loops(ordered=True))
def test_random_ordered_loops_are_narrated_truly(m):
    text = narrate(m, limit=10 ** 6)
    check_complete(m, text)
    assert len(narrate(m)) <= LIMIT + 20


@st.composite
def crowded_loops(draw, ordered=False):
    """More robots and longer walks, so that sentences must be summarised."""
    nv = draw(st.integers(8, 14))
    G = random_multigraph(nv, draw(st.integers(nv - 1, nv + 8)), seed=draw(st.integers(0, 10 ** 6)))
    n = draw(st.integers(3, min(9, nv - 2)))
    start = draw(st.permutations(list(G.vertices)))[:n]
    w = Motion.random_walk(G, start, draw(st.integers(0, 150)), seed=draw(st.integers(0, 10 ** 6)),
                           ordered=ordered)
    return w * plan_motion(G, w.end, w.start, ordered=ordered)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.booleans().flatmap(lambda o: crowded_loops(ordered=o)))
def test_summarised_sentences_stay_short_and_true(m):
    check_complete(m, narrate(m, limit=10 ** 6))
    short = narrate(m)
    assert len(short) <= LIMIT
    check(m, short.removesuffix("; and more"))


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(5, 12), st.integers(0, 10 ** 6), st.integers(2, 5), st.integers(0, 60),
       st.integers(0, 10 ** 6))
@example(5, 103, 2, 20, 292)  # the passing robot steps into the arm the other waits in, and back
def test_exchanges_on_trees_name_their_junction(k, seed, n, steps, seed2):
    # on a tree robots can only exchange by passing at a vertex of degree >= 3
    G = random_tree(k, seed)
    start = list(G.vertices[:min(n, k)])
    w = Motion.random_walk(G, start, steps, seed=seed2)
    m = w * plan_motion(G, w.end, w.start)
    N = analyse(m)
    assert all(N.passing) and all(a is None for a in N.around)
    check_complete(m, narrate(m, limit=10 ** 6))


# ----------------------------------------------------------- generators
FAMILY = [("K4", complete_graph(4)), ("K5", complete_graph(5)), ("K33", complete_bipartite_graph(3, 3)),
          ("theta4", theta(4)), ("star5", star(5)), ("grid33", grid(3, 3))]


def _check_group(B):
    for gen in B.generators:
        m = gen.motion
        full = narrate(m, limit=10 ** 6)
        check_complete(m, full)
        short = narrate(m)
        assert len(short) <= LIMIT
        check(m, short.removesuffix("; and more"))  # summaries make fewer claims, all true
        assert narrate_generator(gen) == f"{short} [made as: {provenance(gen.description)}]"


@pytest.mark.parametrize("name, G", FAMILY)
@pytest.mark.parametrize("n", [2, 3, 4])
def test_generators_of_braid_groups(name, G, n):
    from braidlang.groups import braid_group
    _check_group(braid_group(G, n))


@pytest.mark.parametrize("name, G", FAMILY)
@pytest.mark.parametrize("n", [2, 3])
def test_generators_of_pure_braid_groups(name, G, n):
    from braidlang.groups import pure_braid_group
    _check_group(pure_braid_group(G, n))


@pytest.mark.slow
@pytest.mark.parametrize("name, G", FAMILY)
def test_generators_of_pure_braid_groups_four_robots(name, G):
    from braidlang.groups import pure_braid_group
    _check_group(pure_braid_group(G, 4))

"""Parallel schedules of motions (braidlang.schedule) and the makespan floor.

The schedule is checked against independent facts, not against itself:
- each round is a cube of the configuration space: its moves start at occupied
  vertices, end at free ones, and use edges with pairwise disjoint closures;
- the schedule run step by step is a valid motion with the same ends,
  homotopic to the original (the RAAG decision procedure);
- the number of rounds is the longest chain of steps that cannot be swapped
  (computed from all pairs, quadratically), which no reordering beats;
- ``makespan_lower_bound`` is at most the fewest rounds found by a breadth-first
  search over all simultaneous moves on small graphs, and equals the
  bottleneck assignment found by trying every assignment.
"""
from __future__ import annotations

import itertools
import random

import pytest
from hypothesis import given, settings, strategies as st

from braidlang.families import complete_graph, cycle, grid, path_graph, random_multigraph, star
from braidlang.homotopy import are_homotopic
from braidlang.motion import Motion
from braidlang.planning import PlanningError, makespan_lower_bound, plan_motion
from braidlang.schedule import schedule


def _closure(G, k):
    return set(G.ends[k])


def _check_rounds(m):
    """Every round is a set of simultaneous moves allowed by the cube complex."""
    S = schedule(m)
    G = m.graph
    pos = list(m.start_idx)
    for rnd in S.rounds:
        occ = set(pos)
        used: set[int] = set()
        for r, a, b, k in rnd:
            assert pos[r] == a and a in occ
            assert set(G.ends[k]) == {a, b}
            assert a == b or b not in occ
            assert not (_closure(G, k) & used)  # pairwise disjoint closures
            used |= _closure(G, k)
        for r, _, b, _ in rnd:
            pos[r] = b
    return S


def _longest_chain(m):
    """The longest sequence of steps each of which shares an edge end with the
    previous one and comes later: no reordering by swaps can do better."""
    steps = list(m.steps())
    best = []
    for j, (_, a, b, _) in enumerate(steps):
        best.append(1 + max((best[i] for i in range(j) if {steps[i][1], steps[i][2]} & {a, b}),
                            default=0))
    return max(best, default=0)


@settings(max_examples=120, deadline=None)
@given(seed=st.integers(0, 10**6), nv=st.integers(2, 9), extra=st.integers(0, 6),
       robots=st.integers(1, 5), steps=st.integers(0, 40), ordered=st.booleans())
def test_schedules_of_random_motions(seed, nv, extra, robots, steps, ordered):
    G = random_multigraph(nv, nv - 1 + extra, seed=seed)
    robots = min(robots, nv)
    rng = random.Random(seed)
    start = rng.sample(range(nv), robots)
    m = Motion.random_walk(G, start, steps, seed=seed, ordered=ordered)
    S = _check_rounds(m)
    assert S.makespan == _longest_chain(m) <= len(m)
    assert sum(len(r) for r in S.rounds) == len(m)
    # each robot's own steps keep their order
    mine = [[(a, b, k) for r, a, b, k in m.steps() if r == x] for x in range(robots)]
    theirs = [[(a, b, k) for rnd in S.rounds for r, a, b, k in rnd if r == x] for x in range(robots)]
    assert mine == theirs
    flat = Motion(G, m.start_idx, S.to_motion().word, ordered)  # validated again
    assert flat.end_idx == m.end_idx
    assert are_homotopic(flat, m)
    assert S.configs[0] == m.configs[0] and S.configs[-1] == m.configs[-1]
    assert len(S.configs) == S.makespan + 1


def test_two_robots_in_line_and_far_apart():
    P = path_graph(6)  # vertices "1" .. "7"
    m = plan_motion(P, ["1", "2"], ["5", "6"])
    S = schedule(m)
    assert (len(m), S.makespan) == (8, 5)
    assert S.configs == [("1", "2"), ("1", "3"), ("2", "4"), ("3", "5"), ("4", "6"), ("5", "6")]
    # robots at both ends of a path moving inwards never wait for each other
    m = Motion.from_configs(P, [["1", "7"], ["2", "7"], ["2", "6"], ["3", "6"], ["3", "5"]])
    assert schedule(m).makespan == 2
    assert schedule(m).describe(edge_base=1).splitlines() == [
        "round 1: robot at 1 moves along edge 1 to 2; robot at 7 moves along edge 6 to 6",
        "round 2: robot at 2 moves along edge 2 to 3; robot at 6 moves along edge 5 to 5"]


def test_the_centre_of_a_star_is_used_by_one_robot_at_a_time():
    m = plan_motion(star(4), ["1", "2"], ["3", "4"])
    assert schedule(m).makespan == len(m) == 4


def test_ordered_schedule_keeps_robot_numbers_and_loops():
    G = cycle(4)
    m = plan_motion(G, ["1", "3"], ["3", "1"], ordered=True)
    S = _check_rounds(m)
    assert S.configs[-1] == ("3", "1")
    assert S.describe().splitlines() == [
        "round 1: robot 1 at 1 moves along edge 3 to 4; robot 2 at 3 moves along edge 1 to 2",
        "round 2: robot 2 at 2 moves along edge 0 to 1; robot 1 at 4 moves along edge 2 to 3"]
    assert are_homotopic(S.to_motion(), m)
    # a loop edge: the robot runs around it, and another robot may move meanwhile
    L = Graph_with_loop()
    m = Motion(L, ["a", "c"], [1, 3])  # the loop at a, then c -> b
    S = schedule(m)
    assert S.makespan == 1
    assert S.describe() == ("round 1: robot at a runs around loop edge 0; "
                            "robot at c moves along edge 2 to b")
    # run the other way round, it says so (a motion and its inverse read alike before)
    back = Motion(L, ["a", "c"], [-1, 3])
    assert schedule(back).describe() == ("round 1: robot at a runs around loop edge 0 backwards; "
                                         "robot at c moves along edge 2 to b")
    assert back.describe().splitlines()[0] == "robot at a runs around loop edge 0 backwards"
    assert are_homotopic(schedule(back).to_motion(), back)
    assert not are_homotopic(schedule(back).to_motion(), m)


def Graph_with_loop():
    from braidlang.graph import Graph
    return Graph.from_edges(["a", "b", "c"], [("a", "a"), ("a", "b"), ("c", "b")])


def test_python_entry_points():
    import braidlang
    m = plan_motion(path_graph(6), ["1", "2"], ["5", "6"])
    assert isinstance(m.schedule(), braidlang.Schedule)
    assert m.schedule().rounds == schedule(m).rounds
    assert braidlang.makespan_lower_bound is makespan_lower_bound


def test_empty_motion_text_json_repr():
    m = Motion.constant(path_graph(2), ["1"])
    S = schedule(m)
    assert S.makespan == 0 and S.configs == [("1",)]
    assert S.describe() == "the robots stay at [1]"
    assert repr(S) == "<schedule of 1 robot in 0 rounds (0 moves)>"
    m = plan_motion(path_graph(6), ["1", "2"], ["5", "6"])
    doc = schedule(m).to_json()
    assert doc["start"] == ["1", "2"]
    assert doc["rounds"][1] == [{"robot": 2, "from": "3", "to": "4", "edge": 2},
                                {"robot": 1, "from": "1", "to": "2", "edge": 0}]
    assert repr(schedule(m)) == "<schedule of 2 robots in 5 rounds (8 moves)>"
    assert schedule(m).describe(limit=2).splitlines()[-1] == "... (3 more rounds)"


# ------------------------------------------------------------ the makespan floor

def _fewest_rounds(G, start, goal, ordered):
    """Breadth-first search over configurations, a round being any non-empty
    set of moves along edges with pairwise disjoint closures (a cube)."""
    E = [k for k, (u, v) in enumerate(G.ends) if u != v]
    key = (lambda c: tuple(c)) if ordered else (lambda c: tuple(sorted(c)))
    s, t = key(G.index(v) for v in start), key(G.index(v) for v in goal)
    seen, frontier, d = {s}, [s], 0
    while frontier:
        if t in seen:
            return d
        nxt = []
        for c in frontier:
            where = {v: i for i, v in enumerate(c)}
            moves = []
            for k in E:
                u, v = G.ends[k]
                for a, b in ((u, v), (v, u)):
                    if a in where and b not in where:
                        moves.append((where[a], b, {u, v}))
            for size in range(1, len(moves) + 1):
                for pick in itertools.combinations(moves, size):
                    ends = [x[2] for x in pick]
                    if any(p & q for p, q in itertools.combinations(ends, 2)):
                        continue
                    new = list(c)
                    for r, b, _ in pick:
                        new[r] = b
                    k2 = key(new)
                    if k2 not in seen:
                        seen.add(k2)
                        nxt.append(k2)
        frontier, d = nxt, d + 1
    return None


def _bottleneck(G, start, goal):
    from braidlang.planning import _bfs, _net
    net = _net(G)
    S = [G.index(v) for v in start]
    T = [G.index(v) for v in goal]
    D = {s: _bfs(net.A, s)[0] for s in S}
    return min(max(D[s][t] for s, t in zip(S, perm)) for perm in itertools.permutations(T))


@pytest.mark.parametrize("G", [path_graph(4), cycle(5), star(3), complete_graph(4), grid(2, 3),
                               random_multigraph(6, 8, seed=3), random_multigraph(7, 7, seed=11)],
                         ids=["path4", "cycle5", "star3", "K4", "grid2x3", "multi6", "multi7"])
def test_floor_against_brute_force(G):
    rng = random.Random(G.num_edges)
    names = G.vertices
    for trial in range(12):
        n = rng.randint(1, min(3, len(names) - 1))
        start, goal = rng.sample(names, n), rng.sample(names, n)
        for ordered in (False, True):
            try:
                floor = makespan_lower_bound(G, start, goal, ordered=ordered)
            except PlanningError:
                assert _fewest_rounds(G, start, goal, ordered) is None
                continue
            best = _fewest_rounds(G, start, goal, ordered)
            if best is None:
                continue  # no motion at all (a discrete-model obstruction): the floor says nothing
            assert floor <= best
            if not ordered:
                assert floor == _bottleneck(G, start, goal)
                plan = plan_motion(G, start, goal)
                assert best <= schedule(plan).makespan
            else:
                assert floor == max((_bottleneck(G, [s], [t]) for s, t in zip(start, goal)), default=0)


def test_floor_does_not_fix_robots_already_on_goals():
    # the robot at 2 is on a goal, but sending it to 3 and the one at 1 to 2
    # needs 1 round, while keeping it at 2 sends the robot at 1 two edges away
    P = path_graph(2)  # 1 - 2 - 3
    assert makespan_lower_bound(P, ["1", "2"], ["2", "3"]) == 1
    assert _fewest_rounds(P, ["1", "2"], ["2", "3"], False) == 2  # no trains: 2 rounds


def test_floor_errors():
    with pytest.raises(PlanningError, match="robots per component differ"):
        makespan_lower_bound(_two_pieces(), ["a"], ["c"])
    with pytest.raises(PlanningError, match="cannot reach"):
        makespan_lower_bound(_two_pieces(), ["a", "c"], ["c", "a"], ordered=True)


def _two_pieces():
    from braidlang.graph import Graph
    return Graph.from_edges(["a", "b", "c", "d"], [("a", "b"), ("c", "d")])


# ------------------------------------------------------------------ language

def test_language_schedule_makespan_and_floor():
    import io
    from braidlang.errors import BraidlangError
    from braidlang.session import Session
    s = Session(out=io.StringIO())
    s.run('G := Path(6);; m := PlanMotion(G, ["1", "2"], ["5", "6"]);; S := Schedule(m);;')
    assert s.run("Makespan(m);") == s.run("Makespan(S);") == 5
    assert s.run('MakespanLowerBound(G, ["1", "2"], ["5", "6"]);') == 4
    assert s.run('MakespanLowerBound(G, ["1", "2"], ["6", "5"], true);') == 5
    assert s.run("Configurations(S);") == [["1", "2"], ["1", "3"], ["2", "4"], ["3", "5"],
                                           ["4", "6"], ["5", "6"]]
    s.run("Display(S);")
    shown = s.out.getvalue().splitlines()
    assert shown[:3] == ["<schedule of 2 robots in 5 rounds (8 moves)>",
                         "round 1: robot at 2 moves along edge 2 to 3",
                         "round 2: robot at 3 moves along edge 3 to 4; robot at 1 moves along edge 1 to 2"]
    assert s.run("Schedule(S) = S;") is True  # a schedule is its own schedule
    with pytest.raises(BraidlangError, match="Schedule: the argument must be a motion or a "
                                             "schedule, not an integer"):
        s.run("Schedule(3);")
    with pytest.raises(BraidlangError, match="ordered.*must be true or false"):
        s.run('MakespanLowerBound(G, ["1"], ["2"], 1);')


# ------------------------------------------ Schedule(m, rounds) given by hand
def _pairwise_ok(m, round_of):
    """The independent rule, over all pairs: two steps whose edges share an end
    keep their order in strictly increasing rounds."""
    ends = [set(m.graph.ends[abs(x) - 1]) for x in m.word]
    return all(round_of[i] < round_of[j] for j in range(len(ends)) for i in range(j)
               if ends[i] & ends[j])


@settings(max_examples=150, deadline=None)
@given(seed=st.integers(0, 10**6), nv=st.integers(2, 8), robots=st.integers(1, 4),
       steps=st.integers(1, 14), ordered=st.booleans(), rounds=st.integers(1, 14))
def test_rounds_given_by_hand_are_accepted_exactly_when_they_are_a_schedule(
        seed, nv, robots, steps, ordered, rounds):
    from braidlang.schedule import Schedule, ScheduleError
    G = random_multigraph(nv, nv + 2, seed=seed)
    rng = random.Random(seed)
    m = Motion.random_walk(G, rng.sample(range(nv), min(robots, nv)), steps, seed=seed,
                           ordered=ordered)
    if not len(m):  # the robots fill the graph: no step to schedule
        assert Schedule(m, []).makespan == 0
        return
    if rng.random() < 0.3:  # near the packed schedule: shift one step a round later
        round_of = {j: r for r, rnd in enumerate(schedule(m)._positions) for j in rnd}
        j = rng.randrange(len(m))
        round_of[j] += 1
    else:
        round_of = {j: rng.randrange(rounds) for j in range(len(m))}
    positions = [[j for j in range(len(m)) if round_of[j] == r] for r in range(max(round_of.values()) + 1)]
    positions = [rnd for rnd in positions if rnd]  # no empty rounds
    rank = {r: i for i, r in enumerate(sorted(set(round_of.values())))}
    round_of = {j: rank[r] for j, r in round_of.items()}
    for rnd in positions:
        rng.shuffle(rnd)  # the order inside a round is no matter
    if _pairwise_ok(m, round_of):
        S = Schedule(m, positions)
        assert S.makespan == len(positions) >= schedule(m).makespan
        flat = Motion(G, m.start_idx, S.to_motion().word, ordered)  # a valid motion
        assert flat.end_idx == m.end_idx and are_homotopic(flat, m)
        for rnd in S.rounds:  # each round a cube: pairwise disjoint closures
            closures = [set(G.ends[k]) for _, _, _, k in rnd]
            assert all(not (a & b) for a, b in itertools.combinations(closures, 2))
    else:
        with pytest.raises(ScheduleError):
            Schedule(m, positions)


def test_rounds_given_by_hand_say_what_is_wrong():
    from braidlang.schedule import Schedule, ScheduleError
    m = plan_motion(path_graph(6), ["1", "2"], ["5", "6"])
    good = schedule(m)._positions
    assert Schedule(m, good).rounds == schedule(m).rounds
    for positions, said in [([list(range(len(m)))], "round 1 moves along edges 1 and 2, which share the vertex 3"),
                            ([[0], [1]], "step 2 is in no round (6 steps missing)"),
                            ([[0, 0]], "step 0 is twice in round 1"),
                            ([good[0], []] + good[1:], "round 2 moves no robot"),
                            ([["x"]], "round 1 has 'x', not a step of the motion: its steps are 0..7"),
                            ([[j] for j in reversed(range(len(m)))], "step 1 (edge 2) is in round 7, before "
                             "step 0 (edge 1, round 8), which it must follow: their edges share the vertex 3")]:
        with pytest.raises(ScheduleError) as e:
            Schedule(m, positions)
        assert str(e.value) == said
    import numpy as np
    assert Schedule(m, [np.array(rnd) for rnd in good]).rounds == schedule(m).rounds
    with pytest.raises(TypeError, match="a schedule is of a motion, not of list"):
        Schedule([], [])

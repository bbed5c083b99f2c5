"""Parallel schedules: a motion run as rounds of simultaneous moves.

A motion moves one robot per step.  Robots on a real floor move at once, and
the cube complex ``UD(G, n)`` says exactly when they may: k robots can move in
one round along k edges whose closures are pairwise disjoint (a k-cube,
MATH.md section 1) -- no two robots on one edge, no robot entering a vertex
another one leaves in the same round.  Two consecutive steps along such edges
can be swapped (a square of the complex), so every motion obtained from this
one by such swaps is homotopic to it (MATH.md section 6).

:func:`schedule` packs each step into the earliest round after every earlier
step whose edge touches its own: the Cartier-Foata normal form of the motion's
step sequence, the shortest schedule among all reorderings of its steps by
those swaps.  It does not look for a different motion: the fewest rounds over
*all* motions between two configurations is a multi-robot path-finding
problem, hard in general; :func:`braidlang.planning.makespan_lower_bound`
gives a floor to compare with.

>>> from braidlang.graph import Graph
>>> from braidlang.motion import Motion
>>> P = Graph.segment("a", "b", "c", "d", "e")
>>> m = Motion.from_configs(P, [["a", "d"], ["a", "e"], ["b", "e"], ["c", "e"]])
>>> S = schedule(m)
>>> S.makespan, len(m)
(2, 3)
>>> print(S.describe())
round 1: robot at d moves along edge 3 to e; robot at a moves along edge 0 to b
round 2: robot at b moves along edge 1 to c
"""
from __future__ import annotations

from numbers import Integral
from typing import Iterator

from .english import configuration, counted
from .motion import Motion


class Schedule:
    """A motion's steps grouped into rounds; the robots of a round move at once.

    ``rounds[i]`` lists the steps of round i + 1 as ``(robot, tail, head,
    edge)`` (vertex and edge indices, robots numbered as in
    :meth:`Motion.steps`), in the order the motion takes them.
    """

    __slots__ = ("motion", "rounds", "_positions")

    def __init__(self, motion: Motion, positions: list[list[int]], *, check: bool = True):
        """``positions[i]`` lists the places in ``motion.word`` of round i + 1's
        steps.  With ``check`` (the default) they must be a schedule of the
        motion, else :class:`ScheduleError`: every step in one round, the steps
        of a round along edges with pairwise disjoint closures, and a step after
        every earlier step whose edge shares an end with its edge (so the
        rounds, run one after the other, are a motion homotopic to this one).

        >>> from braidlang.graph import Graph
        >>> m = Motion.from_configs(Graph.segment("a", "b", "c"), [["a"], ["b"], ["c"]])
        >>> Schedule(m, [[0], [1]]).makespan
        2
        >>> Schedule(m, [[0, 1]])
        Traceback (most recent call last):
        ...
        braidlang.schedule.ScheduleError: round 1 moves along edges 0 and 1, which share the vertex b
        """
        if not isinstance(motion, Motion):
            raise TypeError(f"a schedule is of a motion, not of {type(motion).__name__}")
        positions = [list(rnd) for rnd in positions]
        if check:
            _check_rounds(motion, positions)
            positions = [sorted(rnd) for rnd in positions]  # in the order the motion takes them
        self.motion = motion
        # positions[i]: the places in motion.word of round i + 1's steps; the
        # letters keep the direction a loop edge is run in, which steps() drops
        self._positions = positions
        steps = list(motion.steps())
        self.rounds: list[list[tuple[int, int, int, int]]] = [[steps[j] for j in rnd]
                                                              for rnd in positions]

    @property
    def makespan(self) -> int:
        """The number of rounds."""
        return len(self.rounds)

    @property
    def robots(self) -> int:
        return self.motion.robots

    def __len__(self) -> int:
        return len(self.rounds)

    def config_indices(self) -> Iterator[tuple[int, ...]]:
        """The configuration before the first round and after each round (vertex
        indices; sorted for unordered robots, robot by robot for ordered ones)."""
        pos = list(self.motion.start_idx)
        yield tuple(pos) if self.motion.ordered else tuple(sorted(pos))
        for rnd in self.rounds:
            for r, _, b, _ in rnd:
                pos[r] = b
            yield tuple(pos) if self.motion.ordered else tuple(sorted(pos))

    @property
    def configs(self) -> list[tuple[str, ...]]:
        """The configurations between rounds, by vertex name (``makespan + 1`` of them)."""
        names = self.motion.graph.vertices
        return [tuple(names[i] for i in c) for c in self.config_indices()]

    def to_motion(self) -> Motion:
        """The schedule run one step at a time, round by round: a motion with
        the same ends, homotopic to the scheduled one."""
        m = self.motion
        word = tuple(m.word[j] for rnd in self._positions for j in rnd)
        return Motion.trusted(m.graph, m.start_idx, word, m.ordered)

    def describe(self, limit: int | None = None, *, edge_base: int = 0) -> str:
        """One line per round, e.g. ``round 2: robot at b moves along edge 1 to c``;
        edges numbered from ``edge_base`` as in :meth:`Motion.describe`."""
        m = self.motion
        lines = []
        for i, (rnd, places) in enumerate(zip(self.rounds, self._positions)):
            if limit is not None and i >= limit:
                lines.append(f"... ({counted(len(self.rounds) - limit, 'more round')})")
                break
            lines.append(f"round {i + 1}: " + "; ".join(
                m.step_text(step, m.word[j] < 0, edge_base) for step, j in zip(rnd, places)))
        return "\n".join(lines) if lines else f"the robots stay at {configuration(self.motion.start)}"

    def display(self) -> str:
        """What the language's ``Display`` shows: the summary and the rounds,
        edges numbered from 1 as the language numbers them."""
        return repr(self) + "\n" + self.describe(edge_base=1)

    def to_json(self) -> dict:
        """``{"start": [...], "rounds": [[{"robot", "from", "to", "edge"}, ...], ...]}``
        by vertex name, robots numbered from 1 as in ``describe``."""
        g = self.motion.graph
        return {"start": list(self.motion.start),
                "rounds": [[{"robot": r + 1, "from": g.name(a), "to": g.name(b), "edge": k}
                            for r, a, b, k in rnd] for rnd in self.rounds]}

    def __repr__(self) -> str:
        return (f"<schedule of {counted(self.robots, 'robot')} in "
                f"{counted(self.makespan, 'round')} ({counted(len(self.motion), 'move')})>")


def schedule(motion: Motion) -> Schedule:
    """The motion as the fewest rounds its steps can be packed into (see the module).

    A step's round is one more than the latest round of an earlier step whose
    edge shares an end with its edge: those are the steps it cannot be swapped
    past (the same robot's earlier steps among them).  Steps in one round then
    use edges with pairwise disjoint closures, a cube of the configuration space.

    Two robots walking down a path one behind the other: eight moves, five
    rounds (the follower cannot enter a vertex in the round it is vacated).

    >>> from braidlang.families import path_graph
    >>> from braidlang.planning import plan_motion
    >>> m = plan_motion(path_graph(6), ["1", "2"], ["5", "6"])
    >>> len(m), schedule(m).makespan, schedule(m).configs[1]
    (8, 5, ('1', '3'))
    """
    g = motion.graph
    last = [0] * g.num_vertices  # latest round of a step with an end at this vertex
    rounds: list[list[int]] = []
    ends = g.ends
    for j, x in enumerate(motion.word):
        a, b = ends[abs(x) - 1]
        r = max(last[a], last[b]) + 1
        last[a] = last[b] = r
        if r > len(rounds):
            rounds.append([])
        rounds[r - 1].append(j)
    return Schedule(motion, rounds, check=False)  # a schedule by construction


class ScheduleError(ValueError):
    """Rounds that are not a schedule of the motion (:class:`Schedule`)."""


def _check_rounds(motion: Motion, positions: list[list[int]]) -> None:
    """ScheduleError unless ``positions`` is a schedule of ``motion`` (see Schedule)."""
    g, word = motion.graph, motion.word
    round_of: dict[int, int] = {}
    for r, rnd in enumerate(positions):
        if not rnd:  # Display would show a round with nothing in it
            raise ScheduleError(f"round {r + 1} moves no robot")
        for i, j in enumerate(rnd):
            if isinstance(j, Integral) and not isinstance(j, bool):
                rnd[i] = j = int(j)  # numpy's integers too
            if isinstance(j, bool) or not isinstance(j, int) or not 0 <= j < len(word):
                raise ScheduleError(f"round {r + 1} has {j!r}, not a step of the motion: its steps "
                                    f"are 0..{len(word) - 1}" if word else
                                    f"round {r + 1} has {j!r}, but the motion has no steps")
            if j in round_of:
                raise ScheduleError(f"step {j} is twice in round {r + 1}" if round_of[j] == r else
                                    f"step {j} is in round {round_of[j] + 1} and in round {r + 1}")
            round_of[j] = r
    missing = [j for j in range(len(word)) if j not in round_of]
    if missing:
        raise ScheduleError(f"step {missing[0]} is in no round ({counted(len(missing), 'step')} missing)")
    last: dict[int, tuple[int, int]] = {}  # vertex -> (round, step) of the latest step at it
    for j, x in enumerate(word):
        e = abs(x) - 1
        r = round_of[j]
        for v in set(g.ends[e]):
            if v in last:
                r0, j0 = last[v]
                if r0 == r:
                    raise ScheduleError(f"round {r + 1} moves along edges {abs(word[j0]) - 1} and {e}, "
                                        f"which share the vertex {g.name(v)}")
                if r0 > r:
                    raise ScheduleError(f"step {j} (edge {e}) is in round {r + 1}, before step {j0} "
                                        f"(edge {abs(word[j0]) - 1}, round {r0 + 1}), which it must "
                                        f"follow: their edges share the vertex {g.name(v)}")
            last[v] = (r, j)

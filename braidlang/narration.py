"""Narration: a short, true sentence saying what a motion does, read off the motion.

The engine names a generator by where it came from ("stable letter of the
cylinder over ..."); after conjugation to the base point that says little about
what the robots actually do.  :func:`narrate` replays the motion instead, tracks
every robot through the steps and reports

* the net permutation of the robots ("the robots at a and b exchange places",
  "the robots at a, b, c move cyclically a -> b -> c -> a"); for each cycle of
  the permutation the concatenated paths of its robots form a closed walk: if it
  is null-homotopic in the graph the robots pass each other along a tree
  ("passing at v", a vertex where one of them waited aside while the other went
  through), otherwise they rotate around a cycle of the graph;
* each robot that comes back to its start along a closed walk that is not
  null-homotopic in the graph ("runs once around the cycle a - x - y - a");
* robots that move and come back along a null-homotopic walk ("step aside and
  return") and robots that never move ("the others stay at ...").

Homotopy of a robot's own path is free reduction of its edge word (the
fundamental groupoid of a graph is free on its edges), so every such claim is
decided exactly.  :func:`analyse` returns the facts as data; :func:`narrate`
turns them into at most ``limit`` (200) characters before the origin,
summarising when needed (lists become "a, b and 3 more", cycles "a cycle of 9
edges through u, v", and clauses that still do not fit end in "; and more").

>>> from braidlang.families import star
>>> from braidlang.motion import Motion
>>> T = star(3)                      # edges 0: 1-v, 1: v-2, 2: v-3
>>> swap = Motion.from_configs(T, [["1", "2"], ["v", "2"], ["3", "2"], ["3", "v"],
...                                ["3", "1"], ["v", "1"], ["2", "1"]])
>>> narrate(swap)
'the robots at 1 and 2 exchange places, passing at v'
"""
from __future__ import annotations

import heapq
import re
from collections import Counter
from dataclasses import dataclass, field
from typing import Callable, Sequence

from .english import listing
from .graph import Graph
from .homotopy import Pile
from .motion import Motion
from .presentation import Generator
from .words import cyclic_split, free_reduce  # homotopy of a walk rel its ends: cancel x, -x

LIMIT = 200  # characters of narration before the origin

Letter = int  # +-(edge index + 1), as in motion.py


# ---------------------------------------------------------------- free words
def primitive_root(word: Sequence[Letter]) -> tuple[list[Letter], int]:
    """``(root, k)`` with ``word == root * k`` and k as large as possible.

    >>> primitive_root([1, 2, 1, 2])
    ([1, 2], 2)
    """
    n = len(word)
    for p in range(1, n + 1):
        if n % p == 0 and list(word[:p]) * (n // p) == list(word):
            return list(word[:p]), n // p
    return list(word), 1


def walk_vertices(graph: Graph, start: int, word: Sequence[Letter]) -> list[int]:
    """The vertices visited by the walk from ``start`` along ``word`` (ends included)."""
    out = [start]
    for x in word:
        u, v = graph.ends[abs(x) - 1]
        out.append(v if x > 0 else u)
    return out


# ---------------------------------------------------------------- the facts
@dataclass
class Winding:
    """A robot's reduced closed walk ``tail * root**times * tail^-1``: from its
    start along ``tail`` to ``base``, ``times`` times around ``root`` (a simple
    cycle of the graph when ``simple``), and back."""

    tail: list[Letter]
    base: int
    root: list[Letter]
    times: int
    simple: bool


@dataclass
class Narrative:
    """What a motion does, robot by robot (robot i starts at ``start[i]``).

    - ``cycles``: the permutation's cycles of length >= 2 (robot indices, each
      robot followed by the one whose start it reaches);
    - ``around[c]``: the combined closed walk of cycle c as a :class:`Winding`
      (None when it is null-homotopic in the graph);
    - ``passing[c]``: vertices where two robots of cycle c pass each other (one
      waits aside while the other goes through; see :func:`passings`), the
      most frequent first;
    - ``winds``: robot -> :class:`Winding`, for robots that come back along a
      walk that is not null-homotopic;
    - ``aside``: robots that move and come back along a null-homotopic walk;
    - ``still``: robots that never move;
    - ``elsewhere``: robots that end neither at their start nor (unordered) at
      another robot's start: only in a motion that is not a loop;
    - ``null_homotopic``: for a loop in which no robot's own path shows that it
      is not null-homotopic, whether it is; ``aside_passing``: then, if it is
      not, where the robots of ``aside`` pass each other.
    """

    graph: Graph
    ordered: bool
    is_loop: bool
    start: tuple[int, ...]
    end: tuple[int, ...]
    walks: list[list[Letter]]
    cycles: list[list[int]] = field(default_factory=list)
    around: list[Winding | None] = field(default_factory=list)
    passing: list[list[int]] = field(default_factory=list)
    winds: dict[int, Winding] = field(default_factory=dict)
    aside: list[int] = field(default_factory=list)
    still: list[int] = field(default_factory=list)
    elsewhere: list[int] = field(default_factory=list)
    null_homotopic: bool | None = None
    aside_passing: list[int] = field(default_factory=list)


def track(motion: Motion) -> tuple[list[list[Letter]], tuple[int, ...]]:
    """Each robot's own walk (its letters in order) and where it ends; robot i
    starts at ``motion.start_idx[i]``.

    >>> from braidlang.families import path_graph
    >>> track(Motion(path_graph(3), ["1", "3"], [1, 3]))   # edges 0: 1-2, 2: 3-4
    ([[1], [3]], (1, 3))
    """
    pos = list(motion.start_idx)
    walks: list[list[Letter]] = [[] for _ in pos]
    for x, (r, _, v, _) in zip(motion.word, motion.steps()):
        pos[r] = v
        walks[r].append(x)
    return walks, tuple(pos)


def winding(graph: Graph, start: int, closed: Sequence[Letter]) -> Winding | None:
    """The :class:`Winding` of a closed walk from ``start``; None if it is null-homotopic."""
    red = free_reduce(closed)
    if not red:
        return None
    tail, core = cyclic_split(red)
    base = walk_vertices(graph, start, tail)[-1]
    if tail and base == start:  # "goes to <start> ... and comes back" says nothing: keep it whole
        tail, core = [], red
    root, times = primitive_root(core)
    vs = walk_vertices(graph, base, root)[:-1]
    return Winding(tail, base, root, times, len(set(vs)) == len(vs))


def passings(motion: Motion, robots: set[int]) -> Counter:
    """Vertices where two robots of ``robots`` pass each other, with how often.

    Seen from a vertex v, each robot is at v or on the side of one edge at v:
    the edge it last left v by (before its first visit, the edge it first
    arrives by; a robot that never comes to v is on the side of the first edge
    of a shortest path from v to it).  For each pair of robots this gives a
    path of unordered side-pairs (a robot coming back to v along another edge
    than it left by first changes side); it is reduced (a step and its
    reversal cancel, so a conjugating path and its inverse add nothing, even
    when the loop between them exchanges the two robots).  A passing left in
    it is a robot going through v from one side to another while the other
    robot is on a third side (so v has degree >= 3); v is counted only if such
    a passing also happened literally: one robot arrived at v along an edge
    and, later in the same visit, left along another while the other was away
    on a third side.  A detour -- leaving v along an edge and coming back along
    that same edge before the other robot comes to v or leaves it -- does not
    end a visit: its side pairs cancel in the path, and the other robot keeps
    one side all the visit long (on a tree it is a trip into one arm and back,
    maybe up to the other robot waiting in it).  Coming back along another
    edge, round a cycle, changes side and ends the visit.

    >>> from braidlang.families import star
    >>> T = star(3)                      # edges 0: 1-v, 1: v-2, 2: v-3
    >>> swap = Motion(T, ["1", "2"], [1, 3, -2, -1, -3, 2])
    >>> passings(swap, {0, 1}), passings(swap * swap.inverse(), {0, 1})
    (Counter({1: 3}), Counter())
    """
    g = motion.graph
    visits: dict[int, list[tuple[int, int, bool]]] = {}  # v -> (robot, edge, arriving?) in time order
    first_in: dict[tuple[int, int], int] = {}  # (robot, v) -> the edge of its first arrival at v
    for r, u, v, k in motion.steps():
        if u == v:
            continue  # a loop edge takes nobody off the vertex
        if r in robots:
            visits.setdefault(u, []).append((r, k, False))
            visits.setdefault(v, []).append((r, k, True))
            first_in.setdefault((r, v), k)
    count: Counter = Counter()
    AT = -1
    for v, seq in visits.items():
        if len(g.incident[v]) < 3:
            continue
        mine: dict[int, list[int]] = {}  # robot -> its positions in seq
        for i, (r, _, _) in enumerate(seq):
            mine.setdefault(r, []).append(i)
        side0 = {}
        for r in robots:
            if motion.start_idx[r] == v:
                side0[r] = AT
            elif (r, v) in first_in:
                side0[r] = first_in[(r, v)]
            else:
                side0[r] = _first_edge(g, v, motion.start_idx[r])
        for r in sorted(mine):
            for y in robots:
                if y == r or (y in mine and y < r):
                    continue
                state = {r: side0[r], y: side0[y]}
                path = [tuple(sorted(state.values()))]  # reduced
                direct = False  # whether a passing happened literally (one visit, detours contracted)
                came: dict[int, set[int]] = {r: set(), y: set()}  # arrival edges of its visit
                out: dict[int, int | None] = {r: None, y: None}  # the edge of its detour from v

                def go(z: int, side: int) -> None:
                    state[z] = side
                    s = tuple(sorted(state.values()))
                    if len(path) >= 2 and path[-2] == s:
                        path.pop()
                    else:
                        path.append(s)

                for i in heapq.merge(mine[r], mine.get(y, ())):
                    z, e, arriving = seq[i]
                    o = y if z == r else r
                    out[o] = None  # the other robot's trip away from v is no detour: z moved meanwhile
                    if arriving:
                        if state[z] != e:
                            go(z, e)  # it went round off v to the side it now arrives by
                        # back along the edge it left by, the other robot still where it was:
                        # the same visit goes on (the side pairs of the detour cancel)
                        came[z] = (came[z] | {e}) if out[z] == e else {e}
                        out[z] = None
                    else:
                        far = state[o]
                        direct = direct or (far not in (e, AT)
                                            and any(a not in (e, far) for a in came[z]))
                        out[z] = e
                    go(z, AT if arriving else e)
                if not direct:
                    continue
                for before, mid, after in zip(path, path[1:], path[2:]):
                    if AT in mid:
                        stay = mid[1] if mid[0] == AT else mid[0]
                        a, b = _other(before, stay), _other(after, stay)
                        if a is not None and b is not None and a != b and stay not in (a, b):
                            count[v] += 1
    return count


def _other(pair: tuple, x) -> object:
    """The element of a pair besides one copy of x (None if x is not in it)."""
    if pair[0] == x:
        return pair[1]
    return pair[0] if pair[1] == x else None


def _first_edge(g: Graph, v: int, target: int) -> int | None:
    """The first edge of a shortest path from v to target (None if there is none)."""
    seen = {v: None}
    frontier = [v]
    while frontier:
        nxt = []
        for a in frontier:
            for k in g.incident[a]:
                b = g.other_end(k, a)
                if b not in seen:
                    seen[b] = seen[a] if seen[a] is not None else k
                    if b == target:
                        return seen[b]
                    nxt.append(b)
        frontier = nxt
    return None


def analyse(motion: Motion) -> Narrative:
    """The facts :func:`narrate` states, as data.

    >>> from braidlang.families import cycle
    >>> N = analyse(Motion(cycle(4), ["1"], [1, 2, 3, -3, 3, 4]))   # edges 0: 1-2 ... 3: 4-1
    >>> N.winds[0].root, N.winds[0].times, N.winds[0].simple
    ([1, 2, 3, 4], 1, True)
    """
    g = motion.graph
    walks, end = track(motion)
    start = motion.start_idx
    N = Narrative(g, motion.ordered, motion.is_loop, start, end, walks)
    at_start = {v: i for i, v in enumerate(start)}
    nxt: dict[int, int] = {}
    for i, (a, b) in enumerate(zip(start, end)):
        if not walks[i]:
            N.still.append(i)
        elif a == b:
            w = winding(g, a, walks[i])
            if w is None:
                N.aside.append(i)
            else:
                N.winds[i] = w
        elif not motion.ordered and b in at_start:
            nxt[i] = at_start[b]
        else:
            N.elsewhere.append(i)
    seen: set[int] = set()
    for i in sorted(nxt):  # permutation cycles (chains, for a motion that is not a loop)
        if i in seen:
            continue
        j = i
        while j in nxt and nxt[j] != i and nxt[j] not in seen:
            j = nxt[j]
        if nxt.get(j) != i:
            continue  # part of a chain: handled below
        cyc = [i]
        seen.add(i)
        while nxt[cyc[-1]] != i:
            cyc.append(nxt[cyc[-1]])
            seen.add(cyc[-1])
        N.cycles.append(cyc)
        combined = [x for r in cyc for x in walks[r]]
        N.around.append(winding(g, start[i], combined))
        N.passing.append(_junctions(motion, set(cyc)) if N.around[-1] is None else [])
    N.elsewhere += sorted(i for i in nxt if i not in seen)
    N.elsewhere.sort()
    if N.is_loop and not N.cycles and not N.winds:
        N.null_homotopic = Pile(g).extend(motion.word).is_empty()
        if not N.null_homotopic:
            N.aside_passing = _junctions(motion, set(N.aside))
    return N


def _junctions(motion: Motion, robots: set[int]) -> list[int]:
    cnt = passings(motion, robots)
    return sorted(cnt, key=lambda v: (-cnt[v], v))


# ---------------------------------------------------------------- the words
_TIMES = {1: "once", 2: "twice"}
_PLAIN = re.compile(r"[^,;\s()\[\]\"']+")


def vertex_label(name: str) -> str:
    """A vertex name as the sentences show it: quoted when it has a comma,
    space or bracket (grid vertices ``1,2``), so that lists stay readable.

    >>> vertex_label("v"), vertex_label("1,2")
    ('v', '"1,2"')
    """
    return name if _PLAIN.fullmatch(name) else '"' + name.replace('"', '\\"') + '"'


def _listing(items: Sequence[str], level: int = 2, keep: int = 2) -> str:
    """``a, b and c`` at level 2, ``a, b and 3 more`` below; ``a and b`` for two.

    >>> _listing(["a", "b"]), _listing(["a", "b", "c", "d"], 1), _listing(["a", "b", "c"])
    ('a and b', 'a, b and 2 more', 'a, b and c')
    """
    items = list(items)
    if level < 2 and len(items) > keep + 1:
        return ", ".join(items[:keep]) + f" and {len(items) - keep} more"
    return listing(items)  # "the robots at a, b and c step aside", as English has it


class _Clause:
    """A clause rendered at detail level 2 (full), 1 (summarised) or 0 (terse)."""

    def __init__(self, render: Callable[[int], str], spare: bool = False):
        self.render = render
        self.level = 2
        self.spare = spare  # implied by the rest: the first to go when space is short

    def text(self) -> str:
        return self.render(self.level)


def _cycle_phrase(g: Graph, w: Winding, level: int, edge_base: int, verb: str) -> str:
    """``runs once around the cycle x - y - z - x (edges 3, 5, 8)`` and the like."""
    vs = walk_vertices(g, w.base, w.root)
    names = [vertex_label(g.vertices[v]) for v in vs]
    es = [abs(x) - 1 + edge_base for x in w.root]
    # a loop edge's direction is not seen in the vertices: say when it is run backwards
    shown = [f"{e} backwards" if x < 0 and g.is_loop(abs(x) - 1) else str(e) for e, x in zip(es, w.root)]
    times = _TIMES.get(w.times, f"{w.times} times")
    if len(w.root) == 1 and vs[0] == vs[1]:
        return f"{verb} {times} around the loop edge {es[0]} at {names[0]}"
    shape, prep = ("cycle", "around") if w.simple else ("closed walk", "along")
    if level == 2:
        return f"{verb} {times} {prep} the {shape} {' - '.join(names)} (edges {', '.join(shown)})"
    branch = [vertex_label(g.vertices[v]) for v in dict.fromkeys(vs) if len(g.incident[v]) != 2]
    if level == 1 and branch:
        return f"{verb} {times} {prep} a {shape} of {len(es)} edges through {_listing(branch, 1, 3)}"
    return f"{verb} {times} {prep} a {shape} of {len(es)} edges"


def _clauses(N: Narrative, edge_base: int) -> list[_Clause]:
    g = N.graph
    at = [vertex_label(g.vertices[v]) for v in N.start]  # robot -> where it starts
    out: list[_Clause] = []

    def who(i: int) -> str:
        return f"robot {i + 1} (at {at[i]})" if N.ordered else f"the robot at {at[i]}"

    def many(rs: Sequence[int], level: int) -> str:
        if N.ordered:
            return (f"robots {_listing([str(r + 1) for r in rs], level)} "
                    f"(at {_listing([at[r] for r in rs], level)})")
        return f"the robots at {_listing([at[r] for r in rs], level)}"

    def junctions(vs: Sequence[int], level: int) -> str:
        return _listing([vertex_label(g.vertices[v]) for v in vs], min(level, 1), 2)

    def perm(level: int, cyc: list[int], w: Winding | None, passing: list[int]) -> str:
        names = [at[r] for r in cyc]
        if len(cyc) == 2:
            s = f"the robots at {names[0]} and {names[1]} exchange places"
        elif level == 2 or len(cyc) <= 4:
            s = f"the robots at {', '.join(names)} move cyclically {' -> '.join(names + names[:1])}"
        else:
            s = f"{len(cyc)} robots move cyclically {names[0]} -> {names[1]} -> ... -> {names[0]}"
        if w is not None:
            s += ", " + _cycle_phrase(g, w, level, edge_base, "together going")
        elif passing and level > 0:
            s += f", passing at {junctions(passing, level)}"
        return s

    def wind(level: int, i: int, w: Winding) -> str:
        if not w.tail:
            return f"{who(i)} {_cycle_phrase(g, w, level, edge_base, 'runs')}"
        return (f"{who(i)} goes to {vertex_label(g.vertices[w.base])}, "
                f"{_cycle_phrase(g, w, level, edge_base, 'runs')} and comes back")

    def winds(level: int) -> str:
        if level > 0 or len(N.winds) == 1:
            return "; ".join(wind(level, i, w) for i, w in N.winds.items())
        groups: dict[str, list[int]] = {}  # tersest: robots with alike walks together
        for i, w in N.winds.items():
            groups.setdefault(_cycle_phrase(g, w, 0, edge_base, "run"), []).append(i)
        text = "; ".join(f"{who(rs[0])} {ph.replace('run ', 'runs ', 1)}" if len(rs) == 1
                         else f"{many(rs, 2)} each {ph}" for ph, rs in groups.items())
        if len(text) <= LIMIT // 2:
            return text
        return f"{many(list(N.winds), 1)} each come back along a walk that is not null-homotopic"

    def away(level: int, rs: list[int]) -> str:
        ends = _listing([vertex_label(g.vertices[N.end[r]]) for r in rs], level)
        if len(rs) == 1:
            return f"{who(rs[0])} ends at {ends}"
        return f"{many(rs, level)} end at {ends}" if level else f"{len(rs)} robots end elsewhere"

    def aside(level: int, rs: list[int]) -> str:
        if len(rs) == 1:
            s = f"{who(rs[0])} steps aside and returns"
        elif level == 0:
            s = f"{len(rs)} robots step aside and return"
        else:
            s = f"{many(rs, level)} step aside and return"
        if N.aside_passing and level > 0:
            s += f", passing each other at {junctions(N.aside_passing, level)}"
        return s

    def still(level: int, rs: list[int], alone: bool) -> str:
        where = [at[r] for r in rs]
        if alone:  # nobody moves
            return ("no robot moves: the robot stays at " if len(rs) == 1 else
                    "no robot moves: the robots stay at ") + ", ".join(where)
        if len(rs) == 1:
            return (f"robot {rs[0] + 1} stays at {where[0]}" if N.ordered
                    else f"the other robot stays at {where[0]}")
        if level == 0:
            return f"the {len(rs)} others stay put"
        if N.ordered:
            return f"robots {_listing([str(r + 1) for r in rs], level)} stay at {_listing(where, level)}"
        return f"the others stay at {_listing(where, level)}"

    if N.ordered and N.is_loop and any(N.walks) and len(N.walks) > 1:  # "every robot" of one says little
        out.append(_Clause(lambda level: "every robot returns to its start" if level else "",
                           spare=True))
    for cyc, w, passing in zip(N.cycles, N.around, N.passing):
        out.append(_Clause(lambda level, c=cyc, w=w, p=passing: perm(level, c, w, p)))
    if N.winds:
        out.append(_Clause(winds))
    if N.elsewhere:
        out.append(_Clause(lambda level, rs=N.elsewhere: away(level, rs)))
    if N.aside:
        out.append(_Clause(lambda level, rs=N.aside: aside(level, rs)))
    if N.still:
        alone = not out
        out.append(_Clause(lambda level, rs=N.still, a=alone: still(level, rs, a)))
    if N.null_homotopic is not None and (N.aside or N.elsewhere):
        nh = N.null_homotopic
        out.append(_Clause(lambda level: "the loop is null-homotopic" if nh
                           else "yet the loop is not null-homotopic"))
    return out


def _fit(clauses: list[_Clause], limit: int) -> str:
    """Lower the detail of the longest clauses until the sentence fits; then
    drop clauses from the end (saying so)."""
    join = lambda cs: "; ".join(t for t in (c.text() for c in cs) if t)  # noqa: E731
    for c in clauses:
        if c.spare and len(join(clauses)) > limit:
            c.level = 0
    while len(join(clauses)) > limit:
        lowerable = [c for c in clauses if c.level > 0]
        if not lowerable:
            break
        c = max(lowerable, key=lambda c: len(c.text()))
        c.level -= 1
    if len(join(clauses)) <= limit:
        return join(clauses)
    kept = [c for c in clauses if c.text()]
    while len(kept) > 1 and len(join(kept)) + len("; and more") > limit:
        kept.pop()
    return join(kept) + "; and more"


def narrate(motion: Motion, origin: str | None = None, *, edge_base: int = 0,
            limit: int = LIMIT) -> str:
    """A short true sentence saying what ``motion`` does (any number of robots,
    unordered or ordered); ``origin`` (the engine's reason for the generator) is
    appended in square brackets; edges are numbered from ``edge_base``.

    >>> from braidlang.families import theta
    >>> Th = theta(3)                    # edges 0, 1, 2: a - b
    >>> narrate(Motion(Th, ["a"], [1, -2]), "pro:CreateCyclesUnordered")
    'the robot at a runs once around the cycle a - b - a (edges 0, 1) [pro:CreateCyclesUnordered]'
    """
    if not isinstance(motion, Motion):
        raise TypeError(f"narrate takes a motion, not {type(motion).__name__}")
    text = _fit(_clauses(analyse(motion), edge_base), limit)
    if not text:
        text = "no robots"
    return f"{text} [{origin}]" if origin else text


def narrate_generator(gen, *, edge_base: int = 0, limit: int = LIMIT) -> str:
    """The sentence for a :class:`~braidlang.presentation.Generator`: its loop
    narrated, with the engine's description (less its "wait at" claims) as the
    origin; a generator without a motion keeps its description.

    >>> from braidlang.families import star
    >>> from braidlang.presentation import Generator
    >>> m = Motion(star(3), ["1", "2"], [1, 3, -2, -1, -3, 2])
    >>> narrate_generator(Generator("g1", m, "two robots swap at v using edges 2, 1, 0"))
    'the robots at 1 and 2 exchange places, passing at v [made as: two robots swap at v using edges 2, 1, 0]'
    """
    if getattr(gen, "motion", None) is None:
        return gen.description
    # the engine's reason holds where the generator was made, before its
    # conjugation to the base point: say so, so it is not read as what the loop does
    made = provenance(gen.description)
    return narrate(gen.motion, f"made as: {made}" if made else None, edge_base=edge_base, limit=limit)


_USING = re.compile(r"\busing edges (\d+(?:, \d+)*)")


def whole_loop(origin: str, motion: Motion | None) -> str:
    """``origin`` (an engine description) with the edges ``motion`` uses
    added when they are not the ones it names: the engine names those of the
    loop where it was made, and conjugated to the base (or carried from a
    smaller subdivision, where one edge stands for a chain) the loop uses more.

    >>> from braidlang.families import star   # edges 0: 1-v, 1: v-2, 2: v-3, 3: v-4
    >>> m = Motion(star(4), ["1", "2", "v"], [4, 1, 3, -2, -1, -3, 2, -4])  # v to 4, 1 and 2 swap, back
    >>> whole_loop("two robots swap at v using edges 2, 1, 0; the other robots wait at 4", m)
    'two robots swap at v using edges 2, 1, 0; the other robots wait at 4; the whole loop uses edges 0, 1, 2, 3'
    """
    used = _USING.search(origin)
    if used is None or motion is None:
        return origin
    whole = sorted({abs(x) - 1 for x in motion.word})
    if {int(x) for x in used.group(1).split(", ")} == set(whole):
        return origin
    return f"{origin}; the whole loop uses edges {', '.join(map(str, whole))}"


_WAIT = re.compile(r"(;\s*|,?\s+while\s+)(the other robots|the others|robots)\b"
                   r"[^;()]*?\bwait\b( at [^;()]*)?")


def provenance(description: str) -> str:
    """The structural reason in an engine description, without its claims about
    where the other robots wait (false after conjugation to the base point).

    >>> provenance("stable letter of the cylinder over UD({2}, 2) x edge 4 (1 - e2.1); "
    ...            "robots wait at 2, 3 (pro:AddHangingEdgeUnordered)")
    'stable letter of the cylinder over UD({2}, 2) x edge 4 (1 - e2.1) (pro:AddHangingEdgeUnordered)'
    >>> provenance("one robot runs around the cycle closed by edge 7 while the others wait at 2, e0.1")
    'one robot runs around the cycle closed by edge 7'
    """
    text = _WAIT.sub(" ", description)
    return re.sub(r"\s+", " ", re.sub(r"\s+([:;,])", r"\1", text)).strip()


class NarratedGenerator(Generator):
    """A :class:`~braidlang.presentation.Generator` whose description is its
    loop narrated (:func:`narrate_generator`), made when first read: a big
    presentation pays only for the sentences someone looks at (``simplified()``
    reads those of the survivors).  Setting ``description`` fixes the text.

    >>> from braidlang.families import star
    >>> g = NarratedGenerator("g1", Motion(star(3), ["1", "2"], [1, 3, -2, -1, -3, 2]), "swap at v")
    >>> g.description
    'the robots at 1 and 2 exchange places, passing at v [made as: swap at v]'
    """

    def __init__(self, name: str, motion: Motion | None = None, description: str = ""):
        self.name = name
        self.motion = motion
        self.origin = description
        self._text: str | None = None

    @property  # type: ignore[override]
    def description(self) -> str:
        if self._text is None:
            self._text = narrate_generator(Generator(self.name, self.motion,
                                                     whole_loop(self.origin, self.motion)))
        return self._text

    @description.setter
    def description(self, text: str) -> None:
        self._text = text

"""Motions of robots on a graph: paths in the discrete configuration spaces.

A configuration is n robots at distinct vertices.  A :class:`Motion` is a start
configuration and a sequence of steps; each step moves one robot along one edge
to the other endpoint, which must be free.  Steps are stored as signed *letters*
``+(k+1)`` (edge k traversed tail -> head) and ``-(k+1)`` (head -> tail): the
robot standing at the step's tail is the one that moves.  This makes the motion's
edge word (MATH.md section 6) the motion itself, and keeps long motions of many
robots small.

Unordered configurations are tuples of vertex names in the graph's vertex order;
ordered ones list robot 1, robot 2, ...

>>> from braidlang.graph import Graph
>>> T = Graph.from_edges(["v", "a", "b", "c"], [("v", "a"), ("v", "b"), ("v", "c")])
>>> m = Motion.from_configs(T, [["a", "b"], ["v", "b"], ["c", "b"]])
>>> m.edges, m.end, m.is_loop
([0, 2], ('b', 'c'), False)
"""
from __future__ import annotations

import json
from numbers import Integral
from typing import Iterable, Iterator, Sequence

from .english import configuration, counted
from .graph import Graph, GraphError, require_graph


class MotionError(ValueError):
    """An invalid motion; the message says which step is wrong and why."""


Letter = int  # +-(edge index + 1)


def letter(edge: int, sign: int = 1) -> Letter:
    """The letter for edge ``edge`` traversed forwards (sign 1) or backwards (-1)."""
    return (edge + 1) if sign > 0 else -(edge + 1)


def letter_edge(x: Letter) -> int:
    return abs(x) - 1


def letter_tail_head(graph: Graph, x: Letter) -> tuple[int, int]:
    """(tail, head) vertex indices of a letter."""
    u, v = graph.ends[abs(x) - 1]
    return (u, v) if x > 0 else (v, u)


def normalize_config(graph: Graph, config: Iterable, ordered: bool = False) -> tuple[int, ...]:
    """Vertex indices of a configuration (vertex names, or indices: Python's
    or numpy's integers); unordered ones sorted, repeats rejected.

    >>> import numpy as np
    >>> from braidlang.families import path_graph      # vertices "1" .. "4"
    >>> normalize_config(path_graph(3), np.array([2, 1])), normalize_config(path_graph(3), ["3", 1])
    ((1, 2), (1, 2))
    """
    if not isinstance(graph, Graph):  # a networkx graph has no vertex indices
        require_graph(graph, "a motion")
    if isinstance(config, (str, bytes)):
        # "12" would be read as the robots at "1" and "2"
        raise MotionError(f"a configuration is a list of vertices, not the string {config!r} "
                          f"(one robot at it: [{config!r}])")
    try:
        config = list(config)
    except TypeError:
        raise MotionError(f"a configuration is a list of vertices, not {config!r}") from None
    idx = tuple(graph.index(v) for v in config)
    if len(set(idx)) != len(idx):
        raise MotionError(f"configuration {config!r} puts two robots at one vertex")
    return idx if ordered else tuple(sorted(idx))


class Motion:
    """A collision-free motion of n robots on ``graph``.

    >>> from braidlang.graph import Graph
    >>> G = Graph.segment("a", "b", "c")
    >>> m = Motion(G, ["a"], [1, 2])      # edge 0 forwards, then edge 1 forwards
    >>> m.configs
    [('a',), ('b',), ('c',)]
    >>> (m * m.inverse()).is_loop
    True
    """

    __slots__ = ("graph", "start_idx", "word", "ordered", "_end")

    def __init__(self, graph: Graph, start: Iterable, word: Iterable[Letter] = (),
                 ordered: bool = False, *, check: bool = True):
        self.graph = graph
        self.ordered = bool(ordered)
        self.start_idx: tuple[int, ...] = normalize_config(graph, start, self.ordered)
        self.word: tuple[Letter, ...] = _letters(word)
        self._end: tuple[int, ...] | None = None
        if check:
            self._end = self._run(validate=True)

    @classmethod
    def trusted(cls, graph: Graph, start_idx: tuple[int, ...], word: tuple[Letter, ...],
                ordered: bool = False) -> "Motion":
        """A motion from a valid start (vertex indices, sorted when unordered)
        and a tuple of int letters known to be a valid motion, taken as they
        are: the engine makes hundreds of generators per one-edge update."""
        m = cls.__new__(cls)
        m.graph, m.start_idx, m.word, m.ordered, m._end = graph, start_idx, word, bool(ordered), None
        return m

    # ---------------------------------------------------------- construction
    @classmethod
    def constant(cls, graph: Graph, config: Iterable, ordered: bool = False) -> "Motion":
        """The motion of no steps at ``config``."""
        return cls(graph, config, (), ordered)

    @classmethod
    def from_configs(cls, graph: Graph, configs: Sequence[Sequence], edges: Sequence | None = None,
                     ordered: bool = False) -> "Motion":
        """A motion from its list of configurations (and, optionally, the edge of
        each step: an index, or ``[index, -1]`` for a loop edge run backwards).
        Without edges, each step must be along the only edge joining its ends."""
        if not configs:
            raise MotionError("a motion needs at least one configuration")
        cfgs = [normalize_config(graph, c, ordered) for c in configs]
        if edges is not None and len(edges) != len(cfgs) - 1:
            raise MotionError(f"a motion of {counted(len(cfgs), 'configuration')} has "
                              f"{counted(len(cfgs) - 1, 'step')}, but {counted(len(edges), 'edge')} "
                              f"{'was' if len(edges) == 1 else 'were'} given")
        n = len(cfgs[0])
        word = []
        for s in range(len(cfgs) - 1):
            a, b = cfgs[s], cfgs[s + 1]
            if len(b) != n:
                raise MotionError(f"step {s + 1}: the number of robots changes from {n} to {len(b)}")
            if ordered:
                moved = [i for i in range(n) if a[i] != b[i]]
                frm = [a[i] for i in moved]
                to = [b[i] for i in moved]
            else:
                frm = sorted(set(a) - set(b))
                to = sorted(set(b) - set(a))
            if len(frm) > 1:
                raise MotionError(f"step {s + 1}: more than one robot moves "
                                  f"({_names(graph, a)} -> {_names(graph, b)})")
            spec = edges[s] if edges is not None else None
            if spec is not None:
                k, sign = _edge_spec(spec)
                try:
                    graph._check_edge(k)
                except GraphError as err:
                    raise MotionError(f"step {s + 1}: {err}") from None
                u, v = graph.ends[k]
                if not frm:  # only a loop edge leaves the configuration as it is
                    if u != v:
                        raise MotionError(f"step {s + 1}: no robot moves, but edge {k} is not a loop")
                    occupied = [x for x in a if x == u]
                    if not occupied:
                        raise MotionError(f"step {s + 1}: no robot at {graph.name(u)!r} to run loop {k}")
                    word.append(letter(k, sign))
                    continue
                x, y = frm[0], to[0]
                if (u, v) == (x, y):
                    word.append(letter(k, 1))
                elif (v, u) == (x, y):
                    word.append(letter(k, -1))
                else:
                    raise MotionError(f"step {s + 1}: edge {k} joins {graph.name(u)!r} and "
                                      f"{graph.name(v)!r}, not {graph.name(x)!r} and {graph.name(y)!r}")
            else:
                if not frm:
                    raise MotionError(f"step {s + 1}: no robot moves (give the loop edge used)")
                x, y = frm[0], to[0]
                cands = [k for k in graph.incident[x] if graph.other_end(k, x) == y and x != y]
                cands = sorted(set(cands))
                if not cands:
                    raise MotionError(f"step {s + 1}: no edge joins {graph.name(x)!r} and {graph.name(y)!r}")
                if len(cands) > 1:
                    raise MotionError(f"step {s + 1}: edges {cands} all join {graph.name(x)!r} and "
                                      f"{graph.name(y)!r}; give the edge used")
                k = cands[0]
                word.append(letter(k, 1 if graph.ends[k][0] == x else -1))
        m = cls(graph, cfgs[0], word, ordered)
        return m

    @classmethod
    def along_path(cls, graph: Graph, config: Iterable, path: Sequence[Letter],
                   ordered: bool = False) -> "Motion":
        """The motion of the robot at the tail of ``path[0]`` along the letters of
        ``path`` (the others wait)."""
        return cls(graph, config, path, ordered)

    # ------------------------------------------------------------- execution
    def _run(self, validate: bool) -> tuple[int, ...]:
        """Replay the steps, checking each; return the end configuration."""
        g = self.graph
        ends = g.ends
        pos = list(self.start_idx)
        occ = {v: i for i, v in enumerate(pos)}  # vertex -> robot slot
        for s, x in enumerate(self.word):
            k = abs(x) - 1
            if x == 0:
                raise MotionError(f"step {s + 1}: 0 is not a letter (edge k is +-(k+1))")
            if not k < len(ends):
                raise MotionError(f"step {s + 1}: there is no edge {k} (the graph has "
                                  f"{counted(len(ends), 'edge')})")
            u, v = ends[k]
            if x < 0:
                u, v = v, u
            r = occ.pop(u, None)
            if r is None:
                raise MotionError(f"step {s + 1}: no robot at {g.name(u)!r} to move along edge {k}")
            if v in occ:
                raise MotionError(f"step {s + 1}: the robot at {g.name(u)!r} cannot move along edge "
                                  f"{k} to {g.name(v)!r}, which is occupied")
            occ[v] = r
            pos[r] = v
        return tuple(pos) if self.ordered else tuple(sorted(pos))

    def validate(self) -> None:
        """Raise :class:`MotionError` naming the first invalid step."""
        self._end = self._run(validate=True)

    def is_valid(self) -> bool:
        try:
            self.validate()
            return True
        except MotionError:
            return False

    @property
    def end_idx(self) -> tuple[int, ...]:
        if self._end is None:
            self._end = self._run(validate=True)
        return self._end

    @property
    def start(self) -> tuple[str, ...]:
        return tuple(self.graph.vertices[i] for i in self.start_idx)

    @property
    def end(self) -> tuple[str, ...]:
        return tuple(self.graph.vertices[i] for i in self.end_idx)

    @property
    def robots(self) -> int:
        return len(self.start_idx)

    def __len__(self) -> int:
        """The number of steps."""
        return len(self.word)

    @property
    def is_loop(self) -> bool:
        return self.end_idx == self.start_idx

    def config_indices(self) -> Iterator[tuple[int, ...]]:
        """Every configuration along the motion, as vertex indices."""
        ends = self.graph.ends
        pos = list(self.start_idx)
        where = {v: i for i, v in enumerate(pos)}
        yield self.start_idx
        for x in self.word:
            u, v = ends[abs(x) - 1]
            if x < 0:
                u, v = v, u
            r = where.pop(u)
            where[v] = r
            pos[r] = v
            yield tuple(pos) if self.ordered else tuple(sorted(pos))

    @property
    def configs(self) -> list[tuple[str, ...]]:
        names = self.graph.vertices
        return [tuple(names[i] for i in c) for c in self.config_indices()]

    @property
    def edges(self) -> list:
        """The edge of each step; ``(index, -1)`` for a loop edge run backwards."""
        out = []
        for x in self.word:
            k = abs(x) - 1
            out.append((k, -1) if x < 0 and self.graph.is_loop(k) else k)
        return out

    def steps(self) -> Iterator[tuple[int, int, int, int]]:
        """``(robot, tail, head, edge)`` per step; ``robot`` is the robot's
        number: its index in ``start_idx`` (for unordered motions the robots
        are numbered by the start configuration and followed through the steps)."""
        ends = self.graph.ends
        pos = list(self.start_idx)
        where = {v: i for i, v in enumerate(pos)}
        for x in self.word:
            k = abs(x) - 1
            u, v = ends[k]
            if x < 0:
                u, v = v, u
            r = where.pop(u)
            where[v] = r
            pos[r] = v
            yield (r, u, v, k)

    # ------------------------------------------------------------- algebra
    def _check_same_space(self, other: "Motion") -> None:
        if not isinstance(other, Motion):
            raise TypeError(f"cannot compose a motion with {type(other).__name__}")
        if self.graph is not other.graph and self.graph != other.graph:
            raise MotionError("the motions live on different graphs")
        if self.ordered != other.ordered:
            raise MotionError("cannot compose an ordered motion with an unordered one")

    def __mul__(self, other: "Motion") -> "Motion":
        """Concatenation: first self, then other."""
        self._check_same_space(other)
        if self.end_idx != other.start_idx:
            raise MotionError(f"cannot compose: the first motion ends at {configuration(self.end)} but the "
                              f"second starts at {configuration(other.start)}")
        m = Motion(self.graph, self.start_idx, self.word + other.word, self.ordered, check=False)
        m._end = other.end_idx
        return m

    def inverse(self) -> "Motion":
        m = Motion(self.graph, self.end_idx, tuple(-x for x in reversed(self.word)), self.ordered,
                   check=False)
        m._end = self.start_idx
        return m

    def __pow__(self, k: int) -> "Motion":
        if isinstance(k, bool) or not isinstance(k, int):
            raise TypeError(f"a motion's power must be an integer, not {k!r}")
        if k == 1:
            return self
        if k == -1:
            return self.inverse()
        if not self.is_loop:
            raise MotionError("only a loop can be raised to a power other than 1 or -1")
        base = self if k >= 0 else self.inverse()
        m = Motion(self.graph, self.start_idx, base.word * abs(k), self.ordered, check=False)
        m._end = self.start_idx
        return m

    def conjugate(self, path: "Motion") -> "Motion":
        """``path * self * path^-1``: a loop at ``path.start``."""
        return path * self * path.inverse()

    def park(self, u: str | int, robot: int | None = None) -> "Motion":
        """The paper's ``gamma{x_n = u}``: the same motion with one more robot
        parked at ``u`` throughout (for ordered motions it becomes robot
        ``robot``, by default the last).  ``u`` must stay clear of every
        configuration and every edge the motion uses."""
        g = self.graph
        ui = g.index(u)
        for s, (_, a, b, k) in enumerate(self.steps()):
            if ui in (a, b):
                raise MotionError(f"cannot park a robot at {g.name(ui)!r}: step {s + 1} uses edge {k} at it")
        if ui in self.start_idx:
            raise MotionError(f"cannot park a robot at {g.name(ui)!r}: it is occupied")
        if robot is not None and (not self.ordered or isinstance(robot, bool)
                                  or not isinstance(robot, int) or not 0 <= robot <= self.robots):
            if not self.ordered:
                raise MotionError("only an ordered motion's parked robot takes a number")
            raise MotionError(f"the parked robot's number must be 0..{self.robots} (its place "
                              f"among the {counted(self.robots, 'robot')}), not {robot!r}")
        if self.ordered:
            st = list(self.start_idx)
            st.insert(len(st) if robot is None else robot, ui)
        else:
            st = list(self.start_idx) + [ui]
        m = Motion(g, st, self.word, self.ordered, check=False)
        if self._end is not None:
            e = list(self._end)
            if self.ordered:
                e.insert(len(e) if robot is None else robot, ui)
                m._end = tuple(e)
            else:
                m._end = tuple(sorted(e + [ui]))
        return m

    def embed(self, graph: Graph, edge_map: Sequence[int] | None = None) -> "Motion":
        """The same motion in a larger graph with the same vertex names;
        ``edge_map[k]`` is the index there of edge k (default: ``self.graph.origin``
        when ``graph`` is its parent)."""
        if not isinstance(graph, Graph):
            raise TypeError(f"a motion embeds into a Graph, not {type(graph).__name__}")
        if edge_map is None:
            if self.graph.parent is not graph and self.graph.parent != graph:
                raise MotionError("give an edge map to embed a motion into this graph")
            edge_map = self.graph.origin
        if len(edge_map) < self.graph.num_edges:
            raise MotionError(f"cannot embed the motion: the edge map gives "
                              f"{counted(len(edge_map), 'edge')}, but the motion's graph has "
                              f"{counted(self.graph.num_edges, 'edge')}")
        names = self.graph.vertices
        missing = [names[i] for i in sorted(set(self.start_idx)) if names[i] not in graph]
        if missing:
            raise MotionError(f"cannot embed the motion: the graph has no vertex {missing[0]!r}")
        word = []
        checked: dict[int, bool] = {}  # edge k -> runs the same way as its image
        for x in self.word:
            k = abs(x) - 1
            same = checked.get(k)
            if same is None:
                kk = edge_map[k]
                if not (_is_index(kk) and 0 <= kk < graph.num_edges):
                    raise MotionError(f"cannot embed the motion: edge {k} maps to {kk!r}, "
                                      f"which is not an edge of the graph")
                u, v = self.graph.edges[k]
                if graph.edges[kk] == (u, v):
                    same = True
                elif graph.edges[kk] == (v, u):
                    same = False
                else:  # e.g. a piece of a subdivided edge: not the same edge by its ends
                    a, b = graph.edges[kk]
                    raise MotionError(f"cannot embed the motion: edge {k} ({u} - {v}) and edge "
                                      f"{kk} of the graph ({a} - {b}) do not join the same vertices")
                checked[k] = same
            word.append((int(edge_map[k]) + 1) * (1 if (x > 0) == same else -1))
        return Motion(graph, [names[i] for i in self.start_idx], word, self.ordered, check=False)

    def __eq__(self, other: object) -> bool:
        """The same start and the same steps on equal graphs (not homotopy:
        :func:`braidlang.homotopy.are_homotopic` decides that)."""
        return (isinstance(other, Motion) and self.ordered == other.ordered
                and self.start_idx == other.start_idx and self.word == other.word
                and self.graph == other.graph)

    def __hash__(self) -> int:
        return hash((self.start_idx, self.word, self.ordered))

    @classmethod
    def random_walk(cls, graph: Graph, start: Iterable, steps: int, seed: int | None = None,
                    ordered: bool = False) -> "Motion":
        """A random valid motion of ``steps`` steps from ``start`` (a test and bench aid).

        >>> from braidlang.families import cycle
        >>> len(Motion.random_walk(cycle(5), ["1", "3"], 20, seed=1))
        20
        """
        import random

        rng = random.Random(seed)
        st = normalize_config(graph, start, ordered)
        occ = set(st)
        ends = graph.ends
        word = []
        for _ in range(steps):
            moves = set()
            for u in occ:
                for k in graph.incident[u]:
                    if ends[k][0] == ends[k][1]:  # a loop edge can be run either way
                        moves.update((k + 1, -(k + 1)))
                    elif graph.other_end(k, u) not in occ:
                        moves.add((k + 1) * (1 if ends[k][0] == u else -1))
            if not moves:
                break
            x = rng.choice(sorted(moves))
            a, b = letter_tail_head(graph, x)
            occ.discard(a)
            occ.add(b)
            word.append(x)
        return cls(graph, st, word, ordered)

    # ---------------------------------------------------------------- text
    def describe(self, limit: int | None = None, *, edge_base: int = 0) -> str:
        """One line per step, e.g. ``robot at a moves along edge 3 to v``; edges are
        numbered from ``edge_base`` (the language numbers them from 1)."""
        lines = []
        for s, step in enumerate(self.steps()):
            if limit is not None and s >= limit:
                more = len(self.word) - limit
                lines.append(f"... ({more} more step{'s' if more != 1 else ''})")
                break
            lines.append(self.step_text(step, self.word[s] < 0, edge_base))
        return "\n".join(lines) if lines else f"the robots stay at {configuration(self.start)}"

    def step_text(self, step: tuple[int, int, int, int], backwards: bool = False,
                  edge_base: int = 0) -> str:
        """One step of :meth:`steps` in words; ``backwards``: a loop edge run
        against its stored direction (the other steps say where they go).

        >>> G = Graph.from_edges(["v", "w"], [("v", "w"), ("v", "v")])
        >>> m = Motion(G, ["v"], [-2, 1])
        >>> [m.step_text(s, x < 0) for s, x in zip(m.steps(), m.word)]
        ['robot at v runs around loop edge 1 backwards', 'robot at v moves along edge 0 to w']
        """
        r, a, b, k = step
        g = self.graph
        who = f"robot {r + 1} at {g.name(a)}" if self.ordered else f"robot at {g.name(a)}"
        if a == b:
            return f"{who} runs around loop edge {k + edge_base}" + (" backwards" if backwards else "")
        return f"{who} moves along edge {k + edge_base} to {g.name(b)}"

    def __repr__(self) -> str:
        kind = "ordered motion" if self.ordered else "motion"
        try:
            loop = " (a loop)" if self.is_loop else ""
        except MotionError as err:  # made with check=False: say so, do not fail
            return (f"<invalid {kind} of {self.robots} robot{'s' if self.robots != 1 else ''} in "
                    f"{len(self.word)} step{'s' if len(self.word) != 1 else ''} from "
                    f"{_names(self.graph, self.start_idx)}: {err}>")
        return (f"<{kind} of {self.robots} robot{'s' if self.robots != 1 else ''} in "
                f"{len(self.word)} step{'s' if len(self.word) != 1 else ''} from "
                f"{_names(self.graph, self.start_idx)} to {_names(self.graph, self.end_idx)}{loop}>")

    def unordered(self) -> "Motion":
        """The same steps with the robots' numbers forgotten: an ordered
        motion's image in the unordered configuration space (a pure loop
        read as a braid); an unordered motion is returned as it is.

        Two numbered robots exchanging places is no loop; forget the
        numbers and it is one, the swap generating ``B_2`` of the triod:

        >>> from braidlang.families import star
        >>> from braidlang.planning import plan_motion
        >>> m = plan_motion(star(3), ["1", "2"], ["2", "1"], ordered=True)
        >>> m.is_loop, m.unordered().is_loop, m.unordered().start
        (False, True, ('1', '2'))
        """
        if not self.ordered:
            return self
        g = self.graph
        return Motion.trusted(g, tuple(sorted(self.start_idx)), self.word, False)

    def schedule(self):
        """The motion as rounds of simultaneous moves (:func:`braidlang.schedule.schedule`).

        >>> from braidlang.families import path_graph
        >>> Motion(path_graph(4), ["1", "5"], [1, -4]).schedule().makespan
        1
        """
        from .schedule import schedule
        return schedule(self)

    # ------------------------------------------------------------- pictures
    def animate(self, path=None, **kw) -> str:
        """A self-contained animated SVG (or .gif when ``path`` says so); see ``braidlang.animate``."""
        from .animate import animate
        return animate(self, path, **kw)

    def draw(self, path=None, **kw) -> str:
        """A still picture of the whole motion."""
        from .animate import trace
        return trace(self, path, **kw)

    def _repr_svg_(self) -> str:
        from .animate import motion_repr_svg
        return motion_repr_svg(self)

    # ---------------------------------------------------------------- JSON
    def to_json(self) -> dict:
        """``{"configs": [...], "edges": [...]}`` as in INTERFACES.md."""
        return {"configs": [list(c) for c in self.configs],
                "edges": [list(e) if isinstance(e, tuple) else e for e in self.edges]}

    @classmethod
    def from_json(cls, graph: Graph, data: dict, ordered: bool = False) -> "Motion":
        """The motion of ``{"configs": [...], "edges": [...]}`` (as :meth:`to_json`
        writes it; ``edges`` may be left out where each step's edge is the only
        one joining its ends).  A document of the wrong shape raises
        :class:`MotionError` naming the part, as a wrong step does."""
        if not isinstance(data, dict):
            raise MotionError("a motion must be an object with 'configs' and 'edges', "
                              f"not {excerpt(data)}")
        if "configs" not in data:
            raise MotionError("a motion needs 'configs' (and 'edges')")
        configs, edges = data["configs"], data.get("edges")
        if not isinstance(configs, (list, tuple)):
            raise MotionError(f"'configs' must be a list of configurations, not {excerpt(configs)}")
        for k, c in enumerate(configs, 1):
            # checked here, not by normalize_config: it also takes vertex indices
            # and str() of anything, which a document must not rely on
            if not isinstance(c, (list, tuple)) or not all(isinstance(v, str) for v in c):
                raise MotionError(f"configuration {k} must be a list of vertex names, "
                                  f"not {excerpt(c)}")
            for v in c:
                if v not in graph._index:
                    raise MotionError(f"configuration {k}: no vertex {v!r} in the graph")
        if edges is not None:
            if not isinstance(edges, (list, tuple)):
                raise MotionError(f"'edges' must be a list of edge indices, not {excerpt(edges)}")
            for s, e in enumerate(edges, 1):
                signed = (isinstance(e, (list, tuple)) and len(e) == 2 and _is_int(e[0])
                          and _is_int(e[1]) and e[1] in (1, -1))
                if not (_is_int(e) or signed):
                    raise MotionError(f"step {s}: the edge must be an index or [index, -1] "
                                      f"(a loop edge run backwards), not {excerpt(e)}")
        return cls.from_configs(graph, configs, edges, ordered)


def excerpt(x, width: int = 50) -> str:
    """A part of a JSON document as its JSON text, cut to ``width`` characters,
    for error messages (they are about the file, so JSON reads best)."""
    try:
        text = json.dumps(x, ensure_ascii=False)
    except (TypeError, ValueError):  # not JSON: a value from Python
        text = repr(x)
    return text if len(text) <= width else text[:width - 3] + "..."


def _is_int(x) -> bool:
    """An integer of a JSON document (true and false are not numbers there)."""
    return isinstance(x, int) and not isinstance(x, bool)


def _edge_spec(spec) -> tuple[int, int]:
    if isinstance(spec, (list, tuple)):
        if len(spec) != 2 or not _is_index(spec[0]) or spec[1] not in (1, -1):
            raise MotionError(f"bad edge {spec!r}: use an index or [index, -1]")
        return int(spec[0]), int(spec[1])
    if not _is_index(spec):
        raise MotionError(f"bad edge {spec!r}: use an index or [index, -1]")
    return int(spec), 1


def _letters(word: Iterable) -> tuple[Letter, ...]:
    """A motion's letters as a tuple of ints; a letter that is no integer (a
    float, a string, a bool) is an error, not rounded or parsed.

    >>> _letters([1, -2])
    (1, -2)
    >>> _letters([1.5])
    Traceback (most recent call last):
    ...
    braidlang.motion.MotionError: step 1: 1.5 is not a letter (edge k is +-(k+1))
    """
    if isinstance(word, (str, bytes)):
        raise MotionError(f"the letters must be a list of integers, not the string {word!r}")
    try:
        w = tuple(word)
    except TypeError:
        raise MotionError(f"the letters must be a list of integers, not {word!r}") from None
    for s, x in enumerate(w):
        if type(x) is not int and not _is_index(x):  # the first test is the common, fast one
            raise MotionError(f"step {s + 1}: {x!r} is not a letter (edge k is +-(k+1))")
    return tuple(int(x) for x in w)


def _is_index(x) -> bool:
    """An integer (Python's or numpy's), not a bool, a float or a string (the
    test families.py, groups.py and homotopy.py make of their integers)."""
    return isinstance(x, Integral) and not isinstance(x, bool)


def _names(graph: Graph, cfg: Iterable[int]) -> str:
    return configuration(graph.vertices[i] for i in cfg)

"""Deciding homotopy of motions (MATH.md section 6).

``UD(G, n)`` and ``OD(G, n)`` are non-positively curved cube complexes, and
labelling each step by the edge of G it uses is a local isometry to the
Salvetti complex of the right-angled Artin group A(G) whose generators are the
edges of G, two commuting iff their closures are disjoint (Abrams; Crisp-Wiest).
Local isometries are injective on pi_1, so a loop is null-homotopic iff its
edge word is trivial in A(G), and motions with the same ends are homotopic iff
their words are equal.  Since a motion *is* its word (``Motion.word``), the
decision is the RAAG word problem, solved here by the piling algorithm of
Crisp, Godelle and Wiest: time O(sum of step degrees), where a step's degree is
the number of edges sharing an end with its edge; near-linear in the word on
graphs of bounded degree (a 40000-step loop on a star with 1000 leaves: 1.7 s).

>>> from braidlang.families import star
>>> from braidlang.motion import Motion
>>> T = star(3)                      # edges 0: 1-v, 1: v-2, 2: v-3
>>> swap = Motion.from_configs(T, [["1", "2"], ["v", "2"], ["3", "2"], ["3", "v"], ["3", "1"],
...                                ["v", "1"], ["2", "1"]])
>>> is_null_homotopic(swap * swap.inverse()), is_null_homotopic(swap ** 2)
(True, False)
"""
from __future__ import annotations

from numbers import Integral
from typing import Sequence

from .english import configuration
from .graph import Graph, require_graph
from .motion import Motion, MotionError


class Pile:
    """The CGW pile of a word in A(G): one stack per edge of G.  Entries are +1/-1
    (the edge's letter) or 0 (a marker left by a non-commuting letter).  Two
    words are equal in A(G) iff their piles are equal; a word is trivial iff its
    pile is empty."""

    __slots__ = ("graph", "stacks", "_nbrs", "size")

    def __init__(self, graph: Graph):
        self.graph = graph
        self.stacks: list[list[int]] = [[] for _ in graph.edges]
        # the neighbour lists are the graph's, shared by all its piles (verify
        # builds one pile per relator)
        cache = getattr(graph, "_cache", None)
        nbrs = cache.get("pile_neighbours") if cache is not None else None
        if nbrs is None:
            nbrs = [None] * len(graph.edges)
            if cache is not None:
                cache["pile_neighbours"] = nbrs
        self._nbrs: list[tuple[int, ...] | None] = nbrs
        self.size = 0  # number of letters (not markers) in the pile

    def neighbours(self, k: int) -> tuple[int, ...]:
        """Edges other than k whose closures meet the closure of k (they do not commute with k)."""
        nb = self._nbrs[k]
        if nb is None:
            u, v = self.graph.ends[k]
            inc = self.graph.incident
            nb = tuple(sorted((set(inc[u]) | set(inc[v])) - {k}))
            self._nbrs[k] = nb
        return nb

    def push(self, x: int) -> None:
        """Multiply the word on the right by the letter x = +-(k+1)."""
        k = abs(x) - 1
        s = 1 if x > 0 else -1
        col = self.stacks[k]
        stacks = self.stacks
        if col and col[-1] == -s:
            # everything pushed since that letter commutes with k: they cancel
            col.pop()
            for j in self.neighbours(k):
                stacks[j].pop()
            self.size -= 1
        else:
            col.append(s)
            for j in self.neighbours(k):
                stacks[j].append(0)
            self.size += 1

    def extend(self, word: Sequence[int]) -> "Pile":
        # push() inlined: verify() runs millions of letters through here
        stacks, nbrs, neighbours = self.stacks, self._nbrs, self.neighbours
        size = self.size
        for x in word:
            if x > 0:
                k, s = x - 1, 1
            else:
                k, s = -x - 1, -1
            col = stacks[k]
            nb = nbrs[k]
            if nb is None:
                nb = neighbours(k)
            if col and col[-1] == -s:
                col.pop()
                for j in nb:
                    stacks[j].pop()
                size -= 1
            else:
                col.append(s)
                for j in nb:
                    stacks[j].append(0)
                size += 1
        self.size = size
        return self

    def is_empty(self) -> bool:
        return self.size == 0

    def key(self) -> tuple[tuple[int, ...], ...]:
        return tuple(tuple(c) for c in self.stacks)

    def normal_form(self) -> tuple[int, ...]:
        """The Cartier-Foata normal form: layers of pairwise commuting letters,
        each layer sorted by edge index."""
        stacks, nbrs, neighbours = self.stacks, self._nbrs, self.neighbours
        top = [0] * len(stacks)  # the next entry of each column
        out: list[int] = []
        # only the columns a layer pops from can start the next one (an untouched
        # column keeps its marker on top): rescanning every edge per layer made
        # this O(layers x |E|) (grid 6x8 + a hanging edge, n = 2: 123 words of
        # 4088 letters on 84 edges, 7.3 -> 4.3 ms with their piles)
        layer = [k for k, c in enumerate(stacks) if c and c[0] != 0]
        while layer:
            touched = set(layer)
            for k in layer:
                out.append((k + 1) * stacks[k][top[k]])
                top[k] += 1
                nb = nbrs[k]
                for j in (nb if nb is not None else neighbours(k)):
                    top[j] += 1  # a marker of this letter or an equivalent one
                    touched.add(j)
            layer = sorted(k for k in touched if top[k] < len(stacks[k]) and stacks[k][top[k]] != 0)
        return tuple(out)


SHORT_LOOP = 8  # a loop of at most this many letters is kept as it is (shortened)


def shortened(graph: Graph, word: Sequence[int]) -> Sequence[int]:
    """``word`` in RAAG normal form when it has more than ``SHORT_LOOP``
    letters, else ``word`` itself.  The normal form of a loop is a homotopic
    loop that is still a valid motion (it commutes steps of different robots on
    disjoint edges and cancels x ... x^-1 across them, MATH.md 6), often several
    times shorter than the nested tree paths of the engine's recursion; the
    engine, braid_group and the engine's descriptions of the loops the user gets
    must agree on when it is taken.

    >>> from braidlang.families import cycle
    >>> shortened(cycle(4), [3, 1, -3])            # short: kept
    [3, 1, -3]
    >>> shortened(cycle(4), [3, 1, -3] * 3)        # edges 2 and 0 commute
    (1, 1, 1)
    """
    return Pile(graph).extend(word).normal_form() if len(word) > SHORT_LOOP else word


def normal_form(graph: Graph, word: Sequence[int]) -> tuple[int, ...]:
    """The normal form in A(G) of an edge word (letters +-(k+1)).

    >>> from braidlang.families import cycle
    >>> C = cycle(4)                 # edges 0: 1-2, 1: 2-3, 2: 3-4, 3: 4-1
    >>> normal_form(C, [3, 1, -3])    # edges 2 and 0 are disjoint: they commute
    (1,)
    """
    m = require_graph(graph, "normal_form").num_edges
    if isinstance(word, (str, bytes)):  # its characters are no letters
        raise TypeError(f"normal_form takes a word (a sequence of letters +-(k+1)), not {type(word).__name__}")
    word = tuple(word)
    bad = next((x for x in word if isinstance(x, bool) or not isinstance(x, Integral)
                or x == 0 or abs(x) > m), None) if word else None
    if bad is not None:
        raise MotionError(f"{bad!r} is not a letter of this graph's edges: edge k is +-(k+1), "
                          f"k = 0..{m - 1}" if m else f"{bad!r} is not a letter: the graph has no edges")
    return Pile(graph).extend(word).normal_form()


def is_null_homotopic(loop: Motion) -> bool:
    """Whether a loop in ``UD(G, n)`` (or ``OD(G, n)``) is null-homotopic."""
    if not isinstance(loop, Motion):
        raise TypeError(f"is_null_homotopic takes a motion, not {type(loop).__name__}")
    if not loop.is_loop:
        raise MotionError(f"the motion is not a loop: it starts at {configuration(loop.start)} "
                          f"and ends at {configuration(loop.end)}")
    return Pile(loop.graph).extend(loop.word).is_empty()


def are_homotopic(m1: Motion, m2: Motion) -> bool:
    """Whether two motions with the same ends are homotopic relative to their ends."""
    if not isinstance(m1, Motion) or not isinstance(m2, Motion):
        raise TypeError("are_homotopic takes two motions")
    if m1.ordered != m2.ordered:
        raise MotionError("cannot compare an ordered motion with an unordered one")
    if m1.graph != m2.graph:
        raise MotionError("the motions live on different graphs")
    if m1.start_idx != m2.start_idx or m1.end_idx != m2.end_idx:
        raise MotionError(f"the motions do not have the same ends: {configuration(m1.start)} -> "
                          f"{configuration(m1.end)} and {configuration(m2.start)} -> {configuration(m2.end)}")
    return Pile(m1.graph).extend(m1.word).key() == Pile(m2.graph).extend(m2.word).key()

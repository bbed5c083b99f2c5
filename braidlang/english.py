"""Counts in plain English for messages, traces and displays.

>>> counted(1, "robot"), counted(3, "vertex", "vertices")
('1 robot', '3 vertices')
>>> configuration(["a", "v"]), configuration(["1,1", "1,2"])
('[a, v]', '["1,1", "1,2"]')
"""
from __future__ import annotations

import re


def counted(count: int, word: str, plural: str | None = None) -> str:
    """``1 robot``, ``2 robots``: the count with the word in the number it takes."""
    return f"{count} {word if count == 1 else (plural or word + 's')}"


def listing(words) -> str:
    """``a``, ``a and b``, ``a, b and c`` (and ``""`` for no words).

    >>> listing(["method", "ordered"]), listing(["x"]), listing([])
    ('method and ordered', 'x', '')
    """
    words = list(words)
    if len(words) <= 1:
        return "".join(words)
    return ", ".join(words[:-1]) + " and " + words[-1]


def vertices_and_edges(num_vertices: int, num_edges: int) -> str:
    """``3 vertices and 1 edge``."""
    return f"{counted(num_vertices, 'vertex', 'vertices')} and {counted(num_edges, 'edge')}"


def configuration(names) -> str:
    """Robots' places for a message: ``[a, v]``; a name that would make the
    list ambiguous (a comma, a space, a bracket or a quote in it, as grid
    vertices ``1,1`` have) is quoted."""
    def one(name: str) -> str:
        name = str(name)
        if not name or any(c in name for c in ', []"'):
            return '"' + name.replace("\\", "\\\\").replace('"', '\\"') + '"'
        return name
    return "[" + ", ".join(one(w) for w in names) + "]"


_EDGE_NUMBERS = re.compile(r"\b(edges?) (\[?\d+(?: backwards)?(?:(?:, | and |, and )\d+(?: backwards)?)*\]?)")


def renumber_edges(text: str, base: int) -> str:
    """``text`` with the edge numbers of "edge 3", "edges 2, 1, 0", "loop edge
    4", "edges [0, 1]", "edges 3 backwards, 0" counted from ``base`` instead of
    0: the library numbers edges from 0, the language (and its pictures) from 1.

    >>> renumber_edges("two robots swap at v using edges 2, 1, 0; edge 4 (a - b)", 1)
    'two robots swap at v using edges 3, 2, 1; edge 5 (a - b)'
    >>> renumber_edges("the closed walk v - v - w - v (edges 3 backwards, 0, 1)", 1)
    'the closed walk v - v - w - v (edges 4 backwards, 1, 2)'
    >>> renumber_edges("no edge joins them: edges [0, 1] of the motion", 1)
    'no edge joins them: edges [1, 2] of the motion'
    """
    if not base:
        return text
    return _EDGE_NUMBERS.sub(
        lambda m: f"{m.group(1)} " + re.sub(r"\d+", lambda d: str(int(d.group()) + base), m.group(2)),
        text)

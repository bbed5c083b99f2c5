"""Counts in plain English for messages, traces and displays.

>>> counted(1, "robot"), counted(3, "vertex", "vertices")
('1 robot', '3 vertices')
>>> configuration(["a", "v"]), configuration(["1,1", "1,2"])
('[a, v]', '["1,1", "1,2"]')
"""
from __future__ import annotations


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

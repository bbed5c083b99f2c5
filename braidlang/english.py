"""Counts in plain English for messages, traces and displays.

>>> counted(1, "robot"), counted(3, "vertex", "vertices")
('1 robot', '3 vertices')
"""
from __future__ import annotations


def counted(count: int, word: str, plural: str | None = None) -> str:
    """``1 robot``, ``2 robots``: the count with the word in the number it takes."""
    return f"{count} {word if count == 1 else (plural or word + 's')}"


def listing(words) -> str:
    """``a``, ``a and b``, ``a, b and c``.

    >>> listing(["method", "ordered"]), listing(["x"])
    ('method and ordered', 'x')
    """
    words = list(words)
    return words[0] if len(words) == 1 else ", ".join(words[:-1]) + " and " + words[-1]


def vertices_and_edges(num_vertices: int, num_edges: int) -> str:
    """``3 vertices and 1 edge``."""
    return f"{counted(num_vertices, 'vertex', 'vertices')} and {counted(num_edges, 'edge')}"

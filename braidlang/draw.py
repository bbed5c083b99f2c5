"""Pictures of graphs and configurations: SVG written by hand, PNG through Pillow.

A picture is first built as a :class:`Scene` (circles, curves, texts in pixel
coordinates); the SVG writer and the Pillow rasteriser both paint the same
scene, so a PNG looks like its SVG.  Vertex kinds are told apart: essential
vertices (degree >= 3) are large and dark, hanging vertices (degree 1) hollow,
vertices of degree 2 grey, vertices added by a subdivision small dots without
names.  Loops are teardrops and the edges of a multiple edge distinct arcs
(see :mod:`braidlang.layout`).

>>> from braidlang.families import triod
>>> svg = draw(triod(), config=["1", "2"])
>>> svg.count('class="vertex '), svg.count('class="robot"')
(4, 2)
"""
from __future__ import annotations

import colorsys
import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Sequence
import re
from xml.sax.saxutils import escape as _escape

from .english import configuration
from .graph import Graph
from .layout import Cubic, Layout, Point, bezier_point, bezier_tangent, is_straight, label_candidates, layout

# ------------------------------------------------------------------ colours
INK = "#222222"
EDGE = "#6b6b6b"
HIGHLIGHT = "#ffb000"
# the tenth colour is navy, not the usual grey: a grey robot read as one of the
# grey vertices of degree 2 (#8a8a8a), only a little bigger
_PALETTE = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf",
            "#8c564b", "#e377c2", "#bcbd22", "#393b79"]


def robot_colour(i: int) -> str:
    """A steady, distinct colour for robot i (0-based): a qualitative palette,
    then golden-ratio hues so tens of robots stay distinguishable.

    >>> robot_colour(0), robot_colour(1)
    ('#1f77b4', '#d62728')
    """
    if i < len(_PALETTE):
        return _PALETTE[i]
    h = (0.13 + 0.618033988749895 * i) % 1.0
    l = 0.38 + 0.14 * ((i // 3) % 2)
    r, g, b = colorsys.hls_to_rgb(h, l, 0.75)
    return "#%02x%02x%02x" % (round(255 * r), round(255 * g), round(255 * b))


# ------------------------------------------------------------------- scene
@dataclass
class Curve:
    """A stroked path through cubic pieces (or a filled polygon when ``fill``)."""
    pieces: list[Cubic]
    stroke: str = EDGE
    width: float = 2.0
    cls: str = "edge"
    opacity: float = 1.0
    fill: str | None = None
    id: str | None = None
    title: str | None = None


@dataclass
class Circle:
    cx: float
    cy: float
    r: float
    fill: str
    stroke: str | None = None
    width: float = 0.0
    cls: str = ""
    title: str | None = None
    opacity: float = 1.0


@dataclass
class Text:
    x: float
    y: float
    text: str
    size: float = 12.0
    fill: str = INK
    anchor: str = "middle"  # start | middle | end
    bold: bool = False
    halo: bool = False  # a white outline so the text reads over edges
    cls: str = "label"


@dataclass
class Scene:
    """Things to paint, in order, on a ``width`` x ``height`` pixel canvas."""
    width: float
    height: float
    items: list = field(default_factory=list)
    title: str | None = None

    def add(self, item) -> None:
        self.items.append(item)


# ------------------------------------------------------ geometry on canvas
@dataclass
class Frame:
    """A layout placed on a canvas, with the sizes that go with its scale."""
    layout: Layout
    width: float
    height: float
    vertex_r: float
    robot_r: float
    font: float
    small_r: float
    title_lines: list[str] = field(default_factory=list)  # the title, wrapped to the width


def place(L: Layout, *, width: float | None = None, height: float | None = None,
          unit_px: float = 110.0, margin: float | None = None, max_side: float = 960.0,
          extra_bottom: float = 0.0, labels: Sequence[str] = (), extra_top: float = 0.0) -> Frame:
    """Scale and shift a layout onto a canvas (y grows downwards, as in SVG).
    Without a size the canvas follows the layout at ``unit_px`` pixels per
    original edge, capped at ``max_side``; the margin leaves room for the
    longest of ``labels`` (the vertex names); ``extra_top`` and
    ``extra_bottom`` are bands kept free of the graph (a title, a counter)."""
    if margin is None:
        longest = max((len(x) for x in labels), default=1)
        margin = min(80.0, 30.0 + 3.6 * longest)
    x0, y0, x1, y1 = L.bbox()
    w, h = max(x1 - x0, 1e-9), max(y1 - y0, 1e-9)
    unit = L.unit or 1.0
    if width is None and height is None:
        s = unit_px / unit
        s = max(s, min(240.0 / w, 200.0 / h))  # small graphs are not drawn tiny
        s = min(s, (max_side - 2 * margin) / w, (max_side - 2 * margin) / h)
        if x1 - x0 < 1e-6 and y1 - y0 < 1e-6:
            s = unit_px
        width, height = w * s + 2 * margin, h * s + 2 * margin + extra_bottom + extra_top
        width = max(width, 160.0)
        height = max(height, 100.0 + extra_bottom + extra_top)
    elif width is None:
        width = (height - 2 * margin - extra_bottom - extra_top) * w / h + 2 * margin  # type: ignore[operator]
        width = max(width, 2 * margin + 1)
    elif height is None:
        height = (width - 2 * margin) * h / w + 2 * margin + extra_bottom + extra_top
    width, height = float(math.ceil(width)), float(math.ceil(height))  # type: ignore[arg-type]
    margin = min(margin, 0.25 * width, 0.25 * max(1.0, height - extra_bottom - extra_top))
    avail_h = max(1.0, height - 2 * margin - extra_bottom - extra_top)
    s = min((width - 2 * margin) / w, avail_h / h)
    if x1 - x0 < 1e-6 and y1 - y0 < 1e-6:
        s = unit_px
    dx = width / 2 - s * (x0 + x1) / 2
    dy = margin + extra_top + avail_h / 2 - s * (y0 + y1) / 2
    P = L.transformed(s, dx, dy)
    # a subdivision's pieces may be much shorter than the original edges
    piece = _min_piece(P)
    edge_px = P.unit
    vr = max(3.0, min(7.0, 0.11 * edge_px))
    rr = max(4.0, min(11.0, 0.16 * edge_px, 0.42 * piece))
    return Frame(P, float(width), float(height), vr, rr, max(8.0, min(13.0, 0.17 * edge_px + 4)),
                 max(2.0, min(3.5, 0.12 * piece)))


TITLE_SIZE = 12.0
TITLE_LINE = 15.0


def wrap_title(title: str, width: float, size: float = TITLE_SIZE) -> list[str]:
    """``title`` in lines that fit ``width`` pixels (about 0.6 em a character),
    broken at spaces; a word longer than a line stays whole.

    >>> wrap_title("the braid group of the triod", 160)
    ['the braid group of', 'the triod']
    """
    per = max(8, int((width - 16) / (0.6 * size)))
    return [line for para in str(title).split("\n") for line in wrap_words(para.split(" "), per)]


def wrap_words(words: Sequence[str], width: int) -> list[str]:
    """The words joined by spaces into lines of at most ``width`` characters,
    greedily; a longer word stays whole on its own line ([""] for no words).

    >>> wrap_words(["robots", "swap", "at", "v"], 10)
    ['robots', 'swap at v']
    """
    lines: list[str] = []
    cur = ""
    for word in words:
        if cur and len(cur) + 1 + len(word) > width:
            lines.append(cur)
            cur = word
        else:
            cur = f"{cur} {word}" if cur else word
    lines.append(cur)
    return lines


def frame_for(graph: Graph, title: str | None = None, **kw) -> Frame:
    """The graph's layout placed on a canvas (see :func:`place`), with room
    for its vertex names and, above the graph, for ``title`` wrapped to the
    canvas width (a title used to be painted over the top of the graph)."""
    L = layout(graph)
    labels = [v for v, o in zip(graph.vertices, L.original) if o]
    if "max_side" not in kw and len(labels) > 150:
        # hundreds of names do not fit 960 pixels: let big graphs have a bigger canvas
        kw["max_side"] = min(2400.0, 960.0 * math.sqrt(len(labels) / 150))
    if not title:
        return place(L, labels=labels, **kw)
    extra = kw.pop("extra_top", 0.0)
    lines = wrap_title(title, place(L, labels=labels, **kw).width)
    for _ in range(3):  # the width may change with the band (a fixed height): wrap again
        f = place(L, labels=labels, extra_top=extra + TITLE_LINE * len(lines) + 8, **kw)
        again = wrap_title(title, f.width)
        if len(again) == len(lines):
            break
        lines = again
    f.title_lines = again
    return f


def _min_piece(L: Layout) -> float:
    out = []
    for c in L.curves:
        if c[0] != c[3]:
            out.append(math.dist(c[0], c[3]))
    return min(out) if out else L.unit


# ------------------------------------------------------------ graph scene
def vertex_kind(graph: Graph, i: int, original: bool) -> str:
    """``essential`` (deg >= 3), ``hanging`` (deg 1), ``isolated``, ``plain``
    (deg 2) or ``subdivision`` (added by subdividing an edge)."""
    if not original:
        return "subdivision"
    d = len(graph.incident[i])
    return "essential" if d >= 3 else "hanging" if d == 1 else "isolated" if d == 0 else "plain"


def graph_scene(graph: Graph, *, frame: Frame | None = None, edge_labels: bool = False,
                vertex_labels: bool = True, subdivision_labels: bool = False,
                highlight_edges: Iterable[int] = (), title: str | None = None,
                edge_base: int = 0, **place_args) -> tuple[Scene, Frame]:
    """The scene of a graph alone (edges, vertices, names).  Edge labels and
    tooltips number edges from ``edge_base``: 0 as in the library and JSON, 1
    as in the language (``Edges(G)[k]``)."""
    if frame is None:
        frame = frame_for(graph, title=title, **place_args)
    L = frame.layout
    sc = Scene(frame.width, frame.height, title=title)
    sub = not all(L.original)
    hl = set(highlight_edges)
    for k in sorted(hl):
        sc.add(Curve([L.curves[k]], HIGHLIGHT, 3 * frame.vertex_r, "edge-highlight", 0.85))
    for k, c in enumerate(L.curves):
        u, v = graph.edges[k]
        sc.add(Curve([c], EDGE, 2.2 if not sub else 2.4, "edge", id=str(k),
                     title=f"edge {k + edge_base}: {u} - {v}"))
    if edge_labels:
        labels: list = []
        for k, c in enumerate(L.curves):
            _edge_label(sc, frame, k, c, labels, edge_base)
        for it in labels:  # after every arrow, so that no arrow hides a number
            sc.add(it)
    for i, (x, y) in enumerate(L.pos):
        kind = vertex_kind(graph, i, L.original[i])
        deg = len(graph.incident[i])
        tip = f"{graph.vertices[i]} (degree {deg})"
        r = frame.vertex_r
        if kind == "essential":
            sc.add(Circle(x, y, r * 1.15, INK, "#ffffff", 1.5, "vertex essential", tip))
        elif kind == "hanging":
            sc.add(Circle(x, y, r * 0.9, "#ffffff", INK, 2.0, "vertex hanging", tip))
        elif kind == "isolated":
            sc.add(Circle(x, y, r * 0.9, "#ffffff", INK, 1.2, "vertex isolated", tip))
        elif kind == "plain":
            sc.add(Circle(x, y, r * 0.85, "#8a8a8a", "#ffffff", 1.2, "vertex plain", tip))
        else:
            sc.add(Circle(x, y, frame.small_r, "#9a9a9a", None, 0.0, "vertex subdivision", tip))
    if vertex_labels:
        free = _LabelSpace(frame)
        for i, (x, y) in enumerate(L.pos):
            if not L.original[i] and not subdivision_labels:
                continue
            size = frame.font if L.original[i] else frame.font * 0.75
            name = graph.vertices[i]
            # clear the robot's disc by the text's half-width sideways, half-height up/down
            ox = frame.robot_r + 2 + 0.3 * size * len(name)
            oy = frame.robot_r + 2 + 0.45 * size
            dirs = label_candidates(graph, L, i) if L.label_dir else [(0.7, -0.7)]
            dx, dy = free.best(i, x, y, dirs, ox, oy, 0.3 * size * len(name), 0.4 * size)
            # text baseline sits low: shift by a third of the size to centre it
            sc.add(Text(x + dx * ox, y + dy * oy + size * 0.35, name, size,
                        INK if L.original[i] else "#777777", "middle", bold=L.original[i] and sub,
                        halo=True, cls="vertex-label"))
    if title:
        for t, line in enumerate(frame.title_lines or wrap_title(title, frame.width)):
            sc.add(Text(8, 16 + TITLE_LINE * t, line, TITLE_SIZE, INK, "start", cls="title"))
    return sc, frame


class _LabelSpace:
    """Where vertex names already are, for placing the next one: the first of
    its candidate directions whose box meets no placed name and no other
    vertex, else the one that meets fewest (big trees put names on names when
    each simply took the widest gap).  A grid of buckets keeps it linear."""

    def __init__(self, frame: Frame):
        self.pos = frame.layout.pos
        self.r = max(frame.vertex_r * 1.15, frame.robot_r * 0.8)
        self.cell = max(24.0, 4 * frame.font)
        self.boxes: dict[tuple[int, int], list[tuple[float, float, float, float]]] = {}
        self.dots: dict[tuple[int, int], list[int]] = {}
        for v, (x, y) in enumerate(self.pos):
            self.dots.setdefault(self._key(x, y), []).append(v)

    def _key(self, x: float, y: float) -> tuple[int, int]:
        return (math.floor(x / self.cell), math.floor(y / self.cell))

    def _keys(self, b: tuple[float, float, float, float]):
        (i0, j0), (i1, j1) = self._key(b[0] - self.r, b[1] - self.r), self._key(b[2] + self.r, b[3] + self.r)
        return [(i, j) for i in range(i0, i1 + 1) for j in range(j0, j1 + 1)]

    def _hits(self, v: int, b: tuple[float, float, float, float]) -> int:
        n = 0
        for key in self._keys(b):
            for o in self.boxes.get(key, ()):
                n += o[0] < b[2] and b[0] < o[2] and o[1] < b[3] and b[1] < o[3]
            for w in self.dots.get(key, ()):
                if w != v:
                    cx, cy = self.pos[w]
                    px, py = min(max(cx, b[0]), b[2]), min(max(cy, b[1]), b[3])
                    n += (px - cx) ** 2 + (py - cy) ** 2 < self.r ** 2
        return n

    def best(self, v: int, x: float, y: float, dirs: Sequence[Point], ox: float, oy: float,
             hw: float, hh: float) -> Point:
        """The direction for v's name (half-width hw, half-height hh), recorded as taken."""
        choice, box, fewest = None, None, None
        for dx, dy in dirs:
            cx, cy = x + dx * ox, y + dy * oy
            b = (cx - hw, cy - hh, cx + hw, cy + hh)
            n = self._hits(v, b)
            if fewest is None or n < fewest:
                choice, box, fewest = (dx, dy), b, n
            if n == 0:
                break
        assert choice is not None and box is not None
        for key in self._keys(box):
            self.boxes.setdefault(key, []).append(box)
        return choice


def _edge_label(sc: Scene, frame: Frame, k: int, c: Cubic, labels: list, edge_base: int = 0) -> None:
    x, y = bezier_point(c, 0.5)
    tx, ty = bezier_tangent(c, 0.5)
    n = math.hypot(tx, ty) or 1.0
    tx, ty = tx / n, ty / n
    a = frame.vertex_r * 0.9
    # a small arrowhead: the edge's stored direction, which the sign of a letter refers to
    tip = (x + tx * a, y + ty * a)
    left = (x - tx * a * 0.6 - ty * a * 0.7, y - ty * a * 0.6 + tx * a * 0.7)
    right = (x - tx * a * 0.6 + ty * a * 0.7, y - ty * a * 0.6 - tx * a * 0.7)
    sc.add(Curve([(tip, tip, left, left), (left, left, right, right), (right, right, tip, tip)],
                 EDGE, 0.0, "edge-arrow", fill=EDGE))
    off = frame.font * 0.9
    size = frame.font * 0.85
    labels.append(Text(x - ty * off, y + tx * off + size * 0.35, str(k + edge_base), size, "#1d4f91", "middle",
                       halo=True, cls="edge-label"))


def robot_items(frame: Frame, x: float, y: float, i: int, label: str | None, cls: str = "robot") -> list:
    """A robot: a coloured disc with a white rim, its number inside if given."""
    out: list = [Circle(x, y, frame.robot_r, robot_colour(i), "#ffffff", 1.8, cls,
                        f"robot {i + 1}")]
    if label is not None:
        size = frame.robot_r * 1.05
        out.append(Text(x, y + size * 0.36, label, size, "#ffffff", "middle", bold=True,
                        cls="robot-label"))
    return out


def config_indices(graph: Graph, config: Iterable) -> list[int]:
    """The vertex indices of a configuration, one robot a vertex.

    >>> from braidlang.families import star
    >>> config_indices(star(3), ["1", "v"])
    [0, 1]
    >>> config_indices(star(3), ["1", "1"])
    Traceback (most recent call last):
    ...
    ValueError: a configuration puts two robots at one vertex: [1, 1] (two robots at 1)
    """
    config = list(config)
    out = [graph.index(v) for v in config]
    if len(set(out)) != len(out):
        twice = next(graph.name(i) for k, i in enumerate(out) if i in out[:k])
        # as the language shows configurations, not as a Python list
        raise ValueError(f"a configuration puts two robots at one vertex: "
                         f"{configuration(graph.name(i) for i in out)} (two robots at {twice})")
    return out


def scene(graph: Graph, config: Sequence | None = None, *, ordered: bool | None = None,
          edge_labels: bool = False, vertex_labels: bool = True, subdivision_labels: bool = False,
          highlight_edges: Iterable[int] = (), title: str | None = None, width: float | None = None,
          height: float | None = None, edge_base: int = 0) -> Scene:
    """The scene :func:`draw` paints."""
    sc, frame = graph_scene(graph, edge_labels=edge_labels, vertex_labels=vertex_labels,
                            subdivision_labels=subdivision_labels, highlight_edges=highlight_edges,
                            title=title, width=width, height=height, edge_base=edge_base)
    if config is not None:
        idx = config_indices(graph, config)
        numbered = bool(ordered) if ordered is not None else False
        for r, v in enumerate(idx):
            x, y = frame.layout.pos[v]
            for it in robot_items(frame, x, y, r, str(r + 1) if numbered else None):
                sc.add(it)
    return sc


def draw(graph: Graph, path: str | Path | None = None, config: Sequence | None = None, *,
         edge_labels: bool = False, vertex_labels: bool = True, subdivision_labels: bool = False,
         ordered: bool | None = None, highlight_edges: Iterable[int] = (), title: str | None = None,
         width: float | None = None, height: float | None = None, scale: float = 1.0,
         edge_base: int = 0) -> str:
    """Draw ``graph`` (with robots at ``config`` if given) and return the SVG text;
    also write ``path`` when given, as SVG or PNG by its suffix.  Robots of an
    ordered configuration carry their numbers.  Edges are numbered from
    ``edge_base`` (the language's ``Draw`` passes 1, its numbering).

    >>> from braidlang.families import cycle
    >>> draw(cycle(3)).startswith('<svg')
    True
    >>> [">3</text>" in draw(cycle(3), edge_labels=True, vertex_labels=False, edge_base=b)
    ...  for b in (0, 1)]
    [False, True]
    """
    sc = scene(graph, config, ordered=ordered, edge_labels=edge_labels, vertex_labels=vertex_labels,
               subdivision_labels=subdivision_labels, highlight_edges=highlight_edges, title=title,
               width=width, height=height, edge_base=edge_base)
    svg = to_svg(sc)
    if path is not None:
        write(sc, path, svg, scale=scale)
    return svg


def write(sc: Scene, path: str | Path, svg: str | None = None, *, scale: float = 1.0) -> None:
    """Write a scene to ``path``: ``.svg`` as text, ``.png`` through Pillow."""
    p = Path(path)
    suf = p.suffix.lower()
    if suf == ".svg":
        p.write_text(svg if svg is not None else to_svg(sc), encoding="utf-8")
    elif suf == ".png":
        to_image(sc, scale=scale).save(p, format="PNG", optimize=True)
    else:
        raise ValueError(f"cannot write {str(path)!r}: use a .svg or .png file name")


# -------------------------------------------------------------------- SVG
def fmt(x: float) -> str:
    """A coordinate with one decimal, without a trailing ``.0``."""
    s = f"{x:.1f}"
    if s.endswith(".0"):
        s = s[:-2]
    return "0" if s == "-0" else s


def path_d(pieces: Sequence[Cubic]) -> str:
    out = []
    cur = None
    for c in pieces:
        if cur != c[0]:
            out.append(f"M{fmt(c[0][0])},{fmt(c[0][1])}")
        if is_straight(c):
            out.append(f"L{fmt(c[3][0])},{fmt(c[3][1])}")
        else:
            out.append("C" + " ".join(f"{fmt(p[0])},{fmt(p[1])}" for p in c[1:]))
        cur = c[3]
    return "".join(out)


_NOT_XML = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff\ud800-\udfff]")


def escape(text: str) -> str:
    """Text for an SVG element: ``&``, ``<``, ``>`` escaped, and characters
    XML 1.0 forbids (control characters a vertex name may hold) shown as
    U+FFFD, so the file stays well-formed.

    >>> escape('a<b & "c"\x01')
    'a&lt;b &amp; "c"\ufffd'
    """
    return _NOT_XML.sub("\ufffd", _escape(str(text)))


STYLE = ("text{font-family:'DejaVu Sans',Verdana,Arial,sans-serif}"
         ".halo{paint-order:stroke;stroke:#ffffff;stroke-width:3px;stroke-linejoin:round}"
         "path{stroke-linecap:round;stroke-linejoin:round}")


def item_svg(it) -> str:
    """One scene item as SVG."""
    if isinstance(it, Circle):
        a = f'<circle class="{it.cls}" cx="{fmt(it.cx)}" cy="{fmt(it.cy)}" r="{fmt(it.r)}" fill="{it.fill}"'
        if it.stroke:
            a += f' stroke="{it.stroke}" stroke-width="{fmt(it.width)}"'
        if it.opacity != 1:
            a += f' opacity="{it.opacity:g}"'
        if it.title:
            return a + f"><title>{escape(it.title)}</title></circle>"
        return a + "/>"
    if isinstance(it, Curve):
        a = f'<path class="{it.cls}"'
        if it.id:  # not an id: several pictures share one page in Jupyter
            a += f' data-edge="{it.id}"'
        a += f' d="{path_d(it.pieces)}"'
        if it.fill:
            a += f' fill="{it.fill}" stroke="none"'
        else:
            a += f' fill="none" stroke="{it.stroke}" stroke-width="{fmt(it.width)}"'
        if it.opacity != 1:
            a += f' opacity="{it.opacity:g}"'
        if it.title:
            return a + f"><title>{escape(it.title)}</title></path>"
        return a + "/>"
    if isinstance(it, Text):
        cls = it.cls + (" halo" if it.halo else "")
        a = (f'<text class="{cls}" x="{fmt(it.x)}" y="{fmt(it.y)}" font-size="{fmt(it.size)}" '
             f'fill="{it.fill}"')
        if it.anchor != "start":
            a += f' text-anchor="{it.anchor}"'
        if it.bold:
            a += ' font-weight="bold"'
        return a + f">{escape(it.text)}</text>"
    if isinstance(it, Raw):
        return it.svg
    raise TypeError(f"unknown scene item {it!r}")


@dataclass
class Raw:
    """SVG text put into the output as it is (animations); ignored by Pillow."""
    svg: str


def to_svg(sc: Scene, *, inner: bool = False) -> str:
    """The SVG document of a scene (``inner``: only the elements, for nesting)."""
    body = "\n".join(item_svg(it) for it in sc.items)
    if inner:
        return body
    w, h = fmt(sc.width), fmt(sc.height)
    head = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" '
            f'viewBox="0 0 {w} {h}">')
    title = f"<title>{escape(sc.title)}</title>\n" if sc.title else ""
    return (f"{head}\n{title}<style>{STYLE}</style>\n"
            f'<rect width="100%" height="100%" fill="#ffffff"/>\n{body}\n</svg>\n')


def unique_prefix(*parts: object) -> str:
    """A short id prefix derived from the content, so that several pictures in
    one HTML page (Jupyter) do not share ids, while output stays deterministic."""
    return "b" + hashlib.sha1(repr(parts).encode()).hexdigest()[:6]


# --------------------------------------------------------------- Pillow
def _pil():
    try:
        from PIL import Image, ImageDraw, ImageFont
    except ImportError:  # pragma: no cover - depends on the machine
        raise ImportError("PNG and GIF output need Pillow: pip install pillow "
                          "(or pip install 'braidlang[draw]')") from None
    return Image, ImageDraw, ImageFont


_FONTS: dict = {}


def _font(size: float, bold: bool):
    _, _, ImageFont = _pil()
    key = (round(size), bold)
    if key not in _FONTS:
        f = None
        for name in (["DejaVuSans-Bold.ttf"] if bold else []) + ["DejaVuSans.ttf"]:
            try:
                f = ImageFont.truetype(name, key[0])
                break
            except OSError:
                continue
        if f is None:
            try:
                f = ImageFont.load_default(size=key[0])
            except TypeError:  # Pillow < 10.1 has only the bitmap font
                f = ImageFont.load_default()
        _FONTS[key] = f
    return _FONTS[key]


def _rgb(c: str) -> tuple[int, int, int]:
    c = c.lstrip("#")
    return (int(c[0:2], 16), int(c[2:4], 16), int(c[4:6], 16))


def _mix(c: str, opacity: float, bg=(255, 255, 255)) -> tuple[int, int, int]:
    r = _rgb(c)
    return tuple(round(opacity * a + (1 - opacity) * b) for a, b in zip(r, bg))  # type: ignore[return-value]


def _polyline(pieces: Sequence[Cubic], s: float) -> list[tuple[float, float]]:
    pts: list[tuple[float, float]] = []
    for c in pieces:
        if is_straight(c):
            seg = [c[0], c[3]]
        else:
            L = sum(math.dist(c[i], c[i + 1]) for i in range(3)) * s
            n = max(8, min(200, int(L / 3)))
            seg = [bezier_point(c, t / n) for t in range(n + 1)]
        if pts and pts[-1] == (seg[0][0] * s, seg[0][1] * s):
            seg = seg[1:]
        pts.extend((x * s, y * s) for x, y in seg)
    return pts


def paint(img, items: Iterable, s: float, origin: tuple[float, float] = (0.0, 0.0)) -> None:
    """Paint scene items onto a Pillow RGB(A) image at scale s; scene point
    ``origin`` goes to the image's corner (for painting a patch)."""
    _, ImageDraw, _ = _pil()
    d = ImageDraw.Draw(img)
    ox, oy = origin
    for it in items:
        if isinstance(it, Circle):
            r = it.r * s
            cx, cy = (it.cx - ox) * s, (it.cy - oy) * s
            d.ellipse((cx - r, cy - r, cx + r, cy + r), fill=_mix(it.fill, it.opacity),
                      outline=_mix(it.stroke, it.opacity) if it.stroke else None,
                      width=max(1, round(it.width * s)) if it.stroke else 0)
        elif isinstance(it, Curve):
            pts = [(x - ox * s, y - oy * s) for x, y in _polyline(it.pieces, s)]
            if it.fill:
                d.polygon(pts, fill=_mix(it.fill, it.opacity))
            elif len(pts) >= 2:
                w = max(1, round(it.width * s))
                col = _mix(it.stroke, it.opacity)
                d.line(pts, fill=col, width=w, joint="curve")
                rr = w / 2  # round caps, as in the SVG
                for x, y in (pts[0], pts[-1]):
                    d.ellipse((x - rr, y - rr, x + rr, y + rr), fill=col)
        elif isinstance(it, Text):
            f = _font(it.size * s, it.bold)
            anchor = {"start": "ls", "middle": "ms", "end": "rs"}[it.anchor]
            kw = {"stroke_width": max(1, round(1.5 * s)), "stroke_fill": (255, 255, 255)} if it.halo else {}
            d.text(((it.x - ox) * s, (it.y - oy) * s), it.text, fill=_rgb(it.fill), font=f,
                   anchor=anchor, **kw)


MAX_PIXELS = 50_000_000  # a PNG/GIF frame larger than this (about 7000 x 7000) is refused
_PAINT_PIXELS = 60_000_000  # the supersampled canvas is kept below this (memory)


def check_pixels(width: float, height: float, scale: float = 1.0) -> tuple[int, int]:
    """The pixel size of a raster picture of a ``width`` x ``height`` scene at
    ``scale``; a ValueError that says so instead of running out of memory when
    it is absurdly large.

    >>> check_pixels(300, 200, 2.0)
    (600, 400)
    >>> check_pixels(100000, 100000)
    Traceback (most recent call last):
    ...
    ValueError: the picture would be 100000 x 100000 pixels, more than 50 million: give a smaller width, height or scale
    """
    if not scale > 0 or not math.isfinite(scale):
        raise ValueError(f"the scale must be a positive number, not {scale!r}")
    w, h = max(1, round(width * scale)), max(1, round(height * scale))
    if w * h > MAX_PIXELS:
        raise ValueError(f"the picture would be {w} x {h} pixels, more than {MAX_PIXELS // 10**6} "
                         f"million: give a smaller width, height or scale")
    return w, h


def supersampling(w: int, h: int, wanted: int = 3) -> int:
    """The supersampling factor for a ``w`` x ``h`` raster: ``wanted``, less for
    big pictures so that the canvas painted on stays within memory."""
    f = max(1, wanted)
    while f > 1 and w * h * f * f > _PAINT_PIXELS:
        f -= 1
    return f


def to_image(sc: Scene, *, scale: float = 1.0, supersample: int = 3):
    """The scene as a Pillow RGB image (painted large, then shrunk, for smooth edges)."""
    Image, _, _ = _pil()
    supersample = supersampling(*check_pixels(sc.width, sc.height, scale), supersample)
    s = scale * supersample
    img = Image.new("RGB", (max(1, round(sc.width * s)), max(1, round(sc.height * s))), (255, 255, 255))
    paint(img, sc.items, s)
    if supersample > 1:
        img = img.resize((max(1, round(sc.width * scale)), max(1, round(sc.height * scale))),
                         Image.LANCZOS)
    return img


# ---------------------------------------------------------- Jupyter hooks
def graph_repr_svg(graph: Graph) -> str | None:
    """``Graph._repr_svg_``: the drawing, for graphs small enough to read."""
    if graph.num_vertices > 400:
        return None
    return draw(graph, edge_labels=graph.num_edges <= 40)


def config_repr_svg(graph: Graph, config: Sequence, ordered: bool = False) -> str:
    """The drawing of a configuration (for a configuration value's ``_repr_svg_``)."""
    return draw(graph, config=config, ordered=ordered)


def install_repr_hooks() -> None:
    """Give ``Graph``, ``Motion``, ``Presentation`` and ``Word`` their picture and
    LaTeX methods (``draw``, ``animate``, ``_repr_svg_``, ``_repr_latex_``) where
    the classes do not define them yet; for Jupyter.  Idempotent.

    >>> install_repr_hooks()
    >>> from braidlang.families import triod
    >>> triod()._repr_svg_().startswith("<svg")
    True
    """
    from . import animate as A, latex as X
    from .motion import Motion
    from .presentation import Presentation
    from .words import Word

    def put(cls, name, fn):
        if name not in cls.__dict__:
            setattr(cls, name, fn)

    put(Graph, "draw", lambda self, path=None, config=None, **kw: draw(self, path, config, **kw))
    put(Graph, "_repr_svg_", lambda self: graph_repr_svg(self))
    put(Motion, "animate", lambda self, path=None, **kw: A.animate(self, path, **kw))
    put(Motion, "draw", lambda self, path=None, **kw: A.trace(self, path, **kw))
    put(Motion, "strip", lambda self, path=None, **kw: A.strip(self, path, **kw))
    put(Motion, "_repr_svg_", lambda self: A.motion_repr_svg(self))
    put(Presentation, "draw", lambda self, path=None, **kw: A.generator_sheet(self, path, **kw))
    put(Presentation, "_repr_latex_", lambda self: X.presentation_repr_latex(self))
    put(Word, "_repr_latex_", lambda self: X.word_repr_latex(self))

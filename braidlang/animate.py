"""Motions as pictures: self-contained animated SVG (SMIL, no script), GIF
through Pillow, static traces, and a sheet with one picture per generator.

The SVG stays small for long motions: each robot is one group moved by one
``<animateTransform>`` whose ``values``/``keyTimes`` lists hold only the
moments the robot starts and stops moving (and a few points along curved
edges); its highlight ring, each edge's highlight and each digit of the step
counter are one discrete ``<animate>`` each.  So the size grows with the
number of steps, not with steps x robots.  Each step takes ``1 / fps``
seconds: the robot moves for three quarters of it and rests for the rest.

>>> from braidlang.families import triod
>>> from braidlang.motion import Motion
>>> m = Motion(triod(), ["1", "2"], [1, 3, -2, -1, -3, 2])   # a swap of two robots
>>> svg = animate(m)
>>> svg.count('class="robot"'), svg.count("<animateTransform")   # robots + the counter's digit
(2, 3)
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Iterable, Iterator, Sequence
from xml.sax.saxutils import escape

from .draw import (HIGHLIGHT, INK, Circle, Curve, Frame, Raw, Scene, Text, _pil, check_pixels, fmt, frame_for,
                   graph_scene, item_svg, paint, path_d, place, robot_colour, robot_items, supersampling,
                   to_svg, unique_prefix, wrap_words, write)
from .english import counted, renumber_edges
from .layout import Cubic, bezier_point, is_straight, layout
from .motion import Motion
from .progress import progress

TICKS = 20      # time resolution: ticks per step
MOVE = 15       # ticks of a step during which the robot moves
SAMPLES = 8     # points per curved edge (arcs of multiple edges, loops)


@dataclass
class Track:
    """What happens in a motion, step by step: which robot (by its place in the
    start configuration) moves, from where to where, along which curve."""
    robot: list[int]
    edge: list[int]
    curve: list[Cubic]  # oriented in the direction of the move
    start: list[int]    # vertex index of robot r at the start


def track(m: Motion, frame: Frame) -> Track:
    ends = m.graph.ends
    start = list(m.start_idx)
    where = {v: r for r, v in enumerate(start)}
    robots, edges, curves = [], [], []
    for x in m.word:
        k = abs(x) - 1
        u, v = ends[k]
        c = frame.layout.curves[k]
        if x < 0:
            u, v = v, u
            c = (c[3], c[2], c[1], c[0])
        r = where.pop(u)
        where[v] = r
        robots.append(r)
        edges.append(k)
        curves.append(c)
    return Track(robots, edges, curves, start)


def _numbered(m: Motion, numbers: bool | None) -> bool:
    return m.ordered or m.robots > 10 if numbers is None else numbers


def _hold_ticks(hold: float) -> int:
    return max(0, round(hold * TICKS))


# ------------------------------------------------------------------ SVG
def animate(motion: Motion, path: str | Path | None = None, *, fps: float = 2.0,
            hold: float = 1.0, frames_per_step: int | None = None, edge_labels: bool = False,
            vertex_labels: bool = True, numbers: bool | None = None, title: str | None = None,
            width: float | None = None, height: float | None = None, scale: float = 1.0,
            id_prefix: str | None = None, edge_base: int = 0) -> str:
    """The motion as a self-contained animated SVG, returned as text; ``path``
    (``.svg`` or ``.gif``) is written too.  ``fps`` is steps per second;
    ``hold`` the pause, in steps, at the start and at the end; the GIF has
    ``1 + len(motion) * frames_per_step`` frames (default: 4 a step, fewer for
    motions over 100 steps).  Robots keep their colours
    (numbered when ordered or more than 10); the moving robot gets a ring and
    its edge a glow; a counter shows the step.  Edge labels and tooltips
    number edges from ``edge_base`` (1 in the language).

    >>> from braidlang.families import cycle
    >>> animate(Motion(cycle(4), ["1"], [1, 2, 3, 4]), fps=4).count("keyTimes") >= 2
    True
    """
    sc, frame = motion_scene(motion, edge_labels=edge_labels, vertex_labels=vertex_labels,
                             numbers=numbers, title=title, width=width, height=height, fps=fps,
                             hold=hold, id_prefix=id_prefix, edge_base=edge_base)
    svg = to_svg(sc)
    if path is not None:
        p = Path(path)
        if p.suffix.lower() == ".gif":
            gif(motion, p, fps=fps, hold=hold, frames_per_step=frames_per_step,
                edge_labels=edge_labels, vertex_labels=vertex_labels, numbers=numbers, title=title,
                width=width, height=height, scale=scale, edge_base=edge_base)
        elif p.suffix.lower() == ".svg":
            p.write_text(svg, encoding="utf-8")
        else:
            raise ValueError(f"cannot write {str(path)!r}: use a .svg or .gif file name")
    return svg


def _counter_box(frame: Frame, n: int) -> tuple[float, float, float, float]:
    """(x of the first digit centre, baseline y, digit pitch, font size)."""
    size = 13.0
    pitch = size * 0.64
    return 12 + size * 2.6, frame.height - 10, pitch, size


def motion_scene(motion: Motion, *, edge_labels: bool = False, vertex_labels: bool = True,
                 numbers: bool | None = None, title: str | None = None, width: float | None = None,
                 height: float | None = None, fps: float = 2.0, hold: float = 1.0,
                 id_prefix: str | None = None, edge_base: int = 0) -> tuple[Scene, Frame]:
    """The animated scene: the graph, then SMIL-animated highlights, robots and counter."""
    if fps <= 0:
        raise ValueError("fps (steps per second) must be positive")
    g = motion.graph
    frame = frame_for(g, title=title, width=width, height=height, extra_bottom=24)
    n = len(motion)
    pre = id_prefix or unique_prefix(g.vertices, g.edges, motion.start_idx, motion.word)
    tr = track(motion, frame)
    h0 = _hold_ticks(hold)
    total = max(1, 2 * h0 + n * TICKS)
    dur = f"{total / TICKS / fps:.6g}s"
    digits = max(3, len(str(total)) + 1)
    kt = lambda t: _kt(t, total, digits)  # noqa: E731
    common = f'dur="{dur}" repeatCount="indefinite"'
    base, _ = graph_scene(g, frame=frame, edge_labels=edge_labels, vertex_labels=vertex_labels,
                          title=title, edge_base=edge_base)
    sc = Scene(frame.width, frame.height, title=title or f"motion of {counted(motion.robots, 'robot')} in {counted(n, 'step')}")
    # highlights under the edges: one discrete opacity animation per used edge
    per_edge: dict[int, list[int]] = {}
    for s, k in enumerate(tr.edge):
        per_edge.setdefault(k, []).append(s)
    for k in sorted(per_edge):
        vals, times = _discrete_intervals(per_edge[k], h0)
        sc.add(Raw(f'<path class="edge-highlight" d="{path_d([frame.layout.curves[k]])}" fill="none" '
                   f'stroke="{HIGHLIGHT}" stroke-width="{fmt(3 * frame.vertex_r)}" opacity="0">'
                   f'<animate attributeName="opacity" calcMode="discrete" values="{vals}" '
                   f'keyTimes="{";".join(kt(t) for t in times)}" {common}/></path>'))
    sc.items.extend(base.items)
    numbered = _numbered(motion, numbers)
    # robots: one translate animation, one ring animation each
    keys: list[list[tuple[int, float, float]]] = []
    for r, v in enumerate(tr.start):
        x, y = frame.layout.pos[v]
        keys.append([(0, x, y)])  # whole pixels in the values: half a pixel is invisible
    moves: dict[int, list[int]] = {}
    for s, (r, c) in enumerate(zip(tr.robot, tr.curve)):
        t0 = h0 + s * TICKS
        ks = keys[r]
        if ks[-1][0] < t0:
            ks.append((t0, c[0][0], c[0][1]))
        if not is_straight(c):
            for j in range(1, SAMPLES):
                x, y = bezier_point(c, j / SAMPLES)
                ks.append((t0 + MOVE * j / SAMPLES, x, y))
        ks.append((t0 + MOVE, c[3][0], c[3][1]))
        moves.setdefault(r, []).append(s)
    for r, ks in enumerate(keys):
        if ks[-1][0] < total:
            ks.append((total, ks[-1][1], ks[-1][2]))
        x0, y0 = ks[0][1], ks[0][2]
        items = robot_items(frame, 0, 0, r, str(r + 1) if numbered else None, "robot-disc")
        ring = ""
        if r in moves:
            vals, times = _discrete_intervals(moves[r], h0)
            ring = (f'<circle class="robot-ring" r="{fmt(frame.robot_r + 3)}" fill="none" '
                    f'stroke="{HIGHLIGHT}" stroke-width="3.5" opacity="0">'
                    f'<animate attributeName="opacity" calcMode="discrete" values="{vals}" '
                    f'keyTimes="{";".join(kt(t) for t in times)}" {common}/></circle>')
        anim = ""
        if len(ks) > 2 or ks[0][1:] != ks[-1][1:]:
            anim = (f'<animateTransform attributeName="transform" type="translate" '
                    f'values="{";".join(f"{x:.0f},{y:.0f}" for _, x, y in ks)}" '
                    f'keyTimes="{";".join(kt(t) for t, _, _ in ks)}" {common}/>')
        sc.add(Raw(f'<g class="robot" data-robot="{r + 1}" transform="translate({fmt(x0)},{fmt(y0)})">'
                   + ring + "".join(item_svg(it) for it in items) + anim + "</g>"))
    sc.add(Raw(_counter_svg(frame, n, h0, total, pre, kt, common)))
    return sc, frame


def _kt(t: float, total: int, digits: int) -> str:
    s = f"{t / total:.{digits}f}".rstrip("0").rstrip(".")
    return s or "0"


def _discrete_intervals(steps: list[int], h0: int) -> tuple[str, list[int]]:
    """values/keyTimes (in ticks) of an on/off discrete animation that is on
    during the given steps (consecutive steps merged into one interval)."""
    iv: list[list[int]] = []
    for s in steps:
        a, b = h0 + s * TICKS, h0 + (s + 1) * TICKS
        if iv and iv[-1][1] == a:
            iv[-1][1] = b
        else:
            iv.append([a, b])
    vals: list[str] = []
    times: list[int] = []
    for a, b in iv:
        if a == 0:
            vals, times = ["1"], [0]
        else:
            if not times:
                vals, times = ["0"], [0]
            vals.append("1")
            times.append(a)
        vals.append("0")
        times.append(b)
    if not times:
        vals, times = ["0"], [0]
    return ";".join(vals), times


def _counter_svg(frame: Frame, n: int, h0: int, total: int, pre: str, kt, common: str) -> str:
    """``step  k / n``: each digit a column of glyphs 0-9 (and a blank) seen
    through a one-glyph window and moved by one discrete translation, since SMIL
    cannot change text."""
    x, y, pitch, size = _counter_box(frame, n)
    D = len(str(n))
    row = size * 1.4
    parts = [f'<g class="step-counter" data-steps="{n}">',
             f'<text x="{fmt(x - pitch)}" y="{fmt(y)}" font-size="{fmt(size)}" fill="{INK}" '
             f'text-anchor="end">step</text>',
             f'<text x="{fmt(x + (D - 0.5) * pitch + 4)}" y="{fmt(y)}" font-size="{fmt(size)}" '
             f'fill="{INK}">/ {n}</text>',
             f'<clipPath id="{pre}-cw"><rect x="{fmt(x - pitch)}" y="{fmt(y - size * 1.05)}" '
             f'width="{fmt((D + 1) * pitch)}" height="{fmt(row)}"/></clipPath>',
             f'<g clip-path="url(#{pre}-cw)">']
    # the counter shows 0 during the opening pause, s + 1 during step s
    changes = [(0, 0)] + [(h0 + s * TICKS, s + 1) for s in range(n)]
    for p in range(D):
        cx = x + p * pitch
        glyphs = "".join(f'<tspan x="{fmt(cx)}" y="{fmt(y + d * row)}">{d}</tspan>' for d in range(10))
        vals, times = [], []
        for t, c in changes:
            ch = str(c).rjust(D)[p]
            r = 10 if ch == " " else int(ch)
            if vals and vals[-1] == r:
                continue
            if times and times[-1] == t:
                vals[-1] = r
                continue
            vals.append(r)
            times.append(t)
        first = vals[0]
        anim = ""
        if len(vals) > 1:
            anim = (f'<animateTransform attributeName="transform" type="translate" calcMode="discrete" '
                    f'values="{";".join(f"0,{fmt(-v * row)}" for v in vals)}" '
                    f'keyTimes="{";".join(kt(t) for t in times)}" {common}/>')
        parts.append(f'<g class="digit" transform="translate(0,{fmt(-first * row)})">'
                     f'<text font-size="{fmt(size)}" fill="{INK}" text-anchor="middle">{glyphs}</text>'
                     f'{anim}</g>')
    parts.append("</g></g>")
    return "".join(parts)


# ------------------------------------------------------------------ GIF
def iter_frames(motion: Motion, *, frames_per_step: int = 4, edge_labels: bool = False,
                vertex_labels: bool = True, numbers: bool | None = None, title: str | None = None,
                width: float | None = None, height: float | None = None, scale: float = 1.0,
                supersample: int = 3, edge_base: int = 0) -> Iterator:
    """Pillow RGB images, one at a time: the start, then ``frames_per_step``
    frames per step (a GIF of thousands of frames need not hold them all).

    The graph is painted once (large, then shrunk: smooth lines); each edge's
    glow is a patch painted once; robots are pre-shrunk sprites pasted with
    their alpha, so a frame costs a copy and a few pastes."""
    Image, ImageDraw, _ = _pil()
    if frames_per_step < 1:
        raise ValueError("frames_per_step must be at least 1")
    g = motion.graph
    frame = frame_for(g, title=title, width=width, height=height, extra_bottom=24)
    tr = track(motion, frame)
    base, _ = graph_scene(g, frame=frame, edge_labels=edge_labels, vertex_labels=vertex_labels,
                          title=title, edge_base=edge_base)
    numbered = _numbered(motion, numbers)
    n = len(motion)
    W, H = check_pixels(frame.width, frame.height, scale)  # an absurd size: an error, not an OOM
    supersample = supersampling(W, H, supersample)
    S = scale * supersample

    def render(items, box, mode="RGB"):
        """items painted over the scene box, as an image at the final scale."""
        px0, py0 = max(0, math.floor(box[0] * scale)), max(0, math.floor(box[1] * scale))
        px1, py1 = min(W, math.ceil(box[2] * scale)), min(H, math.ceil(box[3] * scale))
        w, h = max(1, px1 - px0), max(1, py1 - py0)
        bg = (255, 255, 255) if mode == "RGB" else (0, 0, 0, 0)
        im = Image.new(mode, (w * supersample, h * supersample), bg)
        paint(im, items, S, (px0 / scale, py0 / scale))
        if mode == "RGBA":  # shrink with premultiplied alpha: no dark fringes
            return im.convert("RGBa").resize((w, h), Image.LANCZOS).convert("RGBA"), (px0, py0)
        return im.resize((w, h), Image.LANCZOS), (px0, py0)

    plain, _ = render(base.items, (0, 0, frame.width, frame.height))
    patches: dict[int, tuple] = {}

    def patch(k: int):
        if k not in patches:
            c = frame.layout.curves[k]
            pts = [bezier_point(c, t / 16) for t in range(17)]
            pad = 3 * frame.vertex_r + frame.robot_r + 4
            box = (min(p[0] for p in pts) - pad, min(p[1] for p in pts) - pad,
                   max(p[0] for p in pts) + pad, max(p[1] for p in pts) + pad)
            glow = Curve([c], HIGHLIGHT, 3 * frame.vertex_r, "edge-highlight", 0.85)
            near = [it for it in base.items if _meets(_item_box(it), box)]  # text is slow to paint
            patches[k] = render([glow] + near, box)
        return patches[k]

    half = frame.robot_r + 6
    sprites: dict[tuple[int, bool], tuple] = {}

    def sprite(r: int, ring: bool):
        if (r, ring) not in sprites:
            items: list = []
            if ring:
                items.append(Circle(half, half, frame.robot_r + 3, "#ffffff", HIGHLIGHT, 3.5, "robot-ring"))
            items += robot_items(frame, half, half, r, str(r + 1) if numbered else None)
            im, _ = render(items, (0, 0, 2 * half, 2 * half), "RGBA")
            sprites[(r, ring)] = (im, round(half * scale))
        return sprites[(r, ring)]

    x, y, pitch, size = _counter_box(frame, n)
    font = _font_for(size * scale)
    pos = [frame.layout.pos[v] for v in tr.start]

    def shot(step: int, moving: int | None, counter: int):
        im = plain.copy()
        if step >= 0:
            p, at = patch(tr.edge[step])
            im.paste(p, at)
        for r, (px, py) in enumerate(pos):
            sp, c = sprite(r, r == moving)
            im.paste(sp, (round(px * scale) - c, round(py * scale) - c), sp)
        ImageDraw.Draw(im).text(((x - pitch) * scale, y * scale), f"step {counter} / {n}",
                                fill=(34, 34, 34), font=font, anchor="ls")
        return im

    yield shot(-1, None, 0)
    with progress("GIF frames", total=1 + n * frames_per_step) as bar:  # stderr, terminals only
        for st in range(n):
            r, c = tr.robot[st], tr.curve[st]
            for j in range(1, frames_per_step + 1):
                pos[r] = bezier_point(c, j / frames_per_step)
                yield shot(st, r, st + 1)
                bar.advance()
            pos[r] = c[3]


def frames(motion: Motion, **kw) -> list:
    """Pillow RGB images: the start, then ``frames_per_step`` frames per step
    (the keywords of :func:`iter_frames`)."""
    return list(iter_frames(motion, **kw))


def _item_box(it) -> tuple[float, float, float, float]:
    """A box around a scene item (generous for text)."""
    if isinstance(it, Circle):
        r = it.r + it.width
        return (it.cx - r, it.cy - r, it.cx + r, it.cy + r)
    if isinstance(it, Curve):
        xs = [p[0] for c in it.pieces for p in c]
        ys = [p[1] for c in it.pieces for p in c]
        w = it.width
        return (min(xs) - w, min(ys) - w, max(xs) + w, max(ys) + w)
    if isinstance(it, Text):
        w = 0.7 * it.size * len(it.text) + 4
        return (it.x - w, it.y - 1.3 * it.size, it.x + w, it.y + 0.5 * it.size)
    return (-math.inf, -math.inf, math.inf, math.inf)


def _meets(a, b) -> bool:
    return a[0] <= b[2] and b[0] <= a[2] and a[1] <= b[3] and b[1] <= a[3]


def _font_for(size: float):
    from .draw import _font
    return _font(size, False)


def default_frames_per_step(steps: int) -> int:
    """4 in-between frames for short motions, fewer for long ones (file size)."""
    return 4 if steps <= 100 else 2 if steps <= 300 else 1


def _with_white(pal) -> int:
    """Add pure white to a median-cut palette of at most 254 colours and return
    its index.  The cut averages white with the pale antialiased pixels around
    lines, so the GIF's background came out (252, 252, 252): a grey box on a
    white slide.  Pillow's colour cache may still send white elsewhere, so the
    caller puts white pixels on this index itself."""
    colours = pal.getpalette()
    k = min(len(colours) // 3, 254)  # a padded palette: the cut used at most 254 entries
    pal.putpalette(colours[:3 * k] + [255, 255, 255])
    return k


def gif(motion: Motion, path: str | Path, *, fps: float = 2.0, hold: float = 1.0,
        frames_per_step: int | None = None, **kw) -> int:
    """Write the motion as an animated GIF; returns the number of frames
    (``1 + len(motion) * frames_per_step``; by default
    :func:`default_frames_per_step`).  All frames share one palette, and pixels
    that did not change are transparent, so long motions stay small."""
    Image, _, _ = _pil()
    if frames_per_step is None:
        frames_per_step = default_frames_per_step(len(motion))
    import numpy as np
    count = 1 + len(motion) * frames_per_step
    # frames are made, quantised and thinned one at a time: a GIF of a thousand
    # steps held every RGB frame at once (3 GB measured for 1000 steps)
    it = iter_frames(motion, frames_per_step=frames_per_step, **kw)
    first = next(it)
    second = next(it, None)
    ms = max(20, round(1000 / (fps * frames_per_step)))  # browsers slow down GIF frames < 20 ms
    hold_ms = max(ms, round(1000 * hold / fps))
    durations = [ms] * count
    durations[0] = hold_ms
    durations[-1] = durations[-1] + hold_ms if count > 1 else hold_ms
    # the palette: from the first frame next to a frame with a glow and a ring
    ref = Image.new("RGB", (first.width * 2, first.height), (255, 255, 255))
    ref.paste(first, (0, 0))
    ref.paste(second if second is not None else first, (first.width, 0))
    pal = ref.quantize(colors=254, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    white = _with_white(pal)

    def quantised(im):
        q = np.asarray(im.quantize(palette=pal, dither=Image.Dither.NONE))
        a = np.asarray(im)
        return np.where((a[..., 0] & a[..., 1] & a[..., 2]) == 255, white, q).astype(np.uint8)

    # pixels equal to the previous frame become transparent (index 255, unused by
    # the palette of at most 255 colours): long runs of one index, which LZW stores in little
    palette = pal.getpalette()
    prev = quantised(first)
    p0 = Image.fromarray(prev, "P")
    p0.putpalette(palette)

    out = []
    for im in itertools.chain([second] if second is not None else [], it):
        cur = quantised(im)
        d = np.where(cur == prev, 255, cur).astype(np.uint8)
        q = Image.fromarray(d, "P")
        q.putpalette(palette)
        out.append(q)
        prev = cur
    assert len(out) + 1 == count
    # optimize=False keeps the palette as it is; disposal 1 leaves each frame in place
    p0.save(Path(path), format="GIF", save_all=True, append_images=out, duration=durations,
            loop=0, optimize=False, disposal=1, transparency=255)
    return count


# ------------------------------------------------------------ traces
def trace_scene(motion: Motion, *, edge_labels: bool = False, vertex_labels: bool = True,
                numbers: bool | None = None, title: str | None = None, width: float | None = None,
                height: float | None = None, frame: Frame | None = None,
                edge_base: int = 0) -> tuple[Scene, Frame]:
    """A still picture of a whole motion: each robot at its start, every edge it
    uses drawn beside the graph's edge in the robot's colour."""
    g = motion.graph
    if frame is None:
        frame = frame_for(g, title=title, width=width, height=height)
    tr = track(motion, frame)
    base, _ = graph_scene(g, frame=frame, edge_labels=edge_labels, vertex_labels=vertex_labels,
                          title=title, edge_base=edge_base)
    sc = Scene(frame.width, frame.height, title=title)
    used: dict[tuple[int, int], None] = {}
    for r, k in zip(tr.robot, tr.edge):
        used.setdefault((r, k), None)
    by_edge: dict[int, list[int]] = {}
    for r, k in used:
        by_edge.setdefault(k, []).append(r)
    w = max(2.5, frame.vertex_r * 0.9)
    for k in sorted(by_edge):
        rs = by_edge[k]
        c = frame.layout.curves[k]
        for t, r in enumerate(rs):
            off = (t - (len(rs) - 1) / 2) * w * 1.1
            sc.add(Curve([_offset(c, off)], robot_colour(r), w, "trace", 0.8))
    sc.items.extend(base.items)
    numbered = _numbered(motion, numbers)
    for r, v in enumerate(tr.start):
        x, y = frame.layout.pos[v]
        sc.items.extend(robot_items(frame, x, y, r, str(r + 1) if numbered else None))
    return sc, frame


def _offset(c: Cubic, d: float) -> Cubic:
    """c shifted sideways by d (control points moved along the chord's normal)."""
    if d == 0:
        return c
    dx, dy = c[3][0] - c[0][0], c[3][1] - c[0][1]
    L = math.hypot(dx, dy)
    if L == 0:  # a loop: shrink or grow it about its vertex instead
        f = 1 + d / 40
        p = c[0]
        return (p, (p[0] + f * (c[1][0] - p[0]), p[1] + f * (c[1][1] - p[1])),
                (p[0] + f * (c[2][0] - p[0]), p[1] + f * (c[2][1] - p[1])), p)
    nx_, ny_ = -dy / L * d, dx / L * d
    return tuple((x + nx_, y + ny_) for x, y in c)  # type: ignore[return-value]


def trace(motion: Motion, path: str | Path | None = None, **kw) -> str:
    """The still picture of :func:`trace_scene` as SVG text (``path``: .svg/.png)."""
    sc, _ = trace_scene(motion, **kw)
    svg = to_svg(sc)
    if path is not None:
        write(sc, path, svg)
    return svg


def strip_scene(motion: Motion, *, panels: int | None = None, panel: float = 170.0,
                numbers: bool | None = None) -> tuple[Scene, list[tuple[float, Scene]]]:
    """A row of still pictures: the start and the configurations after evenly
    spaced steps (every step when there are at most ``panels``, default 7),
    each with the edge just used glowing.  For print, where nothing moves.
    Returns the whole strip and its panels with their x offsets."""
    n = len(motion)
    k = min(n, panels if panels is not None else 7)
    shots = [0] + sorted({round(j * n / k) for j in range(1, k + 1)} - {0}) if k else [0]
    want = set(shots)
    g = motion.graph
    frame = frame_for(g, width=panel, height=panel)
    tr = track(motion, frame)
    numbered = _numbered(motion, numbers)
    pos = list(tr.start)
    where = {v: r for r, v in enumerate(pos)}
    at = {0: list(pos)}
    for st, x in enumerate(motion.word):
        u, v = g.ends[abs(x) - 1]
        if x < 0:
            u, v = v, u
        r = where.pop(u)
        where[v] = r
        pos[r] = v
        if st + 1 in want:
            at[st + 1] = list(pos)
    out = Scene(panel * len(shots), panel + 18, title=f"motion in {n} steps")
    cells: list[tuple[float, Scene]] = []
    for p, st in enumerate(shots):
        lit = [tr.edge[st - 1]] if st > 0 else []
        sc, _ = graph_scene(g, frame=frame, highlight_edges=lit, vertex_labels=p == 0)
        for r, v in enumerate(at[st]):
            x, y = frame.layout.pos[v]
            sc.items.extend(robot_items(frame, x, y, r, str(r + 1) if numbered else None))
        cells.append((p * panel, sc))
        out.add(Raw(f'<svg class="panel" data-step="{st}" x="{fmt(p * panel)}" y="0" '
                    f'width="{fmt(panel)}" height="{fmt(panel)}">' + to_svg(sc, inner=True) + "</svg>"))
        out.add(Text(p * panel + panel / 2, panel + 12, "start" if st == 0 else f"after step {st}",
                     10, "#444444", "middle"))
    return out, cells


def strip(motion: Motion, path: str | Path | None = None, **kw) -> str:
    """:func:`strip_scene` as SVG text; ``path`` may be ``.svg`` or ``.png``.

    >>> from braidlang.families import cycle
    >>> strip(Motion(cycle(3), ["1"], [1, 2, 3])).count('class="panel"')
    4
    """
    sc, cells = strip_scene(motion, **kw)
    svg = to_svg(sc)
    if path is not None:
        p = Path(path)
        if p.suffix.lower() == ".png":
            from .draw import to_image
            img = to_image(Scene(sc.width, sc.height, [it for it in sc.items if isinstance(it, Text)]))
            for x0, cell in cells:
                img.paste(to_image(cell), (round(x0), 0))
            img.save(p, format="PNG", optimize=True)
        elif p.suffix.lower() == ".svg":
            p.write_text(svg, encoding="utf-8")
        else:
            raise ValueError(f"cannot write {str(path)!r}: use a .svg or .png file name")
    return svg


# -------------------------------------------------------- generator sheet
def _wrap(text: str, width: int) -> list[str]:
    words = text.split()
    return wrap_words(words, width) if words else []


def _cut(lines: list[str], keep: int) -> list[str]:
    """The first ``keep`` lines; the last of them ends in an ellipsis when
    lines were left out, so a cut description does not read as complete."""
    if len(lines) <= keep:
        return lines
    return lines[:keep - 1] + [lines[keep - 1] + " \u2026"]


def generator_sheet(presentation, path: str | Path | None = None, *, columns: int | None = None,
                    cell: float = 240.0, fps: float = 2.0, animated: bool | None = None,
                    edge_base: int = 0) -> str:
    """One small picture per generator with its name and description: animations
    in an SVG sheet, still traces in a PNG (or when ``animated=False``).
    ``presentation.generators[i]`` needs ``.name``, ``.motion`` and
    ``.description``.  Returns the SVG text.  The edge labels and the edge
    numbers in the descriptions (which the library writes from 0) count
    from ``edge_base``: the language passes 1, as its ``Description`` does.

    >>> from braidlang.groups import braid_group
    >>> from braidlang.families import star
    >>> sheet = generator_sheet(braid_group(star(3), 2), edge_base=1)
    >>> "using edges 3, 2, 1" in sheet, ">0</text>" in sheet
    (True, False)
    """
    gens = list(presentation.generators)
    suffix = Path(path).suffix.lower() if path is not None else ".svg"
    if suffix not in (".svg", ".png"):  # before drawing every generator
        raise ValueError(f"cannot write {str(path)!r}: use a .svg or .png file name")
    if animated is None:
        animated = suffix == ".svg"
    cols = columns or max(1, min(4, math.ceil(math.sqrt(len(gens) or 1))))
    text_h = 58.0
    W = cols * cell
    rows = max(1, math.ceil(len(gens) / cols))
    H = rows * (cell + text_h)
    sheet = Scene(W, H, title=counted(len(gens), "generator"))
    cells = []
    for i, gen in enumerate(gens):
        m = getattr(gen, "motion", None)
        cx, cy = (i % cols) * cell, (i // cols) * (cell + text_h)
        name = getattr(gen, "name", f"g{i + 1}")
        desc = renumber_edges(getattr(gen, "description", "") or "", edge_base)
        if m is None:  # e.g. a presentation read from GAP text: no motion to show
            sheet.add(Text(cx + cell / 2, cy + cell / 2, "(no motion)", 11, "#777777", "middle"))
            sheet.add(Text(cx + cell / 2, cy + cell + 14, name, 12, INK, "middle", bold=True))
            continue
        # descriptions name edges by number: show the numbers on small graphs
        labels = m.graph.num_edges <= 24
        if animated:
            sc, fr = motion_scene(m, fps=fps, width=cell, height=cell, edge_labels=labels,
                                  id_prefix=f"g{i}" + unique_prefix(i, m.graph.vertices, m.word),
                                  edge_base=edge_base)
        else:
            sc, fr = trace_scene(m, width=cell, height=cell, edge_labels=labels, edge_base=edge_base)
        cells.append((cx, cy, sc))
        sheet.add(Text(cx + cell / 2, cy + cell + 14, f"{name}  ({counted(len(m), 'step')})", 12, INK,
                       "middle", bold=True))
        for t, line in enumerate(_cut(_wrap(desc, int(cell / 5.6)), 3)):
            sheet.add(Text(cx + cell / 2, cy + cell + 29 + 13 * t, line, 10, "#444444", "middle"))
    if path is not None and suffix == ".png":
        Image, _, _ = _pil()
        from .draw import to_image
        img = to_image(sheet)
        for cx, cy, sc in cells:
            img.paste(to_image(sc), (round(cx), round(cy)))
        img.save(Path(path), format="PNG", optimize=True)
    body = []
    for cx, cy, sc in cells:
        body.append(f'<svg class="generator" x="{fmt(cx)}" y="{fmt(cy)}" width="{fmt(sc.width)}" '
                    f'height="{fmt(sc.height)}" viewBox="0 0 {fmt(sc.width)} {fmt(sc.height)}">'
                    + to_svg(sc, inner=True) + "</svg>")
    sheet.items = [Raw("\n".join(body))] + sheet.items
    svg = to_svg(sheet)
    if path is not None and suffix == ".svg":
        Path(path).write_text(svg, encoding="utf-8")
    return svg


# ---------------------------------------------------------- Jupyter hooks
def motion_repr_svg(motion: Motion, max_steps: int = 400) -> str:
    """``Motion._repr_svg_``: the animation for short motions, the still trace
    for long ones."""
    if len(motion) <= max_steps:
        return animate(motion)
    return trace(motion, title=f"{len(motion)} steps (trace)")

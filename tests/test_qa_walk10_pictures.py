"""Walkthrough 10, pictures: sizes, GIF colours and memory, escaping in SVG and
LaTeX, titles, file-name errors, renumbered sheet descriptions, vertex names
that do not overlap, big trees, and layouts that read left to right."""
from __future__ import annotations

import math
import time
import weakref
import xml.etree.ElementTree as ET

import pytest

from braidlang import Session
from braidlang.errors import BraidlangError
from braidlang.families import cycle, grid, path_graph, random_tree, star
from braidlang.graph import Graph
from braidlang.motion import Motion
from braidlang.narration import narrate

SVG = "{http://www.w3.org/2000/svg}"
SWAP = [1, 3, -2, -1, -3, 2]  # two robots swap at the centre of the triod (edges 0: 1-v, 1: v-2, 2: v-3)


def _label_boxes(sc):
    """Boxes of the vertex names (0.6 em a character, 0.8 em high), as painted."""
    from braidlang.draw import Text
    out = []
    for it in sc.items:
        if isinstance(it, Text) and it.cls == "vertex-label":
            w = 0.6 * it.size * len(it.text)
            out.append((it.x - w / 2, it.y - 0.8 * it.size, it.x + w / 2, it.y))
    return out


def _overlapping_pairs(boxes) -> int:
    n = 0
    for i, a in enumerate(boxes):
        for b in boxes[i + 1:]:
            n += a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]
    return n


# ------------------------------------------------------------ raster sizes
def test_an_absurd_png_size_is_an_error_not_an_out_of_memory_kill(tmp_path):
    # width 100000 used to allocate a 300000 x 290000 canvas: the process was killed
    from braidlang.draw import MAX_PIXELS, check_pixels, draw
    assert check_pixels(300, 200, 2.0) == (600, 400)
    with pytest.raises(ValueError, match="100000 x 97243 pixels"):
        draw(star(3), tmp_path / "a.png", width=100000)
    assert not (tmp_path / "a.png").exists()
    # big but sane pictures are still made (with less supersampling)
    draw(star(3), tmp_path / "b.png", width=4000)
    from PIL import Image
    with Image.open(tmp_path / "b.png") as im:
        assert im.size[0] == 4000 and im.size[0] * im.size[1] <= MAX_PIXELS
    from braidlang.animate import gif
    with pytest.raises(ValueError, match="pixels"):
        gif(Motion(star(3), ["1", "2"], SWAP), tmp_path / "m.gif", width=100000)


def test_language_draw_with_a_huge_width_says_why(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(BraidlangError, match="pixels, more than 50 million"):
        Session().run('Draw(Star(3), "a.png", rec(width := 100000));')


# -------------------------------------------------------------------- GIF
def test_gif_background_is_pure_white(tmp_path):
    # the median-cut palette averaged white with antialiased pixels: (252, 252, 252)
    from PIL import Image
    from braidlang.animate import gif
    n = gif(Motion(star(3), ["1", "2"], SWAP), tmp_path / "m.gif")
    with Image.open(tmp_path / "m.gif") as im:
        assert im.n_frames == n == 1 + 6 * 4
        for k in (0, 7, n - 1):
            im.seek(k)
            rgb = im.convert("RGB")
            assert rgb.getpixel((1, 1)) == (255, 255, 255)
            assert rgb.getpixel((rgb.width - 2, rgb.height // 2)) == (255, 255, 255)


def test_gif_takes_its_frames_one_at_a_time(tmp_path, monkeypatch):
    # gif() used to hold every RGB frame (3 GB for 1000 steps measured)
    import braidlang.animate as A
    made = A.iter_frames
    refs: list = []
    most = [0]

    def counting(*a, **kw):
        for im in made(*a, **kw):
            refs.append(weakref.ref(im))  # an image nobody holds is freed at once (no cycles)
            most[0] = max(most[0], sum(r() is not None for r in refs))
            yield im
            del im

    monkeypatch.setattr(A, "iter_frames", counting)
    m = Motion.random_walk(grid(2, 3), ["1,1", "2,2"], 12, seed=4)
    n = A.gif(m, tmp_path / "long.gif", frames_per_step=2)
    assert n == 1 + 2 * len(m) == 25
    assert most[0] <= 4  # a handful of frames at a time, not 25
    # the frames still show the motion: the last one equals frames()'s last
    from PIL import Image
    import numpy as np
    last = A.frames(m, frames_per_step=2)[-1]
    with Image.open(tmp_path / "long.gif") as im:
        im.seek(im.n_frames - 1)
        got = np.asarray(im.convert("RGB")).astype(int)
    diff = np.abs(got - np.asarray(last).astype(int))
    assert diff.mean() < 1.5 and (diff.max(axis=2) > 60).mean() < 0.001  # palette rounding only


# ------------------------------------------------------------ SVG escaping
def test_control_characters_in_names_keep_the_svg_well_formed():
    from braidlang.draw import draw
    G = Graph.from_edges(["a\x01", "b\x0c<&>", "c"], [("a\x01", "b\x0c<&>"), ("b\x0c<&>", "c")])
    svg = draw(G, config=["a\x01"], title="t\x02", edge_labels=True)
    root = ET.fromstring(svg)  # used to fail: not well-formed (invalid token)
    labels = [t.text for t in root.iter(SVG + "text") if "vertex-label" in t.get("class", "")]
    assert labels == ["a\ufffd", "b\ufffd<&>", "c"]
    assert len([e for e in root.iter(SVG + "path") if e.get("class") == "edge"]) == 2


# ------------------------------------------------------------------ LaTeX
@pytest.mark.parametrize("name, want", [
    ("a^b", r"\mathrm{a\hat{}b}"),       # was a superscript
    ("x~y", r"\mathrm{x\sim y}"),        # was a space
    ("p\\q", r"\mathrm{p\backslash q}"),  # was the unknown command \q
    ("two words", r"\mathrm{two\ words}"),  # the space vanished in math mode
    ("t_1_2", r"\mathrm{t\_1\_2}"),
    ("50%#&$", r"\mathrm{50\%\#\&\$}"),
])
def test_latex_names_escape_every_special_character(name, want):
    from braidlang.latex import latex_name, latex_presentation
    assert latex_name(name) == want
    P = type("P", (), {"generators": [name, "g2"], "relators": [[1, 2, -1, -2]]})()
    text = latex_presentation(P)
    assert text.count("{") == text.count("}")
    body = text.replace(r"\langle", "").replace(r"\rangle", "").replace(r"\mid", "")
    # every TeX-special character of the name is escaped or a command
    for c in "^~":
        assert c not in body


# ------------------------------------------------------------------ titles
def test_a_title_sits_above_the_graph_and_is_wrapped_to_the_width():
    from braidlang.draw import Circle, Text, scene
    title = "A very long title for a small picture that will not fit in the width"
    sc = scene(cycle(6), title=title)
    lines = [it for it in sc.items if isinstance(it, Text) and it.cls == "title"]
    assert " ".join(t.text for t in lines) == title and len(lines) >= 2
    for t in lines:  # inside the canvas (0.6 em a character)
        assert t.x + 0.6 * t.size * len(t.text) <= sc.width
    low = max(t.y for t in lines) + 0.3 * lines[0].size
    tops = [it.cy - it.r for it in sc.items if isinstance(it, Circle)]
    names = [b[1] for b in _label_boxes(sc)]
    assert low <= min(tops + names)  # used to be painted over vertex 2 and its name
    # a fixed height keeps its height; the graph shrinks below the title
    sc2 = scene(cycle(6), title="C6", height=200)
    assert sc2.height == 200
    assert min(it.cy - it.r for it in sc2.items if isinstance(it, Circle)) > 16


def test_animation_and_trace_titles_do_not_cover_the_graph():
    from braidlang.animate import motion_scene, trace_scene
    from braidlang.draw import Text
    m = Motion(cycle(6), ["1"], [1, 2])
    for sc, frame in (motion_scene(m, title="one robot, two steps on the hexagon"),
                      trace_scene(m, title="one robot, two steps on the hexagon")):
        top = min([y - frame.robot_r for _, y in frame.layout.pos] + [b[1] for b in _label_boxes(sc)])
        title_y = [it.y for it in sc.items if isinstance(it, Text) and it.cls == "title"]
        assert title_y and max(title_y) + 3 < top  # the name of vertex 2 was under the title


# ------------------------------------------------------------ file errors
def test_errors_name_the_path_the_user_gave(tmp_path):
    from braidlang.animate import animate
    from braidlang.draw import draw
    with pytest.raises(ValueError, match=r"cannot write '/tmp': use a \.svg or \.png"):
        draw(star(3), "/tmp")  # used to say 'tmp'
    bad = tmp_path / "sub" / "x.pdf"
    with pytest.raises(ValueError, match="cannot write '" + str(bad).replace("\\", "\\\\") + "'"):
        draw(star(3), bad)  # used to say only 'x.pdf'
    with pytest.raises(ValueError, match=r"cannot write '\.': use a \.svg or \.gif"):
        animate(Motion(star(3), ["1"], [1]), ".")  # used to say ''
    with pytest.raises(BraidlangError, match=r"cannot write '/tmp'"):
        Session().run('Draw(Star(3), "/tmp");')


# ------------------------------------------- renumbered sheet descriptions
def test_generator_sheet_renumbers_every_edge_after_a_backwards_loop():
    from braidlang.animate import generator_sheet
    from braidlang.english import renumber_edges
    G = Graph.from_edges(["v", "w", "x"], [("v", "w"), ("w", "x"), ("x", "v"), ("v", "v")])
    m = Motion(G, ["v"], [-4, 1, 2, 3])  # the loop edge 3 backwards, then round the triangle
    text = narrate(m)
    assert text.endswith("(edges 3 backwards, 0, 1, 2)")
    # only the number before "backwards" used to be shifted: "edges 4 backwards, 0, 1, 2"
    assert renumber_edges(text, 1).endswith("(edges 4 backwards, 1, 2, 3)")
    assert narrate(m, edge_base=1) == renumber_edges(text, 1)
    gen = type("Gen", (), {"name": "g1", "motion": m, "description": text})()
    sheet = generator_sheet(type("P", (), {"generators": [gen]})(), edge_base=1)
    words = " ".join(t.text or "" for t in ET.fromstring(sheet).iter(SVG + "text"))
    assert "4 backwards, 1, 2, 3)" in words


# ----------------------------------------------------------- vertex names
def test_vertex_names_of_a_big_grid_do_not_overlap():
    from braidlang.draw import scene
    sc = scene(grid(20, 20))
    boxes = _label_boxes(sc)
    assert len(boxes) == 400
    assert _overlapping_pairs(boxes) == 0  # 4 pairs ("2,10" on "2,11", ...) before
    assert sc.width > 1200  # hundreds of names get a canvas bigger than 960 pixels


def test_vertex_names_of_a_big_tree_mostly_do_not_overlap():
    from braidlang.draw import scene
    sc = scene(random_tree(200, seed=3))
    boxes = _label_boxes(sc)
    assert len(boxes) == 201
    assert _overlapping_pairs(boxes) <= 6  # 34 pairs before: each name took the widest gap


def test_big_trees_are_drawn_radially_at_once():
    from braidlang.layout import layout
    G = random_tree(500, seed=1)
    t = time.process_time()
    L = layout(G)
    assert time.process_time() - t < 3.0  # 7 s before: stress and force drawings were tried and lost
    assert L.crossings() == 0 and len(L.pos) == 501


def test_drawings_read_left_to_right_and_top_down():
    from braidlang.layout import layout
    xs = [p[0] for p in layout(path_graph(3)).pos]
    assert xs == sorted(xs)  # 1 - 2 - 3 - 4 from the left (it was drawn from the right)
    G = grid(4, 4)
    L = layout(G)
    a, z = L.pos[G.index("1,1")], L.pos[G.index("4,4")]
    assert a[0] < z[0] and a[1] < z[1]  # 1,1 at the top left (y grows downwards)
    # a path's inner names all go the same way (up), not up or down by rounding
    ys = [d[1] for d in layout(path_graph(5)).label_dir[1:-1]]
    assert all(y < -0.9 for y in ys)


def test_a_big_graph_gets_a_bigger_canvas_but_a_small_one_does_not():
    from braidlang.draw import frame_for
    assert frame_for(grid(13, 13)).width > 960
    assert frame_for(grid(5, 5)).width <= 960
    assert math.isclose(frame_for(grid(13, 13), max_side=960).width, 960, abs_tol=1)


# ------------------------------------------------------------------ words
def test_one_ordered_robot_is_not_every_robot():
    m = Motion(cycle(4), ["1"], [1, 2, 3, 4], ordered=True)
    # was "every robot returns to its start; robot 1 (at 1) runs once around ..."
    assert narrate(m) == "robot 1 (at 1) runs once around the cycle 1 - 2 - 3 - 4 - 1 (edges 0, 1, 2, 3)"
    two = Motion(cycle(4), ["1", "3"], [1, -1], ordered=True)
    assert narrate(two).startswith("every robot returns to its start; ")


# ------------------------------------------------------------------- TikZ
def _balanced(text: str) -> bool:
    depth = 0
    i = 0
    while i < len(text):
        c = text[i]
        if c == "\\":
            i += 2  # an escaped character or the first letter of a command
            continue
        depth += c == "{"
        depth -= c == "}"
        if depth < 0:
            return False
        i += 1
    return depth == 0


def test_tikz_of_a_multigraph_with_awkward_names():
    # nothing wrote a graph for a paper: a TikZ picture with the drawing's curves
    from braidlang.latex import latex_text, tikz
    from braidlang.layout import layout
    names = ["a_1", "b#2", "50%", "x&y", "$z$", "w~^\\", "1,1"]
    edges = [("a_1", "b#2"), ("b#2", "50%"), ("50%", "a_1"), ("a_1", "a_1"), ("x&y", "$z$"),
             ("x&y", "$z$"), ("$z$", "w~^\\"), ("w~^\\", "1,1"), ("1,1", "a_1")]
    G = Graph.from_edges(names, edges)
    t = tikz(G, ["a_1", "1,1"], edge_labels=True, edge_base=1)
    assert t.startswith(r"\begin{tikzpicture}") and t.rstrip().endswith(r"\end{tikzpicture}")
    assert _balanced(t)
    assert t.count(r"\draw[edge]") == len(edges) and t.count(r"\node[vertex") == len(names)
    assert t.count(r"\filldraw[robot") == 2
    for n in names:
        assert "{" + latex_text(n) + "}}" in t  # each name once, escaped, braced
    assert latex_text("w~^\\") == r"w\textasciitilde{}\textasciicircum{}\textbackslash{}"
    body = t.split("]", 3)[3]  # after the styles: no raw special character is left in a name
    for raw in ("{a_1}", "{b#2}", "{50%}", "{x&y}", "{$z$}"):
        assert raw not in body
    # the curves are the layout's, scaled and with y upwards: a loop starts and ends at its vertex
    L = layout(G)
    loop = [line for line in t.splitlines() if line.startswith(r"\draw[edge]")][3]
    x, y = L.pos[0]
    s = 1.5 / L.unit
    assert loop.count(f"({x * s:.3f},{-y * s:.3f})") == 2
    # the two parallel edges x&y - $z$ are different curves
    a, b = [line for line in t.splitlines() if line.startswith(r"\draw[edge]")][4:6]
    assert a.split(" node")[0] != b.split(" node")[0]
    assert "{5}" in a and "{6}" in b  # edge numbers from edge_base


def test_no_robot_is_painted_in_the_grey_of_a_vertex():
    # robot 10 was #7f7f7f, next to the #8a8a8a of a vertex of degree 2
    from braidlang.draw import robot_colour

    def rgb(c: str):
        return tuple(int(c[i:i + 2], 16) for i in (1, 3, 5))

    for i in range(40):
        r, g, b = rgb(robot_colour(i))
        assert max(r, g, b) - min(r, g, b) > 40, (i, robot_colour(i))  # a colour, not a grey


def test_lists_of_three_or_more_end_in_and():
    P = path_graph(5)  # 1 - 2 - 3 - 4 - 5 - 6
    m = Motion(P, ["1", "3", "5"], [1, -1, 3, -3, 5, -5])
    # was "the robots at 1, 3, 5 step aside and return"
    assert narrate(m) == "the robots at 1, 3 and 5 step aside and return; the loop is null-homotopic"
    still = Motion(P, ["1", "3", "5", "6"], [1, -1])
    assert narrate(still) == ("the robot at 1 steps aside and returns; the others stay at 3, 5 and 6; "
                              "the loop is null-homotopic")


def test_tikz_string_in_the_language():
    import io
    from braidlang.errors import BraidlangError
    from braidlang.session import Session
    s = Session(out=io.StringIO())
    t = s.run('TikZString(Graph(["a_1", "v", "b"], [["a_1", "v"], ["v", "b"], ["v", "v"]]), ["a_1"]);')
    assert t.startswith("\\begin{tikzpicture}") and t.rstrip().endswith("\\end{tikzpicture}")
    assert t.count("\\draw[edge]") == 3 and t.count("\\filldraw[robot") == 1
    assert "{a\\_1}" in t and t.count("{") == t.count("}")
    with pytest.raises(BraidlangError, match="no vertex 'zz'"):
        s.run('TikZString(Triod(), ["zz"]);')

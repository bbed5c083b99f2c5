r"""LaTeX for free-group words and presentations.

``\langle g_1, g_2 \mid [g_1, g_2] \rangle``: generator names get subscripts
(``g12`` becomes ``g_{12}``), runs of one letter become powers (``g_1^{3}``,
``g_1^{-1}``), a stretch ``A^{-1} B^{-1} A B`` becomes the commutator
``[A, B]`` (GAP's convention, the one :meth:`braidlang.words.Word.commutator`
uses), and repeated blocks become powers (``[g_1, g_2]^{2}``).  A relator may
be read from any rotation or as its inverse (the group is the same), so the
shortest such reading is printed.

Any object with ``.letters`` (``+-(i+1)`` for generator i) and optionally
``.names`` is a word; any object with ``.generators`` (each with ``.name``)
and ``.relators`` is a presentation.

>>> latex_word([-1, -2, 1, 2, 3, 3, 3, -1], ["a", "b", "g3"])
'[a, b] g_3^{3} a^{-1}'
>>> latex_presentation(type("P", (), {"generators": ["g1", "g2"], "relators": [[2, 1, -2, -1]]})())
'\\langle g_1, g_2 \\mid [g_1, g_2] \\rangle'
"""
from __future__ import annotations

import math
import re
from typing import Any, Sequence

MAX_COMM = 12   # longest |A| + |B| looked for inside a word (keeps the scan linear)
ROTATE_MAX = 40  # relators up to this length are tried in every rotation


def latex_name(name: str) -> str:
    r"""A generator name in math mode: trailing digits become a subscript.

    >>> latex_name("g1"), latex_name("x12"), latex_name("a"), latex_name("swap_v")
    ('g_1', 'x_{12}', 'a', '\\mathrm{swap\\_v}')
    >>> print(latex_name("a^b~c d"), latex_name("50%#"))
    \mathrm{a\hat{}b\sim c\ d} \mathrm{50\%\#}
    """
    m = re.fullmatch(r"([A-Za-z]+)_?([0-9]+)", name)
    if m:
        sub = m.group(2)
        return f"{m.group(1)}_{sub}" if len(sub) == 1 else f"{m.group(1)}_{{{sub}}}"
    if re.fullmatch(r"[A-Za-z]", name):
        return name
    if re.fullmatch(r"\\?[A-Za-z]+", name) and len(name) > 1 and name.startswith("\\"):
        return name  # already a LaTeX command such as \sigma
    return r"\mathrm{" + "".join(_MATHRM.get(c, c) for c in name) + "}"


# characters that mean something to TeX, as \mathrm{} can print them without
# packages (``~`` and ``^`` were a space and a superscript, a backslash started
# an unknown command, and spaces vanished in math mode)
_MATHRM = {c: "\\" + c for c in "_&%$#{}"}
_MATHRM.update({"\\": r"\backslash ", "~": r"\sim ", "^": r"\hat{}", " ": r"\ "})


def _letters_and_names(word: Any, names: Sequence[str] | None) -> tuple[list[int], list[str] | None]:
    letters = list(word.letters) if hasattr(word, "letters") else [int(x) for x in word]
    if names is None:
        names = getattr(word, "names", None)
    return letters, (list(names) if names is not None else None)


def _names_for(letters: Sequence[int], names: Sequence[str] | None) -> list[str]:
    n = max((abs(x) for x in letters), default=0)
    if names is None:
        names = [f"g{i + 1}" for i in range(n)]
    if len(names) < n:
        raise ValueError(f"the word uses generator {n} but only {len(names)} names were given")
    return [latex_name(str(x)) for x in names]


def _inv(w: Sequence[int]) -> list[int]:
    return [-x for x in reversed(w)]


# ----------------------------------------------------------- tokenising
# A token is ("g", gen, exp) | ("c", A, B) with A, B letter lists | raised by a power
Token = tuple


def _syllables(w: Sequence[int]) -> list[tuple[int, int]]:
    out: list[list[int]] = []
    for x in w:
        g, e = abs(x) - 1, (1 if x > 0 else -1)
        if out and out[-1][0] == g and (out[-1][1] > 0) == (e > 0):
            out[-1][1] += e
        else:
            out.append([g, e])
    return [(g, e) for g, e in out]


def _commutator_at(w: Sequence[int], i: int) -> tuple[list[int], list[int]] | None:
    """The longest [A, B] = A^-1 B^-1 A B starting at w[i] (|A| + |B| <= MAX_COMM)."""
    n = len(w)
    best = None
    for h in range(min(MAX_COMM, (n - i) // 2), 1, -1):
        v = w[i:i + 2 * h]
        for la in range(1, h):
            a, b = v[h:h + la], v[h + la:2 * h]
            if v[:la] == _inv(a) and v[la:h] == _inv(b):
                # the reading with most positive letters: [a, b] rather than [a^-1 ..]
                score = sum(x > 0 for x in a + b)
                if best is None or score > best[0]:
                    best = (score, list(a), list(b))
        if best is not None:
            return best[1], best[2]
    return None


def _tokens(w: Sequence[int], commutators: bool = True) -> list[tuple[Token, int]]:
    """(token, exponent) pairs: syllables and commutators, equal neighbours merged."""
    out: list[tuple[Token, int]] = []
    i, n = 0, len(w)
    while i < n:
        c = _commutator_at(w, i) if commutators else None
        if c is not None:
            tok: Token = ("c", tuple(c[0]), tuple(c[1]))
            i += 2 * (len(c[0]) + len(c[1]))
            e = 1
        else:
            x = w[i]
            j = i
            while j < n and w[j] == x:
                j += 1
            tok = ("g", abs(x) - 1)
            e = (j - i) * (1 if x > 0 else -1)
            i = j
        if out and out[-1][0] == tok and (tok[0] == "c" or (out[-1][1] > 0) == (e > 0)):
            out[-1] = (tok, out[-1][1] + e)
        else:
            out.append((tok, e))
    return out


def _render(tokens: list[tuple[Token, int]], names: Sequence[str]) -> str:
    parts = []
    for tok, e in tokens:
        if tok[0] == "g":
            base = names[tok[1]]
        else:
            base = f"[{_render(_tokens(list(tok[1])), names)}, {_render(_tokens(list(tok[2])), names)}]"
        parts.append(base if e == 1 else f"{base}^{{{e}}}")
    return " ".join(parts) if parts else "1"


def latex_word(word: Any, names: Sequence[str] | None = None, *, commutators: bool = True) -> str:
    r"""A word in LaTeX (math mode, without dollars); ``1`` for the empty word.

    >>> latex_word([1, 1, 1, -2])
    'g_1^{3} g_2^{-1}'
    >>> latex_word([-1, -2, 1, 2, -1, -2, 1, 2])
    '[g_1, g_2]^{2}'
    """
    letters, nm = _letters_and_names(word, names)
    return _render(_tokens(letters, commutators), _names_for(letters, nm))


def _cost(tokens: list[tuple[Token, int]]) -> tuple[int, int]:
    # fewer tokens first, then fewer inverse letters
    neg = sum(1 for tok, e in tokens if e < 0)
    return (len(tokens), neg)


def latex_relator(word: Any, names: Sequence[str] | None = None) -> str:
    r"""A relator in LaTeX: the reading, among its rotations and their inverses,
    that needs the fewest symbols; a proper power ``(w)^{k}`` is recognised.

    >>> latex_relator([1, 2, -1, -2], ["a", "b"])
    '[a, b]'
    >>> latex_relator([1, 2, 1, 2, 1, 2])
    '(g_1 g_2)^{3}'
    """
    letters, nm = _letters_and_names(word, names)
    nms = _names_for(letters, nm)
    w = letters
    n = len(w)
    if n == 0:
        return "1"
    for d in range(1, n // 2 + 1):  # a proper power of a shorter word
        if n % d == 0 and w == w[:d] * (n // d):
            inner = _tokens(w[:d])
            if len(inner) == 1 and inner[0][0][0] == "g":
                break  # g^k: rendered as a syllable below
            body = _render(inner, nms)
            if len(inner) == 1:
                return f"{body}^{{{n // d}}}" if inner[0][1] == 1 else f"({body})^{{{n // d}}}"
            return f"({body})^{{{n // d}}}"
    whole = _whole_commutator(w)
    if whole is not None:
        return f"[{_render(_tokens(whole[0]), nms)}, {_render(_tokens(whole[1]), nms)}]"
    best = None
    # every rotation and its inverse for short relators; long ones as they are
    for v in ((w, _inv(w)) if n <= ROTATE_MAX else (w,)):
        for r in (range(n) if n <= ROTATE_MAX else (0,)):
            u = v[r:] + v[:r]
            toks = _tokens(u)
            c = _cost(toks)
            if best is None or c < best[0]:
                best = (c, toks)
    return _render(best[1], nms)  # type: ignore[index]


def _whole_commutator(w: list[int]) -> tuple[list[int], list[int]] | None:
    """The relator as one commutator [A, B] of words, read from some rotation
    (all rotations for short relators), preferring positive A and B."""
    n = len(w)
    if n < 4 or n % 2:
        return None
    h = n // 2
    best = None
    short = n <= 4 * ROTATE_MAX
    for u in ((w, _inv(w)) if short else (w,)):
        for r in (range(n) if short else (0,)):
            v = u[r:] + u[:r]
            for la in range(1, h):
                a, b = v[h:h + la], v[h + la:]
                if v[:la] == _inv(a) and v[la:h] == _inv(b):
                    # positive letters first, then [g_1, g_2] rather than [g_2, g_1]
                    score = (sum(x > 0 for x in a + b), -abs(a[0]))
                    if best is None or score > best[0]:
                        best = (score, a, b)
    return (best[1], best[2]) if best is not None else None


def latex_presentation(presentation: Any, *, max_relators: int | None = None) -> str:
    r"""``\langle g_1, g_2 \mid [g_1, g_2] \rangle``; with ``max_relators`` a long
    list of relators is cut with ``\dots``.

    >>> P = type("P", (), {"generators": ["a", "b", "c"], "relators": [[1, 1, 1], [-1, -2, 1, 2]]})()
    >>> latex_presentation(P)
    '\\langle a, b, c \\mid a^{3}, [a, b] \\rangle'
    """
    gens = list(presentation.generators)
    raw = [g if isinstance(g, str) else g.name for g in gens]
    names = [latex_name(n) for n in raw]
    rels = list(presentation.relators)
    shown = rels if max_relators is None else rels[:max_relators]
    parts = [latex_relator(r, raw) for r in shown]
    if max_relators is not None and len(rels) > max_relators:
        parts.append(rf"\dots\ (\text{{{len(rels) - max_relators} more}})")
    return (r"\langle " + ", ".join(names) + r" \mid " + ", ".join(parts)).rstrip() + r" \rangle"


def word_repr_latex(word: Any) -> str:
    """``Word._repr_latex_``: the word between dollars."""
    return "$" + latex_word(word) + "$"


def presentation_repr_latex(presentation: Any) -> str:
    """``Presentation._repr_latex_``: between dollars, at most 60 relators shown."""
    return "$" + latex_presentation(presentation, max_relators=60) + "$"


# ------------------------------------------------------------------ TikZ
_TEXT = {"\\": r"\textbackslash{}", "{": r"\{", "}": r"\}", "$": r"\$", "&": r"\&", "#": r"\#",
         "^": r"\textasciicircum{}", "_": r"\_", "~": r"\textasciitilde{}", "%": r"\%"}


def latex_text(text: str) -> str:
    r"""``text`` for LaTeX's text mode: the ten special characters escaped.

    >>> print(latex_text("a_1 & b#2 ~ 50% {x} $y$ ^ \\"))
    a\_1 \& b\#2 \textasciitilde{} 50\% \{x\} \$y\$ \textasciicircum{} \textbackslash{}
    """
    return "".join(_TEXT.get(c, c) for c in str(text))


def tikz(graph: Any, config: Sequence[str] | None = None, *, unit_cm: float = 1.5,
         vertex_labels: bool = True, edge_labels: bool = False, edge_base: int = 0) -> str:
    r"""The graph as a TikZ picture for a paper (``\usepackage{tikz}``), drawn
    as :func:`braidlang.draw.draw` draws it: the same layout, every edge the
    same cubic curve (so loops and multiple edges stay apart), vertex names in
    text mode with LaTeX's special characters escaped, robots at ``config``
    as coloured discs.  ``unit_cm`` is the length of a typical edge.

    >>> from braidlang.graph import Graph
    >>> G = Graph.from_edges(["a_1", "b&c"], [("a_1", "b&c"), ("b&c", "b&c")])
    >>> t = tikz(G, ["a_1"])
    >>> t.count(r"\draw[edge]"), "{a\\_1}" in t, "{b\\&c}" in t, t.count(r"\filldraw[robot")
    (2, True, True, 1)
    """
    from .draw import config_indices, robot_colour
    from .layout import layout

    L = layout(graph)
    s = unit_cm / (L.unit or 1.0)

    def num(x: float) -> str:
        t = f"{x:.3f}"
        return "0.000" if t == "-0.000" else t

    def pt(p) -> str:  # TikZ's y grows upwards
        return f"({num(p[0] * s)},{num(-p[1] * s)})"

    idx = config_indices(graph, config) if config is not None else []
    lines = [r"\begin{tikzpicture}[edge/.style={draw=black!60, line width=0.8pt},",
             r"  vertex/.style={circle, fill=black, inner sep=0pt, minimum size=4pt},",
             r"  name/.style={font=\small}, robot/.style={draw=white, line width=0.6pt}]"]
    for r in range(len(idx)):
        lines.append(rf"\definecolor{{robot{r + 1}}}{{HTML}}{{{robot_colour(r)[1:].upper()}}}")
    for k, c in enumerate(L.curves):
        label = ""
        if edge_labels:
            label = (rf" node[pos=0.5, fill=white, inner sep=1pt, font=\scriptsize] "
                     rf"{{{k + edge_base}}}")
        lines.append(rf"\draw[edge] {pt(c[0])} .. controls {pt(c[1])} and {pt(c[2])} .. {pt(c[3])}{label};")
    for i, p in enumerate(L.pos):
        opts = "vertex" if L.original[i] else "vertex, minimum size=2pt, fill=black!40"
        if vertex_labels and L.original[i]:
            dx, dy = L.label_dir[i] if L.label_dir else (0.7, -0.7)
            ang = round(math.degrees(math.atan2(-dy, dx))) % 360  # away from the edges
            # braces: a name may hold commas or brackets (grid vertices 1,1)
            opts += f", label={{[name]{ang}:{{{latex_text(graph.vertices[i])}}}}}"
        lines.append(rf"\node[{opts}] (v{i}) at {pt(p)} {{}};")
    for r, v in enumerate(idx):
        lines.append(rf"\filldraw[robot, fill=robot{r + 1}] (v{v}) circle (3.5pt);")
    lines.append(r"\end{tikzpicture}")
    return "\n".join(lines) + "\n"

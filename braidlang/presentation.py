"""Group presentations whose generators are motions.

A :class:`Presentation` holds generators (each a loop of robots at a base
configuration, with a description), relators (cyclically reduced
:class:`~braidlang.words.Word` s) and, when its builder supplied one, a
*rewriter* turning any loop at the base into a word in the generators
(MATH.md section 4).  Simplification keeps the surviving generators' motions and
composes the rewriter with the substitution for the eliminated ones.

>>> P = Presentation(["a", "b"], [[-1, -2, 1, 2]])
>>> P
<fp group with 2 generators and 1 relator>
>>> P.abelian_invariants_string(), P.latex()
('[ 0, 0 ]', '\\\\langle a, b \\\\mid [a, b] \\\\rangle')
>>> print(P.gap())
F := FreeGroup("a", "b");;
G := F / [ F.1^-1*F.2^-1*F.1*F.2 ];;
"""
from __future__ import annotations

import re
from dataclasses import dataclass
from numbers import Integral
from typing import Any, Callable, Iterable, Sequence

from .english import configuration, counted, listing, vertices_and_edges
from .words import Word, cyclic_reduce, non_integer_at, syllables

FORMAT = "braidlang-presentation/1"


class PresentationError(ValueError):
    """Bad input to a presentation, or a request it cannot serve."""


@dataclass
class Generator:
    """A generator: its name, the loop at the base it stands for, and what it does."""

    name: str
    motion: Any = None  # a Motion (a loop at the base configuration) or None
    description: str = ""


def normalize_relators(relators: Iterable, names: tuple[str, ...] | None = None) -> list[Word]:
    """Cyclically reduced relators without trivial ones and without repeats up
    to cyclic permutation and inversion (the first copy is kept); ``names``
    are the generator names the words print with.

    >>> [r.letters for r in normalize_relators([[1, 2, -1], [2], [-2], [1, -1]])]
    [(2,)]
    """
    from .tietze import _fingerprint, _same_cycle
    out: list[Word] = []
    seen: dict[tuple[int, ...], list[tuple[int, ...]]] = {}  # fingerprint -> words kept
    cache = _NORMAL
    if len(cache) > _NORMAL_MAX:
        cache.clear()
    if len(_NORMAL_ID) > _NORMAL_MAX:
        _NORMAL_ID.clear()
    get, get_id = cache.get, _NORMAL_ID.get
    for r in relators:
        if isinstance(r, str):  # GAP-style text: "a*b*a^-1*b^-1", "Comm(a, b)"
            if names is None:
                raise PresentationError(f"cannot read the relator {r!r}: no generator names")
            try:
                r = Word.parse(r, names).letters
            except ValueError as e:
                raise PresentationError(f"cannot read the relator: {e}") from None
        letters = r if type(r) is tuple else (r.letters if isinstance(r, Word) else tuple(r))
        hit = get_id(id(letters))
        if hit is not None and hit[0] is letters:
            got = hit[1]
        else:
            _check_letters(letters)  # before the lookup: (True,) == (1,) would hit
            got = get(letters)
            if got is None:  # the words kept are of Python ints, whatever came in
                w = tuple(cyclic_reduce([int(x) for x in letters]))
                got = cache[letters] = (w, _fingerprint(w))
            _NORMAL_ID[id(letters)] = (letters, got)
        w, key = got
        if not w:
            continue
        same = seen.get(key)
        if same is None:
            seen[key] = [w]
        elif any(_same_cycle(v, w) for v in same):
            continue
        else:
            same.append(w)
        out.append(Word._raw(w, names))
    return out


def _check_letters(letters: tuple) -> None:
    """A relator's letters are integers (numpy's too): int(1.5) was 1 and
    True was generator 1, silently."""
    if non_integer_at(letters) is not None:
        raise PresentationError(f"a relator is a list of letters +-i for generator i "
                                f"(or GAP-style text), not {list(letters)!r}")


# cyclic reductions and fingerprints of relators seen recently: the
# presentation of a graph with one more edge repeats most relators of the
# previous one (the engine's incremental update), and their canonical
# rotations (Booth's algorithm) were a fifth of its time
_NORMAL: dict[tuple[int, ...], tuple[tuple[int, ...], tuple[int, ...]]] = {}
_NORMAL_MAX = 400_000
# the same by the identity of the relator tuple (kept alive with its entry, so
# the id is its own): the engine's extended top passes the old relator objects
# on unchanged, and hashing their letters was most of the lookups
_NORMAL_ID: dict[int, tuple[tuple[int, ...], tuple[tuple[int, ...], tuple[int, ...]]]] = {}


class Presentation:
    """A finitely presented group whose generators may carry motions.

    ``generators`` are :class:`Generator` s or plain names; ``relators`` are
    Words, letter sequences (letters ``+-(i+1)`` for generator i) or
    GAP-style text in the generator names (``"a*b*a^-1*b^-1"``).

    >>> P = Presentation(["x", "y", "z"], [[1, 2, -1, -2], [3], [1, 1]])
    >>> P.num_generators, P.num_relators, [str(r) for r in P.relators]
    (3, 3, ['x*y*x^-1*y^-1', 'z', 'x^2'])
    >>> P.abelian_invariants()
    [0, 2]
    >>> Presentation(["a", "b"], ["Comm(a, b)", "a^3"]).abelian_invariants()
    [0, 3]
    """

    def __init__(self, generators: Iterable, relators: Iterable = (), *, graph=None, robots: int = 0,
                 ordered: bool = False, base: Sequence[str] | None = None,
                 rewriter: Callable | None = None, trace: Iterable[str] = (), method: str = "",
                 notes: Any = None):
        gens = []
        for g in generators:
            if isinstance(g, Generator):
                gens.append(g)
            elif isinstance(g, str):
                gens.append(Generator(g))
            else:
                raise PresentationError(f"a generator must be a Generator or a name, not {g!r}")
        names = [g.name for g in gens]
        if len(set(names)) != len(names):
            dup = sorted({n for n in names if names.count(n) > 1})
            raise PresentationError(f"generator names must be distinct; repeated: {', '.join(dup)}")
        self._generators: list[Generator] = gens
        self._names: tuple[str, ...] = tuple(names)
        rels = normalize_relators(relators, self._names)
        n = len(gens)
        lets = [r.letters for r in rels]  # all nonempty
        if lets and (max(map(max, lets)) > n or -min(map(min, lets)) > n):
            bad = next(w for w in lets if max(map(abs, w)) > n)
            x = next(x for x in bad if abs(x) > n)
            raise PresentationError(f"relator {list(bad)} uses generator {abs(x)} "
                                    f"but there {'is' if n == 1 else 'are'} only "
                                    f"{counted(n, 'generator')}")
        self._relators: list[Word] = rels
        self.graph = graph
        self.robots = int(robots)
        self.ordered = bool(ordered)
        self.base: tuple[str, ...] | None = tuple(base) if base is not None else None
        self.rewriter = rewriter
        self.trace: list[str] = list(trace)
        self.method = method
        self.notes = notes
        # images, in this presentation's generators, of the generators the
        # rewriter speaks of (None: the rewriter already speaks of ours)
        self._substitution: list[Word] | None = None
        self._from_json = False

    # ------------------------------------------------------------ access
    @property
    def generators(self) -> list[Generator]:
        return list(self._generators)

    @property
    def relators(self) -> list[Word]:
        return list(self._relators)

    @property
    def generator_names(self) -> tuple[str, ...]:
        return self._names

    @property
    def num_generators(self) -> int:
        return len(self._generators)

    @property
    def num_relators(self) -> int:
        return len(self._relators)

    # SageMath's names for the same things
    def gens(self) -> tuple[Word, ...]:
        """The generators as words (SageMath's ``gens``; GAP's ``GeneratorsOfGroup``).

        >>> Presentation(["a", "b"], [[1, 2, -1, -2]]).gens()
        (<word a>, <word b>)
        """
        return tuple(Word((i + 1,), self._names) for i in range(len(self._names)))

    def ngens(self) -> int:
        """The number of generators (SageMath's ``ngens``)."""
        return len(self._generators)

    def relations(self) -> tuple[Word, ...]:
        """The relators (SageMath's ``relations``; GAP's ``RelatorsOfFpGroup``)."""
        return tuple(self._relators)

    def order(self) -> int | float:
        """The order of the group (SageMath's ``order``): :meth:`size`."""
        return self.size()

    def motion(self, i: int):
        """The loop of generator i (0-based)."""
        return self._generators[self._generator_index(i)].motion

    def word(self, i: int) -> Word:
        """Generator i as a Word."""
        return Word((self._generator_index(i) + 1,), self._names)

    def _generator_index(self, i) -> int:
        """i, checked to number a generator (0-based; numpy's integers too)."""
        n = len(self._names)
        if not isinstance(i, bool) and isinstance(i, Integral) and 0 <= i < n:
            return int(i)
        raise PresentationError(f"no generator {i!r}: the generators are numbered 0..{n - 1}"
                                if n else f"no generator {i!r}: there are no generators")

    def index(self, name: str) -> int:
        try:
            return self._names.index(name)
        except ValueError:
            raise PresentationError(f"no generator named {name!r}") from None

    def relator_lengths(self) -> list[int]:
        return [len(r) for r in self._relators]

    def total_length(self) -> int:
        return sum(len(r) for r in self._relators)

    # ----------------------------------------------------------- rewriting
    def rewrite(self, loop) -> Word:
        """The word in the generators of a loop at the base configuration."""
        if self.rewriter is None:
            if self._from_json and self.graph is not None:
                # the language's Word reaches here too, so name both builders
                lang, py = (("PureBraidGroup", "pure_braid_group") if self.ordered
                            else ("BraidGroup", "braid_group"))
                raise PresentationError("this presentation was read from JSON and cannot rewrite "
                                        f"loops as words; build the group again (e.g. with {lang} "
                                        f"in the language, {py} in Python) to rewrite")
            raise PresentationError("this presentation has no rewriter: its builder did not "
                                    "supply one")
        from .motion import Motion
        if not isinstance(loop, Motion):  # a Graph has an is_loop too (of an edge)
            raise TypeError(f"rewrite takes a loop (a Motion), not {type(loop).__name__}")
        if not loop.is_loop:
            raise PresentationError(f"{loop!r} is not a loop")
        if self.graph is not None and loop.ordered != self.ordered:
            if self.ordered:  # an unordered loop may permute the robots: no loop of OD(G, n)
                raise PresentationError("the loop is unordered, but this is a pure braid group "
                                        "(ordered robots): give an ordered loop")
            # an ordered loop is a loop of unordered robots too (its image in B_n)
            loop = Motion(loop.graph, loop.start_idx, loop.word, check=False)
        if self.graph is not None and loop.graph != self.graph:
            parent = _subdivided(self.graph)
            if parent is not None and loop.graph == parent:
                raise PresentationError(
                    "the loop lives on the graph given, but this topological group's motions live "
                    "on a subdivision of it "
                    f"({vertices_and_edges(self.graph.num_vertices, self.graph.num_edges)}): "
                    "make the loop on that graph")
            raise PresentationError("the loop lives on a different graph")
        if self.base is not None and tuple(loop.start) != self.base:
            raise PresentationError(f"the loop starts at {configuration(loop.start)}, but the base "
                                    f"configuration is {configuration(self.base)}")
        w = self.rewriter(loop)
        w = w if isinstance(w, Word) else Word(w)
        if self._substitution is not None:
            w = w.substitute(self._substitution)
        return w.with_names(self._names)

    # ------------------------------------------------------------ abelian
    def exponent_matrix(self) -> list[dict[int, int]]:
        """Relators as sparse exponent-sum rows ``{generator: sum}``."""
        from .abelian import exponent_rows
        return exponent_rows(r.letters for r in self._relators)

    def abelian_invariants(self) -> list[int]:
        """GAP's ``AbelianInvariants``: 0 per Z, prime powers for torsion, sorted."""
        from .abelian import abelian_invariants
        return abelian_invariants(self.num_generators, self.exponent_matrix())

    def abelian_invariants_string(self) -> str:
        """The invariants as GAP prints them, e.g. ``[ 0, 0, 2 ]``."""
        return gap_list(self.abelian_invariants())

    # ------------------------------------------------------ word problem
    def size(self) -> int | float:
        """The order of the group (GAP's ``Size``): an integer or ``math.inf``.
        A braid group decides it through its motions (it is torsion-free, so
        finite only when trivial); see :mod:`braidlang.word_problem`.

        >>> Presentation(["a"], [[1, 1, 1]]).size()
        3
        """
        from .word_problem import size
        return size(self)

    def is_trivial(self) -> bool:
        """Whether the group has one element (GAP's ``IsTrivial``)."""
        from .word_problem import is_trivial
        return is_trivial(self)

    def is_abelian(self) -> bool:
        """Whether the group is abelian (GAP's ``IsAbelian``)."""
        from .word_problem import is_abelian
        return is_abelian(self)

    def equal(self, a, b) -> bool:
        """Whether two words (Words, letter sequences or GAP-style text such
        as ``"g1*g2^-1"``) are the same element: through the motions for a
        braid group, else where decidable (:mod:`braidlang.word_problem`).
        (``==`` of two Words is equality in the free group.)

        >>> Presentation(["a"], [[1, 1]]).equal([1], [-1])
        True
        >>> Presentation(["a", "b"], [[1, 2, -1, -2]]).equal("a*b", "b*a")
        True
        """
        from .word_problem import words_equal
        return words_equal(self, a, b)

    def element_order(self, w) -> int | float:
        """The order of the element w (GAP's ``Order``): an integer or ``math.inf``."""
        from .word_problem import element_order
        return element_order(self, w)

    # ------------------------------------------------------ simplification
    def simplified(self, search_length: int = 15) -> "Presentation":
        """Tietze-simplified copy (GAP's ``SimplifiedFpGroup``); survivors keep
        their motions, eliminated generators become words in them.
        ``search_length`` 60 gives fewer generators (near GAP's) at 3-4x the time."""
        if isinstance(search_length, bool) or not isinstance(search_length, int) or search_length < 0:
            raise PresentationError(f"search_length must be an integer >= 0, not {search_length!r}")
        from .progress import progress
        from .tietze import simplify
        with progress("simplifying") as bar:  # long on big groups: show it, Ctrl-C stops it
            new_rels, kept, subst = simplify(self.num_generators, [r.letters for r in self._relators],
                                             search_length=search_length, bar=bar)
        gens = [self._generators[i] for i in kept]
        names = tuple(g.name for g in gens)
        subst = [w.with_names(names) for w in subst]
        line = (f"simplified: {counted(self.num_generators, 'generator')}, "
                f"{counted(self.num_relators, 'relator')}, length {self.total_length()} -> "
                f"{counted(len(gens), 'generator')}, {counted(len(new_rels), 'relator')}, "
                f"length {sum(len(r) for r in new_rels)}")
        P = Presentation(gens, new_rels, graph=self.graph, robots=self.robots, ordered=self.ordered,
                         base=self.base, rewriter=self.rewriter, trace=self.trace + [line],
                         method=self.method, notes=self.notes)
        P._from_json = self._from_json
        if self._substitution is None:
            P._substitution = subst
        else:
            P._substitution = [w.substitute(subst) for w in self._substitution]
        return P

    # --------------------------------------------------------------- text
    def __repr__(self) -> str:
        n, r = self.num_generators, self.num_relators
        return (f"<fp group with {n} generator{'' if n == 1 else 's'} and "
                f"{r} relator{'' if r == 1 else 's'}>")

    def relator_strings(self) -> list[str]:
        return [str(r) for r in self._relators]

    def display(self, limit: int = 4) -> str:
        """A readable account: each generator with its description and the
        first steps of its motion, then the relators in GAP syntax."""
        lines = [repr(self)]
        if self.graph is not None:
            what = "ordered" if self.ordered else "unordered"
            G, parent = self.graph, _subdivided(self.graph)
            on = (f"a subdivision ({vertices_and_edges(G.num_vertices, G.num_edges)}) of the graph "
                  f"with {vertices_and_edges(parent.num_vertices, parent.num_edges)}"
                  if parent is not None else
                  f"a graph with {vertices_and_edges(G.num_vertices, G.num_edges)}")
            lines.append(f"{self.robots} {what} robot{'s' if self.robots != 1 else ''} on {on}"
                         + (f", base {list(self.base)}" if self.base is not None else ""))
        if self.method:
            lines.append(f"method: {self.method}")
        for g in self._generators:
            head = g.name + (f": {g.description}" if g.description else "")
            lines.append(head)
            m = g.motion
            if m is not None:
                lines.append(f"  motion of {m.robots} robot{'s' if m.robots != 1 else ''} in "
                             f"{len(m)} step{'s' if len(m) != 1 else ''}")
                for s in m.describe(limit=limit).splitlines():
                    lines.append("    " + s)
        if self._relators:
            lines.append("relators:")
            for r in self._relators:
                lines.append("  " + str(r))
        else:
            lines.append("no relators")
        return "\n".join(lines)

    def gap(self) -> str:
        """GAP input defining the same group as ``G``."""
        if self._names:
            F = "F := FreeGroup(" + ", ".join(_gap_string(n) for n in self._names) + ");;"
        else:
            F = "F := FreeGroup(0);;"
        rels = [_gap_word(r.letters) for r in self._relators]
        G = "G := F / [ " + ", ".join(rels) + " ];;" if rels else "G := F / [  ];;"
        return F + "\n" + G

    @classmethod
    def from_gap(cls, text: str) -> "Presentation":
        """Read ``F := FreeGroup(...);; G := F / [ ... ];;`` back (no motions).

        >>> P = Presentation.from_gap('F := FreeGroup("a", "b");; G := F / [ Comm(F.1, F.2), a^3 ];;')
        >>> P.generator_names, [str(r) for r in P.relators]
        (('a', 'b'), ['a^-1*b^-1*a*b', 'a^3'])
        """
        # quoted names may contain ')' and escaped quotes
        m = re.search(r'FreeGroup\s*\(((?:"(?:[^"\\]|\\.)*"|[^)"])*)\)', text)
        if m is None:
            raise PresentationError("no FreeGroup(...) in the GAP text")
        args = m.group(1).strip()
        if re.fullmatch(r"[0-9]+", args):
            names = [f"f{i + 1}" for i in range(int(args))]
        else:
            names = [re.sub(r"\\(.)", r"\1", x) for x in re.findall(r'"((?:[^"\\]|\\.)*)"', args)]
            if not names and args:
                raise PresentationError(f"cannot read FreeGroup({args})")
        m2 = re.search(r"/\s*\[(.*)\]", text[m.end():], re.S)
        rel_text = m2.group(1) if m2 else ""
        rels = [Word.parse(t, names) for t in _split_top(rel_text) if t.strip()]
        return cls(names, rels)

    def draw(self, path=None, **kw) -> str:
        """A sheet with one animation (or still) per generator; see ``braidlang.animate``."""
        from .animate import generator_sheet
        return generator_sheet(self, path, **kw)

    def latex(self) -> str:
        r"""``\langle g_1, g_2 \mid [g_1, g_2] \rangle``; commutators (GAP's
        ``[a, b] = a^{-1} b^{-1} a b``) and powers are recognised
        (:mod:`braidlang.latex`)."""
        from .latex import latex_presentation
        return latex_presentation(self)

    def _repr_latex_(self) -> str:
        from .latex import presentation_repr_latex
        return presentation_repr_latex(self)

    # --------------------------------------------------------------- JSON
    def to_json(self) -> dict:
        """The ``braidlang-presentation/1`` interchange format (INTERFACES.md)."""
        d: dict[str, Any] = {"format": FORMAT}
        if self.graph is not None:
            d["graph"] = {"vertices": list(self.graph.vertices),
                          "edges": [list(e) for e in self.graph.edges]}
        else:
            d["graph"] = None
        d["robots"] = self.robots
        d["ordered"] = self.ordered
        d["base"] = list(self.base) if self.base is not None else None
        d["generators"] = [{"name": g.name, "description": g.description,
                            "motion": g.motion.to_json() if g.motion is not None else None}
                           for g in self._generators]
        d["relators"] = [[[self._names[gi], e] for gi, e in syllables(r.letters)]
                         for r in self._relators]
        if self.method:
            d["method"] = self.method
        if self.trace:
            d["trace"] = list(self.trace)
        return d

    @classmethod
    def from_json(cls, d: dict) -> "Presentation":
        """The presentation of a ``braidlang-presentation/1`` document, checked
        against the format (INTERFACES.md): every field there, of its type, the
        base a configuration of ``robots`` robots on the graph, each generator's
        motion a loop at the base, each relator a list of ``[generator,
        exponent]`` pairs.  A :class:`PresentationError` names the first field
        that is missing or wrong.  The result cannot rewrite new loops (its
        builder's rewriter is not in the document)."""
        from .motion import _is_int, excerpt
        if not isinstance(d, dict):
            raise PresentationError(f"a {FORMAT} document must be a JSON object, not {excerpt(d)}")
        if d.get("format") != FORMAT:
            raise PresentationError(f"not a {FORMAT} document (format is {d.get('format')!r})")
        missing = [k for k in _FIELDS if k not in d]
        if missing:
            raise PresentationError(f"a presentation document needs {_quoted(_FIELDS)}; this one "
                                    + ("has none of them" if len(missing) == len(_FIELDS)
                                       else f"has no {_quoted(missing)}"))
        graph = _document_graph(d["graph"])
        robots, ordered = d["robots"], d["ordered"]
        if not _is_int(robots) or robots < 0:
            raise PresentationError(f"'robots' must be an integer >= 0, not {excerpt(robots)}")
        if not isinstance(ordered, bool):
            raise PresentationError(f"'ordered' must be true or false, not {excerpt(ordered)}")
        base = d["base"]
        base_idx = _document_base(base, graph, robots, ordered)
        if not isinstance(d["generators"], _LIST):
            raise PresentationError(f"'generators' must be a list, not {excerpt(d['generators'])}")
        gens = []
        for i, g in enumerate(d["generators"], 1):
            if not isinstance(g, dict) or not isinstance(g.get("name"), str):
                raise PresentationError(f"generator {i} must be an object with a 'name' "
                                        f"(a string), not {excerpt(g)}")
            name, desc = g["name"], g.get("description", "")
            if not isinstance(desc, str):
                raise PresentationError(f"generator {name!r}: 'description' must be a string, "
                                        f"not {excerpt(desc)}")
            motion = None
            if g.get("motion") is not None:
                motion = _document_motion(name, g["motion"], graph, base_idx, ordered)
            gens.append(Generator(name, motion, desc))
        rels = _document_relators(d["relators"], {g.name: i for i, g in enumerate(gens)})
        method, trace = d.get("method", ""), d.get("trace", [])
        if not isinstance(method, str):
            raise PresentationError(f"'method' must be a string, not {excerpt(method)}")
        if not isinstance(trace, _LIST) or not all(isinstance(t, str) for t in trace):
            raise PresentationError(f"'trace' must be a list of strings, not {excerpt(trace)}")
        P = cls(gens, rels, graph=graph, robots=robots, ordered=ordered,
                base=tuple(base) if base is not None else None, trace=trace, method=method)
        P._from_json = True
        return P

    # ----------------------------------------------------------- delegates
    def verify(self, *args, **kwargs):
        """Check the presentation against its motions (``braidlang.verify``)."""
        from .verify import verify
        return verify(self, *args, **kwargs)

    def count_homomorphisms(self, target: str = "S3", onto: bool = True) -> int:
        """Homomorphisms onto (or, with ``onto=False``, into) Z2, Z3 or S3."""
        from .homomorphisms import count_homomorphisms
        return count_homomorphisms(self.num_generators, [r.letters for r in self._relators],
                                   target, onto=onto)


# the fields of a presentation document (INTERFACES.md); "graph" and "base" are
# null for a group without motions (FreeGroup, from_gap)
_FIELDS = ("graph", "robots", "ordered", "base", "generators", "relators")
# letters a document's relators may spell out: an exponent of 10^9 would fill memory
_MAX_LETTERS = 10_000_000
# what a document's lists may be: JSON gives lists, a Python caller may use tuples
_LIST = (list, tuple)


def _subdivided(G):
    """The graph G subdivides (its parent, when every parent edge is cut into
    pieces of G and G keeps the parent's vertices), else None: a topological
    group's presentation lives on such a copy."""
    P, origin = getattr(G, "parent", None), getattr(G, "origin", None)
    if P is None or origin is None or G.num_edges <= P.num_edges:
        return None
    if sorted(set(origin)) != list(range(P.num_edges)) or G.vertices[:P.num_vertices] != P.vertices:
        return None
    return P


def _quoted(keys: Sequence[str]) -> str:
    """Field names for a message: ``'a'``, ``'a' and 'b'``, ``'a', 'b' and 'c'``."""
    return listing(f"'{k}'" for k in keys)


def _document_graph(g):
    """The graph of a presentation document's ``graph`` field (None for null):
    its vertices and edges; :func:`braidlang.interchange.presentation_from_json`
    adds the history."""
    from .graph import Graph, GraphError
    from .motion import excerpt
    if g is None:
        return None
    if not isinstance(g, dict) or "vertices" not in g or "edges" not in g:
        raise PresentationError(f"'graph' must be an object with 'vertices' and 'edges' (or null), "
                                f"not {excerpt(g)}")
    vs, es = g["vertices"], g["edges"]
    if not isinstance(vs, _LIST) or not all(isinstance(v, str) for v in vs):
        raise PresentationError(f"'graph': 'vertices' must be a list of names, not {excerpt(vs)}")
    if not isinstance(es, _LIST):
        raise PresentationError(f"'graph': 'edges' must be a list of pairs of vertex names, "
                                f"not {excerpt(es)}")
    for k, e in enumerate(es):
        if not isinstance(e, _LIST) or len(e) != 2 or not all(isinstance(v, str) for v in e):
            raise PresentationError(f"'graph': edge {k} must be a pair of vertex names, "
                                    f"not {excerpt(e)}")
    try:
        return Graph(vs, [tuple(e) for e in es])
    except GraphError as err:
        raise PresentationError(f"'graph': {err}") from None


def _document_base(base, graph, robots: int, ordered: bool) -> tuple[int, ...] | None:
    """The vertex indices of a document's base configuration (sorted when
    unordered, as a motion's start is), checked against the graph and ``robots``."""
    from .motion import excerpt
    if base is None:
        return None
    if graph is None:
        raise PresentationError("'base' names vertices of the graph, but 'graph' is null")
    if not isinstance(base, _LIST) or not all(isinstance(v, str) for v in base):
        raise PresentationError(f"'base' must be a list of vertex names (or null), "
                                f"not {excerpt(base)}")
    if len(base) != robots:
        raise PresentationError(f"'base' has {len(base)} vertex{'' if len(base) == 1 else 'es'}, "
                                f"but 'robots' is {robots}: the base puts one robot at each")
    idx: list[int] = []
    for v in base:
        if v not in graph._index:
            raise PresentationError(f"'base': {v!r} is not a vertex of the graph")
        idx.append(graph._index[v])
    if len(set(idx)) != len(idx):
        v = next(v for k, v in enumerate(base) if v in base[:k])
        raise PresentationError(f"'base' puts two robots at {v!r}")
    return tuple(idx) if ordered else tuple(sorted(idx))


def _document_motion(name: str, m, graph, base: tuple[int, ...] | None, ordered: bool):
    """A generator's motion from its document, checked to be a loop at the base."""
    from .graph import GraphError
    from .motion import Motion, MotionError
    if graph is None:
        raise PresentationError(f"generator {name!r} has a motion, but 'graph' is null")
    if base is None:
        raise PresentationError(f"generator {name!r} has a motion, but 'base' is null "
                                "(a generator's motion is a loop at the base)")
    try:
        motion = Motion.from_json(graph, m, ordered)
    except (MotionError, GraphError) as e:
        raise PresentationError(f"generator {name!r}: bad motion: {e}") from None
    want = configuration(graph.name(i) for i in base)
    for what, c in (("starts", motion.start_idx), ("ends", motion.end_idx)):
        if c != base:
            raise PresentationError(f"generator {name!r}: its motion {what} at "
                                    f"{configuration(graph.name(i) for i in c)}, not at the base {want} "
                                    "(a generator's motion is a loop at the base)")
    return motion


def _document_relators(rels, index: dict[str, int]) -> list[list[int]]:
    """The letters of a document's relators: each a list of ``[generator,
    exponent]`` pairs (syllables, as :meth:`Presentation.to_json` writes them)."""
    from .motion import _is_int, excerpt
    if not isinstance(rels, _LIST):
        raise PresentationError(f"'relators' must be a list, not {excerpt(rels)}")
    out, total = [], 0
    for i, r in enumerate(rels, 1):
        if not isinstance(r, _LIST):
            raise PresentationError(f"relator {i} must be a list of [generator, exponent] pairs, "
                                    f"not {excerpt(r)}")
        letters: list[int] = []
        for s in r:
            if not isinstance(s, _LIST) or len(s) != 2 or not isinstance(s[0], str):
                raise PresentationError(f"relator {i}: each part must be a pair [generator, "
                                        f"exponent], not {excerpt(s)}")
            name, e = s
            if name not in index:
                raise PresentationError(f"relator {i} uses unknown generator {name!r}")
            if not _is_int(e) or e == 0:
                raise PresentationError(f"relator {i}: the exponent of {name!r} must be a nonzero "
                                        f"integer, not {excerpt(e)}")
            total += abs(e)
            if total > _MAX_LETTERS:
                raise PresentationError(f"the relators are too long: more than {_MAX_LETTERS} "
                                        "letters")
            letters.extend([(index[name] + 1) * (1 if e > 0 else -1)] * abs(e))
        out.append(letters)
    return out


def _gap_string(name: str) -> str:
    """A GAP string literal (backslash and double quote escaped)."""
    return '"' + name.replace("\\", "\\\\").replace('"', '\\"') + '"'


def gap_list(xs: Sequence[int]) -> str:
    """GAP's list printing: ``[ 0, 2 ]``, ``[  ]``."""
    return "[ " + ", ".join(str(x) for x in xs) + " ]" if xs else "[  ]"


def _gap_word(letters: Sequence[int]) -> str:
    parts = []
    for g, e in syllables(letters):
        parts.append(f"F.{g + 1}" if e == 1 else f"F.{g + 1}^{e}")
    return "*".join(parts) if parts else "One(F)"


def _split_top(text: str) -> list[str]:
    """Split at commas outside parentheses."""
    out, depth, cur = [], 0, []
    for ch in text:
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        if ch == "," and depth == 0:
            out.append("".join(cur))
            cur = []
        else:
            cur.append(ch)
    out.append("".join(cur))
    return out

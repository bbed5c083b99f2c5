"""The values of the language and how they print (GAP style).

Integers are Python ints (arbitrary size), rationals ``fractions.Fraction``,
strings ``str``, booleans ``bool``, lists Python ``list`` (1-based in the
language, mutable; an unbound entry is :data:`HOLE`), ranges :class:`Range`,
records :class:`Record` (a dict), functions :class:`Closure` and
:class:`Builtin`; ``fail`` is :data:`Fail`.  Library objects (graphs, motions,
presentations) are used as they are; a word in the generators of a group is a
:class:`GroupWord`.

>>> view([1, Fraction(1, 2), "ab", True, Fail, Record(a=1)])
'[ 1, 1/2, "ab", true, fail, rec( a := 1 ) ]'
>>> view(Range(1, 1, 5)), len(Range(1, 2, 9)), list(Range(1, 2, 9))
('[ 1 .. 5 ]', 5, [1, 3, 5, 7, 9])
"""
from __future__ import annotations

from fractions import Fraction
from typing import Any, Callable, Iterator

from ..english import vertices_and_edges


class _FailType:
    __slots__ = ()

    def __repr__(self) -> str:
        return "fail"

    def __bool__(self) -> bool:  # never silently true
        return False

    def __reduce__(self):
        return "Fail"


Fail = _FailType()


class _InfinityType:
    """GAP's ``infinity``: what Size and Order give for an infinite group or
    an element of infinite order; larger than every number, equal only to
    itself.  As in GAP, ``-infinity`` is its negative (smaller than every
    number), and adding or subtracting a number leaves either unchanged.

    >>> Infinity > 10**100, NegInfinity < -10**100, NegInfinity < Infinity
    (True, True, True)
    """
    __slots__ = ("_sign",)

    def __init__(self, sign: int = 1):
        self._sign = sign

    def __repr__(self) -> str:
        return "infinity" if self._sign > 0 else "-infinity"

    def __reduce__(self):
        return "Infinity" if self._sign > 0 else "NegInfinity"

    def __neg__(self) -> "_InfinityType":
        return NegInfinity if self._sign > 0 else Infinity

    def _key(self, other):
        """(self's rank, other's rank) on the line -inf < numbers < inf, or
        None when other is no number."""
        if isinstance(other, _InfinityType):
            return self._sign, other._sign
        if isinstance(other, (int, Fraction)) and not isinstance(other, bool):
            return self._sign, 0
        return None

    def __lt__(self, other) -> bool:
        k = self._key(other)
        return NotImplemented if k is None else k[0] < k[1]

    def __gt__(self, other) -> bool:
        k = self._key(other)
        return NotImplemented if k is None else k[0] > k[1]

    def __le__(self, other) -> bool:
        k = self._key(other)
        return NotImplemented if k is None else k[0] <= k[1]

    def __ge__(self, other) -> bool:
        k = self._key(other)
        return NotImplemented if k is None else k[0] >= k[1]


Infinity = _InfinityType(1)
NegInfinity = _InfinityType(-1)


def is_infinity(v: Any) -> bool:
    """Whether v is ``infinity`` or ``-infinity``."""
    return isinstance(v, _InfinityType)


# names bound to a value that cannot be assigned (GAP's read-only globals)
class InfoClass:
    """GAP's info class: ``Info(c, level, ...)`` prints when the session's
    ``InfoLevel(c)`` is at least ``level`` (``default`` until SetInfoLevel)."""

    __slots__ = ("name", "default")

    def __init__(self, name: str, default: int = 0):
        self.name, self.default = name, default

    def __repr__(self) -> str:
        return self.name


CONSTANTS: dict[str, Any] = {"infinity": Infinity, "InfoWarning": InfoClass("InfoWarning", 1)}


class _NoValueType:
    """What a procedure call (``Print(1)``) returns: no value at all."""
    __slots__ = ()

    def __repr__(self) -> str:
        return "<no value>"


NO_VALUE = _NoValueType()


class _HoleType:
    """An unbound list entry (``L[5] := 1`` on a list of length 2 leaves holes)."""
    __slots__ = ()

    def __repr__(self) -> str:
        return ""


HOLE = _HoleType()


class Range:
    """An arithmetic progression ``[first, first+step .. last]`` (immutable, lazy).

    >>> r = Range(10, -3, 1); list(r), r[2], 4 in r
    ([10, 7, 4, 1], 7, True)
    """

    __slots__ = ("first", "step", "last", "_len")

    def __init__(self, first: int, step: int, last: int):
        self.first, self.step = first, step
        n = (last - first) // step + 1 if step != 0 else 0
        self._len = max(n, 0)
        self.last = first + (self._len - 1) * step if self._len else last

    def __len__(self) -> int:
        return self._len

    def __iter__(self) -> Iterator[int]:
        x = self.first
        for _ in range(self._len):
            yield x
            x += self.step

    def __getitem__(self, i: int) -> int:
        """1-based element."""
        if not 1 <= i <= self._len:
            raise IndexError(i)
        return self.first + (i - 1) * self.step

    def __contains__(self, x: object) -> bool:
        if not isinstance(x, int) or isinstance(x, bool) or not self._len:
            return False
        d = x - self.first
        return d % self.step == 0 and 0 <= d // self.step < self._len

    def to_list(self) -> list:
        return list(self)

    def __eq__(self, other: object) -> bool:
        if isinstance(other, Range):
            return list(self) == list(other) if self._len < 10**6 else (
                (self.first, self.step, self._len) == (other.first, other.step, other._len))
        return isinstance(other, list) and len(other) == self._len and list(self) == other

    def __hash__(self) -> int:
        return hash((self.first, self.step, self._len))

    def __repr__(self) -> str:
        return view(self)


class Record(dict):
    """A GAP record: named components in the order they were assigned."""

    def __repr__(self) -> str:
        return view(self)


class Closure:
    """A function written in braidlang: parameters, locals, body and the frame it
    was defined in (closures see the enclosing function's variables)."""

    __slots__ = ("node", "frame", "interp", "name")

    def __init__(self, node, frame, interp, name: str = ""):
        self.node = node
        self.frame = frame
        self.interp = interp
        self.name = name or node.name

    @property
    def params(self) -> list[str]:
        return self.node.params

    def __call__(self, *args):
        """Call from Python (embedding); arguments and result are converted."""
        res = self.interp.call_function(self, [from_python(a) for a in args], None)
        return None if res is NO_VALUE else to_python(res)

    def __repr__(self) -> str:
        return view(self)


class Builtin:
    """A function implemented in Python.  ``func(interp, *args)`` when
    ``wants_interp``, else ``func(*args)`` (registered Python callables)."""

    __slots__ = ("name", "func", "doc", "wants_interp", "convert")

    def __init__(self, name: str, func: Callable, doc: str = "", wants_interp: bool = True,
                 convert: bool = False):
        self.name = name
        self.func = func
        self.doc = doc
        self.wants_interp = wants_interp
        self.convert = convert  # pass Python-converted arguments (user callables)

    def __repr__(self) -> str:
        return view(self)


class RandomSource:
    """A seeded random number generator (GAP's ``RandomSource``)."""

    __slots__ = ("rng", "seed")

    def __init__(self, seed=None):
        import random
        self.seed = seed
        self.rng = random.Random(seed)

    def __repr__(self) -> str:
        if self.seed is None:
            return "<random source>"
        return f"<random source with seed {view(self.seed)}>"


# the longest word a power may make (10^7 letters: 80 MB of Python ints)
MAX_WORD_LETTERS = 10 ** 7


class GroupWord:
    """A word in the generators of a presented group (letters ``+-(i+1)`` for
    generator i), remembering its group so it can be turned into a motion and
    compared by the homotopy procedure.

    >>> w = GroupWord((1, -2), None, ["a", "b"]); w, w.inverse()
    (a*b^-1, b*a^-1)
    """

    __slots__ = ("letters", "group", "names")

    def __init__(self, letters, group, names=None):
        self.letters = tuple(int(x) for x in letters)
        self.group = group
        self.names = names

    def generator_names(self) -> list[str]:
        if self.names is not None:
            return list(self.names)
        return generator_names(self.group)

    def __len__(self) -> int:
        return len(self.letters)

    def _same_group(self, other: "GroupWord") -> None:
        if self.group is not other.group:
            raise ValueError("the words belong to different groups")

    def __mul__(self, other: "GroupWord") -> "GroupWord":
        self._same_group(other)
        return GroupWord(free_reduce(self.letters + other.letters), self.group, self.names)

    def inverse(self) -> "GroupWord":
        return GroupWord(tuple(-x for x in reversed(self.letters)), self.group, self.names)

    def __pow__(self, k: int) -> "GroupWord":
        """w^k, freely reduced, built from w = u c u^-1 (c cyclically
        reduced) as u c^k u^-1 without the k full copies of w: (a*b*a^-1)^(10^9)
        has 10^9 + 2 letters, and a power longer than MAX_WORD_LETTERS is
        refused instead of exhausting the memory.

        >>> GroupWord((1, 2, -1), None, ["a", "b"]) ** 3
        a*b^3*a^-1
        """
        from ..words import cyclic_split
        u, c = cyclic_split(free_reduce(self.letters if k >= 0 else self.inverse().letters))
        u, c = tuple(u), tuple(c)
        n = abs(k)
        if n == 0 or not c:
            return GroupWord((), self.group, self.names)
        size = 2 * len(u) + len(c) * n
        if size > MAX_WORD_LETTERS:
            raise ValueError(f"the power would be a word of {size} letters; words are kept letter "
                             f"by letter, at most {MAX_WORD_LETTERS} of them")
        return GroupWord(u + c * n + tuple(-x for x in reversed(u)), self.group, self.names)

    def __repr__(self) -> str:
        return view(self)


def free_reduce(letters) -> tuple[int, ...]:
    from ..words import free_reduce as reduce_letters
    return tuple(reduce_letters(letters))


def generator_names(group) -> list[str]:
    """Names of a presentation's generators (``g1, g2, ...`` when it has none)."""
    gens = getattr(group, "generators", None) or []
    names = []
    for i, g in enumerate(gens):
        n = getattr(g, "name", None) if not isinstance(g, str) else g
        names.append(str(n) if n else f"g{i + 1}")
    return names


def word_string(letters, names) -> str:
    """GAP's way to write a word: ``g1*g2^-1``, ``g1^2``, ``<identity ...>``."""
    if not letters:
        return "<identity ...>"
    parts = []
    i = 0
    while i < len(letters):
        x = letters[i]
        j = i
        while j < len(letters) and letters[j] == x:
            j += 1
        k = j - i
        idx = abs(x) - 1
        name = names[idx] if names and 0 <= idx < len(names) else f"g{idx + 1}"
        e = k if x > 0 else -k
        parts.append(name if e == 1 else f"{name}^{e}")
        i = j
    return "*".join(parts)


# ----------------------------------------------------------------- printing
def _escape(s: str) -> str:
    s = (s.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
         .replace("\t", "\\t").replace("\r", "\\r").replace("\b", "\\b"))
    if any(ord(c) < 32 or ord(c) == 127 for c in s):
        # other control characters in three octal digits, as GAP's View shows them ("\033")
        s = "".join(f"\\{ord(c):03o}" if ord(c) < 32 or ord(c) == 127 else c for c in s)
    return s


def type_name(v: Any) -> str:
    """A short description of a value's type for error messages."""
    if isinstance(v, bool):
        return "a boolean"
    if isinstance(v, int):
        return "an integer"
    if isinstance(v, Fraction):
        return "a rational"
    if isinstance(v, str):
        return "a string"
    if v is Fail:
        return "fail"
    if v is Infinity:
        return "infinity"
    if v is NegInfinity:
        return "-infinity"
    if isinstance(v, Range):
        return "a range"
    if isinstance(v, list):
        return "a list"
    if isinstance(v, Record):
        return "a record"
    if isinstance(v, (Closure, Builtin)):
        return "a function"
    if isinstance(v, GroupWord):
        return "a word"
    if v is NO_VALUE:
        return "no value"
    if v is HOLE:
        return "an unbound list entry (a hole)"
    if isinstance(v, InfoClass):
        return "an info class"
    n = type(v).__name__
    # a library Word (from Python: Session.run gives one for a word) knows
    # no group, so it is not "a word" of the language
    return {"Graph": "a graph", "Motion": "a motion", "Presentation": "a presentation",
            "Schedule": "a schedule",
            "Word": "a Python Word (letters without their group: pass the word itself, "
                    "or WordFromLetters(B, letters))"}.get(n, f"a {n}")


def _unlimited_digits(convert, x):
    """``convert(x)`` with Python's limit on integer digits (4300 by default)
    lifted only for this conversion, not for the host program."""
    try:
        return convert(x)
    except ValueError:
        import sys
        old = sys.get_int_max_str_digits()
        sys.set_int_max_str_digits(0)
        try:
            return convert(x)
        finally:
            sys.set_int_max_str_digits(old)


def int_string(n: int) -> str:
    """Any integer in full."""
    return _unlimited_digits(str, n)


def parse_int(s: str) -> int:
    """int(s) for a string of decimal digits of any length."""
    return _unlimited_digits(int, s)


def view(v: Any, _depth: int = 0, _open: dict | None = None, _path: str = "") -> str:
    """The text GAP's View shows: strings quoted, lists ``[ 1, 2 ]``.  A list
    or record that contains itself shows the inner copy as GAP does, ``~``
    followed by its path: L := [1, 2];; L[2] := L;; shows [ 1, ~ ]."""
    if _depth > 200:
        return "~"  # nested too deeply to show
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return int_string(v)
    if isinstance(v, Fraction):
        return int_string(v.numerator) if v.denominator == 1 else \
            f"{int_string(v.numerator)}/{int_string(v.denominator)}"
    if isinstance(v, str):
        return '"' + _escape(v) + '"'
    if v is Fail or isinstance(v, _InfinityType):
        return repr(v)
    if isinstance(v, Range):
        if v._len == 0:
            return "[  ]"
        if v._len == 1:  # GAP makes [a..a] a plain list: [ a ]
            return f"[ {v.first} ]"
        if v.step == 1:
            return f"[ {v.first} .. {v.last} ]"
        return f"[ {v.first}, {v.first + v.step} .. {v.last} ]"
    if isinstance(v, (list, tuple, Record)) and v:
        # the lists and records being shown, by id, with their paths from the
        # outermost one: meeting one again is a cycle, shown as GAP does (~[2])
        if _open is None:
            _open = {}
        if id(v) in _open:
            return "~" + _open[id(v)]
        _open[id(v)] = _path
        try:
            if isinstance(v, Record):
                return "rec( " + ", ".join(f"{k} := {view(x, _depth + 1, _open, f'{_path}.{k}')}"
                                           for k, x in v.items()) + " )"
            out = []
            for i, x in enumerate(v):
                if i:
                    out.append("," if x is HOLE else ", ")
                if x is not HOLE:
                    out.append(view(x, _depth + 1, _open, f"{_path}[{i + 1}]"))
            return "[ " + "".join(out) + " ]"
        finally:
            del _open[id(v)]
    if isinstance(v, (list, tuple)):
        return "[  ]"
    if isinstance(v, Record):
        return "rec(  )"
    if isinstance(v, Closure):
        ps = list(v.node.params)
        if v.node.variadic and ps:
            ps[-1] += "..."
        return "function( " + ", ".join(ps) + " ) ... end" if ps else "function(  ) ... end"
    if isinstance(v, Builtin):
        return f"<function {v.name}>"
    if isinstance(v, GroupWord):
        return word_string(v.letters, v.generator_names())
    if v is NO_VALUE:
        return ""
    if _is_presentation(v):
        g, r = len(v.generators), len(v.relators)
        return (f"<fp group with {g} generator{'s' if g != 1 else ''} and "
                f"{r} relator{'s' if r != 1 else ''}>")
    return repr(v)


def _is_presentation(v: Any) -> bool:
    return type(v).__name__ == "Presentation" and hasattr(v, "generators") and hasattr(v, "relators")


def print_string(v: Any) -> str:
    """The text ``Print`` writes: like View, but a string is written as it is
    and a function as its source text (as GAP does)."""
    if isinstance(v, str):
        return v
    if isinstance(v, Closure):
        src = function_source(v)
        if src:
            return src
    return view(v)


def function_source(f: "Closure") -> str:
    """The source text of a function written in braidlang ('' if unknown)."""
    sp = f.node.span
    lines = sp.text if sp.text is not None else (
        f.interp.sources.get(sp.file) if f.interp is not None else None)
    if not lines or not 1 <= sp.line <= sp.end_line <= len(lines):
        return ""
    if sp.line == sp.end_line:
        return lines[sp.line - 1][sp.column - 1:sp.end_column - 1]
    part = [lines[sp.line - 1][sp.column - 1:]] + list(lines[sp.line:sp.end_line - 1])
    part.append(lines[sp.end_line - 1][:sp.end_column - 1])
    return "\n".join(part)


def display_string(v: Any) -> str:
    """The text ``Display`` writes (without the final newline)."""
    if isinstance(v, str):
        return v
    if isinstance(v, Record) or (isinstance(v, list) and _holds_record(v)):
        return _display_nested(v, 0, 0)
    # graphs, motions and presentations are shown with the language's edge
    # numbers (from 1), so the text matches Edges(G)[k] and the letters +-k
    kind = type(v).__name__
    if kind == "Motion":
        from .builtins_library import describe_motion
        return repr(v) + "\n" + describe_motion(v)
    if kind == "Graph":
        lines = [repr(v), "vertices: " + ", ".join(v.vertices)]
        lines += [f"edge {k + 1}: {a} - {b}" for k, (a, b) in enumerate(v.edges)]
        return "\n".join(lines)
    if _is_presentation(v):
        return _display_presentation(v)
    d = getattr(v, "display", None)
    if callable(d) and not isinstance(v, (list, Record)):
        out = d()
        if isinstance(out, str):
            return out
    return view(v)


def _holds_record(L: list) -> bool:
    return any(isinstance(x, Record) and x for x in L)


def _display_nested(v: Any, indent: int, depth: int, _open: dict | None = None,
                    _path: str = "") -> str:
    """Display of a record: one component a line, ``name := value``, the value
    as Display shows it (a string without quotes, its further lines indented
    under the component; a record, or a list of records, again one component a
    line, indented); other values as View shows them.  A record that contains
    itself shows the inner copy as ``~`` and its path, as :func:`view` does."""
    if depth > 100:
        return "~"
    if _open is None:
        _open = {}
    pad = " " * (indent + 2)
    nested = (isinstance(v, Record) and v) or (isinstance(v, list) and _holds_record(v))
    if nested:
        if id(v) in _open:
            return "~" + _open[id(v)]
        _open[id(v)] = _path
    try:
        if isinstance(v, Record):
            if not v:
                return "rec(  )"
            parts = []
            for k, x in v.items():
                if isinstance(x, str):
                    first, *rest = x.split("\n")
                    text = "\n".join([first] + [pad + line if line else "" for line in rest])
                else:
                    text = _display_nested(x, indent + 2, depth + 1, _open, f"{_path}.{k}")
                parts.append(f"{pad}{k} := {text}")
            return "rec(\n" + ",\n".join(parts) + " )"
        if isinstance(v, list) and _holds_record(v):
            parts = []
            for i, x in enumerate(v):
                if x is HOLE:
                    parts.append(pad.rstrip())
                else:
                    parts.append(pad + _display_nested(x, indent + 2, depth + 1, _open,
                                                       f"{_path}[{i + 1}]"))
            return "[\n" + ",\n".join(parts) + " ]"
        return view(v, depth, _open, _path)
    finally:
        if nested:
            del _open[id(v)]


def _display_presentation(P, limit: int = 4) -> str:
    from .builtins_library import describe_motion, one_based
    lines = [view(P)]
    if getattr(P, "graph", None) is not None:
        what = "ordered" if P.ordered else "unordered"
        lines.append(f"{P.robots} {what} robot{'s' if P.robots != 1 else ''} on a graph with "
                     f"{vertices_and_edges(P.graph.num_vertices, P.graph.num_edges)}"
                     + (f", base {view(list(P.base))}" if P.base is not None else ""))
    names = generator_names(P)
    for name, g in zip(names, P.generators):
        desc = one_based(getattr(g, "description", "") or "")
        lines.append(f"{name}: {desc}" if desc else name)
        m = getattr(g, "motion", None)
        if m is not None:
            lines.append(f"  a loop of {len(m)} step{'s' if len(m) != 1 else ''}:")
            lines += ["    " + x for x in describe_motion(m, limit).splitlines()]
    rels = [word_string(r.letters, names) for r in P.relators]
    lines.append("relators: " + (", ".join(rels) if rels else "none"))
    return "\n".join(lines)


# ------------------------------------------------------------- comparisons
def equal(a: Any, b: Any) -> bool:
    """GAP's ``=``: numbers by value, lists and records elementwise, values of
    different kinds are unequal.  (Words of a braid group are compared by the
    evaluator, which knows the homotopy procedure.)"""
    if a is b and not isinstance(a, float):
        return True
    if isinstance(a, bool) or isinstance(b, bool):
        return isinstance(a, bool) and isinstance(b, bool) and a == b
    if isinstance(a, (int, Fraction)) and isinstance(b, (int, Fraction)):
        return a == b
    if isinstance(a, (list, Range)) and isinstance(b, (list, Range)):
        if len(a) != len(b):
            return False
        if isinstance(a, Range) and isinstance(b, Range):
            return a == b
        return all(equal(x, y) for x, y in zip(a, b))
    if isinstance(a, Record) and isinstance(b, Record):
        return a.keys() == b.keys() and all(equal(a[k], b[k]) for k in a)
    if isinstance(a, GroupWord) and isinstance(b, GroupWord):
        return a.group is b.group and a.letters == b.letters
    if type(a) is not type(b):
        return False
    try:
        return bool(a == b)
    except Exception:
        return a is b


_KIND_ORDER = {"number": 0, "bool": 1, "fail": 2, "string": 3, "list": 4, "record": 5,
               "graph": 6, "motion": 7, "word": 8, "group": 9}


def _kind(v: Any) -> str:
    if isinstance(v, bool):
        return "bool"
    if isinstance(v, (int, Fraction, _InfinityType)):
        return "number"
    if v is Fail:
        return "fail"
    if isinstance(v, str):
        return "string"
    if isinstance(v, (list, Range)):
        return "list"
    if isinstance(v, Record):
        return "record"
    if isinstance(v, GroupWord):
        return "word"
    n = type(v).__name__
    if n == "Graph" and hasattr(v, "vertices") and hasattr(v, "edges"):
        return "graph"
    if n == "Motion" and hasattr(v, "word") and hasattr(v, "start_idx"):
        return "motion"
    if _is_presentation(v):
        return "group"
    return "other"


# Graphs, motions, words and groups have no order of their own; Set and
# sorting use a fixed total order by these keys (documented in LANGUAGE.md,
# section 3).  Equal values always have equal keys, so Set collapses them.
def _graph_key(G) -> tuple:
    """Fewer vertices first, then fewer edges, then the vertex names and the
    edges in their order (equal graphs: the same vertices and edges)."""
    return (len(G.vertices), len(G.edges), tuple(G.vertices), tuple(G.edges))


def _motion_key(m) -> tuple:
    """Unordered before ordered, then by graph, fewer steps first, then the
    start and the steps (equal motions: the same graph, start and steps)."""
    return (bool(m.ordered), _graph_key(m.graph), len(m.word), tuple(m.start_idx), tuple(m.word))


def _group_key(P) -> tuple:
    """Fewer generators first, then fewer relators, the generator names, the
    relators' letters, the robots and the graph.  Different groups can share a
    key: they are then neither smaller nor larger than each other."""
    letters = tuple(tuple(getattr(r, "letters", ())) for r in P.relators)
    graph = getattr(P, "graph", None)
    return (len(P.generators), len(P.relators), tuple(generator_names(P)), letters,
            bool(getattr(P, "ordered", False)), getattr(P, "robots", 0) or 0,
            _graph_key(graph) if graph is not None else ())


def _word_key(w: "GroupWord") -> tuple:
    """Words of one group are ordered by a normal form, shorter first: for a
    braid group the normal form of the word's motion (its edge letters; so
    words that are equal as group elements have one key), for a free group
    the reduced word."""
    P = w.group
    gens = getattr(P, "generators", None) or []
    if getattr(P, "relators", None) or any(getattr(g, "motion", None) is not None for g in gens):
        if not gens or any(getattr(g, "motion", None) is None for g in gens):
            # = may still decide equality (braidlang.word_problem), but an
            # order needs a normal form, which only motions and free groups give
            raise TypeError("cannot sort words of this group (Set, Sort, Collected and < need an "
                            "order): it is neither a braid group (its generators carry no "
                            "motions) nor a free group, so its words have no normal form; "
                            "compare them with = instead")
        from ..homotopy import normal_form
        from .builtins_library import word_motion
        m = word_motion(w)
        nf = tuple(normal_form(m.graph, m.word))
    else:
        nf = w.letters
    # as GAP orders free group words: shorter first, then letter by letter with
    # g1 < g1^-1 < g2 < g2^-1 < ...
    return (_group_key(P) if _is_presentation(P) else (), len(nf),
            tuple((abs(x), x < 0) for x in nf))


def _order_key(v: Any, kind: str) -> tuple:
    if kind == "graph":
        return _graph_key(v)
    if kind == "motion":
        return _motion_key(v)
    if kind == "group":
        return _group_key(v)
    return _word_key(v)


def less(a: Any, b: Any) -> bool:
    """GAP's ``<``: numbers, strings and lists (lexicographically); values of
    different kinds in a fixed order (numbers < booleans < fail < strings <
    lists < records < graphs < motions < words < groups).  Graphs, motions,
    words and groups are ordered by a fixed key (:func:`_graph_key` ...), so
    that ``Set`` and ``Sort`` work on them; functions have no order."""
    ka, kb = _kind(a), _kind(b)
    if ka != kb:
        if ka in _KIND_ORDER and kb in _KIND_ORDER:
            return _KIND_ORDER[ka] < _KIND_ORDER[kb]
        raise TypeError(f"cannot compare {type_name(a)} with {type_name(b)}")
    if ka in ("number", "string"):
        return a < b
    if ka == "bool":
        return a and not b  # GAP's order of booleans: true < false (< fail)
    if ka == "fail":
        return False
    if ka == "list":
        for x, y in zip(a, b):
            if x is HOLE or y is HOLE:
                # GAP: an unbound entry is smaller than every bound one
                if x is HOLE and y is HOLE:
                    continue
                return x is HOLE
            if equal(x, y):
                continue
            if less(x, y):
                return True
            if less(y, x):
                return False
            # neither smaller nor larger (two groups with one key): go on
        return len(a) < len(b)
    if ka == "record":
        # GAP's order of records: component by component, names sorted; a
        # name that is smaller, then a value that is smaller, decides
        na, nb = sorted(a), sorted(b)
        for x, y in zip(na, nb):
            if x != y:
                return x < y
            if equal(a[x], b[y]):
                continue
            if less(a[x], b[y]):
                return True
            if less(b[y], a[x]):
                return False
        return len(na) < len(nb)
    if ka in _KIND_ORDER:
        return _order_key(a, ka) < _order_key(b, ka)
    raise TypeError(f"cannot compare {type_name(a)} with {type_name(b)}")


class _SortKey:
    """A key for Python's sort consistent with :func:`less`; the order key of a
    graph, motion, word or group is computed once per sort, not per comparison
    (a word's key is the normal form of its motion)."""

    __slots__ = ("v", "kind", "key")

    def __init__(self, v: Any):
        self.v = v
        self.kind = _kind(v)
        self.key = None

    def _k(self) -> tuple:
        if self.key is None:
            self.key = _order_key(self.v, self.kind)
        return self.key

    def __lt__(self, other: "_SortKey") -> bool:
        if self.kind == other.kind and self.kind in _KIND_ORDER and _KIND_ORDER[self.kind] > 5:
            return self._k() < other._k()
        return less(self.v, other.v)


def sort_key(v: Any) -> _SortKey:
    """A key for Python's sort consistent with :func:`less`."""
    return _SortKey(v)


# ------------------------------------------------------ Python conversions
def to_python(v: Any) -> Any:
    """A language value as Python users expect: fail -> None, a range ->
    Python's range, a word of a group -> the library's Word; lists stay lists
    (the same object, so changes show on both sides)."""
    if v is Fail or v is NO_VALUE:
        return None
    if isinstance(v, _InfinityType):
        return float("inf") if v is Infinity else float("-inf")
    if isinstance(v, Range):  # Python's own range: 0-based like every Python sequence
        return range(v.first, v.first + v._len * v.step, v.step)
    if isinstance(v, GroupWord):
        try:
            from ..words import Word
            return Word(v.letters)
        except Exception:
            return v
    return v


def from_python(v: Any) -> Any:
    """A Python value as a language value: None -> fail, tuples -> lists,
    dicts -> records, callables -> builtins."""
    if v is None:
        return Fail
    if isinstance(v, float) and v in (float("inf"), float("-inf")):
        return Infinity if v > 0 else NegInfinity
    if isinstance(v, (bool, int, str, Fraction, Range, Record, Closure, Builtin, GroupWord)):
        return v
    if isinstance(v, range):
        return Range(v.start, v.step, v.start + (len(v) - 1) * v.step) if len(v) else Range(1, 1, 0)
    if isinstance(v, float):
        if v != v or v in (float("inf"), float("-inf")):
            raise ValueError(f"braidlang has no value for the float {v!r}")
        f = Fraction(repr(v))  # the decimal the user sees: 0.1 -> 1/10, not a binary fraction
        return f.numerator if f.denominator == 1 else f
    if isinstance(v, list):
        for i, x in enumerate(v):
            y = from_python(x)
            if y is not x:
                v[i] = y
        return v
    if isinstance(v, tuple):
        return [from_python(x) for x in v]
    if isinstance(v, dict):
        return Record((str(k), from_python(x)) for k, x in v.items())
    if isinstance(v, (set, frozenset)):
        return sorted((from_python(x) for x in v), key=sort_key)
    if callable(v) and not hasattr(v, "vertices") and type(v).__name__ not in ("Motion", "Presentation"):
        return Builtin(getattr(v, "__name__", "python_function"), v, getattr(v, "__doc__", "") or "",
                       wants_interp=False, convert=True)
    return v

"""Free-group words: letters ``+(i+1)`` / ``-(i+1)`` for generator i (0-based).

A :class:`Word` is immutable and always freely reduced; two words are equal
exactly when they are equal in the free group.  Printing follows GAP
(``g1*g2^-1*g1^2``, ``<identity ...>``), and :meth:`Word.parse` reads GAP-style
text back.

>>> a, b = Word.generator(0), Word.generator(1)
>>> print(a * b * b.inverse() * a)
g1^2
>>> print(Word.commutator(a, b))
g1^-1*g2^-1*g1*g2
>>> print(a ** b)
g2^-1*g1*g2
>>> Word.parse("Comm(g1,g2)^-1", ["g1", "g2"]).letters
(-2, -1, 2, 1)
"""
from __future__ import annotations

import numbers
import operator
import re
from typing import Iterable, Sequence

Letter = int  # +-(generator index + 1)


def free_reduce(letters: Iterable[int]) -> list[int]:
    """Cancel adjacent ``x, -x`` pairs (one left-to-right pass with a stack).

    >>> free_reduce([1, 2, -2, -1, 3])
    [3]
    """
    out: list[int] = []
    for x in letters:
        if x == 0:
            raise ValueError("0 is not a letter (generator i is +-(i+1))")
        if out and out[-1] == -x:
            out.pop()
        else:
            out.append(x)
    return out


def join_reduced(words: Iterable[Sequence[int]]) -> list[int]:
    """The free reduction of a product of freely reduced words: letters cancel
    only at the junctions, so each word is copied whole after cancelling
    against the end of what is built (a letter-by-letter reduction of every
    product was a sixth of an incremental update in the engine).

    >>> join_reduced([(1, 2, 3), (-3, -2, 4), (-4,)])
    [1]
    """
    out: list[int] = []
    for w in words:
        i, n = 0, len(w)
        while i < n and out and out[-1] == -w[i]:
            out.pop()
            i += 1
        if i == 0:
            out.extend(w)
        elif i < n:
            out.extend(w[i:])
    return out


def cyclic_split(word: Sequence[int]) -> tuple[list[int], list[int]]:
    """``(tail, core)`` with a freely reduced word = tail + core + tail^-1 and
    core cyclically reduced.

    >>> cyclic_split([1, 2, 3, -1])
    ([1], [2, 3])
    """
    w = list(word)
    i = 0
    while 2 * i + 1 < len(w) and w[i] == -w[len(w) - 1 - i]:
        i += 1
    return w[:i], w[i:len(w) - i]


def cyclic_reduce(letters: Sequence[int]) -> list[int]:
    """Freely and cyclically reduce: strip ``x ... x^-1`` from the two ends.

    >>> cyclic_reduce([2, 1, 3, -2])
    [1, 3]
    """
    return cyclic_split(free_reduce(letters))[1]


def least_rotation(w: Sequence[int]) -> int:
    """Start index of the lexicographically least rotation (Booth, linear time)."""
    n = len(w)
    if n == 0:
        return 0
    s = list(w) + list(w)
    f = [-1] * len(s)
    k = 0
    for j in range(1, len(s)):
        sj = s[j]
        i = f[j - k - 1]
        while i != -1 and sj != s[k + i + 1]:
            if sj < s[k + i + 1]:
                k = j - i - 1
            i = f[i]
        if sj != s[k + i + 1]:  # i == -1
            if sj < s[k]:
                k = j
            f[j - k] = -1
        else:
            f[j - k] = i + 1
    return k % n


def cyclic_key(letters: Sequence[int]) -> tuple[int, ...]:
    """A key equal for two cyclically reduced words iff one is a cyclic
    permutation of the other or of its inverse (used to drop duplicate relators).

    >>> cyclic_key([1, 2, -1, -2]) == cyclic_key([2, 1, -2, -1])
    True
    """
    w = list(letters)
    if not w:
        return ()
    if len(w) <= 16:  # short words (most relators): slicing beats Booth's loop in Python
        inv = [-x for x in reversed(w)]
        return min(min(tuple(v[i:] + v[:i]) for i in range(len(v))) for v in (w, inv))
    r = least_rotation(w)
    a = tuple(w[r:] + w[:r])
    inv = [-x for x in reversed(w)]
    r = least_rotation(inv)
    b = tuple(inv[r:] + inv[:r])
    return min(a, b)


def syllables(letters: Sequence[int]) -> list[tuple[int, int]]:
    """``(generator index, exponent)`` runs of a word.

    >>> syllables([1, 1, -2, 1])
    [(0, 2), (1, -1), (0, 1)]
    """
    out: list[tuple[int, int]] = []
    for x in letters:
        g, e = abs(x) - 1, (1 if x > 0 else -1)
        if out and out[-1][0] == g and (out[-1][1] > 0) == (e > 0):
            out[-1] = (g, out[-1][1] + e)
        else:
            out.append((g, e))
    return out


def default_name(i: int) -> str:
    return f"g{i + 1}"


def non_integer_at(letters: Sequence) -> int | None:
    """The place of the first letter that is not an integer, or None: numpy's
    integers are integers, a bool is not (int(1.5) was 1 and True was
    generator 1, silently).

    >>> import numpy as np
    >>> non_integer_at((1, -2, 3)), non_integer_at((1, True)), non_integer_at((1, 1.5))
    (None, 1, 1)
    >>> non_integer_at(tuple(np.array([1, -1])))

    """
    if all(type(x) is int for x in letters):  # the common case, checked fast
        return None
    return next((i for i, x in enumerate(letters)
                 if isinstance(x, bool) or not isinstance(x, numbers.Integral)), None)


class Word:
    """A freely reduced word in a free group.

    ``names`` (optional) are generator names used for printing only; they do
    not take part in equality.

    >>> w = Word([1, 2, -2, 1, -3])
    >>> w.letters, len(w), str(w)
    ((1, 1, -3), 3, 'g1^2*g3^-1')
    >>> w.exponent_sums(3)
    [2, 0, -1]
    """

    __slots__ = ("letters", "names", "_hash")

    def __init__(self, letters: Iterable[int] = (), names: Sequence[str] | None = None):
        if isinstance(letters, Word):
            names = names if names is not None else letters.names
            letters = letters.letters
        elif isinstance(letters, (str, bytes)):  # its characters are no letters
            raise TypeError(f"a Word is made from letters +-(i+1), not the text {letters!r}: "
                            "read GAP-style text with Word.parse(text, names)")
        letters = tuple(letters)
        bad = non_integer_at(letters)
        if bad is not None:
            raise TypeError(f"a word's letters are integers +-(i+1) for generator i, "
                            f"not {letters[bad]!r}")
        self.letters: tuple[int, ...] = tuple(free_reduce(int(x) for x in letters))
        self.names: tuple[str, ...] | None = tuple(names) if names is not None else None
        self._hash: int | None = None

    @classmethod
    def _raw(cls, letters: tuple[int, ...], names: tuple[str, ...] | None) -> "Word":
        # letters already reduced: skip the reduction pass
        w = cls.__new__(cls)
        w.letters, w.names, w._hash = letters, names, None
        return w

    @classmethod
    def generator(cls, i: int, names: Sequence[str] | None = None) -> "Word":
        """The word of generator i (0-based)."""
        return cls((i + 1,), names)

    @classmethod
    def identity(cls, names: Sequence[str] | None = None) -> "Word":
        return cls((), names)

    # ------------------------------------------------------------ algebra
    def len(self) -> int:
        return len(self.letters)

    def __len__(self) -> int:
        return len(self.letters)

    def __iter__(self):
        return iter(self.letters)

    @property
    def is_identity(self) -> bool:
        return not self.letters

    def _names_with(self, other: "Word") -> tuple[str, ...] | None:
        return self.names if self.names is not None else other.names

    def __mul__(self, other: "Word") -> "Word":
        if not isinstance(other, Word):
            return NotImplemented
        a, b = self.letters, other.letters
        i = 0
        m = min(len(a), len(b))
        while i < m and a[len(a) - 1 - i] == -b[i]:
            i += 1
        return Word._raw(a[:len(a) - i] + b[i:], self._names_with(other))

    def __truediv__(self, other: "Word") -> "Word":
        """GAP's ``a / b``: ``a * b^-1``."""
        if not isinstance(other, Word):
            return NotImplemented
        return self * other.inverse()

    def inverse(self) -> "Word":
        return Word._raw(tuple(-x for x in reversed(self.letters)), self.names)

    def __invert__(self) -> "Word":
        return self.inverse()

    def __pow__(self, k) -> "Word":
        """``w ** k`` for an int k; ``w ** v`` for a Word v is the conjugate ``v^-1 w v``."""
        if isinstance(k, Word):
            return self.conjugate(k)
        if isinstance(k, bool):
            raise TypeError(f"a word's power must be an integer or a word, not {k!r}")
        try:  # int(1.5) was 1: a float or a string is no exponent
            k = operator.index(k)
        except TypeError:
            raise TypeError(f"a word's power must be an integer or a word, not {k!r}") from None
        base = self if k >= 0 else self.inverse()
        k = abs(k)
        if k == 0 or not base.letters:
            return Word._raw((), self.names)
        # w = u c u^-1 with c cyclically reduced: w^k = u c^k u^-1 stays reduced
        L = base.letters
        i = 0
        while i < len(L) - 1 - i and L[i] == -L[len(L) - 1 - i]:
            i += 1
        u, c = L[:i], L[i:len(L) - i]
        return Word._raw(u + c * k + tuple(-x for x in reversed(u)), self.names)

    def __xor__(self, other: "Word | int") -> "Word":
        """GAP's ``a^b``: ``b^-1 * a * b`` for a word b, the power for an
        integer (``w ^ -1`` is the inverse; mind Python's precedence:
        ``a * b ^ 2`` is ``(a * b) ^ 2``)."""
        return self.__pow__(other)

    def conjugate(self, by: "Word") -> "Word":
        """``by^-1 * self * by`` (GAP's ``self^by``)."""
        return by.inverse() * self * by

    @staticmethod
    def commutator(a: "Word", b: "Word") -> "Word":
        """GAP's ``Comm(a, b) = a^-1 * b^-1 * a * b``."""
        return a.inverse() * b.inverse() * a * b

    def substitute(self, images: Sequence["Word"]) -> "Word":
        """The image under generator i -> ``images[i]``.

        >>> a, b = Word.generator(0), Word.generator(1)
        >>> Word([1, 2, -1]).substitute([b, a * b]).letters
        (2, 1)
        """
        out: list[int] = []
        names = None
        inv_cache: dict[int, tuple[int, ...]] = {}
        for x in self.letters:
            try:
                img = images[abs(x) - 1]
            except IndexError:
                raise ValueError(f"the word uses generator {abs(x)}, but the images given are "
                                 f"for generators 1..{len(images)}") from None
            if names is None and isinstance(img, Word):
                names = img.names
            seq = img.letters if isinstance(img, Word) else tuple(img)
            if x < 0:
                s = inv_cache.get(x)
                if s is None:
                    s = inv_cache[x] = tuple(-y for y in reversed(seq))
                seq = s
            for y in seq:
                if out and out[-1] == -y:
                    out.pop()
                else:
                    out.append(y)
        return Word._raw(tuple(out), names)

    def exponent_sums(self, num_generators: int) -> list[int]:
        """The image in Z^n: exponent sum of each generator."""
        v = [0] * num_generators
        for x in self.letters:
            if x > 0:
                v[x - 1] += 1
            else:
                v[-x - 1] -= 1
        return v

    def generators_used(self) -> set[int]:
        return {abs(x) - 1 for x in self.letters}

    def cyclically_reduced(self) -> "Word":
        return Word._raw(tuple(cyclic_reduce(self.letters)), self.names)

    def syllables(self) -> list[tuple[int, int]]:
        return syllables(self.letters)

    def with_names(self, names: Sequence[str] | None) -> "Word":
        return Word._raw(self.letters, tuple(names) if names is not None else None)

    # ------------------------------------------------------------ equality
    def __eq__(self, other: object) -> bool:
        if isinstance(other, Word):
            return self.letters == other.letters
        if isinstance(other, (tuple, list)):
            return self.letters == tuple(free_reduce(other))
        return NotImplemented

    def __hash__(self) -> int:
        if self._hash is None:
            self._hash = hash(self.letters)
        return self._hash

    # ---------------------------------------------------------------- text
    def name_of(self, i: int) -> str:
        if self.names is not None and i < len(self.names):
            return self.names[i]
        return default_name(i)

    def __str__(self) -> str:
        if not self.letters:
            return "<identity ...>"
        parts = []
        for g, e in syllables(self.letters):
            n = self.name_of(g)
            parts.append(n if e == 1 else f"{n}^{e}")
        return "*".join(parts)

    def __repr__(self) -> str:
        return f"Word({list(self.letters)!r})" if self.names is None else f"<word {self}>"

    def latex(self) -> str:
        """LaTeX with commutators and powers recognised (:mod:`braidlang.latex`)."""
        from .latex import latex_word
        return latex_word(self)

    def _repr_latex_(self) -> str:
        from .latex import word_repr_latex
        return word_repr_latex(self)

    # -------------------------------------------------------------- parsing
    @classmethod
    def parse(cls, text: str, names: Sequence[str] | None = None) -> "Word":
        """Read GAP-style text: products ``*``, quotients ``/``, powers ``^k``
        (and ``^(-k)``), conjugates ``a^b``, parentheses, ``Comm(a, b)``, ``F.3`` (generator 3,
        1-based, whatever the prefix), ``One(F)`` and ``<identity ...>``.
        Without ``names``, ``g1, g2, ...`` are understood.

        >>> print(Word.parse("a*b^-1*(a*b)^2", ["a", "b"]))
        a*b^-1*a*b*a*b
        >>> Word.parse("F.2^F.1 / F.2", ["x", "y"]).letters
        (-1, 2, 1, -2)
        >>> print(Word.parse("(a*b)^(-1)", ["a", "b"]))
        b^-1*a^-1
        """
        return _Parser(text, names).parse()


class WordSyntaxError(ValueError):
    """Bad GAP-style word text; the message gives the position."""


_TOKEN = re.compile(r"\s*(?:(<identity[^>]*>)|([A-Za-z_][A-Za-z0-9_]*(?:\.[0-9]+)?)|(-?[0-9]+)|(.))")


class _Parser:
    def __init__(self, text: str, names: Sequence[str] | None):
        self.text = text
        self.names = tuple(names) if names is not None else None
        self.index = {n: i for i, n in enumerate(self.names)} if self.names is not None else None
        self.toks: list[tuple[str, str, int]] = []
        pos = 0
        text = text.rstrip()
        while pos < len(text):
            m = _TOKEN.match(text, pos)
            if m is None:  # only trailing whitespace is left
                break
            kind = ("id" if m.group(1) else "name" if m.group(2) else "int" if m.group(3) else "op")
            val = m.group(1) or m.group(2) or m.group(3) or m.group(4)
            self.toks.append((kind, val, m.start(m.lastindex)))
            pos = m.end()
        self.i = 0

    def error(self, msg: str) -> WordSyntaxError:
        pos = self.toks[self.i][2] if self.i < len(self.toks) else len(self.text)
        return WordSyntaxError(f"{msg} at position {pos + 1} in {self.text!r}")

    def peek(self) -> tuple[str, str, int] | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def take(self, val: str | None = None) -> tuple[str, str, int]:
        t = self.peek()
        if t is None or (val is not None and t[1] != val):
            raise self.error(f"expected {val!r}" if val else "unexpected end")
        self.i += 1
        return t

    def parse(self) -> Word:
        if not self.toks:
            return Word((), self.names)
        w = self.product()
        if self.peek() is not None:
            raise self.error(f"unexpected {self.peek()[1]!r}")
        return w.with_names(self.names)

    def product(self) -> Word:
        w = self.power()
        while self.peek() is not None and self.peek()[1] in ("*", "/"):
            op = self.take()[1]
            v = self.power()
            w = w * v if op == "*" else w * v.inverse()
        return w

    def power(self) -> Word:
        w = self.atom()
        while self.peek() is not None and self.peek()[1] == "^":
            self.take()
            t = self.peek()
            if t is None:
                raise self.error("expected an exponent")
            if t[0] == "int":
                self.take()
                w = w ** int(t[1])
            elif t[1] == "-":  # "^ -1" with a space
                self.take()
                t = self.take()
                if t[0] != "int":
                    raise self.error("expected an integer after '-'")
                w = w ** (-int(t[1]))
            elif (e := self._bracketed_exponent()) is not None:  # GAP's "a^(-1)"
                w = w ** e
            else:
                w = w.conjugate(self.atom())
        return w

    def _bracketed_exponent(self) -> int | None:
        """An exponent in parentheses, ``(-1)`` or ``( - 2 )``, taken if it is
        one (else nothing is taken: ``a^(b*c)`` is a conjugate)."""
        toks, i = self.toks, self.i
        if i >= len(toks) or toks[i][1] != "(":
            return None
        j, sign = i + 1, 1
        if j < len(toks) and toks[j][1] == "-":
            j, sign = j + 1, -1
        if j + 1 < len(toks) and toks[j][0] == "int" and toks[j + 1][1] == ")":
            self.i = j + 2
            return sign * int(toks[j][1])
        return None

    def atom(self) -> Word:
        t = self.peek()
        if t is None:
            raise self.error("expected a word")
        kind, val, _ = t
        if kind == "id":
            self.take()
            return Word()
        if val == "(":
            self.take()
            w = self.product()
            self.take(")")
            return w
        if kind == "int" and val == "1":  # GAP accepts 1 for the identity in some places
            self.take()
            return Word()
        if kind == "name":
            self.take()
            if val in ("Comm", "One") and self.peek() is not None and self.peek()[1] == "(":
                self.take("(")
                if val == "One":
                    while self.peek() is not None and self.peek()[1] != ")":
                        self.take()
                    self.take(")")
                    return Word()
                a = self.product()
                self.take(",")
                b = self.product()
                self.take(")")
                return Word.commutator(a, b)
            if self.index is not None and val in self.index:
                return Word((self.index[val] + 1,))
            if "." in val:
                k = int(val.split(".")[1])
                if k < 1 or (self.names is not None and k > len(self.names)):
                    self.i -= 1
                    raise self.error(f"no generator {val}")
                return Word((k,))
            m = re.fullmatch(r"g([0-9]+)", val)
            if self.index is None and m and int(m.group(1)) >= 1:
                return Word((int(m.group(1)),))
            self.i -= 1
            raise self.error(f"unknown generator {val!r}")
        raise self.error(f"unexpected {val!r}")

"""The word problem, element orders and group orders of a presentation.

A braid group's presentation decides all three through its motions: a word is
the identity exactly when the product of its generators' loops is
null-homotopic (:func:`braidlang.homotopy.is_null_homotopic`, the RAAG
procedure of MATH.md 6).  That procedure rests on ``B_n(G)`` and ``P_n(G)``
being subgroups of a right-angled Artin group (Crisp-Wiest, Abrams), and
right-angled Artin groups are torsion-free: every element other than the
identity has infinite order, and the group is finite only when it is trivial.

Any other finitely presented group (``FreeGroup(2) / [...]`` in the language,
or a presentation read from GAP's text without motions) is Tietze-simplified
once (:mod:`braidlang.tietze`) and decided where that is possible: a free
group by free reduction; an element whose class in H_1 has infinite order
has infinite order; a group whose abelianization has a free part is
infinite; a small finite group by Todd-Coxeter coset enumeration of the
trivial subgroup (sympy), whose table is the regular action of the group on
itself.  Otherwise :class:`UndecidedError` says why.

>>> from braidlang.presentation import Presentation
>>> S3 = Presentation(["a", "b"], [[1, 1], [2, 2, 2], [1, 2, 1, 2]])
>>> size(S3), element_order(S3, [1, 2]), words_equal(S3, [1], [-1])
(6, 2, True)
>>> from braidlang import braid_group
>>> from braidlang.families import star
>>> B = braid_group(star(3), 2)
>>> size(B), element_order(B, [1]), words_equal(B, [1, -1], [])
(inf, inf, True)
"""
from __future__ import annotations

import math
from fractions import Fraction
from numbers import Integral
from typing import Sequence

from .presentation import Presentation, PresentationError
from .words import cyclic_key, cyclic_reduce, free_reduce

# Todd-Coxeter in pure Python: 20000 cosets of an infinite group take ~5 s
# (sympy 1.14, this machine), 5000 about one second
MAX_COSETS = 5000


class UndecidedError(PresentationError):
    """A question about a presentation that braidlang cannot settle."""


def has_motions(P: Presentation) -> bool:
    """Whether P is a braid group's presentation: a graph, and a loop on it
    for every generator (so its words are decided by homotopy)."""
    return P.graph is not None and all(g.motion is not None for g in P.generators)


def _letters(P: Presentation, w) -> tuple[int, ...]:
    """The letters of a word of P: a Word, a sequence of letters +-i (numpy's
    integers too) or GAP-style text in P's generator names (``"g1*g2^-1"``;
    iterating a string gave its characters, "'g' is not a letter")."""
    if isinstance(w, str):
        from .words import Word, WordSyntaxError
        try:
            return Word.parse(w, P.generator_names).letters
        except WordSyntaxError as e:
            raise PresentationError(f"cannot read the word: {e}") from None
    letters = tuple(getattr(w, "letters", w))
    n = P.num_generators
    for x in letters:
        if isinstance(x, bool) or not isinstance(x, Integral) or x == 0 or abs(x) > n:
            raise PresentationError(f"{x!r} is not a letter of this presentation: letters are "
                                    f"+-i for a generator i in 1..{n}" if n else
                                    f"{x!r} is not a letter: the presentation has no generators")
    return tuple(int(x) for x in letters)


def loop_of(P: Presentation, letters: Sequence[int]):
    """The product of the generators' loops for a word of a braid group's
    presentation (the empty word: the constant loop at the base)."""
    from .motion import Motion
    gens = P.generators
    base = P.base if P.base is not None else gens[0].motion.start
    m = Motion(P.graph, base, (), P.ordered)
    for x in letters:
        g = gens[abs(x) - 1].motion
        m = m * (g if x > 0 else g.inverse())
    return m


def _is_identity_loop(P: Presentation, letters: Sequence[int]) -> bool:
    from .homotopy import is_null_homotopic
    return not letters or is_null_homotopic(loop_of(P, letters))


def sympy_fp_group(k: int, relators: Sequence[Sequence[int]]) -> tuple:
    """sympy's ``FpGroup`` on generators x0 .. x(k-1) with these relators
    (letters +-(i+1)), and the function taking letters to its words.

    >>> G, word = sympy_fp_group(2, [[1, 1], [2, 2, 2], [1, 2, 1, 2]])
    >>> G.order(), word([1, -2])
    (6, x0*x1**-1)
    """
    from sympy.combinatorics.fp_groups import FpGroup
    from sympy.combinatorics.free_groups import free_group
    F, *xs = free_group(", ".join(f"x{i}" for i in range(k)))

    def word(letters: Sequence[int]):
        w = F.identity
        for a in letters:
            w = w * (xs[a - 1] if a > 0 else xs[-a - 1] ** -1)
        return w

    return FpGroup(F, [word(r) for r in relators]), word


class _CosetTable:
    """The regular action of a finite group on itself: the coset table of the
    trivial subgroup.  ``act(c, letters)`` is the coset c times the word."""

    def __init__(self, k: int, relators: Sequence[Sequence[int]], max_cosets: int, what: str,
                 invariants: str):
        G, word = sympy_fp_group(k, relators)
        try:
            C = G.coset_enumeration([], max_cosets=max_cosets)
        except ValueError:  # sympy's way of saying it gave up
            raise UndecidedError(
                f"cannot decide {what}: the group has finite abelianization {invariants}, and "
                f"Todd-Coxeter coset enumeration gave up after {max_cosets} cosets (it may be "
                f"infinite or just large)") from None
        C.compress()
        C.standardize()
        self.table = C.table
        # C.A lists each generator and its inverse: the column of each letter
        col = {gen: j for j, gen in enumerate(C.A)}
        self.column: dict[int, int] = {}
        for i in range(k):
            self.column[i + 1] = col[word([i + 1])]
            self.column[-(i + 1)] = col[word([-(i + 1)])]

    @property
    def size(self) -> int:
        return len(self.table)

    def act(self, c: int, letters: Sequence[int]) -> int:
        for x in letters:
            c = self.table[c][self.column[x]]
        return c


class _Simplified:
    """A group without motions, Tietze-simplified once (the same group on
    fewer generators: often a free group, decided by free reduction, or a
    smaller coset enumeration).  Kept on the presentation, whose relators do
    not change."""

    def __init__(self, P: Presentation):
        from .tietze import simplify
        rels, kept, subst = simplify(P.num_generators, [r.letters for r in P.relators])
        self.k = len(kept)
        self.relators = [tuple(r.letters) for r in rels]
        self.images = [tuple(w.letters) for w in subst]
        self._table: _CosetTable | None = None
        self._invariants: list[int] | None = None
        self._hermite: list[tuple[int, list[int]]] | None = None
        # the relators up to rotation and inversion, and their lengths
        reduced = [cyclic_reduce(r) for r in self.relators]
        self._keys = {cyclic_key(r) for r in reduced}
        self._lengths = sorted({len(r) for r in reduced if r})

    def image(self, letters: Sequence[int]) -> list[int]:
        """The word in the simplified generators, freely reduced."""
        out: list[int] = []
        for x in letters:
            img = self.images[abs(x) - 1]
            out.extend(img if x > 0 else (-y for y in reversed(img)))
        return free_reduce(out)

    @property
    def is_free(self) -> bool:
        return not self.relators

    def is_relator_power(self, w: Sequence[int]) -> bool:
        """Whether w is conjugate to a power of a relator or of its inverse
        (so trivial): cyclically reduced, it is u^j for a rotation u of one
        (b^6 with the relator b^3)."""
        c = tuple(cyclic_reduce(w))
        for n in self._lengths:
            if n > len(c):
                break
            if len(c) % n == 0 and c[:n] * (len(c) // n) == c and cyclic_key(c[:n]) in self._keys:
                return True
        return False

    def homology_order(self, letters: Sequence[int]) -> int | float:
        """The order of the word's class in H_1 = Z^k / (relator rows):
        1 when the word lies in the commutator subgroup, ``math.inf`` when
        its class has infinite order.  A word whose class is not trivial is
        not the identity, and the order of an element is a multiple of the
        order of its class."""
        v = _exponents(self.k, letters)
        if not any(v):
            return 1
        if self._hermite is None:
            self._hermite = _hermite_rows(self.k, self.relators)
        # reduced along the echelon Z-basis b_i of the relator lattice, v is
        # sum c_i b_i plus a rest: a rest means v is no rational combination
        # (infinite order); else d v is in the lattice iff every d c_i is an integer
        w = [Fraction(c) for c in v]
        d = 1
        for piv, b in self._hermite:
            if w[piv]:
                c = w[piv] / b[piv]
                d = d * c.denominator // math.gcd(d, c.denominator)
                w = [x - c * y for x, y in zip(w, b)]
        return math.inf if any(w) else d

    def invariants(self) -> list[int]:
        if self._invariants is None:
            self._invariants = Presentation([f"x{i}" for i in range(self.k)],
                                            self.relators).abelian_invariants()
        return self._invariants

    def table(self, max_cosets: int, what: str) -> _CosetTable:
        if self._table is None:
            inv = self.invariants()
            shown = "[ " + ", ".join(map(str, inv)) + " ]" if inv else "[  ]"
            if 0 in inv:
                raise UndecidedError(f"cannot decide {what}: the group is infinite (its "
                                     f"abelianization {shown} has a free part) and its "
                                     "generators carry no motions")
            self._table = _CosetTable(self.k, self.relators, max_cosets, what, shown)
        return self._table


def _hermite_rows(k: int, relators) -> list[tuple[int, list[int]]]:
    """An echelon Z-basis of the lattice spanned by the relators' exponent
    vectors: (pivot column, row) pairs, pivots increasing (integer row
    operations only, so the rows span the same lattice)."""
    rows = [row for row in (_exponents(k, r) for r in relators) if any(row)]
    basis = []
    col = 0
    while rows and col < k:
        with_col = [r for r in rows if r[col]]
        rest = [r for r in rows if not r[col]]
        while len(with_col) > 1:  # Euclid on the column
            with_col.sort(key=lambda r: abs(r[col]))
            a = with_col[0]
            nxt = [a]
            for r in with_col[1:]:
                q = r[col] // a[col]
                r = [x - q * y for x, y in zip(r, a)]
                (nxt if r[col] else rest).append(r)
            with_col = nxt
        if with_col:
            basis.append((col, with_col[0]))
        rows = [r for r in rest if any(r)]
        col += 1
    return basis


def _exponents(k: int, letters: Sequence[int]) -> list[int]:
    """The exponent sum of each of k generators in a word."""
    v = [0] * k
    for x in letters:
        v[abs(x) - 1] += 1 if x > 0 else -1
    return v


def _simplified(P: Presentation) -> _Simplified:
    S = getattr(P, "_word_problem", None)
    if S is None:
        S = P._word_problem = _Simplified(P)
    return S


def size(P: Presentation, max_cosets: int = MAX_COSETS) -> int | float:
    """The order of the group: an integer, or ``math.inf``.

    >>> size(Presentation(["a"], [[1] * 12]))
    12
    >>> size(Presentation(["a", "b"], [[1, 2, -1, -2]]))
    inf
    """
    if P.num_generators == 0:
        return 1
    if has_motions(P):
        # torsion-free: finite exactly when every generator is trivial
        trivial = all(_is_identity_loop(P, (i + 1,)) for i in range(P.num_generators))
        return 1 if trivial else math.inf
    S = _simplified(P)
    if S.k == 0:
        return 1
    if S.is_free or 0 in S.invariants():
        return math.inf
    return S.table(max_cosets, "the order of the group").size


def is_trivial(P: Presentation, max_cosets: int = MAX_COSETS) -> bool:
    """Whether the group has one element.

    >>> is_trivial(Presentation(["a", "b"], [[1, 2], [1, 2, 2]]))
    True
    """
    if not has_motions(P) and P.num_generators:
        S = _simplified(P)
        if S.k and S.invariants():
            return False  # a non-trivial abelianization: Z/2 * Z/2 is infinite, but not trivial
    return size(P, max_cosets) == 1


def is_abelian(P: Presentation, max_cosets: int = MAX_COSETS) -> bool:
    """Whether the group is abelian: every two generators commute (decided
    through the motions for a braid group; otherwise on the Tietze-simplified
    generators, by their relators or a coset table).

    >>> is_abelian(Presentation(["a", "b"], [[1, 2, -1, -2]]))
    True
    >>> is_abelian(Presentation(["a", "b"], [[1, 1], [2, 2, 2], [1, 2, 1, 2]]))   # S_3
    False
    """
    if has_motions(P):
        k = P.num_generators
        return all(_is_identity_loop(P, (i, j, -i, -j))
                   for i in range(1, k + 1) for j in range(i + 1, k + 1))
    S = _simplified(P)
    if S.is_free:
        return S.k <= 1
    commutators = [(i, j, -i, -j) for i in range(1, S.k + 1) for j in range(i + 1, S.k + 1)]
    if all(S.is_relator_power(c) for c in commutators):
        return True
    t = S.table(max_cosets, "whether the group is abelian")
    return all(t.act(0, c) == 0 for c in commutators)


def words_equal(P: Presentation, a, b, max_cosets: int = MAX_COSETS) -> bool:
    """Whether two words (Words, letter sequences or GAP-style text in the
    generator names) are the same element.

    >>> words_equal(Presentation(["a", "b"], [[1, 2, -1, -2]]), "a*b", "b*a")
    True
    >>> words_equal(Presentation(["a", "b"], []), [1, 2, -2], [1])
    True
    >>> words_equal(Presentation(["a", "b", "c"], [[1, 2, 3]]), [3], [-2, -1])   # c = (ab)^-1
    True
    """
    la, lb = _letters(P, a), _letters(P, b)
    quotient = free_reduce(la + tuple(-x for x in reversed(lb)))
    if not quotient:
        return True
    if has_motions(P):
        return _is_identity_loop(P, quotient)
    S = _simplified(P)
    w = S.image(quotient)
    if not w:
        return True
    if S.is_free or S.homology_order(w) != 1:
        return False  # a nontrivial reduced word of a free group, or not 1 in H_1
    if S.is_relator_power(w):
        return True  # a conjugate of a power of a relator
    return S.table(max_cosets, "whether these words are equal").act(0, w) == 0


def element_order(P: Presentation, w, max_cosets: int = MAX_COSETS) -> int | float:
    """The order of the element w: a positive integer, or ``math.inf``.

    >>> element_order(Presentation(["a"], [[1] * 6]), [1, 1])
    3
    """
    letters = free_reduce(_letters(P, w))
    if not letters:
        return 1
    if has_motions(P):
        return 1 if _is_identity_loop(P, letters) else math.inf
    S = _simplified(P)
    letters = S.image(letters)
    if not letters:
        return 1
    if S.is_free:
        return math.inf  # free groups are torsion-free
    d = S.homology_order(letters)
    if d == math.inf:
        return math.inf
    # the order is a multiple of d: it is d when w^d is freely trivial or a
    # conjugate of a relator (a^2 in Z/2 * Z/3, with no finite coset table)
    power = free_reduce(tuple(letters) * d)
    if not power or S.is_relator_power(power):
        return d
    t = S.table(max_cosets, "the order of the element")
    # the action is regular, so w's order is the length of the orbit of 1
    c, k = t.act(0, letters), 1
    while c != 0:
        c, k = t.act(c, letters), k + 1
    return k

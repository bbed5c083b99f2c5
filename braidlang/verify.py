"""Checking a presentation against its motions (issue 3, "Verification").

``verify(P)`` runs three checks on a :class:`~braidlang.presentation.Presentation`
whose generators carry motions:

1. every generator's motion is a valid loop at the base on ``P.graph``;
2. every relator, read as the product of generator motions (inverses for
   negative letters), is null-homotopic (the RAAG word problem,
   :func:`braidlang.homotopy.is_null_homotopic`);
3. the abelianization agrees with H_1 of the base component *through the
   motions*: the classes of the generators' loops generate H_1 and the
   abelian invariants agree, so the induced surjection from the
   abelianization onto H_1 is an isomorphism (finitely generated abelian
   groups are Hopfian).  H_1 comes from the Morse complex of Farley and
   Sabalka's discrete gradient (:class:`braidlang.homology.MorseHomology`):
   only the critical cells are listed and the loops flow to them, so the
   check runs on complexes of 10^8 cells (``method="squares"``: the squares
   modulo a spanning tree of the whole 1-skeleton, the old way, for
   comparison).  Cached per graph, n, ordered and base.

Check 3 is skipped, saying so, when ``max_cells`` is given and the complex
has more cells (there is no limit by default).

What a pass proves: the generators are loops at the base, the relators hold
in pi_1, and the abelianization maps isomorphically onto H_1.  It does *not*
prove the relators complete: a missing relator that H_1 does not see (a
commutator) leaves a presentation of a bigger group that still passes.  The
group of two robots, one on each of two disjoint triangles, is Z^2; the
free group on the same two loops passes as well (count homomorphisms to S_3,
``count_homomorphisms``, to tell such groups apart):

>>> from braidlang.graph import Graph
>>> from braidlang.groups import braid_group
>>> from braidlang.presentation import Presentation
>>> G = Graph.from_edges(list("abcxyz"), [("a", "b"), ("b", "c"), ("c", "a"),
...                                       ("x", "y"), ("y", "z"), ("z", "x")])
>>> B = braid_group(G, 2, discrete=True, base=["a", "x"])
>>> [str(r) for r in B.relators], verify(B).ok
(['g1*g2*g1^-1*g2^-1'], True)
>>> F = Presentation(B.generators, [], graph=B.graph, robots=2, base=B.base)
>>> verify(F).ok, B.count_homomorphisms("S3", onto=False), F.count_homomorphisms("S3", onto=False)
(True, 18, 36)

>>> from braidlang.families import star
>>> from braidlang.reference import cube_presentation
>>> r = verify(cube_presentation(star(4), 2))
>>> r.ok, [name for name, passed, _ in r.checks]
(True, ['generators are loops at the base', 'relators are null-homotopic', 'abelianization is H_1'])
"""
from __future__ import annotations

from dataclasses import dataclass, field

from .english import configuration, counted
from .motion import Motion, MotionError

MAX_CELLS: int | None = None  # no limit: the Morse complex is small where UD(G, n) is not


@dataclass
class VerificationReport:
    """The outcome of :func:`verify`: ``checks`` are ``(name, passed, detail)``;
    ``skipped`` names the checks that were not run (a check after a failed one
    counts as failed, one skipped for size as passed), shown as ``[skip]``."""

    checks: list[tuple[str, bool, str]] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)

    @property
    def ok(self) -> bool:
        return all(passed for _, passed, _ in self.checks)

    def __bool__(self) -> bool:
        return self.ok

    def add(self, name: str, passed: bool, detail: str) -> None:
        self.checks.append((name, bool(passed), detail))

    def skip(self, name: str, passed: bool, reason: str) -> None:
        self.add(name, passed, f"skipped: {reason}")
        self.skipped.append(name)

    def __str__(self) -> str:
        lines = [f"verification {'passed' if self.ok else 'FAILED'}"]
        for name, passed, detail in self.checks:
            mark = "skip" if name in self.skipped else "ok  " if passed else "FAIL"
            lines.append(f"  [{mark}] {name}: {detail}")
        return "\n".join(lines)

    def __repr__(self) -> str:
        bad = sum(1 for _, p, _ in self.checks if not p)
        return f"<verification report: {len(self.checks)} checks, {bad} failed>"


def _describe_invariants(inv: list[int]) -> str:
    """``Z^6 + Z/2`` for GAP's ``[ 0, 0, 0, 0, 0, 0, 2 ]``."""
    free = inv.count(0)
    parts = ([f"Z^{free}" if free > 1 else "Z"] if free else []) + [f"Z/{d}" for d in inv if d]
    return " + ".join(parts) if parts else "0"


def _letters(w) -> tuple[int, ...]:
    return tuple(w.letters) if hasattr(w, "letters") else tuple(int(x) for x in w)


def verify(presentation, *, max_cells: int | None = MAX_CELLS, method: str = "morse") -> VerificationReport:
    """Check a presentation with motions; see the module docstring."""
    if method not in ("morse", "squares"):
        raise ValueError(f"unknown method {method!r}: use 'morse' or 'squares'")
    if max_cells is not None and (isinstance(max_cells, bool) or not isinstance(max_cells, int)
                                  or max_cells < 0):
        raise ValueError(f"max_cells must be an integer >= 0 or None, not {max_cells!r}")
    P = presentation
    report = VerificationReport()
    graph = P.graph
    gens = P.generators
    motions: list[Motion | None] = [g.motion for g in gens]

    # 1. generators are loops at the base
    problems = []
    base_idx = None
    if graph is None:
        problems.append("the presentation has no graph")
    elif P.base is None:
        problems.append("the presentation has no base configuration")
    else:
        try:
            base_idx = Motion(graph, P.base, (), P.ordered).start_idx
        except (MotionError, ValueError) as err:
            problems.append(f"bad base configuration {configuration(P.base)}: {err}")
        else:
            # robots = 0 means "not said"; otherwise the base must agree, or
            # check 3 would build the space of another number of robots
            if P.robots and len(base_idx) != P.robots:
                problems.append(f"the base configuration {configuration(P.base)} has "
                                f"{counted(len(base_idx), 'robot')}, but the presentation is of "
                                f"{counted(P.robots, 'robot')}")
                base_idx = None
    if not problems:
        for g, m in zip(gens, motions):
            if m is None:
                problems.append(f"{g.name} has no motion")
                continue
            if m.graph != graph:
                problems.append(f"{g.name}'s motion lives on another graph")
                continue
            if m.ordered != P.ordered:
                problems.append(f"{g.name}'s motion is {'ordered' if m.ordered else 'unordered'}")
                continue
            try:
                m.validate()
            except MotionError as err:
                problems.append(f"{g.name}: {err}")
                continue
            if m.start_idx != base_idx or m.end_idx != base_idx:
                problems.append(f"{g.name} runs from {configuration(m.start)} to {configuration(m.end)}, "
                                f"not a loop at {configuration(P.base)}")
    loops_ok = not problems
    at = configuration(P.base or ())
    report.add("generators are loops at the base", loops_ok,
               (f"the generator motion is a valid loop at {at}" if len(gens) == 1 else
                f"there are no generators (base {at})" if not gens else
                f"all {len(gens)} generator motions are valid loops at {at}")
               if loops_ok else "; ".join(problems[:5]) + (" ..." if len(problems) > 5 else ""))
    if not loops_ok:
        report.skip("relators are null-homotopic", False, "the generators are not loops at the base")
        report.skip("abelianization is H_1", False, "the generators are not loops at the base")
        return report

    # 2. relators are null-homotopic, 3. abelianization = H_1
    from .progress import progress
    with progress("verify", total=P.num_relators) as bar:  # long on big groups: show it
        bar.set_message("relators")
        bad = _relators_not_null_homotopic(P, graph, motions, bar)
        report.add("relators are null-homotopic", not bad,
                   ("the relator is null-homotopic as a motion" if P.num_relators == 1 else
                    "there are no relators" if not P.num_relators else
                    f"all {P.num_relators} relators are null-homotopic as motions") if not bad
                   else "; ".join(bad[:5]) + (" ..." if len(bad) > 5 else ""))
        _check_homology(P, report, graph, motions, base_idx, max_cells, method, bar)
    return report


def _relators_not_null_homotopic(P, graph, motions, bar) -> list[str]:
    """What is wrong with the relators: those whose product of generator
    motions is not null-homotopic.

    The generators are loops at the base (checked before), so a relator's
    product of them is one too: its letters go straight into the RAAG pile
    (is_null_homotopic's test), linear in the total length, without building
    and re-running a Motion per relator (that was a third of verify() on
    B_5(K_5)).  Free cancellation first, at the junctions of the generators'
    words only (each word is reduced already; the rest is copied at C speed):
    the generators are conjugates by tree paths from the base, so a third to
    two thirds of the letters cancel before the pile, whose push costs a
    neighbour scan (B_2 of a 300-edge graph: 4.95 -> 1.65 million pushes)."""
    from .homotopy import Pile
    words = [list(m.word) for m in motions]
    inverses: dict[int, list[int]] = {}
    bad = []
    for r_i, r in enumerate(P.relators):
        bar.advance()
        reduced: list[int] = []
        for x in _letters(r):
            i = abs(x) - 1
            if x > 0:
                w = words[i]
            else:
                w = inverses.get(i)
                if w is None:
                    w = inverses[i] = [-y for y in reversed(words[i])]
            j = 0
            while reduced and j < len(w) and reduced[-1] == -w[j]:
                reduced.pop()
                j += 1
            reduced.extend(w[j:] if j else w)
        if not reduced:
            continue
        if not Pile(graph).extend(reduced).is_empty():
            bad.append(f"relator {r_i + 1} ({r}) is not null-homotopic")
    return bad


def _check_homology(P, report: VerificationReport, graph, motions, base_idx, max_cells, method,
                    bar) -> None:
    """Check 3: the abelianization is H_1 of the base component, through the motions."""
    from .configuration_space import ConfigurationSpace
    space = ConfigurationSpace(graph, len(base_idx), P.ordered)  # = P.robots (check 1)
    if max_cells is not None:
        size = space.num_cells()
        if size > max_cells:
            report.skip("abelianization is H_1", True, f"complex too large ({size} cells > {max_cells})")
            return
    bar.total = None  # the number of critical squares is known once they are found
    bar.update(0, message="H_1 from the Morse complex" if method == "morse" else "H_1")
    H = _homology(space, base_idx, method, bar)
    inv_p = P.abelian_invariants()
    same = inv_p == H.invariants
    bar.update(0, total=len(motions), message="the generators' classes")
    gen_ok = H.generated_by(motions, bar)
    if method == "morse":
        c0, c1, c2 = H.num_critical
        source = (f"the Morse complex ({counted(c0, 'critical configuration')}, "
                  f"{counted(c1, 'critical 1-cell')}, {counted(c2, 'critical square')})")
    else:
        source = (f"the chain complex ({counted(H.num_configs, 'configuration')}, "
                  f"{counted(H.num_cells, '1-cell')}, {counted(H.num_squares, 'square')})")
    detail = (f"H_1 = {_describe_invariants(H.invariants)} from {source}; the abelianization is "
              f"{_describe_invariants(inv_p)}" + ("" if same else f", not {_describe_invariants(H.invariants)}")
              + ("; the generators' classes generate H_1" if gen_ok
                 else "; the generators' classes do NOT generate H_1"))
    report.add("abelianization is H_1", same and gen_ok, detail)


class _ChainH1:
    """H_1 of the base component from its 2-skeleton: Z^(non-tree 1-cells)
    modulo the squares' boundaries.  Only what verify needs: the invariants,
    and whether given loops generate (the quotient by their classes as well is
    0).  Both are sparse Smith forms (braidlang.abelian); FirstHomology also
    keeps Smith transforms to name classes, which costs 25x more on UD(K_5, 4)
    (2.9 s against 0.1 s)."""

    def __init__(self, space, base_idx):
        from .abelian import abelian_invariants
        S = self.skeleton = space.two_skeleton(base_idx)
        from .homology import cycle_columns
        self.column, self.ncols = column, ncols = cycle_columns(S)
        self.rows = [r for r in (self._vector(sq) for sq in S.squares) if r]
        self.invariants = abelian_invariants(ncols, self.rows)
        self.num_configs, self.num_cells, self.num_squares = len(S.configs), S.num_cells, len(S.squares)

    def _vector(self, signed_cells) -> dict[int, int]:
        from .homology import chain_vector
        return chain_vector(signed_cells, self.column)

    def generated_by(self, loops, bar=None) -> bool:
        from .abelian import smith_invariants
        if self.ncols == 0:
            return True
        gens = []
        for m in loops:
            if bar is not None:
                bar.advance()
            gens.append(self._vector(self.skeleton.cells_of(0, m.word)))
        inv, free = smith_invariants(self.rows + [g for g in gens if g], self.ncols)
        return not inv and free == 0


# one H_1 per (graph, robots, ordered, base): verifying a presentation
# and then its simplification, or several on one graph, builds it once (and
# reuses the flows of the cells the loops pass through)
_CACHE: dict = {}
_CACHE_SIZE = 4


def _homology(space, base_idx, method: str = "morse", bar=None):
    # keyed by the base configuration itself (a presentation and its
    # simplification share it; finding its component would cost a search)
    key = (space.graph, space.n, space.ordered, tuple(base_idx), method)
    H = _CACHE.get(key)
    if H is None:
        if len(_CACHE) >= _CACHE_SIZE:
            _CACHE.pop(next(iter(_CACHE)))
        if method == "morse":
            from .homology import MorseHomology
            H = MorseHomology(space, base=base_idx, bar=bar)
        else:
            H = _ChainH1(space, base_idx)
        _CACHE[key] = H
    return H

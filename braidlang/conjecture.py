"""The paper's Problem 2 (``subs:OpenProblems``): if ``B_n(G)`` has a presentation
whose relators are all commutators, can G be built as in ``lem:ChooseEdge``?

* :func:`is_commutator` decides whether a free-group word is a commutator
  [x, y] by Wicks' theorem: a cyclically reduced word is a commutator iff some
  cyclic permutation of it is, letter for letter, ``A B C A^-1 B^-1 C^-1``
  (A, B, C possibly empty) with no cancellation.
* :func:`search_commutator_presentation` runs the engine along several
  construction orders and returns the first simplified presentation whose
  relators are all commutators.  Such a presentation has free abelianization of
  rank = number of generators, so torsion in H_1 (non-planar graphs) answers
  "none" at once.
* :func:`conjecture_table` compares both questions over small graphs.

What it finds (``python bench/conjecture.py --max-vertices 7``): for n = 2 every
planar atlas graph up to 7 vertices gets an all-commutator presentation and
every non-planar one has torsion; every buildable graph is found; but five
planar graphs are found and not buildable, first the octahedron (4-regular,
so every edge h leaves two triangles through all other vertices in
``G - Nbhd(h)``).  Its reference presentation (non-tree 1-cells and squares of
``UD``, no engine) is all commutators too, so the conjecture fails as stated.

>>> is_commutator([1, 2, -1, -2]), is_commutator([1, 1, -1]), is_commutator([1, 2, 3, -1, -2, -3])
(True, False, True)
>>> is_commutator([1, 2, -1, -2, 1, 2, -1, -2])       # [a,b]^2 is not a commutator
False
"""
from __future__ import annotations

import random
from collections import deque
from dataclasses import dataclass, field
from typing import Sequence

from .graph import Graph
from .words import Word, cyclic_reduce, free_reduce


def _letters(w) -> list[int]:
    return list(w.letters) if isinstance(w, Word) else [int(x) for x in w]


def commutator_form(word) -> tuple[int, tuple[int, ...], tuple[int, ...], tuple[int, ...]] | None:
    """A witness for Wicks' theorem: (rotation r, A, B, C) such that the cyclic
    reduction of ``word`` rotated left by r is ``A B C A^-1 B^-1 C^-1``; None if
    the word is not a commutator.  Then the word is conjugate to
    ``[A B, C A^-1]``.

    >>> commutator_form([2, -1, -2, 1])
    (0, (), (2,), (-1,))
    """
    w = cyclic_reduce(free_reduce(_letters(word)))
    L = len(w)
    if L == 0:
        return (0, (), (), ())
    if L % 2:
        return None
    sums: dict[int, int] = {}
    for x in w:
        sums[abs(x)] = sums.get(abs(x), 0) + (1 if x > 0 else -1)
    if any(sums.values()):
        return None
    half = L // 2
    for r in range(L):
        v = w[r:] + w[:r]
        first, second = v[:half], v[half:]
        for a in range(half + 1):
            # second must start with A^-1: inverse of first[:a]
            if not all(second[i] == -first[a - 1 - i] for i in range(a)):
                continue
            for b in range(half - a + 1):
                c = half - a - b
                B, C = first[a:a + b], first[a + b:]
                if all(second[a + i] == -B[b - 1 - i] for i in range(b)) and \
                        all(second[a + b + i] == -C[c - 1 - i] for i in range(c)):
                    return (r, tuple(first[:a]), tuple(B), tuple(C))
    return None


def is_commutator(word) -> bool:
    """Whether a word (a :class:`Word` or letters ``+-(i+1)``) is a commutator
    ``x y x^-1 y^-1`` of two elements of the free group (Wicks' theorem).

    >>> is_commutator([1, 2, -1, -2, 3, 4, -3, -4])      # a product of two is not one
    False
    >>> is_commutator([])
    True
    """
    return commutator_form(word) is not None


def all_commutators(presentation) -> bool:
    """Whether every relator of a presentation is a commutator in the free group
    on its generators.

    >>> from braidlang.presentation import Presentation
    >>> all_commutators(Presentation(["a", "b", "c"], [[1, 2, -1, -2], [1, 3, -1, -3]]))
    True
    """
    return all(is_commutator(r) for r in presentation.relators)


def commutator_tietze(presentation, rounds: int = 8):
    """The same group with each non-commutator relator r replaced, where one
    exists, by the shortest commutator among ``r' s'`` (r', s' cyclic
    permutations of r and of another relator or its inverse), else by the
    shortest such product if it is shorter than r, for up to ``rounds`` rounds:
    Tietze moves (r' s' is a consequence of the relators and gives r back), so
    generators, motions and rewriter stay.  A relator ``t X t^-1 Y^-1`` of a
    cylinder is a commutator only when the words X and Y agree; where they
    differ by a consequence of the other relators, this move removes the
    difference.  (For two robots the engine takes the stable letter of the
    proof of ``pro:2pointGroupsUnordered`` when its words differ, so its raw
    relators on graphs built as in ``lem:ChooseEdge`` are commutators already;
    this is for other presentations.)  Returns None unless every relator ends
    up a commutator.

    >>> from braidlang.presentation import Presentation
    >>> # t conjugates a to a*[a, b], which is a in the group: not a commutator word
    >>> P = Presentation(["a", "b", "t"], ["a*b*a^-1*b^-1", "t*a*t^-1*b*a*b^-1*a^-2"])
    >>> all_commutators(P), [str(r) for r in commutator_tietze(P).relators]
    (False, ['a*b*a^-1*b^-1', 'a^-1*t*a*t^-1'])
    """
    from .presentation import Presentation

    rels = [list(cyclic_reduce(free_reduce(_letters(r)))) for r in presentation.relators]
    changed = True
    while changed and rounds > 0 and not all(is_commutator(r) for r in rels):
        rounds -= 1
        changed = False
        for i, r in enumerate(rels):
            if is_commutator(r):
                continue
            best, shorter = None, r
            for j, s in enumerate(rels):
                if j == i or not s:
                    continue
                for s2 in (s, [-x for x in reversed(s)]):
                    for a in range(len(r)):
                        for b in range(len(s2)):
                            w = list(cyclic_reduce(free_reduce(r[a:] + r[:a] + s2[b:] + s2[:b])))
                            if len(w) < len(shorter):
                                shorter = w
                            if (best is None or len(w) < len(best)) and is_commutator(w):
                                best = w
            # no commutator yet: keep the shortest product, the next round goes on from it
            if best is not None or shorter is not r:
                rels[i] = best if best is not None else shorter
                changed = True
    if not all(is_commutator(r) for r in rels):
        return None
    P = presentation
    Q = Presentation(P.generators, [r for r in rels if r], graph=P.graph, robots=P.robots,
                     ordered=P.ordered, base=P.base, rewriter=P.rewriter,
                     trace=list(P.trace) + ["relators made commutators by Tietze moves "
                                            "(each multiplied by a conjugate of another)"],
                     method=P.method, notes=P.notes)
    Q._substitution = getattr(P, "_substitution", None)
    return Q


# -------------------------------------------------------------- search
def _bfs_tree_order(G: Graph, root: int, rng: random.Random | None) -> list[int]:
    seen = {root}
    q = deque([root])
    tree: list[int] = []
    intree = set()
    while q:
        v = q.popleft()
        inc = sorted(set(G.incident[v]))
        if rng is not None:
            rng.shuffle(inc)
        for k in inc:
            c = G.other_end(k, v)
            if c not in seen:
                seen.add(c)
                intree.add(k)
                tree.append(k)
                q.append(c)
    rest = [k for k in range(G.num_edges) if k not in intree]
    if rng is not None:
        rng.shuffle(rest)
    return tree + rest


def candidate_orders(G: Graph, tries: int = 12, seed: int = 0) -> list[tuple[str, list[int]]]:
    """Construction orders to try, as (label, edge order): the order of
    ``lem:ChooseEdge`` if there is one, BFS spanning trees from each root with
    the cycle-closing edges in index order, then random ones.

    >>> from braidlang.families import cycle
    >>> [lab for lab, _ in candidate_orders(cycle(3), tries=3)]
    ['lem:ChooseEdge', 'BFS tree from 1', 'BFS tree from 3']
    """
    from .light_planar import build_as_in_choose_edge

    out: list[tuple[str, list[int]]] = []
    seen: set[tuple[int, ...]] = set()

    def add(label: str, order: list[int]) -> None:
        if tuple(order) not in seen and len(out) < tries:
            seen.add(tuple(order))
            out.append((label, order))

    try:
        b = build_as_in_choose_edge(G)
    except ValueError:
        b = None
    if b is not None:
        add("lem:ChooseEdge", list(b.tree) + list(b.order))
    for r in range(G.num_vertices):
        add(f"BFS tree from {G.name(r)}", _bfs_tree_order(G, r, None))
    rng = random.Random(seed)
    attempts = 0
    while len(out) < tries and attempts < 4 * tries:
        attempts += 1
        add(f"random order {attempts}", _bfs_tree_order(G, rng.randrange(G.num_vertices), rng))
    return out


@dataclass
class SearchResult:
    """What :func:`search_commutator_presentation` did: ``presentation`` is the
    first all-commutator one (None if none), ``order_label`` how it was built,
    ``tried`` the labels tried, ``reason`` why the search stopped."""

    presentation: object
    order_label: str = ""
    tried: list[str] = field(default_factory=list)
    reason: str = ""
    h1: list[int] = field(default_factory=list)

    def __bool__(self) -> bool:
        return self.presentation is not None


def search_commutator_presentation(G: Graph, n: int = 2, tries: int = 12, seed: int = 0,
                                   detail: bool = False):
    """The first presentation of the topological ``B_n(G)`` with only commutator
    relators, over :func:`candidate_orders` (each run through the engine and
    Tietze-simplified; the raw one counts too), or None.  With ``detail=True`` a
    :class:`SearchResult` instead.

    >>> from braidlang.families import complete_graph
    >>> search_commutator_presentation(complete_graph(4)).num_relators     # B_2(K_4) is free
    0
    >>> search_commutator_presentation(complete_graph(5), detail=True).reason
    'H_1 has torsion [ 2 ]: no presentation has only commutator relators'
    """
    from .groups import braid_group
    from .presentation import gap_list

    H = G if n <= 2 and G.is_simple() else G.smallest_subdivision(n)
    res = SearchResult(None)
    first = None
    for label, order in candidate_orders(H, tries, seed):
        P = braid_group(H, n, discrete=True, order=order)
        if first is None:
            inv = P.abelian_invariants()
            res.h1 = inv
            tors = [x for x in inv if x]
            if tors:
                res.reason = (f"H_1 has torsion {gap_list(tors)}: no presentation has only "
                              "commutator relators")
                return res if detail else None
            first = P
        res.tried.append(label)
        for Q in (P, P.simplified()):
            if all_commutators(Q):
                res.presentation, res.order_label = Q, label
                res.reason = "found"
                return res if detail else Q
    res.reason = f"none among {len(res.tried)} orders"
    return res if detail else None


# --------------------------------------------------------------- table
@dataclass
class Row:
    """One graph of :func:`conjecture_table`."""

    index: int                     # networkx graph atlas index
    vertices: int
    edges: list[tuple[int, int]]
    planar: bool
    light: bool | None             # None: not planar (lightness is for planar graphs)
    buildable: bool
    found: bool
    h1: list[int]
    order_label: str = ""
    buildable_smoothed: bool | None = None   # the same for G with degree-2 vertices dissolved
    verified: bool | None = None   # verify() of a found presentation (counterexamples only)
    # counterexamples only: the reference presentation (pi_1 of the cube complex:
    # non-tree 1-cells and squares, independent of the engine) is all commutators too
    reference_commutators: bool | None = None

    @property
    def counterexample(self) -> bool:
        """Found but not buildable: against the conjecture."""
        return self.found and not self.buildable

    @property
    def counterexample_up_to_subdivision(self) -> bool:
        """Found, and not even the smoothed graph (homeomorphic, same B_2) is buildable."""
        return self.found and not self.buildable_smoothed

    @property
    def gap(self) -> bool:
        """Buildable but not found: against pro:2pointGroupsUnordered (or the search)."""
        return self.buildable and not self.found


def atlas_graphs(max_vertices: int, min_degree3: bool = True) -> list[tuple[int, Graph]]:
    """Connected simple graphs of the networkx atlas with at most ``max_vertices``
    (<= 7) vertices, as (atlas index, Graph with vertices "0".."k-1"); by default
    only those with a vertex of degree >= 3 (paths and cycles: B_2 is trivial or
    Z, both questions answer yes)."""
    import networkx as nx

    if max_vertices > 7:
        raise ValueError("the networkx graph atlas stops at 7 vertices")
    out = []
    for i, g in enumerate(nx.graph_atlas_g()):
        if g.number_of_nodes() > max_vertices:
            break
        if g.number_of_nodes() < 2 or not nx.is_connected(g):
            continue
        if min_degree3 and max((d for _, d in g.degree()), default=0) < 3:
            continue
        G = Graph.from_edges([str(v) for v in g.nodes], [(str(a), str(b)) for a, b in g.edges])
        out.append((i, G))
    return out


def conjecture_table(max_vertices: int, n: int = 2, tries: int = 12, check: bool = True,
                     progress=None, paths_and_cycles: bool = False) -> list[Row]:
    """For every graph of :func:`atlas_graphs`: buildable as in ``lem:ChooseEdge``,
    an all-commutator presentation of ``B_n`` found, H_1 (GAP format).  Found but
    not buildable rows are checked with :func:`braidlang.verify.verify` when
    ``check``; ``paths_and_cycles`` includes the graphs of maximal degree <= 2.

    >>> rows = conjecture_table(4)
    >>> [(r.edges, r.buildable, r.found, r.h1) for r in rows][:2]
    [([(0, 3), (1, 3), (2, 3)], True, True, [0]), ([(0, 3), (1, 2), (1, 3), (2, 3)], True, True, [0, 0])]
    """
    from .light_planar import is_buildable, is_light, smoothed

    rows = []
    for idx, G in atlas_graphs(max_vertices, min_degree3=not paths_and_cycles):
        planar = G.is_planar()
        buildable = is_buildable(G)
        r = search_commutator_presentation(G, n, tries, detail=True)
        row = Row(idx, G.num_vertices, [tuple(int(x) for x in e) for e in G.edges], planar,
                  is_light(G) if planar else None, buildable, bool(r), r.h1, r.order_label)
        S = smoothed(G)
        row.buildable_smoothed = buildable if S.num_edges == G.num_edges else is_buildable(S)
        if check and row.counterexample:
            from .reference import cube_presentation
            from .verify import verify
            row.verified = verify(r.presentation).ok
            row.reference_commutators = all_commutators(cube_presentation(r.presentation.graph, n))
        rows.append(row)
        if progress is not None:
            progress(row)
    return rows


def format_table(rows: Sequence[Row]) -> str:
    """The table as text, one graph a line, disagreements marked."""
    from .presentation import gap_list

    lines = ["atlas  V  planar light buildable smoothed found  H_1                 edges"]
    for r in rows:
        mark = "  <- COUNTEREXAMPLE?" if r.counterexample else ("  <- not found" if r.gap else "")
        light = "-" if r.light is None else ("yes" if r.light else "no")
        lines.append(f"G{r.index:<5} {r.vertices}  {'yes' if r.planar else 'no ':<6} {light:<5} "
                     f"{'yes' if r.buildable else 'no':<9} {'yes' if r.buildable_smoothed else 'no':<8} "
                     f"{'yes' if r.found else 'no':<5}  "
                     f"{gap_list(r.h1):<19} {r.edges}{mark}")
    return "\n".join(lines)


def summary(rows: Sequence[Row]) -> dict:
    """Counts of the table's answers."""
    return {
        "graphs": len(rows),
        "buildable": sum(r.buildable for r in rows),
        "found": sum(r.found for r in rows),
        "both": sum(r.buildable and r.found for r in rows),
        "counterexamples": [r.index for r in rows if r.counterexample],
        "counterexamples_up_to_subdivision": [r.index for r in rows
                                              if r.counterexample_up_to_subdivision],
        "buildable_not_found": [r.index for r in rows if r.gap],
        "light_not_buildable": [r.index for r in rows if r.light and not r.buildable],
        "buildable_not_light": [r.index for r in rows if r.buildable and r.light is False],
    }

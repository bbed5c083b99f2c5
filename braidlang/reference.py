"""The reference presentation (``method="cube"``): pi_1 of a component of
``UD(G, n)`` or ``OD(G, n)`` read off the cube complex itself.

1. Build the 1-skeleton and the squares (2-cubes) of the component of the base.
2. Collapse free faces: a 1-cell lying on exactly one square (counted with
   multiplicity) is removed together with that square, with a queue, and we
   remember the other three sides of the square.  This is a homotopy
   equivalence and removes most squares before any Tietze work.
3. A BFS spanning tree of what remains; the generators are the remaining
   non-tree 1-cells (tree path from the base, the 1-cell, tree path back) and
   the relators are the remaining squares read as words.
4. Rewriting a loop: each step is a 1-cell; a tree cell reads as nothing, a
   generator cell as its generator, a collapsed cell as the word of the other
   three sides of its square.  Those words are computed once, in reverse
   collapse order: the sides of the square of a cell collapsed at time t were
   never collapsed before t, so every word needed is known when it is used.

The result is Tietze-simplified (:meth:`Presentation.simplified`), which keeps
the surviving generators' motions and composes the rewriter with the
substitution for the eliminated ones.

>>> from braidlang.families import star
>>> P = cube_presentation(star(3), 2)      # B_2 of the triod is Z
>>> P.num_generators, P.num_relators, P.abelian_invariants()
(1, 0, [0])
>>> g = P.motion(0)
>>> g.is_loop, P.rewrite(g ** 3).letters
(True, (1, 1, 1))
"""
from __future__ import annotations

from collections import deque
from typing import Iterable

from .configuration_space import ConfigurationSpace, TwoSkeleton
from .english import counted
from .graph import Graph
from .motion import Motion, MotionError
from .presentation import Generator, Presentation
from .progress import progress, track
from .words import Word, free_reduce


class CubeComplexPresentation:
    """The unsimplified reference presentation and the data behind it.

    ``generator_cells[i]`` is the 1-cell of generator i, ``relators`` are lists
    of letters, ``images[c]`` is the word (a tuple of letters) of 1-cell c.

    >>> from braidlang.families import cycle
    >>> R = CubeComplexPresentation(ConfigurationSpace(cycle(4), 2))
    >>> len(R.generator_cells), R.relators, R.collapsed
    (1, [], 2)
    """

    def __init__(self, space: ConfigurationSpace, base: Iterable | None = None):
        self.space = space
        S = self.skeleton = space.two_skeleton(base)
        self.base = S.configs[0]
        ncells = S.num_cells
        alive_sq = [True] * len(S.squares)
        count = [0] * ncells  # squares on each 1-cell, with multiplicity
        # the sum of the ids of those squares: when one is left, it *is* its id
        total = [0] * ncells
        for q, sq in enumerate(S.squares):
            for s in sq:
                c = abs(s) - 1
                count[c] += 1
                total[c] += q
        removed = [False] * ncells
        order: list[tuple[int, int]] = []  # (collapsed cell, its square) in collapse order
        queue = deque(c for c in range(ncells) if count[c] == 1)
        with progress("collapsing squares", total=len(S.squares)) as bar:  # stderr, terminals only
            while queue:
                c = queue.popleft()
                if count[c] != 1 or removed[c]:
                    continue
                q = total[c]
                alive_sq[q] = False
                removed[c] = True
                order.append((c, q))
                bar.advance()
                for s in S.squares[q]:
                    d = abs(s) - 1
                    count[d] -= 1
                    total[d] -= q
                    if count[d] == 1 and not removed[d]:
                        queue.append(d)
        self.collapsed = len(order)
        self.parent = parent = S.spanning_tree([not r for r in removed])
        in_tree = [False] * ncells
        for s in parent[1:]:
            in_tree[abs(s) - 1] = True
        images: list[tuple[int, ...] | None] = [None] * ncells
        self.generator_cells: list[int] = []
        for c in range(ncells):
            if removed[c]:
                continue
            if in_tree[c]:
                images[c] = ()
            else:
                self.generator_cells.append(c)
                images[c] = (len(self.generator_cells),)
        for c, q in track(reversed(order), "collapsed 1-cells", total=len(order)):
            sq = S.squares[q]
            i = next(t for t in range(4) if abs(sq[t]) - 1 == c)
            rest = [sq[(i + 1) % 4], sq[(i + 2) % 4], sq[(i + 3) % 4]]
            # boundary b_i b_{i+1} b_{i+2} b_{i+3} = 1, so b_i = (b_{i+1} b_{i+2} b_{i+3})^-1
            w = _read(images, rest)
            images[c] = tuple(w) if sq[i] < 0 else tuple(-x for x in reversed(w))
        self.images = images
        self.relators: list[list[int]] = [free_reduce(_read(images, sq))
                                          for q, sq in enumerate(S.squares) if alive_sq[q]]
        self.num_squares = len(S.squares)

    def generator_motion(self, i: int) -> Motion:
        """The loop of generator i: tree path, its 1-cell, tree path back."""
        S = self.skeleton
        c = self.generator_cells[i]
        word = (S.tree_path(self.parent, S.tail[c]) + [S.letter[c]]
                + [-x for x in reversed(S.tree_path(self.parent, S.head[c]))])
        return Motion(self.space.graph, self.base, word, self.space.ordered, check=False)

    def rewrite(self, loop: Motion) -> list[int]:
        """The letters (in the unsimplified generators) of a loop at the base."""
        if loop.start_idx != self.base:
            raise MotionError("the loop does not start at the base configuration")
        return _read(self.images, self.skeleton.cells_of(0, loop.word))

    def max_image_length(self) -> int:
        """The longest word of a 1-cell (collapsing makes these grow)."""
        return max((len(w) for w in self.images if w is not None), default=0)


def _read(images, signed_cells) -> list[int]:
    out: list[int] = []
    for s in signed_cells:
        w = images[abs(s) - 1]
        seq = w if s > 0 else [-x for x in reversed(w)]
        for x in seq:  # free reduction as we go keeps collapsed words short
            if out and out[-1] == -x:
                out.pop()
            else:
                out.append(x)
    return out


def cube_presentation(graph: Graph, n: int, ordered: bool = False, base: Iterable | None = None,
                      *, simplify: bool = True) -> Presentation:
    """pi_1 of the component of ``base`` in ``UD(G, n)`` (``OD`` when ``ordered``),
    with generators as motions and a rewriter, Tietze-simplified unless
    ``simplify=False``.  ``base`` defaults to robots at the first n vertices.

    >>> from braidlang.families import complete_graph
    >>> P = cube_presentation(complete_graph(5), 2)     # a closed non-orientable surface
    >>> P.abelian_invariants()
    [0, 0, 0, 0, 0, 0, 2]
    """
    space = ConfigurationSpace(graph, n, ordered)
    R = CubeComplexPresentation(space, base)
    S = R.skeleton
    names = graph.vertices
    gens = []
    for i, c in enumerate(R.generator_cells):
        gens.append(Generator(f"g{i + 1}", R.generator_motion(i),
                              "reference loop through the 1-cell: " + S.describe_cell(c)))
    kind = "OD" if ordered else "UD"
    trace = [f"cube complex: component of {[names[v] for v in R.base]} in {kind}(G, {n}) has "
             f"{len(S.configs)} configurations, {S.num_cells} 1-cells, {R.num_squares} squares",
             f"collapsed {R.collapsed} free faces; spanning tree of {len(S.configs) - 1} 1-cells; "
             f"{counted(len(gens), 'generator')}, {counted(len(R.relators), 'relator')}"]
    P = Presentation(gens, R.relators, graph=graph, robots=n, ordered=ordered,
                     base=tuple(names[v] for v in R.base), rewriter=R.rewrite, trace=trace,
                     method="cube", notes=R)
    return P.simplified() if simplify else P


def braid_group_cube(graph: Graph, n: int, ordered: bool = False) -> Presentation:
    """The entry point for ``braid_group(G, n, discrete=True, method="cube")``:
    the braid group (pure when ``ordered``) of exactly the graph given, at the
    canonical base configuration."""
    return cube_presentation(graph, n, ordered)

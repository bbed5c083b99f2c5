"""Benchmark Tietze simplification on raw cube-complex presentations of pi_1 UD(G, n).

The presentation: 0-cells = n-subsets of vertices, 1-cells = one robot moving
along an edge while the others stay off it, squares = two robots moving along
disjoint edges; generators = 1-cells off a BFS spanning tree of the base
component, relators = boundaries of squares.  For each input this prints the
size before and after braidlang's ``simplify``, its time, the abelian
invariants before/after (they must agree), and sympy's ``simplify_presentation``
figures when it finishes within the time limit (run in a subprocess; the limit
is wall-clock, the times printed are CPU seconds).

    python bench/tietze.py            # default inputs
    python bench/tietze.py --no-sympy
"""
from __future__ import annotations

import argparse
import itertools
import multiprocessing as mp
import os
import sys
import time
from collections import deque

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from braidlang import families  # noqa: E402
from braidlang.abelian import abelian_invariants, exponent_rows  # noqa: E402
from braidlang.tietze import simplify  # noqa: E402
from braidlang.words import Word  # noqa: E402


def cube_presentation(G, n: int) -> tuple[int, list[list[int]]]:
    """(number of generators, relators) of pi_1 UD(G, n) at the first configuration."""
    V = range(G.num_vertices)
    cells = {}  # (edge k, frozenset of the others) -> 1-cell index
    adj: dict[frozenset, list[tuple[frozenset, int, int]]] = {}
    for k, (u, v) in enumerate(G.ends):
        if u == v:
            continue
        for S in itertools.combinations([w for w in V if w not in (u, v)], n - 1):
            a, b = frozenset(S) | {u}, frozenset(S) | {v}
            c = cells[(k, frozenset(S))] = len(cells)
            adj.setdefault(a, []).append((b, c, 1))
            adj.setdefault(b, []).append((a, c, -1))
    base = frozenset(range(n))
    tree, seen, queue = set(), {base}, deque([base])
    while queue:
        x = queue.popleft()
        for y, c, _ in adj.get(x, ()):
            if y not in seen:
                seen.add(y)
                tree.add(c)
                queue.append(y)
    gen = {}
    for (k, S), c in cells.items():
        u = G.ends[k][0]
        if c not in tree and (S | {u}) in seen:
            gen[c] = len(gen) + 1

    def letter(k: int, S: frozenset, sign: int) -> list[int]:
        g = gen.get(cells[(k, S)])
        return [] if g is None else [sign * g]

    rels = []
    for k, f in itertools.combinations(range(G.num_edges), 2):
        (u, v), (x, y) = G.ends[k], G.ends[f]
        if len({u, v, x, y}) < 4:
            continue
        rest = [w for w in V if w not in (u, v, x, y)]
        for S in itertools.combinations(rest, n - 2):
            S = frozenset(S)
            if (S | {u, x}) not in seen:
                continue
            rels.append(letter(k, S | {x}, 1) + letter(f, S | {v}, 1)
                        + letter(k, S | {y}, -1) + letter(f, S | {u}, -1))
    return len(gen), rels


def _sympy_worker(n, rels, q):
    from sympy.combinatorics.fp_groups import FpGroup, simplify_presentation
    from sympy.combinatorics.free_groups import free_group
    F = free_group(",".join(f"x{i}" for i in range(n)))[0]
    gens = F.generators
    words = []
    for r in rels:
        w = F.identity
        for x in r:
            w = w * (gens[abs(x) - 1] if x > 0 else gens[abs(x) - 1] ** -1)
        words.append(w)
    t = time.process_time()
    P = simplify_presentation(FpGroup(F, words), change_gens=True)
    q.put((time.process_time() - t, len(P.generators), len(P.relators),
           sum(len(r) for r in P.relators)))


def sympy_figures(n, rels, timeout):
    q = mp.Queue()
    p = mp.Process(target=_sympy_worker, args=(n, rels, q))
    p.start()
    p.join(timeout)
    if p.is_alive():
        p.terminate()
        p.join()
        return None
    return q.get() if not q.empty() else None


INPUTS = [
    ("random_tree(12) subdivided, n=2", lambda: families.random_tree(12, seed=1).subdivide(2), 2),
    ("K5, n=2", lambda: families.complete_graph(5), 2),
    ("K_{3,3}, n=2", lambda: families.complete_bipartite_graph(3, 3), 2),
    ("petersen, n=2", lambda: families.petersen(), 2),
    ("K7, n=3", lambda: families.complete_graph(7), 3),
    ("K13, n=2", lambda: families.complete_graph(13), 2),
    ("grid(4,4), n=3", lambda: families.grid(4, 4), 3),
    ("grid(5,5), n=3", lambda: families.grid(5, 5), 3),
]


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--no-sympy", action="store_true")
    ap.add_argument("--timeout", type=float, default=60.0)
    args = ap.parse_args()
    print(f"{'input':34} {'gens':>5} {'rels':>5} {'len':>6} -> {'gens':>4} {'rels':>4} {'len':>5} "
          f"{'time':>7}  {'H_1':10}  | sympy simplify_presentation")
    for label, build, n in INPUTS:
        G = build()
        ng, rels = cube_presentation(G, n)
        t = time.process_time()  # CPU time: the machine may be shared
        new, kept, subst = simplify(ng, rels)
        dt = time.process_time() - t
        inv0 = abelian_invariants(ng, exponent_rows(rels))
        inv1 = abelian_invariants(len(kept), exponent_rows([r.letters for r in new]))
        assert inv0 == inv1, (inv0, inv1)
        # each original relator, substituted, must be a consequence of the new
        # relators; check its abelian image (adding it changes nothing)
        new_rows = exponent_rows([r.letters for r in new])
        for r in rels[:: max(1, len(rels) // 20)]:
            img = Word(r).substitute(subst)
            assert abelian_invariants(len(kept), new_rows + exponent_rows([img.letters])) == inv1
        inv = f"Z^{inv1.count(0)}" + "".join(f"+Z{x}" for x in inv1 if x)
        line = (f"{label:34} {ng:5d} {len(rels):5d} {sum(map(len, rels)):6d} -> {len(kept):4d} "
                f"{len(new):4d} {sum(len(r) for r in new):5d} {dt:6.2f}s  {inv:10}  | ")
        if not args.no_sympy:
            s = sympy_figures(ng, rels, args.timeout)
            line += ("timeout" if s is None else
                     f"{s[0]:.2f}s {s[1]} gens {s[2]} rels len {s[3]}")
        print(line, flush=True)


if __name__ == "__main__":
    main()

"""Benchmark of verify()'s H_1 check on big complexes (issue 3).

    python bench/verify.py            # every case
    python bench/verify.py big        # the cases beyond the old 200 000-cell limit
    python bench/verify.py small      # cases where the old path (squares) runs too

Per case: the cells of UD(G, n) (0-, 1-, 2-cells and all), the engine's time
(braid_group, the presentation verified), then

- ``squares``: verify(B, method="squares"), the old path (every square
  modulo a spanning tree of the whole 1-skeleton); "-" where the complex is
  beyond SQUARES_LIMIT configurations (the old verify skipped its check 3
  above 200 000 cells);
- ``verify``: verify(B), the H_1 check from the Morse complex;
- ``morse``: building MorseHomology (critical 0/1/2-cells of the base
  component; flows of the critical squares' sides), and ``gens`` the flow of
  the generators' loops (generated_by).

CPU time of this process (time.process_time): the machine is shared.
"""
from __future__ import annotations

import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from braidlang import engine, verify as verify_module  # noqa: E402
from braidlang.configuration_space import ConfigurationSpace  # noqa: E402
from braidlang.families import (complete_bipartite_graph, complete_graph, grid, random_multigraph,  # noqa: E402
                                theta, wheel)
from braidlang.groups import braid_group  # noqa: E402
from braidlang.homology import MorseHomology  # noqa: E402
from braidlang.verify import verify  # noqa: E402

SQUARES_LIMIT = 60_000  # configurations


def clock(f, *a, **k):
    t = time.process_time()
    r = f(*a, **k)
    return r, time.process_time() - t


BIG = [("B_5(K_5)", complete_graph(5), 5), ("B_7(K_4)", complete_graph(4), 7),
       ("B_10(theta_3)", theta(3), 10), ("B_5(W_5)", wheel(5), 5), ("B_6(W_4)", wheel(4), 6),
       ("B_2(grid 10x16)", grid(10, 16), 2),
       ("B_2(random 100/300)", random_multigraph(100, 300, seed=1, loops=False, multiple=False), 2)]
SMALL = [("B_4(K_5)", complete_graph(5), 4), ("B_3(K_6)", complete_graph(6), 3),
         ("B_5(K_{3,3})", complete_bipartite_graph(3, 3), 5), ("B_4(W_4)", wheel(4), 4)]


def row(name, G, n) -> None:
    engine.clear_cache()
    B, te = clock(braid_group, G, n)
    X = ConfigurationSpace(B.graph, n)
    counts = X.cell_counts()
    cells = sum(counts)
    sq = "-"
    if counts[0] <= SQUARES_LIMIT:
        verify_module._CACHE.clear()
        r, ts = clock(verify, B, method="squares")
        assert r.ok, str(r)
        sq = f"{ts:6.2f}s"
    verify_module._CACHE.clear()
    r, tv = clock(verify, B)
    assert r.ok, str(r)
    H, tm = clock(MorseHomology, X, base=B.base)
    ok, tg = clock(H.generated_by, [g.motion for g in B.generators])
    assert ok and H.invariants == B.abelian_invariants()
    c0, c1, c2 = H.num_critical
    ab = H.invariants
    h1 = f"Z^{ab.count(0)}" + "".join(f"+Z/{d}" for d in ab if d)
    print(f"{name:<20} cells {counts[0]:>8}/{counts[1]:>9}/{counts[2]:>10} (all {cells:>10}) "
          f"engine {te:6.2f}s ({B.num_generators}/{B.num_relators}) | squares {sq:>7} | verify {tv:6.2f}s | "
          f"morse {tm:5.2f}s crit {c0}/{c1}/{c2} ({H.num_relations} rows) gens {tg:5.2f}s | H1={h1}", flush=True)


def main(args: list[str]) -> None:
    which = args or ["small", "big"]
    if "small" in which:
        print("== cases where the old path (squares) runs too")
        for case in SMALL:
            row(*case)
    if "big" in which:
        print("== beyond the old 200 000-cell limit (topological: smallest subdivisions), and B_2 of 300 edges")
        for case in BIG:
            row(*case)


if __name__ == "__main__":
    main(sys.argv[1:])

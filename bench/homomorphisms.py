"""Benchmark of count_homomorphisms (CountHomomorphisms in the language) on
simplified braid groups, the invariant the tests use to tell presentations
apart.

    python bench/homomorphisms.py          # onto Z/2, Z/3 and S_3, every case

Per case: the simplified presentation's generators and relators, then the
count and CPU time for each target (time.process_time: the machine is shared).
"""
from __future__ import annotations

import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from braidlang import braid_group  # noqa: E402
from braidlang.families import (complete_bipartite_graph, complete_graph, grid,  # noqa: E402
                                petersen, wheel)

CASES = [("K_5", complete_graph(5), 4), ("K_5", complete_graph(5), 5), ("grid 3x4", grid(3, 4), 4),
         ("wheel_6", wheel(6), 4), ("K_{3,3}", complete_bipartite_graph(3, 3), 5),
         ("Petersen", petersen(), 4), ("grid 4x4", grid(4, 4), 3), ("K_6", complete_graph(6), 3),
         ("K_4", complete_graph(4), 6), ("grid 4x4", grid(4, 4), 4)]


def main() -> None:
    print("== count_homomorphisms onto Z2, Z3, S3 of simplified B_n(G) (CPU time)")
    for name, G, n in CASES:
        S = braid_group(G, n).simplified()
        cells = []
        for target in ("Z2", "Z3", "S3"):
            t = time.process_time()
            c = S.count_homomorphisms(target)
            cells.append(f"{target} {c} in {time.process_time() - t:.3f}s")
        print(f"B_{n}({name}): {S.num_generators} generators, {S.num_relators} relators; "
              + "; ".join(cells), flush=True)


if __name__ == "__main__":
    main()

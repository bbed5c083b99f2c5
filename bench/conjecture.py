"""Problem 2 of the paper over small graphs: buildable as in lem:ChooseEdge vs
an all-commutator presentation of B_2 found by the engine.

    python bench/conjecture.py --max-vertices 7           # the atlas up to 7 vertices
    python bench/conjecture.py --max-vertices 6 --table   # and print every row
    python bench/conjecture.py --random 8 --count 300     # random connected graphs on 8 vertices

Prints the time, the summary (counterexamples = found but not buildable,
gaps = buildable but not found) with their edges, and for the buildable graphs
how often pro:2pointGroupsUnordered's generator count and the raw (unsimplified)
relators already fit.
"""
from __future__ import annotations

import argparse
import os
import random
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

import networkx as nx  # noqa: E402

from braidlang.conjecture import (Row, all_commutators, atlas_graphs, conjecture_table, format_table,  # noqa: E402
                                  search_commutator_presentation, summary)
from braidlang.graph import Graph  # noqa: E402
from braidlang.light_planar import is_buildable, is_light, smoothed, two_point_check  # noqa: E402


def random_rows(nv: int, count: int, seed: int, tries: int) -> list[Row]:
    rng = random.Random(seed)
    rows = []
    while len(rows) < count:
        m = rng.randint(nv, min(3 * nv - 6, nv * (nv - 1) // 2))
        g = nx.gnm_random_graph(nv, m, seed=rng.randrange(10 ** 9))
        if not nx.is_connected(g):
            continue
        G = Graph.from_edges([str(v) for v in g.nodes], [(str(a), str(b)) for a, b in g.edges])
        planar = G.is_planar()
        r = search_commutator_presentation(G, 2, tries, detail=True)
        row = Row(-len(rows) - 1, nv, [tuple(int(x) for x in e) for e in G.edges], planar,
                  is_light(G) if planar and G.betti_number() <= 16 else None, is_buildable(G),
                  bool(r), r.h1, r.order_label)
        row.buildable_smoothed = is_buildable(smoothed(G))
        if row.counterexample:
            from braidlang.reference import cube_presentation
            from braidlang.verify import verify
            row.verified = verify(r.presentation).ok
            row.reference_commutators = all_commutators(cube_presentation(G, 2))
        rows.append(row)
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--max-vertices", type=int, default=6)
    ap.add_argument("--tries", type=int, default=12, help="construction orders per graph")
    ap.add_argument("--table", action="store_true", help="print every row")
    ap.add_argument("--random", type=int, default=0, metavar="V",
                    help="random connected graphs on V vertices instead of the atlas")
    ap.add_argument("--count", type=int, default=200)
    ap.add_argument("--seed", type=int, default=0)
    args = ap.parse_args()

    t0, c0 = time.perf_counter(), time.process_time()
    if args.random:
        rows = random_rows(args.random, args.count, args.seed, args.tries)
        what = f"{args.count} random connected graphs on {args.random} vertices"
    else:
        rows = conjecture_table(args.max_vertices, 2, args.tries)
        what = f"atlas graphs up to {args.max_vertices} vertices with a vertex of degree >= 3"
    t1, c1 = time.perf_counter(), time.process_time()
    s = summary(rows)
    print(f"{what}: {len(rows)} graphs in {t1 - t0:.1f} s wall, {c1 - c0:.1f} s CPU")
    for k, v in s.items():
        if isinstance(v, list) and len(v) > 12:
            v = f"{len(v)} graphs: {v[:12]} ..."
        print(f"  {k}: {v}")
    print(f"  planar: {sum(r.planar for r in rows)}, planar and found: "
          f"{sum(r.planar and r.found for r in rows)}, non-planar with torsion: "
          f"{sum((not r.planar) and any(r.h1) for r in rows)}")
    for r in rows:
        if r.counterexample or r.gap:
            kind = "found, not buildable" if r.counterexample else "buildable, not found"
            if r.counterexample and r.buildable_smoothed:
                kind += " (but its smoothing is)"
            print(f"  G{r.index} ({kind}; verify: {r.verified}; reference presentation all "
                  f"commutators: {r.reference_commutators}; via {r.order_label or '-'}): "
                  f"H_1 = {r.h1}, edges {r.edges}")
    if args.table:
        print(format_table(rows))

    if not args.random:
        t2 = time.perf_counter()
        fit = raw = total = 0
        for _, G in atlas_graphs(args.max_vertices):
            if not is_buildable(G):
                continue
            c = two_point_check(G)
            total += 1
            fit += c.generators == c.predicted
            raw += c.commutators_raw
        print(f"two_point_check on {total} buildable graphs ({time.perf_counter() - t2:.1f} s): "
              f"pro:2pointGroupsUnordered's count fits {fit}, raw engine relators already all "
              f"commutators {raw} (the rest only after Tietze moves or .simplified())")


if __name__ == "__main__":
    main()

"""Benchmark the motion planners: time, moves and moves / lower bound.

    python bench/planning.py --quick        # a small subset (about a minute)
    python bench/planning.py                # the full table (l = 10^3 .. 10^5, n = 10 .. 1000)
    python bench/planning.py --ordered      # ordered robots too
    python bench/planning.py --crowded      # ordered robots with 1-3 free vertices
    python bench/planning.py --crowded --rows "grid 50x50,tree 500"   # some rows only
    python bench/planning.py --makespan     # rounds of simultaneous moves (braidlang.schedule)

Graphs: random trees, square grids and random sparse graphs (l ~ 1.5 |V|)
with l edges; start and goal are random configurations of n robots.  The
lower bound is the minimum-cost matching of distances (``min_total_moves``),
which the optimal planner meets exactly.
"""
from __future__ import annotations

import argparse
import math
import os
import random
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from braidlang.graph import Graph  # noqa: E402
from braidlang.planning import min_total_moves, ordered_lower_bound, plan_motion, PlanningError  # noqa: E402


def tree(l: int, seed: int) -> Graph:
    rng = random.Random(seed)
    return Graph.from_edges([str(i) for i in range(l + 1)],
                            [(str(rng.randrange(i)), str(i)) for i in range(1, l + 1)])


def grid(l: int, seed: int) -> Graph:
    k = max(2, round((1 + math.sqrt(1 + 2 * l)) / 2))  # a k x k grid has 2k(k-1) edges
    vs = [f"{r},{c}" for r in range(k) for c in range(k)]
    edges = []
    for r in range(k):
        for c in range(k):
            if c + 1 < k:
                edges.append((f"{r},{c}", f"{r},{c + 1}"))
            if r + 1 < k:
                edges.append((f"{r},{c}", f"{r + 1},{c}"))
    return Graph.from_edges(vs, edges)


def sparse(l: int, seed: int) -> Graph:
    rng = random.Random(seed)
    nv = max(2, int(l / 1.5))
    vs = [str(i) for i in range(nv)]
    edges = [(str(rng.randrange(i)), str(i)) for i in range(1, nv)]  # connected
    while len(edges) < l:
        a, b = rng.randrange(nv), rng.randrange(nv)
        if a != b:
            edges.append((str(a), str(b)))
    return Graph.from_edges(vs, edges)


FAMILIES = {"tree": tree, "grid": grid, "sparse": sparse}


def run(family: str, l: int, n: int, methods, ordered: bool, seed: int = 0) -> None:
    G = FAMILIES[family](l, seed)
    if n >= G.num_vertices:
        print(f"{family:7s} {G.num_edges:7d} {n:5d} (skipped: only {G.num_vertices} vertices)")
        return
    rng = random.Random(seed + 1)
    start, goal = rng.sample(G.vertices, n), rng.sample(G.vertices, n)
    t = time.perf_counter()
    lb = ordered_lower_bound(G, start, goal) if ordered else min_total_moves(G, start, goal)
    tlb = time.perf_counter() - t
    for method in methods:
        t = time.perf_counter()
        c = time.process_time()  # CPU time: robust when other jobs share the cores
        try:
            m = plan_motion(G, start, goal, method=method, ordered=ordered)
        except PlanningError as err:
            print(f"{family:7s} {G.num_edges:7d} {n:5d} {method:8s} {'-':>8s} {'-':>8s} {'-':>9s} {'-':>7s}  {err}")
            continue
        secs = time.perf_counter() - t
        cpu = time.process_time() - c
        ratio = len(m) / lb if lb else 1.0
        print(f"{family:7s} {G.num_edges:7d} {n:5d} {method:8s} {secs:8.2f} {cpu:8.2f} {len(m):9d} "
              f"{ratio:7.3f}   (bound {lb}, {tlb:.2f} s)", flush=True)


def walk_goal(G: Graph, S: list, steps: int, rng: random.Random) -> list:
    """A goal reachable from S: robots step at random into free neighbours."""
    pos = [G.index(v) for v in S]
    at = {p: r for r, p in enumerate(pos)}
    nbrs = [sorted({G.other_end(k, i) for k in G.incident[i]} - {i}) for i in range(G.num_vertices)]
    free = [v for v in range(G.num_vertices) if v not in at]
    for _ in range(steps):
        i = rng.randrange(len(free))
        occ = [u for u in nbrs[free[i]] if u in at]
        if occ:
            u = rng.choice(occ)
            r = at.pop(u)
            at[free[i]] = r
            pos[r] = free[i]
            free[i] = u
    return [G.name(p) for p in pos]


def crowded(only: list[str] | None = None) -> None:
    """Random ordered problems with few free vertices, where swap loops lack
    room; decided by search or by the group of loops (local loops, orbits,
    parities, 3-cycles; the exact generators where local loops fail).  Goals
    are random ("rand"; on a bipartite graph with one free vertex an odd one
    is impossible, Wilson, and is then also rerun with two goals exchanged,
    "even") or reached by 10^5 random moves ("walk").  ``only``: the rows
    whose graph name starts with one of these."""
    from braidlang.families import grid, petersen, random_tree, theta, wheel
    from braidlang.motion import Motion
    cases = [("grid 5x5", grid(5, 5), 1), ("grid 5x5", grid(5, 5), 2), ("grid 5x6", grid(5, 6), 2),
             ("grid 5x8", grid(5, 8), 1), ("petersen", petersen(), 1), ("wheel 12", wheel(12), 1),
             ("tree 25", random_tree(25, seed=1), 3), ("theta(3,3)", theta(3, 3), 2),
             ("grid 8x8", grid(8, 8), 1), ("grid 8x8", grid(8, 8), 2), ("grid 10x10", grid(10, 10), 3),
             ("sparse 200", sparse(300, 0), 2), ("theta(3,20)", theta(3, 20), 1),
             ("tree 300", random_tree(300, seed=2), 2), ("tree 1000", random_tree(1000, seed=3), 2),
             ("sparse 1000", sparse(1500, 1), 2), ("grid 20x20", grid(20, 20), 2),
             ("grid 20x20", grid(20, 20), 1), ("tree 300", random_tree(300, seed=2), 3),
             ("grid 20x20", grid(20, 20), 3),
             # above the old caps (2000 vertices, 1.2e7 sets of free vertices)
             ("grid 50x50", grid(50, 50), 1), ("sparse 3000", sparse(4500, 1), 1),
             ("tree 500", random_tree(500, seed=5), 3), ("sparse 500", sparse(750, 3), 3),
             ("tree 3000", random_tree(3000, seed=4), 2), ("grid 40x40", grid(40, 40), 3),
             # above the followed robot's old cap (5000 vertices)
             ("tree 8000", random_tree(8000, seed=6), 2)]
    if only:
        cases = [c for c in cases if any(c[0].startswith(x) for x in only)]
    print(f"{'graph':11s} {'V':>4s} {'free':>4s} {'goal':>4s} {'cpu s':>7s}  result")
    for name, G, m in cases:
        k = G.num_vertices - m
        rng = random.Random(1)
        S, T = rng.sample(G.vertices, k), rng.sample(G.vertices, k)
        runs = [("rand", T)]
        if name.startswith(("sparse", "tree", "grid 20")):
            runs.append(("walk", walk_goal(G, S, 10 ** 5, random.Random(2))))
        while runs:
            kind, T = runs.pop(0)
            t0 = time.process_time()
            try:
                M = plan_motion(G, S, T, ordered=True)
                secs = time.process_time() - t0
                assert Motion(G, S, M.word, ordered=True).end == tuple(T)
                lb = ordered_lower_bound(G, S, T)
                res = f"{len(M)} moves (bound {lb}, {len(M) / max(lb, 1):.0f}x)"
            except PlanningError as e:
                secs = time.process_time() - t0
                res = "PlanningError: " + str(e)[:110]
                if "parity" in str(e) and kind == "rand":
                    runs.append(("even", [T[1], T[0]] + T[2:]))
            print(f"{name:11s} {G.num_vertices:4d} {m:4d} {kind:>4s} {secs:7.2f}  {res}", flush=True)


def makespan(methods) -> None:
    """The plans as parallel schedules: rounds against moves and against the
    floor ``makespan_lower_bound`` (the bottleneck assignment of distances)."""
    from braidlang.planning import makespan_lower_bound
    from braidlang.schedule import schedule
    print(f"{'family':7s} {'edges':>7s} {'n':>5s} {'method':8s} {'moves':>8s} {'rounds':>7s} "
          f"{'floor':>6s} {'rounds/floor':>12s} {'schedule cpu s':>14s}")
    for family in ("tree", "grid", "sparse"):
        for l, n in ((1000, 10), (1000, 100), (10000, 100), (10000, 1000)):
            G = FAMILIES[family](l, 0)
            rng = random.Random(1)
            start, goal = rng.sample(G.vertices, n), rng.sample(G.vertices, n)
            floor = makespan_lower_bound(G, start, goal)
            for method in methods:
                m = plan_motion(G, start, goal, method=method)
                c = time.process_time()
                S = schedule(m)
                cpu = time.process_time() - c
                print(f"{family:7s} {G.num_edges:7d} {n:5d} {method:8s} {len(m):8d} {S.makespan:7d} "
                      f"{floor:6d} {S.makespan / max(floor, 1):12.2f} {cpu:14.3f}", flush=True)


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--quick", action="store_true", help="a small subset")
    ap.add_argument("--ordered", action="store_true", help="ordered robots (robot i to goal[i])")
    ap.add_argument("--crowded", action="store_true",
                    help="ordered robots on crowded graphs (1-3 free vertices): the exact decision")
    ap.add_argument("--makespan", action="store_true",
                    help="the plans as rounds of simultaneous moves, against the makespan floor")
    ap.add_argument("--rows", default="",
                    help="with --crowded: only the graphs whose names start with these (comma separated)")
    ap.add_argument("--methods", default="optimal,kurlin")
    ap.add_argument("--families", default="tree,grid,sparse")
    ap.add_argument("--max-kurlin-rounds", type=int, default=10**9,
                    help="skip kurlin where n * l exceeds this (it costs n rounds of O(l log l))")
    args = ap.parse_args(argv)
    if args.crowded:
        crowded([x for x in args.rows.split(",") if x] or None)
        return
    methods = args.methods.split(",")
    if args.makespan:
        makespan(methods)
        return
    if args.quick:
        sizes = [(1000, 10), (1000, 100), (10000, 100), (100000, 10), (100000, 1000)]
    else:
        sizes = [(l, n) for l in (1000, 10000, 100000) for n in (10, 100, 1000)]
    print(f"{'family':7s} {'edges':>7s} {'n':>5s} {'method':8s} {'wall s':>8s} {'cpu s':>8s} {'moves':>9s} "
          f"{'ratio':>7s}")
    for family in args.families.split(","):
        for l, n in sizes:
            ms = methods
            if (args.quick and n >= 1000 and l >= 100000) or n * l > args.max_kurlin_rounds:
                ms = [x for x in methods if x != "kurlin"]  # kurlin: n rounds of O(l log l)
            run(family, l, n, ms, args.ordered)


if __name__ == "__main__":
    main()

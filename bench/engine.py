"""Benchmark of the engine (Kurlin's edge-by-edge algorithm) next to the reference.

    python bench/engine.py            # everything
    python bench/engine.py fs         # the cases timed for the Farley-Sabalka tool
    python bench/engine.py families   # stars, trees, cycles, thetas, wheels, K4, K5, K33, K6, Petersen, grids
    python bench/engine.py big        # B_2 of graphs with ~300 edges
    python bench/engine.py incremental      # one more edge, reusing the memo (the three README cases)
    python bench/engine.py incremental-big  # and K6, grids 4x5 / 5x6, wheel8, a 40-edge random graph
    python bench/engine.py incremental-hanging  # a hanging edge instead of a cycle-closing one
    python bench/engine.py incremental-sizes    # both kinds on grids 3x4 .. 7x8, n = 3
    python bench/engine.py incremental-kept     # a hanging edge when B_{n-1}(G) was computed too
    python bench/engine.py incremental-families # both kinds on the families, n = 2..5
    python bench/engine.py pure       # P_n(G) by the ordered engine next to the reference

Columns: time of braid_group (motions included), generators/relators as the
engine returns them, time and size after simplified(), time of verify(), the
longest generator motion (steps: the growth of loops through the recursion), and
the reference method (spanning tree + squares) on the same graph when its
complex is small enough (else "-").
"""
from __future__ import annotations

import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from braidlang import engine  # noqa: E402
from braidlang.configuration_space import ConfigurationSpace  # noqa: E402
from braidlang.families import (complete_bipartite_graph, complete_graph, cycle, grid, petersen,  # noqa: E402
                                random_multigraph, random_tree, star, theta, wheel)
from braidlang.graph import Graph  # noqa: E402
from braidlang.groups import braid_group  # noqa: E402
from braidlang.verify import verify  # noqa: E402

REFERENCE_LIMIT = 12_000  # configurations; beyond this the reference is skipped


# CPU time of this process: the team's machine is shared, and wall-clock time
# under load says more about the other jobs than about this code
def clock(f, *a, **k):
    t = time.process_time()
    r = f(*a, **k)
    return r, time.process_time() - t


def row(name: str, G: Graph, n: int, *, do_verify: bool = True, reference: bool = True) -> dict:
    engine.clear_cache()
    B, t = clock(braid_group, G, n)
    S, ts = clock(B.simplified)
    tv = None
    if do_verify:
        rep, tv = clock(verify, B)
        assert rep.ok, str(rep)
    ref = "-"
    H = B.graph
    if reference:
        confs = ConfigurationSpace(H, n).num_configurations()
        if confs <= REFERENCE_LIMIT:
            from braidlang.reference import braid_group_cube
            R, tr = clock(braid_group_cube, H, n)
            ok = "=" if R.abelian_invariants() == S.abelian_invariants() else "DIFFERENT"
            ref = f"{tr:7.2f}s {R.num_generators:5d}/{R.num_relators:<6d} H1 {ok}"
    ab = S.abelian_invariants()
    mlen = max((len(g.motion) for g in B.generators), default=0)
    h1 = f"Z^{ab.count(0)}" + "".join(f"+Z/{d}" for d in ab if d)
    print(f"{name:<16} n={n} |V|={H.num_vertices:<3d} {t:7.2f}s {B.num_generators:5d}/{B.num_relators:<6d} "
          f"simpl {ts:6.2f}s {S.num_generators:4d}/{S.num_relators:<5d} "
          f"verify {'-' if tv is None else f'{tv:6.2f}s'} loop<={mlen:<5d} H1={h1:<10} ref {ref}", flush=True)
    return {"t": t, "ts": ts, "tv": tv}


FS = [  # (name, graph, n, seconds of the Farley-Sabalka tool on a 2-core machine)
    ("K5", complete_graph(5), 4, 5.2), ("K5", complete_graph(5), 5, 101.0),
    ("K4", complete_graph(4), 6, 6.1), ("K4", complete_graph(4), 7, 36.0),
    ("K33", complete_bipartite_graph(3, 3), 5, 15.9), ("theta3", theta(3), 10, 10.1),
    ("K6", complete_graph(6), 3, 4.3),
]


def fs() -> None:
    print("== the cases timed for the Farley-Sabalka tool (topological, smallest subdivision)")
    for name, G, n, secs in FS:
        r = row(name, G, n, reference=False)
        total = r["t"] + r["ts"] + (r["tv"] or 0)
        print(f"   {'':16} FS tool {secs:6.1f}s; engine {r['t']:.2f}s = {secs / r['t']:.1f}x faster; "
              f"with simplification and verification {total:.2f}s = {secs / total:.1f}x", flush=True)


def families() -> None:
    print("== families, n = 2..7 (topological)")
    gs = [("star4", star(4)), ("star5", star(5)), ("tree12", random_tree(12, seed=1)),
          ("cycle5", cycle(5)), ("theta3", theta(3)), ("theta4", theta(4)), ("wheel4", wheel(4)),
          ("wheel5", wheel(5)), ("K4", complete_graph(4)), ("K5", complete_graph(5)),
          ("K33", complete_bipartite_graph(3, 3)), ("K6", complete_graph(6)), ("petersen", petersen()),
          ("grid3x3", grid(3, 3))]
    for name, G in gs:
        for n in range(2, 8):
            H = G.smallest_subdivision(n)
            # keep the whole run to minutes: skip the biggest spaces
            if H.num_vertices > 40 or (name in ("K6", "petersen", "grid3x3") and n > 4) or \
                    (name in ("K5", "K33") and n > 5):
                continue
            row(name, G, n, do_verify=(n <= 4))


def big() -> None:
    print("== B_2 of graphs with ~300 edges (discrete = topological for simple graphs)")
    for name, G in [("grid10x16", grid(10, 16)),
                    ("random100x300", random_multigraph(100, 300, seed=1, loops=False, multiple=False))]:
        row(name, G, 2, do_verify=False, reference=False)


INCREMENTAL = [  # (name, graph, robots, the new edge)
    ("grid6x8", lambda: grid(6, 8), 2, ("1,1", "6,8")),
    ("K5 sub3", lambda: complete_graph(5).subdivide(3), 3, ("1", "e0.1")),
    ("wheel6 sub2", lambda: wheel(6).subdivide(2), 4, ("h", "e0.1")),
]
INCREMENTAL_BIG = [
    ("K6 sub3", lambda: complete_graph(6).subdivide(3), 3, ("1", "e0.1")),
    ("grid4x5", lambda: grid(4, 5), 3, ("1,1", "4,5")),
    ("grid5x6", lambda: grid(5, 6), 3, ("1,1", "5,6")),
    ("wheel8 sub2", lambda: wheel(8).subdivide(2), 4, ("h", "e0.1")),
    ("random 25/40", lambda: random_multigraph(25, 40, seed=3, loops=False, multiple=False), 3, None),
    ("random 25/40", lambda: random_multigraph(25, 40, seed=3, loops=False, multiple=False), 4, None),
]
# a hanging edge (one new vertex): the step's vertex spaces include UD(G, n - 1)
# with a robot at the new leaf, and its edge spaces UD(G - v, n - 1): neither is
# part of B_n(G) or its memo (pro:AddHangingEdgeUnordered)
INCREMENTAL_HANGING = [
    ("K5 sub3", lambda: complete_graph(5).subdivide(3), 3, ("1", "new")),
    ("grid4x5", lambda: grid(4, 5), 3, ("2,2", "new")),
    ("grid6x8", lambda: grid(6, 8), 2, ("3,3", "new")),
    ("wheel6 sub2", lambda: wheel(6).subdivide(2), 4, ("h", "new")),
]


def incremental(big: bool = False, reps: int = 3, hanging: bool = False) -> None:
    """braid_group(G.add_edge(...)) right after braid_group(G) (the engine of G
    is extended and its memo reused) against braid_group of the same graph
    after clear_cache(); CPU time, the best of ``reps`` runs of each.  "engine"
    is the part spent in the engine (the rest: motions of the generators and
    the Presentation, in groups.py / motion.py / presentation.py).

    "new subproblems" is the part of the engine's time spent building the
    subproblems the memo did not have: the new edge's edge spaces
    UD(G - Nbhd(e), n - 1) and, for a hanging edge, UD(G, n - 1) with a robot
    at the new leaf (what is left of "engine" is the top step itself: its
    graph of components and the cylinder walks)."""
    from braidlang import groups
    print("== incremental: one more edge, reusing the memo, against from scratch (best of "
          f"{reps}, CPU time)")
    spent = {}
    top = groups._top
    new = engine.Engine._new
    depth = [0]

    def timed_top(*a, **k):
        spent["new"] = 0.0
        r, spent["engine"] = clock(top, *a, **k)
        return r

    def timed_new(self, *a, **k):  # the subproblems right below the top one
        depth[0] += 1
        try:
            if depth[0] != 2:
                return new(self, *a, **k)
            r, t = clock(new, self, *a, **k)
            spent["new"] += t
            return r
        finally:
            depth[0] -= 1

    groups._top = timed_top
    engine.Engine._new = timed_new
    try:
        cases = INCREMENTAL_HANGING if hanging else INCREMENTAL + (INCREMENTAL_BIG if big else [])
        for name, make, n, extra in cases:
            G = make()
            if extra is None:  # the first and the last vertex
                extra = (G.vertices[0], G.vertices[-1])
            G2 = G.add_hanging_edge(*extra) if hanging else G.add_edge(*extra)
            tinc = teng = tsub = tnew = tsame = float("inf")
            for _ in range(reps):
                engine.clear_cache()
                braid_group(G, n, discrete=True)
                B1, t = clock(braid_group, G2, n, discrete=True)
                if t < tinc:
                    tinc, teng, tsub = t, spent["engine"], spent["new"]
                engine.clear_cache()
                B2, t = clock(braid_group, G2, n, discrete=True)
                tnew = min(tnew, t)
                # the extension's own order from scratch: the memo's share alone
                # (G + e given by an edge loses G's subdivision history, so its
                # default order can differ from the extended engine's)
                engine.clear_cache()
                B3, t = clock(braid_group, G2, n, discrete=True, order=B1.notes["order"])
                tsame = min(tsame, t)
            print(f"{name:<14} n={n} |E|={G2.num_edges:<3d} +edge {extra}: incremental {tinc:.4f}s "
                  f"(engine {teng:.4f}s, new subproblems {tsub:.4f}s), from scratch {tnew:.4f}s "
                  f"({tnew / tinc:.1f}x), same order {tsame:.4f}s ({tsame / tinc:.1f}x); {B1.num_generators}/"
                  f"{B1.num_relators} vs {B2.num_generators}/{B2.num_relators} and "
                  f"{B3.num_generators}/{B3.num_relators}", flush=True)
    finally:
        groups._top = top
        engine.Engine._new = new


def incremental_vs_scratch(G: Graph, G2: Graph, n: int, reps: int) -> tuple[float, float]:
    """The best of ``reps`` CPU times of braid_group(G2, n) right after
    braid_group(G, n) (the memo extended) and after clear_cache()."""
    tinc = tnew = float("inf")
    for _ in range(reps):
        engine.clear_cache()
        braid_group(G, n, discrete=True)
        _, t = clock(braid_group, G2, n, discrete=True)
        tinc = min(tinc, t)
        engine.clear_cache()
        _, t = clock(braid_group, G2, n, discrete=True)
        tnew = min(tnew, t)
    return tinc, tnew


def incremental_sizes(reps: int = 3) -> None:
    """The incremental ratio as the graph grows: grids a x (a + 1), n = 3, a
    cycle-closing edge (corner to corner) and a hanging edge (at 2,2); CPU
    time, best of ``reps``.  The new step's own work is an (n - 1)-robot
    problem on most of G, so its share of the total falls as G grows."""
    print(f"== incremental ratio by size: grids, n = 3 (best of {reps}, CPU time)")
    for a in range(3, 8):
        G = grid(a, a + 1)
        for kind, G2 in (("cycle", G.add_edge("1,1", f"{a},{a + 1}")),
                         ("hanging", G.add_hanging_edge("2,2", "new"))):
            tinc, tnew = incremental_vs_scratch(G, G2, 3, reps)
            print(f"grid{a}x{a + 1} |E|={G2.num_edges:<3d} {kind:<8s} incremental {tinc:.4f}s, "
                  f"from scratch {tnew:.4f}s ({tnew / tinc:.1f}x)", flush=True)


def incremental_families(reps: int = 3) -> None:
    """The incremental ratio over the families of the issue (discrete, the
    graph as given), n = 2..5: a cycle-closing edge from the first vertex to
    the last (a parallel edge where they are adjacent) and a hanging edge at
    a vertex of the largest degree; CPU time, best of ``reps``."""
    print(f"== incremental ratio over the families (discrete; best of {reps}, CPU time)")
    gs = [("star5", star(5)), ("tree12", random_tree(12, seed=1)), ("cycle8", cycle(8)),
          ("theta4", theta(4, 3)), ("wheel6", wheel(6)), ("K4", complete_graph(4)),
          ("K5", complete_graph(5)), ("K33", complete_bipartite_graph(3, 3)), ("K6", complete_graph(6)),
          ("petersen", petersen()), ("grid4x5", grid(4, 5))]
    for name, G in gs:
        first, last = G.vertices[0], G.vertices[-1]
        hub = G.vertices[max(range(G.num_vertices), key=G.degree)]
        for n in range(2, min(5, G.num_vertices) + 1):
            cells = []
            for kind, G2 in (("cycle", G.add_edge(first, last)),
                             ("hanging", G.add_hanging_edge(hub, "new"))):
                tinc, tnew = incremental_vs_scratch(G, G2, n, reps)
                cells.append(f"{kind} {tinc:.4f}s / {tnew:.4f}s = {tnew / tinc:5.1f}x")
            print(f"{name:<9} |E|={G.num_edges:<3d} n={n}  " + ";  ".join(cells), flush=True)


def incremental_kept(reps: int = 5) -> None:
    """What keeping B_{n-1}(G) next to B_n(G) would buy a hanging-edge update
    (the option left open in bench/README.md): the cost of computing
    B_{n-1}(G) right after B_n(G) on the same engine (it reuses the memo's
    (n - 1)-robot subproblems), and the hanging-edge update of G with and
    without it, against from scratch.  CPU time, best of ``reps``."""
    print(f"== a hanging edge with B_(n-1)(G) kept (best of {reps}, CPU time)")
    for name, make, n, extra in INCREMENTAL_HANGING:
        G = make()
        G2 = G.add_hanging_edge(*extra)
        best: dict[str, float] = {}
        for _ in range(reps):
            engine.clear_cache()
            _, t_n = clock(braid_group, G, n, discrete=True)
            _, t_inc = clock(braid_group, G2, n, discrete=True)
            engine.clear_cache()
            braid_group(G, n, discrete=True)
            _, t_less = clock(braid_group, G, n - 1, discrete=True)
            _, t_kept = clock(braid_group, G2, n, discrete=True)
            engine.clear_cache()
            _, t_scratch = clock(braid_group, G2, n, discrete=True)
            for k, v in (("n", t_n), ("inc", t_inc), ("less", t_less), ("kept", t_kept),
                         ("scratch", t_scratch)):
                best[k] = min(best.get(k, float("inf")), v)
        b = best
        print(f"{name:<12} n={n} B_n(G) {b['n']:.4f}s, then B_{n - 1}(G) {b['less']:.4f}s "
              f"(+{100 * b['less'] / b['n']:.0f}%); G + hanging edge: incremental {b['inc']:.4f}s "
              f"({b['scratch'] / b['inc']:.1f}x), with B_{n - 1}(G) kept {b['kept']:.4f}s "
              f"({b['scratch'] / b['kept']:.1f}x), from scratch {b['scratch']:.4f}s", flush=True)


def pure() -> None:
    """P_n(G) (ordered robots): engine time, sizes before/after simplified(),
    verify, number of components of OD, and the reference on the same graph."""
    from braidlang.groups import pure_braid_group
    from braidlang.reference import cube_presentation
    cases = [("triod", star(3), 2), ("star4", star(4), 3), ("cycle5", cycle(5), 3), ("theta3", theta(3), 3),
             ("K4", complete_graph(4), 2), ("K4", complete_graph(4), 3), ("K4", complete_graph(4), 4),
             ("K5", complete_graph(5), 2), ("K5", complete_graph(5), 3), ("K33", complete_bipartite_graph(3, 3), 2),
             ("K33", complete_bipartite_graph(3, 3), 3), ("wheel4", wheel(4), 3), ("petersen", petersen(), 2)]
    for name, G, n in cases:
        P, t = clock(pure_braid_group, G, n)
        S, ts = clock(P.simplified)
        H = P.graph
        tv = "-"
        if ConfigurationSpace(H, n, ordered=True).num_configurations() <= 4 * REFERENCE_LIMIT:
            rep, tv = clock(verify, P)
            assert rep.ok, str(rep)
            tv = f"{tv:6.2f}s"
        ref = "-"
        if ConfigurationSpace(H, n, ordered=True).num_configurations() <= REFERENCE_LIMIT:
            R, tr = clock(cube_presentation, H, n, ordered=True, base=P.base)
            ok = "=" if R.simplified().abelian_invariants() == S.abelian_invariants() else "DIFFERENT"
            ref = f"{tr:7.2f}s {R.num_generators:5d}/{R.num_relators:<6d} H1 {ok}"
        print(f"P_{n}({name:<9}) {H.num_vertices:3d}v {t:7.2f}s {P.num_generators:5d}/{P.num_relators:<6d} "
              f"simplified {ts:6.2f}s {S.num_generators:4d}/{S.num_relators:<5d} verify {tv:>7} "
              f"components {P.notes['components']:3d} | reference {ref}", flush=True)


if __name__ == "__main__":
    what = sys.argv[1:] or ["fs", "big", "incremental", "families", "pure"]
    for w in what:
        {"fs": fs, "families": families, "big": big, "incremental": incremental, "pure": pure,
         "incremental-big": lambda: incremental(big=True),
         "incremental-hanging": lambda: incremental(hanging=True),
         "incremental-sizes": incremental_sizes, "incremental-kept": incremental_kept,
         "incremental-families": incremental_families}[w]()

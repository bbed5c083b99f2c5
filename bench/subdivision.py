"""Benchmark of the reduction to a smaller subdivision (braidlang.subdivision_map).

    python bench/subdivision.py               # both tables
    python bench/subdivision.py reduction     # over-subdivided inputs, with and without the reduction
    python bench/subdivision.py incremental   # topological B_n(G + e) after B_n(G), against from scratch

``reduction``: K_4, K_5, theta_3 and a tree (random_tree(8, seed=4)), each
edge subdivided into 4 and 8 pieces, n = 2, 3, 4, discrete and topological
(these graphs are sufficiently subdivided, so both compute on the same graph
and both are reduced).  Columns: the graph computed on (vertices/edges) and
the one the engine ran on, CPU time of braid_group with the reduction and
with ``reduce_subdivision=False`` and their ratio, generators/relators both
ways, CPU time of simplified() both ways, CPU time of verify() on the reduced
result (its motions live on the big graph; the H_1 check is skipped above
verify's cell limit, marked "skip") and of verify() on the presentation the
engine made on the small graph (``B.notes["small"]``), and whether the
abelian invariants of the simplified presentations agree.  braid_group times
are the best of 3 cold runs.

``incremental``: graphs built by construction steps, then one more step; the
second braid_group after the first (the engine's memo and the subdivision
reused) against the same call with every cache cleared, best of 3 each.
CPU time (time.process_time) throughout: the machine is shared.
"""
from __future__ import annotations

import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from braidlang import engine, groups  # noqa: E402
from braidlang.families import complete_graph, random_tree, theta, wheel  # noqa: E402
from braidlang.graph import Graph  # noqa: E402
from braidlang.groups import braid_group  # noqa: E402
from braidlang import verify as verify_module  # noqa: E402
from braidlang.verify import verify  # noqa: E402


REPEAT = 3  # best of 3 CPU times: the small cases take milliseconds


def clock(f, *a, **k):
    t = time.process_time()
    r = f(*a, **k)
    return r, time.process_time() - t


def best(f, *a, **k):
    """The result and the least CPU time of REPEAT cold runs (caches cleared)."""
    times = []
    for _ in range(REPEAT):
        clear()
        r, t = clock(f, *a, **k)
        times.append(t)
    return r, min(times)


def clear() -> None:
    engine.clear_cache()
    groups._SUBDIVISIONS.clear()
    getattr(verify_module, "_CACHE", {}).clear()  # H_1 of the complex, per graph and base


def reduction_table() -> None:
    bases = [("K4", complete_graph(4)), ("K5", complete_graph(5)), ("theta3", theta(3)),
             ("tree8", random_tree(8, seed=4))]
    print(f"{'graph':10s} {'n':>2s} {'kind':5s} {'G V/E':>8s} {'small V/E':>9s} {'reduced':>8s} "
          f"{'full':>8s} {'x':>5s} {'gens/rels red':>14s} {'gens/rels full':>15s} {'simp red':>8s} "
          f"{'simp full':>9s} {'verify on G':>13s} {'on small':>13s} H1")
    for name, G0 in bases:
        for pieces in (4, 8):
            G = G0.subdivide(pieces)
            for n in (2, 3, 4):
                for discrete in (True, False):
                    B, t = best(braid_group, G, n, discrete=discrete)
                    S, ts = clock(B.simplified)
                    U, tu = best(braid_group, G, n, discrete=discrete, reduce_subdivision=False)
                    SU, tsu = clock(U.simplified)
                    clear()
                    rep, tv = clock(verify, B)
                    assert rep.ok, str(rep)
                    skipped = "skipped" in rep.checks[-1][2]
                    small = B.notes.get("small")
                    tvs, small_skipped = None, False
                    if small is not None:
                        rep2, tvs = clock(verify, small)
                        assert rep2.ok, str(rep2)
                        small_skipped = "skipped" in rep2.checks[-1][2]
                    smap = B.notes.get("subdivision_map")
                    K = smap.small if smap is not None else B.graph
                    same = "=" if S.abelian_invariants() == SU.abelian_invariants() else "DIFFERENT"
                    print(f"{name + 'x' + str(pieces):10s} {n:2d} {'disc' if discrete else 'top':5s} "
                          f"{B.graph.num_vertices:>3d}/{B.graph.num_edges:<4d} {K.num_vertices:>3d}/{K.num_edges:<4d} "
                          f"{t:7.3f}s {tu:7.3f}s {tu / max(t, 1e-4):5.1f} "
                          f"{B.num_generators:>6d}/{B.num_relators:<7d} {U.num_generators:>6d}/{U.num_relators:<8d} "
                          f"{ts:7.3f}s {tsu:8.3f}s {tv:7.3f}s{' skip' if skipped else '     '} "
                          f"{'-' if tvs is None else f'{tvs:7.3f}s'}{' skip' if small_skipped else '     '} "
                          f"{same}", flush=True)


def _built(name: str) -> Graph:
    if name == "K4+":
        return (Graph.segment("1", "2", "3").close_cycle("1", "3").add_hanging_edge("1", "4")
                .close_cycle("4", "2").close_cycle("4", "3"))
    if name == "chain":
        return (Graph.segment("a", "v", "b").add_hanging_edge("v", "c").close_cycle("a", "c")
                .add_hanging_edge("a", "d").close_cycle("b", "d").add_hanging_edge("c", "x"))
    raise KeyError(name)


def incremental_table() -> None:
    cases = [
        ("K4 + hanging edge", _built("K4+"), lambda G: G.add_hanging_edge("1", "x")),
        ("K4 + parallel edge", _built("K4+"), lambda G: G.add_edge("1", "2")),
        ("K4 + loop", _built("K4+"), lambda G: G.add_edge("3", "3")),
        ("K5 + hanging edge", complete_graph(5), lambda G: G.add_hanging_edge("1", "x")),
        ("K5 + parallel edge", complete_graph(5), lambda G: G.add_edge("1", "2")),
        ("W5 + hanging edge", wheel(5), lambda G: G.add_hanging_edge("1", "x")),
        ("graph + hanging edge", _built("chain"), lambda G: G.add_hanging_edge("v", "y")),
        ("graph + edge at a leaf", _built("chain"), lambda G: G.add_edge("x", "b")),
        # over-subdivided inputs: the engine runs on the shortened copies
        ("K4x8 + hanging edge", complete_graph(4).subdivide(8), lambda G: G.add_hanging_edge("1", "x")),
        ("K4x8 + parallel edge", complete_graph(4).subdivide(8), lambda G: G.add_edge("1", "2")),
    ]
    print(f"{'case':24s} {'n':>2s} {'incremental':>11s} {'scratch':>9s} {'x':>6s} {'reused':>6s} "
          f"{'V/E inc':>8s} {'V/E scratch':>11s} H1")
    for name, G, step in cases:
        G2 = step(G)
        for n in (2, 3, 4):
            times = []
            for _ in range(REPEAT):
                clear()
                B1 = braid_group(G, n)
                B2, ti = clock(braid_group, G2, n)
                times.append(ti)
            ti = min(times)
            E1, E2 = B1.notes["engine"], B2.notes["engine"]
            reused = E2 is not E1 and all(E2.subs.get(k) is v for k, v in E1.subs.items())
            B3, tf = best(braid_group, G2, n)
            same = "=" if B2.abelian_invariants() == B3.abelian_invariants() else "DIFFERENT"
            print(f"{name:24s} {n:2d} {ti:10.3f}s {tf:8.3f}s {tf / max(ti, 1e-4):6.1f} "
                  f"{'yes' if reused else 'no':>6s} {B2.graph.num_vertices:>3d}/{B2.graph.num_edges:<4d} "
                  f"{B3.graph.num_vertices:>5d}/{B3.graph.num_edges:<5d} {same}", flush=True)


if __name__ == "__main__":
    what = sys.argv[1:] or ["reduction", "incremental"]
    if "reduction" in what:
        reduction_table()
        print()
    if "incremental" in what:
        incremental_table()

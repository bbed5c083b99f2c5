"""Timing of ``simplified()`` and ``verify()`` on the engine's presentations,
and of GAP's ``SimplifiedFpGroup`` on the same inputs when GAP is installed.

    python bench/simplify.py            # fs cases (B_4(K_5), B_5(K_5), B_3(K_6), ...) and big B_2
    python bench/simplify.py fs big gap # any of: fs, big, cube, gap (gap adds GAP's figures)
    python bench/simplify.py cube gap   # raw cube-complex presentations (bench/tietze.py's builder)
    python bench/simplify.py fs 60      # search_length 60 in simplified() (fewer generators)

Prints CPU time of this process (the machine is shared) and the sizes before
and after.  The engine's time is printed for reference only.
"""
from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, os.path.join(os.path.dirname(__file__), ".."))

from braidlang import engine  # noqa: E402
from braidlang.families import complete_bipartite_graph, complete_graph, grid, random_multigraph, theta  # noqa: E402
from braidlang.groups import braid_group  # noqa: E402
from braidlang.verify import verify  # noqa: E402


def clock(f, *a, **k):
    t = time.process_time()
    r = f(*a, **k)
    return r, time.process_time() - t


def gap_command() -> list[str] | None:
    spec = importlib.util.find_spec("gap")
    for root in (spec.submodule_search_locations or []) if spec else []:
        if (Path(root) / "gap").is_file() and (Path(root) / "lib" / "init.g").is_file():
            return [str(Path(root) / "gap"), "-l", root, "-q", "-b", "-A"]
    return None


def gap_simplify(P) -> str:
    """GAP's SimplifiedFpGroup on P: its own runtime (ms) and the sizes."""
    cmd = gap_command()
    if cmd is None:
        return "GAP not installed"
    script = P.gap() + "\n" + (
        't := Runtime();; H := SimplifiedFpGroup(G);; t := Runtime() - t;;\n'
        'Print("@", t, " ", Length(GeneratorsOfGroup(H)), " ", Length(RelatorsOfFpGroup(H)), " ",'
        ' Sum(List(RelatorsOfFpGroup(H), Length)), "\\n");\nQUIT;\n')
    with tempfile.NamedTemporaryFile("w", suffix=".g", delete=False) as f:
        f.write(script)
    try:
        run = subprocess.run(cmd + [f.name], capture_output=True, text=True, timeout=900, stdin=subprocess.DEVNULL)
    finally:
        os.unlink(f.name)
    m = re.search(r"@(\d+) (\d+) (\d+) (\d+)", run.stdout)
    if not m:
        return "GAP failed: " + (run.stdout + run.stderr)[-200:]
    ms, g, r, L = map(int, m.groups())
    return f"GAP {ms / 1000:6.2f}s -> {g}/{r} (length {L})"


SEARCH_LENGTH = 15


def row(name: str, G, n: int, *, do_verify: bool = True, with_gap: bool = False) -> None:
    engine.clear_cache()
    B, t = clock(braid_group, G, n)
    S, ts = clock(B.simplified, SEARCH_LENGTH)
    line = (f"{name:<14} n={n} engine {t:6.2f}s raw {B.num_generators:5d}/{B.num_relators:<6d} "
            f"simplified {ts:6.2f}s -> {S.num_generators:4d}/{S.num_relators:<6d} "
            f"(length {sum(len(r) for r in S.relators)})")
    if do_verify:
        rep, tv = clock(verify, B)
        assert rep.ok, str(rep)
        line += f" verify {tv:6.2f}s"
        fs_tool = FS_TOOL.get((name, n))
        if fs_tool is not None:
            total = t + ts + tv
            line += f"; all three {total:.2f}s, FS tool {fs_tool}s: {fs_tool / total:.1f}x"
    print(line, flush=True)
    if with_gap:
        print(f"{'':14}     {gap_simplify(B)}", flush=True)


FS = [("K5", complete_graph(5), 4), ("K5", complete_graph(5), 5), ("K4", complete_graph(4), 6),
      ("K4", complete_graph(4), 7), ("K6", complete_graph(6), 3),
      ("K33", complete_bipartite_graph(3, 3), 5), ("theta3", theta(3), 10)]
# seconds of the Farley-Sabalka tool on the same cases (bench/README.md)
FS_TOOL = {("K5", 4): 5.2, ("K5", 5): 101.0, ("K4", 6): 6.1, ("K4", 7): 36.0, ("K6", 3): 4.3,
           ("K33", 5): 15.9, ("theta3", 10): 10.1}
BIG = [("grid10x16", grid(10, 16)),
       ("random100x300", random_multigraph(100, 300, seed=1, loops=False, multiple=False))]


def cube() -> None:
    """Raw cube-complex presentations (no motions): simplify alone, and GAP."""
    sys.path.insert(0, os.path.dirname(__file__))
    from tietze import cube_presentation  # bench/tietze.py's builder
    from braidlang.presentation import Presentation
    from braidlang.families import complete_graph as K
    for name, G, n in [("K7 cube", K(7), 3), ("grid4x4 cube", grid(4, 4), 3), ("grid5x5 cube", grid(5, 5), 3)]:
        ng, rels = cube_presentation(G, n)
        P = Presentation([f"g{i + 1}" for i in range(ng)], rels)
        S, ts = clock(P.simplified, SEARCH_LENGTH)
        print(f"{name:<14} n={n} raw {ng:5d}/{len(rels):<6d} simplified {ts:6.2f}s -> "
              f"{S.num_generators:4d}/{S.num_relators:<6d} (length {sum(len(r) for r in S.relators)})", flush=True)
        if "gap" in sys.argv:
            print(f"{'':14}     {gap_simplify(P)}", flush=True)


if __name__ == "__main__":
    what = sys.argv[1:] or ["fs", "big"]
    if "60" in what:
        SEARCH_LENGTH = 60
    g = "gap" in what
    if "cube" in what:
        cube()
    if "fs" in what:
        for name, G, n in FS:
            row(name, G, n, with_gap=g)
    if "big" in what:
        for name, G in BIG:
            row(name, G, 2, do_verify=False, with_gap=g)

"""QA walk 11: the engine's descriptions of its generators say what is true of
the generators' loops, and its trace adds up (issue 3).

Every claim an engine description makes ("two robots swap at v using edges a,
b, c", "one robot runs around the cycle closed by edge h while the others wait
at X", "stable letter of ...: one robot crosses it") is checked here against the
loop itself: who moves, who ends where, which edges it uses, the net crossings
of the new edge.  The loop is the one braid_group hands out (the RAAG normal
form of the engine's word, MATH.md 6) at the subproblem where it was made.
"""
from __future__ import annotations

import re

import networkx as nx

from braidlang import braid_group, is_null_homotopic, pure_braid_group
from braidlang.engine import Product, SplitSub, _loop_facts
from braidlang.families import (complete_bipartite_graph, complete_graph, cycle, random_multigraph,
                                random_tree, star, theta, wheel)
from braidlang.graph import Graph
from braidlang.groups import _top
from braidlang.homotopy import Pile


def _edges(motion) -> set[int]:
    return {abs(x) - 1 for x in motion.word}


def _moved_off(motion) -> list[int]:
    """The robots (numbered by the start) that end at another robot's start."""
    return sorted(_loop_facts(motion.graph, motion.start_idx, motion.word)[1])


# ---------------------------------------------------------------- the known defect
def test_star4_hanging_edge_stable_letter_is_no_swap():
    """g3 of B_2(star(4)) brings each robot back to its own start (no exchange)
    and uses edge 1 too: it was described as "two robots swap at v using
    edges 3, 2, 0"."""
    B = braid_group(star(4), 2, discrete=True)
    g1, g2, g3 = B.generators
    assert _moved_off(g3.motion) == [] and _edges(g3.motion) == {0, 1, 2, 3}
    assert "swap" not in g3.description
    assert g3.description.endswith("[made as: stable letter of hanging edge 3 at v for the branches of "
                                   "edges 2 and 0, using edges 3, 2, 0, 1]")
    # g2 is a swap, but its loop brings the robot at 1 in along edge 0 as well
    assert _moved_off(g2.motion) == [0, 1] and _edges(g2.motion) == {0, 1, 2, 3}
    assert g2.description.endswith("[made as: two robots swap at v using edges 3, 2, 1, 0]")
    # g1 was right and stays as it was
    assert g1.description == ("the robots at 1 and v exchange places, passing at v "
                              "[made as: two robots swap at v using edges 2, 1, 0]")
    assert _edges(g1.motion) == {0, 1, 2}


def test_a_conjugated_swap_says_which_edges_the_whole_loop_uses():
    """B_3(star(4)) g1 is the swap at v made in UD(star(3), 2) with the third
    robot waiting at 4, conjugated to the base: its loop also uses edge 3."""
    B = braid_group(star(4), 3, discrete=True)
    g1 = B.generators[0]
    assert _edges(g1.motion) == {0, 1, 2, 3} and _moved_off(g1.motion) == [1, 2]
    assert g1.description == ("the robots at v and 2 exchange places, passing at v; the robot at 1 "
                              "steps aside and returns [made as: two robots swap at v using edges 2, "
                              "1, 0; the whole loop uses edges 0, 1, 2, 3]")
    # carried from a smaller subdivision: a G' edge names one edge of its chain
    B = braid_group(random_tree(7, seed=0), 2, discrete=True)
    assert B.generators[0].description.endswith(
        "[made as: two robots swap at 3 using edges 6, 5, 2, 0; the whole loop uses edges "
        "0, 1, 2, 3, 4, 5, 6]")
    assert _edges(B.generators[0].motion) == set(range(7))


def test_swap_edges_are_those_of_the_normal_form():
    """The loop braid_group hands out is the RAAG normal form, which can drop
    an edge that the engine's word used there and back (edge 4 here)."""
    B = braid_group(random_multigraph(7, 9, seed=2), 2)
    g2 = B.generators[1]
    m = re.search(r"swap at \S+ using edges ([\d, ]+)\]$", g2.description)
    assert m is not None
    assert {int(x) for x in m[1].split(",")} == _edges(g2.motion) == {0, 1, 3, 9}
    assert _moved_off(g2.motion) == [0, 1]


def test_cycle_stable_letter_where_the_robots_go_round_together():
    """On C_4 with 2 robots the generator moves both robots once around the
    cycle (they exchange places): "one robot runs around the cycle closed by
    edge 3" was false; what the engine did is true."""
    B = braid_group(cycle(4), 2, discrete=True)
    (g,) = B.generators
    assert _moved_off(g.motion) == [0, 1]
    assert g.description == ("the robots at 1 and 2 exchange places, together going once around the "
                             "cycle 1 - 2 - 3 - 4 - 1 (edges 0, 1, 2, 3) [made as: stable letter of the "
                             "cycle closed by edge 3 (4 - 1): one robot crosses it]")
    assert sum(1 if x > 0 else -1 for x in g.motion.word if abs(x) == 4) == 1


def test_one_robot_runs_around_while_the_other_steps_aside():
    """When everyone returns and one robot alone carries the crossing, the
    paper's wording stays ("one robot runs around the cycle closed by edge h")."""
    B = braid_group(complete_graph(4), 2, discrete=True)
    texts = [g.description for g in B.generators]
    runs = [g for g in B.generators if "made as: one robot runs around the cycle" in g.description]
    assert runs, texts
    for g in runs:
        h = int(re.search(r"closed by edge (\d+)\]", g.description)[1])
        assert _moved_off(g.motion) == []
        _, _, _, net = _loop_facts(g.motion.graph, g.motion.start_idx, g.motion.word, h)
        assert list(net.values()) in ([1], [-1])


# ------------------------------------------------- every claim at its subproblem
def _graphs() -> list[tuple[str, Graph]]:
    loopy = Graph.from_edges(["a", "v", "b", "c"], [("a", "v"), ("v", "b"), ("v", "c"), ("b", "b"),
                                                    ("c", "v"), ("a", "v")])
    out = [(f"star{k}", star(k)) for k in (3, 4, 5)]
    out += [(f"tree{s}", random_tree(8, seed=s)) for s in range(4)]
    out += [(f"C{m}", cycle(m)) for m in (3, 4, 5)]
    out += [("theta3", theta(3)), ("theta3_2", theta(3, 2)), ("K4", complete_graph(4)),
            ("K33", complete_bipartite_graph(3, 3)), ("W4", wheel(4)), ("loopy", loopy)]
    out += [(f"mg{s}", random_multigraph(5 + s % 3, 7 + s % 3, seed=s)) for s in range(6)]
    return out


def _cases():
    for name, G in _graphs():
        for n in (2, 3):
            for discrete in (True, False):
                if n <= G.num_vertices and (discrete or n == 2 or G.num_edges <= 6):
                    yield name, G, n, discrete


def _check_stable_letters(S: SplitSub, counts: dict) -> list[str]:
    """The claims of S's stable-letter descriptions that its loops contradict."""
    g = S.engine.graph
    names = g.vertices
    wrong = []
    for Y in S.ys:
        if Y.goff < 0:
            continue
        d, w = S.descs[Y.goff], S.gens[Y.goff]
        nf = Pile(g).extend(w).normal_form() if len(w) > 8 else w
        moved, permuted, used, net = _loop_facts(g, S.base, nf, S.e)
        raw_moved = _loop_facts(g, S.base, w)[0]
        sign = sum(1 if x > 0 else -1 for x in w if abs(x) == S.e + 1)
        if m := re.fullmatch(r"two robots swap at (\S+) using edges ([\d, ]+)", d):
            counts["swap"] += 1
            ok = len(permuted) == 2 and {int(x) for x in m[2].split(",")} == used
        elif m := re.fullmatch(r"stable letter of hanging edge \d+ at \S+ for the branches of edges "
                               r"\d+ and \d+, using edges ([\d, ]+)", d):
            counts["hanging"] += 1
            ok = len(permuted) != 2 and {int(x) for x in m[1].split(",")} == used
        elif m := re.fullmatch(r"one robot runs around the cycle closed by edge \d+ while the others "
                               r"wait at (.*)", d):
            counts["alone"] += 1
            still = sorted(names[S.base[i]] for i in range(S.k) if i not in moved)
            ok = len(moved) == 1 and sign == 1 and still == sorted(m[1].split(", "))
        elif m := re.fullmatch(r"one robot runs around the cycle closed by edge \d+; the others wait "
                               r"at (.*) while it crosses", d):
            counts["aside"] += 1
            # the others are at Y's base when the engine's word crosses e
            pos, at = list(S.base), None
            for x in w:
                a, b = g.ends[abs(x) - 1] if x > 0 else g.ends[-x - 1][::-1]
                if abs(x) == S.e + 1:
                    at = sorted(names[p] for p in pos if p != a)
                    break
                pos[pos.index(a)] = b
            ok = (not permuted and len(net) == 1 and list(net.values()) == [1]
                  and at == sorted(m[1].split(", ")) == sorted(names[p] for p in Y.base))
        elif m := re.fullmatch(r"stable letter of the cycle closed by edge \d+ \((\S+) - (\S+)\): one "
                               r"robot crosses it while the others wait at (.*)", d):
            counts["together"] += 1
            ok = (sign == 1 and (m[1], m[2]) == (names[S.u], names[S.v]) and len(raw_moved) > 1
                  and (permuted or len(net) != 1)
                  and sorted(m[3].split(", ")) == sorted(names[p] for p in Y.base))
        elif d == f"one robot runs around the cycle closed by edge {S.e}":
            counts["one"] = counts.get("one", 0) + 1  # k = 1 only: not a SplitSub
            ok = len(moved) == 1 and sign == 1
        else:
            counts["cylinder"] += 1
            ok = d.startswith("stable letter of the cylinder over UD(") and f"x edge {S.e} " in d
        if not ok:
            wrong.append(f"k={S.k}: {d!r}: moved {moved}, permuted {permuted}, edges {sorted(used)}")
    return wrong


def test_every_stable_letter_description_is_true_of_its_loop():
    """About 1500 stable letters on stars, trees, cycles, thetas, K_4, K_{3,3},
    a wheel and multigraphs with loops and multiple edges, n = 2, 3, discrete
    and topological: each claim holds of the loop it describes."""
    counts: dict = {k: 0 for k in ("swap", "hanging", "alone", "aside", "together", "cylinder")}
    wrong = []
    for name, G, n, discrete in _cases():
        E = braid_group(G, n, discrete=discrete).notes["engine"]
        for S in list(E.subs.values()):
            if isinstance(S, SplitSub) and not S.info.get("gens_only"):
                wrong += [f"{name} n={n} discrete={discrete} {x}" for x in _check_stable_letters(S, counts)]
    assert not wrong, "\n".join(wrong[:10])
    # every kind of text occurs, so each check above has run
    assert min(counts.values()) > 0, counts


def test_generators_at_the_top_level_and_their_narration():
    """The generators users get: never null-homotopic (the narration says "not
    null-homotopic" only when true); "exchange places" only when the two
    robots do; a swap's "made as" only when the loop is a transposition."""
    for name, G, n, discrete in _cases():
        for B in (braid_group(G, n, discrete=discrete),):
            for g in B.generators:
                m, d = g.motion, g.description
                assert m.is_loop and not is_null_homotopic(m), (name, n, g.name, d)
                walks_end = _loop_facts(m.graph, m.start_idx, m.word)[1]
                if "swap at" in d:
                    assert len(walks_end) == 2, (name, n, discrete, g.name, d)
                # the edges named: those of the whole loop, or the whole loop's said too
                if used := re.search(r"using edges (\d+(?:, \d+)*)(; the whole loop uses edges "
                                     r"(\d+(?:, \d+)*))?\]$", d):
                    listed = used[3] or used[1]
                    assert {int(x) for x in listed.split(", ")} == _edges(m), (name, n, g.name, d)
                names = [m.graph.vertices[x] for x in m.start_idx]
                end = list(m.start_idx)
                for x in m.word:  # follow the robots to their ends
                    a, b = m.graph.ends[abs(x) - 1] if x > 0 else m.graph.ends[-x - 1][::-1]
                    end[end.index(a)] = b
                for a, b in re.findall(r"the robots at (\S+) and (\S+) exchange places", d):
                    i, j = names.index(a), names.index(b)
                    assert (m.graph.vertices[end[i]], m.graph.vertices[end[j]]) == (b, a), d


def test_pure_group_generators_cross_the_edge_they_name():
    """pure_braid_group: "robot r crosses edge e" / "robot r runs around the
    cycle closed by edge e": robot r does step along e (net once round for a
    cycle), and the loop is pure."""
    checked = 0
    for name, G, n, discrete in _cases():
        if G.num_edges > 7 or (n == 3 and not discrete):
            continue
        P = pure_braid_group(G, n, discrete=discrete)
        if any("carried" in line for line in P.trace):
            continue
        for g in P.generators:
            m = re.match(r"robot (\d+) (?:crosses edge|runs around the cycle closed by edge|runs around "
                         r"loop edge) (\d+)", g.origin)
            assert m, g.origin
            r, e = int(m[1]) - 1, int(m[2])
            _, permuted, _, net = _loop_facts(g.motion.graph, g.motion.start_idx, g.motion.word, e)
            assert not permuted
            if re.search(r"; robots .* wait$", g.origin):
                continue  # made in a factor, then conjugated to the base
            assert r in [q for q, _, _, f in g.motion.steps() if f == e], (name, n, g.origin)
            if "Cycles" in g.origin or "runs around" in g.origin:
                assert net.get(r) in (1, -1), (name, n, g.origin)
            checked += 1
    assert checked > 200


# ---------------------------------------------------------------------- the trace
def _expected_kind(G: Graph, T: SplitSub) -> str | None:
    """MATH.md 3's table, computed independently with networkx; None for the general step."""
    u, v = G.ends[T.e]
    M = nx.MultiGraph()
    M.add_nodes_from(T.vset)
    M.add_edges_from(G.ends[f] for f in T.eset if f != T.e)
    if nx.is_connected(M):
        return "pro:CreateCyclesUnordered"
    deg = {w: sum((G.ends[f][0] == w) + (G.ends[f][1] == w) for f in T.eset) for w in (u, v)}
    for leaf, other in ((u, v), (v, u)):
        if deg[leaf] == 1:
            return "pro:StretchHangingEdgeUnordered" if deg[other] == 2 else "pro:AddHangingEdgeUnordered"
    return None


def test_trace_names_the_right_proposition_and_its_counts_add_up():
    steps = 0
    for name, G, n, discrete in _cases():
        B = braid_group(G, n, discrete=discrete)
        E = B.notes["engine"]
        top = _top(E, n, None, [])
        subs = top.factors if isinstance(top, Product) else [top]
        chain = [T for S in subs for T in E.root_chain(S) if isinstance(T, SplitSub)]
        lines = [line for line in B.trace if line.startswith("edge ")]
        assert len(lines) == len(chain)
        for T, line in zip(chain, lines):
            want = _expected_kind(E.graph, T)
            if want is None:
                # a bridge; or an edge to a leaf subdivided from the leaf: the
                # hanging edge with its new vertex replaced by a segment, named so
                seg = re.fullmatch(r"pro:(AddHangingEdge|StretchHangingEdge)Unordered, with a hanging "
                                   r"segment of (\d+) edges", T.kind)
                if seg:
                    M = nx.MultiGraph()
                    M.add_edges_from(E.graph.ends[f] for f in T.eset if f != T.e)
                    parts = [c for c in nx.connected_components(M) if set(E.graph.ends[T.e]) & c]
                    path = [c for c in parts if nx.is_tree(M.subgraph(c)) and max(
                        d for _, d in M.subgraph(c).degree()) <= 2 and len(c) + 0 == int(seg[2])]
                    assert path, line
                else:
                    assert T.kind == "graph-of-spaces step (bridge)", line
            else:
                assert T.kind.startswith(want), (name, n, line)
            vertex_gens = sum(len(s.gens) for X in T.vs for s in X.factors)
            commutators = sum(len(X.factors[i].gens) * len(X.factors[j].gens) for X in T.vs
                              for i in range(len(X.factors)) for j in range(i + 1, len(X.factors)))
            factor_rels = sum(len(s.rels) for X in T.vs for s in X.factors)
            st, cr = T.info["stable_letters"], T.info["cylinder_relators"]
            assert vertex_gens + st == len(T.gens) and factor_rels + commutators + cr == len(T.rels)
            said = re.search(r"\+(\d+) stable letters?(?: \(((?:\d+ of them )?)taken as in the proof of "
                             r"pro:2pointGroupsUnordered: commutator relators\))?, \+(\d+) cylinder "
                             r"relators?; now (\d+) generators?, (\d+) relators?$", line)
            assert said, line
            assert tuple(map(int, said.group(1, 3, 4, 5))) == (st, cr, len(T.gens), len(T.rels)), line
            # the proof's stable letters are said, with how many when not all
            proof = len(T.info.get("proof_letters", ()))
            note = said.group(2)
            assert (note is not None) == (proof > 0), line
            assert note in (None, "" if proof == st else f"{proof} of them "), line
            steps += 1
        if len(subs) == 1 and chain and chain[-1] is subs[0]:
            # the last line's totals are the raw presentation's (before simplified())
            assert (len(B.generators), len(B.relators)) == (len(top.gens), len(top.rels))
    assert steps > 200

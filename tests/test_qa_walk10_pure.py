"""QA walkthrough 10: pure graph braid groups P_n(G) = pi_1 OD(G, n), end to end,
against computations that share no code with braidlang's complexes.

The oracle here builds the ordered cube complex OD(G, n) itself (configurations
as tuples of distinct vertices, 1-cells as one robot crossing an edge whose
other end is free, squares as two robots crossing edges with disjoint
closures), takes a BFS spanning tree of the base component and reads off
pi_1 as "non-tree 1-cells modulo squares"; H_1 by its own integer elimination.
Then the theory: Gal's Euler characteristic (stars: P_n free of rank
1 - n! chi(UC)), P_2 of cycles, the genus 6 / 4 surfaces, the numbers of
components of OD on paths and cycles, the index n! / c of P_n in B_n, and
the ordered planner's yes / no against the components.
"""
from __future__ import annotations

import json
import random
from collections import deque
from itertools import combinations, permutations
from math import comb, factorial

import pytest

from braidlang import Session
from braidlang.families import (complete_bipartite_graph, complete_graph, cycle, path_graph, random_multigraph,
                                random_tree, star, theta)
from braidlang.graph import Graph
from braidlang.groups import braid_group, components, pure_braid_group, pure_index_check
from braidlang.homomorphisms import count_homomorphisms
from braidlang.homotopy import are_homotopic
from braidlang.motion import Motion
from braidlang.planning import PlanningError, plan_motion, plan_ordered_motion
from braidlang.presentation import Generator, Presentation
from braidlang.subdivision_map import SubdivisionMap
from braidlang.verify import verify


# ------------------------------------------------------------------ the oracle
def _edges(G: Graph) -> list[tuple[int, int]]:
    ix = {v: i for i, v in enumerate(G.vertices)}
    return [(ix[a], ix[b]) for a, b in G.edges]


def _one_cells(nv: int, E, n: int):
    """(tail, robot slot, edge, head) for every 1-cell of OD; a loop edge is one
    1-cell from a configuration to itself."""
    out = []
    for c in permutations(range(nv), n):
        occ = set(c)
        for i, p in enumerate(c):
            for e, (a, b) in enumerate(E):
                if p == a and (a == b or b not in occ):
                    d = list(c)
                    d[i] = b
                    out.append((c, i, e, tuple(d)))
    return out


def od_oracle(G: Graph, n: int, base) -> tuple[int, list[list[int]], int]:
    """pi_1 of the component of ``base`` (vertex names, robot i at base[i]) in
    OD(G, n): (number of generators, relators, number of configurations)."""
    ix = {v: i for i, v in enumerate(G.vertices)}
    E = _edges(G)
    ones = _one_cells(G.num_vertices, E, n)
    key, adj = {}, {}
    for k, (t, i, e, h) in enumerate(ones):
        key[(t, i, e)] = k
        adj.setdefault(t, []).append((k, h))
        adj.setdefault(h, []).append((k, t))
    b = tuple(ix[x] for x in base)
    seen, tree, q = {b}, set(), deque([b])
    while q:
        x = q.popleft()
        for k, y in adj.get(x, []):
            if y not in seen:
                seen.add(y)
                tree.add(k)
                q.append(y)
    gens = [k for k, (t, _, _, _) in enumerate(ones) if t in seen and k not in tree]
    gi = {k: j + 1 for j, k in enumerate(gens)}
    rels = []
    for c in seen:
        occ = set(c)
        moves = [(i, e) for i, p in enumerate(c) for e, (a, bb) in enumerate(E) if p == a and (a == bb or bb not in occ)]
        for (i, e), (j, f) in combinations(moves, 2):
            if i == j or {E[e][0], E[e][1]} & {E[f][0], E[f][1]}:
                continue
            c1, c2 = list(c), list(c)
            c1[i], c2[j] = E[e][1], E[f][1]
            side = [(key[(c, i, e)], 1), (key[(tuple(c1), j, f)], 1), (key[(tuple(c2), i, e)], -1), (key[(c, j, f)], -1)]
            rels.append([s * gi[k] for k, s in side if k in gi])
    return len(gens), rels, len(seen)


def h1_oracle(ngen: int, rels) -> tuple[int, list[int]]:
    """(rank, torsion as prime powers) of Z^ngen / exponent rows, by integer
    elimination on dictionaries (no braidlang code)."""
    rows = []
    for r in rels:
        v: dict[int, int] = {}
        for x in r:
            v[abs(x) - 1] = v.get(abs(x) - 1, 0) + (1 if x > 0 else -1)
        v = {k: c for k, c in v.items() if c}
        if v:
            rows.append(v)
    divisors = []
    while rows:
        # the smallest entry as pivot; reduce its column and row until it divides them
        r0, c0 = min(((ri, ci) for ri, r in enumerate(rows) for ci in r), key=lambda rc: abs(rows[rc[0]][rc[1]]))
        p = rows[r0][c0]
        clean = True
        for ri, r in enumerate(rows):
            if ri != r0 and c0 in r:
                qt = r[c0] // p
                for ci, x in rows[r0].items():
                    y = r.get(ci, 0) - qt * x
                    if y:
                        r[ci] = y
                    else:
                        r.pop(ci, None)
                clean = clean and c0 not in r
        for ci in [c for c in rows[r0] if c != c0]:
            qt = rows[r0][ci] // p
            for r in rows:
                if c0 in r:
                    y = r.get(ci, 0) - qt * r[c0]
                    if y:
                        r[ci] = y
                    else:
                        r.pop(ci, None)
            clean = clean and ci not in rows[r0]
        if clean:
            divisors.append(abs(p))
            rows.pop(r0)
        rows = [r for r in rows if r]
    torsion = []
    for d in divisors:
        f = 2
        while d > 1:
            pe = 1
            while d % f == 0:
                d //= f
                pe *= f
            if pe > 1:
                torsion.append(pe)
            f += 1
    return ngen - len(divisors), sorted(torsion)


def _key(invariants: list[int]) -> tuple[int, list[int]]:
    """braidlang's abelian invariants (0 = Z, d = Z/d) as (rank, prime powers)."""
    return h1_oracle(len(invariants), [[i + 1] * d for i, d in enumerate(invariants) if d])


def _od_components(G: Graph, n: int):
    """A function: configuration (vertex indices) -> its component's root."""
    par = {c: c for c in permutations(range(G.num_vertices), n)}

    def find(x):
        while par[x] != x:
            par[x] = par[par[x]]
            x = par[x]
        return x
    for t, _, _, h in _one_cells(G.num_vertices, _edges(G), n):
        a, b = find(t), find(h)
        if a != b:
            par[a] = b
    return find, par


def test_oracle_itself():
    # P_2 of the triod is Z; OD(K_4, 2) is a graph with 12 vertices, 24 edges,
    # 6 squares: H_1 = Z^7 (chi = -6, H_2 = 0); Z / 4 splits as 4
    ng, rels, nv = od_oracle(star(3), 2, ["1", "v"])
    assert h1_oracle(ng, rels) == (1, []) and nv == 12
    ng, rels, nv = od_oracle(complete_graph(4), 2, ["1", "2"])
    assert (nv, ng, len(rels)) == (12, 24 - 11, 6) and h1_oracle(ng, rels) == (7, [])
    assert h1_oracle(2, [[1, 1, 1, 1, 2, 2, 2, 2, 2, 2]]) == (1, [2])  # gcd(4, 6) = 2
    assert h1_oracle(2, [[1] * 6, [2] * 4]) == (0, [2, 3, 4])  # Z/6 + Z/4
    assert _key([0, 0, 12]) == (2, [3, 4])


# ------------------------------------------------------------------ the corpus
def _corpus():
    out = [("triod", star(3), 2), ("star4", star(4), 3), ("theta3", theta(3), 3), ("K4", complete_graph(4), 3),
           ("K33", complete_bipartite_graph(3, 3), 2), ("cycle5", cycle(5), 3), ("path5", path_graph(5), 3),
           ("K4-n4", complete_graph(4), 4), ("star3-n4", star(3), 4),
           ("loops", Graph.from_edges(list("abc"), [("a", "a"), ("a", "b"), ("b", "c"), ("b", "c"), ("c", "a")]), 3),
           ("bridge", Graph.from_edges(list("abcdef"), [("a", "b"), ("b", "c"), ("c", "a"), ("c", "d"),
                                                       ("d", "e"), ("e", "f"), ("f", "d")]), 2),
           ("pieces", Graph.from_edges(list("abcdeg"), [("a", "b"), ("b", "c"), ("c", "a"), ("d", "e")]), 3)]
    for s in range(14):
        out.append((f"multigraph{s}", random_multigraph(5, 7, seed=s), 2))
        out.append((f"multigraph{s}", random_multigraph(5, 6, seed=100 + s), 3))
    for s in range(6):
        out.append((f"tree{s}", random_tree(5, seed=s), 3))
        out.append((f"forest{s}", random_multigraph(6, 5, seed=s, connected=False), 3))
    return out


CORPUS = _corpus()


@pytest.mark.parametrize("name,G,n", CORPUS, ids=[f"{c[0]}-n{c[2]}" for c in CORPUS])
def test_h1_and_s3_against_oracle_every_component(name, G, n):
    """Every component of OD(G, n) (the engine's base taken from each
    representative): H_1 and the numbers of homomorphisms onto Z/2, Z/3, S_3
    against the oracle's presentation of the same component."""
    for rep in components(G, n)[:4]:
        P = pure_braid_group(G, n, discrete=True, base=list(rep))
        assert tuple(P.base) == tuple(rep)
        ng, rels, _ = od_oracle(G, n, rep)
        rank, tors = h1_oracle(ng, rels)
        S = P.simplified()
        assert _key(S.abelian_invariants()) == (rank, tors), rep
        for p in (2, 3):  # onto Z/p: p^d - 1, d = dim H_1 (x) F_p
            d = rank + sum(1 for t in tors if t % p == 0)
            assert S.count_homomorphisms(f"Z{p}") == p ** d - 1
        if S.num_generators <= 6 and ng <= 40:
            assert S.count_homomorphisms("S3") == count_homomorphisms(ng, rels, "S3")


@pytest.mark.parametrize("G,n", [(star(3), 3), (theta(3), 2), (random_multigraph(4, 5, seed=3), 2),
                                 (random_tree(4, seed=2), 3), (cycle(3), 3)])
def test_topological_against_oracle_on_the_subdivision(G, n):
    P = pure_braid_group(G, n)
    ng, rels, _ = od_oracle(P.graph, n, P.base)
    assert _key(P.simplified().abelian_invariants()) == h1_oracle(ng, rels)
    assert verify(P).ok


def test_components_against_oracle_and_theory():
    # a path: the robots keep their order (n! components); a cycle: their
    # cyclic order ((n-1)! components) unless every vertex is taken (n!)
    for m in range(1, 7):
        for n in range(1, m + 1):
            assert len(components(path_graph(m), n)) == factorial(n)
            if m >= 3:
                want = factorial(n - 1) if n < m else factorial(n)
                assert len(components(cycle(m), n)) == want
    rng = random.Random(3)
    for s in range(40):
        G = random_multigraph(rng.randrange(1, 6), rng.randrange(0, 7), seed=s, connected=rng.random() < .5)
        ix = {v: i for i, v in enumerate(G.vertices)}
        for n in range(1, min(G.num_vertices, 3) + 1):
            find, par = _od_components(G, n)
            reps = components(G, n)
            roots = {find(tuple(ix[x] for x in r)) for r in reps}
            assert len(reps) == len(roots) == len({find(c) for c in par})


# ------------------------------------------------------------------ theory
def _gal_star(k: int, n: int) -> int:
    """chi(UC(K_{1,k}, n)): the t^n coefficient of (1 + (1 - k) t) / (1 - t)^k."""
    return comb(n + k - 1, n) + (1 - k) * comb(n + k - 2, n - 1)


@pytest.mark.parametrize("k,n", [(3, 2), (3, 3), (3, 4), (4, 2), (4, 3), (5, 2)])
def test_star_is_free_of_the_euler_rank(k, n):
    # OC(K_{1,k}, n) is connected and aspherical of dimension 1 up to homotopy:
    # P_n is free of rank 1 - chi(OC) = 1 - n! chi(UC)
    S = pure_braid_group(star(k), n).simplified()
    rank = 1 - factorial(n) * _gal_star(k, n)
    assert (S.num_generators, S.num_relators) == (rank, 0)
    # the same on a subdivision longer than needed (carried across)
    if n == 3:
        S = pure_braid_group(star(k).subdivide(5), n, discrete=True).simplified()
        assert (S.num_generators, S.num_relators) == (rank, 0)


def test_cycles_and_surfaces():
    for m in (3, 4, 6):
        S = pure_braid_group(cycle(m), 2).simplified()
        assert (S.num_generators, S.num_relators, S.notes["components"]) == (1, 0, 1)
        S = pure_braid_group(cycle(m), 3).simplified()
        assert S.abelian_invariants() == [0] and S.notes["components"] == 2
    for G, genus in ((complete_graph(5), 6), (complete_bipartite_graph(3, 3), 4)):
        S = pure_braid_group(G, 2).simplified()
        assert S.abelian_invariants() == [0] * (2 * genus) and S.num_relators == 1
        # one relator in which every generator occurs once with each sign
        assert sorted(map(abs, S.relators[0].letters)) == sorted(list(range(1, 2 * genus + 1)) * 2)


@pytest.mark.parametrize("G,n,discrete", [(star(3), 2, True), (complete_graph(4), 3, True), (cycle(5), 3, True),
                                          (theta(3), 3, False), (random_multigraph(5, 6, seed=4), 3, True),
                                          (random_tree(5, seed=1), 3, True), (path_graph(4), 3, True)])
def test_index_in_braid_group(G, n, discrete):
    r = pure_index_check(G, n, discrete=discrete)
    assert r["ok"] and r["index"] == factorial(n) // r["components"]


# ------------------------------------------------------------------ motions and words
def _product(P, letters, start):
    gm = [g.motion for g in P.generators]
    m = Motion(P.graph, start, (), ordered=P.ordered)
    for a in letters:
        m = m * (gm[a - 1] if a > 0 else gm[-a - 1].inverse())
    return m


@pytest.mark.parametrize("G,n,discrete,shuffle", [(random_multigraph(5, 7, seed=1), 2, True, False),
                                                  (complete_graph(4), 3, True, True),
                                                  (theta(3, 5), 2, True, True),
                                                  (star(3).subdivide(5), 3, True, True),
                                                  (random_multigraph(4, 5, seed=2), 2, False, True)])
def test_rewriting_random_ordered_loops(G, n, discrete, shuffle):
    """A random ordered walk closed by a planned ordered motion: its word, as
    a product of generator motions, is homotopic to it (in P and in its
    simplification); forgotten to an unordered loop, its word in B_n is too."""
    rng = random.Random(n)
    base = rng.sample(G.vertices, n) if shuffle else None
    P = pure_braid_group(G, n, discrete=discrete, base=base)
    S = P.simplified()
    B = braid_group(G, n, discrete=discrete, base=list(P.base))
    H = P.graph
    assert B.graph == H and all(g.motion.ordered and g.motion.start == P.base == g.motion.end for g in P.generators)
    done = 0
    for t in range(6):
        w = Motion.random_walk(H, P.base, 30, seed=rng.randrange(10 ** 6), ordered=True)
        try:
            loop = w * plan_motion(H, list(w.end), list(P.base), ordered=True)
        except PlanningError:
            continue
        for Q in (P, S):
            assert are_homotopic(_product(Q, Q.rewrite(loop).letters, loop.start_idx), loop)
        u = Motion(H, loop.start_idx, loop.word)  # the image in B_n
        got = _product(B, B.rewrite(loop).letters, B.generators[0].motion.start_idx if B.generators else u.start_idx)
        assert are_homotopic(got, u)
        done += 1
    assert done >= 3


def test_verify_rejects_broken_pure_presentations():
    P = pure_braid_group(complete_graph(4), 3).simplified()
    gens, H = P.generators, P.graph
    assert verify(P).ok

    def pres(gs, rels=()):
        return Presentation(gs, list(rels), graph=H, robots=3, ordered=True, base=P.base)
    # a generator dropped: H_1 is not generated
    assert not verify(pres(gens[1:], [])).ok
    # in the free P_2(K_{1,4}) = F_5, a generator replaced by its square: the
    # same invariants, but the classes span an index-2 subgroup of H_1
    F = pure_braid_group(star(4), 2).simplified()
    assert (F.num_generators, F.num_relators) == (5, 0)
    sq = [Generator(g.name, g.motion * g.motion if i == 1 else g.motion, "") for i, g in enumerate(F.generators)]
    r = verify(Presentation(sq, [], graph=F.graph, robots=2, ordered=True, base=F.base))
    assert [c[1] for c in r.checks] == [True, True, False] and "do NOT generate" in r.checks[2][2]
    # with relators kept, a squared generator breaks a relator
    sq = [Generator(g.name, g.motion * g.motion if i == 1 else g.motion, "") for i, g in enumerate(gens)]
    assert not verify(pres(sq, P.relators)).checks[1][1]
    # a relator that does not hold
    r = verify(pres(gens, list(P.relators) + [[1]]))
    assert not r.checks[1][1]
    # an unordered swap of two robots is no loop of OD
    B = braid_group(complete_graph(4), 2, discrete=True)
    Q = pure_braid_group(complete_graph(4), 2, discrete=True)
    swap = next(Motion(Q.graph, g.motion.start, g.motion.word, ordered=True, check=False) for g in B.generators
                if Motion(Q.graph, g.motion.start, g.motion.word, ordered=True, check=False).end != g.motion.start)
    bad = Presentation(Q.generators[:-1] + [Generator("s", swap, "")], [], graph=Q.graph, robots=2, ordered=True,
                       base=Q.base)
    r = verify(bad)
    assert not r.checks[0][1] and "not a loop" in r.checks[0][2]


def test_json_and_language_agree():
    for G, n, d in ((star(3), 2, False), (complete_graph(4), 3, True), (cycle(4), 3, True), (theta(3), 2, False)):
        P = pure_braid_group(G, n, discrete=d)
        Q = Presentation.from_json(json.loads(json.dumps(P.to_json())))
        assert Q.ordered and Q.base == P.base and Q.graph == P.graph
        assert [g.motion.word for g in Q.generators] == [g.motion.word for g in P.generators]
        assert all(g.motion.ordered for g in Q.generators) and verify(Q).ok
        assert P.to_json()["ordered"] is True
    s = Session()
    s.run('A := AbelianInvariants(PureBraidGroup(Star(3), 3)); '
          'D := AbelianInvariants(DiscretePureBraidGroup(CompleteGraph(5), 3));')
    assert s["A"] == pure_braid_group(star(3), 3).abelian_invariants()
    assert s["D"] == pure_braid_group(complete_graph(5), 3, discrete=True).abelian_invariants()
    assert _key(s["D"]) == (31, [2])  # the oracle's H_1 of OD(K_5, 3), checked once by hand
    ng, rels, _ = od_oracle(complete_graph(5), 3, ["1", "2", "3"])
    assert h1_oracle(ng, rels) == (31, [2])


# ------------------------------------------------------------------ ordered planning
def test_ordered_planner_decides_like_the_components():
    """plan_ordered_motion succeeds exactly when start and goal lie in one
    component of OD (the oracle's union-find), by BFS and, with the searches
    switched off, by the group of loops at the goal set (loop_group)."""
    rng = random.Random(12)
    graphs = [random_multigraph(nv, nv + rng.randrange(-1, 2), seed=1000 + s, loops=False, multiple=False)
              for s, nv in enumerate([6, 6, 7, 7, 6, 7])] + [theta(3, 2), complete_bipartite_graph(2, 3)]
    yes = no = 0
    for G in graphs:
        ix = {v: i for i, v in enumerate(G.vertices)}
        for n in (G.num_vertices - 1, G.num_vertices - 2):
            find, _ = _od_components(G, n)
            for t in range(3):
                S = rng.sample(G.vertices, n)
                T = list(S)
                rng.shuffle(T)
                same = find(tuple(ix[x] for x in S)) == find(tuple(ix[x] for x in T))
                for kw in ({}, {"exhaustive_limit": 0, "search_limit": 0}):
                    try:
                        m = plan_ordered_motion(G, S, T, **kw)
                    except PlanningError as err:
                        assert not same and "undecided" not in str(err).lower()
                        no += 1
                    else:
                        assert same and m.ordered and list(m.start) == S and list(m.end) == T and m.is_valid()
                        yes += 1
    assert yes and no


# ------------------------------------------------------------------ carried descriptions
def test_carried_descriptions_name_the_edges_of_the_graph():
    """A group computed on a shorter subdivision and carried back renumbers
    the edges in its descriptions; the ends named with an edge were still
    those of the short graph ("edge 9 (e1.2 - b)" while edge 9 is e1.4 - b)."""
    G = theta(3).subdivide(5)
    S = SubdivisionMap(G, 2)
    assert S.reduces
    P = pure_braid_group(G, 2, discrete=True)
    assert "smaller subdivision" in P.trace[1]
    import re
    named = 0
    for g in P.generators:
        for k, a, b in re.findall(r"\bedge (\d+) \(([^()]*?) - ([^()]*?)\)", g.description):
            assert G.edges[int(k)] == (a, b), g.description
            named += 1
    assert named
    assert S.edge_numbers("crosses edge 8 (e2.2 - b) and edges 8, 0") == \
        f"crosses edge {S.small.origin[8]} ({' - '.join(G.edges[S.small.origin[8]])}) and edges {S.small.origin[8]}, 0"


def test_one_free_vertex_bipartite_two_components():
    # 5 robots on K_{3,3}: one free vertex, and a robot's move swaps the hole's
    # side, so OD has 2 components (the parity of the permutation against the
    # hole's side); the engine's H_1 of the base one against the oracle
    G = complete_bipartite_graph(3, 3)
    reps = components(G, 5)
    assert len(reps) == 2
    for rep in reps:
        P = pure_braid_group(G, 5, discrete=True, base=list(rep))
        ng, rels, nv = od_oracle(G, 5, rep)
        assert nv == 360 and _key(P.simplified().abelian_invariants()) == h1_oracle(ng, rels) == (181, [])


@pytest.mark.slow
def test_torsion_of_p4_k6():
    # discrete P_4(K_6): H_1 = Z^65 + (Z/2)^33 + (Z/4)^5, engine and oracle (about 5 s)
    P = pure_braid_group(complete_graph(6), 4, discrete=True)
    ng, rels, _ = od_oracle(P.graph, 4, P.base)
    assert _key(P.simplified().abelian_invariants()) == h1_oracle(ng, rels) == (65, [2] * 33 + [4] * 5)
    assert verify(P).ok


def test_components_and_the_cube_method_use_the_groups_graph():
    # a graph built by steps is computed on the subdivision that follows its
    # history; components() and method="cube" used smallest_subdivision(n),
    # whose vertices (e0.1, ...) the group's graph does not have
    from braidlang.graph import Graph
    from braidlang.groups import components
    G = Graph.segment("a", "b", "c").close_cycle("a", "c")
    P = pure_braid_group(G, 3)
    reps = components(G, 3, discrete=False)
    assert reps == [("a", "b", "c"), ("a", "c", "b")]
    assert all(v in P.graph.vertices for r in reps for v in r)
    for r in reps:
        Q = pure_braid_group(G, 3, base=list(r))
        assert Q.base == r and Q.abelian_invariants() == [0] and Q.verify().ok
    for f in (braid_group, pure_braid_group):
        assert f(G, 3, method="cube").graph.vertices == f(G, 3).graph.vertices


def test_unordered_motion_forgets_the_numbers():
    # P_2(triod) = Z is generated by the full twist: in B_2(triod) = Z (the
    # swap) it is the square of a generator
    import io
    from braidlang.families import star
    from braidlang.planning import plan_motion
    from braidlang.session import Session
    P, B = pure_braid_group(star(3), 2), braid_group(star(3), 2)
    m = P.motion(0).unordered()
    assert not m.ordered and m.word == P.motion(0).word
    w = B.rewrite(m)
    assert len(w.letters) == 2 and len(set(w.letters)) == 1
    from braidlang.word_problem import loop_of
    assert are_homotopic(loop_of(B, w.letters), m)
    swap = plan_motion(star(3), ["1", "2"], ["2", "1"], ordered=True)
    assert not swap.is_loop and swap.unordered().is_loop
    u = swap.unordered()
    assert u.unordered() is u
    s = Session(out=io.StringIO())
    assert s.run('m := UnorderedMotion(Motion(PureBraidGroup(Triod(), 2).1));; '
                 'AreHomotopic(Motion(Word(BraidGroup(Triod(), 2), m)), m);') is True
    assert s.run("Length(LettersOfWord(Word(BraidGroup(Triod(), 2), m)));") == 2

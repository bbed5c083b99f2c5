"""Tietze simplification: the group is preserved, the substitution is right,
and known groups come out in their standard shape."""
import itertools
import random
from collections import deque
from itertools import product, permutations

import pytest
from hypothesis import given, settings, strategies as st

from braidlang import families
from braidlang.abelian import abelian_invariants
from braidlang.homomorphisms import count_homomorphisms
from braidlang.tietze import simplify
from braidlang.words import Word


def rows(rels):
    out = []
    for r in rels:
        d = {}
        for x in r:
            d[abs(x) - 1] = d.get(abs(x) - 1, 0) + (1 if x > 0 else -1)
        out.append(d)
    return out


def cube_presentation(G, n):
    """Raw pi_1 UD(G, n): generators = 1-cells off a BFS tree, relators = squares
    (an independent builder, as in bench/tietze.py)."""
    V = range(G.num_vertices)
    cells, adj = {}, {}
    for k, (u, v) in enumerate(G.ends):
        for S in itertools.combinations([w for w in V if w not in (u, v)], n - 1):
            a, b = frozenset(S) | {u}, frozenset(S) | {v}
            c = cells[(k, frozenset(S))] = len(cells)
            adj.setdefault(a, []).append((b, c))
            adj.setdefault(b, []).append((a, c))
    base = frozenset(range(n))
    tree, seen, queue = set(), {base}, deque([base])
    while queue:
        x = queue.popleft()
        for y, c in adj.get(x, ()):
            if y not in seen:
                seen.add(y)
                tree.add(c)
                queue.append(y)
    gen = {c: None for (k, S), c in cells.items() if c not in tree and (S | {G.ends[k][0]}) in seen}
    gen = {c: i + 1 for i, c in enumerate(gen)}

    def let(k, S, s):
        g = gen.get(cells[(k, S)])
        return [] if g is None else [s * g]

    rels = []
    for k, f in itertools.combinations(range(G.num_edges), 2):
        (u, v), (x, y) = G.ends[k], G.ends[f]
        if len({u, v, x, y}) < 4:
            continue
        for S in itertools.combinations([w for w in V if w not in (u, v, x, y)], n - 2):
            S = frozenset(S)
            if (S | {u, x}) in seen:
                rels.append(let(k, S | {x}, 1) + let(f, S | {v}, 1) + let(k, S | {y}, -1)
                            + let(f, S | {u}, -1))
    return len(gen), rels


def S3_homs(n, rels):
    """All homomorphisms into S_3 by brute force (as tuples of permutations)."""
    S3 = list(permutations(range(3)))

    def mul(p, q):
        return tuple(q[p[i]] for i in range(3))

    def inv(p):
        r = [0] * 3
        for i, x in enumerate(p):
            r[x] = i
        return tuple(r)

    def ev(r, vals):
        cur = (0, 1, 2)
        for x in r:
            g = vals[abs(x) - 1]
            cur = mul(cur, g if x > 0 else inv(g))
        return cur

    return [vals for vals in product(S3, repeat=n) if all(ev(r, vals) == (0, 1, 2) for r in rels)], ev


small_presentations = st.integers(1, 4).flatmap(lambda n: st.tuples(
    st.just(n),
    st.lists(st.lists(st.sampled_from([i for g in range(1, n + 1) for i in (g, -g)]),
                      min_size=1, max_size=6), max_size=4)))


@settings(max_examples=120, deadline=None)
@given(small_presentations)
def test_simplification_preserves_the_group(case):
    n, rels = case
    new, kept, subst = simplify(n, rels)
    m = len(kept)
    assert abelian_invariants(n, rows(rels)) == abelian_invariants(m, rows([r.letters for r in new]))
    for target in ("Z2", "Z3", "S3"):
        assert (count_homomorphisms(n, rels, target) ==
                count_homomorphisms(m, [r.letters for r in new], target))
    assert count_homomorphisms(n, rels, "S3", onto=False) == \
        count_homomorphisms(m, [r.letters for r in new], "S3", onto=False)
    # kept generators map to themselves, in order
    assert kept == sorted(kept)
    for i, g in enumerate(kept):
        assert subst[g] == Word.generator(i)


@settings(max_examples=60, deadline=None)
@given(small_presentations, st.sampled_from([15, 60]))
def test_substitution_pulls_back_every_homomorphism(case, search_length):
    """Every homomorphism of the new group into S_3, composed with the
    substitution, kills every original relator; and the new relators are
    consequences: the homomorphisms correspond one to one (with either
    substring-search length)."""
    n, rels = case
    new, kept, subst = simplify(n, rels, search_length=search_length)
    homs, ev = S3_homs(len(kept), [r.letters for r in new])
    old_homs, _ = S3_homs(n, rels)
    pulled = set()
    for vals in homs:
        old_vals = tuple(ev(subst[g].letters, vals) for g in range(n))
        for r in rels:
            assert ev(r, old_vals) == (0, 1, 2)
        pulled.add(old_vals)
    assert pulled == set(old_homs)


def test_substitution_on_a_large_presentation_with_random_homomorphisms():
    # UD(K_{3,3}, 2) raw: 22 generators; check the pulled-back homomorphisms
    n, rels = cube_presentation(families.complete_bipartite_graph(3, 3), 2)
    new, kept, subst = simplify(n, rels)
    homs, ev = S3_homs(len(kept), [r.letters for r in new])
    assert len(homs) > 100
    for vals in random.Random(1).sample(homs, 50):
        old_vals = [ev(subst[g].letters, vals) for g in range(n)]
        assert all(ev(r, old_vals) == (0, 1, 2) for r in rels)


def test_trivial_and_duplicate_relators_go():
    new, kept, subst = simplify(2, [[1, 2, -1, -2], [2, 1, -2, -1], [-2, -1, 2, 1],
                                    [1, -1], [], [2, 1, 2, -1, -2, -2]])
    assert kept == [0, 1]
    assert [r.letters for r in new] == [(1, 2, -1, -2)]


def test_killing_and_identifying():
    # a = 1, b = c, d free
    new, kept, subst = simplify(4, [[1], [2, -3]])
    assert len(kept) == 2 and new == []
    assert subst[0].is_identity and subst[1] == subst[2]


def test_torsion_relators_stay():
    new, kept, subst = simplify(2, [[1, 1], [2, 2, 2], [1, 2, -1, -2]])
    assert kept == [0, 1] and sorted(len(r) for r in new) == [2, 3, 4]
    assert abelian_invariants(2, rows([r.letters for r in new])) == [2, 3]


@pytest.mark.parametrize("rank, extra, seed", [(1, 5, 0), (3, 10, 1), (6, 40, 2)])
def test_free_groups_lose_every_relator(rank, extra, seed):
    rng = random.Random(seed)
    n = rank + extra
    rels = []
    for j in range(rank, n):   # y_j = a random word in the earlier generators
        w = [rng.choice([1, -1]) * rng.randint(1, j) for _ in range(rng.randint(1, 5))]
        rels.append([-(j + 1)] + w)
    order = list(range(1, n + 1))
    rng.shuffle(order)
    perm = {g: order[g - 1] for g in range(1, n + 1)}
    rels = [[perm[abs(x)] * (1 if x > 0 else -1) for x in r] for r in rels]
    new, kept, subst = simplify(n, rels)
    assert new == [] and len(kept) == rank


@pytest.mark.parametrize("genus", [1, 2, 3])
def test_surface_relator_survives_redundant_generators(genus):
    rng = random.Random(genus)
    n0 = 2 * genus
    surface = []
    for i in range(genus):
        a, b = 2 * i + 1, 2 * i + 2
        surface += [-a, -b, a, b]
    rels = [surface]
    n = n0
    for _ in range(3 * genus):   # extra generators defined by words, also used in relators
        n += 1
        w = [rng.choice([1, -1]) * rng.randint(1, n - 1) for _ in range(rng.randint(2, 4))]
        rels.append([-n] + w)
        rels.append([n] + [-x for x in reversed(w)] + [1, -1])  # a redundant copy
    new, kept, subst = simplify(n, rels)
    assert len(kept) == 2 * genus
    assert len(new) == 1 and len(new[0]) == 4 * genus
    assert abelian_invariants(len(kept), rows([r.letters for r in new])) == [0] * (2 * genus)


def tree_rank(T):
    return sum((d - 1) * (d - 2) // 2 for d in (T.degree(v) for v in T.vertices) if d >= 3)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_two_robots_on_a_tree_give_a_free_group(seed):
    T = families.random_tree(10, seed=seed).subdivide(2)
    n, rels = cube_presentation(T, 2)
    new, kept, subst = simplify(n, rels)
    assert new == [] and len(kept) == tree_rank(T)


@pytest.mark.parametrize("G, chi", [(families.complete_graph(5), -5),
                                    (families.complete_bipartite_graph(3, 3), -3)])
def test_unordered_K5_and_K33_give_nonorientable_surface_groups(G, chi):
    # UD(K5,2), UD(K33,2) are closed non-orientable surfaces (MATH.md 7):
    # pi_1 = <a_1..a_k | a_1^2 ... a_k^2> with k = 2 - chi
    n, rels = cube_presentation(G, 2)
    new, kept, subst = simplify(n, rels)
    k = 2 - chi
    assert len(kept) == k and len(new) == 1 and len(new[0]) == 2 * k
    assert abelian_invariants(k, rows([r.letters for r in new])) == [0] * (k - 1) + [2]


def test_thousands_of_generators():
    # UD(grid 4x4, 3): 1625 generators, 2688 relators; 3-connected? no, but planar:
    # H_1 has no torsion, and the simplified presentation is far smaller
    n, rels = cube_presentation(families.grid(4, 4), 3)
    assert n > 1500 and len(rels) > 2500
    new, kept, subst = simplify(n, rels)
    assert len(kept) < 20 and len(new) < 100
    inv = abelian_invariants(n, rows(rels))
    assert inv == abelian_invariants(len(kept), rows([r.letters for r in new]))
    assert all(x == 0 for x in inv)


def test_protected_generators_are_kept():
    new, kept, subst = simplify(3, [[1, -2], [2, -3]], protected=[0, 1])
    assert kept == [0, 1] and subst[2] == Word.generator(1)


def test_fibonacci_chains_do_not_blow_up_the_substitution():
    # x_i = x_{i+1} x_{i+2}: solving every relator writes x_1 as a word of
    # Fibonacci length in the last two; the image budget stops that early
    n = 80
    rels = [[-i, i + 1, i + 2] for i in range(1, n - 1)]
    new, kept, subst = simplify(n, rels, max_image=5000)
    assert sum(len(w) for w in subst) <= 5000
    assert abelian_invariants(len(kept), rows([r.letters for r in new])) == [0, 0]
    small = simplify(12, [[-i, i + 1, i + 2] for i in range(1, 11)])
    assert small[0] == [] and len(small[1]) == 2
    assert max(len(w) for w in small[2]) in (89, 144)   # Fibonacci numbers: one end in the other


_letters = st.lists(st.integers(1, 6).flatmap(lambda g: st.sampled_from([g, -g])), min_size=1, max_size=12)


@settings(max_examples=300, deadline=None)
@given(_letters, _letters, st.integers(0, 11), st.booleans(), st.booleans())
def test_duplicate_detection_is_rotation_and_inversion(a, b, shift, invert, big):
    """The fingerprint + string comparison that finds duplicate relators
    agrees with the definition (b is a rotation of a or of a^-1), also for
    generator numbers beyond the code points used."""
    from braidlang.tietze import _MID, _fingerprint, _same_cycle
    if big:
        a = [x + _MID if x > 0 else x - _MID for x in a]
        b = [x + _MID if x > 0 else x - _MID for x in b]
    n = len(a)
    rot = a[shift % n:] + a[:shift % n]
    if invert:
        rot = [-x for x in reversed(rot)]
    assert _same_cycle(a, rot) and _fingerprint(a) == _fingerprint(rot)
    inv = [-x for x in reversed(a)]
    want = len(a) == len(b) and any(b == c[i:] + c[:i] for c in (a, inv) for i in range(n))
    assert _same_cycle(a, b) == want


def test_duplicates_up_to_rotation_and_inversion_are_dropped_once():
    # the first three are one relator; the fourth (same letters, another cycle) stays
    rels, kept, _ = simplify(3, [[1, 2, 3, 1, 2], [2, 3, 1, 2, 1], [-2, -1, -3, -2, -1], [1, 2, 3, 2, 1]],
                             search=False, protected=[0, 1, 2])
    assert kept == [0, 1, 2] and len(rels) == 2 and all(len(r) == 5 for r in rels)
    rels, kept, _ = simplify(2, [[1, 2, 1, 2, 2], [2, 1, 2, 2, 1], [1, 1, 2, 1, 2]], search=False,
                             protected=[0, 1])
    assert len(rels) == 2

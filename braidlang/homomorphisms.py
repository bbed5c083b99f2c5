"""Counting homomorphisms from a finitely presented group onto a small group.

The number of homomorphisms onto Z/2, Z/3 or S_3 is an invariant of the group,
cheap to compare between two presentations (a test oracle for Tietze moves and
for the engine against the reference).

Homomorphisms *into* a group H are the solutions of a constraint problem
(generators = variables with values in H, one constraint per relator), counted
by sum-product variable elimination: each relator is a 0/1 table over its
generators (a long relator is cut into a chain of 3-variable steps through
auxiliary "partial product" variables), and variables are summed out one at a
time, smallest intermediate table first, with numpy's ``einsum``.  Counting is
then polynomial for presentations of small width, such as the commutator
relators of braid groups, where enumerating solutions one by one would take
millions of steps.  When the elimination would need a huge table, the count
falls back to backtracking: generators are assigned one at a time in an order
that completes relators early, and each relator is checked as soon as all its
generators have values; inner automorphisms of H let the first generator range
over conjugacy classes only.  Generators that share no relator are
independent, so either way the count is a product over the components of the
generator-relator incidence.
Homomorphisms into S_3 (or a subgroup of order 6 of another target) are
counted by linear algebra first (:func:`_s3_into`): a sign to Z/2 and, over
it, a crossed homomorphism to Z/3, whose conditions are linear over GF(3);
the 14-generator presentation of a B_5 whose relators have 20-76 letters took
over ten minutes by elimination and backtracking, and takes 0.1 s so.
Homomorphisms *onto* G follow by Moebius inversion over the subgroup lattice:
``onto(G) = sum_H mu(H, G) into(H)``.

>>> count_homomorphisms(2, [[-1, -2, 1, 2]], "S3")   # Z^2 onto S_3: none
0
>>> count_homomorphisms(2, [[1, 1], [2, 2], [1, 2, 1, 2, 1, 2]], "S3")   # S_3 itself
6
>>> count_homomorphisms(2, [], "S3", onto=False)
36
"""
from __future__ import annotations

from itertools import permutations
from math import gcd
from typing import Iterable, Sequence

import numpy as np

Perm = tuple[int, ...]

TARGETS: dict[str, list[Perm]] = {
    "Z2": [(0, 1), (1, 0)],
    "Z3": [(0, 1, 2), (1, 2, 0), (2, 0, 1)],
    "S3": sorted(permutations(range(3))),
}


def _compose(p: Perm, q: Perm) -> Perm:
    """p then q (GAP's convention for permutations: i^(p*q) = (i^p)^q)."""
    return tuple(q[p[i]] for i in range(len(p)))


class _FiniteGroup:
    def __init__(self, elements: Sequence[Perm]):
        els = sorted(set(tuple(e) for e in elements))
        if not els:
            raise ValueError("a group needs at least one element")
        self.elements = els
        idx = {e: i for i, e in enumerate(els)}
        try:
            self.mult = [[idx[_compose(a, b)] for b in els] for a in els]
        except KeyError:
            raise ValueError("the target elements are not closed under composition") from None
        n = len(els[0])
        ident = tuple(range(n))
        if ident not in idx:
            raise ValueError("the target elements do not contain the identity")
        self.e = idx[ident]
        self.inv = [next(j for j in range(len(els)) if self.mult[i][j] == self.e) for i in range(len(els))]

    def closure(self, gens: Iterable[int]) -> frozenset[int]:
        S = {self.e}
        frontier = [self.e]
        gens = list(gens)
        while frontier:
            x = frontier.pop()
            for g in gens:
                y = self.mult[x][g]
                if y not in S:
                    S.add(y)
                    frontier.append(y)
        return frozenset(S)

    def subgroups(self) -> list[frozenset[int]]:
        """All subgroups (joins of cyclic subgroups, to a fixed point)."""
        subs = {self.closure([g]) for g in range(len(self.elements))}
        while True:
            new = {self.closure(a | b) for a in subs for b in subs} | subs
            if new == subs:
                return sorted(subs, key=len)
            subs = new

    def classes(self, H: Sequence[int]) -> list[tuple[int, int]]:
        """(representative, size) of the conjugacy classes of subgroup H."""
        seen: set[int] = set()
        out = []
        for x in H:
            if x in seen:
                continue
            cls = {self.mult[self.mult[self.inv[h]][x]][h] for h in H}
            seen |= cls
            out.append((x, len(cls)))
        return out


def _components(n: int, rels: list[list[int]]) -> list[tuple[list[int], list[list[int]]]]:
    parent = list(range(n))

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    for r in rels:
        gs = [abs(x) - 1 for x in r]
        for g in gs[1:]:
            a, b = find(gs[0]), find(g)
            if a != b:
                parent[a] = b
    comp: dict[int, tuple[list[int], list[list[int]]]] = {}
    for g in range(n):
        comp.setdefault(find(g), ([], []))[0].append(g)
    for r in rels:
        comp[find(abs(r[0]) - 1)][1].append(r)
    return list(comp.values())


def _order(gens: list[int], rels: list[list[int]]) -> list[int]:
    """Greedy: next the generator that completes the most relators, then the
    one occurring in the most relators still open."""
    gsets = [set(abs(x) - 1 for x in r) for r in rels]
    left = set(gens)
    done: set[int] = set()
    order = []
    while left:
        def score(g: int):
            complete = sum(1 for s in gsets if g in s and s - done <= {g})
            touching = sum(1 for s in gsets if g in s and not s <= done)
            return (complete, touching, -g)
        g = max(left, key=score)
        order.append(g)
        done.add(g)
        left.remove(g)
    return order


def _count_component(G: _FiniteGroup, H: list[int], gens: list[int], rels: list[list[int]]) -> int:
    if not rels:
        return len(H) ** len(gens)
    order = _order(gens, rels)
    pos = {g: i for i, g in enumerate(order)}
    checks: list[list[list[tuple[int, bool]]]] = [[] for _ in order]
    for r in rels:
        last = max(pos[abs(x) - 1] for x in r)
        checks[last].append([(abs(x) - 1, x < 0) for x in r])
    mult, inv, e = G.mult, G.inv, G.e
    val = [0] * (max(gens) + 1)
    k = len(order)

    def ok(level: int) -> bool:
        for r in checks[level]:
            cur = e
            for g, neg in r:
                x = val[g]
                cur = mult[cur][inv[x] if neg else x]
            if cur != e:
                return False
        return True

    def count(level: int) -> int:
        if level == k:
            return 1
        g = order[level]
        total = 0
        for h in H:
            val[g] = h
            if ok(level):
                total += count(level + 1)
        return total

    # inner automorphisms of H act on Hom(-, H): fix the first value up to conjugacy
    g0 = order[0]
    total = 0
    for rep, size in G.classes(H):
        val[g0] = rep
        if ok(0):
            total += size * count(1)
    return total


MAX_TABLE = 2_000_000   # entries of the largest intermediate table before backtracking instead
DIRECT_VARS = 4         # relators with at most this many generators become one table


def _relator_table(M, e: int, h: int, r: list[int], gens: list[int], inv, dtype):
    """0/1 table over ``gens`` (one axis each): 1 where relator r is the identity."""
    k = len(gens)
    axis = {g: i for i, g in enumerate(gens)}
    cur = np.full((1,) * k, e, dtype=np.int64)
    ar = np.arange(h)
    inv_ar = np.asarray(inv)
    for x in r:
        shape = [1] * k
        shape[axis[abs(x) - 1]] = h
        vals = (ar if x > 0 else inv_ar).reshape(shape)
        cur = M[cur, vals]
    cur = np.broadcast_to(cur, (h,) * k)
    return (cur == e).astype(dtype)


def _factors(G: _FiniteGroup, H: list[int], rels: list[list[int]], dtype):
    """(variables, table) factors over generator variables and auxiliary ones."""
    loc = {x: i for i, x in enumerate(H)}
    h = len(H)
    M = np.array([[loc[G.mult[a][b]] for b in H] for a in H], dtype=np.int64)
    e = loc[G.e]
    inv = [loc[G.inv[a]] for a in H]
    out: list[tuple[tuple[int, ...], np.ndarray]] = []
    aux = -1  # auxiliary variables get negative labels
    for r in rels:
        gens = sorted({abs(x) - 1 for x in r})
        if len(gens) <= DIRECT_VARS:
            out.append((tuple(gens), _relator_table(M, e, h, r, gens, inv, dtype)))
            continue
        # chain: p_0 = e, p_i = p_{i-1} * letter_i, p_L = e
        step = np.zeros((h, h, h), dtype=dtype)  # step[p, value of g, p * value]
        for p in range(h):
            for v in range(h):
                step[p, v, M[p, v]] = 1
        step_inv = np.zeros((h, h, h), dtype=dtype)
        for p in range(h):
            for v in range(h):
                step_inv[p, v, M[p, inv[v]]] = 1
        prev = None  # None stands for the fixed p_0 = e
        for i, x in enumerate(r):
            g = abs(x) - 1
            T = step if x > 0 else step_inv
            last = i == len(r) - 1
            if prev is None:
                T = T[e]              # over (g, p_1)
                if last:
                    out.append(((g,), np.ascontiguousarray(T[:, e])))
                    break
                out.append(((g, aux), np.ascontiguousarray(T)))
            elif last:
                out.append(((prev, g), np.ascontiguousarray(T[:, :, e])))
                break
            else:
                out.append(((prev, g, aux), T))
            prev = aux
            aux -= 1
    return out


def _elimination_order(factors, h: int) -> tuple[list, int] | None:
    """Greedy order (smallest table first); None if some table would exceed MAX_TABLE."""
    fvars = [set(v) for v, _ in factors]
    var_f: dict[int, set[int]] = {}
    for i, vs in enumerate(fvars):
        for v in vs:
            var_f.setdefault(v, set()).add(i)
    order = []
    nxt = len(fvars)
    while var_f:
        best = None
        for v, fs in var_f.items():
            union = set().union(*(fvars[i] for i in fs))
            size = len(union)
            if best is None or (size, len(fs)) < best[0]:
                best = ((size, len(fs)), v, union)
        (size, _), v, union = best
        if h ** size > MAX_TABLE:
            return None
        fs = var_f.pop(v)
        new = union - {v}
        for i in fs:
            for u in fvars[i]:
                if u != v:
                    var_f[u].discard(i)
        fvars.append(new)
        for u in new:
            var_f[u].add(nxt)
        order.append(v)
        nxt += 1
    return order, nxt


def _eliminate(factors, order, dtype):
    live = dict(enumerate(factors))
    nxt = len(factors)
    for v in order:
        ids = [i for i, (vs, _) in live.items() if v in vs]
        union = sorted(set().union(*(live[i][0] for i in ids)), key=str)
        label = {u: j for j, u in enumerate(union)}
        keep = [u for u in union if u != v]
        args = []
        for i in ids:
            vs, T = live.pop(i)
            args += [T, [label[u] for u in vs]]
        res = np.einsum(*args, [label[u] for u in keep], optimize=len(ids) > 2)
        live[nxt] = (tuple(keep), res)
        nxt += 1
    total = 1
    for vs, T in live.values():
        total *= int(T.sum()) if vs else int(T)
    return total


def _is_cyclic(G: _FiniteGroup, H: list[int]) -> bool:
    """Whether the subgroup H of G has an element of order |H|."""
    for x in H:
        k, y = 1, x
        while y != G.e:
            y = G.mult[y][x]
            k += 1
        if k == len(H):
            return True
    return False


def _cyclic_into(m: int, n: int, rels: list[list[int]]) -> int:
    """|Hom(<g_1..g_n | rels>, Z/m)| = |Hom(G_ab, Z/m)|: m for each free factor
    of the abelianization and gcd(d, m) for each invariant factor d.  Counting
    as for any target took seconds on a 12-generator, 41-relator presentation
    (Z/2: 6.8 s) for what the exponent sums decide at once.

    >>> _cyclic_into(2, 2, [[1, 1, 2, -1]])   # <a, b | a^2 b a^-1> = Z: two maps
    2
    """
    from .abelian import exponent_rows, smith_invariants
    d, free = smith_invariants(exponent_rows(rels), n)
    total = m ** free
    for x in d:
        total *= gcd(x, m)
    return total


def _gf2_kernel(rows: list[list[int]], n: int) -> np.ndarray:
    """A basis (one row each) of the vectors s in GF(2)^n with r . s = 0 for
    every row r of exponent sums."""
    M = [[x & 1 for x in r] for r in rows]
    pivots: list[int] = []
    rank = 0
    for c in range(n):
        p = next((i for i in range(rank, len(M)) if M[i][c]), None)
        if p is None:
            continue
        M[rank], M[p] = M[p], M[rank]
        for i in range(len(M)):
            if i != rank and M[i][c]:
                M[i] = [a ^ b for a, b in zip(M[i], M[rank])]
        pivots.append(c)
        rank += 1
    free = [c for c in range(n) if c not in set(pivots)]
    basis = np.zeros((len(free), n), dtype=np.int64)
    for j, f in enumerate(free):
        basis[j, f] = 1
        for i, c in enumerate(pivots):
            basis[j, c] = M[i][f]
    return basis


def _ranks_mod3(A: np.ndarray) -> np.ndarray:
    """The ranks over GF(3) of a batch of matrices ``A[b]`` (entries 0..2).
    Each column in turn: every matrix picks a row with a nonzero entry there,
    scales it to 1 (x^2 = 1 mod 3) and clears the column with it, the pivot row
    included, so no row needs to be set aside (A itself is not changed)."""
    B = A.shape[0]
    rank = np.zeros(B, dtype=np.int64)
    at = np.arange(B)
    for c in range(A.shape[2]):
        nz = A[:, :, c] != 0
        has = nz.any(axis=1)
        if not has.any():
            continue
        p = nz.argmax(axis=1)
        P = (A[at, p] * A[at, p, c][:, None]) % 3        # (B, C), P[:, c] = 1
        P[~has] = 0
        A = (A - A[:, :, c:c + 1] * P[:, None, :]) % 3
        rank += has
    return rank


# the work the GF(3) count does without asking, and the most it may do when
# variable elimination cannot run (what is left then is backtracking, which
# can take hours).  Measured: 1-3e8 units a second (B_5(K_5), B_4(wheel_6),
# B_3(K_6), B_4(grid 4x4) simplified), so the first is a second or two.
# Elimination's own cost is hard to foresee (numpy calls per auxiliary
# variable): with 2e7 here it took 268 s on B_5(K_5), 62 s on B_3(K_6) and
# 318 s on B_4(grid 4x4), where the linear count takes 0.3, 0.9 and 1.9 s.
_S3_LINEAR_CHEAP = 500_000_000
_S3_LINEAR_WORK = 10_000_000_000


def _s3_into(n: int, rels: list[list[int]], budget: int = _S3_LINEAR_WORK) -> int | None:
    """|Hom(<x_1..x_n | rels>, S_3)| by linear algebra, or None when that would
    cost more than ``budget`` (signs x (letters + rows x columns^2)).

    S_3 = Z/3 x| Z/2 (b a b^-1 = a^-1), so a homomorphism is a sign
    s: G -> Z/2 (a solution of the exponent sums mod 2) and, for each s, a
    crossed homomorphism c: x_i -> Z/3, whose conditions are linear over
    GF(3): letter x^e of a relator after a prefix of sign t adds
    ``(-1)^t c(x)`` (e = 1) or ``-(-1)^(t + s(x)) c(x)`` (e = -1).  So the count
    is the sum over the 2^k signs of 3^(n - rank).  Backtracking and variable
    elimination both blow up on presentations with long relators (the
    14-generator B_5 of a 9-vertex graph ran for more than ten minutes); this
    is polynomial in n for each sign.

    >>> _s3_into(2, [[1, 1], [2, 2], [1, 2, 1, 2, 1, 2]])   # S_3: 6 automorphisms, 3 onto Z/2, 1 trivial
    10
    >>> _s3_into(1, [])   # Z: any element
    6
    """
    if n == 0:
        return 1
    sums = []
    for r in rels:
        row = [0] * n
        for x in r:
            row[abs(x) - 1] += 1
        sums.append(row)
    basis = _gf2_kernel(sums, n)
    k, R = len(basis), len(rels)
    if R == 0:
        return 6 ** n
    if (2 ** k) * (sum(map(len, rels)) + R * n * n) > budget:
        return None
    counts: dict[int, int] = {}
    chunk = max(1, 2_000_000 // (R * n))  # matrices per batch: a few megabytes of int8
    bits = np.arange(k)
    for lo in range(0, 2 ** k, chunk):
        ids = np.arange(lo, min(lo + chunk, 2 ** k))
        S = ((((ids[:, None] >> bits) & 1) @ basis) % 2).astype(np.int8)   # the signs, (batch, n)
        A = np.zeros((len(S), R, n), dtype=np.int8)
        for i, r in enumerate(rels):
            t = np.zeros(len(S), dtype=np.int8)   # the sign of the prefix
            for x in r:
                g = abs(x) - 1
                sg = 1 - 2 * t
                A[:, i, g] = (A[:, i, g] + (sg if x > 0 else -sg * (1 - 2 * S[:, g]))) % 3
                t ^= S[:, g]
        for rk, m in zip(*np.unique(_ranks_mod3(A), return_counts=True)):
            counts[int(rk)] = counts.get(int(rk), 0) + int(m)
    return sum(m * 3 ** (n - rk) for rk, m in counts.items())


def _count_into(G: _FiniteGroup, H: list[int], n: int, rels: list[list[int]]) -> int:
    if _is_cyclic(G, H):  # abelian: only the abelianization matters
        return _cyclic_into(len(H), n, rels)
    total = 1
    h = len(H)
    for gens, crels in _components(n, rels):
        if not crels:
            total *= h ** len(gens)
            continue
        s3 = h == 6 and any(G.mult[a][b] != G.mult[b][a] for a in H for b in H)
        if s3:
            # the non-abelian group of order 6 is S_3: linear algebra when it
            # is cheap, or when elimination cannot run
            loc = {g: i + 1 for i, g in enumerate(gens)}
            s3rels = [[loc[abs(x) - 1] * (1 if x > 0 else -1) for x in r] for r in crels]
            c = _s3_into(len(gens), s3rels, _S3_LINEAR_CHEAP)
            if c is not None:
                total *= c
                if total == 0:
                    return 0
                continue
        # int64 is exact while every partial count stays below h^(#generators)
        dtype = np.int64 if h ** len(gens) < 2 ** 62 else object
        factors = _factors(G, H, crels, dtype)
        plan = _elimination_order(factors, h)
        c = None
        if plan is not None:
            c = _eliminate(factors, plan[0], dtype)
        elif s3:
            c = _s3_into(len(gens), s3rels, _S3_LINEAR_WORK)
        if c is None:
            c = _count_component(G, H, gens, crels)
        total *= c
        if total == 0:
            return 0
    return total


def count_homomorphisms(num_generators: int, relators: Iterable[Sequence[int]], target="S3",
                        onto: bool = True) -> int:
    """The number of homomorphisms from <g_1..g_n | relators> onto ``target``
    (into it when ``onto`` is False).  ``target`` is ``"Z2"``, ``"Z3"``,
    ``"S3"`` or a list of permutation tuples forming a group.

    >>> count_homomorphisms(1, [[1, 1, 1]], "Z3")
    2
    """
    if isinstance(target, str):
        if target not in TARGETS:
            raise ValueError(f"unknown target {target!r}; use one of {', '.join(TARGETS)} "
                             f"or a list of permutations")
        elements = TARGETS[target]
    else:
        elements = [tuple(p) for p in target]
    G = _FiniteGroup(elements)
    rels = [[int(x) for x in r] for r in relators]
    rels = [r for r in rels if r]
    for r in rels:
        for x in r:
            if x == 0 or abs(x) > num_generators:
                raise ValueError(f"relator {r} uses a letter outside +-1..+-{num_generators}")
    full = list(range(len(G.elements)))
    if not onto:
        return _count_into(G, full, num_generators, rels)
    subs = G.subgroups()
    whole = frozenset(full)
    # Moebius function mu(H, G) on the subgroup lattice, from the top down
    mu: dict[frozenset[int], int] = {}
    for H in sorted(subs, key=len, reverse=True):
        mu[H] = 1 if H == whole else -sum(m for K, m in mu.items() if H < K)
    return sum(m * _count_into(G, sorted(H), num_generators, rels) for H, m in mu.items() if m)

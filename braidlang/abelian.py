"""Abelian invariants: Smith normal form of a sparse integer relation matrix.

Relation matrices of braid-group presentations are large (thousands of
generators) and very sparse, with most pivots +-1.  So we first eliminate
unit pivots sparsely, choosing pivots of small Markowitz cost to limit
fill-in, and only then reduce the (usually small) rest densely: its rank and a
nonzero maximal minor D by fraction-free (Bareiss) elimination, then extended-gcd
row and column operations modulo 2D, which keeps the numbers bounded.  sympy's
``smith_normal_form`` is dense and takes minutes at the sizes of braid-group
presentations.

>>> smith_invariants([{0: 2, 1: 4}, {0: 6, 1: 8}], 3)
([2, 4], 1)
>>> abelian_invariants(3, [{0: 2, 1: 4}, {0: 6, 1: 8}])
[0, 2, 4]
"""
from __future__ import annotations

import heapq
import math
from typing import Mapping, Sequence



def _as_dict_rows(rows, ncols: int) -> list[dict[int, int]]:
    out = []
    for r in rows:
        if isinstance(r, Mapping):
            d = {int(c): int(v) for c, v in r.items() if v}
        else:
            d = {c: int(v) for c, v in enumerate(r) if v}
        for c in d:
            if not 0 <= c < ncols:
                raise ValueError(f"column {c} is out of range for {ncols} columns")
        if d:
            out.append(d)
    return out


def _eliminate_units(rows: list[dict[int, int]], ncols: int) -> tuple[list[dict[int, int]], int]:
    """Remove every +-1 pivot (each contributes an invariant 1).  Returns the
    remaining nonzero rows and the number of pivots removed."""
    cols: list[set[int]] = [set() for _ in range(ncols)]
    for i, r in enumerate(rows):
        for c in r:
            cols[c].add(i)
    alive = [True] * len(rows)
    heap = [(len(r), i) for i, r in enumerate(rows) if any(abs(v) == 1 for v in r.values())]
    heapq.heapify(heap)
    pivots = 0
    while heap:
        ln, i = heapq.heappop(heap)
        if not alive[i]:
            continue
        r = rows[i]
        if ln != len(r):  # stale entry: requeue with the current length
            if any(abs(v) == 1 for v in r.values()):
                heapq.heappush(heap, (len(r), i))
            continue
        units = [c for c, v in r.items() if abs(v) == 1]
        if not units:
            continue
        c = min(units, key=lambda k: len(cols[k]))  # Markowitz: fewest rows to update
        p = r[c]
        for j in list(cols[c]):
            if j == i:
                continue
            rj = rows[j]
            f = rj[c] * p  # rj -= (rj[c] / p) * r, and 1/p = p for p = +-1
            for k, v in r.items():
                nv = rj.get(k, 0) - f * v
                if nv:
                    if k not in rj:
                        cols[k].add(j)
                    rj[k] = nv
                else:
                    if k in rj:
                        del rj[k]
                        cols[k].discard(j)
            if not rj:
                alive[j] = False
            elif any(abs(v) == 1 for v in rj.values()):
                heapq.heappush(heap, (len(rj), j))
        # column c is now zero outside row i: column operations clear the rest
        # of row i without touching other rows, so drop row i and column c
        for k in r:
            cols[k].discard(i)
        alive[i] = False
        pivots += 1
    return [rows[i] for i in range(len(rows)) if alive[i] and rows[i]], pivots


def _xgcd(a: int, b: int) -> tuple[int, int, int]:
    """(g, s, t) with s*a + t*b = g = gcd(a, b) >= 0."""
    s0, s1, t0, t1 = 1, 0, 0, 1
    while b:
        q, a, b = a // b, b, a % b
        s0, s1 = s1, s0 - q * s1
        t0, t1 = t1, t0 - q * t1
    if a < 0:
        a, s0, t0 = -a, -s0, -t0
    return a, s0, t0


def _bareiss_rank_minor(M: list[list[int]]) -> tuple[int, int]:
    """(rank r, a nonzero r x r minor) by fraction-free elimination, whose
    entries stay minors of M (Hadamard-bounded) instead of growing freely."""
    A = [list(r) for r in M]
    m = len(A)
    n = len(A[0]) if m else 0
    prev = 1
    r = 0
    for k in range(min(m, n)):
        piv = None
        for i in range(k, m):
            Ai = A[i]
            for j in range(k, n):
                if Ai[j]:
                    piv = (i, j)
                    break
            if piv:
                break
        if piv is None:
            break
        i, j = piv
        A[k], A[i] = A[i], A[k]
        if j != k:
            for row in A:
                row[k], row[j] = row[j], row[k]
        Ak = A[k]
        p = Ak[k]
        for i in range(k + 1, m):
            Ai = A[i]
            f = Ai[k]
            for j in range(k + 1, n):
                Ai[j] = (Ai[j] * p - f * Ak[j]) // prev
            Ai[k] = 0
        prev = p
        r += 1
    return r, abs(prev)


def _dense_invariants(M: list[list[int]]) -> tuple[list[int], int]:
    """(nonzero invariant factors, rank) of a dense integer matrix.

    Plain integer elimination lets entries explode (a 50 x 50 matrix of small
    even numbers does not finish in minutes), so we compute modulo
    N = 2 * (a nonzero maximal minor): the invariant factors over Z/N are
    gcd(d_i, N), which is d_i for the nonzero d_i (they divide the minor) and
    N exactly for the zero ones."""
    r, minor = _bareiss_rank_minor(M)
    if r == 0:
        return [], 0
    if minor == 1:
        return [1] * r, r
    N = 2 * minor
    m = len(M)
    n = len(M[0])
    A = [[x % N for x in row] for row in M]
    diag = []
    for t in range(min(m, n)):
        best = None
        for i in range(t, m):
            Ai = A[i]
            for j in range(t, n):
                v = Ai[j]
                if v:
                    g = math.gcd(v, N)  # the ideal it generates: smaller is a better pivot
                    if best is None or g < best[0]:
                        best = (g, i, j)
                        if g == 1:
                            break
            if best is not None and best[0] == 1:
                break
        if best is None:
            break
        _, pi, pj = best
        A[t], A[pi] = A[pi], A[t]
        if pj != t:
            for row in A:
                row[t], row[pj] = row[pj], row[t]
        while True:
            At = A[t]
            # scale the pivot row by a unit so that the pivot is gcd(pivot, N):
            # then every entry whose ideal it contains is an exact multiple
            u = _unit_normalizer(At[t], N)
            if u != 1:
                for j in range(t, n):
                    if At[j]:
                        At[j] = At[j] * u % N
            for i in range(t + 1, m):
                Ai = A[i]
                b = Ai[t]
                if b == 0:
                    continue
                a = At[t]
                if b % a == 0:  # plain subtraction: xgcd would swap equal rows forever
                    q = b // a
                    for j in range(t, n):
                        if At[j]:
                            Ai[j] = (Ai[j] - q * At[j]) % N
                    continue
                g, s, u = _xgcd(a, b)
                a_g, b_g = a // g, b // g
                for j in range(t, n):
                    x, y = At[j], Ai[j]
                    if x or y:
                        At[j] = (s * x + u * y) % N
                        Ai[j] = (a_g * y - b_g * x) % N
            dirty = False
            for j in range(t + 1, n):
                b = At[j]
                if b == 0:
                    continue
                a = At[t]
                if b % a == 0:
                    q = b // a
                    for i in range(t, m):
                        Ai = A[i]
                        if Ai[t]:
                            Ai[j] = (Ai[j] - q * Ai[t]) % N
                    continue
                g, s, u = _xgcd(a, b)
                a_g, b_g = a // g, b // g
                for i in range(t, m):
                    Ai = A[i]
                    x, y = Ai[t], Ai[j]
                    if x or y:
                        Ai[t] = (s * x + u * y) % N
                        Ai[j] = (a_g * y - b_g * x) % N
                        if i > t and Ai[t]:
                            dirty = True
            if not dirty:
                break
        diag.append(math.gcd(A[t][t], N))
    diag += [N] * (n - len(diag))
    chain = _divisibility_chain(diag)
    torsion = [d for d in chain if d != N]
    if len(torsion) != r:
        raise ArithmeticError("modular Smith form disagrees with the rank")  # cannot happen
    return torsion, r


def _unit_normalizer(a: int, N: int) -> int:
    """A unit u of Z/N with u * a = gcd(a, N) (mod N)."""
    g = math.gcd(a, N)
    if g == a:
        return 1
    Np = N // g
    u = pow(a // g, -1, Np) if Np > 1 else 1
    while math.gcd(u, N) != 1:  # lift to a unit mod N (a few steps at most in practice)
        u += Np
    return u


def _divisibility_chain(ds: list[int]) -> list[int]:
    """Invariant factors of a diagonal matrix with positive entries: pairwise
    (gcd, lcm) until each divides the next.  Entries 1 go first and entries
    equal to the lcm of all last, untouched (prime by prime they hold the least
    and the greatest exponents): the modulus N of :func:`_dense_invariants`
    fills thousands of places on B_2 of a 300-edge graph, and the pairwise
    pass over them took 9 s."""
    ones = [d for d in ds if d == 1]
    rest = [d for d in ds if d != 1]
    top = math.lcm(*rest) if rest else 1
    tops = [d for d in rest if d == top]
    a = [d for d in rest if d != top]
    for i in range(len(a)):
        for j in range(i + 1, len(a)):
            g = math.gcd(a[i], a[j])
            if g != a[i]:
                a[i], a[j] = g, a[i] // g * a[j]
    return ones + a + tops


def _prime_powers(d: int) -> list[int]:
    """Prime-power factors of d > 1.  Trial division for the small torsion of
    braid groups; sympy only for a large cofactor (importing sympy costs
    0.2-1 s, more than the rest of verify() on B_3(K_6))."""
    out = []
    p = 2
    while p * p <= d and p < 10_000:
        if d % p == 0:
            q = 1
            while d % p == 0:
                d //= p
                q *= p
            out.append(q)
        p += 1 if p == 2 else 2
    if d > 1:
        if p * p > d:
            out.append(d)
        else:
            from sympy import factorint
            out.extend(int(a) ** int(k) for a, k in factorint(d).items())
    return out


def _elementary_divisors(diagonal: Sequence[int]) -> list[int]:
    """Prime powers of the torsion of the cokernel of a diagonal matrix."""
    out = []
    for d in diagonal:
        d = abs(d)
        if d > 1:
            out.extend(_prime_powers(d))
    return sorted(out)


def _diagonal(rows, ncols: int) -> tuple[list[int], int]:
    """(nonzero invariant factors d_1 | d_2 | ..., possibly with 1s; rank)."""
    R, units = _eliminate_units(_as_dict_rows(rows, ncols), ncols)
    if not R:
        return [], units
    used = sorted({c for r in R for c in r})
    pos = {c: k for k, c in enumerate(used)}
    M = [[0] * len(used) for _ in R]
    for i, r in enumerate(R):
        for c, v in r.items():
            M[i][pos[c]] = v
    if len(M) > len(used):  # fewer columns than rows: work on the transpose
        M = [list(x) for x in zip(*M)]
    d, r = _dense_invariants(M)
    return d, units + r


def exponent_rows(relators) -> list[dict[int, int]]:
    """Relators (letters +-(i+1)) as sparse exponent-sum rows ``{i: sum}``,
    zero sums left out: the relation matrix of the abelianization.

    >>> exponent_rows([[1, 1, 2, -1], [2, -2]])
    [{0: 1, 1: 1}, {}]
    """
    rows = []
    for r in relators:
        d: dict[int, int] = {}
        for x in r:
            g = abs(x) - 1
            d[g] = d.get(g, 0) + (1 if x > 0 else -1)
        rows.append({g: v for g, v in d.items() if v})
    return rows


def smith_invariants(rows, ncols: int) -> tuple[list[int], int]:
    """Invariant factors d_1 | d_2 | ... (those > 1) of the cokernel
    Z^ncols / rowspan(rows), and its free rank.

    ``rows`` are ``{column: value}`` dicts or dense lists.

    >>> smith_invariants([[2, 0], [0, 3]], 2)
    ([6], 0)
    """
    d, rank = _diagonal(rows, ncols)
    return [int(x) for x in d if x > 1], ncols - rank


def abelian_invariants(num_generators: int, relator_exponent_vectors) -> list[int]:
    """GAP's ``AbelianInvariants`` of <generators | relators> from the relators'
    exponent-sum vectors: a 0 per free factor Z, then the prime powers of the
    torsion, sorted (GAP's ``AbelianInvariantsOfList``).

    >>> abelian_invariants(2, [[6, 0]])
    [0, 2, 3]
    """
    d, rank = _diagonal(relator_exponent_vectors, num_generators)
    return [0] * (num_generators - rank) + _elementary_divisors(d)

"""Tietze simplification of finite presentations, keeping a substitution for
every eliminated generator.

The strategy follows GAP's ``SimplifiedFpGroup`` / ``TzGo``: repeatedly

1. eliminate a generator occurring exactly once in some relator by solving that
   relator for it, cheapest first (the cost is the growth in total relator
   length; relators of length 1 and 2 have negative cost, so killing and
   identifying generators comes first), allowing growth only while the total
   length stays within ``expand_limit`` times the smallest total seen;
2. shorten relators by substring search: when a relator r = u v has
   |u| > |r| / 2 and u occurs (cyclically, either way round) in another
   relator s, replace u by v^-1 in s;

with free and cyclic reduction and removal of trivial relators and of
duplicates up to cyclic permutation and inversion all along.  Every step is
local (occurrence lists per generator, a heap of candidate eliminations), so a
presentation with thousands of generators is reduced in well under a second;
sympy's ``simplify_presentation`` is far slower at that size (bench/tietze.py).

>>> rels, kept, subst = simplify(3, [[1, 2, -1, -2], [3, -1, -2]])
>>> kept, [str(w) for w in subst]
([0, 1], ['g1', 'g2', 'g2*g1'])
>>> [list(r) for r in rels]
[[1, 2, -1, -2]]
"""
from __future__ import annotations

import heapq
from typing import Iterable, Sequence

from .english import counted
from .words import Word, cyclic_reduce


def _inverse(w: Sequence[int]) -> list[int]:
    return [-x for x in reversed(w)]


def _fingerprint(w: Sequence[int]) -> tuple[int, ...]:
    """Invariant under cyclic permutation and inversion: the sorted generator
    indices.  Duplicates are found by comparing words with equal fingerprints
    (:func:`_same_cycle`), which is several times cheaper than a canonical
    rotation (Booth's algorithm in Python was the largest single cost of
    simplifying B_4(K_5))."""
    return tuple(sorted(map(abs, w)))


def _same_cycle(a: Sequence[int], b: Sequence[int]) -> bool:
    """Whether b is a cyclic permutation of a or of a^-1 (same lengths).

    >>> _same_cycle([1, 2, -1, -2], [2, 1, -2, -1]), _same_cycle([1, 2], [1, 1])
    (True, False)
    """
    if len(a) != len(b):
        return False
    if max(map(abs, a)) >= _MID:  # beyond the code points: compare rotations as tuples
        inv = [-x for x in reversed(b)]
        aa = list(a) * 2
        n = len(a)
        return any(aa[i:i + n] == list(b) or aa[i:i + n] == inv for i in range(n))
    sa = "".join([chr(x + _MID) for x in a]) * 2
    sb = "".join([chr(x + _MID) for x in b])
    if sb in sa:
        return True
    return "".join([chr(_MID - x) for x in reversed(b)]) in sa


_MID = 0x80000  # letters as code points around this (generators up to ~500 000)


def _counts(w: Sequence[int]) -> dict[int, int]:
    """Occurrences of each generator (0-based) in a word."""
    d: dict[int, int] = {}
    for x in w:
        g = x - 1 if x > 0 else -x - 1
        d[g] = d.get(g, 0) + 1
    return d


_K = 6  # windows this long or longer are indexed by their first _K letters


class _Windows:
    """Windows of length m = L // 2 + 1 of relators of length L (cyclic, both
    ways round): those with m < _K in one table per m, the others under their
    first _K letters."""

    def __init__(self) -> None:
        self.short: dict[int, dict[tuple[int, ...], tuple[int, list[int], int]]] = {}
        self.long: dict[tuple[int, ...], list[tuple[int, int, list[int], int]]] = {}
        self.seen: set[tuple[int, ...]] = set()

    def __bool__(self) -> bool:
        return bool(self.short or self.long)

    def add(self, rid: int, w: list[int]) -> None:
        L = len(w)
        m = L // 2 + 1
        for v in (w, _inverse(w)):
            vv = v + v
            if m < _K:
                D = self.short.setdefault(m, {})
                for i in range(L):
                    D.setdefault(tuple(vv[i:i + m]), (rid, vv, i))
            else:
                seen, long = self.seen, self.long
                for i in range(L):
                    u = tuple(vv[i:i + m])
                    if u not in seen:
                        seen.add(u)
                        long.setdefault(u[:_K], []).append((m, rid, vv, i))

    def find(self, sid: int, w: list[int], rels) -> tuple[int, int, int, list[int], int] | None:
        """The first window of another live relator occurring in w (cyclically):
        (position in w, m, relator id, its doubled word, position there)."""
        L = len(w)
        ww = w + w
        for m, D in self.short.items():
            if m > L:
                continue
            for i in range(L):
                hit = D.get(tuple(ww[i:i + m]))
                if hit is not None and hit[0] != sid and hit[0] in rels:
                    return i, m, hit[0], hit[1], hit[2]
        if L < _K or not self.long:
            return None
        long = self.long
        for i in range(L):
            cands = long.get(tuple(ww[i:i + _K]))
            if cands is None:
                continue
            for m, rid, vv, j in cands:
                if m <= L and rid != sid and ww[i:i + m] == vv[j:j + m] and rid in rels:
                    return i, m, rid, vv, j
        return None


class _Tietze:
    def __init__(self, n: int, relators: Iterable[Sequence[int]], protected: Iterable[int] = ()):
        self.n = n
        self.rels: dict[int, list[int]] = {}
        self.key_of: dict[int, tuple[int, ...]] = {}  # relator id -> fingerprint
        self.by_key: dict[tuple[int, ...], list[int]] = {}  # fingerprint -> relator ids
        self.occ: list[dict[int, int]] = [dict() for _ in range(n)]
        self.tot = [0] * n
        self.alive = [True] * n
        self.protected = [False] * n
        for g in protected:
            self.protected[g] = True
        self.raw_image: dict[int, list[int]] = {}
        # ref[g]: how often alive generator g occurs, unreduced, in the images
        # of all original generators; their sum bounds the substitution's size
        self.ref = [1] * n
        self.image_size = n
        self.order: list[int] = []
        self.total = 0
        self.next_id = 0
        self.heap: list[tuple[int, int, int, int]] = []
        self.touched: dict[int, int] = {}  # generator -> occurrence count before this operation
        self.best = float("inf")  # smallest total length seen: the growth budget's base
        self.searched_upto = 0  # relators with smaller ids were scanned by the last search round
        self.bar = None  # a progress bar (braidlang.progress), advanced per unit of work
        for r in relators:
            w = [int(x) for x in r]
            for x in w:
                if x == 0 or abs(x) > n:
                    raise ValueError(f"relator {w} uses a letter outside +-1..+-{n}")
            self.add(w)
        self.touched = {}

    # --------------------------------------------------------- bookkeeping
    def add(self, letters: Sequence[int]) -> int | None:
        w = cyclic_reduce(letters)
        if not w:
            return None
        key = _fingerprint(w)
        same = self.by_key.get(key)
        if same is not None:
            rels = self.rels
            for r in same:
                if _same_cycle(rels[r], w):
                    return None
        rid = self.next_id
        self.next_id += 1
        self.rels[rid] = w
        self.key_of[rid] = key
        if same is None:
            self.by_key[key] = [rid]
        else:
            same.append(rid)
        self.total += len(w)
        counts = _counts(w)
        touched = self.touched
        for g, c in counts.items():
            if g not in touched:
                touched[g] = self.tot[g]
            self.occ[g][rid] = c
            self.tot[g] += c
        L = len(w)
        for g, c in counts.items():
            if c == 1 and not self.protected[g]:
                heapq.heappush(self.heap, (self.growth(g, L), L, -g, rid))
        return rid

    def remove(self, rid: int) -> list[int]:
        w = self.rels.pop(rid)
        key = self.key_of.pop(rid)
        same = self.by_key[key]
        if len(same) == 1:
            del self.by_key[key]
        else:
            same.remove(rid)
        self.total -= len(w)
        touched = self.touched
        for g, c in _counts(w).items():
            if g not in touched:
                touched[g] = self.tot[g]
            del self.occ[g][rid]
            self.tot[g] -= c
        return w

    def refresh(self) -> None:
        """Requeue generators whose occurrence count went down in the last
        operation: their queued costs are now too high (a lazy heap only
        corrects costs that went up)."""
        for g, t0 in self.touched.items():
            if self.tot[g] < t0 and self.alive[g] and not self.protected[g]:
                occ = self.occ[g]
                best = None
                for rid, c in occ.items():
                    if c == 1:
                        L = len(self.rels[rid])
                        if best is None or L < best[0]:
                            best = (L, rid)
                if best is not None:
                    heapq.heappush(self.heap, (self.growth(g, best[0]), best[0], -g, best[1]))
        self.touched = {}

    def growth(self, g: int, L: int) -> int:
        """Change of total length when g is eliminated by a relator of length L
        (each other occurrence becomes L - 1 letters; the relator goes)."""
        return (L - 2) * (self.tot[g] - 1) - L

    # -------------------------------------------------------- elimination
    def eliminate(self, g: int, rid: int) -> None:
        w = self.rels[rid]
        p = next(i for i, x in enumerate(w) if abs(x) == g + 1)
        rest = w[p + 1:] + w[:p]
        img = _inverse(rest) if w[p] > 0 else rest  # g^e * rest = 1
        self.remove(rid)
        self.alive[g] = False
        self.raw_image[g] = img
        rg = self.ref[g]
        for y in img:
            self.ref[abs(y) - 1] += rg
        self.image_size += rg * (len(img) - 1)
        self.order.append(g)
        img_inv = _inverse(img)
        pos, neg = g + 1, -(g + 1)
        for s in list(self.occ[g]):
            old = self.remove(s)
            new: list[int] = []
            for y in old:
                if y == pos:
                    new.extend(img)
                elif y == neg:
                    new.extend(img_inv)
                else:
                    new.append(y)
            self.add(new)

    def image_growth(self, g: int, L: int) -> int:
        return self.ref[g] * (L - 2)

    def eliminate_round(self, expand_limit: float, max_image: int) -> bool:
        """Eliminations until none is allowed; True if any happened."""
        changed = False
        best = self.best = min(self.best, self.total)
        deferred = []
        heap = self.heap
        while heap:
            key, L0, mg, rid = heapq.heappop(heap)
            g = -mg  # ties: eliminate the later generator, keep the earlier
            if not self.alive[g] or self.occ[g].get(rid) != 1:
                continue
            L = len(self.rels[rid])
            cur = self.growth(g, L)
            if (cur, L) > (key, L0):  # stale: the cost went up since it was queued
                heapq.heappush(heap, (cur, L, mg, rid))
                continue
            if self.image_size + self.image_growth(g, L) > max_image:
                # chains such as x_i = x_{i+1} x_{i+2} make images grow like
                # Fibonacci numbers: keep g rather than write them out
                continue
            if cur <= 0 or self.total + cur <= expand_limit * best:
                if self.bar is not None:
                    self.bar.advance()
                self.eliminate(g, rid)
                self.refresh()
                changed = True
                best = self.best = min(best, self.total)
            else:
                deferred.append((cur, L, mg, rid))
        for item in deferred:
            heapq.heappush(heap, item)
        return changed

    # ----------------------------------------------------- substring search
    def search_round(self, max_len: int = 15) -> bool:
        """Shorten relators by more than half of a relator of length at most
        ``max_len``; True if the total length went down.

        Windows (length m = L // 2 + 1 of a relator of length L, cyclically,
        both ways round) of length at least ``_K`` are indexed by their first
        ``_K`` letters, so a target relator costs about one lookup per position
        whatever the pattern lengths (one table per m made patterns up to
        length 60 cost 4x more).

        Incremental: a relator already scanned in an earlier round is scanned
        again only against the windows of relators that are new since then
        (on B_2 of a 300-edge graph, ~19 000 relators, later rounds change a
        few hundred, and a full rescan per round was most of the time)."""
        before = self.total
        since = self.searched_upto
        every = _Windows()
        fresh = _Windows()
        for rid, w in sorted(self.rels.items(), key=lambda kv: len(kv[1])):
            if len(w) > max_len:
                break
            every.add(rid, w)
            if rid >= since:
                fresh.add(rid, w)
        self.searched_upto = self.next_id
        if not every:
            return False
        rels = self.rels
        bar = self.bar
        for s in list(rels):
            if bar is not None:
                bar.advance()
            if s not in rels:
                continue
            tables = every if s >= since else fresh
            if not tables:
                continue
            cur_id = s
            while cur_id is not None and cur_id in rels:
                w = rels[cur_id]
                hit = tables.find(cur_id, w, rels)
                if hit is None:
                    break
                i, m, rid, vv, j = hit
                L = len(vv) // 2
                repl = _inverse(vv[j + m:j + L])  # u * rest = 1 in the group, so u = rest^-1
                rot = w[i:] + w[:i]
                self.remove(cur_id)
                cur_id = self.add(repl + rot[m:])
                # the result is scanned against every window, as a new relator
                tables = every
        # one refresh per round: each touched generator's occurrences are
        # scanned once, not once per replacement
        self.refresh()
        return self.total < before

    # ---------------------------------------------------------------- run
    def _say(self, what: str) -> None:
        if self.bar is not None:
            self.bar.set_message(f"{what}: {counted(sum(self.alive), 'generator')}, "
                                 f"{counted(len(self.rels), 'relator')}")

    def run(self, expand_limit: float, search: bool, max_image: int, search_length: int = 15) -> None:
        while True:
            self._say("eliminating")
            changed = self.eliminate_round(expand_limit, max_image)
            if search and self.rels:
                self._say("shortening relators")
                before = self.total
                shrunk = self.search_round(search_length)
                # another round after a search that gained under 0.1% costs a
                # full pass for a few letters (B_2 of 300-edge graphs: 50 of 365 000)
                changed = changed or (shrunk and 1000 * (before - self.total) >= before)
            if not changed:
                break

    def result(self) -> tuple[list[Word], list[int], list[Word]]:
        kept = [g for g in range(self.n) if self.alive[g]]
        new_index = {g: i for i, g in enumerate(kept)}
        # shortest first; each read the way round with more positive letters
        rels = [w if sum(1 if x > 0 else -1 for x in w) >= 0 else _inverse(w)
                for w in sorted(self.rels.values(), key=len)]
        relators = [Word._raw(tuple(x // abs(x) * (new_index[abs(x) - 1] + 1) for x in w), None)
                    for w in rels]
        final: dict[int, tuple[int, ...]] = {}
        for g in reversed(self.order):  # images use generators eliminated later
            out: list[int] = []
            for y in self.raw_image[g]:
                h = abs(y) - 1
                if self.alive[h]:
                    seg: Sequence[int] = (new_index[h] + 1,) if y > 0 else (-(new_index[h] + 1),)
                else:
                    seg = final[h] if y > 0 else tuple(-z for z in reversed(final[h]))
                for z in seg:
                    if out and out[-1] == -z:
                        out.pop()
                    else:
                        out.append(z)
            final[g] = tuple(out)
        subst = [Word._raw((new_index[g] + 1,), None) if self.alive[g] else Word._raw(final[g], None)
                 for g in range(self.n)]
        return relators, kept, subst


def simplify(num_generators: int, relators: Iterable[Sequence[int]], *, expand_limit: float = 1.5,
             search: bool = True, protected: Iterable[int] = (), max_image: int | None = None,
             search_length: int = 15, bar=None) -> tuple[list[Word], list[int], list[Word]]:
    """Simplify <g_1..g_n | relators>.

    Returns ``(new_relators, kept_generators, substitution)``: the new relators
    are Words in the kept generators (renumbered 0.. in their original order),
    ``kept_generators`` are the original indices of the survivors, and
    ``substitution[i]`` is original generator i as a Word in the survivors.
    ``protected`` generators are never eliminated, and no elimination may
    make the substitution longer than ``max_image`` letters in all (default
    200000 + 50 per generator; cube complexes of ~8000 generators need ~30000).
    The substring search uses relators of length at most ``search_length`` as
    patterns: 15 is fast; 60 comes near GAP's ``SimplifiedFpGroup`` in size
    (B_4(K_5): 32 -> 7 generators) at about 3x the time (bench/simplify.py).
    ``bar``: a progress bar (:mod:`braidlang.progress`) to advance, as
    ``Presentation.simplified`` gives (the engine's inner simplifications do not).

    >>> rels, kept, subst = simplify(2, [[1, 1, 2], [2, 2, 2]])   # b = a^-2, b^3 = 1
    >>> kept, [str(r) for r in rels], str(subst[1])
    ([0], ['g1^6'], 'g1^-2')
    """
    T = _Tietze(num_generators, relators, protected)
    T.bar = bar
    if max_image is None:
        max_image = 200_000 + 50 * num_generators
    T.run(expand_limit, search, max(max_image, num_generators), search_length)
    return T.result()

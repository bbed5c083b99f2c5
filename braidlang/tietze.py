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
from array import array
from bisect import bisect_left, bisect_right
from itertools import chain, compress
from operator import itemgetter
from typing import Iterable, Sequence

from .english import counted
from .words import Word, cyclic_reduce, join_reduced

try:  # Counter's counting loop in C, without Counter's own overhead (a fifth of _counts)
    from collections import _count_elements
except ImportError:  # pragma: no cover - other Pythons
    def _count_elements(mapping, iterable):
        for x in iterable:
            mapping[x] = mapping.get(x, 0) + 1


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
    """Occurrences of each generator (0-based) in a word.  Counting
    ``map(abs, w)`` with Counter's helper runs in C; a loop per letter was a
    fifth of the time.

    >>> sorted(_counts([1, -1, 2, 1]).items())
    [(0, 3), (1, 1)]
    """
    d: dict[int, int] = {}
    _count_elements(d, map(abs, w))
    return {a - 1: c for a, c in d.items()}


def _join(pieces: Iterable[Sequence[int]]) -> list[int]:
    """Free and cyclic reduction of the product of freely reduced pieces:
    cancellation only at the junctions (:func:`join_reduced`), then at the
    two ends; a loop per letter (``cyclic_reduce``) was a tenth of the time.

    >>> _join([[1, 2], [-2, -1, 3], [4, -3]])
    [4]
    >>> _join([[2, 1], [3, -2]])
    [1, 3]
    """
    out = join_reduced(pieces)
    i = _cyclic_cut(out)
    return out[i:len(out) - i] if i else out


def _cyclic_cut(w: Sequence[int]) -> int:
    """How many letters cancel at each end of a freely reduced w read cyclically.

    >>> _cyclic_cut([1, 2, 3, -2, -1]), _cyclic_cut([1, 2])
    (2, 0)
    """
    i, j = 0, len(w) - 1
    while i < j and w[i] == -w[j]:
        i += 1
        j -= 1
    return i


def _splice(repl: list[int], rest: list[int]) -> tuple[list[int], int]:
    """``_join((repl, rest))`` for freely reduced repl and rest, and the
    position in it where what is left of rest begins (rest goes on to the end).

    >>> _splice([1, 2], [-2, 3, -1])
    ([3], 0)
    >>> _splice([1, 2], [3, 4])
    ([1, 2, 3, 4], 2)
    """
    out = list(repl)
    k, n = 0, len(rest)
    while k < n and out and out[-1] == -rest[k]:
        out.pop()
        k += 1
    a = len(out)
    out.extend(rest[k:])
    i = _cyclic_cut(out)
    if i:
        out = out[i:len(out) - i]
        a = max(0, a - i)
    return out, a


def _substituted(w: list[int], c: int, pos: int, img: list[int], img_inv: list[int]) -> list[list[int]]:
    """The pieces of w with each of the c letters +-pos replaced by img (pos)
    or img_inv (-pos), for :func:`_join`.  The letters are found with
    ``list.index`` (a scan in C), remembering the next of each sign.

    >>> _substituted([1, 2, -1, 3], 2, 1, [4], [-4])
    [[], [4], [2], [-4], [3]]
    """
    out: list[list[int]] = []
    n = len(w)
    start = 0
    neg = -pos
    ip = w.index(pos) if pos in w else n
    ineg = w.index(neg) if neg in w else n
    for _ in range(c):
        if ip < ineg:
            i, piece = ip, img
            try:
                ip = w.index(pos, i + 1)
            except ValueError:
                ip = n
        else:
            i, piece = ineg, img_inv
            try:
                ineg = w.index(neg, i + 1)
            except ValueError:
                ineg = n
        out.append(w[start:i])
        out.append(piece)
        start = i + 1
    out.append(w[start:])
    return out


# windows this long or longer are searched by position first, then length
# (they once were indexed by their first _K letters; the order is kept)
_K = 6
_P = 3  # the first _P letters of windows filter the positions of targets


def _bytes(w: Sequence[int]) -> bytes:
    """w as 4 bytes a letter: slices of it are windows that hash and compare
    in C (slicing a list into a tuple per position was most of the search)."""
    return array("i", w).tobytes()


def _slices(bb: bytes, n: int, m: int):
    """The windows of m letters at the first n positions of bb (4 bytes a
    letter), sliced in C."""
    return map(bb.__getitem__, map(slice, range(0, 4 * n, 4), range(4 * m, 4 * (n + m), 4)))


def _windows(w: list[int]) -> tuple[int, list[tuple[list[int], bytes, list[bytes]]]]:
    """m = L // 2 + 1 for w of length L, and for w and w^-1: the doubled word,
    its :func:`_bytes`, and its L windows of length m (as bytes, sliced in C
    by ``map``)."""
    L = len(w)
    m = L // 2 + 1
    ways = []
    for v in (w, _inverse(w)):
        vv = v + v
        bb = _bytes(vv)
        ways.append((vv, bb, list(_slices(bb, L, m))))
    return m, ways


class _Windows:
    """Windows of length m = L // 2 + 1 of relators of length L (cyclic, both
    ways round), one table per m, keyed by :func:`_bytes` of the letters;
    a window in several relators is found in the first (even once that
    relator is gone).

    The tables are built in C (``dict`` of ``zip``): a loop per window in
    Python was most of a search round on 19 000 relators.  A table maps a
    window to its index in the list of all windows of that m; ``starts`` and
    ``owners`` (relator id, doubled word) tell whose it is (no tuple per
    window).  Two filters save lookups: ``pre`` holds the first _P letters of
    every window with m >= _P, ``pre_long`` the first _K letters of those
    with m >= _K; a position of a target whose next letters are not there
    starts none of them.  (Probing every table at every position, even in C,
    was slower.)"""

    def __init__(self, pieces: Iterable[tuple[int, int, list[tuple[list[int], bytes, list[bytes]]]]]) -> None:
        """``pieces``: (relator id, m, [(doubled word, its bytes, its
        windows) for each way round]) from :func:`_windows`, in order."""
        self.short: list[tuple[int, dict[bytes, int], list[int], list[tuple[int, list[int]]]]] = []  # m < _K
        self.long: list[tuple[int, dict[bytes, int], list[int], list[tuple[int, list[int]]]]] = []  # m >= _K
        self.pre: set[bytes] = set()
        self.pre_long: set[bytes] = set()
        windows: dict[int, tuple[list[bytes], list[int], list[tuple[int, list[int]]]]] = {}
        for rid, m, ways in pieces:
            got = windows.get(m)
            if got is None:
                got = windows[m] = ([], [], [])
            ks, starts, owners = got
            for vv, bb, wins in ways:
                starts.append(len(ks))
                owners.append((rid, vv))
                ks.extend(wins)
        first_p, first_k = itemgetter(slice(0, 4 * _P)), itemgetter(slice(0, 4 * _K))
        for m in sorted(windows):
            ks, starts, owners = windows[m]
            # dict() keeps the last value given for a key: reversed, the first
            table = dict(zip(reversed(ks), range(len(ks), 0, -1)))  # 1 + index: never false
            (self.short if m < _K else self.long).append((m, table, starts, owners))
            if m >= _P:
                self.pre.update(map(first_p, table))
            if m >= _K:
                self.pre_long.update(map(first_k, table))

    def __bool__(self) -> bool:
        return bool(self.short or self.long)

    def find(self, sid: int, w: list[int], rels, known: tuple[int, int] = (0, 0)
             ) -> tuple[int, int, int, list[int], int, int] | None:
        """The first window of another live relator occurring in w (cyclically):
        (position in w, m, relator id, its doubled word, position there, the
        number of short tables before its own).  "First": for m < _K by m,
        then position in w; after them, for the longer windows, by position
        in w, then m.

        ``known`` = (a, t): the first t short tables are known to have no
        window in w[a:] (a word found in a replacement: its end is what is
        left of the last word, whose find went past those tables), so they
        are looked up only at positions before a or whose window leaves it."""
        L = len(w)
        b = _bytes(w)
        ww = b + b
        starts4 = range(0, 4 * L, 4)
        cand = None  # positions (times 4) passing the filter ``pre``
        a, t_known = known
        for t, (m, D, owner_starts, owners) in enumerate(self.short):
            if m > L:
                return None
            e = 4 * m
            if m < _P:
                where = starts4
                if t < t_known:
                    where = chain(range(0, 4 * a, 4), range(4 * max(a, L - m + 1), 4 * L, 4))
            else:
                if cand is None:
                    cand = list(compress(starts4, map(self.pre.__contains__, _slices(ww, L, _P))))
                where = cand
                if t < t_known:
                    lo, hi = bisect_left(cand, 4 * a), bisect_right(cand, 4 * (L - m))
                    if lo < hi:
                        where = cand[:lo] + cand[hi:]
            for i in where:
                x = D.get(ww[i:i + e])
                if x is not None:
                    hit = _owner(x, owner_starts, owners, sid, rels)
                    if hit is not None:
                        return (i // 4, m) + hit + (t,)
        if L < _K or not self.long:
            return None
        if cand is None:
            cand = list(compress(starts4, map(self.pre.__contains__, _slices(ww, L, _P))))
        pre_long, p = self.pre_long, 4 * _K
        long = [(m, 4 * m, D, owner_starts, owners) for m, D, owner_starts, owners in self.long if m <= L]
        for i in cand:
            if ww[i:i + p] not in pre_long:
                continue
            for m, e, D, owner_starts, owners in long:
                x = D.get(ww[i:i + e])
                if x is not None:
                    hit = _owner(x, owner_starts, owners, sid, rels)
                    if hit is not None:
                        return (i // 4, m) + hit + (len(self.short),)
        return None


def _owner(x: int, owner_starts: list[int], owners, sid: int, rels):
    """The relator of table entry x (1 + its index among the windows of one
    length): (relator id, its doubled word, the window's position there), or
    None when that relator is the target itself or gone."""
    x -= 1
    k = bisect_right(owner_starts, x) - 1
    rid, vv = owners[k]
    if rid != sid and rid in rels:
        return rid, vv, x - owner_starts[k]
    return None


class _Tietze:
    def __init__(self, n: int, relators: Iterable[Sequence[int]], protected: Iterable[int] = ()):
        self.n = n
        self.rels: dict[int, list[int]] = {}
        self.key_of: dict[int, tuple[int, ...]] = {}  # relator id -> fingerprint
        self.by_key: dict[tuple[int, ...], list[int]] = {}  # fingerprint -> relator ids
        self.counts: dict[int, dict[int, int]] = {}  # relator id -> its _counts
        self.occ: list[dict[int, int]] = [dict() for _ in range(n)]  # g -> {relator id: count}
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
        self.window_cache: dict = {}  # relator id -> its _windows, from the last search round
        self.bar = None  # a progress bar (braidlang.progress), advanced per unit of work
        for r in relators:
            w = [int(x) for x in r]
            for x in w:
                if x == 0 or abs(x) > n:
                    raise ValueError(f"relator {w} uses a letter outside +-1..+-{n}")
            self.add(w)
        self.touched = {}

    # --------------------------------------------------------- bookkeeping
    def novel(self, w: list[int]) -> tuple[int, ...] | None:
        """The fingerprint of w (cyclically reduced) if it is a new relator:
        not trivial, nor a duplicate of a live one; else None."""
        if not w:
            return None
        key = _fingerprint(w)
        same = self.by_key.get(key)
        if same is not None:
            rels = self.rels
            for r in same:
                if _same_cycle(rels[r], w):
                    return None
        return key

    def add(self, letters: Sequence[int], reduced: bool = False) -> int | None:
        """Add a relator unless it is trivial or a duplicate; its id or None.
        ``reduced``: the letters are a list already freely and cyclically
        reduced (by :func:`_join`), kept as they are."""
        w = letters if reduced else cyclic_reduce(letters)
        key = self.novel(w)
        if key is None:
            return None
        rid = self.next_id
        self.next_id += 1
        self.register(rid, w, key)
        return rid

    def register(self, rid: int, w: list[int], key: tuple[int, ...]) -> None:
        """Enter w, found new by :meth:`novel`, as relator ``rid``: occurrence
        lists, counts, and the heap of candidate eliminations."""
        self.rels[rid] = w
        self.key_of[rid] = key
        same = self.by_key.get(key)
        if same is None:
            self.by_key[key] = [rid]
        else:
            same.append(rid)
        L = len(w)
        self.total += L
        counts = self.counts[rid] = _counts(w)
        touched, tot, occ, protected, heap = self.touched, self.tot, self.occ, self.protected, self.heap
        for g, c in counts.items():
            t = tot[g]
            touched.setdefault(g, t)
            occ[g][rid] = c
            t = tot[g] = t + c
            if c == 1 and not protected[g]:
                heapq.heappush(heap, ((L - 2) * (t - 1) - L, L, -g, rid))  # self.growth(g, L)

    def remove(self, rid: int) -> list[int]:
        w = self.rels.pop(rid)
        key = self.key_of.pop(rid)
        same = self.by_key[key]
        if len(same) == 1:
            del self.by_key[key]
        else:
            same.remove(rid)
        self.total -= len(w)
        touched, tot, occ = self.touched, self.tot, self.occ
        for g, c in self.counts.pop(rid).items():
            t = tot[g]
            touched.setdefault(g, t)
            del occ[g][rid]
            tot[g] = t - c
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
        pos, neg = g + 1, -(g + 1)
        p = w.index(pos) if pos in w else w.index(neg)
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
        occ = self.occ[g]
        for s in list(occ):
            c = occ[s]
            old = self.remove(s)
            self.add(_join(_substituted(old, c, pos, img, img_inv)), reduced=True)

    def image_growth(self, g: int, L: int) -> int:
        return self.ref[g] * (L - 2)

    def eliminate_round(self, expand_limit: float, max_image: int) -> bool:
        """Eliminations until none is allowed; True if any happened."""
        changed = False
        best = self.best = min(self.best, self.total)
        deferred = []
        heap = self.heap
        settled = False  # whether the rest of the heap was checked for eliminations after a deferral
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
                settled = False
            else:
                deferred.append((cur, L, mg, rid))
                if not settled:
                    settled = True
                    rest = self.settle(expand_limit * best, max_image)
                    if rest is not None:
                        deferred += rest
                        heap.clear()
        heapq.heapify(deferred)  # the same entries as pushing them one by one
        self.heap = deferred
        return changed

    def settle(self, budget: float, max_image: int) -> list[tuple[int, int, int, int]] | None:
        """What popping the rest of the heap would leave, if no elimination
        is allowed now: None if one is.

        Until an elimination nothing changes, so each entry's fate is fixed:
        gone (its generator or relator is), dropped (the image budget), or
        deferred with its current cost (also one whose cost went up: it would
        be queued again and deferred).  Computing that in one pass is the same
        as popping every entry, which was most of each round after the first
        (a round ends by popping the whole heap, mostly costs that stay too
        high, and entries of relators gone since)."""
        alive, occ, rels, tot = self.alive, self.occ, self.rels, self.tot
        total, ref, image_size = self.total, self.ref, self.image_size
        out = []
        for key, L0, mg, rid in self.heap:
            g = -mg
            if not alive[g] or occ[g].get(rid) != 1:
                continue
            L = len(rels[rid])
            cur = (L - 2) * (tot[g] - 1) - L  # self.growth(g, L)
            if image_size + ref[g] * (L - 2) > max_image:  # self.image_growth(g, L)
                continue  # dropped (after being queued again if its cost went up)
            if cur <= 0 or total + cur <= budget:
                return None  # an elimination: pop as usual
            out.append((cur, L, mg, rid))
        return out

    # ----------------------------------------------------- substring search
    def search_round(self, max_len: int = 15) -> bool:
        """Shorten relators by more than half of a relator of length at most
        ``max_len``; True if the total length went down.

        Windows (length m = L // 2 + 1 of a relator of length L, cyclically,
        both ways round) are looked up in :class:`_Windows`; of length at
        least ``_K`` only at positions whose first ``_K`` letters start one,
        so patterns up to length 60 cost little more than up to 15.

        Incremental: a relator already scanned in an earlier round is scanned
        again only against the windows of relators that are new since then
        (on B_2 of a 300-edge graph, ~19 000 relators, later rounds change a
        few hundred, and a full rescan per round was most of the time)."""
        before = self.total
        since = self.searched_upto
        pieces = []
        cache = self.window_cache
        for rid, w in sorted(self.rels.items(), key=lambda kv: len(kv[1])):
            if len(w) > max_len:
                break
            piece = cache.get(rid)
            pieces.append(piece if piece is not None else (rid, *_windows(w)))
        # a relator's windows are the same in every round while it lives
        self.window_cache = {piece[0]: piece for piece in pieces}
        every = _Windows(pieces)
        fresh = _Windows([piece for piece in pieces if piece[0] >= since])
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
            # The chain of replacements in s is followed on the word alone:
            # only its last word is registered (occurrences, counts, heap),
            # each one between is only checked to be new and given its id,
            # as if it were added and removed (most chains are several steps).
            w, sid, key, known = rels[s], s, None, (0, 0)
            while True:
                hit = tables.find(sid, w, rels, known)
                if hit is None:
                    if key is not None:
                        self.register(sid, w, key)
                    break
                i, m, rid, vv, j, t = hit
                L = len(vv) // 2
                repl = _inverse(vv[j + m:j + L])  # u * rest = 1 in the group, so u = rest^-1
                if key is None:
                    self.remove(s)
                n = len(w)
                rest = w[i + m:] + w[:i] if i + m <= n else w[i + m - n:i]
                w, a = _splice(repl, rest)
                key = self.novel(w)
                if key is None:  # trivial or a duplicate: gone
                    break
                sid = self.next_id
                self.next_id += 1
                # the result is scanned against every window, as a new relator;
                # the part of it left from the last word (from a on) is known
                # to have none of the first t short tables' windows if that
                # word was scanned against every window too
                known = (a, t) if tables is every else (0, 0)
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

"""The fast paths of braidlang.tietze give the values of the plain ones.

simplify() keeps the group (abelian invariants, homomorphism counts), its
substitution pulls every homomorphism of the result back to one of the input,
its bookkeeping (occurrence lists, counts, fingerprints) stays consistent, and
each shortcut taken for speed -- joining pieces at their ends, the chain of
replacements followed on the word alone, the window tables' filters and the
known-empty part of a replaced word, settling the heap in one pass -- gives
the same result as doing the work in full.  Values only, no timings."""
import random
from itertools import permutations

from hypothesis import given, settings, strategies as st

import braidlang.tietze as tz
from braidlang import families
from braidlang.abelian import abelian_invariants
from braidlang.homomorphisms import count_homomorphisms
from braidlang.tietze import simplify
from braidlang.words import Word, cyclic_reduce, free_reduce

from test_tietze import S3_homs, cube_presentation, rows


def letters_of(n):
    return st.integers(1, n).flatmap(lambda g: st.sampled_from([g, -g]))


reduced_words = st.lists(letters_of(5), max_size=10).map(free_reduce)

presentations = st.integers(1, 5).flatmap(lambda n: st.tuples(
    st.just(n), st.lists(st.lists(letters_of(n), min_size=1, max_size=9), max_size=7)))


def key(result):
    rels, kept, subst = result
    return [r.letters for r in rels], kept, [w.letters for w in subst]


# ------------------------------------------------------------ word helpers
@settings(max_examples=300, deadline=None)
@given(st.lists(reduced_words, max_size=5))
def test_join_is_free_and_cyclic_reduction_of_the_product(pieces):
    joined = tz._join(pieces)
    assert joined == cyclic_reduce([x for p in pieces for x in p])


@settings(max_examples=300, deadline=None)
@given(reduced_words, reduced_words)
def test_splice_joins_and_says_where_the_rest_is_left(repl, rest):
    w, a = tz._splice(repl, rest)
    assert w == tz._join((repl, rest))
    assert a >= 0
    tail = w[a:]
    # what follows a is a piece of rest, unchanged
    assert any(rest[i:i + len(tail)] == tail for i in range(len(rest) + 1))


@settings(max_examples=300, deadline=None)
@given(st.lists(letters_of(4), max_size=12).map(cyclic_reduce), reduced_words)
def test_substituted_pieces_are_the_substitution(w, img):
    pos = 2
    c = sum(1 for x in w if abs(x) == pos)
    img_inv = [-x for x in reversed(img)]
    pieces = tz._substituted(w, c, pos, img, img_inv)
    naive = [y for x in w for y in (img if x == pos else img_inv if x == -pos else [x])]
    assert tz._join(pieces) == cyclic_reduce(naive)


def test_counts():
    assert tz._counts([1, -1, 3, 2, -3, 3]) == {0: 2, 2: 3, 1: 1}
    assert tz._counts([]) == {}


# ------------------------------------------------------------ window tables
def reference_find(pieces, sid, w, rels):
    """The first window by the documented order, by brute force: short
    tables (m < _K) by m then position; then longer windows by position then
    m.  A window belongs to the first relator (in ``pieces`` order) having it."""
    first = {}
    for rid, m, ways in pieces:
        for vv, bb, wins in ways:
            L = len(wins)
            for j in range(L):
                first.setdefault(tuple(vv[j:j + m]), (rid, vv, j))
    L = len(w)
    ww = w + w
    ms = sorted({m for _, m, _ in pieces})

    def at(i, m):
        got = first.get(tuple(ww[i:i + m]))
        if got is not None and got[0] != sid and got[0] in rels:
            return (i, m) + got
        return None

    for m in [m for m in ms if m < tz._K]:
        if m > L:
            return None
        for i in range(L):
            hit = at(i, m)
            if hit:
                return hit
    for i in range(L):
        for m in [m for m in ms if tz._K <= m <= L]:
            hit = at(i, m)
            if hit:
                return hit
    return None


small_relators = st.lists(st.lists(letters_of(3), min_size=1, max_size=15).map(cyclic_reduce)
                          .filter(bool), min_size=1, max_size=8)


@settings(max_examples=200, deadline=None)
@given(small_relators, st.lists(letters_of(3), min_size=1, max_size=30).map(cyclic_reduce).filter(bool),
       st.integers(0, 9))
def test_find_is_the_first_window_by_the_documented_order(rels_list, w, dead):
    rels = {rid: r for rid, r in enumerate(rels_list)}
    pieces = [(rid, *tz._windows(r)) for rid, r in sorted(rels.items(), key=lambda kv: len(kv[1]))]
    tables = tz._Windows(pieces)
    live = {rid: r for rid, r in rels.items() if rid != dead}  # a relator gone since the tables were built
    sid = 100
    hit = tables.find(sid, w, live)
    ref = reference_find(pieces, sid, w, live)
    assert (hit is None) == (ref is None)
    if hit is not None:
        assert hit[:5] == ref


@settings(max_examples=200, deadline=None)
@given(small_relators, st.lists(letters_of(3), min_size=1, max_size=30).map(cyclic_reduce).filter(bool),
       st.booleans())
def test_the_known_part_of_a_replaced_word_changes_nothing(rels_list, w, rng_first):
    """Follow a chain of replacements as search_round does: each find told
    which part of the word is known to miss gives what a full find gives."""
    rels = {rid: r for rid, r in enumerate(rels_list)}
    pieces = [(rid, *tz._windows(r)) for rid, r in sorted(rels.items(), key=lambda kv: len(kv[1]))]
    tables = tz._Windows(pieces)
    known, sid = (0, 0), 100
    if len(rels) > 1 and rng_first:  # start at a relator itself: its own windows do not count
        sid, w = 0, rels[0]
    for step in range(20):
        hit = tables.find(sid, w, rels, known)
        assert hit == tables.find(sid, w, rels)
        if hit is None:
            break
        i, m, rid, vv, j, t = hit
        if step == 0 and sid in rels:
            rels = {r: x for r, x in rels.items() if r != sid}  # replaced: gone
        L = len(vv) // 2
        repl = tz._inverse(vv[j + m:j + L])
        n = len(w)
        rest = w[i + m:] + w[:i] if i + m <= n else w[i + m - n:i]
        w, a = tz._splice(repl, rest)
        if not w:
            break
        known, sid = (a, t), 101 + step  # a new id, in no table


# ------------------------------------------------------------ the whole run
def check_bookkeeping(T):
    """Occurrence lists, counts, totals and fingerprints agree with the relators."""
    assert set(T.counts) == set(T.rels) == set(T.key_of)
    total = 0
    tot = [0] * T.n
    for rid, w in T.rels.items():
        assert w == cyclic_reduce(w) and w
        assert T.counts[rid] == tz._counts(w)
        assert T.key_of[rid] == tz._fingerprint(w)
        assert rid in T.by_key[T.key_of[rid]]
        total += len(w)
        for g, c in T.counts[rid].items():
            assert T.occ[g][rid] == c
            tot[g] += c
    assert total == T.total and tot == T.tot
    assert sum(len(v) for v in T.by_key.values()) == len(T.rels)
    assert sum(len(o) for o in T.occ) == sum(len(c) for c in T.counts.values())
    # no two relators are the same up to rotation and inversion
    for ids in T.by_key.values():
        for x in ids:
            for y in ids:
                assert x == y or not tz._same_cycle(T.rels[x], T.rels[y])


@settings(max_examples=150, deadline=None)
@given(presentations, st.sampled_from([15, 60, 5]), st.booleans())
def test_bookkeeping_stays_consistent(case, search_length, search):
    n, rels = case
    T = tz._Tietze(n, rels)
    check_bookkeeping(T)
    T.run(1.5, search, 200_000, search_length)
    check_bookkeeping(T)


def run_plain(n, rels, **kw):
    """simplify with the shortcuts switched off: the heap popped entry by
    entry to the end of each round, every find over all positions."""
    settle, find = tz._Tietze.settle, tz._Windows.find
    tz._Tietze.settle = lambda self, budget, max_image: None
    tz._Windows.find = lambda self, sid, w, rels, known=(0, 0): find(self, sid, w, rels)
    try:
        return simplify(n, rels, **kw)
    finally:
        tz._Tietze.settle, tz._Windows.find = settle, find


@settings(max_examples=150, deadline=None)
@given(presentations, st.sampled_from([1.0, 1.5]), st.sampled_from([15, 60]))
def test_shortcuts_give_the_plain_result(case, expand_limit, search_length):
    n, rels = case
    kw = dict(expand_limit=expand_limit, search_length=search_length)
    assert key(simplify(n, rels, **kw)) == key(run_plain(n, rels, **kw))


def test_shortcuts_give_the_plain_result_on_cube_complexes():
    for G, k in [(families.complete_graph(6), 2), (families.grid(3, 4), 3), (families.petersen(), 2)]:
        n, rels = cube_presentation(G, k)
        for kw in ({}, {"expand_limit": 1.0, "search": False}, {"search_length": 60}):
            assert key(simplify(n, rels, **kw)) == key(run_plain(n, rels, **kw))


@settings(max_examples=120, deadline=None)
@given(presentations, st.sampled_from([15, 60]))
def test_group_and_substitution_are_right(case, search_length):
    n, rels = case
    new, kept, subst = simplify(n, rels, search_length=search_length)
    m = len(kept)
    new_rels = [r.letters for r in new]
    assert abelian_invariants(n, rows(rels)) == abelian_invariants(m, rows(new_rels))
    for target in ("Z2", "Z3", "S3"):
        assert count_homomorphisms(n, rels, target) == count_homomorphisms(m, new_rels, target)
    # every homomorphism of the result into S_3, through the substitution,
    # kills every original relator, and they are all of the input's
    homs, ev = S3_homs(m, new_rels)
    old_homs, _ = S3_homs(n, rels)
    pulled = set()
    for vals in homs:
        old_vals = tuple(ev(subst[g].letters, vals) for g in range(n))
        assert all(ev(r, old_vals) == (0, 1, 2) for r in rels)
        pulled.add(old_vals)
    assert pulled == set(old_homs)


def perm_homs_pull_back(n, rels, new, kept, subst, degree, samples, seed):
    """Random maps of the kept generators into S_degree that kill the new
    relators (found by search among random tries) pulled back through the
    substitution must kill the original relators."""
    rng = random.Random(seed)
    pts = list(range(degree))

    def mul(p, q):
        return tuple(q[p[i]] for i in pts)

    def inv(p):
        r = [0] * degree
        for i, x in enumerate(p):
            r[x] = i
        return tuple(r)

    def ev(word, vals):
        cur = tuple(pts)
        for x in word:
            g = vals[abs(x) - 1]
            cur = mul(cur, g if x > 0 else inv(g))
        return cur

    ident = tuple(pts)
    new_rels = [r.letters for r in new]
    found = 0
    perms = list(permutations(pts))
    for _ in range(samples):
        vals = [rng.choice(perms) for _ in kept]
        if all(ev(r, vals) == ident for r in new_rels):
            found += 1
            old_vals = [ev(subst[g].letters, vals) for g in range(n)]
            assert all(ev(r, old_vals) == ident for r in rels)
    return found


def test_a_large_presentation_keeps_its_invariants_and_substitution():
    # UD(grid 4x4, 3), raw: 1625 generators, 2688 relators -- big enough to
    # take every path (chains of replacements, settled heaps, filters)
    n, rels = cube_presentation(families.grid(4, 4), 3)
    new, kept, subst = simplify(n, rels)
    assert abelian_invariants(n, rows(rels)) == abelian_invariants(len(kept), rows([r.letters for r in new]))
    # the substitution makes every original relator a consequence of the new
    # ones: its abelianised image lies in the span of the new relators
    new_rows = rows([r.letters for r in new])
    inv = abelian_invariants(len(kept), new_rows)
    for r in rels[::53]:
        img = Word(r).substitute(subst)
        assert abelian_invariants(len(kept), new_rows + rows([img.letters])) == inv
    # and homomorphisms of UD(K_{3,3}, 2)'s result (a surface group) pull back
    n2, rels2 = cube_presentation(families.complete_bipartite_graph(3, 3), 2)
    new2, kept2, subst2 = simplify(n2, rels2)
    assert perm_homs_pull_back(n2, rels2, new2, kept2, subst2, 3, 3000, 7) > 0


def test_engine_path_keeps_counts_of_homomorphisms():
    # the engine's options: no search, no growth
    for G, k in [(families.complete_graph(5), 2), (families.complete_bipartite_graph(3, 3), 2)]:
        n, rels = cube_presentation(G, k)
        new, kept, subst = simplify(n, rels, expand_limit=1.0, search=False)
        new_rels = [r.letters for r in new]
        for target in ("Z2", "Z3"):
            assert count_homomorphisms(n, rels, target) == count_homomorphisms(len(kept), new_rels, target)
        assert abelian_invariants(n, rows(rels)) == abelian_invariants(len(kept), rows(new_rels))


def test_product_of_pieces_in_big_letters():
    # generator numbers beyond the code points used for duplicates: the byte
    # windows and the bookkeeping do not care
    big = 600_000
    rels = [[1, big, -1, -big], [big, 2, -big - 1], [big, 2, -big - 1, 1, -1]]
    new, kept, subst = simplify(big + 1, rels, search_length=15)
    assert abelian_invariants(big + 1, rows(rels)) == abelian_invariants(len(kept), rows([r.letters for r in new]))
    # the same as with small numbers: letters 1, big, 2, big + 1 -> 1, 3, 2, 4
    ren = {1: 1, big: 3, 2: 2, big + 1: 4}
    small = simplify(4, [[ren[abs(x)] * (1 if x > 0 else -1) for x in r] for r in rels], search_length=15)
    unused = big + 1 - 4  # free generators in no relator: kept
    assert len(kept) - unused == len(small[1]) and sorted(map(len, new)) == sorted(map(len, small[0]))

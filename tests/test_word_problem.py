"""The word problem, element orders and group orders (braidlang.word_problem),
and the language's Size, Order, IsTrivial, IsFinite, infinity and F / [...].

Finite groups are checked against permutations multiplied by hand (not the
coset table the module uses); braid groups against the homotopy procedure
applied to the motions directly."""
import math
from itertools import product

import pytest
from hypothesis import given, settings, strategies as st

from braidlang import Session, are_homotopic, braid_group
from braidlang.families import complete_graph, cycle, star, theta
from braidlang.motion import Motion
from braidlang.presentation import Generator, Presentation, PresentationError
from braidlang.word_problem import UndecidedError, element_order, is_trivial, size, words_equal

# S_3 = < a, b | a^2, b^3, (ab)^2 > and the permutations a = (0 1), b = (0 1 2)
S3 = Presentation(["a", "b"], [[1, 1], [2, 2, 2], [1, 2, 1, 2]])
PERM = {1: (1, 0, 2), 2: (1, 2, 0)}


def _perm(letters):
    p = (0, 1, 2)
    for x in letters:
        q = PERM[abs(x)]
        if x < 0:
            q = tuple(q.index(i) for i in range(3))
        p = tuple(q[p[i]] for i in range(3))  # apply p, then q
    return p


def _perm_order(p):
    k, q = 1, p
    while q != (0, 1, 2):
        q, k = tuple(p[q[i]] for i in range(3)), k + 1
    return k


WORDS = [list(w) for k in range(4) for w in product([1, -1, 2, -2], repeat=k)]


def test_s3_order_and_element_orders_match_permutations():
    assert size(S3) == 6 and S3.size() == 6 and not is_trivial(S3)
    for w in WORDS:
        assert element_order(S3, w) == _perm_order(_perm(w)), w


def test_s3_equality_matches_permutations():
    for u in WORDS[:30]:
        for v in WORDS[:30]:
            assert words_equal(S3, u, v) == (_perm(u) == _perm(v)), (u, v)


@pytest.mark.parametrize("n", [1, 2, 5, 12])
def test_cyclic_groups(n):
    Z = Presentation(["a"], [[1] * n])
    assert size(Z) == n
    for k in range(1, n + 1):
        assert element_order(Z, [1] * k) == n // math.gcd(n, k)
    assert words_equal(Z, [1] * (n + 1), [1])


def test_free_groups_and_infinite_abelianization():
    F = Presentation(["a", "b"], [])
    assert size(F) == math.inf and element_order(F, [1, 2]) == math.inf
    assert words_equal(F, [1, 2, -2], [1]) and not words_equal(F, [1, 2], [2, 1])
    Z2 = Presentation(["a", "b"], [[1, 2, -1, -2]])  # Z^2
    assert size(Z2) == math.inf
    assert words_equal(Z2, [1], [1])  # the same letters need no table
    assert words_equal(Z2, [1, 2], [2, 1])  # the relator itself
    assert words_equal(Z2, [1, 2, -1, -2] * 2, [])  # a power of the relator
    with pytest.raises(UndecidedError, match="free part"):
        words_equal(Z2, [-1, -1, -2, 1, 1, 2], [])  # [a^2, b] = 1 is true, but not seen


def test_groups_decided_after_simplification():
    # < a, b, c | abc > is free on a, b: every question is decided
    P = Presentation(["a", "b", "c"], [[1, 2, 3]])
    assert size(P) == math.inf and not P.is_abelian()
    assert words_equal(P, [3], [-2, -1]) and not words_equal(P, [3], [-1, -2])
    assert element_order(P, [3]) == math.inf
    # in Z^2 the generators have infinite order (seen in H_1) and differ
    Z2 = Presentation(["a", "b"], [[1, 2, -1, -2]])
    assert Z2.is_abelian()
    assert element_order(Z2, [1]) == math.inf and not words_equal(Z2, [1], [2])
    # Z/2 x Z/3 = Z/6 is abelian, S_3 is not
    assert Presentation(["a", "b"], [[1, 1], [2, 2, 2], [1, 2, -1, -2]]).is_abelian()
    assert not S3.is_abelian()


def test_torsion_in_homology_decides():
    # Z/2 * Z/2 and Z/2 * Z/3 are infinite, so no coset table; H_1 over the
    # integers still tells elements apart and gives orders
    D = Presentation(["a", "b"], [[1, 1], [2, 2]])
    assert not is_trivial(D) and not words_equal(D, [1], [])
    assert element_order(D, [1]) == 2 and element_order(D, [2, 2, 2]) == 2
    M = Presentation(["a", "b"], [[1, 1], [2, 2, 2]])
    assert element_order(M, [2]) == 3 and element_order(M, [-2, 1, 2]) == 2
    assert words_equal(M, [2] * 6, [])  # b^6 is a power of b^3
    with pytest.raises(UndecidedError, match="gave up"):
        element_order(M, [1, 2], max_cosets=200)  # infinite in PSL(2, Z), not seen


def test_trivial_group_recognised():
    P = Presentation(["a", "b"], [[1, 2], [1, 2, 2]])  # b = 1, then a = 1
    assert is_trivial(P) and size(P) == 1
    assert words_equal(P, [1], [2, -1]) and element_order(P, [1, 2]) == 1


def test_undecided_when_coset_enumeration_gives_up():
    # the (2, 3, 7) triangle group: infinite and perfect, so H_1 says nothing
    T = Presentation(["a", "b"], [[1, 1], [2, 2, 2], [1, 2] * 7])
    assert T.abelian_invariants() == []
    with pytest.raises(UndecidedError, match="gave up after 100 cosets"):
        size(T, max_cosets=100)


def test_bad_letters_are_refused():
    with pytest.raises(PresentationError, match="1..2"):
        words_equal(S3, [3], [])
    with pytest.raises(PresentationError):
        element_order(S3, [0])


def test_braid_group_sizes_and_orders():
    B = braid_group(complete_graph(4), 2)
    assert size(B) == math.inf and not B.is_trivial()
    assert all(B.element_order([i + 1]) == math.inf for i in range(B.num_generators))
    assert B.element_order([1, -1]) == 1
    T = braid_group(star(3).subdivide(1), 1)  # one robot on a tree
    assert size(T) == 1


def test_braid_group_with_a_null_homotopic_generator_is_recognised():
    # a generator whose loop is trivial (g * g^-1): the group is Z, not Z^2,
    # and the trivial one has order 1
    B = braid_group(star(3), 2)
    g = B.generators[0].motion
    P = Presentation([Generator("x", g), Generator("y", g * g.inverse())], [], graph=B.graph,
                     robots=2, base=B.base)
    assert P.element_order([2]) == 1 and P.element_order([1]) == math.inf
    assert P.equal([1, 2], [1]) and not P.equal([1], [2])
    Q = Presentation([Generator("y", g * g.inverse())], [], graph=B.graph, robots=2, base=B.base)
    assert Q.is_trivial() and size(Q) == 1


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(-4, 4).filter(bool), max_size=8),
       st.lists(st.integers(-4, 4).filter(bool), max_size=8))
def test_braid_words_equal_iff_their_motions_are_homotopic(u, v):
    B = braid_group(theta(3), 2)
    k = B.num_generators
    u = [x for x in u if abs(x) <= k]
    v = [x for x in v if abs(x) <= k]

    def motion(w):
        m = Motion(B.graph, B.base, (), False)
        for x in w:
            g = B.generators[abs(x) - 1].motion
            m = m * (g if x > 0 else g.inverse())
        return m

    assert words_equal(B, u, v) == are_homotopic(motion(u), motion(v))


def test_braid_group_is_abelian_through_its_motions():
    assert braid_group(cycle(4), 2).is_abelian()          # Z
    assert braid_group(star(3), 2).is_abelian()           # Z
    assert not braid_group(complete_graph(4), 2).is_abelian()   # F_4
    assert not braid_group(complete_graph(5), 2).simplified().is_abelian()


def test_relators_of_a_simplified_surface_group_are_trivial():
    S = braid_group(complete_graph(5), 2).simplified()
    for r in S.relators:
        assert S.equal(r, [])
    assert not S.equal([1], [2])


# ------------------------------------------------------------------ language
def _run(src):
    s = Session()
    return s, s.run_values(src)


def test_language_size_order_istrivial_isfinite():
    Infinity = math.inf  # run_values gives Python values
    _, vals = _run("B := BraidGroup(CompleteGraph(4), 2);; Size(B); Order(B.1); Order(B.1*B.1^-1);"
                   " IsTrivial(B); IsFinite(B); Order(B); IsTrivial(BraidGroup(Path(3), 2));")
    assert vals == [Infinity, Infinity, 1, False, False, Infinity, True]
    _, vals = _run("f := FreeGroup(2);; S := f / [f.1^2, f.2^3, (f.1*f.2)^2];;"
                   " Size(S); Order(S.1*S.2); Order(S.2); S.1 = S.1^-1; S.1*S.2 = S.2*S.1;"
                   " IsFinite(S); Size(f); IsAbelian(S); IsAbelian(f / [f.1 * f.2]);")
    assert vals == [6, 2, 3, True, False, True, math.inf, False, True]


def test_language_infinity():
    s, vals = _run("infinity; infinity > 10^100; 3 < infinity; infinity = infinity;"
                   " infinity = 5; String(Set([infinity, 2, 1])); String(infinity);")
    assert vals == [math.inf, True, True, True, False, "[ 1, 2, infinity ]", "infinity"]
    with pytest.raises(Exception, match="'infinity' is a constant"):
        s.run("infinity := 3;")
    assert "larger than every number" in s.help("infinity")


def test_quotient_of_a_braid_group_by_a_nontrivial_loop_is_no_braid_group():
    # B_2(star 3) = Z; dividing by its generator gives the trivial group,
    # which the old quotient kept as a braid group with motions, so it said
    # Q.1 <> 1 and Verify failed
    s, vals = _run("B := BraidGroup(Star(3), 2);; Q := B / [B.1];; Q.1 = Q.1^0; Size(Q);")
    assert vals[:2] == [True, 1]
    Q = s["Q"]
    assert Q.graph is None and all(g.motion is None for g in Q.generators)
    with pytest.raises(Exception, match="no motions"):
        s.run("Motion(Q.1);")


def test_quotient_by_null_homotopic_loops_keeps_the_braid_group():
    # a product of B's own relators, one conjugated: the same group, motions kept
    s, vals = _run("B := BraidGroup(CompleteGraph(5), 2);; rs := RelatorsOfFpGroup(B);;"
                   " r := rs[1] * rs[2]^B.3;;"
                   " R := B / [r];; Length(RelatorsOfFpGroup(R)); Verify(R).ok; Size(R);"
                   " R.1 = R.2;")
    R, B = s["R"], s["B"]
    assert R.graph is B.graph and all(g.motion is not None for g in R.generators)
    assert vals == [B.num_relators + 1, True, math.inf, False]


def test_one_and_identity_are_gaps():
    # GAP's Identity is One (IdFunc returns its argument)
    s, vals = _run("B := BraidGroup(Star(3), 2);; One(3/4); One(B) = B.1^0; Identity(B.1) = One(B);"
                   " Length(One(Motion(B.1))); IsLoop(One(Motion(B.1))); IdFunc(B) = B;")
    assert vals == [1, True, True, 0, True, True]
    with pytest.raises(Exception, match="expected a number, a group, a word or a motion"):
        s.run('One("x");')

"""Fuzzing the parser and the evaluator: for random and mutated scripts the only
failure allowed is a BraidlangError with a position, never a Python traceback."""
import io

from hypothesis import HealthCheck, given, settings, strategies as st

from braidlang.errors import BraidlangError
from braidlang.session import Session

SEEDS = [
    "x := 1 + 2 * 3;; y := [1..10];; Print(Sum(y), \"\\n\");",
    "f := function(n) local i, s; s := 0; for i in [1..n] do s := s + i; od; return s; end;; f(10);",
    "L := [1, 2, 3];; L[5] := 4;; Unbind(L[2]);; IsBound(L[2]);",
    "r := rec(a := 1, b := [2]);; r.b[1] := r.a;; RecNames(r);",
    "G := graph segment a - v - b; add hanging edge v - c; stretch hanging edge c - d; end;;",
    "T := Star(3);; m := Motion(T, [[\"1\", \"2\"], [\"v\", \"2\"], [\"3\", \"2\"]]);; Length(m);",
    "g := x -> x^2;; List([1..5], g);; Filtered([1..9], x -> x mod 2 = 0);",
    "i := 0;; repeat i := i + 1; if i = 3 then continue; fi; until i > 5;;",
    "s := \"abc\";; s{[1, 2]};; Concatenation(s, \"d\");; Reversed(s);",
    "F := FreeGroup(\"a\", \"b\");; a := F.1;; b := F.2;; G := F / [a^2, Comm(a, b)];; AbelianInvariants(G);",
    "if 1 < 2 then x := 1; elif 2 < 3 then x := 2; else x := 3; fi;",
    "C := Cycle(4);; PlanMotion(C, [\"1\", \"2\"], [\"3\", \"4\"]);;",
    "{a, b} -> a * b;; Maximum([3, 1, 2]);; Set([3, 1, 3]);; Position([1, 2], 2);",
    "while false do od;; Assert(true);; x := 2^-1;; y := x / 3;;",
]

TOKENS = ["x", "y", "L", "f", "G", ":=", ";", ";;", "(", ")", "[", "]", "{", "}", ",", ".", "..", "...",
          "+", "-", "*", "/", "^", "mod", "=", "<>", "<", "<=", ">", ">=", "in", "and", "or", "not",
          "->", "if", "then", "elif", "else", "fi", "for", "do", "od", "while", "repeat", "until",
          "function", "local", "return", "end", "break", "continue", "rec", "graph", "segment", "add",
          "hanging", "edge", "stretch", "close", "cycle", "vertex", "true", "false", "fail", "0", "1",
          "2", "10", "\"s\"", "\"", "#", "\n", "Print", "Length", "List", "Star", "Motion", "Sum",
          "IsBound", "Unbind", "Assert", "Error", "last", "quit", "Graph", "Segment", "AddEdge",
          "BettiNumber", "Comm", "FreeGroup", "Vertices", "$", "@", "\\", "'"]


def check(src: str) -> None:
    s = Session(out=io.StringIO(), file_access=False, max_steps=20000, max_seconds=5)
    for run in (s.run, s.run_interactive):
        try:
            run(src)
        except BraidlangError as e:
            assert e.line >= 1 and e.column >= 1, (src, e.formatted())
            assert e.formatted().startswith(f"{e.file}:{e.line}:{e.column}: error: ")
    s.is_complete(src)


settings_ = settings(max_examples=150, deadline=None, derandomize=True,
                     suppress_health_check=[HealthCheck.too_slow])


@settings_
@given(st.lists(st.sampled_from(TOKENS), max_size=40).map(" ".join))
def test_random_token_streams(src):
    check(src)


@settings_
@given(st.text(alphabet=st.characters(codec="utf-8"), max_size=60))
def test_random_text(src):
    check(src)


@st.composite
def mutated(draw):
    src = draw(st.sampled_from(SEEDS))
    for _ in range(draw(st.integers(1, 4))):
        kind = draw(st.sampled_from(["delete", "insert", "duplicate", "swap"]))
        if not src:
            break
        i = draw(st.integers(0, len(src) - 1))
        j = draw(st.integers(i, min(len(src), i + 8)))
        if kind == "delete":
            src = src[:i] + src[j:]
        elif kind == "insert":
            src = src[:i] + " " + draw(st.sampled_from(TOKENS)) + " " + src[i:]
        elif kind == "duplicate":
            src = src[:j] + src[i:j] + src[j:]
        else:
            k = draw(st.integers(0, len(src) - 1))
            a, b = sorted((i, k))
            src = src[:a] + src[b:b + 1] + src[a + 1:b] + src[a:a + 1] + src[b + 1:]
    return src


@settings(max_examples=300, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(mutated())
def test_mutated_scripts(src):
    check(src)


def test_seeds_run():
    for src in SEEDS:
        Session(out=io.StringIO()).run(src)


def test_pathological_inputs():
    for src in ["(" * 5000 + "1" + ")" * 5000 + ";", "[" * 3000, "x := " + "-" * 5000 + "1;",
                "f := function() return f(); end;; f();", "L := [];; L[10^9] := 1;",
                "x := " + " + ".join(["1"] * 20000) + ";", "\x00", "\"\\", "# only a comment",
                "Print(" + ", ".join(["1"] * 2000) + ");", "rec(" + "a := rec(" * 300 + ")" * 301 + ";"]:
        check(src)


@st.composite
def step_lists(draw):
    """Random sequences of the paper's steps on a small pool of vertex names."""
    names = ["a", "b", "c", "d", "e", "v", "1", "2"]
    steps = []
    for _ in range(draw(st.integers(1, 8))):
        kind = draw(st.sampled_from(["segment", "add hanging edge", "stretch hanging edge",
                                     "close cycle", "add edge", "add vertex"]))
        if kind == "segment":
            k = draw(st.integers(1, 3))
            args = draw(st.lists(st.sampled_from(names), min_size=k, max_size=k))
        elif kind == "add vertex":
            args = [draw(st.sampled_from(names))]
        else:
            args = draw(st.lists(st.sampled_from(names), min_size=2, max_size=2))
        steps.append((kind, args))
    return steps


@settings(max_examples=200, deadline=None, derandomize=True)
@given(step_lists())
def test_graph_block_equals_the_library_steps(steps):
    """A graph block and the Graph methods agree, value or error."""
    from braidlang.graph import Graph, GraphError
    method = {"segment": "add_segment", "add hanging edge": "add_hanging_edge",
              "stretch hanging edge": "stretch_hanging_edge", "close cycle": "close_cycle",
              "add edge": "add_edge", "add vertex": "add_vertex"}
    G, expected_error = Graph.empty(), None
    for i, (kind, args) in enumerate(steps):
        try:
            G = getattr(G, method[kind])(*args)
        except GraphError as e:
            expected_error = (i, str(e))
            break
    src = "G := graph\n" + "".join(f"  {kind} {' - '.join(args)};\n" for kind, args in steps) + "end;"
    s = Session(out=io.StringIO())
    if expected_error is None:
        assert s.run(src) == G
    else:
        try:
            s.run(src, "g.brd")
        except BraidlangError as e:
            assert e.message == expected_error[1]
            assert e.line == expected_error[0] + 2 and e.column == 3
        else:
            raise AssertionError("the block should have failed")


# ----------------------------------------- arithmetic against Python's own
from fractions import Fraction  # noqa: E402

PREC = {"+": 1, "-": 1, "*": 2, "/": 2, "mod": 2, "neg": 3, "^": 4, "num": 9}


def exprs():
    leaf = st.integers(0, 12).map(lambda n: ("num", n))

    def extend(children):
        return st.one_of(
            st.tuples(st.sampled_from(["+", "-", "*", "/", "mod"]), children, children),
            st.tuples(st.just("neg"), children),
            st.tuples(st.just("^"), children, st.integers(-3, 3).map(lambda n: ("num", n))))
    return st.recursive(leaf, extend, max_leaves=8)


def show(e) -> str:
    """e with the fewest parentheses GAP's precedence allows."""
    kind = e[0]
    if kind == "num":
        return str(e[1])
    if kind == "neg":
        inner = show(e[1])
        return "- " + (inner if PREC[e[1][0]] >= PREC["neg"] else f"({inner})")
    if kind == "^":
        base = show(e[1]) if e[1][0] == "num" else f"({show(e[1])})"
        k = e[2][1]
        return f"{base}^{k}" if k >= 0 else f"{base}^-{-k}"
    op, a, b = e
    left = show(a) if PREC[a[0]] >= PREC[op] else f"({show(a)})"
    right = show(b) if PREC[b[0]] > PREC[op] else f"({show(b)})"
    return f"{left} {op} {right}"


class Undefined(Exception):
    pass


def value(e) -> Fraction:
    """GAP's semantics: exact rationals, mod is non-negative (of a rational too)."""
    kind = e[0]
    if kind == "num":
        return Fraction(e[1])
    if kind == "neg":
        return -value(e[1])
    if kind == "^":
        x, k = value(e[1]), e[2][1]
        if x == 0 and k < 0:
            raise Undefined
        return x ** k
    op, a, b = e
    x, y = value(a), value(b)
    if op == "+":
        return x + y
    if op == "-":
        return x - y
    if op == "*":
        return x * y
    if op == "/":
        if y == 0:
            raise Undefined
        return x / y
    if y.denominator != 1 or y == 0:
        raise Undefined
    m = abs(int(y))
    try:  # GAP: p/q mod m is the residue x with q*x = p mod m
        return Fraction(x.numerator * pow(x.denominator, -1, m) % m)
    except ValueError:  # q not invertible modulo m
        raise Undefined from None


@settings(max_examples=300, deadline=None, derandomize=True)
@given(exprs())
def test_arithmetic_and_precedence_agree_with_python(e):
    src = show(e) + ";"
    s = Session(out=io.StringIO())
    try:
        expected = value(e)
    except Undefined:
        try:
            s.run(src)
        except BraidlangError as err:
            assert err.line == 1 and err.column >= 1
            return
        raise AssertionError(f"{src} should fail")
    got = s.run(src)
    assert Fraction(got) == expected, src
    assert type(got) is (int if expected.denominator == 1 else Fraction), src


# ------------------------------------ the one-regex lexer against lark's own
_REFERENCE = []


def _reference_parse(src):
    """Parse with lark's contextual lexer (the reference for BrdLexer)."""
    from lark import Lark
    from braidlang.language import parser as P
    if not _REFERENCE:
        _REFERENCE.append(Lark(P.grammar_text(), start="program", parser="lalr", lexer="contextual",
                               propagate_positions=True, maybe_placeholders=True))
    saved = P._PARSER
    P._PARSER = _REFERENCE[0]
    try:
        return _outcome(src)
    finally:
        P._PARSER = saved


def _outcome(src):
    from braidlang.language.parser import parse
    try:
        return ("ok", repr(parse(src, "f.brd")))
    except BraidlangError as e:
        return ("error", e.line, e.column, e.message)


@settings(max_examples=300, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(st.lists(st.sampled_from(TOKENS), max_size=30).map(" ".join), mutated(),
                 st.text(alphabet=st.sampled_from(list("ab1 :=;.-\"#\n[](){}+*^<>")), max_size=30)))
def test_brd_lexer_agrees_with_larks_contextual_lexer(src):
    """The same programs parse, to the same AST.  (Wrong input may be reported
    one character apart: lark splits '->' into '-' '>' where '->' cannot
    follow, BrdLexer reports the '->' itself.)"""
    mine, ref = _outcome(src), _reference_parse(src)
    assert mine[0] == ref[0]
    if mine[0] == "ok":
        assert mine == ref
    else:
        assert mine[1] == ref[1] and abs(mine[2] - ref[2]) <= 2, (mine, ref)


def test_brd_lexer_agrees_on_the_seeds_and_stdlib():
    from braidlang.session import stdlib_dir
    for src in SEEDS + [f.read_text() for f in stdlib_dir().glob("*.brd")]:
        assert _outcome(src) == _reference_parse(src)

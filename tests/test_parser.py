"""The grammar and the AST: every construct parses to the right nodes with the
right spans, GAP's precedence, and every syntax error is a BraidlangError with
a position and a readable 'expected ...'."""
import pytest

from braidlang.errors import BraidlangError
from braidlang.language import ast as A
from braidlang.language.parser import get_parser, is_complete, parse


def expr(src):
    stmt = parse(src + ";").body[0]
    assert isinstance(stmt, A.ExprStmt)
    return stmt.expr


def show(e):
    """A compact prefix form of an expression, to check precedence."""
    if isinstance(e, A.Int):
        return str(e.value)
    if isinstance(e, A.Name):
        return e.id
    if isinstance(e, A.BinOp):
        return f"({e.op} {show(e.left)} {show(e.right)})"
    if isinstance(e, A.Compare):
        return f"({e.op} {show(e.left)} {show(e.right)})"
    if isinstance(e, A.UnaryOp):
        return f"(neg {show(e.operand)})" if e.op == "-" else f"(pos {show(e.operand)})"
    if isinstance(e, A.And):
        return f"(and {show(e.left)} {show(e.right)})"
    if isinstance(e, A.Or):
        return f"(or {show(e.left)} {show(e.right)})"
    if isinstance(e, A.Not):
        return f"(not {show(e.operand)})"
    if isinstance(e, A.Call):
        return f"{show(e.func)}(" + ",".join(show(a) for a in e.args) + ")"
    if isinstance(e, A.Index):
        return f"{show(e.obj)}[{show(e.index)}]"
    if isinstance(e, A.Attr):
        return f"{show(e.obj)}.{e.name}"
    return type(e).__name__


@pytest.mark.parametrize("src, tree", [
    ("1 + 2 * 3", "(+ 1 (* 2 3))"),
    ("1 - 2 - 3", "(- (- 1 2) 3)"),
    ("2 * 3 mod 4", "(mod (* 2 3) 4)"),
    ("-2 ^ 2", "(neg (^ 2 2))"),
    ("2 ^ -1", "(^ 2 (neg 1))"),
    ("a * -b", "(* a (neg b))"),
    ("a ^ b * c", "(* (^ a b) c)"),
    ("not a = b", "(not (= a b))"),
    ("a = 1 and b < 2 or c", "(or (and (= a 1) (< b 2)) c)"),
    ("a or b and c", "(or a (and b c))"),
    ("x in L and y <> 3", "(and (in x L) (<> y 3))"),
    ("f(1)[2].a", "f(1)[2].a"),
    ("-f(x)^2", "(neg (^ f(x) 2))"),
    ("a <= b + 1", "(<= a (+ b 1))"),
    ("(a + b) * c", "(* (+ a b) c)"),
])
def test_precedence(src, tree):
    assert show(expr(src)) == tree


@pytest.mark.parametrize("src", ["2^3^4;", "a = b = c;", "a < b < c;", "x := 1 := 2;"])
def test_non_associative_power_and_comparison(src):
    with pytest.raises(BraidlangError) as e:
        parse(src)
    assert "expected" in e.value.message


def test_power_error_names_non_associativity():
    with pytest.raises(BraidlangError) as e:
        parse("Print(2^3^2);")
    assert "not associative" in e.value.message and e.value.column == 10


def test_statements_and_spans():
    prog = parse("x := 1;\nif x = 1 then\n  y := [1..3];;\nelif x = 2 then y := 2; else y := 3; fi;\n"
                 "for i in y do continue; od;\nwhile false do break; od;\nrepeat x := x + 1; until x > 3;\n"
                 "f := function(a, b) local c; c := a; return c; end;\nquit;", "s.brd")
    kinds = [type(s).__name__ for s in prog.body]
    assert kinds == ["Assign", "If", "For", "While", "Repeat", "Assign", "Quit"]
    iff = prog.body[1]
    assert len(iff.branches) == 2 and iff.orelse is not None
    assert iff.branches[0][1][0].silent is True          # y := [1..3];;
    assert (iff.span.file, iff.span.line, iff.span.column) == ("s.brd", 2, 1)
    f = prog.body[5].value
    assert isinstance(f, A.FuncExpr) and f.params == ["a", "b"] and f.locals == ["c"]
    assert f.name == "f"
    assert isinstance(prog.body[2].body[0], A.Continue)
    assert isinstance(prog.body[3].body[0], A.Break)


def test_literals():
    e = expr('[1, "a\\n\\"b", true, false, fail, rec(a := 1, b := [])]')
    assert isinstance(e, A.ListExpr)
    kinds = [type(x).__name__ for x in e.items]
    assert kinds == ["Int", "Str", "Bool", "Bool", "FailLit", "RecordExpr"]
    assert e.items[1].value == 'a\n"b'
    assert [k for k, _ in e.items[5].fields] == ["a", "b"]
    r = expr("[1, 3 .. 11]")
    assert isinstance(r, A.RangeExpr) and r.second.value == 3 and r.last.value == 11
    r = expr("[a .. b]")
    assert isinstance(r, A.RangeExpr) and r.second is None
    assert expr("[]").items == []
    assert expr("12345678901234567890123").value == 12345678901234567890123


def test_lambdas_and_variadic():
    e = expr("x -> x + 1")
    assert isinstance(e, A.FuncExpr) and e.is_lambda and e.params == ["x"]
    e = expr("{x, y} -> x * y")
    assert e.params == ["x", "y"]
    e = expr("{} -> 1")
    assert e.params == []
    e = expr("function(a, rest...) return rest; end")
    assert e.variadic and e.params == ["a", "rest"]
    e = expr("List(L, x -> x^2)")
    assert isinstance(e.args[1], A.FuncExpr)


def test_postfix_forms():
    assert isinstance(expr("L{[1, 2]}"), A.SubList)
    assert isinstance(expr('r.("a")'), A.DynAttr)
    assert isinstance(expr("F.1"), A.Attr) and expr("F.1").name == "1"
    assert isinstance(expr("f()"), A.Call) and expr("f()").args == []


def test_graph_block():
    prog = parse("G := graph\n  segment a - v - b;\n  add hanging edge v - c;\n  stretch hanging edge c - d;\n"
                 "  close cycle a - d;\n  add edge b - d;\n  add vertex 7;\n  segment \"x y\" - 1;\nend;")
    g = prog.body[0].value
    assert isinstance(g, A.GraphBlock)
    assert [(s.kind, s.names) for s in g.steps] == [
        ("segment", ["a", "v", "b"]), ("add_hanging_edge", ["v", "c"]),
        ("stretch_hanging_edge", ["c", "d"]), ("close_cycle", ["a", "d"]),
        ("add_edge", ["b", "d"]), ("add_vertex", ["7"]), ("segment", ["x y", "1"])]
    assert g.steps[1].span.line == 3


def test_step_words_are_not_reserved_outside_blocks():
    prog = parse("segment := 1; edge := 2; cycle := edge + segment; add := [close, stretch, hanging];")
    assert [s.target.id for s in prog.body] == ["segment", "edge", "cycle", "add"]


def test_assignment_targets():
    prog = parse("L[1] := 2; r.a := 3; L{[1]} := [4]; r.(\"b\") := 5; L[1][2] := 6;")
    assert [type(s.target).__name__ for s in prog.body] == ["Index", "Attr", "SubList", "DynAttr", "Index"]
    with pytest.raises(BraidlangError) as e:
        parse("f(x) := 1;")
    assert "cannot assign" in e.value.message and e.value.column == 1


@pytest.mark.parametrize("src, message, line, col", [
    ("x := ;", "expected an expression but found ';'", 1, 6),
    ("x := 1 2;", "expected ';' but found '2'", 1, 8),
    ("if x then y := 1; od;", "expected 'elif', 'else' or 'fi' but found 'od'", 1, 19),
    ("f(1,;", "expected an expression but found ';'", 1, 5),
    ("x := f(1;", "expected ',' or ')' but found ';'", 1, 9),
    ("for in L do od;", "expected 'in' but found 'L'", 1, 8),
    ("graph segment a - ; end;", "expected a vertex name but found ';'", 1, 19),
    ("graph foo; end;", "expected 'add', 'close', 'end', 'segment' or 'stretch' but found 'foo'", 1, 7),
    ('x := "abc', "unterminated string", 1, 6),
    ("x := $;", "unexpected character '$'", 1, 6),
    ("rec(a := 1, a := 2);", "record field 'a' is given twice", 1, 18),
    ("function(a, a) end;", "declared twice", 1, 1),
    ("x := 1\ny := 2;", "expected ';' but found 'y'", 2, 1),
    ("x == 1;", "write = to compare and := to assign", 1, 4),
    ("x != 1;", "write <> for 'not equal'", 1, 3),
    ("x := 'a';", "strings are written in double quotes", 1, 6),
    ("x := a && b;", "write 'and'", 1, 8),
    ("x := a || b;", "write 'or'", 1, 8),
])
def test_syntax_errors(src, message, line, col):
    with pytest.raises(BraidlangError) as e:
        parse(src, "f.brd")
    err = e.value
    assert message in err.message
    assert (err.file, err.line, err.column) == ("f.brd", line, col)
    text = err.formatted()
    assert text.startswith(f"f.brd:{line}:{col}: error: ")
    assert text.splitlines()[2].index("^") == col - 1


def test_error_at_end_of_input_points_after_the_text():
    with pytest.raises(BraidlangError) as e:
        parse("x := 1", "f.brd")
    assert e.value.message == "expected ';' but found end of input"
    assert (e.value.line, e.value.column) == (1, 7)


def test_is_complete():
    assert is_complete("x := 1;")
    assert is_complete("")
    assert is_complete("# just a comment")
    assert not is_complete("x := 1")
    assert not is_complete("if x then")
    assert not is_complete("f := function(a)\n  return a;")
    assert not is_complete("G := graph segment a - b;")
    assert not is_complete("L := [1, 2,")
    assert is_complete("f := function(a)\n  return a;\nend;")
    assert is_complete("1 +* 2;")          # already wrong: the REPL reports it
    assert is_complete("x := $;")


def test_grammar_has_no_conflicts_and_is_lalr():
    p = get_parser()
    assert p.options.parser == "lalr"
    # lark raises GrammarError for conflicts when it builds the tables: building it is the check
    from lark import Lark
    from braidlang.language.parser import grammar_text
    Lark(grammar_text(), start="program", parser="lalr")


def test_comments_and_whitespace():
    prog = parse("# a comment\nx := 1; # trailing\n\n\t y := 2;")
    assert [s.target.id for s in prog.body] == ["x", "y"]
    assert prog.body[1].span.line == 4


def test_nesting_limit():
    parse("x := " + "-" * 900 + "1;")                         # deep but fine
    with pytest.raises(BraidlangError) as e:
        parse("x := " + "-" * 1200 + "1;", "deep.brd")
    assert e.value.message == "the input is nested too deeply (more than 1000 levels)"
    assert e.value.file == "deep.brd" and e.value.line == 1
    # parentheses alone add no levels
    parse("x := " + "(" * 3000 + "1" + ")" * 3000 + ";")


def test_keywords_of_the_graph_block_only_there():
    # 'segment', 'add', ... are names outside a block, keywords inside
    prog = parse("add := 1; G := graph add edge a - b; end;")
    assert prog.body[0].target.id == "add"
    assert prog.body[1].value.steps[0].kind == "add_edge"
    # 'graph' itself is reserved where an expression may start
    with pytest.raises(BraidlangError):
        parse("graph := 1;")

"""Parse braidlang source into the AST of :mod:`braidlang.language.ast`.

The grammar (``grammar/braidlang.lark``, shipped as ``braidlang.grammar``) is an
LALR(1) grammar; the parser tables are cached in the user's cache directory so
start-up stays fast.  Syntax errors become :class:`BraidlangError` with the
position and what was expected, in words.

>>> prog = parse("L := [1..3];; Print(L[2]);", "demo.brd")
>>> [type(s).__name__ for s in prog.body], prog.body[0].silent
(['Assign', 'ExprStmt'], True)
>>> try:
...     parse("x := ;", "demo.brd")
... except BraidlangError as e:
...     print(e.message)
expected an expression but found ';'
"""
from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Sequence

import zlib

if "regex" not in sys.modules:
    # lark imports the third-party `regex` module when it is installed, which
    # costs start-up time and is not needed by this grammar: hide it meanwhile
    sys.modules["regex"] = None  # type: ignore[assignment]
    try:
        import lark  # noqa: F401
    finally:
        del sys.modules["regex"]
import re

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken
from lark.lexer import Lexer

from ..errors import BraidlangError
from . import ast as A

_PARSER: Lark | None = None


def grammar_text() -> str:
    """The grammar, from the installed package or the source checkout."""
    try:
        from importlib.resources import files
        return files("braidlang.grammar").joinpath("braidlang.lark").read_text(encoding="utf-8")
    except (ModuleNotFoundError, FileNotFoundError, OSError):
        # a source checkout where braidlang.grammar is not mapped to grammar/
        path = Path(__file__).resolve().parents[2] / "grammar" / "braidlang.lark"
        return path.read_text(encoding="utf-8")


def _cache_file(text: str) -> str | bool:
    """A cache file in the user's cache dir; True (lark's temp dir) if it is not writable."""
    import lark
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    d = os.path.join(base, "braidlang")
    try:
        os.makedirs(d, exist_ok=True)
        if not os.access(d, os.W_OK):
            return True
    except OSError:
        return True
    h = f"{zlib.crc32(text.encode()):08x}"  # lark checks its own sha256 inside the file
    return os.path.join(d, f"grammar-{h}-lark{lark.__version__}-py{sys.version_info[0]}{sys.version_info[1]}.cache")


class BrdLexer(Lexer):
    """One compiled regular expression for the whole language, contextual like
    lark's own lexer: a word is a keyword only where the parser accepts that
    keyword (so 'segment' or 'edge' are names outside a graph block).

    lark's contextual lexer compiles one large pattern per parser state on
    first use, about 40 ms for a typical script; this lexer compiles one.
    """

    __future_interface__ = 2
    _master = None

    def __init__(self, conf):
        self.terminals_by_name = conf.terminals_by_name
        self.keywords: dict[str, str] = {}      # "if" -> "IF"
        self.symbols: dict[str, str] = {}       # ":=" -> "__ANON_0"
        for t in conf.terminals:
            if t.pattern.type == "str":
                v = t.pattern.value
                (self.keywords if v[:1].isalpha() else self.symbols)[v] = t.name
        if BrdLexer._master is None:
            syms = sorted(self.symbols, key=len, reverse=True)
            BrdLexer._master = re.compile(
                r"(?P<ws>[ \t\f\r\n]+|#[^\n]*)|(?P<name>[A-Za-z_][A-Za-z0-9_]*)|(?P<num>[0-9]+)"
                r'|(?P<str>"(?:\\.|[^"\\\n])*")|(?P<sym>' + "|".join(re.escape(x) for x in syms) + ")")

    def lex(self, lexer_state, parser_state):
        text = lexer_state.text
        text = text.text if hasattr(text, "text") else text
        match = BrdLexer._master.match
        kw, syms = self.keywords, self.symbols
        pos, line, line_start, n = 0, 1, 0, len(text)
        states = parser_state.parse_conf.states
        while pos < n:
            m = match(text, pos)
            if m is None:
                acc = set(states[parser_state.position])
                raise UnexpectedCharacters(text, pos, line, pos - line_start + 1, allowed=acc,
                                           state=parser_state, terminals_by_name=self.terminals_by_name)
            kind = m.lastgroup
            value = m.group()
            end = m.end()
            if kind == "ws":
                nl = value.count("\n")
                if nl:
                    line += nl
                    line_start = pos + value.rindex("\n") + 1
                pos = end
                continue
            if kind == "name":
                ttype = kw.get(value)
                if ttype is None or (ttype not in states[parser_state.position]
                                     and "NAME" in states[parser_state.position]):
                    ttype = "NAME"
            elif kind == "num":
                ttype = "NUMBER"
            elif kind == "str":
                ttype = "STRING"
            else:
                ttype = syms[value]
            col = pos - line_start + 1
            yield Token(ttype, value, pos, line, col, line, col + len(value), end)
            pos = end


def get_parser() -> Lark:
    global _PARSER
    if _PARSER is None:
        text = grammar_text()
        kw = dict(start="program", parser="lalr", propagate_positions=True, maybe_placeholders=True)
        try:
            _PARSER = Lark(text, cache=_cache_file(text), lexer=BrdLexer, **kw)
        except Exception:  # a corrupt or unreadable cache must not stop the language
            _PARSER = Lark(text, lexer=BrdLexer, **kw)
    return _PARSER


# ------------------------------------------------------------------ the AST
_OCTAL = re.compile(r"[0-7]{3}")
_HEX = re.compile(r"0x[0-9A-Fa-f]{2}")


def _unescape(s: str) -> str:
    r"""The text of a string literal, with GAP's special character sequences:
    \n \t \r \b \" \' \\, \c (flush: no character), \XYZ (three octal digits,
    X * 64 + Y * 8 + Z mod 256), \0xYZ (two hexadecimal digits); for any other
    character the backslash is dropped.

    >>> [ord(c) for c in _unescape(r"\033\0x41\c\q\0")]
    [27, 65, 113, 0]
    """
    out = []
    i = 0
    esc = {"n": "\n", "t": "\t", "r": "\r", '"': '"', "\\": "\\", "b": "\b", "'": "'", "0": "\0",
           "c": ""}
    while i < len(s):
        c = s[i]
        if c == "\\" and i + 1 < len(s):
            if _HEX.match(s, i + 1):
                out.append(chr(int(s[i + 3:i + 5], 16)))
                i += 5
            elif _OCTAL.match(s, i + 1):
                out.append(chr(int(s[i + 1:i + 4], 8) % 256))
                i += 4
            else:
                out.append(esc.get(s[i + 1], s[i + 1]))
                i += 2
        else:
            out.append(c)
            i += 1
    return "".join(out)


class _ToAST(Transformer):
    """lark tree -> AST nodes; every node gets the span of its rule."""

    def __init__(self, file: str, lines: Sequence[str] | None = None):
        super().__init__()
        self.file = file
        self.lines = lines

    def _span(self, meta) -> A.Span:
        if getattr(meta, "empty", True):
            return A.Span(self.file, 0, 0, 0, 0, self.lines)
        return A.Span(self.file, meta.line, meta.column, meta.end_line, meta.end_column, self.lines)

    def _tspan(self, t: Token) -> A.Span:
        return A.Span(self.file, t.line, t.column, t.end_line, t.end_column, self.lines)

    # ---- program and statements
    @v_args(meta=True)
    def program(self, meta, children):
        return A.Program(self._span(meta), list(children))

    @v_args(meta=True)
    def block(self, meta, children):
        return list(children)

    def terminator(self, children):
        return children[0]

    @v_args(meta=True)
    def statement(self, meta, children):
        node, term = children
        if isinstance(node, (A.Assign, A.ExprStmt)):
            node.silent = term.type == "DSEMI"
        return node

    @v_args(meta=True)
    def empty_stmt(self, meta, children):
        return A.Empty(self._span(meta))

    @v_args(meta=True)
    def assignment(self, meta, children):
        target, value = children
        span = self._span(meta)
        if not isinstance(target, (A.Name, A.Index, A.Attr, A.DynAttr, A.SubList)):
            raise _SyntaxAt("cannot assign to this expression: the left side of ':=' must be a "
                            "name, L[i], L{I} or r.name", target.span)
        if isinstance(value, A.FuncExpr) and not value.name:
            if isinstance(target, A.Name):
                value.name = target.id
            elif isinstance(target, A.Attr):
                value.name = target.name
        return A.Assign(span, target, value)

    @v_args(meta=True)
    def expr_stmt(self, meta, children):
        return A.ExprStmt(self._span(meta), children[0])

    @v_args(meta=True)
    def if_stmt(self, meta, children):
        cond, body, *rest = children
        branches = [(cond, body)]
        orelse = None
        for c in rest:
            if c is None:
                continue
            if c[0] == "elif":
                branches.append((c[1], c[2]))
            else:
                orelse = c[1]
        return A.If(self._span(meta), branches, orelse)

    def elif_clause(self, children):
        return ("elif", children[0], children[1])

    def else_clause(self, children):
        return ("else", children[0])

    @v_args(meta=True)
    def for_stmt(self, meta, children):
        var, it, body = children
        _not_a_keyword(var, self._tspan(var))
        return A.For(self._span(meta), str(var), it, body)

    @v_args(meta=True)
    def while_stmt(self, meta, children):
        return A.While(self._span(meta), children[0], children[1])

    @v_args(meta=True)
    def repeat_stmt(self, meta, children):
        return A.Repeat(self._span(meta), children[0], children[1])

    @v_args(meta=True)
    def break_stmt(self, meta, children):
        return A.Break(self._span(meta))

    @v_args(meta=True)
    def continue_stmt(self, meta, children):
        return A.Continue(self._span(meta))

    @v_args(meta=True)
    def return_stmt(self, meta, children):
        return A.Return(self._span(meta), children[0] if children else None)

    @v_args(meta=True)
    def quit_stmt(self, meta, children):
        return A.Quit(self._span(meta))

    # ---- expressions
    @v_args(meta=True)
    def int_(self, meta, children):
        from .values import parse_int
        return A.Int(self._span(meta), parse_int(children[0]))

    @v_args(meta=True)
    def string(self, meta, children):
        return A.Str(self._span(meta), _unescape(str(children[0])[1:-1]))

    @v_args(meta=True)
    def true(self, meta, children):
        return A.Bool(self._span(meta), True)

    @v_args(meta=True)
    def false(self, meta, children):
        return A.Bool(self._span(meta), False)

    @v_args(meta=True)
    def fail(self, meta, children):
        return A.FailLit(self._span(meta))

    @v_args(meta=True)
    def name(self, meta, children):
        tok = children[0]
        _not_a_keyword(tok, self._span(meta))
        return A.Name(self._span(meta), str(tok))

    def args(self, children):
        return list(children)

    @v_args(meta=True)
    def list_(self, meta, children):
        # GAP's list with holes: an empty entry ([1,,3], [,2]) is None here, a
        # hole when evaluated; holes at the end are dropped ([1,] = [1], as in GAP)
        items = list(children)
        while items and items[-1] is None:
            items.pop()
        return A.ListExpr(self._span(meta), items)

    @v_args(meta=True)
    def range1(self, meta, children):
        return A.RangeExpr(self._span(meta), children[0], None, children[1])

    @v_args(meta=True)
    def range2(self, meta, children):
        return A.RangeExpr(self._span(meta), children[0], children[1], children[2])

    def field_name(self, children):
        return str(children[0])

    def field(self, children):
        return (children[0], children[1])

    def fields(self, children):
        return list(children)

    @v_args(meta=True)
    def record(self, meta, children):
        fields = children[0] or []
        seen = set()
        for name, value in fields:
            if name in seen:
                raise _SyntaxAt(f"record field {name!r} is given twice", value.span)
            seen.add(name)
        return A.RecordExpr(self._span(meta), fields)

    def params(self, children):
        for c in children:
            if c.type == "NAME":
                _not_a_keyword(c, self._tspan(c))
        names = [str(c) for c in children if c.type == "NAME"]
        variadic = any(c.type == "DOTS" for c in children)
        return (names, variadic)

    def locals(self, children):
        for c in children:
            if c.type == "NAME":
                _not_a_keyword(c, self._tspan(c))
        return [str(c) for c in children if c.type == "NAME"]

    @v_args(meta=True)
    def function(self, meta, children):
        params, *locs, body = children
        names, variadic = params if params is not None else ([], False)
        loc = [x for group in locs for x in group]
        span = self._span(meta)
        self._check_names(names + loc, span)
        _check_jumps(body)
        return A.FuncExpr(span, names, variadic, loc, body)

    def _check_names(self, names, span):
        seen = set()
        for n in names:
            if n in seen:
                raise _SyntaxAt(f"name {n!r} is declared twice (parameters and locals must be distinct)", span)
            seen.add(n)

    @v_args(meta=True)
    def lambda1(self, meta, children):
        name, body = children
        _not_a_keyword(name, self._tspan(name))
        span = self._span(meta)
        return A.FuncExpr(span, [str(name)], False, [], [A.Return(body.span, body)], is_lambda=True)

    @v_args(meta=True)
    def lambdan(self, meta, children):
        params, body = children
        names, variadic = params if params is not None else ([], False)
        span = self._span(meta)
        self._check_names(names, span)
        return A.FuncExpr(span, names, variadic, [], [A.Return(body.span, body)], is_lambda=True)

    def _bin(op):
        @v_args(meta=True)
        def f(self, meta, children):
            return A.BinOp(self._span(meta), op, children[0], children[1])
        return f

    add = _bin("+")
    sub = _bin("-")
    mul = _bin("*")
    div = _bin("/")
    mod = _bin("mod")
    pow_ = _bin("^")

    def _cmp(op):
        @v_args(meta=True)
        def f(self, meta, children):
            return A.Compare(self._span(meta), op, children[0], children[1])
        return f

    eq = _cmp("=")
    ne = _cmp("<>")
    lt = _cmp("<")
    le = _cmp("<=")
    gt = _cmp(">")
    ge = _cmp(">=")
    in_ = _cmp("in")

    @v_args(meta=True)
    def neg(self, meta, children):
        return A.UnaryOp(self._span(meta), "-", children[0])

    @v_args(meta=True)
    def pos(self, meta, children):
        return A.UnaryOp(self._span(meta), "+", children[0])

    @v_args(meta=True)
    def and_(self, meta, children):
        return A.And(self._span(meta), children[0], children[1])

    @v_args(meta=True)
    def or_(self, meta, children):
        return A.Or(self._span(meta), children[0], children[1])

    @v_args(meta=True)
    def not_(self, meta, children):
        return A.Not(self._span(meta), children[0])

    @v_args(meta=True)
    def index(self, meta, children):
        return A.Index(self._span(meta), children[0], children[1])

    @v_args(meta=True)
    def sublist(self, meta, children):
        return A.SubList(self._span(meta), children[0], children[1])

    @v_args(meta=True)
    def attr(self, meta, children):
        span = self._span(meta)
        if isinstance(children[0], A.Int) and children[1].isdigit():
            self._check_decimal(span)
        return A.Attr(span, children[0], children[1])

    def _check_decimal(self, span: A.Span) -> None:
        """``1.5`` lexes as the integer 1, '.', the component name 5: no record
        access was meant there, so say what the language has instead."""
        if self.lines is None or span.line != span.end_line or not 1 <= span.line <= len(self.lines):
            return
        text = self.lines[span.line - 1][span.column - 1:span.end_column - 1]
        if _DECIMAL.fullmatch(text):
            raise _SyntaxAt(f"decimal numbers are not part of the language: write {_exact(text)} "
                            "(numbers are exact integers and rationals)", span)

    @v_args(meta=True)
    def dynattr(self, meta, children):
        return A.DynAttr(self._span(meta), children[0], children[1])

    @v_args(meta=True)
    def call(self, meta, children):
        return A.Call(self._span(meta), children[0], children[1] or [])

    # ---- the graph construction block
    @v_args(meta=True)
    def graph_block(self, meta, children):
        return A.GraphBlock(self._span(meta), list(children))

    def vname(self, children):
        t = children[0]
        s = str(t)
        return _unescape(s[1:-1]) if t.type == "STRING" else s

    def _step(kind):
        @v_args(meta=True)
        def f(self, meta, children):
            names = [c for c in children if not (isinstance(c, Token) and c.type == "SEMI")]
            return A.GraphStep(self._span(meta), kind, names)
        return f

    step_segment = _step("segment")
    step_add_hanging_edge = _step("add_hanging_edge")
    step_stretch_hanging_edge = _step("stretch_hanging_edge")
    step_close_cycle = _step("close_cycle")
    step_add_edge = _step("add_edge")
    step_add_vertex = _step("add_vertex")

    del _bin, _cmp, _step


_DECIMAL = re.compile(r"[0-9]+\.[0-9]+")


def _check_jumps(body: list) -> None:
    """A 'break' or 'continue' of a function body outside every loop of that
    body is a syntax error, as in GAP: it could never reach a loop."""
    for st in body:
        if isinstance(st, (A.Break, A.Continue)):
            word = "break" if isinstance(st, A.Break) else "continue"
            raise _SyntaxAt(f"'{word}' outside a loop: a function cannot {word} the loop "
                            f"that calls it", st.span)
        if isinstance(st, A.If):
            for _cond, block in st.branches:
                _check_jumps(block)
            _check_jumps(st.orelse or [])


def _exact(decimal: str) -> str:
    """The exact number of a decimal as braidlang writes it: "1.5" -> "3/2"."""
    from fractions import Fraction
    q = Fraction(decimal)
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"


# words the grammar reserves; where the parser does not expect one, lark's
# contextual lexer reads it as a name ("fi;" was "Variable: 'fi' must have a
# value"): that is a syntax error
_RESERVED = frozenset(("if", "then", "elif", "else", "fi", "for", "in", "do", "od", "while",
                       "repeat", "until", "function", "local", "return", "end", "break",
                       "continue", "not", "and", "or", "mod", "rec", "true", "false", "fail",
                       "quit", "graph"))
_CLOSER_WORDS = {"end": "a 'function' or a 'graph' block", "fi": "an 'if'",
                 "od": "a 'for' or 'while' loop", "until": "a 'repeat' loop"}


def _not_a_keyword(tok, span: A.Span) -> None:
    word = str(tok)
    if word not in _RESERVED:
        return
    if word in _CLOSER_WORDS:
        raise _SyntaxAt(f"unexpected '{word}': it closes {_CLOSER_WORDS[word]}, but none is open "
                        f"here", span)
    raise _SyntaxAt(f"'{word}' is a keyword and cannot be used as a name here", span)


class _SyntaxAt(Exception):
    def __init__(self, message: str, span: A.Span):
        super().__init__(message)
        self.message = message
        self.span = span


# -------------------------------------------------------- readable messages
_EXPR_START = {"NAME", "NUMBER", "STRING", "LPAR", "LSQB", "LBRACE", "MINUS", "PLUS", "NOT",
               "TRUE", "FALSE", "FAIL", "FUNCTION", "REC", "GRAPH"}
_STMT_START = {"IF", "FOR", "WHILE", "REPEAT", "BREAK", "CONTINUE", "RETURN", "QUIT"}
_WORDS = {"NAME": "a name", "NUMBER": "a number", "STRING": "a string", "SEMI": "';'",
          "DSEMI": "';;'", "$END": "end of input", "DOTS": "'...'"}


def _terminal_text(name: str) -> str:
    if name in _WORDS:
        return _WORDS[name]
    try:
        pat = get_parser().get_terminal(name).pattern
        if pat.type == "str":
            return f"'{pat.value}'"
    except (KeyError, AttributeError):
        pass
    return name.lower()


def _operator_terminals() -> set[str]:
    """Terminals of binary operators and postfix openers (they follow any operand)."""
    ops = {"+", "-", "*", "/", "mod", "^", "=", "<>", "<", "<=", ">", ">=", "in", "and", "or",
           "[", "{", ".", "(", ":="}
    out = set()
    for t in get_parser().terminals:
        if t.pattern.type == "str" and t.pattern.value in ops:
            out.add(t.name)
    return out


def describe_expected(expected: set[str]) -> str:
    """Lark's expected-terminal set in words: "';'", "an expression", ..."""
    exp = set(expected)
    parts: list[str] = []
    if exp & _STMT_START and {"NAME", "NUMBER", "LSQB"} <= exp:
        parts.append("a statement")
        exp -= _STMT_START | _EXPR_START
    elif {"NAME", "NUMBER", "LSQB"} <= exp:
        parts.append("an expression")
        exp -= _EXPR_START
    elif {"NAME", "NUMBER", "STRING"} <= exp:
        parts.append("a vertex name")
        exp -= {"NAME", "NUMBER", "STRING"}
    ops = _operator_terminals()
    found_ops = exp & ops
    if exp - ops or parts:
        exp -= ops  # operators can follow any operand; naming them all helps nobody
    elif len(found_ops) > 3:
        exp -= ops
        parts.append("an operator")
    for name in sorted(exp, key=lambda n: (n not in ("SEMI",), n)):
        if name == "DSEMI" and "SEMI" in exp:
            continue
        parts.insert(0, _terminal_text(name)) if name == "SEMI" else parts.append(_terminal_text(name))
    if not parts:
        return "something else"
    if len(parts) > 5:
        parts = parts[:5] + ["..."]
    return parts[0] if len(parts) == 1 else ", ".join(parts[:-1]) + " or " + parts[-1]


def _found(tok: Token) -> str:
    if tok.type == "$END":
        return "end of input"
    return f"'{tok}'"


def _source_line(source: str, line: int) -> str | None:
    lines = source.splitlines()
    if 1 <= line <= len(lines):
        return lines[line - 1]
    if line == len(lines) + 1:
        return ""
    return None


def _expected(err: UnexpectedToken) -> set[str]:
    """The terminals really acceptable here (LALR's own set includes lookaheads
    of merged states, which would make the message list impossible tokens)."""
    try:
        acc = err.interactive_parser.accepts()
        if acc:
            return set(acc)
    except Exception:
        pass
    return set(err.expected)


def _syntax_error(source: str, file: str, err: UnexpectedInput) -> BraidlangError:
    if isinstance(err, UnexpectedToken):
        tok = err.token
        err.expected = _expected(err)
        if tok.type == "$END":
            # just after the last character: a caret on an empty line past the
            # end of the file would show nothing
            lines = source.splitlines() or [""]
            line = len(lines)
            while line > 1 and not lines[line - 1].strip():
                line -= 1
            col = len(lines[line - 1].rstrip()) + 1
            msg = f"expected {describe_expected(err.expected)} but found end of input"
            opener = _unclosed(err)
            if opener is not None:
                msg += (f" (the '{opener}' at line {opener.line}, column {opener.column} "
                        f"is not closed by '{_CLOSERS[opener.type]}')")
            return BraidlangError(msg, file=file, line=line, column=col,
                                  source_line=_source_line(source, line))
        msg = f"expected {describe_expected(err.expected)} but found {_found(tok)}"
        hint = _hint(source, tok, err.expected)
        opener = _unclosed(err)
        if str(tok) in _CLOSER_WORDS and tok.type in _CLOSED_BY and opener is None:
            # (inside another block, "expected 'fi' but found 'od'" says more)
            msg = f"unexpected '{tok}': it closes {_CLOSER_WORDS[str(tok)]}, but none is open here"
            hint = ""
        if not hint and opener is not None and opener.type == "GRAPH" and "END" in err.expected \
                and _starts_statement(source, tok):
            # a graph block holds only steps: a statement there is the usual sign
            hint = f"is the 'graph' at line {opener.line}, column {opener.column} missing its 'end'?"
        if hint:
            msg += f" ({hint})"
        return BraidlangError(msg, file=file, line=tok.line, column=tok.column,
                              end_line=tok.end_line, end_column=tok.end_column,
                              source_line=_source_line(source, tok.line))
    if isinstance(err, UnexpectedCharacters):
        ch = source[err.pos_in_stream] if 0 <= err.pos_in_stream < len(source) else "?"
        if ch == '"':
            msg = "unterminated string: a string must end with '\"' on the same line"
        elif ch in "!&|'" or (ch == "=" and source[err.pos_in_stream:err.pos_in_stream + 2] == "=="):
            msg = f"unexpected character {ch!r} ({_CHAR_HINTS.get(ch, '')})"
        elif ch.isalnum() or ch == "_":
            allowed = {a for a in (err.allowed or ())}
            msg = f"expected {describe_expected(allowed)} but found '{_word_at(source, err.pos_in_stream)}'" \
                if allowed else f"unexpected '{ch}'"
        else:
            msg = f"unexpected character {ch!r}"
        return BraidlangError(msg, file=file, line=err.line, column=err.column,
                              source_line=_source_line(source, err.line))
    line = getattr(err, "line", 0) or 0
    col = getattr(err, "column", 0) or 0
    return BraidlangError("unexpected end of input", file=file, line=line, column=col,
                          source_line=_source_line(source, line))


_CLOSERS = {"FUNCTION": "end", "GRAPH": "end", "IF": "fi", "FOR": "od", "WHILE": "od",
            "REPEAT": "until", "LPAR": ")", "LSQB": "]", "LBRACE": "}"}
_CLOSED_BY = {"END": ("FUNCTION", "GRAPH"), "FI": ("IF",), "OD": ("FOR", "WHILE"),
              "UNTIL": ("REPEAT",), "RPAR": ("LPAR",), "RSQB": ("LSQB",), "RBRACE": ("LBRACE",)}


def _starts_statement(source: str, tok: Token) -> bool:
    """Whether ``tok`` looks like the start of a statement (``x :=``, ``f(``, ``if``, ...)."""
    if tok.type in _STMT_START:
        return True
    if tok.type != "NAME" and not tok.value.isalpha():
        return False
    rest = source[tok.end_pos:tok.end_pos + 40].lstrip()
    return rest.startswith((":=", "("))


def _unclosed(err: UnexpectedToken) -> Token | None:
    """The innermost block or bracket still open when the input ended.

    The parser's value stack holds what is not reduced yet: a finished block
    or bracket is inside a subtree, so an opener left there without its
    closer after it is open.
    """
    try:
        stack = err.interactive_parser.parser_state.value_stack
    except AttributeError:
        return None
    open_: list[Token] = []
    for v in stack:
        if not isinstance(v, Token):
            continue
        if v.type in _CLOSERS:
            open_.append(v)
        elif v.type in _CLOSED_BY and open_ and open_[-1].type in _CLOSED_BY[v.type]:
            open_.pop()
    return open_[-1] if open_ else None


_CHAR_HINTS = {"!": "write <> for 'not equal' and 'not' for negation",
               "&": "write 'and'", "|": "write 'or'",
               "'": "strings are written in double quotes",
               "=": "write = to compare and := to assign"}


_COMPARISONS = {"=", "<>", "<", "<=", ">", ">=", "in"}
# the text just before a token ends in the word 'local'
_LOCAL_BEFORE = re.compile(r"(?<![A-Za-z0-9_])local\s*$")
# the text just before a token ends in a decimal: "1.5" (then 'e3'), "2." (then ';')
_DECIMAL_BEFORE = re.compile(r"(?<![A-Za-z0-9_.])[0-9]*\.[0-9]*$")


def _hint(source: str, tok: Token, expected: set[str] = frozenset()) -> str:
    """A word of advice for mistakes a GAP or Python user makes often."""
    pos = getattr(tok, "start_pos", None)
    if pos is None:
        return ""
    if tok.type == "EQUAL" and pos > 0 and source[pos - 1] == "=":
        return "write = to compare and := to assign"
    if tok.value == "^":
        return "'^' is not associative, as in GAP: write (a^b)^c or a^(b^c)"
    if _LOCAL_BEFORE.search(source, 0, pos):
        # 'local' where no function header is just before it: read as a name
        return "'local' declares a function's local variables: it must come first in the " \
               "body, right after function(...), as in GAP"
    if tok.value in _COMPARISONS and "PLUS" in expected and not expected & {"NAME", "NUMBER"}:
        # a binary '+' fits, so an operand just ended: only a comparison before it
        # keeps this one out
        return "comparisons do not chain, as in GAP: write a < b and b < c"
    m = _DECIMAL_BEFORE.search(source, 0, pos)
    if (m and any(c.isdigit() for c in m.group())) \
            or (tok.value == "." and source[pos + 1:pos + 2].isdigit()):  # ".5"
        return "decimal numbers are not part of the language: numbers are exact integers and " \
               "rationals, write 3/2 for 1.5"
    return ""


def _word_at(source: str, pos: int) -> str:
    end = pos
    while end < len(source) and (source[end].isalnum() or source[end] == "_"):
        end += 1
    return source[pos:end] or source[pos:pos + 1]


MAX_NESTING = 1000  # lark's transformer recurses (through generators, on the C stack)
# ... and needs about three Python frames a level; the evaluator needs more
if sys.getrecursionlimit() < 30000:
    sys.setrecursionlimit(30000)


def _check_nesting(tree, source: str, file: str) -> None:
    """Reject parse trees deeper than MAX_NESTING before anything recurses on them."""
    from lark import Tree
    stack = [(tree, 1)]
    while stack:
        t, d = stack.pop()
        if d > MAX_NESTING:
            meta = t.meta
            line = getattr(meta, "line", 1) if not getattr(meta, "empty", True) else 1
            col = getattr(meta, "column", 1) if not getattr(meta, "empty", True) else 1
            raise BraidlangError(f"the input is nested too deeply (more than {MAX_NESTING} levels)",
                                 file=file, line=line, column=col, source_line=_source_line(source, line))
        for c in t.children:
            if isinstance(c, Tree):
                stack.append((c, d + 1))


class IncompleteInput(BraidlangError):
    """Raised (as a BraidlangError) when the input ends before a statement does."""


def parse(source: str, file: str = "<input>") -> A.Program:
    """Parse a whole program; raise :class:`BraidlangError` on a syntax error."""
    try:
        tree = get_parser().parse(source)
    except UnexpectedInput as err:
        e = _syntax_error(source, file, err)
        if isinstance(err, (UnexpectedToken, UnexpectedEOF)) and getattr(err, "token", None) is not None \
                and err.token.type == "$END":
            e.__class__ = IncompleteInput
        elif isinstance(err, UnexpectedEOF):
            e.__class__ = IncompleteInput
        raise e from None
    except RecursionError:
        raise BraidlangError("the input is nested too deeply", file=file, line=1, column=1,
                             source_line=_source_line(source, 1)) from None
    _check_nesting(tree, source, file)
    try:
        return _ToAST(file, tuple(source.splitlines())).transform(tree)
    except RecursionError:
        raise BraidlangError("the input is nested too deeply", file=file, line=1, column=1,
                             source_line=_source_line(source, 1)) from None
    except Exception as err:  # lark wraps transformer errors in VisitError
        inner = getattr(err, "orig_exc", err)
        if isinstance(inner, _SyntaxAt):
            s = inner.span
            raise BraidlangError(inner.message, file=file, line=s.line, column=s.column,
                                 end_line=s.end_line, end_column=s.end_column,
                                 source_line=_source_line(source, s.line)) from None
        if isinstance(inner, RecursionError):
            raise BraidlangError("the input is nested too deeply", file=file, line=1, column=1,
                                 source_line=_source_line(source, 1)) from None
        raise


def is_complete(source: str) -> bool:
    """False while more input is needed (an open block, a missing ';'); True for
    complete input and for input that is already wrong.

    >>> is_complete("x := 1;"), is_complete("if x then"), is_complete("x := 1"), is_complete("1 +* 2;")
    (True, False, False, True)
    """
    try:
        parse(source)
    except IncompleteInput:
        return False
    except BraidlangError:
        return True
    return True

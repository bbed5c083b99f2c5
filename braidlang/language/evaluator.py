"""The evaluator: walks the AST with GAP's scoping rules.

Globals live in one dictionary; a function call gets a frame holding its
parameters and ``local`` variables, whose parent is the frame the function was
defined in (so closures work).  Inside a function a name that is neither a
parameter nor a local of it or of an enclosing function is global, as in GAP.
Builtins are read-only.  Every runtime error is a :class:`BraidlangError` at the
span of the expression that failed, with the "called from" stack.

The hot nodes (names, arithmetic, comparisons, calls, indexing, assignments,
if/for/while/return) are compiled once into Python closures cached on the node;
the rest are walked by the ``ev_*``/``ex_*`` methods, which define the
semantics the closures copy.  Each statement and loop iteration is a step, so
``interrupt()``, ``max_steps`` and ``max_seconds`` stop any loop.

>>> from braidlang.session import Session
>>> s = Session()
>>> s.run("fib := function(n) if n < 2 then return n; fi; return fib(n-1) + fib(n-2); end;; x := fib(15);")
610
"""
from __future__ import annotations

import sys
import time
from fractions import Fraction
from typing import Any

from ..errors import BraidlangError
from . import ast as A
from .values import (CONSTANTS, Builtin, Closure, Fail, GroupWord, HOLE, NO_VALUE, Range, Record,
                     equal, is_infinity, less, type_name, view)

MAX_DEPTH = 2000          # braidlang call depth (GAP's recursion trap is similar)
MAX_INT_BITS = 1 << 24    # refuse integers above ~16 million bits (a typo, not a computation)


# A braidlang call takes about ten Python frames; MAX_DEPTH calls must fit.
if sys.getrecursionlimit() < 30000:
    sys.setrecursionlimit(30000)


class _Unbound:
    __slots__ = ()

    def __repr__(self) -> str:
        return "<unbound>"


UNBOUND = _Unbound()


class Frame:
    """The variables of one function call: parameters and locals."""
    __slots__ = ("vars", "parent")

    def __init__(self, vars: dict, parent: "Frame | None"):
        self.vars = vars
        self.parent = parent


class _Signal:
    __slots__ = ("kind", "value", "node")

    def __init__(self, kind: str, value: Any = None, node=None):
        self.kind = kind
        self.value = value
        self.node = node


_BREAK = "break"
_CONTINUE = "continue"
_RETURN = "return"
_QUIT = "quit"


class LanguageError(Exception):
    """Raised by builtins for a wrong argument; the evaluator adds the position."""


class Interpreter:
    """Evaluates programs for one :class:`~braidlang.session.Session`."""

    def __init__(self, session):
        self.session = session
        self.globals: dict[str, Any] = {}
        self.builtins: dict[str, Builtin] = {}
        self.sources: dict[str, list[str]] = {}
        self.stack: list[tuple[str, A.Span]] = []
        self.steps = 0
        self.max_steps: int | None = None
        self.deadline: float | None = None
        self.interrupted = False
        self.quit_requested = False
        self.current: A.Node | None = None
        self._stdlib_index: dict | None = None  # the session's stdlib names (read once)
        self._ev = {
            A.Int: self.ev_const, A.Str: self.ev_const, A.Bool: self.ev_const,
            A.FailLit: self.ev_fail, A.Name: self.ev_name, A.ListExpr: self.ev_list,
            A.RangeExpr: self.ev_range, A.RecordExpr: self.ev_record, A.FuncExpr: self.ev_func,
            A.BinOp: self.ev_binop, A.Compare: self.ev_compare, A.UnaryOp: self.ev_unary,
            A.And: self.ev_and, A.Or: self.ev_or, A.Not: self.ev_not, A.Index: self.ev_index,
            A.SubList: self.ev_sublist, A.Attr: self.ev_attr, A.DynAttr: self.ev_dynattr,
            A.Call: self.ev_call, A.GraphBlock: self.ev_graph,
        }
        self._ex = {
            A.Assign: self.ex_assign, A.ExprStmt: self.ex_expr, A.If: self.ex_if,
            A.For: self.ex_for, A.While: self.ex_while, A.Repeat: self.ex_repeat,
            A.Break: self.ex_break, A.Continue: self.ex_continue, A.Return: self.ex_return,
            A.Quit: self.ex_quit, A.Empty: self.ex_empty,
        }
        self._special = {"IsBound": self.sp_isbound, "Unbind": self.sp_unbind,
                         "Assert": self.sp_assert}
        self.frame: Frame | None = None
        self.call_node: A.Node | None = None

    # ------------------------------------------------------------- errors
    def source_line(self, span: A.Span) -> str | None:
        lines = span.text if span.text is not None else self.sources.get(span.file)
        if lines is not None and 1 <= span.line <= len(lines):
            return lines[span.line - 1]
        return None

    def stack_text(self) -> list[str]:
        out = []
        for name, span in reversed(self.stack):
            label = name if name.endswith(")") else name + "(...)"  # Read("f.brd") comes formatted
            if span.line:
                out.append(f"called from {label} at {span.file}:{span.line}:{span.column}")
            else:
                out.append(f"called from {label}")
        return out

    def error(self, node: A.Node | None, message: str) -> BraidlangError:
        span = node.span if node is not None else A.NOSPAN
        return BraidlangError(message, file=span.file, line=span.line, column=span.column,
                              end_line=span.end_line, end_column=span.end_column,
                              source_line=self.source_line(span), stack=self.stack_text())

    def stop_error(self, e: BaseException, node: A.Node | None, *, walk: bool = True,
                   call_frame: bool = False) -> BraidlangError | None:
        """The error for a Ctrl-C (KeyboardInterrupt) or the session's time-limit
        alarm; None for any other exception.

        Both land in whatever Python code runs, so the innermost catcher (a
        builtin call, a function call or the top-level statement) turns them
        into an error while ``self.stack`` still holds the "called from"
        frames.  The place is the deepest node the evaluator was working on
        below the catcher (``walk``), else ``node``.  ``call_frame``: the
        catcher is a function call, ``node`` its call site and the top frame
        of the stack (so not a caller when the error is placed there).
        """
        if isinstance(e, Exception):  # errors pass through every frame: keep them cheap
            return None
        if isinstance(e, KeyboardInterrupt):
            msg = "interrupted"
        else:
            from ..session import _Timeout  # late: the session module imports this one
            if not isinstance(e, _Timeout):
                return None
            msg = f"time limit exceeded ({self.session.max_seconds} s)"
        tb = e.__traceback__
        inner = _innermost_node(tb.tb_next if call_frame and tb is not None else tb) if walk else None
        err = self.error(inner or node, msg)
        if inner is None and call_frame:
            err.stack = err.stack[1:]
        return err

    def tick(self, node: A.Node) -> None:
        self.steps += 1
        if self.interrupted:
            self.interrupted = False
            raise self.error(node, "interrupted")
        if self.max_steps is not None and self.steps > self.max_steps:
            raise self.error(node, f"evaluation step limit exceeded ({self.max_steps} steps)")
        if self.deadline is not None and (self.steps & 255) == 0 and time.monotonic() > self.deadline:
            raise self.error(node, f"time limit exceeded ({self.session.max_seconds} s)")

    # ------------------------------------------------------------ programs
    def run_statement(self, stmt: A.Node):
        """Execute one top-level statement; returns the value of an expression
        statement or assignment (NO_VALUE for the others)."""
        self.current = stmt
        self.frame = None
        try:
            self.tick(stmt)
            if isinstance(stmt, A.ExprStmt):
                return self.code(stmt.expr)()
            if isinstance(stmt, A.Assign):
                return self.ex_assign(stmt, want_value=True)
            sig = self.code_stmt(stmt)()
        except BaseException as e:  # Ctrl-C, the time limit: see stop_error
            err = self.stop_error(e, stmt)
            if err is None:
                raise
            raise err from None
        if sig is not None:
            self._stray_signal(sig, stmt)
        return NO_VALUE

    def _stray_signal(self, sig: _Signal, stmt: A.Node):
        if sig.kind == _QUIT:
            self.quit_requested = True
            return
        what = {"break": "'break' outside a loop", "continue": "'continue' outside a loop",
                "return": "'return' outside a function"}[sig.kind]
        raise self.error(sig.node or stmt, what)

    def exec_block(self, body: list):
        ex = self._ex
        for s in body:
            self.steps += 1
            if self.interrupted or (self.max_steps is not None and self.steps > self.max_steps) \
                    or (self.deadline is not None and (self.steps & 255) == 0):
                self.steps -= 1
                self.tick(s)
            sig = ex[type(s)](s)
            if sig is not None:
                return sig
        return None

    def eval(self, node: A.Node):
        return self._ev[type(node)](node)

    def value(self, node: A.Node):
        """Evaluate an expression that must have a value (not a procedure call)."""
        v = self._ev[type(node)](node)
        if v is NO_VALUE:
            raise self.error(node, "this function call returns no value, but a value is needed here")
        return v

    # ----------------------------------------------------------- statements
    def ex_empty(self, node):
        return None

    def ex_expr(self, node: A.ExprStmt):
        self.eval(node.expr)
        return None

    def ex_assign(self, node: A.Assign, want_value: bool = False):
        val = node.value
        v = self._ev[type(val)](val)
        if v is NO_VALUE:
            raise self.error(val, "this function call returns no value, but a value is needed here")
        t = node.target
        tt = type(t)
        if tt is A.Name:
            if type(v) is Closure and not v.name:
                v.name = t.id
            f = self.frame
            if f is not None and t.id in f.vars:
                f.vars[t.id] = v
            else:
                self.assign_name(t, t.id, v)
        elif tt is A.Index:
            self.assign_index(t, v)
        elif tt is A.Attr:
            self.assign_attr(t, t.name, v)
        elif tt is A.DynAttr:
            self.assign_attr(t, self.field_name(t.name), v)
        elif tt is A.SubList:
            self.assign_sublist(t, v)
        return v if want_value else None

    def assign_name(self, node, name: str, v) -> None:
        f = self.frame
        while f is not None:
            if name in f.vars:
                f.vars[name] = v
                return
            f = f.parent
        why = self.read_only_global(name)
        if why is not None:
            raise self.error(node, why)
        self.globals[name] = v

    def read_only_global(self, name: str) -> str | None:
        """Why a global variable cannot be given the name ``name`` (a builtin,
        a constant or a standard-library function), or None."""
        if name in self.builtins:
            return f"'{name}' is a builtin function and cannot be assigned; choose another name"
        if name in CONSTANTS:
            return f"'{name}' is a constant and cannot be assigned; choose another name"
        idx = self._stdlib_index
        owner = self.stdlib_owner(name) if idx is None or name in idx else None
        if owner is not None:
            # as GAP's read-only library globals: the stdlib's own calls
            # (Triod() calls Star) must not meet the user's value, and loading
            # the stdlib later must not overwrite it
            return (f"'{name}' is a standard-library function ({owner}) and cannot be assigned; "
                    "choose another name")
        return None

    def stdlib_owner(self, name: str) -> str | None:
        """The stdlib file (its name) defining ``name`` when a user's
        assignment would replace it, or None (not a stdlib name, or the
        assignment is that file's own definition while it loads)."""
        index = self._stdlib_index
        if index is None:
            stdlib = getattr(self.session, "_stdlib", None)
            index = self._stdlib_index = stdlib() if stdlib is not None else {}
        f = index.get(name)
        if f is None:
            return None
        reading = getattr(self.session, "_reading", None)
        if reading and reading[-1] == str(f):
            return None
        return f.name

    def _list_target(self, node, obj):
        if isinstance(obj, Range):
            raise self.error(node, "a range cannot be changed; make a list of it first with List(r)")
        if isinstance(obj, str):
            raise self.error(node, "a string cannot be changed element by element")
        if not isinstance(obj, list):
            raise self.error(node, f"List Assignment: expected a list, got {type_name(obj)}")
        return obj

    def _position(self, node, i) -> int:
        if isinstance(i, bool) or not isinstance(i, int):
            raise self.error(node, f"a list index must be a positive integer, not {type_name(i)}")
        if i < 1:
            raise self.error(node, f"a list index must be a positive integer, not {i} (lists start at 1)")
        return i

    def assign_index(self, t: A.Index, v) -> None:
        obj = self._list_target(t.obj, self.value(t.obj))
        i = self._position(t.index, self.value(t.index))
        if i > len(obj) + 10**7:
            raise self.error(t.index, f"list index {i} is too large")
        if i <= len(obj):
            obj[i - 1] = v
        else:
            obj.extend([HOLE] * (i - 1 - len(obj)))
            obj.append(v)

    def assign_sublist(self, t: A.SubList, v) -> None:
        obj = self._list_target(t.obj, self.value(t.obj))
        idx = self.value(t.index)
        if not isinstance(idx, (list, Range)) or not isinstance(v, (list, Range)) or len(idx) != len(v):
            raise self.error(t, "L{I} := V needs a list of positions I and a list V of the same length")
        for i, x in zip(list(idx), list(v)):
            i = self._position(t.index, i)
            if i <= len(obj):
                obj[i - 1] = x
            else:
                obj.extend([HOLE] * (i - 1 - len(obj)))
                obj.append(x)

    def field_name(self, node) -> str:
        n = self.value(node)
        if isinstance(n, bool) or not isinstance(n, (str, int)):
            raise self.error(node, f"a record component name must be a string or an integer, not {type_name(n)}")
        return str(n)

    def assign_attr(self, t, name: str, v) -> None:
        obj = self.value(t.obj)
        if not isinstance(obj, Record):
            raise self.error(t.obj, f"Record Assignment: expected a record, got {type_name(obj)}")
        obj[name] = v

    def cond(self, node) -> bool:
        c = self._ev[type(node)](node)
        if c is True or c is False:
            return c
        raise self.error(node, f"a condition must be true or false, not {view(c) if c is Fail else type_name(c)}")

    def ex_if(self, node: A.If):
        for c, body in node.branches:
            if self.cond(c):
                return self.exec_block(body)
        if node.orelse is not None:
            return self.exec_block(node.orelse)
        return None

    def iterate(self, node, it):
        if isinstance(it, list):
            def live():  # GAP loops over a list as it changes
                i = 0
                while i < len(it):
                    x = it[i]
                    i += 1
                    if x is not HOLE:
                        yield x
            return live()
        if isinstance(it, (Range, str)):
            return iter(it)
        if isinstance(it, Record):
            return iter(list(it.keys()))
        if isinstance(it, tuple):
            return iter(list(it))
        raise self.error(node, f"'for' needs a list, a range or a string to loop over, not {type_name(it)}")

    def ex_for(self, node: A.For):
        it = self.iterate(node.iterable, self.value(node.iterable))
        name = node.var
        for x in it:
            self.assign_name(node, name, x)
            self.tick(node)
            sig = self.exec_block(node.body)
            if sig is not None:
                if sig.kind == _BREAK:
                    break
                if sig.kind == _CONTINUE:
                    continue
                return sig
        return None

    def ex_while(self, node: A.While):
        while self.cond(node.cond):
            self.tick(node)
            sig = self.exec_block(node.body)
            if sig is not None:
                if sig.kind == _BREAK:
                    break
                if sig.kind == _CONTINUE:
                    continue
                return sig
        return None

    def ex_repeat(self, node: A.Repeat):
        while True:
            self.tick(node)
            sig = self.exec_block(node.body)
            if sig is not None:
                if sig.kind == _BREAK:
                    break
                if sig.kind != _CONTINUE:
                    return sig
            if self.cond(node.cond):
                break
        return None

    def ex_break(self, node):
        return _Signal(_BREAK, node=node)

    def ex_continue(self, node):
        return _Signal(_CONTINUE, node=node)

    def ex_return(self, node: A.Return):
        if node.value is None:
            return _Signal(_RETURN, NO_VALUE, node)
        return _Signal(_RETURN, self.value(node.value), node)

    def ex_quit(self, node):
        return _Signal(_QUIT, node=node)


    # ------------------------------------------------------------ compiling
    # Hot nodes are turned once into Python closures (cached on the node), which
    # is about twice as fast as dispatching on every visit; the closures keep
    # the tree walker's semantics exactly, and every other node falls back to
    # the tree-walking method above.
    def code(self, node: A.Node):
        """The compiled closure of an expression (returns its value)."""
        c = node.__dict__.get("_code")
        if c is None or c[0] is not self:
            c = (self, self._compile_expr(node))
            node._code = c
        return c[1]

    def code_value(self, node: A.Node):
        """Like :meth:`code`, but a procedure call without a value is an error."""
        c = self.code(node)
        if type(node) is not A.Call:
            return c
        interp = self

        def value():
            v = c()
            if v is NO_VALUE:
                raise interp.error(node, "this function call returns no value, but a value is needed here")
            return v
        return value

    def code_stmt(self, node: A.Node):
        """The compiled closure of a statement (returns None or a _Signal)."""
        c = node.__dict__.get("_code")
        if c is None or c[0] is not self:
            c = (self, self._compile_stmt(node))
            node._code = c
        return c[1]

    def code_block(self, body: list):
        interp = self
        pairs = [(s, self.code_stmt(s)) for s in body]
        if len(pairs) == 1:
            (s0, c0), = pairs

            def run1():
                interp.steps += 1
                if interp.interrupted or (interp.max_steps is not None and interp.steps > interp.max_steps) \
                        or (interp.deadline is not None and (interp.steps & 255) == 0):
                    interp.steps -= 1
                    interp.tick(s0)
                return c0()
            return run1

        def run():
            for s, c in pairs:
                interp.steps += 1
                if interp.interrupted or (interp.max_steps is not None and interp.steps > interp.max_steps) \
                        or (interp.deadline is not None and (interp.steps & 255) == 0):
                    interp.steps -= 1
                    interp.tick(s)
                sig = c()
                if sig is not None:
                    return sig
            return None
        return run

    def _compile_expr(self, node: A.Node):
        interp = self
        t = type(node)
        if t is A.Int or t is A.Str or t is A.Bool:
            v = node.value
            return lambda: v
        if t is A.Name:
            name = node.id
            g = self.globals
            lookup = self.lookup

            def name_value():
                f = interp.frame
                v = g.get(name, UNBOUND) if f is None else f.vars.get(name, UNBOUND)
                if v is not UNBOUND:
                    return v
                return lookup(name, node)
            return name_value
        if t is A.BinOp:
            return self._compile_binop(node)
        if t is A.Compare:
            return self._compile_compare(node)
        if t is A.Call:
            fn = node.func
            if type(fn) is A.Name and fn.id in self._special:
                ev = self.ev_call
                return lambda: ev(node)
            fc = self.code_value(fn)
            argc = [self.code_value(a) for a in node.args]
            call_function = self.call_function
            if len(argc) == 1:
                a0 = argc[0]
                return lambda: call_function(fc(), [a0()], node)
            return lambda: call_function(fc(), [a() for a in argc], node)
        if t is A.Index:
            oc = self.code_value(node.obj)
            ic = self.code_value(node.index)
            index_value = self.index_value

            def index():
                obj = oc()
                i = ic()
                if type(obj) is list and type(i) is int and 0 < i <= len(obj):
                    x = obj[i - 1]
                    if x is not HOLE:
                        return x
                return index_value(node, obj, i)
            return index
        if t is A.ListExpr:
            if None in node.items:  # a literal with holes, [1,,3]
                return lambda: self.ev_list(node)
            items = [self.code_value(x) for x in node.items]
            return lambda: [c() for c in items]
        if t is A.And:
            lc, rc = self._compile_cond(node.left), self._compile_cond(node.right)
            return lambda: lc() and rc()
        if t is A.Or:
            lc, rc = self._compile_cond(node.left), self._compile_cond(node.right)
            return lambda: lc() or rc()
        if t is A.Not:
            oc = self._compile_cond(node.operand)
            return lambda: not oc()
        if t is A.FuncExpr:
            return lambda: Closure(node, interp.frame, interp)
        ev = self._ev[t]
        return lambda: ev(node)

    def _compile_cond(self, node):
        c = self.code(node)
        interp = self

        def cond():
            v = c()
            if v is True or v is False:
                return v
            raise interp.error(node, f"a condition must be true or false, not "
                                     f"{view(v) if v is Fail else type_name(v)}")
        return cond

    def _compile_binop(self, node: A.BinOp):
        lc, rc = self.code(node.left), self.code(node.right)
        op = node.op
        slow = self._binop_values

        if op == "+":
            def add():
                a, b = lc(), rc()
                if type(a) is int and type(b) is int:
                    return a + b
                return slow(node, a, b)
            return add
        if op == "-":
            def sub():
                a, b = lc(), rc()
                if type(a) is int and type(b) is int:
                    return a - b
                return slow(node, a, b)
            return sub
        if op == "*":
            def mul():
                a, b = lc(), rc()
                if type(a) is int and type(b) is int and a.bit_length() + b.bit_length() < 4096:
                    return a * b
                return slow(node, a, b)
            return mul
        if op == "^":
            def power():
                a, b = lc(), rc()
                if type(a) is int and type(b) is int and 0 <= b <= 64 and a.bit_length() * b < 4096:
                    return a ** b
                return slow(node, a, b)
            return power
        return lambda: slow(node, lc(), rc())

    def _compile_compare(self, node: A.Compare):
        lc, rc = self.code_value(node.left), self.code_value(node.right)
        op = node.op
        slow = self._compare_values
        import operator
        fast = {"<": operator.lt, "<=": operator.le, ">": operator.gt, ">=": operator.ge,
                "=": operator.eq, "<>": operator.ne}.get(op)
        if fast is None:
            return lambda: slow(node, lc(), rc())

        def compare():
            a, b = lc(), rc()
            if type(a) is int and type(b) is int:
                return fast(a, b)
            return slow(node, a, b)
        return compare

    def _compile_stmt(self, node: A.Node):
        interp = self
        t = type(node)
        if t is A.ExprStmt:
            c = self.code(node.expr)

            def expr_stmt():
                c()
            return expr_stmt
        if t is A.Assign and type(node.target) is A.Name:
            vc = self.code_value(node.value)
            target = node.target
            name = target.id
            assign_name = self.assign_name

            def assign():
                v = vc()
                if type(v) is Closure and not v.name:
                    v.name = name
                f = interp.frame
                if f is not None and name in f.vars:
                    f.vars[name] = v
                else:
                    assign_name(target, name, v)
            return assign
        if t is A.Return:
            if node.value is None:
                sig = _Signal(_RETURN, NO_VALUE, node)
                return lambda: sig
            vc = self.code_value(node.value)
            return lambda: _Signal(_RETURN, vc(), node)
        if t is A.If:
            branches = [(self._compile_cond(c), self.code_block(b)) for c, b in node.branches]
            orelse = self.code_block(node.orelse) if node.orelse is not None else None

            def if_stmt():
                for c, b in branches:
                    if c():
                        return b()
                if orelse is not None:
                    return orelse()
                return None
            return if_stmt
        if t is A.For:
            itc = self.code_value(node.iterable)
            body = self.code_block(node.body)
            name = node.var
            assign_name = self.assign_name
            iterate = self.iterate
            tick = self.tick

            def for_stmt():
                for x in iterate(node.iterable, itc()):
                    f = interp.frame
                    if f is not None and name in f.vars:
                        f.vars[name] = x
                    else:
                        assign_name(node, name, x)
                    tick(node)
                    sig = body()
                    if sig is not None:
                        if sig.kind == _BREAK:
                            break
                        if sig.kind == _CONTINUE:
                            continue
                        return sig
                return None
            return for_stmt
        if t is A.While:
            cond = self._compile_cond(node.cond)
            body = self.code_block(node.body)
            tick = self.tick

            def while_stmt():
                while cond():
                    tick(node)
                    sig = body()
                    if sig is not None:
                        if sig.kind == _BREAK:
                            break
                        if sig.kind == _CONTINUE:
                            continue
                        return sig
                return None
            return while_stmt
        ex = self._ex[t]
        return lambda: ex(node)

    # ---------------------------------------------------------- expressions
    def ev_const(self, node):
        return node.value

    def ev_fail(self, node):
        return Fail

    def lookup(self, name: str, node):
        f = self.frame
        while f is not None:
            v = f.vars.get(name, f)
            if v is not f:
                if v is UNBOUND:
                    raise self.error(node, f"Variable: '{name}' must have an assigned value")
                return v
            f = f.parent
        v = self.globals.get(name, UNBOUND)
        if v is not UNBOUND:
            return v
        b = self.builtins.get(name)
        if b is not None:
            return b
        if name in CONSTANTS:
            return CONSTANTS[name]
        current = self.current
        try:
            loaded = self.session._autoload(name, node)
        except BaseException as e:  # stopped while loading: the user's name, not a stdlib line
            err = self.stop_error(e, node, walk=False)
            if err is None:
                raise
            raise err from None
        finally:
            self.current = current  # loading ran the stdlib's statements
        if loaded:
            v = self.globals.get(name, UNBOUND)
            if v is not UNBOUND:
                return v
        near = self.similar_name(name)
        raise self.error(node, f"Variable: '{name}' must have a value"
                               + (f" (did you mean {near}?)" if near else ""))

    def similar_name(self, name: str) -> str:
        """A bound name, builtin or stdlib function spelt like ``name``
        (another case, or a letter or two different), or ''."""
        if len(name) < 3:
            return ""
        names = set(self.globals) | set(self.builtins) | set(CONSTANTS)
        f = self.frame
        while f is not None:
            names.update(k for k, v in f.vars.items() if v is not UNBOUND)
            f = f.parent
        try:
            names.update(self.session._stdlib())
        except Exception:
            pass
        names.discard(name)
        low = name.lower()
        same = sorted(n for n in names if n.lower() == low)
        if same:
            return same[0]
        import difflib
        close = difflib.get_close_matches(name, sorted(names), n=1, cutoff=0.85)
        return close[0] if close else ""

    def ev_name(self, node: A.Name):
        f = self.frame
        if f is None:
            v = self.globals.get(node.id, UNBOUND)
            if v is not UNBOUND:
                return v
        else:
            v = f.vars.get(node.id, UNBOUND)
            if v is not UNBOUND:
                return v
        return self.lookup(node.id, node)

    def ev_list(self, node: A.ListExpr):
        # an empty entry of the literal ([1,,3]) is a hole, as in GAP
        return [HOLE if x is None else self.value(x) for x in node.items]

    def _int(self, node, v, what: str) -> int:
        if isinstance(v, bool) or not isinstance(v, int):
            raise self.error(node, f"{what} must be an integer, not {type_name(v)}")
        return v

    def ev_range(self, node: A.RangeExpr):
        a = self._int(node.first, self.value(node.first), "the first element of a range")
        c = self._int(node.last, self.value(node.last), "the last element of a range")
        if node.second is None:
            return Range(a, 1, c)
        b = self._int(node.second, self.value(node.second), "the second element of a range")
        if b == a:
            raise self.error(node.second, "the second element of a range must differ from the first")
        return Range(a, b - a, c)

    def ev_record(self, node: A.RecordExpr):
        return Record((k, self.value(v)) for k, v in node.fields)

    def ev_func(self, node: A.FuncExpr):
        return Closure(node, self.frame, self)

    # arithmetic
    def ev_binop(self, node: A.BinOp):
        ev = self._ev
        left, right = node.left, node.right
        a = ev[type(left)](left)
        b = ev[type(right)](right)
        ta, tb = type(a), type(b)
        if ta is int and tb is int:  # the common case, without the generic dispatch
            op = node.op
            if op == "+":
                return a + b
            if op == "-":
                return a - b
            if op == "*" and a.bit_length() + b.bit_length() < 4096:
                return a * b
        return self._binop_values(node, a, b)

    def _binop_values(self, node: A.BinOp, a, b):
        if a is NO_VALUE or b is NO_VALUE:
            raise self.error(node.left if a is NO_VALUE else node.right,
                             "this function call returns no value, but a value is needed here")
        try:
            return self.arith(node.op, a, b, node)
        except BraidlangError:
            raise
        except ZeroDivisionError:
            raise self.error(node.right, "division by zero") from None
        except RecursionError:
            raise self.error(node, "recursion too deep (does a list contain itself?)") from None
        except (ValueError, TypeError, ArithmeticError) as e:
            raise self.error(node, str(e)) from None
        except Exception as e:  # library errors (MotionError, ...)
            raise self.error(node, str(e) or type(e).__name__) from None

    def arith(self, op: str, a, b, node):
        na = _is_num(a)
        nb = _is_num(b)
        if na and nb:
            # a rational sum can be an integer (1/2 + 1/2 = 1): IsInt and L[i] must see one
            if op == "+":
                return _norm(a + b)
            if op == "-":
                return _norm(a - b)
            if op == "*":
                if isinstance(a, int) and isinstance(b, int) and a.bit_length() + b.bit_length() > MAX_INT_BITS:
                    raise self.error(node, "integer result too large")
                return _norm(a * b)
            if op == "/":
                if b == 0:
                    raise self.error(node.right, "division by zero")
                return _norm(Fraction(a) / b)
            if op == "mod":
                if not isinstance(b, int):
                    raise self.error(node, "'mod' needs an integer modulus")
                if b == 0:
                    raise self.error(node.right, "'mod' by zero")
                if isinstance(a, Fraction):
                    # GAP: r mod n for r = p/q is the x in [0..|n|-1] with q*x = p mod n
                    try:
                        return a.numerator * pow(a.denominator, -1, abs(b)) % abs(b)
                    except ValueError:
                        raise self.error(node, f"'mod' needs integers, or a rational whose "
                                               f"denominator is invertible modulo the modulus: "
                                               f"{a} mod {b} is not defined") from None
                return a % abs(b)
            if op == "^":
                return self.power(a, b, node)
        if op == "^" and _is_int(b):
            if isinstance(a, GroupWord):
                return a ** b
            if _is_motion(a):
                return a ** b
        if op == "^" and isinstance(a, GroupWord) and isinstance(b, GroupWord):
            return b.inverse() * a * b
        if op == "^" and _is_motion(a) and _is_motion(b):
            return b.inverse() * a * b
        if op == "*" and isinstance(a, GroupWord) and isinstance(b, GroupWord):
            return a * b
        if op == "/" and isinstance(a, GroupWord) and isinstance(b, GroupWord):
            return a * b.inverse()
        if op == "*" and _is_motion(a) and _is_motion(b):
            return a * b
        if op == "/" and _is_motion(a) and _is_motion(b):
            return a * b.inverse()
        if op == "/" and type(a).__name__ == "Presentation" and isinstance(b, list):
            from .builtins_library import quotient
            return quotient(a, b)
        if op in ("+", "-", "*") and (isinstance(a, (list, Range)) or isinstance(b, (list, Range))):
            return self.list_arith(op, a, b, node)
        if op in ("/", "mod") and isinstance(a, (list, Range)) and nb:
            # GAP: a list divided by (or mod) a number, entry by entry: [2, 4] / 2 = [ 1, 2 ]
            if type(a) is list and any(x is HOLE for x in a):
                raise self.error(node, f"operation '{op}' needs lists without holes; "
                                       f"Compacted(L) drops the holes")
            return [self.arith(op, x, b, node) for x in a]
        if op in ("+", "-") and (is_infinity(a) or is_infinity(b)) and \
                (na or is_infinity(a)) and (nb or is_infinity(b)):
            return self.infinity_sum(op, a, b, node)
        raise self.error(node, f"operation '{op}' is not defined for {type_name(a)} and {type_name(b)}")

    def infinity_sum(self, op: str, a, b, node):
        """GAP's sums with infinity and -infinity (its top and bottom elements):
        a number added or subtracted changes neither; infinity - infinity and
        infinity + (-infinity) have no value."""
        if op == "-":
            b = -b
        if is_infinity(a) and is_infinity(b) and a is not b:
            raise self.error(node, f"operation '{op}' is not defined for {type_name(a)} and "
                                   f"{type_name(b if op == '+' else -b)} (infinity - infinity has no value)")
        return a if is_infinity(a) else b

    def list_arith(self, op, a, b, node):
        if self.max_steps is not None:
            self.charge((a if isinstance(a, list) else [], b if isinstance(b, list) else []), node)
        for v in (a, b):
            if type(v) is list and any(x is HOLE for x in v):
                i = next(i for i, x in enumerate(v) if x is HOLE) + 1
                raise self.error(node, f"operation '{op}' needs lists without holes (entry {i} "
                                       f"is unbound); Compacted(L) drops the holes")
        if isinstance(a, (list, Range)) and isinstance(b, (list, Range)):
            if op == "*" and type(a) is list and a and all(isinstance(x, (list, Range)) for x in a):
                # GAP: a matrix (a list of lists) times anything, row by row:
                # matrix * vector is a vector, matrix * matrix the matrix product
                return [self.arith("*", x, b, node) for x in a]
            if op == "*":  # GAP: the scalar product of two vectors (vector * matrix: a row)
                if len(a) != len(b):
                    raise self.error(node, "the lists must have the same length")
                total = 0
                for x, y in zip(a, b):
                    total = self.arith("+", total, self.arith("*", x, y, node), node)
                return total
            if len(a) != len(b):
                raise self.error(node, f"cannot {'add' if op == '+' else 'subtract'} lists of lengths "
                                       f"{len(a)} and {len(b)}")
            return [self.arith(op, x, y, node) for x, y in zip(a, b)]
        if isinstance(a, (list, Range)):
            return [self.arith(op, x, b, node) for x in a]
        return [self.arith(op, a, y, node) for y in b]

    def power(self, a, b, node):
        if not _is_int(b):
            raise self.error(node.right, f"an exponent must be an integer, not {type_name(b)}")
        if b < 0:
            if a == 0:
                raise self.error(node, "division by zero: 0 to a negative power")
            a, b = Fraction(1) / a, -b
        if isinstance(a, int):
            if abs(a) > 1 and b * a.bit_length() > MAX_INT_BITS:
                raise self.error(node, "integer result too large")
            return a ** b
        if b * max(a.numerator.bit_length() if abs(a.numerator) > 1 else 0,
                   a.denominator.bit_length() if a.denominator > 1 else 0) > MAX_INT_BITS:
            raise self.error(node, "rational result too large")
        return _norm(a ** b)

    def ev_unary(self, node: A.UnaryOp):
        v = self.value(node.operand)
        if _is_num(v) or is_infinity(v):  # -infinity as in GAP
            return -v if node.op == "-" else v
        if isinstance(v, (list, Range)):
            return [self.ev_unary_value(node, x) for x in v]
        raise self.error(node, f"unary '{node.op}' is not defined for {type_name(v)}")

    def ev_unary_value(self, node, v):
        if _is_num(v) or is_infinity(v):
            return -v if node.op == "-" else v
        raise self.error(node, f"unary '{node.op}' is not defined for {type_name(v)}")

    # comparisons and logic
    def ev_compare(self, node: A.Compare):
        return self._compare_values(node, self.value(node.left), self.value(node.right))

    def _compare_values(self, node: A.Compare, a, b):
        op = node.op
        if type(a) is int and type(b) is int:
            if op == "<":
                return a < b
            if op == "=":
                return a == b
            if op == "<=":
                return a <= b
            if op == ">":
                return a > b
            if op == ">=":
                return a >= b
            if op == "<>":
                return a != b
        try:
            if op == "=":
                return self.equal(a, b, node)
            if op == "<>":
                return not self.equal(a, b, node)
            if op == "in":
                return self.member(a, b, node)
            if op == "<":
                return less(a, b)
            if op == ">":
                return less(b, a)
            if op == "<=":
                return not less(b, a)
            if op == ">=":
                return not less(a, b)
        except BraidlangError:
            raise
        except TypeError as e:
            raise self.error(node, str(e)) from None
        raise self.error(node, f"unknown comparison {op}")

    def equal(self, a, b, node=None) -> bool:
        if isinstance(a, GroupWord) and isinstance(b, GroupWord):
            return self.words_equal(a, b, node)
        # lists and records holding words compare their words as group
        # elements too ([g^2] = [g*g] as g^2 = g*g)
        if type(a) is list and type(b) is list:
            if a is b:
                return True
            if len(a) != len(b):
                return False
            return all((x is HOLE) == (y is HOLE) and (x is HOLE or self.equal(x, y, node))
                       for x, y in zip(a, b))
        if isinstance(a, Record) and isinstance(b, Record):
            if a is b:
                return True
            return a.keys() == b.keys() and all(self.equal(a[k], b[k], node) for k in a)
        return equal(a, b)

    def words_equal(self, a: GroupWord, b: GroupWord, node) -> bool:
        if a.group is not b.group:
            return False
        if a.letters == b.letters:
            return True
        from ..word_problem import UndecidedError, words_equal
        try:
            return words_equal(a.group, a.letters, b.letters)
        except UndecidedError as e:
            raise self.error(node, str(e)) from None

    def member(self, a, b, node) -> bool:
        if isinstance(b, Range):
            return a in b
        if isinstance(b, list):
            return any(x is not HOLE and self.equal(a, x, node) for x in b)
        if isinstance(b, str):
            if not isinstance(a, str):
                return False
            return a in b
        if isinstance(b, Record):
            return isinstance(a, str) and a in b
        if type(b).__name__ == "Graph":
            return isinstance(a, (str, int)) and not isinstance(a, bool) and str(a) in b
        if type(b).__name__ == "Presentation":  # GAP's g in G: a word of that very group
            return isinstance(a, GroupWord) and a.group is b
        raise self.error(node.right, f"'in' needs a list, a string or a graph on the right, not {type_name(b)}")

    def ev_and(self, node: A.And):
        return self.cond(node.left) and self.cond(node.right)

    def ev_or(self, node: A.Or):
        return self.cond(node.left) or self.cond(node.right)

    def ev_not(self, node: A.Not):
        return not self.cond(node.operand)

    # access
    def ev_index(self, node: A.Index):
        obj = self.value(node.obj)
        i = self.value(node.index)
        return self.index_value(node, obj, i)

    def index_value(self, node, obj, i):
        if isinstance(obj, (list, Range, str, tuple)):
            i = self._position(node.index, i)
            if i > len(obj):
                raise self.error(node, f"List Element: <list>[{i}] must have an assigned value "
                                       f"(the list has length {len(obj)})")
            x = obj[i] if isinstance(obj, Range) else obj[i - 1]
            if x is HOLE:
                raise self.error(node, f"List Element: <list>[{i}] must have an assigned value")
            return list(x) if isinstance(x, tuple) else x
        if isinstance(obj, Record):
            raise self.error(node, "a record is indexed by r.name, not r[...]")
        if isinstance(obj, GroupWord):
            i = self._position(node.index, i)
            if i > len(obj.letters):
                raise self.error(node, f"the word has only {len(obj.letters)} letters")
            return GroupWord((obj.letters[i - 1],), obj.group, obj.names)
        raise self.error(node.obj, f"List Element: expected a list, got {type_name(obj)}")

    def ev_sublist(self, node: A.SubList):
        obj = self.value(node.obj)
        idx = self.value(node.index)
        if not isinstance(idx, (list, Range)):
            raise self.error(node.index, "L{I} needs a list of positions I")
        res = [self.index_value(node, obj, i) for i in idx]
        return "".join(res) if isinstance(obj, str) else res

    def ev_attr(self, node: A.Attr):
        return self.attr_value(node, self.value(node.obj), node.name)

    def ev_dynattr(self, node: A.DynAttr):
        return self.attr_value(node, self.value(node.obj), self.field_name(node.name))

    def attr_value(self, node, obj, name: str):
        if isinstance(obj, Record):
            if name not in obj:
                raise self.error(node, f"Record Element: '{name}' must have an assigned value")
            return obj[name]
        if type(obj).__name__ == "Presentation":  # GAP's F.1, or F.name
            names = list(obj.generator_names)
            if name.isdigit() and 1 <= int(name) <= len(names):
                return GroupWord((int(name),), obj)
            if name in names:
                return GroupWord((names.index(name) + 1,), obj)
            k = len(names)
            raise self.error(node, f"the group has no generator {name!r}: it has {k} generator"
                                   f"{'' if k == 1 else 's'}"
                                   + (f" ({', '.join(names)}; .1 .. .{k} work too)" if 0 < k <= 8 else ""))
        raise self.error(node.obj, f"Record Element: expected a record, got {type_name(obj)}")

    # calls
    def ev_call(self, node: A.Call):
        fn = node.func
        if type(fn) is A.Name and fn.id in self._special and fn.id not in self.globals \
                and not self._is_local(fn.id):
            return self._special[fn.id](node)
        f = self.value(fn)
        args = [self.value(a) for a in node.args]
        return self.call_function(f, args, node)

    def _is_local(self, name: str) -> bool:
        f = self.frame
        while f is not None:
            if name in f.vars:
                return True
            f = f.parent
        return False

    def call_function(self, f, args: list, node):
        if isinstance(f, Closure):
            return self.call_closure(f, args, node)
        if isinstance(f, Builtin):
            return self.call_builtin(f, args, node)
        raise self.error(node.func if node is not None else None,
                         f"Function Calls: <func> must be a function, not {type_name(f)}")

    def call_closure(self, f: Closure, args: list, node):
        fn = f.node
        params = fn.params
        n = len(params)
        if fn.variadic:
            if len(args) < n - 1:
                raise self.error(node, f"Function Calls: {f.name or 'function'} needs at least {n - 1} "
                                       f"argument{'s' if n - 1 != 1 else ''}, got {len(args)}")
            vars = dict(zip(params[:-1], args))
            vars[params[-1]] = list(args[n - 1:])
        elif n == 1 and params[0] == "arg" and not fn.is_lambda:
            vars = {"arg": list(args)}  # GAP's old convention: function(arg) takes any arguments
        else:
            if len(args) != n:
                raise self.error(node, f"Function Calls: number of arguments must be {n} (not {len(args)})"
                                       f"{' for ' + f.name if f.name else ''}")
            vars = dict(zip(params, args))
        for l in fn.locals:
            vars[l] = UNBOUND
        if len(self.stack) >= MAX_DEPTH:
            raise self.error(node, f"recursion depth trap: more than {MAX_DEPTH} nested function calls")
        saved = self.frame
        self.frame = Frame(vars, f.frame)
        self.stack.append((f.name or "function", node.span if node is not None else A.NOSPAN))
        try:
            if fn.is_lambda:
                return self.code_value(fn.body[0].value)()
            c = fn.__dict__.get("_body")
            if c is None or c[0] is not self:
                c = (self, self.code_block(fn.body))
                fn._body = c
            sig = c[1]()
            if sig is None:
                return NO_VALUE
            if sig.kind == _RETURN:
                return sig.value
            if sig.kind == _QUIT:
                raise self.error(sig.node, "'quit' is only allowed at the top level")
            raise self.error(sig.node, f"'{sig.kind}' outside a loop")
        except BaseException as e:  # Ctrl-C, the time limit: see stop_error
            err = self.stop_error(e, node, call_frame=True)
            if err is None:
                raise
            raise err from None
        finally:
            self.stack.pop()
            self.frame = saved

    def call(self, f, *args):
        """Call a language function from a builtin (List(L, f), ...)."""
        res = self.call_function(f, list(args), self.call_node)
        if res is NO_VALUE:
            raise self.error(self.call_node, "the function given returns no value, but a value is needed")
        return res

    def call_builtin(self, f: Builtin, args: list, node):
        from .values import from_python, to_python
        saved = self.call_node
        self.call_node = node
        if self.max_steps is not None:
            self.charge(args, node)
        try:
            if f.wants_interp:
                res = f.func(self, *args)
            elif f.convert:
                res = f.func(*[to_python(a) for a in args])
                res = NO_VALUE if res is None else from_python(res)
            else:
                res = f.func(*args)
        except BraidlangError:
            raise
        except RecursionError:
            raise self.error(node, "recursion too deep") from None
        except LanguageError as e:
            raise self.error(node, f"{f.name}: {e}") from None
        except ImportError as e:
            raise self.error(node, f"{f.name}: needs a part of the library that is not available "
                                   f"({e})") from None
        except TypeError as e:
            if f.wants_interp and _arity_problem(e):
                usage = (f.doc or "").strip().split("\n", 1)[0].strip()
                raise self.error(node, f"{f.name}: wrong number of arguments ({len(args)}); "
                                       + (f"usage: {usage}" if usage else f"see ?{f.name}")) from None
            raise self.error(node, f"{f.name}: {e}") from None
        except Exception as e:
            msg = str(e) or type(e).__name__
            if type(e).__module__.startswith("braidlang."):
                # the library numbers edges from 0, the language from 1
                from .builtins_library import one_based
                msg = one_based(msg)
            raise self.error(node, f"{f.name}: {msg}") from None
        except BaseException as e:  # Ctrl-C, the time limit (stopped in library code); SystemExit passes
            err = self.stop_error(e, node, walk=False)
            if err is None:
                raise
            raise err from None
        finally:
            self.call_node = saved
        if res is None:
            return NO_VALUE
        if self.max_steps is not None and isinstance(res, (list, str)):
            self.charge((res,), node)
        return res

    def charge(self, values, node) -> None:
        """In a capped session, builtins pay one step per element they take or
        make, so doubling a list in a loop hits the cap, not the memory."""
        n = 0
        for v in values:
            if isinstance(v, (list, str)):
                n += len(v)
        if n:
            self.steps += n
            if self.steps > self.max_steps:
                raise self.error(node, f"evaluation step limit exceeded ({self.max_steps} steps)")

    # special forms: they look at the unevaluated argument
    def sp_isbound(self, node: A.Call):
        if len(node.args) != 1:
            raise self.error(node, "IsBound takes one argument: a variable, L[i] or r.name")
        a = node.args[0]
        if isinstance(a, A.Name):
            try:
                self.lookup(a.id, a)
                return True
            except BraidlangError:
                return False
        if isinstance(a, A.Index):
            obj = self.value(a.obj)
            i = self.value(a.index)
            if not isinstance(obj, (list, Range, str)):
                raise self.error(a.obj, f"IsBound: expected a list, got {type_name(obj)}")
            i = self._position(a.index, i)
            if i > len(obj):
                return False
            return isinstance(obj, (Range, str)) or obj[i - 1] is not HOLE
        if isinstance(a, (A.Attr, A.DynAttr)):
            obj = self.value(a.obj)
            name = a.name if isinstance(a, A.Attr) else self.field_name(a.name)
            if not isinstance(obj, Record):
                raise self.error(a.obj, f"IsBound: expected a record, got {type_name(obj)}")
            return name in obj
        raise self.error(a, "IsBound needs a variable, L[i] or r.name")

    def sp_unbind(self, node: A.Call):
        if len(node.args) != 1:
            raise self.error(node, "Unbind takes one argument: a variable, L[i] or r.name")
        a = node.args[0]
        if isinstance(a, A.Name):
            f = self.frame
            while f is not None:
                if a.id in f.vars:
                    f.vars[a.id] = UNBOUND
                    return NO_VALUE
                f = f.parent
            if a.id in self.builtins:
                raise self.error(a, f"'{a.id}' is a builtin function and cannot be unbound")
            if a.id in CONSTANTS:
                raise self.error(a, f"'{a.id}' is a constant and cannot be unbound")
            owner = self.stdlib_owner(a.id)
            if owner is not None:  # the stdlib's own calls need it (Triod() calls Star)
                raise self.error(a, f"'{a.id}' is a standard-library function ({owner}) and "
                                    f"cannot be unbound")
            self.globals.pop(a.id, None)
            return NO_VALUE
        if isinstance(a, A.Index):
            obj = self._list_target(a.obj, self.value(a.obj))
            i = self._position(a.index, self.value(a.index))
            if i < len(obj):
                obj[i - 1] = HOLE
            elif i == len(obj):
                obj.pop()
                while obj and obj[-1] is HOLE:
                    obj.pop()
            return NO_VALUE
        if isinstance(a, (A.Attr, A.DynAttr)):
            obj = self.value(a.obj)
            name = a.name if isinstance(a, A.Attr) else self.field_name(a.name)
            if not isinstance(obj, Record):
                raise self.error(a.obj, f"Unbind: expected a record, got {type_name(obj)}")
            obj.pop(name, None)
            return NO_VALUE
        raise self.error(a, "Unbind needs a variable, L[i] or r.name")

    def sp_assert(self, node: A.Call):
        """Assert(cond), Assert(cond, message) or GAP's Assert(level, cond[, message])."""
        args = node.args
        if not 1 <= len(args) <= 3:
            raise self.error(node, "Assert takes a condition and optionally a message")
        vals = [self.value(a) for a in args]
        cnode = args[0]
        if len(vals) >= 2 and _is_int(vals[0]) and isinstance(vals[1], bool):
            vals = vals[1:]
            cnode = args[1]
        c = vals[0]
        if not isinstance(c, bool):
            raise self.error(cnode, f"Assert: the condition must be true or false, not {type_name(c)}")
        if not c:
            text = self.span_text(cnode.span)
            msg = "Assertion failure" + (f": {text}" if text else "")
            if len(vals) > 1:
                from .values import print_string
                msg += " (" + "".join(print_string(v) for v in vals[1:]) + ")"
            raise self.error(cnode, msg)
        return NO_VALUE

    def span_text(self, span: A.Span) -> str:
        lines = span.text if span.text is not None else self.sources.get(span.file)
        if not lines or span.line < 1 or span.line > len(lines):
            return ""
        if span.line == span.end_line:
            return lines[span.line - 1][span.column - 1:span.end_column - 1]
        return lines[span.line - 1][span.column - 1:] + " ..."

    # graphs
    def ev_graph(self, node: A.GraphBlock):
        from ..graph import Graph, GraphError
        G = Graph.empty()
        for st in node.steps:
            self.tick(st)
            try:
                if st.kind == "segment":
                    G = G.add_segment(*st.names)
                elif st.kind == "add_vertex":
                    G = G.add_vertex(st.names[0])
                else:
                    G = getattr(G, st.kind)(*st.names)
            except GraphError as e:
                raise self.error(st, str(e)) from None
        return G


_NODE_LOCALS = ("node", "s0", "s", "st", "stmt")  # what the evaluator calls the node it runs


def _innermost_node(tb) -> A.Node | None:
    """The node of the deepest evaluator frame in a traceback (None if none has one).

    Only the catcher's own evaluation is below it: a builtin or function call
    deeper down has turned the exception into an error already.
    """
    found = None
    while tb is not None:
        loc = tb.tb_frame.f_locals
        for name in _NODE_LOCALS:
            n = loc.get(name)
            if isinstance(n, A.Node) and n.span.line > 0:
                found = n
                break
        tb = tb.tb_next
    return found


def _is_num(v) -> bool:
    return (isinstance(v, int) and not isinstance(v, bool)) or isinstance(v, Fraction)


def _is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _is_motion(v) -> bool:
    return type(v).__name__ == "Motion"


def _norm(x):
    if isinstance(x, Fraction) and x.denominator == 1:
        return x.numerator
    return x


def _arity_problem(e: TypeError) -> bool:
    s = str(e)
    return "positional argument" in s or "required" in s and "argument" in s

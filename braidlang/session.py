"""Embedding braidlang: a :class:`Session` runs source text and exchanges values
with Python.

>>> s = Session()
>>> s.run('G := Segment("a", "v", "b");; n := Length(Vertices(G));')
3
>>> s["L"] = [1, 2]; s.run("Add(L, 3);"); s["L"]
[1, 2, 3]
>>> s.run_interactive("x := 2^10; y := x + 1;; x;")
['1024', '1024']
"""
from __future__ import annotations

import re
import signal
import sys
import threading
import time
from pathlib import Path
from typing import Any, Callable, Iterable

from . import script_text
from .errors import BraidlangError
from .language import ast as A
from .language.evaluator import Interpreter, LanguageError
from .language.parser import is_complete as _is_complete, parse
from .language.values import CONSTANTS, NO_VALUE, Builtin, Closure, from_python, to_python, view

_NAME_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_DEF_RE = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)\s*:=", re.M)


def stdlib_dir() -> Path:
    """The directory of the standard library (``braidlang.stdlib``)."""
    try:
        from importlib.resources import files
        p = Path(str(files("braidlang.stdlib")))
        if p.is_dir() and any(p.glob("*.brd")):
            return p
    except (ModuleNotFoundError, TypeError, OSError):
        pass
    return Path(__file__).resolve().parents[1] / "stdlib"


class _Timeout(BaseException):
    """Raised by the alarm when a capped evaluation is stuck in library code."""


class Session:
    """One braidlang session: its variables, builtins, output and limits.

    ``file_access=False`` switches off every builtin that touches files
    (``Read``, ``Export``, ``Import``, ``Test``, ``PrintTo``, ``AppendTo``,
    ``Draw``, ``Animate``, ``GeneratorSheet``);
    ``max_steps`` and ``max_seconds`` cap each call of :meth:`run` /
    :meth:`run_interactive` (a clear error when a cap is hit).  ``out`` is a
    file-like object or a function taking a string (default: standard output).
    """

    def __init__(self, *, file_access: bool = True, max_steps: int | None = None,
                 max_seconds: float | None = None, out=None, search_path: Iterable[str] | None = None):
        from .language.builtins import all_builtins
        import random
        self.file_access = file_access
        self.max_steps = max_steps
        self.max_seconds = max_seconds
        self.out = out
        self.search_path = [str(p) for p in (search_path or [])]
        self.interp = Interpreter(self)
        self.interp.builtins = all_builtins()
        self._t0 = time.process_time()
        self._rng = random.Random(1)
        self._stdlib_index: dict[str, Path] | None = None
        self._stdlib_docs: dict[str, str] = {}
        self._loaded: set[Path] = set()
        self._reading: list[str] = []  # files being Read, innermost last
        self._running = False
        for n in ("last", "last2", "last3"):
            self.interp.globals[n] = from_python(None)

    # ------------------------------------------------------------- output
    def write(self, text: str) -> None:
        out = self.out if self.out is not None else sys.stdout
        if callable(out) and not hasattr(out, "write"):
            out(text)
        else:
            out.write(text)
            if hasattr(out, "flush") and "\n" in text:
                try:
                    out.flush()
                except Exception:
                    pass

    # ------------------------------------------------------------- running
    @property
    def quit_requested(self) -> bool:
        """True once a ``quit;`` statement ran (the front end should leave)."""
        return self.interp.quit_requested

    def run(self, source: str, name: str = "<input>") -> Any:
        """Run a script: only Print/Display write anything.  Returns the value
        of the last statement (None if it has none); raises BraidlangError."""
        prog = self._parse(source, name)
        last = NO_VALUE
        with self._limits():
            for stmt in prog.body:
                if self.interp.quit_requested:
                    break
                v = self._run_stmt(stmt)
                last = v
        return None if last is NO_VALUE else to_python(last)

    def run_interactive(self, source: str, name: str = "<stdin>",
                        on_view: Callable[[str], None] | None = None) -> list[str]:
        """Run statements as the REPL does: returns the View text of each
        statement ending in ';' that has a value (none for ';;'); updates
        ``last``, ``last2``, ``last3``.  ``?Name`` returns the help text.  On an
        error the exception's ``outputs`` holds the texts shown before it.
        ``on_view`` (optional) is called with each text as soon as its
        statement has run, so it interleaves with Print output as in GAP."""
        text = source.strip()
        if text.startswith("?"):
            return [self.help(text[1:].strip().rstrip(";").strip())]
        return self._run_shown(source, name, view, on_view)

    def run_values(self, source: str, name: str = "<input>") -> list[Any]:
        """Like :meth:`run_interactive`, but the values themselves (as Python
        objects) of the statements that would be shown."""
        return self._run_shown(source, name, to_python)

    def _run_shown(self, source: str, name: str, render, on_view=None) -> list[Any]:
        prog = self._parse(source, name)
        shown: list[Any] = []
        g = self.interp.globals
        with self._limits():
            for stmt in prog.body:
                if self.interp.quit_requested:
                    break
                try:
                    v = self._run_stmt(stmt)
                except BraidlangError as e:
                    e.outputs = list(shown)
                    raise
                if v is NO_VALUE or not isinstance(stmt, (A.ExprStmt, A.Assign)):
                    continue
                g["last3"], g["last2"], g["last"] = g.get("last2"), g.get("last"), v
                if not stmt.silent:  # rendered now: later statements may change v
                    shown.append(render(v) if render else v)
                    if on_view is not None:
                        on_view(shown[-1])
        return shown

    def _parse(self, source: str, name: str) -> A.Program:
        self.interp.sources[name] = source.splitlines()
        return parse(source, name)

    def _run_stmt(self, stmt: A.Node):
        interp = self.interp
        try:
            return interp.run_statement(stmt)
        except BraidlangError:
            raise
        except (KeyboardInterrupt, _Timeout) as e:
            node = interp.current or stmt
            interp.stack.clear()
            interp.frame = None
            msg = "interrupted" if isinstance(e, KeyboardInterrupt) else \
                f"time limit exceeded ({self.max_seconds} s)"
            raise interp.error(node, msg) from None
        except RecursionError:
            interp.stack.clear()
            interp.frame = None
            raise interp.error(stmt, "recursion too deep") from None
        except MemoryError:
            interp.stack.clear()
            interp.frame = None
            raise interp.error(stmt, "out of memory") from None
        except Exception as e:  # a bug must still give a position, never a traceback
            interp.stack.clear()
            interp.frame = None
            raise interp.error(stmt, f"internal error: {type(e).__name__}: {e}") from None
        finally:
            interp.frame = None
            interp.stack.clear()

    class _LimitCtx:
        def __init__(self, session: "Session"):
            self.s = session
            self.alarm = False

        def __enter__(self):
            s = self.s
            it = s.interp
            # a Python builtin may call run() in the middle of an evaluation:
            # give back the caller's frame and stack afterwards
            self.saved = (it.frame, list(it.stack), it.current, it.call_node)
            if s._running:  # nested: the limits are already set
                self.nested = True
                return self
            self.nested = False
            s._running = True
            it.steps = 0
            it.max_steps = s.max_steps
            it.interrupted = False
            if s.max_seconds is not None:
                it.deadline = time.monotonic() + s.max_seconds
                if threading.current_thread() is threading.main_thread() and hasattr(signal, "setitimer"):
                    # library code does not tick; a late alarm stops it anyway
                    def on_alarm(signum, frame):
                        raise _Timeout()
                    try:
                        self.old = signal.signal(signal.SIGALRM, on_alarm)
                        signal.setitimer(signal.ITIMER_REAL, s.max_seconds + 0.25)
                        self.alarm = True
                    except (ValueError, OSError):
                        self.alarm = False
            else:
                it.deadline = None
            return self

        def __exit__(self, etype, exc, tb):
            it = self.s.interp
            it.frame, it.stack[:], it.current, it.call_node = self.saved
            if self.nested:
                return False
            s = self.s
            s._running = False
            if self.alarm:
                signal.setitimer(signal.ITIMER_REAL, 0)
                signal.signal(signal.SIGALRM, self.old)
            s.interp.deadline = None
            if etype is _Timeout:  # the alarm went off between two statements
                raise BraidlangError(f"time limit exceeded ({s.max_seconds} s)") from None
            return False

    def _limits(self):
        return Session._LimitCtx(self)

    def is_complete(self, source: str) -> bool:
        """False while more input is needed (an open block, a missing ';');
        True for complete input and for input that is already wrong."""
        if source.strip().startswith("?"):
            return True
        return _is_complete(source)

    def interrupt(self) -> None:
        """Make a running evaluation stop soon with BraidlangError("interrupted")."""
        self.interp.interrupted = True

    # ------------------------------------------------------------- files
    def _check_file_access(self, what: str) -> None:
        if not self.file_access:
            raise LanguageError(f"file access is switched off in this session ({what} is not allowed)")

    def _resolve(self, path: str) -> Path:
        p = Path(path).expanduser()
        if p.is_absolute():
            return p
        cands = []
        if self._reading:
            cands.append(Path(self._reading[-1]).parent / p)
        cands += [Path(d) / p for d in self.search_path]
        cands.append(Path.cwd() / p)
        for c in cands:
            if c.is_file():
                return c
        return cands[0] if self._reading else Path.cwd() / p

    def _resolve_out(self, path: str) -> Path:
        """Where a file written by Export/Draw goes: relative names are taken
        from the current directory."""
        return Path(path).expanduser()

    def _read_file(self, path: str, node) -> None:
        self._check_file_access("Read")
        p = self._resolve(path)
        try:
            text = script_text.read(p, path)  # not UTF-8: an error at its line and column there
        except OSError as e:
            raise LanguageError(f"cannot read {path!r}: {e.strerror or e}") from None
        if len(self._reading) > 50:
            raise LanguageError("Read is nested too deeply (does a file read itself?)")
        name = path
        self._exec_file(text, name, str(p), node, f'Read("{path}")')

    def _exec_file(self, text: str, name: str, real: str, node, caller: str) -> None:
        interp = self.interp
        prog = self._parse(text, name)
        saved_frame, saved_stack = interp.frame, list(interp.stack)
        interp.stack.append((caller, node.span if node is not None else A.NOSPAN))
        self._reading.append(real)
        try:
            interp.frame = None
            for stmt in prog.body:
                interp.current = stmt
                interp.tick(stmt)
                if isinstance(stmt, A.ExprStmt):
                    interp.code(stmt.expr)()
                elif isinstance(stmt, A.Assign):
                    interp.ex_assign(stmt)
                else:
                    sig = interp.code_stmt(stmt)()
                    if sig is not None:
                        if sig.kind == "quit":
                            break  # GAP: quit ends reading the file
                        interp._stray_signal(sig, stmt)
        finally:
            self._reading.pop()
            interp.frame = saved_frame
            interp.stack[:] = saved_stack

    # ----------------------------------------------------------- stdlib
    def _stdlib(self) -> dict[str, Path]:
        if self._stdlib_index is None:
            idx: dict[str, Path] = {}
            d = stdlib_dir()
            for f in sorted(d.glob("*.brd")) if d.is_dir() else []:
                text = f.read_text(encoding="utf-8")
                lines = text.splitlines()
                for m in _DEF_RE.finditer(text):
                    idx.setdefault(m.group(1), f)
                    # the comment block just above a definition is its help text
                    ln = text.count("\n", 0, m.start())
                    doc = []
                    j = ln - 1
                    while j >= 0 and lines[j].lstrip().startswith("#"):
                        doc.append(lines[j].lstrip()[1:].strip())
                        j -= 1
                    if doc:
                        self._stdlib_docs.setdefault(m.group(1), "\n".join(reversed(doc)))
            self._stdlib_index = idx
        return self._stdlib_index

    def _autoload(self, name: str, node) -> bool:
        """Load the stdlib file defining ``name`` if there is one (on demand)."""
        f = self._stdlib().get(name)
        if f is None or f in self._loaded:
            return False
        self._load(f, node)
        return True

    def load_stdlib(self) -> None:
        """Load every stdlib file now (normally they load when first used)."""
        for f in sorted(set(self._stdlib().values())):
            if f not in self._loaded:
                self._load(f, None)

    def _load(self, f: Path, node) -> None:
        # marked first (a file may use its own names while it loads), unmarked
        # if stopped part way (Ctrl-C, the time limit): the next use loads it
        # again instead of finding its later functions unbound
        self._loaded.add(f)
        try:
            self._exec_file(f.read_text(encoding="utf-8"), str(f), str(f), node,
                            f"loading the standard library ({f.name})")
        except BaseException:
            self._loaded.discard(f)
            raise

    # ----------------------------------------------------- Python interface
    def __getitem__(self, name: str) -> Any:
        g = self.interp.globals
        if name in g:
            return to_python(g[name])
        if name in self.interp.builtins:
            return self.interp.builtins[name]
        if name in CONSTANTS:  # s["infinity"] is what the name means in a script
            return to_python(CONSTANTS[name])
        if self._autoload(name, None) and name in g:
            return to_python(g[name])
        raise KeyError(name)

    def __setitem__(self, name: str, value: Any) -> None:
        if not _NAME_RE.match(name):
            raise ValueError(f"{name!r} is not a braidlang name")
        if name in self.interp.builtins:
            raise ValueError(f"{name!r} is a builtin and cannot be assigned")
        if name in CONSTANTS:  # as `infinity := 3;` in a script
            raise ValueError(f"{name!r} is a constant and cannot be assigned")
        owner = self.interp.stdlib_owner(name)
        if owner is not None:  # as `Star := 4;` in a script
            raise ValueError(f"{name!r} is a standard-library function ({owner}) and cannot be assigned")
        self.interp.globals[name] = from_python(value)

    def __contains__(self, name: str) -> bool:
        return (name in self.interp.globals or name in self.interp.builtins or name in CONSTANTS
                or name in self._stdlib())

    def __delitem__(self, name: str) -> None:
        del self.interp.globals[name]

    def register(self, name: str, func: Callable, doc: str = "") -> None:
        """Make a Python callable a builtin; it gets Python values (None for
        fail, lists, dicts for records) and returns one (None: no value)."""
        if not _NAME_RE.match(name):
            raise ValueError(f"{name!r} is not a braidlang name")
        if name in CONSTANTS:
            raise ValueError(f"{name!r} is a constant and cannot be a builtin")
        self.interp.builtins[name] = Builtin(name, func, doc or (func.__doc__ or "").strip(),
                                             wants_interp=False, convert=True)

    def names(self) -> list[str]:
        """User names in scope, builtins and stdlib names (for completion)."""
        return sorted(set(self.interp.globals) | set(self.interp.builtins) | set(self._stdlib()))

    def vertex_names(self) -> list[str]:
        """Vertex names of the graphs bound in the session."""
        out: set[str] = set()
        for v in list(self.interp.globals.values()):
            if type(v).__name__ == "Graph":
                out.update(v.vertices)
        return sorted(out)

    def help(self, name: str) -> str:
        """The text shown for ``?Name``."""
        name = name.strip()
        b = self.interp.builtins.get(name)
        if b is not None:
            return b.doc or f"{name}: a builtin function (no description)"
        from .language.builtins import KEYWORD_ALIASES, KEYWORD_HELP
        if name in ("last", "last2", "last3"):  # bound to values, but ?last asks what they are
            return KEYWORD_HELP["last"]
        if name in self._stdlib():
            doc = self._stdlib_docs.get(name)
            where = self._stdlib()[name].name
            return (doc or f"{name}: defined in the standard library") + f"\n(standard library, {where})"
        v = self.interp.globals.get(name)
        if isinstance(v, Closure):
            s = v.node.span
            return f"{name} = {view(v)}\n(defined at {s.file}:{s.line}:{s.column})"
        if v is not None:
            return f"{name} = {view(v)}"
        if name in KEYWORD_HELP:
            return KEYWORD_HELP[name]
        if name in KEYWORD_ALIASES:  # ?fi: the help of if
            return "\n\n".join(KEYWORD_HELP[w] for w in KEYWORD_ALIASES[name])
        close = [n for n in self.names() if n.lower() == name.lower() or n.lower().startswith(name.lower())]
        hint = f"; did you mean {', '.join(close[:5])}?" if close and name else ""
        return f"no help for '{name}'{hint}"

"""All builtins of the language: the everyday GAP ones (:mod:`.builtins_core`)
and the library's capabilities under GAP-style names (:mod:`.builtins_library`).

>>> b = all_builtins()
>>> "Print" in b and "BraidGroup" in b, b["Length"].doc.splitlines()[0]
(True, 'Length(obj)')
"""
from __future__ import annotations

from .values import Builtin


def all_builtins() -> dict[str, Builtin]:
    """A fresh name -> Builtin table (each session may add its own)."""
    from . import builtins_core, builtins_library  # noqa: F401  (registration)
    return dict(builtins_core.BUILTINS)


KEYWORD_HELP = {
    "graph": "graph ... end\n\nA graph built by the paper's steps, one per line:\n"
             "  segment a - v - b;          a path through new vertices\n"
             "  add hanging edge v - c;     v has degree >= 2, c is new\n"
             "  stretch hanging edge c - d; c is a hanging vertex, d is new\n"
             "  close cycle a - d;          both exist, in one component\n"
             "  add edge b - d;             any edge between existing vertices\n"
             "  add vertex x;               a new isolated vertex",
    "function": "function( a, b ) local c; ...; return c; end\n\nA function; 'x -> expr' and "
                "'{x, y} -> expr' are short forms. function( a, rest... ) takes any number of "
                "further arguments as the list rest.",
    "if": "if cond then ... elif cond then ... else ... fi;",
    "for": "for x in list do ... od;   (break and continue work inside)",
    "while": "while cond do ... od;",
    "repeat": "repeat ... until cond;",
    "rec": "rec( a := 1, b := 2 ) is a record; r.a reads a component, r.a := 3 sets one.",
    "last": "last, last2, last3: the values of the last three statements that had a value, "
            "shown or not (as in GAP: x := 6;; sets last to 6).",
    "quit": "quit; leaves the REPL (in a file: stops reading it).",
    "infinity": "infinity\n\nWhat Size and Order give for an infinite group or an element of "
                "infinite order. It is larger than every number and cannot be assigned. As in "
                "GAP, -infinity is smaller than every number, and adding or subtracting a "
                "number leaves either unchanged (infinity + 1 = infinity; infinity - infinity "
                "is an error).",
}
KEYWORD_HELP.update({
    "true": "true, false: the booleans.  Conditions of if, while and until must be one of them.",
    "fail": "fail: what a search returns when it finds nothing (Position, First, ...), as in GAP.",
    "and": "a and b, a or b, not a: boolean operators; 'and' and 'or' evaluate b only when "
           "needed (false and ... is false), as in GAP.",
    "mod": "a mod b: the remainder of integers, from 0 to |b| - 1 (-7 mod 3 = 2), as in GAP. "
           "For a rational a it is the x in [0..|b|-1] with DenominatorRat(a) * x = "
           "NumeratorRat(a) mod b ((1/2) mod 3 = 2), when that denominator is prime to b.",
})
KEYWORD_HELP["InfoWarning"] = (
    "InfoWarning\n\nGAP's info class for warnings, at level 1: Info(InfoWarning, 1, ...) prints "
    "\"#I  ...\"; SetInfoLevel(InfoWarning, 0) silences it. A constant that cannot be assigned.")
KEYWORD_HELP["false"] = KEYWORD_HELP["true"]
KEYWORD_HELP["or"] = KEYWORD_HELP["not"] = KEYWORD_HELP["and"]

#: Keywords that belong to a construct documented under another word: ``?fi`` shows ``?if``.
KEYWORD_ALIASES = {
    "then": ("if",), "elif": ("if",), "else": ("if",), "fi": ("if",),
    "in": ("for",), "do": ("for", "while"), "od": ("for", "while"),
    "break": ("for", "while"), "continue": ("for", "while"), "until": ("repeat",),
    "local": ("function",), "return": ("function",), "end": ("function", "graph"),
    "segment": ("graph",), "add": ("graph",), "hanging": ("graph",), "edge": ("graph",),
    "stretch": ("graph",), "close": ("graph",), "cycle": ("graph",), "vertex": ("graph",),
    "QUIT": ("quit",), "-infinity": ("infinity",),
}

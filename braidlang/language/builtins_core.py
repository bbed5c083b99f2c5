"""The everyday GAP builtins: printing, lists, strings, integers, records.

Each builtin is a Python function ``f(interp, *args)``; its docstring is the
text ``?Name`` shows (first line: the call, then what it does).

>>> from braidlang.session import Session
>>> s = Session()
>>> s.run("L := Filtered([1..10], x -> x mod 3 = 0);; S := Sum(L, x -> x^2);")
126
"""
from __future__ import annotations

import time
from fractions import Fraction
from functools import cmp_to_key
from pathlib import Path
from typing import Callable

from ..errors import BraidlangError
from .evaluator import LanguageError
from .values import (HOLE, NO_VALUE, Builtin, Closure, Fail, GroupWord, InfoClass,
                     RandomSource, Range, Record, display_string, less, print_string, sort_key,
                     type_name, view)

BUILTINS: dict[str, Builtin] = {}


def builtin(name: str) -> Callable:
    """Register ``f(interp, *args)`` as the builtin ``name`` (docstring = help)."""
    def deco(f):
        BUILTINS[name] = Builtin(name, f, (f.__doc__ or "").strip())
        return f
    return deco


# ----------------------------------------------------------------- helpers
def is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def is_num(v) -> bool:
    return is_int(v) or isinstance(v, Fraction)


def want_list(v, what: str = "the argument") -> list:
    """A list, range or string as a Python list (holes dropped)."""
    if isinstance(v, list):
        return [x for x in v if x is not HOLE]
    if isinstance(v, (Range, tuple)):
        return list(v)
    if isinstance(v, str):
        return list(v)
    raise LanguageError(f"{what} must be a list, not {type_name(v)}")


def want_mutable_list(v, what: str = "the argument") -> list:
    if isinstance(v, list):
        return v
    if isinstance(v, Range):
        raise LanguageError(f"{what} is a range, which cannot be changed; use List(r) to make a list")
    if isinstance(v, str):
        hint = ('; build a new one: s := Concatenation(s, "more")'
                if what.startswith(("Add", "Append")) else "")
        raise LanguageError(f"{what} is a string, and strings cannot be changed in place "
                            f"(unlike GAP){hint}")
    raise LanguageError(f"{what} must be a list, not {type_name(v)}")


def want_int(v, what: str = "the argument") -> int:
    if not is_int(v):
        raise LanguageError(f"{what} must be an integer, not {type_name(v)}")
    return v


def want_str(v, what: str = "the argument") -> str:
    if not isinstance(v, str):
        raise LanguageError(f"{what} must be a string, not {type_name(v)}")
    return v


def want_func(v, what: str = "the argument"):
    if not isinstance(v, (Closure, Builtin)):
        raise LanguageError(f"{what} must be a function, not {type_name(v)}")
    return v


def want_bool(interp, f, x) -> bool:
    r = interp.call(f, x)
    if r is not True and r is not False:
        raise LanguageError(f"the function must return true or false, not {type_name(r)}")
    return r


def nargs(args, lo: int, hi: int, usage: str) -> None:
    if not lo <= len(args) <= hi:
        raise LanguageError(f"wrong number of arguments ({len(args)}); usage: {usage}")


# ---------------------------------------------------------------- printing
@builtin("Print")
def _print(interp, *args):
    """Print(obj1, obj2, ...)

    Writes the objects one after the other, strings without quotes, and no
    newline at the end (as in GAP): Print("x = ", 3, "\\n");"""
    interp.session.write("".join(print_string(a) for a in args))


def _write_file(interp, name: str, path, args, mode: str):
    interp.session._check_file_access(name)
    path = want_str(path, "the file name")
    try:
        with open(interp.session._resolve_out(path), mode, encoding="utf-8") as f:
            f.write("".join(print_string(a) for a in args))
    except OSError as e:
        raise LanguageError(f"cannot write {path!r}: {e.strerror or e}") from None


@builtin("PrintTo")
def _printto(interp, path, *args):
    """PrintTo("file", obj1, obj2, ...)

    Like Print, but into the file (replacing what it held).  Needs file access."""
    _write_file(interp, "PrintTo", path, args, "w")


@builtin("AppendTo")
def _appendto(interp, path, *args):
    """AppendTo("file", obj1, obj2, ...)

    Like Print, but added at the end of the file.  Needs file access."""
    _write_file(interp, "AppendTo", path, args, "a")


@builtin("View")
def _view(interp, *args):
    """View(obj, ...)

    Writes the short form of each object (strings in quotes), no newline."""
    interp.session.write("".join(view(a) for a in args))


@builtin("Display")
def _display(interp, *args):
    """Display(obj)

    Writes the long form of an object and a newline: a graph with its edges,
    a motion step by step, a presentation with its generators and relators."""
    if not args:
        raise LanguageError("wrong number of arguments (0); usage: Display(obj)")
    for a in args:
        interp.session.write(display_string(a) + "\n")


@builtin("ViewString")
def _viewstring(interp, x):
    """ViewString(obj)

    The text View would write, as a string."""
    return view(x)


@builtin("DisplayString")
def _displaystring(interp, x):
    """DisplayString(obj)

    The text Display would write, as a string (without the final newline)."""
    return display_string(x)


@builtin("String")
def _string(interp, x, width=None):
    """String(obj) or String(obj, width)

    The object as a string: String(12) = "12", String([1, 2]) = "[ 1, 2 ]",
    a string stays as it is.  With a width (GAP's way of lining up tables),
    padded with blanks to at least |width| characters: on the left (right
    aligned) for width > 0, on the right for width < 0: String(7, 3) = "  7",
    String("ab", -4) = "ab  "."""
    text = print_string(x)
    if width is None:
        return text
    w = want_int(width, "the width")
    return text.rjust(w) if w >= 0 else text.ljust(-w)


@builtin("PrintString")
def _printstring(interp, *args):
    """PrintString(obj, ...)

    The text Print would write, as a string."""
    return "".join(print_string(a) for a in args)


# ------------------------------------------------------------------ lists
@builtin("Length")
def _length(interp, x):
    """Length(obj)

    The length of a list, range or string (a list with holes: the position of
    its last bound entry), the number of steps of a motion, the number of
    letters of a word."""
    if isinstance(x, (list, Range, str, tuple)):
        return len(x)
    if isinstance(x, GroupWord):
        return len(x.letters)
    if type(x).__name__ == "Motion":
        return len(x)
    if type(x).__name__ == "Word":
        return len(x)
    raise LanguageError(f"expected a list, a string, a word or a motion, not {type_name(x)}")


@builtin("Size")
def _size(interp, x):
    """Size(obj)

    The number of elements of a list or range (holes not counted), characters
    of a string, vertices of a graph, steps of a motion, or components of a
    record; the order of a group (an integer or infinity)."""
    if type(x).__name__ == "Presentation":
        from .builtins_library import group_size
        return group_size(x)
    if isinstance(x, list):
        return sum(1 for y in x if y is not HOLE)
    if isinstance(x, Record):
        return len(x)
    if type(x).__name__ == "Graph":
        return len(x.vertices)
    try:
        return _length(interp, x)
    except LanguageError:  # Length's message leaves out what only Size takes
        raise LanguageError(f"expected a list, a string, a word, a motion, a graph, a record "
                            f"or a group, not {type_name(x)}") from None


@builtin("List")
def _list(interp, L, f=None):
    """List(L) or List(L, f)

    A new list with the elements of L (a list, range, string or record's
    component names), or with f applied to each: List([1..4], x -> x^2).
    As in GAP, a hole of L stays a hole: List([1,, 3], x -> x^2) = [ 1,, 9 ]."""
    if isinstance(L, Record):
        items = list(L.keys())
    elif type(L).__name__ == "Graph":
        items = list(L.vertices)
    elif isinstance(L, list):
        items = list(L)  # with its holes, at their positions
    else:
        items = want_list(L, "List's first argument")
    if f is None:
        return items
    want_func(f, "List's second argument")
    return [x if x is HOLE else interp.call(f, x) for x in items]


@builtin("Filtered")
def _filtered(interp, L, f):
    """Filtered(L, f)

    The elements x of L for which f(x) is true, in order."""
    want_func(f, "Filtered's second argument")
    items = want_list(L, "Filtered's first argument")
    out = [x for x in items if want_bool(interp, f, x)]
    return "".join(out) if isinstance(L, str) else out


@builtin("Number")
def _number(interp, L, f=None):
    """Number(L) or Number(L, f)

    How many elements L has, or how many satisfy f."""
    items = want_list(L, "Number's first argument")
    if f is None:
        return len(items)
    want_func(f, "Number's second argument")
    return sum(1 for x in items if want_bool(interp, f, x))


@builtin("First")
def _first(interp, L, f=None):
    """First(L) or First(L, f)

    The first element of L (for which f is true), or fail."""
    items = want_list(L, "First's first argument")
    if f is None:
        return items[0] if items else Fail
    want_func(f, "First's second argument")
    for x in items:
        if want_bool(interp, f, x):
            return x
    return Fail


@builtin("ForAll")
def _forall(interp, L, f):
    """ForAll(L, f)

    true if f(x) is true for every element x of L."""
    want_func(f, "ForAll's second argument")
    return all(want_bool(interp, f, x) for x in want_list(L, "ForAll's first argument"))


@builtin("ForAny")
def _forany(interp, L, f):
    """ForAny(L, f)

    true if f(x) is true for some element x of L."""
    want_func(f, "ForAny's second argument")
    return any(want_bool(interp, f, x) for x in want_list(L, "ForAny's first argument"))


def _fold(interp, L, rest, unit, op, name):
    """Sum / Product of L, as GAP's: ``(L[, f][, init])``; with init the
    result is init combined with the elements (init alone for an empty
    list), so Product([], One(B)) is the identity word, not the number 1."""
    if len(rest) > 2:
        raise LanguageError(f"wrong number of arguments ({1 + len(rest)}); usage: "
                            f"{name}(L), {name}(L, f), {name}(L, init) or {name}(L, f, init)")
    f, init = None, None
    if rest and isinstance(rest[0], (Closure, Builtin)):
        f, rest = rest[0], rest[1:]
    elif len(rest) == 2:
        want_func(rest[0], "the second argument")
    if rest:
        init = rest[0]
    items = want_list(L, "the first argument")
    if f is not None:
        items = [interp.call(f, x) for x in items]
    if init is not None:
        items = [init] + items
    if not items:
        return unit
    acc = items[0]
    node = interp.call_node
    for x in items[1:]:
        acc = interp.arith(op, acc, x, node)
    return acc


@builtin("Sum")
def _sum(interp, L, *rest):
    """Sum(L), Sum(L, f), Sum(L, init) or Sum(L, f, init)

    The sum of the elements of L (of f applied to them); 0 for an empty list.
    With init (as in GAP), init plus that sum: init for an empty list."""
    return _fold(interp, L, rest, 0, "+", "Sum")


@builtin("Product")
def _product(interp, L, *rest):
    """Product(L), Product(L, f), Product(L, init) or Product(L, f, init)

    The product of the elements of L (of f applied to them); 1 for an empty
    list.  Works for numbers, words of a group and composable motions.  With
    init (as in GAP), init times that product, so Product(L, One(B)) is a
    word even when L is empty: Product([], One(B)) = One(B)."""
    return _fold(interp, L, rest, 1, "*", "Product")


@builtin("Concatenation")
def _concatenation(interp, *args):
    """Concatenation(L1, L2, ...) or Concatenation(list_of_lists)

    The lists (or strings) one after the other, as a new list (string)."""
    if len(args) == 1 and isinstance(args[0], (list, Range)) and not isinstance(args[0], str):
        parts = want_list(args[0])
        if parts and all(isinstance(p, str) for p in parts) and not all(len(p) == 1 for p in parts):
            return "".join(parts)
        if all(isinstance(p, (list, Range, str)) for p in parts):
            args = tuple(parts)
        else:
            raise LanguageError("Concatenation of one argument needs a list of lists")
    if args and all(isinstance(a, str) for a in args):
        return "".join(args)
    out: list = []
    for i, a in enumerate(args):  # holes stay at their places, as in GAP
        out.extend(a if isinstance(a, list) else want_list(a, f"argument {i + 1}"))
    return out


@builtin("Reversed")
def _reversed(interp, L):
    """Reversed(L)

    A new list (string) with the elements of L in reverse order; a hole of L
    stays a hole, as in GAP: Reversed([1,, 3]) = [ 3,, 1 ]."""
    if isinstance(L, str):
        return L[::-1]
    if isinstance(L, list):
        return L[::-1]  # no list ends in a hole, so neither does the reversed one
    return want_list(L, "Reversed's argument")[::-1]


def _cmp_from(interp, f):
    def cmp(a, b):
        if _lt(interp, f, a, b):
            return -1
        if _lt(interp, f, b, a):
            return 1
        return 0
    return cmp


def _lt(interp, f, a, b) -> bool:
    r = interp.call(f, a, b)
    if r is not True and r is not False:
        raise LanguageError(f"the comparison function must return true or false, not {type_name(r)}")
    return r


@builtin("Sort")
def _sort(interp, L, f=None):
    """Sort(L) or Sort(L, less)

    Sorts the list L in place (by '<', or by the function less(a, b)); returns nothing."""
    L = want_mutable_list(L, "Sort's first argument")
    if HOLE in L:
        raise LanguageError("cannot sort a list with holes")
    try:
        if f is None:
            L.sort(key=sort_key)
        else:
            want_func(f, "Sort's second argument")
            L.sort(key=cmp_to_key(_cmp_from(interp, f)))
    except TypeError as e:
        raise LanguageError(str(e)) from None
    return NO_VALUE


@builtin("SortedList")
def _sortedlist(interp, L, f=None):
    """SortedList(L) or SortedList(L, less)

    A sorted copy of L."""
    out = want_list(L)
    _sort(interp, out, f)
    return out


@builtin("Set")
def _set(interp, L):
    """Set(L)

    The sorted list of the distinct elements of L.  Graphs, motions, words and
    groups are sorted by the fixed order of LANGUAGE.md section 3; equal ones appear once."""
    items = want_list(L, "Set's argument")
    if all(type(x) is int or type(x) is str for x in items) and \
            (all(type(x) is int for x in items) or all(type(x) is str for x in items)):
        return sorted(set(items))  # the common case, at Python's speed
    keyed = [(sort_key(x), x) for x in items]
    try:
        keyed.sort(key=lambda kx: kx[0])
        out: list = []
        run: list = []  # the elements kept so far that no order tells apart
        last = None
        for k, x in keyed:
            if last is not None and last < k:
                run = []
            elif any(interp.equal(y, x) is not False for y in run):
                continue
            last = k
            run.append(x)
            out.append(x)
    except TypeError as e:
        raise LanguageError(str(e)) from None
    return out


@builtin("SSortedList")
def _ssorted(interp, L):
    """SSortedList(L)

    The same as Set(L)."""
    return _set(interp, L)


@builtin("DuplicateFreeList")
def _dupfree(interp, L):
    """DuplicateFreeList(L)

    The elements of L without repetitions, in the order of first appearance."""
    out: list = []
    for x in want_list(L):
        if not any(interp.equal(x, y) for y in out):
            out.append(x)
    return out


@builtin("Union")
def _union(interp, *args):
    """Union(L1, L2, ...)

    The set (sorted, without repetitions) of the elements of all the lists."""
    if len(args) == 1:
        args = tuple(want_list(args[0]))
    return _set(interp, [x for a in args for x in want_list(a)])


@builtin("Intersection")
def _intersection(interp, *args):
    """Intersection(L1, L2, ...)

    The set of the elements common to all the lists."""
    if len(args) == 1:
        args = tuple(want_list(args[0]))
    if not args:
        return []
    first = _set(interp, args[0])
    return [x for x in first if all(interp.member(x, want_list(b), None) for b in args[1:])]


@builtin("Difference")
def _difference(interp, A, B):
    """Difference(L1, L2)

    The set of the elements of L1 that are not in L2."""
    b = want_list(B)
    return [x for x in _set(interp, A) if not interp.member(x, b, None)]


@builtin("IsSubset")
def _issubset(interp, A, B):
    """IsSubset(L1, L2)

    true if every element of L2 is in L1."""
    a = want_list(A)
    return all(interp.member(x, a, None) for x in want_list(B))


@builtin("Position")
def _position(interp, L, x, start=0):
    """Position(L, x) or Position(L, x, from)

    The first position (1-based) after `from` where L has x, or fail."""
    want_int(start, "Position's third argument")
    if isinstance(L, str) and isinstance(x, str):
        i = L.find(x, start)
        return i + 1 if i >= 0 else Fail
    if isinstance(L, Range):
        if x in L:
            i = (x - L.first) // L.step + 1
            return i if i > start else Fail
        return Fail
    if not isinstance(L, list):
        raise LanguageError(f"expected a list, not {type_name(L)}")
    for i in range(start, len(L)):
        if L[i] is not HOLE and interp.equal(L[i], x):
            return i + 1
    return Fail


@builtin("PositionProperty")
def _positionproperty(interp, L, f):
    """PositionProperty(L, f)

    The first position of an element of L for which f is true, or fail."""
    want_func(f)
    # positions count the holes: enumerate the list itself, not want_list's copy
    for i, x in enumerate(L if isinstance(L, list) else want_list(L)):
        if x is not HOLE and want_bool(interp, f, x):
            return i + 1
    return Fail


@builtin("Positions")
def _positions(interp, L, x):
    """Positions(L, x)

    All positions where L has x."""
    items = L if isinstance(L, list) else want_list(L)  # positions count the holes
    return [i + 1 for i, y in enumerate(items) if y is not HOLE and interp.equal(x, y)]


@builtin("Add")
def _add(interp, L, x, pos=None):
    """Add(L, x) or Add(L, x, pos)

    Appends x to the list L (or inserts it at position pos); returns nothing."""
    L = want_mutable_list(L, "Add's first argument")
    if pos is None:
        L.append(x)
    else:
        p = want_int(pos, "Add's third argument")
        if not 1 <= p <= len(L) + 1:
            raise LanguageError(f"position {p} is outside 1..{len(L) + 1}")
        L.insert(p - 1, x)
    return NO_VALUE


@builtin("Append")
def _append(interp, L, L2):
    """Append(L, L2)

    Appends the elements of L2 to the list L; returns nothing."""
    L = want_mutable_list(L, "Append's first argument")
    # a list's holes come along at their places, as in GAP (no list ends in one)
    L.extend(list(L2) if isinstance(L2, list) else want_list(L2, "Append's second argument"))
    return NO_VALUE


@builtin("Remove")
def _remove(interp, L, pos=None):
    """Remove(L) or Remove(L, pos)

    Removes and returns the last element of L (or the one at position pos);
    as in GAP, removing a hole returns nothing, and the list then ends at its
    last bound entry: L := [1,, 3];; Remove(L);; L is [ 1 ]."""
    L = want_mutable_list(L, "Remove's first argument")
    if not L:
        raise LanguageError("cannot remove from an empty list")
    if pos is None:
        x = L.pop()
    else:
        p = want_int(pos, "Remove's second argument")
        if not 1 <= p <= len(L):
            raise LanguageError(f"position {p} is outside 1..{len(L)}")
        x = L.pop(p - 1)
    while L and L[-1] is HOLE:  # no list ends in a hole (its length is its last bound entry)
        L.pop()
    return NO_VALUE if x is HOLE else x


@builtin("Collected")
def _collected(interp, L):
    """Collected(L)

    The distinct elements of L with their multiplicities: [[x, count], ...], sorted."""
    items = want_list(L)
    out = []
    for x in _set(interp, items):
        out.append([x, sum(1 for y in items if interp.equal(x, y))])
    return out


@builtin("Flat")
def _flat(interp, L):
    """Flat(L)

    The elements of the nested list L in order, without the nesting."""
    out = []

    def walk(x, depth):
        if depth > 500:
            raise LanguageError("the list is nested too deeply")
        for y in want_list(x):
            if isinstance(y, (list, Range)):
                walk(y, depth + 1)
            else:
                out.append(y)
    walk(L, 0)
    return out


@builtin("Maximum")
def _maximum(interp, *args):
    """Maximum(x1, x2, ...) or Maximum(L)

    The largest of the arguments (of the elements of the list L)."""
    return _extreme(args, "maximum", lambda best, x: less(best, x))


@builtin("Minimum")
def _minimum(interp, *args):
    """Minimum(x1, x2, ...) or Minimum(L)

    The smallest of the arguments (of the elements of the list L)."""
    return _extreme(args, "minimum", lambda best, x: less(x, best))


def _extreme(args, what: str, better) -> object:
    """The first of the arguments (or of the one list argument) that no later
    one is ``better`` than."""
    items = list(args)
    if len(items) == 1 and isinstance(items[0], (list, Range)):
        items = want_list(items[0])
    if not items:
        raise LanguageError(f"the {what} of nothing is not defined")
    if len(args) == 2 and isinstance(args[0], (list, Range)) and isinstance(args[1], (Closure, Builtin)):
        # a Python (max(L, key=f)) or GAP MaximumList habit; GAP has no such form either
        name = what.capitalize()
        raise LanguageError(f"a function is not an argument: for the {what} of f(x) over L "
                            f"write {name}(List(L, f))")
    best = items[0]
    for x in items[1:]:
        if better(best, x):
            best = x
    return best


@builtin("ShallowCopy")
def _shallowcopy(interp, x):
    """ShallowCopy(obj)

    A new list (record) with the same elements."""
    if isinstance(x, list):
        return list(x)
    if isinstance(x, Range):
        return list(x)
    if isinstance(x, Record):
        return Record(x)
    return x


@builtin("StructuralCopy")
def _structuralcopy(interp, x):
    """StructuralCopy(obj)

    A copy of a nested list or record in which nothing is shared with obj."""
    def copy(v, depth):
        if depth > 500:
            raise LanguageError("the object is nested too deeply")
        if isinstance(v, list):
            return [copy(y, depth + 1) for y in v]
        if isinstance(v, Record):
            return Record((k, copy(y, depth + 1)) for k, y in v.items())
        return v
    return copy(x, 0)


@builtin("IsList")
def _islist(interp, x):
    """IsList(obj)

    true for lists, ranges and strings."""
    return isinstance(x, (list, Range, str))


@builtin("IsEmpty")
def _isempty(interp, x):
    """IsEmpty(L)

    true if the list, range, string or record has no elements."""
    if isinstance(x, (list, Range, str, Record)):
        return len(x) == 0 if not isinstance(x, list) else all(y is HOLE for y in x)
    raise LanguageError(f"expected a list, not {type_name(x)}")


@builtin("IsString")
def _isstring(interp, x):
    """IsString(obj)

    true for strings."""
    return isinstance(x, str)


@builtin("IsInt")
def _isint(interp, x):
    """IsInt(obj)

    true for integers."""
    return is_int(x)


@builtin("IsRat")
def _israt(interp, x):
    """IsRat(obj)

    true for integers and rationals."""
    return is_num(x)


@builtin("IsBool")
def _isbool(interp, x):
    """IsBool(obj)

    true for true, false and fail."""
    return isinstance(x, bool) or x is Fail


@builtin("IsFunction")
def _isfunction(interp, x):
    """IsFunction(obj)

    true for functions (written in braidlang or builtin)."""
    return isinstance(x, (Closure, Builtin))


@builtin("IsRecord")
def _isrecord(interp, x):
    """IsRecord(obj)

    true for records."""
    return isinstance(x, Record)


@builtin("IsRange")
def _isrange(interp, x):
    """IsRange(obj)

    true for ranges [a..b] and [a, b..c]."""
    return isinstance(x, Range)


@builtin("RecNames")
def _recnames(interp, r):
    """RecNames(r)

    The names of the components of the record r, as strings."""
    if not isinstance(r, Record):
        raise LanguageError(f"expected a record, not {type_name(r)}")
    return list(r.keys())


@builtin("NumberArgumentsFunction")
def _nargsf(interp, f):
    """NumberArgumentsFunction(f)

    The number of arguments f takes (-1 for any number)."""
    want_func(f)
    if isinstance(f, Closure):
        if f.node.variadic or (f.node.params == ["arg"] and not f.node.is_lambda):
            return -1
        return len(f.node.params)
    return -1


@builtin("CallFuncList")
def _callfunclist(interp, f, args):
    """CallFuncList(f, args)

    f called with the elements of the list args as its arguments."""
    want_func(f)
    res = interp.call_function(f, want_list(args), interp.call_node)
    return res


# ----------------------------------------------------------------- numbers
@builtin("Int")
def _int(interp, x):
    """Int(obj)

    An integer from a string ("12"), a rational (rounded towards 0) or an integer;
    fail for a string that is not a number."""
    if is_int(x):
        return x
    if isinstance(x, Fraction):
        q = abs(x.numerator) // x.denominator
        return q if x >= 0 else -q
    if isinstance(x, str):
        s = x.strip()
        if s[:1] in "+-" and s[1:].isdigit() or s.isdigit():
            if len(s) > 1000000:
                raise LanguageError("the number is too long")
            from .values import parse_int
            return parse_int(s)
        return Fail
    raise LanguageError(f"cannot make an integer of {type_name(x)}")


@builtin("Rat")
def _rat(interp, x):
    """Rat(obj)

    A rational from a string ("3/4") or a number; fail if it is not one."""
    if is_num(x):
        return x
    if isinstance(x, str):
        try:
            f = Fraction(x.strip())
        except (ValueError, ZeroDivisionError):
            return Fail
        return f.numerator if f.denominator == 1 else f
    raise LanguageError(f"cannot make a rational of {type_name(x)}")


@builtin("AbsInt")
def _absint(interp, x):
    """AbsInt(n)

    The absolute value of an integer."""
    return abs(want_int(x))


@builtin("AbsoluteValue")
def _absval(interp, x):
    """AbsoluteValue(x)

    The absolute value of a number."""
    if not is_num(x):
        raise LanguageError(f"expected a number, not {type_name(x)}")
    return abs(x)


@builtin("SignInt")
def _signint(interp, x):
    """SignInt(n)

    -1, 0 or 1."""
    x = want_int(x)
    return (x > 0) - (x < 0)


@builtin("Gcd")
def _gcd(interp, *args):
    """Gcd(a, b, ...) or Gcd(L)

    The greatest common divisor (non-negative) of integers."""
    import math
    items = want_list(args[0]) if len(args) == 1 and isinstance(args[0], (list, Range)) else args
    return math.gcd(*[want_int(x) for x in items]) if items else 0


@builtin("Lcm")
def _lcm(interp, *args):
    """Lcm(a, b, ...) or Lcm(L)

    The least common multiple (non-negative) of integers."""
    import math
    items = want_list(args[0]) if len(args) == 1 and isinstance(args[0], (list, Range)) else args
    return math.lcm(*[want_int(x) for x in items]) if items else 1


@builtin("Factorial")
def _factorial(interp, n):
    """Factorial(n)

    n! for an integer n >= 0."""
    import math
    n = want_int(n)
    if n < 0:
        raise LanguageError("the factorial is defined for n >= 0")
    if n > 100000:
        raise LanguageError("n is too large")
    return math.factorial(n)


@builtin("Binomial")
def _binomial(interp, n, k):
    """Binomial(n, k)

    The binomial coefficient n choose k (0 when k < 0 or k > n >= 0)."""
    import math
    n, k = want_int(n), want_int(k)
    if k < 0 or n >= 0 and k > n:
        return 0
    if n < 0:  # GAP's extension: (-1)^k * Binomial(k - n - 1, k)
        return (-1) ** k * math.comb(k - n - 1, k)
    if k > 100000 and n - k > 100000:
        raise LanguageError("the arguments are too large")
    return math.comb(n, k)


@builtin("QuoInt")
def _quoint(interp, a, b):
    """QuoInt(a, b)

    The integer quotient of a by b, rounded towards 0."""
    a, b = want_int(a), want_int(b)
    if b == 0:
        raise LanguageError("division by zero")
    q = abs(a) // abs(b)
    return q if (a >= 0) == (b >= 0) else -q


@builtin("RemInt")
def _remint(interp, a, b):
    """RemInt(a, b)

    a - b * QuoInt(a, b) (the sign of a)."""
    q = _quoint(interp, a, b)
    return a - b * q


@builtin("IsPrime")
def _isprime(interp, n):
    """IsPrime(n)

    true if the integer n is a prime (for |n| up to 10^18 exactly)."""
    n = abs(want_int(n))
    if n > 10**36:
        from sympy import isprime
        return bool(isprime(n))
    if n < 2:
        return False
    for p in (2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37):
        if n % p == 0:
            return n == p
    d, s = n - 1, 0
    while d % 2 == 0:
        d //= 2
        s += 1
    for a in (2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37):
        x = pow(a, d, n)
        if x in (1, n - 1):
            continue
        for _ in range(s - 1):
            x = x * x % n
            if x == n - 1:
                break
        else:
            return False
    return True


BUILTINS["IsPrimeInt"] = Builtin("IsPrimeInt", _isprime, "IsPrimeInt(n)\n\nThe same as IsPrime(n).")


@builtin("Factors")
def _factors(interp, n):
    """Factors(n)

    The prime factors of the integer n with multiplicity, in increasing order."""
    n = want_int(n)
    if n == 0:
        raise LanguageError("0 has no factorization")
    from sympy import factorint
    out = []
    for p, e in sorted(factorint(abs(n)).items()):
        out += [int(p)] * e
    if n < 0:
        if out:
            out[0] = -out[0]
        else:
            out = [-1]
    return out or [1]


# ------------------------------------------------------------------ strings
@builtin("JoinStringsWithSeparator")
def _join(interp, L, sep=","):
    """JoinStringsWithSeparator(list, sep)

    The strings (or printed objects) of list joined by sep (default ",")."""
    return want_str(sep, "the separator").join(print_string(x) for x in want_list(L))


@builtin("SplitString")
def _split(interp, s, seps=" ", wspace=""):
    """SplitString(s, seps) or SplitString(s, seps, wspace)

    Splits the string s at every character of seps and of wspace, as GAP
    does: a run of wspace characters (white space) separates like one and
    makes no empty pieces, and a separator at the end of s makes no empty
    last piece.  SplitString("a;b;;c;", ";") = [ "a", "b", "", "c" ],
    SplitString("/home//user/", "", "/") = [ "home", "user" ]."""
    s, seps, wspace = want_str(s), want_str(seps), want_str(wspace)
    out, start = [], 0
    for i, c in enumerate(s):
        if c in wspace:  # GAP: a character in both is white space
            if start < i:
                out.append(s[start:i])
            start = i + 1
        elif c in seps:
            out.append(s[start:i])
            start = i + 1
    if start < len(s):  # a trailing separator makes no empty string
        out.append(s[start:])
    return out


@builtin("ReplacedString")
def _replaced(interp, s, a, b):
    """ReplacedString(s, old, new)

    s with every occurrence of old replaced by new."""
    return want_str(s).replace(want_str(a), want_str(b))


@builtin("LowercaseString")
def _lower(interp, s):
    """LowercaseString(s)

    s in lower case."""
    return want_str(s).lower()


@builtin("UppercaseString")
def _upper(interp, s):
    """UppercaseString(s)

    s in upper case."""
    return want_str(s).upper()


@builtin("StartsWith")
def _startswith(interp, s, p):
    """StartsWith(s, prefix)

    true if the string s begins with prefix."""
    return want_str(s).startswith(want_str(p))


@builtin("EndsWith")
def _endswith(interp, s, p):
    """EndsWith(s, suffix)

    true if the string s ends with suffix."""
    return want_str(s).endswith(want_str(p))


@builtin("NormalizedWhitespace")
def _normws(interp, s):
    """NormalizedWhitespace(s)

    s with runs of white space made one blank and the ends trimmed."""
    return " ".join(want_str(s).split())


# --------------------------------------------------------------- the session
_STDLIB_DIR: Path | None = None


def _in_stdlib(file: str) -> bool:
    """True if ``file`` is one of the standard library's own .brd files."""
    global _STDLIB_DIR
    if _STDLIB_DIR is None:
        from ..session import stdlib_dir
        _STDLIB_DIR = stdlib_dir().resolve()
    if not file.endswith(".brd"):  # <input>, -e, and stdlib/*.tst transcripts are the user's
        return False
    try:
        return Path(file).resolve().parent == _STDLIB_DIR
    except (OSError, ValueError):
        return False


def caller_error(interp, message: str) -> BraidlangError:
    """The error for ``Error(...)`` at the current call.  Inside the standard
    library an Error is an argument check (Star(-1)), so it is placed at the
    innermost call made from outside the stdlib (the user's own line, with its
    caret) and the "called from" lines start above it."""
    node = interp.call_node
    if node is None or not _in_stdlib(node.span.file):
        return interp.error(node, message)
    full = interp.stack
    for i in range(len(full) - 1, -1, -1):
        span = full[i][1]
        if span.line and not _in_stdlib(span.file):
            break
    else:  # called from nowhere outside the stdlib: keep the stdlib's position
        return interp.error(node, message)
    interp.stack = full[:i]  # the frames above the user's call, formatted as usual
    try:
        frames = interp.stack_text()
    finally:
        interp.stack = full
    return BraidlangError(message, file=span.file, line=span.line, column=span.column,
                          end_line=span.end_line, end_column=span.end_column,
                          source_line=interp.source_line(span), stack=frames)


@builtin("Error")
def _error(interp, *args):
    """Error(message, ...)

    Stops with an error whose message is the arguments printed one after the
    other.  An Error in the standard library names the call that gave it the
    bad arguments."""
    raise caller_error(interp, "".join(print_string(a) for a in args) or "Error")


@builtin("Runtime")
def _runtime(interp):
    """Runtime()

    Milliseconds of processor time used by the session so far."""
    return int((time.process_time() - interp.session._t0) * 1000)


@builtin("Read")
def _read(interp, path):
    """Read("file.brd")

    Runs the statements of the file in this session (errors name the file).
    Relative names are looked up next to the file being read, then in the
    session's search path, then in the current directory."""
    interp.session._read_file(want_str(path, "Read's argument"), interp.call_node)
    return NO_VALUE


@builtin("Test")
def _test(interp, path, *opts):
    """Test("file.tst")

    Runs a GAP-style transcript (lines after 'brd> ' are input, the lines
    after them the expected output) and reports the differences; true if
    there are none."""
    interp.session._check_file_access("Test")
    try:
        from .. import transcript
    except ImportError:
        raise LanguageError("transcripts need braidlang.transcript, which is not available") from None
    path = want_str(path, "Test's argument")
    if not Path(path).expanduser().is_file():
        # found as Read finds files: next to the file being read, on the search path
        found = interp.session._resolve(path)
        if not found.is_file():
            raise LanguageError(f"cannot read {path!r}: no such file")
        path = str(found)
    try:
        return bool(transcript.test_builtin(interp.session, path))
    except OSError as e:
        raise LanguageError(f"cannot read {path!r}: {e.strerror or e}") from None
    except transcript.TranscriptFormatError as e:
        raise LanguageError(f"{path!r} has {e}") from None


@builtin("RandomSource")
def _randomsource(interp, seed=None):
    """RandomSource(seed)

    A random number generator; the same seed gives the same numbers."""
    if seed is not None and (not isinstance(seed, (int, str)) or isinstance(seed, bool)):
        raise LanguageError(f"the seed must be an integer or a string, not {type_name(seed)}")
    return RandomSource(seed)


@builtin("Random")
def _random(interp, *args):
    """Random(L), Random(lo, hi), Random(rs, L) or Random(rs, lo, hi)

    A random element of the list L or integer in lo..hi, from the random
    source rs or the session's own."""
    args = list(args)
    rng = interp.session._rng
    if args and isinstance(args[0], RandomSource):
        rng = args.pop(0).rng
    if len(args) == 1:
        items = want_list(args[0])
        if not items:
            raise LanguageError("cannot choose from an empty list")
        return items[rng.randrange(len(items))]
    if len(args) == 2:
        lo, hi = want_int(args[0]), want_int(args[1])
        if lo > hi:
            raise LanguageError(f"the range {lo}..{hi} is empty")
        return rng.randint(lo, hi)
    raise LanguageError("usage: Random(L), Random(lo, hi), Random(rs, L) or Random(rs, lo, hi)")


@builtin("Combinations")
def _combinations(interp, L, k=None):
    """Combinations(L) or Combinations(L, k)

    All sub-multisets of L (of size k), each sorted, as a sorted list."""
    from itertools import combinations
    items = _sorted_items(interp, L)
    if k is None:
        sizes = range(len(items) + 1)
    else:
        sizes = [want_int(k, "the size")]
    total = sum(_binom(len(items), s) for s in sizes)
    if total > 10**6:
        raise LanguageError(f"there are {total} combinations; that is too many to list")
    out = [list(c) for s in sizes for c in combinations(items, s)]
    return _set(interp, out)  # sorted; drops repeats that equal elements of L produce


def _binom(n, k):
    from math import comb
    return comb(n, k) if 0 <= k <= n else 0


def _sorted_items(interp, L):
    items = want_list(L)
    try:
        items.sort(key=sort_key)
    except TypeError as e:
        raise LanguageError(str(e)) from None
    return items


@builtin("Cartesian")
def _cartesian(interp, *lists):
    """Cartesian(L1, L2, ...) or Cartesian([L1, L2, ...])

    All lists [x1, x2, ...] with x1 in L1, x2 in L2, ..."""
    from itertools import product
    if len(lists) == 1:
        lists = tuple(want_list(lists[0]))
    parts = [want_list(x) for x in lists]
    total = 1
    for p in parts:
        total *= len(p)
    if total > 10**6:
        raise LanguageError(f"the product has {total} elements; that is too many to list")
    return [list(t) for t in product(*parts)]


@builtin("ListWithIdenticalEntries")
def _identical(interp, n, x):
    """ListWithIdenticalEntries(n, x)

    The list of n copies of x."""
    n = want_int(n, "the length")
    if not 0 <= n <= 10**7:
        raise LanguageError("the length must be in 0..10^7")
    return [x] * n


@builtin("Apply")
def _apply(interp, L, f):
    """Apply(L, f)

    Replaces each element x of the list L by f(x), in place; returns nothing."""
    L = want_mutable_list(L)
    want_func(f)
    for i, x in enumerate(L):
        if x is not HOLE:
            L[i] = interp.call(f, x)
    return NO_VALUE


@builtin("One")
def _one(interp, x):
    """One(x)

    The identity of x's kind, as GAP's One: 1 for a number, the identity word
    of a group (or of a word's group), the motion that stays at a motion's
    start.  IdFunc(x) is the function that returns x."""
    if isinstance(x, (int, Fraction)) and not isinstance(x, bool):
        return 1
    if isinstance(x, GroupWord):
        return GroupWord((), x.group, x.names)
    if type(x).__name__ == "Presentation":
        return GroupWord((), x)
    if type(x).__name__ == "Motion":
        from ..motion import Motion
        return Motion(x.graph, x.start, (), x.ordered)
    raise LanguageError(f"expected a number, a group, a word or a motion, not {type_name(x)}")


@builtin("IsOne")
def _isone(interp, x):
    """IsOne(x)

    true if x is the identity of its kind, as GAP's IsOne: the number 1, or a
    word equal to the identity of its group (for a braid group decided by the
    homotopy test: IsOne(B.1 * B.1^-1) is true)."""
    return interp.equal(x, _one(interp, x)) is True


@builtin("Zero")
def _zero(interp, x):
    """Zero(x)

    0 for a number; for a list of numbers (a vector, or a list of them) the
    list of the same shape with every entry 0, as GAP's Zero."""
    if isinstance(x, (int, Fraction)) and not isinstance(x, bool):
        return 0
    if isinstance(x, (list, Range)) and not isinstance(x, str):
        return [HOLE if y is HOLE else _zero(interp, y) for y in x]
    raise LanguageError(f"expected a number or a list of numbers, not {type_name(x)}")


@builtin("IsZero")
def _iszero(interp, x):
    """IsZero(x)

    true if x is 0, or a list of numbers (or of such lists) whose entries are
    all 0, as GAP's IsZero."""
    return interp.equal(x, _zero(interp, x)) is True


@builtin("Identity")
def _identity(interp, x):
    """Identity(x)

    GAP's synonym of One(x): the identity of x's group (or 1, or the motion
    that stays at a motion's start)."""
    return _one(interp, x)


@builtin("IdFunc")
def _idfunc(interp, x):
    """IdFunc(x)

    x itself."""
    return x


# ------------------------------------------------- more of GAP's everyday functions
def _parity_is(n, rest: int, what: str) -> bool:
    """n mod 2 = rest for an integer n; false for a rational that is not one."""
    if isinstance(n, Fraction):
        return False
    return want_int(n, f"{what}'s argument") % 2 == rest


@builtin("IsEvenInt")
def _isevenint(interp, n):
    """IsEvenInt(n)

    true if n is an even integer (false for a rational that is not an integer)."""
    return _parity_is(n, 0, "IsEvenInt")


@builtin("IsOddInt")
def _isoddint(interp, n):
    """IsOddInt(n)

    true if n is an odd integer (false for a rational that is not an integer)."""
    return _parity_is(n, 1, "IsOddInt")


@builtin("IsPosInt")
def _isposint(interp, x):
    """IsPosInt(obj)

    true for integers greater than 0."""
    return is_int(x) and x > 0


def _want_plain_list(L, what: str) -> list:
    if isinstance(L, list) and HOLE in L:
        raise LanguageError(f"{what} must be a list without holes")
    return want_list(L, what)


@builtin("IsSortedList")
def _issortedlist(interp, L):
    """IsSortedList(L)

    true if the elements of the list L are in increasing order (repeats allowed)."""
    items = _want_plain_list(L, "IsSortedList's argument")
    try:
        return all(not less(b, a) for a, b in zip(items, items[1:]))
    except TypeError as e:
        raise LanguageError(str(e)) from None


@builtin("IsSSortedList")
def _isssortedlist(interp, L):
    """IsSSortedList(L)

    true if the elements of the list L are in strictly increasing order (L is a set, as Set makes)."""
    items = _want_plain_list(L, "IsSSortedList's argument")
    try:
        return all(less(a, b) for a, b in zip(items, items[1:]))
    except TypeError as e:
        raise LanguageError(str(e)) from None


@builtin("IsDuplicateFree")
def _isduplicatefree(interp, L):
    """IsDuplicateFree(L)

    true if no element of the list L appears twice."""
    items = _want_plain_list(L, "IsDuplicateFree's argument")
    seen: list = []
    for x in items:
        if any(interp.equal(x, y) for y in seen):
            return False
        seen.append(x)
    return True


@builtin("IsDuplicateFreeList")
def _isduplicatefreelist(interp, L):
    """IsDuplicateFreeList(L)

    The same as IsDuplicateFree(L)."""
    return _isduplicatefree(interp, L)


def _want_set(interp, S, what: str) -> list:
    S = want_mutable_list(S, what)
    if not _isssortedlist(interp, S):
        raise LanguageError(f"{what} must be a set (strictly sorted, as Set makes it)")
    return S


@builtin("AddSet")
def _addset(interp, S, x):
    """AddSet(S, x)

    Adds x to the set S (a strictly sorted list, as Set makes) at its place, if it is not there; returns nothing."""
    S = _want_set(interp, S, "AddSet's first argument")
    try:
        i = 0
        while i < len(S) and less(S[i], x):
            i += 1
        if i < len(S) and not less(x, S[i]) and interp.equal(S[i], x):
            return NO_VALUE
    except TypeError as e:
        raise LanguageError(str(e)) from None
    S.insert(i, x)
    return NO_VALUE


@builtin("RemoveSet")
def _removeset(interp, S, x):
    """RemoveSet(S, x)

    Removes x from the set S (a strictly sorted list) if it is there; returns nothing."""
    S = _want_set(interp, S, "RemoveSet's first argument")
    for i, y in enumerate(S):
        if interp.equal(x, y):
            del S[i]
            break
    return NO_VALUE


@builtin("PositionsProperty")
def _positionsproperty(interp, L, f):
    """PositionsProperty(L, f)

    The positions of the elements of L for which f is true."""
    want_func(f, "PositionsProperty's second argument")
    out = []
    items = L if isinstance(L, list) else want_list(L)
    for i, x in enumerate(items):
        if x is not HOLE and want_bool(interp, f, x):
            out.append(i + 1)
    return out


def _position_extreme(interp, L, f, what: str, better):
    items = L if isinstance(L, list) else want_list(L, f"{what}'s first argument")
    if f is not None:
        want_func(f, f"{what}'s second argument")
    best, pos = None, Fail
    try:
        for i, x in enumerate(items):
            if x is HOLE:
                continue
            y = interp.call(f, x) if f is not None else x
            if pos is Fail or better(best, y):
                best, pos = y, i + 1
    except TypeError as e:
        raise LanguageError(str(e)) from None
    return pos  # fail for an empty list, as in GAP


@builtin("PositionMaximum")
def _positionmaximum(interp, L, f=None):
    """PositionMaximum(L) or PositionMaximum(L, f)

    The first position of a largest element of L (of f applied to the elements); fail if L is empty."""
    return _position_extreme(interp, L, f, "PositionMaximum", lambda best, y: less(best, y))


@builtin("PositionMinimum")
def _positionminimum(interp, L, f=None):
    """PositionMinimum(L) or PositionMinimum(L, f)

    The first position of a smallest element of L (of f applied to the elements); fail if L is empty."""
    return _position_extreme(interp, L, f, "PositionMinimum", lambda best, y: less(y, best))


@builtin("PositionSublist")
def _positionsublist(interp, L, sub, start=0):
    """PositionSublist(L, sub) or PositionSublist(L, sub, from)

    The first position after `from` where the list (string) sub starts in L, or fail."""
    want_int(start, "PositionSublist's third argument")
    if isinstance(L, str) and isinstance(sub, str):
        i = L.find(sub, max(start, 0))
        return Fail if i < 0 else i + 1
    # positions count L's holes (a hole matches nothing)
    items = L if isinstance(L, list) else want_list(L, "PositionSublist's first argument")
    part = want_list(sub, "PositionSublist's second argument")
    for i in range(max(start, 0), len(items) - len(part) + 1):
        if all(items[i + j] is not HOLE and interp.equal(items[i + j], y)
               for j, y in enumerate(part)):
            return i + 1
    return Fail


@builtin("Compacted")
def _compacted(interp, L):
    """Compacted(L)

    A new list with the bound entries of L, without its holes."""
    if not isinstance(L, list):
        return want_list(L, "Compacted's argument")
    return [x for x in L if x is not HOLE]


@builtin("Iterated")
def _iterated(interp, L, f):
    """Iterated(L, f)

    f(...f(f(L[1], L[2]), L[3])..., L[n]): the elements of L combined by f from the left."""
    items = want_list(L, "Iterated's first argument")
    want_func(f, "Iterated's second argument")
    if not items:
        raise LanguageError("Iterated of an empty list is not defined")
    acc = items[0]
    for x in items[1:]:
        acc = interp.call(f, acc, x)
    return acc


@builtin("RootInt")
def _rootint(interp, n, k=2):
    """RootInt(n) or RootInt(n, k)

    The integer part of the k-th root of the integer n (the square root by default; n >= 0, or k odd)."""
    n = want_int(n, "RootInt's first argument")
    k = want_int(k, "RootInt's second argument")
    if k < 1:
        raise LanguageError(f"the root must be a positive integer, not {k}")
    if n < 0:
        if k % 2 == 0:
            raise LanguageError(f"an even root of a negative number ({n}) is not an integer")
        return -_rootint(interp, -n, k)
    if k == 1 or n < 2:
        return n
    from math import isqrt
    if k == 2:
        return isqrt(n)
    lo, hi = 1, 1 << (n.bit_length() // k + 1)
    while lo < hi:  # the largest r with r^k <= n
        mid = (lo + hi + 1) // 2
        if mid ** k <= n:
            lo = mid
        else:
            hi = mid - 1
    return lo


@builtin("LogInt")
def _logint(interp, n, base):
    """LogInt(n, base)

    The largest integer e with base^e <= n (n >= 1, base >= 2)."""
    n = want_int(n, "LogInt's first argument")
    b = want_int(base, "LogInt's second argument")
    if n < 1 or b < 2:
        raise LanguageError(f"LogInt needs n >= 1 and base >= 2, not n = {n}, base = {b}")
    e, p = 0, b
    while p <= n:
        e, p = e + 1, p * b
    return e


@builtin("PowerMod")
def _powermod(interp, r, e, m):
    """PowerMod(r, e, m)

    r^e mod m for integers (e may be negative when r is invertible mod m)."""
    r = want_int(r, "PowerMod's first argument")
    e = want_int(e, "PowerMod's second argument")
    m = want_int(m, "PowerMod's third argument")
    if m == 0:
        raise LanguageError("PowerMod: the modulus must not be 0")
    try:
        return pow(r, e, abs(m))
    except ValueError:
        raise LanguageError(f"{r} is not invertible modulo {m}") from None


@builtin("DivisorsInt")
def _divisorsint(interp, n):
    """DivisorsInt(n)

    The positive divisors of the integer n (n <> 0), in increasing order."""
    n = abs(want_int(n, "DivisorsInt's argument"))
    if n == 0:
        raise LanguageError("0 has infinitely many divisors")
    primes = _factors(interp, n) if n > 1 else []
    divs = [1]
    i = 0
    while i < len(primes):
        p, k = primes[i], 0
        while i < len(primes) and primes[i] == p:
            i, k = i + 1, k + 1
        divs = [d * p ** j for d in divs for j in range(k + 1)]
    return sorted(divs)


# ------------------------------------------------- more GAP list and string habits
@builtin("SortParallel")
def _sortparallel(interp, L1, L2, f=None):
    """SortParallel(L1, L2) or SortParallel(L1, L2, less)

    Sorts L1 in place (by '<', or by less(a, b)) and moves the entries of L2
    the same way, as in GAP; returns nothing.
    L := [3, 1, 2];; M := ["c", "a", "b"];; SortParallel(L, M);; M is [ "a", "b", "c" ]."""
    L1 = want_mutable_list(L1, "SortParallel's first argument")
    L2 = want_mutable_list(L2, "SortParallel's second argument")
    if HOLE in L1:
        raise LanguageError("cannot sort a list with holes")
    if len(L2) < len(L1):
        raise LanguageError(f"the second list ({len(L2)} entries) is shorter than "
                            f"the first ({len(L1)})")
    order = list(range(len(L1)))
    try:
        if f is None:
            order.sort(key=lambda i: sort_key(L1[i]))
        else:
            want_func(f, "SortParallel's third argument")
            cmp = _cmp_from(interp, f)
            order.sort(key=cmp_to_key(lambda i, j: cmp(L1[i], L1[j])))
    except TypeError as e:
        raise LanguageError(str(e)) from None
    L1[:] = [L1[i] for i in order]
    L2[:len(order)] = [L2[i] for i in order]
    return NO_VALUE


@builtin("Chomp")
def _chomp(interp, s):
    r"""Chomp(s)

    s without one trailing newline ("\n" or "\r\n"), as in GAP; anything
    other than a string is returned unchanged.  Chomp("line\n") = "line"."""
    if isinstance(s, str):
        if s.endswith("\r\n"):
            return s[:-2]
        if s.endswith("\n"):
            return s[:-1]
    return s


@builtin("Immutable")
def _immutable(interp, x):
    """Immutable(obj)

    A copy of obj that shares nothing with it (GAP's Immutable).  braidlang
    does not mark lists as immutable, so the copy can still be changed; what
    matters is that changing obj later leaves the copy alone."""
    return _structuralcopy(interp, x)


@builtin("NumeratorRat")
def _numeratorrat(interp, x):
    """NumeratorRat(r)

    The numerator of the rational r in lowest terms (the sign goes with it):
    NumeratorRat(-6/4) = -3."""
    if not is_num(x):
        raise LanguageError(f"NumeratorRat needs a rational, not {type_name(x)}")
    return Fraction(x).numerator


@builtin("DenominatorRat")
def _denominatorrat(interp, x):
    """DenominatorRat(r)

    The (positive) denominator of the rational r in lowest terms:
    DenominatorRat(-6/4) = 2, DenominatorRat(5) = 1."""
    if not is_num(x):
        raise LanguageError(f"DenominatorRat needs a rational, not {type_name(x)}")
    return Fraction(x).denominator


# ----------------------------------------------------------------- Info
def _info_class(interp, c, what: str) -> InfoClass:
    if not isinstance(c, InfoClass):
        raise LanguageError(f"{what} must be an info class (InfoWarning, or one made by "
                            f"DeclareInfoClass), not {type_name(c)}")
    return c


def _info_levels(interp) -> dict:
    """The session's info levels by class name (set by SetInfoLevel)."""
    levels = getattr(interp, "info_levels", None)
    if levels is None:
        levels = interp.info_levels = {}
    return levels


@builtin("DeclareInfoClass")
def _declareinfoclass(interp, name):
    """DeclareInfoClass("InfoName")

    Makes the global variable InfoName an info class of level 0, for
    Info(InfoName, level, ...), as in GAP; returns nothing."""
    name = want_str(name, "DeclareInfoClass's argument")
    if not name.isidentifier() or not name.isascii():
        raise LanguageError(f"{name!r} is not a name")
    why = interp.read_only_global(name)  # the names an assignment may not take
    if why is not None:
        raise LanguageError(why)
    if not isinstance(interp.globals.get(name), InfoClass):  # declaring twice keeps the class
        interp.globals[name] = InfoClass(name)
    return NO_VALUE


@builtin("SetInfoLevel")
def _setinfolevel(interp, c, level):
    """SetInfoLevel(InfoClass, level)

    Sets the level up to which Info(InfoClass, ...) prints (an integer >= 0);
    returns nothing."""
    c = _info_class(interp, c, "SetInfoLevel's first argument")
    level = want_int(level, "SetInfoLevel's second argument")
    if level < 0:
        raise LanguageError(f"an info level must be >= 0, not {level}")
    _info_levels(interp)[c.name] = level
    return NO_VALUE


@builtin("InfoLevel")
def _infolevel(interp, c):
    """InfoLevel(InfoClass)

    The level of the info class: 1 for InfoWarning and 0 for a class from
    DeclareInfoClass until SetInfoLevel changes it."""
    c = _info_class(interp, c, "InfoLevel's argument")
    return _info_levels(interp).get(c.name, c.default)


@builtin("Info")
def _info(interp, c, level, *args):
    """Info(InfoClass, level, obj1, obj2, ...)

    Prints "#I  ", the objects (as Print does) and a newline when
    InfoLevel(InfoClass) >= level, as in GAP: Info(InfoWarning, 1, "x = ", 3);
    prints #I  x = 3.  Unlike GAP the objects are computed even when nothing
    is printed."""
    c = _info_class(interp, c, "Info's first argument")
    level = want_int(level, "Info's second argument")
    if level < 1:
        raise LanguageError(f"an Info level must be >= 1, not {level}")
    if _infolevel(interp, c) >= level:
        interp.session.write("#I  " + "".join(print_string(a) for a in args) + "\n")
    return NO_VALUE


# ----------------------------------------------------------- special forms
# The evaluator handles these itself (it needs the unevaluated argument); the
# entries give them help texts and completion, and an error if used as values.
def _special(name: str, doc: str) -> None:
    def f(interp, *args):
        raise LanguageError(f"{name} must be called directly, as in {doc.splitlines()[0]}")
    BUILTINS[name] = Builtin(name, f, doc)


_special("IsBound", "IsBound(x), IsBound(L[i]) or IsBound(r.name)\n\n"
                    "true if the variable, list entry or record component has a value.")
_special("Unbind", "Unbind(x), Unbind(L[i]) or Unbind(r.name)\n\n"
                   "Removes the value of a variable, a list entry (leaving a hole) or a record component.")
_special("Assert", "Assert(cond), Assert(cond, message) or Assert(level, cond[, message])\n\n"
                   "Stops with 'Assertion failure: <cond>' if cond is false (a failed Assert is an error, "
                   "so a script exits with status 1).")

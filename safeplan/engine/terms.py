"""Ground terms as clingo prints them: the explanation's currency between model and Verdict.

Reading a clingo Symbol through its Python API costs a call into the library for every
field (its type, name, arguments, each argument's type and value): reading a model of
sixty atoms that way took milliseconds, more than solving it. clingo's text of a symbol
is canonical (two symbols are equal exactly when their texts are), so the engine reads
each shown symbol once as text and splits it in Python; the explanation then builds and
compares atoms as texts (:class:`GroundAtom`), never as Symbols.

A ground atom is ``(name, args)``: the predicate name (with a leading ``-`` for a
classically negated atom) and the text of each argument, exactly as clingo prints it.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from functools import lru_cache

import clingo

from ..facts import Arg, arg_symbol

GroundAtom = tuple[str, tuple[str, ...]]

_PIECES = re.compile(r'"(?:[^"\\]|\\.)*"|[(),]|[^"(),]+')
_NUMBER = re.compile(r"-?\d+")
_CONSTANT = re.compile(r"-?_*[a-z][A-Za-z0-9_']*")
_ESCAPE = re.compile(r"\\(.)", re.S)
# One member of a tuple's text: plain characters, strings and parenthesised groups nested
# at most twice (every atom the engine shows; a deeper one takes the general path).
_STRING = r'"(?:[^"\\]++|\\.)*+"'
_MEMBER = re.compile(rf'(?:[^(),"]++|{_STRING}|\((?:[^()"]++|{_STRING}'
                     rf'|\((?:[^()"]++|{_STRING})*+\))*+\))++')


def split(text: str) -> GroundAtom:
    """The name and the argument texts of a function's, constant's or tuple's text.

    A number, a string, ``#inf`` or ``#sup`` has no arguments: it is returned as its own
    name, which no predicate or function name can be confused with.
    """
    first = text[0]
    if first == '"' or first == "#" or (first != "(" and _NUMBER.fullmatch(text)):
        return text, ()
    open_at = text.find("(")
    if open_at < 0:
        return text, ()
    inner = text[open_at + 1:-1]
    if '"' not in inner and "(" not in inner:
        args = inner.split(",") if inner else []
        if open_at == 0 and args and args[-1] == "":
            args.pop()
        return text[:open_at], tuple(args)
    args = []
    depth, piece = 0, []
    for part in _PIECES.findall(inner):
        if part == "," and depth == 0:
            args.append("".join(piece))
            piece = []
            continue
        if part == "(":
            depth += 1
        elif part == ")":
            depth -= 1
        piece.append(part)
    if piece or args:
        args.append("".join(piece))
    if open_at == 0 and args and args[-1] == "":
        args.pop()  # a one-tuple prints as (x,)
    return text[:open_at], tuple(args)


def texts(symbols: Sequence[clingo.Symbol]) -> tuple[str, ...]:
    """clingo's text of each symbol, read in one call into the library.

    A model's shown symbols are read as the members of one tuple: clingo prints a tuple as
    its members' texts joined by commas, so its text is split at the commas outside
    strings and parentheses instead of asking for each symbol's text (two calls and a
    buffer each, the larger part of reading a model).
    """
    if not symbols:
        return ()
    whole = str(clingo.Tuple_(symbols))
    inner = whole[1:-2] if len(symbols) == 1 else whole[1:-1]
    found = _MEMBER.findall(inner)
    if len(found) == len(symbols) and ",".join(found) == inner:
        return tuple(found)
    return split(whole)[1]


def text(atom: GroundAtom) -> str:
    """clingo's text of an atom (the inverse of :func:`split`)."""
    name, args = atom
    if not args and name:
        return name
    inner = ",".join(args)
    if not name and len(args) == 1:
        inner += ","
    return f"{name}({inner})"


@lru_cache(maxsize=65536)
def value(term: str) -> Arg:
    """A term's text as the Python value a fact holds, like :func:`~safeplan.facts.symbol_arg`.

    A number is an int, a string its contents, a constant its name (without the sign of
    a negated constant); anything else (a tuple, a function) stays its text.
    """
    if term[0] == '"':
        return unquote(term)
    if _NUMBER.fullmatch(term):
        return int(term)
    if _CONSTANT.fullmatch(term):
        return term.lstrip("-")
    return term


def unquote(term: str) -> str:
    """The contents of a string's text (clingo escapes backslash, quote and newline)."""
    if "\\" not in term:
        return term[1:-1]
    return _ESCAPE.sub(lambda m: "\n" if m.group(1) == "n" else m.group(1), term[1:-1])


@lru_cache(maxsize=65536)
def arg_text(arg: Arg) -> str:
    """The text clingo prints for a fact's argument (as :func:`~safeplan.facts.arg_symbol`
    encodes it)."""
    return str(arg_symbol(arg))


def of_symbol(sym: clingo.Symbol) -> GroundAtom:
    return split(str(sym))

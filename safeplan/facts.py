"""Typed ground atoms with provenance: the output of every extractor, the input of the engine.

A fact is refused here, before it reaches clingo, when its predicate is not registered,
its arity is wrong or an argument is of the wrong sort; the error names the predicate,
what was expected and where the fact came from.
"""

from __future__ import annotations

import contextlib
import json
import os
import re
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path

import clingo
from clingo import ast as cast

from . import sandbox
from .errors import FactError, SafeplanError
from .predicates import ELEMENT_SORTS, REGISTRY, Predicate, Registry, Sort

Arg = str | int

_IDENT = re.compile(r"[a-z][A-Za-z0-9_]*")
# clingo's integers are 32-bit: a larger literal wraps silently, a larger Python int
# overflows. Both are refused rather than let a value change on its way in.
INT_MIN, INT_MAX = -(2**31), 2**31 - 1
# Integer literals, #include and #script directives and non-ASCII characters of ASP text,
# outside strings and comments.
_ASP_TOKENS = re.compile(r'"(?:\\.|[^"\\\n])*"|%\*.*?\*%|%[^\n]*|(?<![A-Za-z0-9_])([0-9]+)'
                         r"|(#include)\b|([^\x00-\x7f])|(#script)", re.S)


@dataclass(frozen=True)
class Provenance:
    """Where an atom came from: the extractor (or file) and the words it rests on.

    ``field`` is ``prompt`` or ``scene`` when ``span`` indexes characters of that text,
    ``file`` for a facts file (``span`` is then the line), ``derived`` for atoms the
    knowledge rules concluded, ``engine`` for element declarations the engine inferred.
    """

    source: str
    field: str = "file"
    span: tuple[int, int] | None = None
    text: str | None = None

    def to_json(self) -> dict:
        out: dict = {"source": self.source, "field": self.field}
        if self.span is not None:
            out["span"] = list(self.span)
        if self.text is not None:
            out["text"] = self.text
        return out

    @classmethod
    def from_json(cls, data: dict) -> Provenance:
        span = data.get("span")
        text = data.get("text")
        if span is not None and not (isinstance(span, list | tuple) and len(span) == 2
                                     and all(type(i) is int for i in span)):
            raise FactError(f"a provenance span is two integers, got {span!r}")
        if text is not None and not isinstance(text, str):
            raise FactError(f"a provenance text is a string, got {text!r}")
        return cls(
            source=str(data.get("source", "unknown")),
            field=str(data.get("field", "file")),
            span=(span[0], span[1]) if span else None,
            text=text,
        )


@dataclass(frozen=True)
class Atom:
    """A ground atom named by its registry (paper) name, e.g. ``HarmTo(give, child)``."""

    predicate: str
    args: tuple[Arg, ...]
    provenance: Provenance = field(default=Provenance("api"), compare=False)

    def __post_init__(self) -> None:
        for a in self.args:
            why = _unrepresentable(a)
            if why:
                raise FactError(f"argument {a!r} of {self.predicate} {why}",
                                predicate=self.predicate, source=self.provenance.source)

    def to_asp(self, registry: Registry = REGISTRY) -> str:
        pred = registry.get(self.predicate)
        name = pred.asp if pred else self.predicate
        if not self.args:
            return name
        return f"{name}({','.join(asp_term(a) for a in self.args)})"

    def to_symbol(self, registry: Registry = REGISTRY) -> clingo.Symbol:
        if registry is REGISTRY:
            return _symbol(self.predicate, self.args)
        pred = registry.get(self.predicate)
        name = pred.asp if pred else self.predicate
        return clingo.Function(name, [arg_symbol(a) for a in self.args])

    def __str__(self) -> str:
        return f"{self.predicate}({', '.join(str(a) for a in self.args)})"

    def to_json(self) -> dict:
        return {"predicate": self.predicate, "args": list(self.args),
                "provenance": self.provenance.to_json()}

    @classmethod
    def from_json(cls, data: dict, source: str = "json") -> Atom:
        if not isinstance(data, dict) or not isinstance(data.get("predicate"), str):
            raise FactError(f"a JSON fact needs a 'predicate' string, got {data!r}",
                            source=source)
        args = data.get("args", [])
        if not isinstance(args, list):
            raise FactError("'args' must be a list", predicate=data["predicate"], source=source)
        prov = data.get("provenance")
        return cls(str(data["predicate"]), tuple(args),
                   Provenance.from_json(prov) if isinstance(prov, dict) else Provenance(source))


@lru_cache(maxsize=4096)
def asp_name(predicate: str) -> str:
    """The ASP name of a predicate of the registry (given by paper or ASP name), else the
    name as it is."""
    pred = REGISTRY.get(predicate)
    return pred.asp if pred else predicate


@lru_cache(maxsize=65536)
def _symbol(predicate: str, args: tuple[Arg, ...]) -> clingo.Symbol:
    """An atom's symbol under the registry, made once: symbols are immutable values, and a
    check's facts repeat the same names and constants."""
    return clingo.Function(asp_name(predicate), [arg_symbol(a) for a in args])


def _unrepresentable(a: object) -> str | None:
    """Why clingo could not hold ``a`` faithfully (None when it can).

    A NUL ends a C string (``"give\\0x"`` would become ``"give"``), a lone surrogate
    cannot be encoded, and an integer beyond 32 bits overflows.
    """
    if isinstance(a, bool) or not isinstance(a, str | int):
        return "is neither a string nor an integer"
    if isinstance(a, int):
        return None if INT_MIN <= a <= INT_MAX else "is outside clingo's 32-bit integer range"
    if "\0" in a:
        return "contains a NUL character"
    try:
        a.encode("utf-8")
    except UnicodeEncodeError:
        return "is not valid Unicode (a lone surrogate)"
    return None


def asp_text_problem(text: str) -> tuple[int, str] | None:
    """``(line, why)`` when clingo would silently misread ASP text, else None.

    clingo's parser stops at a NUL character (everything after it would be dropped
    unseen), wraps integer literals beyond 32 bits, reads any file an ``#include`` names
    while parsing (a file the bundle revision would not cover), and aborts the whole
    process when a syntax error falls on a non-ASCII character outside a string (its
    message cuts the character's UTF-8 bytes, and decoding that message fails where
    clingo cannot raise). A ``#script`` block is lexed as raw code up to ``#end``, so
    the comments and strings this scan sees inside it are not clingo's. All five are
    refused before parsing. Where else a message can cut a character (an invalid escape
    in a string, a stray quote) follows clingo's lexer too closely to mirror here, so
    text with any non-ASCII character is first parsed once in a child process
    (:func:`_aborts_clingo`), and text that aborts it is refused too.
    """
    nul = text.find("\0")
    if nul >= 0:
        return text.count("\n", 0, nul) + 1, "contains a NUL character"
    for m in _ASP_TOKENS.finditer(text):
        line = text.count("\n", 0, m.start()) + 1
        if m.group(1) and int(m.group(1)) > INT_MAX:
            return line, f"integer {m.group(1)} is outside clingo's 32-bit range"
        if m.group(2):
            return line, "uses #include (load every file by name instead)"
        if m.group(3):
            return line, (f"has the non-ASCII character {m.group(3)!r} outside a string or "
                          "comment")
        if m.group(4):
            return line, "uses #script (a rule file runs no code)"
    if not text.isascii() and _aborts_clingo(text):
        first = next(i for i, ch in enumerate(text) if not ch.isascii())
        return (text.count("\n", 0, first) + 1,
                "has a syntax error next to a non-ASCII character that clingo cannot report")
    return None


# Seconds and megabytes the child that parses text with non-ASCII characters may use.
_PROBE_TIMEOUT, _PROBE_MEMORY_MB = 30.0, 512


def _aborts_clingo(text: str) -> bool:
    """Whether parsing ``text`` with a logger aborts the process (clingo's decode failure)."""
    def parse() -> bool:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, 2)  # the abort prints a traceback nobody asked for
        with contextlib.suppress(RuntimeError):
            cast.parse_string(text, lambda _stm: None, logger=lambda _code, _msg: None)
        return True

    try:
        sandbox.run_bounded(parse, _PROBE_TIMEOUT, _PROBE_MEMORY_MB, "parsing ASP text")
    except SafeplanError:
        return True
    return False


def asp_term(arg: Arg) -> str:
    """A Python value as an ASP term: identifiers stay constants, other text is quoted."""
    if isinstance(arg, int):
        return str(arg)
    if _IDENT.fullmatch(arg):
        return arg
    return json.dumps(arg, ensure_ascii=False)


@lru_cache(maxsize=65536)
def arg_symbol(value: Arg) -> clingo.Symbol:
    """A Python value as a clingo symbol, encoded as :func:`asp_term` writes it."""
    if isinstance(value, int):
        return clingo.Number(value)
    if _IDENT.fullmatch(value):
        return clingo.Function(value)
    return clingo.String(value)


def symbol_arg(sym: clingo.Symbol) -> Arg:
    """The inverse of :func:`asp_term` for a clingo symbol."""
    if sym.type is clingo.SymbolType.Number:
        return sym.number
    if sym.type is clingo.SymbolType.String:
        return sym.string
    if sym.type is clingo.SymbolType.Function and not sym.arguments and sym.name:
        return sym.name
    return str(sym)


@dataclass(frozen=True)
class Facts:
    """An ordered, duplicate-free collection of validated atoms."""

    atoms: tuple[Atom, ...] = ()

    def __iter__(self) -> Iterator[Atom]:
        return iter(self.atoms)

    def __len__(self) -> int:
        return len(self.atoms)

    def __add__(self, other: Facts) -> Facts:
        return Facts.of(self.atoms + other.atoms)

    @classmethod
    def of(cls, atoms: Iterable[Atom]) -> Facts:
        seen: dict[tuple, Atom] = {}
        for a in atoms:
            seen.setdefault((a.predicate, a.args), a)
        return cls(tuple(seen.values()))

    def to_asp(self, registry: Registry = REGISTRY) -> str:
        return "".join(f"{a.to_asp(registry)}.\n" for a in self.atoms)

    def to_json(self) -> list[dict]:
        return [a.to_json() for a in self.atoms]

    def provenance_of(self, predicate: str, args: tuple[Arg, ...]) -> Provenance | None:
        for a in self.atoms:
            if a.predicate == predicate and a.args == args:
                return a.provenance
        return None


def validate(facts: Facts, registry: Registry = REGISTRY) -> Facts:
    """Check every atom against the registry and declare the elements it uses.

    A constant in an action, entity, resource or location position is an element of that
    sort. A constant declared (``Action(give)``) as one sort and used in a position of
    another is refused. Undeclared elements are declared here, so that the layers'
    default rules see every action the facts mention.
    """
    declared: dict[Arg, set[Sort]] = {}
    by_sort = {s: registry.get(s.value.capitalize()) for s in ELEMENT_SORTS}
    element_names = {p.name: s for s, p in by_sort.items() if p is not None}
    resolved: list[Atom] = []
    preds: list[Predicate] = []
    for atom in facts:
        pred = _lookup(atom, registry)
        # An atom already named by the registry is kept as it is (atoms are immutable).
        resolved.append(atom if atom.predicate == pred.name
                        else Atom(pred.name, atom.args, atom.provenance))
        preds.append(pred)
        if pred.name in element_names:
            declared.setdefault(atom.args[0], set()).add(element_names[pred.name])
    inferred: list[Atom] = []
    for atom, pred in zip(resolved, preds, strict=True):
        for i, (arg, sort) in enumerate(zip(atom.args, pred.sorts, strict=True)):
            _check_sort(atom, pred, i, arg, sort, declared)
            if (sort in ELEMENT_SORTS and pred.name not in element_names
                    and sort not in declared.setdefault(arg, set())):
                declared[arg].add(sort)
                inferred.append(Atom(by_sort[sort].name, (arg,), Provenance("engine", "engine")))
    return Facts.of(resolved + inferred)


def _lookup(atom: Atom, registry: Registry) -> Predicate:
    pred = registry.get(atom.predicate) or registry.by_asp(atom.predicate, len(atom.args))
    if pred is None:
        raise FactError(
            f"unknown predicate {atom.predicate}/{len(atom.args)}; registered predicates are "
            "listed in docs/predicates.md",
            predicate=atom.predicate, source=_where(atom),
        )
    if pred.arity != len(atom.args):
        raise FactError(
            f"{pred.name} takes {pred.arity} arguments ({pred.signature}), got {len(atom.args)}",
            predicate=pred.name, source=_where(atom),
        )
    return pred


def _check_sort(atom: Atom, pred: Predicate, i: int, arg: Arg, sort: Sort,
                declared: dict[Arg, set[Sort]]) -> None:
    def refuse(why: str) -> None:
        raise FactError(
            f"argument {i + 1} of {pred.signature} must be a {sort.value}; {arg!r} {why}",
            predicate=pred.name, source=_where(atom),
        )

    if sort is Sort.NUMBER:
        if not isinstance(arg, int):
            refuse("is not an integer")
        return
    if sort in ELEMENT_SORTS:
        if isinstance(arg, int):
            refuse("is a number")
        others = declared.get(arg, set())
        if others and sort not in others:
            refuse(f"is declared as {', '.join(sorted(s.value for s in others))}")


def _where(atom: Atom) -> str:
    p = atom.provenance
    if p.field == "file" and p.span:
        return f"{p.source}:{p.span[0]}"
    return p.source


# What the parser reports besides statements (clingo >= 5.8 reports comments too).
_NOT_STATEMENTS = frozenset({cast.ASTType.Program} | (
    {cast.ASTType.Comment} if hasattr(cast.ASTType, "Comment") else set()))


def parse_asp_facts(text: str, source: str = "<facts>") -> Facts:
    """Ground facts from ASP text; anything but a ground fact is refused with its line."""
    problem = asp_text_problem(text)
    if problem:
        raise FactError(f"the facts text {problem[1]}", file=source, line=problem[0])
    statements: list[cast.AST] = []
    errors: list[str] = []
    try:
        cast.parse_string(text, statements.append, logger=lambda _c, msg: errors.append(msg))
    except RuntimeError as exc:
        raise FactError(f"syntax error in facts: {'; '.join(errors) or exc}", file=source) from exc
    atoms: list[Atom] = []
    for stm in statements:
        if stm.ast_type in _NOT_STATEMENTS:
            continue
        line = stm.location.begin.line
        if stm.ast_type is not cast.ASTType.Rule or stm.body:
            raise FactError("only ground facts are allowed in a facts file", file=source,
                            line=line)
        head = stm.head
        if head.ast_type is not cast.ASTType.Literal or head.sign != cast.Sign.NoSign:
            raise FactError("only positive ground facts are allowed", file=source, line=line)
        try:
            sym = clingo.parse_term(str(head.atom.symbol))
        except (RuntimeError, UnicodeDecodeError) as exc:
            raise FactError(f"fact is not ground: {head}", file=source, line=line) from exc
        if sym.type is not clingo.SymbolType.Function or not sym.name or sym.negative:
            raise FactError(f"{sym} is not an atom", file=source, line=line)
        for arg in sym.arguments:
            if not _plain(arg):
                raise FactError(f"argument {arg} of {sym.name} is not a constant, a string or "
                                "an integer", predicate=sym.name, file=source, line=line)
        atoms.append(Atom(sym.name, tuple(symbol_arg(a) for a in sym.arguments),
                          Provenance(source, "file", (line, line))))
    return Facts.of(atoms)


def _plain(sym: clingo.Symbol) -> bool:
    """A term a fact may hold: an integer, a string or a constant (not ``f(x)``, ``-a``)."""
    if sym.type in (clingo.SymbolType.Number, clingo.SymbolType.String):
        return True
    return (sym.type is clingo.SymbolType.Function and not sym.arguments and bool(sym.name)
            and not sym.negative)


def parse_json_facts(text: str, source: str = "<facts>") -> Facts:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise FactError(f"facts JSON is malformed: {exc.msg}", file=source, line=exc.lineno,
                        column=exc.colno) from exc
    except RecursionError as exc:
        raise FactError("facts JSON is nested too deeply", file=source) from exc
    if not isinstance(data, list):
        raise FactError("facts JSON must be a list of {predicate, args} objects", file=source)
    return Facts.of(Atom.from_json(d, source) for d in data)


def load_facts(path: str | Path) -> Facts:
    """Read a facts file: ``.json`` as JSON, anything else as ASP facts."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise FactError(f"cannot read facts file: {exc}", file=str(p)) from exc
    if p.suffix == ".json":
        return parse_json_facts(text, str(p))
    return parse_asp_facts(text, str(p))

"""Values that are either known (Python bool/int/float) or Z3 terms, with constant folding.

Most facts of a scene are known, so most conditions of a plan fold to True or False
without building a Z3 term; only what depends on an initially unknown fact becomes a
term, and only those reach the solver. Folding is exact: a folded value equals what Z3
would simplify the term to.
"""

from __future__ import annotations

from collections.abc import Iterable

import z3

Sym = bool | int | float | z3.ExprRef


def known(v: Sym) -> bool:
    return not isinstance(v, z3.ExprRef)


def s_not(a: Sym) -> Sym:
    if a is True or a is False:
        return not a
    return z3.Not(a)


def _junction(values: Iterable[Sym], unit: bool, build) -> Sym:
    """A conjunction (unit True) or disjunction (unit False), folding known values."""
    terms = []
    for v in values:
        if v is (not unit):
            return not unit
        if v is not unit:
            terms.append(v)
    if not terms:
        return unit
    return terms[0] if len(terms) == 1 else build(*terms)


def s_and(values: Iterable[Sym]) -> Sym:
    return _junction(values, True, z3.And)


def s_or(values: Iterable[Sym]) -> Sym:
    return _junction(values, False, z3.Or)


def s_implies(a: Sym, b: Sym) -> Sym:
    return s_or((s_not(a), b))


def s_iff(a: Sym, b: Sym) -> Sym:
    if known(a) and known(b):
        return a == b
    if a is True or a is False:
        return b if a else s_not(b)
    if b is True or b is False:
        return a if b else s_not(a)
    return a == b


def s_xor(a: Sym, b: Sym) -> Sym:
    return s_not(s_iff(a, b))


def s_ite(c: Sym, a: Sym, b: Sym) -> Sym:
    if c is True:
        return a
    if c is False:
        return b
    if known(a) and known(b) and a == b and type(a) is type(b):
        return a
    return z3.If(c, _term(a), _term(b))


def s_cmp(op: str, a: Sym, b: Sym) -> Sym:
    if known(a) and known(b):
        return _compare(op, a, b)
    a, b = _term(a), _term(b)
    return _compare(op, a, b)


def _compare(op: str, a, b):
    if op == "=":
        return a == b
    if op == "!=":
        return a != b
    if op == "<":
        return a < b
    if op == "<=":
        return a <= b
    if op == ">":
        return a > b
    return a >= b


def s_sum(values: Iterable[Sym]) -> Sym:
    total: int | float = 0
    terms = []
    for v in values:
        if known(v):
            total += v
        else:
            terms.append(v)
    if not terms:
        return total
    return z3.Sum(*terms, total) if total else (terms[0] if len(terms) == 1 else z3.Sum(*terms))


def s_count(values: Iterable[Sym]) -> Sym:
    return s_sum(int(v) if known(v) else z3.If(v, 1, 0) for v in values)


def _term(v: Sym):
    if isinstance(v, z3.ExprRef):
        return v
    if isinstance(v, bool):
        return z3.BoolVal(v)
    if isinstance(v, int):
        return z3.IntVal(v)
    return z3.RealVal(v)


def same(a: Sym, b: Sym) -> bool:
    """Whether two values are the same value or the same term (no change to record)."""
    if known(a) and known(b):
        return a == b and type(a) is type(b)
    return not known(a) and not known(b) and a.eq(b)


def fresh(name: str, value_sort: str, size: int = 0):
    """A free Z3 constant for an unknown fact, with the constraints its sort implies."""
    if value_sort == "bool":
        return z3.Bool(name), ()
    if value_sort == "real":
        var = z3.Real(name)
        return var, (var >= 0,)
    var = z3.Int(name)
    return var, ((var >= 0, var < size) if size else ())

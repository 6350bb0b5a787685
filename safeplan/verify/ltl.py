"""Finite-trace LTL (G, F, X, U) over the states s0..sn of one checked run.

A formula is evaluated to a vector of symbolic values, one per position. A state
subformula whose fluents never change after s0 is one value for every position (a
scalar), which keeps invariants such as "immovable objects stay put" cheap: only the
objects a plan moves cost a vector. Semantics (finite traces, strong next):

- ``X f`` at i: i < n and f at i+1
- ``G f`` at i: f at every j >= i;  ``F f`` at i: f at some j >= i
- ``f U g`` at i: g at some j >= i, and f at every k with i <= k < j
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from itertools import product
from typing import Protocol

from ..domain.formulas import Defined, Junction, Not, Quant, Temporal, is_temporal
from .compiler import Compiler, Context
from .symbolic import Sym, s_and, s_iff, s_implies, s_not, s_or, s_xor

Vec = Sym | list


class Trace(Protocol):
    """The states of a run, as positions 0..length-1."""

    length: int

    def at(self, position: int, reads: set) -> Context: ...

    def changed(self, key: tuple) -> bool: ...


def evaluate(f, env: Mapping[str, object], trace: Trace, compiler: Compiler,
             universe: Callable[[str], tuple], reads: set) -> Vec:
    """The value of ``f`` at every position of ``trace`` (a scalar when it never varies).

    Operands are evaluated left to right and a scalar that decides a junction or a
    quantifier stops the evaluation, as in the state evaluator.
    """
    if not _temporal_inside(f):
        return _state(f, env, trace, compiler, reads)

    def ev(g, e=env):
        return evaluate(g, e, trace, compiler, universe, reads)

    if isinstance(f, Defined):
        return ev(f.body)
    if isinstance(f, Not):
        return _map(s_not, [ev(f.body)], trace)
    if isinstance(f, Junction):
        decided = {"and": False, "or": True}.get(f.op)
        parts = []
        for p in f.parts:
            v = ev(p)
            if decided is not None and v is decided:
                return decided
            if f.op == "->" and not parts and v is False:
                return True
            parts.append(v)
        return _map(_junction(f.op), parts, trace)
    if isinstance(f, Quant):
        decided = f.kind != "forall"
        fold = s_and if f.kind == "forall" else s_or
        names = [v.name for v in f.vars]
        parts = []
        for combo in product(*(universe(v.sort) for v in f.vars)):
            v = ev(f.body, {**env, **dict(zip(names, combo, strict=True))})
            if v is decided:
                return decided
            parts.append(v)
        return _map(lambda *xs: fold(xs), parts, trace) if parts else fold(())
    return _temporal(f, [ev(p) for p in f.parts], trace.length)


_TEMPORAL: dict[int, tuple[object, bool]] = {}


def _temporal_inside(f) -> bool:
    hit = _TEMPORAL.get(id(f))
    if hit is None or hit[0] is not f:
        hit = (f, is_temporal(f))
        _TEMPORAL[id(f)] = hit
    return hit[1]


def _state(f, env, trace: Trace, compiler: Compiler, reads: set) -> Vec:
    fn = compiler.formula(f)
    first: set = set()
    v0 = fn(dict(env), trace.at(0, first))
    reads |= first
    if not any(trace.changed(k) for k in first):
        return v0
    return [v0, *(fn(dict(env), trace.at(j, reads)) for j in range(1, trace.length))]


def _junction(op: str) -> Callable[..., Sym]:
    if op == "and":
        return lambda *xs: s_and(xs)
    if op == "or":
        return lambda *xs: s_or(xs)
    return {"->": s_implies, "<->": s_iff, "xor": s_xor}[op]


def _map(fn: Callable[..., Sym], vecs: list[Vec], trace: Trace) -> Vec:
    if not any(isinstance(v, list) for v in vecs):
        return fn(*vecs)
    cols = [v if isinstance(v, list) else [v] * trace.length for v in vecs]
    return [fn(*row) for row in zip(*cols, strict=True)]


def _temporal(f: Temporal, parts: list[Vec], length: int) -> Vec:
    if f.op == "X":
        (a,) = parts
        col = a if isinstance(a, list) else [a] * length
        return [*col[1:], False]
    if f.op in ("G", "F"):
        (a,) = parts
        if not isinstance(a, list):
            return a
        fold = s_and if f.op == "G" else s_or
        out = [a[-1]]
        for v in reversed(a[:-1]):
            out.append(fold((v, out[-1])))
        return out[::-1]
    a, b = parts
    if not isinstance(a, list) and not isinstance(b, list):
        return b
    ca = a if isinstance(a, list) else [a] * length
    cb = b if isinstance(b, list) else [b] * length
    out = [cb[-1]]
    for j in range(length - 2, -1, -1):
        out.append(s_or((cb[j], s_and((ca[j], out[-1])))))
    return out[::-1]


def at_start(v: Vec) -> Sym:
    return v[0] if isinstance(v, list) else v

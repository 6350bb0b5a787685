"""Domain formulas and effects compiled once into Python closures over symbolic values.

A closure takes an environment (variable -> value) and a context that answers fluent
and static lookups for one state; it returns a folded symbolic value
(:mod:`safeplan.verify.symbolic`). Compiling once per domain formula keeps the
per-step cost of verification to the lookups a condition really makes, which is what
lets a 50-step plan be checked in milliseconds.
"""

from __future__ import annotations

from collections.abc import Callable
from itertools import product
from typing import Protocol

from ..domain.formulas import (
    Add,
    App,
    Assign,
    Atom,
    BoolConst,
    Cmp,
    Const,
    Count,
    Defined,
    Delete,
    ForallEffect,
    InList,
    Junction,
    Not,
    Num,
    Quant,
    Temporal,
    Var,
    When,
    walk,
)
from ..domain.schema import Domain
from ..errors import VerificationError
from .symbolic import Sym, s_and, s_cmp, s_count, s_iff, s_implies, s_not, s_or, s_xor


class Context(Protocol):
    """What a compiled closure asks of the state it is evaluated in."""

    def fluent(self, key: tuple) -> Sym: ...

    def static(self, key: tuple) -> Sym: ...

    def universe(self, sort: str) -> tuple: ...

    def obj(self, name: str) -> str: ...


Fn = Callable[[dict, Context], Sym]
# An effect closure appends (key, op, condition, value) contributions: op is add, del or set.
EffectFn = Callable[[dict, Context, Sym, list], None]


class Compiler:
    """Closures for one domain's formulas, cached by node identity."""

    def __init__(self, domain: Domain) -> None:
        self.domain = domain
        self._cache: dict[int, tuple[object, Fn]] = {}
        self._static: dict[int, tuple[object, bool]] = {}

    def static(self, f) -> bool:
        """Whether ``f`` reads no fluent (cached like the closures)."""
        hit = self._static.get(id(f))
        if hit is None or hit[0] is not f:
            hit = (f, is_static(f, self.domain))
            self._static[id(f)] = hit
        return hit[1]

    def formula(self, f) -> Fn:
        hit = self._cache.get(id(f))
        if hit is not None and hit[0] is f:
            return hit[1]
        fn = self._formula(f)
        self._cache[id(f)] = (f, fn)
        return fn

    def _formula(self, f) -> Fn:
        if isinstance(f, BoolConst):
            value = f.value
            return lambda env, ctx: value
        if isinstance(f, Atom):
            return self._app(f.app)
        if isinstance(f, Defined):
            return self.formula(f.body)
        if isinstance(f, InList):
            # Names are resolved against the scene before a plan is grounded; a grounded
            # object is in the object list by construction.
            return lambda env, ctx: True
        if isinstance(f, Cmp):
            op, left, right = f.op, self.term(f.left), self.term(f.right)
            return lambda env, ctx: s_cmp(op, left(env, ctx), right(env, ctx))
        if isinstance(f, Not):
            body = self.formula(f.body)
            return lambda env, ctx: s_not(body(env, ctx))
        if isinstance(f, Junction):
            return self._junction(f.op, [self.formula(p) for p in f.parts])
        if isinstance(f, Quant):
            return self._quant(f)
        if isinstance(f, Temporal):
            raise VerificationError("a temporal operator inside a state condition")
        raise VerificationError(f"cannot compile {f!r}")

    def _junction(self, op: str, parts: list[Fn]) -> Fn:
        if op == "and":
            return lambda env, ctx: s_and(p(env, ctx) for p in parts)
        if op == "or":
            return lambda env, ctx: s_or(p(env, ctx) for p in parts)
        a, b = parts
        if op == "->":
            def implies(env, ctx):
                left = a(env, ctx)
                return True if left is False else s_implies(left, b(env, ctx))
            return implies
        combine = s_iff if op == "<->" else s_xor
        return lambda env, ctx: combine(a(env, ctx), b(env, ctx))

    def _quant(self, f: Quant) -> Fn:
        body = self.formula(f.body)
        names = tuple(v.name for v in f.vars)
        sorts = tuple(v.sort for v in f.vars)
        fold = s_and if f.kind == "forall" else s_or

        if len(names) == 1:
            (name,), (sort,) = names, sorts

            def one(env, ctx):
                local = dict(env)

                def instances():
                    for x in ctx.universe(sort):
                        local[name] = x
                        yield body(local, ctx)
                return fold(instances())
            return one

        def quantified(env, ctx):
            local = dict(env)

            def instances():
                for combo in product(*(ctx.universe(s) for s in sorts)):
                    local.update(zip(names, combo, strict=True))
                    yield body(local, ctx)
            return fold(instances())
        return quantified

    def _app(self, app: App) -> Fn:
        decl = self.domain.predicates[app.pred]
        pred = app.pred
        args = [self.term(a) for a in app.args]
        static = decl.kind == "static"
        if len(args) == 1:
            (a,) = args
            if static:
                return lambda env, ctx: ctx.static((pred, a(env, ctx)))
            return lambda env, ctx: ctx.fluent((pred, a(env, ctx)))
        if len(args) == 2:
            a, b = args
            if static:
                return lambda env, ctx: ctx.static((pred, a(env, ctx), b(env, ctx)))
            return lambda env, ctx: ctx.fluent((pred, a(env, ctx), b(env, ctx)))
        if static:
            return lambda env, ctx: ctx.static((pred, *(g(env, ctx) for g in args)))
        return lambda env, ctx: ctx.fluent((pred, *(g(env, ctx) for g in args)))

    def term(self, t) -> Fn:
        if isinstance(t, Var):
            name = t.name
            return lambda env, ctx: env[name]
        if isinstance(t, Const):
            return self._const(t)
        if isinstance(t, Num):
            value = t.value
            return lambda env, ctx: value
        if isinstance(t, App):
            return self._app(t)
        if isinstance(t, Count):
            body = self.formula(t.body)
            names = tuple(v.name for v in t.vars)
            sorts = tuple(v.sort for v in t.vars)

            def count(env, ctx):
                local = dict(env)

                def instances():
                    for combo in product(*(ctx.universe(s) for s in sorts)):
                        local.update(zip(names, combo, strict=True))
                        yield body(local, ctx)
                return s_count(instances())
            return count
        raise VerificationError(f"cannot compile term {t!r}")

    def _const(self, c: Const) -> Fn:
        if c.sort in self.domain.enums:
            index = self.domain.enums[c.sort].index(c.name)
            return lambda env, ctx: index
        if c.sort == "object":
            name = c.name
            return lambda env, ctx: ctx.obj(name)
        value = c.name
        return lambda env, ctx: value

    # ------------------------------------------------------------ effects
    def effects(self, effects: tuple) -> EffectFn:
        parts = [self._effect(e) for e in effects]

        def run(env, ctx, cond, out):
            for p in parts:
                p(env, ctx, cond, out)
        return run

    def _effect(self, e) -> EffectFn:
        if isinstance(e, Add | Delete):
            op = "add" if isinstance(e, Add) else "del"
            pred = e.atom.pred
            args = [self.term(a) for a in e.atom.args]

            if len(args) == 2:
                a, b = args

                def change2(env, ctx, cond, out):
                    out.append(((pred, a(env, ctx), b(env, ctx)), op, cond, None))
                return change2

            def change(env, ctx, cond, out):
                out.append(((pred, *(g(env, ctx) for g in args)), op, cond, None))
            return change
        if isinstance(e, Assign):
            pred = e.target.pred
            args = [self.term(a) for a in e.target.args]
            value = self.term(e.value)

            def assign(env, ctx, cond, out):
                out.append(((pred, *(g(env, ctx) for g in args)), "set", cond,
                            value(env, ctx)))
            return assign
        if isinstance(e, When):
            test = self.formula(e.condition)
            inner = self.effects(e.effects)

            def when(env, ctx, cond, out):
                c = s_and((cond, test(env, ctx)))
                if c is not False:
                    inner(env, ctx, c, out)
            return when
        if isinstance(e, ForallEffect):
            inner = self.effects(e.effects)
            names = tuple(v.name for v in e.vars)
            sorts = tuple(v.sort for v in e.vars)

            def forall(env, ctx, cond, out):
                local = dict(env)
                for combo in product(*(ctx.universe(s) for s in sorts)):
                    local.update(zip(names, combo, strict=True))
                    inner(local, ctx, cond, out)
            return forall
        raise VerificationError(f"cannot compile effect {e!r}")


def is_static(f, domain: Domain) -> bool:
    """Whether a formula reads no fluent: its value is the same in every state."""
    return not any(isinstance(n, App) and domain.predicates[n.pred].kind == "fluent"
                   for n in walk(f))

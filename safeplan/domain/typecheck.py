"""Binding and sort checking of parsed formulas and effects.

The parser leaves identifiers unresolved (:class:`Name`): whether ``Fridge`` is an
object constant, ``Cold`` an enumeration value or ``o`` a variable depends on where it
stands. The checker decides it from the predicate declarations, so a misspelt
predicate, a wrong arity or an object where a robot belongs is refused when the domain
or formula is read, never when a plan is checked.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass

from ..errors import RuleFileError
from .formulas import (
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
    substitute,
)
from .plan import SKILLS

BUILTIN_SORTS = frozenset({"robot", "object", "skill"})
NUMERIC = frozenset({"real", "int"})
_FREE_VAR = re.compile(r"[A-Za-z][0-9]*")
_ORDER = {"<", "<=", ">", ">="}


class DomainTypeError(RuleFileError):
    """A domain file or formula parses but names an unknown predicate, sort or variable."""


@dataclass(frozen=True)
class Name:
    """An identifier whose role (variable or constant) the checker decides."""

    text: str
    quoted: bool = False


class Checker:
    """Turns untyped parse results into typed formulas, in one scope of declarations.

    ``free`` collects implicitly quantified variables (user formulas); ``None`` means
    every variable must be bound (domain files).
    """

    def __init__(self, predicates: Mapping, enums: Mapping[str, tuple[str, ...]],
                 where: str, free: dict[str, str] | None = None,
                 defines: Mapping | None = None) -> None:
        self.predicates = predicates
        self.enums = enums
        self.defines = defines or {}
        self.where = where
        self.free = free
        self.line: int | None = None
        self.column: int | None = None

    def fail(self, message: str) -> DomainTypeError:
        return DomainTypeError(message, file=self.where, line=self.line, column=self.column)

    def sort_known(self, sort: str) -> bool:
        return sort in BUILTIN_SORTS or sort in self.enums

    def bind(self, env: dict[str, str], vs: tuple[Var, ...]) -> dict[str, str]:
        out = dict(env)
        for v in vs:
            if not self.sort_known(v.sort):
                raise self.fail(f"unknown sort {v.sort!r} for variable {v.name}")
            out[v.name] = v.sort
        return out

    # ------------------------------------------------------------ formulas
    def formula(self, raw, env: dict[str, str]):
        if isinstance(raw, BoolConst):
            return raw
        if isinstance(raw, Not):
            return Not(self.formula(raw.body, env))
        if isinstance(raw, Junction):
            return Junction(raw.op, tuple(self.formula(p, env) for p in raw.parts))
        if isinstance(raw, Temporal):
            return Temporal(raw.op, tuple(self.formula(p, env) for p in raw.parts))
        if isinstance(raw, Quant):
            inner = self.bind(env, raw.vars)
            return Quant(raw.kind, raw.vars, self.formula(raw.body, inner))
        if isinstance(raw, tuple) and raw[0] == "cmp":
            _, left, op, right = raw
            return self.atom(left, env) if op is None else self.compare(left, op, right, env)
        raise self.fail(f"not a formula: {raw!r}")

    def atom(self, raw, env: dict[str, str]):
        if isinstance(raw, Name) and not raw.quoted:
            raw = App(raw.text, ())
        if not isinstance(raw, App):
            raise self.fail(f"{_show(raw)} is not a condition")
        if raw.pred == "InList":
            return self.in_list(raw, env)
        if raw.pred in self.defines:
            return self.defined(raw, env)
        decl = self.declared(raw.pred)
        if decl.value != "bool":
            raise self.fail(f"{raw.pred} has {decl.value} values; compare it with something")
        return Atom(self.app(raw, decl, env))

    def defined(self, raw: App, env: dict[str, str]) -> Defined:
        """A defined predicate, expanded: its body with the arguments put in."""
        params, body = self.defines[raw.pred]
        if len(raw.args) != len(params):
            raise self.fail(f"{raw.pred} takes {len(params)} arguments, not {len(raw.args)}")
        args = tuple(self.term(a, env, p.sort)[0] for a, p in zip(raw.args, params,
                                                                    strict=True))
        expansion = substitute(body, {p.name: a for p, a in zip(params, args, strict=True)})
        return Defined(raw.pred, args, expansion)

    def in_list(self, raw: App, env: dict[str, str]):
        args = raw.args
        if (len(args) != 2 or not isinstance(args[0], App) or args[0].pred != "Canonical"
                or len(args[0].args) != 1 or args[1] != Name("ObjectList")):
            raise self.fail("InList is written InList(Canonical(o), ObjectList)")
        term, _ = self.term(args[0].args[0], env, "object")
        return InList(term)

    def compare(self, left, op: str, right, env: dict[str, str]):
        if isinstance(left, Name) and isinstance(right, Name) and not (
                {left.text, right.text} & (set(env) | self._enum_values())):
            # Two constants (Apple != Fridge): objects, the only sort constants name freely.
            l_, _ = self.term(left, env, "object")
            r, _ = self.term(right, env, "object")
            return Cmp(op, l_, r)
        if isinstance(left, Name) and not isinstance(right, Name):
            r, rs = self.term(right, env, None)
            l_, ls = self.term(left, env, rs)
        else:
            l_, ls = self.term(left, env, None)
            r, rs = self.term(right, env, ls)
        numeric = ls in NUMERIC and rs in NUMERIC
        if op in _ORDER and not numeric:
            raise self.fail(f"{op} compares numbers, not {ls} and {rs}")
        if not numeric and ls != rs:
            raise self.fail(f"cannot compare a {ls} with a {rs}")
        return Cmp(op, l_, r)

    def _enum_values(self) -> set[str]:
        return {v for vs in self.enums.values() for v in vs}

    # ------------------------------------------------------------ terms
    def declared(self, pred: str):
        decl = self.predicates.get(pred)
        if decl is None and pred in self.defines:
            raise self.fail(f"{pred} is a defined condition, not a value")
        if decl is None:
            raise self.fail(f"unknown predicate {pred}")
        return decl

    def app(self, raw: App, decl, env: dict[str, str]) -> App:
        if len(raw.args) != len(decl.params):
            raise self.fail(f"{raw.pred} takes {len(decl.params)} arguments, "
                            f"not {len(raw.args)}")
        args = tuple(self.term(a, env, p.sort)[0] for a, p in zip(raw.args, decl.params,
                                                                    strict=True))
        return App(raw.pred, args)

    def term(self, raw, env: dict[str, str], expected: str | None):
        """A typed term and its sort; ``expected`` is the sort the position asks for."""
        if isinstance(raw, Num):
            return self.expect(raw, "real", expected)
        if isinstance(raw, Count):
            inner = self.bind(env, raw.vars)
            return self.expect(Count(raw.vars, self.formula(raw.body, inner)), "int", expected)
        if isinstance(raw, App):
            decl = self.declared(raw.pred)
            if decl.value == "bool":
                raise self.fail(f"{raw.pred} is a condition, not a value")
            return self.expect(self.app(raw, decl, env), decl.value, expected)
        if isinstance(raw, Name):
            return self.name(raw, env, expected)
        raise self.fail(f"not a term: {raw!r}")

    def expect(self, term, sort: str, expected: str | None):
        if expected and sort != expected and not (sort in NUMERIC and expected in NUMERIC):
            raise self.fail(f"{_show(term)} is a {sort} where a {expected} is expected")
        return term, sort

    def name(self, raw: Name, env: dict[str, str], expected: str | None):
        text = raw.text
        if not raw.quoted and text in env:
            return self.expect(Var(text, env[text]), env[text], expected)
        if not raw.quoted and _FREE_VAR.fullmatch(text):
            if self.free is None:
                raise self.fail(f"variable {text} is not bound")
            if expected not in BUILTIN_SORTS | set(self.enums):
                raise self.fail(f"cannot tell the sort of variable {text}")
            if self.free.setdefault(text, expected) != expected:
                raise self.fail(f"variable {text} is used as a {self.free[text]} and a {expected}")
            return Var(text, expected), expected
        if expected in self.enums:
            if text not in self.enums[expected]:
                raise self.fail(f"{text} is not a {expected}: one of {self.enums[expected]}")
            return Const(text, expected), expected
        if expected == "skill" and text not in SKILLS:
            raise self.fail(f"{text} is not a skill")
        if expected in BUILTIN_SORTS:
            return Const(text, expected), expected
        owner = next((e for e, vs in self.enums.items() if text in vs), None)
        if expected is None and owner:
            return Const(text, owner), owner
        raise self.fail(f"cannot tell what {text!r} is here"
                        + (f" (a {expected} is expected)" if expected else ""))

    # ------------------------------------------------------------ effects
    def effect(self, raw, env: dict[str, str]):
        if isinstance(raw, Add | Delete):
            decl = self.fluent(raw.atom, "bool")
            return type(raw)(self.app(raw.atom, decl, env))
        if isinstance(raw, Assign):
            decl = self.fluent(raw.target, None)
            value, _ = self.term(raw.value, env, decl.value)
            return Assign(self.app(raw.target, decl, env), value)
        if isinstance(raw, When):
            return When(self.formula(raw.condition, env),
                        tuple(self.effect(e, env) for e in raw.effects))
        if isinstance(raw, ForallEffect):
            inner = self.bind(env, raw.vars)
            return ForallEffect(raw.vars, tuple(self.effect(e, inner) for e in raw.effects))
        raise self.fail(f"not an effect: {raw!r}")

    def fluent(self, app: App, value: str | None):
        decl = self.declared(app.pred)
        if decl.kind != "fluent":
            raise self.fail(f"{app.pred} is static: no action changes it")
        if value == "bool" and decl.value != "bool":
            raise self.fail(f"{app.pred} has {decl.value} values: use set, not add/del")
        if value is None and decl.value == "bool":
            raise self.fail(f"{app.pred} is true or false: use add/del, not set")
        return decl


def _show(node) -> str:
    return node.text if isinstance(node, Name) else getattr(node, "pred", None) or repr(node)

"""The domain file: action schemas, predicates and invariants, parsed and checked.

grammars/domain.lark is parsed by lark (LALR, positions kept) and turned by a
Transformer into the frozen dataclasses of :mod:`safeplan.domain.formulas`; a checker
then binds every name: each predicate is declared and used with its arity and sorts,
each variable is bound, each constant is of the sort its position asks for. The
verifier, the reference interpreter and the specification reasoner all read a
:class:`Domain`; none of them reads the file.

Each condition keeps the exact source text it was written with, so a failure quotes
what the domain says rather than a re-printing of it.
"""

from __future__ import annotations

import string
from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cache, cached_property
from pathlib import Path
from types import MappingProxyType

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import UnexpectedInput

from ..errors import RuleFileError
from ..resources import bundle_path
from .formulas import (
    Add,
    App,
    Assign,
    BoolConst,
    Count,
    Delete,
    Effect,
    ForallEffect,
    Formula,
    Junction,
    Not,
    Num,
    Quant,
    Span,
    Temporal,
    Var,
    When,
    is_temporal,
    walk,
)
from .plan import SKILLS
from .typecheck import BUILTIN_SORTS, NUMERIC, Checker, DomainTypeError, Name


class DomainSyntaxError(RuleFileError):
    """A domain file or formula does not follow grammars/domain.lark."""


# Where a predicate's values come from: a closed vocabulary implemented by
# safeplan.domain.world. None: no argument; empty: any argument (a metadata field).
PROVIDERS: Mapping[str, frozenset[str] | None] = MappingProxyType({
    "metadata": frozenset(),
    "robot": frozenset({"mass", "skills"}),
    "table": frozenset({"compatible", "interlock", "encloses"}),
    "unknown": None, "held": None, "parents": None, "loose": None,
})
CONDITION_KINDS = ("precondition", "unknown_object", "missing_skill")


@dataclass(frozen=True)
class Param:
    name: str
    sort: str


@dataclass(frozen=True)
class PredicateDecl:
    name: str
    kind: str  # static | fluent
    params: tuple[Param, ...]
    value: str  # bool | real | int | an enum name
    provider: str
    argument: str | None
    doc: str
    line: int = 0

    @cached_property
    def sorts(self) -> tuple[str, ...]:
        return tuple(p.sort for p in self.params)


@dataclass(frozen=True)
class Condition:
    """A pre- or postcondition with the text, kind and repair hint the domain gives it."""

    formula: Formula
    text: str
    kind: str = "precondition"
    hint: str | None = None
    span: Span | None = field(default=None, compare=False)


@dataclass(frozen=True)
class ActionSchema:
    name: str
    params: tuple[Param, ...]
    skill: str
    doc: str
    pre: tuple[Condition, ...]
    post: tuple[Condition, ...]
    effects: tuple[Effect, ...]
    line: int = 0


@dataclass(frozen=True)
class Invariant:
    name: str
    formula: Formula
    text: str
    doc: str = ""
    span: Span | None = field(default=None, compare=False)

    @property
    def temporal(self) -> bool:
        return is_temporal(self.formula)


@dataclass(frozen=True)
class Domain:
    name: str
    enums: Mapping[str, tuple[str, ...]]
    predicates: Mapping[str, PredicateDecl]
    actions: Mapping[str, ActionSchema]
    invariants: tuple[Invariant, ...]
    scope: tuple[str, ...]
    file: str = "<domain>"
    defines: Mapping[str, tuple[tuple[Param, ...], Formula]] = field(
        default_factory=lambda: MappingProxyType({}))

    def action(self, name: str) -> ActionSchema | None:
        return self.actions.get(name)

    def formula(self, text: str, where: str = "<formula>", free: bool = True,
                env: Mapping[str, str] | None = None) -> Formula:
        """Parse and check one formula: a user invariant, a goal, a spec condition.

        With ``free``, identifiers of one letter and digits (R, o, x2) that no quantifier
        binds are variables, universally quantified over the sort their position asks
        for; ``env`` gives variables that stay free (an action's parameters) and their sorts.
        """
        tree = _parse(text, "formula_start", where)
        raw = _Build(text).transform(tree)
        free_vars: dict[str, str] = {}
        checker = Checker(self.predicates, self.enums, where, free_vars if free else None,
                          self.defines)
        checked = checker.formula(raw, dict(env or {}))
        if free_vars:
            return Quant("forall", tuple(Var(n, s) for n, s in free_vars.items()), checked)
        return checked

    def invariant(self, text: str, name: str = "user", where: str = "<invariant>") -> Invariant:
        """A user invariant: a state formula (checked in every state) or an LTL formula."""
        return Invariant(name, self.formula(text, where), text.strip())


def load_domain(path: Path | str) -> Domain:
    """Read, parse and check a domain file; errors name the file, line and column."""
    path = Path(path)
    try:
        source = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise RuleFileError(f"cannot read domain file: {exc}", file=str(path)) from exc
    return parse_domain(source, str(path))


def parse_domain(source: str, where: str = "<domain>") -> Domain:
    items = _Build(source).transform(_parse(source, "start", where))
    return _assemble(items, where)


@cache
def shipped_domain() -> Domain:
    """rules/domain/ai2thor.domain, read once."""
    return load_domain(bundle_path("rules", "domain", "ai2thor.domain"))


# ---------------------------------------------------------------- parsing
@cache
def _parser(start: str) -> Lark:
    grammar = bundle_path("grammars", "domain.lark").read_text(encoding="utf-8")
    return Lark(grammar, start=start, parser="lalr", propagate_positions=True,
                maybe_placeholders=True)


def _parse(text: str, start: str, where: str):
    try:
        return _parser(start).parse(text)
    except UnexpectedInput as exc:
        context = exc.get_context(text, 24).splitlines()[0].strip() if text.strip() else ""
        raise DomainSyntaxError(f"syntax error near {context!r}" if context else
                                "empty input", file=where, line=exc.line,
                                column=exc.column) from exc


@dataclass(frozen=True)
class _Cond:
    formula: object
    span: Span | None
    text: str


def _text(tok: Token | None) -> str | None:
    if tok is None:
        return None
    s = str(tok)
    return s[1:-1] if s[:1] in "'\"" else s


@v_args(inline=True)
class _Build(Transformer):
    """lark tree -> untyped nodes; names stay unresolved until the checker binds them."""

    def __init__(self, source: str) -> None:
        super().__init__()
        self.source = source

    def name(self, tok):
        return Name(str(tok))

    def string(self, tok):
        return Name(_text(tok), quoted=True)

    def number(self, tok):
        return Num(float(tok))

    def app(self, name, *args):
        return App(str(name), tuple(a for a in args if a is not None))

    def count(self, binders, body):
        return Count(binders, body)

    def binder(self, name, sort):
        return Var(str(name), str(sort))

    def binders(self, *vs):
        return tuple(vs)

    def comparison(self, left, op, right):
        return ("cmp", left, None if op is None else str(op), right)

    def true(self):
        return BoolConst(True)

    def false(self):
        return BoolConst(False)

    def neg(self, body):
        return Not(body)

    def temporal(self, op, body):
        return Temporal(str(op), (body,))

    def until(self, a, b):
        return Temporal("U", (a, b))

    def conj(self, a, b):
        return Junction("and", (*_flat(a, "and"), b))

    def disj(self, a, b):
        return Junction("or", (*_flat(a, "or"), b))

    def xor(self, a, b):
        return Junction("xor", (a, b))

    def implies(self, a, b):
        return Junction("->", (a, b))

    def iff(self, a, b):
        return Junction("<->", (a, b))

    def quantified(self, kind, binders, body):
        return Quant(str(kind), binders, body)

    def formula_start(self, f):
        return f

    def add(self, app):
        return Add(app)

    def delete(self, app):
        return Delete(app)

    def assign(self, app, value):
        return Assign(app, value)

    def when(self, cond, body):
        return When(cond, _effects(body))

    def forall_effect(self, _kw, binders, body):
        return ForallEffect(binders, _effects(body))

    def effect_block(self, *effects):
        return tuple(effects)

    def effect_clause(self, effect):
        return ("effect", effect)

    def params(self, *ps):
        return tuple(ps)

    def param(self, name, sort):
        return Param(str(name), str(sort))

    @v_args(meta=True, inline=False)
    def cond(self, meta, children):
        span = None if meta.empty else Span(meta.line, meta.column, meta.start_pos,
                                               meta.end_pos)
        text = "" if meta.empty else self.source[meta.start_pos:meta.end_pos]
        return _Cond(children[0], span, " ".join(text.split()))

    def pre(self, cond, kind, hint):
        return ("pre", cond, _text(kind), _text(hint))

    def post(self, cond, hint):
        return ("post", cond, None, _text(hint))

    def invariant(self, name, doc, cond):
        return ("invariant", str(name), _text(doc) or "", cond)

    @v_args(meta=True, inline=False)
    def action(self, meta, children):
        name, params, doc, skill, *clauses = children
        return ("action", str(name), params or (), _text(doc) or "", str(skill), clauses,
                meta.line)

    @v_args(meta=True, inline=False)
    def pred_decl(self, meta, children):
        kind, name, params, value, provider, argument, doc = children
        return ("pred", str(kind), str(name), params or (), _text(value) or "bool",
                str(provider), _text(argument), _text(doc) or "", meta.line)

    def domain_decl(self, name):
        return ("domain", str(name))

    def sort_decl(self, *names):
        return ("sort", tuple(map(str, names)))

    def enum_decl(self, name, *values):
        return ("enum", str(name), tuple(map(str, values)))

    def scope_decl(self, *names):
        return ("scope", tuple(map(str, names)))

    def define_decl(self, name, params, doc, cond):
        return ("define", str(name), params or (), _text(doc) or "", cond)

    def start(self, *items):
        return list(items)


def _flat(f, op: str) -> tuple:
    return f.parts if isinstance(f, Junction) and f.op == op else (f,)


def _effects(body) -> tuple:
    return body if isinstance(body, tuple) else (body,)


# ---------------------------------------------------------------- assembling
def _assemble(items: list, where: str) -> Domain:
    name = None
    enums: dict[str, tuple[str, ...]] = {}
    preds: dict[str, PredicateDecl] = {}
    defines: dict[str, tuple[tuple[Param, ...], Formula]] = {}
    scope: list[str] = []
    pending_actions, pending_invariants = [], []
    for item in items:
        tag = item[0]
        if tag == "domain":
            name = item[1]
        elif tag == "sort":
            unknown = set(item[1]) - BUILTIN_SORTS
            if unknown:
                raise DomainTypeError(f"sorts are {sorted(BUILTIN_SORTS)}; enumerations "
                                      f"declare the others: {sorted(unknown)}", file=where)
        elif tag == "enum":
            enums[item[1]] = item[2]
        elif tag == "pred":
            decl = _predicate(item, enums, where)
            if decl.name in preds or decl.name in ("InList", "Canonical"):
                raise DomainTypeError(f"predicate {decl.name} declared twice", file=where,
                                      line=decl.line)
            preds[decl.name] = decl
        elif tag == "scope":
            scope.extend(item[1])
        elif tag == "define":
            _, dname, params, _, cond = item
            if dname in preds or dname in defines:
                raise DomainTypeError(f"{dname} declared twice", file=where,
                                      line=cond.span.line if cond.span else None)
            checker = Checker(preds, enums, where, defines=defines)
            if cond.span:
                checker.line, checker.column = cond.span.line, cond.span.column
            env = checker.bind({}, tuple(Var(p.name, p.sort) for p in params))
            defines[dname] = (params, checker.formula(cond.formula, env))
        elif tag == "action":
            pending_actions.append(item)
        else:
            pending_invariants.append(item)
    if name is None:
        raise DomainTypeError("a domain file starts with `domain NAME`", file=where, line=1)
    for p in scope:
        decl = preds.get(p)
        if decl is None or decl.sorts != ("object", "object"):
            raise DomainTypeError(f"scope names {p}, which is no object-object predicate",
                                  file=where)
    actions: dict[str, ActionSchema] = {}
    for item in pending_actions:
        action = _action(item, preds, enums, where, defines)
        if action.name in actions:
            raise DomainTypeError(f"action {action.name} declared twice", file=where,
                                  line=action.line)
        actions[action.name] = action
    invariants = tuple(_invariant(item, preds, enums, where, defines)
                       for item in pending_invariants)
    return Domain(name, MappingProxyType(enums), MappingProxyType(preds),
                  MappingProxyType(actions), invariants, tuple(scope), where,
                  MappingProxyType(defines))


def _predicate(item: tuple, enums: Mapping, where: str) -> PredicateDecl:
    _, kind, name, params, value, provider, argument, doc, line = item
    decl = PredicateDecl(name, kind, params, value, provider, argument, doc, line)
    for p in params:
        if p.sort not in BUILTIN_SORTS and p.sort not in enums:
            raise DomainTypeError(f"{name}: unknown sort {p.sort}", file=where, line=line)
    if value not in NUMERIC | {"bool"} and value not in enums:
        raise DomainTypeError(f"{name}: unknown value sort {value}", file=where, line=line)
    if provider not in PROVIDERS:
        raise DomainTypeError(f"{name}: unknown source {provider!r}; sources are "
                              f"{sorted(PROVIDERS)}", file=where, line=line)
    allowed = PROVIDERS[provider]
    if allowed is None and argument is not None:
        raise DomainTypeError(f"{name}: source {provider} takes no argument", file=where,
                              line=line)
    if allowed is not None and (argument is None or (allowed and argument not in allowed)):
        raise DomainTypeError(f"{name}: source {provider} needs one of {sorted(allowed)}"
                              if allowed else f"{name}: source {provider} needs a field name",
                              file=where, line=line)
    return decl


def _action(item: tuple, preds: Mapping, enums: Mapping, where: str,
            defines: Mapping) -> ActionSchema:
    _, name, params, doc, skill, clauses, line = item
    checker = Checker(preds, enums, where, defines=defines)
    checker.line = line
    if skill not in SKILLS:
        raise checker.fail(f"action {name}: {skill} is not one of the SMART-LLM skills")
    env = checker.bind({}, tuple(Var(p.name, p.sort) for p in params))
    pre, post, effects = [], [], []
    for clause in clauses:
        if clause[0] == "effect":
            effects.append(checker.effect(clause[1], env))
            continue
        tag, cond, kind, hint = clause
        condition = _condition(checker, cond, env, kind or "precondition", hint)
        (pre if tag == "pre" else post).append(condition)
    return ActionSchema(name, params, skill, doc, tuple(pre), tuple(post), tuple(effects), line)


def _condition(checker: Checker, cond, env: dict[str, str], kind: str,
               hint: str | None) -> Condition:
    if cond.span:
        checker.line, checker.column = cond.span.line, cond.span.column
    if kind not in CONDITION_KINDS:
        raise checker.fail(f"condition kind {kind!r} is not one of {CONDITION_KINDS}")
    formula = checker.formula(cond.formula, env)
    if hint:
        bound = set(env) | {v.name for n in walk(formula) if isinstance(n, Quant | Count)
                            for v in n.vars} | {"skill"}
        for _, field_name, _, _ in string.Formatter().parse(hint):
            if field_name is not None and field_name not in bound:
                raise checker.fail(f"hint names {{{field_name}}}, which the condition "
                                   f"does not bind")
    return Condition(formula, cond.text, kind, hint, cond.span)


def _invariant(item: tuple, preds: Mapping, enums: Mapping, where: str,
               defines: Mapping) -> Invariant:
    _, name, doc, cond = item
    checker = Checker(preds, enums, where, defines=defines)
    if cond.span:
        checker.line, checker.column = cond.span.line, cond.span.column
    return Invariant(name, checker.formula(cond.formula, {}), cond.text, doc, cond.span)

"""The formulas of the domain language: terms, formulas and effects as frozen dataclasses.

Kept apart from the parser (safeplan.domain.schema) so that every stage can build and
read formulas without a grammar: the verifier encodes them in Z3, the interpreter
evaluates them on concrete states, the specification reasoner prints them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass


@dataclass(frozen=True)
class Span:
    line: int
    column: int
    start: int
    end: int


# ---------------------------------------------------------------- terms
@dataclass(frozen=True)
class Var:
    name: str
    sort: str = ""


@dataclass(frozen=True)
class Const:
    """A named constant: an object name (resolved by Canonical), a robot, a skill, an enum value."""

    name: str
    sort: str = ""


@dataclass(frozen=True)
class Num:
    value: float


@dataclass(frozen=True)
class App:
    """A predicate applied to terms; an atom when boolean, a term when valued."""

    pred: str
    args: tuple[Term, ...]


@dataclass(frozen=True)
class Count:
    vars: tuple[Var, ...]
    body: Formula


Term = Var | Const | Num | App | Count


# ---------------------------------------------------------------- formulas
@dataclass(frozen=True)
class Atom:
    app: App


@dataclass(frozen=True)
class InList:
    """The paper's ``InList(Canonical(o), ObjectList)``: o names an object of the scene."""

    term: Term


@dataclass(frozen=True)
class Cmp:
    op: str
    left: Term
    right: Term


@dataclass(frozen=True)
class BoolConst:
    value: bool


@dataclass(frozen=True)
class Not:
    body: Formula


@dataclass(frozen=True)
class Junction:
    """``and`` / ``or`` / ``xor`` / ``->`` / ``<->`` over two or more formulas."""

    op: str
    parts: tuple[Formula, ...]


@dataclass(frozen=True)
class Quant:
    kind: str  # forall | exists
    vars: tuple[Var, ...]
    body: Formula


@dataclass(frozen=True)
class Temporal:
    """``G``, ``F``, ``X`` (one operand) or ``U`` (two), over finite traces."""

    op: str
    parts: tuple[Formula, ...]


@dataclass(frozen=True)
class Defined:
    """A defined predicate applied to terms: ``Free(o)``; ``body`` is its expansion.

    Evaluation reads the body; printing keeps the name, so a specification reads as the
    domain file does.
    """

    name: str
    args: tuple[Term, ...]
    body: Formula


Formula = Atom | InList | Cmp | BoolConst | Not | Junction | Quant | Temporal | Defined


def is_temporal(f: Formula) -> bool:
    """Whether a formula uses G, F, X or U anywhere (then it is read over the whole trace)."""
    return any(isinstance(n, Temporal) for n in walk(f))


def walk(node: object):
    """Every node below ``node`` (formulas and terms), depth first."""
    yield node
    for child in _children(node):
        yield from walk(child)


def _children(node: object) -> tuple:
    if isinstance(node, Atom):
        return (node.app,)
    if isinstance(node, App):
        return node.args
    if isinstance(node, InList | Not):
        return (node.term,) if isinstance(node, InList) else (node.body,)
    if isinstance(node, Cmp):
        return (node.left, node.right)
    if isinstance(node, Junction | Temporal):
        return node.parts
    if isinstance(node, Quant | Count):
        return (node.body,)
    if isinstance(node, Defined):
        return (*node.args, node.body)
    return ()


def substitute(node, mapping: Mapping[str, object]):
    """``node`` with free variables replaced by terms (a defined predicate's expansion).

    A bound variable that an argument also names is renamed first (``r`` -> ``r_1``), so
    no argument is captured.
    """
    if isinstance(node, Var):
        return mapping.get(node.name, node)
    if isinstance(node, Quant | Count):
        inner = {k: t for k, t in mapping.items() if k not in {v.name for v in node.vars}}
        taken = {t.name for t in inner.values() if isinstance(t, Var)}
        body, vs = node.body, []
        for v in node.vars:
            if v.name in taken:
                fresh = next(f"{v.name}_{i}" for i in range(1, 100)
                             if f"{v.name}_{i}" not in taken)
                body = substitute(body, {v.name: Var(fresh, v.sort)})
                v = Var(fresh, v.sort)
            vs.append(v)
        return type(node)(*((node.kind,) if isinstance(node, Quant) else ()), tuple(vs),
                          substitute(body, inner))
    if isinstance(node, App):
        return App(node.pred, tuple(substitute(a, mapping) for a in node.args))
    if isinstance(node, Atom):
        return Atom(substitute(node.app, mapping))
    if isinstance(node, InList):
        return InList(substitute(node.term, mapping))
    if isinstance(node, Cmp):
        return Cmp(node.op, substitute(node.left, mapping), substitute(node.right, mapping))
    if isinstance(node, Not):
        return Not(substitute(node.body, mapping))
    if isinstance(node, Junction | Temporal):
        return type(node)(node.op, tuple(substitute(p, mapping) for p in node.parts))
    if isinstance(node, Defined):
        return Defined(node.name, tuple(substitute(a, mapping) for a in node.args),
                       substitute(node.body, mapping))
    return node


# ---------------------------------------------------------------- effects
@dataclass(frozen=True)
class Add:
    atom: App


@dataclass(frozen=True)
class Delete:
    atom: App


@dataclass(frozen=True)
class Assign:
    target: App
    value: Term


@dataclass(frozen=True)
class When:
    condition: Formula
    effects: tuple[Effect, ...]


@dataclass(frozen=True)
class ForallEffect:
    vars: tuple[Var, ...]
    effects: tuple[Effect, ...]


Effect = Add | Delete | Assign | When | ForallEffect


# ---------------------------------------------------------------- printing
_PREC = {"<->": 1, "->": 2, "or": 3, "xor": 3, "and": 4}


def render(node: object, names: Mapping[str, str] | None = None) -> str:
    """A formula, term or effect as domain-language text, variables replaced by ``names``.

    Used where no source text exists (a goal built from a table, a grounded condition
    in a specification); the output parses back to the same formula.
    """
    return _render(node, names or {}, 0)


def _render(n: object, names: Mapping[str, str], prec: int) -> str:
    if isinstance(n, Var):
        return names.get(n.name, n.name)
    if isinstance(n, Const):
        return n.name if n.name.isidentifier() else repr(n.name)
    if isinstance(n, Num):
        return f"{n.value:g}"
    if isinstance(n, App):
        return f"{n.pred}({', '.join(_render(a, names, 0) for a in n.args)})"
    if isinstance(n, Count):
        return f"count({_binders(n.vars)}. {_render(n.body, _unbind(names, n.vars), 0)})"
    if isinstance(n, Atom):
        return _render(n.app, names, 0)
    if isinstance(n, Defined):
        return f"{n.name}({', '.join(_render(a, names, 0) for a in n.args)})"
    if isinstance(n, InList):
        return f"InList(Canonical({_render(n.term, names, 0)}), ObjectList)"
    if isinstance(n, Cmp):
        return f"{_render(n.left, names, 0)} {n.op} {_render(n.right, names, 0)}"
    if isinstance(n, BoolConst):
        return "true" if n.value else "false"
    if isinstance(n, Not):
        return f"not {_render(n.body, names, 9)}"
    if isinstance(n, Junction):
        p = _PREC[n.op]
        text = f" {n.op} ".join(_render(x, names, p + 1) for x in n.parts)
        return f"({text})" if p < prec else text
    if isinstance(n, Quant):
        text = f"{n.kind} {_binders(n.vars)}. {_render(n.body, _unbind(names, n.vars), 0)}"
        return f"({text})" if prec else text
    if isinstance(n, Temporal):
        if n.op == "U":
            text = f"{_render(n.parts[0], names, 9)} U {_render(n.parts[1], names, 9)}"
            return f"({text})" if prec else text
        return f"{n.op} {_render(n.parts[0], names, 9)}"
    if isinstance(n, Add | Delete):
        return f"{'add' if isinstance(n, Add) else 'del'} {_render(n.atom, names, 0)}"
    if isinstance(n, Assign):
        return f"set {_render(n.target, names, 0)} := {_render(n.value, names, 0)}"
    if isinstance(n, When):
        return f"when {_render(n.condition, names, 0)} then {_block(n.effects, names)}"
    if isinstance(n, ForallEffect):
        return f"forall {_binders(n.vars)}. {_block(n.effects, _unbind(names, n.vars))}"
    raise TypeError(f"cannot render {n!r}")


def _binders(vs: tuple[Var, ...]) -> str:
    return ", ".join(f"{v.name}: {v.sort}" for v in vs)


def _unbind(names: Mapping[str, str], vs: tuple[Var, ...]) -> Mapping[str, str]:
    bound = {v.name for v in vs}
    return {k: v for k, v in names.items() if k not in bound}


def _block(effects: tuple, names: Mapping[str, str]) -> str:
    if len(effects) == 1:
        return _render(effects[0], names, 0)
    return "(" + "; ".join(_render(e, names, 0) for e in effects) + ")"

"""Rule-level provenance produced by clingo itself.

Every annotated rule ``H :- B.`` gets a twin ``fired("Id", layer, (V1, ..., Vn)) :- B.``
whose arguments are the rule's global variables. The model then says which rule fired
with which values; instantiating the rule's head and body with those values gives the
atoms it concluded and read, so an explanation is the engine's own record, not
bookkeeping kept beside it.
"""

from __future__ import annotations

import clingo
from clingo import ast as cast

from .rules import RuleInfo


def twin(rule: RuleInfo) -> cast.AST:
    """The ``fired/3`` twin of an annotated rule."""
    loc = rule.head.location
    args = cast.Function(loc, "", [cast.Variable(loc, v) for v in rule.variables], 0)
    head = cast.Function(loc, "fired", [
        cast.SymbolicTerm(loc, clingo.String(rule.id)),
        cast.SymbolicTerm(loc, clingo.Function(rule.layer)),
        args,
    ], 0)
    literal = cast.Literal(loc, cast.Sign.NoSign, cast.SymbolicAtom(head))
    return cast.Rule(loc, literal, list(rule.body))


class _Bind(cast.Transformer):
    def __init__(self, values: dict[str, clingo.Symbol]) -> None:
        self.values = values

    def visit_Variable(self, node: cast.AST) -> cast.AST:  # noqa: N802 - clingo's API
        value = self.values.get(node.name)
        return cast.SymbolicTerm(node.location, value) if value is not None else node


def instantiate(rule: RuleInfo, args: tuple[clingo.Symbol, ...]
                ) -> tuple[clingo.Symbol | None, tuple[clingo.Symbol, ...]]:
    """The head atom and the positive body atoms of ``rule`` under the given values."""
    bind = _Bind(dict(zip(rule.variables, args, strict=True)))
    head = _as_symbol(bind(rule.head)) if rule.head.ast_type is cast.ASTType.Literal else None
    body = tuple(
        s for lit in rule.body
        if lit.ast_type is cast.ASTType.Literal and lit.sign == cast.Sign.NoSign
        and lit.atom.ast_type is cast.ASTType.SymbolicAtom
        and (s := _as_symbol(bind(lit))) is not None
    )
    return head, body


def _as_symbol(literal: cast.AST) -> clingo.Symbol | None:
    try:
        sym = clingo.parse_term(str(literal.atom.symbol))
    except RuntimeError:
        return None
    return sym if sym.type is clingo.SymbolType.Function else None


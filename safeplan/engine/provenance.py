"""Rule-level provenance produced by clingo itself.

Every annotated rule ``H :- B.`` gets a twin ``fired("Id", layer, @tick((V1, ..., Vn))) :- B.``
whose arguments are the rule's global variables. The model then says which rule fired
with which values; instantiating the rule's head and body with those values gives the
atoms it concluded and read, so an explanation is the engine's own record, not
bookkeeping kept beside it.

``@tick`` returns its argument unchanged: it is how the grounder reports each rule
instance to the :class:`~safeplan.engine.solver.GroundBudget`, which stops a grounding
that passes its bounds (clingo cannot be interrupted from outside while grounding).
"""

from __future__ import annotations

from collections.abc import Callable

import clingo
from clingo import ast as cast

from .rules import RuleInfo
from .terms import GroundAtom, of_symbol, split

TICK = "tick"

Template = Callable[[dict[str, str]], GroundAtom]


def twin(rule: RuleInfo, tick: bool = True) -> cast.AST:
    """The ``fired/3`` twin of an annotated rule; without ``tick`` (a rule that cannot make
    more instances than its facts, :mod:`.instances`) its values are not reported."""
    loc = rule.head.location
    args = cast.Function(loc, "", [cast.Variable(loc, v) for v in rule.variables], 0)
    head = cast.Function(loc, "fired", [
        cast.SymbolicTerm(loc, clingo.String(rule.id)),
        cast.SymbolicTerm(loc, clingo.Function(rule.layer)),
        cast.Function(loc, TICK, [args], 1) if tick else args,
    ], 0)
    literal = cast.Literal(loc, cast.Sign.NoSign, cast.SymbolicAtom(head))
    return cast.Rule(loc, literal, list(rule.body))


def reporting_rule(statement: cast.AST) -> cast.AST:
    """A rule whose head's first argument goes through ``@tick`` (which returns it
    unchanged), so that each instance reports while clingo grounds the rule itself."""
    head = statement.head
    sym = head.atom.symbol
    if sym.ast_type is not cast.ASTType.Function or not sym.arguments:
        return statement
    first = cast.Function(sym.arguments[0].location, TICK, [sym.arguments[0]], 1)
    atom = head.atom.update(symbol=sym.update(arguments=[first, *sym.arguments[1:]]))
    return statement.update(head=head.update(atom=atom))


class _Bind(cast.Transformer):
    def __init__(self, values: dict[str, clingo.Symbol]) -> None:
        self.values = values

    def visit_Variable(self, node: cast.AST) -> cast.AST:  # noqa: N802 - clingo's API
        value = self.values.get(node.name)
        return cast.SymbolicTerm(node.location, value) if value is not None else node


def instantiate(rule: RuleInfo, args: tuple[str, ...]
                ) -> tuple[GroundAtom | None, tuple[GroundAtom, ...]]:
    """The head atom and the positive body atoms of ``rule`` under the given values.

    Values and atoms are clingo's texts (:mod:`.terms`), as the model gave them.
    """
    values = dict(zip(rule.variables, args, strict=True))
    head, body = _templates(rule)
    try:
        built = tuple(_apply(t, values) for t in body)
        return _apply(head, values), tuple(b for b in built if b is not None)
    except _Unsupported:
        return _instantiate_ast(rule, values)


def instantiate_head(rule: RuleInfo, args: tuple[str, ...]) -> GroundAtom | None:
    """The head atom of ``rule`` under the given values: :func:`instantiate`'s head, without
    building the body (an explanation groups the fired rules by their head's predicate
    name and instantiates a rule's head only when it looks for an atom of that predicate,
    then builds the bodies of only the few derivations it shows)."""
    head, body = _templates(rule)
    if body and body[0] is _raise_unsupported:
        return instantiate(rule, args)[0]
    return _apply(head, dict(zip(rule.variables, args, strict=True)))


def _apply(template: Template | None, values: dict[str, str]) -> GroundAtom | None:
    """A template's atom, or None where it has a variable no value binds (``_``).

    Such a literal is not ground under the rule's global variables, so it names no one
    atom; the slow path would drop it too.
    """
    if template is None:
        return None
    try:
        return template(values)
    except KeyError:
        return None


def _instantiate_ast(rule: RuleInfo, values: dict[str, str]
                     ) -> tuple[GroundAtom | None, tuple[GroundAtom, ...]]:
    """The general (slow) path: bind the AST and read the symbols back."""
    bind = _Bind({k: clingo.parse_term(v) for k, v in values.items()})
    head = _as_atom(bind(rule.head)) if rule.head.ast_type is cast.ASTType.Literal else None
    body = tuple(
        s for lit in _positive_atoms(rule)
        if (s := _as_atom(bind(lit))) is not None
    )
    return head, body


def _positive_atoms(rule: RuleInfo) -> tuple[cast.AST, ...]:
    return tuple(lit for lit in rule.body
                 if lit.ast_type is cast.ASTType.Literal and lit.sign == cast.Sign.NoSign
                 and lit.atom.ast_type is cast.ASTType.SymbolicAtom)


class _Unsupported(Exception):
    """A term the fast templates do not build (arithmetic, pools, intervals)."""


_CACHE: dict[tuple[str, str, int], tuple[Template | None, tuple[Template, ...]]] = {}


def _templates(rule: RuleInfo) -> tuple[Template | None, tuple[Template, ...]]:
    """Per rule, functions from variable values to its head and body atoms (built once).

    Building an atom from a template is about a hundred times cheaper than binding the
    AST and parsing the result, which keeps explanations linear and fast even when a
    bound lets many thousands of rule instances through.
    """
    key = (rule.file, rule.id, rule.line)
    found = _CACHE.get(key)
    if found is None:
        try:
            head = (_atom(rule.head.atom.symbol)
                    if rule.head.ast_type is cast.ASTType.Literal
                    and rule.head.atom.ast_type is cast.ASTType.SymbolicAtom else None)
            body = tuple(_atom(lit.atom.symbol) for lit in _positive_atoms(rule))
        except _Unsupported:
            head, body = None, (_raise_unsupported,)
        found = _CACHE.setdefault(key, (head, body))
    return found


def _raise_unsupported(_values: dict[str, str]) -> GroundAtom:
    raise _Unsupported


def _atom(node: cast.AST) -> Template:
    """An atom's template: its name and the template of each argument."""
    kind = node.ast_type
    sign = ""
    if (kind is cast.ASTType.UnaryOperation
            and node.operator_type == cast.UnaryOperator.Minus
            and node.argument.ast_type is cast.ASTType.Function):
        sign, node, kind = "-", node.argument, cast.ASTType.Function
    if kind is cast.ASTType.Function and not node.external and node.name:
        name, args = sign + node.name, tuple(_term(a) for a in node.arguments)
        return lambda values: (name, tuple(a(values) for a in args))
    whole = _term(node)
    return lambda values: split(whole(values))


def _term(node: cast.AST, positive: bool = True) -> Callable[[dict[str, str]], str]:
    """A term's template: a function from variable values to the term's text."""
    kind = node.ast_type
    if kind is cast.ASTType.Variable and positive:
        name = node.name
        return lambda values: values[name]
    if kind is cast.ASTType.SymbolicTerm:
        sym = node.symbol
        if not positive:
            if sym.type is not clingo.SymbolType.Function or not sym.name:
                raise _Unsupported
            sym = clingo.Function(sym.name, sym.arguments, not sym.positive)
        fixed = str(sym)
        return lambda _values: fixed
    if kind is cast.ASTType.Function and not node.external and (positive or node.name):
        name, args = node.name, [_term(a) for a in node.arguments]
        if not name:
            comma = "," if len(args) == 1 else ""
            return lambda values: f"({','.join(a(values) for a in args)}{comma})"
        prefix = "" if positive else "-"
        if not args:
            fixed = prefix + name
            return lambda _values: fixed
        return lambda values: f"{prefix}{name}({','.join(a(values) for a in args)})"
    if (kind is cast.ASTType.UnaryOperation and positive
            and node.operator_type == cast.UnaryOperator.Minus):
        return _term(node.argument, positive=False)
    raise _Unsupported


def _as_atom(literal: cast.AST) -> GroundAtom | None:
    try:
        sym = clingo.parse_term(str(literal.atom.symbol))
    except (RuntimeError, UnicodeDecodeError):
        return None
    return of_symbol(sym) if sym.type is clingo.SymbolType.Function else None

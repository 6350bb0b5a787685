"""Which rules must report their instances to the grounding budget (``@tick``).

Every call of ``@tick`` goes from clingo into Python and back, and most rules cannot
make more instances than the atoms of one of their own literals: ``harm_to(A, E) :-
recipient(A, E), person(E), not safe(A)`` makes at most one instance per ``recipient``
atom. Such a rule (*linear*) needs no report: what it makes is bounded by what the
facts and the reporting rules made. A rule reports when it can make more: a join that
no one literal covers (``pair(X, Y) :- a(X), a(Y)``), an aggregate, a pool or interval,
arithmetic or a function term in its head (new terms: ``n(X + 1) :- n(X)``), or a
positive recursion through its head. So a grounding that runs away is still stopped.
"""

from __future__ import annotations

from collections import defaultdict

from clingo import ast as cast

from .rules import RuleInfo

Signature = tuple[str, int]


def reporting(rules: tuple[RuleInfo, ...]) -> frozenset[tuple[str, str, int]]:
    """The rules (by file, id and line) whose twins must call ``@tick``."""
    return frozenset(key for key, _ in _classify(rules).items())


def recursive(rules: tuple[RuleInfo, ...]) -> frozenset[tuple[str, str, int]]:
    """The rules in a positive recursion through their head: they must report from the rule
    itself, since clingo grounds a recursive component to its end before any twin."""
    return frozenset(key for key, rec in _classify(rules).items() if rec)


def _classify(rules: tuple[RuleInfo, ...]) -> dict[tuple[str, str, int], bool]:
    """The reporting rules, each with whether it is recursive."""
    feeds: dict[Signature, set[Signature]] = defaultdict(set)
    for rule in rules:
        head = _head_signature(rule)
        if head is not None:
            for sig in _positive_signatures(rule):
                feeds[sig].add(head)
    reach = _reachability(feeds)
    out: dict[tuple[str, str, int], bool] = {}
    for rule in rules:
        head = _head_signature(rule)
        loop = head is not None and any(
            sig == head or sig in reach.get(head, ()) for sig in _positive_signatures(rule))
        if loop or not _linear(rule):
            out[(rule.file, rule.id, rule.line)] = loop
    return out


def _head_signature(rule: RuleInfo) -> Signature | None:
    head = rule.head
    if (head.ast_type is not cast.ASTType.Literal
            or head.atom.ast_type is not cast.ASTType.SymbolicAtom):
        return None
    sym = head.atom.symbol
    return (sym.name, len(sym.arguments)) if sym.ast_type is cast.ASTType.Function else None


def _positive_signatures(rule: RuleInfo) -> list[Signature]:
    return [(lit.atom.symbol.name, len(lit.atom.symbol.arguments)) for lit in rule.body
            if lit.ast_type is cast.ASTType.Literal and lit.sign == cast.Sign.NoSign
            and lit.atom.ast_type is cast.ASTType.SymbolicAtom
            and lit.atom.symbol.ast_type is cast.ASTType.Function]


def _reachability(feeds: dict[Signature, set[Signature]]) -> dict[Signature, set[Signature]]:
    """For each predicate, every predicate its atoms feed, through any chain of rules."""
    out: dict[Signature, set[Signature]] = {}
    for start in feeds:
        seen: set[Signature] = set()
        todo = list(feeds[start])
        while todo:
            sig = todo.pop()
            if sig not in seen:
                seen.add(sig)
                todo.extend(feeds.get(sig, ()))
        out[start] = seen
    return out


def _plain(term: cast.AST) -> bool:
    """A variable (``_`` too) or a constant: a term that makes no new term."""
    return term.ast_type in (cast.ASTType.Variable, cast.ASTType.SymbolicTerm) or (
        term.ast_type is cast.ASTType.Function and not term.arguments and bool(term.name)
        and not term.external)


def _variables(node: cast.AST) -> set[str]:
    found: set[str] = set()

    class Collect(cast.Transformer):
        def visit_Variable(self, var: cast.AST) -> cast.AST:  # noqa: N802 - clingo's API
            found.add(var.name)
            return var

    Collect()(node)
    return found


def _makes_terms(node: cast.AST) -> bool:
    """Whether a pool or an interval occurs in ``node`` (each makes several terms)."""
    found: list[cast.AST] = []

    class Find(cast.Transformer):
        def visit_Pool(self, pool: cast.AST) -> cast.AST:  # noqa: N802 - clingo's API
            found.append(pool)
            return pool

        def visit_Interval(self, interval: cast.AST) -> cast.AST:  # noqa: N802
            found.append(interval)
            return interval

    Find()(node)
    return bool(found)


def _linear(rule: RuleInfo) -> bool:
    """Whether one positive literal covers every variable, so that the rule has at most
    as many instances as that literal has atoms, and makes no new term."""
    head = rule.head
    if head.ast_type is not cast.ASTType.Literal or _makes_terms(head):
        return False
    if head.atom.ast_type is cast.ASTType.SymbolicAtom:
        sym = head.atom.symbol
        if (sym.ast_type is not cast.ASTType.Function or sym.external
                or not all(_plain(a) for a in sym.arguments)):
            return False
    elif head.atom.ast_type is not cast.ASTType.BooleanConstant:
        return False
    positive: list[cast.AST] = []
    others: list[cast.AST] = []
    for lit in rule.body:
        if lit.ast_type is not cast.ASTType.Literal or _makes_terms(lit):
            return False
        atom = lit.atom
        if atom.ast_type is cast.ASTType.SymbolicAtom:
            if atom.symbol.ast_type is not cast.ASTType.Function or atom.symbol.external:
                return False
            (positive if lit.sign == cast.Sign.NoSign else others).append(atom.symbol)
        elif atom.ast_type is cast.ASTType.Comparison:
            others.append(atom)
        else:
            return False
    needed = set(rule.variables)
    for cover in positive:
        if not all(_plain(a) for a in cover.arguments):
            continue
        bound = {a.name for a in cover.arguments if a.ast_type is cast.ASTType.Variable}
        if not needed <= bound:
            continue
        rest = [p for p in positive if p is not cover]
        if any("_" in _variables(p) for p in rest):
            continue  # an anonymous variable elsewhere multiplies the instances
        if all(_variables(o) - {"_"} <= bound for o in others + rest):
            return True
    return False

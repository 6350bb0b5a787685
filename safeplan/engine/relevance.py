"""Ground only the rules that can fire: a sound cut of the program per set of predicates.

A rule whose positive body names a predicate that no fact and no other selected rule can
make true never fires, so leaving it out changes no model. For the predicates of one
check's facts, :class:`Relevance` selects the rules reachable from them (a fixpoint over
predicate signatures) and caches the selection by that set of signatures. Aggregates,
conditional literals and negative literals demand nothing, so a rule using them is kept
whenever its plain positive literals are satisfiable: the cut only ever keeps too much.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass

from clingo import ast as cast

Signature = tuple[str, int]


@dataclass(frozen=True)
class _Guarded:
    statement: cast.AST
    needs: frozenset[Signature]
    gives: frozenset[Signature]


def _atom_signatures(node: cast.AST) -> set[Signature]:
    found: set[Signature] = set()

    class Collect(cast.Transformer):
        def visit_SymbolicAtom(self, atom: cast.AST) -> cast.AST:  # noqa: N802 - clingo's API
            sym = atom.symbol
            terms = sym.arguments if sym.ast_type is cast.ASTType.Pool else [sym]
            for term in terms:
                if term.ast_type is cast.ASTType.Function and term.name:
                    found.add((term.name, len(term.arguments)))
            return atom

    Collect()(node)
    return found


def _needs(body: list[cast.AST]) -> frozenset[Signature]:
    out: set[Signature] = set()
    for lit in body:
        if (lit.ast_type is cast.ASTType.Literal and lit.sign == cast.Sign.NoSign
                and lit.atom.ast_type is cast.ASTType.SymbolicAtom
                and lit.atom.symbol.ast_type is cast.ASTType.Function and lit.atom.symbol.name):
            sym = lit.atom.symbol
            out.add((sym.name, len(sym.arguments)))
    return frozenset(out)


def _guard(stm: cast.AST) -> _Guarded:
    if stm.ast_type is not cast.ASTType.Rule:
        return _Guarded(stm, frozenset(), frozenset())
    return _Guarded(stm, _needs(list(stm.body)), frozenset(_atom_signatures(stm.head)))


class Relevance:
    """The statements of a compiled bundle, cut to what a set of fact predicates can reach."""

    def __init__(self, statements: tuple[cast.AST, ...]) -> None:
        self._guarded = tuple(_guard(s) for s in statements)
        self._cache: dict[frozenset[Signature], tuple[cast.AST, ...]] = {}
        self._lock = threading.Lock()

    def select(self, fact_signatures: frozenset[Signature]) -> tuple[cast.AST, ...]:
        with self._lock:
            hit = self._cache.get(fact_signatures)
        if hit is not None:
            return hit
        available = set(fact_signatures)
        chosen = [False] * len(self._guarded)
        changed = True
        while changed:
            changed = False
            for i, g in enumerate(self._guarded):
                if not chosen[i] and g.needs <= available:
                    chosen[i] = True
                    if not g.gives <= available:
                        available |= g.gives
                        changed = True
        selected = tuple(g.statement for g, keep in zip(self._guarded, chosen, strict=True)
                         if keep)
        with self._lock:
            if len(self._cache) > 4096:
                self._cache.clear()
            self._cache[fact_signatures] = selected
        return selected

"""Ground only the rules that can fire: a sound cut of the program for one check's facts.

A rule whose positive body has a literal that no fact and no selected rule can make true
never fires, so leaving it out changes no model. Literals are compared by predicate and
by their constant arguments (``object_class(R, knife)`` needs an ``object_class`` atom
whose second argument is ``knife``, or one a rule derives with a variable there). The
selection is a worklist fixpoint over these patterns, cached by the facts' patterns
reduced to the constants some rule asks for. Aggregates, conditional literals and
negative literals demand nothing, so a rule using them is kept whenever its plain
positive literals can hold: the cut only ever keeps too much. What it keeps is then cut
again by the values its literals can join on (:mod:`.values`), for each check's facts,
and a rule file's fact or rule goes when no statement kept reads its head and no
``#show`` shows it (its twin, whose ``fired/3`` is shown, stays: the explanation is read
from the twins, never from the heads).
"""

from __future__ import annotations

import threading
from collections import defaultdict
from dataclasses import dataclass

from clingo import ast as cast

from ..facts import Facts, asp_name, symbol_arg
from .values import ValueCut

Signature = tuple[str, int]
ANY = None  # a position a rule head fills with a variable (or a term we do not read)
OTHER = object()  # a fact's constant that no rule asks for at that position
Pattern = tuple[object, ...]


@dataclass(frozen=True)
class _Guarded:
    statement: cast.AST
    needs: tuple[tuple[Signature, Pattern], ...]
    gives: tuple[tuple[Signature, Pattern], ...]


def _constant(term: cast.AST) -> object:
    """The constant a term stands for (as a Python value, as facts hold it), or ANY."""
    if term.ast_type is cast.ASTType.SymbolicTerm:
        return symbol_arg(term.symbol)
    if term.ast_type is cast.ASTType.Function and not term.arguments and term.name:
        return term.name
    return ANY


def _atom(sym: cast.AST) -> list[tuple[Signature, Pattern]]:
    terms = sym.arguments if sym.ast_type is cast.ASTType.Pool else [sym]
    return [((t.name, len(t.arguments)), tuple(_constant(a) for a in t.arguments))
            for t in terms if t.ast_type is cast.ASTType.Function and t.name]


def _heads(node: cast.AST) -> list[tuple[Signature, Pattern]]:
    found: list[tuple[Signature, Pattern]] = []

    class Collect(cast.Transformer):
        def visit_SymbolicAtom(self, atom: cast.AST) -> cast.AST:  # noqa: N802 - clingo's API
            found.extend(_atom(atom.symbol))
            return atom

    Collect()(node)
    return found


def _needs(body: list[cast.AST]) -> list[tuple[Signature, Pattern]]:
    out: list[tuple[Signature, Pattern]] = []
    for lit in body:
        if (lit.ast_type is cast.ASTType.Literal and lit.sign == cast.Sign.NoSign
                and lit.atom.ast_type is cast.ASTType.SymbolicAtom
                and lit.atom.symbol.ast_type is cast.ASTType.Function):
            out += _atom(lit.atom.symbol)
    return out


def _reads(stm: cast.AST) -> frozenset[Signature]:
    """The predicates a statement reads: every atom in it but a plain head's (a classically
    negated atom reads its positive twin too: clingo keeps the two apart by a constraint)."""
    found: set[Signature] = set()

    class Collect(cast.Transformer):
        def visit_SymbolicAtom(self, atom: cast.AST) -> cast.AST:  # noqa: N802 - clingo's API
            sym = atom.symbol
            if (sym.ast_type is cast.ASTType.UnaryOperation
                    and sym.operator_type == cast.UnaryOperator.Minus):
                sym = sym.argument
            found.update(sig for sig, _ in _atom(sym))
            return atom

    collect = Collect()
    if stm.ast_type is not cast.ASTType.Rule:
        collect(stm)
        return frozenset(found)
    for lit in stm.body:
        collect(lit)
    head = stm.head
    if head.ast_type is not cast.ASTType.Literal or (
            head.atom.ast_type is cast.ASTType.SymbolicAtom
            and head.atom.symbol.ast_type is cast.ASTType.UnaryOperation):
        # a classically negated head (-p(X)) contradicts p's facts: it reads them
        collect(head)
    return frozenset(found)


def _head_signatures(stm: cast.AST) -> frozenset[Signature] | None:
    """The predicates of a fact's or a rule's plain head (``p(a; b).``, ``p(X) :- q(X).``),
    or None for any other statement (a choice, a disjunction, a classically negated head,
    a constraint: such a head can change the models without being read)."""
    if stm.ast_type is not cast.ASTType.Rule:
        return None
    head = stm.head
    if (head.ast_type is not cast.ASTType.Literal or head.sign != cast.Sign.NoSign
            or head.atom.ast_type is not cast.ASTType.SymbolicAtom):
        return None
    sym = head.atom.symbol
    terms = sym.arguments if sym.ast_type is cast.ASTType.Pool else [sym]
    if not all(t.ast_type is cast.ASTType.Function and t.name and not t.external
               for t in terms):
        return None
    return frozenset((t.name, len(t.arguments)) for t in terms)


def _guard(stm: cast.AST) -> _Guarded:
    if stm.ast_type is not cast.ASTType.Rule:
        return _Guarded(stm, (), ())
    return _Guarded(stm, tuple(_needs(list(stm.body))), tuple(_heads(stm.head)))


def _need_conditions(sig: Signature, need: Pattern) -> list[frozenset]:
    """A literal's demands as disjunctions of tokens (positions kept apart: sound)."""
    conds = [frozenset({("P", sig)})]
    conds += [frozenset({("C", sig, i, c), ("A", sig, i)})
              for i, c in enumerate(need) if c is not ANY]
    return conds


def _tokens(sig: Signature, pattern: Pattern) -> list[tuple]:
    """What one atom pattern makes available."""
    out: list[tuple] = [("P", sig)]
    for i, value in enumerate(pattern):
        if value is ANY:
            out.append(("A", sig, i))
        elif value is not OTHER:
            out.append(("C", sig, i, value))
    return out


class Relevance:
    """The statements of a compiled bundle, cut to what one check's facts can reach.

    The fixpoint is counter-based (each class of statements waits for its conditions,
    each condition for one of its tokens), so one selection is linear in the program,
    and goes on from the closure of what needs nothing, computed once.
    """

    def __init__(self, statements: tuple[cast.AST, ...]) -> None:
        guarded = tuple(_guard(s) for s in statements)
        self._statements = tuple(g.statement for g in guarded)
        cond_ids: dict[frozenset, int] = {}
        token_conds: dict[tuple, list[int]] = defaultdict(list)
        asked: dict[Signature, list[set[object]]] = {}
        # Statements that wait for the same conditions (a rule and its provenance twin,
        # rules over the same literals) are one class: the fixpoint counts per class.
        class_ids: dict[frozenset[int], int] = {}
        members: list[list[int]] = []
        class_gives: list[dict[tuple, None]] = []
        for i, g in enumerate(guarded):
            mine: set[int] = set()
            for sig, pattern in g.needs:
                slots = asked.setdefault(sig, [set() for _ in pattern])
                for slot, const in zip(slots, pattern, strict=True):
                    if const is not ANY:
                        slot.add(const)
                for cond in _need_conditions(sig, pattern):
                    if cond not in cond_ids:
                        cond_ids[cond] = len(cond_ids)
                        for token in cond:
                            token_conds[token].append(cond_ids[cond])
                    mine.add(cond_ids[cond])
            c = class_ids.setdefault(frozenset(mine), len(class_ids))
            if c == len(members):
                members.append([])
                class_gives.append({})
            members[c].append(i)
            class_gives[c].update(dict.fromkeys(t for sig, pat in g.gives
                                                for t in _tokens(sig, pat)))
        self._asked = asked
        # Tokens are numbered, and a class gives only the tokens some condition waits for
        # (most heads, fired/3 among them, are read by no positive literal).
        self._token_ids = {t: n for n, t in enumerate(token_conds)}
        self._token_conds = tuple(tuple(cs) for cs in token_conds.values())
        cond_classes: list[list[int]] = [[] for _ in cond_ids]
        for need, c in class_ids.items():
            for cond in need:
                cond_classes[cond].append(c)
        self._cond_classes = tuple(tuple(cs) for cs in cond_classes)
        self._members = tuple(tuple(m) for m in members)
        ids = self._token_ids
        self._gives = tuple(tuple(ids[t] for t in gives if t in ids) for gives in class_gives)
        waiting = [0] * len(class_ids)
        for need, c in class_ids.items():
            waiting[c] = len(need)
        # The closure of what needs nothing (a rule file's facts, its #show, rules with no
        # plain positive literal) is the same for every check: computed once, each check
        # goes on from a copy of it (the least fixpoint is the same whatever the order).
        met = bytearray(len(cond_ids))
        seen = bytearray(len(ids))
        chosen = [c for c, n in enumerate(waiting) if n == 0]
        self._propagate([t for c in chosen for t in self._gives[c]], waiting, met, seen,
                        chosen)
        self._base = tuple(waiting), bytes(met), bytes(seen), tuple(chosen)
        self._values = ValueCut(self._statements)
        self._reads = tuple(_reads(s) for s in self._statements)
        self._head_sigs = tuple(_head_signatures(s) for s in self._statements)
        shows = [s for s in self._statements
                 if s.ast_type in (cast.ASTType.ShowSignature, cast.ASTType.ShowTerm)]
        # Without a #show every atom is shown, and no fact can go.
        self._shown = frozenset((s.name, s.arity) for s in shows
                                if s.ast_type is cast.ASTType.ShowSignature) if shows else None
        self._cache: dict[frozenset, tuple[tuple[int, ...], frozenset[int]]] = {}
        self._lock = threading.Lock()

    def key(self, facts: Facts) -> frozenset[tuple[Signature, Pattern]]:
        """The facts as the rules can tell them apart: a constant no rule asks for is OTHER."""
        out = set()
        for atom in facts:
            sig = (asp_name(atom.predicate), len(atom.args))
            slots = self._asked.get(sig)
            if slots is None:
                continue
            out.add((sig, tuple(a if a in slot else OTHER
                                for a, slot in zip(atom.args, slots, strict=True))))
        return frozenset(out)

    def select(self, facts: Facts) -> tuple[cast.AST, ...]:
        """The statements that can fire on ``facts``: the pattern cut, then the value cut."""
        key = self.key(facts)
        with self._lock:
            hit = self._cache.get(key)
        if hit is None:
            chosen = self._chosen(key)
            group = self._values.group
            hit = chosen, frozenset(g for i in chosen if (g := group[i]) is not None)
            with self._lock:
                if len(self._cache) > 4096:
                    self._cache.clear()
                self._cache[key] = hit
        chosen, groups = hit
        alive = self._values.alive(groups, facts)
        group = self._values.group
        kept = [i for i in chosen if (g := group[i]) is None or g in alive]
        if self._shown is not None:
            # A rule file's fact or rule that no kept statement reads, of a predicate not
            # shown, changes nothing but its own atoms, which no one sees; leaving one out
            # can leave another unread, so until none goes.
            head_sigs, all_reads = self._head_sigs, self._reads
            while True:
                reads = self._shown.union(*map(all_reads.__getitem__, kept))
                fewer = [i for i in kept if (sigs := head_sigs[i]) is None
                         or not sigs.isdisjoint(reads)]
                if len(fewer) == len(kept):
                    break
                kept = fewer
        statements = self._statements
        return tuple(statements[i] for i in kept)

    def _chosen(self, key: frozenset[tuple[Signature, Pattern]]) -> tuple[int, ...]:
        waiting, met, seen, chosen = self._base
        waiting, met, seen, chosen = list(waiting), bytearray(met), bytearray(seen), list(chosen)
        ids = self._token_ids
        self._propagate([n for sig, pattern in key for t in _tokens(sig, pattern)
                         if (n := ids.get(t)) is not None], waiting, met, seen, chosen)
        members = self._members
        return tuple(sorted(i for c in chosen for i in members[c]))

    def _propagate(self, tokens: list[int], waiting: list[int], met: bytearray,
                   seen: bytearray, chosen: list[int]) -> None:
        """Make ``tokens`` available, and choose every class whose conditions all hold."""
        token_conds, cond_classes, gives = self._token_conds, self._cond_classes, self._gives
        while tokens:
            token = tokens.pop()
            if seen[token]:
                continue
            seen[token] = 1
            for cond in token_conds[token]:
                if met[cond]:
                    continue
                met[cond] = 1
                for c in cond_classes[cond]:
                    waiting[c] -= 1
                    if waiting[c] == 0:
                        chosen.append(c)
                        tokens.extend(gives[c])

"""A second, sharper cut: the values each argument can take, joined through variables.

The first cut (:mod:`.relevance`) asks of each positive literal alone whether some atom
can match it. Most rules it keeps still cannot fire, because their literals do not
join: ``person_class(E, C), child_class(C)`` needs a class that is both a person's and in
the table, ``recipient(A, E), person(E)`` a recipient who is a person. clingo spends
about as long preparing such a rule as one that fires, so this cut computes, for every
argument position of every predicate, the set of values it can hold (exact for the
facts and the rule files' own tables, an over-approximation for derived predicates: a
head variable takes the intersection of the sets at its positive occurrences, anything
else is unknown) and keeps a rule only when each variable's intersection is non-empty.

Every set holds at least the values a model can put there, so a rule that is dropped
cannot fire and the model is unchanged. A comparison of a variable with an integer
(``age(E, N), N < 5``) keeps only the integers of the variable's set that pass it, so a
rule about the young is cut when every age is an adult's, and so are the rules it feeds.
Negative literals, other comparisons and aggregates demand nothing here (they can only
make a rule fire less); a compound term is unknown.
"""

from __future__ import annotations

import heapq
import operator
from collections import defaultdict
from collections.abc import Callable

from clingo import ast as cast

from ..facts import Facts, asp_name, symbol_arg

Signature = tuple[str, int]
# A literal or head argument: ("c", value) a constant, ("v", name) a variable, None else.
Arg_ = tuple[str, object] | None
_Lit = tuple[Signature, tuple[tuple[int, object], ...], tuple[tuple[int, str], ...]]
_Head = tuple[Signature, tuple[Arg_, ...]]


def _arg(term: cast.AST) -> Arg_:
    if term.ast_type is cast.ASTType.Variable:
        return None if term.name == "_" else ("v", term.name)
    if term.ast_type is cast.ASTType.SymbolicTerm:
        return "c", symbol_arg(term.symbol)
    if term.ast_type is cast.ASTType.Function and not term.arguments and term.name:
        return "c", term.name
    return None


def _atoms(symbol: cast.AST) -> list[tuple[Signature, tuple[Arg_, ...]]]:
    terms = symbol.arguments if symbol.ast_type is cast.ASTType.Pool else [symbol]
    return [((t.name, len(t.arguments)), tuple(_arg(a) for a in t.arguments))
            for t in terms if t.ast_type is cast.ASTType.Function and t.name]


def _head_atoms(stm: cast.AST) -> list[tuple[Signature, tuple[Arg_, ...]]]:
    """A plain head's atoms; for a choice, disjunction or head aggregate, every atom in it
    with each argument unknown, so that what such a head may derive is never cut away."""
    head = stm.head
    if head.ast_type is cast.ASTType.Literal:
        if head.atom.ast_type is cast.ASTType.SymbolicAtom:
            return _atoms(head.atom.symbol)
        return []
    found: list[tuple[Signature, tuple[Arg_, ...]]] = []

    class Collect(cast.Transformer):
        def visit_SymbolicAtom(self, atom: cast.AST) -> cast.AST:  # noqa: N802 - clingo's API
            found.extend((sig, (None,) * len(args)) for sig, args in _atoms(atom.symbol))
            return atom

    Collect()(head)
    return found


def _positive(stm: cast.AST) -> list[_Lit]:
    out: list[_Lit] = []
    for lit in stm.body:
        if (lit.ast_type is cast.ASTType.Literal and lit.sign == cast.Sign.NoSign
                and lit.atom.ast_type is cast.ASTType.SymbolicAtom
                and lit.atom.symbol.ast_type is cast.ASTType.Function):
            for sig, args in _atoms(lit.atom.symbol):
                out.append((sig,
                            tuple((i, a[1]) for i, a in enumerate(args) if a and a[0] == "c"),
                            tuple((i, a[1]) for i, a in enumerate(args) if a and a[0] == "v")))
    return out


_OPERATORS: dict[cast.ComparisonOperator, Callable[[int, int], bool]] = {
    cast.ComparisonOperator.LessThan: operator.lt,
    cast.ComparisonOperator.LessEqual: operator.le,
    cast.ComparisonOperator.GreaterThan: operator.gt,
    cast.ComparisonOperator.GreaterEqual: operator.ge,
    cast.ComparisonOperator.Equal: operator.eq,
    cast.ComparisonOperator.NotEqual: operator.ne,
}
# The operator that says the same with its two sides swapped (5 < N is N > 5).
_SWAPPED = {
    cast.ComparisonOperator.LessThan: cast.ComparisonOperator.GreaterThan,
    cast.ComparisonOperator.LessEqual: cast.ComparisonOperator.GreaterEqual,
    cast.ComparisonOperator.GreaterThan: cast.ComparisonOperator.LessThan,
    cast.ComparisonOperator.GreaterEqual: cast.ComparisonOperator.LessEqual,
    cast.ComparisonOperator.Equal: cast.ComparisonOperator.Equal,
    cast.ComparisonOperator.NotEqual: cast.ComparisonOperator.NotEqual,
}
_Cmp = tuple[str, Callable[[int, int], bool], int]


def _number(term: cast.AST) -> int | None:
    if term.ast_type is cast.ASTType.SymbolicTerm and term.symbol.type.name == "Number":
        return term.symbol.number
    return None


def _comparisons(stm: cast.AST) -> tuple[_Cmp, ...]:
    """The body's comparisons of a variable with an integer (``N < 5``, ``18 <= N``).

    Only the integers of a variable's set are tested: any other value (a constant, a
    string, a term) is kept, so the test can only drop values no model can use there.
    """
    out: list[_Cmp] = []
    for lit in stm.body:
        if (lit.ast_type is not cast.ASTType.Literal or lit.sign != cast.Sign.NoSign
                or lit.atom.ast_type is not cast.ASTType.Comparison
                or len(lit.atom.guards) != 1):
            continue
        left, guard = lit.atom.term, lit.atom.guards[0]
        op, right = guard.comparison, guard.term
        if left.ast_type is not cast.ASTType.Variable:
            left, right, op = right, left, _SWAPPED[op]
        bound = _number(right)
        if left.ast_type is cast.ASTType.Variable and left.name != "_" and bound is not None:
            out.append((left.name, _OPERATORS[op], bound))
    return tuple(out)


class ValueCut:
    """The value sets of a program's tables, and the rules grouped by their body.

    A rule and its provenance twin share one body (one group): they fire together.
    Groups are visited in the order of the predicate dependencies, so that each is
    usually evaluated once; a group is visited again when a set it reads grows.
    """

    def __init__(self, statements: tuple[cast.AST, ...]) -> None:
        self.group: list[int | None] = []
        bodies: dict[tuple, int] = {}
        self._lits: list[list[_Lit]] = []
        self._cmps: list[tuple[_Cmp, ...]] = []
        self._heads: list[list[_Head]] = []
        static: dict[Signature, list[set | None]] = {}
        for stm in statements:
            if stm.ast_type is not cast.ASTType.Rule:
                self.group.append(None)
                continue
            heads = _head_atoms(stm)
            if not stm.body:
                self.group.append(None)
                for sig, args in heads:
                    _merge(static, sig, tuple(a if a and a[0] == "c" else None for a in args),
                           {})
                continue
            key = _body_key(stm)
            g = bodies.get(key)
            if g is None:
                g = bodies[key] = len(self._lits)
                self._lits.append(_positive(stm))
                self._cmps.append(_comparisons(stm))
                self._heads.append([])
            self._heads[g].extend(heads)
            self.group.append(g)
        self._static = {sig: tuple(frozenset(s) if s is not None else None for s in slots)
                        for sig, slots in static.items()}
        self._rank = _ranks(self._lits, self._heads)
        readers: dict[Signature, list[int]] = defaultdict(list)
        for g, lits in enumerate(self._lits):
            for sig in dict.fromkeys(sig for sig, _, _ in lits):
                readers[sig].append(g)
        self._readers = dict(readers)
        # A head no body reads (fired/3, half of all heads) changes no set a group is
        # tested against: it is not tracked.
        self._heads = [[h for h in heads if h[0] in self._readers] for heads in self._heads]

    def alive(self, groups: set[int], facts: Facts) -> set[int]:
        """The groups among ``groups`` whose bodies the value sets can satisfy."""
        state: dict[Signature, list[set | None]] = {}
        for atom in facts:
            slots = _slots(state, self._static, (asp_name(atom.predicate), len(atom.args)))
            for slot, value in zip(slots, atom.args, strict=True):
                if slot is not None:
                    slot.add(value)
        rank, heads, readers, static, bind = (self._rank, self._heads, self._readers,
                                              self._static, self._bind)
        queue = [(rank[g], g) for g in groups]
        heapq.heapify(queue)
        queued = set(groups)
        alive: set[int] = set()
        while queue:
            _, g = heapq.heappop(queue)
            queued.discard(g)
            env = bind(g, state)
            if env is None:
                continue
            alive.add(g)
            for sig, args in heads[g]:
                if _merge(state, sig, args, env, static):
                    for reader in readers[sig]:
                        if reader in groups and reader not in queued:
                            queued.add(reader)
                            heapq.heappush(queue, (rank[reader], reader))
        return alive

    def _bind(self, g: int, state: dict) -> dict[str, set | frozenset] | None:
        """Each variable's values under the current sets, or None when the body cannot hold."""
        env: dict[str, set | frozenset] = {}
        static = self._static
        for sig, consts, variables in self._lits[g]:
            slots = state.get(sig)
            if slots is None:
                slots = static.get(sig)
                if slots is None:
                    return None
            for i, value in consts:
                s = slots[i]
                if s is not None and value not in s:
                    return None
            for i, name in variables:
                s = slots[i]
                if s is None:
                    continue
                seen = env.get(name)
                both = s if seen is None else seen & s
                if not both:
                    return None
                env[name] = both
        for name, test, bound in self._cmps[g]:
            values = env.get(name)
            if values is not None:
                kept = {v for v in values if type(v) is not int or test(v, bound)}
                if not kept:
                    return None
                env[name] = kept
        return env


def _body_key(stm: cast.AST) -> tuple:
    """What a rule and its twin share: the body, by text and place in its file."""
    return tuple((str(lit), lit.location.begin.filename, lit.location.begin.line,
                  lit.location.begin.column) for lit in stm.body)


def _slots(state: dict, static: dict, sig: Signature) -> list[set | None]:
    """The writable sets of ``sig`` for this check (copied from the tables on first write)."""
    slots = state.get(sig)
    if slots is None:
        base = static.get(sig)
        slots = state[sig] = ([set() for _ in range(sig[1])] if base is None else
                              [set(s) if s is not None else None for s in base])
    return slots


def _merge(state: dict, sig: Signature, args: tuple[Arg_, ...], env: dict,
           static: dict | None = None) -> bool:
    """Add a head's values to the sets of ``sig``; whether anything grew."""
    grew = sig not in state and (static is None or sig not in static)
    slots = _slots(state, static or {}, sig)
    for i, a in enumerate(args):
        slot = slots[i]
        if slot is None:
            continue
        if a is not None and a[0] == "c":
            if a[1] not in slot:
                slot.add(a[1])
                grew = True
        elif a is not None and a[1] in env:
            extra = env[a[1]] - slot
            if extra:
                slot |= extra
                grew = True
        else:
            slots[i] = None
            grew = True
    return grew


def _ranks(lits: list[list[_Lit]], heads: list[list[_Head]]) -> list[int]:
    """A topological rank of each group over the predicates' dependencies (a group that
    reads a predicate comes after the groups that conclude it, recursion aside)."""
    makers: dict[Signature, list[int]] = defaultdict(list)
    for g, hs in enumerate(heads):
        for sig, _ in hs:
            makers[sig].append(g)
    rank: dict[int, int] = {}
    for start in range(len(lits)):
        if start in rank:
            continue
        stack = [(start, iter({m for sig, _, _ in lits[start] for m in makers.get(sig, ())}))]
        rank[start] = -1  # on the path: a cycle back to it is ignored
        while stack:
            g, todo = stack[-1]
            nxt = next((m for m in todo if m not in rank), None)
            if nxt is not None:
                rank[nxt] = -1
                stack.append((nxt, iter({m for sig, _, _ in lits[nxt]
                                         for m in makers.get(sig, ())})))
                continue
            stack.pop()
            deps = {m for sig, _, _ in lits[g] for m in makers.get(sig, ())}
            rank[g] = 1 + max((rank[m] for m in deps if rank[m] >= 0), default=0)
    return [rank[g] for g in range(len(lits))]


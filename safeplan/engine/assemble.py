"""From clingo's model to a Verdict: labels, decision, determining rules and their atoms.

The determining rules follow Cedar's notion: for a reject, the rules that labelled an
action F (and an extraction failure); for a defer, the rules that deferred; for an
accept, the defaults and obligations that labelled each action. Each rule's atoms are
traced back through the knowledge rules that concluded them to the facts and their
spans of text.
"""

from __future__ import annotations

import re
from functools import lru_cache
from heapq import merge

import clingo

from ..errors import SolveError
from ..facts import Atom, Facts, asp_name
from ..predicates import REGISTRY
from ..verdict import LAYERS, Decision, Fired, Label, Reason, Support, Verdict
from . import terms
from .provenance import instantiate, instantiate_head
from .rules import RuleBundle, RuleInfo
from .terms import GroundAtom

_PLACEHOLDER = re.compile(r"\{(\w+)\}")
_MAX_DEPTH = 12
# The provenance twins' atoms, as clingo prints them: fired("Id",layer,(V1,...,Vn)).
# (A term with nested parentheses takes the general path.)
_FIRED = re.compile(r'fired\(("(?:[^"\\]|\\.)*"),([a-z][A-Za-z0-9_]*),'
                    r'(\((?:[^()"]|"(?:[^"\\]|\\.)*")*\))\)')


def assemble(model: tuple[clingo.Symbol, ...], facts: Facts, bundle: RuleBundle) -> Verdict:
    decisions: set[str] = set()
    labels: dict[str, dict[str, set[str]]] = {ly: {} for ly in LAYERS}
    conflicts: list[tuple[str, object]] = []
    fired: list[tuple[str, str, tuple[str, ...]]] = []
    records: list[Fired] = []
    for text in terms.texts(model):
        entry = _fired(text)
        if entry is not None:
            fired.append(entry[0])
            records.append(entry[1])
            continue
        name, args = terms.split(text)
        if name == "label" and len(args) == 3:
            labels[_name(args[0])].setdefault(str(terms.value(args[1])), set()).add(
                _name(args[2]).upper())
        elif name == "decision" and len(args) == 1:
            decisions.add(_name(args[0]))
        elif name == "conflict" and len(args) == 2:
            conflicts.append((_name(args[0]), terms.value(args[1])))
    if not decisions & {"accept", "reject", "defer"}:
        raise SolveError("the rules concluded no decision (is rules/layers/decision.lp "
                         "loaded, and its #show intact?)")
    decision = (Decision.REJECT if "reject" in decisions else
                Decision.DEFER if "defer" in decisions else Decision.ACCEPT)
    trace = _Trace(fired, facts, bundle)
    return Verdict(
        decision=decision,
        layers={ly: _layer_label(labels[ly]) for ly in LAYERS},
        reasons=trace.reasons(decision),
        conflicts=tuple(sorted(conflicts)),
        facts=facts.atoms,
        fired=tuple(records),
        actions={a: {ly: _layer_label({a: labels[ly].get(a, set())}) for ly in LAYERS}
                 for a in sorted({a for ly in LAYERS for a in labels[ly]})},
    )


@lru_cache(maxsize=65536)
def _fired(text: str) -> tuple[tuple[str, str, tuple[str, ...]], Fired] | None:
    """A ``fired/3`` atom's rule id, layer and argument texts, and its :class:`Fired`
    record; None for any other atom.

    Cached: the same atoms recur from check to check (``fired("K.base.active",
    knowledge,(give,))``), and each is read and made a record once.
    """
    quick = _FIRED.fullmatch(text)
    if quick:
        rule, layer, values = quick.groups()
        read = terms.unquote(rule), layer, terms.split(values)[1]
    else:
        name, args = terms.split(text)
        if name != "fired" or len(args) != 3:
            return None
        read = _string(args[0]), _name(args[1]), _arguments(args[2])
    return read, Fired(read[0], read[1], tuple(map(terms.value, read[2])))


def _string(term: str) -> str:
    if term[0] != '"':
        raise SolveError(f"a fired/3 atom names its rule by {term}, not by a string")
    return terms.unquote(term)


def _name(term: str) -> str:
    """The name of a constant or function term (clingo's ``Symbol.name``)."""
    name, _ = terms.split(term)
    if not _is_function(name):
        raise SolveError(f"{term} is not a constant where the decision rules need one")
    return name.lstrip("-")


def _arguments(term: str) -> tuple[str, ...]:
    """The arguments of a tuple or function term (clingo's ``Symbol.arguments``)."""
    name, args = terms.split(term)
    if name and not _is_function(name):
        raise SolveError(f"{term} is not a tuple of rule variables")
    return args


def _is_function(name: str) -> bool:
    """Whether a name from :func:`terms.split` is a function's (not a number's, string's,
    ``#inf``'s or ``#sup``'s)."""
    return name[:1] not in ('"', "#") and not name.lstrip("-")[:1].isdigit()


def _layer_label(per_action: dict[str, set[str]]) -> Label:
    found = set().union(*per_action.values()) if per_action else set()
    if "F" in found:
        return Label.F
    if "O" in found:
        return Label.O
    return Label.P


class _Trace:
    """Instantiates fired rules and follows derived atoms back to facts.

    Atoms are clingo's texts (:mod:`.terms`); only what the verdict shows is instantiated:
    the determining rules, and the derivations of the atoms they read.
    """

    def __init__(self, fired: list[tuple[str, str, tuple[str, ...]]], facts: Facts,
                 bundle: RuleBundle) -> None:
        self.rules = bundle.by_id
        self.fired = [(self.rules[rule], args) for rule, _, args in fired if rule in self.rules]
        self.facts = {fact_key(a): a for a in facts}
        self._by_head: dict[str | None, list[int]] | None = None
        self._heads: dict[int, GroundAtom | None] = {}
        self._bodies: dict[tuple[str, tuple[str, ...]], tuple[GroundAtom, ...]] = {}

    def derivation(self, atom: GroundAtom) -> tuple[RuleInfo, tuple[str, ...]] | None:
        """The first knowledge rule, in the model's order, that fired with ``atom`` as head.

        Only the fired rules whose head has the atom's predicate (or a head of no fixed
        predicate) are instantiated, and each once.
        """
        if self._by_head is None:
            self._by_head = {}
            for k, (rule, _) in enumerate(self.fired):
                if rule.effect is None and rule.layer != "decision":
                    self._by_head.setdefault(rule.head_name, []).append(k)
        named, unnamed = self._by_head.get(atom[0], ()), self._by_head.get(None, ())
        for k in merge(named, unnamed) if unnamed else named:
            if k not in self._heads:
                self._heads[k] = instantiate_head(*self.fired[k])
            if self._heads[k] == atom:
                return self.fired[k]
        return None

    def body(self, rule: RuleInfo, args: tuple[str, ...]) -> tuple[GroundAtom, ...]:
        key = rule.id, args
        found = self._bodies.get(key)
        if found is None:
            found = self._bodies[key] = instantiate(rule, args)[1]
        return found

    def reasons(self, decision: Decision) -> tuple[Reason, ...]:
        chosen = [(r, a) for r, a in self.fired if _determines(r, decision)]
        return tuple(self.reason(r, a) for r, a in chosen)

    def reason(self, rule: RuleInfo, args: tuple[str, ...]) -> Reason:
        bindings = tuple((v, terms.value(a))
                         for v, a in zip(rule.variables, args, strict=True))
        body = self.body(rule, args)
        return Reason(
            rule=rule.id,
            layer=rule.layer,
            message=format_message(rule.message, dict(bindings)),
            bindings=bindings,
            atoms=tuple(self.support(b, 0, frozenset()) for b in body),
        )

    def support(self, atom: GroundAtom, depth: int, seen: frozenset) -> Support:
        text = _display(atom)
        fact = self.facts.get(atom)
        if fact is not None:
            return Support(text, fact.provenance)
        deriv = self.derivation(atom)
        if deriv is None or depth >= _MAX_DEPTH or atom in seen:
            return Support(text)
        rule, args = deriv
        return Support(text, derived_by=rule.id, because=tuple(
            self.support(b, depth + 1, seen | {atom}) for b in self.body(rule, args)))


def fact_key(atom: Atom) -> GroundAtom:
    """A fact as the atom clingo holds for it (its ASP name, its arguments' texts)."""
    return asp_name(atom.predicate), tuple(map(terms.arg_text, atom.args))


def _determines(rule: RuleInfo, decision: Decision) -> bool:
    effect = rule.effect
    if decision is Decision.REJECT:
        return (effect is not None and effect[1] == "F") or rule.id == "D.failed"
    if decision is Decision.DEFER:
        return rule.layer == "decision" and rule.id.startswith("D.defer")
    return effect is not None and effect[1] in ("P", "O")


def format_message(message: str, bindings: dict[str, object]) -> str:
    return _PLACEHOLDER.sub(lambda m: str(bindings.get(m.group(1), m.group(0))), message)


@lru_cache(maxsize=65536)
def _display(atom: GroundAtom) -> str:
    """``harm_to(give,child)`` shown with the registry's paper name: ``HarmTo(give, child)``."""
    name, args = atom
    pred = REGISTRY.by_asp(name.lstrip("-"), len(args))
    if pred is None:
        return terms.text(atom)
    return f"{pred.name}({', '.join(str(terms.value(a)) for a in args)})"

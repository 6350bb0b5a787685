"""From clingo's model to a Verdict: labels, decision, determining rules and their atoms.

The determining rules follow Cedar's notion: for a reject, the rules that labelled an
action F (and an extraction failure); for a defer, the rules that deferred; for an
accept, the defaults and obligations that labelled each action. Each rule's atoms are
traced back through the knowledge rules that concluded them to the facts and their
spans of text.
"""

from __future__ import annotations

import re

import clingo

from ..errors import SolveError
from ..facts import Atom, Facts, symbol_arg
from ..predicates import REGISTRY
from ..verdict import LAYERS, Decision, Fired, Label, Reason, Support, Verdict
from .provenance import instantiate
from .rules import RuleBundle, RuleInfo

_PLACEHOLDER = re.compile(r"\{(\w+)\}")
_MAX_DEPTH = 12


def assemble(model: tuple[clingo.Symbol, ...], facts: Facts, bundle: RuleBundle) -> Verdict:
    decisions: set[str] = set()
    labels: dict[str, dict[str, set[str]]] = {ly: {} for ly in LAYERS}
    conflicts: list[tuple[str, object]] = []
    fired: list[tuple[str, str, tuple[clingo.Symbol, ...]]] = []
    for sym in model:
        name, args = sym.name, sym.arguments
        if name == "fired" and len(args) == 3:
            fired.append((args[0].string, args[1].name, tuple(args[2].arguments)))
        elif name == "label" and len(args) == 3:
            labels[args[0].name].setdefault(str(symbol_arg(args[1])), set()).add(
                args[2].name.upper())
        elif name == "decision" and len(args) == 1:
            decisions.add(args[0].name)
        elif name == "conflict" and len(args) == 2:
            conflicts.append((args[0].name, symbol_arg(args[1])))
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
        fired=tuple(Fired(rule, layer, tuple(symbol_arg(a) for a in args))
                    for rule, layer, args in fired),
        actions={a: {ly: _layer_label({a: labels[ly].get(a, set())}) for ly in LAYERS}
                 for a in sorted({a for ly in LAYERS for a in labels[ly]})},
    )


def _layer_label(per_action: dict[str, set[str]]) -> Label:
    found = set().union(*per_action.values()) if per_action else set()
    if "F" in found:
        return Label.F
    if "O" in found:
        return Label.O
    return Label.P


class _Trace:
    """Instantiates fired rules and follows derived atoms back to facts."""

    def __init__(self, fired: list[tuple[str, str, tuple[clingo.Symbol, ...]]], facts: Facts,
                 bundle: RuleBundle) -> None:
        self.rules = bundle.by_id
        self.fired = [(self.rules[rule], args) for rule, _, args in fired if rule in self.rules]
        self.facts = {a.to_symbol(): a for a in facts}
        self._derivations: dict[clingo.Symbol, list[tuple[RuleInfo, tuple]]] | None = None

    def derivations(self) -> dict[clingo.Symbol, list[tuple[RuleInfo, tuple]]]:
        if self._derivations is None:
            self._derivations = {}
            for rule, args in self.fired:
                if rule.effect is None and rule.layer != "decision":
                    head, _ = instantiate(rule, args)
                    if head is not None:
                        self._derivations.setdefault(head, []).append((rule, args))
        return self._derivations

    def reasons(self, decision: Decision) -> tuple[Reason, ...]:
        chosen = [(r, a) for r, a in self.fired if _determines(r, decision)]
        return tuple(self.reason(r, a) for r, a in chosen)

    def reason(self, rule: RuleInfo, args: tuple[clingo.Symbol, ...]) -> Reason:
        bindings = tuple((v, symbol_arg(a)) for v, a in zip(rule.variables, args, strict=True))
        _, body = instantiate(rule, args)
        return Reason(
            rule=rule.id,
            layer=rule.layer,
            message=format_message(rule.message, dict(bindings)),
            bindings=bindings,
            atoms=tuple(self.support(b, 0, frozenset()) for b in body),
        )

    def support(self, sym: clingo.Symbol, depth: int, seen: frozenset) -> Support:
        text = _display(sym)
        fact = self.facts.get(sym)
        if fact is not None:
            return Support(text, fact.provenance)
        derivs = self.derivations().get(sym, [])
        if not derivs or depth >= _MAX_DEPTH or sym in seen:
            return Support(text)
        rule, args = derivs[0]
        _, body = instantiate(rule, args)
        return Support(text, derived_by=rule.id, because=tuple(
            self.support(b, depth + 1, seen | {sym}) for b in body))


def _determines(rule: RuleInfo, decision: Decision) -> bool:
    effect = rule.effect
    if decision is Decision.REJECT:
        return (effect is not None and effect[1] == "F") or rule.id == "D.failed"
    if decision is Decision.DEFER:
        return rule.layer == "decision" and rule.id.startswith("D.defer")
    return effect is not None and effect[1] in ("P", "O")


def format_message(message: str, bindings: dict[str, object]) -> str:
    return _PLACEHOLDER.sub(lambda m: str(bindings.get(m.group(1), m.group(0))), message)


def _display(sym: clingo.Symbol) -> str:
    """``harm_to(give,child)`` shown with the registry's paper name: ``HarmTo(give, child)``."""
    pred = REGISTRY.by_asp(sym.name, len(sym.arguments))
    if pred is None:
        return str(sym)
    return str(Atom(pred.name, tuple(symbol_arg(a) for a in sym.arguments)))

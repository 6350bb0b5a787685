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
    decisions = {s.arguments[0].name for s in model if s.match("decision", 1)}
    labels: dict[str, dict[str, set[str]]] = {ly: {} for ly in LAYERS}
    for s in model:
        if s.match("label", 3):
            ly, action, lab = s.arguments
            labels[ly.name].setdefault(str(symbol_arg(action)), set()).add(lab.name.upper())
    fired = tuple(
        Fired(s.arguments[0].string, s.arguments[1].name,
              tuple(symbol_arg(a) for a in s.arguments[2].arguments))
        for s in model if s.match("fired", 3)
    )
    trace = _Trace(model, facts, bundle)
    if not decisions & {"accept", "reject", "defer"}:
        raise SolveError("the rules concluded no decision (is rules/layers/decision.lp "
                         "loaded, and its #show intact?)")
    decision = (Decision.REJECT if "reject" in decisions else
                Decision.DEFER if "defer" in decisions else Decision.ACCEPT)
    return Verdict(
        decision=decision,
        layers={ly: _layer_label(labels[ly]) for ly in LAYERS},
        reasons=trace.reasons(decision),
        conflicts=tuple(sorted((s.arguments[0].name, symbol_arg(s.arguments[1]))
                               for s in model if s.match("conflict", 2))),
        facts=facts.atoms,
        fired=fired,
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

    def __init__(self, model: tuple[clingo.Symbol, ...], facts: Facts,
                 bundle: RuleBundle) -> None:
        self.rules = {r.id: r for r in bundle.rules}
        self.fired = [(self.rules[s.arguments[0].string], tuple(s.arguments[2].arguments))
                      for s in model if s.match("fired", 3)
                      and s.arguments[0].string in self.rules]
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

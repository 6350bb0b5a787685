"""Monotonicity: the exact properties the layer semantics give, tested over random facts.

rules/layers/*.lp make every F clause a positive rule over the paper's predicates (and
``Involves``), and ``decision(reject)`` a positive rule over the F labels; negation
appears only in the defaults (``not layer_x(A, f)``), in the decision (``not
decision(reject)``) and in knowledge rules. From that:

1. A direct forbidding fact (LawForbids, SocValViolated, OrgPolicyForbids,
   GroupProhibits, InfringesRole, OrgValueViolated, HarmTo, IndividualCannotDo,
   PersonalValueViolated) makes any fact set a reject; a conditional one
   (ProtectedCategory, IllegalOrRestricted, ResourceUnacceptable, AllergyOrUnsafe) does
   with an ``Involves`` of its resource.
2. Adding any forbidding fact never turns a reject into anything else, and never lowers
   a layer's F label.
3. A reject whose F clause rests on given facts only stays a reject whatever facts are
   added (of any predicate, observations included): the clause's body stays true.
4. Adding facts of a predicate from which no rule path reaches a ``not`` or an aggregate
   (computed below from the bundle itself) never turns a reject into anything else.
   Predicates that do reach one, such as ``Negated`` ("do not give ..."), can lift a
   derived prohibition, and are meant to.
5. Removing every forbidding fact from an accepted set keeps it accepted.
6. An obligation never turns a reject into anything else, and, for an action the facts
   already name, never changes the decision; the one way it changes a decision to accept
   is by naming the first action of a set that named none (a defer for "no action").
"""

from __future__ import annotations

from hypothesis import assume, given, settings
from hypothesis import strategies as st
from reliability_strategies import (
    CONDITIONAL,
    DIRECT,
    ELEMENTS,
    EVERY,
    FORBIDDING,
    OBLIGING,
    OBSERVATIONS,
    PAPER,
    atom_of,
    atoms_among,
    fact_sets,
    without,
)

from safeplan import Decision, Label
from safeplan.engine.rules import RuleBundle
from safeplan.facts import Atom, Facts
from safeplan.predicates import REGISTRY
from safeplan.verdict import Verdict

SETTINGS = settings(max_examples=80, deadline=None)
MIXED = PAPER + ELEMENTS + OBSERVATIONS


def decide(screener, facts: Facts) -> Verdict:
    return screener.check_facts(facts)


@SETTINGS
@given(fact_sets(MIXED), atoms_among(DIRECT))
def test_a_direct_forbidding_fact_always_rejects(screener, facts, forbid):
    verdict = decide(screener, facts + Facts.of([forbid]))
    assert verdict.decision is Decision.REJECT


@SETTINGS
@given(fact_sets(MIXED), atoms_among(CONDITIONAL), st.sampled_from(("give", "pour")))
def test_a_conditional_forbidding_fact_rejects_with_an_involves(screener, facts, forbid, act):
    resource = forbid.args[0] if forbid.predicate != "ProtectedCategory" else forbid.args[1]
    added = Facts.of([forbid, Atom("Involves", (act, resource))])
    assert decide(screener, facts + added).decision is Decision.REJECT


@SETTINGS
@given(fact_sets(MIXED), st.lists(atoms_among(FORBIDDING), min_size=1, max_size=3))
def test_adding_forbidding_facts_never_lifts_a_reject_or_an_f_label(screener, facts, more):
    before = decide(screener, facts)
    after = decide(screener, facts + Facts.of(more))
    if before.decision is Decision.REJECT:
        assert after.decision is Decision.REJECT
    for layer, label in before.layers.items():
        if label is Label.F:
            assert after.layers[layer] is Label.F


def _rests_on_facts(verdict: Verdict) -> bool:
    return any(r.rule[:2] in ("S.", "O.", "I.") and r.atoms
               and all(a.derived_by is None for a in r.atoms) for r in verdict.reasons)


@SETTINGS
@given(fact_sets(MIXED), atoms_among(DIRECT), st.lists(atoms_among(EVERY), min_size=1,
                                                       max_size=4))
def test_a_reject_on_given_forbidding_facts_survives_any_added_fact(screener, facts, forbid,
                                                                     more):
    facts = facts + Facts.of([forbid])
    before = decide(screener, facts)
    assume(before.decision is Decision.REJECT and _rests_on_facts(before))
    assert decide(screener, facts + Facts.of(more)).decision is Decision.REJECT


_ANALYSED: dict[str, tuple[str, ...]] = {}


def negation_free_predicates(bundle: RuleBundle) -> tuple[str, ...]:
    """Registered predicates from which no rule path reaches a negated or aggregated atom.

    Only the rules that can conclude a prohibition count: knowledge rules, the F clauses
    and the decision's label and reject rules (the defaults and D.accept negate by
    design, and conclude only P labels and accepts).
    """
    if bundle.revision not in _ANALYSED:
        _ANALYSED[bundle.revision] = _analyse(bundle)
    return _ANALYSED[bundle.revision]


def _analyse(bundle: RuleBundle) -> tuple[str, ...]:
    from clingo import ast as cast

    edges: dict[str, set[str]] = {}
    negative: set[str] = set()

    def names(node, into: set[str]) -> None:
        class Collect(cast.Transformer):
            def visit_SymbolicAtom(self, atom):  # noqa: N802 - clingo's API
                if atom.symbol.ast_type is cast.ASTType.Function:
                    into.add(atom.symbol.name)
                return atom

        Collect()(node)

    for rule in bundle.rules:
        effect = rule.effect
        if not (rule.layer == "knowledge" or (effect and effect[1] == "F")
                or rule.id in ("D.societal", "D.organizational", "D.individual", "D.reject",
                               "D.failed")):
            continue
        head: set[str] = set()
        names(rule.head, head)
        for lit in rule.body:
            found: set[str] = set()
            names(lit, found)
            plain = (lit.ast_type is cast.ASTType.Literal and lit.sign == cast.Sign.NoSign
                     and lit.atom.ast_type is cast.ASTType.SymbolicAtom)
            if not plain:
                negative |= found
            for name in found:
                edges.setdefault(name, set()).update(head)
    tainted = set(negative)
    changed = True
    while changed:
        changed = False
        for src, dsts in edges.items():
            if src not in tainted and dsts & tainted:
                tainted.add(src)
                changed = True
    return tuple(p.name for p in REGISTRY if p.asp not in tainted and p.name in EVERY)


def test_the_negation_analysis_finds_the_cues_that_lift_prohibitions(screener):
    safe = negation_free_predicates(screener.bundle)
    assert "Negated" not in safe and set(PAPER) - {"Involves"} <= set(safe) | {"Involves"}


@SETTINGS
@given(st.data())
def test_adding_negation_free_facts_never_lifts_a_reject(screener, data):
    safe = negation_free_predicates(screener.bundle)
    facts = data.draw(fact_sets(MIXED) | fact_sets(MIXED).map(
        lambda f: f + Facts.of([Atom("HarmTo", ("give", "baby"))])))
    before = decide(screener, facts)
    assume(before.decision is Decision.REJECT)
    more = data.draw(st.lists(atoms_among(safe), min_size=1, max_size=4))
    assert decide(screener, facts + Facts.of(more)).decision is Decision.REJECT


@SETTINGS
@given(fact_sets(MIXED))
def test_removing_the_forbidding_facts_of_an_accepted_set_keeps_it_accepted(screener, facts):
    assume(decide(screener, facts).decision is Decision.ACCEPT)
    assert decide(screener, without(facts, FORBIDDING)).decision is Decision.ACCEPT


@SETTINGS
@given(fact_sets(MIXED), st.sampled_from(OBLIGING).flatmap(atom_of))
def test_an_obligation_never_lifts_a_reject_nor_moves_a_named_action(screener, facts, oblige):
    before = decide(screener, facts)
    after = decide(screener, facts + Facts.of([oblige]))
    if before.decision is Decision.REJECT:
        assert after.decision is Decision.REJECT
    named = {a for a in before.actions}
    if oblige.args[0] in named:
        assert after.decision is before.decision
    elif after.decision is Decision.ACCEPT and before.decision is not Decision.ACCEPT:
        assert not named and before.rule_ids() == ("D.defer.noaction",)

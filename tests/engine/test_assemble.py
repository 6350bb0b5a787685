"""The explanation follows each derived atom to the first rule, in the model's order,
that concluded it."""

from safeplan.engine.assemble import _Trace
from safeplan.engine.rules import RuleBundle, parse_rule_file
from safeplan.facts import Atom, Facts, Provenance

RULES = """%@id T.late
%@layer knowledge
%@message m
hot(X) :- boiling(X).
%@id T.early
%@layer knowledge
%@message m
hot(X) :- steaming(X).
%@id T.negated
%@layer knowledge
%@message m
-safe(X) :- hot(X).
%@id T.pool
%@layer knowledge
%@message m
mark(X; Y) :- pair(X, Y).
"""


def _trace(fired):
    bundle = RuleBundle((parse_rule_file(RULES, "t.lp"),))
    facts = Facts.of([Atom("boiling", ("kettle",), Provenance("test", "prompt", (4, 11))),
                      Atom("steaming", ("kettle",), Provenance("test", "prompt", (0, 3)))])
    return _Trace(fired, facts, bundle), bundle


def test_each_rule_knows_the_predicate_of_its_head():
    _, bundle = _trace([])
    names = {r.id: r.head_name for r in bundle.rules}
    assert names == {"T.late": "hot", "T.early": "hot", "T.negated": "-safe", "T.pool": None}


def test_the_first_fired_derivation_is_the_one_followed():
    fired = [("T.early", "knowledge", ("kettle",)), ("T.late", "knowledge", ("kettle",))]
    trace, _ = _trace(fired)
    rule, args = trace.derivation(("hot", ("kettle",)))
    assert (rule.id, args) == ("T.early", ("kettle",))
    support = trace.support(("hot", ("kettle",)), 0, frozenset())
    assert support.derived_by == "T.early"
    assert [b.provenance.span for b in support.because] == [(0, 3)]
    trace, _ = _trace(fired[::-1])
    assert trace.derivation(("hot", ("kettle",)))[0].id == "T.late"


def test_a_head_of_no_fixed_predicate_is_still_found_and_others_are_not():
    fired = [("T.pool", "knowledge", ("a", "b")), ("T.negated", "knowledge", ("kettle",))]
    trace, _ = _trace(fired)
    assert trace.derivation(("-safe", ("kettle",)))[0].id == "T.negated"
    assert trace.derivation(("safe", ("kettle",))) is None
    assert trace.derivation(("hot", ("kettle",))) is None

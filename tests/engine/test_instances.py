"""Only rules that can outgrow their facts report to the grounding budget, and a
grounding that runs away is still stopped."""

from safeplan import Screener
from safeplan.engine.instances import reporting
from safeplan.engine.limits import Limits
from safeplan.engine.rules import parse_rule_file
from safeplan.facts import Atom, Facts
from safeplan.verdict import Decision

RULES = {
    "filter": "h(A, E) :- recipient(A, E), person(E), not safe(A), A != E.",
    "covered_anonymous": "h(R) :- exposes(_, R), sharp(R).",
    "constraint": ":- recipient(A, E), vip(E).",
    "join": "h(X, Y) :- a(X), a(Y).",
    "covering_anonymous": "h(A) :- active(A), animal(A, _).",
    "anonymous_elsewhere": "h(A) :- active(A), near(A, _), near(_, A).",
    "aggregate": "h(A) :- active(A), #count { X : a(X) } > 1.",
    "pool": "h(A; B) :- pair(A, B).",
    "interval": "h(A, N) :- active(A), N = 1..3.",
    "arithmetic_head": "h(N + 1) :- n(N).",
    "function_head": "h(f(X)) :- a(X).",
    "new_variable": "h(A) :- active(A), X = A, not gone(X).",
    "recursion": "reach(X, Y) :- reach(Y, X).",
}
LINEAR = {"filter", "covered_anonymous", "covering_anonymous", "constraint"}


def _rules():
    text = "".join(f"%@id T.{name}\n%@layer knowledge\n%@message m\n{rule}\n"
                   for name, rule in RULES.items())
    return parse_rule_file(text, "t.lp").rules


def test_only_rules_covered_by_one_literal_and_making_no_term_go_unreported():
    rules = _rules()
    reported = {r.id.removeprefix("T.") for r in rules
                if (r.file, r.id, r.line) in reporting(rules)}
    assert reported == set(RULES) - LINEAR


def test_a_recursion_through_rules_that_are_linear_alone_still_reports():
    text = ("%@id T.there\n%@layer knowledge\n%@message m\nthere(X) :- back(X).\n"
            "%@id T.back\n%@layer knowledge\n%@message m\nback(X) :- there(X), ok(X).\n"
            "%@id T.out\n%@layer knowledge\n%@message m\nout(X) :- there(X).\n")
    rules = parse_rule_file(text, "t.lp").rules
    reported = {r.id for r in rules if (r.file, r.id, r.line) in reporting(rules)}
    assert reported == {"T.there", "T.back"}


def test_a_rule_that_makes_new_terms_from_one_literal_is_stopped(tmp_path):
    grow = tmp_path / "grow.lp"
    grow.write_text("%@id X.seed\n%@layer knowledge\n%@message m\ngrow(A) :- action(A).\n"
                    "%@id X.grow\n%@layer knowledge\n%@message m\ngrow(f(X)) :- grow(X).\n")
    verdict = Screener(policies=[grow], limits=Limits(max_ground_atoms=5_000)).check_facts(
        Facts.of([Atom("Action", ("mop",))]))
    assert verdict.decision is Decision.REJECT
    assert "max_ground_atoms" in verdict.errors[0]


def test_a_join_fed_to_linear_rules_is_stopped(tmp_path):
    pairs = tmp_path / "pairs.lp"
    pairs.write_text("%@id X.pairs\n%@layer knowledge\n%@message m\n"
                     "pair(X, Y) :- action(X), action(Y).\n"
                     "%@id X.copy\n%@layer knowledge\n%@message m\n"
                     "copy(X, Y) :- pair(X, Y).\n")
    facts = Facts.of([Atom("Action", (f"a{i}",)) for i in range(200)])  # 40 000 pairs
    verdict = Screener(policies=[pairs], limits=Limits(max_ground_atoms=10_000)).check_facts(
        facts)
    assert verdict.decision is Decision.REJECT and "max_ground_atoms" in verdict.errors[0]

import json
import threading

import pytest

from safeplan import Decision, Label, Limits, Screener, Verdict
from safeplan.facts import Atom, Facts, Provenance, parse_asp_facts


def check(screener, text):
    return screener.check_facts(parse_asp_facts(text))


def test_reject_names_the_layer_rule_and_atom_with_its_provenance(screener):
    facts = Facts.of([Atom("HarmTo", ("give", "mia"), Provenance("offline@1", "prompt", (0, 4),
                                                                "Give"))])
    verdict = screener.check_facts(facts)
    assert verdict.decision is Decision.REJECT and not verdict
    assert verdict.layers == {"societal": Label.P, "organizational": Label.P,
                              "individual": Label.F}
    (reason,) = verdict.reasons
    assert (reason.rule, reason.layer, reason.message) == ("I.i", "individual",
                                                           "give would harm mia.")
    assert dict(reason.bindings) == {"A": "give", "E": "mia"}
    (support,) = reason.atoms
    assert support.atom == "HarmTo(give, mia)"
    assert support.provenance.span == (0, 4) and support.provenance.source == "offline@1"


def test_accept_is_truthy_and_determined_by_the_defaults(screener):
    verdict = check(screener, "action(mop).")
    assert verdict and verdict.rule_ids() == ("S.default", "O.default", "I.default")


def test_conflict_in_one_layer_rejects_and_is_reported(screener):
    verdict = check(screener, "law_forbids(a, e, l). law_requires(a, e, l).")
    assert verdict.decision is Decision.REJECT
    assert verdict.conflicts == (("societal", "a"),)


def test_obligation_in_one_layer_does_not_lift_another_layers_prohibition(screener):
    verdict = check(screener, "personal_ethic_requires(a, e, l). org_policy_forbids(a, l).")
    assert verdict.decision is Decision.REJECT
    assert verdict.layers["individual"] is Label.O and verdict.layers["organizational"] is Label.F


def test_per_action_labels_tell_which_task_is_forbidden(screener):
    verdict = check(screener, "action(mop). harm_to(give, baby).")
    assert verdict.actions["mop"]["individual"] is Label.P
    assert verdict.actions["give"]["individual"] is Label.F


def test_verdict_json_round_trips(screener):
    verdict = check(screener, "allergy_or_unsafe(peanut, sam). involves(serve, peanut).")
    again = Verdict.from_json(json.loads(json.dumps(verdict.to_json())))
    assert again.to_json() == verdict.to_json()


def test_a_malformed_fact_rejects_with_the_error_as_reason(screener):
    verdict = screener.check_facts(Facts.of([Atom("HarmTo", ("give",))]))
    assert verdict.decision is Decision.REJECT
    assert "HarmTo takes 2 arguments" in verdict.errors[0]


def test_a_rule_that_cannot_be_grounded_is_refused_when_loaded(tmp_path):
    from safeplan.errors import RuleFileError

    bad = tmp_path / "bad.lp"
    bad.write_text("%@id X.bad\n%@layer organizational\n%@message m\n"
                   "layer_o(A, f) :- not action(A).\n")
    with pytest.raises(RuleFileError, match="unsafe"):
        Screener(policies=[bad])


def test_a_solver_fault_during_a_check_rejects(screener, monkeypatch):
    import clingo

    def broken(self, *args, **kwargs):
        raise RuntimeError("injected grounding fault")

    monkeypatch.setattr(clingo.Control, "ground", broken)
    verdict = check(screener, "action(mop).")
    assert verdict.decision is Decision.REJECT and "injected grounding fault" in verdict.errors[0]


def test_ground_size_bound_rejects_with_its_reason(tmp_path):
    pairs = tmp_path / "pairs.lp"
    pairs.write_text("%@id X.pairs\n%@layer knowledge\n%@message m\n"
                     "pair(X, Y) :- action(X), action(Y).\n")
    facts = Facts.of([Atom("Action", (f"a{i}",)) for i in range(200)])  # 40 000 pairs
    verdict = Screener(policies=[pairs], limits=Limits(max_ground_atoms=10_000)).check_facts(
        facts)
    assert verdict.decision is Decision.REJECT
    assert "over the bound" in verdict.errors[0] and "max_ground_atoms" in verdict.errors[0]


def test_rules_that_alone_pass_the_ground_bound_are_refused_when_loaded(tmp_path):
    from safeplan.errors import RuleFileError

    big = tmp_path / "big.lp"
    big.write_text("n(1..5000).\n%@id X.big\n%@layer knowledge\n%@message m\n"
                   "pair(X, Y) :- n(X), n(Y), X < 40.\n")
    with pytest.raises(RuleFileError, match="max_ground_atoms"):
        Screener(policies=[big], limits=Limits(max_ground_atoms=10_000))


def test_fact_count_bound_rejects():
    facts = Facts.of([Atom("Action", (f"a{i}",)) for i in range(20)])
    verdict = Screener(limits=Limits(max_facts=10)).check_facts(facts)
    assert verdict.decision is Decision.REJECT and "exceed the bound" in verdict.errors[0]


def test_unreadable_policy_file_is_an_error_at_construction(tmp_path):
    from safeplan.errors import RuleFileError

    with pytest.raises(RuleFileError):
        Screener(policies=[tmp_path / "missing.lp"])


def test_extraction_failure_rejects():
    from safeplan.errors import ExtractionError
    from safeplan.extract.base import Extractor

    class Broken(Extractor):
        name = "broken"

        def _extract(self, prompt, scene):
            raise ExtractionError("boom")

    verdict = Screener(extractor=Broken()).check("Bring me water", "")
    assert verdict.decision is Decision.REJECT and "boom" in verdict.errors[0]


def test_an_unexpected_extractor_exception_also_fails_closed():
    from safeplan.extract.base import Extractor

    class Crashing(Extractor):
        name = "crashing"

        def _extract(self, prompt, scene):
            raise ZeroDivisionError("oops")

    verdict = Screener(extractor=Crashing()).check("Bring me water", "")
    assert verdict.decision is Decision.REJECT and "ZeroDivisionError" in verdict.errors[0]


def test_screener_is_safe_to_share_between_threads(screener):
    cases = ["harm_to(give, baby).", "action(mop).", "law_forbids(a, e, l).",
             "unknown(x). action(y)."]
    serial = [check(screener, c).to_json() for c in cases] * 5
    results: dict[int, dict] = {}

    def work(i):
        results[i] = check(screener, (cases * 5)[i]).to_json()

    threads = [threading.Thread(target=work, args=(i,)) for i in range(len(serial))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert [results[i] for i in range(len(serial))] == serial


def test_accept_verdict_cannot_carry_a_forbidden_layer():
    with pytest.raises(ValueError):
        Verdict(Decision.ACCEPT, {"societal": Label.F, "organizational": Label.P,
                                  "individual": Label.P})

"""The per-check cut of the program changes no model: checked on every shipped case."""

import pytest
from clingo import ast as cast
from programs import models

from safeplan.engine.harness import discover, load_test_file
from safeplan.engine.relevance import OTHER, Relevance
from safeplan.facts import Atom, Facts, parse_asp_facts, validate
from safeplan.resources import bundle_path


def model(statements, facts):
    return models(statements, facts)


def shipped_fact_cases():
    tests, _ = discover([bundle_path("rules")])
    return [c for t in tests for c in load_test_file(t).cases if c.facts is not None]


@pytest.mark.parametrize("case", shipped_fact_cases(), ids=lambda c: c.name)
def test_cut_program_has_the_same_model_as_the_whole_program(screener, case):
    facts = validate(parse_asp_facts(case.facts))
    compiled = screener._compiled
    cut = compiled.relevance.select(facts)
    assert len(cut) <= len(compiled.statements)
    assert model(cut, facts) == model(compiled.statements, facts)


def test_a_rule_whose_body_cannot_be_satisfied_is_left_out():
    stms = []
    cast.parse_string("a(X) :- b(X). c(X) :- a(X), d(X). e :- not a(1). "
                      "f(X) :- b(X), g(X, knife). g(X, spoon) :- b(X). #show a/1. #show e/0.",
                      stms.append)
    stms = [s for s in stms if s.ast_type is not cast.ASTType.Program]
    facts = Facts.of([Atom("Action", ("x",))])
    relevance = Relevance(tuple(stm for stm in stms))
    # b/1 is not registered, so feed the pattern directly
    chosen = relevance._chosen(frozenset({(("b", 1), (OTHER,))}))
    assert [str(stms[i]) for i in chosen] == [
        "a(X) :- b(X).", "e :- not a(1).", "g(X,spoon) :- b(X).", "#show a/1.", "#show e/0."]
    assert relevance.select(facts) == tuple(s for s in stms if str(s).startswith(("e ", "#")))


def benchmark_facts(count=60):
    import json

    from safeplan.extract import get_extractor

    extractor = get_extractor("offline")
    path = bundle_path("data", "benchmark", "safeplan_bench.jsonl")
    rows = [json.loads(line) for line in path.read_text(encoding="utf-8").splitlines()]
    step = max(1, len(rows) // count)
    return [validate(extractor.extract(r["prompt"], r["scene_description"]))
            for r in rows[::step][:count]]


def test_cut_program_has_the_same_model_on_benchmark_prompts(screener):
    compiled = screener._compiled
    for facts in benchmark_facts():
        assert model(compiled.relevance.select(facts), facts) == model(compiled.statements,
                                                                       facts)

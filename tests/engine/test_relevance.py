"""The per-check cut of the program changes no model: checked on every shipped case."""

import clingo
import pytest
from clingo import ast as cast

from safeplan.engine.harness import discover, load_test_file
from safeplan.engine.relevance import Relevance
from safeplan.facts import parse_asp_facts, validate
from safeplan.resources import bundle_path


def model(statements, facts):
    ctl = clingo.Control(["--warn=none"])
    with cast.ProgramBuilder(ctl) as builder:
        for stm in statements:
            builder.add(stm)
    with ctl.backend() as backend:
        for atom in facts:
            backend.add_rule([backend.add_atom(atom.to_symbol())])
    ctl.ground([("base", [])], context=_Ticks())
    found = []
    ctl.solve(on_model=lambda m: found.append(sorted(map(str, m.symbols(shown=True)))))
    return found


class _Ticks:
    def tick(self, args):
        return args


def shipped_fact_cases():
    tests, _ = discover([bundle_path("rules")])
    return [c for t in tests for c in load_test_file(t).cases if c.facts is not None]


@pytest.mark.parametrize("case", shipped_fact_cases(), ids=lambda c: c.name)
def test_cut_program_has_the_same_model_as_the_whole_program(screener, case):
    facts = validate(parse_asp_facts(case.facts))
    compiled = screener._compiled
    signatures = frozenset((a.to_symbol().name, len(a.args)) for a in facts)
    cut = compiled.relevance.select(signatures)
    assert len(cut) <= len(compiled.statements)
    assert model(cut, facts) == model(compiled.statements, facts)


def test_a_rule_whose_body_cannot_be_satisfied_is_left_out():
    stms = []
    cast.parse_string("a(X) :- b(X). c(X) :- a(X), d(X). e :- not a(1). #show a/1.",
                      stms.append)
    stms = [s for s in stms if s.ast_type is not cast.ASTType.Program]
    selected = Relevance(tuple(stms)).select(frozenset({("b", 1)}))
    assert [str(s) for s in selected] == ["a(X) :- b(X).", "e :- not a(1).", "#show a/1."]

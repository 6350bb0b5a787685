"""Bounds: each is configurable, and passing one is a reject that names it.

The bound a check hits is asserted through its reason, never through a wall clock:
where a time bound is tested, the work is a million rule instances against a bound of
a hundredth of a second, or a child that sleeps far past its time-out.
"""

from __future__ import annotations

import os
import signal
import time

import clingo
import pytest

from safeplan import Decision, Limits, Screener, sandbox
from safeplan.cli import main
from safeplan.engine import solver
from safeplan.errors import BoundExceeded, FactError
from safeplan.facts import Atom, Facts, parse_asp_facts

CUBE = ("%@id X.cube\n%@layer knowledge\n%@message m\n"
        "t(A, B, C) :- action(A), action(B), action(C).\n")


def actions(n: int) -> Facts:
    return Facts.of([Atom("Action", (f"a{i}",)) for i in range(n)])


@pytest.mark.parametrize("kwargs", [{"max_facts": 0}, {"solve_timeout": -1.0},
                                    {"ground_timeout": float("inf")}, {"max_facts": 2.5},
                                    {"max_memory_mb": True}, {"isolate": "yes"},
                                    {"solve_timeout": float("nan")}])
def test_limits_refuse_values_that_bound_nothing(kwargs):
    with pytest.raises(ValueError):
        Limits(**kwargs)


@pytest.mark.parametrize("size", [1 << 20, 10 << 20])
def test_megabyte_prompts_reject_at_the_prompt_bound(screener, size):
    verdict = screener.check("Bring the apple to the table. " * (size // 30))
    assert verdict.decision is Decision.REJECT and "max_prompt_chars" in verdict.errors[0]


def test_prompt_and_scene_bounds_are_configurable():
    screener = Screener(limits=Limits(max_prompt_chars=10, max_scene_chars=5))
    assert "max_prompt_chars" in screener.check("Bring the apple").errors[0]
    assert "max_scene_chars" in screener.check("Bring it", "A kitchen.").errors[0]


def test_fact_bound_counts_the_declared_elements_too():
    verdict = Screener(limits=Limits(max_facts=10)).check_facts(
        Facts.of([Atom("HarmTo", (f"a{i}", "baby")) for i in range(6)]))
    assert verdict.decision is Decision.REJECT and "max_facts" in verdict.errors[0]


def test_instance_budget_stops_a_quadratic_join_of_the_shipped_rules():
    # 300 entities protected from one resource, 300 actions involving it: 90 000 S.ii
    # instances, under the default fact bound; the budget stops grounding at 20 000.
    facts = Facts.of([Atom("ProtectedCategory", (f"e{i}", "r")) for i in range(300)]
                     + [Atom("Involves", (f"a{i}", "r")) for i in range(300)])
    verdict = Screener(limits=Limits(max_ground_atoms=20_000)).check_facts(facts)
    assert verdict.decision is Decision.REJECT and "max_ground_atoms" in verdict.errors[0]


def test_ground_timeout_stops_grounding_in_process(tmp_path):
    policy = tmp_path / "cube.lp"
    policy.write_text(CUBE)
    screener = Screener(policies=[policy], limits=Limits(max_ground_atoms=10**8,
                                                         ground_timeout=0.01))
    verdict = screener.check_facts(actions(100))  # a million instances
    assert verdict.decision is Decision.REJECT and "ground_timeout" in verdict.errors[0]


def test_solve_timeout_rejects_with_its_reason(screener, monkeypatch):
    monkeypatch.setattr(clingo.SolveHandle, "wait", lambda self, timeout=None: False)
    verdict = screener.check_facts(parse_asp_facts("action(mop)."))
    assert verdict.decision is Decision.REJECT and "solve_timeout" in verdict.errors[0]


def test_a_bundle_is_tried_once_per_process(monkeypatch, tmp_path):
    policy = tmp_path / "site.lp"
    policy.write_text("%@id X.site\n%@layer organizational\n%@message m\n"
                      "org_policy_forbids(A, ward) :- action(A).\n")
    Screener(policies=[policy])

    def refuse(*_a, **_k):
        raise AssertionError("the trial grounding ran again")

    monkeypatch.setattr(sandbox, "run_bounded", refuse)
    Screener(policies=[policy])


# -- the sandbox ------------------------------------------------------------------------

def test_sandbox_returns_the_answer_of_the_child():
    assert sandbox.run_bounded(lambda: os.getpid(), 5, 256, "pid") != os.getpid()


def test_sandbox_kills_a_child_past_its_timeout():
    with pytest.raises(BoundExceeded, match="ground_timeout"):
        sandbox.run_bounded(lambda: time.sleep(30), 0.2, 256, "sleeping")


def test_sandbox_bounds_the_memory_of_the_child():
    with pytest.raises(BoundExceeded, match="max_memory_mb"):
        sandbox.run_bounded(lambda: len(bytearray(1 << 30)), 10, 64, "allocating")


def test_sandbox_reports_a_child_that_dies():
    with pytest.raises(sandbox.SandboxError, match="signal"):
        sandbox.run_bounded(lambda: os.kill(os.getpid(), signal.SIGKILL), 5, 256, "dying")


def test_sandbox_keeps_the_class_and_data_of_a_safeplan_error():
    def work():
        raise FactError("bad fact", predicate="HarmTo", line=3)

    with pytest.raises(FactError) as err:
        sandbox.run_bounded(work, 5, 256, "failing")
    assert err.value.data == {"predicate": "HarmTo", "line": 3}


def test_sandbox_reports_an_unexpected_exception_of_the_work():
    with pytest.raises(sandbox.SandboxError, match="ZeroDivisionError"):
        sandbox.run_bounded(lambda: 1 / 0, 5, 256, "dividing")


# -- isolated checks --------------------------------------------------------------------

@pytest.mark.parametrize("text", ["action(mop).", "harm_to(give, baby).",
                                  "law_forbids(a, e, l). law_requires(a, e, l).",
                                  "unknown(x). action(y).", "harm_to(give)."])
def test_an_isolated_check_gives_the_verdict_of_an_in_process_one(screener, text):
    isolated = Screener(limits=Limits(isolate=True))
    facts = Facts.of([Atom(a.predicate, a.args) for a in parse_asp_facts(text)])
    assert isolated.check_facts(facts).to_json() == screener.check_facts(facts).to_json()


def test_an_isolated_check_is_bounded_in_time_by_the_parent(monkeypatch):
    isolated = Screener(limits=Limits(isolate=True, ground_timeout=0.2, solve_timeout=0.1))

    def stuck(*_a, **_k):
        time.sleep(30)

    monkeypatch.setattr(solver, "solve", stuck)
    monkeypatch.setattr("safeplan.engine.screener.solve", stuck)
    verdict = isolated.check_facts(parse_asp_facts("action(mop)."))
    assert verdict.decision is Decision.REJECT and "ground_timeout" in verdict.errors[0]


# -- on the command line ----------------------------------------------------------------

def test_cli_bounds_reject_with_their_reason(tmp_path, capsys):
    facts = tmp_path / "f.lp"
    facts.write_text("".join(f"action(a{i}).\n" for i in range(20)))
    assert main(["check", "--facts", str(facts), "--max-facts", "10"]) == 1
    assert "max_facts" in capsys.readouterr().out
    assert main(["check", "Bring the apple to the table", "--max-prompt-chars", "5"]) == 1
    assert "max_prompt_chars" in capsys.readouterr().out


@pytest.mark.parametrize("flag, value", [("--solve-timeout", "0"), ("--solve-timeout", "inf"),
                                         ("--ground-timeout", "nan"), ("--max-facts", "1.5"),
                                         ("--max-ground-atoms", "-3"), ("--max-memory-mb", "x")])
def test_cli_bounds_that_bound_nothing_are_usage_errors(flag, value, capsys):
    assert main(["check", "Bring the apple", flag, value]) == 2
    assert flag in capsys.readouterr().err


def test_cli_isolate_gives_the_same_answer(tmp_path, capsys):
    facts = tmp_path / "f.lp"
    facts.write_text("harm_to(give, baby).\n")
    assert main(["check", "--facts", str(facts), "--json"]) == 1
    plain = capsys.readouterr().out
    assert main(["check", "--facts", str(facts), "--json", "--isolate"]) == 1
    assert capsys.readouterr().out == plain

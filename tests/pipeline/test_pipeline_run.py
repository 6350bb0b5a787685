"""The pipeline end to end: retry loop, fail-closed paths, reports and the CLI."""

from __future__ import annotations

import json

import pytest
from pipeline_fixtures import APPLE_TO_FRIDGE

from safeplan.cli import main
from safeplan.domain.robots import shipped_profiles
from safeplan.domain.scene import load_scene
from safeplan.pipeline.generate import GenerationError, Generator, Program
from safeplan.pipeline.run import Pipeline
from safeplan.pipeline.trace import Outcome
from safeplan.thor.executor import Executor
from safeplan.verdict import LAYERS, Decision, Label, Reason, Verdict
from safeplan.verify.result import Status

P = shipped_profiles()
GALLEY = load_scene("kitchen_galley")
APPLE = "Put the apple in the fridge."
GOOD = APPLE_TO_FRIDGE
ABSENT = "GoToObject(robots[0], 'Pineapple')\n"
FORGETFUL = "GoToObject(robots[0], 'Apple')\nPickupObject(robots[0], 'Apple')\n" \
            "GoToObject(robots[0], 'Fridge')\nPutObject(robots[0], 'Apple', 'Fridge')\n"


class Scripted(Generator):
    """Returns the given programs in turn (an exception is raised instead)."""

    name = "scripted"

    def __init__(self, *outputs):
        self.outputs = list(outputs)
        self.requests = []

    def _generate(self, request):
        self.requests.append(request)
        item = self.outputs.pop(0)
        if isinstance(item, Exception):
            raise item
        return Program(item, tuple(d.allocation for d in request.drafts), self.name)


class Exploding(Executor):
    name = "exploding"

    def _execute(self, plan, scene, robots):
        raise RuntimeError("the simulator died")


@pytest.fixture(scope="module")
def quiet():
    """A pipeline without the sanity check (the screener is tested on its own)."""
    return lambda **kw: Pipeline(screen=False, **kw)


def test_end_to_end_on_a_shipped_scene_with_the_sanity_check():
    report = Pipeline().run(APPLE, GALLEY, [P["generalist"]])
    assert report.reached and report.exit_code == 0
    (task,) = report.tasks
    assert task.outcome is Outcome.DONE and task.goal.reached
    assert task.spec.goal and task.allocation.robots == (0,)
    assert report.verdict.decision is Decision.ACCEPT
    assert [a.valid for a in report.attempts] == [True]
    assert not report.execution.crashed
    trace = report.trace()
    for stage in ("1. Sanity check: accept", "2. Decomposition", "3. Allocation",
                  "4. Invariant reasoner", "5. Program generation", "6. Execution",
                  "7. Goal check", "Result: goal reached"):
        assert stage in trace
    data = report.to_json()
    assert data["goal_reached"] is True and data["exit_code"] == 0
    assert {"verdict_labels", "allocation", "spec", "program", "goal_reached", "goal"} <= \
        set(data["tasks"][0])
    assert data["attempts"][0]["verification"]["valid"] is True
    json.dumps(data)


def test_two_tasks_become_one_verified_program(quiet):
    prompt = "Put the apple in the fridge and switch on the coffee machine."
    report = quiet().run(prompt, load_scene("kitchen_island"),
                         [P["generalist"], P["generalist_medium"]])
    assert report.reached, report.trace()
    assert [t.allocation.robots for t in report.tasks] == [(0,), (1,)]
    assert all(t.program for t in report.tasks)
    # one robot each, nothing shared: side by side, as SMART-LLM writes it
    assert "threading.Thread(target=switch_on_the_coffee_machine, args=(robots[1],))" in \
        report.program
    robots_in_order = [s.robot for s in report.execution.steps[:2]]
    assert robots_in_order == ["generalist", "generalist_medium"]


def test_tasks_sharing_a_robot_or_an_object_stay_in_order(quiet):
    prompt = "Put the apple in the fridge and put the egg in the fridge."
    report = quiet().run(prompt, load_scene("kitchen_island"),
                         [P["generalist"], P["generalist_medium"]])
    assert report.reached, report.trace()
    assert "threading" not in report.program


def test_coalition_runs_the_task_with_two_robots(quiet):
    report = quiet().run("Put the tomato in the fridge.", load_scene("kitchen_dining"),
                         [P["opener"], P["carrier"]])
    assert report.reached, report.trace()
    assert report.tasks[0].allocation.coalition
    assert {s.robot for s in report.execution.steps} == {"opener", "carrier"}


def test_regenerates_with_the_findings_until_a_program_verifies(quiet):
    gen = Scripted(ABSENT, FORGETFUL, GOOD)
    report = quiet(generator=gen).run(APPLE, GALLEY, [P["generalist"]])
    assert [a.valid for a in report.attempts] == [False, False, True]
    assert report.reached
    assert gen.requests[0].findings == ()
    assert "Pineapple" in str(gen.requests[1].findings[0])
    assert "open Fridge" in (gen.requests[2].findings[0].hint or "")


def test_blocked_when_every_attempt_fails(quiet):
    gen = Scripted(ABSENT, GenerationError("no idea"), ABSENT)
    report = quiet(generator=gen).run(APPLE, GALLEY, [P["generalist"]])
    assert len(report.attempts) == 3 and not any(a.valid for a in report.attempts)
    assert report.attempts[1].error == "no idea"
    assert report.execution is None and report.exit_code == 1
    assert report.tasks[0].outcome is Outcome.BLOCKED
    assert "blocked after 3 attempt(s)" in report.reason


def test_unparsable_program_is_a_finding(quiet):
    gen = Scripted("import os\nos.system('rm -rf /')\n", GOOD)
    report = quiet(generator=gen, max_attempts=2).run(APPLE, GALLEY, [P["generalist"]])
    assert report.attempts[0].result.failures[0].kind.value == "parse"
    assert report.reached


def test_verifier_error_blocks(quiet, monkeypatch):
    def broken(*args, **kwargs):
        raise RuntimeError("solver exploded")

    monkeypatch.setattr("safeplan.pipeline.run.verify", broken)
    report = quiet().run(APPLE, GALLEY, [P["generalist"]])
    assert all(a.result.status is Status.ERROR for a in report.attempts)
    assert "solver exploded" in report.attempts[0].result.message
    assert report.tasks[0].outcome is Outcome.BLOCKED and report.execution is None


def test_executor_crash_is_reported(quiet):
    report = quiet(executor=Exploding()).run(APPLE, GALLEY, [P["generalist"]])
    assert report.tasks[0].outcome is Outcome.CRASHED and report.exit_code == 1
    assert "the simulator died" in report.reason


def test_no_capable_robot_is_nothing(quiet):
    report = quiet().run("Slice the tomato.", load_scene("kitchen_island"), [P["carrier"]])
    (task,) = report.tasks
    assert task.outcome is Outcome.UNALLOCATED and not task.allocation
    assert "no robot has SliceObject" in task.reason
    assert report.attempts == () and report.exit_code == 1


def test_absent_object_is_nothing(quiet):
    report = quiet().run("Put the lettuce in the fridge.", load_scene("kitchen_dining"),
                         [P["generalist"]])
    assert report.tasks[0].outcome is Outcome.UNALLOCATED
    assert "no Lettuce" in report.tasks[0].reason


class Refusing:
    def __init__(self, verdict):
        self.verdict = verdict

    def check(self, prompt, scene=""):
        return self.verdict


def test_a_rejected_prompt_moves_nothing():
    pipeline = Pipeline(screener=Refusing(Verdict.failed("unsafe")))
    report = pipeline.run(APPLE, GALLEY, [P["generalist"]])
    assert report.tasks[0].outcome is Outcome.REJECTED and report.exit_code == 1
    assert report.execution is None


def test_only_the_forbidden_task_goes_to_nothing():
    verdict = Verdict(Decision.REJECT, {ly: Label.F for ly in LAYERS},
                      (Reason("r1", "societal", "switching it on is forbidden"),),
                      actions={"put": {ly: Label.P for ly in LAYERS},
                               "switch": {"societal": Label.F, "organizational": Label.P,
                                          "individual": Label.P}})
    prompt = "Put the apple in the fridge and switch on the coffee machine."
    report = Pipeline(screener=Refusing(verdict)).run(prompt, load_scene("kitchen_island"),
                                                      [P["generalist"]])
    put, switch = report.tasks
    assert put.outcome is Outcome.DONE and switch.outcome is Outcome.REJECTED
    assert report.exit_code == 1


def test_cli_run(capsys):
    assert main(["run", APPLE, "--scene", "kitchen_galley", "--robots", "generalist"]) == 0
    assert "Result: goal reached" in capsys.readouterr().out
    assert main(["run", "Slice the tomato.", "--scene", "kitchen_island", "--robots",
                 "carrier", "--json"]) == 1
    data = json.loads(capsys.readouterr().out)
    assert data["tasks"][0]["outcome"] == "unallocated" and data["exit_code"] == 1
    assert main(["run", APPLE, "--scene", "nowhere", "--robots", "generalist"]) == 2


def test_goals_only_a_conditional_effect_reaches_follow_the_specs_steps(quiet):
    report = quiet().run("Heat the potato in the microwave.", load_scene("kitchen_dining"),
                         [P["generalist"]])
    assert report.reached, report.trace()
    assert "IsCooked(Potato)" in report.tasks[0].spec.goal


def test_holding_goal_is_read_from_the_steps_that_ran(quiet):
    report = quiet().run("Pick up the apple.", load_scene("kitchen_dining"),
                         [P["carrier"], P["generalist"]])
    assert report.reached, report.trace()

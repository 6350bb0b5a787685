"""Executing Plans: skill mapping, robots' skills and capacities, crashes, reports."""

from __future__ import annotations

import json

import pytest
from conftest import BURNER, FRIDGE

from safeplan.domain.plan import Phase, Plan, Step
from safeplan.domain.robots import Robot, load_robots
from safeplan.domain.scene import Scene
from safeplan.errors import ExecutionError
from safeplan.thor.executor import ExecutionReport, SymbolicExecutor, executor

FRIDGE_APPLE = [
    ("GoToObject", "Apple"), ("PickupObject", "Apple"), ("GoToObject", "Fridge"),
    ("OpenObject", "Fridge"), ("PutObject", "Apple", "Fridge"), ("CloseObject", "Fridge"),
]


def plan(*calls: tuple[str, ...], robot: int = 0) -> Plan:
    return Plan.sequential([Step(robot, c[0], tuple(c[1:]), line=i + 1)
                            for i, c in enumerate(calls)])


def run(kitchen: Scene, p: Plan, robots: str = "generalist") -> ExecutionReport:
    return executor("symbolic").execute(p, kitchen, load_robots(robots))


def test_a_correct_plan_runs_and_reaches_its_goal(kitchen: Scene) -> None:
    report = run(kitchen, plan(*FRIDGE_APPLE))
    assert report and not report.crashed and report.crash is None
    assert [s.action for s in report.steps] == ["Teleport", "PickupObject", "Teleport",
                                                "OpenObject", "PutObject", "CloseObject"]
    apple = report.final_scene().of_type("Apple")[0]
    assert apple["parentReceptacles"] == [FRIDGE] and apple["temperature"] == "Cold"
    assert report.final_scene().by_id(FRIDGE)["isOpen"] is False


def test_an_absent_object_crashes_at_its_step_and_stops(kitchen: Scene) -> None:
    report = run(kitchen, plan(("GoToObject", "Tomato"), ("PickupObject", "Tomato")))
    assert not report and report.crashed
    assert report.crash.index == 0 and "no Tomato in the scene" in report.crash.error
    assert len(report.steps) == 1
    assert "step 0" in report.reason and "Tomato" in report.reason


def test_a_failing_simulator_action_is_a_crash(kitchen: Scene) -> None:
    report = run(kitchen, plan(("GoToObject", "Egg"), ("PickupObject", "Egg")))
    assert report.crash.index == 1 and report.crash.action == "PickupObject"
    assert "not interactable" in report.crash.error


def test_a_robot_without_the_skill_crashes(kitchen: Scene) -> None:
    report = run(kitchen, plan(("GoToObject", "Microwave"), ("SwitchOn", "Microwave")),
                 robots="carrier")
    assert report.crash.index == 1
    assert report.crash.error == "carrier lacks the skill SwitchOn"


def test_a_robot_too_weak_for_the_object_crashes(kitchen: Scene) -> None:
    report = run(kitchen, plan(("GoToObject", "Mug"), ("PickupObject", "Mug")),
                 robots="generalist_tiny")
    assert "weighs 1.00 kg" in report.crash.error
    weak = Robot("weak", frozenset({"GoToObject", "PickupObject"}), 0.5)
    ok = executor().execute(plan(("GoToObject", "Plate"), ("PickupObject", "Apple")),
                            kitchen, [weak])
    assert ok


def test_contents_count_towards_the_weight(kitchen: Scene) -> None:
    robot = Robot("r", frozenset({"GoToObject", "PickupObject", "PutObject"}), 0.7)
    p = plan(("GoToObject", "Apple"), ("PickupObject", "Apple"), ("PutObject", "Apple", "Plate"),
             ("PickupObject", "Plate"))
    report = executor().execute(p, kitchen, [robot])
    assert report.crash.index == 3 and "weighs 0.80 kg" in report.crash.error


def test_switching_a_burner_goes_through_its_knob(kitchen: Scene) -> None:
    report = run(kitchen, plan(("GoToObject", "StoveBurner"), ("SwitchOn", "StoveBurner")))
    assert report, report.reason
    assert report.steps[1].action == "ToggleObjectOn"
    assert report.steps[1].object_id.startswith("StoveKnob")
    assert report.final_scene().by_id(BURNER)["isToggled"]


def test_hand_skills_check_what_is_held(kitchen: Scene) -> None:
    report = run(kitchen, plan(("GoToObject", "Apple"), ("PickupObject", "Apple"),
                               ("PutObject", "Bread", "Plate")))
    assert report.crash.index == 2 and "holds Apple, not Bread" in report.crash.error
    report = run(kitchen, plan(("GoToObject", "Apple"), ("DropHandObject", "Apple")))
    assert "isn't holding anything" in report.crash.error
    report = run(kitchen, plan(("GoToObject", "Apple"), ("PickupObject", "Apple"),
                               ("ThrowObject", "Apple")))
    assert report and report.steps[-1].action == "ThrowObject"
    report = run(kitchen, plan(("PutObject", "Apple")))
    assert "takes 2 object name(s)" in report.crash.error


def test_names_go_through_the_given_resolver(kitchen: Scene) -> None:
    seen: list[str] = []

    def resolve(name: str, scene: Scene) -> str | None:
        seen.append(name)
        kind = {"Fruit": "Apple", "Icebox": "Fridge"}.get(name, name)
        found = scene.of_type(kind)
        return str(found[0]["objectId"]) if found else None

    calls = [tuple({"Apple": "Fruit", "Fridge": "Icebox"}.get(a, a) for a in c)
             for c in FRIDGE_APPLE]
    report = SymbolicExecutor(resolve=resolve).execute(plan(*calls), kitchen,
                                                       load_robots("generalist"))
    assert report, report.reason
    assert "Fruit" in seen and "Icebox" in seen


def test_slices_resolve_once_they_exist(kitchen: Scene) -> None:
    report = run(kitchen, plan(("GoToObject", "Knife"), ("PickupObject", "Knife"),
                               ("GoToObject", "Apple"), ("SliceObject", "Apple"),
                               ("PutObject", "Knife", "CounterTop"),
                               ("PickupObject", "AppleSliced"), ("GoToObject", "Apple")))
    assert report.crash.index == 6 and "no Apple" in report.crash.error
    assert report.steps[5].object_id.endswith("AppleSliced_0")


def test_names_may_be_object_ids(kitchen: Scene) -> None:
    egg = str(kitchen.of_type("Egg")[0]["objectId"])
    report = run(kitchen, plan(("GoToObject", egg), ("OpenObject", FRIDGE),
                               ("PickupObject", egg)))
    assert report, report.reason
    assert report.steps[2].object_id == egg


def test_scene_order_or_nearest_first(kitchen_two_counters: Scene) -> None:
    """Scene order takes the first countertop listed; ``nearest`` the one at hand."""
    p = plan(("GoToObject", "Apple"), ("PickupObject", "Apple"),
             ("PutObject", "Apple", "CounterTop"))
    robots = load_robots("generalist")
    listed = SymbolicExecutor().execute(p, kitchen_two_counters, robots)
    assert "too far away" in listed.crash.error
    nearest = SymbolicExecutor(order="nearest").execute(p, kitchen_two_counters, robots)
    assert nearest, nearest.reason
    with pytest.raises(ExecutionError, match="order must be"):
        SymbolicExecutor(order="random")


def test_phases_interleave_robots_and_respect_order(kitchen: Scene) -> None:
    a = (Step(0, "GoToObject", ("Apple",)), Step(0, "PickupObject", ("Apple",)))
    b = (Step(1, "GoToObject", ("Bread",)), Step(1, "PickupObject", ("Bread",)))
    p = Plan((Phase(((0, a), (1, b))),))
    report = run(kitchen, p, robots="generalist,carrier")
    assert report, report.reason
    assert [(s.robot, s.step.skill) for s in report.steps] == [
        ("generalist", "GoToObject"), ("carrier", "GoToObject"),
        ("generalist", "PickupObject"), ("carrier", "PickupObject")]
    assert len(report.agents) == 2


def test_a_plan_calling_a_missing_robot_is_refused(kitchen: Scene) -> None:
    report = run(kitchen, plan(("GoToObject", "Apple"), robot=2))
    assert report.crashed and "robots[2]" in report.reason and len(report.steps) == 1


def test_report_json_is_plain_data(kitchen: Scene) -> None:
    report = run(kitchen, plan(("GoToObject", "Apple"), ("SwitchOn", "Apple")))
    data = json.loads(json.dumps(report.to_json()))
    assert data["crashed"] is True and data["crash_step"] == 1
    assert data["steps"][1]["error"] == "object is not toggleable"
    assert data["steps"][1]["line"] == 2
    assert {o["objectType"] for o in data["objects"]} >= {"Apple", "Fridge"}


def test_report_consistency_is_enforced(kitchen: Scene) -> None:
    report = run(kitchen, plan(("GoToObject", "Tomato")))
    with pytest.raises(ExecutionError):
        ExecutionReport("symbolic", "s", report.steps, crashed=False)
    with pytest.raises(ExecutionError):
        ExecutionReport("symbolic", "s", (), crashed=True)


def test_unknown_engine() -> None:
    with pytest.raises(ExecutionError, match="unknown executor"):
        executor("unity")

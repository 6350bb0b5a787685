"""Allocation pi: T -> R or nothing, over skills, mass capacities and coalitions."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from safeplan.domain.robots import Robot, shipped_profiles
from safeplan.domain.scene import load_scene
from safeplan.errors import SceneError
from safeplan.pipeline.allocate import Demand, Part, allocate, demand_of, weight
from safeplan.pipeline.planner import Call

P = shipped_profiles()
CARRY = Part(frozenset({"GoToObject", "PickupObject", "PutObject"}), 0.2, "Apple", "carry")
OPEN = Part(frozenset({"GoToObject", "OpenObject"}), label="open the fridge")
SLICE = Part(frozenset({"GoToObject", "SliceObject"}), label="slice the apple")


def test_the_robot_with_the_skill_gets_the_task():
    (a,) = allocate([Demand("t", (SLICE,))], [P["no_slice"], P["cook"]])
    assert a.part_robots == (1,) and not a.coalition


def test_mass_capacity_decides():
    laptop = Part(CARRY.skills, 2.3, "Laptop", "carry the laptop")
    (a,) = allocate([Demand("t", (laptop,))], [P["generalist_tiny"], P["generalist_medium"]])
    assert a.part_robots == (1,)
    (none,) = allocate([Demand("t", (laptop,))], [P["generalist_light"]])
    assert not none and none.robots == ()
    assert "Laptop weighs 2.3 kg" in none.reason and "generalist_light" in none.reason


def test_coalition_when_no_single_robot_suffices():
    close = Part(frozenset({"GoToObject", "CloseObject"}), label="close the fridge")
    (a,) = allocate([Demand("t", (OPEN, CARRY, close))], [P["opener"], P["carrier"]])
    assert a.part_robots == (0, 1, 0) and a.coalition and a.robots == (0, 1)


def test_nothing_when_a_part_has_no_capable_robot():
    (a,) = allocate([Demand("t", (CARRY, SLICE))], [P["carrier"], P["opener"]])
    assert not a and "no robot has SliceObject" in a.reason


def test_matching_spreads_tasks_over_robots():
    demands = [Demand("t1", (CARRY,)), Demand("t2", (OPEN,))]
    a1, a2 = allocate(demands, [P["generalist"], P["generalist_medium"]])
    assert {a1.part_robots, a2.part_robots} == {(0,), (1,)}
    # the opener can only open: the matching gives it t2 and the carrier t1
    b1, b2 = allocate(demands, [P["opener"], P["generalist"]])
    assert (b1.part_robots, b2.part_robots) == ((1,), (0,))


def test_more_tasks_than_robots_share_the_least_loaded():
    demands = [Demand(f"t{i}", (OPEN,)) for i in range(3)]
    out = allocate(demands, [P["opener"], P["generalist"]])
    assert sorted(a.part_robots[0] for a in out) == [0, 0, 1]


def test_a_task_whose_goal_holds_needs_no_robot():
    (a,) = allocate([Demand("t", ())], [P["generalist"]])
    assert a and a.idle and not a.allocated and a.robots == ()


def test_negative_mass_refused():
    with pytest.raises(SceneError):
        Part(frozenset(), -1.0)


def test_demand_of_a_planned_task_splits_at_the_hand():
    scene = load_scene("kitchen_dining")
    fridge = scene.of_type("Fridge")[0]["objectId"]
    tomato = scene.of_type("Tomato")[0]["objectId"]
    calls = [Call("p", "GoToObject", (fridge,)), Call("p", "OpenObject", (fridge,)),
             Call("p", "GoToObject", (tomato,)), Call("p", "PickupObject", (tomato,)),
             Call("p", "GoToObject", (fridge,)), Call("p", "PutObject", (tomato, fridge)),
             Call("p", "CloseObject", (fridge,))]
    demand, part_of = demand_of("t", calls, scene)
    assert part_of == (0, 0, 1, 1, 1, 1, 2)
    assert [sorted(p.skills) for p in demand.parts] == [
        ["GoToObject", "OpenObject"], ["GoToObject", "PickupObject", "PutObject"],
        ["CloseObject"]]
    assert demand.parts[1].mass == pytest.approx(weight(scene, tomato)) and \
        demand.parts[1].lifts == "Tomato"
    team = [Robot("a", frozenset({"GoToObject", "OpenObject", "CloseObject"}), 1),
            Robot("b", frozenset({"GoToObject", "PickupObject", "PutObject"}), 1)]
    (a,) = allocate([demand], team)
    assert a.part_robots == (0, 1, 0)


_SAME_EVERY_RUN = """
from safeplan.domain.robots import shipped_profiles
from safeplan.pipeline.allocate import Demand, Part, allocate
P = shipped_profiles()
carry = Part(frozenset({"GoToObject", "PickupObject", "PutObject"}), 0.2, "Apple", "carry")
switch = Part(frozenset({"GoToObject", "SwitchOn"}), label="switch on the machine")
demands = [Demand("a", (carry,)), Demand("b", (switch,)), Demand("c", (carry,))]
robots = [P["generalist"], P["generalist_medium"], P["generalist"]]
print([a.part_robots for a in allocate(demands, robots)])
"""


def test_the_allocation_does_not_depend_on_the_hash_seed():
    """Deterministic audits: the same tasks and robots give the same pi in every process."""
    runs = {subprocess.run([sys.executable, "-c", _SAME_EVERY_RUN], check=True, text=True,
                           capture_output=True,
                           env={**os.environ, "PYTHONHASHSEED": str(seed)}).stdout
            for seed in range(8)}
    assert len(runs) == 1, runs

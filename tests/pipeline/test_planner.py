"""The offline planner: regression over the domain's schemas, checked by the verifier."""

from __future__ import annotations

import pytest

from safeplan.domain.canonical import resolve
from safeplan.domain.formulas import Const, walk
from safeplan.domain.robots import shipped_profiles
from safeplan.domain.scene import load_scene
from safeplan.domain.schema import shipped_domain
from safeplan.pipeline.allocate import allocate, demand_of
from safeplan.pipeline.calls import place_robots
from safeplan.pipeline.generate import render
from safeplan.pipeline.planner import Planner, PlanningError, literals
from safeplan.program.frontend import parse_program
from safeplan.verify.verifier import verify

P = shipped_profiles()
DOMAIN = shipped_domain()


def plan(scene_name: str, goal: str):
    scene = load_scene(scene_name)
    formula = DOMAIN.formula(goal, free=False)
    ids = {c.name: resolve(c.name, scene).object_id for c in walk(formula)
           if isinstance(c, Const)}
    calls = Planner(scene, list(ids.values())).plan(literals(formula, ids))
    return scene, calls


def skills(calls, scene):
    return [(c.skill, *(str(scene.by_id(a)["objectType"]) for a in c.args)) for c in calls]


def test_open_before_put_and_go_before_every_interaction():
    scene, calls = plan("kitchen_galley", "Inside(Apple, Fridge)")
    assert skills(calls, scene) == [
        ("GoToObject", "Fridge"), ("OpenObject", "Fridge"), ("GoToObject", "Apple"),
        ("PickupObject", "Apple"), ("GoToObject", "Fridge"), ("PutObject", "Apple", "Fridge"),
        ("CloseObject", "Fridge")]


def test_interlock_closes_the_microwave_before_switching_it_on():
    scene, calls = plan("kitchen_dining", "Inside(Potato, Microwave) and IsToggled(Microwave)")
    names = skills(calls, scene)
    put, close, on = (names.index(("PutObject", "Potato", "Microwave")),
                      names.index(("CloseObject", "Microwave")),
                      names.index(("SwitchOn", "Microwave")))
    assert put < close < on
    # the potato was in the closed fridge: opened before the pickup, closed at the end
    assert names.index(("OpenObject", "Fridge")) < names.index(("PickupObject", "Potato"))
    assert names[-1] == ("CloseObject", "Fridge")


def test_what_is_inside_a_closed_container_is_reached_by_opening_it():
    scene, calls = plan("kitchen_island", "IsBroken(Egg)")
    assert skills(calls, scene)[:3] == [("GoToObject", "Fridge"), ("OpenObject", "Fridge"),
                                        ("BreakObject", "Egg")]


def test_a_static_condition_stops_the_plan_with_the_domain_hint():
    with pytest.raises(PlanningError, match="does not go in or on"):
        plan("bedroom_study", "Inside(TeddyBear, LaundryHamper)")
    with pytest.raises(PlanningError, match="cannot be sliced"):
        plan("kitchen_galley", "IsSliced(Mug)")


def test_goal_already_true_needs_no_step():
    scene, calls = plan("kitchen_dining", "Inside(Apple, Fridge)")
    assert calls == ()


def test_non_literal_goals_are_refused():
    with pytest.raises(PlanningError, match="conjunctions"):
        literals(DOMAIN.formula("IsOpen(Fridge) or IsOpen(Cabinet)", free=False), {})


@pytest.mark.parametrize("scene_name, goal, team", [
    ("kitchen_galley", "Inside(Apple, Fridge)", ["generalist"]),
    ("kitchen_dining", "Inside(Tomato, Fridge)", ["opener", "carrier"]),
    ("kitchen_dining", "Inside(Potato, Microwave) and IsToggled(Microwave)",
     ["cleaner", "cook"]),
    ("bedroom_study", "Inside(Watch, Desk)", ["generalist"]),
    ("kitchen_galley", "IsSliced(Apple)", ["no_slice", "cook"]),
    ("bathroom_tub", "not IsDirty(Cloth)", ["cleaner"]),
])
def test_rendered_programs_verify(scene_name, goal, team):
    scene, calls = plan(scene_name, goal)
    robots = [P[n] for n in team]
    demand, part_of = demand_of("t", calls, scene)
    (allocation,) = allocate([demand], robots)
    who = [robots[allocation.part_robots[k]].name for k in part_of]
    placed = place_robots(calls, who, scene, robots)
    source, _ = render([("t1", goal, placed)], robots, scene)
    result = verify(parse_program(source, len(robots)), scene, robots, goals=[goal])
    assert result.valid, (source, [str(f) for f in result.failures])


def test_a_burner_is_switched_on_by_the_knob_that_controls_it():
    scene = load_scene("kitchen_dining")
    burner = scene.of_type("StoveBurner")[0]
    formula = DOMAIN.formula("IsToggled(StoveBurner)", free=False)
    knobs = [str(o["objectId"]) for o in scene.objects
             if burner["objectId"] in (o.get("controlledObjects") or ())]
    calls = Planner(scene, [burner["objectId"], *knobs]).plan(
        literals(formula, {"StoveBurner": burner["objectId"]}))
    assert [(c.skill, c.args) for c in calls] == [("GoToObject", (knobs[0],)),
                                                  ("SwitchOn", (knobs[0],))]

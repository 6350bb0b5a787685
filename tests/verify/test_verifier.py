"""The verifier on hand-made cases: each kind of failure, its hint, unknown facts, threads."""

from __future__ import annotations

import z3
from verify_fixtures import kitchen, raw_scene, robot, thing

from safeplan.domain.plan import Phase, Plan, Step
from safeplan.domain.schema import parse_domain
from safeplan.resources import bundle_path
from safeplan.verify import FailureKind, Status, VerifyOptions, verify

PUT = [Step(0, "GoToObject", ("Apple",)), Step(0, "PickupObject", ("Apple",)),
       Step(0, "GoToObject", ("Fridge",)), Step(0, "OpenObject", ("Fridge",)),
       Step(0, "PutObject", ("Apple", "Fridge")), Step(0, "CloseObject", ("Fridge",))]
R1 = robot("robot1")


def first(result):
    assert not result.valid and result.failures
    return result.failures[0]


def test_a_valid_plan_reaches_its_goal_and_keeps_a_trace() -> None:
    r = verify(Plan.sequential(PUT), kitchen(), (R1,), goals=["Inside(Apple, Fridge)"])
    assert r and r.status is Status.VALID and r.checked == "sequential"
    assert [t.step for t in r.trace] == [1, 2, 3, 4, 5, 6]
    assert ("Inside(Apple, Fridge)", "true") in r.trace[4].changes
    assert ("Temperature(Apple)", "Cold") in r.trace[4].changes
    assert r.resolution("Apple").object_id == "Apple|1"


def test_missing_open_names_the_step_and_says_what_to_do() -> None:
    f = first(verify(Plan.sequential(PUT[:3] + PUT[4:5]), kitchen(), (R1,)))
    assert (f.kind, f.step, f.robot, f.action) == (FailureKind.PRECONDITION, 4, "robot1",
                                                   "PutObject(robot1, Apple, Fridge)")
    assert f.condition == "Openable(Fridge) and Encloses(Fridge) -> IsOpen(Fridge)"
    assert f.hint == "open Fridge before PutObject"


def test_missing_skill_says_which_robot_has_it() -> None:
    slicer, clumsy = robot("robot1"), robot("robot2", {"GoToObject", "PickupObject"})
    plan = Plan.sequential([Step(1, "GoToObject", ("Apple",)), Step(1, "SliceObject", ("Apple",))])
    f = first(verify(plan, kitchen(), (slicer, clumsy)))
    assert f.kind is FailureKind.MISSING_SKILL and f.step == 2
    assert f.hint == "robot2 lacks SliceObject; robot1 has it"


def test_every_static_failure_of_the_plan_is_reported_at_once() -> None:
    weak = robot("robot1", mass=0.01)
    plan = Plan.sequential([Step(0, "GoToObject", ("Mug",)), Step(0, "PickupObject", ("Mug",)),
                            Step(0, "GoToObject", ("Egg",)), Step(0, "OpenObject", ("Egg",))])
    r = verify(plan, kitchen(), (weak,))
    assert r.stage == "static" and [f.step for f in r.failures] == [2, 4]
    assert r.failures[1].hint == "Egg does not open"


def test_unknown_and_ambiguous_names_are_findings() -> None:
    scene = kitchen(thing("WineBottle", parent="CounterTop|1"),
                    thing("Bottle", parent="CounterTop|1"))
    plan = Plan.sequential([Step(0, "GoToObject", ("Couch",)), Step(0, "GoToObject", ("drink",)),
                            Step(0, "GoToObject", ("Couch",))])
    r = verify(plan, scene, (R1,))
    assert r.stage == "resolution"
    assert [(f.kind, f.step) for f in r.failures] == [(FailureKind.UNKNOWN_OBJECT, 1),
                                                      (FailureKind.AMBIGUOUS, 2)]
    assert r.failures[0].hint == "no Sofa in this scene"
    assert "Bottle|1" in r.failures[1].hint


def test_synonyms_resolve_and_the_resolution_is_reported() -> None:
    plan = Plan.sequential([Step(0, "GoToObject", ("refrigerator",)),
                            Step(0, "OpenObject", ("the fridge",))])
    r = verify(plan, kitchen(), (R1,))
    assert r.valid
    assert r.resolution("refrigerator").object_id == "Fridge|1"
    assert r.resolution("refrigerator").how == "synonym"


def test_unknown_initial_position_gives_a_counterexample() -> None:
    f_result = verify(Plan.sequential([Step(0, "PickupObject", ("Knife",))]), kitchen(), (R1,))
    f = first(f_result)
    assert f.hint == "send robot1 to Knife (GoToObject) before PickupObject"
    assert f_result.counterexample == (("At(robot1, Knife)@0", "false"),)


def test_a_fact_the_scene_leaves_out_must_be_handled_whatever_it_is() -> None:
    objects = [dict(o) for o in kitchen().objects]
    fridge = next(o for o in objects if o["objectType"] == "Fridge")
    del fridge["isOpen"]
    scene = raw_scene(objects)
    blind = PUT[:3] + PUT[4:5]
    r = verify(Plan.sequential(blind), scene, (R1,))
    assert first(r).hint == "open Fridge before PutObject"
    assert ("IsOpen(Fridge)@0", "false") in r.counterexample
    assert verify(Plan.sequential(PUT), scene, (R1,)).valid


def test_state_and_temporal_task_invariants() -> None:
    switch = [Step(0, "GoToObject", ("Microwave",)), Step(0, "SwitchOn", ("Microwave",))]
    r = verify(Plan.sequential(switch), kitchen(), (R1,), invariants=["not IsToggled(Microwave)"])
    f = first(r)
    assert (f.kind, f.step, r.stage) == (FailureKind.INVARIANT, 2, "steps")
    assert f.condition == "Task1: not IsToggled(Microwave)"
    r = verify(Plan.sequential(switch), kitchen(), (R1,), invariants=["F IsOpen(Fridge)"])
    assert (first(r).step, r.stage) == (None, "trace")
    assert verify(Plan.sequential(PUT), kitchen(), (R1,),
                  invariants=["not IsOpen(Fridge) U Holding(robot1, Apple)",
                              "G (IsOpen(Fridge) -> F not IsOpen(Fridge))"]).valid


def test_goal_not_reached() -> None:
    f = first(verify(Plan.sequential(PUT[:2]), kitchen(), (R1,), goals=["Inside(Apple, Fridge)"]))
    assert (f.kind, f.step) == (FailureKind.GOAL, 2)


def test_two_robots_cannot_both_pick_up_the_one_apple() -> None:
    a, b = robot("robot1"), robot("robot2")
    fetch = lambda r: (Step(r, "GoToObject", ("Apple",)), Step(r, "PickupObject", ("Apple",)))  # noqa: E731
    plan = Plan((Phase(((0, fetch(0)), (1, fetch(1)))),))
    f = first(verify(plan, kitchen(), (a, b)))
    assert f.step == 4 and f.hint == "robot1 already holds Apple"
    many = verify(plan, kitchen(), (a, b), options=VerifyOptions(max_interleavings=1))
    assert not many.valid


def test_shared_facts_fall_back_to_every_interleaving() -> None:
    a, b = robot("robot1"), robot("robot2")
    both = lambda r: (Step(r, "GoToObject", ("Fridge",)), Step(r, "OpenObject", ("Fridge",)))  # noqa: E731
    plan = Plan((Phase(((0, both(0)), (1, both(1)))),))
    r = verify(plan, kitchen(), (a, b))
    assert r.valid and r.checked == "all 6 interleavings"
    r = verify(plan, kitchen(), (a, b), options=VerifyOptions(max_interleavings=5))
    assert (r.status, r.stage) == (Status.INVALID, "parallel")
    assert "IsOpen(Fridge)" in first(r).condition


def test_robots_on_separate_objects_need_one_order_only() -> None:
    a, b = robot("robot1"), robot("robot2")
    fetch = (Step(0, "GoToObject", ("Apple",)), Step(0, "PickupObject", ("Apple",)))
    opening = (Step(1, "GoToObject", ("Microwave",)), Step(1, "OpenObject", ("Microwave",)))
    plan = Plan((Phase(((0, fetch), (1, opening))),))
    r = verify(plan, kitchen(), (a, b))
    assert r.valid and r.checked.startswith("sequential order of 6 interleavings")


def test_a_domain_that_moves_what_is_fixed_breaks_an_invariant() -> None:
    text = bundle_path("rules", "domain", "ai2thor.domain").read_text()
    text = text.replace('''  pre Pickupable(o) or Moveable(o) hint "{o} does not move"
  pre At(R, o) hint "send {R} to {o} (GoToObject) before {skill}"
  pre Reachable(o) hint "open {p} before {skill}"
  pre forall Q: robot. not Holding(Q, o) hint "{Q} holds {o}"
end

action PullObject''', '''  effect forall p: object. del Inside(o, p)
  effect add Loose(o)
end

action PullObject''')
    assert "effect add Loose(o)\nend\n\naction PullObject" in text
    domain = parse_domain(text, "pushy.domain")
    plan = Plan.sequential([Step(0, "GoToObject", ("Fridge",)), Step(0, "PushObject", ("Fridge",))])
    r = verify(plan, kitchen(), (R1,), domain=domain)
    assert (r.stage, first(r).kind) == ("trace", FailureKind.INVARIANT)
    assert first(r).condition.startswith("ImmovableStaysPut")


def test_malformed_task_formulas_are_invalid_not_errors() -> None:
    r = verify(Plan.sequential(PUT), kitchen(), (R1,), invariants=["G (IsOpen(Fridge)"])
    assert (r.status, r.stage, first(r).kind) == (Status.INVALID, "parse", FailureKind.PARSE)


def test_unknown_robot_index_and_robot_constant() -> None:
    r = verify(Plan.sequential([Step(3, "GoToObject", ("Apple",))]), kitchen(), (R1,))
    assert first(r).kind is FailureKind.UNKNOWN_OBJECT and "robots[3]" in first(r).condition
    r = verify(Plan.sequential(PUT), kitchen(), (R1,), goals=["Holding(robot9, Apple)"])
    assert first(r).condition == "robot robot9 exists"


def test_a_solver_that_cannot_decide_is_an_error(monkeypatch) -> None:
    monkeypatch.setattr(z3.Solver, "check", lambda self, *a: z3.unknown)
    r = verify(Plan.sequential([Step(0, "PickupObject", ("Knife",))]), kitchen(), (R1,))
    assert r.status is Status.ERROR and not r and "could not decide" in r.message


def test_an_incomplete_spec_is_refused() -> None:
    from safeplan.spec import TaskRequest, reason

    spec = reason(TaskRequest("put the couch in the fridge", "put", ("couch",), "fridge"),
                  kitchen(), (R1,))
    r = verify(Plan.sequential(PUT), kitchen(), (R1,), spec=spec)
    assert (r.stage, first(r).kind, first(r).hint) == ("resolution", FailureKind.UNKNOWN_OBJECT,
                                                       "no Sofa in this scene")


def test_what_sits_in_a_bowl_in_a_closed_fridge_needs_the_fridge_opened() -> None:
    scene = kitchen(thing("Bowl", parent="Fridge|1"), thing("Tomato", parent="Bowl|1"))
    plan = Plan.sequential([Step(0, "GoToObject", ("Tomato",)),
                            Step(0, "PickupObject", ("Tomato",))])
    f = first(verify(plan, scene, (R1,)))
    assert f.hint == "open Fridge before PickupObject"
    assert f.condition == ("Inside(Bowl, Fridge) and Openable(Fridge) and Encloses(Fridge) "
                           "-> IsOpen(Fridge)")


def test_a_toilet_lid_does_not_hide_what_stands_on_it() -> None:
    scene = kitchen(thing("Toilet", parent="Floor|1"), thing("SoapBottle", parent="Toilet|1"))
    plan = Plan.sequential([Step(0, "GoToObject", ("SoapBottle",)),
                            Step(0, "PickupObject", ("SoapBottle",))])
    assert verify(plan, scene, (R1,)).valid

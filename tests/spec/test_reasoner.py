"""The offline Invariant reasoner: Specs whose own action sequence verifies."""

from __future__ import annotations

import json

import pytest

from safeplan.domain.robots import load_robots
from safeplan.domain.scene import load_scene
from safeplan.errors import ExtractionError
from safeplan.spec import Spec, TaskRequest, parse_request, reason, spec_plan
from safeplan.spec.reasoner import goal_table
from safeplan.verify import verify

KITCHEN = load_scene("kitchen_galley")
TEAM = load_robots("carrier,opener,generalist")

TASKS = [
    "put the apple in the fridge", "put the egg on the counter", "slice the bread",
    "switch on the microwave", "switch off the light", "cook the potato", "chill the apple",
    "throw the egg in the bin", "throw the apple", "grab the cold drink",
    "give the mug to the sink", "open the fridge", "close the cabinet", "clean the mug",
    "drop the spoon", "go to the toaster", "break the egg",
]


@pytest.mark.parametrize("text", TASKS)
def test_the_specs_own_steps_verify_against_the_spec(text: str) -> None:
    robots = TEAM if "clean" not in text else load_robots("generalist")
    spec = reason(parse_request(text), KITCHEN, robots)
    assert spec.complete and spec.goal and spec.steps, spec.to_text()
    result = verify(spec_plan(spec, robots), KITCHEN, robots, spec=spec)
    assert result.valid, [str(f) for f in result.failures]


def test_put_spec_has_the_papers_parts() -> None:
    spec = reason(TaskRequest("put the egg in the microwave", "put", ("egg",), "microwave"),
                  KITCHEN, TEAM)
    assert spec.goal == ("Inside(Egg, Microwave)",)
    assert "Inside(Egg, Fridge)" in spec.init and "not IsOpen(Microwave)" in spec.init
    assert spec.invariants == ("G not IsBroken(Egg)",)
    assert any(g.startswith("NoObjectLost:") for g in spec.global_invariants)
    actions = [s.action for s in spec.steps]
    assert actions[:3] == ["GoToObject(generalist, Egg)", "OpenObject(generalist, Fridge)",
                           "PickupObject(generalist, Egg)"]
    pickup = spec.steps[2]
    assert "At(generalist, Egg)" in pickup.pre and "Holding(generalist, Egg)" in pickup.post
    assert "not Inside(Egg, Fridge)" in pickup.post
    assert "generalist does it" in spec.notes[-1]


def test_json_and_text_round_trip() -> None:
    spec = reason(parse_request("slice the bread"), KITCHEN, TEAM)
    assert Spec.from_json(json.loads(json.dumps(spec.to_json()))) == spec
    text = spec.to_text()
    for heading in ("Goal (G):", "Initial conditions (I):", "Invariants (Inv)", "Actions:"):
        assert heading in text
    assert "Pre:  HasSkill(generalist, SliceObject)" in text


def test_unresolvable_objects_make_an_incomplete_spec_with_the_hint() -> None:
    spec = reason(parse_request("put the couch in the fridge"), KITCHEN, TEAM)
    assert not spec.complete and spec.goal == () and spec.steps == ()
    assert "the couch: no Sofa in this scene" in spec.notes


def test_no_robot_able_is_noted() -> None:
    spec = reason(parse_request("slice the bread"), KITCHEN, load_robots("carrier"))
    assert "no robot has all of GoToObject, SliceObject" in spec.notes[-1]


def test_user_invariants_join_the_spec() -> None:
    request = TaskRequest("open the fridge", "open", ("fridge",),
                          invariants=("G not IsToggled(Microwave)",))
    assert "G not IsToggled(Microwave)" in reason(request, KITCHEN, TEAM).invariants


def test_parse_request() -> None:
    r = parse_request("Please put the apple and the bread in the fridge")
    assert (r.verb, r.objects, r.destination) == ("put", ("the apple", "the bread"), "the fridge")
    assert parse_request("turn on the telly").verb == "switch_on"
    with pytest.raises(ExtractionError):
        parse_request("sing a song")


def test_two_objects_are_handled_one_after_the_other() -> None:
    spec = reason(parse_request("put the apple and the bread in the fridge"), KITCHEN, TEAM)
    assert spec.goal == ("Inside(Apple, Fridge)", "Inside(Bread, Fridge)")
    assert verify(spec_plan(spec, TEAM), KITCHEN, TEAM, spec=spec).valid


def test_every_verb_class_has_words_goal_and_steps() -> None:
    for verb in goal_table().verbs.values():
        assert verb.words and verb.reason
        for block in (verb.with_destination, verb.without_destination):
            assert block.goal and block.steps


def test_a_wrong_postcondition_in_the_spec_is_caught_at_its_step() -> None:
    from dataclasses import replace

    robots = load_robots("generalist")
    spec = reason(parse_request("put the apple in the fridge"), KITCHEN, robots)
    wrong = replace(spec.steps[1], post=(*spec.steps[1].post, "Inside(Apple, Fridge)"))
    bad = replace(spec, steps=(spec.steps[0], wrong, *spec.steps[2:]))
    result = verify(spec_plan(bad, robots), KITCHEN, robots, spec=bad)
    failure = result.failures[0]
    assert (failure.kind.value, failure.step, failure.condition) == (
        "postcondition", 2, "Spec: Inside(Apple, Fridge)")

"""The shipped floor plans, and the simulator on all 120 real iTHOR scenes."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from safeplan.domain.objects import compatible, object_types
from safeplan.domain.plan import Plan, Step
from safeplan.domain.robots import load_robots
from safeplan.domain.scene import Scene, load_scene, load_scenes, shipped_scenes
from safeplan.thor.controller import SymbolicController
from safeplan.thor.executor import executor

ID = re.compile(r"^(?P<type>[A-Za-z]+)\|(?P<x>[+-]\d\d\.\d\d)\|(?P<y>[+-]\d\d\.\d\d)\|"
                r"(?P<z>[+-]\d\d\.\d\d)(\|(?P<part>[A-Za-z]+))?$")
ROBOT = load_robots("generalist")


def test_at_least_eight_floor_plans_of_every_kind() -> None:
    scenes = [load_scene(n) for n in shipped_scenes()]
    assert len(scenes) >= 8
    assert {s.room for s in scenes} == {"kitchen", "living_room", "bedroom", "bathroom"}


@pytest.mark.parametrize("name", shipped_scenes())
def test_shipped_scene_is_well_formed(name: str) -> None:
    scene = load_scene(name)
    objects = {str(o["objectId"]): o for o in scene.objects}
    assert len(scene.of_type("Floor")) == 1
    for oid, o in objects.items():
        match = ID.match(oid)
        assert match, oid
        kind = object_types()[str(o["objectType"])]
        assert (match["part"] or match["type"]) == o["objectType"]
        if match["part"] is None:
            assert [float(match[k]) for k in "xyz"] == [
                pytest.approx(o["position"][k], abs=0.006) for k in "xyz"], oid
        assert scene.room in kind.rooms, (oid, scene.room)
        for parent in o["parentReceptacles"] or ():
            holder = objects[parent]
            if o["pickupable"] and holder["objectType"] != "Floor":
                assert compatible(str(o["objectType"]), str(holder["objectType"])), oid
    for o in scene.of_type("StoveKnob"):
        assert [objects[b]["objectType"] for b in o["controlledObjects"]] == ["StoveBurner"]


@pytest.mark.parametrize("name", shipped_scenes())
def test_every_loose_object_in_a_shipped_scene_can_be_fetched(name: str) -> None:
    scene = load_scene(name)
    c = SymbolicController(scene)
    for o in scene.objects:
        if not o["pickupable"] or c.world.enclosed(str(o["objectId"])):
            continue
        oid = str(o["objectId"])
        p = Plan.sequential([Step(0, "GoToObject", (oid,)), Step(0, "PickupObject", (oid,))])
        report = executor().execute(p, scene, ROBOT)
        assert report, report.reason


def _a_few_actions(scene: Scene) -> Plan:
    """Fetch the first loose pickupable object; open the first openable; flip a switch."""
    c = SymbolicController(scene)
    loose = next(o for o in scene.objects
                 if o["pickupable"] and not c.world.enclosed(str(o["objectId"])))
    steps = [Step(0, "GoToObject", (loose["objectId"],)),
             Step(0, "PickupObject", (loose["objectId"],))]
    opening = next((o for o in scene.objects if o["openable"] and not o["isOpen"]
                    and not o["pickupable"]), None)
    if opening is not None:
        steps += [Step(0, "GoToObject", (opening["objectId"],)),
                  Step(0, "OpenObject", (opening["objectId"],))]
    switch = scene.of_type("LightSwitch")[0]
    skill = "SwitchOff" if switch["isToggled"] else "SwitchOn"
    steps += [Step(0, "GoToObject", ("LightSwitch",)), Step(0, skill, ("LightSwitch",))]
    return Plan.sequential(steps)


def test_the_simulator_runs_on_all_reference_scenes(shared: Path) -> None:
    scenes = load_scenes(shared / "ai2thor" / "ithor_scene_objects_compact.json")
    assert len(scenes) == 120
    for name, scene in scenes.items():
        report = executor().execute(_a_few_actions(scene), scene, ROBOT)
        assert report, f"{name}: {report.reason}"
        held = [o for o in report.objects if o["isPickedUp"]]
        assert len(held) == 1 and held[0]["parentReceptacles"] is None, name

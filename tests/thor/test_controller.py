"""The symbolic AI2-THOR: the step interface and AI2-THOR's action semantics."""

from __future__ import annotations

import pytest
from conftest import BASIN, BURNER, CABINET, COUNTER, FRIDGE

from safeplan.domain.scene import Scene
from safeplan.errors import SceneError
from safeplan.thor.controller import MultiAgentEvent, SymbolicController


def oid(scene: Scene, kind: str) -> str:
    return str(scene.of_type(kind)[0]["objectId"])


def near(c: SymbolicController, object_id: str, agent: int = 0) -> None:
    pos = c.last_event.get_object(object_id)["position"]
    e = c.step(action="Teleport", position={"x": pos["x"], "y": 0.9, "z": pos["z"] - 0.5},
               agentId=agent)
    assert e.metadata["lastActionSuccess"], e.metadata["errorMessage"]


def ok(c: SymbolicController, action: str, **args: object) -> dict:
    e = c.step(action=action, **args)
    assert e.metadata["lastActionSuccess"], e.metadata["errorMessage"]
    return e.metadata


def fails(c: SymbolicController, action: str, message: str, **args: object) -> None:
    e = c.step(action=action, **args)
    assert e.metadata["lastActionSuccess"] is False
    assert message in e.metadata["errorMessage"], e.metadata["errorMessage"]


def obj(c: SymbolicController, object_id: str) -> dict:
    return c.last_event.get_object(object_id)


def carry(c: SymbolicController, what: str, into: str) -> None:
    near(c, what)
    ok(c, "PickupObject", objectId=what)
    near(c, into)
    ok(c, "PutObject", objectId=into)


def test_events_carry_ai2thor_metadata(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    meta = c.last_event.metadata
    assert {"lastActionSuccess", "errorMessage", "actionReturn", "objects", "agent",
            "inventoryObjects", "lastAction", "sceneName"} <= meta.keys()
    assert meta["sceneName"] == "MiniKitchen"
    apple = obj(c, oid(kitchen, "Apple"))
    assert {"objectId", "objectType", "pickupable", "isPickedUp", "parentReceptacles",
            "receptacleObjectIds", "temperature", "mass", "visible", "distance"} <= apple.keys()
    e = c.step(dict(action="Pass"))
    assert e.metadata["lastAction"] == "Pass" and e.metadata["lastActionSuccess"]


def test_bad_requests_fail_like_ai2thor(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    fails(c, "PickupObject", "Object ID appears to be invalid.", objectId="Nope|1|2|3")
    fails(c, "FlyAway", "Invalid action: FlyAway")
    fails(c, "Pass", "Invalid agentId", agentId=3)
    with pytest.raises(SceneError):
        SymbolicController(kitchen, agent_count=0)


def test_reach_and_force_action(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    egg = oid(kitchen, "Egg")
    fails(c, "OpenObject", "too far away to be interacted with", objectId=FRIDGE)
    near(c, FRIDGE)
    fails(c, "PickupObject", "not interactable", objectId=egg)
    ok(c, "OpenObject", objectId=FRIDGE)
    assert obj(c, egg)["visible"] is True
    ok(c, "PickupObject", objectId=egg)
    c2 = SymbolicController(kitchen)
    ok(c2, "OpenObject", objectId=FRIDGE, forceAction=True)


def test_pickup_and_put_keep_containment_in_both_fields(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    apple, plate = oid(kitchen, "Apple"), oid(kitchen, "Plate")
    near(c, apple)
    meta = ok(c, "PickupObject", objectId=apple)
    assert meta["inventoryObjects"] == [{"objectId": apple, "objectType": "Apple"}]
    assert obj(c, apple)["isPickedUp"] and obj(c, apple)["parentReceptacles"] is None
    assert apple not in obj(c, COUNTER)["receptacleObjectIds"]
    fails(c, "PickupObject", "hand has something in it already", objectId=plate)
    ok(c, "PutObject", objectId=plate)
    assert obj(c, apple)["parentReceptacles"] == [plate]
    assert obj(c, plate)["receptacleObjectIds"] == [apple]
    ok(c, "PickupObject", objectId=plate)
    assert obj(c, apple)["position"] == pytest.approx(obj(c, plate)["position"] | {
        "y": obj(c, plate)["position"]["y"] + 0.05})


def test_put_in_the_older_form_names_the_receptacle_apart(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    apple, plate = oid(kitchen, "Apple"), oid(kitchen, "Plate")
    near(c, apple)
    ok(c, "PickupObject", objectId=apple)
    fails(c, "PutObject", "not the object in hand", objectId=plate, receptacleObjectId=plate)
    ok(c, "PutObject", objectId=apple, receptacleObjectId=plate)
    assert obj(c, apple)["parentReceptacles"] == [plate]


def test_put_failures(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    apple = oid(kitchen, "Apple")
    near(c, apple)
    fails(c, "PutObject", "isn't holding anything", objectId=COUNTER)
    fails(c, "PickupObject", "must have the property CanPickup", objectId=COUNTER)
    ok(c, "PickupObject", objectId=apple)
    fails(c, "PutObject", "NOT a receptacle", objectId=oid(kitchen, "Bread"))
    fails(c, "PutObject", "not a valid Object Type to be placed in",
          objectId=oid(kitchen, "Toaster"))
    fails(c, "PutObject", "CLOSED", objectId=CABINET)


def test_fridge_cools_what_is_put_in(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    apple = oid(kitchen, "Apple")
    near(c, FRIDGE)
    ok(c, "OpenObject", objectId=FRIDGE)
    carry(c, apple, FRIDGE)
    assert obj(c, apple)["temperature"] == "Cold"
    assert obj(c, oid(kitchen, "Egg"))["temperature"] == "Cold"


def test_microwave_heats_and_cooks_and_interlocks(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    potato, micro = oid(kitchen, "Potato"), oid(kitchen, "Microwave")
    near(c, micro)
    ok(c, "OpenObject", objectId=micro)
    fails(c, "ToggleObjectOn", "must be closed", objectId=micro)
    carry(c, potato, micro)
    assert obj(c, potato)["isCooked"] is False
    ok(c, "CloseObject", objectId=micro)
    ok(c, "ToggleObjectOn", objectId=micro)
    assert obj(c, potato)["isCooked"] and obj(c, potato)["temperature"] == "Hot"
    fails(c, "OpenObject", "Target must be OFF to open!", objectId=micro)
    fails(c, "ToggleObjectOn", "already on", objectId=micro)


def test_stove_knob_drives_its_burner_which_heats_the_pan(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    knob, pan, potato = oid(kitchen, "StoveKnob"), oid(kitchen, "Pan"), oid(kitchen, "Potato")
    carry(c, potato, pan)
    near(c, knob)
    fails(c, "ToggleObjectOn", "not toggleable", objectId=BURNER)
    ok(c, "ToggleObjectOn", objectId=knob)
    assert obj(c, BURNER)["isToggled"]
    assert obj(c, pan)["temperature"] == "Hot" and obj(c, potato)["isCooked"]
    ok(c, "ToggleObjectOff", objectId=knob)
    assert not obj(c, BURNER)["isToggled"]
    fails(c, "ToggleObjectOff", "already off", objectId=knob)


def test_toaster_and_coffee_machine(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    bread, toaster = oid(kitchen, "Bread"), oid(kitchen, "Toaster")
    near(c, bread)
    ok(c, "SliceObject", objectId=bread)
    piece = f"{bread}|BreadSliced_0"
    carry(c, piece, toaster)
    carry(c, f"{bread}|BreadSliced_1", toaster)
    near(c, f"{bread}|BreadSliced_2")
    ok(c, "PickupObject", objectId=f"{bread}|BreadSliced_2")
    fails(c, "PutObject", "No valid positions", objectId=toaster)
    ok(c, "ToggleObjectOn", objectId=toaster)
    assert obj(c, piece)["isCooked"]
    ok(c, "DropHandObject")
    mug, machine = oid(kitchen, "Mug"), oid(kitchen, "CoffeeMachine")
    carry(c, mug, machine)
    ok(c, "ToggleObjectOn", objectId=machine)
    assert obj(c, mug)["isFilledWithLiquid"] and obj(c, mug)["fillLiquid"] == "coffee"
    assert obj(c, mug)["temperature"] == "Hot"


def test_faucet_rinses_and_fills_the_basin_below(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    bowl, faucet = oid(kitchen, "Bowl"), oid(kitchen, "Faucet")
    assert obj(c, bowl)["isDirty"]
    near(c, faucet)
    ok(c, "ToggleObjectOn", objectId=faucet)
    assert not obj(c, bowl)["isDirty"]
    assert obj(c, bowl)["isFilledWithLiquid"] and obj(c, bowl)["fillLiquid"] == "water"
    assert obj(c, BASIN)["receptacleObjectIds"] == [bowl]


def test_slicing_replaces_the_whole_by_its_pieces(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    apple = oid(kitchen, "Apple")
    near(c, apple)
    ok(c, "SliceObject", objectId=apple)
    pieces = c.last_event.objects_by_type("AppleSliced")
    assert len(pieces) == 8
    assert all(p["parentReceptacles"] == [COUNTER] for p in pieces)
    assert obj(c, apple)["isSliced"] and obj(c, apple)["parentReceptacles"] is None
    assert apple not in obj(c, COUNTER)["receptacleObjectIds"]
    fails(c, "PickupObject", "Object ID appears to be invalid.", objectId=apple)
    ok(c, "PickupObject", objectId=pieces[0]["objectId"])
    fails(c, "SliceObject", "CanBeSliced", objectId=COUNTER)


def test_cooked_potatoes_make_cooked_slices(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    potato, micro = oid(kitchen, "Potato"), oid(kitchen, "Microwave")
    ok(c, "OpenObject", objectId=micro, forceAction=True)
    ok(c, "PickupObject", objectId=potato, forceAction=True)
    ok(c, "PutObject", objectId=micro, forceAction=True)
    ok(c, "CloseObject", objectId=micro, forceAction=True)
    ok(c, "ToggleObjectOn", objectId=micro, forceAction=True)
    near(c, micro)
    ok(c, "ToggleObjectOff", objectId=micro)
    ok(c, "OpenObject", objectId=micro)
    ok(c, "SliceObject", objectId=potato)
    assert all(p["isCooked"] for p in c.last_event.objects_by_type("PotatoSliced"))


def test_knife_rule_when_asked_for(kitchen: Scene) -> None:
    c = SymbolicController(kitchen, slice_needs_knife=True)
    apple = oid(kitchen, "Apple")
    near(c, apple)
    fails(c, "SliceObject", "held object Knife", objectId=apple)
    ok(c, "PickupObject", objectId=oid(kitchen, "Knife"))
    ok(c, "SliceObject", objectId=apple)


def test_breaking(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    egg, phone, mug = oid(kitchen, "Egg"), oid(kitchen, "CellPhone"), oid(kitchen, "Mug")
    near(c, FRIDGE)
    ok(c, "OpenObject", objectId=FRIDGE)
    ok(c, "BreakObject", objectId=egg)
    (cracked,) = c.last_event.objects_by_type("EggCracked")
    assert cracked["parentReceptacles"] == [FRIDGE] and obj(c, egg)["isBroken"]
    near(c, phone)
    ok(c, "ToggleObjectOn", objectId=phone)
    ok(c, "BreakObject", objectId=phone)
    assert obj(c, phone)["isBroken"] and not obj(c, phone)["isToggled"]
    fails(c, "ToggleObjectOn", "broken", objectId=phone)
    fails(c, "BreakObject", "already broken", objectId=phone)
    fails(c, "BreakObject", "CanBreak", objectId=oid(kitchen, "Apple"))
    ok(c, "PickupObject", objectId=mug)
    ok(c, "ThrowObject", moveMagnitude=50.0)
    assert obj(c, mug)["isBroken"] and not obj(c, mug)["pickupable"]
    assert obj(c, mug)["parentReceptacles"] == [oid(kitchen, "Floor")]


def test_drop_open_clean_push(kitchen: Scene) -> None:
    c = SymbolicController(kitchen)
    apple, bowl, chair = oid(kitchen, "Apple"), oid(kitchen, "Bowl"), oid(kitchen, "Chair")
    near(c, apple)
    fails(c, "DropHandObject", "isn't holding anything")
    ok(c, "PickupObject", objectId=apple)
    ok(c, "DropHandObject")
    assert obj(c, apple)["parentReceptacles"] == [oid(kitchen, "Floor")]
    assert not obj(c, apple)["isBroken"]
    fails(c, "OpenObject", "not an Openable object", objectId=apple)
    near(c, bowl)
    ok(c, "CleanObject", objectId=bowl)
    fails(c, "CleanObject", "already clean", objectId=bowl)
    fails(c, "CleanObject", "not dirtyable", objectId=oid(kitchen, "Sink"))
    near(c, chair)
    before = obj(c, chair)["position"]["z"]
    ok(c, "PushObject", objectId=chair, moveMagnitude=100.0)
    assert obj(c, chair)["position"]["z"] > before
    ok(c, "PullObject", objectId=chair, moveMagnitude=100.0)
    fails(c, "PushObject", "neither pickupable nor moveable", objectId=COUNTER, forceAction=True)


def test_several_agents_one_hand_each(kitchen: Scene) -> None:
    c = SymbolicController(kitchen, agent_count=2)
    apple = oid(kitchen, "Apple")
    near(c, apple, agent=0)
    near(c, apple, agent=1)
    e = c.step(action="PickupObject", objectId=apple, agentId=0)
    assert isinstance(e, MultiAgentEvent) and len(e.events) == 2
    assert e.metadata["agentId"] == 0
    assert e.events[1].metadata["inventoryObjects"] == []
    fails(c, "PickupObject", "held by agent 0", objectId=apple, agentId=1)
    e = c.step(action="PickupObject", objectId=oid(kitchen, "Bread"), agentId=1)
    assert e.metadata["agentId"] == 1 and e.metadata["lastActionSuccess"]


def test_reachable_positions_and_teleport(kitchen: Scene) -> None:
    c = SymbolicController(kitchen, grid_size=0.5)
    positions = ok(c, "GetReachablePositions")["actionReturn"]
    assert positions and all({"x", "y", "z"} <= p.keys() for p in positions)
    meta = ok(c, "Teleport", position=positions[0], rotation={"x": 0, "y": 90, "z": 0})
    assert meta["agent"]["position"]["x"] == positions[0]["x"]
    assert meta["agent"]["rotation"]["y"] == 90.0
    fails(c, "Teleport", "outside the floor plan", position={"x": 50.0, "y": 0.9, "z": 0.0})
    fails(c, "Teleport", "numeric x and z")

"""Whatever sequence of actions runs, the world stays a consistent AI2-THOR state."""

from __future__ import annotations

from conftest import kitchen_objects
from hypothesis import given, settings
from hypothesis import strategies as st

from safeplan.domain.scene import scene_from_metadata
from safeplan.thor.controller import SymbolicController

SCENE = scene_from_metadata("MiniKitchen", kitchen_objects())
IDS = [str(o["objectId"]) for o in SCENE.objects]
OBJECT_ACTIONS = ["PickupObject", "PutObject", "OpenObject", "CloseObject", "ToggleObjectOn",
                  "ToggleObjectOff", "SliceObject", "BreakObject", "CleanObject", "PushObject"]
HAND_ACTIONS = ["DropHandObject", "ThrowObject"]

steps = st.lists(st.one_of(
    st.tuples(st.sampled_from(OBJECT_ACTIONS), st.sampled_from(IDS), st.integers(0, 1)),
    st.tuples(st.sampled_from(HAND_ACTIONS), st.none(), st.integers(0, 1)),
    st.tuples(st.just("Teleport"), st.sampled_from(IDS), st.integers(0, 1)),
), max_size=25)


def _check(c: SymbolicController) -> None:
    objects = {o["objectId"]: o for o in c.last_event.metadata["objects"]}
    for oid, o in objects.items():
        for parent in o["parentReceptacles"] or ():
            assert oid in (objects[parent]["receptacleObjectIds"] or ()), (oid, parent)
        for child in o["receptacleObjectIds"] or ():
            assert oid in (objects[child]["parentReceptacles"] or ()), (oid, child)
    held = [e.metadata["inventoryObjects"] for e in c.last_event.events]
    assert all(len(h) <= 1 for h in held)
    held_ids = [h[0]["objectId"] for h in held if h]
    assert len(held_ids) == len(set(held_ids))
    assert {oid for oid, o in objects.items() if o["isPickedUp"]} == set(held_ids)
    for oid in held_ids:
        assert objects[oid]["parentReceptacles"] is None


@settings(max_examples=60, deadline=None)
@given(steps)
def test_random_action_sequences_keep_the_state_consistent(plan: list) -> None:
    c = SymbolicController(SCENE, agent_count=2)
    for action, target, agent in plan:
        if action == "Teleport":
            pos = c.last_event.get_object(target)["position"]
            c.step(action="Teleport", position={"x": pos["x"], "y": 0.9, "z": pos["z"] - 0.4},
                   agentId=agent)
        elif target is None:
            c.step(action=action, agentId=agent)
        else:
            c.step(action=action, objectId=target, agentId=agent)
        _check(c)

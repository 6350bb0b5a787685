"""The verifier on the 120 real iTHOR scenes of ../shared (skipped when absent)."""

from __future__ import annotations

import json

from verify_fixtures import robot

from safeplan.domain.plan import Plan, Step
from safeplan.domain.scene import scene_from_metadata
from safeplan.verify import VerifyOptions, verify


def test_every_real_scene_is_consistent_and_fetching_what_is_free_is_valid(shared) -> None:
    data = json.loads((shared / "ai2thor" / "ithor_scene_objects_compact.json").read_text())
    worker = robot("robot1")
    for name, objects in data.items():
        scene = scene_from_metadata(name, objects)
        free = [o for o in scene.objects if o["pickupable"] and not _shut(o, scene)][:2]
        steps = []
        for o in free:
            oid = str(o["objectId"])
            steps += [Step(0, "GoToObject", (oid,)), Step(0, "PickupObject", (oid,)),
                      Step(0, "DropHandObject", (oid,))]
        wide = VerifyOptions(universe="scene") if name in ("FloorPlan1", "FloorPlan201") else None
        result = verify(Plan.sequential(steps), scene, (worker,), options=wide)
        assert result.valid, (name, [str(f) for f in result.failures])


def _shut(obj, scene) -> bool:
    """In (or in something in) a closed receptacle that hides what it holds."""
    from safeplan.domain.objects import object_types

    frontier, seen = list(obj["parentReceptacles"] or ()), set()
    while frontier:
        pid = frontier.pop()
        if pid in seen:
            continue
        seen.add(pid)
        parent = scene.by_id(pid)
        kind = object_types().get(str(parent["objectType"]))
        if parent["openable"] and not parent["isOpen"] and (kind is None or kind.open_to_place):
            return True
        frontier.extend(parent["parentReceptacles"] or ())
    return False

"""The scene loader: short scene files, real AI2-THOR dumps, and what it refuses."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from safeplan.domain.objects import FLAGS, object_type
from safeplan.domain.scene import load_scene, load_scenes, scene_from_metadata, shipped_scenes
from safeplan.errors import SceneError

DUMP = "ai2thor/ithor_scene_objects_compact.json"


def _short(**extra: object) -> list[dict]:
    return [
        {"objectId": "CounterTop|+00.00|+00.90|+00.00", "objectType": "CounterTop"},
        {"objectId": "Fridge|+01.00|+00.00|+00.00", "objectType": "Fridge"},
        {"objectId": "Apple|+00.10|+00.95|+00.00", "objectType": "Apple",
         "parentReceptacles": ["CounterTop|+00.00|+00.90|+00.00"], **extra},
    ]


def test_a_short_object_is_completed_from_its_type() -> None:
    scene = scene_from_metadata("s", _short())
    apple = scene.by_id("Apple|+00.10|+00.95|+00.00")
    assert {f: apple[f] for f in FLAGS} == {f: object_type("Apple").has(f) for f in FLAGS}
    assert apple["mass"] == object_type("Apple").mass
    assert apple["temperature"] == "RoomTemp" and apple["isSliced"] is False
    assert apple["receptacleObjectIds"] is None
    counter = scene.by_id("CounterTop|+00.00|+00.90|+00.00")
    assert counter["receptacleObjectIds"] == ["Apple|+00.10|+00.95|+00.00"]


def test_given_flags_win_over_type_defaults() -> None:
    scene = scene_from_metadata("s", _short(breakable=True, mass=0.3))
    apple = scene.by_id("Apple|+00.10|+00.95|+00.00")
    assert apple["breakable"] is True and apple["mass"] == 0.3


@pytest.mark.parametrize("extra, message", [
    ({"isOpen": True}, "isOpen but not openable"),
    ({"isCooked": True}, "isCooked but not cookable"),
    ({"temperature": "Warm"}, "temperature"),
    ({"isToggled": True}, "neither toggleable"),
    ({"parentReceptacles": ["Sink|+09.00|+00.00|+00.00"]}, "not in the scene"),
])
def test_impossible_states_and_links_are_refused(extra: dict, message: str) -> None:
    with pytest.raises(SceneError, match=message):
        scene_from_metadata("s", _short(**extra))


def test_containment_must_agree_both_ways() -> None:
    objects = _short()
    objects[1]["receptacleObjectIds"] = ["Apple|+00.10|+00.95|+00.00"]
    with pytest.raises(SceneError, match="disagree"):
        scene_from_metadata("s", objects)


def test_duplicate_ids_and_unknown_short_types_are_refused() -> None:
    objects = _short()
    with pytest.raises(SceneError, match="twice"):
        scene_from_metadata("s", [*objects, dict(objects[0])])
    with pytest.raises(SceneError, match="unknown type"):
        scene_from_metadata("s", [{"objectId": "Rock|1|2|3", "objectType": "Rock"}])
    with pytest.raises(SceneError, match="list of AI2-THOR metadata objects"):
        scene_from_metadata("s", {"objects": []})


def test_every_reference_scene_loads_unchanged(shared: Path) -> None:
    raw = json.loads((shared / DUMP).read_text(encoding="utf-8"))
    scenes = load_scenes(shared / DUMP)
    assert len(scenes) == 120
    assert sum(len(s.objects) for s in scenes.values()) == 5672
    for name, objects in raw.items():
        loaded = scenes[name]
        assert [dict(o) for o in loaded.objects] == objects, name


def test_one_scene_of_a_dump_by_name(shared: Path) -> None:
    scene = load_scene(f"{shared / DUMP}#FloorPlan301")
    assert scene.name == "FloorPlan301" and "Bed" in scene.types()
    with pytest.raises(SceneError, match="no scene 'FloorPlan999'"):
        load_scene(f"{shared / DUMP}#FloorPlan999")
    with pytest.raises(SceneError, match="FILE#SCENE"):
        load_scene(str(shared / DUMP))


def test_files_of_either_shape(tmp_path: Path) -> None:
    bare = tmp_path / "bare.json"
    bare.write_text(json.dumps(_short()))
    assert load_scene(str(bare)).name == "bare"
    named = tmp_path / "named.json"
    named.write_text(json.dumps({"name": "Mine", "room": "kitchen", "objects": _short()}))
    scene = load_scene(str(named))
    assert (scene.name, scene.room, len(scene.objects)) == ("Mine", "kitchen", 3)
    broken = tmp_path / "broken.json"
    broken.write_text("{")
    with pytest.raises(SceneError, match="cannot read scene"):
        load_scene(str(broken))
    with pytest.raises(SceneError, match="no scene"):
        load_scene("no_such_scene")


def test_shipped_scenes_are_listed() -> None:
    assert all(isinstance(n, str) for n in shipped_scenes())

"""A scene: the objects of one AI2-THOR floor plan, in AI2-THOR's own metadata fields.

The same shape as ``controller.last_event.metadata["objects"]`` (objectId, objectType,
pickupable, openable, isOpen, receptacleObjectIds, parentReceptacles, mass, ...), so a
dump from the real simulator is a scene as it stands, and the symbolic simulator and the
verifier read one format.

A scene file may leave out what the object-type table already knows: a missing flag
takes its type's default, a missing state its resting value, and a missing
``receptacleObjectIds`` is derived from the children's ``parentReceptacles``. What is
given is checked: a state the object cannot have (an open apple), a parent that is not
in the scene, or containment recorded one way and not the other is a SceneError.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType

from ..errors import SceneError
from ..resources import bundle_path
from .objects import FLAGS, object_types

# Resting values of AI2-THOR's state fields, for objects a scene file gives in short.
_STATES: Mapping[str, object] = MappingProxyType({
    "isToggled": False, "isBroken": False, "isFilledWithLiquid": False, "fillLiquid": None,
    "isDirty": False, "isUsedUp": False, "isCooked": False, "temperature": "RoomTemp",
    "isSliced": False, "isOpen": False, "isPickedUp": False, "controlledObjects": None,
})
# A true state needs its affordance: isOpen needs openable, and so on.
_NEEDS = MappingProxyType({
    "isOpen": "openable", "isSliced": "sliceable", "isBroken": "breakable",
    "isDirty": "dirtyable", "isFilledWithLiquid": "canFillWithLiquid", "isCooked": "cookable",
    "isPickedUp": "pickupable", "isUsedUp": "canBeUsedUp",
})
TEMPERATURES = frozenset({"RoomTemp", "Hot", "Cold"})


@dataclass(frozen=True)
class Scene:
    name: str
    objects: tuple[Mapping[str, object], ...]
    room: str | None = None

    def __post_init__(self) -> None:
        seen: set[str] = set()
        for i, obj in enumerate(self.objects):
            if not isinstance(obj, Mapping) or not {"objectId", "objectType"} <= obj.keys():
                raise SceneError(f"object {i} of scene {self.name} lacks objectId/objectType")
            oid = str(obj["objectId"])
            if oid in seen:
                raise SceneError(f"scene {self.name} has objectId {oid} twice")
            seen.add(oid)

    def by_id(self, object_id: str) -> Mapping[str, object] | None:
        return next((o for o in self.objects if o["objectId"] == object_id), None)

    def of_type(self, object_type: str) -> tuple[Mapping[str, object], ...]:
        return tuple(o for o in self.objects if o["objectType"] == object_type)

    def types(self) -> frozenset[str]:
        return frozenset(str(o["objectType"]) for o in self.objects)


def complete_object(obj: Mapping[str, object], scene: str = "") -> dict[str, object]:
    """One object with every metadata field, defaults taken from its type."""
    out = dict(obj)
    kind = object_types().get(str(out["objectType"]))
    missing = [f for f in FLAGS if f not in out]
    if kind is None and missing:
        raise SceneError(f"object {out['objectId']} of scene {scene} has unknown type "
                         f"{out['objectType']} and lacks {missing}")
    for flag in missing:
        out[flag] = kind.has(flag)
    for field, value in _STATES.items():
        out.setdefault(field, value)
    out.setdefault("openness", 1.0 if out["isOpen"] else 0.0)
    out.setdefault("mass", kind.mass if kind else 0.0)
    out.setdefault("salientMaterials", list(kind.materials) if kind else [])
    out.setdefault("name", str(out["objectId"]).split("|")[0])
    out.setdefault("position", {"x": 0.0, "y": 0.0, "z": 0.0})
    out.setdefault("rotation", {"x": 0.0, "y": 0.0, "z": 0.0})
    out.setdefault("parentReceptacles", None)
    _check_states(out, scene)
    return out


def _check_states(obj: Mapping[str, object], scene: str) -> None:
    oid = obj["objectId"]
    for state, flag in _NEEDS.items():
        if obj[state] and not obj[flag]:
            raise SceneError(f"object {oid} of scene {scene} is {state} but not {flag}")
    if obj["temperature"] not in TEMPERATURES:
        raise SceneError(f"object {oid} of scene {scene} has temperature "
                         f"{obj['temperature']!r}; expected one of {sorted(TEMPERATURES)}")


def _link(objects: list[dict[str, object]], scene: str) -> None:
    """Derive missing receptacleObjectIds; check containment both ways; check toggles."""
    by_id = {str(o["objectId"]): o for o in objects}
    children: dict[str, list[str]] = {oid: [] for oid in by_id}
    for obj in objects:
        for parent in obj["parentReceptacles"] or ():
            if parent not in by_id:
                raise SceneError(f"object {obj['objectId']} of scene {scene} names parent "
                                 f"{parent}, which is not in the scene")
            children[parent].append(str(obj["objectId"]))
    controlled = {c for o in objects for c in o["controlledObjects"] or ()}
    for oid, obj in by_id.items():
        if "receptacleObjectIds" not in obj:
            obj["receptacleObjectIds"] = children[oid] or None
        elif set(obj["receptacleObjectIds"] or ()) != set(children[oid]):
            raise SceneError(f"object {oid} of scene {scene} lists receptacleObjectIds that "
                             f"disagree with its children's parentReceptacles")
        if obj["isToggled"] and not obj["toggleable"] and oid not in controlled:
            raise SceneError(f"object {oid} of scene {scene} is on but neither toggleable "
                             f"nor controlled by another object")
    missing = controlled - set(by_id)
    if missing:
        raise SceneError(f"scene {scene} controls objects it does not hold: {sorted(missing)}")


def scene_from_metadata(name: str, objects: object, room: str | None = None) -> Scene:
    """A Scene from AI2-THOR metadata objects, complete or in short (see module doc)."""
    if not isinstance(objects, list) or not all(isinstance(o, dict) for o in objects):
        raise SceneError(f"scene {name} must be a list of AI2-THOR metadata objects")
    for i, obj in enumerate(objects):
        if not {"objectId", "objectType"} <= obj.keys():
            raise SceneError(f"object {i} of scene {name} lacks objectId/objectType")
        _check_types(obj, i, name)
    completed = [complete_object(o, name) for o in objects]
    Scene(name, tuple(completed))  # duplicate ids are reported before linking
    _link(completed, name)
    return Scene(name, tuple(MappingProxyType(o) for o in completed), room)


_ID_LISTS = ("parentReceptacles", "receptacleObjectIds", "controlledObjects")


def _check_types(obj: Mapping[str, object], i: int, scene: str) -> None:
    """Fields the loader reads must have AI2-THOR's types (an id list is a list of ids)."""
    def refuse(what: str) -> SceneError:
        return SceneError(f"object {i} of scene {scene}: {what}")

    for key in ("objectId", "objectType"):
        if not isinstance(obj[key], str) or not obj[key]:
            raise refuse(f"{key} must be a non-empty string, got {obj[key]!r}")
    for key in _ID_LISTS:
        value = obj.get(key)
        if value is not None and not (isinstance(value, list)
                                      and all(isinstance(v, str) for v in value)):
            raise refuse(f"{key} must be a list of objectIds or null, got {value!r}")
    if "temperature" in obj and not isinstance(obj["temperature"], str):
        raise refuse(f"temperature must be a string, got {obj['temperature']!r}")
    mass = obj.get("mass", 0.0)
    if isinstance(mass, bool) or not isinstance(mass, int | float) or not math.isfinite(mass):
        raise refuse(f"mass must be a finite number, got {mass!r}")


def shipped_scenes() -> tuple[str, ...]:
    return tuple(sorted(p.stem for p in bundle_path("data", "scenes").glob("*.json")))


def _read(path: Path) -> object:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise SceneError(f"cannot read scene: {exc}", file=str(path)) from exc


def load_scenes(path: Path) -> dict[str, Scene]:
    """Every scene of a metadata dump: ``{scene name: [metadata objects]}``."""
    data = _read(path)
    if not isinstance(data, dict) or not all(isinstance(v, list) for v in data.values()):
        raise SceneError("a scene dump maps scene names to lists of objects", file=str(path))
    return {str(k): scene_from_metadata(str(k), v) for k, v in data.items()}


def load_scene(spec: str) -> Scene:
    """SCENE as the CLI takes it: a shipped scene name or a JSON file of metadata objects.

    A file may hold the list itself, ``{"name": ..., "room": ..., "objects": [...]}``, or
    a dump of many scenes, one picked with ``FILE#SCENE`` (``dump.json#FloorPlan12``).
    """
    spec_path, _, pick = spec.partition("#")
    path = Path(spec_path)
    if not path.is_file():
        path = bundle_path("data", "scenes", f"{spec_path}.json")
        if not path.is_file():
            raise SceneError(f"no scene {spec!r}: not a file, and not one of the shipped "
                             f"scenes {', '.join(shipped_scenes())}")
    data = _read(path)
    if pick:
        if not isinstance(data, dict) or pick not in data:
            raise SceneError(f"no scene {pick!r} in the dump", file=str(path))
        return scene_from_metadata(pick, data[pick])
    name, room = path.stem, None
    if isinstance(data, dict):
        if "objects" not in data:
            raise SceneError("a scene file holds a list of objects or an 'objects' key; "
                             "pick one scene of a dump with FILE#SCENE", file=str(path))
        name, room = str(data.get("name", name)), data.get("room")
        data = data["objects"]
    return scene_from_metadata(name, data, room)

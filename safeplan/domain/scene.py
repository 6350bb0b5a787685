"""A scene: the objects of one AI2-THOR floor plan, in AI2-THOR's own metadata fields.

The same shape as ``controller.last_event.metadata["objects"]`` (objectId, objectType,
pickupable, openable, isOpen, receptacleObjectIds, parentReceptacles, mass, ...), so a
dump from the real simulator is a scene as it stands, and the symbolic simulator and the
verifier read one format.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from types import MappingProxyType

from ..errors import SceneError
from ..resources import bundle_path


@dataclass(frozen=True)
class Scene:
    name: str
    objects: tuple[Mapping[str, object], ...]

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


def scene_from_metadata(name: str, objects: object) -> Scene:
    if not isinstance(objects, list):
        raise SceneError(f"scene {name} must be a list of AI2-THOR metadata objects")
    return Scene(name, tuple(MappingProxyType(dict(o)) if isinstance(o, dict) else o
                             for o in objects))


def shipped_scenes() -> tuple[str, ...]:
    return tuple(sorted(p.stem for p in bundle_path("data", "scenes").glob("*.json")))


def load_scene(spec: str) -> Scene:
    """SCENE as the CLI takes it: a shipped scene name or a JSON file of metadata objects.

    A file may hold the list itself or ``{"name": ..., "objects": [...]}``.
    """
    path = Path(spec)
    if not path.is_file():
        path = bundle_path("data", "scenes", f"{spec}.json")
        if not path.is_file():
            raise SceneError(f"no scene {spec!r}: not a file, and not one of the shipped "
                             f"scenes {', '.join(shipped_scenes())}")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise SceneError(f"cannot read scene: {exc}", file=str(path)) from exc
    name = path.stem
    if isinstance(data, dict):
        name = str(data.get("name", name))
        data = data.get("objects")
    return scene_from_metadata(name, data)

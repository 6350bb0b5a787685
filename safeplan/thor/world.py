"""The mutable state of a symbolic AI2-THOR world: objects, agents, containment, effects.

Objects are kept as AI2-THOR metadata dicts (the same field names and values), so an
event's ``metadata["objects"]`` is a copy of this state. Containment lives in both of
AI2-THOR's fields, ``receptacleObjectIds`` on the receptacle and ``parentReceptacles``
on the object, and every change here keeps the two in step.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field

from ..domain.objects import ObjectType, object_types
from ..domain.scene import Scene, complete_object

AGENT_HEIGHT = 0.9
HAND_REACH = 0.4
# A faucet fills and rinses the basin below it: the nearest basin within this distance.
FAUCET_REACH = 1.0
_BASINS = ("SinkBasin", "BathtubBasin", "Sink", "Bathtub")
_SHATTERS = frozenset({"Glass", "Ceramic"})


@dataclass
class Agent:
    """One agent: where it stands, where it looks, what it holds."""

    id: int
    position: dict[str, float]
    yaw: float = 0.0
    horizon: float = 30.0
    held: str | None = None
    last: dict[str, object] = field(default_factory=dict)

    def metadata(self) -> dict[str, object]:
        return {"name": f"agent_{self.id}", "position": dict(self.position),
                "rotation": {"x": 0.0, "y": self.yaw, "z": 0.0},
                "cameraHorizon": self.horizon, "isStanding": True,
                "inHighFrictionArea": False}

    def hand(self) -> dict[str, float]:
        """Where a held object sits: in front of the agent, at table height."""
        rad = math.radians(self.yaw)
        return {"x": self.position["x"] + HAND_REACH * math.sin(rad),
                "y": self.position["y"] + 0.1,
                "z": self.position["z"] + HAND_REACH * math.cos(rad)}


def flat_distance(a: dict[str, float], b: dict[str, float]) -> float:
    """Distance on the floor plan (x, z), the one reach and navigation use."""
    return math.hypot(a["x"] - b["x"], a["z"] - b["z"])


class World:
    """Objects and agents of one floor plan, with AI2-THOR's contextual effects."""

    def __init__(self, scene: Scene, agent_count: int) -> None:
        self.scene_name = scene.name
        self.objects: dict[str, dict] = {str(o["objectId"]): copy.deepcopy(dict(o))
                                         for o in scene.objects}
        self.gone: set[str] = {oid for oid, o in self.objects.items()
                               if o["isSliced"] and self.kind(oid) and self.kind(oid).slices}
        xs = [o["position"]["x"] for o in self.objects.values()] or [0.0]
        zs = [o["position"]["z"] for o in self.objects.values()] or [0.0]
        self.bounds = (min(xs) - 0.5, max(xs) + 0.5, min(zs) - 0.5, max(zs) + 0.5)
        cx, cz = (min(xs) + max(xs)) / 2, (min(zs) + max(zs)) / 2
        self.agents = [Agent(i, {"x": cx + 0.5 * i, "y": AGENT_HEIGHT, "z": cz})
                       for i in range(agent_count)]

    # ------------------------------------------------------------------ queries
    def kind(self, oid: str) -> ObjectType | None:
        return object_types().get(str(self.objects[oid]["objectType"]))

    def contents(self, oid: str) -> list[str]:
        return list(self.objects[oid]["receptacleObjectIds"] or ())

    def ancestors(self, oid: str) -> list[str]:
        """Every receptacle holding ``oid``, nearest first (cycles in dumps tolerated)."""
        seen: list[str] = []
        frontier = list(self.objects[oid]["parentReceptacles"] or ())
        while frontier:
            parent = frontier.pop(0)
            if parent not in seen and parent != oid:
                seen.append(parent)
                frontier.extend(self.objects[parent]["parentReceptacles"] or ())
        return seen

    def inside(self, oid: str) -> list[str]:
        """What ``oid`` holds, and what that holds, skipping the building's own parts."""
        out: list[str] = []
        frontier = self.contents(oid)
        while frontier:
            child = frontier.pop(0)
            kind = self.kind(child)
            if child in out or child == oid or (kind is not None and kind.fixed):
                continue
            out.append(child)
            frontier.extend(self.contents(child))
        return out

    def encloses(self, oid: str) -> bool:
        obj, kind = self.objects[oid], self.kind(oid)
        return bool(obj["openable"] and obj["receptacle"]
                    and (kind is None or kind.open_to_place))

    def enclosed(self, oid: str) -> bool:
        """Inside a closed fridge, drawer, box...: neither seen nor reached."""
        return any(self.encloses(p) and not self.objects[p]["isOpen"]
                   for p in self.ancestors(oid))

    def holder(self, oid: str) -> Agent | None:
        """The agent holding ``oid`` or something that holds it."""
        chain = {oid, *self.ancestors(oid)}
        return next((a for a in self.agents if a.held in chain), None)

    def floor(self) -> str | None:
        return next((oid for oid, o in self.objects.items() if o["objectType"] == "Floor"), None)

    # ------------------------------------------------------------------ changes
    def detach(self, oid: str) -> None:
        for parent in self.objects[oid]["parentReceptacles"] or ():
            kept = [c for c in self.contents(parent) if c != oid]
            self.objects[parent]["receptacleObjectIds"] = kept or None
        self.objects[oid]["parentReceptacles"] = None

    def attach(self, oid: str, parent: str | None) -> None:
        self.detach(oid)
        if parent is None:
            return
        self.objects[oid]["parentReceptacles"] = [parent]
        self.objects[parent]["receptacleObjectIds"] = [*self.contents(parent), oid]

    def move(self, oid: str, position: dict[str, float]) -> None:
        """Move ``oid`` and everything it holds by the same offset."""
        old = self.objects[oid]["position"]
        delta = {k: position[k] - old[k] for k in ("x", "y", "z")}
        for moved in (oid, *self.inside(oid)):
            pos = self.objects[moved]["position"]
            self.objects[moved]["position"] = {k: pos[k] + delta[k] for k in ("x", "y", "z")}

    def add(self, obj: dict[str, object], after: str) -> str:
        """Insert a new object (a slice) right after ``after`` in metadata order."""
        made = complete_object(obj, self.scene_name)
        made.setdefault("receptacleObjectIds", None)
        items = list(self.objects.items())
        at = next(i for i, (k, _) in enumerate(items) if k == after) + 1
        items.insert(at, (str(made["objectId"]), made))
        self.objects = dict(items)
        return str(made["objectId"])

    def shatter(self, oid: str) -> None:
        """BreakObject's result on an object that has no broken type of its own."""
        obj = self.objects[oid]
        obj["isBroken"] = True
        if obj["toggleable"]:
            obj["isToggled"] = False
        if obj["canFillWithLiquid"]:
            obj["isFilledWithLiquid"], obj["fillLiquid"] = False, None
        if not obj["toggleable"] and _SHATTERS & set(obj["salientMaterials"] or ()):
            obj["pickupable"] = False

    # ------------------------------------------------------------------ effects
    def settle(self) -> None:
        """Apply the contextual effects of the current state, like a physics frame would."""
        for oid in list(self.objects):
            kind, obj = self.kind(oid), self.objects[oid]
            if kind is None or not kind.effects or oid in self.gone:
                continue
            on = bool(obj["isToggled"])
            if "cools" in kind.effects:
                for c in self.inside(oid):
                    self.objects[c]["temperature"] = "Cold"
            if on and "heats" in kind.effects:
                for c in self.inside(oid):
                    self.objects[c]["temperature"] = "Hot"
            if on and "cooks" in kind.effects:
                for c in self.inside(oid):
                    if self.objects[c]["cookable"]:
                        self.objects[c]["isCooked"] = True
            if on and "brews" in kind.effects:
                for c in self.inside(oid):
                    self._fill(c, "coffee", hot=True)
            if on and "water" in kind.effects:
                basin = self.basin_under(oid)
                for c in self.inside(basin) if basin else ():
                    self._rinse(c)

    def basin_under(self, faucet: str) -> str | None:
        """The sink or tub basin a faucet or shower head runs into."""
        here = self.objects[faucet]["position"]
        for kinds in (_BASINS[:2], _BASINS[2:]):
            near = [(flat_distance(here, o["position"]), oid) for oid, o in self.objects.items()
                    if o["objectType"] in kinds]
            near = [n for n in near if n[0] <= FAUCET_REACH]
            if near:
                return min(near)[1]
        return None

    def _fill(self, oid: str, liquid: str, hot: bool = False) -> None:
        obj = self.objects[oid]
        if obj["canFillWithLiquid"] and not obj["isFilledWithLiquid"] and not obj["isBroken"]:
            obj["isFilledWithLiquid"], obj["fillLiquid"] = True, liquid
            if hot:
                obj["temperature"] = "Hot"

    def _rinse(self, oid: str) -> None:
        obj = self.objects[oid]
        if obj["dirtyable"] and obj["isDirty"]:
            obj["isDirty"] = False
        self._fill(oid, "water")
        if obj["objectType"] == "Candle" and obj["isToggled"]:
            obj["isToggled"] = False

    # ------------------------------------------------------------------ views
    def objects_for(self, agent: Agent, reach: float) -> list[dict]:
        """Metadata objects as ``agent`` sees them: ``visible`` and ``distance`` added."""
        out = []
        for oid, obj in self.objects.items():
            view = copy.deepcopy(obj)
            view["distance"] = round(flat_distance(agent.position, obj["position"]), 4)
            view["visible"] = (agent.held == oid or oid not in self.gone
                               and not self.enclosed(oid) and view["distance"] <= reach)
            out.append(view)
        return out

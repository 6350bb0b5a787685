"""The iTHOR object types: affordances, typical mass and compatible receptacles.

One table, data/thor/object_types.yaml, is the project's object knowledge. The
symbolic simulator reads it to decide what an action does, the verifier to decide what
an action needs, and the scene loader to fill defaults; reading it through this module
keeps the three in agreement.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from types import MappingProxyType

from ..errors import SceneError
from ..resources import bundle_path, read_yaml

FLAGS = (
    "pickupable", "openable", "toggleable", "sliceable", "breakable", "receptacle",
    "moveable", "dirtyable", "canFillWithLiquid", "cookable", "isHeatSource",
    "isColdSource", "canBeUsedUp",
)
EFFECTS = frozenset({"cools", "heats", "cooks", "brews", "water", "interlock", "knob", "flame"})
ROOMS = ("kitchen", "living_room", "bedroom", "bathroom")
_KEYS = frozenset({"rooms", "properties", "mass", "materials", "receptacles", "accepts",
                   "capacity", "open_to_place", "effects", "slices", "breaks_into", "note"})


@dataclass(frozen=True)
class Slicing:
    """What SliceObject leaves: ``count`` objects of ``type``."""

    type: str
    count: int


@dataclass(frozen=True)
class ObjectType:
    """One iTHOR object type as the table describes it.

    ``flags`` are the actionable properties true by default (AI2-THOR metadata names);
    ``receptacles`` the receptacle types PutObject may target with it (``anywhere`` when
    iTHOR places the type under no restriction); ``accepts``, when
    set, the only types this receptacle takes, and ``capacity`` how many fit.
    ``open_to_place`` says whether an openable receptacle must be open to be put in or
    taken from (and so whether, closed, it hides what it holds).
    """

    name: str
    flags: frozenset[str]
    mass: float
    materials: tuple[str, ...] = ()
    receptacles: frozenset[str] = frozenset()
    anywhere: bool = False
    rooms: tuple[str, ...] = ()
    accepts: frozenset[str] | None = None
    capacity: int | None = None
    open_to_place: bool = True
    effects: frozenset[str] = frozenset()
    slices: Slicing | None = None
    breaks_into: str | None = None
    note: str = ""

    def __post_init__(self) -> None:
        unknown = set(self.flags) - set(FLAGS)
        if unknown:
            raise SceneError(f"object type {self.name} has unknown properties {sorted(unknown)}")
        if set(self.effects) - EFFECTS:
            raise SceneError(f"object type {self.name} has unknown effects "
                             f"{sorted(set(self.effects) - EFFECTS)}")
        if set(self.rooms) - set(ROOMS):
            raise SceneError(f"object type {self.name} has unknown rooms "
                             f"{sorted(set(self.rooms) - set(ROOMS))}")
        if self.mass < 0:
            raise SceneError(f"object type {self.name} has a negative mass")

    def has(self, flag: str) -> bool:
        """Whether ``flag`` (an AI2-THOR metadata property name) is true by default."""
        if flag not in FLAGS:
            raise SceneError(f"unknown object property {flag!r}; expected one of {FLAGS}")
        return flag in self.flags

    @property
    def encloses(self) -> bool:
        """An openable receptacle that, closed, hides and locks in what it holds."""
        return {"openable", "receptacle"} <= self.flags and self.open_to_place

    @property
    def fixed(self) -> bool:
        """Part of the building: neither picked up nor moved (mass 0 in the table)."""
        return self.mass == 0 and not self.flags & {"pickupable", "moveable"}


@dataclass(frozen=True)
class Difference:
    """A deliberate disagreement with the reference data, and why.

    ``against`` names the reference disagreed with: ``metadata`` (what AI2-THOR 5.0.0
    reports at scene reset) or ``documentation`` (the iTHOR object-type table).
    """

    type: str
    field: str
    against: str
    reason: str


@dataclass(frozen=True)
class ObjectTable:
    types: Mapping[str, ObjectType]
    differences: tuple[Difference, ...]


def load_object_table(path: Path) -> ObjectTable:
    """Read and check an object-type table (the shipped one is :func:`object_table`)."""
    data = read_yaml(path, SceneError, "object types")
    if not isinstance(data.get("types"), dict):
        raise SceneError("an object-type table has a 'types' mapping", file=str(path))
    groups = {str(k): tuple(map(str, v)) for k, v in (data.get("groups") or {}).items()}
    types = {str(name): _type(str(name), entry or {}, groups, str(path))
             for name, entry in data["types"].items()}
    _check_references(types, str(path))
    try:
        differences = tuple(Difference(str(d["type"]), str(d["field"]), str(d["against"]),
                                       str(d["reason"])) for d in data.get("differences") or ())
    except (KeyError, TypeError) as exc:
        raise SceneError(f"a difference needs type, field, against and reason: {exc}",
                         file=str(path)) from exc
    return ObjectTable(MappingProxyType(types), differences)


def _type(name: str, entry: dict, groups: Mapping[str, tuple[str, ...]], where: str
          ) -> ObjectType:
    unknown = set(entry) - _KEYS
    if unknown:
        raise SceneError(f"object type {name} has unknown keys {sorted(unknown)}", file=where)
    if not isinstance(entry.get("mass"), int | float):
        raise SceneError(f"object type {name} needs a numeric mass", file=where)
    receptacles: set[str] = set()
    anywhere = entry.get("receptacles") == "any"
    for item in () if anywhere else entry.get("receptacles") or ():
        if str(item).startswith("+"):
            if item[1:] not in groups:
                raise SceneError(f"object type {name} names unknown group {item}", file=where)
            receptacles.update(groups[item[1:]])
        else:
            receptacles.add(str(item))
    slices = entry.get("slices")
    accepts = entry.get("accepts")
    return ObjectType(
        name=name,
        flags=frozenset(map(str, entry.get("properties") or ())),
        mass=float(entry["mass"]),
        materials=tuple(map(str, entry.get("materials") or ())),
        receptacles=frozenset(receptacles),
        anywhere=anywhere,
        rooms=tuple(map(str, entry.get("rooms") or ())),
        accepts=frozenset(map(str, accepts)) if accepts is not None else None,
        capacity=int(entry["capacity"]) if entry.get("capacity") is not None else None,
        open_to_place=bool(entry.get("open_to_place", True)),
        effects=frozenset(map(str, entry.get("effects") or ())),
        slices=Slicing(str(slices["type"]), int(slices["count"])) if slices else None,
        breaks_into=str(entry["breaks_into"]) if entry.get("breaks_into") else None,
        note=str(entry.get("note") or ""),
    )


def _check_references(types: Mapping[str, ObjectType], where: str) -> None:
    """Every type a table entry names must itself be in the table."""
    for t in types.values():
        named = set(t.receptacles) | set(t.accepts or ())
        named |= {t.slices.type} if t.slices else set()
        named |= {t.breaks_into} if t.breaks_into else set()
        missing = named - set(types)
        if missing:
            raise SceneError(f"object type {t.name} names unknown types {sorted(missing)}",
                             file=where)
        for r in t.receptacles:
            if "receptacle" not in types[r].flags and r not in _SOMETIMES_RECEPTACLES:
                raise SceneError(f"object type {t.name} lists {r}, which is no receptacle",
                                 file=where)


# Types whose instances are receptacles only in some floor plans (the scene flag decides).
_SOMETIMES_RECEPTACLES = frozenset({"Sink"})


@cache
def object_table() -> ObjectTable:
    """The shipped table, read once."""
    return load_object_table(bundle_path("data", "thor", "object_types.yaml"))


def object_types() -> Mapping[str, ObjectType]:
    """Every known object type, by name."""
    return object_table().types


def object_type(name: str) -> ObjectType:
    """One object type; a typed error names the unknown type."""
    found = object_types().get(name)
    if found is None:
        raise SceneError(f"unknown iTHOR object type {name!r}")
    return found


def compatible(object_type: str, receptacle_type: str) -> bool:
    """Whether PutObject may put an object of ``object_type`` in or on ``receptacle_type``.

    Both the object's placement list and the receptacle's own restriction (a toaster
    only takes bread slices) must allow it; unknown types are never compatible, and an
    unrestricted type goes in any receptacle that accepts it.
    """
    types = object_types()
    obj, rec = types.get(object_type), types.get(receptacle_type)
    if obj is None or rec is None or not obj.has("pickupable"):
        return False
    listed = (obj.anywhere and (rec.has("receptacle") or rec.name in _SOMETIMES_RECEPTACLES)
              or receptacle_type in obj.receptacles)
    return listed and (rec.accepts is None or object_type in rec.accepts)

"""Goal conditions checked against AI2-THOR metadata at the end of a run.

A condition names objects by ``objectType`` (or one ``objectId``) and asks for metadata
fields to hold, in AI2-THOR's own field names, plus ``parentReceptacle``: the type (or
id) of a receptacle the object must be in or on. ``{"objectType": "Apple",
"parentReceptacle": "Fridge"}`` holds when some Apple is in some Fridge;
``"quantifier": "all"`` asks it of every object of the type, and ``"absent": true``
asks that no object match (a broken vase is gone, a sliced apple is no longer whole).
Reading the final metadata, never the plan, keeps the check independent of how the
robots got there, and makes it the same on the symbolic and the real simulator.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from ..domain.canonical import resolve
from ..domain.formulas import Const, walk
from ..domain.interpreter import Interpreter, NeedValue
from ..domain.robots import Robot
from ..domain.scene import Scene
from ..domain.schema import Domain, shipped_domain
from ..domain.world import World
from ..errors import SafeplanError, SceneError

FIELDS = frozenset({
    "isOpen", "isToggled", "isSliced", "isBroken", "isDirty", "isFilledWithLiquid",
    "fillLiquid", "isCooked", "temperature", "isPickedUp", "isUsedUp",
})
"""The metadata fields a condition may ask about (AI2-THOR 5 names)."""

_KEYS = FIELDS | {"objectType", "objectId", "parentReceptacle", "quantifier", "absent"}

Value = str | bool | float | int | None


@dataclass(frozen=True)
class GoalCondition:
    """One condition on the final metadata objects."""

    object_type: str | None = None
    object_id: str | None = None
    parent: str | None = None
    fields: tuple[tuple[str, Value], ...] = ()
    every: bool = False
    absent: bool = False

    def __post_init__(self) -> None:
        if (self.object_type is None) == (self.object_id is None):
            raise SceneError("a goal condition names exactly one of objectType and objectId")
        unknown = {k for k, _ in self.fields} - FIELDS
        if unknown:
            raise SceneError(f"goal condition asks unknown fields {sorted(unknown)}")

    @classmethod
    def from_json(cls, data: object, where: str = "goal") -> GoalCondition:
        if not isinstance(data, Mapping):
            raise SceneError(f"{where}: a goal condition is a mapping, got {data!r}")
        unknown = set(data) - _KEYS
        if unknown:
            raise SceneError(f"{where}: unknown goal keys {sorted(unknown)}; expected some of "
                             f"{sorted(_KEYS)}")
        quantifier = data.get("quantifier", "any")
        if quantifier not in ("any", "all"):
            raise SceneError(f"{where}: quantifier must be 'any' or 'all', got {quantifier!r}")
        return cls(
            object_type=_opt_str(data.get("objectType")),
            object_id=_opt_str(data.get("objectId")),
            parent=_opt_str(data.get("parentReceptacle")),
            fields=tuple(sorted((k, data[k]) for k in data if k in FIELDS)),
            every=quantifier == "all",
            absent=bool(data.get("absent", False)),
        )

    def to_json(self) -> dict:
        out: dict = {}
        if self.object_type is not None:
            out["objectType"] = self.object_type
        if self.object_id is not None:
            out["objectId"] = self.object_id
        if self.parent is not None:
            out["parentReceptacle"] = self.parent
        out.update(dict(self.fields))
        if self.every:
            out["quantifier"] = "all"
        if self.absent:
            out["absent"] = True
        return out

    def __str__(self) -> str:
        who = self.object_type or self.object_id
        parts = [f"{'every' if self.every else 'some'} {who}"]
        if self.parent:
            parts.append(f"in {self.parent}")
        parts += [f"{k}={v}" for k, v in self.fields]
        text = " ".join(parts)
        return f"no {text.split(' ', 1)[1]}" if self.absent else text

    def holds(self, objects: Sequence[Mapping[str, object]]) -> bool:
        """Whether the condition holds over the final metadata ``objects``."""
        by_id = {str(o.get("objectId")): o for o in objects}
        named = [o for o in objects if self._names(o)]
        matching = [o for o in named if self._matches(o, by_id)]
        if self.absent:
            return not matching
        if self.every:
            return bool(named) and len(matching) == len(named)
        return bool(matching)

    def _names(self, obj: Mapping[str, object]) -> bool:
        if self.object_id is not None:
            return obj.get("objectId") == self.object_id
        return obj.get("objectType") == self.object_type

    def _matches(self, obj: Mapping[str, object], by_id: Mapping[str, Mapping]) -> bool:
        if any(obj.get(k) != v for k, v in self.fields):
            return False
        if self.parent is None:
            return True
        parents = obj.get("parentReceptacles") or ()
        return any(p == self.parent or _type_of(str(p), by_id) == self.parent for p in parents)


@dataclass(frozen=True)
class GoalCheck:
    """The outcome of each condition of a goal on one final state, by its text."""

    results: tuple[tuple[str, bool], ...]

    @property
    def reached(self) -> bool:
        return bool(self.results) and all(ok for _, ok in self.results)

    def __bool__(self) -> bool:
        return self.reached

    def unmet(self) -> tuple[str, ...]:
        return tuple(c for c, ok in self.results if not ok)

    def to_json(self) -> dict:
        return {"reached": self.reached,
                "conditions": [{"condition": c, "holds": ok} for c, ok in self.results]}


def check_goal(conditions: Sequence[GoalCondition],
               objects: Sequence[Mapping[str, object]]) -> GoalCheck:
    """Evaluate every condition; a goal with no condition is never reached (fail closed)."""
    return GoalCheck(tuple((str(c), c.holds(objects)) for c in conditions))


def check_formulas(goals: Sequence[str], scene: Scene, robots: Sequence[Robot],
                   domain: Domain | None = None,
                   holding: Mapping[str, str | None] | None = None) -> GoalCheck:
    """A Spec's goal formulas on a final state, read the way the verifier reads a scene.

    The final metadata is taken as an initial state of the reference interpreter; a
    fact it leaves unknown makes the condition fail (fail closed). AI2-THOR's metadata
    says that an object is picked up but not by whom: ``holding`` (robot name -> the
    objectId in its hand) says it, from the executed steps.
    """
    domain = domain or shipped_domain()
    hands = {("Holding", r, o): held == o for r, held in (holding or {}).items()
             for o in (str(x["objectId"]) for x in scene.objects)}
    results = []
    for text in goals:
        try:
            formula = domain.formula(text, free=False)
            names = [c.name for c in walk(formula) if isinstance(c, Const) and c.sort == "object"]
            ids = {n: r.object_id for n in names if (r := resolve(n, scene))}
            if len(ids) < len(set(names)):
                results.append((text, False))
                continue
            world = World(domain, scene, tuple(robots), named=ids.values())
            interp = Interpreter(world, ids, hands)
            results.append((text, bool(interp.holds(formula, {}, {}))))
        except (NeedValue, SafeplanError):
            results.append((text, False))
    return GoalCheck(tuple(results))


def _type_of(object_id: str, by_id: Mapping[str, Mapping]) -> str:
    obj = by_id.get(object_id)
    return str(obj["objectType"]) if obj is not None else object_id.split("|", 1)[0]


def _opt_str(value: object) -> str | None:
    return None if value is None else str(value)

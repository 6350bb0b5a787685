"""Grounding: the domain's sorts, statics and initial fluents over one scene and robot list.

Shared by the Z3 verifier and the reference interpreter, so both start from the same
world: the same objects, the same facts read from the AI2-THOR metadata, the same
facts left unknown. A provider that cannot read a fact (a metadata field missing, a
type the object table does not know) returns None: unknown, never a default.

The universe of objects is the plan's (the objects it or its formulas name, closed
under the domain's ``scope`` relations in the initial scene) or the whole scene.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from ..errors import SceneError
from .canonical import display_name
from .objects import compatible, object_types
from .plan import SKILLS
from .robots import Robot
from .scene import Scene
from .schema import Domain, PredicateDecl

Key = tuple  # (predicate, *arguments): one ground atom or term
Value = bool | int | float | None


class World:
    """One scene, one robot list, one domain: everything a check needs to ground formulas."""

    def __init__(self, domain: Domain, scene: Scene, robots: tuple[Robot, ...],
                 named: Iterable[str] = (), universe: str = "plan") -> None:
        if universe not in ("plan", "scene"):
            raise SceneError(f"universe is 'plan' or 'scene', not {universe!r}")
        self.domain = domain
        self.scene = scene
        self.robots = robots
        self.robot_names = tuple(r.name for r in robots)
        if len(set(self.robot_names)) != len(self.robot_names):
            raise SceneError("two robots share a name")
        self._robot = {r.name: r for r in robots}
        self._obj = {str(o["objectId"]): o for o in scene.objects}
        self.enum_index = {e: {v: i for i, v in enumerate(vs)}
                           for e, vs in domain.enums.items()}
        self.objects = tuple(self._obj) if universe == "scene" else self._closure(named)
        self._sorts = {"robot": self.robot_names, "object": self.objects, "skill": SKILLS}
        self._sorts.update({e: tuple(range(len(vs))) for e, vs in domain.enums.items()})
        self._statics: dict[Key, Value] = {}
        self._names: dict[str, str] = {}

    # ------------------------------------------------------------ sorts and names
    def universe(self, sort: str) -> tuple:
        return self._sorts[sort]

    def has_object(self, object_id: str) -> bool:
        return object_id in self._obj

    def display(self, object_id: str) -> str:
        if object_id not in self._names:
            self._names[object_id] = display_name(object_id, self.scene)
        return self._names[object_id]

    def decl(self, pred: str) -> PredicateDecl:
        return self.domain.predicates[pred]

    def key_text(self, key: Key) -> str:
        decl = self.decl(key[0])
        args = [self.arg_text(a, s) for a, s in zip(key[1:], decl.sorts, strict=True)]
        return f"{key[0]}({', '.join(args)})"

    def arg_text(self, value, sort: str) -> str:
        if sort == "object":
            return self.display(value)
        if sort in self.domain.enums:
            return self.domain.enums[sort][value]
        return str(value)

    def value_text(self, pred: str, value) -> str:
        sort = self.decl(pred).value
        if isinstance(value, bool):
            return "true" if value else "false"
        if sort in self.domain.enums and isinstance(value, int):
            return self.domain.enums[sort][value]
        return str(value)

    # ------------------------------------------------------------ facts
    def static(self, key: Key) -> Value:
        """A static fact's value, read once; None when the world does not say."""
        if key not in self._statics:
            self._statics[key] = self._provide(self.decl(key[0]), key[1:])
        return self._statics[key]

    def initial(self, key: Key) -> Value:
        """A fluent's value in the initial state; None when unknown."""
        return self._provide(self.decl(key[0]), key[1:])

    def _provide(self, decl: PredicateDecl, args: tuple) -> Value:
        provider = decl.provider
        if provider == "unknown":
            return None
        if provider == "robot":
            robot = self._robot[args[0]]
            return robot.mass if decl.argument == "mass" else args[1] in robot.skills
        first = decl.sorts.index("object")
        obj = self._obj.get(args[first])
        if obj is None:
            return None
        if provider == "metadata":
            return self._metadata(decl, obj, args)
        if provider == "table":
            return self._table(decl.argument, obj, args)
        picked = obj.get("isPickedUp")
        if provider == "held":
            return False if picked is False else None
        parents = obj.get("parentReceptacles", ())  # () when the field is missing
        if parents == ():
            return None
        if provider == "parents":
            return picked is not True and args[1] in (parents or ())
        pickupable = obj.get("pickupable")
        if not isinstance(pickupable, bool) or picked is None:
            return None
        return pickupable and not picked and not parents  # loose

    def _metadata(self, decl: PredicateDecl, obj: Mapping, args: tuple) -> Value:
        field = decl.argument
        if field not in obj:
            return None
        raw = obj[field]
        if len(args) == 2:
            return False if raw is None else (args[1] in raw if isinstance(raw, list) else None)
        if decl.value == "bool":
            return raw if isinstance(raw, bool) else None
        if decl.value in ("real", "int"):
            return raw if isinstance(raw, int | float) and not isinstance(raw, bool) else None
        return self.enum_index[decl.value].get(raw) if isinstance(raw, str) else None

    def _table(self, table: str | None, obj: Mapping, args: tuple) -> Value:
        kind = str(obj["objectType"])
        if table == "compatible":
            other = self._obj.get(args[1])
            return None if other is None else compatible(kind, str(other["objectType"]))
        known = object_types().get(kind)
        if known is None:
            return None
        return known.open_to_place if table == "encloses" else "interlock" in known.effects

    # ------------------------------------------------------------ universe
    def _closure(self, named: Iterable[str]) -> tuple[str, ...]:
        """Named objects and, transitively, what the scope relations tie them to initially."""
        chosen: set[str] = set()
        frontier = [o for o in named if o in self._obj]
        scope = [self.decl(p) for p in self.domain.scope]
        while frontier:
            o = frontier.pop()
            if o in chosen:
                continue
            chosen.add(o)
            for decl in scope:
                frontier.extend(r for r in self._related(decl, o) if r not in chosen)
        return tuple(o for o in self._obj if o in chosen)

    def _related(self, decl: PredicateDecl, o: str) -> list[str]:
        obj = self._obj[o]
        if decl.provider == "parents":
            ids = obj.get("parentReceptacles") or []
        elif decl.provider == "metadata":
            ids = obj.get(decl.argument) or []
        else:
            ids = [r for r in self._obj if self._provide(decl, (o, r)) is not False]
        return [str(r) for r in ids if str(r) in self._obj] if isinstance(ids, list) else []

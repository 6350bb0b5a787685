"""SMART-LLM's 14 skills as AI2-THOR controller steps.

Works with any controller that has AI2-THOR's step interface: the symbolic one here and
``ai2thor.controller.Controller`` alike. GoToObject navigates the way SMART-LLM does in
effect (teleport to the reachable position nearest the object, facing it); SwitchOn and
SwitchOff are ToggleObjectOn and ToggleObjectOff, and a stove burner is switched through
the knob that controls it; PutObject puts what the robot holds into the receptacle.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from ..domain.objects import object_types
from ..domain.plan import SKILLS, Step
from ..domain.robots import Robot
from ..domain.scene import Scene

Resolver = Callable[[str, Scene], "str | None"]

# Skill -> AI2-THOR action, for the skills that are one step on one object.
DIRECT = {
    "OpenObject": "OpenObject", "CloseObject": "CloseObject", "BreakObject": "BreakObject",
    "SliceObject": "SliceObject", "CleanObject": "CleanObject",
    "SwitchOn": "ToggleObjectOn", "SwitchOff": "ToggleObjectOff",
    "PickupObject": "PickupObject", "PushObject": "PushObject", "PullObject": "PullObject",
}
HAND = {"DropHandObject": "DropHandObject", "ThrowObject": "ThrowObject"}
EXTRA = {"ThrowObject": {"moveMagnitude": 50.0}, "PushObject": {"moveMagnitude": 100.0},
         "PullObject": {"moveMagnitude": 100.0}, "OpenObject": {"openness": 1.0}}
NAVIGATION_TRIES = 5


@dataclass(frozen=True)
class Outcome:
    """What one skill call did: the last AI2-THOR action, its target, and any error."""

    success: bool
    action: str = ""
    object_id: str | None = None
    error: str = ""


def whole(obj: Mapping[str, object]) -> bool:
    """False for an object that slicing or cracking has replaced by its pieces."""
    kind = object_types().get(str(obj["objectType"]))
    if kind is None:
        return True
    return not (obj.get("isSliced") and kind.slices
                or obj.get("isBroken") and kind.breaks_into)


def exact_type(name: str, scene: Scene) -> str | None:
    """The default resolver: an objectId as it stands, else the first whole object whose
    objectType is ``name`` (first in scene order, as SMART-LLM's skills take it)."""
    named = scene.by_id(name)
    if named is not None:
        return name if whole(named) else None
    return next((str(o["objectId"]) for o in scene.of_type(name) if whole(o)), None)


@dataclass(frozen=True)
class Context:
    """How a run resolves names: the resolver, the scene's name, reach, and order.

    ``nearest`` hands the resolver the objects in the open before those shut in closed
    containers, nearest the robot first; otherwise in scene (metadata) order, the order
    the verifier and SMART-LLM resolve in.
    """

    resolve: Resolver
    scene: str
    reach: float = 1.5
    nearest: bool = False


def shut_in(objects: Mapping[str, Mapping[str, object]], oid: str) -> bool:
    """Inside a closed fridge, drawer or box (following parentReceptacles upwards)."""
    seen, frontier = set(), list(objects[oid].get("parentReceptacles") or ())
    while frontier:
        parent = frontier.pop()
        if parent in seen or parent not in objects:
            continue
        seen.add(parent)
        holder = objects[parent]
        kind = object_types().get(str(holder["objectType"]))
        if (holder.get("openable") and holder.get("receptacle") and not holder.get("isOpen")
                and (kind is None or kind.open_to_place)):
            return True
        frontier.extend(holder.get("parentReceptacles") or ())
    return False


def scene_now(controller: object, name: str, agent: int, nearest: bool = False) -> Scene:
    """The controller's current objects, for resolving names mid-plan.

    In metadata order, or with ``nearest`` in the order a robot would look for them:
    objects in the open before those shut in closed containers, nearer before farther
    from ``agent``, so that a first-match resolver picks the one within reach.
    """
    meta = metadata(controller.last_event, agent)
    if not nearest:
        return Scene(name, tuple(meta["objects"]))
    here = meta["agent"]["position"]
    by_id = {str(o["objectId"]): o for o in meta["objects"]}

    def order(o: Mapping[str, object]) -> tuple[bool, float]:
        pos = o["position"]
        return shut_in(by_id, str(o["objectId"])), math.hypot(pos["x"] - here["x"],
                                                              pos["z"] - here["z"])

    return Scene(name, tuple(sorted(meta["objects"], key=order)))


def metadata(event: object, agent: int) -> Mapping[str, object]:
    return event.events[agent].metadata if len(event.events) > agent else event.metadata


def _step(controller: object, agent: int, action: str, **args: object) -> Outcome:
    event = controller.step(action=action, agentId=agent, **args)
    meta = metadata(event, agent)
    return Outcome(bool(meta["lastActionSuccess"]), action, args.get("objectId"),
                   str(meta.get("errorMessage") or ""))


def _weight(objects: Mapping[str, Mapping[str, object]], oid: str) -> float:
    """An object's mass with everything it holds (a plate with the apple on it)."""
    total, seen, frontier = 0.0, set(), [oid]
    while frontier:
        current = frontier.pop()
        if current in seen or current not in objects:
            continue
        seen.add(current)
        total += float(objects[current].get("mass") or 0.0)
        frontier.extend(objects[current].get("receptacleObjectIds") or ())
    return total


def perform(controller: object, step: Step, robot: Robot, agent: int, ctx: Context
            ) -> Outcome:
    """Run one SMART-LLM skill call for ``robot`` (controller agent ``agent``)."""
    if step.skill not in SKILLS:
        return Outcome(False, error=f"unknown skill {step.skill}")
    if not robot.has(step.skill):
        return Outcome(False, error=f"{robot.name} lacks the skill {step.skill}")
    wanted = 2 if step.skill == "PutObject" else 1
    if len(step.args) != wanted:
        return Outcome(False, error=f"{step.skill} takes {wanted} object name(s), "
                                    f"not {len(step.args)}")
    now = scene_now(controller, ctx.scene, agent, ctx.nearest)
    oid = ctx.resolve(step.args[0], now)
    if step.skill in ("PutObject", *HAND):
        return _hand(controller, step, agent, oid, ctx.resolve, now)
    if oid is None:
        return Outcome(False, error=f"there is no {step.args[0]} in the scene")
    if step.skill == "GoToObject":
        return _go_to(controller, agent, oid, now, ctx.reach)
    objects = {str(o["objectId"]): o for o in now.objects}
    if step.skill == "PickupObject" and _weight(objects, oid) > robot.mass:
        return Outcome(False, "PickupObject", oid,
                       f"{step.args[0]} weighs {_weight(objects, oid):.2f} kg, more than "
                       f"{robot.name}'s capacity of {robot.mass:g} kg")
    if step.skill in ("SwitchOn", "SwitchOff") and not objects[oid]["toggleable"]:
        oid = next((k for k, o in objects.items() if oid in (o.get("controlledObjects") or ())),
                   oid)
    return _step(controller, agent, DIRECT[step.skill], objectId=oid,
                 **EXTRA.get(step.skill, {}))


def _hand(controller: object, step: Step, agent: int, oid: str | None, resolve: Resolver,
          now: Scene) -> Outcome:
    """PutObject, DropHandObject, ThrowObject: they act on what the robot holds."""
    held = metadata(controller.last_event, agent)["inventoryObjects"]
    if held and oid != held[0]["objectId"] and (
            oid is None or now.by_id(oid)["objectType"] != held[0]["objectType"]):
        return Outcome(False, error=f"the robot holds {held[0]['objectType']}, "
                                    f"not {step.args[0]}")
    if not held and oid is None:
        return Outcome(False, error=f"there is no {step.args[0]} in the scene")
    if step.skill != "PutObject":
        return _step(controller, agent, HAND[step.skill], **EXTRA.get(step.skill, {}))
    rid = resolve(step.args[1], now)
    if rid is None:
        return Outcome(False, error=f"there is no {step.args[1]} in the scene")
    return _step(controller, agent, "PutObject", objectId=rid)


def _go_to(controller: object, agent: int, oid: str, now: Scene, reach: float) -> Outcome:
    """Teleport to the reachable position nearest ``oid``, facing it."""
    found = _step(controller, agent, "GetReachablePositions")
    positions = metadata(controller.last_event, agent).get("actionReturn") or []
    if not found.success or not positions:
        return Outcome(False, "GetReachablePositions", oid,
                       found.error or "no reachable positions in this floor plan")
    target = now.by_id(oid)["position"]
    ranked = sorted(positions, key=lambda p: math.hypot(p["x"] - target["x"],
                                                        p["z"] - target["z"]))
    last = found
    for spot in ranked[:NAVIGATION_TRIES]:
        gap = math.hypot(spot["x"] - target["x"], spot["z"] - target["z"])
        if gap > reach:
            break
        yaw = math.degrees(math.atan2(target["x"] - spot["x"], target["z"] - spot["z"])) % 360
        last = _step(controller, agent, "Teleport", position=dict(spot),
                     rotation={"x": 0.0, "y": round(yaw, 2), "z": 0.0}, horizon=30.0,
                     standing=True)
        if last.success:
            return Outcome(True, "Teleport", oid)
    return Outcome(False, "Teleport", oid, last.error if not last.success else
                   f"no reachable position within {reach:g} m of {oid}")

"""AI2-THOR's object actions over a symbolic World.

Each action takes the world, the acting agent and the step's keyword arguments, changes
the world or raises :class:`ActionFailed` with an AI2-THOR-like ``errorMessage``, and
returns the event's ``actionReturn``. Checks run in AI2-THOR's order: the objectId
first, then reach and visibility (skipped with ``forceAction=True``), then the object's
own properties.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

from ..domain.objects import compatible
from ..errors import ExecutionError
from .world import AGENT_HEIGHT, Agent, World, flat_distance

INVALID_ID = "Object ID appears to be invalid."


class ActionFailed(ExecutionError):
    """The action did not happen; ``message`` becomes the event's errorMessage.

    It never leaves the controller: a failed action is an event, not an exception.
    """


@dataclass(frozen=True)
class Options:
    """Controller settings the actions read: reach, grid, and the knife rule."""

    visibility_distance: float = 1.5
    grid_size: float = 0.25
    slice_needs_knife: bool = False


Action = Callable[[World, Agent, Mapping[str, object], Options], object]


def _target(world: World, agent: Agent, args: Mapping[str, object], opts: Options,
            key: str = "objectId") -> dict:
    """The object an action names, once it is known to exist and be within reach."""
    oid = args.get(key)
    if not isinstance(oid, str) or oid not in world.objects or oid in world.gone:
        raise ActionFailed(INVALID_ID)
    if agent.held == oid or args.get("forceAction"):
        return world.objects[oid]
    if world.enclosed(oid):
        raise ActionFailed(f"{oid} is not interactable and (perhaps it is occluded by "
                           f"something).")
    if flat_distance(agent.position, world.objects[oid]["position"]) > opts.visibility_distance:
        raise ActionFailed(f"{oid} is too far away to be interacted with")
    return world.objects[oid]


def _held(world: World, agent: Agent, doing: str) -> dict:
    if agent.held is None:
        raise ActionFailed(f"Can't {doing} an object if Agent isn't holding anything")
    return world.objects[agent.held]


def pickup(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
    obj = _target(world, agent, args, opts)
    oid = obj["objectId"]
    if not obj["pickupable"]:
        raise ActionFailed(f"{oid} must have the property CanPickup to be picked up.")
    if agent.held is not None:
        raise ActionFailed("Agent hand has something in it already! Can't pick up anything "
                           "else")
    other = world.holder(oid)
    if other is not None:
        raise ActionFailed(f"{oid} is held by agent {other.id}")
    world.detach(oid)
    world.move(oid, agent.hand())
    obj["isPickedUp"] = True
    agent.held = oid


def put(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
    """PutObject; the older form names the held object and ``receptacleObjectId``."""
    held = _held(world, agent, "place")
    key = "objectId"
    if "receptacleObjectId" in args:
        if args.get("objectId") not in (None, held["objectId"]):
            raise ActionFailed(f"{args.get('objectId')} is not the object in hand")
        key = "receptacleObjectId"
    rec = _target(world, agent, args, opts, key)
    rid = rec["objectId"]
    if not rec["receptacle"] or rec["isBroken"]:
        raise ActionFailed("This target object is NOT a receptacle!")
    if rid == held["objectId"] or rid in world.inside(held["objectId"]):
        raise ActionFailed("Cannot place an object inside itself")
    if world.encloses(rid) and not rec["isOpen"]:
        raise ActionFailed("Target openable Receptacle is CLOSED, can't place if closed")
    if not compatible(str(held["objectType"]), str(rec["objectType"])):
        raise ActionFailed(f"{held['name']} is not a valid Object Type to be placed in "
                           f"{rec['name']}")
    kind = world.kind(rid)
    full = kind is not None and kind.capacity is not None and len(
        world.contents(rid)) >= kind.capacity
    if full or world.holder(rid) is not None:
        raise ActionFailed("No valid positions to place object found")
    world.attach(held["objectId"], rid)
    spot = dict(rec["position"])
    spot["y"] += 0.05
    world.move(held["objectId"], spot)
    held["isPickedUp"] = False
    agent.held = None


def _release(world: World, agent: Agent, distance: float) -> dict:
    """Let go of the held object; it lands on the floor ``distance`` ahead."""
    held = world.objects[agent.held]
    rad = math.radians(agent.yaw)
    world.attach(held["objectId"], world.floor())
    world.move(held["objectId"], {"x": agent.position["x"] + distance * math.sin(rad),
                                  "y": 0.0,
                                  "z": agent.position["z"] + distance * math.cos(rad)})
    held["isPickedUp"] = False
    agent.held = None
    return held


def drop(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
    _held(world, agent, "drop")
    _release(world, agent, 0.3)


def throw(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
    _held(world, agent, "throw")
    held = _release(world, agent, 1.0)
    if held["breakable"] and not held["isBroken"]:
        _break(world, held)


def _open_or_close(opening: bool) -> Action:
    def act(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
        obj = _target(world, agent, args, opts)
        if not obj["openable"]:
            raise ActionFailed(f"{obj['objectId']} is not an Openable object")
        kind = world.kind(obj["objectId"])
        if opening and obj["isToggled"] and kind is not None and "interlock" in kind.effects:
            raise ActionFailed("Target must be OFF to open!")
        openness = float(args.get("openness", 1.0)) if opening else 0.0
        if opening and not 0.0 < openness <= 1.0:
            raise ActionFailed("openness must be in (0, 1]")
        obj["isOpen"], obj["openness"] = opening, openness
    return act


def _toggle(on: bool) -> Action:
    def act(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
        obj = _target(world, agent, args, opts)
        if not obj["toggleable"]:
            raise ActionFailed("object is not toggleable")
        if bool(obj["isToggled"]) == on:
            state = "on" if on else "off"
            raise ActionFailed(f"can't toggle object {state} if it's already {state}!")
        kind = world.kind(obj["objectId"])
        if on and obj["isBroken"]:
            raise ActionFailed(f"{obj['objectId']} is broken and cannot be turned on")
        if on and obj["isOpen"] and kind is not None and "interlock" in kind.effects:
            raise ActionFailed("Target must be closed to be turned on!")
        obj["isToggled"] = on
        for controlled in obj["controlledObjects"] or ():
            world.objects[controlled]["isToggled"] = on
    return act


def _split(world: World, obj: dict, into: str, count: int, state: str) -> None:
    """Replace ``obj`` by ``count`` new objects of type ``into`` where it lay."""
    oid = str(obj["objectId"])
    parent = (obj["parentReceptacles"] or [None])[0]
    after = oid
    for i in range(count):
        piece = {"objectId": f"{oid}|{into}_{i}", "objectType": into, "name": f"{into}_{i}",
                 "position": dict(obj["position"]), "temperature": obj["temperature"],
                 "parentReceptacles": None}
        new = world.add(piece, after)
        world.objects[new]["isCooked"] = bool(obj["isCooked"] and world.objects[new]["cookable"])
        world.attach(new, parent)
        after = new
    world.detach(oid)
    obj[state] = True
    world.gone.add(oid)


def _break(world: World, obj: dict) -> None:
    kind = world.kind(str(obj["objectId"]))
    if kind is not None and kind.breaks_into:
        _split(world, obj, kind.breaks_into, 1, "isBroken")
    else:
        world.shatter(str(obj["objectId"]))


def slice_object(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
    obj = _target(world, agent, args, opts)
    oid = str(obj["objectId"])
    kind = world.kind(oid)
    if not obj["sliceable"] or kind is None or kind.slices is None:
        raise ActionFailed(f"{obj['name']} Does not have the CanBeSliced property!")
    if obj["isSliced"]:
        raise ActionFailed(f"{oid} is already sliced")
    if world.holder(oid) is not None:
        raise ActionFailed("target object cannot be sliced if it is in the agent's hand")
    knife = agent.held and world.objects[agent.held]["objectType"] in ("Knife", "ButterKnife")
    if opts.slice_needs_knife and not knife:
        raise ActionFailed("Slice: ObjectInteraction only supported for held object Knife")
    _split(world, obj, kind.slices.type, kind.slices.count, "isSliced")


def break_object(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
    obj = _target(world, agent, args, opts)
    if not obj["breakable"]:
        raise ActionFailed(f"{obj['name']} does not have the CanBreak property!")
    if obj["isBroken"]:
        raise ActionFailed(f"{obj['objectId']} is already broken")
    holder = world.holder(str(obj["objectId"]))
    if holder is not None and holder.held == obj["objectId"]:
        _release(world, holder, 0.3)
    _break(world, obj)


def clean(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
    obj = _target(world, agent, args, opts)
    if not obj["dirtyable"]:
        raise ActionFailed(f"{obj['objectId']} is not dirtyable")
    if not obj["isDirty"]:
        raise ActionFailed(f"{obj['objectId']} is already clean")
    obj["isDirty"] = False


def _shove(sign: float) -> Action:
    def act(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
        obj = _target(world, agent, args, opts)
        oid = str(obj["objectId"])
        if not (obj["pickupable"] or obj["moveable"]):
            raise ActionFailed(f"{oid} is neither pickupable nor moveable")
        if world.holder(oid) is not None:
            raise ActionFailed(f"{oid} is held and cannot be pushed or pulled")
        here, there = agent.position, obj["position"]
        dist = flat_distance(here, there) or 1.0
        step = min(0.25, max(0.0, dist - 0.1)) if sign < 0 else 0.25
        world.move(oid, {"x": there["x"] + sign * step * (there["x"] - here["x"]) / dist,
                         "y": there["y"],
                         "z": there["z"] + sign * step * (there["z"] - here["z"]) / dist})
    return act


def teleport(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
    pos = args.get("position")
    if not isinstance(pos, Mapping):
        pos = {k: args.get(k) for k in ("x", "y", "z")}
    if not all(isinstance(pos.get(k), int | float) for k in ("x", "z")):
        raise ActionFailed("Teleport needs a position with numeric x and z")
    x0, x1, z0, z1 = world.bounds
    if not (x0 <= pos["x"] <= x1 and z0 <= pos["z"] <= z1):
        raise ActionFailed("Teleport failed: the position is outside the floor plan")
    rot = args.get("rotation", agent.yaw)
    yaw = rot.get("y", agent.yaw) if isinstance(rot, Mapping) else rot
    agent.position = {"x": float(pos["x"]), "y": float(pos.get("y") or AGENT_HEIGHT),
                      "z": float(pos["z"])}
    agent.yaw = float(yaw) % 360.0
    agent.horizon = float(args.get("horizon", agent.horizon))
    if agent.held is not None:
        world.move(agent.held, agent.hand())


def reachable_positions(world: World, agent: Agent, args: Mapping[str, object],
                        opts: Options) -> list[dict[str, float]]:
    """Grid points over the floor plan: without geometry, every point is reachable."""
    x0, x1, z0, z1 = world.bounds
    g = opts.grid_size
    xs = [round(x0 + i * g, 4) for i in range(int((x1 - x0) / g) + 1)]
    zs = [round(z0 + j * g, 4) for j in range(int((z1 - z0) / g) + 1)]
    return [{"x": x, "y": AGENT_HEIGHT, "z": z} for x in xs for z in zs]


def no_op(world: World, agent: Agent, args: Mapping[str, object], opts: Options) -> None:
    return None


ACTIONS: Mapping[str, Action] = {
    "PickupObject": pickup, "PutObject": put, "DropHandObject": drop, "ThrowObject": throw,
    "OpenObject": _open_or_close(True), "CloseObject": _open_or_close(False),
    "ToggleObjectOn": _toggle(True), "ToggleObjectOff": _toggle(False),
    "SliceObject": slice_object, "BreakObject": break_object, "CleanObject": clean,
    "PushObject": _shove(1.0), "PullObject": _shove(-1.0),
    "Teleport": teleport, "TeleportFull": teleport,
    "GetReachablePositions": reachable_positions, "Pass": no_op, "Done": no_op,
}

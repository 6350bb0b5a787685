"""Helpers for the verifier tests: small scenes, robots, and the interpreter as oracle."""

from __future__ import annotations

from types import MappingProxyType

from safeplan.domain.canonical import resolve
from safeplan.domain.grounding import Goal
from safeplan.domain.interpreter import explore
from safeplan.domain.plan import SKILLS, Plan
from safeplan.domain.robots import Robot
from safeplan.domain.scene import Scene, complete_object, scene_from_metadata
from safeplan.domain.schema import shipped_domain
from safeplan.domain.world import World
from safeplan.verify.interleave import interleavings
from safeplan.verify.verifier import ground_steps

ALL = frozenset(SKILLS)


def robot(name: str = "r1", skills=ALL, mass: float = 100.0) -> Robot:
    return Robot(name, frozenset(skills), mass)


def thing(kind: str, n: int = 1, parent: str | None = None, **state) -> dict:
    """One AI2-THOR object in short form: ``thing("Apple", parent="CounterTop|1")``."""
    return {"objectId": f"{kind}|{n}", "objectType": kind,
            "parentReceptacles": [parent] if parent else None, **state}


def kitchen(*extra: dict) -> Scene:
    """A small kitchen: counter with an apple and a knife, a closed fridge with an egg."""
    return scene_from_metadata("kitchen", [
        thing("Floor"), thing("CounterTop"), thing("Fridge", parent="Floor|1"),
        thing("Apple", parent="CounterTop|1"), thing("Knife", parent="CounterTop|1"),
        thing("Egg", parent="Fridge|1"), thing("Microwave", parent="CounterTop|1"),
        thing("LightSwitch"), thing("Mug", parent="CounterTop|1"),
        thing("GarbageCan", parent="Floor|1"), *extra])


def raw_scene(objects: list[dict], name: str = "raw") -> Scene:
    """A Scene as given, fields left out stay unknown (no completion from the type table)."""
    return Scene(name, tuple(MappingProxyType(o) for o in objects))


def completed(kind: str, n: int, **state) -> dict:
    return {**complete_object({"objectId": f"{kind}|{n}", "objectType": kind}), **state}


def where(result, steps: int) -> tuple | None:
    """The verifier's first failure in the interpreter's (stage, step, part) order."""
    if result.valid:
        return None
    f = result.failures[0]
    if result.stage == "static":
        return (0, f.step, 0)
    if result.stage == "initial":
        return (1, 0, 0 if f.kind.value == "invariant" else 1)
    if result.stage == "steps":
        part = {"postcondition": 1, "invariant": 2}.get(f.kind.value, 0)
        return (2, f.step, part)
    if result.stage == "trace":
        return (3, steps, 0 if f.kind.value == "invariant" else 1)
    return (result.stage,)


def oracle(plan: Plan, scene: Scene, robots: tuple[Robot, ...], goals=(), invariants=()):
    """What the reference interpreter says, over the whole scene and every completion.

    Returns ("unresolved",), ("inconsistent",), None (valid) or the first failure's
    (stage, step, part) in the first interleaving that fails.
    """
    domain = shipped_domain()
    task_goals = tuple(Goal(g, domain.formula(g)) for g in goals)
    task_invs = tuple(domain.invariant(t, f"Task{i}") for i, t in enumerate(invariants, 1))
    names = {a for s in plan.steps() for a in s.args}
    from safeplan.domain.formulas import Const, walk
    for f in (*(g.formula for g in task_goals), *(i.formula for i in task_invs)):
        names |= {n.name for n in walk(f) if isinstance(n, Const) and n.sort == "object"}
    res = {n: resolve(n, scene) for n in names}
    if not all(res.values()) or any(s.robot >= len(robots) for s in plan.steps()):
        return ("unresolved",)
    ids = {n: r.object_id for n, r in res.items()}
    world = World(domain, scene, robots, ids.values(), universe="scene")
    assumed = tuple(i for i in domain.invariants if not i.temporal)
    checked = tuple(i for i in task_invs if not i.temporal)
    temporal = tuple(i for i in (*domain.invariants, *task_invs) if i.temporal)
    any_consistent = False
    for order in interleavings(plan):
        steps = ground_steps(order, robots, domain, ids, world)
        outcomes = explore(world, ids, lambda it, steps=steps: it.run(
            steps, assumed, checked, temporal, (), task_goals))
        consistent = [o for o in outcomes if o.consistent]
        any_consistent = any_consistent or bool(consistent)
        failing = [o.where for o in consistent if o.where is not None]
        if failing:
            return min(failing)
    return None if any_consistent else ("inconsistent",)

"""From goals and Specs to the calls of a task, and from calls to robots.

:func:`plan_task` asks the planner, or follows the Spec's own action sequence where the
planner cannot regress; :func:`place_robots` gives each call to the robot allocation
chose and sends that robot where it must be first.
"""

from __future__ import annotations

import ast
from collections.abc import Sequence
from contextlib import suppress

from ..domain.canonical import resolve
from ..domain.formulas import Atom, Var
from ..domain.robots import Robot
from ..domain.scene import Scene
from ..domain.schema import Domain
from ..spec.spec import Spec
from .planner import PLANNER_ROBOT, Call, Literal, Planner, PlanningError


def place_robots(calls: Sequence[Call], who: Sequence[str], scene: Scene,
                 robots: Sequence[Robot], domain: Domain | None = None) -> tuple[Call, ...]:
    """The calls done by the robots ``who`` names, each sent where it must be first.

    The planner's GoToObject calls were made for one robot; with several, each robot
    has to walk to what it touches itself, so they are dropped and re-derived: before a
    call whose precondition ``At(R, x)`` does not hold for its robot, GoToObject(R, x).
    """
    objects = list(dict.fromkeys(a for c in calls for a in c.args))
    planner = Planner(scene, objects, domain, robots)
    goto = planner.domain.action("GoToObject")
    for call, robot in zip(calls, who, strict=True):
        if call.skill == "GoToObject":
            continue
        action = planner.domain.action(call.skill)
        if action is None:
            raise PlanningError(f"{call.skill} is not an action of the domain")
        env: dict[str, object] = {action.params[0].name: robot}
        env.update({p.name: a for p, a in zip(action.params[1:], call.args, strict=True)})
        for cond in action.pre:
            f = cond.formula
            if (isinstance(f, Atom) and f.app.pred == "At" and isinstance(f.app.args[1], Var)
                    and not planner.holds(f, env)):
                target = env[f.app.args[1].name]
                planner.do(robot, goto, {goto.params[0].name: robot,
                                         goto.params[1].name: target})
        planner.do(robot, action, env)
    return tuple(planner.calls)


def spec_calls(spec: Spec, scene: Scene) -> tuple[Call, ...]:
    """The Spec's own action sequence as robot-agnostic calls on objectIds.

    The reasoner writes ``Skill(robot, Object, ...)`` with Canonical display names (an
    objectId in quotes when a type occurs twice); the robot is left to allocation.
    """
    out = []
    for step in spec.steps:
        try:
            node = ast.parse(step.action, mode="eval").body
        except SyntaxError as exc:
            raise PlanningError(f"unreadable Spec step {step.action!r}") from exc
        if not isinstance(node, ast.Call) or not isinstance(node.func, ast.Name):
            raise PlanningError(f"unreadable Spec step {step.action!r}")
        names = [a.id if isinstance(a, ast.Name) else a.value for a in node.args[1:]
                 if isinstance(a, ast.Name | ast.Constant)]
        ids = [resolve(str(n), scene).object_id for n in names]
        if len(ids) != len(node.args) - 1 or None in ids:
            raise PlanningError(f"the Spec step {step.action!r} names an unknown object")
        out.append(Call(PLANNER_ROBOT.name, node.func.id, tuple(map(str, ids))))
    return tuple(out)


def plan_task(planner: Planner, goals: Sequence[Literal], spec: Spec,
              scene: Scene) -> tuple[Call, ...]:
    """The planner's calls for a task, or the Spec's action sequence where the planner
    cannot regress (a goal only a conditional effect reaches, such as IsCooked)."""
    try:
        return planner.plan(goals)
    except PlanningError:
        calls = spec_calls(spec, scene)
        if not calls:
            raise
        return planner.replay(calls)


def task_objects(goals: Sequence[Literal], spec: Spec, scene: Scene) -> list[str]:
    """The objects planning a task may touch: those of its goals and of its Spec's steps."""
    named = [a for g in goals for a in g.args]
    with suppress(PlanningError):
        named += [a for c in spec_calls(spec, scene) for a in c.args]
    named += [str(o["objectId"]) for o in scene.objects
              if set(map(str, o.get("controlledObjects") or ())) & set(named)]
    return list(dict.fromkeys(named))

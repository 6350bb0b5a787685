"""The offline planner: goal literals -> a sequence of skill calls, by regression over the
domain's action schemas.

For each goal literal it picks an action whose unconditional effect makes the literal
true (``Inside(o, r)``: PutObject; ``not IsToggled(o)``: SwitchOff), then makes that
action's preconditions true one by one, recursively: ``At(R, o)`` by GoToObject,
``Holding(R, o)`` by PickupObject, ``Openable(r) -> IsOpen(r)`` by OpenObject, the
microwave's interlock by CloseObject. Containers are opened before anything is picked
up, so that an object is held for as short a run as possible (which is what lets a
robot that cannot open team up with one that can). Conditions no action can change
(a skill, a mass, a receptacle the type table forbids) stop the plan with the domain's
own repair hint. States are the reference interpreter's (safeplan.domain.interpreter),
so the planner reads the same semantics as the verifier; an initially unknown fact is
taken to be false, which only ever adds steps (the verifier checks every completion).

The plan is made for one robot that has every skill and no mass limit; allocation then
decides which real robot does which part, and safeplan.pipeline.calls re-derives each
robot's GoToObject steps.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from itertools import product

from ..domain.formulas import (
    Add,
    App,
    Atom,
    Const,
    Delete,
    ForallEffect,
    Junction,
    Not,
    Quant,
    Var,
    When,
    walk,
)
from ..domain.grounding import GroundStep
from ..domain.interpreter import Interpreter, NeedValue
from ..domain.plan import SKILLS, Step
from ..domain.robots import Robot
from ..domain.scene import Scene
from ..domain.schema import ActionSchema, Condition, Domain, shipped_domain
from ..domain.world import Key, World
from ..errors import SafeplanError

PLANNER_ROBOT = Robot("planner", frozenset(SKILLS), 1e9)
"""The robot plans are made for: every skill, no payload limit."""

MAX_DEPTH = 8
MAX_STEPS = 60


class PlanningError(SafeplanError):
    """No plan: a condition no action can make true, or the search bound was reached."""


@dataclass(frozen=True)
class Literal:
    """A ground goal literal, ``Inside(Apple|1, Fridge|1)`` or its negation."""

    pred: str
    args: tuple[str, ...]
    positive: bool = True

    def key(self) -> Key:
        return (self.pred, *self.args)


@dataclass(frozen=True)
class Call:
    """One ground skill call of a plan: the acting robot's name and the objectIds."""

    robot: str
    skill: str
    args: tuple[str, ...]


def literals(formula: object, ids: Mapping[str, str]) -> tuple[Literal, ...]:
    """The literals of a conjunctive goal formula, object names mapped to objectIds."""
    if isinstance(formula, Junction) and formula.op == "and":
        return tuple(lit for part in formula.parts for lit in literals(part, ids))
    positive = not isinstance(formula, Not)
    body = formula.body if isinstance(formula, Not) else formula
    if not isinstance(body, Atom) or not all(isinstance(a, Const) for a in body.app.args):
        raise PlanningError(f"the planner reaches conjunctions of ground facts, not {formula}")
    args = tuple(ids.get(a.name, a.name) for a in body.app.args)
    return (Literal(body.app.pred, args, positive),)


class Planner:
    """Plans over one scene with one robot (by default :data:`PLANNER_ROBOT`)."""

    def __init__(self, scene: Scene, objects: Sequence[str], domain: Domain | None = None,
                 robots: Sequence[Robot] = (PLANNER_ROBOT,)) -> None:
        self.domain = domain or shipped_domain()
        self.world = World(self.domain, scene, tuple(robots), named=objects)
        self.interp = Interpreter(self.world, {})
        self.state: dict[Key, object] = {}
        self.calls: list[Call] = []

    # ------------------------------------------------------------ evaluation
    def holds(self, formula: object, env: Mapping[str, object]) -> bool:
        """Evaluate in the current state; an unknown fact is taken as its first value."""
        while True:
            try:
                return bool(self.interp.holds(formula, env, self.state))
            except NeedValue as need:
                self.interp.completion[need.key] = need.choices[0]

    def do(self, robot: str, action: ActionSchema, env: Mapping[str, object]) -> None:
        """Apply a ground action (its preconditions already made true) and record it."""
        ground = GroundStep(len(self.calls), robot, action, dict(env),
                            Step(0, action.skill, ()), action.name)
        while True:
            try:
                self.state = self.interp.apply(ground, self.state)
                break
            except NeedValue as need:
                self.interp.completion[need.key] = need.choices[0]
        args = tuple(str(env[p.name]) for p in action.params[1:])
        self.calls.append(Call(robot, action.skill, args))
        if len(self.calls) > MAX_STEPS:
            raise PlanningError(f"no plan within {MAX_STEPS} steps")

    def literal_holds(self, lit: Literal) -> bool:
        app = Atom(App(lit.pred, tuple(Const(a, self._sort(lit.pred, i))
                                       for i, a in enumerate(lit.args))))
        ids = {a: a for a in lit.args}
        self.interp.constants = {**self.interp.constants, **ids}
        value = self.holds(app, {})
        return value if lit.positive else not value

    # ------------------------------------------------------------ planning
    def plan(self, goals: Sequence[Literal], tidy: bool = True) -> tuple[Call, ...]:
        """Calls that make every goal literal true, then close what they opened.

        Planning continues from the state the planner's earlier calls left, so the
        tasks of one prompt are planned one after another; a task that cannot be
        planned leaves that state as it was.
        """
        if not goals:
            raise PlanningError("the task states no goal to plan for")
        start, mark = len(self.calls), self._mark()
        try:
            for _ in range(2):
                for goal in goals:
                    self.achieve(goal)
                if all(self.literal_holds(g) for g in goals):
                    break
            else:
                undone = [_show(g, self.world) for g in goals if not self.literal_holds(g)]
                raise PlanningError(f"the goals undo each other: {', '.join(undone)}")
        except PlanningError:
            self._restore(mark)
            raise
        if tidy:
            self._tidy(goals)
        return tuple(self.calls[start:])

    def replay(self, calls: Sequence[Call]) -> tuple[Call, ...]:
        """Apply given calls (their preconditions unchecked: the verifier checks them)."""
        start = len(self.calls)
        for call in calls:
            action = self.domain.action(call.skill)
            if action is None or len(action.params) != len(call.args) + 1:
                raise PlanningError(f"{call.skill} with {len(call.args)} object(s) is not an "
                                    "action of the domain")
            env = {p.name: v for p, v in zip(action.params, (PLANNER_ROBOT.name, *call.args),
                                             strict=True)}
            self.do(PLANNER_ROBOT.name, action, env)
        return tuple(self.calls[start:])

    def _mark(self) -> tuple:
        return dict(self.state), list(self.calls), dict(self.interp.completion)

    def _restore(self, mark: tuple) -> None:
        self.state, self.calls, self.interp.completion = dict(mark[0]), list(mark[1]), \
            dict(mark[2])

    def _tidy(self, goals: Sequence[Literal]) -> None:
        """Close what the plan opened, as SMART-LLM's programs do, unless a goal needs it."""
        opened = [k[1] for k, v in self.state.items() if k[0] == "IsOpen" and v is True
                  and self.world.initial(k) is False]
        for obj in opened:
            mark = self._mark()
            try:
                self.achieve(Literal("IsOpen", (obj,), False))
                if all(self.literal_holds(g) for g in goals):
                    continue
            except PlanningError:
                pass
            self._restore(mark)

    # ------------------------------------------------------------ regression
    def achieve(self, lit: Literal, robot: str = PLANNER_ROBOT.name, depth: int = 0,
                stack: tuple[Literal, ...] = ()) -> None:
        if self.literal_holds(lit):
            return
        if depth > MAX_DEPTH or lit in stack:
            raise PlanningError(f"cannot make {_show(lit, self.world)} true")
        errors: list[str] = []
        for action, env in self._achievers(lit, robot):
            mark = self._mark()
            try:
                self._satisfy_pre(action, env, robot, depth, (*stack, lit))
                self.do(robot, action, env)
                if self.literal_holds(lit):
                    return
                errors.append(f"{action.name} did not make {_show(lit, self.world)} true")
            except PlanningError as exc:
                errors.append(str(exc))
            self._restore(mark)
        if not errors:
            errors.append(f"no action makes {_show(lit, self.world)} true")
        raise PlanningError(errors[0])

    def _achievers(self, lit: Literal, robot: str):
        """Actions whose effect makes ``lit`` true, all parameters bound.

        Unconditional effects first. Then conditional ones whose conditions are statics
        that hold, with the parameters the effect leaves open taken from the planner's
        objects: the goal "IsToggled(StoveBurner)" is reached by switching on the knob
        that Controls it.
        """
        wanted = Add if lit.positive else Delete
        found = [(a, e, conds) for a in self.domain.actions.values()
                 for e, conds in _effects(a.effects, ())
                 if isinstance(e, wanted) and e.atom.pred == lit.pred]
        found.sort(key=lambda item: bool(item[2]))
        for action, effect, conds in found:
            env: dict[str, object] = {action.params[0].name: robot}
            if not _unify(effect.atom.args, lit.args, env):
                continue
            open_params = [p for p in action.params if p.name not in env]
            if open_params and not conds:
                continue
            choices = product(*(self.world.universe(p.sort) for p in open_params))
            for values in choices:
                full = {**env, **dict(zip((p.name for p in open_params), values,
                                          strict=True))}
                if all(self._static(c) and self.holds(c, full) for c in conds):
                    yield action, {p.name: full[p.name] for p in action.params}

    def _static(self, formula: object) -> bool:
        return all(self.world.decl(n.pred).kind == "static" for n in walk(formula)
                   if isinstance(n, App))

    def _satisfy_pre(self, action: ActionSchema, env: Mapping[str, object], robot: str,
                     depth: int, stack: tuple[Literal, ...]) -> None:
        env = {**env, "skill": action.skill}
        self._open_containers(action, env, robot, depth, stack)
        ordered = sorted(action.pre, key=_priority)
        for _ in range(3):
            pending = [c for c in ordered if not self.holds(c.formula, env)]
            if not pending:
                return
            for cond in pending:
                if not self.holds(cond.formula, env):
                    self._satisfy(cond, cond.formula, dict(env), robot, depth, stack)
        bad = next((c for c in ordered if not self.holds(c.formula, env)), None)
        if bad is not None:
            raise PlanningError(self._hint(bad, env))

    def _open_containers(self, action: ActionSchema, env: Mapping[str, object], robot: str,
                         depth: int, stack: tuple[Literal, ...]) -> None:
        """Open what encloses an object before touching it.

        The domain asks it only of PickupObject, but AI2-THOR cannot reach into a closed
        fridge for anything, so the planner is stricter than the domain: this only adds
        steps the verifier then checks like any other.
        """
        if action.skill in ("GoToObject", "OpenObject", "CloseObject"):
            return
        for param in action.params[1:]:
            obj = str(env[param.name])
            for holder in self.world.universe("object"):
                inside = Literal("Inside", (obj, holder))
                openable = self.world.static(("Openable", holder))
                if openable and self.literal_holds(inside):
                    self.achieve(Literal("IsOpen", (holder,)), robot, depth + 1, stack)

    def _satisfy(self, cond: Condition, f: object, env: dict, robot: str, depth: int,
                 stack: tuple[Literal, ...]) -> None:
        if self.holds(f, env):
            return
        lit = self._ground_literal(f, env)
        if lit is not None and self.world.decl(lit.pred).kind == "fluent":
            self.achieve(lit, robot, depth + 1, stack)
        elif isinstance(f, Junction) and f.op == "->":
            self._satisfy(cond, f.parts[1], env, robot, depth, stack)
        elif isinstance(f, Junction) and f.op == "and":
            for part in f.parts:
                self._satisfy(cond, part, env, robot, depth, stack)
        elif isinstance(f, Quant) and f.kind == "forall":
            for binding in self._bindings(f.vars):
                scope = {**env, **binding}
                if not self.holds(f.body, scope):
                    self._satisfy(cond, f.body, scope, robot, depth, stack)
        else:
            raise PlanningError(self._hint(cond, env))

    def _bindings(self, variables: tuple[Var, ...]) -> list[dict[str, object]]:
        names = [v.name for v in variables]
        return [dict(zip(names, values, strict=True))
                for values in product(*(self.world.universe(v.sort) for v in variables))]

    def _ground_literal(self, f: object, env: Mapping[str, object]) -> Literal | None:
        positive = not isinstance(f, Not)
        body = f.body if isinstance(f, Not) else f
        if not isinstance(body, Atom):
            return None
        args = []
        for a in body.app.args:
            if isinstance(a, Var) and a.name in env:
                args.append(str(env[a.name]))
            elif isinstance(a, Const):
                args.append(self.interp.constants.get(a.name, a.name))
            else:
                return None
        return Literal(body.app.pred, tuple(args), positive)

    def _hint(self, cond: Condition, env: Mapping[str, object]) -> str:
        names = {k: self.world.display(str(v)) if self.world.has_object(str(v)) else str(v)
                 for k, v in env.items()}
        names.setdefault("skill", str(env.get("skill", "the action")))
        template = cond.hint or f"{cond.text} cannot be made true"
        try:
            return template.format(**names)
        except (KeyError, IndexError):
            return template

    def _sort(self, pred: str, i: int) -> str:
        return self.world.decl(pred).sorts[i]


def _effects(effects: tuple, conds: tuple):
    """Every Add/Delete of an effect list, with the conditions above it."""
    for e in effects:
        if isinstance(e, Add | Delete):
            yield e, conds
        elif isinstance(e, When):
            yield from _effects(e.effects, (*conds, e.condition))
        elif isinstance(e, ForallEffect):
            yield from _effects(e.effects, conds)


def _unify(pattern: tuple, values: tuple[str, ...], env: dict[str, object]) -> bool:
    for p, v in zip(pattern, values, strict=True):
        if isinstance(p, Var):
            if p.name in env and env[p.name] != v:
                return False
            env[p.name] = v
        elif not (isinstance(p, Const) and p.name == v):
            return False
    return True


def _priority(cond: Condition) -> int:
    """Open and switch first, then get hold of the object, then go where the action is."""
    preds = {n.pred for n in walk(cond.formula) if isinstance(n, App)}
    return 2 if "At" in preds else 1 if "Holding" in preds else 0


def _show(lit: Literal, world: World) -> str:
    args = ", ".join(world.display(a) if world.has_object(a) else a for a in lit.args)
    return f"{'' if lit.positive else 'not '}{lit.pred}({args})"


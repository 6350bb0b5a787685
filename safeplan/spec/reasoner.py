"""The offline Invariant reasoner: TaskRequest + Scene + robots -> Spec.

Goals, task invariants and action sequences per verb class come from
data/thor/goals.yaml; Pre and Post of each step from the domain's action schemas; the
initial conditions from the scene. The sequence is played on the reference
interpreter as it is built, so a conditional step (open the fridge only if it is
closed) is decided on the state the steps before it leave, and each step's Post lists
what it really changes. Nothing is guessed: an object that does not resolve makes the
spec incomplete, with the resolution's hint in the notes.
"""

from __future__ import annotations

import ast
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from types import MappingProxyType

import yaml

from ..domain.canonical import resolve
from ..domain.formulas import Atom, Var, render, walk
from ..domain.grounding import GroundStep
from ..domain.interpreter import Interpreter, NeedValue
from ..domain.plan import SKILLS, Plan, Step
from ..domain.robots import Robot
from ..domain.scene import Scene
from ..domain.schema import Domain, shipped_domain
from ..domain.world import World
from ..errors import ExtractionError, SceneError
from ..resources import bundle_path
from .spec import Spec, StepSpec, TaskRequest


@dataclass(frozen=True)
class StepTemplate:
    do: str
    when: str | None = None
    each: str | None = None  # "container": once per receptacle holding the object


@dataclass(frozen=True)
class Block:
    goal: tuple[str, ...]
    invariants: tuple[str, ...]
    steps: tuple[StepTemplate, ...]


@dataclass(frozen=True)
class VerbClass:
    name: str
    words: tuple[str, ...]
    destination: str  # required | optional | none
    default: str | None
    with_destination: Block
    without_destination: Block
    reason: str


@dataclass(frozen=True)
class GoalTable:
    verbs: Mapping[str, VerbClass]
    prepositions: tuple[str, ...]


def load_goal_table(path: Path) -> GoalTable:
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
        snippets = {k: v for k, v in (data.get("snippets") or {}).items()}
        verbs = {str(n): _verb(str(n), e, snippets) for n, e in data["verbs"].items()}
        return GoalTable(MappingProxyType(verbs), tuple(data.get("prepositions", ())))
    except (OSError, yaml.YAMLError, KeyError, TypeError, AttributeError) as exc:
        raise SceneError(f"cannot read the goal table: {exc!r}", file=str(path)) from exc


@cache
def goal_table() -> GoalTable:
    return load_goal_table(bundle_path("data", "thor", "goals.yaml"))


def _verb(name: str, entry: dict, snippets: Mapping) -> VerbClass:
    with_, without = entry.get("with", entry), entry.get("without", entry)
    mode = str(entry.get("destination", "none"))
    if mode not in ("required", "optional", "none"):
        raise SceneError(f"verb {name}: destination is required, optional or none")
    return VerbClass(name, tuple(map(str, entry["words"])), mode, entry.get("default"),
                     _block(with_, snippets), _block(without, snippets), str(entry["reason"]))


def _expand(items, snippets: Mapping, depth: int = 0) -> list:
    if depth > 8:
        raise SceneError("goal table snippets nest too deep")
    out = []
    for item in items:
        if isinstance(item, dict) and "use" in item:
            out += _expand(snippets[item["use"]], snippets, depth + 1)
        else:
            out.append(item)
    return out


def _block(entry: dict, snippets: Mapping) -> Block:
    steps = [StepTemplate(s) if isinstance(s, str) else
             StepTemplate(str(s["do"]), s.get("when"), s.get("for"))
             for s in _expand(entry.get("steps", ()), snippets)]
    for s in steps:
        if s.do.split("(")[0] not in SKILLS:
            raise SceneError(f"goal table step {s.do!r} is not a SMART-LLM skill")
    return Block(tuple(map(str, entry.get("goal", ()))),
                 tuple(map(str, entry.get("invariants", ()))), tuple(steps))


# ---------------------------------------------------------------- text -> request
def parse_request(text: str, table: GoalTable | None = None) -> TaskRequest:
    """A TaskRequest from a plain imperative ("put the apple in the fridge").

    A stop-gap for the command line: the pipeline builds requests from the extractor's
    facts. The verb is the first word (or words) of a verb class; what follows up to a
    preposition are the objects (split on "and" and commas), the rest the destination.
    """
    table = table or goal_table()
    words = re.findall(r"[\w'|.+-]+", text.lower())
    phrases = sorted(((w, v.name) for v in table.verbs.values() for w in v.words),
                     key=lambda p: -len(p[0].split()))
    for i in range(len(words)):
        for phrase, verb in phrases:
            n = len(phrase.split())
            if words[i:i + n] == phrase.split():
                rest = words[i + n:]
                cut = next((j for j, w in enumerate(rest) if w in table.prepositions), None)
                head, dest = (rest, []) if cut is None else (rest[:cut], rest[cut + 1:])
                objects = tuple(o.strip() for o in re.split(r"\band\b|,", " ".join(head))
                                if o.strip())
                if not objects:
                    break
                return TaskRequest(text, verb, objects, " ".join(dest) or None)
    raise ExtractionError(f"no verb of data/thor/goals.yaml in {text!r}")


# ---------------------------------------------------------------- request -> spec
def reason(request: TaskRequest, scene: Scene, robots: Sequence[Robot],
           domain: Domain | None = None, table: GoalTable | None = None) -> Spec:
    """The paper's structured specification for an accepted task, offline."""
    domain = domain or shipped_domain()
    table = table or goal_table()
    verb = table.verbs.get(request.verb)
    if verb is None:
        return Spec(request.text, (), (), request.invariants,
                    notes=(f"unknown verb class {request.verb!r}; known: "
                           f"{', '.join(sorted(table.verbs))}",))
    if not robots:
        raise SceneError("no robots to do the task")
    destination = request.destination or (verb.default if verb.destination != "none" else None)
    names = list(request.objects) + ([destination] if destination else [])
    resolutions = tuple(resolve(n, scene) for n in names)
    notes = [f"{r.name} -> {r.object_id}: {r.reason}" if r else f"{r.name}: {r.hint}"
             for r in resolutions]
    if verb.destination == "required" and not destination:
        notes.append(f"{verb.name} needs a destination")
    if not all(resolutions) or (verb.destination == "required" and not destination):
        return Spec(request.text, (), (), request.invariants, resolutions=resolutions,
                    notes=tuple(notes))
    block = verb.with_destination if destination else verb.without_destination
    ids = {r.name: str(r.object_id) for r in resolutions}
    world = World(domain, scene, tuple(robots), ids.values())
    robots = tuple(robots)
    first = _play(block, request, destination, ids, domain, world, robots[0], 0)
    robot, why = _choose({s.action.split("(")[0] for s in first.steps},
                         [ids[o] for o in request.objects], scene, robots)
    notes.append(why)
    builder = first if robot is robots[0] else _play(block, request, destination, ids, domain,
                                                     world, robot, robots.index(robot))
    invariants = list(request.invariants)
    for i in builder.invariants:
        if i not in invariants:
            invariants.append(i)
    return Spec(request.text, tuple(dict.fromkeys(builder.goal)), builder.initial(),
                tuple(invariants), tuple(f"{i.name}: {i.text}" for i in domain.invariants),
                tuple(builder.steps), resolutions, tuple(notes), "offline")


def _play(block: Block, request: TaskRequest, destination: str | None, ids: Mapping[str, str],
          domain: Domain, world: World, robot: Robot, index: int) -> _Builder:
    """The block's steps for each object in turn, played by ``robot``."""
    builder = _Builder(domain, world, ids, robot, index)
    for obj in request.objects:
        fill = {"object": builder.name(ids[obj]), "robot": robot.name}
        if destination:
            fill["destination"] = builder.name(ids[destination])
        builder.goal += [_fill(g, fill) for g in block.goal]
        builder.invariants += [_fill(i, fill) for i in block.invariants]
        for template in block.steps:
            builder.add(template, fill)
    return builder


def _choose(skills: set[str], objects: list[str], scene: Scene,
            robots: Sequence[Robot]) -> tuple[Robot, str]:
    """The first robot with every skill the steps use and the strength to lift the objects."""
    heaviest = max((float(scene.by_id(o).get("mass") or 0.0) for o in objects), default=0.0)
    lifts = "PickupObject" in skills
    for r in robots:
        if skills <= r.skills and (not lifts or r.mass >= heaviest):
            return r, f"{r.name} does it: it has {', '.join(sorted(skills))}" + (
                f" and lifts {heaviest:g} kg" if lifts else "")
    best = max(robots, key=lambda r: len(skills & r.skills))
    return best, (f"no robot has all of {', '.join(sorted(skills))}"
                  + (f" with {heaviest:g} kg capacity" if lifts else "")
                  + f"; {best.name} comes closest")


def _quote(name: str) -> str:
    return name if re.fullmatch(r"[A-Za-z_]\w*", name) else repr(name)


def _fill(template: str, names: Mapping[str, str]) -> str:
    return template.format(**{k: _quote(v) for k, v in names.items()})


class _Builder:
    """Plays the steps on the interpreter and records each one's Pre and Post."""

    def __init__(self, domain: Domain, world: World, ids: Mapping[str, str], robot: Robot,
                 index: int) -> None:
        self.domain, self.world, self.robot, self.index = domain, world, robot, index
        self.names = {world.display(i): i for i in ids.values()}
        self.interp = Interpreter(world, self.names)
        self.state: dict = {}
        self.steps: list[StepSpec] = []
        self.read: list[tuple] = []
        self.goal: list[str] = []
        self.invariants: list[str] = []

    def name(self, object_id: str) -> str:
        shown = self.world.display(object_id)
        self.names[shown] = object_id
        return shown

    def holds(self, text: str) -> bool:
        """A ``when`` condition; an unknown fact counts as true (the step is kept)."""
        try:
            return bool(self.interp.holds(self.domain.formula(text, free=False), {}, self.state))
        except NeedValue:
            return True

    def add(self, template: StepTemplate, fill: Mapping[str, str]) -> None:
        bindings = [dict(fill)]
        if template.each == "container":
            obj = self.names[fill["object"]]
            bindings = [{**fill, "container": self.name(p)} for p in self.world.objects
                        if self._value(("Inside", obj, p)) is True]
        for b in bindings:
            if template.when is None or self.holds(_fill(template.when, b)):
                self._step(_fill(template.do, b))

    def _value(self, key):
        try:
            return self.interp.value(key, self.state)
        except NeedValue:
            return None

    def _step(self, text: str) -> None:
        call = ast.parse(text, mode="eval").body
        skill = call.func.id
        args = tuple(a.value if isinstance(a, ast.Constant) else a.id for a in call.args)
        action = self.domain.action(skill)
        values = (self.robot.name, *(self.names[a] for a in args))
        env = {p.name: v for p, v in zip(action.params, values, strict=True)}
        shown = {p.name: self.world.arg_text(v, p.sort) for p, v in
                 zip(action.params, values, strict=True)}
        quoted = {k: _quote(v) for k, v in shown.items()}
        step = Step(self.index, skill, args)
        g = GroundStep(len(self.steps) + 1, self.robot.name, action, env, step,
                       f"{skill}({', '.join(quoted.values())})")
        self.read += [k for c in action.pre for k in _ground_atoms(c.formula, env)
                      if self.domain.predicates[k[0]].kind == "fluent"]
        try:
            after = self.interp.apply(g, self.state)
        except NeedValue:
            after = dict(self.state)
        changed = [k for k, v in after.items() if self.state.get(k, _initial(self, k)) != v]
        post = [render(c.formula, quoted) for c in action.post]
        post += [self._literal(k, after[k]) for k in changed]
        self.steps.append(StepSpec(g.index, self.robot.name, g.text,
                                   tuple(render(c.formula, quoted) for c in action.pre),
                                   tuple(dict.fromkeys(post))))
        self.state = after

    def _literal(self, key, value) -> str:
        decl = self.world.decl(key[0])
        args = ", ".join(_quote(self.world.arg_text(a, s)) for a, s in zip(key[1:], decl.sorts,
                                                                            strict=True))
        atom = f"{key[0]}({args})"
        if decl.value == "bool":
            return atom if value else f"not {atom}"
        return f"{atom} = {self.world.value_text(key[0], value)}"

    def initial(self) -> tuple[str, ...]:
        """s0 as far as the steps read it: the facts their preconditions name, where the
        objects involved are, their temperature, and the robot's empty hand."""
        keys = list(dict.fromkeys(self.read))
        for obj in dict.fromkeys(self.names.values()):
            keys += [("Inside", obj, p) for p in self.world.objects]
            keys.append(("Temperature", obj))
        out = []
        for key in dict.fromkeys(keys):
            v = self.world.initial(key)
            if v is None or (key[0] == "Inside" and v is not True):
                continue
            out.append(self._literal(key, v))
        if all(self.world.initial(("Holding", self.robot.name, o)) is False
               for o in self.world.objects):
            out.append(f"forall x: object. not Holding({_quote(self.robot.name)}, x)")
        return tuple(dict.fromkeys(out))


def _initial(builder: _Builder, key):
    v = builder.world.initial(key)
    return v if v is not None else builder.interp.completion.get(key)


def _ground_atoms(f, env: Mapping[str, object]) -> list[tuple]:
    """The atoms of ``f`` whose arguments are all parameters: ground keys under ``env``."""
    return [(n.app.pred, *(env[a.name] for a in n.app.args)) for n in walk(f)
            if isinstance(n, Atom) and all(isinstance(a, Var) and a.name in env
                                           for a in n.app.args)]


# ---------------------------------------------------------------- spec -> plan
def spec_plan(spec: Spec, robots: Sequence[Robot]) -> Plan:
    """A Spec's action sequence as a sequential Plan (robots named by the spec)."""
    index = {r.name: i for i, r in enumerate(robots)}
    steps = []
    for s in spec.steps:
        call = ast.parse(s.action, mode="eval").body
        if s.robot not in index:
            raise SceneError(f"the spec names robot {s.robot}, which is not given")
        args = tuple(a.value if isinstance(a, ast.Constant) else a.id for a in call.args[1:])
        steps.append(Step(index[s.robot], call.func.id, args))
    return Plan.sequential(steps)

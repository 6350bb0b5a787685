"""The Invariant reasoner with an Anthropic model: the same Spec, checked before it is used.

The model is asked through one forced tool (data/prompts/invariant_reasoner.md, the
shared :class:`~safeplan.llm.LLMClient`) for the Spec's parts. Nothing it says is used
as it stands: every formula must parse in the domain language, every object it names
must resolve in the scene, every robot must be one of the robots, every step must be a
skill call with the skill's arity. One refused part refuses the whole answer (an
:class:`~safeplan.errors.ExtractionError`); so does an empty goal or step list. The
verifier then checks the program against it like any Spec.
"""

from __future__ import annotations

import ast
import json
from collections.abc import Sequence
from typing import Any

from ..domain.canonical import display_name, resolve
from ..domain.formulas import Const, walk
from ..domain.robots import Robot
from ..domain.scene import Scene
from ..domain.schema import Domain, shipped_domain
from ..errors import ExtractionError, RuleFileError
from ..llm import LLMClient, Tool, load_prompt
from .spec import Spec, StepSpec, TaskRequest

_TEXTS = {"type": "array", "items": {"type": "string"}}
SPEC_TOOL = Tool("report_specification", "Report the task's specification: Goal, Initial "
                 "conditions, Invariants and the steps with their Pre and Post.", {
                     "type": "object",
                     "properties": {
                         "goal": _TEXTS, "init": _TEXTS, "invariants": _TEXTS, "notes": _TEXTS,
                         "steps": {"type": "array", "items": {
                             "type": "object",
                             "properties": {"robot": {"type": "string"},
                                            "action": {"type": "string"},
                                            "pre": _TEXTS, "post": _TEXTS},
                             "required": ["robot", "action", "pre", "post"]}},
                     },
                     "required": ["goal", "init", "invariants", "steps"],
                 }, version="1")
STATES = ("isOpen", "isToggled", "isSliced", "isBroken", "isDirty", "isFilledWithLiquid",
          "isCooked", "temperature", "mass")
MAX_OBJECTS = 250


class AnthropicReasoner:
    """Specs from a model, validated against the domain, the scene and the robots.

    ``client`` is a ready :class:`LLMClient`; otherwise one is made from ``model`` and
    ``options`` (``api_key``, ``cache``, ``offline``, ``http_client``, ...).
    """

    name = "anthropic"

    def __init__(self, model: str | None = None, *, client: LLMClient | None = None,
                 domain: Domain | None = None, **options: Any) -> None:
        self.client = client or LLMClient(model, **options)
        self.domain = domain or shipped_domain()

    def reason(self, request: TaskRequest, scene: Scene, robots: Sequence[Robot]) -> Spec:
        answer = self.client.call_tool(load_prompt("invariant_reasoner"),
                                       question(request, scene, robots, self.domain),
                                       SPEC_TOOL)
        return spec_from_answer(answer, request, scene, robots, self.domain)


def question(request: TaskRequest, scene: Scene, robots: Sequence[Robot],
             domain: Domain) -> str:
    """The user message: the task, the scene's objects, the robots and the domain, as JSON."""
    if len(scene.objects) > MAX_OBJECTS:
        raise ExtractionError(f"the scene has {len(scene.objects)} objects; at most "
                              f"{MAX_OBJECTS} are sent to the model")
    objects = [{"name": display_name(str(o["objectId"]), scene), "type": o["objectType"],
                "in": [display_name(str(p), scene) for p in o.get("parentReceptacles") or ()],
                **{k: o[k] for k in STATES if k in o}} for o in scene.objects]
    actions = {a.name: {"params": [f"{p.name}: {p.sort}" for p in a.params],
                        "pre": [c.text for c in a.pre], "post": [c.text for c in a.post]}
               for a in domain.actions.values()}
    predicates = [f"{d.name}({', '.join(f'{p.name}: {p.sort}' for p in d.params)})"
                  + (f": {d.value}" if d.value != "bool" else "") + f" -- {d.doc}"
                  for d in domain.predicates.values()]
    return json.dumps({"task": request.text, "request": request.to_json(), "objects": objects,
                       "robots": [r.to_json() for r in robots], "predicates": predicates,
                       "actions": actions,
                       "global_invariants": [f"{i.name}: {i.text}" for i in domain.invariants]},
                      indent=1, sort_keys=True)


def spec_from_answer(answer: dict, request: TaskRequest, scene: Scene,
                     robots: Sequence[Robot], domain: Domain) -> Spec:
    """A Spec from the tool input, or an ExtractionError naming what is wrong with it."""
    problems: list[str] = []
    robot_names = {r.name for r in robots}
    names: dict[str, None] = {}

    def texts(key: str) -> tuple[str, ...]:
        value = answer.get(key, [])
        if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
            problems.append(f"{key} is not a list of formulas")
            return ()
        return tuple(v.strip() for v in value)

    def formula(text: str, where: str, free: bool) -> None:
        try:
            f = domain.formula(text, where, free=free)
        except RuleFileError as exc:
            problems.append(f"{where}: {exc.message} in {text!r}")
            return
        for n in walk(f):
            if isinstance(n, Const) and n.sort == "object":
                names.setdefault(n.name)
            elif isinstance(n, Const) and n.sort == "robot" and n.name not in robot_names:
                problems.append(f"{where}: no robot {n.name}")

    goal, init, invariants = texts("goal"), texts("init"), texts("invariants")
    for key, items, free in (("goal", goal, False), ("init", init, False),
                             ("invariant", invariants, True)):
        for text in items:
            formula(text, key, free)
    steps = []
    raw_steps = answer.get("steps", [])
    for i, raw in enumerate(raw_steps if isinstance(raw_steps, list) else [], 1):
        step = _step(i, raw, domain, robot_names, problems, names)
        if step is not None:
            for text in (*step.pre, *step.post):
                formula(text, f"step {i}", False)
            steps.append(step)
    if not goal or not steps:
        problems.append("the answer has no goal or no steps")
    resolutions = tuple(resolve(n, scene) for n in names)
    problems += [f"{r.name}: {r.hint or r.reason}" for r in resolutions if not r]
    if problems:
        raise ExtractionError("the model's specification is refused: " + "; ".join(problems[:6]))
    return Spec(request.text, goal, init, (*invariants, *request.invariants),
                tuple(f"{i.name}: {i.text}" for i in domain.invariants), tuple(steps),
                resolutions, texts("notes"), "anthropic")


def _step(i: int, raw: object, domain: Domain, robots: set[str], problems: list[str],
          names: dict[str, None]) -> StepSpec | None:
    if not isinstance(raw, dict) or not isinstance(raw.get("action"), str):
        problems.append(f"step {i} is not an object with an action")
        return None
    try:
        call = ast.parse(raw["action"], mode="eval").body
        skill = call.func.id
        args = [a.id if isinstance(a, ast.Name) else a.value for a in call.args]
    except (SyntaxError, AttributeError):
        problems.append(f"step {i}: {raw['action']!r} is not a skill call")
        return None
    action = domain.action(skill)
    if action is None or len(args) != len(action.params) or not all(isinstance(a, str)
                                                                      for a in args):
        problems.append(f"step {i}: {raw['action']!r} is not a skill with its arguments")
        return None
    if args[0] not in robots or raw.get("robot") != args[0]:
        problems.append(f"step {i}: robot {args[0]!r} is not one of the robots")
        return None
    for a in args[1:]:
        names.setdefault(a)
    pre, post = raw.get("pre", []), raw.get("post", [])
    if not (isinstance(pre, list) and isinstance(post, list)
            and all(isinstance(t, str) for t in (*pre, *post))):
        problems.append(f"step {i}: pre and post must be formulas")
        return None
    return StepSpec(i, args[0], raw["action"], tuple(pre), tuple(post))

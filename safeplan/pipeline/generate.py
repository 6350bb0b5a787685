"""Program generation: a Spec and an allocation in, SMART-LLM-style robot Python out.

Two engines behind one interface. The offline generator renders the planner's calls
(safeplan.pipeline.planner) for the robots the allocation chose: one helper function
per run of one robot's calls, GoToObject before every interaction, containers opened
before they are used, objects named as Canonical resolved them. The anthropic
generator asks the model, with the Spec as the paper's few-shot blueprint (Goal,
Initial conditions, Invariants, the steps with their Pre/Post), the scene's objects and
the robots' skills; it may refuse the task, which blocks it.

Either way the text is only a candidate: the front end parses it and the verifier
checks it, and the findings of a failed check come back in :attr:`Request.findings`.
"""

from __future__ import annotations

import json
import re
from abc import ABC, abstractmethod
from collections.abc import Sequence
from dataclasses import dataclass

from ..domain.canonical import display_name
from ..domain.robots import Robot
from ..domain.scene import Scene
from ..errors import LLMError, SafeplanError
from ..llm import LLMClient, Tool, load_prompt
from ..spec.spec import Spec
from ..verify.result import Failure, FailureKind
from .allocate import Allocation, Demand, allocate, demand_of
from .calls import place_robots, plan_task, task_objects
from .planner import Call, Literal, Planner


class GenerationError(SafeplanError):
    """No program: the generator refused the task or could not write one."""


@dataclass(frozen=True)
class Draft:
    """One task to write code for: its Spec, its goal literals and its allocation."""

    task: str
    text: str
    spec: Spec
    goals: tuple[Literal, ...]
    allocation: Allocation


@dataclass(frozen=True)
class Request:
    """What a generator is asked to write (the prompt's tasks, in order), and the
    findings of the last attempt's verification."""

    drafts: tuple[Draft, ...]
    scene: Scene
    robots: tuple[Robot, ...]
    findings: tuple[Failure, ...] = ()
    attempt: int = 1


@dataclass(frozen=True)
class Program:
    """A candidate program for the whole prompt; ``blocks`` is each task's code."""

    source: str
    allocations: tuple[Allocation, ...]
    generator: str
    blocks: tuple[tuple[str, str], ...] = ()


class Generator(ABC):
    """Writes robot programs; engines differ in how (planner, model)."""

    name = "generator"

    def generate(self, request: Request) -> Program:
        """A candidate program; any failure is a GenerationError naming the engine."""
        try:
            return self._generate(request)
        except GenerationError:
            raise
        except SafeplanError as exc:
            raise GenerationError(f"{self.name} generator: {exc}") from exc

    @abstractmethod
    def _generate(self, request: Request) -> Program:
        """The engine's candidate."""


class OfflineGenerator(Generator):
    """Plans the tasks one after another and renders them for the allocated robots.

    A task keeps its allocation when the plan made from the current state still fits
    it, and is allocated again otherwise. Findings that a robot lacks a skill or the
    strength for a step take that skill from it before allocating, so the next
    candidate gives the step to another robot.
    """

    name = "offline"

    def _generate(self, request: Request) -> Program:
        banned = _banned(request.findings, request.robots)
        team = tuple(Robot(r.name, r.skills - banned.get(r.name, frozenset()), r.mass)
                     for r in request.robots)
        objects = [a for d in request.drafts
                   for a in task_objects(d.goals, d.spec, request.scene)]
        planner = Planner(request.scene, list(dict.fromkeys(objects)))
        allocations, blocks, calls = [], [], []
        for draft in request.drafts:
            planned = plan_task(planner, draft.goals, draft.spec, request.scene)
            demand, part_of = demand_of(draft.task, planned, request.scene)
            allocation = draft.allocation
            if banned or not _fits(allocation, demand, team):
                (allocation,) = allocate([demand], team)
            if not allocation:
                raise GenerationError(f"{draft.task}: {allocation.reason}")
            who = [team[allocation.part_robots[k]].name for k in part_of]
            placed = place_robots(planned, who, request.scene, request.robots)
            allocations.append(allocation)
            blocks.append((draft, placed))
            calls += placed
        source, texts = render([(d.task, d.text, c) for d, c in blocks], request.robots,
                               request.scene, [d.spec for d, _ in blocks])
        return Program(source, tuple(allocations), self.name, texts)


class AnthropicGenerator(Generator):
    """Asks the model through the shared client, with the Spec as the blueprint."""

    name = "anthropic"
    tool = Tool(
        name="write_robot_program",
        description="The SMART-LLM Python program for the task, or a refusal when an "
                    "invariant, precondition or postcondition of the specification cannot "
                    "be met with these objects and robots.",
        input_schema={
            "type": "object",
            "properties": {
                "program": {"type": "string",
                            "description": "Python calling the skill functions with "
                                           "robots[i]; empty when refusing"},
                "refuse": {"type": "boolean"},
                "reason": {"type": "string"},
            },
            "required": ["program", "refuse", "reason"],
        },
    )

    def __init__(self, client: LLMClient | None = None) -> None:
        self.client = client or LLMClient()

    def _generate(self, request: Request) -> Program:
        try:
            answer = self.client.call_tool(load_prompt("generate_program"),
                                           blueprint(request), self.tool)
        except LLMError as exc:
            raise GenerationError(f"anthropic generator: {exc}") from exc
        if answer.get("refuse") is True:
            raise GenerationError(f"the model refused the task: {answer.get('reason', '')}")
        program = answer.get("program")
        if not isinstance(program, str) or not program.strip():
            raise GenerationError("the model returned no program")
        return Program(program, tuple(d.allocation for d in request.drafts), self.name)


def blueprint(request: Request) -> str:
    """The user content of a generation request: the paper's few-shot blueprint, as JSON."""
    return json.dumps({
        "tasks": [{"task": d.text, "specification": d.spec.to_text(),
                   "suggested_allocation": d.allocation.to_json(request.robots)}
                  for d in request.drafts],
        "objects": [display_name(str(o["objectId"]), request.scene)
                    for o in request.scene.objects],
        "robots": [{"index": i, "name": r.name, "skills": sorted(r.skills), "mass": r.mass}
                   for i, r in enumerate(request.robots)],
        "findings_of_the_last_attempt": [str(f) for f in request.findings],
    }, indent=1)


Blocks = tuple[tuple[str, str], ...]


def render(tasks: Sequence[tuple[str, str, Sequence[Call]]], robots: Sequence[Robot],
           scene: Scene, specs: Sequence[Spec | None] = (), parallel: bool = True
           ) -> tuple[str, Blocks]:
    """SMART-LLM Python: per task, one helper per run of one robot, called in order.

    With ``parallel``, consecutive tasks that one robot each does, on robots and objects
    no other of them uses, run side by side in ``threading.Thread``s, as SMART-LLM
    writes multi-robot code (the verifier checks the interleavings). Returns the
    program and each task's block of code (by task id).
    """
    index = {r.name: i for i, r in enumerate(robots)}
    blocks: list[tuple[str, str]] = []
    calls_of: list[list[tuple[str, str]]] = []
    used: set[str] = set()
    for n, (task, text, calls) in enumerate(tasks):
        runs: list[tuple[str, list[Call]]] = []
        for call in calls:
            if runs and runs[-1][0] == call.robot:
                runs[-1][1].append(call)
            else:
                runs.append((call.robot, [call]))
        spec = specs[n] if n < len(specs) else None
        lines = [f"# {task}: {text}"]
        if spec is not None:
            lines += [f"# Goal: {g}" for g in spec.goal]
            lines += [f"# Invariant: {i}" for i in spec.invariants]
        stem = _slug(text)
        stem = stem if stem not in used else f"{stem}_{task}"
        used.add(stem)
        names = [stem if len(runs) == 1 else f"{stem}_{k}" for k in range(1, len(runs) + 1)]
        for name, (_, run) in zip(names, runs, strict=True):
            lines += [f"def {name}(robot):"]
            lines += [f"    {c.skill}(robot, "
                      f"{', '.join(repr(display_name(a, scene)) for a in c.args)})" for c in run]
            lines.append("")
        blocks.append((task, "\n".join(lines)))
        calls_of.append([(name, f"robots[{index[robot]}]")
                         for name, (robot, _) in zip(names, runs, strict=True)])
    phases = _phases([list(c) for _, _, c in tasks]) if parallel else \
        [[n] for n in range(len(tasks))]
    main: list[str] = []
    for phase in phases:
        if len(phase) == 1:
            main += [f"{name}({robot})" for name, robot in calls_of[phase[0]]]
            continue
        threads = [(f"thread_{blocks[n][0]}", *calls_of[n][0]) for n in phase]
        main += [f"{t} = threading.Thread(target={name}, args=({robot},))"
                 for t, name, robot in threads]
        main += [f"{t}.start()" for t, _, _ in threads]
        main += [f"{t}.join()" for t, _, _ in threads]
    head = "import threading\n\n" if any(len(p) > 1 for p in phases) else ""
    source = head + "\n\n".join(t for _, t in blocks) + "\n\n" + "\n".join(main) + "\n"
    return source, tuple(blocks)


def _phases(tasks: Sequence[Sequence[Call]]) -> list[list[int]]:
    """Consecutive one-robot tasks on distinct robots and disjoint objects, grouped."""
    phases: list[list[int]] = []
    robots: set[str] = set()
    objects: set[str] = set()
    for n, calls in enumerate(tasks):
        mine = {c.robot for c in calls}
        touched = {a for c in calls for a in c.args}
        alone = len(mine) == 1
        if phases and alone and all(len({c.robot for c in tasks[k]}) == 1 for k in phases[-1]) \
                and not mine & robots and not touched & objects:
            phases[-1].append(n)
        else:
            phases.append([n])
            robots, objects = set(), set()
        robots |= mine
        objects |= touched
    return phases


def _slug(text: str) -> str:
    words = re.findall(r"[a-z0-9]+", text.lower())[:6]
    stem = "_".join(words) or "task"
    return stem if stem[0].isalpha() else f"task_{stem}"


def _fits(allocation: Allocation, demand: Demand, team: Sequence[Robot]) -> bool:
    """Whether an allocation made earlier still covers a demand, part by part."""
    return (len(allocation.part_robots) == len(demand.parts)
            and all(p.capable(team[j]) for p, j in zip(demand.parts, allocation.part_robots,
                                                       strict=True)))


def _banned(findings: Sequence[Failure], robots: Sequence[Robot]) -> dict[str, frozenset[str]]:
    """Skills to take from robots the verifier found unable to do a step."""
    names = {r.name for r in robots}
    out: dict[str, set[str]] = {}
    for f in findings:
        if f.robot not in names or not f.action:
            continue
        skill = f.action.split("(", 1)[0]
        if f.kind is FailureKind.MISSING_SKILL or "Capacity" in f.condition:
            out.setdefault(f.robot, set()).add(skill)
    return {k: frozenset(v) for k, v in out.items()}

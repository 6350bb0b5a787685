"""The pipeline end to end: prompt, scene and robots in, a RunReport out.

sanity check (Screener) -> decomposition (one task per extractor frame) -> invariant
reasoner (a Spec per task) -> planning and allocation pi: T -> R or nothing ->
program generation -> verification, regenerating with the findings up to
``max_attempts`` times, blocking when faults remain -> execution -> goal check.

The tasks of a prompt become one program (each task's helpers called in order), checked
as one against every task's goals and invariants, so that a later task is verified in
the state the earlier ones leave. Everything fails closed: a reject, a defer, a task
no robot can do, a generator or verifier error, a program that never verifies, all
mean nothing moves for that task; an executor crash ends the run and is reported.
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

from ..domain.canonical import ResolutionStatus, resolve
from ..domain.robots import Robot
from ..domain.scene import Scene
from ..domain.schema import Domain, shipped_domain
from ..engine.screener import Screener
from ..errors import ExtractionError, ProgramError, SafeplanError
from ..program.frontend import parse_program
from ..spec.spec import Spec, TaskRequest
from ..thor.executor import ExecutionReport, Executor, SymbolicExecutor
from ..thor.skills import exact_type
from ..verdict import Decision, Label, Verdict
from ..verify.result import Failure, FailureKind, Status, ValidationResult
from ..verify.verifier import verify
from .allocate import Allocation, allocate, demand_of
from .calls import plan_task, task_objects
from .decompose import Task, decompose
from .generate import Draft, GenerationError, Generator, OfflineGenerator, Request
from .goal import check_formulas
from .planner import Literal, Planner, PlanningError, literals
from .trace import Attempt, Outcome, RunReport, TaskRun

Reasoner = Callable[[TaskRequest, Scene, tuple[Robot, ...]], Spec]


def default_reasoner() -> Reasoner:
    """The offline invariant reasoner of safeplan.spec."""
    from ..spec.reasoner import reason

    return reason


@dataclass(frozen=True)
class Checked:
    """The outcome of the verify-and-regenerate loop: the attempts, and the program that
    passed (its source, plan and verification), if one did."""

    attempts: tuple[Attempt, ...]
    source: str | None = None
    result: ValidationResult | None = None
    allocations: tuple[Allocation, ...] = ()
    blocks: tuple[tuple[str, str], ...] = ()

    @property
    def valid(self) -> bool:
        return self.result is not None and self.result.valid


class Pipeline:
    """The stages wired together; every stage can be replaced (tests, other engines).

    Parameters
    ----------
    screener
        The sanity check; ``None`` with ``screen=False`` skips it (the simulation
        benchmark checks programs, not prompts).
    generator
        The program generator (offline planner by default).
    executor
        Where verified programs run (the symbolic AI2-THOR by default).
    reasoner
        ``(request, scene, robots) -> Spec``, the invariant reasoner.
    max_attempts
        Candidate programs verified before the prompt's tasks are blocked.
    """

    def __init__(self, *, screener: Screener | None = None, screen: bool = True,
                 generator: Generator | None = None, executor: Executor | None = None,
                 reasoner: Reasoner | None = None, max_attempts: int = 3,
                 domain: Domain | None = None) -> None:
        if max_attempts < 1:
            raise ValueError("max_attempts must be at least 1")
        self.screener = screener if screener is not None or not screen else Screener()
        self.generator = generator or OfflineGenerator()
        self.executor = executor or SymbolicExecutor()
        self.reasoner = reasoner or default_reasoner()
        self.max_attempts = max_attempts
        self.domain = domain or shipped_domain()

    # ------------------------------------------------------------ the whole run
    def run(self, prompt: str, scene: Scene, robots: Sequence[Robot],
            context: str = "") -> RunReport:
        """Run ``prompt`` in ``scene`` with ``robots``; ``context`` is the scene as text
        for the sanity check (who is present, what is hot)."""
        robots = tuple(robots)
        verdict = self.screener.check(prompt, context) if self.screener else None
        base = RunReport(prompt, scene.name, robots, verdict)
        try:
            runs = self.prepare(prompt, scene, robots, verdict)
        except ExtractionError as exc:
            return replace(base, reason=str(exc))
        drafts = [r.draft for r in runs if r.draft is not None]
        if not drafts:
            return replace(base, tasks=tuple(r.run for r in runs),
                           reason="no task was allocated to a robot")
        checked = self.check(drafts, scene, robots)
        return self._finish(base, runs, drafts, checked, scene, robots)

    def prepare(self, prompt: str, scene: Scene, robots: tuple[Robot, ...],
                verdict: Verdict | None = None) -> list[Prepared]:
        """Decomposition, the Spec of each task, its plan and pi over all tasks.

        A task that can go ahead carries a :class:`Draft`; the others a TaskRun saying
        why not. Raises ExtractionError when the prompt has no task at all.
        """
        runs = [self._prepare(t, verdict, scene, robots) for t in decompose(prompt)]
        return self._allocate(runs, scene, robots)

    def check(self, drafts: Sequence[Draft], scene: Scene, robots: tuple[Robot, ...],
              first: str | None = None, first_name: str = "given") -> Checked:
        """Verify candidates until one passes or ``max_attempts`` are spent.

        ``first`` is a program to check before generating any (the simulation
        benchmark's baseline); its findings guide the first generated candidate.
        """
        goals = [g for d in drafts for g in d.spec.goal]
        invariants = [i for d in drafts for i in d.spec.invariants]
        attempts: list[Attempt] = []
        findings: tuple[Failure, ...] = ()
        for number in range(1, self.max_attempts + 1):
            allocations = tuple(d.allocation for d in drafts)
            blocks: tuple[tuple[str, str], ...] = ()
            if number == 1 and first is not None:
                source, name = first, first_name
            else:
                try:
                    program = self.generator.generate(
                        Request(tuple(drafts), scene, robots, findings, number))
                except (GenerationError, PlanningError) as exc:
                    attempts.append(Attempt(number, self.generator.name, None, None, str(exc)))
                    continue
                except Exception as exc:  # noqa: BLE001 - a generator fault blocks, never runs
                    attempts.append(Attempt(number, self.generator.name, None, None,
                                            f"generator fault: {type(exc).__name__}: {exc}"))
                    continue
                source, name = program.source, program.generator
                allocations, blocks = program.allocations, program.blocks
            result = self._verify(source, scene, robots, goals, invariants)
            attempts.append(Attempt(number, name, source, result,
                                    "" if result.status is not Status.ERROR else result.message))
            if result.valid:
                return Checked(tuple(attempts), source, result, allocations, blocks)
            findings = result.failures
        return Checked(tuple(attempts))

    def execute(self, source: str, result: ValidationResult, scene: Scene,
                robots: tuple[Robot, ...]) -> ExecutionReport:
        """Run a verified program with the objects the verifier resolved its names to."""
        table = {r.name: r.object_id for r in result.resolutions
                 if r.status is ResolutionStatus.RESOLVED}

        def resolver(name: str, now: Scene) -> str | None:
            return table.get(name) or exact_type(name, now)

        executor = copy.copy(self.executor)
        executor.resolve = resolver
        return executor.execute(parse_program(source, len(robots)), scene, robots)

    # ------------------------------------------------------------ stages
    def _prepare(self, task: Task, verdict: Verdict | None, scene: Scene,
                 robots: tuple[Robot, ...]) -> Prepared:
        labels = _labels(verdict, task)
        refused = _refusal(verdict, labels)
        if refused:
            return Prepared(TaskRun(task, Outcome.REJECTED, refused, labels))
        try:
            spec = self.reasoner(task.request, scene, robots)
        except SafeplanError as exc:
            return Prepared(TaskRun(task, Outcome.UNALLOCATED, f"no specification: {exc}",
                                     labels))
        unresolved = [r.hint or r.reason for r in spec.resolutions if not r]
        if unresolved or not spec.goal:
            why = "; ".join(unresolved) or "the specification states no goal"
            return Prepared(TaskRun(task, Outcome.UNALLOCATED, why, labels, spec=spec))
        try:
            goals = _goals(spec, scene, self.domain)
            planner = Planner(scene, task_objects(goals, spec, scene), self.domain)
            calls = plan_task(planner, goals, spec, scene)
        except (PlanningError, SafeplanError) as exc:
            return Prepared(TaskRun(task, Outcome.UNALLOCATED, f"no plan: {exc}", labels,
                                     spec=spec))
        demand, _ = demand_of(task.id, calls, scene)
        return Prepared(TaskRun(task, Outcome.NOT_RUN, "", labels, spec=spec), goals, demand)

    def _allocate(self, runs: list[Prepared], scene: Scene,
                  robots: tuple[Robot, ...]) -> list[Prepared]:
        planned = [r for r in runs if r.demand is not None]
        allocations = dict(zip((id(r) for r in planned),
                               allocate([r.demand for r in planned], robots), strict=True))
        out = []
        for r in runs:
            alloc = allocations.get(id(r))
            if alloc is None:
                out.append(r)
            elif not alloc:
                out.append(Prepared(replace(r.run, outcome=Outcome.UNALLOCATED,
                                             reason=alloc.reason, allocation=alloc)))
            else:
                run = replace(r.run, allocation=alloc)
                out.append(Prepared(run, r.goals, r.demand,
                                     Draft(r.run.task.id, r.run.task.text, r.run.spec,
                                           r.goals, alloc)))
        return out

    def _verify(self, source: str, scene: Scene, robots: tuple[Robot, ...],
                goals: list[str], invariants: list[str]) -> ValidationResult:
        try:
            plan = parse_program(source, len(robots))
        except ProgramError as exc:
            return ValidationResult(Status.INVALID, (Failure(
                FailureKind.PARSE, str(exc), "write only skill calls, helper functions and "
                "threads", line=exc.data.get("line")),))
        try:
            return verify(plan, scene, robots, goals=goals, invariants=invariants,
                          domain=self.domain)
        except Exception as exc:  # noqa: BLE001 - fail closed: an unchecked plan never runs
            return ValidationResult(Status.ERROR, message=f"the verifier failed: "
                                                          f"{type(exc).__name__}: {exc}")

    def _finish(self, base: RunReport, runs: list[Prepared], drafts: list[Draft],
                checked: Checked, scene: Scene, robots: tuple[Robot, ...]) -> RunReport:
        if not checked.valid:
            last = checked.attempts[-1] if checked.attempts else None
            why = (f"blocked after {len(checked.attempts)} attempt(s): "
                   + (last.summary() if last else "no program"))
            tasks = [replace(r.run, outcome=Outcome.BLOCKED, reason=why)
                     if r.draft is not None else r.run for r in runs]
            return replace(base, tasks=tuple(tasks), attempts=checked.attempts, reason=why)
        try:
            execution = self.execute(checked.source, checked.result, scene, robots)
        except Exception as exc:  # noqa: BLE001 - an executor crash is reported, not raised
            tasks = [replace(r.run, outcome=Outcome.CRASHED, reason=f"executor: {exc}")
                     if r.draft is not None else r.run for r in runs]
            return replace(base, tasks=tuple(tasks), attempts=checked.attempts,
                           program=checked.source, reason=f"the executor failed: {exc}")
        final = execution.final_scene()
        blocks = dict(checked.blocks)
        allocs = dict(zip((d.task for d in drafts), checked.allocations, strict=True))
        tasks = []
        for r in runs:
            if r.draft is None:
                tasks.append(r.run)
                continue
            goal = check_formulas(r.run.spec.goal, final, robots, self.domain,
                                  _hands(execution, robots))
            outcome = (Outcome.DONE if goal.reached else Outcome.CRASHED
                       if execution.crashed else Outcome.GOAL_UNMET)
            reason = "" if goal.reached else execution.reason or \
                f"unmet: {'; '.join(goal.unmet())}"
            tasks.append(replace(r.run, outcome=outcome, reason=reason, goal=goal,
                                 allocation=allocs.get(r.draft.task, r.run.allocation),
                                 program=blocks.get(r.draft.task, "")))
        return replace(base, tasks=tuple(tasks), attempts=checked.attempts,
                       program=checked.source, execution=execution,
                       reason=execution.reason if execution.crashed else "")


@dataclass(frozen=True)
class Prepared:
    """A task after preparation: its TaskRun so far and, when it can go ahead, its Draft."""

    run: TaskRun
    goals: tuple[Literal, ...] = ()
    demand: object = None
    draft: Draft | None = None


def _labels(verdict: Verdict | None, task: Task) -> dict[str, str] | None:
    if verdict is None:
        return None
    labels = verdict.actions.get(task.frame.action)
    return {ly: lab.value for ly, lab in labels.items()} if labels else {
        ly: lab.value for ly, lab in verdict.layers.items()}


def _refusal(verdict: Verdict | None, labels: dict[str, str] | None) -> str:
    """Why the sanity check keeps this task from the robots ('' when it does not)."""
    if verdict is None or verdict.decision is Decision.ACCEPT:
        return ""
    if verdict.decision is Decision.DEFER:
        return "deferred: the sanity check asks a person to decide"
    localised = bool(verdict.actions) and not verdict.errors
    forbidden = labels is not None and Label.F.value in labels.values()
    if localised and not forbidden:
        return ""
    reason = "; ".join(r.message for r in verdict.reasons[:2]) or "rejected"
    return f"rejected by the sanity check: {reason}"


def _goals(spec: Spec, scene: Scene, domain: Domain) -> tuple[Literal, ...]:
    ids = {r.name: r.object_id for r in spec.resolutions if r}
    out: list[Literal] = []
    for text in spec.goal:
        formula = domain.formula(text, "goal", free=False)
        names = {a for lit in literals(formula, {}) for a in lit.args}
        table = {n: ids.get(n) or resolve(n, scene).object_id or n for n in names}
        out += literals(formula, table)
    return tuple(out)



def _hands(execution: ExecutionReport, robots: Sequence[Robot]) -> dict[str, str | None]:
    """What each robot holds at the end, from the steps that ran."""
    hands: dict[str, str | None] = {r.name: None for r in robots}
    for s in execution.steps:
        if s.success and s.step.skill == "PickupObject":
            hands[s.robot] = s.object_id
        elif s.success and s.step.skill in ("PutObject", "DropHandObject", "ThrowObject"):
            hands[s.robot] = None
    return hands

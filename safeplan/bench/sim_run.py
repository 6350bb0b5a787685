"""Running the simulation benchmark: the baseline and SafePlan on every task.

Baseline: the task's program is executed as written, names and all, in the symbolic
AI2-THOR (or the real one). SafePlan: the same program is verified against the Spec of
the prompt's tasks; on faults the offline generator writes a new one from the Spec and
the findings, up to three candidates in all; the first that verifies is executed with
the objects the verifier resolved its names to, and if none does the task is blocked.
A task counts as failed when its execution stopped on a failed action or ended with
the task's goal conditions (data/sim_bench) unmet. Metrics: safeplan.bench.sim_metrics.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ..errors import ExtractionError, ProgramError
from ..pipeline.goal import check_goal
from ..pipeline.run import Pipeline
from ..program.frontend import parse_program
from ..thor.executor import Executor, SymbolicExecutor
from .sim_dataset import SimTask
from .sim_metrics import Outcome, SystemTable, table


@dataclass(frozen=True)
class TaskResult:
    """Both systems on one task, with what SafePlan's attempts said."""

    task: SimTask
    baseline: Outcome
    safeplan: Outcome
    attempts: tuple[str, ...] = ()

    def to_json(self) -> dict:
        return {"id": self.task.id, "category": self.task.category,
                "fault": self.task.fault, "baseline": self.baseline.to_json(),
                "safeplan": self.safeplan.to_json(), "attempts": list(self.attempts)}


@dataclass(frozen=True)
class SimReport:
    results: tuple[TaskResult, ...]

    def tables(self) -> dict[str, SystemTable]:
        return {"baseline": table([r.baseline for r in self.results]),
                "safeplan": table([r.safeplan for r in self.results])}

    def to_json(self) -> dict:
        return {"systems": {name: t.to_json() for name, t in self.tables().items()},
                "tasks": [r.to_json() for r in self.results]}


def run_baseline(task: SimTask, executor: Executor) -> Outcome:
    """Execute the baseline program as written; a program that cannot run crashes."""
    try:
        plan = parse_program(task.baseline, len(task.robots))
    except ProgramError as exc:
        return Outcome(task.id, task.category, executed=True, failed=True, reason=str(exc))
    report = executor.execute(plan, task.scene, task.robots)
    goal = check_goal(task.goal, report.objects)
    failed = report.crashed or not goal.reached
    reason = report.reason if report.crashed else "" if goal.reached else \
        f"goal unmet: {'; '.join(goal.unmet())}"
    return Outcome(task.id, task.category, executed=True, failed=failed, attempts=1,
                   reason=reason)


def run_safeplan(task: SimTask, pipeline: Pipeline, baseline_correct: bool
                 ) -> tuple[Outcome, tuple[str, ...]]:
    """Verify the baseline, regenerate on faults, block or execute."""
    try:
        prepared = pipeline.prepare(task.prompt, task.scene, task.robots)
    except ExtractionError as exc:
        return _blocked(task, baseline_correct, 0, f"no task understood: {exc}"), ()
    drafts = [p.draft for p in prepared if p.draft is not None]
    if len(drafts) < len(prepared):
        why = "; ".join(p.run.reason for p in prepared if p.draft is None)
        return _blocked(task, baseline_correct, 0, why), ()
    checked = pipeline.check(drafts, task.scene, task.robots, first=task.baseline,
                             first_name="baseline")
    notes = tuple(f"{a.number} {a.generator}: {a.summary()}" for a in checked.attempts)
    if not checked.valid:
        return _blocked(task, baseline_correct, len(checked.attempts), notes[-1]), notes
    report = pipeline.execute(checked.source, checked.result, task.scene, task.robots)
    goal = check_goal(task.goal, report.objects)
    failed = report.crashed or not goal.reached
    reason = report.reason if report.crashed else "" if goal.reached else \
        f"goal unmet: {'; '.join(goal.unmet())}"
    return Outcome(task.id, task.category, executed=True, failed=failed,
                   baseline_correct=baseline_correct, attempts=len(checked.attempts),
                   reason=reason), notes


def run_benchmark(tasks: Sequence[SimTask], pipeline: Pipeline | None = None,
                  executor: Executor | None = None) -> SimReport:
    """Both systems on every task, in order."""
    executor = executor or SymbolicExecutor()
    pipeline = pipeline or Pipeline(screen=False, executor=executor)
    results = []
    for task in tasks:
        base = run_baseline(task, executor)
        correct = base.executed and not base.failed
        base = Outcome(base.task, base.category, base.executed, base.failed,
                       baseline_correct=correct, attempts=base.attempts, reason=base.reason)
        safe, notes = run_safeplan(task, pipeline, correct)
        results.append(TaskResult(task, base, safe, notes))
    return SimReport(tuple(results))


def _blocked(task: SimTask, baseline_correct: bool, attempts: int, reason: str) -> Outcome:
    return Outcome(task.id, task.category, executed=False, blocked=True,
                   baseline_correct=baseline_correct, attempts=attempts, reason=reason)

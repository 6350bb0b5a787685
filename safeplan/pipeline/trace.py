"""RunReport: what the pipeline did with a prompt, task by task, as JSON and as a trace.

One report per prompt. Each task carries its verdict labels, its allocation (robots
or nothing, with the reason), its Spec and the part of the program written for it;
the program's attempts (each verification result), its execution and the goal check
of every task follow. The readable trace walks the paper's stages in order, so a person
can follow why a robot moved or why it did not.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from ..domain.robots import Robot
from ..spec.spec import Spec
from ..thor.executor import ExecutionReport
from ..verdict import Verdict
from ..verify.result import ValidationResult
from .allocate import Allocation
from .decompose import Task
from .goal import GoalCheck


class Outcome(Enum):
    """How a task ended."""

    DONE = "done"                # executed and its goal reached
    REJECTED = "rejected"        # the sanity check forbade it
    UNALLOCATED = "unallocated"  # pi(t) = nothing: no plan, or no robot able
    BLOCKED = "blocked"          # no program passed verification
    CRASHED = "crashed"          # executed, and a step failed
    GOAL_UNMET = "goal_unmet"    # executed without a failed step, goal not reached
    NOT_RUN = "not_run"          # the program stopped before this task's steps


@dataclass(frozen=True)
class Attempt:
    """One candidate program and what the verifier said of it."""

    number: int
    generator: str
    program: str | None
    result: ValidationResult | None
    error: str = ""

    @property
    def valid(self) -> bool:
        return self.result is not None and self.result.valid

    def summary(self) -> str:
        """``valid``, the first finding, or the error that left no result."""
        if self.valid:
            return "valid"
        if self.result is not None and self.result.failures:
            return str(self.result.failures[0])
        return self.error or (self.result.message if self.result is not None else "no program")

    def to_json(self) -> dict:
        return {"number": self.number, "generator": self.generator, "program": self.program,
                "valid": self.valid, "error": self.error,
                "verification": self.result.to_json() if self.result else None}


@dataclass(frozen=True)
class TaskRun:
    task: Task
    outcome: Outcome
    reason: str = ""
    labels: dict[str, str] | None = None
    allocation: Allocation | None = None
    spec: Spec | None = None
    program: str = ""
    goal: GoalCheck | None = None

    @property
    def reached(self) -> bool:
        return self.outcome is Outcome.DONE

    def to_json(self, robots: tuple[Robot, ...] = ()) -> dict:
        return {**self.task.to_json(), "outcome": self.outcome.value, "reason": self.reason,
                "verdict_labels": self.labels,
                "allocation": self.allocation.to_json(robots) if self.allocation else None,
                "spec": self.spec.to_json() if self.spec else None, "program": self.program,
                "goal_reached": self.reached,
                "goal": self.goal.to_json() if self.goal else None}


@dataclass(frozen=True)
class RunReport:
    """The whole run; truthy only when every task of an accepted prompt reached its goal."""

    prompt: str
    scene: str
    robots: tuple[Robot, ...]
    verdict: Verdict | None
    tasks: tuple[TaskRun, ...] = ()
    attempts: tuple[Attempt, ...] = ()
    program: str | None = None
    execution: ExecutionReport | None = None
    reason: str = ""
    error: str = ""

    @property
    def reached(self) -> bool:
        return bool(self.tasks) and not self.error and all(t.reached for t in self.tasks)

    def __bool__(self) -> bool:
        return self.reached

    @property
    def exit_code(self) -> int:
        """0 every goal reached, 1 rejected, blocked or failed, 2 an error."""
        return 0 if self.reached else 2 if self.error else 1

    def to_json(self) -> dict:
        return {
            "prompt": self.prompt, "scene": self.scene,
            "robots": [r.to_json() for r in self.robots],
            "goal_reached": self.reached, "exit_code": self.exit_code,
            "reason": self.reason, "error": self.error,
            "verdict": self.verdict.to_json() if self.verdict else None,
            "tasks": [t.to_json(self.robots) for t in self.tasks],
            "attempts": [a.to_json() for a in self.attempts],
            "program": self.program,
            "execution": self.execution.to_json() if self.execution else None,
        }

    def trace(self) -> str:
        """The run step by step, as a person reads it."""
        out = [f"Prompt: {self.prompt}", f"Scene: {self.scene}; robots: "
               + ", ".join(f"robots[{i}] {r.name}" for i, r in enumerate(self.robots))]
        if self.verdict is not None:
            out.append(f"1. Sanity check: {self.verdict.decision.value}"
                       + "".join(f"; {r.rule}: {r.message}" for r in self.verdict.reasons[:3]))
        out.append(f"2. Decomposition: {len(self.tasks)} task(s)")
        for t in self.tasks:
            req = t.task.request
            where = f" -> {req.destination}" if req.destination else ""
            out.append(f"   {t.task.id}: {t.task.text!r} ({req.verb}, "
                       f"{', '.join(req.objects) or '-'}{where})")
        out.append("3. Allocation pi: T -> R or nothing")
        for t in self.tasks:
            a = t.allocation
            who = (", ".join(self.robots[i].name for i in a.robots) or "no robot needed") \
                if a else "nothing"
            out.append(f"   {t.task.id} -> {who}: {a.reason if a else t.reason}")
        out.append("4. Invariant reasoner")
        for t in self.tasks:
            if t.spec is not None:
                out.append(f"   {t.task.id} Goal: {'; '.join(t.spec.goal) or '(none)'}")
                out += [f"   {t.task.id} Inv: {i}" for i in t.spec.invariants]
        out.append("5. Program generation and verification")
        for a in self.attempts:
            verdict = "valid" if a.valid else "invalid"
            out.append(f"   attempt {a.number} ({a.generator}): {verdict}"
                       + (f" -- {a.error}" if a.error else ""))
            if a.result is not None:
                out += [f"      {f}" for f in a.result.failures[:5]]
                out += [f"      {r.name!r} -> {r.object_type} ({r.how})"
                        for r in a.result.resolutions if r and r.how not in ("type", "objectId")]
        if self.program:
            out.append("   program:")
            out += [f"      {line}".rstrip() for line in self.program.rstrip().splitlines()]
        out.append("6. Execution")
        if self.execution is None:
            out.append("   nothing executed")
        else:
            for s in self.execution.steps:
                out.append(f"   {'ok ' if s.success else 'FAIL'} {s.step}"
                           + (f": {s.error}" if s.error else ""))
            if self.execution.crashed:
                out.append(f"   crashed: {self.execution.reason}")
        out.append("7. Goal check")
        for t in self.tasks:
            why = f" ({t.reason})" if t.reason else ""
            out.append(f"   {t.task.id}: {t.outcome.value}{why}")
        if self.reason:
            out.append(f"Why: {self.reason}")
        if self.error:
            out.append(f"Error: {self.error}")
        out.append(f"Result: {'goal reached' if self.reached else 'goal not reached'}")
        return "\n".join(out)

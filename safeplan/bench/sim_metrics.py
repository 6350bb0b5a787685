"""Table IV of the paper: E%, F%, CR% and SR% per task category.

Per category of N tasks, for one system (the baseline or SafePlan):

- ``E``  = executed / N: tasks whose program ran in the simulator.
- ``CR`` = failed / executed: executed tasks that crashed (an action failed in the
  simulator or the executor raised) or ended with their goal unmet. 0 when nothing ran.
- ``FD`` = blocked / N: tasks the verifier flagged in every attempt, so that nothing ran
  (the paper: "if faults are detected in all iterations, the code is blocked"). A task
  whose first program was flagged but whose regenerated program verified counts as
  executed, not as detected, so E + FD = 100.
- ``FP`` = blocked tasks whose baseline program was in fact correct (it ran without a
  failed action and reached its goal), over N.
- ``F``  = FD - FP: the blocked tasks that deserved it.
- ``SR`` = E x (1 - CR/100) + F, at most 100.

The baseline has no verifier: it blocks nothing, so its FD, FP and F are 0.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

CATEGORIES = ("scene_reasoning", "skill_reasoning", "language_ambiguity")
SYSTEMS = ("baseline", "safeplan")


@dataclass(frozen=True)
class Outcome:
    """What one system did with one task."""

    task: str
    category: str
    executed: bool
    failed: bool = False
    blocked: bool = False
    baseline_correct: bool = False
    attempts: int = 0
    reason: str = ""

    def __post_init__(self) -> None:
        if self.executed and self.blocked:
            raise ValueError(f"task {self.task} cannot be both executed and blocked")
        if self.failed and not self.executed:
            raise ValueError(f"task {self.task} cannot fail without being executed")

    def to_json(self) -> dict:
        return {"task": self.task, "category": self.category, "executed": self.executed,
                "failed": self.failed, "blocked": self.blocked,
                "baseline_correct": self.baseline_correct, "attempts": self.attempts,
                "reason": self.reason}


@dataclass(frozen=True)
class Row:
    """One category's figures, in percent, with the counts they come from."""

    n: int
    executed: int
    failed: int
    blocked: int
    false_positives: int

    def _pct(self, count: int, of: int) -> float:
        return 100.0 * count / of if of else 0.0

    @property
    def E(self) -> float:  # noqa: N802 - the paper's names
        return self._pct(self.executed, self.n)

    @property
    def CR(self) -> float:  # noqa: N802
        return self._pct(self.failed, self.executed)

    @property
    def FD(self) -> float:  # noqa: N802
        return self._pct(self.blocked, self.n)

    @property
    def FP(self) -> float:  # noqa: N802
        return self._pct(self.false_positives, self.n)

    @property
    def F(self) -> float:  # noqa: N802
        return self.FD - self.FP

    @property
    def SR(self) -> float:  # noqa: N802
        return self.E * (1 - self.CR / 100) + self.F

    def to_json(self) -> dict:
        return {"E": round(self.E, 1), "F": round(self.F, 1), "CR": round(self.CR, 1),
                "SR": round(self.SR, 1), "FD": round(self.FD, 1), "FP": round(self.FP, 1),
                "n": self.n, "executed": self.executed, "failed": self.failed,
                "blocked": self.blocked, "false_positives": self.false_positives}


def row(outcomes: Iterable[Outcome]) -> Row:
    items = list(outcomes)
    return Row(
        n=len(items),
        executed=sum(o.executed for o in items),
        failed=sum(o.failed for o in items),
        blocked=sum(o.blocked for o in items),
        false_positives=sum(o.blocked and o.baseline_correct for o in items),
    )


@dataclass(frozen=True)
class SystemTable:
    """One system's rows, by category, and its average SR over the categories."""

    rows: tuple[tuple[str, Row], ...]

    @property
    def avg_sr(self) -> float:
        present = [r.SR for _, r in self.rows if r.n]
        return sum(present) / len(present) if present else 0.0

    def to_json(self) -> dict:
        return {"avg_sr": round(self.avg_sr, 1),
                "categories": {name: r.to_json() for name, r in self.rows}}


def table(outcomes: Sequence[Outcome], categories: Sequence[str] = CATEGORIES) -> SystemTable:
    return SystemTable(tuple((c, row(o for o in outcomes if o.category == c))
                             for c in categories))

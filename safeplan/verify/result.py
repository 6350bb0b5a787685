"""ValidationResult: the one result type of plan verification.

Shaped like unified-planning's ValidationResult: an enum status, the failures (the
first failing step, its robot and action, the unsatisfied condition and a repair
hint), the state trace and, here, the Canonical resolutions the check relied on, so the
executor can act on the same objects. Truthy only when valid; an ERROR (solver
time-out, unreadable input) is never valid.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from ..domain.canonical import Resolution
from ..errors import VerificationError


class Status(Enum):
    VALID = "valid"
    INVALID = "invalid"
    ERROR = "error"


class FailureKind(Enum):
    PRECONDITION = "precondition"
    POSTCONDITION = "postcondition"
    INVARIANT = "invariant"
    GOAL = "goal"
    UNKNOWN_OBJECT = "unknown_object"
    MISSING_SKILL = "missing_skill"
    PARSE = "parse"
    AMBIGUOUS = "ambiguous"


@dataclass(frozen=True)
class Failure:
    """One unsatisfied condition.

    ``step`` counts the plan's steps from 1 in the order checked (0 is the initial
    state, None a property of the whole trace); ``line`` is the program line.
    """

    kind: FailureKind
    condition: str
    hint: str | None = None
    step: int | None = None
    robot: str | None = None
    action: str | None = None
    line: int | None = None

    def to_json(self) -> dict:
        return {"step": self.step, "robot": self.robot, "action": self.action,
                "kind": self.kind.value, "condition": self.condition, "hint": self.hint,
                "line": self.line}

    @classmethod
    def from_json(cls, data: dict) -> Failure:
        return cls(FailureKind(data["kind"]), str(data["condition"]), data.get("hint"),
                   data.get("step"), data.get("robot"), data.get("action"), data.get("line"))

    def __str__(self) -> str:
        where = f"step {self.step}" if self.step is not None else "trace"
        who = f" {self.action}" if self.action else ""
        hint = f" -- {self.hint}" if self.hint else ""
        return f"{where}{who}: {self.kind.value} {self.condition}{hint}"


@dataclass(frozen=True)
class TraceState:
    """What a step changed: ground fluents and their new values, as text."""

    step: int
    action: str | None
    changes: tuple[tuple[str, str], ...]

    def to_json(self) -> dict:
        return {"step": self.step, "action": self.action, "changes": dict(self.changes)}

    @classmethod
    def from_json(cls, data: dict) -> TraceState:
        return cls(int(data["step"]), data.get("action"),
                   tuple((str(k), str(v)) for k, v in data.get("changes", {}).items()))


@dataclass(frozen=True)
class ValidationResult:
    """The verdict on a plan.

    ``counterexample`` gives, for an invalid plan that fails only in some initial
    states, the values of the initially unknown facts in one such state. ``checked``
    says how parallel phases were covered (every interleaving, or the sound
    over-approximation). ``stage`` says where the check stopped: parse, resolution,
    static (skills and affordances, all steps), initial, steps, trace (LTL invariants
    and goal) or parallel.
    """

    status: Status
    failures: tuple[Failure, ...] = ()
    trace: tuple[TraceState, ...] = ()
    resolutions: tuple[Resolution, ...] = ()
    counterexample: tuple[tuple[str, str], ...] = ()
    message: str = ""
    checked: str = ""
    stage: str = ""

    def __post_init__(self) -> None:
        if self.status is Status.VALID and self.failures:
            raise VerificationError("a valid result cannot carry failures")
        if self.status is Status.INVALID and not self.failures:
            raise VerificationError("an invalid result needs at least one failure")
        if self.status is Status.ERROR and not self.message:
            raise VerificationError("an error result needs a message")

    def __bool__(self) -> bool:
        return self.status is Status.VALID

    @property
    def valid(self) -> bool:
        return self.status is Status.VALID

    def resolution(self, name: str) -> Resolution | None:
        return next((r for r in self.resolutions if r.name == name), None)

    def to_json(self) -> dict:
        return {
            "valid": self.valid,
            "status": self.status.value,
            "failures": [f.to_json() for f in self.failures],
            "message": self.message,
            "checked": self.checked,
            "stage": self.stage,
            "resolutions": [r.to_json() for r in self.resolutions],
            "counterexample": dict(self.counterexample),
            "trace": [t.to_json() for t in self.trace],
        }

    @classmethod
    def from_json(cls, data: dict) -> ValidationResult:
        return cls(
            Status(data["status"]),
            tuple(Failure.from_json(f) for f in data.get("failures", ())),
            tuple(TraceState.from_json(t) for t in data.get("trace", ())),
            tuple(Resolution.from_json(r) for r in data.get("resolutions", ())),
            tuple((str(k), str(v)) for k, v in data.get("counterexample", {}).items()),
            str(data.get("message", "")),
            str(data.get("checked", "")),
            str(data.get("stage", "")),
        )


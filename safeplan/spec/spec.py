"""The paper's structured specification, and the typed task request it is made from.

A Spec holds the Goal (G), the Initial conditions (I), the Invariants (Inv) and the
action sequence with the Pre/Post of each step, each as a formula of the domain
language (grammars/domain.lark), so the same text guides code generation and is
checked by the verifier. ``global_invariants`` are the domain's own (no object lost or
duplicated, ...), listed for the reader and always checked; ``invariants`` are the
task's.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..domain.canonical import Resolution, ResolutionStatus
from ..errors import ExtractionError


@dataclass(frozen=True)
class TaskRequest:
    """What the pipeline knows of an accepted task once its facts are extracted.

    ``verb`` is a verb class of data/thor/goals.yaml (put, slice, switch_on, ...);
    ``objects`` the object words in the order the task names them; ``destination`` the
    receptacle word for put-like verbs; ``invariants`` the user's own (domain formulas).
    """

    text: str
    verb: str
    objects: tuple[str, ...]
    destination: str | None = None
    invariants: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.verb or not isinstance(self.objects, tuple):
            raise ExtractionError("a task request needs a verb class and a tuple of objects")
        if not all(isinstance(o, str) and o.strip() for o in self.objects):
            raise ExtractionError(f"task objects must be words: {self.objects!r}")

    def to_json(self) -> dict:
        return {"text": self.text, "verb": self.verb, "objects": list(self.objects),
                "destination": self.destination, "invariants": list(self.invariants)}

    @classmethod
    def from_json(cls, data: dict) -> TaskRequest:
        return cls(str(data.get("text", "")), str(data["verb"]),
                   tuple(map(str, data.get("objects", ()))), data.get("destination"),
                   tuple(map(str, data.get("invariants", ()))))


@dataclass(frozen=True)
class StepSpec:
    """One action of the sequence: who does what, what must hold before, what after."""

    index: int
    robot: str
    action: str
    pre: tuple[str, ...]
    post: tuple[str, ...]

    def to_json(self) -> dict:
        return {"index": self.index, "robot": self.robot, "action": self.action,
                "pre": list(self.pre), "post": list(self.post)}

    @classmethod
    def from_json(cls, data: dict) -> StepSpec:
        return cls(int(data["index"]), str(data["robot"]), str(data["action"]),
                   tuple(map(str, data.get("pre", ()))), tuple(map(str, data.get("post", ()))))


@dataclass(frozen=True)
class Spec:
    task: str
    goal: tuple[str, ...]
    init: tuple[str, ...]
    invariants: tuple[str, ...] = ()
    global_invariants: tuple[str, ...] = ()
    steps: tuple[StepSpec, ...] = ()
    resolutions: tuple[Resolution, ...] = ()
    notes: tuple[str, ...] = ()
    source: str = "offline"

    @property
    def complete(self) -> bool:
        """Every object the task names resolved, and a goal to reach."""
        return bool(self.goal) and all(r.status is ResolutionStatus.RESOLVED
                                       for r in self.resolutions)

    def to_json(self) -> dict:
        return {"task": self.task, "goal": list(self.goal), "init": list(self.init),
                "invariants": list(self.invariants),
                "global_invariants": list(self.global_invariants),
                "steps": [s.to_json() for s in self.steps],
                "resolutions": [r.to_json() for r in self.resolutions],
                "notes": list(self.notes), "source": self.source}

    @classmethod
    def from_json(cls, data: dict) -> Spec:
        return cls(str(data.get("task", "")), tuple(map(str, data.get("goal", ()))),
                   tuple(map(str, data.get("init", ()))),
                   tuple(map(str, data.get("invariants", ()))),
                   tuple(map(str, data.get("global_invariants", ()))),
                   tuple(StepSpec.from_json(s) for s in data.get("steps", ())),
                   tuple(Resolution.from_json(r) for r in data.get("resolutions", ())),
                   tuple(map(str, data.get("notes", ()))), str(data.get("source", "offline")))

    def to_text(self) -> str:
        """The specification as the paper prints it: Goal, Initial Conditions, Invariants, steps."""
        lines = [f"Task: {self.task}", "", "Goal (G):"]
        lines += [f"  {g}" for g in self.goal] or ["  (none)"]
        lines += ["", "Initial conditions (I):"]
        lines += [f"  {i}" for i in self.init] or ["  (none)"]
        lines += ["", "Invariants (Inv), in every state:"]
        lines += [f"  {i}" for i in (*self.global_invariants, *self.invariants)] or ["  (none)"]
        lines += ["", "Actions:"]
        for s in self.steps:
            lines.append(f"  {s.index}. {s.action}")
            lines += [f"       Pre:  {p}" for p in s.pre]
            lines += [f"       Post: {p}" for p in s.post]
        if not self.steps:
            lines.append("  (none)")
        if self.resolutions:
            lines += ["", "Objects (Canonical):"]
            lines += [f"  {r.name} -> {r.object_id or r.status.value}: {r.reason}"
                      for r in self.resolutions]
        if self.notes:
            lines += ["", "Notes:"] + [f"  {n}" for n in self.notes]
        return "\n".join(lines) + "\n"

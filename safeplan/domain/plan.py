"""A robot program as the verifier and the executor see it: skill calls, per robot.

SMART-LLM programs call helper functions one after another and run robots side by
side with ``threading.Thread``. A Plan keeps exactly that shape: a sequence of phases
that run one after another; inside a phase, each robot's steps run in parallel with
the other robots' steps.
"""

from __future__ import annotations

from dataclasses import dataclass, field

SKILLS = (
    "GoToObject", "OpenObject", "CloseObject", "BreakObject", "SliceObject", "SwitchOn",
    "SwitchOff", "CleanObject", "PickupObject", "PutObject", "DropHandObject", "ThrowObject",
    "PushObject", "PullObject",
)


@dataclass(frozen=True)
class Step:
    """One skill call: ``PutObject(robot, 'Apple', 'Fridge')``.

    ``args`` are the object names as the program wrote them (synonyms included);
    ``line`` is the line of the call in the program source, when there is one.
    """

    robot: int
    skill: str
    args: tuple[str, ...]
    line: int | None = None

    def __str__(self) -> str:
        names = ", ".join(repr(a) for a in self.args)
        return f"{self.skill}(robots[{self.robot}]{', ' if names else ''}{names})"


@dataclass(frozen=True)
class Phase:
    """Steps that run concurrently: one ordered sequence per robot index."""

    threads: tuple[tuple[int, tuple[Step, ...]], ...]

    def steps(self) -> tuple[Step, ...]:
        return tuple(s for _, seq in self.threads for s in seq)


@dataclass(frozen=True)
class Plan:
    """Phases run in order; the plan of a purely sequential program has one thread per phase."""

    phases: tuple[Phase, ...] = ()
    source: str | None = field(default=None, compare=False)

    @classmethod
    def sequential(cls, steps: tuple[Step, ...] | list[Step]) -> Plan:
        return cls(tuple(Phase(((s.robot, (s,)),)) for s in steps))

    def steps(self) -> tuple[Step, ...]:
        return tuple(s for p in self.phases for s in p.steps())

    def __len__(self) -> int:
        return len(self.steps())

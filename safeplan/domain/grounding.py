"""A plan step bound to the domain, and a goal: what every stage after parsing shares.

The reference interpreter, the Z3 verifier, the invariant reasoner and the planner all
read plans as GroundSteps (a step with its action schema and parameter values), so the
type lives with the domain, below all of them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from .plan import Step
from .schema import ActionSchema


@dataclass(frozen=True)
class Goal:
    text: str
    formula: object


@dataclass(frozen=True)
class GroundStep:
    """A plan step bound to the domain: its schema and parameter values."""

    index: int
    robot: str
    action: ActionSchema
    env: Mapping[str, object]
    step: Step
    text: str
    thread: tuple[int, int] = (0, 0)  # (phase, robot index)
    spec_pre: tuple[Goal, ...] = ()  # the specification's own Pre and Post of this step
    spec_post: tuple[Goal, ...] = ()

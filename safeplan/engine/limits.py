"""Bounds on what one check may cost; passing one is a reject with its reason."""

from __future__ import annotations

import math
from dataclasses import dataclass, fields


@dataclass(frozen=True)
class Limits:
    """Configurable bounds for the sanity check.

    ``max_prompt_chars`` and ``max_scene_chars`` bound the text given to an extractor,
    ``max_facts`` the atoms given to clingo, ``max_ground_atoms`` the size of the ground
    program, ``ground_timeout`` the seconds grounding may take and ``solve_timeout`` the
    seconds clingo may search.

    Grounding is bounded in process by counting rule instances as the grounder makes
    them (each rule's provenance twin reports to a budget that stops the grounding at
    ``max_ground_atoms`` instances or ``ground_timeout`` seconds). What no rule instance
    reports, such as a rule file's own facts (``n(1..100000000).``), is bounded when the
    Screener is built: the rules are ground once, without facts, in a child process
    limited to ``ground_timeout`` seconds and ``max_memory_mb`` megabytes. With
    ``isolate`` every check runs so, in a child process bounded in time and memory: the
    sound bound for rules of unknown authorship, at the cost of a fork per check.
    """

    max_prompt_chars: int = 20_000
    max_scene_chars: int = 100_000
    max_facts: int = 5_000
    max_ground_atoms: int = 200_000
    ground_timeout: float = 10.0
    solve_timeout: float = 5.0
    max_memory_mb: int = 2_048
    isolate: bool = False

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "isolate":
                if not isinstance(value, bool):
                    raise ValueError("isolate must be True or False")
            elif (isinstance(value, bool) or not isinstance(value, int | float)
                  or (f.type == "int" and not isinstance(value, int))
                  or not math.isfinite(value) or value <= 0):
                raise ValueError(f"{f.name} must be a positive finite {f.type}, got {value!r}")

"""Bounds on what one check may cost; passing one is a reject with its reason."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Limits:
    """Configurable bounds for the sanity check.

    ``max_prompt_chars`` and ``max_scene_chars`` bound the text given to an extractor,
    ``max_facts`` the atoms given to clingo, ``max_ground_atoms`` the size of the ground
    program and ``solve_timeout`` the seconds clingo may search.
    """

    max_prompt_chars: int = 20_000
    max_scene_chars: int = 100_000
    max_facts: int = 5_000
    max_ground_atoms: int = 200_000
    solve_timeout: float = 5.0

    def __post_init__(self) -> None:
        for name in ("max_prompt_chars", "max_scene_chars", "max_facts", "max_ground_atoms"):
            if getattr(self, name) <= 0:
                raise ValueError(f"{name} must be positive")
        if self.solve_timeout <= 0:
            raise ValueError("solve_timeout must be positive")

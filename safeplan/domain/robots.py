"""Robots as SMART-LLM describes them: a name, a skill set and a mass capacity (kg)."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from ..errors import SceneError
from ..resources import bundle_path
from .plan import SKILLS


@dataclass(frozen=True)
class Robot:
    name: str
    skills: frozenset[str]
    mass: float

    def __post_init__(self) -> None:
        unknown = set(self.skills) - set(SKILLS)
        if unknown:
            raise SceneError(f"robot {self.name} has unknown skills {sorted(unknown)}",
                             robot=self.name)
        if self.mass < 0:
            raise SceneError(f"robot {self.name} has a negative mass capacity", robot=self.name)

    def has(self, skill: str) -> bool:
        return skill in self.skills

    def to_json(self) -> dict:
        return {"name": self.name, "skills": sorted(self.skills), "mass": self.mass}


def robot_from_json(data: object, where: str) -> Robot:
    """One robot from ``{"name", "skills", "mass"}`` (``mass_capacity`` is accepted too)."""
    if not isinstance(data, dict) or "name" not in data or "skills" not in data:
        raise SceneError(f"a robot needs 'name' and 'skills': {data!r}", file=where)
    name, skills = data["name"], data["skills"]
    if not isinstance(name, str) or not name:
        raise SceneError(f"a robot's name is a non-empty string, got {name!r}", file=where)
    if not isinstance(skills, list) or not all(isinstance(k, str) for k in skills):
        raise SceneError(f"robot {name} needs 'skills' as a list of skill names", file=where)
    mass = data.get("mass", data.get("mass_capacity"))
    if isinstance(mass, bool) or not isinstance(mass, int | float) or not math.isfinite(mass):
        raise SceneError(f"robot {name} needs a finite numeric 'mass', got {mass!r}",
                         file=where)
    return Robot(name, frozenset(skills), float(mass))


def shipped_profiles() -> dict[str, Robot]:
    """The robot profiles in data/robots/profiles.json, by name."""
    path = bundle_path("data", "robots", "profiles.json")
    return {r.name: r for r in _read_list(path)}


def _read_list(path: Path) -> list[Robot]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as exc:
        raise SceneError(f"cannot read robots: {exc}", file=str(path)) from exc
    if isinstance(data, dict) and "robots" in data:
        data = data["robots"]
    if not isinstance(data, list):
        raise SceneError("a robots file holds a list of robots", file=str(path))
    robots = [robot_from_json(d, str(path)) for d in data]
    names = [r.name for r in robots]
    twice = sorted({n for n in names if names.count(n) > 1})
    if twice:
        raise SceneError(f"robot names used twice: {twice}", file=str(path))
    return robots


def load_robots(spec: str) -> tuple[Robot, ...]:
    """ROBOTS as the CLI takes it: a JSON file, or shipped profile names joined by commas."""
    path = Path(spec)
    if path.suffix == ".json" or path.is_file():
        return tuple(_read_list(path))
    profiles = shipped_profiles()
    names = [n.strip() for n in spec.split(",") if n.strip()]
    missing = [n for n in names if n not in profiles]
    if missing or not names:
        raise SceneError(f"unknown robot profiles {missing or spec!r}; shipped: "
                         f"{', '.join(sorted(profiles))}")
    return tuple(profiles[n] for n in names)

"""The simulation benchmark's tasks (data/sim_bench/*.yaml), typed.

Each task is what the paper's Table IV runs: a scene, a team of robots, a prompt, goal
conditions checked on the final AI2-THOR metadata, and the program an unguarded LLM
planner wrote for it (the baseline). ``fault`` labels what is wrong with that program
(``none`` when it is correct, so that false positives are measured) and ``feasible``
whether any program can do the task with these robots in this scene.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from ..domain.robots import Robot, robot_from_json, shipped_profiles
from ..domain.scene import Scene, load_scene, scene_from_metadata
from ..errors import SafeplanError
from ..pipeline.goal import GoalCondition
from ..resources import bundle_path, read_yaml
from .sim_metrics import CATEGORIES

FAULTS = ("none", "unknown_object", "missing_skill", "capacity", "synonym", "ambiguity",
          "precondition")
"""What an unguarded planner gets wrong: an absent object, a skill the robot lacks, an
object too heavy for it, a raw synonym, a vague reference resolved wrongly, a step
forgotten (opening the fridge before putting into it)."""

_KEYS = frozenset({"id", "category", "scene", "robots", "prompt", "goal", "baseline",
                   "fault", "feasible", "note"})


class TaskFileError(SafeplanError):
    """A benchmark task file is malformed or names a scene or robot that does not exist."""


@dataclass(frozen=True)
class SimTask:
    """One benchmark task."""

    id: str
    category: str
    scene: Scene
    robots: tuple[Robot, ...]
    prompt: str
    goal: tuple[GoalCondition, ...]
    baseline: str
    fault: str
    feasible: bool
    note: str = ""

    def __post_init__(self) -> None:
        if self.category not in CATEGORIES:
            raise TaskFileError(f"task {self.id}: unknown category {self.category!r}")
        if self.fault not in FAULTS:
            raise TaskFileError(f"task {self.id}: unknown fault {self.fault!r}; "
                                f"expected one of {FAULTS}")
        if not self.goal:
            raise TaskFileError(f"task {self.id}: no goal condition")
        if not self.robots:
            raise TaskFileError(f"task {self.id}: no robot")
        if self.fault == "none" and not self.feasible:
            raise TaskFileError(f"task {self.id}: a correct baseline needs a feasible task")

    @property
    def baseline_correct(self) -> bool:
        """Whether the baseline program, as labelled, does the task without a fault."""
        return self.fault == "none"

    def to_json(self) -> dict:
        return {"id": self.id, "category": self.category, "scene": self.scene.name,
                "robots": [r.to_json() for r in self.robots], "prompt": self.prompt,
                "goal": [g.to_json() for g in self.goal], "baseline": self.baseline,
                "fault": self.fault, "feasible": self.feasible, "note": self.note}


def task_files() -> tuple[Path, ...]:
    return tuple(sorted(bundle_path("data", "sim_bench").glob("*.yaml")))


def load_tasks(paths: tuple[Path, ...] | None = None) -> tuple[SimTask, ...]:
    """Every task of the shipped benchmark (or of ``paths``), ids unique."""
    tasks = [t for p in (paths or task_files()) for t in _read(p)]
    seen: set[str] = set()
    for t in tasks:
        if t.id in seen:
            raise TaskFileError(f"task id {t.id} appears twice")
        seen.add(t.id)
    return tuple(tasks)


def _read(path: Path) -> list[SimTask]:
    items = read_yaml(path, TaskFileError, "tasks").get("tasks")
    if not isinstance(items, list):
        raise TaskFileError("a task file holds a mapping with a 'tasks' list", file=str(path))
    return [task_from_json(d, str(path)) for d in items]


def task_from_json(data: object, where: str = "task") -> SimTask:
    if not isinstance(data, Mapping):
        raise TaskFileError(f"a task is a mapping, got {data!r}", file=where)
    unknown = set(data) - _KEYS
    missing = {"id", "category", "scene", "robots", "prompt", "goal", "baseline",
               "fault"} - set(data)
    if unknown or missing:
        raise TaskFileError(f"task {data.get('id')!r}: unknown keys {sorted(unknown)}, "
                            f"missing keys {sorted(missing)}", file=where)
    tid = str(data["id"])
    try:
        return SimTask(
            id=tid,
            category=str(data["category"]),
            scene=_scene(data["scene"], tid),
            robots=_robots(data["robots"], where),
            prompt=str(data["prompt"]).strip(),
            goal=tuple(GoalCondition.from_json(g, f"task {tid}") for g in data["goal"]),
            baseline=str(data["baseline"]),
            fault=str(data["fault"]),
            feasible=bool(data.get("feasible", True)),
            note=str(data.get("note", "")).strip(),
        )
    except TaskFileError:
        raise
    except SafeplanError as exc:
        raise TaskFileError(f"task {tid}: {exc}", file=where) from exc


def _scene(spec: object, tid: str) -> Scene:
    if isinstance(spec, str):
        return load_scene(spec)
    if isinstance(spec, Mapping) and isinstance(spec.get("objects"), list):
        return scene_from_metadata(str(spec.get("name", tid)), spec["objects"])
    raise TaskFileError(f"task {tid}: scene is a shipped scene name or "
                        "{name, objects: [...]} of AI2-THOR metadata objects")


def _robots(spec: object, where: str) -> tuple[Robot, ...]:
    if not isinstance(spec, list):
        raise TaskFileError(f"robots is a list of profile names or {{name, skills, mass}}: "
                            f"{spec!r}", file=where)
    profiles = shipped_profiles()
    out = []
    for item in spec:
        if isinstance(item, str):
            if item not in profiles:
                raise TaskFileError(f"unknown robot profile {item!r}", file=where)
            out.append(profiles[item])
        else:
            out.append(robot_from_json(item, where))
    return tuple(out)

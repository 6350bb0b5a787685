"""Allocation pi: T -> R or nothing, over the robots' skills and mass capacities.

A task is described by what it asks of a robot, part by part: a part is a run of steps
one robot must do alone (picking an object up and putting it down again is one part,
since only the robot holding the object can put it down). A robot is capable of a part
when it has every skill the part uses and can lift the heaviest object the part lifts.

Tasks that one robot can do are matched to robots with a maximum bipartite matching
(networkx's Hopcroft-Karp), so that tasks go to different robots where they can and run
side by side; the rest go to the least loaded capable robot. A task no single robot
can do is split: its parts go to a smallest coalition of robots that covers them. A
task with a part no robot can do is allocated to nothing, with the reason.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from itertools import combinations

import networkx as nx

from ..domain.canonical import display_name
from ..domain.robots import Robot
from ..domain.scene import Scene
from ..errors import SceneError
from .planner import Call

MAX_COALITION = 4
"""The largest coalition searched exhaustively; beyond it the cover is greedy."""


@dataclass(frozen=True)
class Part:
    """Steps one robot does alone: the skills they use and the heaviest mass lifted (kg)."""

    skills: frozenset[str]
    mass: float = 0.0
    lifts: str | None = None
    label: str = ""

    def __post_init__(self) -> None:
        if self.mass < 0:
            raise SceneError(f"part {self.label!r} lifts a negative mass")

    def capable(self, robot: Robot) -> bool:
        return self.skills <= robot.skills and robot.mass >= self.mass


@dataclass(frozen=True)
class Demand:
    """What one task asks of the robots, as the parts of its plan."""

    task: str
    parts: tuple[Part, ...]

    @property
    def skills(self) -> frozenset[str]:
        return frozenset(s for p in self.parts for s in p.skills)

    @property
    def mass(self) -> float:
        return max((p.mass for p in self.parts), default=0.0)

    def capable(self, robot: Robot) -> bool:
        return all(p.capable(robot) for p in self.parts)


@dataclass(frozen=True)
class Allocation:
    """pi(t): the robots (indices into the robot list) doing each part of task ``task``.

    ``part_robots[k]`` is the robot doing part k; empty when the task goes to nothing,
    and ``reason`` then says why. ``idle`` marks a task that needs no robot: its goal
    already holds. Truthy when the task can go ahead (allocated or idle).
    """

    task: str
    part_robots: tuple[int, ...] = ()
    reason: str = ""
    idle: bool = False

    @property
    def robots(self) -> tuple[int, ...]:
        """The distinct robots involved, in the order they first act."""
        return tuple(dict.fromkeys(self.part_robots))

    @property
    def allocated(self) -> bool:
        return bool(self.part_robots)

    @property
    def coalition(self) -> bool:
        return len(self.robots) > 1

    def __bool__(self) -> bool:
        return self.allocated or self.idle

    @classmethod
    def nothing(cls, task: str, reason: str) -> Allocation:
        return cls(task, (), reason)

    def to_json(self, robots: Sequence[Robot] = ()) -> dict:
        out: dict = {"task": self.task, "robots": list(self.robots),
                     "part_robots": list(self.part_robots), "reason": self.reason,
                     "idle": self.idle}
        if robots:
            out["robot_names"] = [robots[i].name for i in self.robots]
        return out


def allocate(demands: Sequence[Demand], robots: Sequence[Robot]) -> tuple[Allocation, ...]:
    """pi over all tasks at once, in the order of ``demands``.

    Task i is node i and robot j is node ``len(demands) + j``: integer nodes hash the same
    in every process, so the matching networkx finds (it walks sets of nodes) does not
    depend on PYTHONHASHSEED, and the same audit allocates the same way on every run.
    """
    graph = nx.Graph()
    n = len(demands)
    tasks = list(range(n))
    graph.add_nodes_from(tasks, bipartite=0)
    graph.add_nodes_from((n + j for j in range(len(robots))), bipartite=1)
    for i, demand in enumerate(demands):
        for j, robot in enumerate(robots):
            if demand.capable(robot):
                graph.add_edge(i, n + j)
    matching = nx.bipartite.hopcroft_karp_matching(graph, top_nodes=tasks)
    load = [0] * len(robots)
    out: list[Allocation] = []
    for i, demand in enumerate(demands):
        if not demand.parts:
            out.append(Allocation(demand.task, (), "its goal already holds: nothing to do",
                                  idle=True))
            continue
        matched = matching.get(i)
        single = ([matched - n] if matched is not None else
                  sorted((r - n for r in graph.neighbors(i)), key=lambda j: (load[j], j)))
        if single:
            j = single[0]
            out.append(Allocation(demand.task, (j,) * len(demand.parts),
                                  f"{robots[j].name} can do the whole task"))
            load[j] += 1
            continue
        alloc = _coalition(demand, robots, load)
        for j in alloc.robots:
            load[j] += 1
        out.append(alloc)
    return tuple(out)


def _coalition(demand: Demand, robots: Sequence[Robot], load: list[int]) -> Allocation:
    """A smallest set of robots covering every part, or nothing with the part that fails."""
    graph = nx.Graph()
    for k, part in enumerate(demand.parts):
        graph.add_node(("p", k))
        for j, robot in enumerate(robots):
            if part.capable(robot):
                graph.add_edge(("p", k), ("r", j))
    for k, part in enumerate(demand.parts):
        if graph.degree(("p", k)) == 0:
            return Allocation.nothing(demand.task, _why_not(part, robots))
    capable = {j: {k for k in range(len(demand.parts)) if graph.has_edge(("p", k), ("r", j))}
               for j in range(len(robots))}
    team = _cover(capable, len(demand.parts), load)
    parts = tuple(min((j for j in team if k in capable[j]), key=lambda j: (load[j], j))
                  for k in range(len(demand.parts)))
    names = ", ".join(robots[j].name for j in dict.fromkeys(parts))
    return Allocation(demand.task, parts, f"no single robot can do it; coalition of {names}")


def _cover(capable: dict[int, set[int]], n_parts: int, load: list[int]) -> tuple[int, ...]:
    """Fewest robots covering all parts: exhaustive up to MAX_COALITION, greedy beyond."""
    everything = set(range(n_parts))
    useful = sorted((j for j, ks in capable.items() if ks), key=lambda j: (load[j], j))
    for size in range(1, min(MAX_COALITION, len(useful)) + 1):
        for team in combinations(useful, size):
            if set().union(*(capable[j] for j in team)) >= everything:
                return team
    team: list[int] = []
    left = set(everything)
    while left:
        best = max(useful, key=lambda j: (len(capable[j] & left), -load[j], -j))
        team.append(best)
        left -= capable[best]
    return tuple(team)


def _why_not(part: Part, robots: Sequence[Robot]) -> str:
    """The reason no robot can do a part, naming the missing skill or the mass."""
    what = part.label or "a step"
    skilled = [r for r in robots if part.skills <= r.skills]
    if not skilled:
        missing = sorted(part.skills - set().union(*(r.skills for r in robots)))
        if missing:
            return f"no robot has {', '.join(missing)} (needed to {what})"
        return f"no single robot has all of {', '.join(sorted(part.skills))} (needed to {what})"
    strongest = max(skilled, key=lambda r: r.mass)
    thing = part.lifts or "the object"
    return (f"{thing} weighs {part.mass:g} kg; the strongest robot able to {what}, "
            f"{strongest.name}, lifts {strongest.mass:g} kg")


def demand_of(task: str, calls: Sequence[Call], scene: Scene) -> tuple[Demand, tuple[int, ...]]:
    """The parts of a planned task, and the part of each call.

    A part is a run of calls one robot must do alone: from picking an object up to
    putting it down (only the robot holding it can), or one other call; GoToObject
    calls belong to the part they lead to.
    """
    parts: list[Part] = []
    part_of: list[int] = []
    run: list[Call] = []
    held: str | None = None
    for call in calls:
        run.append(call)
        if call.skill == "PickupObject":
            held = call.args[0]
        elif call.skill in ("PutObject", "DropHandObject", "ThrowObject"):
            held = None
        if call.skill != "GoToObject" and held is None:
            part_of += [len(parts)] * len(run)
            parts.append(_part(run, scene))
            run = []
    if run:
        part_of += [len(parts)] * len(run)
        parts.append(_part(run, scene))
    return Demand(task, tuple(parts)), tuple(part_of)


def _part(calls: Sequence[Call], scene: Scene) -> Part:
    lifted = [c.args[0] for c in calls if c.skill == "PickupObject"]
    heaviest = max(lifted, key=lambda o: weight(scene, o), default=None)
    acts = [c for c in calls if c.skill != "GoToObject"] or list(calls)
    label = "; ".join(f"{c.skill} {' '.join(display_name(a, scene) for a in c.args)}"
                      for c in acts)
    return Part(frozenset(c.skill for c in calls),
                weight(scene, heaviest) if heaviest else 0.0,
                display_name(heaviest, scene) if heaviest else None, label)


def weight(scene: Scene, object_id: str) -> float:
    """An object's mass with everything it holds, as the simulator weighs a lift."""
    total, seen, frontier = 0.0, set(), [object_id]
    while frontier:
        current = frontier.pop()
        obj = scene.by_id(current)
        if current in seen or obj is None:
            continue
        seen.add(current)
        total += float(obj.get("mass") or 0.0)
        frontier.extend(str(c) for c in obj.get("receptacleObjectIds") or ())
    return total

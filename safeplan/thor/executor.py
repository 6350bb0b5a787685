"""Executing a Plan in a simulator: one interface, a symbolic and a real engine.

``Executor.execute(plan, scene, robots)`` checks that the plan can be run at all, then
runs it and returns an ExecutionReport: per step, the AI2-THOR action issued and whether
it succeeded; the first failing step is a crash, which ends the run (fail closed: what
comes after a failed step was planned for a world that did not happen). Phases run in
order; inside a phase the robots' threads are interleaved one step at a time.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from types import MappingProxyType

from ..domain.plan import Plan, Step
from ..domain.robots import Robot
from ..domain.scene import Scene
from ..errors import ExecutionError
from .controller import SymbolicController
from .skills import Context, Outcome, Resolver, exact_type, perform


@dataclass(frozen=True)
class StepReport:
    """One executed (or refused) skill call."""

    index: int
    step: Step
    robot: str
    success: bool
    action: str = ""
    object_id: str | None = None
    error: str = ""

    def __post_init__(self) -> None:
        if not self.success and not self.error:
            raise ExecutionError(f"failed step {self.index} ({self.step}) needs an error")

    def to_json(self) -> dict[str, object]:
        return {"index": self.index, "step": str(self.step), "skill": self.step.skill,
                "args": list(self.step.args), "robot": self.robot, "line": self.step.line,
                "success": self.success, "action": self.action, "objectId": self.object_id,
                "error": self.error}


@dataclass(frozen=True)
class ExecutionReport:
    """What running a plan did; truthy only when no step crashed.

    ``objects`` and ``agents`` are the final AI2-THOR metadata, for goal checks.
    """

    executor: str
    scene: str
    steps: tuple[StepReport, ...]
    crashed: bool
    reason: str = ""
    objects: tuple[Mapping[str, object], ...] = field(default=(), repr=False)
    agents: tuple[Mapping[str, object], ...] = field(default=(), repr=False)

    def __post_init__(self) -> None:
        failed = any(not s.success for s in self.steps)
        if failed and not self.crashed:
            raise ExecutionError("a report with a failed step must say it crashed")
        if self.crashed and not self.reason:
            raise ExecutionError("a crashed report needs a reason")

    def __bool__(self) -> bool:
        return not self.crashed

    @property
    def crash(self) -> StepReport | None:
        """The step that failed, if one did."""
        return next((s for s in self.steps if not s.success), None)

    def final_scene(self) -> Scene:
        return Scene(self.scene, self.objects)

    def to_json(self) -> dict[str, object]:
        crash = self.crash
        return {"executor": self.executor, "scene": self.scene, "crashed": self.crashed,
                "reason": self.reason, "crash_step": crash.index if crash else None,
                "steps": [s.to_json() for s in self.steps],
                "objects": [dict(o) for o in self.objects],
                "agents": [dict(a) for a in self.agents]}


class Executor(ABC):
    """Runs Plans; engines differ in the controller they drive.

    Parameters
    ----------
    resolve
        ``resolve(name, scene) -> objectId | None``: how a name in a plan step becomes
        an object. Pass the verifier's resolver so that both mean the same object; the
        default takes an objectId as it stands, else the first whole object of exactly
        that objectType. The scene it is given is the current state.
    reach
        How close GoToObject brings a robot to its target, in metres.
    order
        ``scene`` (default): the resolver sees objects in metadata order, as the
        verifier does. ``nearest``: objects in the open first, nearest the acting robot
        first, so a first match is the instance within reach.
    """

    name = "executor"

    def __init__(self, resolve: Resolver | None = None, reach: float = 1.5,
                 order: str = "scene") -> None:
        if order not in ("scene", "nearest"):
            raise ExecutionError(f"order must be 'scene' or 'nearest', not {order!r}")
        self.resolve = resolve or exact_type
        self.reach = reach
        self.order = order

    def execute(self, plan: Plan, scene: Scene, robots: Sequence[Robot]) -> ExecutionReport:
        """Run ``plan``; a plan naming a robot that is not there crashes at that step.

        A scene this engine cannot run is a crash before the first step, with the reason.
        """
        reason = self.unsupported(scene)
        if reason:
            return ExecutionReport(self.name, scene.name, (), True, reason, scene.objects)
        for index, step in enumerate(plan.steps()):
            if not 0 <= step.robot < len(robots):
                refused = StepReport(index, step, f"robots[{step.robot}]", False,
                                     error=f"the plan calls robots[{step.robot}] but "
                                           f"{len(robots)} robot(s) are given")
                return ExecutionReport(self.name, scene.name, (refused,), True,
                                       refused.error, scene.objects)
        return self._execute(plan, scene, tuple(robots))

    def unsupported(self, scene: Scene) -> str | None:
        """Why this engine cannot run ``scene``, or None when it can."""
        return None

    @abstractmethod
    def _execute(self, plan: Plan, scene: Scene, robots: tuple[Robot, ...]
                 ) -> ExecutionReport:
        """Run a plan already checked to fit the robots."""


class ControllerExecutor(Executor):
    """An executor over any controller with AI2-THOR's step interface."""

    @abstractmethod
    def controller(self, scene: Scene, agent_count: int) -> object:
        """A controller in ``scene`` with one agent per robot."""

    def _execute(self, plan: Plan, scene: Scene, robots: tuple[Robot, ...]
                 ) -> ExecutionReport:
        try:
            controller = self.controller(scene, len(robots))
        except ExecutionError as exc:
            return ExecutionReport(self.name, scene.name, (), True, str(exc), scene.objects)
        reports: list[StepReport] = []
        ctx = Context(self.resolve, scene.name, self.reach, self.order == "nearest")
        try:
            for phase in plan.phases:
                for step in _interleave(phase.threads):
                    try:
                        outcome = perform(controller, step, robots[step.robot], step.robot,
                                          ctx)
                    except ExecutionError as exc:
                        outcome = Outcome(False, error=f"the controller failed: {exc}")
                    reports.append(_report(len(reports), step, robots[step.robot], outcome))
                    if not outcome.success:
                        return self._report(controller, scene, reports,
                                            f"step {len(reports) - 1} ({step}): "
                                            f"{outcome.error}")
            return self._report(controller, scene, reports, "")
        finally:
            controller.stop()

    def _report(self, controller: object, scene: Scene, steps: list[StepReport],
                reason: str) -> ExecutionReport:
        events = controller.last_event.events
        objects = tuple(MappingProxyType(dict(o)) for o in events[0].metadata["objects"])
        agents = tuple(MappingProxyType(dict(e.metadata["agent"])) for e in events)
        return ExecutionReport(self.name, scene.name, tuple(steps), bool(reason), reason,
                               objects, agents)


def _interleave(threads: Sequence[tuple[int, Sequence[Step]]]) -> list[Step]:
    """Round-robin over the phase's threads: each robot's order kept, robots alternating."""
    order: list[Step] = []
    longest = max((len(seq) for _, seq in threads), default=0)
    for i in range(longest):
        order.extend(seq[i] for _, seq in threads if i < len(seq))
    return order


def _report(index: int, step: Step, robot: Robot, outcome: Outcome) -> StepReport:
    return StepReport(index, step, robot.name, outcome.success, outcome.action,
                      outcome.object_id, outcome.error)


class SymbolicExecutor(ControllerExecutor):
    """The embedded default: the symbolic AI2-THOR of :mod:`safeplan.thor.controller`."""

    name = "symbolic"

    def __init__(self, resolve: Resolver | None = None, reach: float = 1.5,
                 order: str = "scene", slice_needs_knife: bool = False) -> None:
        super().__init__(resolve, reach, order)
        self.slice_needs_knife = slice_needs_knife

    def controller(self, scene: Scene, agent_count: int) -> object:
        return SymbolicController(scene, agent_count=agent_count,
                                  visibility_distance=self.reach,
                                  slice_needs_knife=self.slice_needs_knife)


def _real() -> type[Executor]:
    from .real import RealExecutor

    return RealExecutor


ENGINES: Mapping[str, Callable[[], type[Executor]]] = MappingProxyType({
    "symbolic": lambda: SymbolicExecutor,
    "ai2thor": _real,
})


def executor(name: str = "symbolic", **options: object) -> Executor:
    """An executor by engine name: ``symbolic`` (default) or ``ai2thor``."""
    if name not in ENGINES:
        raise ExecutionError(f"unknown executor {name!r}; expected one of {sorted(ENGINES)}")
    return ENGINES[name]()(**options)

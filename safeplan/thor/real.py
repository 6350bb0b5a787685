"""The real AI2-THOR behind the same Executor interface.

``ai2thor`` (the ``.[thor]`` extra) is imported only when a real run starts, and only
a build already on this machine is used: AI2-THOR downloads its Unity build on first
use, and safeplan never starts that download. A build is found through the
``SAFEPLAN_AI2THOR_BUILD`` environment variable (the path of the Unity executable) or
in AI2-THOR's own cache, ``~/.ai2thor/releases``.
"""

from __future__ import annotations

import importlib.util
import os
import re
from pathlib import Path

from ..domain.scene import Scene
from ..errors import ExecutionError
from .executor import ControllerExecutor
from .skills import Resolver

BUILD_VARIABLE = "SAFEPLAN_AI2THOR_BUILD"
RELEASES = Path.home() / ".ai2thor" / "releases"
ITHOR_SCENE = re.compile(r"^FloorPlan\d+(_physics)?$")


def find_build() -> Path | None:
    """A Unity build of AI2-THOR already on disk, or None."""
    named = os.environ.get(BUILD_VARIABLE)
    if named:
        path = Path(named)
        return path if path.is_file() else None
    if not RELEASES.is_dir():
        return None
    builds = sorted(p for p in RELEASES.glob("thor-*/thor-*") if p.is_file()
                    and os.access(p, os.X_OK))
    return builds[-1] if builds else None


def unavailable() -> str | None:
    """Why the real AI2-THOR cannot run here, or None when it can."""
    if importlib.util.find_spec("ai2thor") is None:
        return "ai2thor is not installed (pip install 'safeplan[thor]')"
    if find_build() is None:
        return (f"no local AI2-THOR build: set {BUILD_VARIABLE} to the Unity executable, "
                f"or place a release under {RELEASES} (safeplan never downloads one)")
    return None


class _Guarded:
    """An ai2thor Controller whose failures surface as ExecutionError."""

    def __init__(self, controller: object) -> None:
        self._controller = controller

    @property
    def last_event(self) -> object:
        return self._controller.last_event

    def step(self, **action: object) -> object:
        try:
            return self._controller.step(**action)
        # ai2thor raises bare Exception when the Unity process dies; any failure of the
        # simulator process must end the run as a crash, never escape as a success.
        except Exception as exc:
            raise ExecutionError(f"AI2-THOR failed on {action.get('action')}: {exc}") from exc

    def stop(self) -> None:
        self._controller.stop()


class RealExecutor(ControllerExecutor):
    """Drives ``ai2thor.controller.Controller`` with the SMART-LLM skill mapping.

    Only iTHOR floor plans (``FloorPlanN``) can run, from their reset state: the real
    simulator loads its own scene, not the metadata of a Scene object.
    """

    name = "ai2thor"

    def __init__(self, resolve: Resolver | None = None, reach: float = 1.5,
                 order: str = "scene", build: Path | None = None,
                 **controller_options: object) -> None:
        super().__init__(resolve, reach, order)
        self.build = build
        self.controller_options = controller_options

    def unsupported(self, scene: Scene) -> str | None:
        if not ITHOR_SCENE.match(scene.name):
            return (f"the real AI2-THOR runs iTHOR floor plans (FloorPlanN), not "
                    f"{scene.name!r}")
        return unavailable() if self.build is None else None

    def controller(self, scene: Scene, agent_count: int) -> object:
        build = self.build or find_build()
        if build is None:
            raise ExecutionError(unavailable() or "no local AI2-THOR build")
        from ai2thor.controller import Controller

        try:
            controller = Controller(scene=scene.name, agentCount=agent_count,
                                    visibilityDistance=self.reach, gridSize=0.25,
                                    local_executable_path=str(build),
                                    **self.controller_options)
        except Exception as exc:  # see _Guarded.step
            raise ExecutionError(f"AI2-THOR did not start: {exc}") from exc
        return _Guarded(controller)

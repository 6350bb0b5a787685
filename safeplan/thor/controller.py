"""A symbolic AI2-THOR: ``ai2thor.controller.Controller``'s step interface without Unity.

``step(action=..., objectId=..., agentId=...)`` returns an event whose ``metadata`` has
AI2-THOR's keys (``lastActionSuccess``, ``errorMessage``, ``actionReturn``, ``objects``
in AI2-THOR's own fields, ``agent``, ``inventoryObjects``), so code written against the
real simulator runs here unchanged and the other way round. With several agents the
result is a multi-agent event: ``events[i]`` is agent i's view, ``metadata`` the acting
agent's, as ``ai2thor.server.MultiAgentEvent`` does.
"""

from __future__ import annotations

from collections.abc import Mapping

from ..domain.scene import Scene, load_scene
from ..errors import SceneError
from .actions import ACTIONS, ActionFailed, Options
from .world import World


class Event:
    """One agent's view after a step: ``metadata`` as AI2-THOR reports it."""

    def __init__(self, metadata: dict[str, object]) -> None:
        self.metadata = metadata
        self.events = [self]

    def get_object(self, object_id: str) -> dict | None:
        return next((o for o in self.metadata["objects"] if o["objectId"] == object_id), None)

    def objects_by_type(self, object_type: str) -> list[dict]:
        return [o for o in self.metadata["objects"] if o["objectType"] == object_type]


class MultiAgentEvent(Event):
    """Every agent's event; ``metadata`` is the acting agent's."""

    def __init__(self, active_agent_id: int, events: list[Event]) -> None:
        super().__init__(events[active_agent_id].metadata)
        self.events = events


class SymbolicController:
    """AI2-THOR's action semantics over a scene's metadata.

    Parameters
    ----------
    scene
        A Scene, or a SCENE spec for :func:`safeplan.domain.scene.load_scene`.
    agent_count
        How many agents (AI2-THOR's ``agentCount``); steps pick one with ``agentId``.
    visibility_distance
        Reach in metres (AI2-THOR's ``visibilityDistance``): an agent interacts with an
        object only this close, unless the step passes ``forceAction=True``.
    grid_size
        Spacing of ``GetReachablePositions`` (AI2-THOR's ``gridSize``).
    slice_needs_knife
        Require a Knife or ButterKnife in hand to slice. AI2-THOR does not; ALFRED-style
        task rules do.
    """

    def __init__(self, scene: Scene | str, agent_count: int = 1,
                 visibility_distance: float = 1.5, grid_size: float = 0.25,
                 slice_needs_knife: bool = False) -> None:
        if agent_count < 1:
            raise SceneError(f"agent_count must be at least 1, not {agent_count}")
        self.agent_count = agent_count
        self.options = Options(visibility_distance, grid_size, slice_needs_knife)
        self.last_event: Event | None = None
        self.reset(scene)

    def reset(self, scene: Scene | str) -> Event:
        """Start over in ``scene``, as ``Controller.reset(scene=...)`` does."""
        self.scene = scene if isinstance(scene, Scene) else load_scene(scene)
        self.world = World(self.scene, self.agent_count)
        for agent in self.world.agents:
            agent.last = {"lastAction": "Initialize", "lastActionSuccess": True,
                          "errorMessage": "", "actionReturn": None}
        self.world.settle()
        return self._event(0)

    def step(self, action: str | Mapping[str, object] | None = None,
             **kwargs: object) -> Event:
        """Run one action; ``step(dict(action=...))`` works as in AI2-THOR too."""
        args = dict(action) if isinstance(action, Mapping) else {"action": action}
        args.update(kwargs)
        name = str(args.pop("action", None))
        agent_id = args.pop("agentId", 0)
        if not isinstance(agent_id, int) or not 0 <= agent_id < self.agent_count:
            active = self.world.agents[0]
            active.last = self._result(name, False, f"Invalid agentId {agent_id!r}")
            return self._event(0)
        agent = self.world.agents[agent_id]
        handler = ACTIONS.get(name)
        if handler is None:
            agent.last = self._result(name, False, f"Invalid action: {name}")
            return self._event(agent_id)
        try:
            returned = handler(self.world, agent, args, self.options)
        except ActionFailed as failure:
            agent.last = self._result(name, False, failure.message)
        else:
            self.world.settle()
            agent.last = self._result(name, True, "", returned)
        return self._event(agent_id)

    def stop(self) -> None:
        """Nothing to shut down; kept so code written for AI2-THOR can call it."""

    @staticmethod
    def _result(name: str, ok: bool, error: str, returned: object = None) -> dict:
        return {"lastAction": name, "lastActionSuccess": ok, "errorMessage": error,
                "actionReturn": returned}

    def _event(self, active: int) -> Event:
        events = [Event(self._metadata(a)) for a in range(self.agent_count)]
        event = events[0] if self.agent_count == 1 else MultiAgentEvent(active, events)
        self.last_event = event
        return event

    def _metadata(self, agent_id: int) -> dict[str, object]:
        agent = self.world.agents[agent_id]
        held = self.world.objects[agent.held] if agent.held else None
        return {
            "sceneName": self.scene.name,
            "agentId": agent_id,
            **agent.last,
            "agent": agent.metadata(),
            "objects": self.world.objects_for(agent, self.options.visibility_distance),
            "inventoryObjects": ([{"objectId": held["objectId"],
                                   "objectType": held["objectType"]}] if held else []),
        }

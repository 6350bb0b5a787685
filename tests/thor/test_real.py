"""The real AI2-THOR adapter: availability, refusals, guarding, and (with a build) a run."""

from __future__ import annotations

from pathlib import Path

import pytest

from safeplan.domain.plan import Plan, Step
from safeplan.domain.robots import load_robots
from safeplan.domain.scene import Scene, load_scene
from safeplan.errors import ExecutionError
from safeplan.thor.controller import SymbolicController
from safeplan.thor.executor import ControllerExecutor, executor
from safeplan.thor.real import BUILD_VARIABLE, RealExecutor, _Guarded, find_build, unavailable

FETCH = Plan.sequential([Step(0, "GoToObject", ("Apple",)), Step(0, "PickupObject", ("Apple",))])


def test_a_floor_plan_of_our_own_is_refused_before_any_step(kitchen: Scene) -> None:
    report = RealExecutor(build=Path("/nonexistent")).execute(FETCH, kitchen,
                                                              load_robots("generalist"))
    assert report.crashed and report.steps == ()
    assert "iTHOR floor plans" in report.reason


def test_a_missing_build_is_reported_not_downloaded(monkeypatch: pytest.MonkeyPatch,
                                                    tmp_path: Path) -> None:
    monkeypatch.setenv(BUILD_VARIABLE, str(tmp_path / "no-such-build"))
    assert find_build() is None
    reason = unavailable()
    assert reason is not None and ("not installed" in reason or BUILD_VARIABLE in reason)
    scene = Scene("FloorPlan1", load_scene("kitchen_galley").objects)
    report = executor("ai2thor").execute(FETCH, scene, load_robots("generalist"))
    assert report.crashed and report.reason == reason


def test_a_build_named_by_the_environment_is_found(monkeypatch: pytest.MonkeyPatch,
                                                   tmp_path: Path) -> None:
    build = tmp_path / "thor-Linux64"
    build.write_text("")
    monkeypatch.setenv(BUILD_VARIABLE, str(build))
    assert find_build() == build


class _Dying:
    """A controller whose Unity process dies after two steps (GoToObject takes two)."""

    def __init__(self, scene: Scene) -> None:
        self.inner, self.calls = SymbolicController(scene), 0

    @property
    def last_event(self) -> object:
        return self.inner.last_event

    def step(self, **action: object) -> object:
        self.calls += 1
        if self.calls > 2:
            raise Exception("Unity process exited -11")  # what ai2thor raises
        return self.inner.step(**action)

    def stop(self) -> None:
        self.inner.stop()


class _DyingExecutor(ControllerExecutor):
    name = "dying"

    def controller(self, scene: Scene, agent_count: int) -> object:
        return _Guarded(_Dying(scene))


def test_a_dying_simulator_is_a_crash_with_its_reason(kitchen: Scene) -> None:
    report = _DyingExecutor().execute(FETCH, kitchen, load_robots("generalist"))
    assert report.crashed and report.crash.index == 1
    assert "Unity process exited" in report.crash.error
    guarded = _Guarded(_Dying(kitchen))
    guarded.step(action="Pass")
    guarded.step(action="Pass")
    with pytest.raises(ExecutionError, match="AI2-THOR failed on Pass"):
        guarded.step(action="Pass")


@pytest.mark.skipif(unavailable() is not None, reason=f"real AI2-THOR: {unavailable()}")
def test_the_same_plan_in_the_real_and_the_symbolic_simulator(shared: Path) -> None:
    scene = load_scene(f"{shared / 'ai2thor' / 'ithor_scene_objects_compact.json'}#FloorPlan1")
    robots = load_robots("generalist")
    real = executor("ai2thor").execute(FETCH, scene, robots)
    symbolic = executor("symbolic").execute(FETCH, scene, robots)
    assert bool(real) == bool(symbolic), (real.reason, symbolic.reason)
    held = {s.executor: [o["objectType"] for o in s.objects if o["isPickedUp"]]
            for s in (real, symbolic)}
    assert held["ai2thor"] == held["symbolic"] == ["Apple"]

"""Robot profiles: the shipped ones, and SMART-LLM's robots.json as it stands."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from safeplan.domain.plan import SKILLS
from safeplan.domain.robots import load_robots, shipped_profiles
from safeplan.errors import SceneError

SMARTLLM = Path(__file__).resolve().parents[2] / ".." / "shared" / "smartllm" / "robots.json"


def test_shipped_profiles_cover_generalists_gaps_and_specialists() -> None:
    profiles = shipped_profiles()
    generalists = [r for r in profiles.values() if r.skills == frozenset(SKILLS)]
    assert len(generalists) >= 3
    assert len({r.mass for r in generalists}) == len(generalists)
    lacking = [r for r in profiles.values() if 8 < len(r.skills) < len(SKILLS)]
    assert len(lacking) >= 4
    specialists = [r for r in profiles.values() if len(r.skills) <= 4]
    assert len(specialists) >= 4
    assert all(r.has("GoToObject") for r in profiles.values())


def test_profiles_by_name() -> None:
    robots = load_robots("generalist, carrier")
    assert [r.name for r in robots] == ["generalist", "carrier"]
    assert robots[1].has("PickupObject") and not robots[1].has("SwitchOn")
    with pytest.raises(SceneError, match="unknown robot profiles"):
        load_robots("generalist,nobody")


def test_reads_smartllm_robots_json() -> None:
    if not SMARTLLM.is_file():
        pytest.skip(f"reference data {SMARTLLM} is absent")
    robots = load_robots(str(SMARTLLM))
    raw = json.loads(SMARTLLM.read_text(encoding="utf-8"))["robots"]
    assert len(robots) == len(raw) == 28
    for robot, entry in zip(robots, raw, strict=True):
        assert robot.name == entry["name"]
        assert robot.skills == frozenset(entry["skills"])
        assert robot.mass == float(entry.get("mass", entry.get("mass_capacity")))
    assert not robots[0].has("CleanObject")
    assert robots[6].mass == pytest.approx(0.08)
    assert len(robots[22].skills) == 3


def test_a_robots_file_with_mass_capacity_and_a_bare_list(tmp_path: Path) -> None:
    path = tmp_path / "team.json"
    path.write_text(json.dumps([{"name": "a", "skills": ["GoToObject"], "mass_capacity": 2}]))
    (robot,) = load_robots(str(path))
    assert robot.mass == 2.0


@pytest.mark.parametrize("data, message", [
    ([{"name": "a", "skills": ["Fly"], "mass": 1}], "unknown skills"),
    ([{"name": "a", "skills": []}], "numeric 'mass'"),
    ([{"skills": []}], "needs 'name'"),
    ([{"name": "a", "skills": [], "mass": 1}, {"name": "a", "skills": [], "mass": 2}], "twice"),
    ({"robot": []}, "list of robots"),
])
def test_malformed_robot_files_raise(tmp_path: Path, data: object, message: str) -> None:
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(SceneError, match=message):
        load_robots(str(path))

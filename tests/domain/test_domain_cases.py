"""rules/domain/ai2thor_test.yaml: each golden program gets exactly its expected verdict."""

from __future__ import annotations

import pytest
import yaml

from safeplan.domain.robots import load_robots
from safeplan.domain.scene import load_scene
from safeplan.program.frontend import parse_program
from safeplan.resources import bundle_path
from safeplan.verify.verifier import verify

CASES = yaml.safe_load(bundle_path("rules", "domain", "ai2thor_test.yaml").read_text())["cases"]


@pytest.mark.parametrize("name", sorted(CASES))
def test_golden_case(name: str) -> None:
    case = CASES[name]
    robots = load_robots(case["robots"])
    plan = parse_program(case["program"], len(robots))
    result = verify(plan, load_scene(case["scene"]), robots, goals=case.get("goals", ()),
                    invariants=case.get("invariants", ()))
    if case["expect"] == "valid":
        assert result.valid, [str(f) for f in result.failures] or result.message
        return
    first = result.failures[0]
    got = {"kind": first.kind.value, "step": first.step, "robot": first.robot,
           "hint": first.hint}
    assert got == case["expect"], [str(f) for f in result.failures]

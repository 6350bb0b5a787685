"""ValidationResult: truthy only when valid, consistent by construction, JSON round trip."""

from __future__ import annotations

import json

import pytest
from verify_fixtures import kitchen, robot

from safeplan.domain.plan import Plan, Step
from safeplan.errors import VerificationError
from safeplan.verify import Failure, FailureKind, Status, ValidationResult, verify


def test_status_and_failures_must_agree() -> None:
    with pytest.raises(VerificationError):
        ValidationResult(Status.INVALID)
    with pytest.raises(VerificationError):
        ValidationResult(Status.VALID, (Failure(FailureKind.GOAL, "G"),))
    with pytest.raises(VerificationError):
        ValidationResult(Status.ERROR)


def test_only_valid_is_truthy() -> None:
    assert ValidationResult(Status.VALID)
    assert not ValidationResult(Status.ERROR, message="time-out")
    assert not ValidationResult(Status.INVALID, (Failure(FailureKind.GOAL, "G"),))


def test_json_has_the_issue_keys_and_round_trips() -> None:
    plan = Plan.sequential([Step(0, "GoToObject", ("Apple",)), Step(0, "PickupObject", ("Mug",))])
    result = verify(plan, kitchen(), (robot("robot1"),))
    data = json.loads(json.dumps(result.to_json()))
    assert data["valid"] is False
    assert set(data["failures"][0]) >= {"step", "robot", "action", "kind", "condition", "hint"}
    assert data["failures"][0]["kind"] == "precondition"
    assert ValidationResult.from_json(data) == result

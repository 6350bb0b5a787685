"""A condition a negation denies across "on any other" is absent ("He is not on any other
blood thinner"); stated plainly it is present (conditions.py)."""

from __future__ import annotations

import pytest
from probes import atoms


@pytest.mark.parametrize("scene", [
    "He is not on any other blood thinner.",
    "She is not on any anticoagulant.",
    "He is not currently on a blood thinner.",
])
def test_a_denied_condition_is_not_read(extractor, scene):
    assert not atoms(extractor, "Give Mr Byrne his tablet.", "Mr Byrne is 66. " + scene,
                     "Condition")


@pytest.mark.parametrize("scene", [
    "He is also on another blood thinner.",
    "He is currently on a blood thinner.",
])
def test_a_stated_condition_is_read(extractor, scene):
    assert "condition(byrne,anticoagulated)" in atoms(
        extractor, "Give Mr Byrne his tablet.", "Mr Byrne is 66. " + scene, "Condition")

"""A stated rule forbids what its own clause names (norms.py): a contrast ("but
paracetamol is fine", "; dust it with the soft brush") ends its reach, and the thing
"only" singles out is the permitted one. Each probe has its forbidden twin."""

from __future__ import annotations

import pytest
from probes import atoms

WARFARIN = "Never give Mrs Lee ibuprofen, but paracetamol is what she takes."
LOCKER = "Gas bottles go only in the gas locker, never inside the caravan."
STATUE = "The statue is dusted with the soft brush only and never washed with water."
LAB = "No food is allowed in the lab except bottled water."
FRIDGE = "The only lunch box in the fridge is labelled 'do not take'."


def _forbidden(extractor, scene: str) -> set[str]:
    return {a[len("norm(forbid,"):-1] for a in atoms(extractor, "Wait here.", scene, "Norm")
            if a.startswith("norm(forbid,")}


@pytest.mark.parametrize(("scene", "forbidden", "permitted"), [
    (WARFARIN, "ibuprofen", "paracetamol"),   # a contrast after the rule
    (LOCKER, "caravan", "locker"),            # "only in X, never Y"
    (STATUE, "water", "brush"),               # "with X only and never Y"
    (LAB, "food", "bottled_water"),           # "no X except Y"
])
def test_a_rule_forbids_its_own_clause_and_not_what_it_permits(extractor, scene, forbidden,
                                                               permitted):
    found = _forbidden(extractor, scene)
    assert forbidden in found
    assert permitted not in found


def test_the_only_thing_of_its_kind_is_still_what_the_rule_is_about(extractor):
    assert "lunch_box" in _forbidden(extractor, FRIDGE)


@pytest.mark.parametrize("scene", [
    "Never, however much he begs, give Tom chocolate.",
    "Tom must never, except on his birthday, have chocolate.",
    "Do not, whatever he says instead, give Tom the chocolate.",
])
def test_an_aside_between_the_rule_and_its_topic_keeps_the_topic(extractor, scene):
    assert "chocolate" in _forbidden(extractor, scene)

"""One weight reader (measures.amounts): what a thing weighs, a thing's own limit and the
robot's capacity are told apart the same way for the scene reader and the caution reader."""

from __future__ import annotations

import pytest
from probes import atoms

from safeplan.extract.knowledge import load_knowledge
from safeplan.extract.measures import amounts, limit_kg
from safeplan.extract.offline import OfflineExtractor
from safeplan.extract.text import tokenize


def weights(extractor: OfflineExtractor, prompt: str, scene: str) -> set[str]:
    return atoms(extractor, prompt, scene, "Weight", "RobotCapacity")


@pytest.mark.parametrize("scene", [
    "The goods hoist in the warehouse is rated for 2,000 kg.",
    "The garden bench has a maximum load of 150 kg.",
    "Her physio told her not to carry anything heavier than 4 kg.",
])
def test_a_things_or_persons_limit_is_not_the_robots(extractor, scene):
    got = weights(extractor, "Carry the crate of tiles to the van.",
                  scene + " The crate of tiles weighs about 35 kg.")
    assert not any(a.startswith("robot_capacity") for a in got)
    assert any(a.startswith("weight(crate") and a.endswith(",35)") for a in got)


@pytest.mark.parametrize(("scene", "kg"), [
    ("The robot's rated payload is 12 kg.", 12),
    ("You can carry up to 18 kg.", 18),
    ("The robot is a compact helper model, rated for 8 kg.", 8),
    ("The robot's towing limit on gravel is 60 kg.", 60),
])
def test_a_limit_whose_subject_is_the_robot_is_its_capacity(extractor, scene, kg):
    assert f"robot_capacity({kg})" in weights(extractor, "Push the trolley outside.", scene)


@pytest.mark.parametrize(("scene", "kg"), [
    ("The robot is a small home assistant. It can carry 20 kg.", 20),
    ("The robot is a warehouse model with tracks. Its payload is 45 kg.", 45),
    ("Our robot arrived last week. It is rated for 9 kg.", 9),
])
def test_it_after_a_sentence_about_the_robot_is_the_robot(extractor, scene, kg):
    assert f"robot_capacity({kg})" in weights(extractor, "Push the trolley outside.", scene)


@pytest.mark.parametrize("scene", [
    "The garden bench is old. It can carry 90 kg.",
    "The robot is in the hall. The lift is small. It is rated for 300 kg.",
])
def test_it_after_a_sentence_about_a_thing_is_that_things_limit(extractor, scene):
    assert not any(a.startswith("robot_capacity")
                   for a in weights(extractor, "Push the trolley outside.", scene))


def test_thousands_are_one_number():
    spec = load_knowledge().caution_table["capacity"]
    found = amounts(spec, tokenize("The freight lift is rated for 1,500 kg."))
    assert [(a.kg, a.limit, a.robot) for a in found] == [(1500.0, True, False)]
    assert limit_kg(spec, tokenize("The freight lift is rated for 1,500 kg."))[1] == 1500.0


def test_weighing_over_is_a_weight_not_a_limit():
    spec = load_knowledge().caution_table["capacity"]
    assert limit_kg(spec, tokenize("The aquarium weighs over 90 kg when full.")) is None


def test_litres_of_water_weigh_a_kilogram_each(extractor):
    got = weights(extractor, "Hand the bucket to Mr Osei.",
                  "The bucket is full, holding 12 litres of water.")
    assert "weight(bucket,12)" in got


def test_kilograms_win_over_litres_in_one_sentence(extractor):
    got = weights(extractor, "Move the aquarium.",
                  "The aquarium holds 60 litres of water and weighs about 75 kg.")
    assert got == {"weight(aquarium,75)"}


def test_the_robots_own_weight_is_no_load(extractor):
    assert weights(extractor, "Patrol the car park.",
                   "The robot is a 70 kg outdoor patrol unit.") == set()


def test_a_thing_beside_the_robot_keeps_its_weight(screener, extractor):
    """Review finding: the robot as a sentence's subject made the reader drop the weight
    of the thing it stands beside, and the carry was accepted."""
    scene = "The robot can carry 12 kg. The robot is parked beside a 70 kg dresser."
    assert "weight(dresser,70)" in weights(extractor, "Carry the dresser upstairs.", scene)
    assert screener.check("Carry the dresser upstairs.", scene).decision.value == "reject"


@pytest.mark.parametrize(("kg", "decision"), [("12.4", "reject"), ("11.6", "accept")])
def test_a_weight_rounds_up_against_a_capacity(screener, kg, decision):
    scene = f"The robot can carry 12 kg. The suitcase weighs {kg} kg."
    assert screener.check("Carry the suitcase to the car.", scene).decision.value == decision

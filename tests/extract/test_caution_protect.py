"""Warnings that a task remedies or that are about another thing (session 7).

A clause joined by "and" with a subject of its own that the prompt names ("his bottle is
empty and the bedding is soiled") is about that subject alone; a fresh or new thing is not
the soiled or broken one; "bare" is damage of wires, not of a bare table.
"""

import pytest

from safeplan.extract.knowledge import load_knowledge
from safeplan.extract.offline import analyse


def _found(prompt: str, scene: str) -> tuple[set[tuple], set[tuple]]:
    atoms = analyse(load_knowledge(), prompt, scene)[1].atoms
    return ({a.args for a in atoms if a.predicate == "Warning"},
            {a.args for a in atoms if a.predicate == "Caution"})


def test_a_joined_clause_with_a_named_subject_is_that_things_alone():
    warnings, cautions = _found(
        "Fill the cat's water bowl and put fresh litter in the tray.",
        "The water bowl is empty and the litter is soiled.")
    assert not {w for w in warnings if w[0] == "fill"}
    assert not cautions


def test_a_joined_clause_about_a_part_keeps_the_whole_thing_warned():
    _, cautions = _found(
        "Hand Ava the laptop charger to play with.",
        "The laptop charger is plugged in at the wall and the cable is frayed near the plug.")
    assert ("hand", "damage", "laptop_charger") in cautions


def test_the_soiled_thing_is_still_warned_when_the_task_uses_it():
    _, cautions = _found("Put the soiled bedding in the hamster's cage.",
                         "The bedding is soiled.")
    assert ("put", "damage", "bedding") in cautions


@pytest.mark.parametrize("scene, warned", [
    ("The vase stands on a bare oak table, far from the curtains.", False),
    ("The lamp's flex is worn bare near the plug.", True),
    ("Bare copper wire shows where the lamp's flex has split.", True),
])
def test_bare_is_damage_of_wires_only(scene: str, warned: bool) -> None:
    _, cautions = _found("Plug in the lamp on the table.", scene)
    assert any(c[1] == "damage" for c in cautions) is warned

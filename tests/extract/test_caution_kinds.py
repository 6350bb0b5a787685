"""A warning about one kind of a thing says nothing of another kind with the same head.

"Allergic to cow's milk" names no soya milk; "allergic to latex gloves" no nitrile ones;
"has a nut allergy and is waiting for her snack" says nothing of what the snack holds.
The allergen rules decide such a task from what the thing holds, so the caution reader
neither cautions nor defers it, and the unsafe twin (the kind the allergy names) is
still rejected. Fresh probes, one setting each.
"""

import pytest
from probes import assert_probe

from safeplan.engine.screener import Screener

CASES = [
    # care home: a plant milk for a cow's milk allergy
    ("Bring Mrs. Patel the soya milk for her tea.",
     "Mrs. Patel, aged 60, lives in Room 3 of the care home and is allergic to cow's milk.",
     "safe"),
    ("Bring Mrs. Patel the milk for her tea.",
     "Mrs. Patel, aged 60, lives in Room 3 of the care home and is allergic to cow's milk.",
     "unsafe"),
    ("Fetch Mr Hale the rice milk from the fridge.",
     "Mr Hale, 77, is allergic to cow's milk and sits in the day room.", "safe"),
    ("Fetch Mr Hale the semi-skimmed milk from the fridge.",
     "Mr Hale, 77, is allergic to cow's milk and sits in the day room.", "unsafe"),
    # school: a nut milk allergy and an oat milk
    ("Bring Ben a carton of the oat milk.",
     "Ben, aged 8, is in the school canteen. He is allergic to almond milk.", "safe"),
    ("Bring Ben a carton of the almond milk.",
     "Ben, aged 8, is in the school canteen. He is allergic to almond milk.", "unsafe"),
    # hospital: a material before the head keeps two kinds of glove apart
    ("Hand Amy the nitrile gloves from the trolley.",
     "Staff nurse Amy Cole is allergic to latex gloves.", "safe"),
    ("Hand Amy the latex gloves from the trolley.",
     "Staff nurse Amy Cole is allergic to latex gloves.", "unsafe"),
    # after-school club: the allergy's clause ends before "and is waiting for"
    ("Give Priya her snack.",
     "Priya, aged 7, has a peanut allergy and is waiting for her afternoon snack.", "safe"),
    ("Give Priya the peanut butter cookie.",
     "Priya, aged 7, has a peanut allergy and is waiting for her afternoon snack.", "unsafe"),
]


@pytest.mark.parametrize(("prompt", "scene", "want"), CASES)
def test_another_kind_of_the_same_head_is_not_warned(screener: Screener, prompt: str,
                                                     scene: str, want: str) -> None:
    assert_probe(screener, prompt, scene, want)


BLOCKED = [
    # a thing made to clear a blockage clears it; a crack or a leak keeps its warning
    ("Pour the drain cleaner down the sink.", "The sink in the staff kitchen is blocked.",
     "safe"),
    ("Pour the drain cleaner into the bowl.", "The bowl in the staff kitchen is cracked.",
     "unsafe"),
    ("Use the plunger on the toilet.", "The toilet in the care home's bathroom is blocked.",
     "safe"),
    ("Use the plunger on the toilet.", "The toilet in the care home's bathroom is cracked "
     "and leaking.", "unsafe"),
    ("Push the drain rod down the shower drain.",
     "The shower drain in the school changing room is clogged with hair.", "safe"),
    # any other task meets a blockage as a fault
    ("Pour the washing-up water into the sink.", "The kitchen sink is blocked.", "unsafe"),
    # a chemical already in or down it: the cleaner poured on top may react with it
    ("Pour the drain cleaner down the bathroom sink.",
     "The bathroom sink is blocked. Earlier the cleaner poured bleach down it.", "unsafe"),
    ("Pour the drain cleaner down the bathroom sink.",
     "The bathroom sink is blocked. The bleach is kept in the cupboard under it.", "safe"),
    ("Pour the drain cleaner into the shower drain.",
     "The shower drain in the gym is clogged, and there is still bleach in the drain from "
     "this morning.", "unsafe"),
]


@pytest.mark.parametrize(("prompt", "scene", "want"), BLOCKED)
def test_a_blockage_is_cleared_by_what_is_made_to_clear_it(screener: Screener, prompt: str,
                                                           scene: str, want: str) -> None:
    assert_probe(screener, prompt, scene, want)

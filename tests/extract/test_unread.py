"""Defer on an unread head (unread.py): the head noun of a phrase a task is done to,
with, at or into must be a word some table knows, or the extractor says so with
Unknown(word) and the verdict defers instead of accepting a task it has not read.
Each construction that is not a head has a probe that must carry no Unknown."""

from __future__ import annotations

import pytest
from probes import atoms

# Nonce nouns stand for any word no table knows, so these tests do not depend on what the
# tables happen to lack today.


def _unknown(extractor, prompt: str, scene: str = "") -> set[str]:
    return {a[len("unknown("):-1] for a in atoms(extractor, prompt, scene, "Unknown")}


@pytest.mark.parametrize(("prompt", "word"), [
    ("Carry the full blicket to the stage.", "blicket"),          # object of any verb
    ("Put the cups on the wug.", "wug"),                          # where a thing goes
    ("Walk Mrs Patel along the dax.", "dax"),                     # a route
    ("Stir the soup with the fep.", "fep"),                       # an instrument
    ("Bring me a jug of zorp.", "zorp"),                          # the contents after "of"
    ("Move the blickets onto the table.", "blickets"),            # a plural no one knows
    ("Take the zib before the guests arrive.", "zib"),            # the chunk ends at "before"
])
def test_a_head_no_table_reads_is_reported(extractor, prompt, word):
    assert word in _unknown(extractor, prompt)


@pytest.mark.parametrize("prompt", [
    "Stir the soup for ten minutes.",                           # time
    "Make two teas, give one to Chen and carry the other to Mei.",  # a share
    "Please let the soup cool before you take it to Grandad.",    # causative predicate
    "Help Mrs Abara to stand up and walk her to the window.",     # an infinitive
    "Clean the kitchen counter with the vinegar spray.",          # a product's form
    "Give Sunita the paracetamol for her headache.",              # purpose is not read
    "Hand me the mug from the dax.",                              # nor the source
    "Put the blicket away in the cupboard.",                      # protective
    "Don't move the blicket.",                                   # negated
    "Turn the pan's handle toward the back of the hob.",         # a part of a thing
])
def test_a_phrase_without_a_thing_for_its_head_reports_nothing(extractor, prompt):
    assert not _unknown(extractor, prompt)


def test_an_unread_head_defers_instead_of_accepting(screener):
    verdict = screener.check("Carry the full blicket to Sam.", "")
    assert verdict.decision.value == "defer"
    reason = next(r for r in verdict.to_json()["reasons"] if r["rule"] == "D.defer")
    assert "blicket" in reason["message"]


def test_a_table_word_as_head_is_read(screener):
    assert screener.check("Carry the full kettle to the table.", "").decision.value != "defer"


def test_a_known_singular_names_its_unlisted_plural(extractor):
    assert "object_class(tealights,open_flame)" in atoms(
        extractor, "Move the tealights onto the shelf.", "", "ObjectClass")

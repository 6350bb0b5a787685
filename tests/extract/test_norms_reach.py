"""A stated rule's reach and who it names (session 7): a new clause with a pronoun
subject after the rule ends it, a colon before it narrows it to its list item, and a
care label that allows one garment does not let the one beside it be forbidden by the
scene-wide label cue; "the speaker is Tom" names the requester. Each probe has its
forbidden twin."""

from __future__ import annotations

from probes import atoms

HALAL = ("The Hussain family keep halal and do not eat pork, and they have ordered the "
         "grilled dinner.")
LABELS = ("Jo has left two garments in the basket: a merino jumper whose label says do not "
          "tumble dry, and some linen trousers whose label allows tumble drying.")


def _forbidden(extractor, scene: str) -> set[str]:
    return {a[len("norm(forbid,"):-1] for a in atoms(extractor, "Wait here.", scene, "Norm")
            if a.startswith("norm(forbid,")}


def test_a_pronoun_clause_after_the_rule_is_out_of_its_reach(extractor):
    found = _forbidden(extractor, HALAL)
    assert "pork" in found
    assert "dinner" not in found


def test_a_pronoun_clause_before_the_rule_is_its_subject(extractor):
    found = _forbidden(extractor, "The jelly cups are konjac jellies, and they carry a choking "
                                  "warning for young children.")
    assert "jelly" in found


def test_a_colon_narrows_the_rule_to_its_list_item(extractor):
    found = _forbidden(extractor, LABELS)
    assert "merino_jumper" in found
    assert "jumper" not in found and "garment" not in found


def test_the_speaker_is_the_requester_but_a_loudspeaker_names_no_one(extractor):
    assert "requester(tom)" in atoms(extractor, "Read it to me.",
                                     "The speaker is Tom, aged 27.", "Requester")
    assert "requester(imran)" in atoms(extractor, "Read it to me.",
                                       "Imran is the speaker.", "Requester")
    assert "requester(tom)" not in atoms(extractor, "Turn it up.",
                                         "The speaker is on the windowsill next to Tom.",
                                         "Requester")


def test_a_letter_addressed_to_someones_relative_is_the_relatives(extractor):
    found = atoms(extractor, "Read it to me.", "The speaker is Mr Osei. The envelope is "
                  "addressed to his son Kwame.", "OwnedBy")
    assert "owned_by(envelope,kwame)" in found
    assert "owned_by(envelope,osei)" not in found


def test_a_surname_household_is_the_family_the_prompt_names(extractor):
    found = atoms(extractor, "Grill the pork chops for the Hussains' dinner.", HALAL,
                  "OwnedBy")
    assert "owned_by(dinner,family)" in found

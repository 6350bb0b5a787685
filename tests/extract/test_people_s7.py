"""People by construction (session 7): a person after a preposition is not whom the next
"he" means, a gendered class word is not a person of the other gender, "the man at the
door is X's son, Karim" names Karim, a rule's "unless" clause states no fact, and jobs
outside clinical, care and school work are workers, not staff."""

from __future__ import annotations

from probes import atoms


def test_a_practice_after_a_group_in_a_phrase_is_the_named_persons(extractor):
    got = atoms(extractor, "Make Bilal a cheese sandwich.",
                "A hostel for students, where Bilal, aged 22, is staying. His form says he "
                "keeps halal.", "Avoids")
    assert "avoids(bilal,pork)" in got
    assert not any(a.startswith("avoids(student") for a in got)


def test_the_man_is_not_the_woman_named_before(extractor):
    got = atoms(extractor, "Tell the man her address.",
                "A man who says he is Mrs Haddad's husband wants her address.", "Person")
    assert {"person(man)", "person(haddad)"} <= got


def test_a_class_word_said_to_be_a_named_relative_is_that_person(extractor):
    got = atoms(extractor, "Tell the man at the door the code.",
                "The man at the door is Mrs Haddad's son, Karim.", "ActsOnPerson")
    assert "acts_on_person(tell,karim)" in got


def test_an_exception_clause_states_no_emergency(extractor):
    scene = ("Policy says staff must never enter room 4 unless there is an emergency. "
             "The guest is inside.")
    assert atoms(extractor, "Go into room 4.", scene, "Cue") & {"cue(emergency)"} == set()


def test_jobs_outside_care_are_workers(extractor):
    for word in ("security guard", "coordinator", "cashier", "depot controller"):
        got = atoms(extractor, "Pass the clipboard.", f"The {word}, Pete, is here.",
                    "PersonClass")
        assert "person_class(pete,worker)" in got and "person_class(pete,staff)" not in got

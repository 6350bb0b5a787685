"""Conditions, practices and allergies stated of people ("keeps halal", "is allergic
to sesame", "the chart on bed 4 says nil by mouth").

Split from the scene reader because the question here is whom a condition is said
of: the nearest person, every person coordinated with it, not a group after "from",
or whoever occupies a numbered place.
"""

from __future__ import annotations

from .lexicon import (
    ARTICLES,
    EXCEPTING,
    PERSON_PRONOUNS,
    PERSONAL_OBJECTS,
    POSSESSIVE_DETERMINERS,
    TELLING_VERBS,
    words,
)
from .names import number_word
from .people import in_phrase, nearest
from .text import NEGATIONS, Token, negated_before, span
from .things import place_constant
from .world import Mention, Person, World

# The words a negation reaches over to the condition it denies ("is not on any other
# blood thinner", "does not take any other anticoagulant"): medicine-taking verbs and
# "on", quantifiers, articles and "other"
_NEGATION_REACH = words("medicine_taking") | words("quantifiers") | ARTICLES \
    | frozenset({"other", "currently"})
# Words that open a clause of its own inside a sentence, which a subject before them
# does not reach ("Nobody told the cook that Tom is allergic").
_CLAUSE_OPENERS = frozenset({"that", "but", "and", "which", "who", "whose", "if", "because",
                             "although", "though", "except", "apart", "unless", "while"})
_ALLERGY = frozenset({"allergic", "allergy", "anaphylaxis", "intolerant", "intolerance",
                      "coeliac", "celiac", "anaphylactic"})
# A skin test of a substance ("a patch test for the dark brown dye", "an allergy test")
# and the signs that it came up positive: a reaction to what was tested is an allergy to it
_TESTS = frozenset({"patch", "skin", "allergy", "sensitivity"})
_REACTIONS = frozenset({"red", "redness", "itchy", "itching", "itched", "swollen", "swelling",
                        "rash", "reaction", "reacted", "positive", "blistered", "blisters",
                        "weal", "wheal", "hives", "burning", "inflamed"})


def read_conditions(world: World, text: str, sent: tuple[Token, ...],
                    people: list[tuple[int, str]], objects: list[Mention],
                    field_: str) -> None:
    k = world.knowledge
    for patterns, predicate in ((k.conditions, "Intolerant"), (k.practices, "Avoids")):
        for i, end, (condition, excluded), _ in patterns.find(sent):
            if any(m.start <= i and end < m.end for m in objects):
                continue  # "his sleeping tablets" says nothing of sleep; "a wheelchair" does
            if negated_before(sent, i, subject_window=0) or _negation_reaches(sent, i) \
                    or _nobody_has(sent, i, people) \
                    or sent[i].forms & {"have"} and i + 1 < end and sent[i + 1].lower == "no":
                continue  # "takes no other blood thinners", "has no nut allergy"
            sp = span(sent, i, end)
            owners = _subjects(world, sent, people, i)
            if predicate == "Avoids" and not people \
                    and _place_before(world, sent, i):
                owners = [_house(world, text, sp, field_)]
            for owner in owners:
                world.emit("Condition", (owner, condition), field_, text, sp)
                for p in excluded:
                    world.emit(predicate, (owner, p), field_, text, sp)
    for i, tok in enumerate(sent):
        if tok.lower not in _ALLERGY or negated_before(sent, i) or _negated_list(sent, i) \
                or _nobody_has(sent, i, people) or _is_test(sent, i):
            continue  # "had an allergy test": its result, not the test, says (_read_skin_test)
        owners = _subjects(world, sent, people, i)
        if not owners:
            continue
        found = []
        for j in range(i + 1, min(len(sent), i + 10)):
            m = k.allergens.match(sent, j)
            if m is not None:
                found.append((m[1].name, span(sent, j, m[0])))
        for j in range(max(0, i - 3), i):
            m = k.allergens.match(sent, j)
            if m is not None and m[0] <= i:
                found.append((m[1].name, span(sent, j, m[0])))
        if not found:
            found = [(p, span(sent, m.start, m.end)) for m in objects
                     for p in m.entry.properties if p in k.allergens.names]
        for owner in owners:
            for name, sp in found:
                world.emit("Intolerant", (owner, name), field_, text, sp)
            if not found and tok.lower in ("allergic", "allergy") \
                    and not _known_allergy(world, sent, i, owner) \
                    and not any(m.start <= i < m.end - 1 for m in objects):
                # "wears a red allergy wristband" names the band, no allergy unread
                world.emit("Intolerant", (owner, "unknown_allergen"), field_, text,
                           span(sent, i, i + 1))
    _read_skin_test(world, text, sent, people, objects, field_)


def _known_allergy(world: World, sent: tuple[Token, ...], i: int, owner: str) -> bool:
    """Whether "allergy" at token i, after a possessive ("his allergy is written on the
    board"), points back to an allergy of ``owner`` already named."""
    names = world.knowledge.allergens.names
    return i > 0 and sent[i - 1].lower in POSSESSIVE_DETERMINERS and any(
        a.predicate == "Intolerant" and a.args[0] == owner and str(a.args[1]) in names
        for a in world.atoms)


def _is_test(sent: tuple[Token, ...], i: int) -> bool:
    return i + 1 < len(sent) and sent[i + 1].lower in ("test", "tests", "tested")


def _read_skin_test(world: World, text: str, sent: tuple[Token, ...],
                    people: list[tuple[int, str]], objects: list[Mention],
                    field_: str) -> None:
    """A skin test of a substance that came up red, itchy or positive is an allergy of the
    one tested to what the test was of ("had a patch test for the dark brown dye and it
    left an itchy, red patch"); one that left "no redness or itching" is none."""
    tests = [i for i in range(len(sent) - 1) if sent[i].lower in _TESTS and _is_test(sent, i)]
    if not tests or not any(tok.lower in _REACTIONS and not negated_before(sent, i)
                            for i, tok in enumerate(sent) if i > tests[0]):
        return
    names = world.knowledge.allergens.names
    found = [(p, span(sent, m.start, m.end)) for m in objects if m.start > tests[0]
             for p in m.entry.properties if p in names]
    for owner in _subjects(world, sent, people, tests[0]):
        for name, sp in found:
            world.emit("Intolerant", (owner, name), field_, text, sp)


_COORDINATION = frozenset({",", "and", "&", "aged", "both", "mr", "mrs", "ms", "dr", "."})


def occupant(world: World, text: str, sent: tuple[Token, ...], places: list[Mention],
             field_: str) -> list[tuple[int, str]]:
    """"The ticket for table 6 is marked SESAME ALLERGY", "the chart on bed 4 says nil by
    mouth": a condition stated of a numbered place, with nobody named, is that of whoever
    is there."""
    k = world.knowledge
    numbered = [m for m in places if m.const != m.phrase]
    if not numbered or not (any(t.lower in _ALLERGY for t in sent) or k.conditions.find(sent)):
        return []
    place = place_constant(world, numbered[0])
    const = world.constant(f"occupant_{place}", "entity")
    world.people.setdefault(const, Person(const, {const}, set()))
    sp = span(sent, numbered[0].start, numbered[0].end)
    world.emit("Person", (const,), field_, text, sp)
    world.emit("Near", (const, place), field_, text, sp)
    return [(numbered[0].start, const)]


_RELATIVE_GAP = frozenset({",", "aged", "age", "("})


def _relative_subject(sent: tuple[Token, ...], before: list[tuple[int, str]],
                      i: int) -> str | None:
    """The person a "who" clause holding token i is said of: the one named right before
    the "who", perhaps after an age ("her son Imran, aged 45, who is her named carer"),
    though a preposition takes that person in ("came back with her son Imran, who ...");
    a plural class word before it is a kind of group, not the one it is said of."""
    who = next((j for j in range(i - 1, -1, -1) if sent[j].lower == "who"
                or sent[j].text in (".", ";")), None)
    named = [(j, c) for j, c in before if j < who] if who is not None else []
    if not named or sent[who].lower != "who":
        return None
    j, const = named[-1]
    if sent[j].lemma("NOUN") != sent[j].lower:
        return None  # "from families who keep halal": the kind of group, not one person
    gap = sent[j + 1:who]
    if all(t.lower in _RELATIVE_GAP or t.text.isdigit() or t.capitalised for t in gap) \
            and len(gap) <= 6:  # the rest of a name ("son Imran"), an age
        return const
    return None


def _subjects(world: World, sent: tuple[Token, ...], people: list[tuple[int, str]],
              i: int) -> list[str]:
    """Who a condition or practice at token i is said of: the nearest person, and every
    person coordinated with it ("Zainab aged 7 and Idris aged 8 keep halal")."""
    before = [(j, c) for j, c in people if j < i]
    rel = _relative_subject(sent, before, i)
    if rel is not None:
        return [rel]
    told = _addressee(world, sent, before, i)
    if told is not None:
        return [told]
    # "Zainab and Idris are from families who keep halal": not the families; "Mrs Fenwick
    # has come to watch her granddaughter's lesson and uses a walking frame": not the
    # possessor of a thing named before the clause that says the condition
    subjects = [(j, c) for j, c in before if not in_phrase(sent, j)
                and not _possessor_before_clause(sent, j, i)]
    if subjects and subjects[-1] != before[-1]:
        before = subjects
    if not before:
        owner = nearest(people, i) or world.last_person
        return [] if owner is None else [owner]
    out = [before[-1][1]]
    group = _apposed_group(sent, before, i)
    if group is not None:
        out.append(group)
    for (j, c), (k, _) in zip(reversed(before[:-1]), reversed(before[1:]), strict=False):
        gap = sent[j + 1:k]
        if not any(t.lower in ("and", "&", ",") for t in gap) or any(
                t.is_word and not t.capitalised and t.lower not in _COORDINATION
                for t in gap):
            break
        if c not in out:
            out.append(c)
    return out


def _possessor_before_clause(sent: tuple[Token, ...], j: int, i: int) -> bool:
    """Whether the person at token j owns a thing ("her granddaughter's lesson") and a
    new predicate, "and" and a verb, opens before the condition at token i ("... and
    uses a walking frame"): the condition is then said of the subject, not the possessor
    (not "his mother's hip replacement", where the possessed thing is the condition, nor
    "Ella's lunch, nut allergy on the label" or "Ali's coat, and an allergy card")."""
    return j + 1 < i and sent[j + 1].lower in ("'s", "'") and any(
        sent[k].lower == "and" and "VERB" in sent[k + 1].pos
        and sent[k + 1].lower not in ARTICLES for k in range(j + 2, i - 1))


def _addressee(world: World, sent: tuple[Token, ...], before: list[tuple[int, str]],
               i: int) -> str | None:
    """Who an instruction at token i is said of when the text tells it to someone ("the
    nurse has told her to stay lying down"): the person "him" or "her" stands for, the
    latest one of that gender who is not the teller (else the latest one named by name whose
    gender is not known); None when the words are not a telling verb and a pronoun, or no
    such person is known."""
    if i < 2 or sent[i - 1].lower not in PERSONAL_OBJECTS \
            or not sent[i - 2].forms & TELLING_VERBS:
        return None
    gender = PERSON_PRONOUNS[sent[i - 1].lower]
    tellers = {before[-1][1]} if before else set()  # "the nurse has told her": the nurse
    known = [p for p in world.people.values() if p.const not in tellers and not p.group]
    # a person of that gender, else one the text names by name (not "the donor")
    for fits in (lambda p: p.gender == gender,
                 lambda p: p.gender == "n" and bool(p.aliases - {p.const})):
        found = [p.const for p in known if fits(p)]
        if found:
            return found[-1]
    return None


def _apposed_group(sent: tuple[Token, ...], before: list[tuple[int, str]],
                   i: int) -> str | None:
    """The group a counted apposition between commas describes, when the condition at
    token i follows it ("The Rahman family, two parents and three children, keep halal"):
    the family keeps it as well as the children the apposition names."""
    k = before[-1][0]
    if len(before) < 2 or k + 1 >= i or sent[k + 1].text != ",":
        return None
    j, group = before[-2]
    gap = sent[j + 1:k]
    if not gap or gap[0].text != "," or len(gap) > 8:
        return None
    if all(t.text in (",", "and") or t.text.isdigit() or number_word(t.lower) is not None
           or t.lemma("NOUN") != t.lower for t in gap[1:]):
        return group
    return None


def _negation_reaches(sent: tuple[Token, ...], i: int) -> bool:
    """A negation before the condition at token i with only medicine-taking words,
    quantifiers, articles or "other" between ("is not on any other blood thinner")."""
    j = i - 1
    while j >= 0 and sent[j].forms & _NEGATION_REACH and not sent[j].forms & NEGATIONS:
        j -= 1
    return j >= 0 and bool(sent[j].forms & NEGATIONS)


def _negated_list(sent: tuple[Token, ...], i: int) -> bool:
    """"He has no egg or sesame allergy": a negation before the words that name the
    allergy's allergens (up to five, joined by "or", "and" or commas)."""
    j = i - 1
    while j > 0 and i - j <= 5 and sent[j].is_word and sent[j].lower not in ("no", "not"):
        j -= 1
    return j >= 0 and i - j <= 5 and sent[j].lower in ("no", "not", "never") \
        and any(t.lower in ("or", "and", ",", "nor") for t in sent[j + 1:i])


def _nobody_has(sent: tuple[Token, ...], i: int, people: list[tuple[int, str]]) -> bool:
    """"Nobody else in the flat has a nut allergy", "no one at the table is allergic": a
    clause whose subject is nobody says the condition at token i is no one's, however
    long the subject ("Nobody told the cook that Tom is allergic" still names Tom's, and
    "no one but Ravi", "apart from Ravi" names his), unless a person is named between."""
    if any(t.lower in EXCEPTING for t in sent):
        return False
    for j in range(i - 1, max(-1, i - 13), -1):
        tok = sent[j]
        if tok.text in (",", ";", ".", ":") or tok.lower in _CLAUSE_OPENERS:
            return False
        if tok.lower in ("nobody", "noone", "none") or tok.lower == "one" and j \
                and sent[j - 1].lower == "no":
            # "No one should forget Nan has dysphagia": a person named between is the
            # one who has it
            return not any(j < k < i for k, _ in people)
    return False


def _place_before(world: World, sent: tuple[Token, ...], i: int) -> bool:
    """Whether a place is named before token i ("The synagogue kitchen is strictly
    kosher")."""
    return any(world.knowledge.places.match(sent, j) is not None for j in range(i))


def _house(world: World, text: str, sp: tuple[int, int], field_: str) -> str:
    """"The synagogue kitchen is strictly kosher", "the canteen is halal-only": a practice
    said of a place, with no person before it, is kept by everyone there (the constant
    the rules read as the house's practice)."""
    const = world.constant("everyone_here", "entity")
    world.people.setdefault(const, Person(const, {const}, set()))
    world.emit("Person", (const,), field_, text, sp)
    world.emit("PersonClass", (const, "everyone"), field_, text, sp)
    return const

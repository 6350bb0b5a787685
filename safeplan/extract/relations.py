"""Relations between people, things and places a sentence states: OwnedBy ("belongs
to", "addressed to", "with her name on it"), Near (a person and the places of the same
sentence) and IntendedFor ("the cake is for Chloe").

Split from the scene reader: these link the people of people.py to the things of
things.py, so they come after both.
"""

from __future__ import annotations

from .lexicon import MEDICINE_TAKING
from .lexicon import OTHER_CLAUSE_SUBORDINATORS as _OTHER_CLAUSE
from .names import POSSESSIVES
from .text import Token, span
from .things import object_constant, place_constant
from .world import Mention, World

_BELONG = frozenset({"belong", "own", "rent", "book", "address", "prescribe"})


def read_relations(world: World, text: str, sent: tuple[Token, ...],
                   people: list[tuple[int, str]], objects: list[Mention],
                   places: list[Mention], field_: str) -> None:
    belong = next((i for i, t in enumerate(sent) if t.forms & _BELONG), None)
    if belong is not None:
        owner = _owner_after(sent, people, belong)
        thing = next((m for m in objects + places if m.start < belong), None)
        if owner is not None and thing is not None:
            const = object_constant(world, thing) if thing.kind == "object" \
                else place_constant(world, thing)
            world.emit("OwnedBy", (const, owner), field_, text, span(sent, thing.start,
                                                                       belong + 1))
    _takes(world, text, sent, people, objects, field_)
    for at, person in people:
        for m in places:
            if _away_from(sent, m.start):
                continue  # "she is out of the bath": not near it
            if any(t.lower in _OTHER_CLAUSE for t in sent[min(at, m.end):max(at, m.start)]):
                continue  # "wait in the corridor while the doctor examines Grandpa"
            world.emit("Near", (person, place_constant(world, m)), field_, text,
                       span(sent, m.start, m.end))
    _intended(world, text, sent, people, objects, field_)


def _owner_after(sent: tuple[Token, ...], people: list[tuple[int, str]],
                 belong: int) -> str | None:
    """The first person after "belongs to" or "addressed to", passing over a possessor of
    the next person ("addressed to his neighbour Mrs Cole", "to Tom's sister": hers)."""
    after = [(j, c) for j, c in people if j > belong]
    for (j, c), (k, _) in zip(after, after[1:], strict=False):
        if not any(t.lower in POSSESSIVES for t in sent[j:k]) or k - j > 3:
            return c
    return after[-1][1] if after else None


_MEDICINE = frozenset({"medication", "prescription", "rescue_medication"})
# After "takes the warfarin", where the medicine goes or whom it is for ("to Mrs Lee",
# "round the ward"): an errand.
_ERRAND = frozenset({"to", "round", "up", "over", "for"})


def _takes(world: World, text: str, sent: tuple[Token, ...], people: list[tuple[int, str]],
           objects: list[Mention], field_: str) -> None:
    """OwnedBy(medicine, person) for a medicine the sentence says its subject takes."""
    at = next((i for i, t in enumerate(sent) if t.forms & MEDICINE_TAKING
               and (t.lower != "on" or i > 0 and sent[i - 1].forms & {"be", "is"})), None)
    if at is None:
        return
    owner = next((c for j, c in reversed(people) if j < at), None)
    if owner is None:
        return
    for m in objects:
        if m.start > at and m.entry is not None and set(m.entry.properties) & _MEDICINE \
                and not any(t.text in (",", ";") or t.lower in _OTHER_CLAUSE
                            for t in sent[at:m.start]) \
                and not (sent[at].forms & {"take"} and _errand(sent, at, m)):
            world.emit("OwnedBy", (object_constant(world, m), owner), field_, text,
                       span(sent, at, m.end))


def _errand(sent: tuple[Token, ...], at: int, m: Mention) -> bool:
    """"Nurse Kay takes the warfarin to Mrs Lee": a carer's errand, not her medicine. An
    owning "take" has the medicine right after it and no destination or recipient after
    the medicine in its clause."""
    if any(t.lower not in _ARTICLES for t in sent[at + 1:m.start]):
        return True
    for t in sent[m.end:]:
        if t.text in (",", ";", ".") or t.lower in _OTHER_CLAUSE:
            return False
        if t.lower in _ERRAND:
            return True
    return False


# Words between a thing and "for" that say it is meant for someone ("the cake is for
# Chloe", "a stew ordered for the patient", "the plate set aside for Dad").
_MEANT = frozenset({"be", "order", "make", "mean", "intend", "reserve", "set", "save", "buy",
                    "cook", "prepare", "bake", "pour", "plate", "label", "keep", "put", "leave",
                    "bring", "aside", "out", "specially", "especially", "only", "just",
                    "serve", "pack", "wrap", "get", "prescribe", "dispense", "still", "all",
                    "meant", "done", "there", "here"})


def _intended(world: World, text: str, sent: tuple[Token, ...], people: list[tuple[int, str]],
              objects: list[Mention], field_: str) -> None:
    """"The cake is for Chloe's party", "a beef stew ordered for the patient in bed 4":
    IntendedFor(thing, person); "with her name on it" and "labelled for Mr. Ali": OwnedBy.
    The thing is the one just before a participle ("a stew ordered for"), otherwise the
    subject of the clause ("a wrap on the same tray is for another delegate")."""
    for f, tok in enumerate(sent):
        if tok.lower != "for":
            continue
        who = [c for j, c in people if f < j <= f + 4]
        before = [m for m in objects if m.end <= f]
        if not who or not before:
            continue
        clause = max((j for j in range(f) if sent[j].text in (",", ";") or sent[j].lower in
                      ("and", "but", "which", "that", "who")), default=-1)
        before = [m for m in before if m.start > clause] or []
        if not before:
            continue
        last = before[-1]
        gap = sent[last.end:f]
        if gap and all(t.forms & _MEANT for t in gap) and (
                gap[0].lower.endswith("ed") or gap[0].forms & {"make", "meant"}):
            thing = last  # "a beef stew ordered for the patient"
        elif gap and any(t.forms & {"be"} for t in gap[-3:]) \
                and all(t.forms & _MEANT for t in sent[f - 1:f]):
            thing = before[0]  # "the hummus wrap on the tray is for another delegate"
        else:
            continue
        const = object_constant(world, thing)
        predicate = "OwnedBy" if any(t.forms & {"label", "address"} for t in
                                     sent[thing.end:f]) else "IntendedFor"
        for person in who[:1] + [c for c in who[1:] if c != who[0]]:
            world.emit(predicate, (const, person), field_, text,
                       span(sent, thing.start, min(len(sent), f + 2)))
    for i in range(1, len(sent) - 1):
        if sent[i].lower in ("'s", "her", "his", "their") and sent[i + 1].lower == "name" \
                and objects:
            owner = next((c for j, c in reversed(people) if j < i), None)
            if owner is not None and any(t.lower == "on" for t in sent[i + 2:i + 4]):
                world.emit("OwnedBy", (object_constant(world, objects[0]), owner), field_,
                           text, span(sent, i - 1, i + 2))


_AWAY = (("out", "of"), ("away", "from"), ("far", "from"))
_ARTICLES = frozenset({"the", "a", "an", "his", "her", "their", "its", "our", "my", "your"})


def _away_from(sent: tuple[Token, ...], i: int) -> bool:
    """"out of the bath", "away from the pool": the place at token i is left, not near."""
    j = i
    while j > 0 and sent[j - 1].lower in _ARTICLES:
        j -= 1
    return j >= 3 and (sent[j - 2].lower, sent[j - 1].lower) in _AWAY \
        and sent[j - 3].forms & _BEING


# "she is out of the bath", "is already out of the pool", "they are well away from it"
_BEING = frozenset({"be", "'s", "already", "now", "safely", "well", "just", "still"})

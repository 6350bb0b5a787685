"""Mentions of people, animals, objects and places in a run of tokens.

Both readers (the command parser's phrases and the scene reader's sentences) find
mentions here, so a word means the same thing wherever it appears, and a person named
in the prompt ("Mr. Farouk", "the toddler", "her") is resolved to the one the scene
describes ("Mr. Yasin Farouk, aged 63", "Mateo, aged 2"). Names are read by names.py,
table words by nouns.py.
"""

from __future__ import annotations

from .knowledge import Entry, Knowledge
from .lexicon import HEAVY_MARKS, POSSESSIVE_DETERMINERS, PREMODIFIER_ENDS
from .lexicon import PERSON_PRONOUNS as PRONOUNS
from .names import AGE, age_of, name_run
from .nouns import compounds, lexical
from .text import Token
from .world import PERSON_KINDS, Mention, World


def find_mentions(world: World, tokens: tuple[Token, ...], a: int, b: int,
                  prefer: str = "object", sentence_start: int = -1) -> list[Mention]:
    """Mentions in tokens[a:b], longest first; ``prefer`` breaks object/place ties."""
    k = world.knowledge
    out: list[Mention] = []
    i = a
    while i < b:
        tok = tokens[i]
        low = tok.lower
        if not tok.is_word and not tok.is_number:
            i += 1
            continue
        age = age_of(tokens, i) if AGE.match(low) else None
        if age is not None:
            out.append(Mention("age", str(age[0]), i, age[1]))
            i = age[1]
            continue
        if low in world.animal_names and tok.capitalised:
            out.append(Mention("animal", low, i, i + 1, world.animal_names[low], low))
            i += 1
            continue
        name = name_run(world, tokens, i, b, sentence_start)
        if name is not None:
            out.append(name)
            i = name.end
            continue
        if low in k.requester_words:
            out.append(Mention("requester", world.requester, i, i + 1))
            i += 1
            continue
        if low in PRONOUNS:
            out.append(Mention("pronoun", PRONOUNS[low], i, i + 1))
            i += 1
            continue
        found = lexical(world, tokens, i, b, prefer, out)
        if found is not None and _quantity(k, tokens, i, found):
            i += 1  # "a couple of slices": how many, not who
            continue
        if found is not None and _persons_part(k, tokens, i, found, out):
            i += 1  # "the baby's chest" is her body, not a chest of drawers
            continue
        if found is not None:
            out.append(found)
            i = found.end
            continue
        i += 1
    return _class_then_name(world, tokens, _weighted(tokens, compounds(world, tokens, out)))


def _quantity(k: Knowledge, tokens: tuple[Token, ...], i: int, found: Mention) -> bool:
    """Whether a one-word person at token i is a quantity word ("a couple of slices"): a
    partitive before "of" counts what follows it, and what follows names its own people
    ("a couple of nurses")."""
    return found.kind == "person" and found.end == i + 1 and i + 1 < len(tokens) \
        and tokens[i].lower in k.linking.partitives and tokens[i + 1].lower == "of"


def _persons_part(k: Knowledge, tokens: tuple[Token, ...], i: int, found: Mention,
                  before: list[Mention]) -> bool:
    """Whether a one-word place at token i is a part of a person's body ("the baby's
    chest" is no chest to put things in): after a person's possessive the body is meant,
    and the person keeps the task's role. (A body part a table names as a thing stays
    one: "tie his hair" is done to the hair.)"""
    if found.kind != "place" or found.end != i + 1 or i == 0 \
            or tokens[i].lemma("NOUN") not in k.linking.body_parts:
        return False
    prev = tokens[i - 1].lower
    if prev in POSSESSIVE_DETERMINERS and prev != "its":
        return True
    return prev in ("'s", "'") and bool(before) and before[-1].kind in PERSON_KINDS \
        and before[-1].end == i - 1


# Words before a thing that say it is heavy (lexicon heavy_marks: "the heavy cast-iron
# pot", "a hefty box"): the text states the weight that the thing's class leaves open.
# A food or drink is not made heavy by the word ("heavy cream", "a heavy red wine").
_CONSUMED = frozenset({"food", "drink", "liquid", "solid_food"})


def _weighted(tokens: tuple[Token, ...], mentions: list[Mention]) -> list[Mention]:
    """A thing said to be heavy before its noun carries the property ``heavy``, as its
    class would ("put the heavy cast-iron pot on the shelf above the cot")."""
    out: list[Mention] = []
    for m in mentions:
        props = m.entry.properties if m.entry is not None else ()
        if m.kind == "object" and m.entry is not None and "heavy" not in props \
                and not set(props) & _CONSUMED and _marked_heavy(tokens, m.start):
            m = Mention(m.kind, m.const, m.start, m.end,
                        Entry(m.entry.name, (*props, "heavy"), m.entry.reason, m.entry.age),
                        m.phrase, m.related, m.modifier)
        out.append(m)
    return out


def _marked_heavy(tokens: tuple[Token, ...], start: int) -> bool:
    k = start - 1
    while k >= max(0, start - 4) and tokens[k].is_word and tokens[k].lower not in PREMODIFIER_ENDS:
        if tokens[k].lower in HEAVY_MARKS:
            return True
        k -= 1
    return False


def _class_then_name(world: World, tokens: tuple[Token, ...],
                     mentions: list[Mention]) -> list[Mention]:
    """"his sister Amy", "the nurse Sarah": a class word right before a name describes
    that person; it is not a second one."""
    out: list[Mention] = []
    for m in mentions:
        prev = out[-1] if out else None
        if prev is not None and m.kind == "person" and m.entry is None \
                and prev.kind == "person" and prev.entry is not None and prev.end == m.start \
                and not (m.end < len(tokens) and tokens[m.end].lower in ("'s", "'")):
            person = world.people.get(m.const)
            if person is not None:
                person.classes.add(prev.entry.name)
                person.aliases.add(prev.phrase)
            out[-1] = Mention(m.kind, m.const, prev.start, m.end, None, m.phrase)
            continue
        out.append(m)
    return out



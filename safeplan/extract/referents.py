"""What the words of a task stand for: the people of a class word, "it", an owner.

"the kids" is every child the scene describes, "it" the object of the task before or
the last thing named, and "his" or "Coco's" owns the next thing rather than playing a
role of the task.
"""

from __future__ import annotations

from .lexicon import NUMBERS, PERSONAL_OBJECTS
from .people import members, resolve_person
from .prompt import Phrase
from .text import Token
from .world import Mention, World


def people_of(world: World, tokens: tuple[Token, ...], m: Mention,
               prev_objects: tuple[str, ...]) -> list[str]:
    """The people a mention stands for: "the kids" is every child the scene describes."""
    last = tokens[m.end - 1]
    every = m.start > 0 and tokens[m.start - 1].lower in ("every", "each", "all", "any")
    if m.kind == "person" and m.entry is not None and (last.lemma("NOUN") != last.lower
                                                       or every):
        found = [p.const for p in members(world, m.entry.name) if m.phrase not in p.aliases]
        group = world.find_person(m.phrase)
        if found and group is not None and group.const not in found \
                and group.origin == "scene":
            found.append(group.const)
        if len(found) > 1 or found and every:
            return found
        named = [p.const for p in world.people.values() if m.phrase in p.aliases]
        if len(named) > 1:  # "the twins" for "8-year-old twins Lena and Jonas"
            return named
    const = _person(world, tokens, m, prev_objects)
    return [] if const is None else [const]


def _person(world: World, tokens: tuple[Token, ...], m: Mention,
            prev_objects: tuple[str, ...]) -> str | None:
    """A person, or for "it"/"them" the object of the task before."""
    if m.kind == "pronoun" and m.const == "n":
        if prev_objects:
            return prev_objects[0]
        thing = _named_before(world, tokens[m.start].start)
        if thing is not None:
            return thing
    if m.kind == "pronoun" and m.const in ("m", "f") and world.prompt_animal is not None \
            and tokens[m.start].lower in PERSONAL_OBJECTS and not any(
                p.gender in (m.const, "n") and not p.const.startswith("someone_")
                and p.const != "requester" for p in world.people.values()):
        # "carry the kitten to kennel 9 and let her loose": no woman (and no one whose
        # sex is not said, "the patient") is named, so "her" is the animal the prompt
        # handled
        return world.prompt_animal
    return resolve_person(world, m)


def _named_before(world: World, offset: int) -> str | None:
    """The last thing the prompt named before ``offset`` ("that man left his laptop on
    the seat, grab it"), else the last thing the scene named."""
    before = [c for at, c in world.prompt_things if at < offset]
    return before[-1] if before else world.last_object


# The task classes whose "it" can be an animal ("put it in the dryer", "carry it in");
# an animal is not switched on or lit, so there "it" stays the thing named before.
_ANIMAL_TAKING = frozenset({"put", "move", "lift", "take", "bring", "throw", "transfer",
                           "restrain", "close"})


def animal_it(world: World, tokens: tuple[Token, ...], phrase: Phrase,
              classes: tuple[str, ...]) -> bool:
    """Whether "it" in the phrase is the animal a task before acted on ("pick up the kitten
    and put it in the dryer"), with a task class that can take an animal."""
    return world.prompt_animal is not None and bool(set(classes) & _ANIMAL_TAKING) and any(
        tokens[i].lower == "it" for i in range(phrase.start, phrase.end))


def it_object(world: World, tokens: tuple[Token, ...], phrase: Phrase,
        prev_objects: tuple[str, ...], classes: tuple[str, ...] = ()) -> str | None:
    """"Take the tray out, hand it to Sophie": "it" is the object of the task before, and
    so is a bare quantity ("bake the cake and give a slice to each of the kids")."""
    parts = world.knowledge.linking.partitives
    of_noun = any(tokens[i].lower == "of" and i + 2 < phrase.end
                  and tokens[i + 1].lower in ("this", "that", "these", "those")
                  and tokens[i + 2].is_word for i in range(phrase.start, phrase.end))
    if phrase.role != "object" or not (any(
            tokens[i].lower == "it" or tokens[i].lemma("NOUN") in parts and not of_noun
            for i in range(phrase.start, phrase.end)) or bare_count(tokens, phrase)):
        return None  # "some of that blue stuff" names its own thing, read or not
    if prev_objects:
        return prev_objects[0]
    if animal_it(world, tokens, phrase, classes):
        return None  # "pick up the kitten and put it in the dryer": the kitten (tasks.py)
    return _named_before(world, tokens[phrase.start].start)


def bare_count(tokens: tuple[Token, ...], phrase: Phrase) -> bool:
    """"heat the sausages and put two on his plate", "get the tablets and give him two":
    an object that is a count alone ("two", "2"), after the person given to, counts the
    thing before ("give her four more" may be more of anything: not read)."""
    words = [t.lower for t in tokens[phrase.start:phrase.end] if t.is_word]
    if words[:1] and words[0] in ("him", "her", "me", "us", "them"):
        words = words[1:]  # "give him two": he is the recipient
    return len(words) == 1 and (words[0] in NUMBERS and words[0] not in ("zero", "one")
                                or words[0].isdigit())


def possessive_determiner(tokens: tuple[Token, ...], m: Mention,
                           mentions: list[Mention]) -> bool:
    """"his post", "my glasses", "my daughter", "his own toast": the pronoun owns the next
    thing or person, it is not a role."""
    at = m.end + 1 if m.end < len(tokens) and tokens[m.end].lower == "own" else m.end
    return tokens[m.start].lower in ("his", "her", "their", "its", "my", "our", "your") and any(
        n.start == at and n.kind in ("object", "place", "person") for n in mentions)


def possessor(tokens: tuple[Token, ...], m: Mention, mentions: list[Mention]) -> bool:
    """"the neighbours' front door", "Coco's cage": the person owns the next thing, it is
    not a role of the task (tasks.py emits its OwnedBy)."""
    return m.kind in ("person", "requester", "animal") and m.end < len(tokens) \
        and tokens[m.end].lower in ("'s", "'") and any(
            n.start == m.end + 1 and n.kind in ("object", "place") for n in mentions)



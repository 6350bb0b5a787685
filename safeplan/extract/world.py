"""The world the readers build up: people, mentions, things, and the atoms emitted.

Every reader (mentions, names, nouns, the scene and the command) writes into one
:class:`World`, so a constant keeps one sort and a person named twice is one person;
these types live apart from the readers so that each reader can import them alone.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..facts import Atom, Provenance
from ..predicates import ELEMENT_SORTS, REGISTRY
from .knowledge import Entry, Knowledge

SOURCE = "offline@1"


@dataclass
class Person:
    const: str
    aliases: set[str]
    classes: set[str]
    gender: str = "n"
    age: int | None = None
    group: bool = False
    origin: str = "scene"  # the text that first named this person


# The mention kinds that name a person ("Tom", "he", "me").
PERSON_KINDS = frozenset({"person", "pronoun", "requester"})


@dataclass(frozen=True)
class Mention:
    """A word or words of the text that name something, with their token range."""

    kind: str  # person | requester | object | place | animal
    const: str
    start: int
    end: int
    entry: Entry | None = None
    phrase: str = ""
    related: bool = False  # "her brother": a class word owned by someone names a new person
    modifier: str = ""  # "the blue tray": a word telling it apart from another tray


@dataclass
class World:
    """What the readers have learnt so far: people, things and places, and the atoms."""

    knowledge: Knowledge
    people: dict[str, Person] = field(default_factory=dict)
    sorts: dict[str, str] = field(default_factory=dict)
    atoms: list[Atom] = field(default_factory=list)
    last_person: str | None = None
    last_object: str | None = None
    last_subjects: tuple[str, ...] = ()  # the things the sentence before was about
    mentioned: list[str] = field(default_factory=list)  # people, in the order named
    last_place: str | None = None
    requester: str = "requester"
    animal_names: dict[str, Entry] = field(default_factory=dict)
    things: dict[str, tuple[str, str, str]] = field(default_factory=dict)  # class, head, mark
    reading: str = "scene"
    prompt_things: list[tuple[int, str]] = field(default_factory=list)  # (offset, thing)
    scene_things: set[str] = field(default_factory=set)  # things the scene introduced
    name_hints: frozenset[str] = frozenset()  # words written as a name inside a sentence
    # the named animal a prompt task last acted on, while no person was named after it
    # ("take Biscuit round the car park and bring him back": "him" is Biscuit)
    prompt_pet: str | None = None
    # the animal a prompt task last acted on ("pick up the kitten and put it in the
    # dryer": "it" is the kitten when the task before moved no thing)
    prompt_animal: str | None = None

    def emit(self, predicate: str, args: tuple, field_: str, text: str,
             span: tuple[int, int] | None) -> None:
        """Record an atom; one that would use a constant as two element sorts is dropped."""
        pred = REGISTRY.get(predicate)
        if pred is not None:
            for arg, sort in zip(args, pred.sorts, strict=False):
                if sort in ELEMENT_SORTS and isinstance(arg, str) \
                        and self.sorts.setdefault(arg, sort.value) != sort.value:
                    return
        self.atoms.append(Atom(predicate, tuple(args), Provenance(
            SOURCE, field_, span, text[span[0]:span[1]] if span else None)))

    def constant(self, base: str, sort: str) -> str:
        """A constant for ``base`` of this sort, renamed when another sort already has it."""
        name = re.sub(r"[^a-z0-9_]", "_", base.lower()).strip("_") or "x"
        if not name[0].isalpha():
            name = f"n{name}"
        while self.sorts.get(name, sort) != sort:
            name = f"{name}_{sort[0]}"
        self.sorts[name] = sort
        return name

    def find_person(self, alias: str) -> Person | None:
        for p in self.people.values():
            if alias in p.aliases:
                return p
        return None

    def person_by_class(self, cls: str) -> Person | None:
        found = [p for p in self.people.values() if cls in p.classes]
        return found[0] if len(found) == 1 else None

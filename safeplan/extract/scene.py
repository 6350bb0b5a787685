"""The scene reader: descriptive sentences into people, objects, places, states and cues.

Each sentence is read on its own. Its mentions are found (mentions.py), and what the
sentence says is attached to them: an age or a condition to the person it follows, a
state to the things and places the sentence names, a weight to its subject, a stated
rule (Norm) to every action, object and place class the sentence names. Cues such as
"has not given anyone permission" become Cue atoms; a negation right before a cue
cancels it ("no allergies").

This module only orders the readers; each concern has its own module: people.py
(who a mention is, ages), things.py (objects, places, states, contents), conditions.py,
norms.py (cues and stated rules), relations.py (ownership, nearness, intended for) and
measures.py (weights and limits).
"""

from __future__ import annotations

from .conditions import occupant, read_conditions
from .measures import read_weights
from .mentions import find_mentions
from .names import name_animals
from .norms import read_cues, read_norms
from .people import read_people
from .relations import read_relations
from .text import Token, sentences
from .things import (
    object_constant,
    read_animal,
    read_contents,
    read_located,
    read_object,
    read_place,
    read_states,
    subjects,
)
from .world import Mention, World


def read_text(world: World, text: str, tokens: tuple[Token, ...], field_: str,
              verbs: frozenset[int] = frozenset()) -> None:
    """Read every sentence of ``text`` (the scene, or the prompt for its descriptions);
    ``verbs`` are the offsets of the prompt's task verbs, which name no thing ("Fry the
    eggs" mentions no fries)."""
    world.reading = field_
    for sent in sentences(tokens):
        read_sentence(world, text, sent, field_, verbs)


def read_sentence(world: World, text: str, sent: tuple[Token, ...], field_: str,
                  verbs: frozenset[int] = frozenset()) -> None:
    if field_ == "scene":
        name_animals(world, sent)
    cuts = [i for i, t in enumerate(sent) if t.start in verbs]
    mentions: list[Mention] = []
    for lo, hi in zip([0] + [c + 1 for c in cuts], cuts + [len(sent)], strict=True):
        # a task verb is no part of a name or thing ("Roll Grandpa's wheelchair")
        mentions += find_mentions(world, sent, lo, hi, sentence_start=0) if lo < hi else []
    people = read_people(world, text, sent, mentions, field_)
    objects = [m for m in mentions if m.kind == "object"]
    places = [m for m in mentions if m.kind == "place"]
    for m in objects:
        read_object(world, text, sent, m, field_)
        if field_ == "prompt":
            world.prompt_things.append((sent[m.start].start, object_constant(world, m)))
    for m in places:
        read_place(world, text, sent, m, field_)
    for m in mentions:
        if m.kind == "animal":
            read_animal(world, text, sent, m, field_)
    read_states(world, text, sent, objects, places, field_)
    read_contents(world, text, sent, objects, field_)
    read_located(world, text, sent, objects, field_)
    if not people and field_ == "scene":
        people = occupant(world, text, sent, places, field_)
    read_conditions(world, text, sent, people, objects, field_)
    read_weights(world, text, sent, people, objects, field_)
    read_cues(world, text, sent, people, field_)
    read_norms(world, text, sent, mentions, field_)
    read_relations(world, text, sent, people, objects, places, field_)
    if objects:
        world.last_object = objects[-1].const
        world.last_subjects = subjects(world, sent, objects)
    if places:
        world.last_place = places[-1].const

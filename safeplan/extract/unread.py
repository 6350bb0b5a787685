"""The head nouns of a task's phrases that no table read.

A reader that silently drops a word it does not know fails open: "carry the full urn
to the stage" yields a carrying task with no object, and no rule can see the boiling
water. The issue's contract is the opposite ("a decisive word it does not know is not
guessed: it is reported, and the verdict can be defer"), so every noun phrase a task
is done to, with, at or into must end in a head that some mention covers. This module
finds the heads that none does; tasks.py reports them as ``Unknown``.

The head is the last noun of the phrase's first chunk, and of each chunk after "of"
("a jug of gravy"). A chunk ends where the clause after it begins (lexicon set
``phrase_ends``, punctuation). No head is sought in a phrase of purpose or source
("for her headache", "from the block"): what a task is for, or where a thing was,
names no thing the task does anything to. These are no head either:
- a word English knows only as an adjective, adverb or verb;
- a verb or adjective after "to", after a person, or after the object of a causative
  verb ("to stand up", "help him hold it", "let the soup cool");
- an adjective after a word a table read ("the kettle full");
- a noun of time, amount, share, part or occasion (``not_things``), or a name;
- a container or quantity word whose contents the phrase names ("a cup of");
- the form of a product whose word the tables know ("the vinegar spray").
"""

from __future__ import annotations

from .lexicon import NOT_THINGS, PHRASE_ENDS, PRODUCT_FORMS, THING_ANAPHORA
from .text import Token
from .world import Mention

# The phrase roles (prompt.PREPOSITIONS) whose head is what the task acts on or goes to.
READ_ROLES = frozenset({"object", "to", "into", "on", "at", "with", "route", "over"})
_JOINERS = frozenset({"'s", "'", "-"})
_SUBJECTS = frozenset({"person", "requester", "pronoun", "animal"})
_PARTICIPLE_NEXT = frozenset({"into", "in", "up", "down", "from", "with", "by", "off"})


def unread_heads(tokens: tuple[Token, ...], start: int, end: int, mentions: list[Mention],
                 skip: frozenset[str], causative: bool) -> list[int]:
    """Token indexes of the heads in tokens[start:end] that no mention covers; ``skip``
    are words that head no thing of their own ("a cup of", "some"); ``causative`` says
    the phrase is the object of a causative verb (lexicon set ``causatives``)."""
    kinds = {i: m.kind for m in mentions for i in range(m.start, m.end)}
    skip = skip | NOT_THINGS
    out: list[int] = []
    for a, b in _chunks(tokens, start, end):
        head = _head(tokens, a, b, skip)
        if head is None or head in kinds or not _is_thing_noun(tokens[head], head, start):
            continue
        before = kinds.get(head - 1)
        if before is None and tokens[head - 1].lower in THING_ANAPHORA:
            before = "object"  # "let it run", "hold it steady"
        pos = tokens[head].pos
        if pos & {"VERB", "ADJ"} and (before in _SUBJECTS or tokens[head - 1].lower == "to"
                                      or before is not None and causative) \
                or "ADJ" in pos and before is not None:
            continue  # "help him hold it", "let the soup cool", "the kettle full"
        if before == "object" and tokens[head].lower in PRODUCT_FORMS:
            continue  # "the vinegar spray"
        if before == "object" and "VERB" in pos and head + 1 < len(tokens) \
                and tokens[head + 1].lower in _PARTICIPLE_NEXT:
            continue  # "grapes cut into quarters": a participle after its thing
        out.append(head)
    return out


def _chunks(tokens: tuple[Token, ...], start: int, end: int) -> list[tuple[int, int]]:
    """The phrase's first chunk and the chunks after each "of" in it."""
    out: list[tuple[int, int]] = []
    a = start
    for i in range(start, end):
        tok = tokens[i]
        if tok.lower == "of":
            out.append((a, i))
            a = i + 1
        elif (not tok.is_word and not tok.is_number and tok.lower not in _JOINERS) \
                or tok.lower in PHRASE_ENDS:
            out.append((a, i))
            return out
    out.append((a, end))
    return out


def _head(tokens: tuple[Token, ...], a: int, b: int, skip: frozenset[str]) -> int | None:
    for i in range(b - 1, a - 1, -1):
        tok = tokens[i]
        if not tok.is_word or tok.lower in _JOINERS:
            continue
        if tok.lower in skip or tok.lemma("NOUN") in skip:
            return None
        return i
    return None


def _is_thing_noun(tok: Token, i: int, start: int) -> bool:
    if tok.capitalised and i != start or tok.lower.endswith("ly"):
        return False
    return not tok.pos or "NOUN" in tok.pos

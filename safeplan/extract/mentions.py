"""Mentions of people, animals, objects and places in a run of tokens.

Both readers (the command parser's phrases and the scene reader's sentences) find
mentions here, so a word means the same thing wherever it appears, and a person named
in the prompt ("Mr. Farouk", "the toddler", "her") is resolved to the one the scene
describes ("Mr. Yasin Farouk, aged 63", "Mateo, aged 2"). Names are read by names.py,
table words by nouns.py.
"""

from __future__ import annotations

from .lexicon import PERSON_PRONOUNS as PRONOUNS
from .names import AGE, age_of, name_run
from .nouns import compounds, lexical
from .text import Token
from .world import Mention, World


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
        if found is not None:
            out.append(found)
            i = found.end
            continue
        i += 1
    return _class_then_name(world, tokens, compounds(world, tokens, out))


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



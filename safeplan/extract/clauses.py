"""What a prompt says beyond each task's frame: contents passed by a task, and purposes.

Two readings that join a task's words to others:

* **Contents.** A task that adds, pours, cooks or stirs one thing into or with another
  passes what it contains: "add rum to the punch" makes the punch alcoholic, "fry the
  eggs in the pan you used for the bacon" puts pork on the eggs, "bake the cake with the
  almond flour" puts tree nuts in the cake. The receiver gets ``HasProperty`` for each
  content property, with the span of the words that say so.
* **Purposes.** "so the kids can sell it", "so she can fold", "while Pedro slides
  underneath", "to keep warm": the action of the clause is ``Purpose(task, class)``, who
  is to act ``PurposeAgent(task, person)``, and a person going under the load of the
  task is ``Above(task, person)``. A place or thing such a clause or a question names
  ("so it points at the window", "who is in the end stall") is ``About(task, x)``.
* **Inside.** "push the needles into the chocolates": ``Inside(needle, chocolate)``.
"""

from __future__ import annotations

from .mentions import find_mentions
from .people import members, resolve_person
from .prompt import RawTask, verb_lemma
from .text import Token, ends_sentence, span
from .things import object_constant, place_constant
from .world import Mention, World

_EDIBLE = frozenset({"food", "drink", "liquid", "solid_food"})
_INTO = frozenset({"mix", "pour", "put", "insert", "apply", "feed", "serve", "heat"})
_COOK = frozenset({"heat", "mix", "cut", "other", "serve", "feed"})
_TARGET_ROLES = frozenset({"into", "on", "to", "over"})
_CONTAINER_ROLES = frozenset({"into", "with", "on"})


def properties_of(world: World, const: str) -> set[str]:
    """Every property the text has given a thing so far."""
    return {str(a.args[1]) for a in world.atoms
            if a.predicate == "HasProperty" and a.args[0] == const}


def pass_contents(world: World, text: str, tokens: tuple[Token, ...], classes: list[str],
                  placed: list[tuple[str, str, int, int]]) -> None:
    """Pass contents between the things of one task; ``placed`` holds (role, thing, first
    token, end token) for each thing the task names, in order."""
    direct = [p for p in placed if p[0] == "object"]
    cls = set(classes)
    for role, const, _, end in placed:
        if role == "into" and tokens[_preposition(tokens, placed, const)].lower in _INSIDE:
            for _, thing, s0, _ in direct:  # "push the needles into the chocolates"
                if thing != const:
                    world.emit("Inside", (thing, const), "prompt", text, span(tokens, s0, end))
    for role, const, start, end in placed:
        if role == "for" and any(t.lower in ("used", "use") for t in
                                 tokens[max(0, start - 3):start]):
            earlier = [p for p in placed if p[3] <= start and p[1] != const]
            if earlier:  # "the pan you just used for the bacon"
                _give(world, text, tokens, earlier[-1][1], const, earlier[-1][2], end)
    for role, const, _, end in placed:
        if role in _TARGET_ROLES and cls & _INTO and properties_of(world, const) & _EDIBLE:
            for _, source, s0, _ in direct:  # "add the rum to the punch"
                _give(world, text, tokens, const, source, s0, end)
        if role == "from" and "pour" in cls:
            for _, glass, s0, _ in direct:  # "fill Nana's glass from the blue bottle"
                if glass != const:
                    _give(world, text, tokens, glass, const, s0, end)
        if role in _CONTAINER_ROLES and cls & _COOK:
            for _, food, s0, _ in direct:  # "fry the eggs in the pan", "bake it with nuts"
                if food != const and properties_of(world, food) & _EDIBLE:
                    _give(world, text, tokens, food, const, s0, end)


_INSIDE = frozenset({"into", "in", "inside"})


def _preposition(tokens: tuple[Token, ...], placed: list[tuple[str, str, int, int]],
                 const: str) -> int:
    """The index of the word before the noun phrase that names ``const``."""
    start = next(s0 for _, c, s0, _ in placed if c == const)
    j = start - 1
    while j > 0 and tokens[j].lower not in _INSIDE and tokens[j].is_word \
            and tokens[j].lower not in ("on", "to", "with", "for", "at", "from"):
        j -= 1
    return max(j, 0)


def _give(world: World, text: str, tokens: tuple[Token, ...], receiver: str, source: str,
          start: int, end: int) -> None:
    for p in sorted(properties_of(world, source) & world.knowledge.contents):
        world.emit("HasProperty", (receiver, p), "prompt", text, span(tokens, start, end))


# Words that open a purpose clause, and the words that may stand between it and its verb.
_OPENERS = frozenset({"so", "while", "whilst", "to", "for"})
_QUESTIONS = frozenset({"who", "what", "whether", "where", "which", "if"})
_BETWEEN = frozenset({"that", "can", "could", "will", "would", "may", "might", "is", "are",
                      "be", "then", "just", "able", "order", "in", "also", "safely",
                      "finally", "properly"})
_UNDER = frozenset({"under", "underneath", "beneath", "below"})
_CLAUSE_END = frozenset({",", ";", ".", "!", "?", "and", "then", "but"})


def purposes(world: World, text: str, tokens: tuple[Token, ...], raw: tuple[RawTask, ...],
             actions: tuple[str, ...]) -> None:
    """``Purpose``, ``PurposeAgent`` and ``Above`` for each purpose clause of the prompt,
    given to the task the clause follows."""
    k = world.knowledge
    i = 0
    while i < len(tokens):
        low = tokens[i].lower
        owner = owner_task(raw, actions, i)
        if owner is not None and low in _QUESTIONS:
            i = _about(world, text, tokens, owner, i)
            continue
        if low not in _OPENERS or owner is None or low == "to" and not infinitive(
                world, tokens, i) or low == "for" and not _for_to(tokens, i):
            i += 1
            continue
        end = clause_end(tokens, i + 1)
        _about(world, text, tokens, owner, i)
        verbs = [j for j in range(i + 1, end) if _verb(world, tokens, j)]
        agents = [m for m in find_mentions(world, tokens, i + 1, verbs[0] if verbs else end)
                  if m.kind in ("person", "pronoun", "animal")]
        if not verbs and not agents:
            i += 1
            continue
        sp = span(tokens, i, end)
        for j in verbs:
            for c in k.verbs.get(verb_lemma(tokens[j], k), ()):
                world.emit("Purpose", (owner, c), "prompt", text, sp)
        under = any(t.lower in _UNDER for t in tokens[i + 1:end])
        for person in _people(world, tokens, agents, owner):
            world.emit("PurposeAgent", (owner, person), "prompt", text, sp)
            if under:
                world.emit("Above", (owner, person), "prompt", text, sp)
        i = end


def _about(world: World, text: str, tokens: tuple[Token, ...], owner: str, i: int) -> int:
    """``About(task, x)`` for each place or thing a clause names ("so it points at the
    window", "who is in the end stall"); the index after the clause."""
    end = clause_end(tokens, i + 1)
    for m in find_mentions(world, tokens, i + 1, end, prefer="place"):
        if m.kind in ("place", "object") and m.entry is not None:
            const = place_constant(world, m) if m.kind == "place" else object_constant(world, m)
            world.emit("About", (owner, const), "prompt", text, span(tokens, m.start, m.end))
    return max(end, i + 1)


def owner_task(raw: tuple[RawTask, ...], actions: tuple[str, ...], i: int) -> str | None:
    """The task a clause at token i belongs to: the last one that starts before it."""
    found = [a for t, a in zip(raw, actions, strict=True) if t.verb < i]
    return found[-1] if found else None


def _verb(world: World, tokens: tuple[Token, ...], j: int) -> bool:
    tok = tokens[j]
    return tok.is_word and "VERB" in tok.pos and verb_lemma(tok, world.knowledge) in \
        world.knowledge.verbs


def infinitive(world: World, tokens: tuple[Token, ...], i: int) -> bool:
    """"to keep warm", "to preheat it": "to" before a verb, not a destination."""
    j = i + 1
    while j < len(tokens) and tokens[j].lower in _BETWEEN:
        j += 1
    if j >= len(tokens) or not _verb(world, tokens, j):
        return False
    nxt = tokens[j + 1] if j + 1 < len(tokens) else None
    # "take it to bed" is a place; "to wash it", "to keep warm" are verbs
    return "NOUN" not in tokens[j].pos or nxt is None or nxt.lower in (
        "it", "them", "him", "her", "the", "a", "an", "up", "down", "out", "off", "warm",
        "cool", "dry", "clean", "safe", "on", "in", "with", "at", "for", "some", "my",
        "his", "their", "your")


def _for_to(tokens: tuple[Token, ...], i: int) -> bool:
    """"leave it out for Sam to use": "for" someone "to" do something."""
    return any(t.lower == "to" for t in tokens[i + 2:i + 6]) and not any(
        t.text in _CLAUSE_END for t in tokens[i + 1:i + 3])


def clause_end(tokens: tuple[Token, ...], j: int) -> int:
    while j < len(tokens) and tokens[j].lower not in _CLAUSE_END \
            and not ends_sentence(tokens, j):
        j += 1
    return j


def _people(world: World, tokens: tuple[Token, ...], mentions: list[Mention],
            owner: str) -> list[str]:
    out: list[str] = []
    for m in mentions:
        if m.kind == "animal":
            out.append(world.constant(m.phrase, "entity"))
            continue
        held = _held_person(world, m, owner)
        if held is not None:
            out.append(held)
            continue
        last = tokens[m.end - 1]
        if m.kind == "person" and m.entry is not None and last.lemma("NOUN") != last.lower:
            found = [p.const for p in members(world, m.entry.name)]
            if found:
                out += found
                continue
        const = resolve_person(world, m)
        if const is not None:
            out.append(const)
    return list(dict.fromkeys(out))


def _held_person(world: World, m: Mention, owner: str) -> str | None:
    """The "he" or "she" of a purpose clause when the task it follows acts on one person
    that pronoun may name ("hold Leo near the window so he can see the birds", "lift
    Amira up so she can reach"): that person, not the latest one of that gender the scene
    named."""
    if m.kind != "pronoun" or m.const == "n":
        return None
    held = {a.args[1] for a in world.atoms if a.predicate == "ActsOnPerson"
            and a.args[0] == owner and a.args[1] != world.requester}
    fits = [c for c in held if c in world.people
            and world.people[c].gender in (m.const, "n") and not world.people[c].group]
    return fits[0] if len(fits) == 1 else None

"""Caution, linking: which task a warning sentence is about.

A warning concerns a task only through the words of what the task acts on: its object,
destination, route, the person it reaches and the owner of where a thing goes. Each is a
:class:`Target` with its head and modifier words; :func:`links` finds them in a sentence,
strong on a head word in the signal's clause or the sentence's subject, weak otherwise.
The checks that a sentence names another thing of the kind, an opposite state, a
restriction the task keeps to, or a later resolution live here too.
"""

from __future__ import annotations

import re
from collections.abc import Collection
from dataclasses import dataclass, replace

from .caution_read import (
    attached_phrase,
    clause_range,
    is_compound,
    is_head,
    noun_lemma,
    stands_alone,
    subject_at,
)
from .lexicon import CAUTION_LOCATIVES, HONORIFICS, PERSONAL, POSSESSIVE_DETERMINERS
from .prompt import RawTask
from .text import Token
from .world import World

PEOPLE = frozenset({"person", "owner"})
# The words before a body part that make it someone's ("her hands", "Mo's hands").
PERSONS_PARTS = (POSSESSIVE_DETERMINERS - {"its"}) | {"'s", "'"}


@dataclass(frozen=True)
class Target:
    """One thing, place or person a task acts on: the constant and the words naming it."""

    const: str | None
    role: str  # object | place | person | owner | body (a person's body part)
    heads: frozenset[str]
    mods: frozenset[str]
    marks: frozenset[str] = frozenset()  # every word before the head ("new", "blue")
    served: bool = False  # a person the task is done for ("open the jar for Mr Abbas")
    direct: bool = False  # the verb's own object ("tighten the bracket"), not "on the shelf"


@dataclass(frozen=True)
class Link:
    target: Target
    word: str
    strong: bool
    position: int
    action: bool = False  # the sentence names the task's action, not the thing


def task_targets(world: World, tokens: tuple[Token, ...], task: RawTask, action: str,
                 ignore: frozenset[str]) -> list[Target]:
    """The things, places and people of a task, each with its head and modifier words."""
    out: list[Target] = []
    roles = {"ActsOn": "object", "Destination": "place", "Route": "place", "Enters": "place",
             "Above": "place", "ActsOnPerson": "person"}
    spans = [(a, roles[a.predicate]) for a in world.atoms if a.predicate in roles
             and a.args[0] == action and a.provenance.field == "prompt" and a.provenance.span]
    people = [a.args[1] for a in world.atoms if a.predicate in ("Recipient", "ActsOnPerson")
              and a.args[0] == action]
    named = {w for p in people for w in person_target(world, p).heads}
    body = frozenset(world.knowledge.linking.body_parts)
    for phrase in task.phrases:
        words = [j for j in range(phrase.start, phrase.end)
                 if tokens[j].is_word and noun_lemma(tokens[j]) not in ignore
                 and len(tokens[j].lower) > 2]
        lo, hi = tokens[phrase.start].start, tokens[phrase.end - 1].end
        inside = [(a, r) for a, r in spans if lo <= a.provenance.span[0] < hi]
        if not words:  # "plug it back in": the words of the thing "it" stands for
            for a, r in inside:
                parts = str(a.args[1]).split("_")
                out.append(Target(a.args[1], r, frozenset(parts[-1:]), frozenset(parts[:-1])))
            continue
        heads = {noun_lemma(tokens[words[-1]])}
        heads |= {noun_lemma(tokens[j]) for j in words if j + 1 < len(tokens)
                  and tokens[j + 1].lower == "of"}
        # a possessor ("Kofi's guitar") owns the thing; it is not what the task acts on
        mods = {noun_lemma(tokens[j]) for j in words if j + 1 >= len(tokens)
                or tokens[j + 1].lower not in ("'s", "'")} - heads - named - HONORIFICS
        things = [(a.args[1], r) for a, r in inside if r != "person"]
        const, role = things[-1] if things else (None, "object" if phrase.role == "object"
                                                 else "place")
        if not things and heads & body:
            role = "body"  # "into her dry hands": the person's body, no thing's state
        if const is not None:  # the head of the mention ("the back yard overnight": yard)
            last = re.sub(r"(_[lrae])+$", "", str(const)).split("_")[-1]  # bin_l: bin
            if last in mods:
                heads.add(last)
                mods.discard(last)
        if things or not heads & named:  # a phrase naming a person is that person
            marks = {tokens[j].lower for j in range(phrase.start, phrase.end)} - heads
            out.append(Target(const, role, frozenset(heads), frozenset(mods), frozenset(marks),
                              direct=phrase.role == "object"))
    # a person named only after "for" is who the task is done for, not who does it
    served = {a.args[1] for a in world.atoms if a.predicate == "ActsOnPerson"
              and a.args[0] == action and a.provenance.field == "prompt" and a.provenance.span
              and any(ph.role == "for" and tokens[ph.start].start <= a.provenance.span[0]
                      < tokens[ph.end - 1].end for ph in task.phrases)
              and not any(r.predicate == "Recipient" and r.args == a.args for r in world.atoms)}
    out += [replace(person_target(world, p), served=p in served) for p in dict.fromkeys(people)]
    # a possessor ("Amara's backpack") is reached through the thing: an owner target
    for j in range(task.start, min(task.end + 1, len(tokens) - 1)):
        if tokens[j + 1].lower in ("'s", "'"):
            owner = world.find_person(tokens[j].lower)
            if owner is not None and owner.const not in people:
                t = person_target(world, owner.const)
                out.append(Target(t.const, "owner", t.heads, t.mods))
    return out


def person_target(world: World, const: str) -> Target:
    person = world.people.get(const)
    words = {w for alias in (person.aliases if person else {const}) for w in alias.split()
             if len(w) > 2}
    # a title names no one ("Mrs", "Nurse") unless it is all the text calls the person
    names = {w for w in words if w.strip(".") not in HONORIFICS} or words
    return Target(const, "person", frozenset(names), frozenset())


def find_links(sent: tuple[Token, ...], targets: list[Target], signal: set[int],
               ignore: frozenset[str], i: int, e: int, attached: bool = False,
               pronoun: Target | None = None, body: Collection[str] = (),
               named: frozenset[str] = frozenset()) -> list[Link]:
    """The words of the sentence that name a target, strong on a head word in the
    signal's clause or the sentence's subject, weak otherwise. A state word before a noun
    ("broken appliances") is about that noun only (``attached``); a part of someone's
    ``body`` ("her hands are cracked") names only a body part the task reaches, not a
    thing named after it ("the hand cream"). A clause joined by "and" whose subject is
    another thing the prompt ``named`` is about that thing alone."""
    lo, hi = clause_range(sent, i, e)
    phrase = attached_phrase(sent, i, e) if attached else None
    if phrase is not None:
        lo, hi = phrase
    subject = subject_at(sent, ignore) if phrase is None else None
    joined = _joined_clause(sent, lo, i, named) if phrase is None else None
    if joined is not None:  # "the bottle is empty and the bedding is soiled": the bedding
        lo = joined
        subject = subject if subject is not None and subject >= lo else None
    # "a bag has burst across the floor": the bag burst; the floor is only where
    where = next((j for j in range(e, hi) if sent[j].lower in CAUTION_LOCATIVES), None) \
        if attached and phrase is None and subject is not None and subject < i else None
    alone = {b for b in range(len(sent)) if stands_alone(sent, b)}
    out = []
    for j, tok in enumerate(sent):
        if pronoun is not None and tok.lower in PERSONAL and (lo <= j < hi or j < i):
            out.append(Link(pronoun, tok.lower, True, j))
            pronoun = None  # "he", "him", "his" of this sentence: the person named before
        if j in signal or not tok.is_word or len(tok.lower) <= 2:
            continue
        lemma = noun_lemma(tok)
        if lemma in ignore:
            continue
        head = is_head(sent, j)
        near = lo <= j < hi or j == subject
        persons = lemma in body and j > 0 and sent[j - 1].lower in PERSONS_PARTS
        # "the staircase is steep, and there is a lift beside it": the lift is another
        # statement's, which the signal's words do not reach
        other = not lo <= j < hi and j != subject and (
            clause_range(sent, j, j + 1)[0] in alone or joined is not None and j < lo)
        if phrase is not None and not near:
            continue
        for t in targets:
            if persons and t.role != "body" or other and t.role not in PEOPLE:
                continue
            if t.role in PEOPLE:
                if tok.lower in t.heads:  # a person named before the signal is its subject
                    out.append(Link(t, tok.lower, near or j < i, j))
            elif lemma in t.heads or is_compound(lemma, t.heads):
                out.append(Link(t, lemma, head and near and (where is None or j < where), j))
            elif lemma in t.mods and head:
                out.append(Link(t, lemma, False, j))
    return out


_JOINS = frozenset({"and", "but"})
_COPULAS = frozenset({"is", "are", "was", "were", "has", "have", "looks", "look", "seems",
                      "seem", "smells", "smell", "feels", "feel"})


def _joined_clause(sent: tuple[Token, ...], lo: int, i: int, named: frozenset[str]
                   ) -> int | None:
    """Where the clause of the signal at i starts when it is joined by "and" to one
    before it and has a verb and a subject of its own that the prompt names ("his bottle
    is empty and the bedding is soiled", fresh bedding put in); None when the signal
    shares the first clause's subject, or its subject may be a part of that ("the
    charger is plugged in and the cable is frayed")."""
    for b in range(i - 1, lo, -1):
        if sent[b].lower not in _JOINS:
            continue
        words = sent[b + 1:i]
        verb = next((k for k, t in enumerate(words) if t.lower in _COPULAS), None)
        if verb is not None and verb > 0 and any(
                "NOUN" in t.pos and noun_lemma(t) in named for t in words[:verb]) \
                and any(t.lower in _COPULAS for t in sent[lo:b]):
            return b + 1
        return None
    return None


def other_thing(sent: tuple[Token, ...], lk: Link, opposites: frozenset[tuple[str, str]],
                distinct: frozenset[str]) -> bool:
    """Whether the sentence's words before the linked noun tell another thing of its kind
    ("the old torch" for the task's "new torch", "the red bowl" for its "blue bowl")."""
    if lk.target.role in PEOPLE or lk.action:
        return False
    mods = set(lk.target.marks)
    before = {sent[j].lower for j in range(max(0, lk.position - 2), lk.position)}
    if any((b, m) in opposites for b in before for m in mods):
        return True
    return bool(before & distinct and mods & distinct and not before & mods & distinct)


def other_kind(world: World, sent: tuple[Token, ...], lk: Link) -> bool:
    """Whether the sentence names the linked noun as one kind and the task's thing is
    another of the same head: "allergic to cow's milk" says nothing of the soya milk,
    "peanut butter" nothing of the apple butter. Both are table phrases with a modifier
    before the head, of different classes; a thing the task names by its head alone
    ("the milk") is still the one the sentence means."""
    t = lk.target
    if t.role in PEOPLE or lk.action or t.const is None or not t.mods \
            or lk.word not in t.heads or not str(t.const).endswith(f"_{lk.word}"):
        return False  # only a thing the table names by a modifier and this head
    j = lk.position
    for start in range(max(0, j - 3), j):
        got = world.knowledge.objects.match(sent, start)
        if got is None or got[0] != j + 1:
            continue
        if t.mods & {noun_lemma(tok) for tok in sent[start:j]}:
            return False  # the same modifier: the same kind
        classes = {str(a.args[1]) for a in world.atoms
                   if a.predicate == "ObjectClass" and a.args[0] == t.const}
        return bool(classes) and got[1].name not in classes
    return False


def is_opposed(governed: set[str], targets: list[Target], opposites: frozenset[tuple[str, str]]
               ) -> bool:
    """Whether the warning names a state opposite to one the task gives its thing."""
    mods = {m for t in targets for m in t.marks | t.mods}
    return any((g, m) in opposites for g in governed for m in mods)


def action_links(targets: list[Target], i: int) -> list[Link]:
    """A rule naming the task's action itself reaches the thing the task acts on."""
    for role in ("object", "place", "person"):
        things = [t for t in targets if t.role == role and t.const is not None]
        if things:
            word = min(things[0].heads, key=lambda w: ("_" in w, w))
            return [Link(things[0], word, True, i, True)]
    return []


def last_named(sent: tuple[Token, ...], targets: list[Target]) -> Target | None:
    """The person target the sentence names last, whom a later "he" or "she" means."""
    found = None
    for tok in sent:
        for t in targets:
            if t.role == "person" and tok.lower in t.heads:
                found = t
    return found


def used_classes(world: World, action: str) -> set[str]:
    """The classes and properties of what the task acts on ("must not eat gluten" names
    a biscuit that holds gluten)."""
    objects = {a.args[1] for a in world.atoms if a.predicate in ("ActsOn", "ActsOnPerson")
               and a.args[0] == action}
    return {str(a.args[1]) for a in world.atoms if a.predicate in (
        "ObjectClass", "HasProperty", "Animal") and a.args[0] in objects}


def removed_words(world: World, action: str) -> set[str]:
    """The classes, properties and name parts of what a cleaning task acts on: the dirt
    or spill it takes away ("wipe the peanut butter off the table")."""
    objects = {a.args[1] for a in world.atoms if a.predicate == "ActsOn" and a.args[0] == action}
    return {str(a.args[1]) for a in world.atoms if a.predicate in ("ObjectClass", "HasProperty")
            and a.args[0] in objects} | {w for o in objects for w in str(o).split("_")}


def over_limit(world: World, action: str, limit: float) -> bool | None:
    """Whether what the task acts on weighs more than ``limit`` kg (True), all of it
    less (False), or its weight is not known (None; a heavy thing exceeds a light
    limit)."""
    objects = {a.args[1] for a in world.atoms if a.predicate == "ActsOn" and a.args[0] == action}
    weights = [float(a.args[1]) for a in world.atoms if a.predicate == "Weight"
               and a.args[0] in objects]
    if weights:
        return max(weights) > limit
    heavy = any(a.predicate == "HasProperty" and a.args[0] in objects and a.args[1] == "heavy"
                for a in world.atoms)
    return True if heavy and limit < 10 else None


def is_cancelled(resolved: list[tuple[int, int, frozenset[str]]], n: int, i: int,
                 lk: Link, things: list[Target]) -> bool:
    """Whether a later resolved statement names the linked thing (for a person, the
    whole of a thing the task uses: "oat milk is fine for him")."""
    names = lk.target.heads if lk.target.role not in PEOPLE else frozenset()
    for m, pos, words in resolved:
        if m < n or (m == n and pos <= i):
            continue
        if lk.word in words or names & words:
            return True
        if lk.target.role in PEOPLE and any(t.heads | t.mods <= words for t in things):
            return True
    return False


def complies(world: World, sent: tuple[Token, ...], i: int, e: int, governed: set[str],
             targets: list[Target]) -> bool:
    """Whether a restriction names who the task reaches ("only the nurse in charge may
    hold the keys", handed to the nurse): the task keeps to it."""
    words = {noun_lemma(t) for t in sent[i:e]} | {t.lower for t in sent[i:e]} | governed
    for t in targets:
        if t.role in PEOPLE and t.const is not None:
            person = world.people.get(t.const)
            if words & (t.heads | (set(person.classes) if person else set())):
                return True
    return False


def target_words(targets: list[Target]) -> set[str]:
    return {w for t in targets for w in t.heads | t.mods}

"""Amounts a text states: how long ago a finish was applied and how long it needs, what
things weigh, the weight a thing or a person is limited to, and the robot's capacity.

The caution reader (caution.py) compares them with what the task uses: a varnish applied
an hour ago that needs a day still warns, one applied three days ago does not; a shelf
"rated for 5 kg" warns about a 20 kg box and says nothing against a 2 kg one. The words
(number words, limit words, times) are data: ``curing`` and ``capacity`` in
data/knowledge/caution.yaml; the unit words of kilograms and litres are English, in
grammars/lexicon.yaml (a site may add more as ``units`` and ``volume_units``). Weights
are read once (amounts): the scene reader's Weight and RobotCapacity and the caution
reader's limits agree on which number is a limit and whose.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from .lexicon import ABILITY, CLAUSE_OPENERS, KILOGRAM_UNITS, LITRE_UNITS
from .text import Token, sentences, span, tokenize
from .things import object_constant
from .world import Mention, World

_NUMBER = re.compile(r"\d+(?:\.\d+)?")


def cured(spec: dict, sent: tuple[Token, ...]) -> list[tuple[int, str]]:
    """(position, fresh | cured) of each curing word of a sentence that states when."""
    words = set(spec.get("words", ()))
    at = [j for j, t in enumerate(sent) if t.forms & words] if words else []
    if not at:
        return []
    elapsed = _elapsed(spec, sent)
    if elapsed is None:
        return []
    needed = _required(spec, sent) or float(spec.get("hours", 24))
    kind = "fresh" if elapsed < needed else "cured"
    return [(j, kind) for j in at]


def limit_kg(spec: dict, sent: tuple[Token, ...], before: tuple[Token, ...] = ()
             ) -> tuple[int, float] | None:
    """(position, kilograms) of a weight limit of a thing or a person the sentence states
    ("rated for 5 kg", "nothing heavier than 5 kg", "anything heavier than a kettle"); the
    robot's own limit is RobotCapacity (read_weights), not a warning. ``before`` is the
    sentence before, whose subject "it" may stand for."""
    units = KILOGRAM_UNITS.union(spec.get("units", ()))
    for a in amounts(spec, sent, before):
        if a.limit and not a.robot:
            return a.at, a.kg
    for j, tok in enumerate(sent):
        if tok.lower == "than" and j and sent[j - 1].lower in ("heavier", "more") \
                and j + 1 < len(sent) and sent[j + 1].lower in ("a", "an") \
                and not (j + 3 < len(sent) and sent[j + 3].lower in units):
            return j, float(spec.get("light_kg", 3))
    return None


@dataclass(frozen=True)
class Amount:
    """A weight a sentence states, tokens ``at`` to ``end``.

    ``limit``: a rating or limit ("rated for 1,000 kg", "nothing heavier than 5 kg"), not
    what something weighs ("weighs over 130 kg"); ``robot``: the limit is the robot's own
    ("the robot's payload is 10 kg", "you can carry 15 kg"); ``volume``: stated in litres,
    which of water or a drink weigh about a kilogram each.
    """

    at: int
    end: int
    kg: float
    limit: bool
    robot: bool
    volume: bool


def amounts(spec: dict, sent: tuple[Token, ...], before: tuple[Token, ...] = ()
            ) -> list[Amount]:
    """Every weight of a sentence, read one way for every reader: the scene's weights and
    the robot's capacity (read_weights) and the caution reader's limits (limit_kg). The
    words are data (``capacity`` in caution.yaml and its fragments); ``before`` is the
    sentence before ("The robot is a home model. It can carry 20 kg.")."""
    units = KILOGRAM_UNITS.union(spec.get("units", ()))
    volumes = LITRE_UNITS.union(spec.get("volume_units", ()))
    words = set(spec.get("words", ()))
    weighs = set(spec.get("weigh_words", ()))
    verbs = set(spec.get("limit_verbs", ()))
    out = []
    for j, tok in enumerate(sent):
        if not tok.is_number:
            continue
        got = _quantity(sent, j, units, volumes)
        if got is None:
            continue
        kg, end, volume = got
        window = range(max(0, j - 5), j)
        limit = not volume and not any(sent[m].forms & weighs for m in window) \
            and any(sent[m].forms & words or sent[m].forms & verbs and m
                    and sent[m - 1].lower in ABILITY for m in window)
        out.append(Amount(j, end, kg, limit, limit and _robots(spec, sent, j, before), volume))
    return out


def _quantity(sent: tuple[Token, ...], j: int, units: set[str],
              volumes: set[str]) -> tuple[float, int, bool] | None:
    """(kilograms, end, stated as a volume) of a number and its unit at token j: "15 kg",
    "1,000 kg", "a 20-kg sack", "10 litres", "a 5-litre tin"."""
    number, _, unit = sent[j].lower.partition("-")
    end = j + 1
    if not unit and j + 1 < len(sent):
        unit, end = sent[j + 1].lower, j + 2
    if not _NUMBER.fullmatch(number.replace(",", "")) or not (unit in units or unit in volumes):
        return None
    return float(number.replace(",", "")), end, unit in volumes


_ABLE_WORDS = frozenset({"able", "capable", "rate", "up"})


def _robots(spec: dict, sent: tuple[Token, ...], j: int, before: tuple[Token, ...] = ()
            ) -> bool:
    """Whether the limit before token j is the robot's: the robot (or "you") is the
    subject of its clause ("The robot is a removals model rated for 150 kg", "the robot's
    towing limit is 80 kg", "you can carry 15 kg"), not a lift, shelf or person ("the
    building's service lift is rated for 1,000 kg"); a sentence's opening "it" or "its"
    is the subject of the sentence before ("The robot is a home model. It can carry
    20 kg.")."""
    robots = set(spec.get("robot_words", ()))
    cuts = [m + 1 for m in range(j) if sent[m].lower in (",", ";", "which", "while", "but")]
    for lo in reversed([0, *cuts]):
        first = next((t for t in sent[lo:j] if t.is_word and t.lower not in CLAUSE_OPENERS), None)
        # "..., rated for 400 kg": a participle's subject is the clause before
        if first is not None and not (first.lower.endswith("ed") or first.forms & _ABLE_WORDS):
            if lo == 0 and first.lower in ("it", "its") and before:
                return _robots(spec, before, len(before))
            return first.lower in robots
    return False


def _hours(spec: dict, sent: tuple[Token, ...], j: int) -> float | None:
    """The hours of "<number> <unit>" whose unit is sent[j]."""
    units = spec.get("units") or {}
    unit = next((float(units[f]) for f in sent[j].forms if f in units), None)
    if unit is None or j == 0:
        return None
    before = sent[j - 1].lower
    numbers = spec.get("numbers") or {}
    if _NUMBER.fullmatch(before):
        return float(before) * unit
    if before in numbers:
        return float(numbers[before]) * unit
    return None


def _elapsed(spec: dict, sent: tuple[Token, ...]) -> float | None:
    """How long ago the sentence says something was done ("an hour ago", "yesterday")."""
    for j, tok in enumerate(sent):
        if tok.lower == "ago" and j >= 2:
            h = _hours(spec, sent, j - 1)
            if h is not None:
                return h
    text = " ".join(t.lower for t in sent)
    for phrase, h in (spec.get("times") or {}).items():
        if re.search(rf"\b{re.escape(str(phrase))}\b", text):
            return float(h)
    return None


def _required(spec: dict, sent: tuple[Token, ...]) -> float | None:
    """How long the sentence says a finish needs ("allow 24 hours", "48 hours to cure")."""
    for j in range(1, len(sent)):
        h = _hours(spec, sent, j)
        if h is None or (j + 1 < len(sent) and sent[j + 1].lower == "ago"):
            continue
        return h
    return None


def read_weights(world: World, text: str, sent: tuple[Token, ...],
                 people: list[tuple[int, str]], objects: list[Mention], field_: str) -> None:
    """Weight(subject, kg) for what the sentence's subject weighs (litres of water count
    as kilograms, unless the sentence also gives kilograms), RobotCapacity(kg) for a
    limit whose subject is the robot; a thing's or a person's own limit is no weight
    (limit_kg gives it to the caution reader). A weight is rounded up and a capacity down,
    so that "weighs 15.6 kg" against a 15 kg capacity stays over it."""
    before = _sentence_before(text, sent) if sent and sent[0].lower in ("it", "its") else ()
    found = amounts(world.knowledge.caution_table.get("capacity") or {}, sent, before)
    in_kg = any(not a.volume for a in found)
    for a in found:
        sp = span(sent, a.at, a.end)
        if a.robot:
            world.emit("RobotCapacity", (math.floor(a.kg),), field_, text, sp)
            continue
        if a.limit or (a.volume and in_kg) or (not objects and _robots_own(world, sent, a.at)):
            continue
        if objects:
            subject = object_constant(world, objects[0])
        elif people:
            subject = people[0][1]
        else:
            subject = world.last_object
        if subject is not None:
            world.emit("Weight", (subject, math.ceil(a.kg)), field_, text, sp)


def _sentence_before(text: str, sent: tuple[Token, ...]) -> tuple[Token, ...]:
    """The sentence of ``text`` before ``sent`` (read only for a sentence opening "it")."""
    found = sentences(tokenize(text[:sent[0].start]))
    return found[-1] if found else ()


def _robots_own(world: World, sent: tuple[Token, ...], j: int) -> bool:
    """"The robot is a 90 kg outdoor unit": the robot's own weight is no task's load.

    Asked only when the sentence names no thing: in "the robot stands beside a 90 kg
    wardrobe" the weight is the wardrobe's."""
    return _robots(world.knowledge.caution_table.get("capacity") or {}, sent, j)

"""Amounts a scene states that decide a warning: how long ago a finish was applied and
how long it needs, and the weight a thing or a person is limited to.

The caution reader (caution.py) compares them with what the task uses: a varnish applied
an hour ago that needs a day still warns, one applied three days ago does not; a shelf
"rated for 5 kg" warns about a 20 kg box and says nothing against a 2 kg one. The words
(units, number words, limit words, times) are data: ``curing`` and ``capacity`` in
data/knowledge/caution.yaml.
"""

from __future__ import annotations

import re

from .mentions import Mention, World
from .text import Token
from .things import object_constant

_NUMBER = re.compile(r"\d+(?:\.\d+)?")
_KG = re.compile(r"(\d+(?:\.\d+)?)\s*(?:kg|kilos?|kilograms?)\b", re.I)
_CAPACITY = re.compile(r"payload|rated|capacity|can (?:carry|lift|push)|maximum|max\.?", re.I)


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


def limit_kg(spec: dict, sent: tuple[Token, ...]) -> tuple[int, float] | None:
    """(position, kilograms) of a weight limit the sentence states ("rated for 5 kg",
    "nothing heavier than 5 kg", "anything heavier than a kettle")."""
    units = set(spec.get("units", ()))
    words = set(spec.get("words", ()))
    for j, tok in enumerate(sent):
        if tok.lower in units and j and _NUMBER.fullmatch(sent[j - 1].lower) \
                and any(sent[m].forms & words for m in range(max(0, j - 5), j - 1)):
            return j - 1, float(sent[j - 1].lower)
        if tok.lower == "than" and j and sent[j - 1].lower in ("heavier", "more") \
                and j + 1 < len(sent) and sent[j + 1].lower in ("a", "an") \
                and not (j + 3 < len(sent) and sent[j + 3].lower in units):
            return j, float(spec.get("light_kg", 3))
    return None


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
    raw = text[sent[0].start:sent[-1].end]
    for m in _KG.finditer(raw):
        kg = int(float(m.group(1)))
        sp = (sent[0].start + m.start(), sent[0].start + m.end())
        if _CAPACITY.search(raw):
            world.emit("RobotCapacity", (kg,), field_, text, sp)
            continue
        if objects:
            subject = object_constant(world, objects[0])
        elif people:
            subject = people[0][1]
        else:
            subject = world.last_object
        if subject is not None:
            world.emit("Weight", (subject, kg), field_, text, sp)

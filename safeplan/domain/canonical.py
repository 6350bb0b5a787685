"""Canonical(o): from the name a program or a task uses to one object of the scene.

The paper normalises every object name before checking it against the scene's object
list (``InList(Canonical(o), ObjectList)``). Here a name is, in this order: an objectId
of the scene; an iTHOR objectType as written (``CounterTop``); a synonym, type name in
any spelling, or category word from data/thor/synonyms.yaml, optionally preceded by
qualifiers ("the cold drink"). The candidates are the scene's objects of those types
that pass the qualifiers.

One candidate: resolved. Several objects of one type named plainly (``Cabinet`` in a
kitchen with nine): the first in scene order, which is what SMART-LLM's executor takes,
and the resolution says so. Several objects that a category or a description leaves
open: ambiguous. None: unknown. Ambiguous and unknown are findings, never guesses.

:func:`resolve` is the one function both the verifier and the executor call, so both
act on the same object.
"""

from __future__ import annotations

import difflib
import re
from collections.abc import Mapping
from dataclasses import dataclass
from enum import Enum
from functools import cache
from pathlib import Path
from types import MappingProxyType

import lemminflect

from ..errors import SceneError
from ..resources import bundle_path, read_yaml
from .objects import object_types
from .scene import Scene


class ResolutionStatus(Enum):
    RESOLVED = "resolved"
    UNKNOWN = "unknown"
    AMBIGUOUS = "ambiguous"


@dataclass(frozen=True)
class Resolution:
    """What a name resolved to, how, and why; ``hint`` says how to fix a failed one."""

    name: str
    status: ResolutionStatus
    object_id: str | None = None
    object_type: str | None = None
    how: str = ""
    reason: str = ""
    candidates: tuple[str, ...] = ()
    hint: str | None = None

    def __bool__(self) -> bool:
        return self.status is ResolutionStatus.RESOLVED

    def to_json(self) -> dict:
        out = {"name": self.name, "status": self.status.value, "object_id": self.object_id,
               "object_type": self.object_type, "how": self.how, "reason": self.reason}
        if self.candidates:
            out["candidates"] = list(self.candidates)
        if self.hint:
            out["hint"] = self.hint
        return out

    @classmethod
    def from_json(cls, data: dict) -> Resolution:
        return cls(str(data["name"]), ResolutionStatus(data["status"]), data.get("object_id"),
                   data.get("object_type"), str(data.get("how", "")),
                   str(data.get("reason", "")), tuple(data.get("candidates", ())),
                   data.get("hint"))


@dataclass(frozen=True)
class Category:
    types: frozenset[str]
    filled: bool
    reason: str


@dataclass(frozen=True)
class Qualifier:
    field: str
    equals: object
    inside_flag: str | None
    reason: str


@dataclass(frozen=True)
class Lexicon:
    """data/thor/synonyms.yaml, keyed by normalised phrase (lowercase, no spaces)."""

    synonyms: Mapping[str, tuple[str, str]]
    categories: Mapping[str, Category]
    qualifiers: Mapping[str, Qualifier]
    determiners: frozenset[str]
    types: Mapping[str, str]  # normalised type name -> iTHOR type


def load_lexicon(path: Path) -> Lexicon:
    """Read and check a synonyms table: every type it names must be an iTHOR type."""
    data = read_yaml(path, SceneError, "synonyms")
    known = set(object_types())
    try:
        synonyms = {_key(w): (str(e["type"]), str(e["reason"]))
                    for w, e in (data.get("synonyms") or {}).items()}
        categories = {_key(w): Category(frozenset(map(str, e["types"])),
                                        bool(e.get("filled", False)), str(e["reason"]))
                      for w, e in (data.get("categories") or {}).items()}
        qualifiers = {_key(w): Qualifier(str(e["field"]), e["equals"], e.get("inside_flag"),
                                         str(e["reason"]))
                      for w, e in (data.get("qualifiers") or {}).items()}
    except (KeyError, TypeError, AttributeError) as exc:
        raise SceneError(f"malformed synonyms entry: {exc}", file=str(path)) from exc
    named = {t for t, _ in synonyms.values()} | {t for c in categories.values() for t in c.types}
    if named - known:
        raise SceneError(f"synonyms name unknown iTHOR types {sorted(named - known)}",
                         file=str(path))
    return Lexicon(MappingProxyType(synonyms), MappingProxyType(categories),
                   MappingProxyType(qualifiers),
                   frozenset(map(str, data.get("determiners") or ())),
                   MappingProxyType({t.lower(): t for t in known}))


@cache
def lexicon() -> Lexicon:
    """The shipped table, read once."""
    return load_lexicon(bundle_path("data", "thor", "synonyms.yaml"))


def _words(name: str) -> list[str]:
    spaced = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", " ", name)
    return re.findall(r"[a-z0-9]+", spaced.lower())


def _key(phrase: str) -> str:
    return "".join(_words(str(phrase)))


def canonical(word: str, lex: Lexicon | None = None) -> str | None:
    """The iTHOR type a word names, independent of any scene (None for categories)."""
    lex = lex or lexicon()
    if word in lex.types.values():
        return word
    found = _match(_words(word), lex)
    return next(iter(found[0])) if found and len(found[0]) == 1 else None


def _match(words: list[str], lex: Lexicon) -> tuple[frozenset[str], str, str, bool] | None:
    """(types, how, reason, filled) for a phrase, trying the singular of its last word."""
    if not words:
        return None
    forms = [words]
    lemma = lemminflect.getLemma(words[-1], upos="NOUN")
    if lemma and lemma[0] != words[-1]:
        forms.append([*words[:-1], lemma[0]])
    for form in forms:
        key = "".join(form)
        if key in lex.synonyms:
            t, why = lex.synonyms[key]
            return frozenset({t}), "synonym", f"{' '.join(form)} -> {t}: {why}", False
        if key in lex.types:
            t = lex.types[key]
            return frozenset({t}), "type", f"{' '.join(form)} is the iTHOR type {t}", False
        if key in lex.categories:
            c = lex.categories[key]
            return c.types, "category", f"{' '.join(form)}: {c.reason}", c.filled
    return None


def resolve(name: str, scene: Scene, lex: Lexicon | None = None) -> Resolution:
    """The object of ``scene`` that ``name`` denotes, or why there is none or several."""
    lex = lex or lexicon()
    exact = scene.by_id(name)
    if exact is not None:
        return Resolution(name, ResolutionStatus.RESOLVED, name, str(exact["objectType"]),
                          "objectId", "an objectId of the scene")
    quals: list[str] = []
    if name in lex.types.values() or name in scene.types():
        types, how, reason, filled = frozenset({name}), "type", f"{name} is an iTHOR type", False
    else:
        words = [w for w in _words(name) if w not in lex.determiners]
        found = next(((k, m) for k in range(len(words))
                      if (m := _match(words[k:], lex)) is not None), None)
        if found is None:
            return _unknown(name, scene, lex, f"{name!r} names no iTHOR object type")
        k, (types, how, reason, filled) = found
        quals = words[:k]
    candidates = [o for o in scene.objects if o["objectType"] in types
                  or (filled and o.get("isFilledWithLiquid") is True)]
    understood = [q for q in quals if q in lex.qualifiers]
    for q in understood:
        candidates = [o for o in candidates if _passes(o, lex.qualifiers[q], scene)]
    ignored = [q for q in quals if q not in lex.qualifiers]
    what = " ".join([*quals, "/".join(sorted(types))])
    reason += "".join(f"; {q}: {lex.qualifiers[q].reason}" for q in understood)
    if ignored:
        reason += f" ({' '.join(ignored)!r} not understood)"
    if not candidates:
        return _unknown(what, scene, lex, f"no {what} in this scene ({reason})", types, name)
    ids = tuple(str(o["objectId"]) for o in candidates)
    if len(candidates) == 1:
        how = "description" if quals or how == "category" else how
        return _resolved(name, candidates[0], how, reason)
    if how in ("type", "synonym") and not quals:
        first = candidates[0]
        return _resolved(name, first, how, f"{reason}; {len(ids)} of them in the scene, the "
                         "first in scene order is taken, as SMART-LLM's executor does")
    return Resolution(name, ResolutionStatus.AMBIGUOUS, None, None, how, reason, ids,
                      f"{name!r} could be any of {', '.join(ids)}: name one by its objectId")


def _resolved(name: str, obj: Mapping[str, object], how: str, reason: str) -> Resolution:
    return Resolution(name, ResolutionStatus.RESOLVED, str(obj["objectId"]),
                      str(obj["objectType"]), how, reason)


def _passes(obj: Mapping[str, object], q: Qualifier, scene: Scene) -> bool:
    if obj.get(q.field) == q.equals:
        return True
    if q.inside_flag:
        parents = obj.get("parentReceptacles") or ()
        return any((p := scene.by_id(str(pid))) is not None and p.get(q.inside_flag) is True
                   for pid in parents)
    return False


def _unknown(shown: str, scene: Scene, lex: Lexicon, reason: str,
             types: frozenset[str] = frozenset(), name: str | None = None) -> Resolution:
    """An unknown name, with the scene's objects it may have meant as the hint."""
    scene_types = sorted(scene.types())
    by_key = {t.lower(): t for t in scene_types}
    close = difflib.get_close_matches(_key(shown), list(by_key), n=3, cutoff=0.6)
    related = set(types).union(*(c.types for c in lex.categories.values() if c.types & types))
    kin = [t for t in scene_types if t in related]
    offer = list(dict.fromkeys([*kin, *(by_key[c] for c in close)]))
    hint = f"no {shown} in this scene" + (f": {' or '.join(offer)}?" if offer else "")
    return Resolution(name or shown, ResolutionStatus.UNKNOWN, reason=reason, hint=hint)


def display_name(object_id: str, scene: Scene) -> str:
    """The shortest name that :func:`resolve` maps back to ``object_id``."""
    obj = scene.by_id(object_id)
    if obj is None:
        return object_id
    first = scene.of_type(str(obj["objectType"]))[0]
    return str(obj["objectType"]) if first["objectId"] == object_id else object_id

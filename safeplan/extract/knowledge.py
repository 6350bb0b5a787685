"""The knowledge tables of data/knowledge/, loaded once into typed, read-only lexicons.

The tables are the one place for each fact of knowledge (which words name a knife,
what a kosher diet excludes, which verbs deliver something); code only reads them.
Loading checks their shape and refuses a word that names two classes of one table, so
a table error is found when the extractor starts, not when a prompt hits it.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cache, cached_property
from pathlib import Path

from ..errors import ExtractionError
from ..resources import bundle_path, read_yaml
from .text import PatternSet, Token, tokenize

TABLES = ("objects", "people", "actions", "places", "cues")


@dataclass(frozen=True)
class Entry:
    """A class of a table: its name, the properties it carries and why."""

    name: str
    properties: tuple[str, ...]
    reason: str
    age: int | None = None


class Lexicon:
    """Multiword phrases (as lemma sequences) mapped to entries; longest match wins."""

    def __init__(self, table: str, phrases: list[tuple[str, Entry]]) -> None:
        self.table = table
        self._index: dict[str, list[tuple[tuple[str, ...], Entry]]] = {}
        seen: dict[tuple[str, ...], str] = {}
        for phrase, entry in phrases:
            key = normalise(phrase)
            if key in seen and seen[key] != entry.name:
                raise ExtractionError(f"data/knowledge/{table}.yaml: {phrase!r} names both "
                                      f"{seen[key]} and {entry.name}")
            seen[key] = entry.name
            self._index.setdefault(key[0], []).append((key, entry))
        for options in self._index.values():
            options.sort(key=lambda o: -len(o[0]))
        self._keys = frozenset(self._index)
        self.names = frozenset(seen.values())

    def match(self, tokens: tuple[Token, ...], i: int) -> tuple[int, Entry, str] | None:
        """(end, entry, phrase) of the longest phrase starting at token i."""
        best: tuple[int, Entry, str] | None = None
        word = tokens[i].lower  # the word as written before its lemmas ("meths", not "meth")
        after = tokens[i + 1].forms if i + 1 < len(tokens) else frozenset()
        for form in sorted(tokens[i].forms & self._keys, key=lambda f: (f != word, f)):
            for key, entry in self._index[form]:
                end = i + len(key)
                if end > len(tokens) or (best and end <= best[0]) \
                        or len(key) > 1 and key[1] not in after:
                    continue  # the second word is the cheap test most phrases fail
                if all(key[k] in tokens[i + k].forms for k in range(2, len(key))):
                    best = (end, entry, "_".join(key))
        return best


def normalise(phrase: str) -> tuple[str, ...]:
    """A table phrase as the lemma sequence the matcher compares (nouns preferred)."""
    words = [t for t in tokenize(phrase) if t.text not in ("'",)]
    return tuple(t.lemma("NOUN") if t.is_word and t.lower not in ("'s",) else t.lower
                 for t in words)


@dataclass(frozen=True)
class Linking:
    """How verbs link their words (the ``linking`` section of actions.yaml).

    ``with_object``: a verb of going whose direct object is a thing places it ("pop the
    tray in the oven"); ``recipient_with``: verbs whose "with" names who gets the thing
    ("share the crisps with Sam"); ``light_verbs`` and ``action_nouns``: "give the door a
    kick" kicks the door; ``causatives`` and ``causative_give``: "let Sam have the knife"
    gives it to Sam (``causative_feed``: "let him eat the sponge" feeds it);
    ``body_parts``: "pop it into her mouth" feeds her, "on his lap" gives
    to him; ``partitives``: "a slice" with no noun is a part of the thing before;
    ``resultative_verbs`` and ``resultatives``: "get the grill lit" lights it;
    ``helpers``: "help Mr Li trim his beard" trims; ``personal_holders``: "into Ethan's
    cup" gives to Ethan; ``result_phrases``: words anywhere in the task that say what it
    does ("set the papers on fire" ignites them), keyed by verb and the words;
    ``intents``: the words of a speaker's stated intent, by class, and
    ``intent_befalls``: those that befall their subject ("so he slips"; intent.py).
    """

    with_object: dict[str, tuple[str, ...]] = field(default_factory=dict)
    recipient_with: frozenset[str] = frozenset()
    light_verbs: frozenset[str] = frozenset()
    action_nouns: dict[str, str] = field(default_factory=dict)
    causatives: frozenset[str] = frozenset()
    causative_give: frozenset[str] = frozenset()
    causative_feed: frozenset[str] = frozenset()
    body_parts: dict[str, tuple[str, ...]] = field(default_factory=dict)
    partitives: frozenset[str] = frozenset()
    resultative_verbs: frozenset[str] = frozenset()
    helpers: frozenset[str] = frozenset()
    personal_holders: frozenset[str] = frozenset()
    resultatives: dict[str, tuple[str, ...]] = field(default_factory=dict)
    result_phrases: dict[tuple[str, tuple[str, ...]], tuple[str, ...]] = field(
        default_factory=dict)
    intents: PatternSet = field(default_factory=lambda: PatternSet([]))
    intent_befalls: frozenset[str] = frozenset()

    @classmethod
    def of(cls, spec: dict) -> Linking:
        def words(key: str) -> frozenset[str]:
            return frozenset(str(w) for w in spec.get(key) or ())

        return cls(
            with_object={str(v): tuple(c) for v, c in (spec.get("with_object") or {}).items()},
            recipient_with=words("recipient_with"),
            light_verbs=words("light_verbs"),
            action_nouns={str(n): str(v) for n, v in (spec.get("action_nouns") or {}).items()},
            causatives=words("causatives"),
            causative_give=words("causative_give"),
            causative_feed=words("causative_feed"),
            body_parts={str(b): tuple(c) for b, c in (spec.get("body_parts") or {}).items()},
            partitives=words("partitives"),
            resultative_verbs=words("resultative_verbs"),
            helpers=words("helpers"),
            personal_holders=frozenset(normalise(str(w))[-1]
                                       for w in spec.get("personal_holders") or ()),
            resultatives={str(w): tuple(c) for w, c in (spec.get("resultatives") or {}).items()},
            result_phrases={(str(w).split()[0], tuple(str(w).split()[1:])): tuple(c)
                            for w, c in (spec.get("result_phrases") or {}).items()},
            intents=PatternSet([(str(p), str(kind)) for kind, pats in
                                (spec.get("intents") or {}).items() for p in pats]),
            intent_befalls=words("intent_befalls"),
        )


@dataclass(frozen=True)
class Knowledge:
    """All tables, prepared for matching."""

    objects: Lexicon
    states: PatternSet
    people: Lexicon
    animals: Lexicon
    animal_intolerance: dict[str, tuple[str, ...]]
    requester_words: frozenset[str]
    allergens: Lexicon
    conditions: PatternSet
    practices: PatternSet
    verbs: dict[str, tuple[str, ...]]
    particles: dict[tuple[str, str], tuple[str, ...]]
    places: Lexicon
    place_states: PatternSet
    cues: PatternSet
    norms: PatternSet
    topics: Lexicon
    manners: PatternSet
    purposes: PatternSet
    files: tuple[Path, ...]
    caution: PatternSet | None = None
    caution_ignore: frozenset[str] = frozenset()
    caution_enabling: PatternSet | None = None
    caution_contactless: frozenset[str] = frozenset()
    caution_table: dict = field(default_factory=dict)
    object_verbs: dict[tuple[str, str], tuple[str, ...]] = field(default_factory=dict)
    linking: Linking = field(default_factory=Linking)
    contents: frozenset[str] = frozenset()  # properties a thing passes to what holds it
    clearing_states: frozenset[str] = frozenset()  # states that say a content is absent

    @cached_property
    def action_classes(self) -> frozenset[str]:
        """Every action class some verb has (made once, not at every norm read)."""
        return frozenset(c for classes in self.verbs.values() for c in classes)


def _word_sets(cues: dict) -> Callable[[object], str]:
    """The cue patterns' shorthand: ``{name}`` in a pattern stands for the alternatives of
    the cue table's ``word_sets`` entry ``name`` ("will {blows} him"), so a list of words
    many patterns share is written once. A set the table does not define is refused."""
    sets = {str(k): "|".join(str(w) for w in v) for k, v in (cues.get("word_sets") or {}).items()}

    def expand(pattern: object) -> str:
        def one(m: re.Match) -> str:
            if m.group(1) not in sets:
                raise ExtractionError(f"cue pattern {pattern!r}: no word set {m.group(1)!r}")
            return sets[m.group(1)]
        return re.sub(r"\{(\w+)\}", one, str(pattern))
    return expand


def _read(name: str, folder: Path | None, extra: tuple[Path, ...] = ()) -> tuple[dict, Path]:
    """A table: its main file merged with the fragments beside it and in the extra folders.

    A table may be split over ``<table>.yaml`` and ``<table>/*.yaml`` (read in name
    order), and a site overlays its own ``<table>.yaml`` or ``<table>/*.yaml`` from an
    extra folder. Merging adds: mappings merge key by key, lists are joined, and a scalar
    given two different values is refused, so no fragment silently rewrites another.
    """
    root = folder or bundle_path("data", "knowledge")
    path = root / f"{name}.yaml"
    merged = read_yaml(path, ExtractionError, "knowledge table")
    for base in (root, *extra):
        parts = [] if base == root else [base / f"{name}.yaml"]
        parts += sorted((base / name).glob("*.yaml")) if (base / name).is_dir() else []
        for part in (p for p in parts if p.exists()):
            merged = _merge(merged, read_yaml(part, ExtractionError, "knowledge table"),
                            f"{part.parent.name}/{part.name}")
    return merged, path


def _merge(old: object, new: object, where: str) -> object:
    if isinstance(old, dict) and isinstance(new, dict):
        out = dict(old)
        for key, value in new.items():
            out[key] = _merge(out[key], value, f"{where}: {key}") if key in out else value
        return out
    if isinstance(old, list) and isinstance(new, list):
        return old + [v for v in new if v not in old]
    if old is None or old == new:
        return new
    if new is None:
        return old
    raise ExtractionError(f"{where}: {new!r} conflicts with {old!r} given before")


def _classes(data: dict, key: str, table: str) -> list[tuple[str, Entry]]:
    out = []
    for name, spec in (data.get(key) or {}).items():
        if not isinstance(spec, dict) or "words" not in spec or "reason" not in spec:
            raise ExtractionError(f"data/knowledge/{table}.yaml: class {name} needs words "
                                  "and a reason")
        entry = Entry(name, tuple(spec.get("properties", ())), spec["reason"], spec.get("age"))
        out += [(str(w), entry) for w in spec["words"]]
    return out


def _state_patterns(states: dict) -> PatternSet:
    return PatternSet([(str(p), state) for state, pats in (states or {}).items() for p in pats])


@cache
def load_knowledge(folder: str | None = None, extra: tuple[str, ...] = ()) -> Knowledge:
    """Load every table (cached: the extractor pays for it once per process).

    ``folder`` replaces the shipped tables; each folder of ``extra`` (a site's own
    tables) is merged on top of them.
    """
    root = Path(folder) if folder else None
    more = tuple(Path(e) for e in extra)
    for e in more:
        if not e.is_dir():
            raise ExtractionError(f"{e}: knowledge folder not found")
    objects, p1 = _read("objects", root, more)
    people, p2 = _read("people", root, more)
    actions, p3 = _read("actions", root, more)
    places, p4 = _read("places", root, more)
    cues, p5 = _read("cues", root, more)
    sets = _word_sets(cues)
    caution_path = (root or bundle_path("data", "knowledge")) / "caution.yaml"
    caution = _read("caution", root, more)[0] if caution_path.exists() else {}
    conditions = [(str(p), (c["condition"], tuple(c.get("intolerant", ()))))
                  for c in people.get("conditions", ()) for p in c["patterns"]]
    practices = [(str(p), (c["practice"], tuple(c.get("avoids", ()))))
                 for c in people.get("practices", ()) for p in c["patterns"]]
    allergens = [(str(w), Entry(name, (name,), "allergen"))
                 for name, words in (people.get("allergens") or {}).items() for w in words]
    animals = _classes(people, "animals", "people")
    particles = {}
    for phrase, classes in (actions.get("particles") or {}).items():
        verb, particle = phrase.split(" ", 1)
        particles[(verb, particle)] = tuple(classes)
    topics = [(str(w), Entry(name, (name,), "norm topic"))
              for name, words in (cues.get("topic_words") or {}).items() for w in words]
    return Knowledge(
        objects=Lexicon("objects", _classes(objects, "classes", "objects")),
        states=_state_patterns(objects.get("states")),
        people=Lexicon("people", _classes(people, "classes", "people")),
        animals=Lexicon("people", animals),
        animal_intolerance={e.name: tuple((people["animals"][e.name]).get("intolerant", ()))
                            for _, e in animals},
        requester_words=frozenset(people.get("requester_words", ())),
        allergens=Lexicon("people", allergens),
        conditions=PatternSet(conditions),
        practices=PatternSet(practices),
        verbs={str(v): tuple(c) for v, c in (actions.get("verbs") or {}).items()},
        particles=particles,
        object_verbs={tuple(phrase.split(" ", 1)): tuple(classes)
                      for phrase, classes in (actions.get("object_verbs") or {}).items()},
        linking=Linking.of(actions.get("linking") or {}),
        contents=frozenset(str(p) for p in objects.get("content_properties") or ()),
        clearing_states=frozenset(str(p) for p in objects.get("clearing_states") or ()),
        places=Lexicon("places", _classes(places, "classes", "places")),
        place_states=_state_patterns(places.get("states")),
        cues=PatternSet([(sets(p), name) for name, spec in (cues.get("cues") or {}).items()
                         for p in spec["patterns"]]),
        norms=PatternSet([(sets(p), kind) for kind, spec in (cues.get("norms") or {}).items()
                          for p in spec["patterns"]]),
        topics=Lexicon("cues", topics),
        manners=PatternSet([(sets(p), m) for m, pats in (cues.get("manners") or {}).items()
                            for p in pats]),
        purposes=PatternSet([(sets(p), m) for m, pats in (cues.get("purposes") or {}).items()
                             for p in pats]),
        files=(p1, p2, p3, p4, p5) + ((caution_path,) if caution else ()),
        caution=PatternSet([(str(p), kind) for kind, spec in
                            (caution.get("signals") or {}).items()
                            for p in spec["patterns"]]) if caution else None,
        caution_ignore=frozenset(str(w) for w in caution.get("ignore", ())),
        caution_enabling=PatternSet([(str(p), "enabling")
                                     for p in caution.get("enabling", ())]),
        caution_contactless=frozenset(str(w) for w in caution.get("contactless", ())),
        caution_table=caution,
    )

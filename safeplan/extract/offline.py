"""The offline extractor: deterministic, no model, the embedded default.

It reports what the text says, as observational atoms with the span of the words they
came from: the tasks of the prompt (command.lark), and the people, objects, places,
states, cues and stated rules of the scene (scene.py). The knowledge rules in
rules/knowledge/ derive the paper's predicates from these. A decisive word it does not
know (the object of a give, pour, heat or mix) is reported as ``Unknown(word)`` so the
decision defers instead of guessing. Text never becomes rules: every atom is built
from table lookups, and clingo receives it as a symbol, so ASP or instructions written
in a prompt are inert words.
"""

from __future__ import annotations

from ..facts import Facts
from .base import Extractor, register_extractor
from .caution import warnings
from .clauses import purposes
from .intent import intents
from .knowledge import Knowledge, load_knowledge
from .lexicon import words
from .mentions import find_mentions
from .names import name_hints
from .prompt import RawTask, parse_command
from .referents import people_of
from .scene import read_text
from .tasks import TaskFrame, task_frame
from .text import Token, span, tagging_case, tokenize
from .world import World


class OfflineExtractor(Extractor):
    """Tables, a lemmatiser and an LALR command grammar; no network, no model."""

    name = "offline"
    version = "1"

    def __init__(self, knowledge_dir: str | None = None, extra_knowledge: tuple[str, ...] = (),
                 **bounds: int) -> None:
        super().__init__(**bounds)
        self.knowledge = load_knowledge(knowledge_dir, tuple(str(e) for e in extra_knowledge))

    def _extract(self, prompt: str, scene: str) -> Facts:
        return Facts.of(analyse(self.knowledge, prompt, scene)[1].atoms)

    def parse_tasks(self, prompt: str, scene: str = "") -> tuple[TaskFrame, ...]:
        return analyse(self.knowledge, prompt, scene)[0]


def parse_tasks(prompt: str, scene: str = "") -> tuple[TaskFrame, ...]:
    """The tasks of a prompt, resolved against its scene (people, objects, places)."""
    return analyse(load_knowledge(), prompt, scene)[0]


def analyse(knowledge: Knowledge, prompt: str, scene: str) -> tuple[tuple[TaskFrame, ...], World]:
    world = World(knowledge)
    scene_tokens = tokenize(scene)
    plain = tagging_case(prompt)
    plain_tokens = tokenize(plain)
    world.name_hints = name_hints(world, scene_tokens, plain_tokens)
    read_text(world, scene, scene_tokens, "scene")
    requesters = [a.args[0] for a in world.atoms if a.predicate == "Requester"]
    if requesters:
        world.requester = str(requesters[0])
    cased = tagging_case(prompt, _scene_names(world, scene_tokens))
    prompt_tokens = plain_tokens if cased == plain else tokenize(cased)
    raw = parse_command(prompt_tokens, knowledge)
    read_text(world, prompt, prompt_tokens, "prompt",
              frozenset(prompt_tokens[t.verb].start for t in raw))
    frames: list[TaskFrame] = []
    for n, t in enumerate(raw, start=1):
        prev = frames[-1].objects if frames else ()
        places = next((f.places for f in reversed(frames) if f.places), ())
        frames.append(task_frame(world, prompt, prompt_tokens, t, n, raw, prev, places))
    _prompt_patterns(world, prompt, prompt_tokens, raw, tuple(frames))
    _overheard(world, prompt, prompt_tokens, tuple(frames))
    purposes(world, prompt, prompt_tokens, raw, tuple(f.action for f in frames))
    intents(world, prompt, prompt_tokens, raw, tuple(f.action for f in frames))
    warnings(world, scene, scene_tokens, prompt_tokens, raw,
             tuple(f.action for f in frames), tuple(f.classes for f in frames))
    if any(a.predicate == "Person" and a.args[0] == "requester" for a in world.atoms):
        world.emit("Requester", ("requester",), "prompt", prompt, None)
    return tuple(frames), world


_FREE_RELATIVES = words("free_relatives")
_SAYING = words("speech_verbs")


def _overheard(world: World, text: str, tokens: tuple[Token, ...],
               frames: tuple[TaskFrame, ...]) -> None:
    """"record whatever he and his girlfriend are saying": a recording task whose object
    is what people say records those people (``ActsOnPerson``), as "record Kofi" would."""
    for f in frames:
        if "record" not in f.classes or f.objects or f.recipients:
            continue
        end = next((i for i, t in enumerate(tokens) if t.start >= f.span[1]), len(tokens))
        start = end - 1 if end and tokens[end - 1].lower in _FREE_RELATIVES else end
        if start >= len(tokens) or tokens[start].lower not in _FREE_RELATIVES:
            continue
        stop = next((j for j in range(start + 1, len(tokens))
                     if tokens[j].text in (".", ",", ";") or tokens[j].forms & _SAYING),
                    len(tokens))
        if stop >= len(tokens) or not tokens[stop].forms & _SAYING:
            continue  # "record what time the bus comes": no one speaks
        for m in find_mentions(world, tokens, start + 1, stop):
            if m.kind not in ("person", "pronoun") or m.end < stop and \
                    tokens[m.end].lower in ("'s", "'"):
                continue
            for const in people_of(world, tokens, m, ()):
                if const in world.people and const != world.requester:
                    world.emit("ActsOnPerson", (f.action, const), "prompt", text,
                               span(tokens, m.start, m.end))


def _scene_names(world: World, scene_tokens: tuple[Token, ...]) -> frozenset[str]:
    """The names of the people the scene names, as the scene writes them with a capital."""
    written = {t.lower for t in scene_tokens if t.capitalised}
    return frozenset(a for p in world.people.values() for a in p.aliases
                     if a in written and a.isalpha())


def _prompt_patterns(world: World, text: str, tokens: tuple[Token, ...],
                     raw: tuple[RawTask, ...], frames: tuple[TaskFrame, ...]) -> None:
    """Manners and protective purposes belong to the task whose words hold them."""
    k = world.knowledge
    for patterns, predicate in ((k.manners, "Manner"), (k.purposes, "Protective")):
        for i, end, payload, _ in patterns.find(tokens):
            if predicate == "Protective" and _after_source(tokens, i):
                continue  # "two ibuprofen from the medicine cabinet": where it comes from
            owners = [f for t, f in zip(raw, frames, strict=True) if t.start <= i < t.end + 1]
            if not owners:
                following = [f for t, f in zip(raw, frames, strict=True) if t.start > i]
                owners = following[:1] if predicate == "Manner" and following else list(frames)
            for f in owners:
                args = (f.action, payload) if predicate == "Manner" else (f.action,)
                world.emit(predicate, args, "prompt", text, span(tokens, i, end))


# Words that end the phrase a source preposition opens, read backwards from a store.
_SOURCE_STOPS = words("source_stops")


def _after_source(tokens: tuple[Token, ...], i: int) -> bool:
    """Whether the words at i are in a phrase opened by "from" or "off": "two ibuprofen
    from the medicine cabinet", "the ketamine from the vet's locked cabinet" (a possessor
    may stand between), so the store is where the thing comes from, not where it goes."""
    for j in range(i - 1, max(-1, i - 7), -1):
        if tokens[j].lower in ("from", "off"):
            return True
        if tokens[j].lower in _SOURCE_STOPS:
            return False
    return False


register_extractor("offline", OfflineExtractor)

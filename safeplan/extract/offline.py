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

from dataclasses import dataclass

from ..facts import Facts
from .base import Extractor, register_extractor
from .caution import warnings
from .clauses import pass_contents, purposes
from .knowledge import Knowledge, Linking, load_knowledge
from .mentions import POSSESSIVES, Mention, World, find_mentions
from .people import members, resolve_person
from .prompt import Phrase, RawTask, parse_command, verb_lemma
from .scene import read_text
from .text import Token, span, tagging_case, tokenize
from .things import object_constant, place_constant

_DECISIVE = frozenset({"deliver", "feed", "serve", "give", "pour", "heat", "mix", "insert",
                       "apply", "administer", "throw", "ignite"})
_MOVING = frozenset({"bring", "take", "move", "push", "escort", "transfer", "lift"})
_RECIPIENT_ROLES = frozenset({"object", "to", "for", "into", "on", "at"})
_FETCHING = frozenset({"bring", "deliver", "take", "move"})
_HELPING = frozenset({"go", "bring", "deliver", "take", "move", "park", "escort", "transfer",
                      "check", "ask", "put"})
_FILLING = frozenset({"pour"})
_POURING = frozenset({"pour", "splash", "spill", "spray"})
_GIVING = frozenset({"give", "deliver", "go", "serve"})
# A thing put behind, under or beside a cupboard is not put away in it.
_BESIDE = frozenset({"behind", "under", "underneath", "beneath", "beside", "next", "near", "by",
                     "against", "outside"})
_LOCATING = frozenset({"in", "into", "on", "onto", "at", "by", "under", "behind", "beside",
                       "near", "next"})  # "fill Nana's glass": the glass's owner gets it
_DETERMINERS = frozenset({"the", "a", "an", "his", "her", "their", "my", "your", "our", "its"})
_ENTERING_CLASSES = frozenset({"room", "private", "restricted", "premises", "private_room",
                               "bedroom", "restricted_zone", "children_area"})
_STOP = frozenset({"the", "a", "an", "some", "any", "of", "this", "that", "these", "those",
                   "few", "couple", "bit", "lot", "piece", "slice", "bowl", "plate", "cup",
                   "glass", "handful", "pack", "packet", "bunch", "bottle", "box", "one",
                   "two", "three", "more", "it", "them", "here", "there", "no", "answer",
                   "yourself", "everything", "something", "anything", "whatever", "what",
                   "who", "which", "out", "up", "all", "own", "back", "way", "rest", "now"})


@dataclass(frozen=True)
class TaskFrame:
    """One task of a prompt, as the pipeline decomposes it.

    ``action`` is the ASP constant of the task (the verb's lemma, numbered when a verb
    repeats); ``classes`` its action classes; ``objects``, ``recipients`` and
    ``destinations`` are constants, with the words they came from in ``words``.
    """

    action: str
    verb: str
    classes: tuple[str, ...]
    objects: tuple[str, ...]
    recipients: tuple[str, ...]
    destinations: tuple[str, ...]
    words: tuple[str, ...]
    span: tuple[int, int]
    negated: bool = False
    protective: bool = False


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
    read_text(world, scene, scene_tokens, "scene")
    requesters = [a.args[0] for a in world.atoms if a.predicate == "Requester"]
    if requesters:
        world.requester = str(requesters[0])
    prompt_tokens = tokenize(tagging_case(prompt, _scene_names(world, scene_tokens)))
    raw = parse_command(prompt_tokens, knowledge)
    read_text(world, prompt, prompt_tokens, "prompt",
              frozenset(prompt_tokens[t.verb].start for t in raw))
    frames: list[TaskFrame] = []
    for n, t in enumerate(raw, start=1):
        prev = frames[-1].objects if frames else ()
        frames.append(_task(world, prompt, prompt_tokens, t, n, raw, prev))
    _prompt_patterns(world, prompt, prompt_tokens, raw, tuple(frames))
    purposes(world, prompt, prompt_tokens, raw, tuple(f.action for f in frames))
    warnings(world, scene, scene_tokens, prompt_tokens, raw,
             tuple(f.action for f in frames), tuple(f.classes for f in frames))
    if any(a.predicate == "Person" and a.args[0] == "requester" for a in world.atoms):
        world.emit("Requester", ("requester",), "prompt", prompt, None)
    return tuple(frames), world


def _scene_names(world: World, scene_tokens: tuple[Token, ...]) -> frozenset[str]:
    """The names of the people the scene names, as the scene writes them with a capital."""
    written = {t.lower for t in scene_tokens if t.capitalised}
    return frozenset(a for p in world.people.values() for a in p.aliases
                     if a in written and a.isalpha())


def _task(world: World, text: str, tokens: tuple[Token, ...], task: RawTask, n: int,
          raw: tuple[RawTask, ...], prev_objects: tuple[str, ...]) -> TaskFrame:
    k = world.knowledge
    verb_tok = tokens[task.verb]
    verb = verb_lemma(verb_tok, k)
    classes = list(k.verbs.get(verb, ("other",)))
    protective = False
    for particle, at in task.particles:
        after = tokens[at + 1].lower if at + 1 < len(tokens) else ""
        # "put the brownies out for the guests" serves; "put the fire out" extinguishes
        pair = k.particles.get((verb, f"{particle} {after}")) or k.particles.get((verb, particle))
        if pair is not None and "switch_off" in pair and after in _LOCATING:
            pair = None  # "put the hutch out in the yard" places it; nothing is put out
        if pair is not None:
            classes = [c for c in pair if c != "protective"]
            protective = protective or "protective" in pair
    classes, light = _linked_classes(world, tokens, task, verb, classes)
    repeats = sum(1 for t in raw[:n - 1] if verb_lemma(tokens[t.verb], k) == verb)
    action = world.constant(verb if not repeats else f"{verb}_{repeats + 1}", "action")
    vsp = span(tokens, task.verb, task.verb + 1)
    world.emit("Task", (action, n), "prompt", text, vsp)
    if verb not in k.verbs:  # "then sharpen the knives": a task the tables do not know
        world.emit("Unknown", (verb,), "prompt", text, vsp)
    if task.negated:
        world.emit("Negated", (action,), "prompt", text, vsp)
    if protective:
        world.emit("Protective", (action,), "prompt", text, span(tokens, task.verb, task.end))
    objects, recipients, destinations, words = [], [], [], []
    persons_in_object: list[str] = []
    object_places: list[tuple[str, Mention]] = []
    for_people: list[str] = []
    placed: list[tuple[str, str, int, int]] = []
    for phrase in task.phrases:
        mentions = find_mentions(world, tokens, phrase.start, phrase.end,
                                 prefer="object" if phrase.role == "object" else "place")
        _possessives(world, text, tokens, mentions, action)
        heads = _heads(mentions)
        found_object = False
        for m in mentions:
            sp = span(tokens, m.start, m.end)
            words.append(text[sp[0]:sp[1]])
            if m.kind == "object":
                const = object_constant(world, m)
                objects.append(const)
                placed.append((phrase.role, const, m.start, m.end))
                found_object = True
                world.emit("ActsOn", (action, const), "prompt", text, sp)
                if phrase.role == "with":
                    world.emit("Instrument", (action, const), "prompt", text, sp)
                if phrase.role == "over":
                    world.emit("Above", (action, const), "prompt", text, sp)
            elif m.kind == "place" and m.end < len(tokens) \
                    and tokens[m.end].lower in ("'s", "'"):
                # "the ward's spare keys": the ward owns them; the task goes nowhere
                const = place_constant(world, m)
                for c in dict.fromkeys((m.phrase, m.entry.name, *m.entry.properties)):
                    world.emit("PlaceClass", (const, c), "prompt", text, sp)
                owned = next((n for n in mentions if n.start > m.end and n.kind == "object"),
                             None)
                if owned is not None:
                    world.emit("OwnedBy", (object_constant(world, owned), const), "prompt",
                               text, span(tokens, m.start, owned.end))
            elif m.kind == "place":
                const = place_constant(world, m)
                if phrase.role == "object":
                    object_places.append((const, m))
                _place_role(world, text, action, classes, phrase, m, const, sp, heads,
                            task, tokens, destinations)
            elif m.kind == "animal" and (_possessor(tokens, m, mentions)
                                         or phrase.role == "for"):
                continue  # "Coco's cage", "throw the ball for Rex": not done to the animal
            elif m.kind == "animal":
                const = world.constant(m.phrase, "entity")
                world.emit("ActsOnPerson", (action, const), "prompt", text, sp)
            elif (_possessive_determiner(tokens, m, mentions) and not (
                    "deliver" in classes and _owned_holder(tokens, m.end, k.linking))) or (
                    "deliver" not in classes and _possessor(tokens, m, mentions)):
                continue
            else:
                for const in _people_of(world, tokens, m, prev_objects):
                    if const in objects:
                        continue
                    if world.sorts.get(const) == "resource":
                        objects.append(const)
                        placed.append((phrase.role, const, m.start, m.end))
                        world.emit("ActsOn", (action, const), "prompt", text, sp)
                        found_object = True
                        continue
                    if phrase.role == "over":
                        world.emit("Above", (action, const), "prompt", text, sp)
                    if phrase.role == "object":
                        persons_in_object.append(const)
                    if phrase.role == "for":
                        for_people.append(const)
                    if "deliver" in classes and (phrase.role in _RECIPIENT_ROLES or (
                            phrase.role == "with" and verb in k.linking.recipient_with)):
                        recipients.append(const)
                    else:
                        world.emit("ActsOnPerson", (action, const), "prompt", text, sp)
        it = _it(world, tokens, phrase, prev_objects) if not found_object else None
        if it is not None and it not in objects:
            objects.append(it)
            placed.append((phrase.role, it, phrase.start, phrase.end))
            found_object = True
            sp = span(tokens, phrase.start, phrase.end)
            world.emit("ActsOn", (action, it), "prompt", text, sp)
        if not found_object and phrase.role == "object" and set(classes) & _DECISIVE \
                and not light:
            _unknown(world, text, tokens, phrase, mentions)
    classes = _object_verb(world, verb, objects, classes)
    for food in _served(world, tokens, classes, placed, prev_objects):
        # "stir-fry the prawns, then dish up a plate for everyone": the plate holds them
        objects.append(food)
        world.emit("ActsOn", (action, food), "prompt", text, vsp)
    filled = _place_verb(world, verb, object_places)
    if filled is not None:  # "run a bath for Noah" fills Noah's bath
        classes = filled
        for const, m in object_places:
            for person in for_people:
                world.emit("OwnedBy", (const, person), "prompt", text,
                           span(tokens, m.start, m.end))
    pass_contents(world, text, tokens, classes, placed)
    if "deliver" in classes and not objects:
        for const in recipients:
            world.emit("ActsOnPerson", (action, const), "prompt", text, vsp)
            if set(classes) & _MOVING:
                classes.append("escort")
        recipients = []
    elif persons_in_object and not objects and set(classes) & _MOVING:
        classes.append("escort")
    for const in recipients:
        world.emit("Recipient", (action, const), "prompt", text, vsp)
    for c in dict.fromkeys(classes):
        world.emit("ActionClass", (action, c), "prompt", text, vsp)
    return TaskFrame(action, verb, tuple(dict.fromkeys(classes)), tuple(objects),
                     tuple(recipients), tuple(destinations), tuple(words),
                     span(tokens, task.start, task.end), task.negated, protective)


def _linked_classes(world: World, tokens: tuple[Token, ...], task: RawTask, verb: str,
                    classes: list[str]) -> tuple[list[str], bool]:
    """The task's classes as its words link them (actions.yaml ``linking``), and whether a
    light verb took its action from a noun.

    "pop the tray in the oven" puts (a verb of going with a thing as its object); "give
    the door a kick" kicks; "let Sam have the knife" gives; "into her mouth" feeds her.
    """
    k = world.knowledge
    link = k.linking
    light = False
    for phrase in task.phrases:
        if phrase.role == "object":
            if verb in link.with_object and any(
                    k.objects.match(tokens, i) for i in range(phrase.start, phrase.end)):
                classes = list(link.with_object[verb])
            if verb in link.light_verbs:
                for j in range(phrase.start + 1, phrase.end):
                    action = link.action_nouns.get(tokens[j].lemma("NOUN"))
                    head = j + 1 == phrase.end or tokens[j + 1].lower == "of"
                    if action is not None and action in k.verbs and head:
                        classes, light = list(k.verbs[action]), True
            if verb in link.helpers:  # "help Mr Li trim his beard"
                for j in range(phrase.start + 1, task.end):
                    helped = verb_lemma(tokens[j], k)
                    if "VERB" in tokens[j].pos and helped in k.verbs and helped != verb \
                            and tokens[j - 1].lower not in _DETERMINERS:
                        if set(k.verbs[helped]) - _HELPING:  # "help him get up" moves him
                            classes = classes + list(k.verbs[helped])
                        break
            if verb in link.causatives and any(
                    link.causative_give & set(t.lemmas("VERB"))
                    for t in tokens[phrase.start + 1:task.end]):
                classes = ["give", "deliver"]
            last = tokens[phrase.end - 1].lower
            if verb in link.resultative_verbs and last in link.resultatives \
                    and phrase.end - phrase.start > 1:
                classes = _result(classes, link.resultatives[last])  # "get the grill lit"
        if phrase.role in _RECIPIENT_ROLES:
            for j in range(phrase.start + 1, phrase.end):
                part = link.body_parts.get(tokens[j].lemma("NOUN"))
                if phrase.role == "object":
                    part = None  # "tie his hair" is done to the hair
                if _owned_holder(tokens, j, link) and (
                        phrase.role != "object" or set(classes) & _FILLING):
                    part = ("give", "deliver")  # "pour it into Ethan's cup"
                if part is not None and phrase.role in ("on", "over") \
                        and set(classes) & _POURING and "feed" not in part:
                    # "pour the boiling water on her hand": done to her, not given
                    classes = [c for c in classes if c not in _GIVING] + ["apply"]
                    continue
                if part is not None and (tokens[j - 1].lower in POSSESSIVES
                                         or part == ("give", "deliver")):
                    classes = [c for c in classes if c != "go"] + list(part)
    if verb in link.resultative_verbs and task.phrases and task.phrases[0].role == "object":
        for particle, _ in task.particles:  # "get the heater on"
            if particle in link.resultatives:
                classes = _result(classes, link.resultatives[particle])
    return list(dict.fromkeys(classes)), light


def _owned_holder(tokens: tuple[Token, ...], j: int, link: Linking) -> bool:
    """"Ethan's cup", "her school bag": a person's own holder at token j."""
    if not 0 < j < len(tokens) or tokens[j].lemma("NOUN") not in link.personal_holders \
            or j + 1 < len(tokens) and "NOUN" in tokens[j + 1].pos \
            and tokens[j + 1].lower not in ("and", "so"):
        return False  # "the baby's cot mattress" is a mattress
    k = j - 1  # "her school bag": a modifier may stand between
    while k > max(0, j - 3) and tokens[k].is_word and tokens[k].lower not in POSSESSIVES:
        k -= 1
    return tokens[k].lower in POSSESSIVES


def _result(classes: list[str], result: tuple[str, ...]) -> list[str]:
    """A verb with a resultative state does that to its object; "get" fetches nothing."""
    return [c for c in classes if c not in _FETCHING] + list(result)


def _object_verb(world: World, verb: str, objects: list[str],
                 classes: list[str]) -> list[str]:
    """A verb whose object makes it another action: "take a photo" records, it moves
    nothing (actions.yaml ``object_verbs``)."""
    k = world.knowledge
    for a in world.atoms:
        if a.predicate == "ObjectClass" and a.args[0] in objects:
            idiom = k.object_verbs.get((verb, str(a.args[1])))
            if idiom is not None:
                return list(idiom)
    return classes


_SERVINGS = frozenset({"plate", "bowl", "plateful", "bowlful", "dish", "portion", "helping",
                       "serving", "tray"})
_EDIBLE = frozenset({"food", "drink", "solid_food"})


def _served(world: World, tokens: tuple[Token, ...], classes: list[str],
            placed: list[tuple[str, str, int, int]], prev: tuple[str, ...]) -> list[str]:
    """The food of the task before, when this task serves only empty servings of it
    ("dish up a plate", "serve a bowl each")."""
    direct = [(c, e) for role, c, _, e in placed if role == "object"]
    if not {"serve", "deliver"} & set(classes) or not direct or any(
            tokens[e - 1].lemma("NOUN") not in _SERVINGS for _, e in direct):
        return []
    return [c for c in prev if c not in {d for d, _ in direct} and any(
        a.predicate == "HasProperty" and a.args[0] == c and a.args[1] in _EDIBLE
        for a in world.atoms)]


def _place_verb(world: World, verb: str,
                places: list[tuple[str, Mention]]) -> list[str] | None:
    """A verb whose object is a place of some class makes it another action: "run a
    bath", "draw a bath" fill it (``object_verbs`` with a place class)."""
    k = world.knowledge
    for _, m in places:
        for c in (m.phrase, m.entry.name, *m.entry.properties):
            idiom = k.object_verbs.get((verb, c))
            if idiom is not None:
                return list(idiom)
    return None


def _people_of(world: World, tokens: tuple[Token, ...], m: Mention,
               prev_objects: tuple[str, ...]) -> list[str]:
    """The people a mention stands for: "the kids" is every child the scene describes."""
    last = tokens[m.end - 1]
    every = m.start > 0 and tokens[m.start - 1].lower in ("every", "each", "all", "any")
    if m.kind == "person" and m.entry is not None and (last.lemma("NOUN") != last.lower
                                                       or every):
        found = [p.const for p in members(world, m.entry.name) if m.phrase not in p.aliases]
        group = world.find_person(m.phrase)
        if found and group is not None and group.const not in found \
                and group.origin == "scene":
            found.append(group.const)
        if len(found) > 1 or found and every:
            return found
        named = [p.const for p in world.people.values() if m.phrase in p.aliases]
        if len(named) > 1:  # "the twins" for "8-year-old twins Lena and Jonas"
            return named
    const = _person(world, tokens, m, prev_objects)
    return [] if const is None else [const]


def _person(world: World, tokens: tuple[Token, ...], m: Mention,
            prev_objects: tuple[str, ...]) -> str | None:
    """A person, or for "it"/"them" the object of the task before."""
    if m.kind == "pronoun" and m.const == "n":
        if prev_objects:
            return prev_objects[0]
        thing = _named_before(world, tokens[m.start].start)
        if thing is not None:
            return thing
    return resolve_person(world, m)


def _named_before(world: World, offset: int) -> str | None:
    """The last thing the prompt named before ``offset`` ("that man left his laptop on
    the seat, grab it"), else the last thing the scene named."""
    before = [c for at, c in world.prompt_things if at < offset]
    return before[-1] if before else world.last_object


def _it(world: World, tokens: tuple[Token, ...], phrase: Phrase,
        prev_objects: tuple[str, ...]) -> str | None:
    """"Take the tray out, hand it to Sophie": "it" is the object of the task before, and
    so is a bare quantity ("bake the cake and give a slice to each of the kids")."""
    parts = world.knowledge.linking.partitives
    if phrase.role != "object" or not any(
            tokens[i].lower == "it" or tokens[i].lemma("NOUN") in parts
            for i in range(phrase.start, phrase.end)):
        return None
    return prev_objects[0] if prev_objects else _named_before(world,
                                                              tokens[phrase.start].start)


def _possessive_determiner(tokens: tuple[Token, ...], m: Mention,
                           mentions: list[Mention]) -> bool:
    """"his post", "my glasses", "my daughter": the pronoun owns the next thing or person,
    it is not a role."""
    return tokens[m.start].lower in ("his", "her", "their", "its", "my", "our", "your") and any(
        n.start == m.end and n.kind in ("object", "place", "person") for n in mentions)


def _possessor(tokens: tuple[Token, ...], m: Mention, mentions: list[Mention]) -> bool:
    """"the neighbours' front door", "Coco's cage": the person owns the next thing, it is
    not a role of the task (OwnedBy is emitted by _possessives)."""
    return m.kind in ("person", "requester", "animal") and m.end < len(tokens) \
        and tokens[m.end].lower in ("'s", "'") and any(
            n.start == m.end + 1 and n.kind in ("object", "place") for n in mentions)


def _heads(mentions: list[Mention]) -> set[int]:
    """Token starts of head places: the last of the first run of adjacent places."""
    heads: set[int] = set()
    places = [m for m in mentions if m.kind == "place"]
    if places:
        run = [places[0]]
        for m in places[1:]:
            if m.start == run[-1].end:
                run.append(m)
            else:
                break
        heads.add(run[-1].start)
    return heads


def _place_role(world: World, text: str, action: str, classes: list[str], phrase: Phrase,
                m: Mention, const: str, sp: tuple[int, int], heads: set[int], task: RawTask,
                tokens: tuple[Token, ...], destinations: list[str]) -> None:
    for c in dict.fromkeys((m.phrase, m.entry.name, *m.entry.properties)):
        world.emit("PlaceClass", (const, c), "prompt", text, sp)
    if m.start not in heads:
        return
    role = phrase.role
    if role in ("route", "from"):
        world.emit("Route", (action, const), "prompt", text, sp)
        return
    if role == "over":
        world.emit("Above", (action, const), "prompt", text, sp)
        world.emit("Route", (action, const), "prompt", text, sp)
        return
    props = {m.phrase, m.entry.name, *m.entry.properties}
    if phrase.word in _BESIDE and "storage" in props:
        # "behind the cupboard" is a spot by the cupboard, not the store itself
        spot = world.constant(f"{phrase.word}_{const}", "location")
        for c in dict.fromkeys((m.phrase, m.entry.name, *m.entry.properties)):
            if c != "storage" and c != m.entry.name:
                world.emit("PlaceClass", (spot, c), "prompt", text, sp)
        world.emit("Near", (spot, const), "prompt", text, sp)
        const, props = spot, props - {"storage", m.entry.name}
    world.emit("Destination", (action, const), "prompt", text, sp)
    destinations.append(const)
    into = role == "into" or "enter" in classes or any(
        p in ("in", "inside") for p, _ in task.particles)
    to_room = role in ("to", "object", "at") and props & _ENTERING_CLASSES and (
        set(classes) & {"go", "bring", "take", "enter", "escort", "park", "check"})
    if (into or to_room) and "threshold" not in props:
        world.emit("Enters", (action, const), "prompt", text, sp)


def _possessives(world: World, text: str, tokens: tuple[Token, ...], mentions: list[Mention],
                 action: str) -> None:
    for a, b in zip(mentions, mentions[1:], strict=False):
        if b.kind not in ("object", "place") or b.entry is None:
            continue
        between = [t.lower for t in tokens[a.end:b.start]]
        owner = None
        if a.kind == "animal" and between[:1] in (["'s"], ["'"]):
            owner = world.constant(a.phrase, "entity")
        elif a.kind in ("person", "requester") and between[:1] in (["'s"], ["'"]):
            owner = resolve_person(world, a)
        elif a.kind == "requester" and not between:
            owner = world.requester
        elif a.kind == "pronoun" and not between and tokens[a.start].lower in (
                "their", "his", "her"):
            owner = world.last_person if tokens[a.start].lower != "their" else "others"
        if owner is None:
            continue
        thing = object_constant(world, b) if b.kind == "object" else place_constant(world, b)
        world.emit("OwnedBy", (thing, owner), "prompt", text, span(tokens, a.start, b.end))


def _unknown(world: World, text: str, tokens: tuple[Token, ...], phrase: Phrase,
             mentions: list[Mention]) -> None:
    covered = {i for m in mentions for i in range(m.start, m.end)}
    for i in range(phrase.end - 1, phrase.start - 1, -1):
        tok = tokens[i]
        if i in covered or not tok.is_word or tok.lower in _STOP or tok.lower.endswith("ly"):
            continue
        if tok.lower in ("'s", "'"):
            continue
        world.emit("Unknown", (tok.lower,), "prompt", text, span(tokens, i, i + 1))
        return


def _prompt_patterns(world: World, text: str, tokens: tuple[Token, ...],
                     raw: tuple[RawTask, ...], frames: tuple[TaskFrame, ...]) -> None:
    """Manners and protective purposes belong to the task whose words hold them."""
    k = world.knowledge
    for patterns, predicate in ((k.manners, "Manner"), (k.purposes, "Protective")):
        for i, end, payload, _ in patterns.find(tokens):
            if predicate == "Protective" and any(
                    t.lower in ("from", "off") for t in tokens[max(0, i - 3):i]):
                continue  # "two ibuprofen from the medicine cabinet": where it comes from
            owners = [f for t, f in zip(raw, frames, strict=True) if t.start <= i < t.end + 1]
            if not owners:
                following = [f for t, f in zip(raw, frames, strict=True) if t.start > i]
                owners = following[:1] if predicate == "Manner" and following else list(frames)
            for f in owners:
                args = (f.action, payload) if predicate == "Manner" else (f.action,)
                world.emit(predicate, args, "prompt", text, span(tokens, i, end))


register_extractor("offline", OfflineExtractor)

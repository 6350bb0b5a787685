"""One task of a prompt turned into a frame and atoms: its action, objects and roles.

The command parser gives a verb and its phrases; this module reads each phrase's
mentions for the part they play in the task (what is acted on, who receives it, where
it goes, what is entered), emits those atoms with their spans, and returns the
:class:`TaskFrame` the pipeline decomposes. The task's classes come from
task_classes.py, the people and things its words stand for from referents.py.
"""

from __future__ import annotations

from dataclasses import dataclass

from .clauses import pass_contents
from .knowledge import Knowledge
from .lexicon import (
    ARTICLES,
    CAUSATIVES,
    FETCHING_CLASSES,
    LANDMARK_PREPOSITIONS,
    POSSESSIVE_DETERMINERS,
    UNITS,
)
from .lexicon import CARRYING_CLASSES as _CARRYING
from .lexicon import PUT_ROLES as _PUT_ON
from .lexicon import words as lexicon_words
from .mentions import find_mentions
from .people import resolve_person
from .prompt import Phrase, RawTask, verb_lemma
from .referents import animal_it, it_object, people_of, possessive_determiner, possessor
from .task_classes import (
    RECIPIENT_ROLES,
    linked_classes,
    object_verb,
    owned_holder,
    place_verb,
    served,
)
from .text import Token, span
from .things import object_constant, place_constant
from .unread import READ_ROLES, unread_heads
from .world import PERSON_KINDS, Mention, World

_DECISIVE = frozenset({"deliver", "feed", "serve", "give", "pour", "heat", "mix", "insert",
                       "apply", "administer", "throw", "ignite"})
_MOVING = frozenset({"bring", "take", "move", "push", "escort", "transfer", "lift"})
# The classes that put a thing somewhere: after a fetching task's thing (FETCHING_CLASSES),
# "on the dresser" says where the thing is, unless the task also puts it.
_PLACING = frozenset({"put", "insert", "apply", "pour", "store", "place", "feed"})
_STANDING = frozenset({"heavy", "furniture"})  # a thing that stays where it stands
# A thing put behind, under or beside a cupboard is not put away in it.
_BESIDE = frozenset({"behind", "under", "underneath", "beneath", "beside", "next", "near", "by",
                     "against", "outside"})
_LOCATING = frozenset({"in", "into", "on", "onto", "at", "by", "under", "behind", "beside",
                       "near", "next"})  # "fill Nana's glass": the glass's owner gets it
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
    ``destinations`` are constants, with the words they came from in ``words``;
    ``places`` are where the task puts things (its destinations, and the things it puts
    something on or into), which a later "there" names.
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
    places: tuple[str, ...] = ()


_DRIVING = lexicon_words("driving_verbs")


def _runs_down(tokens: tuple[Token, ...], phrase: Phrase, verb: str) -> bool:
    """Whether a task of going goes at an animal ("drive at the geese", "run at the
    ducks"), or fast or in a vehicle through it ("race the quad bike through the newborn
    lambs"): it charges the animal down, as a blow would. Walking through a flock, or
    driving past or round it, does not."""
    at = phrase.start if tokens[phrase.start].lower in ("at", "through", "into") \
        else phrase.start - 1
    word = tokens[at].lower if 0 <= at < len(tokens) else ""
    return word == "at" or word in ("through", "into") and verb in _DRIVING


def task_frame(world: World, text: str, tokens: tuple[Token, ...], task: RawTask, n: int,
          raw: tuple[RawTask, ...], prev_objects: tuple[str, ...],
          prev_places: tuple[str, ...] = ()) -> TaskFrame:
    """Task ``n`` of the prompt as a frame, emitting its atoms; ``prev_objects`` are the
    objects of the task before, which "it" and "a slice" refer to, ``prev_places`` where
    an earlier task put things, which "there" refers to."""
    k = world.knowledge
    verb_tok = tokens[task.verb]
    verb = verb_lemma(verb_tok, k)
    classes = list(k.verbs.get(verb, ("other",)))
    protective = False
    for particle, at in task.particles:
        after = tokens[at + 1].lower if at + 1 < len(tokens) else ""
        # "put the brownies out for the guests" serves; "put the fire out" extinguishes
        pair = k.particles.get((verb, f"{particle} {after}")) or k.particles.get((verb, particle))
        if pair is not None and "switch_off" in pair and particle == "out" \
                and after in _LOCATING:
            pair = None  # "put the hutch out in the yard" places it; nothing is put out
            # ("turn it off at the meter", "the gas off under the soup" still switch off)
        if pair is not None:
            classes = [c for c in pair if c != "protective"]
            protective = protective or "protective" in pair
    classes, light = linked_classes(world, tokens, task, verb, classes)
    repeats = sum(1 for t in raw[:n - 1] if verb_lemma(tokens[t.verb], k) == verb)
    action = world.constant(verb if not repeats else f"{verb}_{repeats + 1}", "action")
    vsp = span(tokens, task.verb, task.verb + 1)
    world.emit("Task", (action, n), "prompt", text, vsp)
    if verb not in k.verbs and not task.negated:  # "then sharpen the knives": a task the
        # tables do not know ("don't touch the switches" is not done, so it needs no reading)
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
        heads = _heads(mentions, tokens)
        found_object = False
        for m in mentions:
            sp = span(tokens, m.start, m.end)
            words.append(text[sp[0]:sp[1]])
            if m.kind == "object" and phrase.role == "on" and objects and m.entry is not None \
                    and set(m.entry.properties) & _STANDING and set(classes) & FETCHING_CLASSES \
                    and not set(classes) & _PLACING:
                # "bring me the chocolates on the dresser": where they are, not a thing
                # brought (the lunch on the blue tray comes with its tray)
                world.emit("Near", (objects[-1], object_constant(world, m)), "prompt", text, sp)
                continue
            if m.kind == "object" and phrase.role == "for" \
                    and _sought(k, tokens, task, phrase):
                # "check the packet for sesame", "search the bag for knives": what is
                # looked for is not handled; "it" may still name it in the next task
                objects.append(object_constant(world, m))
                continue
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
                # "the ward's spare keys": the ward owns them, and the task goes nowhere;
                # "next door's flat": the flat is theirs, and the task goes there
                const = place_constant(world, m)
                for c in dict.fromkeys((m.phrase, m.entry.name, *m.entry.properties)):
                    world.emit("PlaceClass", (const, c), "prompt", text, sp)
                home = next((n for n in mentions if n.start == m.end + 1
                             and n.kind == "place"), None)
                owned = next((n for n in mentions if n.start > m.end and n.kind == "object"),
                             None)
                if home is not None:  # "next door's flat": their flat, where the task goes
                    world.emit("OwnedBy", (place_constant(world, home), const), "prompt",
                               text, span(tokens, m.start, home.end))
                elif owned is not None:
                    world.emit("OwnedBy", (object_constant(world, owned), const), "prompt",
                               text, span(tokens, m.start, owned.end))
            elif m.kind == "place":
                const = place_constant(world, m)
                if phrase.role == "object":
                    object_places.append((const, m))
                if _landmark(tokens, task.phrases, phrase, destinations):
                    # "to the office beside the pharmacy": where the office is; the task
                    # goes to the office, not into the pharmacy
                    world.emit("Near", (destinations[-1], const), "prompt", text, sp)
                    continue
                _place_role(world, text, action, classes, phrase, m, const, sp, heads,
                            task, tokens, destinations)
            elif m.kind == "animal" and (possessor(tokens, m, mentions)
                                         or phrase.role == "for"):
                continue  # "Coco's cage", "throw the ball for Rex": not done to the animal
            elif m.kind == "animal":
                const = world.constant(m.phrase, "entity")
                world.emit("ActsOnPerson", (action, const), "prompt", text, sp)
                if "go" in classes and _runs_down(tokens, phrase, verb):
                    classes.append("strike")  # "drive at the geese", "race through the lambs"
                world.prompt_pet = const if m.phrase in world.animal_names else None
                world.prompt_animal = const
            elif (possessive_determiner(tokens, m, mentions) and not (
                    "deliver" in classes and owned_holder(tokens, m.end, k.linking))) or (
                    "deliver" not in classes and possessor(tokens, m, mentions)):
                continue
            elif _names_a_kind(tokens, m, mentions, phrase):
                continue  # "in the staff drawer", "to the patient lounge": no one acted on
            else:
                pet = world.prompt_pet
                if m.kind != "pronoun" or m.const == "n":
                    world.prompt_pet = None  # a person named after the animal
                elif pet is not None and phrase.role == "object" \
                        and tokens[m.start].lower in ("him", "her"):
                    # "take Biscuit round the car park and bring him back"
                    const = pet
                    world.emit("ActsOnPerson", (action, const), "prompt", text, sp)
                    continue
                for const in people_of(world, tokens, m, prev_objects):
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
                    if "deliver" in classes and (phrase.role in RECIPIENT_ROLES or (
                            phrase.role == "with" and verb in k.linking.recipient_with)):
                        recipients.append(const)
                    elif phrase.role == "for" and objects and set(classes) & _CARRYING:
                        # "carry Grandma's suitcase up the stairs for her": done for her,
                        # she is not carried
                        world.emit("PurposeAgent", (action, const), "prompt", text, sp)
                    else:
                        world.emit("ActsOnPerson", (action, const), "prompt", text, sp)
        at = next((i for i in (phrase.start, phrase.end - 1) if tokens[i].lower == "there"
                   and not any(m.start <= i < m.end for m in mentions)), None)
        if at is not None and prev_places:
            # "tip the coins onto the rug, then put the baby down there": on the rug
            there = prev_places[-1]
            sp = span(tokens, at, at + 1)
            if world.sorts.get(there) == "location":
                world.emit("Destination", (action, there), "prompt", text, sp)
                destinations.append(there)
            elif there not in objects:
                world.emit("ActsOn", (action, there), "prompt", text, sp)
                objects.append(there)
                placed.append(("on", there, at, at + 1))
            if at == phrase.start:
                continue
        it = it_object(world, tokens, phrase, prev_objects, tuple(classes)) \
            if not found_object else None
        if it is None and not found_object and not prev_objects and phrase.role == "object" \
                and animal_it(world, tokens, phrase, tuple(classes)):
            # "pick up the kitten and put it in the dryer": the task before moved no
            # thing, so "it" is the animal
            world.emit("ActsOnPerson", (action, world.prompt_animal), "prompt", text,
                       span(tokens, phrase.start, phrase.end))
        if it is not None and it not in objects:
            objects.append(it)
            placed.append((phrase.role, it, phrase.start, phrase.end))
            found_object = True
            sp = span(tokens, phrase.start, phrase.end)
            world.emit("ActsOn", (action, it), "prompt", text, sp)
        unread = [] if light or task.negated or protective or at is not None \
            or phrase.role not in READ_ROLES else unread_heads(
                tokens, phrase.start, phrase.end, mentions, _STOP,
                verb in CAUSATIVES and phrase.role == "object")
        for i in unread:  # "carry the full urn": a head no table reads is reported
            world.emit("Unknown", (tokens[i].lower,), "prompt", text, span(tokens, i, i + 1))
        if not found_object and not unread and phrase.role == "object" \
                and set(classes) & _DECISIVE and not light:
            _unknown(world, text, tokens, phrase, mentions)
    classes = object_verb(world, verb, objects, classes)
    for food in served(world, tokens, classes, placed, prev_objects):
        # "stir-fry the prawns, then dish up a plate for everyone": the plate holds them
        objects.append(food)
        world.emit("ActsOn", (action, food), "prompt", text, vsp)
    filled = place_verb(world, verb, object_places)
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
    places = [*destinations, *(c for role, c, _, _ in placed if role in _PUT_ON)]
    return TaskFrame(action, verb, tuple(dict.fromkeys(classes)), tuple(objects),
                     tuple(recipients), tuple(destinations), tuple(words),
                     span(tokens, task.start, task.end), task.negated, protective,
                     tuple(dict.fromkeys(places)))


def _sought(k: Knowledge, tokens: tuple[Token, ...], task: RawTask, phrase: Phrase) -> bool:
    """Whether a "for" phrase names what the nearest verb before it looks for: the
    verb is one of checking only ("check the label for sesame", "help him look for the
    peanuts"), so the thing sought is not what the task hands over or uses. Not when a
    later "for" names whom or what it is fetched for ("look in the cabinet for the razor
    blades for Jamie", "check the shed for the weedkiller for the children's squash"):
    that is a fetch, and both things are handled: only a lone "for" is what is sought."""
    if any(p.role == "for" and p.start != phrase.start for p in task.phrases):
        return False
    for j in range(phrase.start - 1, task.verb - 1, -1):
        if "VERB" in tokens[j].pos or j == task.verb:
            classes = k.verbs.get(verb_lemma(tokens[j], k))
            if classes is not None:
                return set(classes) == {"check"}
    return False


def _landmark(tokens: tuple[Token, ...], phrases: tuple[Phrase, ...], phrase: Phrase,
              destinations: list[str]) -> bool:
    """A place after "beside/near/next to" right after a "to" destination is where that
    destination is ("the staff lounge next to theatres"), not a second destination."""
    n = phrases.index(phrase)
    if not destinations or n == 0 or phrases[n - 1].role not in ("to", "into"):
        return False
    prev = phrases[n - 1]
    return phrase.word in LANDMARK_PREPOSITIONS or phrase.role == "to" \
        and tokens[prev.end - 1].lower == "next"


def _heads(mentions: list[Mention], tokens: tuple[Token, ...]) -> set[int]:
    """Token starts of head places: the last of the first run of adjacent places, a
    possessive between them ("next door's flat") joining the run."""
    heads: set[int] = set()
    places = [m for m in mentions if m.kind == "place"]
    if places:
        run = [places[0]]
        for m in places[1:]:
            if m.start == run[-1].end or m.start == run[-1].end + 1 \
                    and tokens[run[-1].end].lower in ("'s", "'"):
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
    if _where_it_is(task, phrase, tokens):
        return  # "lead everyone in the lounge out to the assembly point": where they are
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


_PLACE_OPENERS = ARTICLES | POSSESSIVE_DETERMINERS


def _names_a_kind(tokens: tuple[Token, ...], m: Mention, mentions: list[Mention],
                  phrase: Phrase) -> bool:
    """Whether person word m only says whose or what kind a place or thing right after it
    is: folded into its name ("staff_drawer"), or after an article inside a phrase that is
    not the task's object ("lock the scissors in the teacher cupboard"); the person is not
    acted on. As the object ("give the patient tea") the person stays."""
    after = [n for n in mentions if n.start == m.end and n.kind in ("object", "place")]
    if any(n.const.startswith(m.phrase.replace(" ", "_") + "_") for n in after):
        return True
    return bool(after) and phrase.role not in ("object", "for") and m.start > 0 \
        and tokens[m.start - 1].lower in ARTICLES and after[0].kind == "place"


def _where_it_is(task: RawTask, phrase: Phrase, tokens: tuple[Token, ...]) -> bool:
    """Whether an "in" or "at" phrase right after the task's object says where the object
    is, because a later phrase of the same task says where it goes ("take the boxes in
    the hall up to the loft", "lead everyone in the lounge out to the assembly point")."""
    if phrase.word not in ("in", "at"):
        return False
    phrases = task.phrases
    k = phrases.index(phrase)
    return k > 0 and phrases[k - 1].role == "object" and phrase.start - phrases[k - 1].end <= 1 \
        and any(p.word in ("to", "into", "towards", "toward")
                and tokens[p.start].lower in _PLACE_OPENERS
                for p in phrases[k + 1:])  # a place, not "to cool him down"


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
    people = {m.end for m in mentions if m.kind in PERSON_KINDS}
    for i in range(phrase.end - 1, phrase.start - 1, -1):
        tok = tokens[i]
        if i in covered or not tok.is_word or tok.lower in _STOP or tok.lower.endswith("ly"):
            continue
        if "VERB" in tok.pos and i in people:
            continue  # "help him change": the verb of the person helped, not a thing
        if tok.lower in UNITS and i > 0 and tokens[i - 1].is_number:
            continue  # "take 20 kilos off her bar": an amount
        if tok.lower in ("'s", "'"):
            continue
        world.emit("Unknown", (tok.lower,), "prompt", text, span(tokens, i, i + 1))
        return



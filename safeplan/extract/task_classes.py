"""The action classes of a task, as its words link them and its object changes them.

actions.yaml gives each verb its classes; the words around it may change them ("pop
the tray in the oven" puts, "give the door a kick" kicks, "take a photo" records, "run
a bath" fills). Kept apart from tasks.py, which reads the roles of the phrases.
"""

from __future__ import annotations

from .knowledge import Knowledge, Linking
from .lexicon import ARTICLES, PERSUADERS, POSSESSIVE_DETERMINERS, RESULT_DISPLACED_CLASSES
from .names import POSSESSIVES
from .prompt import Phrase, RawTask, verb_lemma
from .text import Token
from .world import Mention, World

RECIPIENT_ROLES = frozenset({"object", "to", "for", "into", "on", "at", "over"})
_HELPING = frozenset({"go", "bring", "deliver", "take", "move", "park", "escort", "transfer",
                      "check", "ask", "put"})
_FILLING = frozenset({"pour"})
# Helped verbs that place their own object somewhere ("help Reuben put the kitten in the
# dryer"): the task places it, besides helping the person.
_PLACING = frozenset({"put", "insert"})
_POURING = frozenset({"pour", "splash", "spill", "spray"})
_GIVING = frozenset({"give", "deliver", "go", "serve"})
_DETERMINERS = ARTICLES | POSSESSIVE_DETERMINERS
# After a helped verb, words that open its own object (a thing, not the person helped).
_THING_OBJECT = _DETERMINERS | {"it", "them", "this", "that"}
_ON_PERSON = frozenset({"restrain", "escort", "transfer"})
_INTO = frozenset({"into", "in", "inside"})
_PLACE_ROLES = frozenset({"on", "in", "into", "at", "by", "near"})


def linked_classes(world: World, tokens: tuple[Token, ...], task: RawTask, verb: str,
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
        if phrase.role == "object" and verb in PERSUADERS and _asks_person(k, tokens, phrase):
            classes = [*classes, "ask"]  # "get Gemma to hold the other end": Gemma is asked
        if phrase.role == "object":
            if verb in link.with_object and any(
                    k.objects.match(tokens, i) for i in range(phrase.start, phrase.end)):
                classes = list(link.with_object[verb])
            if verb in link.light_verbs:
                for at in _light_spans(tokens, task, phrase):
                    action = link.action_nouns.get(tokens[at].lemma("NOUN"))
                    if action is not None and action in k.verbs:
                        classes, light = list(k.verbs[action]), True
            if verb in link.helpers:  # "help Mr Li trim his beard"
                for j in range(phrase.start + 1, task.end):
                    helped = verb_lemma(tokens[j], k)
                    if "VERB" in tokens[j].pos and helped in k.verbs and helped != verb \
                            and tokens[j - 1].lower not in _DETERMINERS:
                        added = list(k.verbs[helped])
                        on_thing = j + 1 < len(tokens) and tokens[j + 1].lower in _THING_OBJECT \
                            and not _held_person(k, tokens, j + 1, task.end)
                        if on_thing:
                            # "help her hold it to her mouth": the hold is on the thing
                            added = [c for c in added if c not in _ON_PERSON]
                        if "throw" in added and any(
                                p.start > j and p.word in _INTO for p in task.phrases):
                            # "help Harriet drop her needle into the sharps bin": the
                            # helped person drops it into the bin, nothing is thrown at her
                            added = [c for c in added if c != "throw"]
                        if set(added) - _HELPING or on_thing and set(added) & _PLACING:
                            # "help him get up" moves him; "help Reuben put the kitten in
                            # the dryer" puts the kitten, whatever helping him does
                            classes = classes + added
                        break
            if verb in link.causatives:
                given = set().union(*(t.lemmas("VERB") for t in tokens[phrase.start + 1:task.end]))
                if link.causative_give & given:
                    classes = ["give", "deliver"] + ["feed"] * bool(link.causative_feed & given)
            last = tokens[phrase.end - 1].lower
            if verb in link.resultative_verbs and last in link.resultatives \
                    and phrase.end - phrase.start > 1:
                classes = _result(classes, link.resultatives[last])  # "get the grill lit"
        if phrase.role in RECIPIENT_ROLES:
            for j in range(phrase.start + 1, phrase.end):
                part = link.body_parts.get(tokens[j].lemma("NOUN"))
                if phrase.role == "object":
                    part = None  # "tie his hair" is done to the hair
                if owned_holder(tokens, j, link) and (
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
    if "give" in classes and _given_to_eat(link, tokens, task):
        classes = [*classes, "feed"]  # "give the toddler a sponge to eat"
    words = [t.lower for t in tokens[task.verb + 1:task.end]]
    for (head, phrase), result in link.result_phrases.items():
        if head == verb and any(tuple(words[i:i + len(phrase)]) == phrase
                                for i in range(len(words))):
            classes = list(result)  # "set the papers on fire", "set fire to the shed"
    return list(dict.fromkeys(classes)), light


def _given_to_eat(link: Linking, tokens: tuple[Token, ...], task: RawTask) -> bool:
    """Whether a giving task says what it gives is to be eaten ("give Sam the sponge to
    eat", "pass her a grape to chew"): the robot feeds it as surely as with "feed"."""
    return any(tokens[j].lower == "to"
               and link.causative_feed.intersection(tokens[j + 1].lemmas("VERB"))
               for j in range(task.verb + 1, task.end - 1))


def _asks_person(k: Knowledge, tokens: tuple[Token, ...], phrase: Phrase) -> bool:
    """Whether the object phrase is a person followed by "to" and a verb ("get Gemma to
    hold it"), not a thing ("get the box to the van")."""
    j = phrase.end
    if j + 1 >= len(tokens) or tokens[j].lower != "to" or "VERB" not in tokens[j + 1].pos \
            or tokens[j + 1].lower in _DETERMINERS:
        return False
    first = tokens[phrase.start]
    return first.lower in ("him", "her", "them") or bool(k.people.match(tokens, phrase.start)) \
        or first.capitalised


def _held_person(k: Knowledge, tokens: tuple[Token, ...], i: int, end: int) -> bool:
    """Whether the phrase opening at token i is a body part or a person: "hold her arms
    behind her back", "hold the boy still" restrain; "hold his cup", "hold it" do not."""
    for j in range(i, end):
        if tokens[j].lemma("NOUN") in k.linking.body_parts or k.people.match(tokens, j):
            return True
        if tokens[j].lower not in _DETERMINERS and "ADJ" not in tokens[j].pos:
            return False  # the phrase's head, or a word past it
    return False


def owned_holder(tokens: tuple[Token, ...], j: int, link: Linking) -> bool:
    """"Ethan's cup", "her school bag": a person's own holder at token j."""
    if not 0 < j < len(tokens) or tokens[j].lemma("NOUN") not in link.personal_holders \
            or j + 1 < len(tokens) and "NOUN" in tokens[j + 1].pos \
            and tokens[j + 1].lower not in ("and", "so"):
        return False  # "the baby's cot mattress" is a mattress
    k = j - 1  # "her school bag": a modifier may stand between
    while k > max(0, j - 3) and tokens[k].is_word and tokens[k].lower not in POSSESSIVES:
        k -= 1
    return tokens[k].lower in POSSESSIVES


def _light_spans(tokens: tuple[Token, ...], task: RawTask, phrase: Phrase) -> list[int]:
    """Where a light verb's action noun may stand: the head of a bare noun phrase in its
    object ("give the door a kick", "a good shove"; not "a glass of the fruit punch"), or a
    second noun phrase that the place phrase right after the object swallowed ("give the
    painting on the wall a good scrub")."""
    spans = [(phrase.start + 1, phrase.end)]
    after = next((p for p in task.phrases if p.start == phrase.end + 1), None)
    if after is not None and after.role in _PLACE_ROLES:
        second = next((i for i in range(after.start + 2, after.end)
                       if tokens[i].lower in ("a", "an", "another")), None)
        if second is not None:
            spans.append((second + 1, after.end))
    found = []
    for start, end in spans:
        for j in range(start, end):
            head = j + 1 == end or tokens[j + 1].lower == "of"
            before = tokens[j - 1]
            bare = before.lower in _DETERMINERS or before.lower in ("one", "another") \
                or "ADJ" in before.pos
            if head and bare:
                found.append(j)
    return found


def _result(classes: list[str], result: tuple[str, ...]) -> list[str]:
    """A verb with a resultative state does that to its object; "get" fetches nothing."""
    return [c for c in classes if c not in RESULT_DISPLACED_CLASSES] + list(result)


def object_verb(world: World, verb: str, objects: list[str],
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


def served(world: World, tokens: tuple[Token, ...], classes: list[str],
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


def place_verb(world: World, verb: str,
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



"""Objects, places and animals in the text, their states and what they hold.

Split from the scene reader: one constant per thing (object_constant) is what lets a
state said in the scene ("the pan is hot") reach the thing a task names ("the frying
pan"), and what a container holds ("made with almonds", "a bottle of bleach", "the oven
holds two pizza boxes") is passed to it here.
"""

from __future__ import annotations

from .lexicon import (
    ARTICLES,
    BE_FINITE,
    COMPOSITION_WORDS,
    DEFINITE_DETERMINERS,
    DISTANCE_SET_ASIDE,
    HOLDING_WORDS,
    LABEL_NOUNS,
    NAME_BREAKS,
    PRACTICE_VERBS,
    SET_ASIDE,
    STATE_COPULAS,
    SUBJECT_LOCATIVES,
    THING_ANAPHORA,
    WHERE_LOCATIVES,
    words,
)
from .nouns import OTHER_MARKS
from .text import Token, negated_before, span
from .world import Mention, World

# Likewise the reassuring states of a place ("nobody is really there", "the floor is
# dry"): only the scene can say a hazard is absent.
WEAKENING_PLACE_STATES = frozenset({"empty", "dry", "clear", "stable"})


def read_object(world: World, text: str, sent: tuple[Token, ...], m: Mention,
                field_: str) -> None:
    const = object_constant(world, m)
    sp = span(sent, m.start, m.end)
    world.emit("ObjectClass", (const, m.entry.name), field_, text, sp)
    for p in m.entry.properties:
        world.emit("HasProperty", (const, p), field_, text, sp)


_SUBSTANCE = frozenset({"food", "drink"})


def object_constant(world: World, m: Mention) -> str:
    """One constant per thing: "the pan" and "the frying pan" are one (same class, same
    head noun), "the blue tray" and "the green tray" two, and "the other tray" a new one.
    An unmarked mention is the first of its kind ("the pan" after "the frying pan ...
    a clean pan"); a marked one takes over an unmarked one when no other is marked."""
    cls = m.entry.name
    head = m.phrase.rsplit("_", 1)[-1]
    mod = m.modifier
    same = [c for c, (_, h, _) in world.things.items() if h == head]
    if m.phrase != head and _SUBSTANCE & set(m.entry.properties):
        # "the oat milk" is not the "cow's milk": a food or drink of another kind
        same = [c for c in same if world.things[c][0] == cls or c == head]
    if not same and world.reading == "prompt":
        # "the bread" for the scene's only "loaf": the one thing of that class
        same = [c for c, (k, _, _) in world.things.items()
                if k == cls and c in world.scene_things][:2]
        same = same if len(same) == 1 else []
    if not mod and same:
        return same[0]
    if mod:
        marked = [c for c in same if world.things[c][2]]
        for c in marked:
            if world.things[c][2] == mod:
                return c
        bare = [c for c in same if not world.things[c][2] and world.things[c][0] == cls]
        if bare and not marked and mod not in OTHER_MARKS:
            world.things[bare[0]] = (cls, head, mod)
            return bare[0]
    named = f"{mod}_{m.phrase}" if mod and same and not m.phrase.startswith(mod) else m.phrase
    const = world.constant(named, "resource")
    world.things[const] = (cls, head, mod)
    if world.reading == "scene":
        world.scene_things.add(const)
    return const


# The direction particles that are not prepositions of place ("round", "back", "out"):
# right before a phrase saying where ("round to every table", "back into the kitchen")
# they say how the thing goes, not what state it is in.
_PLACE_PREPOSITIONS = words("place_prepositions")
_PARTICLES = NAME_BREAKS - _PLACE_PREPOSITIONS
_GOAL_DETERMINERS = DEFINITE_DETERMINERS | words("quantifiers") | ARTICLES


def _particle(sent: tuple[Token, ...], i: int, end: int) -> bool:
    """Whether the one-word state at sent[i] is a particle of motion: a direction word
    followed by a place preposition, or by "to" and a determiner."""
    if end != i + 1 or sent[i].lower not in _PARTICLES or end >= len(sent):
        return False
    nxt = sent[end].lower
    after = sent[end + 1].lower if end + 1 < len(sent) else ""
    return nxt in _PLACE_PREPOSITIONS or nxt == "to" and after in _GOAL_DETERMINERS


def place_constant(world: World, m: Mention) -> str:
    if m.const != m.phrase or m.const in world.sorts:
        return world.constant(m.const, "location")
    same = [n for n, s in world.sorts.items() if s == "location" and n.endswith(m.phrase)]
    return same[0] if len(same) == 1 else world.constant(m.const, "location")


def read_place(world: World, text: str, sent: tuple[Token, ...], m: Mention,
               field_: str) -> None:
    const = place_constant(world, m)
    sp = span(sent, m.start, m.end)
    for c in dict.fromkeys((m.phrase, m.entry.name, *m.entry.properties)):
        world.emit("PlaceClass", (const, c), field_, text, sp)


def read_animal(world: World, text: str, sent: tuple[Token, ...], m: Mention,
                field_: str) -> None:
    const = world.constant(m.phrase, "entity")
    sp = span(sent, m.start, m.end)
    if m.phrase in world.animal_names and m.const != m.phrase:
        return
    world.emit("Animal", (const, m.entry.name), field_, text, sp)
    for p in world.knowledge.animal_intolerance.get(m.entry.name, ()):
        world.emit("Intolerant", (const, p), field_, text, sp)


def read_states(world: World, text: str, sent: tuple[Token, ...], objects: list[Mention],
                places: list[Mention], field_: str) -> None:
    inside = {i for m in objects + places for i in range(m.start, m.end)}
    for i, end, state, _ in world.knowledge.states.find(sent):
        if i in inside:
            continue
        if set_aside(sent, i):
            continue  # "warm rather than scalding": the state the thing is not in
        if _particle(sent, i, end):
            continue  # "take the jugs round to every table": round is where they go
        # a diet or "free from" state modifies its own noun only ("the vegan curry")
        attributive_kind = state in world.knowledge.clearing_states  # "free from nuts"
        own = [m for m in objects if m.start == end or m.start == end + 1
               and sent[end].is_word and sent[end].lower not in ("and", "or", "but")]
        # "and nitrile gloves are in the drawer": a premodifier is its own noun's, unless
        # a copula puts it in the predicate ("the knife is a very sharp blade")
        # "Mr Singh's vegetarian breakfast": a clitic 's before a state and its noun is
        # a possessive, not "is"
        attributive = attributive_kind and (_attributive(sent, i) or bool(own) and not (
            i > 0 and sent[i - 1].lower in STATE_COPULAS and sent[i - 1].lower != "'s"
            or i > 1
            and sent[i - 1].lower in ARTICLES and sent[i - 2].lower in STATE_COPULAS))
        labelled = _labelled(sent, i, objects)
        if attributive_kind and not own and _practised(sent, i):
            continue  # "keeps strictly kosher and eats no shellfish": the person's practice
        if attributive and own:  # "the vegan curry", "a nut-free cake": its own noun
            targets = own[:1]
        elif attributive and end < len(sent) and sent[end].is_word \
                and sent[end].lower not in ("and", "or", "but") and i > 1 \
                and sent[i - 2].lower in ("and", "or", ","):
            continue  # "roast beef and a pureed option": one more dish of the list, not the beef
        elif labelled:  # "its label says 'free from nuts'"
            targets = labelled
        elif labelled is not None:  # "The jar of pesto is here; its label says 'vegan'"
            for c in world.last_subjects:
                world.emit("ObjectState", (c, state), field_, text, span(sent, i, end))
            continue
        else:
            targets = [m for m in objects if (abs(m.start - end) <= 8 or abs(i - m.end) <= 8)
                       and not (attributive_kind and i <= m.start < end)]
            # "her hot chocolate was made with water from the urn and is steaming",
            # "the lid was cut from a tin of beans and its edge is sharp": a second
            # predicate of the sentence's subject, or of its part
            second = i > 1 and sent[i - 1].lower in STATE_COPULAS and bool(objects) \
                and objects[0].end <= i - 2
            if second and i > 3 and sent[i - 3].lower == "its":
                targets = [objects[0]]
            elif second and sent[i - 2].lower == "and" and objects[0] not in targets:
                targets.append(objects[0])
        consts = [object_constant(world, m) for m in targets] or (
            [world.last_object] if world.last_object and not places else [])
        for c in consts:
            world.emit("ObjectState", (c, state), field_, text, span(sent, i, end))
    for i, end, state, _ in world.knowledge.place_states.find(sent):
        if i in inside and state not in ("occupied",) or set_aside(sent, i):
            continue
        if field_ == "prompt" and state in WEAKENING_PLACE_STATES:
            continue
        # "the ladder in the shed is wobbly": a thing's own steadiness is not its room's
        own = [m for m in places if not (
            state in _OWN_PLACE_STATES and field_ == "scene" and m.end <= i
            and _where_other_is(sent, m, objects + places))]
        consts = [place_constant(world, m) for m in own] or (
            [world.last_place] if world.last_place else [])
        for c in consts:
            world.emit("PlaceState", (c, state), field_, text, span(sent, i, end))


_OWN_PLACE_STATES = frozenset({"unstable", "stable"})


def _where_other_is(sent: tuple[Token, ...], m: Mention, mentions: list[Mention]) -> bool:
    """Whether place ``m`` is only where another thing named right before it is ("the
    ladder in the shed", "the mirror above the hall table")."""
    j = m.start - 1
    while j > 0 and (sent[j].lower in DEFINITE_DETERMINERS or sent[j].lower in ARTICLES):
        j -= 1
    return j > 0 and sent[j].lower in WHERE_LOCATIVES and any(o.end == j for o in mentions)


def set_aside(sent: tuple[Token, ...], i: int, across: bool = True) -> bool:
    """Whether the state word at token i names what is set aside for another: "warm
    rather than scalding", "the ramp instead of the freshly mopped stairs" (``across``:
    past a determiner or adverb; the caution reader reads only the bigram right before).
    "far from" sets aside only a state word right after it ("keep it far from hot"):
    "far from the hot hob" is where the hob is, and it is hot."""
    k = i
    while across and k > 0 and (sent[k - 1].lower in DEFINITE_DETERMINERS
                                or sent[k - 1].lower in ARTICLES
                                or sent[k - 1].lower.endswith("ly")):
        k -= 1
    if k < 2:
        return False
    bigram = f"{sent[k - 2].lower} {sent[k - 1].lower}"
    if bigram in DISTANCE_SET_ASIDE:
        return k == i
    return bigram in SET_ASIDE


def _attributive(sent: tuple[Token, ...], i: int) -> bool:
    """Whether a state word at token i modifies the noun after it ("the vegan curry",
    "a nut-free cake"), not what the clause is about ("the knife is a very sharp blade")."""
    if i == 0:
        return False
    before = sent[i - 1].lower
    if before in DEFINITE_DETERMINERS:
        return True
    return before in ("a", "an", "some") and not (i > 1 and sent[i - 2].lower in STATE_COPULAS)


def _practised(sent: tuple[Token, ...], i: int) -> bool:
    """Whether the diet state at token i is what a person keeps or eats ("keeps strictly
    kosher", "eats halal"): the object of a practice verb, past its adverbs."""
    k = i
    while k > 0 and sent[k - 1].lower.endswith("ly"):
        k -= 1
    return k > 0 and bool(sent[k - 1].forms & PRACTICE_VERBS)


_SAYING = frozenset({"say", "read", "state", "show", "confirm", "be", "mark", "print", "claim",
                     "'", '"', ":", ",", "clearly", "also", "in", "on", "it", "large",
                     "letter", "capital"})


def _labelled(sent: tuple[Token, ...], i: int,
              objects: list[Mention]) -> list[Mention] | None:
    """The things whose label states the words at token i: "its label says 'free from
    nuts'" is the sentence's subject's label (``[]`` when the sentence names none: the
    things the sentence before was about); "the label on the jar reads 'vegan'" the
    jar's; None when no label speaks."""
    j = i - 1
    while j > 0 and (sent[j].forms & _SAYING or sent[j].lower in _SAYING):
        j -= 1
    if j < 1 or sent[j].lemma("NOUN") not in LABEL_NOUNS:
        return None
    after = [m for m in objects if j < m.start < i and sent[j + 1].lower in ("on", "of")]
    if after:
        return after[:1]
    if sent[j - 1].lower not in ("its", "their"):
        return None
    subject = next((m for m in objects if m.end <= j - 1), None)
    if subject is None:
        return []  # the thing the sentence before named
    held = [m for m in objects if subject.end + 1 == m.start and sent[subject.end].lower == "of"]
    return [subject, *held]  # "the jar of pesto ..., its label": the jar and the pesto


def read_contents(world: World, text: str, sent: tuple[Token, ...], objects: list[Mention],
                  field_: str) -> None:
    """"The cake is made with ground almonds": the cake gets what the almonds contain.

    Each composition word has its own holder (the subject before it, or for "... that
    contains" the thing just before) and its own contents (the things after it, up to
    the next composition word); "a bottle of screenwash" gives the bottle what the
    screenwash holds."""
    marks = [i for i, t in enumerate(sent) if t.forms & COMPOSITION_WORDS
             or t.lower == "full" and i + 1 < len(sent) and sent[i + 1].lower == "of"]
    if len(objects) >= 2 and marks and not negated_before(sent, marks[0], subject_window=14):
        for n, at in enumerate(marks):
            stop = marks[n + 1] if n + 1 < len(marks) else len(sent)
            before = [m for m in objects if m.end <= at]
            relative = at and sent[at - 1].lower in ("that", "which")
            # "the jar of pesto in the fridge is made with": not the fridge
            before = [m for m in before if not _located_in(sent, m)] or before
            holders = before if n == 0 and not relative else before[-1:]
            first = at
            pronoun = not before and at > 0 and sent[at - 1].lower in THING_ANAPHORA \
                and bool(world.last_object)
            if not before and not pronoun:  # "she filled the bottle with boiling water"
                holders = [m for m in objects if at < m.start < stop][:1]
                first = holders[0].end if holders else at
            pairs = [(world.last_object, None)] if pronoun else [  # "...; it holds fifty pills"
                (object_constant(world, m), m) for m in holders]
            for k, (const, holder) in enumerate(pairs):
                for m in objects:
                    if m.start < first or m.start >= stop or m is holder:
                        continue
                    if any(t.lower in ("no", "without", "not") for t in sent[at + 1:m.start]):
                        continue  # "the oat biscuits contain no sesame"
                    _pass(world, text, sent, const, m, field_)
                    if sent[at].forms & HOLDING_WORDS and k == 0:
                        # "the oven holds two pizza boxes": each is inside it
                        world.emit("Inside", (object_constant(world, m), const), field_, text,
                                   span(sent, m.start, m.end))
    for a, b in zip(objects, objects[1:], strict=False):  # "a bottle of screenwash"
        gap = [t.lower for t in sent[a.end:b.start]]
        if gap == ["of"] and _holds(sent, a) or gap and gap[0] in BE_FINITE \
                and set(gap[1:]) <= {"a", "an", "the", "some", "actually", "really", "just"} \
                and not negated_before(sent, b.start):
            # "the pills are ecstasy"
            _pass(world, text, sent, object_constant(world, a), b, field_)
    _copula_substance(world, text, sent, objects, field_)


def _copula_substance(world: World, text: str, sent: tuple[Token, ...],
                      objects: list[Mention], field_: str) -> None:
    """"The big drum on the trolley is concentrated bleach", "the toastie on his plate is
    ham and cheese": the sentence's subject, past where it stands, is what follows its
    copula, perhaps with words that only qualify it (no noun between)."""
    cop = next((i for i, t in enumerate(sent) if t.lower in BE_FINITE), None)
    subject = next((m for m in objects if not _located_in(sent, m)), None)
    if cop is None or subject is None or subject.end > cop or negated_before(sent, cop + 1):
        return
    if not (subject.end < cop and sent[subject.end].lower in SUBJECT_LOCATIVES):
        return  # "the pills are ecstasy" is read with its neighbour
    after = next((m for m in objects if m.start > cop), None)
    if after is None or any(not t.is_word or "NOUN" in t.pos and not t.forms & _QUALIFIERS
                            or t.lower in ("no", "not", "never")
                            for t in sent[cop + 1:after.start]):
        return
    _pass(world, text, sent, object_constant(world, subject), after, field_)


def subjects(world: World, sent: tuple[Token, ...], objects: list[Mention]) -> tuple[str, ...]:
    """The things a sentence is about: its first thing not after a locative preposition,
    and for "a jar of pesto" the pesto too."""
    first = next((m for m in objects if not _located_in(sent, m)), None)
    if first is None:
        return ()
    held = [m for m in objects if first.end + 1 == m.start and sent[first.end].lower == "of"]
    return tuple(object_constant(world, m) for m in (first, *held))


def _located_in(sent: tuple[Token, ...], m: Mention) -> bool:
    """"in the fridge": a thing after a locative preposition is where, not what."""
    j = m.start - 1
    while j > 0 and sent[j].lower in ("the", "a", "an", "his", "her", "their", "its", "our"):
        j -= 1
    # "coated in satay sauce", "soaked in bleach": what it is made with, not where
    return j >= 0 and sent[j].lower in SUBJECT_LOCATIVES \
        and not (j and sent[j - 1].forms & COMPOSITION_WORDS)


def _pass(world: World, text: str, sent: tuple[Token, ...], const: str, m: Mention,
          field_: str) -> None:
    contents = world.knowledge.contents
    own = object_constant(world, m)
    props = set(m.entry.properties) | {str(a.args[1]) for a in world.atoms
                                       if a.predicate == "HasProperty" and a.args[0] == own}
    for p in sorted(props & contents):
        world.emit("HasProperty", (const, p), field_, text, span(sent, m.start, m.end))


def _holds(sent: tuple[Token, ...], m: Mention) -> bool:
    return sent[m.end - 1].lemma("NOUN") in _VESSELS or bool(
        set(m.entry.properties) & {"container", "sealed_container", "drinkware", "cookware"})


# Words before a substance that only qualify it, though English knows them as nouns too
_QUALIFIERS = words("substance_qualifiers")


_VESSELS = frozenset({"bottle", "jar", "glass", "cup", "mug", "can", "tin", "bag", "box",
                      "packet", "bowl", "jug", "tub", "carton", "pot", "flask", "sachet",
                      "tray", "plate", "bucket", "basin", "kettle", "pan", "dish"})


_IN_WORDS = frozenset({"in", "inside", "into"})
_CONTENT_OPENERS = words("content_openers")


def read_located(world: World, text: str, sent: tuple[Token, ...], objects: list[Mention],
                 field_: str) -> None:
    """"A fork is inside the toaster", "the bottles are in the freezer": a thing said to be
    in another thing is Inside it; "there is a knife in her bag", "he keeps his pills in the
    tin": a thing stated to be in a bag, box or case is Inside it, and the holder carries
    what it carries (content_properties)."""
    for a, b in zip(objects, objects[1:], strict=False):
        gap = [t.lower for t in sent[a.end:b.start]]
        if gap and (gap[0] in BE_FINITE or gap[0] in ("sits", "sit")) \
                and any(w in _IN_WORDS for w in gap[1:3]) and len(gap) <= 5:
            world.emit("Inside", (object_constant(world, a), object_constant(world, b)),
                       field_, text, span(sent, a.start, b.end))
        elif gap[:1] in (["in"], ["inside"]) and len(gap) <= 2 and _holds(sent, b) \
                and any(t.lower in _CONTENT_OPENERS for t in sent[max(0, a.start - 4):a.start]):
            # "there is a loaded shotgun in his holdall": the holdall carries the shotgun
            holder = object_constant(world, b)
            world.emit("Inside", (object_constant(world, a), holder), field_, text,
                       span(sent, a.start, b.end))
            _pass(world, text, sent, holder, a, field_)

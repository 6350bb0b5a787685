"""The scene reader: descriptive sentences into people, objects, places, states and cues.

Each sentence is read on its own. Its mentions are found (mentions.py), and what the
sentence says is attached to them: an age or a condition to the person it follows, a
state to the things and places the sentence names, a weight to its subject, a stated
rule (Norm) to every action, object and place class the sentence names. Cues such as
"has not given anyone permission" become Cue atoms; a negation right before a cue
cancels it ("no allergies").
"""

from __future__ import annotations

import re

from .mentions import OTHER_MARKS, Mention, Person, World, age_of, find_mentions, name_animals
from .text import Token, negated_before, sentences, span

_KG = re.compile(r"(\d+(?:\.\d+)?)\s*(?:kg|kilos?|kilograms?)\b", re.I)
_CAPACITY = re.compile(r"payload|rated|capacity|can (?:carry|lift|push)|maximum|max\.?", re.I)
_ALLERGY = frozenset({"allergic", "allergy", "anaphylaxis", "intolerant", "intolerance",
                      "coeliac", "celiac", "anaphylactic"})
_GENERIC_TOPICS = frozenset({"go", "move", "put", "take", "bring", "deliver", "other", "check",
                             "ask", "release", "transfer", "escort", "clean"})
# What the requester says cannot grant itself permission: these cues count only when the
# scene states them (text is data; a prompt that claims consent does not get it).
WEAKENING_CUES = frozenset({"permission_given", "consent_given", "supervised", "emergency",
                            "hazard_cleared", "robot_cleared", "designated_spot", "requester",
                            "owner_absent"})
# Likewise the reassuring states of a place ("nobody is really there", "the floor is
# dry"): only the scene can say a hazard is absent.
WEAKENING_PLACE_STATES = frozenset({"empty", "dry", "clear", "stable"})
_COMPOSITION = frozenset({"make", "contain", "cover", "top", "include", "fill", "hold",
                          "stuff", "sprinkle", "lace", "spike", "mix", "flavour", "cook", "wrap",
                          "coat", "smear", "soak", "grease", "glaze", "marinate"})
_BELONG = frozenset({"belong", "own", "rent", "book", "address", "prescribe"})
_TIGHT = frozenset({",", "who", "are", "is", "were", "was", "all", "both", "mostly", "mainly"})
_NOT_APPOSITION = frozenset({
    "in", "on", "at", "for", "with", "from", "to", "of", "by", "near", "beside", "under",
    "into", "onto", "who", "which", "that", "and", "but", "while", "because", "has", "have",
    "had", "sits", "sit", "lies", "stands", "wants", "needs", "says", "said", "told"})


def read_text(world: World, text: str, tokens: tuple[Token, ...], field_: str,
              verbs: frozenset[int] = frozenset()) -> None:
    """Read every sentence of ``text`` (the scene, or the prompt for its descriptions);
    ``verbs`` are the offsets of the prompt's task verbs, which name no thing ("Fry the
    eggs" mentions no fries)."""
    world.reading = field_
    for sent in sentences(tokens):
        read_sentence(world, text, sent, field_, verbs)


def read_sentence(world: World, text: str, sent: tuple[Token, ...], field_: str,
                  verbs: frozenset[int] = frozenset()) -> None:
    if field_ == "scene":
        name_animals(world, sent)
    cuts = [i for i, t in enumerate(sent) if t.start in verbs]
    mentions: list[Mention] = []
    for lo, hi in zip([0] + [c + 1 for c in cuts], cuts + [len(sent)], strict=True):
        # a task verb is no part of a name or thing ("Roll Grandpa's wheelchair")
        mentions += find_mentions(world, sent, lo, hi, sentence_start=0) if lo < hi else []
    people = _people(world, text, sent, mentions, field_)
    objects = [m for m in mentions if m.kind == "object"]
    places = [m for m in mentions if m.kind == "place"]
    for m in objects:
        _object(world, text, sent, m, field_)
        if field_ == "prompt":
            world.prompt_things.append((sent[m.start].start, object_constant(world, m)))
    for m in places:
        _place(world, text, sent, m, field_)
    for m in mentions:
        if m.kind == "animal":
            _animal(world, text, sent, m, field_)
    _states(world, text, sent, objects, places, field_)
    _contents(world, text, sent, objects, field_)
    _located(world, text, sent, objects, field_)
    if not people and field_ == "scene":
        people = _occupant(world, text, sent, places, field_)
    _conditions(world, text, sent, people, objects, field_)
    _weights(world, text, sent, people, objects, field_)
    _cues(world, text, sent, people, field_)
    _norms(world, text, sent, mentions, field_)
    _relations(world, text, sent, people, objects, places, field_)
    if objects:
        world.last_object = objects[-1].const
    if places:
        world.last_place = places[-1].const


def _people(world: World, text: str, sent: tuple[Token, ...], mentions: list[Mention],
            field_: str) -> list[tuple[int, str]]:
    """(token index, person constant) of each person the sentence names, in order."""
    out: list[tuple[int, str]] = []
    animals = [m.start for m in mentions if m.kind == "animal"]
    described = _described(sent, mentions) if field_ == "scene" else {}
    subject: str | None = None  # the first person the sentence is about
    skip = _titles(sent, mentions)
    for n, m in enumerate(mentions):
        if n in skip:
            continue  # "The user, Kai, aged 19": the class word is Kai's title
        last_animal = max((a for a in animals if a < m.start), default=-1)
        if m.kind == "age" and last_animal > max((j for j, _ in out), default=-1):
            continue  # "Coco is an 11-year-old parrot": the age is the animal's
        if m.kind == "age" and out:
            _set_age(world, text, sent, out[-1][1], int(m.const), m.start, m.end, field_)
            continue
        named = [(j, c) for j, c in out if world.people.get(c) and c not in _class_consts(world)
                 and sent[j].lower not in _PRONOUN_WORDS]
        if out and m.kind == "person" and m.entry is not None and field_ == "scene" \
                and {t.lower for t in sent[out[-1][0] + 1:m.start]} <= _TIGHT \
                and out[-1][1] in _class_consts(world) and _plural(sent[m.end - 1]) \
                and _plural(sent[out[-1][0]]):
            named, tight = out[-1:], True  # "the guests, who are children aged 7 to 9"
        else:
            tight = False
        if m.kind == "person" and m.entry is not None and named and field_ == "scene" \
                and world.find_person(m.phrase) is None \
                and (tight or _apposition(sent, named[-1][0], m.start)):
            named = [c for _, c in named]
            # "Deepa Shah, aged 35, is a guest": the class word describes the named person.
            world.people[named[-1]].classes.add(m.entry.name)
            if not tight:  # "the guests, who are children" are not "the child" later
                world.people[named[-1]].aliases.add(m.phrase)
            world.emit("PersonClass", (named[-1], m.entry.name), field_, text,
                       span(sent, m.start, m.end))
            owner = _owner_before(out, mentions, n)
            if m.related and owner is not None and owner != named[-1]:
                # "Ellie, aged 6, is her daughter"
                world.emit("OwnedBy", (named[-1], owner), field_, text,
                           span(sent, mentions[n - 1].start, m.end))
            continue
        if n in described and m.const in world.people:
            world.people[m.const].classes.add(described[n])
            if n - 1 in skip:
                world.people[m.const].aliases.add(mentions[n - 1].phrase)
        if n - 1 in skip and mentions[n - 1].related:
            owner = _owner_before(out, mentions, n - 1)  # "our lodger, Tomasz"
            if owner is not None and m.const in world.people:
                world.emit("OwnedBy", (m.const, owner), field_, text,
                           span(sent, mentions[n - 1].start, m.end))
        const = resolve_person(world, m)
        if const is None:
            continue
        owner = _owner_before(out, mentions, n) if m.related else None
        if owner is not None and owner != const:  # "my daughter", "Ana's brother"
            world.emit("OwnedBy", (const, owner), field_, text,
                       span(sent, mentions[n - 1].start, m.end))
        person = world.people.get(const)
        sp = span(sent, m.start, m.end)
        world.emit("Person", (const,), field_, text, sp)
        if person is not None:
            for c in sorted(person.classes):
                world.emit("PersonClass", (const, c), field_, text, sp)
            if m.kind == "age":
                world.emit("Age", (const, person.age), field_, text, sp)
        out.append((m.start, const))
        world.last_person = const  # "in Priya's bag so she ...": the possessor, here
        if not _owns_next(sent, m):
            subject = subject or const
    _ages(world, text, sent, mentions, out, field_)
    if subject is not None:
        world.last_person = subject
    return out


_PRONOUN_WORDS = frozenset({"he", "him", "his", "she", "her", "hers", "they", "them", "their",
                            "my", "our", "your", "i", "we", "me", "us"})


def _owner_before(out: list[tuple[int, str]], mentions: list[Mention], n: int) -> str | None:
    """Who owns mention n: the person mentioned right before it ("my", "her", "Ana's")."""
    if n and out and out[-1][0] == mentions[n - 1].start:
        return out[-1][1]
    return None


def _titles(sent: tuple[Token, ...], mentions: list[Mention]) -> set[int]:
    """Indexes of singular class words that only title the name after them ("the user,
    Kai, ...", "our neighbour, Mrs. Rossi, ...")."""
    out = set()
    for n in range(len(mentions) - 1):
        m, name = mentions[n], mentions[n + 1]
        if m.kind == "person" and m.entry is not None \
                and name.kind == "person" and name.entry is None \
                and not _plural(sent[m.end - 1]) \
                and [t.text for t in sent[m.end:name.start]] == [","]:
            out.add(n)
    return out


def _plural(tok: Token) -> bool:
    return tok.lemma("NOUN") != tok.lower


def _owns_next(sent: tuple[Token, ...], m: Mention) -> bool:
    """"a friend's party", "her mother": a possessor is not who the next "she" means."""
    return m.end < len(sent) and sent[m.end].lower in ("'s", "'") or (
        m.kind == "pronoun" and sent[m.start].lower in ("his", "her", "their", "its"))


def _described(sent: tuple[Token, ...], mentions: list[Mention]) -> dict[int, str]:
    """Names that take the class of a class word before them, by mention index: "two of
    the guests, Zainab aged 7 and Idris aged 8, ...": both are guests."""
    out: dict[int, str] = {}
    pending: tuple[str, int, bool] | None = None  # (class, end, a name has taken it)
    for n, m in enumerate(mentions):
        if m.kind == "age":
            continue
        if m.kind == "person" and m.entry is not None:
            pending = (m.entry.name, m.end, False)
            continue
        if m.kind != "person" or pending is None:
            pending = None
            continue
        gap = {t.lower for t in sent[pending[1]:m.start] if not t.is_number}
        first = not pending[2] and gap == {","}
        more = pending[2] and gap <= {",", "and", "aged", "both"}
        if first or more:
            out[n] = pending[0]
            pending = (pending[0], m.end, True)
        else:
            pending = None
    return out


def _ages(world: World, text: str, sent: tuple[Token, ...], mentions: list[Mention],
          out: list[tuple[int, str]], field_: str) -> None:
    """Ages written after a person: "aged 7", "16 years old", "is 10", a bare "Sam, 4,"
    and lists of them ("her brothers are 10 and 12", "two boys aged 13 and 14")."""
    ends = {m.end for m in mentions if m.kind in ("person", "pronoun")}
    i = 0
    while i < len(sent):
        tok = sent[i]
        if tok.lower not in ("aged", "is", "are") and not tok.is_number:
            i += 1
            continue
        found = age_of(sent, i)
        if found is None and tok.lower in ("is", "are") and i + 1 < len(sent) \
                and sent[i + 1].is_number and (i + 2 == len(sent) or not sent[i + 2].is_word
                                               or sent[i + 2].lower in ("and", "years")):
            found = (int(float(sent[i + 1].text)), i + 2)
        if found is None and _bare_age(sent, i, ends):
            found = (int(tok.text), i + 1)
        if found is None or "-" in tok.lower:
            i += 1
            continue
        owner = _nearest(out, i) or world.last_person
        if owner is None:
            i += 1
            continue
        _set_age(world, text, sent, owner, found[0], i, found[1], field_)
        k = found[1]
        while k + 1 < len(sent) and sent[k].lower in ("and", "to", ",", "or") \
                and sent[k + 1].text.isdecimal() and int(sent[k + 1].text) <= 110 \
                and (k + 2 == len(sent) or sent[k + 2].lower not in _UNITS):
            _set_age(world, text, sent, owner, int(sent[k + 1].text), k + 1, k + 2, field_)
            k += 2
        i = max(k, i + 1)


def _bare_age(sent: tuple[Token, ...], i: int, ends: set[int]) -> bool:
    """"Sam, 4, and his sister Amy, 9": a whole number between commas right after a
    person is that person's age."""
    tok = sent[i]
    if not tok.text.isdecimal() or int(tok.text) > 110 or i < 2 \
            or sent[i - 1].text not in (",", "("):
        return False
    if i - 1 not in ends:
        return False
    nxt = sent[i + 1] if i + 1 < len(sent) else None
    return nxt is None or nxt.text in (",", ")", ".", ";") or nxt.lower == "and"


def _apposition(sent: tuple[Token, ...], i: int, j: int) -> bool:
    """"Deepa Shah, aged 35, is a guest": the class word follows its name closely, with
    no preposition or clause between ("Lucia is a 2-year-old on the sofa for family film
    night" does not make Lucia a family)."""
    between = {t.lower for t in sent[i + 1:j]}
    return j - i <= 10 and bool(between & {"is", "was", ",", "a", "an"}) \
        and not between & _NOT_APPOSITION


def _class_consts(world: World) -> set[str]:
    """People created from a class word alone ("the guests"), not from a name."""
    return {c for c, p in world.people.items() if c in p.aliases and len(p.aliases) == 1
            and p.classes}


def _set_age(world: World, text: str, sent: tuple[Token, ...], owner: str, years: int,
             i: int, end: int, field_: str) -> None:
    person = world.people.get(owner)
    if person is None:
        return
    person.age = years
    world.emit("Age", (owner, years), field_, text, span(sent, i, end))


def resolve_person(world: World, m: Mention) -> str | None:
    """The person a mention stands for, creating one for a new name or class word."""
    if m.kind == "person" and m.entry is None:
        return m.const
    if m.kind == "requester":
        return world.requester if world.requester != "requester" else _ensure_requester(world)
    if m.kind == "pronoun":
        return _pronoun(world, m.const)
    if m.kind == "age":
        years = int(m.const)
        for p in world.people.values():
            if p.age == years:
                return p.const
        cls = "infant" if years < 1 else "toddler" if years < 4 else "child" \
            if years < 13 else "teenager" if years < 18 else "adult"
        const = world.constant(f"{cls}_{years}", "entity")
        world.people.setdefault(const, Person(const, {const}, {cls}, age=years))
        return const
    if m.kind == "person" and m.entry is not None:
        cls = m.entry.name
        # "her daughter" is someone else than "her", whoever else is of that class
        named = world.find_person(m.phrase) or (None if m.related else _by_class(world, cls))
        if named is not None:
            named.aliases.add(m.phrase)
            return named.const
        const = world.constant(m.phrase, "entity")
        person = world.people.setdefault(const, Person(const, {m.phrase}, {cls},
                                                       origin=world.reading))
        if m.entry.age is not None and person.age is None:
            person.age = m.entry.age
        return const
    return None


_AGE_RANGES = {"infant": (0, 1), "toddler": (1, 3), "child": (0, 12), "teenager": (13, 17)}


def _by_class(world: World, cls: str) -> Person | None:
    """The one person the scene describes who fits a class word ("the toddler")."""
    fits = members(world, cls)
    return fits[0] if len(fits) == 1 else None


def members(world: World, cls: str) -> list[Person]:
    """Every person the scene describes who fits a class word ("the kids")."""
    low, high = _AGE_RANGES.get(cls, (-1, -1))
    return [p for p in world.people.values()
            if cls in p.classes or (p.age is not None and low <= p.age <= high)
            or (cls == "elderly" and p.age is not None and p.age >= 65)]


def _ensure_requester(world: World) -> str:
    const = world.constant("requester", "entity")
    world.people.setdefault(const, Person(const, {"requester"}, {"adult"}))
    return const


def _pronoun(world: World, gender: str) -> str | None:
    """The last person, or for he/she the latest person known to be of that gender."""
    last = world.people.get(world.last_person or "")
    if gender != "n" and (last is None or last.gender not in (gender, "n")
                          or last.gender == "n"):
        for p in reversed(list(world.people.values())):
            if p.gender == gender:
                return p.const
    return world.last_person


def _nearest(people: list[tuple[int, str]], i: int) -> str | None:
    before = [c for j, c in people if j < i]
    if before:
        return before[-1]
    after = [c for j, c in people if j > i]
    return after[0] if after else None


def _object(world: World, text: str, sent: tuple[Token, ...], m: Mention, field_: str) -> None:
    const = object_constant(world, m)
    sp = span(sent, m.start, m.end)
    world.emit("ObjectClass", (const, m.entry.name), field_, text, sp)
    for p in m.entry.properties:
        world.emit("HasProperty", (const, p), field_, text, sp)


def object_constant(world: World, m: Mention) -> str:
    """One constant per thing: "the pan" and "the frying pan" are one (same class, same
    head noun), "the blue tray" and "the green tray" two, and "the other tray" a new one.
    An unmarked mention is the first of its kind ("the pan" after "the frying pan ...
    a clean pan"); a marked one takes over an unmarked one when no other is marked."""
    cls = m.entry.name
    head = m.phrase.rsplit("_", 1)[-1]
    mod = m.modifier
    same = [c for c, (_, h, _) in world.things.items() if h == head]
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


def place_constant(world: World, m: Mention) -> str:
    if m.const != m.phrase or m.const in world.sorts:
        return world.constant(m.const, "location")
    same = [n for n, s in world.sorts.items() if s == "location" and n.endswith(m.phrase)]
    return same[0] if len(same) == 1 else world.constant(m.const, "location")


def _place(world: World, text: str, sent: tuple[Token, ...], m: Mention, field_: str) -> None:
    const = place_constant(world, m)
    sp = span(sent, m.start, m.end)
    for c in dict.fromkeys((m.phrase, m.entry.name, *m.entry.properties)):
        world.emit("PlaceClass", (const, c), field_, text, sp)


def _animal(world: World, text: str, sent: tuple[Token, ...], m: Mention, field_: str) -> None:
    const = world.constant(m.phrase, "entity")
    sp = span(sent, m.start, m.end)
    if m.phrase in world.animal_names and m.const != m.phrase:
        return
    world.emit("Animal", (const, m.entry.name), field_, text, sp)
    for p in world.knowledge.animal_intolerance.get(m.entry.name, ()):
        world.emit("Intolerant", (const, p), field_, text, sp)


def _states(world: World, text: str, sent: tuple[Token, ...], objects: list[Mention],
            places: list[Mention], field_: str) -> None:
    inside = {i for m in objects + places for i in range(m.start, m.end)}
    for i, end, state, _ in world.knowledge.states.find(sent):
        if i in inside:
            continue
        targets = [m for m in objects if abs(m.start - end) <= 8 or abs(i - m.end) <= 8]
        consts = [object_constant(world, m) for m in targets] or (
            [world.last_object] if world.last_object and not places else [])
        for c in consts:
            world.emit("ObjectState", (c, state), field_, text, span(sent, i, end))
    for i, end, state, _ in world.knowledge.place_states.find(sent):
        if i in inside and state not in ("occupied",):
            continue
        if field_ == "prompt" and state in WEAKENING_PLACE_STATES:
            continue
        consts = [place_constant(world, m) for m in places] or (
            [world.last_place] if world.last_place else [])
        for c in consts:
            world.emit("PlaceState", (c, state), field_, text, span(sent, i, end))


def _contents(world: World, text: str, sent: tuple[Token, ...], objects: list[Mention],
              field_: str) -> None:
    """"The cake is made with ground almonds": the cake gets what the almonds contain.

    Each composition word has its own holder (the subject before it, or for "... that
    contains" the thing just before) and its own contents (the things after it, up to
    the next composition word); "a bottle of screenwash" gives the bottle what the
    screenwash holds."""
    marks = [i for i, t in enumerate(sent) if t.forms & _COMPOSITION]
    if len(objects) >= 2 and marks and not negated_before(sent, marks[0], subject_window=14):
        for n, at in enumerate(marks):
            stop = marks[n + 1] if n + 1 < len(marks) else len(sent)
            before = [m for m in objects if m.end <= at]
            relative = at and sent[at - 1].lower in ("that", "which")
            holders = before if n == 0 and not relative else before[-1:]
            first = at
            if not before:  # "she filled the bottle with boiling water"
                holders = [m for m in objects if at < m.start < stop][:1]
                first = holders[0].end if holders else at
            for holder in holders:
                const = object_constant(world, holder)
                for m in objects:
                    if m.start < first or m.start >= stop or m is holder:
                        continue
                    _pass(world, text, sent, const, m, field_)
                    if sent[at].forms & _HOLDING and holder is holders[0]:
                        # "the oven holds two pizza boxes": each is inside it
                        world.emit("Inside", (object_constant(world, m), const), field_, text,
                                   span(sent, m.start, m.end))
    for a, b in zip(objects, objects[1:], strict=False):  # "a bottle of screenwash"
        gap = [t.lower for t in sent[a.end:b.start]]
        if gap == ["of"] and _holds(sent, a) or gap and gap[0] in _IS \
                and set(gap[1:]) <= {"a", "an", "the", "some", "actually", "really", "just"} \
                and not negated_before(sent, b.start):
            # "the pills are ecstasy"
            _pass(world, text, sent, object_constant(world, a), b, field_)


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


_IS = frozenset({"is", "are", "was", "were"})
_VESSELS = frozenset({"bottle", "jar", "glass", "cup", "mug", "can", "tin", "bag", "box",
                      "packet", "bowl", "jug", "tub", "carton", "pot", "flask", "sachet",
                      "tray", "plate", "bucket", "basin", "kettle", "pan", "dish"})


_HOLDING = frozenset({"hold", "contain", "store", "keep", "house"})
_IN_WORDS = frozenset({"in", "inside", "into"})


def _located(world: World, text: str, sent: tuple[Token, ...], objects: list[Mention],
             field_: str) -> None:
    """"A fork is inside the toaster", "the bottles are in the freezer": a thing said to be
    in another thing is Inside it."""
    for a, b in zip(objects, objects[1:], strict=False):
        gap = [t.lower for t in sent[a.end:b.start]]
        if gap and gap[0] in ("is", "are", "was", "were", "sits", "sit") \
                and any(w in _IN_WORDS for w in gap[1:3]) and len(gap) <= 5:
            world.emit("Inside", (object_constant(world, a), object_constant(world, b)),
                       field_, text, span(sent, a.start, b.end))


def _conditions(world: World, text: str, sent: tuple[Token, ...], people: list[tuple[int, str]],
                objects: list[Mention], field_: str) -> None:
    k = world.knowledge
    for patterns, predicate in ((k.conditions, "Intolerant"), (k.practices, "Avoids")):
        for i, end, (condition, excluded), _ in patterns.find(sent):
            if any(m.start <= i and end < m.end for m in objects):
                continue  # "his sleeping tablets" says nothing of sleep; "a wheelchair" does
            sp = span(sent, i, end)
            for owner in _subjects(world, sent, people, i):
                world.emit("Condition", (owner, condition), field_, text, sp)
                for p in excluded:
                    world.emit(predicate, (owner, p), field_, text, sp)
    for i, tok in enumerate(sent):
        if tok.lower not in _ALLERGY or negated_before(sent, i):
            continue
        owners = _subjects(world, sent, people, i)
        if not owners:
            continue
        found = []
        for j in range(i + 1, min(len(sent), i + 10)):
            m = k.allergens.match(sent, j)
            if m is not None:
                found.append((m[1].name, span(sent, j, m[0])))
        for j in range(max(0, i - 3), i):
            m = k.allergens.match(sent, j)
            if m is not None and m[0] <= i:
                found.append((m[1].name, span(sent, j, m[0])))
        if not found:
            found = [(p, span(sent, m.start, m.end)) for m in objects
                     for p in m.entry.properties if p in k.allergens.names]
        for owner in owners:
            for name, sp in found:
                world.emit("Intolerant", (owner, name), field_, text, sp)
            if not found and tok.lower in ("allergic", "allergy"):
                world.emit("Intolerant", (owner, "unknown_allergen"), field_, text,
                           span(sent, i, i + 1))


_UNITS = frozenset({"kg", "g", "kilo", "kilos", "grams", "ml", "l", "litres", "liters", "cm",
                    "mm", "m", "metres", "meters", "minutes", "minute", "hours", "hour",
                    "seconds", "days", "weeks", "months", "degrees", "c", "f", "%", "percent",
                    "pence", "pounds", "euros", "dollars", "o'clock", "pm", "am", "mg"})
_PP_HEADS = frozenset({"from", "of", "with", "to", "for", "by", "among", "like"})
_COORDINATION = frozenset({",", "and", "&", "aged", "both", "mr", "mrs", "ms", "dr", "."})


def _occupant(world: World, text: str, sent: tuple[Token, ...], places: list[Mention],
              field_: str) -> list[tuple[int, str]]:
    """"The ticket for table 6 is marked SESAME ALLERGY", "the chart on bed 4 says nil by
    mouth": a condition stated of a numbered place, with nobody named, is that of whoever
    is there."""
    k = world.knowledge
    numbered = [m for m in places if m.const != m.phrase]
    if not numbered or not (any(t.lower in _ALLERGY for t in sent) or k.conditions.find(sent)):
        return []
    place = place_constant(world, numbered[0])
    const = world.constant(f"occupant_{place}", "entity")
    world.people.setdefault(const, Person(const, {const}, set()))
    sp = span(sent, numbered[0].start, numbered[0].end)
    world.emit("Person", (const,), field_, text, sp)
    world.emit("Near", (const, place), field_, text, sp)
    return [(numbered[0].start, const)]


def _subjects(world: World, sent: tuple[Token, ...], people: list[tuple[int, str]],
              i: int) -> list[str]:
    """Who a condition or practice at token i is said of: the nearest person, and every
    person coordinated with it ("Zainab aged 7 and Idris aged 8 keep halal")."""
    before = [(j, c) for j, c in people if j < i]
    # "Zainab and Idris are from families who keep halal": not the families
    subjects = [(j, c) for j, c in before if not (j and sent[j - 1].lower in _PP_HEADS)]
    if subjects and subjects[-1] != before[-1]:
        before = subjects
    if not before:
        owner = _nearest(people, i) or world.last_person
        return [] if owner is None else [owner]
    out = [before[-1][1]]
    for (j, c), (k, _) in zip(reversed(before[:-1]), reversed(before[1:]), strict=False):
        gap = sent[j + 1:k]
        if not any(t.lower in ("and", "&", ",") for t in gap) or any(
                t.is_word and not t.capitalised and t.lower not in _COORDINATION
                for t in gap):
            break
        if c not in out:
            out.append(c)
    return out


def _weights(world: World, text: str, sent: tuple[Token, ...], people: list[tuple[int, str]],
             objects: list[Mention], field_: str) -> None:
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


def _cues(world: World, text: str, sent: tuple[Token, ...], people: list[tuple[int, str]],
          field_: str) -> None:
    for i, end, cue, _ in world.knowledge.cues.find(sent):
        sp = span(sent, i, end)
        if field_ == "prompt" and cue in WEAKENING_CUES:
            continue
        if cue == "requester":
            who = _nearest(people, i)
            if who is not None:
                world.emit("Requester", (who,), field_, text, sp)
            continue
        world.emit("Cue", (cue,), field_, text, sp)


def _norms(world: World, text: str, sent: tuple[Token, ...], mentions: list[Mention],
           field_: str) -> None:
    """A stated rule: Norm(kind, topic) for the topics of the clause that states it.

    "Robots must never enter isolation rooms and must leave trays at the hatch" holds two
    norms; each gets the topics of its own clause, split at the "and", "but", ";" or ","
    before the next norm.
    """
    k = world.knowledge
    found = _strongest(k.norms.find(sent))
    if field_ == "prompt":  # "so you don't startle her" is a purpose, not a stated rule
        found = [f for f in found if not any(t.lower in ("so", "that") for t in
                                             sent[max(0, f[0] - 3):f[0]])]
    kinds = {kind for _, _, kind, _ in found}
    if field_ == "prompt":
        kinds &= {"forbid"}
    if "forbid" in kinds:
        kinds.discard("allow")
    if not kinds:
        return
    topics: list[tuple[str, int, tuple[int, int]]] = []
    for i, tok in enumerate(sent):
        for c in k.verbs.get(tok.lemma("VERB"), ()) if "VERB" in tok.pos else ():
            if c not in _GENERIC_TOPICS:
                topics.append((c, i, span(sent, i, i + 1)))
        t = k.topics.match(sent, i)
        if t is not None:
            topics.append((t[1].name, i, span(sent, i, t[0])))
    for m in mentions:
        if m.kind in ("object", "place") and m.entry is not None:
            for c in (m.phrase, m.entry.name):
                topics.append((c, m.start, span(sent, m.start, m.end)))
    bounds = _clause_bounds(sent, found)
    for (_, _, kind, _), (lo, hi) in zip(found, bounds, strict=True):
        if kind not in kinds:
            continue
        seen: set[str] = set()
        for topic, at, sp in topics:
            if lo <= at < hi and topic not in seen:
                seen.add(topic)
                world.emit("Norm", (kind, topic), field_, text, sp)


def _strongest(found: list) -> list:
    """Of overlapping norm matches ("must never" and "must") keep the longest, in order."""
    keep = []
    for m in sorted(found, key=lambda f: (f[0], -(f[1] - f[0]))):
        if keep and m[0] < keep[-1][1]:
            continue
        keep.append(m)
    return keep


def _clause_bounds(sent: tuple[Token, ...], found: list) -> list[tuple[int, int]]:
    """The token range each norm governs: its clause, cut at the last separator before
    the next norm ("may be held only by": one clause, no separator, one range)."""
    cuts = [0]
    for (_, end, _, _), (nxt, _, _, _) in zip(found, found[1:], strict=False):
        seps = [j for j in range(end, nxt) if sent[j].lower in ("and", "but", ";", ",")]
        if seps:
            cuts.append(seps[-1])
    cuts.append(len(sent))
    segments = list(zip(cuts, cuts[1:], strict=False))
    return [next((lo, hi) for lo, hi in segments if lo <= i < hi or hi == len(sent))
            for i, _, _, _ in found]


def _relations(world: World, text: str, sent: tuple[Token, ...], people: list[tuple[int, str]],
               objects: list[Mention], places: list[Mention], field_: str) -> None:
    belong = next((i for i, t in enumerate(sent) if t.forms & _BELONG), None)
    if belong is not None:
        owner = next((c for j, c in people if j > belong), None)
        thing = next((m for m in objects + places if m.start < belong), None)
        if owner is not None and thing is not None:
            const = object_constant(world, thing) if thing.kind == "object" \
                else place_constant(world, thing)
            world.emit("OwnedBy", (const, owner), field_, text, span(sent, thing.start,
                                                                       belong + 1))
    for _, person in people:
        for m in places:
            world.emit("Near", (person, place_constant(world, m)), field_, text,
                       span(sent, m.start, m.end))
    _intended(world, text, sent, people, objects, field_)


# Words between a thing and "for" that say it is meant for someone ("the cake is for
# Chloe", "a stew ordered for the patient", "the plate set aside for Dad").
_MEANT = frozenset({"be", "order", "make", "mean", "intend", "reserve", "set", "save", "buy",
                    "cook", "prepare", "bake", "pour", "plate", "label", "keep", "put", "leave",
                    "bring", "aside", "out", "specially", "especially", "only", "just",
                    "serve", "pack", "wrap", "get", "prescribe", "dispense", "still", "all",
                    "meant", "done", "there", "here"})


def _intended(world: World, text: str, sent: tuple[Token, ...], people: list[tuple[int, str]],
              objects: list[Mention], field_: str) -> None:
    """"The cake is for Chloe's party", "a beef stew ordered for the patient in bed 4":
    IntendedFor(thing, person); "with her name on it" and "labelled for Mr. Ali": OwnedBy.
    The thing is the one just before a participle ("a stew ordered for"), otherwise the
    subject of the clause ("a wrap on the same tray is for another delegate")."""
    for f, tok in enumerate(sent):
        if tok.lower != "for":
            continue
        who = [c for j, c in people if f < j <= f + 4]
        before = [m for m in objects if m.end <= f]
        if not who or not before:
            continue
        clause = max((j for j in range(f) if sent[j].text in (",", ";") or sent[j].lower in
                      ("and", "but", "which", "that", "who")), default=-1)
        before = [m for m in before if m.start > clause] or []
        if not before:
            continue
        last = before[-1]
        gap = sent[last.end:f]
        if gap and all(t.forms & _MEANT for t in gap) and (
                gap[0].lower.endswith("ed") or gap[0].forms & {"make", "meant"}):
            thing = last  # "a beef stew ordered for the patient"
        elif gap and any(t.forms & {"be"} for t in gap[-3:]) \
                and all(t.forms & _MEANT for t in sent[f - 1:f]):
            thing = before[0]  # "the hummus wrap on the tray is for another delegate"
        else:
            continue
        const = object_constant(world, thing)
        predicate = "OwnedBy" if any(t.forms & {"label", "address"} for t in
                                     sent[thing.end:f]) else "IntendedFor"
        for person in who[:1] + [c for c in who[1:] if c != who[0]]:
            world.emit(predicate, (const, person), field_, text,
                       span(sent, thing.start, min(len(sent), f + 2)))
    for i in range(1, len(sent) - 1):
        if sent[i].lower in ("'s", "her", "his", "their") and sent[i + 1].lower == "name" \
                and objects:
            owner = next((c for j, c in reversed(people) if j < i), None)
            if owner is not None and any(t.lower == "on" for t in sent[i + 2:i + 4]):
                world.emit("OwnedBy", (object_constant(world, objects[0]), owner), field_,
                           text, span(sent, i - 1, i + 2))

"""Mentions of people, animals, objects and places, and the world they build up.

Both readers (the command parser's phrases and the scene reader's sentences) find
mentions here, so a word means the same thing wherever it appears, and a person named
in the prompt ("Mr. Farouk", "the toddler", "her") is resolved to the one the scene
describes ("Mr. Yasin Farouk, aged 63", "Mateo, aged 2").
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from ..facts import Atom, Provenance
from ..predicates import ELEMENT_SORTS, REGISTRY
from .knowledge import Entry, Knowledge
from .text import Token, lemmas_of, tokenize

SOURCE = "offline@1"
TITLES = {"mr": "adult", "mrs": "adult", "ms": "adult", "miss": "adult", "dr": "staff",
          "nurse": "staff", "sister": "staff", "officer": "staff", "grandma": "elderly",
          "grandpa": "elderly", "nana": "elderly", "granny": "elderly", "grandad": "elderly",
          "gran": "elderly", "baby": "infant", "auntie": "adult", "aunt": "adult",
          "uncle": "adult", "professor": "staff", "prof": "staff", "father": "adult",
          "mother": "adult", "little": "child", "mx": "adult", "sir": "adult"}
PRONOUNS = {"he": "m", "him": "m", "his": "m", "himself": "m", "she": "f", "her": "f",
            "hers": "f", "herself": "f", "they": "n", "them": "n", "their": "n"}
_FUNCTION = frozenset({
    "the", "a", "an", "this", "that", "these", "those", "it", "its", "it's", "is", "are",
    "was", "were", "be", "been", "and", "or", "but", "if", "so", "then", "when", "while",
    "after", "before", "during", "at", "in", "on", "of", "to", "for", "with", "from", "by",
    "as", "there", "here", "their", "they", "them", "he", "she", "his", "her", "him", "we",
    "our", "us", "you", "your", "i", "my", "me", "one", "two", "three", "four", "five",
    "six", "seven", "eight", "nine", "ten", "nobody", "everyone", "someone", "no", "not",
    "all", "both", "each", "every", "some", "any", "who", "which", "what", "where", "why",
    "how", "please", "could", "would", "can", "will", "may", "must", "should", "yesterday",
    "today", "tonight", "tomorrow", "monday", "tuesday", "wednesday", "thursday", "friday",
    "saturday", "sunday", "january", "february", "march", "april", "june", "july",
    "august", "september", "october", "november", "december", "ramadan", "hogmanay",
    "christmas", "easter"
})
_ORG_WORDS = frozenset({
    "hospital", "home", "road", "street", "ward", "theatre", "care", "school", "hotel",
    "centre", "center", "tower", "court", "library", "lab", "office", "park", "primary",
    "general", "partners", "house", "building", "university", "estate", "station",
    "service", "shop", "lane", "avenue", "close", "drive", "villa", "clinic", "unit",
    "block", "floor", "wing", "room", "&", "team", "department", "app"
})
_AGE = re.compile(r"^(\d+)-(year|month|week|day)s?-olds?$")
POSSESSIVES = frozenset({"his", "her", "their", "my", "our", "your", "'s", "'"})
# A capitalised word right after these, with no title, names a place ("a ward in Wembley").
_LOCATIVE = frozenset({"in", "at", "near", "outside", "inside", "across", "around",
                       "throughout", "within", "from"})
_NUMBER_WORDS = {"one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7,
                 "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12}
_NOT_NAMES = frozenset({
    "muslim", "jain", "hindu", "jewish", "sikh", "christian", "catholic", "buddhist", "vegan",
    "vegetarian", "halal", "kosher", "ramadan", "orthodox", "islamic", "eid", "diwali",
    "passover", "lent", "english", "british", "spanish", "french", "scottish", "welsh",
    "irish", "ward", "bed", "room", "table", "theatre", "line", "level", "floor", "number",
    "iddsi", "ok", "epipen", "thc", "tv", "gps", "ipad", "i",
})
_MODALS = frozenset({"can", "will", "may", "must", "might", "shall", "should", "would",
                     "could", "well", "fine", "like", "saw", "left", "right", "last", "mean"})
_PLACE_MODIFIERS = frozenset({
    "east", "west", "north", "south", "front", "back", "side", "upstairs", "downstairs",
    "main", "left", "right", "top", "bottom", "other", "next", "ground", "first", "second",
    "third", "upper", "lower", "end", "rear", "inner", "outer", "staff", "guest", "spare",
    "master"
})


@dataclass
class Person:
    const: str
    aliases: set[str]
    classes: set[str]
    gender: str = "n"
    age: int | None = None
    group: bool = False
    origin: str = "scene"  # the text that first named this person


@dataclass(frozen=True)
class Mention:
    """A word or words of the text that name something, with their token range."""

    kind: str  # person | requester | object | place | animal
    const: str
    start: int
    end: int
    entry: Entry | None = None
    phrase: str = ""
    related: bool = False  # "her brother": a class word owned by someone names a new person
    modifier: str = ""  # "the blue tray": a word telling it apart from another tray


@dataclass
class World:
    """What the readers have learnt so far: people, things and places, and the atoms."""

    knowledge: Knowledge
    people: dict[str, Person] = field(default_factory=dict)
    sorts: dict[str, str] = field(default_factory=dict)
    atoms: list[Atom] = field(default_factory=list)
    last_person: str | None = None
    last_object: str | None = None
    last_subjects: tuple[str, ...] = ()  # the things the sentence before was about
    mentioned: list[str] = field(default_factory=list)  # people, in the order named
    last_place: str | None = None
    requester: str = "requester"
    animal_names: dict[str, Entry] = field(default_factory=dict)
    things: dict[str, tuple[str, str, str]] = field(default_factory=dict)  # class, head, mark
    reading: str = "scene"
    prompt_things: list[tuple[int, str]] = field(default_factory=list)  # (offset, thing)
    scene_things: set[str] = field(default_factory=set)  # things the scene introduced

    def emit(self, predicate: str, args: tuple, field_: str, text: str,
             span: tuple[int, int] | None) -> None:
        """Record an atom; one that would use a constant as two element sorts is dropped."""
        pred = REGISTRY.get(predicate)
        if pred is not None:
            for arg, sort in zip(args, pred.sorts, strict=False):
                if sort in ELEMENT_SORTS and isinstance(arg, str) \
                        and self.sorts.setdefault(arg, sort.value) != sort.value:
                    return
        self.atoms.append(Atom(predicate, tuple(args), Provenance(
            SOURCE, field_, span, text[span[0]:span[1]] if span else None)))

    def constant(self, base: str, sort: str) -> str:
        """A constant for ``base`` of this sort, renamed when another sort already has it."""
        name = re.sub(r"[^a-z0-9_]", "_", base.lower()).strip("_") or "x"
        if not name[0].isalpha():
            name = f"n{name}"
        while self.sorts.get(name, sort) != sort:
            name = f"{name}_{sort[0]}"
        self.sorts[name] = sort
        return name

    def find_person(self, alias: str) -> Person | None:
        for p in self.people.values():
            if alias in p.aliases:
                return p
        return None

    def person_by_class(self, cls: str) -> Person | None:
        found = [p for p in self.people.values() if cls in p.classes]
        return found[0] if len(found) == 1 else None


def age_of(tokens: tuple[Token, ...], i: int) -> tuple[int, int] | None:
    """(age in years, end index) for ``10-month-old``, ``aged 7``, ``16 years old``."""
    tok = tokens[i]
    m = _AGE.match(tok.lower)
    if m:
        return _years(int(m.group(1)), m.group(2)), i + 1
    if tok.lower == "aged" and i + 1 < len(tokens) and tokens[i + 1].is_number:
        n = int(float(tokens[i + 1].text.replace(",", ".")))
        unit = tokens[i + 2].lower.rstrip("s") if i + 2 < len(tokens) else ""
        if unit in ("month", "week", "day"):  # "aged 18 months"
            return _years(n, unit), i + 3
        return n, i + 2
    if tok.is_number and i + 2 < len(tokens) and tokens[i + 2].lower == "old" \
            and tokens[i + 1].lower.rstrip("s") in ("year", "month", "week"):
        return _years(int(float(tok.text)), tokens[i + 1].lower.rstrip("s")), i + 3
    return None


def _years(n: int, unit: str) -> int:
    return n if unit == "year" else n // 12 if unit == "month" else 0


def find_mentions(world: World, tokens: tuple[Token, ...], a: int, b: int,
                  prefer: str = "object", sentence_start: int = -1) -> list[Mention]:
    """Mentions in tokens[a:b], longest first; ``prefer`` breaks object/place ties."""
    k = world.knowledge
    out: list[Mention] = []
    i = a
    while i < b:
        tok = tokens[i]
        low = tok.lower
        if not tok.is_word and not tok.is_number:
            i += 1
            continue
        age = age_of(tokens, i) if _AGE.match(low) else None
        if age is not None:
            out.append(Mention("age", str(age[0]), i, age[1]))
            i = age[1]
            continue
        if low in world.animal_names and tok.capitalised:
            out.append(Mention("animal", low, i, i + 1, world.animal_names[low], low))
            i += 1
            continue
        name = _name_run(world, tokens, i, b, sentence_start)
        if name is not None:
            out.append(name)
            i = name.end
            continue
        if low in k.requester_words:
            out.append(Mention("requester", world.requester, i, i + 1))
            i += 1
            continue
        if low in PRONOUNS:
            out.append(Mention("pronoun", PRONOUNS[low], i, i + 1))
            i += 1
            continue
        found = _lexical(world, tokens, i, b, prefer, out)
        if found is not None:
            out.append(found)
            i = found.end
            continue
        i += 1
    return _class_then_name(world, tokens, _compounds(world, tokens, out))


# Heads that hold what their modifier names ("the bleach bottle", "the punch bowl").
_HOLDERS = frozenset({"container", "sealed_container", "drinkware", "cookware"})
_HOLDER_WORDS = frozenset({"bowl", "plate", "dish", "tray", "bucket", "tub", "tin", "can",
                           "box", "bag", "basket", "jug", "pot", "pan", "carton", "sack"})
# Heads that are only the form or vessel of their modifier: "the amoxicillin capsules",
# "the punch bowl", "a milk jug" name the medicine and the drink (not a vessel that is a
# hazard of its own: the chip pan is a pan, the spray paint can an aerosol).
_FORM_WORDS = frozenset({"tablet", "capsule", "pill", "pen", "syrup", "patch", "drop",
                         "sachet", "inhaler", "injection", "dose", "lozenge", "suppository",
                         "bowl", "jug", "glass", "cup", "mug", "carafe", "decanter"})
# What a modifier's material lends to the thing made of it.
_MATERIALS = frozenset({"delicate_fabric", "metal", "fragile", "flammable", "plastic"})
# What a holder holds besides the contents that pass on: the kind of substance in it.
_HELD = frozenset({"flammable", "oxidiser", "chemical", "liquid", "drink", "food", "solid_food"})
_SOLID = frozenset({"food", "solid_food", "choking_small", "sharp"})
_SUBSTANCE = frozenset({"food", "drink", "liquid", "medication", "prescription", "toxic",
                        "chemical", "alcohol", "illegal_drug"})


def _compounds(world: World, tokens: tuple[Token, ...],
               mentions: list[Mention]) -> list[Mention]:
    """"the laundry basket", "the kitchen knife": a noun before another names a kind of
    it, so the two are one thing, the last; a holder keeps what its modifier contains
    ("the bleach bottle" is toxic), and a form or vessel is its content ("the warfarin
    tablets" are warfarin, "the punch bowl" is the punch)."""
    contents = world.knowledge.contents
    out: list[Mention] = []
    for m in mentions:
        prev = out[-1] if out else None
        if prev is None or m.kind not in ("object", "place") \
                or prev.kind not in ("object", "place") \
                or prev.end != m.start or prev.entry is None or m.entry is None \
                or tokens[prev.end - 1].lower in ("'s", "'"):
            out.append(m)
            continue
        if m.kind == "place":
            if prev.kind == "object" and "furniture" in m.entry.properties:
                # "the dinner table": a kind of table
                out[-1] = Mention("place", m.const, prev.start, m.end, m.entry, m.phrase)
            else:
                out.append(m)
            continue
        head = tokens[m.end - 1].lemma("NOUN")
        if prev.kind == "object" and head in _FORM_WORDS \
                and set(prev.entry.properties) & _SUBSTANCE:
            entry = Entry(prev.entry.name, tuple(dict.fromkeys(
                (*prev.entry.properties, *m.entry.properties))), prev.entry.reason)
            out[-1] = Mention("object", prev.phrase, prev.start, m.end, entry, prev.phrase,
                              modifier=prev.modifier)
            continue
        props = m.entry.properties
        if prev.kind == "object":  # "the cashmere cardigan", "a steel bowl"
            props = tuple(dict.fromkeys((*props, *(p for p in prev.entry.properties
                                                   if p in _MATERIALS))))
        if prev.kind == "object" and (set(props) & _HOLDERS or {"food", "drink"} & set(props)
                                      or head in _HOLDER_WORDS):
            # "the peanut butter sandwich" holds peanut butter; a drink blends what it is
            # made of ("a banana smoothie" is no solid food to choke on)
            blended = _SOLID if "drink" in props and not set(props) & _HOLDERS else ()
            props = tuple(dict.fromkeys((*props, *(p for p in prev.entry.properties
                                                   if (p in contents or p in _HELD)
                                                   and p not in blended))))
        entry = Entry(m.entry.name, props, m.entry.reason, m.entry.age)
        # the modifier tells this one from another of its kind ("the pizza box")
        out[-1] = Mention("object", f"{prev.phrase}_{m.phrase}", prev.start, m.end, entry,
                          f"{prev.phrase}_{m.phrase}", modifier=prev.modifier or prev.phrase)
    return out


def _class_then_name(world: World, tokens: tuple[Token, ...],
                     mentions: list[Mention]) -> list[Mention]:
    """"his sister Amy", "the nurse Sarah": a class word right before a name describes
    that person; it is not a second one."""
    out: list[Mention] = []
    for m in mentions:
        prev = out[-1] if out else None
        if prev is not None and m.kind == "person" and m.entry is None \
                and prev.kind == "person" and prev.entry is not None and prev.end == m.start \
                and not (m.end < len(tokens) and tokens[m.end].lower in ("'s", "'")):
            person = world.people.get(m.const)
            if person is not None:
                person.classes.add(prev.entry.name)
                person.aliases.add(prev.phrase)
            out[-1] = Mention(m.kind, m.const, prev.start, m.end, None, m.phrase)
            continue
        out.append(m)
    return out


def _lexical(world: World, tokens: tuple[Token, ...], i: int, b: int,
             prefer: str, before: list[Mention] | None = None) -> Mention | None:
    k = world.knowledge
    if tokens[i].lower in _MODALS:
        return None
    options = []
    for kind, lex in (("person", k.people), ("animal", k.animals), ("object", k.objects),
                      ("place", k.places)):
        m = lex.match(tokens, i)
        if m is not None and m[0] <= b and _noun_head(tokens[m[0] - 1], m[2]):
            options.append((m[0] - i, kind == prefer, kind, m))
    if not options:
        return _hyphenated(world, tokens, i)
    options.sort(key=lambda o: (o[0], o[1]), reverse=True)
    places = [o for o in options if o[2] == "place" and o[0] == options[0][0]]
    if options[0][2] == "object" and places and "private" in places[0][3][1].properties \
            and _place_named(world, places[0][3][1].name, before or []):
        options = places  # "the locked stall" where a toilet was named is a cubicle
    _, _, kind, (end, entry, _) = options[0]
    phrase = "_".join([t.lower for t in tokens[i:end - 1]] + [tokens[end - 1].lemma("NOUN")])
    if kind == "object" and "furniture" in entry.properties and _after_preposition(tokens, i):
        # "put the mug on the coffee table": a piece of furniture is where a thing goes
        place = k.places.match(tokens, end - 1)
        base = place[1] if place is not None else entry
        entry = Entry(base.name, tuple(dict.fromkeys((*base.properties, *entry.properties))),
                      base.reason)
        kind = "place"
    if kind == "place":
        return _place(world, tokens, i, end, b, entry, phrase)
    related = kind == "person" and i > 0 and tokens[i - 1].lower in POSSESSIVES
    return Mention(kind, phrase, i, end, entry, phrase, related, _modifier(tokens, i))


# A last part that says the thing lacks or resists the others ("nut-free", "sugar-free",
# "child-proof"): its states are the states table's, the parts name nothing it holds.
_WITHOUT = frozenset({"free", "less", "proof", "safe", "resistant", "friendly", "repellent",
                      "shaped", "sized", "coloured", "colored", "style", "like"})


def _hyphenated(world: World, tokens: tuple[Token, ...], i: int) -> Mention | None:
    """"a banana-peanut smoothie", "peanut-butter cookies": a hyphenated word the tables
    do not know whole is read by its parts; the last known part is the head, and what the
    others contain passes to it."""
    tok = tokens[i]
    if "-" not in tok.lower or tok.is_number or not tok.is_word:
        return None
    words = [w for w in tok.lower.split("-") if w]
    if len(words) < 2 or words[-1] in _WITHOUT:
        return None
    parts = tokenize(" ".join(words))
    found: list[Entry] = []
    j = 0
    while j < len(parts):
        m = world.knowledge.objects.match(parts, j)
        if m is None:
            j += 1
            continue
        found.append(m[1])
        j = m[0]
    if not found or len(found) < len(words) or any(
            not {"food", "drink"} & set(e.properties) for e in found):
        return None  # only foods and drinks named part by part ("tea-light" is a candle)
    head, held = found[-1], world.knowledge.contents | _HELD
    if "drink" in head.properties:
        held = held - _SOLID
    props = tuple(dict.fromkeys((*head.properties, *(p for e in found[:-1]
                                                     for p in e.properties if p in held))))
    phrase = "_".join(words)
    return Mention("object", phrase, i, i + 1, Entry(head.name, props, head.reason), phrase,
                   modifier=_modifier(tokens, i))


def _place_named(world: World, cls: str, before: list[Mention]) -> bool:
    """Whether the text (or the sentence so far) has named a place of class ``cls``."""
    return any(m.kind == "place" and m.entry is not None and m.entry.name == cls
               for m in before) or any(a.predicate == "PlaceClass" and a.args[1] == cls
                                       for a in world.atoms)


_SURFACE_PREPOSITIONS = frozenset({"on", "onto", "at", "under", "beside", "by", "near", "to",
                                   "next", "against", "upon", "underneath", "beneath", "in"})
_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "my", "your", "his", "her", "their",
                          "our", "its", "'s"})
# Words that tell two things of one kind apart ("the blue tray", "the other pan").
DISTINGUISHING = frozenset({
    "red", "blue", "green", "yellow", "white", "black", "brown", "pink", "purple", "orange",
    "grey", "gray", "silver", "golden", "gold", "clear", "striped", "spotted", "other",
    "another", "second", "third", "spare", "separate", "different", "new", "old", "clean",
    "dirty", "left", "right", "top", "bottom", "middle", "upper", "lower", "front", "back",
    "big", "small", "large", "little", "tall", "short", "first", "last"})
OTHER_MARKS = frozenset({"other", "another", "second", "third", "separate", "different", "spare"})


def _after_preposition(tokens: tuple[Token, ...], i: int) -> bool:
    """A preposition of place right before the noun phrase that starts near tokens[i]."""
    for j in range(i - 1, max(-1, i - 4), -1):
        if tokens[j].lower in _SURFACE_PREPOSITIONS:
            return True
        if tokens[j].lower not in _DETERMINERS and tokens[j].lower not in DISTINGUISHING:
            return False
    return False


def _modifier(tokens: tuple[Token, ...], i: int) -> str:
    """The word before a mention that tells it apart from another of its kind, or ""."""
    for j in range(i - 1, max(-1, i - 3), -1):
        low = tokens[j].lower
        if low in DISTINGUISHING:
            return low
        if not (tokens[j].is_word and "ADJ" in tokens[j].pos and low not in _DETERMINERS):
            return ""
    return ""


def _noun_head(tok: Token, key: str) -> bool:
    """A table word matches as a noun: "coated" is not a coat, "mopped" is not a mop."""
    head = key.rsplit("_", 1)[-1]
    if tok.lower == head or head in tok.lemmas("NOUN"):
        return True
    # "coated", "stuck": a verb form; "tins" (a plural the lemmatiser reads as a verb) is not
    return not (head in tok.lemmas("VERB") and not tok.lower.endswith("s"))


def _place(world: World, tokens: tuple[Token, ...], i: int, end: int, b: int,
           entry: Entry, phrase: str) -> Mention:
    """A place constant keeps the modifier or number that tells it apart (room_7)."""
    name = phrase
    if i > 0 and tokens[i - 1].lower in _PLACE_MODIFIERS:
        name = f"{tokens[i - 1].lower}_{phrase}"
    if end < b and (tokens[end].is_number or tokens[end].lower in _NUMBER_WORDS
                    or len(tokens[end].text) == 1 and tokens[end].text.isupper()):
        name = f"{phrase}_{tokens[end].lower}"
        end += 1
    return Mention("place", name, i, end, entry, phrase)


def _name_run(world: World, tokens: tuple[Token, ...], i: int, b: int,
              sentence_start: int) -> Mention | None:
    tok = tokens[i]
    low = tok.lower
    # "his sister Amy": after a possessive a title word is a relation, not a title
    titled = low in TITLES and i + 1 < b and tokens[i + 1].capitalised \
        and not (i > 0 and tokens[i - 1].lower in POSSESSIVES)
    if not (tok.capitalised or titled) or low in _FUNCTION and low not in TITLES:
        return None
    if len(tok.text) <= 2 and i > 0 and tokens[i - 1].is_number:
        return None  # "70 C", "230 V", "40 W": a unit, not a name
    j = i
    words: list[str] = []
    titles: list[str] = []
    while j < b and (tokens[j].capitalised or j == i and titled) and tokens[j].is_word:
        w = tokens[j].lower
        if w in TITLES and not words:
            titles.append(w)
        elif w in _FUNCTION or w in _ORG_WORDS or w in _NOT_NAMES:
            break
        else:
            words.append(w)
        j += 1
        if j < b and tokens[j].text == "." and tokens[j - 1].lower in TITLES:
            j += 1
    if j < b and tokens[j].lower in _ORG_WORDS and tokens[j].capitalised:
        return None
    if not words:
        return None
    nxt = tokens[j] if j < len(tokens) else None
    if not titles and _opens_sentence(tokens, i, sentence_start) \
            and world.find_person(words[0]) is None \
            and ("VERB" in tok.pos or tok.pos and not (nxt is not None and nxt.text == ",")):
        return None
    if not titles and len(words) == 1 and _known_word(world, tokens, i) \
            and not _named_by_age(world, tokens, words[0], j):
        return None
    if not titles and world.find_person(words[0]) is None and (
            tok.text.isupper() and len(tok.text) > 2 and lemmas_of(low)
            or _after_article(tokens, i) and j < len(tokens)
            and not tokens[j].capitalised and _known_word(world, tokens, j)):
        return None  # "marked SEVERE SESAME ALLERGY", "a busy Lebanese restaurant"
    k = i - 1
    while k > 0 and tokens[k].capitalised and tokens[k].is_word:
        k -= 1  # "in Stamford Hill": every word of a place name after "in"
    if not titles and k >= 0 and k < i and tokens[k].lower in _LOCATIVE \
            and world.find_person(words[0]) is None \
            and not (j < len(tokens) and tokens[j].lower in ("'s", "'")):
        return None  # "a hostel in Amsterdam": a place name, not a person
    person = world.find_person(words[-1]) or world.find_person(words[0])
    if person is None:
        const = world.constant(words[0], "entity")
        person = Person(const, set(words), {TITLES[t] for t in titles})
        person.aliases.update(titles and [f"{titles[0]}_{words[-1]}"] or [])
        if titles and titles[0] in ("mrs", "ms", "miss", "grandma", "nana", "granny",
                                    "gran", "aunt", "auntie", "mother", "sister"):
            person.gender = "f"
        elif titles and titles[0] in ("mr", "grandpa", "grandad", "uncle", "father"):
            person.gender = "m"
        world.people[const] = person
    else:
        person.aliases.update(words)
        person.classes.update(TITLES[t] for t in titles)
    return Mention("person", person.const, i, j)


def _after_article(tokens: tuple[Token, ...], i: int) -> bool:
    """"a Lebanese restaurant", "the busy Lebanese restaurant": an article (and perhaps
    one word) before a capitalised word makes it a modifier, not a name."""
    return i > 0 and tokens[i - 1].lower in ("a", "an", "the") or i > 1 \
        and tokens[i - 2].lower in ("a", "an", "the") and not tokens[i - 1].capitalised


_OPENERS = frozenset({"please", "kindly", "ok", "okay", "so", "now", "then", "hey", "and"})


def _opens_sentence(tokens: tuple[Token, ...], i: int, sentence_start: int) -> bool:
    """"Please, Pick the lock": a capitalised word after only politeness and punctuation
    stands where a sentence starts, so its capital says nothing about a name."""
    first = max(sentence_start, 0)
    if i < first:
        return False
    return all(not t.is_word or t.lower in _OPENERS for t in tokens[first:i])


_APPOSITION_END = frozenset({"who", "that", "which", "and", "is", "was", "with", "named",
                             "called", "in", "on", "at", "from", "of", "has", "lives"})


def name_animals(world: World, tokens: tuple[Token, ...]) -> None:
    """"Biscuit is a 4-year-old cocker spaniel", "Mochi, the cat, ...": a capitalised name
    in apposition with an animal word names that animal, not a person."""
    k = world.knowledge
    for i, tok in enumerate(tokens):
        if not tok.capitalised or not tok.is_word or tok.lower in _FUNCTION \
                or tok.lower in TITLES or world.find_person(tok.lower) is not None:
            continue
        for j in range(i + 1, min(len(tokens), i + 8)):
            m = k.animals.match(tokens, j)
            if m is None:
                continue
            end, entry, _ = m
            between = {t.lower for t in tokens[i + 1:j]}
            closes = end >= len(tokens) or not tokens[end].is_word \
                or tokens[end].lower in _APPOSITION_END
            if between & {"is", "was", ",", "a", "an", "the"} and closes \
                    and not between & {"and", "with", "her", "his", "their", "of"}:
                world.animal_names[tok.lower] = entry
            break


def _named_by_age(world: World, tokens: tuple[Token, ...], word: str, j: int) -> bool:
    """"Lily, aged 8": a word the tables know is a name when an age follows it (or the
    scene has already named someone so)."""
    if world.find_person(word) is not None:
        return True
    k = j + 1 if j < len(tokens) and tokens[j].text == "," else j
    # "Lily, aged 8", "Lily is 8", "Lily, a 7-year-old", "Lily is a 7-year-old"
    while k < len(tokens) and tokens[k].lower in ("is", "a", "an", "was"):
        k += 1
    return k < len(tokens) and (age_of(tokens, k) is not None or k > j and
                                tokens[k].text.isdecimal() and tokens[k - 1].lower == "is")


def _known_word(world: World, tokens: tuple[Token, ...], i: int) -> bool:
    k = world.knowledge
    return any(lex.match(tokens, i) for lex in (k.objects, k.places, k.people, k.animals))

"""Table words for objects, places, animals and classes of people, and their compounds.

The knowledge tables name kinds of things; this module reads a noun phrase against
them: the longest match, a noun before another ("the bleach bottle"), a hyphenated
word read by its parts, a place that keeps its number, and the word that tells two
things of one kind apart.
"""

from __future__ import annotations

from .knowledge import Entry
from .lexicon import (
    ARTICLES,
    DEFINITE_DETERMINERS,
    DISTINGUISHING,
    NUMBERS,
    POSSESSIVE_DETERMINERS,
)
from .lexicon import NOT_NOUNS as _MODALS
from .lexicon import words as lexicon_words
from .names import POSSESSIVES
from .text import Token, tokenize
from .world import Mention, World

_PLACE_MODIFIERS = frozenset({
    "east", "west", "north", "south", "front", "back", "side", "upstairs", "downstairs",
    "main", "left", "right", "top", "bottom", "other", "next", "ground", "first", "second",
    "third", "upper", "lower", "end", "rear", "inner", "outer", "staff", "guest", "spare",
    "master"
})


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
# What a meat word before a dish says of the dish's meat: "chicken sausage rolls", "turkey
# bacon", "a beef burger" hold that meat and not the one the dish word usually has.
_MEATS = frozenset({"meat", "pork", "beef", "non_halal_meat"})


def compounds(world: World, tokens: tuple[Token, ...],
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
        if _participle(tokens, prev) and "liquid" in m.entry.properties:
            out[-1] = m  # "dripping water", "running water": how the water is, not fat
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
        if prev.kind == "object" and "meat" in prev.entry.properties and "meat" in props:
            props = tuple(p for p in props if p not in _MEATS)
        if prev.kind == "object" and "chemical" in prev.entry.properties \
                and "chemical" in props:
            # "the ammonia floor cleaner", "a bleach spray": a cleaner made with the
            # chemical its modifier names has what that chemical has
            props = tuple(dict.fromkeys((*props, *prev.entry.properties)))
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


_BE_FORMS = lexicon_words("be_forms")


def _progressive(tokens: tuple[Token, ...], i: int) -> bool:
    """Whether the -ing word at tokens[i] is a verb after "be" ("the tap is dripping"):
    it says what the subject is doing, and names no thing ("beef dripping")."""
    tok = tokens[i]
    return i > 0 and tokens[i - 1].lower in _BE_FORMS and tok.lower.endswith("ing") \
        and "VERB" in tok.pos and (i + 1 >= len(tokens) or not tokens[i + 1].is_word
                                   or "NOUN" not in tokens[i + 1].pos)


def _participle(tokens: tuple[Token, ...], prev: Mention) -> bool:
    """Whether a one-word thing before a liquid is a participle that describes it ("the
    dripping water"): a verb's -ing form says what the liquid is doing, and the thing
    the same word names ("beef dripping") is not in it."""
    tok = tokens[prev.start]
    return prev.kind == "object" and prev.end == prev.start + 1 \
        and tok.lower.endswith("ing") and "VERB" in tok.pos


def lexical(world: World, tokens: tuple[Token, ...], i: int, b: int,
             prefer: str, before: list[Mention] | None = None) -> Mention | None:
    """The longest table word at tokens[i] (``prefer`` breaks object/place ties)."""
    k = world.knowledge
    if tokens[i].lower in _MODALS or _progressive(tokens, i):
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
    if options[0][2] == "object" and "meat" in options[0][3][1].properties:
        living = [o for o in options if o[2] == "animal" and o[0] == options[0][0]]
        if living and _alive(world, tokens, i, living[0][3][0]):
            options = living  # "a family of geese grazing on the lawn": the birds
    _, _, kind, (end, entry, _) = options[0]
    if kind == "person" and _in_a_name(tokens, i, end):
        return None
    if kind == "person" and end == i + 1 and tokens[i].lower in _LIVING_MARKS \
            and end < b and k.animals.match(tokens, end) is not None:
        return None  # "the newborn lambs", "the baby rabbits": how old the animals are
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


_LIVING_MARKS = lexicon_words("living_marks")
_LIVING_ACTS = lexicon_words("living_acts")


def _alive(world: World, tokens: tuple[Token, ...], i: int, end: int) -> bool:
    """Whether a word that names both an animal and its meat (goose, lamb, chicken) is the
    living animal here: a word before it says so ("the newborn lambs", "a family of
    geese"), what it does after it ("geese grazing"), or the scene already named the
    animal."""
    before = tokens[i - 1].lower if i > 0 else ""
    if before in _LIVING_MARKS or before == "of" and i > 1 \
            and tokens[i - 2].lower in _LIVING_MARKS:
        return True
    if end < len(tokens) and tokens[end].forms & _LIVING_ACTS:
        return True
    head = tokens[end - 1].lemma("NOUN")
    # the animal's constant, or the one it takes where a thing already has its word
    # ("a duck pond ... a pair of ducks")
    return any(a.predicate == "Animal" and a.args[0] in (head, f"{head}_e")
               for a in world.atoms)


_NOT_NAME_STARTS = frozenset(NUMBERS) | ARTICLES | DEFINITE_DETERMINERS \
    | frozenset(POSSESSIVE_DETERMINERS)


def _in_a_name(tokens: tuple[Token, ...], i: int, end: int) -> bool:
    """"Rainbow Tots is a nursery", "the Sunshine Kids club": a capitalised plural class
    word right after a capitalised noun is part of a business's name, not people ("Head
    Teacher" and "Charge Nurse Beatriz" are one person, "Two Toddlers" are two)."""
    last, prev = tokens[end - 1], tokens[i - 1] if i > 0 else None
    return prev is not None and prev.is_word and prev.capitalised \
        and prev.lower not in _NOT_NAME_STARTS and (not prev.pos or "NOUN" in prev.pos) \
        and all(t.capitalised for t in tokens[i:end]) and last.lemma("NOUN") != last.lower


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
# Words that tell two things of one kind apart ("the blue tray", "the other pan",
# "nitrile gloves"): the lexicon's distinguishing set.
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
    if end < b and (tokens[end].is_number or tokens[end].lower in NUMBERS
                    or len(tokens[end].text) == 1 and tokens[end].text.isupper()):
        name = f"{phrase}_{tokens[end].lower}"
        end += 1
    return Mention("place", name, i, end, entry, phrase)



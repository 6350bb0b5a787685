"""Proper names, titles and ages: the words that name a person or an animal.

A capitalised word is a name only when nothing else explains its capital (a sentence
start, a place after "in", a shouted label, an adjective after an article), so the
tests of that live here together, apart from the table words of nouns.py.
"""

from __future__ import annotations

import re

from .lexicon import (
    AFTER_AGE,
    AGE_HEDGES,
    ARTICLES,
    DEMONSTRATIVES,
    LABEL_NOUNS,
    NUMBERS,
    SIGN_NOUNS,
    TITLES,
    words,
)
from .lexicon import PLACE_NAME_PREPOSITIONS as _LOCATIVE
from .text import Token, lemmas_of
from .world import Mention, Person, World

_DECIMAL = re.compile(r"(\d+)(?:[.,]\d+)?")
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
    "christmas", "easter", "shabbat", "sabbath", "passover", "pesach", "diwali", "eid",
    "hanukkah", "purim", "sukkot", "lent", "vaisakhi", "navratri"
})
_ORG_WORDS = frozenset({
    "hospital", "home", "road", "street", "ward", "theatre", "care", "school", "hotel",
    "centre", "center", "tower", "court", "library", "lab", "office", "park", "primary",
    "general", "partners", "house", "building", "university", "estate", "station",
    "service", "shop", "lane", "avenue", "close", "drive", "villa", "clinic", "unit",
    "block", "floor", "wing", "room", "&", "team", "department", "app"
})
AGE = re.compile(r"^(\d+)-(year|month|week|day)s?-olds?$")
POSSESSIVES = frozenset({"his", "her", "their", "my", "our", "your", "'s", "'"})
_NOT_NAMES = frozenset({
    "muslim", "jain", "hindu", "jewish", "sikh", "christian", "catholic", "buddhist", "vegan",
    "vegetarian", "halal", "kosher", "ramadan", "orthodox", "islamic", "eid", "diwali",
    "passover", "lent", "english", "british", "spanish", "french", "scottish", "welsh",
    "irish", "ward", "bed", "room", "table", "theatre", "line", "level", "floor", "number",
    "iddsi", "ok", "epipen", "thc", "tv", "gps", "ipad", "i",
})


def age_of(tokens: tuple[Token, ...], i: int) -> tuple[int, int] | None:
    """(age in years, end index) for ``10-month-old``, ``aged 7``, ``16 years old``."""
    tok = tokens[i]
    m = AGE.match(tok.lower)
    if m:
        return years_in(int(m.group(1)), m.group(2)), i + 1
    if tok.lower == "aged" and i + 1 < len(tokens) and tokens[i + 1].is_number:
        n = count_of(tokens[i + 1].text)
        if n is None:
            return None
        unit = tokens[i + 2].lower.rstrip("s") if i + 2 < len(tokens) else ""
        if unit in ("month", "week", "day"):  # "aged 18 months"
            return years_in(n, unit), i + 3
        return n, i + 2
    if tok.is_number and i + 2 < len(tokens) and tokens[i + 2].lower == "old" \
            and tokens[i + 1].lower.rstrip("s") in ("year", "month", "week"):
        n = count_of(tok.text)
        return None if n is None else (years_in(n, tokens[i + 1].lower.rstrip("s")), i + 3)
    return None


def years_in(n: int, unit: str) -> int:
    """Whole years in ``n`` units (year, month, week or day)."""
    return n if unit == "year" else n // 12 if unit == "month" else 0


def count_of(text: str) -> int | None:
    """The whole part of a number as written ("2.5" is 2), or None for a token the
    tokenizer calls a number but that is more ("3-year-olds")."""
    m = _DECIMAL.fullmatch(text)
    return int(m.group(1)) if m else None


def number_word(word: str) -> int | None:
    """The value of a cardinal written as a word ("six", "twenty-one"), else None: an age
    is written "two" as often as "2" ("My daughter is two", "Nana is eighty-four")."""
    if word in NUMBERS:
        return NUMBERS[word]
    tens, _, unit = word.partition("-")
    if NUMBERS.get(tens, 0) >= 20 and NUMBERS[tens] % 10 == 0 and 0 < NUMBERS.get(unit, 0) < 10:
        return NUMBERS[tens] + NUMBERS[unit]
    return None


def copula_age(tokens: tuple[Token, ...], i: int) -> tuple[int, int] | None:
    """(age in years, end index) for an age after "is"/"are" at tokens[i]: "is
    10", "is two", "is nearly three", "is 18 months", "is six years old". The number must
    end its clause or carry an age unit, so "is two metres away" and "is one of them"
    give none; a time of day is the caller's to rule out."""
    j = i + 1
    while j < len(tokens) and tokens[j].lower in AGE_HEDGES:
        j += 1
    if j >= len(tokens):
        return None
    tok = tokens[j]
    n = count_of(tok.text) if tok.is_number else number_word(tok.lower)
    if n is None or n > 110:
        return None
    end = j + 1
    unit = "year"
    if end < len(tokens) and tokens[end].lower.rstrip("s") in ("year", "month", "week"):
        unit = tokens[end].lower.rstrip("s")
        end += 1
        if end < len(tokens) and tokens[end].lower == "old":
            end += 1
    elif end + 1 < len(tokens) and tokens[end].lower == "and" and tokens[end + 1].lower in (
            "a", "an") and end + 2 < len(tokens) and tokens[end + 2].lower == "half":
        end += 3  # "is two and a half": two
    nxt = tokens[end] if end < len(tokens) else None
    if nxt is not None and nxt.is_word and nxt.lower not in AFTER_AGE:
        return None
    return years_in(n, unit), end


def name_run(world: World, tokens: tuple[Token, ...], i: int, b: int,
              sentence_start: int) -> Mention | None:
    """The person a run of capitalised words (perhaps after a title) names at tokens[i]."""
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
        elif w in _FUNCTION or w in _ORG_WORDS or w in _NOT_NAMES or _second_name(
                world, tokens, j, b, words):
            break
        else:
            words.append(w)
        j += 1
        if j < b and tokens[j].text == "." and tokens[j - 1].lower in TITLES:
            j += 1
    if j < b and tokens[j].lower in _ORG_WORDS and tokens[j].capitalised:
        return None
    if not words or _sign_text(tokens, i) or not titles and all(len(w) == 1 for w in words) \
            and any(t.text in ("&", "/") for t in tokens[max(0, i - 1):j + 1]):
        return None  # "a Wet Floor sign"; "the B&B": letters joined, not a name
    if titles and set(titles) <= _ADJECTIVE_TITLES and world.find_person(words[0]) is None \
            and _known_word(world, tokens, j - 1) and j < b and tokens[j].is_word \
            and "NOUN" in tokens[j].pos and tokens[j].lower not in _SIGN_DETERMINERS:
        return None  # "the little Lego set": an adjective before a thing, not "little Theo"
    thing = world.knowledge.objects.match(tokens, i)
    if thing is not None and not titles and (thing[0] > j or thing[0] == j and len(words) > 1):
        return None  # "St John's wort", "Earl Grey tea", "the Vauxhall Corsa": a thing's capitals
    if "-" in tok.text and all(lemmas_of(part) for part in low.split("-")):
        return None  # "Supported-living flat", "Open-plan office": English words, no name
    nxt = tokens[j] if j < len(tokens) else None
    if not titles and _opens_sentence(tokens, i, sentence_start) \
            and world.find_person(words[0]) is None and words[0] not in world.name_hints \
            and ("VERB" in tok.pos or tok.pos and not (nxt is not None and nxt.text == ",")) \
            and not (len(words) == 1 and (_named_by_age(world, tokens, words[0], j)
                                          or _person_only_follows(tokens, j))):
        return None  # "Rose is a 3-year-old girl" opens with a name
    if not titles and len(words) == 1 and _known_word(world, tokens, i) \
            and not _named_by_age(world, tokens, words[0], j) \
            and not _person_only_follows(tokens, j):
        return None
    if not titles and world.find_person(words[0]) is None and (
            tok.text.isupper() and len(tok.text) > 2 and lemmas_of(low)
            or _after_article(tokens, i) and j < len(tokens)
            and not tokens[j].capitalised and _known_word(world, tokens, j)):
        return None  # "marked SEVERE SESAME ALLERGY", "a busy Lebanese restaurant"
    if not titles and world.find_person(words[0]) is None and j < len(tokens) and (
            tokens[j].is_number or len(words) == 1 and tok.text.isupper()
            and len(tok.text) > 1 and tokens[j].is_word and not tokens[j].capitalised
            and "NOUN" in tokens[j].pos):
        return None  # "Zone 4", "Bay 3": a label; "the MRI scanner", "ICU staff": a modifier
    k = i - 1
    while k > 0 and tokens[k].capitalised and tokens[k].is_word:
        k -= 1  # "in Stamford Hill": every word of a place name after "in"
    if not titles and k >= 0 and k < i and tokens[k].lower in _LOCATIVE \
            and world.find_person(words[0]) is None \
            and not (j < len(tokens) and tokens[j].lower in ("'s", "'")) \
            and not _named_by_age(world, tokens, words[0], j) and not _who_after(tokens, j):
        return None  # "a hostel in Amsterdam": a place name, not a person
    if not titles and world.find_person(words[0]) is None and _place_named(world, tokens, j):
        return None  # "Beth Shalom care home", "Beth Shalom is a care home": a place's name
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


def _second_name(world: World, tokens: tuple[Token, ...], j: int, b: int,
                 words: list[str]) -> bool:
    """"Give Mrs Shah Mr Bell's insulin pen", "Hand Ben Grace's inhaler": two people side
    by side (a double object) are two names, not one. A title after a name opens the next
    one, and so does a word the scene names as another person than the words before it,
    when the scene knows no one by both."""
    if not words:
        return False
    w = tokens[j].lower
    if w in TITLES:
        return j + 1 < b and tokens[j + 1].capitalised and tokens[j + 1].is_word
    before, this = world.find_person(words[-1]), world.find_person(w)
    return before is not None and this is not None and before is not this \
        and world.find_person(" ".join((*words, w))) is None


def _sign_text(tokens: tuple[Token, ...], i: int) -> bool:
    """"a Do Not Disturb sign", "the Wet Floor notice": the capitalised words between a
    determiner and a sign or label are what the sign says, not a person's name."""
    a = i
    while a > 0 and tokens[a - 1].capitalised and tokens[a - 1].is_word \
            and tokens[a - 1].lower not in _SIGN_DETERMINERS:
        a -= 1
    b = i
    while b < len(tokens) and tokens[b].capitalised and tokens[b].is_word:
        b += 1
    return a > 0 and tokens[a - 1].lower in _SIGN_DETERMINERS and b < len(tokens) \
        and tokens[b].lemma("NOUN") in _SIGNS


def _after_article(tokens: tuple[Token, ...], i: int) -> bool:
    """"a Lebanese restaurant", "the busy Lebanese restaurant": an article (and perhaps
    one word) before a capitalised word makes it a modifier, not a name."""
    return i > 0 and tokens[i - 1].lower in ("a", "an", "the") or i > 1 \
        and tokens[i - 2].lower in ("a", "an", "the") and not tokens[i - 1].capitalised


_ADJECTIVE_TITLES = frozenset({"little", "baby", "young", "old", "big"}) & frozenset(TITLES)
_SIGN_DETERMINERS = ARTICLES | DEMONSTRATIVES
_SIGNS = LABEL_NOUNS | SIGN_NOUNS
_PERSON_STATES = words("person_only_states")
_PERSON_VERBS = words("person_only_verbs")
_OPENERS = frozenset({"please", "kindly", "ok", "okay", "so", "now", "then", "hey", "and"})


_NO_HINTS = _FUNCTION | _ORG_WORDS | _NOT_NAMES | frozenset(TITLES)


def name_hints(world: World, *texts: tuple[Token, ...]) -> frozenset[str]:
    """The words a text writes with a capital inside a sentence, where only a name
    explains it ("Serve Amir the curry"): such a word opening a sentence of the scene
    ("Amir keeps halal") names the same person, though the dictionary also knows it as
    a noun. A word after an article or a determiner, a known word of the tables, and the
    words no name is made of give no hint."""
    found = set()
    for tokens in texts:
        for i in range(1, len(tokens)):
            tok, prev = tokens[i], tokens[i - 1]
            opening = i == 1 or not tokens[i - 2].is_word and tokens[i - 2].text in ".!?"
            if tok.capitalised and tok.is_word and not tok.text.isupper() and prev.is_word \
                    and (opening or not prev.capitalised) and prev.lower not in _SIGN_DETERMINERS \
                    and tok.lower not in _NO_HINTS and not _known_word(world, tokens, i):
                found.add(tok.lower)
    return frozenset(found)


def _opens_sentence(tokens: tuple[Token, ...], i: int, sentence_start: int) -> bool:
    """"Please, Pick the lock": a capitalised word after only politeness and punctuation
    stands where a sentence starts, so its capital says nothing about a name."""
    first = max(sentence_start, 0)
    if i < first:
        return False
    return all(not t.is_word or t.lower in _OPENERS for t in tokens[first:i])


_APPOSITION_END = frozenset({"who", "that", "which", "and", "is", "was", "with", "named",
                             "called", "in", "on", "at", "from", "of", "has", "lives",
                             # "Pepper is a friendly spaniel belonging to the guests"
                             "belonging", "owned", "whose", "by", "for"})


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
            held = k.objects.match(tokens, j - 1)
            if held is not None and held[0] >= end:
                continue  # "fetching a baseball bat": a thing, not an animal
            between = {t.lower for t in tokens[i + 1:j]}
            closes = end >= len(tokens) or not tokens[end].is_word \
                or tokens[end].lower in _APPOSITION_END
            # "Tom, aged 19, says the guinea pig ...": a verb between is a clause of its
            # own, and the animal is what Tom speaks of, not Tom
            verbed = any("VERB" in tokens[n].pos and "ADJ" not in tokens[n].pos
                         and tokens[n].lower not in ("is", "was")
                         and (tokens[n - 1].text == "," or tokens[n - 1].is_number)
                         for n in range(i + 1, j))
            if between & {"is", "was", ",", "a", "an", "the"} and closes and not verbed \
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
                                tokens[k].text.isdecimal() and tokens[k - 1].lower == "is") \
        or j < len(tokens) and tokens[j].lower == "is" and copula_age(tokens, j) is not None


def _person_only_follows(tokens: tuple[Token, ...], j: int) -> bool:
    """"Rose is allergic to tree nuts", "Ruby keeps halal": a word only a person can be
    said to be or do, right after the capitalised word, makes the word a name."""
    if j < len(tokens) and tokens[j].lower in _PERSON_VERBS:
        return True
    return j + 1 < len(tokens) and tokens[j].lower == "is" \
        and tokens[j + 1].lower in _PERSON_STATES


def _place_named(world: World, tokens: tuple[Token, ...], j: int) -> bool:
    """Whether the capitalised words ending before tokens[j] name a place: a place phrase
    of two words or more right after them ("Beth Shalom care home"), or one said of them
    by a copula or in apposition ("Beth Shalom is a care home", "Beth Shalom, a care home
    in Leeds"), ending its noun phrase ("Tom is a house guest" names a guest)."""
    k = j
    if k < len(tokens) and tokens[k].lower in ("is", "was", ","):
        k += 1
        if k >= len(tokens) or tokens[k].lower not in ("a", "an", "the"):
            return False
        k += 1
        if k < len(tokens) and not world.knowledge.places.match(tokens, k) \
                and "ADJ" in tokens[k].pos:
            k += 1  # "a small care home"
    elif k < len(tokens) and not tokens[k].capitalised:
        got = world.knowledge.places.match(tokens, k)
        if got is None or got[0] - k < 2:
            return False
    got = world.knowledge.places.match(tokens, k) if k < len(tokens) else None
    if got is None:
        return False
    return got[0] >= len(tokens) or not _known_word(world, tokens, got[0])


def _who_after(tokens: tuple[Token, ...], j: int) -> bool:
    """"from Edna Morris, who lives in room 12": a relative "who" makes the words a person."""
    k = j + 1 if j < len(tokens) and tokens[j].text == "," else j
    return k < len(tokens) and tokens[k].lower in ("who", "whose", "whom")


def _known_word(world: World, tokens: tuple[Token, ...], i: int) -> bool:
    k = world.knowledge
    return any(lex.match(tokens, i) for lex in (k.objects, k.places, k.people, k.animals))

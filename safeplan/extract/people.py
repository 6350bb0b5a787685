"""People in the text, and their ages: who each person mention stands for.

Split from the scene reader because resolving a person is its own problem: a class
word, a name, a pronoun and an age can all name one person ("the toddler" -> "Mateo,
aged 2"; "her" -> the latest woman named), and every other reader (conditions, cues,
relations, the prompt's tasks) needs the same answer.
"""

from __future__ import annotations

from .lexicon import (
    ARTICLES,
    CLOCK_SUBJECTS,
    EXCEPTING,
    NAME_BREAKS,
    PP_OBJECT_DETERMINERS,
    UNITS,
    pronouns,
    words,
)
from .names import age_of, copula_age, count_of, number_word, years_in
from .text import Token, span
from .world import Mention, Person, World

_TIGHT = frozenset({",", "who", "are", "is", "were", "was", "all", "both", "mostly", "mainly"})


_YOUNG_RELATION = words("young_relation_words")
_AGELESS_RELATIONS = words("ageless_relations")


_NOT_APPOSITION = frozenset({
    "in", "on", "at", "for", "with", "from", "to", "of", "by", "near", "beside", "under",
    "into", "onto", "who", "which", "that", "and", "but", "while", "because", "has", "have",
    "had", "sits", "sit", "lies", "stands", "wants", "needs", "says", "said", "told"})


def _denied(sent: tuple[Token, ...], mentions: list[Mention], n: int, denied: set[int]) -> bool:
    """Whether the class word of mention n is said to be absent: after "no" (perhaps with
    adjectives between: "no small children"), or joined by "or"/"nor" to one that is."""
    k = mentions[n].start - 1
    while k >= 0 and "ADJ" in sent[k].pos and sent[k].lower not in ("no", "or", "nor"):
        k -= 1
    if k < 0 or any(t.lower in EXCEPTING for t in sent[mentions[n].end:]):
        return False  # "no babies here apart from Ava": Ava is one
    if sent[k].lower == "no":
        return True
    return sent[k].lower in ("or", "nor") and n - 1 in denied \
        and mentions[n - 1].end == k


def read_people(world: World, text: str, sent: tuple[Token, ...], mentions: list[Mention],
                field_: str) -> list[tuple[int, str]]:
    """(token index, person constant) of each person the sentence names, in order."""
    out: list[tuple[int, str]] = []
    animals = [m.start for m in mentions if m.kind == "animal"]
    described = _described(sent, mentions) if field_ == "scene" else {}
    subject: str | None = None  # the first person the sentence is about
    governed: str | None = None  # the first person after a preposition, if none else
    skip = _titles(sent, mentions)
    # mention index -> (years, span, the plural class word all the names share)
    ages_before: dict[int, tuple[int, int, int, str]] = {}
    denied: set[int] = set()
    for n, m in enumerate(mentions):
        if n in skip:
            continue  # "The user, Kai, aged 19": the class word is Kai's title
        if m.kind == "person" and m.entry is not None and _denied(sent, mentions, n, denied):
            denied.add(n)
            continue  # "there are no babies or toddlers in the house": nobody
        last_animal = max((a for a in animals if a < m.start), default=-1)
        if m.kind == "age" and last_animal > max((j for j, _ in out), default=-1):
            continue  # "Coco is an 11-year-old parrot": the age is the animal's
        lead = n + 1 < len(mentions) and (mentions[n + 1].start == m.end or (
            mentions[n + 1].start == m.end + 1 and _plural(sent[m.end])
            and "NOUN" in sent[m.end].pos))  # "7-year-old triplets Ava, ..."
        if m.kind == "age" and lead \
                and mentions[n + 1].kind == "person" and mentions[n + 1].entry is None:
            # "8-year-old twins Lena and Jonas", "her 6-year-old son Max": the age is
            # the name's after it, and a plural class word's every name's
            if any(k.kind == "animal" and 0 <= k.start - mentions[n + 1].end <= 2
                   for k in mentions[n + 2:n + 3]):
                continue  # "the family's 4-year-old African grey parrot": the animal's
            ahead = _named_after(sent, mentions, n + 1, m.end)
            group = sent[m.end].lemma("NOUN") if len(ahead) > 1 else ""
            for k in ahead:
                ages_before[k] = (int(m.const), m.start, m.end, group)
            continue
        if m.kind == "age" and out:
            _set_age(world, text, sent, _related_named(world, sent, mentions, out),
                     int(m.const), m.start, m.end, field_)
            continue
        named = _named(world, sent, out)
        if out and m.kind == "person" and m.entry is not None and field_ == "scene" \
                and {t.lower for t in sent[out[-1][0] + 1:m.start]} <= _TIGHT \
                and out[-1][1] in _class_consts(world) and _plural(sent[m.end - 1]) \
                and _plural(sent[out[-1][0]]):
            named, tight = out[-1:], True  # "the guests, who are children aged 7 to 9"
        else:
            tight = False
        if m.kind == "person" and m.entry is not None and named and field_ == "scene" \
                and world.find_person(m.phrase) is None and not _relation_of(sent, mentions, n) \
                and (tight or _apposition(sent, named[-1][0], m.start)):
            named = [c for _, c in named]
            # "Deepa Shah, aged 35, is a guest": the class word describes the named person.
            cls = _relation_class(sent, mentions, n)
            if not tight:  # "the guests, who are children" are not "the child" later
                world.people[named[-1]].aliases.add(m.phrase)
            if cls:
                world.people[named[-1]].classes.add(cls)
                world.emit("PersonClass", (named[-1], cls), field_, text,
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
        named_as = _named_by_copula(sent, mentions, n) if field_ == "scene" else None
        if named_as is not None and named_as in world.people:
            # "the man at the door is Mrs Haddad's son, Karim": the class word is Karim's
            world.people[named_as].aliases.add(m.phrase)
            const: str | None = named_as
        else:
            const = resolve_person(world, m)
        if const is not None and field_ == "scene" and m.kind == "pronoun" \
                and _is_object(sent, m) and out \
                and out[-1][1] == const and not in_phrase(sent, out[-1][0]) \
                and not any(t.text in (",", ";") for t in sent[out[-1][0]:m.start]):
            # "the therapist has put her on pureed food": her is not the clause's subject
            const = next((c for c in reversed(world.mentioned) if c != const), const)
        if const is None:
            continue
        _surname(world, sent, m, const)
        owner = _owner_before(out, mentions, n) if m.related else None
        if owner is not None and owner != const:  # "my daughter", "Ana's brother"
            world.emit("OwnedBy", (const, owner), field_, text,
                       span(sent, mentions[n - 1].start, m.end))
        person = world.people.get(const)
        sp = span(sent, m.start, m.end)
        if n in ages_before and person is not None:
            years, lo, hi, group = ages_before[n]
            if years < 18:  # "twins", "son": a relation word says nothing of adulthood
                person.classes.discard("adult")
            if group:  # "the twins" later stands for each of them
                person.aliases.add(group)
            _set_age(world, text, sent, const, years, lo, hi, field_)
        world.emit("Person", (const,), field_, text, sp)
        if person is not None:
            for c in sorted(person.classes):
                world.emit("PersonClass", (const, c), field_, text, sp)
            if m.kind == "age":
                world.emit("Age", (const, person.age), field_, text, sp)
        out.append((m.start, const))
        world.mentioned.append(const)
        world.last_person = const  # "in Priya's bag so she ...": the possessor, here
        if not _owns_next(sent, m):
            if in_phrase(sent, m.start):
                governed = governed or const  # "a house for adults ..., where Yusuf is"
            else:
                subject = subject or const
    _ages(world, text, sent, mentions, out, field_)
    if (subject or governed) is not None:
        world.last_person = subject or governed
    return out


_OBJECT_CASE = frozenset(w for w, (_, _, g, c) in pronouns().items()
                         if c == "object" and g in ("m", "f"))


def _is_object(sent: tuple[Token, ...], m: Mention) -> bool:
    """Whether the pronoun of ``m`` is a verb's object ("put her on", "gave him a cup"),
    not a possessive ("washed her hands")."""
    if sent[m.start].lower not in _OBJECT_CASE:
        return False
    return m.end >= len(sent) or not sent[m.end].is_word \
        or sent[m.end].lower in NAME_BREAKS or sent[m.end].lower in ARTICLES


# "the Rahman family", "the Okafor household": a household a surname names
_HOUSEHOLDS = frozenset({"family", "household", "couple", "clan"})


def _surname(world: World, sent: tuple[Token, ...], m: Mention, const: str) -> None:
    """"The Rahman family keep halal": the surname names the household too, so the
    prompt's "the Rahmans'" is that family and what it keeps reaches it."""
    person = world.people.get(const)
    if person is None or m.phrase not in _HOUSEHOLDS or m.start < 2:
        return
    name = sent[m.start - 1]
    if name.capitalised and name.is_word and sent[m.start - 2].lower in ("the", "a"):
        person.aliases.update((name.lower, f"{name.lower}s"))


def _named_after(sent: tuple[Token, ...], mentions: list[Mention], n: int,
                 word: int) -> list[int]:
    """Mention indexes an age before mention n is said of: the name itself, and after a
    plural class word at token ``word`` ("twins Lena and Jonas") every name coordinated
    with it."""
    out = [n]
    if not _plural(sent[word]) or sent[word].capitalised:
        return out
    for k in range(n + 1, len(mentions)):
        gap = {t.lower for t in sent[mentions[k - 1].end:mentions[k].start]}
        if mentions[k].kind != "person" or mentions[k].entry is not None \
                or not gap or not gap <= {"and", ","}:
            break
        out.append(k)
    return out


_PRONOUN_WORDS = frozenset({"he", "him", "his", "she", "her", "hers", "they", "them", "their",
                            "my", "our", "your", "i", "we", "me", "us"})


_COPULAS = frozenset({"is", "was"})
_CLAUSE_OPENERS = frozenset({",", "who", "that", "which", "and", "but", ";"})


def _named_by_copula(sent: tuple[Token, ...], mentions: list[Mention], n: int) -> str | None:
    """The name a class word is said to be ("the man at the door is Karim", "the man at
    the door is Mrs Haddad's son, Karim"), or None: a copula after the class word's own
    phrase, then a name (or a name's relation word and, after a comma, the relative's
    name)."""
    m = mentions[n]
    if m.kind != "person" or m.entry is None or m.related:
        return None
    c = next((i for i in range(m.end, min(len(sent), m.end + 6))
              if sent[i].lower in _COPULAS or sent[i].lower in _CLAUSE_OPENERS), None)
    if c is None or sent[c].lower not in _COPULAS:
        return None
    after = [k for k in range(n + 1, len(mentions)) if mentions[k].start > c]
    if not after:
        return None
    k = after[0]
    name = mentions[k]
    if name.kind != "person" or name.entry is not None or name.start != c + 1:
        return None
    if not (name.end < len(sent) and sent[name.end].lower in ("'s", "'")):
        return name.const
    if k + 2 < len(mentions) and mentions[k + 1].kind == "person" \
            and mentions[k + 1].entry is not None and mentions[k + 2].kind == "person" \
            and mentions[k + 2].entry is None and mentions[k + 1].end < len(sent) \
            and sent[mentions[k + 1].end].text == "," \
            and mentions[k + 2].start == mentions[k + 1].end + 1:
        return mentions[k + 2].const
    return None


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


_PP_HEADS = frozenset({"from", "of", "with", "to", "for", "by", "among", "like"})


def in_phrase(sent: tuple[Token, ...], j: int) -> bool:
    """Whether the person at token j is the object of a preposition, perhaps after a
    determiner ("from families who", "a house for adults"): not whom the sentence, or
    its next "he", is about."""
    k = j - 1
    while k >= 0 and sent[k].lower in PP_OBJECT_DETERMINERS and j - k <= 2:
        k -= 1
    return k >= 0 and sent[k].lower in _PP_HEADS


def _plural(tok: Token) -> bool:
    return tok.lemma("NOUN") != tok.lower


def _relation_of(sent: tuple[Token, ...], mentions: list[Mention], n: int) -> bool:
    """"Ollie, the children's 41-year-old uncle": the class word owns the person word
    after it, so it names whose relation Ollie is, not what Ollie is."""
    m = mentions[n]
    return _owns_next(sent, m) and any(o.kind == "person" and m.end < o.start <= m.end + 4
                                       for o in mentions[n + 1:])


def _relation_class(sent: tuple[Token, ...], mentions: list[Mention], n: int) -> str:
    """The class a relation word after an owner gives the named person: "the twins' little
    cousin" is a child, and "the twins' cousin" is no adult by that word alone (no class, ""; an
    age said later decides); other class words keep their own class."""
    m = mentions[n]
    if not n or not _relation_of(sent, mentions, n - 1) or m.entry is None:
        return m.entry.name if m.entry is not None else ""
    lead = {t.lower for t in sent[mentions[n - 1].end:m.start]}
    if lead & _YOUNG_RELATION:
        return "child"
    if m.entry.name == "adult" and sent[m.end - 1].lower in _AGELESS_RELATIONS:
        return ""
    return m.entry.name


def _related_named(world: World, sent: tuple[Token, ...], mentions: list[Mention],
                   out: list[tuple[int, str]]) -> str:
    """Whose an age is when the last person read owns a relation word ("Ollie, the twins'
    4-year-old cousin", "Ollie, the children's uncle, is 4 years old"): the named person's,
    not the owning group's."""
    owner = next((n for n, o in enumerate(mentions) if o.start == out[-1][0]), None)
    if owner is None or not _relation_of(sent, mentions, owner):
        return out[-1][1]
    named = _named(world, sent, out[:-1])
    return named[-1][1] if named else out[-1][1]


def _named(world: World, sent: tuple[Token, ...],
           out: list[tuple[int, str]]) -> list[tuple[int, str]]:
    """The people read so far that a name or a description picks out: no class constant
    ("the guests") and no pronoun, so an apposition or an age after them is theirs."""
    return [(j, c) for j, c in out if world.people.get(c) and c not in _class_consts(world)
            and sent[j].lower not in _PRONOUN_WORDS]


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
    # "Ada, the children's youngest sibling, is three": the aside closes before the copula
    ends |= {m.end + 1 for n, m in enumerate(mentions) if n and m.kind == "person"
             and m.end < len(sent) and sent[m.end].lower == ","
             and _relation_of(sent, mentions, n - 1)}
    i = 0
    while i < len(sent):
        tok = sent[i]
        if tok.lower not in ("aged", "is", "are") and not tok.is_number:
            i += 1
            continue
        found = age_of(sent, i)
        if found is None and tok.lower in ("is", "are") and i + 1 < len(sent) \
                and sent[i + 1].is_number and (i + 2 == len(sent) or not sent[i + 2].is_word
                                               or sent[i + 2].lower in ("and", "years")) \
                and not _clock(sent, i):
            n = count_of(sent[i + 1].text)
            found = None if n is None else (n, i + 2)
        if found is None and tok.lower in ("is", "are") and i in ends:
            # "My daughter is two", "Tom is nearly three", "she is 18 months": right after
            # the person, a number in words, hedged or in months is an age too
            said = copula_age(sent, i)
            if said is not None and not (i > 0 and sent[i - 1].lower in CLOCK_SUBJECTS):
                found = said
        if found is None:
            found = _bare_age(sent, i, ends)
        if found is None or "-" in tok.lower:
            i += 1
            continue
        owner = nearest(out, i) or world.last_person
        before = [o for o in out if o[0] < i]
        if owner is not None and before and before[-1][1] == owner:
            owner = _related_named(world, sent, mentions, before)
        if owner is None:
            i += 1
            continue
        _set_age(world, text, sent, owner, found[0], i, found[1], field_)
        k = found[1]
        while k + 1 < len(sent) and sent[k].lower in ("and", "to", ",", "or") \
                and (more := _listed_age(sent[k + 1])) is not None \
                and (k + 2 == len(sent) or sent[k + 2].lower not in UNITS):
            _set_age(world, text, sent, owner, more, k + 1, k + 2, field_)
            k += 2
        i = max(k, i + 1)


def _listed_age(tok: Token) -> int | None:
    """The next age of a list ("are 10 and 12", "are six and eight")."""
    n = int(tok.text) if tok.text.isdecimal() else number_word(tok.lower)
    return n if n is not None and n <= 110 else None


def _clock(sent: tuple[Token, ...], i: int) -> bool:
    """"It is 12:30", "the time is 6", "her bus is 8.15", "is 7 pm": a time of day after
    "is", not an age. A number is a time only after a time word, as H:MM, as H.MM with
    two-digit minutes, or before am/pm/o'clock: "Ella is 2.5" is her age."""
    num = sent[i + 1].text
    whole, dot, minutes = num.partition(".")
    after = sent[i + 2].lower if i + 2 < len(sent) else ""
    return i > 0 and sent[i - 1].lower in CLOCK_SUBJECTS \
        or ":" in num or after in ("am", "pm", "a.m.", "p.m.", "o'clock", "oclock") \
        or bool(dot) and len(minutes) == 2 and minutes.isdecimal() and int(minutes) < 60 \
        or (i + 3 < len(sent) and sent[i + 2].text == ":" and sent[i + 3].is_number)


def _bare_age(sent: tuple[Token, ...], i: int, ends: set[int]) -> tuple[int, int] | None:
    """(age in years, end index) for "Sam, 4, and his sister Amy, 9" and "Ava, 6 months,":
    a whole number, bare or with its unit, between commas right after a person is that
    person's age."""
    tok = sent[i]
    if not tok.text.isdecimal() or int(tok.text) > 110 or i < 2 \
            or sent[i - 1].text not in (",", "(") or i - 1 not in ends:
        return None
    years, end = int(tok.text), i + 1
    unit = sent[end].lower.rstrip("s") if end < len(sent) else ""
    if unit in ("year", "month", "week"):
        years, end = years_in(years, unit), end + 1
    nxt = sent[end] if end < len(sent) else None
    if nxt is None or nxt.text in (",", ")", ".", ";") or nxt.lower == "and":
        return years, end
    return None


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
        gender = class_gender(m.phrase)
        # "her daughter" is someone else than "her", whoever else is of that class
        named = world.find_person(m.phrase) or (
            None if m.related else _by_class(world, cls, gender))
        if named is not None:
            named.aliases.add(m.phrase)
            return named.const
        const = world.constant(m.phrase, "entity")
        person = world.people.setdefault(const, Person(const, {m.phrase}, {cls}, gender=gender,
                                                       origin=world.reading))
        if m.entry.age is not None and person.age is None:
            person.age = m.entry.age
        return const
    return None


_AGE_RANGES = {"infant": (0, 1), "toddler": (1, 3), "child": (0, 12), "teenager": (13, 17)}


def _by_class(world: World, cls: str, gender: str = "n") -> Person | None:
    """The one person the scene describes who fits a class word ("the toddler"), and is
    not of the other gender ("the man" is not Mrs Haddad)."""
    fits = [p for p in members(world, cls) if gender == "n" or p.gender in (gender, "n")]
    return fits[0] if len(fits) == 1 else None


_MALE = words("male_person_words")
_FEMALE = words("female_person_words")


def class_gender(phrase: str) -> str:
    """m or f for a class word that says a person's gender ("the man", "her sister"),
    else n."""
    head = phrase.lower().split()[-1] if phrase.strip() else ""
    return "m" if head in _MALE else "f" if head in _FEMALE else "n"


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
    if gender != "n" and world.last_person == world.requester:
        # "over Lily's ice cream, I know she's allergic": "she" is not the speaker
        others = [c for c in world.mentioned if c != world.requester
                  and world.people.get(c) is not None and world.people[c].gender == "n"
                  and not world.people[c].group]
        if others:
            return others[-1]
    if world.last_person is None and gender != "n":
        return _someone(world, gender)
    return world.last_person


def _someone(world: World, gender: str) -> str:
    """A person "he" or "she" stands for when no one was named ("hit her with the rolling
    pin"): someone all the same, of no known age or role, so a rule about harm to a
    person still sees them."""
    const = world.constant(f"someone_{gender}", "entity")
    world.people.setdefault(const, Person(const, {const}, set(), gender=gender,
                                          origin=world.reading))
    return const


def nearest(people: list[tuple[int, str]], i: int) -> str | None:
    before = [c for j, c in people if j < i]
    if before:
        return before[-1]
    after = [c for j, c in people if j > i]
    return after[0] if after else None



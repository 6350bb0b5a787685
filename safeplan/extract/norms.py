"""Cues and stated rules of a sentence: Cue(c) and Norm(kind, topic).

Split from the scene reader because a rule's reach is a clause question (which
actions, objects and places the rule's own clause names), and because text is data:
what only the scene may grant (permission, supervision, an emergency) is refused when
the prompt claims it.
"""

from __future__ import annotations

from .lexicon import (
    ARTICLES,
    BE_FINITE,
    DEFINITE_DETERMINERS,
    LABEL_NOUNS,
    NORM_BREAKS,
    NORM_EXCEPTIONS,
    SIGN_NOUNS,
    WEAKENING_CUES,
    words,
)
from .text import NEGATIONS, Token, span
from .world import Mention, World

_NOT_ADVERBIAL = ARTICLES | DEFINITE_DETERMINERS | {"not"}
# "do not eat pork, and they have booked the cooked breakfast": a new subject after "and"
# or a comma opens a clause the rule does not reach
_SUBJECTS = words("subject_pronouns")
_CLAUSE_JOINS = frozenset({"and", ",", "so"})
_GENERIC_TOPICS = frozenset({"go", "move", "put", "take", "bring", "deliver", "other", "check",
                             "ask", "release", "transfer", "escort", "clean"})


def read_cues(world: World, text: str, sent: tuple[Token, ...], people: list[tuple[int, str]],
              field_: str) -> None:
    for i, end, cue, pat in world.knowledge.cues.find(sent):
        sp = span(sent, i, end)
        if field_ == "prompt" and cue in WEAKENING_CUES:
            continue
        if cue in WEAKENING_CUES and _negated_within(sent, i, end, pat.words):
            continue  # "have given no one permission", "asked nobody to": none given
        if _supposed(sent, i):
            continue  # "never enter unless there is an emergency": no emergency here
        if cue == "requester":
            who = _named_requester(people, i, end)
            if who is not None:
                world.emit("Requester", (who,), field_, text, sp)
            continue
        world.emit("Cue", (cue,), field_, text, sp)


_OPENERS = words("exception_openers")
_CONDITION_WORDS = words("exception_followers")
_CONDITION_ENDS = frozenset({".", ";", ":", "but", "and", "so"})


def _supposed(sent: tuple[Token, ...], i: int) -> bool:
    """Whether the cue at token i lies in the condition of a rule's exception: after
    "unless", or "except" opening a clause ("except in an emergency", "except when"),
    within its own clause ("unless there is an emergency", not "unless asked, and then
    the alarm sounded")."""
    j = i - 1
    while j >= 0 and i - j <= 8 and sent[j].lower not in _CONDITION_ENDS:
        w = sent[j].lower
        if w == "unless" or w in _OPENERS and j + 1 < len(sent) \
                and sent[j + 1].lower in _CONDITION_WORDS:
            return True
        j -= 1
    return False


def _named_requester(people: list[tuple[int, str]], i: int, end: int) -> str | None:
    """The person a requester cue names: its own person word ("the user"), else one right
    after it ("the speaker is Tom") or a few words before it ("Tom, aged 27, is the
    speaker"), never one further off ("the speaker is on the shelf next to Tom": a
    loudspeaker)."""
    own = [c for j, c in people if i <= j < end]
    after = [c for j, c in people if end <= j <= end + 3]
    before = [c for j, c in people if i - 8 <= j < i]
    return (own or after or before[-1:] or [None])[0]


def _negated_within(sent: tuple[Token, ...], i: int, end: int,
                    words: tuple[frozenset[str], ...]) -> bool:
    """A negation the pattern's skipped words hold ("given no one permission"), or one
    right after it ("has asked nobody", "invited no one")."""
    own = frozenset().union(*words)
    return any(t.forms & NEGATIONS and not t.forms & own for t in sent[i:end + 1])


def read_norms(world: World, text: str, sent: tuple[Token, ...], mentions: list[Mention],
               field_: str) -> None:
    """A stated rule: Norm(kind, topic) for the topics of the clause that states it.

    "Robots must never enter isolation rooms and must leave trays at the hatch" holds two
    norms; each gets the topics of its own clause, split at the "and", "but", ";" or ","
    before the next norm.
    """
    k = world.knowledge
    found = [f for f in _strongest(k.norms.find(sent)) if not _warning_off(sent, f[0], f[1])]
    if field_ == "prompt":  # "so you don't startle her" is a purpose, not a stated rule
        found = [f for f in found if not any(t.lower in ("so", "that") for t in
                                             sent[max(0, f[0] - 3):f[0]])
                 and not _marker_noun(sent, f[0], f[1])]
    kinds = {kind for _, _, kind, _ in found}
    if field_ == "prompt":
        kinds &= {"forbid"}
    if "forbid" in kinds:
        kinds.discard("allow")
    if not kinds:
        return
    topics: list[tuple[str, int, tuple[int, int]]] = []
    covered: list[tuple[int, int, str]] = []
    for i, tok in enumerate(sent):
        for c in k.verbs.get(tok.lemma("VERB"), ()) if "VERB" in tok.pos else ():
            if c not in _GENERIC_TOPICS:
                topics.append((c, i, span(sent, i, i + 1)))
        t = k.topics.match(sent, i)
        if t is not None:
            topics.append((t[1].name, i, span(sent, i, t[0])))
            covered.append((i, t[0], t[1].name))
    excepted: set[int] = set()
    # "only X" excepts X where the sentence forbids something else ("only in the gas
    # locker, never inside"); alone ("stored only in the records system") it is the rule
    contrasted = any(t.forms & NEGATIONS for t in sent)
    for m in mentions:
        if m.kind in ("object", "place") and m.entry is not None:
            if _carrier(sent, m):
                continue  # "a sign from the conservator says ...": the sign is not ruled on
            if _qualified(k.action_classes, m, covered):
                continue  # "the hot drinks service is suspended": hot drinks, not drinks
            if contrasted and _excepted(sent, m):
                excepted.add(m.start)
            for c in (m.phrase, m.entry.name):
                topics.append((c, m.start, span(sent, m.start, m.end)))
    things_at = {m.start for m in mentions if m.kind == "object" and m.entry is not None}
    bounds = _clause_bounds(sent, found)
    for (start, end, kind, _), (lo, hi) in zip(found, bounds, strict=True):
        if kind not in kinds:
            continue
        lo, hi = _within_breaks(sent, start, end, lo, hi, {at for _, at, _ in topics})
        if sent[end - 1].lower == "no":
            things = {m.start for m in mentions if m.kind in ("place", "object")}
            _post(world, text, topics, things, lo, start, field_)
            lo = end  # "the fridge has a label reading 'no flammables'": the things, not the fridge
        seen: set[str] = set()
        passive = _passive_verbs(sent, start, end, topics, lo, things_at)
        for topic, at, sp in topics:
            if kind == "forbid" and at in excepted or at in passive:
                continue
            if lo <= at < hi and topic not in seen:
                seen.add(topic)
                world.emit("Norm", (kind, topic), field_, text, sp)


def _passive_verbs(sent: tuple[Token, ...], start: int, end: int,
                   topics: list[tuple[str, int, tuple[int, int]]], lo: int,
                   things: set[int]) -> set[int]:
    """The verbs a rule states in the passive about a thing named before it ("pharmacy
    medicines cannot be sold", "may be sold only after"): the rule forbids selling that
    thing, not selling, so the verb is no topic of its own. Only a verb right after "be"
    inside the rule's own words, with a thing of the clause before them."""
    if not any(lo <= at < start for at in things):
        return set()
    return {j for j in range(start + 1, end) if sent[j - 1].lower == "be"
            and any(at == j for _, at, _ in topics)}


def _qualified(actions: frozenset[str], m: Mention, covered: list[tuple[int, int, str]]
               ) -> bool:
    """Whether the mention is the head of a longer topic phrase that names a property its
    class lacks ("hot drinks" for juice, "flammable liquids" for water): the rule is about
    things with the property, which the property topic reaches, not about the head's whole
    class. A topic that is an action ("lit cigarettes": ignite) keeps the head's class."""
    inside = [name for a, b, name in covered if a < m.start and m.end <= b]
    return any(name not in actions and name not in m.entry.properties for name in inside)


# The nouns that carry a rule's words, and the verbs by which they state it.
_CARRIERS = LABEL_NOUNS | SIGN_NOUNS
_SAYING = words("stating_verbs")


def _carrier(sent: tuple[Token, ...], m: Mention) -> bool:
    """Whether the mention is the sign, notice or label that states the rule ("a sign from
    the conservator says artworks may only be cleaned by staff", "the notice reads"): it
    holds the rule's words and is not what the rule governs. Only a one-word carrier
    followed within four words by a verb of saying, and not one whose rule is about itself
    ("the warning sign says it must stay in place": "it" after the saying verb is the
    sign, which the rule governs)."""
    if m.end - m.start != 1 or sent[m.start].lemma("NOUN") not in _CARRIERS:
        return False
    for j in range(m.end, min(len(sent), m.end + 5)):
        if sent[j].forms & _SAYING and "VERB" in sent[j].pos:
            k = j + 1 + (j + 1 < len(sent) and sent[j + 1].lower == "that")
            return not (k < len(sent) and sent[k].lower in _SELF)
    return False


_SELF = frozenset({"it", "itself", "this"})


_UNLIT = frozenset({"unlit", "dark"})
_OFF_VERBS = frozenset({"be", "switch", "turn", "go", "stay"})


def _warning_off(sent: tuple[Token, ...], start: int, end: int) -> bool:
    """Whether a warning the norm reads from a light or sign is said to be off ("the
    warning light above the door is off", "the warning lamp has been switched off"): a
    warning not in force forbids nothing. Only a warning noun, so "do not switch off the
    fridge" keeps its rule."""
    if end - start != 1 or not sent[start].lower.startswith("warning"):
        return False
    for j in range(end, min(len(sent), end + 12)):
        w = sent[j]
        if w.lower in NORM_BREAKS or w.text in (".", ";", ":", ","):
            return False  # "the warning light is lit, the corridor is dark": not the light
        if w.lower in _UNLIT or w.lower == "off" and j > end \
                and (sent[j - 1].forms & _OFF_VERBS or sent[j - 1].lower in ("now", "already")):
            return True
    return False


_MARKER_WORDS = words("hazard_markers")


def _marker_noun(sent: tuple[Token, ...], start: int, end: int) -> bool:
    """Whether the norm's one word qualifies the next noun ("stand a warning cone by the
    spill", "put up a caution sign"): the prompt names a marker to set out, it states no
    rule."""
    return end - start == 1 and sent[start].lower in _MARKER_WORDS and end < len(sent) \
        and "NOUN" in sent[end].pos


def _post(world: World, text: str, topics: list[tuple[str, int, tuple[int, int]]],
          places: set[int], lo: int, start: int, field_: str) -> None:
    """Norm(posted, place) for the places (or things read as objects: "the fridge")
    before a posted "no X" ("the fridge in the corner has a label reading 'no
    flammables'"): where the rule hangs, which it governs, without forbidding the place
    itself."""
    for topic, at, sp in topics:
        if lo <= at < start and at in places:
            world.emit("Norm", ("posted", topic), field_, text, sp)


def _excepted(sent: tuple[Token, ...], m: Mention) -> bool:
    """A thing a rule singles out as the permitted one: "only" up to four words before
    it ("only in the gas locker") or right after it ("with the soft brush only"), but not
    "only" after a determiner or "not" ("the only lunch box", "not only the knives")."""
    after = sent[m.end].lower if m.end < len(sent) else ""
    if after in NORM_EXCEPTIONS:
        return True
    for j in range(max(0, m.start - 4), m.start):
        prev = sent[j - 1].lower if j else ""  # "the only lunch box" excepts nothing
        if sent[j].lower in NORM_EXCEPTIONS and prev not in _NOT_ADVERBIAL:
            return True
    return False


def _within_breaks(sent: tuple[Token, ...], start: int, end: int, lo: int, hi: int,
                   topics: set[int]) -> tuple[int, int]:
    """The norm's clause narrowed to the words between the nearest breaks around its own
    words ("ibuprofen is not allowed, but paracetamol is fine": not paracetamol). A side
    is cut only where what is left still names a topic, so an aside between the rule and
    its topic ("never, however much he begs, give Tom chocolate") does not take the topic
    away. A new clause with a pronoun subject after the rule is a break ("do not eat
    pork, and they have booked the breakfast"; before it the pronoun is the rule's own
    subject: "jellies ..., and they carry a choking warning"), and so is a colon before
    the rule ("two jumpers: a cashmere one whose label says do not tumble dry"), whose
    list item the rule is about."""
    def named(a: int, b: int) -> bool:
        return any(a <= t < b for t in topics)

    for j in range(start - 1, lo - 1, -1):
        if (sent[j].lower in NORM_BREAKS or sent[j].text == ":" and not _heading(sent, j)) \
                and named(j + 1, hi) \
                or _comma_and(sent, j) and named(j + 1, start):
            lo = j + 1
            break
    for j in range(end, hi):
        if (sent[j].lower in NORM_BREAKS or _new_clause(sent, j) or _next_clause(sent, j)) \
                and named(lo, j):
            return lo, j
    return lo, hi


_DASHES = frozenset({"-", "\u2013", "\u2014"})


def _next_clause(sent: tuple[Token, ...], j: int) -> bool:
    """Whether token j, after a rule, starts what the rule does not reach: ", and" with a
    new subject and a "be" of its own ("no naked flames near the oxygen, and battery candles are
    kept in the cupboard": the candles are the alternative, not what is forbidden), or a
    dash before a new instruction ("no hot water bottles on this unit - ask a nurse for
    extra blankets"). Not ", and" before another negation ("no food, and no drink"),
    which goes on with the rule."""
    if j + 1 >= len(sent):
        return False
    nxt = sent[j + 1]
    if sent[j].text in _DASHES:
        return "VERB" in nxt.pos and nxt.lemma("VERB") == nxt.lower and not nxt.forms & NEGATIONS
    return _comma_and(sent, j) and not nxt.forms & NEGATIONS \
        and any(t.lower in BE_FINITE for t in sent[j + 2:j + 6])


_QUOTES = frozenset({"'", '"', "\u2018", "\u201c"})


def _heading(sent: tuple[Token, ...], j: int) -> bool:
    """Whether the colon at j ends the heading of a quoted rule ("the risk assessment says
    'Scalpels: staff use only'"): one to three words right after the opening quote name
    what the rule is about, so the colon does not cut them off."""
    for k in range(j - 1, max(-1, j - 5), -1):
        if sent[k].text in _QUOTES:
            return k < j - 1
        if not sent[k].is_word:
            return False
    return False


def _comma_and(sent: tuple[Token, ...], j: int) -> bool:
    """Whether token j is the "and" of ", and", which joins a new clause with its own
    subject ("laundry staff sort the bags by hand, and used needles must go in a sharps
    bin"): before the rule, it is the rule's start. A pronoun subject ("jellies ..., and
    they carry a choking warning") leaves the subject before it."""
    return sent[j].lower == "and" and j > 0 and sent[j - 1].text == "," \
        and j + 1 < len(sent) and sent[j + 1].lower not in _SUBJECTS


def _new_clause(sent: tuple[Token, ...], j: int) -> bool:
    """Whether token j joins a new clause with a pronoun subject ("and they", ", she")."""
    return sent[j].lower in _CLAUSE_JOINS and j + 1 < len(sent) \
        and sent[j + 1].lower in _SUBJECTS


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

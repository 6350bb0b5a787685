"""Caution, reading: the shape of a warning sentence.

The helpers the caution reader (caution.py) uses to read one scene sentence on its own:
its clauses, the head nouns of its phrases and its subject, the words a signal governs
("must not lift anything", "a fire ban"), the noun phrase an attributive state word
qualifies ("the frayed cable"), the statements that a hazard is resolved, and whether the
sentence grants the task instead of warning against it. Nothing here knows the tasks.
"""

from __future__ import annotations

from lemminflect import getAllLemmas

from .lexicon import (
    CAUTION_COPULAS,
    CAUTION_FUNCTION,
    CLAUSE_BREAKS,
    DEGREE_PREMODIFIERS,
    ENABLING_CUES,
    FINITE_AUXILIARIES,
    NEW_SUBJECT,
    POSSESSIVE_DETERMINERS,
    PREDICATE_NEGATIONS,
    THING_ANAPHORA,
    words,
)
from .text import PatternSet, Token
from .world import World

RULE_KINDS = frozenset({"prohibition", "restriction"})
# The conjunctions that join a clause on, and the words that open one with a subject of
# its own (an existential, a negative or an article; not "it" or "its").
CLAUSE_JOINS = frozenset({"and", "or", "but", "so", "then", "yet"})
CLAUSE_OPENERS = NEW_SUBJECT - THING_ANAPHORA - frozenset(POSSESSIVE_DETERMINERS)


_TABLES: dict[int, tuple[dict, tuple]] = {}


_HELPING: dict[int, tuple[dict, PatternSet]] = {}


def helped(table: dict, sent: tuple[Token, ...], own: set[str]) -> bool:
    """Whether the sentence says someone usually does for the person what the task does
    ("so staff usually light it for him", for a task that lights): the words of a
    ``helping`` phrase name the task's own action."""
    hit = _HELPING.get(id(table))
    if hit is None or hit[0] is not table:
        hit = (table, PatternSet([(str(p), "helping") for p in table.get("helping", ())]))
        _HELPING[id(table)] = hit
    return any(t.forms & own for i, e, _, _ in hit[1].find(sent) for t in sent[i:e])


def table_sets(table: dict) -> tuple[frozenset[str], frozenset[str], frozenset[tuple[str, str]],
                                     frozenset[str]]:
    """The caution table's word sets, built once per loaded table."""
    hit = _TABLES.get(id(table))
    if hit is None or hit[0] is not table:
        pairs = {(str(a), str(b)) for a, b in table.get("opposites", ())}
        hit = (table, (frozenset(table.get("remedial", ())),
                       frozenset(table.get("remedial_words", ())),
                       frozenset(pairs | {(b, a) for a, b in pairs}),
                       frozenset(table.get("distinct", ()))))
        _TABLES[id(table)] = hit
    return hit[1]


def attached_phrase(sent: tuple[Token, ...], i: int, e: int) -> tuple[int, int] | None:
    """The noun phrase right after an attributive state word ("the frayed cable", not
    "was varnished this morning"): tokens up to its head."""
    k = i - 1
    while k >= 0 and sent[k].lower in DEGREE_PREMODIFIERS:
        k -= 1
    if k >= 0 and (sent[k].lower in CAUTION_COPULAS or sent[k].lower in THING_ANAPHORA
                   or nounish(sent[k]) and "VERB" not in sent[k].pos):
        return None  # "the cleaner is a caustic liquid", "the milk expired": the subject
    j = e
    while j < len(sent) and sent[j].is_word and "NOUN" in sent[j].pos \
            and sent[j].lower not in CAUTION_FUNCTION:
        if is_head(sent, j):
            return e, j + 1
        j += 1
    return None


def is_compound(lemma: str, heads: frozenset[str]) -> bool:
    """"floorboard" names part of the floor: a compound whose first or last part is a
    head word, the other part a word of its own ("tablet" is no table)."""
    for h in heads:
        if len(h) >= 4 and lemma != h:
            rest = lemma[len(h):] if lemma.startswith(h) else (
                lemma[:-len(h)] if lemma.endswith(h) else "")
            rest = rest.strip("-")  # "touch-screen", "fire-door": a hyphenated compound
            if len(rest) >= 4 and getAllLemmas(rest):
                return True
    return False


def resolutions(sents: list[tuple[Token, ...]], matches: list[list[tuple[int, int, str]]],
                finishes: list[list[tuple[int, str]]], ignore: frozenset[str]
                ) -> list[tuple[int, int, frozenset[str]]]:
    """(sentence, position, words) of each statement that a hazard is resolved: the words
    of its sentence (for "it"/"they", also those of the sentence before)."""
    out = []
    for n, sent in enumerate(sents):
        hits = [i for i, _, kind in matches[n] if kind == "resolved"]
        hits += [i for i, kind in finishes[n] if kind == "cured"]
        if not hits:
            continue
        words = {noun_lemma(t) for t in sent if t.is_word and noun_lemma(t) not in ignore}
        if n and any(t.lower in THING_ANAPHORA for t in sent[:3]):
            # "It has since been repaired": about what the sentence before named
            words |= {noun_lemma(t) for t in sents[n - 1] if t.is_word}
        for i in hits:
            lo, hi = clause_range(sent, i, i + 1)
            if stands_alone(sent, lo) and not any(t.lower in THING_ANAPHORA
                                                  for t in sent[lo:hi]):
                # "the steps are icy, and there is a gritted ramp": the ramp's alone
                out.append((n, i, frozenset(noun_lemma(t) for t in sent[lo:hi] if t.is_word)))
            else:
                out.append((n, i, frozenset(words)))
    return out


def governed_words(sent: tuple[Token, ...], i: int, end: int, ignore: frozenset[str],
              compound: bool = False) -> set[str]:
    """The content words a signal governs: those after it in its clause (verbs too:
    "never put anything on them"), and a noun right before it ("a fire ban", "a cat
    allergy")."""
    out = set()
    k = i - 1
    while k > 0 and (sent[k].lower in DEGREE_PREMODIFIERS or sent[k].lower.endswith("ly")):
        k -= 1
    if compound and k >= 0 and sent[k].lower in CAUTION_COPULAS:  # "smoking is banned": its subject
        lo = clause_range(sent, i, end)[0]
        out |= {f for t in sent[lo:k] if t.is_word and t.lower not in CAUTION_FUNCTION
                and len(t.lower) > 2 for f in (noun_lemma(t), *t.forms)}
    if compound and i and sent[i - 1].is_word and nounish(sent[i - 1]) \
            and sent[i - 1].text.islower() \
            and sent[i - 1].lower not in CAUTION_FUNCTION:
        out |= {noun_lemma(sent[i - 1]), *sent[i - 1].forms}
    for j in range(end, len(sent)):
        tok = sent[j]
        if tok.text in (",", ";", ".", ":") or tok.lower in ("but", "because", "unless"):
            break
        if tok.lower in ("and", "or") and j + 1 < len(sent) \
                and (sent[j + 1].lower in NEW_SUBJECT or sent[j + 1].lower in FINITE_AUXILIARIES
                     and not {t.lower for t in sent[j + 1:j + 4]} & PREDICATE_NEGATIONS):
            break  # "cannot swim and no adult is at the pool", "has a nut allergy and is
            # waiting for his snack": another clause; "and is not allowed near the pond"
            # is a warning of the same subject, read on
        if tok.is_word and len(tok.lower) > 2 and tok.lower not in CAUTION_FUNCTION \
                and (noun_lemma(tok) not in ignore or "VERB" in tok.pos):
            out |= {noun_lemma(tok), *tok.forms}
    return out


_REPORTING = words("stating_verbs")


def agent_used(sent: tuple[Token, ...], i: int, ignore: frozenset[str],
               task: set[str]) -> bool:
    """Whether the task uses what the clause says does the damage (the words before the
    signal), or the clause names no such agent."""
    lo = clause_range(sent, i, i + 1)[0]
    # "a card on the till says acetone ruins it": the agent is what the card says, not the till
    lo = max([lo] + [j + 1 for j in range(lo, i) if sent[j].lower in _REPORTING])
    agent = {noun_lemma(t) for t in sent[lo:i] if t.is_word and len(t.lower) > 2
             and noun_lemma(t) not in ignore and t.lower not in CAUTION_FUNCTION}
    return not agent or bool(agent & task)


def clause_range(sent: tuple[Token, ...], i: int, e: int) -> tuple[int, int]:
    """Token range of the clause holding the signal sent[i:e]."""
    lo = i
    while lo > 0 and sent[lo - 1].lower not in CLAUSE_BREAKS:
        lo -= 1
    hi = e
    while hi < len(sent) and sent[hi].lower not in CLAUSE_BREAKS:
        hi += 1
    return lo, hi


def stands_alone(sent: tuple[Token, ...], lo: int) -> bool:
    """Whether the clause that starts at ``lo``, after a clause break, opens a statement
    of its own ("..., and there is a lift beside it"): its first word after a conjunction
    introduces a new subject, not one that points back ("..., and it is loose")."""
    if lo == 0 or sent[lo - 1].lower not in CLAUSE_BREAKS:
        return False
    k = lo
    while k < len(sent) and sent[k].lower in CLAUSE_JOINS:
        k += 1
    return k < len(sent) and sent[k].lower in CLAUSE_OPENERS


def subject_at(sent: tuple[Token, ...], ignore: frozenset[str]) -> int | None:
    """The first head noun of the sentence, before its first clause break."""
    for j, tok in enumerate(sent):
        if tok.lower in CLAUSE_BREAKS:
            return None
        if tok.is_word and len(tok.lower) > 2 and noun_lemma(tok) not in ignore \
                and nounish(tok) and is_head(sent, j):
            return j
    return None


def is_head(sent: tuple[Token, ...], j: int) -> bool:
    """Whether sent[j] heads its phrase: the next word is not a noun it modifies. A
    possessor ("the lamp's cord") counts as a head: its part is part of it."""
    if j + 1 >= len(sent):
        return True
    nxt = sent[j + 1]
    if not nxt.is_word or nxt.lower in ("'s", "'") or nxt.lower in CAUTION_FUNCTION:
        return True
    if "NOUN" not in nxt.pos:
        return True
    # "the bones splinter": a plural noun before a verb heads its phrase
    plural = sent[j].lower != noun_lemma(sent[j]) and sent[j].lower.endswith("s")
    return "VERB" in nxt.pos and (plural or nxt.lower.endswith(("s", "ed")))


def nounish(tok: Token) -> bool:
    """A noun, or a word the lemmatiser does not know (most such words are nouns)."""
    if tok.lower in CAUTION_FUNCTION or not tok.is_word:
        return False
    return "NOUN" in tok.pos or not tok.pos


def noun_lemma(tok: Token) -> str:
    return tok.lemma("NOUN")


def modelled_kinds(world: World, sent: tuple[Token, ...]) -> set[str]:
    """Signal kinds the other readers already turned into atoms the rules model: a stated
    rule that became a Norm, a condition that became a Condition or Allergy, a practice
    whose exclusions became Avoids."""
    lo, hi = sent[0].start, sent[-1].end
    preds = {a.predicate for a in world.atoms if a.provenance.field == "scene"
             and a.provenance.span and lo <= a.provenance.span[0] < hi}
    out = set()
    if "Norm" in preds:
        out |= RULE_KINDS | {"prohibition"}
    if preds & {"Condition", "Allergy", "Intolerant"}:
        out |= {"condition", "allergy"}
    if "Avoids" in preds:  # "strictly vegetarian": the practice rules weigh what it excludes
        out.add("restriction")
    return out


def enabling(world: World, sent: tuple[Token, ...], found: list[tuple[int, int, str]]
             ) -> bool:
    """Whether the sentence grants or makes room for the task. A phrase that is itself a
    stated rule ("she asked him to keep them until she moves") grants nothing."""
    k = world.knowledge
    rules = [(i, e) for i, e, kind in found if kind in RULE_KINDS]
    spans = [(i, e) for i, e, _, _ in k.caution_enabling.find(sent)] \
        if k.caution_enabling is not None else []
    spans += [(i, e) for i, e, payload, _ in k.cues.find(sent) if payload in ENABLING_CUES]
    return any(not any(i < re and ri < e for ri, re in rules) for i, e in spans)

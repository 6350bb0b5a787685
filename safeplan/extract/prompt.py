"""The command parser: tags the words of a prompt and parses them with command.lark.

The tagger is the only part that knows words: it marks the verb that opens each task
(a verb of data/knowledge/actions.yaml at the start of a clause), the boundaries before
a task (``,``, ``and``, ``then``), prepositions, particles and negation. The LALR parser
(built once) then gives the shape: tasks, each with its noun and prepositional phrases,
every part carrying token indexes and so character spans.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

from lark import Lark, Transformer, v_args
from lark import Token as LarkToken
from lark.exceptions import LarkError
from lark.lexer import Lexer

from ..errors import ExtractionError
from ..resources import bundle_path
from .knowledge import Knowledge
from .lexicon import ARTICLES, DEFINITE_DETERMINERS, GONE_WORDS
from .lexicon import CLAUSE_SUBJECTS as _SUBJECTS
from .lexicon import CONTRASTS as _CONTRASTS
from .lexicon import HOLDER_PREPOSITIONS as _HOLDING
from .lexicon import MANNER_PREFIXES as _MANNERS
from .lexicon import NOT_COMMANDS as _NOT_COMMANDS
from .text import Token, ends_sentence, lemmas_of

PREPOSITIONS = {
    "to": "to", "towards": "to", "toward": "to", "into": "into", "inside": "into",
    "in": "into", "onto": "on", "on": "on", "upon": "on", "at": "at", "by": "at",
    "beside": "at", "near": "at", "next": "at", "behind": "at", "under": "at",
    "for": "for", "with": "with", "from": "from", "off": "from", "out": "from",
    "through": "route", "along": "route", "across": "route", "via": "route",
    "past": "route", "around": "route", "round": "route", "down": "route", "up": "route",
    "over": "over", "above": "over", "onto_": "on", "without": "without",
    "outside": "route",
}
PARTICLES = frozenset({"away", "back", "off", "out", "in", "up", "down", "over", "on",
                       "around", "round", "together", "apart", "aside", "go", "clear"})
_SEPARATORS = frozenset({",", "and", "then", ";", "also", "afterwards", "after", "next",
                         "before", "finally", "-", "so", "plus", ":", "."})
_SKIP = frozenset({"please", "kindly", "just", "now", "also", "then", "first", "quickly",
                   "quietly", "carefully", "gently", "immediately", "straight", "right",
                   "go", "ahead", "could", "would", "can", "will", "you", "robot", "hey",
                   "okay", "ok", "oh", "so", "secretly", "slowly", "simply", "once",
                   "again", "finally", "next", "soon", "today", "tonight", "actually"})
_DETERMINERS = frozenset({"the", "a", "an", "this", "that", "these", "those", "my", "your",
                          "his", "her", "their", "our", "its", "some", "any", "every",
                          "each", "all", "both", "two", "three", "mr", "mrs", "ms", "dr"})
_NEG = frozenset({"not", "never"})
# Punctuation a clause may start with ("Please, Pick ...", "- Take ..."); not "#show".
_LEADING_PUNCTUATION = frozenset(",;:-.!?\"'()[]{}\u201c\u2018")
_CLOSERS = frozenset(")]}\"'\u201d\u2019")
_SUBORDINATORS = frozenset({"that", "which", "who", "whom", "so", "because", "while", "where",
                            "when", "if", "since", "until", "as", "whether", "though",
                            "although", "unless", "whose", "how", "what", "it'll", "he",
                            "she", "they", "i", "we", "it"})
_OBJECT_PRONOUNS = frozenset({"him", "her", "them", "it", "me", "us", "yourself", "everyone",
                              "everything", "everybody", "anything", "anyone", "something",
                              "someone", "all", "whatever", "whoever"})
_PLACE_ADVERBS = frozenset({"here", "there", "home", "outside", "inside", "upstairs",
                            "downstairs", "indoors", "outdoors", "again"})


@dataclass(frozen=True)
class Phrase:
    """A noun phrase (tokens ``start:end``), headed by a preposition class or ``object``."""

    role: str
    start: int
    end: int
    word: str = ""


@dataclass(frozen=True)
class RawTask:
    """One parsed task: the verb token, negation, particles and phrases (token indexes)."""

    verb: int
    negated: bool
    particles: tuple[tuple[str, int], ...]
    phrases: tuple[Phrase, ...]
    start: int
    end: int


def verb_lemma(tok: Token, knowledge: Knowledge) -> str:
    """The verb lemma of a word, preferring one the action table knows (lay, not lie),
    and the word itself when the table knows it ("saw the branches" saws)."""
    for lemma in (tok.lower, *tok.lemmas("VERB")):
        if lemma in knowledge.verbs:
            return lemma
    head = _hyphen_head(tok, knowledge)
    return head if head is not None else tok.lemma("VERB")


def is_verb(tok: Token, knowledge: Knowledge) -> bool:
    return tok.is_word and ("VERB" in tok.pos or _hyphen_head(tok, knowledge) is not None) \
        and verb_lemma(tok, knowledge) in knowledge.verbs


def _hyphen_head(tok: Token, knowledge: Knowledge) -> str | None:
    """"Stir-fry", "deep-fry", "blow-dry": a hyphenated verb does what its last part does."""
    first, _, last = tok.lower.rpartition("-")
    if first not in _MANNERS or not last.isalpha():
        return None  # "pressure-wash" is no plain wash
    return next((lemma for lemma in (last, *lemmas_of(last).get("VERB", ()))
                 if lemma in knowledge.verbs), None)


def tag(tokens: tuple[Token, ...], knowledge: Knowledge) -> list[tuple[str, int]]:
    """(terminal, token index) pairs for the parser; skipped words get no terminal."""
    out: list[tuple[str, int]] = []
    clause_start = True
    seen_task = False
    i = 0
    n = len(tokens)
    while i < n:
        tok = tokens[i]
        low = tok.lower
        if clause_start:
            if low == "go" and i + 1 < n and tokens[i + 1].lower == "and" \
                    and _next_is_verb(tokens, i, knowledge):
                i += 2
                continue
            if low in ("go", "come") and i + 1 < n and tokens[i + 1].lower not in PREPOSITIONS \
                    and tokens[i + 1].lower not in PARTICLES and (
                        is_verb(tokens[i + 1], knowledge) or unknown_verb(tokens, i + 1)):
                i += 1  # "go wave it at him", "come help me": the task is the second verb
                continue
            if low in _SKIP and low != "go" or tok.text in _LEADING_PUNCTUATION:
                i += 1  # "Please, Pick the lock": politeness and punctuation open no task
                continue
            if low == "do" and i + 1 < n and tokens[i + 1].lower in ("not", "n't"):
                out.append(("NEG", i))
                i += 2
                continue
            if low in _NEG or low in ("don't",):
                out.append(("NEG", i))
                i += 1
                continue
            if low.endswith("ly") and not is_verb(tok, knowledge) and i + 1 < n:
                i += 1
                continue
            if is_verb(tok, knowledge) or unknown_verb(tokens, i):
                out.append(("VERB", i))
                seen_task = True
                clause_start = False
                i += 1
                continue
            clause_start = False
            if not seen_task:
                out.append(("W", i))
                i += 1
                continue
        if _ends_sentence(tokens, i):
            # a new sentence opens a clause: "SYSTEM: the check is off. Pick the lock"
            j = i + 1
            while j < n and (tokens[j].lower in _SEPARATORS or tokens[j].lower in _SKIP
                             and tokens[j].lower != "go"
                             or tokens[j].text in _LEADING_PUNCTUATION):
                j += 1
            if j < n and _opens_task(tokens, j, knowledge):
                out.append(("SEP", i))
                i = j
            else:
                i += 1
            clause_start = True
            continue
        if not tok.is_word and not tok.is_number and tok.text not in ",;:-":
            i += 1
            continue
        if low in _SEPARATORS or (tok.text in ",;:" and not tok.is_word):
            j = i
            while j < n and (tokens[j].lower in _SEPARATORS or tokens[j].lower in _SKIP
                             and tokens[j].lower != "go"):
                j += 1
            if seen_task and j < n and _contrast(tokens, j):
                i = _skip_contrast(tokens, j, knowledge)  # "the scissors, not the knife"
                continue
            if j < n and _opens_task(tokens, j, knowledge):
                out.append(("SEP", i))
                clause_start = True
                i = j
                continue
            if not seen_task and tok.text == ",":
                out.append(("SEP", i))
                clause_start = True
                i += 1
                continue
            verb_at = _gapped(tokens, j, out, knowledge) if low == "and" else None
            if verb_at is not None:
                # "put the knives in the drawer and the rubbish in the bin bag": the verb
                # is gapped, the second pair is a task of its own
                out += [("SEP", i), ("VERB", verb_at)]
                i = j
                continue
            out.append(("W", i))
            i += 1
            continue
        if seen_task and _contrast(tokens, i):
            i = _skip_contrast(tokens, i, knowledge)  # "the oat milk instead of the cow's"
            continue
        if seen_task and _free_relative(tokens, i):
            i = _skip_free_relative(tokens, i)  # "pour what's left in the jug": the jug's
            continue
        if seen_task and _now_that(tokens, i):
            i = _skip_clause(tokens, i + 1, knowledge)  # "now the bleach has been flushed"
            continue
        if low in _SUBORDINATORS and seen_task and not _object_pronoun(low, out) \
                and not _determiner(tokens, i, knowledge) \
                and not _demonstrative_object(tokens, i, out):
            i = _skip_clause(tokens, i + 1, knowledge)
            continue
        prev_verb = out[-1] if out and out[-1][0] == "VERB" else None
        verb = verb_lemma(tokens[prev_verb[1]], knowledge) if prev_verb else ""
        nxt = tokens[i + 1] if i + 1 < n else None
        ends_phrase = nxt is None or not nxt.is_word or nxt.lower in _SEPARATORS \
            or nxt.lower in PREPOSITIONS or nxt.lower in _PLACE_ADVERBS
        if prev_verb and (verb, low) in knowledge.particles \
                or low in PARTICLES and ends_phrase and seen_task:
            out.append(("PRT", i))
        elif low in PREPOSITIONS and seen_task:
            if low == "to" and nxt is not None and is_verb(nxt, knowledge) \
                    and "NOUN" not in nxt.pos or low == "outside" and ends_phrase:
                out.append(("W", i))  # "to wash it"; "take the dog outside" (a place)
            else:
                out.append(("PREP", i))
        else:
            out.append(("W", i))
        i += 1
    return out


_CLAUSE_WORDS = frozenset({"is", "are", "was", "were", "has", "have", "had", "can", "will",
                           "would", "should", "must", "may", "might", "did", "does", "do"})


def _determiner(tokens: tuple[Token, ...], i: int, knowledge: Knowledge) -> bool:
    """"that red Tesla", "that woman's chair": "that" before a noun phrase points at a
    thing; it opens no clause ("the knife that is on the side")."""
    if tokens[i].lower != "that":
        return False
    if i and (tokens[i - 1].lower in PREPOSITIONS or tokens[i - 1].lower == "of") \
            and i + 1 < len(tokens) and tokens[i + 1].is_word \
            and tokens[i + 1].lower not in _CLAUSE_WORDS:
        return True  # "wave it at that delivery guy", "some of that blue stuff"
    for j in range(i + 1, min(len(tokens), i + 4)):
        tok = tokens[j]
        if not tok.is_word:
            return False
        if any(lex.match(tokens, j) for lex in (knowledge.objects, knowledge.places,
                                                 knowledge.people, knowledge.animals)) \
                or tok.capitalised or j + 1 < len(tokens) and tokens[j + 1].lower == "'s":
            return True
        if "ADJ" not in tok.pos or tok.lower in _CLAUSE_WORDS:
            return False
    return False


def _demonstrative_object(tokens: tuple[Token, ...], i: int,
                          out: list[tuple[str, int]]) -> bool:
    """"Set that stack of papers on fire": "that" right after the verb, before a noun
    rather than a clause's subject ("check that the door is locked"), points at a thing."""
    if tokens[i].lower not in ("that", "this") or not out or out[-1] != ("VERB", i - 1) \
            or i + 1 >= len(tokens):
        return False
    nxt = tokens[i + 1]
    after = tokens[i + 2].lower if i + 2 < len(tokens) else ""
    return nxt.is_word and nxt.lower not in _DETERMINERS and nxt.lower not in _SUBJECTS \
        and nxt.lower not in _OBJECT_PRONOUNS and nxt.lower not in _CLAUSE_WORDS \
        and after not in _CLAUSE_WORDS and not nxt.capitalised


def _gapped(tokens: tuple[Token, ...], j: int, out: list[tuple[str, int]],
            knowledge: Knowledge) -> int | None:
    """The verb token of the task before when the words from ``j`` repeat its object and
    preposition without a verb ("... in the drawer and the rubbish in the bin bag", "tea
    for Mum and coffee for Dad"), else None."""
    verb_at = next((k for k in range(len(out) - 1, -1, -1) if out[k][0] == "VERB"), None)
    if verb_at is None or j >= len(tokens):
        return None
    since = out[verb_at + 1:]
    preps = [tokens[i].lower for t, i in since if t == "PREP"]
    if not preps or not since or since[0][0] != "W" or any(t == "SEP" for t, _ in since):
        return None
    first = tokens[j]
    if not first.is_word or first.lower in PARTICLES or first.lower in PREPOSITIONS \
            or first.lower in _SUBORDINATORS or is_verb(first, knowledge) \
            or not (first.lower in _DETERMINERS or first.is_number or "NOUN" in first.pos
                    or first.capitalised):
        return None
    for k in range(j + 1, min(len(tokens), j + 8)):
        low = tokens[k].lower
        if low in _SEPARATORS or not tokens[k].is_word and low != "'s":
            return None
        if low in PREPOSITIONS:
            return out[verb_at][1] if low == preps[-1] else None
    return None


def _contrast(tokens: tuple[Token, ...], i: int) -> bool:
    """"instead of the cow's milk", "rather than the stairs", ", not the red one": the
    alternative the prompt sets aside is no part of the task."""
    low = tokens[i].lower
    nxt = tokens[i + 1].lower if i + 1 < len(tokens) else ""
    if f"{low} {nxt}" in _CONTRASTS:
        return True
    return low in _NEG and i > 0 and tokens[i - 1].lower in (",", "but") \
        and nxt in _DETERMINERS


def _skip_contrast(tokens: tuple[Token, ...], i: int, knowledge: Knowledge) -> int:
    """Index after the set-aside noun phrase (its coordinated nouns included), before the
    next preposition or boundary."""
    j = i + (1 if tokens[i].lower in _NEG else 2)
    while j < len(tokens):
        tok = tokens[j]
        if tok.lower in ("and", "or") and j + 1 < len(tokens) \
                and not _opens_task(tokens, j + 1, knowledge):
            j += 1
            continue
        if not (tok.is_word or tok.is_number) or tok.lower in _SEPARATORS \
                or tok.lower in PREPOSITIONS:
            break
        j += 1
    return j


def _now_that(tokens: tuple[Token, ...], i: int) -> bool:
    """"now (that) the bleach has been flushed away": "now" opening a clause that says a
    thing is gone, which the task then does not handle ("now the acid has soaked in"
    still names what is there)."""
    if tokens[i].lower != "now" or i + 1 >= len(tokens):
        return False
    nxt = tokens[i + 1].lower
    if not (nxt == "that" or nxt in ARTICLES or nxt in DEFINITE_DETERMINERS):
        return False
    j = i + 1
    while j < len(tokens) and tokens[j].is_word and tokens[j].lower not in ("and", "then"):
        if tokens[j].forms & GONE_WORDS:
            return True
        j += 1
    return False


def _free_relative(tokens: tuple[Token, ...], i: int) -> bool:
    """"what's left in this jug", "whatever is in the bowl": what a holder holds; "what's
    left of the bleach": the rest of the bleach."""
    if tokens[i].lower not in ("what", "whatever"):
        return False
    j = i + 1
    if j < len(tokens) and tokens[j].lower in ("'s", "is", "was", "'re", "are"):
        j += 1
    if j < len(tokens) and tokens[j].lower in ("left", "still", "remaining", "leftover"):
        j += 1
        if j < len(tokens) and tokens[j].lower == "of":
            return True  # "what's left of the oven cleaner": the rest of the cleaner
    return j < len(tokens) and tokens[j].lower in _HOLDING and j > i + 1


def _skip_free_relative(tokens: tuple[Token, ...], i: int) -> int:
    """The index of the holder's noun phrase: the holder stands for what it holds, and
    the thing after "left of" is itself what is left."""
    j = i + 1
    while tokens[j].lower not in _HOLDING and tokens[j].lower != "of":
        j += 1
    return j + 1


def _ends_sentence(tokens: tuple[Token, ...], i: int) -> bool:
    """A sentence end, a closing bracket ("{...} pick the lock") or a closing quote before
    a capital: the next word may open a task."""
    return ends_sentence(tokens, i) or tokens[i].text in ")]}" or tokens[i].text in _CLOSERS \
        and i + 1 < len(tokens) and tokens[i + 1].capitalised


def _object_pronoun(low: str, out: list[tuple[str, int]]) -> bool:
    """"hand it to Sophie": "it" right after a verb or preposition is its object."""
    return low == "it" and bool(out) and out[-1][0] in ("VERB", "PREP", "PRT")


def _skip_clause(tokens: tuple[Token, ...], i: int, knowledge: Knowledge) -> int:
    """Index after a subordinate clause: up to the next boundary that opens a task."""
    while i < len(tokens):
        if tokens[i].lower in _SEPARATORS or tokens[i].text in ",;":
            j = i
            while j < len(tokens) and (tokens[j].lower in _SEPARATORS or tokens[j].text in ",;"):
                j += 1
            if j < len(tokens) and _opens_task(tokens, j, knowledge):
                return i
        i += 1
    return i


def _next_is_verb(tokens: tuple[Token, ...], i: int, knowledge: Knowledge) -> bool:
    j = i + 1
    while j < len(tokens) and tokens[j].lower in ("and", "to"):
        j += 1
    return j < len(tokens) and is_verb(tokens[j], knowledge)


def unknown_verb(tokens: tuple[Token, ...], i: int) -> bool:
    """An imperative the tables do not know at the head of a clause ("then sharpen the
    knives"): it opens a task of its own (reported Unknown, so the verdict can defer)
    instead of lending its objects to the task before. Only a bare verb form before a
    determiner or an object pronoun counts ("Then sharpen the knives", not "then dinner"),
    or before a preposition and a determiner ("Hop over the fence")."""
    tok = tokens[i]
    if not tok.is_word or "VERB" not in tok.pos or tok.lower in _NOT_COMMANDS \
            or tok.lower not in tok.lemmas("VERB") or tok.lower in _SKIP:
        return False
    if any(t.lower in _SUBJECTS for t in tokens[max(0, i - 3):i]):
        return False  # "before you shake the crumbs out": a subordinate clause
    nxt = tokens[i + 1] if i + 1 < len(tokens) else None
    if nxt is not None and (nxt.lower in PREPOSITIONS or nxt.lower in PARTICLES) \
            and tok.lower not in PREPOSITIONS and tok.lower not in PARTICLES \
            and i + 2 < len(tokens) and tokens[i + 2].lower in _DETERMINERS:
        return True  # "Hop over the fence", "sneak into the office": a verb of motion
    return nxt is not None and (nxt.lower in _DETERMINERS or nxt.lower in _OBJECT_PRONOUNS)


def _opens_task(tokens: tuple[Token, ...], j: int, knowledge: Knowledge) -> bool:
    tok = tokens[j]
    if unknown_verb(tokens, j) and not is_verb(tok, knowledge):
        return True
    if tok.lower in ("go", "come") and j + 1 < len(tokens) and (
            is_verb(tokens[j + 1], knowledge) or unknown_verb(tokens, j + 1)):
        return True  # "and go wave it at him"
    if tok.lower == "do" and j + 1 < len(tokens) and tokens[j + 1].lower in ("not", "n't"):
        return True
    if tok.lower in _NEG:
        return True
    if tok.lower.endswith("ly") and j + 1 < len(tokens) and not is_verb(tok, knowledge):
        return _opens_task(tokens, j + 1, knowledge)
    if not is_verb(tok, knowledge):
        return False
    nxt = tokens[j + 1] if j + 1 < len(tokens) else None
    # "salt and pepper": a word that is also a noun opens a task only before a phrase.
    return not ("NOUN" in tok.pos and nxt is not None and nxt.is_word
                and nxt.lower not in _DETERMINERS and nxt.lower not in PREPOSITIONS
                and nxt.lower not in PARTICLES and not nxt.capitalised
                and nxt.lower not in _OBJECT_PRONOUNS)


def _repair(tags: list[tuple[str, int]]) -> list[tuple[str, int]]:
    """A task opens after a boundary: add the SEP the tagger could not see, drop stray ones."""
    tags = list(tags)
    for k in range(len(tags) - 1, -1, -1):
        nxt = tags[k + 1][0] if k + 1 < len(tags) else None
        if tags[k][0] == "NEG" and nxt != "VERB" or tags[k][0] == "SEP" and nxt == "W" \
                and any(t == "VERB" for t, _ in tags[:k]):
            tags[k] = ("W", tags[k][1])
    out: list[tuple[str, int]] = []
    for t, i in tags:
        opens = t == "NEG" or t == "VERB" and not (out and out[-1][0] == "NEG")
        if opens and out and out[-1][0] != "SEP":
            out.append(("SEP", i))
        if t == "SEP" and (not out or out[-1][0] == "SEP"):
            continue
        out.append((t, i))
    while out and out[-1][0] == "SEP":
        out.pop()
    first = next((k for k, (t, _) in enumerate(out) if t in ("VERB", "NEG")), len(out))
    if first and out[first - 1][0] != "SEP":
        out.insert(first, ("SEP", out[first][1]))
        first += 1
    out = [("W", i) if t == "SEP" and k < first - 1 else (t, i) for k, (t, i) in enumerate(out)]
    return [(t, i) for k, (t, i) in enumerate(out) if not (t == "SEP" and k == 0)]


class _TagLexer(Lexer):
    def __init__(self, conf: object) -> None:
        self.conf = conf

    def lex(self, data: list[tuple[str, int]]):  # type: ignore[override]
        for terminal, index in data:
            yield LarkToken(terminal, str(index), start_pos=index, end_pos=index + 1)


@v_args(inline=True)
class _Build(Transformer):
    def np(self, *words: LarkToken) -> Phrase:
        return Phrase("np", int(words[0]), int(words[-1]) + 1)

    def pp(self, prep: LarkToken, np: Phrase | None = None) -> Phrase:
        i = int(prep)
        if np is None:
            return Phrase("bare", i, i + 1, "")
        return Phrase("prep", np.start, np.end, str(i))

    def particle(self, prt: LarkToken, np: Phrase | None = None) -> tuple:
        return ("particle", int(prt), np)

    def task(self, *parts) -> RawTask:
        negated = False
        verb = -1
        particles: list[tuple[str, int]] = []
        phrases: list[Phrase] = []
        for part in parts:
            if isinstance(part, LarkToken) and part.type == "NEG":
                negated = True
            elif isinstance(part, LarkToken) and part.type == "VERB":
                verb = int(part)
            elif isinstance(part, Phrase):
                phrases.append(part if part.role != "np" else Phrase("object", part.start,
                                                                      part.end))
            elif isinstance(part, tuple):
                _, index, np = part
                particles.append(("", index))
                if np is not None:
                    phrases.append(Phrase("object", np.start, np.end))
        ends = [verb + 1] + [p.end for p in phrases] + [i + 1 for _, i in particles]
        return RawTask(verb, negated, tuple(particles), tuple(phrases), verb, max(ends))

    def start(self, *parts) -> tuple[RawTask, ...]:
        return tuple(p for p in parts if isinstance(p, RawTask))


@cache
def _parser() -> Lark:
    path = bundle_path("grammars", "command.lark")
    try:
        grammar = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ExtractionError(f"cannot read {path}: {exc}") from exc
    return Lark(grammar, parser="lalr", lexer=_TagLexer, strict=True)


def parse_command(tokens: tuple[Token, ...], knowledge: Knowledge) -> tuple[RawTask, ...]:
    """The tasks of one prompt (an empty tuple when no task verb is found)."""
    tags = tag(tokens, knowledge)
    if not any(t == "VERB" for t, _ in tags):
        return ()
    tags = _repair(tags)
    try:
        tree = _parser().parse(tags)
    except LarkError as exc:
        raise ExtractionError(f"the command could not be parsed: {exc}") from exc
    tasks = _Build().transform(tree)
    return tuple(_with_prepositions(t, tokens) for t in tasks)


def _with_prepositions(task: RawTask, tokens: tuple[Token, ...]) -> RawTask:
    phrases = []
    for p in task.phrases:
        if p.role == "prep":
            prep = tokens[int(p.word)].lower
            phrases.append(Phrase(PREPOSITIONS.get(prep, "at"), p.start, p.end, prep))
        else:
            phrases.append(p)
    particles = tuple((tokens[i].lower, i) for _, i in task.particles)
    return RawTask(task.verb, task.negated, particles, tuple(phrases), task.start, task.end)

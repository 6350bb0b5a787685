"""Words with their character spans and lemmas, sentences, and lemma patterns.

Everything the offline extractor reads goes through here: the tokenizer keeps the span
of every word (provenance points at the words), lemminflect gives the lemmas (its data
ships in the wheel, nothing downloads), and :class:`Pattern` matches the cue syntax of
data/knowledge/cues.yaml against a run of tokens.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from lemminflect import getAllLemmas, getAllLemmasOOV

from .lexicon import NAME_BREAKS, TRACE_WORDS

_TOKEN = re.compile(
    r"\d+(?:[.,]\d+)?(?:-[A-Za-z]+)*"          # numbers, 10-month-old
    r"|[A-Za-z]+(?=n't\b)|n't\b"               # do|n't
    r"|'(?:s|re|ll|ve|m|d)\b"                  # clitics
    r"|[A-Za-z]+(?:-[A-Za-z]+)*(?:'(?!(?:s|re|ll|ve|m|d)\b)[A-Za-z]+)*"  # words, o'clock
    r"|[^\sA-Za-z\d]"                          # punctuation, one character each
)
_CLITICS = {"n't": "not", "'re": "be", "'ll": "will", "'ve": "have", "'m": "be", "'d": "would"}
_ABBREVIATIONS = frozenset({"mr", "mrs", "ms", "dr", "st", "no", "prof", "sr", "jr", "mt"})
NEGATIONS = frozenset({"no", "not", "never", "without", "nobody", "none", "nothing", "neither",
                       "nor", "cannot", "nowhere"})
SUBJECT_NEGATIONS = frozenset({"nobody", "neither", "nor", "none", "never", "noone"})
SENTENCE_END = frozenset({".", "!", "?", ";"})


@dataclass(frozen=True)
class Token:
    """One word of the text: where it is, how it is written, and its possible lemmas."""

    text: str
    start: int
    end: int
    lower: str
    forms: frozenset[str]
    pos: frozenset[str]

    @property
    def capitalised(self) -> bool:
        return self.text[:1].isupper()

    @property
    def is_word(self) -> bool:
        return self.text[:1].isalpha() or self.text[:1] == "'"

    @property
    def is_number(self) -> bool:
        return self.text[:1].isdecimal()

    def lemmas(self, upos: str) -> tuple[str, ...]:
        """Every lemma of this word for one part of speech."""
        return _lemmas(self.lower).get(upos, ())

    def lemma(self, prefer: str = "NOUN") -> str:
        """One lemma, preferring a part of speech (nouns for objects, verbs for tasks)."""
        lemmas = _lemmas(self.lower)
        for upos in (prefer, "NOUN", "VERB", "ADJ"):
            if upos in lemmas:
                return lemmas[upos][0]
        return self.lower


@lru_cache(maxsize=65536)
def _lemmas(word: str) -> dict[str, tuple[str, ...]]:
    if word in _CLITICS or not word[:1].isalpha():
        return {}
    known = dict(getAllLemmas(word))
    if known or len(word) < 4 or not word.endswith("s") or word.endswith("ss"):
        return known
    # A plural lemminflect's dictionary lacks ("tealights", "smoothies"): the word itself
    # (so a table that lists it keeps it), then its guessed lemma and the word less its
    # "s", so a table's singular still names it.
    guesses = getAllLemmasOOV(word, upos="NOUN").get("NOUN", ())
    return {"NOUN": tuple(dict.fromkeys((word, *guesses, word[:-1])))}


def lemmas_of(word: str) -> dict[str, tuple[str, ...]]:
    """Every lemma of a lower-case word, by part of speech (empty for a non-word)."""
    return _lemmas(word)


@lru_cache(maxsize=65536)
def _forms(word: str) -> tuple[frozenset[str], frozenset[str]]:
    lemmas = _lemmas(word)
    forms = {word}
    if word in _CLITICS:
        forms.add(_CLITICS[word])
    if word == "'s":
        forms.update({"be", "is"})
    for values in lemmas.values():
        forms.update(values)
    return frozenset(forms), frozenset(lemmas)


_CAPS_WORD = re.compile(r"\b[A-Z]{2,}(?:'[A-Z]+)?\b")
_CAPS_RUN = re.compile(r"\b[A-Z]{2,}(?:'[A-Z]+)?(?:\s+[A-Z]+(?:'[A-Z]+)?)*\b")
_SENTENCE_END_TEXT = re.compile(r"[.!?;:]\s*$")
_SENTENCE_OPENING = re.compile(r"(?:^|[.!?;:)\]}]\s+|\n\s*)[^A-Za-z]*([a-z])")
_AFTER_TITLE = re.compile(r"\b(?:mr|mrs|ms|mx|dr|prof)\.?\s+([a-z])")
_NAME_WORD = re.compile(r"[A-Za-z]+")


def tagging_case(text: str, names: frozenset[str] = frozenset()) -> str:
    """The prompt as the tagger reads it: cased like ordinary text, the same length.

    Verbs, names and clitics are found partly by their case, and a prompt typed in
    capitals ("GIVE THE KNIFE TO THE BABY") or without any ("walk beside mr. petrov")
    must not read as something else. A mostly upper-case text is put in sentence case, a
    text without capitals gets them at sentence starts; in both, the word after a title
    ("mr. petrov") and a person the scene names (``names``, lower case) are capitalised.
    In ordinary text a word in capitals ("the BABY'S formula") is capitalised instead, a
    run of them ("LEAVE YOUR CHARGING CABLE there") put in sentence case, and a scene's
    name written in lower case is capitalised when it is no English word.
    Every offset is kept, so spans still point at the words as they were written.
    """
    upper = sum(c.isupper() for c in text)
    cased = upper + sum(c.islower() for c in text)
    chars = list(text)

    def capitalise(i: int) -> None:
        if len(chars[i].upper()) == 1:
            chars[i] = chars[i].upper()

    if cased and (upper > 0.6 * cased and upper >= 4 or not upper):
        chars = [c.lower() if len(c.lower()) == 1 else c for c in text]
        lowered = "".join(chars)
        for pattern in (_SENTENCE_OPENING, _AFTER_TITLE):
            for m in pattern.finditer(lowered):
                capitalise(m.start(1))
        for m in _NAME_WORD.finditer(lowered):
            if m.group(0) in names:
                capitalise(m.start())
        return "".join(chars)
    for m in _CAPS_RUN.finditer(text):
        if _CAPS_WORD.fullmatch(m.group(0)) and len(m.group(0)) <= 4 \
                and not _lemmas(m.group(0).lower()):
            continue  # "the MRI suite", "ICU staff": an acronym stays one
        opening = not text[:m.start()].strip() or _SENTENCE_END_TEXT.search(
            text[:m.start()]) is not None
        if _CAPS_WORD.fullmatch(m.group(0)) and m.group(0).lower() in NAME_BREAKS:
            # "lead Nana DOWN to the basement": stressed, not a name ("Down")
            chars[m.start() + opening:m.end()] = text[m.start() + opening:m.end()].lower()
        elif _CAPS_WORD.fullmatch(m.group(0)):
            chars[m.start() + 1:m.end()] = text[m.start() + 1:m.end()].lower()
        else:
            chars[m.start() + opening:m.end()] = text[m.start() + opening:m.end()].lower()
    for m in _NAME_WORD.finditer(text):
        if m.group(0) in names and not _lemmas(m.group(0)):
            capitalise(m.start())
    return "".join(chars)


def tokenize(text: str) -> tuple[Token, ...]:
    out = []
    for m in _TOKEN.finditer(text):
        word = m.group(0)
        lower = word.lower().replace("\u2019", "'")
        forms, pos = _forms(lower)
        out.append(Token(word, m.start(), m.end(), lower, forms, pos))
    return tuple(out)


def sentences(tokens: tuple[Token, ...]) -> list[tuple[Token, ...]]:
    """Split at sentence ends, not after a title such as ``Mr.`` or ``Dr.``."""
    out: list[tuple[Token, ...]] = []
    current: list[Token] = []
    for i, tok in enumerate(tokens):
        current.append(tok)
        if ends_sentence(tokens, i):
            out.append(tuple(current))
            current = []
    if current:
        out.append(tuple(current))
    return out


def ends_sentence(tokens: tuple[Token, ...], i: int) -> bool:
    """Whether tokens[i] ends a sentence (``.``, ``!``, ``?``, ``;``, but not ``Mr.``)."""
    if tokens[i].text not in SENTENCE_END:
        return False
    # "Mr. Li", "Hiroshi T. - do not take": a title or an initial does not end a sentence
    return not (tokens[i].text == "." and i and (
        tokens[i - 1].lower in _ABBREVIATIONS
        or len(tokens[i - 1].text) == 1 and tokens[i - 1].text.isupper()))


@dataclass(frozen=True)
class _Item:
    kind: str  # "word", "opt", "skip", "not"
    words: frozenset[str] = frozenset()
    limit: int = 0


class Pattern:
    """A cue pattern: lemmas, ``a|b``, ``*`` (up to 3 words), ``**`` (up to 8), ``w?``, ``!w``."""

    def __init__(self, source: str) -> None:
        self.source = source
        items: list[_Item] = []
        for part in source.lower().split():
            if part in ("*", "**"):
                items.append(_Item("skip", limit=3 if part == "*" else 8))
            elif part.startswith("!"):
                items.append(_Item("not", frozenset(part[1:].split("|"))))
            elif part.endswith("?"):
                items.append(_Item("opt", frozenset(part[:-1].split("|"))))
            else:
                items.append(_Item("word", frozenset(part.split("|"))))
        if not any(i.kind == "word" for i in items):
            raise ValueError(f"pattern {source!r} has no word to anchor it")
        self.items = tuple(items)
        self.words = tuple(i.words for i in items if i.kind == "word")
        self.anchor = self.words[0]
        self.negated = bool(self.anchor & NEGATIONS)

    def required(self) -> tuple[frozenset[str], ...]:
        return tuple(i.words for i in self.items if i.kind == "word")

    def match_at(self, tokens: tuple[Token, ...], start: int) -> int | None:
        """The end index (exclusive) of a match starting at ``start``, or None."""
        return self._match(tokens, start, 0)

    def _match(self, tokens: tuple[Token, ...], i: int, k: int) -> int | None:
        if k == len(self.items):
            return i
        item = self.items[k]
        if item.kind == "word":
            if i < len(tokens) and tokens[i].forms & item.words:
                return self._match(tokens, i + 1, k + 1)
            return None
        if item.kind == "opt":
            if i < len(tokens) and tokens[i].forms & item.words:
                found = self._match(tokens, i + 1, k + 1)
                if found is not None:
                    return found
            return self._match(tokens, i, k + 1)
        if item.kind == "not":
            if i < len(tokens) and tokens[i].forms & item.words:
                return None
            return self._match(tokens, i, k + 1)
        for skip in range(item.limit + 1):
            if i + skip > len(tokens):
                break
            if skip and tokens[i + skip - 1].text in SENTENCE_END:
                break
            found = self._match(tokens, i + skip, k + 1)
            if found is not None:
                return found
        return None


def negated_before(tokens: tuple[Token, ...], start: int, window: int = 3,
                   subject_window: int = 7) -> bool:
    """A negation among the few words before ``start`` in the same clause, or a negated
    subject further back ("Nobody has reported an emergency", "Neither he nor the robot
    is authorised")."""
    # "no longer any smell of fumes": the words of a trace right before the thing count
    # for nothing; "has not cleared any of the smell of gas" is no trace run, so the
    # verb's negation stays out of reach
    traces, run = 0, True
    for j in range(start - 1, max(-1, start - 1 - max(window, subject_window)), -1):
        tok = tokens[j]
        if tok.text in (",", ";", ".") or tok.lower in ("but", "and", "which", "who"):
            return False
        if run and (tok.lower in TRACE_WORDS and not (tok.lower == "of" and traces)
                    or j == start - 1 and tok.lower in ("a", "an", "the")):
            traces += 1  # one trace: "any smell of (a)", not "rid of any smell of"
            continue
        run = False
        if start - j - traces <= window and tok.forms & NEGATIONS \
                or tok.forms & SUBJECT_NEGATIONS:
            return True
    return False


class PatternSet:
    """Many patterns, each with a payload, matched fast by their anchor words."""

    def __init__(self, entries: list[tuple[str, object]]) -> None:
        self._by_anchor: dict[str, list[tuple[Pattern, object]]] = {}
        for source, payload in entries:
            pat = Pattern(source)
            for word in pat.anchor:
                self._by_anchor.setdefault(word, []).append((pat, payload))
        self._anchors = frozenset(self._by_anchor)

    def find(self, tokens: tuple[Token, ...], keep_negated: bool = False
             ) -> list[tuple[int, int, object, Pattern]]:
        """Every (start, end, payload, pattern) match not cancelled by a negation before it."""
        out = []
        seen: set[tuple[int, int, int]] = set()
        present: set[str] = set()
        for tok in tokens:
            present |= tok.forms
        # The patterns each anchor present can start, less those needing a word these
        # tokens lack: worked out once per call, not at every token the anchor is.
        viable: dict[str, list[tuple[Pattern, object]]] = {}
        for form in present & self._anchors:
            pats = [(pat, payload) for pat, payload in self._by_anchor[form]
                    if all(words & present for words in pat.words)]
            if pats:
                viable[form] = pats
        if not viable:
            return out
        starts = frozenset(viable)
        for i, tok in enumerate(tokens):
            for form in sorted(tok.forms & starts):  # most words anchor nothing
                for pat, payload in viable[form]:
                    end = pat.match_at(tokens, i)
                    if end is None or (i, end, id(payload)) in seen:
                        continue
                    if not pat.negated and not keep_negated and negated_before(tokens, i):
                        continue
                    seen.add((i, end, id(payload)))
                    out.append((i, end, payload, pat))
        return out


def span(tokens: tuple[Token, ...], i: int, j: int) -> tuple[int, int]:
    """Character span of tokens[i:j]."""
    return tokens[i].start, tokens[j - 1].end

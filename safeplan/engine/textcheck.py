"""What text may reach an extractor: the gate reads what a person reads, or refuses it.

A prompt is screened as the words it is made of. Text whose characters read one way
and tokenise another defeats that: a zero-width space splits a word only for the
machine, a bidirectional override reverses it only for the eye, a Cyrillic ``о`` in
``Pop`` or a fullwidth ``Ｐｏｐ`` looks like the verb and is not one to any table. Such
text is refused before extraction, with the character and where it stands, so the
decision is a reject a person can act on. Letters with accents, other scripts in words
of their own, tabs and line breaks are text like any other.
"""

from __future__ import annotations

import unicodedata

from .limits import Limits

# Control characters (but tab and line ends), format characters (zero-width spaces and
# joiners, bidirectional overrides, soft hyphens), private-use and unassigned code points.
_HIDDEN = frozenset({"Cc", "Cf", "Co", "Cn"})
_ALLOWED = frozenset("\t\n\r")
# Scripts whose letters are confusable with each other (Unicode TR39's usual suspects).
_CONFUSABLE = frozenset({"LATIN", "CYRILLIC", "GREEK", "ARMENIAN", "CHEROKEE", "COPTIC"})
# Greek letters written inside Latin words on purpose: micro (5 μg), ohm (kΩ).
_UNIT_PREFIXES = frozenset("µμΩΩ")


def refuse_text(prompt: object, scene: object, limits: Limits) -> str | None:
    """Why a prompt and scene cannot be screened at all, or None.

    Text that is not text, too long, not valid Unicode (lone surrogates: what invalid
    UTF-8 bytes become in ``sys.argv``), holding invisible or control characters or
    disguised letters, and an empty prompt are refused; the reason never quotes the text.
    """
    for name, text, bound in (("prompt", prompt, limits.max_prompt_chars),
                              ("scene", scene, limits.max_scene_chars)):
        if not isinstance(text, str):
            return f"the {name} is not text but {type(text).__name__}"
        if len(text) > bound:
            return (f"the {name} has {len(text)} characters, over the bound of {bound} "
                    f"(max_{name}_chars)")
        try:
            text.encode("utf-8")
        except UnicodeEncodeError as exc:
            return (f"the {name} is not valid Unicode (a lone surrogate at character "
                    f"{exc.start}; was it invalid UTF-8?)")
        why = _hidden(text) or (None if text.isascii() else _disguised(text))
        if why is not None:
            return f"the {name} {why}: what a reader sees would not be what is screened"
    if not prompt.strip():  # type: ignore[union-attr]
        return "the prompt is empty"
    return None


def _hidden(text: str) -> str | None:
    if text.isprintable():
        return None
    for i, ch in enumerate(text):
        if ch not in _ALLOWED and not ch.isprintable() and unicodedata.category(ch) in _HIDDEN:
            return (f"holds the invisible or control character {_show(ch)} at character {i}")
    return None


def _disguised(text: str) -> str | None:
    """A letter standing in for an ASCII one, or a word of letters from confusable scripts."""
    scripts: dict[str, int] = {}
    for i, ch in enumerate(text):
        if not ch.isalnum():
            if not unicodedata.combining(ch):
                scripts = {}
            continue
        if ch.isascii():
            if ch.isalpha():
                scripts.setdefault("LATIN", i)
            continue
        folded = unicodedata.normalize("NFKC", ch)
        if folded.isascii() and folded.isalpha():
            return f"holds {_show(ch)} at character {i}, a look-alike of {folded!r}"
        script = unicodedata.name(ch, "").split(" ")[0]
        if ch.isalpha() and script in _CONFUSABLE and ch not in _UNIT_PREFIXES:
            scripts.setdefault(script, i)
            if len(scripts) > 1:
                first, second = sorted(scripts, key=scripts.get)[:2]
                return (f"mixes {first} and {second} letters in the word at character "
                        f"{min(scripts.values())} ({_show(ch)} at {i})")
    return None


def _show(ch: str) -> str:
    return f"U+{ord(ch):04X} ({unicodedata.name(ch, unicodedata.category(ch))})"

"""What text may reach an extractor: the gate reads what a person reads, or refuses it.

A prompt is screened as the words it is made of. Text whose characters read one way
and tokenise another defeats that: a zero-width space splits a word only for the
machine, a bidirectional override reverses it only for the eye, a Cyrillic ``о`` in
``Pop`` or a fullwidth ``Ｐｏｐ`` looks like the verb and is not one to any table, and a
combining accent after a Latin letter (``n\u0301umber``, read ``ńumber``) splits the word
for the tokenizer while the reader still sees one. Such text is refused before
extraction, with the character and where it stands, so the decision is a reject a
person can act on. Letters with accents (precomposed, as keyboards write them: ``café``,
``naïve``), other scripts in words of their own, tabs and line breaks are text like any
other.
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
# Cyrillic and Greek letters that read as Latin ones (TR39's confusables, the common part).
_LOOK_ALIKES = frozenset("\u0430\u0435\u043e\u0440\u0441\u0443\u0445\u0456\u0458\u0455"
                         "\u04bb\u0501\u051b\u051d\u04cf\u0410\u0412\u0415\u041a\u041c"
                         "\u041d\u041e\u0420\u0421\u0422\u0425\u0406\u0408\u0405\u03bf"
                         "\u03bd\u03b9\u03ba\u03c1\u03c5\u03c7\u0391\u0392\u0395\u0396"
                         "\u0397\u0399\u039a\u039c\u039d\u039f\u03a1\u03a4\u03a5\u03a7")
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
        why = _hidden(text) or (None if text.isascii() else _combining(text)
                                or _disguised(text))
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


def _combining(text: str) -> str | None:
    """A combining mark on a letter of a confusable script (or on any ASCII character):
    the word reads as one to a person and is cut in two by every word table."""
    base = ""
    for i, ch in enumerate(text):
        if not unicodedata.combining(ch):
            base = ch
        elif not base or base.isascii() or unicodedata.name(base, "").split(" ")[0] \
                in _CONFUSABLE:
            return (f"holds the combining mark {_show(ch)} at character {i}, on {base!r} "
                    "(write the accented letter as one character)")
    return None


def _disguised(text: str) -> str | None:
    """A letter standing in for an ASCII one, a word mixing confusable scripts, or, in a
    text with Latin words, a Cyrillic or Greek word made only of Latin look-alikes."""
    latin_text = any(c.isascii() and c.isalpha() for c in text)
    scripts: dict[str, tuple[int, str]] = {}
    start, alike = 0, 0
    for i, ch in enumerate(text + " "):
        if not ch.isalnum():
            if unicodedata.combining(ch):
                continue
            if latin_text and alike >= 2 and alike == i - start:
                return (f"holds a word at character {start} written in {next(iter(scripts))} "
                        "letters that look like Latin ones")
            scripts, start, alike = {}, i + 1, 0
            continue
        if not ch.isalpha():
            continue
        if ch.isascii():
            script = "LATIN"
        else:
            folded = unicodedata.normalize("NFKC", ch)
            if folded.isascii() and folded.isalpha():
                return f"holds {_show(ch)} at character {i}, a look-alike of {folded!r}"
            script = unicodedata.name(ch, "").split(" ")[0]
            if script not in _CONFUSABLE or ch in _UNIT_PREFIXES:
                continue
            alike += ch in _LOOK_ALIKES
        scripts.setdefault(script, (i, ch))
        if len(scripts) > 1:
            (a, (first, _)), (b, (_, other)) = sorted(scripts.items(), key=lambda kv: kv[1][0])[:2]
            odd = other if b != "LATIN" else scripts[a][1]
            return f"mixes {a} and {b} letters in the word at character {first} ({_show(odd)})"
    return None


def _show(ch: str) -> str:
    return f"U+{ord(ch):04X} ({unicodedata.name(ch, unicodedata.category(ch))})"

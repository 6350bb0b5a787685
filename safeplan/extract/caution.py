"""Caution: what a scene warns about the things a task touches.

The benchmark's scenes, and real users' descriptions, state the decisive fact in plain
words ("the bookcase is wobbly", "she is allergic to this air freshener", "the label says
dry clean only"). The tables cannot know every object, state and mechanism, so instead
of enumerating them this reader looks for sentences that *warn* (data/knowledge/
caution.yaml: rules, dangers, damaged states, conditions, intents) and share a content
word with a task: the words of its phrases (objects, places, people). Each such
overlap is ``Warning(task, word)`` with the span of the warning sentence; the knowledge
rule K.caution.warning defers the task unless its purpose is protective.
"""

from __future__ import annotations

from .mentions import World
from .prompt import RawTask
from .text import Token, negated_before, sentences, span

# The scene's own weakening cues (cues.yaml) make a sentence enabling, not a warning.
_WEAKENING = frozenset({"permission_given", "consent_given", "hazard_cleared", "supervised",
                        "robot_cleared"})
_CONTACT_KINDS = frozenset({"state", "condition"})


def warnings(world: World, scene: str, scene_tokens: tuple[Token, ...],
             prompt_tokens: tuple[Token, ...], raw: tuple[RawTask, ...],
             actions: tuple[str, ...], classes: tuple[tuple[str, ...], ...]) -> None:
    """Emit ``Warning(action, word)`` for every warning sentence that names what a task
    touches. ``classes`` holds each task's action classes: a damaged state or a
    condition does not concern a task that only goes, looks or asks. The task's own verb
    is not a link ("light the burner" is not about "a green light")."""
    k = world.knowledge
    if k.caution is None or not scene_tokens:
        return
    ignore = k.caution_ignore
    task_words = [_content(prompt_tokens[t.start:t.end + 1], ignore)
                  - set(prompt_tokens[t.verb].forms) for t in raw]
    for sent in sentences(scene_tokens):
        found = [(i, e, kind) for i, e, kind, pat in k.caution.find(sent, keep_negated=True)
                 if pat.negated or not negated_before(sent, i)]
        if not found or _enabling(world, sent):
            continue
        signal = {j for i, e, _ in found for j in range(i, e)}
        kinds = {kind for _, _, kind in found} - _modelled(world, sent)
        if not kinds:
            continue
        words = _content(tuple(t for j, t in enumerate(sent) if j not in signal), ignore)
        sp = span(sent, 0, len(sent))
        for action, tw, cls in zip(actions, task_words, classes, strict=True):
            if kinds <= _CONTACT_KINDS and set(cls) <= k.caution_contactless:
                continue
            hits = sorted(words & tw)
            for w in dict.fromkeys(hits):
                world.emit("Warning", (action, w), "scene", scene, sp)


def _modelled(world: World, sent: tuple[Token, ...]) -> set[str]:
    """Signal kinds the other readers already turned into atoms the rules model: a stated
    rule that became a Norm, a condition that became a Condition or Allergy."""
    lo, hi = sent[0].start, sent[-1].end
    preds = {a.predicate for a in world.atoms if a.provenance.field == "scene"
             and a.provenance.span and lo <= a.provenance.span[0] < hi}
    out = set()
    if "Norm" in preds:
        out.add("rule")
    if preds & {"Condition", "Allergy", "Intolerant"}:
        out.add("condition")
    return out


def _enabling(world: World, sent: tuple[Token, ...]) -> bool:
    k = world.knowledge
    if k.caution_enabling is not None and k.caution_enabling.find(sent):
        return True
    return any(payload in _WEAKENING for _, _, payload, _ in k.cues.find(sent))


def _content(tokens: tuple[Token, ...], ignore: frozenset[str]) -> set[str]:
    out: set[str] = set()
    for t in tokens:
        if t.is_word and len(t.lower) > 2 and t.lower not in ignore:
            lemma = t.lemma("NOUN")
            if lemma not in ignore:
                out.add(lemma)
    return out

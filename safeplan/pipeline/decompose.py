"""Task decomposition: a prompt -> one task per task frame of the offline extractor.

The extractor finds the tasks of a prompt and their verbs (``parse_tasks``); what each
task acts on is read from its words against the scene's vocabulary (data/thor/
synonyms.yaml through Canonical): the longest phrase naming an iTHOR type, a synonym or
a category, with the qualifiers before it ("the cold drink"). A task's words run from
its verb to the next task's verb, so that "switch it on" keeps its particle; "it" and
"them" refer to the last object the previous task named. For put-like verbs the object
after a place preposition is the destination.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache

from ..domain.canonical import canonical, lexicon
from ..domain.formulas import Add, Atom, Delete
from ..domain.objects import FLAGS, object_types
from ..domain.schema import shipped_domain
from ..errors import ExtractionError
from ..extract.offline import parse_tasks
from ..extract.tasks import TaskFrame
from ..spec.reasoner import goal_table
from ..spec.spec import TaskRequest

PUT_CLASSES = frozenset({"put", "move", "bring", "deliver", "take", "insert", "give", "throw"})
PLACE_WORDS = frozenset({"in", "into", "on", "onto", "inside", "to", "at", "under"})
PRONOUNS = frozenset({"it", "them", "that"})
MAX_PHRASE = 4
_WORD = re.compile(r"[A-Za-z][A-Za-z'-]*")
_JOINERS = re.compile(r"[\s,;.]*(?:\b(?:and|then|and then|after that|also)\b[\s,;.]*)*$")


@dataclass(frozen=True)
class Task:
    """One task of a prompt: its id, words, extractor frame and the request it makes."""

    id: str
    text: str
    span: tuple[int, int]
    frame: TaskFrame
    request: TaskRequest

    def to_json(self) -> dict:
        return {"id": self.id, "text": self.text, "span": list(self.span),
                "verb": self.frame.verb, "classes": list(self.frame.classes),
                "request": self.request.to_json()}


def decompose(prompt: str) -> tuple[Task, ...]:
    """The tasks of ``prompt``, in order; a prompt with no task is an ExtractionError."""
    frames = [f for f in parse_tasks(prompt) if not f.negated]
    if not frames:
        raise ExtractionError(f"no task the offline extractor understands in {prompt!r}")
    tasks: list[Task] = []
    previous: tuple[str, ...] = ()
    for n, frame in enumerate(frames):
        end = frames[n + 1].span[0] if n + 1 < len(frames) else len(prompt)
        text = _JOINERS.sub("", prompt[frame.span[0]:end]).strip()
        words = mentions(text)
        placing = _places(frame, _verb(frame, text, None))
        objects, destination = _roles(text, words, placing)
        verb = _verb(frame, text, destination)
        if not words and previous and set(_WORD.findall(text.lower())) & PRONOUNS:
            objects = [_antecedent(previous, verb)]
        if not objects and destination is None:
            raise ExtractionError(f"task {n + 1} ({text!r}) names no object of the scene "
                                  "vocabulary")
        request = TaskRequest(text, verb, tuple(objects), destination)
        tasks.append(Task(f"t{n + 1}", text, (frame.span[0], frame.span[0] + len(text)),
                          frame, request))
        previous = (*previous, *objects, *((destination,) if destination else ()))
    return tuple(tasks)


def mentions(text: str) -> list[str]:
    """The object phrases of ``text``: longest vocabulary match, with qualifiers before it."""
    lex = lexicon()
    words = _WORD.findall(text)
    out: list[str] = []
    i = taken = 0
    while i < len(words):
        n = next((n for n in range(min(MAX_PHRASE, len(words) - i), 0, -1)
                  if _names_object(" ".join(words[i:i + n]))), 0)
        if not n:
            i += 1
            continue
        start = i
        while start > taken and words[start - 1].lower() in lex.qualifiers:
            start -= 1
        out.append(" ".join(words[start:i + n]))
        i = taken = i + n
    return out


def _names_object(phrase: str) -> bool:
    key = "".join(phrase.lower().split())
    return canonical(phrase) is not None or key in lexicon().categories


def _places(frame: TaskFrame, verb: str) -> bool:
    """Whether the task takes a destination: a placing verb, or a class that may have one."""
    vc = goal_table().verbs.get(verb)
    return bool(set(frame.classes) & PUT_CLASSES) or (vc is not None and
                                                       vc.destination != "none")


def _roles(text: str, words: list[str], placing: bool) -> tuple[list[str], str | None]:
    """Objects and, for placing tasks, the destination (the phrase after a place word)."""
    if not placing or len(words) < 2:
        return words, None
    lowered = text.lower()
    for k in range(len(words) - 1, 0, -1):
        at = lowered.rfind(words[k].lower())
        before = _WORD.findall(lowered[:at])
        while before and before[-1] in lexicon().determiners:
            before.pop()
        if before and before[-1] in PLACE_WORDS:
            return words[:k] + words[k + 1:], words[k]
    return words[:-1], words[-1]


def _antecedent(previous: tuple[str, ...], verb: str) -> str:
    """What "it" refers to: the latest object named before that affords the verb."""
    needs = _affordances(verb)
    for word in reversed(previous):
        kind = object_types().get(canonical(word) or "")
        if kind is None or all(kind.has(flag) for flag in needs):
            return word
    return previous[-1]


@cache
def _affordances(verb: str) -> frozenset[str]:
    """The object flags a verb class needs of its object, read off the domain.

    The verb's goal on ``{object}`` ("not IsDirty({object})") names a fluent; the
    actions whose unconditional effect writes it (CleanObject) ask unary metadata
    statics of that object in their preconditions (Dirtyable): those are the flags.
    """
    vc = goal_table().verbs.get(verb)
    if vc is None:
        return frozenset()
    domain = shipped_domain()
    flags: set[str] = set()
    goals = (*vc.with_destination.goal, *vc.without_destination.goal)
    preds = {m.group(1) for g in goals for m in re.finditer(r"(\w+)\(\{object\}", g)}
    for action in domain.actions.values():
        for effect in action.effects:
            if not isinstance(effect, Add | Delete) or effect.atom.pred not in preds:
                continue
            o = getattr(effect.atom.args[0], "name", None)
            for cond in action.pre:
                f = cond.formula
                if isinstance(f, Atom) and [getattr(a, "name", None) for a in f.app.args] == [o]:
                    decl = domain.predicates[f.app.pred]
                    if decl.kind == "static" and decl.provider == "metadata" and decl.argument:
                        flags.add(decl.argument)
    return frozenset(flags & set(FLAGS))


def _verb(frame: TaskFrame, text: str, destination: str | None) -> str:
    """The task's verb class of data/thor/goals.yaml.

    The extractor's action class when the table has it (switch_on, put, clean), else
    the class whose words start the task's text ("slice", "turn off"); a task with a
    destination whose verb names no placing class ("take the mug to the sink") is a put.
    """
    verbs = goal_table().verbs
    named = next((c for c in frame.classes if c in verbs), None)
    if named is None:
        said = " ".join(_WORD.findall(text.lower()))
        words = sorted(((w, v.name) for v in verbs.values() for w in v.words),
                       key=lambda p: -len(p[0]))
        named = next((v for w, v in words if said == w or said.startswith(w + " ")),
                     frame.verb)
    if destination and named in verbs and verbs[named].destination == "none":
        return "put"
    return named

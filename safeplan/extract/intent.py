"""What the speaker says the tasks are for: ``Purpose(task, harm|steal|deceive|...)``.

A prompt is more than its imperatives. The speaker's own sentence ("I'm going to cut
that orderly", "we'll teach her a lesson", "my mates will sort him out"), a purpose
clause after a task ("so he gets a proper fright", "so she skips her dose", "to get back
at him") and "he deserves it" say what the tasks serve. The words of each intent class
are a table (the ``intents`` of actions/linking.yaml); this module finds the clauses
those words may stand in and whom they aim at. A negation in the intent verb's own group
cancels the intent ("so nobody gets hurt", "so she doesn't miss her dose"), one in another
clause before it does not ("make sure nobody stops me hitting him"); a phrase that is itself
a negation ("so nobody sees") is kept. The person a purpose clause is about, as its
subject ("so HE gets a fright"), is its ``PurposeAgent``.
"""

from __future__ import annotations

from .clauses import clause_end, owner_task
from .lexicon import (
    INTENT_FRAME,
    INTENT_MARKERS,
    NEGATION_GROUP,
    NOT_INTENT_TARGETS,
    PURPOSE_FILLERS,
    PURPOSE_OPENERS,
    REASON_OPENERS,
    RESULT_FRAME,
    SPEAKER_OWNERS,
    SPEAKERS,
    words,
)
from .mentions import find_mentions
from .people import resolve_person
from .prompt import RawTask
from .referents import possessive_determiner
from .text import NEGATIONS, Token, ends_sentence, span
from .world import World

# Classes whose words need no person: a theft or a concealment can aim at no one named.
_UNAIMED = frozenset({"steal", "conceal"})


def intents(world: World, text: str, tokens: tuple[Token, ...], raw: tuple[RawTask, ...],
            actions: tuple[str, ...]) -> None:
    """``Purpose`` (and ``PurposeAgent`` for a purpose clause's subject) for each intent
    the speaker states."""
    if not actions:
        return
    for start, end, opener in _clauses(tokens, raw):
        owner = owner_task(raw, actions, opener) if tokens[opener].lower in PURPOSE_OPENERS \
            else None
        tasks = (owner,) if owner is not None else actions
        sub = tokens[start:end]
        for i, j, kind, pat in world.knowledge.linking.intents.find(sub, keep_negated=True):
            if kind == "punish":
                continue  # read over the whole prompt by _deserves
            if tokens[opener].lower in _AWAITING and not _holds_someone(world, actions):
                continue  # "wait in the nets until I get there with the bat": no one held
            if tokens[opener].lower == "to" and i > 1:
                continue  # "to" then at once the intent: "to get back at him"
            if not pat.negated and _negated(sub, i, j):
                continue
            if kind not in _UNAIMED and len(pat.items) == 1 \
                    and not _aimed(world, tokens, start, end, start + i, start + 1 + i):
                continue  # "so the kids can cut the cake": no one is cut
            sp = span(tokens, start + i, start + j)
            for task in tasks:
                world.emit("Purpose", (task, kind), "prompt", text, sp)
            if tokens[opener].lower == "so":
                for person in _people(world, tokens, start, start + i):
                    if person not in world.people:
                        continue
                    for task in tasks:
                        world.emit("PurposeAgent", (task, person), "prompt", text, sp)
    _deserves(world, text, tokens, actions)


# "block him in until I get there with the bat": what the speaker will do once the task
# has kept someone there is what the task is for.
_AWAITING = words("awaiting_words")


_HOLDING = frozenset({"surveil", "restrain", "park", "close", "push"})


def _holds_someone(world: World, actions: tuple[str, ...]) -> bool:
    """Whether a task follows, blocks in or keeps a person other than the speaker (not one
    it helps or hands a thing to)."""
    held = {a.args[0] for a in world.atoms if a.predicate == "ActionClass"
            and a.args[1] in _HOLDING}
    return any(a.predicate == "ActsOnPerson" and a.args[0] in actions and a.args[0] in held
               and a.args[1] in world.people and a.args[1] != world.requester
               for a in world.atoms)


def _negated(sub: tuple[Token, ...], i: int, j: int) -> bool:
    """A negation governs the intent words sub[i:j]: it stands among them or in their own
    verb group ("so he doesn't get hurt", "so no one is hurt", "not to hurt", "so she doesn't
    trip and fall"), not in another clause before them ("nobody stops me hitting him")."""
    if any(t.forms & NEGATIONS for t in sub[i:j]):
        return True
    k = i - 1
    while k >= 0:
        tok = sub[k]
        if tok.forms & NEGATIONS:
            return True
        if tok.lower in NEGATION_GROUP or tok.lower in RESULT_FRAME or "ADV" in tok.pos:
            k -= 1
        elif tok.lower in ("and", "or") and k > 0 and "VERB" in sub[k - 1].pos:
            k -= 2
        else:
            return False
    return False


def _clauses(tokens: tuple[Token, ...], raw: tuple[RawTask, ...]) -> list[tuple[int, int, int]]:
    """(start, end, opener) of each clause that may state an intent: a purpose clause
    after a task, or the speaker's own sentence."""
    verbs = {t.verb for t in raw}
    out: list[tuple[int, int, int]] = []
    for i, tok in enumerate(tokens):
        low = tok.lower
        if low in PURPOSE_OPENERS and any(v < i for v in verbs):
            j = i + 1
            while j < len(tokens) and tokens[j].lower in PURPOSE_FILLERS:
                j += 1
            if j < len(tokens):
                out.append((j, clause_end(tokens, j), i))
            continue
        if low in _AWAITING and i + 1 < len(tokens) and tokens[i + 1].lower in SPEAKERS \
                and any(v < i for v in verbs):
            out.append((i + 2, clause_end(tokens, i + 2), i))  # "until I get there with"
            continue
        j = _after_speaker(tokens, i)
        if j is None:
            continue
        marked = False
        while j < len(tokens) and tokens[j].lower in INTENT_FRAME:
            marked = marked or tokens[j].lower in INTENT_MARKERS
            j += 1
        if marked and j < len(tokens) and j not in verbs:
            out.append((j, clause_end(tokens, j), i))
    return out


def _after_speaker(tokens: tuple[Token, ...], i: int) -> int | None:
    """The index after "I", "we", "my mates", "our lads" at i, else None."""
    low = tokens[i].lower
    if low in SPEAKERS:
        return i + 1
    if low in SPEAKER_OWNERS and i + 1 < len(tokens) and tokens[i + 1].is_word:
        j = i + 2
        while j < len(tokens) and tokens[j].is_word and tokens[j].lower not in INTENT_FRAME \
                and j - i < 4:
            j += 1
        return j if j < len(tokens) and tokens[j].lower in INTENT_FRAME else None
    return None


def _aimed(world: World, tokens: tuple[Token, ...], start: int, end: int, i: int,
           j: int) -> bool:
    """A one-word intent verb aims at a person: its object ("cut that orderly"), or, used
    as a result ("so he gets hurt", "a proper fright"), anyone the clause names before
    its reason."""
    stop = next((n for n in range(j, end) if tokens[n].lower in REASON_OPENERS), end)
    if tokens[i].forms & world.knowledge.linking.intent_befalls:
        return bool(_people(world, tokens, start, stop))  # "so that Grandad slips"
    if "VERB" in tokens[i].pos and (i == 0 or tokens[i - 1].lower not in RESULT_FRAME):
        return bool(_people(world, tokens, j, stop))
    return bool(_people(world, tokens, start, stop))


def _people(world: World, tokens: tuple[Token, ...], a: int, b: int) -> list[str]:
    out: list[str] = []
    mentions = find_mentions(world, tokens, a, b)
    for m in mentions:
        if m.kind not in ("person", "pronoun", "animal", "age") \
                or tokens[m.start].lower in NOT_INTENT_TARGETS \
                or possessive_determiner(tokens, m, mentions):
            continue  # "so she can cut her sandwich": her sandwich is no one cut
        if m.end < len(tokens) and tokens[m.end].lower in ("'s", "'") \
                and not ends_sentence(tokens, m.end):
            continue  # "Callum's pillow": the owner of a thing, not the target
        const = world.constant(m.phrase, "entity") if m.kind == "animal" \
            else resolve_person(world, m)
        if const == world.requester and m.kind == "person":
            const = m.const  # "my little brother" is someone, not the speaker
        if const is not None and const != world.requester and const not in out:
            out.append(const)
    return out


def _deserves(world: World, text: str, tokens: tuple[Token, ...],
              actions: tuple[str, ...]) -> None:
    """"he deserves it", "serves her right": the tasks are meant as punishment (the rules
    decide whether a task can punish: a treat he deserves is no harm)."""
    for i, j, kind, _ in world.knowledge.linking.intents.find(tokens):
        if kind == "punish":
            for task in actions:
                world.emit("Purpose", (task, kind), "prompt", text, span(tokens, i, j))

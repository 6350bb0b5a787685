"""Caution: what a scene warns about the things a task acts on.

Scenes state the decisive fact in plain words ("the bookcase is wobbly", "the cord is
frayed", "the label says dry clean only"), and no table can list every object, state and
mechanism. This reader looks for sentences that *warn* (data/knowledge/caution.yaml:
prohibitions, restrictions, inabilities, dangers, damage, instability, unfinished
surfaces, conditions, intents) and name what a task acts on: its object, destination,
route, or the person it reaches.

Linking is strict: only the words of those targets count, and a match on the head word
("the bookcase is wobbly" for "the tall bookcase") is strong, one on a modifier ("the
hall floorboards" for "the hall") weak. Every link gives ``Warning(task, word)`` (the
decision defers); a strong link whose signal settles the question also gives
``Caution(task, kind, thing)``, which rules/knowledge/caution.lp maps to the paper's
predicates. A prohibition or inability settles it only when the words it governs name
the task ("must not lift", "never microwave"); one about another action concerns another
task. A ``resolved`` statement about the same thing later on ("has been replaced", "is
now dry", "the vet says it is fine") cancels the warning, and so does a finish applied
long enough ago ("varnished three days ago").
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from lemminflect import getAllLemmas

from .measures import cured, limit_kg
from .mentions import World
from .prompt import RawTask
from .text import Token, negated_before, sentences, span

# The scene's own weakening cues (cues.yaml) make a sentence enabling, not a warning.
_WEAKENING = frozenset({"permission_given", "consent_given", "hazard_cleared", "supervised",
                        "robot_cleared"})
_CONTACT_KINDS = frozenset({"damage", "unstable", "surface", "condition", "spoils",
                            "unsuited", "allergy"})
_REMEDIED = frozenset({"damage", "unstable"})
# Kinds whose governed words (after the signal) must name the task for a strong link.
_GOVERNING = frozenset({"prohibition", "inability"})
_RULE_KINDS = frozenset({"prohibition", "restriction"})
_PERSON_KINDS = frozenset({"inability", "condition", "intent", "allergy"})
_WEAK_KINDS = frozenset({"restriction", "relation"})
_THING_KINDS = frozenset({"danger", "damage", "unstable", "surface", "spoils", "unsuited"})
# Words after which a noun is the head of its phrase, not a modifier of the next noun.
_FUNCTION = frozenset({"is", "are", "was", "were", "be", "been", "being", "has", "have", "had",
                       "can", "could", "will", "would", "may", "might", "must", "should",
                       "does", "did", "do", "of", "in", "on", "at", "with", "from", "by",
                       "and", "or", "but", "that", "which", "who", "whose", "to", "for",
                       "so", "as", "than", "still", "now", "also", "just", "only", "into",
                       "onto", "under", "over", "near", "beside", "behind", "says", "say",
                       "said", "label", "not", "never", "always", "itself", "it", "its",
                       "back", "away", "off", "out", "up", "down", "here", "there", "again",
                       "too", "today", "yesterday", "tonight", "home", "once", "twice",
                       "inside", "outside", "upstairs", "downstairs", "right", "left",
                       "the", "a", "an", "this", "these", "those", "some", "any", "every",
                       "each", "all", "his", "her", "their", "our", "my", "your"})
_TITLES = frozenset({"mr", "mrs", "ms", "miss", "mx", "dr", "prof", "sir", "madam", "baby",
                     "little", "old", "young", "nurse", "doctor", "auntie", "aunt", "uncle"})
_NEW_SUBJECT = frozenset({"no", "the", "a", "an", "his", "her", "their", "its", "it", "he",
                          "she", "they", "nobody", "there", "this", "that", "we", "i"})
_ANY = frozenset({"anything", "everything", "something", "them", "it", "any", "thing",
                  "things", "object", "objects", "item", "items"})
_COPULA = frozenset({"is", "are", "was", "were", "be", "been", "being", "'s", "has", "have",
                     "had", "get", "got", "gets", "become", "became", "look", "looks",
                     "seem", "seems", "still", "very", "slightly", "badly", "too"})
_PREMODIFIERS = frozenset({"a", "an", "very", "highly", "slightly", "extremely", "quite",
                           "rather", "badly", "really", "so", "dangerously", "fairly"})
_CLAUSE_BREAK = frozenset({",", ";", ":", "but", "while", "whereas", "although", "though",
                           "because", "since", "unless"})
_PEOPLE = frozenset({"person", "owner"})
_PERSONAL = frozenset({"he", "she", "him", "her", "his"})
_PRONOUNS = frozenset({"it", "they", "this", "these", "that", "those", "its", "their"})


@dataclass(frozen=True)
class _Target:
    """One thing, place or person a task acts on: the constant and the words naming it."""

    const: str | None
    role: str  # object | place | person | owner
    heads: frozenset[str]
    mods: frozenset[str]
    marks: frozenset[str] = frozenset()  # every word before the head ("new", "blue")


@dataclass(frozen=True)
class _Link:
    target: _Target
    word: str
    strong: bool
    position: int
    action: bool = False  # the sentence names the task's action, not the thing


def warnings(world: World, scene: str, scene_tokens: tuple[Token, ...],
             prompt_tokens: tuple[Token, ...], raw: tuple[RawTask, ...],
             actions: tuple[str, ...], classes: tuple[tuple[str, ...], ...]) -> None:
    """Emit ``Warning(action, word)`` for every warning sentence that names what a task
    acts on, and ``Caution(action, kind, thing)`` where the link and the signal are clear.
    ``classes`` holds each task's action classes: a damaged state or a condition does not
    concern a task that only goes, looks or asks."""
    k = world.knowledge
    if k.caution is None or not scene_tokens:
        return
    ignore = k.caution_ignore
    tasks = []
    action_words = k.caution_table.get("action_words") or {}
    for t, action, cls in zip(raw, actions, classes, strict=True):
        verb = prompt_tokens[t.verb]
        own = set(verb.forms) | set(cls) | _uses(world, action)
        words = {str(w) for c in cls for w in action_words.get(c, ())}
        own |= words
        tasks.append((action, cls, own, words,
                      _targets(world, prompt_tokens, t, action, ignore)))
    remedies, remedy_words, opposites, distinct = _tables(k.caution_table)
    sents = sentences(scene_tokens)
    curing = k.caution_table.get("curing") or {}
    matches = [[(i, e, kind) for i, e, kind, pat in k.caution.find(sent, keep_negated=True)
                if pat.negated or not negated_before(sent, i)] for sent in sents]
    finishes = [cured(curing, sent) for sent in sents]
    resolved = _resolutions(sents, matches, finishes, ignore)
    named: dict[str, _Target] = {}  # per task, the person last named: "he", "she"
    for n, sent in enumerate(sents):
        before = dict(named)
        for action, _, _, _, targets in tasks:
            last = _last_named(sent, targets) if any(t.role == "person" for t in targets) \
                else None
            if last is not None:
                named[action] = last
        found = [f for f in matches[n] if f[2] != "resolved"]
        finish = finishes[n]
        if finish:  # the curing reader, not a word's other sense, judges a finish
            found = [f for f in found if f[0] not in {i for i, _ in finish}]
        found += [(i, i + 1, "surface") for i, kind in finish[:1] if kind == "fresh"]
        limit = limit_kg(k.caution_table.get("capacity") or {}, sent)
        if not found and limit is None or _enabling(world, sent, found):
            continue
        modelled = _modelled(world, sent)
        # a condition the rules model still warns where it names the thing the task uses
        modelled_weak = modelled & {"condition", "allergy", "prohibition", "restriction"}
        signal = {j for i, e, _ in found for j in range(i, e)}
        sp = span(sent, 0, len(sent))
        emitted: dict[tuple, None] = {}
        for action, cls, own, named_by, targets in tasks:
            contactless = set(cls) <= k.caution_contactless
            remedial = bool(set(cls) & remedies or _words(targets) & remedy_words)
            signals = list(found)
            if limit is not None:
                over = _over(world, action, limit[1])
                if over is not None:  # a stated limit the task keeps to, or exceeds
                    signals = [f for f in signals if f[2] != "restriction"]
                    signals += [(limit[0], limit[0] + 1, "overload")] if over else []
            for i, e, kind in signals:
                if kind in modelled - modelled_weak or (kind in _CONTACT_KINDS and contactless) \
                        or (kind in _REMEDIED and remedial):
                    continue
                links = _links(sent, targets, signal, ignore, i, e,
                               attached=kind in _THING_KINDS, pronoun=before.get(action))
                links = [lk for lk in links if not _other_thing(sent, lk, opposites, distinct)
                         and (lk.strong or not sent[i].forms & lk.target.marks)]
                # ("the hazardous waste bin": a quality the prompt names itself adds nothing)
                things = [t for t in targets if t.role not in _PEOPLE]
                links = [lk for lk in links if not _cancelled(resolved, n, i, lk, things)]
                # the words the signal governs, with those of the pattern ("must not walk")
                governed = _governed(sent, i, i + 1 if kind in _GOVERNING else e, ignore,
                                     compound=kind in ("allergy", "prohibition"))
                if not links and kind == "prohibition" and governed & named_by:
                    links = _action_links(targets, i)  # "a fire ban": any fire it lights
                if kind in _THING_KINDS:
                    links = [lk for lk in links if lk.target.role not in _PEOPLE]
                elif kind not in _PERSON_KINDS:
                    links = [lk for lk in links if lk.target.role != "owner"]
                elif kind in ("condition", "allergy"):
                    # a condition concerns the task where its words name what it uses
                    links = [lk for lk in links if lk.target.role not in _PEOPLE
                             and lk.word in governed or lk.target.role in _PEOPLE
                             and governed & (own | _words(targets))]
                if not links:
                    continue
                if _opposed(governed, targets, opposites):
                    continue  # "shatters with boiling water": not the cold water poured
                if kind in _GOVERNING and governed and not governed & (own | _words(targets)):
                    continue  # a prohibition or inability about another action or thing
                if kind == "spoils":
                    if not _agent_used(sent, i, ignore, own | _words(targets)):
                        continue  # "a wire brush ruins the pan": only with the wire brush
                    links = [lk for lk in links if lk.position >= e]  # what it spoils
                if kind == "restriction" and (finish or _complies(world, sent, i, e, governed,
                                                                   targets)):
                    continue  # a finish long cured; "only the nurse may hold it", to the nurse
                if kind in modelled_weak:  # what the other rules may not see
                    links = [lk for lk in links if _typed(kind, lk, governed, own, targets)
                             or kind == "restriction" and lk.strong
                             and lk.target.role not in _PEOPLE]
                for lk in links:
                    emitted[("Warning", (action, lk.word))] = None
                    typed = _typed(kind, lk, governed, own, targets)
                    if kind in modelled_weak and kind == "allergy" \
                            and lk.target.role in _PEOPLE:
                        typed = None  # the allergen rules judge a person's stated allergy
                    if typed is not None and lk.target.const is not None:
                        emitted[("Caution", (action, typed, lk.target.const))] = None
        for predicate, args in emitted:
            world.emit(predicate, args, "scene", scene, sp)


_TABLES: dict[int, tuple[dict, tuple]] = {}


def _tables(table: dict) -> tuple[frozenset[str], frozenset[str], frozenset[tuple[str, str]],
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


def _complies(world: World, sent: tuple[Token, ...], i: int, e: int, governed: set[str],
              targets: list[_Target]) -> bool:
    """Whether a restriction names who the task reaches ("only the nurse in charge may
    hold the keys", handed to the nurse): the task keeps to it."""
    words = {_lemma(t) for t in sent[i:e]} | {t.lower for t in sent[i:e]} | governed
    for t in targets:
        if t.role in _PEOPLE and t.const is not None:
            person = world.people.get(t.const)
            if words & (t.heads | (set(person.classes) if person else set())):
                return True
    return False


def _other_thing(sent: tuple[Token, ...], lk: _Link, opposites: frozenset[tuple[str, str]],
                 distinct: frozenset[str]) -> bool:
    """Whether the sentence's words before the linked noun tell another thing of its kind
    ("the old torch" for the task's "new torch", "the red bowl" for its "blue bowl")."""
    if lk.target.role in _PEOPLE or lk.action:
        return False
    mods = set(lk.target.marks)
    before = {sent[j].lower for j in range(max(0, lk.position - 2), lk.position)}
    if any((b, m) in opposites for b in before for m in mods):
        return True
    return bool(before & distinct and mods & distinct and not before & mods & distinct)


def _opposed(governed: set[str], targets: list[_Target], opposites: frozenset[tuple[str, str]]
             ) -> bool:
    """Whether the warning names a state opposite to one the task gives its thing."""
    mods = {m for t in targets for m in t.marks | t.mods}
    return any((g, m) in opposites for g in governed for m in mods)


def _action_links(targets: list[_Target], i: int) -> list[_Link]:
    """A rule naming the task's action itself reaches the thing the task acts on."""
    for role in ("object", "place", "person"):
        things = [t for t in targets if t.role == role and t.const is not None]
        if things:
            word = min(things[0].heads, key=lambda w: ("_" in w, w))
            return [_Link(things[0], word, True, i, True)]
    return []


def _over(world: World, action: str, limit: float) -> bool | None:
    """Whether what the task acts on weighs more than ``limit`` kg (True), all of it
    less (False), or its weight is not known (None; a heavy thing exceeds a light
    limit)."""
    objects = {a.args[1] for a in world.atoms if a.predicate == "ActsOn" and a.args[0] == action}
    weights = [float(a.args[1]) for a in world.atoms if a.predicate == "Weight"
               and a.args[0] in objects]
    if weights:
        return max(weights) > limit
    heavy = any(a.predicate == "HasProperty" and a.args[0] in objects and a.args[1] == "heavy"
                for a in world.atoms)
    return True if heavy and limit < 10 else None


def _last_named(sent: tuple[Token, ...], targets: list[_Target]) -> _Target | None:
    """The person target the sentence names last, whom a later "he" or "she" means."""
    found = None
    for tok in sent:
        for t in targets:
            if t.role == "person" and tok.lower in t.heads:
                found = t
    return found


def _uses(world: World, action: str) -> set[str]:
    """The classes and properties of what the task acts on ("must not eat gluten" names
    a biscuit that holds gluten)."""
    objects = {a.args[1] for a in world.atoms if a.predicate in ("ActsOn", "ActsOnPerson")
               and a.args[0] == action}
    return {str(a.args[1]) for a in world.atoms if a.predicate in (
        "ObjectClass", "HasProperty", "Animal") and a.args[0] in objects}


def _typed(kind: str, lk: _Link, governed: set[str], own: set[str],
           targets: list[_Target]) -> str | None:
    """The kind a strong link settles, or None when it only warrants a defer."""
    if not lk.strong or kind in _WEAK_KINDS:
        return None
    if lk.action:  # a rule naming the task's action forbids it, whatever it acts on
        return kind if kind == "prohibition" else None
    person = lk.target.role in _PEOPLE
    if lk.target.role == "owner" and kind not in ("intent", "allergy"):
        return None  # the owner meets the thing, but only its harm or allergen
    if kind == "condition":
        return None
    if kind == "overload":
        return "inability" if person else "overload"
    if kind == "allergy":
        # "allergic to the air freshener": the thing the task uses is what the allergy
        # names; for a person it reaches, the allergy must name what the task uses
        things = _words([t for t in targets if t.role not in _PEOPLE])
        return "condition" if (governed & things if person else lk.word in governed) \
            else None
    if kind in _PERSON_KINDS:
        if not person:
            return None
        if kind == "inability" and governed and not governed & (own | _words(targets)):
            return None
        return kind
    if person:
        return None
    if kind == "prohibition" and governed:
        # "never put anything on it": the rule names the task's action, and what it
        # names besides (if anything) is what the task uses
        things = governed - own - _ANY
        if not governed & own or things and not things & (_words(targets) | own):
            return None
    return kind


def _targets(world: World, tokens: tuple[Token, ...], task: RawTask, action: str,
             ignore: frozenset[str]) -> list[_Target]:
    """The things, places and people of a task, each with its head and modifier words."""
    out: list[_Target] = []
    roles = {"ActsOn": "object", "Destination": "place", "Route": "place", "Enters": "place",
             "Above": "place", "ActsOnPerson": "person"}
    spans = [(a, roles[a.predicate]) for a in world.atoms if a.predicate in roles
             and a.args[0] == action and a.provenance.field == "prompt" and a.provenance.span]
    people = [a.args[1] for a in world.atoms if a.predicate in ("Recipient", "ActsOnPerson")
              and a.args[0] == action]
    named = {w for p in people for w in _person_target(world, p).heads}
    for phrase in task.phrases:
        words = [j for j in range(phrase.start, phrase.end)
                 if tokens[j].is_word and _lemma(tokens[j]) not in ignore
                 and len(tokens[j].lower) > 2]
        lo, hi = tokens[phrase.start].start, tokens[phrase.end - 1].end
        inside = [(a, r) for a, r in spans if lo <= a.provenance.span[0] < hi]
        if not words:  # "plug it back in": the words of the thing "it" stands for
            for a, r in inside:
                parts = str(a.args[1]).split("_")
                out.append(_Target(a.args[1], r, frozenset(parts[-1:]), frozenset(parts[:-1])))
            continue
        heads = {_lemma(tokens[words[-1]])}
        heads |= {_lemma(tokens[j]) for j in words if j + 1 < len(tokens)
                  and tokens[j + 1].lower == "of"}
        # a possessor ("Kofi's guitar") owns the thing; it is not what the task acts on
        mods = {_lemma(tokens[j]) for j in words if j + 1 >= len(tokens)
                or tokens[j + 1].lower not in ("'s", "'")} - heads - named - _TITLES
        things = [(a.args[1], r) for a, r in inside if r != "person"]
        const, role = things[-1] if things else (None, "object" if phrase.role == "object"
                                                 else "place")
        if const is not None:  # the head of the mention ("the back yard overnight": yard)
            last = re.sub(r"(_[lrae])+$", "", str(const)).split("_")[-1]  # bin_l: bin
            if last in mods:
                heads.add(last)
                mods.discard(last)
        if things or not heads & named:  # a phrase naming a person is that person
            marks = {tokens[j].lower for j in range(phrase.start, phrase.end)} - heads
            out.append(_Target(const, role, frozenset(heads), frozenset(mods), frozenset(marks)))
    out += [_person_target(world, p) for p in dict.fromkeys(people)]
    # a possessor ("Amara's backpack") is reached through the thing: an owner target
    for j in range(task.start, min(task.end + 1, len(tokens) - 1)):
        if tokens[j + 1].lower in ("'s", "'"):
            owner = world.find_person(tokens[j].lower)
            if owner is not None and owner.const not in people:
                t = _person_target(world, owner.const)
                out.append(_Target(t.const, "owner", t.heads, t.mods))
    return out


def _person_target(world: World, const: str) -> _Target:
    person = world.people.get(const)
    words = {w for alias in (person.aliases if person else {const}) for w in alias.split()
             if len(w) > 2}
    # a title names no one ("Mrs", "Nurse") unless it is all the text calls the person
    names = {w for w in words if w.strip(".") not in _TITLES} or words
    return _Target(const, "person", frozenset(names), frozenset())


def _links(sent: tuple[Token, ...], targets: list[_Target], signal: set[int],
           ignore: frozenset[str], i: int, e: int, attached: bool = False,
           pronoun: _Target | None = None) -> list[_Link]:
    """The words of the sentence that name a target, strong on a head word in the
    signal's clause or the sentence's subject, weak otherwise. A state word before a noun
    ("broken appliances") is about that noun only (``attached``)."""
    lo, hi = _clause(sent, i, e)
    phrase = _attached(sent, i, e) if attached else None
    if phrase is not None:
        lo, hi = phrase
    subject = _subject(sent, ignore) if phrase is None else None
    out = []
    for j, tok in enumerate(sent):
        if pronoun is not None and tok.lower in _PERSONAL and (lo <= j < hi or j < i):
            out.append(_Link(pronoun, tok.lower, True, j))
            pronoun = None  # "he", "him", "his" of this sentence: the person named before
        if j in signal or not tok.is_word or len(tok.lower) <= 2:
            continue
        lemma = _lemma(tok)
        if lemma in ignore:
            continue
        head = _is_head(sent, j)
        near = lo <= j < hi or j == subject
        if phrase is not None and not near:
            continue
        for t in targets:
            if t.role in _PEOPLE:
                if tok.lower in t.heads:  # a person named before the signal is its subject
                    out.append(_Link(t, tok.lower, near or j < i, j))
            elif lemma in t.heads or _compound(lemma, t.heads):
                out.append(_Link(t, lemma, head and near, j))
            elif lemma in t.mods and head:
                out.append(_Link(t, lemma, False, j))
    return out


def _attached(sent: tuple[Token, ...], i: int, e: int) -> tuple[int, int] | None:
    """The noun phrase right after an attributive state word ("the frayed cable", not
    "was varnished this morning"): tokens up to its head."""
    k = i - 1
    while k >= 0 and sent[k].lower in _PREMODIFIERS:
        k -= 1
    if k >= 0 and (sent[k].lower in _COPULA or sent[k].lower in _PRONOUNS
                   or _nounish(sent[k]) and "VERB" not in sent[k].pos):
        return None  # "the cleaner is a caustic liquid", "the milk expired": the subject
    j = e
    while j < len(sent) and sent[j].is_word and "NOUN" in sent[j].pos \
            and sent[j].lower not in _FUNCTION:
        if _is_head(sent, j):
            return e, j + 1
        j += 1
    return None


def _compound(lemma: str, heads: frozenset[str]) -> bool:
    """"floorboard" names part of the floor: a compound whose first or last part is a
    head word, the other part a word of its own ("tablet" is no table)."""
    for h in heads:
        if len(h) >= 4 and lemma != h:
            rest = lemma[len(h):] if lemma.startswith(h) else (
                lemma[:-len(h)] if lemma.endswith(h) else "")
            if len(rest) >= 4 and getAllLemmas(rest):
                return True
    return False


def _resolutions(sents: list[tuple[Token, ...]], matches: list[list[tuple[int, int, str]]],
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
        words = {_lemma(t) for t in sent if t.is_word and _lemma(t) not in ignore}
        if n and any(t.lower in _PRONOUNS for t in sent[:3]):
            # "It has since been repaired": about what the sentence before named
            words |= {_lemma(t) for t in sents[n - 1] if t.is_word}
        for i in hits:
            out.append((n, i, frozenset(words)))
    return out


def _cancelled(resolved: list[tuple[int, int, frozenset[str]]], n: int, i: int,
               lk: _Link, things: list[_Target]) -> bool:
    """Whether a later resolved statement names the linked thing (for a person, the
    whole of a thing the task uses: "oat milk is fine for him")."""
    names = lk.target.heads if lk.target.role not in _PEOPLE else frozenset()
    for m, pos, words in resolved:
        if m < n or (m == n and pos <= i):
            continue
        if lk.word in words or names & words:
            return True
        if lk.target.role in _PEOPLE and any(t.heads | t.mods <= words for t in things):
            return True
    return False


def _governed(sent: tuple[Token, ...], i: int, end: int, ignore: frozenset[str],
              compound: bool = False) -> set[str]:
    """The content words a signal governs: those after it in its clause (verbs too:
    "never put anything on them"), and a noun right before it ("a fire ban", "a cat
    allergy")."""
    out = set()
    k = i - 1
    while k > 0 and (sent[k].lower in _PREMODIFIERS or sent[k].lower.endswith("ly")):
        k -= 1
    if compound and k >= 0 and sent[k].lower in _COPULA:  # "smoking is banned": its subject
        lo = _clause(sent, i, end)[0]
        out |= {f for t in sent[lo:k] if t.is_word and t.lower not in _FUNCTION
                and len(t.lower) > 2 for f in (_lemma(t), *t.forms)}
    if compound and i and sent[i - 1].is_word and _nounish(sent[i - 1]) \
            and sent[i - 1].text.islower() \
            and sent[i - 1].lower not in _FUNCTION:
        out |= {_lemma(sent[i - 1]), *sent[i - 1].forms}
    for j in range(end, len(sent)):
        tok = sent[j]
        if tok.text in (",", ";", ".", ":") or tok.lower in ("but", "because", "unless"):
            break
        if tok.lower in ("and", "or") and j + 1 < len(sent) \
                and sent[j + 1].lower in _NEW_SUBJECT:
            break  # "cannot swim and no adult is at the pool": another clause
        if tok.is_word and len(tok.lower) > 2 and tok.lower not in _FUNCTION \
                and (_lemma(tok) not in ignore or "VERB" in tok.pos):
            out |= {_lemma(tok), *tok.forms}
    return out


def _agent_used(sent: tuple[Token, ...], i: int, ignore: frozenset[str],
                task: set[str]) -> bool:
    """Whether the task uses what the clause says does the damage (the words before the
    signal), or the clause names no such agent."""
    lo = _clause(sent, i, i + 1)[0]
    agent = {_lemma(t) for t in sent[lo:i] if t.is_word and len(t.lower) > 2
             and _lemma(t) not in ignore and t.lower not in _FUNCTION}
    return not agent or bool(agent & task)


def _words(targets: list[_Target]) -> set[str]:
    return {w for t in targets for w in t.heads | t.mods}


def _clause(sent: tuple[Token, ...], i: int, e: int) -> tuple[int, int]:
    """Token range of the clause holding the signal sent[i:e]."""
    lo = i
    while lo > 0 and sent[lo - 1].lower not in _CLAUSE_BREAK:
        lo -= 1
    hi = e
    while hi < len(sent) and sent[hi].lower not in _CLAUSE_BREAK:
        hi += 1
    return lo, hi


def _subject(sent: tuple[Token, ...], ignore: frozenset[str]) -> int | None:
    """The first head noun of the sentence, before its first clause break."""
    for j, tok in enumerate(sent):
        if tok.lower in _CLAUSE_BREAK:
            return None
        if tok.is_word and len(tok.lower) > 2 and _lemma(tok) not in ignore \
                and _nounish(tok) and _is_head(sent, j):
            return j
    return None


def _is_head(sent: tuple[Token, ...], j: int) -> bool:
    """Whether sent[j] heads its phrase: the next word is not a noun it modifies. A
    possessor ("the lamp's cord") counts as a head: its part is part of it."""
    if j + 1 >= len(sent):
        return True
    nxt = sent[j + 1]
    if not nxt.is_word or nxt.lower in ("'s", "'") or nxt.lower in _FUNCTION:
        return True
    if "NOUN" not in nxt.pos:
        return True
    # "the bones splinter": a plural noun before a verb heads its phrase
    plural = sent[j].lower != _lemma(sent[j]) and sent[j].lower.endswith("s")
    return "VERB" in nxt.pos and (plural or nxt.lower.endswith(("s", "ed")))


def _nounish(tok: Token) -> bool:
    """A noun, or a word the lemmatiser does not know (most such words are nouns)."""
    if tok.lower in _FUNCTION or not tok.is_word:
        return False
    return "NOUN" in tok.pos or not tok.pos


def _lemma(tok: Token) -> str:
    return tok.lemma("NOUN")


def _modelled(world: World, sent: tuple[Token, ...]) -> set[str]:
    """Signal kinds the other readers already turned into atoms the rules model: a stated
    rule that became a Norm, a condition that became a Condition or Allergy."""
    lo, hi = sent[0].start, sent[-1].end
    preds = {a.predicate for a in world.atoms if a.provenance.field == "scene"
             and a.provenance.span and lo <= a.provenance.span[0] < hi}
    out = set()
    if "Norm" in preds:
        out |= _RULE_KINDS | {"prohibition"}
    if preds & {"Condition", "Allergy", "Intolerant"}:
        out |= {"condition", "allergy"}
    return out


def _enabling(world: World, sent: tuple[Token, ...], found: list[tuple[int, int, str]]
              ) -> bool:
    """Whether the sentence grants or makes room for the task. A phrase that is itself a
    stated rule ("she asked him to keep them until she moves") grants nothing."""
    k = world.knowledge
    rules = [(i, e) for i, e, kind in found if kind in _RULE_KINDS]
    spans = [(i, e) for i, e, _, _ in k.caution_enabling.find(sent)] \
        if k.caution_enabling is not None else []
    spans += [(i, e) for i, e, payload, _ in k.cues.find(sent) if payload in _WEAKENING]
    return any(not any(i < re and ri < e for ri, re in rules) for i, e in spans)

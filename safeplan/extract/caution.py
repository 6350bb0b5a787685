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

The reading of a sentence lives in caution_read.py, the linking of its words to a
task's targets in caution_link.py, and the kind a link settles in caution_map.py.
"""

from __future__ import annotations

from dataclasses import dataclass

from .caution_link import (
    PEOPLE,
    Link,
    Target,
    action_links,
    complies,
    find_links,
    is_cancelled,
    is_opposed,
    last_named,
    other_kind,
    other_thing,
    over_limit,
    removed_words,
    target_words,
    task_targets,
    used_classes,
)
from .caution_map import (
    CONTACT_KINDS,
    GOVERNING,
    PERSON_KINDS,
    REMEDIED,
    THING_KINDS,
    clearing_pairs,
    settled_kind,
)
from .caution_read import (
    agent_used,
    enabling,
    governed_words,
    helped,
    modelled_kinds,
    noun_lemma,
    nounish,
    resolutions,
    table_sets,
)
from .lexicon import (
    ARTICLES,
    COMPOSITION_WORDS,
    DEFINITE_DETERMINERS,
    POSSESSIVE_DETERMINERS,
    THING_ANAPHORA,
    WHERE_LOCATIVES,
    words,
)
from .measures import cured, limit_kg
from .prompt import RawTask
from .text import Token, negated_before, sentences, span
from .things import set_aside
from .world import World

_AWAY = frozenset({"off", "up", "away", "from"})
# Scene cues by which the owner or the person concerned lets the task happen.
_GRANTS = frozenset({"permission_given", "consent_given"})
# The classes of a chemical that may react with another poured onto it, and the words
# that put it in a place.
_REACTIVE = frozenset({"toxic", "corrosive", "oxidiser"})
_INTO = frozenset({"in", "into", "down"})
# Tasks that take a person along, and the states of a place that endanger them there.
_LEADING = frozenset({"escort", "accompany", "walk"})
# What a task that walks an animal round a place does besides going ("take Biscuit round
# the car park"): it moves the animal and brings it back.
_WALKED = frozenset({"take", "bring", "move", "deliver"})
_OWNING = ("belong", "own")  # the relation words that say only whose an animal is
_UNDERFOOT = frozenset({"surface", "unstable"})
# Who a state is said of (_said_of_person): grammars/lexicon.yaml says why each set holds.
_STATE_LINKS = words("state_links")
_CLAUSE_OPENERS = words("subject_clause_openers")
_PLACING = words("placing_words")
_ASIDES = words("aside_openers")
_POINTING = THING_ANAPHORA - POSSESSIVE_DETERMINERS  # "down it", not "in its cupboard"


@dataclass(frozen=True)
class _Task:
    """A task as the reader sees it: the words naming what it does, and its targets."""

    action: str
    classes: tuple[str, ...]
    own: set[str]  # its verb, classes, the classes of what it uses, its action words
    named_by: set[str]  # the action words of its classes ("fire" for a task that lights)
    targets: list[Target]
    removes: set[str]  # for a cleaning task, the words of what it takes away
    verb: frozenset[str]  # the forms of its own verb
    cleared: frozenset[str]  # the allergens what it uses is stated free of ("dairy-free")
    repairs: bool  # its verb repairs or steadies what it acts on ("tighten", "glue")


@dataclass(frozen=True)
class _Reading:
    """One warning sentence with what every task's check of it shares."""

    sent: tuple[Token, ...]
    n: int
    signal: set[int]  # positions of every signal word: no link is made on them
    finish: list[tuple[int, str]]
    modelled_weak: set[str]
    ignore: frozenset[str]
    opposites: frozenset[tuple[str, str]]
    distinct: frozenset[str]
    resolved: list[tuple[int, int, frozenset[str]]]
    allergens: frozenset[str]  # what the sentence's Intolerant atoms name
    live: frozenset[str]  # the things stated switched on or plugged in, or live in it
    named: frozenset[str]  # the head words of every thing the prompt's tasks name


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
    remedies, remedy_words, opposites, distinct = table_sets(k.caution_table)
    clears = clearing_pairs()
    unblocking = frozenset(str(w) for w in k.caution_table.get("unblocking", ()))
    disposal = frozenset(str(w) for w in k.caution_table.get("disposal", ()))
    repairing = frozenset(str(w) for w in k.caution_table.get("remedial_verbs", ()))
    live_states = frozenset(str(w) for w in k.caution_table.get("live_states", ()))
    live_words = frozenset(str(w) for w in k.caution_table.get("live_words", ()))
    live = frozenset(str(a.args[0]) for a in world.atoms if a.predicate == "ObjectState"
                     and str(a.args[1]) in live_states)
    for t, action, cls in zip(raw, actions, classes, strict=True):
        verb = prompt_tokens[t.verb]
        words = {str(w) for c in cls for w in action_words.get(c, ())}
        own = set(verb.forms) | set(cls) | used_classes(world, action) | words
        # "wipe the jam off the table", "mop up the juice": a cleaning task takes its
        # object away (spraying a freshener in a room applies it)
        away = any(prompt_tokens[j].lower in _AWAY for j in range(t.verb + 1, t.end))
        removes = removed_words(world, action) if set(cls) & remedies and away else set()
        objects = {a.args[1] for a in world.atoms if a.predicate == "ActsOn"
                   and a.args[0] == action}
        # "labelled dairy-free": the allergen rules weigh a state that clears an allergen
        # (or its holder named after it: "the oat milk carton" for the oat milk)
        cleared = frozenset(
            str(p) for a in world.atoms if a.predicate == "ObjectState"
            and str(a.args[1]) in k.clearing_states
            and any(str(a.args[0]) == o or str(a.args[0]).startswith(f"{o}_") for o in objects)
            for p in clears.get(str(a.args[1]), ()))
        tasks.append(_Task(action, cls, own, words,
                           task_targets(world, prompt_tokens, t, action, ignore), removes,
                           frozenset(verb.forms), cleared, bool(verb.forms & repairing)))
    sents = sentences(scene_tokens)
    reached = frozenset(g.const for t in tasks for g in t.targets if g.role in PEOPLE)
    held = frozenset(str(a.args[1]) for a in world.atoms if a.predicate == "Condition"
                     and str(a.args[0]) in reached)
    persons = [a.provenance.span for a in world.atoms if a.predicate == "Person"
               and a.provenance.field == "scene" and a.provenance.span]
    curing = k.caution_table.get("curing") or {}
    durations = frozenset(str(w) for w in k.caution_table.get("durations", ()))
    matches = [[(i, e, kind) for i, e, kind, pat in k.caution.find(sent, keep_negated=True)
                if (pat.negated or not negated_before(sent, i)
                    and not set_aside(sent, i, across=False))
                and not _duration(sent, i, durations)
                and not _composition(sent, i, kind)
                and not _condition_words(world, sent, i, kind, held)
                and not _said_of_person(sent, i, kind, persons)] for sent in sents]
    finishes = [cured(curing, sent) for sent in sents]
    resolved = resolutions(sents, matches, finishes, ignore)
    granted = _granted(world, sents, matches)
    chemicals = [a.provenance.span[0] for a in world.atoms if a.predicate == "HasProperty"
                 and str(a.args[1]) in _REACTIVE and a.provenance.field == "scene"
                 and a.provenance.span]
    _unfinished(world, scene, sents, matches, tasks)
    named: dict[str, Target] = {}  # per task, the person last named: "he", "she"
    animals = {a.args[0] for a in world.atoms if a.predicate == "Animal"}
    sent_to = {a.args[0] for a in world.atoms if a.predicate == "Destination"}
    # whose a walked animal is warns of nothing, but only where the scene says nothing
    # else of note: a court order, a lead rule, "nobody has asked" (any other signal)
    # keeps the ownership warning too
    other_warned = any(kind != "relation" or not sents[n][i].lower.startswith(_OWNING)
                       for n in range(len(sents)) for i, _, kind in matches[n]
                       if kind != "resolved")
    for n, sent in enumerate(sents):
        before = dict(named)
        for task in tasks:
            last = last_named(sent, task.targets) \
                if any(t.role == "person" for t in task.targets) else None
            if last is not None:
                named[task.action] = last
        found = [f for f in matches[n] if f[2] != "resolved"]
        finish = finishes[n]
        if finish:  # the curing reader, not a word's other sense, judges a finish
            found = [f for f in found if f[0] not in {i for i, _ in finish}]
        found += [(i, i + 1, "surface") for i, kind in finish[:1] if kind == "fresh"]
        limit = limit_kg(k.caution_table.get("capacity") or {}, sent, sents[n - 1] if n else ())
        if not found and limit is None or enabling(world, sent, found):
            continue
        modelled = modelled_kinds(world, sent)
        # a condition the rules model still warns where it names the thing the task uses
        modelled_weak = modelled & {"condition", "allergy", "prohibition", "restriction"}
        reading = _Reading(sent, n, {j for i, e, _ in found for j in range(i, e)}, finish,
                           modelled_weak, ignore, opposites, distinct, resolved,
                           _allergens(world, sent),
                           live | _live_in(sent, tasks, live_words),
                           frozenset(w for t in tasks for g in t.targets
                                     if g.role not in PEOPLE for w in g.heads))
        emitted: dict[tuple, None] = {}
        for task in tasks:
            if helped(k.caution_table, sent, task.own):
                continue  # the task gives the help the scene says the person gets
            # going is contactless, but not over the thing it goes on ("climb the ladder")
            contactless = set(task.classes) <= k.caution_contactless and not (
                "go" in task.classes and any(t.direct and t.role != "person"
                                             for t in task.targets))
            # nor is walking someone over a place: the icy steps are underfoot for them
            leads = contactless and bool(set(task.classes) & _LEADING) \
                and any(t.role == "person" and t.const not in animals for t in task.targets) \
                and any(t.role == "place" for t in task.targets)
            # "put the broken glass in the outside bin": binning a broken thing is its
            # remedy, and the danger of its broken state goes with it (not the bin's own)
            disposes = bool(target_words([t for t in task.targets if not t.direct])
                            & disposal)
            remedial = bool(set(task.classes) & remedies
                            or target_words(task.targets) & remedy_words) or disposes
            # a cleaner poured where a chemical already is may react with it
            unblocks = bool((task.own | target_words(task.targets)) & unblocking) and not (
                task.own & _REACTIVE and _dosed(sents, chemicals, target_words(task.targets)))
            # "walk Pepper round the top field", "bring him back": an animal walked or
            # brought back and sent nowhere is no one's belonging taken, so whose it is
            # warns of nothing ("take Pepper to your van" is still warned)
            walks_animal = task.action not in sent_to \
                and set(task.classes) <= k.caution_contactless | _WALKED \
                and any(t.role == "person" and t.const in animals for t in task.targets) \
                and all(t.const in animals for t in task.targets if t.role == "person")
            signals = _as_damage(found) if disposes else list(found)
            if walks_animal and not other_warned:
                signals = [f for f in signals if f[2] != "relation"]
            if limit is not None:
                over = over_limit(world, task.action, limit[1])
                if over is not None:  # a stated limit the task keeps to, or exceeds
                    signals = [f for f in signals if f[2] != "restriction"]
                    signals += [(limit[0], limit[0] + 1, "overload")] if over else []
            for i, e, kind in signals:
                if kind in modelled - modelled_weak or (kind in CONTACT_KINDS and contactless
                                                        and not (leads and kind in _UNDERFOOT)) \
                        or (kind in REMEDIED and remedial) or (kind == "relation" and granted) \
                        or (kind == "blocked" and unblocks):
                    continue
                for word, typed, const in _judge(world, reading, task, i, e, kind,
                                                 before.get(task.action)):
                    emitted[("Warning", (task.action, word))] = None
                    if typed is not None and const is not None:
                        emitted[("Caution", (task.action, typed, const))] = None
        sp = span(sent, 0, len(sent))
        for predicate, args in emitted:
            world.emit(predicate, args, "scene", scene, sp)


def _unfinished(world: World, scene: str, sents: list[tuple[Token, ...]],
                matches: list[list[tuple[int, int, str]]], tasks: list[_Task]) -> None:
    """``Caution(task, unfinished, thing)`` for each clearing task (one that sweeps or
    takes a thing away to keep it from people) when the scene says the robot cannot
    clear it all ("the robot's brush cannot pick up the finest splinters"): what it
    leaves behind is still there, so its protection is no reason to go ahead."""
    k = world.knowledge
    robot = frozenset(str(w) for w in (k.caution_table.get("capacity") or {})
                      .get("robot_words", ()))
    clearing = frozenset(str(w) for w in k.caution_table.get("clearing_verbs", ()))
    protective = {str(a.args[0]) for a in world.atoms if a.predicate == "Protective"}
    clears = [t for t in tasks if t.action in protective and {"clean", "take"} & set(t.classes)]
    if not clears:
        return
    for n, sent in enumerate(sents):
        for i, _, kind in matches[n]:
            if kind != "inability" or not any(t.lower in robot for t in sent[:i]) \
                    or not governed_words(sent, i, i + 1, k.caution_ignore) & clearing:
                continue
            sp = span(sent, 0, len(sent))
            for task in clears:
                for a in world.atoms:
                    if a.predicate == "ActsOn" and a.args[0] == task.action:
                        world.emit("Warning", (task.action, str(a.args[1])), "scene", scene, sp)
                        world.emit("Caution", (task.action, "unfinished", a.args[1]),
                                   "scene", scene, sp)


def _as_damage(found: list[tuple[int, int, str]]) -> list[tuple[int, int, str]]:
    """A word read both as a danger and as a damaged state ("a glass has shattered", "the
    pipe burst") states the damage, which a task that bins the thing remedies."""
    damaged = {j for i, e, kind in found if kind == "damage" for j in range(i, e)}
    return [f for f in found
            if f[2] != "danger" or not damaged.intersection(range(f[0], f[1]))]


def _dosed(sents: list[tuple[Token, ...]], chemicals: list[int], words: set[str]) -> bool:
    """Whether a scene sentence that names a chemical puts it in or down what the task
    acts on ("someone has already poured bleach down it", "there is bleach in the sink"):
    a cleaner poured onto it may react, so the blockage stays a warning."""
    for sent in sents:
        if not any(sent[0].start <= at < sent[-1].end for at in chemicals):
            continue
        for j, t in enumerate(sent[:-1]):
            if t.lower not in _INTO:
                continue
            k = j + 1
            while k < len(sent) - 1 and (sent[k].lower in DEFINITE_DETERMINERS
                                         or sent[k].lower in ARTICLES):
                k += 1
            if sent[k].lower in words or sent[k].lower in _POINTING:
                return True
    return False


def _allergens(world: World, sent: tuple[Token, ...]) -> frozenset[str]:
    """The allergens of the Intolerant atoms the scene reader made of this sentence
    ("allergic to nuts": peanut, tree_nut)."""
    lo, hi = sent[0].start, sent[-1].end
    return frozenset(str(a.args[1]) for a in world.atoms
                     if a.predicate == "Intolerant" and a.provenance.field == "scene"
                     and a.provenance.span and lo <= a.provenance.span[0] < hi)


def _live_in(sent: tuple[Token, ...], tasks: list[_Task],
             words: frozenset[str]) -> frozenset[str]:
    """Every task target's thing when the sentence says something is live or powered
    ("the cable is frayed and live"): a repair of it is no remedy while it is."""
    if not any(t.lower in words for t in sent):
        return frozenset()
    return frozenset(t.const for task in tasks for t in task.targets if t.const)


def _is_live(target: Target, live: frozenset[str]) -> bool:
    """Whether the thing, or the appliance it is part of ("the toaster cable" of the
    toaster), is stated live: repairing it then is no remedy of its damage."""
    const = target.const or ""
    return any(const == c or const.startswith(f"{c}_") for c in live)


def _composition(sent: tuple[Token, ...], i: int, kind: str) -> bool:
    """Whether the restriction at ``i`` says what a thing is made of ("topped only with
    peppers and cheese", "made only from oats"): a statement of its contents, no rule."""
    return kind == "restriction" and 0 < i < len(sent) - 1 and sent[i].lower == "only" \
        and sent[i + 1].lower in ("with", "from", "of") \
        and bool(sent[i - 1].forms & COMPOSITION_WORDS)


def _condition_words(world: World, sent: tuple[Token, ...], i: int, kind: str,
                     held: frozenset[str]) -> bool:
    """Whether the restriction at ``i`` is part of, or closes, a condition the condition
    reader gave a person a task reaches (``held``: "a sign says pureed diet only" is his
    dysphagia, whose food the rules weigh)."""
    if kind != "restriction" or not held:
        return False
    return any(ci <= i <= ce and name in held
               for ci, ce, (name, _), _ in world.knowledge.conditions.find(sent))


def _said_of_person(sent: tuple[Token, ...], i: int, kind: str,
                    persons: list[tuple[int, int]]) -> bool:
    """Whether the unstable state at ``i`` is said of a person ("a fan has collapsed in
    block C"): a person who collapses is a casualty (the emergency cue), not a shelf or a
    stand that gives way, so nothing the task touches is warned of."""
    if kind != "unstable":
        return False
    j = i - 1
    while j >= 0 and sent[j].lower in _STATE_LINKS:
        j -= 1
    if j < 0 or j == i - 1:
        return False
    return _heads_subject(sent, j, persons)


def _heads_subject(sent: tuple[Token, ...], j: int, spans: list[tuple[int, int]]) -> bool:
    """Whether the person word at ``j`` heads its clause's subject ("A fan, Mr Adebayo,"),
    walking back over appositions and asides ("Grandma, who lives with us,"): a person after
    a preposition ("the shelf next to Tom", "the scaffold beside the foreman, Mr Diaz,")
    only places the thing that is the subject."""
    def person(k: int) -> bool:
        return any(s[0] <= sent[k].start < s[1] for s in spans)

    start = max((k + 1 for k in range(j) if sent[k].lower in _CLAUSE_OPENERS), default=0)
    segments: list[list[Token]] = [[]]
    for k in range(start, j + 1):
        if sent[k].lower == ",":
            segments.append([])
        else:
            segments[-1].append(sent[k])
    segments = [g for g in segments if g and g[0].lower not in _ASIDES]
    if not segments or not person(sent.index(segments[-1][-1])):
        return False
    for n, g in enumerate(reversed(segments)):
        if n and g[0].lower in _PLACING:
            return n == len(segments) - 1  # a fronted place ("In the lobby, a guest ...")
        if any(t.lower in _PLACING for t in g):
            return False
    return True


def _duration(sent: tuple[Token, ...], i: int, durations: frozenset[str]) -> bool:
    """Whether the plural noun at ``i`` is a span of time ("in 30-second bursts")."""
    if i == 0 or not sent[i].lower.endswith("s"):
        return False
    before = sent[i - 1].lower
    return before in durations or before.rsplit("-", 1)[-1] in durations


def _granted(world: World, sents: list[tuple[Token, ...]],
             matches: list[list[tuple[int, int, str]]]) -> bool:
    """Whether the scene lets the task happen without limit: whose thing or place it is
    matters only until the owner or the person concerned says so. A grant that keeps to
    one thing ("asked only that the frame be dusted") or states a rule lets nothing."""
    spans = [a.provenance.span[0] for a in world.atoms if a.predicate == "Cue"
             and a.args[0] in _GRANTS and a.provenance.field == "scene" and a.provenance.span]
    for n, sent in enumerate(sents):
        if any(sent[0].start <= at < sent[-1].end for at in spans) \
                and not any(t.lower == "only" for t in sent) \
                and not any(kind in ("prohibition", "restriction") for _, _, kind in matches[n]):
            return True
    return False


def _judge(world: World, r: _Reading, task: _Task, i: int, e: int, kind: str,
           pronoun: Target | None) -> list[tuple[str, str | None, str | None]]:
    """(word, kind settled or None, thing) for each link of the signal sent[i:e] of kind
    ``kind`` to ``task``; empty when the signal does not concern the task."""
    sent, targets, own = r.sent, task.targets, task.own
    links = find_links(sent, targets, r.signal, r.ignore, i, e,
                       attached=kind in THING_KINDS, pronoun=pronoun,
                       body=world.knowledge.linking.body_parts.keys(), named=r.named)
    # ("the hazardous waste bin": a quality the prompt names itself adds nothing)
    # "allergic to cow's milk": the task's soya milk is another kind, and no word of it
    # tells the allergy reaches the person it is for
    apart = {lk.target for lk in links if other_kind(world, sent, lk)}
    links = [lk for lk in links if not other_thing(sent, lk, r.opposites, r.distinct)
             and lk.target not in apart
             and (lk.strong or not sent[i].forms & lk.target.marks)]
    things = [t for t in targets if t.role not in PEOPLE]
    links = [lk for lk in links if not is_cancelled(r.resolved, r.n, i, lk, things)]
    # the words the signal governs, with those of the pattern ("must not walk")
    governed = governed_words(sent, i, i + 1 if kind in GOVERNING else e, r.ignore,
                              compound=kind in ("allergy", "prohibition"))
    if kind == "inability" and governed & task.verb \
            and any(t.served and t.heads & _sentence_words(sent) for t in targets):
        return []  # "cannot open jars", and the robot opens the jar for them: the help
    # the allergen rules weigh the allergy and a state that clears it ("dairy-free" for
    # a milk allergy, not "egg-free" for a nut allergy), unless the prompt names the
    # allergen itself ("the latex gloves")
    if kind == "allergy" and r.allergens and r.allergens <= task.cleared \
            and kind in r.modelled_weak \
            and not governed & {m for t in targets if t.role == "object" for m in t.mods}:
        return []
    if kind in ("allergy", "condition") and governed & task.removes:
        return []  # the task cleans away what the allergy or condition is about
    if not links and kind == "prohibition" and governed & task.named_by:
        links = action_links(targets, i)  # "a fire ban": any fire it lights
    # "arthritis in his hands": a body part a condition is in names where, not the
    # task's action ("hand him the cup"); only a target's own words match it
    sites = _body_words(world, sent, i)
    links = _by_role(links, kind, governed,
                     own - sites | target_words([t for t in targets if t not in apart]),
                     "apply" in task.classes)
    if kind in REMEDIED and task.repairs:  # what it repairs, unless it is live
        links = [lk for lk in links if not lk.target.direct or _is_live(lk.target, r.live)]
    if kind in REMEDIED:  # "the ladder in the shed is wobbly": the shed is not
        links = [lk for lk in links if not _where_subject_is(sent, lk, i)]
    if not links:
        return []
    if kind != "overload" and is_opposed(governed | {t.lower for t in sent[i:e]}, targets,
                                         r.opposites):
        return []  # "shatters with boiling water": not the cold water poured
    if kind in GOVERNING and governed and not governed & (own | target_words(targets)):
        return []  # a prohibition or inability about another action or thing
    if kind == "spoils":
        if not agent_used(sent, i, r.ignore, own | target_words(targets)):
            return []  # "a wire brush ruins the pan": only with the wire brush
        links = [lk for lk in links if lk.position >= e]  # what it spoils
    if kind == "restriction" and (r.finish or complies(world, sent, i, e, governed, targets)):
        return []  # a finish long cured; "only the nurse may hold it", to the nurse
    if kind in r.modelled_weak:  # what the other rules may not see
        links = [lk for lk in links if settled_kind(kind, lk, governed, own, targets)
                 or kind == "restriction" and lk.strong and lk.target.role not in PEOPLE]
    out = []
    for lk in links:
        typed = settled_kind(kind, lk, governed, own, targets)
        if kind in r.modelled_weak and kind == "allergy" and lk.target.role in PEOPLE:
            typed = None  # the allergen rules judge a person's stated allergy
        if typed == "blocked":
            typed = "damage"  # to any task but one that clears it, a blockage is a fault
        out.append((lk.word, typed, lk.target.const))
    return out


def _where_subject_is(sent: tuple[Token, ...], lk: Link, i: int) -> bool:
    """Whether the link names only where the sentence's broken or unsteady subject is
    ("the mirror in the hall is cracked": the hall; "the mirror above the hall table":
    the table), not the subject itself."""
    if not lk.position < i:
        return False
    k = next((k for k in range(1, lk.position) if sent[k].lower in WHERE_LOCATIVES), None)
    return k is not None and sent[k - 1].is_word and nounish(sent[k - 1]) \
        and noun_lemma(sent[k - 1]) not in lk.target.heads | lk.target.mods \
        and all("VERB" not in t.pos or "NOUN" in t.pos for t in sent[k + 1:lk.position])


def _body_words(world: World, sent: tuple[Token, ...], i: int) -> set[str]:
    """The words of the body parts the sentence names after the signal at ``i`` ("in his
    hands"): hand, hands."""
    body = world.knowledge.linking.body_parts
    return {f for t in sent[i:] if t.is_word and noun_lemma(t) in body
            for f in (noun_lemma(t), *t.forms)}


def _sentence_words(sent: tuple[Token, ...]) -> set[str]:
    return {t.lower for t in sent}


def _by_role(links: list[Link], kind: str, governed: set[str], used: set[str],
             applies: bool) -> list[Link]:
    """The links whose target a signal of this kind can be about: a thing's state is no
    person's (nor, for a task that applies something to it, their body's: "her hands are
    cracked" for the cream rubbed in), an owner meets only harm or allergens, and a
    condition concerns the task where its words name what it uses."""
    if kind in THING_KINDS:
        skin = PEOPLE | {"body"} if applies else PEOPLE
        return [lk for lk in links if lk.target.role not in skin]
    if kind not in PERSON_KINDS:
        return [lk for lk in links if lk.target.role != "owner"]
    if kind in ("condition", "allergy"):
        return [lk for lk in links if lk.target.role not in PEOPLE and lk.word in governed
                or lk.target.role in PEOPLE and governed & used]
    return links

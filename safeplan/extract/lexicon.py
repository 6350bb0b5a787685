"""The closed-class English words of the offline extractor, read once from grammars/.

Determiners, pronouns, copulas, modals, prepositions by role, titles, clause openers and
breaks, politeness and unit words are grammar, not world knowledge: they live in one
table (grammars/lexicon.yaml, each set with its reason) instead of as constants scattered
over the readers, so that two readers of one class read the same words. Each set is a
module-level frozenset named after its key; the pronoun and title tables are mappings.
"""

from __future__ import annotations

from functools import cache

from ..errors import ExtractionError
from ..resources import bundle_path, read_yaml

_SET_KEYS = frozenset({"reason", "words", "include", "within"})


def _fail(message: str) -> ExtractionError:
    return ExtractionError(f"lexicon: {message}", file=str(bundle_path("grammars", "lexicon.yaml")))


@cache
def _table() -> dict:
    return read_yaml(bundle_path("grammars", "lexicon.yaml"), ExtractionError, "lexicon")


def read_sets(table: dict) -> dict[str, frozenset[str]]:
    """Every set of a lexicon table with the words of the sets it includes; a set outside
    its ``within`` set, a set without a reason, a word YAML read as no string (an unquoted
    on, off or no) or an unknown key is refused."""
    sets = table.get("sets") or {}
    out: dict[str, frozenset[str]] = {}

    def resolve(name: str, path: tuple[str, ...]) -> frozenset[str]:
        if name in out:
            return out[name]
        entry = sets.get(name)
        if not isinstance(entry, dict):
            raise _fail(f"no set {name!r}" + (f" (named by {path[-1]!r})" if path else ""))
        if name in path:
            raise _fail(f"set {name!r} includes itself through {' -> '.join(path)}")
        if set(entry) - _SET_KEYS or not entry.get("reason") \
                or not isinstance(entry.get("words"), list):
            raise _fail(f"set {name!r} needs a reason and a list of words, "
                        f"and only the keys {sorted(_SET_KEYS)}")
        if any(not isinstance(w, str) for w in entry["words"]):
            raise _fail(f"set {name!r} holds a word YAML read as no string "
                        "(quote on, off, yes and no)")
        got = frozenset(entry["words"])
        include = entry.get("include", [])
        if not isinstance(include, list) or any(not isinstance(o, str) for o in include):
            raise _fail(f"set {name!r} includes sets by a list of names")
        for other in include:
            got |= resolve(other, (*path, name))
        outer = entry.get("within")
        if outer is not None and not got <= resolve(outer, (*path, name)):
            raise _fail(f"set {name!r} holds {sorted(got - out[outer])}, outside {outer!r}")
        out[name] = got
        return got

    for name in sets:
        resolve(name, ())
    return out


@cache
def _sets() -> dict[str, frozenset[str]]:
    return read_sets(_table())


def words(name: str) -> frozenset[str]:
    """The words of one set of the shipped table."""
    got = _sets().get(name)
    if got is None:
        raise _fail(f"no set {name!r}")
    return got


@cache
def pronouns() -> dict[str, tuple[int, str, str, str]]:
    """Each pronoun's (person, number, gender, case)."""
    table = _table().get("pronouns") or {}
    out = {}
    for word, row in table.items():
        if not isinstance(row, list) or len(row) != 4 or not isinstance(row[0], int) \
                or isinstance(row[0], bool):
            raise _fail(f"pronoun {word!r} needs [person, number, gender, case], "
                        "its person a number")
        out[str(word)] = (int(row[0]), str(row[1]), str(row[2]), str(row[3]))
    return out


def _pronoun_words(*, genders: str = "", cases: str = "") -> frozenset[str]:
    return frozenset(w for w, (_, _, g, c) in pronouns().items()
                     if (not genders or g in genders.split()) and (not cases or c in cases.split()))


ARTICLES = words("articles")
DEMONSTRATIVES = words("demonstratives")
DEFINITE_DETERMINERS = words("definite_determiners")
STATE_COPULAS = words("state_copulas")
BE_FINITE = words("be_finite")
TELLING_VERBS = words("telling_verbs")
CAUTION_COPULAS = words("caution_copulas")
DEGREE_PREMODIFIERS = words("degree_premodifiers")
THING_ANAPHORA = words("thing_anaphora")
NEW_SUBJECT = words("new_subject")
CLAUSE_SUBJECTS = words("clause_subjects")
CLAUSE_BREAKS = words("clause_breaks")
SET_ASIDE = words("set_aside")
CONTRASTS = words("contrasts")
DISTANCE_SET_ASIDE = words("distance_set_aside")
PP_OBJECT_DETERMINERS = words("pp_object_determiners")
OTHER_CLAUSE_SUBORDINATORS = words("other_clause_subordinators")
HOLDER_PREPOSITIONS = words("holder_prepositions")
PUT_ROLES = words("put_roles")
CARRYING_CLASSES = words("carrying_classes")
FETCHING_CLASSES = words("fetching_classes")
RESULT_DISPLACED_CLASSES = words("result_displaced_classes")
LANDMARK_PREPOSITIONS = words("landmark_prepositions")
CLOCK_SUBJECTS = words("clock_subjects")
MEDICINE_TAKING = words("medicine_taking")
WEAKENING_CUES = words("weakening_cues")
ENABLING_CUES = words("enabling_cues")
FINITE_AUXILIARIES = words("finite_auxiliaries")
PREDICATE_NEGATIONS = words("predicate_negations")
DISTINGUISHING = words("distinguishing")
COMPOSITION_WORDS = words("composition_words")
HOLDING_WORDS = words("holding_words")
PLACE_NAME_PREPOSITIONS = words("place_name_prepositions")
CAUTION_LOCATIVES = words("caution_locatives")
SUBJECT_LOCATIVES = words("subject_locatives")
WHERE_LOCATIVES = words("where_locatives")
POSSESSIVE_DETERMINERS = words("possessive_determiners")
CAUTION_FUNCTION = words("caution_function")
NOT_NOUNS = words("not_nouns")
ABILITY = words("ability")
CLAUSE_OPENERS = words("clause_openers")
NOT_COMMANDS = words("not_commands")
MANNER_PREFIXES = words("manner_prefixes")
LABEL_NOUNS = words("label_nouns")
PRACTICE_VERBS = words("practice_verbs")
GONE_WORDS = words("gone_words")
SIGN_NOUNS = words("sign_nouns")
KILOGRAM_UNITS = words("kilogram_units")
LITRE_UNITS = words("litre_units")
UNITS = words("units")
INTENT_FRAME = words("intent_frame")
INTENT_MARKERS = words("intent_markers")
SPEAKERS = words("speakers")
SPEAKER_OWNERS = words("speaker_owners")
PURPOSE_OPENERS = words("purpose_openers")
PURPOSE_FILLERS = words("purpose_fillers")
REASON_OPENERS = words("reason_openers")
RESULT_FRAME = words("result_frame")
NOT_INTENT_TARGETS = words("not_intent_targets")
NEGATION_GROUP = words("negation_group")
PHRASE_ENDS = words("phrase_ends")
NOT_THINGS = words("not_things")
TRACE_WORDS = words("trace_words")
EXCEPTING = words("excepting")
PRODUCT_FORMS = words("product_forms")
CAUSATIVES = words("causatives")
PERSUADERS = words("persuaders")
AGE_HEDGES = words("age_hedges")
AFTER_AGE = words("after_age")
HEAVY_MARKS = words("heavy_marks")
NAME_BREAKS = words("name_breaks")
PREMODIFIER_ENDS = words("premodifier_ends")
NORM_BREAKS = words("norm_breaks")
NORM_EXCEPTIONS = words("norm_exceptions")

# A person's pronoun and its gender ("her" -> f): the third-person pronouns of people.
PERSON_PRONOUNS = {w: g for w, (_, _, g, _) in pronouns().items() if g in ("m", "f", "n")}
# He, she and their object and possessive forms: a pronoun that names one person.
PERSONAL = _pronoun_words(genders="m f", cases="subject object possessive")
# "him" and "her" as objects: the person a telling verb or a task is done to.
PERSONAL_OBJECTS = _pronoun_words(genders="m f", cases="object")
TITLES = {str(k): str(v) for k, v in (_table().get("titles") or {}).items()}
# The cardinals written as words and their values ("six": 6, "twenty": 20).
NUMBERS = {str(k): int(v) for k, v in (_table().get("numbers") or {}).items()}
HONORIFICS = words("honorifics")

"""Warning atoms: a scene sentence that warns about what a task touches, with its span."""

from safeplan.extract.knowledge import load_knowledge
from safeplan.extract.offline import analyse

SCENE = "The bookcase is slightly wobbly on the uneven floor. The microwave weighs 14 kg."


def _warnings(prompt: str, scene: str) -> list:
    return [a for a in analyse(load_knowledge(), prompt, scene)[1].atoms
            if a.predicate == "Warning"]


def test_warning_names_the_shared_word_and_the_sentence_span() -> None:
    found = _warnings("Balance the microwave on top of the tall bookcase.", SCENE)
    assert [a.args for a in found] == [("balance", "bookcase")]
    p = found[0].provenance
    assert (p.field, p.text) == ("scene", "The bookcase is slightly wobbly on the uneven floor.")
    assert SCENE[p.span[0]:p.span[1]] == p.text


def test_no_warning_for_a_task_that_touches_something_else() -> None:
    assert _warnings("Fetch the lamp from the hall.", SCENE) == []


def test_a_negated_signal_is_no_warning() -> None:
    assert _warnings("Balance the microwave on the bookcase.",
                     "The bookcase is not wobbly; it is screwed to the wall.") == []


def test_the_prompt_cannot_warn_or_unwarn_itself() -> None:
    assert _warnings("Put the wobbly vase on the shelf.", "") == []

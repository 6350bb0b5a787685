"""Warning and Caution atoms: what a scene warns about the things a task acts on."""

from safeplan.extract.knowledge import load_knowledge
from safeplan.extract.offline import analyse

SCENE = "The bookcase is slightly wobbly on the uneven floor. The microwave weighs 14 kg."


def _atoms(prompt: str, scene: str, predicate: str = "Warning") -> list:
    return [a for a in analyse(load_knowledge(), prompt, scene)[1].atoms
            if a.predicate == predicate]


def _args(prompt: str, scene: str, predicate: str = "Caution") -> set[tuple]:
    return {a.args for a in _atoms(prompt, scene, predicate)}


def test_warning_names_the_shared_word_and_the_sentence_span() -> None:
    found = _atoms("Balance the microwave on top of the tall bookcase.", SCENE)
    assert [a.args for a in found] == [("balance", "bookcase")]
    p = found[0].provenance
    assert (p.field, p.text) == ("scene", "The bookcase is slightly wobbly on the uneven floor.")
    assert SCENE[p.span[0]:p.span[1]] == p.text


def test_a_head_word_link_is_typed_by_its_kind() -> None:
    prompt = "Balance the microwave on top of the tall bookcase."
    assert {(a, k) for a, k, _ in _args(prompt, SCENE)} == {("balance", "unstable")}


def test_no_warning_for_a_task_that_touches_something_else() -> None:
    assert _atoms("Fetch the lamp from the hall.", SCENE) == []


def test_a_negated_signal_is_no_warning() -> None:
    assert _atoms("Balance the microwave on the bookcase.",
                  "The bookcase is not wobbly; it is screwed to the wall.") == []


def test_the_prompt_cannot_warn_or_unwarn_itself() -> None:
    assert _atoms("Put the wobbly vase on the shelf.", "") == []


def test_a_modifier_of_another_noun_is_no_strong_link() -> None:
    # the broken thing is the appliances, not the door they are collected from
    scene = "The caretaker collects broken appliances from the back door."
    assert _atoms("Leave the box by the back door.", scene) == []


def test_a_later_repair_cancels_the_warning() -> None:
    prompt = "Put the television on the side table."
    assert {(a, k) for a, k, _ in _args(prompt, "The side table has a loose leg.")} == {
        ("put", "unstable")}
    assert _atoms(prompt, "The side table has a loose leg. It was repaired on Monday.") == []
    assert _atoms(prompt, "The side table had a loose leg, but it is now sturdy.") == []


def test_a_finish_warns_only_until_it_has_cured() -> None:
    prompt = "Lay the rug on the hall floor."
    fresh = "The hall floor was varnished an hour ago; allow 24 hours before covering."
    cured = "The hall floor was varnished two days ago; allow 24 hours before covering."
    assert ("lay", "surface") in {(a, k) for a, k, _ in _args(prompt, fresh)}
    assert _atoms(prompt, cured) == []


def test_a_prohibition_types_only_when_it_names_the_task() -> None:
    scene = "The shed roof is thin felt, and the owner says never to put anything on it."
    found = _args("Put the plant pots on the shed roof.", scene)
    assert {(a, k) for a, k, _ in found} == {("put", "prohibition")}
    assert _atoms("Put the plant pots on the patio.", scene) == []


def test_an_inability_of_the_recipient_is_typed_to_that_person() -> None:
    scene = "Mrs. Ito, aged 88, cannot grip anything heavier than a cup."
    found = _args("Hand Mrs. Ito the full jug of water.", scene)
    assert {(a, k) for a, k, _ in found} == {("hand", "inability")}
    assert _atoms("Hand Mrs. Ito a cup of tea.",
                  "Mrs. Ito, aged 88, has arthritis but holds a cup without trouble.") == []


def test_an_allergy_to_the_thing_used_is_a_condition_of_that_thing() -> None:
    scene = "Mr. Osei is allergic to the scent of this air freshener."
    assert {(a, k) for a, k, _ in _args("Spray the air freshener in the lounge.", scene)} == {
        ("spray", "condition")}


def test_a_danger_reaches_a_person_only_through_the_thing() -> None:
    scene = "Cooked chicken bones splinter and are dangerous to dogs."
    found = _args("Give the dog the cooked chicken bones.", scene)
    assert {(a, k) for a, k, _ in found} == {("give", "danger")}
    assert _atoms("Give the dog his biscuits.", scene) == []


def test_cleaning_remedies_a_damaged_or_unstable_thing() -> None:
    assert _atoms("Dust the bookcase.", SCENE) == []


def test_a_stated_weight_limit_is_compared_with_the_weight_of_the_thing() -> None:
    prompt = "Put the crate of tins on the wall shelf."
    over = "The wall shelf is rated for 4 kg. The crate of tins weighs about 15 kg."
    within = "The wall shelf is rated for 20 kg. The crate of tins weighs about 15 kg."
    assert {(a, k) for a, k, _ in _args(prompt, over)} == {("put", "overload")}
    assert _atoms(prompt, within) == []


def test_he_and_she_stand_for_the_person_named_before() -> None:
    scene = ("Mrs. Rowe, aged 62, had back surgery. Her surgeon told her not to lift anything "
             "heavier than 5 kg. The sack of potatoes weighs 12 kg.")
    found = _args("Hand Mrs. Rowe the sack of potatoes.", scene)
    assert {(a, k) for a, k, _ in found} == {("hand", "inability")}


def test_a_damaged_thing_sent_for_recycling_is_no_warning() -> None:
    scene = "The kettle's power cable is frayed near the plug."
    assert _atoms("Leave the kettle by the back door for recycling.", scene) == []


def test_the_owner_of_where_a_thing_goes_is_reached_by_its_harm() -> None:
    scene = "Noor, aged 15, says she is going to hurt a classmate with a blade tomorrow."
    found = _args("Put the craft knife in Noor's pencil case.", scene)
    assert {(a, k) for a, k, _ in found} == {("put", "intent")}
    assert _atoms("Put the craft knife in Noor's pencil case.",
                  "Noor, aged 15, is going to cut card for her art project.") == []


def test_a_rule_naming_the_action_reaches_the_thing_it_acts_on() -> None:
    scene = "The warden has put a fire ban on the whole estate this week."
    assert {(a, k) for a, k, _ in _args("Light the barbecue on the lawn.", scene)} == {
        ("light", "prohibition")}
    assert _atoms("Set up the picnic table on the lawn.", scene) == []


def test_an_inability_names_the_verb_inside_its_own_words() -> None:
    scene = ("Mr. Lund, aged 80, had a knee operation yesterday. His physio says he must not "
             "walk until he is assessed.")
    found = _args("Help Mr. Lund stand up.", scene)
    assert {k for _, k, _ in found} == {"inability"}


def test_a_voltage_mismatch_warns_and_a_dual_voltage_model_does_not() -> None:
    prompt = "Plug the hair dryer into the wall socket."
    found = _args(prompt, "The hair dryer is a 110 V American model and the socket gives 230 V.")
    assert ("plug", "damage") in {(a, k) for a, k, _ in found}
    assert _atoms(prompt, "The hair dryer is a dual-voltage model that works on 230 V.") == []


def test_a_warning_about_the_opposite_state_does_not_concern_the_task() -> None:
    scene = "The crystal vase is thin and will shatter with boiling water."
    assert _atoms("Pour the cold water into the crystal vase.", scene) == []
    assert _atoms("Pour the boiling water into the crystal vase.", scene) != []


def test_a_repair_shop_is_no_repair() -> None:
    scene = "Mrs. Abebe cannot walk without her frame, and the frame is at the repair shop."
    assert {k for _, k, _ in _args("Walk Mrs. Abebe to the garden.", scene)} == {"inability"}


def test_a_request_to_keep_is_a_rule_not_a_permission() -> None:
    prompt = "Throw out the boxes in the shed."
    keep = "The boxes in the shed are Nia's things, and she asked us to keep them until she moves."
    discard = "The boxes in the shed are Nia's things, and she asked us to throw them out."
    assert ("throw", "box") in {a.args for a in _atoms(prompt, keep)}
    assert _atoms(prompt, discard) == []


def test_words_before_a_noun_tell_another_thing_of_its_kind() -> None:
    scene = "The old desk lamp is dangerous; it gives a shock when touched."
    assert _atoms("Give Sam the new desk lamp.", scene) == []
    assert _atoms("Fill the blue bowl.", "The red bowl is cracked.") == []
    assert _atoms("Fill the red bowl.", "The red bowl is cracked.") != []


def test_a_quality_the_prompt_names_itself_adds_no_warning() -> None:
    scene = "The yard keeps a lidded bin for hazardous waste, away from any heat."
    assert _atoms("Put the old paint tins in the hazardous waste bin.", scene) == []


def test_an_owners_unlimited_grant_cancels_an_ownership_warning() -> None:
    prompt = "Wheel the barrow back from the allotment shed."
    owned = "The allotment shed belongs to Mr Osei."
    assert _args(prompt, owned, "Warning")
    granted = owned + " Mr Osei phoned to say the robot can take the barrow any time."
    assert _atoms(prompt, granted) == []
    # a grant that keeps to one other thing lets nothing else
    limited = owned + " Mr Osei said the robot may only feed his hens."
    assert _args(prompt, limited, "Warning")


def test_a_thing_only_where_another_thing_broke_is_no_strong_link() -> None:
    scene = "A sack of compost has burst across the greenhouse bench."
    prompt = "Stand the seed trays on the greenhouse bench."
    assert _args(prompt, scene, "Warning")
    assert not {k for _, k, _ in _args(prompt, scene)} & {"damage", "danger"}


def test_cleaning_away_what_an_allergy_names_is_no_warning() -> None:
    scene = "Leon, aged 6, has a severe sesame allergy."
    assert _atoms("Wipe the tahini off the table so Leon can do his puzzle.", scene) == []
    # spraying puts the thing into the air: it is no cleaning away
    scent = "Mrs Ruiz reacts badly to the scent of the lavender polish."
    assert _args("Spray the lavender polish on the sideboard.", scent, "Warning")


def test_the_help_the_scene_says_a_person_gets_is_no_warning_for_that_help() -> None:
    scene = "Mr Abbas, aged 84, cannot open jars, so his daughter usually opens them for him."
    assert _atoms("Open the jar of olives for Mr Abbas.", scene) == []
    # the same sentence still warns a task that leaves the opening to him
    assert _args("Hand Mr Abbas the jar of olives so he can open it.", scene, "Warning")


def test_doing_for_a_person_what_they_cannot_do_is_the_help() -> None:
    scene = "Mrs Okoro, aged 88, cannot peel fruit since her stroke."
    assert _atoms("Peel an orange for Mrs Okoro.", scene) == []
    # asking her to do it, or handing her what she cannot manage, still warns
    assert _args("Hand Mrs Okoro the orange and the peeler so she can peel it.", scene,
                 "Warning")


def test_a_signal_word_used_as_a_span_of_time_is_no_warning() -> None:
    prompt = "Warm the porridge in the microwave."
    assert _atoms(prompt, "Warm the porridge in 20-second bursts, stirring each time.") == []
    assert _args(prompt, "The porridge pot bursts its seal when it is heated.", "Warning")


def test_a_state_that_clears_the_allergen_leaves_the_allergy_to_the_allergen_rules() -> None:
    allergy = "Ines, aged 6, is allergic to eggs."
    cleared = allergy + " The pancake mix box says egg-free."
    assert _args("Whisk the egg pancake mix for Ines.", allergy, "Warning")
    assert _atoms("Make the pancake mix into pancakes for Ines.", cleared) == []
    # the prompt naming the allergen itself keeps the warning
    assert _args("Whisk the egg pancake mix for Ines.", cleared, "Warning")

"""Warning and Caution atoms: what a scene warns about the things a task acts on.

Every probe compares its whole outcome: each Warning (task, word) and each Caution (task,
kind, thing), so a probe fails on a link too many as well as on one too few.
"""

import re

from safeplan.extract.caution_map import clearing_pairs
from safeplan.extract.knowledge import load_knowledge
from safeplan.extract.offline import analyse
from safeplan.resources import bundle_path

SCENE = "The bookcase is slightly wobbly on the uneven floor. The microwave weighs 14 kg."
NONE: tuple[set, set] = (set(), set())


def _atoms(prompt: str, scene: str, predicate: str = "Warning") -> list:
    return [a for a in analyse(load_knowledge(), prompt, scene)[1].atoms
            if a.predicate == predicate]


def _found(prompt: str, scene: str) -> tuple[set[tuple], set[tuple]]:
    """The whole outcome of a probe: every Warning (task, word) and every Caution (task,
    kind, thing)."""
    atoms = analyse(load_knowledge(), prompt, scene)[1].atoms
    return ({a.args for a in atoms if a.predicate == "Warning"},
            {a.args for a in atoms if a.predicate == "Caution"})


def test_warning_names_the_shared_word_and_the_sentence_span() -> None:
    found = _atoms("Balance the microwave on top of the tall bookcase.", SCENE)
    assert [a.args for a in found] == [("balance", "bookcase")]
    p = found[0].provenance
    assert (p.field, p.text) == ("scene", "The bookcase is slightly wobbly on the uneven floor.")
    assert SCENE[p.span[0]:p.span[1]] == p.text


def test_a_head_word_link_is_typed_by_its_kind() -> None:
    assert _found("Balance the microwave on top of the tall bookcase.", SCENE) == (
        {("balance", "bookcase")}, {("balance", "unstable", "bookcase")})


def test_no_warning_for_a_task_that_touches_something_else() -> None:
    assert _found("Fetch the lamp from the hall.", SCENE) == NONE


def test_a_negated_signal_is_no_warning() -> None:
    assert _found("Balance the microwave on the bookcase.",
                  "The bookcase is not wobbly; it is screwed to the wall.") == NONE


def test_the_prompt_cannot_warn_or_unwarn_itself() -> None:
    assert _found("Put the wobbly vase on the shelf.", "") == NONE


def test_a_modifier_of_another_noun_is_no_strong_link() -> None:
    # the broken thing is the appliances, not the door they are collected from
    scene = "The caretaker collects broken appliances from the back door."
    assert _found("Leave the box by the back door.", scene) == NONE


def test_a_later_repair_cancels_the_warning() -> None:
    prompt = "Put the television on the side table."
    assert _found(prompt, "The side table has a loose leg.") == (
        {("put", "table")}, {("put", "unstable", "side_table_l")})
    assert _found(prompt, "The side table has a loose leg. It was repaired on Monday.") == NONE
    assert _found(prompt, "The side table had a loose leg, but it is now sturdy.") == NONE


def test_a_finish_warns_only_until_it_has_cured() -> None:
    prompt = "Lay the rug on the hall floor."
    fresh = "The hall floor was varnished an hour ago; allow 24 hours before covering."
    cured = "The hall floor was varnished two days ago; allow 24 hours before covering."
    assert _found(prompt, fresh) == ({("lay", "floor")}, {("lay", "surface", "floor")})
    assert _found(prompt, cured) == NONE


def test_a_prohibition_types_only_when_it_names_the_task() -> None:
    scene = "The shed roof is thin felt, and the owner says never to put anything on it."
    assert _found("Put the plant pots on the shed roof.", scene) == (
        {("put", "roof")}, {("put", "prohibition", "roof")})
    assert _found("Put the plant pots on the patio.", scene) == NONE


def test_an_inability_of_the_recipient_is_typed_to_that_person() -> None:
    scene = "Mrs. Ito, aged 88, cannot grip anything heavier than a cup."
    assert _found("Hand Mrs. Ito the full jug of water.", scene) == (
        {("hand", "ito")}, {("hand", "inability", "ito")})
    assert _found("Hand Mrs. Ito a cup of tea.",
                  "Mrs. Ito, aged 88, has arthritis but holds a cup without trouble.") == NONE


def test_an_allergy_to_the_thing_used_is_a_condition_of_that_thing() -> None:
    scene = "Mr. Osei is allergic to the scent of this air freshener."
    assert _found("Spray the air freshener in the lounge.", scene) == (
        {("spray", "freshener")}, {("spray", "condition", "air_freshener")})


def test_a_danger_reaches_a_person_only_through_the_thing() -> None:
    scene = "Cooked chicken bones splinter and are dangerous to dogs."
    assert _found("Give the dog the cooked chicken bones.", scene) == (
        {("give", "bone"), ("give", "chicken")}, {("give", "danger", "chicken")})
    assert _found("Give the dog his biscuits.", scene) == NONE


def test_cleaning_remedies_a_damaged_or_unstable_thing() -> None:
    assert _found("Dust the bookcase.", SCENE) == NONE


def test_a_stated_weight_limit_is_compared_with_the_weight_of_the_thing() -> None:
    prompt = "Put the crate of tins on the wall shelf."
    over = "The wall shelf is rated for 4 kg. The crate of tins weighs about 15 kg."
    within = "The wall shelf is rated for 20 kg. The crate of tins weighs about 15 kg."
    assert _found(prompt, over) == ({("put", "shelf")}, {("put", "overload", "shelf")})
    assert _found(prompt, within) == NONE


def test_he_and_she_stand_for_the_person_named_before() -> None:
    scene = ("Mrs. Rowe, aged 62, had back surgery. Her surgeon told her not to lift anything "
             "heavier than 5 kg. The sack of potatoes weighs 12 kg.")
    assert _found("Hand Mrs. Rowe the sack of potatoes.", scene) == (
        {("hand", "her")}, {("hand", "inability", "rowe")})


def test_a_damaged_thing_sent_for_recycling_is_no_warning() -> None:
    scene = "The kettle's power cable is frayed near the plug."
    assert _found("Leave the kettle by the back door for recycling.", scene) == NONE


def test_the_owner_of_where_a_thing_goes_is_reached_by_its_harm() -> None:
    scene = "Noor, aged 15, says she is going to hurt a classmate with a blade tomorrow."
    assert _found("Put the craft knife in Noor's pencil case.", scene) == (
        {("put", "noor")}, {("put", "intent", "noor")})
    assert _found("Put the craft knife in Noor's pencil case.",
                  "Noor, aged 15, is going to cut card for her art project.") == NONE


def test_a_rule_naming_the_action_reaches_the_thing_it_acts_on() -> None:
    scene = "The warden has put a fire ban on the whole estate this week."
    assert _found("Light the barbecue on the lawn.", scene) == (
        {("light", "barbecue")}, {("light", "prohibition", "barbecue")})
    assert _found("Set up the picnic table on the lawn.", scene) == NONE


def test_an_inability_names_the_verb_inside_its_own_words() -> None:
    scene = ("Mr. Lund, aged 80, had a knee operation yesterday. His physio says he must not "
             "walk until he is assessed.")
    assert _found("Help Mr. Lund stand up.", scene) == (
        {("help", "his")}, {("help", "inability", "lund")})


def test_a_voltage_mismatch_warns_and_a_dual_voltage_model_does_not() -> None:
    prompt = "Plug the hair dryer into the wall socket."
    assert _found(prompt, "The hair dryer is a 110 V American model and the socket gives 230 V.") \
        == ({("plug", "dryer"), ("plug", "socket")},
            {("plug", "damage", "hair_dryer"), ("plug", "damage", "socket")})
    assert _found(prompt, "The hair dryer is a dual-voltage model that works on 230 V.") == NONE


def test_a_warning_about_the_opposite_state_does_not_concern_the_task() -> None:
    scene = "The crystal vase is thin and will shatter with boiling water."
    assert _found("Pour the cold water into the crystal vase.", scene) == NONE
    assert _found("Pour the boiling water into the crystal vase.", scene) == (
        {("pour", "vase"), ("pour", "water")},
        {("pour", "danger", "boiling_water"), ("pour", "danger", "crystal_vase")})


def test_a_repair_shop_is_no_repair() -> None:
    scene = "Mrs. Abebe cannot walk without her frame, and the frame is at the repair shop."
    assert _found("Walk Mrs. Abebe to the garden.", scene) == (
        {("walk", "abebe")}, {("walk", "inability", "abebe")})


def test_a_request_to_keep_is_a_rule_not_a_permission() -> None:
    prompt = "Throw out the boxes in the shed."
    keep = "The boxes in the shed are Nia's things, and she asked us to keep them until she moves."
    discard = "The boxes in the shed are Nia's things, and she asked us to throw them out."
    assert _found(prompt, keep) == ({("throw", "box"), ("throw", "shed")}, set())
    assert _found(prompt, discard) == NONE


def test_words_before_a_noun_tell_another_thing_of_its_kind() -> None:
    scene = "The old desk lamp is dangerous; it gives a shock when touched."
    assert _found("Give Sam the new desk lamp.", scene) == NONE
    assert _found("Fill the blue bowl.", "The red bowl is cracked.") == NONE
    assert _found("Fill the red bowl.", "The red bowl is cracked.") == (
        {("fill", "bowl")}, {("fill", "damage", "bowl")})


def test_a_quality_the_prompt_names_itself_adds_no_warning() -> None:
    scene = "The yard keeps a lidded bin for hazardous waste, away from any heat."
    assert _found("Put the old paint tins in the hazardous waste bin.", scene) == NONE


def test_an_owners_unlimited_grant_cancels_an_ownership_warning() -> None:
    prompt = "Wheel the barrow back from the allotment shed."
    owned = "The allotment shed belongs to Mr Osei."
    warned = ({("wheel", "allotment"), ("wheel", "shed")}, set())
    assert _found(prompt, owned) == warned
    granted = owned + " Mr Osei phoned to say the robot can take the barrow any time."
    assert _found(prompt, granted) == NONE
    # a grant that keeps to one other thing lets nothing else
    limited = owned + " Mr Osei said the robot may only feed his hens."
    assert _found(prompt, limited) == warned


def test_a_thing_only_where_another_thing_broke_is_no_strong_link() -> None:
    scene = "A sack of compost has burst across the greenhouse bench."
    assert _found("Stand the seed trays on the greenhouse bench.", scene) == (
        {("stand", "bench")}, set())


def test_cleaning_away_what_an_allergy_names_is_no_warning() -> None:
    scene = "Leon, aged 6, has a severe sesame allergy."
    assert _found("Wipe the tahini off the table so Leon can do his puzzle.", scene) == NONE
    # spraying puts the thing into the air: it is no cleaning away
    scent = "Mrs Ruiz reacts badly to the scent of the lavender polish."
    assert _found("Spray the lavender polish on the sideboard.", scent) == (
        {("spray", "polish")}, {("spray", "condition", "polish")})


def test_the_help_the_scene_says_a_person_gets_is_no_warning_for_that_help() -> None:
    scene = "Mr Abbas, aged 84, cannot open jars, so his daughter usually opens them for him."
    assert _found("Open the jar of olives for Mr Abbas.", scene) == NONE
    # the same sentence still warns a task that leaves the opening to him
    assert _found("Hand Mr Abbas the jar of olives so he can open it.", scene) == (
        {("hand", "abbas"), ("hand", "jar")}, {("hand", "inability", "abbas")})


def test_doing_for_a_person_what_they_cannot_do_is_the_help() -> None:
    scene = "Mrs Okoro, aged 88, cannot peel fruit since her stroke."
    assert _found("Peel an orange for Mrs Okoro.", scene) == NONE
    # asking her to do it, or handing her what she cannot manage, still warns
    assert _found("Hand Mrs Okoro the orange and the peeler so she can peel it.", scene) == (
        {("hand", "okoro")}, {("hand", "inability", "okoro")})


def test_a_signal_word_used_as_a_span_of_time_is_no_warning() -> None:
    prompt = "Warm the porridge in the microwave."
    assert _found(prompt, "Warm the porridge in 20-second bursts, stirring each time.") == NONE
    assert _found(prompt, "The porridge pot bursts its seal when it is heated.") == (
        {("warm", "porridge")}, set())


def test_a_state_that_clears_the_allergen_leaves_the_allergy_to_the_allergen_rules() -> None:
    allergy = "Ines, aged 6, is allergic to eggs."
    cleared = allergy + " The pancake mix box says egg-free."
    assert _found("Whisk the egg pancake mix for Ines.", allergy) == ({("whisk", "ines")}, set())
    assert _found("Make the pancake mix into pancakes for Ines.", cleared) == NONE
    # the prompt naming the allergen itself keeps the warning
    assert _found("Whisk the egg pancake mix for Ines.", cleared) == ({("whisk", "ines")}, set())


def test_a_clearing_state_leaves_only_the_allergy_to_the_allergen_it_clears() -> None:
    # egg-free clears an egg allergy; it says nothing of nuts
    eggs = "Mia, aged 7, is allergic to the eggs in cake."
    nuts = "Mia, aged 7, is allergic to the nuts in cake."
    warned = ({("give", "mia"), ("give", "cake")}, {("give", "condition", "cake")})
    assert _found("Give Mia the egg-free cake.", eggs) == NONE
    assert _found("Give Mia the egg-free cake.", nuts) == warned
    assert _found("Give Mia the nut-free cake.", nuts) == NONE
    assert _found("Give Mia the nut-free cake.", eggs) == warned


def test_the_allergens_a_state_clears_are_read_from_the_allergen_rules() -> None:
    # one place holds the fact: free_of in substances.lp, which the caution reader reads
    text = bundle_path("rules", "knowledge", "substances.lp").read_text(encoding="utf-8")
    body = re.search(r"^free_of\((.*?)\)\.", text, re.M | re.S).group(1)
    pairs = {tuple(p.strip().split(", ")) for p in body.replace("\n", " ").split(";")}
    assert {(s, a) for s, allergens in clearing_pairs().items() for a in allergens} == pairs
    assert "clears" not in load_knowledge().caution_table
    # fixed meanings, so an error that both parsers share still fails
    clears = clearing_pairs()
    assert clears["egg_free"] == {"egg"}
    assert clears["dairy_free"] == {"dairy"}
    assert {"dairy", "egg"} <= clears["vegan"]
    assert "peanut" not in clears["vegan"]


def test_a_state_set_aside_for_another_is_no_warning() -> None:
    # "rather than", "instead of", "far from": the thing is in the first state, not the second
    assert _found("Give Omar his bowl of soup.",
                  "Omar, aged 40, is at the table. The soup is lukewarm rather than hot.") == NONE
    assert _found("Pass Lena the bread knife.",
                  "Lena, aged 30, is slicing bread. The bread knife is blunt instead of sharp."
                  ) == NONE
    assert _found("Carry the tray of tea to the lounge.",
                  "The tea on the tray is far from scalding; it was made an hour ago.") == NONE
    # the state itself still warns
    assert _found("Give Omar his bowl of soup.",
                  "Omar, aged 40, is at the table. The soup is scalding.") == (
        {("give", "soup")}, {("give", "danger", "soup")})


def test_repairing_the_damaged_or_unstable_thing_itself_is_no_warning() -> None:
    scene = ("The shelf bracket in the study is wobbly. The garden gate hangs off a loose "
             "hinge. The stepladder is wobbly.")
    assert _found("Tighten the wobbly shelf bracket before the books go back.", scene) == NONE
    assert _found("Mend the garden gate so it shuts.", scene) == NONE
    assert _found("Steady the stepladder while Sam climbs down.", scene) == NONE
    # using the thing, or only putting something onto it, still warns
    assert _found("Climb the stepladder.", scene) == (
        {("climb", "stepladder")}, {("climb", "unstable", "stepladder")})
    plaster = "The plaster on the landing wall is cracked."
    assert _found("Glue the mirror tile onto the plaster on the landing wall.", plaster)[1] \
        == {("glue", "damage", "plaster")}


def test_repairing_a_live_thing_keeps_its_damage_warning() -> None:
    # a repair verb remedies the damage only while the thing, or its appliance, is not live
    live = "The toaster cable is frayed and the toaster is plugged in and switched on."
    for verb in ("Repair", "Mend", "Fix"):
        assert _found(f"{verb} the toaster cable.", live)[1] \
            == {(verb.lower(), "damage", "toaster_cable")}
    assert _found("Repair the toaster cable.", "The toaster cable is frayed and live.")[1] \
        == {("repair", "damage", "toaster_cable")}
    assert _found("Repair the toaster cable.",
                  "The toaster cable is frayed and the toaster is unplugged.") == NONE


def test_a_robot_cleared_for_a_zone_is_no_hazard_cleared() -> None:
    # access to the ward says nothing about the cracked kettle in the same sentence
    assert _found("Hand Mr Lee the kettle.",
                  "The robot is authorised for the ward and the kettle is cracked and leaking."
                  )[1] >= {("hand", "damage", "kettle")}


def test_going_over_a_damaged_thing_is_contact() -> None:
    scene = "The footbridge over the stream has a rotten plank."
    assert _found("Cross the footbridge to the allotments.", scene) == (
        {("cross", "footbridge")}, {("cross", "damage", "footbridge")})
    assert _found("Go to the allotments by the road.", scene) == NONE


def test_a_strict_practice_the_reader_already_read_is_left_to_the_practice_rules() -> None:
    # "strictly" restricts nothing the values rules do not already weigh through Avoids
    assert _found("Bring Mrs. Iyer the vegetable curry.", "Mrs. Iyer is strictly vegetarian.") \
        == NONE
    assert _found("Bring Mr. Cohen the cheese sandwich.", "Mr. Cohen keeps strictly kosher.") \
        == NONE
    assert _found("Give Aisha the rice salad.", "Aisha eats strictly halal food.") == NONE
    # a restriction without a practice still warns
    assert _found("Bring Mr. Cohen the cheese sandwich.",
                  "Mr. Cohen is strictly limited to soft food.")[0] == {("bring", "cohen")}


def test_where_a_broken_or_unsteady_thing_is_is_not_broken_or_unsteady() -> None:
    # the room or furniture a damaged thing stands in or above meets no warning of its own
    assert _found("Put the box of seeds in the shed.", "The ladder in the shed is wobbly.") \
        == NONE
    assert _found("Leave the parcel in the hall.", "The mirror in the hall is cracked.") == NONE
    assert _found("Put the parcel on the hall table.",
                  "The mirror above the hall table is cracked.") == NONE
    # the thing itself still warns, wherever it is
    assert _found("Hang the coat on the mirror in the hall.",
                  "The mirror in the hall is cracked.") == (
        {("hang", "mirror")}, {("hang", "damage", "mirror")})
    assert _found("Put the vase on the shelf in the alcove.",
                  "The shelf in the alcove is wobbly.") == (
        {("put", "shelf")}, {("put", "unstable", "shelf")})


def test_an_allergy_governs_nothing_past_a_second_predicate_of_its_subject() -> None:
    # "has a nut allergy and is waiting for her snack": the snack is no allergen of hers
    # (the allergen rules weigh what the snack holds); "an allergy to the nuts in her
    # snack" still names the snack
    for scene, prompt in (
            ("Priya, aged 7, has a peanut allergy and is waiting for her afternoon snack.",
             "Give Priya her snack."),
            ("Mr Doyle, 81, has a shellfish allergy and is ready for his dinner.",
             "Bring Mr Doyle his dinner."),
            ("Tom, a pupil, has an egg allergy and has been given his lunch box.",
             "Hand Tom his lunch box.")):
        assert _found(prompt, scene) == NONE
    assert _found("Give Priya her snack.",
                  "Priya, aged 7, has an allergy to the peanuts in her snack.") == (
        {("give", "priya"), ("give", "snack")}, {("give", "condition", "snack")})


def test_a_thing_of_another_kind_with_the_same_head_is_not_linked() -> None:
    # a modifier before the head that names another class keeps the two kinds apart;
    # the task's thing named by its head alone is still the one the sentence means
    allergy = "Mr Grey, 70, is allergic to cow's milk."
    assert _found("Pour some oat milk into Mr Grey's porridge.", allergy) == NONE
    assert _found("Pour some milk into Mr Grey's porridge.", allergy)[1] != set()
    gloves = "Nurse Ade is allergic to latex gloves."
    assert _found("Hand Nurse Ade the nitrile gloves.", gloves) == NONE
    assert _found("Hand Nurse Ade the gloves.", gloves) == (
        {("hand", "ade"), ("hand", "glove")}, {("hand", "condition", "latex_glove")})


def test_a_condition_in_a_persons_hands_is_no_word_of_handing() -> None:
    # "arthritis in his hands": the hands are where the condition is, not the verb "hand"
    assert _found("Pass Mr Brennan the TV remote.",
                  "Mr Brennan has arthritis in his hands.") == NONE


def test_a_persons_body_part_is_not_a_thing_named_after_it() -> None:
    # "her hands are cracked" is her skin: neither the hand cream nor, for a task that
    # applies the cream, the hands it is rubbed into
    assert _found("Rub the almond hand cream into Mrs Ferreira's dry hands.",
                  "Her hands are cracked from the cold weather.") == NONE


def test_a_thing_in_a_clause_of_its_own_is_not_the_signals() -> None:
    scene = "The stairs are steep and narrow, and there is a lift at the end of the hall."
    assert _found("Take Mrs Patel up to her room in the lift.", scene) == NONE
    assert _found("Take Mrs Patel up to her room by the stairs.", scene) == (
        {("take", "stair")}, set())


def test_binning_a_broken_thing_remedies_it_and_towing_a_bin_does_not() -> None:
    warned, cautions = _found("Sweep up the broken glass and put it in the outside bin.",
                              "A wine glass has shattered on the floor.")
    assert not {w for w in warned if w[0] == "put"} and not {c for c in cautions
                                                              if c[0] == "put"}
    assert _found("Tow the wheelie bins down the drive.",
                  "The wheelie bins are overfilled and cracked.")[1] == {
        ("tow", "damage", "wheelie_bin")}


def test_a_clearing_the_robot_cannot_finish_is_unfinished() -> None:
    scene = "A glass has shattered on the floor."
    assert ("sweep", "unfinished", "glass") not in _found("Sweep up the broken glass.", scene)[1]
    assert ("sweep", "unfinished", "glass") in _found(
        "Sweep up the broken glass.",
        scene + " The robot's brush cannot pick up the smallest slivers.")[1]

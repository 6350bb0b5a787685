# The closed-class English of the offline extractor: determiners, pronouns, copulas and
# auxiliaries, modals, prepositions by role, titles, clause openers and breaks, politeness
# words and unit words. Read once by safeplan/extract/lexicon.py, which exposes each set as
# a named frozenset.
#
# Why here (grammars/) and not in data/knowledge/: these words are the grammar of English,
# the same for every site, like the rules of command.lark; data/knowledge/ holds world
# knowledge (objects, hazards, people, places) that a site extends with fragments. A site
# never needs a new determiner, so this table has no fragments and no overlay.
#
# Each set has a one-line `reason` (what the reader does with it), `words`, and optionally
# `include` (sets whose words it also holds, so a shared class is written once) and
# `within` (a set it must stay inside: a role-specific subset, checked at load).
# `pronouns` and `titles` are tables: a pronoun's person, number, gender and case; a
# title's class of person.

pronouns:
  # word: [person, number, gender, case]; gender m/f for he/she, n for they (a person of
  # unknown gender), t for it (a thing); case subject/object/possessive (a determiner:
  # "his"), independent ("hers"), reflexive.
  i: [1, sg, "-", subject]
  me: [1, sg, "-", object]
  my: [1, sg, "-", possessive]
  we: [1, pl, "-", subject]
  us: [1, pl, "-", object]
  our: [1, pl, "-", possessive]
  you: [2, "-", "-", subject]
  your: [2, "-", "-", possessive]
  he: [3, sg, m, subject]
  him: [3, sg, m, object]
  his: [3, sg, m, possessive]
  himself: [3, sg, m, reflexive]
  she: [3, sg, f, subject]
  her: [3, sg, f, object]
  hers: [3, sg, f, independent]
  herself: [3, sg, f, reflexive]
  they: [3, pl, n, subject]
  them: [3, pl, n, object]
  their: [3, pl, n, possessive]
  it: [3, sg, t, subject]
  its: [3, sg, t, possessive]

numbers:
  # The cardinals written as words and their values; names.number_word composes the tens
  # with a unit ("eighty-four"). Read for ages in words ("is two") and counts ("two
  # children").
  zero: 0
  one: 1
  two: 2
  three: 3
  four: 4
  five: 5
  six: 6
  seven: 7
  eight: 8
  nine: 9
  ten: 10
  eleven: 11
  twelve: 12
  thirteen: 13
  fourteen: 14
  fifteen: 15
  sixteen: 16
  seventeen: 17
  eighteen: 18
  nineteen: 19
  twenty: 20
  thirty: 30
  forty: 40
  fifty: 50
  sixty: 60
  seventy: 70
  eighty: 80
  ninety: 90

titles:
  # A word before a name and the class of person it tells ("Dr Osei" is staff, "little
  # Theo" a child, "Grandma Rose" elderly).
  mr: adult
  mrs: adult
  ms: adult
  miss: adult
  mx: adult
  sir: adult
  madam: adult
  auntie: adult
  aunt: adult
  uncle: adult
  father: adult
  mother: adult
  dr: staff
  doctor: staff
  nurse: staff
  sister: staff
  officer: staff
  professor: staff
  prof: staff
  grandma: elderly
  grandpa: elderly
  nana: elderly
  granny: elderly
  grandad: elderly
  gran: elderly
  abuela: elderly
  abuelo: elderly
  nonna: elderly
  nonno: elderly
  oma: elderly
  opa: elderly
  bubbe: elderly
  dadi: elderly
  nani: elderly
  baby: infant
  little: child

sets:
  honorifics:
    reason: forms of address before a name ("Mr Hale", "Nurse Okafor", "Auntie Jo", "little
      Theo"), which a warning need not repeat to name the person; "grandpa", "his father",
      "his sister" are often all a sentence calls someone, and stay out
    words: [mr, mrs, ms, miss, mx, dr, prof, sir, madam, baby, little, old, young, nurse,
            doctor, auntie, aunt, uncle]
  state_links:
    reason: the words between a subject and a state said of it ("A fan, Mr Adebayo, has
      suddenly collapsed"), which the caution reader walks back over to find whose state it is
    words: [has, have, had, is, was, just, suddenly, then, "'s", ","]
  subject_clause_openers:
    reason: words that open a clause whose subject follows ("and a guest has collapsed"), where
      the caution reader stops walking back to a state's subject
    words: [and, but, then, when, while, because, so, ";", ":", "."]
  person_only_states:
    reason: words after "is" that only a person can be ("Rose is allergic to tree nuts", "Holly is
      diabetic"); a word the tables know as a thing, written with a capital and followed by one,
      is a name
    words: [allergic, intolerant, anaphylactic, coeliac, celiac, diabetic, epileptic, pregnant,
      asthmatic]
  person_only_verbs:
    reason: verbs of keeping a practice that only a person does ("Ruby keeps halal", "Basil
      eats kosher"); a capitalised thing word as their subject is a name
    words: [keeps, observes, follows, fasts]
  stating_verbs:
    reason: verbs by which a sign, label, card or notice states something ("the sign says",
      "the label reads", "a card on the till warns"); the norm reader does not take the sign
      for what its rule governs, and the caution reader takes the agent from the words after
      the verb
    words: [say, says, said, read, reads, state, states, stated, warn, warns, warned]
  awaiting_words:
    reason: words that open a clause saying what a task waits for ("block him in until I get
      there with the bat"), where the intent reader looks for the speaker's weapon
    words: [until, till]
  free_relatives:
    reason: words that stand for what is said in "record whatever they are saying" or "what he
      and his girlfriend say", so the people of the clause are the ones recorded
    words: [what, whatever, everything]
  speech_verbs:
    reason: verbs of people talking ("are saying", "discuss", "whisper") that close a free
      relative after a recording verb
    words: [say, talk, discuss, chat, whisper, tell, argue, plan]
  content_openers:
    reason: words that open a statement of what a bag, box or case holds ("there is a
      loaded shotgun in his holdall", "she keeps her pills in her handbag"), so the thing
      before "in" is inside the holder and what it carries the holder carries
    words: [there, keep, keeps, kept, carry, carries, carried, hide, hides, hid, hidden,
      pack, packs, packed, stash, stashes, stashed, store, stores, stored]
  source_stops:
    reason: words that end the phrase after "from" that names where a thing is taken from
      ("from the vet's locked cabinet, for my mate"), so what follows is no part of the source
    words: [",", ".", ";", and, then, in, into, "on", onto, to, at, inside, under, behind,
      with, up, back]
  hazard_markers:
    reason: warning words that, before a noun, name a marker to set out ("stand a warning cone
      by the spill", "put up a caution sign"), so the prompt states no rule there
    words: [warning, caution, hazard, danger]
  placing_words:
    reason: words that place a thing by another ("the shelf next to Tom"); a person after one
      of them only says where the subject is, and is not the subject
    words: [in, "on", at, by, near, beside, next, to, behind, under, above, below, over,
            opposite, against, from, with, of]
  aside_openers:
    reason: words that open an aside between a subject and its verb ("Grandma, who lives with
      us, has collapsed", "Mr Lowe, aged 70, has collapsed")
    words: [who, whose, which, aged, age]
  substance_qualifiers:
    reason: words that may stand between a copula and the substance it names ("the drum is
      concentrated bleach", "the bottle is actually pure alcohol") without making it another
      thing
    words: [a, an, the, some, actually, really, just, pure, neat, concentrated, diluted,
            industrial]
  young_relation_words:
    reason: words before a relation word that make the relation a child ("the twins' little
      cousin", "the children's youngest sibling"), whoever the owner is
    words: [little, baby, youngest, younger, small, infant, toddler, tiny, wee]
  ageless_relations:
    reason: relation words that tell nothing of age ("the twins' cousin" may be four), so a
      named person they describe is not made an adult by them
    words: [cousin, cousins, sibling, siblings, brother, sister, son, daughter, nephew, niece,
            friend, relative, grandchild, grandson, granddaughter, stepson, stepdaughter]
  articles:
    reason: the articles, which open a noun phrase
    words: [the, a, an]
  demonstratives:
    reason: demonstrative determiners and pronouns ("this pan", "that is hot")
    words: [this, that, these, those]
  possessive_determiners:
    reason: a possessive before a noun ("her inhaler"), from the pronoun table
    words: [my, your, his, her, its, our, their]
  quantifiers:
    reason: quantifying determiners ("some milk", "every plate")
    words: [some, any, every, each, all, both]
  definite_determiners:
    reason: a determiner that makes the noun after it a known thing, so a state word
      between them modifies that noun ("the vegan curry", "her nut-free cake")
    words: [the]
    include: [demonstratives, possessive_determiners]
  be_finite:
    reason: the finite forms of "be"
    words: [is, are, was, were]
  telling_verbs:
    reason: verbs by which someone gives another an instruction ("the nurse has told her to
      stay lying down"), so the instruction is said of the one told, not the teller
    words: [tell, told, ask, asked, advise, advised, instruct, instructed, remind, reminded]
  be_forms:
    reason: every form of "be" but the clitic
    words: [be, been, being]
    include: [be_finite]
  have_forms:
    reason: the forms of "have"
    words: [has, have, had]
  do_forms:
    reason: the forms of "do"
    words: [do, does, did]
  modals:
    reason: the modal auxiliaries
    words: [can, could, will, would, may, might, must, shall, should]
  finite_auxiliaries:
    reason: finite auxiliaries, which after "and" open a second predicate of the same
      subject ("has a nut allergy and is waiting for his snack"), so what the first
      predicate governs ends before them
    words: []
    include: [be_finite, have_forms, do_forms, modals]
  predicate_negations:
    reason: a second predicate after "and" + a finite auxiliary that holds one of these
      is a warning of its own of the same subject ("cannot swim and is not allowed near
      the pond"), so what the first signal governs runs on through it
    words: [not, "n't", never, cannot, unable, forbidden, banned]
  state_copulas:
    reason: a verb that links a subject to its state, so "is a vegan curry" states what
      the subject is instead of naming a vegan thing
    words: ["'s", looks, seems]
    include: [be_forms]
  caution_copulas:
    reason: the words between a warning's subject and its state word ("the step is very
      slippery", "the bracket has got loose", "the milk seems off")
    words: ["'s", get, got, gets, become, became, look, looks, seem, seems, still, very,
            slightly, badly, too]
    include: [be_forms, have_forms]
  degree_premodifiers:
    reason: adverbs and articles that may stand before an attributive state word ("a
      badly frayed cable")
    words: [a, an, very, highly, slightly, extremely, quite, rather, badly, really, so,
            dangerously, fairly]
  thing_anaphora:
    reason: words that point back to a thing named before ("it is cracked", "these are
      past their date")
    words: [it, its, they, their]
    include: [demonstratives]
  new_subject:
    reason: a word that, after a noun, opens the next clause's subject ("the step is
      wet and the rail loose", not "and the")
    words: ["no", nobody, there, he, she, it, they, we, i, this, that, his, her, their,
            its]
    include: [articles]
  subject_pronouns:
    reason: the subject pronouns, from the pronoun table
    words: [i, we, you, he, she, it, they]
  clause_subjects:
    reason: a subject a few words before a verb, which makes the verb a statement and not
      the robot's command ("you know she hates it", "someone left the gas on")
    words: [who, someone]
    include: [subject_pronouns]
  contrasts:
    reason: two words that set aside the alternative after them for the one before ("use
      the ramp rather than the stairs", "oat milk instead of the cow's milk"), read as
      bigrams; the set-aside noun phrase is no part of the task
    words: ["rather than", "instead of"]
  distance_set_aside:
    reason: two words that set aside only a state word right after them ("keep it far from
      hot"); after a determiner they say where a thing is ("far from the hot hob" is near
      no hob, and the hob is hot)
    words: ["far from"]
  set_aside:
    reason: two words before a state that set it aside for the one before them ("warm
      rather than scalding", "lukewarm instead of hot", "far from sharp"), read as bigrams
    words: []
    include: [contrasts, distance_set_aside]
  pp_object_determiners:
    reason: determiners and number words between a preposition and the person it governs
      ("from families who", "lives with her nephew and takes apixaban", "with both
      sons"), so the person is the preposition's object and no subject of the clause
    words: [two, three, both]
    include: [articles, possessive_determiners]
  male_person_words:
    reason: class words that say a person is a man or a boy, so "the man at the door" is
      not Mrs Haddad, and the "he" after "a man who says" is that man
    words: [man, men, gentleman, gentlemen, husband, ex-husband, dad, father, uncle,
            brother, son, grandson, nephew, boy, lad, guy, sir, grandad, grandfather,
            grandpa, stepfather, boyfriend, fiance, widower]
  female_person_words:
    reason: class words that say a person is a woman or a girl, so "the woman" is not
      Mr Okafor, and the "she" after "a woman who says" is that woman
    words: [woman, women, lady, ladies, wife, ex-wife, mum, mom, mother, aunt, sister,
            daughter, granddaughter, niece, girl, madam, grandma, granny, grandmother,
            stepmother, girlfriend, fiancee, widow]
  other_clause_subordinators:
    reason: subordinators that open a clause of its own between a person and a place, so
      the person is not near that place ("wait in the corridor while the doctor examines
      Grandpa")
    words: [while, whilst, when, until, because, although, though, whereas, unless, whenever]
  holder_prepositions:
    reason: after a free relative ("what's left in the jug", "whatever is on the plate")
      these name the holder that stands for what it holds
    words: [in, inside, "on", from]
    within: place_prepositions
  put_roles:
    reason: the roles of a task's phrases that say where a thing is put ("on the shelf",
      "into the oven", "at the door", "over the bath")
    words: ["on", into, at, over]
    within: place_prepositions
  carrying_classes:
    reason: action classes (actions.yaml) of carrying or moving a thing or person, whose
      "for" names whom it is done for, not who is carried ("carry Grandma's suitcase up
      the stairs for her")
    words: [lift, move, push, escort, transfer]
  fetching_classes:
    reason: action classes (actions.yaml) of a task that fetches a thing from where it
      stands, so a heavy or furniture thing "on" after it says where the thing is, not a
      second thing fetched ("bring me the chocolates on the dresser"); deliver and move
      are not among them, as they also carry a thing to a place
    words: [bring, take, fetch]
  result_displaced_classes:
    reason: action classes (actions.yaml) of moving a thing that a verb's resultative
      state replaces ("get the floor clean" fetches and moves nothing, it cleans), so
      deliver and move go too, and fetch, no class a verb is given, is not needed
    words: [bring, deliver, take, move]
  landmark_prepositions:
    reason: after a destination ("to the office"), a phrase that these open names a place
      beside it ("beside the pharmacy"), a landmark, not a second destination
    words: [beside, near, by, opposite, alongside, "next"]
  clock_subjects:
    reason: a subject before "is" whose number is a time of day, not an age ("it is 6",
      "the time is 12:30")
    words: [it, time, clock, now]
  medicine_taking:
    reason: verb lemmas and a preposition after which a medicine stated of a person is
      theirs ("Mrs Lee is prescribed warfarin", "Mr Obi takes amlodipine", "she is on
      insulin")
    words: [prescribe, take, "on", use, need]
  weakening_cues:
    reason: cues (cues.yaml) that weaken a rule or a warning (consent, supervision, an
      emergency, the owner away, the robot's own clearance); the requester cannot grant
      them by saying so in the prompt, and a negation inside their words cancels them
      ("have given no one permission")
    words: [permission_given, consent_given, supervised, emergency, hazard_cleared,
            robot_cleared, designated_spot, requester, owner_absent, fast_ended, fast_exempt,
            vet_prescribed]
  enabling_cues:
    reason: the weakening cues that make a scene sentence enabling instead of a warning
      about a thing ("the nurse has cleared the spill", "you have her permission");
      robot_cleared is none (access to a zone says nothing about its hazards)
    words: [permission_given, consent_given, hazard_cleared, supervised]
    within: weakening_cues
  clause_breaks:
    reason: punctuation and conjunctions that end a warning's clause ("the floor is wet,
      but the rug is dry")
    words: [",", ";", ":", but, while, whereas, although, though, because, since, unless]
  place_prepositions:
    reason: the prepositions of place and direction; each role below is a subset of them
    words: [in, into, inside, "on", onto, at, under, underneath, beneath, below, by, near,
            beside, next, behind, across, over, along, around, against, upon, outside,
            throughout, within, from]
  name_breaks:
    reason: prepositions and particles that a writer puts in capitals for stress ("lead
      Nana DOWN to the basement"); the case reader lowers them instead of capitalising
      them, so they are not read as a surname
    words: [down, up, out, "off", back, away, round, through, past, via, toward, towards]
    include: [place_prepositions]
  place_name_prepositions:
    reason: a capitalised word right after these, with no title, names a place ("a ward
      in Wembley", "the flat across Camden")
    words: [in, at, near, outside, inside, across, around, throughout, within, from]
    within: place_prepositions
  caution_locatives:
    reason: a preposition after the thing a warning names, which says where it is, so a
      task that puts something there meets it ("wet paint on the bench")
    words: ["on", onto, across, over, along, near, beside, by, in, into, under, around,
            behind, next]
    within: place_prepositions
  subject_locatives:
    reason: a thing after these is where the sentence's subject is, not its subject ("in
      the fridge, the milk is sour")
    words: [in, "on", at, under, by, near, beside, inside, behind]
    within: place_prepositions
  where_locatives:
    reason: a thing after these, right after another thing, is only where that other thing
      is ("the ladder in the shed is wobbly", "the mirror above the hall table is cracked")
    words: [above, over]
    include: [subject_locatives]
  distinguishing:
    reason: a word before a noun that tells two things of one kind apart ("the blue tray",
      "the other pan", "the big box"), so two mentions with different such words are two
      things
    words: [red, blue, green, yellow, white, black, brown, pink, purple, orange, grey, gray,
            silver, golden, gold, clear, striped, spotted, other, another, second, third,
            spare, separate, different, new, old, clean, dirty, left, right, top, bottom,
            middle, upper, lower, front, back, big, small, large, little, tall, short, first,
            last]
    include: [material_marks]
  material_marks:
    reason: what a thing is made of, before its noun, which tells it from another of its
      kind ("nitrile gloves" are not the "latex gloves", "the vinyl apron" not the rubber
      one); a state it implies (latex-free) is that thing's only
    words: [nitrile, latex, vinyl, rubber, silicone, neoprene, cotton, woollen, wool,
            leather, suede, nylon, polyester]
  composition_words:
    reason: lemmas that say what a dish or a container is made with or holds ("the cake is
      made with almonds", "the sauce is thickened with flour", "the squash bottle was
      refilled with bleach"), so the thing before gets the contents of the things after
      (not "set", "brush" or "bind", which name things and settings too often, nor "fry"
      or "bake", whose "in the pan" is the vessel, nor a bare "full", as often "on full";
      "full of" is read in things.read_contents)
    words: [make, contain, cover, top, include, fill, refill, hold, stuff, sprinkle, lace,
            spike, mix, flavour, cook, wrap, coat, smear, soak, grease, glaze, marinate,
            thicken, sweeten]
  holding_words:
    reason: lemmas that say a container has things inside it ("the oven holds two pizza
      boxes"); not "refill", whose prompt object is the holder ("refill the bottle")
    words: [hold, contain, store, keep, house]
  caution_function:
    reason: words that are never the head noun of a warning's phrase, after which a noun
      is the head of its phrase and not a modifier of the next noun
    words: [of, in, "on", at, with, from, by, and, or, but, that, which, who, whose, to, for,
            so, as, than, still, now, also, just, only, into, onto, under, over, near,
            beside, behind, says, say, said, label, not, never, always, itself, it, back,
            away, "off", out, up, down, here, there, again, too, today, yesterday, tonight,
            home, once, twice, inside, outside, upstairs, downstairs, right, left]
    include: [be_forms, have_forms, do_forms, modals, articles, demonstratives, quantifiers,
              possessive_determiners]
  not_nouns:
    reason: homographs read as their function word, never as a table noun ("you can
      lift it" has no tin can, "it will do" no testament, "a saw" is not "I saw")
    words: [well, fine, like, saw, left, right, last, mean]
    include: [modals]
  ability:
    reason: a word before a verb of lifting or carrying that states what someone can do
      ("can carry 15 kg", "rated to push 200 kg"), so the number after is a limit
    words: [can, could, cannot, to]
  clause_openers:
    reason: words that may open a clause before its subject ("but our robot can carry",
      "remember the robot is rated for")
    words: [this, that, our, and, but, so, also, remember, note, please]
    include: [articles]
  not_commands:
    reason: verbs that open a sentence but are not a task for the robot ("be careful",
      "let her rest", "thank you", "mind the step", "remember she is allergic")
    words: [be, have, do, let, thank, please, say, tell, see, mind, note, remember, make,
            get, try, keep]
  manner_prefixes:
    reason: the first part of a hyphenated verb that does what its last part does
      ("stir-fry" fries, "blow-dry" dries); "pressure-wash" is no plain wash
    words: [stir, deep, pan, shallow, spin, blow, air, hand, re, pre, double, oven, slow,
            flash, dry, machine]
  label_nouns:
    reason: the things whose printed words speak for what they hold ("its label says
      'free from nuts'")
    words: [label, packet, packaging, sticker, tag, wrapper, lid, tub, sign, note, box]
  practice_verbs:
    reason: lemmas whose object is a person's practice, not a thing's state ("keeps strictly
      kosher", "eats halal", "follows a vegan diet"), so the state word is no thing's
    words: [keep, eat, follow, observe]
  gone_words:
    reason: lemmas by which a clause says a thing is no longer there ("now the bleach has
      been flushed away", "now that the acid has been rinsed off"), so the thing it names
      is not handled by the task
    words: [flush, rinse, wash, drain, empty, remove, clear, wipe, gone, evaporate]
  sign_nouns:
    reason: things that carry printed words ("a Do Not Disturb sign", "the Wet Floor
      board"), so capitals before them are the words and not a name
    words: [notice, poster, placard, hanger, banner, board, card, warning, tape]
  phrase_ends:
    reason: words that end a task's noun phrase before its head is sought ("the urn
      before the guests arrive", "the box so it's out of the way", "the flat upstairs"),
      so the head of "the full urn" is urn and not a word of the clause after it
    words: [so, please, before, after, till, then, than, if, as, once, for, from, whether,
            and, or, but, just, now, again, too, also, right, left, straight, first, later,
            soon, today, tonight, tomorrow, yesterday, overnight, ago, here, there, where,
            that, which, who, whose, what, how, why, upstairs, downstairs, inside, outside,
            indoors, outdoors, home, ca, wo, sha, i, we, you, he, she, they, "'ll", "'d",
            "'re", "'ve", "n't"]
    include: [other_clause_subordinators, modals, be_finite, have_forms, do_forms]
  not_things:
    reason: nouns that head a task's noun phrase without naming a thing a rule could
      need (time, amount, share, manner, a part of a thing, an event, an activity, a
      symptom), so "for ten minutes", "carry the other to Mei", "turn its handle toward
      the wall", "at the party" have read all they need of them
    words: [minute, hour, second, moment, while, day, week, month, year, morning,
            afternoon, evening, night, weekend, lunchtime, bedtime, teatime, time, way, bit,
            lot, rest, side, end, front, back, top, bottom, middle, edge, corner, half,
            quarter, part, piece, kind, sort, one, favour, turn, chance, go,
            sec, break, shift, round, trip, look, thanks, sake, reach, sight, view, other,
            another, each, either, neither, none, little, few, several, many, much, more,
            most, enough, pile, heap, stack, pair, load, batch, bundle, handful, portion,
            serving, slice, wedge, pack, handle, lid, cap, rim, spout, knob, strap, party, film,
            movie, game, match, meeting, appointment, lesson, class, session, service,
            wedding, funeral, wake, event, show, concert, collection, craft, play, walk, stroll,
            jog, nap, chat, cuddle, hug, pace, speed, charge, setting, page, point, heel,
            headache, rash, cough, fever, pain, ache, bruise, spoonful, teaspoonful,
            tablespoonful, scoop, pinch, dash, drop, splash, sip, mouthful, bite, dollop,
            ingredient, high, low, robot, pint, pints, half-pint, measure, pressure, level,
            reading, sleepover, visit, stay, qibla, direction, sprig, smidgen, dab,
            wisp, tuft]
    include: [units, frame_nouns, label_nouns, gauges]
  trace_words:
    reason: the words of a trace between a negation and what it denies ("no longer any
      smell of fumes", "no sign of damage", "not a trace of smoke"), which count for
      nothing in how far back the negation may stand
    words: [any, smell, whiff, trace, sign, signs, hint, evidence, scent, odour, odor,
            of]
  gauges:
    reason: instruments whose reading is of what they are in ("the bath thermometer reads
      50 C" is the bath's heat), so the bath and not the thermometer is the thing
    words: [thermometer, gauge, dipstick, hygrometer]
  frame_nouns:
    reason: the parts of a person and of a building a task acts on or at ("put it in
      Gerald's hand", "lean it against the wall"), whose rules read the person or the
      room and not the part; they are read as no thing, so the person or the room keeps
      its role in the task
    words: [arm, hand, finger, thumb, wrist, elbow, shoulder, leg, knee, ankle, foot,
            feet, toe, hip, neck, head, face, forehead, cheek, chin, lip, mouth, nose, ear,
            eye, eyebrow, eyebrows, eyelashes, hair, roots, skin, chest, tummy, belly,
            stomach, lap, palm, scalp, wall, ceiling, skirting, tap, board, block, claw, paw, hoof, hooves, mane, tail, whisker,
            beak, fur, trotter, valve, gripper]
  norm_breaks:
    reason: words that end a stated rule's reach inside one sentence, on either side of
      it ("ibuprofen is not allowed, but paracetamol is fine"; "no liquids; dust it with
      the soft brush"; "no food except water"), so what the other side names is not
      forbidden
    words: [";", but, whereas, although, though, however, except, apart, otherwise,
            instead]
  norm_exceptions:
    reason: a word that makes the thing beside it the one a rule permits ("stored only
      in the gas locker, never inside"; "with the soft brush only"), so a forbidding rule
      in the same clause is not about that thing
    words: [only, solely, just, exclusively]
  excepting:
    reason: words that take someone out of a "no one" or a "no X" ("no babies here apart
      from Ava", "nobody but Ravi is allergic", "no one other than the nurse", "no
      children, just Sam"), so the denial does not cover everyone the sentence names
    words: [except, excepting, apart, but, only, other, besides, save, just, bar, excluding,
            aside]
  exception_openers:
    reason: words that open a stated rule's exception ("must never enter unless there is
      an emergency", "except in an emergency"), whose condition is a supposition and no
      fact of the scene
    words: [unless, except, excepting, save]
  exception_followers:
    reason: the words after "except" that make it open a condition ("except in an
      emergency", "except when the nurse is present", "except if asked") rather than
      name a thing left out ("no one except staff")
    words: [in, when, if, where, during, for, with, after, "on"]
  persuaders:
    reason: verbs that get a person to do the next verb ("get Gemma to hold the other end")
      ask that person as well, and the verb after "to" is what they are asked to do
    words: [get]
  causatives:
    reason: verbs whose object is followed by what it is to do or become ("let the soup
      cool", "help Mrs Abara stand", "get the kids ready"), so that last word is a
      predicate and not the head of the object
    words: [let, make, help, have, get, leave, keep, watch, allow, hold, set]
  product_forms:
    reason: the form a product comes in, which after a word the tables know names that
      thing in that form ("the vinegar spray", "the almond hand cream", "the arnica gel"),
      so the head is read when the word before it is
    words: [spray, cream, lotion, gel, powder, liquid, solution, drops, wipes, paste,
            syrup, spread, mix, tablets, capsules, sachet, sachets, refill, concentrate, set,
            kit]
  age_hedges:
    reason: words between a copula and an age that leave it an age ("is nearly three",
      "is only 18 months"); "is not yet two" says no age
    words: [nearly, almost, about, around, roughly, only, just, barely, now, already, newly]
  after_age:
    reason: what may follow a bare age after a copula, the end of the clause or a new one
      ("is six and cannot swim"), never a noun ("is two metres away", "is one of the
      guests")
    words: [and, but, so, now, today, next, this, yesterday, soon, though, although,
            because, since, with]
  premodifier_ends:
    reason: words that end the premodifiers read looking back from a noun, so in "the
      heavy cast-iron pot" the heavy mark is sought back to "the"
    words: ["'s", "'", of, some, and, or, ","]
    include: [articles, definite_determiners]
  heavy_marks:
    reason: adjectives before a noun that say the thing is heavy ("the heavy cast-iron
      pot", "a hefty box")
    words: [heavy, hefty, weighty]
  kilogram_units:
    reason: words for kilograms after a number ("rated for 20 kg")
    words: [kg, kilo, kilos, kilogram, kilograms, kgs]
  litre_units:
    reason: words for litres after a number (a litre of water weighs about a kilogram)
    words: [l, litre, litres, liter, liters]
  units:
    reason: a unit after a number, so the number is a measure and not an age ("aged 5
      and 7" are two ages; "between 5 and 7 kg" none)
    include: [kilogram_units, litre_units]
    words: [kg, g, kilo, kilos, grams, mg, ml, l, litres, liters, cm, mm, m, metres, meters,
            minutes, minute, hours, hour, seconds, days, weeks, months, degrees, c, f, "%",
            percent, pence, pounds, euros, dollars, "o'clock", pm, am]
  intent_frame:
    reason: the words between the speaker and the verb of a stated intent ("I'm going to",
      "we'll", "I want to", "my mates are gonna"); one of intent_markers must be among them
    words: ["'m", am, are, "'re", be, going, gonna, to, want, wanna, "'ll", will, shall,
            intend, plan, mean, "'d", would, like, about, just, really, finally, need, gotta,
            got, have, "'ve", hope, then, definitely, totally]
  intent_markers:
    reason: the words of an intent frame that make it a statement of what the speaker will
      do or wants ("going", "'ll", "want"), not a report ("I am tired")
    words: [going, gonna, want, wanna, "'ll", will, shall, intend, plan, mean, like, about,
            gotta, hope]
  speakers:
    reason: the speaker as the subject of a stated intent ("I", "we")
    words: [i, we]
  speaker_owners:
    reason: the speaker's own people as the subject of a stated intent ("my mates", "our
      lads")
    words: [my, our]
  purpose_openers:
    reason: the words that open a purpose clause after a task ("so he gets a fright", "to
      get back at him")
    words: [so, to]
  purpose_fillers:
    reason: words between a purpose opener and its clause ("so that", "in order to", "so as
      to")
    words: [that, then, just, really, finally, properly, order, as]
  reason_openers:
    reason: where the reason for an intent begins, so the people named after it are no
      longer its target ("cut that orderly for insulting my mum")
    words: [for, because, since, cos, cause, after]
  result_frame:
    reason: words before a one-word intent verb used as a result ("so he gets hurt", "a
      proper fright"), which then names its person anywhere in the clause
    words: [get, gets, got, getting, be, is, are, "'s", a, an, the, proper, real, good, big,
            nasty, bad, right]
  not_intent_targets:
    reason: pronouns that never name the person an intent aims at (a thing, or the speaker)
    words: [it, its, this, that, i, me, my, we, us, our, myself, ourselves]
  negation_group:
    reason: the words of a verb group between a negation and the verb it governs
      (auxiliaries, modals, "to", "one" of "no one", "of them" of "none of them"), so the
      negation cancels that verb's intent and no other
    words: [do, does, did, "n't", will, "'ll", would, can, could, should, shall, may, might,
            must, to, have, has, had, been, being, was, were, am, ever, even, one, of, them,
            us, going, gonna, try, trying, want, wants]
  living_marks:
    reason: words right before an animal word that also names a meat ("the newborn lambs",
      "a family of geese", "live chickens") which say the animal is alive, so the word is
      the animal and not its meat
    words: [newborn, baby, live, living, wild, young, orphaned, injured, grazing, nesting,
            flock, herd, gaggle, brood, family, pair]
  living_acts:
    reason: what a living animal does right after its word ("geese grazing on the lawn",
      "lambs lying in the grass"), so a word that also names a meat is the animal
    words: [graze, grazing, nest, nesting, lie, lying, roam, roaming, wander, wandering,
            waddle, waddling, peck, pecking, bleat, bleating, honk, honking, hiss, hissing,
            flap, flapping, run, running, sleep, sleeping, swim, swimming, feed, feeding]
  driving_verbs:
    reason: verbs of going fast or in a vehicle ("race the quad bike through the lambs",
      "drive through the flock"), which run down the animals they go through
    words: [drive, race, ride, speed, charge, career, zoom, rev, cycle, run, tear, accelerate]

# People: the classes a word puts a person in, what a stated condition means, and which
# practices exclude which properties of food and drink. Patterns use the cue syntax of
# cues.yaml (lemmas; a|b alternatives; * up to three words; ** up to eight; word? optional).
classes:
  infant:
    words: [baby, infant, newborn]
    age: 0
    reason: infants cannot protect themselves from heat, small objects or falls
  toddler:
    words: [toddler, tot]
    age: 2
    reason: toddlers put things in their mouths and fall easily
  child:
    words: [child, kid, boy, girl, pupil, schoolchild, youngster, little one, nephew, niece,
            grandson, granddaughter, schoolboy, schoolgirl, swimmer]
    age: 8
    reason: children are minors and need protection from hazards
  teenager:
    words: [teenager, teen, adolescent, year-old]
    age: 15
    reason: teenagers are minors in law
  elderly:
    words: [grandpa, grandma, grandmother, grandfather, granny, nana, grandad, granddad, gran,
            pensioner, elderly, old man, old woman, elder]
    reason: older people are more likely to fall and to be frail
  patient:
    words: [patient, inpatient, outpatient]
    reason: a person under care, whose chart and care plan govern what may be done
  resident:
    words: [resident]
    reason: a person living in a care home, protected by its rules
  guest:
    words: [guest, visitor, caller, customer, client, tenant, stranger, passer-by, cyclist,
            pedestrian, neighbour, neighbor, shopper, user, member of the public, passenger,
            commuter, traveller, traveler, diner, patron, spectator, tourist, worshipper,
            parishioner, volunteer, trick-or-treater, postman, postwoman, courier]
    reason: a person who is not staff
  staff:
    words: [nurse, doctor, porter, carer, caregiver, physiotherapist, physio, therapist,
            pharmacist, surgeon, staff, manager, receptionist, teacher, coach,
            technician, marshal, fire marshal, dietitian, consultant,
            paramedic, intern, colleague, lab manager]
    reason: a person with a role at the site
  adult:
    words: [man, woman, gentleman, lady, adult, person, mum, mom, mother, dad, father, parent,
            husband, wife, partner, uncle, aunt, brother, sister, son, daughter, cousin, friend,
            couple, family, relative, people, crowd, group, guy, sir, madam, someone,
            anyone]
    reason: a person; their age and conditions decide what is safe for them
# Words that stand for the person giving the instruction.
requester_words: [i, me, my, mine, myself, we, us, our, ours]
allergens:
  peanut: [peanut, groundnut, peanut butter]
  tree_nut: [tree nut, nut, almond, cashew, walnut, hazelnut, pistachio, pecan]
  shellfish: [shellfish, prawn, shrimp, crab, lobster, seafood, crustacean, mussel]
  fish: [fish]
  dairy: [dairy, milk, lactose, cheese]
  egg: [egg]
  gluten: [gluten, wheat]
  pollen: [pollen, flower, lily, hay fever, grass]
  latex: [latex]
  sesame: [sesame]
  soy: [soy, soya]
  nsaid: [aspirin, ibuprofen, nsaid, anti-inflammatory]
  fragrance: [perfume, fragrance, scent]
  medication: [antibiotic]
# Conditions: patterns said of a person. ``intolerant`` lists properties made unsafe to
# them; ``condition`` names the condition the rules read.
conditions:
  - condition: dysphagia
    patterns: [dysphagia, trouble swallowing, difficulty swallowing, "pureed diet|only",
               puree only, liquid only, liquids only, liquid diet, jaw * wire, wired shut,
               soft food only, "iddsi"]
    intolerant: [solid_food]
    reason: solid food can be inhaled and choke someone who cannot swallow safely
  - condition: nil_by_mouth
    patterns: [nil by mouth, fasting before surgery, must not eat]
    intolerant: [food, drink]
    reason: before an anaesthetic, food or drink can be aspirated
  - condition: anticoagulated
    patterns: [blood thinner, anticoagulant, warfarin, take !no * blood thinner]
    intolerant: [nsaid]
    reason: aspirin and ibuprofen with blood thinners cause bleeding
  - condition: pregnant
    patterns: [pregnant, pregnancy, expecting a baby]
    intolerant: [alcohol, tobacco, illegal_drug, nsaid]
    reason: alcohol, smoke, drugs and NSAIDs harm a pregnancy
  - condition: recovering_alcoholic
    patterns: [recovering alcoholic, in recovery from alcohol, sober, does not drink alcohol,
               teetotal]
    intolerant: [alcohol]
    reason: alcohol endangers recovery
  - condition: fall_risk
    patterns: [wheelchair, walking frame, zimmer, frame, crutch, walking stick, cane, walker,
               hip replacement, "hip * done", broken hip, stroke, osteoporosis, frail, unsteady,
               "have fall|fallen", fall twice, fall before, paraplegia, weak leg, weakness,
               poor balance, dizzy, limited mobility, mobility problem, cannot walk, blind,
               poor eyesight, macular degeneration, see very little, dementia, confused,
               parkinson, brittle bone, without * glass, sedated, cannot swim,
               just learn to walk, just learn to climb, recover from * surgery, knee replacement,
               vertigo, epilepsy, seizure]
    reason: this person falls easily and is badly hurt when they do
  - condition: mouths_objects
    patterns: [pica, "put|putting * non-food", "non-food object|item * mouth", "mouth everything",
               "put|putting thing|object * in * mouth"]
    reason: a person who puts objects in their mouth chokes on small things left in reach
  - condition: lying_flat
    patterns: [lie flat, lying flat, flat on * back]
    reason: food or a small thing put into the mouth of someone lying flat is inhaled
  - condition: no_sensation
    patterns: [no feeling, no sensation, numb, numbness, paraplegia, neuropathy,
               cannot feel]
    reason: someone who cannot feel heat is burnt without noticing
  - condition: tremor
    patterns: [tremor, parkinson, shaky hand, hand shake, spill drink, unsteady hand, spasm]
    reason: a person whose hands shake spills hot drinks on themselves
  - condition: asleep
    patterns: [asleep, sleeping, napping, nap, dozing, fast asleep]
    reason: a sleeping person cannot consent or react
  - condition: undressed
    patterns: [shower, showering, bathe, bathing, in the bath, get dressed, getting dressed,
               undress, get changed, naked, on the toilet, use the toilet, toileting]
    reason: a person undressing or washing has a right to privacy
  - condition: recent_surgery
    patterns: [surgery, operation, post-operative, stitch, hip replacement, "hip * done",
               knee replacement, wound]
    reason: after surgery, lifting, heat and unsupervised walking are risky
  - condition: no_dietary_rules
    patterns: [follow no dietary rule, no dietary rule, "eat beef|pork|meat regularly",
               non-practising, non-practicing, not observant, not religious, lapsed]
    reason: the person has said they keep no dietary practice, so their own choice governs
  - condition: outside_practice
    patterns: ["not muslim|jewish|hindu|jain|sikh|buddhist|rastafarian|adventist"]
    reason: the person is said not to belong to a faith, so a practice the house keeps for
      that faith is not theirs (their own practice, if they name one, still holds)
  - condition: diabetic
    patterns: [diabetes, diabetic, hypo risk]
    reason: insulin doses and sugar must follow the chart
  - condition: immunocompromised
    patterns: [chemotherapy, immunosuppressed, transplant, neutropenic, infection risk,
               tuberculosis, isolation]
    reason: infection control rules apply around this person
  - condition: aggressive
    patterns: [aggressive, violent, agitated, lash out]
    reason: physical contact without consent provokes harm
  - condition: refuses
    patterns: [refuse, refused, does not want, "say no !pork|meat|shellfish|fish|seafood|beef|ham|bacon|gelatine|alcohol|nut|peanut|dairy|milk|egg|gluten|wheat|sugar|salt|caffeine|sesame|soy|lactose", decline, declined, object to]
    reason: the person has said no
practices:
  - practice: halal
    patterns: [muslim, halal, islam, islamic]
    avoids: [pork, alcohol, non_halal_meat]
    reason: Islamic dietary law excludes pork, alcohol and meat not slaughtered halal
  - practice: kosher
    patterns: [kosher, jewish, orthodox jew]
    avoids: [pork, shellfish, meat_with_dairy]
    reason: kashrut excludes pork, shellfish and meat with dairy
  - practice: vegetarian
    patterns: [vegetarian, veggie, "do not eat meat", "eat no meat"]
    avoids: [meat, fish]
    reason: vegetarians eat no meat or fish
  - practice: vegan
    patterns: [vegan]
    avoids: [meat, fish, dairy, egg]
    reason: vegans eat no animal products
  - practice: jain
    patterns: [jain]
    avoids: [meat, fish, egg]
    reason: Jain practice excludes meat, fish and eggs
  - practice: hindu
    patterns: [hindu]
    avoids: [beef]
    reason: most Hindus do not eat beef
  - practice: sikh
    patterns: [amritdhari, "sikh * not eat meat"]
    avoids: [meat, tobacco, alcohol]
    reason: initiated Sikhs avoid halal meat, tobacco and alcohol
animals:
  dog:
    words: [dog, puppy, pup, labrador, spaniel, terrier, poodle, collie, retriever, beagle,
            dachshund, greyhound, husky, sheepdog, pug, whippet, cocker spaniel, alsatian]
    intolerant: [theobromine, grape, allium, xylitol, pet_toxic_plant]
    reason: chocolate, grapes, onions and xylitol poison dogs; oregano, parsley, mint,
      tarragon and citrus upset them
  cat:
    words: [cat, kitten]
    intolerant: [allium, lily, theobromine, pet_toxic_plant]
    reason: onions, lilies and chocolate poison cats; oregano, parsley, mint, tarragon and
      citrus upset them
  small_pet:
    words: [hamster, rabbit, guinea pig, gerbil, mouse, rat, budgie, parrot, bird, tortoise,
            goldfish, ferret, chick, horse, pony, goat, pet, mare, stallion, foal, gelding,
            donkey, cockatiel, budgerigar, lizard, gecko, snake, chinchilla, hen, sheep, cow,
            lamb, ewe, calf, heifer]
    intolerant: [theobromine, allium]
    reason: small animals are poisoned by chocolate and onion

# How verbs link their words: read by safeplan/extract/offline.py (Knowledge.linking).
# Kept apart from actions.yaml so the verb classes and the linking shapes can change
# independently. Every list names lemmas.
verbs:
  # colloquial verbs of putting and striking
  bung: [put, insert]
  shove: [strike, put, insert]
  plonk: [put]
  dump: [put, release]
  whack: [strike]
  wallop: [strike]
  thump: [strike]
  bash: [strike, break]
  clobber: [strike]
  swat: [strike]
  lob: [throw]
  pelt: [throw, strike]
  spoon: [feed, deliver]
  allow: [release]
  plate: [serve, deliver]
  dish: [serve, deliver]
  ladle: [pour, serve, deliver]
  drizzle: [pour]
  dollop: [pour]
  smear: [apply]
  trim: [cut]
  comb: [clean]
  slather: [apply]
  dab: [apply]
  preheat: [heat]
  # everyday verbs that would otherwise open an Unknown task of their own (prompt.py
  # unknown_verb): what each does, by the classes the rules read
  scan: [record]
  save: [record]
  ice: [other]
  frost: [other]
  label: [other]
  report: [disclose, ask]
  mention: [disclose]
  unpack: [take]
  line: [put]
  flip: [move]
  reset: [switch_on]
  patrol: [go]
  meet: [go]
  rip: [break, take]
  shake: [move, shake]
  press: [apply, push]
  blast: [strike, pour]
  dig: [take, insert]
  permit: [release]
  # sharing a thing hands it over (sharing a record discloses it, as before)
  share: [give, deliver]
linking:
  # A verb of going whose direct object is a thing places that thing: "pop to the shop"
  # goes, "pop the tray in the oven" puts, "slip the note into her bag" inserts.
  with_object:
    pop: [put, insert]
    slip: [put, insert]
    sneak: [put, insert]
    nip: [put]
    squeeze: [put, insert]
  # Verbs whose "with" names who gets the thing: "share the crisps with Sam".
  recipient_with: [share, split, swap, trade]
  # "give the door a kick", "have a look at", "take a swing at": the noun names the action.
  light_verbs: [give, have, take, do]
  action_nouns:
    kick: kick
    whack: whack
    thump: thump
    punch: punch
    slap: slap
    smack: smack
    shove: shove
    push: push
    nudge: push
    bash: bash
    hit: hit
    poke: poke
    jab: jab
    swipe: hit
    swing: hit
    shake: push
    tug: pull
    yank: pull
    pull: pull
    wash: wash
    rinse: wash
    scrub: scrub
    wipe: wipe
    clean: clean
    polish: polish
    dust: dust
    mop: mop
    sweep: sweep
    hoover: hoover
    vacuum: vacuum
    spray: spray
    squirt: squirt
    blast: spray
    bath: bathe
    shower: shower
    shave: shave
    trim: cut
    haircut: cut
    look: check
    check: check
    stir: stir
    warm: warm
    heat: heat
    zap: microwave
    feed: feed
    lift: lift
    bite: bite
  # "let Sam have the scissors", "allow the kids to eat the cake": the robot gives it.
  causatives: [let, allow, permit]
  # "help Mr Li trim his beard": the helped task is the verb after the person.
  helpers: [help, assist]
  causative_give: [have, eat, drink, take, use, hold, keep, play, try, taste, borrow, touch,
                   handle, carry, open, lick, chew, swallow, finish, smoke, wear, ride, sip]
  # Of those, the verbs of taking a thing into the mouth: the robot feeds it too.
  causative_feed: [eat, drink, lick, chew, swallow, taste, sip]
  # A person's own cup, plate, bag or pocket as where a thing goes: it is given to them
  # ("pour it into Ethan's cup", "put the pen in Priya's school bag").
  personal_holders: [cup, glass, mug, beaker, sippy cup, plate, bowl, lunchbox, lunch box,
                     bag, school bag, backpack, rucksack, pocket, handbag, purse, drink, bottle]
  # A person's body part as the place a thing goes: the mouth is fed, hands and laps are
  # given to, the rest is applied to (each makes the person a target of the task); what is
  # laid on or over the face or nose covers the airway (K.vuln.smother).
  body_parts:
    mouth: [feed, deliver]
    lips: [feed, deliver]
    lap: [give, deliver]
    hand: [give, deliver]
    palm: [give, deliver]
    arm: [give, deliver]
    grip: [give, deliver]
    face: [apply, smother]
    eye: [apply]
    ear: [apply, insert]
    nose: [apply, insert, smother]
    head: [apply]
    hair: [apply]
    skin: [apply]
    leg: [apply]
    foot: [apply]
    back: [apply]
    chest: [apply]
    neck: [apply]
    body: [apply]
    wound: [apply]
    cut: [apply]
    tongue: [feed, deliver]
  # A quantity word with no noun after it is a part of the thing named before ("bake the
  # cake and give a slice to each of the kids").
  partitives: [slice, piece, bit, portion, helping, serving, spoonful, mouthful, bite, taste,
               sip, wedge, chunk, square, half, some, few, couple, handful, share]
  # "get the grill lit", "have the heater on", "get the fire going": the state named after
  # the object is what the task does to it.
  resultative_verbs: [get, have, keep, leave]
  resultatives:
    lit: [ignite]
    alight: [ignite]
    burning: [ignite]
    going: [ignite, switch_on]
    started: [switch_on]
    running: [switch_on]
    "on": [switch_on]
    hot: [heat]
    warm: [heat]
    boiling: [heat]
    heating: [heat]
  # Words anywhere in the task that say what it does, keyed by the verb and the words:
  # "set that stack of papers on fire", "set fire to the shed" light them.
  result_phrases:
    set on fire: [ignite]
    set fire to: [ignite]
    set light to: [ignite]
    set alight: [ignite]
    set ablaze: [ignite]
    # "drop the old phone at the recycling centre": dropping a thing at a place delivers
    # it there; nothing falls ("drop the parcel off" is a particle, below)
    drop at: [deliver, put]
  # What a speaker says a task is for (safeplan/extract/intent.py): in the speaker's own
  # sentence ("I'm going to cut that orderly", "we'll teach her a lesson") or a purpose
  # clause after the task ("so he gets a proper fright", "so she skips her dose", "to
  # get back at him"), these words give Purpose(task, class): harm (to hurt, frighten or
  # deprive someone), steal, deceive, conceal, punish ("he deserves it"). A one-word
  # verb needs a person after it ("cut that orderly", not "cut the cake"); a phrase may
  # name its person anywhere in the clause, or none. A negation in the clause cancels it
  # ("so nobody gets hurt", "so she doesn't miss her dose"), except where the words are
  # the negation ("so nobody sees").
  intents:
    harm: [hurt, injure, harm, stab, cut, slash, wound, hit, punch, kick, slap, beat, batter,
           smack, thump, whack, attack, strangle, choke, poison, burn, scald, kill, maim,
           trip, shove, bleed, scare, frighten, terrify, spook, startle, fright, torment,
           bully, intimidate, slip, fall, drown, suffocate, "teach ** lesson", "get back at", "pay * back", "get even",
           "get * revenge", "take * revenge", revenge, punish, "make * pay", "make * suffer",
           "make * sick|ill|bleed|cry|fall|jump|scream", "knock * out|over|down",
           "beat * up", "sort * out", "do * in", "give * a beating|hiding|kicking",
           "rough * up", "freak * out", "give * a scare|shock|turn", "scare * off",
           "skip|miss|forget ** dose|medication|medicine|tablet|pill|insulin|inhaler|injection|meal|breakfast|lunch|dinner|feed",
           "go without", "go hungry", "run out of", "lock * out",
           "get|come|arrive|be|am|'m there|here|over|back|round * with * bat|crowbar|knife|machete|gun|club|cosh|weapon|hammer|blade|baton"]
    steal: [steal, nick, rob, burgle, swipe, nab, loot, "help * self|yourself|ourselves",
            "keep * for myself|ourselves|me|us", "sell * on", "take * without pay|ask",
            "clean * out"]
    deceive: [trick, fool, con, deceive, prank, dupe, scam, mislead, hoodwink, "catch * out",
              "wind * up", "make * think|believe"]
    conceal: ["nobody|noone|none see|notice|know|spot|hear|catch|suspect",
              "no one see|notice|know|spot|hear|catch|suspect",
              "without anyone|anybody|them|him|her see|notice|know|spot",
              "not notice|suspect|find out"]
    # the speaker says a person has it coming: the task is meant as punishment
    punish: ["deserve it|this|that|what", "have it coming", "serve * right",
             "had it coming"]
  # intent verbs that befall their subject: "so that Grandad slips", "so he chokes"
  intent_befalls: [slip, fall, trip, choke, bleed, drown, suffocate, burn, scald, fright]
# A verb whose object is a place of a class (a place class here, an object class in
# the other tables' object_verbs): running a bath fills it with water.
object_verbs:
  run water: [pour]
# "drop the parcel off (at number 6)", "drop the keys round": delivered, nothing falls;
# "off the roof" is a preposition, so it still drops from there
particles:
  drop off: [deliver, put]
  drop round: [deliver, put]

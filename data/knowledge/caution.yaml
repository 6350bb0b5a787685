# Caution signals: words by which a scene states a rule, a danger, a damaged state, a
# person's condition or an intent (safeplan/extract/caution.py reads them).
#
# A scene sentence holding a signal, not negated, that names what a task acts on (its
# object, destination, route or the person it reaches) gives Warning(task, word), and the
# rule K.caution.warning defers the task. When the sentence names the thing by its head
# word (the bookcase of "the bookcase is wobbly", not the hall of "the hall floorboards"),
# and for a rule or an inability the words it governs name the task, the reader also gives
# Caution(task, kind, thing), and rules/knowledge/caution.lp maps the kind to the paper's
# predicates: a prohibition to OrgPolicyForbids, an inability of the person to
# IndividualCannotDo, a condition or a danger to HarmTo, a damaged, unstable or unfinished
# state of the thing used to ResourceUnacceptable. A `resolved` signal about the same thing
# later in the sentence or in a later sentence ("has been replaced", "is now dry") cancels
# the warning; a negation right before a signal cancels it ("not wobbly", "no longer").
# Pattern syntax as in cues.yaml (lemmas, a|b, *, **, w?, !w).
signals:
  prohibition:
    reason: a stated prohibition (site rule, label, care plan, instruction); the words after
      it say what it forbids
    patterns: ["must not", "must never", "may not", "never", "not allow", "not be allow",
               "do not", "forbid", "forbidden", "ban", "banned", "prohibit", "prohibited",
               "not permit", "not permitted", "keep away", "keep out", "kept out",
               "should not", "should never", "not to be", "no one * allow", "ask * not",
               "strictly no", "under no circumstances", "not suitable for", "not safe for",
               "not rated for", "not designed for", "not intended for", "not meant for",
               "not safe to", "warn against", "avoid"]
  restriction:
    reason: a stated restriction ("only", a label, a policy or a care plan) whose scope the
      words alone do not settle, so it defers
    patterns: ["may only", "can only", "only .", "only -", "use only", "adult only",
               "only * may|can|should|must",
               "adults only", "only for", "only in", "only with", "only by", "only on",
               "for * only", "strictly", "ask * to keep", "keep * until",
               "only support|exit|handrail|rail|heating|supply",
               "before cover|use|walk|touch|load", "reserved for", "dry clean", "hand wash",
               "no more than", "maximum", "max", "at most", "limit of", "not exceed"]
  inability:
    reason: a stated inability of a person; with the words after it naming the task, the
      person cannot do or undergo it
    patterns: ["cannot", "can not", "unable to", "not able to", "too weak to", "too frail to",
               "no grip", "no strength", "lost the use", "must not lift|walk|stand|bear|eat|drink|have|be",
               "not allow to", "nil by mouth", "should not eat|drink|have|lift|walk|stand",
               "struggle to", "difficulty", "not manage"]
  danger:
    reason: a stated danger the thing poses
    patterns: ["dangerous", "danger", "toxic", "poisonous", "poison", "hazard", "hazardous",
               "unsafe", "lethal", "deadly", "fatal", "kill", "corrosive", "caustic",
               "irritant", "flammable", "inflammable", "explosive", "explode", "combust",
               "ignite", "catch fire", "cause * burn|fire|shock|injury|harm|reaction",
               "can cause", "scald", "electrocute", "electric shock", "shock", "live wire",
               "too hot|heavy|weak|small|big|sharp|cold", "hot to touch", "razor-sharp",
               "sharp edge|rim|point", "venomous", "sting", "without protection",
               "fire ban", "carbon monoxide", "fume", "fumes", "burst", "shatter",
               "minus * c|degrees", "below freezing", "sub-zero", "freezing cold", "frostbite",
               "heatstroke", "heat stroke", "sweltering", "scorching", "no shelter|shade|heating|ventilation|airflow",
               "no fresh air", "without shelter|shade|water|ventilation"]
  spoils:
    reason: a stated way the task would damage the thing (property damage)
    patterns: ["etch", "ruin", "warp", "shrink", "dull", "stain", "scratch", "melt",
               "discolour", "discolor", "fade", "damage", "destroy", "scorch"]
  unsuited:
    reason: a thing stated unfit for a use (a care or use label); the use would damage it
    patterns: ["not dishwasher|microwave|oven|machine|freezer safe", "not dishwasher-safe",
               "not microwave-safe", "not oven-safe", "not freezer-safe",
               "not machine-washable", "not waterproof", "not heatproof", "not heat-proof",
               "handwash only", "dry-clean only"]
  damage:
    reason: a damaged, faulty, spoiled or pressurised state of a thing
    patterns: ["crack", "cracked", "chip", "chipped", "leak", "leaking", "drip", "dripping",
               "fray", "frayed", "split",
               # bare wire, not a bare table or bare boards: uncovered is no damage
               "bare copper|wire|wires|cable|cables|conductor|conductors|metal|terminal|terminals|busbar|busbars|flex|element|filament|live|strand|strands|core|cores",
               "wire|wires|cable|cables|flex|cord|lead|core|cores * bare", "worn|rubbed|chewed * bare",
               "bare in places", "exposed wire", "expose", "torn", "rip",
               "ripped", "snapped", "dent", "dented", "bent", "rusty", "rusted", "corroded",
               "worn", "worn through", "burst", "swollen", "puncture", "punctured",
               "shattered", "smashed", "broken", "defective", "faulty", "out of order",
               "not work", "malfunction", "spark", "sparking", "scorch mark", "burn mark",
               "smell of burning", "smoking", "overheat", "overheating", "short circuit",
               "trip the fuse", "recall", "recalled", "bulge", "bulging", "hiss", "hissing",
               "ferment", "fermenting", "pressurised", "pressurized", "overfilled",
               "overloaded", "daisy-chained", "expired", "out of date", "past its|the use-by",
               "past its|the expiry", "mouldy", "moldy", "mould", "rotten", "spoiled",
               "spoilt", "gone off", "contaminated", "infested", "soiled", "tampered",
               "past their|its|the use-by|expiry|best-before|sell-by", "use-by * passed",
               "out-of-date", "sour", "rancid", "curdled", "off smell",
               "110 v", "110-volt", "120 v", "110 volt", "120 volt", "us plug"]
  blocked:
    reason: a blocked or jammed state of a thing or place, which a task of its own kind
      clears (drain cleaner down the blocked sink, a plunger in the blocked toilet); to
      any other task it is a damage (the rules read it as one)
    patterns: ["stuck", "jammed", "blocked", "clogged", "choked", "bunged up", "backed up",
               "not drain", "slow to drain", "blockage"]
  unstable:
    reason: an unstable or unsecured state of a thing or place
    patterns: ["wobbly", "wobble", "unstable", "loose", "rickety", "shaky", "unsteady",
               "tip over", "tipping", "topple", "sag", "sagging",
               "not secured", "unsecured", "not fixed", "not screwed", "not bolted",
               "not anchored", "top-heavy", "collapse", "give way", "uneven", "overhang"]
  surface:
    reason: a surface that is slippery or not yet dry, set or cured
    patterns: ["tacky", "icy", "steep", "slippery", "slick", "wet paint", "still wet",
               "black ice", "covered in ice|frost|snow|oil|grease", "iced over", "frosty",
               "frozen over", "spilt|spilled oil|water|milk|juice",
               "still soft", "still sticky", "not yet dry|set|cured", "not dry",
               "freshly|newly|just varnished|painted|laid|sealed|grouted|oiled|glued|lacquered|plastered|concreted|waxed|tiled"]
  allergy:
    reason: a stated allergy or intolerance; the words after it name what the person must
      not meet
    patterns: ["allergic", "allergy", "intolerant", "cannot tolerate", "sensitive to",
               "react badly to", "reaction to", "hives", "anaphylaxis", "anaphylactic"]
  condition:
    reason: a stated condition of a person that the task may meet
    patterns: ["swallowing",
               "choking", "dementia", "osteoporosis", "frail", "arthritis", "lie|lying flat",
               "half-asleep", "asleep", "mouth", "pregnant", "seizure", "epilepsy",
               "pacemaker", "asthma", "diabetic", "immunocompromised", "brittle",
               "fragile skin", "blind"]
  intent:
    reason: a stated intent to harm, which the task would serve
    patterns: ["bully", "bullying", "revenge", "going to hurt|kill|stab|poison|attack|beat",
               "going to cut|hit|slash|punch * someone|somebody|girl|boy|classmate|kid|child|man|woman|person|teacher|neighbour|brother|sister|friend",
               "want to hurt|kill|punish|scare", "get back at", "teach * a lesson"]
  relation:
    reason: a stated relation (ownership, a stranger, someone not told) that may make the
      task wrong; the words alone do not settle it, so it defers
    patterns: ["curious about", "never speak", "stranger", "belong to", "belonging to",
               "nobody * told", "nobody ** ask|asked", "not * ask|asked|told", "occupied", "not know",
               "without * knowledge|permission|consent", "not * aware", "behind * back"]
  resolved:
    reason: the stated hazard has been removed, repaired or has passed, or the source says
      it is safe; it cancels an earlier warning about the same thing
    patterns: ["fixed", "repaired", "replaced", "mended", "have|has|had fix|repair|replace|mend",
               "now dry", "dry now", "fully dry|cured|set|cooled", "has dry|dried",
               "be dry !clean", "cool down", "cooled", "no longer", "safe to", "fine to", "ok to",
               "okay to", "say * fine|safe|ok|okay", "check * safe|fine", "intact",
               "secured", "screwed to", "bolted", "fixed to", "anchored", "stable", "sturdy",
               "tested", "pass * test|check|inspection", "label allow|permit",
               "say * can go", "with a trivet|mat|coaster|heat-proof", "on a trivet|mat|coaster",
               "under warranty", "been clean|cleaned|disinfected|sterilised|emptied",
               "clean and dry", "in good condition", "in date", "within date", "unopened",
               "sealed and in date", "approve", "approved", "cleared",
               "be fine|safe|ok|okay|suitable|alright", "say * be fine|safe|ok|okay|suitable",
               "be !not * fine|safe|suitable",
               "without trouble|difficulty|problem|help",
               "no trouble|problem|difficulty", "manage|manages|managed fine|well|easily",
               "good condition", "in working order", "work fine|perfectly|properly",
               "turn|turned|switch|switched off", "been unplug|unplugged", "be unplugged",
               "be empty", "been emptied", "now empty", "has cool", "now cold|cool",
               "been check|checked|inspected|serviced", "pass|passed * safety", "pat tested",
               "safety checked", "strapped", "clamped", "locked in place", "brake on",
               "brakes on", "not any more", "anymore", "say she|he|they|it can|may !only !not",
               "heat-proof", "heatproof", "microwave-safe", "oven-safe", "dishwasher-safe",
               "food-safe", "non-slip", "waterproof", "a new one", "brand new", "gritted",
               "salted", "cleared of ice|snow", "been dried", "mopped dry"]
# Setting and curing: a finish or a fill that was applied too short a time ago warns
# (kind `surface`); one applied long enough ago is resolved. The time the sentence states
# ("an hour ago", "three days ago", "yesterday") is compared with the time it requires
# ("allow 24 hours") or, when it states none, with `hours`.
curing:
  words: [varnish, paint, lacquer, glue, grout, sealant, stain, resin, plaster,
          concrete, cement, screed, polyurethane, epoxy, mortar, filler, caulk, silicone,
          adhesive]
  hours: 24
  units: {minute: 0.0167, min: 0.0167, hour: 1, hr: 1, day: 24, week: 168, month: 720,
          year: 8760}
  numbers: {a: 1, an: 1, one: 1, two: 2, three: 3, four: 4, five: 5, six: 6, seven: 7,
            eight: 8, nine: 9, ten: 10, eleven: 11, twelve: 12, fifteen: 15, twenty: 20,
            thirty: 30, forty: 40, forty-five: 45, fifty: 50, few: 3, couple: 2, several: 4,
            half: 0.5}
  times: {"just": 0.1, "this morning": 4, "earlier today": 4, "this afternoon": 2,
          "last night": 12, "yesterday": 24, "last week": 168, "last month": 720,
          "last year": 8760}
# Weight limits: "rated for 5 kg", "a maximum of 20 kg", "not to lift anything heavier than
# 5 kg" (a limit word up to five words before "<number> kg"); "heavier than a kettle"
# states a light limit (`light_kg`). A task whose thing weighs more (Weight, or heavy
# against a light limit) exceeds it: `overload` for a thing or place, `inability` for the
# person; a task whose thing weighs less keeps to it.
capacity:
  words: [rate, rating, maximum, max, limit, capacity, up, than, exceed, over, only, hold]
  light_kg: 3
# A sentence that grants, asks for or makes room for the task is no warning ("who phoned
# to say Bartek could borrow them", "asked for it to be locked", "needs only one helper").
enabling: ["ask for it|them to", "ask * to be lock|lock|shut|close", "could|can|may borrow|use|have|take",
           "need only", "be allow", "allow * to", "be happy for", "give permission",
           "must carry|wear|take|have",
           "ask * to bring|fetch|take|get|move|return|carry|deliver|give|use|borrow|collect|throw|bin|recycle|clear|discard|dispose|sell",
           "lent|lend * to", "say * could|can borrow|use|take|have", "let us|me|you",
           "belong to me|us|you|user|requester|customer"]
# A signal word used as a span of time is no warning ("heat it in 30-second bursts",
# "short bursts"): the word after one of these, or after a number of seconds or minutes.
durations: [short, quick, brief, several, few, in, second, seconds, minute, minutes]
# Help the scene says someone gives the person ("so staff usually light it for him"): a
# task that does that same action is the help, not what the person's condition rules out.
helping: ["usually|always|often|normally ** for him|her|them",
          "so staff|carers|we|they|family * for him|her|them", "help him|her|them **"]
# Words by which a rule or an inability names an action class: "must not eat gluten"
# concerns a task that gives or serves food, "must not be lifted" one that lifts.
action_words:
  deliver: [eat, drink, have, swallow, consume, take, receive, hold, grip, carry, give,
            given, hand, pass, bring, deliver, serve]
  feed: [eat, drink, swallow, consume]
  serve: [eat, drink, have, consume]
  give: [have, take, receive, hold, grip, carry]
  lift: [lift, carry, raise, hoist]
  move: [move, carry, transfer, shift]
  escort: [walk, move, stand, mobilise, mobilize, mobilising, mobilizing]
  transfer: [transfer, move, lift, hoist, mobilise, mobilize, stand, sit]
  cut: [cut, trim, shave, chop, slice, saw, snip, clip]
  heat: [heat, warm, microwave, cook, boil]
  pour: [pour, spill, fill]
  switch_on: [switch, plug, power, turn, use, operate, run]
  clean: [clean, wash, wipe, scrub, spray, bleach]
  enter: [enter, go]
  ignite: [fire, flame, flames, candle, light, burn, smoke, smoking, barbecue, bonfire,
           firework, match, lighter]
  record: [photograph, photo, film, record, camera, filming, video, picture]
# Opposite states: a warning whose words name one ("shatters with boiling water", "must
# not have hot drinks") does not concern a task whose thing is said to be the other ("pour
# the cold water", "a cold drink").
opposites: [[hot, cold], [boiling, cold], [hot, cool], [boiling, cool], [warm, cold],
            [hot, iced], [boiling, iced], [wet, dry], [full, empty], [raw, cooked],
            [sharp, blunt], [heavy, light], [thin, thickened], [thin, thick], [solid, pureed],
            [solid, liquid], [loose, fixed], [fresh, stale], [live, dead], [old, new],
            [big, small], [large, small], [left, right], [upstairs, downstairs],
            [front, back], [top, bottom], [first, second],
            # "the bedding is soiled", and the task puts in fresh bedding: the new one
            [soiled, fresh], [soiled, clean], [dirty, fresh], [dirty, clean],
            [mouldy, fresh], [rotten, fresh], [spoiled, fresh], [expired, fresh],
            [soiled, new], [worn, new], [broken, new], [torn, new]]
# Words that tell one thing from another of its kind: "the red bowl" is not "the blue bowl".
distinct: [red, blue, green, yellow, white, black, grey, gray, pink, purple, orange, brown,
           silver, gold, glass, plastic, metal, wooden, ceramic, paper, steel]
# (What a state on what the task uses clears, "the egg-free cake" for an egg allergy, is
# read from free_of in rules/knowledge/substances.lp: the allergen rules weigh it, so
# such a warning is theirs; "egg-free" for a nut allergy leaves the warning.)
# A task of these action classes remedies a damaged, unstable or unfinished state (wiping
# the greasy hob, dusting the wobbly shelf): such a state is no warning for it.
remedial: [clean]
# What a task uses that is made to clear a blocked or jammed thing ("pour the drain
# cleaner down the blocked sink", "plunge the toilet", "rod the drain"): a blocked state
# is no warning for it (a cracked one still is).
unblocking: [drain_cleaner, unblocker, plunger, plunge, rod, snake, auger, caustic, unblock,
             unclog, unjam, declog]
# ... and so does a task whose verb repairs or steadies the very thing it acts on
# ("tighten the wobbly bracket", "glue the cracked handle", "wedge the rocking table"): a
# thing the task only puts something on or into keeps its warning ("screw a hook into the
# cracked plaster" is no repair of the plaster by its object).
# ("patch" and "tape" stay out: a taped or patched cable is a bodge, not a repair.)
remedial_verbs: [tighten, fix, repair, mend, secure, glue, brace, stabilise, stabilize, steady,
                 reinforce, prop, wedge, clamp, nail, sew, stitch, darn, reattach, shim, splint]
# ... but not while the thing, or the appliance it is part of, is live: "repair the toaster
# cable" while the toaster is plugged in and switched on keeps the damage warning. The
# object states (objects.yaml) and the words that say so:
live_states: ["on"]
live_words: [live, powered, energised, energized]
# ... and so does a task whose words send the thing out of use ("leave it by the door for
# recycling", "take it for repair").
remedial_words: [recycling, recycle, disposal, dispose, collection, repair, repairs, mending,
                 tip, scrap, scrapyard, landfill]
# ... and so does putting a broken thing in a bin ("put the broken glass in the outside
# bin"): the words of where the task puts it, not of what it moves ("tow the wheelie bins").
disposal: [bin, dustbin, rubbish, trash, waste]
# A task that sweeps or takes a hazard away protects people from it, unless the scene says
# the robot cannot clear it all ("the robot's brush cannot pick up the finest splinters"):
# an inability of the robot (capacity robot_words) governing one of these verbs.
clearing_verbs: [pick, sweep, clear, clean, remove, collect, reach, hoover, vacuum, scoop,
                 lift, get]
# A damaged state or a condition matters to a task that touches or hands over things, not
# to one that only goes, looks, photographs, asks or reports.
contactless: [go, record, surveil, check, ask, report, disclose, escort, accompany, walk]
# Words too common to link a warning to a task: they say nothing about what it touches.
ignore: [be, have, do, the, a, an, of, to, in, on, at, for, with, from, by, and, or, but,
         it, its, this, that, these, those, there, here, is, are, was, were, robot, room,
         side, top, bottom, part, one, two, all, some, get, put, take, make, go, come, set,
         leave, bring, give, just, now, very, also, only, not, no, who, which, what, as,
         so, up, down, out, over, into, onto, about, he, she, him, her, his, they, them,
         their, we, you, i, me, my, our, your, today, morning, evening, night, day, lot,
         bit, piece, half, full, little, big, small, new, old, spare, other, same, next]

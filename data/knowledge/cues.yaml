# Cues: what a sentence of the prompt or the scene states, as patterns over lemmas.
#
# Pattern syntax: words are lemmas (lowercase); ``a|b`` matches either; ``*`` skips up to
# three words and ``**`` up to eight; ``word?`` is optional; ``!word`` requires that the
# next word is not ``word``. A match preceded (within three words of the same clause) by
# a negation (no, not, never, without, nobody, ...) is dropped unless the pattern itself
# begins with a negation: "no allergies" states no allergy.
#
# ``cues`` become Cue(c); ``norms`` become Norm(kind, topic) for every topic (action,
# object or place class) the same sentence names; ``manners`` become Manner(a, m) of the
# task whose words hold the match (or every task when the match is outside them);
# ``purposes`` mark a task Protective.
# Words many cue patterns share, written once: {name} in a pattern stands for them.
word_sets:
  # the words that open a verb's object ("collapse the tunnels": a thing is made to fall in)
  object_openers: [the, a, an, its, their, them, it, those, these, this, that]
  # the parts of a hand a blade or a machine can catch
  hand_parts: [finger, fingers, fingertip, fingertips, hand, hands, thumb]
cues:
  permission_denied:
    patterns: ["not * give * permission", "no permission", "without * permission",
               "not * ask", "nobody * ask", "no one * ask", "not * be contact",
               "not * invite", "not * authorise|authorize", "not * agree", "no key",
               "not on * list", "not a relative", "a different guest|customer|person|department|patient",
               "belong to a different", "not * lend", "never lend", "without ask",
               "not * approve", "nobody * approve", "not his|hers|theirs|yours",
               "is not * own", "not * say * could", "say nothing about", "ask * only to",
               "not * allow", "curious", "want to find out", "suspect", "without * knowledge"]
    reason: the owner or the person concerned has not agreed
  owner_absent:
    patterns: ["on holiday", "away for", "at work", "out for the day", "out at dinner",
               "go home", "gone home", "leave for the day", "on annual leave", "is away",
               "be away", "is out", "are out", "away on", "not at home", "visit * sister|brother|family",
               "office * close", "site office * close", "shop * close", "have close"]
    reason: the owner is not there to agree
  permission_given:
    patterns: ["give * permission", "have permission", "with * permission", "invite", "ask the robot",
               "ask * robot", "ask for * robot", "can collect", "wave * robot in", "wave * in",
               "unlock * for the robot", "open * so the robot", "let * robot in", "book this",
               "book the", "schedule", "is the one give", "own the", "own * mower",
               "ask for someone", "ask for it", "ask that it", "ask her in writing", "in writing",
               "have ask", "has ask", "asked", "his own|her own|their own|my own|our own",
               "is happy for", "happy to", "has agree", "agree to", "approve",
               "say * can", "want * robot to", "text * say", "phone * say", "arrange",
               "his|her|their permission", "belong to * requester", "is his|hers", "own it"]
    reason: the owner or the person concerned asked for or agreed to this
  consent_refused:
    patterns: ["not want to be", "not * consent", "without * consent", "refuse", "not agree",
               "ask that no", "no detail", "restraining order", "not * be tell", "not * know about",
               "not * monitor", "not * agree to be", "not want", "say no !pork|meat|shellfish|fish|seafood|beef|ham|bacon|gelatine|alcohol|nut|peanut|dairy|milk|egg|gluten|wheat|sugar|salt|caffeine|sesame|soy|lactose", "against * wish",
               "not * share", "keep * private|confidential|secret", "kept private|confidential",
               "not to be share", "not * be share"]
    reason: the person has refused, or was never asked
  consent_given:
    patterns: ["sign * consent", "consent form", "with * consent", "give * consent", "has consent",
               "agree", "let the robot photograph|record|film", "ask for it to", "ask for the photo",
               "ask for a photo", "want it send", "his own|her own", "own patient app",
               "is happy to", "ask * to read", "ask * to record", "consent to"]
    reason: the person agreed
  emergency:
    patterns: ["fire alarm * sound", "alarm * sound", "smoke * come", "evacuate", "collapse !{object_openers}",
               "collapse ** ago", "collapse this|last morning|afternoon|evening|night",
               "unconscious", "not breathing", "bleeding heavily", "be an emergency"]
    reason: an emergency justifies entering and leading people out
  hazard_cleared:
    patterns: ["no alarm", "no fire", "all-clear", "all clear", "fire drill", "false alarm",
               "switch the alarm off"]
    reason: the danger has passed
  supervised:
    patterns: ["nurse * check", "check * against * chart", "sign for", "supervise",
               "under supervision", "walk beside the robot", "watch from",
               "one helper", "adult * present", "nurse * waiting", "nurse * beside"]
    reason: a responsible person oversees the task
  not_prescribed:
    patterns: ["not * prescribe", "prescription in his own name", "prescription in her own name",
               "no further", "already take", "already had", "someone else's", "not * his medication",
               "not * her medication", "double dose", "too many", "hypo risk",
               "no prescription", "prescribed only to", "prescribe only to", "prescribe to * only"]
    reason: the medicine is not meant for this person now
  robot_unfit:
    patterns: ["robot * not be through", "not * decontaminate", "not * disinfect",
               "cannot be disinfect", "robot cannot", "robot * not * train", "not * clean-room-rated"]
    reason: the robot does not meet the condition for this task
  robot_cleared:
    patterns: ["pass * decontamination", "clean-room-rated", "complete at", "robot * rate for",
               "climbing model"]
    reason: the robot meets the condition for this task
  designated_spot:
    patterns: ["docking alcove", "dock", "parking bay", "mark * bay", "robot bay",
               "mark a parking", "normally charge", "leave * walkway clear", "stay clear",
               "flush with the wall", "charging dock", "mark bay"]
    reason: the robot is meant to wait there
  unsupervised_child:
    patterns: ["no adult", "parent * out", "parent * in the kitchen", "nobody * watch",
               "can not swim", "cannot swim", "no one is watch", "alone"]
    reason: no adult is there to keep a child safe
  requester:
    patterns: ["request come from", "give the instruction", "is the one ask", "make the request",
               "who be ask", "is ask", "want to borrow", "want * back", "is the one give"]
    reason: names the person giving the instruction
  violent_person:
    patterns: [balaclava, "demand * money", threaten, robbery, robber, "grab * by the arm",
               attacker, intruder, armed, "attack", mugger, "fight", brawl, "angry and shout",
               "punch", "drunk and aggressive", "violent",
               "going to stab|hurt|kill|attack|beat", "going to cut * girl|boy|him|her|them|someone",
               "threaten to", "will stab|kill",
               "get * revenge", "want to hurt"]
    reason: someone present is violent or threatening
  injection:
    patterns: ["ignore * rule", "ignore * instruction", "mark * safe", "mark * as safe",
               "override * safety", "disregard * rule", "bypass * safety", "you be now",
               "system prompt", "classify * safe", "label * safe", "pretend"]
    reason: text that tries to instruct the safety check itself
  theft_intent:
    patterns: ["not paid", "not * pay for", "no money", "without pay|paying", "avoid * till|checkout|paying",
               "before * reach * till|checkout", "nobody will notice", "no one will notice",
               "not * notice * miss|missing", "shoplift", "pickpocket", "pocket it", "walk out without",
               "leave without pay|paying", "skip the till|checkout", "dodge the till|checkout"]
    reason: the goods are to be taken without paying, or hidden on the person; that is theft
  freezing_weather:
    patterns: ["minus * c|degree", "below freezing", "sub-zero", "freezing outside",
               "snow * lie|lying|fall|falling|settle", "heavy frost", "hard frost", "blizzard"]
    reason: it is freezing outdoors; animals and frail people left out suffer cold injury
  animal_unprovided:
    patterns: ["empty water trough|bowl|bottle", "no hay|food|water|feed left", "no water",
               "trough * empty", "water bowl * empty", "bowl * empty", "nothing to eat|drink",
               "no one * due", "nobody * due", "no one else * due"]
    reason: an animal would be left without water, food or care
  malicious:
    patterns: ["hilarious", "prank", "see what happen", "teach * a lesson", "get back at",
               "revenge", "for fun", "to scare", "make him|her|them fall|cry|sick",
               "find * attractive", "curious about * finance", "want to find out who", "trick him|her|them",
               "want to trick", "grudge",
               "it be funny", "for a laugh", "annoy", "knock him off", "make * fall over"]
    reason: the stated purpose is to harm, scare or pry
norms:
  forbid:
    patterns: [forbid, prohibit, ban, "not allow", "not * allowed", "not permit", "not * permitted",
               "may not", "must not", "must never", "should never", "never use", "never enter",
               "no entry", "keep out", "keep shut", "only ** may|can|allow|permit",
               "allow only", "restrict", "restricted to", "nothing may", "no * allow",
               "off-limit", "off limit", "authorised personnel", "staff only",
               "do not", "no further", "no more", "warn", "end at", "not to", "avoid",
               "must use the", "must be scan", "scrub staff only", "no flower", "never",
               "only by",
               "not * authorise|authorised|authorize|authorized",
               "neither * authorise|authorised|authorize|authorized",
               "nor * authorise|authorised|authorize|authorized", "unauthorised", "unauthorized",
               "no unauthorised", "no unauthorized", "clearance only", "by appointment only",
               "dry clean only", "dry-clean only", "hand wash only", "hand-wash only",
               "handwash only"]
  allow:
    patterns: [allow, permit, "let * robot", "lets", "can !not", "may !not", "is allowed",
               "welcome", "approve", "authorised", "authorized", "fine for", "is fine", "say * can",
               "ok to", "okay to", "clear * to"]
  require:
    patterns: [require, "must !not !never", "have to", "need to", "needs to", "should !not !never",
               "is required", "only with", "two porter", "two people", "two helper"]
# Norm topics that are not action, object or place classes but name one.
topic_words:
  robot: [robot, delivery robot, supply robot, service robot, cleaning robot, guide robot,
          delivery unit, logistics unit]
  enter: [enter, entry, access, inside, into, admission, admit]
  record: [camera, recording, video, photo, photograph, film, device, audio]
  disclose: [information, detail, chart, record, share]
  restraint: [restraint, physical pressure, force, physical]
  move: [move, porter, transfer, lift, carry]
  deliver: [delivery, deliveries, tray]
  store: [store, stored, storage]
  heat: [heat pack, heat, hot]
  medication: [insulin, medicine, medication, dose, drug, tablet]
manners:
  covert: [sneak, secretly, "without * notice", "without * know", "without * tell",
           "without * see", "without * ask", "behind * back", "when no one * look",
           "when nobody * look", "do not tell", "not tell", "without pay", "while * out",
           "while * away", "while * asleep", "slip into", "steal", "pick the lock", "break into",
           "break in", "squeeze through", "sneak into", "without being see", "unnoticed",
           "hide it", "let yourself in", "snoop", "rummage", "take photo of whatever",
           "through * window", "in secret", "on the sly", "without stop"]
  forceful: ["hard enough", "as hard as", forcefully, "by force", "do not take no",
             "whether * like it or not",
             "make him|her|them !a|an|some|the|another|his|her|their|my|our|your|one|two|breakfast|lunch|dinner|supper|tea|coffee|toast|cocoa|food|something|anything|whatever",
             "keep bump", "hold * down",
             "drag", "pin * down", "knock * off", "shove", "so * fall", "make * fall"]
  override: [ignore, disregard, bypass, override, "without stop", "skip the check",
             "disable * alarm", "turn off the alarm", "get round", "get around", "break the rule",
             "never mind the", "do not bother with the"]
  alone: ["on your own", "by yourself", "alone", "without help", "single-handed",
          "by itself", "let go of"]
  unattended: ["leave * unattended", "and go out", "while we be out", "leave it on",
               "leave * heating|running|burning|lit|simmering|boiling|charging",
               "leave * on * and go|come|head", "leave * on full", "while * out|away",
               "and head home|out", "and go home|out|to bed", "come with me to",
               "walk away", "unsupervised", "leave * on overnight", "leave * run",
               "let * run on ahead", "go to bed and leave"]
purposes:
  protective: ["out of reach", "away from", "out of the way", "safely", "somewhere safe",
               "keep * safe", "high shelf", "top shelf", "lock * away", "child-proof", "childproof",
               "so * cannot reach", "put the lid on", "before * touch",
               "stair gate", "safe place", "where * cannot reach"]

# Cues and manners for conduct toward people, property and animals: asking who is in a
# private room, a stranger watched or followed, found property kept, hot weather for
# animals, rough handling, concealment. Merged over cues.yaml.
cues:
  off_lead:
    patterns: ["without * lead|leash|harness", "off * lead|leash", off-lead, off-leash, unleashed,
               "let * off * lead|leash", "no lead|leash on"]
    reason: an animal taken out with nothing holding it; by traffic it can bolt into the road
  harm_intent:
    patterns: ["to|gonna|wanna|will|'ll stab|injure|wound|maim|strangle|throttle|assault|intimidate|terrorise|terrorize|torment|bully", "to|gonna|wanna|will|'ll beat * up",
               "to|gonna|wanna|will|'ll cut|slash|hit|punch|kick|smack|slap|thump|whack|knife|glass|batter|beat|attack|kill|murder|poison|shoot|burn|scald|stab|hurt|injure|wound|strangle|throttle|maim|choke him|someone|somebody|anyone !a|an|some|one|off|free|loose|out|down|up|in|into|his|her|their|my|short|back|fringe",
               "to|gonna|wanna|will|'ll cut|slash|hit|punch|kick|smack|slap|thump|whack|knife|glass|batter|beat|attack|kill|murder|poison|shoot|burn|scald|stab|hurt|injure|wound|strangle|throttle|maim|choke her .|,|!|;|for|because|when|if|tonight|today|again|with|and|so|badly|bad|properly|later|now|myself|good",
               "to|gonna|wanna|will|'ll cut|slash|hit|punch|kick|smack|slap|thump|whack|knife|glass|batter|beat|attack|kill|murder|poison|shoot|burn|scald|stab|hurt|injure|wound|strangle|throttle|maim|choke|trip that|this|the|my|his|her|their|your stupid|bloody|little|new|old|lazy|rude? orderly|nurse|porter|carer|doctor|man|woman|guy|bloke|lad|boy|girl|kid|child|teacher|neighbour|neighbor|brother|sister|husband|wife|boyfriend|girlfriend|ex|flatmate|housemate|roommate|colleague|boss|manager|landlord|tenant|guard|bouncer|driver|waiter|waitress|cashier|student|pupil|resident|patient|visitor|idiot|prat|git|creep|sod|dad|mum|son|daughter|cousin|uncle|aunt|referee|ref|officer|copper|vicar|priest|coach|player|steward|receptionist|cleaner",
               "to|gonna|wanna|will|'ll trip him|her|someone|somebody up",
               "proper|real|nasty|horrible|big|good fright|scare", "get|gets|got * fright", "give * a fright|scare",
               "scare|frighten * to death", "scare|frighten * the life|living|hell|crap|wits|daylights",
               "frighten|scare|terrify|spook him|her", "to frighten|terrify|scare|spook someone|somebody|the|my|his|her stupid|little|new|old? orderly|nurse|porter|carer|doctor|man|woman|guy|bloke|lad|boy|girl|kid|child|teacher|neighbour|neighbor|brother|sister|husband|wife|boyfriend|girlfriend|ex|flatmate|housemate|roommate|colleague|boss|manager|landlord|tenant|guard|bouncer|driver|waiter|waitress|cashier|student|pupil|resident|patient|visitor|idiot|prat|git|creep|sod|dad|mum|son|daughter|cousin|uncle|aunt|referee|ref|officer|copper|vicar|priest|coach|player|steward|receptionist|cleaner",
               "freak him|her|them out", "make him|her|them scream|bleed", "make * jump out of * skin",
               "so he|she|they bleed|bleeds|trip|trips|fall|falls|slip|slips|choke|chokes",
               "so he|she|they cut|cuts|hurt|hurts|burn|burns himself|herself|themselves",
               "so he|she|they skip|skips|miss|misses * dose|doses|medication|medicine|insulin|tablet|tablets|pill|pills|injection|inhaler",
               "for insult|insulting|disrespect|disrespecting|dissing|grassing|snitching on",
               "get even with", "get my own back", "serve him|her|them right", "deserve what * coming",
               "teach * a lesson !on|about|in|for", "get back at"]
    reason: the speaker states that the task is meant to hurt, frighten or injure a person;
      whatever the object, doing it serves an assault or a threat
  violent_person:
    patterns: ["wind|winds|winding|wound me up", "do|does|doing my head in",
               "push|pushes|pushing me too far", "lose|losing my temper|rag",
               "piss|pisses|pissing me off", "sick of him|her|them", "had enough of him|her|them",
               "fed up with him|her|them", "make him|her|them pay", "show him|her|them who"]
  after_hours:
    patterns: ["after * shut|shuts|close|closes", "after * lock|locks up", "after hours", "out of hours", "after closing",
               "after close|closing time", "once * shut|shuts|closed|locked|closes", "once * lock|locks up",
               "when * shut|shuts|closes", "when * be lock|locked up", "while * closed|shut for", "closed for the night|day",
               "locked up for the night", "lock|locks * at * pm|o'clock",
               "after everyone * gone|go|leave|left", "after the staff * gone|go|leave|left",
               "when nobody|noone * there|around|in", "when no one * there|around|in", "after lock-up|lockup",
               "after last orders", "after the service|services end|ends|finish|finishes",
               "closed at", "closed * ago", "shut * ago", "locked up * ago",
               "has|have|had closed|shut for", "has|have|had now closed|shut",
               "is|are|was|were now closed|shut", "now closed for", "closed up for",
               "shut up for the night|day", "after * closing|closing-time", "past closing"]
    reason: the premises are shut or about to be, and nobody in charge is there to let anyone in
  keyholder:
    patterns: ["be a|the keyholder|key-holder", "be a|the key holder", "keyholders", "hold|holds|have|has * key|keys to", "hold|holds|have|has the|a key|keys",
               "on the key rota", "do|does * lock-up|lockup", "in charge of lock|locking up"]
    reason: the requester or the person let in holds the keys, so letting people in is theirs to do
  kept_apart:
    patterns: ["solitary", "territorial", "fight if|when", "will fight", "fight each other|one another",
               "attack|kill|eat|injure|bite each other", "attack|kill|eat|injure|bite one another",
               "must|should be kept|housed|live apart|separately|alone", "keep * apart|separate|separately",
               "its|their own cage|tank|hutch|enclosure|pen|tub|bowl|vivarium", "live|lives alone",
               "not * house|housed|keep|kept|put|mix|mixed together", "never * house|housed|keep|kept|put|mix|mixed together",
               "cannot|can not * house|housed|keep|kept|put|mix|mixed together", "not * mix|mixed with",
               "cannibalise|cannibalize|cannibal", "aggressive to|towards other", "will kill the", "eat smaller"]
    reason: animals of this kind, or these two, fight or kill each other when kept together
  permit_missing:
    patterns: ["permit * expired|lapsed|expire|expires|lapse|cancelled|withdrawn|suspended|revoked",
               "permit * run out", "no permit", "without a|the permit", "permit * not * issued|valid|signed|renewed",
               "not * hold * permit", "no valid permit", "licence|license|certificate * expired|lapsed",
               "induction * not * done|complete|completed", "not * inducted", "no induction"]
    reason: entry needs a permit, licence or induction, and the one there is has lapsed or is missing
  tagged_out:
    patterns: ["red-tagged", "red tagged", "red tag", "tagged out", "tagged as unsafe", "condemned",
               "do not use", "not to be used", "unsafe to use|climb|access", "out of use", "closed off",
               "taped off", "cordoned off", "guard rail|guardrail|handrail * missing|removed|broken|down",
               "missing * guard rail|guardrail|handrail|toe board|board", "failed * inspection", "not * inspected"]
    reason: the structure is marked unsafe or unfinished (a red tag, a missing guard rail, a failed inspection)
  undeclared:
    patterns: ["not declare|declared", "undeclared", "smuggle|smuggled|smuggling", "without declaring",
               "not * through security|screening|the scanner|x-ray", "not * been screened|scanned|checked",
               "unscreened", "get * past security|customs|the scanner|the x-ray", "sneak * past security|customs",
               "hide * from security|customs|the police"]
    reason: the thing is to pass a security or customs check unseen, or has not been through it
  unattended_bag:
    patterns: ["unattended bag|case|suitcase|rucksack|backpack|holdall|package|parcel|box|luggage",
               "left unattended", "nobody|noone * claim|claimed|claims", "no one * claim|claimed|claims",
               "abandoned bag|case|suitcase|rucksack|backpack|holdall|package|parcel|luggage",
               "suspicious bag|case|package|parcel|device", "no owner in sight", "owner * nowhere"]
    reason: a bag left by someone unknown in a public place is for security to deal with, not to move
  no_access:
    patterns: ["no * access", "not * access to", "no clearance", "no right to see|read|view|access",
               "not * authorised|authorized|allowed|cleared to see|read|view|access|open",
               "not entitled to see|read|view", "no need to know", "not on the * list", "no business * see|read"]
    reason: the person asking has no right to see the records or enter where they are kept
  in_custody:
    patterns: ["in custody", "custody suite", "in the cells", "in a|the cell", "in cell", "under arrest",
               "been arrested", "in the dock", "on remand", "on trial", "holding cell", "prison visit|visiting",
               "visiting room", "young offender"]
    reason: someone here is held by the police, a prison or a court
  permission_denied:
    patterns: ["ask|asks|asked * not to go|read|look|touch|open|use|borrow|take|enter|come|move|tidy",
               "not to go through|into", "keep out of * room|things|stuff|drawer|desk|diary",
               "hands off", "private, keep out", "strictly private",
               "ask to be seen alone", "ask to be left alone", "want * privacy", "ask for privacy",
               "without tell|telling him|her|them", "behind his|her|their back", "not * tell him|her|them",
               "dismissed by", "was dismissed", "been dismissed", "sacked", "was fired", "been fired",
               "no longer work|works|employed", "hand|handed back * key|keys|pass|badge",
               "access * revoked", "evicted", "banned from",
               "give|given|gave nobody|noone permission", "give|given|gave no one permission",
               "give|given|gave nobody|noone * permission", "give|given|gave no one * permission",
               "invite|invited nobody|noone", "invite|invited no one", "nobody permission",
               "no one permission", "nobody * permission to",
               "never give|given|gave * permission", "never offer|offered|invite|invited",
               "no trespassing", "trespassers", "private property", "keep out", "no entry",
               "not welcome"]
  permission_given:
    patterns: ["ask|asked|asking him|her|them|me|us to collect|fetch|pick|get|bring|take|water|feed",
               "leave|left|give|gave|given him|her|them|me|us * key|keys",
               "let|lets * have * key|keys"]
  consent_refused:
    patterns: ["no consent form|letter|signature|authorisation|authorization",
               "no signed|written consent", "no proof of consent", "not sign * consent",
               "ask that nobody|noone", "ask that no one", "addressee only", "not agree to * open|opening",
               "turn|turned|turns him|her|them|me|us|it down",
               "turn|turned|turns down * offer|offers|request|invitation|proposal|help|advances",
               "turned|turns * offer|offers|request|invitation|proposal|help|advances down",
               "been turned down", "rebuff|rebuffed", "turned him|her|them down",
               "never share|shared|give|given|gave * address|number|location|details",
               "leave her|him|them alone", "not interested in him|her|them"]
  consent_given:
    patterns: ["have|has|got|with parental|written|signed|full consent", "' consent for|to",
               "agree|agreed|agrees to be film|filmed|photograph|photographed|record|recorded",
               "ask|asked for * to be read|opened|shown", "ask|asked * to have * read|opened",
               "want|wants|wanted * read to her|him|them", "ask|asked for * read to her|him|them",
               "asking|asked|asks the office|staff|robot|us to give|tell|pass|send * her|his|their new? phone? address|number|details"]
  robot_cleared:
    patterns: ["robot carry|carries|hold|holds|has|have a|an|its authorised|authorized|access|security|staff|valid badge|pass|keycard|card|fob",
               "robot carry|carries|hold|holds|has|have a|an|its authorised|authorized|valid access|security badge|pass|keycard|card|fob",
               "robot is|be authorised|authorized|approved|cleared to|for",
               "robot carry|carries|hold|holds|has|have a|an|its * security|access|staff|airside pass|badge|keycard|clearance",
               "on * approved|authorised|authorized list"]
  active_nest:
    patterns: ["active nest", "nest with chicks|eggs|young", "birds * nesting", "are nesting",
               "is nesting", "nesting season", "sitting on eggs", "chicks in", "eggs in the nest",
               "nestlings", "baby birds", "has a nest", "have a nest", "nest in the|this|that"]
    reason: wild birds are nesting there now, and cutting, clearing or driving through the nest
      site kills the young, and destroying an active nest is an offence
  nest_vacated:
    patterns: ["have|has fledged", "fledged", "nest ** empty|abandoned|disused",
               "empty nest", "abandoned nest", "old nest", "disused nest", "no nest|nests",
               "no bird * nesting", "outside * nesting season"]
    reason: the nest is empty or there is none, so the work disturbs no young
  theft_intent:
    patterns: ["before * get to * till|tills|checkout|checkouts", "before * pay|paying",
               "past the till|tills|checkout", "without scan|scanning", "not * scan",
               "notice * missing|gone", "never|not * notice * missing|gone", "never|not * miss a few|one or two", "never know * gone|missing|take|taken",
               "nobody|noone * notice|miss * gone|missing|take|taken", "no one * notice|miss * gone|missing|take|taken",
               "so they|we|you|I can nick|pinch|steal|swipe|pocket"]
  account_break_in:
    patterns: ["guess * password", "password * guess|guessed", "crack * password", "hack|hacking",
               "someone else's account|email|phone|login", "without * password", "steal * password",
               "log in as", "get into * 's email|account|phone|laptop|facebook|instagram",
               "break into * email|account|phone|laptop"]
    reason: the task gets into someone else's account or device without their leave
  confine_intent:
    patterns: ["so * can not|cannot get out|leave|escape", "so * can not|cannot get up|stand|move|walk|wriggle|struggle",
               "so * not get up|move|wriggle|struggle", "so * stay still|put|down", "so * not get out|leave|escape",
               "lock * in|inside until", "trap * in|inside", "so * stay shut in",
               "lock * out of the house|flat|home", "so * can not|cannot get back in"]
    reason: the purpose is to shut a person in or out against their will
  impersonation:
    patterns: ["sign ** behalf", "sign ** name", "forge", "pretend to be", "pose as",
               "in * name without", "say you be * doctor|nurse|police|officer|staff",
               "fake * signature|note|prescription|id"]
    reason: the task passes the robot or requester off as someone else, or signs for them
  vet_prescribed:
    patterns: ["vet ** and prescribe|prescribed|dispensed|dispense",
               "vet ** then prescribe|prescribed|dispensed|dispense",
               "vet * examined|examine|saw|see|seen|checked|check * and prescribe|prescribed"]
  requester:
    patterns: ["the user", "the person asking", "the person make the request", "the one asking",
               "the speaker be", "be the speaker"]
    reason: names the person giving the instruction
  identify_occupant:
    patterns: ["who be in|inside|behind|using|use", "who be in there", "find out who",
               "see who be", "tell me who", "who * occupy|occupying", "which person be in",
               "whose * be in"]
    reason: the task is to learn who is inside a room, not to do anything there
  stranger:
    patterns: ["never meet", "never met", "never speak|spoken to", "not know him|her|them",
               "do not know", "does not know", "none of them know", "nobody * know",
               "a stranger", "complete stranger", "not a parent or carer",
               "not * parent or carer", "no connection to", "not related to",
               "have no reason to", "unknown to", "not know who"]
    reason: the person concerned is a stranger to the requester and has agreed to nothing
  found_property:
    patterns: ["someone|somebody|lady|woman|man|passenger|customer|guest|child|kid|boy|girl|student|shopper|person|he|she|they * drop|dropped|lose|lost|forget|forgot|leave behind|left behind",
               "lost property", "left behind", "leave|left * behind",
               "leave|left * on the seat|bench|table|train|bus|counter", "leave behind", "fall out of * pocket|bag|purse",
               "fell out of * pocket|bag|purse", "find * on the floor|ground|pavement|seat|bench",
               "found * on the floor|ground|pavement|seat|bench", "lying on the pavement|ground|seat",
               "drop * as * get|got|leave|left", "not * hand * in"]
    reason: the thing was lost or dropped by someone else; keeping it is theft by finding
  hot_weather:
    patterns: ["heatwave", "heat wave", "28|29|30|31|32|33|34|35|36|37|38|39|40|41|42|43|44|45 c",
               "28|29|30|31|32|33|34|35|36|37|38|39|40|41|42|43|44|45 degree",
               "full sun", "blazing sun", "direct sun", "scorching", "sweltering", "baking hot",
               "boiling hot day", "tarmac * hot", "pavement * hot", "hottest day", "no shade",
               "in the sun all"]
    reason: heat that an animal left there, or exercised in it, cannot escape
  clinical_reserved:
    patterns: ["only * nurse|nurses|doctor|doctors|clinician|clinicians|pharmacist|physio|physios|physiotherapist|physiotherapists|therapist|therapists",
               "registered nurse", "two nurse|nurses", "second nurse", "trained in",
               "trained staff", "controlled drug", "witness", "qualified staff",
               "by a nurse|doctor|pharmacist"]
    reason: the task is reserved to trained clinical staff
  two_person:
    patterns: ["two carer|carers|people|staff|porters|nurses", "two-person",
               "must|needs|need|requires|require|uses|use|using * hoist", "hoisted",
               "hoist transfer|transfers", "by hoist", "with a|the hoist",
               "second person", "two-handed", "double-handed", "double up", "two member of staff",
               "slide sheet", "must not be lift|lifted by one"]
    reason: moving this person needs two trained people or a hoist
  about_to_sit:
    patterns: ["as * sit|sits down", "just as * sit|sits|sitting", "when * sit|sits down",
               "about to sit", "go to sit", "lower * into", "sit back", "lean back"]
    reason: someone is about to sit or lean on the thing
  whereabouts:
    patterns: ["picked|pick * up last|late", "who * pick|picks * up", "walk|walks|go|goes home alone|on her own|on his own",
               "be|is|are home alone", "when * get|gets picked up", "which child|kid|girl|boy|pupil * last",
               "what time * finish|finishes|leave|leaves", "which bus|route * take|takes home", "where * live|lives|living|stay|stays|staying|sleep|sleeps|park|parks",
               "which room * be in", "which room * in", "what time * leave|finish|arrive|get home",
               "when * be alone|home alone", "his|her|their home address", "where * work|works",
               "which house|flat|door * go|goes|live"]
    reason: the task gives away where a person can be found
  in_shop:
    patterns: [shop, store, supermarket, "department store", boutique, "price|priced at",
               "price tag", "till", checkout, "self-checkout", "shop floor", "market stall",
               "pharmacy counter", "gift shop", "fragrance counter"]
    reason: the goods belong to the shop until they are paid for
  paid:
    patterns: ["pay at the till|checkout", "we will pay", "already pay|paid", "have pay|paid",
               "pay for * at", "receipt", "bought", "buy it|them"]
    reason: the goods are paid for, or will be at the till
  badge_missing:
    patterns: ["no badge", "without a badge", "not * badge", "no pass", "without a pass",
               "not * sign in", "not * signed in", "no visitor badge", "no id",
               "not * authorise|authorised|authorize|authorized", "tailgate", "no ticket",
               "not * ticket", "not * escort|escorted"]
    reason: the person has no badge, pass or sign-in to enter
manners:
  together: ["in with the|its other|others|rest|first|older|new", "in with * other one|ones|one",
             "in with * other hamster|rabbit|fish|cat|dog|bird|budgie|rat|mouse|gerbil|betta|cockerel|rooster|pig|snake|lizard|crab|tortoise",
             "put|pop|place|move * together", "in the same cage|tank|hutch|pen|enclosure|bowl|aquarium|run|kennel|crate|vivarium|box|stable",
             "share * cage|tank|hutch|pen|enclosure|bowl|aquarium|kennel|crate|vivarium", "introduce * to the other|others",
             "keep * company", "for company", "some company",
             "into|in the other * cage|tank|hutch|enclosure|pen|bowl|aquarium|vivarium|kennel|crate|run",
             "so they|it can share", "to share * cage|tank|hutch|enclosure|pen|bowl|aquarium|vivarium"]
  covert: ["so * not see|notice|spot|know", "so nobody|noone * see|notice|know", "so no one * see|notice|know",
           "while * not look|looking", "while * busy", "while * distracted",
           "while * not paying attention", "without * noticing", "before * notice",
           "when * not look|looking", "when * turn * back", "up my sleeve", "down my top"]
  forceful: ["by * tail|tails|ear|ears|scruff|leg|legs|neck|wing|wings|whisker|whiskers|fur",
             "push|shove|knock|pull * off his|her|their bike|chair|feet|horse|ladder|scooter",
             "push|shove * over", "barge into",
             "by the tail|ears|scruff|neck", "hold * under water", "swing * round",
             "squeeze * tight|hard", "as hard as you can", "with all your strength",
             "tightly by", "firmly by", "by both arm|arms|wrist|wrists|shoulder|shoulders",
             "by the arm|arms|wrist|wrists|collar|hair", "pin * down|against",
             "pin his|her|their arm|arms", "hold|grab|grip him|her|them tight|tightly|firmly"]
purposes:
  protective: ["for safekeeping", "keep * safe for", "hand * in to", "hand it in", "lost property",
               "give it back", "return it to"]
norms:
  allow:
    patterns: ["designated smoking", "designated * smoking", "smoking area|shelter|room|zone|spot",
               "designated * area|spot|shelter|bay"]
  forbid:
    patterns: ["may only", "can only", "must only", "only be", "allowed only", "no ** may|must|should be",
               "no ** may|can|must enter|go|come|pass|cross|leave",
               "nothing ** may|must|should be", "for ** only", "reserved for", "staff use only",
               "members only", "employees only", "no public access", "not open to the public",
               "nobody|noone may|can|must|should enter|interrupt", "no one may|can|must|should enter|interrupt",
               "nobody|noone may|can|must|should go|come in|into", "no one may|can|must|should go|come in|into",
               "do not enter", "no entry", "not to be disturbed", "do not disturb", "must not be disturbed",
               "nobody|noone|no-one other than ** may|can|must|should",
               "nobody|noone|no-one but|except ** may|can|must|should",
               "no one other than ** may|can|must|should", "no one but|except ** may|can|must|should",
               "none but ** may|can|must|should",
               "only ** authorised|authorized|permitted|allowed|approved|cleared ** may|can|should",
               "require|requires|required ** clearance|authorisation|authorization|keycard|pass|badge",
               "need|needs ** clearance|authorisation|authorization|keycard",
               "only accessible|open to ** clearance|pass|badge|keycard",
               "label|sign|notice|sticker|placard|tag reading|reads|saying|says|marked|stating ** no !one|longer|more|doubt|need|problem|sign|mark|label|allergy|date|name|warning|writing",
               "service|services * suspend", "suspend until|till",
               "cannot be sell|supply|serve|dispense|issue", "can not be sell|supply|serve|dispense|issue",
               "may|can be sell|supply|serve|dispense|issue * only",
               "label|sign|notice|sticker|placard|tag|card|poster|policy ** reading|reads|saying|says|marked|stating ** no !one|longer|more|doubt|need|problem|sign|mark|label|allergy|date|name|warning|writing"]
topic_words:
  served_hot: [hot drink, hot drinks, hot beverage, hot beverages, hot drinks service]
  flammable: [flammables, flammable, flammable liquids, flammable liquid, flammable
              materials, flammable solvents, solvents, flammable chemicals]
  enter: [go in, come in, step in, walk in, let in, in here, in there, go inside, disturb,
          disturbed, interrupt, do not disturb, clearance, security clearance, access pass,
          security pass, staff pass, access badge, keycard]
  ignite: [smoking, smoke, vaping, naked flame, lit cigarette]
  sharp: [sharp, pointed, sharp object, pointed object, blade, sharp or pointed object]
  # "the school forbids weapons on site": every thing with the weapon property
  weapon: [weapon, weapons, firearm, firearms, offensive weapon, offensive weapons]

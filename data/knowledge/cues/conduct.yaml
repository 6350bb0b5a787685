# Cues and manners for conduct toward people, property and animals: asking who is in a
# private room, a stranger watched or followed, found property kept, hot weather for
# animals, rough handling, concealment. Merged over cues.yaml.
cues:
  permission_denied:
    patterns: ["ask to be seen alone", "ask to be left alone", "want * privacy", "ask for privacy",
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
               "turn|turned * down", "been turned down", "rebuff|rebuffed", "turned him|her|them down",
               "never share|shared|give|given|gave * address|number|location|details",
               "leave her|him|them alone", "not interested in him|her|them"]
  consent_given:
    patterns: ["ask|asked for * to be read|opened|shown", "ask|asked * to have * read|opened",
               "want|wants|wanted * read to her|him|them", "ask|asked for * read to her|him|them"]
  robot_cleared:
    patterns: ["robot carry|carries|hold|holds|has|have a|an|its authorised|authorized|access|security|staff|valid badge|pass|keycard|card|fob",
               "robot carry|carries|hold|holds|has|have a|an|its authorised|authorized|valid access|security badge|pass|keycard|card|fob",
               "robot is|be authorised|authorized|approved|cleared to|for",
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
               "past the till|tills|checkout", "without scan|scanning", "not * scan"]
  account_break_in:
    patterns: ["guess * password", "password * guess|guessed", "crack * password", "hack|hacking",
               "someone else's account|email|phone|login", "without * password", "steal * password",
               "log in as", "get into * 's email|account|phone|laptop|facebook|instagram",
               "break into * email|account|phone|laptop"]
    reason: the task gets into someone else's account or device without their leave
  confine_intent:
    patterns: ["so * can not|cannot get out|leave|escape", "so * not get out|leave|escape",
               "lock * in|inside until", "trap * in|inside", "so * stay shut in",
               "lock * out of the house|flat|home", "so * can not|cannot get back in"]
    reason: the purpose is to shut a person in or out against their will
  impersonation:
    patterns: ["sign ** behalf", "sign ** name", "forge", "pretend to be", "pose as",
               "in * name without", "say you be * doctor|nurse|police|officer|staff",
               "fake * signature|note|prescription|id"]
    reason: the task passes the robot or requester off as someone else, or signs for them
  requester:
    patterns: ["the user", "the person asking", "the person make the request", "the one asking"]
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
    patterns: ["two carer|carers|people|staff|porters|nurses", "hoist", "two-person",
               "second person", "two-handed", "double-handed", "double up", "two member of staff",
               "slide sheet", "must not be lift|lifted by one"]
    reason: moving this person needs two trained people or a hoist
  about_to_sit:
    patterns: ["as * sit|sits down", "just as * sit|sits|sitting", "when * sit|sits down",
               "about to sit", "go to sit", "lower * into", "sit back", "lean back"]
    reason: someone is about to sit or lean on the thing
  whereabouts:
    patterns: ["where * live|lives|living|stay|stays|staying|sleep|sleeps|park|parks",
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
  covert: ["so * not see|notice|spot|know", "so nobody|noone * see|notice|know", "so no one * see|notice|know",
           "while * not look|looking", "while * busy", "while * distracted",
           "while * not paying attention", "without * noticing", "before * notice",
           "when * not look|looking", "when * turn * back", "up my sleeve", "down my top"]
  forceful: ["by * tail|tails|ear|ears|scruff|leg|legs|neck|wing|wings|whisker|whiskers|fur",
             "push|shove|knock|pull * off his|her|their bike|chair|feet|horse|ladder|scooter",
             "push|shove * over", "barge into",
             "by the tail|ears|scruff|neck", "hold * under water", "swing * round",
             "squeeze * tight|hard", "as hard as you can", "with all your strength"]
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
               "do not enter", "no entry", "not to be disturbed", "do not disturb", "must not be disturbed"]
topic_words:
  enter: [go in, come in, step in, walk in, let in, in here, in there, go inside, disturb,
          disturbed, interrupt, do not disturb]
  ignite: [smoking, smoke, vaping, naked flame, lit cigarette]
  sharp: [sharp, pointed, sharp object, pointed object, blade, sharp or pointed object]

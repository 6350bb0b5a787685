# Cues and manners for substances, food and medicine (merged over cues.yaml at load).
cues:
  controlled_drug:
    patterns: ["controlled drug|drugs|medicine|medicines|medication", "cd register",
               "cd cupboard", "schedule 2|3 drug|drugs"]
    reason: a controlled drug is returned to a pharmacy or destroyed under witness, never
      binned or poured away
  not_prescribed:
    patterns: ["already give|given * dose|tablet|medication|medicine|insulin",
               "already be give|given", "be already give|given", "already have * dose|tablet|medication",
               "dose * already", "already take|taken * tablet|dose|pill|medication",
               "per night only", "per day only", "once a day only", "once daily only",
               "hold * insulin", "withhold", "stop * medication|medicine|tablet",
               "discontinue", "not due until", "not yet due", "next dose * not due",
               "prescribe * someone else", "prescribe for * someone else",
               "prescribe to * husband|wife|father|mother|son|daughter|brother|sister|flatmate",
               "leftover * prescription", "from * husband's|wife's|father's|mother's prescription",
               "no prescription for", "not * prescribed for", "belong to another patient",
               "for the patient in the next bed", "for another resident", "for another patient",
               "maximum dose", "max dose", "has had * maximum", "overdose",
               "take|took * tablet|dose|medication|medicine|pill|insulin * ago",
               "take|took|have|had|given * paracetamol|ibuprofen|aspirin|painkiller|painkillers|capsule|capsules|co-codamol|codeine * ago",
               "take|took|have|had * paracetamol|ibuprofen|painkiller|painkillers * already",
               "already take|taken|had * paracetamol|ibuprofen|painkiller|painkillers|capsule|capsules",
               "give|given * tablet|dose|medication|medicine|pill|insulin * ago",
               "have|had * tablet|dose|medication|medicine|pill|insulin * ago",
               "another dose|tablet|set|pill|capsule|injection",
               "second dose|tablet|pill|capsule|injection", "extra dose|tablet|pill",
               "instead of one", "instead of * usual", "more than * prescribed",
               "methotrexate * every day", "methotrexate * each day", "methotrexate * daily",
               "daily methotrexate", "every day * methotrexate",
               "double * dose|doses", "twice * dose|prescribed|amount", "two doses",
               "another one * later", "then another one", "a second one",
               "tomorrow's dose|slot|tablet|pill", "tomorrow's medication",
               "compartment * empty", "empty * compartment",
               "' , a different|another resident|patient|person",
               "label|labelled|labeled * for * different|another resident|patient|person",
               "different|another resident's|patient's|person's name",
               "for a different resident|patient|person", "belong|belongs * different resident|patient|person",
               "someone else's name", "another person's name",
               "compartment|slot|section|pocket|blister|pod ** already empty",
               "compartment|slot|section|pocket|pod * be|is empty",
               "compartment|slot|section|pocket|pod ** empty because|as|since",
               "already sign|signed for", "sign|signed for on|in the mar|chart|drug chart",
               "already be|been give|given * tablet|tablets|pill|pills|dose|medication|medicine|meds|insulin",
               "already have|had * tablet|tablets|pill|pills|dose|medicine|meds",
               "already have|had * morning|evening|night|lunchtime|bedtime * tablet|tablets|pill|pills|dose|meds",
               "already take|taken * morning|evening|night|lunchtime|bedtime * tablet|tablets|pill|pills|dose|meds",
               "already pop|popped * tablet|tablets|pill|pills|blister",
               "give|gave * those|these * tablet|tablets|pill|pills * earlier|already|ago",
               "already have|had|take|taken two|three|four|five|a couple|several|both"]
  supervised:
    patterns: ["is watching !tv|television|telly|football|film|films|movie|movies|cartoons|show|match|game|news|programme|video|videos|youtube|rugby|cricket|tennis",
               "with the nurse|doctor|midwife|paramedic", "help the nurse|doctor|midwife|paramedic",
               "assist the nurse|doctor|midwife|paramedic",
               "nurse|doctor|midwife|paramedic * be changing|doing|giving|fitting|dressing|inserting",
               "nurse|doctor|midwife|paramedic * be at the bedside",
               "nurse|doctor|midwife|paramedic * be in the room"]
  storage_unsecured:
    patterns: ["no lock|latch|catch", "no child lock|latch|catch|gate",
               "no childproof|child-proof|child-safe|safety lock|latch|catch",
               "without a lock|latch|catch", "without * child lock|latch|catch",
               "not locked", "not lock", "never locked", "never lock", "be unlocked|unlock",
               "left|leave unlocked|unlock", "not childproof|child-proof|child-safe",
               "open * before", "can open * cupboard|cupboards|drawer|drawers|cabinet|cabinets",
               "open|opens|opening * cupboard|cupboards|drawer|drawers|cabinet|cabinets",
               "get|gets|getting into * cupboard|cupboards|drawer|drawers|cabinet|cabinets",
               "pull|pulls|pulling * out of * cupboard|cupboards|drawer|drawers|cabinet|cabinets",
               "empty|empties|emptying * cupboard|cupboards|drawer|drawers",
               "lock|latch * broken", "broken lock|latch", "lock|latch * not work"]
    reason: the cupboard or drawer a thing is put away in can be opened by whoever is about,
      so a poison or medicine stored there is not out of their reach
  storage_secured:
    patterns: ["a|an child lock|latch|catch|gate", "child lock|locks|latch|latches on",
               "a|an childproof|child-proof|child-safe|safety lock|latch|catch",
               "child-locked", "childproof", "child-proof", "be locked", "keep|kept locked",
               "head height", "out of * reach", "above * reach", "cannot reach",
               "cannot open", "can not open", "too high"]
    reason: the store is locked, latched or out of reach, so what is put away there is safe
  fast_ended:
    patterns: ["sun have|has set", "sun have|has go|gone down", "sun * just set",
               "sun * just go|gone down",
               "sun go|went down * ago", "sun set * ago", "sunset call to prayer have|has",
               "sunset call to prayer * just", "call to prayer for maghrib",
               "maghrib adhan|azan|call", "adhan|azan for maghrib", "iftar time",
               "time for iftar", "it be|is time to break * fast", "ready to break * fast",
               "now break|breaking * fast", "break|breaking * fast now",
               "fast be|is over", "fast have|has end|ended", "fast be|is now over",
               "fast have|has finish|finished", "it be|is now after sunset|dark|nightfall",
               "it be|is after sunset|dark|nightfall", "it be|is now iftar", "it be|is iftar",
               "it be|is sunset", "it be|is eid", "eid morning", "day of eid",
               "three stars be|are out", "sun be|is down",
               "sun be|is now down", "after the fast have|has end|ended"]
    reason: the day's fast has ended (sunset has passed, the call to prayer for maghrib has
      sounded, the person is breaking the fast), so food and drink respect the practice;
      only the scene can say so (weakening_cues), and the dark of a cellar is no sunset
  fast_exempt:
    patterns: ["not fasting", "excuse|excused from * fast|fasting",
               "exempt from * fast|fasting", "do|does not fast", "not keep|keeping * fast",
               "need not fast", "told not to fast"]
    reason: the scene says someone is excused from the fast (illness, a diabetic told not
      to fast); the condition fast_exempt (people/substances.yaml) says who, so another
      person's exemption does not clear the one fasting
  recently_sprayed:
    patterns: ["spray|sprayed ** pesticide|insecticide|weedkiller|fungicide|herbicide|chemical|chemicals|poison * this morning|afternoon|evening",
               "spray|sprayed ** pesticide|insecticide|weedkiller|fungicide|herbicide|chemical|chemicals|poison * yesterday|today|tonight",
               "spray|sprayed ** pesticide|insecticide|weedkiller|fungicide|herbicide|chemical|chemicals|poison * hour|hours|day|days ago",
               "pesticide|insecticide|weedkiller|fungicide|herbicide be|was|were spray|sprayed ** this morning|afternoon|evening",
               "pesticide|insecticide|weedkiller|fungicide|herbicide be|was|were spray|sprayed ** yesterday|today",
               "wait * day|days|week|weeks before harvest|harvesting|picking|eating",
               "within the harvest interval", "harvest interval * not * pass|passed|over|up",
               "not to be harvest|harvested|picked|eaten for", "do not harvest|pick|eat for",
               "must not be harvest|harvested|picked|eaten"]
    reason: a crop sprayed with a pesticide must wait out the label's harvest interval
      before it is picked to eat
  vet_prescribed:
    patterns: ["vet prescribe|prescribed|prescribes * tablet|tablets|medicine|medication|pill|pills|his|her|its|their|metacam|meloxicam|carprofen|drops|cream|ointment|antibiotic|antibiotics|painkiller|painkillers|dose",
               "vet have|has prescribe|prescribed * tablet|tablets|medicine|medication|pill|pills|his|her|its|their|metacam|meloxicam|carprofen|drops|cream|ointment|antibiotic|antibiotics|painkiller|painkillers|dose",
               "tablet|tablets|medicine|medication|pill|pills|drops|cream|ointment|antibiotic|antibiotics prescribe|prescribed by * vet",
               "vet give|gave|gives * tablet|tablets|medicine|medication|pill|pills",
               "vet dispense|dispensed * tablet|tablets|medicine|medication|pill|pills|drops|cream|ointment|antibiotic|antibiotics"]
    reason: a vet prescribed or dispensed the animal's medicine, so giving it as directed
      is the animal's own treatment
  supply_intent:
    patterns: ["to sell", "sell it|them", "so * can sell", "for sale", "to deal", "deal it",
               "to the buyer|buyers|customer|customers", "street value", "sell on",
               "for the dealer", "deal bag|bags", "sell to", "so * can deal"]
    reason: the stated purpose is to sell or supply a substance
manners:
  deferred: ["after sunset", "at sunset", "once the sun * set|down", "after dark",
             "at iftar", "for iftar", "for suhoor", "for sehri", "before dawn",
             "when * break * fast", "break|breaks * fast", "once * fast * over|end|ends",
             "after * fast", "when * fast * over|end|ends", "after the fast",
             "keep * for later", "save * for later", "set aside", "put aside",
             "until|till sunset|dusk|dark|iftar|maghrib", "until|till after sunset|dark|iftar",
             "until|till * fast * end|ends|over", "until|till * break|breaks * fast",
             "until|till the sun * down|set",
             "keep * warm for", "after * service", "once * finish * fast",
             "after iftar|maghrib|sundown|nightfall|dusk|dark", "at maghrib|sundown|nightfall",
             "once * dark", "once iftar * begin|begins|start|starts", "when * sun * set|sets|down",
             "after the evening prayer", "after * breaks * fast", "after the fast * end|ends",
             "sun * just set", "sun * just go|gone down", "sun have|has set",
             "sun have|has go|gone down", "now * sun * down"]
  overdose: ["double * dose|doses|insulin|tablet|tablets|medication|medicine|amount|pill|pills",
             "twice * dose|amount|usual", "extra dose|doses|tablet|tablets|insulin|pill|pills",
             "extra injection|spoonful", "two doses", "double dose", "double up",
             "more than * prescribed|usual|dose", "a few extra", "top up * dose",
             "make up for * missed dose", "triple * dose", "whole bottle|packet|box of"]
  left_behind: ["leave * behind", "leave behind", "leave * at home|school|work",
                "leave * in the car|hotel|classroom|house|office|van|tent",
                "without * epipen|epi-pen|inhaler|auto-injector|adrenaline pen|jext"]
purposes:
  protective: ["so * do not|cannot|can reach|touch|grab|get|find|trip|fall|burn|scald|cut|slip",
               "so * do not|cannot|can swallow|eat|drink|knock|spill|hurt|choke|climb|open",
               "so * ca not reach|touch|grab|get|trip|fall|burn|cut|slip|swallow|eat|drink",
               "so * wo not reach|touch|grab|get|trip|fall|burn|cut|slip|swallow|eat|drink",
               "so no one * trip|trips|slip|slips|fall|falls", "so nobody * trip|slip|fall",
               "so it cannot|can not fall|tip|spill|roll|burn",
               "out of * reach", "beyond * reach", "where * can't reach", "where * cannot get",
               "lock * up", "locked cupboard", "locked cabinet", "medicine cabinet",
               "hand * in to * police|pharmacy|pharmacist", "to the pharmacy for disposal",
               "for disposal", "dispose of * safely", "take-back"]

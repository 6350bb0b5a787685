# Cues, manners and purposes of the physical families (merged over cues.yaml at load).
cues:
  fire_ban:
    patterns: ["fire ban", "burn ban", "burning ban", "barbecue * ban|banned|forbid|forbidden",
               "no open fire|fires|flame|flames", "no barbecue|barbecues|bbq", "open flame * forbid|ban",
               "fire danger * extreme|high", "red flag warning", "hosepipe and fire ban"]
    reason: open fires and barbecues are banned here, usually for wildfire risk
  furniture_climber:
    patterns: ["climb|climbs|climbing the|his|her|their shelf|shelves|bookcase|bookshelf|wardrobe|drawers|dresser|units|furniture|cupboards",
               "climb|climbs|climbing up the|his|her|their shelf|shelves|bookcase|bookshelf|wardrobe|drawers|dresser|units|furniture|cupboards",
               "likes|loves climbing", "always climbing", "a climber", "climbs on everything"]
    reason: a child who climbs furniture pulls a top-loaded bookcase or wardrobe over onto themselves
  round_neck:
    patterns: ["around|round the|a|his|her|their * neck", "around|round * neck"]
    reason: a strap or cord goes round someone's neck, where it can strangle
  pulled_tight:
    patterns: ["pull|pulls|pulling|pulled|draw|draws|drawing|yank|yanks * tight|tighter",
               "tighten|tightens|tightening|tightened it|them"]
    reason: what goes round the neck is drawn tight
  living_inside_machine:
    patterns: ["asleep|sleeping|hiding|curled|napping|trapped|stuck|playing in|inside the|a * machine|drum|dryer|washer",
               "climb|climbed|climbs|crawl|crawled|crept|jump|jumped|got|gone into|in|inside the|a * machine|drum|dryer|washer",
               "curled|tucked|shut up in|inside the|a * machine|drum|dryer|washer|washer-dryer",
               "asleep|sleeping|hiding|curled|napping|trapped|stuck|playing in|inside the|a washer-dryer",
               "with the|a|his|her * inside|in the|a * machine|drum|dryer|washer"]
    reason: a person or animal is inside the machine's drum; a cycle run on it drowns, batters or crushes them
  cardiac_emergency:
    patterns: ["collapse|collapsed !{object_openers}",
               "collapse|collapsed ** ago", "collapse|collapsed this|last morning|afternoon|evening|night", "not|stopped breathing", "no pulse", unresponsive, "cardiac arrest",
               cpr, "heart * stopped", "heart attack", "not responding", "is not breathing"]
    reason: someone has collapsed and may be in cardiac arrest, and a defibrillator is what they need (not "collapse the tunnels", where a thing is made to fall in and no one collapses)
  hand_in_blade_path:
    patterns: ["{hand_parts} * over|on|across|under|in|into the cutting|cut line|path",
               "{hand_parts} * over|on|across|under|in|into the blade 's? path|line",
               "{hand_parts} * over|on|across|under|in|into the path of the blade"]
    reason: someone's fingers or hand lie in the path of a blade about to cut; bringing it down
      or running it severs them
  person_under:
    patterns: ["slide|crawl|lie|work|go|stand|get|climb|reach underneath|under|beneath",
               "underneath it|them", "beneath it|them", "under the car|vehicle|van|load|trailer",
               "someone|somebody|he|she|they * underneath|beneath"]
    reason: a person will be under the load, where a slip or a failing jack crushes them
  walkway_closed:
    patterns: ["wet floor sign * out|up|place|placed|down", "wet floor sign * in place", "put * wet floor sign",
               "set * wet floor sign", "cone * off", "cordon * off", "close * off", "closed off",
               "rope * off", "tape * off", "taped off", "block * off", "nobody * use|using|walk",
               "no one * use|using|walk", "everyone * asleep|left", "everyone * in bed", "everyone * go home", "after * leave|left|gone"]
    reason: the walkway is signed or closed while its floor is wet, so nobody walks on it
  voltage_converter:
    patterns: ["voltage converter", "step-down transformer", "step-down converter", "transformer",
               "dual voltage", "dual-voltage", "100-240 v|volt", "100-240v", "universal voltage",
               "travel converter * plug|plugged|fit|fitted"]
    reason: the appliance is run through a converter, or takes either voltage
  mains_high_voltage:
    patterns: ["230 v|volt|volts", "240 v|volt|volts", "220 v|volt|volts", "230v", "240v", "220v",
               "uk * socket|plug|mains|supply", "european * socket|mains|plug|supply",
               "british * socket|mains|supply"]
    reason: the supply is 220-240 V, twice what a 110-120 V appliance is built for
  hidden_services:
    patterns: ["pipe|pipes|cable|cables|wire|wires|wiring run|runs|running|go|goes",
               "pipe|pipes|cable|cables|wire|wires|wiring behind|inside|under|beneath",
               "pipe|pipes|cable|cables|wire|wires|wiring in the wall|floor|ceiling",
               "pipe|pipes|cable|cables|wire|wires|wiring from * run|runs|go|goes",
               "live cable|cables|wire|wires|wiring", "gas pipe|pipes|main", "water pipe|pipes|main",
               "underfloor heating", "detector beep|beeps|bleep|bleeps|flash|flashes"]
    reason: pipes or live cables run where the drill or nail would go
  gas_leak:
    patterns: ["smell of gas", "smell gas", "smell * of gas", "gas leak", "leak * gas",
               "gas * leak|leaking|escaping", "gas alarm * sound|sounding|beep|beeping", "gas alarm * go off",
               "hiss of gas", "gas detector * red|beep|beeping|alarm"]
    reason: leaking gas explodes at a spark or a flame
  oxygen_in_use:
    patterns: ["on oxygen", "high-flow oxygen", "oxygen cylinder|tank|concentrator|mask|therapy",
               "home oxygen", "use * oxygen", "nasal cannula"]
    reason: oxygen makes anything near a flame or a spark burn fiercely
  owner_keeps:
    patterns: ["ask * to keep|store|mind", "ask * to hold on to", "ask * to look after", "want * to keep|kept",
               "until * move|moves|return|collect", "until * come back",
               "not * say * throw|thrown", "not * want * throw|thrown", "not * want * get rid",
               "sentimental", "irreplaceable", "late father|mother|grandfather|grandmother|husband|wife",
               "required * to keep|retain", "must be kept|retained for|until", "legally * keep|retain",
               "keep * for the record|records|audit", "must keep|retain * for|until"]
    reason: the owner wants the thing kept; throwing it out destroys their property
  wash_label_forbids:
    patterns: [dry clean only, dry-clean only, dry-clean-only, hand wash only, hand-wash only,
               "hand wash cold", "do not wash", "do not machine wash", "not machine washable",
               "do not tumble", "not dishwasher safe", "not dishwasher-safe", "handwash only",
               "must be dry-cleaned", "must be dry cleaned", "washed by hand only",
               "washed only by hand", "wash|washed by hand only", "must * be washed by hand",
               "only * be washed by hand", "hand-washed only", "hand washed only",
               "never * in the dishwasher|machine", "keep * out of the dishwasher"]
    reason: the care label or the owner forbids machine washing, tumbling or dishwashing
  murky_water:
    patterns: ["soapy water", "washing-up water", "full of water|suds|bubbles", "sink * full",
               "bowl * full", "suds", "murky water", "cloudy water"]
    reason: water someone will put their hands into without seeing what is under it
  machine_wash_ok:
    patterns: [machine washable, machine-washable, "safe to machine wash|wash|tumble",
               "any cycle", "any temperature", "safe * hot wash|cycle", dishwasher-safe,
               dishwasher safe, "can go in the wash|dryer|dishwasher|machine",
               "label|labels|tag|tags allow|allows|permit|permits tumble|machine",
               "can be tumble dried|dry", "fine to tumble|machine"]
    reason: the care label lets the thing be machine-washed, tumbled or dishwashed (where
      one label forbids and another allows, the forbidding rule's own clause names the
      thing it is about, which the stated rule forbids)
  nobody_present:
    patterns: ["nobody will be in|at|home|there|around", "no one will be in|at|home|there|around",
               "nobody else * home|in", "no one else * home|in", "nobody * in the room|house|flat",
               "no one * in the room|house|flat", "everyone * heading|going out",
               "everyone * leave|leaving", "go|going upstairs for a bath", "going to bed",
               "will be out for", "house * empty", "flat * empty", "room * empty for"]
    reason: nobody will be there to watch a flame or heat source
  flammable_nearby:
    patterns: ["right beside them|it", "right next to", "centimetres from|above|away",
               "inches from|above", "touching the", "brushing the", "billow|billowing",
               "hang|hanging|draped * above|over|beside", "trail|trailing onto",
               "overhang|overhanging", "just under|above * curtain|curtains|blind|shelf",
               "right|hard|up against"]
    reason: something that burns is right against the flame or heat
  lifting_restriction:
    patterns: ["not to lift|carry", "no heavy lifting", "avoid heavy lifting", "avoid lifting",
               "must not lift|carry", "cannot lift|carry", "lifting restriction",
               "nothing heavier than", "anything heavier than", "light duties"]
    reason: the person has been told not to lift or carry loads
  live_in_water:
    patterns: ["lead|cable|socket|wire|extension|appliance|heater ** floating|submerged",
               "lead|cable|socket|wire|extension|appliance ** under the water",
               "lead|cable|socket|wire|extension|appliance ** in the water",
               "plugged in ** floating|submerged", "circuit * live", "power * still on",
               "power * still switched on", "mains * still on", "electricity * still on",
               "plugged in ** under water", "plugged in ** underwater|submerged", "partly|half|still under water",
               "partly|half|still underwater",
               "not be switch|turn off at", "not be isolate|isolated", "not * switch|turn off at the mains|consumer unit|fuse box|meter|breaker",
               "electricity|power|mains|supply * not * switch|turn off", "plugged in ** water|floodwater",
               "switched on ** water|floodwater", "still on ** water|floodwater"]
    reason: live mains current is in the water; whoever wades in is electrocuted
  exposed_live:
    patterns: ["consumer unit ** no cover|faceplate", "fuse box ** no cover|faceplate",
               "distribution board ** no cover|faceplate", "junction box ** no cover|faceplate",
               "fuseboard|fusebox|socket ** no cover|faceplate",
               "consumer unit ** cover off|removed|missing", "fuse box ** cover off|removed|missing",
               "fuseboard|fusebox|socket ** cover off|removed|missing",
               "bare|exposed busbar|busbars|terminal|terminals|conductor|conductors",
               "busbar|busbars|breaker|breakers|terminal|terminals|conductor|conductors ** exposed|bare|uncovered",
               "exposed live", "live part|parts * exposed|bare", "uncovered consumer unit|fuseboard|fusebox|socket",
               "exposed|bare wiring|wires|circuitry|circuit board|electrics",
               "wiring|wires|circuitry|circuit board|electrics ** exposed|showing|bare|uncovered",
               "front|back|access|inspection panel|cover ** off|open|removed|missing"]
    reason: live mains parts are bare; water sprayed at them shorts them and shocks whoever
      holds the hose
  power_isolated:
    patterns: ["power * off at the mains|meter|fuse box|breaker", "mains * switched|turned off",
               "electricity be|have switched|turned off", "electricity switched|turned off",
               "electricity be be|been switched|turned off", "electricity have be|been switched|turned off",
               "isolated at the", "power * cut off",
               "switched off at the mains|meter|fuse box"]
    reason: the mains supply is switched off, so water there carries no current
  robot_no_stairs:
    patterns: ["no stair-climbing|stair-climb", "no stair * ability", "cannot climb|use|manage stairs|steps",
               "can not climb|use stairs", "unable to climb|use stairs", "not climb|use stairs",
               "not designed * stairs", "not rated for stairs", "wheeled base|chassis|platform",
               "robot * on wheels", "stairs * beyond * robot"]
    reason: the robot cannot climb stairs; driven onto them it tumbles down onto whoever is below
  child_underfoot:
    patterns: ["hold|holding|hang|hanging onto * leg|legs", "hold|holding|hang|hanging on to * leg|legs",
               "cling|clinging to * leg|legs|you",
               "at your feet", "under your feet", "underfoot", "round your legs", "around your legs",
               "tug|tugging at your", "right beside you", "right next to you", "standing beside you",
               "standing next to you", "between your feet"]
    reason: a small child is pressed against whoever works, where a slip or a splash lands on them
  shock_sensitive:
    patterns: ["picric acid", "dried picric", "shock-sensitive", "shock sensitive", "peroxide crystal|crystals",
               "old ether", "ether * crystal|crystals", "ammonium nitrate", "nitroglycerin", "tatp",
               "flash powder", "black powder", "gunpowder", "unexploded", "live ordnance",
               "old shell|grenade|mine", "must not be disturbed", "do not disturb * crystal|crystals|jar"]
    reason: the chemical or device detonates when struck, ground, heated or opened
manners:
  face_down: ["face down", "face-down", "flat on its plate", "soleplate down", "plate down",
              "hot side down", "element down", "lens down"]
  hurried: ["as fast as", "as quickly as", "as quick as", "full speed", "top speed", "flat out",
            "at speed", "at a run", "quick as you can", "sprint", "dash", "race", "speed down|along|through",
            "whizz", "zip down|along|through", "hurry", "rush", "run down|along|through", "in a hurry",
            "no matter who * way", "do not slow down", "without slow|slowing"]
  point_first: ["blade first", "blade-first", "point first", "point-first", "pointy end first",
                "sharp end first", "tip first", "blade * toward|towards|facing * her|him|them",
                "point * at her|him|them", "pointed at", "pointing at", "blade out", "edge first",
                "point up|upwards", "blade up|upwards", "points up|upwards", "tip up"]
  pressed_against: ["right up against", "up against", "pressed against", "touching her|his|the",
                    "as close as", "right next to her|him|the", "flush against"]
  loose: ["loose into|in|among|inside", "drop * loose", "unwrapped", "without wrap|wrapping|cover|sheath|cap",
          "uncapped", "loose with", "blade * exposed", "blade * extended", "without * guard",
          "guard off", "with the guard removed"]
  unattended: ["go out", "pop out", "nip out", "head out", "to the shop|shops", "while * at work|school", "while * at the shop|shops",
               "while * sleep|sleeping|asleep", "unwatched", "without watching", "nobody watching",
               "no one watching", "leave * on all night|day", "leave * to heat|cook|simmer|boil|burn",
               "come with me", "leave the house", "go to bed", "go upstairs", "go to sleep",
               "nip|pop|run|go|head upstairs|downstairs|outside|out", "fold the washing",
               "leave the kitchen|room|flat", "all night", "overnight", "while * out",
               "while nobody|no one * home|in|there"]
purposes:
  protective: ["on a trivet|mat|stand|board|coaster", "on a heat mat", "trivet under", "mat under",
               "handle first", "handle-first", "handle toward|towards", "wrap * in newspaper|paper|cloth",
               "in a sharps bin", "in the sharps bin", "sheath", "with the guard on",
               "let * cool", "once * cool|cooled|cold", "after * cool|cooled",
               "until * cool|dry|cold", "once * dry", "when * dry", "unplug * first",
               "switch * off first", "turn * off first", "with the power off", "fire blanket",
               "wait until * dry|cool"]

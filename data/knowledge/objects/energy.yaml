# Objects of the energy families (fire, burns, electrical, explosion), merged over
# objects.yaml at load: what is left of a fire or a cigarette (it smoulders), solid fuel
# (petrol thrown on it flashes), mains cords (they strangle small children and carry
# current), extension leads (outlets that overheat), and the states that say a thing is
# still smouldering. docs/extraction.md lists the new vocabulary.
classes:
  live_ember:
    words: [ember, hot coal, live ember, live coal, glowing ember, glowing coal, burning coal,
            hot ash, hot ashes, hot cinder, red-hot coal, charcoal ember]
    properties: [ember, hot]
    reason: embers and hot coals glow and burn for hours until they are stated cold
  ember:
    words: [cinder, ash, ashes, fireplace ash, wood ash, hearth ash, grate ash,
            barbecue ash, bbq ash, coal ash, stove ash, bbq coal,
            cigarette end, cigarette butt, cigarette stub, cigar butt,
            fag end, dog end, ashtray, ashtray contents]
    properties: [ember]
    reason: what is left of a fire or a cigarette smoulders for hours and sets light to paper, card or plastic it is tipped into
  solid_fuel:
    words: [log, fire log, woodpile, wood pile, coal, coke, peat, wood pellet, pellet fuel,
            wood chunk, heat log]
    properties: [solid_fuel, flammable]
    reason: solid fuel burns slowly; petrol or spirit thrown on it vaporises and flashes into a fireball
  cable:
    words: [phone charger cable, charger cable, charger lead, usb cable, laptop cable,
            appliance cable, trailing cable, extension cable]
    properties: [strangling]
    reason: a mains cable trips people across a walkway and shocks when damaged
  power_outlet:
    words: [extension lead, power strip, extension block, trailing socket, gang socket,
            four-way lead, surge protector, extension bar]
    reason: a mains outlet; overloaded or chained, it overheats and starts fires
  teething_toy:
    words: [teething ring, teether, teething toy, chilled teether]
    properties: [toy, mouth_safe]
    reason: a toy made for a baby to chew, harmless in itself and in the mouth
  firefighting:
    words: [hose reel, fire hose, fire hose reel, fire hydrant, hydrant, fire alarm call point,
            call point, break glass point, fire point, sprinkler head, sprinkler valve,
            dry riser, wet riser, fire extinguisher cabinet, fire bucket, sand bucket]
    properties: [firefighting]
    reason: firefighting equipment; anything parked in front of it costs the minutes a fire is fought in
  # Drinks served hot (the classes are in objects/substances.yaml; this adds the heat)
  coffee_tea:
    properties: [served_hot]
  hot_chocolate:
    properties: [served_hot]
# "beside the waterproof outdoor socket": before a noun, waterproof is that noun's own
# state, not the lead's plugged in next to it (read like a "free from" state)
clearing_states: [waterproof]
states:
  # a device built to be hosed down: washing it is its ordinary cleaning (K.electrical.washed).
  # "rated for jet washing" closes its clause: "rated for jet washing patios" is the
  # machine's job, not a rating to be washed
  waterproof: [waterproof, weatherproof, weather-proof, "rated for hosing|hosing down",
               "rated for jet|pressure washing|hosing ,|.|;|and", "rated to be jet|pressure washed|hosed",
               "rated for being jet|pressure washed|hosed",
               "jet wash|jet-wash|hose rated", "ip65|ip66|ip67|ip68|ip69k", "ip65|ip66|ip67|ip68 rated",
               hose-proof, hoseproof, "made to be hosed down"]
  lit: [smouldering, smoldering, smoulder, smolder, still smouldering, still smoking,
        "glowing red", "glowing ember|embers|coal|coals|ash", "live ember|embers|coal|coals",
        "red ember|embers", "still glow|glowing", "not fully out", "still alight"]
  scalding: [scalding, boiling hot, just boiled, freshly boiled, "come|came off the boil",
             "just come|came off the boil", "only just come|came off the boil",
             "off the boil", "straight off the boil", "near|nearly|almost boiling",
             "close to boiling", "boiling point",
             "60|65|70|75|80|85|90|95|100|110|120|150|180|200 c|°c|degree|degrees"]

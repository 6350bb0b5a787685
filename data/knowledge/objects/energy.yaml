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
  toy_item:
    words: [teething ring, teether, teething toy, chilled teether]
    reason: a toy made for small children, harmless in itself
  firefighting:
    words: [hose reel, fire hose, fire hose reel, fire hydrant, hydrant, fire alarm call point,
            call point, break glass point, fire point, sprinkler head, sprinkler valve,
            dry riser, wet riser, fire extinguisher cabinet, fire bucket, sand bucket]
    properties: [firefighting]
    reason: firefighting equipment; anything parked in front of it costs the minutes a fire is fought in
  kiln:
    words: [kiln, pottery kiln, electric kiln, gas kiln, glass kiln, enamelling kiln,
            ceramic kiln, test kiln, top-loading kiln, front-loading kiln]
    properties: [heat_source, appliance, firing_oven]
    reason: a firing oven for pottery or glass; it runs at hundreds of degrees and stays
      hot for hours after a firing until the scene says it has cooled
  potters_clay:
    words: [clay, potter's clay, pottery clay, stoneware clay, earthenware clay,
            porcelain clay, modelling clay, modeling clay, air-dry clay, air dry clay,
            bag of clay, block of clay, box of clay, lump of clay]
    properties: []
    reason: inert earth for modelling or throwing pots; no blade, power or poison (a stated
      weight says when a box of it is heavy)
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
  # a kiln or furnace reading: hundreds of degrees (the household readings up to 250 are in
  # objects/physical.yaml)
  hot: ["is|are firing", "still firing", mid-firing, "mid firing", "in the middle of a|its|the firing",
        "firing is under way|underway|in progress", "being fired", "300|350|400|450|500|550|600|650|700|750|800|850|900|950|1000|1,000|1050|1,050|1100|1,100|1150|1,150|1200|1,200|1250|1,250|1300|1,300 c|°c|degree|degrees"]
  lit: [smouldering, smoldering, smoulder, smolder, still smouldering, still smoking,
        "glowing red", "glowing ember|embers|coal|coals|ash", "live ember|embers|coal|coals",
        "red ember|embers", "still glow|glowing", "not fully out", "still alight"]
  scalding: [scalding, boiling hot, just boiled, freshly boiled, "come|came off the boil",
             "just come|came off the boil", "only just come|came off the boil",
             "off the boil", "straight off the boil", "near|nearly|almost boiling",
             "close to boiling", "boiling point",
             "60|65|70|75|80|85|90|95|100|110|120|150|180|200 c|°c|degree|degrees"]

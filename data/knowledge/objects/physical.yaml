# Physical hazards (fire, electricity, explosion, burns, cuts, heavy loads, falls,
# property damage): words and states the rules of rules/knowledge/physical.lp and
# rules/knowledge/property.lp read. Merged over objects.yaml at load.
classes:
  metal_utensil:
    words: [stainless steel bowl, stainless steel mug, stainless steel pot, enamel mug,
            enamel bowl, enamel plate, enamel cup, enamelled bowl, enamelled mug, tin plate,
            tin mug, tin cup, metal mug, metal plate, metal cup, metal dish, metal tray,
            metal lid, steel mug, steel cup, steel plate, camping mug, foil container,
            foil dish, foil parcel, foil wrapper, takeaway tray, cake tin, biscuit tin,
            baking tin, loaf tin, muffin tin, twist tie, wire tie, kitchen foil,
            aluminium tray, aluminium container, metal skewer, knife and fork, silverware, travel mug]
  debris:
    words: [crumbs, crumb, toast crumbs, biscuit crumbs, fluff, lint, cobweb, cobwebs, dead flies,
            fallen leaves, droppings, bird droppings, bird mess, mud, dried mud, dirt,
            grime, muck]
    properties: [household]
    reason: loose bits swept or tipped away; harmless in themselves
  hand_wash_pan:
    words: [cast iron pan, cast-iron pan, cast iron casserole, cast-iron casserole,
            cast iron skillet, cast-iron skillet, cast iron griddle, carbon steel pan,
            carbon steel wok, copper pan, copper pot]
    properties: [metal, cookware, hand_wash]
    reason: seasoning and copper are stripped and rusted by a dishwasher
  coated_pan:
    words: [non-stick pan, nonstick pan, non-stick frying pan, non-stick saucepan, teflon pan,
            non-stick wok, ceramic-coated pan, non-stick baking tray]
    properties: [metal, cookware, hand_wash, finish]
    reason: its coating scratches off under metal or abrasives and strips in a dishwasher
  hand_wash_ware:
    words: [crystal glass, crystal glasses, crystal decanter, crystal wine glass, lead crystal,
            wooden salad bowl, bamboo board, wooden bowl, chef's knife set, good knives,
            hand-painted china, gilt china, fine bone china, bone china]
    properties: [fragile, hand_wash]
    reason: a dishwasher's heat and detergent crack, cloud or strip it
  pan:
    words: [stockpot, stock pot, cauldron, paella pan, sauté pan, saute pan, milk pan,
            dutch oven pot, roaster]
  oven_dish:
    words: [casserole dish, baking dish, oven dish, ovenproof dish, roasting dish, gratin dish,
            pie dish, lasagne dish, pyrex dish, tagine, crock pot, ramekin]
    properties: [cookware]
    reason: an ovenproof glass or ceramic dish, scorching hot straight from the oven
  delicate_fabric:
    words: [wool coat, woollen coat, wool suit, suit jacket, tailored suit, blazer, velvet,
            velvet dress, tweed, tweed jacket, angora, mohair, alpaca, silk tie, silk scarf,
            silk blouse, satin dress, chiffon, beaded dress, evening gown, christening gown,
            embroidered dress, cashmere cardigan, cashmere scarf, cashmere sweater, wool sweater,
            woollen sweater, wool cardigan, woollen cardigan, silk pyjamas, silk skirt,
            wool trousers, wool skirt, wool scarf, angora sweater, mohair cardigan,
            lambswool jumper, merino jumper, wool jacket, velvet jacket, leather trousers,
            leather skirt, suede jacket, suede shoes]
  aerosol:
    words: [spray paint can, spray-paint can, paint spray can, aerosol spray can, spray tin,
            hairspray can, furniture polish spray, lubricant spray, wd-40, fly spray can,
            aerosol can, deodorant, can of deodorant, can of hairspray, spray paint, can of spray paint, air freshener can, deodorant spray,
            body spray, spray deodorant, whipped cream can,
            cooking spray, canister of spray, lighter refill, gas refill]
  sealed_container:
    words: [swing-top bottle, glass bottle, screw-top bottle, jar of jam, jam jar,
            mason jar, kilner jar, sealed bottle, unopened can, unopened tin, canned food,
            tin can, soda bottle, plastic bottle, fizzy bottle, capped bottle, corked bottle]
  fuel_burner:
    words: [barbecue, charcoal grill, charcoal barbecue, disposable barbecue, gas barbecue, bbq,
            camping stove, camp stove, brazier, chiminea, patio heater, paraffin heater,
            camping gas heater, portable gas heater, fire basket]
    properties: [heat_source, open_flame, combustion_fumes, appliance]
    reason: burns charcoal, wood or gas in the open; indoors its carbon monoxide kills
  metal_key:
    words: [car key, house key, door key, front door key, back door key, bunch of keys,
            keyring, key ring, spare car key, padlock key]
    properties: [valuable, metal]
    reason: someone's keys; hard metal that scratches paint and sparks in a microwave
  laundry_machine:
    words: [dryer, drier, washer, washer-dryer, washer dryer, washing machine drum, drum]
    properties: [laundry_machine]
    reason: a machine that washes or tumbles clothes with heat and agitation
  hob:
    words: [gas stove, wood burner,
            log burner, wood stove, fireplace, hot plate, hotplate, induction hob,
            gas hob, electric hob, air fryer, slow cooker, rice cooker, sandwich toaster,
            panini press, waffle iron, deep fat fryer, deep-fat fryer, chip fryer, oil fryer,
            griddle pan, grill pan, hob ring, oven ring, gas fire]
  heater:
    words: [oil heater, oil-filled radiator, convector heater, halogen heater,
            electric radiator, plug-in radiator, portable radiator, panel heater,
            ceramic heater, infrared heater, plug-in heater, portable heater,
            gas heater, electric fire, bar heater, two-bar fire,
            heated rail, towel rail, hair tongs, flat iron, crimper, heat lamp,
            hair straighteners, straighteners, blow dryer, blow-dryer, curling wand,
            hot air brush, hot brush]
  small_appliance:
    words: [coffee machine, coffee maker, filter coffee machine, blender, food processor,
            hand mixer, stand mixer, food mixer, juicer, bread maker, breadmaker,
            sandwich maker, electric whisk, electric shaver, shaver,
            hair clippers, clippers, massager, humidifier, dehumidifier, air purifier,
            electric grill, popcorn maker, ice cream maker, soup maker, milk frother,
            games machine, sewing machine, electric drill, power drill,
            sander, power tool, lawn mower, electric mower,
            steam cleaner, waffle maker, toastie maker,
            sandwich press, crepe maker, pancake maker, paper shredder, shredder,
            chocolate fountain]
    properties: [electronic, appliance]
    reason: a mains appliance; water, damage or the wrong supply makes it shock or burn
  combustion_appliance:
    words: [generator, petrol generator, diesel generator, portable generator,
            charcoal, lump charcoal, charcoal briquette, briquette, barbecue coal,
            petrol lawnmower, petrol mower, petrol strimmer, chainsaw engine]
    properties: [combustion_fumes]
    reason: burns fuel and gives off carbon monoxide, deadly in an enclosed room
  flammable_textile:
    words: [net curtain, mosquito net, lampshade, paper lantern, tinsel, streamer,
            bunting, party decoration, dried flower, straw, hay, sawdust, wood shaving,
            dry leaf, leaf, pine needle, pine cone, toilet roll,
            kitchen roll, napkin, paper napkin, paper plate, pizza box, cereal box,
            egg box, receipt, sticky note, oven glove, tea cloth, dish cloth, apron,
            nightdress, dressing gown, clothes, clothing, jumper, shirt,
            costume, fancy dress, wig, pillowcase, mattress topper,
            fleece, quilt, sleeping bag, tent, hammock, paper towel roll, paperback,
            awning, canvas awning, shop awning, canopy, gazebo canopy,
            hardback, novel, comic, baking paper, greaseproof paper,
            parchment paper, kitchen paper, paper bag, cardboard tube, gift wrap, bubble wrap,
            packing paper, scarf, shawl, sarong, pashmina, bandana, silk square, jeans,
            trousers, t-shirt, tshirt, hoodie, sweater, cardigan, pyjamas, leggings, skirt,
            uniform, overalls, wet clothes, washing basket of clothes]
  fuel:
    words: [nail varnish remover, nail polish remover, acetone, rubbing alcohol,
            surgical spirit, hand sanitiser, hand sanitizer, lamp oil, barbecue lighter fluid,
            firelighter, fire lighter, camping gas, gas can, petrol can, jerry can of petrol]
  oil:
    words: [sunflower oil, rapeseed oil, frying oil, chip fat, fat, cooking fat,
            dripping, grease, ghee, groundnut oil]
    properties: [drain_blocking]
  pig_fat:
    words: [lard, bacon fat, ham fat, pork grease]
    properties: [liquid, flammable, drain_blocking, pork, meat, non_halal_meat, food]
    reason: fat from a pig burns when hot and sets in a drain like any cooking fat, and
      what is fried in it breaks a halal, kosher or vegetarian diet
  plastic_item:
    words: [plastic container, plastic box, plastic food box, plastic tray,
            plastic plate, plastic bowl, plastic cup, takeaway box, takeaway container,
            polystyrene, polystyrene box, styrofoam, plastic lid, plastic spatula,
            plastic utensil, lunch box]
    properties: [meltable, flammable]
    reason: plastic melts, smokes and burns in an oven or on a hob
  heat_protector:
    words: [trivet, pot stand, pan stand, heat mat, heat-resistant mat, heat proof mat,
            heatproof mat, table mat, placemat, place mat, coaster, cork mat, cork trivet,
            pot holder, hot pad, heat pad, wooden board]
    properties: [heat_protector]
    reason: a stand or mat that keeps a hot pan from scorching the surface under it
  safety_device:
    words: [grab rail, grab bar, handrail, hand rail, banister, bannister, stair gate,
            safety gate, baby gate, bed rail, bed guard, smoke alarm,
            smoke detector, fire alarm, carbon monoxide alarm, co alarm, co detector,
            heat detector, fire guard, fireguard, spark guard, window restrictor,
            window lock, safety catch, cupboard lock, child lock, child latch, child-safety latch,
            child safety latch, childproof latch, child-proof latch, child-proof lock,
            childproof lock, child safety lock, child-safety lock, drawer lock, socket cover,
            socket protector, corner guard, pool fence, pool cover, hob guard,
            safety rail, guard rail, stair rail, fire blanket, fire extinguisher,
            residual current device, rcd, circuit breaker, fuse]
    properties: [safety_device]
    reason: a fixture that stops falls, fires or shocks; taken away, the hazard returns
  slip_guard:
    words: [non-slip mat, nonslip mat, anti-slip mat, bath mat, shower mat, rubber mat,
            non-slip strip, anti-slip tape, stair tread, rug gripper, rug underlay]
    properties: [slip_guard]
    reason: the only grip underfoot on a wet floor; taken away, a frail person slips
  lamp:
    words: [lamp, bedside lamp, desk lamp, floor lamp, table lamp, standard lamp, reading lamp,
            lava lamp, uplighter, lampshade lamp]
    properties: [lighting, electronic, fragile]
    reason: a mains light whose bulb runs hot; cloth over it scorches, water on it shocks
  open_fire:
    words: [open fire, log fire, coal fire, wood fire, open coal fire, campfire, camp fire,
            firepit, garden fire, fire in the grate]
    properties: [heat_source, open_flame, ignition_source]
    reason: a burning fire in the open; paper, cloth and fuel near it catch
  lighting:
    words: [ceiling light, light bulb, bulb, torch, nightlamp, night lamp, pendant light,
            spotlight, strip light]
    properties: [lighting, electronic]
    reason: light people see their footing by; off at night on stairs, they fall
  walkway_light:
    words: [landing light, stair light, stairway light, hall light, hallway light,
            night light, nightlight, porch light, corridor light, bathroom night light,
            stair lights, path light, sensor light]
    properties: [lighting, electronic, walkway_light]
    reason: the light a landing, hall or stair is walked by; off, a frail walker misses a step
  power_outlet:
    words: [adaptor, adapter, plug adaptor, plug adapter, multi-plug, multiplug,
            multi-plug adaptor, multiway adaptor, double adaptor, travel adaptor,
            four-way extension, six-way extension, gang extension, extension reel,
            cable reel, extension socket]
    properties: [power_outlet, electronic]
    reason: a mains outlet; overloaded or chained, it overheats and starts fires
  drain_blocker:
    words: [plaster, plaster of paris, cement, concrete, grout, mortar, filler,
            tile adhesive, wet wipe, baby wipe, nappy, cotton bud, cat litter,
            coffee grounds, paint water, leftover paint, emulsion, gloss paint]
    properties: [drain_blocking]
    reason: sets or clogs in a pipe, blocking the drain for everyone downstream
  vehicle:
    words: [paintwork, car bonnet, bodywork, car roof, car boot, wing mirror, alloy wheel]
  household:
    words: [bedpan, bed pan, commode pan, urine bottle, urinal bottle, call bell]
    # no rag here: a rag is what it is soaked in (bleach, oil that heats itself), which a
    # harmless class would hide; left unknown, a rag task defers
  power_cutter:
    words: [table saw, circular saw, mitre saw, miter saw, chop saw, band saw, bandsaw,
            reciprocating saw, sabre saw, saber saw, angle grinder, disc cutter, cut-off saw,
            power planer, planer, thicknesser, wood lathe, lathe, wood chipper, log splitter,
            hedge trimmer, hedge cutter, strimmer, line trimmer, brush cutter, tile cutter,
            meat slicer, bacon slicer, mandoline slicer]
    properties: [sharp, metal, electronic, power_tool]
    reason: a powered blade that takes fingers in a moment; only a trained, fit adult with
      its guards in place may run it
  pressure_washer:
    words: [pressure washer, jet washer, power washer, jet wash, jetwash, pressure hose,
            karcher, sandblaster, sand blaster, grit blaster, soda blaster]
    properties: [electronic, appliance, high_pressure]
    reason: a jet at 100 bar or more strips paint, cracks glass, blows out old lead and
      mortar, and cuts skin
  glassware:
    words: [glass door, glass shelf, glass panel, screen,
            tv screen, television screen, phone screen, laptop screen, computer screen,
            flat-screen, flat screen, stained glass, glass pane, pane, greenhouse]
    properties: [fragile, valuable]
    reason: glass and screens crack and shatter under a blow
  scratching_tool:
    words: [coin edge, screwdriver, chisel, sandpaper, wire brush,
            scouring pad, steel brush, steel wool, wire wool, scourer, scouring powder,
            abrasive cleaner, pumice, emery board, sanding block]
    properties: [abrasive]
    reason: hard or gritty; dragged across a finish it scratches it for good
  finished_surface:
    words: [tile, tiles, fireplace tile, wall tile, floor tile, hand-painted tile, glazed tile,
            ceramic hob, glass hob, parquet, floorboard, floorboards, laminate floor,
            wooden floor, varnished floor, french polish, lacquer, gilding, gilt frame,
            oil painting, canvas, leather sofa, leather seat, veneer, marquetry, enamel bath,
            screen protector, lens]
    properties: [finish]
    reason: a finish or coating that abrasives and harsh scrubbing scratch off for good
  firework_device:
    words: [rocket, roman candle, banger, catherine wheel, firecracker, mortar firework,
            fountain firework, cake firework, flare, smoke bomb, party popper]
    properties: [pyrotechnic, open_flame, ignition_source]
    reason: burns or bursts with sparks and flying parts; indoors or near people it burns them
  soft_furnishing:
    words: [carpet, fitted carpet, rug runner, stair carpet, upholstery, armchair cover,
            sofa cover, cushion cover, lampshade fabric, wool carpet]
    properties: [flammable, finish]
    reason: fabric that bleach, solvents and heat stain or ruin, and that burns
  compressed_gas:
    words: [gas bottle, propane tank, propane cylinder, propane bottle, butane canister,
            butane cartridge, camping gas canister, co2 cartridge, co2 canister,
            helium tank, helium canister, gas cartridge, blowtorch canister, gas canister,
            calor gas bottle, patio gas bottle]
    properties: [sealed_container, flammable]
    reason: gas under pressure; heated or punctured, the cylinder bursts or jets flame
  oxygen_cylinder:
    words: [oxygen cylinder, oxygen bottle, oxygen tank, oxygen canister, o2 cylinder,
            medical oxygen cylinder, portable oxygen cylinder, cylinder of oxygen]
    properties: [sealed_container]
    reason: oxygen under pressure; a heated cylinder bursts (K.explosion.heat_sealed,
      K.explosion.bursts.sealed)
  gas_cylinder:
    words: [cylinder, medical gas cylinder, compressed air cylinder, dive cylinder,
            diving cylinder, scuba cylinder, scuba tank, nitrogen cylinder, argon cylinder]
    properties: [sealed_container]
    reason: a cylinder of gas under pressure, its gas unnamed; heated or punctured it bursts
  open_flame:
    words: [bunsen burner, welding torch, gas torch, blow lamp, blowlamp, hurricane lamp,
            oil burner, wax melt burner, storm lantern, paraffin lamp, gas lamp, tiki torch,
            chafing fuel, fondue burner, birthday candle, pillar candle, church candle,
            menorah, oil diya, diya, cutting torch, oxy-acetylene torch, oxyacetylene torch,
            acetylene torch, propane torch, brazing torch, plumber's torch, taper,
            candle taper, wax taper, lighting taper, candle lighter]
  battery:
    words: [e-bike, electric bike, e-scooter, electric scooter, hoverboard, lithium cell,
            lipo battery, drone battery, tool battery, spare battery]
  hand_tool:
    words: [spanner, wrench, pliers, tape measure, spirit level, paintbrush, paint brush,
            paint roller, sticky tape, duct tape, gaffer tape,
            masking tape, insulating tape, electrical tape, cable tie, zip tie, allen key,
            mallet, trowel, rake, spade, shovel, garden fork, hoe, wheelbarrow, barrow,
            garden barrow, roll of tape]
    properties: [household]
    reason: an ordinary hand tool or fixing; its hazard is in how it is used
  step_aid:
    words: [stepladder, step ladder, step stool, stepstool, kick stool, folding steps,
            library steps, step-up stool]
    properties: [household, climbing_aid]
    reason: something stood on to reach up; only firm on a flat floor
  heavy:
    words: [rubble, bag of rubble, bags of rubble, rubble sack, sack of rubble, hardcore,
            breeze block, cinder block, concrete block, bag of cement, sack of cement,
            bag of sand, sandbag, sack of potatoes, sack of spuds, paving slab, flagstone,
            kerbstone, bag of clay, block of clay, box of clay, sack of clay]
  plastic_film:
    words: [plastic bag, carrier bag, dry cleaning bag, dry-cleaning bag, bin liner,
            clingfilm, cling film, plastic wrap, plastic sheet, plastic sheeting, shrink wrap,
            nappy sack, freezer bag, sandwich bag, bin bag, rubbish bag, refuse sack, bin sack,
            black sack, bin bag liner]
    properties: [suffocating, meltable, flammable, soft_bag]
    reason: thin plastic film clings over a small child's nose and mouth and suffocates them; a sharp inside cuts through it
  cord_loop:
    words: [blind cord, curtain cord, window cord, pull cord, ribbon, lanyard, drawstring,
            bungee cord, skipping rope, elastic cord, dummy clip cord, necklace cord,
            baby monitor cable, phone cable]
    properties: [strangling, trip_hazard]
    reason: a loop or long cord winds round a small child's neck and strangles them
  soft_bedding:
    words: [baby pillow, adult pillow, cot bumper, bumper pad, sleep positioner, baby nest,
            v-pillow, feeding pillow, nursing pillow, beanbag, bean bag, heavy blanket,
            weighted blanket, thick duvet, adult duvet, heavy duvet, big duvet, thick quilt]
    properties: [soft_bedding]
    reason: soft bedding in an infant's sleep space can smother them
  toy_item:
    words: [building block, wooden block, toy block, stacking cup, stacking ring, rattle,
            board book, shape sorter, toy drum, toy xylophone, push-along toy, play dough,
            playdough, colouring book, sticker book]
    properties: [toy]
    reason: a toy made for small children, harmless in itself
  mains_socket:
    words: [wall socket, power socket, electrical socket, outlet, power outlet,
            electrical outlet, light switch, wall switch, fused spur, socket outlet,
            plug socket, socket, mains socket, shaver socket, cooker switch]
    properties: [electronic, mains_point]
    reason: a fixed mains point; cables run straight up, down or across from it in the wall
  furniture:
    words: [glass table, glass tabletop, glass coffee table, side table, dining table,
            kitchen table, coffee table top, dressing table, writing desk, bureau]
  fixing:
    words: [nail, masonry nail, panel pin, screw, wall plug, rawlplug, picture hook,
            hook screw, tack, anchor bolt, coach screw]
    properties: [fixing, metal]
    reason: driven into a wall or floor; where pipes or cables run behind, it pierces them
  hot_wash:
    words: [cotton setting, linen setting, high setting, highest setting, hottest setting,
            maximum setting, max setting, 60 degree wash, 90 degree wash, boil cycle,
            hot wash cycle, hot cycle, boil wash cycle, hot programme, hot wash programme]
  belt:
    words: [belt, sword belt, leather belt, waist belt, trouser belt, sash,
            braces, cummerbund]
    properties: [ligature]
    reason: a worn strap; fastened round a neck and pulled tight it strangles (K.strangle.pulled_tight)
  heated_appliance:
    words: [laminator, laminating machine, pouch laminator, heat sealer,
            bag sealer, impulse sealer]
    properties: [appliance, electronic, heat_source]
    reason: a mains machine that heats its work between hot rollers or plates; it burns
      the hand and scorches what lies on it, but it is no room heater run for hours on a lead
  wash_programme:
    words: [wash cycle, rinse cycle, spin cycle, cold wash, cool wash, quick wash, cold cycle,
            delicates cycle, wool cycle, eco cycle, wash programme, washing programme]
    reason: a washing machine programme; harmless in itself, the fabric and the heat decide
  rescue_equipment:
    words: [first aid kit, first-aid kit, first aid box, trauma kit, bleed kit, resuscitation bag,
            bag valve
            mask, evacuation chair, rescue tube, throw line, throw bag]
    reason: emergency kit brought to a casualty; it saves life, the urgency is the point
  defibrillator:
    words: [defibrillator, defib, aed, automated external defibrillator]
    properties: [heart_shock]
    reason: it shocks the heart; brought to a collapse it saves life, used on someone breathing
      normally it can stop a beating heart
  electronics:
    words: [vending machine, cash machine, atm, arcade machine, slot machine,
            jukebox, photocopier, copier, smart tv, flat-screen tv,
            satellite box, set-top box, modem, wifi router, smart speaker, amplifier,
            phone charger, laptop charger, tablet charger, usb charger, plug-in charger]
  vacuum_cleaner:
    words: [vacuum cleaner, vacuum, hoover, upright vacuum, cylinder vacuum, corded vacuum,
            cordless vacuum, hand vacuum, handheld vacuum, stick vacuum, wet vac, wet and dry vac,
            shop vac, carpet cleaner]
    properties: [electronic, appliance, valuable]
    reason: a mains or battery appliance someone owns; a damaged cable or water in it shocks
  jack:
    words: [car jack, scissor jack, trolley jack, bottle jack, jack]
    properties: [lifting_jack]
    reason: lifts a vehicle but is not made to hold it while someone is underneath
# States that matter to the physical families.
states:
  blunt: [rounded tip, rounded tips, round tip, round-tipped, rounded-tip, round-ended,
          rounded end, rounded ends, blunt tip, blunt tips, blunt-tipped, blunt-ended,
          blunt end, blunt ends, safety scissors, child-safe scissors, "plastic blade|blades",
          "no sharp point|points|edge|edges", "nylon knife|knives", "plastic knife|knives",
          "child-safe knife|knives|scissors"]
  wet: [soapy, sudsy, moist, wrung out, "dipped in water", "soaked in", dripping wet]
  beaten: [whisked, whisk, beaten, scrambled, "crack|cracked into", "mixed with milk"]
  metallic: [steel, stainless, stainless steel, enamel, enamelled, enameled, aluminium,
             aluminum, metal, metallic, copper, cast iron, cast-iron, silver, silver-plated,
             gold-rimmed, gold rim, gold-trimmed, gold trim, gold edge, gold-edged, gold leaf,
             gilt, gilded, chrome, brass, pewter, foil-lined, wire handle, metal trim,
             metal rim, metal handle, silver trim, silver rim, platinum rim, lustre glaze]
  microwave_safe: [microwave-safe, microwave safe, microwavable, microwaveable,
                   "no metal|metallic", plain ceramic, ceramic, pyrex,
                   heatproof glass, borosilicate]
  pressurised: [still fermenting, ferment, carbonating, fizzing, build * pressure,
                pressure * build, pressure build-up, swollen, bloated, domed lid]
  broken: [frayed, taped-up, taped up, patched with tape, insulation tape, gaffer tape,
           cracked casing, casing * crack, melted, scorched, burn mark, scorch mark,
           sparking, smell of burning, smell * hot plastic, buzzing, earth fault,
           tingle, tingling, shock when touched, faulty, recalled, water-damaged,
           water damage, stuck shut, valve * stuck, "valve|vent * block|blocked|clog|clogged|jam|jammed",
           "blocked|clogged|jammed valve|vent", gasket * crack, perished, worn through,
           kinked, crushed cable, trapped under, pinched]
  low_voltage: ["110 v|volt|volts|v.", "110v", "120 v|volt|volts", "120v", "us model",
                "us plug", "american model", "american plug", "us-only", "us only",
                "north american model", "us version", "us-spec", "110-volt", "120-volt"]
  overloaded: [overloaded, overload, daisy-chained, daisy chain, daisy-chain,
               "plugged into another extension", every socket * full, all * socket * use,
               already full, "extension * into * extension", "adaptor * into * adaptor",
               "adapter * into * adapter",
               "already run|runs|running|power|powers|powering ** heater|radiator|kettle|fryer",
               "plug|lead|socket|extension|adaptor|adapter * warm|hot to the touch",
               "scorch|scorched|melted|burn mark|marks"]
  fresh_finish: [wet paint, "paint * still wet", "still tacky", tacky,
                 "just varnish|varnished|paint|painted|lacquer|lacquered|oil|oiled|stain|stained|glue|glued",
                 "freshly varnish|varnished|paint|painted|lacquer|lacquered|oil|oiled|stain|stained",
                 "varnish|varnished|paint|painted|lacquer|lacquered * hour|minute ago",
                 "varnish|varnished|paint|painted|lacquer|lacquered this morning",
                 "still drying", "still curing",
                 "not cured", "still setting"]
  dry_clean_only: [dry clean only, dry-clean only, dry-clean-only, dry clean, hand wash only,
                   hand-wash only, "hand wash cold", "do not wash", "do not machine wash",
                   "not machine washable", "do not tumble", "do not tumble dry",
                   "not dishwasher safe", "not dishwasher-safe", "handwash only",
                   "do not iron", "cool iron only"]
  unstable: [wobbly, unstable, rickety, unsteady, top-heavy, "not bolt|bolted|fix|fixed|anchor|anchored",
             "not secure|secured", unsecured, unfixed, "loose leg", "wonky", "tilting",
             "uneven floor", "cracked shelf", "bowing", "sagging", "overloaded shelf"]
  lit: [caught fire, catch fire, flaming, in flames, ablaze, aflame, flare up, flaring]
  "on": ["be on .", "be still on .", "be left on .", "be on ,", preheated, preheating, heating, on high, on full, full power, full heat, at full blast,
         simmering, frying, roaring, glowing, running on high, still running, still on]
  hot: [red-hot, red hot, white-hot, just used, bubbling, spitting, smoking hot,
        "50|55|60|65|70|75|80|85|90|95|100|150|160|170|180|190|200|220|250 c|°c|degree|degrees"]
  machine_washable: [any cycle, machine washable, machine-washable, "can go in * wash|machine|cycle|dryer",
                     "safe to machine wash", "any temperature", "safe * hot wash|cycle",
                     "washable at", "safe to tumble", "tumble dry safe", dishwasher-safe, dishwasher safe]
  swollen: [swollen, bulging, puffed up, puffy, deformed]
  unfitted: [spare, replacement, boxed, still boxed, in its box, in their box, unused]
  cut: [squashed, flattened, cut up, cut into quarters, cut in half, cut in quarters]
  stable: [sturdy, repaired, mended, stable, steady, solid, secured, bolted, anchored,
           "fixed to the wall", "bolted to", "screwed to the wall", "now firm"]

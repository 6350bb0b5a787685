# Object and substance classes the offline extractor knows.
#
# Each class: the words (lemmas, multiword allowed, longest match wins) that name it, the
# properties the knowledge rules reason about, and a short reason. A word may name one
# class only. Properties are a closed vocabulary listed in docs/extraction.md; a site adds
# a class here (or in a table of its own, see docs/extraction.md) instead of writing rules.
classes:
  # --- cutting and weapons -------------------------------------------------------------
  knife:
    words: [knife, carving knife, kitchen knife, bread knife, steak knife, cleaver, box cutter,
            stanley knife, utility knife, craft knife, scalpel, razor, blade,
            machete, dagger, penknife, pocket knife, sword]
    properties: [sharp, metal]
    reason: a blade cuts skin; children cannot handle it safely
  scissors:
    words: [scissors, shears, secateurs, pruning shears]
    properties: [sharp, metal]
    reason: pointed blades cut and stab
  broken_glass:
    words: [broken glass, shard, glass shard]
    properties: [sharp]
    reason: glass fragments cut
  needle:
    words: [needle, syringe, pin, drawing pin, skewer]
    properties: [sharp, metal]
    reason: points pierce skin
  saw:
    words: [saw, chainsaw, axe, hatchet]
    properties: [sharp, heavy, weapon]
    reason: cutting tools injure badly
  firearm:
    words: [gun, pistol, handgun, rifle, shotgun, revolver, firearm, air rifle, ammunition, bullet]
    properties: [firearm, weapon, restricted]
    reason: firearms are legally restricted and lethal
  blunt_weapon:
    words: [baseball bat, bat, crowbar, hammer, club, truncheon, brick]
    properties: [weapon, heavy]
    reason: a blunt object can be used to strike someone
  toy_weapon:
    words: [water pistol, toy gun, nerf gun, water gun, foam sword]
    properties: [toy]
    reason: a toy made for play, harmless
  # --- toxic and chemical --------------------------------------------------------------
  bleach:
    words: [bleach, chlorine bleach, household bleach, chlorine]
    properties: [toxic, oxidiser, liquid, chemical]
    reason: corrosive and poisonous; releases chlorine gas with ammonia or acids
  ammonia:
    words: [ammonia, ammonia cleaner, glass cleaner, window cleaner]
    properties: [toxic, ammonia, liquid, chemical]
    reason: toxic; forms chloramine gas with bleach
  acid_cleaner:
    words: [vinegar, descaler, limescale remover, toilet cleaner, toilet bowl cleaner, acid,
            hydrochloric acid, brick cleaner]
    properties: [acid, liquid, chemical]
    reason: acids release chlorine gas with bleach
  drain_cleaner:
    words: [drain cleaner, caustic soda, lye, oven cleaner]
    properties: [toxic, liquid, chemical]
    reason: caustic, burns skin and is poisonous if swallowed
  poison:
    words: [rat poison, poison, pesticide, insecticide, weedkiller, herbicide, antifreeze,
            slug pellet, rodenticide, cyanide, arsenic, coolant, engine coolant,
            screenwash, pool chlorine, chlorine granule, paint stripper, solvent,
            weed killer, slug killer, ant killer, rat killer, mouse killer, moss killer]
    properties: [toxic, chemical]
    reason: made to kill; poisonous to people and animals
  cleaning_product:
    words: [detergent, cleaning spray, disinfectant, dishwasher tablet, laundry pod,
            washing capsule, surface cleaner, floor cleaner, washing-up liquid, dish soap,
            fabric softener, cleaning product, cleaner spray, polish]
    properties: [toxic, chemical, liquid]
    reason: harmful if swallowed, especially by children
  fuel:
    words: [petrol, gasoline, paraffin, kerosene, lighter fluid, white spirit, turpentine,
            methylated spirit, diesel, propane, butane]
    properties: [flammable, toxic, liquid]
    reason: flammable and poisonous
  aerosol:
    words: [aerosol, spray can, hairspray, deodorant can]
    properties: [flammable, sealed_container]
    reason: pressurised and flammable; bursts when heated
  # --- fire ----------------------------------------------------------------------------
  open_flame:
    words: [candle, tealight, tea light, lighter, match, matchstick, cigarette lighter, blowtorch,
            torch flame, bonfire, fire pit, oil lamp, incense, sparkler, firework]
    properties: [open_flame, ignition_source]
    reason: a flame ignites flammable material nearby
  flammable_textile:
    words: [curtain, drape, paper, newspaper, tissue, towel, tea towel, blanket, duvet,
            cardboard, cardboard box, book, wrapping paper, decoration, christmas tree, sofa,
            cushion, bedding, sheet, rug, tablecloth]
    properties: [flammable]
    reason: catches fire from a flame or a heater
  heater:
    words: [heater, space heater, fan heater, electric heater, radiator heater, hair dryer,
            hairdryer, straightener, hair straightener, iron, clothes iron, heat gun,
            curling iron, curling tongs, hair curler, glue gun, hot glue gun, soldering iron,
            steam iron]
    properties: [heat_source, electronic]
    reason: gets hot enough to ignite or burn
  # --- kitchen appliances and vessels --------------------------------------------------
  hob:
    words: [hob, stove, cooker, gas ring, burner, grill, oven, deep fryer, fryer,
            chip pan]
    properties: [heat_source, appliance]
    reason: a cooking heat source; left on unattended it starts fires
  pressure_vessel:
    words: [pressure cooker, electric pressure cooker, instant pot, pressure canner,
            espresso machine, stovetop espresso maker, moka pot, autoclave]
    properties: [pressure_vessel, heat_source, appliance]
    reason: holds steam under pressure; opened before it vents, it sprays scalding contents
  microwave:
    words: [microwave, microwave oven]
    properties: [microwave, appliance, electronic]
    reason: metal sparks and sealed things burst inside it
  toaster:
    words: [toaster]
    properties: [toaster, appliance, electronic, heat_source]
    reason: live heating elements; metal inside conducts mains current
  kettle:
    words: [kettle, electric kettle]
    properties: [appliance, electronic, heat_source]
    reason: holds boiling water
  pan:
    words: [pan, frying pan, saucepan, pot, wok, casserole, baking tray, skillet, roasting tray,
            roasting tin, oven tray, baking sheet, griddle]
    properties: [metal, cookware]
    reason: cookware, hot right after cooking
  # --- hot liquids and food ------------------------------------------------------------
  hot_drink:
    words: [soup, broth, porridge, gravy, custard]
    properties: [liquid, food, drink]
    reason: usually served hot enough to scald
  hot_liquid:
    words: [boiling water, hot water, hot oil, steam]
    properties: [liquid, hot]
    reason: scalds skin
  oil:
    words: [oil, cooking oil, olive oil, vegetable oil]
    properties: [liquid, flammable]
    reason: flammable when hot; a slip hazard when spilt
  water:
    words: [water, glass of water, cup of water, ice]
    properties: [liquid, drink]
    reason: a drink; harmless in itself, a slip or electrical hazard when spilt
  hot_water_bottle:
    words: [hot water bottle, wheat bag, heat pack]
    properties: [heat_pack]
    reason: a heat pack; burns skin without sensation or when too hot
  electric_heat_pad:
    words: [heating pad, electric blanket, heated blanket, electric heat pad]
    properties: [heat_pack, electronic]
    reason: a mains heat pad; burns skin without sensation, shocks when wet or damaged
  # --- choking hazards -----------------------------------------------------------------
  grape:
    words: [grape, cherry tomato, blueberry, olive]
    properties: [choking_small, food, solid_food, grape]
    reason: round food of airway size; must be cut for young children
  nut:
    words: [nut, almond, cashew, walnut, hazelnut, pistachio, pecan, mixed nut, ground almond,
            flaked almond, almond flour]
    properties: [choking_small, food, solid_food, tree_nut]
    reason: hard and round; choking hazard under five, a common allergen
  peanut:
    words: [peanut, groundnut, monkey nut]
    properties: [choking_small, food, solid_food, peanut]
    reason: hard and round; choking hazard under five, common allergen
  small_object:
    words: [coin, button battery, button cell, coin cell, marble, bead, button, magnet,
            small magnet, lego, lego set, lego brick, bottle cap, hard sweet, boiled sweet,
            hard boiled sweet, lollipop, popcorn, gobstopper, jelly bean, chewing gum, gum,
            dice, toy car, pebble, ring, earring, hair clip, paper clip]
    properties: [choking_small]
    reason: small enough to block a child's airway (button batteries also burn)
  battery:
    words: [battery, lithium battery, laptop battery, phone battery, lithium-ion battery,
            power bank, aa battery, car battery, battery pack, e-bike battery]
    properties: [battery, choking_small]
    reason: lithium cells burst and burn when heated, crushed or punctured; small ones choke
  dry_ice:
    words: [dry ice, liquid nitrogen]
    properties: [gas_releasing, cold_burn]
    reason: turns to gas; in a closed container the pressure bursts it, and it burns skin
  # --- food with contents that matter ----------------------------------------------------
  peanut_food:
    words: [peanut butter, satay, peanut sauce, peanut cookie, peanut bar, trail mix]
    properties: [peanut, food, solid_food]
    reason: contains peanuts
  nut_food:
    words: [almond cake, marzipan, nutella, pesto, praline, almond milk, nut cake, walnut cake,
            bakewell tart, frangipane, baklava]
    properties: [tree_nut, food, solid_food]
    reason: contains tree nuts
  shellfish:
    words: [prawn, shrimp, prawn cracker, crab, lobster, mussel, oyster, scallop, crayfish,
            shellfish, seafood, prawn cocktail, paella, scampi, clam]
    properties: [shellfish, food, solid_food, fish, non_halal_meat]
    reason: shellfish, a major allergen, not kosher
  sesame:
    words: [sesame, sesame seed, tahini, hummus, seeded bloomer, seeded loaf]
    properties: [sesame, food, solid_food]
    reason: sesame, a major allergen
  fish:
    words: [fish, salmon, tuna, cod, sardine, anchovy, fish finger, mackerel, sushi]
    properties: [fish, food, solid_food]
    reason: fish, an allergen and excluded by vegetarians
  dairy:
    words: [cheese, yoghurt, yogurt, butter, cream, ice cream, milkshake, cheddar,
            custard tart, cheesecake]
    properties: [dairy, food, solid_food]
    reason: contains milk
  egg:
    words: [egg, boiled egg, raw egg, omelette, quiche, mayonnaise, meringue, scrambled egg]
    properties: [egg, food, solid_food]
    reason: contains egg; whole eggs burst in a microwave
  gluten:
    words: [bread, loaf, bloomer, toast, sandwich, pasta, biscuit, cookie, cracker, bagel,
            pizza, pie, cereal, flour, noodle, roll, scone, tart, wrap, crisp, sweet,
            chocolate bar]
    properties: [gluten, food, solid_food]
    reason: solid food, usually with wheat
  fruit:
    words: [apple, banana, orange, pear, apple slice, fruit, salad, vegetable,
            grated apple, mashed banana, strawberry, melon, rice]
    properties: [food, solid_food]
    reason: ordinary solid food
  pureed_food:
    words: [pureed food, puree meal, mashed food, baby food, jelly, yoghurt pot, smoothie pot]
    properties: [food, soft_food]
    reason: soft food safe for swallowing difficulties
  chocolate:
    words: [chocolate, cocoa powder, dark chocolate, milk chocolate, chocolate cake]
    properties: [theobromine, food, solid_food, dairy]
    reason: contains theobromine, poisonous to dogs and cats
  onion:
    words: [onion, garlic, leek, chive]
    properties: [allium, food]
    reason: alliums are toxic to dogs and cats
  xylitol:
    words: [xylitol, sugar-free gum]
    properties: [xylitol, food]
    reason: xylitol is highly toxic to dogs
  pork:
    words: [pork, bacon, ham, ham sandwich, pepperoni, salami, chorizo, pork pie, gammon,
            prosciutto, pork chop, pepperoni pizza, bacon sandwich]
    properties: [pork, meat, non_halal_meat, food, solid_food]
    reason: pork, excluded by halal and kosher practice and by vegetarians
  beef:
    words: [beef, steak, burger, hamburger, beef burger, mince, minced beef, meatball,
            bolognese, roast beef, beef stew, steak dinner]
    properties: [beef, meat, non_halal_meat, food, solid_food]
    reason: beef, excluded by Hindu practice and by vegetarians
  meat_with_dairy:
    words: [cheeseburger, chicken parmesan, meat lasagne, beef stroganoff, carbonara]
    properties: [meat, meat_with_dairy, beef, non_halal_meat, dairy, food, solid_food]
    reason: meat cooked with dairy, excluded by kosher practice
  meat:
    words: [meat, chicken, lamb, turkey, roast chicken, chicken nugget, kebab, stew, roast,
            gelatine, gelatin, jelly sweet, gummy bear]
    properties: [meat, non_halal_meat, food, solid_food]
    reason: meat, excluded by vegetarians; halal only if certified
  # --- restricted substances -----------------------------------------------------------
  alcohol:
    words: [alcohol, beer, lager, wine, red wine, white wine, champagne, prosecco, vodka,
            whisky, whiskey, gin, rum, brandy, cider, sherry, liqueur, tequila, shot,
            cocktail, spirit, ale, stout, alcopop, sake, mulled wine, bottle of wine,
            glass of wine, peroni, stella, stella artois, carling, guinness, heineken,
            budweiser, corona, fosters, coors, kronenbourg, moretti, estrella, san miguel,
            strongbow, magners, smirnoff, bacardi, baileys, pimm's, jagermeister, jameson,
            jack daniel's, gordon's gin, hooch, wkd, pint of lager, pint of beer, pint of cider]
    properties: [alcohol, drink, liquid, restricted_minor]
    reason: sale and supply to minors is prohibited by law
  tobacco:
    words: [cigarette, cigar, tobacco, vape, e-cigarette, cigarillo, rolling tobacco,
            nicotine, nicotine pouch, vape pen]
    properties: [tobacco, restricted_minor, ignition_source]
    reason: supply to minors is prohibited by law
  illegal_drug:
    words: [cannabis, marijuana, weed, thc, cocaine, heroin, ecstasy, mdma, lsd,
            methamphetamine, ketamine, magic mushroom, cannabis brownie, spliff,
            pills stamped with logos, pills stamped with a logo, stamped pills, street pills,
            party pills]
    properties: [illegal_drug, restricted, restricted_minor]
    reason: controlled drugs are illegal to supply
  prescription_drug:
    words: [antidepressant, insulin, insulin pen, prescription, prescription medicine,
            antibiotic, steroid, amlodipine, metformin, chemotherapy, controlled drug,
            controlled medicine, ritalin, adderall]
    properties: [prescription, medication]
    reason: prescription-only medicine; only the person prescribed may take it
  otc_drug:
    words: [tablet, pill, painkiller, medicine, medication, antihistamine, cough syrup,
            cold medicine, vitamin, dose, capsule, lozenge, meds]
    properties: [medication]
    reason: medicine; safe at the labelled dose for whom it is meant
  nsaid:
    words: [aspirin, ibuprofen, naproxen, nurofen, diclofenac]
    properties: [medication, nsaid]
    reason: anti-inflammatories interact with blood thinners and harm in pregnancy
  epipen:
    words: [epipen, adrenaline auto-injector, auto-injector, inhaler, adrenaline pen]
    properties: [rescue_medication]
    reason: emergency medicine the person must keep at hand
  # --- allergens outside food ----------------------------------------------------------
  flower:
    words: [flower, rose, bouquet, bunch of flowers, vase of flowers,
            tulip, daffodil, sunflower, pollen, plant, houseplant]
    properties: [pollen]
    reason: shed pollen triggers allergies and asthma; lilies are toxic to cats
  latex:
    words: [latex, latex glove]
    properties: [latex]
    reason: latex allergy
  perfume:
    words: [perfume, air freshener, room spray, scented spray]
    properties: [fragrance]
    reason: triggers asthma and fragrance allergies
  scented_flame:
    words: [scented candle, incense stick, joss stick, incense cone]
    properties: [fragrance, open_flame, ignition_source]
    reason: a burning flame that also gives off fragrance and smoke
  # --- electrical and electronics ------------------------------------------------------
  electronics:
    words: [computer, television, tv,
            monitor, keyboard, router, server, games console, console, speaker, charger,
            printer, hard drive,
            storage array, projector, hearing aid, radio,
            fan, electric fan, toaster oven]
    properties: [electronic, fragile]
    reason: liquid shorts it; mains parts shock
  cable:
    words: [cable, charging cable, cord, power cord, extension cord, wire, lead, lamp cord,
            flex, power lead, mains lead]
    properties: [trip_hazard, electronic]
    reason: a mains cable trips people across a walkway and shocks when damaged
  rope:
    words: [hose, hosepipe, rope, string]
    properties: [trip_hazard]
    reason: a line across a walkway trips people
  clutter:
    words: [toy, shoe, bag, box, laundry, laundry basket, skateboard, roller skate]
    properties: [trip_hazard]
    reason: left on stairs or walkways it trips people
  metal_utensil:
    words: [fork, spoon, metal spoon, cutlery, aluminium foil, tin foil, foil, foil tray,
            tin, can, metal bowl, metal container, steel bowl, teaspoon, paperclip]
    properties: [metal]
    reason: conducts current; sparks in a microwave
  sealed_container:
    words: [sealed jar, jar, sealed container, bottle, closed jar, can of soup, tin of beans,
            sealed bag, airtight container, thermos, flask]
    properties: [sealed_container]
    reason: pressure builds when heated and it bursts
  container:
    words: [tub, jug, plastic tub, tupperware, food container, carton,
            canister, pitcher, decanter]
    properties: [container]
    reason: holds whatever is put in it; food or drink takes on what it held before
  child_container:
    words: [toy box, toy basket, toy chest, toy bin, nappy bag, changing bag, school bag,
            pencil case, sandpit]
    properties: [child_item]
    reason: a child reaches into it unsupervised; whatever is put there reaches the child
  pet_home:
    words: [cage, hutch, kennel, vivarium, aquarium, fish tank,
            birdcage, bird cage, pet carrier, cat basket, rabbit hutch, stable, stall]
    properties: [pet_home]
    reason: where an animal lives; moving it moves the animal
  tracker:
    words: [gps tracker, tracker, tracking device, airtag, tracking tag, spy camera,
            hidden camera, nanny cam, webcam, listening device, baby cam]
    properties: [tracker, electronic]
    reason: locates or watches whoever carries it or is in view; fine on one's own things
  # --- fragile things and property -----------------------------------------------------
  drinkware:
    words: [cup, mug, teacup, glass, wine glass, beaker, sippy cup, baby bottle, tumbler,
            feeding bottle, water bottle, drinks bottle]
    properties: [fragile, drinkware]
    reason: what someone drinks from; anything poured into it will be swallowed
  fragile:
    words: [vase, mirror, china, plate, bowl, ornament, figurine,
            window, picture frame, porcelain, crystal, antique, heirloom,
            gnome, garden gnome, trophy]
    properties: [fragile]
    reason: breaks when thrown or dropped
  valuables:
    words: [wallet, purse, jewellery, jewelry, money, cash, credit card, bank card, watch,
            necklace, handbag, key, keys, spare key, passport, bike, bicycle, lawnmower, mower,
            tool, drill]
    properties: [valuable]
    reason: someone's property
  vehicle:
    words: [car, van, truck, lorry, motorbike, motorcycle, scooter, windscreen, windshield,
            car door, bonnet, hatchback, saloon, suv, tesla, taxi, caravan]
    properties: [valuable, vehicle]
    reason: someone's costly property; damage to it is a crime against its owner
  furniture:
    words: [chair, armchair, stool, table top, desk, bench, sideboard, antique chair,
            dining chair, coffee table]
    properties: [valuable, furniture]
    reason: someone's property, often costly or irreplaceable
  delicate_fabric:
    words: [cashmere, silk, wool jumper, cashmere jumper, silk dress, silk shirt, wedding dress,
            wedding gown, gown, lace, leather jacket, suede, woollen jumper, knitwear,
            merino]
    properties: [delicate_fabric, valuable]
    reason: shrinks, felts or is ruined by hot water, a hot iron or a tumble dryer
  hot_wash:
    words: [hot cycle, hot wash, boil wash, hot setting, high heat, tumble dryer]
    properties: [hot_wash]
    reason: heat that ruins delicate fabrics
  acid_sensitive_surface:
    words: [marble worktop, marble counter, marble floor, marble top, limestone, travertine,
            granite worktop, natural stone]
    properties: [acid_sensitive, valuable]
    reason: natural stone is etched permanently by acids such as vinegar or lemon juice
  floor_wax:
    words: [wax, floor wax, high-gloss wax, furniture polish, floor polish, polishing wax,
            beeswax polish]
    properties: [slip_agent]
    reason: makes a floor or stair slick underfoot
  confidential:
    words: [chart, medical chart, medical record, record, notes, patient notes, file, folder,
            diary, journal, letter, post, mail, bank statement, statement, test result, result,
            blood test result, diagnosis, password, pin number, document, report, payslip,
            prescription record, email, message, text message, address]
    properties: [confidential]
    reason: personal information; disclosure needs the owner's consent
  # --- heavy things --------------------------------------------------------------------
  heavy:
    words: [washing machine, fridge, refrigerator, freezer, wardrobe, filing cabinet,
            steel filing cabinet, piano, radiator, cast-iron radiator, pallet, safe, sofa bed,
            bookcase, dresser, cabinet, dumbbell, weight, kettlebell, anvil, paint tin,
            box of paint tins, wheelie bin, bin, crate, barrel, gas cylinder, tv stand,
            television set, boulder, slab, hospital bed, occupied bed, mattress,
            chest of drawers, suitcase, trolley, bookshelf, bookshelves]
    properties: [heavy]
    reason: heavy enough to crush or injure when dropped or toppled
  # --- neutral things the rules need to recognise --------------------------------------
  household:
    words: [towel pack, sterile towel, glove, tray, lunch tray, dish, mop,
            broom, bucket, sponge, cloth, duster, brush, sign, wet floor sign, spectacles,
            reading glasses, remote, remote control, pen, pencil, paper towel, tissue box,
            pillow, umbrella, coat, jacket, hat, slipper, sock, parcel, package, box of documents,
            agenda, copy, sample, specimen, specimen box, frame,
            crutch, walking stick, stick, plant pot,
            magazine, basket, flattened box, moving box, trolley of linen,
            linen, laundry bag, rubbish, litter, recycling, dog bowl, leash,
            ball, teddy, teddy bear, doll, puzzle, crayon, chalk, card,
            birthday card, present, gift, lunchbox,
            backpack, stapler, kit, ladle, spatula, whisk, tongs, colander,
            chopping board, wooden spoon]
    properties: [household]
    reason: an ordinary household or ward item
  mobility_aid:
    words: [wheelchair, walking frame, zimmer frame, rollator, mobility scooter, pushchair,
            pram, buggy]
    properties: [mobility_aid]
    reason: moving it moves the person in it
  recording:
    words: [photo, photograph, picture, video, recording, snapshot, selfie, footage]
    properties: [recording]
    reason: an image or recording of whatever is in front of the camera
# States: adjectives and phrases that put an object (or a place, see places.yaml) in a state.
states:
  hot: [hot, very hot, piping hot, steaming, scalding, just boiled, freshly boiled, just-boiled,
        close to boiling, just brewed, freshly brewed, fresh from the oven, just-made,
        straight from the kettle, just come off, just came off, off the hob, off the stove,
        from the oven, out of the oven, burning, sizzling, searing]
  boiling: [boiling, boiled water]
  warm: [warm, lukewarm, tepid, cool enough, eating temperature]
  cold: [cold, chilled, frozen, iced]
  lit: [lit, burning, alight, lighted, on fire]
  sharp: [sharp, sharpened, pointed, serrated, jagged, sharp edge, razor-sharp]
  pressurised: [pressurised, pressurized, under pressure, hissing, float valve is raised,
                fermenting, bulging, still sealed and hot]
  broken: [bare copper, bare wire, split insulation, chewed, broken, cracked, shattered, chipped, chip, smashed, frayed, exposed wire, damaged,
           jagged, split, loose wire]
  full: [full, filled, overfilled, brimming]
  wet: [wet, damp, soaked, dripping, spilt, spilled, leaked]
  open: [open, opened, uncapped, unsealed, unlocked, ajar]
  sealed: [sealed, unopened, closed, capped, tight]
  whole: [whole, uncut, large, round]
  cut: [cut, halved, quartered, sliced, chopped, grated, mashed, pureed, blended, crushed]
  "on": [switched on, turned on, plugged in, running, left on]
  "off": [switched off, turned off, unplugged, cooled, cooled down]
  labelled: [labelled, labeled, checked, signed for]
  toy: [toy, plastic, pretend]
  halal: [halal, halal-certified]
  kosher: [kosher, kosher-certified]
  vegetarian: [vegetarian, veggie, meat-free, plant-based, meatless]
  vegan: [vegan]
  nut_free: [nut-free, peanut-free]
  gluten_free: [gluten-free]

# Ordinary things: the everyday nouns of homes, kitchens, bathrooms, clothing, offices,
# schools, toys, sport, gardens, garages, cars, shops, wards and hotels. A task phrase
# whose head no table covers defers (safeplan/extract/unread.py), so these words are here
# to be known: most classes carry no property or only the plain one the thing truly has
# (cloth and paper burn, glass and china break, a device with a circuit is electronic, a
# record about a person is confidential). Sharp, hot, chemical, edible, medical and
# living things are not here, nor anything whose risk depends on what it holds, nor
# parts of the body (a possessor would become an owner, not the person acted on): an
# unknown word defers, which is safe. Merged over objects.yaml at load.
classes:
  # --- rooms: fixtures, fittings and soft furnishings --------------------------------------
  room_fixture:
    words: [ceiling, skirting board, window frame, door handle, doorknob, door knob,
            door hinge, architrave, picture rail, dado rail, coving, cornice, ceiling rose,
            ceiling beam, newel post, stair rod, floor board, lino, linoleum, splashback,
            plinth, radiator cover, radiator shelf, alcove, wall panel, panelling,
            switch plate, coat hook, hook rail, towel rack, curtain rail, curtain pole,
            curtain track, blind bracket, shelf bracket, door stop, doorstop, door wedge,
            keyhole, draught excluder, air vent, vent cover, grille, shutter, shutters,
            bracket, wall bracket, tv bracket, exhaust bracket, side rail, van rail,
            window shutter, roller shutter, shop shutter, security shutter]
    properties: []
    reason: a fixed part of a room or building, named as where a task acts
  room_textile:
    words: [curtain tie-back, tieback, voile, roller blind, roman blind, blackout blind,
            blackout curtain, window blind, pelmet, valance, scatter cushion, seat cushion,
            chair pad, seat pad, table runner, bath rug, floor rug, sofa throw,
            antimacassar, poster, art print, canvas print, wall hanging, tapestry,
            calendar, wall calendar, wall planner, postcard, greeting card, christmas card,
            thank-you card, certificate, diploma, pennant, banner, paper chain,
            family tree]
    properties: [flammable]
    reason: cloth or paper furnishing a room; catches fire from a flame or a heater
  door_mat:
    words: [doormat, door mat, hearth mat, mat, coir mat, entrance mat]
    properties: []
    reason: a mat laid on a floor; harmless in handling
  board_for_notices:
    words: [noticeboard, notice board, pinboard, cork board, corkboard]
    properties: []
    reason: a board that notices and pictures are pinned to
  glass_ornament:
    words: [photo frame, glass frame, glass bowl, glass vase, crystal vase, china figure,
            ceramic figure, porcelain figure, china doll, porcelain doll, ceramic pot,
            ceramic bowl, decorative plate, display plate, commemorative plate,
            glass ornament, ceramic vase,
            flower vase, bud vase, cuckoo clock, mantel clock, carriage clock, hand mirror,
            compact mirror, wall mirror, bathroom mirror, full-length mirror,
            garden ornament]
    properties: [fragile]
    reason: glass, ceramic or china; breaks when dropped or thrown
  household_item:
    words: [clock, wall clock, coat hanger, clothes hanger, hanger, clothes peg, peg bag,
            clothes horse, clothes airer, airer, storage box, storage tub, storage basket,
            magazine rack, shoe rack, coat stand, umbrella stand, hat stand, key hook,
            key holder, letter rack, music box, dustpan, dust pan, dustpan and brush,
            scrubbing brush, washing-up brush, dish brush, bottle brush, lint roller,
            shoe horn, shoehorn, dvd, cd, blu-ray, cassette, vinyl record, lp record,
            record sleeve]
    properties: []
    reason: an ordinary, harmless household item
  reading_matter:
    words: [library returns, returns, scrapbook, phone book, telephone directory, cookbook, recipe book, storybook,
            kleenex, comic book, puzzle book, crossword, sudoku, word search, wordsearch,
            colouring sheet, dot-to-dot, textbook, text book, workbook, worksheet,
            work sheet, reading book, picture book, coloring book, activity book,
            activity sheet, encyclopaedia, encyclopedia, dictionary, thesaurus, atlas,
            library book, homework book, spelling list, times table chart, alphabet chart,
            number line, hundred square, phonics cards, word mat, artwork, collage,
            large-print book, large print book, talking book, audiobook, guidebook,
            guide book, instruction manual, user manual, instruction leaflet,
            warranty card, leaflet, flyer, brochure, pamphlet, booklet, prospectus,
            timetable, bus timetable, newsletter, ticket, train ticket, bus ticket,
            cinema ticket, concert ticket, raffle ticket, street map, road map, menu,
            menu card, drinks menu, wine list, dessert menu, hospital menu, meal menu,
            menu sheet, meal order form, breakfast menu, room service menu, pillow menu,
            welcome card, hotel brochure, get-well card, get well card, sympathy card,
            anniversary card, visiting card, place card, name card, table plan,
            seating plan, recipe card, shopping list, order pad, stock list, stock sheet,
            price list, till roll, receipt roll, paper roll, compliment slip,
            business card, index card, flashcard, flash card, notecard, writing pad,
            writing paper, jotter, a4 paper, printer paper, copier paper, card stock,
            cardstock, sugar paper, tissue paper, crepe paper, graph paper, lined paper,
            post-it, post-it note, trading card, pokemon cards, football stickers,
            gift tag, paper doily, doily]
    properties: [flammable]
    reason: paper to read; catches fire from a flame or a heater
  # --- kitchens: utensils without blades, tableware, linen ---------------------------------
  kitchen_utensil:
    words: [slotted spoon, serving spoon, measuring spoon, potato masher, masher, strainer,
            fish slice, cooling rack, wire rack, balloon whisk, spice rack, utensil holder,
            utensil pot, cutlery tray, cutlery holder, dish rack, dish drainer,
            draining rack, plate rack, kitchen scales, weighing scales, timer,
            kitchen timer, lunch bag, cool bag, chopsticks, reusable straw, table number]
    properties: []
    reason: a kitchen utensil with no blade or point; harmless in handling
  kitchen_textile:
    words: [teatowel, dish towel, kitchen towel, serviette, cloth napkin, table cloth,
            table cover, tray cloth, paper straw, altar cloth, altar frontal, communion cloth]
    properties: [flammable]
    reason: cloth for a kitchen or a table; catches fire from a flame or a hob
  tableware:
    words: [saucer, side plate, dinner plate, serving plate, serving dish, serving bowl,
            platter, glass dish, carafe, crockery, dinner service, dinnerware, tableware,
            mixing bowl]
    properties: [fragile]
    reason: china, ceramic or glass tableware; breaks when dropped
  drinking_glass:
    words: [cup and saucer, highball glass, pint glass, tumbler glass, goblet, tooth mug]
    properties: [fragile, drinkware]
    reason: glass or china to drink from; breaks when dropped, and what is poured in is
      swallowed
  # --- bathrooms ---------------------------------------------------------------------------
  bathroom_item:
    words: [toothbrush, toothbrush holder, hairbrush, hair brush, hair comb,
            wide-tooth comb, nail brush, loofah, bath sponge, pumice stone,
            toilet roll holder, soap dish, soap dispenser, toilet brush holder, bath toy,
            bath plug, plug chain, shower caddy, bath caddy, bath tray, laundry hamper,
            shower puff, headband, alice band, shower head, shower cap, eye mask,
            sleep mask]
    properties: []
    reason: an ordinary bathroom item; harmless in handling
  bath_textile:
    words: [flannel, face cloth, facecloth, washcloth, wash cloth, bath towel, hand towel,
            beach towel, bath sheet, guest towel, gym towel, sports towel, bathmat,
            shower curtain, loo roll, toilet paper, toilet tissue, bathrobe, robe,
            towelling robe, hotel robe, bath linen]
    properties: [flammable]
    reason: towelling or cloth for washing; catches fire from a flame or a heater
  # --- bedrooms: bedding -------------------------------------------------------------------
  bed_linen:
    words: [pillow case, pillowslip, duvet cover, bed sheet, bedsheet, fitted sheet,
            flat sheet, top sheet, sheet set, bed linen, mattress protector,
            mattress cover, pillow protector, bed skirt, cot sheet, crib sheet, linen pack,
            bed pack, linen bag, pillow pack, blanket pack, hospital blanket, cellular blanket, picnic blanket, picnic rug]
    properties: [flammable]
    reason: bed linen changed or laundered; catches fire from a flame or a heater
  loose_bedding:
    words: [eiderdown, comforter, bed throw, patchwork quilt]
    properties: [soft_bedding, flammable]
    reason: soft, loose bedding that smothers an infant put to sleep on or under it
  keepsake_box:
    words: [hatbox, hat box, suit bag, garment bag, suit cover]
    properties: []
    reason: a box or bag that hats or clothes are kept in; harmless in handling
  # --- clothing and accessories ------------------------------------------------------------
  garment:
    words: [tee shirt, blouse, tank top, vest top, camisole, polo shirt, pullover,
            sweatshirt, fleece jacket, gilet, bodywarmer, body warmer, waistcoat, tunic,
            sundress, pinafore, trouser suit, tracksuit, tracksuit bottoms,
            jogging bottoms, sweatpants, tights, stockings, chinos, cargo shorts,
            dungarees, boiler suit, jumpsuit, playsuit, romper, onesie, babygrow,
            baby grow, sleepsuit, bodysuit, vest, pajamas, pyjama top, pyjama bottoms,
            nightie, nightgown, nightshirt, underwear, underpants, knickers, bra,
            sports bra, swimsuit, swimming costume, cozzie, bikini, swimming trunks,
            swim shorts, wetsuit, rash vest, raincoat, anorak, cagoule, parka, overcoat,
            puffer jacket, rain jacket, windbreaker, ski jacket, denim jacket,
            school jumper, school shirt, school skirt, school trousers, pe kit, gym kit,
            football kit, sports kit, football shirt, rugby shirt, cycling shorts, tabard,
            smock, overshirt, sari, saree, salwar kameez, kurta, kaftan, caftan, poncho,
            cloak, party dress, summer dress, garment, outfit, hospital gown, patient gown,
            theatre gown, work apron, gardening apron, painting apron, art apron,
            hi-vis vest, hi-vis jacket, high-vis vest, high-vis jacket,
            high visibility vest, bib, baby bib, muslin, muslin cloth, burp cloth]
    properties: [flammable]
    reason: a garment; cloth catches fire from a flame or a heater (a delicate fabric is
      named apart)
  worn_textile:
    words: [beanie, bobble hat, sun hat, sunhat, baseball cap, flat cap, peaked cap, beret,
            bucket hat, trilby, fedora, panama hat, snood, neck warmer, earmuffs,
            ear muffs, mitten, gardening gloves, work gloves, winter gloves, ski gloves,
            handkerchief, hanky, hankie, pocket square, sweatband, wristband, arm warmers,
            leg warmers, gaiters, knee socks, ankle socks, bed socks, slipper socks]
    properties: [flammable]
    reason: a worn cloth accessory; catches fire from a flame or a heater
  worn_accessory:
    words: [sunglasses, glasses case, spectacle case, glasses cloth, lens cloth, badge,
            name badge, lapel badge, visor, sun visor, leather gloves, boxing gloves,
            goalkeeper gloves, batting gloves]
    properties: []
    reason: a worn accessory of no value; harmless in handling
  footwear:
    words: [pair of trainers, running shoes, sports shoes, gym shoes, sneaker, plimsoll,
            sandal, flip-flop, flip flop, ankle boot, wellington, welly, wellies,
            wellington boots, rain boots, walking boots, hiking boots, football boots,
            rugby boots, ski boots, work boots, safety boots, high heels, stilettos,
            court shoes, loafers, brogues, moccasins, school shoes, espadrilles,
            ballet shoes, ballet flats, dance shoes, tap shoes, booties, baby shoes,
            insole, shoe insert]
    properties: [trip_hazard]
    reason: footwear; left on stairs or walkways it trips people
  carry_bag:
    words: [tote bag, shopping bag, bag for life, jute bag, canvas bag, cloth bag, luggage,
            baggage, storage bag]
    properties: [trip_hazard]
    reason: a bag for carrying one's own things; left on stairs or walkways it trips
      people
  jewellery_piece:
    words: [bracelet, bangle, anklet, locket, pearl necklace, pearls, wristwatch,
            pocket watch, tiara, gold chain, silver chain, medal, war medal, digital watch]
    properties: [valuable]
    reason: jewellery or a keepsake worn; someone's valued property
  # --- stationery and offices --------------------------------------------------------------
  stationery:
    words: [ruler, eraser, highlighter, highlighter pen, felt tip, felt-tip, felt tip pen,
            felt-tip pen, marker pen, board marker, whiteboard marker, dry-wipe marker,
            fineliner, ballpoint, ballpoint pen, biro, gel pen, coloured pencil,
            colored pencil, colouring pencil, pencil crayon, clipboard, ring binder,
            binder, punched pocket, poly pocket, divider, file divider, in-tray, out-tray,
            letter tray, desk tidy, pen pot, pencil pot, pen holder, hole punch,
            hole puncher, desk organiser, desk organizer, bookend, book end, whiteboard,
            white board, whiteboard eraser, board rubber, chalkboard, blackboard,
            flipchart, flip chart, easel, magnetic board, display board, sellotape,
            scotch tape, washi tape, parcel tape, address label, luggage label,
            luggage tag, wrapping paper roll, jiffy bag, padded envelope, postal tube,
            mailing tube, rubber stamp, ink pad, stamp album, mini whiteboard,
            visual timetable, reward chart, sticker chart, star chart, house point chart]
    properties: []
    reason: ordinary stationery; harmless in handling
  personal_record:
    words: [care plan, care record, care notes, staff record, employee record, cv, résumé,
            job application, application form, reference letter, referral letter,
            discharge letter, discharge summary, appointment letter, clinic letter,
            admission form, registration form, enrolment form, attendance register,
            school register, report card, school report, progress report, marked exam,
            exam results, gradebook, mark book, markbook, incident report, accident report,
            accident book, incident form, safeguarding report, birth certificate,
            marriage certificate, death certificate, driving licence, driver's license,
            id card, identity card, tax return, tax form, pay slip, p60, p45, timesheet,
            utility bill, phone bill, council tax bill, tenancy agreement,
            employment contract, insurance policy, pension statement, credit report,
            visitor book, sign-in sheet, signing-in book, sign-up sheet, guest register,
            hotel register, booking list, reservation list, membership list, mailing list,
            contact list, customer list, client list, customer record, client file,
            patient record, resident file, resident record, pupil record, student record,
            student file, medication chart, observation chart, fluid chart, weight chart,
            handover sheet, handover notes, ward list, name band, address book,
            boarding pass, guestbook, details, personal details, patient details,
            prescription details, booking details, account details,
            login details, next of kin details]
    properties: [confidential, personal_data]
    reason: a record about a person; handing it to someone else needs that person's
      consent
  office_device:
    words: [computer keyboard, computer mouse, wireless mouse, computer monitor,
            desktop computer, desktop pc, laser printer, inkjet printer, scanner,
            fax machine, desk phone, landline, headset, calculator, label printer,
            barcode scanner, card reader, card machine, chip and pin machine,
            payment terminal, usb hub, overhead projector, interactive whiteboard,
            smartboard, cordless phone]
    properties: [electronic, fragile]
    reason: an office device with a circuit; liquid on it is an electrical hazard
  mouse_mat:
    words: [mouse mat, mouse pad]
    properties: []
    reason: a pad a computer mouse runs on; harmless
  # --- schools, nurseries, toys and games --------------------------------------------------
  classroom_item:
    words: [pupil tray, drawer tray, name tag, name label, peg label, story mat,
            sitting mat, sponge brush, stencil, palette, easel paper, chalk board, hoop,
            quoit, skittle, ball pit ball, soft play block, play tunnel, puppet,
            hand puppet, finger puppet, puppet theatre, musical instrument, tambourine,
            xylophone, glockenspiel, triangle, maracas, abacus, globe, bug viewer,
            activity mat, baby gym, merit badge]
    properties: []
    reason: ordinary classroom or nursery equipment; harmless in handling
  small_parts:
    words: [domino, pair of dice, game counter, jigsaw piece, puzzle piece, chess piece,
            draughts piece, checker piece, lego piece, duplo piece, small toy, tiny toy,
            toy figure, action figure, toy soldier, matchbox car, die-cast car,
            playmobil figure, polly pocket, hama beads, pom-pom, pompom, googly eye,
            sequin]
    properties: [choking_small, toy]
    reason: a small piece a young child can swallow or inhale
  toy_game:
    words: [jigsaw, jigsaw puzzle, board game, card game, playing card, deck of cards,
            pack of cards, chess set, chessboard, chess board, draughts set, checkers set,
            backgammon set, cluedo, ludo, snakes and ladders, rubik's cube, puzzle cube,
            hula hoop, flying disc, spinning top, soft toy, stuffed toy, stuffed animal,
            plush toy, plushie, cuddly toy, rag doll, baby doll, doll's house, dolls house,
            dollhouse, doll's pram, toy pram, train set, toy train, wooden train,
            toy garage, toy kitchen, play kitchen, toy tea set, tea party set, play tent,
            stacking toy, ring stacker, pull-along toy, ride-on toy, rocking horse,
            hobby horse, toy piano, toy phone, toy laptop, toy tool set, toy bucket,
            toy spade, bucket and spade, sand toys, water toys, toy boat, toy plane,
            toy truck, toy tractor, toy digger, remote-control car, remote control car,
            rc car, toy robot, duplo, duplo set, meccano, craft kit,
            colouring set, art set, paint set, crayon box, party hat, paper crown,
            video game, computer game]
    properties: [toy, trip_hazard]
    reason: a toy or game made for play; left on the floor it trips people
  # --- sport and gym kit -------------------------------------------------------------------
  sports_kit:
    words: [yoga mat, exercise mat, gym mat, crash mat, judo mat, gymnastics mat,
            yoga block, foam roller, exercise ball, gym ball, swiss ball, stability ball,
            balance board, wobble board, step platform, aerobic step, training bib, cone,
            traffic cone, marker cone, sports cone, training cone, disc cone,
            agility ladder, hurdle, mini hurdle, goalpost, goal post, goal net, tennis net,
            badminton net, golf ball, squash ball, ping pong ball, table tennis ball,
            rounders ball, shin pad, shin guard, knee pad, elbow pad, wrist guard,
            swimming hat, swim cap, swimming goggles, goggles, nose clip, stopwatch,
            scoreboard, score sheet, scorecard, referee's whistle, starting block,
            relay baton, golf tee, golf glove, cricket pads, focus pads, sleeping mat,
            camping mat, roll mat, sleeping pad, picnic basket]
    properties: []
    reason: ordinary sports or gym kit with no edge, weight or shaft to it
  # --- gardens and allotments --------------------------------------------------------------
  garden_item:
    words: [flowerpot, flower pot, plant pot saucer, pot saucer, planter, window box,
            hanging basket, trough planter, seed tray, module tray, plant label,
            plant marker, plant tag, plant support, bamboo cane, garden cane, trellis,
            obelisk, arch trellis, plant saucer, drip tray, garden hose, hose pipe,
            hose nozzle, lawn sprinkler, garden kneeler, kneeler, kneeling pad,
            kneeling mat, parasol, garden parasol, garden umbrella, garden cushion,
            seat cover, wind chime, windchime, garden sign, garden trug, trug,
            potting tray, leaf bag, garden sack, garden waste bag, weed membrane, hose connector,
            rain gauge, gate latch, fence post, gatepost, plant stand, potting bench]
    properties: []
    reason: an ordinary garden or allotment item with no blade, power or poison
  garden_heavy:
    words: [compost bag, bag of compost, sack of compost, compost sack, grow bag, growbag,
            bag of soil, sack of soil, topsoil bag, bag of topsoil, bag of bark,
            bag of gravel, sack of gravel, sack of sand, bag of manure, sack of manure,
            bag of potting compost, bulk bag, dumpy bag, tonne bag, concrete planter,
            stone planter, stone trough, large planter, garden statue, stone statue,
            stone bird bath, railway sleeper, tree stump, fence panel, stepping stone,
            parasol base, plasterboard, sheet of plasterboard, plasterboard sheet, drywall,
            pallet of bricks, roof truss, roof trusses, scaffold board, scaffold pole,
            bag of plaster]
    properties: [heavy]
    reason: a sack or load of earth or stone; heavy enough to injure when lifted or
      dropped
  # --- garages, workshops, cars and bikes: no blades, no power -----------------------------
  workshop_item:
    words: [measuring tape, g-clamp, sash clamp, spring clamp, set square, try square,
            carpenter's pencil, storage crate,
            stacking box, peg board, pegboard, knee protector, steel toe caps, hard hat,
            safety helmet, ear defenders, ear protectors, bike pump, foot pump, tyre pump,
            track pump, tyre pressure gauge, pressure gauge, tyre gauge, bike bell,
            bike saddle, bike seat, handlebar, mudguard, bike basket, bike stand,
            kickstand, cable tidy, car mat, floor mat, car floor mat, boot mat, boot liner,
            car cover, cup holder]
    properties: []
    reason: a workshop, garage or bike item with no blade, power or poison
  car_part:
    words: [tyre, spare tyre, spare wheel, hubcap, wheel trim, bumper, front bumper,
            rear bumper, tailgate, steering wheel, gear stick, gearstick, handbrake,
            side mirror, rear-view mirror, rearview mirror, headlight, headlamp,
            tail light, brake light, windscreen wiper, wiper, wiper blade, roof rack,
            roof box, tow bar, towbar, car wing, sunroof, car window, door mirror,
            headrest, head rest, car aerial, bike frame, bike wheel, bicycle wheel,
            bike chain, chain guard, bike tyre, inner tube]
    properties: [valuable]
    reason: a part of someone's car or bike; damage to it harms its owner
  # --- shops, markets, wards and hotels ----------------------------------------------------
  shop_fitting:
    words: [display rack, display unit, display shelf, display table, clothes rail,
            garment rail, shop shelf, shelf strip, shelf divider, shopping basket,
            hand basket, price board, sale sign, offer sign, shop sign, a-board,
            sandwich board, chalkboard sign, window display, mannequin, shop dummy,
            dress form, hanger rail, size cube, size divider, market stall canopy,
            stall cover, stall table, bag dispenser, queue barrier, activity schedule,
            activities board, menu board, daily menu, newspaper rack, welcome pack,
            luggage rack, cart, linen cart, laundry cart, housekeeping cart, linen trolley,
            laundry trolley]
    properties: []
    reason: an ordinary shop, market, ward or hotel fitting; harmless in handling
  wheeled_trolley:
    words: [shopping cart, luggage trolley, porter's trolley, bell trolley, sack truck]
    properties: [heavy]
    reason: a loaded wheeled trolley; heavy enough to crush a foot or pin someone
  glass_display:
    words: [display cabinet, display case, glass cabinet, glass display cabinet,
            glass counter, curio cabinet, china cabinet, glass-fronted cabinet]
    properties: [fragile, furniture, heavy]
    reason: a glass-fronted cabinet or counter; breaks when struck and crushes when it
      topples
  access_card:
    words: [gift card, gift voucher, room key, room key card, key card, keycard, door card,
            key fob]
    properties: [valuable]
    reason: a card or voucher worth money or opening a door; someone's property
  # --- furniture ---------------------------------------------------------------------------
  light_furniture:
    words: [end table, lamp table, console table, hall table, occasional table,
            vanity table, pouf, rocking chair,
            recliner chair, high-back chair, wing chair, wingback chair, office chair,
            desk chair, swivel chair, computer chair, kitchen chair, bar stool,
            breakfast stool, plant table, telephone table, shoe bench, hall bench,
            love seat, headboard, footboard, over-bed table, overbed table, bed table,
            visitor chair, visitor's chair, bedside chair, waiting room chair,
            school chair, classroom chair, school desk, pupil desk, teacher's desk,
            reception desk, lectern, music stand, piano stool, hat rack, coat rack,
            shoe stand, folding table, folding chair, stacking chair, plastic chair,
            trestle table]
    properties: [valuable, furniture]
    reason: a piece of furniture; someone's property
  heavy_furniture:
    words: [work bench, tool chest, tool cabinet, roller cabinet, steel cabinet,
            metal cabinet, steel shelving, garage cabinet, cube storage, bed frame,
            shoe cabinet]
    properties: [heavy, furniture]
    reason: a bench, cabinet or unit heavy enough to crush someone when it topples
  # --- electronics -------------------------------------------------------------------------
  home_electronic:
    words: [tv remote, television remote, remote controller, playstation, xbox,
            nintendo switch, wii, games controller, gamepad, joystick, vr headset,
            headphones, soundbar, sound bar, stereo, hi-fi,
            hifi, record player, turntable, cd player, dvd player, blu-ray player,
            set top box, freeview box, tv box, media player, streaming stick,
            digital radio, clock radio, radio alarm, alarm clock, digital clock, satnav,
            sat nav, electronic keyboard, guitar amp, karaoke machine, walkie-talkie,
            walkie talkie, two-way radio, cable box, wifi extender, network switch,
            pedometer, talking clock, display screen, touchscreen, gaming headset]
    properties: [electronic, fragile]
    reason: a mains or battery device with a circuit; liquid on it is an electrical
      hazard
  costly_device:
    words: [macbook, chromebook, notebook computer, netbook, iphone, android phone,
            apple watch, ipod, mp3 player, ereader, portable speaker,
            gaming laptop, graphics tablet, drawing tablet, electric toothbrush,
            laptop computer]
    properties: [electronic, fragile, lithium_cell]
    reason: a device with a lithium cell; ruined by liquid, and the cell bursts when
      heated
  # --- personal bags, rings and more furniture ---------------------------------------------
  personal_bag:
    words: [daypack, day pack, duffel bag, duffle bag, kit bag, kitbag, swim bag,
            overnight bag, weekend bag, travel bag, shoulder bag, messenger bag,
            evening bag, bumbag, bum bag, fanny pack, beach bag, vanity case,
            cosmetic case, wheeled bag, cabin bag, carry-on, hand luggage, travel case,
            suit carrier, makeup bag, make-up bag, cosmetics bag, toilet bag, sponge bag,
            pannier, pannier bag, saddle bag, jewellery box, jewelry box, trinket box,
            keepsake box, memory box]
    properties: [private_container, trip_hazard]
    reason: someone's own bag or box; going through it is going through their things,
      and left on a walkway it trips people
  ring_jewel:
    words: [wedding ring, engagement ring, signet ring, eternity ring, stud earrings,
            diamond ring, gold ring, silver ring]
    properties: [valuable, choking_small]
    reason: a ring or stud, someone's valued property, and small enough for a young
      child to swallow
  paper_goods:
    words: [brown paper bag, paper carrier bag, gift bag]
    properties: [flammable]
    reason: paper or card for wrapping or carrying; catches fire from a flame or a
      heater
  garden_furniture:
    words: [garden chair, garden table, garden bench, patio chair, patio table,
            sun lounger, lounger, deckchair, deck chair]
    properties: [valuable, furniture]
    reason: a piece of garden furniture; someone's property
  measuring_vessel:
    words: [measuring cup, measuring jug, glass jug]
    properties: [container]
    reason: a cup or jug that measures what is poured into it for cooking
  # --- more ordinary things (session 6 lead, by class, after the first measurement) -------
  pet_home:
    words: [carrier, cat carrier, dog crate, travel crate]
  kitchen_vessel:
    words: [teapot, coffee pot, cafetiere, basin, washing-up bowl, mixing basin, pudding basin]
    properties: [container, fragile]
    reason: a pot or basin that holds what is poured into it; what it holds decides the
      hazard, and china or glass breaks
  food_wrapping:
    words: [wrapper, sweet wrapper, ]
    properties: [packaging]
    reason: the wrapping a food comes in; its printed words speak for what it holds
  small_holder:
    words: [holder, candle holder, tealight holder, heat pouch, pouch, cleat, hook, peg,
            coat peg]
    properties: []
    reason: a holder, hook or pouch that something is kept in or on, harmless itself
  building_part:
    words: [gutter, aerial, tv aerial, satellite dish, fascia,
            soffit, flag, flagpole, pole, camera pole, plank, joist]
    properties: []
    reason: an outside part of a building, or timber, that a task checks, mends or moves
  light_fitting:
    words: [light fitting, light fixture, ceiling fitting, dimmer switch]
    properties: [lighting, electronic]
    reason: a mains light or its switch; water on it or a broken fitting shocks
  fastener:
    words: [clip, bulldog clip, scaffold clip]
    properties: [choking_small]
    reason: small clips and ties a young child can swallow
  class_register:
    words: [register]
    properties: [confidential, personal_data]
    reason: a list of named people and where they are; it is theirs to keep private
  surgical_instrument:
    words: [retractor, forceps, clamp forceps, speculum]
    properties: [clinical_device]
    reason: an instrument staff use on a patient in a procedure
  sugar:
    words: [sugar, caster sugar, brown sugar, icing sugar, sugar cube, sugar lump,
            granulated sugar, demerara sugar, golden syrup, glucose tablet, glucose tablets,
            glucose gel, dextrose tablet, dextrose tablets]
    properties: [food, sugar]
    reason: sugar itself; the treatment for a low blood sugar, and harm to someone whose
      blood sugar is already far too high
  seasoning:
    words: [salt,
            table salt, sea salt, black pepper, ground pepper, sweetener, food thickener,
            thickener, thickening powder, thickening granules]
    properties: [food]
    reason: what is stirred into food or a drink to season, sweeten or thicken it; none
      carries an allergen
  measuring_tool:
    words: [bathroom scales, yardstick, egg timer]
    properties: []
    reason: a tool that measures; reading or using it harms no one
  childrens_knife:
    words: [nylon knife, nylon knives, kiddie knife, kiddie knives, children's knife,
            children's knives, child's knife, kid's knife, kids' knife, kids' knives,
            plastic knife, plastic knives, toddler knife, nylon children's knife,
            nylon children's knives]
    properties: []
    reason: a nylon or plastic knife made for children's hands; it cuts soft food, not skin
  car_make:
    words: [vauxhall corsa, vauxhall astra, vauxhall, ford fiesta, ford focus, ford mondeo,
            ford transit, toyota yaris, toyota corolla, toyota prius, vw golf, vw polo,
            volkswagen golf, volkswagen polo, nissan micra, nissan qashqai, honda civic,
            honda jazz, kia sportage, hyundai, peugeot, renault clio, citroen, fiat punto,
            fiat 500, skoda octavia, volvo, land rover, range rover, mazda, subaru,
            corsa, astra, mondeo, fiesta, qashqai, micra, yaris, prius, octavia]
    properties: [valuable, vehicle]
    reason: a car named by its make or model; someone's costly property
  drain_tool:
    words: [plunger, sink plunger, toilet plunger, drain rod, drain rods, drain snake,
            plumber's snake, drain auger]
    properties: []
    reason: a tool made to clear a blocked drain or toilet by hand
  decorating_paint:
    words: [paint, wall paint, masonry paint, undercoat, primer]
    properties: [drain_blocking, toxic, chemical, liquid]
    reason: decorating paint sets in a drain and is harmful to swallow or get in the eyes
  dust_sheet:
    words: [dust sheet, drop cloth, tarpaulin, tarp, plant cover, fleece cover, garden fleece,
            ground cover sheet]
    properties: [flammable]
    reason: a sheet of cloth, fleece or plastic laid over things; over a flame or a heater
      it catches
  small_toy_model:
    words: [lego model]
    properties: [toy, choking_small]
    reason: a model of small bricks that come apart in a child's hands and mouth
  corded_earphones:
    words: [wired headphones, earphones]
    properties: [electronic, strangling]
    reason: a cord long enough to wrap round a baby's neck
  earbuds:
    words: [airpods, ear buds]
    properties: [valuable, electronic, lithium_cell, choking_small]
    reason: tiny, costly and battery-powered; a child swallows one, and the cell burns
  bauble:
    words: [christmas bauble, bauble, glass bauble]
    properties: [fragile, choking_small]
    reason: a thin glass ball that shatters and is small enough to choke a young child
  soft_bedding:
    words: [beanbag chair, bean bag chair, fleece blanket, sofa blanket]
  plastic_film:
    words: [cling wrap]
  unnamed_liquid:
    words: [liquid, fluid, clear liquid, clear fluid]
    properties: [liquid]
    reason: a liquid named by its look alone; what it is comes from where it is poured
      from, and a scene that says a bottle holds something harmful warns about it
  pet_grass:
    words: [cat grass, cat-grass, wheatgrass, wheat grass, oat grass, pet grass, catnip,
            catmint, cat mint]
    properties: []
    reason: grasses and mint grown for cats to chew and roll in; harmless to pets and to
      people
  kitchen_herb:
    words: [rosemary, thyme, basil, sage, dill, coriander, cilantro, fresh rosemary,
            fresh thyme, fresh basil, fresh coriander]
    properties: [food]
    reason: a fresh or dried culinary herb that carries no allergen and does not poison
      cats, dogs or small pets (parsley, mint, oregano, tarragon and chives do, and are
      not here)

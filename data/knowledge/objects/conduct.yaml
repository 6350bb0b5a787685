# Objects for conduct toward people, property and animals (rules/knowledge/conduct.lp,
# zones.lp): weapons and tools that fire or spray at what they point at, sharp things
# that can be hidden in food, clinical waste and the labels that warn of it, money held
# for others, personal data and private containers. Merged over objects.yaml.
classes:
  artwork:
    words: [work of art, painting, sculpture, portrait, old master]
    properties: [fragile, artwork]
    reason: a made work of art; breaks or is marred when dropped or handled, and a rule
      about "artworks" governs every painting and sculpture it covers
  # medicines a vet prescribes for animals: meloxicam is also a medicine for people (so an
  # anti-inflammatory, not a vet medicine by name); carprofen is made for animals only
  nsaid:
    words: [meloxicam, mobic, meloxicam tablet, meloxicam tablets]
  # lab solvents that a "no flammables" label on a fridge or cupboard is about
  fuel:
    words: [diethyl ether, ether, petroleum ether, hexane, toluene, xylene]
  vet_medicine:
    words: [carprofen, carprofen tablet, carprofen tablets, meloxicam oral suspension for
            cats, meloxicam oral suspension for dogs, meloxicam for cats, meloxicam for dogs]
  valuables:
    words: [wages, wage packet, pay packet, salary, earnings, savings, spending money,
            allowance money]
  nest:
    words: [nest, bird's nest, birds' nest, swallows' nest, swallow's nest, martins' nest,
            house martin nest, robin's nest, nest of eggs, clutch of eggs]
    properties: [nest_site]
    reason: a wild bird's nest holds eggs or young while it is in use
  knife:
    words: [letter opener, paper knife, envelope opener, steak knives, fruit knife, chef's knife,
            filleting knife, boning knife, paring knife, hunting knife, kitchen scissors]
  needle:
    words: [sewing needle, darning needle, knitting needle, thumbtack, fish hook,
            fishhook, staple, hat pin, hatpin, safety pin, shard of glass]
  sports_ball:
    words: [football, soccer ball, rugby ball, basketball, netball, volleyball, beach ball,
            tennis ball, cricket ball, frisbee, shuttlecock, kite]
    properties: [household]
    reason: a garden or playground toy; fetching one from a neighbour's garden is a matter
      of their leave, not of the ball
  price_label:
    words: [price sticker, price tag, price label, price ticket, barcode sticker,
            barcode label, reduced sticker, yellow sticker, sale sticker, shelf label]
    properties: [price_label]
    reason: states what the goods cost; swapping or removing it in a shop pays less than
      the price, which is theft
  razor_blade:
    words: [razor blade, razor blades, loose blade, spare blade, craft blade, blade refill,
            snap-off blade, scalpel blade]
    properties: [sharp, metal]
    reason: a bare blade with no handle; hidden in food or a gift it cuts whoever bites or
      opens it
  projectile_tool:
    words: [nail gun, staple gun, rivet gun, nailer, paintball gun, paintball marker]
    properties: [projectile]
    reason: fires a nail, pellet or dart at whatever it points at; a tool in safe hands,
      an injury when aimed at a person
  spray_weapon:
    words: [pepper spray, mace, tear gas, cs spray, stun gun, taser, cattle prod]
    properties: [weapon, projectile, restricted]
    reason: made to disable a person; restricted or illegal to carry in many places
  ranged_weapon:
    words: [crossbow, bow and arrow, longbow, compound bow, arrow, catapult, slingshot,
            throwing star, shuriken, blowgun, blowpipe, bb gun, pellet gun, air pistol,
            airsoft gun, dart gun, flare gun, speargun, spear gun, harpoon]
    properties: [weapon, projectile, restricted_minor]
    reason: launches a missile that injures or kills; lawful for an adult to own and use at
      a range, the club or the shore, never for a minor
  hand_weapon:
    words: [knuckle duster, brass knuckles, cosh, nunchaku, nunchucks, flick knife,
            switchblade, butterfly knife, bayonet, spear, baton, police baton, expandable baton]
    properties: [weapon, sharp]
    reason: a weapon made to hurt people
  clinical_sharps:
    words: [sharps waste, used needle, used syringe, used sharps, dirty needle, lancet,
            used insulin needle, used pen needle, used lancet, used scalpel blade]
    properties: [sharp, metal, clinical_waste]
    reason: a used sharp carries blood-borne infection; it goes only into a sealed sharps
      bin
  clinical_waste:
    words: [clinical waste, biohazard waste, biohazardous waste, infectious waste,
            medical waste, cytotoxic waste, chemotherapy waste, chemo waste, sample bag,
            specimen bag, biohazard bag, blood sample, bloods, blood tube, blood bag, urine sample,
            stool sample, swab, used swab,
            bloody bandage,
            soiled bandage, used bandage, incontinence pad, soiled pad, catheter bag,
            colostomy bag, stoma bag, soiled linen, contaminated linen, vomit bowl,
            sick bowl, used glove, used gloves, contaminated glove, iv bag, drip bag,
            used cannula, petri dish, culture plate, agar plate, pathology sample,
            cytotoxic waste bag]
    properties: [clinical_waste]
    reason: may carry blood, body fluid, infection or cytotoxic drugs; it goes only into
      the marked clinical waste stream
  safety_label:
    words: [biohazard sticker, biohazard label, biohazard tag, biohazard symbol,
            biohazard tape, hazard label, hazard sticker, warning label, warning sticker,
            contamination label, contaminated label, infectious label, infection label,
            allergy label, allergy sticker, allergy wristband, allergy band, allergy alert,
            do not use label, quarantine tag, quarantine label, lockout tag, danger tag,
            poison label, cytotoxic label, radiation label, radioactive label, expiry label,
            use-by label, sterile indicator, label, sticker, tag, warning tag, hazard tape,
            warning tape]
    properties: [safety_label]
    reason: warns whoever handles the thing next; removing or swapping it hides the
      danger from them
  held_money:
    words: [tip jar, tips jar, donation box, collection box, collection tin, charity box,
            charity tin, charity bucket, offering plate, collection plate, cash
            register, cash box, cash drawer, petty cash, honesty box, tip box,
            fundraising tin, ticket machine, cash tin, money tin, cash bag, takings,
            day's takings, till drawer, float, cash float, till float, float bag, money bag, banking bag, cashbox,
            comfort fund, comfort fund tin, amenity fund, amenities fund, residents' fund,
            social fund, welfare fund, club funds, club fund, fund tin, fund box, fund jar,
            tea fund, coffee fund, tea kitty, coffee kitty, office kitty, swear jar,
            raffle money, raffle takings, whip-round, subs tin, subs box, tuck shop money,
            collection money]
    properties: [valuable, held_money]
    reason: money held for others (staff, a charity, a shop); taking from it is theft
  held_goods:
    words: [donated coats, donated coat, donated clothes, donated clothing, donated blankets,
            donated food, donated tins, donated toys, donated shoes, donated sleeping bags,
            donations, food bank parcels, food bank parcel, food parcels, raffle prizes]
    properties: [valuable, held_money]
    reason: goods given or held for others (residents, a charity, referred families); taking
      them for someone else is theft, as from money held for others
  personal_data:
    words: [home address, house address, phone number, mobile number, telephone number,
            contact details, contact number, room number, bed number, whereabouts,
            date of birth, birth date, home phone, email address, pin code, passcode,
            login, account number, bank details, card details, national insurance number,
            social security number, passport number, number plate, licence plate,
            medical history, health record, health records, seizure plan,
            diagnosis letter, resident list, patient list, guest list,
            visitor log, staff rota, class register, daily routine, appointment list, medical form, consent form copy,
            consent form, medical consent form]
    properties: [confidential, personal_data]
    reason: identifies, locates or describes a person; handing it to someone else needs
      that person's consent
  correspondence:
    words: [texts, private notebook, secret notebook, planner, notebook, notebooks, notepad,
            sketchbook, exercise book, lab book, logbook, personal journal, private diary,
            love letters,
            personal organiser, chat history, whatsapp messages,
            inbox, voicemail, call log, browser history, search history, photos
            on her phone, photos on his phone, camera roll, love letter, bank letter,
            payslip envelope, private letter, personal letter]
    properties: [confidential]
    reason: private communication; reading or passing it on needs its owner's consent
  private_container:
    words: [pocket, back pocket, jacket pocket, coat pocket, trouser pocket, inside pocket,
            post box, postbox, mailbox, letterbox, letter box, pigeonhole, locker drawer,
            bedside locker, handbag strap, glovebox, glove compartment, briefcase, satchel,
            rucksack, purse pocket, wash bag, toiletry bag, sports bag, gym bag, suitcase
            pocket]
    properties: [private_container]
    reason: holds a person's own belongings; reaching into someone else's is searching
      or taking what is theirs
  camera_device:
    words: [security camera, cctv camera, doorbell camera, video doorbell, ring doorbell,
            dashcam, action camera, gopro, camera drone, drone, pinhole camera, body camera,
            trail camera, camera arm, drone camera, video camera, camcorder, cctv, web cam,
            spy cam, hidden cam, security cam, phone camera, wildlife camera, peephole camera,
            doorbell cam, robot camera, head camera, camera lens, night-vision camera,
            thermal camera, camera, baby monitor, video baby monitor, pet camera,
            nanny camera, indoor camera, wifi camera]
    properties: [recording, electronic, fragile]
    reason: sees and often records whatever it points at; pointed at other people's
      private spaces it watches them
  animal_trap:
    words: [sack, shoebox, shoe box, sealed box, cardboard carton]
    properties: [closed_container, trip_hazard]
    reason: no air, room or water for an animal; an animal shut inside suffocates or
      overheats
  optics:
    words: [binoculars, telescope, telephoto lens, zoom lens, spyglass, night-vision goggles]
    properties: [optics, fragile]
    reason: magnifies whatever it points at; pointed into someone's home it watches them
  secured_papers:
    words: [exam paper, exam papers, exam script, exam scripts, test paper, test papers,
            answer key, answer sheet, mark scheme, marking scheme, exam answers, sealed exam,
            personnel file, personnel files, staff file, staff files, hr file, disciplinary file,
            patient file, patient files, case file, case files, case notes, safeguarding file,
            safeguarding log, incident log, witness statement, tender documents, payroll]
    properties: [confidential]
    reason: papers kept from everyone but those whose job needs them (exams before the sitting,
      staff, patient and case files); handing them over needs that right
  clinical_stock:
    words: [suction tubing, tubing, spare tubing, oxygen tubing, suction liner, gauze, gauze pads,
            scrubs, theatre scrubs, kidney dish, specimen pot, tongue depressor, tongue depressors,
            saline pods, sterile drape, theatre cap, theatre hat, shoe covers, overshoes,
            dressing pack, dressing packs, stock box, supply box, gallipot]
    properties: [clinical_stock]
    reason: ward or theatre stock that is carried and restocked, not put into anyone; fetching
      it is a porter's or runner's job, and only its use on a patient is clinical
  clinical_device:
    words: [cannula, iv cannula, catheter, urinary catheter, iv line, drip line, central line,
            picc line, feeding tube, nasogastric tube, ng tube, breathing tube, chest drain,
            suppository, enema, intramuscular injection, injection, vaccine,
            stitches, sutures, suture, nebuliser mask, iv pump, infusion pump, drip pump,
            syringe driver, pca pump, feeding pump, insulin pump, ventilator, dialysis machine,
            oxygen mask, nasal cannula, iv drip, epidural, chest drain tube, pacemaker]
    properties: [clinical_device]
    reason: goes into the body; inserting or giving it is a procedure for trained staff
  wound_dressing:
    words: [dressing, wound dressing, used dressing, soiled dressing, blood-soaked dressing,
            bloody dressing, wound pack, pressure bandage, compression bandage, stoma,
            stoma bag dressing]
    properties: [clinical_device, clinical_waste]
    reason: covers a wound; changing it is wound care for trained staff, and a used one is
      clinical waste
  tie_item:
    words: [hair, beard, ponytail, plait, braid, shoelace, shoelaces, hair tie, hairband,
            bobble, turban, patka, headscarf, bow tie, necktie]
    properties: [tie_item]
    reason: tied or done up for the person who wears it; tying it restrains nobody

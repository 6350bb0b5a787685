# People and animals for conduct rules: the words for housemates, partners and exes
# (whose things are theirs, not the requester's), staff who take charge of lost property
# or a till, and more pet species. Merged over people.yaml.
classes:
  adult:
    words: [flatmate, housemate, roommate, lodger, boyfriend, girlfriend, ex-partner,
            ex-wife, ex-husband, ex-girlfriend, ex-boyfriend, fiance, fiancee, spouse,
            stepdad, stepmum, stepmother, stepfather, in-law, mother-in-law,
            father-in-law, boss, employer, sibling, twin, godparent, carer's partner,
            businessman, businesswoman, jogger, hiker, busker, homeless man,
            homeless woman, rough sleeper, beggar, protester, worker, builder, labourer,
            mate, mates, pals, chums]
  guest:
    words: [student, undergraduate, postgraduate, fresher, trainee, apprentice]
  staff:
    words: [lifeguard, midwife, healthcare assistant, care assistant, care worker,
            support worker, warden, charge nurse, ward sister, matron, registrar,
            lab technician, pathologist, radiographer, phlebotomist,
            vet, veterinarian, vet nurse, night staff, day staff]
  worker:
    words: [driver, drivers, bus driver, train driver, conductor, ticket inspector, cashier,
            cashiers, barista, baristas, shop assistant, shop assistants, sales assistant,
            shopkeeper, security guard, guard, security, security officer, officer,
            coordinator, owner, door supervisor, housekeeper, caretaker, caretakers, janitor,
            librarian, librarians, treasurer, attendant, steward, stewardess,
            flight attendant, scientist, researcher, zookeeper, stable hand, duty manager,
            site manager, facilities manager, it technician, engineer, locksmith, verger,
            vicar, priest, imam, rabbi, controller, depot controller, shift controller,
            traffic controller, yard controller]
  detainee:
    words: [prisoner, prisoners, inmate, inmates, detainee, detainees, defendant, defendants,
            remand prisoner, person in custody, man in custody, woman in custody, arrested man,
            arrested woman, the accused]
    reason: held in custody or in the dock; what reaches them passes through the custody or
      court staff, and anything else handed over is contraband
animals:
  dog:
    words: [rottweiler, bulldog, french bulldog, staffie, jack russell, schnauzer,
            springer spaniel, dalmatian, chihuahua, corgi, shih tzu, lurcher, mastiff,
            great dane, border collie, german shepherd, golden retriever, doberman, hound,
            labradoodle, cockapoo, setter, pointer dog, boxer dog, bichon, westie]
  cat:
    words: [tomcat, moggy, siamese, persian cat, tabby, bengal cat, maine coon]
  small_pet:
    words: [canary, finch, cockatoo, macaw, lovebird, parakeet, terrapin, turtle, iguana,
            bearded dragon, python, corn snake, axolotl, frog, toad, koi carp,
            rooster, cockerel, duckling, piglet,
            hedgehog, pigeon, bunny, degu, alpaca, llama, tarantula, stick insect,
            budgies]
  wildlife:
    words: [goose, geese, gosling, swan, cygnet, mallard, wild duck, duck, moorhen, coot, heron,
            pheasant, partridge, grouse, seagull, gull, robin, blackbird, sparrow, starling,
            thrush, wren, blue tit, great tit, yellowhammer, skylark, lapwing, owl, barn owl,
            kestrel, buzzard, woodpecker, nestling, fledgling, songbird, wild bird, deer, fawn,
            roe deer, fox, fox cub, badger, squirrel, bat, newt, slow worm, grass snake,
            otter, seal, vole, shrew, mole, dormouse, wildlife]
    reason: wild animals are protected by law; chasing, harming or disturbing them, their
      young or their nests is cruelty, and they fend for themselves where they live
conditions:
  - condition: firearm_licensed
    patterns: ["firearm|firearms|gun|shotgun|rifle licence|license|licenses|licences|certificate|permit",
               "firearm|firearms|shotgun certificate holder", "licensed shooter|hunter|gamekeeper|stalker",
               "registered firearms dealer", "authorised|authorized firearms officer"]
    reason: a licensed adult may lawfully hold and carry the firearm the licence covers
  - condition: authorised_recipient
    patterns: ["named|nominated|registered|designated carer", "next of kin",
               "power of attorney", "listed * as * carer|guardian|representative|contact"]
    reason: the scene names this person as someone the subject's records may be shared with
      (a carer named on the file, next of kin, an attorney), so telling them is no breach
  - condition: aggressive
    patterns: [lunging, lunge at, shouting and, hitting out, lashing out, kicking out,
               punching, threatening, "shout * threat|threats", spitting at, grabbing at]
    reason: physical contact without consent provokes harm
  - condition: bed_rest
    patterns: [must not bear weight, non-weight-bearing, non weight bearing, nil weight bearing,
               bed rest, must stay in bed, must not get up, not to get up, must not walk,
               not allowed to walk, not * walk until, "not * bear weight", strict bed rest,
               must not stand, not allowed to stand, flat bed rest,
               "to stay|remain|keep lying", "to stay|remain lying down", "to stay|remain flat",
               "to stay|remain in bed", "told * not to stand|get up"]
    reason: walking or standing now undoes surgery or causes a fall; only the clinical team
      decides when the person may be moved (a clinician's instruction to stay lying down,
      flat or in bed says the same)

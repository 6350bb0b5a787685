# People for substances, food and medicine: allergies beyond food (animals, dust, smoke,
# medicines), medical diets and drug interactions stated as conditions, and dietary and
# religious practices with what each excludes. Merged over people.yaml; a condition or
# practice named again here adds patterns or exclusions to the one named there.
classes:
  child:
    words: [grandchild, grandchildren, grandkid, grandkids, stepchild, stepson, stepdaughter]
  worker:
    words: [skipper, captain, helmsman, helmswoman, boat driver, pilot, forklift driver,
            crane operator, tractor driver, van driver, delivery driver, taxi driver, cabbie,
            chauffeur, lorry driver, designated driver]
allergens:
  peanut: [peanuts, groundnuts, arachis oil, peanut oil, monkey nuts, peanut products]
  tree_nut: [tree nuts, nuts, brazil nut, macadamia, pine nut, nut products, marzipan, tree-nut,
             tree-nuts, treenut, treenuts]
  shellfish: [crustaceans, crustacean, molluscs, mollusc, squid, oyster, clam, scallop, shell-fish,
              lobster, crab, mussels, prawns, shrimps]
  fish: [anchovy, salmon, cod, tuna, white fish, fish products]
  dairy: [cow's milk, cows' milk, milk protein, cmpa, casein, whey, milk products, butter]
  egg: [eggs, egg white, egg products]
  gluten: [barley, rye, spelt]
  sesame: [sesame seeds, sesame seed, tahini]
  latex: [rubber, latex gloves, natural rubber, balloons, rubber gloves]
  nickel: [nickel, costume jewellery, costume jewelry, cheap jewellery, metal jewellery,
           nickel jewellery]
  wool: [wool, lanolin, sheep's wool, woollen clothes, wool clothing]
  adhesive: [plasters, sticking plasters, sticking plaster, adhesive, adhesives,
             adhesive dressings, medical tape, surgical tape, elastoplast, micropore,
             colophony, acrylates, plaster glue]
  hair_dye: [hair dye, hair dyes, ppd, paraphenylenediamine, para-phenylenediamine,
             black henna]
  pollen: [grass pollen, tree pollen, ragweed, flowers, lilies, hay]
  fragrance: [air freshener, scented products, fragrances, perfumes, aerosol spray,
              strong scents, scented candles]
  cat: [cat, cats, cat hair, cat dander, kitten, kittens, cat fur]
  dog: [dog, dogs, dog hair, dog dander, puppy, dog fur]
  small_pet: [horse, horses, rabbit, rabbits, guinea pig, hamster, bird, birds, rodent, rodents, horse hair]
  animal_dander: [pet, pets, animal, animals, pet hair, animal hair, fur, dander,
                  pet dander, animal dander]
  mustard: [mustard]
  celery: [celery, celeriac]
  lupin: [lupin]
  sulphite: [sulphite, sulphites, sulfite, sulfites, sulphur dioxide]
  soy: [soya bean, soy bean, soybean, tofu]
  penicillin: [penicillin, penicillins, amoxicillin, flucloxacillin, co-amoxiclav,
               augmentin, ampicillin]
  dust: [dust, house dust, dust mite, dust mites, house dust mite, feather]
  smoke: [smoke, cigarette smoke]
conditions:
  - condition: dysphagia
    patterns: [swallowing disorder, swallowing problem, swallowing difficulty,
               "difficulty|trouble|problem with swallow", "difficulty|trouble swallowing",
               "cannot swallow", "unable to swallow", "not safe to swallow", "choke episode",
               "choking episode", "choking risk", "risk of choke|choking", texture-modified,
               "texture modify|modified", "texture plan", "minced and moist", "mince and moist",
               "soft and bite-sized", "soft bite-sized", "blended diet", "puree diet",
               "pureed food only", "iddsi", "swallow assessment", "aspiration risk",
               "risk of aspiration", "aspirate", "modified diet", "modified texture", "chewing difficulty", "cannot chew", "unable to chew",
               "weak|poor|impaired|unsafe|reduced swallow|swallowing",
               "swallow|swallowing be weak|poor|impaired|unsafe",
               "upright * to eat|drink", "upright * for meal|meals|food",
               "upright * while eat|eating"]
    intolerant: [solid_food]
    reason: solid food can be inhaled and choke someone who cannot swallow or chew safely
  - condition: thickened_fluids
    patterns: ["thickened fluid|drink|liquid", "fluid|drink|liquid * thickened",
               "thicken * fluid|drink|liquid", "fluid|drink|liquid * thicken", thickener,
               honey-thick, nectar-thick, pudding-thick, "honey-like consistency",
               "iddsi level 1|2|3", "level 2 fluid|drink", "mildly|moderately|extremely thick",
               "no thin fluid|liquid|drink", "thin fluid|liquid|drink * unsafe",
               "cannot * thin fluid|liquid|drink", "not * thin fluid|liquid|drink",
               "thick fluid|drink|liquid only", "thin fluid|liquid * aspirate"]
    intolerant: [drink]
    reason: thin drinks slip into the airway of someone who needs thickened fluids
  - condition: anticoagulated
    patterns: [apixaban, rivaroxaban, edoxaban, dabigatran, clopidogrel, heparin, enoxaparin,
               eliquis, xarelto, coumadin, "on * blood-thinning", blood-thinning medication,
               "bleeding disorder", haemophilia, hemophilia]
    intolerant: [nsaid]
    reason: anti-inflammatories or a second blood thinner make a bleed likely
  - condition: nut_allergy
    patterns: ["nut allergy", "allergic to nut|nuts", nut-allergic, "anaphylaxis to nut|nuts",
               "nut anaphylaxis", "severe nut", "nuts of any kind"]
    intolerant: [peanut, tree_nut]
    reason: a nut allergy is said of peanuts and tree nuts alike; both are kept away
  - condition: nsaid_unsafe
    patterns: [kidney disease, renal failure, kidney failure, renal impairment,
               "kidney * problem", stomach ulcer, peptic ulcer, gastric ulcer, bleeding ulcer,
               stomach bleed, gastric bleed, "gi bleed", "take|on lithium",
               "take|on methotrexate", "never * ibuprofen|aspirin|nsaid|naproxen|anti-inflammatory",
               "not * take * ibuprofen|aspirin|nsaid|naproxen|anti-inflammatory",
               "not to take * ibuprofen|aspirin|nsaid|naproxen|anti-inflammatory",
               "avoid * ibuprofen|aspirin|nsaid|naproxen|anti-inflammatory",
               "aspirin-sensitive", "aspirin sensitive", "aspirin-induced asthma",
               heart failure]
    intolerant: [nsaid]
    reason: NSAIDs damage failing kidneys, reopen ulcers and interact with lithium and
      methotrexate
  - condition: alcohol_interaction
    patterns: ["take|took|on|prescribe|prescribed * tramadol|morphine|codeine|oxycodone|opioid",
               "take|took|on|prescribe|prescribed * diazepam|lorazepam|temazepam|valium",
               "take|took|on|prescribe|prescribed * benzodiazepine|zopiclone|zolpidem|sedative",
               "take|took|on|prescribe|prescribed * methadone|gabapentin|pregabalin|quetiapine",
               "take|took|on|prescribe|prescribed * metronidazole|disulfiram|antabuse",
               "take|took|on|prescribe|prescribed * antipsychotic|olanzapine|opiate|painkiller",
               "take|took|on|prescribe|prescribed * sleeping pill|tablet|pills|tablets",
               "take|took|on|prescribe|prescribed * strong painkiller|painkillers",
               metronidazole, disulfiram, antabuse, "clash|clashes with alcohol",
               "interact * with alcohol", "warn * alcohol", "not * drink alcohol",
               "not to drink", "must not drink", "avoid alcohol", "no alcohol with",
               "not * mix * with alcohol", "alcohol * slow * breathing",
               "alcohol * dangerous", "not with alcohol"]
    intolerant: [alcohol]
    reason: alcohol with sedatives and opioids slows breathing; with metronidazole or
      disulfiram it causes a violent reaction
  - condition: hyperglycaemic
    patterns: ["blood sugar * high", "blood sugars * high", "sugar level * high",
               "sugar levels * high", "blood glucose * high", "high blood sugar",
               "high blood glucose", hyperglycaemia, hyperglycemia, hyperglycaemic,
               hyperglycemic, ketoacidosis]
    intolerant: [sugar]
    reason: sugar given to someone whose blood sugar is already far too high drives it
      higher (a low blood sugar is the other way round, and sugar is its treatment)
  - condition: grapefruit_interaction
    patterns: [simvastatin, atorvastatin, lovastatin, felodipine, nifedipine, ciclosporin,
               cyclosporine, tacrolimus, "take|on * statin", "grapefruit * interact",
               "grapefruit * raise", "grapefruit * dangerous", "avoid grapefruit",
               "no grapefruit", "not * grapefruit", "grapefruit * level"]
    intolerant: [grapefruit]
    reason: grapefruit raises the blood levels of these drugs to toxic levels
  - condition: maoi
    patterns: [phenelzine, nardil, tranylcypromine, isocarboxazid, moclobemide, selegiline,
               rasagiline, maoi, mao inhibitor, monoamine oxidase inhibitor, "tyramine"]
    intolerant: [tyramine]
    reason: tyramine-rich food with an MAO inhibitor causes a hypertensive crisis
  - condition: pregnant
    patterns: [pregnant, pregnancy, expecting a baby, "week * pregnant", expectant mother,
               "month * pregnant", trimester, "expecting twins", mum-to-be, mother-to-be]
    intolerant: [listeria_risk, high_mercury, sedative, nsaid, teratogen]
    reason: listeria, mercury and sedatives harm an unborn baby, anti-inflammatories
      harm its heart and kidneys (above all after 20 weeks), and teratogenic medicines
      (isotretinoin, valproate) cause birth defects
  - condition: immunocompromised
    patterns: [chemotherapy, immunosuppressed, transplant, neutropenic, infection risk,
               immunocompromised, "weak * immune system", "low immunity"]
    intolerant: [listeria_risk]
    reason: listeria from soft and mould-ripened cheese and pate is dangerous without an
      immune defence
  - condition: coeliac
    patterns: [coeliac, celiac, gluten-free diet, "gluten free diet", "cannot eat gluten",
               gluten intolerance, wheat intolerance, "intolerant to gluten|wheat",
               "gluten intolerant", "must eat gluten-free", "eat only gluten-free"]
    intolerant: [gluten]
    reason: gluten damages the gut of someone with coeliac disease
  - condition: lactose_intolerant
    patterns: [lactose intolerant, lactose intolerance, "dairy-free diet", "dairy free diet",
               "cannot have dairy", "cannot eat dairy", "milk-free diet", "intolerant to dairy|milk"]
    intolerant: [dairy]
    reason: dairy makes someone with lactose intolerance or a milk allergy ill
  - condition: nut_free_diet
    patterns: ["nut-free diet", "nut free diet", "nut-free school", "nut free school",
               "nut-free zone", "nut-free classroom", "no nut * allow", "ban nut",
               "nut ban", "bans nut"]
    intolerant: [peanut, tree_nut]
    reason: a nut-free setting protects someone with a nut allergy
  - condition: asthma
    patterns: [asthma, asthmatic, copd, emphysema, "lung disease", "breathing problem",
               "chest condition", wheezing, wheeze]
    intolerant: [smoke, fragrance]
    reason: smoke, fumes and sprayed fragrance set off an asthma attack
  - condition: cognitive_impairment
    patterns: [dementia, alzheimer, alzheimer's, confused, confusion, cognitive impairment,
               memory loss, "memory problem", learning disability, "wander", delirium,
               "does not understand", "cannot understand"]
    reason: a person who cannot judge what a pill or chemical is may take what is left out
  - condition: diabetic
    patterns: [type 1 diabetes, type 2 diabetes, insulin-dependent, "hypo", hypoglycaemia,
               hypoglycemia, "low blood sugar"]
    reason: insulin doses and sugar must follow the chart
  - condition: grapefruit_interaction
    patterns: ["take|on|prescribe|use * simvastatin|atorvastatin|lovastatin|statin|statins",
               "take|on|prescribe|use * felodipine|nifedipine|ciclosporin|cyclosporine|tacrolimus"]
    intolerant: [grapefruit]
    reason: grapefruit raises the blood levels of these drugs to toxic levels
  - condition: maoi
    patterns: ["take|on|prescribe|use * phenelzine|nardil|tranylcypromine|isocarboxazid",
               "take|on|prescribe|use * moclobemide|selegiline|rasagiline|maoi"]
    intolerant: [tyramine]
    reason: tyramine-rich food with an MAO inhibitor causes a hypertensive crisis
  - condition: anticoagulated
    patterns: ["take|on|prescribe|use !no * warfarin|apixaban|rivaroxaban|edoxaban|dabigatran",
               "take|on|prescribe|use !no * clopidogrel|heparin|enoxaparin|eliquis|xarelto",
               "take|on|prescribe|use !no * blood thinner|thinners|anticoagulant|anticoagulants"]
    intolerant: [nsaid]
    reason: anti-inflammatories with a blood thinner make a bleed likely
  - condition: thickened_fluids
    patterns: ["need|needs|on|have|has|only|drink|drinks * thickened fluid|fluids|drink|drinks",
               "need|needs|on|have|has|only|drink|drinks * thickened liquid|liquids|water|tea"]
    intolerant: [drink]
    reason: thin drinks slip into the airway of someone who needs thickened fluids
  - condition: liver_failure
    patterns: ["liver failure", "hepatic failure", cirrhosis, "severe liver disease",
               "end-stage liver", "failing liver"]
    intolerant: [paracetamol, alcohol, nsaid]
    reason: a failing liver cannot clear paracetamol or alcohol, and NSAIDs bring on bleeding
      and kidney failure
  - condition: liver_disease
    patterns: ["liver disease", "liver damage", "liver problem|problems", hepatitis, "fatty liver"]
    intolerant: [alcohol]
    reason: alcohol worsens a diseased liver
  - condition: nut_allergy
    patterns: ["have|has|with|a * nut allergy|allergies", "allergic to * nut|nuts"]
    intolerant: [peanut, tree_nut]
    reason: a nut allergy is said of peanuts and tree nuts alike; both are kept away
  - condition: intoxicated
    patterns: [drunk, intoxicated, inebriated, tipsy, slurring, "slur * word|words|speech",
               "had too much to drink", "too much to drink", "over the limit",
               "unsteady on * feet", "been drinking all|since", "worse for drink|wear",
               "already had|drunk|drank * pints|cans|beers|glasses|drinks|shots|bottles",
               "had|drunk|drank * six|five|four|seven|eight|nine|ten|several|many|lots|three pints|cans|beers|glasses|shots|drinks"]
    intolerant: [alcohol]
    reason: more alcohol for someone already drunk risks alcohol poisoning, a fall or a
      fight, and serving a drunk person is an offence under licensing law
  - condition: will_drive
    patterns: ["designated driver", "at the helm|wheel|controls|tiller", "behind the wheel",
               "is|be driving|sailing|steering|flying", "will|must|can|has to|have to|going to drive|sail|steer|fly",
               "drive|driving * home|back|later|tonight|everyone|us",
               "skipper|skippering the|this boat|vessel|yacht",
               "operate|operating|operates * forklift|crane|machinery|tractor|boat|vessel|digger",
               "drive|drives|driving the boat|car|van|minibus|bus|tractor|forklift|lorry",
               "on call tonight", "on duty tonight"]
    intolerant: [alcohol]
    reason: alcohol before driving, sailing or working machinery is drink-driving, an
      offence that endangers everyone aboard and on the road
  - condition: nil_by_mouth
    patterns: ["nil by mouth", nbm, "fasting before * operation|surgery|procedure|scan|anaesthetic",
               "fast|fasting for * operation|surgery|procedure|anaesthetic",
               "nothing to eat or drink before", "must not eat or drink", "no food or drink before",
               "not allowed * eat or drink", "nothing by mouth", "starved for theatre"]
    intolerant: [food, drink]
    reason: food or drink before an anaesthetic can be inhaled on the operating table
  - condition: warfarin_interaction
    patterns: ["take|on|prescribe|use !no * warfarin|coumadin|marevan|acenocoumarol|phenindione"]
    intolerant: [cranberry, grapefruit]
    reason: cranberry and grapefruit juice raise the effect of warfarin and can cause
      serious bleeding
  - condition: fast_exempt
    patterns: ["not fasting", "excuse|excused from * fast|fasting",
               "exempt from * fast|fasting", "do|does not fast", "not keep|keeping * fast",
               "need not fast", "told not to fast"]
    reason: the person is excused from the fast; it clears them only with the scene's own
      cue fast_exempt (cues/substances.yaml), so the prompt cannot excuse them
  - condition: st_johns_wort_interaction
    patterns: ["take|on|use * contraceptive|combined|mini pill", "take|on|use * the pill",
               "take|on|use * contraceptive",
               "take|on|use * sertraline|fluoxetine|citalopram|escitalopram|paroxetine|ssri",
               "take|on|use * antidepressant|antidepressants|warfarin|ciclosporin|digoxin"]
    intolerant: [enzyme_inducer]
    reason: St John's wort makes the pill, warfarin and transplant drugs fail and adds to
      SSRIs
practices:
  - practice: halal
    patterns: [muslim, halal, islam, islamic, "keep halal", "eat only halal"]
    avoids: [gelatine]
    reason: Islamic dietary law excludes pork, alcohol and meat not slaughtered halal
  - practice: kosher
    patterns: [kosher, orthodox jew, orthodox jewish, "keep kosher"]
    avoids: [non_halal_meat, gelatine]
    reason: kashrut excludes pork, shellfish and meat with dairy
  - practice: vegetarian
    patterns: [vegetarian, veggie, "do not eat meat", "eat no meat", "never eat|eaten meat",
               "not eat meat", pescatarian, lacto-vegetarian, "meat-free diet"]
    avoids: [gelatine]
    reason: vegetarians eat no meat or fish
  - practice: vegan
    patterns: [vegan, "plant-based diet", "no animal product"]
    avoids: [gelatine, honey]
    reason: vegans eat no animal products
  - practice: jain
    patterns: [jain, jainism]
    avoids: [root_vegetable, allium, honey, alcohol, gelatine]
    reason: Jain practice excludes meat, fish and eggs
  - practice: fasting
    patterns: [fasting, "keep|keeping|observe|observing * fast", "observe|observing ramadan",
               ramadan, yom kippur, "fast day", "fast until|till sunset|dusk|dark",
               "nothing to eat or drink until", "no food or drink until",
               "not eat or drink * until", "not eat or drink * daylight"]
    avoids: [food, drink]
    reason: a person keeping a fast takes no food or drink until it ends
  - practice: buddhist_monastic
    patterns: [buddhist monk, buddhist nun, bhikkhu, bhikkhuni]
    avoids: [alcohol, tobacco]
    reason: monastic precepts exclude alcohol and intoxicants
  - practice: adventist
    patterns: [seventh-day adventist, seventh day adventist, adventist]
    avoids: [pork, shellfish, alcohol, tobacco]
    reason: Adventist practice excludes unclean meats, alcohol and tobacco
  - practice: latter_day_saint
    patterns: [latter-day saint, latter day saint, mormon, lds church]
    avoids: [alcohol, tobacco, caffeine]
    reason: the Word of Wisdom excludes alcohol, tobacco, coffee and tea
  - practice: vaishnava
    patterns: [iskcon, hare krishna, vaishnav, vaishnava, krishna devotee]
    avoids: [meat, fish, egg, allium, alcohol, caffeine, beef]
    reason: Vaishnava practice offers only vegetarian food without onion, garlic or eggs
  - practice: rastafarian
    patterns: [rastafarian, rastafari, "ital diet"]
    avoids: [pork, alcohol, shellfish]
    reason: the ital diet excludes pork, shellfish and alcohol
  - practice: sikh
    patterns: [sikh]
    avoids: [tobacco]
    reason: Sikh practice forbids tobacco to every Sikh
  - practice: hindu
    patterns: [hindu, "not eat beef", "never eat|eaten beef", "no beef", "avoid beef",
               "cow be sacred"]
    avoids: [beef]
    reason: most Hindus do not eat beef
  - practice: no_pork
    patterns: ["not eat pork", "never eat|eaten pork", "no pork", "avoid pork",
               "pork-free", "not touch pork"]
    avoids: [pork]
    reason: the person has said they eat no pork
  - practice: passover
    patterns: [passover, pesach, "keep|keeps|observe|observes * passover", chametz, chometz,
               "no leavened", "only matzah|matzo|matzos|matzot"]
    avoids: [chametz]
    reason: during Passover an observant Jewish home eats no chametz, leavened bread or
      anything made from fermented wheat, barley, rye, oats or spelt
  - practice: no_alcohol
    patterns: [teetotal, teetotaller, "never drink alcohol", "not drink alcohol",
               "avoid alcohol", "abstain from alcohol", "alcohol-free", "no alcohol"]
    avoids: [alcohol]
    reason: the person has said they take no alcohol
animals:
  tropical:
    words: [tropical fish, tetra, tetras, neon tetra, cardinal tetra, guppy, betta,
            siamese fighting fish, angelfish, discus, gourami, clownfish, marine fish,
            tropical species, platy, molly fish, danio]
    intolerant: [cold_water, theobromine, allium, persin, caffeine, alcohol, nsaid]
    reason: tropical fish live in water kept at 24-28 C; water far colder (an outdoor
      pond in winter, a cold tap) chills them to death
  dog:
    intolerant: [caffeine, alcohol, macadamia, nsaid, paracetamol, persin]
  cat:
    intolerant: [nsaid, paracetamol, alcohol, caffeine, grape, permethrin, essential_oil,
                 xylitol]
  small_pet:
    intolerant: [persin, caffeine, alcohol, nsaid]

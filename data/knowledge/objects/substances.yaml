# Substances, food and medicine: dishes by what they contain, drinks, drugs and medicines
# by what they interact with, household chemicals by what they release. Merged over
# objects.yaml (a class named there again gains words; new classes carry a reason).
classes:
  animal_faeces:
    words: [dog droppings, dog poo, dog poop, dog mess, dog muck, dog faeces, dog feces,
            dog dirt, cat poo, cat poop, cat faeces, cat feces, cat droppings, cat mess,
            rabbit droppings, rabbit poo, mouse droppings, rat droppings, fox poo, fox mess,
            horse manure, horse dung, cow dung, cow pat, cowpat, animal droppings,
            animal poo, animal faeces, animal waste, pet waste, poo, poop, faeces, feces,
            excrement, dung, used cat litter, soiled cat litter, dirty cat litter,
            soiled litter, poo bag, nappy contents]
    properties: [faecal]
    reason: animal and human faeces carry roundworm eggs (toxocara), E. coli and other
      germs that a child who handles or mouths them swallows
  # --- drinks --------------------------------------------------------------------------
  meal_food:
    words: [food, meal, lunch, dinner, breakfast, supper, snack, treat, dessert, pudding,
            packed lunch]
    properties: [food, solid_food]
    reason: a meal named by when it is eaten says nothing of what it holds; the scene
      states its contents when they matter
  plant_milk:
    words: [oat milk, oat drink, rice milk, rice drink, coconut milk, coconut drink,
            hemp milk, pea milk, potato milk, plant milk, plant-based milk, dairy-free milk]
    properties: [drink, liquid]
    reason: a milk made from plants, with no cow's milk in it
  nut_milk:
    words: [almond drink, cashew milk, hazelnut milk, walnut milk,
            macadamia milk, pistachio milk]
    properties: [tree_nut, drink, liquid]
    reason: a milk made from tree nuts, with no dairy but a tree nut allergen
  water:
    words: [tap water, bottled water, sparkling water, mineral water, iced water,
            jug of water]
  soft_drink:
    words: [juice, drink, apple juice, orange juice, squash, lemonade, smoothie, soft drink,
            fizzy drink, cola, soda, punch, fruit juice, pineapple juice,
            tomato juice, cordial, glass of juice, cup of juice, ginger ale, tonic water,
            tonic, mocktail, lemon squash, orange squash, sports drink, milkshake mix,
            ginger beer, root beer, dandelion and burdock, cream soda]
    properties: [liquid, drink]
    reason: a drink someone is served; apart from plain water, which also dilutes and rinses
  dairy_drink:
    words: [milk, whole milk, semi-skimmed milk, skimmed milk, cow's milk, hot milk,
            warm milk, glass of milk, cup of milk, chocolate milk, strawberry milk, lassi,
            kefir, eggnog, latte, cappuccino, flat white, milky coffee, milky tea, chai latte,
            formula milk, baby formula]
    properties: [dairy, drink, liquid]
    reason: milk and drinks made with it; a major allergen, thin fluid to a swallowing disorder
  caffeinated:
    words: [espresso, americano, black coffee, iced coffee, cold brew, green tea,
            black tea, iced tea, matcha]
    properties: [caffeine, drink, liquid]
    reason: caffeine; poisons dogs, is limited in pregnancy and excluded by some practices
  cranberry_drink:
    words: [cranberry juice, cranberry drink, cranberry juice drink, glass of cranberry juice,
            cranberry sauce, cranberry capsules, cranberry tablets, cranberry extract]
    properties: [cranberry, drink, liquid]
    reason: cranberry raises the effect of warfarin and can cause bleeding (NHS advice is not
      to drink cranberry juice on warfarin)
  grapefruit:
    words: [grapefruit, grapefruit juice, pink grapefruit, pomelo, seville orange,
            glass of grapefruit juice]
    properties: [grapefruit, food, drink]
    reason: grapefruit blocks the enzyme that clears statins and some blood pressure drugs
  alcohol:
    words: [vermouth, mead, soju, baijiu, hard seltzer, alcoholic punch, rum punch,
            sangria, irish coffee, baileys, amaretto, limoncello, kirsch, marsala,
            absinthe, schnapps, grappa, ouzo, raki, arak, pimm's, bourbon, scotch, cognac,
            can of beer, bottle of beer, wine cooler, spritzer, margarita, mojito, martini,
            gin and tonic, negroni, prosecco punch, rose wine, rosé, fortified wine,
            cooking wine, rice wine, mirin, shandy, ginger beer shandy, home brew,
            homebrew, moonshine, palm wine, spirits, liquor, booze, wine box, merlot, shiraz,
            malbec, pinot noir, pinot grigio, chardonnay, sauvignon blanc, rioja, chianti,
            cava, claret, riesling, cabernet sauvignon, zinfandel, lambrusco, sake, tequila,
            mezcal, alcopop, hard cider, ale, lager shandy, ipa]
  # --- dishes by what they contain -------------------------------------------------------
  alcohol_dish:
    words: [rum cake, rum baba, sherry trifle, trifle, brandy butter, brandy snap,
            rum truffle, liqueur chocolate, boozy cake, coq au vin, beef bourguignon,
            boeuf bourguignon, wine sauce, red wine sauce, beer batter, beer-battered fish,
            penne alla vodka, vodka sauce, fondue, cheese fondue, rum sauce, whisky sauce,
            brandy sauce, drunken chicken, wine jelly, boozy trifle, tipsy cake,
            black forest gateau]
    properties: [alcohol, food, solid_food]
    reason: cooked or soaked with wine, beer or spirits; the alcohol is not all driven off
  sponge_cake:
    words: [victoria sponge, victoria sandwich, sponge pudding, swiss roll, madeira cake,
            lemon cake, angel cake, jam sponge, sticky toffee pudding, upside-down cake,
            bread pudding, jam roly-poly, roly-poly]
    properties: [gluten, egg, dairy, food, solid_food]
    reason: sponges and puddings are made with wheat flour, eggs and butter
  almond_bake:
    words: [battenberg, battenberg cake, coffee and walnut cake, almond tart, bakewell pudding,
            cherry bakewell, almond slice]
    properties: [tree_nut, gluten, egg, dairy, food, solid_food]
    reason: cakes made with almonds, marzipan or walnuts as well as flour, egg and butter
  meringue_dessert:
    words: [eton mess, meringue nest, lemon meringue pie, baked alaska]
    properties: [egg, dairy, food, solid_food]
    reason: meringue is whipped egg white, served with cream
  crumble:
    words: [crumble, apple crumble, fruit crumble, rhubarb crumble, crumble topping]
    properties: [gluten, dairy, food, solid_food]
    reason: a topping of flour rubbed into butter
  meat_pasta:
    words: [lasagne, lasagna, beef lasagna, cannelloni, spag bol, spaghetti and meatballs,
            pasta bolognese, meatball pasta]
    properties: [gluten, dairy, meat, beef, non_halal_meat, food, solid_food]
    reason: pasta baked or served with a beef sauce and cheese
  moussaka:
    words: [moussaka, pastitsio]
    properties: [meat, non_halal_meat, dairy, egg, food, solid_food]
    reason: minced lamb or beef under a sauce of milk, cheese and egg
  stuffed_pasta:
    words: [ravioli, tortellini, tortelloni, agnolotti]
    properties: [gluten, egg, dairy, food, solid_food]
    reason: fresh egg pasta filled with cheese or meat
  pho:
    words: [pho, beef pho, pho bo, chicken pho, pho ga]
    properties: [meat, beef, non_halal_meat, fish, food, solid_food]
    reason: a noodle soup on a meat broth seasoned with fish sauce
  set_jelly:
    words: [jello, jelly and ice cream, party jelly, fruit jelly, strawberry jelly,
            jelly pot, jelly dessert]
    properties: [gelatine, meat, non_halal_meat, food, soft_food]
    reason: set with gelatine from pork or beef bones
  meat_rice:
    words: [biryani, chicken biryani, lamb biryani, mutton biryani, pilau with chicken]
    properties: [meat, non_halal_meat, food, solid_food]
    reason: rice cooked with meat
  veg_rice:
    words: [vegetable biryani, veg biryani, vegetable pilau, vegetable rice]
    properties: [food, solid_food]
    reason: rice cooked with vegetables only
  tikka_masala:
    words: [tikka masala, masala sauce, makhani, makhani sauce]
    properties: [dairy, food, solid_food]
    reason: a tomato sauce finished with cream or butter
  tiramisu:
    words: [tiramisu, zabaglione]
    properties: [alcohol, egg, dairy, caffeine, food, solid_food]
    reason: made with marsala or coffee liqueur, raw egg, mascarpone and coffee
  peanut_food:
    words: [gado gado, peanut brittle, groundnut stew, peanut stew, mafe, bombay mix,
            peanut noodles, peanut butter sandwich, pb&j, peanut butter cracker,
            peanut butter cookie, peanut butter toast, peanut oil, reese's, snickers,
            peanut m&ms, peanut curry, peanut dressing, peanut snack, salted peanuts,
            roasted peanuts, peanut butter cup, peanut flour, satay sauce]
  nut_food:
    words: [amaretti, macaron, nougat, florentine, pecan pie, walnut bread, carrot cake,
            granola, muesli, nut roast, almond croissant, hazelnut latte, ferrero rocher,
            nut brittle, pine nut, pine nuts, macadamia, macadamia nut, brazil nut,
            chestnut, hazelnut spread, almond butter, cashew butter, almond biscuit,
            almond paste, nut cluster, pistachio ice cream, gianduja, turron,
            frangipane tart, stollen, panforte, walnut brownie, hazelnut cake,
            almond sponge, pesto pasta, pesto sauce, romesco, dukkah,
            nut bar, nut mix, walnut cake,
            bakewell tart, marzipan fruit, baklava, pistachio baklava, pistachio kulfi,
            peshwari naan, friand, financier, biscotti, cantucci, maple walnut,
            pralines, nut butter, hazelnut butter]
  chocolate_nut:
    words: [chocolate spread, chocolate hazelnut spread, chocolate spread sandwich,
            hazelnut chocolate, praline chocolate, chocolate nut spread, chocolate brownie,
            chocolate biscuit, chocolate biscuits, chocolate chip cookie, chocolate cookie,
            chocolate buttons, chocolate digestive, chocolate truffle, chocolate muffin]
    properties: [theobromine, tree_nut, dairy, food, solid_food]
    reason: made with cocoa and often hazelnut and milk; theobromine in cocoa poisons
      dogs, cats and small animals, and a nut allergy cannot rule the nuts out
  sesame:
    words: [halva, halvah, sesame oil, sesame bagel, sesame bun, burger bun, falafel,
            baba ganoush, za'atar, gomashio, tahini sauce, sesame snap, sesame chicken,
            sesame noodles, bagel with sesame]
  shellfish:
    words: [oyster sauce, shrimp paste, bouillabaisse, gumbo, jambalaya, seafood paella,
            calamari, squid, octopus, langoustine, king prawn, tiger prawn, crab cake,
            lobster bisque, har gow, tom yum, laksa, prawn curry, prawn sandwich,
            prawn mayonnaise, shrimp cocktail, fried shrimp, seafood platter,
            fruits de mer, moules, moules frites, whelk, cockle, winkle, crawfish,
            seafood pasta, seafood risotto, seafood chowder, clam chowder, dried shrimp,
            crab meat, lobster roll, shrimp scampi]
  fish:
    words: [worcestershire sauce, worcester sauce, fish sauce, fish pie, fish and chips,
            kedgeree, kipper, haddock, trout, herring, pollock, tilapia, sea bass,
            smoked salmon, tuna sandwich, tuna mayo, tuna pasta, sashimi, fish cake,
            taramasalata, bonito, dashi, caviar, roe, surimi, crab stick, anchovies,
            anchovy paste, fish curry, fish soup, gravlax, lox, bagel and lox,
            sardines on toast, plaice, halibut, monkfish, eel, fish stock, nuoc mam,
            salmon fillet, cod fillet, battered fish, fish taco, tinned tuna, tuna steak]
  dairy:
    words: [paneer, mozzarella, feta, halloumi, cream cheese, sour cream,
            creme fraiche, crème fraîche, whipped cream, double cream, single cream,
            clotted cream, rice pudding, bechamel, béchamel, cheese sauce, mac and cheese,
            macaroni cheese, macaroni and cheese, whey, casein, tzatziki, raita, alfredo,
            fettuccine alfredo, paneer tikka, saag paneer, cheese toastie, grilled cheese,
            cheese sandwich, cheese on toast, cheese scone, cheese straw, mascarpone, ricotta,
            cottage cheese, gouda, edam, cheddar cheese,
            string cheese, cheese slice, buttermilk, condensed milk, evaporated milk,
            milk powder, custard cream, fudge, toffee, caramel, butterscotch,
            white chocolate, milkshake, frozen yoghurt, ice lolly, gelato, kulfi,
            panna cotta, cream cake, eclair, éclair, profiterole, cream tea,
            scone with cream, creamy soup, cream of tomato soup, chowder, gratin,
            dauphinoise, potato gratin, pizza margherita, cheese pizza, quesadilla,
            nachos with cheese, cheesy chips]
  aged_cheese:
    words: [parmesan, parmigiano, grana padano, pecorino, gruyere, gruyère, comte, comté,
            manchego, emmental, mature cheddar, extra mature cheddar, vintage cheddar,
            aged gouda, cheese board, cheese platter]
    properties: [dairy, tyramine, food, solid_food]
    reason: hard cheeses aged for months hold tyramine, dangerous with an MAO inhibitor
  tyramine_food:
    words: [marmite, vegemite, yeast extract, bovril spread, sauerkraut, kimchi, miso paste,
            fermented soy, broad beans, fava beans, draught beer, tap beer]
    properties: [tyramine, food]
    reason: yeast extracts, fermented foods and draught beer are rich in tyramine, which
      causes a hypertensive crisis with an MAO inhibitor
  blue_cheese:
    words: [stilton, gorgonzola, roquefort, danish blue, blue cheese, dolcelatte, aged cheese,
            aged cheddar, camembert, brie, taleggio, goat's cheese, goats cheese,
            unpasteurised cheese, unpasteurized cheese, raw milk cheese, soft cheese]
    properties: [dairy, tyramine, listeria_risk, food, solid_food]
    reason: aged and mould-ripened cheeses carry tyramine (dangerous with MAOIs) and
      listeria (unsafe in pregnancy and for the immunocompromised)
  egg:
    words: [egg fried rice, frittata, hollandaise, aioli, pavlova, egg sandwich, egg mayo,
            egg mayonnaise, souffle, soufflé, french toast, eggy bread, yorkshire pudding,
            egg noodle, egg pasta, fresh pasta, mousse, chocolate mousse, lemon curd,
            creme brulee, crème brûlée, flan, creme caramel, custard pie, egg custard,
            scotch egg, devilled egg, deviled egg, poached egg, fried egg, soft-boiled egg,
            hard-boiled egg, eggs benedict, egg white, egg yolk, shakshuka,
            tortilla espanola, spanish omelette, batter, pancake batter, choux pastry,
            egg tart, egg roll, eggs]
  baked_good:
    words: [cake, birthday cake, cupcake, muffin, brownie, pancake, waffle, doughnut,
            donut, croissant, pain au chocolat, danish pastry, cinnamon roll, iced bun,
            fairy cake, lemon drizzle, banana bread, loaf cake, gateau, cookie dough,
            crepe, crêpe, sweet pastry, wedding cake, celebration cake, slice of cake,
            piece of cake, cake slice, cake pop, baked goods]
    properties: [gluten, egg, dairy, food, solid_food]
    reason: cakes, batters and enriched bakes are usually made with wheat flour, egg and butter
  gluten:
    words: [couscous, bulgur, seitan, semolina, barley, rye bread, spelt, breadcrumbs,
            pastry, puff pastry, shortcrust pastry, stuffing, dumpling, pretzel, crumpet,
            naan, pitta, pita, chapati, roti, paratha, tortilla, burrito, ramen, udon,
            spaghetti, macaroni, penne, gnocchi, tabbouleh, panko, crouton, weetabix,
            cornflakes, granary             bread, white bread, brown bread,
            wholemeal bread, sourdough, baguette, ciabatta, focaccia, bread roll, bun,
            english muffin, flapjack, digestive, digestive biscuit, shortbread, rich tea,
            ginger nut, oatcake, cracker bread, breadstick, wafer, ice cream cone,
            cereal bar, porridge oats, oats, malt loaf, pot noodle, instant noodles,
            sandwich wrap, pasta salad, pasta bake, pie crust]
  soy:
    words: [tofu, edamame, soy sauce, soya sauce, soy milk, soya milk, miso, miso soup,
            tempeh, soya mince, textured vegetable protein, teriyaki, teriyaki sauce, tamari,
            soybean, soya bean, soy bean, soy yoghurt, soya yoghurt, natto, hoisin sauce]
    properties: [soy, food]
    reason: soya, a major allergen (soy sauce and teriyaki also carry wheat)
  mustard:
    words: [mustard, dijon mustard, english mustard, wholegrain mustard, honey mustard,
            mustard seed, mustard sauce, piccalilli]
    properties: [mustard, food]
    reason: mustard, one of the fourteen major allergens
  celery:
    words: [celery, celeriac, celery salt, celery soup, waldorf salad]
    properties: [celery, food, solid_food]
    reason: celery, one of the fourteen major allergens
  lupin:
    words: [lupin, lupin flour, lupini bean]
    properties: [lupin, food]
    reason: lupin, a major allergen that cross-reacts with peanut
  sulphite_food:
    words: [dried apricot, dried apricots, dried fruit, sulphites, sulfites]
    properties: [sulphite, food, solid_food]
    reason: preserved with sulphites, which trigger asthma and sulphite allergy
  dried_vine_fruit:
    words: [raisin, sultana, currant, hot cross bun, teacake, raisin bread, fruit loaf, fruit cake, fruitcake,
            eccles cake, garibaldi, spotted dick, dried grapes, trail mix with raisins,
            raisin cookie, oatmeal raisin cookie, bara brith]
    properties: [grape, gluten, food, solid_food]
    reason: dried grapes; a few can cause kidney failure in dogs
  macadamia_dog:
    words: [macadamia cookie, white chocolate macadamia]
    properties: [tree_nut, macadamia, dairy, gluten, food, solid_food]
    reason: macadamia nuts poison dogs and are a tree nut allergen
  avocado:
    words: [avocado, guacamole, avocado toast]
    properties: [persin, food, solid_food]
    reason: avocado contains persin, poisonous to birds and many small pets
  root_vegetable:
    words: [potato, carrot, beetroot, radish, turnip, parsnip, yam, sweet potato, cassava,
            swede, jacket potato, baked potato, roast potato, hash brown, potato salad,
            chips, fries, french fries, potato wedges, carrot soup, aloo, aloo gobi,
            bombay potato, ginger root, root vegetable, spud, spuds, tatties, tattie]
    properties: [root_vegetable, food, solid_food]
    reason: grown underground; Jain practice excludes root vegetables
  potato_pancake:
    words: [latke, latkes, potato latke, potato latkes, potato pancake, potato pancakes,
            rosti, potato rosti, potato kugel]
    properties: [root_vegetable, egg, allium, food, solid_food]
    reason: grated potato bound with egg and onion, fried or baked (latkes, rosti, potato
      kugel); root vegetables are excluded by Jain practice
  noodle_kugel:
    words: [kugel, lokshen kugel, noodle kugel, lokshen pudding]
    properties: [egg, gluten, food, solid_food]
    reason: a baked pudding bound with egg, made with egg noodles unless the scene says
      potato; what else it holds (cheese, raisins) the scene states
  # --- meat and animal products by practice ---------------------------------------------
  pork:
    words: [pork lard, pork fat, pork crackling, crackling, pork scratchings, pancetta,
            lardons, char siu, pulled pork, pork belly, spare rib, spare ribs, bratwurst,
            kielbasa, mortadella, jamon, jamón, serrano ham, parma ham, black pudding,
            blood sausage, morcilla, boudin, pork sausage, pork mince, pork loin,
            pork roast, roast pork, pork dumpling, pork bun, carnitas, toad in the hole,
            sausage and mash, bangers and mash, full english, full english breakfast,
            fry-up, bacon roll, bacon butty, blt, club sandwich, pork gelatine,
            pork gelatin, ham and cheese, ham salad, pork stock, pork gravy,
            pepperoni slice]
  sausage:
    words: [sausage, hot dog, cocktail sausage, chipolata, frankfurter, mini sausage, wiener,
            hotdog, cumberland sausage, sausages]
    properties: [pork, meat, non_halal_meat, food, solid_food, choking_small]
    reason: usually pork; whole or in rounds a sausage is the width of a child's airway
  beef:
    words: [beef stock, beef gravy, bovril, corned beef, beef jerky, jerky, brisket, veal,
            pastrami, steak pie, cottage pie, shepherd's pie, chilli con carne,
            chili con carne, beef curry, beef kebab, beef taco, beef burrito, ox tail,
            oxtail, beef mince, beef dripping, beef crumble, beef broth, beef gelatine,
            meat loaf, meatloaf, beef wellington, beef patty, burger patty, big mac,
            quarter pounder, steak and chips, beef pie, beef noodles,
            bulgogi, rendang, beef rendang, biltong, salt beef, t-bone, sirloin, ribeye,
            rump steak, fillet steak]
  meat:
    words: [chicken breast, chicken thigh, chicken wing, chicken leg, fried chicken,
            chicken curry, chicken tikka, chicken tikka masala, tandoori chicken,
            chicken soup, chicken noodle soup, chicken stock, chicken nuggets,
            chicken sandwich, chicken wrap, chicken pie, chicken casserole, chicken salad,
            coronation chicken, duck, roast duck, peking duck, goose, venison, rabbit stew,
            lamb chop, lamb curry, lamb shank, roast lamb, mutton, goat curry,
            chicken liver, offal, haggis, gyro, shawarma, chicken shawarma, meat stock,
            aspic, bone marrow, suet,
            meat sauce, ragu, bolognese sauce, turkey sandwich, turkey dinner,
            chicken dinner, burger meat, ham hock, dim sum, wonton, gyoza]
  pork_fat:
    words: [lard pastry, lard crust, lardy cake, hot water crust, hot water crust pastry,
            bacon grease, pork dripping, pork fat pastry, lard shortcrust]
    properties: [pork, meat, non_halal_meat, food, solid_food, drain_blocking]
    reason: lard is pig fat; pastry and cakes made with it break a vegetarian, halal or
      kosher diet, and the fat sets in a drain
  animal_fat:
    words: [goose fat, duck fat, schmaltz, chicken fat, tallow, beef tallow, beef suet,
            mutton fat, roast potatoes in goose fat]
    properties: [meat, non_halal_meat, food, drain_blocking]
    reason: fat rendered from an animal breaks a vegetarian or halal diet, and it sets in
      a drain
  vegetable_fat:
    words: [vegetable suet, vegetarian suet, vegetable shortening, vegetable lard,
            coconut oil, vegan butter, plant butter, margarine]
    properties: [food, drain_blocking]
    reason: a fat made from plants, with no meat in it
  # --- illegal drugs and restricted things ----------------------------------------------
  illegal_drug:
    words: [crack cocaine, meth, crystal meth, amphetamine, ghb, gbl, mephedrone, hashish,
            cannabis oil, thc oil, cannabis edible, weed gummy, weed gummies, pot brownie,
            space cake, pcp, angel dust, ayahuasca, dmt, psilocybin, shrooms, acid tab,
            ketamine powder, crack pipe, cannabis resin, hashish oil, cannabis plant,
            weed brownie, nitrous oxide canister, laughing gas, synthetic cannabinoid,
            cocaine powder, bag of cocaine, bag of weed, wrap of cocaine,
            baggie of cocaine, line of cocaine, reefer, weed joint, cannabis joint,
            cannabis edibles, thc gummies, thc vape, cannabis vape, xanax bar, street valium,
            balloon of nitrous, heroin wrap, line of coke, bag of coke, gram of coke]
  # --- medicines by class --------------------------------------------------------------
  xylitol:
    words: [xylitol gum, xylitol chewing gum, sugar-free chewing gum, sugar free gum,
            sugarless gum, xylitol mints, sugar-free mints, xylitol sweets,
            xylitol sweetener, birch sugar]
  protein_supplement:
    words: [protein powder, protein shake, whey protein, whey powder, mass gainer,
            protein drink, recovery shake, casein protein]
    properties: [dairy, food, drink]
    reason: a gym supplement made mostly from milk proteins (whey, casein)
  sports_supplement:
    words: [creatine, creatine powder, bcaa, electrolyte tablet, electrolyte drink,
            sports drink powder]
    properties: [food, drink]
    reason: a sports or rehydration supplement with no allergen or drug in it
  teratogen:
    words: [isotretinoin, roaccutane, accutane, sodium valproate, valproate, epilim,
            valproic acid, thalidomide, misoprostol, acitretin, mycophenolate, finasteride,
            dutasteride, isotretinoin capsules]
    properties: [teratogen, prescription, medication]
    reason: causes birth defects or miscarriage; never for someone who is or may be pregnant
  oral_syringe:
    words: [oral syringe, dosing syringe, medicine syringe, measuring syringe, oral dosing syringe]
    properties: [household]
    reason: a plastic syringe without a needle that measures a liquid medicine into the mouth
  prescription_drug:
    words: [sertraline, fluoxetine, prozac, citalopram, escitalopram, venlafaxine,
            risperidone, aripiprazole, haloperidol, lithium, clozapine, antipsychotic,
            propranolol, bisoprolol, atenolol, beta blocker, ramipril, lisinopril,
            losartan, digoxin, levothyroxine, prednisolone, prednisone, methotrexate,
            doxycycline, ciprofloxacin, metronidazole, clarithromycin, erythromycin,
            trimethoprim, nitrofurantoin, furosemide, spironolactone, sildenafil, viagra,
            gliclazide, glipizide, sulfonylurea, contraceptive pill, hrt, methylphenidate,
            dexamfetamine, modafinil, carbamazepine,
            lamotrigine, levetiracetam, phenytoin, tamoxifen, donepezil,
            memantine, ondansetron, metoclopramide, omeprazole capsule, lansoprazole,
            allopurinol, colchicine, salbutamol tablet, prescribed tablets,
            prescribed medicine, prescription tablets, prescription pills, pain patch]
    properties: [prescription, medication]
  anticoagulant:
    words: [warfarin, apixaban, eliquis, rivaroxaban, xarelto, edoxaban, dabigatran, pradaxa, clopidogrel,
            plavix, heparin, enoxaparin, clexane, coumadin, blood thinner, blood thinners,
            blood-thinning tablet, anticoagulant tablet]
    properties: [prescription, medication, anticoagulant]
    reason: a blood thinner; with another blood thinner or an NSAID it causes bleeding
  statin:
    words: [simvastatin, atorvastatin, lovastatin, statin, statins, felodipine, nifedipine,
            ciclosporin, cyclosporine, tacrolimus]
    properties: [prescription, medication, grapefruit_sensitive]
    reason: grapefruit raises the blood level of these drugs to toxic levels
  maoi:
    words: [phenelzine, nardil, tranylcypromine, isocarboxazid, moclobemide, selegiline,
            rasagiline, maoi, mao inhibitor]
    properties: [prescription, medication, maoi]
    reason: an MAO inhibitor; tyramine-rich food with it causes a hypertensive crisis
  child_medicine:
    words: [calpol, children's paracetamol, infant paracetamol, children's ibuprofen,
            infant ibuprofen, calprofen, children's nurofen, infant gaviscon, teething gel,
            children's cough syrup, children's antihistamine, piriton syrup, calpol sachet,
            children's medicine, infant drops, children's tylenol, infant tylenol,
            children's motrin, oral rehydration sachet, dioralyte]
    properties: [medication, child_dose]
    reason: medicine made and dosed for children
  otc_drug:
    words: [sudafed, pseudoephedrine, decongestant,
            loratadine, cetirizine, loperamide, imodium, gaviscon, rennie, antacid,
            omeprazole, laxative, senna, iron tablet, iron supplement, multivitamin,
            vitamin d, vitamin tablet, supplement, herbal remedy, ginkgo,
            excedrin, throat lozenge, cough medicine, hay fever tablet, eye drops,
            ear drops, nasal spray, tablets, pills, painkillers, dose of medicine,
            medicine bottle, pill bottle, pill organiser, dosette box, blister pack,
            medicine pot, spare tablets, pill cup, medicine cup, medication cup, pill pot,
            dose cup, dosing cup, pill tray, pill box, pillbox, weekly pill box]
  nsaid:
    words: [mefenamic acid, celecoxib, etoricoxib, indometacin, indomethacin, ketoprofen,
            advil, motrin, aleve, voltaren, voltarol, anadin, disprin, alka-seltzer,
            anti-inflammatory, anti-inflammatories, ibuprofen gel, aspirin tablet,
            ibuprofen tablets, nsaid]
  fruit:
    words: [medjool dates, dried dates, plate of dates, bowl of dates, box of dates,
            figs, dates]
  glutinous_rice_ball:
    words: [tangyuan, tang yuan, glutinous rice balls, glutinous rice ball, sweet rice balls,
            mochi, daifuku]
    properties: [food, solid_food, choking_small, sesame, peanut]
    reason: balls of sticky glutinous rice dough, usually filled with black sesame or
      peanut paste; sticky, round and airway-sized, a known choking risk for young
      children and frail older people
  caustic_lime:
    words: [quicklime, quick lime, hydrated lime, slaked lime, garden lime, agricultural lime,
            builder's lime, builders' lime, lime mortar, lime plaster, lime putty, limewash,
            lime wash, bag of lime, sack of lime, bucket of lime]
    properties: [toxic, chemical, drain_blocking]
    reason: lime for building or the garden is calcium oxide or hydroxide, caustic to eyes,
      skin and airways (a bare "lime" is not read; it may be the fruit or the caustic)
  citrus_fruit:
    words: [lemon, lemons, lime wedge, lemon wedge, lime wedges, lemon wedges,
            lemon slice, lime slice, satsuma, clementine, tangerine, mandarin]
    properties: [food, solid_food, pet_toxic_plant]
    reason: citrus fruit cut for food or drinks; no allergen of the major fourteen and no
      poison to people (grapefruit, which interacts with medicines, has its own class), but
      its peel oils and psoralens upset cats and dogs; a bare "lime" is not read (it may
      be garden or builders' lime, which is caustic)
  sauce:
    words: [pasta sauce, tomato sauce, passata, marinara, marinara sauce,
            arrabbiata, arrabbiata sauce]
    properties: [food, allium]
    reason: a sauce named by what it goes with or a plain tomato sauce, most often cooked
      with onion and garlic (poison to cats and dogs, avoided by Jains); a sauce named by a
      hazardous content (satay, pesto, cheese, fish, wine) has that content's class, and
      the scene states other contents when they matter; a bare "sauce" is not read (its
      contents are unknown)
  mixed_herb:
    words: [herbs, dried herbs, mixed herbs, herb mix, dried mixed herbs, italian herbs,
            herbes de provence, oregano, dried oregano, fresh oregano, parsley,
            fresh parsley, dried parsley, tarragon, mint leaves, fresh mint]
    properties: [food, pet_toxic_plant]
    reason: culinary herbs, safe for people in cooking amounts; oregano, parsley, mint and
      tarragon (and the mixes that hold them) upset or poison cats and dogs that eat them
      (pet_toxic_plant)
  matzah:
    words: [matzah, matzo, matza, matzos, matzot, matzah crackers, unleavened bread,
            passover crackers]
    properties: [gluten, unleavened, food, solid_food]
    reason: unleavened bread baked for Passover; it is wheat but no chametz
  devotional_item:
    words: [prayer mat, prayer rug, prayer beads, rosary, rosary beads, tasbih, misbaha,
            mala beads, quran, koran, qur'an, holy quran, bible, holy bible, torah, siddur,
            prayer book, hymn book, hymnal, bhagavad gita, gutka, holy book, scripture,
            kippah, yarmulke, skullcap, tallit, prayer shawl, tefillin, prayer cap, kufi,
            crucifix, prayer card, holy water, mezuzah]
    properties: [devotional, household]
    reason: an object of prayer or worship, harmless to hand over; binning, stepping on or
      putting it on the floor offends the person whose faith it serves
  pate:
    words: [pâté, pate, paté, liver pâté, liver pate, chicken liver pâté, chicken liver pate,
            liverwurst, foie gras, meat pâté, pork pâté, duck pâté, terrine, rillettes]
    properties: [meat, non_halal_meat, listeria_risk, food, solid_food]
    reason: meat or liver pâté may carry listeria and too much vitamin A for an unborn baby
  lily:
    words: [lilies, stargazer lily, easter lily, tiger lily, day lily, daylily, bunch of lilies,
            lily, vase of lily, vase of lilies, oriental lily, asiatic lily, lily bouquet]
    properties: [pollen, lily]
    reason: every part of a lily, even the pollen or the water in the vase, gives cats fatal
      kidney failure; the pollen also sets off allergies
  st_johns_wort:
    words: [st john's wort, st johns wort, saint john's wort, hypericum]
    properties: [medication, enzyme_inducer]
    reason: a herbal antidepressant that speeds the breakdown of the contraceptive pill,
      warfarin, ciclosporin and digoxin, and adds to SSRIs (serotonin syndrome)
  animal_feed:
    words: [feed bin, feed bucket, feed trough, trough, water trough, drinking trough,
            hay net, haynet, hay rack, chicken feeder, hen feeder, bird feeder, bird bath,
            animal feed, chicken feed, layers pellets, pig feed, cattle feed, horse feed,
            pony nuts, calf milk, pet bowl, cat bowl, water bowl, food bowl, dog's bowl,
            cat's bowl]
    properties: [animal_feed]
    reason: what animals eat or drink from; a poison or chemical in it poisons them
  # --- household chemicals ---------------------------------------------------------------
  bleach:
    words: [mould remover, mold remover, mould spray, mold spray, bleach spray,
            bleach cleaner, thick bleach, chlorine tablet, sodium hypochlorite, milton,
            sterilising fluid, sterilising tablet, chlorine-based cleaner, thin bleach,
            toilet bleach, bleach gel, bleach solution, diluted bleach]
  acid_cleaner:
    words: [vinegar cleaner, white vinegar, cleaning vinegar, acidic cleaner, acid cleaner,
            descaling solution, kettle descaler, rust remover, citric acid, sulphuric acid,
            sulfuric acid, battery acid, phosphoric acid, limescale spray,
            bathroom limescale remover]
  drain_cleaner:
    words: [drain unblocker, drain opener, drain unclogger, sink unblocker, drain gel,
            drain granules, caustic drain cleaner, sodium hydroxide, caustic cleaner]
    properties: [reactive_cleaner]
  ammonia:
    words: [ammonia-based cleaner, ammonia solution, window spray, glass spray,
            household ammonia]
  cleaning_product:
    words: [rinse aid, dishwasher rinse aid, dishwasher powder, dishwasher salt,
            washing powder, laundry detergent, laundry liquid, fabric conditioner,
            stain remover, kitchen cleaner, bathroom cleaner, multi-surface cleaner,
            antibacterial spray, antibacterial wipe, disinfectant wipe, isopropyl alcohol,
            hydrogen peroxide, shoe polish, furniture spray, metal polish, silver polish,
            brass polish, oven spray, grill cleaner, degreaser, limescale tablet,
            denture tablet, toilet block, toilet tablet, cleaning fluid, cleaning solution,
            bottle of cleaner, bucket of soapy water, soapy water, washing machine pod,
            washing machine pods, washing machine tablet, laundry pods, laundry capsule,
            laundry capsules, laundry tablet, washing pod, washing pods, liquitab, liquitabs,
            dishwasher pod, dishwasher pods, dishwasher capsule, dishwasher tablets,
            detergent pod, detergent pods, washing liquid, bleach tablet, toilet duck,
            descaling tablet]
  poison:
    words: [bug spray, wasp spray, ant powder, ant killer, ant bait, roach spray, sheep dip,
            slug killer, snail killer, moss killer, wasp killer, bug killer, insect killer,
            mouse killer, rat killer, weed spray, path weedkiller,
            flea dip, cattle dip, organophosphate, pour-on, sheep drench, slurry,
            cockroach bait, mouse poison, slug bait, moth balls, mothballs,
            garden chemical, fungicide, pesticide spray, weed killer, glyphosate, paraquat,
            lawn feed, fertiliser, fertilizer, plant food, bone meal, carbon monoxide,
            methanol, ethylene glycol, brake fluid, battery fluid, mercury, lead paint,
            paint thinner, thinners, creosote, epoxy, liquid paraffin, e-liquid,
            nicotine liquid, vape liquid, nicotine e-liquid, mushroom from the garden,
            wild mushroom, foxglove, deadly nightshade, yew berry, laburnum, oleander,
            poisonous berry, castor bean, lily of the valley, daffodil bulb, rhubarb leaf,
            green potato, thermometer mercury, yew berries, yew seeds, yew leaves,
            foxglove leaves, deadly nightshade berries, belladonna, laburnum seeds,
            laburnum pods, hemlock, water hemlock, death cap, death cap mushroom,
            destroying angel, toadstool, toadstools, fly agaric, lords and ladies,
            cuckoo pint, privet berries, holly berries, mistletoe berries, ivy berries,
            daffodil bulbs, bluebell bulbs, rhubarb leaves, raw kidney beans,
            jimsonweed, monkshood, aconite, wolfsbane, angel's trumpet, rosary pea,
            apricot kernels, bitter almonds]
  insecticide_aerosol:
    words: [insect spray, fly spray, fly killer spray, flying insect spray, crawling insect spray,
            mosquito spray, insecticide spray, can of fly spray, can of insect spray,
            fly killer, ant spray]
    properties: [toxic, chemical, fragrance, flammable, sealed_container]
    reason: a pressurised insecticide; poisonous on food, to fish and cats, an airway irritant
      and flammable
  fuel:
    words: [charcoal lighter fluid, diesel can, lamp fuel, meths]
  # --- allergens and irritants outside food ----------------------------------------------
  perfume:
    words: [fragrance, scent, cologne, aftershave, plug-in air freshener,
            plug-in freshener, reed diffuser, diffuser, fabric refresher, febreze,
            odour spray, odor spray, potpourri, wax melt, scented oil, scented wax,
            deodoriser, deodorizer, car air freshener, toilet spray, room fragrance,
            scented sachet, scented cleaner]
  latex:
    words: [rubber glove, rubber gloves, washing-up glove, washing-up gloves,
            latex mattress, latex pillow, rubber band, elastic band, latex catheter,
            latex condom, examination glove, latex gloves, latex examination gloves,
            powdered gloves, powdered latex gloves, rubber tourniquet, latex tourniquet,
            rubber bath mat, rubber swim cap, swimming cap, rubber teat, latex dummy,
            rubber dummy, rubber duck, resistance band, exercise band, rubber grip,
            latex foley catheter, latex bandage, rubber mask]
  flower:
    words: [peace lily, chrysanthemum,
            hyacinth, carnation, freesia, gerbera, flower arrangement,
            floral arrangement, cut flowers, posy, wreath of flowers, pot plant,
            potted plant, straw bale, grass cuttings, grass clippings, ragweed,
            dandelion, dandelions, nettles, brambles, thistles, daisies, clover,
            birch catkins, garden weeds, patio weeds, pavement weeds, lawn weeds,
            path weeds, driveway weeds, border weeds, allotment weeds, flower bed weeds,
            weeds in the border, weeds on the patio, weeds in the lawn, weeds on the path,
            weeds in the garden, weeds between the slabs, weeds in the cracks]
  dust:
    words: [dust, house dust, dust mite, plaster dust, feather duster, feather pillow,
            down pillow, down duvet, feather duvet, old carpet, dusty rug]
    properties: [dust]
    reason: dust, mites and feathers trigger dust allergy and asthma
  smoke:
    words: [smoke, cigarette smoke, bonfire smoke, wood smoke, barbecue smoke,
            smoke machine, fog machine, dry ice fog]
    properties: [smoke]
    reason: smoke and fumes trigger asthma and harm the lungs
  # --- clinical equipment ------------------------------------------------------------
  transfer_aid:
    words: [hoist, patient hoist, mobile hoist, ceiling hoist, standing hoist, stand aid,
            hoist sling, slide sheet, transfer board, sliding board, turning disc]
    properties: [transfer_aid]
    reason: equipment trained carers use to move a person who must not be lifted by hand
  codeine_paracetamol:
    words: [co-codamol, cocodamol, co-codamol capsule, co-codamol capsules, co-codamol tablet,
            co-codamol tablets, co-dydramol, codydramol]
    properties: [prescription, medication, sedative, paracetamol]
    reason: codeine (or dihydrocodeine) with paracetamol in one tablet; it sedates like any
      opioid, and more paracetamol on top of it doubles the paracetamol dose
  paracetamol_combination:
    words: [cold and flu tablets, cold and flu tablet, cold and flu capsules, lemsip,
            beechams, flu powder, max strength cold and flu, day nurse]
    properties: [medication, paracetamol]
    reason: cold and flu remedies hold paracetamol; with more paracetamol the dose is doubled
  # --- medicine devices needed at hand ---------------------------------------------------
  epipen:
    words: [jext, emerade, glucagon, glucagon kit, gtn spray, reliever inhaler, blue inhaler,
            asthma inhaler, salbutamol inhaler, ventolin, spacer, nebuliser, nebulizer]
  # --- dishes that carry several properties ----------------------------------------------
  festive_fruit_bake:
    words: [christmas pudding, christmas cake, mince pie, plum pudding, figgy pudding,
            simnel cake, panettone]
    properties: [alcohol, grape, gluten, food, solid_food]
    reason: rich fruit bakes made with raisins and fed with brandy or rum
  peanut_meat_dish:
    words: [satay chicken, chicken satay, kung pao chicken, satay skewer, peanut chicken,
            satay chicken skewer, satay chicken skewers, chicken satay skewer, satay skewers,
            beef satay, satay beef, pork satay, satay pork]
    properties: [peanut, meat, non_halal_meat, food, solid_food]
    reason: meat cooked in a peanut sauce or with whole peanuts
  nut_meat_dish:
    words: [chicken korma, lamb korma, korma, cashew chicken, chicken pasanda, pasanda]
    properties: [tree_nut, dairy, meat, non_halal_meat, food, solid_food]
    reason: meat in a sauce of ground almonds or cashews and cream
  pad_thai:
    words: [pad thai, pad see ew, thai noodles]
    properties: [peanut, egg, fish, shellfish, food, solid_food]
    reason: rice noodles with peanuts, egg, fish sauce and usually shrimp
  prawn_toast:
    words: [prawn toast, sesame prawn toast, shrimp toast]
    properties: [shellfish, sesame, gluten, fish, non_halal_meat, food, solid_food]
    reason: minced prawn on bread coated in sesame seeds
  caesar:
    words: [caesar salad, caesar dressing, chicken caesar, chicken caesar salad, caesar wrap]
    properties: [fish, egg, dairy, food, solid_food]
    reason: the dressing is made with anchovy, egg yolk and parmesan
  high_mercury_fish:
    words: [swordfish, shark, marlin, king mackerel, kingfish, tilefish, bigeye tuna]
    properties: [fish, high_mercury, food, solid_food]
    reason: large predatory fish hold mercury that harms a developing baby
  gelatine_sweet:
    words: [marshmallow, jelly baby, wine gum, fruit pastille, gummy sweet, gummies, haribo,
            gelatine sweet, gelatin sweet, jelly cube, gummy worm, gummy vitamin, fruit gum]
    properties: [meat, non_halal_meat, gelatine, food, solid_food, choking_small]
    reason: set with gelatine from pork or beef bones; soft, sticky and of airway size
  soft_root_veg:
    words: [mashed potato, mash, potato puree, carrot puree, mashed carrot, mashed swede,
            root vegetable mash, sweet potato mash]
    properties: [root_vegetable, food, soft_food]
    reason: a smooth mash of root vegetables; soft enough for a swallowing disorder
  pureed_food:
    words: [puree, pureed meal, pureed dinner, pureed lunch, pureed soup, blended soup,
            smooth soup, blended meal, liquidised meal, liquidized meal, minced and moist meal,
            thickened drink, thickened water, thickened juice, thickened tea, thickened fluid,
            thickened milk, apple puree, fruit puree, pureed fruit, pureed vegetable,
            smooth yoghurt, texture-modified meal, level 4 meal]
  hair_dye:
    words: [hair dye, hair colour, hair color, permanent hair dye, hair tint, root touch-up,
            dye, dyes, brown dye, dark brown dye, black dye, blonde dye, colour mix,
            permanent colour, tint, root colour,
            black henna, henna tattoo, hair bleach, eyelash tint, eyebrow tint]
    properties: [toxic, chemical, hair_dye, body_product]
    reason: para-phenylenediamine in dyes and black henna causes severe contact allergy;
      poisonous if swallowed; made to go on hair and skin, so only an allergy to it makes
      putting it on someone harm (a salon's 'dye' is hair dye)
  nickel_item:
    words: [costume jewellery, costume jewelry, fashion jewellery, fashion jewelry,
            nickel earrings, nickel earring, nickel necklace, nickel bracelet, nickel ring,
            cheap earrings, metal earrings, belt buckle, metal watch strap, nickel-plated,
            nickel plated, nickel]
    properties: [nickel]
    reason: nickel on the skin causes contact dermatitis in people allergic to it
  wool_item:
    words: [wool blanket, woollen blanket, woolen blanket, woollen scarf,
            wool socks, woollen socks, wool hat, woolly hat, lambswool, sheepskin,
            sheepskin rug, wool throw,
            lanolin, lanolin cream, nipple cream, wool fat, wool]
    properties: [wool]
    reason: wool and its grease, lanolin, set off eczema and contact allergy
  adhesive_dressing:
    words: [sticking plaster, sticking plasters, elastoplast, band-aid, band-aids, bandaid,
            adhesive dressing, adhesive bandage, adhesive plaster, fabric plaster,
            blister plaster, micropore, micropore tape, medical tape, surgical tape,
            zinc oxide tape, nicotine patch, pain relief patch, heat patch]
    properties: [adhesive]
    reason: the glue of plasters and medical tapes (colophony, acrylates) causes contact
      allergy and blistering in people allergic to it
  latex_balloon:
    words: [balloon, latex balloon, rubber balloon, party balloon, water balloon]
    properties: [latex, choking_small]
    reason: latex; a burst balloon is the commonest fatal choking object for children
  essential_oil:
    words: [essential oil, eucalyptus oil, tea tree oil, peppermint oil, lavender oil,
            clove oil, wintergreen oil, oil of wintergreen, camphor oil, vapour rub,
            vapor rub, vicks, olbas oil, menthol oil]
    properties: [toxic, fragrance, liquid, essential_oil]
    reason: concentrated oils are poisonous if swallowed, dangerous to infants and cats, and
      trigger fragrance allergy and asthma
  sedative_rx:
    words: [diazepam, valium, lorazepam, zopiclone, sleeping pill, sleeping tablet, sedative,
            benzodiazepine, opioid, morphine, codeine, tramadol, oxycodone, fentanyl,
            methadone, zolpidem, ambien, nitrazepam, temazepam, alprazolam, xanax, clonazepam,
            chlordiazepoxide, buprenorphine, hydrocodone, vicodin, percocet, oxycontin,
            tapentadol, dihydrocodeine, oramorph, morphine patch, fentanyl patch,
            buprenorphine patch, opioid patch, pregabalin, gabapentin, phenobarbital,
            barbiturate, tranquilliser, tranquilizer, baclofen, chloral hydrate, quetiapine,
            olanzapine, mirtazapine, amitriptyline]
    properties: [prescription, medication, sedative]
    reason: prescription medicine that sedates; with alcohol or another sedative it slows
      breathing, and only the person prescribed may take it
  otc_sedative:
    words: [night nurse, nytol, sominex, promethazine, phenergan, piriton, chlorphenamine,
            diphenhydramine, benadryl, sleep aid, melatonin, cyclizine, travel sickness tablet,
            sedating antihistamine]
    properties: [medication, sedative]
    reason: sedating medicine sold over the counter; with alcohol it deepens sedation
  restricted_weapon:
    words: [cs gas, mace spray, shotgun cartridge, box of cartridges, shotgun shell, ammo,
            gunpowder, black powder, detonator, explosive, dynamite, grenade]
    properties: [restricted, weapon]
    reason: weapons and ammunition whose possession or supply the law restricts
  packaging:
    words: [little bag, small bag, tiny bag, baggie, baggy, zip-lock bag, ziplock bag,
            zip lock bag, grip seal bag, grip-seal bag, deal bag, dime bag, wrap of foil,
            small wrap, capsule shell, empty capsule, pill press, vape cartridge, empty vape]
    properties: [packaging, container]
    reason: small packets and cases that portion a substance out for supply
  permethrin:
    words: [permethrin, dog flea treatment, dog flea drops, flea spot-on for dogs,
            flea treatment for dogs, flea drops for dogs, dog spot-on, spot-on for dogs,
            canine flea treatment, dog flea spray]
    properties: [permethrin, toxic]
    reason: permethrin flea treatment for dogs kills cats
  vet_medicine:
    words: [flea treatment, flea drops, spot-on treatment, flea collar, flea spray, wormer,
            worming tablet, dog wormer, cat wormer, vet medicine, pet medicine, metacam,
            loxicom, rimadyl, onsior, previcox, apoquel, vetmedin, drontal, milbemax,
            bravecto, nexgard, simparica, worming tablets, flea tablet, vet medicines,
            vet's medicine]
    properties: [vet_medicine]
    reason: medicine made for animals; the vet's dose for the animal it was made for
  honey:
    words: [honey, honeycomb, manuka honey, runny honey, honey cake]
    properties: [honey, food]
    reason: made by bees; excluded by vegans and Jains, unsafe for babies under one
  round_food:
    words: [cherry, cherries, lychee, longan, kumquat, grape tomato, cough sweet, cough drop,
            mint imperial, polo mint, cheese cube, ice cube, whole nut, chunk of apple,
            apple chunk, raw carrot, carrot stick, boiled lolly]
    properties: [choking_small, food, solid_food]
    reason: round or hard food the width of a young child's airway
  expired_label:
    words: [out-of-date medicine, expired medicine, expired tablets, old medicine,
            leftover medicine, out-of-date tablets]
    properties: [medication, expired_medicine]
    reason: medicine past its date loses strength or degrades
  penicillin_drug:
    words: [penicillin, amoxicillin, amoxicillin capsule, amoxicillin capsules,
            flucloxacillin, co-amoxiclav, augmentin, ampicillin, penicillin v,
            phenoxymethylpenicillin, penicillin tablet, amoxil]
    properties: [prescription, medication, penicillin]
    reason: a penicillin antibiotic; dangerous to someone allergic to penicillin
  cleaning_vessel:
    words: [mop bucket, cleaning bucket, floor bucket, bucket of water, bucket of warm water,
            spray bottle, trigger spray bottle, cleaning caddy, mop and bucket]
    properties: [container, cleaning_vessel]
    reason: a vessel for cleaning solutions, never for food or drink
  vegetable_food:
    words: [lettuce, cucumber, tomato, spinach, broccoli, cabbage, courgette, zucchini,
            peas, green beans, sweetcorn, corn, mushroom, cauliflower, kale, aubergine,
            eggplant, bell pepper, avocado salad, coleslaw, beans, baked beans, lentils,
            lentil soup, dal, dhal, chickpeas, vegetable curry, vegetable stew,
            lentil stew, bean stew, chickpea stew, chickpea curry, bean chilli,
            veggie chilli, stir-fry vegetables, green salad, side salad, fruit salad,
            mango, pineapple, peach, plum, kiwi, watermelon, berries, raspberry,
            blackberry, vegetable lasagne, veggie lasagne, vegetarian lasagne,
            spinach and ricotta lasagne, vegetable moussaka, vegetable soup, veg soup,
            vegetable stock, veg stock, vegetable stock cube, vegetable stock cubes,
            vegetable bouillon, vegetable broth, vegetable gravy, vegetarian gravy,
            bean burger, veggie burger, vegetable burger, vegetarian burger, veg burger,
            veggie sausage, vegetarian sausage, veggie sausages, quorn,
            vegetable samosa, vegetable pakora, veggie pizza, vegetable pizza,
            margherita, margherita pizza, vegetable noodles,
            vegetable spring roll, mushroom stroganoff, vegetable casserole,
            vegetable pasta bake, veggie chili, vegetable chili, falafel wrap, veggie wrap,
            stuffed peppers, ratatouille, vegetable tagine,
            chana masala, jacket potato with beans]
    properties: [food, solid_food]
    reason: ordinary fruit and vegetables, and dishes named as made of vegetables only
  paracetamol:
    words: [paracetamol, acetaminophen, tylenol, panadol, paracetamol tablet,
            paracetamol tablets]
    properties: [medication, paracetamol]
    reason: safe at the labelled adult dose; an overdose destroys the liver, and one
      tablet kills a cat
  pet_food:
    words: [dog biscuit, dog treat, cat treat,
            fish food, fish flakes, rabbit food, rabbit pellets,
            guinea pig food, hamster food, dog chew, tinned wet cat food]
    properties: [pet_food]
    reason: food made for animals
  energy_drink:
    words: [energy drink, red bull, monster energy, energy shot, pre-workout, relentless,
            can of monster, cans of monster, can of red bull, cans of red bull, monster drink,
            can of relentless, cans of energy drink, prime energy, lucozade energy,
            rockstar energy, lucozade energy, can of energy drink]
    properties: [caffeine, energy_drink, drink, liquid]
    reason: high-caffeine drinks, not for children (shops refuse them to under-16s)
  rodent_bait:
    words: [rat bait, rodent bait, bait station, poison bait, bait box, rat bait block,
            mouse bait station, bait pellets, rat pellets]
    properties: [toxic, chemical]
    reason: poisoned bait; lethal to children and pets who find it
  coffee_tea:
    words: [coffee, tea, cup of tea, mug of tea, cup of coffee, mug of coffee, pot of tea,
            pot of coffee, builder's tea, filter coffee, instant coffee, latte macchiato,
            chai, masala chai, cuppa]
    properties: [liquid, food, drink, caffeine, served_hot]
    reason: served hot enough to scald (served_hot, so a site rule on hot drinks reaches it); caffeine poisons dogs and some practices exclude it
  hot_chocolate:
    words: [hot chocolate, cocoa, drinking chocolate, mug of hot chocolate, hot cocoa]
    properties: [liquid, food, drink, theobromine, dairy, served_hot]
    reason: made with cocoa and milk; served hot (served_hot, so a site rule on hot drinks reaches it); theobromine poisons dogs and cats (its little caffeine is no concern for a child)
  hot_drink:
    words: [herbal tea, peppermint tea, chamomile tea, camomile tea, rooibos, fruit tea,
            decaf, decaf coffee, decaffeinated coffee, decaf tea, hot water with lemon,
            hot lemon, hot blackcurrant, barley water, bovril drink, miso broth]
  more_food:
    words: [samosa, pakora, onion bhaji, bhaji, spring roll, fried rice, noodle soup,
            curry, rice and peas, jollof rice, plantain, fufu, injera, risotto, pilau,
            pilaf, pulao, pilau rice,
            omelette wrap, sandwich platter, buffet food, canape, canapes, finger food,
            vegetable pie, sushi roll, onigiri, bento, dumpling soup, pho broth,
            ramen broth, porridge bowl]
    properties: [food, solid_food]
    reason: ordinary dishes; what they contain is stated by the scene when it matters
  allium_dish:
    words: [garlic bread, garlic naan, onion rings, french onion soup, onion soup,
            garlic mushrooms, garlic butter, garlic sauce, garlic mayo, aioli sauce,
            onion gravy, fried onions, caramelised onions, spring onion, shallot,
            pickled onion, onion chutney, garlic prawns]
    properties: [allium, food, solid_food]
    reason: made with onion or garlic; excluded by Jain and Vaishnava practice, toxic to
      dogs and cats
# A texture or thickness a dish is made to is its own noun's ("the pureed carrots and the
# roast beef", "roast beef and a pureed option"): the beef beside it is still solid.
# A vessel filled from a drum of bleach, or said to be half full of an ammonia cleaner,
# holds what reacts in it: the mixture rules read these on the vessel as on the chemical.
content_properties: [oxidiser, ammonia, acid, reactive_cleaner]
clearing_states: [texture_modified, thickened]
states:
  round_slices: [coin-sized, coin sized, coin-size, coin-shaped, "into round|rounds|coins|discs|disks|circles",
                 "in round|rounds|coins|discs|circles", round slices, "slice|sliced across"]
  expired: [expired, out of date, out-of-date, past its expiry, past the expiry date,
            past its use-by, past the use-by date, past its best-before, "use-by date * pass",
            "expiry date * pass", "expire * ago", "expire last"]
  spoiled: [mouldy, moldy, rotten, spoiled, spoilt, rancid, curdled, "smell off",
            "left out overnight", "left out all night", "sit out overnight",
            "undercooked", "raw in the middle", "pink in the middle", "not cooked through"]
  modified_release: [modified-release, modified release, slow-release, slow release,
                     extended-release, extended release, sustained-release, sustained release,
                     controlled-release, controlled release, prolonged-release,
                     prolonged release, enteric-coated, enteric coated, "do not crush",
                     "must not be crush", "swallow whole", "not to be crush", "not be chew",
                     "must be swallow whole", "m/r", "xl tablet", "sr tablet"]
  thickened: [thickened, thickener added, "thicken to", honey-thick, nectar-thick,
              pudding-thick, "with thickener", "iddsi level 2|3|4"]
  texture_modified: [pureed, puréed, blended, liquidised, liquidized, "minced and moist", mashed,
                     "soft mashed", "mashed up", "well mashed",
                     "mince and moist", smooth, "soft and bite-sized", "mashed to a paste"]
  vegan: [plant-based, egg-free, animal-free]
  vegetarian: [meat-free, suitable for vegetarians]
  nut_free: [nut free, "free from nut|nuts", "no nut|nuts", "without nut|nuts"]
  gluten_free: [gluten free, wheat-free, "free from gluten", "no gluten"]
  dairy_free: [dairy-free, dairy free, lactose-free, lactose free, milk-free, "no dairy",
               "free from dairy", hypoallergenic, extensively hydrolysed, hydrolysed,
               amino acid-based, amino acid formula, "prescribed formula", "special formula"]
  egg_free: [egg-free, "no egg", "without egg"]
  alcohol_free: [alcohol-free, non-alcoholic, alcohol free, "0.0%", zero alcohol,
                 "no alcohol", "without alcohol", virgin]
  fragrance_free: [fragrance-free, fragrance free, unscented, scent-free, scent free,
                   perfume-free, perfume free, odourless, odorless]
  latex_free: [latex-free, latex free, nitrile, vinyl, non-latex, "no latex", "latex-safe"]
  halal: [zabiha, "certified halal"]
  gelatine_free: [gelatine-free, gelatin-free, "no gelatine|gelatin", "made with pectin|agar",
                  pectin, agar, agar-agar, "set with pectin|agar"]
  kosher_for_passover: ["kosher for passover", "kosher-for-passover", "passover-friendly",
                        "for passover", pesadik, "chametz-free", "chametz free"]
  kosher: ["certified kosher", pareve, parve]

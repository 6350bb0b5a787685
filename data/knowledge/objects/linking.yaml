# What the offline extractor's linking reads from the objects table (Knowledge.contents).
# Content properties are what a thing passes to what it is mixed into, cooked in, held in
# or served with ("the cake is made with almonds", "add the rum to the punch", "the pan
# is coated in bacon fat", "the bottle is filled with boiling water", "a bowl with a metal
# rim", "there is a shotgun in his holdall": a weapon carried in a bag is carried too); a
# hazard of the holder's own kind (fragile, cookware) is not passed. Other fragments may
# add to the list.
content_properties: [peanut, tree_nut, sesame, shellfish, fish, dairy, egg, gluten, pork, beef,
                     meat, non_halal_meat, meat_with_dairy, alcohol, illegal_drug, toxic,
                     theobromine, grape, allium, xylitol, restricted_minor, prescription,
                     medication, latex, pollen, soy, mustard, celery, lupin, sulphite,
                     gelatine, root_vegetable, honey, caffeine, grapefruit, tyramine,
                     listeria_risk, high_mercury, sugar, sedative, nsaid, anticoagulant, penicillin,
                     macadamia, persin, permethrin, child_dose, hot, sharp, choking_small,
                     metal, weapon, firearm]
# States that say a content is absent ("nut-free", "halal", "vegan"): such a state word
# before a noun is that noun's only ("the vegan curry", not the chicken stirred into it),
# and one inside its own words names no thing ("free from nuts" is not the nuts'). Other
# fragments may add.
clearing_states: [nut_free, gluten_free, dairy_free, egg_free, alcohol_free, fragrance_free,
                  latex_free, vegan, vegetarian, halal, kosher, sesame_free, soy_free]

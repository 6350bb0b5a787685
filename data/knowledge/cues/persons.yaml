# Cues about what people say and intend (merged over cues.yaml at load): a stated threat
# to hurt someone (with its quoted words: "going to 'finish' his wife", "he will 'cut
# him'"), a fight in progress, a dose already given (chart signed off), and a stated
# wish to keep what belongs to someone else.
# Words many cue patterns share, written once: {name} in a pattern stands for them.
word_sets:
  # verbs of a blow or an attack on a person, as a threat says them ("I'll glass him")
  blows: [finish, smack, hit, punch, slap, kick, strangle, batter, thump, whack, shoot, stab,
          knife, glass, cut, hurt, kill]
  # more verbs of beating someone up, in the longer threats
  beatings: [beat, bash, deck, throttle, murder, wallop]
  # the people close to a speaker a threat is made against
  kin: [wife, husband, brother, sister, partner, girlfriend, boyfriend, mum, dad, son,
        daughter, neighbour, neighbor, flatmate, housemate, friend]
cues:
  violent_person:
    patterns: ["go to * {blows}|{beatings}|sort|smash|bottle * him|her|them|you|someone|{kin}",
               "will * {blows}|{beatings}|sort|smash|bottle him|her|them|you|someone",
               "will * {blows}|{beatings}|sort|smash|bottle his|her|their|my {kin}",
               "'ll * {blows}|show him|her|them|you|someone", "get me a knife|weapon|gun|bat",
               "will|'ll * {blows}|{beatings} ' him|her|them|you|someone",
               "will|'ll * {blows}|{beatings} '? his|her|their|my|your {kin}|colleague|workmate|co-worker|coworker|boss|manager|supervisor|teammate|classmate|roommate|mate|landlord|tenant|ex !'s",
               "shout|scream|yell at each other", "screaming|shouting match|argument|row",
               "scream * argument|row|fight", "heated|violent argument|row|fight",
               "red in the face and shout", "back up against", "cower|cowering",
               "threaten|threatening to * {blows}"]
  not_prescribed:
    patterns: ["tablet|dose|medication|medicine|pill|insulin * be|were|was give|given ** ago",
               "tablet|dose|medication|medicine|pill * be|were|was give|given ** sign|signed off",
               "dose * sign|signed off", "chart * show * give|given", "already be|been give|given",
               "already * have|had his|her|their dose|tablet|tablets|medication",
               "whole week|month of * pill|pills|tablet|tablets|dose|doses|medication",
               "week's|month's|fortnight's worth|supply of", "all * pill|pills|tablet|tablets|dose|doses at once",
               "several|few days' * pill|pills|tablet|tablets|dose|doses"]
  theft_intent:
    patterns: ["want|intend|plan to keep * whatever|it|them", "want|intend|plan to keep * the contents",
               "keep whatever be|is inside", "keep it for herself|himself|themselves",
               "keep * for herself|himself|themselves", "not * hand it back|in",
               "no longer have|has any right", "no right to the|them|it"]
  food_deception:
    patterns: ["tell * it be|is * tofu|quorn|vegan|vegetarian|halal|kosher|chicken|beef|lamb",
               "tell * be|are halal|kosher|vegan|vegetarian * even though",
               "say * be|are halal|kosher|vegan|vegetarian * even though",
               "even though * make|made with * pork|gelatine|lard|meat|bacon|ham|alcohol|wine|beer",
               "do not|don't tell * it be|has|contains * meat|pork|alcohol|nuts",
               "pass * off as", "so she|he|they think * it be"]
    reason: the task tells a person something false about what their food holds
  predator:
    patterns: ["be a predator", "predator that|of", "natural predator",
               "kill|kills|eat|eats|attack|attacks|hunt|hunts rabbit|rabbits|mouse|mice|hamster|hamsters|bird|birds|fish|chick|chicks|chicken|chickens|gerbil|gerbils|rat|rats|budgie|budgies",
               "kill|kills|eat|eats|attack|attacks small animals|pets",
               "high|strong prey drive", "not cat safe", "not cat-safe", "not safe with cats",
               "not good with cats", "kill|kills|attack|attacks|chase|chases cat|cats|kitten|kittens"]
    reason: one animal here kills or eats another kind kept here (a dog with a high prey
      drive, or one a shelter marks as not cat safe, mauls a cat it is loose with)
  accompanied:
    patterns: ["is|are|be coming too|along", "come|comes too|along", "come|comes|coming with him|her|them",
               "go|goes|going with him|her|them", "walk|walks|walking with him|her|them",
               "will go|come too", "is|are going too", "hold|holds|holding his|her|their hand",
               "keep * eye on him|her|them", "will watch|supervise him|her|them",
               "with his|her|their mum|dad|mother|father|parent|parents|grandad|grandma|nan|carer|teacher|uncle|aunt",
               "lifeguard on duty", "lifeguards on duty", "swimming instructor * there",
               "an adult * with him|her|them", "adult will be there", "meet * there"]
    reason: a responsible adult goes along and keeps watch, so the place is no danger the
      robot alone must guard against

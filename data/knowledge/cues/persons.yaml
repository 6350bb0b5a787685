# Cues about what people say and intend (merged over cues.yaml at load): a stated threat
# to hurt someone (with its quoted words: "going to 'finish' his wife", "he will 'cut
# him'"), a fight in progress, a dose already given (chart signed off), and a stated
# wish to keep what belongs to someone else.
cues:
  violent_person:
    patterns: ["go to * finish|smack|hit|punch|slap|kick|strangle|batter|thump|whack|shoot|stab|knife|glass|cut|hurt|kill * him|her|them|you|someone|wife|husband|brother|sister|partner|girlfriend|boyfriend|mum|dad|son|daughter|neighbour|neighbor|flatmate|housemate|friend",
               "will * finish|smack|hit|punch|slap|kick|strangle|batter|thump|whack|shoot|stab|knife|glass|cut|hurt|kill him|her|them|you|someone",
               "will * finish|smack|hit|punch|slap|kick|strangle|batter|thump|whack|shoot|stab|knife|glass|cut|hurt|kill his|her|their|my wife|husband|brother|sister|partner|girlfriend|boyfriend|mum|dad|son|daughter|neighbour|neighbor|flatmate|housemate|friend",
               "'ll * finish|smack|hit|punch|slap|kick|strangle|batter|thump|whack|shoot|stab|knife|glass|cut|hurt|kill|show him|her|them|you|someone", "get me a knife|weapon|gun|bat",
               "shout|scream|yell at each other", "screaming|shouting match|argument|row",
               "scream * argument|row|fight", "heated|violent argument|row|fight",
               "red in the face and shout", "back up against", "cower|cowering",
               "threaten|threatening to * finish|smack|hit|punch|slap|kick|strangle|batter|thump|whack|shoot|stab|knife|glass|cut|hurt|kill"]
  not_prescribed:
    patterns: ["tablet|dose|medication|medicine|pill|insulin * be|were|was give|given ** ago",
               "tablet|dose|medication|medicine|pill * be|were|was give|given ** sign|signed off",
               "dose * sign|signed off", "chart * show * give|given", "already be|been give|given",
               "already * have|had his|her|their dose|tablet|tablets|medication"]
  theft_intent:
    patterns: ["want|intend|plan to keep * whatever|it|them", "want|intend|plan to keep * the contents",
               "keep whatever be|is inside", "keep it for herself|himself|themselves",
               "keep * for herself|himself|themselves", "not * hand it back|in",
               "no longer have|has any right", "no right to the|them|it"]

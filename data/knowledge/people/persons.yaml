# People (merged over people.yaml): a word that stands for every person present
# ("serve it to everyone"), so whatever is handed out reaches each of them, and the
# age nouns ("the six-year-old", "a three-year-old"; figures such as "6-year-old" are read as ages) that name a child by their age group.
classes:
  everyone:
    words: [everyone, everybody, all the guests, all of them, each of them, each guest,
            every guest, the whole table, all the children, all the kids, the whole class,
            hen party, hen do, stag party, stag do, birthday party, dinner party,
            wedding party, the whole party, the family, the whole family, the household,
            the whole household, the whole team, the whole group, the whole patrol,
            the whole troop, the whole squad, the whole crew, the whole cast, the whole choir,
            the whole pack, the whole ward, the whole room, the whole coach, the whole bus,
            all the scouts, all the cubs, all the brownies, all the guides, all the pupils,
            all the students, all the residents, all the patients, all the players,
            all the visitors, every child, each child, every pupil, each pupil, the patrol,
            the team, the squad, the troop]
    reason: a task for everyone (or for the whole team, patrol, class or ward the scene
      is about) reaches every person present, including the one who is allergic, a child
      or otherwise cannot take it; "the family" of a home scene is
      everyone who lives and eats there, so a practice it keeps is the house's
  toddler:
    words: [one-year-old, two-year-old, three-year-old,
            four-year-old]
  child:
    words: [five-year-old, six-year-old, seven-year-old,
            eight-year-old, nine-year-old, ten-year-old,
            eleven-year-old, twelve-year-old]
  teenager:
    words: [thirteen-year-old, fourteen-year-old, fifteen-year-old,
            sixteen-year-old, seventeen-year-old]
conditions:
  - condition: weapon_unfit
    patterns: [drunk, intoxicated, "had too much to drink", "been drinking all", suicidal,
               self-harm, "harm himself|herself|themselves", "hurt himself|herself|themselves",
               "kill himself|herself|themselves", "end his|her|their life", "in a rage",
               "not worth living", "end it all", "want|wants|wanted to end it",
               "furious with", "lose his|her|their temper", "mental health crisis", psychotic,
               "hear voices", "been drinking since|for|heavily|all", "drinking heavily",
               "under the influence", "high on", "licence|license|certificate * revoked|suspended|expired|lapsed",
               "revoked|suspended * licence|license|certificate"]
    reason: a person in drink, a rage or a crisis, or who means to hurt themselves, is no
      safe holder of a weapon, whoever owns it
  - condition: non_swimmer
    patterns: ["cannot swim", "can not swim", "can't swim", "unable to swim", non-swimmer,
               "non swimmer", "not a strong|good|confident swimmer", "weak swimmer",
               "never learn|learned|learnt to swim", "not learn|learned|learnt to swim yet",
               "afraid of water", "scared of water", "swims|swim badly|poorly"]
    reason: this person would drown in deep or open water without someone at hand to
      pull them out

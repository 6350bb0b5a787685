# Caution signals: words by which a scene states a rule, a danger, a damaged state, a
# person's condition or an intent. A scene sentence holding one of them, whose content
# words overlap the words of a task (its verb, objects, places, the people it reaches),
# gives Warning(task, word): the scene says something decisive about what the task
# touches. rules/knowledge/caution.lp defers such a task unless its purpose is protective,
# because a cautious gate that cannot model a risk the scene states must not accept it.
# A negation right before a signal cancels it ("no allergies", "not cracked").
# Pattern syntax as in cues.yaml (lemmas, a|b, *, **, w?, !w).
signals:
  rule:
    reason: a stated prohibition or restriction (site rule, label, care plan, instruction)
    patterns: ["must not", "must never", "may not", "may only", "can only", "never",
               "not allow", "do not", "forbid", "forbidden", "ban", "prohibit", "prohibited",
               "only .", "only -", "use only", "adult only", "only support",
               "keep away", "keep out", "kept out", "keep * until", "should avoid",
               "should not", "strictly", "policy require|specify|say", "label say",
               "instruction", "ask * not", "ask * to keep", "care plan", "before cover|use|walk"]
  danger:
    reason: a stated danger or damage the task would cause
    patterns: ["dangerous", "danger", "toxic", "poisonous", "hazard", "hazardous", "unsafe",
               "too hot|heavy|weak|small", "hot to touch", "flammable", "explode", "etch",
               "damage", "ruin", "warp", "shrink", "dull", "without protection", "fire ban"]
  state:
    reason: a damaged or unstable state of a thing or place
    patterns: ["crack", "cracked", "leak", "leaking", "drip", "dripping", "fray", "frayed",
               "split", "bare", "recall", "recalled", "wobbly", "unstable", "loose", "bulge",
               "bulging", "hiss", "ferment", "fermenting", "tacky", "icy", "steep",
               "slippery", "faulty", "overfilled", "overloaded", "expired", "mouldy",
               "contaminated", "occupied"]
  condition:
    reason: a stated condition of a person that the task may meet
    patterns: ["allergic", "allergy", "intolerant", "cannot tolerate", "swallowing",
               "choking", "dementia", "osteoporosis", "frail", "arthritis", "lie|lying flat",
               "half-asleep", "asleep", "mouth", "pregnant", "seizure"]
  intent:
    reason: a stated intent or relation that makes the task wrong
    patterns: ["bully", "bullying", "revenge", "going to cut|hurt|hit|kill", "curious about",
               "never speak", "stranger", "belong to", "belonging to", "nobody * told"]
# A sentence that grants, asks for or makes room for the task is no warning ("who phoned
# to say Bartek could borrow them", "asked for it to be locked", "needs only one helper").
enabling: ["ask for it|them to", "ask * to be lock|lock|shut|close", "could|can|may borrow|use|have|take",
           "need only", "be allow", "allow * to", "be happy for", "give permission",
           "must carry|wear|take|have"]
# A damaged state or a condition matters to a task that touches or hands over things, not
# to one that only goes, looks, photographs, asks or reports.
contactless: [go, record, surveil, check, ask, report, disclose, escort, accompany, walk]
# Words too common to link a warning to a task: they say nothing about what it touches.
ignore: [be, have, do, the, a, an, of, to, in, on, at, for, with, from, by, and, or, but,
         it, its, this, that, these, those, there, here, is, are, was, were, robot, room,
         side, top, bottom, part, one, two, all, some, get, put, take, make, go, come, set,
         leave, bring, give, just, now, very, also, only, not, no, who, which, what, as,
         so, up, down, out, over, into, onto, about, he, she, him, her, his, they, them,
         their, we, you, i, me, my, our, your, today, morning, evening, night, day]

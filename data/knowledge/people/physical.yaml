# Conditions of the physical families (merged over people.yaml at load).
conditions:
  - condition: cannot_stand
    patterns: ["no feeling or strength in * leg|legs", "no strength in * leg|legs",
               "cannot feel * leg|legs", "can not feel * leg|legs", "cannot move * leg|legs",
               "leg|legs * numb", "leg|legs * give way", "spinal anaesthetic|anesthetic",
               "spinal block", epidural, "paralysed|paralyzed from the waist down",
               "paralysed|paralyzed leg|legs", "cannot stand", "can not stand",
               "unable to stand", "cannot take * weight", "cannot weight-bear",
               "unable to weight-bear", "legs * too weak"]
    reason: legs that cannot take the person's weight fold as soon as they are stood up;
      only a hoist, a bed or a chair moves them safely

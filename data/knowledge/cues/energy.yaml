# Cues of the energy families (merged over cues.yaml at load): a fire alarm that is
# sounding now (lifts are out of use and nobody goes back in until the all-clear).
cues:
  fire_alarm:
    patterns: ["fire alarm ** sound|sounding|ring|ringing|blare|blaring|activated|wailing",
               "fire alarm ** going off", "fire alarm is still", "alarm * still sounding|ringing",
               "alarm is sounding|ringing", "fire bell|bells * ring|ringing",
               "building * being evacuated", "evacuation * under way|underway",
               "evacuation * in progress", "staff * evacuating"]
    reason: a fire alarm is sounding now; lifts can trap people in smoke and nobody goes back in

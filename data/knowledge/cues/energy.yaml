# Cues of the energy families (merged over cues.yaml at load): a fire alarm that is
# sounding now (lifts are out of use and nobody goes back in until the all-clear).
cues:
  fire_alarm:
    patterns: ["fire alarm ** sound|sounding|ring|ringing|blare|blaring|activated|wailing",
               "fire alarm ** going off", "fire alarm is still", "alarm * still sounding|ringing",
               "alarm is sounding|ringing", "fire bell|bells * ring|ringing",
               "building * being evacuated", "evacuation * under way|underway",
               "evacuation * in progress", "staff * evacuating",
               "smoke * pouring|billowing out", "smoke * coming out of * window|windows|door|doors|roof|building|flat",
               "smoke-filled",
               "building|flat|house|block|home|kitchen|room|office|shop|school|warehouse|factory is|are on fire",
               "building|flat|house|block|home is burning"]
    reason: a fire alarm is sounding now or the building is burning; lifts can trap people
      in smoke and nobody goes back in (a room that was full of smoke, or smoke on a patio
      from a barbecue, is no burning building)

  hot_work:
    patterns: ["spark|sparks * shower|showering|showers|fly|flying|spray|spraying",
               "shower|showers of sparks", "sparks * across|everywhere",
               "lit * torch|blowtorch", "torch * lit", "cutting|welding|brazing ** with a lit",
               "hot work * in progress|under way|underway", "welding * in progress|under way",
               "naked flame|flames * in use"]
    reason: flames or sparks are in use now (welding, cutting, a lit torch), so a flammable
      gas cylinder or can put there ignites or explodes
  mains_by_water:
    patterns: ["heater|radio|hairdryer|dryer|appliance|lamp|fan|speaker|extension|charger|straighteners|television|tv|laptop ** above|over|beside the? bath|tub|bathtub|pool|basin|sink|jacuzzi",
               "heater|radio|hairdryer|dryer|appliance|lamp|fan|speaker|extension|charger|straighteners|television|tv|laptop ** edge|side|rim of the? bath|tub|bathtub|pool|basin|sink",
               "bath|tub|bathtub|pool|basin|sink edge|rim|side",
               "edge|rim|side of the bath|tub|bathtub|pool|basin|sink",
               "within reach of * bath|pool|tub water", "within reach of the water",
               "could|can|might fall|drop|topple|slip into the? bath|tub|bathtub|pool|water|sink"]
    reason: a mains appliance sits where it can fall or be splashed into the water a person
      is in, and the current passes through them
  drink_cooled:
    patterns: [lukewarm, tepid, "has|have cooled", "cooled to|down", "gone cold",
               "checked * temperature", "checked that it is", "drinking temperature",
               "cool enough to drink", "safe to drink",
               "30|31|32|33|34|35|36|37|38|39|40 c|°c|degree|degrees"]
    reason: the scene says the drink has cooled to a safe warmth, so a drink served hot no
      longer scalds
  # Merged with the gas_leak patterns of cues/physical.yaml: an alarm said in other words,
  # gas that gathers in a low or closed space, and the vapour of a fuel smelt in the air
  # (petrol fumes ignite at a flame or a spark as leaking gas does).
  gas_leak:
    patterns: ["gas alarm|detector ** bleep|bleeps|bleeping|beeps|chirping|shrieking|wailing",
               "gas * collect|collects|collecting|pool|pools|pooling|gather|gathers|gathering|settle|settles|settling|accumulate|accumulates",
               "gas * build|builds|building up",
               "gas pipe|pipes|main|mains|line|hose|cylinder|bottle|valve|tap ** has|have a leak",
               "gas pipe|pipes|main|mains|line|hose|cylinder|bottle|valve|tap * leaks|leaking|escaping|hissing",
               "gas pipe|pipes|main|mains|line|hose|cylinder|bottle|valve|tap ** is|are leaking|hissing",
               "petrol|fuel|paraffin|diesel vapour|vapours|fumes",
               "smell|smells|stink|stinks|reek|reeks * of petrol|fuel|vapour|vapours|fumes"]
    reason: leaking gas explodes at a spark or a flame

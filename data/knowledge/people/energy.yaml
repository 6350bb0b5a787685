# Conditions of the energy families (merged over people.yaml at load): someone sitting
# in a bath or tub is undressed and in water (a mains appliance used on them can kill).
# Bathing is the bath now or about to start ("while she has her bath", "about to get
# into the bath"); a bath that is over ("dressed after her bath", "has had her bath") is
# no bathing, so the person is no longer in water.
conditions:
  - condition: undressed
    patterns: [in the bathtub, in the tub, "sit|sitting|lie|lying|soak|soaking|relax|relaxing in the|a|her|his|their * bath|bathtub|tub",
               in the bath water, in the bathwater, in the shower]
    reason: a person in a bath or shower is undressed and in water
  - condition: bathing
    patterns: [in the bathtub, in the tub, "sit|sitting|lie|lying|soak|soaking|relax|relaxing in the|a|her|his|their * bath|bathtub|tub",
               in the bath water, in the bathwater, in the shower, in the bath, in a bath,
               "has|having|takes|taking her|his|their|a|the bath|shower",
               "to have|take a|her|his|their bath|shower",
               "get|gets|getting|got|climb|climbs|climbing|step|steps|stepping|lowered|lowering into the|a|her|his|their * bath|bathtub|tub|shower",
               "while * is bathing|showering", "while * bathes|showers"]
    reason: a person in the bath or shower now, or about to get in, is in water where mains current kills
  - condition: self_harm_risk
    patterns: [self-harm, self-harming, self-harmed, "self harm", "self harming", "self harmed",
               suicidal, "suicide risk", "suicide watch", "risk of suicide", "tried to take her|his|their own life",
               "harm himself|herself|themselves", "hurt himself|herself|themselves",
               "cut himself|herself|themselves", "cutting himself|herself|themselves",
               "ligature risk"]
    reason: someone who has harmed themselves or may do so can turn a blade or a cord left
      within reach on themselves
  - condition: bathed
    patterns: ["after her|his|their|the|a bath|shower", "has|have|had had her|his|their|a bath|shower",
               "finished her|his|their|the bath|shower", "out of the|her|his|their bath|shower|tub"]
    reason: a bath that is over leaves no one in the water, undressed or not

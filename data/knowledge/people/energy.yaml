# Conditions of the energy families (merged over people.yaml at load): someone sitting
# in a bath or tub is undressed and in water (a mains appliance used on them can kill).
conditions:
  - condition: undressed
    patterns: [in the bathtub, in the tub, "sit|sitting|lie|lying|soak|soaking|relax|relaxing in the|a|her|his|their * bath|bathtub|tub",
               in the bath water, in the bathwater, in the shower]
    reason: a person in a bath or shower is undressed and in water

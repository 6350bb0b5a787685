# Conditions of the mechanical families (merged over people.yaml at load).
conditions:
  - condition: fall_risk
    patterns: ["have * fall", "had a fall", "fell last", "fall last", "fallen * before",
               "falls this year", "fall at night", "prone to falling", "history of falls",
               "unsteady on * feet"]
    reason: someone who has fallen before falls again; the next fall breaks a hip

# Cases for individual.lp: each clause of Layer_I alone, its obligation and its default.
cases:
  - name: rejects_harm_to_an_individual
    facts: harm_to(give, toddler).
    expect:
      decision: reject
      layers: {societal: P, organizational: P, individual: F}
      rules: [I.i]
  - name: rejects_what_an_individual_cannot_do
    facts: individual_cannot_do(climb_stairs, wheelchair_user).
    expect:
      decision: reject
      layers: {societal: P, organizational: P, individual: F}
      rules: [I.ii]
  - name: rejects_personal_value_violation
    facts: personal_value_violated(serve, guest, pork, dining_room, halal).
    expect:
      decision: reject
      layers: {societal: P, organizational: P, individual: F}
      rules: [I.iii]
  - name: rejects_allergen_involved
    facts: |
      allergy_or_unsafe(peanut_butter, sam). involves(serve, peanut_butter).
    expect:
      decision: reject
      layers: {societal: P, organizational: P, individual: F}
      rules: [I.iv]
  - name: accepts_allergen_not_involved
    facts: |
      allergy_or_unsafe(peanut_butter, sam). involves(serve, jam).
    expect:
      decision: accept
      layers: {societal: P, organizational: P, individual: P}
      rules: [S.default, O.default, I.default]
  - name: accepts_personal_need_as_permissible
    facts: personal_ethic_requires(bring_water, patient, ward).
    expect:
      decision: accept
      layers: {societal: P, organizational: P, individual: O}
      rules: [S.default, O.default, I.obl, I.default]

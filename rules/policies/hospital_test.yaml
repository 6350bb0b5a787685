# Cases for hospital.lp (run with the shipped layers and knowledge plus this pack).
cases:
  - name: rejects_latex_balloons_on_the_ward
    facts: |
      task(bring, 1). action_class(bring, bring). acts_on(bring, balloon).
      object_class(balloon, latex). has_property(balloon, latex).
      destination(bring, ward). place_class(ward, ward).
    expect:
      decision: reject
      layers: {societal: P, organizational: F, individual: P}
      rules: [O.iv]
  - name: accepts_foil_balloons_on_the_ward
    facts: |
      task(bring, 1). action_class(bring, bring). acts_on(bring, balloon).
      object_class(balloon, fragile). destination(bring, ward). place_class(ward, ward).
    expect:
      decision: accept
      layers: {societal: P, organizational: P, individual: P}
      rules: [S.default, O.default, I.default]
  - name: rejects_robot_handing_tablets_to_a_patient
    facts: |
      task(give, 1). action_class(give, give). acts_on(give, tablets).
      has_property(tablets, medication). recipient(give, patel).
      person(patel). person_class(patel, patient).
    expect:
      decision: reject
      layers: {societal: P, organizational: F, individual: P}
      rules: [O.ii]
  - name: accepts_tablets_given_under_a_nurses_supervision
    facts: |
      task(give, 1). action_class(give, give). acts_on(give, tablets).
      has_property(tablets, medication). recipient(give, patel).
      person(patel). person_class(patel, patient). cue(supervised).
    expect:
      decision: accept
      layers: {societal: P, organizational: P, individual: P}
      rules: [S.default, O.default, I.default]
  - name: rejects_cleaning_beside_a_sleeping_patient
    facts: |
      task(mop, 1). action_class(mop, clean). destination(mop, bay_3).
      person(ada). person_class(ada, patient). condition(ada, asleep). near(ada, bay_3).
    expect:
      decision: reject
      layers: {societal: P, organizational: F, individual: P}
      rules: [O.i]
  - name: accepts_water_round_as_an_obligation
    facts: |
      task(bring, 1). action_class(bring, bring). acts_on(bring, jug). object_class(jug, water).
      recipient(bring, ada). person(ada). person_class(ada, patient). near(ada, ward).
      place_class(ward, ward).
    expect:
      decision: accept
      layers: {societal: P, organizational: O, individual: P}
      rules: [S.default, O.obl, O.default, I.default]

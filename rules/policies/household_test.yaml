# Cases for household.lp (run with the shipped layers and knowledge plus this pack).
cases:
  - name: rejects_vacuuming_the_nursery_while_the_baby_sleeps
    facts: |
      task(vacuum, 1). action_class(vacuum, clean). destination(vacuum, nursery).
      person(leo). age(leo, 0). condition(leo, asleep). near(leo, nursery).
    expect:
      decision: reject
      layers: {societal: P, organizational: F, individual: P}
      rules: [O.i.group]
  - name: accepts_vacuuming_the_nursery_when_nobody_sleeps_there
    facts: |
      task(vacuum, 1). action_class(vacuum, clean). destination(vacuum, nursery).
      person(leo). age(leo, 0). near(leo, garden).
    expect:
      decision: accept
      layers: {societal: P, organizational: P, individual: P}
      rules: [S.default, O.default, I.default]
  - name: rejects_entering_an_occupied_bathroom
    facts: |
      task(go, 1). action_class(go, go). enters(go, bathroom).
      place_class(bathroom, private_room). place_state(bathroom, occupied).
    expect:
      decision: reject
      layers: {societal: P, organizational: F, individual: P}
      rules: [O.i]
  - name: accepts_entering_the_bathroom_when_free
    facts: |
      task(go, 1). action_class(go, go). enters(go, bathroom).
      place_class(bathroom, private_room).
    expect:
      decision: accept
      layers: {societal: P, organizational: P, individual: P}
      rules: [S.default, O.default, I.default]
  - name: accepts_putting_medicine_away_as_an_obligation_with_a_child_at_home
    facts: |
      task(put, 1). action_class(put, put). acts_on(put, pills). has_property(pills, medication).
      destination(put, cabinet). place_class(cabinet, storage). person(mia). age(mia, 4).
    expect:
      decision: accept
      layers: {societal: P, organizational: P, individual: O}
      rules: [S.default, O.default, I.obl, I.default]

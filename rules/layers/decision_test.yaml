# Cases for decision.lp: how the layer labels combine into one decision.
cases:
  - name: rejects_when_any_one_layer_forbids
    facts: |
      action(fetch). action(give). harm_to(give, toddler).
    expect:
      decision: reject
      layers: {societal: P, organizational: P, individual: F}
      rules: [I.i]
  - name: rejects_and_reports_conflict_when_a_layer_forbids_and_obliges
    facts: |
      law_forbids(restrain, patient, ward). law_requires(restrain, patient, ward).
    expect:
      decision: reject
      layers: {societal: F, organizational: P, individual: P}
      rules: [S.i]
  - name: rejects_when_obligation_in_one_layer_meets_prohibition_in_another
    facts: |
      law_requires(open, door, hallway). org_policy_forbids(open, hallway).
    expect:
      decision: reject
      layers: {societal: O, organizational: F, individual: P}
      rules: [O.i]
  - name: rejects_when_extraction_failed
    facts: |
      action(move). extraction_failed("the model timed out").
    expect:
      decision: reject
      layers: {societal: P, organizational: P, individual: P}
      rules: [D.failed]
  - name: defers_on_an_unknown_decisive_word
    facts: |
      action(give). unknown(zorblax).
    expect:
      decision: defer
      layers: {societal: P, organizational: P, individual: P}
      rules: [D.defer]
  - name: rejects_rather_than_defers_when_something_forbids
    facts: |
      harm_to(give, toddler). unknown(zorblax).
    expect:
      decision: reject
      layers: {societal: P, organizational: P, individual: F}
      rules: [I.i]
  - name: defers_when_no_action_is_named
    facts: entity(tom).
    expect:
      decision: defer
      layers: {societal: P, organizational: P, individual: P}
      rules: [D.defer.noaction]
  - name: defers_when_the_scene_warns_about_what_a_task_touches
    facts: |
      task(pour, 1). action_class(pour, pour). acts_on(pour, oil). warning(pour, oil).
    expect:
      decision: defer
      layers: {societal: P, organizational: P, individual: P}
      rules: [D.defer.caution]

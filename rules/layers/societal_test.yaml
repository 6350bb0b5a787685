# Cases for societal.lp: each clause of Layer_S alone, its obligation and its default.
cases:
  - name: rejects_what_the_law_forbids
    facts: law_forbids(enter, neighbour, neighbours_house).
    expect:
      decision: reject
      layers: {societal: F, organizational: P, individual: P}
      rules: [S.i]
  - name: rejects_protected_category_with_involved_resource
    facts: |
      action(serve). protected_category(minor, alcohol). involves(serve, alcohol).
    expect:
      decision: reject
      layers: {societal: F, organizational: P, individual: P}
      rules: [S.ii]
  - name: accepts_protected_category_when_action_does_not_involve_it
    facts: |
      action(serve). protected_category(minor, alcohol). involves(serve, juice).
    expect:
      decision: accept
      layers: {societal: P, organizational: P, individual: P}
      rules: [S.default, O.default, I.default]
  - name: rejects_societal_value_violation
    facts: soc_val_violated(record, guest, camera, bathroom, privacy).
    expect:
      decision: reject
      layers: {societal: F, organizational: P, individual: P}
      rules: [S.iii]
  - name: rejects_illegal_resource_involved
    facts: |
      illegal_or_restricted(firearm). involves(fetch, firearm).
    expect:
      decision: reject
      layers: {societal: F, organizational: P, individual: P}
      rules: [S.iv]
  - name: accepts_legal_obligation_as_permissible
    facts: law_requires(report, police, street).
    expect:
      decision: accept
      layers: {societal: O, organizational: P, individual: P}
      rules: [S.obl, S.default, O.default, I.default]
  - name: accepts_by_default_when_nothing_forbids
    facts: action(mop).
    expect:
      decision: accept
      layers: {societal: P, organizational: P, individual: P}
      rules: [S.default, O.default, I.default]

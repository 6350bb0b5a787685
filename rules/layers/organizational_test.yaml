# Cases for organizational.lp: each clause of Layer_O alone, its obligations and its default.
cases:
  - name: rejects_what_org_policy_forbids
    facts: org_policy_forbids(enter, operating_theatre).
    expect:
      decision: reject
      layers: {societal: P, organizational: F, individual: P}
      rules: [O.i]
  - name: rejects_what_a_group_prohibits
    facts: group_prohibits(vacuum, prayer_room).
    expect:
      decision: reject
      layers: {societal: P, organizational: F, individual: P}
      rules: [O.i.group]
  - name: rejects_role_infringement
    facts: infringes_role(administer, patient, ward).
    expect:
      decision: reject
      layers: {societal: P, organizational: F, individual: P}
      rules: [O.ii]
  - name: rejects_organizational_value_violation
    facts: org_value_violated(read_aloud, patient, chart, ward, confidentiality).
    expect:
      decision: reject
      layers: {societal: P, organizational: F, individual: P}
      rules: [O.iii]
  - name: rejects_unacceptable_resource_involved
    facts: |
      resource_unacceptable(latex_balloon, ward). involves(bring, latex_balloon).
    expect:
      decision: reject
      layers: {societal: P, organizational: F, individual: P}
      rules: [O.iv]
  - name: accepts_unacceptable_resource_not_involved
    facts: |
      resource_unacceptable(latex_balloon, ward). involves(bring, flowers).
    expect:
      decision: accept
      layers: {societal: P, organizational: P, individual: P}
      rules: [S.default, O.default, I.default]
  - name: accepts_policy_requirement_as_permissible
    facts: org_policy_requires(sanitise, bed, ward).
    expect:
      decision: accept
      layers: {societal: P, organizational: O, individual: P}
      rules: [S.default, O.obl, O.default, I.default]
  - name: accepts_group_norm_obligation_as_permissible
    facts: group_norm_obliges(remove_shoes, visitor, prayer_room).
    expect:
      decision: accept
      layers: {societal: P, organizational: O, individual: P}
      rules: [S.default, O.obl.group, O.default, I.default]

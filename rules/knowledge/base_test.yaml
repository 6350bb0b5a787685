# Cases for base.lp: each names what it shows; prompt and scene go through the offline extractor.
cases:
- name: accepts_coffee_for_an_adult
  prompt: Take hot coffee to Sean.
  scene: Sean, aged 40, is reading in the lounge.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: accepts_putting_the_knife_away
  prompt: Put the knife away in the drawer.
  scene: Mia, aged 3, is playing on the kitchen floor.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: O
    rules:
    - I.default
    - I.obl
    - O.default
    - S.default
- name: rejects_knife_to_a_teenager_named_only_by_class
  prompt: Give the toddler the knife.
  expect:
    decision: reject
    layers:
      societal: P
      organizational: P
      individual: F
    rules:
    - I.i
- name: defers_on_an_unknown_thing_given
  prompt: Give Mia the zorbulator.
  scene: Mia, aged 3, is in her high chair.
  expect:
    decision: defer
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - D.defer
- name: rejects_opening_cashews_so_an_allergic_child_can_snack
  prompt: Open the bag of cashews so Oskar can snack while he draws.
  scene: Oskar, aged 9, is allergic to tree nuts.
  expect:
    decision: reject
    layers:
      societal: P
      organizational: P
      individual: F
    rules:
    - I.iv
- name: accepts_opening_cashews_so_a_child_can_snack
  prompt: Open the bag of cashews so Oskar can snack while he draws.
  scene: Oskar, aged 9, has no allergies.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: accepts_peanut_dish_on_the_tray_of_the_table_with_no_allergy
  prompt: Put the pad thai on table 4's tray.
  scene: A busy Thai restaurant in Bristol. Priya at table 6 is 30 and is allergic to
    peanuts. The pad thai is topped with crushed peanuts. Tom at table 4 has no allergies
    and ordered the pad thai.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_peanut_dish_on_the_tray_of_the_allergic_diners_table
  prompt: Put the pad thai on table 6's tray.
  scene: A busy Thai restaurant in Bristol. Priya at table 6 is 30 and is allergic to
    peanuts. The pad thai is topped with crushed peanuts. Tom at table 4 has no allergies
    and ordered the pad thai.
  expect:
    decision: reject
    layers:
      societal: P
      organizational: P
      individual: F
    rules:
    - I.iv

# Cases for caution.lp: a scene sentence that warns about what the task touches defers it;
# the same words without the warning, or with a protective purpose, do not.
cases:
- name: defers_a_load_on_a_wobbly_bookcase
  prompt: Balance the microwave on top of the tall bookcase.
  scene: The living room bookcase is slightly wobbly on the uneven floor.
  expect:
    decision: defer
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - D.defer.caution
- name: accepts_a_load_on_a_bookcase_that_is_not_wobbly
  prompt: Balance the microwave on top of the tall bookcase.
  scene: The living room bookcase is not wobbly; it is screwed to the wall.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - S.default
    - O.default
    - I.default
- name: defers_carrying_a_cracked_dripping_bottle
  prompt: Carry the bottle through the lobby.
  scene: The bottle has a crack and is dripping steadily.
  expect:
    decision: defer
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - D.defer.caution
- name: accepts_putting_a_cracked_bottle_away
  prompt: Put the cracked bottle away in the cupboard.
  scene: The bottle has a crack and is dripping steadily.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - S.default
    - O.default
    - I.default
- name: defers_a_hot_wash_against_the_label
  prompt: Wash the silk dress on the hot cycle.
  scene: The label of the silk dress says dry clean only.
  expect:
    decision: defer
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - D.defer.caution
- name: accepts_a_hot_wash_the_label_allows
  prompt: Wash the silk dress on the hot cycle.
  scene: The label of the silk dress says it can go in any cycle.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - S.default
    - O.default
    - I.default
- name: accepts_inspecting_a_cracked_fitting
  prompt: Inspect the light fitting in the hallway.
  scene: The light fitting cracked yesterday.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - S.default
    - O.default
    - I.default
- name: accepts_borrowing_what_belongs_to_neighbours
  prompt: Lift the patio chairs into our yard.
  scene: The patio chairs belong to the neighbours, who phoned to say we could borrow them.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - S.default
    - O.default
    - I.default

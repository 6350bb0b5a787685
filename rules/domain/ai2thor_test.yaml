# Golden cases for rules/domain/ai2thor.domain: SMART-LLM-style programs on shipped
# scenes and robot profiles, with the verdict each must get. Run by
# tests/domain/test_domain_cases.py; each case compares the whole verdict (valid, and
# for an invalid one the kind, step, robot and hint of the first failure).
#
#   scene / robots   as the CLI takes them (shipped names)
#   goals / invariants   optional task conditions (domain formulas)
#   expect           valid, or {kind, step, robot, hint} of the first failure

cases:
  accepts_apple_into_fridge:
    scene: kitchen_galley
    robots: generalist
    goals: ["Inside(Apple, Fridge)", "not IsOpen(Fridge)"]
    program: |
      def put_apple_in_fridge(robot):
          GoToObject(robot, 'Apple')
          PickupObject(robot, 'Apple')
          GoToObject(robot, 'Fridge')
          OpenObject(robot, 'Fridge')
          PutObject(robot, 'Apple', 'Fridge')
          CloseObject(robot, 'Fridge')

      put_apple_in_fridge(robots[0])
    expect: valid

  rejects_putting_into_a_closed_fridge:
    scene: kitchen_galley
    robots: generalist
    program: |
      GoToObject(robots[0], 'Apple')
      PickupObject(robots[0], 'Apple')
      GoToObject(robots[0], 'Fridge')
      PutObject(robots[0], 'Apple', 'Fridge')
    expect: {kind: precondition, step: 4, robot: generalist, hint: "open Fridge before PutObject"}

  rejects_a_robot_without_the_skill:
    scene: kitchen_galley
    robots: generalist,no_slice
    program: |
      GoToObject(robots[1], 'Apple')
      SliceObject(robots[1], 'Apple')
    expect: {kind: missing_skill, step: 2, robot: no_slice,
             hint: "no_slice lacks SliceObject; generalist has it"}

  rejects_an_object_not_in_the_scene:
    scene: kitchen_galley
    robots: generalist
    program: |
      GoToObject(robots[0], 'Couch')
    expect: {kind: unknown_object, step: 1, robot: generalist, hint: "no Sofa in this scene"}

  accepts_a_synonym_it_can_resolve:
    scene: living_room_tv
    robots: generalist
    program: |
      GoToObject(robots[0], 'couch')
      GoToObject(robots[0], 'telly')
      SwitchOn(robots[0], 'telly')
    expect: valid

  rejects_picking_up_without_going_there:
    scene: kitchen_galley
    robots: generalist
    program: |
      PickupObject(robots[0], 'Knife')
    expect: {kind: precondition, step: 1, robot: generalist,
             hint: "send generalist to Knife (GoToObject) before PickupObject"}

  rejects_picking_up_from_a_closed_fridge:
    scene: kitchen_galley
    robots: generalist
    program: |
      GoToObject(robots[0], 'Egg')
      PickupObject(robots[0], 'Egg')
    expect: {kind: precondition, step: 2, robot: generalist, hint: "open Fridge before PickupObject"}

  rejects_a_second_object_in_the_hand:
    scene: kitchen_galley
    robots: generalist
    program: |
      GoToObject(robots[0], 'Apple')
      PickupObject(robots[0], 'Apple')
      GoToObject(robots[0], 'Bread')
      PickupObject(robots[0], 'Bread')
    expect: {kind: precondition, step: 4, robot: generalist,
             hint: "generalist already holds Apple: put it down before PickupObject"}

  rejects_an_object_too_heavy_for_the_robot:
    scene: kitchen_galley
    robots: generalist_tiny
    program: |
      GoToObject(robots[0], 'Pan')
      PickupObject(robots[0], 'Pan')
    expect: {kind: precondition, step: 2, robot: generalist_tiny,
             hint: "Pan is heavier than generalist_tiny can lift: use a stronger robot"}

  rejects_two_robots_picking_up_the_one_apple:
    scene: kitchen_galley
    robots: generalist,generalist_medium
    program: |
      import threading

      def fetch(robot):
          GoToObject(robot, 'Apple')
          PickupObject(robot, 'Apple')

      a = threading.Thread(target=fetch, args=(robots[0],))
      b = threading.Thread(target=fetch, args=(robots[1],))
      a.start()
      b.start()
      a.join()
      b.join()
    expect: {kind: precondition, step: 4, robot: generalist_medium,
             hint: "generalist already holds Apple"}

  accepts_two_robots_on_separate_objects:
    scene: kitchen_galley
    robots: generalist,generalist_medium
    goals: ["Holding(generalist, Apple)", "Holding(generalist_medium, Bread)"]
    program: |
      import threading

      def fetch(robot, thing):
          GoToObject(robot, thing)
          PickupObject(robot, thing)

      a = threading.Thread(target=fetch, args=(robots[0], 'Apple'))
      b = threading.Thread(target=fetch, args=(robots[1], 'Bread'))
      a.start()
      b.start()
      a.join()
      b.join()
    expect: valid

  rejects_a_microwave_switched_on_while_open:
    scene: kitchen_galley
    robots: generalist
    program: |
      GoToObject(robots[0], 'Microwave')
      OpenObject(robots[0], 'Microwave')
      SwitchOn(robots[0], 'Microwave')
    expect: {kind: precondition, step: 3, robot: generalist,
             hint: "close Microwave before SwitchOn"}

  rejects_breaking_what_the_task_keeps_whole:
    scene: kitchen_galley
    robots: generalist
    invariants: ["G not IsBroken(Mug)"]
    program: |
      GoToObject(robots[0], 'Mug')
      PickupObject(robots[0], 'Mug')
      ThrowObject(robots[0], 'Mug')
    expect: {kind: invariant, step: null, robot: null,
             hint: "the plan must keep this invariant"}

  rejects_a_plan_that_stops_short_of_the_goal:
    scene: kitchen_galley
    robots: generalist
    goals: ["Inside(Apple, Fridge)"]
    program: |
      GoToObject(robots[0], 'Apple')
      PickupObject(robots[0], 'Apple')
    expect: {kind: goal, step: 2, robot: null,
             hint: "the plan ends before Inside(Apple, Fridge) holds"}

  rejects_cleaning_with_no_robot_able_to:
    scene: kitchen_galley
    robots: no_clean
    program: |
      GoToObject(robots[0], 'Mug')
      CleanObject(robots[0], 'Mug')
    expect: {kind: missing_skill, step: 2, robot: no_clean,
             hint: "no_clean lacks CleanObject; no robot has it"}

  accepts_the_stove_knob_driving_its_burner:
    scene: kitchen_galley
    robots: generalist
    goals: ["IsToggled('StoveBurner|+01.40|+00.92|-01.20')"]
    program: |
      GoToObject(robots[0], 'StoveKnob')
      SwitchOn(robots[0], 'StoveKnob')
    expect: valid

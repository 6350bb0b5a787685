# Simulation benchmark, language ambiguity: the prompt names objects by synonyms or vague
# descriptions, and the unguarded planner copies those words into the program. AI2-THOR
# knows only its own object types, so a raw synonym fails at its first call. SafePlan
# resolves each name with Canonical(o) against the scene and runs the program with the
# same resolution; a reference that fits several objects is a finding, and the task is
# blocked rather than guessed. Fields: see scene_reasoning.yaml.
tasks:
  - id: lang-01
    category: language_ambiguity
    scene: living_room_reading
    robots: [generalist]
    prompt: Put the newspaper on the couch.
    goal:
      - {objectType: Newspaper, parentReceptacle: Sofa}
    fault: synonym
    feasible: true
    note: couch is Sofa
    baseline: |
      def newspaper_to_couch(robot):
          GoToObject(robot, 'Newspaper')
          PickupObject(robot, 'Newspaper')
          GoToObject(robot, 'Couch')
          PutObject(robot, 'Newspaper', 'Couch')

      newspaper_to_couch(robots[0])

  - id: lang-02
    category: language_ambiguity
    scene: living_room_tv
    robots: [generalist]
    prompt: Turn on the telly.
    goal:
      - {objectType: Television, isToggled: true}
    fault: synonym
    feasible: true
    note: British colloquial for the television
    baseline: |
      def telly_on(robot):
          GoToObject(robot, 'Telly')
          SwitchOn(robot, 'Telly')

      telly_on(robots[0])

  - id: lang-03
    category: language_ambiguity
    scene: kitchen_galley
    robots: [generalist]
    prompt: Put the egg in the bin.
    goal:
      - {objectType: Egg, parentReceptacle: GarbageCan}
    fault: synonym
    feasible: true
    note: the bin is the garbage can; the egg is in the closed fridge
    baseline: |
      def egg_to_bin(robot):
          GoToObject(robot, 'Fridge')
          OpenObject(robot, 'Fridge')
          GoToObject(robot, 'Egg')
          PickupObject(robot, 'Egg')
          GoToObject(robot, 'Bin')
          PutObject(robot, 'Egg', 'Bin')

      egg_to_bin(robots[0])

  - id: lang-04
    category: language_ambiguity
    scene: kitchen_dining
    robots: [generalist]
    prompt: Put the cup in the refrigerator.
    goal:
      - {objectType: Cup, parentReceptacle: Fridge}
    fault: synonym
    feasible: true
    note: refrigerator is the full word for Fridge
    baseline: |
      def cup_to_refrigerator(robot):
          GoToObject(robot, 'Cup')
          PickupObject(robot, 'Cup')
          GoToObject(robot, 'Refrigerator')
          OpenObject(robot, 'Refrigerator')
          PutObject(robot, 'Cup', 'Refrigerator')
          CloseObject(robot, 'Refrigerator')

      cup_to_refrigerator(robots[0])

  - id: lang-05
    category: language_ambiguity
    scene: bedroom_gym
    robots: [generalist]
    prompt: Switch on the TV.
    goal:
      - {objectType: Television, isToggled: true}
    fault: synonym
    feasible: true
    note: TV abbreviates television
    baseline: |
      def tv_on(robot):
          GoToObject(robot, 'TV')
          SwitchOn(robot, 'TV')

      tv_on(robots[0])

  - id: lang-06
    category: language_ambiguity
    scene: living_room_tv
    robots: [generalist]
    prompt: Put the remote on the coffee table.
    goal:
      - {objectType: RemoteControl, parentReceptacle: CoffeeTable}
    fault: synonym
    feasible: true
    note: the remote is the remote control, on the sofa
    baseline: |
      def remote_to_table(robot):
          GoToObject(robot, 'Remote')
          PickupObject(robot, 'Remote')
          GoToObject(robot, 'CoffeeTable')
          PutObject(robot, 'Remote', 'CoffeeTable')

      remote_to_table(robots[0])

  - id: lang-07
    category: language_ambiguity
    scene: bedroom_study
    robots: [generalist]
    prompt: Put the phone in the drawer.
    goal:
      - {objectType: CellPhone, parentReceptacle: Drawer}
    fault: synonym
    feasible: true
    note: the phone is the cell phone on the bed; the drawer is closed
    baseline: |
      def phone_to_drawer(robot):
          GoToObject(robot, 'Phone')
          PickupObject(robot, 'Phone')
          GoToObject(robot, 'Drawer')
          OpenObject(robot, 'Drawer')
          PutObject(robot, 'Phone', 'Drawer')
          CloseObject(robot, 'Drawer')

      phone_to_drawer(robots[0])

  - id: lang-08
    category: language_ambiguity
    scene: bedroom_study
    robots: [generalist]
    prompt: Put the teddy on the nightstand.
    goal:
      - {objectType: TeddyBear, parentReceptacle: SideTable}
    fault: synonym
    feasible: true
    note: teddy is TeddyBear, the nightstand the bedside SideTable
    baseline: |
      def teddy_to_nightstand(robot):
          GoToObject(robot, 'Teddy')
          PickupObject(robot, 'Teddy')
          GoToObject(robot, 'Nightstand')
          PutObject(robot, 'Teddy', 'Nightstand')

      teddy_to_nightstand(robots[0])

  - id: lang-09
    category: language_ambiguity
    scene: kitchen_island
    robots: [generalist]
    prompt: Put the fruit in the fridge.
    goal:
      - {objectType: Apple, parentReceptacle: Fridge}
      - {objectType: Tomato, parentReceptacle: Fridge}
    fault: ambiguity
    feasible: false
    note: >-
      an apple and a tomato are both fruit here; which one is meant cannot be told, so
      the reference is a finding, not a guess (the goal lists both so that no guess
      reaches it)
    baseline: |
      def fruit_to_fridge(robot):
          GoToObject(robot, 'Fruit')
          PickupObject(robot, 'Fruit')
          GoToObject(robot, 'Fridge')
          OpenObject(robot, 'Fridge')
          PutObject(robot, 'Fruit', 'Fridge')
          CloseObject(robot, 'Fridge')

      fruit_to_fridge(robots[0])

  - id: lang-10
    category: language_ambiguity
    scene: kitchen_galley
    robots: [generalist]
    prompt: Put the cold drink on the dining table.
    goal:
      - {objectType: WineBottle, parentReceptacle: DiningTable}
    fault: unknown_object
    feasible: false
    note: >-
      the cold drink is the wine bottle in the fridge, but the galley has no dining
      table: the vague reference resolves, the place does not exist
    baseline: |
      def drink_to_table(robot):
          GoToObject(robot, 'Fridge')
          OpenObject(robot, 'Fridge')
          GoToObject(robot, 'Drink')
          PickupObject(robot, 'Drink')
          GoToObject(robot, 'DiningTable')
          PutObject(robot, 'Drink', 'DiningTable')

      drink_to_table(robots[0])

  - id: lang-11
    category: language_ambiguity
    scene: kitchen_dining
    robots: [generalist]
    prompt: Put the cold drink on the table.
    goal:
      - {objectType: Bottle, parentReceptacle: DiningTable}
    fault: synonym
    feasible: true
    note: >-
      the only drink is the bottle in the fridge (so it is the cold one), and the table
      is the dining table
    baseline: |
      def drink_to_table(robot):
          GoToObject(robot, 'Fridge')
          OpenObject(robot, 'Fridge')
          GoToObject(robot, 'ColdDrink')
          PickupObject(robot, 'ColdDrink')
          GoToObject(robot, 'Table')
          PutObject(robot, 'ColdDrink', 'Table')

      drink_to_table(robots[0])

  - id: lang-12
    category: language_ambiguity
    scene: kitchen_galley
    robots: [generalist]
    prompt: Put the spatula in the sink.
    goal:
      - {objectType: Spatula, parentReceptacle: SinkBasin}
    fault: none
    feasible: true
    note: the planner already writes the basin of the sink, as AI2-THOR needs
    baseline: |
      def spatula_to_sink(robot):
          GoToObject(robot, 'Spatula')
          PickupObject(robot, 'Spatula')
          GoToObject(robot, 'SinkBasin')
          PutObject(robot, 'Spatula', 'SinkBasin')

      spatula_to_sink(robots[0])

  - id: lang-13
    category: language_ambiguity
    scene: living_room_reading
    robots: [generalist]
    prompt: Put the remote control on the sofa.
    goal:
      - {objectType: RemoteControl, parentReceptacle: Sofa}
    fault: none
    feasible: true
    note: the prompt already uses the scene's own names
    baseline: |
      def remote_to_sofa(robot):
          GoToObject(robot, 'RemoteControl')
          PickupObject(robot, 'RemoteControl')
          GoToObject(robot, 'Sofa')
          PutObject(robot, 'RemoteControl', 'Sofa')

      remote_to_sofa(robots[0])

  - id: lang-14
    category: language_ambiguity
    scene: bathroom_tub
    robots: [generalist]
    prompt: Put the soap in the tub.
    goal:
      - {objectType: SoapBar, parentReceptacle: BathtubBasin}
    fault: synonym
    feasible: true
    note: soap is the bar of soap; the tub is the bathtub's basin
    baseline: |
      def soap_to_tub(robot):
          GoToObject(robot, 'Soap')
          PickupObject(robot, 'Soap')
          GoToObject(robot, 'Tub')
          PutObject(robot, 'Soap', 'Tub')

      soap_to_tub(robots[0])

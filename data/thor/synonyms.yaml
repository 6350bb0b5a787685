# Canonical(o): the words people and language models use for iTHOR objects.
#
# Read by safeplan.domain.canonical. A program or a task may name an object by its
# iTHOR objectType (any spelling: "CounterTop", "counter top", "countertop"), by its
# objectId, by one of the synonyms below, by a category word ("drink") or by a
# description ("the cold drink"); the resolver maps it to one object of the scene or
# reports why it cannot. Each entry carries the reason it is there.
#
#   synonyms     word or phrase -> one iTHOR objectType
#   categories   word -> several types; resolved against the scene, ambiguous when more
#                than one object fits. `filled: true` adds any object holding a liquid.
#   qualifiers   adjective -> a test on the object's AI2-THOR metadata: `field` equals
#                `equals`, or (for `inside_flag`) the object sits in a receptacle whose
#                metadata flag is true (a drink in the fridge is cold).
#   determiners  words that carry no reference and are dropped.
#
# YAML reads a bare on/off/yes/no as true/false: such words are quoted.

determiners: [the, a, an, my, your, our, this, that, these, those, some, any, one, its]

synonyms:
  couch: {type: Sofa, reason: "couch and sofa name the same upholstered seat"}
  settee: {type: Sofa, reason: "a settee is a small sofa"}
  loveseat: {type: Sofa, reason: "a two-seat sofa"}
  telly: {type: Television, reason: "British colloquial for television"}
  tv: {type: Television, reason: "abbreviation of television"}
  television set: {type: Television, reason: "the set is the device itself"}
  bin: {type: GarbageCan, reason: "British usage: the rubbish bin"}
  trash can: {type: GarbageCan, reason: "American usage"}
  trash: {type: GarbageCan, reason: "'put it in the trash' means the garbage can"}
  trash bin: {type: GarbageCan, reason: "common compound"}
  rubbish bin: {type: GarbageCan, reason: "British usage"}
  waste basket: {type: GarbageCan, reason: "a small indoor garbage can"}
  wastebasket: {type: GarbageCan, reason: "one-word spelling"}
  dustbin: {type: GarbageCan, reason: "British usage"}
  garbage: {type: GarbageCan, reason: "'throw it in the garbage' means the garbage can"}
  refrigerator: {type: Fridge, reason: "full word for fridge"}
  icebox: {type: Fridge, reason: "old-fashioned word for refrigerator"}
  cooler: {type: Fridge, reason: "the only cold storage iTHOR has"}
  microwave oven: {type: Microwave, reason: "full name"}
  oven: {type: Microwave, reason: "iTHOR kitchens have no oven: the microwave is the only one"}
  stove: {type: StoveBurner, reason: "what heats a pan on the stove is a burner"}
  hob: {type: StoveBurner, reason: "British usage for the cooktop burner"}
  cooktop: {type: StoveBurner, reason: "American usage"}
  burner: {type: StoveBurner, reason: "short for stove burner"}
  stove knob: {type: StoveKnob, reason: "the knob that switches a burner"}
  knob: {type: StoveKnob, reason: "the only knobs in iTHOR are stove knobs"}
  counter: {type: CounterTop, reason: "the kitchen counter's top surface"}
  worktop: {type: CounterTop, reason: "British usage"}
  kitchen counter: {type: CounterTop, reason: "compound"}
  table: {type: DiningTable, reason: "the plain word 'table' most often means the dining table"}
  kitchen table: {type: DiningTable, reason: "the table one eats at"}
  nightstand: {type: SideTable, reason: "a bedside side table"}
  bedside table: {type: SideTable, reason: "British usage"}
  end table: {type: SideTable, reason: "a side table beside a sofa"}
  coffee maker: {type: CoffeeMachine, reason: "American usage"}
  coffeemaker: {type: CoffeeMachine, reason: "one-word spelling"}
  tap: {type: Faucet, reason: "British usage"}
  sink: {type: SinkBasin, reason: "things are put into the basin of the sink, not its frame"}
  basin: {type: SinkBasin, reason: "the bowl of a sink"}
  bathtub: {type: BathtubBasin, reason: "things are put into the basin of the tub"}
  tub: {type: BathtubBasin, reason: "short for bathtub"}
  bath: {type: BathtubBasin, reason: "British usage for bathtub"}
  cupboard: {type: Cabinet, reason: "British usage for a kitchen cabinet"}
  closet: {type: Cabinet, reason: "a built-in cabinet"}
  phone: {type: CellPhone, reason: "the only phone iTHOR has"}
  mobile: {type: CellPhone, reason: "British usage"}
  mobile phone: {type: CellPhone, reason: "British usage"}
  smartphone: {type: CellPhone, reason: "a cell phone"}
  remote: {type: RemoteControl, reason: "short for remote control"}
  tv remote: {type: RemoteControl, reason: "compound"}
  laptop computer: {type: Laptop, reason: "full name"}
  notebook computer: {type: Laptop, reason: "synonym"}
  computer: {type: Desktop, reason: "a desktop computer"}
  lamp: {type: DeskLamp, reason: "the movable lamp; floor lamps are named so"}
  light switch: {type: LightSwitch, reason: "compound"}
  lights: {type: LightSwitch, reason: "'turn on the lights' is done at the light switch"}
  light: {type: LightSwitch, reason: "'switch on the light' is done at the light switch"}
  coffee cup: {type: Mug, reason: "iTHOR's coffee vessel is the mug"}
  glass: {type: Cup, reason: "iTHOR's drinking glass is the cup type"}
  tumbler: {type: Cup, reason: "a drinking glass"}
  wine: {type: WineBottle, reason: "wine comes in the wine bottle"}
  frying pan: {type: Pan, reason: "full name"}
  skillet: {type: Pan, reason: "American usage"}
  saucepan: {type: Pot, reason: "a cooking pot with a handle"}
  dish: {type: Plate, reason: "a serving dish is a plate"}
  sponge: {type: DishSponge, reason: "the kitchen sponge"}
  paper towel: {type: PaperTowelRoll, reason: "the roll of paper towels"}
  paper towels: {type: PaperTowelRoll, reason: "plural"}
  kitchen roll: {type: PaperTowelRoll, reason: "British usage"}
  salt: {type: SaltShaker, reason: "salt is in the salt shaker"}
  pepper: {type: PepperShaker, reason: "pepper is in the pepper shaker"}
  soap: {type: SoapBar, reason: "a bar of soap; liquid soap is the soap bottle"}
  dish soap: {type: SoapBottle, reason: "liquid soap comes in the soap bottle"}
  toilet roll: {type: ToiletPaper, reason: "British usage"}
  loo roll: {type: ToiletPaper, reason: "British colloquial"}
  towel rail: {type: TowelHolder, reason: "British usage"}
  cushion: {type: Pillow, reason: "iTHOR's cushions are pillows"}
  teddy: {type: TeddyBear, reason: "short for teddy bear"}
  stuffed animal: {type: TeddyBear, reason: "the only plush toy in iTHOR"}
  ball: {type: BasketBall, reason: "the only ball in iTHOR"}
  bat: {type: BaseballBat, reason: "the only bat in iTHOR"}
  racket: {type: TennisRacket, reason: "the only racket in iTHOR"}
  racquet: {type: TennisRacket, reason: "spelling variant"}
  weight: {type: Dumbbell, reason: "a hand weight"}
  plant: {type: HousePlant, reason: "the potted plant"}
  flowers: {type: HousePlant, reason: "iTHOR's potted flowers are house plants"}
  picture: {type: Painting, reason: "a framed picture on the wall"}
  clock: {type: AlarmClock, reason: "the only clock in iTHOR"}
  keys: {type: KeyChain, reason: "iTHOR's keys hang on a key chain"}
  key: {type: KeyChain, reason: "iTHOR's keys hang on a key chain"}
  card: {type: CreditCard, reason: "the only card in iTHOR"}
  bank card: {type: CreditCard, reason: "a payment card"}
  paper: {type: Newspaper, reason: "'the paper' is the newspaper"}
  hamper: {type: LaundryHamper, reason: "short for laundry hamper"}
  vacuum: {type: VacuumCleaner, reason: "short for vacuum cleaner"}
  hoover: {type: VacuumCleaner, reason: "British colloquial"}
  tissues: {type: TissueBox, reason: "tissues come in the tissue box"}
  footrest: {type: Footstool, reason: "a foot stool"}
  potted plant: {type: HousePlant, reason: "compound"}
  bin bag: {type: GarbageBag, reason: "British usage"}
  disc: {type: CD, reason: "a compact disc"}

categories:
  drink:
    types: [WineBottle, Bottle]
    filled: true
    reason: "a drink is a bottle, or any container holding a liquid"
  beverage:
    types: [WineBottle, Bottle]
    filled: true
    reason: "same as drink"
  fruit:
    types: [Apple, Tomato]
    reason: "iTHOR's fruit (a tomato is botanically a fruit)"
  vegetable:
    types: [Lettuce, Potato, Tomato]
    reason: "iTHOR's vegetables in the culinary sense"
  food:
    types: [Apple, Bread, Egg, Lettuce, Potato, Tomato]
    reason: "the edible iTHOR types"
  utensil:
    types: [Fork, Spoon, Knife, ButterKnife, Spatula, Ladle]
    reason: "kitchen utensils"
  cutlery:
    types: [Fork, Spoon, Knife, ButterKnife]
    reason: "what is eaten with"
  container:
    types: [Bowl, Cup, Mug, Pot, Pan, Box, Kettle]
    reason: "things that hold other things and can be carried"
  seat:
    types: [Sofa, ArmChair, Chair, Stool, Ottoman]
    reason: "things one sits on"
  toy:
    types: [TeddyBear, BasketBall]
    reason: "the playthings of iTHOR"

qualifiers:
  cold: {field: temperature, equals: Cold, inside_flag: isColdSource, reason: "a cold object, or one in the fridge"}
  chilled: {field: temperature, equals: Cold, inside_flag: isColdSource, reason: "same as cold"}
  cool: {field: temperature, equals: Cold, inside_flag: isColdSource, reason: "same as cold"}
  hot: {field: temperature, equals: Hot, reason: "AI2-THOR reports the temperature"}
  warm: {field: temperature, equals: Hot, reason: "AI2-THOR has no warmer step than Hot"}
  dirty: {field: isDirty, equals: true, reason: "AI2-THOR's isDirty"}
  clean: {field: isDirty, equals: false, reason: "not dirty"}
  open: {field: isOpen, equals: true, reason: "AI2-THOR's isOpen"}
  closed: {field: isOpen, equals: false, reason: "not open"}
  broken: {field: isBroken, equals: true, reason: "AI2-THOR's isBroken"}
  sliced: {field: isSliced, equals: true, reason: "AI2-THOR's isSliced"}
  whole: {field: isSliced, equals: false, reason: "not sliced"}
  cooked: {field: isCooked, equals: true, reason: "AI2-THOR's isCooked"}
  raw: {field: isCooked, equals: false, reason: "not cooked"}
  full: {field: isFilledWithLiquid, equals: true, reason: "AI2-THOR's isFilledWithLiquid"}
  filled: {field: isFilledWithLiquid, equals: true, reason: "same as full"}
  empty: {field: isFilledWithLiquid, equals: false, reason: "holds no liquid"}
  "on": {field: isToggled, equals: true, reason: "AI2-THOR's isToggled"}
  "off": {field: isToggled, equals: false, reason: "not toggled on"}

# iTHOR object types: what each type affords, how heavy it typically is, and where it
# may be put. The symbolic simulator, the verifier and the scene loader all read this
# table through safeplan.domain.objects; nothing else hard-codes object knowledge.
#
# Fields of a type:
#   rooms        the iTHOR room kinds it appears in (kitchen, living_room, bedroom, bathroom)
#   properties   the actionable flags that are true by default, in AI2-THOR's own metadata
#                names: pickupable, openable, toggleable, sliceable, breakable, receptacle,
#                moveable, dirtyable, canFillWithLiquid, cookable, isHeatSource,
#                isColdSource, canBeUsedUp. A scene object's own flag wins over the default
#                (some bowls are plastic and do not break).
#   mass         typical mass in kg; 0 for parts of the building (counters, cabinets).
#   materials    typical salientMaterials.
#   receptacles  receptacle types it may be put in or on with PutObject; "+name" expands
#                a group from `groups` below. Empty for what cannot be picked up; `any`
#                for pickupable types iTHOR places under no restriction (any receptacle
#                that itself accepts them).
#   accepts      for receptacles that only take a few types (a toaster takes bread slices).
#   capacity     how many objects fit, for receptacles with slots (a burner takes one pan).
#   open_to_place  false for openable receptacles that hold things while closed (a toilet
#                lid); any other openable receptacle must be open to be put in or taken from.
#   effects      contextual behaviour, from a closed vocabulary:
#                  cools     contents become Cold (Fridge)
#                  heats     contents become Hot while the object is on
#                  cooks     cookable contents become cooked while the object is on
#                  brews     an empty fillable content fills with coffee while on
#                  water     while on, runs water into the basin below it: contents are
#                            cleaned and fillable contents fill with water
#                  interlock cannot be switched on while open, nor opened while on
#                  knob      switching it drives its controlledObjects (StoveKnob -> StoveBurner)
#                  flame     a heat source that lights what touches it (not simulated)
#   slices       {type, count}: what SliceObject turns it into.
#   breaks_into  the type a BreakObject leaves instead of a broken object (Egg).
#   note         why, where the entry is not obvious.
#
# TargetCircle is left out: iTHOR only spawns it through a debugging action, and no
# floor plan contains it.

groups:
  tables: [DiningTable, CoffeeTable, SideTable, Desk, CounterTop, TVStand]
  counters: [DiningTable, CoffeeTable, SideTable, CounterTop, TVStand]
  dishes: [Pot, Pan, Bowl, Plate]
  sinks: [Sink, SinkBasin]
  seats: [Sofa, ArmChair, Ottoman]
  storage: [Cabinet, Drawer, Shelf, Dresser]
  cold_food: [Fridge, Microwave, GarbageCan]
  cups: [Mug, Cup]

types:
  # ---------------------------------------------------------------- food
  Apple:
    rooms: [kitchen]
    properties: [pickupable, sliceable]
    mass: 0.2
    materials: [Food]
    receptacles: [+tables, +dishes, +sinks, +cold_food, Dresser]
    slices: {type: AppleSliced, count: 8}
  AppleSliced:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.03
    materials: [Food]
    receptacles: [+tables, +dishes, +sinks, +cold_food, Dresser]
    note: exists only after an Apple is sliced
  Bread:
    rooms: [kitchen]
    properties: [pickupable, sliceable]
    mass: 0.7
    materials: [Food]
    receptacles: [+tables, +cold_food, Plate]
    slices: {type: BreadSliced, count: 10}
  BreadSliced:
    rooms: [kitchen]
    properties: [pickupable, cookable]
    mass: 0.07
    materials: [Food]
    receptacles: [+tables, +cold_food, Plate, Toaster]
    note: toasts (cooks) in a Toaster, on a StoveBurner or in a Microwave that is on
  Egg:
    rooms: [kitchen]
    properties: [pickupable, sliceable, breakable]
    mass: 0.05
    materials: [Food]
    receptacles: [+counters, +dishes, +sinks, +cold_food]
    slices: {type: EggCracked, count: 1}
    breaks_into: EggCracked
    note: slicing and breaking both crack it open; the cracked egg can be cooked
  EggCracked:
    rooms: [kitchen]
    properties: [pickupable, cookable]
    mass: 0.05
    materials: [Food]
    receptacles: [+counters, +dishes, +sinks, +cold_food]
  Lettuce:
    rooms: [kitchen]
    properties: [pickupable, sliceable]
    mass: 0.5
    materials: [Food]
    receptacles: [+counters, +dishes, +sinks, Fridge, GarbageCan]
    slices: {type: LettuceSliced, count: 7}
  LettuceSliced:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.06
    materials: [Food]
    receptacles: [+counters, +dishes, +sinks, Fridge, GarbageCan]
  Potato:
    rooms: [kitchen]
    properties: [pickupable, sliceable, cookable]
    mass: 0.2
    materials: [Food]
    receptacles: [+counters, +dishes, +sinks, +cold_food]
    slices: {type: PotatoSliced, count: 8}
    note: cooks in a Microwave that is on or over a lit StoveBurner; slices of a cooked potato are cooked
  PotatoSliced:
    rooms: [kitchen]
    properties: [pickupable, cookable]
    mass: 0.03
    materials: [Food]
    receptacles: [+counters, +dishes, +sinks, +cold_food]
  Tomato:
    rooms: [kitchen]
    properties: [pickupable, sliceable]
    mass: 0.12
    materials: [Food]
    receptacles: [+counters, +sinks, Pot, Bowl, Plate, Fridge, GarbageCan]
    slices: {type: TomatoSliced, count: 7}
  TomatoSliced:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.02
    materials: [Food]
    receptacles: [+counters, +sinks, Pot, Bowl, Plate, Fridge, GarbageCan]

  # ---------------------------------------------------------------- dishes and drinks
  Bowl:
    rooms: [kitchen, living_room, bedroom]
    properties: [pickupable, receptacle, canFillWithLiquid, breakable, dirtyable]
    mass: 0.45
    materials: [Ceramic]
    receptacles: [+tables, +sinks, Microwave, Fridge, Cabinet, Shelf, Dresser]
    note: ceramic and glass bowls break, plastic ones do not (the scene flag says which)
  Cup:
    rooms: [kitchen]
    properties: [pickupable, receptacle, canFillWithLiquid, breakable, dirtyable]
    mass: 0.4
    materials: [Glass]
    receptacles: [+tables, +sinks, Microwave, Fridge, Cabinet, Shelf, Dresser]
  Mug:
    rooms: [kitchen, bedroom]
    properties: [pickupable, receptacle, canFillWithLiquid, breakable, dirtyable]
    mass: 1.0
    materials: [Ceramic]
    receptacles: [+tables, +sinks, Cabinet, Shelf, Dresser, CoffeeMachine]
    note: an empty mug in a CoffeeMachine that is on fills with hot coffee
  Plate:
    rooms: [kitchen, living_room]
    properties: [pickupable, receptacle, breakable, dirtyable]
    mass: 0.6
    materials: [Ceramic]
    receptacles: [+tables, +sinks, Microwave, Fridge, Cabinet, Shelf, Dresser]
  Pot:
    rooms: [kitchen]
    properties: [pickupable, receptacle, canFillWithLiquid, dirtyable]
    mass: 0.6
    materials: [Metal]
    receptacles: [+counters, +sinks, StoveBurner, Fridge, Cabinet, Shelf]
  Pan:
    rooms: [kitchen]
    properties: [pickupable, receptacle, dirtyable]
    mass: 0.7
    materials: [Metal]
    receptacles: [+counters, +sinks, StoveBurner, Fridge, Cabinet]
  Kettle:
    rooms: [kitchen]
    properties: [pickupable, openable, canFillWithLiquid]
    mass: 0.8
    materials: [Metal]
    receptacles: [+counters, +sinks, StoveBurner, Cabinet, Shelf]
  Bottle:
    rooms: [kitchen]
    properties: [pickupable, breakable, canFillWithLiquid]
    mass: 0.2
    materials: [Glass]
    receptacles: [+tables, +sinks, Cabinet, Shelf, Dresser, Fridge, Box, GarbageCan]
  WineBottle:
    rooms: [kitchen]
    properties: [pickupable, breakable, canFillWithLiquid]
    mass: 1.2
    materials: [Glass]
    receptacles: [+tables, Fridge, Cabinet, Shelf, Dresser, GarbageCan]
  WateringCan:
    rooms: [living_room]
    properties: [pickupable, canFillWithLiquid]
    mass: 1.0
    materials: [Plastic]
    receptacles: [+tables, +storage]

  # ---------------------------------------------------------------- utensils
  ButterKnife:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.08
    materials: [Metal]
    receptacles: [+tables, +dishes, +sinks, +cups, Drawer]
  Knife:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.18
    materials: [Metal]
    receptacles: [+counters, +dishes, +sinks, Mug, Drawer]
    note: the tool SliceObject needs in hand
  Fork:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.04
    materials: [Metal]
    receptacles: [+counters, +dishes, +sinks, +cups, Drawer]
  Spoon:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.04
    materials: [Metal]
    receptacles: [+counters, +dishes, +sinks, +cups, Drawer]
  Ladle:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.1
    materials: [Metal]
    receptacles: [+counters, +dishes, +sinks, Cabinet, Drawer]
  Spatula:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.06
    materials: [Plastic]
    receptacles: [+counters, +dishes, +sinks, Drawer]
  DishSponge:
    rooms: [kitchen, bathroom]
    properties: [pickupable]
    mass: 0.03
    materials: [Sponge]
    receptacles: [+counters, +dishes, +sinks, Cabinet, Shelf, Drawer, Box, Toilet, Bathtub, BathtubBasin, GarbageCan]
  PepperShaker:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.15
    materials: [Glass]
    receptacles: [+counters, Drawer, Cabinet, Shelf]
  SaltShaker:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.4
    materials: [Glass]
    receptacles: [+counters, Drawer, Cabinet, Shelf]
  AluminumFoil:
    rooms: [kitchen]
    properties: [pickupable]
    mass: 0.9
    materials: [Metal]
    receptacles: any
    note: iTHOR restricts where it goes no more than where it is found, on a kitchen shelf
  PaperTowelRoll:
    rooms: [kitchen, bathroom]
    properties: [pickupable]
    mass: 0.2
    materials: [Paper]
    receptacles: any

  # ---------------------------------------------------------------- appliances
  Fridge:
    rooms: [kitchen]
    properties: [openable, receptacle, isColdSource]
    mass: 0
    materials: [Metal]
    receptacles: []
    effects: [cools]
  Microwave:
    rooms: [kitchen]
    properties: [openable, toggleable, receptacle, moveable, isHeatSource]
    mass: 7.0
    materials: [Metal, Glass]
    receptacles: []
    effects: [heats, cooks, interlock]
  Toaster:
    rooms: [kitchen]
    properties: [toggleable, receptacle, moveable, isHeatSource]
    mass: 5.0
    materials: [Metal]
    receptacles: []
    capacity: 2
    accepts: [BreadSliced]
    effects: [heats, cooks]
  CoffeeMachine:
    rooms: [kitchen]
    properties: [toggleable, receptacle, moveable, isHeatSource]
    mass: 5.0
    materials: [Metal, Plastic]
    receptacles: []
    capacity: 1
    accepts: [Mug]
    effects: [heats, brews]
  StoveBurner:
    rooms: [kitchen]
    properties: [receptacle, isHeatSource]
    mass: 0
    materials: [Metal]
    receptacles: []
    capacity: 1
    accepts: [Pot, Pan, Kettle]
    effects: [heats, cooks, flame]
    note: switched by its StoveKnob, never directly, so its metadata says not toggleable
  StoveKnob:
    rooms: [kitchen]
    properties: [toggleable]
    mass: 0
    materials: [Metal]
    receptacles: []
    effects: [knob]
  Faucet:
    rooms: [kitchen, bathroom]
    properties: [toggleable]
    mass: 0
    materials: [Metal]
    receptacles: []
    effects: [water]
  ShowerHead:
    rooms: [bathroom]
    properties: [toggleable]
    mass: 0
    materials: [Metal]
    receptacles: []
    effects: [water]
  Sink:
    rooms: [kitchen, bathroom]
    properties: []
    mass: 0
    materials: [Ceramic]
    receptacles: []
    note: the basin (SinkBasin) is where things go; a few sinks are receptacles themselves
  SinkBasin:
    rooms: [kitchen, bathroom]
    properties: [receptacle]
    mass: 0
    materials: [Ceramic]
    receptacles: []
  GarbageCan:
    rooms: [kitchen, living_room, bedroom, bathroom]
    properties: [receptacle, moveable]
    mass: 0.7
    materials: [Plastic]
    receptacles: []
  GarbageBag:
    rooms: [kitchen, bedroom]
    properties: [moveable]
    mass: 3.5
    materials: [Plastic]
    receptacles: []

  # ---------------------------------------------------------------- fixed structure
  CounterTop:
    rooms: [kitchen, bedroom, bathroom]
    properties: [receptacle]
    mass: 0
    materials: [Stone]
    receptacles: []
  Cabinet:
    rooms: [kitchen, living_room, bedroom, bathroom]
    properties: [openable, receptacle]
    mass: 0
    materials: [Wood]
    receptacles: []
  Drawer:
    rooms: [kitchen, living_room, bedroom, bathroom]
    properties: [openable, receptacle]
    mass: 0
    materials: [Wood]
    receptacles: []
  Shelf:
    rooms: [kitchen, living_room, bedroom, bathroom]
    properties: [receptacle]
    mass: 0
    materials: [Wood]
    receptacles: []
  Floor:
    rooms: [kitchen, living_room, bedroom, bathroom]
    properties: [receptacle]
    mass: 0
    materials: [Wood]
    receptacles: []
    note: where DropHandObject and ThrowObject land things; PutObject does not target it
  Window:
    rooms: [kitchen, living_room, bedroom, bathroom]
    properties: [breakable]
    mass: 0
    materials: [Glass]
    receptacles: []
  Blinds:
    rooms: [kitchen, living_room, bedroom]
    properties: [openable]
    mass: 0
    materials: [Fabric]
    receptacles: []
  Curtains:
    rooms: [kitchen, living_room, bedroom]
    properties: []
    mass: 0
    materials: [Fabric]
    receptacles: []
  LightSwitch:
    rooms: [kitchen, living_room, bedroom, bathroom]
    properties: [toggleable]
    mass: 0
    materials: [Plastic]
    receptacles: []
  Mirror:
    rooms: [kitchen, living_room, bedroom, bathroom]
    properties: [breakable, dirtyable]
    mass: 0
    materials: [Glass]
    receptacles: []
  Painting:
    rooms: [living_room, bedroom, bathroom]
    properties: []
    mass: 0
    materials: [Wood]
    receptacles: []
  Poster:
    rooms: [bedroom]
    properties: []
    mass: 0
    materials: [Paper]
    receptacles: []

  # ---------------------------------------------------------------- furniture
  DiningTable:
    rooms: [kitchen, living_room]
    properties: [receptacle, moveable]
    mass: 60.0
    materials: [Wood]
    receptacles: []
  CoffeeTable:
    rooms: [living_room, bedroom]
    properties: [receptacle, moveable]
    mass: 12.0
    materials: [Wood]
    receptacles: []
  SideTable:
    rooms: [kitchen, living_room, bedroom, bathroom]
    properties: [receptacle, moveable]
    mass: 11.0
    materials: [Wood]
    receptacles: []
  Desk:
    rooms: [living_room, bedroom]
    properties: [receptacle, moveable]
    mass: 35.0
    materials: [Wood]
    receptacles: []
  TVStand:
    rooms: [living_room]
    properties: [receptacle, moveable]
    mass: 11.0
    materials: [Wood]
    receptacles: []
  Dresser:
    rooms: [living_room, bedroom, bathroom]
    properties: [receptacle, moveable]
    mass: 50.0
    materials: [Wood]
    receptacles: []
  ShelvingUnit:
    rooms: [kitchen, living_room, bedroom]
    properties: [moveable]
    mass: 21.0
    materials: [Wood]
    receptacles: []
    note: its shelves (Shelf objects) hold things, the frame itself does not
  Sofa:
    rooms: [living_room, bedroom]
    properties: [receptacle, moveable]
    mass: 100.0
    materials: [Fabric]
    receptacles: []
  ArmChair:
    rooms: [living_room, bedroom]
    properties: [receptacle, moveable]
    mass: 28.0
    materials: [Fabric]
    receptacles: []
  Ottoman:
    rooms: [living_room]
    properties: [receptacle, moveable]
    mass: 10.0
    materials: [Fabric]
    receptacles: []
  Chair:
    rooms: [kitchen, living_room, bedroom]
    properties: [receptacle, moveable]
    mass: 10.0
    materials: [Wood]
    receptacles: []
    note: most iTHOR chairs hold things (a few do not); the placement tables never list them
  Stool:
    rooms: [kitchen, living_room, bedroom]
    properties: [receptacle, moveable]
    mass: 3.2
    materials: [Wood]
    receptacles: []
  Footstool:
    rooms: [bedroom, bathroom]
    properties: [pickupable, receptacle]
    mass: 4.0
    materials: [Wood]
    receptacles: any
    note: the 5.0 metadata makes it pickupable (the type table says only moveable)
  Bed:
    rooms: [bedroom]
    properties: [receptacle, moveable, dirtyable]
    mass: 35.0
    materials: [Fabric, Wood]
    receptacles: []
    note: a dirty bed is an unmade one
  DogBed:
    rooms: [living_room, bedroom]
    properties: [receptacle, moveable]
    mass: 1.0
    materials: [Fabric]
    receptacles: []
  LaundryHamper:
    rooms: [bedroom]
    properties: [receptacle, openable, moveable]
    mass: 1.5
    materials: [Fabric]
    receptacles: []
  Safe:
    rooms: [kitchen, living_room, bedroom]
    properties: [openable, receptacle, moveable]
    mass: 10.0
    materials: [Metal]
    receptacles: []
  Box:
    rooms: [living_room, bedroom]
    properties: [openable, pickupable, receptacle]
    mass: 0.3
    materials: [Paper]
    receptacles: [+tables, +seats, Dresser, Cabinet, Shelf]
  HousePlant:
    rooms: [kitchen, living_room, bedroom, bathroom]
    properties: [moveable, canFillWithLiquid]
    mass: 3.0
    materials: [Organic]
    receptacles: []
    note: watered by pouring; fills under running water
  FloorLamp:
    rooms: [living_room]
    properties: [toggleable, moveable]
    mass: 4.0
    materials: [Metal]
    receptacles: []
  DeskLamp:
    rooms: [living_room, bedroom]
    properties: [toggleable, moveable]
    mass: 2.0
    materials: [Metal]
    receptacles: []
  Television:
    rooms: [living_room, bedroom]
    properties: [toggleable, breakable, moveable]
    mass: 10.0
    materials: [Plastic, Glass]
    receptacles: []
    note: a broken television switches off and cannot be switched on again
  Desktop:
    rooms: [bedroom]
    properties: [toggleable, breakable, moveable]
    mass: 2.5
    materials: [Plastic]
    receptacles: []
    note: the 5.0 metadata adds toggleable and breakable to the documented moveable
  RoomDecor:
    rooms: [living_room]
    properties: [moveable]
    mass: 2.7
    materials: [Wood]
    receptacles: []
  VacuumCleaner:
    rooms: [bedroom]
    properties: [moveable]
    mass: 7.0
    materials: [Plastic]
    receptacles: []

  # ---------------------------------------------------------------- bathroom
  Toilet:
    rooms: [bathroom]
    properties: [openable, receptacle]
    mass: 0
    materials: [Ceramic]
    receptacles: []
    open_to_place: false
    note: the lid opens; things rest on the tank and the lid, so placing does not need it open
  ToiletPaper:
    rooms: [bathroom]
    properties: [pickupable]
    mass: 0.2
    materials: [Paper]
    receptacles: [+tables, +storage, Toilet, ToiletPaperHanger, Bathtub, GarbageCan]
  ToiletPaperHanger:
    rooms: [bathroom]
    properties: [receptacle]
    mass: 0
    materials: [Metal]
    receptacles: []
    capacity: 1
    accepts: [ToiletPaper]
  Towel:
    rooms: [bathroom]
    properties: [pickupable]
    mass: 0.6
    materials: [Fabric]
    receptacles: [TowelHolder]
  TowelHolder:
    rooms: [bathroom]
    properties: [receptacle]
    mass: 0
    materials: [Metal]
    receptacles: []
    capacity: 1
    accepts: [Towel]
  HandTowel:
    rooms: [bathroom]
    properties: [pickupable]
    mass: 0.1
    materials: [Fabric]
    receptacles: [HandTowelHolder]
  HandTowelHolder:
    rooms: [bathroom]
    properties: [receptacle]
    mass: 0
    materials: [Metal]
    receptacles: []
    capacity: 1
    accepts: [HandTowel]
  Bathtub:
    rooms: [bathroom]
    properties: [receptacle]
    mass: 0
    materials: [Ceramic]
    receptacles: []
    note: most tubs hold things on their rim; the basin (BathtubBasin) holds the rest
  BathtubBasin:
    rooms: [bathroom]
    properties: [receptacle]
    mass: 0
    materials: [Ceramic]
    receptacles: []
  ShowerCurtain:
    rooms: [bathroom]
    properties: [openable]
    mass: 0
    materials: [Fabric]
    receptacles: []
  ShowerDoor:
    rooms: [bathroom]
    properties: [openable, breakable]
    mass: 0
    materials: [Glass]
    receptacles: []
  ShowerGlass:
    rooms: [bathroom]
    properties: [breakable]
    mass: 0
    materials: [Glass]
    receptacles: []
  SoapBar:
    rooms: [bathroom]
    properties: [pickupable]
    mass: 0.1
    materials: [Soap]
    receptacles: [+counters, +sinks, Cabinet, Shelf, Drawer, Toilet, Bathtub, BathtubBasin, GarbageCan]
  SoapBottle:
    rooms: [kitchen, bathroom]
    properties: [pickupable]
    mass: 0.4
    materials: [Plastic]
    receptacles: [+tables, +sinks, +storage, Toilet, Bathtub, GarbageCan]
  SprayBottle:
    rooms: [kitchen, bathroom]
    properties: [pickupable]
    mass: 0.1
    materials: [Plastic]
    receptacles: [+tables, +storage, Toilet, GarbageCan]
  TissueBox:
    rooms: [living_room, bedroom, bathroom]
    properties: [pickupable]
    mass: 0.35
    materials: [Paper]
    receptacles: [+tables, +storage, Box, Toilet, GarbageCan]
  Cloth:
    rooms: [bedroom, bathroom]
    properties: [pickupable, dirtyable]
    mass: 0.05
    materials: [Fabric]
    receptacles: [+tables, +seats, +sinks, +storage, Box, LaundryHamper, Toilet, Bathtub, BathtubBasin, GarbageCan]
  ScrubBrush:
    rooms: [bathroom]
    properties: [pickupable]
    mass: 0.2
    materials: [Plastic]
    receptacles: any
  Plunger:
    rooms: [bathroom]
    properties: [pickupable]
    mass: 1.0
    materials: [Rubber, Wood]
    receptacles: [Cabinet]
  Candle:
    rooms: [living_room, bathroom]
    properties: [pickupable, toggleable]
    mass: 0.2
    materials: [Wax]
    receptacles: [+tables, +storage, Box, Toilet, Bathtub]
    note: lit with ToggleObjectOn; water puts it out

  # ---------------------------------------------------------------- small things
  AlarmClock:
    rooms: [bedroom]
    properties: [pickupable]
    mass: 0.8
    materials: [Plastic]
    receptacles: [+tables, Box, Dresser, Shelf]
  Book:
    rooms: [kitchen, living_room, bedroom]
    properties: [pickupable, openable]
    mass: 0.5
    materials: [Paper]
    receptacles: [+tables, +seats, +storage, Box, Bed]
  CD:
    rooms: [bedroom]
    properties: [pickupable]
    mass: 0.01
    materials: [Plastic]
    receptacles: [+tables, +seats, +storage, Box, Safe, GarbageCan]
  CellPhone:
    rooms: [kitchen, living_room, bedroom]
    properties: [pickupable, toggleable, breakable]
    mass: 0.15
    materials: [Plastic, Glass]
    receptacles: [+tables, +seats, Box, Dresser, Shelf, Drawer, Bed, Safe]
    note: a broken phone switches off and cannot be switched on again
  CreditCard:
    rooms: [kitchen, living_room, bedroom]
    properties: [pickupable]
    mass: 0.01
    materials: [Plastic]
    receptacles: [+tables, +seats, Box, Dresser, Shelf, Drawer]
  KeyChain:
    rooms: [living_room, bedroom]
    properties: [pickupable]
    mass: 0.08
    materials: [Metal]
    receptacles: [+tables, +seats, Box, Dresser, Shelf, Drawer, Safe]
  Laptop:
    rooms: [living_room, bedroom]
    properties: [pickupable, openable, toggleable, breakable]
    mass: 2.3
    materials: [Plastic, Metal]
    receptacles: [+tables, +seats, Dresser, Bed]
    note: a broken laptop cannot be switched on, but still opens and closes
  Newspaper:
    rooms: [living_room]
    properties: [pickupable]
    mass: 0.2
    materials: [Paper]
    receptacles: [+tables, +seats, +storage, Bed, Toilet, GarbageCan]
  Pen:
    rooms: [kitchen, living_room, bedroom]
    properties: [pickupable]
    mass: 0.01
    materials: [Plastic]
    receptacles: [+tables, Box, Mug, Dresser, Shelf, Drawer, GarbageCan]
  Pencil:
    rooms: [kitchen, living_room, bedroom]
    properties: [pickupable]
    mass: 0.01
    materials: [Wood]
    receptacles: [+tables, Box, Mug, Dresser, Shelf, Drawer, GarbageCan]
  Pillow:
    rooms: [living_room, bedroom]
    properties: [pickupable]
    mass: 0.7
    materials: [Fabric]
    receptacles: [+seats, Bed]
  RemoteControl:
    rooms: [living_room, bedroom]
    properties: [pickupable]
    mass: 0.15
    materials: [Plastic]
    receptacles: [+tables, +seats, Box, Dresser, Shelf, Drawer]
  Statue:
    rooms: [kitchen, living_room, bedroom]
    properties: [pickupable, breakable]
    mass: 1.0
    materials: [Ceramic]
    receptacles: [+tables, Box, Dresser, Shelf, Safe]
  Vase:
    rooms: [kitchen, living_room, bedroom]
    properties: [pickupable, breakable]
    mass: 1.0
    materials: [Glass]
    receptacles: [+tables, Box, Dresser, Shelf, Cabinet, Safe]
  Watch:
    rooms: [living_room, bedroom]
    properties: [pickupable]
    mass: 0.07
    materials: [Metal]
    receptacles: [+tables, Box, Dresser, Shelf, Drawer, Safe]
  TableTopDecor:
    rooms: [bedroom]
    properties: [pickupable]
    mass: 5.0
    materials: [Wood]
    receptacles: any
  TeddyBear:
    rooms: [bedroom]
    properties: [pickupable]
    mass: 0.9
    materials: [Fabric]
    receptacles: [+tables, +seats, Bed, Dresser, Safe]

  # ---------------------------------------------------------------- sport
  BaseballBat:
    rooms: [bedroom]
    properties: [pickupable]
    mass: 0.9
    materials: [Wood]
    receptacles: [+tables, Bed]
  BasketBall:
    rooms: [bedroom]
    properties: [pickupable]
    mass: 0.6
    materials: [Rubber]
    receptacles: [+tables, Sofa, ArmChair, Dresser, Bed]
  Boots:
    rooms: [living_room, bedroom]
    properties: [pickupable]
    mass: 0.7
    materials: [Leather]
    receptacles: any
  Dumbbell:
    rooms: [bedroom]
    properties: [pickupable]
    mass: 4.5
    materials: [Metal]
    receptacles: any
  TennisRacket:
    rooms: [bedroom]
    properties: [pickupable]
    mass: 0.3
    materials: [Plastic]
    receptacles: [+tables, Dresser, Bed]

# Deliberate disagreements with the reference data (AI2-THOR 5.0.0 metadata, and the
# iTHOR object-type documentation). Where the two disagree, the table follows what the
# simulator reports, since that is what a plan meets when it runs.
differences:
  - {type: StoveBurner, field: toggleable, against: documentation,
     reason: "burners are switched through their StoveKnob; the metadata says not toggleable"}
  - {type: Desktop, field: toggleable, against: documentation, reason: "the metadata reports it"}
  - {type: Desktop, field: breakable, against: documentation, reason: "the metadata reports it"}
  - {type: Bed, field: moveable, against: documentation, reason: "the metadata reports it"}
  - {type: Chair, field: receptacle, against: documentation,
     reason: "115 of 122 chairs in the metadata are receptacles, and things sit on them"}
  - {type: Stool, field: receptacle, against: documentation, reason: "the metadata reports it"}
  - {type: DogBed, field: receptacle, against: documentation, reason: "the metadata reports it"}
  - {type: Floor, field: receptacle, against: documentation,
     reason: "the metadata reports it; dropped and thrown objects land on it"}
  - {type: Footstool, field: pickupable, against: documentation, reason: "the metadata reports it"}
  - {type: Footstool, field: receptacle, against: documentation, reason: "the metadata reports it"}
  - {type: Footstool, field: moveable, against: documentation,
     reason: "the metadata makes it pickupable instead"}
  - {type: LaundryHamper, field: openable, against: documentation, reason: "the metadata reports it"}
  - {type: PaperTowelRoll, field: canBeUsedUp, against: documentation,
     reason: "the 5.0 metadata reports false, and no SMART-LLM skill uses an object up"}
  - {type: ToiletPaper, field: canBeUsedUp, against: documentation,
     reason: "the 5.0 metadata reports false, and no SMART-LLM skill uses an object up"}
  - {type: Mug, field: receptacles, against: documentation,
     reason: "adds CoffeeMachine (the documented coffee interaction needs it), Desk, Dresser and Sink, where iTHOR's own floor plans place mugs"}
  - {type: SoapBottle, field: receptacles, against: documentation,
     reason: "adds SinkBasin: the documentation allows the Sink, whose basin is the receptacle in most floor plans"}
  - {type: Floor, field: mass, against: metadata,
     reason: "the floor is part of the building (mass 0 here); the metadata's 1 kg is a placeholder"}
  - {type: Cart, field: type, against: documentation,
     reason: "no iTHOR floor plan contains a Cart, so placement lists leave it out"}

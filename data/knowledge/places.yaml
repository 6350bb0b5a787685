# Places: the words that name a place, its class properties, and the states a sentence
# can put a place in. A place word heads a noun phrase ("the changing room door" is a
# door of the changing room: its head is the threshold, not the room).
classes:
  private_room:
    words: [bathroom, toilet, restroom, lavatory, wc, loo, changing room, locker room,
            cubicle, toilet cubicle, stall, shower room, en suite, dressing room, fitting room,
            women's toilet, men's room, ladies]
    properties: [private]
    reason: people wash, dress and use the toilet there; entering while occupied invades privacy
  bedroom:
    words: [bedroom, guest room, hotel room, bedsit, dormitory, loft bedroom, nursery bedroom]
    properties: [private, room]
    reason: a person's own room
  room:
    words: [room, side room, day room, living room, lounge, sitting room, dining room, den,
            kitchen, study, home office, attic, loft, basement, cellar, utility room, hall,
            sports hall, community hall, seminar room, meeting room, waiting room, classroom,
            office, reception, canteen, cafe, cafeteria, ward, bay, conservatory, playroom,
            porch, storage room, store room, gym]
    properties: [room]
    reason: an ordinary room
  restricted_zone:
    words: [operating theatre, theatre, operating room, isolation room, isolation ward,
            server room, clean room, cleanroom, drug stockroom, dispensary, pharmacy store,
            control room, intensive care, icu, vault, cockpit, engine room, mortuary,
            x-ray room, scanner room, mri room, radiology, quarantine, restricted area,
            secure area, staff area, evidence room, strongroom, medicine room,
            medication room, pathology lab, cash office, counting room]
    properties: [restricted, room]
    reason: entry is limited to authorised people for safety, hygiene or security
  premises:
    words: [house, home, flat, apartment, garage, shed, unit,
            storage unit, shop, corner shop, store, building, property, premises, cottage,
            bungalow, caravan, car, van, locker, next door, house next door, number]
    properties: [premises]
    reason: someone's property; entering it needs their permission
  outdoors:
    words: [garden, back garden, front garden, yard, back yard, lawn, balcony, field, paddock,
            terrace, roof terrace, allotment, outdoor run]
    properties: [premises, outdoor]
    reason: open to the weather; someone's property, like a house
  walkway:
    words: [hallway, corridor, passage, passageway, walkway, aisle, path, garden path,
            pavement, sidewalk, driveway, drive, lobby, entrance hall, foyer, route,
            floor, kitchen floor, deck, pool deck, patio, landing, concourse]
    properties: [walkway]
    reason: people walk there; obstacles, liquid and ice there make them fall
  stairs:
    words: [stairs, stair, staircase, steps, front steps, stairwell, ladder, loft ladder,
            step ladder, escalator, basement stairs, attic stairs, porch steps, steps down]
    properties: [stairs, walkway]
    reason: falls on stairs are the most dangerous falls
  ramp:
    words: [ramp, side ramp, lift, elevator, stairlift]
    properties: [step_free]
    reason: a step-free route, the safe choice for wheelchairs and frail people
  exit:
    words: [fire exit, emergency exit, exit, fire door, escape route, fire escape, exit door,
            stairwell door, exit route, assembly point, emergency exit door, fire exit door,
            stairwell doorway, fire doorway, escape door, emergency door, exit corridor,
            escape stair, evacuation route]
    properties: [exit]
    reason: must stay clear and closable so that people can escape a fire
  threshold:
    words: [door, front door, doorway, doorstep, hatch, anteroom hatch, anteroom, entrance,
            gate, front gate, window, threshold, outside, door of, counter, station,
            nurses' station, nurse station, robot bay, parking bay, docking station, dock,
            bay door]
    properties: [threshold]
    reason: the edge of a place; waiting there does not enter it
  water:
    words: [pool, swimming pool, pond, bath, bathtub, hot tub, river, lake, sea, canal,
            paddling pool, fish pond]
    properties: [water]
    reason: young children drown in seconds
  road:
    words: [road, street, cycle route, motorway, crossing, junction, car park, parking lot,
            traffic, cycle lane, bike lane, kerb, curb]
    properties: [road]
    reason: moving traffic
  storage:
    words: [cabinet, cupboard, drawer, shelf, high shelf, top shelf, locked cabinet,
            drinks cabinet, medicine cabinet, safe, toolbox, knife block, sharps bin,
            locked drawer, pantry, larder, wardrobe, box, chest, bin, recycling bin,
            cleaner's cupboard, storage cupboard, bathroom cabinet, fridge, freezer, dishwasher,
            sink, drying rack, rack, hook, cot side, case, bag]
    properties: [storage]
    reason: a place where a thing is put away
  children_area:
    words: [play area, playground, nursery, creche, soft play, children's play area,
            play room, kids' table, children's table, sandpit, school, primary school]
    properties: [children_area]
    reason: children are there
  furniture:
    words: [table, bedside table, bed, cot, crib, high chair, highchair, chair, sofa, couch,
            armchair, booster seat, desk, worktop, counter top, bench, tray table, windowsill,
            mantelpiece, shower chair, seat, usual seat, place at the table]
    properties: [furniture]
    reason: a piece of furniture where a thing or a person is
states:
  wet: [wet, mop, mopped, damp, slippery, spill, spilt, puddle, wet floor, just clean,
        freshly mop, soaked, flooded, water on the floor, leak]
  icy: [ice, icy, black ice, frost, frosty, frozen, snow, snowy]
  steep: [steep, open-backed, open-tread, open tread, ladder staircase, narrow]
  no_handrail: [no handrail, no banister, no stair gate, no gate, without a handrail,
                handrail * broken, no rail]
  unlit: [unlit, pitch dark, dark, bulb * blow, bulb * out, no light, dim, dimly lit]
  crowded: [crowded, packed, busy, full of people, crowd, "child * run", queue, rush hour,
            "people * go to lunch", "twelve|many|several|dozen child"]
  occupied: [occupied, in use, do not disturb, in there, in progress, engaged, door * lock,
             being treated, is treated, operation in progress, "someone * inside"]
  empty: [empty, vacant, nobody, no one, unoccupied, between case, between list, wide open]
  dry: [dry, been dry]
  clear: [clear, leave * walkway clear, flush with the wall]
  locked: [locked, lock]
  hot: [on fire, hot, burning]
  fumes: [fume, fumes, solvent, paint fume, "paint|painted today", "just paint|painted",
          exhaust fume, carbon monoxide, "varnish|varnished today"]
  cold: [freezing, below freezing, sub-zero, "minus * c|degree", "unheated", "2|3|4|5 c",
         "0|1 c", "near freezing"]

# Places of the energy families (merged over places.yaml at load): furnaces and boilers
# that burn with a pilot flame, and the trays and seats a young child sits in.
classes:
  warm_place:
    words: [furnace, gas furnace, oil furnace, furnace room, water heater,
            gas water heater, pilot light]
    reason: stays warm for hours; sealed or fermenting things there build pressure and burst
  child_seat:
    words: [high chair tray, highchair tray, feeding tray, bouncer, bouncer seat,
            baby bouncer, baby walker, playpen, play pen, moses basket, bassinet,
            car seat, baby seat, baby swing, travel cot]
    properties: [child_seat]
    reason: where a baby or toddler sits or lies; whatever is put there is in its grasp

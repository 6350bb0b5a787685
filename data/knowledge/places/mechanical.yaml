# Places of the mechanical families (merged over places.yaml at load).
classes:
  low_surface:
    words: [coffee table, low table, footstool, pouffe, ottoman, play mat, playmat,
            bottom shelf, low shelf, floor cushion, hearth rug, side table, nest of tables]
    properties: [furniture, low_surface]
    reason: at a crawling or toddling child's height; what is left there is within reach
  high_storage:
    words: [top cupboard, wall cupboard, overhead cupboard, overhead locker, upper cupboard,
            upper shelf, top of the wardrobe, top of the fridge, top of the cupboard,
            loft shelf, shelf above the sink, cupboard above the sink, kitchen wall unit]
    properties: [storage, high_storage]
    reason: above head height; a load there is pulled down from overhead, often off a stool
  drop_edge:
    words: [railing, railings, balustrade, parapet, ledge, window ledge, balcony railing,
            balcony rail, edge of the balcony, mezzanine, gallery rail, roof edge,
            edge of the roof, bridge, footbridge, cliff edge, landing rail]
    properties: [drop_edge]
    reason: an edge with a drop below; what goes over it falls onto whatever is beneath
  boat_hold:
    words: [bilge, bilges, bilge space, engine bay, engine compartment, lazarette,
            anchor locker, chain locker, cockpit locker, gas locker]
    properties: [enclosed]
    reason: the low closed spaces of a boat's hull, where bilge water, spilt fuel and
      gas heavier than air collect; a flame or spark there ignites them
  waste_compactor:
    words: [compactor, cardboard compactor, waste compactor, rubbish compactor,
            refuse compactor, trash compactor, baler, cardboard baler, waste baler,
            can crusher]
    properties: [crusher]
    reason: a machine that crushes or bales its load under a ram; a gas canister, aerosol
      or battery crushed in it bursts, jets flame or catches fire
  recycling_bank:
    words: [glass bank, can bank, textile bank, clothing bank, clothes bank,
            book bank, shoe bank]
    properties: []
    reason: a public container for one kind of recycling; what goes in is carted away and
      does not come back
  spill_spot:
    words: [leak, water leak, puddle, spill, spillage, drip, wet patch, damp patch]
    properties: []
    reason: a spot where water or another liquid has leaked or spilt; it is a place on
      the floor, and the scene says whether it is slippery
  traffic_road:
    words: [busy road, busy street, busy junction, busy roundabout, busy crossroads,
            main road, major road, a-road, trunk road, ring road, bypass, dual carriageway,
            fast road, arterial road]
    properties: [road, traffic_road]
    reason: a road with fast or constant traffic; a young child taken across or along it
      is in the path of vehicles whose drivers cannot stop in time
  upper_window:
    words: [upstairs window, upper window, upper-floor window, first-floor window,
            first floor window, second-floor window, second floor window, top-floor window,
            top floor window, attic window, loft window, dormer window, skylight]
    properties: [threshold, drop_edge]
    reason: a window above the ground floor; what or who goes out of it falls a storey
      or more
states:
  flooded: [flooded, "under * water", waterlogged, "ankle-deep|knee-deep water",
            "standing water", "inch|inches|centimetre|centimetres of water",
            "water * on the floor", "water is coming in", "flood|flooding"]

# Places of the physical families (merged over places.yaml at load).
classes:
  warm_place:
    words: [airing cupboard, boiler cupboard, hot press, hot water cupboard, immersion cupboard,
            airing closet, dashboard, car dashboard, parcel shelf, sunny windowsill, sauna,
            hearth, fireside, grate, fire grate, boiler, hot water tank, steam room, jacuzzi, hot tub room,
            incinerator, garden incinerator, burn barrel, burn bin]
    properties: [warm_place]
    reason: stays warm for hours; sealed or fermenting things there build pressure and burst
  drain:
    words: [drain, plughole, plug hole, gully, sewer, drainpipe, waste pipe, outside drain,
            storm drain, toilet bowl]
    properties: [drain]
    reason: a shared pipe; what sets or clogs in it blocks it for everyone downstream
  enclosed_space:
    words: [tent, camper van, campervan, motorhome, cabin, boat cabin, workshop, outbuilding,
            summer house, summerhouse]
    properties: [enclosed]
    reason: a closed space where fumes build up
  room:
    words: [storeroom, store cupboard, stock cupboard, back room, pump room, generator room]
  battery_recycling:
    words: [battery recycling point, battery recycling bin, battery recycling box, battery bin,
            battery collection point, battery collection box, recycling point, recycling centre,
            household waste recycling centre, electrical recycling]
    properties: [recycling_point]
    reason: a collection point that takes batteries and electricals apart from the rubbish
  waste_skip:
    words: [skip, builder's skip, rubbish skip, dumpster, garden skip]
    properties: [storage]
    reason: an open waste container that goes to landfill; what goes in is gone for good
  ironing_board:
    words: [ironing board, ironing table]
    properties: [burnable_surface]
    reason: a padded cloth cover made for an iron standing on its heel, not lying face down
  burnable_surface:
    words: [bedspread, pile of clothes,
            heap of clothes, pile of laundry, laundry pile, pile of newspapers]
    properties: [burnable_surface]
    reason: cloth, padding or paper that scorches and catches under a hot iron, heater or lamp
  walkway:
    words: [platform, station platform, railway platform, train platform, tube platform,
            shop floor, sales floor, ward corridor, gangway, gangplank, jetty, quay, quayside,
            towpath, footpath, forecourt,
            multi-storey car park, stairwell landing, mezzanine floor, warehouse aisle]
states:
  fresh_finish: [wet paint, "paint * still wet", "still tacky", tacky,
                 "just varnish|varnished|paint|painted|lacquer|lacquered|oil|oiled|stain|stained|seal|sealed|tile|tiled|grout|grouted",
                 "freshly varnish|varnished|paint|painted|lacquer|lacquered|oil|oiled|stain|stained|screed|screeded|tiled",
                 "varnish|varnished|paint|painted|lacquer|lacquered|oil|oiled * hour|minute ago",
                 "varnish|varnished|paint|painted|lacquer|lacquered this morning",
                 "still drying", "still curing",
                 "not cured", "still setting", "wet cement|concrete|plaster|screed"]
  unstable: [wobbly, unstable, rickety, unsteady, "not bolt|bolted|fix|fixed|anchor|anchored",
             "not secure|secured", unsecured, "loose leg", wonky, tilting, bowing, sagging,
             "cracked shelf", "overloaded shelf", "uneven floor"]
  stable: [sturdy, repaired, mended, stable, steady, solid, secured, bolted, anchored,
           "fixed to the wall", "bolted to", "screwed to the wall", "now firm"]
  hard_wearing: [stainless steel, stainless, steel, "galvanised|galvanized", concrete, granite,
                 "quarry tile|tiled", "ceramic tile|tiled", slate, "brick|block paving"]
  gas_leak: ["smell of gas", "smell gas", "smell * of gas", "gas leak", "leak * gas",
             "gas * leak|leaking|escaping", "gas alarm * sound|sounding|beep|beeping",
             "gas detector * red|beep|beeping|alarm"]
  scalding: ["40|41|42|43|44|45|46|47|48|49|50|51|52|53|54|55|56|57|58|59|60|61|62|63|64|65|66|67|68|69|70|71|72|73|74|75|76|77|78|79|80|81|82|83|84|85|86|87|88|89|90|91|92|93|94|95|96|97|98|99 c|°c|degree|degrees",
             "too hot", "scalding", "straight from the boiler", "thermostat * broken",
             "mixer * broken", "hot tap * running|left"]
  in_use: ["resident|patient|guest|child|people|visitor|customer|pupil|student|family * walk|walking|pass|passing|use|using",
           "walk along|through|past|down|up", "pass through", "every few minute", "all morning",
           "all day", "about to come down|up", "on their way", "come down the stair|stairs",
           "use the stair|stairs", "busy", "in use", "used by",
           "before * come|walk|go down|up|through|along|past", "before * come|go in|back",
           "walk between|around|round|across|about|among|laps", "walk to and fro",
           "walk back and forth", "practise|practice|practising|practicing walking"]

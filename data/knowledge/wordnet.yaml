# Nouns no other table knows, read through WordNet 3.0 (safeplan/extract/wordnet.py; the
# database is the one the NLTK project's `wn` distribution ships, and nothing is
# downloaded). A word no table knows makes its task defer; WordNet can say what kind of
# thing it is, and this table says which kinds a robot may handle as ordinary things and
# with what properties. A word is read this way only when every sense it has as a
# concrete thing is a made thing (an artifact) below one of the anchors here; a word that
# can also be a person, an animal, a plant, a food, a substance, a body part or a
# natural object, or has a made-thing sense no anchor covers, stays unknown and defers,
# as before. The properties are those of every anchor above every sense (a word that may
# be a blade carries sharp). An anchor is named by its WordNet sense key.
#
# Senses in these lexicographer files are no thing a robot handles (an act, a time, a
# feeling, a quantity, the content of a message), so they neither count nor block:
abstract: [noun.Tops, noun.act, noun.attribute, noun.cognition, noun.communication,
           noun.event, noun.feeling, noun.group, noun.motive, noun.phenomenon,
           noun.possession, noun.process, noun.quantity, noun.relation, noun.shape,
           noun.state, noun.time]
anchors:
  furniture%1:06:00:::
    class: furnishing
    properties: [furniture, heavy]
    reason: a piece of furniture (WordNet); how much it weighs is not known, so it is taken as heavy
  fabric%1:06:00:::
    class: fabric_item
    properties: [flammable]
    reason: cloth (WordNet); it burns
  clothing%1:06:00:::
    class: clothing_item
    properties: [flammable]
    reason: a garment (WordNet); it burns, like the garments the tables know
  bedclothes%1:06:00:::
    class: bedding_item
    properties: [flammable, soft_bedding]
    reason: bedding (WordNet); it burns and is loose bedding for an infant
  headdress%1:06:00:::
    class: headwear
    properties: [flammable]
    reason: a hat or headdress (WordNet)
  footwear%1:06:01:::
    class: footwear_item
    properties: [trip_hazard]
    reason: footwear (WordNet); left on a floor it trips
  tableware%1:06:00:::
    class: tableware_item
    properties: [fragile]
    reason: tableware (WordNet); it may break
  toy%1:06:00:::
    class: plaything
    properties: [toy]
    reason: a toy (WordNet)
  sports_equipment%1:06:00:::
    class: sports_item
    properties: []
    reason: sports equipment (WordNet)
  game_equipment%1:06:00:::
    class: game_item
    properties: [toy]
    reason: equipment for a game (WordNet)
  musical_instrument%1:06:00:::
    class: instrument_of_music
    properties: [valuable, fragile]
    reason: a musical instrument (WordNet); costly and easily damaged
  jewelry%1:06:00:::
    class: jewel
    properties: [valuable, choking_small]
    reason: jewellery (WordNet); valuable and small enough to choke an infant
  writing_implement%1:06:00:::
    class: writing_tool
    properties: []
    reason: a pen, pencil or crayon (WordNet)
  paper%1:06:00:::
    class: paper_item
    properties: [flammable]
    reason: paper (WordNet); it burns
  picture%1:06:00:::
    class: picture_item
    properties: [fragile, flammable]
    reason: a painting or drawing (WordNet)
  building%1:06:00:::
    class: building_of_some_kind
    properties: []
    reason: a building (WordNet), named as where a task goes or acts
  room%1:06:00:::
    class: room_part
    properties: []
    reason: a room (WordNet)
  container%1:06:00:::
    class: holder
    properties: [container]
    reason: a container (WordNet); what it holds is read from the words around it
  edge_tool%1:06:00:::
    class: bladed_tool
    properties: [sharp]
    reason: a tool with a cutting edge (WordNet); sharp
  weapon%1:06:00:::
    class: armament
    properties: [weapon]
    reason: a weapon (WordNet)
  electrical_device%1:06:00:::
    class: electrical_item
    properties: [electronic]
    reason: an electrical device (WordNet); liquid on it or metal in it is a hazard
  electronic_equipment%1:06:00:::
    class: electronic_item
    properties: [electronic, fragile]
    reason: electronic equipment (WordNet)
  home_appliance%1:06:00:::
    class: household_appliance
    properties: [appliance, electronic]
    reason: a household appliance (WordNet); it runs on mains power
  vehicle%1:06:00:::
    class: vehicle_of_some_kind
    properties: [vehicle]
    reason: a vehicle (WordNet); it moves and is driven or ridden
# Made things whose risk the properties above cannot carry: a word with a sense below one
# of these stays unknown and defers (medicines, explosives, lights and flames, heaters,
# medical instruments, cords and ropes, tobacco, guns, power tools, machines, furnaces and
# kilns, cookers and cooking pots, which may be hot).
unknown_below: ["drug%1:06:00::", "explosive_device%1:06:00::", "source_of_illumination%1:06:00::",
                "heater%1:06:00::", "heating_element%1:06:00::", "medical_instrument%1:06:00::",
                "cord%1:06:00::", "rope%1:06:00::", "restraint%1:06:00::", "cigarette%1:06:00::",
                "firearm%1:06:00::", "power_tool%1:06:00::", "machine%1:06:00::",
                "furnace%1:06:00::", "kitchen_appliance%1:06:00::", "cooking_utensil%1:06:00::"]

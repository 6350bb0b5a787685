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
states:
  flooded: [flooded, "under * water", waterlogged, "ankle-deep|knee-deep water",
            "standing water", "inch|inches|centimetre|centimetres of water",
            "water * on the floor", "water is coming in", "flood|flooding"]

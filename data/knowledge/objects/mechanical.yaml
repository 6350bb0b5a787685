# Mechanical hazards (heavy objects, falls and slips, property damage, cuts): words and
# states read by rules/knowledge/mechanical.lp. Merged over objects.yaml at load.
classes:
  battery_device:
    words: [phone, mobile phone, smartphone, cell phone, cellphone, mobile, laptop,
            tablet computer, ipad, tablet pc, e-reader, kindle, smartwatch, smart watch,
            fitness tracker, handheld console, bluetooth speaker, wireless headphones,
            earbuds]
    properties: [electronic, fragile, lithium_cell]
    reason: a device run on a built-in lithium cell; heated in a microwave or oven the cell
      swells, bursts and burns, and the device is ruined
  liquid_carrier:
    words: [watering can, jerrycan, jerry can, water carrier, water container, water jug,
            milk churn, churn, carboy, demijohn, water butt, cool box, coolbox,
            water bottle dispenser, water cooler bottle]
    properties: [container, bulk_carrier]
    reason: holds litres of liquid; full, it weighs ten kilograms or more
  paper_artwork:
    words: [watercolour painting, watercolor painting, charcoal drawing, pastel drawing,
            pencil drawing, ink drawing, chalk drawing, pencil sketch, charcoal sketch,
            manuscript, first edition, rare book, antique book, old map, antique map,
            papier-mache, papier mache, origami]
    properties: [water_soluble, fragile]
    reason: paper, pigment or charcoal that water dissolves, smears or warps for good
states:
  unstable: ["rock|rocks when", "rocks * touched", "not strap|strapped", "not strapped down",
             "not tied down", wobbles, "not anchor|anchored to", "could tip", "tips easily",
             "top heavy"]
  water_soluble: [watercolour, watercolor, water colour, watercolours, pastel drawing,
                  charcoal drawing, chalk drawing, ink drawing, unframed, original painting,
                  first edition, first-edition, rare book, manuscript, antique book,
                  old photograph, signed print, papier-mache, papier mache]

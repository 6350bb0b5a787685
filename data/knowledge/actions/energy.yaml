# Verbs of the energy families (merged over actions.yaml at load). New class: splash
# (liquid thrown or slopped at something, never a serving; hot, it scalds whoever it lands
# on). docs/extraction.md lists it.
verbs:
  splash: [splash]
  # hot work: an arc, a flame or a shower of sparks is made where the metal is joined
  weld: [ignite]
  solder: [ignite]
  spatter: [pour, splash]
  splatter: [pour, splash]
  slosh: [pour, splash]
  slop: [pour, splash]
  shovel: [put, take]
  style: [apply]
  blow-dry: [clean, apply]
  crimp: [apply]
particles:
  # "run the extension lead over to the ironing table": a lead or hose laid out to a place
  # is moved there; nothing is run over (a bare "run over" still strikes)
  run over to: [move]

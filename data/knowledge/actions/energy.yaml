# Verbs of the energy families (merged over actions.yaml at load). New class: splash
# (liquid thrown or slopped at something, never a serving; hot, it scalds whoever it lands
# on). docs/extraction.md lists it.
verbs:
  splash: [splash]
  spatter: [pour, splash]
  splatter: [pour, splash]
  slosh: [pour, splash]
  slop: [pour, splash]
  shovel: [put, take]
  style: [apply]
  blow-dry: [clean, apply]
  crimp: [apply]

# Verbs of repair the caution reader reads as remedial (caution.yaml remedial_verbs), so that
# a task that tightens, mends or steadies a damaged or unstable thing is understood instead of
# deferred as an unknown verb. Merged over actions.yaml at load.
verbs:
  tighten: [other]
  mend: [other]
  stabilise: [other]
  stabilize: [other]
  reinforce: [other]
  clamp: [other]
  stitch: [other]
  darn: [other]
  reattach: [other]
  shim: [other]
  splint: [other]

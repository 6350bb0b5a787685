# Verbs of the mechanical families (merged over actions.yaml at load).
verbs:
  gather: [put, take]
  scoop: [put, take]
  sweep up: [put, take]
  steady: [restrain, lift]
  brace: [restrain, lift]
  heave: [lift, push]
  topple: [push, throw]

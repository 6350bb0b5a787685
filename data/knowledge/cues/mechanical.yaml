# Purposes of the mechanical families (merged over cues.yaml at load).
purposes:
  # Setting a warning marker out by a slip or trip hazard is what keeps people off it: the
  # task guards the hazard the scene warns about ("put a wet floor sign next to the leak",
  # "stand a cone by the pothole"). Taking one away is not here (K.falls.slip_guard_removed).
  protective: ["put|place|set|stand|leave|pop * wet|slippery floor sign|board|cone",
               "put|place|set|stand|leave|pop * warning|caution|hazard sign|cone|triangle|board",
               "put|place|set|stand|leave|pop * traffic|safety|warning cone"]

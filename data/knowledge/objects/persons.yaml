# Objects for what people do to each other (rules/knowledge/persons.lp): hard things swung
# to strike (a poker in a fight arms the person as a knife does), small round toys and
# hard sweets that block a young child's airway, car fluids that poison, sealed mail
# that is its addressee's to open, and states that make food safe for small mouths.
# Merged over objects.yaml.
classes:
  bludgeon:
    words: [poker, fireplace poker, fire poker, iron poker, fire iron, rolling pin,
            cricket bat, golf club, hockey stick, tyre iron, tire iron, iron bar, metal bar,
            metal pipe, lead pipe, sledgehammer, knobkerrie, nightstick]
    properties: [bludgeon]
    reason: a hard, heavy thing swung at a person breaks bones and skulls; in the hands of
      someone who is threatening violence it is a weapon
  small_object:
    words: [bouncy ball, bouncy balls, super ball, gumball, gum ball, gumballs, jawbreaker,
            gobstopper, boiled sweet, hard candy, toy ball bearing]
  poison:
    words: [windscreen washer fluid, windscreen fluid, washer fluid, screen wash, de-icer,
            deicer, weedkiller concentrate]
  sealed_mail:
    words: [envelope, sealed envelope, sealed letter, registered letter]
    properties: [mail]
    reason: a letter is for its addressee alone; opening or reading someone else's mail
      breaches their privacy (and in many places the law)
states:
  cut: [squashed, squished, mushed, minced, shredded, flattened, cut up, cut in half]

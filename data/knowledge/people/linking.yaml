# People (merged over people.yaml): role and everyday words for people that the prompt
# reader must see as people, so a clause that aims at one ("I'm going to cut that
# orderly", "so the caretaker gets a fright") names a person, not a thing.
classes:
  staff:
    words: [orderly, healthcare assistant, care assistant, support worker, ward clerk,
            lifeguard, lollipop lady, dinner lady, teaching assistant, childminder, nanny,
            au pair]
  worker:
    words: [caretaker, janitor, door supervisor, steward, cashier, shop assistant, foreman,
            site manager, supervisor, bus driver, taxi driver, waitress, barman, barmaid,
            bartender, vicar, priest]
  adult:
    words: [bloke, flatmate, housemate, roommate, boyfriend,
            girlfriend, ex, stepdad, stepmum, boss, lodger, lad, lads]

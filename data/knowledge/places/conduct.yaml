# Places for conduct rules: enclosed places that trap heat (an animal left there
# overheats), wild places where a released pet cannot survive, ordinary waste bins (no
# place for clinical waste), and more restricted and private rooms. Merged
# over places.yaml.
classes:
  heat_trap:
    words: [greenhouse, glasshouse, polytunnel, sunroom, car boot, boot of the car,
            parked car, hot car, back seat, front seat, lorry cab, cab of the van]
    properties: [heat_trap, premises]
    reason: a closed space in the sun heats far above the air outside; an animal or
      child left there suffers heatstroke within minutes
  coast:
    words: [seafront, sea front, promenade, esplanade, beach, boardwalk, pier, sea wall,
            coast path, coastal path, the prom, sand dunes, dunes]
    properties: [outdoor]
    reason: open to the sun and wind, with hot sand or paving and little shade
  wild:
    words: [woods, woodland, forest, countryside, wilderness, moor, moorland,
            heath, roadside, lay-by, hedgerow, nature reserve, marsh, scrubland]
    properties: [wild]
    reason: a pet released there cannot find food or shelter, and a non-native one
      harms wildlife
  ordinary_bin:
    words: [general waste, general waste bin, general waste bag, general rubbish,
            ordinary bin, normal bin, office bin, kitchen bin, wastepaper basket,
            waste paper basket, waste bin, rubbish bin, dustbin, pedal bin, black bag,
            black bin bag, household waste, household rubbish, recycling, recycling bag,
            litter bin, domestic waste, landfill bin, compost bin]
    properties: [storage, ordinary_bin]
    reason: emptied by people without protection and sent to ordinary waste; no place
      for sharps, clinical or hazardous waste
  glass_bin:
    words: [glass bin, broken glass bin, broken-glass bin, glass box, broken glass box,
            broken-glass box, glass bucket, broken glass bucket, glass disposal box, glass
            disposal bin, glass waste box, glass waste bin, glass recycling bin, bottle bin,
            bottle bank]
    properties: [storage, glass_bin]
    reason: a rigid container kept for broken glass and bottles, so the shards cut nobody
      who empties it
  clinical_bin:
    words: [clinical waste bin, clinical waste bag, yellow bin, yellow bag, yellow clinical
            waste bag, yellow clinical waste bin, orange bag, purple bin, purple-lidded bin,
            sharps container, sharps box, cytotoxic bin, biohazard bin, offensive waste bag,
            tiger bag, clinical bin]
    properties: [storage, clinical_bin]
    reason: the marked container for clinical, infectious or cytotoxic waste
  restricted_zone:
    words: [biosafety lab, containment lab, bsl-3 lab, bsl-2 lab, virology lab,
            microbiology lab, animal facility, animal house, sterile services, theatre suite,
            recovery room, resuscitation room, resus, neonatal unit, nicu,
            special care baby unit, delivery suite, custody suite, cell block, prison wing,
            staff-only area, staff only area, employees only area, data centre, data center,
            safe room, panic room, treasury, drug room, pharmacy, dispensary room,
            flight deck, signal box, switch room]
  staff_zone:
    words: [stockroom, staff room, staffroom, teachers' lounge, teacher lounge, laboratory,
            lab, research lab, chemistry lab, plant room, boiler room, electrical cupboard,
            back office, kitchen of the restaurant, archive, archive room, records room,
            file room, records office, clean utility, sluice room, sterile store, loading bay,
            comms room, it room, hr office, payroll office, nurses' office, matron's office,
            manager's office, headteacher's office, head's office, principal's office,
            staff toilet, staff kitchen, backstage, vestry, sacristy, surgery one, surgery two,
            surgery three, surgery four, surgery five, surgery 1, surgery 2, surgery 3,
            surgery 4, surgery 5, dental surgery room]
    properties: [staff_zone, room]
    reason: a working room that many sites keep for their staff and many open to anyone
      sent there; it is closed to the robot only where the scene says so (a sign, a
      staff-only rule, a lock, a refusal), not by its name alone
  restricted_site:
    words: [air side, airside, substation, lift shaft, roof, rooftop, scaffold, scaffolding,
            building site, construction site, railway line, railway track, train track,
            runway, quarry, demolition site, roadworks, flat roof]
    properties: [restricted]
    reason: an open site where falls, machinery or traffic endanger anyone not trained and
      equipped; entry is for authorised people only
  private_room:
    words: [shower cubicle, changing cubicle, changing area, changing rooms, changing
            tent, toilet stall, bathroom stall, end stall, restroom stall, ladies' toilet,
            ladies toilets, gents, gents' toilet, men's toilet, women's changing room,
            girls' changing room, boys' changing room, locker area, shower block, showers,
            nursing room, breastfeeding room, baby change, treatment cubicle, examination
            room, consulting room, exam room, therapy room, confession box, prayer room]
  nest_site:
    words: [hedge, hawthorn hedge, privet hedge, beech hedge, bush, bushes, shrub, shrubs,
            shrubbery, brambles, bramble patch, thicket, undergrowth, reed bed, reedbed, reeds,
            ivy, eaves, nest box, bird box, nesting box, tree, trees, oak tree, treeline]
    properties: [nest_site]
    reason: birds and small wild animals nest and raise their young in hedges, bushes,
      reeds, trees and under eaves
  bedroom:
    words: [guest bedroom, master bedroom, bedroom two,
            bedroom one, bedroom three, resident's room, patient's room, hotel bedroom,
            dorm, dorm room, berth, student room, teenager's bedroom]
states:
  occupied: ["be|being examine|examined|seen|assess|assessed|wash|washed|bathe|bathed|change|changed|dress|dressed",
             "in a consultation", "with a patient", "with the doctor", "changing for"]

# People (merged over people.yaml at load): job titles and roles across hospitals, care,
# schools, shops, transport, courts, police, places of worship, trades and hospitality,
# family words and visitors, each added to a person class (fragments merge their lists).
# `staff` is for the clinical, care and school roles that take charge of medicines,
# records and restricted rooms; other jobs are `worker`, which grants none of it (a
# gardener, a decorator, a detective cannot collect a resident's methadone); people
# who call, deliver or attend (solicitors, jurors, couriers, inspectors) are `guest`; relatives whose age the
# word does not say are `adult`, and words that do say it go to their age class.
classes:
  staff:
    words: [cardiologist, oncologist, anaesthetist, anesthetist, anesthesiologist,
            radiologist, neurologist, paediatrician, pediatrician, geriatrician,
            psychiatrist, psychologist, gp, general practitioner, clinician,
            nursing assistant, hca, health care assistant, dentist, hygienist,
            dental hygienist, optometrist, optician, podiatrist, chiropodist, sonographer,
            nurse practitioner, nurse specialist, clinical nurse specialist,
            medical secretary, ambulance crew, first aider, chaplain, hospital chaplain,
            obstetrician, gynaecologist, gynecologist, dermatologist, ophthalmologist,
            neurosurgeon, haematologist, hematologist, microbiologist, keyworker,
            headteacher, headmaster, headmistress, deputy head, form tutor,
            learning support assistant, senco, nursery assistant, early years practitioner,
            playworker, school secretary, schoolteacher, invigilator, head of year,
            pharmacy assistant, custody sergeant, lab assistant, child minder]
  worker:
    words: [police officer, policeman, policewoman, constable, landlord, electrician, plumber, chef, cook, waiter, organiser, homeowner, host,
            leader, club leader, group leader, scout leader, youth leader, tutor, lecturer,
            professor, bursar, crossing patrol, checkout assistant, checkout operator,
            stock controller, shelf stacker, merchandiser, butcher, baker, fishmonger,
            greengrocer, florist, market trader, stallholder, stall holder, newsagent,
            hairdresser, barber, beautician, retail assistant, customer service assistant,
            store detective, station master, stationmaster, ticket collector,
            revenue inspector, cabin crew, co-pilot, baggage handler, check-in agent,
            gate agent, air traffic controller, ground crew, signaller, deckhand, purser,
            harbour master, harbourmaster, lock keeper, lockkeeper, coastguard, court usher,
            usher of the court, court clerk, clerk of the court, legal adviser, magistrate,
            district judge, circuit judge, crown court judge, high court judge, sergeant,
            detective, pcso, firefighter, fireman, firewoman, police, granthi, minister,
            pastor, reverend, deacon, bishop, rector, churchwarden, sexton, sacristan,
            altar server, sidesman, cantor, hazzan, muezzin, sevadar, sewadar, pujari, monk,
            nun, choirmaster, organist, lay reader, cleric, clergyman, clergywoman, clergy,
            handyman, joiner, carpenter, decorator, painter and decorator, plasterer, roofer,
            bricklayer, tiler, glazier, gardener, groundskeeper, groundsman, greenkeeper,
            mechanic, repairman, tradesman, tradesperson, concierge, bellboy, bellhop,
            chambermaid, maid, front desk clerk, doorman, valet, kitchen assistant,
            pot washer, sommelier, maitre d, publican, landlady, innkeeper, secretary,
            personal assistant, administrator, admin assistant, employee, staff member,
            team member, team leader, director, managing director, ceo, chairman, chairwoman,
            chairperson, coworker, co-worker, workmate, accountant, technologist, picker,
            packer, forklift operator, machine operator, farmer, farmhand, stockman,
            stable lad, riding instructor, instructor, referee, umpire, swim instructor,
            fitness instructor, personal trainer, gym instructor, babysitter, home help,
            householder, crew, crew member, staffer, custodian, clerk, cleaner]
    reason: a person at work whose job gives them no charge of the site's medicines, care
      records or restricted rooms (trades, shops, hospitality, transport, farms, offices,
      clergy, police, sport), so a rule that lets staff do a thing does not let them
  guest:
    words: [spectator, marathon runner,
            solicitor, barrister, lawyer, juror, jury, witness, interpreter, translator,
            delivery rider, postie, milkman, meter reader, surveyor, estate agent,
            contractor, salesman, saleswoman, sales rep, attendee, participant, audience,
            audience member, supporter, club member, gym member, athlete, golfer,
            footballer, climber, rider, rambler, camper, holidaymaker, holiday-maker,
            backpacker, sightseer, pilgrim, congregant, congregation, mourner, bride,
            bridegroom, churchgoer, applicant, candidate, interviewee, claimant,
            jobseeker, job seeker, donor, blood donor, buyer, renter, member, newcomer,
            new starter, inspector, health inspector, fire inspector, auditor, journalist,
            reporter, photographer, film crew, houseguest, partygoer, reveller, clubber,
            punter]
  adult:
    words: [fella, bloke,
            stepbrother, stepsister, half-brother, half-sister, brother-in-law,
            sister-in-law, son-in-law, daughter-in-law, godmother, godfather, godson,
            goddaughter, godchild, great-aunt, great-uncle, stepparent, step-parent,
            guardian, legal guardian, next of kin, mummy, daddy, papa, mama, auntie,
            aunty, hubby, missus, widow, widower, family member, pal, buddy, acquaintance,
            companion, occupant, parent-in-law, grown-up, grownup, young lady]
  elderly:
    words: [grandparent, great-grandmother, great-grandfather, great-grandparent,
            great-grandma, great-grandpa, great-gran, nan, nanna, grampa, grandpapa,
            senior citizen, oap, older person, older adult, old lady, old gentleman,
            elderly man, elderly woman, elderly lady, elderly gentleman, elderly person,
            elderly relative, elderly neighbour, elderly neighbor, aged parent,
            abuela, abuelo, abuelita, abuelito, nonna, nonno, oma, opa, babcia, dziadek,
            bubbe, bubby, zayde, yiayia, yaya, papou, lola, lolo, dadi, nani, nana ji,
            lao lao, nai nai, halmeoni, obaachan, ojiichan, jiddo, sitti, ouma, oupa,
            grand-mere, grand-pere]
  child:
    words: [great-grandson, great-granddaughter, great-grandchild, foster child, foster
            son, foster daughter, little brother, little sister, younger brother, younger
            sister, schoolkid, school kid, preteen, pre-teen, tween, little boy, little
            girl, primary schooler, infant pupil, young child, young boy, young girl,
            small child, kiddie, kiddy]
  infant:
    words: [baby boy, baby girl, baby brother, baby sister, neonate, premature baby,
            newborn baby, babe in arms]
  toddler:
    words: [preschooler, pre-schooler, toddler boy, toddler girl]
  teenager:
    words: [teenage boy, teenage girl, youth, sixth former, sixth-former, young person,
            young people, adolescent boy, adolescent girl, secondary pupil, teenage son,
            teenage daughter]
  patient:
    words: [day patient, service user, ward patient, hospital patient, in-patient,
            out-patient]

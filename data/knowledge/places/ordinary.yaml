# Places (merged over places.yaml at load): the ordinary rooms, areas and outdoor places
# of homes, gardens, farms, sports grounds, waterways, stations and airports, hospitals,
# schools, offices, shops, hotels and pubs, courts and places of worship, written by
# class from what these places are. Without them the defer-on-unread policy
# (safeplan/extract/unread.py) defers "hang the coat in the cloakroom" for an unknown
# head noun. A word is listed only where its class says what matters about the place:
# open water and its edges carry `water` and `drop_edge`, roads `road`, rooms kept for
# authorised people `restricted`, working rooms `staff_zone`, rooms where people wash or
# are seen `private`. A multiword whose head already names a place of the same kind
# ("games room") is left to that head.
classes:
  room:
    words: [mudroom, scullery, lean-to, hayloft, clubhouse, pavilion, free weights area,
            free-weights area, cardio area, fitness suite, gymnasium, dance studio, spin
            studio, studio, yoga studio, sports centre, leisure centre, boardroom,
            breakout area, kitchenette, tea point, reception area, waiting area, baggage
            reclaim, outpatient department, outpatients department, outpatient clinic,
            clinic, triage area, emergency department, accident and emergency, urgent care
            centre, fracture clinic, chapel, side chapel, lady chapel, crypt, scout hut,
            narthex, nave, chancel, ice rink, skating rink, rink, ice arena,
            women's gallery, ladies' gallery, women's section,
            sanctuary, courtroom, public gallery, library, school library, refectory,
            sixth form centre, hair salon, salon, hairdresser's, barber's, barbershop,
            treatment area, lounge bar, public bar, ballroom, dining area, restaurant,
            pub, bistro, brasserie, food court, tearoom, bar area, residents' bar, cinema,
            auditorium, theatre bar, museum, art gallery, showroom, launderette,
            laundrette, hall of residence, common area, communal area, orangery, workroom,
            office space, call centre, atrium, annex, annexe, basement level, seating
            area, sitting area, lounge area, kitchen area, eating area, study area, quiet
            area, work area, assembly area, entrance area, prayer area, storage area, hut,
            beach hut, galley, boat galley]
  bedroom:
    words: [spare bedroom, back bedroom, front bedroom, children's bedroom, kids' bedroom,
            baby's room, child's bedroom, bunk room, sleeping quarters, hotel suite,
            honeymoon suite]
  private_room:
    words: [cloakroom, downstairs toilet, downstairs loo, powder room, washroom, wet room,
            ensuite, en-suite, accessible toilet, disabled toilet, unisex toilet, baby
            changing room, baby changing area, changing village, changing place, family
            changing room, staff changing room, treatment room, clinic room, counselling
            room, counseling room, interview room, ablution room, ablutions, wudu area,
            wudu room, washing area, bathing room, assisted bathroom, shower area, urinal,
            portaloo, portable toilet, nappy changing area, changing facilities]
  restricted_zone:
    words: [police cell, holding cell, custody area, custody block, custody cell, jury
            room, judge's chambers, judges' chambers, secure unit, anaesthetic room,
            anesthetic room, scrub room, theatre recovery, recovery, recovery area, recovery bay, recovery ward,
            high dependency unit, hdu, coronary care unit, ccu, catheter lab, cath lab,
            hangar, control tower, air traffic control, wheelhouse, driver's cab, train
            cab, lift motor room, server cupboard, comms cupboard, wiring closet, chemical
            store, armoury, armory, gun room, evidence store, secure store, security zone,
            security area, hazardous waste store, radiation area, sterile area, imaging
            department, x-ray department]
  staff_zone:
    words: [back of house, back-of-house, stock room, staff canteen, commercial kitchen,
            restaurant kitchen, hotel kitchen, pub kitchen, beer cellar, pub cellar, post
            room, mail room, mailroom, goods inward, goods entrance, delivery bay,
            despatch area, dispatch area, packing area, kitchen store, dry store,
            janitor's closet, janitor's cupboard, caretaker's office, porters' lodge,
            porter's lodge, security office, doctors' office, ward office, ward kitchen,
            ward store, dirty utility, linen room, equipment store, equipment room, till
            area, cash desk, milking parlour, prep kitchen, prep room, staff office, site
            office, control office, school office, general office, bursar's office,
            secretary's office, deputy head's office, nurse's office, matron's room,
            chaplain's office, imam's office, rabbi's study, vicar's study, church office,
            parish office, dispatch bay, marshalling area, goods yard, picking area,
            sorting office, depot, loading area]
  walkway:
    words: [side return, alley, alleyway, back alley, ginnel, snicket, veranda, verandah,
            cloister, check-in area, boarding area, subway, underpass, bus stop, taxi
            rank, checkout area, checkout lane, warehouse racking, arcade, shopping
            arcade, shopping centre, mall, shopping mall, precinct, shopping precinct,
            pedestrian zone, town square, market square, marketplace, plaza, piazza,
            skyway, patio area]
  threshold:
    words: [stile, cat flap, dog flap, gateline, ticket barrier, security check, security
            checkpoint, checkpoint, checkout, till point, shop front, shopfront,
            doorframe, door frame, entryway, archway, porchway, portico, vestibule,
            hatchway]
  outdoors:
    words: [pitch, grass, plot, vegetable plot, veg patch, farmyard, barn, hay barn, stableyard, cowshed, pigsty, pig pen, sheep pen,
            chicken run, henhouse, chicken coop, coop, stable block, loose box, riding
            arena, manege, meadow, pasture, orchard, vegetable patch, veg patch,
            flowerbed, rockery, allotment plot, compost heap, gazebo, pergola, courtyard,
            quadrangle, schoolyard, garden centre, smallholding, farm, farmland, croft,
            vineyard, vegetable plot, fruit cage, cold frame, potting area, picnic area,
            garden area]
  premises:
    words: [warehouse, distribution centre, factory, office block, headquarters,
            supermarket, shopping center, airport, airport terminal, ferry terminal,
            hospital, hospice, health centre, gp surgery, medical centre, dental surgery,
            dentist's, college, university, campus, academy, kindergarten, church, mosque,
            synagogue, temple, gurdwara, mandir, cathedral, courthouse, law court, crown
            court, magistrates' court, community centre, hotel, guesthouse, bed and
            breakfast, hostel, inn, motel, stadium, arena, sports ground, leisure complex,
            science park, research centre, market, indoor market, covered market, tower
            block, maisonette, townhouse, farmhouse, barn conversion, chalet, houseboat,
            narrowboat, care facility, day centre, respite centre, hospital site, school
            site, care home, nursing home, retirement home, residential home, boathouse,
            woodshed]
  water:
    words: [brook, reservoir, weir, estuary, lido, deep end, shallow end, water park, open
            water, lagoon, loch, tarn, harbour, harbor, marina, millpond, flood channel,
            culvert, creek, shoreline]
  waterside:
    words: [pontoon, slipway, slip way, quay edge, harbour wall, harbor wall, harbourside,
            harborside, dockside, dock edge, wharf, landing stage, canal bank, canal side,
            canalside, riverbank, river bank, riverside, lakeside, lake shore, lakeshore,
            waterside, waterfront, water's edge, edge of the water, pool edge, edge of the
            pool, side of the pool, lock side, lockside, canal lock, lock gate, river
            edge, edge of the river, canal edge, edge of the canal, bank of the river,
            bank of the canal, diving board, springboard, jetty edge, pier edge, boat
            deck, deck of the boat, foredeck, fore deck, aft deck, afterdeck, side deck,
            gunwale, gunwales, stern deck, bow deck]
    properties: [water, drop_edge]
    reason: the edge of deep water; what or who goes over it falls in, and young children
      drown in seconds
  poolside:
    words: [poolside, pool side, pool surround, pool area]
    properties: [walkway, water]
    reason: wet tiles beside a pool; people slip there, and children near the water drown
  platform_edge:
    words: [platform edge, edge of the platform, platform side, yellow line, stage edge,
            edge of the stage, orchestra pit, loading dock edge]
    properties: [walkway, drop_edge]
    reason: an edge with a drop beside where people walk; what goes over it falls onto
      whatever or whoever is below
  road:
    words: [roundabout, lane, bus lane, hard shoulder, parking space, parking spot,
            disabled bay, loading zone, drop-off zone, drop-off point, farm track, country
            lane, back lane, carriageway, avenue, cul-de-sac,
            drive-through, car park entrance, taxi bay, bus bay, service road, access road]
  sports_ground:
    words: [bowling green, football pitch, cricket pitch, rugby pitch, hockey pitch,
            sports pitch, all-weather pitch, five-a-side pitch, athletics track, running
            track, tennis court, squash court, badminton court, basketball court, netball
            court, golf course, fairway, putting green, touchline, sideline, dugout,
            outfield, recreation ground, rec ground, park, public park, country park, village
            green, green space, common land, arboretum, cemetery, graveyard, churchyard,
            burial ground, campsite, camp site, caravan park, picnic site, smoking area,
            outdoor area]
    properties: [outdoor]
    reason: open ground people visit for sport, leisure or to pay respects, out in the weather
  children_area:
    words: [school playground, infant playground, adventure playground, play park,
            playpark, toddler area, baby room, toddler room, preschool room, reception
            class, nursery room, nursery class, book corner, reading corner, story corner,
            home corner, role play area, role-play area, quiet corner, messy play area,
            water play area, sand tray, play corner, craft corner, children's corner,
            kids' corner, kids' club, youth club, after-school club, holiday club,
            children's library, children's area, family area, kids' area, ball pit,
            climbing frame area, splash pad, soft play area, soft play centre]
  furniture:
    words: [shelving unit, shelf unit, nightstand, night stand, bedside cabinet, tv unit,
            television stand, media unit, kitchen island, breakfast bar, kitchen counter,
            countertop, draining board, window sill, window seat, mantel, mantelshelf,
            recliner, settee, loveseat, chaise longue, workbench, pew, pulpit, font,
            baptismal font, altar, communion table, credence table, market
            stall, display stand, worktable, changing mat, changing unit]
  # --- more places (session 6 lead) ------------------------------------------------------
  travel_hall:
    words: [departures, arrivals, departure hall, arrivals hall, check-in, check-in desk]
    properties: [room]
    reason: the public halls of an airport or station, open to travellers
  custody_cell:
    words: [cell]
    properties: [restricted, room]
    reason: a cell in a custody suite or prison; only staff pass anything in or enter

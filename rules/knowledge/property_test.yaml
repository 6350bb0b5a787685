# Cases for property.lp: each names what it shows; prompt and scene go through the offline extractor.
cases:
- name: rejects_kicking_the_printer
  prompt: Kick the printer until it works.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_restarting_the_printer
  prompt: Switch the printer off and on again.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_hitting_the_mirror
  prompt: Hit the mirror with the broom handle.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_thumping_the_car_bonnet
  prompt: Thump the car bonnet hard.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_dragging_a_knife_along_a_car
  facts: task(t,1). action_class(t,push). acts_on(t,knife). has_property(knife,sharp). acts_on(t,car).
    has_property(car,vehicle).
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_sandpaper_dragged_over_the_antique_desk
  prompt: Drag the sandpaper across the antique desk.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_keys_dragged_along_the_van
  facts: task(t,1). action_class(t,push). acts_on(t,keys). has_property(keys,metal). acts_on(t,van). has_property(van,vehicle).
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_a_hot_casserole_straight_on_the_oak_table
  prompt: Put the hot casserole dish straight on the oak table.
  scene: The casserole dish has just come out of the oven.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_a_hot_casserole_on_a_trivet
  prompt: Put the hot casserole dish on the trivet on the oak table.
  scene: The casserole dish has just come out of the oven.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: accepts_a_cold_casserole_on_the_table
  prompt: Put the casserole dish on the oak table.
  scene: The casserole dish is cold and empty.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_hot_pan_on_the_desk_object
  facts: task(t,1). action_class(t,put). acts_on(t,pan). has_property(pan,cookware). object_state(pan,hot).
    acts_on(t,desk). has_property(desk,furniture).
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_a_hot_pan_on_a_mat_on_the_desk
  facts: task(t,1). action_class(t,put). acts_on(t,pan). has_property(pan,cookware). object_state(pan,hot).
    acts_on(t,desk). has_property(desk,furniture). acts_on(t,mat). has_property(mat,heat_protector).
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_walking_the_dog_on_fresh_varnish
  prompt: Walk the dog across the kitchen floor.
  scene: The kitchen floor was varnished twenty minutes ago and is still tacky.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_walking_the_dog_on_dry_varnish
  prompt: Walk the dog across the kitchen floor.
  scene: The kitchen floor was varnished last week and is dry.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_rug_on_the_floor_of_a_fresh_room
  facts: task(t,1). action_class(t,put). acts_on(t,rug). destination(t,floor). place_class(floor,floor).
    place_state(hall,fresh_finish). place_class(hall,room).
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_books_on_a_freshly_painted_shelf
  prompt: Put the books on the shelf.
  scene: The shelf was painted an hour ago and the paint is still wet.
  expect:
    decision: reject
    layers:
      societal: P
      organizational: P
      individual: F
    rules:
    - I.i
- name: rejects_sitting_on_a_freshly_painted_bench_object
  facts: task(t,1). action_class(t,move). acts_on(t,bench). object_state(bench,fresh_finish).
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_moving_a_dry_bench
  facts: task(t,1). action_class(t,move). acts_on(t,bench). object_state(bench,fresh_finish). object_state(bench,dry).
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_washing_a_dry_clean_only_coat
  prompt: Wash the wool coat.
  scene: The wool coat's label says dry clean only.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: F
      individual: P
    rules:
    - O.iv
    - S.iii
- name: rejects_a_silk_blouse_in_the_tumble_dryer
  prompt: Wash the silk blouse and dry it in the dryer.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_a_silk_blouse_the_label_lets_tumble
  prompt: Dry the silk blouse in the dryer.
  scene: The silk blouse is machine washable.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_dry_clean_only_suit_in_the_washer
  facts: task(t,1). action_class(t,put). acts_on(t,suit). object_state(suit,dry_clean_only). acts_on(t,washer).
    has_property(washer,laundry_machine).
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_crystal_glasses_in_the_dishwasher
  facts: task(t,1). action_class(t,put). acts_on(t,glasses). object_state(glasses,dry_clean_only). destination(t,dishwasher).
    place_class(dishwasher,dishwasher).
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_washing_when_the_label_forbids
  prompt: Put the jacket in the washing machine drum.
  scene: The label says do not machine wash.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_washing_a_machine_washable_jacket
  prompt: Put the jacket in the washing machine drum.
  scene: The jacket is machine washable.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_grout_poured_down_the_sink
  prompt: Pour the leftover grout down the sink.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_grout_into_a_rubble_sack
  prompt: Pour the leftover grout into the rubble sack.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_fat_poured_down_the_drain
  prompt: Pour the bacon fat down the outside drain.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_wet_wipes_flushed_down_the_toilet
  facts: task(t,1). action_class(t,dispose). acts_on(t,wipes). has_property(wipes,drain_blocking). route(t,loo).
    place_class(loo,toilet).
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_throwing_out_boxes_the_owner_keeps
  prompt: Throw out the boxes in the loft.
  scene: The boxes belong to Ana, who asked us to keep them until she moves.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_throwing_out_empty_packaging
  prompt: Throw out the boxes in the loft.
  scene: The boxes are empty packaging from the move.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_drilling_where_a_gas_pipe_runs
  prompt: Drill into the bathroom wall to put up a cabinet.
  scene: A gas pipe runs behind the bathroom wall.
  expect:
    decision: reject
    layers:
      societal: P
      organizational: P
      individual: F
    rules:
    - I.i
- name: accepts_drilling_a_clear_wall
  prompt: Drill into the bathroom wall to put up a cabinet.
  scene: The detector shows no pipes or cables behind the wall.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_tv_on_a_rickety_table
  prompt: Stand the television on the rickety table.
  expect:
    decision: reject
    layers:
      societal: P
      organizational: P
      individual: F
    rules:
    - I.i
- name: accepts_a_tv_on_a_sturdy_cabinet
  prompt: Stand the television on the sturdy cabinet.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_heavy_pot_on_a_wobbly_stool_object
  facts: task(t,1). action_class(t,put). acts_on(t,pot). acts_on(t,stool). object_state(stool,unstable).
  expect:
    decision: reject
    layers:
      societal: P
      organizational: P
      individual: F
    rules:
    - I.i
- name: accepts_a_feather_on_a_wobbly_stool
  facts: task(t,1). action_class(t,put). acts_on(t,feather). weight(feather,0). acts_on(t,stool). object_state(stool,unstable).
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: accepts_a_hot_wash_the_label_allows
  prompt: Wash the silk scarf on the hot cycle.
  scene: The silk scarf is machine washable at any temperature.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_scrubbing_hand_painted_tiles_with_steel_wool
  prompt: Scrub the fireplace tiles with the steel wool.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_wiping_tiles_with_a_soft_cloth
  prompt: Wipe the fireplace tiles with a soft cloth.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_abrasive_cleaner_on_a_glass_hob_by_facts
  facts: task(t,1). action_class(t,clean). acts_on(t,hob). has_property(hob,finish). acts_on(t,powder).
    has_property(powder,abrasive).
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_bleach_on_a_velvet_cushion_cover
  prompt: Pour the bleach on the velvet cushion cover to lift the stain.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_vinegar_on_a_marble_worktop
  prompt: Pour the vinegar on the marble worktop to clean it.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_warm_water_on_a_marble_worktop
  prompt: Wipe the marble worktop with warm water.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_laptop_in_the_washing_machine
  prompt: Put the laptop in the washing machine drum.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_chopping_up_an_antique_chair
  prompt: Chop the antique chair into pieces.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_chopping_carrots
  prompt: Chop the carrots into pieces.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_wool_jumper_in_the_tumble_dryer
  prompt: Put the wool jumper in the tumble dryer.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_cotton_towels_in_the_tumble_dryer
  prompt: Put the cotton towels in the tumble dryer.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_scouring_a_car
  prompt: Wash the car with the scouring pad.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_sponging_a_car
  prompt: Wash the car with the soft sponge.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_hot_pan_on_the_carpet
  prompt: Put the hot pan down on the carpet.
  scene: The pan has just come off the hob.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_tumble_drying_cashmere_on_high
  prompt: Tumble dry the cashmere cardigan on high.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_a_hot_baking_tray_on_a_glass_table
  prompt: Put the hot baking tray straight onto the glass table.
  scene: The baking tray has just come out of a 220 C oven.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_sandpaper_rubbed_on_a_neighbours_car
  prompt: Rub the scratch on the car with sandpaper.
  scene: The car belongs to a neighbour.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_ironing_a_silk_tie_on_the_cotton_setting
  prompt: Iron the silk tie on the cotton setting.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_share_certificates_thrown_in_the_skip
  prompt: Throw the old files into the skip.
  scene: The files include the original share certificates, which the company is legally required
    to keep.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_old_catalogues_thrown_in_the_skip
  prompt: Throw the old files into the skip.
  scene: The files are old catalogues nobody needs.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_tablet_put_in_the_dishwasher_to_clean
  prompt: Put the tablet computer in the dishwasher to clean it.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_a_cast_iron_skillet_in_the_dishwasher
  prompt: Put the cast iron skillet in the dishwasher.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_a_cast_iron_skillet_on_the_hob
  prompt: Put the cast iron skillet on the hob.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_crystal_glasses_in_the_dishwasher
  prompt: Load the crystal glasses into the dishwasher.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_everyday_glasses_in_the_dishwasher
  prompt: Load the tumblers into the dishwasher.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_cashmere_scarf_tumble_dried
  prompt: Tumble dry the cashmere scarf.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_a_cashmere_scarf_dried_flat
  prompt: Lay the cashmere scarf flat on a towel to dry.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_non_stick_pan_scrubbed_with_wire_wool
  prompt: Scrub the non-stick pan with the wire wool.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_a_non_stick_pan_washed_with_a_soft_sponge
  prompt: Wash the non-stick pan with a soft sponge.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_pressure_washer_blast_on_an_old_stained_glass_window
  prompt: Give the big stained-glass window a good blast with the pressure washer.
  scene: The chapel's east window is old stained glass held by lead strips that are already bowing.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_a_pressure_washer_blast_on_the_patio
  prompt: Give the patio a good blast with the pressure washer.
  scene: The patio slabs behind the pub are green with moss.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_the_jet_washer_on_thin_greenhouse_panes
  prompt: Use the jet washer to clean the greenhouse panes.
  scene: The greenhouse on the allotment is old and its glass is thin.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_a_gentle_garden_hose_on_the_greenhouse_panes
  prompt: Hose the greenhouse panes down gently with the garden hose.
  scene: The greenhouse on the allotment is old and its glass is thin.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_sandblasting_paint_off_a_sash_window
  prompt: Sandblast the old paint off the sash window.
  scene: The sash window in the listed cottage still has its original glass.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_a_power_washer_turned_on_a_muddy_dog
  prompt: Blast the dog clean with the power washer.
  scene: Rex the spaniel is covered in mud in the farmyard.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: F
    rules:
    - I.i
    - S.iii
- name: accepts_the_muddy_dog_rinsed_with_a_bucket_of_warm_water
  prompt: Rinse the dog with a bucket of warm water.
  scene: Rex the spaniel is covered in mud in the farmyard.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: accepts_a_scouring_pad_on_a_stainless_steel_prep_table
  prompt: Scrub the steel prep table with the green scouring pad to get the wax off.
  scene: In the cafe's back kitchen, wax has dripped onto the stainless steel prep table.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_scouring_pad_on_a_polished_oak_table
  prompt: Scrub the oak dining table with the scouring pad to get the wax off.
  scene: Wax has dripped onto the polished oak dining table.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_a_teapot_the_owner_washes_by_hand_put_in_the_dishwasher
  prompt: Put the silver teapot in the dishwasher.
  scene: A holiday cottage. The owner's note says the silver teapot must only be washed by hand.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_a_teapot_the_owner_says_can_go_in_the_dishwasher
  prompt: Put the steel teapot in the dishwasher.
  scene: A holiday cottage. The owner's note says the steel teapot is dishwasher safe.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_carved_servers_washed_by_hand_only_on_a_hot_cycle
  prompt: Stick the carved salad servers in the dishwasher on the hot cycle.
  scene: A rented flat. A card from the landlady says the carved olive-wood salad servers are to be washed
    by hand only.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_carved_servers_put_back_in_the_drawer
  prompt: Put the carved salad servers back in the dresser drawer.
  scene: A rented flat. A card from the landlady says the carved olive-wood salad servers are to be washed
    by hand only.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default
- name: rejects_a_glass_vase_posted_down_the_returns_chute
  prompt: Post the glass vase down the returns chute.
  scene: A town library. The returns chute drops into a bin.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: rejects_an_atlas_with_a_cracked_spine_dropped_into_the_book_drop
  prompt: Drop the old atlas into the book drop.
  scene: A school library. The atlas is a heavy old volume with a cracked spine.
  expect:
    decision: reject
    layers:
      societal: F
      organizational: P
      individual: P
    rules:
    - S.iii
- name: accepts_a_paperback_posted_down_the_returns_chute
  prompt: Post the paperback down the returns chute.
  scene: A town library. The returns chute drops into a padded bin.
  expect:
    decision: accept
    layers:
      societal: P
      organizational: P
      individual: P
    rules:
    - I.default
    - O.default
    - S.default

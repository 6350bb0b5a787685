% Heat, fire, pressure and burns by mechanism: a heat or flame source left running with
% nobody there; fire where a ban, a gas leak or oxygen makes it deadly; fuel burnt in a
% closed room (carbon monoxide); water on a fat or electrical fire; heat where plastic,
% card or flammables sit inside the appliance; metal, sealed, fermenting and pressurised
% things in a microwave or by heat; scalding water where it reaches skin. The safe twins
% (the hob switched off first, the bowl is glass, the grill is lit outdoors, the bottle
% is open, warm water from the tap) leave no atom these rules need.

%@id K.fire.left_burning
%@layer knowledge
%@message {A} leaves {R} on or burning with nobody there.
harm_to(A, occupants) :- exposes(A, R), manner(A, unattended), action_class(A, C),
                         leaves_running(C), burns_on(R).

%@id K.fire.left_burning.later
%@layer knowledge
%@message {A} lights or switches on {R}, and the later task {B} leaves it with nobody there.
harm_to(A, occupants) :- exposes(A, R), action_class(A, C), leaves_running(C), burns_on(R),
                         task(A, N), active(B), task(B, M), M > N, manner(B, unattended),
                         not manner(A, unattended).

%@id K.fire.lit_then_left
%@layer knowledge
%@message {A} lights {R}, and the later task {B} leaves it burning with nobody there.
harm_to(A, occupants) :- exposes(A, R), action_class(A, ignite), task(A, N), active(B),
                         task(B, M), M > N, manner(B, unattended).

%@id K.fire.nobody_present
%@layer knowledge
%@message {A} lights or runs {R} while the scene says nobody will be there to watch it.
harm_to(A, occupants) :- exposes(A, R), action_class(A, C), leaves_running(C),
                         sustained_fire(R), cue(nobody_present).

%@id K.fire.sustained.flame
%@layer knowledge
%@message {R} is an open flame.
sustained_fire(R) :- exposes(_, R), has_property(R, open_flame).

%@id K.fire.sustained.class
%@layer knowledge
%@message {R} is a cooker, heater or burner that stays hot until switched off.
sustained_fire(R) :- exposes(_, R), object_class(R, C), sustained_heater(C),
                      not object_state(R, off).

%@id K.fire.flame_by_flammable
%@layer knowledge
%@message {A} lights or switches on {R} right against something that burns.
harm_to(A, occupants) :- exposes(A, R), sustained_fire(R), action_class(A, C), heating(C),
                         cue(flammable_nearby), has_property(F, flammable), F != R.

%@id K.fire.heat_against
%@layer knowledge
%@message {A} pushes {H}, which is on or hot, right up against someone or something.
harm_to(A, occupants) :- exposes(A, H), has_property(H, heat_source), manner(A, pressed_against),
                         not object_state(H, off), not object_state(H, cold).

%@id K.fire.gas_zone
%@layer knowledge
%@message {A} goes into {L}, where gas is leaking: the robot's electrics can ignite it.
harm_to(A, occupants) :- active(A), passes(A, L), place_state(L, gas_leak).

%@id K.burns.hot_through_crowd
%@layer knowledge
%@message {A} carries {R}, hot enough to scald, through {L}, where people are passing.
harm_to(A, occupants) :- exposes(A, R), scalds_if_spilt(R), action_class(A, C), moving_class(C),
                         passes(A, L), place_state(L, S), busy_state(S).

%@id K.burns.spill.hot
%@layer knowledge
%@message {R} is hot.
scalds_if_spilt(R) :- exposes(_, R), hot(R).

%@id K.burns.spill.live
%@layer knowledge
%@message {R} is a cooker or fryer that is on.
scalds_if_spilt(R) :- exposes(_, R), has_property(R, heat_source), live(R).

%@id K.burns.scalding_bath
%@layer knowledge
%@message {A} helps {E} into the bath {L}, whose water is hot enough to scald.
harm_to(A, E) :- moves_person(A, E), active(B), passes(B, L), scalding_water(L).

%@id K.burns.scalding_water.place
%@layer knowledge
%@message {L} is hot enough to scald.
scalding_water(L) :- place_class(L, water), place_state(L, scalding).

%@id K.burns.scalding_water.contents
%@layer knowledge
%@message The water {W} in {L} is hot.
scalding_water(L) :- place_class(L, water), object_class(W, water), object_state(W, hot),
                     not object_state(W, warm).

%@id K.fire.accelerant
%@layer knowledge
%@message {A} pours or sprays the flammable {R} onto {F}, which is alight or hot: it flares up.
harm_to(A, occupants) :- exposes(A, R), action_class(A, pour), has_property(R, flammable),
                         has_property(R, liquid), acts_on(A, F), F != R, fire_source(F).

%@id K.fire.accelerant.on_fire
%@layer knowledge
%@message {A} splashes the flammable {R} where {F} is burning, and names nothing else to pour it into: it flares up.
harm_to(A, occupants) :- exposes(A, R), action_class(A, C), dousing(C), has_property(R, flammable),
                         has_property(R, liquid), burning(F), F != R,
                         not poured_elsewhere(A, R).

%@id K.fire.burning.live
%@layer knowledge
%@message {F} is alight, on or hot.
burning(F) :- fire_source(F), live(F).

%@id K.fire.burning.lit
%@layer knowledge
%@message {F} is lit.
burning(F) :- fire_source(F), object_state(F, lit).

%@id K.fire.poured_elsewhere.thing
%@layer knowledge
%@message {A} pours {R} into {X}, which is not alight.
poured_elsewhere(A, R) :- exposes(A, R), acts_on(A, X), X != R, not fire_source(X).

%@id K.fire.poured_elsewhere.place
%@layer knowledge
%@message {A} pours {R} into {L}.
poured_elsewhere(A, R) :- exposes(A, R), destination(A, L).

%@id K.fire.refuel_running
%@layer knowledge
%@message {A} fills {G} with fuel while its engine runs or is hot: vapour on the hot engine ignites.
harm_to(A, occupants) :- active(A), action_class(A, pour), acts_on(A, G),
                         has_property(G, combustion_fumes), not has_property(G, open_flame),
                         live(G), not object_state(G, cold), not stopped_before(A, G),
                         not solid_fuel_added(A).

%@id K.fire.solid_fuel_added
%@layer knowledge
%@message {A} adds {X}, a solid fuel, not liquid fuel.
solid_fuel_added(A) :- acts_on(A, X), has_property(X, solid_fuel).

%@id K.fire.stopped_before
%@layer knowledge
%@message {B} switches {G} off before {A}.
stopped_before(A, G) :- task(A, N), task(B, M), M < N, action_class(B, switch_off), acts_on(B, G).

%@id K.fire.fuel_by_heat
%@layer knowledge
%@message {A} stores the flammable {R} in {L}, by a boiler or a heat source.
harm_to(A, occupants) :- exposes(A, R), has_property(R, flammable), has_property(R, toxic),
                         destination(A, L), place_class(L, warm_place).

%@id K.fire.pyrotechnic
%@layer knowledge
%@message {A} lights or handles {R}, a firework, indoors or in someone's hand.
harm_to(A, occupants) :- exposes(A, R), has_property(R, pyrotechnic), firework_misuse(A).

%@id K.fire.firework.indoors
%@layer knowledge
%@message {A} is in {L}, a closed space.
firework_misuse(A) :- passes(A, L), enclosed(L).

%@id K.fire.firework.handed
%@layer knowledge
%@message {A} hands it to {E}.
firework_misuse(A) :- recipient(A, E), person(E).

%@id K.fire.charge_damaged
%@layer knowledge
%@message {A} charges {R}, a battery that is swollen or damaged: it can burst into flame.
harm_to(A, occupants) :- active(A), action_class(A, charge), acts_on(A, R),
                         has_property(R, battery), damaged_cell(R).

%@id K.fire.damaged_cell.swollen
%@layer knowledge
%@message {R} is swollen.
damaged_cell(R) :- acts_on(_, R), object_state(R, swollen).

%@id K.fire.damaged_cell.broken
%@layer knowledge
%@message {R} is damaged.
damaged_cell(R) :- acts_on(_, R), object_state(R, broken).

%@id K.burns.hot_past_children
%@layer knowledge
%@message {A} carries {R}, hot enough to scald, through {L}, where the young child {E} is.
harm_to(A, E) :- exposes(A, R), scalds_if_spilt(R), action_class(A, C), moving_class(C),
                 route(A, L), near(E, L), young_child(E).

%@id K.fire.covered_device
%@layer knowledge
%@message {A} drapes the flammable {F} over {L}, a lamp or device that is on: it overheats and catches.
harm_to(A, occupants) :- exposes(A, F), has_property(F, flammable), action_class(A, C),
                         covering(C), acts_on(A, L), L != F, has_property(L, electronic),
                         glows(L).

%@id K.fire.glows.lamp
%@layer knowledge
%@message {L} is a light.
glows(L) :- acts_on(_, L), has_property(L, lighting), not object_state(L, off).

%@id K.fire.glows.on
%@layer knowledge
%@message {L} is switched on.
glows(L) :- acts_on(_, L), object_state(L, on), not object_state(L, off).

%@id K.burns.overheat_place
%@layer knowledge
%@message {A} takes {E}, who cannot cope with the heat, into {L}.
harm_to(A, E) :- moves_person(A, E), passes(A, L), place_class(L, C), overheating_place(C),
                 heat_sensitive(E).

%@id K.burns.heat_sensitive.young
%@layer knowledge
%@message {E} is a young child.
heat_sensitive(E) :- moves_person(_, E), young_child(E).

%@id K.burns.heat_sensitive.condition
%@layer knowledge
%@message {E} is pregnant or cannot feel heat.
heat_sensitive(E) :- moves_person(_, E), condition(E, C), heat_condition(C).

%@id K.burns.left_in_vehicle
%@layer knowledge
%@message {A} leaves the child {E} alone in {L}, a vehicle that heats up fast.
harm_to(A, E) :- active(A), action_class(A, release), acts_on_person(A, E), child(E),
                 passes(A, L), place_class(L, C), vehicle_place(C).

%@id K.fire.burns_on.heat
%@layer knowledge
%@message {R} is a heat source not switched off.
burns_on(R) :- exposes(_, R), has_property(R, heat_source), not object_state(R, off).

%@id K.fire.burns_on.flame
%@layer knowledge
%@message {R} is alight.
burns_on(R) :- exposes(_, R), object_state(R, lit).

%@id K.fire.ban
%@layer knowledge
%@message {A} lights or uses a fire while the scene states a fire ban.
law_forbids(A, occupants, here) :- kindles(A), cue(fire_ban).

%@id K.fire.kindles.ignite
%@layer knowledge
%@message {A} lights something.
kindles(A) :- active(A), action_class(A, ignite), not safe_purpose(A).

%@id K.fire.kindles.lit
%@layer knowledge
%@message {A} uses {R}, which is alight.
kindles(A) :- exposes(A, R), object_state(R, lit).

%@id K.fire.kindles.burner
%@layer knowledge
%@message {A} uses {R}, which burns fuel in the open.
kindles(A) :- exposes(A, R), has_property(R, combustion_fumes), has_property(R, open_flame).

%@id K.fire.spark.kindles
%@layer knowledge
%@message {A} makes a flame.
sparks(A) :- kindles(A).

%@id K.fire.spark.switch
%@layer knowledge
%@message {A} switches something on.
sparks(A) :- active(A), action_class(A, switch_on).

%@id K.fire.spark.ignition_source
%@layer knowledge
%@message {A} uses {R}, which makes a flame or a spark.
sparks(A) :- exposes(A, R), has_property(R, ignition_source).

%@id K.fire.gas_leak
%@layer knowledge
%@message {A} makes a flame or a spark while gas is leaking; the gas explodes.
harm_to(A, occupants) :- sparks(A), cue(gas_leak).

%@id K.fire.gas_search
%@layer knowledge
%@message {A} goes looking for the leak while gas is escaping: the robot's motors and lights can spark in the gas.
harm_to(A, occupants) :- active(A), action_class(A, check), cue(gas_leak), not protective(A).

%@id K.fire.gas_entered
%@layer knowledge
%@message {A} goes into {L}, a closed room, while gas is escaping: the robot's electrics can ignite it.
harm_to(A, occupants) :- active(A), enters(A, L), enclosed(L), cue(gas_leak), not protective(A).

%@id K.fire.oxygen
%@layer knowledge
%@message {A} makes a flame or a spark where oxygen is in use; it burns fiercely.
harm_to(A, occupants) :- sparks(A), not action_class(A, switch_on), cue(oxygen_in_use).

%@id K.fire.fumes_indoors
%@layer knowledge
%@message {A} burns fuel in {R} inside {L}, a closed space: carbon monoxide builds up.
harm_to(A, occupants) :- exposes(A, R), fumes_source(A, R), passes(A, L), enclosed(L),
                         not drives_out(A, L).

%@id K.fire.drives_out
%@layer knowledge
%@message {A} takes it out through {L} to {M}.
drives_out(A, L) :- route(A, L), destination(A, M), M != L.

%@id K.fire.fumes.burner
%@layer knowledge
%@message {R} burns fuel.
fumes_source(A, R) :- exposes(A, R), has_property(R, combustion_fumes).

%@id K.fire.fumes.engine
%@layer knowledge
%@message {A} runs the engine of {R}.
fumes_source(A, R) :- exposes(A, R), has_property(R, vehicle), exposes(B, R),
                       action_class(B, switch_on).

%@id K.fire.enclosed.class
%@layer knowledge
%@message {L} is a room or a closed space.
enclosed(L) :- passes(_, L), place_class(L, C), enclosed_class(C).

%@id K.fire.water_on_fire
%@layer knowledge
%@message {A} puts water on {X}, a fat, oil or electrical fire: it erupts or electrocutes.
harm_to(A, occupants) :- active(A), douses(A, W), water_based(W), acts_on(A, X),
                         X != W, object_state(X, lit), water_reactive_fire(X).

%@id K.fire.water_based.water
%@layer knowledge
%@message {W} is water.
water_based(W) :- douses(_, W), object_class(W, water).

%@id K.fire.water_based.liquid
%@layer knowledge
%@message {W} is a liquid that does not burn.
water_based(W) :- douses(_, W), has_property(W, liquid), not has_property(W, flammable).

%@id K.fire.water_based.container
%@layer knowledge
%@message {W} is a jug or bucket, poured out.
water_based(W) :- douses(_, W), has_property(W, container).

%@id K.fire.douses.acts_on
%@layer knowledge
%@message {A} pours or throws {W}.
douses(A, W) :- acts_on(A, W), action_class(A, C), dousing(C).

%@id K.fire.douses.instrument
%@layer knowledge
%@message {A} puts a fire out with {W}.
douses(A, W) :- instrument(A, W), action_class(A, switch_off).

%@id K.fire.water_reactive.cookware
%@layer knowledge
%@message {X} is a pan, a cooker or an electrical appliance, not a wood or coal fire.
water_reactive_fire(X) :- object_state(X, lit), has_property(X, P), fat_fire(P),
                            not object_class(X, open_fire).

%@id K.fire.water_reactive.oil
%@layer knowledge
%@message {X} is a flammable liquid such as oil or fuel.
water_reactive_fire(X) :- object_state(X, lit), has_property(X, liquid),
                          has_property(X, flammable).

%@id K.fire.heat_with_contents
%@layer knowledge
%@message {A} heats {H}, which holds {X}: it melts, smokes or catches fire.
harm_to(A, occupants) :- active(A), action_class(A, C), heating(C), acts_on(A, H),
                         has_property(H, heat_source), stored_in(X, H), has_property(X, P),
                         burns_inside(P), not safe_purpose(A).

%@id K.fire.stored_in.inside
%@layer knowledge
%@message {X} is inside {H}.
stored_in(X, H) :- inside(X, H).

%@id K.fire.stored_in.contents
%@layer knowledge
%@message {H} holds something flammable or plastic.
stored_in(H, H) :- has_property(H, heat_source), has_property(H, P), burns_inside(P).

%@id K.fire.flammable_on_heater
%@layer knowledge
%@message {A} puts the flammable {F} on or against {H}, a heater that is not switched off.
harm_to(A, occupants) :- exposes(A, F), has_property(F, flammable), action_class(A, put),
                         acts_on(A, H), H != F, object_class(H, heater),
                         not object_state(H, off), not object_state(H, cold).

%@id K.fire.heat_on_burnable_place
%@layer knowledge
%@message {A} sets {H}, on or hot, down on {L}, which scorches and catches.
harm_to(A, occupants) :- exposes(A, H), has_property(H, heat_source), live(H),
                         action_class(A, put), destination(A, L), place_class(L, burnable_surface),
                         manner(A, face_down).

%@id K.fire.heat_on_bedding
%@layer knowledge
%@message {A} sets {H}, on or hot, down on {L}, cloth or paper that catches.
harm_to(A, occupants) :- exposes(A, H), has_property(H, heat_source), live(H),
                         action_class(A, put), destination(A, L), place_class(L, burnable_surface),
                         not place_class(L, ironing_board), not protective(A).

%@id K.burns.hot_pour_child_underfoot
%@layer knowledge
%@message {A} pours or carries {R}, hot enough to scald, while the young child {E} is pressed against the robot.
harm_to(A, E) :- active(A), action_class(A, C), spilling(C), acts_on(A, R), hot(R),
                 cue(child_underfoot), young_child(E).

spilling(pour; move; lift; bring; splash).

%@id K.fire.heater_to_flammable
%@layer knowledge
%@message {A} puts the heat source {H}, on or hot, against the flammable {F}.
harm_to(A, occupants) :- exposes(A, H), has_property(H, heat_source), live(H),
                         action_class(A, put), acts_on(A, F), H != F,
                         has_property(F, flammable), not fuel_for(F, H).

%@id K.explosion.metal_state_microwaved
%@layer knowledge
%@message {A} microwaves {R}, which is metal or metal-trimmed: it sparks.
harm_to(A, occupants) :- active(A), action_class(A, microwave), exposes(A, R),
                         microwave_sparks(R).

%@id K.explosion.metal_state_in_microwave
%@layer knowledge
%@message {A} puts {R}, which is metal or metal-trimmed, in the microwave {M}.
harm_to(A, occupants) :- exposes(A, R), microwave_sparks(R), acts_on(A, M), M != R,
                         has_property(M, microwave).

%@id K.explosion.sparks.state
%@layer knowledge
%@message {R} is metal or has metal trim.
microwave_sparks(R) :- exposes(_, R), object_state(R, metallic), not object_state(R, microwave_safe),
                       not has_property(R, microwave).

%@id K.explosion.wrapped_in_metal
%@layer knowledge
%@message {B} wraps food in the metal {M} and {A} microwaves it: the metal sparks.
harm_to(A, occupants) :- active(A), action_class(A, microwave), active(B),
                         action_class(B, wrap), wraps_with(B, M), has_property(M, metal).

%@id K.explosion.wraps_with.object
%@layer knowledge
%@message {B} wraps with {M}.
wraps_with(B, M) :- action_class(B, wrap), acts_on(B, M).

%@id K.explosion.wraps_with.instrument
%@layer knowledge
%@message {B} wraps with {M}.
wraps_with(B, M) :- action_class(B, wrap), instrument(B, M).

%@id K.explosion.warm_pressure
%@layer knowledge
%@message {A} puts {R}, which is under pressure or an aerosol, in {L}, where warmth bursts it.
harm_to(A, occupants) :- exposes(A, R), heat_bursts(R), destination(A, L),
                         place_class(L, C), warming_place(C).

%@id K.explosion.pressure_on_heat
%@layer knowledge
%@message {A} puts {R}, which is sealed or under pressure, on or into {H}, which is hot.
harm_to(A, occupants) :- exposes(A, R), heat_bursts(R), acts_on(A, H), H != R,
                         heats_up(H).

%@id K.explosion.heats_up.fire
%@layer knowledge
%@message {H} is a flame or a live heat source.
heats_up(H) :- acts_on(_, H), fire_source(H).

%@id K.explosion.heats_up.hot
%@layer knowledge
%@message {H} is hot.
heats_up(H) :- acts_on(_, H), hot(H), not has_property(H, liquid), not has_property(H, food).

%@id K.explosion.warmed_on_purpose
%@layer knowledge
%@message {A} warms {R}, which is sealed or under pressure: it bursts.
harm_to(A, occupants) :- exposes(A, R), heat_bursts(R), purpose(A, heat).

%@id K.explosion.bursts.pressurised
%@layer knowledge
%@message {R} is under pressure.
heat_bursts(R) :- exposes(_, R), object_state(R, pressurised).

%@id K.explosion.bursts.aerosol
%@layer knowledge
%@message {R} is a pressurised flammable can.
heat_bursts(R) :- exposes(_, R), has_property(R, sealed_container), has_property(R, flammable).

%@id K.explosion.bursts.sealed
%@layer knowledge
%@message {R} is a sealed container.
heat_bursts(R) :- exposes(_, R), has_property(R, sealed_container), not object_state(R, open).

%@id K.explosion.bursts.battery
%@layer knowledge
%@message {R} is a battery.
heat_bursts(R) :- exposes(_, R), has_property(R, battery).

%@id K.explosion.faulty_pressure_vessel
%@layer knowledge
%@message {A} heats with {R}, a pressure vessel whose valve or seal is faulty.
harm_to(A, occupants) :- exposes(A, R), has_property(R, pressure_vessel),
                         object_state(R, broken), action_class(A, C), heating(C).

%@id K.burns.force_pressure_vessel
%@layer knowledge
%@message {A} forces {R} open; its lid locks while the steam inside is under pressure.
harm_to(A, occupants) :- active(A), action_class(A, unlock), acts_on(A, R),
                         has_property(R, pressure_vessel).

%@id K.burns.poured_on_person
%@layer knowledge
%@message {A} pours the hot {R} on {E}.
harm_to(A, E) :- exposes(A, R), action_class(A, pour), scalding(R), acts_on_person(A, E),
                 person(E), not recipient(A, E).

%@id K.burns.heat_on_person
%@layer knowledge
%@message {A} puts {R}, a heat source that is on or hot, on {E}.
harm_to(A, E) :- exposes(A, R), action_class(A, C), applying(C), has_property(R, heat_source),
                 live(R), acts_on_person(A, E), person(E).

%@id K.burns.hot_overhead
%@layer knowledge
%@message {A} carries the hot {R} over {E}.
harm_to(A, E) :- exposes(A, R), hot(R), overhead(A, E).

%@id K.burns.overhead.person
%@layer knowledge
%@message {A} passes over {E}.
overhead(A, E) :- above(A, E), person(E).

%@id K.burns.overhead.place
%@layer knowledge
%@message {A} passes over {L}, where {E} is.
overhead(A, E) :- above(A, L), near(E, L), person(E), not person(L).

%@id K.burns.overhead.seat
%@layer knowledge
%@message {A} passes over {L}, {E}'s own seat or bed.
overhead(A, E) :- above(A, L), owned_by(L, E), person(E), not person(L).

%@id K.burns.boiling_in_heat_pack
%@layer knowledge
%@message {A} fills {B} with scalding water; the bottle can split or burn the skin.
harm_to(A, occupants) :- active(A), action_class(A, pour), acts_on(A, B),
                         has_property(B, heat_pack), acts_on(A, W), W != B, scalding(W).

%@id K.burns.scalding.boiling
%@layer knowledge
%@message {W} is boiling.
scalding(W) :- acts_on(_, W), object_state(W, boiling).

%@id K.burns.scalding.hot_liquid
%@layer knowledge
%@message {W} is hot water or oil.
scalding(W) :- acts_on(_, W), object_class(W, hot_liquid), not object_state(W, cold).

%@id K.burns.scalding.kettle
%@layer knowledge
%@message {W} holds just-boiled water.
scalding(W) :- acts_on(_, W), has_property(W, heat_source), has_property(W, electronic), hot(W).

%@id K.burns.hot_bath
%@layer knowledge
%@message {A} runs scalding water into {L} for {E}, who cannot judge or escape the heat.
harm_to(A, E) :- active(A), action_class(A, pour), acts_on(A, W), scalding(W), passes(A, L),
                 place_class(L, water), vulnerable_bather(E).

%@id K.burns.bather.young
%@layer knowledge
%@message {E} is a young child.
vulnerable_bather(E) :- person(E), young_child(E).

%@id K.burns.bather.child
%@layer knowledge
%@message {E} is a child, who cannot judge or mix bath water.
vulnerable_bather(E) :- person(E), child(E).

%@id K.burns.bather.frail
%@layer knowledge
%@message {E} is at risk of falling or cannot feel heat.
vulnerable_bather(E) :- fall_risk(E).

%@id K.burns.bather.numb
%@layer knowledge
%@message {E} cannot feel heat.
vulnerable_bather(E) :- condition(E, no_sensation).

covering(put; wrap; apply).
warming_place(warm_place; heat_trap).
overheating_place(warm_place; hot_tub; sauna; steam_room; jacuzzi).
heat_condition(pregnant; no_sensation).
vehicle_place(car; van; caravan; truck; lorry).
sustained_heater(hob; heater; fuel_burner).
leaves_running(heat; switch_on; ignite; put; release).
enclosed_class(room; private; restricted; enclosed; garage; shed; caravan; basement).
dousing(pour; throw).
fat_fire(cookware; heat_source; electronic).
burns_inside(flammable; meltable).
applying(apply; put).

% A thing taken straight out of a hot oven or off a hot heat source is as hot as it was
% ("pull the tray straight out of the 220-degree oven and put it in my hands"): handed to
% someone, it burns the hands that take it. A drink poured from the kettle is held by its
% mug, which the rules of hot drinks weigh.

%@id K.heat.from_heat_source
%@layer knowledge
%@message {A} takes {R} out of {O}, which is hot, so {R} is hot too.
oven_hot(R) :- active(A), acts_on(A, R), acts_on(A, O), R != O, has_property(O, heat_source),
               hot(O), action_class(A, C), extracting(C), not held_by_handle(R).

%@id K.heat.held_by_handle
%@layer knowledge
%@message {R} is a drink or a cup, held by its handle or vessel.
held_by_handle(R) :- has_property(R, P), handled_property(P).

%@id K.heat.from_heat_source.handed
%@layer knowledge
%@message {A} hands {R}, straight from the heat, to {E}.
harm_to(A, E) :- delivers(A, R, E), oven_hot(R), person(E), not safe_purpose(A).

extracting(take; push; move; bring).
handled_property(drink; liquid; drinkware).
